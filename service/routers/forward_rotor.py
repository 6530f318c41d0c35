"""A rotor in forward flight at given controls: loads, flapping, reference planes and stall indicators by the closed
forms or the numerical blade element model (notes §2.10–2.12, §2.15)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.optimize
from fastapi import Query, Request

from rotor_engine.airfoils import mach_warning
from rotor_engine.dynamics import flap
from rotor_engine.errors import ConvergenceError, OutsideValidityError, RotorEngineError
from rotor_engine.forward import bet, closed_form, trim
from rotor_engine.forward.closed_form import BladeProperties, closed_form_rotor
from rotor_engine.inflow import linear
from rotor_engine.inflow.glauert import glauert_inflow
from rotor_engine.rotor import Rotor

from .. import convert, cost, sweeps
from ..adapter import UNIT_SCALES
from ..config import settings_of
from ..errors import ProblemError
from ..execution import answer
from ..http.routing import topic_router
from ..rotor_cache import RotorCache
from ..schemas.common import RotorSpec
from ..schemas.forward_rotor import (
    ForwardRotorRequest,
    ForwardRotorResponse,
    PlaneOut,
    RotorMaps,
    RotorModelOptions,
    RotorPlanes,
)
from ..units import UNITS_QUERY_DESCRIPTION, UnitSystem, output_of
from .forward import WARNING_TEXTS as FORWARD_WARNING_TEXTS

UNITS = Query("si", description=UNITS_QUERY_DESCRIPTION)
router = topic_router("forward flight", "/v1/forward")

#: Conventions every forward-flight rotor answer states (``docs/physics/forward-rotor.md``, "Conventions").
CONVENTIONS = (
    "hub-plane values unless a plane is named; ψ = 0 downwind (over the tail), 90° advancing; plane angles from the "
    "flight path, positive nose-down (plane tilted forward); λ positive down; β₁c > 0 blade up over the tail, "
    "β₁s > 0 up at ψ = 90°; H positive aft, Y toward ψ = 90°; C_My nose-up, C_Mx ψ = 90° side down; planes "
    "converted by the small-angle tilts of notes §2.15"
)
#: What each engine flag means, for the answers' warnings (each warning is led by its code).
WARNING_TEXTS = {
    **FORWARD_WARNING_TEXTS,
    closed_form.REVERSED_FLOW: "advance ratio above 0.3 with the plain loads: the reversed-flow region (μ²/4 of the "
    "disk) is no longer negligible; the numerical model with reversed_flow models it",
    closed_form.BLADE_STALL: "the largest section angle of attack exceeds the stall angle: the linear-lift loads "
    "are not reliable there",
    closed_form.HIGH_LOADING: "blade loading C_T/σ above 0.12: near retreating-blade stall",
    closed_form.COMPRESSIBILITY: "advancing-tip Mach number (1 + μ)ΩR/c above 0.9: compressibility is not modelled",
    closed_form.LARGE_ANGLES: "collective, cyclic or flapping beyond ±15° (or a plane angle beyond ±25°): outside "
    "small-angle theory",
    bet.AIRFOIL_TABLE_RANGE: "section coefficients were held at the airfoil table's edge at some cells",
}
#: Largest advance ratio of each rotor model (beyond it a point is outside validity).
MAX_ADVANCE_RATIO = {"closed_form": closed_form.MAX_ADVANCE_RATIO, "numerical": bet.MAX_ADVANCE_RATIO}
#: Momentum inflow of the closed forms: secant iteration on the hub-plane λ (tolerance, iteration limit).
INFLOW_TOLERANCE = 1e-14
INFLOW_ITERATIONS = 50
#: Least thrust coefficient of the momentum start [-].
START_THRUST = 1e-4
_DEG = convert.DEGREES


def warnings(codes) -> list[str]:
    """Engine flags → the answer's warnings, once each, in order."""
    return [f"{code}: {WARNING_TEXTS[code]}" if code in WARNING_TEXTS else code for code in dict.fromkeys(codes)]


# --- rotor blocks ---------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class FlapValues:
    """A rotor block's flap properties for the engine: γ [-], ν_β [/rev], K_P = tan δ₃ [-]."""

    lock_number: float
    flap_frequency: float
    pitch_flap_coupling: float


def flap_values(spec: RotorSpec, rotor: Rotor, air_density: float, path: str = "rotor") -> FlapValues:
    """γ, ν_β and K_P = tan δ₃ of a rotor block by the engine's resolver :func:`flap.flap_properties`, the one the
    hover flap analysis uses (notes §3.1–3.5; ``docs/physics/flap-dynamics.md`` (F1)–(F3)): γ given, or
    ρac̄R⁴/I_b with I_b given or mR³(1 − e)³/3 of a uniform blade; ν_β given, or from the hinge offset and the
    spring, or 1. The reference chord is the thrust-weighted c̄ = σπR/b, the one the numerical model normalises
    its flap moment by (``docs/physics/forward-bet.md``); c(0.75R) for a linear taper."""
    omega = convert.omega(spec) if spec.omega is not None or spec.tip_speed is not None else None
    try:
        properties = flap.flap_properties(**spec.flap_inputs(), rotor=rotor, air_density=air_density, omega=omega,
                                          chord=rotor.solidity * math.pi * rotor.radius / rotor.blade_count)
    except RotorEngineError as error:
        raise ProblemError.invalid_field(f"{path}.{error.parameter}", error.message) from None
    return FlapValues(properties.lock_number, properties.flap_frequency, properties.pitch_flap_ratio)


def closed_form_blade(rotor: Rotor, values: FlapValues, path: str = "rotor") -> BladeProperties:
    """The closed forms' blade of a rotor; a rotor they cannot represent is a 422 naming the block's field."""
    try:
        return BladeProperties.from_rotor(rotor, values.lock_number, values.flap_frequency,
                                          values.pitch_flap_coupling)
    except RotorEngineError as error:
        where, reason = error.parameter, error.message
        if where == "drag_coefficient":
            where, reason = "airfoil.drag_coefficients", "closed forms need a constant C_d0: (δ0, 0, 0)"
        raise ProblemError.invalid_field(f"{path}.{where}", f"{reason} (method closed_form; method numerical takes "
                                         "any rotor)") from None


def stall_angle(rotor: Rotor) -> float:
    """α_stall of the blade_stall flag [rad]: the airfoil's, else 12°."""
    return getattr(rotor.airfoil, "stall_angle", None) or closed_form.DEFAULT_STALL_ANGLE


def table_warnings(method: str, airfoil, air) -> list[str]:
    """The warning for a Mach-dependent airfoil that the numerical model reads without a speed of sound (the closed
    forms take the linear model's constants only)."""
    warning = mach_warning(airfoil, air.speed_of_sound) if method == "numerical" else None
    return [] if warning is None else [warning]


def tip_mach(tip_speed: float, air) -> float | None:
    """ΩR/c, when the air gives a speed of sound."""
    return None if air.speed_of_sound is None else tip_speed / air.speed_of_sound


def model_notes(options: RotorModelOptions, stall: float) -> dict[str, str]:
    """The answer's rotor-model entries."""
    if options.method == "closed_form":
        rotor = ("closed forms of notes §2.12 (C_T, C_H, C_Y, C_Q in the tip-path plane, turned to the hub plane): "
                 "small angles, linear lift, constant C_d0, uniform inflow, plain loads through the reversed-flow "
                 "region, no root cut-out or tip loss")
        flapping = ("harmonic balance of the rigid, centrally hinged blade with a root spring (ν_β) and pitch–flap "
                    "coupling (notes §2.12.1): β₀, β₁c, β₁s")
    else:
        numerical = options.numerical_options()
        rotor = (f"numerical blade element model (notes §2.12): {numerical['azimuth_points']} azimuths (trapezoid) "
                 f"× {numerical['radial_points']} Gauss stations split at the reversed-flow boundary; airfoil "
                 f"model at each cell; {numerical['drag']} drag; reversed-flow loads "
                 f"{'on' if numerical['reversed_flow'] else 'off (plain loads)'}")
        flapping = (f"periodic solution of the rigid flap equation with root spring and pitch–flap coupling by "
                    f"Fourier–Galerkin with {numerical['harmonics']} harmonic(s), with the inflow by Newton's method")
    return {"rotor": rotor, "flapping": flapping, "conventions": CONVENTIONS,
            "stall": f"blade_stall when the largest section angle exceeds α_stall = {math.degrees(stall):g}°"}


# --- POST /v1/forward/rotor ----------------------------------------------------------------------------------------


@router.post("/rotor", response_model=ForwardRotorResponse, summary="A rotor in forward flight: loads and flapping")
async def forward_rotor(body: ForwardRotorRequest, request: Request, units: UnitSystem = UNITS) -> ForwardRotorResponse:
    """Rotor forces, torque, flapping, hub moments, reference planes and stall indicators at given controls, with
    prescribed or momentum inflow, by the closed forms or the numerical blade element model (notes §2.10–2.12,
    §2.15)."""
    points, sweep = convert.check_sweep(settings_of(request).max_sweep_points,
                                        **{name: getattr(body, name) for name in _OPERATING})
    estimate = cost.forward_rotor(settings_of(request), body, points, ForwardRotorResponse)
    return await answer(request, estimate, _forward_rotor, body, points, sweep, units)


def _forward_rotor(body: ForwardRotorRequest, points: int, sweep: bool, units: UnitSystem, rotors: RotorCache
                   ) -> ForwardRotorResponse:
    air = convert.air_state(body.atmosphere)
    rotor = convert.rotor(body.rotor, body.airfoils, rotors)
    tip_speed = convert.omega(body.rotor) * rotor.radius
    values = flap_values(body.rotor, rotor, air.density)
    state = _operating_state(body, points, tip_speed)
    screen = sweeps.screen(points, sweep, [_advance_ratio_check(body, state)])
    state = {name: (value[screen.valid] if sweep else float(value[0])) for name, value in state.items()}
    if screen.count:
        found = _solve(body, rotor, values, state, tip_mach(tip_speed, air))
        dynamic = air.density * math.pi * rotor.radius**2 * tip_speed**2  # ρA(ΩR)²
        computed = {
            **_rotor_fields(screen, found.result, dynamic, rotor.radius, tip_speed),
            "maps": _maps(screen, found.result.maps) if body.include_maps else None,
            "converged": screen.labels(found.converged),
            "iterations": found.iterations,
            "flags": list(found.result.warnings),
            "warnings": warnings(found.result.warnings + found.inflow_warnings)
            + table_warnings(body.method, rotor.airfoil, air),
        }
    else:  # no valid point: nothing to compute
        computed = _null_fields(screen)
    return convert.finish(
        ForwardRotorResponse(
            **screen.answer(),
            **computed,
            models={**model_notes(body, stall_angle(rotor)), "inflow": _inflow_note(body)},
            atmosphere=convert.atmosphere_out(air),
            lock_number=values.lock_number,
            flap_frequency=values.flap_frequency,
            solidity=rotor.solidity,
            tip_speed=tip_speed,
        ),
        units,
    )


_OPERATING = ("advance_ratio", "speed", "shaft_angle", "inflow_ratio", "collective", "theta_1c", "theta_1s")


def _operating_state(body: ForwardRotorRequest, points: int, tip_speed: float) -> dict[str, np.ndarray]:
    """The operating variables at every point, in radians, with μ (from the speed: μ = V cos α/ΩR)."""
    def spread(value, scale=1.0):
        return np.broadcast_to(np.asarray(value, dtype=float) * scale, (points,))

    angle = spread(0.0 if body.shaft_angle is None else body.shaft_angle, math.pi / 180.0)
    mu = spread(body.advance_ratio) if body.speed is None else spread(body.speed) * np.cos(angle) / tip_speed
    return {
        "mu": mu,
        "angle": angle,
        "inflow": spread(np.nan if body.inflow_ratio is None else body.inflow_ratio),
        "collective": spread(body.collective, math.pi / 180.0),
        "theta_1c": spread(body.theta_1c, math.pi / 180.0),
        "theta_1s": spread(body.theta_1s, math.pi / 180.0),
    }


def _advance_ratio_check(body: ForwardRotorRequest, state: dict) -> sweeps.Check:
    limit = MAX_ADVANCE_RATIO[body.method]
    field = "advance_ratio" if body.speed is None else "speed"
    given = body.advance_ratio if body.speed is None else body.speed
    reason = f"mu_out_of_range: the {body.method} model holds up to μ = {limit}"
    return sweeps.Check(field, np.asarray(given, dtype=float), state["mu"] > limit, reason)


@dataclass(frozen=True)
class _Found:
    result: object  # ClosedFormResult or ForwardRotorResult
    converged: object
    iterations: int
    inflow_warnings: tuple[str, ...]


def _solve(body: ForwardRotorRequest, rotor: Rotor, values: FlapValues, state: dict, mach: float | None) -> _Found:
    """The rotor model at the valid points."""
    momentum = body.inflow_ratio is None
    angle = state["angle"] if body.shaft_angle is not None else None
    if body.method == "numerical":
        result = bet.forward_rotor(
            rotor, state["mu"], state["collective"], state["theta_1c"], state["theta_1s"],
            lock_number=values.lock_number, flap_frequency=values.flap_frequency,
            pitch_flap_coupling=values.pitch_flap_coupling, inflow_ratio=None if momentum else state["inflow"],
            shaft_angle=angle, induced_power_factor=body.induced_power_factor, inflow_plane=body.control_plane,
            tip_mach=mach, maps=body.include_maps, **body.numerical_options(),
        )
        return _Found(result, result.converged, result.iterations, ())
    blade = closed_form_blade(rotor, values)
    return closed_form_state(blade, state, angle=angle, plane=body.control_plane, momentum=momentum,
                             kappa=body.induced_power_factor, mach=mach, stall=stall_angle(rotor))


def closed_form_state(blade: BladeProperties, state: dict, *, angle, plane: str, momentum: bool, kappa: float,
                      mach: float | None, stall: float) -> _Found:
    """The closed forms (``closed_form_rotor``) at the hub-plane inflow that meets the request.

    The closed forms take the hub-plane λ. A λ given in another plane P is λ_HP + μδ_c, δ_c the plane's forward
    tilt from the hub plane (§2.15: β₁c for the tip-path plane, −θ₁s for the no-feathering plane), which depends on
    the flapping and so on λ_HP. Momentum inflow is Glauert's equation on the disk as the trim writes it
    (``trim.inflow_residual``), with λ_i = λ_HP − λ_c,HP and λ_c,HP = μ tan α_P − μδ_c, as the numerical model
    does. Either condition is solved for λ_HP by the secant method (``scipy.optimize.newton``), all points in one
    vectorised iteration, from the hover-like momentum inflow of the thrust without induced inflow.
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
        return trim.inflow_residual(lam, lam - climb(delta_c), rotor.ct, mu, rotor.beta_1c, kappa)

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
    inflow_warnings = _momentum_warnings(rotor, mu, climb(delta_c), kappa) if momentum else ()
    shaft = 0.0 if angle is None else angle - delta_c  # α_HP = α_P − δ_c
    result = closed_form_rotor(blade, mu, lam, theta, t1c, t1s, shaft_angle=shaft, tip_mach=mach, stall_angle=stall)
    return _Found(result, converged, calls[0], inflow_warnings)


def _momentum_warnings(rotor, mu, climb_hub, kappa: float) -> tuple[str, ...]:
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


def _inflow_note(body: ForwardRotorRequest) -> str:
    plane = body.control_plane.replace("_", "-")
    if body.inflow_ratio is not None:
        given = f"prescribed mean λ in the {plane} plane"
    else:
        kappa = body.induced_power_factor
        given = (f"Glauert's momentum inflow on the computed thrust (notes §2.8) with κ = {kappa:g}, on the disk "
                 f"(tip-path plane), λ_c = μ tan α from the {plane}-plane angle")
    distribution = linear.LINEAR_INFLOW_MODELS[body.inflow_model].reference
    return f"{given}; distribution: {distribution}"


# --- the answer's per-point fields ---------------------------------------------------------------------------------

_TOP_FIELDS = ("advance_ratio", "collective", "collective_root", "ct", "cq", "cp", "ch", "cy", "inflow_ratio",
               "beta_0", "beta_1c", "beta_1s", "cmx", "cmy", "max_angle_of_attack",
               "max_angle_radius", "max_angle_azimuth", "reversed_flow_area")


def field_map(model_class, names) -> dict[str, tuple[str, float]]:
    """``{name: (engine attribute, scale)}`` of answer fields named as the engine's, scaled by their declared unit
    (radians → degrees)."""
    def scale(name):
        declared = output_of(model_class.model_fields[name])
        return UNIT_SCALES.get(declared.unit, 1.0) if declared else 1.0

    return {name: (name, scale(name)) for name in names}


def _rotor_fields(screen: sweeps.Screen, result, dynamic: float, radius: float, tip_speed: float) -> dict:
    planes = {name: PlaneOut(**screen.fields(getattr(result.planes, name), field_map(PlaneOut, PlaneOut.model_fields)))
              for name in RotorPlanes.model_fields}
    mach = result.advancing_tip_mach
    return {
        **screen.fields(result, field_map(ForwardRotorResponse, _TOP_FIELDS)),
        "shaft_angle": screen.values(result.planes.hub.angle, _DEG, "shaft_angle"),
        "planes": RotorPlanes(**planes),
        "flap_harmonics": _flap_harmonics(screen, getattr(result, "flap_harmonics", None)),
        "thrust": screen.values(result.ct, dynamic, "thrust"),
        "h_force": screen.values(result.ch, dynamic, "h_force"),
        "side_force": screen.values(result.cy, dynamic, "side_force"),
        "torque": screen.values(result.cq, dynamic * radius, "torque"),
        "power": screen.values(result.cq, dynamic * tip_speed, "power"),
        "advancing_tip_mach": None if mach is None else screen.values(mach, 1.0, "advancing_tip_mach"),
        "retreating_tip_angle_of_attack": _defined(screen, result.retreating_tip_angle_of_attack, _DEG),
    }


def _defined(screen: sweeps.Screen, values, scale: float):
    """Per-point values with null where the engine leaves them undefined (not finite)."""
    array = np.ravel(np.asarray(values, dtype=float) * scale)
    return screen.spread([value if math.isfinite(value) else None for value in array.tolist()])


def _null_fields(screen: sweeps.Screen) -> dict:
    """The computed fields of a sweep none of whose points is valid: null at every point."""
    nulls = screen.values(np.empty(0))
    plane = PlaneOut(**dict.fromkeys(PlaneOut.model_fields, nulls))
    others = ("shaft_angle", "thrust", "h_force", "side_force", "torque", "power", "retreating_tip_angle_of_attack")
    return {**dict.fromkeys(_TOP_FIELDS + others, nulls), "planes": RotorPlanes(hub=plane, tip_path=plane,
            no_feathering=plane), "flap_harmonics": None, "advancing_tip_mach": None, "maps": None,
            "converged": nulls, "iterations": 0, "flags": [], "warnings": []}


def _flap_harmonics(screen: sweeps.Screen, harmonics):
    """Every flap coefficient [deg] of a periodic solution (more than one harmonic), per point."""
    if harmonics is None or np.shape(harmonics)[-1] <= 3:
        return None
    return screen.spread((np.reshape(harmonics, (-1, np.shape(harmonics)[-1])) * _DEG).tolist())


def _maps(screen: sweeps.Screen, maps: bet.ForwardRotorMaps) -> RotorMaps | list | None:
    """The ψ × x maps of each valid point."""
    def rows(name, scale=1.0):
        value = getattr(maps, name)
        return None if value is None else (np.reshape(value, (-1,) + np.shape(value)[-2:]) * scale).tolist()

    azimuth = (maps.azimuth * _DEG).tolist()
    columns = {"radius": rows("radius"), "angle_of_attack": rows("angle_of_attack", _DEG), "mach": rows("mach"),
               "thrust_density": rows("thrust_density")}
    per_point = [RotorMaps(azimuth=azimuth, **{name: None if value is None else value[k]
                                                for name, value in columns.items()})
                 for k in range(len(columns["radius"]))]
    return screen.spread(per_point)
