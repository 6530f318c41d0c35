"""Errors an engineer can act on, and inputs that are never silent (issue 17).

Expected values: the unit hints and field names are the API's own (``lbf``, ``blade_count``, ``omega``); the
density-and-temperature state is checked against the ISA sea-level answer of the same service (ρ, a and the C_T
of a Mach-dependent C81 table must equal those of ``{"altitude": 0}``); the twist table of 1,001 points is the
linear twist it samples, so the answer equals the numeric twist's.
"""

from pathlib import Path

import pytest

from rotor_engine.airfoils import NO_SPEED_OF_SOUND, airfoil_note, mach_warning
from rotor_engine.airfoils.c81 import parse_c81
from service.schemas.common import RotorSpec
from tests.api.conftest import assert_problem

pytestmark = pytest.mark.anyio

ROTOR = {"radius": 8.0, "blade_count": 4, "chord": 0.6, "twist": -8.0, "tip_speed": 200.0}
MIXED_C81 = (Path(__file__).parents[1] / "engine" / "airfoils" / "fixtures" / "mixed_9_10_19_mach.c81").read_text()


def reasons(response) -> dict[str, str]:
    return {e["field"]: e["reason"] for e in response.json()["errors"]}


async def bemt(client, **body):
    return await client.post("/v1/axial/bemt", json={"rotor": ROTOR, "collective": 6.0, **body})


@pytest.mark.parametrize("text, hint", [("16000 lb", "lbf"), ("16000 lbs", "lbf"), ("16000 pounds", "lbf"),
                                        ("16000 LBS", "lbf")])
async def test_a_mass_unit_for_a_force_suggests_lbf(client, text, hint):
    response = await client.post("/v1/axial/momentum", json={"thrust": text, "radius": 8.0})
    assert_problem(response, 422, "thrust")
    assert reasons(response)["thrust"].endswith(f"did you mean '{hint}'?")


@pytest.mark.parametrize("field, text, hint", [("tip_speed", "700 fpm", "ft/min"), ("omega", "258 RPM", "rpm")])
async def test_common_slips_in_unit_names_are_hinted(client, field, text, hint):
    rotor = {key: value for key, value in ROTOR.items() if key != "tip_speed"} | {field: text}
    response = await client.post("/v1/axial/bemt", json={"rotor": rotor, "collective": 6.0})
    assert reasons(response)[f"rotor.{field}"].endswith(f"did you mean '{hint}'?")


async def test_no_hint_when_no_slip_fits(client):
    response = await bemt(client, atmosphere={"altitude": "5000 lb"})
    assert "did you mean" not in reasons(response)["atmosphere.altitude"]


async def test_range_errors_say_the_unit_of_a_bare_number(client):
    response = await bemt(client, atmosphere={"pressure_altitude": 0, "outside_air_temperature": 35})
    assert reasons(response)["atmosphere.outside_air_temperature"] == "Input should be greater than 100 K"
    response = await client.post("/v1/axial/momentum", json={"thrust": [1000, 0.001], "radius": 8.0})
    assert reasons(response)["thrust"] == "item 1 must be >= 0.01 N"
    response = await bemt(client, rotor={**ROTOR, "radius": 0.001})
    assert reasons(response)["rotor.radius"] == "Input should be greater than or equal to 0.01 m"


async def test_unknown_fields_get_close_matches(client):
    response = await bemt(client, rotor={**ROTOR, "blades": 4})
    assert reasons(response)["rotor.blades"] == "Extra inputs are not permitted; did you mean 'blade_count'?"
    response = await bemt(client, colective=6.0)
    assert "did you mean 'collective'" in reasons(response)["colective"]
    response = await bemt(client, atmosphere={"densty": 1.0})
    assert "did you mean 'density'" in reasons(response)["atmosphere.densty"]


async def test_rpm_suggests_omega_with_the_value_in_rpm(client):
    rotor = {key: value for key, value in ROTOR.items() if key != "tip_speed"} | {"rpm": 258}
    response = await bemt(client, rotor=rotor)
    assert reasons(response)["rotor.rpm"].endswith("did you mean 'omega': \"258 rpm\"?")


async def test_a_name_far_from_every_field_gets_no_suggestion(client):
    response = await bemt(client, zzz=1)
    assert reasons(response)["zzz"] == "Extra inputs are not permitted"


async def test_span_tables_of_1001_points_are_accepted(client):
    x = [k / 1000 for k in range(1001)]
    table = await bemt(client, rotor={**ROTOR, "twist": {"x": x, "values": [-8.0 * v for v in x]}})
    numeric = await bemt(client)
    assert table.status_code == 200, table.text
    assert table.json()["ct"] == pytest.approx(numeric.json()["ct"], rel=1e-6)


async def test_density_with_temperature_gives_the_speed_of_sound_and_mach_dependent_tables(client):
    isa = (await bemt(client, atmosphere={"altitude": 0}, rotor={**ROTOR, "airfoil": {"c81": MIXED_C81}})).json()
    sea_level = isa["atmosphere"]
    for state in ({"temperature": sea_level["temperature"]}, {"speed_of_sound": sea_level["speed_of_sound"]}):
        answer = await bemt(client, atmosphere={"density": sea_level["density"], **state},
                            rotor={**ROTOR, "airfoil": {"c81": MIXED_C81}})
        assert answer.status_code == 200, answer.text
        assert answer.json()["atmosphere"]["speed_of_sound"] == pytest.approx(sea_level["speed_of_sound"], rel=1e-9)
        assert answer.json()["ct"] == pytest.approx(isa["ct"], rel=1e-9)
    density_only = await bemt(client, atmosphere={"density": sea_level["density"]},
                              rotor={**ROTOR, "airfoil": {"c81": MIXED_C81}})
    assert density_only.json()["ct"] != pytest.approx(isa["ct"], rel=1e-6)  # read at the table's lowest Mach


async def test_temperature_goes_with_density_only(client):
    assert_problem(await bemt(client, atmosphere={"altitude": 0, "temperature": 288.15}), 422, "atmosphere")
    response = await bemt(client, atmosphere={"density": 1.2, "temperature": 288.15, "speed_of_sound": 340})
    assert_problem(response, 422, "atmosphere")


async def test_models_name_the_airfoil_source(client):
    table = (await bemt(client, rotor={**ROTOR, "airfoil": {"c81": MIXED_C81}})).json()
    assert table["models"]["airfoil"].startswith("C81 table 'MIXED GRID TEST'")
    linear = (await bemt(client)).json()
    assert linear["models"]["airfoil"].startswith("linear model: C_l = a (alpha - alpha_0), a = 5.73 /rad")


def test_airfoil_notes_and_the_mach_warning():
    table = parse_c81(MIXED_C81)
    assert "Mach 0 to 0.8" in airfoil_note(table)
    assert mach_warning(table, None) == NO_SPEED_OF_SOUND
    assert mach_warning(table, 340.0) is None
    linear = RotorSpec.model_validate(ROTOR)
    assert mach_warning(linear.airfoil, None) is None  # no Prandtl-Glauert: nothing depends on the Mach number


def test_ignored_rotor_inputs_are_named():
    spec = RotorSpec.model_validate({**ROTOR, "lock_number": 8.0, "hinge_offset": 0.05})
    assert spec.ignored_inputs() == [
        "rotor.lock_number is ignored: it is used by the forward-flight and dynamics analyses only",
        "rotor.hinge_offset is ignored: it is used by the forward-flight and dynamics analyses only",
    ]
    assert spec.ignored_inputs(speed=False)[-1] == (
        "rotor.tip_speed is ignored: autorotation finds the rotor speed from the weight")
    assert RotorSpec.model_validate(ROTOR).ignored_inputs() == []
