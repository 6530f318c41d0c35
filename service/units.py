"""Units at the API boundary: pint parses inputs given as strings with units, and converts outputs to US
customary units on request (``?units=us``). One unit registry per process, created on first use (the app
factory warms it at start-up)."""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import cache, lru_cache
from typing import Any, Literal, get_args

import pint
from pydantic import BaseModel
from pydantic.fields import FieldInfo
from pydantic_core import PydanticCustomError

UnitSystem = Literal["si", "us"]
UNITS_QUERY_DESCRIPTION = (
    "Unit system of the dimensional outputs: si (default), or us: ft, lbf, slug/ft**3, hp, "
    "ft/s, and ft/min for climb and descent rates. The response's units map names each."
)
_QUANTITY = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(.*?)\s*$")
MAX_QUANTITY_LENGTH = 64

#: US customary unit for each SI unit of an answer field (a field's ``Output.us_unit`` overrides it: climb and
#: descent rates go to ft/min, as pilots read them).
US_UNITS = {
    "N": "lbf",
    "N*m": "lbf*ft",
    "W": "hp",
    "m/s": "ft/s",
    "m": "ft",
    "m**2": "ft**2",
    "N/m**2": "lbf/ft**2",
    "N/W": "lbf/hp",
    "kg/s": "slug/s",
    "kg/m**3": "slug/ft**3",
    "Pa": "lbf/ft**2",
    "K": "degR",
    "rad/s": "rad/s",
    "deg": "deg",
}
#: Nested blocks whose numbers are inputs for other endpoints (always SI), never converted.
SI_ONLY_BLOCKS = {"rotor"}
#: Answer fields the units map passes over: those blocks, and the maps and lists of text.
_NO_UNITS = SI_ONLY_BLOCKS | {"units", "models", "warnings"}


@dataclass(frozen=True)
class Output:
    """An answer field's one declaration of its unit: ``unit`` is its SI unit (degrees for angles), ``us_unit``
    overrides the US customary unit that ``?units=us`` gives (ft/min for climb and descent rates). The units map,
    the US conversion and the field's description all read it."""

    unit: str
    us_unit: str | None = None


def unit_label(unit: str) -> str:
    """How a unit is written in descriptions: ``m**2`` as ``m^2``, ``N*m`` as ``N m``."""
    return unit.replace("**", "^").replace("*", " ")


def output_of(info: FieldInfo) -> Output | None:
    """The :class:`Output` declaration of a model field, if it has one."""
    return next((m for m in info.metadata if isinstance(m, Output)), None)


@lru_cache(maxsize=1)
def registry() -> pint.UnitRegistry:
    """The process's pint registry (building one costs ~0.15 s)."""
    return pint.UnitRegistry()


@lru_cache(maxsize=256)
def _parse_units(text: str) -> pint.Unit:
    return registry().parse_units(text)


@lru_cache(maxsize=256)
def factor(source: str, target: str) -> float:
    """Multiplier from ``source`` to ``target`` unit (both multiplicative)."""
    return float(registry().Quantity(1.0, _parse_units(source)).to(_parse_units(target)).magnitude)


def to_unit(value: Any, unit: str) -> Any:
    """A number is taken to be in ``unit``; a string like ``"26.8 ft"`` is parsed and converted to it.

    Raises ``PydanticCustomError`` naming the expected dimension when the string's unit does not fit.
    """
    if not isinstance(value, str):
        return value
    if len(value) > MAX_QUANTITY_LENGTH:
        raise PydanticCustomError(
            "quantity_length", "a quantity string is at most {n} characters", {"n": MAX_QUANTITY_LENGTH}
        )
    match = _QUANTITY.match(value)
    if match is None:
        raise PydanticCustomError(
            "quantity_syntax", "expected a number or a string like '26.8 ft', got '{value}'", {"value": value}
        )
    magnitude, text = float(match.group(1)), match.group(2) or "dimensionless"
    units = _units_or_error(text)
    quantity = registry().Quantity(magnitude, units)
    if not quantity._ok_for_muldiv() and unit == "K":
        raise PydanticCustomError("quantity_offset", "a temperature difference needs delta_degC, delta_degF or K")
    try:
        return float(quantity.to(_parse_units(unit)).magnitude)
    except pint.errors.DimensionalityError:
        expected = str(registry().Quantity(1.0, _parse_units(unit)).dimensionality)
        raise PydanticCustomError(
            "quantity_dimension",
            "'{text}' is not a unit of {expected} (expected {unit})",
            {"text": text, "expected": expected, "unit": unit},
        ) from None


def _units_or_error(text: str) -> pint.Unit:
    """Parse a unit expression; anything pint cannot read (any exception of its parser) is a 422."""
    try:
        return _parse_units(text)
    except Exception:  # noqa: BLE001 - pint's tokenizer raises several unrelated types on garbage
        raise PydanticCustomError("quantity_unit", "unknown unit '{text}'", {"text": text}) from None


def absolute_temperature(value: Any) -> Any:
    """A temperature [K]: a number in K, or a string like ``"15 degC"`` (offset units allowed here)."""
    if not isinstance(value, str):
        return value
    match = _QUANTITY.match(value)
    if match is None or len(value) > MAX_QUANTITY_LENGTH:
        raise PydanticCustomError("quantity_syntax", "expected a number in K or a string like '15 degC'")
    units = _units_or_error(match.group(2) or "K")
    try:
        return float(registry().Quantity(float(match.group(1)), units).to("K").magnitude)
    except pint.errors.DimensionalityError:
        raise PydanticCustomError("quantity_dimension", "'{value}' is not a temperature", {"value": value}) from None


def units_map(model: Any, prefix: str = "") -> dict[str, str]:
    """The SI units map of a response model (the same paths, in the same order, as :func:`express`), without
    dumping it."""
    units: dict[str, str] = {}
    for always, key, unit in _unit_plan(type(model), prefix):
        if always:
            units.update(always)
            continue
        value = getattr(model, key)
        if value is None:
            continue
        if unit is not None:
            units[f"{prefix}{key}"] = unit
            continue
        for item in value if isinstance(value, list) else (value,):
            if isinstance(item, BaseModel):
                units.update(units_map(item, f"{prefix}{key}."))
    return units


@cache
def _unit_plan(model_class: type[BaseModel], prefix: str) -> tuple[tuple[dict[str, str], str, str | None], ...]:
    """A response model class's fields that enter its units map, in field order, as steps: a run of dimensional
    fields that cannot be None, as ``({path: SI unit}, "", None)``; a dimensional field that may be None,
    ``({}, name, SI unit)``; a field that may hold models, ``({}, name, None)``."""
    steps: list[tuple[dict[str, str], str, str | None]] = []
    for key, (spec, nested) in _unit_fields(model_class).items():
        if nested is not None:
            steps.append(({}, key, None))
        elif _admits_none(model_class.model_fields[key].annotation):
            steps.append(({}, key, spec.unit))
        else:
            if not steps or not steps[-1][0]:
                steps.append(({}, "", None))
            steps[-1][0][f"{prefix}{key}"] = spec.unit
    return tuple(steps)


@cache
def _unit_fields(model_class: type[BaseModel]) -> dict[str, tuple[Output | None, type[BaseModel] | None]]:
    """The fields of a response model class that carry units, in field order: ``{name: (its Output, None)}`` for
    a dimensional field, ``{name: (None, model class)}`` for one that holds models (the SI-only blocks and the
    lists of text left out)."""
    fields: dict[str, tuple[Output | None, type[BaseModel] | None]] = {}
    for key, field in model_class.model_fields.items():
        if key in _NO_UNITS:
            continue
        nested = _model_in(field.annotation)
        spec = output_of(field)
        if nested is not None:
            fields[key] = (None, nested)
        elif spec is not None:
            fields[key] = (spec, None)
    return fields


def _model_in(annotation: Any) -> type[BaseModel] | None:
    """The model class an annotation holds (itself, or inside a list or union), if any."""
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return annotation
    return next((m for m in map(_model_in, get_args(annotation)) if m is not None), None)


def _admits_none(annotation: Any) -> bool:
    return annotation is None or annotation is type(None) or any(_admits_none(a) for a in get_args(annotation))


def _convert(value: Any, scale: float) -> Any:
    if value is None:
        return None
    if isinstance(value, list):
        return [_convert(v, scale) for v in value]
    return value * scale


def us_unit(spec: Output) -> str:
    """The US customary unit ``?units=us`` gives a field."""
    return spec.us_unit or US_UNITS[spec.unit]


def express(data: dict[str, Any], system: UnitSystem, model_class: type[BaseModel], prefix: str = "") -> dict[str, str]:
    """Convert the dimensional fields of a dumped ``model_class`` answer in place to ``system``; returns the units
    map (dotted field path → unit symbol). Nested models and lists of them are walked."""
    units: dict[str, str] = {}
    for key, (spec, nested) in _unit_fields(model_class).items():
        value = data.get(key)
        path = f"{prefix}{key}"
        if value is None:
            continue
        if nested is not None:
            for item in value if isinstance(value, list) else (value,):
                if isinstance(item, dict):
                    units.update(express(item, system, nested, f"{path}."))
            continue
        target = spec.unit if system == "si" else us_unit(spec)
        if target != spec.unit:
            data[key] = _convert(value, factor(spec.unit, target))
        units[path] = target
    return units
