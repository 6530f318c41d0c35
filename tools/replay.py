"""Replay harness (issue 11): the same requests against a baseline revision's app and the working tree's.

Behaviour is unchanged when every request answers with the same status, headers and body bytes (request ids
aside) and the OpenAPI document differs only in descriptions. The baseline is checked out once as a detached
``git worktree`` under the temporary directory (reused on later runs); each tree's ``service.main:create_app``
is imported in its own subprocess, with that tree first on ``sys.path``, and the corpus is sent to it in
process through httpx's ASGI transport. The corpus (about a thousand requests) is every OpenAPI and README
example, variations of them (``?units=us``, unit strings, sweeps, every enum and boolean option, each bounded
field at its limits and one step beyond, airfoil and atmosphere forms, descent states) and bad input (the test
suites' cases, raw bodies, 400/404/405/413/415). Operations that the baseline's committed OpenAPI document lacks
(new endpoints) are not replayed, and new operations and schemas in the document are listed, not counted.

Run with the project's virtual environment, from anywhere::

    .venv/bin/python tools/replay.py                    # baseline c2c12f0
    .venv/bin/python tools/replay.py --baseline HEAD~3 --only bemt --show 5
    .venv/bin/python tools/replay.py --baseline cd1124e --tolerance 1e-12 --absolute residual=1e-15

With ``--tolerance REL`` the comparison is numerical instead of byte for byte: answers whose JSON bodies differ
only in numbers pass when every number is within REL relative of the baseline's, |new − old| ≤ REL·max(|old|,
|new|), and the report lists each endpoint's fields with the count of differing values and the largest relative
and absolute difference. ``--absolute FIELD=ATOL`` judges a field (its last name, e.g. ``residual``, a quantity
that is rounding noise) by the absolute difference instead. Anything else that differs (a status, a header, a
string, a key, a non-JSON body) still fails.

Exit status: 0 when nothing differs (with ``--tolerance``: nothing beyond it), 1 when a response or a
non-description part of the OpenAPI document differs, 2 when the harness cannot run (no baseline commit, a tree
that does not import).
"""

from __future__ import annotations

import argparse
import asyncio
import base64
import copy
import json
import math
import os
import re
import subprocess
import sys
import tempfile
from collections import Counter
from collections.abc import Iterator
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_BASELINE = "c2c12f0"  # the commit before the reorganisation and the forward-flight work
CHILD_TIMEOUT = 900  # [s]
JSON_TYPE = {"content-type": "application/json"}
IGNORED_HEADERS = {"x-request-id", "content-length"}  # the id is random; the length follows the body
REQUEST_ID = re.compile(rb'"request_id":\s*"[^"\\]*"')
UNIT_EXAMPLE = re.compile(r"e\.g\. '([^']+)'")
#: Fields of which a request gives one at most: setting one drops the others of its group.
EXCLUSIVE = [
    {"collective", "thrust", "ct", "tip_chord"},
    {"climb_rate", "excess_power"},
    {"power", "cq"},
    {"induced_velocity", "thrust"},
    {"design_lift_coefficient", "design_angle_of_attack"},
    {"omega", "tip_speed"},
    {"density", "altitude", "pressure_altitude"},
    {"density", "temperature_offset", "outside_air_temperature"},
]


@dataclass
class Request:
    """One request of the corpus; ``content`` is the body as sent (JSON bodies are encoded once, here)."""

    label: str
    method: str
    path: str
    content: bytes | None = None
    headers: dict[str, str] = field(default_factory=dict)
    chunked: bool = False

    @classmethod
    def of(cls, label: str, method: str, path: str, body: Any = None) -> Request:
        content = None if body is None else json.dumps(body).encode()
        return cls(label, method, path, content, dict(JSON_TYPE) if body is not None else {})

    def key(self) -> tuple:
        return self.method, self.path, self.content, tuple(sorted(self.headers.items())), self.chunked


# --- the corpus --------------------------------------------------------------------------------------------------


def _resolve(spec: dict, node: dict) -> dict:
    while "$ref" in node:
        node = spec["components"]["schemas"][node["$ref"].rsplit("/", 1)[1]]
    return node


def _alternatives(spec: dict, node: dict) -> Iterator[dict]:
    """The schema and every anyOf/oneOf/allOf alternative within it, references resolved."""
    node = _resolve(spec, node)
    yield node
    for key in ("anyOf", "oneOf", "allOf"):
        for sub in node.get(key, []):
            yield from _alternatives(spec, sub)


def _properties(spec: dict, node: dict) -> dict[str, dict]:
    properties: dict[str, dict] = {}
    for alternative in _alternatives(spec, node):
        for name, schema in alternative.get("properties", {}).items():
            properties.setdefault(name, schema)
    return properties


def _body_schema(spec: dict, method: str, path: str) -> dict:
    return spec["paths"][path.split("?")[0]][method.lower()]["requestBody"]["content"]["application/json"]["schema"]


def _numeric(spec: dict, schema: dict) -> Iterator[dict]:
    """The numeric alternatives of a field's schema, a sweep's items included."""
    for alternative in _alternatives(spec, schema):
        if alternative.get("type") in ("number", "integer"):
            yield alternative
        elif alternative.get("type") == "array" and "items" in alternative:
            yield from _numeric(spec, alternative["items"])


def _edge_values(spec: dict, schema: dict) -> list[tuple[str, float | int]]:
    """Each bound of a numeric field: the last valid value and the first invalid one (one ulp, or 1, beyond)."""
    values = []
    for alternative in _numeric(spec, schema):
        integer = alternative["type"] == "integer"
        step = (lambda v, toward: v + (1 if toward > v else -1)) if integer else math.nextafter
        for key, outward in (("minimum", -math.inf), ("maximum", math.inf),
                             ("exclusiveMinimum", -math.inf), ("exclusiveMaximum", math.inf)):
            if key in alternative:
                bound = int(alternative[key]) if integer else float(alternative[key])
                inside, outside = ((bound, step(bound, outward)) if key in ("minimum", "maximum")
                                   else (step(bound, -outward), bound))
                values += [(f"{key} {bound}", inside), (f"beyond {key} {bound}", outside)]
    return list(dict.fromkeys(values))


def _with(body: dict, path: tuple[str, ...], value: Any) -> dict:
    """A copy of ``body`` with ``value`` at ``path``; the fields exclusive with it are dropped."""
    changed = copy.deepcopy(body)
    node = changed
    for key in path[:-1]:
        node = node[key]
    name = path[-1]
    if name not in node:
        for group in EXCLUSIVE:
            if name in group:
                for other in group - {name}:
                    node.pop(other, None)
    node[name] = value
    return changed


def _fields(spec: dict, schema: dict, body: dict, prefix: tuple[str, ...] = ()) -> Iterator[tuple[tuple, dict]]:
    """Every field of the schema at this level, and of each nested object the body gives."""
    for name, prop in _properties(spec, schema).items():
        yield prefix + (name,), prop
        if isinstance(body.get(name), dict):
            yield from _fields(spec, prop, body[name], prefix + (name,))


def field_variations(spec: dict, method: str, path: str, body: dict, label: str) -> Iterator[Request]:
    """Each field of an example at its documented unit-string example, each enum or boolean value, and each bound
    (valid and one step outside)."""
    for where, prop in _fields(spec, _body_schema(spec, method, path), body):
        name = ".".join(where)
        alternatives = list(_alternatives(spec, prop))
        hint = UNIT_EXAMPLE.search(prop.get("description", ""))
        if hint and any(a.get("type") == "string" for a in alternatives):
            yield Request.of(f"{label} {name}={hint.group(1)!r}", method, path, _with(body, where, hint.group(1)))
        options = [v for a in alternatives for v in a.get("enum", [])]
        options += [False, True] if any(a.get("type") == "boolean" for a in alternatives) else []
        for option in dict.fromkeys(options):
            yield Request.of(f"{label} {name}={option!r}", method, path, _with(body, where, option))
        for what, value in _edge_values(spec, prop):
            yield Request.of(f"{label} {name} {what}: {value!r}", method, path, _with(body, where, value))


def example_requests(spec: dict) -> list[tuple[str, str, Any, str]]:
    """(method, path, body, label) of the README's examples and of the OpenAPI document's."""
    from service.examples import EXAMPLES

    examples = [(m, p, b, f"README example {i}") for i, (m, p, b) in enumerate(EXAMPLES)]
    for path, item in spec["paths"].items():
        for method, operation in item.items():
            media = operation.get("requestBody", {}).get("content", {}).get("application/json", {})
            for name, example in media.get("examples", {}).items():
                examples.append((method.upper(), path, example["value"], f"OpenAPI {name}"))
    return examples


def _units_query(path: str, system: str) -> str:
    base, _, query = path.partition("?")
    kept = [part for part in query.split("&") if part and not part.startswith("units=")]
    return base + "?" + "&".join([*kept, f"units={system}"])


def example_variations(spec: dict) -> Iterator[Request]:
    seen_endpoints = set()
    for method, path, body, label in example_requests(spec):
        yield Request.of(label, method, path, body)
        if method != "POST":
            continue
        for system in ("us", "si"):
            yield Request.of(f"{label} ?units={system}", method, _units_query(path, system), body)
        if path.split("?")[0] not in seen_endpoints:  # one example per endpoint is varied field by field
            seen_endpoints.add(path.split("?")[0])
            yield from field_variations(spec, method, path.split("?")[0], body, label)


def _linspace(low: float, high: float, count: int) -> list[float]:
    return [low + (high - low) * i / (count - 1) for i in range(count)]


def hand_written_requests() -> Iterator[Request]:
    """Sweeps, model options in combination, descent states, airfoil and atmosphere forms."""
    from service.examples import C81_TEXT, ROTOR, UNTWISTED

    yield from descent_model_requests(ROTOR, UNTWISTED)
    yield from hover_and_climb_requests(ROTOR)
    yield from design_ground_and_descent_requests(ROTOR, UNTWISTED)
    yield from airfoil_requests(ROTOR, C81_TEXT)
    yield from atmosphere_requests()


def descent_model_requests(rotor: dict, untwisted: dict) -> Iterator[Request]:
    """Each induced-velocity model through every analysis that takes one, and the curve at several lengths."""
    descent = _linspace(-40.0, 20.0, 61)
    post = Request.of
    for model in ("johnson_quartic", "young", "johnson_cubic"):
        yield post(f"momentum climb-rate sweep {model}", "POST", "/v1/axial/momentum",
                   {"thrust": 71172, "radius": 8.18, "climb_rate": descent, "induced_velocity_model": model,
                    "omega": 26.0, "induced_power_factor": 1.15})
        yield post(f"bemt descent {model}", "POST", "/v1/axial/bemt",
                   {"rotor": rotor, "collective": 4.0, "climb_rate": [-25.0, -15.0, -8.0, -2.0],
                    "induced_velocity_model": model, "stations": 20})
        yield post(f"partial power {model}", "POST", "/v1/descent/partial-power",
                   {"rotor": rotor, "weight": 71172, "power": 150000, "induced_velocity_model": model})
        yield post(f"envelope {model}", "POST", "/v1/axial/envelope",
                   {"rotor": rotor, "weight": 71172, "induced_velocity_model": model})
        yield post(f"autorotation bemt {model}", "POST", "/v1/autorotation",
                   {"rotor": untwisted, "weight": 71172, "collective": [0.0, 2.0, 4.0], "method": "bemt",
                    "stations": 12, "induced_velocity_model": model})
        for points in (2, 3, 701, 10000):
            yield Request.of(f"curve {model} {points}", "GET",
                             f"/v1/axial/induced-velocity-curve?model={model}&points={points}")
    yield Request.of("curve defaults", "GET", "/v1/axial/induced-velocity-curve")


def hover_and_climb_requests(rotor: dict) -> Iterator[Request]:
    """Sweeps and options of momentum, uniform-inflow BET, BEMT and climb."""
    post = Request.of
    yield post("momentum thrust sweep", "POST", "/v1/axial/momentum",
               {"thrust": _linspace(1000, 1e5, 25), "radius": 5.0})
    yield post("momentum paired sweeps", "POST", "/v1/axial/momentum",
               {"thrust": [2e4, 4e4, 6e4], "radius": 6.0, "climb_rate": [-10, 0, 10]})
    for tip_loss in ("none", "betz"):
        yield post(f"BET collective sweep {tip_loss}", "POST", "/v1/axial/blade-element",
                   {"rotor": rotor, "collective": _linspace(1, 14, 27), "tip_loss": tip_loss})
        yield post(f"BET thrust sweep in climb {tip_loss}", "POST", "/v1/axial/blade-element",
                   {"rotor": rotor, "thrust": [40000, 71172, 90000], "climb_rate": [0, 5, 10], "tip_loss": tip_loss})
        yield post(f"BET ct sweep {tip_loss}", "POST", "/v1/axial/blade-element",
                   {"rotor": {**rotor, "root_cutout": 0.2, "taper_ratio": 0.6}, "ct": [0.002, 0.005, 0.008],
                    "tip_loss": tip_loss, "induced_power_factor": 1.15})
    yield post("BET large sweep", "POST", "/v1/axial/blade-element",
               {"rotor": rotor, "collective": _linspace(2, 12, 2000)})
    for spacing in ("uniform", "cosine"):
        for root_loss in (False, True):
            yield post(f"bemt sweep {spacing} root_loss={root_loss}", "POST", "/v1/axial/bemt",
                       {"rotor": rotor, "collective": [4.0, 8.0, 12.0], "climb_rate": 3.0, "stations": 30,
                        "station_spacing": spacing, "root_loss": root_loss, "tip_loss": "prandtl"})
    yield from single_point_bemt_requests(rotor)
    yield post("bemt trim to thrust", "POST", "/v1/axial/bemt", {"rotor": rotor, "thrust": [50000, 71172]})
    yield post("bemt trim to ct, no tip loss", "POST", "/v1/axial/bemt",
               {"rotor": rotor, "ct": 0.006, "tip_loss": "none", "stations": 500})
    yield post("bemt 300-point sweep without distribution", "POST", "/v1/axial/bemt",
               {"rotor": rotor, "collective": _linspace(2, 12, 300), "include_distribution": False})
    twist_table = {"x": [0.0, 0.5, 1.0], "values": [0.0, -0.1, -0.14], "unit": "rad"}
    chord_table = {"x": [0.1, 1.0], "values": [2.0, 1.5], "unit": "ft"}
    yield post("bemt span tables", "POST", "/v1/axial/bemt",
               {"rotor": {**rotor, "twist": twist_table, "chord": chord_table}, "collective": 8.0, "stations": 10})
    yield post("climb power curve", "POST", "/v1/axial/climb",
               {"weight": 71172, "radius": 8.18, "climb_rate": _linspace(0, 20, 11), "profile_power": 150000,
                "induced_power_factor": 1.15})
    yield post("climb with a rotor", "POST", "/v1/axial/climb",
               {"weight": 71172, "rotor": rotor, "climb_rate": [0, 5, 10]})
    yield post("climb from excess power with kappa", "POST", "/v1/axial/climb",
               {"weight": 71172, "radius": 8.18, "excess_power": [0, 50000, 1e6], "induced_power_factor": 1.15})


def single_point_bemt_requests(rotor: dict) -> Iterator[Request]:
    """Single BEMT points, the service's commonest request: collectives from 0° to 15° (stalled stations at the top),
    in hover and climb, on several grids and blades (the single-point path of rotor_engine/axial/bemt.py)."""
    rotors = {"": rotor, " tapered, cut out": {**rotor, "taper_ratio": 0.6, "root_cutout": 0.15},
              " two blades, untwisted": {**rotor, "blade_count": 2, "twist": 0.0}}
    for name, body in rotors.items():
        for collective in range(0, 16):
            for climb_rate in (0.0, 3.0, 12.0):
                yield Request.of(f"bemt point{name} {collective} deg, climb {climb_rate:g} m/s", "POST",
                                 "/v1/axial/bemt", {"rotor": body, "collective": float(collective),
                                                    "climb_rate": climb_rate})
    for stations, spacing in ((20, "uniform"), (50, "cosine"), (200, "uniform")):
        for collective in (3.0, 8.0, 12.0):
            yield Request.of(f"bemt point {stations} {spacing} stations {collective:g} deg", "POST", "/v1/axial/bemt",
                             {"rotor": rotor, "collective": collective, "climb_rate": 2.0, "stations": stations,
                              "station_spacing": spacing})


def design_ground_and_descent_requests(rotor: dict, untwisted: dict) -> Iterator[Request]:
    """Ground-effect models and inputs, design targets, partial power, autorotation and envelope sweeps."""
    post = Request.of
    for model in ("cheeseman_bennett", "hayden"):
        yield post(f"ground effect {model} heights", "POST", "/v1/ground-effect",
                   {"radius": 6.0, "height": _linspace(3.0, 30.0, 10), "model": model})
        yield post(f"ground effect {model} forward speed", "POST", "/v1/ground-effect",
                   {"radius": 6.0, "height": 6.0, "forward_speed": [0, 10, 40], "thrust": 50000, "model": model})
        yield post(f"ground effect {model} torque", "POST", "/v1/ground-effect",
                   {"radius": 5.0, "height": [5.0, 8.0], "ct": 0.006, "solidity": 0.08,
                    "profile_drag_coefficient": 0.01, "induced_velocity": 10.0, "forward_speed": 5.0,
                    "model": model})
    design = {"blade_count": 4, "radius": 8.18, "tip_speed": 213.0}
    for target in ({"thrust": 71172}, {"ct": 0.006}, {"tip_chord": 0.3}):
        yield post(f"design {target}", "POST", "/v1/design/optimum-hover-rotor", {**design, **target})
    yield post("design at a lift coefficient", "POST", "/v1/design/optimum-hover-rotor",
               {**design, "ct": 0.006, "design_lift_coefficient": 0.8, "stations": 5, "root_cutout": 0.2})
    yield post("design at an angle", "POST", "/v1/design/optimum-hover-rotor",
               {**design, "ct": 0.006, "design_angle_of_attack": "0.1 rad", "airfoil": rotor["airfoil"]})
    for power in (0, 50000, 400000, 2e6):
        yield post(f"partial power {power} W", "POST", "/v1/descent/partial-power",
                   {"rotor": rotor, "weight": 71172, "power": power})
    yield post("partial power from cq", "POST", "/v1/descent/partial-power",
               {"rotor": rotor, "weight": 71172, "cq": 0.0002})
    yield post("autorotation collective sweep", "POST", "/v1/autorotation",
               {"rotor": untwisted, "weight": 71172, "collective": _linspace(-2, 10, 13)})
    yield post("autorotation bemt without tip loss", "POST", "/v1/autorotation",
               {"rotor": rotor, "weight": 71172, "collective": 3.0, "method": "bemt", "tip_loss": "none",
                "stations": 8})
    yield post("envelope climb rates", "POST", "/v1/axial/envelope",
               {"rotor": rotor, "weight": 71172, "climb_rate": _linspace(-60, 30, 31)})


def _fixture(name: str) -> str:
    return (ROOT / "tests" / "engine" / "airfoils" / "fixtures" / name).read_text()


def airfoil_requests(rotor: dict, c81_text: str) -> Iterator[Request]:
    xfoil = [_fixture("naca0012_mach030.pol"), _fixture("naca0012_mach050.pol")]
    linear = rotor["airfoil"]
    table = {"name": "ramp", "lift": {"mach": [0.0, 0.8], "alpha": [-10, 0, 10], "values": [[-1, -1.2], [0, 0],
                                                                                            [1, 1.2]]},
             "drag": {"mach": [0.0], "alpha": [-10, 0, 10], "values": [[0.02], [0.008], [0.02]]}}
    airfoils = {
        "c81": {"c81": c81_text},
        "xfoil": {"xfoil": xfoil},
        "table": {"table": table},
        "ref": {"ref": "main"},
        "sections": {"sections": [{"x": 0.3, "airfoil": linear}, {"x": 0.9, "airfoil": {"c81": c81_text}}]},
        "compressible linear": {**linear, "prandtl_glauert": True, "max_lift_coefficient": 1.2,
                                "zero_lift_angle": -1.5},
    }
    for name, airfoil in airfoils.items():
        body = {"rotor": {**rotor, "airfoil": airfoil}, "airfoils": {"main": {"c81": c81_text}}}
        yield Request.of(f"bemt airfoil {name}", "POST", "/v1/axial/bemt", {**body, "collective": [4.0, 8.0],
                                                                            "stations": 16})
        yield Request.of(f"BET airfoil {name}", "POST", "/v1/axial/blade-element", {**body, "collective": 6.0})
    yield Request.of("autorotation bemt c81", "POST", "/v1/autorotation",
                     {"rotor": {**rotor, "twist": 0.0, "airfoil": {"c81": c81_text}}, "weight": 71172,
                      "collective": 2.0, "method": "bemt", "stations": 10})
    for name in ("free_format.c81", "mixed_9_10_19_mach.c81", "bad_alpha_order.c81", "bad_mach_order.c81"):
        yield Request.of(f"parse {name}", "POST", "/v1/airfoils/parse", {"c81": _fixture(name)})
    yield Request.of("parse xfoil", "POST", "/v1/airfoils/parse", {"xfoil": xfoil})
    yield Request.of("parse bad polar", "POST", "/v1/airfoils/parse", {"xfoil": [_fixture("bad_polar.pol")]})
    yield Request.of("parse nothing", "POST", "/v1/airfoils/parse", {})
    yield Request.of("parse both", "POST", "/v1/airfoils/parse", {"c81": c81_text, "xfoil": xfoil})
    yield Request.of("parse garbage", "POST", "/v1/airfoils/parse", {"c81": "not a table\n1 2 3\n"})


def atmosphere_requests() -> Iterator[Request]:
    atmospheres = [
        {"density": "0.0023769 slug/ft**3"},
        {"altitude": -5000}, {"altitude": 0}, {"altitude": 11000}, {"altitude": 20000}, {"altitude": 80000},
        {"altitude": "5000 ft", "temperature_offset": "10 delta_degC"}, {"temperature_offset": -30},
        {"pressure_altitude": "8000 ft", "outside_air_temperature": "15 degC"},
        {"pressure_altitude": 3000, "outside_air_temperature": 250},
        {"pressure_altitude": 3000},  # unpaired: 422
        {"density": 1.0, "pressure_altitude": 3000, "outside_air_temperature": 250},  # two ways: 422
        {"altitude": "3 kg"},  # wrong dimension: 422
        {},
    ]
    for atmosphere in atmospheres:
        for path, body in (("/v1/axial/momentum", {"thrust": 20000, "radius": 5.0}),
                           ("/v1/ground-effect", {"radius": 5.0, "height": 5.0, "thrust": 20000})):
            yield Request.of(f"atmosphere {atmosphere}", "POST", path, {**body, "atmosphere": atmosphere})
            yield Request.of(f"atmosphere {atmosphere} ?units=us", "POST", path + "?units=us",
                             {**body, "atmosphere": atmosphere})


def suite_bad_requests() -> Iterator[Request]:
    """The existing suites' malformed requests and the fuzzer's findings."""
    from tests.api import test_bad_input, test_fuzz, test_routing

    for name, path, body, *_ in test_bad_input.CASES + test_bad_input.REVIEW_CASES:
        if isinstance(body, str):
            yield Request(f"bad input: {name}", "POST", path, body.encode(), dict(JSON_TYPE))
        else:
            yield Request.of(f"bad input: {name}", "POST", path, {k: v for k, v in body.items() if v is not None})
    for number, (method, path, body) in enumerate(test_routing.MALFORMED):
        yield Request.of(f"routing malformed {number}", method, path, body)
    for number, (label, body) in enumerate(test_fuzz.FINDINGS):
        method, path = label.split(" ", 1)
        yield Request.of(f"fuzz finding {number}", method, path, body)


def raw_requests() -> Iterator[Request]:
    """Bodies that are not the JSON they claim to be, unknown paths and methods, oversize and chunked bodies."""
    momentum, bet = "/v1/axial/momentum", "/v1/axial/blade-element"
    raw = {
        "NaN": b'{"thrust": NaN, "radius": 4}', "Infinity": b'{"thrust": Infinity, "radius": 4}',
        "-Infinity": b'{"thrust": -Infinity, "radius": 4}', "overflow": b'{"thrust": 1e999, "radius": 4}',
        "truncated": b'{"thrust": 10', "deep nesting": b'{"thrust": ' + b"[" * 5000 + b"]" * 5000 + b"}",
        "brackets": b"[" * 5000, "single quotes": b"{'thrust': 1}", "empty": b"", "array": b"[1, 2]",
        "number": b"3", "null": b"null", "byte-order mark": b'\xef\xbb\xbf{"thrust": 1e4, "radius": 4}',
        "utf-16": '{"thrust": 1e4, "radius": 4}'.encode("utf-16"), "latin-1": '{"thrust": "1e4 é"}'.encode("latin-1"),
        "duplicate keys": b'{"thrust": 1e4, "thrust": 2e4, "radius": 4}',
    }
    for name, content in raw.items():
        yield Request(f"raw {name}", "POST", momentum, content, dict(JSON_TYPE))
    good = b'{"thrust": 1000, "radius": 1.0}'
    for content_type in ("application/x-www-form-urlencoded", "text/plain", "application/json; charset=utf-8",
                         "application/problem+json", "APPLICATION/JSON"):
        yield Request(f"content-type {content_type}", "POST", momentum, good, {"content-type": content_type})
    yield Request("no content-type", "POST", momentum, good)
    yield Request("2 MB body", "POST", momentum, b" " * 2_000_000, dict(JSON_TYPE))
    yield Request("chunked body", "POST", momentum, good, dict(JSON_TYPE), chunked=True)
    yield Request("chunked 2 MB body", "POST", momentum, b" " * 2_000_000, dict(JSON_TYPE), chunked=True)
    yield Request.of("sweep over the limit", "POST", momentum, {"thrust": [1000.0] * 10_001, "radius": 2.0})
    yield Request.of("unknown units system", "POST", bet + "?units=imperial", {"rotor": {}, "collective": 6})
    yield Request.of("repeated units", "POST", momentum + "?units=us&units=si", {"thrust": 1e4, "radius": 4})
    yield Request.of("unknown query parameter", "POST", momentum + "?colour=red", {"thrust": 1e4, "radius": 4})
    yield Request.of("curve points=abc", "GET", "/v1/axial/induced-velocity-curve?points=abc")
    yield Request.of("curve points=10001", "GET", "/v1/axial/induced-velocity-curve?points=10001")
    yield Request("a client's request id", "POST", momentum, b'{"thrust": -1, "radius": 4}',
                  {**JSON_TYPE, "x-request-id": "client-chosen-id"})
    for method, path in (("GET", "/v1/nowhere"), ("POST", "/v1/nowhere"), ("GET", "/"), ("POST", momentum + "/"),
                         ("GET", momentum), ("PUT", momentum), ("DELETE", bet), ("PATCH", "/v1/axial/bemt"),
                         ("OPTIONS", momentum), ("POST", "/livez"), ("GET", "/v1/ground-effect"),
                         ("POST", "/v1/axial/induced-velocity-curve"), ("GET", "/v1/autorotation")):
        yield Request(f"{method} {path}", method, path)


def operations_requests(spec: dict) -> Iterator[Request]:
    """Every documented operation bare (an empty JSON body for a POST), and the documentation pages."""
    for method, path in sorted(operations(spec)):
        if path != "/metrics":
            yield Request.of(f"{method} {path} bare", method, path, {} if method == "POST" else None)
    for path in ("/docs", "/redoc", "/docs/oauth2-redirect"):
        yield Request(f"GET {path}", "GET", path)


def operations(spec: dict) -> set[tuple[str, str]]:
    """(method, path) of every operation of an OpenAPI document."""
    return {(method.upper(), path) for path, item in spec["paths"].items() for method in item}


def this_tree_openapi() -> dict:
    """The OpenAPI document of this tree's app (which tests/api/test_openapi.py keeps equal to the committed one)."""
    if str(ROOT) not in sys.path:
        sys.path.insert(0, str(ROOT))
    from service.main import create_app

    return create_app().openapi()


def corpus(spec: dict) -> list[Request]:
    """The requests replayed, in order, duplicates removed; ``/metrics`` last (it counts the others). ``spec`` is
    this tree's OpenAPI document, whose examples and field schemas the variations come from."""
    requests = [*example_variations(spec), *hand_written_requests(), *suite_bad_requests(), *raw_requests(),
                *operations_requests(spec)]
    unique: dict[tuple, Request] = {}
    for request in requests:
        unique.setdefault(request.key(), request)
    return [*unique.values(), Request("GET /metrics", "GET", "/metrics")]


# --- one side: a tree's app answers the corpus (run in a subprocess) ---------------------------------------------


async def _answer_all(app, requests: list[dict]) -> list[dict]:
    import httpx

    async def chunks(data: bytes):
        for start in range(0, len(data), 65_536):
            yield data[start : start + 65_536]

    answers = []
    transport = httpx.ASGITransport(app=app, raise_app_exceptions=False)
    async with httpx.AsyncClient(transport=transport, base_url="http://testserver") as client:
        for request in requests:
            content = None if request["content"] is None else base64.b64decode(request["content"])
            if request["chunked"]:
                content = chunks(content)
            response = await client.request(request["method"], request["path"], content=content,
                                            headers=request["headers"])
            answers.append({"status": response.status_code, "headers": list(response.headers.multi_items()),
                            "body": base64.b64encode(response.content).decode()})
    return answers


def serve(tree: Path, requests_file: Path, out_file: Path) -> None:
    """Import ``tree``'s app, answer every request and write the answers and the OpenAPI document."""
    sys.path.insert(0, str(tree))
    import rotor_engine
    import service
    from service.main import create_app

    for package in (service, rotor_engine):
        if not Path(package.__file__).resolve().is_relative_to(tree.resolve()):
            raise SystemExit(f"imported {package.__file__}, not the one of {tree}")
    app = create_app()
    answers = asyncio.run(_answer_all(app, json.loads(requests_file.read_text())))
    out_file.write_text(json.dumps({"service": service.__file__, "openapi": app.openapi(), "answers": answers}))


# --- the two sides compared --------------------------------------------------------------------------------------


def _git(*args: str) -> str:
    return subprocess.run(["git", *args], cwd=ROOT, check=True, capture_output=True, text=True).stdout.strip()


def baseline_tree(revision: str) -> Path:
    """A detached worktree of ``revision`` under the temporary directory, made once and reused while clean."""
    try:
        sha = _git("rev-parse", "--verify", "--quiet", f"{revision}^{{commit}}")
    except subprocess.CalledProcessError:
        raise SystemExit(f"baseline {revision!r} is not a commit of this clone (a shallow clone?)") from None
    tree = Path(tempfile.gettempdir()) / f"rotor-replay-{sha[:12]}"
    if not tree.exists():
        _git("worktree", "add", "--detach", str(tree), sha)
    elif _git("-C", str(tree), "rev-parse", "HEAD") != sha or _git("-C", str(tree), "status", "--porcelain"):
        raise SystemExit(f"{tree} is not a clean checkout of {sha}: remove it, or pass --baseline-tree")
    return tree


def without_new_operations(requests: list[Request], spec: dict, baseline: Path) -> tuple[list[Request], Counter]:
    """The requests to compare, and a count of those left out: to operations of this tree's OpenAPI document
    ``spec`` that the baseline's committed document lacks (new endpoints, with nothing to compare against)."""
    document = baseline / "openapi" / "openapi.json"
    if not document.exists():
        return requests, Counter()
    added = operations(spec) - operations(json.loads(document.read_text()))
    operation = {id(r): (r.method, r.path.split("?")[0]) for r in requests}
    kept = [r for r in requests if operation[id(r)] not in added]
    return kept, Counter(" ".join(operation[id(r)]) for r in requests if operation[id(r)] in added)


def run_sides(trees: dict[str, Path], requests: list[Request], scratch: Path) -> dict[str, dict]:
    """Both sides at once, each in its own interpreter; their answers by side name."""
    requests_file = scratch / "requests.json"
    requests_file.write_text(json.dumps([{**asdict(r), "content": None if r.content is None else
                                          base64.b64encode(r.content).decode()} for r in requests]))
    env = {k: v for k, v in os.environ.items() if not k.startswith("ROTOR_") and k != "PYTHONPATH"}
    env.update(PYTHONDONTWRITEBYTECODE="1", PYTHONHASHSEED="0", ROTOR_LOG_LEVEL="WARNING")
    processes = {
        side: subprocess.Popen([sys.executable, str(Path(__file__).resolve()), "--serve", str(tree),
                                str(requests_file), str(scratch / f"{side}.json")],
                               cwd=tree, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        for side, tree in trees.items()
    }
    results = {}
    for side, process in processes.items():
        _, errors = process.communicate(timeout=CHILD_TIMEOUT)
        if process.returncode != 0:
            raise SystemExit(f"the {side} side ({trees[side]}) failed:\n{errors[-3000:]}")
        results[side] = json.loads((scratch / f"{side}.json").read_text())
    return results


def normalised(answer: dict) -> tuple[int, list, bytes]:
    """Status, headers and body with the request ids masked (and /metrics' timings dropped)."""
    headers = [(k, v) for k, v in answer["headers"] if k.lower() not in IGNORED_HEADERS]
    body = base64.b64decode(answer["body"])
    content_type = dict(headers).get("content-type", "")
    if "json" in content_type:
        body = REQUEST_ID.sub(b'"request_id":"*"', body)
    elif content_type.startswith("text/plain") and b"# TYPE" in body:  # Prometheus exposition
        body = b"\n".join(_metrics_line(line) for line in body.splitlines())
    return answer["status"], headers, body


def _metrics_line(line: bytes) -> bytes:
    """A sample line without its value, except request counts (latencies and creation times vary)."""
    if line.startswith(b"#") or b"_requests_total{" in line:
        return line
    return line.rsplit(b" ", 1)[0]


MISSING = "<absent>"


def json_differences(old: Any, new: Any, path: str = "$") -> Iterator[tuple[str, Any, Any]]:
    """(path, old, new) of each place where two JSON values differ, key order and float signs included."""
    if isinstance(old, dict) and isinstance(new, dict):
        for key in old.keys() | new.keys():
            yield from json_differences(old.get(key, MISSING), new.get(key, MISSING), f"{path}.{key}")
        if list(old) != list(new) and old.keys() == new.keys():
            yield f"{path} (key order)", list(old), list(new)
    elif isinstance(old, list) and isinstance(new, list) and len(old) == len(new):
        for index, (a, b) in enumerate(zip(old, new, strict=True)):
            yield from json_differences(a, b, f"{path}[{index}]")
    elif type(old) is not type(new) or repr(old) != repr(new):
        yield path, old, new


def _natural(difference: tuple[str, Any, Any]) -> str:
    """Sort key of a difference: its path with list indices in numeric order ([2] before [10])."""
    return re.sub(r"\d+", lambda digits: digits.group().zfill(9), difference[0])


def _short(value: Any, limit: int = 100) -> str:
    text = value if isinstance(value, str) else json.dumps(value, ensure_ascii=False)
    return text if len(text) <= limit else text[: limit - 1] + "…"


def _opening(body: bytes) -> str:
    return _short(body.decode("utf-8", "replace"))


def response_differences(old: dict, new: dict) -> list[str]:
    """Lines saying how two answers differ, the status first; empty when they are identical. A changed status
    shows the two bodies' openings, an unchanged one each differing JSON path."""
    (old_status, old_headers, old_body), (new_status, new_headers, new_body) = normalised(old), normalised(new)
    lines = [f"status {old_status} -> {new_status}"] if old_status != new_status else []
    old_type, new_type = dict(old_headers).get("content-type"), dict(new_headers).get("content-type")
    if old_type != new_type:
        lines.append(f"content-type {old_type} -> {new_type}")
    elif old_headers != new_headers:
        lines.append(f"headers {dict(old_headers)} -> {dict(new_headers)}")
    if old_body == new_body:
        return lines
    if old_status != new_status:
        return [*lines, f"body {_opening(old_body)} -> {_opening(new_body)}"]
    try:
        found = sorted(json_differences(json.loads(old_body), json.loads(new_body)), key=_natural)
    except ValueError:
        found = []
    if found:
        return lines + [f"{path}: {_short(a)} -> {_short(b)}" for path, a, b in found]
    at = next((i for i, (a, b) in enumerate(zip(old_body, new_body, strict=False)) if a != b),
              min(len(old_body), len(new_body)))
    window = slice(max(at - 40, 0), at + 60)
    return [*lines, f"body bytes differ at byte {at}: {old_body[window]!r} -> {new_body[window]!r}"]


def _is_number(value: Any) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool)


@dataclass
class FieldSpread:
    """How one field of one endpoint differs numerically over the replayed answers."""

    values: int = 0  # differing numbers
    requests: int = 0
    relative: float = 0.0  # largest |new − old| / max(|old|, |new|)
    absolute: float = 0.0  # largest |new − old|


def numeric_differences(old: dict, new: dict) -> tuple[list[tuple[str, float, float]], list[str]] | None:
    """For two answers of the same status and headers with JSON bodies: the differing numbers as (field, relative,
    absolute), the field being the JSON path without list indices, and the lines of every other difference; None
    when the answers are not both JSON of the same status and headers (judged byte for byte only)."""
    (old_status, old_headers, old_body), (new_status, new_headers, new_body) = normalised(old), normalised(new)
    if old_status != new_status or old_headers != new_headers or "json" not in dict(old_headers).get(
            "content-type", ""):
        return None
    try:
        found = list(json_differences(json.loads(old_body), json.loads(new_body)))
    except ValueError:
        return None
    numbers, others = [], []
    for path, a, b in found:
        if _is_number(a) and _is_number(b) and math.isfinite(a) and math.isfinite(b):
            absolute = abs(float(b) - float(a))
            relative = absolute / max(abs(float(a)), abs(float(b)))  # not both zero: they differ
            numbers.append((re.sub(r"\[\d+\]", "", path), relative, absolute))
        else:
            others.append(f"{path}: {_short(a)} -> {_short(b)}")
    return numbers, others


def tolerance_report(requests: list[Request], results: dict[str, dict], tolerance: float,
                     absolute: dict[str, float], show: int) -> int:
    """The numerical comparison of ``--tolerance``: per endpoint and field, the spread of the differing numbers."""
    old_answers, new_answers = results["baseline"]["answers"], results["working tree"]["answers"]
    spreads: dict[tuple[str, str], FieldSpread] = {}
    failing, numeric_only = [], 0
    for request, old, new in zip(requests, old_answers, new_answers, strict=True):
        lines = response_differences(old, new)
        if not lines:
            continue
        split = numeric_differences(old, new)
        if split is None or split[1]:
            failing.append((request, lines if split is None else split[1]))
            continue
        numeric_only += 1
        endpoint = f"{request.method} {request.path.split('?')[0]}"
        beyond = False
        for field_path in dict.fromkeys(path for path, _, _ in split[0]):
            spread = spreads.setdefault((endpoint, field_path), FieldSpread())
            spread.requests += 1
        for field_path, relative, difference in split[0]:
            spread = spreads[(endpoint, field_path)]
            spread.values += 1
            spread.relative, spread.absolute = max(spread.relative, relative), max(spread.absolute, difference)
            name = field_path.rsplit(".", 1)[-1]
            beyond |= difference > absolute[name] if name in absolute else relative > tolerance
        if beyond:
            failing.append((request, [f"numbers beyond the tolerance in {endpoint}"]))
    for request, lines in failing[:show]:
        print(f"\n--- {request.label}\n    {request.method} {request.path}")
        print("\n".join(f"    {line}" for line in lines[:12]))
    print(f"\nnumbers that differ, by endpoint and field (relative tolerance {tolerance:g}"
          + "".join(f", {name} absolute {atol:g}" for name, atol in absolute.items()) + "):")
    print(f"    {'requests':>8} {'values':>7} {'max relative':>13} {'max absolute':>13}  endpoint  field")
    for (endpoint, field_path), spread in sorted(spreads.items(), key=lambda item: -item[1].relative):
        print(f"    {spread.requests:8d} {spread.values:7d} {spread.relative:13.3e} {spread.absolute:13.3e}  "
              f"{endpoint}  {field_path}")
    descriptions, added, others = openapi_differences(results["baseline"]["openapi"],
                                                      results["working tree"]["openapi"])
    print(f"\nOpenAPI: {len(descriptions)} paths differ in descriptions, {len(others)} elsewhere; "
          f"{len(added)} operations or schemas are new")
    beyond = sum(lines[0].startswith("numbers beyond") for _, lines in failing)
    identical = len(requests) - numeric_only - (len(failing) - beyond)
    print(f"\n{len(requests)} requests: {identical} byte for byte identical, {numeric_only - beyond} differ in numbers "
          f"within the tolerance, {beyond} in numbers beyond it, {len(failing) - beyond} otherwise")
    return 1 if failing or others else 0


NEW_PARTS = re.compile(r"^\$\.(paths\.[^.]+(\.(get|post|put|patch|delete))?|components\.schemas\.[^.]+)$")


def openapi_differences(old: dict, new: dict) -> tuple[list[str], list[str], list[str]]:
    """The OpenAPI document's differing paths: (in descriptions, whole operations or schemas the baseline lacks,
    everything else)."""
    descriptions, added, others = [], [], []
    for path, a, b in sorted(json_differences(old, new), key=_natural):
        if a == MISSING and NEW_PARTS.match(path):
            added.append(path)
        else:
            line = f"{path}: {_short(a, 80)} -> {_short(b, 80)}"
            (descriptions if path.endswith(".description") else others).append(line)
    return descriptions, added, others


def _what(lines: list[str]) -> list[str]:
    """What a request's difference lines are about, for the tally: the status change, or each JSON path (list
    indices dropped: '$.distribution.x[3]' -> '$.distribution.x'), content type, headers or body."""
    if lines[0].startswith("status"):
        return [lines[0]]
    return [re.sub(r"\[\d+\]", "", line.split(":", 1)[0]) if line.startswith("$") else line.split(" ", 1)[0]
            for line in lines]


def report(requests: list[Request], results: dict[str, dict], show: int) -> int:
    old_answers, new_answers = results["baseline"]["answers"], results["working tree"]["answers"]
    differing = []
    for request, old, new in zip(requests, old_answers, new_answers, strict=True):
        lines = response_differences(old, new)
        if lines:
            differing.append((request, lines))
    for request, lines in differing[:show]:
        body = "" if request.content is None else " " + _short(request.content.decode("utf-8", "replace"), 200)
        print(f"\n--- {request.label}\n    {request.method} {request.path}{body}")
        print("\n".join(f"    {line}" for line in lines[:12]) + ("\n    …" if len(lines) > 12 else ""))
    if len(differing) > show:
        print(f"\n… and {len(differing) - show} more differing requests (--show N prints more)")
    if differing:
        where = Counter((r.method, r.path.split("?")[0], what) for r, lines in differing
                        for what in dict.fromkeys(_what(lines)))
        print("\ndiffering requests by endpoint and field:")
        for (method, path, what), count in where.most_common():
            print(f"    {count:5d}  {method} {path}  {what}")
    descriptions, added, others = openapi_differences(results["baseline"]["openapi"],
                                                      results["working tree"]["openapi"])
    print(f"\nOpenAPI: {len(descriptions)} paths differ in descriptions, {len(others)} elsewhere; "
          f"{len(added)} operations or schemas are new")
    for line in others + descriptions + [f"{path}: new" for path in added]:
        print(f"    {line}")
    statuses = Counter(answer["status"] for answer in old_answers)
    print("baseline statuses: " + ", ".join(f"{status}: {count}" for status, count in sorted(statuses.items())))
    print(f"\n{len(requests)} requests: {len(requests) - len(differing)} identical, {len(differing)} differ")
    return 1 if differing or others else 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--baseline", default=DEFAULT_BASELINE, help="baseline git revision (default %(default)s)")
    parser.add_argument("--baseline-tree", type=Path, help="an existing checkout to use as the baseline instead")
    parser.add_argument("--tree", type=Path, default=ROOT, help="the tree compared with it (default this one)")
    parser.add_argument("--only", help="replay only the requests whose label, method or path contains this text")
    parser.add_argument("--show", type=int, default=25, help="differing requests printed in full (default 25)")
    parser.add_argument("--list", action="store_true", help="print the corpus' labels and stop")
    parser.add_argument("--tolerance", type=float, help="compare JSON numbers to this relative tolerance")
    parser.add_argument("--absolute", action="append", default=[], metavar="FIELD=ATOL",
                        help="with --tolerance, judge this field by its absolute difference (repeatable)")
    parser.add_argument("--serve", nargs=3, metavar=("TREE", "REQUESTS", "OUT"), help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.serve:
        serve(*map(Path, args.serve))
        return 0
    spec = this_tree_openapi()
    requests = [r for r in corpus(spec) if args.only is None or args.only in f"{r.label} {r.method} {r.path}"]
    if args.list:
        print("\n".join(f"{r.label}\t{r.method} {r.path}" for r in requests))
        print(f"{len(requests)} requests")
        return 0
    try:
        trees = {"baseline": args.baseline_tree or baseline_tree(args.baseline), "working tree": args.tree}
        requests, left_out = without_new_operations(requests, spec, trees["baseline"])
        for operation, count in sorted(left_out.items()):
            print(f"not replayed: {count} requests to {operation}, which the baseline does not have")
        with tempfile.TemporaryDirectory(prefix="rotor-replay-") as scratch:
            results = run_sides(trees, requests, Path(scratch))
    except SystemExit as stop:
        print(stop, file=sys.stderr)
        return 2
    print(f"baseline: {results['baseline']['service']}\nworking tree: {results['working tree']['service']}")
    if args.tolerance is not None:
        absolute = {name: float(atol) for name, _, atol in (item.partition("=") for item in args.absolute)}
        return tolerance_report(requests, results, args.tolerance, absolute, args.show)
    return report(requests, results, args.show)


if __name__ == "__main__":
    sys.exit(main())
