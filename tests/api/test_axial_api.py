"""Contract tests of the axial endpoints through the ASGI transport.

Expected numbers come from the notes' closed forms or the issue's reference values, not from the engine:
v_h = 11.76 m/s for T = 71,172 N, R = 8.18 m at ρ = 1.225; C_T = 0.0037762, λ = 0.043452 for σ = 0.1,
a = 5.73, θ_0.75 = 6° with −8° twist.
"""

import math

import pytest

from tests.api.conftest import ROTOR, assert_problem

pytestmark = pytest.mark.anyio


async def test_momentum_issue_reference_hover(client):
    r = await client.post(
        "/v1/axial/momentum", json={"thrust": 71172, "radius": 8.18, "atmosphere": {"density": 1.225}}
    )
    assert r.status_code == 200
    body = r.json()
    assert body["hover_induced_velocity"] == pytest.approx(11.76, abs=0.005)
    assert body["ideal_power"] == pytest.approx(71172 * body["induced_velocity"])
    assert body["ct"] is None and body["inflow_ratio"] is None
    assert body["atmosphere"]["density"] == 1.225
    assert "induced_velocity" in body["models"] and body["warnings"] == []


async def test_momentum_with_omega_reports_ct_and_inflow_ratio(client):
    r = await client.post("/v1/axial/momentum", json={"thrust": 10000, "radius": 4.0, "omega": 50.0})
    body = r.json()
    assert body["inflow_ratio"] == pytest.approx(math.sqrt(body["ct"] / 2))  # Eq. (1.1.9)
    assert body["atmosphere"]["density"] == pytest.approx(1.225, abs=1e-6)  # ISA sea level by default


async def test_momentum_sweep_lists_every_per_point_output(client):
    climb = [0.0, 5.0, 10.0]
    r = await client.post("/v1/axial/momentum", json={"thrust": 20000, "radius": 5.0, "climb_rate": climb})
    body = r.json()
    for name in ("induced_velocity", "ideal_power", "power", "thrust", "climb_rate", "power_loading"):
        assert isinstance(body[name], list) and len(body[name]) == 3
    assert body["climb_rate"] == climb
    assert body["induced_velocity"][0] > body["induced_velocity"][2]


async def test_momentum_at_altitude_uses_isa_density(client):
    r = await client.post("/v1/axial/momentum", json={"thrust": 1000, "radius": 1.0, "atmosphere": {"altitude": 5000}})
    assert r.json()["atmosphere"]["density"] == pytest.approx(0.73643, abs=5e-6)  # US Std Atm 1976


async def test_blade_element_issue_reference(client):
    r = await client.post("/v1/axial/blade-element", json={"rotor": ROTOR, "collective": 6.0})
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["ct"] == pytest.approx(0.0037762, abs=5e-8)
    assert body["inflow_ratio"] == pytest.approx(0.043452, abs=5e-7)
    assert body["collective"] == pytest.approx(6.0)
    assert body["ct_over_sigma"] == pytest.approx(body["ct"] / 0.1, rel=1e-6)
    assert body["power"] == pytest.approx(body["induced_power"] + body["profile_power"])
    assert body["models"]["tip_loss"].startswith("no tip loss")


async def test_blade_element_thrust_and_ct_inputs_invert_collective(client):
    ct = 0.0037762
    r = await client.post("/v1/axial/blade-element", json={"rotor": ROTOR, "ct": ct})
    assert r.json()["collective"] == pytest.approx(6.0, abs=1e-3)
    area, tip_speed = math.pi * 8.0**2, 200.0
    thrust = ct * 1.225 * area * tip_speed**2
    r = await client.post(
        "/v1/axial/blade-element", json={"rotor": ROTOR, "thrust": thrust, "atmosphere": {"density": 1.225}}
    )
    assert r.json()["ct"] == pytest.approx(ct)


async def test_blade_element_sweep_of_10000_collectives(client):
    collectives = [2.0 + 10.0 * i / 9999 for i in range(10_000)]
    r = await client.post(
        "/v1/axial/blade-element", json={"rotor": ROTOR, "collective": collectives, "tip_loss": "betz"}
    )
    assert r.status_code == 200
    body = r.json()
    assert len(body["ct"]) == len(body["figure_of_merit"]) == 10_000
    assert body["ct"] == sorted(body["ct"])
    assert all(b < 1 for b in body["tip_loss_factor"])


async def test_blade_element_omega_equals_tip_speed_over_radius(client):
    with_omega = dict(ROTOR, omega=25.0)
    del with_omega["tip_speed"]
    a = (await client.post("/v1/axial/blade-element", json={"rotor": with_omega, "collective": 8})).json()
    b = (await client.post("/v1/axial/blade-element", json={"rotor": ROTOR, "collective": 8})).json()
    assert a["tip_speed"] == b["tip_speed"] == 200.0
    assert a["power"] == pytest.approx(b["power"])


async def test_blade_element_negative_collective_in_climb_is_null_with_its_reason(client):
    # the old whole-request 422 ("operating point(s) [1]") is now a 200 with a null point: climb keeps its 422 alone
    r = await client.post("/v1/axial/blade-element",
                          json={"rotor": ROTOR, "collective": [4.0, -3.0], "climb_rate": 5.0})
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["valid"] == [True, False] and body["ct"][1] is None and body["power"][1] is None
    (error,) = body["errors"]
    assert error["index"] == 1 and error["field"] == "collective" and error["value"] == -3.0
    single = assert_problem(await client.post("/v1/axial/blade-element",
                                              json={"rotor": ROTOR, "collective": -3.0, "climb_rate": 5.0}),
                            422, "collective")
    assert single["errors"][0]["reason"] == error["reason"]
    assert single["type"] == "/problems/outside-validity"


async def test_blade_element_needs_a_rotor_speed(client):
    rotor = {k: v for k, v in ROTOR.items() if k != "tip_speed"}
    assert_problem(
        await client.post("/v1/axial/blade-element", json={"rotor": rotor, "collective": 5}), 422, "rotor.omega"
    )


async def test_operations_endpoints(client):
    assert (await client.get("/livez")).json() == {"status": "ok"}
    assert (await client.get("/readyz")).json() == {"status": "ok"}
    await client.post("/v1/axial/momentum", json={"thrust": 1000, "radius": 1.0})
    metrics = await client.get("/metrics")
    assert 'rotor_http_requests_total{method="POST",route="/v1/axial/momentum",status="200"}' in metrics.text
    docs = await client.get("/docs")
    assert docs.status_code == 200 and "cdn" not in docs.text.lower()
    asset = await client.get("/static-offline-docs/swagger-ui-bundle.js")
    assert asset.status_code == 200


async def test_request_id_is_echoed(client):
    r = await client.get("/livez", headers={"x-request-id": "abc-123"})
    assert r.headers["x-request-id"] == "abc-123"
    repeated = await client.get("/livez", headers=[("x-request-id", "first"), ("x-request-id", "second")])
    assert repeated.headers["x-request-id"] == "second"  # the last, as a header dict would keep it
    unsafe = await client.get("/livez", headers={"x-request-id": "a b<script>"})  # not echoed: a new id instead
    assert len(unsafe.headers["x-request-id"]) == 32 and int(unsafe.headers["x-request-id"], 16) >= 0


async def test_generated_request_ids_are_distinct_and_differ_between_apps(app, client, settings):
    import httpx

    from service.main import create_app

    ids = [(await client.get("/livez")).headers["x-request-id"] for _ in range(50)]
    assert len(set(ids)) == 50 and all(len(i) == 32 and int(i, 16) >= 0 for i in ids)
    other = create_app(settings)
    async with httpx.AsyncClient(transport=httpx.ASGITransport(app=other), base_url="http://testserver") as c:
        assert (await c.get("/livez")).headers["x-request-id"] not in ids  # another process or app instance


@pytest.mark.parametrize("path", ["/v1/axial/blade-element", "/v1/axial/bemt"])
async def test_a_one_point_sweep_answers_in_lists_and_a_number_in_numbers(client, path):
    """A list is a sweep whatever its length: per-point fields come back as lists of the same length."""
    one = (await client.post(path, json={"rotor": ROTOR, "collective": 6.0})).json()
    listed = (await client.post(path, json={"rotor": ROTOR, "collective": [6.0]})).json()
    assert isinstance(one["ct"], float) and listed["ct"] == [one["ct"]]
    assert listed["power"] == [one["power"]] and listed["collective"] == [pytest.approx(6.0, rel=1e-15)]
