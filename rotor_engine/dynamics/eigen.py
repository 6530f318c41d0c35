"""One eigen-solution type for every stability analysis (notes ch. 3, 5, 6).

Conventions (``docs/physics/flap-dynamics.md``, ``docs/physics/aeroelastic-stability.md``): time is ψ = Ωt, so
eigenvalues s are per rev; the dimensional root is sΩ [1/s] and the frequency Im(s)Ω/(2π) [Hz]. σ = Re s > 0 is
unstable; the damping ratio is ζ_d = −σ/|s| (positive means stable); |σ| < :data:`NEUTRAL_BAND` counts as neutral
(stable).
Constant-coefficient systems M q″ + C q′ + K q = 0 use the first-order state x = (q, q′) and
A = [[0, I], [−M⁻¹K, −M⁻¹C]].
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg

#: |Re s| below this is neutral, not unstable [per rev].
NEUTRAL_BAND = 1e-10


@dataclass(frozen=True)
class EigenSolution:
    """One mode of a linear system.

    Attributes
    ----------
    real : float
        σ = Re s [per rev]; positive is unstable.
    imag : float
        Im s [per rev].
    frequency : float or None
        |Im s| Ω / (2π) [Hz] where the rotor speed Ω is known, else None.
    damping_ratio : float
        ζ_d = −σ/|s| [-] (positive is stable; NaN for s = 0).
    stable : bool
        σ < NEUTRAL_BAND.
    mode : dict[str, complex]
        The eigenvector's degree-of-freedom components, scaled so that the largest is 1 (real).
    shares : dict[str, float]
        Each degree of freedom's share |v_i| / Σ|v_j| [-].
    label : str
        The degree of freedom with the largest share.
    """

    real: float
    imag: float
    frequency: float | None
    damping_ratio: float
    stable: bool
    mode: dict[str, complex]
    shares: dict[str, float]
    label: str


def eigen_solution(s: complex, vector, dofs: tuple[str, ...], omega: float | None = None) -> EigenSolution:
    """The :class:`EigenSolution` of eigenvalue ``s`` [per rev] with displacement components ``vector``
    (one per name in ``dofs``); ``omega`` is the rotor speed [rad/s] if known."""
    v = np.asarray(vector, dtype=complex)[: len(dofs)]
    magnitude = np.abs(v)
    largest = int(np.argmax(magnitude))
    v = v / v[largest] if magnitude[largest] > 0 else v
    total = float(np.sum(np.abs(v)))
    shares = {d: (float(abs(c)) / total if total > 0 else 0.0) for d, c in zip(dofs, v, strict=True)}
    modulus = abs(s)
    return EigenSolution(
        real=float(s.real), imag=float(s.imag),
        frequency=None if omega is None else abs(float(s.imag)) * omega / (2.0 * np.pi),
        damping_ratio=float(-s.real / modulus) if modulus > 0 else float("nan"),
        stable=bool(s.real < NEUTRAL_BAND),
        mode={d: complex(c) for d, c in zip(dofs, v, strict=True)}, shares=shares,
        label=dofs[largest],
    )


def state_matrix(mass, damping, stiffness) -> np.ndarray:
    """A = [[0, I], [−M⁻¹K, −M⁻¹C]] of M q″ + C q′ + K q = 0 (``docs/physics/aeroelastic-stability.md`` §1).

    Parameters
    ----------
    mass, damping, stiffness : array_like
        n × n each, or stacks of shape (..., n, n) broadcast together (a sweep in one call); real, or complex
        (Theodorsen's function) [per rev units].

    Returns
    -------
    ndarray, shape (..., 2n, 2n)
        The state matrix of each system [per rev].
    """
    m, c, k = np.broadcast_arrays(*(np.atleast_2d(np.asarray(x)) for x in (mass, damping, stiffness)))
    n = m.shape[-1]
    lower = -np.linalg.solve(m, np.concatenate([k, c], axis=-1))
    upper = np.broadcast_to(np.hstack([np.zeros((n, n)), np.eye(n)]), lower.shape)
    return np.concatenate([upper, lower], axis=-2)


def modes(mass, damping, stiffness, dofs: tuple[str, ...], omega: float | None = None) -> list[EigenSolution]:
    """All 2n modes of M q″ + C q′ + K q = 0 by ``scipy.linalg.eig`` on the state matrix, sorted by
    decreasing real part (least stable first), then by imaginary part."""
    values, vectors = scipy.linalg.eig(state_matrix(mass, damping, stiffness))
    order = np.lexsort((-values.imag, -values.real))
    return [eigen_solution(complex(values[i]), vectors[:, i], dofs, omega) for i in order]
