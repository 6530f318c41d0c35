"""Tests of rotor_engine.optimum_rotor (§2.5.1).

Verification sources and tolerances:
- Eq. (2.5.45), λ = √(a b c_t α_opt/(8πR)), and Eq. (2.5.46), θ = α_opt + λ/x: evaluated here from the
  notes' formulas; relative tolerance 1e-12.
- The local annulus balance of Eq. (2.5.38) with F = 1 in hover,
  λ(x) = √((σa/16)² + σaθx/8) − σa/16, evaluated with the design's σ(x) and θ(x): must equal the
  design's uniform λ at every station to 1e-9 (the design's defining property).
- Blade-element integrals dC_T = (σ/2)C_l x² dx, dC_Q = (σ/2)(φC_l + C_d)x³ dx (§2.5) by independent
  Gauss quadrature (scipy.integrate.fixed_quad, 16 points) of the exact c_t/x and α_opt + λ/x; the momentum
  thrust ∫4λ²x dx = 2λ²(1 − x0²), and C_T = 2λ² as x0 → 0 (notes). Tolerance 1e-12 (1e-7 for the limit).
- Best L/D of C_l = aα, C_d = δ0 + δ1α + δ2α²: α = √(δ0/δ2) by hand (notes' Eq. 2.2.27 polynomial);
  tolerance 1e-7 rad (bounded scalar search).
- Uniform inflow is the minimum induced power, and every section at best L/D minimises profile power: the
  optimum's FM must be at least that of an untwisted constant-chord rotor of the same C_T and
  thrust-weighted solidity from rotor_engine.blade_element.uniform_inflow_bet. That BET closes with
  full-disk momentum λ = √(C_T/2), crediting the comparison rotor with √(1 − x0²) less induced power
  than annulus momentum allows, so the direct comparison is made for x0 ≤ 0.1; a second test puts both
  on the annulus-momentum footing (lower bound C_T^{3/2}/√(2(1 − x0²)) on the induced torque) for any x0.
"""

import numpy as np
import pytest
from scipy.integrate import fixed_quad

from rotor_engine.airfoils.models import LinearAirfoil
from rotor_engine.axial.bemt import bemt
from rotor_engine.axial.blade_element import uniform_inflow_bet
from rotor_engine.axial.optimum_rotor import (
    PITCH_WARNING_ANGLE,
    best_lift_to_drag_angle,
    optimum_rotor,
    rotor_from_design,
)
from rotor_engine.errors import OutsideValidityError, RotorEngineError
from rotor_engine.rotor import Linear, Rotor

B, R, TIP_SPEED, RHO = 4, 8.0, 215.0, 1.225
A = 5.73  # notes' lift-curve slope [1/rad]


def span_integral(integrand, lower, upper):
    """∫ integrand(x) dx by 16-point Gauss–Legendre (exact for the polynomial integrands here)."""
    return fixed_quad(integrand, lower, upper, n=16)[0]


def design(**kwargs):
    defaults = dict(design_lift_coefficient=0.6, tip_chord=0.25)
    defaults.update(kwargs)
    if any(k in kwargs for k in ("thrust", "thrust_coefficient")):
        defaults.pop("tip_chord")
    if "design_angle_of_attack" in kwargs:
        defaults.pop("design_lift_coefficient")
    return optimum_rotor(B, R, TIP_SPEED, RHO, **defaults)


def test_inflow_closed_form_eq_2_5_45():
    d = design()
    alpha = 0.6 / A
    lam = np.sqrt(A * B * 0.25 * alpha / (8 * np.pi * R))  # Eq. (2.5.45)
    assert d.design_angle_of_attack == pytest.approx(alpha, rel=1e-14)
    assert d.inflow_ratio == pytest.approx(lam, rel=1e-12)
    assert d.induced_velocity == pytest.approx(lam * TIP_SPEED, rel=1e-12)
    assert d.pitch == pytest.approx(alpha + lam / d.stations, rel=1e-12)  # Eq. (2.5.46)
    assert d.chord == pytest.approx(0.25 / d.stations, rel=1e-12)
    assert d.collective == pytest.approx(alpha + lam / 0.75, rel=1e-12)


@pytest.mark.parametrize("root_cutout", [0.05, 0.1, 0.2])
def test_annulus_balance_eq_2_5_38_gives_uniform_inflow(root_cutout):
    d = design(root_cutout=root_cutout)
    x, sigma, theta = d.stations, d.local_solidity, d.pitch
    k = sigma * A / 16
    lam_local = np.sqrt(k**2 + sigma * A * theta * x / 8) - k  # Eq. (2.5.38), F = 1, λ_c = 0
    assert np.max(np.abs(lam_local - d.inflow_ratio)) < 1e-9


def test_blade_element_thrust_equals_momentum_thrust():
    d = design(root_cutout=0.15)
    lam, alpha, c_t, x0 = d.inflow_ratio, d.design_angle_of_attack, d.tip_chord, 0.15
    sigma = lambda x: B * (c_t / x) / (np.pi * R)  # noqa: E731
    theta = lambda x: alpha + lam / x  # noqa: E731
    ct_bet = span_integral(lambda x: 0.5 * sigma(x) * A * (theta(x) - lam / x) * x**2, x0, 1.0)
    ct_momentum = span_integral(lambda x: 4 * lam**2 * x + 0 * x, x0, 1.0)
    assert ct_bet == pytest.approx(ct_momentum, rel=1e-12)
    assert d.thrust_coefficient == pytest.approx(ct_bet, rel=1e-12)
    assert d.thrust_coefficient == pytest.approx(2 * lam**2 * (1 - x0**2), rel=1e-12)


def test_thrust_coefficient_is_two_lambda_squared_without_cutout():
    # Notes §2.5.1 / momentum in hover: C_T = 2λ² (full disk), the x0 → 0 limit.
    d = design(root_cutout=1e-4)
    assert d.thrust_coefficient == pytest.approx(2 * d.inflow_ratio**2, rel=1e-7)


def test_torque_integrals():
    d = design()
    lam, alpha, c_t, x0 = d.inflow_ratio, d.design_angle_of_attack, d.tip_chord, 0.1
    sigma = lambda x: B * (c_t / x) / (np.pi * R)  # noqa: E731
    cd = 0.0081 - 0.0216 * alpha + 0.4 * alpha**2  # Eq. (2.2.27)
    cqi = span_integral(lambda x: 0.5 * sigma(x) * (lam / x) * A * alpha * x**3, x0, 1.0)
    cq0 = span_integral(lambda x: 0.5 * sigma(x) * cd * x**3, x0, 1.0)
    assert d.profile_drag_coefficient == pytest.approx(cd, rel=1e-14)
    assert d.induced_torque_coefficient == pytest.approx(cqi, rel=1e-12)
    assert d.profile_torque_coefficient == pytest.approx(cq0, rel=1e-12)
    assert d.figure_of_merit == pytest.approx(d.thrust_coefficient**1.5 / np.sqrt(2) / (cqi + cq0), rel=1e-12)
    assert d.power == pytest.approx((cqi + cq0) * RHO * np.pi * R**2 * TIP_SPEED**3, rel=1e-12)
    assert d.torque == pytest.approx(d.power / (TIP_SPEED / R), rel=1e-12)


def test_mean_lift_coefficient_equals_design_lift_coefficient():
    # §2.2: C̄_l = 6 C_T/σ with the thrust-weighted solidity 3∫σx²dx.
    d = design()
    sigma_e = 3 * span_integral(lambda x: B * (d.tip_chord / x) / (np.pi * R) * x**2, 0.1, 1.0)
    assert d.equivalent_solidity == pytest.approx(sigma_e, rel=1e-12)
    assert 6 * d.ct_over_sigma == pytest.approx(0.6, rel=1e-12)


def test_frictionless_figure_of_merit_is_cutout_limited():
    # No drag: FM = C_T^{3/2}/√2/(λC_T) = √(1 − x0²).
    d = design(airfoil=LinearAirfoil(drag_coefficients=(0.0, 0.0, 0.0)), root_cutout=0.2)
    assert d.figure_of_merit == pytest.approx(np.sqrt(1 - 0.2**2), rel=1e-12)


@pytest.mark.parametrize("target", ["thrust", "thrust_coefficient"])
def test_target_to_tip_chord_round_trip(target):
    value = 60_000.0 if target == "thrust" else 0.006
    first = design(**{target: value})
    again = design(tip_chord=float(first.tip_chord))
    got = again.thrust if target == "thrust" else again.thrust_coefficient
    assert got == pytest.approx(value, rel=1e-12)
    assert again.pitch == pytest.approx(first.pitch, rel=1e-12)


def test_best_lift_to_drag_angle_of_notes_polynomial():
    assert best_lift_to_drag_angle(LinearAirfoil()) == pytest.approx(np.sqrt(0.0081 / 0.4), abs=1e-7)
    d = optimum_rotor(B, R, TIP_SPEED, RHO, thrust=50_000.0)
    assert d.design_angle_of_attack == pytest.approx(np.sqrt(0.0081 / 0.4), abs=1e-7)


def _constant_chord_comparison(d, thrust_coefficient, root_cutout):
    """Untwisted constant-chord rotor with the design's C_T and thrust-weighted solidity, uniform BET."""
    # 3∫_{x0}^1 σ x² dx = σ(1 − x0³) for a constant chord
    chord = d.equivalent_solidity * np.pi * R / (B * (1 - root_cutout**3))
    plain = Rotor(radius=R, blade_count=B, chord=Linear(chord, chord), root_cutout=root_cutout)
    bet = uniform_inflow_bet(plain, TIP_SPEED / R, RHO, thrust_coefficient=thrust_coefficient)
    assert bet.thrust_coefficient == pytest.approx(d.thrust_coefficient, rel=1e-12)
    return bet


@pytest.mark.parametrize("thrust_coefficient", [0.004, 0.007, 0.01])
@pytest.mark.parametrize("root_cutout", [0.05, 0.1])
def test_figure_of_merit_at_least_that_of_untwisted_constant_chord_rotor(thrust_coefficient, root_cutout):
    # uniform_inflow_bet closes with full-disk momentum λ = √(C_T/2), which credits the comparison rotor
    # with an induced power √(1 − x0²) below the annulus-momentum value the design uses; for the usual
    # small cut-outs the design's profile saving (all sections at best L/D) still wins.
    d = optimum_rotor(B, R, TIP_SPEED, RHO, thrust_coefficient=thrust_coefficient, root_cutout=root_cutout)
    bet = _constant_chord_comparison(d, thrust_coefficient, root_cutout)
    assert d.figure_of_merit >= bet.figure_of_merit
    assert d.profile_torque_coefficient < bet.torque_coefficient - bet.thrust_coefficient * bet.inflow_ratio


@pytest.mark.parametrize("thrust_coefficient", [0.004, 0.01])
@pytest.mark.parametrize("root_cutout", [0.1, 0.2, 0.3])
def test_figure_of_merit_bound_on_common_momentum_footing(thrust_coefficient, root_cutout):
    # With the thrust carried by the annulus x0 < x < 1, uniform inflow there is the minimum induced
    # torque, C_T^{3/2}/√(2(1 − x0²)); the constant-chord rotor needs at least that plus its BET profile
    # torque. The optimum, at exactly that induced torque, must do at least as well.
    d = optimum_rotor(B, R, TIP_SPEED, RHO, thrust_coefficient=thrust_coefficient, root_cutout=root_cutout)
    bet = _constant_chord_comparison(d, thrust_coefficient, root_cutout)
    ct = thrust_coefficient
    profile = bet.torque_coefficient - ct * bet.inflow_ratio
    best_plain = ct**1.5 / np.sqrt(2) / (ct**1.5 / np.sqrt(2 * (1 - root_cutout**2)) + profile)
    assert d.induced_torque_coefficient == pytest.approx(ct**1.5 / np.sqrt(2 * (1 - root_cutout**2)), rel=1e-12)
    assert d.figure_of_merit >= best_plain


def test_rotor_from_design_reproduces_geometry():
    d = design(thrust=60_000.0)
    rotor = rotor_from_design(d)
    x = d.stations
    assert rotor.root_cutout == 0.1 and rotor.blade_count == B and rotor.radius == R
    assert rotor.pitch(d.collective, x) == pytest.approx(d.pitch, rel=1e-12)
    assert rotor.local_solidity(x) == pytest.approx(d.local_solidity, rel=1e-12)
    # BET thrust of the tabulated rotor at the design's uniform λ: only interpolation error between stations
    lam = d.inflow_ratio
    ct = span_integral(lambda s: 0.5 * A * rotor.local_solidity(s) * (rotor.pitch(d.collective, s) * s**2 - lam * s),
                       0.1, 1.0)
    assert ct == pytest.approx(d.thrust_coefficient, rel=2e-3)


def test_vectorised_targets_match_pointwise():
    thrusts = np.array([40_000.0, 60_000.0, 90_000.0])
    many = design(thrust=thrusts)
    assert many.pitch.shape == (3, many.stations.size)
    for i, thrust in enumerate(thrusts):
        one = design(thrust=thrust)
        assert many.figure_of_merit[i] == pytest.approx(one.figure_of_merit, rel=1e-14)
        assert many.chord[i] == pytest.approx(one.chord, rel=1e-14)
    with pytest.raises(RotorEngineError, match="one design at a time"):
        rotor_from_design(many)


def test_large_root_pitch_warns():
    d = design(root_cutout=0.05)
    assert d.root_pitch > PITCH_WARNING_ANGLE
    assert any("small-angle" in w for w in d.warnings)
    assert design(root_cutout=0.3, tip_chord=0.1).warnings == ()


def test_stations_always_include_cutout_reference_and_tip():
    d = design(stations=[0.2, 0.5, 0.9])
    assert d.stations.tolist() == [0.1, 0.2, 0.5, 0.75, 0.9, 1.0]


@pytest.mark.parametrize("root_cutout", [0.0, 0.8])
def test_root_cutout_required(root_cutout):
    with pytest.raises(OutsideValidityError, match="root cut-out"):
        design(root_cutout=root_cutout)


def test_design_angle_beyond_stall():
    with pytest.raises(OutsideValidityError, match="stall"):
        design(airfoil=LinearAirfoil(stall_angle=0.1), design_angle_of_attack=0.12)


def test_exactly_one_target():
    with pytest.raises(RotorEngineError, match="exactly one"):
        optimum_rotor(B, R, TIP_SPEED, RHO, thrust=1.0, tip_chord=0.2)


# Optimum rotor fed back into BEMT (§2.5.1 with §2.5): the hyperbolic chord c_t/x and twist α_opt + λ/x, given
# exactly, make every annulus balance at the design's uniform λ with F = 1 (Eq. 2.5.38); tolerance 1e-9.
def test_optimum_design_reproduces_uniform_inflow_in_bemt():
    design = optimum_rotor(4, 8.0, 220.0, 1.225, LinearAirfoil(5.73), design_angle_of_attack=np.radians(6.0),
                           tip_chord=0.25, root_cutout=0.15)
    lam, alpha = float(design.inflow_ratio), float(design.design_angle_of_attack)
    rotor = Rotor(8.0, 4, chord=lambda x: 0.25 / np.asarray(x), twist=lambda x: alpha + lam / np.asarray(x),
                  root_cutout=0.15, airfoil=LinearAirfoil(5.73))
    result = bemt(rotor, 220.0 / 8.0, 1.225, collective=alpha + lam / 0.75, tip_loss="none", stations=80)
    np.testing.assert_allclose(result.stations.inflow_ratio, lam, rtol=1e-9)
    np.testing.assert_allclose(result.stations.angle_of_attack, alpha, rtol=1e-9)
    assert result.thrust_coefficient == pytest.approx(float(design.thrust_coefficient), rel=1e-3)  # midpoint rule
