"""Momentum theory in hover and climb against the notes' closed forms (§1.1, §2.3).

Sources: the issue's worked value (T = 71,172 N, R = 8.18 m, ρ = 1.225 → v_h = 11.76 m/s); climb
v/v_h = −x/2 + √(x²/4 + 1) at x = 0.5, 1, 2 → 0.78078, 0.61803, 0.41421 (evaluated by hand).
"""

import numpy as np
import pytest

from rotor_engine.errors import OutsideValidityError
from rotor_engine.inflow.momentum import (
    axial_momentum,
    climb_induced_velocity_ratio,
    dimensional_totals,
    hover_induced_velocity,
)


def test_issue_worked_example_hover_induced_velocity():
    result = axial_momentum(71_172.0, 8.18, 1.225)
    assert result.hover_induced_velocity == pytest.approx(11.76, abs=0.005)
    assert result.induced_velocity == pytest.approx(result.hover_induced_velocity)


@pytest.mark.parametrize(("x", "expected"), [(0.5, 0.78078), (1.0, 0.61803), (2.0, 0.41421)])
def test_climb_branch_closed_form(x, expected):
    assert climb_induced_velocity_ratio(x) == pytest.approx(expected, abs=5e-6)


def test_fast_climb_tends_to_vh_squared_over_vc():
    x = np.array([1e3, 1e6])
    assert climb_induced_velocity_ratio(x) == pytest.approx(1.0 / x, rel=1e-6)


def test_hover_relations_eqs_1_1_1_to_1_1_9():
    thrust, radius, rho, omega = 20_000.0, 5.0, 1.1, 40.0
    r = axial_momentum(thrust, radius, rho, omega=omega)
    area = np.pi * radius**2
    assert r.far_wake_velocity == pytest.approx(2 * r.induced_velocity)  # Eq. (1.1.7)
    assert thrust == pytest.approx(r.mass_flow * r.far_wake_velocity)  # T = ṁ w
    assert r.disk_loading == pytest.approx(thrust / area)
    assert r.power_loading == pytest.approx(1.0 / r.hover_induced_velocity)  # ideal T/P = 1/v_h
    assert r.ideal_power == pytest.approx(thrust**1.5 / np.sqrt(2 * rho * area))
    assert r.inflow_ratio == pytest.approx(np.sqrt(r.thrust_coefficient / 2))  # Eq. (1.1.9)


def test_climb_satisfies_momentum_thrust_equation_2_3_32():
    thrust, radius, rho = 50_000.0, 7.0, 1.225
    climb = np.linspace(0.0, 30.0, 7)
    r = axial_momentum(thrust, radius, rho, climb_rate=climb)
    area = np.pi * radius**2
    np.testing.assert_allclose(2 * rho * area * (climb + r.induced_velocity) * r.induced_velocity, thrust)
    np.testing.assert_allclose(r.ideal_power, thrust * (climb + r.induced_velocity))


def test_induced_power_factor_scales_only_the_induced_power():
    r1 = axial_momentum(10_000.0, 4.0, 1.225, climb_rate=5.0)
    r2 = axial_momentum(10_000.0, 4.0, 1.225, climb_rate=5.0, induced_power_factor=1.15)
    assert r2.induced_power == pytest.approx(1.15 * r1.induced_power)
    assert r2.climb_power == pytest.approx(r1.climb_power)
    assert r2.ideal_power == pytest.approx(r1.ideal_power)


def test_hover_induced_velocity_broadcasts():
    thrust = np.linspace(1e3, 1e5, 10_000)
    np.testing.assert_allclose(hover_induced_velocity(thrust, 10.0, 1.2), np.sqrt(thrust / 24.0))


def test_descent_is_outside_climb_momentum_theory():
    with pytest.raises(OutsideValidityError, match="climb_rate >= 0") as info:
        axial_momentum([1e4, 1e4], 4.0, 1.225, climb_rate=[1.0, -1.0])
    assert info.value.indices == [1]


def test_dimensional_totals_follow_the_coefficient_definitions():
    """T = C_T ρπR²(ΩR)², Q = C_Q ρπR²(ΩR)²R, P = C_P ρπR²(ΩR)³ with C_P = C_Q (notes §2.2, Eq. 2.2.20), by hand
    for ρ = 1.225 kg/m³, R = 8 m, ΩR = 200 m/s (ρπR²(ΩR)² = 9,852,034.56 N)."""
    force = 1.225 * np.pi * 64.0 * 40_000.0
    totals = dimensional_totals(0.004, 0.0003, 0.0002, 0.00007, 0.00003, 1.225, 8.0, 200.0)
    assert force == pytest.approx(9_852_034.56, rel=1e-9)
    assert totals["thrust"] == pytest.approx(0.004 * force, rel=1e-14)
    assert totals["torque"] == pytest.approx(0.0003 * force * 8.0, rel=1e-14)
    assert totals["power"] == pytest.approx(0.0003 * force * 200.0, rel=1e-14)
    parts = totals["induced_power"] + totals["profile_power"] + totals["climb_power"]
    assert parts == pytest.approx(totals["power"], rel=1e-12)  # Eq. (2.2.17): the parts add up
    assert "climb_power" not in dimensional_totals(0.004, 0.0003, 0.0002, 0.0001, None, 1.225, 8.0, 200.0)


def test_momentum_inflow_ratio_closes_eq_2_3_33_and_gives_lambda_h_in_hover():
    from rotor_engine.inflow.momentum import momentum_inflow_ratio

    ct = np.array([0.002, 0.006, 0.01])
    np.testing.assert_allclose(momentum_inflow_ratio(ct, 0.0), np.sqrt(ct / 2.0), rtol=1e-15)  # Eq. (1.1.9)
    lam_c = np.array([0.01, 0.05, 0.2])
    lam = momentum_inflow_ratio(ct, lam_c)
    np.testing.assert_allclose(2.0 * lam * (lam - lam_c), ct, rtol=1e-12)  # C_T = 2λ(λ − λ_c), Eq. (2.3.33)
    single = momentum_inflow_ratio(np.float64(0.006), np.float64(0.05))
    assert type(single) is np.float64 and single == lam[1]
