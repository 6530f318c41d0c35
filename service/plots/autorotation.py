"""Vertical autorotation: the blade's stalled, driving and driven regions along the span, one bar per
operating point (notes Fig. 2.22), and with method bemt the torque gradient dC_Q/dx whose sign makes them."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from . import Plot
from .common import BOUNDARY, colours, figure, legend, shown, unit, values
from .spanwise import curves

#: Region → colour; driving sections accelerate the rotor (dC_Q/dx < 0), driven ones brake it.
REGIONS = {"stall": "tab:gray", "driving": "tab:green", "driven": "tab:orange"}


def regions(stall: float, equilibrium: float) -> dict[str, tuple[float, float]]:
    """The span [0, 1] cut at the stall and equilibrium stations: (start, width) of each region."""
    stall = 0.0 if np.isnan(stall) else stall
    return {"stall": (0.0, stall), "driving": (stall, equilibrium - stall), "driven": (equilibrium, 1.0 - equilibrium)}


def _draw(answer: dict, body: dict | None, extra: dict) -> Figure:
    distribution = answer.get("distribution")
    fig = figure(8.0, 6.5 if distribution else 4.5)
    if distribution:
        top, bars = fig.subplots(2, 1, sharex=True, height_ratios=(3, 2))
        _torque(top, answer, distribution)
    else:
        bars = fig.add_subplot()
    collective = values(answer, "collective")
    stall, equilibrium = values(answer, "stall_station"), values(answer, "equilibrium_station")
    labelled = set()
    for row in range(equilibrium.size):
        if np.isnan(equilibrium[row]):
            continue
        for region, (start, width) in regions(stall[row], equilibrium[row]).items():
            bars.broken_barh([(start, width)], (row - 0.35, 0.7), color=REGIONS[region], alpha=0.8,
                             label=None if region in labelled else f"{region} region")
            labelled.add(region)
    names = [f"θ₀ = {c:.3g} {unit(answer, 'collective', 'deg')}" for c in np.resize(collective, equilibrium.size)]
    bars.set_yticks(range(equilibrium.size), names)
    bars.set_xlim(0.0, 1.0)
    bars.set_xlabel("Radial station x = r/R [-]")
    bars.grid(axis="y", visible=False)
    legend(bars, loc="upper center", bbox_to_anchor=(0.5, -0.25), ncol=3, fontsize="small")
    fig.suptitle("Vertical autorotation: driving and driven regions")
    return fig


def _torque(axes, answer: dict, distribution: dict) -> None:
    stations, torque = curves(distribution, "x"), curves(distribution, "dcq_dx")
    picked, note = shown(len(stations))
    collective = np.resize(values(answer, "collective"), len(stations))
    for colour, index in zip(colours(len(picked)), picked, strict=True):
        axes.plot(stations[index], torque[index], color=colour, marker=".",
                  label=f"θ₀ = {collective[index]:.3g} {unit(answer, 'collective', 'deg')}")
    axes.axhline(0.0, **BOUNDARY)
    axes.set_ylabel("Torque gradient dC_Q/dx [-]")
    axes.set_title(f"dC_Q/dx < 0 drives the rotor, > 0 brakes it{note}", fontsize="medium")
    legend(axes, fontsize="small")


PLOTS = {"/v1/autorotation": Plot(_draw)}
