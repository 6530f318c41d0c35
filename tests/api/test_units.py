"""Units at the boundary: strings with units in, US customary units out (?units=us).

Sources: exact conversion factors (1 ft = 0.3048 m, 1 lbf = 4.4482216152605 N, 1 slug/ft³ = 515.3788 kg/m³,
1 hp = 745.69987 W); the notes' sea-level minimum windmill-brake descent rate 2v_h = 29.0√(T/A) ft/s with T in
lbf and A in ft² (Eq. 2.5.50, printed to 3 digits).
"""

import math
import re
import typing

import pytest
from pydantic import BaseModel

from service.examples import EXAMPLES
from service.main import create_app
from service.units import SI_ONLY_BLOCKS, US_UNITS, express, factor, output_of, unit_label, us_unit
from tests.api.conftest import ROTOR, assert_problem

pytestmark = pytest.mark.anyio

US_MOMENTUM = {"thrust": "16000 lbf", "radius": "26.8 ft", "atmosphere": {"density": "0.0023769 slug/ft**3"}}


async def test_minimum_windmill_brake_descent_in_us_units(client):
    r = await client.post("/v1/axial/momentum", params={"units": "us"}, json=US_MOMENTUM)
    body = r.json()
    assert body["units"]["hover_induced_velocity"] == "ft/s"
    area = math.pi * 26.8**2
    assert 2 * body["hover_induced_velocity"] == pytest.approx(29.0 * math.sqrt(16000 / area), rel=2e-3)
    assert body["thrust"] == pytest.approx(16000, rel=1e-9)
    assert body["atmosphere"]["density"] == pytest.approx(0.0023769, rel=1e-9)


async def test_us_request_and_si_request_give_the_same_physics(client):
    si_body = {
        "rotor": {**ROTOR, "radius": 8.0, "chord": 0.6, "tip_speed": 200.0},
        "collective": 7.0,
        "climb_rate": 2.0,
        "atmosphere": {"density": 1.1},
    }
    us_body = {
        "rotor": {
            **ROTOR,
            "radius": f"{8.0 / 0.3048!r} ft",
            "chord": f"{0.6 / 0.3048!r} ft",
            "tip_speed": f"{200.0 / 0.3048!r} ft/s",
        },
        "collective": f"{math.radians(7.0)!r} rad",
        "climb_rate": f"{2.0 / 0.00508!r} ft/min",
        "atmosphere": {"density": f"{1.1 / 515.378818393196!r} slug/ft**3"},
    }
    si = (await client.post("/v1/axial/bemt", json=si_body)).json()
    us = (await client.post("/v1/axial/bemt", json=us_body)).json()
    for key in ("ct", "cq", "figure_of_merit", "thrust", "power"):
        assert us[key] == pytest.approx(si[key], rel=1e-9), key


async def test_us_output_conversions_and_units_map(client):
    si = (await client.post("/v1/axial/blade-element", json={"rotor": ROTOR, "collective": 6.0})).json()
    us = (await client.post("/v1/axial/blade-element?units=us", json={"rotor": ROTOR, "collective": 6.0})).json()
    assert si["units"]["thrust"] == "N" and us["units"]["thrust"] == "lbf"
    assert us["thrust"] == pytest.approx(si["thrust"] / 4.4482216152605, rel=1e-12)
    assert us["power"] == pytest.approx(si["power"] / 745.69987158227, rel=1e-9)
    assert us["torque"] == pytest.approx(si["torque"] / (4.4482216152605 * 0.3048), rel=1e-12)
    assert us["units"]["collective"] == "deg" and us["collective"] == si["collective"]
    assert us["ct"] == si["ct"]  # coefficients are unit-free


async def test_climb_rates_go_to_feet_per_minute(client):
    r = await client.post(
        "/v1/axial/climb?units=us", json={"weight": "16000 lbf", "radius": "26.8 ft", "climb_rate": ["1000 ft/min"]}
    )
    body = r.json()
    assert body["units"]["climb_rate"] == "ft/min"
    assert body["climb_rate"] == [pytest.approx(1000.0, rel=1e-12)]


async def test_pressure_altitude_and_outside_air_temperature(client):
    r = await client.post(
        "/v1/axial/momentum",
        json={
            "thrust": 1e4,
            "radius": 4.0,
            "atmosphere": {"pressure_altitude": "0 ft", "outside_air_temperature": "15 degC"},
        },
    )
    assert r.json()["atmosphere"]["density"] == pytest.approx(1.225, abs=1e-4)


@pytest.mark.parametrize(
    ("body", "field"),
    [
        ({"thrust": "3 kg", "radius": 4}, "thrust"),
        ({"thrust": 1e4, "radius": "3 s"}, "radius"),
        ({"thrust": 1e4, "radius": "3 furlongs of nothing"}, "radius"),
        ({"thrust": 1e4, "radius": "three metres"}, "radius"),
        (
            {"thrust": 1e4, "radius": 4, "atmosphere": {"altitude": 0, "temperature_offset": "10 degC"}},
            "atmosphere.temperature_offset",
        ),
        ({"thrust": ["1 N", "2 m"], "radius": 4}, "thrust"),
    ],
)
async def test_wrong_dimension_names_the_field(client, body, field):
    assert_problem(await client.post("/v1/axial/momentum", json=body), 422, field)


async def test_unknown_unit_system(client):
    assert_problem(
        await client.post("/v1/axial/momentum?units=imperial", json={"thrust": 1e4, "radius": 4}), 422, "units"
    )



#: Analyses whose units map comes from convert.finish (the airfoil parser's map describes the parsed table).
ANALYSES = [example for example in EXAMPLES if not example[1].startswith("/v1/airfoils")]


@pytest.mark.parametrize(("method", "path", "body"), ANALYSES, ids=[f"{m} {p}" for m, p, _ in ANALYSES])
async def test_units_map_names_every_dimensional_field_as_the_dump_walk_does(client, method, path, body):
    """The units map (SI: built from per-class plans) against express() walking the dumped answer."""
    answer = (await client.request(method, path, json=body)).json()
    system = "us" if "units=us" in path else "si"
    route = next(r for r in create_app().routes if getattr(r, "path", None) == path.split("?")[0])
    walked = express({k: v for k, v in answer.items() if k != "units"}, system, route.response_model)
    assert list(answer["units"].items()) == list(walked.items())  # the same paths, units and order


def _response_models():
    """Every analysis answer model class, and the models inside it, but for the SI-only blocks (the airfoil
    parser's answer describes the parsed table with a units map of its own)."""
    routes = [r for r in create_app().routes if getattr(r, "response_model", None)]
    seen, todo = set(), [r.response_model for r in routes if not r.path.startswith("/v1/airfoils")]
    while todo:
        model = todo.pop()
        if model in seen:
            continue
        seen.add(model)
        todo += [m for k, f in model.model_fields.items() if k not in SI_ONLY_BLOCKS for m in _models_in(f.annotation)]
    return sorted(seen, key=lambda m: m.__name__)


def _models_in(annotation):
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return [annotation]
    return [m for a in typing.get_args(annotation) for m in _models_in(a)]


@pytest.mark.parametrize("model", _response_models(), ids=lambda m: m.__name__)
def test_every_dimensional_answer_field_declares_its_unit_once(model):
    """A description that names a unit in brackets (other than [-]) belongs to a field with an Output declaration,
    and that declaration's unit is the one the description shows (the description is made from it)."""
    for name, field in model.model_fields.items():
        if name in {"rotor", "units", "models", "warnings"}:
            continue
        spec = output_of(field)
        shown = re.findall(r"\[([^\]\-][^\]]*)\]", field.description or "")
        units = [s for s in shown if s in {unit_label(u) for u in US_UNITS} | {"deg", "K"}]
        if spec is None:
            assert not units, f"{model.__name__}.{name} names {units} but declares no Output unit"
        else:
            assert f"[{unit_label(spec.unit)}]" in field.description
            assert factor(spec.unit, us_unit(spec)) > 0  # pint knows both units and they share a dimension
