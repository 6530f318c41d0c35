"""The Python client (rotor_client) against the app in process.

Expected values: hover momentum v_h = sqrt(T/(2 rho A)) (notes Eq. 1.1.8) at 1.225 kg/m^3; a sweep
split into chunks must equal the same sweep sent whole (a second route through the service); a 503 is retried.
"""

import asyncio
import math

import httpx
import pytest

from rotor_client import AsyncRotorClient, ProblemError, RotorClient, response_model
from service.main import create_app
from service.schemas.axial import MomentumRequest, MomentumResponse

THRUSTS = [1e4 + 1500.0 * i for i in range(10)]


def in_process(app) -> httpx.Client:
    """A synchronous httpx client whose requests the ASGI app answers in process."""

    async def forward(request: httpx.Request) -> httpx.Response:
        async with httpx.AsyncClient(transport=httpx.ASGITransport(app=app), base_url="http://testserver") as inner:
            answer = await inner.send(httpx.Request(request.method, request.url, headers=request.headers,
                                                    content=request.content))
            return httpx.Response(answer.status_code, headers=answer.headers, content=answer.content)

    return httpx.Client(transport=httpx.MockTransport(lambda r: asyncio.run(forward(r))), base_url="http://testserver")


@pytest.fixture(scope="module")
def client():
    with RotorClient(http=in_process(create_app())) as c:
        yield c


def test_answer_is_the_typed_response_model(client):
    request = MomentumRequest.model_validate({"thrust": 71172.0, "radius": 7.92, "atmosphere": {"density": 1.225}})
    answer = client.post("/v1/axial/momentum", request)
    assert isinstance(answer, MomentumResponse)
    assert answer.induced_velocity == pytest.approx(math.sqrt(71172.0 / (2 * 1.225 * math.pi * 7.92**2)), rel=1e-12)


def test_unit_strings_and_us_units_pass_through(client):
    si = client.post("/v1/axial/momentum", {"thrust": "16000 lbf", "radius": "26 ft"})
    us = client.post("/v1/axial/momentum", {"thrust": "16000 lbf", "radius": "26 ft"}, units="us")
    assert us.units["induced_velocity"] == "ft/s"
    assert us.induced_velocity == pytest.approx(si.induced_velocity / 0.3048, rel=1e-12)


def test_problem_names_the_field(client):
    with pytest.raises(ProblemError) as caught:
        client.post("/v1/axial/momentum", {"thrust": -1.0, "radius": 4.0})
    assert caught.value.status == 422 and "thrust" in caught.value.fields


def test_sweep_in_chunks_equals_the_sweep_sent_whole(client):
    whole = client.post("/v1/axial/momentum", {"thrust": THRUSTS, "radius": 4.0})
    split = client.sweep("/v1/axial/momentum", {"radius": 4.0}, "thrust", THRUSTS, chunk=3)
    assert split.model_dump() == whole.model_dump()


def test_503_is_retried_after_its_retry_after():
    calls = []
    service = in_process(create_app())

    def handler(request: httpx.Request) -> httpx.Response:
        calls.append(request)
        if len(calls) < 3:
            return httpx.Response(503, headers={"Retry-After": "0"}, json={"title": "Busy", "detail": "busy"})
        return service.post(request.url.path, content=request.content, headers={"content-type": "application/json"})

    http = httpx.Client(transport=httpx.MockTransport(handler), base_url="http://testserver")
    with RotorClient(http=http) as retried:
        answer = retried.post("/v1/axial/momentum", {"thrust": 1e4, "radius": 4.0})
    assert len(calls) == 3 and isinstance(answer, MomentumResponse)


def test_503_beyond_the_retries_is_a_problem():
    busy_answer = httpx.Response(503, headers={"Retry-After": "0"}, json={"title": "Busy"})
    http = httpx.Client(transport=httpx.MockTransport(lambda r: busy_answer), base_url="http://testserver")
    with RotorClient(http=http) as busy, pytest.raises(ProblemError) as caught:
        busy.post("/v1/axial/momentum", {"thrust": 1e4, "radius": 4.0})
    assert caught.value.status == 503


def test_every_analysis_route_has_a_response_model():
    routes = [r for r in create_app().routes if getattr(r, "path", "").startswith("/v1/")]
    assert all(response_model(r.path, next(iter(r.methods))) is not None for r in routes)


@pytest.mark.anyio
async def test_async_client_and_concurrent_chunks():
    transport = httpx.ASGITransport(app=create_app())
    async with AsyncRotorClient(http=httpx.AsyncClient(transport=transport, base_url="http://testserver")) as c:
        whole = await c.post("/v1/axial/momentum", {"thrust": THRUSTS, "radius": 4.0})
        split = await c.sweep("/v1/axial/momentum", {"radius": 4.0}, "thrust", THRUSTS, chunk=4)
    assert split.model_dump() == whole.model_dump()
