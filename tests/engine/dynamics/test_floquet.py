"""Floquet stability of flapping in forward flight (notes §3.6.4) against ``docs/physics/flap-dynamics.md`` and second
routes.

Sources and tolerances:
- the page's Floquet table (§5) (γ = 8, ν_β = 1, e = 0): |Λ| = 0.0432139 (μ = 0, either model; μ = 0.3 closed form),
  0.0430767 (μ = 0.3, reversed flow), 0.0421662 (μ = 0.5, reversed flow) to 5e-8; continued s = −0.5 ± 0.866025i
  (principal ±0.133975i), −0.5 ± 0.847924i, −0.500506 ± 0.847445i, −0.503906 ± 0.829667i to 5e-7;
- its boundary row (ν_β = 1, critical μ, the multiplier passing +1) to its 1e-4, and the reversed-flow minimum
  μ = 2.2242 near γ = 7.25;
- the determinant identities det Φ = exp(−∫c dψ): exp(−πγ/4) (closed form) and exp(−πγ(1/4 + μ⁴/32)) (reversed
  flow, e = 0, μ ≤ 1), with Re s = −γ/16 and −(γ/16)(1 + μ⁴/8) for complex pairs (1e-10);
- the forward-flight closed forms of c(ψ), k(ψ) at e = 0 (1e-14), and Gauss–Legendre quadrature split at
  x* = −μ sin ψ for the reversed-flow coefficients (1e-13);
- second routes: a product of 8192 midpoint matrix exponentials with quadrature coefficients against Φ(2π) (the
  page's 1e-6; 1e-10 after Richardson extrapolation with 16384 steps); the growth per revolution of a time
  march against max Re s (1e-7); the hover limit Φ = exp(2πA) against the hover eigenvalues (1e-9).
"""

import numpy as np
import pytest
import scipy.linalg
from scipy.integrate import solve_ivp

from rotor_engine.dynamics.flap import FlapProperties, hover_flap_modes
from rotor_engine.dynamics.floquet import FLOQUET_MODELS, flap_stability_boundary, floquet_flap, periodic_coefficients
from rotor_engine.errors import OutsideValidityError, RotorEngineError

ARTICULATED = FlapProperties(lock_number=8.0, flap_frequency=1.0)
GAUSS_NODES, GAUSS_WEIGHTS = np.polynomial.legendre.leggauss(4)  # exact for the cubic integrands on each side of x*
BOUNDARY_ROW = {  # γ: critical μ
    "reversed_flow": {2: 2.6898, 4: 2.3389, 5: 2.2719, 6: 2.2373, 7: 2.2246, 8: 2.2282, 10: 2.2732, 12: 2.3624,
                      16: 2.7427},
    "closed_form": {2: 1.4105, 4: 1.4022, 5: 1.3981, 6: 1.3947, 7: 1.3925, 8: 1.3919, 10: 1.3965, 12: 1.4117,
                    16: 1.5020},
}


def _quadrature_coefficients(psi, mu, properties):
    """c(ψ), k(ψ) by Gauss–Legendre on [e, x*] and [x*, 1], x* = −μ sin ψ (clipped to the blade)."""
    e, gamma, kp = properties.hinge_offset, properties.lock_number, properties.pitch_flap_ratio
    psi = np.atleast_1d(psi)[:, None]
    split = np.clip(-mu * np.sin(psi), e, 1.0)
    damping = flap = coupling = 0.0
    for low, high in ((e, split), (split, 1.0)):
        half = 0.5 * (high - low)
        x = low + half * (GAUSS_NODES + 1.0)
        tangential = x + mu * np.sin(psi)
        weight = half * GAUSS_WEIGHTS
        damping = damping + np.sum(weight * (x - e) ** 2 * np.abs(tangential), axis=-1)
        flap = flap + np.sum(weight * (x - e) * np.abs(tangential), axis=-1)
        coupling = coupling + np.sum(weight * (x - e) * np.abs(tangential) * tangential, axis=-1)
    psi = psi[:, 0]
    return 0.5 * gamma * damping, properties.flap_frequency**2 + 0.5 * gamma * (mu * np.cos(psi) * flap
                                                                                  + kp * coupling)


@pytest.mark.parametrize(("mu", "model", "modulus", "exponent"), [
    (0.0, "closed_form", 0.0432139, -0.5 + 0.866025j),
    (0.0, "reversed_flow", 0.0432139, -0.5 + 0.866025j),
    (0.3, "closed_form", 0.0432139, -0.5 + 0.847924j),
    (0.3, "reversed_flow", 0.0430767, -0.500506 + 0.847445j),
    (0.5, "reversed_flow", 0.0421662, -0.503906 + 0.829667j),
])
def test_floquet_table_page_3_6_4(mu, model, modulus, exponent):
    result = floquet_flap(ARTICULATED, mu, model)
    assert result.multiplier_modulus == pytest.approx([modulus, modulus], abs=5e-8)
    continued = result.exponents_continued  # each part quoted to six decimals
    assert continued.real == pytest.approx([exponent.real] * 2, abs=5e-7)
    assert continued.imag == pytest.approx([exponent.imag, -exponent.imag], abs=5e-7)
    assert result.stable and not result.locked
    if mu == 0.0:
        assert result.exponents.imag == pytest.approx([-0.133975, 0.133975], abs=5e-7)  # principal


@pytest.mark.parametrize("model", sorted(FLOQUET_MODELS))
def test_boundary_row_page_3_6_4_gamma8(model):
    boundary = flap_stability_boundary(ARTICULATED, model)
    assert boundary.critical_advance_ratio == pytest.approx(BOUNDARY_ROW[model][8], abs=1e-4)
    assert boundary.crossing == 1  # the multiplier passes +1
    assert boundary.multiplier == pytest.approx(1.0, abs=1e-9)
    assert boundary.converged and abs(boundary.residual) < 1e-9
    assert boundary.scan.stable[0] and not boundary.scan.stable[-1]


@pytest.mark.parametrize("model", sorted(FLOQUET_MODELS))
def test_boundary_table_page_3_6_4_brackets(model):
    for gamma, critical in BOUNDARY_ROW[model].items():
        result = floquet_flap(FlapProperties(lock_number=gamma, flap_frequency=1.0), [critical - 1e-4, critical + 1e-4],
                              model, continue_branch=False)
        assert list(result.stable) == [True, False], gamma
        leaving = result.multipliers[1, np.argmax(result.multiplier_modulus[1])]
        assert leaving.real > 1.0 and leaving.imag == 0.0, gamma  # through +1


def test_reversed_flow_minimum_page_3_6_4():
    result = floquet_flap(FlapProperties(lock_number=7.25, flap_frequency=1.0), [2.2242 - 1e-4, 2.2242 + 1e-4],
                          continue_branch=False)
    assert list(result.stable) == [True, False]
    for gamma in (7.0, 7.5, 8.0):  # the dip: just above 2.2242 only γ ≈ 7.25 is unstable
        assert floquet_flap(FlapProperties(lock_number=gamma, flap_frequency=1.0), 2.2242 + 1e-4,
                            continue_branch=False).stable, gamma


def test_determinant_identity_closed_form():
    mu = np.linspace(0.0, 1.2, 13)
    gamma = 6.0
    result = floquet_flap(FlapProperties(lock_number=gamma, flap_frequency=1.0), mu, "closed_form")
    np.testing.assert_allclose(result.transition_determinant, np.exp(-np.pi * gamma / 4), rtol=1e-10)
    np.testing.assert_allclose(result.determinant_identity, result.transition_determinant, rtol=1e-10)
    pairs = ~result.locked
    assert pairs.sum() >= 5
    np.testing.assert_allclose(result.exponents[pairs].real, -gamma / 16, atol=1e-10)


def test_determinant_identity_reversed_flow_e0():
    mu = np.linspace(0.0, 1.0, 11)
    gamma = 8.0
    result = floquet_flap(ARTICULATED, mu)
    expected = np.exp(-np.pi * gamma * (0.25 + mu**4 / 32))
    np.testing.assert_allclose(result.transition_determinant, expected, rtol=1e-10)
    assert result.residual < 1e-10 and result.converged
    pairs = ~result.locked
    np.testing.assert_allclose(result.exponents[pairs].real,
                               np.repeat(-(gamma / 16) * (1 + mu[pairs] ** 4 / 8), 2).reshape(-1, 2), atol=1e-10)


@pytest.mark.parametrize("mu", [0.0, 0.35, 0.8])
def test_coefficients_closed_form_page_2_12_1(mu):
    gamma, nu, kp = 7.0, 1.08, 0.4
    properties = FlapProperties(lock_number=gamma, flap_frequency=nu, pitch_flap_coupling=np.arctan(kp))
    psi = np.linspace(0.0, 2 * np.pi, 37)
    s, c = np.sin(psi), np.cos(psi)
    damping, stiffness = periodic_coefficients(psi, mu, properties, "closed_form")
    np.testing.assert_allclose(damping, gamma * (1 / 8 + mu * s / 6), rtol=1e-14, atol=1e-15)
    np.testing.assert_allclose(stiffness, nu**2 + gamma * mu * c * (1 / 6 + mu * s / 4)
                               + gamma * kp * (1 / 8 + mu * s / 3 + mu**2 * s**2 / 4), rtol=1e-14)


@pytest.mark.parametrize("mu", [0.03, 0.4, 1.6])
def test_reversed_flow_coefficients_equal_split_gauss_quadrature(mu):
    properties = FlapProperties(lock_number=9.0, flap_frequency=1.1, hinge_offset=0.05, pitch_flap_coupling=0.3)
    psi = np.linspace(0.0, 2 * np.pi, 73)
    exact = periodic_coefficients(psi, mu, properties)
    quadrature = _quadrature_coefficients(psi, mu, properties)
    np.testing.assert_allclose(exact[0], quadrature[0], rtol=1e-13, atol=1e-14)
    np.testing.assert_allclose(exact[1], quadrature[1], rtol=1e-13, atol=1e-14)


def _midpoint_exponential_product(mu, properties, steps=8192):
    """Φ(2π) ≈ Π exp(A(ψ_mid)h), the exponentials in closed form (2 × 2: e^(th/2)[cosh(qh)I + sinh(qh)/q (A − t/2 I)],
    q² = t²/4 − det A), multiplied pairwise in order."""
    h = 2 * np.pi / steps
    psi = (np.arange(steps) + 0.5) * h
    damping, stiffness = _quadrature_coefficients(psi, mu, properties)
    a = np.zeros((steps, 2, 2))
    a[:, 0, 1], a[:, 1, 0], a[:, 1, 1] = 1.0, -stiffness, -damping
    half_trace = -0.5 * damping
    q = np.sqrt((half_trace**2 - stiffness).astype(complex))
    shifted = a - half_trace[:, None, None] * np.eye(2)
    sinhc = np.where(np.abs(q) > 0, np.sinh(q * h) / np.where(np.abs(q) > 0, q, 1.0), h)
    factors = (np.exp(half_trace * h)[:, None, None]
               * (np.cosh(q * h)[:, None, None] * np.eye(2) + sinhc[:, None, None] * shifted)).real
    while len(factors) > 1:  # Φ = E_{N-1} ... E_1 E_0
        factors = factors[1::2] @ factors[0::2]
    return factors[0]


@pytest.mark.parametrize("mu", [0.5, 1.5, 2.5])
def test_transition_matrix_equals_matrix_exponential_product(mu):
    properties = FlapProperties(lock_number=6.0, flap_frequency=1.05, hinge_offset=0.05, pitch_flap_coupling=0.2)
    engine = floquet_flap(properties, mu, continue_branch=False).transition_matrix
    product, finer = (_midpoint_exponential_product(mu, properties, steps) for steps in (8192, 16384))
    np.testing.assert_allclose(engine, product, atol=1e-6)  # the page's agreement
    np.testing.assert_allclose(engine, (4 * finer - product) / 3, atol=1e-10)  # second order: Richardson


def test_time_march_growth_equals_largest_exponent():
    mu, properties = 2.5, FlapProperties(lock_number=8.0, flap_frequency=1.0, pitch_flap_coupling=0.1)

    def rhs(psi, x):
        damping, stiffness = periodic_coefficients(psi, mu, properties)
        return [x[1], -stiffness * x[0] - damping * x[1]]

    revolutions = 2 * np.pi * np.arange(2, 5)
    march = solve_ivp(rhs, (0.0, revolutions[-1]), [1.0, 0.0], t_eval=revolutions, method="DOP853", rtol=1e-11,
                      atol=1e-13)
    growth = np.log(np.linalg.norm(march.y[:, 1:], axis=0) / np.linalg.norm(march.y[:, :-1], axis=0)) / (2 * np.pi)
    result = floquet_flap(properties, mu, continue_branch=False)
    assert not result.stable
    assert growth == pytest.approx([result.exponents.real.max()] * 2, abs=1e-7)


def test_hover_limit_equals_hover_eigenvalues():
    properties = FlapProperties(lock_number=7.0, flap_frequency=1.12, hinge_offset=0.06, pitch_flap_coupling=0.25)
    result = floquet_flap(properties, 0.0)
    hover = hover_flap_modes(properties)
    assert result.exponents_continued == pytest.approx([complex(m.real, m.imag) for m in hover], abs=1e-9)
    a = np.array([[0.0, 1.0], [-properties.stiffness, -properties.damping]])
    np.testing.assert_allclose(result.transition_matrix, scipy.linalg.expm(2 * np.pi * a), atol=1e-12)


def test_exponents_are_logarithms_of_the_multipliers_and_locks_are_integer_or_half():
    mu = np.linspace(0.0, 2.6, 131)
    result = floquet_flap(ARTICULATED, mu)
    for exponents in (result.exponents, result.exponents_continued):
        np.testing.assert_allclose(np.exp(2 * np.pi * exponents), result.multipliers, rtol=1e-9, atol=1e-14)
    principal = result.exponents.imag
    assert np.all(np.abs(principal) <= 0.5)
    locked = result.locked
    assert locked.any() and (~locked).any()
    frequency = result.exponents_continued[locked, 0].imag
    positive = result.multipliers[locked, 0].real > 0
    np.testing.assert_allclose(frequency[positive], np.round(frequency[positive]), atol=1e-12)
    np.testing.assert_allclose(frequency[~positive] - 0.5, np.round(frequency[~positive] - 0.5), atol=1e-12)
    assert np.max(np.abs(np.diff(result.exponents_continued[:, 0].imag))) < 0.2  # continuous, no branch jumps


def test_sweep_equals_single_points():
    mu = [0.2, 1.1, 2.3]
    sweep = floquet_flap(ARTICULATED, mu)
    for i, value in enumerate(mu):
        point = floquet_flap(ARTICULATED, value, continue_branch=False)
        assert point.multipliers.shape == (2,)
        assert np.sort_complex(point.multipliers) == pytest.approx(np.sort_complex(sweep.multipliers[i]), abs=1e-10)
    point = floquet_flap(ARTICULATED, 1.1)  # its own path from hover
    assert point.exponents_continued == pytest.approx(sweep.exponents_continued[1], abs=1e-9)


def test_warnings_and_names():
    assert floquet_flap(ARTICULATED, [0.1, 0.3]).warnings == ()
    closed = floquet_flap(ARTICULATED, [0.1, 0.4], "closed_form")
    assert "regression model only" in closed.warnings[0]
    assert closed.model == "closed_form" and "continued" in closed.branch and "K_P" in closed.conventions
    assert any("tip" in w for w in floquet_flap(ARTICULATED, 1.2, continue_branch=False).warnings)


@pytest.mark.parametrize(("call", "error", "match"), [
    (lambda: floquet_flap(ARTICULATED, 0.3, "quasi_steady"), RotorEngineError, "unknown forward-flight"),
    (lambda: floquet_flap(ARTICULATED, [-0.1, 0.2]), OutsideValidityError, "advance ratio"),
    (lambda: floquet_flap(ARTICULATED, 6.0), OutsideValidityError, "advance ratio"),
    (lambda: flap_stability_boundary(ARTICULATED, step=0.05), OutsideValidityError, "scan step"),
    (lambda: flap_stability_boundary(ARTICULATED, max_advance_ratio=0.0), OutsideValidityError, "scan limit"),
])
def test_bad_inputs_raise(call, error, match):
    with pytest.raises(error, match=match):
        call()


def test_stable_scan_reports_no_boundary():
    boundary = flap_stability_boundary(ARTICULATED, max_advance_ratio=1.0)
    assert boundary.critical_advance_ratio is None and boundary.crossing is None
    assert "stable over the whole scan" in boundary.warnings[-1]


def test_unstable_hover_reports_no_forward_flight_boundary():
    divergent = FlapProperties(lock_number=8.0, flap_frequency=1.0, pitch_flap_coupling=-np.arctan(1.5))
    boundary = flap_stability_boundary(divergent, max_advance_ratio=0.05)  # ν² + γK_P/8 = −0.5 < 0
    assert boundary.critical_advance_ratio is None and not boundary.scan.stable[0]
    assert "already unstable in hover" in boundary.warnings[-1]
