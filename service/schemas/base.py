"""Building blocks of every schema: the strict base models, dimensional quantities (numbers in SI or strings
with units) and operating-variable sweeps."""

from __future__ import annotations

import math
import operator
from dataclasses import dataclass
from typing import Annotated, Any

from pydantic import AfterValidator, BaseModel, BeforeValidator, ConfigDict, Field, PlainValidator, WithJsonSchema
from pydantic.fields import FieldInfo
from pydantic_core import PydanticCustomError

from ..units import Output, absolute_temperature, to_unit, unit_label

#: Fastest and slowest tip speeds accepted [m/s] (well past any rotor either way; keeps absurd inputs out).
MAX_TIP_SPEED = 400.0
MIN_TIP_SPEED = 1.0
#: Smallest chord accepted [m] (1 mm: below it the blade's solidity underflows the physics).
MIN_CHORD = 1e-3
#: Largest twist magnitude accepted, numeric or in a table [deg].
MAX_TWIST = 60.0
#: The one range of every control angle a request takes (collective θ_0.75 and the cyclic θ₁c, θ₁s) [deg], so a
#: control one endpoint accepts no other refuses: see :func:`control_angle`.
CONTROL_ANGLE_RANGE = (-45.0, 45.0)


class ApiModel(BaseModel):
    """Strict base: unknown fields are refused, numbers must be finite JSON numbers."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, strict=True)


class ResponseModel(BaseModel):
    """Base of every answer: a NaN or infinity can never reach the JSON (pydantic would write null)."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)


@dataclass(frozen=True)
class EngineName:
    """Field metadata: the engine attribute an answer field comes from, where its name differs."""

    attribute: str


def engine_name(attribute: str, info: FieldInfo) -> FieldInfo:
    """``info`` (a ``Field(...)`` or :func:`output`) taking its value from the engine's ``attribute``."""
    info.metadata.append(EngineName(attribute))
    return info


def output(description: str, unit: str, *args: Any, us_unit: str | None = None, **kwargs: Any) -> FieldInfo:
    """A dimensional answer field: ``Field(*args, **kwargs)`` whose description carries ``[unit]`` where it says
    ``{unit}``, with its :class:`Output` metadata."""
    info = Field(*args, description=description.format(unit=f"[{unit_label(unit)}]"), **kwargs)
    info.metadata.append(Output(unit, us_unit))
    return info


_BOUND_CHECKS = {
    "minimum": (operator.ge, ">="),
    "exclusiveMinimum": (operator.gt, ">"),
    "maximum": (operator.le, "<="),
    "exclusiveMaximum": (operator.lt, "<"),
}


def _finite_number(value: Any, bounds: dict[str, float], where: str, unit: str = "") -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise PydanticCustomError("number_type", "{where}must be a number", {"where": where})
    try:
        value = float(value)
    except OverflowError:  # an integer literal beyond the float range
        value = math.inf
    if not math.isfinite(value):
        raise PydanticCustomError("finite_number", "{where}must be a finite number", {"where": where})
    for key, bound in bounds.items():
        holds, symbol = _BOUND_CHECKS[key]
        if not holds(value, bound):
            raise PydanticCustomError(
                "number_range",
                "{where}must be {symbol} {bound}" + unit,
                {"where": where, "symbol": symbol, "bound": bound},
            )
    return value


#: pydantic's error type and wording for each bound keyword, which :func:`quantity` keeps, adding the unit.
_RANGE_ERRORS = {
    "gt": (operator.gt, "greater_than", "greater than"),
    "ge": (operator.ge, "greater_than_equal", "greater than or equal to"),
    "lt": (operator.lt, "less_than", "less than"),
    "le": (operator.le, "less_than_equal", "less than or equal to"),
}


def _bounded(bounds: dict[str, float], unit: str) -> AfterValidator:
    """A check of ``bounds`` (ge, gt, le, lt) whose refusal says the unit: "Input should be greater than 100 K"."""
    label = unit_label("K" if unit == "K-absolute" else unit)

    def check(value: float) -> float:
        for key, bound in bounds.items():
            holds, kind, words = _RANGE_ERRORS[key]
            if not holds(value, bound):
                shown = int(bound) if float(bound).is_integer() else bound  # as pydantic writes it: 2, not 2.0
                raise PydanticCustomError(kind, "Input should be {words} {bound} {unit}",
                                          {"words": words, "bound": shown, "unit": label, key: bound})
        return value

    return AfterValidator(check)


QUANTITY_HINT = "; or a string with units, e.g. '{example}'"


def quantity(
    unit: str, description: str, *, example: str | None = None, optional: bool = False, **bounds: float
) -> Any:
    """A dimensional input: a number in ``unit`` (SI, or degrees for angles) or a string with a unit, parsed
    with pint and converted (e.g. ``"26.8 ft"``); ``bounds`` (ge, gt, le, lt) apply to the converted value, their
    refusals saying the unit."""
    bounded = Annotated[float, _bounded(bounds, unit)]
    python_type = bounded | None if optional else bounded
    description += QUANTITY_HINT.format(example=example) if example else ""
    convert = absolute_temperature if unit == "K-absolute" else (lambda v: to_unit(v, unit))
    keywords = {_JSON_SCHEMA_BOUND[k]: v for k, v in bounds.items()}
    variants = [{"type": "number", **keywords}, {"type": "string", "maxLength": 64}]
    variants += [{"type": "null"}] if optional else []
    number = {"type": "number", **keywords}  # an answer echoing the input holds the converted number
    answered = {"anyOf": [number, {"type": "null"}]} if optional else number
    return Annotated[
        python_type,
        BeforeValidator(convert),
        Field(description=description),
        WithJsonSchema({"anyOf": variants, "description": description}, mode="validation"),
        WithJsonSchema(answered, mode="serialization"),
    ]


_JSON_SCHEMA_BOUND = {"ge": "minimum", "gt": "exclusiveMinimum", "le": "maximum", "lt": "exclusiveMaximum"}


def sweep(
    description: str,
    *,
    ge: float | None = None,
    gt: float | None = None,
    le: float | None = None,
    lt: float | None = None,
    optional: bool = False,
    unit: str | None = None,
    example: str | None = None,
) -> Any:
    """An operating variable: one finite number, or a non-empty list of them (a sweep); null if optional.
    With ``unit``, each value may also be a string with a unit (converted to ``unit``)."""
    bounds = {
        key: bound
        for key, bound in {"minimum": ge, "exclusiveMinimum": gt, "maximum": le, "exclusiveMaximum": lt}.items()
        if bound is not None
    }

    shown = f" {unit_label(unit)}" if unit else ""

    def one(value: Any, where: str) -> float:
        return _finite_number(to_unit(value, unit) if unit else value, bounds, where, shown)

    def validate(value: Any) -> float | list[float] | None:
        if value is None and optional:
            return None
        if isinstance(value, list):
            if not value:
                raise PydanticCustomError("sweep_empty", "a sweep needs at least one value")
            return [one(item, f"item {i} ") for i, item in enumerate(value)]
        return one(value, "")

    number: dict[str, Any] = {"type": "number", **bounds}
    if unit:
        number = {"anyOf": [number, {"type": "string", "maxLength": 64}]}
        description += QUANTITY_HINT.format(example=example) if example else ""
    variants = [number, {"type": "array", "items": number, "minItems": 1}] + ([{"type": "null"}] if optional else [])
    schema = {"anyOf": variants, "description": description}
    python_type = float | list[float] | None if optional else float | list[float]
    return Annotated[
        python_type, PlainValidator(validate), WithJsonSchema(schema, mode="validation"), Field(description=description)
    ]


def control_angle(description: str, *, optional: bool = False, example: str = "0.1 rad") -> Any:
    """A control angle input (collective θ_0.75, cyclic θ₁c or θ₁s) [deg]: a number, a string with units or a list
    (a sweep) within :data:`CONTROL_ANGLE_RANGE`, the same range and the same refusal on every endpoint.
    ``description`` says what the angle is; the unit and the range are appended."""
    low, high = CONTROL_ANGLE_RANGE
    return sweep(f"{description} [deg], {low:g} to {high:g}: a number or a list (a sweep)", ge=low, le=high,
                 optional=optional, unit="deg", example=example)
