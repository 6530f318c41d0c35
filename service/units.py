"""Units at the API boundary: pint parses inputs given as strings with units, and converts outputs to US
customary units on request (``?units=us``). One unit registry per process, created on first use (the app
factory warms it at start-up)."""

from __future__ import annotations

import math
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
    "ft/s (kt for airspeeds), and ft/min for climb and descent rates. The response's units map names each."
)
#: The number that starts a quantity string; the unit expression after it follows :data:`UNIT_GRAMMAR`.
_QUANTITY = re.compile(r"\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)")
MAX_QUANTITY_LENGTH = 64
#: Largest exponent magnitude a unit name may carry (``m**4``, ``s^-2``).
MAX_UNIT_EXPONENT = 4
UNIT_GRAMMAR = (
    "unit names of pint's registry (letters and _, an optional SI prefix) joined by *, /, · or a blank, each with at "
    f"most one integer exponent (**, ^ or a superscript) from -{MAX_UNIT_EXPONENT} to {MAX_UNIT_EXPONENT}; one level "
    "of parentheses (a group's exponent only when its units have none); 1/ in front"
)
#: Unicode spellings pint reads, written out before the grammar's pass: superscript exponents (m², s⁻¹) and the
#: middle dots (kg·m).
_SUPERSCRIPT = re.compile("(⁻?)([⁰¹²³⁴⁵⁶⁷⁸⁹]+)")
_TO_ASCII = str.maketrans("⁰¹²³⁴⁵⁶⁷⁸⁹·⋅", "0123456789**")
_UNIT_TOKEN = re.compile(
    r"\s*(?:(?P<name>[^\W\d]+)|(?P<power>\*\*|\^)|(?P<operator>[*/()])|(?P<integer>[-+]?\d+)|(?P<other>\S))"
)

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

    Raises ``PydanticCustomError`` (a 422 naming the field) for a string that is too long, breaks
    :data:`UNIT_GRAMMAR`, names an unknown or an offset unit (degC: see :func:`absolute_temperature`), has the
    wrong dimension, or whose conversion leaves the float range.
    """
    if not isinstance(value, str):
        return value
    magnitude, text = _split_quantity(value, "expected a number or a string like '26.8 ft', got '{value}'")
    scale = _input_scale(text, unit)
    if isinstance(scale, _Refusal):
        raise scale.error()
    return _in_range(magnitude * scale, magnitude, text)


def absolute_temperature(value: Any) -> Any:
    """A temperature [K]: a number in K, or a string like ``"15 degC"`` (an offset unit standing alone)."""
    if not isinstance(value, str):
        return value
    magnitude, text = _split_quantity(value, "expected a number in K or a string like '15 degC'")
    units = _input_units(text or "K")
    if isinstance(units, _Refusal):
        raise _hinted(units, text, "K-absolute").error() if units.kind == "quantity_unit" else units.error()
    if units.offset is not None and not units.alone:
        raise PydanticCustomError(
            "quantity_offset", "an offset unit ({unit}) stands alone, as in '15 degC'", {"unit": units.offset}
        )
    try:
        kelvin = float(registry().Quantity(magnitude, units.units).to("K").magnitude)
    except pint.errors.DimensionalityError:
        message = "'{value}' is not a temperature" + unit_hint(text, "K-absolute")
        raise PydanticCustomError("quantity_dimension", message, {"value": value}) from None
    except (ArithmeticError, ValueError):
        raise _out_of_range(text).error() from None
    return kelvin  # an offset, never an underflow; an infinity is refused as a non-finite number


def _split_quantity(value: str, syntax_message: str) -> tuple[float, str]:
    """(number, unit text) of a quantity string, its length checked first (nothing below scans more)."""
    if len(value) > MAX_QUANTITY_LENGTH:
        raise PydanticCustomError(
            "quantity_length", "a quantity string is at most {n} characters", {"n": MAX_QUANTITY_LENGTH}
        )
    match = _QUANTITY.match(value)
    if match is None:
        raise PydanticCustomError("quantity_syntax", syntax_message, {"value": value})
    return float(match.group(1)), value[match.end():].strip()


def _in_range(result: float, magnitude: float, text: str) -> float:
    """``result``, unless the conversion overflowed or underflowed a non-zero number to zero."""
    if (math.isfinite(magnitude) and not math.isfinite(result)) or (magnitude != 0.0 and result == 0.0):
        raise _out_of_range(text).error()
    return result


@dataclass(frozen=True)
class _Refusal:
    """Why a unit text is refused; cached, and raised afresh each time as a ``PydanticCustomError``."""

    kind: str
    message: str
    context: tuple[tuple[str, str], ...]

    def error(self) -> PydanticCustomError:
        return PydanticCustomError(self.kind, self.message, dict(self.context))


@dataclass(frozen=True)
class _InputUnits:
    """A unit text as read: pint's unit, the offset unit it names (degC, degF), if any, and whether that unit
    stands alone (``"15 degC"``, the one place an offset unit means something)."""

    units: pint.Unit
    offset: str | None
    alone: bool


#: Common slips in unit names → what was probably meant; suggested only when the corrected text converts to
#: the field's unit (``lb`` is a mass: ``lbf`` for a force; ``C`` is the coulomb: ``degC``).
UNIT_SLIPS = {
    "lb": "lbf",
    "lbs": "lbf",
    "pound": "lbf",
    "pounds": "lbf",
    "LB": "lbf",
    "LBS": "lbf",
    "Lbs": "lbf",
    "kg": "kgf",
    "kgs": "kgf",
    "knot": "kt",
    "knots": "kt",
    "KTS": "kt",
    "Kts": "kt",
    "KT": "kt",
    "KTAS": "kt",
    "RPM": "rpm",
    "Rpm": "rpm",
    "fpm": "ft/min",
    "FPM": "ft/min",
    "mps": "m/s",
    "HP": "hp",
    "Nm": "N*m",
    "C": "degC",
    "F": "degF",
    "psf": "lbf/ft**2",
}
_NAME = re.compile(r"[^\W\d]+")


def unit_hint(text: str, unit: str) -> str:
    """"; did you mean '...'?" when replacing the :data:`UNIT_SLIPS` in ``text`` gives a unit text that
    converts to ``unit`` ("K-absolute": an absolute temperature, an offset unit alone), else ""."""
    fixed = _NAME.sub(lambda name: UNIT_SLIPS.get(name[0], name[0]), text)
    if fixed == text:
        return ""
    if unit == "K-absolute":
        units = _input_units(fixed)
        fits = not isinstance(units, _Refusal) and (units.alone or units.offset is None) and _is_temperature(units)
    else:
        fits = not isinstance(_input_scale(fixed, unit), _Refusal)
    return f"; did you mean '{fixed}'?" if fits else ""


def _is_temperature(units: _InputUnits) -> bool:
    return units.units.dimensionality == registry().parse_units("K").dimensionality


def _hinted(refusal: _Refusal, text: str, unit: str) -> _Refusal:
    """``refusal`` with :func:`unit_hint`'s suggestion, if any."""
    hint = unit_hint(text, unit)
    return refusal if not hint else _Refusal(refusal.kind, refusal.message + hint, refusal.context)


@lru_cache(maxsize=1024)
def _input_scale(text: str, unit: str) -> float | _Refusal:
    """Multiplier from the unit text of an input to ``unit`` (exactly what pint's conversion multiplies by), or
    why the text is refused (with :func:`unit_hint`'s suggestion); refusals are cached as well."""
    units = _input_units(text)
    if isinstance(units, _Refusal):
        return _hinted(units, text, unit) if units.kind == "quantity_unit" else units
    if units.offset is not None:
        if unit == "K":
            return _Refusal("quantity_offset", "a temperature difference needs delta_degC, delta_degF or K", ())
        return _Refusal(
            "quantity_offset",
            "offset unit {unit} is taken only for an absolute temperature (as '15 degC')",
            (("unit", units.offset),),
        )
    try:
        return float(registry().Quantity(1.0, units.units).to(_parse_units(unit)).magnitude)
    except pint.errors.DimensionalityError:
        expected = str(registry().Quantity(1.0, _parse_units(unit)).dimensionality)
        refusal = _Refusal(
            "quantity_dimension",
            "'{text}' is not a unit of {expected} (expected {unit})",
            (("text", text or "dimensionless"), ("expected", expected), ("unit", unit)),
        )
        return _hinted(refusal, text, unit)
    except (ArithmeticError, ValueError):  # the scale overflows, or underflows in a division
        return _out_of_range(text)


def _out_of_range(text: str) -> _Refusal:
    return _Refusal("quantity_range", "converting '{text}' leaves the range of a float", (("text", text),))


@lru_cache(maxsize=1024)
def _input_units(text: str) -> _InputUnits | _Refusal:
    """Read a unit text: :data:`UNIT_GRAMMAR` checked in one pass before pint sees it (no number but 1/, no
    evaluation), every name looked up in the registry, then pint parses the checked expression."""
    try:
        grammar = _UnitGrammar(text)
        expression = grammar.expression()
    except _GrammarError as error:
        why = (("text", text), ("why", str(error)))
        return _Refusal("unit_syntax", "'{text}' is not a unit expression: {why}", why)
    unknown = next((name for name in grammar.names if not registry().parse_unit_name(name)), None)
    if unknown is not None:
        return _Refusal("quantity_unit", "unknown unit '{text}'", (("text", unknown),))
    try:
        units = registry().parse_units(expression)
    except Exception:  # noqa: BLE001 - pint's parser raises several unrelated types
        return _Refusal("quantity_unit", "unknown unit '{text}'", (("text", text),))
    offset = next((name for name in grammar.names if _is_offset(name)), None)
    return _InputUnits(units, offset, alone=expression == offset)


@lru_cache(maxsize=256)
def _is_offset(name: str) -> bool:
    """True for a unit whose zero is not the zero of its base unit (degC, degF; a logarithmic unit, dB)."""
    try:
        return registry().Quantity(0.0, registry().parse_units(name)).to_base_units().magnitude != 0.0
    except Exception:  # noqa: BLE001 - a unit pint cannot take to base units is no plain multiple either
        return True


class _GrammarError(ValueError):
    """What :class:`_UnitGrammar` refuses in a unit text."""


class _UnitGrammar:
    """One pass over a unit text's tokens, O(length), by :data:`UNIT_GRAMMAR`::

        expression := ["1" "/"] term (join term)*        join := "*" | "/" | a blank
        term       := unit | "(" unit (join unit)* ")" [exponent]   (no exponent when a unit inside has one)
        unit       := name [exponent]                    exponent := ("**" | "^") integer, |integer| <= 4

    :meth:`expression` gives the canonical text pint reads (``^`` and superscripts as ``**``, a blank and a
    middle dot as ``*``); :attr:`names` the unit names in it."""

    def __init__(self, text: str):
        ascii_text = _SUPERSCRIPT.sub(lambda m: f"**{'-' if m[1] else ''}{m[2]}", text).translate(_TO_ASCII)
        self.tokens = [(m.lastgroup, m.group(m.lastgroup)) for m in _UNIT_TOKEN.finditer(ascii_text)]
        self.position = 0
        self.out: list[str] = []
        self.names: list[str] = []

    def expression(self) -> str:
        if not self.tokens:
            return ""  # a bare number: dimensionless
        if self.tokens[:2] == [("integer", "1"), ("operator", "/")]:
            self.out.append("1")
            self.position = 1
        else:
            self._term()
        self._joined(self._term, "")
        return "".join(self.out)

    def _peek(self) -> tuple[str, str]:
        return self.tokens[self.position] if self.position < len(self.tokens) else ("end", "")

    def _take(self) -> tuple[str, str]:
        token = self._peek()
        self.position += 1
        return token

    def _joined(self, item, closing: str) -> bool:
        """Items joined up to ``closing`` ("" the end, ")" a group's); True when one had an exponent."""
        powered = False
        while (token := self._peek())[1] != closing:
            kind, text = token
            if text in ("*", "/"):
                self.out.append(self._take()[1])
            elif kind == "name" or text == "(":
                self.out.append("*")  # a blank between units multiplies, as pint reads it
            else:
                raise _GrammarError("a parenthesis is not closed" if kind == "end" else f"unexpected {text!r}")
            powered |= item()
        return powered

    def _term(self) -> bool:
        if self._peek()[1] != "(":
            return self._unit()
        self.out.append(self._take()[1])
        powered = self._unit() | self._joined(self._unit, ")")
        self.out.append(self._take()[1])
        if powered and self._peek()[0] == "power":
            raise _GrammarError("one exponent per unit name: the group's units have theirs")
        return self._exponent()

    def _unit(self) -> bool:
        kind, text = self._take()
        if kind != "name":
            found = "parentheses nest" if text == "(" else f"found {text!r}" if text else "the text ends"
            raise _GrammarError(f"a unit name expected: {found}")
        self.out.append(text)
        self.names.append(text)
        return self._exponent()

    def _exponent(self) -> bool:
        if self._peek()[0] != "power":
            return False
        self._take()
        kind, text = self._take()
        if kind != "integer" or abs(int(text)) > MAX_UNIT_EXPONENT:
            raise _GrammarError(f"an exponent is an integer from -{MAX_UNIT_EXPONENT} to {MAX_UNIT_EXPONENT}")
        self.out.append(f"**{int(text)}")
        if self._peek()[0] == "power":
            raise _GrammarError("one exponent per unit name")
        return True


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
