# Entry points of the forward-flight analyses (rotor_engine.forward.analysis): the inflow conversions and scales that
# the service routers used to compute, checked against independent sources.
# Sources: docs/physics/forward-rotor.md — §2.12 reference table (λ_H = 0.04 ↔ λ_T = 0.0513978, C_T/σ = 0.0164141,
# harmonic β = (0.840338°, 2.612195°, 0.874291°)) and the §2.15 plane tilts λ′ = λ + μδ_c (TPP δ_c = β₁c, NFP
# δ_c = −θ₁s), Conventions μ = V cos α/ΩR; docs/physics/trim.md — R5 (Glauert's momentum equation on the disk,
# λ_i = κC_T/(2√(μ² + (λ_c,T + λ_i/κ)²)) with λ_c,T = λ_T − λ_i, λ_T = λ + μβ₁c), the T1 table (α = 1.85409°,
# P_MR = 298.816 kW), the wind-tunnel outputs P_MR = C_Qρ A(ΩR)³, α_TPP = α + β₁c, P_req = (1 + k_TR)P_MR/η_m;
# rotor_engine.inflow.glauert as a second route to the momentum root.
# Tolerances: half a unit of the page's last printed digit; 1e-12 for identities and second routes.

import math

import numpy as np
import pytest

from rotor_engine.airfoils import LinearAirfoil
from rotor_engine.dynamics.flap import FlapProperties
from rotor_engine.errors import OutsideValidityError
from rotor_engine.forward import analysis
from rotor_engine.forward.closed_form import BladeProperties, closed_form_rotor
from rotor_engine.inflow.glauert import glauert_inflow
from rotor_engine.rotor import Linear, Rotor, linear_twist

deg = np.radians

# §2.12 case: μ = 0.25, θ₀ = 0.2 (root), θ_tw = −0.14, θ₁c = 0.02, θ₁s = −0.08 (HP), γ = 8, a = 5.73, C_d0 = 0.01,
# ν_β = 1 (per σ: σ = 1 for the blade; the rotor below has σ = 0.1, the per-σ values are the same).
MU, THETA_75, T1C, T1S = 0.25, 0.2 - 0.75 * 0.14, 0.02, -0.08
PAGE_BLADE = BladeProperties(solidity=1.0, lift_slope=5.73, drag_coefficient=0.01, twist=-0.14, lock_number=8.0)
ARTICULATED = FlapProperties(lock_number=8.0, flap_frequency=1.0)


def page_rotor(solidity=0.1, radius=1.0, blade_count=4, twist=-0.14):
    """A constant-chord, linearly twisted rotor with the page's airfoil (a = 5.73, C_d0 = 0.01)."""
    chord = solidity * np.pi * radius / blade_count  # σ = bc/(πR)
    return Rotor(radius, blade_count, Linear(chord, chord), linear_twist(twist), 0.0, LinearAirfoil(5.73,
                                                                                                    (0.01, 0.0, 0.0)))


def state(inflow=np.nan, mu=MU):
    return {"mu": mu, "collective": THETA_75, "theta_1c": T1C, "theta_1s": T1S, "inflow": inflow}


def test_tip_path_plane_inflow_of_the_page_gives_its_hub_plane_inflow():
    # page §2.12: λ_T = 0.0513978 is the TPP inflow of λ_H = 0.04
    result, converged, _, flags = analysis.closed_form_state(
        PAGE_BLADE, state(0.0513978), angle=None, plane="tip_path", momentum=False, kappa=1.0, mach=None,
        stall=deg(12.0))
    assert converged.all() and flags == ()
    assert result.inflow_ratio == pytest.approx(0.04, abs=5e-8)
    assert result.ct == pytest.approx(0.0164141, abs=5e-8)
    assert np.degrees([result.beta_0, result.beta_1c, result.beta_1s]) == pytest.approx(
        [0.840338, 2.612195, 0.874291], abs=5e-6)


@pytest.mark.parametrize("plane", ["tip_path", "no_feathering", "control"])
def test_prescribed_inflow_of_a_plane_is_the_hub_plane_inflow_plus_mu_delta_c(plane):
    # §2.15: λ_P = λ_HP + μδ_c with the solution's own tilt (TPP: β₁c, NFP and CP without δ₃: −θ₁s)
    lam_p = np.array([0.02, 0.05, 0.08])
    mu = np.array([0.1, 0.25, 0.4])
    result, converged, _, _ = analysis.closed_form_state(
        PAGE_BLADE, state(lam_p, mu), angle=None, plane=plane, momentum=False, kappa=1.0, mach=None, stall=deg(12.0))
    assert converged.all()
    delta_c = result.beta_1c if plane == "tip_path" else -np.full(3, T1S)
    assert result.inflow_ratio + mu * delta_c == pytest.approx(lam_p, abs=1e-13)
    # and the closed forms at that hub-plane inflow are the answer (a second route)
    again = closed_form_rotor(PAGE_BLADE, mu, result.inflow_ratio, THETA_75, T1C, T1S)
    assert again.ct == pytest.approx(result.ct, rel=1e-12)


def test_hub_plane_inflow_is_taken_as_given():
    result, converged, iterations, _ = analysis.closed_form_state(
        PAGE_BLADE, state(0.04), angle=None, plane="hub", momentum=False, kappa=1.0, mach=None, stall=deg(12.0))
    assert converged and iterations == 0
    assert result.ct == pytest.approx(0.0164141, abs=5e-8)  # page: C_T/σ = 0.0164141


@pytest.mark.parametrize("plane", ["hub", "tip_path", "no_feathering"])
@pytest.mark.parametrize("kappa", [1.0, 1.15])
def test_momentum_inflow_satisfies_glauerts_equation_on_the_disk(plane, kappa):
    mu = np.array([0.05, 0.15, 0.3])
    alpha_p = deg(np.array([2.0, -3.0, 6.0]))  # the plane's angle from the flight path, nose-down
    blade = BladeProperties(solidity=0.08, lift_slope=5.73, drag_coefficient=0.01, twist=deg(-8.0), lock_number=8.0)
    result, converged, _, _ = analysis.closed_form_state(
        blade, {**state(mu=mu), "collective": deg(8.0)}, angle=alpha_p, plane=plane, momentum=True, kappa=kappa,
        mach=None, stall=deg(12.0))
    assert converged.all()
    lam, ct, b1c = result.inflow_ratio, result.ct, result.beta_1c
    delta_c = alpha_p - result.planes.hub.angle  # α_HP = α_P − δ_c
    assert delta_c == pytest.approx(getattr(result.planes, plane).angle - result.planes.hub.angle, abs=1e-15)
    lam_tpp = lam + mu * b1c  # λ_T = λ_HP + μβ₁c
    # λ_c = μ tan α_P in the plane P, turned to the hub plane (λ′ = λ + μδ_c, §2.15), then to the disk
    lam_c_tpp = mu * np.tan(alpha_p) - mu * delta_c + mu * b1c
    lam_i = lam_tpp - lam_c_tpp
    # trim.md R5: λ_i = κC_T/(2√(μ² + (λ_c,T + λ_i/κ)²))
    assert lam_i == pytest.approx(kappa * ct / (2.0 * np.sqrt(mu**2 + (lam_c_tpp + lam_i / kappa) ** 2)), rel=1e-10)
    # second route: Glauert's inflow at that disk inflow, λ_c = μ tan α_disk
    glauert = glauert_inflow(ct, mu, np.arctan(lam_c_tpp / mu), kappa)
    assert glauert.inflow_ratio == pytest.approx(lam_tpp, rel=1e-10)


def test_momentum_inflow_refuses_non_positive_thrust():
    with pytest.raises(OutsideValidityError, match="positive thrust"):
        analysis.closed_form_state(PAGE_BLADE, {**state(), "collective": deg(-6.0)}, angle=0.0, plane="hub",
                                   momentum=True, kappa=1.0, mach=None, stall=deg(12.0))


def test_advance_ratio_of_a_speed():
    # Conventions: μ = V cos α/ΩR
    assert analysis.advance_ratio_of(200.0, speed=60.0, shaft_angle=deg(5.0)) == pytest.approx(
        60.0 * math.cos(deg(5.0)) / 200.0, rel=1e-15)
    assert analysis.advance_ratio_of(200.0, speed=60.0) == pytest.approx(0.3, rel=1e-15)
    assert analysis.advance_ratio_of(200.0, advance_ratio=0.2, speed=None) == 0.2


@pytest.mark.parametrize(("method", "limit"), [("closed_form", 0.5), ("numerical", 1.0)])
def test_advance_ratio_checks_mark_the_points_beyond_the_model(method, limit):
    speeds = np.array([0.5, 1.0, 1.01]) * limit * 200.0
    (failure,) = analysis.forward_rotor_checks(method, 200.0, speed=speeds)
    assert failure.parameter == "speed"
    assert failure.invalid.tolist() == [False, False, True]
    assert failure.reason == f"mu_out_of_range: the {method} model holds up to μ = {limit}"


def test_forward_rotor_entry_point_scales_and_notes():
    rotor = page_rotor(radius=5.0)
    rho, tip_speed = 1.2, 200.0
    found = analysis.forward_rotor(rotor, ARTICULATED, tip_speed, rho, collective=THETA_75, theta_1c=T1C,
                                   theta_1s=T1S, advance_ratio=MU, inflow_ratio=0.04)
    assert found.result.ct / rotor.solidity == pytest.approx(0.0164141, abs=5e-8)  # page's C_T/σ
    force = rho * np.pi * 5.0**2 * tip_speed**2  # ρA(ΩR)²
    assert found.quantities == pytest.approx({"force": force, "torque": force * 5.0, "power": force * tip_speed},
                                             rel=1e-15)
    assert found.converged and found.warnings == ()
    assert set(found.notes) == {"rotor", "flapping", "conventions", "stall", "inflow"}
    assert found.notes["inflow"].startswith("prescribed mean λ in the hub plane")


def test_forward_rotor_numerical_model_in_its_limit_gives_the_closed_forms():
    # forward-bet.md: uniform inflow, H = 1, no reversed flow, tangential drag, x₀ = 0 → the closed forms
    rotor = page_rotor()
    common = dict(collective=THETA_75, theta_1c=T1C, theta_1s=T1S, advance_ratio=MU, inflow_ratio=0.0513978,
                  control_plane="tip_path")
    closed = analysis.forward_rotor(rotor, ARTICULATED, 200.0, 1.2, **common)
    numerical = analysis.forward_rotor(rotor, ARTICULATED, 200.0, 1.2, method="numerical", **common,
                                       numerical_options={"harmonics": 1, "reversed_flow": False})
    assert numerical.result.ct == pytest.approx(closed.result.ct, rel=1e-10)
    assert numerical.result.beta_1c == pytest.approx(closed.result.beta_1c, rel=1e-10)


def test_forward_rotor_without_points_computes_nothing():
    found = analysis.forward_rotor(page_rotor(), ARTICULATED, 200.0, 1.2, collective=np.empty(0),
                                   theta_1c=np.empty(0), theta_1s=np.empty(0), advance_ratio=np.empty(0))
    assert found.result is None and found.flags == () and found.warnings == ()
    assert "Glauert's momentum inflow" in found.notes["inflow"]


def test_closed_forms_refuse_a_tapered_rotor_naming_the_chord():
    rotor = Rotor(1.0, 4, Linear(0.1, 0.05), linear_twist(-0.14), 0.0, LinearAirfoil(5.73, (0.01, 0.0, 0.0)))
    with pytest.raises(analysis.ClosedFormRotorError, match="constant chord") as raised:
        analysis.closed_form_blade(rotor, ARTICULATED)
    assert raised.value.parameter == "chord"


def test_closed_forms_refuse_a_drag_polynomial_naming_its_coefficients():
    rotor = Rotor(1.0, 4, Linear(0.08, 0.08), linear_twist(-0.14), 0.0, LinearAirfoil(5.73, (0.01, 0.0, 0.3)))
    with pytest.raises(analysis.ClosedFormRotorError, match="constant C_d0") as raised:
        analysis.closed_form_blade(rotor, ARTICULATED)
    assert raised.value.parameter == "airfoil.drag_coefficients"


def test_flap_properties_use_the_thrust_weighted_chord():
    # forward-bet.md: γ = ρac̄R⁴/I_b with c̄ = σπR/b
    rotor = page_rotor(solidity=0.08, radius=5.5)
    found = analysis.flap_properties(rotor, 1.225, None, flap_inertia=1500.0)
    chord = 0.08 * np.pi * 5.5 / 4
    assert found.lock_number == pytest.approx(1.225 * 5.73 * chord * 5.5**4 / 1500.0, rel=1e-12)


# trim.md reference aircraft: W = 33,320 N, ρ = 1.225693 kg/m³, R = 5.5 m, ΩR = 210 m/s, σ = 0.08, a = 5.73,
# C_d0 = 0.01, θ_tw = −8°, γ = 8, κ = 1.15, f = 1.1 m², h̄ = 0.25; T1: level at 40 m/s, x̄ = 0, no tail rotor.
RHO, W, R, TIP_SPEED = 1.225693, 33320.0, 5.5, 210.0
AIRCRAFT = dict(weight=W, tip_speed=TIP_SPEED, induced_power_factor=1.15, flat_plate_area=1.1, hub_height=0.25 * R)


def test_free_flight_trim_of_the_page_aircraft_t1():
    rotor = page_rotor(solidity=0.08, radius=R, twist=deg(-8.0))
    found = analysis.trim(rotor, ARTICULATED, [40.0], RHO, **AIRCRAFT)
    (row,) = found.result
    assert row["main_rotor_power"] / 1e3 == pytest.approx(298.816, abs=5e-4)  # page: P_MR = 298.816 kW
    assert np.degrees(row["shaft_angle"]) == pytest.approx(1.85409, abs=5e-6)  # page: α = 1.85409°
    assert row["converged"] and found.failures == ()
    assert list(found.notes) == ["trim", "rotor", "flapping", "conventions", "stall", "inflow", "airframe"]


def test_wind_tunnel_trim_outputs():
    rotor = page_rotor(solidity=0.08, radius=R, twist=deg(-8.0))
    alpha = deg(-3.0)
    found = analysis.trim(rotor, ARTICULATED, [30.0, 50.0], RHO, trim="wind_tunnel", shaft_angle=alpha,
                          tail_rotor_power_fraction=0.1, transmission_efficiency=0.9, on_failure="flag", **AIRCRAFT)
    scale = RHO * np.pi * R**2 * TIP_SPEED**2  # ρA(ΩR)²
    for speed, row in zip([30.0, 50.0], found.result, strict=True):
        assert row["advance_ratio"] == pytest.approx(speed * np.cos(alpha) / TIP_SPEED, rel=1e-15)
        assert row["ct"] == pytest.approx(W / scale, rel=1e-9)  # the target C_W
        assert (row["beta_1c"], row["beta_1s"]) == pytest.approx((0.0, 0.0), abs=1e-10)
        assert row["tip_path_plane_angle"] == pytest.approx(alpha + row["beta_1c"], abs=1e-15)
        assert row["required_power"] == pytest.approx(1.1 * row["main_rotor_power"] / 0.9, rel=1e-15)
        assert row["flight_path_angle"] is None and row["tail_rotor_thrust"] is None


def test_trim_checks_refuse_speeds_below_the_climb_rate():
    rotor = page_rotor(solidity=0.08, radius=R, twist=deg(-8.0))
    (failure,) = analysis.trim_checks(rotor, ARTICULATED, "closed_form", speeds=[2.0, 3.0, 10.0], climb_rate=-3.0)
    assert failure.parameter == "speed" and failure.invalid.tolist() == [True, False, False]


def test_trim_failure_reason_lists_the_residuals():
    assert analysis.trim_failure_reason("no trim", (0.5, -1e-3)) == (
        "no trim; residuals where the solver stopped: [0.5, -0.001]")
    assert analysis.trim_failure_reason("no trim", ()) == "no trim"


def test_momentum_inflow_meets_glauerts_equation_and_reports_the_climb_inflow():
    # forward-performance.md: λ′ = λ_c + C_T/(2√(μ² + λ′²)), λ_c = μ tan α, λ_i = κ(λ′ − λ_c), λ = λ_c + λ_i
    ct, mu, alpha, kappa = 0.0065, np.array([0.05, 0.2, 0.35]), deg(np.array([-4.0, 2.0, 8.0])), 1.15
    found = analysis.momentum_inflow(ct, mu, alpha, kappa, "drees")
    lam_c = found.quantities["climb_inflow_ratio"]
    assert lam_c == pytest.approx(mu * np.tan(alpha), rel=1e-15)
    ideal = lam_c + (found.result.inflow_ratio - lam_c) / kappa  # λ′
    assert ideal == pytest.approx(lam_c + ct / (2.0 * np.sqrt(mu**2 + ideal**2)), rel=1e-12)
    assert found.converged.all() and set(found.notes) == {"inflow", "inflow_gradients", "distribution"}


def test_energy_method_refuses_axial_descent_only():
    (failure,) = analysis.energy_method_checks([0.0, 0.0, 10.0], [-2.0, 2.0, -2.0])
    assert failure.parameter == "climb_rate" and failure.invalid.tolist() == [True, False, False]
