"""The lean request path (service/http/routing.py) and the rotor cache (service/rotor_cache.py) against the plain one.

The reference is the same app with every route rebuilt as FastAPI's own ``APIRoute`` (json.loads, dependency
solving, response re-validation and encoding) and the rotor cache off. For every example request of the
OpenAPI document the app must give the reference's status and JSON, with the lean routes on and off
(``ROTOR_LEAN_ROUTES``); for malformed requests, the same status and the same offending fields. The rotor cache
must hand back a rotor only for an identical rotor block and airfoils map.
"""

import pathlib
import tomllib
from importlib.metadata import version

import httpx
import pytest
from fastapi.routing import APIRoute
from packaging.requirements import Requirement
from starlette.routing import Match

from service.config import Settings
from service.examples import EXAMPLES, ROTOR
from service.http.routing import ModelRoute, _plan, route_path
from service.main import create_app
from service.rotor_cache import RotorCache
from service.schemas.axial import BladeElementRequest
from tests.api.conftest import assert_problem

pytestmark = pytest.mark.anyio
JSON = {"content-type": "application/json"}


def _reference_app(settings: Settings):
    app = create_app(settings.model_copy(update={"rotor_cache_entries": 0}))
    for index, route in enumerate(app.router.routes):
        if isinstance(route, ModelRoute):
            app.router.routes[index] = APIRoute(
                route.path, route.endpoint, response_model=route.response_model, methods=route.methods,
                name=route.name, responses=route.responses, tags=route.tags,
            )
    return app


@pytest.fixture
async def reference(settings):
    app = _reference_app(settings)
    assert not any(isinstance(r, ModelRoute) for r in app.router.routes)
    async with httpx.AsyncClient(transport=httpx.ASGITransport(app=app), base_url="http://testserver") as c:
        yield c


@pytest.fixture(params=[True, False], ids=["lean", "fastapi-handler"])
async def served(request, settings):
    """A client of the app with the lean routes on, then off (``ROTOR_LEAN_ROUTES=false``)."""
    app = create_app(settings.model_copy(update={"lean_routes": request.param}))
    assert any(isinstance(r, ModelRoute) for r in app.router.routes) is request.param
    async with httpx.AsyncClient(transport=httpx.ASGITransport(app=app), base_url="http://testserver") as c:
        yield c


def test_fastapi_is_pinned_to_the_minor_release_the_lean_handler_is_tested_with():
    """The lean handler stands in for part of FastAPI's, which minor releases change: the installed FastAPI must
    satisfy the pin, and the pin must allow a single minor release."""
    project = tomllib.loads((pathlib.Path(__file__).parents[2] / "pyproject.toml").read_text())["project"]
    (pin,) = [Requirement(r) for r in project["dependencies"] if Requirement(r).name == "fastapi"]
    installed = version("fastapi")
    major, minor = map(int, installed.split(".")[:2])
    assert pin.specifier.contains(installed)
    assert not any(pin.specifier.contains(f"{major}.{other}.0") for other in (minor - 1, minor + 1))


def test_route_paths_agree_with_starlettes():
    """``route_path`` copies Starlette's private ``get_route_path``: the two agree on every kind of mount."""
    from starlette._utils import get_route_path

    paths = ["/", "", "/v1/axial/momentum", "/api", "/api/", "/api/v1/axial/momentum", "/apiv1", "/api//x"]
    for path in paths:
        for root_path in (None, "", "/", "/api", "/api/", "/ap", "/other"):
            scope = {"type": "http", "path": path} | ({} if root_path is None else {"root_path": root_path})
            assert route_path(scope) == get_route_path(scope), scope


async def test_without_lean_routes_the_openapi_document_is_the_same(settings):
    lean, plain = (create_app(settings.model_copy(update={"lean_routes": on})) for on in (True, False))
    assert not any(isinstance(r, ModelRoute) for r in plain.router.routes)
    assert [r.path for r in plain.router.routes] == [r.path for r in lean.router.routes]
    assert plain.openapi() == lean.openapi()


def test_every_api_operation_takes_the_lean_path(app):
    lean = {r.path for r in app.router.routes if isinstance(r, ModelRoute) and _plan(r.endpoint) is not None}
    assert {path.split("?")[0] for _, path, _ in EXAMPLES} <= lean


@pytest.mark.parametrize(("method", "path", "body"), EXAMPLES, ids=[f"{m} {p}" for m, p, _ in EXAMPLES])
async def test_examples_answer_as_fastapis_own_handler(served, reference, method, path, body):
    ours = await served.request(method, path, json=body)
    theirs = await reference.request(method, path, json=body)
    assert ours.status_code == theirs.status_code == 200, ours.text
    assert ours.headers["content-type"] == theirs.headers["content-type"]
    assert ours.json() == theirs.json()


MALFORMED = [
    ("POST", "/v1/axial/blade-element", {"rotor": ROTOR}),  # no operating variable
    ("POST", "/v1/axial/blade-element", {"collective": 6.0}),  # no rotor
    ("POST", "/v1/axial/blade-element", {"rotor": {**ROTOR, "blade_count": "four"}, "collective": 6.0}),
    ("POST", "/v1/axial/blade-element", {"rotor": {**ROTOR, "radius": -1.0}, "collective": 6.0}),
    ("POST", "/v1/axial/blade-element", {"rotor": ROTOR, "collective": 6.0, "colective": 6.0}),
    ("POST", "/v1/axial/blade-element?units=metric", {"rotor": ROTOR, "collective": 6.0}),
    ("POST", "/v1/axial/blade-element?units=metric", {"rotor": ROTOR, "collective": "six"}),  # query, then body
    ("POST", "/v1/axial/bemt", {"rotor": ROTOR, "collective": 6.0, "stations": 0}),
    ("POST", "/v1/axial/momentum", {"thrust": "71 kN", "radius": "8 parsecs"}),
    ("POST", "/v1/autorotation", {"rotor": ROTOR, "weight": 71172, "collective": 2.0, "method": "exact"}),
    ("GET", "/v1/axial/induced-velocity-curve?points=1", None),
    ("GET", "/v1/axial/induced-velocity-curve?model=glauert", None),
]


@pytest.mark.parametrize(("method", "path", "body"), MALFORMED)
async def test_malformed_requests_name_the_same_fields(served, reference, method, path, body):
    ours = await served.request(method, path, json=body)
    theirs = await reference.request(method, path, json=body)
    assert ours.status_code == theirs.status_code
    assert 400 <= ours.status_code < 500
    assert ours.headers["content-type"].startswith("application/problem+json")
    assert [e["field"] for e in ours.json()["errors"]] == [e["field"] for e in theirs.json()["errors"]]


@pytest.mark.parametrize("raw", [b'{"rotor": {"radius": 8', b"[" * 5000, b"{'rotor': 1}"])
async def test_invalid_json_is_400_naming_the_body(client, raw):
    response = await client.post("/v1/axial/blade-element", content=raw, headers={"content-type": "application/json"})
    assert response.status_code == 400
    assert response.headers["content-type"].startswith("application/problem+json")
    assert [e["field"] for e in response.json()["errors"]] == ["body"]


async def test_bodies_are_utf8_and_a_byte_order_mark_is_ignored(client):
    text = '{"rotor": {"radius": 8.0, "blade_count": 4, "chord": 0.6, "tip_speed": 200.0}, "collective": 6.0}'
    plain = await client.post("/v1/axial/blade-element", content=text.encode(), headers=JSON)
    marked = await client.post("/v1/axial/blade-element", content=b"\xef\xbb\xbf" + text.encode(), headers=JSON)
    assert plain.status_code == marked.status_code == 200
    assert plain.json() == marked.json()
    utf16 = await client.post("/v1/axial/blade-element", content=text.encode("utf-16"), headers=JSON)
    assert_problem(utf16, 400, "body")


async def test_empty_body_is_the_missing_body(served, reference):
    ours = await served.post("/v1/axial/blade-element", content=b"", headers={"content-type": "application/json"})
    theirs = await reference.post("/v1/axial/blade-element", content=b"", headers={"content-type": "application/json"})
    assert ours.status_code == theirs.status_code == 422
    assert ours.json()["errors"] == theirs.json()["errors"] == [{"field": "body", "reason": "Field required"}]


# --- the rotor cache -----------------------------------------------------------------------------------------

BLADE_ELEMENT = {"rotor": ROTOR, "collective": 6.0}


async def test_a_repeated_rotor_is_built_once_and_answers_the_same(app, client, reference):
    first = await client.post("/v1/axial/blade-element", json=BLADE_ELEMENT)
    second = await client.post("/v1/axial/blade-element", json=BLADE_ELEMENT)
    uncached = await reference.post("/v1/axial/blade-element", json=BLADE_ELEMENT)
    assert first.json() == second.json() == uncached.json()
    assert len(app.state.rotors) == 1


async def test_any_difference_in_the_rotor_or_its_airfoils_is_a_new_rotor(app, client):
    base = (await client.post("/v1/axial/blade-element", json=BLADE_ELEMENT)).json()["ct"]
    steeper = {"rotor": {**ROTOR, "airfoil": {**ROTOR["airfoil"], "lift_curve_slope": 6.0}}, "collective": 6.0}
    assert (await client.post("/v1/axial/blade-element", json=steeper)).json()["ct"] > base
    by_ref = {"rotor": {**ROTOR, "airfoil": {"ref": "main"}}, "collective": 6.0}
    ct_a = (await client.post("/v1/axial/blade-element", json={**by_ref, "airfoils": {"main": ROTOR["airfoil"]}}))
    ct_b = await client.post(
        "/v1/axial/blade-element", json={**by_ref, "airfoils": {"main": {**ROTOR["airfoil"], "lift_curve_slope": 6.0}}}
    )
    assert ct_a.json()["ct"] == pytest.approx(base, rel=1e-12)  # the same airfoil, reached by reference
    assert ct_b.json()["ct"] > ct_a.json()["ct"]  # same rotor block, different airfoils map: not the cached rotor
    assert len(app.state.rotors) == 4


async def test_airfoil_names_cannot_forge_another_requests_key(client):
    """A name holding '|' and '=' cannot spell another request's map (found by an outside review of text keys:
    B used to get A's cached rotor instead of its 422; keys are now tuples of name and airfoil)."""
    rotor = {**ROTOR, "airfoil": {"ref": "b"}}
    a = {"rotor": rotor, "collective": 6.0, "airfoils": {"a": {"ref": "x"}, "b": {"lift_curve_slope": 6.0}}}
    dumped = BladeElementRequest.model_validate(a).airfoils["a"].model_dump_json()  # {"ref":"x"}, unused by A
    b = {"rotor": rotor, "collective": 6.0, "airfoils": {f"a={dumped}|b": {"lift_curve_slope": 6.0}}}
    assert (await client.post("/v1/axial/blade-element", json=a)).status_code == 200
    assert_problem(await client.post("/v1/axial/blade-element", json=b), 422, "rotor.airfoil.ref")


def test_rotor_keys_are_equal_exactly_when_the_validated_blocks_are():
    from service.rotor_cache import rotor_key
    from service.schemas.common import RotorSpec

    def key(block, airfoils=None):
        request = BladeElementRequest.model_validate({"rotor": block, "collective": 6.0, "airfoils": airfoils})
        return rotor_key(request.rotor, request.airfoils)

    table = {"x": [0.0, 1.0], "values": [0.6, 0.4]}
    implicit = {name: ROTOR[name] for name in ("radius", "blade_count", "chord", "tip_speed")}
    explicit = {**implicit, "twist": 0.0, "root_cutout": 0.0, "taper_ratio": 1.0, "airfoil": {}}
    assert key(implicit) == key(explicit)  # an omitted default is the default
    assert key({**ROTOR, "radius": "8.18 m"}) == key(ROTOR)  # a unit string, once converted, is the number
    variants = [
        ROTOR,
        {**ROTOR, "radius": 8.19},
        {**ROTOR, "blade_count": 5},
        {**ROTOR, "chord": table},
        {**ROTOR, "chord": {**table, "values": [0.6, 0.41]}},
        {**ROTOR, "airfoil": {**ROTOR["airfoil"], "drag_coefficients": [0.0081, -0.0216, 0.41]}},
        {**ROTOR, "airfoil": {**ROTOR["airfoil"], "stall_angle": None}},
        {**ROTOR, "airfoil": {**ROTOR["airfoil"], "drag_coefficients": [0.0, 0.0, 0.0]}},
        {**ROTOR, "airfoil": {**ROTOR["airfoil"], "drag_coefficients": [-0.0, 0.0, 0.0]}},  # -0.0 can reach outputs
        {**ROTOR, "airfoil": {"ref": "main"}},
    ]
    keys = [key(v, {"main": ROTOR["airfoil"]} if "ref" in str(v) else None) for v in variants]
    assert len(set(keys)) == len(variants)  # hashable, and each difference is a different key
    by_ref = {**ROTOR, "airfoil": {"ref": "main"}}
    assert key(by_ref, {"main": ROTOR["airfoil"]}) != key(by_ref, {"main": {**ROTOR["airfoil"], "stall_angle": 11}})
    assert isinstance(RotorSpec.model_validate(ROTOR), RotorSpec)


def test_cache_evicts_the_least_recently_used_by_count_and_by_size():
    cache = RotorCache(max_entries=2, max_bytes=100)  # a string "rotor" holds 32 bytes, plus its key's
    built = []

    def build(name):
        return lambda: built.append(name) or name

    assert cache.get("a", build("a")) == "a"
    assert cache.get("b", build("b")) == "b"
    assert cache.get("a", build("a2")) == "a"  # a hit, and now the most recent
    cache.get("c", build("c"))  # over two entries: b, the least recent, goes
    assert cache.get("b", build("b2")) == "b2"  # rebuilt; a goes
    assert built == ["a", "b", "c", "b2"] and cache.bytes == 2 * 33
    cache.get("x" * 40, build("long"))  # 33 + 33 + 72 bytes exceed 100: c, then b2 go
    assert len(cache) == 1 and cache.bytes == 72
    cache.get("y" * 80, build("huge"))  # 112 bytes, more than the whole budget: answered, never stored
    assert len(cache) == 1
    assert built == ["a", "b", "c", "b2", "long", "huge"]


def test_the_budget_counts_the_tables_a_rotor_holds():
    import numpy as np

    from rotor_engine.airfoils.models import LinearAirfoil
    from rotor_engine.rotor import Rotor, Tabulated, linear_twist
    from service.rotor_cache import footprint

    table, other = np.zeros((400, 99)), np.ones((400, 99))
    assert footprint((table, [other, 1.0])) >= 2 * table.nbytes
    assert footprint((table, [table])) < 2 * table.nbytes  # one array held twice is counted once
    rotor = Rotor(8.0, 4, Tabulated((0.0, 1.0), (0.5, 0.4)), linear_twist(0.0), 0.0, LinearAirfoil())
    assert 0 < footprint(rotor) < 10_000


def test_a_failed_build_stores_nothing_and_zero_entries_disables():
    cache = RotorCache(max_entries=4, max_bytes=100)

    def fail():
        raise ValueError("bad rotor")

    with pytest.raises(ValueError):
        cache.get("k", fail)
    assert len(cache) == 0
    off = RotorCache(max_entries=0, max_bytes=100)
    off.get("k", lambda: "rotor")
    assert len(off) == 0


def test_lean_route_matching_agrees_with_fastapis(app):
    """The string comparison that rejects other paths first must not change which route a request reaches."""
    paths = ["/v1/axial/blade-element", "/v1/axial/blade-element/", "/v1/axial/blade-elemen", "/docs", "/",
             "/v1/axial/momentum", "/livez", "/mounted/v1/axial/blade-element"]
    scopes = [{"type": "http", "path": path, "root_path": root, "method": method, "headers": [], "query_string": b""}
              for path in paths for root in ("", "/mounted") for method in ("GET", "POST")]
    lean = [route for route in app.router.routes if isinstance(route, ModelRoute)]
    assert lean
    for route in lean:
        for scope in scopes:
            assert route.matches(dict(scope))[0] == APIRoute.matches(route, dict(scope))[0], (route.path, scope)
        newline = {**scopes[0], "path": route.path + "\n"}  # the one documented difference: Starlette's $ matches
        assert route.matches(newline)[0] is Match.NONE  # before a final newline; the lean route does not


async def test_signatures_the_lean_handler_cannot_serve_fall_back_to_fastapis():
    """A required query parameter (found by a review: the lean path passed PydanticUndefined through) and a
    route dependency both take FastAPI's own handler, which answers them as FastAPI does."""
    from fastapi import Depends, FastAPI, Query

    from service.http.routing import topic_router

    router = topic_router("x", "/x")

    @router.get("/required")
    async def required(n: int = Query(..., ge=1)) -> dict:
        return {"n": n}

    @router.get("/depends", dependencies=[Depends(lambda: None)])
    async def depends(n: int = Query(1)) -> dict:
        return {"n": n}

    assert _plan(required) is None
    app = FastAPI()
    app.include_router(router)
    async with httpx.AsyncClient(transport=httpx.ASGITransport(app=app), base_url="http://t") as c:
        assert (await c.get("/x/required")).status_code == 422
        assert (await c.get("/x/required?n=3")).json() == {"n": 3}
        assert (await c.get("/x/depends?n=2")).json() == {"n": 2}


def test_an_answer_cannot_carry_a_nan():
    """pydantic would serialise NaN as null, even in a non-nullable field; every response model refuses it."""
    from pydantic import ValidationError

    from service.schemas.common import AtmosphereOut

    with pytest.raises(ValidationError):
        AtmosphereOut(density=float("nan"), temperature=288.15, pressure=101325.0, speed_of_sound=340.3,
                      density_altitude=0.0)
