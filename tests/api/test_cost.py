"""The cost model (service/cost.py): estimates from the request before any work, refusals that name the limit and
the estimate, airfoil costs, and estimates that track the CPU time the requests really take."""

from pathlib import Path

import pytest

from service import cost
from service.config import Settings
from service.schemas.axial import BemtDistribution, BemtRequest, BemtResponse
from tests.api.conftest import ROTOR, assert_problem

pytestmark = pytest.mark.anyio

SMALL_C81 = (Path(__file__).resolve().parents[1] / "engine" / "airfoils" / "fixtures" / "mixed_9_10_19_mach.c81"
             ).read_text()


def _sections(count: int, airfoil: dict) -> dict:
    return {"sections": [{"x": i / (count - 1), "airfoil": airfoil} for i in range(count)]}


async def test_a_2000_by_200_bemt_autorotation_is_refused_before_the_engine_runs(client, monkeypatch):
    """The issue's case: it ran 40 s and then answered 422. The engine must not even be called."""
    from rotor_engine.axial import analysis

    monkeypatch.setattr(analysis, "vertical_autorotation", lambda *a, **k: pytest.fail("the work started"))
    body = {"rotor": ROTOR, "weight": 50_000, "collective": [2.0 + i / 250 for i in range(2000)], "method": "bemt",
            "stations": 200}
    response = await client.post("/v1/autorotation", json=body)
    problem = assert_problem(response, 422, "stations")
    assert "exceeds the limit" in problem["detail"]


async def test_the_work_refusal_names_the_limit_and_the_estimate(app, client):
    app.state.settings = Settings(max_work=5_000_000)
    body = {"rotor": ROTOR, "weight": 50_000, "collective": [2.0, 4.0, 6.0], "method": "bemt", "stations": 100}
    problem = assert_problem(await client.post("/v1/autorotation", json=body), 422, "stations")
    expected = cost.AUTOROTATION_CALL + 3 * 100 * cost.AUTOROTATION_STATION  # a plain linear airfoil: factor 1
    assert f"= {expected:.4g} units" in problem["detail"]
    assert "limit of 5e+06 (ROTOR_MAX_WORK)" in problem["detail"]


async def test_a_sectioned_table_rotor_costs_its_sections_and_is_refused_before_work(app, client, monkeypatch):
    """20 sections of one C81 table: twenty table evaluations per station, the table parsed once."""
    from rotor_engine.axial import analysis

    monkeypatch.setattr(analysis, "bemt", lambda *a, **k: pytest.fail("the work started"))
    rotor = {**ROTOR, "airfoil": _sections(20, {"ref": "naca"})}
    body = {"rotor": rotor, "airfoils": {"naca": {"c81": SMALL_C81}}, "collective": [5.0] * 2000, "stations": 100,
            "include_distribution": False}
    # the same request with a linear airfoil is within the default limit: the sections make the difference
    linear = BemtRequest.model_validate({**body, "rotor": ROTOR, "airfoils": None})
    assert cost.bemt(Settings(), linear, 2000, BemtResponse, BemtDistribution).solve < Settings().max_work
    assert_problem(await client.post("/v1/axial/bemt", json=body), 422, "stations")


def _rotor_cost(airfoil, airfoils=None) -> cost.AirfoilCost:
    body = BemtRequest.model_validate({"rotor": {**ROTOR, "airfoil": airfoil}, "airfoils": airfoils, "collective": 5})
    return cost.rotor(body.rotor, body.airfoils)


def test_each_named_table_is_built_once_however_many_sections_name_it():
    table = {"c81": SMALL_C81}
    once = _rotor_cost(table)
    shared = _rotor_cost(_sections(20, {"ref": "t"}), {"t": table})
    assert once.build == cost.TABLE_SETUP + cost.TEXT_CHARACTER * len(SMALL_C81)
    assert shared.build == pytest.approx(once.build)
    assert shared.evaluation == pytest.approx(20 * once.evaluation)
    assert _rotor_cost(_sections(20, table)).build == pytest.approx(20 * once.build)  # twenty texts: twenty parses


def test_only_the_plain_linear_airfoil_takes_the_closed_form():
    def linear(**fields):
        return _rotor_cost({"lift_curve_slope": 5.73, **fields})

    assert linear().closed_form and linear().station == 1.0
    for fields in ({"zero_lift_angle": -1.0}, {"max_lift_coefficient": 1.2}, {"prandtl_glauert": True}):
        assert not linear(**fields).closed_form and linear(**fields).station > 1.0


def _span(count: int, low: float, high: float) -> list[float]:
    return [low + (high - low) * i / (count - 1) for i in range(count)]
