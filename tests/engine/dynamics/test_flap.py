"""Hover flap dynamics (notes §3.1–3.6.3) against ``docs/physics/flap-dynamics.md`` and second routes.

Sources and tolerances:
- the page's values (§1–§4): ν_β² = 1.278947 (e = 0.05, K_β/(I_bΩ²) = 0.2); M_θ, M_λ, M_β′ = 0.116667, 0.154177,
  0.108958 (e = 0.05); s = −0.5 ± 0.866025i (γ = 8, e = 0, ν_β = 1) and −0.435832 ± 0.942867i (γ = 8, e = 0.05);
  the cyclic response β₁c, β₁s, Δ, gain = 1.955990°, −0.293399°, 81.4692°, 0.988936 and, with K_P = 0.5,
  1.405975°, −0.913884°, 56.9761°, 0.838444 (γ = 8, e = 0, ν_β² = 1.15, θ₁s = −2°); C_My = −7.50055e-5 (σ = 0.08,
  a = 5.73, γ = 8, ν_β² = 1.15, β₁c = 1°). Tolerance: half a unit of the last quoted digit;
- closed forms at e = 0 (1/8, 1/10, 1/6, 1/8; Δ = 90°; the μ = 0 mean row of the forward-flight harmonic balance);
- second routes: quadrature of the hinge moments and of the uniform blade's S_b and I_b (1e-12); a time march of the
  strip-theory hinge moment (Gauss quadrature in x, no M coefficients) to its periodic state for β₀, β₁c, β₁s (1e-9);
  the logarithmic decrement of a time march for the eigenvalues (1e-7); the root moments K_β·β summed over the blades
  and 7200 azimuths for the hub moments (1e-9 relative).
"""

import numpy as np
import pytest
from scipy.integrate import quad, solve_ivp

from rotor_engine.dynamics.flap import (
    FlapProperties,
    coning_angle,
    cyclic_response,
    flap_properties,
    hover_flap,
    hover_flap_modes,
    hub_moment_coefficients,
    hub_moments,
    offset_coefficients,
    rotating_flap_frequency,
    uniform_blade_flap_inertia,
)
from rotor_engine.errors import NoSolutionError, OutsideValidityError, RotorEngineError
from rotor_engine.rotor import Linear, Rotor

DEG = np.pi / 180


def _rotor(blade_count=4, solidity=0.08, radius=5.0):
    chord = solidity * np.pi * radius / blade_count
    return Rotor(radius=radius, blade_count=blade_count, chord=Linear(chord, chord))  # notes airfoil, a = 5.73


def test_offset_coefficients_page_e005():
    m = offset_coefficients(0.05)
    assert (m.pitch, m.inflow, m.flap_rate) == pytest.approx((0.116667, 0.154177, 0.108958), abs=5e-7)


def test_offset_coefficients_central_hinge_closed_form():
    m = offset_coefficients(0.0)
    assert (m.pitch, m.twist, m.inflow, m.flap_rate) == pytest.approx((1 / 8, 1 / 10, 1 / 6, 1 / 8), rel=1e-15)


@pytest.mark.parametrize("e", [0.0, 0.05, 0.2])
def test_offset_coefficients_equal_hinge_moment_quadrature(e):
    m = offset_coefficients(e)
    moments = [quad(lambda x, n=n, p=p: 0.5 * (x - e) ** p * x**n, e, 1.0, epsabs=1e-15)[0]
               for n, p in ((2, 1), (3, 1), (1, 1), (1, 2))]  # lift moment about the hinge, U_T = x
    assert (m.pitch, m.twist, m.inflow, m.flap_rate) == pytest.approx(moments, rel=1e-12)


def test_flap_frequency_page_e005_spring02_and_quadrature():
    e, radius, mass, spring_ratio = 0.05, 1.0, 1.0, 0.2
    inertia = quad(lambda r: mass * (r - e * radius) ** 2, e * radius, radius)[0]
    static = quad(lambda r: mass * (r - e * radius), e * radius, radius)[0]  # S_b
    quadrature = 1.0 + e * radius * static / inertia + spring_ratio
    assert rotating_flap_frequency(e, spring_ratio) ** 2 == pytest.approx(1.278947, abs=5e-7)
    assert rotating_flap_frequency(e, spring_ratio) ** 2 == pytest.approx(quadrature, rel=1e-12)
    assert uniform_blade_flap_inertia(mass, radius, e) == pytest.approx(inertia, rel=1e-12)


@pytest.mark.parametrize(("e", "nu2", "expected"), [(0.0, 1.0, -0.5 + 0.866025j),
                                                    (0.05, 1.078947, -0.435832 + 0.942867j)])
def test_hover_eigenvalues_page_3_6_2(e, nu2, expected):
    properties = FlapProperties(lock_number=8.0, flap_frequency=float(rotating_flap_frequency(e)), hinge_offset=e)
    assert properties.flap_frequency**2 == pytest.approx(nu2, abs=5e-7)
    values = [complex(m.real, m.imag) for m in hover_flap_modes(properties)]
    assert values == pytest.approx([expected, expected.conjugate()], abs=5e-7)


def test_hover_eigenvalues_equal_time_march_log_decrement():
    properties = FlapProperties(lock_number=6.0, flap_frequency=1.1, hinge_offset=0.04,
                                pitch_flap_coupling=np.arctan(0.3))
    m = offset_coefficients(0.04)
    damping, stiffness = 6.0 * m.flap_rate, 1.1**2 + 6.0 * m.pitch * 0.3  # the page's equation, written out

    def peak(t, x):
        return x[1]
    peak.direction = -1.0  # β′ falls through 0: a maximum of β
    march = solve_ivp(lambda t, x: [x[1], -stiffness * x[0] - damping * x[1]], (0.0, 30.0), [1.0, 0.0],
                      method="DOP853", rtol=1e-12, atol=1e-14, events=peak)
    times, peaks = march.t_events[0][1:4], march.y_events[0][1:4, 0]
    period = np.mean(np.diff(times))
    sigma = np.mean(np.log(peaks[1:] / peaks[:-1])) / period
    leading = hover_flap_modes(properties)[0]
    assert leading.real == pytest.approx(sigma, abs=1e-7)
    assert leading.imag == pytest.approx(2 * np.pi / period, abs=1e-7)


@pytest.mark.parametrize(("kp", "expected"), [(0.0, (1.955990, -0.293399, 81.4692, 0.988936)),
                                              (0.5, (1.405975, -0.913884, 56.9761, 0.838444))])
def test_cyclic_response_page_3_6_3(kp, expected):
    properties = FlapProperties(lock_number=8.0, flap_frequency=np.sqrt(1.15), pitch_flap_coupling=np.arctan(kp))
    response = cyclic_response(properties, 0.0, -2.0 * DEG)
    beta_1c, beta_1s, lag, gain = expected
    assert (response.beta_1c / DEG, response.beta_1s / DEG, response.gain) == pytest.approx((beta_1c, beta_1s, gain),
                                                                                            abs=5e-7)
    assert response.phase_lag / DEG == pytest.approx(lag, abs=5e-5)  # quoted to four decimals


def test_articulated_rotor_tip_path_plane_parallel_to_no_feathering_plane():
    response = cyclic_response(FlapProperties(lock_number=7.0, flap_frequency=1.0), 1.5 * DEG, -3.0 * DEG)
    assert response.phase_lag == pytest.approx(np.pi / 2, rel=1e-15)
    assert (response.beta_1c, response.beta_1s) == pytest.approx((3.0 * DEG, 1.5 * DEG), rel=1e-14)
    assert response.gain == pytest.approx(1.0, rel=1e-15)


def test_stiff_hub_lags_less_than_90_deg():
    assert cyclic_response(FlapProperties(lock_number=8.0, flap_frequency=1.12)).phase_lag < np.pi / 2


def _periodic_flapping(properties, root_pitch, twist, theta_1c, theta_1s, inflow):
    """β₀, β₁c, β₁s of the periodic state of a time march whose hinge moment is strip theory by Gauss quadrature."""
    e, gamma, kp = properties.hinge_offset, properties.lock_number, properties.pitch_flap_ratio
    nodes, weights = np.polynomial.legendre.leggauss(8)
    x, w = e + 0.5 * (1 - e) * (nodes + 1), 0.5 * (1 - e) * weights

    def rhs(psi, state):
        beta, rate = state
        pitch = root_pitch + twist * x + theta_1c * np.cos(psi) + theta_1s * np.sin(psi) - kp * beta
        lift = x * x * pitch - x * (inflow + (x - e) * rate)  # U_T² θ − U_T U_P per (a/2)ρc(ΩR)²
        moment = 0.5 * gamma * np.sum(w * (x - e) * lift)  # hinge moment / (I_bΩ²)
        return [rate, moment - properties.flap_frequency**2 * beta]

    revs = 16  # transients decay as exp(−γM_β′ψ/2): e^{-38} here
    psi = np.linspace(2 * np.pi * (revs - 1), 2 * np.pi * revs, 256, endpoint=False)
    march = solve_ivp(rhs, (0.0, 2 * np.pi * revs), [0.0, 0.0], t_eval=psi, method="DOP853", rtol=1e-12, atol=1e-14)
    beta = march.y[0]
    return beta.mean(), 2 * np.mean(beta * np.cos(psi)), 2 * np.mean(beta * np.sin(psi))


def test_response_equals_periodic_state_of_strip_theory_time_march():
    properties = FlapProperties(lock_number=7.0, flap_frequency=1.09, hinge_offset=0.05,
                                pitch_flap_coupling=np.radians(20.0))
    collective, twist, theta_1c, theta_1s, inflow = 9 * DEG, -10 * DEG, 1.2 * DEG, -2.5 * DEG, 0.06
    result = hover_flap(properties, collective, theta_1c, theta_1s, twist=twist, inflow_ratio=inflow)
    march = _periodic_flapping(properties, collective - 0.75 * twist, twist, theta_1c, theta_1s, inflow)
    assert (result.beta_0, result.beta_1c, result.beta_1s) == pytest.approx(march, abs=1e-9)


def test_coning_equals_forward_flight_harmonic_balance_mean_row_at_hover():
    gamma, nu, kp, root_pitch, twist, inflow = 8.0, 1.1, 0.4, 0.2, -0.14, 0.05
    properties = FlapProperties(lock_number=gamma, flap_frequency=nu, pitch_flap_coupling=np.arctan(kp))
    mean_row = (root_pitch / 8 + twist / 10 - inflow / 6) / (nu**2 / gamma + kp / 8)  # μ = 0
    assert coning_angle(properties, root_pitch, twist, inflow) == pytest.approx(mean_row, rel=1e-14)


def test_momentum_inflow_from_thrust_coefficient():
    properties = FlapProperties(lock_number=8.0, flap_frequency=1.0)
    by_thrust = hover_flap(properties, 8 * DEG, thrust_coefficient=0.0072)
    by_inflow = hover_flap(properties, 8 * DEG, inflow_ratio=0.06)  # λ = √(C_T/2), notes Eq. (1.1.9)
    assert by_thrust.inflow_ratio == pytest.approx(0.06, rel=1e-14)
    assert by_thrust.beta_0 == pytest.approx(by_inflow.beta_0, rel=1e-14)


def test_hub_moment_page_3_5_and_root_moment_sum():
    gamma, nu2, blades, radius, rho, omega, lift_slope = 8.0, 1.15, 4, 5.0, 1.225, 30.0, 5.73
    rotor = _rotor(blades, 0.08, radius)
    inertia = rho * lift_slope * rotor.chord(0.75) * radius**4 / gamma
    cmx, cmy = hub_moment_coefficients(1.0 * DEG, 0.0, flap_frequency=np.sqrt(nu2), lock_number=gamma,
                                       solidity=rotor.solidity, lift_slope=lift_slope)
    assert cmy == pytest.approx(-7.50055e-5, abs=5e-11)
    assert cmx == pytest.approx(0.0, abs=1e-20)
    spring = inertia * omega**2 * (nu2 - 1.0)  # K_β, e = 0
    beta_1c, beta_1s = 1.0 * DEG, -0.4 * DEG
    azimuth = np.linspace(0.0, 2 * np.pi, 7200, endpoint=False)[:, None] + 2 * np.pi * np.arange(blades) / blades
    root = spring * (beta_1c * np.cos(azimuth) + beta_1s * np.sin(azimuth))  # K_β β of each blade
    pitch = np.mean(np.sum(-root * np.cos(azimuth), axis=1))  # a blade up over the tail pitches the nose down
    roll = np.mean(np.sum(-root * np.sin(azimuth), axis=1))
    mx, my = hub_moments(beta_1c, beta_1s, flap_frequency=np.sqrt(nu2), flap_inertia=inertia, omega=omega,
                         blade_count=blades)
    assert (mx, my) == pytest.approx((roll, pitch), rel=1e-9)
    scale = rho * np.pi * radius**2 * (omega * radius) ** 2 * radius  # C_M = M/(ρA(ΩR)²R)
    assert pitch / scale == pytest.approx(-7.50055e-5 * 1.0, abs=5e-11)


def test_hover_flap_with_rotor_gives_consistent_coefficients_and_moments():
    rotor, rho, omega = _rotor(), 1.1, 32.0
    properties = flap_properties(lock_number=8.0, flap_frequency=1.07, rotor=rotor, air_density=rho)
    result = hover_flap(properties, 8 * DEG, 0.5 * DEG, -2 * DEG, inflow_ratio=0.05, rotor=rotor, omega=omega)
    scale = rho * rotor.disk_area * (omega * rotor.radius) ** 2 * rotor.radius
    assert result.pitch_moment == pytest.approx(result.cmy * scale, rel=1e-12)
    assert result.roll_moment == pytest.approx(result.cmx * scale, rel=1e-12)
    assert result.cmy < 0 < result.beta_1c  # forward tilt pitches the nose down
    assert result.eigenvalues[0].frequency == pytest.approx(abs(result.eigenvalues[0].imag) * omega / (2 * np.pi))


def test_flap_properties_routes_agree():
    rotor, rho, e = _rotor(), 1.225, 0.04
    constant = rho * rotor.airfoil.lift_curve_slope * rotor.chord(0.75) * rotor.radius**4
    by_mass = flap_properties(blade_mass_per_length=9.0, hinge_offset=e, rotor=rotor, air_density=rho)
    inertia = 9.0 * rotor.radius**3 * (1 - e) ** 3 / 3
    assert by_mass.flap_inertia == pytest.approx(inertia, rel=1e-14)
    assert by_mass.lock_number == pytest.approx(constant / inertia, rel=1e-14)
    assert by_mass.flap_frequency**2 == pytest.approx(1 + 1.5 * e / (1 - e), rel=1e-14)
    by_spring = flap_properties(flap_inertia=inertia, flap_spring=0.1 * inertia * 30.0**2, hinge_offset=e,
                                rotor=rotor, air_density=rho, omega=30.0)
    assert by_spring.flap_frequency**2 == pytest.approx(1 + 1.5 * e / (1 - e) + 0.1, rel=1e-14)
    by_lock = flap_properties(lock_number=by_mass.lock_number, rotor=rotor, air_density=rho, hinge_offset=e)
    assert by_lock.flap_inertia == pytest.approx(inertia, rel=1e-14)


def test_sweep_broadcasts_like_single_points():
    properties = FlapProperties(lock_number=8.0, flap_frequency=1.05, pitch_flap_coupling=0.3)
    collective = np.radians([4.0, 8.0, 12.0])
    sweep = hover_flap(properties, collective, 0.0, -2 * DEG, twist=-8 * DEG, inflow_ratio=[0.03, 0.05, 0.07])
    for i, (c, lam) in enumerate(zip(collective, [0.03, 0.05, 0.07], strict=True)):
        point = hover_flap(properties, c, 0.0, -2 * DEG, twist=-8 * DEG, inflow_ratio=lam)
        assert sweep.beta_0[i] == pytest.approx(float(point.beta_0), rel=1e-15)
        assert sweep.beta_1c[i] == pytest.approx(float(point.beta_1c), rel=1e-15)


def test_validity_flags():
    quiet = hover_flap(FlapProperties(lock_number=8.0, flap_frequency=1.0), 8 * DEG, inflow_ratio=0.05,
                       rotor=_rotor())
    assert quiet.warnings == ()
    loud = hover_flap(FlapProperties(lock_number=8.0, flap_frequency=1.2, hinge_offset=0.05), 25 * DEG,
                      inflow_ratio=0.02, rotor=_rotor(blade_count=2))
    text = " ".join(loud.warnings)
    for phrase in ("stall angle", "coning above", "rigid-blade", "first order in e", "2/rev"):
        assert phrase in text
    assert loud.max_angle_of_attack > np.radians(12.0)
    assert "rigid blade" in " ".join(loud.assumptions) and loud.model == "rigid_flap_hover"
    assert (loud.flap_frequency, loud.lock_number) == (1.2, 8.0)


@pytest.mark.parametrize(("kwargs", "error", "match"), [
    ({"lock_number": -1.0, "flap_frequency": 1.0}, OutsideValidityError, "lock_number"),
    ({"lock_number": 8.0, "flap_frequency": 1.0, "hinge_offset": 1.0}, OutsideValidityError, "hinge offset"),
    ({"lock_number": 8.0, "flap_frequency": 1.0, "pitch_flap_coupling": 2.0}, OutsideValidityError, "delta_3"),
])
def test_bad_properties_raise(kwargs, error, match):
    with pytest.raises(error, match=match):
        FlapProperties(**kwargs)


def test_bad_inputs_raise():
    with pytest.raises(RotorEngineError, match="exactly one of lock_number"):
        flap_properties(lock_number=8.0, flap_inertia=100.0)
    with pytest.raises(RotorEngineError, match="air density") as raised:
        flap_properties(flap_inertia=100.0, rotor=_rotor())
    assert raised.value.parameter == "air_density"
    with pytest.raises(RotorEngineError, match="needs the flap inertia"):
        flap_properties(lock_number=8.0, flap_spring=1e4)
    properties = FlapProperties(lock_number=8.0, flap_frequency=1.0)
    with pytest.raises(RotorEngineError, match="exactly one of inflow_ratio"):
        hover_flap(properties, 8 * DEG)
    with pytest.raises(OutsideValidityError, match="thrust coefficient"):
        hover_flap(properties, 8 * DEG, thrust_coefficient=-0.001)
    divergent = FlapProperties(lock_number=8.0, flap_frequency=1.0, pitch_flap_coupling=-np.arctan(1.5))
    with pytest.raises(NoSolutionError, match="diverges"):
        coning_angle(divergent, 0.1)
    assert hover_flap_modes(divergent)[0].real > 0  # ν² + γK_P/8 < 0: a real root in the right half plane
