"""The common eigen-solution module (``rotor_engine/dynamics/eigen.py``) against the conventions of every stability
analysis.

Sources: the conventions of ``docs/physics/flap-dynamics.md`` §0 and ``docs/physics/aeroelastic-stability.md`` §1
(state x = (q, q′), A = [[0, I], [−M⁻¹K, −M⁻¹C]], ζ_d = −σ/|s|, the eigenvector scaled so that its largest DOF is 1,
the neutral band |σ| < 1e-10); the test values −0.5 ± 0.866025i (γ = 8, e = 0, ν_β = 1 flap, flap-dynamics §2) and
the decoupled pitch–flap check −0.5 ± 0.866025i, −0.666667 ± 5.962848i (aeroelastic-stability §2, x_I = x_A = 0,
ν_θ = 6); closed-form roots of s² + Cs + K; a time march (growth rate = Re s). Tolerance 1e-6 on the six-digit
values, 1e-12 on closed forms.
"""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from rotor_engine.dynamics.eigen import NEUTRAL_BAND, eigen_solution, modes, state_matrix


def test_state_matrix_is_the_first_order_form_of_m_c_k():
    mass = np.array([[2.0, 0.3], [0.3, 1.0]])
    damping = np.array([[0.4, -0.1], [0.2, 0.3]])
    stiffness = np.array([[5.0, 1.0], [-0.5, 2.0]])
    inverse = np.linalg.inv(mass)
    expected = np.block([[np.zeros((2, 2)), np.eye(2)], [-inverse @ stiffness, -inverse @ damping]])
    np.testing.assert_allclose(state_matrix(mass, damping, stiffness), expected, rtol=1e-12, atol=1e-14)
    q, rate = np.array([0.2, -0.7]), np.array([1.1, 0.4])
    derivative = state_matrix(mass, damping, stiffness) @ np.concatenate([q, rate])
    np.testing.assert_allclose(derivative[:2], rate)  # q′ = q′
    np.testing.assert_allclose(mass @ derivative[2:] + damping @ rate + stiffness @ q, 0.0, atol=1e-14)


def test_flap_pair_page_3_6_2_gamma8_e0():
    solutions = modes([[1.0]], [[1.0]], [[1.0]], ("flap",), omega=30.0)  # γM_β′ = 8/8, ν_β² = 1
    assert [complex(m.real, m.imag) for m in solutions] == pytest.approx([-0.5 + 0.866025j, -0.5 - 0.866025j], abs=1e-6)
    for m in solutions:
        assert m.damping_ratio == pytest.approx(0.5, abs=1e-12)  # ζ_d = −σ/|s| = 0.5/1
        assert m.frequency == pytest.approx(np.sqrt(0.75) * 30.0 / (2 * np.pi), rel=1e-12)  # |Im s|Ω/(2π) [Hz]
        assert m.stable and m.label == "flap" and m.mode == {"flap": 1.0} and m.shares == {"flap": 1.0}


def test_decoupled_pitch_flap_check_page_5_1():
    gamma, chord, lift_slope, inertia, nu_theta = 8.0, 0.06, 2 * np.pi, 6.75e-4, 6.0
    d, p = chord / 2, np.pi * chord / lift_slope  # x_A = 0: d̄ = c̄/2, p = πc̄/a
    mass = [[1.0, 0.0], [0.0, inertia]]
    damping = [[gamma / 8, -gamma * (d / 6 + p / 12)], [0.0, gamma * d * p / 8]]
    stiffness = [[1.0, -gamma / 8], [0.0, inertia * nu_theta**2]]
    solutions = modes(mass, damping, stiffness, ("flap", "pitch"))
    expected = [-0.5 + 0.866025j, -0.5 - 0.866025j, -0.666667 + 5.962848j, -0.666667 - 5.962848j]
    assert [complex(m.real, m.imag) for m in solutions] == pytest.approx(expected, abs=1e-6)  # least stable first
    assert solutions[0].label == "flap" and solutions[0].shares["pitch"] == pytest.approx(0.0, abs=1e-12)
    assert all(m.frequency is None for m in solutions)


def test_overdamped_roots_closed_form():
    damping, stiffness = 3.0, 1.0
    solutions = modes([[1.0]], [[damping]], [[stiffness]], ("flap",))
    roots = [(-damping + np.sqrt(5.0)) / 2, (-damping - np.sqrt(5.0)) / 2]  # s² + 3s + 1 = 0
    assert [m.real for m in solutions] == pytest.approx(roots, rel=1e-12)
    assert all(m.imag == pytest.approx(0.0, abs=1e-14) and m.damping_ratio == pytest.approx(1.0) for m in solutions)


def test_mode_scaled_so_that_largest_dof_is_one():
    solution = eigen_solution(-0.1 + 2.0j, [0.5 - 0.5j, 2.0j, 99.0], ("flap", "lag"))  # extra state entries ignored
    assert solution.mode["lag"] == pytest.approx(1.0 + 0.0j)
    assert solution.mode["flap"] == pytest.approx((0.5 - 0.5j) / 2.0j)
    assert solution.label == "lag"
    assert sum(solution.shares.values()) == pytest.approx(1.0)
    assert solution.shares["flap"] == pytest.approx(np.sqrt(0.5) / 2 / (1 + np.sqrt(0.5) / 2))


@pytest.mark.parametrize(("real", "stable"), [(0.0, True), (0.5 * NEUTRAL_BAND, True), (-1.0, True),
                                              (2.0 * NEUTRAL_BAND, False), (0.3, False)])
def test_neutral_band_conventions(real, stable):
    solution = eigen_solution(complex(real, 1.0), [1.0], ("flap",))
    assert solution.stable is stable
    assert solution.damping_ratio == pytest.approx(-real / abs(complex(real, 1.0)))


def test_zero_eigenvalue_has_undefined_damping_ratio():
    assert np.isnan(eigen_solution(0j, [1.0], ("flap",)).damping_ratio)


def test_time_march_growth_equals_least_stable_real_part():
    mass = np.eye(2)
    damping = np.array([[-0.08, 0.3], [0.1, 0.5]])  # negative flap damping: one growing mode
    stiffness = np.array([[1.2, 0.2], [0.4, 3.0]])
    leading = modes(mass, damping, stiffness, ("flap", "lag"))[0]
    assert not leading.stable
    a = state_matrix(mass, damping, stiffness)
    times = np.array([60.0, 80.0])
    march = solve_ivp(lambda t, x: a @ x, (0.0, times[-1]), [1.0, 0.0, 0.0, 0.0], t_eval=times, rtol=1e-11,
                      atol=1e-13, method="DOP853")
    values, left = np.linalg.eig(a.T)  # the leading mode's amplitude is the state's projection on its left vector
    projection = left[:, np.argmin(np.abs(values - complex(leading.real, leading.imag)))]
    envelope = np.abs(projection @ march.y)
    growth = np.log(envelope[1] / envelope[0]) / (times[1] - times[0])
    assert growth == pytest.approx(leading.real, abs=1e-8)


def test_state_matrix_broadcasts_stacks_and_takes_complex_matrices():
    # a stack of systems (a sweep) equals the systems one at a time; a complex M, C, K (Theodorsen's function) keeps
    # its imaginary part; both against the first-order form written out per system
    rng = np.random.default_rng(7)
    damping = rng.normal(size=(3, 2, 2))
    stiffness = rng.normal(size=(3, 2, 2)) + 4.0 * np.eye(2)
    stacked = state_matrix(np.eye(2), damping, stiffness)
    assert stacked.shape == (3, 4, 4)
    for i in range(3):
        expected = np.block([[np.zeros((2, 2)), np.eye(2)], [-stiffness[i], -damping[i]]])
        np.testing.assert_allclose(stacked[i], expected, rtol=1e-14, atol=1e-15)
    mass = np.array([[2.0, 0.3], [0.3, 1.0]]) + 0.1j * np.array([[1.0, 0.0], [0.0, -1.0]])
    inverse = np.linalg.inv(mass)
    expected = np.block([[np.zeros((2, 2)), np.eye(2)], [-inverse @ stiffness[0], -inverse @ damping[0]]])
    np.testing.assert_allclose(state_matrix(mass, damping[0], stiffness[0]), expected, rtol=1e-12, atol=1e-14)
