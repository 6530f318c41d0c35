"""Axial flight: momentum theory and uniform-inflow blade element theory (hover and climb)."""

from __future__ import annotations

import math

import numpy as np
from fastapi import Query, Request

from rotor_engine.axial import bemt, bemt_descent, blade_element, climb
from rotor_engine.errors import RotorEngineError
from rotor_engine.inflow import induced_velocity, momentum
from rotor_engine.rotor import Rotor

from .. import convert
from ..config import settings_of
from ..errors import ProblemError
from ..execution import compute
from ..http.routing import topic_router
from ..rotor_cache import rotors_of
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

_MOMENTUM_FIELDS = {
    name: (name, 1.0)
    for name in (
        "thrust",
        "climb_rate",
        "induced_velocity",
        "hover_induced_velocity",
        "mass_flow",
        "induced_power",
        "climb_power",
        "ideal_power",
        "power",
        "disk_loading",
    )
}
_STATE_FIELDS = {name: (name, 1.0) for name in ("climb_ratio", "induced_velocity_ratio")}

_DEG = convert.DEGREES
#: Rotor coefficients under the names engineers write them, shared by the blade-element and BEMT answers.
_ROTOR_COEFFICIENTS = {
    "collective": ("collective", _DEG),
    "ct": ("thrust_coefficient", 1.0),
    "cq": ("torque_coefficient", 1.0),
    "cp": ("power_coefficient", 1.0),
}
#: Rotor totals (momentum.dimensional_totals), shared likewise.
_ROTOR_TOTALS = {
    name: (name, 1.0) for name in ("thrust", "torque", "power", "induced_power", "climb_power", "profile_power")
}
_BET_FIELDS = {
    **_ROTOR_COEFFICIENTS,
    **_ROTOR_TOTALS,
    "mean_angle_of_attack": ("mean_angle_of_attack", _DEG),
    **{
        name: (name, 1.0)
        for name in (
            "ct_over_sigma",
            "mean_lift_coefficient",
            "profile_drag_coefficient",
            "inflow_ratio",
            "induced_velocity",
            "tip_loss_factor",
            "figure_of_merit",
        )
    },
}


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
    air = convert.air_state(body.atmosphere)
    result = await compute(
        settings,
        points,
        induced_velocity.axial_flight,
        body.thrust,
        body.radius,
        air.density,
        body.climb_rate,
        body.induced_velocity_model,
        body.omega,
        body.induced_power_factor,
    )
    states, performance = result.states, result.performance
    optional = {"ct": None, "inflow_ratio": None}
    if body.omega is not None:
        optional = convert.fields(
            performance, sweep, {"ct": ("thrust_coefficient", 1.0), "inflow_ratio": ("inflow_ratio", 1.0)}
        )
    model = induced_velocity.get_induced_velocity_model(body.induced_velocity_model)
    return convert.finish(
        MomentumResponse(
            **convert.fields(performance, sweep, _MOMENTUM_FIELDS),
            **convert.fields(states, sweep, _STATE_FIELDS),
            **optional,
            far_wake_velocity=convert.nullable(performance.far_wake_velocity, sweep, states.momentum_valid),
            power_loading=convert.nullable(performance.power_loading, sweep, performance.power > 0),
            flight_state=convert.labels(states.flight_state, sweep),
            momentum_valid=convert.labels(states.momentum_valid, sweep),
            branch=convert.labels(states.branch, sweep),
            disk_area=math.pi * body.radius**2,
            models={
                "induced_velocity": "momentum theory where it holds (notes §1.1, §2.3, Eq. 2.5.52); "
                f"{model.name} in the empirical region: {model.description}",
                "induced_power": "kappa times ideal induced power",
            },
            warnings=list(result.warnings),
            atmosphere=convert.atmosphere_out(air),
        ),
        units,
    )


@router.post(
    "/blade-element",
    response_model=BladeElementResponse,
    summary="Uniform-inflow blade element theory in hover and climb",
)
async def axial_blade_element(
    body: BladeElementRequest, request: Request, units: UnitSystem = UNITS
) -> BladeElementResponse:
    """Thrust, torque, power and figure of merit with uniform inflow (notes §2.1–2.4)."""
    settings = settings_of(request)
    points, sweep = _operating_points(settings, body)
    air = convert.air_state(body.atmosphere)
    rotor = convert.rotor(body.rotor, body.airfoils, rotors_of(request))
    omega = convert.omega(body.rotor)
    result = await compute(
        settings,
        points,
        blade_element.uniform_inflow_bet,
        rotor,
        omega,
        air.density,
        collective=None if body.collective is None else convert.radians(body.collective),
        thrust=body.thrust,
        thrust_coefficient=body.ct,
        climb_rate=body.climb_rate,
        tip_loss=body.tip_loss,
        induced_power_factor=body.induced_power_factor,
    )
    return convert.finish(
        BladeElementResponse(
            **convert.fields(result, sweep, _BET_FIELDS),
            climb_rate=convert.per_point(result.climb_inflow_ratio, sweep, omega * rotor.radius),
            solidity=result.solidity,
            omega=omega,
            tip_speed=omega * rotor.radius,
            models={
                "inflow": "uniform, closed by momentum theory (notes Eq. 2.2.23, 2.3.33)",
                "tip_loss": blade_element.TIP_LOSS_MODELS[body.tip_loss][1],
                "lift": "linear, C_l = a alpha (notes Eq. 2.1.4)",
                "profile_drag": "C_d0 polynomial at the mean angle of attack 6 C_T/(sigma a) (notes Eq. 2.2.27)",
            },
            warnings=list(result.warnings),
            atmosphere=convert.atmosphere_out(air),
        ),
        units,
    )


_CLIMB_POWER_FIELDS = {
    name: (name, 1.0)
    for name in (
        "climb_rate",
        "induced_velocity",
        "power",
        "induced_power",
        "climb_power",
        "profile_power",
        "hover_power",
        "excess_power",
    )
}
_CLIMB_RATE_FIELDS = {
    name: (name, 1.0) for name in ("climb_rate", "induced_velocity", "small_climb_rate", "relative_difference")
}


@router.post("/climb", response_model=ClimbResponse, summary="Vertical climb: power curve, or climb rate from power")
async def axial_climb(body: ClimbRequest, request: Request, units: UnitSystem = UNITS) -> ClimbResponse:
    """Power versus climb rate, or climb rate from excess power by the notes' small-climb approximation
    and by exact momentum theory side by side (notes §2.3)."""
    settings = settings_of(request)
    operating = body.climb_rate if body.climb_rate is not None else body.excess_power
    name = "climb_rate" if body.climb_rate is not None else "excess_power"
    points, sweep = convert.check_sweep(settings.max_sweep_points, **{name: operating})
    air = convert.air_state(body.atmosphere)
    kappa = body.induced_power_factor
    models = {
        "induced_velocity": "momentum theory in climb (notes Eq. 2.3.32)",
        "small_climb": "V_c = 2 dP/((2 - kappa) W), the notes' Eq. 2.3.34 generalised to kappa",
    }
    if body.excess_power is not None:
        result = await compute(
            settings,
            points,
            climb.climb_rate_from_excess_power,
            body.weight,
            body.radius,
            air.density,
            body.excess_power,
            kappa,
        )
        return convert.finish(
            ClimbResponse(
                **convert.fields(result, sweep, _CLIMB_RATE_FIELDS),
                small_climb_valid=result.small_climb_valid.tolist() if sweep else bool(result.small_climb_valid),
                hover_induced_velocity=float(result.hover_induced_velocity.reshape(-1)[0]),
                excess_power=body.excess_power,
                power=None,
                induced_power=None,
                climb_power=None,
                profile_power=None,
                hover_power=None,
                models=models,
                warnings=list(result.warnings),
                atmosphere=convert.atmosphere_out(air),
            ),
            units,
        )
    if body.rotor is not None:
        rotor = convert.rotor(body.rotor, body.airfoils, rotors_of(request))
        result = await compute(
            settings,
            points,
            climb.climb_power_bet,
            rotor,
            convert.omega(body.rotor),
            air.density,
            body.weight,
            body.climb_rate,
            kappa,
        )
        models["profile_power"] = "uniform-inflow BET at hover collective (notes §2.2), constant in climb"
    else:
        result = await compute(
            settings,
            points,
            climb.climb_power,
            body.weight,
            body.radius,
            air.density,
            body.climb_rate,
            kappa,
            body.profile_power,
        )
        models["profile_power"] = "given constant"
    return convert.finish(
        ClimbResponse(
            **convert.fields(result, sweep, _CLIMB_POWER_FIELDS),
            hover_induced_velocity=float(result.hover_induced_velocity.reshape(-1)[0]),
            small_climb_rate=None,
            relative_difference=None,
            small_climb_valid=None,
            models=models,
            warnings=[],
            atmosphere=convert.atmosphere_out(air),
        ),
        units,
    )


#: The BEMT solver's iteration cap per solve, and the most solves a thrust trim may take (typically ~7).
BEMT_ITERATION_CAP = 100
TRIM_SOLVES = 20

_BEMT_TOTALS = {
    **_ROTOR_COEFFICIENTS,
    **_ROTOR_TOTALS,
    **{name: (name, 1.0) for name in ("ct_over_sigma", "inflow_ratio", "residual")},
}
_BEMT_IDEAL = {name: (name, 1.0) for name in ("figure_of_merit", "induced_power_factor")}
_BEMT_DISTRIBUTION = {
    "inflow_angle": ("inflow_angle", _DEG),
    "angle_of_attack": ("angle_of_attack", _DEG),
    **{
        name: (name, 1.0)
        for name in ("x", "inflow_ratio", "lift_coefficient", "drag_coefficient", "tip_loss_factor", "dct_dx", "dcq_dx")
    },
}


@router.post("/bemt", response_model=BemtResponse, summary="Blade element momentum theory in hover and climb")
async def axial_bemt(body: BemtRequest, request: Request, units: UnitSystem = UNITS) -> BemtResponse:
    """Radial inflow from the annulus balance with Prandtl tip loss; totals, spanwise loads and convergence
    (notes §2.4–2.5). A thrust or ct target trims the collective."""
    settings = settings_of(request)
    points, sweep = _operating_points(settings, body)
    convert.check_work(settings.max_station_points, points * body.stations, "stations", "stations x operating points")
    convert.check_work(
        settings.max_work,
        points * body.stations * BEMT_ITERATION_CAP * (TRIM_SOLVES if body.collective is None else 1),
        "stations",
        "stations x operating points x iterations",
    )
    if body.include_distribution:
        convert.check_work(
            settings.max_distribution_values,
            points * body.stations,
            "include_distribution",
            "stations x operating points with the distribution returned (set it false for totals only)",
        )
    # the whole answer, JSON-ready, is built off the event loop for large sweeps
    rotor = convert.rotor(body.rotor, body.airfoils, rotors_of(request))
    return await compute(settings, points, _bemt_answer, body, rotor, sweep, units)


def _bemt_answer(body: BemtRequest, rotor: Rotor, sweep: bool, units: UnitSystem) -> dict:
    air = convert.air_state(body.atmosphere)
    omega = convert.omega(body.rotor)
    descending = bool(np.any(np.asarray(body.climb_rate) < 0))
    options = {
        "climb_rate": body.climb_rate,
        "stations": body.stations,
        "spacing": body.station_spacing,
        "tip_loss": body.tip_loss,
        "max_iterations": BEMT_ITERATION_CAP,
    }
    if descending:
        result = _bemt_in_descent(body, rotor, omega, air.density, options)
    elif body.collective is not None:
        result = bemt.bemt(
            rotor,
            omega,
            air.density,
            collective=convert.radians(body.collective),
            root_loss=body.root_loss,
            speed_of_sound=air.speed_of_sound,
            **options,
        )
    else:
        result = _bemt_trimmed(body, rotor, omega, air.density, {**options, "speed_of_sound": air.speed_of_sound})
    stations = result.stations
    distribution = None
    if body.include_distribution:
        flags = (
            {
                name: getattr(stations, name).tolist() if sweep else getattr(stations, name)[0].tolist()
                for name in ("negative_inflow", "momentum_valid", "flight_state")
            }
            if descending
            else {}
        )
        distribution = BemtDistribution(
            **convert.fields(stations, True, _BEMT_DISTRIBUTION, squeeze=not sweep),
            stalled=stations.stalled.tolist() if sweep else stations.stalled[0].tolist(),
            **flags,
        )
    ideal = {} if descending else convert.fields(result, sweep, _BEMT_IDEAL)
    states = _disk_states(result, descending, sweep)
    return convert.finish(
        BemtResponse(
            **convert.fields(result, sweep, _BEMT_TOTALS),
            **states,
            figure_of_merit=ideal.get("figure_of_merit"),
            induced_power_factor=ideal.get("induced_power_factor"),
            climb_rate=convert.per_point(result.climb_inflow_ratio, sweep, omega * rotor.radius),
            converged=convert.labels(result.converged, sweep),
            iterations=result.iterations,
            solidity=result.solidity,
            omega=omega,
            tip_speed=omega * rotor.radius,
            distribution=distribution,
            models=_bemt_models(body, result, descending),
            warnings=list(result.warnings),
            atmosphere=convert.atmosphere_out(air),
        ),
        units,
    )


def _bemt_in_descent(body: BemtRequest, rotor, omega, air_density, options):
    if body.collective is None:
        raise ProblemError.invalid_field(
            "climb_rate", "trimming to a thrust target is available in hover and climb; in descent give the collective"
        )
    if body.root_loss:
        raise ProblemError.invalid_field("root_loss", "root loss is not modelled in descent")
    return bemt_descent.bemt_descent(
        rotor,
        omega,
        air_density,
        collective=convert.radians(body.collective),
        model=body.induced_velocity_model,
        **options,
    )


def _bemt_trimmed(body: BemtRequest, rotor, omega, air_density, options):
    ct = body.ct if body.ct is not None else momentum.thrust_coefficient(body.thrust, rotor.radius, omega, air_density)
    try:
        return bemt.bemt_trim(
            rotor,
            omega,
            air_density,
            thrust_coefficient=ct,
            root_loss=body.root_loss,
            max_collective=blade_element.MAX_COLLECTIVE,
            max_trim_iterations=TRIM_SOLVES,
            **options,
        )
    except RotorEngineError as error:
        if body.thrust is not None and error.parameter == "thrust_coefficient":
            error.parameter = "thrust"
        raise


def _disk_states(result, descending: bool, sweep: bool) -> dict:
    if descending:
        return {
            "flight_state": convert.labels(result.flight_state, sweep),
            "momentum_valid": convert.labels(result.momentum_valid, sweep),
        }
    count = np.asarray(result.thrust_coefficient).size
    return {
        "flight_state": convert.labels(np.full(count, "normal_working"), sweep),
        "momentum_valid": convert.labels(np.ones(count, dtype=bool), sweep),
    }


def _bemt_models(body: BemtRequest, result, descending: bool) -> dict[str, str]:
    inflow = "BEMT annulus balance, blade element = momentum thrust (notes Eq. 2.5.37-2.5.38)"
    if descending:
        inflow += f"; in descent each annulus follows the {body.induced_velocity_model} curve locally (§2.5.3, §2.6)"
    elif body.collective is None:
        inflow += ", trimmed to the thrust target"
    linear = getattr(result, "solver", "closed_form") == "closed_form"
    return {
        "inflow": inflow,
        "tip_loss": bemt.TIP_LOSS_MODELS[body.tip_loss][1] + (" with root loss" if body.root_loss else ""),
        "lift": "linear, C_l = a alpha (closed-form annulus inflow)"
        if linear
        else "airfoil section data (annulus balance by bracketed root finding)",
        "profile_drag": "C_d polynomial at each station's angle of attack (notes Eq. 2.1.6)",
        "stations": f"{body.stations} {body.station_spacing} cells, midpoint rule",
    }
