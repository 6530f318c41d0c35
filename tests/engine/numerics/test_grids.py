"""Tests of rotor_engine.numerics.grids: midpoint station grids and the per-rotor cache.

Sources: the cell definitions themselves (edges x0 + (1 − x0) t or x0 + (1 − x0) sin(πt/2), t = i/n) and the
rotor's chord and twist laws; exact or to rounding.
"""

import gc
import math
from typing import get_args

import numpy as np
import pytest

from rotor_engine.errors import OutsideValidityError, RotorEngineError
from rotor_engine.numerics import grids
from rotor_engine.numerics.grids import STATION_SPACINGS, StationSpacing, per_rotor, station_grid
from rotor_engine.rotor import Linear, Rotor, linear_twist, tapered_chord


def rotor(root_cutout=0.2, chord=None, twist=None):
    return Rotor(5.0, 3, chord or tapered_chord(0.3, 0.5), twist or linear_twist(math.radians(-10.0)), root_cutout)


def test_registry_keys_are_the_literal():
    assert tuple(STATION_SPACINGS) == get_args(StationSpacing)


@pytest.mark.parametrize("spacing, cell", [("uniform", lambda t: t), ("cosine", lambda t: math.sin(math.pi * t / 2))])
def test_midpoint_cells(spacing, cell):
    grid = station_grid(rotor(), 8, spacing)
    edges = [0.2 + 0.8 * cell(i / 8) for i in range(9)]
    np.testing.assert_allclose(grid.x, [(lo + hi) / 2 for lo, hi in zip(edges, edges[1:], strict=False)],
                               rtol=1e-15)
    np.testing.assert_allclose(grid.weight, np.diff(edges), rtol=1e-13)
    assert grid.weight.sum() == pytest.approx(0.8, rel=1e-15)


def test_geometry_at_the_stations():
    r = rotor()
    grid = station_grid(r, 6, "uniform")
    np.testing.assert_array_equal(grid.local_solidity, r.local_solidity(grid.x))
    np.testing.assert_array_equal(grid.pitch_offset, r.pitch(0.0, grid.x))
    np.testing.assert_array_equal(0.1 + grid.twist - grid.twist_reference, r.pitch(0.1, grid.x))
    assert not grid.x.flags.writeable


def test_one_grid_per_rotor_and_options_kept_while_the_rotor_lives():
    r = rotor()
    assert station_grid(r, 10, "cosine") is station_grid(r, 10, "cosine")
    assert station_grid(r, 10, "uniform") is not station_grid(r, 10, "cosine")
    assert station_grid(rotor(), 10, "cosine") is not station_grid(r, 10, "cosine")  # an equal rotor, not this one
    key = id(r)
    del r
    gc.collect()
    assert key not in grids._CACHES


def test_per_rotor_cache_is_bounded():
    r = rotor()
    for k in range(grids.PER_ROTOR_ENTRIES + 5):
        per_rotor(r, k, lambda k=k: k)
    kept = grids._CACHES[id(r)]
    assert len(kept) == grids.PER_ROTOR_ENTRIES and 0 not in kept and grids.PER_ROTOR_ENTRIES + 4 in kept


@pytest.mark.parametrize("stations, parameter", [(3, "stations"), (True, "stations"), (10.0, "stations")])
def test_station_count_is_checked(stations, parameter):
    with pytest.raises(OutsideValidityError) as info:
        station_grid(rotor(), stations, "uniform")
    assert info.value.parameter == parameter


def test_unknown_spacing_and_bad_geometry_are_refused():
    with pytest.raises(RotorEngineError) as info:
        station_grid(rotor(), 10, "log")
    assert info.value.parameter == "spacing"
    with pytest.raises(OutsideValidityError) as info:
        station_grid(rotor(chord=Linear(0.3, -0.1)), 10, "uniform")  # negative outboard
    assert info.value.parameter == "chord"
    with pytest.raises(OutsideValidityError) as info:
        station_grid(rotor(twist=Linear(0.0, float("nan"))), 10, "uniform")
    assert info.value.parameter == "twist"
