"""Operating variables (collective, thrust, climb rate, ...) broadcast against each other.

Every analysis takes scalars or arrays and broadcasts them. A single operating point is carried as numpy
``float64`` scalars rather than 0-d arrays: the values, shape ``()`` and ufuncs are the same, and scalar
arithmetic costs about a tenth of a 0-d array's, which is most of a single-point analysis.
"""

from __future__ import annotations

import numpy as np


def broadcast(*values) -> tuple:
    """The values as float arrays broadcast to one shape; numpy scalars when that shape is ``()``."""
    arrays = [np.asarray(v, dtype=float) for v in values]
    if all(a.ndim == 0 for a in arrays):
        return tuple(a[()] for a in arrays)
    return tuple(np.broadcast_arrays(*arrays))
