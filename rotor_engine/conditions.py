"""Operating conditions of a rotor: its speed and the air it turns in, validated once.

The analyses take one :class:`Conditions` (rotor speed Ω, air density ρ, speed of sound a) in place of loose
arguments; forward flight will add the flight speed and the shaft angle. For the older calls that pass
Ω and ρ (or ρ alone) as numbers, :func:`as_conditions` builds the object, so that every check and its message is
this module's.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from rotor_engine.errors import OutsideValidityError, RotorEngineError


def _positive_number(value, parameter: str, name: str) -> float:
    """``value`` as a float; :class:`OutsideValidityError` naming ``parameter`` unless it is one positive finite
    number."""
    array = np.asarray(value)
    if array.ndim == 0 and array.dtype.kind in "iuf":  # not a bool, string or object
        number = float(array)
        if math.isfinite(number) and number > 0.0:
            return number
    raise OutsideValidityError(f"{name} must be one positive finite number", parameter=parameter)


@dataclass(frozen=True)
class Conditions:
    """A rotor's operating conditions, checked when built.

    Attributes
    ----------
    air_density : float
        ρ [kg/m^3], > 0.
    omega : float or None
        Rotor speed Ω [rad/s], > 0; None where the analysis finds it (autorotation, from the weight).
    speed_of_sound : float or None
        a [m/s], > 0; None: the airfoil gets no Mach number (incompressible).

    Raises
    ------
    OutsideValidityError
        A value that is not one positive finite number (``parameter`` "air_density", "omega" or
        "speed_of_sound").
    """

    air_density: float
    omega: float | None = None
    speed_of_sound: float | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "air_density", _positive_number(self.air_density, "air_density", "air density"))
        if self.omega is not None:
            object.__setattr__(self, "omega", _positive_number(self.omega, "omega", "rotor speed"))
        if self.speed_of_sound is not None:
            object.__setattr__(self, "speed_of_sound",
                               _positive_number(self.speed_of_sound, "speed_of_sound", "speed of sound"))

    def tip_speed(self, radius: float) -> float:
        """ΩR [m/s] of a rotor of ``radius`` R [m]; :class:`OutsideValidityError` without a rotor speed."""
        if self.omega is None:
            raise OutsideValidityError("this analysis needs the rotor speed", parameter="omega")
        return self.omega * radius


def as_conditions(conditions, air_density=None, speed_of_sound=None) -> Conditions:
    """``conditions`` itself, or the :class:`Conditions` of an older call: (Ω, ρ[, a]) as numbers, or ρ alone.

    Raises
    ------
    RotorEngineError
        A :class:`Conditions` together with a loose air density or speed of sound.
    OutsideValidityError
        As :class:`Conditions`.
    """
    if isinstance(conditions, Conditions):
        if air_density is not None or speed_of_sound is not None:
            raise RotorEngineError("give the air density and speed of sound in the conditions, not beside them",
                                   parameter="air_density" if air_density is not None else "speed_of_sound")
        return conditions
    if air_density is None:
        return Conditions(air_density=conditions, speed_of_sound=speed_of_sound)
    return Conditions(air_density=air_density, omega=conditions, speed_of_sound=speed_of_sound)
