# Glauert momentum inflow in forward flight (notes §2.8–2.9, docs/physics/forward-performance.md).
# Sources: the Glauert table of the physics reference ("Verification values"; κ = 1, C_T = 0.008; printed to 6
# significant digits, compared to half a unit of the last digit, 5e-7), its non-unique-root case (C_T = 0.008,
# μ = 0.005, λ_c = −0.2, 6 significant digits) and its linear-inflow case (λ = 0.0060056, χ = 88.2800°); closed forms
# (axial momentum at μ = 0, the λ_c = 0 quartic v_i² = −V²/2 + √(V⁴/4 + v_h⁴), μ → ∞) to 1e-9; a second route
# (scipy brentq on the same equation) to 1e-13.
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.optimize import brentq

from rotor_engine.errors import OutsideValidityError
from rotor_engine.inflow.glauert import UNIQUENESS_BOUND, glauert_inflow

CT = 0.008

# (μ, α [deg], λ) from the reference's Glauert table, §2.8–2.9.
GLAUERT_TABLE_PAGE_2_8 = [
    (0.05, 0.0, 0.054229), (0.05, 5.0, 0.057085), (0.05, -5.0, 0.051405),
    (0.1, 0.0, 0.037458), (0.1, 5.0, 0.045199), (0.1, -5.0, 0.029606),
    (0.2, 0.0, 0.019902), (0.2, 5.0, 0.037161), (0.2, -5.0, 0.002501),
    (0.3, 0.0, 0.013320), (0.3, 5.0, 0.039466), (0.3, -5.0, -0.012926),
]


def _momentum_residual(lam, ct, mu, lam_c):
    return lam - lam_c - ct / (2.0 * np.sqrt(mu**2 + lam**2))


@pytest.mark.parametrize(("mu", "alpha_deg", "expected"), GLAUERT_TABLE_PAGE_2_8)
def test_glauert_table_page_2_8(mu, alpha_deg, expected):
    result = glauert_inflow(CT, mu, np.radians(alpha_deg))
    assert result.inflow_ratio == pytest.approx(expected, abs=5e-7)
    assert result.converged
    assert result.iterations <= 6  # the reference: 4–5 steps are typical
    assert result.roots == (result.inflow_ratio,)
    assert "momentum_nonunique" not in result.warnings


def test_glauert_table_vectorised_equals_pointwise_page_2_8():
    mu = np.array([0.05, 0.1, 0.2, 0.3])[:, None]
    alpha = np.radians([0.0, 5.0, -5.0])[None, :]
    table = glauert_inflow(CT, mu, alpha)
    expected = np.array([row[2] for row in GLAUERT_TABLE_PAGE_2_8]).reshape(4, 3)
    np.testing.assert_allclose(table.inflow_ratio, expected, atol=5e-7)
    assert table.inflow_ratio.shape == (4, 3) and table.converged.all()
    for i, j in np.ndindex(4, 3):
        assert table.inflow_ratio[i, j] == glauert_inflow(CT, mu[i, 0], alpha[0, j]).inflow_ratio


def test_nonunique_roots_page_2_8():
    mu, lam_c = 0.005, -0.2
    result = glauert_inflow(CT, mu, np.arctan(lam_c / mu))
    assert "momentum_nonunique" in result.warnings
    np.testing.assert_allclose(result.roots, [0.0176821, -0.0218950, -0.177470], rtol=5e-6)
    assert result.inflow_ratio == result.roots[0] == max(result.roots)  # the largest is primary
    for root in result.roots:  # each root solves the momentum equation
        assert abs(_momentum_residual(root, CT, mu, mu * np.tan(np.arctan(lam_c / mu)))) < 1e-14


def test_nonunique_roots_match_brent_in_each_bracket():
    # Second route: bracket each sign change of f on a fine grid and solve with brentq.
    mu, lam_c = 0.005, -0.2
    alpha = np.arctan(lam_c / mu)
    lam_c = mu * np.tan(alpha)
    grid = np.linspace(lam_c + 1e-9, 0.1, 200_001)
    f = _momentum_residual(grid, CT, mu, lam_c)
    brackets = np.flatnonzero(np.sign(f[:-1]) != np.sign(f[1:]))
    brent = sorted((brentq(_momentum_residual, grid[i], grid[i + 1], args=(CT, mu, lam_c), xtol=1e-16)
                    for i in brackets), reverse=True)
    np.testing.assert_allclose(glauert_inflow(CT, mu, alpha).roots, brent, rtol=0, atol=1e-13)


def test_linear_inflow_case_page():
    result = glauert_inflow(CT, 0.2, np.radians(-4.0))
    assert result.inflow_ratio == pytest.approx(0.0060056, abs=5e-8)
    assert np.degrees(result.wake_skew) == pytest.approx(88.2800, abs=5e-5)


@pytest.mark.parametrize("lam_c", [0.05, 0.0, -0.05, -0.2])
def test_mu_to_zero_equals_axial_momentum(lam_c):
    # λ = λ_c/2 + √(λ_c²/4 + C_T/2) (axial-flight reference, §2.3); the largest root in descent. The μ²/λ² effect
    # of μ = 1e-8 is below 1e-12.
    mu = 1e-8
    alpha = np.arctan2(lam_c, mu)
    lam_c = mu * np.tan(alpha)
    result = glauert_inflow(CT, mu, alpha)
    assert result.inflow_ratio == pytest.approx(lam_c / 2.0 + np.sqrt(lam_c**2 / 4.0 + CT / 2.0), rel=1e-9)


def test_hover_equals_momentum_theory():
    result = glauert_inflow(CT, 0.0, 0.0)
    assert result.inflow_ratio == pytest.approx(np.sqrt(CT / 2.0), rel=1e-14)  # λ_h = √(C_T/2), Eq. (1.1.9)


@settings(max_examples=60, deadline=None)
@given(mu=st.floats(0.0, 0.6), ct=st.floats(1e-4, 0.02))
def test_level_disk_equals_closed_form(mu, ct):
    # λ_c = 0: λ_i² = −μ²/2 + √(μ⁴/4 + λ_h⁴)
    lam_h4 = (ct / 2.0) ** 2
    closed = np.sqrt(-mu**2 / 2.0 + np.sqrt(mu**4 / 4.0 + lam_h4))
    assert glauert_inflow(ct, mu, 0.0).inflow_ratio == pytest.approx(closed, rel=1e-9)


def test_high_speed_limit():
    mu = 50.0
    assert glauert_inflow(CT, mu, 0.0, 1.15).induced_inflow_ratio == pytest.approx(1.15 * CT / (2 * mu), rel=1e-9)


@settings(max_examples=60, deadline=None)
@given(mu=st.floats(0.05, 0.5), alpha_deg=st.floats(-15.0, 15.0), ct=st.floats(0.002, 0.015),
       kappa=st.floats(1.0, 1.3))
def test_newton_matches_brent(mu, alpha_deg, ct, kappa):
    alpha = np.radians(alpha_deg)
    lam_c = mu * np.tan(alpha)
    result = glauert_inflow(ct, mu, alpha, kappa)
    if result.roots != (result.inflow_ratio,):
        return  # several roots: covered by the non-unique tests
    ideal = brentq(_momentum_residual, lam_c + 1e-15, lam_c + 1.0, args=(ct, mu, lam_c), xtol=1e-16)
    assert result.induced_inflow_ratio == pytest.approx(kappa * (ideal - lam_c), abs=1e-13)
    assert result.inflow_ratio == pytest.approx(lam_c + kappa * (ideal - lam_c), abs=1e-13)
    assert result.residual < 1e-14


def test_kappa_scales_the_induced_part_only():
    ideal = glauert_inflow(CT, 0.15, np.radians(3.0))
    scaled = glauert_inflow(CT, 0.15, np.radians(3.0), 1.15)
    lam_c = 0.15 * np.tan(np.radians(3.0))
    assert scaled.induced_inflow_ratio == pytest.approx(1.15 * ideal.induced_inflow_ratio, rel=1e-14)
    assert scaled.inflow_ratio == pytest.approx(lam_c + 1.15 * (ideal.inflow_ratio - lam_c), rel=1e-14)


def test_uniqueness_bound_value():
    # min over λ′ of λ′/s³ is −2/(3√3 μ²), so f′ > 0 everywhere iff μ > (3√3)^(−1/2)√C_T = 0.43869√C_T.
    assert UNIQUENESS_BOUND == pytest.approx(0.43869, abs=5e-6)


def test_wake_skew_above_90_flagged():
    result = glauert_inflow(CT, 0.3, np.radians(-5.0))  # the table's λ = −0.012926 < 0
    assert result.wake_skew > np.pi / 2
    assert "wake_skew_above_90" in result.warnings


def test_nonunique_sweep_pads_with_nan():
    mu, lam_c = 0.005, np.array([-0.2, 0.02])
    result = glauert_inflow(CT, mu, np.arctan(lam_c / mu))
    assert result.roots.shape == (2, 3)
    assert np.isnan(result.roots[1, 1:]).all() and result.roots[1, 0] == result.inflow_ratio[1]
    assert "momentum_nonunique" in result.warnings


@pytest.mark.parametrize(("kwargs", "parameter"), [
    ({"thrust_coefficient": 0.0}, "thrust coefficient"),
    ({"thrust_coefficient": np.nan}, "thrust coefficient"),
    ({"advance_ratio": -0.1}, "advance ratio"),
    ({"disk_angle": np.pi / 2}, "disk angle"),
    ({"induced_power_factor": 0.0}, "induced power factor"),
])
def test_bad_inputs_raise(kwargs, parameter):
    arguments = {"thrust_coefficient": CT, "advance_ratio": 0.1, "disk_angle": 0.0} | kwargs
    with pytest.raises(OutsideValidityError, match=parameter):
        glauert_inflow(**arguments)
