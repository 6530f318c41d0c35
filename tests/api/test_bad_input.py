"""Bad input: every malformed request gets a 4xx problem+json naming the field (RFC 9457)."""

import json

import anyio
import pytest

from tests.api.conftest import ROTOR, assert_problem

pytestmark = pytest.mark.anyio

M = "/v1/axial/momentum"
B = "/v1/axial/blade-element"
GOOD_MOMENTUM = {"thrust": 10000.0, "radius": 4.0}
GOOD_BET = {"rotor": ROTOR, "collective": 6.0}


def with_(base, **changes):
    body = json.loads(json.dumps(base))
    for path, value in changes.items():
        target, *keys = path.split("__")
        node = body
        for key in [target, *keys][:-1]:
            node = node[key]
        last = [target, *keys][-1]
        if value is ...:
            del node[last]
        else:
            node[last] = value
    return body


CASES = [
    # (id, path, body, status, field)
    ("missing thrust", M, with_(GOOD_MOMENTUM, thrust=...), 422, "thrust"),
    ("missing radius", M, with_(GOOD_MOMENTUM, radius=...), 422, "radius"),
    ("string thrust", M, with_(GOOD_MOMENTUM, thrust="ten"), 422, "thrust"),
    ("boolean radius", M, with_(GOOD_MOMENTUM, radius=True), 422, "radius"),
    ("negative thrust", M, with_(GOOD_MOMENTUM, thrust=-1.0), 422, "thrust"),
    ("zero radius", M, with_(GOOD_MOMENTUM, radius=0), 422, "radius"),
    ("absurd radius", M, with_(GOOD_MOMENTUM, radius=10_000), 422, "radius"),
    ("absurd descent rate", M, with_(GOOD_MOMENTUM, climb_rate=-500.0), 422, "climb_rate"),
    (
        "unknown induced-velocity model",
        M,
        with_(GOOD_MOMENTUM, induced_velocity_model="glauert"),
        422,
        "induced_velocity_model",
    ),
    ("unknown field", M, with_(GOOD_MOMENTUM, colour="red"), 422, "colour"),
    ("empty sweep", M, with_(GOOD_MOMENTUM, thrust=[]), 422, "thrust"),
    ("bad item in sweep", M, with_(GOOD_MOMENTUM, thrust=[1.0, "x"]), 422, "thrust"),
    ("unequal sweeps", M, with_(GOOD_MOMENTUM, thrust=[1e3, 2e3], climb_rate=[1, 2, 3]), 422, "climb_rate"),
    ("density and altitude", M, with_(GOOD_MOMENTUM, atmosphere={"density": 1.0, "altitude": 100}), 422, "atmosphere"),
    ("negative density", M, with_(GOOD_MOMENTUM, atmosphere={"density": -1.0}), 422, "atmosphere.density"),
    ("altitude above ISA", M, with_(GOOD_MOMENTUM, atmosphere={"altitude": 1e6}), 422, "atmosphere.altitude"),
    ("kappa below one", M, with_(GOOD_MOMENTUM, induced_power_factor=0.5), 422, "induced_power_factor"),
    ("two operating variables", B, with_(GOOD_BET, ct=0.005), 422, "body"),
    ("no operating variable", B, with_(GOOD_BET, collective=...), 422, "body"),
    ("missing rotor", B, with_(GOOD_BET, rotor=...), 422, "rotor"),
    ("zero blades", B, with_(GOOD_BET, rotor__blade_count=0), 422, "rotor.blade_count"),
    ("million blades", B, with_(GOOD_BET, rotor__blade_count=1_000_000), 422, "rotor.blade_count"),
    ("fractional blades", B, with_(GOOD_BET, rotor__blade_count=2.5), 422, "rotor.blade_count"),
    ("root cutout 1", B, with_(GOOD_BET, rotor__root_cutout=1.0), 422, "rotor.root_cutout"),
    ("chord over radius", B, with_(GOOD_BET, rotor__chord=20.0), 422, "rotor"),
    ("omega and tip speed", B, with_(GOOD_BET, rotor__omega=20.0), 422, "rotor"),
    ("supersonic tip", B, with_(GOOD_BET, rotor__tip_speed=900.0), 422, "rotor.tip_speed"),
    ("unknown tip loss", B, with_(GOOD_BET, tip_loss="prandtl"), 422, "tip_loss"),
    ("collective too big", B, with_(GOOD_BET, collective=80.0), 422, "collective"),
    (
        "two drag coefficients",
        B,
        with_(GOOD_BET, rotor__airfoil={"drag_coefficients": [0.01, 0.0]}),
        422,
        "rotor.airfoil.drag_coefficients",
    ),
    (
        "negative drag",
        B,
        with_(GOOD_BET, rotor__airfoil={"drag_coefficients": [-0.01, 0.0, 0.0]}),
        422,
        "rotor.airfoil",
    ),
    ("table lengths differ", B, with_(GOOD_BET, rotor__twist={"x": [0, 1], "values": [0, -4, -8]}), 422, "rotor.twist"),
    (
        "table not increasing",
        B,
        with_(GOOD_BET, rotor__twist={"x": [0, 0.5, 0.4], "values": [0, -4, -8]}),
        422,
        "rotor.twist",
    ),
    # a negative collective in hover is the mirror image (200); in climb it is outside uniform-inflow BET
    ("negative collective in climb", B, with_(GOOD_BET, collective=-4.0, climb_rate=2.0), 422, "collective"),
    # a descent point is valid now; Betz's tip loss there is not
    ("Betz tip loss in descent", B, with_(GOOD_BET, climb_rate=-1.0, tip_loss="betz"), 422, "tip_loss"),
    ("ct over limit", B, with_(GOOD_BET, collective=..., ct=0.5), 422, "ct"),
]


@pytest.mark.parametrize(("path", "body", "status", "field"), [c[1:] for c in CASES], ids=[c[0] for c in CASES])
async def test_malformed_request(client, path, body, status, field):
    with anyio.fail_after(10):  # a bound on the answer (a hang fails), not a speed measurement
        assert_problem(await client.post(path, json=body), status, field)


@pytest.mark.parametrize(
    "raw",
    [
        b'{"thrust": NaN, "radius": 4}',
        b'{"thrust": Infinity, "radius": 4}',
        b'{"thrust": -Infinity, "radius": 4}',
        b'{"thrust": 1e999, "radius": 4}',
    ],
    ids=["NaN", "Infinity", "-Infinity", "overflow"],
)
async def test_non_finite_json_extensions(client, raw):
    r = await client.post(M, content=raw, headers={"content-type": "application/json"})
    assert_problem(r, 422, "thrust")


async def test_truncated_json_is_400(client):
    r = await client.post(M, content=b'{"thrust": 10', headers={"content-type": "application/json"})
    assert_problem(r, 400, "body")


async def test_wrong_content_type_is_415(client):
    r = await client.post(
        M, content=b"thrust=1&radius=2", headers={"content-type": "application/x-www-form-urlencoded"}
    )
    assert_problem(r, 415, "body")


@pytest.mark.parametrize("size", [2_000_000, 50_000_000], ids=["2 MB", "50 MB"])
async def test_body_over_the_limit_is_413(client, size):
    r = await client.post(M, content=b" " * size, headers={"content-type": "application/json"})
    assert_problem(r, 413, "body")


def _chunked(data: bytes, size: int = 65_536):
    async def chunks():
        for start in range(0, len(data), size):
            yield data[start : start + size]

    return chunks()


async def test_a_chunked_body_without_content_length_is_guarded_as_it_streams(client):
    """No Content-Length (chunked): the guard counts the streamed bytes and replays a body within the limit."""
    good = b'{"thrust": 1000, "radius": 1.0}'
    r = await client.post(M, content=_chunked(good, 7), headers={"content-type": "application/json"})
    assert "content-length" not in r.request.headers and r.status_code == 200, r.text
    assert r.json() == (await client.post(M, json={"thrust": 1000, "radius": 1.0})).json()
    json_type, text_type = {"content-type": "application/json"}, {"content-type": "text/plain"}
    assert_problem(await client.post(M, content=_chunked(b" " * 2_000_000), headers=json_type), 413, "body")
    assert_problem(await client.post(M, content=_chunked(b"thrust=1"), headers=text_type), 415, "body")


async def test_deeply_nested_json_is_refused(client):
    raw = b'{"thrust": ' + b"[" * 5000 + b"]" * 5000 + b', "radius": 4}'
    r = await client.post(M, content=raw, headers={"content-type": "application/json"})
    assert 400 <= r.status_code < 500
    assert r.headers["content-type"].startswith("application/problem+json")


@pytest.mark.parametrize("settings_limit", [5])
async def test_sweep_over_the_configured_limit(app, client, settings_limit):
    from service.config import Settings

    app.state.settings = Settings(max_sweep_points=settings_limit)
    r = await client.post(M, json={"thrust": [1000.0] * 6, "radius": 2.0})
    body = assert_problem(r, 422, "thrust")
    assert "at most 5" in body["detail"]


async def test_unknown_path_and_method_answer_problem_json(client):
    assert_problem(await client.get("/v1/nowhere"), 404)
    assert_problem(await client.get(M), 405)


# Regressions from the outside review: each of these answered 500, or 200 with a meaningless number.
BIG_INT = "1" + "0" * 310
D = "/v1/design/optimum-hover-rotor"
DESIGN = {"blade_count": 4, "radius": 5.0, "tip_speed": 200.0, "ct": 0.006}
REVIEW_CASES = [
    ("integer beyond float range", M, f'{{"thrust": {BIG_INT}, "radius": 5}}', 422, "thrust"),
    ("design at the station limit works", D, {**DESIGN, "stations": 200}, 200, None),
    ("stall angle below 1 deg", D, {**DESIGN, "airfoil": {"stall_angle": 5e-5}}, 422, "airfoil.stall_angle"),
    ("design root chord beyond radius", D, {**DESIGN, "radius": 0.1, "ct": None, "tip_chord": 10.0}, 422, "tip_chord"),
    ("creeping tip speed", B, with_(GOOD_BET, rotor__tip_speed=1e-110), 422, "rotor.tip_speed"),
    ("negligible weight", "/v1/descent/partial-power", {"rotor": ROTOR, "weight": 5e-324, "power": 100}, 422, "weight"),
    ("thrust needing a 98 deg collective", B, with_(GOOD_BET, collective=..., ct=0.1), 422, "ct"),
    ("twist of 1e5 deg", B, with_(GOOD_BET, rotor__twist=1e5), 422, "rotor"),
    ("omega times radius supersonic", M, with_(GOOD_MOMENTUM, omega=5000.0), 422, "body"),
    ("BEMT thrust out of reach names thrust", "/v1/axial/bemt", {"rotor": ROTOR, "thrust": 9e6}, 422, "thrust"),
    (
        "BEMT distribution over its limit",
        "/v1/axial/bemt",
        {"rotor": ROTOR, "collective": [6.0] * 2000, "stations": 200},
        422,
        "include_distribution",
    ),
]


@pytest.mark.parametrize(
    ("path", "body", "status", "field"), [c[1:] for c in REVIEW_CASES], ids=[c[0] for c in REVIEW_CASES]
)
async def test_review_regressions(client, path, body, status, field):
    if isinstance(body, dict):
        body = {k: v for k, v in body.items() if v is not None}
        response = await client.post(path, json=body)
    else:
        response = await client.post(path, content=body.encode(), headers={"content-type": "application/json"})
    if status == 200:
        assert response.status_code == 200, response.text
    else:
        assert_problem(response, status, field)


async def _call_with_chunks(app, declared: bytes, chunks: list[bytes]) -> int:
    """Status of a POST to M sent straight to the ASGI app as chunked, beside a declared Content-Length."""
    sent: list[dict] = []
    messages = [{"type": "http.request", "body": chunk, "more_body": True} for chunk in chunks]
    messages.append({"type": "http.request", "body": b"", "more_body": False})

    async def receive():
        return messages.pop(0)

    async def send(message):
        sent.append(message)

    headers = [(b"content-type", b"application/json"), (b"content-length", declared),
               (b"transfer-encoding", b"chunked")]
    scope = {"type": "http", "asgi": {"version": "3.0"}, "http_version": "1.1", "method": "POST", "scheme": "http",
             "path": M, "raw_path": M.encode(), "root_path": "", "query_string": b"", "headers": headers,
             "server": ("testserver", 80), "client": ("127.0.0.1", 1)}
    await app(scope, receive, send)
    return sent[0]["status"]


async def test_a_content_length_beside_chunked_transfer_encoding_is_not_trusted(app):
    """RFC 9112 §6.3: Transfer-Encoding overrides Content-Length, and h11 then delivers the whole chunked body;
    the guard counts it (found by an outside review: a small declared length let any size through), and a large
    declared length does not refuse a small chunked body."""
    assert await _call_with_chunks(app, b"100", [b" " * 600_000] * 4) == 413
    assert await _call_with_chunks(app, b"99999999", [b'{"thrust": 1000, ', b'"radius": 1.0}']) == 200


# Hardening (issue 12): more members of each input-side defect class than the issue's own examples, which
# tests/api/test_hardening.py replays. Each answered 500, stalled, or was accepted with a meaning nobody intended.
BIG_DIGITS = "1" + "0" * 5000  # beyond Python's 4,300-digit integer-string limit
FREE_C81 = ("FREE 1 3 1 3 1 2\n0.0\n-10.0 -1.0\n0.0 0.0\n10.0 1.0\n0.0\n-10.0 0.01\n0.0 0.01\n10.0 0.01\n"
            "0.0\n-180 0\n180 0\n")
POLAR = (" Mach =   0.300     Re =     1.000 e 6\n  alpha    CL        CD\n"
         "  -5.0  -0.5  0.01\n   0.0   0.0  0.01\n   5.0   0.5  0.01\n")
TABLE = {"name": "T", "lift": {"mach": [0.0], "alpha": [-10.0, 10.0], "values": [[-1.0], [1.0]]},
         "drag": {"mach": [0.0], "alpha": [-10.0, 10.0], "values": [[0.01], [0.01]]}}
BEMT = "/v1/axial/bemt"


def bemt_with(airfoil, **extra):
    return {"rotor": {**ROTOR, "airfoil": airfoil}, "collective": 6.0, **extra}


HARDENING_CASES = [
    # unit strings: the grammar, offset units, the float range
    ("exponent beyond 4", M, with_(GOOD_MOMENTUM, radius="1 m**-5"), 422, "radius"),
    ("doubled power operator", M, with_(GOOD_MOMENTUM, radius="1 m^^2"), 422, "radius"),
    ("a number inside the unit", M, with_(GOOD_MOMENTUM, radius="2 m*1e300"), 422, "radius"),
    ("a tower in a sweep item", M, with_(GOOD_MOMENTUM, climb_rate=["1 m/s", "1 m/s*3**3**15"]), 422, "climb_rate"),
    ("a logarithmic unit", M, with_(GOOD_MOMENTUM, radius="3 dB"), 422, "radius"),
    ("an offset unit in a rate", M, with_(GOOD_MOMENTUM, climb_rate="3 degF/s"), 422, "climb_rate"),
    ("an offset temperature squared", M,
     with_(GOOD_MOMENTUM, atmosphere={"pressure_altitude": 0, "outside_air_temperature": "15 degC**2"}), 422,
     "atmosphere.outside_air_temperature"),
    ("a tower in a chord table's unit", B,
     with_(GOOD_BET, rotor__chord={"x": [0, 1], "values": [0.5, 0.4], "unit": "m*3**3**15"}), 422, "rotor"),
    ("a 65-character quantity", M, with_(GOOD_MOMENTUM, radius="4" + " " * 63 + "m"), 422, "radius"),
    ("overflow to infinity", M, with_(GOOD_MOMENTUM, thrust="1e300 Ykgf**4/kgf**3"), 422, "thrust"),
    # tables: the map's size, references
    ("a reference inside the airfoils map", BEMT,
     bemt_with({"ref": "a"}, airfoils={"a": {"ref": "b"}, "b": {}}), 422, "airfoils.a.ref"),
    ("an airfoils map of 65", BEMT, bemt_with({}, airfoils={f"a{k}": {} for k in range(65)}), 422, "airfoils"),
    # table files: numbers and sizes the readers refuse, 422 naming the text
    ("C81 Mach count of 100", BEMT, bemt_with({"c81": FREE_C81.replace("FREE 1 3", "FREE 100 3")}), 422,
     "rotor.airfoil.c81"),
    ("C81 count of 401 angles", "/v1/airfoils/parse", {"c81": FREE_C81.replace("1 3 1 3 1 2", "1 401 1 3 1 2")}, 422,
     "c81"),
    ("C81 angle of 1e300", BEMT, bemt_with({"c81": FREE_C81.replace("10.0 1.0", "1e300 1.0")}), 422,
     "rotor.airfoil.c81"),
    ("C81 angles 1e-9 deg apart", BEMT,
     bemt_with({"c81": FREE_C81.replace("-10.0 -1.0\n0.0 0.0\n10.0 1.0", "-1e-9 -1.0\n0.0 0.0\n1e-9 1.0")}), 422,
     "rotor.airfoil.c81"),
    ("C81 drag of 1e308", BEMT, bemt_with({"c81": FREE_C81.replace("10.0 0.01", "10.0 1e308")}), 422,
     "rotor.airfoil.c81"),
    ("C81 in a section", BEMT,
     bemt_with({"sections": [{"x": 0.2, "airfoil": {}}, {"x": 0.8, "airfoil": {"c81": FREE_C81.replace(
         "0.0 0.01", "0.0 -0.01")}}]}), 422, "rotor.airfoil.sections.1.airfoil.c81"),
    ("XFOIL Mach of 1e999", BEMT, bemt_with({"xfoil": [POLAR.replace("0.300", "1e999")]}), 422,
     "rotor.airfoil.xfoil.0"),
    ("XFOIL Reynolds exponent of 5,000 digits", "/v1/airfoils/parse",
     {"xfoil": [POLAR.replace("e 6", "e " + "9" * 5000)]}, 422, "xfoil.0"),
    ("XFOIL lift of 1e5", BEMT, bemt_with({"xfoil": [POLAR.replace("0.5  0.01", "1e5  0.01")]}), 422,
     "rotor.airfoil.xfoil.0"),
    ("XFOIL polars whose angles do not meet", BEMT,
     bemt_with({"xfoil": [POLAR, POLAR.replace("0.300", "0.5").replace("  -5.0", "  20.0")
                          .replace("   0.0 ", "  30.0 ").replace("   5.0", "  40.0")]}), 422, "rotor.airfoil.xfoil"),
    ("JSON table angle of 190", BEMT,
     bemt_with({"table": {**TABLE, "lift": {**TABLE["lift"], "alpha": [-10.0, 190.0]}}}), 422,
     "rotor.airfoil.table.lift.alpha.1"),
    ("JSON table of 100 Mach numbers", BEMT,
     bemt_with({"table": {**TABLE, "drag": {"mach": [0.01 * k for k in range(100)], "alpha": [-10.0, 10.0],
                                            "values": [[0.01] * 100] * 2}}}), 422, "rotor.airfoil.table.drag.mach"),
    ("JSON table of negative moment 9", BEMT,
     bemt_with({"table": {**TABLE, "moment": {"mach": [0.0], "alpha": [-10.0, 10.0], "values": [[0.0], [-9.0]]}}}),
     422, "rotor.airfoil.table.moment"),
    # numbers: too large for a float, sub-physical
    ("5,000-digit integer in a table", BEMT, None, 422, "rotor.airfoil.table.lift.values.1.0"),
    ("5,000-digit integer in a query", f"/v1/axial/induced-velocity-curve?points={BIG_DIGITS}", None, 422, "points"),
    ("ct sweep item below 1e-12", B, with_(GOOD_BET, collective=..., ct=[0.005, 1e-13]), 422, "ct"),
]
#: Raw bodies of the cases above whose body is None (JSON that json.dumps cannot write).
RAW_BODIES = {
    "5,000-digit integer in a table": json.dumps(bemt_with({"table": TABLE})).replace("[1.0]]", f"[{BIG_DIGITS}]]"),
}


@pytest.mark.parametrize(
    ("name", "path", "body", "status", "field"), HARDENING_CASES, ids=[c[0] for c in HARDENING_CASES]
)
async def test_hardening_regressions(client, name, path, body, status, field):
    with anyio.fail_after(10):
        if path.startswith("/v1/axial/induced-velocity-curve"):
            response = await client.get(path)
        elif body is None:
            response = await client.post(path, content=RAW_BODIES[name], headers={"content-type": "application/json"})
        else:
            response = await client.post(path, json=body)
    assert_problem(response, status, field)
