"""Glauert's momentum inflow in forward flight (notes §2.8–2.9; ``docs/physics/forward-performance.md``).

The ideal inflow λ′ of the disk solves::

    λ′ = λ_c + C_T / (2√(μ² + λ′²)),    λ_c = μ tan α   (α positive nose-down)

and the induced part is scaled by the induced-power factor κ: λ_i = κ(λ′ − λ_c), λ = λ_c + λ_i, so the induced
power is κ times the ideal one at every μ. The equation is solved by a vectorised Newton iteration where its root is
unique (μ > 0.43869√C_T or λ_c ≥ 0); below that bound in descent (λ_c < 0) all real roots of the equivalent quartic
(λ′ − λ_c)²(λ′² + μ²) = C_T²/4 with λ′ > λ_c are returned, the largest first.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import OutsideValidityError
from .linear import wake_skew_angle

#: Uniqueness bound: f′ > 0 for every λ′ exactly when μ > UNIQUENESS_BOUND·√C_T, (3√3)^(−1/2) = 0.43869.
UNIQUENESS_BOUND = 1.0 / np.sqrt(3.0 * np.sqrt(3.0))
#: Newton stops when the step |Δλ′| falls below this [-].
NEWTON_TOLERANCE = 1e-13
#: Newton step limit.
NEWTON_MAX_ITERATIONS = 50
#: Most momentum roots the forward-flight equation can have (f′ vanishes at most twice).
MAX_ROOTS = 3
#: Warning codes.
MOMENTUM_NONUNIQUE = "momentum_nonunique"
WAKE_SKEW_ABOVE_90 = "wake_skew_above_90"
NOT_CONVERGED = "not_converged"


@dataclass(frozen=True)
class GlauertInflow:
    """Momentum inflow of a rotor in forward flight (notes §2.8–2.9).

    Attributes
    ----------
    inflow_ratio : ndarray or float
        Total inflow λ = λ_c + λ_i, positive down [-] (primary root: the largest).
    induced_inflow_ratio : ndarray or float
        Induced inflow λ_i = κ(λ′ − λ_c) [-].
    wake_skew : ndarray or float
        Wake skew angle χ = atan2(μ, λ) [rad].
    roots : tuple of float, or ndarray
        Every momentum root λ (κ applied), largest first. Scalar input: a tuple (one entry where the root is unique).
        Array input: shape ``shape + (n,)``, n the largest root count of the sweep, padded with NaN.
    converged : ndarray of bool or bool
        Newton met |Δλ′| < 1e-13 (always True at points solved by the quartic).
    iterations : int
        Newton iterations of the slowest point (0 if every point was solved by the quartic).
    residual : ndarray or float
        |λ′ − λ_c − C_T/(2√(μ² + λ′²))| at the primary root [-].
    warnings : tuple of str
        ``momentum_nonunique`` (several roots at some point), ``wake_skew_above_90`` (χ > 90°, λ < 0),
        ``not_converged``.
    """

    inflow_ratio: np.ndarray | float
    induced_inflow_ratio: np.ndarray | float
    wake_skew: np.ndarray | float
    roots: tuple[float, ...] | np.ndarray
    converged: np.ndarray | bool
    iterations: int
    residual: np.ndarray | float
    warnings: tuple[str, ...]


def _residual(lam_ideal, ct, mu, lam_c):
    """f(λ′) = λ′ − λ_c − C_T/(2√(μ² + λ′²)), Eq. (G1) of docs/physics/forward-performance.md."""
    return lam_ideal - lam_c - ct / (2.0 * np.sqrt(mu**2 + lam_ideal**2))


def _newton(ct, mu, lam_c):
    """Vectorised Newton on f from λ′ = max(λ_h, λ_c + λ_h); steps below λ_c are halved back (the root lies above)."""
    lam_h = np.sqrt(ct / 2.0)  # hover inflow, Eq. (1.1.9)
    lam = np.maximum(lam_h, lam_c + lam_h)
    done = np.zeros(lam.shape, dtype=bool)
    iterations = 0
    for iterations in range(1, NEWTON_MAX_ITERATIONS + 1):
        s = np.sqrt(mu**2 + lam**2)
        f = lam - lam_c - ct / (2.0 * s)  # f = λ′ − λ_c − C_T/(2s)
        df = 1.0 + ct * lam / (2.0 * s**3)  # f′ = 1 + C_Tλ′/(2s³)
        step = np.where(done, 0.0, f / df)
        trial = lam - step
        lam = np.where(trial > lam_c, trial, 0.5 * (lam + lam_c))  # keep λ′ > λ_c
        done |= np.abs(step) < NEWTON_TOLERANCE
        if done.all():
            break
    return lam, done, iterations


def _quartic_roots(ct: np.ndarray, mu: np.ndarray, lam_c: np.ndarray) -> np.ndarray:
    """Real roots λ′ > λ_c of (λ′ − λ_c)²(λ′² + μ²) = C_T²/4 per point, descending, NaN-padded to MAX_ROOTS.

    The eigenvalues of the quartic's companion matrix (what ``numpy.roots`` computes), batched over the points,
    then polished by Newton on f where that lowers |f| (a double root stays as found).
    """
    companion = np.zeros(ct.shape + (4, 4))
    companion[..., 0, :] = -np.stack(  # expanded (λ′ − λ_c)²(λ′² + μ²) − C_T²/4, monic
        [-2.0 * lam_c, lam_c**2 + mu**2, -2.0 * lam_c * mu**2, lam_c**2 * mu**2 - ct**2 / 4.0], axis=-1)
    companion[..., 1, 0] = companion[..., 2, 1] = companion[..., 3, 2] = 1.0
    eigenvalues = np.linalg.eigvals(companion)
    scale = np.maximum(np.abs(lam_c), np.sqrt(ct / 2.0))[..., None]
    roots = np.real(eigenvalues)
    ct, mu, lam_c = ct[..., None], mu[..., None], lam_c[..., None]
    valid = (np.abs(np.imag(eigenvalues)) <= 1e-7 * scale) & (roots > lam_c)
    roots = np.where(valid, roots, lam_c + 2.0 * scale)  # a harmless stand-in (s > 0) while polishing
    for _ in range(3):  # Newton polish on f, kept only where it lowers |f|
        s = np.sqrt(mu**2 + roots**2)
        df = 1.0 + ct * roots / (2.0 * s**3)
        safe = np.abs(df) > 1e-300
        trial = roots - _residual(roots, ct, mu, lam_c) / np.where(safe, df, 1.0)
        better = safe & (trial > lam_c) & (np.abs(_residual(trial, ct, mu, lam_c))
                                            < np.abs(_residual(roots, ct, mu, lam_c)))
        roots = np.where(better, trial, roots)
    roots = -np.sort(-np.where(valid, roots, np.nan), axis=-1)  # descending, NaN last
    twin = np.zeros(roots.shape, dtype=bool)
    twin[..., 1:] = np.abs(np.diff(roots, axis=-1)) < 1e-12 * scale  # a double root found twice
    roots = -np.sort(-np.where(twin, np.nan, roots), axis=-1)
    return roots[..., :MAX_ROOTS]


def _validated(thrust_coefficient, advance_ratio, disk_angle, induced_power_factor):
    ct, mu, alpha = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in
                                          (thrust_coefficient, advance_ratio, disk_angle)))
    if not np.all(np.isfinite(ct)) or np.any(ct <= 0.0):
        raise OutsideValidityError("thrust coefficient must be finite and positive", parameter="thrust_coefficient")
    if not np.all(np.isfinite(mu)) or np.any(mu < 0.0):
        raise OutsideValidityError("advance ratio must be finite and non-negative", parameter="advance_ratio")
    if not np.all(np.isfinite(alpha)) or np.any(np.abs(alpha) >= np.pi / 2.0):
        raise OutsideValidityError("disk angle must be finite and within ±90°", parameter="disk_angle")
    kappa = float(induced_power_factor)
    if not np.isfinite(kappa) or kappa <= 0.0:
        raise OutsideValidityError("induced power factor must be finite and positive",
                                   parameter="induced_power_factor")
    return ct, mu, alpha, kappa


def _packed(value: np.ndarray):
    return float(value) if value.ndim == 0 else value


def glauert_inflow(thrust_coefficient, advance_ratio, disk_angle, induced_power_factor=1.0) -> GlauertInflow:
    """Glauert momentum inflow for any μ and disk angle (vectorised).

    λ′ = λ_c + C_T/(2√(μ² + λ′²)), λ_c = μ tan α; λ_i = κ(λ′ − λ_c); λ = λ_c + λ_i; χ = atan2(μ, λ)
    (notes §2.8–2.9; ``docs/physics/forward-performance.md``). μ = 0 gives the axial climb result
    λ = λ_c/2 + √(λ_c²/4 + C_T/2) for κ = 1.

    Parameters
    ----------
    thrust_coefficient : array_like
        Thrust coefficient C_T = T/(ρA(ΩR)²) [-], > 0.
    advance_ratio : array_like
        Advance ratio μ = V cos α/(ΩR) [-], ≥ 0.
    disk_angle : array_like
        Angle α from the flight path to the disk, positive nose-down (disk tilted forward) [rad], |α| < π/2.
    induced_power_factor : float
        κ, scaling the ideal induced inflow [-]; 1 is Glauert's formula, 1.15 typical.

    Returns
    -------
    GlauertInflow
        λ, λ_i, χ, every root, converged, iterations, residual and warnings (``momentum_nonunique`` where
        μ ≤ 0.43869√C_T, λ_c < 0 and several roots exist: the largest is primary and the descent models of the
        axial-flight reference apply; ``wake_skew_above_90`` where λ < 0).

    Raises
    ------
    OutsideValidityError
        C_T ≤ 0, μ < 0, |α| ≥ 90°, κ ≤ 0 or non-finite inputs.
    """
    ct, mu, alpha, kappa = _validated(thrust_coefficient, advance_ratio, disk_angle, induced_power_factor)
    shape = ct.shape
    ct, mu, alpha = ct.ravel(), mu.ravel(), alpha.ravel()
    lam_c = mu * np.tan(alpha)  # λ_c = μ tan α
    quartic = (lam_c < 0.0) & (mu <= UNIQUENESS_BOUND * np.sqrt(ct))  # f′ may vanish: several roots possible

    lam_ideal = np.empty(ct.shape)
    converged = np.ones(ct.shape, dtype=bool)
    iterations = 0
    newton = ~quartic
    if newton.any():
        lam_ideal[newton], converged[newton], iterations = _newton(ct[newton], mu[newton], lam_c[newton])
    ideal_roots = lam_ideal[:, None]
    if quartic.any():
        found = _quartic_roots(ct[quartic], mu[quartic], lam_c[quartic])
        count = int(np.max(np.sum(np.isfinite(found), axis=-1)))
        ideal_roots = np.full((ct.size, max(count, 1)), np.nan)
        ideal_roots[:, 0] = lam_ideal
        ideal_roots[quartic] = found[:, : ideal_roots.shape[1]]
        lam_ideal[quartic] = found[:, 0]  # the largest root is primary
    count = ideal_roots.shape[1]

    lam_i = kappa * (lam_ideal - lam_c)  # λ_i = κ(λ′ − λ_c)
    lam = lam_c + lam_i  # λ = λ_c + λ_i
    roots = lam_c[:, None] + kappa * (ideal_roots - lam_c[:, None])
    chi = wake_skew_angle(mu, lam)  # χ = atan2(μ, λ)
    residual = np.abs(_residual(lam_ideal, ct, mu, lam_c))

    warnings = []
    if count > 1:
        warnings.append(MOMENTUM_NONUNIQUE)
    if np.any(chi > np.pi / 2.0):
        warnings.append(WAKE_SKEW_ABOVE_90)
    if not converged.all():
        warnings.append(NOT_CONVERGED)
    return GlauertInflow(
        inflow_ratio=_packed(lam.reshape(shape)),
        induced_inflow_ratio=_packed(lam_i.reshape(shape)),
        wake_skew=_packed(chi.reshape(shape)),
        roots=tuple(float(r) for r in roots[0]) if shape == () else roots.reshape(shape + (count,)),
        converged=bool(converged[0]) if shape == () else converged.reshape(shape),
        iterations=int(iterations),
        residual=_packed(residual.reshape(shape)),
        warnings=tuple(warnings),
    )
