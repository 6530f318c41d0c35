"""Tests of rotor_engine.climb (§2.3).

Verification sources and tolerances:
- Momentum theory in climb, T = 2ρA(V_c + v)v (Eqs. 2.3.32–2.3.33): every exact climb rate is
  substituted back into it and into the power balance ΔP = κT(v − v_h) + TV_c; relative tolerance 1e-10.
- Hand value for κ = 1, ΔP = T v_h (p = 1): V_c + v = 2v_h, v = v_h/2, so V_c = 1.5 v_h, while the
  small-climb formula 2ΔP/W (Eq. 2.3.34) gives 2v_h. Tolerance 1e-12.
- Eq. (2.3.34) is the first-order term: relative difference → 0 as ΔP → 0 (p/(2 + p) by hand for κ = 1).
- Eq. (2.3.30): λ = ΔC_Q/C_T + √(C_T/2); dimensional and nondimensional routes must agree (1e-12).
- Uniform-inflow BET power (rotor_engine.blade_element): its hover profile power is P_0 of §2.3.
"""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from rotor_engine.axial.blade_element import uniform_inflow_bet
from rotor_engine.axial.climb import (
    SMALL_CLIMB_LIMIT,
    climb_from_excess_torque,
    climb_power,
    climb_power_bet,
    climb_rate_from_excess_power,
)
from rotor_engine.errors import OutsideValidityError
from rotor_engine.rotor import Rotor, tapered_chord

WEIGHT, RADIUS, RHO = 20_000.0, 5.0, 1.225  # a light helicopter
AREA = np.pi * RADIUS**2
V_H = np.sqrt(WEIGHT / (2 * RHO * AREA))  # Eq. (1.1.8)


def test_hand_value_excess_power_equal_to_ideal_hover_power():
    result = climb_rate_from_excess_power(WEIGHT, RADIUS, RHO, WEIGHT * V_H)
    assert result.excess_power_ratio == pytest.approx(1.0, rel=1e-12)
    assert result.climb_rate == pytest.approx(1.5 * V_H, rel=1e-12)
    assert result.induced_velocity == pytest.approx(0.5 * V_H, rel=1e-12)
    assert result.small_climb_rate == pytest.approx(2.0 * V_H, rel=1e-12)
    assert result.relative_difference == pytest.approx(1.0 / 3.0, rel=1e-12)
    assert not result.small_climb_valid


def test_zero_excess_power_gives_hover():
    result = climb_rate_from_excess_power(WEIGHT, RADIUS, RHO, 0.0)
    assert result.climb_rate == 0.0
    assert result.induced_velocity == pytest.approx(V_H, rel=1e-14)
    assert result.relative_difference == 0.0


@pytest.mark.parametrize("kappa", [1.0, 1.15])
def test_small_climb_agrees_to_first_order(kappa):
    # Eq. (2.3.34) is the linearisation: the relative difference falls linearly with ΔP.
    excess = WEIGHT * V_H * np.array([1e-2, 1e-3, 1e-4, 1e-5])
    diff = climb_rate_from_excess_power(WEIGHT, RADIUS, RHO, excess, kappa).relative_difference
    assert np.all(diff > 0)
    assert diff[-1] < 1e-4
    assert diff[:-1] / diff[1:] == pytest.approx(10.0, rel=0.02)


def test_relative_difference_is_p_over_two_plus_p():
    # κ = 1: (2p − (1 + p − 1/(1 + p))) / (1 + p − 1/(1 + p)) = p/(2 + p), by hand.
    p = np.array([0.01, 0.1, 0.5, 2.0, 10.0])
    result = climb_rate_from_excess_power(WEIGHT, RADIUS, RHO, p * WEIGHT * V_H)
    assert result.relative_difference == pytest.approx(p / (2 + p), rel=1e-10)
    assert np.all(result.climb_rate < result.small_climb_rate)


@pytest.mark.parametrize("kappa", [1.0, 1.15])
def test_exact_climb_rate_satisfies_momentum_and_power_balance(kappa):
    excess = np.array([100.0, 5e3, 5e4, 5e5, 5e6])
    result = climb_rate_from_excess_power(WEIGHT, RADIUS, RHO, excess, kappa)
    vc, v = result.climb_rate, result.induced_velocity
    assert 2 * RHO * AREA * (vc + v) * v == pytest.approx(np.full_like(vc, WEIGHT), rel=1e-10)  # Eq. (2.3.33)
    hover = kappa * WEIGHT * V_H
    assert kappa * WEIGHT * v + WEIGHT * vc - hover == pytest.approx(excess, rel=1e-10)
    if kappa == 1.0:  # the brief's substitution: T(V_c + v) = T v_h + ΔP
        assert WEIGHT * (vc + v) == pytest.approx(WEIGHT * V_H + excess, rel=1e-12)


def test_small_climb_flag_threshold():
    p = np.array([0.5 * SMALL_CLIMB_LIMIT, 2.0 * SMALL_CLIMB_LIMIT])
    result = climb_rate_from_excess_power(WEIGHT, RADIUS, RHO, p * WEIGHT * V_H)
    assert result.small_climb_valid.tolist() == [True, False]


def test_climb_power_hover_limit_and_components():
    result = climb_power(WEIGHT, RADIUS, RHO, [0.0, 5.0], induced_power_factor=1.15, profile_power=30e3)
    assert result.power[0] == pytest.approx(1.15 * WEIGHT * V_H + 30e3, rel=1e-12)
    assert result.excess_power[0] == 0.0
    assert result.power == pytest.approx(result.induced_power + result.climb_power + result.profile_power)
    assert result.climb_power[1] == pytest.approx(WEIGHT * 5.0)


@given(st.floats(0.0, 30.0), st.sampled_from([1.0, 1.1, 1.15]))
def test_property_power_and_climb_rate_round_trip(climb_rate, kappa):
    power = climb_power(WEIGHT, RADIUS, RHO, climb_rate, kappa, profile_power=25e3)
    back = climb_rate_from_excess_power(WEIGHT, RADIUS, RHO, power.excess_power, kappa)
    assert back.climb_rate == pytest.approx(climb_rate, rel=1e-9, abs=1e-9)


def test_climb_power_bet_matches_momentum_with_bet_profile_power():
    rotor = Rotor(radius=RADIUS, blade_count=3, chord=tapered_chord(0.3), root_cutout=0.1)
    omega = 200.0 / RADIUS
    climb_rates = np.array([0.0, 2.0, 8.0])
    bet = climb_power_bet(rotor, omega, RHO, WEIGHT, climb_rates, induced_power_factor=1.1)
    profile = uniform_inflow_bet(rotor, omega, RHO, thrust=WEIGHT).profile_power  # hover P_0
    momentum = climb_power(WEIGHT, RADIUS, RHO, climb_rates, 1.1, profile_power=profile)
    assert bet.profile_power == pytest.approx(np.full(3, profile), rel=1e-12)  # §2.3: C_Q0 unchanged
    assert bet.power == pytest.approx(momentum.power, rel=1e-12)
    assert bet.excess_power[0] == pytest.approx(0.0, abs=1e-6)


def test_nondimensional_matches_dimensional():
    tip_speed = 210.0
    ct = WEIGHT / (RHO * AREA * tip_speed**2)
    excess = np.array([0.0, 2e4, 4e5])
    dcq = excess / (RHO * AREA * tip_speed**3)
    nondim = climb_from_excess_torque(ct, dcq)
    dim = climb_rate_from_excess_power(WEIGHT, RADIUS, RHO, excess)
    assert nondim.hover_inflow_ratio == pytest.approx(V_H / tip_speed, rel=1e-12)
    assert nondim.inflow_ratio == pytest.approx(dcq / ct + np.sqrt(ct / 2), rel=1e-14)  # Eq. (2.3.30)
    assert nondim.climb_inflow_ratio * tip_speed == pytest.approx(dim.climb_rate, rel=1e-12, abs=1e-12)
    assert nondim.small_climb_inflow_ratio * tip_speed == pytest.approx(dim.small_climb_rate, rel=1e-12)
    assert nondim.small_climb_valid.tolist() == dim.small_climb_valid.tolist()


def test_negative_excess_power_is_descent():
    with pytest.raises(OutsideValidityError, match="descent"):
        climb_rate_from_excess_power(WEIGHT, RADIUS, RHO, [10.0, -1.0])


def test_induced_power_factor_range():
    with pytest.raises(OutsideValidityError, match=r"\[1, 2\)"):
        climb_rate_from_excess_power(WEIGHT, RADIUS, RHO, 10.0, induced_power_factor=2.0)


def test_negative_climb_rate_rejected():
    with pytest.raises(OutsideValidityError, match="climb_rate >= 0"):
        climb_power(WEIGHT, RADIUS, RHO, -1.0)


def test_the_small_climb_approximation_is_flagged_from_its_limit_on():
    """p = ΔP/(T v_h) < SMALL_CLIMB_LIMIT is where Eq. (2.3.34) holds; beyond it the result says so."""
    from rotor_engine.inflow.momentum import hover_induced_velocity

    weight = 1.0e4
    power = weight * float(hover_induced_velocity(weight, np.pi, 1.225))  # T v_h: p = 1 at this excess power
    within = climb_rate_from_excess_power(weight, 1.0, 1.225, [0.0, 0.5 * SMALL_CLIMB_LIMIT * power])
    beyond = climb_rate_from_excess_power(weight, 1.0, 1.225, [0.0, 2.0 * SMALL_CLIMB_LIMIT * power])
    assert within.small_climb_valid.all() and within.warnings == ()
    assert beyond.small_climb_valid.tolist() == [True, False] and len(beyond.warnings) == 1
    assert f"{SMALL_CLIMB_LIMIT:g}" in beyond.warnings[0]
