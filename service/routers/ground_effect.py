"""Ground effect on a hovering rotor."""

from __future__ import annotations

import numpy as np
from fastapi import Query, Request

from rotor_engine.axial import analysis

from .. import convert, cost, sweeps
from ..adapter import fill
from ..config import settings_of
from ..execution import answer
from ..http.routing import topic_router
from ..rotor_cache import RotorCache
from ..schemas.ground_effect import GroundEffectRequest, GroundEffectResponse
from ..units import UNITS_QUERY_DESCRIPTION, UnitSystem

UNITS = Query("si", description=UNITS_QUERY_DESCRIPTION)
router = topic_router("ground effect", "/v1")


@router.post(
    "/ground-effect",
    response_model=GroundEffectResponse,
    summary="Thrust and power ratios in ground effect (Cheeseman–Bennett, Hayden)",
)
async def ground_effect_ratios(
    body: GroundEffectRequest, request: Request, units: UnitSystem = UNITS
) -> GroundEffectResponse:
    """K₁ = T/T∞ at constant power and the induced-power ratio at constant thrust (notes §2.5.2)."""
    settings = settings_of(request)
    points, sweep = convert.check_sweep(settings.max_sweep_points, height=body.height, forward_speed=body.forward_speed)
    return await answer(request, cost.ground_effect(points, GroundEffectResponse), _ground_effect, body, sweep, units)


def _ground_effect(body: GroundEffectRequest, sweep: bool, units: UnitSystem, rotors: RotorCache
                   ) -> GroundEffectResponse:
    air = convert.air_state(body.atmosphere)
    points, sweep = convert.check_sweep(10**9, height=body.height, forward_speed=body.forward_speed)
    speed = 0.0 if body.forward_speed is None else body.forward_speed
    height, forward = (np.atleast_1d(a) for a in np.broadcast_arrays(np.asarray(body.height, dtype=float),
                                                                      np.asarray(speed, dtype=float)))
    checks = analysis.ground_effect_checks(body.radius, body.height, body.model, body.forward_speed)
    screen = sweeps.screen(points, sweep, sweeps.engine_checks(checks, {"height": height, "forward_speed": forward}))
    found = analysis.ground_effect(
        body.radius,
        screen.select(body.height),
        body.model,
        air.density,
        forward_speed=screen.select(body.forward_speed),
        induced_velocity=body.induced_velocity,
        thrust=body.thrust,
        thrust_coefficient=body.ct,
        solidity=body.solidity,
        profile_drag_coefficient=body.profile_drag_coefficient,
    )
    cq = found.quantities["torque_coefficient"]
    answer = fill(
        GroundEffectResponse,
        found.result,
        sweep,
        screen=screen,
        **screen.answer(),
        height=screen.values(found.result.height_ratio, body.radius, "height"),
        induced_velocity=found.quantities["induced_velocity"],
        cq=None if cq is None else screen.values(cq, name="cq"),
        models=found.notes,
        warnings=list(found.warnings),
        atmosphere=convert.atmosphere_out(air),
    )
    return convert.finish(GroundEffectResponse(**answer), units)
