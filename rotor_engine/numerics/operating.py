"""Operating variables (collective, thrust, climb rate, ...) broadcast against each other.

Every analysis takes scalars or arrays and broadcasts them. A single operating point is carried as numpy
``float64`` scalars rather than 0-d arrays: the values, shape ``()`` and ufuncs are the same, and scalar
arithmetic costs about a tenth of a 0-d array's, which is most of a single-point analysis.
"""

from __future__ import annotations

import math

import numpy as np


def as_float(value):
    """``value`` as float: a numpy scalar for a single number, else a float array."""
    if isinstance(value, float | int):  # a Python or numpy scalar (np.float64 is a float)
        return np.float64(value)
    array = np.asarray(value, dtype=float)
    return array[()] if array.ndim == 0 else array


def broadcast(*values) -> tuple:
    """The values as float arrays broadcast to one shape; numpy scalars when that shape is ``()``."""
    values = [as_float(v) for v in values]
    if all(isinstance(v, np.float64) for v in values):
        return tuple(values)
    return tuple(np.broadcast_arrays(*values))


def ones_like(value):
    """1.0 in the shape of ``value``: a numpy scalar for a single point."""
    return np.ones_like(value) if isinstance(value, np.ndarray) and value.ndim else np.float64(1.0)


def positive_part(value):
    """max(value, 0) elementwise, as ``np.maximum(value, 0.0)`` (NaN stays NaN, -0.0 becomes 0.0); a single number
    without a ufunc call (about a microsecond each, most of the arithmetic of one operating point)."""
    value = as_float(value)
    if isinstance(value, np.ndarray):
        return np.maximum(value, 0.0)
    return value if value > 0.0 or value != value else np.float64(0.0)


def sqrt(value):
    """√value elementwise, as ``np.sqrt`` (correctly rounded; NaN for a negative number); a single non-negative
    number through ``math.sqrt``, without a ufunc call. (``x ** 0.5`` is not correctly rounded on a scalar.)"""
    value = as_float(value)
    if isinstance(value, np.ndarray) or not value >= 0.0:
        return np.sqrt(value)
    return np.float64(math.sqrt(value))
