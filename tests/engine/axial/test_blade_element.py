"""Uniform-inflow blade element theory against the notes' closed forms (§2.1–2.4).

Sources (all evaluated independently of the engine, with the formulas written out below):
- Issue 2 reference: σ = 0.1, a = 5.73, θ₀ = 12° at the root with −8° twist (θ_0.75 = 6°), hover:
  C_T = 0.0037762, λ = 0.043452 (printed to 5 significant digits).
- Eq. (2.2.24) hover quadratic, Eq. (2.2.25) hover torque, Eq. (2.2.26) figure of merit, the inverse
  θ₀ = 6C_T/(σa) + (3/2)√(C_T/2), §2.4 Betz effective radius with root cut-out.
Tolerance: 1e-9 relative for closed forms, the printed digits for the reference values.
"""

import numpy as np
import pytest

from rotor_engine.airfoils.models import LinearAirfoil
from rotor_engine.axial.blade_element import uniform_inflow_bet
from rotor_engine.errors import OutsideValidityError, RotorEngineError
from rotor_engine.rotor import Rotor, linear_twist, tapered_chord

SIGMA, A, BLADES, RADIUS, OMEGA, RHO = 0.1, 5.73, 4, 8.0, 25.0, 1.225
CHORD = SIGMA * np.pi * RADIUS / BLADES
CONSTANT_DRAG = (0.01, 0.0, 0.0)


def make_rotor(twist_deg=0.0, root_cutout=0.0, drag=CONSTANT_DRAG, blades=BLADES):
    chord = SIGMA * np.pi * RADIUS / blades
    return Rotor(RADIUS, blades, tapered_chord(chord), linear_twist(np.radians(twist_deg)), root_cutout,
                 LinearAirfoil(A, drag))


def test_issue2_reference_twisted_blade_hover():
    r = uniform_inflow_bet(make_rotor(-8.0), OMEGA, RHO, collective=np.radians(6.0))
    assert r.thrust_coefficient == pytest.approx(0.0037762, abs=5e-8)
    assert r.inflow_ratio == pytest.approx(0.043452, abs=5e-7)


@pytest.mark.parametrize("theta_deg", [2.0, 6.0, 10.0, 14.0])
def test_hover_quadratic_eq_2_2_24(theta_deg):
    theta, sa = np.radians(theta_deg), SIGMA * A
    roots = np.roots([1.0, -(sa**2 / 4) * (4 * theta / (3 * sa) + 1 / 8), sa**2 * theta**2 / 36])
    valid = [c for c in roots.real if theta / 3 - 2 * c / sa >= 0]  # the notes' root selection
    assert len(valid) == 1
    r = uniform_inflow_bet(make_rotor(), OMEGA, RHO, collective=theta)
    assert r.thrust_coefficient == pytest.approx(valid[0], rel=1e-9)


def test_hover_torque_and_figure_of_merit_eqs_2_2_25_2_2_26():
    r = uniform_inflow_bet(make_rotor(), OMEGA, RHO, collective=np.radians(8.0))
    ct = r.thrust_coefficient
    cq = SIGMA * 0.01 / 8 + ct**1.5 / np.sqrt(2)
    assert r.torque_coefficient == pytest.approx(cq, rel=1e-9)
    assert r.power_coefficient == pytest.approx(cq, rel=1e-9)
    assert r.figure_of_merit == pytest.approx((ct**1.5 / np.sqrt(2)) / cq, rel=1e-9)
    scale = RHO * np.pi * RADIUS**2 * (OMEGA * RADIUS) ** 2
    assert r.power == pytest.approx(r.torque * OMEGA)  # Eq. (2.2.19)
    assert r.thrust == pytest.approx(ct * scale)


def test_inverse_collective_from_ct_closed_form():
    ct = np.array([0.002, 0.005, 0.008])
    r = uniform_inflow_bet(make_rotor(), OMEGA, RHO, thrust_coefficient=ct)
    np.testing.assert_allclose(r.collective, 6 * ct / (SIGMA * A) + 1.5 * np.sqrt(ct / 2), rtol=1e-9)


def test_thrust_input_equals_its_coefficient():
    scale = RHO * np.pi * RADIUS**2 * (OMEGA * RADIUS) ** 2
    by_thrust = uniform_inflow_bet(make_rotor(), OMEGA, RHO, thrust=0.006 * scale)
    assert by_thrust.thrust_coefficient == pytest.approx(0.006)


def test_linear_twist_equivalence_theta0_over_3_plus_thetatw_over_4():
    twisted = uniform_inflow_bet(make_rotor(-12.0), OMEGA, RHO, collective=np.radians(7.0))
    untwisted = uniform_inflow_bet(make_rotor(0.0), OMEGA, RHO, collective=np.radians(7.0))
    assert twisted.thrust_coefficient == pytest.approx(untwisted.thrust_coefficient, rel=1e-12)


def test_betz_tip_loss_with_root_cutout_section_2_4():
    theta, x0 = np.radians(9.0), 0.15
    r = uniform_inflow_bet(make_rotor(root_cutout=x0), OMEGA, RHO, collective=theta, tip_loss="betz")
    ct = r.thrust_coefficient
    b_eff = 1 - np.sqrt(2 * ct) / BLADES
    lam = np.sqrt(ct / 2)
    assert r.tip_loss_factor == pytest.approx(b_eff, rel=1e-12)
    assert ct == pytest.approx((SIGMA * A / 2) * (theta * (b_eff**3 - x0**3) / 3 - lam * (b_eff**2 - x0**2) / 2),
                               rel=1e-10)
    no_loss = uniform_inflow_bet(make_rotor(root_cutout=x0), OMEGA, RHO, collective=theta)
    assert ct < no_loss.thrust_coefficient


def test_betz_tip_loss_converges_at_vanishing_thrust():
    """Just above the zero-thrust collective of a climbing untwisted rotor, θ* = 3λ_c/2 (Eq. 2.1.14 with
    λ = λ_c), dB/dC_T = −1/(b√(2C_T)) is huge: plain fixed-point iteration on B oscillated without converging
    there (found by hypothesis). The answer must still satisfy Betz's B and the BET thrust with it."""
    climb = 3.0
    lam_c = climb / (OMEGA * RADIUS)
    # C_T down to ~1e-15: smaller ones are a difference of O(1e-3) terms, below double precision's reach
    theta = 1.5 * lam_c * (1.0 + np.array([1e-7, 1e-5, 1e-3, 1e-1]))
    r = uniform_inflow_bet(make_rotor(), OMEGA, RHO, collective=theta, climb_rate=climb, tip_loss="betz")
    ct, lam, b_eff = r.thrust_coefficient, r.inflow_ratio, r.tip_loss_factor
    assert np.all(ct > 0)
    np.testing.assert_allclose(b_eff, 1 - np.sqrt(2 * ct) / BLADES, rtol=0, atol=1e-12)
    bet = (SIGMA * A / 2) * (theta * b_eff**3 / 3 - lam * b_eff**2 / 2)  # §2.4 with x0 = 0
    np.testing.assert_allclose(ct, bet, rtol=1e-9, atol=1e-15)
    np.testing.assert_allclose(ct, 2 * lam * (lam - lam_c), rtol=1e-9, atol=1e-15)  # Eq. (2.3.33)


def test_betz_tip_loss_with_negative_lift_at_the_tip():
    """With −60° of twist and 0.5° at 0.75R the tip sections carry negative lift, so Betz's shorter blade gives
    more thrust than the whole one and F(C_T) = C_T(B(C_T)) − C_T is positive at C_T(B = 1): no bracket from the
    start (an outside review found the solver refusing this). The answer must satisfy B = 1 − √(2C_T)/b and
    C_T = (σa/2)∫₀^B (θ(x)x² − λx)dx with θ(x) = θ_0.75 + tw(x − 0.75) (§2.4), λ = √(C_T/2) in hover."""
    theta, twist, blades = np.radians(0.5), np.radians(-60.0), 1
    rotor = make_rotor(-60.0, blades=blades)
    r = uniform_inflow_bet(rotor, OMEGA, RHO, collective=theta, tip_loss="betz")
    ct, b_eff = r.thrust_coefficient, r.tip_loss_factor
    assert b_eff == pytest.approx(1 - np.sqrt(2 * ct) / blades, rel=1e-12)
    lam = np.sqrt(ct / 2)
    bet = (SIGMA * A / 2) * (theta * b_eff**3 / 3 + twist * (b_eff**4 / 4 - 0.75 * b_eff**3 / 3) - lam * b_eff**2 / 2)
    assert ct == pytest.approx(bet, rel=1e-10)
    assert ct > uniform_inflow_bet(rotor, OMEGA, RHO, collective=theta).thrust_coefficient


def test_betz_tip_loss_converges_where_the_fixed_point_map_is_nearly_flat():
    """One tapered, high-solidity blade with −60° of twist: C_T(B(c)) rises with c with a slope near 1 at the
    root, so fixed-point steps crawl and never bracket it (an outside review found 422s at 2.1–2.2°). The
    reference solves B = 1 − √(2C_T)/b, C_T = (a/2)∫₀^B σ(x)(θ(x)x² − λx)dx, λ = √(C_T/2) independently, by
    scipy quad and brentq (first sign change of the residual above C_T = 0)."""
    from scipy.integrate import quad
    from scipy.optimize import brentq

    radius, blades, twist = 5.0, 1, np.radians(-60.0)
    chord = tapered_chord(4.0, 4.0)
    rotor = Rotor(radius, blades, chord, linear_twist(twist), 0.0, LinearAirfoil(A, CONSTANT_DRAG))
    for collective_deg in (2.1, 2.15, 2.2):
        theta = np.radians(collective_deg)

        def residual(ct, theta=theta):
            tip, lam = 1 - np.sqrt(2 * ct) / blades, np.sqrt(ct / 2)
            def integrand(x):
                return blades * chord(x) / (np.pi * radius) * ((theta + twist * (x - 0.75)) * x**2 - lam * x)
            return 0.5 * A * quad(integrand, 0.0, tip, epsabs=1e-15, epsrel=1e-13)[0] - ct

        grid = np.geomspace(1e-9, 0.05, 400)
        values = np.array([residual(c) for c in grid])
        first = np.flatnonzero(np.sign(values[:-1]) != np.sign(values[1:]))[0]
        expected = brentq(residual, grid[first], grid[first + 1], xtol=1e-16, rtol=1e-13)
        r = uniform_inflow_bet(rotor, 20.0, RHO, collective=theta, tip_loss="betz")
        assert r.thrust_coefficient == pytest.approx(expected, rel=1e-9)


def test_root_cutout_profile_torque():
    r = uniform_inflow_bet(make_rotor(root_cutout=0.2), OMEGA, RHO, collective=np.radians(8.0))
    assert r.profile_power / (RHO * np.pi * RADIUS**2 * (OMEGA * RADIUS) ** 3) == pytest.approx(
        SIGMA * 0.01 * (1 - 0.2**4) / 8, rel=1e-12)


def test_climb_satisfies_bet_and_momentum_section_2_3():
    theta, climb = np.radians(10.0), np.array([0.0, 2.0, 8.0])
    r = uniform_inflow_bet(make_rotor(), OMEGA, RHO, collective=theta, climb_rate=climb)
    lam, lam_c, ct = r.inflow_ratio, climb / (OMEGA * RADIUS), r.thrust_coefficient
    np.testing.assert_allclose(ct, (SIGMA * A / 2) * (theta / 3 - lam / 2), rtol=1e-12)  # Eq. (2.1.14)
    np.testing.assert_allclose(ct, 2 * lam * (lam - lam_c), rtol=1e-12)  # momentum, Eq. (2.3.33)
    np.testing.assert_allclose(r.torque_coefficient, lam * ct + SIGMA * 0.01 / 8, rtol=1e-12)  # Eq. (2.2.18)
    assert np.all(np.diff(ct) < 0)  # climbing at fixed collective unloads the rotor


def test_notes_drag_polynomial_at_mean_angle_of_attack():
    r = uniform_inflow_bet(make_rotor(drag=(0.0081, -0.0216, 0.4)), OMEGA, RHO, collective=np.radians(8.0))
    alpha = 6 * r.thrust_coefficient / (SIGMA * A)
    assert r.profile_drag_coefficient == pytest.approx(0.0081 - 0.0216 * alpha + 0.4 * alpha**2, rel=1e-12)
    assert r.mean_lift_coefficient == pytest.approx(6 * r.thrust_coefficient / SIGMA)


def test_induced_power_factor_raises_power_not_fm_numerator():
    ideal = uniform_inflow_bet(make_rotor(), OMEGA, RHO, thrust_coefficient=0.006)
    real = uniform_inflow_bet(make_rotor(), OMEGA, RHO, thrust_coefficient=0.006, induced_power_factor=1.15)
    assert real.induced_power == pytest.approx(1.15 * ideal.induced_power)
    cp_ideal_induced = 0.006**1.5 / np.sqrt(2)
    assert real.figure_of_merit == pytest.approx(cp_ideal_induced / real.power_coefficient, rel=1e-12)


def test_stall_warning_when_mean_angle_exceeds_stall():
    rotor = Rotor(RADIUS, BLADES, tapered_chord(CHORD), airfoil=LinearAirfoil(A, stall_angle=np.radians(3.0)))
    r = uniform_inflow_bet(rotor, OMEGA, RHO, collective=np.radians([4.0, 14.0]))
    assert any("stall" in w for w in r.warnings)


def test_negative_collective_in_hover_is_the_mirror_image_and_zero_is_profile_power_only():
    # untwisted blade, symmetric constant-drag airfoil: -θ is the mirror image of +θ, bit for bit
    r = uniform_inflow_bet(make_rotor(), OMEGA, RHO, collective=np.radians([5.0, -5.0, 0.0]))
    assert r.thrust_coefficient[1] == -r.thrust_coefficient[0] and r.inflow_ratio[1] == -r.inflow_ratio[0]
    assert r.power[1] == r.power[0]
    tip_speed = OMEGA * RADIUS
    assert r.thrust_coefficient[2] == 0.0
    assert r.power[2] == pytest.approx(SIGMA * 0.01 / 8 * RHO * np.pi * RADIUS**2 * tip_speed**3, rel=1e-12)


def test_betz_mirror_image_in_hover():
    r = uniform_inflow_bet(make_rotor(), OMEGA, RHO, collective=np.radians([5.0, -5.0]), tip_loss="betz")
    assert r.thrust_coefficient[1] == pytest.approx(-r.thrust_coefficient[0], rel=1e-12)
    assert r.tip_loss_factor[1] == pytest.approx(r.tip_loss_factor[0], rel=1e-12)


def test_negative_collective_in_climb_is_outside_the_normal_working_state():
    with pytest.raises(OutsideValidityError, match="negative thrust in climb") as info:
        uniform_inflow_bet(make_rotor(), OMEGA, RHO, collective=np.radians([5.0, -2.0, 3.0]), climb_rate=2.0)
    assert info.value.parameter == "collective"
    assert info.value.indices == [1]
    flagged = uniform_inflow_bet(make_rotor(), OMEGA, RHO, collective=np.radians([5.0, -2.0, 3.0]), climb_rate=2.0,
                                 on_invalid="flag")
    ((parameter, _, invalid, error),) = flagged.failures
    assert parameter == "collective" and invalid.tolist() == [False, True, False] and error is OutsideValidityError


def test_exactly_one_operating_variable():
    with pytest.raises(RotorEngineError, match="exactly one"):
        uniform_inflow_bet(make_rotor(), OMEGA, RHO, collective=0.1, thrust_coefficient=0.005)


def test_ten_thousand_collectives_in_one_call():
    theta = np.radians(np.linspace(1.0, 14.0, 10_000))
    r = uniform_inflow_bet(make_rotor(-8.0), OMEGA, RHO, collective=theta, tip_loss="betz")
    assert r.thrust_coefficient.shape == (10_000,)
    assert np.all(np.diff(r.thrust_coefficient) > 0)


# A cambered section C_l = a(α − α0) is the symmetric one at θ − α0 (exact for linear lift); drag at the true α.
def test_zero_lift_angle_shifts_the_collective():
    alpha0 = np.radians(-2.0)
    section = LinearAirfoil(A, CONSTANT_DRAG, zero_lift_angle=alpha0)
    cambered = Rotor(RADIUS, BLADES, tapered_chord(CHORD), airfoil=section)
    symmetric = make_rotor()
    r = uniform_inflow_bet(cambered, OMEGA, RHO, collective=np.radians(6.0))
    ref = uniform_inflow_bet(symmetric, OMEGA, RHO, collective=np.radians(6.0) - alpha0)
    assert r.thrust_coefficient == pytest.approx(ref.thrust_coefficient, rel=1e-12)
    back = uniform_inflow_bet(cambered, OMEGA, RHO, thrust_coefficient=r.thrust_coefficient)
    assert back.collective == pytest.approx(np.radians(6.0), rel=1e-12)
    assert r.mean_angle_of_attack == pytest.approx(ref.mean_angle_of_attack + alpha0, rel=1e-12)


FIELDS = ("thrust_coefficient", "torque_coefficient", "inflow_ratio", "collective", "mean_angle_of_attack",
          "profile_drag_coefficient", "figure_of_merit", "thrust", "power", "profile_power", "induced_velocity")


@pytest.mark.parametrize("zero_lift_deg", [0.0, -1.0])
@pytest.mark.parametrize("given", ["collective", "thrust_coefficient"])
def test_a_single_point_is_bit_for_bit_the_same_point_of_a_sweep(given, zero_lift_deg):
    """Single points run on numpy scalars, sweeps on arrays: the arithmetic must round identically (a scalar's
    x ** 0.5 and x ** 2 go through C pow(), which is not correctly rounded, where arrays use sqrt and x * x).
    Without tip loss only: Betz's iteration stops when every point of a sweep has converged, so a sweep's points
    can take more steps than the same point alone and differ within TIP_LOSS_TOLERANCE."""
    rng = np.random.default_rng(7)
    rotor = Rotor(RADIUS, BLADES, tapered_chord(CHORD), linear_twist(np.radians(-8.0)), 0.1,
                  LinearAirfoil(A, (0.0081, -0.0216, 0.4), zero_lift_angle=np.radians(zero_lift_deg)))
    if given == "collective":  # climb ratio <= 0.02: positive thrust at every collective
        values, climb = np.radians(rng.uniform(4.0, 12.0, 4000)), rng.uniform(0.0, 4.0, 4000)
    else:
        values, climb = rng.uniform(0.001, 0.012, 4000), rng.uniform(0.0, 12.0, 4000)
    # and the points where an outside review found scalar and array rounding apart
    found = {"collective": (0.06575645382229692, 3.1650722272656706),
             "thrust_coefficient": (0.0028130636847323504, 6.535261911080026)}[given]
    values, climb = np.append(values, found[0]), np.append(climb, found[1])
    sweep = uniform_inflow_bet(rotor, 25.0, 1.225, climb_rate=climb, **{given: values})
    for i in range(values.size):
        single = uniform_inflow_bet(rotor, 25.0, 1.225, climb_rate=float(climb[i]), **{given: float(values[i])})
        for name in FIELDS:
            assert getattr(single, name) == getattr(sweep, name)[i], (name, i)
