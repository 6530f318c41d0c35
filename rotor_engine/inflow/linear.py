"""Linear (first-harmonic) inflow models for a rotor in forward flight.

The inflow over the disk is distributed as (notes §2.8–2.9; ``docs/physics/forward-performance.md``,
"Linear inflow models")::

    λ(x, ψ) = λ_c + λ_i (1 + k_x x cos ψ + k_y x sin ψ)

with ψ = 0 downwind (over the tail), λ_i the mean induced inflow of the momentum step and χ = atan2(μ, λ) the
wake skew angle. The disk mean of λ is unchanged by k_x, k_y. Each model gives (k_x, k_y) as a function of μ and χ;
the models are kept in the registry :data:`LINEAR_INFLOW_MODELS`, whose keys the API exposes.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..errors import OutsideValidityError

#: Pitt–Peters static gain ratio L₃₁/L₁₁ / tan(χ/2) = (15π/64)/(1/2) = 15π/32 (15π/23 is a misprint).
PITT_PETERS_GAIN = 15.0 * np.pi / 32.0
#: Glauert's (1926) constant longitudinal gradient [-].
GLAUERT_KX = 1.2
#: Warning code: the wake skew exceeds 90° (net upflow, λ < 0); the linear models were fitted for χ ≤ 90°.
WAKE_SKEW_REVERSED = "wake_skew_reversed"

GradientFunction = Callable[[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]]


@dataclass(frozen=True)
class LinearInflow:
    """First-harmonic inflow gradients of one model.

    Attributes
    ----------
    kx : ndarray or float
        Longitudinal gradient k_x [-] (multiplies λ_i x cos ψ; ψ = 0 downwind).
    ky : ndarray or float
        Lateral gradient k_y [-] (multiplies λ_i x sin ψ; ψ = 90° advancing side).
    wake_skew : ndarray or float
        Wake skew angle χ = atan2(μ, λ) [rad]; 0 in axial flow, π/2 edgewise.
    warnings : tuple of str
        ``wake_skew_reversed`` where χ > 90° at any point; empty otherwise.
    """

    kx: np.ndarray | float
    ky: np.ndarray | float
    wake_skew: np.ndarray | float
    warnings: tuple[str, ...] = ()


@dataclass(frozen=True)
class LinearInflowModel:
    """One registry entry: the model's gradients k_x(μ, χ), k_y(μ, χ) and where it comes from."""

    name: str
    reference: str
    gradients: GradientFunction


def _safe_ratio(numerator: np.ndarray, denominator: np.ndarray) -> np.ndarray:
    """numerator/denominator, 0 where the denominator vanishes (the models' axial-flow limit is k = 0)."""
    out = np.zeros(np.broadcast(numerator, denominator).shape)
    return np.divide(numerator, denominator, out=out, where=denominator != 0.0)


def _uniform(mu: np.ndarray, chi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    zero = np.zeros(np.broadcast(mu, chi).shape)
    return zero, zero


def _glauert(mu: np.ndarray, chi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    kx = np.full(np.broadcast(mu, chi).shape, GLAUERT_KX)  # k_x = 1.2 at every μ (Glauert's constant)
    return kx, np.zeros_like(kx)


def _coleman(mu: np.ndarray, chi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    kx = np.tan(chi / 2.0) + 0.0 * mu  # k_x = tan(χ/2), Coleman, Feingold & Stempin (1945)
    return kx, np.zeros_like(kx)


def _drees(mu: np.ndarray, chi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    kx = (4.0 / 3.0) * _safe_ratio(1.0 - np.cos(chi) - 1.8 * mu**2, np.sin(chi))  # Drees (1949)
    ky = -2.0 * mu + 0.0 * chi  # k_y = −2μ
    return kx, ky


def _white_blake(mu: np.ndarray, chi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    kx = np.sqrt(2.0) * np.sin(chi) + 0.0 * mu  # k_x = √2 sin χ, White & Blake (1979)
    return kx, np.zeros_like(kx)


def _howlett(mu: np.ndarray, chi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    kx = np.sin(chi) ** 2 + 0.0 * mu  # k_x = sin²χ, Howlett (1981)
    return kx, np.zeros_like(kx)


def _pitt_peters(mu: np.ndarray, chi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    kx = PITT_PETERS_GAIN * np.tan(chi / 2.0) + 0.0 * mu  # k_x = (15π/32) tan(χ/2), Pitt & Peters (1981), static
    return kx, np.zeros_like(kx)


#: Registry of the linear inflow models: API key -> model record.
LINEAR_INFLOW_MODELS: dict[str, LinearInflowModel] = {
    model.name: model
    for model in (
        LinearInflowModel("uniform", "uniform inflow, k_x = k_y = 0", _uniform),
        LinearInflowModel("glauert", "Glauert (1926): k_x = 1.2, k_y = 0", _glauert),
        LinearInflowModel("coleman", "Coleman, Feingold & Stempin (1945): k_x = tan(χ/2)", _coleman),
        LinearInflowModel("drees", "Drees (1949): k_x = (4/3)(1 − cos χ − 1.8μ²)/sin χ, k_y = −2μ", _drees),
        LinearInflowModel("white_blake", "White & Blake (1979): k_x = √2 sin χ", _white_blake),
        LinearInflowModel("howlett", "Howlett (1981): k_x = sin²χ", _howlett),
        LinearInflowModel("pitt_peters", "Pitt & Peters (1981), static: k_x = (15π/32) tan(χ/2)", _pitt_peters),
    )
}


def _scalar_or_array(value: np.ndarray) -> np.ndarray | float:
    value = np.asarray(value, dtype=float)
    return float(value) if value.ndim == 0 else value


def wake_skew_angle(advance_ratio, inflow_ratio) -> np.ndarray:
    """Wake skew angle χ = atan2(μ, λ) [rad].

    Parameters
    ----------
    advance_ratio : array_like
        Advance ratio μ [-], μ ≥ 0.
    inflow_ratio : array_like
        Total inflow ratio λ = λ_c + λ_i of the plane, positive down [-].

    Returns
    -------
    ndarray
        χ [rad]; 0 in axial flow, above π/2 when λ < 0 (notes §2.8–2.9, ``docs/physics/forward-performance.md``).
    """
    return np.arctan2(np.asarray(advance_ratio, dtype=float), np.asarray(inflow_ratio, dtype=float))


def linear_inflow_gradients(model: str, advance_ratio, inflow_ratio) -> LinearInflow:
    """Inflow gradients k_x, k_y of a linear inflow model and the wake skew χ (broadcasts).

    λ(x, ψ) = λ_c + λ_i(1 + k_x x cos ψ + k_y x sin ψ), χ = atan2(μ, λ) (notes §2.8–2.9;
    ``docs/physics/forward-performance.md``, "Linear inflow models").

    Parameters
    ----------
    model : str
        Registry key of :data:`LINEAR_INFLOW_MODELS`: ``uniform``, ``glauert``, ``coleman``, ``drees``,
        ``white_blake``, ``howlett`` or ``pitt_peters``.
    advance_ratio : array_like
        Advance ratio μ of the plane [-], μ ≥ 0.
    inflow_ratio : array_like
        Total inflow ratio λ of the plane, positive down [-].

    Returns
    -------
    LinearInflow
        k_x, k_y [-], wake skew χ [rad] (floats for scalar inputs) and ``wake_skew_reversed`` if χ > 90°.

    Raises
    ------
    OutsideValidityError
        Unknown model, negative or non-finite μ, non-finite λ.
    """
    if model not in LINEAR_INFLOW_MODELS:
        raise OutsideValidityError(
            f"unknown linear inflow model {model!r}; choose one of {sorted(LINEAR_INFLOW_MODELS)}", parameter="model"
        )
    mu, lam = np.broadcast_arrays(np.asarray(advance_ratio, dtype=float), np.asarray(inflow_ratio, dtype=float))
    if not np.all(np.isfinite(mu)) or np.any(mu < 0.0):
        raise OutsideValidityError("advance ratio must be finite and non-negative", parameter="advance_ratio")
    if not np.all(np.isfinite(lam)):
        raise OutsideValidityError("inflow ratio must be finite", parameter="inflow_ratio")
    chi = wake_skew_angle(mu, lam)  # χ = atan2(μ, λ)
    kx, ky = LINEAR_INFLOW_MODELS[model].gradients(mu, chi)
    warnings = (WAKE_SKEW_REVERSED,) if np.any(chi > np.pi / 2.0) else ()
    return LinearInflow(
        kx=_scalar_or_array(np.broadcast_to(kx, chi.shape)),
        ky=_scalar_or_array(np.broadcast_to(ky, chi.shape)),
        wake_skew=_scalar_or_array(chi),
        warnings=warnings,
    )
