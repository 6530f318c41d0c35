"""Numerical blade element model of a rotor in forward flight: the engine's general model (notes §2.12, §2.12.1,
§2.12.2, §2.15; ``docs/physics/forward-bet.md``).

A ψ × x grid covers the disk: N_ψ uniform azimuths (trapezoid rule) and Gauss–Legendre stations in x split at the
reversed-flow boundary x = −μ sin ψ (and at Betz's effective radius B), so each segment's integrand is smooth. Section
loads per ρc(ΩR)², with U_T = x + μ sin ψ, U_P = λ(x, ψ) + xβ′ + μβ cos ψ, U_R = μ cos ψ, θ = θ_con − K_Pβ::

    α = (U_Tθ − U_P)/w,   w = |U_T| (reversed flow on) or U_T (plain loads)
    F_z = ½U_T² C_l(α, M) F,   F_x = F_z U_P/U_T + D_x,   F_r = −βF_z + D_r

which for C_l = aα are the reference page's F_z = (a/2)|U_T|(U_Tθ − U_P) and F_x = (a/2)sgn(U_T)U_P(U_Tθ − U_P) +
(C_d0/2)|U_T|U_T. The drag D is tangential, ½C_d wU_T, or along the yawed velocity, ½C_d|U|(U_T, U_R); F is the tip
loss (Prandtl's factor or Betz's cut at B). The flap equation of the rigid, centrally hinged blade with a root spring
and δ₃ coupling,

    β″ + ν_β²β = (γ/a) ∫ x (c/c̄) F_z dx,

is solved for its periodic solution by Fourier–Galerkin with H harmonics (H = 1: harmonic balance; H = 12: the
periodic solution), together with the inflow (prescribed, or Glauert's momentum inflow on the computed thrust), by a
Newton iteration on the Galerkin coefficients and the mean inflow. With linear lift the flap equation is linear and
one Newton step solves it; airfoil tables make it nonlinear and the iteration converges in a few steps.

Coefficients use ρA(ΩR)² and ρA(ΩR)²R; angles are radians; hub-plane (HP) values unless named otherwise. Every
operating variable broadcasts: a sweep is one call with arrays.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from rotor_engine import airfoils as _airfoils

from ..errors import ConvergenceError, OutsideValidityError, RotorEngineError, offending_indices
from ..inflow.glauert import glauert_inflow
from ..inflow.linear import LINEAR_INFLOW_MODELS, WAKE_SKEW_REVERSED, linear_inflow_gradients, wake_skew_angle
from ..numerics.grids import per_rotor
from ..numerics.harmonics import (
    EXTRA_POINTS,
    POINTS_PER_HARMONIC,
    FourierBasis,
    evaluate,
    fourier_basis,
    galerkin_operator,
)
from ..rotor import REFERENCE_STATION, Rotor
from .closed_form import (
    DEFAULT_STALL_ANGLE,
    STALL_GRID_AZIMUTH_STEP,
    STALL_GRID_RADIAL_STEP,
    STALL_SEARCH_MIN_RADIUS,
    STALL_SEARCH_MIN_UT,
    rotor_flags,
)
from .planes import PLANES, ReferencePlanes, hub_plane, plane_tilt, reference_planes

#: Default grid: azimuth points N_ψ and radial Gauss points per azimuth N_x [-].
AZIMUTH_POINTS = 72
RADIAL_POINTS = 24
#: Flap solutions by name: number of Galerkin harmonics H (the API exposes the keys).
FLAP_SOLUTIONS: dict[str, int] = {"harmonic": 1, "periodic": 12}
#: The numerical model is refused above this advance ratio [-] (error ``mu_out_of_range``, notes §2.12.2).
MAX_ADVANCE_RATIO = 1.0
#: Newton iteration: tolerance on every residual (flap Galerkin rows [rad], mean inflow [-], Betz B [-]) and limit.
TOLERANCE = 1e-12
MAX_ITERATIONS = 50
#: Step of the central difference giving a table's lift-curve slope for the Newton Jacobian [rad].
SLOPE_STEP = 1e-6
#: Operating points solved together; larger sweeps are cut into blocks of this size (bounded memory).
BLOCK_POINTS = 128
#: The span is split at the reversed-flow boundary only where it lies this far inside [x₀, 1] [-] (no sliver
#: segments whose stations would sit on U_T = 0).
SPLIT_MARGIN = 1e-9
#: Floor of the momentum equation's s = √(μ² + λ′²) while iterating [-] (s = 0 only at iterates with μ = λ′ = 0;
#: at a solution with thrust s ≥ √(C_T/2)).
MOMENTUM_SPEED_FLOOR = 1e-9
#: Largest Newton step in the flap coefficients [rad] and in λ_HP [-] unless the system is linear: a section set
#: that loses most of its lift slope (deep stall) leaves the flap equation nearly without aerodynamic damping, and
#: the wake-skew gradients k_x(χ) left out of the Jacobian can grow fast near χ = 90°; an uncapped step would leave
#: the neighbourhood of the solution.
MAX_FLAP_STEP = 0.1
MAX_INFLOW_STEP = 0.02
#: Stall search: the refinement windows on the reference page's lattice (Δψ = 0.25°, Δx = 0.001), as
#: (half-width, stride) in lattice steps for ψ and x: a coarse window, then the fine one around its maximum.
STALL_WINDOWS = (((24, 4), (60, 5)), ((4, 1), (5, 1)))
#: Warning code: section coefficients held at an airfoil table's edge (cells with |U_T| > 0.05).
AIRFOIL_TABLE_RANGE = "airfoil_table_range"


# --- Registries ---------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class DragModel:
    """A profile-drag direction: ``forces(half_cd, ut, ur, w)`` → (D_x, D_r or None) per ρc(ΩR)²."""

    name: str
    description: str
    forces: Callable


def _tangential_drag(half_cd, ut, ur, w):
    return half_cd * w * ut, None  # D_x = (C_d/2)|U_T|U_T (reversed) or (C_d/2)U_T² (plain), notes §2.12


def _yawed_drag(half_cd, ut, ur, w):
    drag = half_cd * np.sqrt(ut * ut + ur * ur)  # (C_d/2)|U|, |U| = √(U_T² + U_R²)
    return drag * ut, drag * ur  # D = (C_d/2)|U|(U_T, U_R), notes §2.12 yawed drag


#: Drag models: key (exposed by the API) → record.
DRAG_MODELS: dict[str, DragModel] = {
    "tangential": DragModel("tangential", "drag along the tangential velocity, (C_d/2)|U_T|U_T", _tangential_drag),
    "yawed": DragModel("yawed", "drag along the yawed local velocity, (C_d/2)|U|(U_T, U_R)", _yawed_drag),
}


@dataclass(frozen=True)
class TipLossModel:
    """A tip-loss model: Betz's effective radius ``effective_radius(C_T, b)`` (lift integrated to B only), or
    Prandtl's factor ``factor(x, λ, b)`` multiplying the section lift; neither for none."""

    name: str
    description: str
    effective_radius: Callable | None = None
    factor: Callable | None = None


def _betz_radius(ct, blade_count):
    return 1.0 - np.sqrt(2.0 * np.maximum(ct, 0.0)) / blade_count  # B = 1 − √(2C_T)/b, notes §2.4


def _prandtl_factor(x, lam, blade_count):
    lam = np.maximum(np.abs(lam), 1e-300)
    exponent = (0.5 * blade_count) * (1.0 - x) / lam  # f = (b/2)(1 − x)/(xφ), φ = λ/x, notes §2.4
    return (2.0 / np.pi) * np.arccos(np.exp(-exponent))  # F = (2/π) arccos e^(−f)


#: Tip-loss models: key (exposed by the API) → record.
TIP_LOSS_MODELS: dict[str, TipLossModel] = {
    "none": TipLossModel("none", "no tip loss"),
    "prandtl": TipLossModel("prandtl", "Prandtl's factor on the section lift, F = (2/π)arccos(exp(−b(1 − x)/(2|λ|)))",
                            factor=_prandtl_factor),
    "betz": TipLossModel("betz", "Betz's effective radius B = 1 − √(2C_T)/b: lift integrated to B only",
                         effective_radius=_betz_radius),
}


# --- Results ------------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class ForwardRotorMaps:
    """Section quantities on the solver's ψ × x grid (leading axes: the operating points').

    Attributes
    ----------
    azimuth : ndarray, shape (N_ψ,)
        ψ [rad], 0 downwind.
    radius : ndarray, shape (..., N_ψ, N_x)
        Gauss stations x = r/R [-] at each azimuth (split at the reversed-flow boundary, so they vary with ψ).
    weight : ndarray, shape (..., N_ψ, N_x)
        Quadrature weights in x [-]: ∫f dx = Σ weight·f at each azimuth.
    inflow_ratio : ndarray
        Hub-plane inflow λ(x, ψ) [-].
    angle_of_attack : ndarray
        Section angle of attack α [rad] (seen from the trailing edge in reversed flow when that option is on).
    mach : ndarray or None
        Section Mach number M_tip√(U_T² + U_R²) [-]; None without a tip Mach number.
    thrust_density : ndarray
        dC_T/dx per azimuth, σ(x)F_z [-]: C_T = ⟨Σ weight·thrust_density⟩ over ψ.
    """

    azimuth: np.ndarray
    radius: np.ndarray
    weight: np.ndarray
    inflow_ratio: np.ndarray
    angle_of_attack: np.ndarray
    mach: np.ndarray | None
    thrust_density: np.ndarray


@dataclass(frozen=True)
class ForwardRotorResult:
    """Rotor loads, flapping and diagnostics of the numerical blade element model (notes §2.12–2.15;
    ``docs/physics/forward-bet.md``). Floats for a single operating point, arrays of the operating points' shape
    for a sweep.

    Attributes
    ----------
    ct, cq, cp : ndarray or float
        C_T, C_Q and C_P = C_Q [-] (the same in every plane).
    ch, cy : ndarray or float
        Hub-plane in-plane forces C_H (aft) and C_Y (toward ψ = 90°) [-].
    cmx, cmy : ndarray or float
        Spring hub moments C_Mx (ψ = 90° side down) and C_My (nose-up) on the airframe [-].
    ct_over_sigma : ndarray or float
        Blade loading C_T/σ [-] (σ the rotor's thrust-weighted solidity).
    inflow_power, profile_power : ndarray or float
        σ⟨∫λF_z dx⟩ (induced plus climb power) and σ⟨∫(U_TD_x + U_RD_r)dx⟩ (profile dissipation) [-]: with the
        periodic flap solution C_P = inflow_power − μC_H + profile_power (the energy identity of §2.12).
    beta_0, beta_1c, beta_1s : ndarray or float
        Coning and hub-plane first-harmonic flapping [rad].
    flap_harmonics : ndarray, shape (..., 2H + 1)
        All flap coefficients (β₀, β₁c, β₁s, β₂c, β₂s, ...) relative to the hub plane [rad].
    advance_ratio : ndarray or float
        μ [-].
    inflow_ratio : ndarray or float
        Mean hub-plane inflow λ_HP [-] (λ(x, ψ) = λ_HP + λ_i(k_x x cos ψ + k_y x sin ψ)).
    induced_inflow_ratio : ndarray or float or None
        λ_i [-]; None when the inflow was prescribed without a plane angle (its split is then unknown).
    wake_skew : ndarray or float
        χ = atan2(μ, λ_TPP) [rad].
    shaft_angle : ndarray or float
        Hub-plane angle α_HP from the flight path, nose-down positive [rad] (0 when no angle was given: then the
        planes' angles are relative to the shaft).
    collective, collective_root, blade_collective : ndarray or float
        Control collective at 0.75R, at the root (x = 0), and the blade pitch at 0.75R θ_0.75 − K_Pβ₀ [rad].
    planes : ReferencePlanes
        Angle, inflow, C_H, C_Y, blade cyclic and flapping in the hub, tip-path, no-feathering and control planes.
    retreating_tip_angle_of_attack : ndarray or float
        α(1, 270°) of the solution [rad] (NaN for μ ≥ 1).
    max_angle_of_attack, max_angle_radius, max_angle_azimuth : ndarray or float
        Largest section angle of attack over x ≥ max(x₀, 0.3), U_T > 0.05 on the reference lattice
        Δψ = 0.25°, Δx = 0.001 [rad], and where [-], [rad]; NaN unless ``diagnostics``.
    advancing_tip_mach : ndarray or float or None
        (1 + μ)M_tip [-] when the tip Mach number was given.
    reversed_flow_area : ndarray or float
        Fraction of the disk area in reversed flow on the blade (x₀ ≤ x ≤ 1, U_T < 0) [-]; μ²/4 for x₀ = 0, μ ≤ 1.
    maps : ForwardRotorMaps or None
        The ψ × x maps when requested.
    converged : ndarray of bool or bool
        Every residual within ``tolerance``.
    iterations : int
        Newton iterations of the slowest operating point.
    residual : ndarray or float
        Largest residual at the solution: flap Galerkin rows [rad], mean inflow [-] and Betz radius [-].
    warnings : tuple of str
        Codes raised at any operating point: ``reversed_flow`` (plain loads above μ = 0.3), ``blade_stall``,
        ``high_blade_loading``, ``compressibility``, ``large_angles``, ``wake_skew_reversed``,
        ``momentum_nonunique``, ``airfoil_table_range``.
    """

    ct: np.ndarray | float
    cq: np.ndarray | float
    cp: np.ndarray | float
    ch: np.ndarray | float
    cy: np.ndarray | float
    cmx: np.ndarray | float
    cmy: np.ndarray | float
    ct_over_sigma: np.ndarray | float
    inflow_power: np.ndarray | float
    profile_power: np.ndarray | float
    beta_0: np.ndarray | float
    beta_1c: np.ndarray | float
    beta_1s: np.ndarray | float
    flap_harmonics: np.ndarray
    advance_ratio: np.ndarray | float
    inflow_ratio: np.ndarray | float
    induced_inflow_ratio: np.ndarray | float | None
    wake_skew: np.ndarray | float
    shaft_angle: np.ndarray | float
    collective: np.ndarray | float
    collective_root: np.ndarray | float
    blade_collective: np.ndarray | float
    planes: ReferencePlanes
    retreating_tip_angle_of_attack: np.ndarray | float
    max_angle_of_attack: np.ndarray | float
    max_angle_radius: np.ndarray | float
    max_angle_azimuth: np.ndarray | float
    advancing_tip_mach: np.ndarray | float | None
    reversed_flow_area: np.ndarray | float
    maps: ForwardRotorMaps | None
    converged: np.ndarray | bool
    iterations: int
    residual: np.ndarray | float
    warnings: tuple[str, ...]


# --- Inputs -------------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class _Options:
    """Model choices shared by all operating points."""

    rotor: Rotor
    basis: FourierBasis
    radial_points: int
    reversed_flow: bool
    drag: DragModel
    tip_loss: TipLossModel
    inflow_model: str
    inflow_plane: str
    momentum: bool
    angle_given: bool
    induced_power_factor: float
    tip_mach: float | None
    stall_angle: float
    diagnostics: bool
    maps: bool
    tolerance: float
    max_iterations: int
    lift_slope: float
    linear_lift: bool  # C_l = aα exactly (the notes' section)
    fixed_gain: bool  # linear lift and no Prandtl factor: F_z = G(U_Tθ − U_P) with G fixed by the grid
    twist_reference: float  # twist(0.75) [rad]
    twist_tip: float  # twist(1) − twist(0.75) [rad]
    twist_root: float  # twist(0.75) − twist(0) [rad]
    chord_scale: float  # b/(πRσ): σ(x)/σ = chord_scale·c(x)
    constant_drag: float | None  # C_d of a linear airfoil with δ₁ = δ₂ = 0 (its polynomial is then δ₀ exactly)


@dataclass(frozen=True)
class _Points:
    """Operating points, flattened to shape (P,)."""

    mu: np.ndarray
    collective: np.ndarray
    theta_1c: np.ndarray
    theta_1s: np.ndarray
    lock_number: np.ndarray
    flap_frequency: np.ndarray
    kp: np.ndarray
    inflow: np.ndarray  # the given inflow ratio in its plane (NaN under momentum inflow)
    angle: np.ndarray  # the given plane angle (0 when none was given)

    @property
    def size(self) -> int:
        return self.mu.size

    def block(self, start: int, stop: int) -> _Points:
        if start == 0 and stop >= self.size:  # the whole set (frozen: it can be shared)
            return self
        return _Points(*(getattr(self, name)[start:stop] for name in self.__dataclass_fields__))


def _registry_key(value, registry, parameter: str):
    if value not in registry:
        raise OutsideValidityError(f"unknown {parameter} {value!r}; choose one of {sorted(registry)}",
                                   parameter=parameter)
    return registry[value]


def _count(value, parameter: str, minimum: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int | np.integer) or value < minimum:
        raise OutsideValidityError(f"{parameter} must be an integer >= {minimum}", parameter=parameter)
    return int(value)


def _points(advance_ratio, collective, theta_1c, theta_1s, lock_number, flap_frequency, pitch_flap_coupling,
            inflow_ratio, shaft_angle) -> tuple[_Points, tuple[int, ...]]:
    names = ("advance_ratio", "collective", "theta_1c", "theta_1s", "lock_number", "flap_frequency",
             "pitch_flap_coupling", "inflow_ratio", "shaft_angle")
    given = (advance_ratio, collective, theta_1c, theta_1s, lock_number, flap_frequency, pitch_flap_coupling,
             np.nan if inflow_ratio is None else inflow_ratio, 0.0 if shaft_angle is None else shaft_angle)
    if all(isinstance(v, float | int) for v in given):  # one operating point given as numbers: checked as numbers
        mu, gamma, nu, alpha = (float(given[k]) for k in (0, 4, 5, 8))
        if (all(math.isfinite(v) for k, v in enumerate(given) if k != 7 or inflow_ratio is not None)
                and 0.0 <= mu <= MAX_ADVANCE_RATIO and gamma > 0.0 and nu >= 1.0 and abs(alpha) < 0.5 * np.pi):
            return _Points(*np.array(given, dtype=float).reshape(len(names), 1)), ()
    try:
        values = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in given))
    except ValueError:
        raise RotorEngineError("operating variables must broadcast to one shape", parameter="advance_ratio") from None
    shape = values[0].shape
    rows = np.array(values, dtype=float).reshape(len(names), -1)  # one (9, P) array: one check per condition
    finite = np.isfinite(rows).all(axis=-1)
    for name, ok in zip(names, finite.tolist(), strict=True):
        if not ok and (name != "inflow_ratio" or inflow_ratio is not None):
            raise OutsideValidityError(f"{name} must be finite", parameter=name)
    mu, _, _, _, gamma, nu, _, _, alpha = rows
    if (mu < 0.0).any():
        raise OutsideValidityError("advance ratio must be non-negative", parameter="advance_ratio",
                                   indices=offending_indices(mu < 0.0))
    if (mu > MAX_ADVANCE_RATIO).any():
        raise OutsideValidityError(f"mu_out_of_range: the numerical model holds up to mu = {MAX_ADVANCE_RATIO}",
                                   parameter="advance_ratio", indices=offending_indices(mu > MAX_ADVANCE_RATIO))
    if (gamma <= 0.0).any():
        raise OutsideValidityError("Lock number must be positive", parameter="lock_number")
    if (nu < 1.0).any():
        raise OutsideValidityError("flap frequency must be at least 1 /rev (e = 0 with a root spring)",
                                   parameter="flap_frequency")
    if (np.abs(alpha) >= 0.5 * np.pi).any():
        raise OutsideValidityError("shaft angle must lie within ±90°", parameter="shaft_angle")
    return _Points(*rows), shape


def _options(rotor, **settings) -> _Options:
    """The checked model choices, kept with the rotor (:func:`~rotor_engine.numerics.grids.per_rotor`) for each
    set of settings: they depend on the rotor and the settings only, and a sweep of single-point calls (trim, the
    API) repeats them. Settings that cannot be hashed are checked afresh."""
    if not isinstance(rotor, Rotor):
        raise RotorEngineError("rotor must be a Rotor", parameter="rotor")
    try:  # the type too: 12.0 == 12 but only the integer is a valid count
        key = ("forward bet", *((name, type(value), value) for name, value in settings.items()))
        hash(key)
    except TypeError:
        return _checked_options(rotor, **settings)
    return per_rotor(rotor, key, lambda: _checked_options(rotor, **settings))


def _checked_options(rotor, *, momentum, angle_given, induced_power_factor, inflow_model, inflow_plane,
                     reversed_flow, drag, tip_loss, azimuth_points, radial_points, harmonics, tip_mach, stall_angle,
                     diagnostics, maps, tolerance, max_iterations) -> _Options:
    _registry_key(inflow_model, LINEAR_INFLOW_MODELS, "inflow_model")
    _registry_key(inflow_plane, PLANES, "inflow_plane")
    drag_model = _registry_key(drag, DRAG_MODELS, "drag")
    tip_model = _registry_key(tip_loss, TIP_LOSS_MODELS, "tip_loss")
    harmonics = _count(harmonics, "harmonics", 1)
    basis = fourier_basis(harmonics, _count(azimuth_points, "azimuth_points", 1))
    segments = 3 if tip_model.effective_radius is not None else 2
    radial_points = _count(radial_points, "radial_points", 4 * segments)
    if momentum and not angle_given:
        raise RotorEngineError("give either inflow_ratio (prescribed inflow) or shaft_angle (momentum inflow)",
                               parameter="inflow_ratio")
    if inflow_model != "uniform" and not angle_given:
        raise RotorEngineError(f"the {inflow_model} inflow distribution needs the plane angle (shaft_angle) to split "
                               "the inflow into its climb and induced parts", parameter="shaft_angle")
    if not (np.isfinite(induced_power_factor) and induced_power_factor > 0.0):
        raise OutsideValidityError("induced power factor must be positive", parameter="induced_power_factor")
    if tip_mach is not None and not (np.isfinite(tip_mach) and tip_mach >= 0.0):
        raise OutsideValidityError("tip Mach number must be finite and non-negative", parameter="tip_mach")
    airfoil = rotor.airfoil
    if stall_angle is None:
        stall_angle = getattr(airfoil, "stall_angle", None) or DEFAULT_STALL_ANGLE
    if not np.isfinite(stall_angle):
        raise OutsideValidityError("stall angle must be finite", parameter="stall_angle")
    if not (np.isfinite(tolerance) and tolerance > 0.0):
        raise OutsideValidityError("tolerance must be positive", parameter="tolerance")
    lift_slope = float(airfoil.lift_curve_slope)
    if not (np.isfinite(lift_slope) and lift_slope > 0.0):
        raise OutsideValidityError("the airfoil's lift-curve slope must be positive (it scales the Lock number)",
                                   parameter="airfoil")
    linear_lift = bool(getattr(airfoil, "is_plain_linear", False))
    constant_drag = None
    if type(airfoil).drag_coefficient is _airfoils.LinearAirfoil.drag_coefficient:
        d0, d1, d2 = airfoil.drag_coefficients
        if d1 == 0.0 and d2 == 0.0 and np.isfinite(d0):
            constant_drag = float(d0)
    return _Options(
        rotor=rotor, basis=basis, radial_points=radial_points, reversed_flow=bool(reversed_flow), drag=drag_model,
        tip_loss=tip_model, inflow_model=inflow_model, inflow_plane=inflow_plane, momentum=momentum,
        angle_given=angle_given, induced_power_factor=float(induced_power_factor),
        tip_mach=None if tip_mach is None else float(tip_mach), stall_angle=float(stall_angle),
        diagnostics=bool(diagnostics), maps=bool(maps), tolerance=float(tolerance),
        max_iterations=_count(max_iterations, "max_iterations", 1), lift_slope=lift_slope, linear_lift=linear_lift,
        fixed_gain=linear_lift and tip_model.factor is None,
        twist_reference=rotor.twist(REFERENCE_STATION),
        twist_tip=rotor.twist(1.0) - rotor.twist(REFERENCE_STATION),
        twist_root=rotor.twist(REFERENCE_STATION) - rotor.twist(0.0),
        chord_scale=rotor.blade_count / (np.pi * rotor.radius * rotor.solidity), constant_drag=constant_drag,
    )


# --- Grid ---------------------------------------------------------------------------------------------------------


@lru_cache(maxsize=16)
def _gauss_unit(count: int) -> tuple[np.ndarray, np.ndarray]:
    """Gauss–Legendre nodes and weights on [0, 1] (read-only)."""
    nodes, weights = np.polynomial.legendre.leggauss(count)
    nodes, weights = 0.5 * (nodes + 1.0), 0.5 * weights
    nodes.setflags(write=False)
    weights.setflags(write=False)
    return nodes, weights


@dataclass(frozen=True)
class _LinearMoments:
    """Linear lift without a Prandtl factor: F_z = G·(U_Tθ − U_P) with a fixed gain G = (a/2)·lift·w, so every
    radial integral the iteration needs is a fixed moment of G (shape (P, N) each)."""

    gain: np.ndarray  # (P, N, X) G
    s0: np.ndarray  # Σ(c/c̄)G
    s1: np.ndarray  # Σ(c/c̄)Gx
    s2: np.ndarray  # Σ(c/c̄)Gx²
    pitch0: np.ndarray  # Σ(c/c̄)G U_Tθ_con
    pitch1: np.ndarray  # Σ(c/c̄)G U_Tθ_con x
    pitch: np.ndarray  # (P, N, X) U_Tθ_con


@dataclass(frozen=True)
class _Grid:
    """The ψ × x grid of a block of points and everything on it that does not depend on the solution."""

    x: np.ndarray  # (P, N, X) stations
    weight: np.ndarray  # (P, N, X) Gauss weights
    solidity_weight: np.ndarray  # (P, N, X) weight · c(x)/c̄
    ut: np.ndarray  # (P, N, X) U_T
    w: np.ndarray  # (P, N, X) |U_T| or U_T, never 0 (zero-length segments get 1, weight 0)
    theta: np.ndarray  # (P, N, X) control pitch θ_con(x, ψ)
    lift: np.ndarray | None  # (P, N, X) 1 where the lift acts (x < B), else 0; None without Betz
    mach: np.ndarray | None  # (P, N, X) section Mach number
    upper: np.ndarray  # (P,) Betz radius B (1 without)
    linear: _LinearMoments | None


def _segment_edges(x0: float, mu: np.ndarray, sin_psi: np.ndarray, upper: np.ndarray, betz: bool) -> np.ndarray:
    """Segment ends in x per (point, azimuth), shape (P, N, S + 1): split at the reversed-flow boundary
    x_b = −μ sin ψ where it lies on the blade (else at the middle of the lifting span) and, with Betz, at B."""
    xb = -mu[:, None] * sin_psi[None, :]
    inside = (xb > x0 + SPLIT_MARGIN) & (xb < 1.0 - SPLIT_MARGIN)  # closer to an end: the reversed strip is negligible
    split = np.where(inside, xb, 0.5 * (x0 + upper[:, None]))
    edges = np.empty(xb.shape + (4 if betz else 3,))
    edges[..., 0] = x0
    edges[..., -1] = 1.0
    if not betz:
        edges[..., 1] = split
    else:
        b = upper[:, None]
        np.minimum(split, b, out=edges[..., 1])
        np.maximum(split, b, out=edges[..., 2])
    return edges


def _radial(*factors) -> np.ndarray:
    """Σ_x of the product of the factors over each azimuth, shape (P, N)."""
    subscripts = ",".join(["pnx"] * len(factors)) + "->pn"
    return np.einsum(subscripts, *factors)


@lru_cache(maxsize=16)
def _unit_stations(radial_points: int, segments: int, prandtl: bool) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The grid's stations on unit segments: nodes t and weights of each segment's Gauss rule side by side, and the
    segment each belongs to, shape (X,) each (read-only). The segments share the points as evenly as they can; with
    Prandtl's factor the last one maps t to 1 − (1 − t)², whose Jacobian 2(1 − t) makes F ∝ √(1 − x) smooth in t."""
    counts = [radial_points // segments + (k < radial_points % segments) for k in range(segments)]
    nodes, weights = [], []
    for k, count in enumerate(counts):
        t, wt = _gauss_unit(count)
        if k == segments - 1 and prandtl:
            t, wt = 1.0 - (1.0 - t) ** 2, 2.0 * (1.0 - t) * wt  # x = lo + L(1 − (1 − t)²)
        nodes.append(t)
        weights.append(wt)
    segment = np.repeat(np.arange(segments), counts)
    nodes, weights = np.concatenate(nodes), np.concatenate(weights)
    for array in (nodes, weights, segment):
        array.setflags(write=False)
    return nodes, weights, segment


def _stations(options: _Options, points: _Points, upper: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Gauss–Legendre stations and weights, shape (P, N, X), on the segments of :func:`_segment_edges`."""
    betz = options.tip_loss.effective_radius is not None
    edges = _segment_edges(options.rotor.root_cutout, points.mu, options.basis.sin, upper, betz)
    nodes, weights, segment = _unit_stations(options.radial_points, edges.shape[-1] - 1,
                                             options.tip_loss.factor is not None)
    segments = edges.shape[-1] - 1
    if options.radial_points % segments:  # unequal segments: each station's own segment ends
        lower = edges[..., segment]
        length = edges[..., segment + 1]
        length -= lower  # each station's segment length L
        x = length * nodes
        x += lower  # x = lo + Lt
        return x, length * weights
    lower = edges[..., :-1, None]  # equal segments: broadcast over (segment, node), no gather
    length = edges[..., 1:, None] - lower
    shape = (segments, options.radial_points // segments)
    x = length * nodes.reshape(shape)
    x += lower  # x = lo + Lt
    grid_shape = edges.shape[:-1] + (options.radial_points,)
    return x.reshape(grid_shape), (length * weights.reshape(shape)).reshape(grid_shape)


def _grid(options: _Options, points: _Points, upper: np.ndarray) -> _Grid:
    """Stations, weights and kinematics of the grid (notes §2.12; ``docs/physics/forward-bet.md``, "Grid")."""
    rotor, basis = options.rotor, options.basis
    x, weight = _stations(options, points, upper)
    mu = points.mu[:, None]
    ut = x + (mu * basis.sin)[..., None]  # U_T = x + μ sin ψ
    w = np.abs(ut) if options.reversed_flow else ut
    lift = None
    if options.tip_loss.effective_radius is not None:
        w[w == 0.0] = 1.0  # only at zero-length segments (x_b = B), whose weights vanish
        lift = (x < upper[:, None, None]).astype(float)
    # local solidity over the rotor's: σ(x)/σ = b c(x)/(πRσ)
    solidity_weight = rotor.chord(x) * (weight * options.chord_scale)
    theta = rotor.twist(x)
    theta += (points.collective[:, None] - options.twist_reference + points.theta_1c[:, None] * basis.cos
              + points.theta_1s[:, None] * basis.sin)[..., None]  # θ_con = θ_0.75 + Δtwist + θ₁c cos ψ + θ₁s sin ψ
    mach = None
    if options.tip_mach is not None:
        ur = (mu * basis.cos)[..., None]
        mach = options.tip_mach * np.sqrt(ut * ut + ur * ur)  # M = M_tip √(U_T² + U_R²)
    linear = None
    if options.fixed_gain:
        gain = (0.5 * options.lift_slope) * w  # G = (a/2)w
        if lift is not None:
            gain *= lift
        weighted = solidity_weight * gain
        pitch = ut * theta
        linear = _LinearMoments(gain, _radial(weighted), _radial(weighted, x), _radial(weighted, x, x),
                                _radial(weighted, pitch), _radial(weighted, pitch, x), pitch)
    return _Grid(x, weight, solidity_weight, ut, w, theta, lift, mach, upper, linear)


# --- One evaluation of the state ----------------------------------------------------------------------------------


@dataclass(frozen=True)
class _Inflow:
    """The inflow of a state: mean λ_HP, the climb part of the hub plane, λ_i and the linear gradients."""

    mean: np.ndarray  # (P,) λ_HP
    climb: np.ndarray  # (P,) λ_c,HP (NaN when unknown)
    induced: np.ndarray  # (P,) λ_i (0 when unknown)
    kx: np.ndarray
    ky: np.ndarray
    wake_skew: np.ndarray
    warnings: tuple[str, ...]
    uniform: bool = False  # k_x = k_y = 0: the gradient terms vanish and are left out

    def gradient(self, sin_psi, cos_psi) -> np.ndarray:
        """λ_i(k_x cos ψ + k_y sin ψ), shape (P, ...) for azimuth arrays broadcast against (P, ...)."""
        return self.induced[:, None] * (self.kx[:, None] * cos_psi + self.ky[:, None] * sin_psi)

    def rate(self, beta_dot, sin_psi, cos_psi) -> np.ndarray:
        """dU_P/dx = λ_i(k_x cos ψ + k_y sin ψ) + β′ at the azimuths of ``beta_dot`` (P, ...)."""
        return beta_dot if self.uniform else self.gradient(sin_psi, cos_psi) + beta_dot


@dataclass(frozen=True)
class _Cells:
    """Section state on the grid for one iterate."""

    beta: np.ndarray  # (P, N)
    up: np.ndarray  # (P, N, X) U_P
    alpha: np.ndarray  # (P, N, X)
    fz: np.ndarray  # (P, N, X) F_z with the tip loss
    slope: np.ndarray  # (P, N, X) ½ C_l′ F w: ∂F_z/∂α · ∂α/∂(U_Tθ − U_P) · w


@dataclass(frozen=True)
class _Tilt:
    """Forward tilt of the inflow plane from the hub plane, δ_c = offset + rate·(β₁c, β₁s) (linear, §2.15)."""

    offset: np.ndarray  # (P,)
    rate: np.ndarray  # (P, 2)
    fixed: bool = False  # rate = 0 (the hub plane itself): δ_c = offset

    def __call__(self, flap: np.ndarray) -> np.ndarray:
        if self.fixed:
            return self.offset
        return self.offset + self.rate[:, 0] * flap[:, 1] + self.rate[:, 1] * flap[:, 2]


def _tilt(options: _Options, points: _Points) -> _Tilt:
    """δ_c of the inflow plane by ``planes.plane_tilt`` at zero and at unit flapping (blade cyclic θ_con − K_Pβ)."""
    zero = np.zeros_like(points.mu)
    kp = points.kp
    if options.inflow_plane == "hub":
        return _Tilt(zero, np.zeros((points.size, 2)), fixed=True)

    def delta(b1c, b1s):
        hub = hub_plane(zero, zero, zero, zero, points.theta_1c - kp * b1c, points.theta_1s - kp * b1s, b1c, b1s)
        return np.broadcast_to(np.asarray(plane_tilt(hub, options.inflow_plane, kp)[0], dtype=float), zero.shape)

    offset = delta(zero, zero)
    return _Tilt(offset, np.stack([delta(zero + 1.0, zero) - offset, delta(zero, zero + 1.0) - offset], axis=-1))


def _inflow(options: _Options, points: _Points, mean: np.ndarray, flap: np.ndarray, delta_c: np.ndarray) -> _Inflow:
    """Inflow split and the linear model's gradients for the mean λ_HP of an iterate (notes §2.8–2.9)."""
    mu = points.mu
    if options.angle_given:
        climb = mu * np.tan(points.angle) - mu * delta_c  # λ_c in the given plane, turned to the HP: λ′ = λ − μδ_c
        induced = mean - climb
    else:
        climb, induced = np.full(mu.shape, np.nan), np.zeros(mu.shape)
    tip_path_mean = mean + mu * flap[:, 1]  # λ_TPP = λ_HP + μβ₁c (§2.15)
    if options.inflow_model == "uniform":
        zero = np.zeros(mu.shape)
        return _Inflow(mean, climb, induced, zero, zero, wake_skew_angle(mu, tip_path_mean), (), uniform=True)
    gradients = linear_inflow_gradients(options.inflow_model, mu, tip_path_mean)
    kx, ky = (np.broadcast_to(np.asarray(v, dtype=float), mu.shape) for v in (gradients.kx, gradients.ky))
    return _Inflow(mean, climb, induced, kx, ky, np.broadcast_to(gradients.wake_skew, mu.shape), gradients.warnings)


def _lift(options: _Options, alpha, grid: _Grid):
    """C_l and its slope dC_l/dα at the cells (slope by a central difference for a general airfoil)."""
    airfoil = options.rotor.airfoil
    if options.linear_lift:
        return options.lift_slope * alpha, options.lift_slope  # C_l = aα, Eq. (2.1.4)
    x = grid.x if _airfoils.is_spanwise(airfoil) else None
    lift = _airfoils.section_lift_coefficient
    cl = np.asarray(lift(airfoil, alpha, grid.mach, x), dtype=float)
    upper = np.asarray(lift(airfoil, alpha + SLOPE_STEP, grid.mach, x), dtype=float)
    lower = np.asarray(lift(airfoil, alpha - SLOPE_STEP, grid.mach, x), dtype=float)
    return cl, (upper - lower) / (2.0 * SLOPE_STEP)


def _inflow_field(inflow: _Inflow, grid: _Grid, basis: FourierBasis) -> np.ndarray:
    """λ(x, ψ) = λ_HP + λ_i(k_x x cos ψ + k_y x sin ψ) on the grid (notes §2.8–2.9, linear inflow models)."""
    return inflow.mean[:, None, None] + inflow.gradient(basis.sin, basis.cos)[..., None] * grid.x


def _flap_motion(basis: FourierBasis, flap: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """β and β′ on the basis' azimuths, shape (P, N) each, for the flap coefficients (P, 2H + 1)."""
    return flap @ basis.values.T, flap @ basis.first.T


def _cells(options: _Options, points: _Points, grid: _Grid, flap: np.ndarray, inflow: _Inflow,
           motion: tuple[np.ndarray, np.ndarray] | None = None) -> _Cells:
    """Section angle of attack and normal force on the grid (notes §2.12; ``docs/physics/forward-bet.md``);
    ``motion`` is (β, β′) from :func:`_flap_motion` when the caller has it."""
    basis = options.basis
    beta, beta_dot = motion or _flap_motion(basis, flap)
    offset = inflow.mean[:, None] + points.mu[:, None] * basis.cos * beta  # U_P = offset + x·rate
    rate = inflow.rate(beta_dot, basis.sin, basis.cos)
    up = grid.x * rate[..., None]
    up += offset[..., None]  # U_P = λ + xβ′ + μβ cos ψ
    if points.kp.any():
        pitch = grid.ut * (grid.theta - (points.kp[:, None] * beta)[..., None])  # U_Tθ, θ = θ_con − K_Pβ
    elif grid.linear is not None:
        pitch = grid.linear.pitch  # U_Tθ_con, kept with the grid
    else:
        pitch = grid.ut * grid.theta
    normal = pitch - up  # U_Tθ − U_P
    alpha = normal / grid.w  # α = (U_Tθ − U_P)/w
    if grid.linear is not None:
        return _Cells(beta, up, alpha, grid.linear.gain * normal, grid.linear.gain)  # F_z = (a/2)w(U_Tθ − U_P)
    cl, cl_slope = _lift(options, alpha, grid)
    factor = 1.0 if grid.lift is None else grid.lift
    if options.tip_loss.factor is not None:
        lam = _inflow_field(inflow, grid, basis)
        factor = factor * options.tip_loss.factor(grid.x, lam, options.rotor.blade_count)
    fz = 0.5 * grid.ut * grid.ut * cl * factor  # F_z = ½U_T² C_l F
    return _Cells(beta, up, alpha, fz, 0.5 * cl_slope * factor * grid.w)


def _section_moments(options: _Options, points: _Points, grid: _Grid, flap: np.ndarray, inflow: _Inflow,
                     motion: tuple[np.ndarray, np.ndarray]):
    """Per azimuth: Σ(c/c̄)F_z, Σ(c/c̄)xF_z and the slope moments Σ(c/c̄)g x^k (k = 0, 1, 2); the cells too when
    they had to be evaluated (general airfoil or Prandtl factor). ``motion`` is (β, β′) of :func:`_flap_motion`."""
    linear = grid.linear
    if linear is None:
        cells = _cells(options, points, grid, flap, inflow, motion)
        fz, g = grid.solidity_weight * cells.fz, grid.solidity_weight * cells.slope
        return (_radial(fz), _radial(fz, grid.x), _radial(g), _radial(g, grid.x), _radial(g, grid.x, grid.x)), cells
    basis, mu = options.basis, points.mu[:, None]
    beta, beta_dot = motion
    offset = inflow.mean[:, None] + mu * basis.cos * beta  # U_P = offset + x·rate
    rate = inflow.rate(beta_dot, basis.sin, basis.cos)
    s0, s1, s2 = linear.s0, linear.s1, linear.s2
    thrust, moment = linear.pitch0, linear.pitch1  # Σ(c/c̄)G(U_Tθ − U_P) x^k, k = 0, 1
    if points.kp.any():  # θ = θ_con − K_Pβ
        coupling = points.kp[:, None] * beta
        ut0, ut1 = s1 + mu * basis.sin * s0, s2 + mu * basis.sin * s1  # Σ(c/c̄)G U_T x^k, U_T = x + μ sin ψ
        thrust, moment = thrust - coupling * ut0, moment - coupling * ut1
    thrust = thrust - offset * s0 - rate * s1
    moment = moment - offset * s1 - rate * s2
    return (thrust, moment, s0, s1, s2), None


@dataclass(frozen=True)
class _Evaluation:
    """Residuals at an iterate and what its Newton Jacobian needs."""

    flap: np.ndarray  # (P, n)
    inflow: _Inflow
    cells: _Cells | None
    thrust: np.ndarray  # (P, N) Σ(c/c̄)F_z
    moment: np.ndarray  # (P, N) Σ(c/c̄)xF_z
    slopes: tuple[np.ndarray, np.ndarray, np.ndarray]  # (P, N) Σ(c/c̄)g x^k, k = 0, 1, 2
    ct: np.ndarray
    residual: np.ndarray  # (P, n + 1)
    betz_residual: np.ndarray  # (P,)
    momentum: list[np.ndarray] | None  # f′ = ∂m/∂λ_i and κ/(2s) = −∂m/∂C_T of the momentum residual


def _momentum_residual(options: _Options, points: _Points, ct, induced, climb_tpp):
    """Glauert's equation on the disk (TPP) as a residual, m = λ_i − κC_T/(2√(μ² + λ′²)), λ′ = λ_c,TPP + λ_i/κ
    (notes §2.8), with ∂m/∂λ_i = f′ = 1 + C_Tλ′/(2s³), ∂m/∂C_T = −κ/(2s) and ∂m/∂λ_c,TPP = κ(f′ − 1)."""
    kappa, mu = options.induced_power_factor, points.mu
    ideal = climb_tpp + induced / kappa  # λ′ = λ_c + λ_i/κ
    speed = np.maximum(np.sqrt(mu * mu + ideal * ideal), MOMENTUM_SPEED_FLOOR)  # s = √(μ² + λ′²)
    residual = induced - kappa * ct / (2.0 * speed)  # Eq. (2.8): λ_i = κC_T/(2s)
    slope = 1.0 + ct * ideal / (2.0 * speed**3)
    return residual, slope, kappa / (2.0 * speed)


def _evaluate(options: _Options, points: _Points, grid: _Grid, tilt: _Tilt, z: np.ndarray) -> _Evaluation:
    """Residuals of the flap Galerkin rows ⟨φ_k(β″ + ν²β − M)⟩ and of the inflow row at the iterate z = (b, λ_HP)."""
    basis, rotor = options.basis, options.rotor
    n = basis.size
    flap, mean = z[:, :n], z[:, n]
    mu = points.mu
    delta_c = tilt(flap)
    inflow = _inflow(options, points, mean, flap, delta_c)
    motion = _flap_motion(basis, flap)
    (thrust, moment, *slopes), cells = _section_moments(options, points, grid, flap, inflow, motion)
    lock = (points.lock_number / options.lift_slope)[:, None]  # γ/a
    beta = motion[0]
    residual = np.empty((points.size, n + 1))
    residual[:, :n] = (flap @ basis.second.T + points.flap_frequency[:, None] ** 2 * beta
                       - lock * moment) @ basis.projection.T  # M = (γ/a)Σ x(c/c̄)F_z
    ct = rotor.solidity * (thrust.sum(-1) / basis.points)  # C_T = σ⟨Σ(c/c̄)F_z⟩
    momentum = None
    if options.momentum:
        climb_tpp = inflow.climb + mu * flap[:, 1]  # λ_c,TPP = λ_c,HP + μβ₁c
        residual[:, n], *momentum = _momentum_residual(options, points, ct, inflow.induced, climb_tpp)
    else:
        residual[:, n] = mean - (points.inflow - mu * delta_c)  # λ_HP = λ′ − μδ_c
    betz = options.tip_loss.effective_radius
    betz_residual = np.zeros(mu.shape) if betz is None else grid.upper - betz(ct, rotor.blade_count)
    return _Evaluation(flap, inflow, cells, thrust, moment, tuple(slopes), ct, residual, betz_residual, momentum)


def _flap_block(options: _Options, points: _Points, slopes) -> np.ndarray:
    """Galerkin matrix of β″ − (∂M/∂β′)β′ + (ν² − ∂M/∂β)β, the flap rows' Jacobian (notes §2.12.1)."""
    basis, mu, kp = options.basis, points.mu[:, None], points.kp[:, None]
    s0, s1, s2 = slopes
    lock = (points.lock_number / options.lift_slope)[:, None]  # γ/a
    damping = lock * s2  # −∂M/∂β′ = (γ/a)Σ x²(c/c̄)g
    stiffness = lock * (kp * (s2 + mu * basis.sin * s1) + mu * basis.cos * s1)  # −∂M/∂β = (γ/a)Σ x(c/c̄)g(K_PU_T + μc)
    return galerkin_operator(basis, damping, stiffness, points.flap_frequency**2)


def _jacobian(options: _Options, points: _Points, tilt: _Tilt, evaluation: _Evaluation, flap_block) -> np.ndarray:
    """Newton Jacobian of the residuals with respect to (b, λ_HP); ``flap_block`` from :func:`_flap_block`."""
    basis, sigma = options.basis, options.rotor.solidity
    n = basis.size
    mu, kp = points.mu, points.kp
    mu_ = mu[:, None]
    s0, s1, s2 = evaluation.slopes
    inflow = evaluation.inflow
    lock = (points.lock_number / options.lift_slope)[:, None]
    if inflow.uniform:
        s1_mean, s0_mean = s1, s0  # Σ(c/c̄)g(1 + x(k_x cos ψ + k_y sin ψ))x^k with k_x = k_y = 0
    else:
        gradient = (inflow.kx[:, None] * basis.cos + inflow.ky[:, None] * basis.sin) * (inflow.induced != 0.0)[:, None]
        s1_mean, s0_mean = s1 + gradient * s2, s0 + gradient * s1
    jacobian = np.zeros((points.size, n + 1, n + 1))
    jacobian[:, :n, :n] = flap_block
    jacobian[:, :n, n] = (lock * s1_mean) @ basis.projection.T  # −∂M/∂λ_HP, projected
    row = jacobian[:, n, :]  # inflow row
    if evaluation.momentum is None:  # λ_HP − (λ′ − μδ_c)
        row[:, n] = 1.0
        row[:, 1:3] += mu_ * tilt.rate
    else:  # m(λ_i, C_T, λ_c,TPP) with λ_i = λ_HP − λ_c,HP, λ_c,HP = μ tan α′ − μδ_c, λ_c,TPP = λ_c,HP + μβ₁c
        slope, thrust_gain = evaluation.momentum
        dct_dbeta = -(kp[:, None] * (s1 + mu_ * basis.sin * s0) + mu_ * basis.cos * s0)  # ∂C_T/∂β per azimuth
        dct_db = (sigma / basis.points) * (dct_dbeta @ basis.values - s1 @ basis.first)
        dct_dmean = -sigma * s0_mean.mean(-1)
        kappa = options.induced_power_factor
        row[:, n] = slope - thrust_gain * dct_dmean
        row[:, :n] = -thrust_gain[:, None] * dct_db
        row[:, 1] += kappa * (slope - 1.0) * mu
        row[:, 1:3] += (mu * (slope - kappa * (slope - 1.0)))[:, None] * tilt.rate
    return jacobian


# --- Newton iteration ---------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class _Solution:
    z: np.ndarray
    grid: _Grid
    tilt: _Tilt
    evaluation: _Evaluation
    converged: np.ndarray
    iterations: int
    residual: np.ndarray


def _initial_state(options: _Options, points: _Points) -> tuple[np.ndarray, np.ndarray]:
    """Start: zero flapping; λ_HP given, or momentum inflow for the uniform-inflow hover thrust estimate; B from it."""
    rotor = options.rotor
    n = options.basis.size
    z = np.zeros((points.size, n + 1))
    betz = options.tip_loss.effective_radius
    if not options.momentum and betz is None:  # nothing needs the thrust estimate
        z[:, n] = points.inflow
        return z, np.ones(points.size)
    ct = np.maximum(rotor.solidity * options.lift_slope * points.collective / 6.0 * (1.0 + 1.5 * points.mu**2), 1e-4)
    if options.momentum:  # λ_i = κC_T/(2√(μ² + C_T/2)), Glauert's with the hover inflow in the root
        z[:, n] = points.mu * np.tan(points.angle) + options.induced_power_factor * ct / (
            2.0 * np.sqrt(points.mu**2 + 0.5 * ct))
    else:
        z[:, n] = points.inflow
    upper = np.ones(points.size) if betz is None else betz(ct, rotor.blade_count)
    return z, upper


def _check_upper(options: _Options, upper: np.ndarray) -> None:
    if options.tip_loss.effective_radius is None:  # B = 1 > x₀
        return
    if np.any(upper <= options.rotor.root_cutout):
        raise OutsideValidityError("Betz's effective radius falls inside the root cut-out", parameter="tip_loss",
                                   indices=offending_indices(upper <= options.rotor.root_cutout))


def _newton_step(jacobian: np.ndarray, residual: np.ndarray) -> np.ndarray:
    """−J⁻¹R for stacked systems; the least-squares step where a Jacobian is singular (a flap equation left without
    aerodynamic damping by deep stall)."""
    try:
        return -np.linalg.solve(jacobian, residual[..., None])[..., 0]
    except np.linalg.LinAlgError:
        return -(np.linalg.pinv(jacobian) @ residual[..., None])[..., 0]


def _step_scale(step: np.ndarray, new: np.ndarray, n: int) -> np.ndarray:
    """Factor ≤ 1 per point that keeps a new Newton step within MAX_FLAP_STEP and MAX_INFLOW_STEP, shape (P, 1)."""
    flap = np.abs(step[:, :n]).max(-1) / MAX_FLAP_STEP
    inflow = np.abs(step[:, n]) / MAX_INFLOW_STEP
    return np.where(new, 1.0 / np.maximum(1.0, np.maximum(flap, inflow)), 1.0)[:, None]


def _solve(options: _Options, points: _Points) -> _Solution:
    """Newton iteration on (flap coefficients, λ_HP), with Betz's B updated from each iterate's C_T; a step that
    raises a point's residual is halved. With linear lift the flap rows' Jacobian depends on the grid alone."""
    z, upper = _initial_state(options, points)
    _check_upper(options, upper)
    grid, tilt = _grid(options, points, upper), _tilt(options, points)
    betz = options.tip_loss.effective_radius
    # linear lift, prescribed uniform inflow, no Betz: the system is linear and one full step solves it; otherwise
    # steps are capped (the Jacobian leaves out k_x(χ), F and B, or the lift slope changes)
    exact = grid.linear is not None and not options.momentum and options.inflow_model == "uniform" and betz is None
    previous_norm = np.full(points.size, np.inf)
    step = np.zeros(z.shape)
    flap_block = None
    for iteration in range(1, options.max_iterations + 1):
        evaluation = _evaluate(options, points, grid, tilt, z)
        norm = np.abs(evaluation.residual).max(-1)
        if betz is not None:
            norm = np.maximum(norm, np.abs(evaluation.betz_residual))
        done = norm <= options.tolerance
        if done.all():
            return _Solution(z, grid, tilt, evaluation, done, iteration - 1, norm)
        if flap_block is None or grid.linear is None:
            flap_block = _flap_block(options, points, evaluation.slopes)
        jacobian = _jacobian(options, points, tilt, evaluation, flap_block)
        worse = (norm > previous_norm) & ~done
        new = ~worse & ~done
        if new.all():  # the common case: a full Newton step everywhere
            step = _newton_step(jacobian, evaluation.residual)
            if not exact:
                step *= _step_scale(step, new, options.basis.size)
            z = z + step
            previous_norm = norm
        else:
            step = np.where(worse[:, None], 0.5 * step, 0.0)  # backtrack: half the last step
            if new.any():
                step[new] = _newton_step(jacobian[new], evaluation.residual[new])
            if not exact:
                step *= _step_scale(step, new, options.basis.size)
            z = z + np.where(worse[:, None], -step, step)
            previous_norm = np.where(worse, previous_norm, norm)
        if betz is not None:  # a new B moves the stations: residuals on the old grid no longer compare
            upper = np.where(done, upper, betz(evaluation.ct, options.rotor.blade_count))
            _check_upper(options, upper)
            grid, flap_block = _grid(options, points, upper), None
            previous_norm = np.full(points.size, np.inf)
    bad = ~done
    raise ConvergenceError("the forward-flight blade element solution did not converge at operating point(s) "
                           f"{offending_indices(bad)}", iterations=options.max_iterations,
                           residual=float(norm[bad].max()), parameter="collective", indices=offending_indices(bad))


# --- Loads, diagnostics and results -------------------------------------------------------------------------------


def _loads(options: _Options, points: _Points, grid: _Grid, cells: _Cells, evaluation: _Evaluation) -> dict:
    """Rotor coefficients and the energy terms from the converged section state (notes §2.12)."""
    rotor, basis, inflow = options.rotor, options.basis, evaluation.inflow
    if options.constant_drag is not None:
        cd = options.constant_drag  # δ₀ + δ₁α + δ₂α² with δ₁ = δ₂ = 0, Eq. (2.1.6)
    else:
        x = grid.x if _airfoils.is_spanwise(rotor.airfoil) else None
        cd = np.asarray(_airfoils.section_drag_coefficient(rotor.airfoil, cells.alpha, grid.mach, x), dtype=float)
    ur = points.mu[:, None] * basis.cos  # U_R = μ cos ψ
    drag_x, drag_r = options.drag.forces(0.5 * cd, grid.ut, ur[..., None], grid.w)
    if grid.lift is None:
        fx = cells.up / grid.ut  # U_T ≠ 0 at every Gauss station
    else:
        fx = np.divide(cells.up, grid.ut, out=np.zeros_like(cells.up), where=grid.ut != 0.0)
    fx *= cells.fz
    fx += drag_x  # F_x = F_z U_P/U_T + D_x
    thrust = evaluation.thrust
    in_plane = _radial(grid.solidity_weight, fx)
    radial_force = -cells.beta * thrust  # Σ(c/c̄)F_r, F_r = −βF_z (+ D_r)
    dissipation = _radial(grid.solidity_weight, grid.ut, drag_x)
    if drag_r is not None:
        radial_drag = _radial(grid.solidity_weight, drag_r)
        radial_force = radial_force + radial_drag
        dissipation = dissipation + ur * radial_drag
    inflow_force = inflow.mean[:, None] * thrust  # ΣλF_z
    if not inflow.uniform:
        inflow_force = inflow_force + inflow.gradient(basis.sin, basis.cos) * evaluation.moment
    scale = rotor.solidity / basis.points  # σ⟨·⟩
    return {
        "ct": scale * thrust.sum(-1),  # C_T = σ⟨∫F_z⟩
        "ch": scale * (in_plane * basis.sin + radial_force * basis.cos).sum(-1),  # σ⟨∫(F_x sin ψ + F_r cos ψ)⟩
        "cy": scale * (radial_force * basis.sin - in_plane * basis.cos).sum(-1),  # σ⟨∫(−F_x cos ψ + F_r sin ψ)⟩
        "cq": scale * _radial(grid.solidity_weight, grid.x, fx).sum(-1),  # C_Q = σ⟨∫xF_x⟩
        "inflow_power": scale * inflow_force.sum(-1),  # σ⟨∫λF_z⟩
        "profile_power": scale * dissipation.sum(-1),  # σ⟨∫(U_T D_x + U_R D_r)⟩
        "table_clamped": _table_clamped(options, grid, cells),
    }


def _table_clamped(options: _Options, grid: _Grid, cells: _Cells) -> np.ndarray:
    """Points where the airfoil held coefficients at its table's edge in a cell with |U_T| > 0.05."""
    airfoil = options.rotor.airfoil
    if getattr(airfoil, "out_of_range", None) is None or options.linear_lift:
        return np.zeros(grid.x.shape[0], dtype=bool)
    x = grid.x if _airfoils.is_spanwise(airfoil) else None
    outside = _airfoils.section_out_of_range(airfoil, cells.alpha, grid.mach, x)
    return np.any(outside & (np.abs(grid.ut) > STALL_SEARCH_MIN_UT) & (grid.weight > 0.0), axis=(1, 2))


def _angle_at(options: _Options, points: _Points, flap: np.ndarray, inflow: _Inflow, x, psi):
    """α = θ − U_P/U_T [rad] of the converged state at stations ``x`` (P, J) for azimuths ``psi`` (P, I), shape
    (P, I, J); −inf where U_T ≤ 0.05 (outside the stall search region)."""
    rotor, mu = options.rotor, points.mu[:, None]
    beta, beta_dot = evaluate(options.basis, flap[:, None, :], psi)
    s, c = np.sin(psi), np.cos(psi)
    pitch_psi = points.theta_1c[:, None] * c + points.theta_1s[:, None] * s - points.kp[:, None] * beta
    pitch_x = points.collective[:, None] + rotor.twist(x) - options.twist_reference
    offset = inflow.mean[:, None] + mu * c * beta  # U_P = offset + x·rate
    rate = inflow.rate(beta_dot, s, c)
    ut = x[:, None, :] + (mu * s)[..., None]
    valid = ut > STALL_SEARCH_MIN_UT
    ratio = (offset[..., None] + x[:, None, :] * rate[..., None]) / np.where(valid, ut, 1.0)
    return np.where(valid, pitch_x[:, None, :] + pitch_psi[..., None] - ratio, -np.inf)  # α_s = θ − U_P/U_T


def _max_angle_of_attack(options: _Options, points: _Points, grid: _Grid, cells: _Cells, flap, inflow):
    """Largest α over x ≥ max(x₀, 0.3), U_T > 0.05 (notes §2.12.2): the best solver-grid cell, refined on the
    reference lattice Δψ = 0.25°, Δx = 0.001 in the windows of STALL_WINDOWS."""
    size = points.size
    rows = np.arange(size)
    x_min = max(options.rotor.root_cutout, STALL_SEARCH_MIN_RADIUS)
    count_x = round((1.0 - x_min) / STALL_GRID_RADIAL_STEP)
    n_psi = round(2.0 * np.pi / STALL_GRID_AZIMUTH_STEP)
    valid = (grid.x >= x_min) & (grid.ut > STALL_SEARCH_MIN_UT)
    k = np.argmax(np.where(valid, cells.alpha, -np.inf).reshape(size, -1), axis=-1)
    i_grid, j_grid = np.unravel_index(k, grid.x.shape[1:])
    psi_index = np.round(options.basis.azimuth[i_grid] / STALL_GRID_AZIMUTH_STEP).astype(int)
    x_index = np.round((grid.x[rows, i_grid, j_grid] - x_min) / STALL_GRID_RADIAL_STEP).astype(int)
    for (psi_half, psi_stride), (x_half, x_stride) in STALL_WINDOWS:
        i = np.mod(psi_index[:, None] + np.arange(-psi_half, psi_half + 1, psi_stride), n_psi)
        j = np.clip(x_index[:, None] + np.arange(-x_half, x_half + 1, x_stride), 0, count_x)
        alpha = _angle_at(options, points, flap, inflow, x_min + j * STALL_GRID_RADIAL_STEP,
                          i * STALL_GRID_AZIMUTH_STEP).reshape(size, -1)
        best = np.argmax(alpha, axis=-1)
        psi_index, x_index = i[rows, best // j.shape[1]], j[rows, best % j.shape[1]]
        alpha_max = alpha[rows, best]
    return alpha_max, x_min + x_index * STALL_GRID_RADIAL_STEP, psi_index * STALL_GRID_AZIMUTH_STEP


def reversed_flow_area(advance_ratio, root_cutout=0.0):
    """Fraction of the disk area where the blade (x₀ ≤ x ≤ 1) is in reversed flow, U_T = x + μ sin ψ < 0 [-].

    The reversed region is the circle of diameter μ centred at x = μ/2, ψ = 270° (notes §2.12.2;
    ``docs/physics/forward-bet.md``); its part outside the root cut-out and inside the tip is, with
    u₀ = arcsin min(1, x₀/μ) and u₁ = arcsin min(1, 1/μ),

        A/(πR²) = (1/π)[μ²((u₁ − u₀)/2 − (sin 2u₁ − sin 2u₀)/4) − x₀²(u₁ − u₀) + (1 − x₀²)(π/2 − u₁)],

    μ²/4 for x₀ = 0 and μ ≤ 1.

    Parameters
    ----------
    advance_ratio : array_like
        μ [-], ≥ 0.
    root_cutout : float
        x₀ [-].
    """
    mu = np.asarray(advance_ratio, dtype=float)
    x0 = float(root_cutout)
    if x0 == 0.0 and (mu <= 1.0).all():
        area = 0.25 * mu * mu  # the whole circle on the blade (u₀ = 0, u₁ = π/2)
        return area[()] if area.ndim == 0 else area
    u0 = np.where(mu > x0, np.arcsin(x0 / np.where(mu > x0, mu, 1.0)), 0.5 * np.pi)  # arcsin min(1, x₀/μ)
    u1 = np.where(mu > 1.0, np.arcsin(1.0 / np.where(mu > 1.0, mu, 1.0)), 0.5 * np.pi)  # arcsin min(1, 1/μ)
    u1 = np.maximum(u1, u0)
    area = (mu * mu * ((u1 - u0) / 2.0 - (np.sin(2.0 * u1) - np.sin(2.0 * u0)) / 4.0) - x0 * x0 * (u1 - u0)
            + (1.0 - x0 * x0) * (0.5 * np.pi - u1)) / np.pi
    return area[()] if area.ndim == 0 else area


@lru_cache(maxsize=8)
def _retreating_rows(harmonics: int) -> tuple[np.ndarray, np.ndarray, float, float]:
    """φ_k(270°), φ_k′(270°), sin 270° and cos 270° of the basis with ``harmonics`` harmonics (read-only)."""
    psi = 1.5 * np.pi
    basis = fourier_basis(harmonics, POINTS_PER_HARMONIC * harmonics + EXTRA_POINTS)
    values, slopes = evaluate(basis, np.eye(basis.size), psi)  # coefficient vector e_k gives φ_k(ψ), φ_k′(ψ)
    values.setflags(write=False)
    slopes.setflags(write=False)
    return values, slopes, float(np.sin(psi)), float(np.cos(psi))


def _retreating_tip(options: _Options, points: _Points, flap: np.ndarray, inflow: _Inflow) -> np.ndarray:
    """α(1, 270°) = θ − U_P/U_T of the solution, as :func:`_angle_at` gives it at that one station (−inf where
    U_T = 1 − μ ≤ 0.05), NaN for μ ≥ 1 (U_T ≤ 0)."""
    mu = points.mu
    values, slopes, s, c = _retreating_rows(options.basis.harmonics)
    beta, beta_dot = flap @ values, flap @ slopes
    pitch = (points.collective + options.twist_tip + points.theta_1c * c
             + points.theta_1s * s - points.kp * beta)
    up = inflow.mean + mu * c * beta  # U_P at x = 1
    if not inflow.uniform:
        up = up + inflow.gradient(s, c)[:, 0]
    up = up + beta_dot
    ut = 1.0 + mu * s
    valid = ut > STALL_SEARCH_MIN_UT
    alpha = np.where(valid, pitch - up / np.where(valid, ut, 1.0), -np.inf)
    return np.where(mu < 1.0, alpha, np.nan)


def _block(options: _Options, points: _Points) -> dict:
    """Solve one block of operating points and collect its per-point outputs."""
    solution = _solve(options, points)
    grid, evaluation = solution.grid, solution.evaluation
    n = options.basis.size
    flap, mean = solution.z[:, :n], solution.z[:, n]
    inflow = evaluation.inflow
    cells = evaluation.cells or _cells(options, points, grid, flap, inflow)
    out = _loads(options, points, grid, cells, evaluation)
    out.update(flap=flap, mean=mean, induced=inflow.induced, wake_skew=inflow.wake_skew,
               shaft=points.angle - solution.tilt(flap), converged=solution.converged, residual=solution.residual,
               retreating=_retreating_tip(options, points, flap, inflow))
    if options.diagnostics:
        found = _max_angle_of_attack(options, points, grid, cells, flap, inflow)
    else:
        found = (np.full(points.size, np.nan),) * 3
    out["max_alpha"], out["max_x"], out["max_psi"] = found
    if options.maps:
        sigma_local = options.rotor.solidity * grid.solidity_weight / np.where(grid.weight > 0, grid.weight, 1.0)
        out.update(map_x=grid.x, map_weight=grid.weight, map_lambda=_inflow_field(inflow, grid, options.basis),
                   map_alpha=cells.alpha,
                   map_mach=grid.mach, map_thrust=sigma_local * cells.fz)
    out["_iterations"] = solution.iterations
    out["_warnings"] = evaluation.inflow.warnings + _momentum_warnings(options, points, out["ct"], inflow, flap)
    return out


def _momentum_warnings(options: _Options, points: _Points, ct, inflow: _Inflow, flap) -> tuple[str, ...]:
    """Glauert's flags at the solution (``momentum_nonunique`` where the momentum equation has several roots:
    the iteration returns the one reached from the hover-like start), after refusing non-positive thrust."""
    if not options.momentum:
        return ()
    if np.any(ct <= 0.0):
        raise OutsideValidityError("momentum inflow needs positive thrust; prescribe the inflow ratio instead",
                                   parameter="collective", indices=offending_indices(ct <= 0.0))
    mu = points.mu
    climb_tpp = inflow.climb + mu * flap[:, 1]
    disk = glauert_inflow(ct, mu, np.arctan(climb_tpp / np.where(mu > 0.0, mu, 1.0)), options.induced_power_factor)
    return disk.warnings


def _joined(blocks: list[dict], key: str) -> np.ndarray:
    return blocks[0][key] if len(blocks) == 1 else np.concatenate([b[key] for b in blocks], axis=0)


def _shaped(value: np.ndarray, shape: tuple[int, ...]):
    """A flat per-point array in the operating points' shape; a float for a single point."""
    if type(value) is not np.ndarray:
        value = np.asarray(value)
    if not shape and value.ndim == 1:
        return value[0]  # a numpy scalar (np.float64 is a float)
    return value.reshape(shape + value.shape[1:])


def forward_rotor(
    rotor: Rotor,
    advance_ratio,
    collective,
    theta_1c=0.0,
    theta_1s=0.0,
    *,
    lock_number,
    flap_frequency=1.0,
    pitch_flap_coupling=0.0,
    inflow_ratio=None,
    shaft_angle=None,
    induced_power_factor: float = 1.0,
    inflow_model: str = "uniform",
    inflow_plane: str = "hub",
    reversed_flow: bool = True,
    drag: str = "tangential",
    tip_loss: str = "none",
    azimuth_points: int = AZIMUTH_POINTS,
    radial_points: int = RADIAL_POINTS,
    harmonics: int = FLAP_SOLUTIONS["periodic"],
    tip_mach: float | None = None,
    stall_angle: float | None = None,
    diagnostics: bool = True,
    maps: bool = False,
    tolerance: float = TOLERANCE,
    max_iterations: int = MAX_ITERATIONS,
) -> ForwardRotorResult:
    """Rotor in forward flight by the numerical blade element model with periodic flapping (notes §2.12, §2.12.1,
    §2.12.2, §2.15; ``docs/physics/forward-bet.md``).

    Section loads (U_T = x + μ sin ψ, U_P = λ + xβ′ + μβ cos ψ, U_R = μ cos ψ, θ = θ_con − K_Pβ, w = |U_T| with
    reversed flow, else U_T)::

        α = (U_Tθ − U_P)/w,  F_z = ½U_T²C_l(α, M)F,  F_x = F_zU_P/U_T + D_x,  F_r = −βF_z + D_r
        C_T = ⟨∫σ(x)F_z⟩,  C_H = ⟨∫σ(x)(F_x sin ψ + F_r cos ψ)⟩,  C_Y = ⟨∫σ(x)(−F_x cos ψ + F_r sin ψ)⟩,
        C_Q = ⟨∫σ(x)xF_x⟩;   β″ + ν_β²β = (γ/a)∫x(c/c̄)F_z dx  (Fourier–Galerkin, H harmonics)

    on an N_ψ × N_x grid (trapezoid in ψ, Gauss–Legendre in x split at x = −μ sin ψ). The inflow is
    λ(x, ψ) = λ_HP + λ_i(k_x x cos ψ + k_y x sin ψ) with the linear model's k_x, k_y at χ = atan2(μ, λ_TPP); λ_HP is
    prescribed, or λ_HP = λ_c + λ_i with Glauert's λ_i(C_T) on the tip-path plane (λ_c,TPP = λ_c,HP + μβ₁c). With
    uniform inflow, H = 1, reversed flow off, tangential drag, x₀ = 0 and a constant-chord, linearly twisted
    linear-lift blade it reproduces the closed forms of §2.12 to rounding.

    Parameters
    ----------
    rotor : Rotor
        Geometry (chord(x), twist(x), root cut-out, blade count) and airfoil (any model: linear, C81, XFOIL, tables,
        sections). The airfoil's ``lift_curve_slope`` is the a of the Lock number.
    advance_ratio : array_like
        μ [-], 0 ≤ μ ≤ 1.
    collective : array_like
        Control collective θ_0.75 (pitch at 0.75R) [rad].
    theta_1c, theta_1s : array_like
        Hub-plane control cyclic θ₁c (cos ψ) and θ₁s (sin ψ) [rad].
    lock_number : array_like
        γ = ρac̄R⁴/I_b at the operating density [-], > 0 (c̄ the thrust-weighted chord σπR/b).
    flap_frequency : array_like
        Rotating flap frequency ν_β [/rev], ≥ 1 (1: articulated; above: root spring).
    pitch_flap_coupling : array_like
        K_P = tan δ₃ [-] (θ = θ_con − K_Pβ).
    inflow_ratio : array_like, optional
        Prescribed mean inflow λ of ``inflow_plane``, positive down [-]. Omit for momentum inflow.
    shaft_angle : array_like, optional
        Angle α of ``inflow_plane`` from the flight path, positive nose-down [rad], |α| < 90°: gives
        λ_c = μ tan α. Needed for momentum inflow and for non-uniform inflow models.
    induced_power_factor : float
        κ of the momentum inflow [-] (λ_i = κ(λ′ − λ_c)).
    inflow_model : str
        Linear inflow model, a key of ``LINEAR_INFLOW_MODELS`` (``uniform``, ``glauert``, ``coleman``, ``drees``,
        ``white_blake``, ``howlett``, ``pitt_peters``).
    inflow_plane : str
        Plane of the given ``inflow_ratio`` and ``shaft_angle``, a key of ``PLANES`` (``hub``, ``tip_path``,
        ``no_feathering``, ``control``); turned to the hub plane with the solution's tilt (§2.15). The cyclic is
        always the hub-plane control.
    reversed_flow : bool
        Reversed-flow section loads where U_T < 0 (default); False gives the closed forms' plain loads.
    drag : str
        ``tangential`` (default) or ``yawed`` (drag along the local yawed velocity), a key of ``DRAG_MODELS``.
    tip_loss : str
        ``none``, ``prandtl`` (factor on the section lift with the local inflow) or ``betz`` (lift integrated to
        B = 1 − √(2C_T)/b), a key of ``TIP_LOSS_MODELS``.
    azimuth_points : int
        N_ψ [-], ≥ 4H + 4.
    radial_points : int
        Gauss stations per azimuth N_x [-] (shared by the segments; ≥ 8, ≥ 12 with Betz).
    harmonics : int
        Galerkin harmonics H [-]: 1 is the harmonic solution, 12 the periodic one (``FLAP_SOLUTIONS``).
    tip_mach : float, optional
        Tip Mach number ΩR/c [-]: section Mach numbers for airfoil tables, the advancing-tip Mach number and
        ``compressibility``.
    stall_angle : float, optional
        α_stall of ``blade_stall`` [rad]; default the airfoil's stall angle, else 12°.
    diagnostics : bool
        Search the largest section angle of attack (off inside iterations such as trim).
    maps : bool
        Return the ψ × x maps.
    tolerance : float
        Newton tolerance on every residual [rad or -].
    max_iterations : int
        Newton iteration limit.

    Returns
    -------
    ForwardRotorResult

    Raises
    ------
    OutsideValidityError
        μ outside [0, 1] (``mu_out_of_range``), non-finite inputs, unknown model keys, too coarse a grid, Betz's B
        inside the root cut-out, momentum inflow with non-positive thrust.
    ConvergenceError
        The Newton iteration did not meet ``tolerance`` within ``max_iterations``.
    """
    options = _options(
        rotor, momentum=inflow_ratio is None, angle_given=shaft_angle is not None,
        induced_power_factor=induced_power_factor, inflow_model=inflow_model, inflow_plane=inflow_plane,
        reversed_flow=reversed_flow, drag=drag, tip_loss=tip_loss, azimuth_points=azimuth_points,
        radial_points=radial_points, harmonics=harmonics, tip_mach=tip_mach, stall_angle=stall_angle,
        diagnostics=diagnostics, maps=maps, tolerance=tolerance, max_iterations=max_iterations)
    points, shape = _points(advance_ratio, collective, theta_1c, theta_1s, lock_number, flap_frequency,
                            pitch_flap_coupling, inflow_ratio, shaft_angle)
    blocks = [_block(options, points.block(start, start + BLOCK_POINTS))
              for start in range(0, points.size, BLOCK_POINTS)]
    return _result(options, points, shape, blocks)


def _result(options: _Options, points: _Points, shape: tuple[int, ...], blocks: list[dict]) -> ForwardRotorResult:
    """The result in the operating points' shape; the derived quantities are computed on the shaped values (numpy
    floats for one point, where their arithmetic is cheapest)."""
    rotor = options.rotor
    if len(blocks) == 1:
        flat = {key: value for key, value in blocks[0].items() if not key.startswith(("_", "map_"))}
    else:
        flat = {key: _joined(blocks, key) for key in blocks[0] if not key.startswith(("_", "map_"))}
    flap = flat["flap"]
    flat.update(b0=flap[:, 0], b1c=flap[:, 1], b1s=flap[:, 2], mu=points.mu, kp=points.kp,
                collective=points.collective, theta_1c=points.theta_1c, theta_1s=points.theta_1s,
                lock_number=points.lock_number, flap_frequency=points.flap_frequency)
    if not options.angle_given:
        flat["shaft"] = np.zeros_like(points.mu)  # α_HP = α′ − δ_c; 0 when no angle was given
    o = {key: _shaped(value, shape) for key, value in flat.items()}
    mu, kp, b0, b1c, b1s = o["mu"], o["kp"], o["b0"], o["b1c"], o["b1s"]
    moment_scale = -rotor.solidity * options.lift_slope / (2.0 * o["lock_number"]) * (o["flap_frequency"]**2 - 1.0)
    o.update(
        t1c=o["theta_1c"] - kp * b1c, t1s=o["theta_1s"] - kp * b1s,  # blade cyclic θ = θ_con − K_Pβ
        cmx=moment_scale * b1s, cmy=moment_scale * b1c,  # C_M = −(σa/2γ)(ν_β² − 1)β₁
        ct_over_sigma=o["ct"] / rotor.solidity, collective_root=o["collective"] - options.twist_root,
        blade_collective=o["collective"] - kp * b0, area=reversed_flow_area(mu, rotor.root_cutout))
    if options.tip_mach is not None:
        o["mach"] = (1.0 + mu) * options.tip_mach  # advancing tip (1 + μ)ΩR/c
    planes = reference_planes(hub_plane(o["shaft"], o["mean"], o["ch"], o["cy"], o["t1c"], o["t1s"], b1c, b1s),
                              mu, o["ct"], kp)
    flags = rotor_flags(0.0 if options.reversed_flow else mu,  # reversed flow is modelled when on
                        o["ct_over_sigma"], (np.stack([o["collective"], b0, b1c, b1s, o["theta_1c"],
                                                       o["theta_1s"]]),),
                        o["shaft"] if options.angle_given else None,
                        o["max_alpha"] if options.diagnostics else None, options.stall_angle, o.get("mach"))
    extra = [WAKE_SKEW_REVERSED if w == "wake_skew_above_90" else w for b in blocks for w in b["_warnings"]]
    if np.any(flat["table_clamped"]):
        extra.append(AIRFOIL_TABLE_RANGE)
    maps = None
    if options.maps:
        maps = ForwardRotorMaps(
            azimuth=options.basis.azimuth,
            **{name: _shaped(_joined(blocks, key), shape) for name, key in (
                ("radius", "map_x"), ("weight", "map_weight"), ("inflow_ratio", "map_lambda"),
                ("angle_of_attack", "map_alpha"), ("thrust_density", "map_thrust"))},
            mach=None if options.tip_mach is None else _shaped(_joined(blocks, "map_mach"), shape))
    return ForwardRotorResult(
        ct=o["ct"], cq=o["cq"], cp=o["cq"], ch=o["ch"], cy=o["cy"], cmx=o["cmx"], cmy=o["cmy"],
        ct_over_sigma=o["ct_over_sigma"], inflow_power=o["inflow_power"], profile_power=o["profile_power"],
        beta_0=o["b0"], beta_1c=o["b1c"], beta_1s=o["b1s"], flap_harmonics=flap.reshape(shape + flap.shape[1:]),
        advance_ratio=o["mu"], inflow_ratio=o["mean"], induced_inflow_ratio=o["induced"] if options.angle_given
        else None, wake_skew=o["wake_skew"], shaft_angle=o["shaft"], collective=o["collective"],
        collective_root=o["collective_root"], blade_collective=o["blade_collective"], planes=planes,
        retreating_tip_angle_of_attack=o["retreating"], max_angle_of_attack=o["max_alpha"],
        max_angle_radius=o["max_x"], max_angle_azimuth=o["max_psi"], advancing_tip_mach=o.get("mach"),
        reversed_flow_area=o["area"], maps=maps,
        converged=bool(o["converged"]) if not shape else o["converged"],
        iterations=max(b["_iterations"] for b in blocks), residual=o["residual"],
        warnings=tuple(dict.fromkeys(flags + tuple(extra))),
    )
