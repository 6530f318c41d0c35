"""Tests of rotor_engine.numerics.roots: the Illinois method, bisection and rtsafe.

Sources of the expected values: roots known in closed form (2^(1/3), √2, 0.3, 0) and the Dottie number, the
fixed point of cos, 0.7390851332151607 (to double precision); tolerances are the solvers' own.
"""

import math

import numpy as np
import pytest

from rotor_engine.numerics.roots import bisect, illinois, opposite_signs, rtsafe

DOTTIE = 0.7390851332151607


def cube_minus(targets):
    return lambda x: x**3 - targets


def test_illinois_solves_each_element_to_the_bracket_tolerance():
    targets = np.array([0.5, 2.0, 7.0])
    a, b = np.zeros(3), np.full(3, 2.0)
    f = cube_minus(targets)
    root = illinois(f, a, b, f(a), f(b), xtol=1e-13)
    assert root.converged.all()
    np.testing.assert_allclose(root.x, np.cbrt(targets), rtol=0, atol=1e-12)
    np.testing.assert_array_equal(root.residual, np.abs(root.f_x))
    assert 0 < root.iterations < 100


def test_signs_are_compared_by_sign_bit_where_the_product_underflows():
    def f(x):  # residuals of order 1e-170: f(a) f(b) underflows to -0.0
        return 1e-170 * (x - 0.3)

    a, b = np.array([0.0]), np.array([1.0])
    assert f(a) * f(b) == 0.0 and opposite_signs(f(a), f(b))
    root = illinois(f, a, b, f(a), f(b), xtol=1e-15)
    assert root.converged[0] and root.x[0] == pytest.approx(0.3, abs=1e-15)


def test_inactive_elements_are_left_alone_and_not_converged():
    f = cube_minus(np.array([2.0, 2.0]))
    a, b = np.zeros(2), np.full(2, 2.0)
    root = illinois(f, a, b, f(a), f(b), xtol=1e-13, active=np.array([True, False]))
    assert root.converged.tolist() == [True, False]
    assert root.x[1] == 2.0 and root.x[0] == pytest.approx(2 ** (1 / 3), abs=1e-12)


def test_a_group_converges_together():
    f = cube_minus(np.array([[1.0, 2.0], [3.0, 4.0]]))
    a, b = np.zeros((2, 2)), np.full((2, 2), 2.0)
    alone = illinois(f, a, b, f(a), f(b), xtol=1e-10)
    rows = illinois(f, a, b, f(a), f(b), xtol=1e-10, together=1)
    assert rows.converged.all() and rows.iterations == alone.iterations
    # an element whose row is still iterating keeps stepping, so it lands at least as close
    assert np.all(rows.residual <= alone.residual)
    np.testing.assert_allclose(rows.x, np.cbrt([[1.0, 2.0], [3.0, 4.0]]), atol=1e-10)


def test_safeguard_and_least_step_close_a_lopsided_bracket():
    def f(x):  # regula falsi keeps the far end for many steps on x^10 - 1/2
        return x**10 - 0.5

    a, b = np.array([0.0]), np.array([1.5])
    plain = illinois(f, a, b, f(a), f(b), xtol=1e-14, max_iterations=200)
    guarded = illinois(f, a, b, f(a), f(b), xtol=1e-14, max_iterations=200, safeguard=3, least_step=True,
                       answer="closest")
    assert guarded.converged[0] and guarded.iterations <= plain.iterations
    assert guarded.x[0] == pytest.approx(0.5**0.1, abs=1e-14)


def test_search_mode_steps_until_a_bracket_then_refines():
    def g(c):  # fixed point of cos: g(c) = cos(c) - c
        return np.cos(c) - c

    a, b = np.array([0.0]), np.array([0.1])  # g > 0 at both: no bracket yet
    steps = []

    def fixed_point_step(a, fa, b, fb, secant):  # c <- cos(c)
        steps.append(bool(np.signbit(fa) != np.signbit(fb)))
        return b + fb

    root = illinois(g, a, b, g(a), g(b), rtol=1e-15, together="all", search=fixed_point_step)
    assert root.converged[0] and root.x[0] == pytest.approx(DOTTIE, abs=1e-15)
    assert steps[0] is False and steps[-1] is True  # searched first, then bracketed


def test_closest_answer_and_path_values():
    def along(t):  # the path y = t^3, the equation y = 1/8: root t = 1/2
        return t**3 - 0.125, t**3

    a, b = np.array([0.0]), np.array([1.0])
    root = illinois(along, a, b, np.array([-0.125]), np.array([0.875]), xtol=1e-14, answer="closest",
                    y_bracket=(a**3, b**3))
    assert root.x[0] == pytest.approx(0.5, abs=1e-13) and root.y[0] == pytest.approx(0.125, abs=1e-14)
    ends = [abs(v[0] ** 3 - 0.125) for v in root.bracket]
    assert root.residual[0] == pytest.approx(min(ends), abs=1e-17)


def test_bisection_halves_to_the_relative_tolerance():
    root = bisect(lambda x: x * x - 2.0, np.array([0.0]), np.array([2.0]), rtol=4 * np.finfo(float).eps,
                  max_iterations=200)
    assert root.converged[0] and root.x[0] == pytest.approx(math.sqrt(2.0), rel=1e-15)
    assert root.f_x is None


def test_bisection_puts_an_exact_zero_at_the_upper_end():
    root = bisect(lambda x: x - 1.0, np.array([0.0]), np.array([2.0]), max_iterations=1)
    assert [v[0] for v in root.bracket] == [0.0, 1.0]


def test_bisection_takes_the_sign_at_lower_when_f_cannot_be_evaluated_there():
    def f(x):
        return 1.0 / x - 2.0  # infinite at x = 0, root 1/2

    root = bisect(f, np.array([0.0]), np.array([4.0]), f_lower=np.array([1.0]), max_iterations=60)
    assert root.x[0] == pytest.approx(0.5, abs=1e-15)


def test_rtsafe_newton_converges_and_bisects_a_runaway_step():
    def cube(x):
        return x**3 - 2.0, 3.0 * x * x

    root = rtsafe(cube, np.array([1.0]), np.array([0.0]), np.array([2.0]), xtol=1e-15, max_iterations=50)
    assert root.converged[0] and root.x[0] == pytest.approx(2 ** (1 / 3), abs=1e-15)

    def arctan(x):  # Newton from x = 2 overshoots to -3.5 and diverges; the bracket keeps it
        return np.arctan(x), 1.0 / (1.0 + x * x)

    root = rtsafe(arctan, np.array([2.0]), np.array([-1.0]), np.array([3.0]), xtol=1e-15, max_iterations=100)
    assert root.converged[0] and abs(root.x[0]) < 1e-15


def test_rtsafe_rows_converge_together():
    targets = np.array([[1.0, 8.0], [27.0, 64.0]])

    def cube(x):
        return x**3 - targets, 3.0 * x * x

    root = rtsafe(cube, np.full((2, 2), 2.0), np.zeros((2, 2)), np.full((2, 2), 5.0), xtol=1e-14,
                  max_iterations=100, together=1)
    assert root.converged.shape == (2, 2) and root.converged.all()
    np.testing.assert_allclose(root.x, [[1.0, 2.0], [3.0, 4.0]], atol=1e-14)


def test_rtsafe_one_small_group_takes_the_same_steps_as_the_general_loop():
    # Source: the general loop on the same equations (two copies of the row, so two groups); the one-group path of a
    # single row measures its Newton step once, which may change the last bit of a step, not the iteration count.
    targets = np.linspace(0.5, 60.0, 40)

    def cube(x):
        return x**3 - targets, 3.0 * x * x

    one = rtsafe(cube, np.full((1, 40), 2.0), np.zeros((1, 40)), np.full((1, 40), 5.0), xtol=1e-13,
                 max_iterations=100, together=1)
    two = rtsafe(cube, np.full((2, 40), 2.0), np.zeros((2, 40)), np.full((2, 40), 5.0), xtol=1e-13,
                 max_iterations=100, together=1)
    assert one.converged.all() and two.converged.all() and one.iterations == two.iterations
    np.testing.assert_allclose(one.x[0], np.cbrt(targets), rtol=0.0, atol=1e-13)
    np.testing.assert_allclose(one.x[0], two.x[1], rtol=1e-15)
    capped = rtsafe(cube, np.full((1, 40), 2.0), np.zeros((1, 40)), np.full((1, 40), 5.0), xtol=1e-13,
                    max_iterations=2, together=1)
    assert capped.iterations == 2 and not capped.converged.any()


def test_rtsafe_one_group_lends_its_scratch_arrays_to_a_nested_call():
    # Source: numpy's cube root. An fdf that itself calls rtsafe on the same shape (the small path keeps scratch
    # arrays per thread) must not disturb the outer solve.
    targets = np.linspace(0.5, 60.0, 40)

    def inner_cube(x):
        return x**3 - targets, 3.0 * x * x

    def outer(x):
        inner = rtsafe(inner_cube, np.full((1, 40), 2.0), np.zeros((1, 40)), np.full((1, 40), 5.0), xtol=1e-14,
                       max_iterations=100, together=1)
        return x - inner.x, np.ones_like(x)  # root: x = ∛targets

    root = rtsafe(outer, np.full((1, 40), 1.0), np.zeros((1, 40)), np.full((1, 40), 5.0), xtol=1e-14,
                  max_iterations=100, together=1)
    assert root.converged.all()
    np.testing.assert_allclose(root.x[0], np.cbrt(targets), rtol=0.0, atol=1e-13)


def test_rtsafe_keeps_a_converged_elements_rounding_level_steps():
    # Source: closed forms, roots at x = 1. One element, g = (x − 1)³ + (x − 1), starts on its root and then sees
    # rounding-level residuals that do not shrink (as a converged station does while its point iterates on); the
    # other, arctan(x − 1), starts far away. Steps within xtol are taken, so the group needs no more steps than the
    # far element alone (the converged one was bisected back into its bracket before: 10 steps instead of 5).
    def far(x):
        return np.arctan(x - 1.0), 1.0 / (1.0 + (x - 1.0) ** 2)

    for rows in (1, 2):  # the one-group path and the general loop
        calls = []

        def fdf(x, calls=calls):
            calls.append(1)
            noise = 1e-16 * 4.0 ** len(calls)  # growing, but far below xtol for the steps this needs
            d = x[:, :1] - 1.0
            g, s = far(x[:, 1:])
            return np.hstack([d**3 + d + noise, g]), np.hstack([3.0 * d * d + 1.0, s])

        root = rtsafe(fdf, np.tile([[1.0, 2.5]], (rows, 1)), np.full((rows, 2), -3.0), np.full((rows, 2), 5.0),
                      xtol=1e-9, max_iterations=100, together=1)
        alone = rtsafe(far, np.full((rows, 1), 2.5), np.full((rows, 1), -3.0), np.full((rows, 1), 5.0), xtol=1e-9,
                       max_iterations=100, together=1)
        assert root.converged.all() and root.iterations == alone.iterations
        np.testing.assert_allclose(root.x, 1.0, rtol=0.0, atol=1e-9)
