"""CSV renderings of an answer: one row per operating point, or one of its blocks of lists (``?table=NAME``).

What is a point, a constant or a block follows from the response model's annotations (:class:`Shape`): a field
typed "a value, or a list of them" (``float | list[float]``, ``PerPoint``) holds one value per operating point; a
nested answer block is flattened into dotted columns (``planes.hub.angle``); a block whose every field is a list
(a spanwise distribution, the ψ × x maps, the V–g data) is a table of its own. An answer with no per-point field
but lists at its top level (the induced-velocity curve, an optimum rotor's stations) has one row per list entry.
Where a model has per-point fields, the table holds those only (values that hold for every point, the air or the
solidity, stay in the JSON), so a single point and a sweep have the same columns; a model without any (a
performance summary, a flutter analysis) gives one row of all its values. Headers read ``name [unit]`` from the
answer's own ``units`` map (its ``?units=`` system).
"""

from __future__ import annotations

import csv
import io
import re
import types
from collections.abc import Iterator
from dataclasses import dataclass
from functools import cache
from typing import Annotated, Any, Union, get_args, get_origin

import numpy as np
from pydantic import BaseModel

from .units import SI_ONLY_BLOCKS

#: Answer fields that are not results of a point: metadata, inputs for other endpoints, the per-point errors
#: (they become the ``error`` column).
_NOT_RESULTS = frozenset({"units", "models", "warnings", "errors"} | SI_ONLY_BLOCKS)
#: Prose that describes the model rather than a point; skipped unless the model declares it per point.
_PROSE = frozenset({"conventions", "branch", "assumptions"})
_INDEX = re.compile(r"\.\d+(?=\.|$)")


@dataclass(frozen=True)
class Shape:
    """The layout of a response model's answers."""

    points: frozenset[str]  #: dotted paths holding one value per operating point (a list for a sweep)
    markers: tuple[str, ...]  #: top-level fields whose being a list makes the answer a sweep
    tables: tuple[str, ...]  #: top-level blocks of lists, each a CSV of its own


class TableMissing(LookupError):
    """The asked table is null in this answer."""


def _variants(annotation: Any) -> list[Any]:
    """The non-null members of an annotation's union (``Annotated`` unwrapped)."""
    origin = get_origin(annotation)
    if origin is Annotated:
        return _variants(get_args(annotation)[0])
    if origin in (Union, types.UnionType):
        return [variant for member in get_args(annotation) for variant in _variants(member)]
    return [] if annotation is type(None) else [annotation]


def _is_list(annotation: Any) -> bool:
    return get_origin(annotation) is list


def _is_model(annotation: Any) -> bool:
    return isinstance(annotation, type) and issubclass(annotation, BaseModel)


def _is_block_of_lists(model: type[BaseModel]) -> bool:
    return all(all(map(_is_list, _variants(info.annotation))) for info in model.model_fields.values())


def _scalar_list(annotation: Any) -> bool:
    return _is_list(annotation) and not any(_is_list(v) or _is_model(v) for v in _variants(get_args(annotation)[0]))


@cache
def shape_of(model: type[BaseModel]) -> Shape:
    """The :class:`Shape` of a response model's answers, read from its field annotations."""
    points, markers, tables, series = set(), [], [], []

    def walk(cls: type[BaseModel], prefix: str) -> None:
        for name, info in cls.model_fields.items():
            path, variants = prefix + name, _variants(info.annotation)
            models = [v for v in variants if _is_model(v)]
            if len(variants) > 1 and any(map(_is_list, variants)):  # a value, or a list of them: per point
                points.add(path)
                if not prefix and not all(map(_is_list, variants)):
                    markers.append(path)
                if not prefix and models and _is_block_of_lists(models[0]):
                    tables.append(path)
            elif len(variants) == 1 and models:
                if not prefix and _is_block_of_lists(models[0]):
                    tables.append(path)
                walk(models[0], f"{path}.")
            elif not prefix and len(variants) == 1 and _scalar_list(variants[0]) and name not in _NOT_RESULTS | _PROSE:
                series.append(path)

    walk(model, "")
    if not markers:  # a curve or a set of stations: each top-level list entry is a row
        points, markers = set(series), series
    return Shape(frozenset(points), tuple(markers), tuple(tables))


def point_count(answer: dict, shape: Shape) -> int | None:
    """The number of operating points of a sweep answer; None for a single point."""
    for name in shape.markers:
        if isinstance(value := answer.get(name), list):
            return len(value)
    return None


def _leaves(answer: dict, shape: Shape, prefix: str = "") -> Iterator[tuple[str, Any]]:
    """The answer's result fields as (dotted path, value), nested blocks walked, tables left out."""
    for key, value in answer.items():
        path = prefix + key
        if not prefix and (key in _NOT_RESULTS or key in shape.tables or (key in _PROSE and key not in shape.points)):
            continue
        if isinstance(value, dict) and path not in shape.points:
            yield from _leaves(value, shape, f"{path}.")
        else:
            yield path, value


def _flatten(path: str, value: Any, row: dict[str, Any]) -> None:
    """One cell per scalar: blocks as dotted columns, lists of numbers or blocks by index, lists of text joined."""
    if isinstance(value, dict):
        for key, item in value.items():
            _flatten(f"{path}.{key}", item, row)
    elif isinstance(value, list):
        if value and all(isinstance(item, str) for item in value):
            row[path] = "; ".join(value)
        else:
            for index, item in enumerate(value):
                _flatten(f"{path}.{index}", item, row)
    else:
        row[path] = value


def point_rows(answer: dict, shape: Shape) -> list[dict[str, Any]]:
    """One row per operating point: column → value (an ``error`` column with the sweep's per-point errors)."""
    count = point_count(answer, shape)
    leaves = [(path, value, count is not None and isinstance(value, list))
              for path, value in _leaves(answer, shape) if not shape.markers or path in shape.points]
    rows = []
    for index in range(1 if count is None else count):
        row: dict[str, Any] = {}
        for path, value, per_point in leaves:
            item = value[index] if per_point else value
            if isinstance(item, dict | list):
                _flatten(path, item, row)
            else:
                row[path] = item
        rows.append(row)
    for error in answer.get("errors") or ():
        if isinstance(error, dict) and isinstance(error.get("index"), int) and error["index"] < len(rows):
            rows[error["index"]]["error"] = f"{error.get('field')}: {error.get('reason')}"
    return rows


def table_rows(answer: dict, shape: Shape, name: str) -> list[dict[str, Any]]:
    """The block ``name`` in long form: one row per entry of its deepest lists (a station, a ψ × x cell), the
    shallower lists repeated along it, and a ``point`` column for a sweep."""
    block = answer.get(name)
    if block is None:
        raise TableMissing(name)
    count = point_count(answer, shape)
    if count is None:
        blocks: list[tuple[int | None, Any]] = [(None, block)]
    elif name in shape.points:  # one block per point
        blocks = list(enumerate(block))
    else:  # one block whose per-point fields are lists over the points
        blocks = [
            (index, {key: value[index] if f"{name}.{key}" in shape.points and isinstance(value, list) else value
                     for key, value in block.items()})
            for index in range(count)
        ]
    rows = []
    for index, one in blocks:
        if one is not None:
            rows += [{"point": index, **row} if index is not None else row for row in _long(one)]
    return rows


def _columns(block: Any, path: str, columns: dict[str, np.ndarray]) -> None:
    if isinstance(block, dict):
        for key, value in block.items():
            _columns(value, f"{path}{key}.", columns)
    elif isinstance(block, list) and block and all(isinstance(item, dict) for item in block):
        for index, item in enumerate(block):
            _columns(item, f"{path}{index}.", columns)
    elif block is not None:
        columns[path.rstrip(".")] = np.array(block, dtype=object)


def _long(block: dict) -> list[dict[str, Any]]:
    """A block of lists as rows: the deepest lists give the rows, shallower ones broadcast along their leading axes
    (a row's azimuth beside each of its stations)."""
    columns: dict[str, np.ndarray] = {}
    _columns(block, "", columns)
    if not columns:
        return []
    shape = max((array.shape for array in columns.values()), key=len)
    spread = {
        name: np.broadcast_to(array.reshape(array.shape + (1,) * (len(shape) - array.ndim)), shape).ravel()
        for name, array in columns.items()
        if array.shape == shape[: array.ndim]
    }
    return [dict(zip(spread, values, strict=True)) for values in zip(*spread.values(), strict=True)]


def _cell(value: Any) -> Any:
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    return value  # numbers as Python writes them: the shortest text that reads back to the same float, as JSON


class _Units:
    """Unit lookup in an answer's ``units`` map, list indices ignored and ``*`` matching one path segment."""

    def __init__(self, units: dict[str, str], prefix: str) -> None:
        self.units, self.prefix = units, prefix
        self.patterns = [(re.compile("^" + re.escape(key).replace(r"\*", r"[^.]+") + "$"), unit)
                         for key, unit in units.items() if "*" in key]

    def header(self, column: str) -> str:
        key = _INDEX.sub("", self.prefix + column)
        unit = self.units.get(key) or next((unit for pattern, unit in self.patterns if pattern.match(key)), None)
        return f"{column} [{unit}]" if unit else column


def to_csv(rows: list[dict[str, Any]], units: dict[str, str], prefix: str = "") -> str:
    """RFC 4180 CSV of ``rows``: a header of every column in first-seen order, ``name [unit]`` where the units map
    (keys under ``prefix`` for a table) gives one; null as an empty cell, booleans as true/false."""
    columns = list(dict.fromkeys(column for row in rows for column in row))
    buffer = io.StringIO()
    writer = csv.writer(buffer)
    headers = _Units(units, prefix)
    writer.writerow(headers.header(column) for column in columns)
    writer.writerows([_cell(row.get(column)) for column in columns] for row in rows)
    return buffer.getvalue()


def render(answer: dict, model: type[BaseModel], table: str | None = None) -> str:
    """The CSV of an answer of ``model``: its points, or its block ``table``."""
    shape = shape_of(model)
    units = answer.get("units") or {}
    if table is None:
        return to_csv(point_rows(answer, shape), units)
    return to_csv(table_rows(answer, shape, table), units, f"{table}.")
