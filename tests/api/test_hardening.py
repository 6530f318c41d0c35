"""Issue 12's input-side defects, one section per class, each with the issue's own example: unit strings, table
parsing per request, 500s from table files, tables checked like the linear model, and the smaller ones (echoed
input, integers too large for a float, sub-physical thrust coefficients). The bad-input suite holds more
adversarial members of each class.

Sources of the expected values: exact unit definitions (1 ft = 0.3048 m, 1 min = 60 s, 1 rpm = 2π/60 rad/s,
1 slug = 1 lbf s²/ft with 1 lbf = 4.4482216152605 N, 0 °C = 273.15 K); the issue's text for what each defect
answered; counts and lengths of the requests built here.
"""

import json
import math

import anyio
import pytest

from rotor_engine.airfoils import c81
from rotor_engine.airfoils.c81 import write_c81
from rotor_engine.airfoils.models import MAX_TABLE_ANGLES, AirfoilTable, TableAirfoil
from service import convert, units
from service.errors import MAX_DETAIL, MAX_ECHO, MAX_REASON, too_large_number
from service.schemas.airfoils import MAX_NAMED_AIRFOILS, SectionedAirfoilInput
from service.schemas.axial import BemtRequest
from tests.api.conftest import ROTOR, assert_problem

pytestmark = pytest.mark.anyio

M = "/v1/axial/momentum"
BEMT = "/v1/axial/bemt"
PARSE = "/v1/airfoils/parse"
FT, LBF = 0.3048, 4.4482216152605


def reasons(response) -> dict[str, str]:
    return {e["field"]: e["reason"] for e in response.json()["errors"]}


# --- 1. unit strings: a strict, bounded grammar before pint ----------------------------------------------------

@pytest.mark.parametrize("radius", ["1 m*3**3**15", "1 m*3**3**16"])
async def test_a_power_tower_is_refused_before_any_evaluation(client, radius):
    """The issue's stall: pint evaluated 3**3**15 (about 12 s; 3**3**16 about a minute) before refusing it."""
    with anyio.fail_after(2):  # a bound on the answer, not a speed measurement
        response = await client.post(M, json={"thrust": 71172, "radius": radius})
    assert_problem(response, 422, "radius")
    assert "is not a unit expression" in reasons(response)["radius"]


@pytest.mark.parametrize(("body", "field", "reason"), [
    ({"thrust": 71172, "radius": "1 km**300/m**299"}, "radius", "an exponent is an integer from -4 to 4"),  # was 500
    ({"thrust": 71172, "radius": "5 degC/K*m"}, "radius", "offset unit degC"),  # was 5 m
    ({"thrust": 71172, "radius": "1 Ym**4*Ym**4*Ym**4*Ym**4/m**4/m**4/m**4/m**3"}, "radius", "range of a float"),
    ({"thrust": 71172, "radius": "1 ym**4*ym**4*ym**4*ym**4/m**4/m**4/m**4/m**3"}, "radius", "range of a float"),
])
async def test_unit_strings_that_overflowed_or_meant_nonsense_are_422s(client, body, field, reason):
    response = await client.post(M, json=body)
    assert_problem(response, 422, field)
    assert reason in reasons(response)[field]


async def test_a_power_of_a_milli_degree_is_refused_not_zero(client):
    """``8 mdeg**300/deg**299`` was accepted as 0 deg."""
    body = {"rotor": ROTOR, "collective": "8 mdeg**300/deg**299"}
    assert_problem(await client.post("/v1/axial/blade-element", json=body), 422, "collective")


@pytest.mark.parametrize(("text", "unit", "expected"), [
    ("26.8 ft", "m", 26.8 * FT),
    ("500 ft/min", "m/s", 500 * FT / 60),
    ("-1500 ft/min", "m/s", -1500 * FT / 60),
    ("0.1 1/deg", "1/rad", 0.1 * 180 / math.pi),
    ("258 rpm", "rad/s", 258 * 2 * math.pi / 60),
    ("16000 lbf", "N", 16000 * LBF),
    ("0.0023769 slug/ft**3", "kg/m**3", 0.0023769 * LBF / FT / FT**3),
    ("1000 slug*ft**2", "kg*m**2", 1000 * LBF / FT * FT**2),
    ("11.8 ft^2", "m**2", 11.8 * FT**2),
    ("11.8 ft²", "m**2", 11.8 * FT**2),
    ("3 kg·m²/s⁻¹", "kg*m**2*s", 3.0),
    ("2 lbf ft", "N*m", 2 * LBF * FT),  # a blank multiplies, as pint reads it
    ("3 (ft/s)**2", "m**2/s**2", 3 * FT**2),
    ("4 lbf/(ft*s**-1)", "N*s/m", 4 * LBF / FT),
    ("10 delta_degC", "K", 10.0),
    ("7", "1/rad", 7.0),  # a bare number is dimensionless
])
def test_the_grammar_reads_what_clients_write(text, unit, expected):
    assert units.to_unit(text, unit) == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize(("text", "why"), [
    ("1 m**5", "an exponent is an integer from -4 to 4"),
    ("1 m**2**2", "one exponent per unit name"),
    ("1 (m**2/s)**2", "one exponent per unit name: the group's units have theirs"),
    ("1 ((m/s))", "parentheses nest"),
    ("1 (m/s", "a parenthesis is not closed"),
    ("1 m/s)", "unexpected ')'"),
    ("1 m**0.5", "unexpected '.'"),
    ("1 2 m", "a unit name expected: found '2'"),
    ("1 m*", "a unit name expected: the text ends"),
    ("1 m+s", "unexpected '+'"),
])
def test_the_grammar_refuses_in_one_pass(text, why):
    with pytest.raises(Exception, match="is not a unit expression") as info:
        units.to_unit(text, "m")
    assert why in str(info.value)


def test_refused_unit_texts_are_cached():
    units._input_units.cache_clear()
    units._input_scale.cache_clear()
    for unit in ("m", "m", "m", "N"):
        with pytest.raises(Exception, match="unknown unit 'kilofoo'"):
            units.to_unit(f"{len(unit)} kilofoo", unit)
    assert units._input_units.cache_info().misses == 1  # the registry is asked once; the refusal is reused


@pytest.mark.parametrize(("temperature", "kelvin"), [("15 degC", 288.15), ("288.15 K", 288.15), ("0 degC", 273.15)])
def test_offset_units_stand_alone_only_as_absolute_temperatures(temperature, kelvin):
    assert units.absolute_temperature(temperature) == pytest.approx(kelvin, rel=1e-15)
    for compound in ("5 degC/K*m", "15 degC**1", "15 degC*K/K"):
        with pytest.raises(Exception, match="stands alone"):
            units.absolute_temperature(compound)
    with pytest.raises(Exception, match="temperature difference needs delta_degC"):
        units.to_unit("10 degC", "K")


async def test_an_outside_air_temperature_in_a_compound_offset_unit_is_a_422(client):
    atmosphere = {"pressure_altitude": 0, "outside_air_temperature": "5 degC/K*m"}
    response = await client.post(M, json={"thrust": 1e4, "radius": 4, "atmosphere": atmosphere})
    assert_problem(response, 422, "atmosphere.outside_air_temperature")


# --- 2. tables: parsed once per request; the airfoils map is bounded --------------------------------------------

def sampled_c81(alphas=99, machs=9) -> str:
    """A fixed-width C81 text: C_l = 1.2 sin 2α, C_d = 0.01 + sin²α, C_m = 0 on uniform grids."""
    mach = tuple(round(0.1 * k, 3) for k in range(machs))
    alpha = tuple(round(-180 + 360 * k / (alphas - 1), 2) for k in range(alphas))
    rows = [math.radians(a) for a in alpha]

    def table(f, name):
        return AirfoilTable(mach, alpha, [[f(a)] * machs for a in rows], name)

    return write_c81(TableAirfoil("SAMPLED", table(lambda a: 1.2 * math.sin(2 * a), "lift"),
                                  table(lambda a: 0.01 + math.sin(a) ** 2, "drag"), table(lambda a: 0.0, "moment")))


def test_a_table_referenced_by_every_section_is_parsed_once(monkeypatch):
    """The issue's rotor: 20 sections each ``ref`` one C81 table, which was parsed 20 times per request. (At the
    conversion itself: a heavy request converts in a worker process, out of the monkeypatch's reach.)"""
    calls, parse = [], c81.parse_c81
    monkeypatch.setattr(c81, "parse_c81", lambda text, *a: calls.append(len(text)) or parse(text, *a))
    sections = [{"x": 0.05 * k, "airfoil": {"ref": "main"}} for k in range(20)]
    body = BemtRequest.model_validate({"rotor": {**ROTOR, "airfoil": {"sections": sections}}, "collective": 6.0,
                                       "airfoils": {"main": {"c81": sampled_c81()}, "tip": {"c81": sampled_c81(37)}}})
    blade = convert.airfoil(body.rotor.airfoil, body.airfoils)
    assert len(calls) == 1 and len(blade.sections) == 20
    assert len({id(airfoil) for _, airfoil in blade.sections}) == 1  # one engine table serves every section
    two = SectionedAirfoilInput.model_validate({"sections": [{"x": 0.0, "airfoil": {"ref": "main"}},
                                                             {"x": 1.0, "airfoil": {"ref": "tip"}}]})
    convert.airfoil(two, body.airfoils)
    assert len(calls) == 3  # a new conversion: one parse per referenced table


async def test_the_airfoils_map_is_bounded(client):
    names = {f"a{k}": {} for k in range(MAX_NAMED_AIRFOILS)}
    body = {"rotor": ROTOR, "collective": 6.0, "airfoils": names}
    assert (await client.post("/v1/axial/blade-element", json=body)).status_code == 200
    body["airfoils"] = {**names, "one too many": {}}
    response = await client.post("/v1/axial/blade-element", json=body)
    assert_problem(response, 422, "airfoils")
    assert f"at most {MAX_NAMED_AIRFOILS} items" in reasons(response)["airfoils"]


# --- 3. table files that answered 500; the analyses and the parser agree ---------------------------------------

def free_c81(alphas, drag=0.01, lift=0.01) -> str:
    """Free-format C81: C_l = lift·α and C_d = drag at Mach 0 on ``alphas`` [deg], C_m 0 at ±180°."""
    def rows(f):
        return "".join(f"{a!r} {f(a)!r}\n" for a in alphas)

    n = len(alphas)
    return (f"FREE 1 {n} 1 {n} 1 2\n0.0\n" + rows(lambda a: lift * a) + "0.0\n" + rows(lambda a: drag)
            + "0.0\n-180.0 0.0\n180.0 0.0\n")


def polar(rows: int, re: str = "1.000 e 6", cd: str = "0.01000") -> str:
    head = (" Calculated polar for: TEST\n Mach =   0.300     Re =     " + re + "     Ncrit =   9.000\n"
            "  alpha    CL        CD       CDp       CM\n ------- -------- --------- --------- --------\n")
    data = [f"{-20 + 40 * k / (rows - 1):.4f} {0.01 * (-20 + 40 * k / (rows - 1)):.4f} {cd} 0.001 0.0"
            for k in range(rows)]
    return head + "\n".join(data) + "\n"


async def both(client, airfoil: dict):
    """The answers of a BEMT analysis with ``airfoil`` and of the airfoil parser given the same text."""
    analysis = await client.post(BEMT, json={"rotor": {**ROTOR, "airfoil": airfoil}, "collective": 6.0})
    return analysis, await client.post(PARSE, json=airfoil)


UNREADABLE = [
    ("C81 header count of 5,000 digits", {"c81": "FREE 1" + "0" * 5000 + " 3 1 3 1 2\n"}, "c81",
     "line 1, column 6: header count 1 of 6: a table has at most 99 Mach numbers"),
    ("XFOIL Reynolds number overflow", {"xfoil": [polar(5, re="1.000 e 400")]}, "xfoil.0",
     "Reynolds number: inf is beyond the range of a float"),
    ("C81 angles of ±1e-300 deg", {"c81": free_c81([-1e-300, 1e-300])}, "c81", "at least 1e-06 deg apart"),
    ("free C81 of 500 angles", {"c81": free_c81([-180 + 360 * k / 499 for k in range(500)])}, "c81",
     "a table has at most 400 angles of attack, not 500"),
    ("XFOIL polar of 2,000 rows", {"xfoil": [polar(2000)]}, "xfoil.0", "a polar has at most 400 data lines"),
]


@pytest.mark.parametrize(("airfoil", "field", "reason"), [c[1:] for c in UNREADABLE], ids=[c[0] for c in UNREADABLE])
async def test_table_files_that_answered_500_are_422s_on_both_endpoints(client, airfoil, field, reason):
    analysis, parsed = await both(client, airfoil)
    assert_problem(analysis, 422, f"rotor.airfoil.{field}")
    assert_problem(parsed, 422, field)
    assert reason in reasons(analysis)[f"rotor.airfoil.{field}"] and reason in reasons(parsed)[field]


@pytest.mark.parametrize("airfoil", [{"c81": free_c81([-180 + 360 * k / 399 for k in range(400)])},
                                     {"xfoil": [polar(MAX_TABLE_ANGLES)]}], ids=["C81", "XFOIL"])
async def test_the_largest_tables_the_analyses_accept_the_parser_represents(client, airfoil):
    analysis, parsed = await both(client, airfoil)
    assert analysis.status_code == 200 and parsed.status_code == 200, parsed.text
    assert parsed.json()["grids"]["lift"]["alpha_points"] == MAX_TABLE_ANGLES
    again = await client.post(BEMT, json={"rotor": {**ROTOR, "airfoil": {"table": parsed.json()["table"]}},
                                          "collective": 6.0})
    assert again.status_code == 200 and again.json()["ct"] == analysis.json()["ct"]


# --- 4. tables checked like the linear model ------------------------------------------------------------------

NEGATIVE_DRAG = "must give C_d0 >= 0 at every angle"
TABLE = {"name": "T", "lift": {"mach": [0.0], "alpha": [-10.0, 10.0], "values": [[-1.0], [1.0]]},
         "drag": {"mach": [0.0], "alpha": [-10.0, 10.0], "values": [[0.01], [0.01]]}}


def table_with(part: str, row: int, value: float) -> dict:
    table = json.loads(json.dumps(TABLE))
    table[part]["values"][row][0] = value
    return {"table": table}


UNPHYSICAL = [
    ("C81 negative drag", {"c81": free_c81([-10.0, 0.0, 10.0], drag=-0.002)}, "c81",
     f"line 7, column 7: the drag table {NEGATIVE_DRAG} (C_d = -0.002)"),
    ("XFOIL negative drag", {"xfoil": [polar(5, cd="-0.0001")]}, "xfoil.0",
     f"line 5, column 18: the drag table {NEGATIVE_DRAG}"),
    ("JSON negative drag", table_with("drag", 1, -0.01), "table.drag",
     f"values[1][0]: the drag table {NEGATIVE_DRAG} (C_d = -0.01)"),
    ("C81 lift of 6", {"c81": free_c81([-10.0, 0.0, 10.0], lift=0.6)}, "c81",
     "line 3, column 7: |C_l| must be at most 5 (C_l = -6)"),
    ("JSON lift of 5.5", table_with("lift", 1, 5.5), "table.lift", "values[1][0]: |C_l| must be at most 5"),
]


@pytest.mark.parametrize(("airfoil", "field", "reason"), [c[1:] for c in UNPHYSICAL], ids=[c[0] for c in UNPHYSICAL])
async def test_tables_outside_the_physics_are_refused_naming_field_and_row(client, airfoil, field, reason):
    analysis = await client.post(BEMT, json={"rotor": {**ROTOR, "airfoil": airfoil}, "collective": 6.0})
    assert_problem(analysis, 422, f"rotor.airfoil.{field}")
    assert reason in reasons(analysis)[f"rotor.airfoil.{field}"]
    if "table" not in airfoil:  # the parser takes files only
        parsed = await client.post(PARSE, json=airfoil)
        assert_problem(parsed, 422, field)
        assert reason in reasons(parsed)[field]


async def test_the_linear_model_refuses_negative_drag_in_the_same_words(client):
    body = {"rotor": {**ROTOR, "airfoil": {"drag_coefficients": [-0.01, 0.0, 0.0]}}, "collective": 6.0}
    response = await client.post(BEMT, json=body)
    assert_problem(response, 422, "rotor.airfoil")
    assert reasons(response)["rotor.airfoil"] == f"drag polynomial {NEGATIVE_DRAG}"


# --- 5. smaller: echoed input, integers too large for a float, sub-physical C_T -----------------------------

async def test_a_422_does_not_echo_a_huge_unknown_key(client):
    """A 900 KB unknown key gave a 1.8 MB answer (the key as the field, and again in the detail)."""
    key = "k" * 900_000
    response = await client.post(M, content=json.dumps({"thrust": 1e4, "radius": 4, key: 1}),
                                 headers={"content-type": "application/json"})
    assert_problem(response, 422)
    field = response.json()["errors"][0]["field"]
    assert len(field) == MAX_ECHO and field.endswith("…") and key.startswith(field[:-1])
    assert len(response.content) < 4 * MAX_ECHO + 1000


async def test_a_reason_quoting_a_huge_token_is_clipped(client):
    text = "FREE 1 2 1 2 1 2\n0.0\n-10 " + "x" * 300_000 + "\n"
    response = await client.post(PARSE, json={"c81": text})
    assert_problem(response, 422, "c81")
    reason = reasons(response)["c81"]
    assert len(reason) == MAX_REASON and reason.startswith("line 3, column 5: ") and reason.endswith("xx…")
    assert len(response.content) < 2 * MAX_DETAIL


BIG = "1" + "0" * 5000  # beyond Python's 4,300-digit integer-string limit: pydantic's parser called it invalid JSON


@pytest.mark.parametrize(("raw", "field"), [
    (f'{{"thrust": {BIG}, "radius": 4}}', "thrust"),
    (f'{{"thrust": [1000, {BIG}.5], "radius": 4}}', "thrust.1"),
    (f'{{"thrust": 1000, "radius": 4, "induced_power_factor": {BIG}}}', "induced_power_factor"),
    (f'{{"rotor": {{"radius": 8, "blade_count": {BIG}, "chord": 0.5, "tip_speed": 200}}, "collective": 6}}',
     "rotor.blade_count"),
], ids=["quantity", "sweep item", "float", "integer in a block"])
async def test_an_integer_too_large_for_a_float_is_a_422_on_its_field(client, raw, field):
    path = M if "thrust" in raw else "/v1/axial/blade-element"
    response = await client.post(path, content=raw.encode(), headers={"content-type": "application/json"})
    assert_problem(response, 422, field)
    assert reasons(response)[field].startswith("number too large")


def test_too_large_number_finds_the_first_in_document_order():
    assert too_large_number(b'{"a": [1, {"b": 2}], "c": {"d": 1e999}, "e": 1e999}') == "c.d"
    assert too_large_number(b'{"a": 1}') is None
    assert too_large_number(b'{"a": ' + BIG.encode() + b", oops") is None  # invalid JSON stays a 400
    assert too_large_number(b"[" * 100_000) is None


async def test_truly_invalid_json_with_a_huge_number_stays_a_400(client):
    raw = f'{{"thrust": {BIG}, "radius": 4'.encode()
    assert_problem(await client.post(M, content=raw, headers={"content-type": "application/json"}), 400, "body")


@pytest.mark.parametrize("path", [BEMT, "/v1/axial/blade-element"])
async def test_sub_physical_thrust_coefficients_are_refused(client, path):
    """``ct: 5e-324`` answered an induced-power factor of 3.7e23 with ``converged: true``: the trim stops at its
    absolute resolution (C_T about 5e-20 whatever the target) and κ = C_Pi/(C_T λ_i) grows without bound."""
    for ct in (5e-324, 1e-13):
        response = await client.post(path, json={"rotor": ROTOR, "ct": ct})
        assert_problem(response, 422, "ct")
        assert "must be >= 1e-12" in reasons(response)["ct"]
    answer = await client.post(path, json={"rotor": ROTOR, "ct": 1e-12})
    assert answer.status_code == 200 and answer.json()["ct"] == pytest.approx(1e-12, rel=1e-6)
