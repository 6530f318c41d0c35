"""Momentum (actuator-disk) theory in hover and axial climb, §1.1 and §2.3 of the notes.

Assumptions: uniform inflow over the disk, no swirl, incompressible flow, normal working state
(V_c ≥ 0). Descent lives in :mod:`rotor_engine.descent`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rotor_engine.errors import OutsideValidityError, require
from rotor_engine.numerics.operating import sqrt


def hover_induced_velocity(thrust, disk_area, air_density):
    """Hover induced velocity v_h = √(T / (2ρA)), Eq. (1.1.8).

    Parameters
    ----------
    thrust : array_like
        Rotor thrust T [N], > 0.
    disk_area : float
        Disk area A [m^2].
    air_density : float
        Air density ρ [kg/m^3].

    Returns
    -------
    ndarray
        v_h [m/s].
    """
    return np.sqrt(np.asarray(thrust, dtype=float) / (2.0 * air_density * disk_area))  # Eq. (1.1.8)


def thrust_coefficient(thrust, rotor_radius, omega, air_density):
    """C_T = T / (ρ A (ΩR)²) [-] for thrust T [N], radius R [m], rotor speed Ω [rad/s], density ρ [kg/m^3]."""
    return np.asarray(thrust, dtype=float) / (air_density * np.pi * rotor_radius**2 * (omega * rotor_radius) ** 2)


def dimensional_totals(ct, cq, induced, profile, climb, air_density, rotor_radius, tip_speed) -> dict:
    """Rotor totals from coefficients on disk area and tip speed (notes §2.2): thrust T = C_T ρA(ΩR)² [N],
    torque Q = C_Q ρA(ΩR)²R [N m], and power, induced, profile and climb power C_P ρA(ΩR)³ [W], with C_P = C_Q
    (Eq. 2.2.20) split as in Eq. (2.2.17). ``climb`` None (a hover-only analysis) leaves out climb_power.
    ρ [kg/m^3], R [m], ΩR [m/s]; the coefficients broadcast."""
    dynamic = air_density * (np.pi * rotor_radius**2) * tip_speed**2  # ρA(ΩR)²
    power_scale = dynamic * tip_speed
    totals = {
        "thrust": ct * dynamic,
        "torque": cq * dynamic * rotor_radius,
        "power": cq * power_scale,
        "induced_power": induced * power_scale,
        "profile_power": profile * power_scale,
    }
    if climb is not None:
        totals["climb_power"] = climb * power_scale
    return totals


def momentum_inflow_ratio(thrust_coefficient, climb_inflow_ratio):
    """Uniform inflow λ = (V_c + v)/(ΩR) [-] closing C_T = 2λ(λ − λ_c), Eq. (2.3.33) nondimensional:
    λ = λ_c/2 + √(λ_c²/4 + C_T/2), for C_T ≥ 0 and λ_c = V_c/(ΩR) ≥ 0 (hover: λ_h = √(C_T/2), Eq. 1.1.9). The two
    broadcast; a single point stays a numpy scalar and rounds as the same point of a sweep."""
    lam_c = climb_inflow_ratio
    return 0.5 * lam_c + sqrt(0.25 * lam_c * lam_c + 0.5 * thrust_coefficient)  # x * x: a scalar's x**2 uses pow()


def climb_induced_velocity_ratio(climb_ratio):
    """Induced velocity in climb v/v_h for x = V_c/v_h ≥ 0, from T = 2ρA(V_c + v)v, Eq. (2.3.32).

    Written as v/v_h = 1 / (x/2 + √(x²/4 + 1)), the cancellation-free form of −x/2 + √(x²/4 + 1)
    (Eq. 2.5.51 solved for v). Tends to 1 as x → 0 and to 1/x as x → ∞.

    Parameters
    ----------
    climb_ratio : array_like
        x = V_c / v_h [-], ≥ 0.
    """
    x = np.asarray(climb_ratio, dtype=float)
    return 1.0 / (0.5 * x + np.sqrt(0.25 * x**2 + 1.0))


@dataclass(frozen=True)
class MomentumResult:
    """Actuator-disk results per operating point (SI units; arrays broadcast over the inputs).

    Attributes: thrust T [N] and climb_rate V_c [m/s] (the inputs, broadcast), induced_velocity v [m/s],
    hover_induced_velocity v_h [m/s], far_wake_velocity w = 2v, the induced velocity far downstream [m/s],
    mass_flow ṁ = ρA(V_c + v) [kg/s], induced_power κTv [W], climb_power T V_c [W], ideal_power T(V_c + v) [W],
    power (induced + climb) [W], disk_loading T/A [N/m^2], power_loading T/P [N/W], and when a rotor speed is
    given thrust_coefficient C_T and inflow_ratio λ = (V_c + v)/(ΩR) [-] (else None).
    """

    thrust: np.ndarray
    climb_rate: np.ndarray
    induced_velocity: np.ndarray
    hover_induced_velocity: np.ndarray
    far_wake_velocity: np.ndarray
    mass_flow: np.ndarray
    induced_power: np.ndarray
    climb_power: np.ndarray
    ideal_power: np.ndarray
    power: np.ndarray
    disk_loading: np.ndarray
    power_loading: np.ndarray
    thrust_coefficient: np.ndarray | None
    inflow_ratio: np.ndarray | None


def axial_momentum(
    thrust, rotor_radius, air_density, climb_rate=0.0, omega=None, induced_power_factor=1.0
) -> MomentumResult:
    """Momentum theory of a rotor in hover or axial climb, §1.1 and §2.3.

    Parameters
    ----------
    thrust : array_like
        Rotor thrust T [N], > 0.
    rotor_radius : float
        Rotor radius R [m].
    air_density : float
        Air density ρ [kg/m^3].
    climb_rate : array_like
        Climb velocity V_c [m/s], ≥ 0; broadcasts against ``thrust``.
    omega : float, optional
        Rotor speed Ω [rad/s]; gives C_T and λ.
    induced_power_factor : float
        κ ≥ 1 multiplying the ideal induced power (non-uniform inflow, tip loss) [-].

    Returns
    -------
    MomentumResult
    """
    thrust, climb_rate = np.broadcast_arrays(
        np.asarray(thrust, dtype=float), np.asarray(climb_rate, dtype=float)
    )
    require(thrust > 0, OutsideValidityError, "momentum theory needs a positive thrust", parameter="thrust")
    require(
        climb_rate >= 0,
        OutsideValidityError,
        "climb momentum theory holds for climb_rate >= 0 (normal working state)",
        parameter="climb_rate",
    )
    if induced_power_factor < 1:
        raise OutsideValidityError("induced power factor must be >= 1", parameter="induced_power_factor")
    area = np.pi * rotor_radius**2
    v_h = hover_induced_velocity(thrust, area, air_density)  # Eq. (1.1.8)
    v = v_h * climb_induced_velocity_ratio(climb_rate / v_h)  # Eq. (2.3.32)
    return disk_performance(thrust, climb_rate, v, rotor_radius, air_density, omega, induced_power_factor)


def disk_performance(thrust, climb_rate, induced_velocity, rotor_radius, air_density, omega=None,
                     induced_power_factor=1.0) -> MomentumResult:
    """Actuator-disk quantities for a known induced velocity (any axial state), §1.1.

    Parameters
    ----------
    thrust, climb_rate, induced_velocity : array_like
        T [N] (> 0), V_c [m/s] (signed) and v [m/s], broadcast together.
    rotor_radius : float
        R [m].
    air_density : float
        ρ [kg/m^3].
    omega : float, optional
        Ω [rad/s]; gives C_T and λ.
    induced_power_factor : float
        κ on the induced power [-].

    Returns
    -------
    MomentumResult
        ``power_loading`` is NaN where the power is not positive (descent at or below ideal
        autorotation), where T/P has no meaning.
    """
    thrust, climb_rate, v = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (thrust, climb_rate,
                                                                                         induced_velocity)))
    area = np.pi * rotor_radius**2
    induced_power = induced_power_factor * thrust * v
    climb_power = thrust * climb_rate
    power = induced_power + climb_power
    if omega is None:
        ct = lam = None
    else:
        tip_speed = omega * rotor_radius
        ct = thrust / (air_density * area * tip_speed**2)  # C_T definition
        lam = (climb_rate + v) / tip_speed
    return MomentumResult(
        thrust=thrust,
        climb_rate=climb_rate,
        induced_velocity=v,
        hover_induced_velocity=hover_induced_velocity(thrust, area, air_density),  # Eq. (1.1.8)
        far_wake_velocity=2.0 * v,  # Eq. (1.1.7), w = 2v
        mass_flow=air_density * area * (climb_rate + v),  # Eq. (1.1.1)
        induced_power=induced_power,
        climb_power=climb_power,
        ideal_power=thrust * (climb_rate + v),
        power=power,
        disk_loading=thrust / area,  # Eq. (1.1.6)
        power_loading=np.divide(thrust, power, out=np.full_like(power, np.nan), where=power > 0),
        thrust_coefficient=ct,
        inflow_ratio=lam,
    )
