"""Contract tests through the Python client (rotor_client), as another team's service calls us.

Each documented example is sent with :class:`rotor_client.AsyncRotorClient` and must come back as its route's typed
response model, unchanged by the round trip; bad input must raise :class:`rotor_client.ProblemError` naming the
field. Across endpoints the answers must agree where the physics says they do (second routes through the service):
the trim's controls and inflow, given to /v1/forward/rotor, reproduce the trim's rotor forces; /v1/axial/momentum's
hover power is T^1.5/sqrt(2 rho A) (notes Eq. 1.1.8); a sweep sent in chunks equals the sweep sent whole.
"""

import math

import httpx
import pytest

from rotor_client import AsyncRotorClient, ProblemError, response_model
from service.examples import EXAMPLES
from tests.api.test_trim_api import AIR, TUM

pytestmark = pytest.mark.anyio


@pytest.fixture
async def client(app):
    transport = httpx.ASGITransport(app=app)
    async with httpx.AsyncClient(transport=transport, base_url="http://contract", timeout=120) as http:
        yield AsyncRotorClient(http=http)


@pytest.mark.parametrize(("method", "path", "body"), EXAMPLES, ids=[f"{m} {p}" for m, p, _ in EXAMPLES])
async def test_every_example_answers_its_typed_model(client, method, path, body):
    route = path.split("?")[0]
    query = dict(part.split("=") for part in path.split("?")[1].split("&")) if "?" in path else {}
    answer = await client.request(method, route, body, **query)
    model = response_model(route, method)
    assert model is not None and isinstance(answer, model)
    again = model.model_validate(answer.model_dump(mode="json"))  # what a client stores and reads back
    assert again == answer
    if route != "/v1/airfoils/parse":  # every analysis names its models and lists its warnings (a parse has none)
        assert answer.models and isinstance(answer.warnings, list)


async def test_a_bad_field_is_a_problem_naming_it(client):
    with pytest.raises(ProblemError) as raised:
        await client.post("/v1/axial/momentum", {"thrust": "16000 lb", "radius": 8.18})
    assert raised.value.status == 422 and raised.value.fields == ["thrust"]
    with pytest.raises(ProblemError) as raised:
        await client.post("/v1/trim", {"helicopter": TUM, "speed": 40.0, "atmosphere": AIR, "trim": "sideways"})
    assert raised.value.status == 422 and raised.value.fields == ["trim"]


async def test_hover_power_is_the_momentum_closed_form(client):
    thrust, radius, density = 71172.0, 8.18, 1.225
    answer = await client.post("/v1/axial/momentum", {"thrust": thrust, "radius": radius,
                                                      "atmosphere": {"density": density}})
    assert answer.power == pytest.approx(thrust**1.5 / math.sqrt(2 * density * math.pi * radius**2), rel=1e-12)


async def test_the_trim_state_given_to_the_rotor_endpoint_gives_the_trims_forces(client):
    trimmed = await client.post("/v1/trim", {"helicopter": TUM, "speed": [40.0, 70.0], "atmosphere": AIR})
    assert all(trimmed.converged)
    for i in range(2):
        rotor = await client.post("/v1/forward/rotor", {
            "rotor": TUM["main_rotor"], "atmosphere": AIR, "advance_ratio": trimmed.advance_ratio[i],
            "inflow_ratio": trimmed.inflow_ratio[i], "shaft_angle": trimmed.shaft_angle[i],
            "collective": trimmed.collective[i], "theta_1c": trimmed.theta_1c[i], "theta_1s": trimmed.theta_1s[i]})
        assert rotor.ct == pytest.approx(trimmed.ct[i], rel=1e-9)
        assert rotor.ch == pytest.approx(trimmed.ch[i], rel=1e-7, abs=1e-12)
        assert rotor.beta_1c == pytest.approx(trimmed.beta_1c[i], rel=1e-7, abs=1e-10)
        assert rotor.beta_1s == pytest.approx(trimmed.beta_1s[i], rel=1e-7, abs=1e-10)


async def test_a_sweep_in_chunks_equals_the_sweep_sent_whole(client):
    body = {"rotor": TUM["main_rotor"], "atmosphere": AIR, "advance_ratio": 0.2, "inflow_ratio": 0.03,
            "collective": 6.0}
    angles = [-3.0 + 0.5 * i for i in range(9)]
    whole = await client.post("/v1/forward/rotor", {**body, "theta_1s": angles})
    chunked = await client.sweep("/v1/forward/rotor", body, "theta_1s", angles, chunk=4)
    assert chunked.ct == whole.ct and chunked.beta_1c == whole.beta_1c
