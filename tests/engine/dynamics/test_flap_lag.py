"""Tests of rotor_engine.dynamics.flap_lag (notes §6.6–6.7; docs/physics/aeroelastic-stability.md §4).

Sources and tolerances:
- The physics page's flap–lag eigenvalue table (γ = 5, σ = 0.05, a = 2π, C_d0 = 0.01, ν_β = 1.15) and λ at
  θ = 0.3: 1e-6 (β₀ and roots are quoted to 6 decimals or 6 significant digits).
- The page's critical-collective table: 2e-4 rad (its stated tolerance; 4-digit entries), the R = 0 row's six
  digits, the 3/4-radius inflow, C_d0 = 0 and ν_ζ = 0.95 onsets: 1e-5 rad; the K_βζ sign regression (flipped
  K_βζ: R = 1 onset 0.35779 at ν_ζ = 1.0) 1e-5 rad.
- Second routes the page names: a numerical Jacobian of the nonlinear strip equations (kinetic energy
  T = (I_b/2)[β′² + cos²β(1 − ζ′)²] under the moderate-deflection ordering, aerodynamic moments by Gauss–Legendre
  quadrature, λ from momentum = blade-element thrust by brentq, springs from the inverted series compliance)
  against C, K_t (1e-6); Routh–Hurwitz onsets against the eigenvalue scan (1e-8).
- Closed forms: the stiffness against the inverse of (1 − R)D + R TᵀDT (1e-12), its ν_ζ → ∞ cap (14.13 on the
  page, closed form 1e-6).
"""

import numpy as np
import pytest
import scipy.optimize

from rotor_engine.dynamics import flap_lag
from rotor_engine.dynamics.flap_lag import (
    INFLOW_MODELS,
    FlapLagBlade,
    critical_collectives,
    flap_lag_hover,
    flap_lag_matrices,
    hover_inflow,
    structural_stiffness,
    unstable_lag_frequency_bands,
)
from rotor_engine.errors import OutsideValidityError

GAMMA, SIGMA, A, CD0, NU_BETA = 5.0, 0.05, 2 * np.pi, 0.01, 1.15


def blade(r=0.0, cd0=CD0) -> FlapLagBlade:
    return FlapLagBlade(lock_number=GAMMA, solidity=SIGMA, lift_curve_slope=A, profile_drag_coefficient=cd0,
                        flap_frequency=NU_BETA, structural_coupling=r)


@pytest.mark.parametrize(("r", "theta", "nu", "beta_0", "flap", "lag"), [
    (0.0, 0.2, 1.2, 0.059646, -0.318218 + 1.105974j, 1.11456e-4 + 1.199120j),
    (0.0, 0.3, 1.2, 0.096952, -0.324335 + 1.105095j, 1.94849e-3 + 1.198220j),
    (0.0, 0.3, 0.7, 0.096952, -0.315083 + 1.097215j, -7.30387e-3 + 0.705138j),
    (0.0, 0.3, 1.6, 0.096952, -0.317387 + 1.109849j, -4.99994e-3 + 1.593977j),
    (0.5, 0.3, 1.2, 0.097189, -0.312641 + 1.084764j, -9.74620e-3 + 1.172671j),
    (0.5, 0.3, 1.8, 0.097228, -0.323848 + 1.089712j, 1.46084e-3 + 1.652649j),
    (1.0, 0.3, 1.2, 0.097438, -0.274582 + 1.057824j, -4.78043e-2 + 1.229009j),
])
def test_flap_lag_eigenvalue_table_page(r, theta, nu, beta_0, flap, lag):
    result = flap_lag_hover(blade(r), nu, theta)
    assert float(result.beta_0) == pytest.approx(beta_0, abs=1e-6)
    flap_mode, lag_mode = result.flap_mode[0], result.lag_mode[0]
    assert abs(complex(flap_mode.real, flap_mode.imag) - flap) < 1e-6
    assert abs(complex(lag_mode.real, lag_mode.imag) - lag) < 1e-6
    assert bool(result.stable) == (lag.real < 0)
    assert lag_mode.shares["lag"] > lag_mode.shares["flap"]


def test_inflow_at_collective_0_3_page():
    assert hover_inflow(0.3, SIGMA, A) == pytest.approx(0.071137, abs=1e-6)


@pytest.mark.parametrize("inflow", ["uniform", "three_quarter"])
def test_inflow_satisfies_momentum_and_blade_element_thrust(inflow):
    theta = np.array([0.05, 0.2, 0.5])
    lam = hover_inflow(theta, SIGMA, A, inflow)
    if inflow == "uniform":  # C_T = (σa/2)(θ/3 − λ/2) = 2λ²
        assert np.allclose(SIGMA * A / 2 * (theta / 3 - lam / 2), 2 * lam**2, rtol=1e-12)
    else:  # the annulus at x = 3/4: (σa/2)(θx² − λx) = 4λ²x
        x = 0.75
        assert np.allclose(SIGMA * A / 2 * (theta * x**2 - lam * x), 4 * lam**2 * x, rtol=1e-12)


def _series_stiffness(theta, r, nu_zeta):
    """The inverse of the series compliance (1 − R)D + R TᵀDT (the page's definition)."""
    compliance = np.diag([1 / (NU_BETA**2 - 1), 1 / nu_zeta**2])
    t = np.array([[np.cos(theta), np.sin(theta)], [-np.sin(theta), np.cos(theta)]])
    return np.linalg.inv((1 - r) * compliance + r * t.T @ compliance @ t)


@pytest.mark.parametrize(("r", "theta", "nu"), [(0.0, 0.3, 1.2), (0.5, 0.3, 1.8), (1.0, 0.2, 0.8), (0.3, 0.6, 4.0)])
def test_stiffness_is_the_inverse_series_compliance(r, theta, nu):
    k = structural_stiffness(NU_BETA, nu, r, theta)
    assert np.allclose(k, _series_stiffness(theta, r, nu), rtol=1e-12, atol=1e-12)
    if r > 0 and nu > NU_BETA:
        assert k[0, 1] < 0  # the page: ζ positive lag, θ nose-up ⇒ K_βζ < 0


def test_stiff_lag_spring_is_capped_by_the_rotated_blade_spring_page():
    r, theta = 0.5, 0.3
    cap = (NU_BETA**2 - 1) * (1 - r * np.sin(theta) ** 2) / (r * (1 - r) * np.sin(theta) ** 2)
    assert cap == pytest.approx(14.13, abs=6e-3)  # the page: 14.13
    assert structural_stiffness(NU_BETA, 1e5, r, theta)[1, 1] == pytest.approx(cap, rel=1e-6)


def _strip_residual(q, dq, ddq, theta, r, nu_zeta, lam, nodes, weights):
    """Nonlinear flap and lag equations (moderate-deflection inertia, strip aerodynamics), per I_bΩ²."""
    beta, zeta = q
    x = 0.5 * (nodes + 1.0)
    u_t, u_p = x * (1.0 - dq[1]), lam + x * dq[0]
    integral = lambda f: 0.5 * np.sum(weights * f)  # noqa: E731  (∫₀¹ by Gauss–Legendre)
    flap_moment = GAMMA / 2 * integral(x * (theta * u_t**2 - u_p * u_t))
    lag_moment = GAMMA / 2 * integral(x * (theta * u_t * u_p - u_p**2 + CD0 / A * u_t**2))
    spring = _series_stiffness(theta, r, nu_zeta) @ q
    inertia = np.array([ddq[0] + beta * (1.0 - dq[1]) ** 2, ddq[1] + 2.0 * beta * dq[0] * (1.0 - dq[1])])
    return inertia + spring - np.array([flap_moment, lag_moment])


@pytest.mark.parametrize(("r", "theta", "nu"), [(0.0, 0.3, 1.2), (0.5, 0.3, 1.8), (1.0, 0.2, 1.2)])
def test_numerical_jacobian_of_strip_equations_equals_matrices(r, theta, nu):
    nodes, weights = np.polynomial.legendre.leggauss(8)
    lam = scipy.optimize.brentq(lambda v: SIGMA * A / 2 * (theta / 3 - v / 2) - 2 * v * v, 1e-6, 1.0, xtol=1e-15)
    zero = np.zeros(2)
    equilibrium = scipy.optimize.root(lambda q: _strip_residual(q, zero, zero, theta, r, nu, lam, nodes, weights),
                                      [0.05, 0.01])
    assert equilibrium.success
    q0 = equilibrium.x
    step = 1e-6

    def jacobian(slot):  # ∂(residual)/∂(q, q′, q″)[slot] at the equilibrium, by central differences
        columns = []
        for e in np.eye(2) * step:
            plus, minus = [q0, zero, zero], [q0, zero, zero]
            plus[slot], minus[slot] = plus[slot] + e, minus[slot] - e
            columns.append((_strip_residual(*plus, theta, r, nu, lam, nodes, weights)
                            - _strip_residual(*minus, theta, r, nu, lam, nodes, weights)) / (2 * step))
        return np.array(columns).T

    matrices = flap_lag_matrices(blade(r), nu, theta)
    assert float(matrices.inflow_ratio) == pytest.approx(lam, abs=1e-12)
    assert np.allclose([matrices.beta_0, matrices.zeta_0], q0, rtol=0, atol=1e-10)
    assert np.allclose(jacobian(0), matrices.stiffness, rtol=0, atol=1e-6)
    assert np.allclose(jacobian(1), matrices.damping, rtol=0, atol=1e-6)
    assert np.allclose(jacobian(2), np.eye(2), rtol=0, atol=1e-6)


ONSET_TABLE = {  # the page: first onset θ (rad) scanned to 0.6; None is stable
    0.0: [None, 0.3102, 0.1924, 0.1916, 0.2764, 0.5111, None, None, None, None, None, None],
    0.2: [None, None, None, 0.2262, 0.1837, 0.1884, 0.2638, 0.3454, 0.4986, 0.5586, 0.5874, None],
    0.4: [None, None, None, None, None, 0.2857, 0.1825, 0.1912, 0.2213, 0.2350, 0.2417, 0.2455],
    0.6: [None, None, None, None, None, None, None, 0.2082, 0.1826, 0.1830, 0.1839, 0.1846],
    0.8: [None, None, None, None, None, None, None, None, None, 0.2303, 0.2150, 0.2092],
    0.9: [None] * 12,
    1.0: [None] * 12,
}
TABLE_LAG_FREQUENCIES = [0.9, 1.0, 1.1, 1.2, 1.3, 1.4, 1.7, 2.0, 3.0, 4.0, 5.0, 6.0]


@pytest.mark.parametrize("r", sorted(ONSET_TABLE))
def test_critical_collective_table_page(r):
    result = flap_lag_hover(blade(r), TABLE_LAG_FREQUENCIES, 0.2, find_boundary=True)
    for boundary, expected in zip(result.collective_boundaries, ONSET_TABLE[r], strict=True):
        if expected is None:
            assert boundary.critical_collective == ()
        else:
            assert boundary.critical_collective[0] == pytest.approx(expected, abs=2e-4)
        assert boundary.routh_hurwitz_collective == pytest.approx(boundary.critical_collective, abs=1e-8)
        assert boundary.converged and boundary.residual < 1e-10


def test_critical_collective_six_digits_r0_page():
    for nu, expected in zip([1.0, 1.1, 1.2, 1.3, 1.4, 0.95], [0.310246, 0.192443, 0.191618, 0.276358, 0.511143,
                                                                0.46806], strict=True):
        assert critical_collectives(blade(0.0), nu).critical_collective[0] == pytest.approx(expected, abs=1e-5)


def test_three_quarter_radius_inflow_option_page():
    for nu, expected in [(1.0, 0.33591), (1.2, 0.20008)]:
        onset = critical_collectives(blade(0.0), nu, inflow="three_quarter").critical_collective[0]
        assert onset == pytest.approx(expected, abs=1e-5)


def test_zero_profile_drag_page():
    expected = [0.18937, 0.01678, 0.01534, 0.14040, 0.43740]
    result = flap_lag_hover(blade(0.0, cd0=0.0), [1.0, 1.1, 1.2, 1.3, 1.4], 0.1, find_boundary=True)
    for boundary, want in zip(result.collective_boundaries, expected, strict=True):
        assert boundary.critical_collective[0] == pytest.approx(want, abs=1e-5)


def test_k_beta_zeta_sign_regression_page(monkeypatch):
    correct = [critical_collectives(blade(1.0), nu).critical_collective for nu in (0.8, 1.0, 1.2)]
    assert correct == [(), (), ()]  # the correct model is stable at R = 1

    original = flap_lag.structural_stiffness

    def flipped(*args):
        k = original(*args)
        k[..., 0, 1] *= -1
        k[..., 1, 0] *= -1
        return k

    monkeypatch.setattr(flap_lag, "structural_stiffness", flipped)
    wrong = [critical_collectives(blade(1.0), nu).critical_collective for nu in (0.8, 1.0, 1.2)]
    assert all(wrong)  # the page: with K_βζ flipped alone, R = 1 turns unstable at ν_ζ = 0.8–1.2
    assert wrong[1][0] == pytest.approx(0.35779, abs=1e-5)


def test_r0_unstable_lag_band_up_to_collective_0_6_page():
    # the page: up to θ = 0.6 the band is ν_ζ ≈ 0.925–1.425, read off a 0.025 grid: the edges lie within a grid step
    (band,) = unstable_lag_frequency_bands(blade(0.0), 0.6).unstable_bands
    assert 0.900 < band[0] <= 0.925 and 1.425 <= band[1] < 1.45
    onset_at_edge = critical_collectives(blade(0.0), band[0] + 1e-6).critical_collective[0]
    assert onset_at_edge == pytest.approx(0.6, abs=1e-3)


def test_stable_regions_page():
    collectives = np.arange(0.1, 0.601, 0.1)
    for r in (0.9, 1.0):  # R ≥ 0.9: stable for ν_ζ = 0.3–8, θ ≤ 0.6
        assert all(unstable_lag_frequency_bands(blade(r), t).unstable_bands == () for t in collectives)
    for r in (0.0, 0.1, 0.5, 1.0):  # soft in-plane blades, ν_ζ ≤ 0.9, are stable for every R
        assert all(unstable_lag_frequency_bands(blade(r), t, lag_frequency_range=(0.3, 0.9)).unstable_bands == ()
                   for t in collectives)
    for r in (0.2, 0.4, 0.6, 0.8):  # every ν_ζ < 1 is stable for R ≥ 0.2 (at R = 0.1 see the next test)
        assert all(unstable_lag_frequency_bands(blade(r), t, lag_frequency_range=(0.3, 0.999)).unstable_bands == ()
                   for t in collectives)


def test_r_0_1_sliver_below_unit_lag_frequency():
    # The page says every ν_ζ < 1 is stable for R ≥ 0.1; at R = 0.1 this model has a sliver just below 1 near
    # θ = 0.6 (documented in docs/physics/aeroelastic-stability.md §4). Second route: Routh–Hurwitz agrees.
    boundary = critical_collectives(blade(0.1), 0.999)
    assert boundary.critical_collective and 0.59 < boundary.critical_collective[0] < 0.6
    assert boundary.routh_hurwitz_collective == pytest.approx(boundary.critical_collective, abs=1e-8)
    assert critical_collectives(blade(0.1), 0.99).critical_collective == ()


def test_broadcast_points_equal_single_calls():
    nus, thetas = np.array([[0.7], [1.2], [1.8]]), np.array([0.1, 0.3])
    result = flap_lag_hover(blade(0.5), nus, thetas)
    assert result.beta_0.shape == (3, 2) and len(result.lag_mode) == 6
    for n, (i, j) in enumerate(np.ndindex(3, 2)):
        single = flap_lag_hover(blade(0.5), float(nus[i, 0]), float(thetas[j]))
        assert result.lag_mode[n].real == pytest.approx(single.lag_mode[0].real, abs=1e-14)
        assert result.beta_0[i, j] == pytest.approx(float(single.beta_0), abs=1e-15)
    assert result.collective_boundaries == () and result.lag_frequency_boundaries == ()


def test_answer_names_model_conventions_branch_and_flags():
    result = flap_lag_hover(blade(0.0), 1.2, [0.1, 0.35], find_boundary=True)
    assert result.model == "ormiston_hodges_flap_lag_hover" and result.inflow == "uniform"
    assert "positive against the rotation" in result.conventions and "Re s > 0 is unstable" in result.conventions
    assert "largest lag share" in result.branch
    assert result.stable.tolist() == [True, False]
    assert any("attached flow" in w for w in result.warnings)
    assert any("end of the collective scan" in w for w in result.warnings)
    assert set(INFLOW_MODELS) == {"uniform", "three_quarter"}
    bands = [b.unstable_bands for b in result.lag_frequency_boundaries]
    assert len(bands) == 2 and bands[0] == () and len(bands[1]) == 1


@pytest.mark.parametrize(("change", "parameter"), [
    ({"structural_coupling": 1.2}, "structural_coupling"),
    ({"flap_frequency": 1.0}, "flap_frequency"),
    ({"profile_drag_coefficient": -0.01}, "profile_drag_coefficient"),
    ({"solidity": 0.0}, "solidity"),
])
def test_rejects_bad_blade(change, parameter):
    base = {"lock_number": GAMMA, "solidity": SIGMA, "lift_curve_slope": A, "profile_drag_coefficient": CD0,
            "flap_frequency": NU_BETA, "structural_coupling": 0.0}
    with pytest.raises(OutsideValidityError, match="must") as error:
        FlapLagBlade(**{**base, **change})
    assert error.value.parameter == parameter


def test_rejects_bad_operating_points():
    with pytest.raises(OutsideValidityError, match="collective must lie") as error:
        flap_lag_hover(blade(), 1.2, [0.1, -0.1])
    assert error.value.parameter == "collective" and error.value.indices == [1]
    with pytest.raises(OutsideValidityError, match="lag frequency must be positive"):
        flap_lag_hover(blade(), 0.0, 0.1)
    with pytest.raises(OutsideValidityError, match="unknown inflow"):
        flap_lag_hover(blade(), 1.2, 0.1, inflow="dynamic")
    with pytest.raises(OutsideValidityError, match="scan limit") as error:
        critical_collectives(blade(), 1.2, max_collective=2.0)
    assert error.value.parameter == "max_collective"
