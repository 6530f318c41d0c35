"""Spanwise station grids of the BEMT analyses, and a cache of such per-rotor set-up.

The span [x0, 1] is cut into cells, uniform or clustered toward the tip; the stations are the cell midpoints
and every spanwise integral is the midpoint rule ∫g dx ≈ Σ g(x_i) Δx_i (second order; the cosine cells make the
tip-loss roll-off, which behaves like √(1 − x), smooth in the cell index).

A :class:`~rotor_engine.rotor.Rotor` is immutable, so anything computed from it alone (a grid, a solver's
constants) is kept with it by :func:`per_rotor` and reused by later calls with the same rotor object.
"""

from __future__ import annotations

import threading
import weakref
from collections.abc import Callable, Hashable
from dataclasses import dataclass
from typing import Literal

import numpy as np

from rotor_engine.errors import OutsideValidityError, RotorEngineError
from rotor_engine.rotor import REFERENCE_STATION, Rotor

#: Smallest number of spanwise stations accepted [-].
MIN_STATIONS = 4
#: Set-ups kept per rotor (oldest dropped first).
PER_ROTOR_ENTRIES = 16

StationSpacing = Literal["uniform", "cosine"]

#: Station spacings: name → (map of the cell index t ∈ [0, 1] to the span fraction, description). Keys are
#: :data:`StationSpacing`.
STATION_SPACINGS: dict[str, tuple[Callable[[np.ndarray], np.ndarray], str]] = {
    "uniform": (lambda t: t, "equal cells from x0 to 1, stations at the cell midpoints"),
    "cosine": (
        lambda t: np.sin(0.5 * np.pi * t),
        "half-cosine cells x = x0 + (1 − x0) sin(πt/2), clustered toward the tip, stations at the midpoints",
    ),
}

_CACHES: dict[int, dict] = {}
_LOCK = threading.Lock()


def per_rotor(rotor: Rotor, key: Hashable, build: Callable[[], object]):
    """``build()`` computed once per rotor object and ``key``, then returned from a cache that lives as long as the
    rotor (at most :data:`PER_ROTOR_ENTRIES` keys per rotor). ``build`` must depend on the rotor and the key only.
    Thread-safe (two threads may both build a missing value; one is kept)."""
    cache = _CACHES.get(id(rotor))
    value = None if cache is None else cache.get(key)
    if value is not None:
        return value
    value = build()
    with _LOCK:
        cache = _CACHES.get(id(rotor))
        if cache is None:
            cache = _CACHES[id(rotor)] = {}
            weakref.finalize(rotor, _CACHES.pop, id(rotor), None)
        while len(cache) >= PER_ROTOR_ENTRIES:
            del cache[next(iter(cache))]
        return cache.setdefault(key, value)


def is_count(value, least: int) -> bool:
    """``value`` is an integer (not a bool) of at least ``least``."""
    return isinstance(value, (int, np.integer)) and not isinstance(value, bool) and value >= least


@dataclass(frozen=True)
class StationGrid:
    """Midpoint stations of a rotor and its geometry there, each of shape (n,).

    Attributes
    ----------
    x : ndarray
        Station radius x = r/R, the midpoint of its cell [-].
    weight : ndarray
        Cell width Δx, the quadrature weight [-].
    local_solidity : ndarray
        σ(x) = b c(x)/(πR) [-], positive and finite.
    twist : ndarray
        twist(x) [rad], so that θ(x) = (θ_0.75 + twist) − twist_reference, as :meth:`Rotor.pitch` computes it.
    twist_reference : float or ndarray
        twist(0.75) [rad].
    pitch_offset : ndarray
        θ(x) − θ_0.75 = rotor.pitch(0, x) [rad], finite.
    """

    x: np.ndarray
    weight: np.ndarray
    local_solidity: np.ndarray
    twist: np.ndarray
    twist_reference: object
    pitch_offset: np.ndarray


def station_grid(rotor: Rotor, stations: int, spacing: str) -> StationGrid:
    """The rotor's ``stations`` midpoint cells over [x0, 1] with ``spacing`` (a key of :data:`STATION_SPACINGS`),
    validated and kept with the rotor.

    Raises
    ------
    OutsideValidityError
        Fewer than :data:`MIN_STATIONS` stations, or a chord not positive and finite, or a twist not finite, at
        some station.
    RotorEngineError
        Unknown spacing.
    """
    if not is_count(stations, MIN_STATIONS):
        raise OutsideValidityError(f"stations must be an integer >= {MIN_STATIONS}", parameter="stations")
    if spacing not in STATION_SPACINGS:
        raise RotorEngineError(f"unknown station spacing {spacing!r}; use one of {sorted(STATION_SPACINGS)}",
                               parameter="spacing")
    return per_rotor(rotor, ("station grid", int(stations), spacing), lambda: _build(rotor, int(stations), spacing))


def _build(rotor: Rotor, n: int, spacing: str) -> StationGrid:
    x0 = rotor.root_cutout
    edges = x0 + (1.0 - x0) * STATION_SPACINGS[spacing][0](np.linspace(0.0, 1.0, n + 1))
    x = 0.5 * (edges[1:] + edges[:-1])
    sigma = np.array(np.broadcast_to(np.asarray(rotor.local_solidity(x), dtype=float), x.shape))
    offset = np.array(np.broadcast_to(np.asarray(rotor.pitch(0.0, x), dtype=float), x.shape))
    if not (np.all(np.isfinite(sigma)) and np.all(sigma > 0)):
        raise OutsideValidityError("the chord must be positive and finite at every station", parameter="chord")
    if not np.all(np.isfinite(offset)):
        raise OutsideValidityError("the twist must be finite at every station", parameter="twist")
    weight, twist = np.diff(edges), rotor.twist(x)
    for array in (x, weight, sigma, offset, twist):  # shared by every call with this rotor: read-only
        if isinstance(array, np.ndarray):
            array.flags.writeable = False
    return StationGrid(x=x, weight=weight, local_solidity=sigma, twist=twist,
                       twist_reference=rotor.twist(REFERENCE_STATION), pitch_offset=offset)
