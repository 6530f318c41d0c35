"""Errors raised by the engine.

The engine knows nothing of HTTP: the service maps these to problem+json answers. Every error carries
the name of the input it concerns (``parameter``) where one can be named, so the caller can point the
user at the offending field.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np


class RotorEngineError(ValueError):
    """Base class: a request the engine cannot answer.

    Parameters
    ----------
    message
        What went wrong and why, in words an engineer understands.
    parameter
        Name of the engine argument the error concerns, if any.
    indices
        Indices of the offending operating points in a sweep, if any.
    """

    def __init__(
        self, message: str, *, parameter: str | None = None, indices: Sequence[int] | None = None
    ) -> None:
        super().__init__(message)
        self.message = message
        self.parameter = parameter
        self.indices = None if indices is None else [int(i) for i in indices]


class OutsideValidityError(RotorEngineError):
    """The inputs lie outside the range where the requested model holds."""


class ConvergenceError(RotorEngineError):
    """An iterative solver did not reach its tolerance."""

    def __init__(self, message: str, *, iterations: int, residual: float, **kwargs) -> None:
        super().__init__(f"{message} (after {iterations} iterations, residual {residual:.3g})", **kwargs)
        self.iterations = iterations
        self.residual = residual


class NoSolutionError(RotorEngineError):
    """The equations have no solution for these inputs (e.g. a thrust out of reach)."""


def offending_indices(mask: np.ndarray, limit: int = 10) -> list[int]:
    """Flat indices where ``mask`` is true, at most ``limit`` of them (for error messages)."""
    return [int(i) for i in np.flatnonzero(np.ravel(mask))[:limit]]


def require(condition: np.ndarray | bool, error: type[RotorEngineError], message: str, **kwargs) -> None:
    """Raise ``error`` naming the offending points unless ``condition`` holds everywhere."""
    if isinstance(condition, bool | np.bool_):  # a single operating point
        if not condition:
            raise error(message, **kwargs)
        return
    condition = np.asarray(condition)
    if not condition.all():
        bad = offending_indices(~condition)
        where = f" at operating point(s) {bad}" if condition.ndim else ""
        raise error(message + where, indices=bad if condition.ndim else None, **kwargs)
