"""Tests of rotor_engine.descent: the induced velocity over every axial state, §2.5.3, §2.6, §2.6.1.

Verification values come from the notes (P. P. Friedmann, AE 545, restated in
docs/physics/axial-flight.md) and from closed forms worked here by hand, never from the code under
test; each test names its source and tolerance. The empirical curves are re-coded below from the
physics page (Johnson's quartic and cubic, Young's lines) so that substitution checks are independent.
"""

from __future__ import annotations

import math
import typing

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from rotor_engine.airfoils.models import LinearAirfoil
from rotor_engine.axial import blade_element, descent
from rotor_engine.errors import NoSolutionError, OutsideValidityError, RotorEngineError
from rotor_engine.inflow import induced_velocity, momentum
from rotor_engine.rotor import Linear, Rotor, linear_twist, tapered_chord

MODELS = ("johnson_quartic", "young", "johnson_cubic")
RHO = 1.225


# --- the physics page's curves, coded independently of the engine ----------------------------------

def page_climb(x):
    return -x / 2 + math.sqrt(x * x / 4 + 1)  # Eq. (2.5.51) solved for v/v_h


def page_windmill(x):
    return -x / 2 - math.sqrt(x * x / 4 - 1)  # Eq. (2.5.52) solved for v/v_h


def page_curve(model, x):
    """v/v_h as axial-flight.md §2.5.3 states it (momentum at x >= 0 and x <= -2)."""
    if x >= 0:
        return page_climb(x)
    if x <= -2:
        return page_windmill(x)
    if model == "johnson_quartic":
        return 1.15 - 1.125 * x - 1.372 * x**2 - 1.718 * x**3 - 0.655 * x**4
    if model == "young":
        return 1 - x if x >= -1.5 else 7 + 3 * x
    return x * (0.373 * x**2 - 1.991) if x <= -1 else page_climb(x)  # cubic; climb formula continued


def untwisted_rotor(**airfoil):
    """Constant chord, no twist, no cut-out: the notes' rotor, so σC_d0/8 and (σa/2)(θ/3 − λ/2) hold."""
    return Rotor(radius=5.0, blade_count=4, chord=Linear(0.3, 0.3), airfoil=LinearAirfoil(**airfoil))


def notes_cd0(alpha):
    return 0.0081 - 0.0216 * alpha + 0.4 * alpha**2  # Eq. (2.2.27)


# --- momentum branches --------------------------------------------------------------------------------

# Source: Eq. (2.5.51), v/v_h = -x/2 + sqrt(x^2/4 + 1): (sqrt(17)-1)/4, (sqrt(5)-1)/2, sqrt(2)-1.
# Tolerance: 5e-6 absolute (the values are quoted to 5 decimals).
@pytest.mark.parametrize("x, expected", [(0.5, 0.78078), (1.0, 0.61803), (2.0, 0.41421)])
@pytest.mark.parametrize("model", MODELS)
def test_momentum_climb_eq_2_5_51(model, x, expected):
    result = induced_velocity.induced_velocity_ratio(x, model)
    assert result.induced_velocity_ratio == pytest.approx(expected, abs=5e-6)
    assert result.branch == "momentum_climb" and result.flight_state == "normal_working"
    assert bool(result.momentum_valid)


# Source: Eq. (2.5.52), v/v_h = -x/2 - sqrt(x^2/4 - 1): 1, 1.25 - 0.75, 1.5 - sqrt(1.25), 2 - sqrt(3).
# Tolerance: 5e-6 absolute (5 decimals).
WINDMILL_CASES = [(-2.0, 1.0), (-2.5, 0.5), (-3.0, 0.38197), (-4.0, 0.26795)]


@pytest.mark.parametrize("x, expected", WINDMILL_CASES)
def test_windmill_brake_momentum_eq_2_5_52(x, expected):
    assert induced_velocity.windmill_brake_induced_velocity_ratio(x) == pytest.approx(expected, abs=5e-6)


@pytest.mark.parametrize("x, expected", WINDMILL_CASES)
@pytest.mark.parametrize("model", MODELS)
def test_every_model_uses_windmill_brake_momentum_at_and_below_minus_2(model, x, expected):
    result = induced_velocity.induced_velocity_ratio(x, model)
    assert result.induced_velocity_ratio == pytest.approx(expected, abs=5e-6)
    assert result.branch == "momentum_windmill_brake" and result.flight_state == "windmill_brake"


# Source: Eq. (2.5.52) in the notes' product form (x + v/v_h)(v/v_h) = -1 (Fig. 2.21 discussion);
# far descent v -> v_h^2/|V_c|. Tolerance: 1e-12 relative (cancellation-free form).
@pytest.mark.parametrize("x", [-2.0, -2.000001, -5.0, -1e3, -1e8])
def test_windmill_brake_product_form_and_far_limit(x):
    r = float(induced_velocity.windmill_brake_induced_velocity_ratio(x))
    assert (x + r) * r == pytest.approx(-1.0, rel=1e-12)
    if x < -1e3:
        assert r == pytest.approx(1.0 / abs(x), rel=1e-12)


def test_windmill_brake_refuses_the_vortex_ring():
    with pytest.raises(OutsideValidityError, match="climb_ratio <= -2"):
        induced_velocity.windmill_brake_induced_velocity_ratio(-1.9)


# --- the empirical curves ---------------------------------------------------------------------------

# Source: axial-flight.md §2.5.3 (Johnson's quartic, kappa = 1.15): 1.15 + 1.125 - 1.372 + 1.718 - 0.655.
# Tolerance: 1e-12 absolute.
def test_johnson_quartic_at_minus_1():
    result = induced_velocity.induced_velocity_ratio(-1.0, "johnson_quartic")
    assert result.induced_velocity_ratio == pytest.approx(1.9660, abs=1e-12)
    assert result.branch == "johnson_quartic" and not result.momentum_valid


# Source: axial-flight.md §2.5.3, ideal autorotation x + v/v_h = 0: quartic ~ -1.82 (-1.821), Young
# -1.75 exactly (7 + 4x = 0), cubic ~ -1.63 (x^2 = 0.991/0.373). Tolerance: the page's quoted digits
# (5e-4), plus an independent closed form / polynomial root to 1e-12 where one exists.
def _quartic_autorotation_root():
    roots = np.roots([-0.655, -1.718, -1.372, 1.0 - 1.125, 1.15])  # x + quartic(x) = 0
    real = roots[np.abs(roots.imag) < 1e-12].real
    return float(real[(real > -2) & (real < -1)][0])


@pytest.mark.parametrize("model, page_value, exact", [
    ("johnson_quartic", -1.821, _quartic_autorotation_root()),
    ("young", -1.75, -1.75),
    ("johnson_cubic", -1.63, -math.sqrt(0.991 / 0.373)),
])
def test_ideal_autorotation_point_axial_flight_2_5_3(model, page_value, exact):
    x = induced_velocity.ideal_autorotation_ratio(model)
    assert x == pytest.approx(page_value, abs=5e-4)
    assert x == pytest.approx(exact, abs=1e-12)
    assert x + page_curve(model, x) == pytest.approx(0.0, abs=1e-12)


# Source: axial-flight.md §2.5.3 — Young's curve "meets both momentum branches"; the cubic is
# "continuous with both momentum branches" (0.998 at x = -2 with the published 3-digit coefficients;
# at x = -1 it meets the climb formula continued, 1.618 vs (1 + sqrt 5)/2). The quartic includes
# kappa and jumps by 0.15 at x = 0 and 0.176 at x = -2. Tolerance: stated per case.
@pytest.mark.parametrize("model, at, left, right, tolerance", [
    ("young", 0.0, 1.0, 1.0, 1e-8),  # slope * h
    ("young", -1.5, 2.5, 2.5, 1e-8),
    ("young", -2.0, 1.0, 1.0, 1e-4),  # momentum side has infinite slope: sqrt(1e-9) ~ 3e-5
    ("johnson_cubic", 0.0, 1.0, 1.0, 1e-8),
    ("johnson_cubic", -1.0, 1.618, (1 + math.sqrt(5)) / 2, 1e-6),
    ("johnson_cubic", -2.0, 1.0, 0.998, 1e-4),
    ("johnson_quartic", 0.0, 1.15, 1.0, 1e-6),
    ("johnson_quartic", -2.0, 1.0, 1.176, 1e-4),
])
def test_values_either_side_of_each_breakpoint(model, at, left, right, tolerance):
    h = 1e-9
    below = float(induced_velocity.induced_velocity_ratio(at - h, model).induced_velocity_ratio)
    above = float(induced_velocity.induced_velocity_ratio(at + h, model).induced_velocity_ratio)
    assert below == pytest.approx(left, abs=tolerance)
    assert above == pytest.approx(right, abs=tolerance)


@pytest.mark.parametrize("model", MODELS)
def test_continuity_claims_hold_at_their_breakpoints(model):
    record = induced_velocity.INDUCED_VELOCITY_MODELS[model]
    for claim in record.continuity:
        h = 1e-12
        jump = abs(float(record.ratio(claim.climb_ratio + h)) - float(record.ratio(claim.climb_ratio - h)))
        assert jump <= claim.tolerance + 1e-5, claim  # 1e-5 covers sqrt(h) at the windmill-brake side


@pytest.mark.parametrize("model", MODELS)
@pytest.mark.parametrize("x", [-3.7, -2.0, -1.99, -1.8, -1.5, -1.2, -1.0, -0.6, -0.01, 0.0, 0.4, 2.5])
def test_model_matches_the_physics_page_formula(model, x):
    assert float(induced_velocity.induced_velocity_ratio(x, model).induced_velocity_ratio) == pytest.approx(
        page_curve(model, x), abs=1e-13)


# --- hypothesis: continuity and state labels ---------------------------------------------------------

def _breakpoints_without_claim(model):
    record = induced_velocity.INDUCED_VELOCITY_MODELS[model]
    claimed = {c.climb_ratio for c in record.continuity}
    return [b for b in (-2.0, 0.0, *(p.upper for p in record.pieces)) if b not in claimed]


@settings(max_examples=200, deadline=None)
@given(model=st.sampled_from(MODELS), x=st.floats(-4.0, 3.0), step=st.floats(1e-12, 1e-3))
def test_property_continuous_where_the_model_claims_it(model, x, step):
    # Hoelder bound: slopes <= 5 on every piece, sqrt singularity at x = -2 on the momentum side.
    record = induced_velocity.INDUCED_VELOCITY_MODELS[model]
    assume(not any(x <= b <= x + step for b in _breakpoints_without_claim(model)))
    allowed = 5.0 * step + 2.0 * math.sqrt(step) + sum(
        c.tolerance for c in record.continuity if x <= c.climb_ratio <= x + step)
    values = induced_velocity.induced_velocity_ratio([x, x + step], model).induced_velocity_ratio
    assert abs(values[1] - values[0]) <= allowed


@settings(max_examples=300, deadline=None)
@given(model=st.sampled_from(MODELS), x=st.floats(-6.0, 4.0))
def test_property_state_labels_follow_the_x_ranges(model, x):
    # Boundaries (descent module docstring): x >= 0 normal working, x <= -2 windmill brake, and in
    # between turbulent wake from -2 up to the model's ideal-autorotation point, vortex ring above it.
    x_ai = induced_velocity.ideal_autorotation_ratio(model)
    assume(abs(x - x_ai) > 1e-9)
    result = induced_velocity.induced_velocity_ratio(x, model)
    expected = ("normal_working" if x >= 0 else "windmill_brake" if x <= -2
                else "turbulent_wake" if x < x_ai else "vortex_ring")
    assert result.flight_state == expected
    assert bool(result.momentum_valid) == (expected in ("normal_working", "windmill_brake"))
    assert (result.net_inflow_ratio <= 0) == (x < x_ai) or expected == "windmill_brake"


@settings(max_examples=50, deadline=None)
@given(model=st.sampled_from(MODELS), x=st.lists(st.floats(-5.0, 3.0), min_size=1, max_size=20))
def test_property_sweep_equals_pointwise(model, x):
    sweep = induced_velocity.induced_velocity_ratio(x, model)
    for i, xi in enumerate(x):
        point = induced_velocity.induced_velocity_ratio(xi, model)
        assert sweep.induced_velocity_ratio[i] == point.induced_velocity_ratio
        assert sweep.flight_state[i] == point.flight_state and sweep.branch[i] == point.branch


# --- universal curve -----------------------------------------------------------------------------------

@pytest.mark.parametrize("model", MODELS)
def test_universal_curve_default_range(model):
    curve = induced_velocity.universal_curve(model)
    assert curve.climb_ratio[0] == -4.0 and curve.climb_ratio[-1] == 3.0 and curve.climb_ratio.size == 701
    assert set(curve.flight_state) == set(induced_velocity.FLIGHT_STATES)
    np.testing.assert_array_equal(curve.momentum_valid, (curve.climb_ratio >= 0) | (curve.climb_ratio <= -2))


def test_registry_keys_match_the_api_literal():
    names = typing.get_args(induced_velocity.InducedVelocityModelName)
    assert set(names) == set(induced_velocity.INDUCED_VELOCITY_MODELS)
    assert set(MODELS) == set(induced_velocity.INDUCED_VELOCITY_MODELS)


def test_universal_curve_rejects_bad_ranges():
    with pytest.raises(OutsideValidityError, match="x_min < x_max"):
        induced_velocity.universal_curve("young", x_min=1.0, x_max=0.0)
    with pytest.raises(RotorEngineError, match="unknown induced-velocity model"):
        induced_velocity.universal_curve("glauert")


# --- dimensional helpers -------------------------------------------------------------------------------

LBF, FT, SLUG_FT3 = 4.4482216152605, 0.3048, 14.59390294 / 0.3048**3
T_LBF, A_FT2 = 2000.0, 200.0  # a disk loading of 10 lbf/ft^2


def _si_disk():
    thrust = T_LBF * LBF
    radius = math.sqrt(A_FT2 * FT**2 / math.pi)
    return thrust, radius, 0.0023769 * SLUG_FT3  # rho_0 = 0.0023769 slug/ft^3


# Source: notes Eq. (2.5.50), "29.0 sqrt(T/A) ft/s" at sea level (T lbf, A ft^2). Tolerance 1e-3 relative
# (the notes round 29.0074 to 29.0).
def test_minimum_windmill_brake_descent_notes_eq_2_5_50():
    rate = induced_velocity.minimum_windmill_brake_descent_rate(*_si_disk()) / FT
    assert rate == pytest.approx(29.0 * math.sqrt(T_LBF / A_FT2), rel=1e-3)


# Source: notes Eq. (2.6.61), parachute C_D = 1.4: "24.5 sqrt(T/A) ft/s". Tolerance 1e-3 relative.
def test_parachute_descent_notes_eq_2_6_61():
    rate = induced_velocity.parachute_descent_rate(*_si_disk()) / FT
    assert rate == pytest.approx(24.5 * math.sqrt(T_LBF / A_FT2), rel=1e-3)


# Source: notes Eq. (2.6.60), 1.72 v_h "= 25 sqrt(T/A) ft/s". Tolerance 3e-3 relative (24.95 quoted as 25).
def test_turbulent_wake_descent_notes_eq_2_6_60():
    rate = induced_velocity.turbulent_wake_descent_rate(*_si_disk()) / FT
    assert rate == pytest.approx(25.0 * math.sqrt(T_LBF / A_FT2), rel=3e-3)


# Source: §1.1/§2.3 momentum: the engine's own climb momentum module must agree in climb; P = T(V_c + v).
# Tolerance 1e-12 relative.
def test_axial_induced_velocity_agrees_with_momentum_module_in_climb():
    thrust, climb = np.array([5e3, 2e4, 4e4]), np.array([0.0, 3.0, 12.0])
    ours = induced_velocity.axial_induced_velocity(thrust, 4.0, RHO, climb)
    ref = momentum.axial_momentum(thrust, 4.0, RHO, climb)
    np.testing.assert_allclose(ours.induced_velocity, ref.induced_velocity, rtol=1e-12)
    np.testing.assert_allclose(ours.ideal_power, ref.ideal_power, rtol=1e-12)
    np.testing.assert_allclose(ours.far_wake_velocity, ref.far_wake_velocity, rtol=1e-12)


@pytest.mark.parametrize("model", MODELS)
def test_axial_induced_velocity_in_descent(model):
    thrust, radius = 2e4, 4.0
    v_h = math.sqrt(thrust / (2 * RHO * math.pi * radius**2))  # Eq. (1.1.8)
    climb = np.array([-3.0, -1.8, -1.0, -0.3]) * v_h
    result = induced_velocity.axial_induced_velocity(thrust, radius, RHO, climb, model)
    expected = [page_curve(model, x) * v_h for x in climb / v_h]
    np.testing.assert_allclose(result.induced_velocity, expected, rtol=1e-12)
    np.testing.assert_allclose(result.ideal_power, thrust * (climb + result.induced_velocity), rtol=1e-12)
    assert result.ideal_power[0] < 0  # windmill brake: the rotor takes energy from the air
    assert np.isfinite(result.far_wake_velocity[0]) and np.all(np.isnan(result.far_wake_velocity[1:]))


# --- inverse of the curve --------------------------------------------------------------------------

# Source: independent polynomial roots (numpy.roots) of x + quartic(x) = s and the climb closed form
# x = s - 1/s from (x + v/v_h) v/v_h = 1. s = 1.152 lies just under the quartic's bump near x = -0.05
# (max 1.15303), so the vortex ring gives two roots and climb one. Tolerance 1e-10 absolute.
def test_vortex_ring_gives_several_roots_quartic():
    s = 1.152
    roots = np.roots([-0.655, -1.718, -1.372, 1.0 - 1.125, 1.15 - s])
    real = np.sort(roots[np.abs(roots.imag) < 1e-9].real)
    vortex = real[(real > -2) & (real < 0)]
    result = induced_velocity.solve_net_inflow(s, "johnson_quartic")
    np.testing.assert_allclose(result.climb_ratios, [*vortex, s - 1 / s], atol=1e-10)
    assert result.flight_states == ("vortex_ring", "vortex_ring", "normal_working")


@pytest.mark.parametrize("model", MODELS)
@pytest.mark.parametrize("s", [1.3, 0.999, 0.4, -0.25, -0.95, -1.0, -1.5, -4.0])
def test_every_solution_satisfies_the_target_by_substitution(model, s):
    result = induced_velocity.solve_net_inflow(s, model)
    for x, r in zip(result.climb_ratios, result.induced_velocity_ratios, strict=False):
        assert r == pytest.approx(page_curve(model, x), abs=1e-12)
        assert x + page_curve(model, x) == pytest.approx(s, abs=1e-9)
    if model == "johnson_quartic" and -1 < s < -0.824:
        assert not result.success and "jumps at x = -2" in result.message
    else:
        assert result.success


# Source: Young's curve, x + v/v_h = x + (1 - x) = 1 on -1.5 <= x <= 0 (axial-flight.md §2.5.3).
def test_young_curve_is_flat_at_hover_net_inflow():
    result = induced_velocity.solve_net_inflow(1.0, "young")
    assert result.intervals == ((-1.5, 0.0),) and result.climb_ratios.size == 0 and result.success


# --- partial-power descent, §2.6.1 -------------------------------------------------------------------

def _hover_coefficients(rotor, omega, weight):
    """C_T, σC_d0/8 and C_Q in hover from Eqs. (2.2.25), (2.2.27) (untwisted, constant chord, x0 = 0)."""
    tip = omega * rotor.radius
    ct = weight / (RHO * rotor.disk_area * tip**2)
    sigma, a = 4 * 0.3 / (math.pi * 5.0), 5.73
    cq0 = sigma * notes_cd0(6 * ct / (sigma * a)) / 8
    return ct, cq0, RHO * rotor.disk_area * tip**3


# Source: Eqs. (2.6.58)-(2.6.59) evaluated here by hand; the curve from axial-flight.md §2.5.3.
# Half hover power lies between autorotation and hover. Tolerance 1e-9 on x + v/v_h.
@pytest.mark.parametrize("model", MODELS)
def test_partial_power_solutions_satisfy_eq_2_6_59(model):
    rotor, omega, weight = untwisted_rotor(), 40.0, 3.0e4
    ct, cq0, scale = _hover_coefficients(rotor, omega, weight)
    power = 0.5 * (ct**1.5 / math.sqrt(2) + cq0) * scale
    target = ((power / scale - cq0) / ct) / math.sqrt(ct / 2)  # Eqs. (2.6.58)-(2.6.59)
    v_h = math.sqrt(weight / (2 * RHO * rotor.disk_area))
    result = descent.partial_power_descent(rotor, omega, RHO, weight, power=power, model=model)
    assert result.net_inflow_ratio == pytest.approx(target, rel=1e-12)
    assert result.success and len(result.solutions) >= 1
    for solution in result.solutions:
        x = solution.climb_rate / v_h
        assert solution.induced_velocity / v_h == pytest.approx(page_curve(model, x), abs=1e-12)
        assert x + page_curve(model, x) == pytest.approx(target, abs=1e-9)
        assert solution.descent_rate == -solution.climb_rate > 0
        assert solution.flight_state == "vortex_ring" and not solution.momentum_valid


def test_partial_power_above_hover_can_give_three_states_quartic():
    # s = 1.152: see test_vortex_ring_gives_several_roots_quartic (numpy.roots source).
    rotor, omega, weight = untwisted_rotor(), 40.0, 3.0e4
    ct, cq0, scale = _hover_coefficients(rotor, omega, weight)
    power = (1.152 * math.sqrt(ct / 2) * ct + cq0) * scale
    result = descent.partial_power_descent(rotor, omega, RHO, weight, power=power)
    assert [s.flight_state for s in result.solutions] == ["vortex_ring", "vortex_ring", "normal_working"]


# Source: the engine's uniform-inflow BET hover power (blade_element, Eq. 2.2.25): with hover power the
# rotor can hover, V_c = 0 (Young: every -1.5 v_h <= V_c <= 0). Tolerance 1e-6 m/s.
@pytest.mark.parametrize("model", MODELS)
def test_full_hover_power_gives_hover(model):
    rotor, omega, weight = untwisted_rotor(), 40.0, 3.0e4
    hover = blade_element.uniform_inflow_bet(rotor, omega, RHO, thrust=weight)
    result = descent.partial_power_descent(rotor, omega, RHO, weight, power=float(hover.power), model=model)
    rates = [s.climb_rate for s in result.solutions]
    in_interval = any(lo - 1e-6 <= 0.0 <= hi + 1e-6 for lo, hi in result.climb_rate_intervals)
    assert in_interval or min(abs(r) for r in rates) < 1e-6
    assert result.power == pytest.approx(result.hover_power, rel=1e-12)


def test_partial_power_reports_no_solution_in_the_quartic_gap():
    rotor, omega, weight = untwisted_rotor(), 40.0, 3.0e4
    ct, cq0, scale = _hover_coefficients(rotor, omega, weight)
    power = (-0.9 * math.sqrt(ct / 2) * ct + cq0) * scale  # s = -0.9: between -1 and -0.824
    result = descent.partial_power_descent(rotor, omega, RHO, weight, power=power)
    assert not result.success and result.solutions == () and "no axial equilibrium" in result.message


# --- blade element theory in descent, §2.6 ------------------------------------------------------------

def twisted_rotor():
    return Rotor(radius=5.0, blade_count=4, chord=tapered_chord(0.3, 0.8), twist=linear_twist(-0.14),
                 root_cutout=0.15)


# Source: the engine's uniform-inflow BET for hover and climb (blade_element, Eqs. 2.1.14, 2.2.17), which
# solves the momentum closure as a quadratic. Tolerance 1e-12 relative.
@pytest.mark.parametrize("model", MODELS)
def test_descent_bet_reproduces_uniform_bet_in_climb_and_hover(model):
    rotor, omega = twisted_rotor(), 40.0
    collective, climb = np.radians([8.0, 8.0, 10.0, 12.0]), np.array([0.0, 2.0, 5.0, 12.0])
    ours = descent.descent_bet(rotor, omega, RHO, collective=collective, climb_rate=climb, model=model)
    ref = blade_element.uniform_inflow_bet(rotor, omega, RHO, collective=collective, climb_rate=climb)
    for name in ("thrust_coefficient", "inflow_ratio", "torque_coefficient", "power", "induced_velocity"):
        np.testing.assert_allclose(getattr(ours, name), getattr(ref, name), rtol=1e-12, err_msg=name)
    assert np.all(ours.flight_state == "normal_working")


# Source: Eqs. (2.6.56) and (2.5.48) combined by hand for an untwisted rotor:
# (σa/2)(θ/3 − λ/2) = −2λ(λ − λ_c), i.e. 2λ² − (2λ_c + σa/4)λ + σaθ/6 = 0, physical root with
# v/v_h <= 1. Tolerance 1e-10 relative.
@pytest.mark.parametrize("model", MODELS)
def test_descent_bet_reproduces_windmill_brake_momentum(model):
    rotor, omega, theta, climb = untwisted_rotor(), 40.0, np.radians(2.0), -45.0
    sigma, a, tip = 4 * 0.3 / (math.pi * 5.0), 5.73, 40.0 * 5.0
    lam_c = climb / tip
    b, c = 2 * lam_c + sigma * a / 4, sigma * a * theta / 6
    roots = [(b + sign * math.sqrt(b * b - 8 * c)) / 4 for sign in (1, -1)]
    physical = [lam for lam in roots if 0 < lam - lam_c <= math.sqrt(-2 * lam * (lam - lam_c) / 2) + 1e-15]
    result = descent.descent_bet(rotor, omega, RHO, collective=theta, climb_rate=climb, model=model)
    assert result.flight_state == "windmill_brake" and bool(result.momentum_valid)
    assert float(result.inflow_ratio) == pytest.approx(physical[0], rel=1e-10)
    assert float(result.thrust_coefficient) == pytest.approx(-2 * physical[0] * (physical[0] - lam_c), rel=1e-10)


@pytest.mark.parametrize("model", MODELS)
def test_descent_bet_flags_vortex_ring_points(model):
    rotor, omega = untwisted_rotor(), 40.0
    result = descent.descent_bet(rotor, omega, RHO, collective=np.radians(8.0), climb_rate=-8.0, model=model)
    assert result.flight_state == "vortex_ring" and not result.momentum_valid
    assert any("vortex ring" in w for w in result.warnings)
    # BET by substitution, Eq. (2.6.56): C_T = (σa/2)(θ/3 − λ/2)
    sigma = 4 * 0.3 / (math.pi * 5.0)
    assert float(result.thrust_coefficient) == pytest.approx(
        sigma * 5.73 / 2 * (np.radians(8.0) / 3 - float(result.inflow_ratio) / 2), rel=1e-12)


def test_descent_bet_quartic_jump_has_no_equilibrium():
    # x = -2 with the quartic: v/v_h jumps from 1 (momentum) to 1.176 (fit); at 2 deg the balance falls
    # in the jump for -28.5 <= V_c <= -26 m/s (regression: found by sweeping V_c in 0.5 m/s steps);
    # Young's continuous curve gives an equilibrium there, close to x = -2.
    rotor = untwisted_rotor()
    young = descent.descent_bet(rotor, 40.0, RHO, collective=np.radians(2.0), climb_rate=-27.0, model="young")
    assert -2.1 < float(young.climb_ratio) < -1.9
    with pytest.raises(NoSolutionError, match="jump of the johnson_quartic curve"):
        descent.descent_bet(rotor, 40.0, RHO, collective=np.radians(2.0), climb_rate=-27.0)


def test_descent_bet_needs_positive_thrust():
    with pytest.raises(OutsideValidityError, match="no positive thrust"):
        descent.descent_bet(untwisted_rotor(), 40.0, RHO, collective=-0.2, climb_rate=5.0)


# --- vertical envelope ---------------------------------------------------------------------------------

# Source: the engine's uniform-inflow BET at T = W in hover and climb (blade_element). Tolerance 1e-12.
def test_envelope_matches_uniform_bet_in_climb():
    rotor, omega, weight = twisted_rotor(), 40.0, 3.0e4
    climb = np.array([0.0, 4.0, 10.0])
    env = descent.vertical_envelope(rotor, omega, RHO, weight, climb)
    ref = blade_element.uniform_inflow_bet(rotor, omega, RHO, thrust=weight, climb_rate=climb)
    np.testing.assert_allclose(env.collective, ref.collective, rtol=1e-12)
    np.testing.assert_allclose(env.power, ref.power, rtol=1e-12)


@pytest.mark.parametrize("model", MODELS)
def test_envelope_round_trips_through_descent_bet(model):
    rotor, omega, weight = twisted_rotor(), 40.0, 3.0e4
    v_h = math.sqrt(weight / (2 * RHO * rotor.disk_area))
    # off the breakpoints: exactly at x = -2 the cubic (0.998 vs 1) has a second equilibrium 0.05 % away
    climb = (np.linspace(-3.5, 2.0, 56) + 0.0123) * v_h
    env = descent.vertical_envelope(rotor, omega, RHO, weight, climb, model)
    back = descent.descent_bet(rotor, omega, RHO, collective=env.collective, climb_rate=climb, model=model)
    np.testing.assert_allclose(back.thrust, weight, rtol=1e-10)
    np.testing.assert_allclose(env.power, env.induced_power + env.climb_power + env.profile_power, rtol=1e-12)
    np.testing.assert_array_equal(env.flight_state, back.flight_state)


# Source: axial-flight.md §2.5.3, ideal autorotation (V_c + v = 0) is the turbulent wake's own point
# ("a flow state for ideal autorotation"); far climb and descent follow v -> v_h^2/|V_c| (Eqs. 2.5.51-52).
@pytest.mark.parametrize("model", MODELS)
def test_ideal_autorotation_is_labelled_turbulent_wake_and_extremes_are_finite(model):
    result = induced_velocity.solve_net_inflow(0.0, model)
    assert result.flight_states == ("turbulent_wake",)
    far = induced_velocity.induced_velocity_ratio([-1e300, 1e300], model).induced_velocity_ratio
    np.testing.assert_allclose(far, [1e-300, 1e-300], rtol=1e-12)


# κ applies where momentum theory holds only: Johnson's quartic already contains κ = 1.15 (axial-flight.md
# §2.5.3), so with κ = 1.15 the induced power at x = −0 (curve: 1.15 v_h) equals κ T v_h at x = +0.
def test_induced_power_factor_not_applied_twice_in_the_empirical_region():
    from rotor_engine.inflow.induced_velocity import axial_flight

    r = axial_flight([1e4, 1e4], 4.0, 1.225, [1e-9, -1e-9], "johnson_quartic", induced_power_factor=1.15)
    hover = 1.15 * 1e4 * r.states.hover_induced_velocity[0]
    np.testing.assert_allclose(r.performance.induced_power, hover, rtol=1e-6)


def test_the_model_literal_is_the_registrys_keys():
    assert typing.get_args(induced_velocity.InducedVelocityModelName) == tuple(induced_velocity.INDUCED_VELOCITY_MODELS)
