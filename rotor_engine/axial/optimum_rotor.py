"""Optimum hovering rotor, §2.5.1 of the notes.

Every blade section works at the angle of best lift-to-drag ratio α_opt = C_l,opt/a, and the inflow
is uniform (minimum induced power for the thrust). The hover annulus balance (2.5.43),
½ a b c(r) Ω² r² (θ(r) − v/(Ωr)) = 4π r v², with θ = α_opt + v/(Ωr) (2.5.44) becomes
a b c(r) Ω² r α_opt = 8π v², so uniform v needs the hyperbolic taper c(x) = c_t/x, and then

    λ = v/(ΩR) = √( a b c_t α_opt / (8πR) )                (Eq. 2.5.45)
    θ(x) = α_opt + λ/x                                     (Eqs. 2.5.44, 2.5.46)

Performance (small angles, C_l = aα, station integrals from the root cut-out x0 to the tip):

- thrust, blade elements: C_T = ∫ (σ/2) a α_opt x² dx = (σ_t a α_opt/4)(1 − x0²), σ_t = b c_t/(πR);
  momentum over the loaded annuli: C_T = ∫ 4λ² x dx = 2λ²(1 − x0²). The two agree identically by
  Eq. (2.5.45) — this is the consistency of the design. The notes' C_T = 2λ² is the limit x0 → 0.
- induced torque C_Qi = ∫ (σ/2) φ C_l x³ dx = λC_T (φ = λ/x); profile torque with C_d = C_d(α_opt)
  constant along the span, C_Q0 = ∫ (σ/2) C_d x³ dx = σ_t C_d (1 − x0³)/6.
- FM = (C_T^{3/2}/√2)/C_Q (Eq. 2.2.26); with the cut-out, FM ≤ √(1 − x0²) even without drag, because
  the thrust comes from the annulus x0 < x < 1 only.
- thrust-weighted (equivalent) solidity σ_e = 3∫_{x0}^1 σ(x) x² dx = (3/2)σ_t(1 − x0²), so that
  C_T/σ_e = C_l,opt/6, the notes' mean lift coefficient relation C̄_l = 6C_T/σ.

Validity: hover only; a root cut-out 0 < x0 < 0.75 is required (c → ∞ and θ → ∞ as x → 0); small
angles, so a warning is given where the pitch exceeds :data:`PITCH_WARNING_ANGLE`; attached flow
(α_opt below the airfoil's stall angle when known). No tip loss (F = 1, as the notes' derivation).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import minimize_scalar

from rotor_engine.airfoils.models import Airfoil, LinearAirfoil
from rotor_engine.conditions import as_conditions
from rotor_engine.errors import OutsideValidityError, RotorEngineError, require
from rotor_engine.inflow.momentum import dimensional_totals
from rotor_engine.rotor import REFERENCE_STATION, Rotor, Tabulated

#: Pitch above which the small-angle assumption (φ = λ/x ≪ 1) is flagged [rad] (20°).
PITCH_WARNING_ANGLE = np.radians(20.0)
#: Default number of design stations (geometric spacing, dense at the root where c = c_t/x bends most) [-].
DEFAULT_STATION_COUNT = 41
#: Upper bound of the best-L/D search when the airfoil gives no stall angle [rad] (≈ 17°).
BEST_LIFT_TO_DRAG_SEARCH_LIMIT = 0.3


def best_lift_to_drag_angle(airfoil: Airfoil, upper: float | None = None) -> float:
    """Angle of attack of maximum C_l/C_d, α_opt [rad], by bounded scalar search (§2.5.1).

    For the polynomial section C_l = aα, C_d = δ0 + δ1α + δ2α² the answer is √(δ0/δ2) (0.1423 rad for
    the notes' Eq. 2.2.27).

    Parameters
    ----------
    airfoil : Airfoil
        Section aerodynamics.
    upper : float, optional
        Largest angle searched [rad]; default the airfoil's stall angle, else
        :data:`BEST_LIFT_TO_DRAG_SEARCH_LIMIT`.
    """
    if upper is None:
        upper = airfoil.stall_angle if airfoil.stall_angle is not None else BEST_LIFT_TO_DRAG_SEARCH_LIMIT
    if not upper > 0:
        raise OutsideValidityError("the best-L/D search needs a positive upper angle", parameter="upper")

    def negative_ratio(alpha):
        return -float(airfoil.lift_coefficient(alpha) / airfoil.drag_coefficient(alpha))

    found = minimize_scalar(negative_ratio, bounds=(1e-6, upper), method="bounded", options={"xatol": 1e-12})
    return float(found.x)


@dataclass(frozen=True)
class OptimumRotorDesign:
    """An optimum hovering rotor and its performance (§2.5.1). Arrays broadcast over the design target;
    spanwise arrays carry the stations on their last axis.

    Attributes
    ----------
    stations : ndarray
        x = r/R of the design grid, from the root cut-out to the tip, including 0.75 [-].
    chord : ndarray
        c(x) = c_t/x [m].
    pitch : ndarray
        θ(x) = α_opt + λ/x, Eq. (2.5.46) [rad].
    local_solidity : ndarray
        σ(x) = b c(x)/(πR) [-].
    inflow_angle : ndarray
        φ(x) = λ/x [rad].
    inflow_ratio : ndarray
        Uniform λ = v/(ΩR), Eq. (2.5.45) [-].
    induced_velocity : ndarray
        v = λΩR [m/s].
    tip_chord : ndarray
        c_t [m].
    tip_solidity : ndarray
        σ_t = b c_t/(πR) [-].
    equivalent_solidity : ndarray
        Thrust-weighted σ_e = 3∫_{x0}^1 σ x² dx = 1.5 σ_t (1 − x0²) [-].
    design_angle_of_attack : ndarray
        α_opt [rad].
    design_lift_coefficient : ndarray
        C_l,opt = a α_opt [-].
    profile_drag_coefficient : ndarray
        C_d(α_opt) [-].
    collective : ndarray
        θ(0.75) [rad], the collective of :func:`rotor_from_design`'s rotor.
    root_pitch : ndarray
        θ(x0) [rad], the largest pitch on the blade.
    thrust_coefficient : ndarray
        C_T = 2λ²(1 − x0²) [-].
    ct_over_sigma : ndarray
        C_T/σ_e = C_l,opt/6 [-].
    induced_torque_coefficient, profile_torque_coefficient, torque_coefficient, power_coefficient : ndarray
        C_Qi = λC_T, C_Q0 = σ_t C_d (1 − x0³)/6, C_Q = C_P = C_Qi + C_Q0 [-].
    figure_of_merit : ndarray
        (C_T^{3/2}/√2)/C_Q, Eq. (2.2.26) [-].
    thrust : ndarray
        T [N].
    torque : ndarray
        Q [N m].
    power, induced_power, profile_power : ndarray
        P = QΩ and its parts [W].
    blade_count, rotor_radius, tip_speed, air_density, root_cutout, airfoil
        The inputs: b [-], R [m], ΩR [m/s], ρ [kg/m^3], x0 [-], the section.
    warnings : tuple of str
        Validity warnings (large pitch, best-L/D angle at the search limit).
    """

    stations: np.ndarray
    chord: np.ndarray
    pitch: np.ndarray
    local_solidity: np.ndarray
    inflow_angle: np.ndarray
    inflow_ratio: np.ndarray
    induced_velocity: np.ndarray
    tip_chord: np.ndarray
    tip_solidity: np.ndarray
    equivalent_solidity: np.ndarray
    design_angle_of_attack: np.ndarray
    design_lift_coefficient: np.ndarray
    profile_drag_coefficient: np.ndarray
    collective: np.ndarray
    root_pitch: np.ndarray
    thrust_coefficient: np.ndarray
    ct_over_sigma: np.ndarray
    induced_torque_coefficient: np.ndarray
    profile_torque_coefficient: np.ndarray
    torque_coefficient: np.ndarray
    power_coefficient: np.ndarray
    figure_of_merit: np.ndarray
    thrust: np.ndarray
    torque: np.ndarray
    power: np.ndarray
    induced_power: np.ndarray
    profile_power: np.ndarray
    blade_count: int
    rotor_radius: float
    tip_speed: float
    air_density: float
    root_cutout: float
    airfoil: Airfoil = field(default_factory=LinearAirfoil)
    warnings: tuple[str, ...] = ()


def _design_stations(root_cutout, stations, station_count):
    """Design grid: given stations or a geometric grid from x0 to 1, always with x0, 0.75 and 1."""
    if stations is None:
        if station_count < 2:
            raise OutsideValidityError("at least two stations are needed", parameter="station_count")
        grid = np.geomspace(root_cutout, 1.0, station_count)  # uniform relative step: c = c_t/x
    else:
        grid = np.asarray(stations, dtype=float)
        if grid.ndim != 1:
            raise OutsideValidityError("stations must be a 1-D array", parameter="stations")
        require((grid >= root_cutout) & (grid <= 1.0), OutsideValidityError,
                "stations must lie between the root cut-out and the tip", parameter="stations")
    return np.unique(np.concatenate([grid, [root_cutout, REFERENCE_STATION, 1.0]]))


def optimum_rotor(
    blade_count: int,
    rotor_radius: float,
    tip_speed: float,
    air_density: float,
    airfoil: Airfoil | None = None,
    *,
    design_lift_coefficient=None,
    design_angle_of_attack=None,
    thrust=None,
    thrust_coefficient=None,
    tip_chord=None,
    root_cutout: float = 0.1,
    stations=None,
    station_count: int = DEFAULT_STATION_COUNT,
) -> OptimumRotorDesign:
    """Design the optimum hovering rotor for a target, Eqs. (2.5.43)–(2.5.46), and its performance.

    Give exactly one of ``thrust``, ``thrust_coefficient``, ``tip_chord``; at most one of
    ``design_lift_coefficient``, ``design_angle_of_attack`` (neither: the airfoil's best-L/D angle,
    :func:`best_lift_to_drag_angle`). Targets and design angle broadcast together.

    Parameters
    ----------
    blade_count : int
        b [-], ≥ 1.
    rotor_radius : float
        R [m], > 0.
    tip_speed : float
        ΩR [m/s], > 0.
    air_density : float
        ρ [kg/m^3], > 0.
    airfoil : Airfoil, optional
        Section: its lift-curve slope a and drag C_d(α); default the notes' :class:`LinearAirfoil`.
    design_lift_coefficient : array_like, optional
        C_l,opt [-], > 0; α_opt = C_l,opt/a.
    design_angle_of_attack : array_like, optional
        α_opt [rad], > 0.
    thrust : array_like, optional
        Target thrust T [N], > 0.
    thrust_coefficient : array_like, optional
        Target C_T = T/(ρA(ΩR)²) [-], > 0.
    tip_chord : array_like, optional
        Tip chord c_t [m], > 0.
    root_cutout : float
        x0 [-], 0 < x0 < 0.75.
    stations : array_like, optional
        Design stations x [-] in [x0, 1]; x0, 0.75 and 1 are always added.
    station_count : int
        Number of geometrically spaced stations when ``stations`` is not given.

    Returns
    -------
    OptimumRotorDesign
    """
    airfoil = LinearAirfoil() if airfoil is None else airfoil
    targets = {"thrust": thrust, "thrust_coefficient": thrust_coefficient, "tip_chord": tip_chord}
    given = [name for name, value in targets.items() if value is not None]
    if len(given) != 1:
        raise RotorEngineError("give exactly one of thrust, thrust_coefficient, tip_chord")
    if design_lift_coefficient is not None and design_angle_of_attack is not None:
        raise RotorEngineError("give at most one of design_lift_coefficient, design_angle_of_attack")
    if int(blade_count) != blade_count or blade_count < 1:
        raise OutsideValidityError("blade count must be a positive integer", parameter="blade_count")
    for name, value in (("rotor_radius", rotor_radius), ("tip_speed", tip_speed)):
        if not value > 0:
            raise OutsideValidityError(f"{name} must be positive", parameter=name)
    air_density = as_conditions(air_density).air_density
    if not 0.0 < root_cutout < REFERENCE_STATION:
        raise OutsideValidityError(
            "the optimum rotor needs a root cut-out 0 < x0 < 0.75: its chord c_t/x and pitch "
            "alpha_opt + lambda/x grow without bound at the centre", parameter="root_cutout")
    a = airfoil.lift_curve_slope
    warnings = []
    if design_lift_coefficient is not None:
        alpha = np.asarray(design_lift_coefficient, dtype=float) / a  # α_opt = C_l,opt/a
        alpha_name = "design_lift_coefficient"
    elif design_angle_of_attack is not None:
        alpha = np.asarray(design_angle_of_attack, dtype=float)
        alpha_name = "design_angle_of_attack"
    else:
        alpha = np.asarray(best_lift_to_drag_angle(airfoil))
        alpha_name = "airfoil"
        limit = airfoil.stall_angle if airfoil.stall_angle is not None else BEST_LIFT_TO_DRAG_SEARCH_LIMIT
        if alpha > 0.999 * limit:
            warnings.append("the best-L/D angle lies at the search limit: C_l/C_d still rises there")
    require(alpha > 0, OutsideValidityError, "the design angle of attack must be positive", parameter=alpha_name)
    if airfoil.stall_angle is not None:
        require(alpha < airfoil.stall_angle, OutsideValidityError,
                "the design angle of attack exceeds the airfoil's stall angle", parameter=alpha_name)
    target = np.asarray(targets[given[0]], dtype=float)
    require(target > 0, OutsideValidityError, f"{given[0]} must be positive", parameter=given[0])
    target, alpha = np.broadcast_arrays(target, alpha)

    b, R, x0 = int(blade_count), float(rotor_radius), float(root_cutout)
    area = np.pi * R**2
    dynamic = air_density * area * tip_speed**2  # ρA(ΩR)²
    if given[0] == "tip_chord":
        c_t = target
        lam = np.sqrt(a * b * c_t * alpha / (8.0 * np.pi * R))  # Eq. (2.5.45)
    else:
        ct_target = target / dynamic if given[0] == "thrust" else target
        lam = np.sqrt(ct_target / (2.0 * (1.0 - x0**2)))  # C_T = 2λ²(1 − x0²)
        c_t = 8.0 * np.pi * R * lam**2 / (a * b * alpha)  # Eq. (2.5.45) solved for c_t

    if np.any(c_t / x0 > R):
        warnings.append("the root chord c_t/x0 exceeds the radius: not a buildable blade (raise the blade count, "
                        "the root cut-out or the design lift coefficient)")
    x = _design_stations(x0, stations, station_count)
    sigma_t = b * c_t / (np.pi * R)
    chord = c_t[..., None] / x  # c(x) = c_t R/r, §2.5.1
    pitch = alpha[..., None] + lam[..., None] / x  # Eq. (2.5.46)
    ct = 0.25 * sigma_t * a * alpha * (1.0 - x0**2)  # ∫(σ/2) a α_opt x² dx, = 2λ²(1 − x0²) by Eq. (2.5.45)
    cd = np.asarray(airfoil.drag_coefficient(alpha), dtype=float)
    cqi = lam * ct  # ∫(σ/2) φ C_l x³ dx with φ = λ/x
    cq0 = sigma_t * cd * (1.0 - x0**3) / 6.0  # ∫(σ/2) C_d x³ dx with σ = σ_t/x
    cq = cqi + cq0  # C_P = C_Q, Eq. (2.2.20)
    sigma_e = 1.5 * sigma_t * (1.0 - x0**2)  # 3∫σ x² dx over the blade
    root_pitch = alpha + lam / x0
    if np.any(root_pitch > PITCH_WARNING_ANGLE):
        warnings.append(
            f"the pitch at the root cut-out exceeds {np.degrees(PITCH_WARNING_ANGLE):.0f} deg: the small-angle "
            "inflow (phi = lambda/x) of the design degrades inboard; consider a larger root cut-out")
    return OptimumRotorDesign(
        stations=x,
        chord=chord,
        pitch=pitch,
        local_solidity=b * chord / (np.pi * R),
        inflow_angle=lam[..., None] / x,
        inflow_ratio=lam,
        induced_velocity=lam * tip_speed,
        tip_chord=c_t,
        tip_solidity=sigma_t,
        equivalent_solidity=sigma_e,
        design_angle_of_attack=alpha,
        design_lift_coefficient=a * alpha,
        profile_drag_coefficient=cd,
        collective=alpha + lam / REFERENCE_STATION,
        root_pitch=root_pitch,
        thrust_coefficient=ct,
        ct_over_sigma=ct / sigma_e,
        induced_torque_coefficient=cqi,
        profile_torque_coefficient=cq0,
        torque_coefficient=cq,
        power_coefficient=cq,
        figure_of_merit=ct**1.5 / np.sqrt(2.0) / cq,  # Eq. (2.2.26)
        **dimensional_totals(ct, cq, cqi, cq0, None, air_density, R, tip_speed),
        blade_count=b,
        rotor_radius=R,
        tip_speed=float(tip_speed),
        air_density=float(air_density),
        root_cutout=x0,
        airfoil=airfoil,
        warnings=tuple(warnings),
    )


def rotor_from_design(design: OptimumRotorDesign) -> Rotor:
    """A :class:`~rotor_engine.rotor.Rotor` with the design's chord and twist tables.

    Chord and twist are :class:`~rotor_engine.rotor.Tabulated` over the design stations (piecewise
    linear in between, so off-station values carry the interpolation error of c_t/x and λ/x); the twist
    table holds θ(x) in rad and 0.75 is a station, so ``rotor.pitch(design.collective, x)`` reproduces
    θ(x) at the stations. Root cut-out and airfoil are the design's.

    Parameters
    ----------
    design : OptimumRotorDesign
        A single design (scalar target).

    Returns
    -------
    Rotor
    """
    if np.ndim(design.inflow_ratio) != 0:
        raise RotorEngineError("build a rotor from one design at a time (scalar target)", parameter="design")
    stations = tuple(float(x) for x in design.stations)
    return Rotor(
        radius=design.rotor_radius,
        blade_count=design.blade_count,
        chord=Tabulated(stations, tuple(float(c) for c in design.chord)),
        twist=Tabulated(stations, tuple(float(t) for t in design.pitch)),
        root_cutout=design.root_cutout,
        airfoil=design.airfoil,
    )
