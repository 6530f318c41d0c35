"""Tests of rotor_engine.inflow.tip_loss: Prandtl's factor and its slope, the combined loss, Betz's radius.

Sources: §2.4's formulas evaluated with the math module, F = (2/π) acos(exp(−k/|λ|)) and B = 1 − √(2C_T)/b
(to 1e-15), a central difference for dF/dλ (to 1e-7), and the limits F(λ → 0) = 1, F(k = 0) = 0.
"""

import math
from typing import get_args

import numpy as np
import pytest

from rotor_engine.inflow.tip_loss import (
    EFFECTIVE_RADIUS_MODELS,
    TIP_LOSS_MODELS,
    AnnulusTipLoss,
    EffectiveRadiusTipLoss,
    combined_loss,
    prandtl,
    root_loss_coefficient,
)

K = np.array([[0.05, 0.4, 1.5, 2.0]])
LAM = np.array([[0.06, -0.3, 0.5, 0.8]])  # f = k/|λ| from 0.8 to 3: F not yet saturated


def test_registry_keys_are_the_literals():
    assert tuple(TIP_LOSS_MODELS) == get_args(AnnulusTipLoss)
    assert tuple(EFFECTIVE_RADIUS_MODELS) == get_args(EffectiveRadiusTipLoss)


def test_prandtl_factor_is_the_notes_formula():
    expected = [[2 / math.pi * math.acos(math.exp(-k / abs(lam))) for k, lam in zip(K[0], LAM[0], strict=False)]]
    np.testing.assert_allclose(prandtl(K, LAM), expected, rtol=1e-15)


def test_prandtl_slope_is_the_derivative():
    factor, slope = prandtl(K, LAM, slope=True)
    np.testing.assert_array_equal(factor, prandtl(K, LAM))
    h = 1e-7 * np.abs(LAM)
    numeric = (prandtl(K, LAM + h) - prandtl(K, LAM - h)) / (2 * h)
    np.testing.assert_allclose(slope, numeric, rtol=1e-6)


def test_prandtl_limits():
    assert prandtl(np.array([0.3]), np.array([0.0]))[0] == 1.0  # |λ| floored: f → ∞, F = 1
    assert prandtl(np.array([0.0]), np.array([0.05]))[0] == 0.0  # at the tip


def test_combined_loss_multiplies_tip_and_root():
    x = np.array([[0.2, 0.5, 0.9]])
    lam = np.array([[0.05, 0.06, 0.04]])
    tip, root = TIP_LOSS_MODELS["prandtl"][0](x, 4), root_loss_coefficient(x, 4, 0.1)
    both, d_both = combined_loss(tip, root, lam)
    f_tip, d_tip = prandtl(tip, lam, slope=True)
    f_root, d_root = prandtl(root, lam, slope=True)
    np.testing.assert_allclose(both, f_tip * f_root, rtol=1e-15)
    np.testing.assert_allclose(d_both, d_tip * f_root + d_root * f_tip, rtol=1e-14)
    none, d_none = combined_loss(None, None, lam)
    assert none.tolist() == [[1.0] * 3] and d_none.tolist() == [[0.0] * 3]
    np.testing.assert_array_equal(combined_loss(tip, None, lam)[0], f_tip)


def test_betz_effective_radius():
    betz = EFFECTIVE_RADIUS_MODELS["betz"][0]
    assert betz(np.float64(0.008), 4) == pytest.approx(1 - math.sqrt(0.016) / 4, rel=1e-15)
    assert EFFECTIVE_RADIUS_MODELS["none"][0](np.float64(0.008), 4) == 1.0
