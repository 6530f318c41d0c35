# Numerical blade element model in forward flight (rotor_engine.forward.bet).
#
# Sources and tolerances:
# - docs/physics/forward-bet.md and the forward-flight reference it rests on (notes §2.12, §2.12.1, §2.12.2, §2.15):
#   the §2.12 test table (closed HP and TPP rows: half a unit of the printed last digit; numerical rows: 1e-4 relative
#   as the page states), the F1–F3 flapping table (1e-4 deg per column), the T2 stall values (α(1, 270°) = 10.2094°,
#   max 10.278° at x = 0.923, ψ = 260.25°), the reversed-flow area μ²/4, the energy identity's dissipation terms.
# - Closed forms written out below from the page (harmonic balance and the TPP coefficient integrals): the model
#   switched to its limit must reproduce them to 1e-12 (relative to the quantity's scale).
# - Second numerical routes: shooting x₀ = (I − Φ)⁻¹p of the page's periodic flap equation with scipy's solve_ivp
#   (1e-8 deg), scipy quad/dblquad of the span and disk integrals, the axial uniform BET of rotor_engine.axial,
#   Glauert's momentum equation, and planes' round trips (1e-12).
# - The energy identity C_Q = σ⟨∫λF_z⟩ − μC_H + dissipation (1e-12 of C_Q's scale) at every evaluated point (the
#   forward_rotor wrapper below), with each drag option's dissipation term checked against its closed form or a
#   disk quadrature, and as a hypothesis property.

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy import integrate, optimize

from rotor_engine.airfoils import AirfoilTable, LinearAirfoil, TableAirfoil
from rotor_engine.axial.blade_element import uniform_inflow_bet
from rotor_engine.errors import ConvergenceError, OutsideValidityError, RotorEngineError
from rotor_engine.forward import bet
from rotor_engine.forward.bet import DRAG_MODELS, FLAP_SOLUTIONS, TIP_LOSS_MODELS, reversed_flow_area
from rotor_engine.inflow.glauert import glauert_inflow
from rotor_engine.inflow.linear import LINEAR_INFLOW_MODELS
from rotor_engine.rotor import Linear, Rotor, Tabulated, linear_twist, tapered_chord

deg = np.radians
A, CD0 = 5.73, 0.01
RADIUS, BLADES = 5.5, 4


def forward_rotor(rotor, *args, **kwargs):
    """The model, with the energy identity checked at every point a test evaluates: C_Q = σ⟨∫λF_z⟩ − μC_H +
    dissipation, and σ⟨∫λF_z⟩ from the maps when requested. The flap work σ(a/γ)⟨β′(β″ + ν²β − M)⟩ vanishes for
    the Galerkin solution up to the iteration's residual: |work| ≤ σ(a/γ)Σk|b_k|·residual (β′'s coefficients are
    k·b_k and the Galerkin rows are the residual's projections)."""
    r = bet.forward_rotor(rotor, *args, **kwargs)
    balance = r.inflow_power - r.advance_ratio * r.ch + r.profile_power
    orders = np.concatenate(([0], np.repeat(np.arange(1, r.flap_harmonics.shape[-1] // 2 + 1), 2)))
    work = (rotor.solidity * rotor.airfoil.lift_curve_slope / np.min(kwargs["lock_number"])
            * np.sum(orders * np.abs(r.flap_harmonics), -1) * r.residual)
    assert np.all(np.abs(r.cq - balance) <= 1e-12 * np.max(np.abs(r.cq) + r.profile_power) + work)
    if r.maps is not None:
        assert np.allclose(inflow_power_from_maps(r), r.inflow_power, rtol=1e-12, atol=1e-16)
    return r


def inflow_power_from_maps(result):
    m = result.maps
    return np.mean(np.sum(m.weight * m.inflow_ratio * m.thrust_density, axis=-1), axis=-1)  # σ⟨∫λF_z⟩


def make_rotor(twist=0.0, sigma=0.1, root_cutout=0.0, airfoil=None, chord=None, twist_distribution=None):
    return Rotor(RADIUS, BLADES, chord or tapered_chord(sigma * np.pi * RADIUS / BLADES),
                 twist_distribution or linear_twist(twist), root_cutout, airfoil or LinearAirfoil(A, (CD0, 0.0, 0.0)))


def closed_forms(mu, lam, theta_0, twist, t1c, t1s, gamma, nu=1.0, kp=0.0, sigma=0.1, a=A, cd0=CD0):
    """The page's §2.12 closed forms with §2.12.1 harmonic balance, from hub-plane inputs (θ₀ at the root)."""
    eps = (nu * nu - 1.0) / gamma
    m2 = mu * mu
    matrix = [[nu * nu / gamma + kp * (1 + m2) / 8, 0.0, kp * mu / 6],
              [mu / 6, eps + kp * (1 / 8 + m2 / 16), 1 / 8 + m2 / 16],
              [kp * mu / 3, m2 / 16 - 1 / 8, eps + kp * (1 / 8 + 3 * m2 / 16)]]
    rhs = [theta_0 * (1 + m2) / 8 + twist * (1 / 10 + m2 / 12) + mu * t1s / 6 - lam / 6,
           t1c * (1 / 8 + m2 / 16),
           mu * theta_0 / 3 + mu * twist / 4 + t1s * (1 / 8 + 3 * m2 / 16) - mu * lam / 4]
    b0, b1c, b1s = np.linalg.solve(matrix, rhs)
    th0, c_b, s_b = theta_0 - kp * b0, t1c - kp * b1c, t1s - kp * b1s  # blade pitch
    lt, st_, ct_ = lam + mu * b1c, s_b + b1c, c_b - b1s  # tip-path plane
    h = a / 2
    ct = sigma * h * (th0 * (1 / 3 + m2 / 2) + twist * (1 + m2) / 4 + mu * st_ / 2 - lt / 2)
    ch_t = sigma * (cd0 * mu / 4 + h * (lt * mu * (th0 / 2 + twist / 4) + lt * st_ / 4 - b0 * ct_ / 6 + mu * b0**2 / 4))
    cy_t = sigma * h * (-b0 * mu * (3 * th0 / 4 + twist / 2) - b0 * st_ * (1 / 6 + m2 / 2) + 1.5 * mu * b0 * lt
                        - lt * ct_ / 4)
    cq = sigma * (cd0 / 8 * (1 + m2) + h * (lt * (th0 / 3 + twist / 4 + mu * st_ / 4) - lt**2 / 2 - m2 * b0**2 / 4
                                           + mu * b0 * ct_ / 6))
    return dict(ct=ct, ch=ch_t - b1c * ct, cy=cy_t - b1s * ct, cq=cq, ch_t=ch_t, cy_t=cy_t, lam_t=lt,
                beta=(b0, b1c, b1s), cmy=-sigma * a / (2 * gamma) * (nu * nu - 1) * b1c,
                cmx=-sigma * a / (2 * gamma) * (nu * nu - 1) * b1s)


def disk_mean(function):
    return integrate.dblquad(function, 0, 2 * np.pi, 0, 1, epsabs=1e-13)[0] / (2 * np.pi)


# Page §2.12 test point (internal radians): θ₀ = 0.2 at the root, θ_tw = −0.14, so θ_0.75 = 0.095.
PAGE = dict(mu=0.25, lam=0.04, theta_0=0.2, twist=-0.14, t1c=0.02, t1s=-0.08, gamma=8.0)


def page_point(**options):
    p = PAGE
    return forward_rotor(make_rotor(p["twist"]), p["mu"], p["theta_0"] + 0.75 * p["twist"], p["t1c"], p["t1s"],
                         lock_number=p["gamma"], inflow_ratio=p["lam"], **options)


def test_section_2_12_table_closed_rows_by_the_harmonic_limit():
    r = page_point(harmonics=1, reversed_flow=False)
    sigma = 0.1
    for value, page in ((r.ct, 0.0164141), (r.ch, 1.00816e-3), (r.cy, -1.69331e-4), (r.cq, 1.88890e-3),
                        (r.planes.tip_path.ch, 1.75650e-3), (r.planes.tip_path.cy, 8.11351e-5)):
        assert value / sigma == pytest.approx(page, rel=5e-6)  # half a unit of the page's 6th digit
    assert r.planes.tip_path.inflow_ratio == pytest.approx(0.0513978, abs=5e-8)
    assert np.degrees([r.beta_0, r.beta_1c, r.beta_1s]) == pytest.approx([0.840338, 2.612195, 0.874291], abs=5e-7)
    assert r.planes.tip_path.ch - r.ch == pytest.approx(r.beta_1c * r.ct, abs=1e-18)  # §2.15 test


@pytest.mark.parametrize("reversed_flow, page_values, page_beta", [
    (False, (0.0163882, 9.96183e-4, -1.85341e-4, 1.89086e-3), (0.839305, 2.606658, 0.863464)),
    (True, (0.0126817, -2.09893e-4, -2.41099e-4, 2.04595e-3), (0.820069, 2.570666, 0.867911)),  # C_Y at N_ψ = 360
], ids=["periodic", "periodic_reversed"])
def test_section_2_12_table_numerical_rows(reversed_flow, page_values, page_beta):
    r = page_point(harmonics=12, reversed_flow=reversed_flow, azimuth_points=360, radial_points=32)
    for value, page in zip((r.ct, r.ch, r.cy, r.cq), page_values, strict=True):
        assert value / 0.1 == pytest.approx(page, rel=1e-4)
    assert np.degrees([r.beta_0, r.beta_1c, r.beta_1s]) == pytest.approx(page_beta, abs=1e-5)


def test_yawed_drag_in_plane_force_matches_disk_quadrature():
    # Yawed drag (C_d/2)|U|(U_T, U_R) against the plain tangential (C_d/2)U_T²: the flapping is the same (drag does
    # not enter the flap equation), so C_H/σ changes by ⟨∫(C_d0/2)[(|U| − U_T)U_T sin ψ + |U|U_R cos ψ] dx⟩.
    mu = PAGE["mu"]
    yawed, tangential = page_point(drag="yawed", reversed_flow=False), page_point(reversed_flow=False)

    def change(x, psi):
        ut, ur = x + mu * np.sin(psi), mu * np.cos(psi)
        speed = np.hypot(ut, ur)
        return 0.5 * CD0 * ((speed - ut) * ut * np.sin(psi) + speed * ur * np.cos(psi))

    assert yawed.flap_harmonics == pytest.approx(tangential.flap_harmonics, abs=1e-15)
    assert (yawed.ch - tangential.ch) / 0.1 == pytest.approx(disk_mean(change), rel=1e-6)
    assert yawed.ct == pytest.approx(tangential.ct, rel=1e-14)


LIMIT_CASES = {
    "page_point": dict(PAGE),
    "spring_and_delta3": dict(PAGE, gamma=6.0, nu=1.12, kp=0.4),
    "high_mu": dict(mu=0.5, lam=-0.01, theta_0=0.25, twist=-0.2, t1c=0.03, t1s=-0.1, gamma=10.0, nu=1.05, kp=-0.3),
    "hover": dict(mu=0.0, lam=0.06, theta_0=0.15, twist=0.0, t1c=0.01, t1s=-0.02, gamma=5.0),
}


@pytest.mark.parametrize("case", list(LIMIT_CASES), ids=list(LIMIT_CASES))
def test_limit_reproduces_closed_forms_to_1e12(case):
    p = dict(nu=1.0, kp=0.0) | LIMIT_CASES[case]
    r = forward_rotor(make_rotor(p["twist"]), p["mu"], p["theta_0"] + 0.75 * p["twist"], p["t1c"], p["t1s"],
                      lock_number=p["gamma"], flap_frequency=p["nu"], pitch_flap_coupling=p["kp"],
                      inflow_ratio=p["lam"], harmonics=1, reversed_flow=False)
    c = closed_forms(p["mu"], p["lam"], p["theta_0"], p["twist"], p["t1c"], p["t1s"], p["gamma"], p["nu"], p["kp"])
    scale = abs(c["ct"])
    for name in ("ct", "ch", "cy", "cq", "cmx", "cmy"):
        assert getattr(r, name) == pytest.approx(c[name], abs=1e-12 * scale)
    assert r.planes.tip_path.inflow_ratio == pytest.approx(c["lam_t"], abs=1e-13)
    assert [r.beta_0, r.beta_1c, r.beta_1s] == pytest.approx(c["beta"], abs=1e-13)


FLAP_CASES = {  # γ, μ, λ, θ_0.75, θ_tw, θ₁c, θ₁s [deg]; harmonic and periodic β₀, β₁c, β₁s [deg]
    "F1": ((8, 0.25, 0.04, 8, -8, 0, 0), (5.0859, -4.3225, -1.6439), (5.0833, -4.3364, -1.6824)),
    "F2": ((8, 0.2, 0.02, 8, 0, 0, 0), (6.7921, -3.8860, -1.7757), (6.79087, -3.8944, -1.8011)),
    "F3": ((6, 0.1, 0.05, 6.5, -10, 1, -3), (1.3902, 1.8941, 0.8156), (1.3902, 1.8937, 0.8145)),
}


def flap_case(name, solution):
    (gamma, mu, lam, t75, tw, t1c, t1s), _, _ = FLAP_CASES[name]
    return forward_rotor(make_rotor(deg(tw)), mu, deg(t75), deg(t1c), deg(t1s), lock_number=gamma, inflow_ratio=lam,
                         harmonics=FLAP_SOLUTIONS[solution], reversed_flow=False)


@pytest.mark.parametrize("name", list(FLAP_CASES))
@pytest.mark.parametrize("solution", ["harmonic", "periodic"])
def test_flapping_table_page_2_12_1(name, solution):
    r = flap_case(name, solution)
    page = FLAP_CASES[name][1 if solution == "harmonic" else 2]
    assert np.degrees([r.beta_0, r.beta_1c, r.beta_1s]) == pytest.approx(page, abs=1e-4)


@pytest.mark.parametrize("name", list(FLAP_CASES))
def test_harmonic_and_periodic_differ_within_the_2_per_rev_content(name):
    harmonic, periodic = flap_case(name, "harmonic"), flap_case(name, "periodic")
    difference = np.abs(harmonic.flap_harmonics[:3] - periodic.flap_harmonics[:3]).max()
    two_per_rev = np.hypot(*periodic.flap_harmonics[3:5])
    assert 0 < difference <= two_per_rev
    assert np.degrees(difference) <= 0.04  # the page: "differ by up to 0.04°"
    if name == "F1":
        assert np.degrees(two_per_rev) == pytest.approx(0.26, abs=0.005)  # "(the 2/rev content, 0.26° at F1)"


def shooting_flap(gamma, mu, lam, theta_0, twist, t1c, t1s, nu=1.0, kp=0.0):
    """Periodic solution of the page's §2.12.1 flap equation, x₀ = (I − Φ)⁻¹p over one revolution (solve_ivp)."""
    def rhs(psi, y):
        s, c = np.sin(psi), np.cos(psi)
        m = 1 / 8 + mu * s / 3 + mu**2 * s**2 / 4
        damping = gamma * (1 / 8 + mu * s / 6)
        stiffness = nu**2 + gamma * mu * c * (1 / 6 + mu * s / 4) + gamma * kp * m
        force = gamma * (theta_0 * m + twist * (1 / 10 + mu * s / 4 + mu**2 * s**2 / 6) - lam * (1 / 6 + mu * s / 4)
                         + (t1c * c + t1s * s) * m)
        return np.array([y[1], force - damping * y[1] - stiffness * y[0]])

    def period(y0):
        return integrate.solve_ivp(rhs, (0, 2 * np.pi), y0, rtol=1e-12, atol=1e-14, dense_output=True)

    p = period([0.0, 0.0]).y[:, -1]
    homogeneous = np.column_stack([period(e).y[:, -1] - p for e in np.eye(2)])
    start = np.linalg.solve(np.eye(2) - homogeneous, p)
    psi = 2 * np.pi * np.arange(64) / 64
    beta = period(start).sol(psi)[0]
    spectrum = np.fft.rfft(beta) / 64
    return np.array([spectrum[0].real, 2 * spectrum[1].real, -2 * spectrum[1].imag,
                     2 * spectrum[2].real, -2 * spectrum[2].imag])


@pytest.mark.parametrize("name", ["F1", "F3"])
def test_periodic_flapping_equals_shooting(name):
    (gamma, mu, lam, t75, tw, t1c, t1s), _, _ = FLAP_CASES[name]
    r = flap_case(name, "periodic")
    expected = shooting_flap(gamma, mu, lam, deg(t75) - 0.75 * deg(tw), deg(tw), deg(t1c), deg(t1s))
    assert np.degrees(r.flap_harmonics[:5]) == pytest.approx(np.degrees(expected), abs=1e-8)


def test_periodic_flapping_with_spring_and_delta3_equals_shooting():
    r = forward_rotor(make_rotor(deg(-8)), 0.3, deg(9), deg(1), deg(-5), lock_number=7, flap_frequency=1.1,
                      pitch_flap_coupling=0.35, inflow_ratio=0.03, reversed_flow=False)
    expected = shooting_flap(7, 0.3, 0.03, deg(9) + 0.75 * deg(8), deg(-8), deg(1), deg(-5), nu=1.1, kp=0.35)
    assert np.degrees(r.flap_harmonics[:5]) == pytest.approx(np.degrees(expected), abs=1e-8)


def test_reversed_flow_circle_page_2_12_2():
    assert reversed_flow_area(0.3) == pytest.approx(0.0225, abs=1e-15)  # μ²/4
    assert forward_rotor(make_rotor(), 0.3, 0.1, lock_number=8, inflow_ratio=0.03).reversed_flow_area == 0.0225
    for mu, x0 in ((0.3, 0.1), (0.8, 0.2), (1.0, 0.0), (0.25, 0.3)):
        def annulus(psi, mu=mu, x0=x0):  # ∫x dx over x₀ ≤ x ≤ min(1, −μ sin ψ), the reversed part of the blade
            edge = min(1.0, -mu * np.sin(psi))
            return max(0.0, edge * edge - x0 * x0) / 2

        area = integrate.quad(annulus, np.pi, 2 * np.pi, epsabs=1e-14, limit=200)[0] / np.pi
        assert reversed_flow_area(mu, x0) == pytest.approx(area, abs=1e-10)  # quad across the kinks


def test_stall_diagnostics_trim_t2_page_2_12_2():
    # Closed trim T2 (page §4): HP θ.75 = 10.5788°, θ₁c = 1.36212°, θ₁s = −8.00143°, λ = 0.0440440, μ = 0.331707.
    rotor = make_rotor(deg(-8), sigma=0.08)
    r = forward_rotor(rotor, 0.331707, deg(10.5788), deg(1.36212), deg(-8.00143), lock_number=8,
                      inflow_ratio=0.0440440, shaft_angle=deg(5.66163), harmonics=1, reversed_flow=False)
    assert np.degrees([r.beta_0, r.beta_1c, r.beta_1s]) == pytest.approx([4.51257, 1.73407, -0.529615], abs=5e-5)
    assert np.degrees(r.planes.tip_path.angle) == pytest.approx(7.39570, abs=5e-5)
    assert np.degrees(r.retreating_tip_angle_of_attack) == pytest.approx(10.2094, abs=5e-5)
    assert np.degrees(r.max_angle_of_attack) == pytest.approx(10.278, abs=5e-4)
    assert (r.max_angle_radius, np.degrees(r.max_angle_azimuth)) == pytest.approx((0.923, 260.25), abs=1e-9)
    assert "blade_stall" not in r.warnings and "reversed_flow" in r.warnings  # 10.28° < 12°; plain loads, μ > 0.3
    power = r.cp * 1.225693 * np.pi * 5.5**2 * 210.0**3
    assert power / 1e3 == pytest.approx(453.177, abs=5e-4)  # the page's P_MR of T2 [kW]


@pytest.mark.parametrize("plane", ["hub", "tip_path"])
def test_retreating_tip_indicator_page_formula_in_any_plane(plane):
    r = page_point(harmonics=1, reversed_flow=False)
    q = getattr(r.planes, plane)
    expected = PAGE["theta_0"] + PAGE["twist"] - q.theta_1s - (q.inflow_ratio + q.beta_1c) / (1 - PAGE["mu"])
    assert r.retreating_tip_angle_of_attack == pytest.approx(expected, abs=1e-14)


DISSIPATION = {  # drag, reversed flow → (σC_d0/8)·factor(μ), the page's §2.12 energy identity terms
    ("tangential", False): lambda mu: 1 + 3 * mu**2,
    ("tangential", True): lambda mu: 1 + 3 * mu**2 + 3 * mu**4 / 8,
    ("yawed", True): lambda mu: 4 * disk_mean(lambda x, p: np.hypot(x + mu * np.sin(p), mu * np.cos(p)) ** 3),
}


@pytest.mark.parametrize("drag, reversed_flow", list(DISSIPATION), ids=["plain", "reversed", "yawed"])
@pytest.mark.parametrize("mu", [0.15, 0.45])
def test_energy_identity_each_drag_option(drag, reversed_flow, mu):
    r = forward_rotor(make_rotor(deg(-10)), mu, deg(9), deg(1.5), deg(-6), lock_number=7, inflow_ratio=0.025,
                      drag=drag, reversed_flow=reversed_flow, maps=True, azimuth_points=144)
    dissipation = 0.1 * CD0 / 8 * DISSIPATION[drag, reversed_flow](mu)
    assert r.profile_power == pytest.approx(dissipation, rel=1e-9)
    assert r.cq == pytest.approx(0.025 * r.ct - mu * r.ch + dissipation, abs=1e-9 * dissipation)


@pytest.mark.parametrize("drag, reversed_flow, page", [("tangential", False, 1.27), ("tangential", True, 1.2730375),
                                                       ("yawed", True, 1.423631)], ids=["plain", "reversed", "yawed"])
def test_dissipation_page_profile_factors_at_mu_0_3(drag, reversed_flow, page):
    # the page's §2.13 F_0 table at μ = 0.3: tangential 1.27, reversed_exact 1.2730375, yawed exact 1.423631
    r = forward_rotor(make_rotor(deg(-8)), 0.3, deg(8), lock_number=8, inflow_ratio=0.03, drag=drag,
                      reversed_flow=reversed_flow, azimuth_points=144)
    assert r.profile_power / (0.1 * CD0 / 8) == pytest.approx(page, abs=5e-7)


@pytest.mark.parametrize("model", list(LINEAR_INFLOW_MODELS))
def test_energy_identity_non_uniform_inflow_form(model):
    r = forward_rotor(make_rotor(deg(-8), root_cutout=0.15), 0.25, deg(8), deg(1), deg(-5), lock_number=8,
                      shaft_angle=deg(-5), inflow_model=model, maps=True, induced_power_factor=1.15)
    assert r.converged
    # reversed-flow drag (C_d0/2)|U_T|U_T over x₀ ≤ x ≤ 1: σ(C_d0/2)⟨∫|U_T|U_T² dx⟩
    dissipation = 0.1 * CD0 / 2 * integrate.dblquad(lambda x, p: np.abs(x + 0.25 * np.sin(p)) * (x + 0.25 * np.sin(p))
                                                    ** 2, 0, 2 * np.pi, 0.15, 1, epsabs=1e-13)[0] / (2 * np.pi)
    assert r.cq == pytest.approx(inflow_power_from_maps(r) - 0.25 * r.ch + dissipation, abs=1e-9 * r.cq)
    if model != "uniform":
        lam = r.maps.inflow_ratio
        assert np.ptp(lam) > 0.01 * r.induced_inflow_ratio  # the distribution is not uniform


@st.composite
def operating_points(draw):
    twist = deg(draw(st.floats(-16, 0)))
    clip = draw(st.one_of(st.none(), st.floats(0.8, 1.4)))
    drag = (draw(st.floats(0.006, 0.015)), 0.0, draw(st.floats(0.0, 0.5)))
    rotor = Rotor(draw(st.floats(1.0, 10.0)), draw(st.integers(2, 6)), tapered_chord(draw(st.floats(0.1, 0.6)),
                                                                                       draw(st.floats(0.5, 1.0))),
                  linear_twist(twist), draw(st.floats(0.0, 0.3)),
                  LinearAirfoil(draw(st.floats(4.5, 2 * np.pi)), drag, max_lift_coefficient=clip))
    kwargs = dict(
        advance_ratio=draw(st.floats(0.0, 0.9)), collective=deg(draw(st.floats(2.0, 14.0))),
        theta_1c=deg(draw(st.floats(-3, 3))), theta_1s=deg(draw(st.floats(-10, 2))),
        lock_number=draw(st.floats(3.0, 12.0)), flap_frequency=draw(st.floats(1.0, 1.2)),
        pitch_flap_coupling=draw(st.floats(-0.5, 0.5)), drag=draw(st.sampled_from(sorted(DRAG_MODELS))),
        reversed_flow=draw(st.booleans()), harmonics=draw(st.integers(1, 12)),
        tip_loss=draw(st.sampled_from(sorted(TIP_LOSS_MODELS))),
        inflow_model=draw(st.sampled_from(sorted(LINEAR_INFLOW_MODELS))), shaft_angle=deg(draw(st.floats(-10, 5))))
    if draw(st.booleans()):
        kwargs["inflow_ratio"] = draw(st.floats(0.0, 0.08))  # prescribed; else momentum inflow
    return rotor, kwargs


@given(operating_points())
def test_property_energy_identity(case):
    # the wrapper checks C_Q = σ⟨∫λF_z⟩ − μC_H + dissipation and σ⟨∫λF_z⟩ against the maps; here also the
    # dissipation against its own quadrature, (C_d/2)⟨∫σ(x)·{w U_T², |U|³}⟩ with the maps' angle of attack
    rotor, kwargs = case
    try:
        r = forward_rotor(rotor, **kwargs, diagnostics=False, maps=True)
    except ConvergenceError:
        # only a flat-topped lift curve may fail: with most of the disk at C_l,max the flap equation keeps almost
        # no aerodynamic damping (at ν_β = 1 nothing else damps the 1/rev flapping) and has no isolated solution
        assert rotor.airfoil.max_lift_coefficient is not None
        return
    except OutsideValidityError as error:  # Betz's B inside the cut-out, or no positive thrust for momentum
        assert error.parameter in ("tip_loss", "collective")
        return
    m, mu = r.maps, kwargs["advance_ratio"]
    ut, ur = m.radius + mu * np.sin(m.azimuth)[:, None], mu * np.cos(m.azimuth)[:, None]
    cd = rotor.airfoil.drag_coefficient(m.angle_of_attack)
    speed = np.abs(ut) if kwargs["reversed_flow"] else ut
    cube = np.hypot(ut, ur) ** 3 if kwargs["drag"] == "yawed" else speed * ut * ut
    local = rotor.local_solidity(m.radius)
    assert r.profile_power == pytest.approx(np.mean(np.sum(m.weight * local * 0.5 * cd * cube, -1)), rel=1e-12)


def hover_closed_form(sigma, theta_75, kappa=1.0):
    """Axial BET with momentum, §2.2 (2.2.23): C_T = (σa/2)(θ.75/3 − λ/2), λ = κ√(C_T/2)."""
    ct = optimize.brentq(lambda c: c - sigma * A / 2 * (theta_75 / 3 - kappa * np.sqrt(c / 2) / 2), 1e-12, 0.1,
                         xtol=1e-16)
    return ct, kappa * np.sqrt(ct / 2)


def test_mu_zero_momentum_equals_hover_closed_form_2_2_23():
    r = forward_rotor(make_rotor(deg(-8), sigma=0.08), 0.0, deg(8), lock_number=8, shaft_angle=0.0)
    ct, lam = hover_closed_form(0.08, deg(8))
    sigma_a = 0.08 * A
    assert lam == pytest.approx(sigma_a / 16 * (np.sqrt(1 + 64 * deg(8) / (3 * sigma_a)) - 1), rel=1e-13)
    assert r.ct == pytest.approx(ct, rel=1e-12) and r.inflow_ratio == pytest.approx(lam, rel=1e-12)
    assert r.cq == pytest.approx(0.08 * CD0 / 8 + ct**1.5 / np.sqrt(2), rel=1e-12)  # Eq. (2.2.25)
    assert r.beta_0 == pytest.approx(8 * ((deg(8) + 0.75 * deg(8)) / 8 - deg(8) / 10 - lam / 6), rel=1e-12)
    assert abs(r.beta_1c) < 1e-15 and abs(r.beta_1s) < 1e-15


@pytest.mark.parametrize("tip_loss", ["none", "betz"])
def test_mu_zero_equals_axial_uniform_bet(tip_loss):
    rotor = make_rotor(deg(-10), sigma=0.09, root_cutout=0.2)
    axial = uniform_inflow_bet(rotor, 30.0, 1.225, collective=deg(9), tip_loss=tip_loss)
    r = forward_rotor(rotor, 0.0, deg(9), lock_number=8, shaft_angle=0.0, tip_loss=tip_loss)
    assert r.ct == pytest.approx(axial.thrust_coefficient, rel=1e-12)
    assert r.inflow_ratio == pytest.approx(axial.inflow_ratio, rel=1e-12)
    assert r.cq == pytest.approx(axial.torque_coefficient, rel=1e-12)


def test_betz_mu_zero_closed_form_2_4():
    # §2.4: C_T = (σa/2)(θ₀(B³ − x₀³)/3 − λ(B² − x₀²)/2), B = 1 − √(2C_T)/b, prescribed λ, untwisted.
    x0, lam, theta = 0.15, 0.05, deg(10)
    r = forward_rotor(make_rotor(0.0, root_cutout=x0), 0.0, theta, lock_number=8, inflow_ratio=lam, tip_loss="betz")

    def thrust(c):
        b = 1 - np.sqrt(2 * c) / BLADES
        return 0.1 * A / 2 * (theta * (b**3 - x0**3) / 3 - lam * (b**2 - x0**2) / 2)

    ct = optimize.brentq(lambda c: thrust(c) - c, 1e-6, 0.05, xtol=1e-16)
    assert r.ct == pytest.approx(ct, rel=1e-12)


def test_prandtl_mu_zero_matches_span_quadrature_2_4():
    # §2.4 Prandtl factor F = (2/π)arccos(exp(−(b/2)(1 − x)/(xφ))), φ = λ/x, on the lift; prescribed uniform λ.
    lam, theta = 0.05, deg(10)

    def lift(x):
        factor = 2 / np.pi * np.arccos(np.exp(-(BLADES / 2) * (1 - x) / lam))
        return 0.1 * A / 2 * factor * (theta * x * x - lam * x)

    ct = integrate.quad(lift, 0, 1, epsabs=1e-15, limit=200)[0]
    errors = [abs(forward_rotor(make_rotor(0.0), 0.0, theta, lock_number=8, inflow_ratio=lam, tip_loss="prandtl",
                                radial_points=n).ct / ct - 1) for n in (24, 48)]
    assert errors[0] < 1e-6 and errors[1] < 1e-11  # F ∝ √(1 − x): graded tip stations keep Gauss' accuracy


def linear_table(machs=(0.0,)):
    alpha = (-1e5, 1e5)  # wide enough for every cell's angle (α grows without bound near U_T = 0)
    lift = AirfoilTable(machs, alpha, [[A * deg(a)] * len(machs) for a in alpha], "lift")
    drag = AirfoilTable(machs, alpha, [[CD0] * len(machs) for _ in alpha], "drag")
    return TableAirfoil("linear", lift, drag)


@pytest.mark.parametrize("inflow", ["prescribed", "momentum"])
def test_linear_airfoil_table_reproduces_the_linear_model(inflow):
    given = dict(inflow_ratio=0.03) if inflow == "prescribed" else dict(shaft_angle=deg(-4))
    kwargs = dict(lock_number=8, tip_mach=0.6, **given)
    linear = forward_rotor(make_rotor(deg(-8)), 0.35, deg(9), deg(1), deg(-6), **kwargs)
    table = forward_rotor(make_rotor(deg(-8), airfoil=linear_table((0.0, 0.5, 1.5))), 0.35, deg(9), deg(1), deg(-6),
                          **kwargs)
    for name in ("ct", "ch", "cy", "cq", "inflow_ratio", "max_angle_of_attack"):
        assert getattr(table, name) == pytest.approx(getattr(linear, name), rel=1e-10, abs=1e-15)
    assert table.flap_harmonics == pytest.approx(linear.flap_harmonics, abs=1e-11)  # table round-off ~1e-12
    assert table.iterations >= linear.iterations


def test_nonlinear_airfoil_iterates_to_the_tolerance():
    clipped = LinearAirfoil(A, (0.008, -0.01, 0.5), max_lift_coefficient=0.9)
    kwargs = dict(lock_number=8, inflow_ratio=0.01, maps=True)
    r = forward_rotor(make_rotor(deg(-8), airfoil=clipped), 0.35, deg(11), deg(1), deg(-7), **kwargs)
    linear = forward_rotor(make_rotor(deg(-8), airfoil=LinearAirfoil(A, (0.008, -0.01, 0.5))), 0.35, deg(11),
                           deg(1), deg(-7), **kwargs)
    assert linear.iterations == 1  # linear lift: one Newton step solves the flap equation
    assert r.converged and r.iterations > 1 and r.residual <= 1e-12
    assert r.ct < linear.ct  # the clipped lift carries less
    m = r.maps
    lift = m.thrust_density / (0.5 * 0.1 * (m.radius + 0.35 * np.sin(m.azimuth)[:, None]) ** 2)  # C_l = F_z/(½U_T²)
    assert np.abs(lift).max() <= 0.9 * (1 + 1e-12) and np.abs(lift).max() > 0.9 * (1 - 1e-12)


def test_airfoil_table_with_mach_columns_and_range_flag():
    alpha = (-10.0, 0.0, 10.0)
    lift = AirfoilTable((0.3, 0.8), alpha, [[-0.9, -1.1], [0.0, 0.0], [0.9, 1.1]], "lift")
    drag = AirfoilTable((0.3, 0.8), alpha, [[0.012, 0.02], [0.008, 0.012], [0.012, 0.02]], "drag")
    airfoil = TableAirfoil("short", lift, drag)
    r = forward_rotor(make_rotor(deg(-8), airfoil=airfoil), 0.3, deg(8), deg(1), deg(-5), lock_number=8,
                      shaft_angle=deg(-5), tip_mach=0.65, maps=True)
    assert r.converged and "airfoil_table_range" in r.warnings
    m = r.maps
    mu = 0.3
    ut, ur = m.radius + mu * np.sin(m.azimuth)[:, None], mu * np.cos(m.azimuth)[:, None]
    assert m.mach == pytest.approx(0.65 * np.hypot(ut, ur), rel=1e-14)
    assert r.advancing_tip_mach == pytest.approx(1.3 * 0.65)
    assert r.cq == pytest.approx(inflow_power_from_maps(r) - mu * r.ch + r.profile_power, abs=1e-12)


def test_momentum_inflow_satisfies_glauert_on_the_tip_path_plane():
    alpha, kappa, mu = deg(-4), 1.15, 0.2
    r = forward_rotor(make_rotor(deg(-8), sigma=0.08), mu, deg(8), deg(1), deg(-4), lock_number=8,
                      shaft_angle=alpha, induced_power_factor=kappa)
    climb_tpp = mu * np.tan(alpha) + mu * r.beta_1c  # λ_c,TPP = λ_c,HP + μβ₁c (the page's trim, R5)
    ideal = climb_tpp + r.induced_inflow_ratio / kappa
    assert r.induced_inflow_ratio == pytest.approx(kappa * r.ct / (2 * np.hypot(mu, ideal)), rel=1e-11)
    disk = glauert_inflow(r.ct, mu, np.arctan(climb_tpp / mu), kappa)
    assert r.planes.tip_path.inflow_ratio == pytest.approx(disk.inflow_ratio, rel=1e-11)
    assert r.inflow_ratio == pytest.approx(mu * np.tan(alpha) + r.induced_inflow_ratio, rel=1e-13)


@pytest.mark.parametrize("plane", ["tip_path", "no_feathering", "control"])
def test_inflow_plane_round_trip_page_2_15(plane):
    kwargs = dict(lock_number=8, pitch_flap_coupling=0.3, flap_frequency=1.05)
    hub = forward_rotor(make_rotor(deg(-8)), 0.3, deg(8), deg(1), deg(-4), inflow_ratio=0.03, shaft_angle=deg(-3),
                        **kwargs)
    q = getattr(hub.planes, plane)
    other = forward_rotor(make_rotor(deg(-8)), 0.3, deg(8), deg(1), deg(-4), inflow_ratio=q.inflow_ratio,
                          shaft_angle=q.angle, inflow_plane=plane, **kwargs)
    assert other.inflow_ratio == pytest.approx(hub.inflow_ratio, abs=1e-14)
    assert other.shaft_angle == pytest.approx(hub.shaft_angle, abs=1e-14)
    assert other.flap_harmonics == pytest.approx(hub.flap_harmonics, abs=1e-13)


def test_sweep_equals_pointwise():
    mu = np.array([[0.0, 0.2], [0.45, 0.8]])
    theta_1s = np.array([0.0, deg(-6)])
    kwargs = dict(lock_number=np.array([6.0, 9.0]), shaft_angle=deg(-3), tip_mach=0.6, tip_loss="betz",
                  inflow_model="drees")
    sweep = forward_rotor(make_rotor(deg(-8)), mu, deg(9), deg(1), theta_1s, **kwargs)
    assert sweep.ct.shape == (2, 2) and sweep.flap_harmonics.shape == (2, 2, 25)
    for i, j in np.ndindex(2, 2):
        point = forward_rotor(make_rotor(deg(-8)), mu[i, j], deg(9), deg(1), theta_1s[j],
                              **(kwargs | dict(lock_number=kwargs["lock_number"][j])))
        for name in ("ct", "cq", "ch", "cy", "inflow_ratio", "max_angle_of_attack", "retreating_tip_angle_of_attack"):
            assert getattr(sweep, name)[i, j] == pytest.approx(getattr(point, name), rel=1e-10, abs=1e-14, nan_ok=True)
        assert sweep.planes.tip_path.inflow_ratio[i, j] == pytest.approx(point.planes.tip_path.inflow_ratio, rel=1e-10)


def test_general_chord_and_twist_tables_against_disk_quadrature():
    # Piecewise-linear chord and twist tables, root cut-out, H = 1 plain loads: C_T from the model's own β equals
    # the disk integral of σ(x)(a/2)U_T(U_Tθ − U_P), adaptive in x across the tables' kinks.
    chord = Tabulated((0.0, 0.4, 1.0), (0.5, 0.45, 0.3))
    twist = Tabulated((0.0, 0.5, 1.0), (0.0, deg(-5), deg(-12)))
    rotor = Rotor(RADIUS, BLADES, chord, twist, 0.1, LinearAirfoil(A, (CD0, 0.0, 0.0)))
    mu, lam, t75, t1c, t1s = 0.2, 0.03, deg(9), deg(1), deg(-4)
    coarse, fine = (forward_rotor(rotor, mu, t75, t1c, t1s, lock_number=8, inflow_ratio=lam, harmonics=1,
                                  reversed_flow=False, radial_points=n, azimuth_points=36) for n in (32, 256))
    b0, b1c, b1s = fine.beta_0, fine.beta_1c, fine.beta_1s

    def thrust(x, p):
        s, c = np.sin(p), np.cos(p)
        theta = t75 + twist(x) - twist(0.75) + t1c * c + t1s * s
        up = lam + x * (-b1c * s + b1s * c) + mu * (b0 + b1c * c + b1s * s) * c
        ut = x + mu * s
        return rotor.local_solidity(x) * A / 2 * ut * (ut * theta - up)

    psi = 2 * np.pi * np.arange(16) / 16  # the ψ-integrand is a trigonometric polynomial of degree 4: exact
    expected = integrate.quad(lambda x: np.mean(thrust(x, psi)), 0.1, 1, points=(0.4, 0.5), epsabs=1e-15)[0]
    errors = [abs(r.ct / expected - 1) for r in (coarse, fine)]
    assert errors[1] < 1e-6 and errors[1] < errors[0] / 16  # Gauss across the tables' kinks: O(N_x^−2)


def test_maps_integrate_to_the_thrust():
    r = page_point(maps=True)
    m = r.maps
    assert m.radius.shape == (72, 24) and m.azimuth.shape == (72,)
    assert np.mean(np.sum(m.weight * m.thrust_density, -1)) == pytest.approx(r.ct, rel=1e-13)
    assert np.sum(m.weight, -1) == pytest.approx(np.ones(72), abs=1e-14)


def test_advance_ratio_one_runs_and_flags():
    r = forward_rotor(make_rotor(deg(-8)), 1.0, deg(5), 0.0, deg(-2), lock_number=6, inflow_ratio=0.0)
    assert r.converged and np.isnan(r.retreating_tip_angle_of_attack) and r.reversed_flow_area == 0.25
    plain = forward_rotor(make_rotor(deg(-8)), 0.35, deg(5), lock_number=6, inflow_ratio=0.02, reversed_flow=False)
    assert "reversed_flow" in plain.warnings


def test_flags_of_the_page():
    heavy = forward_rotor(make_rotor(deg(-8), sigma=0.05), 0.3, deg(20), deg(2), deg(-10), lock_number=8,
                          shaft_angle=deg(-8), tip_mach=0.72)
    assert {"blade_stall", "high_blade_loading", "compressibility", "large_angles"} <= set(heavy.warnings)
    assert heavy.ct_over_sigma > 0.12 and heavy.advancing_tip_mach > 0.9
    up = forward_rotor(make_rotor(deg(-8)), 0.3, deg(2), lock_number=8, shaft_angle=deg(-12), inflow_model="coleman")
    assert "wake_skew_reversed" in up.warnings and up.wake_skew > np.pi / 2
    assert forward_rotor(make_rotor(), 0.2, deg(8), lock_number=8, inflow_ratio=0.03).warnings == ()


@pytest.mark.parametrize("kwargs, error, match", [
    (dict(advance_ratio=1.2), OutsideValidityError, "mu_out_of_range"),
    (dict(advance_ratio=-0.1), OutsideValidityError, "non-negative"),
    (dict(azimuth_points=40), OutsideValidityError, "4H"),
    (dict(radial_points=6), OutsideValidityError, "radial_points"),
    (dict(drag="radial"), OutsideValidityError, "unknown drag"),
    (dict(tip_loss="goldstein"), OutsideValidityError, "unknown tip_loss"),
    (dict(inflow_model="mangler", shaft_angle=0.0), OutsideValidityError, "unknown inflow_model"),
    (dict(inflow_plane="rotor"), OutsideValidityError, "unknown inflow_plane"),
    (dict(inflow_ratio=None), RotorEngineError, "either inflow_ratio"),
    (dict(inflow_model="drees"), RotorEngineError, "plane angle"),
    (dict(lock_number=0.0), OutsideValidityError, "Lock number"),
    (dict(flap_frequency=0.9), OutsideValidityError, "flap frequency"),
    (dict(collective=np.nan), OutsideValidityError, "collective must be finite"),
    (dict(inflow_ratio=None, shaft_angle=0.0, collective=deg(-10)), OutsideValidityError, "positive thrust"),
    (dict(max_iterations=1, tip_loss="betz"), ConvergenceError, "did not converge"),
])
def test_bad_inputs(kwargs, error, match):
    given = dict(advance_ratio=0.2, collective=deg(8), lock_number=8.0, inflow_ratio=0.03) | kwargs
    with pytest.raises(error, match=match):
        forward_rotor(make_rotor(deg(-8)), **given)


def test_registries_expose_their_keys():
    assert set(DRAG_MODELS) == {"tangential", "yawed"}
    assert set(TIP_LOSS_MODELS) == {"none", "prandtl", "betz"}
    assert FLAP_SOLUTIONS == {"harmonic": 1, "periodic": 12}


def test_linear_chord_object_is_accepted():
    r = forward_rotor(Rotor(RADIUS, BLADES, Linear(0.5, 0.3), linear_twist(deg(-8))), 0.2, deg(8), lock_number=8,
                      inflow_ratio=0.03)
    assert r.converged


def test_fourier_basis_galerkin_operator_equals_projection_of_the_operator():
    # rotor_engine.numerics.harmonics: ⟨φ_k L[φ_l]⟩ against the projection of L[f] = f″ + Cf′ + (K₀ + K)f computed
    # from the exact derivatives of a random trigonometric polynomial; evaluate() against the samples.
    from rotor_engine.numerics.harmonics import evaluate, fourier_basis, galerkin_operator, synthesize

    basis = fourier_basis(5, 24)
    rng = np.random.default_rng(3)
    coefficients = rng.normal(size=(2, 11))
    damping, stiffness = rng.normal(size=(2, 24)), rng.normal(size=(2, 24))
    f, df, ddf = synthesize(basis, coefficients)
    psi = basis.azimuth
    direct = coefficients[:, :1] + sum(coefficients[:, 2 * k - 1, None] * np.cos(k * psi)
                                       + coefficients[:, 2 * k, None] * np.sin(k * psi) for k in range(1, 6))
    assert f == pytest.approx(direct, abs=1e-13)
    operator = galerkin_operator(basis, damping, stiffness, np.array([1.3, 0.7]))
    applied = ddf + damping * df + (np.array([[1.3], [0.7]]) + stiffness) * f
    assert np.einsum("pkl,pl->pk", operator, coefficients) == pytest.approx(applied @ basis.projection.T, abs=1e-12)
    value, slope = evaluate(basis, coefficients[:, None, :], np.broadcast_to(psi, (2, 24)))
    assert value == pytest.approx(f, abs=1e-13) and slope == pytest.approx(df, abs=1e-12)
    with pytest.raises(OutsideValidityError, match="4H"):
        fourier_basis(5, 23)


def test_settings_kept_with_the_rotor_are_checked_by_type():
    # the checked settings are kept per rotor, keyed on the settings' values and types: 12.0 == 12, but a float
    # harmonic count is refused even after the integer one was accepted; a point given as numbers and the same
    # point as one-element arrays give the same answer
    rotor = make_rotor(deg(-8))
    kwargs = dict(lock_number=8.0, inflow_ratio=0.03, diagnostics=False)
    first = forward_rotor(rotor, 0.3, deg(8), deg(1), deg(-4), harmonics=12, **kwargs)
    with pytest.raises(OutsideValidityError, match="harmonics must be an integer"):
        forward_rotor(rotor, 0.3, deg(8), deg(1), deg(-4), harmonics=12.0, **kwargs)
    again = forward_rotor(rotor, np.array([0.3]), deg(8), deg(1), deg(-4), harmonics=12, **kwargs)
    assert again.ct[0] == first.ct and np.array_equal(again.flap_harmonics[0], first.flap_harmonics)
    with pytest.raises(OutsideValidityError, match="mu_out_of_range"):
        forward_rotor(rotor, 1.2, deg(8), deg(1), deg(-4), **kwargs)
