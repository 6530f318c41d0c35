"""What every picture shares: a figure, an answer's values as arrays, axis labels with the answer's units."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from matplotlib import colormaps
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from ..units import unit_label

#: Most curves drawn for a sweep (evenly spaced points beyond that, said in the title).
MAX_CURVES = 12
#: The stability boundary's style (Re s = 0, |Λ| = 1).
BOUNDARY = {"color": "black", "linewidth": 0.9, "linestyle": "--"}


def figure(width: float = 8.0, height: float = 5.0) -> Figure:
    """A new figure, laid out so that labels never overlap (no pyplot: nothing global)."""
    return Figure(figsize=(width, height), layout="constrained")


def values(answer: dict, key: str) -> np.ndarray:
    """A per-point field as a float array (one entry for a single point; NaN where null)."""
    value = answer.get(key)
    items = value if isinstance(value, list) else [value]
    return np.array([np.nan if item is None else item for item in items], dtype=float)


def label(text: str, answer: dict, key: str | None = None, unit: str | None = None) -> str:
    """``text [unit]``: the unit from the answer's units map (``key``), else ``unit``, else ``-``."""
    found = (answer.get("units") or {}).get(key) if key else None
    return f"{text} [{unit_label(found or unit or '-')}]"


def scale(answer: dict, key: str) -> tuple[float, str]:
    """The factor and the unit to plot a field in: watts as kilowatts (readable ticks), any other as it is."""
    found = (answer.get("units") or {}).get(key)
    return (1e-3, "kW") if found == "W" else (1.0, unit_label(found or "-"))


def unit(answer: dict, key: str, default: str = "-") -> str:
    """The unit of a field, as written in labels."""
    return unit_label((answer.get("units") or {}).get(key) or default)


def shown(count: int) -> tuple[list[int], str]:
    """The points a sweep's curves show (all, or :data:`MAX_CURVES` evenly spaced) and a note for the title."""
    if count <= MAX_CURVES:
        return list(range(count)), ""
    picked = sorted(set(np.linspace(0, count - 1, MAX_CURVES).round().astype(int).tolist()))
    return picked, f" ({len(picked)} of {count} points)"


def colours(count: int) -> list:
    """One colour per curve from viridis, so that the curves' order reads as the sweep's order."""
    return [colormaps["viridis"](x) for x in np.linspace(0.0, 0.9, max(count, 1))]


def swept(answer: dict, candidates: Sequence[str]) -> str:
    """The first of ``candidates`` whose values vary over the sweep (else the first present): the x axis."""
    present = [key for key in candidates if answer.get(key) is not None]
    for key in present:
        data = values(answer, key)
        if data.size > 1 and np.nanmax(data) > np.nanmin(data):
            return key
    return present[0] if present else candidates[0]


def legend(axes: Axes, **options: Any) -> None:
    """A legend when anything is labelled."""
    if axes.get_legend_handles_labels()[0]:
        axes.legend(**options)
