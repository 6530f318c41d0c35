"""Tip and root loss, §2.4 of the notes: Prandtl's factor per annulus (BEMT) and Betz's effective radius
(uniform-inflow blade element theory).

Prandtl: F = (2/π) arccos(e^{−f}) with f = k/|λ| = k/(x|φ|), φ = λ/x, and k = (b/2)(1 − x) at the tip or
(b/2)(x − x0) at the root. F → 1 as λ → 0 (f → ∞) and F → 0 at the tip (k → 0); |λ| is floored at
:data:`FLOOR`, so neither limit divides by zero. Betz: the blade carries thrust out to the effective
radius B = 1 − √(2C_T)/b only.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Literal

import numpy as np

from rotor_engine.numerics.operating import ones_like

#: Floor on |λ| in Prandtl's exponent and on 1 − e^{−2f} in its slope [-].
FLOOR = 1e-12

AnnulusTipLoss = Literal["prandtl", "none"]
EffectiveRadiusTipLoss = Literal["none", "betz"]

#: Annulus (BEMT) tip-loss models: name → (exponent coefficient k(x, b) with f = k/(x|φ|), or None for F = 1;
#: description). Keys are :data:`AnnulusTipLoss`.
TIP_LOSS_MODELS: dict[str, tuple[Callable | None, str]] = {
    "prandtl": (
        lambda x, blade_count: 0.5 * blade_count * (1.0 - x),
        "Prandtl tip loss F = (2/π)arccos(exp(−f)), f = (b/2)(1 − x)/(x|φ|), notes §2.4",
    ),
    "none": (None, "no tip loss, F = 1 (the notes' BEMT, Eq. 2.5.38)"),
}

#: Tip-loss models of uniform-inflow BET: name → (effective radius B(C_T, b), description). Keys are
#: :data:`EffectiveRadiusTipLoss`.
EFFECTIVE_RADIUS_MODELS: dict[str, tuple[Callable[[np.ndarray, int], np.ndarray], str]] = {
    "none": (lambda ct, b: ones_like(ct), "no tip loss, B = 1"),
    "betz": (
        lambda ct, b: 1.0 - np.sqrt(2.0 * np.maximum(ct, 0.0)) / b,
        "Betz effective radius B = 1 - sqrt(2 C_T)/b, notes §2.4 (lightly loaded rotors)",
    ),
}


def root_loss_coefficient(x, blade_count: int, root_cutout: float):
    """Prandtl's root exponent coefficient k = (b/2)(x − x0) at stations x [-], §2.4."""
    return 0.5 * blade_count * (x - root_cutout)


class _Fresh:
    """A workspace that lends no arrays: every result is new."""

    def __getitem__(self, name):
        return None


_FRESH = _Fresh()
_NAMES: dict[str, tuple[str, ...]] = {}


def _names(tag: str) -> tuple[str, ...]:
    names = _NAMES.get(tag)
    if names is None:
        names = _NAMES[tag] = tuple(tag + name for name in ("|lam|", "f", "e", "F", "root", "dF"))
    return names


def prandtl(k, lam, work=None, tag: str = "", slope: bool = False):
    """Prandtl's factor F = (2/π) arccos(e^{−f}), f = k/max(|λ|, 1e-12), §2.4, and with ``slope`` also dF/dλ.

    ``k`` and ``λ`` are arrays; ``work[name]``, if given, lends an output array for each intermediate (``tag``
    prefixes the names, so that a tip and a root factor can share one workspace); by default every result is new.
    dF/dλ = −(2/π) e^{−f} f / (λ √(1 − e^{−2f})), from df/dλ = −f/λ, with 1 − e^{−2f} floored at 1e-12.
    """
    w = _FRESH if work is None else work
    n_abs, n_f, n_e, n_factor, n_root, n_slope = _names(tag)
    abs_lam = np.abs(lam, w[n_abs])
    np.maximum(abs_lam, FLOOR, out=abs_lam)
    f = np.divide(k, abs_lam, w[n_f])
    e = np.negative(f, w[n_e])
    np.exp(e, e)
    factor = np.arccos(e, w[n_factor])
    factor *= 2.0 / np.pi  # §2.4, Prandtl
    if not slope:
        return factor
    root = np.multiply(e, e, w[n_root])
    np.subtract(1.0, root, root)
    np.maximum(root, FLOOR, out=root)
    np.sqrt(root, root)
    root *= np.copysign(abs_lam, lam, abs_lam)
    derivative = np.multiply(e, f, w[n_slope])
    derivative /= root
    derivative *= -2.0 / np.pi
    return factor, derivative


def combined_loss(k_tip, k_root, lam, work=None, slope: bool = True):
    """The product F of the tip and root factors (either coefficient None: that loss is off) and, with ``slope``,
    dF/dλ, §2.4; F = 1 without either. ``work`` as for :func:`prandtl`."""
    if k_tip is None and k_root is None:
        return (np.ones_like(lam), np.zeros_like(lam)) if slope else np.ones_like(lam)
    if k_root is None:
        return prandtl(k_tip, lam, work, "tip", slope)
    if not slope:
        tip = prandtl(k_tip, lam, work, "tip") if k_tip is not None else None
        root = prandtl(k_root, lam, work, "root")
        if tip is None:
            return root
        tip *= root
        return tip
    root, d_root = prandtl(k_root, lam, work, "root", slope=True)
    if k_tip is None:
        return root, d_root
    tip, d_tip = prandtl(k_tip, lam, work, "tip", slope=True)
    d_tip *= root
    d_root *= tip
    d_tip += d_root
    tip *= root
    return tip, d_tip
