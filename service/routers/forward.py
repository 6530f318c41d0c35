"""Forward flight: Glauert's momentum inflow with the linear inflow models, and helicopter power and performance by
the energy method (notes §2.8–2.9, §2.13–2.14)."""

from __future__ import annotations

import math

import numpy as np
from fastapi import Query, Request

from rotor_engine import atmosphere
from rotor_engine.errors import RotorEngineError
from rotor_engine.forward import analysis
from rotor_engine.forward import performance as energy
from rotor_engine.inflow import glauert, linear
from rotor_engine.rotor import Rotor

from .. import convert, sweeps
from ..config import settings_of
from ..errors import FieldProblem, ProblemError
from ..execution import compute
from ..http.routing import topic_router
from ..rotor_cache import RotorCache, rotors_of
from ..schemas.common import AtmosphereSpec
from ..schemas.forward import (
    HelicopterSpec,
    InflowRequest,
    InflowResponse,
    PerformanceRequest,
    PerformanceResponse,
    PowerRequest,
    PowerResponse,
)
from ..units import UNITS_QUERY_DESCRIPTION, UnitSystem

UNITS = Query("si", description=UNITS_QUERY_DESCRIPTION)
router = topic_router("forward flight", "/v1/forward")

#: What each engine flag means, for the answers' warnings (each warning is led by its code).
WARNING_TEXTS = {
    glauert.MOMENTUM_NONUNIQUE: "several momentum roots at some points (μ ≤ 0.43869√C_T in descent): the largest "
    "is primary; momentum theory does not hold there (vortex ring, turbulent wake): use the descent endpoints",
    glauert.WAKE_SKEW_ABOVE_90: "net upflow through the disk at some points (λ < 0, wake skew above 90°)",
    glauert.NOT_CONVERGED: "Newton's iteration did not converge at some points (see converged)",
    linear.WAKE_SKEW_REVERSED: "the linear inflow models were fitted for wake skew angles up to 90°: k_x and k_y "
    "are extrapolated at some points",
    energy.NO_LEVEL_FLIGHT: "the available power is below the least power required: no level flight",
    energy.CEILING_UNREACHABLE: "a ceiling's condition fails at sea level already: that ceiling is null",
    energy.CEILING_SEARCH_LIMIT: "a ceiling lies above the 20 km searched: that ceiling is null",
    energy.HIGH_BLADE_LOADING: "blade loading C_T/σ above 0.12 (at some point or ceiling): near retreating-blade "
    "stall, which the energy method ignores",
    energy.PROFILE_FIT_RANGE: "advance ratio above 0.4: the profile-power factor and the simple induced power are "
    "strained",
    energy.COMPRESSIBILITY: "advancing-tip Mach number (1 + μ)ΩR/c above 0.9: compressibility is not modelled",
    energy.SPEED_SEARCH_LIMIT: "a speed search reached μ = 1: that speed is null or the search limit",
}
#: Engine Helicopter arguments → the request field that carries them.
HELICOPTER_FIELDS = {
    "radius": "helicopter.main_rotor.radius",
    "solidity": "helicopter.main_rotor.chord",
    "tip_speed": "helicopter.main_rotor.tip_speed",
    "profile_drag_coefficient": "helicopter.main_rotor.airfoil",
    "available_power_sea_level": "helicopter.available_power",
}


def warnings(codes) -> list[str]:
    """Engine flags → the answer's warnings, once each, in order."""
    return [f"{code}: {WARNING_TEXTS[code]}" if code in WARNING_TEXTS else code for code in dict.fromkeys(codes)]


# --- the helicopter block ------------------------------------------------------------------------------------------


def engine_helicopter(spec: HelicopterSpec, airfoils: dict | None, cache: RotorCache) -> tuple[energy.Helicopter, str]:
    """The engine helicopter of a helicopter block (σ from the main rotor's geometry, C_d0 from its airfoil), and
    how C_d0 was found (for the answer's models); errors name the block's fields."""
    rotor = _main_rotor(spec, airfoils, cache)
    options = {
        name: getattr(spec, name)
        for name in (
            "induced_power_factor",
            "flat_plate_area",
            "profile_model",
            "tail_rotor_power_fraction",
            "transmission_efficiency",
            "power_lapse_exponent",
        )
    }
    try:
        helicopter = energy.Helicopter.from_rotor(
            rotor, spec.tip_speed, spec.gross_weight, available_power_sea_level=spec.available_power, **options
        )
    except RotorEngineError as error:
        if error.parameter:
            error.parameter = HELICOPTER_FIELDS.get(error.parameter, f"helicopter.{error.parameter}")
        raise
    return helicopter, analysis.profile_drag_note(rotor, helicopter.profile_drag_coefficient)


def _main_rotor(spec: HelicopterSpec, airfoils: dict | None, cache: RotorCache) -> Rotor:
    """convert.rotor, with its errors moved from ``rotor`` to the block's ``helicopter.main_rotor``."""
    try:
        return convert.rotor(spec.main_rotor, airfoils, cache)
    except ProblemError as error:
        moved = [FieldProblem(field=_moved(p.field), reason=p.reason) for p in error.errors]
        raise ProblemError(
            error.status, error.title, "; ".join(f"{p.field}: {p.reason}" for p in moved), slug=error.slug, errors=moved
        ) from None
    except RotorEngineError as error:
        error.parameter = f"helicopter.main_rotor.{error.parameter}" if error.parameter else None
        raise


def _moved(field: str) -> str:
    return "helicopter.main_" + field if field == "rotor" or field.startswith("rotor.") else field


def _helicopter_answer(helicopter: energy.Helicopter, air) -> dict:
    return {
        "weight": helicopter.weight,
        "tip_speed": helicopter.tip_speed,
        "solidity": helicopter.solidity,
        "profile_drag_coefficient": helicopter.profile_drag_coefficient,
        "atmosphere": convert.atmosphere_out(air),
    }


# --- POST /v1/forward/inflow ---------------------------------------------------------------------------------------

_DEG = convert.DEGREES
_MOMENTUM_FIELDS = {
    "inflow_ratio": ("inflow_ratio", 1.0),
    "induced_inflow_ratio": ("induced_inflow_ratio", 1.0),
    "wake_skew_angle": ("wake_skew", _DEG),
    "residual": ("residual", 1.0),
}
_GRADIENT_FIELDS = {"kx": ("kx", 1.0), "ky": ("ky", 1.0)}


@router.post("/inflow", response_model=InflowResponse, summary="Glauert momentum inflow and linear inflow gradients")
async def forward_inflow(body: InflowRequest, request: Request, units: UnitSystem = UNITS) -> InflowResponse:
    """Glauert's momentum inflow λ for any advance ratio and disk angle, every momentum root where there are
    several, the wake skew angle and the inflow gradients k_x, k_y of a linear inflow model (notes §2.8–2.9)."""
    settings = settings_of(request)
    points, sweep = convert.check_sweep(
        settings.max_sweep_points, ct=body.ct, advance_ratio=body.advance_ratio, disk_angle=body.disk_angle
    )
    screen = sweeps.screen(points, sweep)
    ct, mu, degrees = (screen.select(value) for value in (body.ct, body.advance_ratio, body.disk_angle))
    alpha = np.radians(degrees)
    found = await compute(
        settings, points, analysis.momentum_inflow, ct, mu, alpha, body.induced_power_factor, body.inflow_model
    )
    momentum = found.result
    roots, unique = _root_lists(momentum.roots, sweep)
    return convert.finish(
        InflowResponse(
            **screen.answer(),
            **screen.fields(momentum, _MOMENTUM_FIELDS),
            **screen.fields(found.quantities["gradients"], _GRADIENT_FIELDS),
            ct=screen.values(ct),
            advance_ratio=screen.values(mu),
            disk_angle=screen.values(degrees),
            climb_inflow_ratio=screen.values(found.quantities["climb_inflow_ratio"]),
            roots=screen.spread(roots),
            momentum_unique=screen.labels(unique),
            converged=screen.labels(found.converged),
            iterations=found.iterations,
            models=found.notes,
            warnings=warnings(found.flags),
        ),
        units,
    )


def _root_lists(roots, sweep: bool) -> tuple[list[list[float]], np.ndarray]:
    """Each point's momentum roots (the engine pads a sweep's rows with NaN), and whether it has only one."""
    array = np.asarray(roots, dtype=float).reshape(-1 if sweep else 1, np.shape(roots)[-1])
    found = np.isfinite(array)
    rows = array.tolist()
    for index in np.flatnonzero(~found.all(axis=1)).tolist():
        rows[index] = [root for root in rows[index] if math.isfinite(root)]
    return rows, found.sum(axis=1) == 1


# --- POST /v1/forward/power ----------------------------------------------------------------------------------------

_POWER_FIELDS = {
    name: (name, 1.0)
    for name in (
        "advance_ratio",
        "ct",
        "blade_loading",
        "induced_velocity",
        "induced_power",
        "profile_power",
        "parasite_power",
        "climb_power",
        "main_rotor_power",
        "required_power",
    )
}


@router.post("/power", response_model=PowerResponse, summary="Power required in forward flight (energy method)")
async def forward_power(body: PowerRequest, request: Request, units: UnitSystem = UNITS) -> PowerResponse:
    """Induced, profile, parasite and climb power and the power required, per airspeed (notes §2.13)."""
    settings = settings_of(request)
    points, sweep = convert.check_sweep(settings.max_sweep_points, speed=body.speed, climb_rate=body.climb_rate)
    checks = analysis.energy_method_checks(body.speed, body.climb_rate)
    screen = sweeps.screen(points, sweep, sweeps.engine_checks(checks, {"climb_rate": np.asarray(body.climb_rate,
                                                                                                 dtype=float)}))
    air = convert.air_state(body.atmosphere)
    helicopter, profile_drag = engine_helicopter(body.helicopter, body.airfoils, rotors_of(request))
    speed, climb_rate = screen.select(body.speed), screen.select(body.climb_rate)
    found = await compute(
        settings,
        points,
        analysis.power_required,
        helicopter,
        speed,
        air.density,
        climb_rate,
        speed_of_sound=air.speed_of_sound,
        profile_drag=profile_drag,
    )
    return convert.finish(
        PowerResponse(
            **screen.answer(),
            **screen.fields(found.result, _POWER_FIELDS),
            **_helicopter_answer(helicopter, air),
            speed=screen.values(speed),
            climb_rate=screen.values(climb_rate),
            models=found.notes,
            warnings=warnings(found.flags),
        ),
        units,
    )


# --- POST /v1/forward/performance ----------------------------------------------------------------------------------

_PERFORMANCE_FIELDS = {
    name: (name, 1.0)
    for name in ("hover_power", "best_endurance_speed", "best_endurance_power", "best_range_speed", "best_range_power")
}
#: Answers that need the available power (null without it; NaN, where the engine flags no solution, is null too).
_POWER_LIMITED = ("available_power", "max_speed", "max_rate_of_climb", "max_rate_of_climb_speed")
_CEILINGS = (
    "hover_ceiling",
    "absolute_ceiling",
    "service_ceiling",
    "absolute_ceiling_speed",
    "service_ceiling_speed",
    "hover_ceiling_blade_loading",
    "absolute_ceiling_blade_loading",
    "service_ceiling_blade_loading",
)


@router.post("/performance", response_model=PerformanceResponse, summary="Helicopter performance (energy method)")
async def forward_performance(
    body: PerformanceRequest, request: Request, units: UnitSystem = UNITS
) -> PerformanceResponse:
    """Hover power, best endurance and best range speeds, maximum speed, best climb and the hover, absolute and
    service ceilings of a helicopter (notes §2.13–2.14)."""
    settings = settings_of(request)
    air = convert.air_state(body.atmosphere)
    altitude, offset, air_note = _standard_air(body.atmosphere, air)
    helicopter, profile_drag = engine_helicopter(body.helicopter, body.airfoils, rotors_of(request))
    # each speed search scans SPEED_GRID_POINTS speeds, and every ceiling repeats them: a sweep's work
    found = await compute(settings, energy.SPEED_GRID_POINTS, analysis.performance, helicopter, altitude, offset,
                          profile_drag=profile_drag, atmosphere_note=air_note)
    result = found.result
    return convert.finish(
        PerformanceResponse(
            **convert.fields(result, False, _PERFORMANCE_FIELDS),
            **{name: _defined(getattr(result, name)) for name in _POWER_LIMITED},
            **{name: _defined(getattr(result.ceilings, name, None)) for name in _CEILINGS},
            **_helicopter_answer(helicopter, air),
            models=found.notes,
            warnings=warnings(found.flags),
        ),
        units,
    )


def _defined(value) -> float | None:
    """A result that may be absent (no available power) or undefined (NaN where the engine flags no solution)."""
    return None if value is None or not math.isfinite(value) else float(value)


def _standard_air(spec: AtmosphereSpec | None, air: atmosphere.AirState) -> tuple[float, float, str]:
    """The ISA altitude and temperature offset of the request's air, and how they were found."""
    if spec is not None and spec.pressure_altitude is not None:
        offset = spec.outside_air_temperature - atmosphere.isa(spec.pressure_altitude).temperature
        return spec.pressure_altitude, offset, "the ISA altitude of the pressure altitude, ΔT = OAT − T_ISA"
    if spec is not None and spec.density is not None:
        if air.density_altitude is None:
            raise ProblemError.invalid_field(
                "atmosphere.density", "the density lies outside the standard atmosphere: give an altitude"
            )
        return air.density_altitude, 0.0, "the density's ISA altitude (the density altitude), ΔT = 0"
    altitude, offset = (0.0, 0.0) if spec is None else (spec.altitude or 0.0, spec.temperature_offset or 0.0)
    return altitude, offset, "ICAO standard atmosphere at the geometric altitude, ISA + ΔT"
