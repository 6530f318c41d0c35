"""Azimuth harmonics: the uniform azimuth grid, the real Fourier basis and Fourier–Galerkin projection of
periodic functions of the azimuth ψ (notes §2.12.1; ``docs/physics/forward-bet.md`` §2.12.1).

A periodic function with H harmonics is stored as its coefficient vector::

    f(ψ) = f₀ + Σ_{k=1..H} (f_kc cos kψ + f_ks sin kψ),    coefficients (f₀, f_1c, f_1s, f_2c, f_2s, ...)

sampled on ψ_j = 2πj/N, j = 0…N−1. The trapezoid rule ⟨g⟩ = (1/N)Σ_j g(ψ_j) is exact for every trigonometric
polynomial of degree below N, so with N ≥ 4H + 4 the Galerkin products of a basis function, a test function and a
coefficient with up to 2H + 3 harmonics are integrated exactly.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from ..errors import OutsideValidityError

#: Fewest azimuth points per harmonic the Galerkin projection accepts: N ≥ 4H + 4.
POINTS_PER_HARMONIC = 4
EXTRA_POINTS = 4


@dataclass(frozen=True)
class FourierBasis:
    """The real Fourier basis of H harmonics sampled on N uniform azimuths (read-only arrays).

    Attributes
    ----------
    harmonics : int
        H [-].
    azimuth : ndarray, shape (N,)
        ψ_j = 2πj/N [rad], ψ = 0 downwind.
    values, first, second : ndarray, shape (N, 2H + 1)
        φ_k(ψ_j), φ_k′(ψ_j), φ_k″(ψ_j) of the basis (1, cos ψ, sin ψ, cos 2ψ, sin 2ψ, ...); ′ = d/dψ.
    projection : ndarray, shape (2H + 1, N)
        Test functions times the trapezoid weight, φ_k(ψ_j)/N: ``projection @ g`` is (⟨g⟩, ⟨g cos ψ⟩, ...).
    orders : ndarray, shape (2H + 1,)
        Harmonic order k of each basis function (0, 1, 1, 2, 2, ...).
    sin, cos : ndarray, shape (N,)
        sin ψ_j and cos ψ_j [-].
    norms : ndarray, shape (2H + 1,)
        ⟨φ_k²⟩: 1 for the constant, ½ for the others [-].
    """

    harmonics: int
    azimuth: np.ndarray
    values: np.ndarray
    first: np.ndarray
    second: np.ndarray
    projection: np.ndarray
    orders: np.ndarray
    sin: np.ndarray
    cos: np.ndarray
    norms: np.ndarray

    @property
    def size(self) -> int:
        """Number of coefficients 2H + 1 [-]."""
        return 2 * self.harmonics + 1

    @property
    def points(self) -> int:
        """Number of azimuth points N [-]."""
        return self.azimuth.size


def _read_only(*arrays: np.ndarray) -> None:
    for array in arrays:
        array.setflags(write=False)


@lru_cache(maxsize=32)
def fourier_basis(harmonics: int, azimuth_points: int) -> FourierBasis:
    """The Fourier basis of ``harmonics`` harmonics on ``azimuth_points`` uniform azimuths (memoised; the arrays
    are read-only, so the cache changes nothing but speed).

    Parameters
    ----------
    harmonics : int
        H ≥ 1 [-].
    azimuth_points : int
        N ≥ 4H + 4 [-] (the trapezoid rule is then exact for the Galerkin products, notes §2.12.1).

    Raises
    ------
    OutsideValidityError
        H < 1 or N < 4H + 4.
    """
    if isinstance(harmonics, bool) or not isinstance(harmonics, int | np.integer) or harmonics < 1:
        raise OutsideValidityError("harmonics must be an integer >= 1", parameter="harmonics")
    needed = POINTS_PER_HARMONIC * harmonics + EXTRA_POINTS
    if isinstance(azimuth_points, bool) or not isinstance(azimuth_points, int | np.integer) \
            or azimuth_points < needed:
        raise OutsideValidityError(f"azimuth_points must be an integer >= 4H + 4 = {needed} for H = {harmonics} "
                                   "harmonics", parameter="azimuth_points")
    psi = 2.0 * np.pi * np.arange(azimuth_points) / azimuth_points  # ψ_j = 2πj/N
    orders = np.concatenate(([0], np.repeat(np.arange(1, harmonics + 1), 2)))
    angle = orders[None, :] * psi[:, None]
    is_cos = np.zeros(orders.size, dtype=bool)
    is_cos[1::2] = True
    is_sin = ~is_cos
    is_sin[0] = False
    values = np.where(is_sin, np.sin(angle), np.cos(angle))  # 1, cos kψ, sin kψ
    first = orders * np.where(is_sin, np.cos(angle), -np.sin(angle))  # (cos kψ)′ = −k sin kψ, (sin kψ)′ = k cos kψ
    second = -(orders**2) * values  # φ″ = −k²φ
    projection = np.ascontiguousarray(values.T) / azimuth_points  # trapezoid weight 1/N
    sin, cos = np.sin(psi), np.cos(psi)
    norms = np.where(orders == 0, 1.0, 0.5)  # ⟨φ_k²⟩
    _read_only(psi, values, first, second, projection, orders, sin, cos, norms)
    return FourierBasis(int(harmonics), psi, values, first, second, projection, orders, sin, cos, norms)


def synthesize(basis: FourierBasis, coefficients: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """f, f′ and f″ on the basis' azimuths of functions given by their Fourier coefficients.

    Parameters
    ----------
    basis : FourierBasis
        Basis and grid.
    coefficients : ndarray, shape (..., 2H + 1)
        (f₀, f_1c, f_1s, ...) [unit of f].

    Returns
    -------
    tuple of ndarray, shape (..., N)
        f(ψ_j), f′(ψ_j), f″(ψ_j) [unit of f, per rad, per rad²].
    """
    coefficients = np.asarray(coefficients, dtype=float)
    return coefficients @ basis.values.T, coefficients @ basis.first.T, coefficients @ basis.second.T


def evaluate(basis: FourierBasis, coefficients: np.ndarray, azimuth) -> tuple[np.ndarray, np.ndarray]:
    """f(ψ) = f₀ + Σ_k(f_kc cos kψ + f_ks sin kψ) and f′(ψ) at arbitrary azimuths.

    Parameters
    ----------
    basis : FourierBasis
        Basis (its harmonic count H).
    coefficients : ndarray, shape (..., 2H + 1)
        (f₀, f_1c, f_1s, ...) [unit of f].
    azimuth : array_like
        ψ [rad], broadcast against the leading axes of ``coefficients``.

    Returns
    -------
    tuple of ndarray
        f(ψ) [unit of f] and f′(ψ) [per rad].
    """
    coefficients = np.asarray(coefficients, dtype=float)
    angle = np.asarray(azimuth, dtype=float)[..., None] * basis.orders[1::2]  # kψ, k = 1…H
    c, s = np.cos(angle), np.sin(angle)
    a, b = coefficients[..., 1::2], coefficients[..., 2::2]
    value = coefficients[..., 0] + (a * c + b * s).sum(-1)  # f = f₀ + Σ(f_kc cos kψ + f_ks sin kψ)
    slope = (basis.orders[1::2] * (b * c - a * s)).sum(-1)  # f′ = Σ k(f_ks cos kψ − f_kc sin kψ)
    return value, slope


def galerkin_operator(basis: FourierBasis, damping: np.ndarray, stiffness: np.ndarray,
                      constant_stiffness=0.0) -> np.ndarray:
    """Galerkin matrix of the periodic operator L[f] = f″ + C(ψ)f′ + (K₀ + K(ψ))f, shape (..., 2H + 1, 2H + 1).

    Entry (k, l) is ⟨φ_k L[φ_l]⟩ on the trapezoid rule, so ``operator @ coefficients`` equals
    ``projection @ L[f]`` (notes §2.12.1; ``docs/physics/forward-bet.md``).

    Parameters
    ----------
    basis : FourierBasis
        Basis and grid.
    damping : ndarray, shape (..., N)
        C(ψ_j) [-].
    stiffness : ndarray, shape (..., N)
        K(ψ_j) [-].
    constant_stiffness : float or ndarray, shape (...)
        K₀ [-] (e.g. ν_β²), added on the diagonal: ⟨φ_k φ_l⟩ is diagonal.
    """
    trial = np.asarray(damping, dtype=float)[..., :, None] * basis.first  # C φ′ + K φ at each azimuth
    trial += np.asarray(stiffness, dtype=float)[..., :, None] * basis.values
    matrix = basis.projection @ trial  # stacked small products (no large, threaded BLAS call)
    diagonal = matrix.reshape(matrix.shape[:-2] + (-1,))[..., ::basis.size + 1]  # a view: the product is contiguous
    diagonal += (np.asarray(constant_stiffness, dtype=float)[..., None] - basis.orders**2) * basis.norms  # φ″ = −k²φ
    return matrix
