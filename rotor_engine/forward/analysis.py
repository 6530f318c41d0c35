"""Entry points of the forward-flight rotor analyses: a rotor at given controls and the trims (notes §2.10–2.12,
§2.15, ch. 4; ``docs/physics/forward-rotor.md``, ``docs/physics/forward-bet.md``, ``docs/physics/trim.md``).

Each chooses its solver (the closed forms or the numerical blade element model), holds the physics decisions that
used to be made at the HTTP edge (the advance ratio of a speed, the hub-plane inflow that meets a prescribed inflow
of another plane or Glauert's momentum equation on the disk, the blade the closed forms take, the per-R airframe of
a trim, the dimensional scales) and returns the solver's result with the notes that name the models, the flags and
the warnings. Units: SI and radians, as everywhere in the engine.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import scipy.optimize

from rotor_engine.airfoils import LinearAirfoil, mach_warning
from rotor_engine.axial.analysis import PointFailure
from rotor_engine.dynamics import flap
from rotor_engine.dynamics.flap import FlapProperties
from rotor_engine.errors import ConvergenceError, OutsideValidityError, RotorEngineError
from rotor_engine.forward import bet, closed_form
from rotor_engine.forward import performance as energy
from rotor_engine.forward import trim as trim_solver
from rotor_engine.forward.closed_form import BladeProperties, closed_form_rotor
from rotor_engine.inflow import linear
from rotor_engine.inflow.glauert import glauert_inflow
from rotor_engine.rotor import REFERENCE_STATION, Rotor

#: Rotor models of the forward-flight analyses (the API's ``method``) → their largest advance ratio [-].
MAX_ADVANCE_RATIO = {"closed_form": closed_form.MAX_ADVANCE_RATIO, "numerical": bet.MAX_ADVANCE_RATIO}
#: Momentum inflow of the closed forms: secant iteration on the hub-plane λ (tolerance, iteration limit).
INFLOW_TOLERANCE = 1e-14
INFLOW_ITERATIONS = 50
#: Least thrust coefficient of the momentum start [-].
START_THRUST = 1e-4
#: The numerical model's options where the caller gives none (:func:`bet.forward_rotor`'s defaults).
NUMERICAL_DEFAULTS = {"harmonics": bet.FLAP_SOLUTIONS["periodic"], "reversed_flow": True, "drag": "tangential",
                      "azimuth_points": bet.AZIMUTH_POINTS, "radial_points": bet.RADIAL_POINTS}
#: Conventions every forward-flight rotor answer states (``docs/physics/forward-rotor.md``, "Conventions").
CONVENTIONS = (
    "hub-plane values unless a plane is named; ψ = 0 downwind (over the tail), 90° advancing; plane angles from the "
    "flight path, positive nose-down (plane tilted forward); λ positive down; β₁c > 0 blade up over the tail, "
    "β₁s > 0 up at ψ = 90°; H positive aft, Y toward ψ = 90°; C_My nose-up, C_Mx ψ = 90° side down; planes "
    "converted by the small-angle tilts of notes §2.15"
)
#: The trims (the API's ``trim``).
TRIMS = ("free_flight", "wind_tunnel")
#: Per-point answers of a trim, as the engine's free-flight result names them (SI, radians).
TRIM_STATE_FIELDS = ("speed", "flight_path_angle", "shaft_angle", "fuselage_pitch", "roll_angle", "collective",
                     "collective_root", "theta_1c", "theta_1s", "beta_0", "beta_1c", "beta_1s",
                     "tip_path_plane_angle", "inflow_ratio", "advance_ratio", "ct", "ch", "cy", "main_rotor_power",
                     "required_power", "tail_rotor_thrust")
#: Of these, the ones a wind-tunnel trim has no value for (None there).
FREE_FLIGHT_ONLY = ("flight_path_angle", "fuselage_pitch", "roll_angle", "tail_rotor_thrust")


class ClosedFormRotorError(OutsideValidityError):
    """A rotor the closed forms cannot represent (``parameter`` names the rotor's attribute; the numerical model
    takes any rotor)."""


@dataclass(frozen=True)
class ForwardAnalysis:
    """One forward-flight analysis's answer.

    Attributes
    ----------
    result
        The solver's result: a :class:`~rotor_engine.forward.closed_form.ClosedFormResult` or
        :class:`~rotor_engine.forward.bet.ForwardRotorResult` (:func:`forward_rotor`; None when no point was given),
        or the trimmed points, one dict per speed with :data:`TRIM_STATE_FIELDS` [SI, rad] and ``residuals``,
        ``iterations``, ``converged``, ``flags`` (:func:`trim`).
    notes : dict[str, str]
        What each model used is, by role (rotor, flapping, conventions, stall, inflow, ...), with the notes'
        equations.
    flags : tuple[str, ...]
        The solver's warning codes (``closed_form.REVERSED_FLOW``, ``glauert.MOMENTUM_NONUNIQUE``, ...), in order.
    warnings : tuple[str, ...]
        Warnings in words (a Mach-dependent airfoil read without a speed of sound).
    converged
        Per point, whether the rotor's iteration converged (None for a trim: each point carries its own).
    iterations : int
        Iterations (residual evaluations) of the rotor's solve [-].
    quantities : dict[str, Any]
        What the answer reports beside the result: the scales ``force`` ρA(ΩR)² [N], ``torque`` ρA(ΩR)²R [N·m],
        ``power`` ρA(ΩR)³ [W] (:func:`forward_rotor`); the inflow ``gradients`` and ``climb_inflow_ratio``
        (:func:`momentum_inflow`).
    failures : tuple[tuple[int, str], ...]
        The speeds of a trim sweep that did not trim: (position among the speeds given, why).
    """

    result: Any
    notes: dict[str, str]
    flags: tuple[str, ...] = ()
    warnings: tuple[str, ...] = ()
    converged: Any = None
    iterations: int = 0
    quantities: dict[str, Any] = field(default_factory=dict)
    failures: tuple[tuple[int, str], ...] = ()


# --- the rotor's inputs ---------------------------------------------------------------------------------------------


def flap_properties(rotor: Rotor, air_density: float, omega: float | None, **flap_inputs) -> FlapProperties:
    """γ, ν_β and K_P = tan δ₃ of a rotor for the forward-flight models, by the engine's one resolver
    :func:`flap.flap_properties` (notes §3.1–3.5; ``docs/physics/flap-dynamics.md`` (F1)–(F3)): γ given, or
    ρac̄R⁴/I_b with I_b given or mR³(1 − e)³/3 of a uniform blade; ν_β given, or from the hinge offset and the
    spring, or 1.

    The reference chord is the thrust-weighted c̄ = σπR/b, the one the numerical model normalises its flap moment by
    (``docs/physics/forward-bet.md``); c(0.75R) for a linear taper.

    Parameters
    ----------
    rotor : Rotor
        Geometry and airfoil (a, σ, R, b).
    air_density : float
        ρ [kg/m^3].
    omega : float or None
        Ω [rad/s] (needed by a flap spring).
    **flap_inputs
        The keyword arguments of :func:`flap.flap_properties` (lock_number, flap_inertia [kg·m²],
        blade_mass_per_length [kg/m], flap_frequency [/rev], flap_spring [N·m/rad], hinge_offset [-],
        pitch_flap_coupling δ₃ [rad]).
    """
    chord = rotor.solidity * math.pi * rotor.radius / rotor.blade_count  # c̄ = σπR/b
    return flap.flap_properties(**flap_inputs, rotor=rotor, air_density=air_density, omega=omega, chord=chord)


def closed_form_blade(rotor: Rotor, properties: FlapProperties) -> BladeProperties:
    """The closed forms' blade of a rotor (``docs/physics/forward-rotor.md``, "Closed forms": constant chord, linear
    twist, no root cut-out, symmetric linear airfoil with a constant C_d0) with its flap properties.

    Raises
    ------
    ClosedFormRotorError
        The rotor is not of that kind (``parameter`` the rotor attribute, ``airfoil.drag_coefficients`` for a
        drag polynomial).
    """
    try:
        return BladeProperties.from_rotor(rotor, properties.lock_number, properties.flap_frequency,
                                          properties.pitch_flap_ratio)
    except RotorEngineError as error:
        where, reason = error.parameter, error.message
        if where == "drag_coefficient":
            where, reason = "airfoil.drag_coefficients", "closed forms need a constant C_d0: (δ0, 0, 0)"
        raise ClosedFormRotorError(f"{reason} (method closed_form; method numerical takes any rotor)",
                                   parameter=where) from None


def trim_start_blade(rotor: Rotor, properties: FlapProperties) -> BladeProperties:
    """The blade the trim starts from when the numerical model carries any rotor (``docs/physics/trim.md``,
    "Solution"): its solidity, lift slope and the linear twist θ_tw = (θ(0.75) − θ(0))/0.75 with the same pitch at
    the root and at 0.75R (the closed forms' drag is not used)."""
    twist = (rotor.twist(REFERENCE_STATION) - rotor.twist(0.0)) / REFERENCE_STATION
    return BladeProperties(solidity=rotor.solidity, lift_slope=float(rotor.airfoil.lift_curve_slope),
                           twist=float(twist), lock_number=properties.lock_number,
                           flap_frequency=properties.flap_frequency,
                           pitch_flap_coupling=properties.pitch_flap_ratio)


def stall_angle(rotor: Rotor) -> float:
    """α_stall of the ``blade_stall`` flag [rad] (``docs/physics/forward-rotor.md`` §2.12.2): the airfoil's, else
    12°."""
    return getattr(rotor.airfoil, "stall_angle", None) or closed_form.DEFAULT_STALL_ANGLE


def tip_mach(tip_speed: float, speed_of_sound: float | None) -> float | None:
    """Hover tip Mach number ΩR/c [-] from ΩR [m/s] and c [m/s], when a speed of sound is given."""
    return None if speed_of_sound is None else tip_speed / speed_of_sound


def table_warnings(method: str, airfoil, speed_of_sound: float | None) -> tuple[str, ...]:
    """The warning for a Mach-dependent airfoil that the numerical model reads without a speed of sound [m/s] (the
    closed forms take the linear model's constants only)."""
    warning = mach_warning(airfoil, speed_of_sound) if method == "numerical" else None
    return () if warning is None else (warning,)


def numerical_model_options(numerical_options: dict | None, inflow_model: str = "uniform") -> dict:
    """The keyword options of :func:`bet.forward_rotor` (harmonics, reversed_flow, drag, inflow_model,
    azimuth_points, radial_points), :data:`NUMERICAL_DEFAULTS` and ``inflow_model`` where not given."""
    return {**NUMERICAL_DEFAULTS, "inflow_model": inflow_model, **(numerical_options or {})}


def rotor_model_notes(method: str, numerical_options: dict | None, stall: float) -> dict[str, str]:
    """The notes naming the rotor model, the flapping solution, the conventions and the stall angle [rad];
    ``numerical_options`` as :func:`numerical_model_options`."""
    if method == "closed_form":
        rotor = ("closed forms of notes §2.12 (C_T, C_H, C_Y, C_Q in the tip-path plane, turned to the hub plane): "
                 "small angles, linear lift, constant C_d0, uniform inflow, plain loads through the reversed-flow "
                 "region, no root cut-out or tip loss")
        flapping = ("harmonic balance of the rigid, centrally hinged blade with a root spring (ν_β) and pitch–flap "
                    "coupling (notes §2.12.1): β₀, β₁c, β₁s")
    else:
        numerical = numerical_model_options(numerical_options)
        rotor = (f"numerical blade element model (notes §2.12): {numerical['azimuth_points']} azimuths (trapezoid) "
                 f"× {numerical['radial_points']} Gauss stations split at the reversed-flow boundary; airfoil "
                 f"model at each cell; {numerical['drag']} drag; reversed-flow loads "
                 f"{'on' if numerical['reversed_flow'] else 'off (plain loads)'}")
        flapping = (f"periodic solution of the rigid flap equation with root spring and pitch–flap coupling by "
                    f"Fourier–Galerkin with {numerical['harmonics']} harmonic(s), with the inflow by Newton's method")
    return {"rotor": rotor, "flapping": flapping, "conventions": CONVENTIONS,
            "stall": f"blade_stall when the largest section angle exceeds α_stall = {math.degrees(stall):g}°"}


# --- a rotor at given controls ----------------------------------------------------------------------------------------


def advance_ratio_of(tip_speed: float, *, advance_ratio=None, speed=None, shaft_angle=None):
    """μ [-]: given, or from the speed V [m/s] and the plane angle α [rad] (0 without one), μ = V cos α/ΩR
    (``docs/physics/forward-rotor.md``, "Conventions"); ``tip_speed`` ΩR [m/s]."""
    if speed is None:
        return advance_ratio
    angle = 0.0 if shaft_angle is None else shaft_angle
    return speed * np.cos(angle) / tip_speed  # μ = V cos α/ΩR


def forward_rotor_checks(method: str, tip_speed: float, *, advance_ratio=None, speed=None,
                         shaft_angle=None) -> list[PointFailure]:
    """The rule of :func:`forward_rotor` that needs no solve, per point: μ within the rotor model's range
    (:data:`MAX_ADVANCE_RATIO`). Arguments as :func:`advance_ratio_of`; the failure names the variable given."""
    limit = MAX_ADVANCE_RATIO[method]
    mu = advance_ratio_of(tip_speed, advance_ratio=advance_ratio, speed=speed, shaft_angle=shaft_angle)
    invalid = np.asarray(mu, dtype=float) > limit
    reason = f"mu_out_of_range: the {method} model holds up to μ = {limit}"
    return [PointFailure("advance_ratio" if speed is None else "speed", invalid, reason)]


def forward_rotor(rotor: Rotor, properties: FlapProperties, tip_speed: float, air_density: float, *, collective,
                  theta_1c, theta_1s, advance_ratio=None, speed=None, shaft_angle=None, inflow_ratio=None,
                  method: str = "closed_form", control_plane: str = "hub", induced_power_factor: float = 1.0,
                  inflow_model: str = "uniform", numerical_options: dict | None = None,
                  speed_of_sound: float | None = None, maps: bool = False) -> ForwardAnalysis:
    """A rotor in forward flight at given controls (notes §2.10–2.12, §2.15; ``docs/physics/forward-rotor.md``,
    ``docs/physics/forward-bet.md``): the closed forms (:func:`closed_form_state`) or the numerical blade element
    model (:func:`bet.forward_rotor`), with the inflow prescribed in ``control_plane`` or Glauert's momentum inflow
    on the computed thrust.

    Parameters
    ----------
    rotor : Rotor
        Geometry and airfoil.
    properties : FlapProperties
        γ, ν_β, K_P (:func:`flap_properties`).
    tip_speed : float
        ΩR [m/s].
    air_density : float
        ρ [kg/m^3], for the dimensional scales.
    collective, theta_1c, theta_1s : array_like
        Control collective θ.75 and hub-plane control cyclic [rad].
    advance_ratio : array_like, optional
        μ [-]; or ``speed`` V [m/s], μ = V cos α/ΩR.
    shaft_angle : array_like, optional
        Angle α of ``control_plane`` from the flight path, positive nose-down [rad]; needed for momentum inflow.
    inflow_ratio : array_like, optional
        Prescribed mean λ through ``control_plane`` [-]; omit for momentum inflow.
    method : {"closed_form", "numerical"}
        Rotor model.
    control_plane : str
        Plane of ``shaft_angle`` and ``inflow_ratio`` (``hub``, ``tip_path``, ``no_feathering``, ``control``).
    induced_power_factor : float
        κ [-].
    inflow_model : str
        Linear inflow model, a key of ``linear.LINEAR_INFLOW_MODELS`` (the closed forms take uniform inflow).
    numerical_options : dict, optional
        Keyword options of :func:`bet.forward_rotor` (harmonics, reversed_flow, drag, azimuth_points,
        radial_points; :data:`NUMERICAL_DEFAULTS` where not given).
    speed_of_sound : float, optional
        c [m/s]: the tip Mach number ΩR/c.
    maps : bool
        Return the numerical model's ψ × x maps.

    Returns
    -------
    ForwardAnalysis
        With ``result`` None (and no flags or warnings) when no operating point is given (empty arrays).

    Raises
    ------
    ClosedFormRotorError
        The closed forms cannot represent the rotor.
    OutsideValidityError, ConvergenceError
        As the solvers raise them; momentum inflow with non-positive thrust.
    """
    stall = stall_angle(rotor)
    notes = {**rotor_model_notes(method, numerical_options, stall),
             "inflow": inflow_note(control_plane, inflow_ratio is not None, induced_power_factor, inflow_model)}
    mu = advance_ratio_of(tip_speed, advance_ratio=advance_ratio, speed=speed, shaft_angle=shaft_angle)
    if np.size(mu) == 0:  # no valid point: nothing to compute
        return ForwardAnalysis(None, notes)
    mach = tip_mach(tip_speed, speed_of_sound)
    momentum = inflow_ratio is None
    if method == "numerical":
        result = bet.forward_rotor(
            rotor, mu, collective, theta_1c, theta_1s, lock_number=properties.lock_number,
            flap_frequency=properties.flap_frequency, pitch_flap_coupling=properties.pitch_flap_ratio,
            inflow_ratio=inflow_ratio, shaft_angle=shaft_angle, induced_power_factor=induced_power_factor,
            inflow_plane=control_plane, tip_mach=mach, maps=maps,
            **numerical_model_options(numerical_options, inflow_model),
        )
        converged, iterations, inflow_flags = result.converged, result.iterations, ()
    else:
        blade = closed_form_blade(rotor, properties)
        state = {"mu": mu, "collective": collective, "theta_1c": theta_1c, "theta_1s": theta_1s,
                 "inflow": np.nan if momentum else inflow_ratio}
        result, converged, iterations, inflow_flags = closed_form_state(
            blade, state, angle=shaft_angle, plane=control_plane, momentum=momentum, kappa=induced_power_factor,
            mach=mach, stall=stall)
    dynamic = air_density * math.pi * rotor.radius**2 * tip_speed**2  # ρA(ΩR)²
    return ForwardAnalysis(
        result, notes, tuple(result.warnings) + tuple(inflow_flags), table_warnings(method, rotor.airfoil,
                                                                                    speed_of_sound),
        converged, iterations, {"force": dynamic, "torque": dynamic * rotor.radius, "power": dynamic * tip_speed})


def inflow_note(plane: str, prescribed: bool, kappa: float, inflow_model: str) -> str:
    """The note naming the inflow of :func:`forward_rotor`: prescribed in ``plane``, or Glauert's momentum inflow
    with κ [-] on the disk (``docs/physics/forward-performance.md``), and the linear model's distribution."""
    plane = plane.replace("_", "-")
    if prescribed:
        given = f"prescribed mean λ in the {plane} plane"
    else:
        given = (f"Glauert's momentum inflow on the computed thrust (notes §2.8) with κ = {kappa:g}, on the disk "
                 f"(tip-path plane), λ_c = μ tan α from the {plane}-plane angle")
    distribution = linear.LINEAR_INFLOW_MODELS[inflow_model].reference
    return f"{given}; distribution: {distribution}"


def closed_form_state(blade: BladeProperties, state: dict, *, angle, plane: str, momentum: bool, kappa: float,
                      mach: float | None, stall: float):
    """The closed forms (``closed_form_rotor``) at the hub-plane inflow that meets the request
    (``docs/physics/forward-rotor.md`` §2.12, §2.15).

    The closed forms take the hub-plane λ. A λ given in another plane P is λ_P = λ_HP + μδ_c, δ_c the plane's
    forward tilt from the hub plane (§2.15: β₁c for the tip-path plane, −θ₁s for the no-feathering plane), which
    depends on the flapping and so on λ_HP. Momentum inflow is Glauert's equation on the disk as the trim writes it
    (``trim.inflow_residual``, ``docs/physics/trim.md`` R5), with λ_i = λ_HP − λ_c,HP and
    λ_c,HP = μ tan α_P − μδ_c, as the numerical model does. Either condition is solved for λ_HP by the secant method
    (``scipy.optimize.newton``), all points in one vectorised iteration, from the hover-like momentum inflow of the
    thrust without induced inflow.

    Parameters
    ----------
    blade : BladeProperties
        σ, a, C_d0, θ_tw, γ, ν_β, K_P.
    state : dict
        ``mu`` μ [-], ``collective`` θ.75 [rad], ``theta_1c``, ``theta_1s`` hub-plane control cyclic [rad],
        ``inflow`` the prescribed λ_P [-] (NaN for momentum inflow).
    angle : array_like or None
        α_P of ``plane`` from the flight path [rad] (None: no angle, the planes' angles from the shaft).
    plane : str
        The plane P.
    momentum : bool
        Momentum inflow (else the prescribed λ_P).
    kappa : float
        κ [-].
    mach : float or None
        Tip Mach number ΩR/c [-].
    stall : float
        α_stall [rad].

    Returns
    -------
    tuple
        The :class:`~rotor_engine.forward.closed_form.ClosedFormResult`, converged per point, the residual
        evaluations and Glauert's flags at the solution.
    """
    mu, theta, t1c, t1s = state["mu"], state["collective"], state["theta_1c"], state["theta_1s"]
    calls = [0]

    def at(lam):  # the planes' angles are their tilts from the hub plane (shaft angle 0)
        rotor = closed_form_rotor(blade, mu, lam, theta, t1c, t1s, diagnostics=False)
        return rotor, getattr(rotor.planes, plane).angle

    def climb(delta_c):
        return mu * np.tan(angle) - mu * delta_c  # λ_c,HP = μ tan α_P − μδ_c

    def residual(lam):
        calls[0] += 1
        rotor, delta_c = at(lam)
        if not momentum:
            return lam + mu * delta_c - state["inflow"]  # λ_P = λ_HP + μδ_c
        return trim_solver.inflow_residual(lam, lam - climb(delta_c), rotor.ct, mu, rotor.beta_1c, kappa)

    if plane == "hub" and not momentum:
        lam, converged = state["inflow"], np.ones(np.shape(mu), dtype=bool)
    else:
        start = state["inflow"]
        if momentum:
            ct = np.maximum(at(mu * np.tan(angle))[0].ct, START_THRUST)
            start = mu * np.tan(angle) + kappa * ct / (2.0 * np.sqrt(mu * mu + 0.5 * ct))  # λ_i with λ_h in the root
        lam, converged = _secant(residual, start)
        if not np.all(converged):
            raise ConvergenceError("the closed forms' inflow did not converge", iterations=calls[0],
                                   residual=float(np.max(np.abs(residual(lam)))), parameter="inflow_ratio")
    rotor, delta_c = at(lam)
    flags = _momentum_flags(rotor, mu, climb(delta_c), kappa) if momentum else ()
    shaft = 0.0 if angle is None else angle - delta_c  # α_HP = α_P − δ_c
    result = closed_form_rotor(blade, mu, lam, theta, t1c, t1s, shaft_angle=shaft, tip_mach=mach, stall_angle=stall)
    return result, converged, calls[0], flags


def _momentum_flags(rotor, mu, climb_hub, kappa: float) -> tuple[str, ...]:
    """Glauert's flags at the solution (``momentum_nonunique`` where the equation has several roots), after
    refusing non-positive thrust."""
    if np.any(rotor.ct <= 0.0):
        raise OutsideValidityError("momentum inflow needs positive thrust; prescribe the inflow ratio instead",
                                   parameter="collective")
    climb_tpp = climb_hub + mu * rotor.beta_1c  # λ_c,TPP = λ_c,HP + μβ₁c
    disk_angle = np.arctan(climb_tpp / np.where(mu > 0.0, mu, 1.0))  # μ tan α = λ_c (λ_c = 0 when μ = 0)
    return tuple(glauert_inflow(rotor.ct, mu, disk_angle, kappa).warnings)


def _secant(function, start) -> tuple[np.ndarray, np.ndarray]:
    """Roots of an elementwise function near ``start`` and whether each converged (scipy's vectorised secant)."""
    found = scipy.optimize.newton(function, np.asarray(start, dtype=float), tol=INFLOW_TOLERANCE,
                                  maxiter=INFLOW_ITERATIONS, full_output=True, disp=False)
    if np.size(start) == 1:  # scipy takes its scalar path, with a RootResults
        root, info = found
        return root, np.full(np.shape(start), info.converged)
    return found.root, found.converged


# --- trim -----------------------------------------------------------------------------------------------------------


def trim_checks(rotor: Rotor, properties: FlapProperties, method: str, *, speeds, climb_rate=None
                ) -> list[PointFailure]:
    """The rules of :func:`trim` that need no solve: the closed forms represent the rotor (raised, a property of
    the request), and per speed V [m/s] the speed along the path is at least |V_c| [m/s] (V_c = V sin γ_fp)."""
    if method == "closed_form":
        closed_form_blade(rotor, properties)
    if climb_rate is None:
        return []
    speeds = np.asarray(speeds, dtype=float)
    reason = f"the speed along the path must be at least |climb_rate| = {abs(climb_rate):g} m/s"
    return [PointFailure("speed", speeds < abs(climb_rate), reason)]


def trim_failure_reason(message: str, residuals) -> str:
    """Why a trim failed, with its residuals [-] where the solver stopped."""
    if not residuals:
        return message
    return f"{message}; residuals where the solver stopped: [{', '.join(f'{r:.3g}' for r in residuals)}]"


def trim(rotor: Rotor, properties: FlapProperties, speeds, air_density: float, *, weight: float, tip_speed: float,
         method: str = "closed_form", trim: str = "free_flight", induced_power_factor: float = 1.0,
         flat_plate_area: float = 0.0, hub_height: float = 0.0, cg_forward: float = 0.0, cg_lateral: float = 0.0,
         tail_rotor_arm: float | None = None, tail_rotor_height: float = 0.0, tail_rotor_power_fraction: float = 0.0,
         transmission_efficiency: float = 1.0, climb_rate: float | None = None,
         flight_path_angle: float | None = None, shaft_angle: float = 0.0, target: str = "zero_flapping",
         inflow_model: str = "uniform", numerical_options: dict | None = None,
         speed_of_sound: float | None = None, on_failure: str = "raise") -> ForwardAnalysis:
    """Trim per airspeed (notes ch. 4; ``docs/physics/trim.md``): free-flight propulsive trim
    (:func:`trim_solver.trim`, a sweep by continuation with :func:`trim_solver.trim_sweep`) or wind-tunnel trim at
    a prescribed shaft angle with μ = V cos α/ΩR and the target C_T = C_W = W/(ρA(ΩR)²)
    (:func:`trim_solver.trim_wind_tunnel`), by the closed forms or the numerical model.

    Parameters
    ----------
    rotor : Rotor
        Main rotor (geometry and airfoil).
    properties : FlapProperties
        γ, ν_β, K_P (:func:`flap_properties`).
    speeds : array_like
        Airspeeds V [m/s], in the order of continuation.
    air_density : float
        ρ [kg/m^3].
    weight : float
        W [N].
    tip_speed : float
        ΩR [m/s].
    method : {"closed_form", "numerical"}
        Rotor model.
    trim : {"free_flight", "wind_tunnel"}
        Which trim.
    induced_power_factor : float
        κ [-].
    flat_plate_area : float
        f [m^2].
    hub_height, cg_forward, cg_lateral : float
        Hub above the c.g., c.g. forward of and toward ψ = 90° from the shaft [m] (per R inside).
    tail_rotor_arm, tail_rotor_height : float, optional
        Tail rotor ℓ aft of the shaft and its hub above the c.g. [m]; no tail rotor without the arm.
    tail_rotor_power_fraction : float
        k_TR [-].
    transmission_efficiency : float
        η_m [-].
    climb_rate, flight_path_angle : float, optional
        V_c [m/s] or γ_fp [rad] of a free-flight trim (level without either).
    shaft_angle : float
        α of a wind-tunnel trim [rad].
    target : {"zero_flapping", "zero_hub_moments"}
        Wind-tunnel target.
    inflow_model : str
        Linear inflow model of the numerical model, a key of ``linear.LINEAR_INFLOW_MODELS``.
    numerical_options : dict, optional
        Keyword options of :func:`bet.forward_rotor` (:data:`NUMERICAL_DEFAULTS` where not given).
    speed_of_sound : float, optional
        c [m/s].
    on_failure : {"raise", "flag"}
        A speed that does not trim raises (``TrimNotConvergedError``; a single speed), or is listed in
        ``failures`` (a sweep).

    Returns
    -------
    ForwardAnalysis
        ``result`` the trimmed speeds' rows, ``flags`` their flags in order, ``failures`` the speeds that did not
        trim.
    """
    blade = closed_form_blade(rotor, properties) if method == "closed_form" else trim_start_blade(rotor, properties)
    stall = stall_angle(rotor)
    options = {"rotor_model": method, "stall_angle": stall}
    if method == "numerical":
        options["model_options"] = {**numerical_model_options(numerical_options, inflow_model), "rotor": rotor,
                                    "tip_mach": tip_mach(tip_speed, speed_of_sound)}
    speeds = np.asarray(speeds, dtype=float)
    flag = on_failure == "flag"
    if trim == "wind_tunnel":
        rows, failed = _wind_tunnel(blade, rotor, speeds, air_density, weight, tip_speed, shaft_angle, flag,
                                    tail_rotor_power_fraction, transmission_efficiency,
                                    {**options, "target": target, "induced_power_factor": induced_power_factor})
    else:
        radius = rotor.radius
        tail = None if tail_rotor_arm is None else trim_solver.TailRotor(tail_rotor_arm / radius,
                                                                         tail_rotor_height / radius)
        helicopter = trim_solver.TrimHelicopter(
            blade=blade, weight=weight, radius=radius, tip_speed=tip_speed, flat_plate_area=flat_plate_area,
            induced_power_factor=induced_power_factor, hub_height=hub_height / radius,
            cg_forward=cg_forward / radius, cg_lateral=cg_lateral / radius, tail_rotor=tail,
            tail_rotor_power_fraction=tail_rotor_power_fraction, transmission_efficiency=transmission_efficiency,
        )
        options["speed_of_sound"] = speed_of_sound
        if climb_rate is not None:
            options["climb_rate"] = climb_rate
        elif flight_path_angle is not None:
            options["flight_path_angle"] = flight_path_angle
        rows, failed = _free_flight(helicopter, speeds, air_density, flag, options)
    notes = trim_notes(trim, target, tail_rotor_arm is not None, induced_power_factor, flat_plate_area, inflow_model,
                       rotor_model_notes(method, numerical_options, stall))
    return ForwardAnalysis(tuple(rows), notes, tuple(code for row in rows for code in row["flags"]),
                           table_warnings(method, rotor.airfoil, speed_of_sound), failures=tuple(failed))


def _free_flight(helicopter: trim_solver.TrimHelicopter, speeds: np.ndarray, air_density: float, flag: bool,
                 options: dict):
    """Free-flight rows of the speeds, and the speeds that did not trim (a sweep keeps the order: points and
    failures interleave)."""
    if not flag:
        return [_free_flight_row(trim_solver.trim(helicopter, float(speeds[0]), air_density, **options))], []
    found = trim_solver.trim_sweep(helicopter, speeds, air_density, **options)
    points, failures = list(found.points), list(found.failures)
    rows, failed = [], []
    for index, speed in enumerate(speeds.tolist()):
        if failures and failures[0].speed == speed and not (points and points[0].speed == speed):
            failure = failures.pop(0)
            failed.append((index, trim_failure_reason(failure.message, failure.residuals)))
        else:
            rows.append(_free_flight_row(points.pop(0)))
    return rows, failed


def _free_flight_row(result: trim_solver.TrimResult) -> dict:
    return {**{name: getattr(result, name) for name in TRIM_STATE_FIELDS}, "residuals": list(result.residuals),
            "iterations": result.iterations, "converged": result.converged, "flags": list(result.warnings)}


def _wind_tunnel(blade, rotor, speeds, air_density, weight, tip_speed, alpha, flag, power_fraction, efficiency,
                 options):
    """Wind-tunnel rows of the speeds at the shaft angle α [rad], and the speeds that did not trim."""
    force_scale = air_density * math.pi * rotor.radius**2 * tip_speed**2  # ρA(ΩR)²
    rows, failed = [], []
    for index, speed in enumerate(speeds.tolist()):
        mu = speed * math.cos(alpha) / tip_speed  # μ = V cos α/ΩR
        args = (blade, mu, alpha, weight / force_scale)  # C_T target C_W
        try:
            found = trim_solver.trim_wind_tunnel(*args, **options)
        except (trim_solver.TrimNotConvergedError, OutsideValidityError) as error:
            if not flag:
                raise
            failed.append((index, trim_failure_reason(error.message, getattr(error, "residuals", ()))))
            continue
        rows.append(_wind_tunnel_row(found, speed, alpha, mu, force_scale * tip_speed, power_fraction, efficiency))
    return rows, failed


def _wind_tunnel_row(result: trim_solver.WindTunnelTrimResult, speed, alpha, mu, power_scale, power_fraction,
                     efficiency) -> dict:
    rotor = result.rotor
    power = float(rotor.cq) * power_scale  # P_MR = C_Qρ A(ΩR)³
    state = {name: float(getattr(rotor, name)) for name in ("beta_0", "beta_1c", "beta_1s", "ct", "ch", "cy")}
    return {
        **dict.fromkeys(FREE_FLIGHT_ONLY), **state, "speed": speed, "shaft_angle": alpha, "advance_ratio": mu,
        "tip_path_plane_angle": alpha + state["beta_1c"], "main_rotor_power": power,  # α_TPP = α + β₁c
        "required_power": (1.0 + power_fraction) * power / efficiency,  # P_req = (1 + k_TR)P_MR/η_m
        **{name: getattr(result, name) for name in ("collective", "collective_root", "theta_1c", "theta_1s",
                                                    "inflow_ratio", "iterations", "converged")},
        "residuals": list(result.residuals), "flags": list(result.warnings),
    }


def trim_notes(trim: str, target: str, tail_rotor: bool, kappa: float, flat_plate_area: float, inflow_model: str,
               rotor_notes: dict[str, str]) -> dict[str, str]:
    """The notes naming the trim, the rotor model (``rotor_notes``, :func:`rotor_model_notes`), the inflow
    (κ [-]) and the airframe (f [m^2])."""
    if trim == "wind_tunnel":
        goal = "β₁c = β₁s = 0" if target == "zero_flapping" else "C_Mx = C_My = 0"
        trim_note = (f"wind-tunnel trim (notes ch. 4): at the prescribed shaft angle and μ = V cos α/ΩR, the controls "
                     f"and λ giving C_T = W/(ρA(ΩR)²) with {goal}")
    else:
        tail = ", the side force (tail rotor)" if tail_rotor else ""
        trim_note = ("propulsive trim (notes §4.1): forces along and normal to the flight path, pitching and rolling "
                     f"moments about the c.g., the momentum inflow{tail}; speeds by continuation in the given order")
    return {
        "trim": f"{trim_note}; scipy.optimize.root (hybr), accepted at ‖R‖∞ < {trim_solver.TRIM_TOLERANCE:g}",
        **rotor_notes,
        "inflow": f"Glauert's momentum inflow on the disk (tip-path plane), λ_i = κC_T/(2√(μ² + (λ_c + λ_i/κ)²)), "
        f"κ = {kappa:g}; distribution: {linear.LINEAR_INFLOW_MODELS[inflow_model].reference}",
        "airframe": f"fuselage drag ½ρV²f along the flight path (f = {flat_plate_area:g} m²), no fuselage lift "
        "or moments; tail-rotor thrust T_TR = Q/ℓ toward ψ = 90°, its power k_TR P_MR; P_req = (1 + k_TR)P_MR/η_m",
    }


# --- momentum inflow and the energy method (notes §2.8–2.9, §2.13–2.14) -------------------------------------------

#: The energy method's rule for hover (V = 0), checked per point before any work.
AXIAL_DESCENT = "axial descent (V = 0, V_c < 0) is outside the energy method; use the descent models"

_MOMENTUM_NOTES = {
    "inflow": "Glauert's momentum inflow (notes §2.8–2.9): λ′ = λ_c + C_T/(2√(μ² + λ′²)), "
    "λ_i = κ(λ′ − λ_c); Newton's method where the root is unique, else every real root of "
    "(λ′ − λ_c)²(λ′² + μ²) = C_T²/4",
    "distribution": "λ(x, ψ) = λ_c + λ_i(1 + k_x x cos ψ + k_y x sin ψ), ψ = 0 downwind",
}


def momentum_inflow(thrust_coefficient, advance_ratio, disk_angle, induced_power_factor: float = 1.0,
                    inflow_model: str = "uniform") -> ForwardAnalysis:
    """Glauert's momentum inflow and a linear model's inflow gradients (notes §2.8–2.9;
    ``docs/physics/forward-performance.md``): :func:`glauert_inflow` and :func:`linear.linear_inflow_gradients` at
    its λ, with the climb inflow λ_c = μ tan α.

    Parameters
    ----------
    thrust_coefficient : array_like
        C_T [-], > 0.
    advance_ratio : array_like
        μ [-], ≥ 0.
    disk_angle : array_like
        α of the disk from the flight path, positive nose-down [rad].
    induced_power_factor : float
        κ [-].
    inflow_model : str
        A key of ``linear.LINEAR_INFLOW_MODELS``.

    Returns
    -------
    ForwardAnalysis
        ``result`` the :class:`~rotor_engine.inflow.glauert.GlauertInflow`; ``quantities`` the ``gradients``
        (k_x, k_y) and ``climb_inflow_ratio`` λ_c [-]; ``flags`` both models' codes.
    """
    found = glauert_inflow(thrust_coefficient, advance_ratio, disk_angle, induced_power_factor)
    gradients = linear.linear_inflow_gradients(inflow_model, advance_ratio, found.inflow_ratio)
    notes = {"inflow": _MOMENTUM_NOTES["inflow"],
             "inflow_gradients": linear.LINEAR_INFLOW_MODELS[inflow_model].reference,
             "distribution": _MOMENTUM_NOTES["distribution"]}
    climb = advance_ratio * np.tan(disk_angle)  # λ_c = μ tan α
    return ForwardAnalysis(found, notes, tuple(found.warnings) + tuple(gradients.warnings), (), found.converged,
                           found.iterations, {"gradients": gradients, "climb_inflow_ratio": climb})


def energy_method_checks(speed, climb_rate) -> list[PointFailure]:
    """The energy method's one rule on the operating points (``docs/physics/forward-performance.md``): no axial
    descent, V = 0 [m/s] with V_c < 0 [m/s]."""
    speed, climb_rate = np.broadcast_arrays(np.asarray(speed, dtype=float), np.asarray(climb_rate, dtype=float))
    return [PointFailure("climb_rate", (speed == 0.0) & (climb_rate < 0.0), AXIAL_DESCENT)]


def profile_drag_note(rotor: Rotor, profile_drag_coefficient: float) -> str:
    """How the energy method's C_d0 [-] was found from the rotor's airfoil (notes §2.2)."""
    airfoil = rotor.airfoil
    if isinstance(airfoil, LinearAirfoil) and airfoil.drag_coefficients[1:] == (0.0, 0.0):
        return f"C_d0 = {profile_drag_coefficient:.6g}, the airfoil's constant drag coefficient"
    return (
        f"C_d0 = {profile_drag_coefficient:.6g}: the airfoil's drag at 0.75R and the mean angle of attack of hover "
        "at sea level, α₀ + 6C_T/(σa) with C_T = W/(ρ₀A(ΩR)²), ρ₀ = 1.225 kg/m³ (notes §2.2); constant with speed"
    )


def power_notes(helicopter: energy.Helicopter, profile_drag: str) -> dict[str, str]:
    """The notes naming the energy method's power terms (notes §2.13); ``profile_drag`` as
    :func:`profile_drag_note`."""
    return {
        "power": "energy method (notes §2.13): P_req = (1 + k_TR)P_MR/η_m, P_MR = induced + profile + parasite + "
        "climb power, T = W",
        "induced_power": "κWv_i, v_i from Glauert's momentum inflow with the disk level (λ_c = 0): v_i⁴ + V²v_i² = "
        "v_h⁴; in a hover climb axial momentum, v = −V_c/2 + √(V_c²/4 + v_h²)",
        "profile_power": f"(σC_d0/8)ρA(ΩR)³F_0(μ), {helicopter.profile_model}: F_0 = {helicopter.profile.description}",
        "profile_drag": profile_drag,
        "parasite_power": "½ρfV³, f the equivalent flat-plate area",
        "climb_power": "WV_c",
    }


def power_required(helicopter: energy.Helicopter, speed, air_density: float, climb_rate=0.0, *,
                   speed_of_sound: float | None = None, profile_drag: str = "") -> ForwardAnalysis:
    """Power required by the energy method (notes §2.13; ``docs/physics/forward-performance.md``):
    :func:`energy.power_required` at the speeds V [m/s] and climb rates V_c [m/s], ρ [kg/m^3], c [m/s]."""
    result = energy.power_required(helicopter, speed, air_density, climb_rate, speed_of_sound=speed_of_sound)
    return ForwardAnalysis(result, power_notes(helicopter, profile_drag), tuple(result.warnings))


def performance(helicopter: energy.Helicopter, altitude: float = 0.0, temperature_offset: float = 0.0, *,
                profile_drag: str = "", atmosphere_note: str = "") -> ForwardAnalysis:
    """Hover power, best speeds, maximum speed and climb, ceilings by the energy method (notes §2.13–2.14;
    ``docs/physics/forward-performance.md``): :func:`energy.performance` at the ISA altitude [m] and temperature
    offset [K]."""
    result = energy.performance(helicopter, altitude, temperature_offset)
    notes = {
        **power_notes(helicopter, profile_drag),
        "speeds": "level flight: best endurance where P_req is least, best range where P_req/V is least "
        "(V dP/dV = P), maximum speed the largest V with P_req = P_a (μ ∈ [0, 1] scanned, then Chandrupatla's root "
        "finder on the analytic dP/dV)",
        "atmosphere": atmosphere_note,
    }
    if helicopter.available_power_sea_level is not None:
        notes["climb"] = "ROC = (P_a η_m/(1 + k_TR) − P_MR,level(V))/W, largest at the best-endurance speed"
        notes["ceilings"] = (
            "P_a = P_a,SL(ρ/ρ₀)^n, ρ₀ = 1.225 kg/m³; hover (OGE): P_req(0) = P_a; absolute: best ROC = 0; service: "
            "best ROC = 0.508 m/s; Brent's method on [0, 20 km] of the ICAO standard atmosphere (geometric altitude) "
            f"with ΔT = {temperature_offset:g} K"
        )
    return ForwardAnalysis(result, notes, tuple(result.warnings))
