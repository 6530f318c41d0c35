"""Vertical climb: power against climb rate and climb rate from excess power, §2.3 of the notes.

With the weight carried by the rotor (T = W) and the profile power unchanged from hover (§2.3), the
power in a vertical climb at V_c is

    P(V_c) = κ T v(V_c) + T V_c + P_0,      v(V_c) from T = 2ρA(V_c + v)v  (Eqs. 2.3.32–2.3.33)

with κ ≥ 1 the induced-power factor and P_0 the profile power. The excess power over hover,
ΔP = P(V_c) − P(0), fixes the climb rate. Two answers are given side by side:

- the notes' small-climb approximation V_c ≈ 2ΔP/W (Eq. 2.3.34), generalised to κ by the same
  linearisation (v ≈ v_h − V_c/2): V_c ≈ 2ΔP/((2 − κ)W), which is 2ΔP/W for κ = 1;
- the exact momentum solution. With w = v/v_h, u = V_c/v_h and p = ΔP/(T v_h), momentum gives
  u = 1/w − w and the power balance p = κ(w − 1) + u, so (κ − 1)w² − (κ + p)w + 1 = 0 and
  w = 2/((κ + p) + √((κ + p)² − 4(κ − 1))). For κ = 1 this is w = 1/(1 + p) and
  V_c = (v_h + ΔP/T) − v_h²/(v_h + ΔP/T).

For κ = 1 the relative error of the approximation is exactly (2ΔP/W − V_c)/V_c = p/(2 + p): it
over-predicts, always. The notes' condition ΔC_Q/C_T ≪ √(C_T/2) is p ≪ 1 (ΔC_Q/C_T = ΔP/(TΩR),
√(C_T/2) = v_h/ΩR); the results flag it as met where p < :data:`SMALL_CLIMB_LIMIT` = 0.1, i.e. an
over-prediction below p/(2 + p) ≈ 5 % (for κ = 1).

Validity: normal working state (V_c ≥ 0, ΔP ≥ 0), uniform inflow, profile power independent of the
climb rate, 1 ≤ κ < 2 (at κ = 2 the linearised climb no longer costs power). Descent lives in
:mod:`rotor_engine.descent`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rotor_engine.axial.blade_element import uniform_inflow_bet
from rotor_engine.conditions import Conditions, as_conditions
from rotor_engine.errors import OutsideValidityError, RotorEngineError, require
from rotor_engine.inflow.momentum import axial_momentum, hover_induced_velocity
from rotor_engine.rotor import Rotor

#: Largest p = ΔP/(T v_h) = (ΔC_Q/C_T)/√(C_T/2) at which the small-climb approximation is flagged valid [-].
SMALL_CLIMB_LIMIT = 0.1


def _check_kappa(induced_power_factor: float) -> None:
    if not 1.0 <= induced_power_factor < 2.0:
        raise OutsideValidityError("induced power factor must lie in [1, 2)", parameter="induced_power_factor")


@dataclass(frozen=True)
class ClimbPowerResult:
    """Power in vertical climb per operating point (SI units; arrays broadcast over the inputs).

    Attributes
    ----------
    power : ndarray
        P = κTv + TV_c + P_0 [W].
    induced_power : ndarray
        κTv [W].
    climb_power : ndarray
        T V_c [W].
    profile_power : ndarray
        P_0 [W], the same as in hover.
    hover_power : ndarray
        P(0) = κT v_h + P_0 [W].
    excess_power : ndarray
        ΔP = P − P(0) [W].
    induced_velocity : ndarray
        v [m/s].
    hover_induced_velocity : ndarray
        v_h [m/s].
    climb_rate : ndarray
        V_c [m/s].
    """

    power: np.ndarray
    induced_power: np.ndarray
    climb_power: np.ndarray
    profile_power: np.ndarray
    hover_power: np.ndarray
    excess_power: np.ndarray
    induced_velocity: np.ndarray
    hover_induced_velocity: np.ndarray
    climb_rate: np.ndarray


def climb_power(
    weight, rotor_radius: float, air_density: float, climb_rate, induced_power_factor: float = 1.0,
    profile_power=0.0,
) -> ClimbPowerResult:
    """Power against climb rate from momentum theory, P = κTv + TV_c + P_0 (§2.3).

    Parameters
    ----------
    weight : array_like
        Weight carried by the rotor, T = W [N], > 0.
    rotor_radius : float
        R [m].
    air_density : float
        ρ [kg/m^3].
    climb_rate : array_like
        V_c [m/s], ≥ 0; broadcasts against ``weight``.
    induced_power_factor : float
        κ in [1, 2) [-].
    profile_power : array_like
        P_0 [W], ≥ 0, independent of the climb rate (§2.3).

    Returns
    -------
    ClimbPowerResult
    """
    _check_kappa(induced_power_factor)
    profile_power = np.asarray(profile_power, dtype=float)
    require(profile_power >= 0, OutsideValidityError, "profile power must be >= 0", parameter="profile_power")
    climb = axial_momentum(weight, rotor_radius, air_density, climb_rate,
                           induced_power_factor=induced_power_factor)  # Eqs. (2.3.32)–(2.3.33)
    hover_power = induced_power_factor * np.asarray(weight, dtype=float) * climb.hover_induced_velocity
    return _climb_power_result(climb.induced_power, climb.climb_power, profile_power, hover_power,
                               climb.induced_velocity, climb.hover_induced_velocity,
                               np.broadcast_to(np.asarray(climb_rate, dtype=float), climb.power.shape))


def _climb_power_result(induced, climbing, profile, hover_induced, v, v_h, climb_rate):
    induced, climbing, profile, hover_induced, v, v_h, climb_rate = np.broadcast_arrays(
        induced, climbing, profile, hover_induced, v, v_h, climb_rate)
    power = induced + climbing + profile
    hover_power = hover_induced + profile
    return ClimbPowerResult(
        power=power,
        induced_power=induced,
        climb_power=climbing,
        profile_power=profile,
        hover_power=hover_power,
        excess_power=power - hover_power,
        induced_velocity=v,
        hover_induced_velocity=v_h,
        climb_rate=climb_rate,
    )


def climb_power_bet(
    rotor: Rotor, conditions: Conditions | float, air_density: float | None = None, weight=None, climb_rate=None,
    induced_power_factor: float = 1.0,
) -> ClimbPowerResult:
    """Power against climb rate of a given rotor from uniform-inflow BET, Eqs. (2.2.17)–(2.2.26), §2.3.

    The profile power is the rotor's, from its drag polynomial at the mean angle of attack 6C_T/(σa),
    which depends on the thrust only, so it is the same at every climb rate (as §2.3 assumes).

    Parameters
    ----------
    rotor : Rotor
        Geometry and airfoil.
    conditions : Conditions
        Rotor speed Ω and air density ρ; the older call passes Ω [rad/s] here and ρ [kg/m^3] as ``air_density``
        (with a Conditions, give ``weight`` and ``climb_rate`` by name).
    weight : array_like
        T = W [N], > 0.
    climb_rate : array_like
        V_c [m/s], ≥ 0; broadcasts against ``weight``.
    induced_power_factor : float
        κ in [1, 2) [-].

    Returns
    -------
    ClimbPowerResult
    """
    conditions = as_conditions(conditions, air_density)
    if weight is None or climb_rate is None:
        raise RotorEngineError("give the weight and the climb rate", parameter="weight" if weight is None
                               else "climb_rate")
    _check_kappa(induced_power_factor)
    weight, climb_rate = np.broadcast_arrays(np.asarray(weight, dtype=float), np.asarray(climb_rate, dtype=float))
    climbing = uniform_inflow_bet(rotor, conditions, thrust=weight, climb_rate=climb_rate,
                                  induced_power_factor=induced_power_factor)
    v_h = hover_induced_velocity(weight, rotor.disk_area, conditions.air_density)  # Eq. (1.1.8)
    return _climb_power_result(climbing.induced_power, climbing.climb_power, climbing.profile_power,
                               induced_power_factor * weight * v_h, climbing.induced_velocity, v_h, climb_rate)


@dataclass(frozen=True)
class ClimbRateResult:
    """Climb rate from excess power, small-climb approximation and exact momentum side by side.

    Attributes
    ----------
    climb_rate : ndarray
        Exact momentum climb rate V_c [m/s].
    small_climb_rate : ndarray
        Small-climb approximation 2ΔP/((2 − κ)W), Eq. (2.3.34) [m/s].
    relative_difference : ndarray
        (small_climb_rate − climb_rate)/climb_rate [-] (0 where ΔP = 0); p/(2 + p) for κ = 1.
    excess_power_ratio : ndarray
        p = ΔP/(T v_h) = (ΔC_Q/C_T)/√(C_T/2) [-].
    small_climb_valid : ndarray of bool
        p < :data:`SMALL_CLIMB_LIMIT`.
    induced_velocity : ndarray
        v at the exact climb rate [m/s].
    hover_induced_velocity : ndarray
        v_h [m/s].
    warnings : tuple of str
        Validity warnings: the small-climb approximation used beyond :data:`SMALL_CLIMB_LIMIT`.
    """

    climb_rate: np.ndarray
    small_climb_rate: np.ndarray
    relative_difference: np.ndarray
    excess_power_ratio: np.ndarray
    small_climb_valid: np.ndarray
    induced_velocity: np.ndarray
    hover_induced_velocity: np.ndarray
    warnings: tuple[str, ...] = ()


def _exact_climb(p, kappa):
    """w = v/v_h and u = V_c/v_h from p = ΔP/(T v_h).

    w is the root of (κ − 1)w² − (κ + p)w + 1 = 0 that tends to 1 as p → 0.
    """
    s = kappa + p
    w = 2.0 / (s + np.sqrt(s**2 - 4.0 * (kappa - 1.0)))  # cancellation-free root; 1/(1 + p) for κ = 1
    return w, 1.0 / w - w  # momentum: u = 1/w − w, Eq. (2.3.33) with v(V_c + v) = v_h²


def _relative(approx, exact):
    return np.divide(approx - exact, exact, out=np.zeros_like(exact), where=exact > 0)


def climb_rate_from_excess_power(
    weight, rotor_radius: float, air_density: float, excess_power, induced_power_factor: float = 1.0,
) -> ClimbRateResult:
    """Vertical climb rate bought by an excess power ΔP over hover, §2.3.

    Inverse of :func:`climb_power`: ΔP = κT(v − v_h) + TV_c with v from momentum.

    Parameters
    ----------
    weight : array_like
        T = W [N], > 0.
    rotor_radius : float
        R [m].
    air_density : float
        ρ [kg/m^3].
    excess_power : array_like
        ΔP = P − P_hover [W], ≥ 0; broadcasts against ``weight``.
    induced_power_factor : float
        κ in [1, 2) [-].

    Returns
    -------
    ClimbRateResult

    Examples
    --------
    With κ = 1 and ΔP = T v_h (p = 1): exact V_c = 1.5 v_h, the approximation gives 2 v_h.

    >>> from rotor_engine.momentum import hover_induced_velocity
    >>> v_h = float(hover_induced_velocity(1000.0, np.pi, 1.225))
    >>> r = climb_rate_from_excess_power(1000.0, 1.0, 1.225, 1000.0 * v_h)
    >>> round(float(r.climb_rate / v_h), 12), round(float(r.small_climb_rate / v_h), 12)
    (1.5, 2.0)
    """
    _check_kappa(induced_power_factor)
    if not rotor_radius > 0:
        raise OutsideValidityError("rotor_radius must be positive", parameter="rotor_radius")
    air_density = as_conditions(air_density).air_density
    weight, excess_power = np.broadcast_arrays(np.asarray(weight, dtype=float), np.asarray(excess_power, dtype=float))
    require(weight > 0, OutsideValidityError, "weight must be positive", parameter="weight")
    require(excess_power >= 0, OutsideValidityError,
            "excess power must be >= 0 (a power deficit means descent: see rotor_engine.descent)",
            parameter="excess_power")
    v_h = hover_induced_velocity(weight, np.pi * rotor_radius**2, air_density)  # Eq. (1.1.8)
    p = excess_power / (weight * v_h)
    w, u = _exact_climb(p, induced_power_factor)
    exact = u * v_h
    small = 2.0 * excess_power / ((2.0 - induced_power_factor) * weight)  # Eq. (2.3.34), κ-generalised
    return ClimbRateResult(
        climb_rate=exact,
        small_climb_rate=small,
        relative_difference=_relative(small, exact),
        excess_power_ratio=p,
        small_climb_valid=p < SMALL_CLIMB_LIMIT,
        induced_velocity=w * v_h,
        hover_induced_velocity=v_h,
        warnings=() if np.all(p < SMALL_CLIMB_LIMIT) else (
            f"small-climb approximation used beyond dP/(T v_h) = {SMALL_CLIMB_LIMIT:g} at some points: use the exact "
            "climb_rate",),
    )


@dataclass(frozen=True)
class ClimbInflowResult:
    """Nondimensional climb from excess torque, Eqs. (2.3.28)–(2.3.34) (κ = 1, as the notes).

    Attributes
    ----------
    inflow_ratio : ndarray
        λ = (V_c + v)/(ΩR) = ΔC_Q/C_T + √(C_T/2), Eq. (2.3.30) [-].
    hover_inflow_ratio : ndarray
        λ_h = √(C_T/2), Eq. (1.1.9) [-].
    climb_inflow_ratio : ndarray
        Exact λ_c = V_c/(ΩR) = λ − λ_h²/λ (momentum, λ_i λ = λ_h²) [-].
    small_climb_inflow_ratio : ndarray
        λ_c ≈ 2ΔC_Q/C_T, Eq. (2.3.34) [-].
    relative_difference : ndarray
        (small − exact)/exact [-] (0 where ΔC_Q = 0).
    small_climb_valid : ndarray of bool
        (ΔC_Q/C_T)/√(C_T/2) < :data:`SMALL_CLIMB_LIMIT`.
    """

    inflow_ratio: np.ndarray
    hover_inflow_ratio: np.ndarray
    climb_inflow_ratio: np.ndarray
    small_climb_inflow_ratio: np.ndarray
    relative_difference: np.ndarray
    small_climb_valid: np.ndarray


def climb_from_excess_torque(thrust_coefficient, excess_torque_coefficient) -> ClimbInflowResult:
    """Climb inflow from the excess torque coefficient ΔC_Q = C_Q − C_QH, Eqs. (2.3.28)–(2.3.34).

    Parameters
    ----------
    thrust_coefficient : array_like
        C_T = W/(ρA(ΩR)²) [-], > 0.
    excess_torque_coefficient : array_like
        ΔC_Q [-], ≥ 0; broadcasts against ``thrust_coefficient``.

    Returns
    -------
    ClimbInflowResult
    """
    ct, dcq = np.broadcast_arrays(np.asarray(thrust_coefficient, dtype=float),
                                  np.asarray(excess_torque_coefficient, dtype=float))
    require(ct > 0, OutsideValidityError, "thrust coefficient must be positive", parameter="thrust_coefficient")
    require(dcq >= 0, OutsideValidityError, "excess torque coefficient must be >= 0 (climb)",
            parameter="excess_torque_coefficient")
    lam_h = np.sqrt(ct / 2.0)  # Eq. (1.1.9)
    lam = dcq / ct + lam_h  # Eq. (2.3.30)
    lam_c = lam - lam_h**2 / lam  # momentum: (λ − λ_c) λ = λ_h²
    small = 2.0 * dcq / ct  # Eq. (2.3.34)
    return ClimbInflowResult(
        inflow_ratio=lam,
        hover_inflow_ratio=lam_h,
        climb_inflow_ratio=lam_c,
        small_climb_inflow_ratio=small,
        relative_difference=_relative(small, lam_c),
        small_climb_valid=(dcq / ct) / lam_h < SMALL_CLIMB_LIMIT,
    )
