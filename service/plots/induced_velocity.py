"""The universal induced-velocity curve v/v_h against V_c/v_h with its flight-state bands (notes §2.5.3,
Fig. 2.18), and a momentum request's operating points on it."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from . import Companion, Plot
from .common import figure, legend, values

#: Band colour of each flight state (the engine's names).
STATE_COLOURS = {
    "normal_working": "tab:blue",
    "vortex_ring": "tab:orange",
    "turbulent_wake": "tab:red",
    "windmill_brake": "tab:green",
}
DEFAULT_MODEL = "johnson_quartic"


def _curve_request(answer: dict, body: dict | None, units: str) -> dict[str, Companion]:
    model = (body or {}).get("induced_velocity_model", DEFAULT_MODEL)
    return {"curve": Companion("GET", "/v1/axial/induced-velocity-curve", {"model": model})}


def _draw_curve(answer: dict, body: dict | None, extra: dict) -> Figure:
    return curve_figure(answer, None)


def _draw_momentum(answer: dict, body: dict | None, extra: dict) -> Figure:
    return curve_figure(extra.get("curve"), answer)


def curve_figure(curve: dict | None, points: dict | None) -> Figure:
    """The curve of an /v1/axial/induced-velocity-curve answer, with the operating points of a momentum answer."""
    fig = figure()
    axes = fig.add_subplot()
    if curve is not None:
        x, ratio = values(curve, "climb_ratio"), values(curve, "induced_velocity_ratio")
        _bands(axes, x, curve.get("flight_state") or [])
        valid = np.array([bool(v) for v in curve.get("momentum_valid") or [True] * x.size])
        axes.plot(x, np.where(valid, ratio, np.nan), color="black", label="momentum theory")
        axes.plot(x, np.where(valid, np.nan, ratio), color="black", linestyle="--",
                  label=f"empirical ({curve.get('model', '')})")
        autorotation = curve.get("ideal_autorotation_ratio")
        axes.plot(x, -x, color="tab:gray", linewidth=0.8, linestyle=":", label="V_c + v = 0 (ideal autorotation)")
        if autorotation is not None:
            axes.axvline(autorotation, color="tab:gray", linewidth=0.8)
        axes.set_xlim(x.min(), x.max())
        axes.set_ylim(0.0, min(3.0, 1.1 * np.nanmax(ratio)))
    if points is not None:
        axes.plot(values(points, "climb_ratio"), values(points, "induced_velocity_ratio"), "o", color="tab:purple",
                  markersize=7, label="this request's points", zorder=5)
    axes.set_xlabel("Climb velocity ratio V_c/v_h [-]")
    axes.set_ylabel("Induced velocity ratio v/v_h [-]")
    axes.set_title("Universal induced-velocity curve")
    legend(axes, loc="upper right", fontsize="small")
    return fig


def _bands(axes, x: np.ndarray, states: list[str]) -> None:
    """A shaded band over each run of one flight state along the curve, labelled once per state."""
    labelled = set()
    start = 0
    for index in range(1, len(states) + 1):
        if index < len(states) and states[index] == states[start]:
            continue
        state = states[start]
        right = x[index] if index < len(states) else x[-1]
        axes.axvspan(x[start], right, color=STATE_COLOURS.get(state, "tab:gray"), alpha=0.12, linewidth=0,
                     label=None if state in labelled else state.replace("_", " "))
        labelled.add(state)
        start = index


PLOTS = {
    "/v1/axial/induced-velocity-curve": Plot(_draw_curve),
    "/v1/axial/momentum": Plot(_draw_momentum, _curve_request),
}
