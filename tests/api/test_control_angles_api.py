"""Control angles (collective θ_0.75, cyclic θ₁c and θ₁s) have one range on every endpoint that takes them, and a
value outside it is refused with the same words everywhere (service.schemas.base.CONTROL_ANGLE_RANGE).

The expected range and wording are written out here, not read from the code: −45° to 45°, "must be >= -45.0 deg"
and "must be <= 45.0 deg", for a number, a string with units and each item of a sweep.
"""

import math

import pytest

from tests.api.conftest import assert_problem

pytestmark = pytest.mark.anyio

ROTOR = {"radius": 5.0, "blade_count": 4, "chord": 0.08 * math.pi * 5.0 / 4, "twist": -8.0, "tip_speed": 200.0,
         "airfoil": {"lift_curve_slope": 5.73, "drag_coefficients": [0.01, 0.0, 0.0]}, "lock_number": 8.0}
#: A valid request of each endpoint with control angles, and the control fields it takes.
ENDPOINTS = {
    "/v1/forward/rotor": ({"rotor": ROTOR, "advance_ratio": 0.25, "inflow_ratio": 0.04, "collective": 6.0},
                          ("collective", "theta_1c", "theta_1s")),
    "/v1/dynamics/flap": ({"rotor": ROTOR, "collective": 8.0, "inflow_ratio": 0.05},
                          ("collective", "theta_1c", "theta_1s")),
    "/v1/axial/blade-element": ({"rotor": ROTOR, "collective": 6.0}, ("collective",)),
    "/v1/axial/bemt": ({"rotor": ROTOR, "collective": 6.0}, ("collective",)),
    "/v1/autorotation": ({"rotor": ROTOR, "weight": 20_000, "collective": 2.0}, ("collective",)),
    "/v1/stability/flap-lag": ({"lock_number": 5.0, "solidity": 0.05, "flap_frequency": 1.15, "lag_frequency": 1.4,
                                "structural_coupling": 0.0, "collective": 10.0}, ("collective",)),
}
CASES = [(path, field) for path, (_, fields) in ENDPOINTS.items() for field in fields]
#: Out-of-range values and the refusal each must give (the number is the range's end, as the API prints it).
OUTSIDE = [(45.5, "must be <= 45.0 deg"), (-46.0, "must be >= -45.0 deg"), ("0.8 rad", "must be <= 45.0 deg"),
           ([10.0, 50.0], "item 1 must be <= 45.0 deg")]


@pytest.mark.parametrize(("value", "reason"), OUTSIDE)
@pytest.mark.parametrize(("path", "field"), CASES)
async def test_the_same_refusal_on_every_endpoint(client, path, field, value, reason):
    body, _ = ENDPOINTS[path]
    problem = assert_problem(await client.post(path, json={**body, field: value}), 422, field)
    assert problem["detail"] == f"{field}: {reason}"


@pytest.mark.parametrize(("path", "field"), CASES)
async def test_the_ends_of_the_range_pass_the_schema(client, path, field):
    # ±45° is inside the range: a refusal can only be the model's validity (flap–lag in hover needs θ ≥ 0 for
    # thrust), never the range's words
    body, _ = ENDPOINTS[path]
    for value in (45.0, -45.0):
        response = await client.post(path, json={**body, field: value})
        if response.status_code != 200:
            assert response.status_code == 422 and "must be" not in response.json()["detail"], response.text


async def test_the_openapi_document_gives_every_control_field_the_same_range(client):
    document = (await client.get("/openapi.json")).json()
    schemas = document["components"]["schemas"]
    names = {"ForwardRotorRequest": ("collective", "theta_1c", "theta_1s"),
             "FlapRequest": ("collective", "theta_1c", "theta_1s"), "FlapLagRequest": ("collective",),
             "BladeElementRequest": ("collective",), "BemtRequest": ("collective",),
             "AutorotationRequest": ("collective",)}
    for schema, fields in names.items():
        for field in fields:
            number = schemas[schema]["properties"][field]["anyOf"][0]["anyOf"][0]
            assert (number["minimum"], number["maximum"]) == (-45.0, 45.0), (schema, field)
