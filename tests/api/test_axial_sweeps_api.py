"""Sweep semantics, per-point classification, mirrored and zero-thrust hover, descent trim and dimensional spanwise
loads on the axial, descent and ground-effect endpoints (issue 17).

Expected values come from closed forms, not from the engine: hover momentum P_i = T^1.5/√(2ρA) (Eq. 1.1.11); the
profile power σC_d0/8 ρA(ΩR)³ summed by the midpoint rule the stations use; the mirror image of a positive hover
point (C_T, λ and v flipped, the power the same); each point of a sweep sent alone; windmill-brake momentum
v/v_h = −x/2 − √(x²/4 − 1) for x ≤ −2 (Eq. 2.5.52); ∫dT/dr dr = T; Re = ρUc/μ with Sutherland's law as ICAO states
it, μ = 1.458e-6 T^1.5/(T + 110.4); rpm = 30Ω/π.
"""

import math
from pathlib import Path

import pytest

from tests.api.conftest import ROTOR, assert_problem

pytestmark = pytest.mark.anyio

RADIUS, TIP_SPEED, RHO = 8.0, 200.0, 1.225
AREA = math.pi * RADIUS**2
SIGMA = 0.1
CD0 = 0.01
#: Untwisted, constant chord, symmetric airfoil with a constant drag: the mirror image of +θ is −θ exactly.
FLAT = {
    "radius": RADIUS,
    "blade_count": 4,
    "chord": SIGMA * math.pi * RADIUS / 4,
    "twist": 0.0,
    "tip_speed": TIP_SPEED,
    "airfoil": {"lift_curve_slope": 5.73, "drag_coefficients": [CD0, 0.0, 0.0]},
}
DENSITY = {"density": RHO}
MIXED_C81 = (Path(__file__).parents[1] / "engine" / "airfoils" / "fixtures" / "mixed_9_10_19_mach.c81").read_text()


def profile_power_midpoint(stations: int) -> float:
    """σC_d0/2 Σ x³Δx ρA(ΩR)³ over uniform midpoint cells of [0, 1] (σC_d0/8 in the limit)."""
    dx = 1.0 / stations
    moment = sum(((i + 0.5) * dx) ** 3 * dx for i in range(stations))
    return 0.5 * SIGMA * CD0 * moment * RHO * AREA * TIP_SPEED**3


async def post(client, path, **body):
    response = await client.post(path, json=body)
    assert response.status_code == 200, response.text
    return response.json()


# --- uniform-inflow BET ----------------------------------------------------------------------------------------------


async def test_bet_hover_momentum_power_from_a_thrust(client):
    thrust = 40_000.0
    body = await post(client, "/v1/axial/blade-element", rotor=FLAT, thrust=thrust, atmosphere=DENSITY)
    assert body["induced_power"] == pytest.approx(thrust**1.5 / math.sqrt(2 * RHO * AREA), rel=1e-12)
    assert body["valid"] is True and body["errors"] == []
    assert body["rpm"] == pytest.approx(30 * 25.0 / math.pi, rel=1e-15)


async def test_bet_zero_and_negative_collective_in_hover_are_valid_mirror_images(client):
    body = await post(client, "/v1/axial/blade-element", rotor=FLAT, collective=[6.0, 0.0, -6.0], atmosphere=DENSITY)
    assert body["valid"] == [True, True, True] and body["errors"] == []
    ct, lam, v = body["ct"], body["inflow_ratio"], body["induced_velocity"]
    assert ct[2] == -ct[0] and lam[2] == -lam[0] and v[2] == -v[0]  # flow up through the disk
    assert body["power"][2] == body["power"][0] and body["figure_of_merit"][2] == body["figure_of_merit"][0]
    assert ct[1] == 0.0 and body["induced_power"][1] == 0.0  # zero thrust: profile power only
    assert body["power"][1] == pytest.approx(SIGMA * CD0 / 8 * RHO * AREA * TIP_SPEED**3, rel=1e-12)


async def test_bet_sweep_keeps_good_points_and_a_single_bad_point_keeps_its_422(client):
    body = await post(client, "/v1/axial/blade-element", rotor=FLAT, collective=[6.0, -2.0, 8.0], climb_rate=4.0)
    assert body["valid"] == [True, False, True]
    assert body["ct"][1] is None and body["power"][1] is None and body["flight_state"][1] is None
    (error,) = body["errors"]
    assert (error["index"], error["field"], error["value"]) == (1, "collective", -2.0)
    alone = assert_problem(await client.post("/v1/axial/blade-element",
                                             json={"rotor": FLAT, "collective": -2.0, "climb_rate": 4.0}),
                           422, "collective")
    assert alone["errors"][0]["reason"] == error["reason"]
    good = await post(client, "/v1/axial/blade-element", rotor=FLAT, collective=8.0, climb_rate=4.0)
    assert body["ct"][2] == good["ct"] and body["power"][2] == good["power"]


async def test_bet_descent_points_by_the_curve_and_trim_to_thrust_there(client):
    # a deep descent (x = V_c/v_h ≤ -2): windmill-brake momentum v/v_h = -x/2 - sqrt(x²/4 - 1), Eq. (2.5.52)
    ct = 0.004
    v_h = TIP_SPEED * math.sqrt(ct / 2)
    climb = [0.0, -3.0 * v_h]
    body = await post(client, "/v1/axial/blade-element", rotor=FLAT, ct=[ct, ct], climb_rate=climb)
    assert body["flight_state"] == ["normal_working", "windmill_brake"]
    x = climb[1] / v_h
    assert body["induced_velocity"][1] == pytest.approx(v_h * (-x / 2 - math.sqrt(x * x / 4 - 1)), rel=1e-12)
    assert body["figure_of_merit"][0] is not None and body["figure_of_merit"][1] is None
    back = await post(client, "/v1/axial/blade-element", rotor=FLAT, collective=body["collective"][1],
                      climb_rate=climb[1])
    assert back["ct"] == pytest.approx(ct, rel=1e-10)


async def test_bet_betz_tip_loss_in_descent_is_a_null_point(client):
    body = await post(client, "/v1/axial/blade-element", rotor=FLAT, collective=6.0, climb_rate=[0.0, -5.0],
                      tip_loss="betz")
    assert body["valid"] == [True, False] and body["errors"][0]["field"] == "tip_loss"


# --- BEMT ------------------------------------------------------------------------------------------------------------


async def test_bemt_sweep_with_one_descent_point_keeps_climb_answers_and_equals_each_point_alone(client):
    collective, climb = [6.0, 6.0, 8.0], [0.0, -5.0, 3.0]
    sweep = await post(client, "/v1/axial/bemt", rotor=ROTOR, collective=collective, climb_rate=climb)
    assert sweep["figure_of_merit"][0] is not None and sweep["figure_of_merit"][2] is not None
    assert sweep["figure_of_merit"][1] is None
    assert sweep["flight_state"][1] == "vortex_ring"
    for i in range(3):
        alone = await post(client, "/v1/axial/bemt", rotor=ROTOR, collective=collective[i], climb_rate=climb[i])
        for name in ("ct", "cq", "power", "inflow_ratio", "figure_of_merit"):
            expected = alone[name]
            assert (sweep[name][i] is None) == (expected is None)
            if expected is not None:
                assert sweep[name][i] == pytest.approx(expected, rel=1e-12, abs=1e-15)
        assert sweep["distribution"]["inflow_ratio"][i] == pytest.approx(alone["distribution"]["inflow_ratio"],
                                                                         rel=1e-12, abs=1e-15)


async def test_bemt_negative_collective_in_hover_is_the_mirror_image(client):
    body = await post(client, "/v1/axial/bemt", rotor=FLAT, collective=[6.0, -6.0], tip_loss="none",
                      atmosphere=DENSITY)
    assert body["valid"] == [True, True]
    assert body["ct"][1] == pytest.approx(-body["ct"][0], rel=1e-9)
    assert body["inflow_ratio"][1] == pytest.approx(-body["inflow_ratio"][0], rel=1e-9)
    assert body["power"][1] == pytest.approx(body["power"][0], rel=1e-9)
    assert body["figure_of_merit"][1] == pytest.approx(body["figure_of_merit"][0], rel=1e-9)


async def test_bemt_zero_thrust_hover_point_is_profile_power_only(client):
    body = await post(client, "/v1/axial/bemt", rotor=FLAT, collective=0.0, stations=40, atmosphere=DENSITY)
    assert body["ct"] == 0.0 and body["induced_power"] == 0.0
    assert body["power"] == pytest.approx(profile_power_midpoint(40), rel=1e-12)


async def test_bemt_trims_to_a_thrust_in_descent_per_point(client):
    thrust = [30_000.0, 30_000.0]
    body = await post(client, "/v1/axial/bemt", rotor=ROTOR, thrust=thrust, climb_rate=[0.0, -6.0],
                      atmosphere=DENSITY)
    assert body["thrust"] == pytest.approx(thrust, rel=1e-9)
    assert body["flight_state"] == ["normal_working", "vortex_ring"]
    check = await post(client, "/v1/axial/bemt", rotor=ROTOR, collective=body["collective"][1], climb_rate=-6.0,
                       atmosphere=DENSITY)
    assert check["thrust"] == pytest.approx(thrust[1], rel=1e-9)


async def test_bemt_unreachable_target_in_a_sweep_is_null_with_its_reason(client):
    body = await post(client, "/v1/axial/bemt", rotor=ROTOR, ct=[0.004, 0.09], climb_rate=-5.0)
    assert body["valid"] == [True, False]
    assert body["errors"][0]["field"] == "ct" and body["errors"][0]["value"] == 0.09
    assert_problem(await client.post("/v1/axial/bemt", json={"rotor": ROTOR, "ct": 0.09, "climb_rate": -5.0}),
                   422, "ct")
    hover = await post(client, "/v1/axial/bemt", rotor=ROTOR, ct=[0.09, 0.004])  # the climb solver's trim
    assert hover["valid"] == [False, True] and hover["errors"][0]["field"] == "ct"
    assert hover["ct"][1] == pytest.approx(0.004, rel=1e-10)


async def test_bet_trim_in_descent_beyond_the_collective_limit_is_a_null_point(client):
    body = await post(client, "/v1/axial/blade-element", rotor=FLAT, ct=[0.004, 0.09], climb_rate=-5.0)
    assert body["valid"] == [True, False] and body["errors"][0]["field"] == "ct"


async def test_bemt_dimensional_loads_integrate_to_the_totals_and_reynolds_recomputes(client):
    stations = 50
    body = await post(client, "/v1/axial/bemt", rotor=ROTOR, collective=8.0, stations=stations,
                      atmosphere={"altitude": 0})
    d = body["distribution"]
    dr = RADIUS / stations
    assert sum(d["dt_dr"]) * dr == pytest.approx(body["thrust"], rel=1e-12)
    assert sum(d["dq_dr"]) * dr == pytest.approx(body["torque"], rel=1e-12)
    air = body["atmosphere"]
    temperature = air["temperature"]
    mu = 1.458e-6 * temperature**1.5 / (temperature + 110.4)
    chord = 0.1 * math.pi * 8.0 / 4
    for x, r, lam, re, mach in zip(d["x"], d["r"], d["inflow_ratio"], d["reynolds_number"], d["mach_number"],
                                   strict=True):
        speed = TIP_SPEED * math.hypot(x, lam)
        assert r == pytest.approx(x * RADIUS, rel=1e-15)
        assert re == pytest.approx(air["density"] * speed * chord / mu, rel=1e-12)
        assert mach == pytest.approx(speed / air["speed_of_sound"], rel=1e-12)


async def test_bemt_density_only_has_no_reynolds_or_mach_and_us_units_convert_loads(client):
    body = await post(client, "/v1/axial/bemt", rotor=ROTOR, collective=8.0, atmosphere=DENSITY)
    assert body["distribution"]["reynolds_number"] is None and body["distribution"]["mach_number"] is None
    us = (await client.post("/v1/axial/bemt?units=us", json={"rotor": ROTOR, "collective": 8.0,
                                                             "atmosphere": DENSITY})).json()
    assert us["units"]["distribution.dt_dr"] == "lbf/ft"
    newton_per_metre_in_lbf_per_ft = 0.3048 / 4.4482216152605
    assert us["distribution"]["dt_dr"][10] == pytest.approx(body["distribution"]["dt_dr"][10]
                                                             * newton_per_metre_in_lbf_per_ft, rel=1e-12)
    assert us["rpm"] == body["rpm"] == pytest.approx(30 * 25.0 / math.pi, rel=1e-15)


async def test_mach_dependent_table_warns_without_a_speed_of_sound(client):
    rotor = {**ROTOR, "airfoil": {"c81": MIXED_C81}}
    density_only = await post(client, "/v1/axial/bemt", rotor=rotor, collective=6.0, atmosphere=DENSITY)
    assert any("no speed of sound" in w for w in density_only["warnings"])
    isa = await post(client, "/v1/axial/bemt", rotor=rotor, collective=6.0, atmosphere={"altitude": 0})
    assert not any("Mach" in w for w in isa["warnings"])
    descent = await post(client, "/v1/axial/bemt", rotor=rotor, collective=6.0, climb_rate=-3.0,
                         atmosphere={"altitude": 0})
    assert any("passes no Mach number" in w for w in descent["warnings"])


# --- ground effect ---------------------------------------------------------------------------------------------------


async def test_ground_effect_height_below_range_is_a_null_point(client):
    body = await post(client, "/v1/ground-effect", radius=5.0, height=[1.0, 5.0, 10.0])
    assert body["valid"] == [False, True, True] and body["thrust_ratio"][0] is None
    assert body["errors"][0]["field"] == "height" and body["errors"][0]["value"] == 1.0
    assert body["thrust_ratio"][1] == pytest.approx(1 / (1 - 1 / 16), rel=1e-15)  # Cheeseman–Bennett at z = R
    assert_problem(await client.post("/v1/ground-effect", json={"radius": 5.0, "height": 1.0}), 422, "height")


# --- autorotation ----------------------------------------------------------------------------------------------------


async def test_autorotation_collective_without_equilibrium_is_a_null_point(client):
    rotor = {**ROTOR, "root_cutout": 0.5}
    body = await post(client, "/v1/autorotation", rotor=rotor, collective=[-12.0, 0.0, 4.0], weight=70_000.0)
    assert body["valid"] == [True, False, True] and body["descent_rate"][1] is None
    (error,) = body["errors"]
    assert (error["index"], error["field"], error["value"]) == (1, "collective", 0.0)
    alone = assert_problem(await client.post("/v1/autorotation",
                                             json={"rotor": rotor, "collective": 0.0, "weight": 70_000.0}),
                           422, "collective")
    assert alone["type"] == "/problems/no-solution" and alone["errors"][0]["reason"] == error["reason"]
    for i in (0, 2):
        point = await post(client, "/v1/autorotation", rotor=rotor, collective=[-12.0, 0.0, 4.0][i], weight=70_000.0)
        assert body["descent_rate"][i] == pytest.approx(point["descent_rate"], rel=1e-12)
        assert body["rpm"][i] == pytest.approx(30 * point["omega"] / math.pi, rel=1e-15)
