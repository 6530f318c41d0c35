"""Airfoil data at the API: C81 text, XFOIL polars, inline tables, named references and spanwise sections.

Sources: a C81 table written from the linear model C_l = aα, C_d = δ0 + δ1α + δ2α² must give the linear model's
BEMT to interpolation accuracy (bilinear interpolation of a linear function is exact between grid points; the
drag parabola is sampled every 1°, an error below 0.1 %); Prandtl–Glauert C_l = aα/√(1 − M²) raises thrust at a
fixed collective as the tip Mach rises.
"""

import math
from pathlib import Path

import numpy as np
import pytest

from rotor_engine.airfoils.c81 import write_c81
from rotor_engine.airfoils.models import AirfoilTable, TableAirfoil
from tests.api.conftest import assert_problem

pytestmark = pytest.mark.anyio
FIXTURES = Path(__file__).resolve().parents[1] / "engine" / "airfoils" / "fixtures"
A, DRAG = 5.73, (0.0081, -0.0216, 0.4)
ROTOR = {
    "radius": 8.0,
    "blade_count": 4,
    "chord": 0.6283,
    "twist": -8.0,
    "tip_speed": 200.0,
    "airfoil": {"lift_curve_slope": A, "drag_coefficients": list(DRAG)},
}


def linear_table(machs=(0.0, 0.9), compressible=False) -> TableAirfoil:
    alpha = np.arange(-20.0, 20.5, 1.0)
    rad = np.radians(alpha)[:, None]
    beta = np.sqrt(1 - np.asarray(machs) ** 2)[None, :] if compressible else np.ones((1, len(machs)))
    lift = A * rad / beta
    drag = DRAG[0] + DRAG[1] * rad + DRAG[2] * rad**2 + 0 * beta
    table = lambda values: AirfoilTable(tuple(machs), tuple(alpha), tuple(map(tuple, values)))  # noqa: E731
    return TableAirfoil("linear test section", table(lift), table(drag), table(0 * lift))


async def bemt(client, airfoil, **extra):
    body = {"rotor": {**ROTOR, "airfoil": airfoil}, "collective": [4.0, 8.0], "include_distribution": False, **extra}
    r = await client.post("/v1/axial/bemt", json=body)
    assert r.status_code == 200, r.text
    return r.json()


async def test_c81_of_a_linear_section_reproduces_linear_bemt(client):
    linear = await bemt(client, ROTOR["airfoil"])
    tabled = await bemt(client, {"c81": write_c81(linear_table(), value_decimals=5)})
    assert tabled["ct"] == pytest.approx(linear["ct"], rel=1e-3)
    assert tabled["cq"] == pytest.approx(linear["cq"], rel=2e-3)
    assert "root finding" in tabled["models"]["lift"]


async def test_parse_returns_a_table_that_analyses_accept_inline(client):
    text = write_c81(linear_table())
    parsed = await client.post("/v1/airfoils/parse", json={"c81": text})
    assert parsed.status_code == 200, parsed.text
    body = parsed.json()
    assert body["grids"]["lift"] == {
        "mach_points": 2,
        "alpha_points": 41,
        "mach_range": [0.0, 0.9],
        "alpha_range": [-20.0, 20.0],
    }
    assert body["lift_curve_slope"] == pytest.approx(A, rel=1e-3)
    from_file = await bemt(client, {"c81": text})
    inline = await bemt(client, {"table": body["table"]})
    assert inline["ct"] == pytest.approx(from_file["ct"], rel=1e-12)


async def test_mach_dependent_table_raises_thrust_at_high_tip_mach(client):
    fast = {"tip_speed": 300.0}  # tip Mach 0.88 at sea level
    rotor = {**ROTOR, **fast}
    incompressible = write_c81(linear_table())
    compressible = write_c81(linear_table(machs=(0.0, 0.3, 0.5, 0.7, 0.8, 0.9), compressible=True), value_decimals=5)
    results = []
    for text in (incompressible, compressible):
        r = await client.post(
            "/v1/axial/bemt",
            json={"rotor": {**rotor, "airfoil": {"c81": text}}, "collective": 6.0, "include_distribution": False},
        )
        results.append(r.json()["ct"])
    assert results[1] > 1.05 * results[0]  # the lift slope grows toward the tip, as 1/√(1 − M²)


async def test_xfoil_polars_combine_and_a_malformed_c81_names_line_and_column(client):
    polars = [(FIXTURES / name).read_text() for name in ("naca0012_mach030.pol", "naca0012_mach050.pol")]
    r = await client.post("/v1/airfoils/parse", json={"xfoil": polars})
    assert r.status_code == 200, r.text
    assert r.json()["grids"]["lift"]["mach_range"] == [0.3, 0.5]
    bad = await client.post("/v1/airfoils/parse", json={"c81": (FIXTURES / "bad_alpha_order.c81").read_text()})
    body = assert_problem(bad, 422, "c81")
    assert body["detail"].startswith("c81: line ")
    assert "column" in body["detail"]
    in_rotor = await client.post(
        "/v1/axial/bemt", json={"rotor": {**ROTOR, "airfoil": {"xfoil": [polars[0], "x"]}}, "collective": 6.0}
    )
    assert_problem(in_rotor, 422, "rotor.airfoil.xfoil.1")


async def test_named_airfoils_and_spanwise_sections(client):
    text = write_c81(linear_table())
    sections = {"sections": [{"x": 0.2, "airfoil": {"ref": "root"}}, {"x": 1.0, "airfoil": {"ref": "tip"}}]}
    same = await bemt(client, sections, airfoils={"root": {"c81": text}, "tip": {"c81": text}})
    single = await bemt(client, {"c81": text})
    assert same["ct"] == pytest.approx(single["ct"], rel=1e-12)
    missing = await client.post(
        "/v1/axial/bemt", json={"rotor": {**ROTOR, "airfoil": {"ref": "nope"}}, "collective": 6}
    )
    assert_problem(missing, 422, "rotor.airfoil.ref")


async def test_cambered_linear_section_shifts_the_collective(client):
    cambered = {**ROTOR["airfoil"], "zero_lift_angle": -2.0}
    shifted = await bemt(client, cambered)
    symmetric = (
        await client.post(
            "/v1/axial/bemt", json={"rotor": ROTOR, "collective": [6.0, 10.0], "include_distribution": False}
        )
    ).json()
    assert shifted["ct"] == pytest.approx(symmetric["ct"], rel=1e-8)  # C_l = a(θ − α0 − φ): θ = 4°, 8° with α0 = −2°
    refused = await client.post(
        "/v1/autorotation", json={"rotor": {**ROTOR, "airfoil": cambered}, "weight": 5e4, "collective": 2.0}
    )
    assert_problem(refused, 422, "rotor.airfoil")
    assert math.isfinite(shifted["ct"][0])
