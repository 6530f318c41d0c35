"""Ground effect on a hovering rotor."""

from __future__ import annotations

import math

from fastapi import Query, Request

from rotor_engine.inflow import ground_effect, momentum

from .. import convert
from ..config import settings_of
from ..http.routing import topic_router
from ..schemas.ground_effect import GroundEffectRequest, GroundEffectResponse
from ..units import UNITS_QUERY_DESCRIPTION, UnitSystem

UNITS = Query("si", description=UNITS_QUERY_DESCRIPTION)
router = topic_router("ground effect", "/v1")
_FIELDS = {name: (name, 1.0) for name in ("height_ratio", "thrust_ratio", "power_ratio", "speed_ratio")}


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
    _, sweep = convert.check_sweep(settings.max_sweep_points, height=body.height, forward_speed=body.forward_speed)
    air = convert.air_state(body.atmosphere)
    induced = body.induced_velocity
    if induced is None and body.thrust is not None:
        induced = float(momentum.hover_induced_velocity(body.thrust, math.pi * body.radius**2, air.density))
    result = ground_effect.ground_effect(body.radius, body.height, body.model, body.forward_speed, induced)
    cq = None
    if body.ct is not None:
        cq = convert.per_point(
            ground_effect.torque_coefficient_in_ground_effect(
                body.ct, body.solidity, body.profile_drag_coefficient, result.thrust_ratio
            ),
            sweep,
        )
    return convert.finish(
        GroundEffectResponse(
            **convert.fields(result, sweep, _FIELDS),
            height=convert.per_point(result.height_ratio, sweep, body.radius),
            induced_velocity=induced,
            cq=cq,
            models={
                "ground_effect": f"{body.model}: {result.reference}",
                "induced_velocity": "given"
                if body.induced_velocity is not None
                else "hover momentum from thrust (notes Eq. 1.1.8)"
                if induced is not None
                else "not needed (hover)",
            },
            warnings=list(result.warnings),
            atmosphere=convert.atmosphere_out(air),
        ),
        units,
    )
