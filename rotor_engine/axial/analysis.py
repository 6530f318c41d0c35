"""Entry points of the axial analyses: each chooses its solver (climb, descent or trim), and returns the solver's
result with the flight state of every point, the notes that name the models used, and the warnings.

The service calls exactly one of these per request; they hold the physics decisions that used to be made at
the HTTP edge (which solver a climb rate needs, hover momentum from a thrust, the default envelope grid, the
buildability of a design). Units: SI and radians, as everywhere in the engine.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from rotor_engine.airfoils import airfoil_note, mach_dependent, mach_warning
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
from rotor_engine.errors import NoSolutionError, OutsideValidityError, RotorEngineError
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
    descending : numpy.ndarray or bool
        Per point, whether the descent solver answered it (climb rate < 0, or a mirrored hover point); a bool for
        the analyses with one solver.
    quantities : dict[str, float]
        Scalars the answer reports beside the result (disk area [m^2], hover induced velocity [m/s], ...).
    failures : tuple[PointFailure, ...]
        The points found outside validity while solving (their values in ``result`` are meaningless).
    """

    result: Any
    notes: dict[str, str]
    warnings: tuple[str, ...] = ()
    flight_state: np.ndarray | None = None
    momentum_valid: np.ndarray | None = None
    descending: Any = False
    quantities: dict[str, Any] = field(default_factory=dict)
    failures: tuple[PointFailure, ...] = ()


@dataclass(frozen=True)
class PointFailure:
    """A validity rule that fails at some operating points: the engine argument it concerns, the points (a mask
    over the points given), why (as a single point's error says it) and the error class a single point raises."""

    parameter: str
    invalid: np.ndarray
    reason: str
    error: type[RotorEngineError] = OutsideValidityError


def _failures(raw, index: np.ndarray, count: int) -> tuple[PointFailure, ...]:
    """A solver's ``(parameter, reason, mask, error)`` failures over a subset ``index`` of ``count`` points."""
    out = []
    for parameter, reason, mask, error in raw:
        invalid = np.zeros(count, dtype=bool)
        invalid[index] = np.broadcast_to(mask, index.shape)
        out.append(PointFailure(parameter, invalid, reason, error))
    return tuple(out)


def _scatter(count: int, parts, names, fill=np.nan, dtype=float) -> dict[str, np.ndarray]:
    """Per-point arrays of ``count`` points from each part's ``(index, source)``: ``names`` maps an output name to
    the attribute name, or to a function of the source; points no part covers hold ``fill``."""
    out = {}
    for name, take in names.items():
        array = np.full(count, fill, dtype=dtype)
        for index, source in parts:
            value = take(source) if callable(take) else getattr(source, take)
            array[index] = value  # a number or one value per index, cast to the array's type
        out[name] = array
    return out


def _operating(value, climb_rate):
    """An operating variable and the climb rate as 1-D arrays of the points."""
    value, climb_rate = np.broadcast_arrays(np.asarray(value, dtype=float), np.asarray(climb_rate, dtype=float))
    return np.atleast_1d(value).astype(float), np.atleast_1d(climb_rate).astype(float)


def mach_notes(airfoil, speed_of_sound, uses_mach: bool = True, what: str = "this analysis") -> list[str]:
    """The warnings for a Mach-dependent airfoil: read without a speed of sound (``uses_mach``), or by a model that
    passes no Mach number at all."""
    if uses_mach:
        warning = mach_warning(airfoil, speed_of_sound)
        return [] if warning is None else [warning]
    if mach_dependent(airfoil):
        return [f"the airfoil data depend on the Mach number, but {what} passes no Mach number to the airfoil: "
                "tables are read at their lowest Mach number and Prandtl-Glauert is off"]
    return []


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


#: Why a point is refused by a rule checked before any work (as a single point's error says it).
BETZ_IN_DESCENT = "Betz's tip loss is modelled in hover and climb only (climb_rate >= 0); use tip_loss none in descent"
ROOT_LOSS_REVERSED = ("root loss is not modelled in descent or with reversed thrust (the descent solver's points); "
                      "set root_loss false")
BEMT_NEGATIVE_IN_CLIMB = (
    "collective gives no positive thrust with inflow down through the disk (C_T <= 0) in climb: the mirrored rotor "
    "descends through its own wake, outside BEMT in hover and climb")


def uniform_inflow_checks(rotor: Rotor, omega: float, *, climb_rate, collective=None, tip_loss: str = "none"
                          ) -> list[PointFailure]:
    """The rules of :func:`uniform_inflow` that need no solve, per point: no negative thrust in climb (the sign of the
    blade thrust without induced flow), no Betz tip loss in descent."""
    climb = np.atleast_1d(np.asarray(climb_rate, dtype=float))
    failures = []
    if collective is not None:
        theta, climb = _operating(collective, climb)
        lam_c = climb / (omega * rotor.radius)
        blade = blade_element.blade_thrust_without_inflow(rotor, theta, lam_c)
        failures.append(PointFailure("collective", (blade < 0) & (lam_c > 0), blade_element.NEGATIVE_THRUST_IN_CLIMB))
        failures.append(PointFailure("collective", (blade <= 0) & (lam_c < 0), descent.NO_THRUST_IN_DESCENT))
    if tip_loss != "none":
        failures.append(PointFailure("tip_loss", climb < 0, BETZ_IN_DESCENT))
    return [f for f in failures if f.invalid.any()]


_BET_FIELDS = ("thrust_coefficient", "torque_coefficient", "power_coefficient", "inflow_ratio", "climb_inflow_ratio",
               "collective", "mean_angle_of_attack", "profile_drag_coefficient", "induced_velocity", "thrust",
               "torque", "power", "induced_power", "climb_power", "profile_power")


def uniform_inflow(rotor: Rotor, omega: float, air_density: float, *, climb_rate=0.0, collective=None, thrust=None,
                   thrust_coefficient=None, tip_loss: str = "none", induced_power_factor: float = 1.0,
                   induced_velocity_model: str = induced_velocity.DEFAULT_MODEL, speed_of_sound=None):
    """Uniform-inflow BET in any axial state (§2.1–2.4, §2.6), classified per point: hover and climb points by
    :func:`blade_element.uniform_inflow_bet` (zero thrust valid, negative thrust in hover its mirror image), descent
    points (climb_rate < 0 [m/s]) by :func:`descent.descent_bet` at a collective [rad] or the closed-form
    :func:`descent.descent_bet_trim` at a thrust [N] or thrust_coefficient; each set in one array call, merged in
    point order. Points outside validity are computed as far as they can be and listed in ``failures``. The result
    is a :class:`blade_element.BladeElementResult` over every point (figure of merit NaN in descent, tip-loss factor
    1 there); ``descending`` marks the descent points."""
    name, value = next((n, v) for n, v in (("collective", collective), ("thrust", thrust),
                                            ("thrust_coefficient", thrust_coefficient)) if v is not None)
    value, climb = _operating(value, climb_rate)
    count = value.size
    down = climb < 0
    up_index, down_index = np.flatnonzero(~down), np.flatnonzero(down)
    parts, failures, warnings, iterations = [], [], [], 0
    if up_index.size:
        found = blade_element.uniform_inflow_bet(rotor, omega, air_density, **{name: value[up_index]},
                                                 climb_rate=climb[up_index], tip_loss=tip_loss,
                                                 induced_power_factor=induced_power_factor, on_invalid="flag")
        parts.append((up_index, found))
        failures += _failures(found.failures, up_index, count)
        warnings += found.warnings
        iterations = max(iterations, found.iterations)
    states = np.full(count, "normal_working", dtype=object)
    valid = np.ones(count, dtype=bool)
    if down_index.size:
        if name == "collective":
            found = descent.descent_bet(rotor, omega, air_density, collective=value[down_index],
                                        climb_rate=climb[down_index], model=induced_velocity_model, on_invalid="flag")
            failures += _failures(found.failures, down_index, count)
        else:
            ct = value[down_index]
            if name == "thrust":
                ct = ct / (air_density * rotor.disk_area * (omega * rotor.radius) ** 2)  # T/(ρA(ΩR)²)
            found = descent.descent_bet_trim(rotor, omega, air_density, thrust_coefficient=ct,
                                             climb_rate=climb[down_index], model=induced_velocity_model)
            beyond = np.abs(found.collective) > blade_element.MAX_COLLECTIVE
            if beyond.any():
                failures += _failures([(name, blade_element.COLLECTIVE_BEYOND_LIMIT, beyond, OutsideValidityError)],
                                      down_index, count)
        parts.append((down_index, found))
        states[down_index] = found.flight_state
        valid[down_index] = found.momentum_valid
        warnings += found.warnings
        iterations = max(iterations, found.iterations)
        if induced_power_factor != 1.0:
            warnings.append("the induced-power factor applies in hover and climb only: descent points use the "
                            "induced-velocity curve's power (κ = 1)")
    merged = _scatter(count, parts, {n: n for n in _BET_FIELDS})
    merged |= _scatter(count, parts, {
        "tip_loss_factor": lambda r: getattr(r, "tip_loss_factor", 1.0),
        "figure_of_merit": lambda r: getattr(r, "figure_of_merit", np.nan),
    })
    sigma = rotor.solidity
    result = blade_element.BladeElementResult(
        **merged, ct_over_sigma=merged["thrust_coefficient"] / sigma,
        mean_lift_coefficient=6.0 * merged["thrust_coefficient"] / sigma, solidity=sigma, iterations=iterations,
        warnings=tuple(dict.fromkeys(warnings)))
    notes = {
        "inflow": "uniform, closed by momentum theory (notes Eq. 2.2.23, 2.3.33)"
        + (f"; in descent by the induced-velocity curve, {induced_velocity_note(induced_velocity_model)}"
           if down_index.size else ""),
        "tip_loss": blade_element.TIP_LOSS_MODELS[tip_loss][1],
        "lift": "linear, C_l = a alpha (notes Eq. 2.1.4)",
        "profile_drag": "C_d0 polynomial at the mean angle of attack 6 C_T/(sigma a) (notes Eq. 2.2.27)",
    }
    warnings = list(result.warnings) + mach_notes(rotor.airfoil, speed_of_sound, False, "uniform-inflow BET")
    return Analysis(result, with_airfoil(notes, rotor.airfoil), tuple(warnings), states.astype(str), valid,
                    descending=down, failures=tuple(failures))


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
        return Analysis(result, notes, tuple(mach_notes(rotor.airfoil, None, False, "uniform-inflow BET")))
    result = climb.climb_power(weight, radius, air_density, climb_rate, kappa, profile_power)
    return Analysis(result, {**_CLIMB_NOTES, "profile_power": "given constant"})


@dataclass(frozen=True)
class AxialStations(bemt_solver.SpanwiseLoads):
    """:class:`~rotor_engine.axial.bemt.SpanwiseLoads` of every point of an axial BEMT analysis, shape (N, n), with
    the dimensional loads and the section flow.

    Attributes
    ----------
    negative_inflow, momentum_valid : ndarray of bool
        λ < 0 (upflow) at the station; whether annulus momentum theory holds there (hover and climb: λ ≥ 0).
    flight_state : ndarray of str
        The annulus's local state (hover and climb points: normal_working).
    radius : ndarray
        r = xR [m].
    thrust_per_length, torque_per_length : ndarray
        dT/dr = ρA(ΩR)² (dC_T/dx)/R [N/m] and dQ/dr = ρA(ΩR)² dC_Q/dx [N m/m = N].
    velocity : ndarray
        Section speed U = ΩR√(x² + λ²) [m/s].
    chord : ndarray
        c(x) = πRσ(x)/b [m].
    mach_number : ndarray
        U/a [-]; NaN without a speed of sound.
    reynolds_number : ndarray
        ρUc/μ [-], μ the dynamic viscosity given (Sutherland's law at the air's temperature,
        :func:`rotor_engine.atmosphere.dynamic_viscosity`); NaN without one.
    """

    negative_inflow: np.ndarray
    momentum_valid: np.ndarray
    flight_state: np.ndarray
    radius: np.ndarray
    thrust_per_length: np.ndarray
    torque_per_length: np.ndarray
    velocity: np.ndarray
    chord: np.ndarray
    mach_number: np.ndarray
    reynolds_number: np.ndarray


@dataclass(frozen=True)
class AxialBemtResult:
    """BEMT in axial flight over every point, the climb and descent solvers' answers merged in point order:
    :class:`~rotor_engine.axial.bemt.BemtResult`'s per-point fields (figure_of_merit, induced_power_factor and
    ideal_power_coefficient NaN at descent points; at a mirrored hover point those of its mirror image, with |C_T|),
    ``stations`` an :class:`AxialStations`."""

    collective: np.ndarray
    climb_inflow_ratio: np.ndarray
    thrust_coefficient: np.ndarray
    torque_coefficient: np.ndarray
    power_coefficient: np.ndarray
    induced_power_coefficient: np.ndarray
    climb_power_coefficient: np.ndarray
    profile_power_coefficient: np.ndarray
    ideal_power_coefficient: np.ndarray
    figure_of_merit: np.ndarray
    induced_power_factor: np.ndarray
    inflow_ratio: np.ndarray
    ct_over_sigma: np.ndarray
    thrust: np.ndarray
    torque: np.ndarray
    power: np.ndarray
    induced_power: np.ndarray
    climb_power: np.ndarray
    profile_power: np.ndarray
    converged: np.ndarray
    residual: np.ndarray
    iterations: int
    stations: AxialStations
    solidity: float
    warnings: tuple[str, ...]


_BEMT_TOTALS = ("collective", "climb_inflow_ratio", "thrust_coefficient", "torque_coefficient", "power_coefficient",
                "induced_power_coefficient", "climb_power_coefficient", "profile_power_coefficient", "inflow_ratio",
                "ct_over_sigma", "thrust", "torque", "power", "induced_power", "climb_power", "profile_power",
                "residual")
_LOADS = ("x", "weight", "pitch", "local_solidity", "inflow_ratio", "inflow_angle", "angle_of_attack",
          "lift_coefficient", "drag_coefficient", "tip_loss_factor", "dct_dx", "dcq_dx")
_POINTS_SUFFIX = re.compile(r" at operating point\(s\) \[[0-9, ]*\]")


def bemt_checks(rotor: Rotor, omega: float, *, climb_rate, collective=None, root_loss: bool = False,
                stations: int = 50, spacing: str = "uniform") -> list[PointFailure]:
    """The rules of :func:`bemt` that need no solve, per point: no negative thrust in climb (the sign of the blade
    thrust without induced flow), no root loss at the points the descent solver answers."""
    climb = np.atleast_1d(np.asarray(climb_rate, dtype=float))
    failures, reversed_hover = [], np.zeros(climb.shape, dtype=bool)
    if collective is not None:
        theta, climb = _operating(collective, climb)
        lam_c = climb / (omega * rotor.radius)
        blade = bemt_descent.blade_thrust_without_inflow(rotor, theta, lam_c, stations, spacing)
        failures.append(PointFailure("collective", (blade <= 0) & (lam_c > 0), BEMT_NEGATIVE_IN_CLIMB))
        reversed_hover = (blade <= 0) & (lam_c == 0)
    if root_loss:
        failures.append(PointFailure("root_loss", (climb < 0) | reversed_hover, ROOT_LOSS_REVERSED))
    return [f for f in failures if f.invalid.any()]


def bemt(rotor: Rotor, omega: float, air_density: float, *, climb_rate, collective=None, thrust=None,
         thrust_coefficient=None, stations: int, spacing: str, tip_loss: str, root_loss: bool,
         induced_velocity_model: str, speed_of_sound=None, dynamic_viscosity=None):
    """BEMT in axial flight (§2.4–2.6), classified per point, each set solved in one array call and merged in point
    order (:class:`AxialBemtResult`): hover and climb points by the climb solver at a collective [rad] or trimmed to a
    thrust [N] or thrust coefficient; descent points (climb rate [m/s] < 0) by the descent solver (each annulus on the
    induced-velocity curve), at a collective or trimmed; hover points whose blade pushes no air down (blade thrust
    without induced flow ≤ 0: zero thrust, or the mirror image of a thrusting rotor, flow up through the disk) by the
    descent solver too, which solves reversed stations in their mirrored frame. Points a solver refuses are listed in
    ``failures``. ``dynamic_viscosity`` [Pa s] gives the stations' Reynolds number, ``speed_of_sound`` [m/s] their
    Mach number (and the climb solver's tables)."""
    name, value = next((n, v) for n, v in (("collective", collective), ("thrust", thrust),
                                            ("thrust_coefficient", thrust_coefficient)) if v is not None)
    value, climb = _operating(value, climb_rate)
    count = value.size
    tip_speed = omega * rotor.radius
    lam_c = climb / tip_speed
    mirrored = np.zeros(count, dtype=bool)
    if name == "collective":
        mirrored = (lam_c == 0) & (bemt_descent.blade_thrust_without_inflow(rotor, value, lam_c, stations, spacing)
                                   <= 0)
    down = (climb < 0) | mirrored
    options = {"stations": stations, "spacing": spacing, "tip_loss": tip_loss, "max_iterations": BEMT_ITERATION_CAP}
    parts, failures, warnings = [], [], []
    index = np.flatnonzero(~down)
    if index.size:
        def climbing(points):
            chosen = {"climb_rate": climb[points], **options}
            if name == "collective":
                collective = value[points]
                if points.size == 1:  # one point as numbers: the solver's single-point path
                    collective, chosen["climb_rate"] = float(collective[0]), float(chosen["climb_rate"][0])
                return bemt_solver.bemt(rotor, omega, air_density, collective=collective, root_loss=root_loss,
                                        speed_of_sound=speed_of_sound, **chosen)
            return _bemt_trimmed(rotor, omega, air_density, value[points] if name == "thrust" else None,
                                 value[points] if name != "thrust" else None, root_loss,
                                 {**chosen, "speed_of_sound": speed_of_sound})

        found, index, dropped = _dropping(climbing, index, count)
        for failure in dropped:  # a hover point with no positive thrust after all: its mirror image, below
            moved = failure.invalid & (lam_c == 0) if failure.parameter == "collective" else np.zeros(count, bool)
            mirrored |= moved
            if (failure.invalid & ~moved).any():
                failures.append(PointFailure(failure.parameter, failure.invalid & ~moved, failure.reason,
                                             failure.error))
        down = (climb < 0) | mirrored
        if found is not None:
            parts.append((index, found, False))
            warnings += found.warnings
    index = np.flatnonzero(down)
    if index.size:
        if root_loss:
            raise RotorEngineError(ROOT_LOSS_REVERSED, parameter="root_loss")
        chosen = {"climb_rate": climb[index], "model": induced_velocity_model, **options}
        if name == "collective":
            found = bemt_descent.bemt_descent(rotor, omega, air_density, collective=value[index], **chosen)
        else:
            ct = value[index]
            if name == "thrust":
                ct = momentum.thrust_coefficient(ct, rotor.radius, omega, air_density)
            found = bemt_descent.bemt_descent_trim(rotor, omega, air_density, thrust_coefficient=ct,
                                                   max_trim_iterations=TRIM_SOLVES, on_invalid="flag", **chosen)
            failures += [PointFailure("thrust" if name == "thrust" and p == "thrust_coefficient" else p, m, r, e)
                         for p, r, m, e in [(f.parameter, f.reason, f.invalid, f.error)
                                            for f in _failures(found.failures, index, count)]]
        parts.append((index, found, True))
        warnings += found.warnings
        warnings += mach_notes(rotor.airfoil, speed_of_sound, False, "the descent solver")
    if (~down).any():
        warnings += mach_notes(rotor.airfoil, speed_of_sound)
    result = _merged_bemt(rotor, omega, air_density, count, parts, mirrored, speed_of_sound, dynamic_viscosity,
                          tuple(dict.fromkeys(warnings)))
    states = _scatter(count, [(i, r) for i, r, d in parts if d], {"state": "flight_state"}, "normal_working", object)
    valid = _scatter(count, [(i, r) for i, r, d in parts if d], {"valid": "momentum_valid"}, True, bool)
    descending = climb < 0
    notes = with_airfoil(_bemt_notes(parts, bool(descending.any()), name != "collective", stations, spacing,
                                     tip_loss, root_loss, induced_velocity_model, bool(mirrored.any())),
                         rotor.airfoil)
    return Analysis(result, notes, result.warnings, states["state"].astype(str), valid["valid"],
                    descending=down, failures=tuple(failures))


def _dropping(solve, index: np.ndarray, count: int):
    """``solve(index)``, without the points it refuses: a refusal naming its points (OutsideValidityError or
    NoSolutionError with ``indices``) lists them in the failures and the rest is solved again. Returns the result
    (None when no point is left), the points it covers and the failures."""
    failures = []
    while index.size:
        try:
            return solve(index), index, failures
        except (OutsideValidityError, NoSolutionError) as error:
            if not error.indices:
                raise
            invalid = np.zeros(count, dtype=bool)
            invalid[index[error.indices]] = True
            failures.append(PointFailure(error.parameter, invalid, _POINTS_SUFFIX.sub("", error.message), type(error)))
            index = np.delete(index, error.indices)
    return None, index, failures


def _merged_bemt(rotor, omega, air_density, count, parts, mirrored, speed_of_sound, viscosity, warnings):
    """The :class:`AxialBemtResult` of every point from the solvers' parts ``(index, result, descent solver)``."""
    pairs = [(index, result) for index, result, _ in parts]
    totals = _scatter(count, pairs, {n: n for n in _BEMT_TOTALS})
    totals |= _scatter(count, pairs, {"converged": "converged"}, False, bool)
    ideal = _scatter(count, pairs, {n: (lambda r, n=n: getattr(r, n, np.nan)) for n in
                                    ("ideal_power_coefficient", "figure_of_merit", "induced_power_factor")})
    if mirrored.any():  # the mirror image's: |C_T|^{3/2}/√2 the ideal power in hover, Eq. (2.2.21)
        ct = np.abs(totals["thrust_coefficient"][mirrored])
        lam_h = np.sqrt(0.5 * ct)
        cp_ideal = ct * lam_h
        ideal["ideal_power_coefficient"][mirrored] = cp_ideal
        ideal["figure_of_merit"][mirrored] = cp_ideal / totals["power_coefficient"][mirrored]
        ideal["induced_power_factor"][mirrored] = np.divide(
            totals["induced_power_coefficient"][mirrored], cp_ideal, out=np.full(ct.shape, np.nan),
            where=cp_ideal > 0)
    n = np.shape(parts[0][1].stations.x)[-1] if parts else 0
    loads = {}
    for name in _LOADS:
        array = np.full((count, n), np.nan)
        for index, result, _ in parts:
            array[index] = getattr(result.stations, name)
        loads[name] = array
    flags = {"stalled": False, "negative_inflow": False, "momentum_valid": True}
    for name, default in flags.items():
        array = np.full((count, n), default, dtype=bool)
        for index, result, _ in parts:
            array[index] = getattr(result.stations, name, None) if hasattr(result.stations, name) else (
                result.stations.inflow_ratio < 0 if name == "negative_inflow" else
                result.stations.inflow_ratio >= 0)
        loads[name] = array
    state = np.full((count, n), "normal_working", dtype=object)
    for index, result, descends in parts:
        if descends:
            state[index] = result.stations.flight_state
    loads["flight_state"] = state.astype(str)
    tip_speed = omega * rotor.radius
    dynamic = air_density * rotor.disk_area * tip_speed**2  # ρA(ΩR)²
    velocity = tip_speed * np.sqrt(loads["x"] ** 2 + loads["inflow_ratio"] ** 2)
    chord = np.pi * rotor.radius * loads["local_solidity"] / rotor.blade_count
    loads |= {
        "radius": loads["x"] * rotor.radius,
        "thrust_per_length": dynamic * loads["dct_dx"] / rotor.radius,
        "torque_per_length": dynamic * loads["dcq_dx"],
        "velocity": velocity,
        "chord": chord,
        "mach_number": velocity / speed_of_sound if speed_of_sound else np.full(velocity.shape, np.nan),
        "reynolds_number": air_density * velocity * chord / viscosity if viscosity else np.full(velocity.shape,
                                                                                                  np.nan),
    }
    iterations = max((int(result.iterations) for _, result, _ in parts), default=0)
    return AxialBemtResult(**totals, **ideal, iterations=iterations, stations=AxialStations(**loads),
                           solidity=float(rotor.solidity), warnings=warnings)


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


def _bemt_notes(parts, descending, trimmed, stations, spacing, tip_loss, root_loss, model, mirrored
                ) -> dict[str, str]:
    inflow = "BEMT annulus balance, blade element = momentum thrust (notes Eq. 2.5.37-2.5.38)"
    if descending:
        inflow += f"; in descent each annulus follows the {model} curve locally (§2.5.3, §2.6)"
    if mirrored:
        inflow += ("; hover points whose blade pushes no air down solved by the descent solver, reversed stations "
                   "in their mirrored frame (flow up through the disk)")
    if trimmed:
        inflow += ", trimmed to the thrust target"
    climb = [result for _, result, descends in parts if not descends]
    linear = bool(climb) and getattr(climb[0], "solver", "closed_form") == "closed_form"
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
    warnings = tuple(result.warnings) + tuple(mach_notes(rotor.airfoil, None, False, "partial-power descent"))
    return Analysis(result, with_airfoil(notes, rotor.airfoil), warnings)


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
    collective [rad] sweep of equilibria for a weight [N]. A collective without an equilibrium (a refusal naming its
    points) is left out of the result and listed in ``failures``; the result covers the others, in order."""
    theta = np.atleast_1d(np.asarray(collective, dtype=float))

    def solve(points):
        if method == "bemt":
            return bemt_autorotation.bemt_autorotation(rotor, air_density, weight, theta[points], model,
                                                       stations=stations, tip_loss=tip_loss)
        return autorotation.vertical_autorotation(rotor, air_density, weight, theta[points], model)

    result, kept, failures = _dropping(solve, np.arange(theta.size), theta.size)
    if result is None:  # no point has an equilibrium: the first reason is the request's
        first = failures[0]
        raise first.error(first.reason, parameter=first.parameter)
    notes = with_airfoil(_AUTOROTATION_NOTES[method] | {"induced_velocity": induced_velocity_note(model)},
                         rotor.airfoil)
    warnings = tuple(result.warnings) + tuple(mach_notes(rotor.airfoil, None, False, "this autorotation model"))
    return Analysis(result, notes, warnings, result.flight_state, result.momentum_valid,
                    failures=tuple(failures))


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
    warnings = tuple(result.warnings) + tuple(mach_notes(rotor.airfoil, None, False, "the envelope's BET"))
    return Analysis(result, with_airfoil(notes, rotor.airfoil), warnings, result.flight_state,
                    result.momentum_valid)


def ground_effect_checks(radius: float, height, model: str, forward_speed=0.0) -> list[PointFailure]:
    """The rules of :func:`ground_effect` per point, before any work: z/R at least the model's minimum, no forward
    speed with a hover-only model."""
    height, speed = np.broadcast_arrays(np.atleast_1d(np.asarray(height, dtype=float)),
                                        np.atleast_1d(np.asarray(0.0 if forward_speed is None else forward_speed,
                                                                 dtype=float)))
    record = ground_effect_models.GROUND_EFFECT_MODELS.get(model)
    if record is None:
        return []
    failures = [PointFailure("height", height / radius < record.minimum_height_ratio,
                             ground_effect_models.below_range_reason(model))]
    if not record.forward_flight:
        failures.append(PointFailure("forward_speed", speed > 0, ground_effect_models.hover_only_reason(model)))
    return [f for f in failures if f.invalid.any()]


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
    warnings = tuple(design.warnings) + tuple(mach_notes(airfoil, None, False, "the optimum-rotor design"))
    return Analysis(design, with_airfoil(notes, airfoil), warnings)
