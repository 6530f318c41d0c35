# Closed forms of forward flight, harmonic-balance flapping: notes §2.10–2.12, §3.4–3.6 (docs/physics/forward-rotor.md).
# Sources: the physics page's §2.12 test table (closed HP and TPP rows, harmonic β) and its F1–F3 flapping table;
# the page's ν_β = 1 explicit harmonic-balance formulas; the dynamics page's hover cyclic response (§3.6.3), coning
# (§3.1) and spring hub moment (§3.4) reference values; a direct numerical quadrature of the section loads (a second
# route: Gauss–Legendre in x and a uniform azimuth grid, exact for these polynomial/trigonometric integrands); the
# energy identity C_Q = λC_T − μC_H + (σC_d0/8)(1 + 3μ²); the axial uniform BET at μ = 0.
# Tolerances: half a unit of the page's last printed digit (1e-4° for F1–F3, as the page states), 1e-12 relative
# for second routes and identities, 1e-18 absolute for the energy identity.

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from rotor_engine.errors import OutsideValidityError
from rotor_engine.forward.closed_form import (
    BladeProperties,
    closed_form_rotor,
    harmonic_flapping,
    retreating_tip_angle_of_attack,
    section_angle_of_attack,
)
from rotor_engine.rotor import Linear, Rotor, linear_twist

try:
    from rotor_engine.airfoils import LinearAirfoil
except ImportError:
    from rotor_engine.airfoil import LinearAirfoil
try:
    from rotor_engine.axial.blade_element import uniform_inflow_bet
except ImportError:
    from rotor_engine.blade_element import uniform_inflow_bet

deg = np.radians

# §2.12 test case: μ = 0.25, λ_H = 0.04, θ₀ = 0.2, θ_tw = −0.14, θ₁c = 0.02, θ₁s = −0.08 (HP), γ = 8, a = 5.73,
# C_d0 = 0.01, ν_β = 1; per σ, so σ = 1 here.
PAGE_BLADE = BladeProperties(solidity=1.0, lift_slope=5.73, drag_coefficient=0.01, twist=-0.14, lock_number=8.0)
PAGE_STATE = dict(advance_ratio=0.25, inflow_ratio=0.04, collective=0.2 - 0.75 * 0.14, theta_1c=0.02, theta_1s=-0.08)

SPRING_BLADE = BladeProperties(solidity=0.08, lift_slope=5.73, drag_coefficient=0.01, twist=deg(-8.0),
                               lock_number=8.0, flap_frequency=np.sqrt(1.15), pitch_flap_coupling=0.5)
ARTICULATED = BladeProperties(solidity=0.08, lift_slope=5.73, drag_coefficient=0.01, twist=deg(-8.0),
                              lock_number=8.0)


def energy_residual(r, blade):
    """C_Q − λC_T + μC_H − (σC_d0/8)(1 + 3μ²): the energy identity of §2.12, zero for a flap solution."""
    mu = r.advance_ratio
    return r.cq - r.inflow_ratio * r.ct + mu * r.ch - blade.solidity * blade.drag_coefficient / 8 * (1 + 3 * mu**2)


def test_section_2_12_table_closed_hub_plane_row():
    r = closed_form_rotor(PAGE_BLADE, **PAGE_STATE)
    assert r.ct == pytest.approx(0.0164141, abs=5e-8)  # page: C_T/σ = 0.0164141
    assert r.ch == pytest.approx(1.00816e-3, abs=5e-9)  # page: C_H/σ = 1.00816e-3
    assert r.cy == pytest.approx(-1.69331e-4, abs=5e-10)  # page: C_Y/σ = −1.69331e-4
    assert r.cq == pytest.approx(1.88890e-3, abs=5e-9)  # page: C_Q/σ = 1.88890e-3
    assert np.degrees([r.beta_0, r.beta_1c, r.beta_1s]) == pytest.approx([0.840338, 2.612195, 0.874291], abs=5e-7)


def test_section_2_12_table_closed_tip_path_plane_row():
    tpp = closed_form_rotor(PAGE_BLADE, **PAGE_STATE).planes.tip_path
    assert tpp.inflow_ratio == pytest.approx(0.0513978, abs=5e-8)  # page: λ_T = 0.0513978
    assert tpp.ch == pytest.approx(1.75650e-3, abs=5e-9)
    assert tpp.cy == pytest.approx(8.11351e-5, abs=5e-10)


@pytest.mark.parametrize("case, gamma, mu, lam, theta_75, twist, t1c, t1s, page", [
    ("F1", 8, 0.25, 0.04, 8.0, -8.0, 0.0, 0.0, (5.0859, -4.3225, -1.6439)),
    ("F2", 8, 0.2, 0.02, 8.0, 0.0, 0.0, 0.0, (6.7921, -3.8860, -1.7757)),
    ("F3", 6, 0.1, 0.05, 6.5, -10.0, 1.0, -3.0, (1.3902, 1.8941, 0.8156)),
])
def test_harmonic_flapping_table_f1_f3(case, gamma, mu, lam, theta_75, twist, t1c, t1s, page):
    blade = BladeProperties(solidity=0.08, twist=deg(twist), lock_number=gamma)
    beta = harmonic_flapping(blade, mu, lam, deg(theta_75), deg(t1c), deg(t1s))
    assert np.degrees([beta.beta_0, beta.beta_1c, beta.beta_1s]) == pytest.approx(page, abs=1e-4)


@given(mu=st.floats(0.0, 0.5), lam=st.floats(-0.05, 0.1), theta_0=st.floats(-0.1, 0.3), twist=st.floats(-0.3, 0.0),
       t1c=st.floats(-0.1, 0.1), t1s=st.floats(-0.2, 0.1), gamma=st.floats(2.0, 16.0))
def test_articulated_explicit_formulas_of_section_2_12_1(mu, lam, theta_0, twist, t1c, t1s, gamma):
    blade = BladeProperties(solidity=0.08, twist=twist, lock_number=gamma)
    b = harmonic_flapping(blade, mu, lam, theta_0 + 0.75 * twist, t1c, t1s)
    beta_0 = gamma * (theta_0 * (1 + mu**2) / 8 + twist * (1 + 5 * mu**2 / 6) / 10 + mu * t1s / 6 - lam / 6)
    assert b.beta_0 == pytest.approx(beta_0, rel=1e-12, abs=1e-14)
    lhs = (1 - mu**2 / 2) * b.beta_1c
    assert lhs == pytest.approx(-8 / 3 * mu * theta_0 - 2 * mu * twist - (1 + 1.5 * mu**2) * t1s + 2 * mu * lam,
                                rel=1e-12, abs=1e-14)
    assert (1 + mu**2 / 2) * (b.beta_1s - t1c) == pytest.approx(-4 / 3 * mu * b.beta_0, rel=1e-12, abs=1e-14)


@pytest.mark.parametrize("kp, page", [(0.0, (1.955990, -0.293399)), (0.5, (1.405975, -0.913884))])
def test_hover_cyclic_response_dynamics_page_3_6_3(kp, page):
    # γ = 8, e = 0, ν_β² = 1.15, θ₁s = −2° (control), θ₁c = 0, hover
    blade = BladeProperties(solidity=0.08, lock_number=8.0, flap_frequency=np.sqrt(1.15), pitch_flap_coupling=kp)
    b = harmonic_flapping(blade, 0.0, 0.05, deg(8.0), 0.0, deg(-2.0))
    assert np.degrees([b.beta_1c, b.beta_1s]) == pytest.approx(page, abs=5e-7)


def test_hover_coning_dynamics_page_3_1():
    # β₀ = γ(M_θθ₀ + M_twθ_tw − M_λλ)/(ν_β² + γM_θK_P) with M_θ, M_tw, M_λ = 1/8, 1/10, 1/6 at e = 0
    theta_0, lam = deg(12.0), 0.06
    b = harmonic_flapping(SPRING_BLADE, 0.0, lam, theta_0 + 0.75 * SPRING_BLADE.twist)
    expected = 8.0 * (theta_0 / 8 + SPRING_BLADE.twist / 10 - lam / 6) / (1.15 + 8.0 * 0.5 / 8)
    assert b.beta_0 == pytest.approx(expected, rel=1e-12)


def test_spring_hub_moment_dynamics_page_3_4():
    # σ = 0.08, a = 5.73, γ = 8, ν_β² = 1.15: C_My = −7.50055e-5 per degree of β₁c; C_Mx likewise with β₁s
    blade = BladeProperties(solidity=0.08, lock_number=8.0, flap_frequency=np.sqrt(1.15))
    r = closed_form_rotor(blade, 0.2, 0.03, deg(8.0), deg(1.0), deg(-4.0), diagnostics=False)
    assert r.cmy == pytest.approx(-7.50055e-5 * np.degrees(r.beta_1c), rel=1e-6)
    assert r.cmx == pytest.approx(-7.50055e-5 * np.degrees(r.beta_1s), rel=1e-6)
    assert closed_form_rotor(ARTICULATED, 0.2, 0.03, deg(8.0), diagnostics=False).cmy == 0.0


def quadrature_coefficients(blade, mu, lam, theta_0, t1c, t1s, b0, b1c, b1s, n_psi=64, n_x=12):
    """C_T, C_H, C_Y, C_Q of the plain section loads integrated numerically in the hub plane (§2.12)."""
    nodes, weights = np.polynomial.legendre.leggauss(n_x)
    x, w = 0.5 * (nodes + 1.0), 0.5 * weights
    psi = 2 * np.pi * np.arange(n_psi)[:, None] / n_psi
    s, c = np.sin(psi), np.cos(psi)
    beta = b0 + b1c * c + b1s * s
    theta = theta_0 + blade.twist * x + t1c * c + t1s * s - blade.pitch_flap_coupling * beta  # θ_con − K_Pβ
    ut, up = x + mu * s, lam + x * (-b1c * s + b1s * c) + mu * beta * c
    a, cd0 = blade.lift_slope, blade.drag_coefficient
    fz = a / 2 * ut * (ut * theta - up)
    fx = a / 2 * up * (ut * theta - up) + cd0 / 2 * ut**2
    fr = -beta * fz

    def mean(f):
        return blade.solidity * np.mean(np.sum(w * f, axis=-1))

    return mean(fz), mean(fx * s + fr * c), mean(-fx * c + fr * s), mean(x * fx)


CASES = {
    "page_2_12": (PAGE_BLADE, (0.25, 0.04, 0.2 - 0.75 * 0.14, 0.02, -0.08)),
    "spring_delta3": (SPRING_BLADE, (0.3, 0.02, deg(9.0), deg(1.5), deg(-5.0))),
    "articulated_hover": (ARTICULATED, (0.0, 0.06, deg(9.0), 0.0, 0.0)),
    "articulated_mu_0_5": (ARTICULATED, (0.5, 0.08, deg(10.0), deg(2.0), deg(-9.0))),
}


@pytest.mark.parametrize("name", CASES)
def test_closed_forms_equal_a_direct_quadrature_of_the_section_loads(name):
    blade, (mu, lam, theta_75, t1c, t1s) = CASES[name]
    r = closed_form_rotor(blade, mu, lam, theta_75, t1c, t1s, diagnostics=False)
    route = quadrature_coefficients(blade, mu, lam, theta_75 - 0.75 * blade.twist, t1c, t1s, r.beta_0, r.beta_1c,
                                    r.beta_1s)
    assert [r.ct, r.ch, r.cy, r.cq] == pytest.approx(route, rel=1e-12, abs=1e-18)


@pytest.mark.parametrize("name", CASES)
def test_energy_identity_at_every_tested_point(name):
    blade, state = CASES[name]
    r = closed_form_rotor(blade, *state, diagnostics=False)
    assert energy_residual(r, blade) == pytest.approx(0.0, abs=1e-18)
    for plane in ("tip_path", "no_feathering", "control"):  # λC_T − μC_H is the same in every plane
        q = getattr(r.planes, plane)
        assert r.inflow_ratio * r.ct - r.advance_ratio * r.ch == pytest.approx(
            q.inflow_ratio * r.ct - r.advance_ratio * q.ch, abs=1e-18)


@given(mu=st.floats(0.0, 0.5), lam=st.floats(-0.05, 0.12), theta_75=st.floats(-0.05, 0.25),
       t1c=st.floats(-0.1, 0.1), t1s=st.floats(-0.25, 0.1), gamma=st.floats(2.0, 16.0),
       nu2=st.floats(1.0, 1.5), kp=st.floats(-0.5, 1.0), twist=st.floats(-0.3, 0.0))
def test_energy_identity_property(mu, lam, theta_75, t1c, t1s, gamma, nu2, kp, twist):
    blade = BladeProperties(solidity=0.1, twist=twist, lock_number=gamma, flap_frequency=np.sqrt(nu2),
                            pitch_flap_coupling=kp)
    r = closed_form_rotor(blade, mu, lam, theta_75, t1c, t1s, diagnostics=False)
    assert energy_residual(r, blade) == pytest.approx(0.0, abs=1e-17)


def test_mu_zero_is_the_axial_uniform_bet():
    # hover closed forms: C_T/σ = (a/2)(θ₀/3 + θ_tw/4 − λ/2), C_Q = λC_T + σC_d0/8, no in-plane force
    theta_75, lam = deg(8.0), 0.05
    r = closed_form_rotor(ARTICULATED, 0.0, lam, theta_75, diagnostics=False)
    theta_0 = theta_75 - 0.75 * ARTICULATED.twist
    ct = 0.08 * 5.73 / 2 * (theta_0 / 3 + ARTICULATED.twist / 4 - lam / 2)
    assert r.ct == pytest.approx(ct, rel=1e-13)
    assert r.cq == pytest.approx(lam * ct + 0.08 * 0.01 / 8, rel=1e-13)
    assert (r.ch, r.cy, r.beta_1c, r.beta_1s) == pytest.approx((0.0, 0.0, 0.0, 0.0), abs=1e-20)


def test_mu_zero_matches_the_engine_axial_bet_with_its_momentum_inflow():
    chord = 0.08 * np.pi * 5.5 / 4
    rotor = Rotor(5.5, 4, Linear(chord, chord), linear_twist(deg(-8.0)), 0.0, LinearAirfoil(5.73, (0.01, 0.0, 0.0)))
    axial = uniform_inflow_bet(rotor, 210 / 5.5, 1.225, collective=deg(8.0))
    blade = BladeProperties.from_rotor(rotor, lock_number=8.0)
    r = closed_form_rotor(blade, 0.0, axial.inflow_ratio, deg(8.0), diagnostics=False)
    assert r.ct == pytest.approx(axial.thrust_coefficient, rel=1e-12)
    assert r.cq == pytest.approx(axial.torque_coefficient, rel=1e-12)


def test_from_rotor_refuses_what_the_closed_forms_cannot_hold():
    chord = 0.3
    with pytest.raises(OutsideValidityError, match="root cut-out"):
        BladeProperties.from_rotor(Rotor(5.0, 4, Linear(chord, chord), root_cutout=0.1,
                                         airfoil=LinearAirfoil(5.73, (0.01, 0.0, 0.0))), lock_number=8.0)
    with pytest.raises(OutsideValidityError, match="constant chord"):
        BladeProperties.from_rotor(Rotor(5.0, 4, Linear(0.4, 0.2)), lock_number=8.0)
    with pytest.raises(OutsideValidityError, match="constant C_d0"):
        BladeProperties.from_rotor(Rotor(5.0, 4, Linear(chord, chord)), lock_number=8.0)


def test_retreating_tip_indicator_is_the_section_angle_at_x_1_psi_270_in_any_plane():
    r = closed_form_rotor(PAGE_BLADE, **PAGE_STATE)
    hub, tpp = r.planes.hub, r.planes.tip_path
    theta_0 = r.collective_root
    direct = section_angle_of_attack(1.0, 1.5 * np.pi, 0.25, 0.04, theta_0, -0.14, hub.theta_1c, hub.theta_1s,
                                     r.beta_0, r.beta_1c, r.beta_1s)
    assert r.retreating_tip_angle_of_attack == pytest.approx(direct, rel=1e-13)
    in_tpp = retreating_tip_angle_of_attack(0.25, tpp.inflow_ratio, theta_0, -0.14, tpp.theta_1s, tpp.beta_1c)
    assert in_tpp == pytest.approx(direct, rel=1e-13)


def test_section_angle_is_the_same_in_hub_and_tip_path_planes():
    r = closed_form_rotor(PAGE_BLADE, **PAGE_STATE)
    x, psi = np.linspace(0.3, 1.0, 8), np.linspace(0.0, 2 * np.pi, 13)[:, None]
    args = (0.25, r.collective_root, -0.14)
    hub, tpp = r.planes.hub, r.planes.tip_path
    in_hub = section_angle_of_attack(x, psi, args[0], hub.inflow_ratio, *args[1:], hub.theta_1c, hub.theta_1s,
                                     r.beta_0, hub.beta_1c, hub.beta_1s)
    in_tpp = section_angle_of_attack(x, psi, args[0], tpp.inflow_ratio, *args[1:], tpp.theta_1c, tpp.theta_1s,
                                     r.beta_0, tpp.beta_1c, tpp.beta_1s)
    np.testing.assert_allclose(in_tpp, in_hub, rtol=1e-12, atol=1e-15)


def test_a_sweep_is_one_call_equal_to_its_points():
    mu = np.array([0.05, 0.15, 0.25, 0.35])
    sweep = closed_form_rotor(SPRING_BLADE, mu, 0.03, deg(8.0), deg(1.0), deg(-3.0))
    for i, m in enumerate(mu):
        point = closed_form_rotor(SPRING_BLADE, m, 0.03, deg(8.0), deg(1.0), deg(-3.0))
        for field in ("ct", "ch", "cy", "cq", "beta_1c", "max_angle_of_attack"):
            assert getattr(sweep, field)[i] == pytest.approx(getattr(point, field), rel=1e-14, abs=1e-20)
    assert "reversed_flow" in sweep.warnings and "reversed_flow" in point.warnings  # the last point, μ = 0.35
    assert "reversed_flow" not in closed_form_rotor(SPRING_BLADE, mu[0], 0.03, deg(8.0)).warnings


def test_advance_ratio_beyond_0_5_is_refused():
    with pytest.raises(OutsideValidityError, match="mu_out_of_range"):
        closed_form_rotor(ARTICULATED, 0.51, 0.03, deg(8.0))


@pytest.mark.parametrize("flag, state, options", [
    ("reversed_flow", (0.31, 0.03, deg(8.0), 0.0, deg(-6.0)), {}),
    ("high_blade_loading", (0.1, 0.02, deg(16.0), 0.0, deg(-2.0)), {}),
    ("large_angles", (0.1, 0.05, deg(16.0), 0.0, 0.0), {}),
    ("compressibility", (0.3, 0.03, deg(8.0), 0.0, deg(-6.0)), {"tip_mach": 0.7}),
    ("blade_stall", (0.3, 0.03, deg(8.0), 0.0, deg(-6.0)), {"stall_angle": deg(5.0)}),
])
def test_validity_flags(flag, state, options):
    r = closed_form_rotor(ARTICULATED, *state, **options)
    assert flag in r.warnings
    assert flag not in closed_form_rotor(ARTICULATED, 0.1, 0.04, deg(6.0), 0.0, deg(-2.0)).warnings


def test_blade_properties_are_validated():
    with pytest.raises(OutsideValidityError, match="flap_frequency"):
        BladeProperties(solidity=0.08, flap_frequency=0.9)
    with pytest.raises(OutsideValidityError, match="solidity"):
        BladeProperties(solidity=0.0)
