"""The one adapter from engine results to answers, driven by the answer models' declarations.

A per-point answer field takes the engine attribute of the same name (or of its engine name: ``ct`` is
``thrust_coefficient``, and a field may declare another with ``schemas.base.engine_name``), scaled by its declared
unit (the engine works in radians; an answer field declared in ``deg`` is converted). Its annotation decides
its shape: ``list[float]`` always a list, ``float`` always a number, ``float | list[float]`` a list exactly
when the request is a sweep. Fields the router gives explicitly are left to it.
"""

from __future__ import annotations

import math
from functools import cache
from typing import Any, get_args, get_origin

from pydantic import BaseModel

from . import convert
from .schemas.base import EngineName
from .units import output_of

#: API names of engine quantities that engineers write differently (the inverse of errors.ENGINE_TO_API_FIELD's).
ENGINE_NAMES = {"ct": "thrust_coefficient", "cq": "torque_coefficient", "cp": "power_coefficient"}
#: Engine → API scale of each declared unit (the engine's angles are radians).
UNIT_SCALES = {"deg": 180.0 / math.pi}
#: Fields every analysis answer fills itself.
_OWN_FIELDS = frozenset({"models", "warnings", "units", "atmosphere"})


def fill(model_class: type[BaseModel], sources: Any, sweep: bool, *, squeeze: bool = False, screen: Any = None,
         **given: Any) -> dict:
    """The answer fields of ``model_class`` from engine result object(s) ``sources`` (the first that has the
    attribute serves), merged with the fields ``given`` explicitly. ``sweep``: whether the request is a sweep;
    ``squeeze``: take the first row of (points x stations) arrays, for a single point's distribution; ``screen``: a
    :class:`service.sweeps.Screen` whose per-point fields (number or list) are null at the points outside validity
    (the engine's arrays cover the points it computed)."""
    sources = sources if isinstance(sources, tuple) else (sources,)
    values: dict[str, Any] = {}
    for index, shaped in _plan(model_class, frozenset(given), tuple(type(s) for s in sources)):
        for shape, mapping in shaped.items():
            if not mapping:
                continue
            if screen is not None and shape == "either":
                values.update(screen.fields(sources[index], mapping))
                continue
            per_point = sweep if shape == "either" else shape == "list"
            values.update(convert.fields(sources[index], per_point or squeeze, mapping, squeeze=squeeze))
    return values | given


@cache
def _plan(model_class: type[BaseModel], given: frozenset[str], source_types: tuple[type, ...]):
    """Per source: ``{shape: {field: (attribute, scale)}}`` for the fields it fills, in field order."""
    plans = [(t, {"list": {}, "number": {}, "either": {}}) for t in source_types]
    for name, info in model_class.model_fields.items():
        shape = _shape(info.annotation)
        if name in given or name in _OWN_FIELDS or shape is None:
            continue
        renamed = (m.attribute for m in info.metadata if isinstance(m, EngineName))
        attribute = next(renamed, ENGINE_NAMES.get(name, name))
        declared = output_of(info)
        scale = UNIT_SCALES.get(declared.unit, 1.0) if declared else 1.0
        for source_type, shaped in plans:
            if _has_attribute(source_type, attribute):
                shaped[shape][name] = (attribute, scale)
                break
    return tuple((index, shaped) for index, (_, shaped) in enumerate(plans))


def _has_attribute(source_type: type, attribute: str) -> bool:
    fields = getattr(source_type, "__dataclass_fields__", None)
    return attribute in fields if fields is not None else hasattr(source_type, attribute)


def _shape(annotation: Any) -> str | None:
    """``"list"``, ``"number"`` or ``"either"`` for the per-point numeric annotations; None for any other."""
    if annotation is float:
        return "number"
    arguments = set(get_args(annotation)) - {type(None)}
    if _is_float_list(annotation) or arguments == {list[float], list[list[float]]}:  # a distribution's rows
        return "list"
    if float in arguments and len(arguments) == 2 and any(_is_float_list(a) for a in arguments):
        return "either"
    return None


def _is_float_list(annotation: Any) -> bool:
    """``list[float]``, or ``list[float | None]`` (a sweep's values, null where a point lies outside validity)."""
    arguments = get_args(annotation)
    if get_origin(annotation) is not list or len(arguments) != 1:
        return False
    return set(get_args(arguments[0]) or arguments) - {type(None)} == {float}
