"""A rotor in forward flight at given controls: loads, flapping, reference planes and stall indicators by the closed
forms or the numerical blade element model (notes §2.10–2.12, §2.15)."""

from __future__ import annotations

import math

import numpy as np
from fastapi import Query, Request

from rotor_engine.dynamics.flap import FlapProperties
from rotor_engine.errors import RotorEngineError
from rotor_engine.forward import analysis, bet, closed_form
from rotor_engine.rotor import Rotor

from .. import convert, cost, sweeps
from ..adapter import UNIT_SCALES
from ..config import settings_of
from ..errors import ProblemError
from ..execution import answer
from ..http.routing import topic_router
from ..rotor_cache import RotorCache
from ..schemas.common import RotorSpec
from ..schemas.forward_rotor import ForwardRotorRequest, ForwardRotorResponse, PlaneOut, RotorMaps, RotorPlanes
from ..units import UNITS_QUERY_DESCRIPTION, UnitSystem, output_of
from .forward import WARNING_TEXTS as FORWARD_WARNING_TEXTS

UNITS = Query("si", description=UNITS_QUERY_DESCRIPTION)
router = topic_router("forward flight", "/v1/forward")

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
_DEG = convert.DEGREES
_RAD = math.pi / 180.0


def warnings(codes) -> list[str]:
    """Engine flags → the answer's warnings, once each, in order."""
    return [f"{code}: {WARNING_TEXTS[code]}" if code in WARNING_TEXTS else code for code in dict.fromkeys(codes)]


# --- rotor blocks ---------------------------------------------------------------------------------------------------


def flap_values(spec: RotorSpec, rotor: Rotor, air_density: float, path: str = "rotor") -> FlapProperties:
    """γ, ν_β and K_P of a rotor block by the engine (:func:`analysis.flap_properties`); an error names the block's
    field."""
    omega = convert.omega(spec) if spec.omega is not None or spec.tip_speed is not None else None
    try:
        return analysis.flap_properties(rotor, air_density, omega, **spec.flap_inputs())
    except RotorEngineError as error:
        raise ProblemError.invalid_field(f"{path}.{error.parameter}", error.message) from None


def closed_form_problem(error: analysis.ClosedFormRotorError, path: str = "rotor") -> ProblemError:
    """The 422 of a rotor the closed forms cannot represent, naming the block's field."""
    return ProblemError.invalid_field(f"{path}.{error.parameter}", error.message)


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
    properties = flap_values(body.rotor, rotor, air.density)
    operating = _operating_state(body, points)
    given = "advance_ratio" if body.speed is None else "speed"
    checks = analysis.forward_rotor_checks(body.method, tip_speed, advance_ratio=operating["advance_ratio"],
                                           speed=operating["speed"], shaft_angle=operating["shaft_angle"])
    screen = sweeps.screen(points, sweep, sweeps.engine_checks(checks, {given: operating[given]}))
    state = {name: None if value is None else (value[screen.valid] if sweep else float(value[0]))
             for name, value in operating.items()}
    try:
        found = analysis.forward_rotor(
            rotor, properties, tip_speed, air.density, **state, method=body.method,
            control_plane=body.control_plane, induced_power_factor=body.induced_power_factor,
            inflow_model=body.inflow_model, numerical_options=body.numerical_options(),
            speed_of_sound=air.speed_of_sound, maps=body.include_maps)
    except analysis.ClosedFormRotorError as error:
        raise closed_form_problem(error) from None
    if found.result is not None:
        computed = {
            **_rotor_fields(screen, found.result, found.quantities),
            "maps": _maps(screen, found.result.maps) if body.include_maps else None,
            "converged": screen.labels(found.converged),
            "iterations": found.iterations,
            "flags": list(found.result.warnings),
            "warnings": warnings(found.flags) + list(found.warnings),
        }
    else:  # no valid point: nothing computed
        computed = _null_fields(screen)
    return convert.finish(
        ForwardRotorResponse(
            **screen.answer(),
            **computed,
            models=found.notes,
            atmosphere=convert.atmosphere_out(air),
            lock_number=properties.lock_number,
            flap_frequency=properties.flap_frequency,
            solidity=rotor.solidity,
            tip_speed=tip_speed,
        ),
        units,
    )


_OPERATING = ("advance_ratio", "speed", "shaft_angle", "inflow_ratio", "collective", "theta_1c", "theta_1s")


def _operating_state(body: ForwardRotorRequest, points: int) -> dict[str, np.ndarray | None]:
    """The operating variables given, broadcast over the points, angles in radians (None where not given)."""
    def spread(value, scale=1.0):
        return None if value is None else np.broadcast_to(np.asarray(value, dtype=float) * scale, (points,))

    return {
        "advance_ratio": spread(body.advance_ratio),
        "speed": spread(body.speed),
        "shaft_angle": spread(body.shaft_angle, _RAD),
        "inflow_ratio": spread(body.inflow_ratio),
        "collective": spread(body.collective, _RAD),
        "theta_1c": spread(body.theta_1c, _RAD),
        "theta_1s": spread(body.theta_1s, _RAD),
    }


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


def _rotor_fields(screen: sweeps.Screen, result, scales: dict[str, float]) -> dict:
    planes = {name: PlaneOut(**screen.fields(getattr(result.planes, name), field_map(PlaneOut, PlaneOut.model_fields)))
              for name in RotorPlanes.model_fields}
    mach = result.advancing_tip_mach
    return {
        **screen.fields(result, field_map(ForwardRotorResponse, _TOP_FIELDS)),
        "shaft_angle": screen.values(result.planes.hub.angle, _DEG, "shaft_angle"),
        "planes": RotorPlanes(**planes),
        "flap_harmonics": _flap_harmonics(screen, getattr(result, "flap_harmonics", None)),
        "thrust": screen.values(result.ct, scales["force"], "thrust"),
        "h_force": screen.values(result.ch, scales["force"], "h_force"),
        "side_force": screen.values(result.cy, scales["force"], "side_force"),
        "torque": screen.values(result.cq, scales["torque"], "torque"),
        "power": screen.values(result.cq, scales["power"], "power"),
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
