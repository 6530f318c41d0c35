"""Propulsive trim of a single-main-rotor helicopter, and wind-tunnel trim (notes ch. 4; ``docs/physics/trim.md``).

Free flight: the controls (θ₀, θ₁c, θ₁s), the shaft angle α, the inflow λ (hub plane) and, with a tail rotor, the
roll angle φ make the forces along and normal to the flight path, the pitch and roll moments about the c.g., the
momentum inflow equation and the side force vanish. Wind tunnel: at a prescribed shaft angle the controls and λ give
a target C_T with zero flapping or zero hub moments. Both are solved by ``scipy.optimize.root`` (hybr) and accepted
when ‖R‖∞ < 1e-9 (else :class:`TrimNotConvergedError`, code ``trim_not_converged``).

The rotor is a pluggable model (:data:`ROTOR_MODELS`): a factory returning a callable
``model(advance_ratio, inflow_ratio, collective, theta_1c, theta_1s, *, shaft_angle, diagnostics)`` of hub-plane
inputs (collective at 0.75R, control values) that returns an object with the fields ``ct, ch, cy, cq, cmx, cmy,
beta_0, beta_1c, beta_1s`` (hub plane), ``planes``, ``retreating_tip_angle_of_attack``, ``max_angle_of_attack``
and ``warnings``, as :class:`~rotor_engine.forward.closed_form.ClosedFormResult` does. "closed_form" is the
closed forms with harmonic-balance flapping; "numerical" the numerical blade element model
(``rotor_engine.forward.bet``), whose options (harmonics, reversed flow, inflow model, grid) pass through
``model_options``; switched to its limit it gives the closed trim. Any callable of the same interface plugs in with
``rotor_model=``.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import partial

import numpy as np
import scipy.optimize

from rotor_engine import airfoils as _airfoils

from ..errors import ConvergenceError, NoSolutionError, OutsideValidityError, RotorEngineError
from ..inflow.glauert import glauert_inflow
from ..rotor import Linear, Rotor, linear_twist
from .closed_form import (
    COLLECTIVE_STATION,
    COMPRESSIBILITY,
    COMPRESSIBILITY_MACH,
    DEFAULT_STALL_ANGLE,
    BladeProperties,
    closed_form_rotor,
)

#: Trim is accepted when every residual is below this (residuals are ÷ C_W) [-].
TRIM_TOLERANCE = 1e-9
#: xtol of scipy.optimize.root(method="hybr").
SOLVER_XTOL = 1e-13
#: Error code of a trim that failed.
TRIM_NOT_CONVERGED = "trim_not_converged"
#: Planes whose inflow enters the momentum root of the inflow residual: the disk (TPP, default) or the shaft (HP).
MOMENTUM_PLANES = ("tip_path", "hub")


class TrimNotConvergedError(ConvergenceError):
    """The trim residuals did not fall below :data:`TRIM_TOLERANCE` (code ``trim_not_converged``).

    Attributes
    ----------
    residuals : tuple of float
        The residuals where the solver stopped [-].
    """

    def __init__(self, message: str, *, iterations: int, residuals, **kwargs) -> None:
        self.residuals = tuple(float(r) for r in residuals)
        super().__init__(f"{TRIM_NOT_CONVERGED}: {message}", iterations=iterations,
                         residual=float(np.max(np.abs(self.residuals))), **kwargs)


def closed_form_model(blade: BladeProperties, stall_angle: float = DEFAULT_STALL_ANGLE) -> Callable:
    """The closed-form rotor (notes §2.12 with harmonic-balance flapping) as a trim rotor model.

    Parameters
    ----------
    blade : BladeProperties
        σ, a, C_d0, θ_tw, γ, ν_β, K_P.
    stall_angle : float
        α_stall [rad] of the ``blade_stall`` flag.
    """
    return partial(closed_form_rotor, blade, stall_angle=stall_angle)


def equivalent_rotor(blade: BladeProperties, blade_count: int = 4) -> Rotor:
    """A unit-radius rotor with the closed forms' blade: constant chord σπR/b, linear twist, x₀ = 0, linear lift
    with constant C_d0 (its coefficients depend on σ, not on b, without tip loss).

    Parameters
    ----------
    blade : BladeProperties
        σ, a, C_d0, θ_tw.
    blade_count : int
        b [-].
    """
    chord = blade.solidity * np.pi / blade_count
    airfoil = _airfoils.LinearAirfoil(blade.lift_slope, (blade.drag_coefficient, 0.0, 0.0))
    return Rotor(1.0, blade_count, Linear(chord, chord), linear_twist(blade.twist), 0.0, airfoil)


def numerical_model(blade: BladeProperties, stall_angle: float = DEFAULT_STALL_ANGLE, rotor: Rotor | None = None,
                    **options) -> Callable:
    """The numerical blade element model (notes §2.12; ``rotor_engine.forward.bet.forward_rotor``) as a trim rotor
    model, fed the trim's hub-plane mean inflow (its inflow model distributes it).

    Parameters
    ----------
    blade : BladeProperties
        γ, ν_β, K_P (and, without ``rotor``, the blade itself).
    stall_angle : float
        α_stall [rad] of the ``blade_stall`` flag.
    rotor : Rotor, optional
        Geometry and airfoil; default :func:`equivalent_rotor` of ``blade``.
    **options
        Keyword options of ``forward_rotor`` (inflow_model, reversed_flow, drag, tip_loss, azimuth_points,
        radial_points, harmonics, tip_mach, ...).
    """
    from .bet import forward_rotor  # the numerical model imports this package's closed forms

    geometry = equivalent_rotor(blade) if rotor is None else rotor

    def model(advance_ratio, inflow_ratio, collective, theta_1c, theta_1s, *, shaft_angle, diagnostics):
        return forward_rotor(geometry, advance_ratio, collective, theta_1c, theta_1s, lock_number=blade.lock_number,
                             flap_frequency=blade.flap_frequency, pitch_flap_coupling=blade.pitch_flap_coupling,
                             inflow_ratio=inflow_ratio, shaft_angle=shaft_angle, inflow_plane="hub",
                             stall_angle=stall_angle, diagnostics=diagnostics, **options)

    return model


#: Rotor models of the trim: key (exposed by the API) → factory (blade properties, stall angle, **options) → model.
ROTOR_MODELS: dict[str, Callable[..., Callable]] = {"closed_form": closed_form_model, "numerical": numerical_model}


@dataclass(frozen=True)
class TailRotor:
    """Tail rotor position (notes §4.1; ``docs/physics/trim.md``).

    Parameters
    ----------
    arm : float
        ℓ̄ = ℓ/R, distance aft of the main-rotor shaft [-], > 0.
    height : float
        h̄_TR, height of the tail-rotor hub above the c.g. per R [-].
    """

    arm: float
    height: float = 0.0

    def __post_init__(self) -> None:
        if not (self.arm > 0 and np.isfinite(self.arm)):
            raise OutsideValidityError("tail-rotor arm must be positive", parameter="tail_rotor_arm")
        if not np.isfinite(self.height):
            raise OutsideValidityError("tail-rotor height must be finite", parameter="tail_rotor_height")


@dataclass(frozen=True)
class TrimHelicopter:
    """A single-main-rotor helicopter for trim (notes ch. 4; ``docs/physics/trim.md``). Lengths per R are ``bar``
    quantities of the page.

    Parameters
    ----------
    blade : BladeProperties
        Main-rotor blade (σ, a, C_d0, θ_tw, γ, ν_β, K_P).
    weight : float
        W [N], > 0.
    radius : float
        R [m], > 0.
    tip_speed : float
        ΩR [m/s], > 0.
    flat_plate_area : float
        Fuselage drag area f [m²], ≥ 0.
    induced_power_factor : float
        κ [-], > 0, scaling the ideal induced inflow.
    hub_height : float
        h̄, hub above the c.g. per R [-].
    cg_forward : float
        x̄, c.g. forward of the shaft per R [-].
    cg_lateral : float
        ȳ, c.g. toward ψ = 90° from the shaft per R [-].
    tail_rotor : TailRotor, optional
        Tail rotor; without it the roll angle and side-force balance are dropped.
    tail_rotor_power_fraction : float
        k_TR, tail-rotor (and accessory) power per main-rotor power [-], ≥ 0.
    transmission_efficiency : float
        η_m [-], in (0, 1].
    shaft_tilt : float
        Forward tilt of the shaft relative to the fuselage reference [rad].
    """

    blade: BladeProperties
    weight: float
    radius: float
    tip_speed: float
    flat_plate_area: float = 0.0
    induced_power_factor: float = 1.0
    hub_height: float = 0.0
    cg_forward: float = 0.0
    cg_lateral: float = 0.0
    tail_rotor: TailRotor | None = None
    tail_rotor_power_fraction: float = 0.0
    transmission_efficiency: float = 1.0
    shaft_tilt: float = 0.0

    def __post_init__(self) -> None:
        checks = (
            ("weight", self.weight > 0), ("radius", self.radius > 0), ("tip_speed", self.tip_speed > 0),
            ("flat_plate_area", self.flat_plate_area >= 0), ("induced_power_factor", self.induced_power_factor > 0),
            ("tail_rotor_power_fraction", self.tail_rotor_power_fraction >= 0),
            ("transmission_efficiency", 0 < self.transmission_efficiency <= 1),
        )
        for name, ok in checks + tuple((n, True) for n in ("hub_height", "cg_forward", "cg_lateral", "shaft_tilt")):
            if not (ok and np.isfinite(getattr(self, name))):
                raise OutsideValidityError(f"{name} is out of range", parameter=name)
        if self.blade.flap_frequency == 1.0 and self.hub_height <= 0.0:
            raise OutsideValidityError("an articulated rotor (nu_beta = 1, e = 0) trims its moments only through the "
                                       "hub height: hub_height must be positive", parameter="hub_height")

    @property
    def disk_area(self) -> float:
        """A = πR² [m²]."""
        return np.pi * self.radius**2


@dataclass(frozen=True)
class _Condition:
    """Nondimensional flight condition of one free-flight trim."""

    speed: float
    advance_scale: float  # V/ΩR
    flight_path_angle: float
    weight_coefficient: float  # C_W
    drag_coefficient: float  # C_D = ½(f/A)(V/ΩR)²
    force_scale: float  # ρA(ΩR)² [N]
    tip_mach: float | None


@dataclass(frozen=True)
class TrimResult:
    """One trimmed free-flight state (notes ch. 4; ``docs/physics/trim.md``). Angles [rad], hub-plane values.

    Attributes
    ----------
    speed : float
        V along the flight path [m/s].
    flight_path_angle : float
        γ_fp, positive in climb [rad].
    shaft_angle : float
        Hub-plane angle α from the flight path, nose-down positive [rad].
    fuselage_pitch : float
        γ_fp − α + shaft tilt, nose-up positive [rad].
    roll_angle : float
        φ about the flight path, ψ = 90° side down positive [rad] (0 without a tail rotor).
    collective, collective_root : float
        Control pitch at 0.75R and at the root [rad].
    theta_1c, theta_1s : float
        Hub-plane control cyclic [rad].
    beta_0, beta_1c, beta_1s : float
        Coning and hub-plane flapping [rad].
    tip_path_plane_angle : float
        α_TPP = α + β₁c [rad].
    inflow_ratio, induced_inflow_ratio, advance_ratio : float
        λ (hub plane), λ_i = λ − μ tan α, μ = V cos α/ΩR [-].
    ct, ch, cy, cq, cmx, cmy : float
        Rotor coefficients, in-plane forces in the hub plane [-].
    main_rotor_power, required_power : float
        P_MR = C_Qρ A(ΩR)³ and P_req = (1 + k_TR)P_MR/η_m [W].
    tail_rotor_thrust : float
        T_TR = Q/ℓ [N] (0 without a tail rotor).
    rotor : object
        The rotor model's full result at the solution (all planes, stall indicators).
    residuals : tuple of float
        R1…R5 (and R6) at the solution, ÷ C_W [-].
    iterations : int
        Residual evaluations of the solver.
    converged : bool
        ‖R‖∞ < 1e-9.
    warnings : tuple of str
        Flags raised (``reversed_flow``, ``blade_stall``, ``high_blade_loading``, ``compressibility``,
        ``large_angles``).
    """

    speed: float
    flight_path_angle: float
    shaft_angle: float
    fuselage_pitch: float
    roll_angle: float
    collective: float
    collective_root: float
    theta_1c: float
    theta_1s: float
    beta_0: float
    beta_1c: float
    beta_1s: float
    tip_path_plane_angle: float
    inflow_ratio: float
    induced_inflow_ratio: float
    advance_ratio: float
    ct: float
    ch: float
    cy: float
    cq: float
    cmx: float
    cmy: float
    main_rotor_power: float
    required_power: float
    tail_rotor_thrust: float
    rotor: object
    residuals: tuple[float, ...]
    iterations: int
    converged: bool
    warnings: tuple[str, ...]

    @property
    def unknowns(self) -> np.ndarray:
        """The solver's unknowns u = (θ₀, θ₁c, θ₁s, α, λ[, φ]) [rad, -], e.g. to start a neighbouring trim."""
        u = [self.collective_root, self.theta_1c, self.theta_1s, self.shaft_angle, self.inflow_ratio]
        return np.array(u + ([self.roll_angle] if len(self.residuals) == 6 else []))


@dataclass(frozen=True)
class TrimFailure:
    """A sweep point that did not trim: its speed [m/s] and the error's message and residuals."""

    speed: float
    message: str
    residuals: tuple[float, ...]


@dataclass(frozen=True)
class TrimSweep:
    """A speed sweep by continuation (notes ch. 4): the converged points in the given order and the failures."""

    points: tuple[TrimResult, ...]
    failures: tuple[TrimFailure, ...]

    @property
    def speeds(self) -> np.ndarray:
        """Speeds of the converged points [m/s]."""
        return np.array([p.speed for p in self.points])


def _check_momentum_plane(momentum_plane: str) -> None:
    if momentum_plane not in MOMENTUM_PLANES:
        raise RotorEngineError(f"momentum_plane must be one of {MOMENTUM_PLANES}", parameter="momentum_plane")


def _model(blade: BladeProperties, rotor_model, stall_angle: float, model_options: dict | None) -> Callable:
    if callable(rotor_model):
        if model_options:
            raise RotorEngineError("model_options go with a registry key, not a callable", parameter="model_options")
        return rotor_model
    if rotor_model not in ROTOR_MODELS:
        raise RotorEngineError(f"unknown rotor model {rotor_model!r}; choose one of {sorted(ROTOR_MODELS)} or pass "
                               "a callable", parameter="rotor_model")
    return ROTOR_MODELS[rotor_model](blade, stall_angle, **(model_options or {}))


def inflow_residual(lam, lam_i, ct, mu, beta_1c, induced_power_factor: float, momentum_plane: str = "tip_path"):
    """Momentum inflow residual λ_i − κC_T/(2√(μ² + (λ_c + λ_i/κ)²)) [-] (notes §2.8, §4.1; ``docs/physics/trim.md``).

    λ_c is the free-stream inflow through the momentum plane: λ_c,T = λ + μβ₁c − λ_i in the tip-path plane, or
    λ_c,H = λ − λ_i in the hub plane (the simpler textbook trim).

    Parameters
    ----------
    lam : array_like
        Hub-plane inflow λ [-].
    lam_i : array_like
        Induced inflow λ_i [-].
    ct : array_like
        C_T [-].
    mu : array_like
        μ [-].
    beta_1c : array_like
        Hub-plane longitudinal flapping [rad].
    induced_power_factor : float
        κ [-].
    momentum_plane : {"tip_path", "hub"}
        Plane of the momentum root.
    """
    kappa = induced_power_factor
    lam_plane = lam + mu * beta_1c if momentum_plane == "tip_path" else lam  # λ_T = λ + μβ₁c
    lam_c = lam_plane - lam_i
    with np.errstate(divide="ignore", invalid="ignore"):  # a zero root (hover, no flow) is inf: the solver backs off
        return lam_i - kappa * ct / (2.0 * np.sqrt(mu * mu + (lam_c + lam_i / kappa) ** 2))  # Eq. (4.1) R5


def _free_flight_residuals(u, helicopter: TrimHelicopter, condition: _Condition, model, momentum_plane: str,
                           diagnostics: bool = False):
    """R1…R5 (R6 with a tail rotor), each ÷ C_W, and the rotor state at u = (θ₀, θ₁c, θ₁s, α, λ[, φ])."""
    theta_0, t1c, t1s, alpha, lam = u[:5]
    phi = u[5] if helicopter.tail_rotor is not None else 0.0
    mu = condition.advance_scale * np.cos(alpha)  # μ = V cos α/ΩR
    rotor = model(mu, lam, theta_0 + COLLECTIVE_STATION * helicopter.blade.twist, t1c, t1s, shaft_angle=alpha,
                  diagnostics=diagnostics)
    ct, ch, cy = rotor.ct, rotor.ch, rotor.cy
    cw, gam = condition.weight_coefficient, condition.flight_path_angle
    lam_i = lam - mu * np.tan(alpha)  # λ_i = λ − μ tan α
    h = helicopter.hub_height
    residuals = [
        ct * np.sin(alpha) - ch * np.cos(alpha) - condition.drag_coefficient - cw * np.sin(gam),  # R1 along the path
        ct * np.cos(alpha) + ch * np.sin(alpha) - cw * np.cos(gam) * np.cos(phi),  # R2 normal to the path
        rotor.cmy + h * ch - helicopter.cg_forward * ct,  # R3 pitch about the c.g.
        rotor.cmx + h * cy + helicopter.cg_lateral * ct,  # R4 roll about the c.g.
        inflow_residual(lam, lam_i, ct, mu, rotor.beta_1c, helicopter.induced_power_factor, momentum_plane),  # R5
    ]
    if helicopter.tail_rotor is not None:
        ct_tr = rotor.cq / helicopter.tail_rotor.arm  # C_T,TR = C_Q/ℓ̄
        residuals[3] += helicopter.tail_rotor.height * ct_tr
        residuals.append(cy + ct_tr + cw * np.cos(gam) * np.sin(phi))  # R6 side force
    return np.array(residuals, dtype=float) / cw, rotor


def _starting_point(helicopter: TrimHelicopter, condition: _Condition) -> np.ndarray:
    """The page's start: α from the force balance, C_T = √(C_W² + C_D²), Glauert λ, zero-flapping controls."""
    blade = helicopter.blade
    cw, cd, gam = condition.weight_coefficient, condition.drag_coefficient, condition.flight_path_angle
    alpha = np.arctan2(cd + cw * np.sin(gam), cw * np.cos(gam))  # α = atan((D + W sin γ)/(W cos γ))
    ct = np.hypot(cw, cd)
    mu = condition.advance_scale * np.cos(alpha)
    lam = float(glauert_inflow(ct, mu, alpha, helicopter.induced_power_factor).inflow_ratio)
    theta_0, t1c, t1s = _zero_flapping_controls(blade, mu, lam, ct)
    u = [theta_0, t1c, t1s, alpha, lam]
    return np.array(u + ([0.0] if helicopter.tail_rotor is not None else []))


def _solve(function, start) -> tuple[np.ndarray, np.ndarray, int]:
    """scipy.optimize.root (hybr, xtol 1e-13) on ``function`` from ``start``.

    The start is evaluated first, so a state the rotor model refuses there (e.g. μ beyond its range) raises the
    model's own error. A non-finite residual on the way is replaced by a large one (the search backs off); a state
    the model refuses on the way stops the search with :class:`TrimNotConvergedError` and the last residuals.
    """
    last = [np.asarray(function(start), dtype=float)]

    def guarded(u):
        residuals = np.asarray(function(u), dtype=float)
        if not np.all(np.isfinite(residuals)):
            return np.full_like(residuals, 1e6)
        last[0] = residuals
        return residuals

    try:
        solution = scipy.optimize.root(guarded, start, method="hybr", options={"xtol": SOLVER_XTOL})
    except RotorEngineError as error:
        raise TrimNotConvergedError(f"the solver left the rotor model's range ({error.message})", iterations=0,
                                    residuals=last[0], parameter=error.parameter) from error
    return solution.x, guarded(solution.x), int(solution.nfev)


def _condition(helicopter: TrimHelicopter, speed, air_density, flight_path_angle, climb_rate,
               speed_of_sound) -> _Condition:
    speed, rho = float(speed), float(air_density)
    if not (np.isfinite(speed) and speed >= 0.0):
        raise OutsideValidityError("speed must be finite and non-negative", parameter="speed")
    if not (np.isfinite(rho) and rho > 0.0):
        raise OutsideValidityError("air density must be positive", parameter="air_density")
    if climb_rate is not None and flight_path_angle is not None:
        raise RotorEngineError("give flight_path_angle or climb_rate, not both", parameter="climb_rate")
    if climb_rate is not None:
        if not (np.isfinite(climb_rate) and abs(climb_rate) <= speed):
            raise OutsideValidityError("|climb_rate| must not exceed the speed along the path", parameter="climb_rate")
        flight_path_angle = np.arcsin(climb_rate / speed) if speed > 0.0 else 0.0  # V_c = V sin γ_fp
    gam = 0.0 if flight_path_angle is None else float(flight_path_angle)
    if not (np.isfinite(gam) and abs(gam) < np.pi / 2.0):
        raise OutsideValidityError("flight-path angle must lie within ±90°", parameter="flight_path_angle")
    force_scale = rho * helicopter.disk_area * helicopter.tip_speed**2  # ρA(ΩR)²
    scale = speed / helicopter.tip_speed
    tip_mach = None if speed_of_sound is None else helicopter.tip_speed / float(speed_of_sound)
    return _Condition(speed, scale, gam, helicopter.weight / force_scale,
                      0.5 * helicopter.flat_plate_area / helicopter.disk_area * scale**2, force_scale, tip_mach)


def _trim_result(helicopter: TrimHelicopter, condition: _Condition, u, residuals, rotor, iterations: int,
                 tail: bool) -> TrimResult:
    theta_0, t1c, t1s, alpha, lam = (float(v) for v in u[:5])
    phi = float(u[5]) if tail else 0.0
    mu = condition.advance_scale * np.cos(alpha)
    power = float(rotor.cq) * condition.force_scale * helicopter.tip_speed  # P_MR = C_Qρ A(ΩR)³
    warnings = list(rotor.warnings)
    if condition.tip_mach is not None and (1.0 + mu) * condition.tip_mach > COMPRESSIBILITY_MACH:
        warnings.append(COMPRESSIBILITY)
    ct_tr = float(rotor.cq) / helicopter.tail_rotor.arm if tail else 0.0
    return TrimResult(
        speed=condition.speed, flight_path_angle=condition.flight_path_angle, shaft_angle=alpha,
        fuselage_pitch=condition.flight_path_angle - alpha + helicopter.shaft_tilt, roll_angle=phi,
        collective=theta_0 + COLLECTIVE_STATION * helicopter.blade.twist, collective_root=theta_0,
        theta_1c=t1c, theta_1s=t1s, beta_0=float(rotor.beta_0), beta_1c=float(rotor.beta_1c),
        beta_1s=float(rotor.beta_1s), tip_path_plane_angle=alpha + float(rotor.beta_1c), inflow_ratio=lam,
        induced_inflow_ratio=lam - mu * np.tan(alpha), advance_ratio=mu, ct=float(rotor.ct), ch=float(rotor.ch),
        cy=float(rotor.cy), cq=float(rotor.cq), cmx=float(rotor.cmx), cmy=float(rotor.cmy),
        main_rotor_power=power,
        required_power=(1.0 + helicopter.tail_rotor_power_fraction) * power / helicopter.transmission_efficiency,
        tail_rotor_thrust=ct_tr * condition.force_scale, rotor=rotor,
        residuals=tuple(float(r) for r in residuals), iterations=iterations, converged=True,
        warnings=tuple(dict.fromkeys(warnings)),
    )


def trim(helicopter: TrimHelicopter, speed: float, air_density: float, *, flight_path_angle: float | None = None,
         climb_rate: float | None = None, rotor_model: str | Callable = "closed_form",
         model_options: dict | None = None, momentum_plane: str = "tip_path", speed_of_sound: float | None = None,
         stall_angle: float = DEFAULT_STALL_ANGLE, start=None) -> TrimResult:
    """Free-flight propulsive trim in level flight or climb (notes §4.1; ``docs/physics/trim.md``).

    Solves, each ÷ C_W, with C_D = ½(f/A)(V/ΩR)², μ = V cos α/ΩR, λ_i = λ − μ tan α::

        R1 = C_T sin α − C_H cos α − C_D − C_W sin γ_fp
        R2 = C_T cos α + C_H sin α − C_W cos γ_fp cos φ
        R3 = C_My + h̄C_H − x̄C_T
        R4 = C_Mx + h̄C_Y + ȳC_T + h̄_TR C_T,TR,           C_T,TR = C_Q/ℓ̄
        R5 = λ_i − κC_T/(2√(μ² + (λ_c,T + λ_i/κ)²)),      λ_c,T = λ + μβ₁c − λ_i
        R6 = C_Y + C_T,TR + C_W cos γ_fp sin φ            (with a tail rotor)

    for u = (θ₀, θ₁c, θ₁s, α, λ[, φ]) with ``scipy.optimize.root`` (hybr, xtol 1e-13) from the page's start.

    Parameters
    ----------
    helicopter : TrimHelicopter
        Aircraft and main-rotor blade.
    speed : float
        Airspeed V along the flight path [m/s], ≥ 0.
    air_density : float
        ρ [kg/m³].
    flight_path_angle : float, optional
        γ_fp, positive in climb [rad]; default level flight.
    climb_rate : float, optional
        V_c = V sin γ_fp [m/s], instead of ``flight_path_angle``.
    rotor_model : str or callable
        A key of :data:`ROTOR_MODELS` or a model callable (see the module docstring).
    model_options : dict, optional
        Keyword options of the registry model's factory (e.g. ``harmonics``, ``reversed_flow`` of "numerical").
    momentum_plane : {"tip_path", "hub"}
        Plane of the inflow residual's momentum root: the disk (default) or the shaft (the simpler textbook trim).
    speed_of_sound : float, optional
        c [m/s], for the ``compressibility`` flag ((1 + μ)ΩR/c > 0.9).
    stall_angle : float
        α_stall [rad] of the ``blade_stall`` flag.
    start : array_like, optional
        Initial u (e.g. a neighbouring solution's :attr:`TrimResult.unknowns`); default the page's start.

    Returns
    -------
    TrimResult

    Raises
    ------
    TrimNotConvergedError
        ‖R‖∞ ≥ 1e-9 when the solver stops (``trim_not_converged``; the residuals are attached).
    """
    _check_momentum_plane(momentum_plane)
    condition = _condition(helicopter, speed, air_density, flight_path_angle, climb_rate, speed_of_sound)
    model = _model(helicopter.blade, rotor_model, stall_angle, model_options)
    tail = helicopter.tail_rotor is not None
    u0 = _starting_point(helicopter, condition) if start is None else np.asarray(start, dtype=float)
    if u0.shape != (6 if tail else 5,):
        raise RotorEngineError("start must hold (theta_0, theta_1c, theta_1s, alpha, lambda[, phi])",
                               parameter="start")

    def function(u):
        return _free_flight_residuals(u, helicopter, condition, model, momentum_plane)[0]

    u, residuals, iterations = _solve(function, u0)
    if not np.max(np.abs(residuals)) < TRIM_TOLERANCE:
        raise TrimNotConvergedError(f"free-flight trim at V = {condition.speed:g} m/s did not converge",
                                    iterations=iterations, residuals=residuals, parameter="speed")
    residuals, rotor = _free_flight_residuals(u, helicopter, condition, model, momentum_plane, diagnostics=True)
    return _trim_result(helicopter, condition, u, residuals, rotor, iterations, tail)


def trim_sweep(helicopter: TrimHelicopter, speeds, air_density: float, **options) -> TrimSweep:
    """A speed sweep of :func:`trim` by continuation (notes ch. 4; ``docs/physics/trim.md``).

    Each speed starts from the last converged neighbour's solution (the first, and any point that fails from its
    neighbour, from the page's start); points that do not trim are reported as failures and skipped.

    Parameters
    ----------
    helicopter : TrimHelicopter
        Aircraft and main-rotor blade.
    speeds : array_like
        Airspeeds V [m/s], in the order of continuation (monotonic for best results).
    air_density : float
        ρ [kg/m³].
    **options
        Keyword options of :func:`trim` except ``start``.
    """
    if "start" in options:
        raise RotorEngineError("a sweep chooses its own starting points", parameter="start")
    speeds = np.atleast_1d(np.asarray(speeds, dtype=float))
    if speeds.ndim != 1 or not np.all(np.isfinite(speeds)) or np.any(speeds < 0.0):
        raise OutsideValidityError("speeds must be finite and non-negative", parameter="speeds")
    points, failures, previous = [], [], None
    for speed in speeds:
        error = None
        for start in ([previous.unknowns, None] if previous is not None else [None]):
            try:
                previous = trim(helicopter, speed, air_density, start=start, **options)
                points.append(previous)
                break
            except (TrimNotConvergedError, OutsideValidityError) as failure:  # no trim, or μ beyond the model
                error = failure
        else:
            failures.append(TrimFailure(float(speed), error.message, getattr(error, "residuals", ())))
    return TrimSweep(tuple(points), tuple(failures))


WIND_TUNNEL_TARGETS = ("zero_flapping", "zero_hub_moments")


@dataclass(frozen=True)
class WindTunnelTrimResult:
    """A wind-tunnel trim (notes §4; ``docs/physics/trim.md``): controls [rad] and inflow for a target C_T at a
    prescribed shaft angle, with the rotor model's full result.

    Attributes
    ----------
    collective, collective_root, theta_1c, theta_1s : float
        Control pitch at 0.75R and the root, hub-plane cyclic [rad].
    inflow_ratio, induced_inflow_ratio : float
        Hub-plane λ and λ_i [-].
    rotor : object
        The rotor model's result (ct, ch, cy, cq, cmx, cmy, β, planes, warnings).
    residuals : tuple of float
        C_T error ÷ C_T*, the two flapping [rad] or hub-moment (÷ C_T*) residuals, the inflow residual ÷ C_T*.
    iterations : int
        Residual evaluations.
    converged : bool
        ‖R‖∞ < 1e-9.
    warnings : tuple of str
        The rotor model's flags.
    """

    collective: float
    collective_root: float
    theta_1c: float
    theta_1s: float
    inflow_ratio: float
    induced_inflow_ratio: float
    rotor: object
    residuals: tuple[float, ...]
    iterations: int
    converged: bool
    warnings: tuple[str, ...]


def trim_wind_tunnel(blade: BladeProperties, advance_ratio: float, shaft_angle: float, thrust_coefficient: float, *,
                     target: str = "zero_flapping", induced_power_factor: float = 1.0,
                     rotor_model: str | Callable = "closed_form", model_options: dict | None = None,
                     momentum_plane: str = "tip_path",
                     stall_angle: float = DEFAULT_STALL_ANGLE) -> WindTunnelTrimResult:
    """Wind-tunnel trim: prescribed shaft angle, target C_T, zero flapping or zero hub moments (notes §4;
    ``docs/physics/trim.md``).

    Unknowns (θ₀, θ₁c, θ₁s, λ); residuals (C_T − C_T*)/C_T*, β₁c and β₁s (or C_My/C_T*, C_Mx/C_T*) and the inflow
    equation R5 ÷ C_T* with λ_i = λ − μ tan α, from the zero-flapping closed-form start.

    Parameters
    ----------
    blade : BladeProperties
        σ, a, C_d0, θ_tw, γ, ν_β, K_P.
    advance_ratio : float
        μ [-].
    shaft_angle : float
        Hub-plane angle α from the free stream, nose-down positive [rad].
    thrust_coefficient : float
        Target C_T* [-], > 0.
    target : {"zero_flapping", "zero_hub_moments"}
        What the cyclic trims out; hub moments need a spring (ν_β > 1).
    induced_power_factor : float
        κ [-].
    rotor_model : str or callable
        A key of :data:`ROTOR_MODELS` or a model callable.
    model_options : dict, optional
        Keyword options of the registry model's factory.
    momentum_plane : {"tip_path", "hub"}
        Plane of the momentum root.
    stall_angle : float
        α_stall [rad] of the ``blade_stall`` flag.

    Raises
    ------
    TrimNotConvergedError
        ‖R‖∞ ≥ 1e-9 when the solver stops.
    """
    _check_momentum_plane(momentum_plane)
    if target not in WIND_TUNNEL_TARGETS:
        raise RotorEngineError(f"target must be one of {WIND_TUNNEL_TARGETS}", parameter="target")
    if target == "zero_hub_moments" and blade.flap_frequency == 1.0:
        raise NoSolutionError("an articulated rotor (nu_beta = 1) has no hub moments to trim: use zero_flapping",
                              parameter="target")
    ct_target, mu, alpha = float(thrust_coefficient), float(advance_ratio), float(shaft_angle)
    if not (np.isfinite(ct_target) and ct_target > 0):
        raise OutsideValidityError("target thrust coefficient must be positive", parameter="thrust_coefficient")
    if not (np.isfinite(alpha) and abs(alpha) < np.pi / 2):
        raise OutsideValidityError("shaft angle must lie within ±90°", parameter="shaft_angle")
    model = _model(blade, rotor_model, stall_angle, model_options)
    kappa = float(induced_power_factor)

    def evaluate(u, diagnostics=False):
        theta_0, t1c, t1s, lam = u
        rotor = model(mu, lam, theta_0 + COLLECTIVE_STATION * blade.twist, t1c, t1s, shaft_angle=alpha,
                      diagnostics=diagnostics)
        lam_i = lam - mu * np.tan(alpha)
        pair = (rotor.beta_1c, rotor.beta_1s) if target == "zero_flapping" else (rotor.cmy / ct_target,
                                                                                 rotor.cmx / ct_target)
        residuals = [(rotor.ct - ct_target) / ct_target, *pair,
                     inflow_residual(lam, lam_i, rotor.ct, mu, rotor.beta_1c, kappa, momentum_plane) / ct_target]
        return np.array(residuals, dtype=float), rotor

    lam0 = float(glauert_inflow(ct_target, mu, alpha, kappa).inflow_ratio)
    start = _zero_flapping_controls(blade, mu, lam0, ct_target)
    u, residuals, iterations = _solve(lambda v: evaluate(v)[0], np.array([*start, lam0]))
    if not np.max(np.abs(residuals)) < TRIM_TOLERANCE:
        raise TrimNotConvergedError("wind-tunnel trim did not converge", iterations=iterations, residuals=residuals,
                                    parameter="thrust_coefficient")
    residuals, rotor = evaluate(u, diagnostics=True)
    theta_0, t1c, t1s, lam = (float(v) for v in u)
    return WindTunnelTrimResult(
        collective=theta_0 + COLLECTIVE_STATION * blade.twist, collective_root=theta_0, theta_1c=t1c, theta_1s=t1s,
        inflow_ratio=lam, induced_inflow_ratio=lam - mu * np.tan(alpha), rotor=rotor,
        residuals=tuple(float(r) for r in residuals), iterations=iterations, converged=True,
        warnings=tuple(rotor.warnings),
    )


def _zero_flapping_controls(blade: BladeProperties, mu: float, lam: float, ct: float) -> tuple[float, float, float]:
    """θ₀, θ₁c, θ₁s of the articulated closed forms with β₁c = β₁s = 0 at inflow λ (the page's trim start)."""
    tw, mu2 = blade.twist, mu * mu
    # (8μ/3)θ₀ + (1 + 1.5μ²)θ₁s = 2μ(λ − θ_tw) with the C_T equation (TPP, zero flapping)
    matrix = np.array([[8.0 * mu / 3.0, 1.0 + 1.5 * mu2], [1.0 / 3.0 + mu2 / 2.0, mu / 2.0]])
    rhs = np.array([2.0 * mu * (lam - tw), 2.0 * ct / (blade.solidity * blade.lift_slope) - tw * (1.0 + mu2) / 4.0
                    + lam / 2.0])
    theta_0, t1s = np.linalg.solve(matrix, rhs)
    beta_0 = blade.lock_number * (theta_0 * (1.0 + mu2) / 8.0 + tw * (1.0 + 5.0 * mu2 / 6.0) / 10.0 + mu * t1s / 6.0
                                  - lam / 6.0) / blade.flap_frequency**2
    return float(theta_0), 4.0 / 3.0 * mu * beta_0 / (1.0 + mu2 / 2.0), float(t1s)  # θ₁c = (4/3)μβ₀/(1 + μ²/2)
