"""Physics guard rails: invariants that must hold over the whole input space the API accepts.

- FM ≤ 1 wherever reported (uniform BET, BEMT, the optimum rotor): the ideal momentum power is a lower bound.
- Energy balance of uniform BET, C_Q = λC_T + profile (Eq. 2.2.18), with κ = 1.
- C_T rises monotonically with collective below stall (linear lift, normal working state).
"""

import numpy as np
from hypothesis import given, reject, settings
from hypothesis import strategies as st

from rotor_engine.axial.bemt import bemt
from rotor_engine.axial.blade_element import blade_moments, uniform_inflow_bet
from rotor_engine.axial.optimum_rotor import optimum_rotor
from rotor_engine.errors import OutsideValidityError
from tests import strategies as s


def _bemt_or_reject(rotor, tip_speed, collective, climb, tip_loss):
    try:
        return bemt(rotor, tip_speed / rotor.radius, 1.225, collective=collective, climb_rate=climb,
                    tip_loss=tip_loss, stations=30)
    except OutsideValidityError:
        reject()


#: Collectives on a 1e-4 deg grid: distinct ones differ enough for C_T to rise by more than rounding (the long
#: profile drew two collectives one ulp apart, whose C_T are equal).
DISTINCT_COLLECTIVE = s.collective_deg.map(lambda deg: round(deg, 4))

@settings(max_examples=60)
@given(s.rotors(), st.lists(DISTINCT_COLLECTIVE, min_size=2, max_size=6, unique=True), s.tip_speed,
       st.floats(0.0, 5.0), st.sampled_from(["prandtl", "none"]))
def test_bemt_figure_of_merit_at_most_one_and_thrust_monotonic_in_collective(rotor, collectives, tip_speed, climb,
                                                                             tip_loss):
    theta = np.radians(np.sort(collectives))
    r = _bemt_or_reject(rotor, tip_speed, theta, climb, tip_loss)
    assert np.all(r.figure_of_merit <= 1.0 + 1e-12)
    assert np.all(np.diff(r.thrust_coefficient) > 0)


@given(s.rotors(), st.lists(DISTINCT_COLLECTIVE, min_size=2, max_size=6, unique=True), s.tip_speed, s.climb_rate)
def test_uniform_bet_energy_balance_and_monotonic_thrust(rotor, collectives, tip_speed, climb):
    theta = np.radians(np.sort(collectives))
    try:
        r = uniform_inflow_bet(rotor, tip_speed / rotor.radius, 1.225, collective=theta, climb_rate=climb)
    except OutsideValidityError:
        reject()
    profile = 0.5 * r.profile_drag_coefficient * blade_moments(rotor).s3
    np.testing.assert_allclose(r.torque_coefficient, r.inflow_ratio * r.thrust_coefficient + profile, rtol=1e-12)
    assert np.all(np.diff(r.thrust_coefficient) > 0)


@given(s.blade_count, s.radius, s.tip_speed, st.floats(0.001, 0.012), st.floats(0.05, 0.4))
def test_optimum_rotor_figure_of_merit_at_most_one(blades, radius, tip_speed, ct, root_cutout):
    design = optimum_rotor(blades, radius, tip_speed, 1.225, thrust_coefficient=ct, root_cutout=root_cutout)
    assert 0 < float(design.figure_of_merit) <= 1.0
