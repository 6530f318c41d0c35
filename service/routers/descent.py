"""Axial descent: the induced-velocity curve, partial-power descent, vertical autorotation, the envelope."""

from __future__ import annotations

import numpy as np
from fastapi import Query, Request

from rotor_engine.axial import analysis
from rotor_engine.inflow import induced_velocity

from .. import convert, cost, sweeps
from ..adapter import fill
from ..config import settings_of
from ..execution import answer
from ..http.routing import topic_router
from ..rotor_cache import RotorCache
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


def _common(found: analysis.Analysis, air, ignored: list[str] = ()) -> dict:
    """The answer's models, warnings (with those for inputs the analysis ignores) and air."""
    warnings = list(found.warnings) + list(ignored)
    return {"models": found.notes, "warnings": warnings, "atmosphere": convert.atmosphere_out(air)}


@router.get(
    "/v1/axial/induced-velocity-curve",
    response_model=InducedVelocityCurveResponse,
    summary="The universal induced-velocity curve v/v_h against V_c/v_h",
)
async def induced_velocity_curve(
    request: Request,
    model: induced_velocity.InducedVelocityModelName = Query("johnson_quartic", description="Induced-velocity model."),
    points: int = Query(701, ge=2, le=10_000, description="Number of points from x = -4 to 3 [-]."),
) -> InducedVelocityCurveResponse:
    """v/v_h over climb, hover, vortex ring, turbulent wake and windmill brake (notes §2.5.3, Fig. 2.18)."""
    return await answer(request, cost.induced_velocity_curve(points), _curve, model, points)


def _curve(model: str, points: int, rotors: RotorCache) -> InducedVelocityCurveResponse:
    curve = induced_velocity.universal_curve(model, points)
    return InducedVelocityCurveResponse(
        model=model,
        climb_ratio=curve.climb_ratio.tolist(),
        induced_velocity_ratio=curve.induced_velocity_ratio.tolist(),
        net_inflow_ratio=curve.net_inflow_ratio.tolist(),
        flight_state=curve.flight_state.tolist(),
        momentum_valid=curve.momentum_valid.tolist(),
        ideal_autorotation_ratio=induced_velocity.ideal_autorotation_ratio(model),
        models={"induced_velocity": analysis.induced_velocity_note(model)},
        warnings=[],
    )


@router.post(
    "/v1/descent/partial-power", response_model=PartialPowerResponse, summary="Descent rate(s) at partial power"
)
async def partial_power_descent(
    body: PartialPowerRequest, request: Request, units: UnitSystem = UNITS
) -> PartialPowerResponse:
    """Every steady descent rate for a power (or C_Q) and weight, with its flight state (notes §2.6.1)."""
    return await answer(request, cost.partial_power(body), _partial_power, body, units)


def _partial_power(body: PartialPowerRequest, units: UnitSystem, rotors: RotorCache) -> PartialPowerResponse:
    air = convert.air_state(body.atmosphere)
    found = analysis.partial_power(
        convert.rotor(body.rotor, body.airfoils, rotors),
        convert.omega(body.rotor),
        air.density,
        body.weight,
        power=body.power,
        torque_coefficient=body.cq,
        model=body.induced_velocity_model,
    )
    result = found.result
    solutions = [
        DescentSolution(
            **fill(
                DescentSolution, s, False, flight_state=s.flight_state, momentum_valid=s.momentum_valid, branch=s.branch
            )
        )
        for s in result.solutions
    ]
    answer = fill(
        PartialPowerResponse,
        result,
        False,
        rpm=convert.omega(body.rotor) * 30.0 / np.pi,
        solutions=solutions,
        climb_rate_intervals=[list(i) for i in result.climb_rate_intervals],
        message=result.message,
        **_common(found, air, body.rotor.ignored_inputs()),
    )
    return convert.finish(PartialPowerResponse(**answer), units)


@router.post("/v1/autorotation", response_model=AutorotationResponse, summary="Vertical autorotation, power off")
async def vertical_autorotation(
    body: AutorotationRequest, request: Request, units: UnitSystem = UNITS
) -> AutorotationResponse:
    """Inflow, rotor speed, descent rate and the driving / driven / stalled regions at C_Q = 0 (notes §2.7)."""
    settings = settings_of(request)
    limit = min(settings.max_sweep_points, analysis.AUTOROTATION_MAX_POINTS)
    points, sweep = convert.check_sweep(limit, collective=body.collective)
    estimate = cost.autorotation(settings, body, points, AutorotationResponse, AutorotationDistribution)
    return await answer(request, estimate, _autorotation, body, sweep, units)


def _autorotation(body: AutorotationRequest, sweep: bool, units: UnitSystem, rotors: RotorCache
                  ) -> AutorotationResponse:
    air = convert.air_state(body.atmosphere)
    rotor = convert.rotor(body.rotor, body.airfoils, rotors)
    found = analysis.vertical_autorotation(
        body.method,
        rotor,
        air.density,
        body.weight,
        convert.radians(body.collective),
        body.induced_velocity_model,
        stations=body.stations,
        tip_loss=body.tip_loss,
    )
    screen = sweeps.screen(*_sweep_of(body.collective, sweep))
    screen = screen.after(sweeps.engine_checks(found.failures, {"collective": np.atleast_1d(body.collective)}),
                          dropped=True)
    result = found.result
    distribution = None
    if body.method == "bemt":
        stations = result.stations
        distribution = AutorotationDistribution(
            **{name: screen.rows(getattr(stations, name), scale, name) for name, scale in _AUTOROTATION_ROWS.items()},
            stalled=screen.rows(stations.stalled),
        )
    stall_known = np.isfinite(result.stall_station) & (getattr(result, "stall_checked", True))
    answer = fill(
        AutorotationResponse,
        result,
        sweep,
        screen=screen,
        **screen.answer(),
        stall_station=screen.values(result.stall_station, name="stall_station", defined=stall_known),
        flight_state=screen.labels(found.flight_state),
        momentum_valid=screen.labels(found.momentum_valid),
        sustainable=screen.labels(result.sustainable),
        rpm=screen.values(result.omega, 30.0 / np.pi, "rpm"),
        distribution=distribution,
        profile_drag_coefficient=None
        if body.method == "bemt"
        else screen.values(result.profile_drag_coefficient, name="profile_drag_coefficient"),
        **_common(found, air, body.rotor.ignored_inputs(speed=False)),
    )
    return convert.finish(AutorotationResponse(**answer), units)


#: The autorotation distribution's rows and their scales (engine radians → degrees).
_AUTOROTATION_ROWS = {"x": 1.0, "dcq_dx": 1.0, "dct_dx": 1.0, "inflow_ratio": 1.0, "angle_of_attack": convert.DEGREES}


def _sweep_of(value, sweep: bool) -> tuple[int, bool]:
    """The point count of one operating variable and the sweep flag."""
    return (len(value) if isinstance(value, list) else 1), sweep


@router.post("/v1/axial/envelope", response_model=EnvelopeResponse, summary="Vertical flight envelope at T = W")
async def vertical_envelope(body: EnvelopeRequest, request: Request, units: UnitSystem = UNITS) -> EnvelopeResponse:
    """Collective, power and induced velocity from deep descent to fast climb, states marked (notes §2.2–2.6)."""
    points, _ = convert.check_sweep(settings_of(request).max_sweep_points, climb_rate=body.climb_rate)
    return await answer(request, cost.envelope(body, points, EnvelopeResponse), _envelope, body, units)


def _envelope(body: EnvelopeRequest, units: UnitSystem, rotors: RotorCache) -> EnvelopeResponse:
    air = convert.air_state(body.atmosphere)
    rotor = convert.rotor(body.rotor, body.airfoils, rotors)
    found = analysis.vertical_envelope(
        rotor,
        convert.omega(body.rotor),
        air.density,
        body.weight,
        body.climb_rate,
        body.induced_velocity_model,
    )
    omega = convert.omega(body.rotor)
    answer = fill(
        EnvelopeResponse,
        found.result,
        True,
        **sweeps.screen(np.size(found.flight_state), True).answer(),  # every climb rate has an answer
        rpm=omega * 30.0 / np.pi,
        flight_state=convert.labels(found.flight_state, True),
        momentum_valid=convert.labels(found.momentum_valid, True),
        **_common(found, air, body.rotor.ignored_inputs()),
    )
    return convert.finish(EnvelopeResponse(**answer), units)
