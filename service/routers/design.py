"""Rotor design: the optimum hovering rotor."""

from __future__ import annotations

import math

import numpy as np
from fastapi import Query

from rotor_engine.axial import optimum_rotor

from .. import convert
from ..errors import ProblemError
from ..http.routing import topic_router
from ..schemas.common import SpanTable
from ..schemas.design import DesignedRotor, OptimumHoverRotorRequest, OptimumHoverRotorResponse
from ..units import UNITS_QUERY_DESCRIPTION, UnitSystem

UNITS = Query("si", description=UNITS_QUERY_DESCRIPTION)
router = topic_router("design", "/v1/design")
_DEG = convert.DEGREES
_SPANWISE = {
    "x": ("stations", 1.0),
    "chord": ("chord", 1.0),
    "pitch": ("pitch", _DEG),
    "local_solidity": ("local_solidity", 1.0),
    "inflow_angle": ("inflow_angle", _DEG),
}
_SCALARS = {
    "design_angle_of_attack": ("design_angle_of_attack", _DEG),
    "collective": ("collective", _DEG),
    "root_pitch": ("root_pitch", _DEG),
    "ct": ("thrust_coefficient", 1.0),
    "cq": ("torque_coefficient", 1.0),
    "cp": ("power_coefficient", 1.0),
    **{
        name: (name, 1.0)
        for name in (
            "inflow_ratio",
            "induced_velocity",
            "tip_chord",
            "equivalent_solidity",
            "design_lift_coefficient",
            "profile_drag_coefficient",
            "ct_over_sigma",
            "figure_of_merit",
            "thrust",
            "torque",
            "power",
            "induced_power",
            "profile_power",
        )
    },
}


@router.post(
    "/optimum-hover-rotor",
    response_model=OptimumHoverRotorResponse,
    summary="Optimum hovering rotor: uniform inflow at the best lift-to-drag angle",
)
async def optimum_hover_rotor(body: OptimumHoverRotorRequest, units: UnitSystem = UNITS) -> OptimumHoverRotorResponse:
    """Chord and twist of the rotor whose every section works at α_opt with uniform inflow (notes §2.5.1)."""
    air = convert.air_state(body.atmosphere)
    alpha = None if body.design_angle_of_attack is None else math.radians(body.design_angle_of_attack)
    design = optimum_rotor.optimum_rotor(
        body.blade_count,
        body.radius,
        body.tip_speed,
        air.density,
        convert.airfoil(body.airfoil),
        design_lift_coefficient=body.design_lift_coefficient,
        design_angle_of_attack=alpha,
        thrust=body.thrust,
        thrust_coefficient=body.ct,
        tip_chord=body.tip_chord,
        root_cutout=body.root_cutout,
        station_count=body.stations,
    )
    if float(np.max(design.chord)) > body.radius:
        target = next(name for name in ("thrust", "ct", "tip_chord") if getattr(body, name) is not None)
        raise ProblemError.invalid_field(
            target,
            "the optimum design's root chord exceeds the radius: no buildable "
            "rotor reaches this target (raise blade_count or root_cutout)",
        )
    spanwise = convert.fields(design, True, _SPANWISE)
    rotor = DesignedRotor(
        radius=body.radius,
        blade_count=body.blade_count,
        root_cutout=body.root_cutout,
        tip_speed=body.tip_speed,
        chord=SpanTable(x=spanwise["x"], values=spanwise["chord"]),
        twist=SpanTable(x=spanwise["x"], values=spanwise["pitch"]),
        airfoil=body.airfoil,
    )
    return convert.finish(
        OptimumHoverRotorResponse(
            **spanwise,
            **convert.fields(design, False, _SCALARS),
            rotor=rotor,
            models={
                "design": "optimum hovering rotor, c = c_t/x, theta = alpha_opt + lambda/x (notes §2.5.1)",
                "inflow": "uniform, momentum over the annulus from the root cut-out",
                "profile_drag": "C_d at the design angle, constant along the span",
            },
            warnings=list(design.warnings),
            atmosphere=convert.atmosphere_out(air),
        ),
        units,
    )
