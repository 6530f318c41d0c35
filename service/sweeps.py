"""Sweeps answered point by point.

A sweep whose structure is valid (the schema holds; its lists are within the length limit and equally long) is
answered with 200. A point outside a model's validity gets null in every per-point output, false in ``valid`` and
an entry in ``errors`` (its index, the field, the field's value there and the reason, as the 422 of that single
point says it); the engine computes the valid points only. A single operating point outside validity keeps its
422 (problem+json naming the field).

A router states each validity rule as a :class:`Check` (a mask over the operating points, cheap to compute, so it
runs before any work), calls :func:`screen`, passes the engine :meth:`Screen.select` of each operating variable,
and builds the per-point outputs with :meth:`Screen.values`, :meth:`Screen.labels` or :meth:`Screen.spread`; its
response model adds the fields of :class:`SweepValidity`, and :meth:`Screen.answer` fills them.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

import numpy as np
from pydantic import Field

from . import convert
from .errors import FieldProblem, ProblemError
from .schemas.base import ResponseModel

#: Per-point answer types: a number for a single point; a list for a sweep, null at points outside validity.
PerPoint = float | list[float | None]
PerPointFlag = bool | list[bool | None]


class PointError(ResponseModel):
    """An operating point of a sweep outside a model's validity."""

    index: int = Field(description="Position of the point in the sweep, from 0 [-].")
    field: str = Field(description="Request field whose value there lies outside the model's validity.")
    value: float = Field(description="That field's value at the point, as validated [its SI unit, deg for angles].")
    reason: str = Field(description="Why, as the 422 of that single point says it.")


class SweepValidity(ResponseModel):
    """The answer fields that say which operating points lie within the model's validity (a mixin)."""

    valid: PerPointFlag = Field(
        description="Whether each operating point lies within the model's validity [-]; where it does not, every "
        "per-point output is null and errors says why (a single point outside validity is a 422 instead)."
    )
    errors: list[PointError] = Field(
        description="Each operating point outside the model's validity and why, in point order (empty when none)."
    )


@dataclass(frozen=True)
class Check:
    """One validity rule: ``invalid`` marks the points where it fails (broadcast over the sweep), ``values`` are the
    named request field's values there, ``reason`` is what the 422 says."""

    field: str
    values: Any
    invalid: Any
    reason: str


def outside_validity(field: str, reason: str) -> ProblemError:
    """The 422 of a single point outside a model's validity (as the engine's errors are answered)."""
    return ProblemError(
        422, "Outside model validity", f"{field}: {reason}", slug="outside-validity",
        errors=[FieldProblem(field=field, reason=reason)],
    )


def screen(points: int, sweep: bool, checks: Iterable[Check] = ()) -> Screen:
    """Apply the checks to the operating points: a single point that fails one raises its 422; a sweep's failing
    points are recorded."""
    valid = np.ones(points, dtype=bool)
    errors: list[PointError] = []
    for check in checks:
        invalid = np.broadcast_to(np.asarray(check.invalid, dtype=bool), (points,))
        if not invalid.any():
            continue
        if not sweep:
            raise outside_validity(check.field, check.reason)
        values = np.broadcast_to(np.asarray(check.values, dtype=float), (points,))
        errors += [PointError(index=int(i), field=check.field, value=float(values[i]), reason=check.reason)
                   for i in np.flatnonzero(invalid)]
        valid &= ~invalid
    errors.sort(key=lambda error: error.index)
    return Screen(sweep, valid, tuple(errors))


@dataclass(frozen=True)
class Screen:
    """Which operating points are valid, and how the valid points' results become the answer's per-point fields."""

    sweep: bool
    valid: np.ndarray
    errors: tuple[PointError, ...]

    @property
    def count(self) -> int:
        """Number of valid points (the length of the engine's per-point arrays)."""
        return int(np.count_nonzero(self.valid))

    @property
    def all_valid(self) -> bool:
        """Whether every operating point is valid."""
        return bool(self.valid.all())

    def select(self, value):
        """An operating variable at the valid points: a list becomes the array of its valid entries, a number
        stays a number."""
        if not isinstance(value, list):
            return value
        array = np.asarray(value, dtype=float)
        return array if self.all_valid else array[self.valid]

    def spread(self, items: list) -> Any:
        """Per-point JSON items of the valid points → the answer's value: the one item of a single point, or the
        sweep's list with null at the invalid points."""
        if not self.sweep:
            return items[0]
        if self.all_valid:
            return items
        out: list = [None] * len(self.valid)
        for index, item in zip(np.flatnonzero(self.valid).tolist(), items, strict=True):
            out[index] = item
        return out

    def values(self, values, scale: float = 1.0, name: str = "result") -> Any:
        """Engine values at the valid points (scaled) → the answer's per-point field; a non-finite value is refused
        with a 422 naming the output, as :func:`service.convert.per_point` does."""
        if not self.sweep:
            return convert.per_point(values, False, scale, name)
        return self.spread(convert.per_point(np.broadcast_to(values, (self.count,)), True, scale, name))

    def labels(self, values) -> Any:
        """Engine booleans or strings at the valid points → the answer's per-point field."""
        return self.spread(np.broadcast_to(np.asarray(values), (self.count,)).tolist())

    def fields(self, result, mapping: dict[str, tuple[str, float]]) -> dict[str, Any]:
        """Answer fields from an engine result: ``{api_name: (engine_attribute, scale)}``."""
        return {name: self.values(getattr(result, attribute), scale, name)
                for name, (attribute, scale) in mapping.items()}

    def answer(self) -> dict[str, Any]:
        """The :class:`SweepValidity` fields."""
        return {"valid": self.valid.tolist() if self.sweep else True, "errors": list(self.errors)}
