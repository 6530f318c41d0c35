"""Trim: propulsive (free-flight) trim of a single-main-rotor helicopter per airspeed, and wind-tunnel trim of its
rotor (notes ch. 4)."""

from __future__ import annotations

import math

import numpy as np
from fastapi import Query, Request

from rotor_engine.errors import OutsideValidityError, RotorEngineError
from rotor_engine.forward import trim as engine
from rotor_engine.forward.closed_form import BladeProperties
from rotor_engine.inflow import linear
from rotor_engine.rotor import REFERENCE_STATION, Rotor

from .. import convert, cost, sweeps
from ..config import settings_of
from ..errors import FieldProblem, ProblemError
from ..execution import answer
from ..http.routing import topic_router
from ..rotor_cache import RotorCache
from ..schemas.trim import TrimHelicopterSpec, TrimRequest, TrimResponse
from ..units import UNITS_QUERY_DESCRIPTION, UnitSystem
from .forward import _main_rotor
from .forward_rotor import (
    FlapValues,
    closed_form_blade,
    field_map,
    flap_values,
    model_notes,
    stall_angle,
    table_warnings,
    tip_mach,
    warnings,
)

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
#: Per-point answers of a trim, as the engine's free-flight result names them (SI, radians).
_STATE_FIELDS = ("speed", "flight_path_angle", "shaft_angle", "fuselage_pitch", "roll_angle", "collective",
                 "collective_root", "theta_1c", "theta_1s", "beta_0", "beta_1c", "beta_1s", "tip_path_plane_angle",
                 "inflow_ratio", "advance_ratio", "ct", "ch", "cy", "main_rotor_power", "required_power",
                 "tail_rotor_thrust")
#: Of these, the ones a wind-tunnel trim has no value for.
_FREE_FLIGHT_ONLY = ("flight_path_angle", "fuselage_pitch", "roll_angle", "tail_rotor_thrust")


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
    values = flap_values(spec.main_rotor, rotor, air.density, MAIN_ROTOR)
    blade = closed_form_blade(rotor, values, MAIN_ROTOR) if body.method == "closed_form" else _blade(rotor, values)
    speed = np.broadcast_to(np.asarray(body.speed, dtype=float), (points,))
    screen = sweeps.screen(points, sweep, _climb_checks(body, speed))
    rows, failures = _trims(body, blade, rotor, air, speed[screen.valid], sweep)
    screen = _without(screen, failures, speed)
    return convert.finish(
        TrimResponse(
            **screen.answer(),
            **_state_fields(screen, rows, body.trim == "wind_tunnel"),
            residuals=screen.spread([row["residuals"] for row in rows]),
            iterations=screen.spread([row["iterations"] for row in rows]),
            converged=screen.spread([row["converged"] for row in rows]),
            flags=screen.spread([row["flags"] for row in rows]),
            warnings=warnings(code for row in rows for code in row["flags"])
            + table_warnings(body.method, rotor.airfoil, air),
            models=_models(body, rotor, spec),
            atmosphere=convert.atmosphere_out(air),
            weight=spec.gross_weight,
            tip_speed=spec.tip_speed,
            solidity=rotor.solidity,
            lock_number=values.lock_number,
            flap_frequency=values.flap_frequency,
        ),
        units,
    )


def _blade(rotor: Rotor, values: FlapValues) -> BladeProperties:
    """The blade the trim starts from when the numerical model carries any rotor: its solidity, lift slope and the
    linear twist with the same pitch at the root and at 0.75R (the closed forms' drag is not used)."""
    twist = (rotor.twist(REFERENCE_STATION) - rotor.twist(0.0)) / REFERENCE_STATION
    return BladeProperties(solidity=rotor.solidity, lift_slope=float(rotor.airfoil.lift_curve_slope),
                           twist=float(twist), lock_number=values.lock_number, flap_frequency=values.flap_frequency,
                           pitch_flap_coupling=values.pitch_flap_coupling)


def _climb_checks(body: TrimRequest, speed: np.ndarray) -> list[sweeps.Check]:
    if body.climb_rate is None:
        return []
    reason = f"the speed along the path must be at least |climb_rate| = {abs(body.climb_rate):g} m/s"
    return [sweeps.Check("speed", speed, speed < abs(body.climb_rate), reason)]


def _engine_helicopter(spec: TrimHelicopterSpec, blade: BladeProperties, rotor: Rotor) -> engine.TrimHelicopter:
    radius = rotor.radius
    tail = None if spec.tail_rotor is None else engine.TailRotor(spec.tail_rotor.arm / radius,
                                                                  spec.tail_rotor.height / radius)
    return engine.TrimHelicopter(
        blade=blade, weight=spec.gross_weight, radius=radius, tip_speed=spec.tip_speed,
        flat_plate_area=spec.flat_plate_area, induced_power_factor=spec.induced_power_factor,
        hub_height=spec.hub_height / radius, cg_forward=spec.cg.forward / radius, cg_lateral=spec.cg.lateral / radius,
        tail_rotor=tail, tail_rotor_power_fraction=spec.tail_rotor_power_fraction,
        transmission_efficiency=spec.transmission_efficiency,
    )


def _model_options(body: TrimRequest, rotor: Rotor, air) -> dict:
    """The rotor model of the trim and its options."""
    options = {"rotor_model": body.method, "stall_angle": stall_angle(rotor)}
    if body.method == "numerical":
        mach = tip_mach(body.helicopter.tip_speed, air)
        options["model_options"] = {**body.numerical_options(), "rotor": rotor, "tip_mach": mach}
    return options


def _trims(body: TrimRequest, blade: BladeProperties, rotor: Rotor, air, speeds: np.ndarray, sweep: bool):
    """The trimmed states of the valid speeds, as answer rows, and the speeds that did not trim: (position among
    the valid speeds, reason). A single speed that does not trim is a 422."""
    try:
        if body.trim == "wind_tunnel":
            return _wind_tunnel(body, blade, rotor, air, speeds, sweep)
        return _free_flight(body, blade, rotor, air, speeds, sweep)
    except RotorEngineError as error:
        error.parameter = TRIM_FIELDS.get(error.parameter, error.parameter)
        raise


def _free_flight(body, blade, rotor, air, speeds, sweep: bool):
    helicopter = _engine_helicopter(body.helicopter, blade, rotor)
    options = {**_model_options(body, rotor, air), "speed_of_sound": air.speed_of_sound}
    if body.climb_rate is not None:
        options["climb_rate"] = body.climb_rate
    elif body.flight_path_angle is not None:
        options["flight_path_angle"] = math.radians(body.flight_path_angle)
    if not sweep:
        return [_free_flight_row(_single(engine.trim, helicopter, float(speeds[0]), air.density, **options))], []
    found = engine.trim_sweep(helicopter, speeds, air.density, **options)
    points, failures = list(found.points), list(found.failures)
    rows, failed = [], []
    for index, speed in enumerate(speeds.tolist()):  # the sweep keeps the order: points and failures interleave
        if failures and failures[0].speed == speed and not (points and points[0].speed == speed):
            failure = failures.pop(0)
            failed.append((index, failure_reason(failure.message, failure.residuals)))
        else:
            rows.append(_free_flight_row(points.pop(0)))
    return rows, failed


def _free_flight_row(result: engine.TrimResult) -> dict:
    return {**{name: getattr(result, name) for name in _STATE_FIELDS}, "residuals": list(result.residuals),
            "iterations": result.iterations, "converged": result.converged, "flags": list(result.warnings)}


def _wind_tunnel(body, blade, rotor, air, speeds, sweep: bool):
    spec = body.helicopter
    alpha = math.radians(body.shaft_angle)
    force_scale = air.density * math.pi * rotor.radius**2 * spec.tip_speed**2  # ρA(ΩR)²
    options = {**_model_options(body, rotor, air), "target": body.wind_tunnel_target,
               "induced_power_factor": spec.induced_power_factor}
    rows, failed = [], []
    for index, speed in enumerate(speeds.tolist()):
        mu = speed * math.cos(alpha) / spec.tip_speed  # μ = V cos α/ΩR
        args = (blade, mu, alpha, spec.gross_weight / force_scale)  # C_T target C_W
        if not sweep:
            found = _single(engine.trim_wind_tunnel, *args, **options)
        else:
            try:
                found = engine.trim_wind_tunnel(*args, **options)
            except (engine.TrimNotConvergedError, OutsideValidityError) as error:
                failed.append((index, failure_reason(error.message, getattr(error, "residuals", ()))))
                continue
        rows.append(_wind_tunnel_row(found, speed, alpha, mu, force_scale * spec.tip_speed, spec))
    return rows, failed


def _wind_tunnel_row(result: engine.WindTunnelTrimResult, speed, alpha, mu, power_scale, spec) -> dict:
    rotor = result.rotor
    power = float(rotor.cq) * power_scale  # P_MR = C_Qρ A(ΩR)³
    state = {name: float(getattr(rotor, name)) for name in ("beta_0", "beta_1c", "beta_1s", "ct", "ch", "cy")}
    return {
        **dict.fromkeys(_FREE_FLIGHT_ONLY), **state, "speed": speed, "shaft_angle": alpha, "advance_ratio": mu,
        "tip_path_plane_angle": alpha + state["beta_1c"], "main_rotor_power": power,
        "required_power": (1.0 + spec.tail_rotor_power_fraction) * power / spec.transmission_efficiency,
        **{name: getattr(result, name) for name in ("collective", "collective_root", "theta_1c", "theta_1s",
                                                    "inflow_ratio", "iterations", "converged")},
        "residuals": list(result.residuals), "flags": list(result.warnings),
    }


def _single(function, *args, **kwargs):
    """One trim; one that does not converge is a 422 whose detail carries the residuals."""
    try:
        return function(*args, **kwargs)
    except engine.TrimNotConvergedError as error:
        reason = failure_reason(error.message, error.residuals)
        raise ProblemError(422, "Solver did not converge", f"speed: {reason}", slug="not-converged",
                           errors=[FieldProblem(field="speed", reason=reason)]) from None


def failure_reason(message: str, residuals) -> str:
    """Why a trim failed, with its residuals where the solver stopped."""
    if not residuals:
        return message
    return f"{message}; residuals where the solver stopped: [{', '.join(f'{r:.3g}' for r in residuals)}]"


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
    for name, (attribute, scale) in field_map(TrimResponse, _STATE_FIELDS).items():
        if tunnel and name in _FREE_FLIGHT_ONLY:
            fields[name] = None
        else:
            fields[name] = screen.values(np.array([row[attribute] for row in rows], dtype=float), scale, name)
    return fields


def _models(body: TrimRequest, rotor: Rotor, spec: TrimHelicopterSpec) -> dict[str, str]:
    kappa = spec.induced_power_factor
    if body.trim == "wind_tunnel":
        target = "β₁c = β₁s = 0" if body.wind_tunnel_target == "zero_flapping" else "C_Mx = C_My = 0"
        trim_note = (f"wind-tunnel trim (notes ch. 4): at the prescribed shaft angle and μ = V cos α/ΩR, the controls "
                     f"and λ giving C_T = W/(ρA(ΩR)²) with {target}")
    else:
        tail = ", the side force (tail rotor)" if spec.tail_rotor is not None else ""
        trim_note = ("propulsive trim (notes §4.1): forces along and normal to the flight path, pitching and rolling "
                     f"moments about the c.g., the momentum inflow{tail}; speeds by continuation in the given order")
    return {
        "trim": f"{trim_note}; scipy.optimize.root (hybr), accepted at ‖R‖∞ < {engine.TRIM_TOLERANCE:g}",
        **model_notes(body, stall_angle(rotor)),
        "inflow": f"Glauert's momentum inflow on the disk (tip-path plane), λ_i = κC_T/(2√(μ² + (λ_c + λ_i/κ)²)), "
        f"κ = {kappa:g}; distribution: {linear.LINEAR_INFLOW_MODELS[body.inflow_model].reference}",
        "airframe": f"fuselage drag ½ρV²f along the flight path (f = {spec.flat_plate_area:g} m²), no fuselage lift "
        "or moments; tail-rotor thrust T_TR = Q/ℓ toward ψ = 90°, its power k_TR P_MR; P_req = (1 + k_TR)P_MR/η_m",
    }
