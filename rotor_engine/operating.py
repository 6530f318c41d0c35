"""Operating variables (collective, thrust, climb rate, ...) broadcast against each other.

Every analysis takes scalars or arrays and broadcasts them. A single operating point is carried as numpy
``float64`` scalars rather than 0-d arrays: the values, shape ``()`` and ufuncs are the same, and scalar
arithmetic costs about a tenth of a 0-d array's, which is most of a single-point analysis.
"""

from __future__ import annotations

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
    """max(value, 0) elementwise; a single number stays a scalar (a numpy ufunc costs about a microsecond a call,
    most of the arithmetic of one operating point)."""
    return np.maximum(value, 0.0) if isinstance(value, np.ndarray) else max(value, 0.0)
