"""Uniform-inflow blade element theory in axial descent (§2.6), the vertical-flight envelope and
partial-power descent (§2.6.1), closed by the induced-velocity models of
:mod:`rotor_engine.inflow.induced_velocity`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rotor_engine.airfoils.models import require_symmetric_linear_lift
from rotor_engine.axial.blade_element import mean_stall_warnings, validity_checker
from rotor_engine.conditions import Conditions, as_conditions
from rotor_engine.errors import ConvergenceError, NoSolutionError, OutsideValidityError, RotorEngineError, require
from rotor_engine.inflow.induced_velocity import (
    BALANCE_TOLERANCE,
    BISECTION_MAX_ITERATIONS,
    DEFAULT_MODEL,
    InducedVelocityModelName,
    empirical_state_warnings,
    get_induced_velocity_model,
    induced_velocity_ratio,
    solve_net_inflow,
)
from rotor_engine.inflow.momentum import hover_induced_velocity
from rotor_engine.numerics.roots import bisect
from rotor_engine.rotor import BladeMoments, Rotor

# --------------------------------------------------------------------------------------------------
# Uniform-inflow blade element theory (signed, any axial state), §2.1–2.2 and §2.6
# --------------------------------------------------------------------------------------------------


def _check_operation(rotor: Rotor, conditions, air_density):
    """The conditions (:func:`~rotor_engine.conditions.as_conditions`), ΩR [m/s] and ρA(ΩR)² [N], once the airfoil
    passes (a symmetric linear lift)."""
    require_symmetric_linear_lift(rotor.airfoil, "uniform-inflow descent")
    conditions = as_conditions(conditions, air_density)
    tip_speed = conditions.tip_speed(rotor.radius)
    return conditions, tip_speed, conditions.air_density * rotor.disk_area * tip_speed**2


def _profile(rotor: Rotor, k: BladeMoments, ct):
    """Mean angle of attack ᾱ = 6C_T/(σa), C_d0(ᾱ) and profile torque C_Q0 = C_d0 ½∫σx³dx (§2.2)."""
    mean_alpha = 6.0 * ct / (rotor.solidity * rotor.airfoil.lift_curve_slope)
    cd0 = rotor.airfoil.drag_coefficient(mean_alpha)  # Eq. (2.2.27)
    return mean_alpha, cd0, cd0 * 0.5 * k.s3  # σC_d0/8 for x0 = 0, constant chord


@dataclass(frozen=True)
class DescentBladeElementResult:
    """Uniform-inflow BET closed by an induced-velocity model, per operating point (arrays).

    Coefficients [-] use disk area and tip speed. thrust [N], torque [N m], power, induced_power
    (T v), climb_power (T V_c) and profile_power [W]; induced_velocity, hover_induced_velocity
    (v_h from the solved thrust) and climb_rate [m/s]; collective [rad at 0.75R], mean_angle_of_attack
    [rad]. ``climb_ratio`` x = V_c/v_h, ``induced_velocity_ratio`` v/v_h [-]. ``momentum_valid`` is
    False at vortex-ring and turbulent-wake points (the empirical curve closed the loop there).
    Power is negative where the rotor extracts energy from the air (windmill brake at low collective).
    """

    thrust_coefficient: np.ndarray
    torque_coefficient: np.ndarray
    power_coefficient: np.ndarray
    inflow_ratio: np.ndarray
    climb_inflow_ratio: np.ndarray
    collective: np.ndarray
    climb_rate: np.ndarray
    climb_ratio: np.ndarray
    induced_velocity_ratio: np.ndarray
    induced_velocity: np.ndarray
    hover_induced_velocity: np.ndarray
    mean_angle_of_attack: np.ndarray
    profile_drag_coefficient: np.ndarray
    thrust: np.ndarray
    torque: np.ndarray
    power: np.ndarray
    induced_power: np.ndarray
    climb_power: np.ndarray
    profile_power: np.ndarray
    flight_state: np.ndarray
    branch: np.ndarray
    momentum_valid: np.ndarray
    solidity: float
    model: str
    iterations: int
    warnings: tuple[str, ...]
    failures: tuple = ()


#: The validity rules' reasons of :func:`descent_bet` (as a single point's error says them).
NO_THRUST_IN_DESCENT = "collective gives no positive thrust at this climb rate (C_T <= 0 even without induced flow)"


def jump_reason(model_name: str) -> str:
    """Why a descent equilibrium in the jump of a model's curve does not exist."""
    return (f"no equilibrium: the thrust balance falls in a jump of the {model_name} curve (the quartic fit gives "
            "v/v_h = 1.176 at x = -2, momentum 1); 'young' or 'johnson_cubic' join the windmill-brake branch")


def descent_bet(
    rotor: Rotor, conditions: Conditions | float, air_density: float | None = None, *, collective, climb_rate,
    model: InducedVelocityModelName = DEFAULT_MODEL, on_invalid: str = "raise",
) -> DescentBladeElementResult:
    """Uniform-inflow BET in any axial state for a given collective and climb rate, §2.1–2.2, §2.6.

    Blade elements give C_T = (a/2)(θ_0.75 s2 + t2 − λ s1), i.e. (σa/2)(θ₀/3 − λ/2) for an untwisted
    constant-chord blade (Eqs. 2.1.14, 2.6.56 signed), and C_Q = λC_T + C_d0 ½∫σx³dx (Eqs. 2.2.17,
    2.6.57 signed). The loop is closed with the model's curve: λ = λ_c + λ_h v(x)/v_h, x = λ_c/λ_h,
    λ_h = √(C_T/2). Writing μ = λ_h, the residual F(μ) = k1 − k2 λ(μ) − 2μ² is positive as μ → 0 and
    negative at μ = √(F(0)/2); it is decreasing on every smooth piece of every registered model, so a
    vectorised bisection finds the equilibrium. The bracket is accepted if the residual there is below
    :data:`BALANCE_TOLERANCE` F(0), or if it straddles a breakpoint the model claims continuous
    (the cubic's x = −1 join, 3.4e-5 off). The quartic's jump at x = −2 is a real gap: an equilibrium
    that falls in it does not exist (:class:`NoSolutionError` names the points). Johnson's cubic misses
    the windmill-brake branch by 0.2 % at x = −2 (an up-jump of F), so there two equilibria 0.1 % apart
    can coexist; bisection returns one. No tip loss (B = 1).

    Parameters
    ----------
    rotor : Rotor
        Geometry; its airfoil's lift-curve slope and drag polynomial are used.
    conditions : Conditions
        Rotor speed Ω and air density ρ; the older call passes Ω [rad/s] here and ρ [kg/m^3] as ``air_density``.
    collective : array_like
        θ_0.75 [rad].
    climb_rate : array_like
        V_c [m/s], signed (< 0 descent); broadcasts against ``collective``.
    model : str
        Key of :data:`INDUCED_VELOCITY_MODELS`.
    on_invalid : {"raise", "flag"}
        A point outside validity raises (default) or, with "flag", is listed in the result's ``failures`` as
        ``(parameter, reason, invalid mask, error class)`` (its values are then meaningless).

    Returns
    -------
    DescentBladeElementResult

    Raises
    ------
    OutsideValidityError
        If the collective gives no positive thrust even with no induced flow (k1 − k2λ_c ≤ 0).
    NoSolutionError
        If the equilibrium falls in a jump of the model's curve.
    """
    record = get_induced_velocity_model(model)
    _, tip_speed, dynamic = _check_operation(rotor, conditions, air_density)
    collective, climb_rate = np.broadcast_arrays(
        np.asarray(collective, dtype=float), np.asarray(climb_rate, dtype=float))
    require(np.isfinite(collective) & np.isfinite(climb_rate), OutsideValidityError,
            "collective and climb rate must be finite", parameter="collective")
    a = rotor.airfoil.lift_curve_slope
    k = rotor.moments
    lam_c = climb_rate / tip_speed
    k1 = 0.5 * a * (collective * k.s2 + k.t2)
    k2 = 0.5 * a * k.s1
    f0 = k1 - k2 * lam_c  # F(μ → 0): the thrust with no induced flow
    failures = []
    check = validity_checker(on_invalid, failures)
    check(f0 > 0, "collective", NO_THRUST_IN_DESCENT)
    if failures:  # solve the valid points' equations; the invalid ones get a harmless stand-in
        f0 = np.where(f0 > 0, f0, 1.0)
        k1 = k1 + (f0 - (k1 - k2 * lam_c))

    def inflow(mu):
        return lam_c + mu * record.ratio(lam_c / mu)  # λ = λ_c + λ_h v/v_h

    def residual(mu):
        return k1 - k2 * inflow(mu) - 2.0 * mu**2  # BET thrust − momentum thrust, C_T = 2λ_h²

    # bisection in μ from μ → 0, where the residual is f0 > 0 (not evaluated there: x = λ_c/μ), vectorised over points
    root = bisect(residual, np.zeros_like(f0), np.sqrt(0.5 * f0), f_lower=f0, rtol=4.0 * np.finfo(float).eps,
                  max_iterations=BISECTION_MAX_ITERATIONS)
    lower, upper = root.bracket
    if not root.converged.all():
        raise ConvergenceError("descent BET bisection did not converge", iterations=BISECTION_MAX_ITERATIONS,
                               residual=float(np.max((upper - lower) / upper, initial=0.0)))
    residual_lower = np.where(lower > 0, residual(np.where(lower > 0, lower, upper)), f0)
    residual_upper = residual(upper)
    at_lower = np.abs(residual_lower) < np.abs(residual_upper)
    mu = np.where(at_lower, lower, upper)  # the bracket end closer to balance
    balanced = np.minimum(np.abs(residual_lower), np.abs(residual_upper)) <= BALANCE_TOLERANCE * f0
    across_claim = record.continuous_between(lam_c / np.where(lower > 0, lower, upper), lam_c / upper)
    check(balanced | across_claim, "climb_rate", jump_reason(record.name), NoSolutionError)
    lam = inflow(mu)
    ct = k1 - k2 * lam  # Eq. (2.6.56) signed, with twist and cut-out
    curve = induced_velocity_ratio(lam_c / mu, record.name)
    mean_alpha, cd0, cq0 = _profile(rotor, k, ct)
    cq = lam * ct + cq0  # Eq. (2.6.57) signed
    power_scale = dynamic * tip_speed
    v_h = mu * tip_speed
    v = curve.induced_velocity_ratio * v_h
    thrust = ct * dynamic
    warnings = mean_stall_warnings(rotor, mean_alpha) + empirical_state_warnings(curve.momentum_valid, record.name)
    return DescentBladeElementResult(
        thrust_coefficient=ct,
        torque_coefficient=cq,
        power_coefficient=cq,
        inflow_ratio=lam,
        climb_inflow_ratio=lam_c,
        collective=collective,
        climb_rate=climb_rate,
        climb_ratio=curve.climb_ratio,
        induced_velocity_ratio=curve.induced_velocity_ratio,
        induced_velocity=v,
        hover_induced_velocity=v_h,
        mean_angle_of_attack=mean_alpha,
        profile_drag_coefficient=cd0,
        thrust=thrust,
        torque=cq * dynamic * rotor.radius,
        power=cq * power_scale,
        induced_power=thrust * v,
        climb_power=thrust * climb_rate,
        profile_power=cq0 * power_scale,
        flight_state=curve.flight_state,
        branch=curve.branch,
        momentum_valid=curve.momentum_valid,
        solidity=rotor.solidity,
        model=record.name,
        iterations=root.iterations,
        warnings=tuple(warnings),
        failures=tuple(failures),
    )


def descent_bet_trim(
    rotor: Rotor, conditions: Conditions | float, air_density: float | None = None, *, thrust_coefficient,
    climb_rate, model: InducedVelocityModelName = DEFAULT_MODEL,
) -> DescentBladeElementResult:
    """Uniform-inflow BET in any axial state trimmed to a thrust coefficient C_T > 0 [-] at a climb rate V_c [m/s]
    (signed), §2.2, §2.6: a closed form. λ_h = √(C_T/2) (Eq. 1.1.9), x = λ_c/λ_h, λ = λ_c + λ_h v(x)/v_h from the
    model's curve, and the collective from the blade elements, θ_0.75 = (2C_T/a + λS1 − T2)/S2 (Eq. 2.6.56
    inverted); C_Q as :func:`descent_bet`. Unlike the collective form, every target has exactly one answer (the
    curve is a function of x), also in the jump of Johnson's quartic at x = −2, where the curve's own value is
    used. No tip loss (B = 1)."""
    record = get_induced_velocity_model(model)
    _, tip_speed, dynamic = _check_operation(rotor, conditions, air_density)
    ct, climb_rate = np.broadcast_arrays(np.asarray(thrust_coefficient, dtype=float),
                                         np.asarray(climb_rate, dtype=float))
    require(np.isfinite(ct) & np.isfinite(climb_rate), OutsideValidityError,
            "thrust coefficient and climb rate must be finite", parameter="thrust_coefficient")
    require(ct > 0, OutsideValidityError, "thrust must be positive", parameter="thrust_coefficient")
    a = rotor.airfoil.lift_curve_slope
    k = rotor.moments
    lam_c = climb_rate / tip_speed
    mu = np.sqrt(0.5 * ct)  # λ_h, Eq. (1.1.9)
    curve = induced_velocity_ratio(lam_c / mu, record.name)
    lam = lam_c + mu * curve.induced_velocity_ratio
    collective = (2.0 * ct / a + lam * k.s1 - k.t2) / k.s2  # C_T = (a/2)(θ S2 + T2 − λ S1)
    mean_alpha, cd0, cq0 = _profile(rotor, k, ct)
    cq = lam * ct + cq0  # Eq. (2.6.57) signed
    power_scale = dynamic * tip_speed
    v_h = mu * tip_speed
    v = curve.induced_velocity_ratio * v_h
    thrust = ct * dynamic
    warnings = mean_stall_warnings(rotor, mean_alpha) + empirical_state_warnings(curve.momentum_valid, record.name)
    return DescentBladeElementResult(
        thrust_coefficient=ct, torque_coefficient=cq, power_coefficient=cq, inflow_ratio=lam, climb_inflow_ratio=lam_c,
        collective=collective, climb_rate=climb_rate, climb_ratio=curve.climb_ratio,
        induced_velocity_ratio=curve.induced_velocity_ratio, induced_velocity=v, hover_induced_velocity=v_h,
        mean_angle_of_attack=mean_alpha, profile_drag_coefficient=cd0, thrust=thrust,
        torque=cq * dynamic * rotor.radius, power=cq * power_scale, induced_power=thrust * v,
        climb_power=thrust * climb_rate, profile_power=cq0 * power_scale, flight_state=curve.flight_state,
        branch=curve.branch, momentum_valid=curve.momentum_valid, solidity=rotor.solidity, model=record.name,
        iterations=0, warnings=tuple(warnings),
    )


# --------------------------------------------------------------------------------------------------
# Vertical-flight envelope at constant weight
# --------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class VerticalEnvelopeResult:
    """Collective and power against climb rate at T = W, deep descent to fast climb (arrays).

    climb_rate, induced_velocity, hover_induced_velocity [m/s]; collective [rad at 0.75R]; power =
    induced_power (T v) + climb_power (T V_c) + profile_power [W]; ideal_power T(V_c + v) [W] (negative
    below ideal autorotation); thrust_coefficient, torque_coefficient, inflow_ratio, climb_ratio,
    induced_velocity_ratio [-]; mean_angle_of_attack [rad] and profile_drag_coefficient [-] (one value:
    C_T is fixed); flight_state, branch, momentum_valid as in :class:`InducedVelocityRatio`.
    """

    climb_rate: np.ndarray
    climb_ratio: np.ndarray
    collective: np.ndarray
    power: np.ndarray
    induced_power: np.ndarray
    climb_power: np.ndarray
    profile_power: np.ndarray
    ideal_power: np.ndarray
    torque_coefficient: np.ndarray
    inflow_ratio: np.ndarray
    induced_velocity: np.ndarray
    induced_velocity_ratio: np.ndarray
    hover_induced_velocity: float
    thrust_coefficient: float
    mean_angle_of_attack: float
    profile_drag_coefficient: float
    flight_state: np.ndarray
    branch: np.ndarray
    momentum_valid: np.ndarray
    model: str
    warnings: tuple[str, ...]


def vertical_envelope(
    rotor: Rotor, conditions: Conditions | float, air_density: float | None = None, weight: float | None = None,
    climb_rates=None, model: InducedVelocityModelName = DEFAULT_MODEL,
) -> VerticalEnvelopeResult:
    """Collective and power over the vertical-flight envelope at T = W, §2.2, §2.3, §2.5.3, §2.6.

    C_T = W/(ρA(ΩR)²) is fixed; for each climb rate the model's curve gives v, hence
    λ = (V_c + v)/(ΩR); the BET inverse gives θ_0.75 = (2C_T/a + λ s1 − t2)/s2 (Eq. 2.1.14 with twist,
    signed as Eq. 2.6.56), and C_Q = λC_T + C_d0 ½∫σx³dx (Eqs. 2.2.17, 2.6.57) with C_d0 at
    ᾱ = 6C_T/(σa). Feeding the collective back to :func:`descent_bet` returns the same thrust.

    Parameters
    ----------
    rotor : Rotor
        Geometry and airfoil.
    conditions : Conditions
        Rotor speed Ω and air density ρ; the older call passes Ω [rad/s] here and ρ [kg/m^3] as ``air_density``.
    weight : float
        W = T [N], > 0.
    climb_rates : array_like
        V_c [m/s], signed, e.g. from −4v_h to +3v_h.
    model : str
        Key of :data:`INDUCED_VELOCITY_MODELS`.

    Returns
    -------
    VerticalEnvelopeResult
    """
    conditions, tip_speed, dynamic = _check_operation(rotor, conditions, air_density)
    if not (weight is not None and np.ndim(weight) == 0 and weight > 0):
        raise OutsideValidityError("weight must be one positive number", parameter="weight")
    if climb_rates is None:
        raise RotorEngineError("give the climb rates", parameter="climb_rates")
    climb_rates = np.asarray(climb_rates, dtype=float)
    require(np.isfinite(climb_rates), OutsideValidityError, "climb rates must be finite", parameter="climb_rates")
    a = rotor.airfoil.lift_curve_slope
    k = rotor.moments
    ct = weight / dynamic  # C_T definition
    v_h = float(hover_induced_velocity(weight, rotor.disk_area, conditions.air_density))  # Eq. (1.1.8)
    curve = induced_velocity_ratio(climb_rates / v_h, model)
    v = curve.induced_velocity_ratio * v_h
    lam = (climb_rates + v) / tip_speed
    collective = (2.0 * ct / a + lam * k.s1 - k.t2) / k.s2  # inverse of Eq. (2.1.14) with twist
    mean_alpha, cd0, cq0 = _profile(rotor, k, ct)
    cq = lam * ct + cq0  # Eqs. (2.2.17), (2.6.57) signed
    power_scale = dynamic * tip_speed
    return VerticalEnvelopeResult(
        climb_rate=climb_rates,
        climb_ratio=curve.climb_ratio,
        collective=collective,
        power=cq * power_scale,
        induced_power=weight * v,
        climb_power=weight * climb_rates,
        profile_power=np.full_like(lam, cq0 * power_scale),
        ideal_power=weight * (climb_rates + v),
        torque_coefficient=cq,
        inflow_ratio=lam,
        induced_velocity=v,
        induced_velocity_ratio=curve.induced_velocity_ratio,
        hover_induced_velocity=v_h,
        thrust_coefficient=float(ct),
        mean_angle_of_attack=float(mean_alpha),
        profile_drag_coefficient=float(cd0),
        flight_state=curve.flight_state,
        branch=curve.branch,
        momentum_valid=curve.momentum_valid,
        model=curve.model,
        warnings=tuple(mean_stall_warnings(rotor, mean_alpha)
                       + empirical_state_warnings(curve.momentum_valid, curve.model)),
    )


# --------------------------------------------------------------------------------------------------
# Partial-power descent, §2.6.1
# --------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class AxialSolution:
    """One axial equilibrium: climb_ratio x, induced_velocity_ratio v/v_h [-]; climb_rate V_c (signed),
    descent_rate −V_c, induced_velocity v [m/s]; flight_state, branch [str]; momentum_valid [bool]."""

    climb_ratio: float
    climb_rate: float
    descent_rate: float
    induced_velocity_ratio: float
    induced_velocity: float
    flight_state: str
    branch: str
    momentum_valid: bool


@dataclass(frozen=True)
class PartialPowerDescentResult:
    """Axial equilibria at a given shaft power and weight, one operating point.

    Attributes
    ----------
    solutions : tuple of AxialSolution
        Every isolated equilibrium, in increasing climb rate (may be empty).
    climb_rate_intervals : tuple of (float, float)
        Climb-rate ranges [m/s] on which every point is an equilibrium (Young's flat curve at hover
        power).
    success : bool
        True if any equilibrium exists; otherwise ``message`` says why.
    thrust_coefficient, torque_coefficient, profile_torque_coefficient, profile_drag_coefficient : float
        C_T, C_Q (= C_P), C_Q0 = C_d0 ½∫σx³dx, C_d0 [-].
    mean_angle_of_attack : float
        ᾱ = 6C_T/(σa) [rad].
    inflow_ratio : float
        λ = (C_Q − C_Q0)/C_T [-], Eq. (2.6.58).
    net_inflow_ratio : float
        (V_c + v)/v_h = λ/√(C_T/2) [-], Eq. (2.6.59).
    tip_speed, hover_induced_velocity : float
        ΩR, v_h [m/s].
    power, hover_power : float
        The given power and the uniform-BET hover power at this weight [W].
    model : str
        Registry key.
    message : str
        What was found, or why nothing was.
    warnings : tuple of str
        The message when there is no solution; the empirical-state warning when a solution is not momentum-valid.
    """

    solutions: tuple[AxialSolution, ...]
    climb_rate_intervals: tuple[tuple[float, float], ...]
    success: bool
    thrust_coefficient: float
    torque_coefficient: float
    profile_torque_coefficient: float
    profile_drag_coefficient: float
    mean_angle_of_attack: float
    inflow_ratio: float
    net_inflow_ratio: float
    tip_speed: float
    hover_induced_velocity: float
    power: float
    hover_power: float
    model: str
    message: str
    warnings: tuple[str, ...]


def partial_power_descent(
    rotor: Rotor,
    conditions: Conditions | float,
    air_density: float | None = None,
    weight: float | None = None,
    *,
    power: float | None = None,
    torque_coefficient: float | None = None,
    model: InducedVelocityModelName = DEFAULT_MODEL,
) -> PartialPowerDescentResult:
    """Axial equilibria at partial power, §2.6.1: λ = (C_Q − C_Q0)/C_T, then x + v(x)/v_h = λ/√(C_T/2).

    The weight sets C_T = W/(ρA(ΩR)²), the throttle C_Q = P/(ρA(ΩR)³); C_Q0 = C_d0 ½∫σx³dx (σC_d0/8
    for a constant chord, no cut-out) with C_d0 at ᾱ = 6C_T/(σa). Eq. (2.6.58) gives λ, Eq. (2.6.59)
    the net inflow s = (V_c + v)/v_h; :func:`solve_net_inflow` finds every x on the model's curve (the
    vortex ring can give several). One operating point per call, because the number of solutions varies.
    No solution is not an error: ``solutions`` is empty, ``success`` False and ``message`` says why.

    Parameters
    ----------
    rotor : Rotor
        Geometry and airfoil.
    conditions : Conditions
        Rotor speed Ω and air density ρ; the older call passes Ω [rad/s] here and ρ [kg/m^3] as ``air_density``.
    weight : float
        W = T [N], > 0.
    power : float, optional
        Shaft power P [W] (0 for power off).
    torque_coefficient : float, optional
        C_Q = C_P [-], instead of ``power``.
    model : str
        Key of :data:`INDUCED_VELOCITY_MODELS`.

    Returns
    -------
    PartialPowerDescentResult
    """
    record = get_induced_velocity_model(model)
    _, tip_speed, dynamic = _check_operation(rotor, conditions, air_density)
    if not (weight is not None and np.ndim(weight) == 0 and weight > 0):
        raise OutsideValidityError("weight must be one positive number", parameter="weight")
    if (power is None) == (torque_coefficient is None):
        raise RotorEngineError("give exactly one of power, torque_coefficient")
    power_scale = dynamic * tip_speed
    name = "power" if power is not None else "torque_coefficient"
    value = power if power is not None else torque_coefficient
    if np.ndim(value) != 0 or not np.isfinite(value):
        raise OutsideValidityError(f"{name} must be one finite number", parameter=name)
    cq = float(value) / power_scale if power is not None else float(value)
    k = rotor.moments
    ct = float(weight) / dynamic
    mean_alpha, cd0, cq0 = (float(v) for v in _profile(rotor, k, ct))
    lam = (cq - cq0) / ct  # Eq. (2.6.58) signed
    lam_h = float(np.sqrt(0.5 * ct))  # Eq. (1.1.9)
    target = lam / lam_h  # Eq. (2.6.59)
    roots = solve_net_inflow(target, record.name)
    v_h = lam_h * tip_speed
    solutions = tuple(
        AxialSolution(
            climb_ratio=float(x),
            climb_rate=float(x * v_h),
            descent_rate=float(-x * v_h),
            induced_velocity_ratio=float(r),
            induced_velocity=float(r * v_h),
            flight_state=state,
            branch=branch,
            momentum_valid=bool(valid),
        )
        for x, r, state, branch, valid in zip(roots.climb_ratios, roots.induced_velocity_ratios,
                                              roots.flight_states, roots.branches, roots.momentum_valid, strict=False)
    )
    return PartialPowerDescentResult(
        solutions=solutions,
        climb_rate_intervals=tuple((lo * v_h, hi * v_h) for lo, hi in roots.intervals),
        success=roots.success,
        thrust_coefficient=ct,
        torque_coefficient=cq,
        profile_torque_coefficient=cq0,
        profile_drag_coefficient=cd0,
        mean_angle_of_attack=mean_alpha,
        inflow_ratio=lam,
        net_inflow_ratio=float(target),
        tip_speed=tip_speed,
        hover_induced_velocity=float(v_h),
        power=cq * power_scale,
        hover_power=float((ct**1.5 / np.sqrt(2.0) + cq0) * power_scale),  # Eq. (2.2.25)
        model=record.name,
        message=roots.message,
        warnings=tuple(([] if roots.success else [roots.message])
                       + empirical_state_warnings([s.momentum_valid for s in solutions], record.name)),
    )
