"""BEMT spanwise distributions: thrust and torque gradients, inflow and angle of attack against r/R, one curve
per operating point (notes §2.5)."""

from __future__ import annotations

from matplotlib.figure import Figure

from . import Plot, PlotUnavailable
from .common import colours, figure, label, legend, shown, unit, values

#: The four panels: distribution field, axis text, unit key in the answer's units map.
PANELS = (
    ("dct_dx", "Thrust gradient dC_T/dx", None),
    ("dcq_dx", "Torque gradient dC_Q/dx", None),
    ("inflow_ratio", "Inflow ratio λ", None),
    ("angle_of_attack", "Angle of attack α", "distribution.angle_of_attack"),
)


def curves(distribution: dict, key: str) -> list[list[float | None]]:
    """A distribution field as one list per operating point (a single point's list in a list)."""
    data = distribution.get(key)
    if data is None:
        return []
    return data if data and isinstance(data[0], list) else [data]


def point_label(answer: dict, index: int) -> str:
    """Collective and climb rate of one point, as the legend names it."""
    collective, climb = values(answer, "collective"), values(answer, "climb_rate")
    return (f"θ₀ = {collective[min(index, collective.size - 1)]:.3g} {unit(answer, 'collective', 'deg')}, "
            f"V_c = {climb[min(index, climb.size - 1)]:.3g} {unit(answer, 'climb_rate', 'm/s')}")


def _draw(answer: dict, body: dict | None, extra: dict) -> Figure:
    distribution = answer.get("distribution")
    if distribution is None:
        raise PlotUnavailable("include_distribution", "the picture is the spanwise distribution: set it to true")
    stations = curves(distribution, "x")
    picked, note = shown(len(stations))
    fig = figure(10.0, 7.0)
    panels = fig.subplots(2, 2, sharex=True)
    palette = colours(len(picked))
    for axes, (key, text, unit_key) in zip(panels.flat, PANELS, strict=True):
        data = curves(distribution, key)
        for colour, index in zip(palette, picked, strict=True):
            axes.plot(stations[index], data[index], color=colour, label=point_label(answer, index),
                      marker="." if len(stations[index]) < 30 else None)
        axes.set_ylabel(label(text, answer, unit_key))
    for axes in panels[1]:
        axes.set_xlabel("Radial station x = r/R [-]")
    legend(panels[0][0], fontsize="small")
    fig.suptitle(f"BEMT spanwise distributions{note}")
    return fig


PLOTS = {"/v1/axial/bemt": Plot(_draw)}
