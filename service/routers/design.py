"""Rotor design: the optimum hovering rotor."""

from __future__ import annotations

from fastapi import Query, Request

from rotor_engine.axial import analysis

from .. import convert, cost
from ..adapter import fill
from ..execution import answer
from ..http.routing import topic_router
from ..rotor_cache import RotorCache
from ..schemas.common import SpanTable
from ..schemas.design import DesignedRotor, OptimumHoverRotorRequest, OptimumHoverRotorResponse
from ..units import UNITS_QUERY_DESCRIPTION, UnitSystem

UNITS = Query("si", description=UNITS_QUERY_DESCRIPTION)
router = topic_router("design", "/v1/design")


@router.post(
    "/optimum-hover-rotor",
    response_model=OptimumHoverRotorResponse,
    summary="Optimum hovering rotor: uniform inflow at the best lift-to-drag angle",
)
async def optimum_hover_rotor(
    body: OptimumHoverRotorRequest, request: Request, units: UnitSystem = UNITS
) -> OptimumHoverRotorResponse:
    """Chord and twist of the rotor whose every section works at α_opt with uniform inflow (notes §2.5.1)."""
    return await answer(request, cost.design(body), _design, body, units)


def _design(body: OptimumHoverRotorRequest, units: UnitSystem, rotors: RotorCache) -> OptimumHoverRotorResponse:
    air = convert.air_state(body.atmosphere)
    found = analysis.optimum_hover_rotor(
        body.blade_count,
        body.radius,
        body.tip_speed,
        air.density,
        convert.airfoil(body.airfoil),
        design_lift_coefficient=body.design_lift_coefficient,
        design_angle_of_attack=None
        if body.design_angle_of_attack is None
        else convert.radians(body.design_angle_of_attack),
        thrust=body.thrust,
        thrust_coefficient=body.ct,
        tip_chord=body.tip_chord,
        root_cutout=body.root_cutout,
        station_count=body.stations,
    )
    answer = fill(
        OptimumHoverRotorResponse,
        found.result,
        False,
        models=found.notes,
        warnings=list(found.warnings),
        atmosphere=convert.atmosphere_out(air),
    )
    rotor = DesignedRotor(
        radius=body.radius,
        blade_count=body.blade_count,
        root_cutout=body.root_cutout,
        tip_speed=body.tip_speed,
        chord=SpanTable(x=answer["x"], values=answer["chord"]),
        twist=SpanTable(x=answer["x"], values=answer["pitch"]),
        airfoil=body.airfoil,
    )
    return convert.finish(OptimumHoverRotorResponse(**answer, rotor=rotor), units)
