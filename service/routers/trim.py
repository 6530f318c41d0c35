"""Trim: propulsive (free-flight) trim of a single-main-rotor helicopter per airspeed, and wind-tunnel trim of its
rotor (notes ch. 4)."""

from __future__ import annotations

import math

import numpy as np
from fastapi import Query, Request

from rotor_engine.errors import RotorEngineError
from rotor_engine.forward import analysis
from rotor_engine.forward import trim as engine

from .. import convert, cost, sweeps
from ..config import settings_of
from ..errors import FieldProblem, ProblemError
from ..execution import answer
from ..http.routing import topic_router
from ..rotor_cache import RotorCache
from ..schemas.trim import TrimRequest, TrimResponse
from ..units import UNITS_QUERY_DESCRIPTION, UnitSystem
from .forward import _main_rotor
from .forward_rotor import closed_form_problem, field_map, flap_values, warnings

UNITS = Query("si", description=UNITS_QUERY_DESCRIPTION)
router = topic_router("forward flight", "/v1")

MAIN_ROTOR = "helicopter.main_rotor"
#: Engine trim arguments → the request field that carries them.
TRIM_FIELDS = {
    "hub_height": "helicopter.hub_height",
    "cg_forward": "helicopter.cg.forward",
    "cg_lateral": "helicopter.cg.lateral",
    "tail_rotor_arm": "helicopter.tail_rotor.arm",
    "tail_rotor_height": "helicopter.tail_rotor.height",
    "advance_ratio": "speed",
    "speeds": "speed",
    "thrust_coefficient": "helicopter.weight",
    "target": "wind_tunnel_target",
    "lock_number": f"{MAIN_ROTOR}.lock_number",
    "flap_frequency": f"{MAIN_ROTOR}.flap_frequency",
    "air_density": "atmosphere.density",
}


@router.post("/trim", response_model=TrimResponse, summary="Trim: free flight or wind tunnel, per airspeed")
async def trim(body: TrimRequest, request: Request, units: UnitSystem = UNITS) -> TrimResponse:
    """Controls, shaft angle, inflow, flapping and power of a helicopter in steady straight flight (propulsive trim),
    or of its rotor at a prescribed shaft angle (wind-tunnel trim), by the closed forms or the numerical model
    (notes ch. 4)."""
    points, sweep = convert.check_sweep(settings_of(request).max_sweep_points, speed=body.speed)
    return await answer(request, cost.trim(body, points, TrimResponse), _trim, body, points, sweep, units)


def _trim(body: TrimRequest, points: int, sweep: bool, units: UnitSystem, rotors: RotorCache) -> TrimResponse:
    air = convert.air_state(body.atmosphere)
    spec = body.helicopter
    rotor = _main_rotor(spec, body.airfoils, rotors)
    properties = flap_values(spec.main_rotor, rotor, air.density, MAIN_ROTOR)
    speed = np.broadcast_to(np.asarray(body.speed, dtype=float), (points,))
    try:
        checks = analysis.trim_checks(rotor, properties, body.method, speeds=speed, climb_rate=body.climb_rate)
    except analysis.ClosedFormRotorError as error:
        raise closed_form_problem(error, MAIN_ROTOR) from None
    screen = sweeps.screen(points, sweep, sweeps.engine_checks(checks, {"speed": speed}))
    found = _trims(body, rotor, properties, air, speed[screen.valid], sweep)
    rows = found.result
    screen = _without(screen, list(found.failures), speed)
    return convert.finish(
        TrimResponse(
            **screen.answer(),
            **_state_fields(screen, rows, body.trim == "wind_tunnel"),
            residuals=screen.spread([row["residuals"] for row in rows]),
            iterations=screen.spread([row["iterations"] for row in rows]),
            converged=screen.spread([row["converged"] for row in rows]),
            flags=screen.spread([row["flags"] for row in rows]),
            warnings=warnings(found.flags) + list(found.warnings),
            models=found.notes,
            atmosphere=convert.atmosphere_out(air),
            weight=spec.gross_weight,
            tip_speed=spec.tip_speed,
            solidity=rotor.solidity,
            lock_number=properties.lock_number,
            flap_frequency=properties.flap_frequency,
        ),
        units,
    )


def _trims(body: TrimRequest, rotor, properties, air, speeds: np.ndarray, sweep: bool) -> analysis.ForwardAnalysis:
    """The trim of the valid speeds (:func:`analysis.trim`), errors naming the request's fields. A single speed that
    does not trim is a 422 whose detail carries the residuals."""
    spec = body.helicopter
    tail = spec.tail_rotor
    angles = {"flight_path_angle": None if body.flight_path_angle is None else math.radians(body.flight_path_angle),
              "shaft_angle": math.radians(body.shaft_angle) if body.trim == "wind_tunnel" else 0.0}
    try:
        return analysis.trim(
            rotor, properties, speeds, air.density, weight=spec.gross_weight, tip_speed=spec.tip_speed,
            method=body.method, trim=body.trim, induced_power_factor=spec.induced_power_factor,
            flat_plate_area=spec.flat_plate_area, hub_height=spec.hub_height, cg_forward=spec.cg.forward,
            cg_lateral=spec.cg.lateral, tail_rotor_arm=None if tail is None else tail.arm,
            tail_rotor_height=0.0 if tail is None else tail.height,
            tail_rotor_power_fraction=spec.tail_rotor_power_fraction,
            transmission_efficiency=spec.transmission_efficiency, climb_rate=body.climb_rate, **angles,
            target=body.wind_tunnel_target, inflow_model=body.inflow_model,
            numerical_options=body.numerical_options(), speed_of_sound=air.speed_of_sound,
            on_failure="flag" if sweep else "raise")
    except engine.TrimNotConvergedError as error:
        if sweep:  # a sweep lists its failures: this one is not a point's
            error.parameter = TRIM_FIELDS.get(error.parameter, error.parameter)
            raise
        reason = analysis.trim_failure_reason(error.message, error.residuals)
        raise ProblemError(422, "Solver did not converge", f"speed: {reason}", slug="not-converged",
                           errors=[FieldProblem(field="speed", reason=reason)]) from None
    except RotorEngineError as error:
        error.parameter = TRIM_FIELDS.get(error.parameter, error.parameter)
        raise


def _without(screen: sweeps.Screen, failures: list[tuple[int, str]], speed: np.ndarray) -> sweeps.Screen:
    """The screen with the speeds that did not trim marked outside validity too."""
    if not failures:
        return screen
    valid, indices = screen.valid.copy(), np.flatnonzero(screen.valid)
    errors = list(screen.errors)
    for position, reason in failures:
        index = int(indices[position])
        valid[index] = False
        errors.append(sweeps.PointError(index=index, field="speed", value=float(speed[index]), reason=reason))
    return sweeps.Screen(screen.sweep, valid, tuple(sorted(errors, key=lambda error: error.index)))


def _state_fields(screen: sweeps.Screen, rows: list[dict], tunnel: bool) -> dict:
    fields = {}
    for name, (attribute, scale) in field_map(TrimResponse, analysis.TRIM_STATE_FIELDS).items():
        if tunnel and name in analysis.FREE_FLIGHT_ONLY:
            fields[name] = None
        else:
            fields[name] = screen.values(np.array([row[attribute] for row in rows], dtype=float), scale, name)
    return fields
