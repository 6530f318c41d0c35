"""Airfoil data: check a C81 file or XFOIL polars and return the JSON table the analyses accept."""

from __future__ import annotations

import math

from fastapi import Request

from .. import convert, cost
from ..errors import ProblemError
from ..execution import answer
from ..http.routing import topic_router
from ..rotor_cache import RotorCache
from ..schemas.airfoils import AirfoilParseRequest, AirfoilParseResponse, AirfoilTableData, GridSummary

router = topic_router("airfoils", "/v1/airfoils")


@router.post("/parse", response_model=AirfoilParseResponse, summary="Parse a C81 file or XFOIL polars")
async def parse_airfoil(body: AirfoilParseRequest, request: Request) -> AirfoilParseResponse:
    """The table in the JSON form that every analysis accepts as {"table": ...}, its grids and derived section
    properties; a malformed file is a 422 naming the line and column."""
    if (body.c81 is None) == (body.xfoil is None):
        raise ProblemError.invalid_field("body", "give exactly one of c81 or xfoil")
    return await answer(request, cost.airfoil_parse(body), _parsed, body)


def _parsed(body: AirfoilParseRequest, rotors: RotorCache) -> AirfoilParseResponse:
    airfoil = convert.table_airfoil(body, None)
    tables = {name: getattr(airfoil, name) for name in ("lift", "drag", "moment") if getattr(airfoil, name) is not None}
    return AirfoilParseResponse(
        table=AirfoilTableData.model_validate(airfoil.to_dict()),
        grids={
            name: GridSummary(
                mach_points=len(t.mach),
                alpha_points=len(t.alpha_degrees),
                mach_range=[t.mach[0], t.mach[-1]],
                alpha_range=[t.alpha_degrees[0], t.alpha_degrees[-1]],
            )
            for name, t in tables.items()
        },
        lift_curve_slope=airfoil.lift_curve_slope,
        zero_lift_angle=math.degrees(airfoil.zero_lift_angle),
        stall_angle=None if airfoil.stall_angle is None else math.degrees(airfoil.stall_angle),
        problems=airfoil.coverage_warnings,
        units={
            "lift_curve_slope": "1/rad",
            "zero_lift_angle": "deg",
            "stall_angle": "deg",
            "grids.*.alpha_range": "deg",
            "table.*.alpha": "deg",
        },
    )
