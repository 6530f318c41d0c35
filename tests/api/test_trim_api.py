"""Contract tests of POST /v1/trim (notes ch. 4; docs/physics/trim.md).

Sources: the physics page's T1–T4 table (closed model, hub-plane angles in degrees) and its T2 values by the
numerical model (N_ψ = 360, N_x = 32, H = 12, with and without reversed flow), as tests/engine/forward/test_trim.py
quotes them; its climb case γ_fp = 4.3012°; closed-form zero-flapping wind-tunnel controls with Glauert's λ by
Brent's method (independent of the engine); the energy method of POST /v1/forward/power ("tangential" profile
model) within 0.5 % from 20 to 70 m/s, as the page states.
Tolerances: the page's 1e-5° and 1e-6 relative, half a unit of the last printed digit where it prints fewer, 1e-3°
for the numerical model (as the page gives it).
"""

import math

import numpy as np
import pytest
import scipy.optimize

from service.examples import C81_TEXT
from tests.api.conftest import assert_problem

pytestmark = pytest.mark.anyio

RHO, W, R, TIP_SPEED, SIGMA, CD0, KAPPA, F = 1.225693, 33320.0, 5.5, 210.0, 0.08, 0.01, 1.15, 1.1
MAIN_ROTOR = {"radius": R, "blade_count": 4, "chord": SIGMA * math.pi * R / 4, "twist": -8.0, "tip_speed": TIP_SPEED,
              "airfoil": {"lift_curve_slope": 5.73, "drag_coefficients": [CD0, 0.0, 0.0]}, "lock_number": 8}
TUM = {"weight": W, "main_rotor": MAIN_ROTOR, "flat_plate_area": F, "induced_power_factor": KAPPA,
       "hub_height": 0.25 * R}
TUM_TAIL = {**TUM, "cg": {"forward": 0.01 * R}, "tail_rotor": {"arm": 1.2 * R, "height": 0.2 * R}}
AIR = {"density": RHO}
PATH = "/v1/trim"

# The page's T1–T4: α, θ.75, θ₀, θ₁c, θ₁s, λ, μ, β₀, β₁c, β₁s, α_TPP, C_T, P_MR [kW], φ, T_TR [N]
PAGE_T = {
    "T1": (TUM, {}, (1.85409, 7.58443, 13.5844, 0.417759, -3.63622, 0.0255988, 0.190376, 4.60487, 0.551967,
                     -0.730315, 2.40605, 0.00648988, 298.816, None, None)),
    "T2": (TUM, {"speed": 70.0}, (5.66163, 10.5788, 16.5788, 1.36212, -8.00143, 0.0440440, 0.331707, 4.51257,
                                  1.73407, -0.529615, 7.39570, 0.00651828, 453.177, None, None)),
    "T3": (TUM_TAIL, {}, (4.14475, 7.58060, 13.5806, 2.04863, -1.33560, 0.0332268, 0.189978, 4.60161, -1.74056,
                          0.903689, 2.40419, 0.00648453, 298.821, -0.407814, 1185.80)),
    "T4": (TUM_TAIL, {"climb_rate": 3.0}, (8.43650, 8.86349, 14.8635, 2.77724, -1.75859, 0.0473593, 0.188415,
                                           4.74204, -1.60714, 1.60672, 6.82936, 0.00650011, 398.595, -0.545520,
                                           1581.73)),
}
ANGLES = ("shaft_angle", "collective", "theta_1c", "theta_1s", "beta_0", "beta_1c", "beta_1s", "tip_path_plane_angle")


def request(helicopter, **fields):
    return {"helicopter": helicopter, "atmosphere": AIR, "speed": 40.0, **fields}


@pytest.mark.parametrize("case", PAGE_T)
async def test_closed_trim_table_t1_t4(client, case):
    helicopter, options, page = PAGE_T[case]
    alpha, theta, theta_0, t1c, t1s, lam, mu, b0, b1c, b1s, alpha_tpp, ct, power, phi, t_tr = page
    r = await client.post(PATH, json=request(helicopter, **options))
    assert r.status_code == 200, r.text
    body = r.json()
    assert [body[name] for name in ANGLES] == pytest.approx([alpha, theta, t1c, t1s, b0, b1c, b1s, alpha_tpp],
                                                            abs=1e-5)
    assert body["collective_root"] == pytest.approx(theta_0, abs=5e-5)
    assert body["inflow_ratio"] == pytest.approx(lam, rel=1e-6)
    assert body["advance_ratio"] == pytest.approx(mu, abs=5e-7)
    assert body["ct"] == pytest.approx(ct, rel=1e-6)
    assert body["main_rotor_power"] / 1e3 == pytest.approx(power, abs=5e-4)
    if phi is None:
        assert body["roll_angle"] == 0.0 and body["tail_rotor_thrust"] == 0.0 and len(body["residuals"]) == 5
    else:
        assert body["roll_angle"] == pytest.approx(phi, abs=1e-5)
        assert body["tail_rotor_thrust"] == pytest.approx(t_tr, abs=5e-3)
        assert len(body["residuals"]) == 6
    assert body["converged"] is True and max(map(abs, body["residuals"])) < 1e-9
    assert body["fuselage_pitch"] == pytest.approx(-alpha + (4.3012 if case == "T4" else 0.0), abs=5e-5)
    assert body["flags"] == (["reversed_flow"] if case == "T2" else [])
    assert "ψ = 0 downwind" in body["models"]["conventions"]


@pytest.mark.parametrize(("reversed_flow", "page"), [
    (False, {"collective": 10.5408, "theta_1c": 1.4511, "theta_1s": -7.88656, "main_rotor_power": 453.206}),
    (True, {"collective": 10.4226, "theta_1c": 0.315149, "theta_1s": -6.51533, "main_rotor_power": 454.017}),
])
async def test_t2_by_the_numerical_model(client, reversed_flow, page):
    options = {"method": "numerical", "flapping": "periodic", "reversed_flow": reversed_flow, "azimuth_points": 360,
               "radial_points": 32}
    r = await client.post(PATH, json=request(TUM, speed=70.0, **options))
    assert r.status_code == 200, r.text
    body = r.json()
    for name, value in page.items():
        if name == "main_rotor_power":
            assert body[name] / 1e3 == pytest.approx(value, abs=5e-4)
        else:
            assert body[name] == pytest.approx(value, abs=1e-3)
    assert "numerical blade element model" in body["models"]["rotor"]


async def test_sweep_is_continuous_and_equals_single_trims(client):
    speeds = list(np.arange(2.0, 79.0, 4.0))
    r = await client.post(PATH, json=request(TUM_TAIL, speed=speeds))
    assert r.status_code == 200, r.text
    body = r.json()
    assert all(body["valid"]) and body["errors"] == [] and all(body["converged"])
    controls = np.array([body[name] for name in ("collective", "theta_1c", "theta_1s", "shaft_angle", "roll_angle")])
    assert np.max(np.abs(np.diff(controls, axis=1))) < 1.5  # degrees between 4 m/s neighbours
    assert np.max(np.abs(np.diff(controls, 2, axis=1))) < 0.5
    single = (await client.post(PATH, json=request(TUM_TAIL, speed=42.0))).json()
    i = speeds.index(42.0)
    for name in ("collective", "theta_1c", "theta_1s", "shaft_angle", "roll_angle", "inflow_ratio"):
        assert body[name][i] == pytest.approx(single[name], abs=1e-8)


async def test_points_that_do_not_trim_are_null_and_a_single_one_is_a_422(client):
    r = await client.post(PATH, json=request(TUM, speed=[60.0, 95.0, 70.0, 120.0]))
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["valid"] == [True, False, True, False]
    assert body["collective"][1] is None and body["residuals"][3] is None and body["flags"][1] is None
    assert body["collective"][2] == pytest.approx(10.5788, abs=1e-4)  # T2 again, after the failure
    (beyond_trim, beyond_model) = body["errors"]
    assert (beyond_trim["index"], beyond_trim["field"], beyond_trim["value"]) == (1, "speed", 95.0)
    assert beyond_trim["reason"].startswith("trim_not_converged") and "residuals" in beyond_trim["reason"]
    assert beyond_model["index"] == 3 and "mu_out_of_range" in beyond_model["reason"]
    problem = assert_problem(await client.post(PATH, json=request(TUM, speed=95.0)), 422, "speed")
    assert problem["type"] == "/problems/not-converged" and "trim_not_converged" in problem["detail"]
    residuals = problem["detail"].split("residuals where the solver stopped: [")[1].rstrip("]").split(", ")
    assert len(residuals) == 5 and max(abs(float(v)) for v in residuals) >= 1e-9


async def test_climb_rate_above_the_speed(client):
    r = await client.post(PATH, json=request(TUM, speed=[2.0, 40.0], climb_rate=3.0))
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["valid"] == [False, True] and body["errors"][0]["field"] == "speed"
    assert body["flight_path_angle"][1] == pytest.approx(math.degrees(math.asin(3.0 / 40.0)), rel=1e-12)
    assert_problem(await client.post(PATH, json=request(TUM, speed=2.0, climb_rate=3.0)), 422, "speed")


def glauert_root(ct, mu, alpha):
    """Ideal Glauert inflow λ = μ tan α + C_T/(2√(μ² + λ²)) by Brent's method (independent of the engine)."""
    lam_c = mu * math.tan(alpha)
    return scipy.optimize.brentq(lambda lam: lam - lam_c - ct / (2 * math.sqrt(mu**2 + lam**2)), lam_c, lam_c + 1.0,
                                 xtol=1e-16, rtol=1e-15)


async def test_wind_tunnel_zero_flapping(client):
    speed, alpha = 42.0, math.radians(-3.0)
    helicopter = {**TUM, "induced_power_factor": 1.0}
    r = await client.post(PATH, json=request(helicopter, speed=speed, trim="wind_tunnel", shaft_angle=-3.0))
    assert r.status_code == 200, r.text
    body = r.json()
    mu, ct = speed * math.cos(alpha) / TIP_SPEED, W / (RHO * math.pi * R**2 * TIP_SPEED**2)
    lam, tw = glauert_root(ct, mu, alpha), math.radians(-8.0)
    # articulated closed forms with β₁c = β₁s = 0: the C_T equation and the flapping rows (the page's start)
    matrix = [[8 * mu / 3, 1 + 1.5 * mu**2], [1 / 3 + mu**2 / 2, mu / 2]]
    rhs = [2 * mu * (lam - tw), 2 * ct / (SIGMA * 5.73) - tw * (1 + mu**2) / 4 + lam / 2]
    theta_0, t1s = np.linalg.solve(matrix, rhs)
    beta_0 = 8 * (theta_0 * (1 + mu**2) / 8 + tw * (1 + 5 * mu**2 / 6) / 10 + mu * t1s / 6 - lam / 6)
    expected = np.degrees([theta_0, 4 / 3 * mu * beta_0 / (1 + mu**2 / 2), t1s, beta_0])
    assert [body[n] for n in ("collective_root", "theta_1c", "theta_1s", "beta_0")] == pytest.approx(expected,
                                                                                                      rel=1e-9)
    assert body["inflow_ratio"] == pytest.approx(lam, rel=1e-10) and body["ct"] == pytest.approx(ct, rel=1e-12)
    assert body["beta_1c"] == pytest.approx(0.0, abs=1e-10) and body["shaft_angle"] == pytest.approx(-3.0)
    assert body["fuselage_pitch"] is None and body["tail_rotor_thrust"] is None
    assert "wind-tunnel trim" in body["models"]["trim"]


async def test_trimmed_power_tracks_the_energy_method(client):
    speeds = [20.0, 30.0, 40.0, 50.0, 60.0, 70.0]
    trimmed = (await client.post(PATH, json=request(TUM, speed=speeds))).json()["main_rotor_power"]
    energy = (await client.post("/v1/forward/power", json={
        "helicopter": {k: v for k, v in TUM.items() if k != "hub_height"} | {"profile_model": "tangential"},
        "atmosphere": AIR, "speed": speeds})).json()["main_rotor_power"]
    assert np.max(np.abs(np.array(trimmed) / np.array(energy) - 1)) < 0.005


async def test_units_in_and_out(client):
    helicopter = {**TUM_TAIL, "hub_height": f"{0.25 * R / 0.3048!r} ft"}
    us = (await client.post(PATH + "?units=us", json=request(helicopter, speed="77.7537796976 kt"))).json()
    si = (await client.post(PATH, json=request(TUM_TAIL))).json()
    assert us["speed"] == pytest.approx(77.7537796976, rel=1e-9) and us["units"]["speed"] == "kt"
    assert us["collective"] == pytest.approx(si["collective"], abs=1e-9)
    assert us["main_rotor_power"] == pytest.approx(si["main_rotor_power"] / 745.69987158227, rel=1e-9)
    assert us["tail_rotor_thrust"] == pytest.approx(si["tail_rotor_thrust"] / 4.4482216152605, rel=1e-9)
    assert us["units"]["main_rotor_power"] == "hp"


@pytest.mark.parametrize(("change", "field"), [
    ({"helicopter": {**TUM, "hub_height": 0.0}}, "helicopter.hub_height"),
    ({"helicopter": {**TUM, "main_rotor": {**MAIN_ROTOR, "twist": {"x": [0, 0.5, 1], "values": [0, -3, -8]}}}},
     "helicopter.main_rotor.twist"),
    ({"helicopter": {**TUM, "main_rotor": {k: v for k, v in MAIN_ROTOR.items() if k != "lock_number"}}},
     "helicopter.main_rotor.lock_number"),
    ({"trim": "wind_tunnel"}, "body"),
    ({"shaft_angle": 2.0}, "body"),
    ({"climb_rate": 1.0, "flight_path_angle": 1.0}, "body"),
    ({"trim": "wind_tunnel", "shaft_angle": 2.0, "wind_tunnel_target": "zero_hub_moments"}, "wind_tunnel_target"),
    ({"method": "closed_form", "reversed_flow": True}, "body"),
])
async def test_invalid_requests(client, change, field):
    assert_problem(await client.post(PATH, json={**request(TUM), **change}), 422, field)


async def test_numerical_trim_of_a_rotor_the_closed_forms_cannot_take(client):
    rotor = {**MAIN_ROTOR, "twist": {"x": [0, 0.5, 1], "values": [0, -3, -8]}, "airfoil": {"lift_curve_slope": 5.73}}
    body = request({**TUM, "main_rotor": rotor}, speed=[30.0, 50.0], method="numerical", azimuth_points=56,
                   radial_points=12)
    r = await client.post(PATH, json=body)
    assert r.status_code == 200, r.text
    answer = r.json()
    assert all(answer["converged"])
    cw, scale = W / (RHO * math.pi * R**2 * TIP_SPEED**2), 0.5 * F / (math.pi * R**2)
    for i, speed in enumerate(body["speed"]):  # the forces along and normal to the flight path balance
        alpha = math.radians(answer["shaft_angle"][i])
        ct, ch = answer["ct"][i], answer["ch"][i]
        assert ct * math.cos(alpha) + ch * math.sin(alpha) == pytest.approx(cw, rel=1e-9)
        assert ct * math.sin(alpha) - ch * math.cos(alpha) == pytest.approx(scale * (speed / TIP_SPEED) ** 2, rel=1e-7)


async def test_work_limit(app, client):
    app.state.settings.max_work = 10_000_000
    body = request(TUM, speed=[40.0] * 100)
    assert "exceeds the limit" in assert_problem(await client.post(PATH, json=body), 422, "speed")["detail"]


async def test_a_sweep_without_a_valid_point_answers_nulls(client):
    r = await client.post(PATH, json=request(TUM, speed=[1.0, 2.0], climb_rate=3.0))
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["valid"] == [False, False] and body["collective"] == [None, None] and body["residuals"] == [None, None]


async def test_the_numerical_trim_warns_of_a_mach_dependent_table_read_without_a_speed_of_sound(client):
    helicopter = {**TUM, "main_rotor": {**MAIN_ROTOR, "airfoil": {"c81": C81_TEXT}}}
    bodies = [{"helicopter": helicopter, "speed": 40.0, "method": "numerical", "atmosphere": air}
              for air in (AIR, {"altitude": 0.0})]
    density_only, standard = [(await client.post(PATH, json=body)).json() for body in bodies]
    assert any("lowest Mach number" in text for text in density_only["warnings"]), density_only
    assert not any("lowest Mach number" in text for text in standard["warnings"]), standard["warnings"]
