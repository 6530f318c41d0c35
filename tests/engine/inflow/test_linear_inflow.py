# Linear inflow models (notes §2.8–2.9, docs/physics/forward-performance.md, "Linear inflow models").
# Sources: the physics reference's linear-inflow case (C_T = 0.008, α = −4°, μ = 0.2, κ = 1: λ = 0.0060056,
# χ = 88.2800°, k_x to 6 decimals, compared to half a unit of the last digit, 5e-7); the models' closed forms at
# χ = 0 and χ = 90° (1e-14); the Pitt–Peters gain 15π/32 = L₃₁/L₁₁ (the misprinted 15π/23 must be rejected).
import numpy as np
import pytest

from rotor_engine.errors import OutsideValidityError
from rotor_engine.inflow.glauert import glauert_inflow
from rotor_engine.inflow.linear import LINEAR_INFLOW_MODELS, linear_inflow_gradients

# k_x, k_y at C_T = 0.008, α = −4°, μ = 0.2 (the reference's values; uniform and Glauert are constants).
PAGE_CASE = {
    "uniform": (0.0, 0.0),
    "glauert": (1.2, 0.0),
    "coleman": (0.970423, 0.0),
    "drees": (1.197854, -0.4),
    "white_blake": (1.413576, 0.0),
    "howlett": (0.999099, 0.0),
    "pitt_peters": (1.429065, 0.0),
}


@pytest.fixture(scope="module")
def page_inflow():
    return glauert_inflow(0.008, 0.2, np.radians(-4.0)).inflow_ratio


def test_registry_holds_the_seven_models():
    assert set(LINEAR_INFLOW_MODELS) == set(PAGE_CASE)


@pytest.mark.parametrize("model", sorted(PAGE_CASE))
def test_linear_inflow_case_page(model, page_inflow):
    result = linear_inflow_gradients(model, 0.2, page_inflow)
    kx, ky = PAGE_CASE[model]
    assert result.kx == pytest.approx(kx, abs=5e-7)
    assert result.ky == pytest.approx(ky, abs=5e-7)
    assert np.degrees(result.wake_skew) == pytest.approx(88.2800, abs=5e-5)
    assert result.warnings == ()


def test_pitt_peters_gain_is_15pi_over_32_not_15pi_over_23(page_inflow):
    pitt = linear_inflow_gradients("pitt_peters", 0.2, page_inflow).kx
    coleman = linear_inflow_gradients("coleman", 0.2, page_inflow).kx  # tan(χ/2)
    assert pitt / coleman == pytest.approx(15 * np.pi / 32, rel=1e-14)
    assert pitt != pytest.approx(1.988265, abs=1e-3)  # the reference's value for the misprinted 15π/23
    assert pitt / coleman != pytest.approx(15 * np.pi / 23, rel=1e-3)


# Edgewise flow, λ = 0 so χ = 90°: closed forms of each model at μ = 0.3.
EDGEWISE = {
    "uniform": (0.0, 0.0),
    "glauert": (1.2, 0.0),
    "coleman": (1.0, 0.0),  # tan 45°
    "drees": ((4.0 / 3.0) * (1.0 - 1.8 * 0.09), -0.6),
    "white_blake": (np.sqrt(2.0), 0.0),
    "howlett": (1.0, 0.0),
    "pitt_peters": (15 * np.pi / 32, 0.0),
}


@pytest.mark.parametrize("model", sorted(EDGEWISE))
def test_edgewise_closed_forms(model):
    result = linear_inflow_gradients(model, 0.3, 0.0)
    assert result.wake_skew == pytest.approx(np.pi / 2, rel=1e-15)
    assert result.kx == pytest.approx(EDGEWISE[model][0], rel=1e-14, abs=1e-15)
    assert result.ky == pytest.approx(EDGEWISE[model][1], rel=1e-14, abs=1e-15)


@pytest.mark.parametrize("model", sorted(set(PAGE_CASE) - {"glauert"}))
def test_axial_flow_has_no_gradient(model):
    # μ = 0: χ = 0 and the wake is not skewed; Drees' 0/0 has the limit 0 (no division warning).
    result = linear_inflow_gradients(model, 0.0, 0.05)
    assert result.wake_skew == 0.0
    assert result.kx == 0.0 and result.ky == 0.0


def test_broadcasts_over_mu_and_lambda():
    mu = np.array([0.05, 0.1, 0.2])[:, None]
    lam = np.array([0.01, 0.03])[None, :]
    result = linear_inflow_gradients("drees", mu, lam)
    assert result.kx.shape == result.ky.shape == result.wake_skew.shape == (3, 2)
    for i, j in np.ndindex(3, 2):
        point = linear_inflow_gradients("drees", mu[i, 0], lam[0, j])
        assert (result.kx[i, j], result.ky[i, j]) == (point.kx, point.ky)


def test_upflow_flags_reversed_wake_skew():
    result = linear_inflow_gradients("coleman", 0.3, -0.01)
    assert result.wake_skew > np.pi / 2
    assert result.warnings == ("wake_skew_reversed",)


def test_unknown_model_raises():
    with pytest.raises(OutsideValidityError, match="unknown linear inflow model"):
        linear_inflow_gradients("drees_variant", 0.2, 0.01)


@pytest.mark.parametrize(("mu", "lam", "message"), [(-0.1, 0.01, "advance ratio"), (0.1, np.inf, "inflow ratio")])
def test_bad_inputs_raise(mu, lam, message):
    with pytest.raises(OutsideValidityError, match=message):
        linear_inflow_gradients("coleman", mu, lam)
