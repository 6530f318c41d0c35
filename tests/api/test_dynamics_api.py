"""Contract tests of the blade-dynamics and stability endpoints through the ASGI transport.

Expected numbers are the physics reference's values, the ones the engine tests under tests/engine/dynamics/ assert,
at the same tolerances (half a unit of the last quoted digit unless the page states one):
- docs/physics/flap-dynamics.md: M_θ, M_λ, M_β′ = 0.116667, 0.154177, 0.108958 (e = 0.05); s = −0.5 ± 0.866025i
  (γ = 8, e = 0, ν_β = 1) and −0.435832 ± 0.942867i (γ = 8, e = 0.05); β₁c, β₁s, Δ, gain = 1.955990°, −0.293399°,
  81.4692°, 0.988936 and with K_P = 0.5 1.405975°, −0.913884°, 56.9761°, 0.838444 (γ = 8, ν_β² = 1.15,
  θ₁s = −2°); C_My = −7.50055e-5 per degree of β₁c (σ = 0.08, a = 5.73, γ = 8, ν_β² = 1.15); the Floquet table
  (γ = 8, ν_β = 1) and the critical μ at γ = 8 (2.2282 reversed flow, 1.3919 closed form, through +1), and the
  determinant identities det Φ = exp(−πγ/4) (closed form) and exp(−πγ(1/4 + μ⁴/32)) (reversed flow, e = 0);
- docs/physics/aeroelastic-stability.md: the pitch–flap table (γ = 8, ν_β = 1, c/R = 0.06, k_f/c = 0.25, a = 2π),
  its eigenvalues at ν_θ = 4, the decoupled case and the sensitivity cases; the typical section (a = −0.2,
  x_α = 0.1, μ = 20, r_α² = 0.24, σ_h = 0.4); the flap–lag eigenvalue table and the R = 0.2 row of the
  critical-collective table (2e-4 rad), the R = 0 six digits and the 3/4-radius option (1e-5 rad).
Angles cross the API in degrees; sums, ratios and unit factors are checked against their definitions (1 lbf ft =
0.3048 × 4.4482216152605 N m, 1 ft = 0.3048 m).
"""

import math

import pytest

from service.config import Settings
from tests.api.conftest import assert_problem

pytestmark = pytest.mark.anyio

DEG = math.degrees(1.0)
#: A four-bladed rotor of σ = 0.08 with the notes' airfoil (a = 5.73).
RADIUS = 5.0
ROTOR = {"radius": RADIUS, "blade_count": 4, "chord": 0.08 * math.pi * RADIUS / 4, "tip_speed": 200.0}
LBF_FT = 0.3048 * 4.4482216152605  # [N m]


async def _post(client, path: str, body: dict) -> dict:
    response = await client.post(path, json=body)
    assert response.status_code == 200, response.text
    return response.json()


def _complex(mode: dict) -> complex:
    return complex(mode["real"], mode["imag"])


# --- POST /v1/dynamics/flap -----------------------------------------------------------------------------------------


async def _flap(client, rotor: dict, **operating) -> dict:
    return await _post(client, "/v1/dynamics/flap", {"rotor": {**ROTOR, **rotor}, **operating})


async def test_hover_eigenvalues_page(client):
    articulated = await _flap(client, {"lock_number": 8.0, "flap_frequency": 1.0}, collective=8.0, inflow_ratio=0.05)
    assert [_complex(m) for m in articulated["eigenvalues"]] == pytest.approx([-0.5 + 0.866025j, -0.5 - 0.866025j],
                                                                              abs=5e-7)
    offset = await _flap(client, {"lock_number": 8.0, "hinge_offset": 0.05}, collective=8.0, inflow_ratio=0.05)
    assert offset["flap_frequency"] ** 2 == pytest.approx(1.078947, abs=5e-7)
    assert [_complex(m) for m in offset["eigenvalues"]] == pytest.approx([-0.435832 + 0.942867j,
                                                                          -0.435832 - 0.942867j], abs=5e-7)
    m = offset["hinge_moment_coefficients"]
    assert (m["pitch"], m["inflow"], m["flap_rate"]) == pytest.approx((0.116667, 0.154177, 0.108958), abs=5e-7)
    mode = articulated["eigenvalues"][0]
    assert mode["label"] == "flap" and mode["stable"] and mode["mode"] == [
        {"dof": "flap", "real": 1.0, "imag": 0.0, "share": 1.0}]
    assert mode["damping_ratio"] == pytest.approx(0.5, abs=5e-7)  # −Re s/|s|, |s| = 1
    assert mode["frequency"] == pytest.approx(0.866025 * 40.0 / (2 * math.pi), abs=5e-6)  # Ω = 200/5 rad/s


@pytest.mark.parametrize(("kp", "expected"), [(0.0, (1.955990, -0.293399, 81.4692, 0.988936)),
                                              (0.5, (1.405975, -0.913884, 56.9761, 0.838444))])
async def test_cyclic_response_page(client, kp, expected):
    rotor = {"lock_number": 8.0, "flap_frequency": math.sqrt(1.15), "pitch_flap_coupling": math.degrees(math.atan(kp))}
    body = await _flap(client, rotor, collective=8.0, theta_1s=-2.0, inflow_ratio=0.05)
    beta_1c, beta_1s, lag, gain = expected
    assert (body["beta_1c"], body["beta_1s"], body["gain"]) == pytest.approx((beta_1c, beta_1s, gain), abs=5e-7)
    assert body["phase_lag"] == pytest.approx(lag, abs=5e-5)
    assert body["pitch_flap_ratio"] == pytest.approx(kp, rel=1e-14)


async def test_hub_moments_page_and_their_definitions(client):
    body = await _flap(client, {"lock_number": 8.0, "flap_frequency": math.sqrt(1.15)}, collective=8.0,
                       theta_1s=-2.0, inflow_ratio=0.05)
    assert body["cmy"] == pytest.approx(-7.50055e-5 * body["beta_1c"], rel=1e-5)  # C_My per degree of β₁c
    assert body["cmx"] == pytest.approx(-7.50055e-5 * body["beta_1s"], rel=1e-5)
    rho, omega = body["atmosphere"]["density"], body["omega"]
    assert omega == 200.0 / RADIUS
    assert body["flap_inertia"] == pytest.approx(rho * 5.73 * ROTOR["chord"] * RADIUS**4 / 8.0, rel=1e-14)
    scale = rho * math.pi * RADIUS**2 * (omega * RADIUS) ** 2 * RADIUS  # C_M = M/(ρA(ΩR)²R)
    assert body["pitch_moment"] == pytest.approx(body["cmy"] * scale, rel=1e-12)
    assert body["roll_moment"] == pytest.approx(body["cmx"] * scale, rel=1e-12)
    assert body["pitch_moment"] < 0 < body["beta_1c"]  # forward tilt pitches the nose down


async def test_articulated_rotor_flaps_90_degrees_behind_the_cyclic(client):
    body = await _flap(client, {"lock_number": 7.0}, collective=6.0, theta_1c=1.5, theta_1s=-3.0, inflow_ratio=0.05)
    assert body["flap_frequency"] == 1.0 and body["phase_lag"] == pytest.approx(90.0, rel=1e-15)
    assert (body["beta_1c"], body["beta_1s"]) == pytest.approx((3.0, 1.5), rel=1e-14)  # β₁c = −θ₁s, β₁s = θ₁c
    assert body["gain"] == pytest.approx(1.0, rel=1e-15)


async def test_coning_from_momentum_inflow_equals_the_given_inflow(client):
    flap = {"lock_number": 8.0, "flap_frequency": 1.05}
    given = await _flap(client, flap, collective=8.0, inflow_ratio=0.06)
    by_ct = await _flap(client, flap, collective=8.0, ct=0.0072)  # λ = √(C_T/2) = 0.06
    assert by_ct["inflow_ratio"] == pytest.approx(0.06, rel=1e-14)
    assert by_ct["beta_0"] == pytest.approx(given["beta_0"], rel=1e-13)
    rho, omega = by_ct["atmosphere"]["density"], by_ct["omega"]
    thrust = 0.0072 * rho * math.pi * RADIUS**2 * (omega * RADIUS) ** 2  # T = C_T ρA(ΩR)²
    by_thrust = await _flap(client, flap, collective=8.0, thrust=thrust)
    assert by_thrust["beta_0"] == pytest.approx(given["beta_0"], rel=1e-12)
    assert "sqrt(C_T/2)" in by_thrust["models"]["inflow"]


async def test_sweep_equals_single_points(client):
    flap = {"lock_number": 8.0, "flap_frequency": 1.05, "pitch_flap_coupling": 15.0, "twist": -8.0}
    collective, inflow = [4.0, 8.0, 12.0], [0.03, 0.05, 0.07]
    sweep = await _flap(client, flap, collective=collective, theta_1s=-2.0, inflow_ratio=inflow)
    assert sweep["valid"] == [True] * 3 and sweep["errors"] == []
    assert sweep["theta_1s"] == [-2.0] * 3 and sweep["theta_1c"] == [0.0] * 3
    for i in (0, 2):
        point = await _flap(client, flap, collective=collective[i], theta_1s=-2.0, inflow_ratio=inflow[i])
        for name in ("beta_0", "beta_1c", "beta_1s", "cmy", "pitch_moment", "max_angle_of_attack"):
            assert point[name] == sweep[name][i], name
        assert point["valid"] is True


async def test_us_units_convert_the_hub_moments_and_inertia(client):
    body = {"rotor": {**ROTOR, "lock_number": 8.0, "flap_frequency": 1.1}, "collective": 8.0, "theta_1s": -2.0,
            "inflow_ratio": 0.05}
    si = await _post(client, "/v1/dynamics/flap", body)
    us = await _post(client, "/v1/dynamics/flap?units=us", body)
    assert us["pitch_moment"] == pytest.approx(si["pitch_moment"] / LBF_FT, rel=1e-12)
    assert us["flap_inertia"] == pytest.approx(si["flap_inertia"] / LBF_FT, rel=1e-12)  # 1 slug ft² = 1 lbf ft s²
    assert us["units"]["pitch_moment"] == "lbf*ft" and us["units"]["flap_inertia"] == "slug*ft**2"
    assert us["beta_1c"] == si["beta_1c"] and us["units"]["beta_1c"] == "deg"
    assert us["units"]["eigenvalues.frequency"] == "Hz"


async def test_validity_flags_name_the_limits(client):
    quiet = await _flap(client, {"lock_number": 8.0}, collective=8.0, inflow_ratio=0.05)
    assert quiet["warnings"] == []
    loud = await _flap(client, {"lock_number": 8.0, "flap_frequency": 1.2, "blade_count": 2}, collective=25.0,
                       inflow_ratio=0.02)
    text = " ".join(loud["warnings"])
    for phrase in ("stall angle", "coning above", "rigid-blade", "2/rev"):
        assert phrase in text
    assert loud["max_angle_of_attack"] > 12.0
    assert "rigid blade" in " ".join(loud["assumptions"]) and loud["model"] == "rigid_flap_hover"


async def test_flap_errors_name_the_fields(client):
    base = {"rotor": ROTOR, "collective": 8.0, "inflow_ratio": 0.05}
    assert_problem(await client.post("/v1/dynamics/flap", json=base), 422, "rotor.lock_number")
    flap = {**ROTOR, "lock_number": 8.0}
    assert_problem(await client.post("/v1/dynamics/flap", json={**base, "rotor": flap, "ct": 0.006}), 422, "body")
    no_speed = {k: v for k, v in flap.items() if k != "tip_speed"}
    assert_problem(await client.post("/v1/dynamics/flap", json={"rotor": no_speed, "collective": 8.0,
                                                               "thrust": 1e4}), 422, "rotor.omega")
    table = {**flap, "twist": {"x": [0.0, 1.0], "values": [0.0, -8.0]}}
    assert_problem(await client.post("/v1/dynamics/flap", json={**base, "rotor": table}), 422, "rotor.twist")
    divergent = {**flap, "pitch_flap_coupling": -60.0}  # ν² + γM_θK_P = 1 − √3 < 0: no steady coning
    body = assert_problem(await client.post("/v1/dynamics/flap", json={**base, "rotor": divergent}), 422,
                          "rotor.pitch_flap_coupling")
    assert body["title"] == "No solution"


async def test_without_rotor_speed_there_are_no_hertz_and_no_moments(client):
    rotor = {k: v for k, v in ROTOR.items() if k != "tip_speed"}
    body = await _post(client, "/v1/dynamics/flap", {"rotor": {**rotor, "lock_number": 8.0, "flap_frequency": 1.1},
                                                     "collective": 8.0, "inflow_ratio": 0.05})
    assert body["omega"] is None and body["roll_moment"] is None and body["pitch_moment"] is None
    assert body["eigenvalues"][0]["frequency"] is None and body["cmy"] is not None


# --- POST /v1/stability/flap-floquet --------------------------------------------------------------------------------

FLOQUET = "/v1/stability/flap-floquet"
#: The page's Floquet table (γ = 8, ν_β = 1, e = 0): (μ, model, |Λ|, continued s).
FLOQUET_TABLE = [
    (0.0, "reversed_flow", 0.0432139, -0.5 + 0.866025j),
    (0.3, "reversed_flow", 0.0430767, -0.500506 + 0.847445j),
    (0.5, "reversed_flow", 0.0421662, -0.503906 + 0.829667j),
    (0.0, "closed_form", 0.0432139, -0.5 + 0.866025j),
    (0.3, "closed_form", 0.0432139, -0.5 + 0.847924j),
]


@pytest.mark.parametrize("model", ["reversed_flow", "closed_form"])
async def test_floquet_table_page_as_one_sweep(client, model):
    rows = [row for row in FLOQUET_TABLE if row[1] == model]
    body = await _post(client, FLOQUET, {"lock_number": 8.0, "advance_ratio": [r[0] for r in rows], "model": model})
    for i, (_, _, modulus, exponent) in enumerate(rows):
        assert [m["modulus"] for m in body["multipliers"][i]] == pytest.approx([modulus] * 2, abs=5e-8)
        continued = [(s["real"], s["imag"]) for s in body["exponents_continued"][i]]  # each part to six decimals
        assert continued == [pytest.approx((exponent.real, exponent.imag), abs=5e-7),
                             pytest.approx((exponent.real, -exponent.imag), abs=5e-7)]
    assert [s["imag"] for s in body["exponents"][0]] == pytest.approx([-0.133975, 0.133975], abs=5e-7)  # principal
    assert body["stable"] == [True] * len(rows) and body["locked"] == [False] * len(rows)
    assert body["valid"] == [True] * len(rows) and body["model"] == model
    assert body["hover_frequency"] == pytest.approx(0.866025, abs=5e-7)


@pytest.mark.parametrize(("model", "critical"), [("reversed_flow", 2.2282), ("closed_form", 1.3919)])
async def test_critical_advance_ratio_page_gamma_8(client, model, critical):
    body = await _post(client, FLOQUET, {"lock_number": 8.0, "advance_ratio": 0.3, "model": model,
                                         "find_boundary": True})
    assert body["critical_advance_ratio"] == pytest.approx(critical, abs=1e-4)
    assert body["crossing"] == 1 and body["critical_multiplier"]["real"] == pytest.approx(1.0, abs=1e-9)
    assert body["boundary_refinement"]["converged"] and abs(body["boundary_refinement"]["residual"]) < 1e-9
    assert "boundary" in body["models"]


async def test_determinant_identities(client):
    mu = [0.0, 0.4, 0.8, 1.0]
    closed = await _post(client, FLOQUET, {"lock_number": 6.0, "advance_ratio": mu, "model": "closed_form"})
    assert closed["transition_determinant"] == pytest.approx([math.exp(-math.pi * 6.0 / 4)] * 4, rel=1e-10)
    reversed_flow = await _post(client, FLOQUET, {"lock_number": 8.0, "advance_ratio": mu})
    expected = [math.exp(-math.pi * 8.0 * (0.25 + m**4 / 32)) for m in mu]
    assert reversed_flow["transition_determinant"] == pytest.approx(expected, rel=1e-10)
    assert reversed_flow["residual"] < 1e-10 and reversed_flow["converged"]


async def test_heavily_damped_flapping_keeps_liouvilles_product(client):
    """γ = 49: the smaller real multiplier (e^-50 and less) is below the entries' roundoff; it comes from
    det Φ = exp(−πγ(1/4 + μ⁴/32)) (reversed flow, e = 0, μ ≤ 1), so the exponents sum to −(γ/2)(1/4 + μ⁴/32)."""
    mu = [0.3, 1.0, 2.0]
    body = await _post(client, FLOQUET, {"lock_number": 49.0, "advance_ratio": mu})
    for i, m in enumerate(mu[:2]):
        total = sum(s["real"] for s in body["exponents"][i])
        assert total == pytest.approx(-(49.0 / 2) * (0.25 + m**4 / 32), rel=1e-9)
    assert body["locked"] == [True] * 3 and body["stable"] == [True] * 3


async def test_a_tiny_advance_ratio_answers_as_hover(client):
    hover = await _post(client, FLOQUET, {"lock_number": 1.4, "flap_frequency": 1.4, "hinge_offset": 0.3,
                                          "advance_ratio": 0.0})
    tiny = await _post(client, FLOQUET, {"lock_number": 1.4, "flap_frequency": 1.4, "hinge_offset": 0.3,
                                         "advance_ratio": 5e-324})
    assert [m["modulus"] for m in tiny["multipliers"]] == pytest.approx([m["modulus"] for m in hover["multipliers"]],
                                                                        rel=1e-12)


async def test_advance_ratio_beyond_the_model_is_null_in_a_sweep_and_422_alone(client):
    body = await _post(client, FLOQUET, {"lock_number": 8.0, "advance_ratio": [0.3, 6.0, 0.5]})
    assert body["valid"] == [True, False, True]
    assert body["errors"] == [{"index": 1, "field": "advance_ratio", "value": 6.0,
                               "reason": "the advance ratio must lie in [0, 5]"}]
    for name in ("advance_ratio", "multipliers", "exponents", "exponents_continued", "transition_determinant",
                 "stable", "locked"):
        assert body[name][1] is None and body[name][0] is not None, name
    assert body["multipliers"][2][0]["modulus"] == pytest.approx(0.0421662, abs=5e-8)
    assert_problem(await client.post(FLOQUET, json={"lock_number": 8.0, "advance_ratio": 6.0}), 422,
                   "advance_ratio")


async def test_closed_form_beyond_its_range_is_flagged(client):
    body = await _post(client, FLOQUET, {"lock_number": 8.0, "advance_ratio": 0.6, "model": "closed_form"})
    assert any("regression model" in w for w in body["warnings"])
    assert body["critical_advance_ratio"] is None and body["boundary_refinement"] is None


async def test_floquet_work_is_bounded_before_it_starts(app, client):
    app.state.settings = Settings(max_work=1_000_000)
    body = assert_problem(await client.post(FLOQUET, json={"lock_number": 8.0, "advance_ratio": 2.0}), 422,
                          "advance_ratio")
    assert "exceeds the limit" in body["detail"]


# --- POST /v1/stability/pitch-flap ----------------------------------------------------------------------------------

PITCH_FLAP = "/v1/stability/pitch-flap"
BLADE = {"lock_number": 8.0, "flap_frequency": 1.0, "chord_ratio": 0.06, "radius_of_gyration": 0.25,
         "lift_curve_slope": 2 * math.pi}


@pytest.mark.parametrize(("x_a", "x_i", "k_p", "divergence", "flutter", "omega"), [
    (0.0, 0.05, 0.0, 2.58779, 3.34607, 2.50477),
    (0.0, 0.10, 0.0, 3.66788, 5.38441, 4.38812),
    (0.05, 0.10, 0.0, 2.74361, 3.46898, 2.63695),
    (0.0, 0.10, 0.3, 3.24956, 5.53123, 4.54403),
])
async def test_pitch_flap_table_page(client, x_a, x_i, k_p, divergence, flutter, omega):
    body = await _post(client, PITCH_FLAP, {**BLADE, "aerodynamic_center_offset": x_a, "center_of_gravity_offset": x_i,
                                            "pitch_flap_coupling": math.degrees(math.atan(k_p))})
    assert body["divergence_torsion_frequency"] == pytest.approx(divergence, abs=6e-6)
    assert body["flutter_torsion_frequency"] == pytest.approx(flutter, abs=6e-6)
    assert body["flutter_frequency"] == pytest.approx(omega, abs=6e-6)
    assert body["routh_hurwitz_torsion_frequency"] == pytest.approx(body["flutter_torsion_frequency"], abs=1e-9)
    assert body["warnings"] == [] and body["boundary_refinement"]["converged"]
    assert len(body["boundary_modes"]) == 4 and body["eigenvalues"] is None and body["valid"] is True


async def test_pitch_flap_eigenvalues_page(client):
    coupled = await _post(client, PITCH_FLAP, {**BLADE, "center_of_gravity_offset": 0.1, "torsion_frequency": 4.0})
    roots = [_complex(m) for m in coupled["eigenvalues"]]
    assert roots == pytest.approx([0.438078 + 2.667477j, 0.438078 - 2.667477j, -0.161157, -2.457423], abs=6e-6)
    assert coupled["stable"] is False and coupled["growth_rate"] == pytest.approx(0.438078, abs=6e-6)
    decoupled = await _post(client, PITCH_FLAP, {**BLADE, "torsion_frequency": [6.0]})
    by_label = {(m["label"], m["imag"] > 0): _complex(m) for m in decoupled["eigenvalues"][0]}
    assert by_label["flap", True] == pytest.approx(-0.5 + 0.866025j, abs=6e-6)
    assert by_label["pitch", True] == pytest.approx(-0.666667 + 5.962848j, abs=6e-6)
    assert decoupled["stable"] == [True] and decoupled["divergent"] == [False]


@pytest.mark.parametrize(("option", "flutter"), [("moment_only", 4.92712), ("none", 10.5883)])
async def test_pitch_rate_aero_sensitivity_page(client, option, flutter):
    body = await _post(client, PITCH_FLAP, {**BLADE, "center_of_gravity_offset": 0.1, "pitch_rate_aero": option})
    assert body["flutter_torsion_frequency"] == pytest.approx(flutter, abs=6e-5 if option == "none" else 6e-6)
    assert any("sensitivity case" in w for w in body["warnings"]) and body["pitch_rate_aero"] == option


async def test_without_pitch_damping_the_neutral_pitch_mode_is_no_flutter(client):
    """x_A = x_I = 0 and no θ′ aerodynamics: the pitch mode is neutral at every ν_θ, so Routh–Hurwitz's Δ₃ is
    roundoff throughout; neither route reports a boundary, and they agree."""
    body = await _post(client, PITCH_FLAP, {**BLADE, "pitch_rate_aero": "none", "torsion_frequency": 4.0})
    assert body["flutter_torsion_frequency"] is None and body["routh_hurwitz_torsion_frequency"] is None
    assert not any("disagree" in w for w in body["warnings"])
    assert max(m["real"] for m in body["eigenvalues"]) == pytest.approx(0.0, abs=1e-12)


async def test_mass_balanced_blade_is_stable_page(client):
    body = await _post(client, PITCH_FLAP, {**BLADE, "torsion_frequency": [1.0, 2.0, 10.0, 30.0]})
    assert body["divergence_torsion_frequency"] is None and body["flutter_torsion_frequency"] is None
    assert body["boundary_modes"] == [] and body["stable"] == [True] * 4


async def test_torsion_frequency_below_one_is_null_in_a_sweep_and_422_alone(client):
    body = await _post(client, PITCH_FLAP, {**BLADE, "center_of_gravity_offset": 0.1, "torsion_frequency": [4.0, 0.5]})
    assert body["valid"] == [True, False] and body["errors"][0]["field"] == "torsion_frequency"
    assert body["eigenvalues"][1] is None and body["growth_rate"][1] is None and body["stable"][0] is False
    assert_problem(await client.post(PITCH_FLAP, json={**BLADE, "torsion_frequency": 0.5}), 422, "torsion_frequency")
    assert_problem(await client.post(PITCH_FLAP, json={**BLADE, "center_of_gravity_offset": 0.3}), 422,
                   "radius_of_gyration")  # k_f < |x_I|


# --- POST /v1/stability/typical-section -----------------------------------------------------------------------------

SECTION_PATH = "/v1/stability/typical-section"
SECTION = {"elastic_axis": -0.2, "static_unbalance": 0.1, "mass_ratio": 20.0, "radius_of_gyration_squared": 0.24,
           "frequency_ratio": 0.4, "max_reduced_speed": 3.5}  # the sweep's top above every page point and V_D


@pytest.mark.parametrize(("aerodynamics", "speed", "frequency"), [
    ("theodorsen", 2.183915, 0.648984), ("steady", 1.842517, 0.556787), ("quasi_steady", 0.937649, 0.941137)])
async def test_typical_section_page(client, aerodynamics, speed, frequency):
    body = await _post(client, SECTION_PATH, {**SECTION, "aerodynamics": aerodynamics})
    assert body["reduced_flutter_speed"] == pytest.approx(speed, abs=1e-6)
    assert body["flutter_frequency_ratio"] == pytest.approx(frequency, abs=1e-6)
    assert body["reduced_divergence_speed"] == pytest.approx(2.828427, abs=1e-6)
    assert body["reduced_frequency"] == pytest.approx(frequency / speed, rel=1e-5)
    assert body["flutter_speed"] is None and body["vg"]["speed"] is None
    assert len(body["vg"]["reduced_speed"]) == 70 and [m["label"] for m in body["vg"]["modes"]] == ["plunge", "pitch"]
    if aerodynamics == "theodorsen":
        assert body["reduced_frequency"] == pytest.approx(0.297165, abs=1e-6)
        neutral = [m for m in body["flutter_modes"] if abs(m["real"]) < 1e-8]
        assert neutral and neutral[0]["imag"] == pytest.approx(frequency, abs=1e-6)
    if aerodynamics == "quasi_steady":  # k ≈ 1, where C_k = 1 is poor
        assert any("use the theodorsen model" in w for w in body["warnings"])


async def test_typical_section_dimensional_speeds(client):
    semichord, pitch_frequency = 0.5, 60.0
    body = await _post(client, SECTION_PATH, {**SECTION, "semichord": semichord, "pitch_frequency": pitch_frequency,
                                              "aerodynamics": "steady", "speed_step": 0.5})
    scale = semichord * pitch_frequency  # U = V b ω_α
    assert body["flutter_speed"] == pytest.approx(body["reduced_flutter_speed"] * scale, rel=1e-14)
    assert body["divergence_speed"] == pytest.approx(2.828427 * scale, abs=1e-6 * scale)
    assert body["vg"]["speed"] == pytest.approx([v * scale for v in body["vg"]["reduced_speed"]], rel=1e-14)
    assert body["flutter_modes"][0]["frequency"] == pytest.approx(0.556787 * pitch_frequency / (2 * math.pi),
                                                                  rel=2e-6)
    us = await _post(client, SECTION_PATH + "?units=us", {**SECTION, "semichord": "0.5 m", "pitch_frequency": 60.0,
                                                          "aerodynamics": "steady", "speed_step": 0.5})
    assert us["flutter_speed"] == pytest.approx(body["flutter_speed"] / 0.3048, rel=1e-12)
    assert us["units"]["flutter_speed"] == "ft/s" and us["units"]["vg.speed"] == "ft/s"


async def test_typical_section_errors_name_the_fields(client):
    assert_problem(await client.post(SECTION_PATH, json={**SECTION, "semichord": 0.5}), 422, "body")
    assert_problem(await client.post(SECTION_PATH, json={**SECTION, "radius_of_gyration_squared": 0.005}), 422,
                   "radius_of_gyration_squared")  # r_α² ≤ x_α²


# --- POST /v1/stability/flap-lag ------------------------------------------------------------------------------------

FLAP_LAG = "/v1/stability/flap-lag"
HINGELESS = {"lock_number": 5.0, "solidity": 0.05, "lift_curve_slope": 2 * math.pi, "profile_drag_coefficient": 0.01,
             "flap_frequency": 1.15}
#: The page's eigenvalue table: R → [(θ [rad], ν_ζ, β₀ [rad], flap mode, lag mode)].
FLAP_LAG_TABLE = {
    0.0: [(0.2, 1.2, 0.059646, -0.318218 + 1.105974j, 1.11456e-4 + 1.199120j),
          (0.3, 1.2, 0.096952, -0.324335 + 1.105095j, 1.94849e-3 + 1.198220j),
          (0.3, 0.7, 0.096952, -0.315083 + 1.097215j, -7.30387e-3 + 0.705138j),
          (0.3, 1.6, 0.096952, -0.317387 + 1.109849j, -4.99994e-3 + 1.593977j)],
    0.5: [(0.3, 1.2, 0.097189, -0.312641 + 1.084764j, -9.74620e-3 + 1.172671j),
          (0.3, 1.8, 0.097228, -0.323848 + 1.089712j, 1.46084e-3 + 1.652649j)],
    1.0: [(0.3, 1.2, 0.097438, -0.274582 + 1.057824j, -4.78043e-2 + 1.229009j)],
}
#: The page's critical-collective table, R = 0.2 row (rad; None stable), and its lag frequencies.
ONSETS_R02 = [None, None, None, 0.2262, 0.1837, 0.1884, 0.2638, 0.3454, 0.4986, 0.5586, 0.5874, None]
TABLE_LAG_FREQUENCIES = [0.9, 1.0, 1.1, 1.2, 1.3, 1.4, 1.7, 2.0, 3.0, 4.0, 5.0, 6.0]


@pytest.mark.parametrize("r", sorted(FLAP_LAG_TABLE))
async def test_flap_lag_eigenvalue_table_page(client, r):
    rows = FLAP_LAG_TABLE[r]
    body = await _post(client, FLAP_LAG, {**HINGELESS, "structural_coupling": r,
                                          "collective": [math.degrees(row[0]) for row in rows],
                                          "lag_frequency": [row[1] for row in rows]})
    for i, (_, _, beta_0, flap, lag) in enumerate(rows):
        assert body["beta_0"][i] == pytest.approx(math.degrees(beta_0), abs=math.degrees(1e-6))
        assert _complex(body["flap_mode"][i]) == pytest.approx(flap, abs=1e-6)
        assert _complex(body["lag_mode"][i]) == pytest.approx(lag, abs=1e-6)
        assert body["stable"][i] == (lag.real < 0) and body["lag_mode"][i]["label"] == "lag"
    if r == 0.0:
        assert body["inflow_ratio"][1] == pytest.approx(0.071137, abs=5e-7)  # λ at θ = 0.3
    assert body["critical_collective"] is None and body["boundary_refinement"] is None
    assert "against the rotation" in body["conventions"] and "unstable" in body["conventions"]


async def test_critical_collective_table_page_r02(client):
    body = await _post(client, FLAP_LAG, {**HINGELESS, "structural_coupling": 0.2, "collective": 0.2 * DEG,
                                          "lag_frequency": TABLE_LAG_FREQUENCIES, "find_boundary": True})
    for onsets, routh_hurwitz, expected in zip(body["critical_collective"], body["routh_hurwitz_collective"],
                                               ONSETS_R02, strict=True):
        if expected is None:
            assert onsets == []
        else:
            assert onsets[0] == pytest.approx(math.degrees(expected), abs=math.degrees(2e-4))
        assert routh_hurwitz == pytest.approx(onsets, abs=math.degrees(1e-8))
    assert body["boundary_refinement"]["converged"]
    assert body["unstable_lag_frequency_bands"][0] == body["unstable_lag_frequency_bands"][-1]  # one collective


async def test_critical_collectives_six_digits_and_the_three_quarter_inflow_page(client):
    body = await _post(client, FLAP_LAG, {**HINGELESS, "structural_coupling": 0.0, "collective": 10.0,
                                          "lag_frequency": [1.0, 1.2], "find_boundary": True})
    assert [c[0] for c in body["critical_collective"]] == pytest.approx(
        [math.degrees(0.310246), math.degrees(0.191618)], abs=math.degrees(1e-5))
    assert body["unstable_collective_bands"][1][0][0] == body["critical_collective"][1][0]
    three_quarter = await _post(client, FLAP_LAG, {**HINGELESS, "structural_coupling": 0.0, "collective": 10.0,
                                                   "lag_frequency": 1.0, "inflow": "three_quarter",
                                                   "find_boundary": True})
    assert three_quarter["critical_collective"][0] == pytest.approx(math.degrees(0.33591), abs=math.degrees(1e-5))


async def test_collective_outside_hover_thrust_is_null_in_a_sweep_and_422_alone(client):
    body = await _post(client, FLAP_LAG, {**HINGELESS, "structural_coupling": 0.0, "lag_frequency": 1.2,
                                          "collective": [10.0, -2.0, -40.0]})
    assert body["valid"] == [True, False, False] and [e["index"] for e in body["errors"]] == [1, 2]
    assert body["lag_mode"][1] is None and body["beta_0"][2] is None and body["lag_frequency"][0] == 1.2
    assert_problem(await client.post(FLAP_LAG, json={**HINGELESS, "structural_coupling": 0.0, "lag_frequency": 1.2,
                                                     "collective": -2.0}), 422, "collective")
    # beyond ±45°, the control-angle range of every endpoint, the request itself is refused
    problem = assert_problem(await client.post(FLAP_LAG, json={**HINGELESS, "structural_coupling": 0.0,
                                                               "lag_frequency": 1.2, "collective": [10.0, 50.0]}),
                             422, "collective")
    assert problem["detail"] == "collective: item 1 must be <= 45.0 deg"


async def test_flap_lag_flags_attached_flow_and_coning(client):
    body = await _post(client, FLAP_LAG, {**HINGELESS, "structural_coupling": 0.0, "lag_frequency": 1.2,
                                          "collective": 40.0})
    text = " ".join(body["warnings"])
    assert "beyond attached flow" in text and "moderate-deflection" in text
