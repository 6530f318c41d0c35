"""Property tests over the input space: laws that must hold everywhere the models claim validity."""

import numpy as np
from hypothesis import given, reject, settings
from hypothesis import strategies as st

from rotor_engine.axial.blade_element import uniform_inflow_bet
from rotor_engine.errors import OutsideValidityError
from rotor_engine.inflow.momentum import axial_momentum
from tests import strategies as s


def bet_or_reject(rotor, tip_speed, **kwargs):
    """BET at a generated point; points outside the normal working state (C_T <= 0 in climb) are skipped."""
    try:
        return uniform_inflow_bet(rotor, tip_speed / rotor.radius, 1.225, **kwargs)
    except OutsideValidityError:
        reject()


@given(s.rotors(), s.collective_deg, s.tip_speed, s.climb_rate, s.tip_loss)
def test_figure_of_merit_never_exceeds_one(rotor, collective, tip_speed, climb, tip_loss):
    r = bet_or_reject(rotor, tip_speed, collective=np.radians(collective), climb_rate=climb, tip_loss=tip_loss)
    assert 0 < r.figure_of_merit <= 1


@settings(max_examples=40)
@given(s.rotors(), st.lists(s.collective_deg, min_size=1, max_size=8), s.tip_speed, s.tip_loss)
def test_sweep_equals_points_one_by_one(rotor, collectives, tip_speed, tip_loss):
    omega = tip_speed / rotor.radius
    swept = uniform_inflow_bet(rotor, omega, 1.225, collective=np.radians(collectives), tip_loss=tip_loss)
    for i, theta in enumerate(collectives):
        single = uniform_inflow_bet(rotor, omega, 1.225, collective=np.radians(theta), tip_loss=tip_loss)
        # Betz's B is iterated until the largest C_T change over all points is below 1e-13, so a sweep may take
        # one more iteration than a single point: agreement to that tolerance, not to the last bit
        np.testing.assert_allclose(swept.thrust_coefficient[i], single.thrust_coefficient, rtol=1e-9, atol=1e-13)
        np.testing.assert_allclose(swept.power[i], single.power, rtol=1e-9)


@given(s.rotors(), s.collective_deg, s.tip_speed, s.climb_rate, s.tip_loss)
def test_collective_to_ct_to_collective_round_trip(rotor, collective, tip_speed, climb, tip_loss):
    omega = tip_speed / rotor.radius
    forward = bet_or_reject(rotor, tip_speed, collective=np.radians(collective), climb_rate=climb, tip_loss=tip_loss)
    back = uniform_inflow_bet(rotor, omega, 1.225, thrust_coefficient=forward.thrust_coefficient,
                              climb_rate=climb, tip_loss=tip_loss)
    np.testing.assert_allclose(np.degrees(back.collective), collective, atol=1e-8)


@given(s.thrust, s.radius, s.density, s.climb_rate)
def test_momentum_ideal_power_is_thrust_times_velocity_through_disk(thrust, radius, rho, climb):
    r = axial_momentum(thrust, radius, rho, climb_rate=climb)
    np.testing.assert_allclose(r.ideal_power, thrust * (climb + r.induced_velocity), rtol=1e-12)
    np.testing.assert_allclose(r.induced_power + r.climb_power, r.ideal_power, rtol=1e-12)


@given(s.thrust, s.radius, s.density, st.floats(1e-9, 1e-4))
def test_induced_velocity_tends_to_hover_value_as_climb_vanishes(thrust, radius, rho, climb):
    r = axial_momentum(thrust, radius, rho, climb_rate=climb)
    np.testing.assert_allclose(r.induced_velocity, r.hover_induced_velocity, rtol=1e-3)
