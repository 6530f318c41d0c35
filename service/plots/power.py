"""Power required against airspeed, induced, profile and parasite power stacked, with the best-endurance and
best-range speeds, the available power and the maximum speed (notes §2.13–2.14), as textbooks draw it.

/v1/forward/power draws its own points and asks /v1/forward/performance for the marked speeds (level flight
only); /v1/forward/performance asks /v1/forward/power for the curve up to 1.1 max(V_max, 1.5 V_br).
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from . import Companion, Plot, PlotUnavailable
from .common import figure, label, legend, scale, values

#: Points of the power curve behind a performance summary.
CURVE_POINTS = 61
_OPERATING = ("speed", "climb_rate")
_STACK = (("induced_power", "induced"), ("profile_power", "profile"), ("parasite_power", "parasite"),
          ("climb_power", "climb"))


def _units_query(units: str) -> dict[str, str]:
    return {} if units == "si" else {"units": units}


def _summary_request(answer: dict, body: dict | None, units: str) -> dict[str, Companion]:
    if body is None or np.any(values(answer, "climb_rate") != 0.0):
        return {}  # the marked speeds are those of level flight
    summary = {key: value for key, value in body.items() if key not in _OPERATING}
    return {"summary": Companion("POST", "/v1/forward/performance", _units_query(units), summary)}


def _curve_request(answer: dict, body: dict | None, units: str) -> dict[str, Companion]:
    if body is None:
        return {}
    top = 1.1 * max(answer.get("max_speed") or 0.0, 1.5 * answer["best_range_speed"])
    speed_unit = (answer.get("units") or {}).get("best_range_speed", "m/s")
    speeds = [f"{v!r} {speed_unit}" for v in np.linspace(0.0, top, CURVE_POINTS).tolist()]
    curve = {**{key: value for key, value in body.items() if key not in _OPERATING}, "speed": speeds}
    return {"curve": Companion("POST", "/v1/forward/power", _units_query(units), curve)}


def _draw_power(answer: dict, body: dict | None, extra: dict) -> Figure:
    return power_figure(answer, extra.get("summary"))


def _draw_performance(answer: dict, body: dict | None, extra: dict) -> Figure:
    if extra.get("curve") is None:
        raise PlotUnavailable("helicopter", "the power curve of this helicopter could not be computed")
    return power_figure(extra["curve"], answer)


def power_figure(curve: dict, summary: dict | None) -> Figure:
    """The power curve of a /v1/forward/power answer, marked with a /v1/forward/performance answer's speeds."""
    speed = values(curve, "speed")
    order = np.argsort(speed)
    speed = speed[order]
    factor, power_unit = scale(curve, "required_power")
    fig = figure()
    axes = fig.add_subplot()
    stack = [(factor * values(curve, key)[order], name) for key, name in _STACK
             if np.nansum(np.abs(values(curve, key)))]
    axes.stackplot(speed, *[data for data, _ in stack], labels=[f"{name} power" for _, name in stack], alpha=0.75)
    required = factor * values(curve, "required_power")[order]
    axes.plot(speed, required, color="black", linewidth=1.6, label="power required (tail rotor, transmission)",
              marker="o" if speed.size < 8 else None)
    if summary is not None:
        _mark(axes, summary, curve, factor)
    axes.set_xlabel(label("Airspeed V", curve, "speed"))
    axes.set_ylabel(f"Power [{power_unit}]")
    axes.set_xlim(left=0.0)
    axes.set_ylim(0.0, 1.3 * np.nanmax(required))  # room for the legend
    weight = f"W = {curve['weight']:.6g} {(curve.get('units') or {}).get('weight', 'N')}" if "weight" in curve else ""
    axes.set_title(f"Power required in forward flight, energy method ({weight})")
    legend(axes, loc="upper center", ncol=2, fontsize="small")
    return fig


def _mark(axes, summary: dict, curve: dict, factor: float) -> None:
    """The best-endurance and best-range points, the available power and the maximum speed (powers × factor)."""
    speed_unit = (curve.get("units") or {}).get("speed", "m/s")
    be, pbe = summary.get("best_endurance_speed"), _times(factor, summary.get("best_endurance_power"))
    br, pbr = summary.get("best_range_speed"), _times(factor, summary.get("best_range_power"))
    if be is not None and pbe is not None:
        axes.plot([be], [pbe], "v", color="tab:red", markersize=8, label=f"best endurance V_be = {be:.4g} {speed_unit}")
    if br is not None and pbr is not None:
        axes.plot([0.0, 1.3 * br], [0.0, 1.3 * pbr], color="tab:purple", linewidth=0.8, linestyle=":")
        axes.plot([br], [pbr], "D", color="tab:purple", label=f"best range V_br = {br:.4g} {speed_unit} (tangent)")
    available = _times(factor, summary.get("available_power"))
    if available is not None:
        axes.axhline(available, color="tab:gray", linestyle="--", linewidth=1.0, label="power available")
        if (top := summary.get("max_speed")) is not None:
            axes.plot([top], [available], "s", color="black", label=f"maximum speed {top:.4g} {speed_unit}")


def _times(factor: float, value: float | None) -> float | None:
    return None if value is None else factor * value


PLOTS = {
    "/v1/forward/power": Plot(_draw_power, _summary_request),
    "/v1/forward/performance": Plot(_draw_performance, _curve_request),
}
