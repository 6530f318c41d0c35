"""Axial flight: momentum theory and uniform-inflow blade element theory (hover and climb)."""

from __future__ import annotations

import math

import numpy as np
from fastapi import Query, Request

from rotor_engine.axial import analysis

from .. import convert, cost, sweeps
from ..adapter import fill
from ..config import settings_of
from ..execution import answer
from ..http.routing import topic_router
from ..rotor_cache import RotorCache
from ..schemas.axial import (
    BemtDistribution,
    BemtRequest,
    BemtResponse,
    BladeElementRequest,
    BladeElementResponse,
    ClimbRequest,
    ClimbResponse,
    MomentumRequest,
    MomentumResponse,
)
from ..units import UNITS_QUERY_DESCRIPTION, UnitSystem

UNITS = Query("si", description=UNITS_QUERY_DESCRIPTION)
router = topic_router("axial flight", "/v1/axial")


def _common(found: analysis.Analysis, air, ignored: list[str] = ()) -> dict:
    """The answer's models, warnings (with those for inputs the analysis ignores) and air."""
    warnings = list(found.warnings) + list(ignored)
    return {"models": found.notes, "warnings": warnings, "atmosphere": convert.atmosphere_out(air)}


def _operating_points(settings, body: BladeElementRequest | BemtRequest) -> tuple[int, bool]:
    """Point count and sweep flag of an analysis set by one of collective, thrust or ct, and a climb rate."""
    operating = {"collective": body.collective, "thrust": body.thrust, "ct": body.ct, "climb_rate": body.climb_rate}
    return convert.check_sweep(settings.max_sweep_points, **operating)


@router.post("/momentum", response_model=MomentumResponse, summary="Momentum theory from climb to deep descent")
async def axial_momentum(body: MomentumRequest, request: Request, units: UnitSystem = UNITS) -> MomentumResponse:
    """Actuator-disk induced velocity, power and loadings in every axial flight state, with the state and
    whether momentum theory holds there (notes §1.1, §2.3, §2.5.3)."""
    settings = settings_of(request)
    points, sweep = convert.check_sweep(settings.max_sweep_points, thrust=body.thrust, climb_rate=body.climb_rate)
    return await answer(request, cost.momentum(body, points, MomentumResponse), _momentum, body, sweep, units)


def _momentum(body: MomentumRequest, sweep: bool, units: UnitSystem, rotors: RotorCache) -> MomentumResponse:
    air = convert.air_state(body.atmosphere)
    found = analysis.axial_momentum(
        body.thrust,
        body.radius,
        air.density,
        body.climb_rate,
        body.induced_velocity_model,
        body.omega,
        body.induced_power_factor,
    )
    states, performance = found.result.states, found.result.performance
    optional = {"ct": None, "inflow_ratio": None}
    if body.omega is not None:
        optional = convert.fields(
            performance, sweep, {"ct": ("thrust_coefficient", 1.0), "inflow_ratio": ("inflow_ratio", 1.0)}
        )
    given = {
        **optional,
        "far_wake_velocity": convert.nullable(performance.far_wake_velocity, sweep, states.momentum_valid),
        "power_loading": convert.nullable(performance.power_loading, sweep, performance.power > 0),
        "flight_state": convert.labels(states.flight_state, sweep),
        "momentum_valid": convert.labels(states.momentum_valid, sweep),
        "branch": convert.labels(states.branch, sweep),
        "disk_area": found.quantities["disk_area"],
    }
    points = np.size(performance.thrust)  # every axial state has an answer: no point lies outside validity
    answer = fill(MomentumResponse, (performance, states), sweep, **given, **sweeps.screen(points, sweep).answer(),
                  **_common(found, air))
    return convert.finish(MomentumResponse(**answer), units)


@router.post(
    "/blade-element",
    response_model=BladeElementResponse,
    summary="Uniform-inflow blade element theory in hover and climb",
)
async def axial_blade_element(
    body: BladeElementRequest, request: Request, units: UnitSystem = UNITS
) -> BladeElementResponse:
    """Thrust, torque, power and figure of merit with uniform inflow (notes §2.1–2.4)."""
    points, sweep = _operating_points(settings_of(request), body)
    return await answer(request, cost.blade_element(body, points, BladeElementResponse), _blade_element, body, sweep,
                        units)


def _blade_element(body: BladeElementRequest, sweep: bool, units: UnitSystem, rotors: RotorCache
                   ) -> BladeElementResponse:
    air = convert.air_state(body.atmosphere)
    rotor = convert.rotor(body.rotor, body.airfoils, rotors)
    omega = convert.omega(body.rotor)
    points, operating = _points(body)
    collective = None if body.collective is None else convert.radians(body.collective)
    checks = analysis.uniform_inflow_checks(rotor, omega, climb_rate=body.climb_rate, collective=collective,
                                            tip_loss=body.tip_loss)
    screen = sweeps.screen(points, sweep, sweeps.engine_checks(checks, operating))
    found = analysis.uniform_inflow(
        rotor,
        omega,
        air.density,
        collective=None if collective is None else screen.select(_listed(collective)),
        thrust=screen.select(body.thrust),
        thrust_coefficient=screen.select(body.ct),
        climb_rate=screen.select(body.climb_rate),
        tip_loss=body.tip_loss,
        induced_power_factor=body.induced_power_factor,
        induced_velocity_model=body.induced_velocity_model,
        speed_of_sound=air.speed_of_sound,
    )
    screen = screen.after(sweeps.engine_checks(found.failures, _at(operating, screen)))
    result = found.result
    answer = fill(
        BladeElementResponse,
        result,
        sweep,
        screen=screen,
        **screen.answer(),
        climb_rate=screen.values(result.climb_inflow_ratio, omega * rotor.radius, "climb_rate"),
        figure_of_merit=screen.values(result.figure_of_merit, name="figure_of_merit", defined=~found.descending),
        flight_state=screen.labels(found.flight_state),
        momentum_valid=screen.labels(found.momentum_valid),
        **_rotor_speed(omega, rotor),
        solidity=result.solidity,
        **_common(found, air, body.rotor.ignored_inputs()),
    )
    return convert.finish(BladeElementResponse(**answer), units)


def _points(body) -> tuple[int, dict]:
    """The number of operating points and the operating variables broadcast over them, by request field (the
    values a point error reports: degrees for the collective)."""
    names = ("collective", "thrust", "ct", "climb_rate")
    given = {name: np.asarray(getattr(body, name), dtype=float) for name in names if getattr(body, name) is not None}
    arrays = np.broadcast_arrays(*given.values())
    arrays = [np.atleast_1d(a) for a in arrays]
    return arrays[0].size, dict(zip(given, arrays, strict=True))


def _at(operating: dict, screen: sweeps.Screen) -> dict:
    """The operating variables at the points the engine computed."""
    return {name: values[screen.computed] if values.size > 1 else values for name, values in operating.items()}


def _listed(value):
    """An array (a converted sweep) as the list :meth:`sweeps.Screen.select` takes; a number as it is."""
    return value.tolist() if isinstance(value, np.ndarray) else value


def _rotor_speed(omega: float, rotor) -> dict:
    """The answer's rotor speed: Ω [rad/s], ΩR [m/s] and rpm (30Ω/π)."""
    return {"omega": omega, "tip_speed": omega * rotor.radius, "rpm": omega * 30.0 / math.pi}


@router.post("/climb", response_model=ClimbResponse, summary="Vertical climb: power curve, or climb rate from power")
async def axial_climb(body: ClimbRequest, request: Request, units: UnitSystem = UNITS) -> ClimbResponse:
    """Power versus climb rate, or climb rate from excess power by the notes' small-climb approximation
    and by exact momentum theory side by side (notes §2.3)."""
    settings = settings_of(request)
    operating = body.climb_rate if body.climb_rate is not None else body.excess_power
    name = "climb_rate" if body.climb_rate is not None else "excess_power"
    points, sweep = convert.check_sweep(settings.max_sweep_points, **{name: operating})
    return await answer(request, cost.climb(body, points, ClimbResponse), _climb, body, sweep, units)


def _climb(body: ClimbRequest, sweep: bool, units: UnitSystem, rotors: RotorCache) -> ClimbResponse:
    air = convert.air_state(body.atmosphere)
    rotor = None if body.rotor is None else convert.rotor(body.rotor, body.airfoils, rotors)
    found = analysis.vertical_climb(
        body.weight,
        body.radius,
        air.density,
        body.induced_power_factor,
        climb_rate=body.climb_rate,
        excess_power=body.excess_power,
        rotor=rotor,
        omega=None if rotor is None else convert.omega(body.rotor),
        profile_power=body.profile_power,
    )
    result = found.result
    hover = float(result.hover_induced_velocity.reshape(-1)[0])
    if body.excess_power is not None:
        nulls = dict.fromkeys(("power", "induced_power", "climb_power", "profile_power", "hover_power"))
        given = {
            "small_climb_valid": result.small_climb_valid.tolist() if sweep else bool(result.small_climb_valid),
            "excess_power": body.excess_power,
            **nulls,
        }
    else:
        given = dict.fromkeys(("small_climb_rate", "relative_difference", "small_climb_valid"))
    ignored = [] if body.rotor is None else body.rotor.ignored_inputs()
    points = np.size(result.induced_velocity)  # every climb rate and excess power has an answer
    answer = fill(ClimbResponse, result, sweep, hover_induced_velocity=hover, **given,
                  **sweeps.screen(points, sweep).answer(), **_common(found, air, ignored))
    return convert.finish(ClimbResponse(**answer), units)


@router.post("/bemt", response_model=BemtResponse, summary="Blade element momentum theory in hover and climb")
async def axial_bemt(body: BemtRequest, request: Request, units: UnitSystem = UNITS) -> BemtResponse:
    """Radial inflow from the annulus balance with Prandtl tip loss; totals, spanwise loads and convergence
    (notes §2.4–2.5). A thrust or ct target trims the collective."""
    settings = settings_of(request)
    points, sweep = _operating_points(settings, body)
    estimate = cost.bemt(settings, body, points, BemtResponse, BemtDistribution)
    return await answer(request, estimate, _bemt, body, sweep, units)


def _bemt(body: BemtRequest, sweep: bool, units: UnitSystem, rotors: RotorCache) -> BemtResponse:
    air = convert.air_state(body.atmosphere)
    rotor = convert.rotor(body.rotor, body.airfoils, rotors)
    omega = convert.omega(body.rotor)
    points, operating = _points(body)
    collective = None if body.collective is None else convert.radians(body.collective)
    checks = analysis.bemt_checks(rotor, omega, climb_rate=body.climb_rate, collective=collective,
                                  root_loss=body.root_loss, stations=body.stations, spacing=body.station_spacing)
    screen = sweeps.screen(points, sweep, sweeps.engine_checks(checks, operating))
    found = analysis.bemt(
        rotor,
        omega,
        air.density,
        climb_rate=screen.select(body.climb_rate),
        collective=None if collective is None else screen.select(_listed(collective)),
        thrust=screen.select(body.thrust),
        thrust_coefficient=screen.select(body.ct),
        stations=body.stations,
        spacing=body.station_spacing,
        tip_loss=body.tip_loss,
        root_loss=body.root_loss,
        induced_velocity_model=body.induced_velocity_model,
        speed_of_sound=air.speed_of_sound,
        dynamic_viscosity=air.dynamic_viscosity,
    )
    screen = screen.after(sweeps.engine_checks(found.failures, _at(operating, screen)))
    result = found.result
    distribution = None
    if body.include_distribution:
        distribution = _bemt_distribution(result.stations, bool(np.any(found.descending)), screen, air)
    ideal = {name: screen.values(getattr(result, name), name=name, defined=np.isfinite(getattr(result, name)))
             for name in _IDEAL}
    answer = fill(
        BemtResponse,
        result,
        sweep,
        screen=screen,
        **screen.answer(),
        flight_state=screen.labels(found.flight_state),
        momentum_valid=screen.labels(found.momentum_valid),
        **ideal,
        climb_rate=screen.values(result.climb_inflow_ratio, omega * rotor.radius, "climb_rate"),
        converged=screen.labels(result.converged),
        iterations=result.iterations,
        solidity=result.solidity,
        **_rotor_speed(omega, rotor),
        distribution=distribution,
        **_common(found, air, body.rotor.ignored_inputs()),
    )
    return convert.finish(BemtResponse(**answer), units)


#: Measures of a rotor's efficiency that the descent solver leaves undefined (NaN there: null).
_IDEAL = ("figure_of_merit", "induced_power_factor")
#: Distribution fields → the stations' attribute and scale.
_STATION_FIELDS = {
    "x": ("x", 1.0),
    "inflow_ratio": ("inflow_ratio", 1.0),
    "inflow_angle": ("inflow_angle", convert.DEGREES),
    "angle_of_attack": ("angle_of_attack", convert.DEGREES),
    "lift_coefficient": ("lift_coefficient", 1.0),
    "drag_coefficient": ("drag_coefficient", 1.0),
    "tip_loss_factor": ("tip_loss_factor", 1.0),
    "dct_dx": ("dct_dx", 1.0),
    "dcq_dx": ("dcq_dx", 1.0),
    "r": ("radius", 1.0),
    "dt_dr": ("thrust_per_length", 1.0),
    "dq_dr": ("torque_per_length", 1.0),
    "velocity": ("velocity", 1.0),
    "chord": ("chord", 1.0),
}


def _bemt_distribution(stations, descending: bool, screen: sweeps.Screen, air) -> BemtDistribution:
    rows = {name: screen.rows(getattr(stations, attribute), scale, name)
            for name, (attribute, scale) in _STATION_FIELDS.items()}
    labels = ("stalled", "negative_inflow", "momentum_valid", "flight_state") if descending else ("stalled",)
    flags = {name: screen.rows(getattr(stations, name)) for name in labels}
    section = {
        "mach_number": None if air.speed_of_sound is None else screen.rows(stations.mach_number, 1.0, "mach_number"),
        "reynolds_number": None if air.dynamic_viscosity is None
        else screen.rows(stations.reynolds_number, 1.0, "reynolds_number"),
    }
    return BemtDistribution(**rows, **flags, **section)
