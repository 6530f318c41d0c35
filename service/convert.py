"""The unit boundary: API specs (degrees, SI) → engine objects (radians, SI), engine arrays → JSON values."""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

from rotor_engine import atmosphere
from rotor_engine.airfoils import c81, xfoil
from rotor_engine.airfoils.models import LinearAirfoil, SectionedAirfoil, TableAirfoil
from rotor_engine.errors import RotorEngineError
from rotor_engine.rotor import Linear, Rotor, Tabulated, linear_twist, tapered_chord

from .errors import FieldProblem, ProblemError
from .rotor_cache import RotorCache, rotor_key
from .schemas.airfoils import C81Airfoil, RefAirfoil, SectionedAirfoilInput, XfoilAirfoil
from .schemas.common import AirfoilSpec, AtmosphereOut, AtmosphereSpec, RotorSpec, SpanTable
from .units import UnitSystem, express, units_map


def air_state(spec: AtmosphereSpec | None) -> atmosphere.AirState:
    """Air at the rotor; ISA sea level when absent."""
    if spec is None:
        return atmosphere.isa(0.0, 0.0)
    if spec.density is not None:
        return atmosphere.from_density(spec.density, spec.temperature, spec.speed_of_sound)
    if spec.pressure_altitude is not None:
        return atmosphere.pressure_altitude_state(spec.pressure_altitude, spec.outside_air_temperature)
    return atmosphere.isa(spec.altitude or 0.0, spec.temperature_offset or 0.0)


@lru_cache(maxsize=256)
def atmosphere_out(air: atmosphere.AirState) -> AtmosphereOut:
    """The answer's air block; immutable, so one serves every answer with the same air."""
    return AtmosphereOut(
        density=air.density,
        temperature=air.temperature,
        pressure=air.pressure,
        speed_of_sound=air.speed_of_sound,
        density_altitude=air.density_altitude,
    )


def airfoil(spec, airfoils: dict | None = None, path: str = "rotor.airfoil"):
    """Engine airfoil from any airfoil input; file problems become 422s naming the field, line and column. Each
    entry of the request's ``airfoils`` map is converted once, however many sections refer to it."""
    return _airfoil(spec, _NamedAirfoils(airfoils), path)


class _NamedAirfoils:
    """The request's ``airfoils`` map, each entry converted on its first reference and kept for the others."""

    def __init__(self, specs: dict | None):
        self.specs = specs or {}
        self.converted: dict[str, object] = {}

    def get(self, name: str, path: str):
        if name not in self.specs:
            raise ProblemError.invalid_field(f"{path}.ref", f"no airfoil named {name!r} in the request's airfoils")
        if name not in self.converted:  # an entry refers to no other: it is converted with an empty map
            self.converted[name] = _airfoil(self.specs[name], _NamedAirfoils(None), f"airfoils.{name}")
        return self.converted[name]


def _airfoil(spec, named: _NamedAirfoils, path: str):
    if isinstance(spec, AirfoilSpec):
        stall = None if spec.stall_angle is None else math.radians(spec.stall_angle)
        return LinearAirfoil(
            spec.lift_curve_slope,
            tuple(spec.drag_coefficients),
            stall,
            zero_lift_angle=math.radians(spec.zero_lift_angle),
            max_lift_coefficient=spec.max_lift_coefficient,
            prandtl_glauert=spec.prandtl_glauert,
        )
    if isinstance(spec, RefAirfoil):
        return named.get(spec.ref, path)
    if isinstance(spec, SectionedAirfoilInput):
        xs = [s.x for s in spec.sections]
        if any(b <= a for a, b in zip(xs, xs[1:], strict=False)):
            raise ProblemError.invalid_field(f"{path}.sections", "sections must be in strictly increasing x")
        return SectionedAirfoil(
            tuple(
                (s.x, _airfoil(s.airfoil, named, f"{path}.sections.{i}.airfoil")) for i, s in enumerate(spec.sections)
            )
        )
    return table_airfoil(spec, path)


def _join(path: str | None, key: str) -> str:
    return f"{path}.{key}" if path else key


def table_airfoil(spec, path: str | None):
    """TableAirfoil from C81 text, XFOIL polars or the JSON table; a problem is a 422 naming the text it is in
    (``c81``, ``xfoil.<i>`` or ``xfoil`` for the combination) or the table's part."""
    if isinstance(spec, C81Airfoil) or getattr(spec, "c81", None):
        return _read(_join(path, "c81"), c81.parse_c81, spec.c81)
    if isinstance(spec, XfoilAirfoil) or getattr(spec, "xfoil", None):
        polars = [_read(_join(path, f"xfoil.{i}"), xfoil.parse_xfoil_polar, text) for i, text in enumerate(spec.xfoil)]
        return _read(_join(path, "xfoil"), xfoil.combine_xfoil_polars, polars)
    try:
        return TableAirfoil.from_dict(spec.table.model_dump(exclude_none=True))
    except RotorEngineError as error:
        where = _join(path, "table" + (f".{error.parameter}" if error.parameter else ""))
        raise ProblemError.invalid_field(where, error.message) from None


def _read(where: str, parse, source):
    """``parse(source)``, its engine errors (a file's line and column, a table's refusal) a 422 naming ``where``."""
    try:
        return parse(source)
    except RotorEngineError as error:
        raise ProblemError.invalid_field(where, error.message) from None


def _table(table: SpanTable, scale: float = 1.0) -> Tabulated:
    return Tabulated(tuple(table.x), tuple(v * scale for v in table.values))


def rotor(spec: RotorSpec, airfoils: dict | None = None, cache: RotorCache | None = None) -> Rotor:
    """Engine rotor from the API rotor block (twist in degrees → radians) and the request's airfoils map; with
    ``cache``, the rotor already built from an identical block and airfoils is reused."""
    if cache is not None:
        return cache.get(rotor_key(spec, airfoils), lambda: rotor(spec, airfoils))
    chord = _table(spec.chord) if isinstance(spec.chord, SpanTable) else tapered_chord(spec.chord, spec.taper_ratio)
    if isinstance(spec.twist, SpanTable):
        twist: Linear | Tabulated = _table(spec.twist, math.pi / 180.0)
    else:
        twist = linear_twist(math.radians(spec.twist))
    return Rotor(spec.radius, spec.blade_count, chord, twist, spec.root_cutout, airfoil(spec.airfoil, airfoils))


def omega(spec: RotorSpec) -> float:
    """Rotor speed Ω [rad/s] from omega or tip_speed; 422 naming the field when neither is given."""
    if spec.omega is not None:
        return spec.omega
    if spec.tip_speed is not None:
        return spec.tip_speed / spec.radius
    raise ProblemError.invalid_field("rotor.omega", "this analysis needs rotor.omega or rotor.tip_speed")


#: Radians → degrees, for outputs.
DEGREES = 180.0 / math.pi


def radians(value):
    """Degrees → radians: a float for a number, an array for a list (a sweep)."""
    if isinstance(value, list):
        return np.radians(np.asarray(value, dtype=float))
    return math.radians(value)


def finish(response, system: UnitSystem):
    """The response in the requested unit system, with its ``units`` map (SI: the model itself, annotated)."""
    if system == "si":
        response.units = units_map(response)
        return response
    data = response.model_dump()
    data["units"] = express(data, system, type(response))
    return type(response).model_validate(data)


def check_work(limit: int, work: int, field: str, what: str) -> None:
    """422 before any work starts when a request would exceed a work limit."""
    if work > limit:
        raise ProblemError.invalid_field(field, f"{what} = {work} exceeds the limit of {limit}")


def check_sweep(limit: int, **operating_variables) -> tuple[int, bool]:
    """The number of operating points (the sweeps' length, 1 for scalars) and whether any operating variable is
    a sweep (a list: the answer's per-point fields are lists then); 422 naming the field when a sweep exceeds
    the limit or two sweeps differ in length."""
    lengths = {name: len(v) for name, v in operating_variables.items() if isinstance(v, list)}
    if not lengths:
        return 1, False
    for name, length in lengths.items():
        if length > limit:
            raise ProblemError.invalid_field(name, f"a sweep may have at most {limit} points, got {length}")
    if len(set(lengths.values())) > 1:
        first = next(iter(lengths))
        other = next(n for n, length in lengths.items() if length != lengths[first])
        raise ProblemError.invalid_field(
            other, f"sweeps must have equal lengths ({first}: {lengths[first]}, {other}: {lengths[other]})"
        )
    return next(iter(lengths.values())), True


def per_point(values, sweep: bool, scale: float = 1.0, name: str = "result"):
    """Engine array → JSON number or list; refuses a non-finite value (naming the output) instead of emitting NaN."""
    if sweep:
        array = np.asarray(values, dtype=float) * scale
        finite, value = bool(np.isfinite(array).all()), array.tolist()
    else:
        value = _first(values) * scale
        finite = math.isfinite(value)
    if not finite:
        reason = f"the analysis produced a non-finite {name}: the inputs lie outside the model's range"
        raise ProblemError(
            422,
            "Non-finite result",
            reason,
            slug="non-finite-result",
            errors=[FieldProblem(field="body", reason=reason)],
        )
    return value


def fields(result, sweep: bool, mapping: dict[str, tuple[str, float]], squeeze: bool = False) -> dict:
    """Response fields from an engine result: ``{api_name: (engine_attribute, scale)}``. ``squeeze`` takes
    the first row of 2-D (points x stations) arrays, for a single operating point."""
    if squeeze:
        return {
            name: per_point(np.asarray(getattr(result, attribute))[0], True, scale, name)
            for name, (attribute, scale) in mapping.items()
        }
    if sweep:
        return {
            name: per_point(getattr(result, attribute), sweep, scale, name)
            for name, (attribute, scale) in mapping.items()
        }
    values = {name: _first(getattr(result, attribute)) * scale for name, (attribute, scale) in mapping.items()}
    if not math.isfinite(sum(values.values())):  # a NaN or infinity somewhere (or a harmless overflow of the sum)
        bad = next((name for name, value in values.items() if not math.isfinite(value)), None)
        if bad is not None:
            per_point(np.nan, False, name=bad)
    return values


def _first(value) -> float:
    """The first element of an engine value (a single point comes as a number, or a 0-d or length-1 array)."""
    return float(value) if type(value) is not np.ndarray else float(value.flat[0])


def nullable(values, sweep: bool, defined):
    """Like :func:`per_point`, with null where ``defined`` is false (a quantity a model leaves undefined)."""
    array, defined = np.broadcast_arrays(np.asarray(values, dtype=float), np.asarray(defined, dtype=bool))
    out = [per_point(v, False) if ok else None for v, ok in zip(array.reshape(-1), defined.reshape(-1), strict=True)]
    return out if sweep else out[0]


def labels(values, sweep: bool):
    """Engine array of strings or booleans → JSON value or list."""
    items = np.asarray(values).reshape(-1).tolist()
    return items if sweep else items[0]
