"""Contract tests of the forward-flight endpoints (inflow, power, performance) through the ASGI transport.

Expected numbers are the physics reference's verification values (docs/physics/forward-performance.md, the ones
tests/engine/inflow/test_glauert.py and tests/engine/forward/test_performance.py use, compared to half a unit of the
last printed digit): Glauert's λ at C_T = 0.008, the non-unique roots at μ = 0.005, λ_c = −0.2, the linear-inflow
case (α = −4°, μ = 0.2), and the reference helicopter (W = 33,320 N, R = 5.5 m, ΩR = 210 m/s, σ = 0.08,
C_d0 = 0.01, κ = 1.15, f = 1.1 m², ρ = 1.225693 kg/m³; in the ISA with P_a,SL = 700 kW, k_TR = 0.07, η_m = 0.97).
μ = 0 is checked against the axial momentum endpoint; sums and ratios against their definitions; exact unit factors
(1 kt = 1852/3600 m/s, 1 ft = 0.3048 m, 1 hp = 745.69987 W).
"""

import math

import httpx
import pytest

from service.config import Settings
from service.main import create_app
from tests.api.conftest import assert_problem

pytestmark = pytest.mark.anyio

CT = 0.008
#: (μ, α [deg], λ): the reference's Glauert table, κ = 1, C_T = 0.008.
GLAUERT_TABLE = [
    (0.05, 0.0, 0.054229), (0.05, 5.0, 0.057085), (0.05, -5.0, 0.051405),
    (0.1, 0.0, 0.037458), (0.1, 5.0, 0.045199), (0.1, -5.0, 0.029606),
    (0.2, 0.0, 0.019902), (0.2, 5.0, 0.037161), (0.2, -5.0, 0.002501),
    (0.3, 0.0, 0.013320), (0.3, 5.0, 0.039466), (0.3, -5.0, -0.012926),
]
#: k_x, k_y of each linear inflow model at C_T = 0.008, α = −4°, μ = 0.2 (the reference's case).
LINEAR_CASE = {
    "uniform": (0.0, 0.0),
    "glauert": (1.2, 0.0),
    "coleman": (0.970423, 0.0),
    "drees": (1.197854, -0.4),
    "white_blake": (1.413576, 0.0),
    "howlett": (0.999099, 0.0),
    "pitt_peters": (1.429065, 0.0),
}

RHO = 1.225693
WEIGHT = 33_320.0
#: The reference helicopter's main rotor: σ = bc/(πR) = 0.08, constant C_d0 = 0.01.
MAIN_ROTOR = {"radius": 5.5, "blade_count": 4, "chord": 0.08 * math.pi * 5.5 / 4, "tip_speed": 210.0,
              "airfoil": {"drag_coefficients": [0.01, 0.0, 0.0]}}
HELICOPTER = {"weight": WEIGHT, "main_rotor": MAIN_ROTOR, "flat_plate_area": 1.1}
ISA_HELICOPTER = {**HELICOPTER, "tail_rotor_power_fraction": 0.07, "transmission_efficiency": 0.97,
                  "available_power": 700_000}
AT_RHO = {"density": RHO}
KNOT = 1852.0 / 3600.0  # [m/s]


def _codes(body: dict) -> set[str]:
    """The warnings' codes (each warning is led by its code)."""
    return {warning.split(":")[0] for warning in body["warnings"]}


# --- POST /v1/forward/inflow ---------------------------------------------------------------------------------------


async def test_glauert_table_as_one_sweep(client):
    mu, alpha, expected = zip(*GLAUERT_TABLE, strict=True)
    r = await client.post("/v1/forward/inflow", json={"ct": CT, "advance_ratio": list(mu), "disk_angle": list(alpha)})
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["inflow_ratio"] == [pytest.approx(lam, abs=5e-7) for lam in expected]
    assert body["valid"] == [True] * 12 and body["errors"] == []
    assert body["momentum_unique"] == [True] * 12 and body["converged"] == [True] * 12
    assert body["roots"] == [[lam] for lam in body["inflow_ratio"]]
    assert body["climb_inflow_ratio"] == [pytest.approx(m * math.tan(math.radians(a)), rel=1e-12)
                                          for m, a in zip(mu, alpha, strict=True)]
    assert "wake_skew_above_90" in _codes(body)  # λ = −0.012926 at μ = 0.3, α = −5°


async def test_single_points_equal_the_sweep(client):
    mu, alpha, _ = zip(*GLAUERT_TABLE, strict=True)
    sweep = (await client.post("/v1/forward/inflow", json={"ct": CT, "advance_ratio": list(mu),
                                                           "disk_angle": list(alpha)})).json()
    for index in (0, 4, 11):
        point = (await client.post("/v1/forward/inflow", json={"ct": CT, "advance_ratio": mu[index],
                                                               "disk_angle": alpha[index]})).json()
        assert point["inflow_ratio"] == sweep["inflow_ratio"][index]
        assert point["roots"] == sweep["roots"][index] and point["valid"] is True


async def test_nonunique_roots(client):
    mu, lam_c = 0.005, -0.2
    r = await client.post("/v1/forward/inflow", json={"ct": CT, "advance_ratio": mu,
                                                      "disk_angle": math.degrees(math.atan(lam_c / mu))})
    body = r.json()
    assert body["roots"] == [pytest.approx(v, rel=5e-6) for v in (0.0176821, -0.0218950, -0.177470)]
    assert body["inflow_ratio"] == body["roots"][0] and body["momentum_unique"] is False
    assert "momentum_nonunique" in _codes(body)


async def test_nonunique_point_in_a_sweep_lists_its_roots(client):
    body = (await client.post("/v1/forward/inflow", json={
        "ct": CT, "advance_ratio": [0.005, 0.2], "disk_angle": [math.degrees(math.atan(-40.0)), 0.0]})).json()
    assert [len(roots) for roots in body["roots"]] == [3, 1]
    assert body["momentum_unique"] == [False, True]


@pytest.mark.parametrize("model", sorted(LINEAR_CASE))
async def test_linear_inflow_case(client, model):
    r = await client.post("/v1/forward/inflow", json={"ct": CT, "advance_ratio": 0.2, "disk_angle": -4.0,
                                                      "inflow_model": model})
    body = r.json()
    kx, ky = LINEAR_CASE[model]
    assert body["inflow_ratio"] == pytest.approx(0.0060056, abs=5e-8)
    assert body["wake_skew_angle"] == pytest.approx(88.2800, abs=5e-5)
    assert body["kx"] == pytest.approx(kx, abs=5e-7) and body["ky"] == pytest.approx(ky, abs=5e-7)
    assert body["units"] == {"disk_angle": "deg", "wake_skew_angle": "deg"}
    assert "inflow_gradients" in body["models"] and body["warnings"] == []


async def _momentum(client, climb_rate: float) -> dict:
    body = {"thrust": 10_000, "radius": 4.0, "omega": 50.0, "climb_rate": climb_rate, "atmosphere": {"density": 1.225}}
    return (await client.post("/v1/axial/momentum", json=body)).json()


async def test_zero_advance_ratio_equals_axial_momentum_in_hover(client):
    hover = await _momentum(client, 0.0)
    body = (await client.post("/v1/forward/inflow", json={"ct": hover["ct"], "advance_ratio": 0.0})).json()
    assert body["inflow_ratio"] == pytest.approx(hover["inflow_ratio"], rel=1e-14)
    assert body["wake_skew_angle"] == 0.0


@pytest.mark.parametrize("climb_rate", [10.0, -40.0])
async def test_vanishing_advance_ratio_equals_axial_momentum(client, climb_rate):
    # μ = 1e-8 with α = atan2(λ_c, μ): in climb λ is momentum's; in the windmill-brake state momentum's λ is one of
    # the roots. α near 90° in degrees carries λ_c to about 1e-10 relative, hence 1e-9.
    axial = await _momentum(client, climb_rate)
    lam_c = climb_rate / 200.0
    body = (await client.post("/v1/forward/inflow", json={
        "ct": axial["ct"], "advance_ratio": 1e-8, "disk_angle": math.degrees(math.atan2(lam_c, 1e-8))})).json()
    if climb_rate > 0:
        assert body["inflow_ratio"] == pytest.approx(axial["inflow_ratio"], rel=1e-9)
    else:
        assert axial["flight_state"] == "windmill_brake"
        assert axial["inflow_ratio"] == pytest.approx(body["roots"][-1], rel=1e-9)


async def test_kappa_scales_the_induced_inflow(client):
    ideal = (await client.post("/v1/forward/inflow", json={"ct": CT, "advance_ratio": 0.15, "disk_angle": 3.0})).json()
    scaled = (await client.post("/v1/forward/inflow", json={"ct": CT, "advance_ratio": 0.15, "disk_angle": 3.0,
                                                            "induced_power_factor": 1.15})).json()
    assert scaled["induced_inflow_ratio"] == pytest.approx(1.15 * ideal["induced_inflow_ratio"], rel=1e-14)


@pytest.mark.parametrize(("body", "field"), [
    ({"ct": CT, "advance_ratio": 0.1, "disk_angle": 90.0}, "disk_angle"),
    ({"ct": 0.0, "advance_ratio": 0.1}, "ct"),
    ({"ct": CT, "advance_ratio": [0.1, -0.1]}, "advance_ratio"),
    ({"ct": [CT, CT], "advance_ratio": [0.1, 0.2, 0.3]}, "advance_ratio"),
    ({"ct": CT, "advance_ratio": 0.1, "inflow_model": "pitt_peters_15pi_23"}, "inflow_model"),
])
async def test_inflow_structure_errors_are_422(client, body, field):
    assert_problem(await client.post("/v1/forward/inflow", json=body), 422, field)


async def test_sweep_limit_applies():
    app = create_app(Settings(max_sweep_points=3))
    async with httpx.AsyncClient(transport=httpx.ASGITransport(app=app), base_url="http://testserver") as client:
        r = await client.post("/v1/forward/inflow", json={"ct": CT, "advance_ratio": [0.1] * 4})
    assert_problem(r, 422, "advance_ratio")


# --- POST /v1/forward/power ----------------------------------------------------------------------------------------


async def _power(client, query: str = "", **fields) -> dict:
    r = await client.post(f"/v1/forward/power{query}", json={"helicopter": HELICOPTER, "atmosphere": AT_RHO} | fields)
    assert r.status_code == 200, r.text
    return r.json()


async def test_reference_power_curve(client):
    body = await _power(client, speed=[0.0, 20.0, 40.0, 60.0, 80.0])
    expected_kw = [566.13, 377.36, 305.69, 385.70, 594.31]
    assert [p / 1e3 for p in body["required_power"]] == [pytest.approx(p, abs=0.005) for p in expected_kw]
    assert body["solidity"] == pytest.approx(0.08, rel=1e-14) and body["profile_drag_coefficient"] == 0.01
    assert body["advance_ratio"] == [pytest.approx(v / 210.0, rel=1e-15) for v in body["speed"]]
    assert body["models"]["profile_drag"].startswith("C_d0 = 0.01, the airfoil's constant drag")


async def test_power_breakdown_sums_with_tail_rotor_and_transmission(client):
    helicopter = {**HELICOPTER, "tail_rotor_power_fraction": 0.07, "transmission_efficiency": 0.97}
    body = await _power(client, helicopter=helicopter, speed=50.0, climb_rate=2.0)
    parts = ("induced_power", "profile_power", "parasite_power", "climb_power")
    assert body["main_rotor_power"] == pytest.approx(sum(body[p] for p in parts), rel=1e-14)
    assert body["required_power"] == pytest.approx(1.07 * body["main_rotor_power"] / 0.97, rel=1e-14)
    assert body["climb_power"] == pytest.approx(WEIGHT * 2.0, rel=1e-15)
    assert body["parasite_power"] == pytest.approx(0.5 * RHO * 1.1 * 50.0**3, rel=1e-14)
    assert body["ct"] == pytest.approx(WEIGHT / (RHO * math.pi * 5.5**2 * 210.0**2), rel=1e-14)


async def test_hover_climb_equals_axial_momentum(client):
    # At V = 0 the energy method's climb is axial momentum: κTv + TV_c, as the momentum endpoint answers.
    power = await _power(client, speed=0.0, climb_rate=5.0)
    axial = (await client.post("/v1/axial/momentum", json={
        "thrust": WEIGHT, "radius": 5.5, "climb_rate": 5.0, "induced_power_factor": 1.15,
        "atmosphere": AT_RHO})).json()
    assert power["induced_power"] + power["climb_power"] == pytest.approx(axial["power"], rel=1e-14)
    hover_profile = 0.08 * 0.01 / 8 * RHO * math.pi * 5.5**2 * 210.0**3  # (σC_d0/8)ρA(ΩR)³
    assert power["profile_power"] == pytest.approx(hover_profile, rel=1e-14)


async def test_mass_and_unit_strings_give_the_same_power(client):
    si = await _power(client, speed=[30.0, 60.0])
    helicopter = {**HELICOPTER, "weight": None, "mass": f"{WEIGHT / 9.80665!r} kg",
                  "main_rotor": {**MAIN_ROTOR, "radius": f"{5.5 / 0.3048!r} ft"}, "flat_plate_area": "1.1 m**2"}
    us = await _power(client, helicopter=helicopter, speed=[f"{30.0 / KNOT!r} kt", "60 m/s"])
    assert us["required_power"] == pytest.approx(si["required_power"], rel=1e-12)


async def test_us_units_give_knots_horsepower_and_feet_per_minute(client):
    si = await _power(client, speed=40.0, climb_rate=1.0)
    us = await _power(client, "?units=us", speed=40.0, climb_rate=1.0)
    assert us["units"]["speed"] == "kt" and us["speed"] == pytest.approx(40.0 / KNOT, rel=1e-12)
    assert us["units"]["climb_rate"] == "ft/min" and us["climb_rate"] == pytest.approx(1.0 / 0.00508, rel=1e-12)
    assert us["units"]["required_power"] == "hp"
    assert us["required_power"] == pytest.approx(si["required_power"] / 745.69987158227, rel=1e-9)
    assert us["units"]["induced_velocity"] == "ft/s" and us["units"]["weight"] == "lbf"


async def test_sweep_point_outside_validity_is_null_with_its_reason(client):
    # V = 0 with V_c < 0 is axial descent, outside the energy method: those points only are refused.
    body = await _power(client, speed=[0.0, 20.0, 0.0, 40.0], climb_rate=-1.0)
    assert body["valid"] == [False, True, False, True]
    for name in ("speed", "climb_rate", "advance_ratio", "induced_power", "main_rotor_power", "required_power"):
        assert body[name][0] is None and body[name][2] is None and None not in body[name][1::2], name
    single = await client.post("/v1/forward/power", json={"helicopter": HELICOPTER, "speed": 0.0, "climb_rate": -1.0,
                                                          "atmosphere": AT_RHO})
    problem = assert_problem(single, 422, "climb_rate")
    assert problem["type"] == "/problems/outside-validity"
    reason = problem["errors"][0]["reason"]
    assert body["errors"] == [{"index": i, "field": "climb_rate", "value": -1.0, "reason": reason} for i in (0, 2)]
    valid_only = await _power(client, speed=[20.0, 40.0], climb_rate=-1.0)
    assert body["required_power"][1::2] == valid_only["required_power"]


async def test_sweep_with_every_point_outside_validity(client):
    body = await _power(client, speed=0.0, climb_rate=[-1.0, -2.0])
    assert body["valid"] == [False, False] and body["required_power"] == [None, None]
    assert [e["value"] for e in body["errors"]] == [-1.0, -2.0]


async def test_ten_thousand_speeds_in_one_request(client):
    speeds = [80.0 * i / 9999 for i in range(10_000)]
    body = await _power(client, speed=speeds)
    assert len(body["required_power"]) == 10_000 and all(body["valid"])
    least = min(range(10_000), key=body["required_power"].__getitem__)
    assert speeds[least] == pytest.approx(37.7805, abs=0.01)  # the best-endurance speed, to the grid's spacing


async def test_profile_drag_from_a_drag_polynomial(client):
    # C_d0 at the hover mean angle of attack 6C_T/(σa), C_T = W/(ρ₀A(ΩR)²) with ρ₀ = 1.225 (notes §2.2).
    drag = [0.0081, -0.0216, 0.4]
    rotor = {**MAIN_ROTOR, "airfoil": {"lift_curve_slope": 5.73, "drag_coefficients": drag}}
    body = await _power(client, helicopter={**HELICOPTER, "main_rotor": rotor}, speed=0.0)
    alpha = 6 * WEIGHT / (1.225 * math.pi * 5.5**2 * 210.0**2) / (0.08 * 5.73)
    assert body["profile_drag_coefficient"] == pytest.approx(drag[0] + drag[1] * alpha + drag[2] * alpha**2,
                                                             rel=1e-12)
    assert "mean angle of attack of hover" in body["models"]["profile_drag"]


async def test_validity_flags_of_the_power_curve(client):
    assert _codes(await _power(client, speed=40.0, atmosphere={"altitude": 0.0})) == set()
    # μ = 120/210 = 0.571 > 0.4; the advancing tip's Mach number (1 + μ)ΩR/c = 0.970 > 0.9 with c = 340.294 m/s
    fast = await _power(client, speed=120.0, atmosphere={"altitude": 0.0})
    assert _codes(fast) == {"profile_fit_range", "compressibility"}


@pytest.mark.parametrize(("helicopter", "field"), [
    ({**HELICOPTER, "main_rotor": {**MAIN_ROTOR, "tip_speed": None}}, "helicopter.main_rotor"),
    ({**HELICOPTER, "mass": 3400.0}, "helicopter"),
    ({**HELICOPTER, "transmission_efficiency": 1.2}, "helicopter.transmission_efficiency"),
    ({**HELICOPTER, "profile_model": "empirical_4.5"}, "helicopter.profile_model"),
    ({**HELICOPTER, "main_rotor": {**MAIN_ROTOR, "airfoil": {"ref": "missing"}}}, "helicopter.main_rotor.airfoil.ref"),
])
async def test_bad_helicopter_blocks_name_the_field(client, helicopter, field):
    r = await client.post("/v1/forward/power", json={"helicopter": helicopter, "speed": 10.0})
    assert_problem(r, 422, field)


# --- POST /v1/forward/performance ----------------------------------------------------------------------------------


@pytest.fixture
async def isa_performance(client) -> dict:
    r = await client.post("/v1/forward/performance", json={"helicopter": ISA_HELICOPTER})
    assert r.status_code == 200, r.text
    return r.json()


async def test_reference_isa_performance(isa_performance):
    body = isa_performance
    assert body["hover_power"] / 1e3 == pytest.approx(624.573, abs=5e-4)
    assert body["max_rate_of_climb"] == pytest.approx(9.8974, abs=5e-5)
    assert body["max_rate_of_climb_speed"] == pytest.approx(37.792, abs=5e-4)
    assert body["hover_ceiling"] == pytest.approx(955.22, abs=5e-3)
    assert body["absolute_ceiling"] == pytest.approx(6480.93, abs=5e-3)
    assert body["absolute_ceiling_speed"] == pytest.approx(53.85, abs=5e-3)
    assert body["service_ceiling"] == pytest.approx(6101.51, abs=5e-3)
    assert body["service_ceiling_speed"] == pytest.approx(52.67, abs=5e-3)
    assert body["service_ceiling_blade_loading"] == pytest.approx(0.152, abs=5e-4)
    assert "high_blade_loading" in _codes(body)
    assert {"power", "profile_power", "speeds", "climb", "ceilings"} <= body["models"].keys()


async def test_reference_speeds_at_the_reference_density(client):
    helicopter = {**HELICOPTER, "available_power": 500_000, "power_lapse_exponent": 0.0}  # P_a = 500 kW at any ρ
    r = await client.post("/v1/forward/performance", json={"helicopter": helicopter, "atmosphere": AT_RHO})
    body = r.json()
    assert body["best_endurance_speed"] == pytest.approx(37.7805, abs=5e-5)
    assert body["best_endurance_power"] / 1e3 == pytest.approx(304.809, abs=5e-4)
    assert body["best_range_speed"] == pytest.approx(57.7247, abs=5e-5)
    assert body["best_range_power"] / 1e3 == pytest.approx(370.297, abs=5e-4)
    assert body["max_speed"] == pytest.approx(72.4891, abs=5e-5)
    assert body["max_rate_of_climb"] == pytest.approx(5.8581, abs=5e-5)
    assert body["available_power"] == 500_000
    assert body["atmosphere"]["density"] == RHO
    assert "density altitude" in body["models"]["atmosphere"]


async def test_performance_without_available_power(client):
    body = (await client.post("/v1/forward/performance", json={"helicopter": HELICOPTER, "atmosphere": AT_RHO})).json()
    assert body["hover_power"] / 1e3 == pytest.approx(566.13, abs=0.005)
    for name in ("available_power", "max_speed", "max_rate_of_climb", "hover_ceiling", "service_ceiling",
                 "service_ceiling_blade_loading"):
        assert body[name] is None, name
    assert "max_speed" not in body["units"]


async def test_too_little_power_gives_no_level_flight(client):
    helicopter = {**HELICOPTER, "available_power": 200_000, "power_lapse_exponent": 0.0}  # below the 304.8 kW least
    body = (await client.post("/v1/forward/performance", json={"helicopter": helicopter, "atmosphere": AT_RHO})).json()
    assert body["max_speed"] is None and body["hover_ceiling"] is None and body["absolute_ceiling"] is None
    assert body["max_rate_of_climb"] < 0
    assert {"no_level_flight", "ceiling_unreachable"} <= _codes(body)


async def test_performance_in_us_units(client, isa_performance):
    us = (await client.post("/v1/forward/performance?units=us", json={"helicopter": ISA_HELICOPTER})).json()
    assert us["units"]["service_ceiling"] == "ft"
    assert us["service_ceiling"] == pytest.approx(isa_performance["service_ceiling"] / 0.3048, rel=1e-12)
    assert us["units"]["max_speed"] == "kt"
    assert us["max_speed"] == pytest.approx(isa_performance["max_speed"] / KNOT, rel=1e-12)
    assert us["units"]["max_rate_of_climb"] == "ft/min"


async def test_pressure_altitude_gives_the_same_performance_as_its_altitude(client):
    by_altitude = (await client.post("/v1/forward/performance", json={
        "helicopter": ISA_HELICOPTER, "atmosphere": {"altitude": 1000.0, "temperature_offset": 10.0}})).json()
    pressure = {"pressure_altitude": 1000.0, "outside_air_temperature": by_altitude["atmosphere"]["temperature"]}
    by_pressure = (await client.post("/v1/forward/performance", json={"helicopter": ISA_HELICOPTER,
                                                                       "atmosphere": pressure})).json()
    for name in ("hover_power", "max_speed", "service_ceiling", "hover_ceiling"):
        assert by_pressure[name] == pytest.approx(by_altitude[name], rel=1e-9), name
    assert "ΔT = 10 K" in by_altitude["models"]["ceilings"]
