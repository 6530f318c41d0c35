"""Axial descent: the induced-velocity curve, partial-power descent, vertical autorotation, the envelope."""

from __future__ import annotations

import numpy as np
from fastapi import Query, Request

from rotor_engine.axial import autorotation, bemt_autorotation, descent
from rotor_engine.inflow import induced_velocity, momentum
from rotor_engine.rotor import Rotor

from .. import convert
from ..config import settings_of
from ..execution import compute
from ..http.routing import topic_router
from ..rotor_cache import rotors_of
from ..schemas.descent import (
    AutorotationDistribution,
    AutorotationRequest,
    AutorotationResponse,
    DescentSolution,
    EnvelopeRequest,
    EnvelopeResponse,
    InducedVelocityCurveResponse,
    PartialPowerRequest,
    PartialPowerResponse,
)
from ..units import UNITS_QUERY_DESCRIPTION, UnitSystem

UNITS = Query("si", description=UNITS_QUERY_DESCRIPTION)
router = topic_router("descent and autorotation")
_DEG = convert.DEGREES
ENVELOPE_DEFAULT = (-4.0, 3.0, 201)  # x = V_c/v_h from, to, points


def _model_note(name: str) -> str:
    model = induced_velocity.get_induced_velocity_model(name)
    return f"momentum where it holds; {model.name} in the empirical region: {model.description}"


@router.get(
    "/v1/axial/induced-velocity-curve",
    response_model=InducedVelocityCurveResponse,
    summary="The universal induced-velocity curve v/v_h against V_c/v_h",
)
async def induced_velocity_curve(
    model: induced_velocity.InducedVelocityModelName = Query("johnson_quartic", description="Induced-velocity model."),
    points: int = Query(701, ge=2, le=10_000, description="Number of points from x = -4 to 3 [-]."),
) -> InducedVelocityCurveResponse:
    """v/v_h over climb, hover, vortex ring, turbulent wake and windmill brake (notes §2.5.3, Fig. 2.18)."""
    curve = induced_velocity.universal_curve(model, points)
    return InducedVelocityCurveResponse(
        model=model,
        climb_ratio=curve.climb_ratio.tolist(),
        induced_velocity_ratio=curve.induced_velocity_ratio.tolist(),
        net_inflow_ratio=curve.net_inflow_ratio.tolist(),
        flight_state=curve.flight_state.tolist(),
        momentum_valid=curve.momentum_valid.tolist(),
        ideal_autorotation_ratio=induced_velocity.ideal_autorotation_ratio(model),
        models={"induced_velocity": _model_note(model)},
        warnings=[],
    )


@router.post(
    "/v1/descent/partial-power", response_model=PartialPowerResponse, summary="Descent rate(s) at partial power"
)
async def partial_power_descent(
    body: PartialPowerRequest, request: Request, units: UnitSystem = UNITS
) -> PartialPowerResponse:
    """Every steady descent rate for a power (or C_Q) and weight, with its flight state (notes §2.6.1)."""
    air = convert.air_state(body.atmosphere)
    result = descent.partial_power_descent(
        convert.rotor(body.rotor, body.airfoils, rotors_of(request)),
        convert.omega(body.rotor),
        air.density,
        body.weight,
        power=body.power,
        torque_coefficient=body.cq,
        model=body.induced_velocity_model,
    )
    solutions = [
        DescentSolution(
            descent_rate=s.descent_rate,
            climb_rate=s.climb_rate,
            flight_state=s.flight_state,
            induced_velocity=s.induced_velocity,
            momentum_valid=s.momentum_valid,
            branch=s.branch,
        )
        for s in result.solutions
    ]
    return convert.finish(
        PartialPowerResponse(
            solutions=solutions,
            climb_rate_intervals=[list(i) for i in result.climb_rate_intervals],
            message=result.message,
            ct=result.thrust_coefficient,
            cq=result.torque_coefficient,
            inflow_ratio=result.inflow_ratio,
            net_inflow_ratio=result.net_inflow_ratio,
            hover_induced_velocity=result.hover_induced_velocity,
            power=result.power,
            hover_power=result.hover_power,
            models={
                "induced_velocity": _model_note(body.induced_velocity_model),
                "torque": "uniform-inflow BET, C_Q = lambda C_T + C_Q0 (notes Eq. 2.6.57)",
                "profile_drag": "C_d0 polynomial at the mean angle of attack 6 C_T/(sigma a)",
            },
            warnings=list(result.warnings),
            atmosphere=convert.atmosphere_out(air),
        ),
        units,
    )


_AUTOROTATION_FIELDS = {
    "collective": ("collective", _DEG),
    "ct": ("thrust_coefficient", 1.0),
    "cq": ("torque_coefficient", 1.0),
    **{
        name: (name, 1.0)
        for name in (
            "inflow_ratio",
            "tip_speed",
            "omega",
            "descent_rate",
            "climb_rate",
            "induced_velocity",
            "net_inflow_ratio",
            "equilibrium_station",
            "stalled_fraction",
            "driving_fraction",
            "driven_fraction",
        )
    },
}


@router.post("/v1/autorotation", response_model=AutorotationResponse, summary="Vertical autorotation, power off")
async def vertical_autorotation(
    body: AutorotationRequest, request: Request, units: UnitSystem = UNITS
) -> AutorotationResponse:
    """Inflow, rotor speed, descent rate and the driving / driven / stalled regions at C_Q = 0 (notes §2.7)."""
    settings = settings_of(request)
    limit = min(settings.max_sweep_points, autorotation.MAX_POINTS)
    points, sweep = convert.check_sweep(limit, collective=body.collective)
    air = convert.air_state(body.atmosphere)
    rotor = convert.rotor(body.rotor, body.airfoils, rotors_of(request))
    result = await compute(settings, points, _autorotate, body, rotor, air.density)
    distribution = None
    if body.method == "bemt":
        stations = result.stations
        distribution = AutorotationDistribution(
            **convert.fields(stations, True, _AUTOROTATION_STATIONS, squeeze=not sweep),
            stalled=stations.stalled.tolist() if sweep else stations.stalled[0].tolist(),
        )
    stall_known = np.isfinite(result.stall_station) & (getattr(result, "stall_checked", True))
    return convert.finish(
        AutorotationResponse(
            **convert.fields(result, sweep, _AUTOROTATION_FIELDS),
            stall_station=convert.nullable(result.stall_station, sweep, stall_known),
            flight_state=convert.labels(result.flight_state, sweep),
            momentum_valid=convert.labels(result.momentum_valid, sweep),
            sustainable=convert.labels(result.sustainable, sweep),
            hover_induced_velocity=float(result.hover_induced_velocity),
            distribution=distribution,
            profile_drag_coefficient=None
            if body.method == "bemt"
            else convert.per_point(result.profile_drag_coefficient, sweep, name="profile_drag_coefficient"),
            models=_AUTOROTATION_MODELS[body.method] | {"induced_velocity": _model_note(body.induced_velocity_model)},
            warnings=list(result.warnings),
            atmosphere=convert.atmosphere_out(air),
        ),
        units,
    )


_AUTOROTATION_MODELS = {
    "uniform": {
        "method": "uniform-inflow BET at C_Q = 0 (notes §2.7, Eqs. 2.7.62-2.7.64)",
        "profile_drag": "C_d0 polynomial at the mean angle of attack, iterated",
    },
    "bemt": {
        "method": "BEMT at zero shaft torque: the descent inflow where the integral of dC_Q/dx vanishes "
        "(notes §2.5, §2.7); regions read from the sign of dC_Q/dx",
        "profile_drag": "C_d polynomial at each station's angle of attack",
    },
}
_AUTOROTATION_STATIONS = {
    "angle_of_attack": ("angle_of_attack", _DEG),
    **{name: (name, 1.0) for name in ("x", "dcq_dx", "dct_dx", "inflow_ratio")},
}


def _autorotate(body: AutorotationRequest, rotor: Rotor, air_density: float):
    collective = convert.radians(body.collective)
    if body.method == "bemt":
        return bemt_autorotation.bemt_autorotation(
            rotor,
            air_density,
            body.weight,
            np.atleast_1d(collective),
            body.induced_velocity_model,
            stations=body.stations,
            tip_loss=body.tip_loss,
        )
    return autorotation.vertical_autorotation(rotor, air_density, body.weight, collective, body.induced_velocity_model)


_ENVELOPE_FIELDS = {
    "collective": ("collective", _DEG),
    **{
        name: (name, 1.0)
        for name in (
            "climb_rate",
            "climb_ratio",
            "power",
            "induced_power",
            "climb_power",
            "profile_power",
            "induced_velocity",
            "inflow_ratio",
        )
    },
}


@router.post("/v1/axial/envelope", response_model=EnvelopeResponse, summary="Vertical flight envelope at T = W")
async def vertical_envelope(body: EnvelopeRequest, request: Request, units: UnitSystem = UNITS) -> EnvelopeResponse:
    """Collective, power and induced velocity from deep descent to fast climb, states marked (notes §2.2–2.6)."""
    settings = settings_of(request)
    points, _ = convert.check_sweep(settings.max_sweep_points, climb_rate=body.climb_rate)
    air = convert.air_state(body.atmosphere)
    rotor = convert.rotor(body.rotor, body.airfoils, rotors_of(request))
    climb_rates = body.climb_rate
    if climb_rates is None:
        v_h = float(momentum.hover_induced_velocity(body.weight, rotor.disk_area, air.density))
        start, stop, count = ENVELOPE_DEFAULT
        climb_rates = np.linspace(start * v_h, stop * v_h, count)
    result = await compute(
        settings,
        points,
        descent.vertical_envelope,
        rotor,
        convert.omega(body.rotor),
        air.density,
        body.weight,
        np.atleast_1d(climb_rates),
        body.induced_velocity_model,
    )
    return convert.finish(
        EnvelopeResponse(
            **convert.fields(result, True, _ENVELOPE_FIELDS),
            flight_state=convert.labels(result.flight_state, True),
            momentum_valid=convert.labels(result.momentum_valid, True),
            hover_induced_velocity=float(result.hover_induced_velocity),
            ct=float(result.thrust_coefficient),
            models={
                "induced_velocity": _model_note(body.induced_velocity_model),
                "blade_element": "uniform-inflow BET inverted for the collective at T = W (notes §2.2, §2.6)",
            },
            warnings=list(result.warnings),
            atmosphere=convert.atmosphere_out(air),
        ),
        units,
    )
