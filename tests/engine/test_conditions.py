"""Tests of rotor_engine.conditions: one validation of rotor speed, air density and speed of sound.

Sources: the definition ΩR of the tip speed, and the older calls with loose numbers, which every analysis must
answer exactly as when given the Conditions (bit for bit).
"""

import math
from dataclasses import fields

import numpy as np
import pytest

from rotor_engine.axial.autorotation import vertical_autorotation
from rotor_engine.axial.bemt import bemt, bemt_trim
from rotor_engine.axial.bemt_autorotation import bemt_autorotation
from rotor_engine.axial.bemt_descent import bemt_descent
from rotor_engine.axial.blade_element import uniform_inflow_bet
from rotor_engine.axial.climb import climb_power_bet
from rotor_engine.axial.descent import descent_bet, partial_power_descent, vertical_envelope
from rotor_engine.conditions import Conditions, as_conditions
from rotor_engine.errors import OutsideValidityError, RotorEngineError
from rotor_engine.rotor import Rotor, linear_twist, tapered_chord

ROTOR = Rotor(8.0, 4, tapered_chord(0.6283), linear_twist(math.radians(-8.0)))
OMEGA, RHO = 25.0, 1.225
AIR = Conditions(RHO, OMEGA)


@pytest.mark.parametrize("bad", [0.0, -1.0, float("nan"), float("inf"), np.array([1.0, 2.0]), True, "1.2"])
@pytest.mark.parametrize("field, parameter, name", [("air_density", "air_density", "air density"),
                                                    ("omega", "omega", "rotor speed"),
                                                    ("speed_of_sound", "speed_of_sound", "speed of sound")])
def test_every_value_is_checked_with_one_message(bad, field, parameter, name):
    with pytest.raises(OutsideValidityError, match=f"^{name} must be one positive finite number$") as info:
        Conditions(**{"air_density": RHO, field: bad})
    assert info.value.parameter == parameter


def test_values_are_floats_and_the_tip_speed_is_omega_r():
    c = Conditions(np.float64(1.2), np.array(30.0), 340)
    assert [type(getattr(c, f.name)) for f in fields(c)] == [float, float, float]
    assert c.tip_speed(8.0) == 240.0
    with pytest.raises(OutsideValidityError) as info:
        Conditions(RHO).tip_speed(8.0)
    assert info.value.parameter == "omega"


def test_older_calls_build_the_conditions():
    assert as_conditions(AIR) is AIR
    assert as_conditions(OMEGA, RHO, 340.0) == Conditions(RHO, OMEGA, 340.0)
    assert as_conditions(RHO) == Conditions(RHO)
    with pytest.raises(RotorEngineError):
        as_conditions(AIR, RHO)
    with pytest.raises(RotorEngineError):
        as_conditions(AIR, speed_of_sound=340.0)


def same(a, b):
    for f in fields(a):
        x, y = getattr(a, f.name), getattr(b, f.name)
        if hasattr(x, "__dataclass_fields__"):
            same(x, y)
        else:
            np.testing.assert_array_equal(x, y, err_msg=f.name, strict=True)


CALLS = {
    "bemt": (lambda c, *rho: bemt(ROTOR, c, *rho, collective=np.radians([4.0, 8.0]), climb_rate=2.0)),
    "bemt_trim": (lambda c, *rho: bemt_trim(ROTOR, c, *rho, thrust_coefficient=0.005)),
    "bemt_descent": (lambda c, *rho: bemt_descent(ROTOR, c, *rho, collective=np.radians(6.0), climb_rate=-8.0)),
    "uniform_inflow_bet": (lambda c, *rho: uniform_inflow_bet(ROTOR, c, *rho, collective=np.radians(8.0))),
    "descent_bet": (lambda c, *rho: descent_bet(ROTOR, c, *rho, collective=np.radians(6.0), climb_rate=-8.0)),
    "vertical_envelope": (lambda c, *rho: vertical_envelope(ROTOR, c, *rho, weight=40000.0,
                                                            climb_rates=[-20.0, 0.0, 5.0])),
    "partial_power_descent": (lambda c, *rho: partial_power_descent(ROTOR, c, *rho, weight=40000.0, power=2e5)),
    "climb_power_bet": (lambda c, *rho: climb_power_bet(ROTOR, c, *rho, weight=40000.0, climb_rate=[0.0, 5.0])),
}


@pytest.mark.parametrize("name", CALLS)
def test_analyses_answer_the_conditions_as_the_older_call(name):
    same(CALLS[name](AIR), CALLS[name](OMEGA, RHO))


def test_autorotation_takes_the_air_density_from_the_conditions():
    same(bemt_autorotation(ROTOR, Conditions(RHO), 40000.0, np.radians(4.0), stations=20),
         bemt_autorotation(ROTOR, RHO, 40000.0, np.radians(4.0), stations=20))
    same(vertical_autorotation(ROTOR, Conditions(RHO), 40000.0, np.radians(4.0)),
         vertical_autorotation(ROTOR, RHO, 40000.0, np.radians(4.0)))


def test_the_speed_of_sound_reaches_bemt_from_the_conditions():
    same(bemt(ROTOR, Conditions(RHO, OMEGA, 340.0), collective=0.1),
         bemt(ROTOR, OMEGA, RHO, collective=0.1, speed_of_sound=340.0))
    assert bemt(ROTOR, Conditions(RHO, OMEGA, 340.0), collective=0.1).stations.mach_number is not None


def test_analyses_refuse_bad_conditions_alike():
    for call in CALLS.values():
        with pytest.raises(OutsideValidityError, match="rotor speed must be one positive finite number"):
            call(-1.0, RHO)
