"""Tests of rotor_engine.autorotation: vertical autorotation with uniform inflow, §2.7.

Verification values come from the notes' closed forms (P. P. Friedmann, AE 545 §2.7, restated in
docs/physics/axial-flight.md), worked here by hand, never from the code under test; each test names
its source and tolerance.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from rotor_engine.airfoils.models import LinearAirfoil
from rotor_engine.axial import descent
from rotor_engine.axial.autorotation import vertical_autorotation
from rotor_engine.errors import NoSolutionError, OutsideValidityError
from rotor_engine.rotor import Linear, Rotor, linear_twist

MODELS = ("johnson_quartic", "young", "johnson_cubic")
RHO, WEIGHT, A_SLOPE = 1.225, 2.0e4, 5.73
SIGMA = 4 * 0.3 / (math.pi * 5.0)  # b c / (π R)


def notes_rotor(drag=(0.0081, -0.0216, 0.4), stall=None, **geometry):
    """The notes' rotor: constant chord; untwisted, no cut-out unless ``geometry`` says otherwise."""
    return Rotor(radius=5.0, blade_count=4, chord=Linear(0.3, 0.3),
                 airfoil=LinearAirfoil(drag_coefficients=drag, stall_angle=stall), **geometry)


def page_curve(model, x):
    """v/v_h as axial-flight.md §2.5.3 states it (momentum at x >= 0 and x <= -2), coded independently."""
    if x >= 0:
        return -x / 2 + math.sqrt(x * x / 4 + 1)  # Eq. (2.5.51)
    if x <= -2:
        return -x / 2 - math.sqrt(x * x / 4 - 1)  # Eq. (2.5.52)
    if model == "johnson_quartic":
        return 1.15 - 1.125 * x - 1.372 * x**2 - 1.718 * x**3 - 0.655 * x**4
    if model == "young":
        return 1 - x if x >= -1.5 else 7 + 3 * x
    return x * (0.373 * x**2 - 1.991) if x <= -1 else -x / 2 + math.sqrt(x * x / 4 + 1)


def page_lambda(theta, cd0):
    return theta / 3 - math.sqrt((theta / 3) ** 2 + cd0 / (2 * A_SLOPE))  # Eq. (2.7.63) signed


def page_thrust(theta, lam):
    return SIGMA * A_SLOPE / 2 * (theta / 3 - lam / 2)  # Eq. (2.7.62)


# Source: §2.7 at θ₀ = 0 with a constant C_d0: λ = −√(C_d0/(2a)), φ_e = −√(C_d0/a), so x_e = λ/φ_e = 1/√2
# and C_T = (σa/2)(−λ/2) = σ√(aC_d0/32). Tolerance 1e-15 (x_e) and 1e-14 (C_T) relative.
@pytest.mark.parametrize("how", ["constant_polynomial", "override"])
def test_zero_collective_closed_forms_section_2_7(how):
    cd0 = 0.01
    if how == "override":
        result = vertical_autorotation(notes_rotor(), RHO, WEIGHT, 0.0, "young", profile_drag_coefficient=cd0)
    else:
        result = vertical_autorotation(notes_rotor(drag=(cd0, 0.0, 0.0)), RHO, WEIGHT, 0.0, "young")
    assert float(result.equilibrium_station) == pytest.approx(1 / math.sqrt(2), rel=1e-15)
    assert float(result.thrust_coefficient) == pytest.approx(SIGMA * math.sqrt(A_SLOPE * cd0 / 32), rel=1e-14)
    assert float(result.inflow_ratio) == pytest.approx(-math.sqrt(cd0 / (2 * A_SLOPE)), rel=1e-15)
    assert float(result.equilibrium_inflow_angle) == pytest.approx(-math.sqrt(cd0 / A_SLOPE), rel=1e-15)


# Source: §2.7 energy balance, C_Q = 0 ⇒ λC_T = −σC_d0/8 (C_d0 as the result reports it, the notes'
# polynomial at the mean angle of attack). Tolerance: machine precision, 1e-15 relative to σC_d0/8.
@pytest.mark.parametrize("collective_deg", [-1.0, 0.0, 3.0, 6.0, 10.0])
def test_energy_balance_section_2_7(collective_deg):
    result = vertical_autorotation(notes_rotor(), RHO, WEIGHT, math.radians(collective_deg), "young")
    profile = SIGMA * float(result.profile_drag_coefficient) / 8
    assert float(result.inflow_ratio * result.thrust_coefficient) == pytest.approx(-profile, rel=1e-15)
    assert abs(float(result.torque_coefficient)) <= 1e-15 * profile


# Source: Eqs. (2.7.62)-(2.7.64) and T = W (§2.7), and the notes' C_d0 rule (2.2.27) at ᾱ = 6C_T/(σa),
# all evaluated here. Tolerance 1e-13 relative.
@pytest.mark.parametrize("model", MODELS)
def test_closed_forms_eq_2_7_62_to_2_7_64(model):
    theta = math.radians(5.0)
    result = vertical_autorotation(notes_rotor(), RHO, WEIGHT, theta, model)
    cd0 = float(result.profile_drag_coefficient)
    lam, ct = page_lambda(theta, cd0), page_thrust(theta, page_lambda(theta, cd0))
    mean_alpha = 6 * ct / (SIGMA * A_SLOPE)
    assert cd0 == pytest.approx(0.0081 - 0.0216 * mean_alpha + 0.4 * mean_alpha**2, rel=1e-13)
    assert float(result.inflow_ratio) == pytest.approx(lam, rel=1e-13)
    assert float(result.thrust_coefficient) == pytest.approx(ct, rel=1e-13)
    area = math.pi * 25.0
    assert float(result.tip_speed) == pytest.approx(math.sqrt(WEIGHT / (RHO * area * ct)), rel=1e-13)
    assert float(result.net_inflow_ratio) == pytest.approx(lam / math.sqrt(ct / 2), rel=1e-13)  # Eq. (2.7.64)


# Source: the curve of axial-flight.md §2.5.3 re-coded here (page_curve): the descent rate must satisfy
# x + v(x)/v_h = λ/√(C_T/2). Tolerance 1e-9.
@pytest.mark.parametrize("model", MODELS)
def test_descent_rate_lies_on_the_curve(model):
    result = vertical_autorotation(notes_rotor(), RHO, WEIGHT, math.radians(5.0), model)
    v_h = math.sqrt(WEIGHT / (2 * RHO * math.pi * 25.0))
    x = float(result.climb_rate) / v_h
    assert float(result.induced_velocity) / v_h == pytest.approx(page_curve(model, x), abs=1e-12)
    assert x + page_curve(model, x) == pytest.approx(float(result.net_inflow_ratio), abs=1e-9)
    assert result.flight_state == "turbulent_wake" and not result.momentum_valid
    assert float(result.descent_rate) == -float(result.climb_rate) > 0


# Source: Eq. (2.7.65) for the windmill brake state, C_T/2 = (−λ)(v/ΩR) in the signed convention, with
# v/v_h from Eq. (2.5.52). At −2° the net inflow is about −1.32 (< −1): windmill brake. Tolerance 1e-12.
@pytest.mark.parametrize("model", MODELS)
def test_windmill_brake_autorotation_eq_2_7_65(model):
    result = vertical_autorotation(notes_rotor(), RHO, WEIGHT, math.radians(-2.0), model)
    assert result.flight_state == "windmill_brake" and bool(result.momentum_valid)
    lam, ct = float(result.inflow_ratio), float(result.thrust_coefficient)
    assert ct / 2 == pytest.approx(-lam * float(result.induced_velocity) / float(result.tip_speed), rel=1e-12)
    x = float(result.climb_ratio)
    assert float(result.induced_velocity_ratio) == pytest.approx(-x / 2 - math.sqrt(x * x / 4 - 1), rel=1e-12)


# Source: §2.7 stations, x_e = λ/φ_e with φ_e = θ₀/2 − √((θ₀/2)² + C_d0/a) and x_s = −λ/(α_stall − θ₀);
# fractions of the blade x0..x_s, x_s..x_e, x_e..1. Tolerance 1e-13 relative.
@pytest.mark.parametrize("collective_deg, stall_deg, sustainable", [(4.0, 12.0, True), (4.0, 5.0, False)])
def test_blade_regions_section_2_7(collective_deg, stall_deg, sustainable):
    theta, stall = math.radians(collective_deg), math.radians(stall_deg)
    result = vertical_autorotation(notes_rotor(stall=stall), RHO, WEIGHT, theta, "young")
    lam, cd0 = float(result.inflow_ratio), float(result.profile_drag_coefficient)
    phi_e = theta / 2 - math.sqrt((theta / 2) ** 2 + cd0 / A_SLOPE)
    x_e, x_s = lam / phi_e, min(-lam / (stall - theta), 1.0)
    assert float(result.equilibrium_station) == pytest.approx(x_e, rel=1e-13)
    assert float(result.stall_station) == pytest.approx(x_s, rel=1e-13)
    assert float(result.stalled_fraction) == pytest.approx(x_s, rel=1e-13)
    assert float(result.driving_fraction) == pytest.approx(max(x_e - x_s, 0.0), abs=1e-13)
    assert float(result.driven_fraction) == pytest.approx(1 - max(x_e, x_s), abs=1e-13)
    assert bool(result.sustainable) is sustainable
    assert any("40 %" in w for w in result.warnings) is not sustainable


# Source: §2.7 generalised by hand to linear twist θ(x) = θ_r + θ_tw x and cut-out x0 (constant chord):
# energy balance λC_T = −C_d0 σ(1 − x0⁴)/8; in-plane force zero where
# (C_d0 + aλθ_tw)x² + aλθ_r x − aλ² = 0; stall where θ_tw x² + (θ_r − α_s)x − λ = 0.
# Tolerance 1e-12 relative (the engine brackets numerically on the twisted blade).
def test_twisted_blade_with_cutout_generalises_section_2_7():
    twist, x0, stall = math.radians(-8.0), 0.15, math.radians(12.0)
    rotor = notes_rotor(stall=stall, twist=linear_twist(twist), root_cutout=x0)
    theta = math.radians(6.0)
    result = vertical_autorotation(rotor, RHO, WEIGHT, theta, "young")
    lam, ct, cd0 = (float(v) for v in (result.inflow_ratio, result.thrust_coefficient,
                                         result.profile_drag_coefficient))
    assert lam * ct == pytest.approx(-cd0 * SIGMA * (1 - x0**4) / 8, rel=1e-13)
    theta_root = theta - 0.75 * twist
    roots = np.roots([cd0 + A_SLOPE * lam * twist, A_SLOPE * lam * theta_root, -A_SLOPE * lam**2])
    x_e = float(roots[roots.real > 0].real[0])
    assert float(result.equilibrium_station) == pytest.approx(x_e, rel=1e-12)
    roots = np.roots([twist, theta_root - stall, -lam]).real
    x_s = float(roots[(roots > x0) & (roots < 1)][0])
    assert float(result.stall_station) == pytest.approx(x_s, rel=1e-12)
    assert float(result.stalled_fraction) == pytest.approx((x_s - x0) / (1 - x0), rel=1e-12)


# Source: §2.6.1 with C_Q = 0 is §2.7: the engine's partial-power descent at zero power and the
# autorotation's rotor speed must find the same descent rate. Tolerance 1e-9 relative.
@pytest.mark.parametrize("model", MODELS)
def test_power_off_partial_power_matches_autorotation(model):
    rotor = notes_rotor()
    result = vertical_autorotation(rotor, RHO, WEIGHT, math.radians(5.0), model)
    partial = descent.partial_power_descent(rotor, float(result.omega), RHO, WEIGHT, power=0.0, model=model)
    rates = [s.climb_rate for s in partial.solutions]
    assert min(abs(r - float(result.climb_rate)) for r in rates) <= 1e-9 * abs(float(result.climb_rate))


def test_quartic_gap_has_no_autorotation():
    # With C_d0 = 0.01 at θ₀ = −0.9°, Eqs. (2.7.62)-(2.7.64) give (V_c + v)/v_h in (−1, −0.824): inside the
    # quartic's jump at x = −2 (1.176 fit vs 1 momentum), where no climb ratio satisfies the balance.
    theta, cd0 = math.radians(-0.9), 0.01
    lam = page_lambda(theta, cd0)
    assert -1.0 < lam / math.sqrt(page_thrust(theta, lam) / 2) < -0.824
    with pytest.raises(NoSolutionError, match="jumps at x = -2"):
        vertical_autorotation(notes_rotor(), RHO, WEIGHT, theta, profile_drag_coefficient=cd0)
    young = vertical_autorotation(notes_rotor(), RHO, WEIGHT, theta, "young", profile_drag_coefficient=cd0)
    assert young.flight_state == "turbulent_wake"


def test_no_profile_drag_means_no_autorotation():
    with pytest.raises(OutsideValidityError, match="C_d0 <= 0"):
        vertical_autorotation(notes_rotor(drag=(0.0, 0.0, 0.0)), RHO, WEIGHT, 0.05)


def test_sweep_equals_pointwise():
    collectives = np.radians([1.0, 4.0, 8.0])
    sweep = vertical_autorotation(notes_rotor(stall=0.2), RHO, WEIGHT, collectives)
    for i, theta in enumerate(collectives):
        point = vertical_autorotation(notes_rotor(stall=0.2), RHO, WEIGHT, theta)
        assert sweep.descent_rate[i] == pytest.approx(float(point.descent_rate), rel=1e-14)
        assert sweep.equilibrium_station[i] == pytest.approx(float(point.equilibrium_station), rel=1e-14)


@settings(max_examples=40, deadline=None)
@given(collective=st.floats(math.radians(-1.0), math.radians(12.0)))
def test_property_regions_partition_the_blade(collective):
    result = vertical_autorotation(notes_rotor(stall=math.radians(14.0)), RHO, WEIGHT, collective, "young")
    total = result.stalled_fraction + result.driving_fraction + result.driven_fraction
    assert float(total) == pytest.approx(1.0, abs=1e-12)
    assert 0 < float(result.equilibrium_station) < 1 and float(result.inflow_ratio) < 0
    assert result.flight_state in ("turbulent_wake", "windmill_brake")
    assert bool(result.sustainable) == (float(result.stalled_fraction) <= 0.40)


def test_a_tip_speed_past_the_compressible_limit_is_flagged_by_both_methods():
    """T = W fixes ΩR = √(W/(ρ A C_T)), §2.7: a weight 100× heavier needs a 10× faster tip. Flagged beyond
    FAST_TIP_SPEED, where the tip is supersonic and these incompressible models stop holding."""
    from rotor_engine.axial.autorotation import FAST_TIP_SPEED
    from rotor_engine.axial.bemt_autorotation import bemt_autorotation

    for solve in (vertical_autorotation, bemt_autorotation):
        light = solve(notes_rotor(), RHO, WEIGHT, math.radians(2.0), "young")
        heavy = solve(notes_rotor(), RHO, 100.0 * WEIGHT, math.radians(2.0), "young")
        light_tip, heavy_tip = np.ravel(light.tip_speed)[0], np.ravel(heavy.tip_speed)[0]
        assert heavy_tip == pytest.approx(10.0 * light_tip, rel=1e-6)
        assert light_tip < FAST_TIP_SPEED < heavy_tip
        flagged = [w for w in heavy.warnings if "compressibility" in w]
        assert len(flagged) == 1 and not any("compressibility" in w for w in light.warnings), solve.__name__
