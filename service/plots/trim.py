"""Trim against airspeed: the controls (collective, lateral and longitudinal cyclic), and the attitude and
flapping that go with them (notes §2.12)."""

from __future__ import annotations

from matplotlib.figure import Figure

from . import Plot
from .common import figure, label, legend, values

CONTROLS = (("collective", "collective θ₀"), ("theta_1c", "lateral cyclic θ₁c"),
            ("theta_1s", "longitudinal cyclic θ₁s"))
ATTITUDE = (("fuselage_pitch", "fuselage pitch"), ("roll_angle", "roll angle"), ("beta_1c", "flapping β₁c"),
            ("beta_1s", "flapping β₁s"))


def _draw(answer: dict, body: dict | None, extra: dict) -> Figure:
    speed = values(answer, "speed")
    marker = "o" if speed.size < 15 else None
    fig = figure(8.0, 7.0)
    controls, attitude = fig.subplots(2, 1, sharex=True)
    for axes, fields, text in ((controls, CONTROLS, "Control angle"), (attitude, ATTITUDE, "Angle")):
        for key, name in fields:
            if answer.get(key) is not None:
                axes.plot(speed, values(answer, key), marker=marker, label=name)
        axes.axhline(0.0, color="black", linewidth=0.6)
        axes.set_ylabel(label(text, answer, fields[0][0]))
        legend(axes, fontsize="small", ncol=2)
    attitude.set_xlabel(label("Airspeed V", answer, "speed"))
    controls.set_title("Trim controls")
    attitude.set_title("Attitude and flapping")
    return fig


PLOTS = {"/v1/trim": Plot(_draw)}
