"""Formats and the query string (service/formats.py, service/tables.py): CSV tables checked against the JSON
answer of the same request, content negotiation (406), unknown query parameters (422), gzip."""

from __future__ import annotations

import csv
import gzip
import io
import json

import pytest

from service.examples import FORWARD_ROTOR, HELICOPTER, ROTOR
from service.formats import CSV, JSON, PNG, SVG, negotiate
from service.openapi_export import OPENAPI_PATH

from .conftest import assert_problem

pytestmark = pytest.mark.anyio
BEMT_SWEEP = {"rotor": ROTOR, "collective": [4.0, 6.0, 8.0], "stations": 5}
CSV_ACCEPT = {"accept": "text/csv"}


def read_csv(text: str) -> list[dict[str, str]]:
    return list(csv.DictReader(io.StringIO(text)))


async def both(client, path: str, body: dict | None = None, params: dict | None = None):
    """The JSON answer and the CSV rows of the same request (``table``, a CSV parameter, for the CSV only)."""
    params = params or {}
    plain = {key: value for key, value in params.items() if key != "table"}
    answer = await client.request("POST" if body else "GET", path, json=body, params=plain)
    table = await client.request("POST" if body else "GET", path, json=body, params=params, headers=CSV_ACCEPT)
    assert answer.status_code == table.status_code == 200, table.text
    assert table.headers["content-type"] == "text/csv; charset=utf-8; header=present"
    return answer.json(), read_csv(table.text)


def number(cell: str) -> float | None:
    return None if cell == "" else float(cell)


# --- CSV ------------------------------------------------------------------------------------------------------------


async def test_csv_has_one_row_per_point_equal_to_the_json_answer(client):
    answer, rows = await both(client, "/v1/axial/bemt", BEMT_SWEEP)
    assert len(rows) == 3
    for index, row in enumerate(rows):
        assert number(row["collective [deg]"]) == answer["collective"][index]
        assert number(row["thrust [N]"]) == answer["thrust"][index]
        assert number(row["power [W]"]) == answer["power"][index]
        assert number(row["ct"]) == answer["ct"][index]
        assert row["flight_state"] == answer["flight_state"][index]
        assert row["converged"] == "true"
    # values that hold for every point stay in the JSON, and so do the metadata and the distribution
    assert not any(name.startswith(("solidity", "atmosphere", "distribution", "units", "models", "warnings"))
                   for name in rows[0])


async def test_csv_header_units_follow_the_unit_system(client):
    answer, rows = await both(client, "/v1/axial/bemt", BEMT_SWEEP, params={"units": "us"})
    assert answer["units"]["thrust"] == "lbf"
    assert number(rows[0]["thrust [lbf]"]) == answer["thrust"][0]
    assert number(rows[0]["climb_rate [ft/min]"]) == answer["climb_rate"][0]


async def test_a_single_point_is_one_row_with_the_sweeps_columns(client):
    single, rows = await both(client, "/v1/axial/bemt", {**BEMT_SWEEP, "collective": 6.0})
    _, sweep_rows = await both(client, "/v1/axial/bemt", BEMT_SWEEP)
    assert len(rows) == 1
    assert list(rows[0]) == list(sweep_rows[0])
    assert number(rows[0]["thrust [N]"]) == single["thrust"]


async def test_distribution_table_has_one_row_per_station_and_point(client):
    answer, rows = await both(client, "/v1/axial/bemt", BEMT_SWEEP, params={"table": "distribution"})
    distribution = answer["distribution"]
    assert len(rows) == 3 * 5
    for row in rows:
        point, station = int(row["point"]), distribution["x"][0].index(float(row["x"]))
        assert number(row["dct_dx"]) == distribution["dct_dx"][point][station]
        assert number(row["angle_of_attack [deg]"]) == distribution["angle_of_attack"][point][station]


async def test_nested_blocks_are_dotted_columns(client):
    body = {"rotor": FORWARD_ROTOR, "advance_ratio": [0.1, 0.2], "collective": 8.0,
            "theta_1s": -3.0, "theta_1c": 0.5, "shaft_angle": 2.0}
    answer, rows = await both(client, "/v1/forward/rotor", body)
    assert number(rows[1]["planes.tip_path.angle [deg]"]) == answer["planes"]["tip_path"]["angle"][1]
    assert number(rows[0]["beta_1s [deg]"]) == answer["beta_1s"][0]


async def test_an_answer_without_per_point_fields_is_one_row_of_all_its_values(client):
    answer, rows = await both(client, "/v1/forward/performance", {"helicopter": HELICOPTER})
    assert len(rows) == 1
    assert number(rows[0]["best_range_speed [m/s]"]) == answer["best_range_speed"]
    assert number(rows[0]["atmosphere.density [kg/m**3]"]) == answer["atmosphere"]["density"]


async def test_a_curve_has_one_row_per_curve_point(client):
    answer, rows = await both(client, "/v1/axial/induced-velocity-curve", params={"points": 9})
    assert [number(row["climb_ratio"]) for row in rows] == answer["climb_ratio"]
    assert [row["flight_state"] for row in rows] == answer["flight_state"]


async def test_a_point_outside_validity_is_an_empty_row_with_its_error(client):
    body = {"helicopter": HELICOPTER, "speed": [0, 20], "climb_rate": [-5, -5]}
    answer, rows = await both(client, "/v1/forward/power", body)
    assert answer["valid"] == [False, True]
    assert rows[0]["valid"] == "false" and rows[0]["required_power [W]"] == ""
    assert rows[0]["error"] == f"{answer['errors'][0]['field']}: {answer['errors'][0]['reason']}"
    assert number(rows[1]["required_power [W]"]) == answer["required_power"][1]


async def test_errors_stay_problem_json_when_csv_is_asked(client):
    response = await client.post("/v1/axial/bemt", json={**BEMT_SWEEP, "stations": 0}, headers=CSV_ACCEPT)
    assert_problem(response, 422, "stations")


async def test_a_null_table_is_a_422_naming_it(client):
    body = {**BEMT_SWEEP, "include_distribution": False}
    response = await client.post("/v1/axial/bemt", json=body, params={"table": "distribution"}, headers=CSV_ACCEPT)
    assert_problem(response, 422, "table")


@pytest.mark.parametrize(
    ("params", "accept", "reason"),
    [
        ({"table": "distribution"}, JSON, "Accept: text/csv"),
        ({"table": "maps"}, CSV, "one of: distribution"),
    ],
)
async def test_table_needs_csv_and_a_table_of_the_endpoint(client, params, accept, reason):
    response = await client.post("/v1/axial/bemt", json=BEMT_SWEEP, params=params, headers={"accept": accept})
    body = assert_problem(response, 422, "table")
    assert reason in body["errors"][0]["reason"]


# --- negotiation ----------------------------------------------------------------------------------------------------

OFFERED = (JSON, CSV, SVG, PNG)


@pytest.mark.parametrize(
    ("accept", "chosen"),
    [
        (b"*/*", JSON),
        (b"", JSON),
        (b"text/csv", CSV),
        (b"text/*", CSV),
        (b"image/*", SVG),
        (b"image/png", PNG),
        (b"text/csv;q=0.5, application/json", JSON),
        (b"application/json;q=0.2, text/csv", CSV),
        (b"*/*;q=0.1, image/png", PNG),
        (b"text/html,application/xhtml+xml,application/xml;q=0.9,*/*;q=0.8", JSON),  # a browser
        (b"TEXT/CSV; charset=utf-8", CSV),
        (b"application/xml", None),
        (b"text/csv;q=0", None),
    ],
)
def test_negotiation_follows_q_values_and_specificity(accept, chosen):
    assert negotiate(accept, OFFERED) == chosen


async def test_an_accept_the_endpoint_cannot_produce_is_a_406_listing_its_formats(client):
    response = await client.post("/v1/axial/bemt", json=BEMT_SWEEP, headers={"accept": "application/xml"})
    body = assert_problem(response, 406, "Accept")
    for media_type in OFFERED:
        assert media_type in body["detail"]


@pytest.mark.parametrize(("method", "path", "accept"), [
    ("GET", "/livez", CSV),  # JSON only
    ("POST", "/v1/airfoils/parse", CSV),  # a document, not points
    ("POST", "/v1/axial/blade-element", SVG),  # no picture
])
async def test_406_where_the_format_is_not_offered(client, method, path, accept):
    response = await client.request(method, path, json={} if method == "POST" else None, headers={"accept": accept})
    assert_problem(response, 406)


async def test_non_json_routes_pass_through(client):
    response = await client.get("/metrics", headers={"accept": "text/plain"})
    assert response.status_code == 200


# --- query parameters -----------------------------------------------------------------------------------------------


async def test_an_unknown_query_parameter_is_a_422_with_a_hint(client):
    response = await client.post("/v1/axial/bemt", json=BEMT_SWEEP, params={"unit": "us"})
    body = assert_problem(response, 422, "unit")
    assert "did you mean `units`?" in body["errors"][0]["reason"]


async def test_unknown_query_parameters_are_refused_where_there_are_none(client):
    body = assert_problem(await client.get("/livez", params={"verbose": "1"}), 422, "verbose")
    assert "takes none" in body["errors"][0]["reason"]


async def test_known_query_parameters_pass(client):
    response = await client.get("/v1/axial/induced-velocity-curve", params={"model": "young", "points": 5})
    assert response.status_code == 200


def test_known_query_parameters_are_those_of_the_openapi_document(app):
    from service.formats import endpoints

    spec = json.loads(OPENAPI_PATH.read_text(encoding="utf-8"))
    for (method, path), endpoint in endpoints(app.routes).items():
        operation = spec["paths"][path][method.lower()]
        documented = {p["name"] for p in operation.get("parameters", []) if p["in"] == "query"}
        assert endpoint.query == documented, (method, path)
        assert set(endpoint.media_types) == set(operation["responses"]["200"]["content"]), (method, path)
        assert "406" in operation["responses"]


# --- gzip -----------------------------------------------------------------------------------------------------------


async def test_a_large_answer_is_gzipped_and_decodes_to_the_same_json(client):
    body = {"rotor": ROTOR, "collective": [4.0 + 0.01 * i for i in range(400)]}
    packed = await client.post("/v1/axial/blade-element", json=body, headers={"accept-encoding": "gzip"})
    plain = await client.post("/v1/axial/blade-element", json=body, headers={"accept-encoding": "identity"})
    assert packed.headers["content-encoding"] == "gzip"
    assert "content-encoding" not in plain.headers
    assert int(packed.headers["content-length"]) < len(plain.content) / 2
    assert json.loads(gzip.decompress(await _raw(client, body))) == plain.json()


async def _raw(client, body: dict) -> bytes:
    """The compressed bytes as sent (httpx would decode them)."""
    async with client.stream("POST", "/v1/axial/blade-element", json=body,
                             headers={"accept-encoding": "gzip"}) as response:
        return b"".join([chunk async for chunk in response.aiter_raw()])


async def test_a_large_csv_is_gzipped_too(client):
    body = {"rotor": ROTOR, "collective": [4.0 + 0.01 * i for i in range(400)]}
    response = await client.post("/v1/axial/blade-element", json=body,
                                 headers={"accept": "text/csv", "accept-encoding": "gzip"})
    assert response.headers["content-encoding"] == "gzip"
    assert len(read_csv(response.text)) == 400


async def test_a_small_answer_is_not_gzipped(client):
    response = await client.post("/v1/axial/blade-element", json={"rotor": ROTOR, "collective": 8.0},
                                 headers={"accept-encoding": "gzip"})
    assert response.status_code == 200
    assert "content-encoding" not in response.headers
