"""Sweeps answered point by point.

A sweep whose structure is valid (the schema holds; its lists are within the length limit and equally long) is
answered with 200. A point outside a model's validity gets null in every per-point output, false in ``valid`` and
an entry in ``errors`` (its index, the field, the field's value there and the reason, as the 422 of that single
point says it); the engine computes the valid points only. A single operating point outside validity keeps its
422 (problem+json naming the field).

A router states each validity rule as a :class:`Check` (a mask over the operating points, cheap to compute, so it
runs before any work), calls :func:`screen`, passes the engine :meth:`Screen.select` of each operating variable,
and builds the per-point outputs with :meth:`Screen.values`, :meth:`Screen.labels` or :meth:`Screen.spread`; its
response model adds the fields of :class:`SweepValidity`, and :meth:`Screen.answer` fills them. A rule only the
solve can decide (an engine entry point's ``failures``, :class:`rotor_engine.axial.analysis.PointFailure`, masks over
the points it was given) becomes Checks by :func:`engine_checks` and is applied by :meth:`Screen.after`: the engine's
arrays still cover every point it was given, and the outputs drop the newly invalid ones.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

import numpy as np
from pydantic import Field

from rotor_engine.errors import ConvergenceError, NoSolutionError, OutsideValidityError

from . import convert
from .errors import ENGINE_TO_API_FIELD, FieldProblem, ProblemError
from .schemas.base import ResponseModel

#: Per-point answer types: a number for a single point; a list for a sweep, null at points outside validity.
PerPoint = float | list[float | None]
PerPointFlag = bool | list[bool | None]


class PointError(ResponseModel):
    """An operating point of a sweep outside a model's validity."""

    index: int = Field(description="Position of the point in the sweep, from 0 [-].")
    field: str = Field(description="Request field whose value there lies outside the model's validity.")
    value: float | None = Field(
        description="That field's value at the point, as validated [its SI unit, deg for angles]; null for a field "
        "that is not a number (a model option)."
    )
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
    title: str = "Outside model validity"
    slug: str = "outside-validity"


#: The single point's 422 title and slug of each engine error class (as service.errors answers them).
_ENGINE_PROBLEMS = {
    OutsideValidityError: ("Outside model validity", "outside-validity"),
    NoSolutionError: ("No solution", "no-solution"),
    ConvergenceError: ("Solver did not converge", "not-converged"),
}


def outside_validity(field: str, reason: str, title: str = "Outside model validity",
                     slug: str = "outside-validity") -> ProblemError:
    """The 422 of a single point outside a model's validity (as the engine's errors are answered)."""
    return ProblemError(422, title, f"{field}: {reason}", slug=slug, errors=[FieldProblem(field=field, reason=reason)])


def engine_checks(failures, values: dict[str, Any], fields: dict[str, str] | None = None) -> list[Check]:
    """Checks from an engine entry point's point failures (``parameter``, ``invalid``, ``reason``, ``error``): the
    parameter named as the request field (``fields``, else :data:`service.errors.ENGINE_TO_API_FIELD`), its values
    from ``values`` (request field → the values at the points the engine was given; NaN for a field not there)."""
    fields = fields or {}
    checks = []
    for failure in failures:
        field = fields.get(failure.parameter, ENGINE_TO_API_FIELD.get(failure.parameter, failure.parameter))
        title, slug = next((problem for kind, problem in _ENGINE_PROBLEMS.items() if issubclass(failure.error, kind)),
                           _ENGINE_PROBLEMS[OutsideValidityError])
        checks.append(Check(field, values.get(field, np.nan), failure.invalid, failure.reason, title, slug))
    return checks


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
            raise outside_validity(check.field, check.reason, check.title, check.slug)
        values = np.broadcast_to(np.asarray(check.values, dtype=float), (points,))
        fresh = invalid & valid  # a point is listed for the first rule it fails
        errors += [PointError(index=int(i), field=check.field, value=_number(values[i]), reason=check.reason)
                   for i in np.flatnonzero(fresh)]
        valid &= ~invalid
    errors.sort(key=lambda error: error.index)
    return Screen(sweep, valid, tuple(errors), valid.copy())


def _number(value) -> float | None:
    value = float(value)
    return value if math.isfinite(value) else None


@dataclass(frozen=True)
class Screen:
    """Which operating points are valid, and how the valid points' results become the answer's per-point fields."""

    sweep: bool
    valid: np.ndarray
    errors: tuple[PointError, ...]
    computed: np.ndarray | None = None  # the points the engine computes: the valid ones unless :meth:`after` says

    def __post_init__(self) -> None:
        if self.computed is None:
            object.__setattr__(self, "computed", self.valid)

    @property
    def count(self) -> int:
        """Number of points the engine computes (the length of its per-point arrays)."""
        return int(np.count_nonzero(self.computed))

    @property
    def indices(self) -> np.ndarray:
        """Positions in the sweep of the points the engine computes."""
        return np.flatnonzero(self.computed)

    def after(self, checks: Iterable[Check], dropped: bool = False) -> Screen:
        """This screen with the rules found while solving: each Check's mask (and values) over the computed points.
        A single point that fails one raises its 422; a sweep's failing points become null in the outputs.
        ``dropped``: the engine left the failing points out of its arrays (they are no longer computed)."""
        points = self.valid.size
        positions = self.indices
        widened = []
        for check in checks:
            invalid = np.zeros(points, dtype=bool)
            invalid[positions] = np.broadcast_to(np.asarray(check.invalid, dtype=bool), positions.shape)
            values = np.full(points, np.nan)
            values[positions] = np.broadcast_to(np.asarray(check.values, dtype=float), positions.shape)
            widened.append(Check(check.field, values, invalid, check.reason, check.title, check.slug))
        later = screen(points, self.sweep, widened)
        errors = tuple(sorted(self.errors + later.errors, key=lambda error: error.index))
        computed = self.computed & later.valid if dropped else self.computed
        return Screen(self.sweep, self.valid & later.valid, errors, computed)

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
        return array if self.computed.all() else array[self.computed]

    @property
    def _kept(self) -> np.ndarray:
        """Which computed points are still valid."""
        return self.valid[self.computed]

    def spread(self, items: list) -> Any:
        """Per-point JSON items of the computed points → the answer's value: the one item of a single point, or the
        sweep's list with null at the invalid points."""
        if not self.sweep:
            return items[0]
        if self.all_valid:
            return items
        out: list = [None] * len(self.valid)
        for index, item, kept in zip(self.indices.tolist(), items, self._kept.tolist(), strict=True):
            out[index] = item if kept else None
        return out

    def values(self, values, scale: float = 1.0, name: str = "result", defined=None) -> Any:
        """Engine values at the computed points (scaled) → the answer's per-point field, null at invalid points (and
        where ``defined`` is false: a quantity the model leaves undefined there); any other non-finite value is
        refused with a 422 naming the output, as :func:`service.convert.per_point` does."""
        if not self.sweep:  # one point: numbers, not arrays (this runs for every field of every answer)
            if not self.valid[0] or (defined is not None and not np.asarray(defined).flat[0]):
                return None
            return convert.per_point(values, False, scale, name)
        array = np.broadcast_to(np.asarray(values, dtype=float), (self.count,))
        keep = self._kept if defined is None else self._kept & np.broadcast_to(defined, (self.count,))
        if not keep.all():
            array = np.where(keep, array, 0.0)
        items = convert.per_point(array, True, scale, name)
        if not keep.all():
            items = [v if k else None for v, k in zip(items, keep.tolist(), strict=True)]
        return self.spread(items)

    def rows(self, values, scale: float = 1.0, name: str = "result") -> Any:
        """Engine (points × stations) values at the computed points → the answer's per-point rows (one row for a
        single point), null rows at invalid points; a non-finite value in a valid row is refused as by
        :meth:`values`."""
        array = np.asarray(values)
        if array.dtype.kind == "f" or array.dtype.kind == "i":
            kept = array[self._kept] if not self._kept.all() else array
            convert.per_point(kept, True, scale, name)  # the finiteness check
            listed = (array * scale).tolist() if scale != 1.0 else array.tolist()
        else:
            listed = array.tolist()
        return self.spread(listed)

    def labels(self, values) -> Any:
        """Engine booleans or strings at the computed points → the answer's per-point field."""
        if not self.sweep:
            return np.asarray(values).flat[0].item()
        return self.spread(np.broadcast_to(np.asarray(values), (self.count,)).tolist())

    def fields(self, result, mapping: dict[str, tuple[str, float]]) -> dict[str, Any]:
        """Answer fields from an engine result: ``{api_name: (engine_attribute, scale)}``."""
        return {name: self.values(getattr(result, attribute), scale, name)
                for name, (attribute, scale) in mapping.items()}

    def answer(self) -> dict[str, Any]:
        """The :class:`SweepValidity` fields."""
        return {"valid": self.valid.tolist() if self.sweep else True, "errors": list(self.errors)}
