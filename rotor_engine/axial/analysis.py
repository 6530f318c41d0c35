"""Entry points of the axial analyses: each chooses its solver (climb, descent or trim), and returns the solver's
result with the flight state of every point, the notes that name the models used, and the warnings.

The service calls exactly one of these per request; they hold the physics decisions that used to be made at
the HTTP edge (which solver a climb rate needs, hover momentum from a thrust, the default envelope grid, the
buildability of a design). Units: SI and radians, as everywhere in the engine.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from rotor_engine.airfoils import airfoil_note
from rotor_engine.axial import (
    autorotation,
    bemt_autorotation,
    bemt_descent,
    blade_element,
    climb,
    descent,
    optimum_rotor,
)
from rotor_engine.axial import bemt as bemt_solver
from rotor_engine.errors import RotorEngineError
from rotor_engine.inflow import ground_effect as ground_effect_models
from rotor_engine.inflow import induced_velocity, momentum
from rotor_engine.rotor import Rotor

#: The BEMT solver's iteration cap per solve, and the most solves a thrust trim may take (typically ~7).
BEMT_ITERATION_CAP = 100
TRIM_SOLVES = 20
#: The most collectives one autorotation analysis takes.
AUTOROTATION_MAX_POINTS = autorotation.MAX_POINTS
#: The envelope's default climb-rate grid: x = V_c/v_h from, to, points.
ENVELOPE_DEFAULT = (-4.0, 3.0, 201)


@dataclass(frozen=True)
class Analysis:
    """One analysis's answer.

    Attributes
    ----------
    result
        The solver's result object (its fields are documented there).
    notes : dict[str, str]
        What each model used is, by role (inflow, tip loss, lift, ...), with the notes' equations.
    warnings : tuple[str, ...]
        Validity warnings of the whole analysis.
    flight_state, momentum_valid : numpy.ndarray or None
        Axial flight state (``induced_velocity.FLIGHT_STATES``) and whether momentum theory holds, per point.
    descending : bool
        Whether the descent solver answered.
    quantities : dict[str, float]
        Scalars the answer reports beside the result (disk area [m^2], hover induced velocity [m/s], ...).
    """

    result: Any
    notes: dict[str, str]
    warnings: tuple[str, ...] = ()
    flight_state: np.ndarray | None = None
    momentum_valid: np.ndarray | None = None
    descending: bool = False
    quantities: dict[str, Any] = field(default_factory=dict)


def with_airfoil(notes: dict[str, str], airfoil) -> dict[str, str]:
    """``notes`` with the ``airfoil`` note: the section source the analysis used (:func:`airfoil_note`)."""
    return {**notes, "airfoil": airfoil_note(airfoil)}


def induced_velocity_note(model: str) -> str:
    """The note naming an induced-velocity model of the vortex-ring and turbulent-wake region (§2.5.3)."""
    record = induced_velocity.get_induced_velocity_model(model)
    return f"momentum where it holds; {record.name} in the empirical region: {record.description}"


def axial_momentum(thrust, radius: float, air_density: float, climb_rate, model: str, omega, kappa: float):
    """Actuator-disk analysis, climb to deep descent (§1.1, §2.3, §2.5.3): :func:`induced_velocity.axial_flight`.

    ``thrust`` [N], ``radius`` [m], ``air_density`` [kg/m^3], ``climb_rate`` [m/s], ``omega`` [rad/s] or None,
    ``kappa`` the induced-power factor [-]."""
    result = induced_velocity.axial_flight(thrust, radius, air_density, climb_rate, model, omega, kappa)
    record = induced_velocity.get_induced_velocity_model(model)
    notes = {
        "induced_velocity": "momentum theory where it holds (notes §1.1, §2.3, Eq. 2.5.52); "
        f"{record.name} in the empirical region: {record.description}",
        "induced_power": "kappa times ideal induced power",
    }
    return Analysis(
        result,
        notes,
        tuple(result.warnings),
        result.states.flight_state,
        result.states.momentum_valid,
        quantities={"disk_area": np.pi * radius**2},
    )


def uniform_inflow(rotor: Rotor, omega: float, air_density: float, **operating):
    """Uniform-inflow BET in hover and climb (§2.1–2.4): :func:`blade_element.uniform_inflow_bet` with the
    operating variables (collective [rad], thrust [N] or thrust_coefficient, climb_rate [m/s], tip_loss,
    induced_power_factor)."""
    result = blade_element.uniform_inflow_bet(rotor, omega, air_density, **operating)
    notes = {
        "inflow": "uniform, closed by momentum theory (notes Eq. 2.2.23, 2.3.33)",
        "tip_loss": blade_element.TIP_LOSS_MODELS[operating.get("tip_loss", "none")][1],
        "lift": "linear, C_l = a alpha (notes Eq. 2.1.4)",
        "profile_drag": "C_d0 polynomial at the mean angle of attack 6 C_T/(sigma a) (notes Eq. 2.2.27)",
    }
    return Analysis(result, with_airfoil(notes, rotor.airfoil), tuple(result.warnings))


_CLIMB_NOTES = {
    "induced_velocity": "momentum theory in climb (notes Eq. 2.3.32)",
    "small_climb": "V_c = 2 dP/((2 - kappa) W), the notes' Eq. 2.3.34 generalised to kappa",
}


def vertical_climb(weight, radius: float, air_density: float, kappa: float, *, climb_rate=None, excess_power=None,
                   rotor: Rotor | None = None, omega: float | None = None, profile_power=0.0):
    """Vertical climb (§2.3): the climb rate from an excess power [W], or the power curve against climb rate
    [m/s] with the profile power from a rotor's BET (``rotor``, ``omega`` [rad/s]) or given [W]."""
    if excess_power is not None:
        result = climb.climb_rate_from_excess_power(weight, radius, air_density, excess_power, kappa)
        return Analysis(result, dict(_CLIMB_NOTES), tuple(result.warnings))
    if rotor is not None:
        result = climb.climb_power_bet(rotor, omega, air_density, weight, climb_rate, kappa)
        notes = with_airfoil({**_CLIMB_NOTES, "profile_power": "uniform-inflow BET at hover collective (notes "
                              "§2.2), constant in climb"}, rotor.airfoil)
    else:
        result = climb.climb_power(weight, radius, air_density, climb_rate, kappa, profile_power)
        notes = {**_CLIMB_NOTES, "profile_power": "given constant"}
    return Analysis(result, notes)


def bemt(rotor: Rotor, omega: float, air_density: float, *, climb_rate, collective=None, thrust=None,
         thrust_coefficient=None, stations: int, spacing: str, tip_loss: str, root_loss: bool,
         induced_velocity_model: str, speed_of_sound=None):
    """BEMT in axial flight (§2.4–2.6): the descent solver when any climb rate [m/s] is negative (each annulus on
    the induced-velocity curve), else the climb solver at a collective [rad], or trimmed to a thrust [N] or
    thrust coefficient."""
    descending = bool(np.any(np.asarray(climb_rate) < 0))
    options = {"climb_rate": climb_rate, "stations": stations, "spacing": spacing, "tip_loss": tip_loss,
               "max_iterations": BEMT_ITERATION_CAP}
    if descending:
        result = _bemt_in_descent(rotor, omega, air_density, collective, root_loss, induced_velocity_model, options)
        states = (result.flight_state, result.momentum_valid)
    elif collective is not None:
        result = bemt_solver.bemt(rotor, omega, air_density, collective=collective, root_loss=root_loss,
                                  speed_of_sound=speed_of_sound, **options)
    else:
        result = _bemt_trimmed(rotor, omega, air_density, thrust, thrust_coefficient, root_loss,
                               {**options, "speed_of_sound": speed_of_sound})
    if not descending:
        count = np.asarray(result.thrust_coefficient).size
        states = (np.full(count, "normal_working"), np.ones(count, dtype=bool))
    notes = with_airfoil(_bemt_notes(result, descending, collective is None, stations, spacing, tip_loss, root_loss,
                                     induced_velocity_model), rotor.airfoil)
    return Analysis(result, notes, tuple(result.warnings), *states, descending=descending)


def _bemt_in_descent(rotor, omega, air_density, collective, root_loss, model, options):
    if collective is None:
        raise RotorEngineError(
            "trimming to a thrust target is available in hover and climb; in descent give the collective",
            parameter="climb_rate",
        )
    if root_loss:
        raise RotorEngineError("root loss is not modelled in descent", parameter="root_loss")
    return bemt_descent.bemt_descent(rotor, omega, air_density, collective=collective, model=model, **options)


def _bemt_trimmed(rotor, omega, air_density, thrust, thrust_coefficient, root_loss, options):
    ct = thrust_coefficient
    if ct is None:
        ct = momentum.thrust_coefficient(thrust, rotor.radius, omega, air_density)
    try:
        return bemt_solver.bemt_trim(rotor, omega, air_density, thrust_coefficient=ct, root_loss=root_loss,
                                     max_collective=blade_element.MAX_COLLECTIVE, max_trim_iterations=TRIM_SOLVES,
                                     **options)
    except RotorEngineError as error:
        if thrust is not None and error.parameter == "thrust_coefficient":
            error.parameter = "thrust"
        raise


def _bemt_notes(result, descending, trimmed, stations, spacing, tip_loss, root_loss, model) -> dict[str, str]:
    inflow = "BEMT annulus balance, blade element = momentum thrust (notes Eq. 2.5.37-2.5.38)"
    if descending:
        inflow += f"; in descent each annulus follows the {model} curve locally (§2.5.3, §2.6)"
    elif trimmed:
        inflow += ", trimmed to the thrust target"
    linear = getattr(result, "solver", "closed_form") == "closed_form"
    return {
        "inflow": inflow,
        "tip_loss": bemt_solver.TIP_LOSS_MODELS[tip_loss][1] + (" with root loss" if root_loss else ""),
        "lift": "linear, C_l = a alpha (closed-form annulus inflow)"
        if linear
        else "airfoil section data (annulus balance by bracketed root finding)",
        "profile_drag": "C_d polynomial at each station's angle of attack (notes Eq. 2.1.6)",
        "stations": f"{stations} {spacing} cells, midpoint rule",
    }


def partial_power(rotor: Rotor, omega: float, air_density: float, weight, *, power=None, torque_coefficient=None,
                  model: str):
    """Every steady descent rate at a partial power [W] or C_Q and a weight [N] (§2.6.1)."""
    result = descent.partial_power_descent(rotor, omega, air_density, weight, power=power,
                                           torque_coefficient=torque_coefficient, model=model)
    notes = {
        "induced_velocity": induced_velocity_note(model),
        "torque": "uniform-inflow BET, C_Q = lambda C_T + C_Q0 (notes Eq. 2.6.57)",
        "profile_drag": "C_d0 polynomial at the mean angle of attack 6 C_T/(sigma a)",
    }
    return Analysis(result, with_airfoil(notes, rotor.airfoil), tuple(result.warnings))


_AUTOROTATION_NOTES = {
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


def vertical_autorotation(method: str, rotor: Rotor, air_density: float, weight, collective, model: str, *,
                          stations: int, tip_loss: str):
    """Vertical autorotation, power off (§2.7), by uniform-inflow BET (``method="uniform"``) or BEMT: the
    collective [rad] sweep of equilibria for a weight [N]."""
    if method == "bemt":
        result = bemt_autorotation.bemt_autorotation(rotor, air_density, weight, np.atleast_1d(collective), model,
                                                     stations=stations, tip_loss=tip_loss)
    else:
        result = autorotation.vertical_autorotation(rotor, air_density, weight, collective, model)
    notes = with_airfoil(_AUTOROTATION_NOTES[method] | {"induced_velocity": induced_velocity_note(model)},
                         rotor.airfoil)
    return Analysis(result, notes, tuple(result.warnings), result.flight_state, result.momentum_valid)


def vertical_envelope(rotor: Rotor, omega: float, air_density: float, weight, climb_rates, model: str):
    """Collective and power at T = W from deep descent to fast climb (§2.2–2.6); ``climb_rates`` [m/s], or None
    for :data:`ENVELOPE_DEFAULT` in multiples of the hover induced velocity."""
    if climb_rates is None:
        v_h = float(momentum.hover_induced_velocity(weight, rotor.disk_area, air_density))
        start, stop, count = ENVELOPE_DEFAULT
        climb_rates = np.linspace(start * v_h, stop * v_h, count)
    result = descent.vertical_envelope(rotor, omega, air_density, weight, np.atleast_1d(climb_rates), model)
    notes = {
        "induced_velocity": induced_velocity_note(model),
        "blade_element": "uniform-inflow BET inverted for the collective at T = W (notes §2.2, §2.6)",
    }
    return Analysis(result, with_airfoil(notes, rotor.airfoil), tuple(result.warnings), result.flight_state,
                    result.momentum_valid)


def ground_effect(radius: float, height, model: str, air_density: float, *, forward_speed=None,
                  induced_velocity=None, thrust=None, thrust_coefficient=None, solidity=None,
                  profile_drag_coefficient=None):
    """Thrust and power ratios in ground effect (§2.5.2). The hover induced velocity [m/s] that forward-flight
    models need is given, or from hover momentum for a thrust [N] (Eq. 1.1.8); with C_T, σ and C_d0 also the
    torque coefficient in ground effect."""
    if induced_velocity is None and thrust is not None:
        induced_velocity = float(momentum.hover_induced_velocity(thrust, np.pi * radius**2, air_density))
        source = "hover momentum from thrust (notes Eq. 1.1.8)"
    else:
        source = "given" if induced_velocity is not None else "not needed (hover)"
    result = ground_effect_models.ground_effect(radius, height, model, forward_speed, induced_velocity)
    cq = None
    if thrust_coefficient is not None:
        cq = ground_effect_models.torque_coefficient_in_ground_effect(
            thrust_coefficient, solidity, profile_drag_coefficient, result.thrust_ratio
        )
    notes = {"ground_effect": f"{model}: {result.reference}", "induced_velocity": source}
    return Analysis(result, notes, tuple(result.warnings),
                    quantities={"induced_velocity": induced_velocity, "torque_coefficient": cq})


def optimum_hover_rotor(blade_count: int, radius: float, tip_speed: float, air_density: float, airfoil,
                        **options):
    """The optimum hovering rotor (§2.5.1): :func:`optimum_rotor.optimum_rotor` with its ``options``, refused when
    the design's root chord exceeds the radius [m] (no buildable rotor reaches the target; the error names the
    target given: thrust, thrust_coefficient or tip_chord)."""
    design = optimum_rotor.optimum_rotor(blade_count, radius, tip_speed, air_density, airfoil, **options)
    if float(np.max(design.chord)) > radius:
        target = next(name for name in ("thrust", "thrust_coefficient", "tip_chord") if options.get(name) is not None)
        raise RotorEngineError(
            "the optimum design's root chord exceeds the radius: no buildable "
            "rotor reaches this target (raise blade_count or root_cutout)",
            parameter=target,
        )
    notes = {
        "design": "optimum hovering rotor, c = c_t/x, theta = alpha_opt + lambda/x (notes §2.5.1)",
        "inflow": "uniform, momentum over the annulus from the root cut-out",
        "profile_drag": "C_d at the design angle, constant along the span",
    }
    return Analysis(design, with_airfoil(notes, airfoil), tuple(design.warnings))
