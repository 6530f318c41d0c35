"""Air properties for rotor analyses.

Density either given directly (optionally with a temperature or a speed of sound) or from the ICAO 1993
standard atmosphere (``ambiance``, geometric altitude) with an ISA temperature offset at constant pressure. The
density altitude is the ISA altitude that has the same density.

``ambiance`` costs a few milliseconds per scalar evaluation, so :func:`isa` and :func:`density_altitude`
are memoised: pure functions of their arguments returning immutable results, so the cache changes
nothing but speed.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from ambiance import Atmosphere

from rotor_engine.errors import OutsideValidityError

#: Specific gas constant of dry air [J/(kg K)], as used by ICAO Doc 7488.
GAS_CONSTANT_AIR = 287.05287
#: Ratio of specific heats of air [-].
HEAT_CAPACITY_RATIO = 1.4
#: Sutherland's law of the dynamic viscosity of air as ICAO Doc 7488 states it, μ = βT^{3/2}/(T + S):
#: β [kg/(m s K^{1/2})] and Sutherland's constant S [K].
SUTHERLAND_BETA = 1.458e-6
SUTHERLAND_CONSTANT = 110.4
#: Altitude range of the ICAO standard atmosphere implemented by ``ambiance`` [m].
ALTITUDE_RANGE = (-5_004.0, 81_020.0)


@dataclass(frozen=True)
class AirState:
    """Air at the rotor.

    Attributes
    ----------
    density : float
        Air density [kg/m^3].
    temperature : float or None
        Static temperature [K]; None when only the density was given.
    pressure : float or None
        Static pressure [Pa]; None when only the density was given.
    speed_of_sound : float or None
        Speed of sound [m/s]; None when only the density was given.
    density_altitude : float or None
        ISA altitude with the same density [m]; None outside the ISA range.
    """

    density: float
    temperature: float | None
    pressure: float | None
    speed_of_sound: float | None
    density_altitude: float | None

    @property
    def dynamic_viscosity(self) -> float | None:
        """μ [Pa s] by Sutherland's law at the static temperature (:func:`dynamic_viscosity`); None when only the
        density was given (no temperature)."""
        return None if self.temperature is None else dynamic_viscosity(self.temperature)

    @property
    def kinematic_viscosity(self) -> float | None:
        """ν = μ/ρ [m^2/s]; None without a temperature."""
        mu = self.dynamic_viscosity
        return None if mu is None else mu / self.density


def dynamic_viscosity(temperature: float) -> float:
    """Dynamic viscosity of air μ [Pa s] at a static temperature T [K], Sutherland's law in ICAO Doc 7488's form:
    μ = βT^{3/2}/(T + S), β = 1.458e-6 kg/(m s K^{1/2}), S = 110.4 K (1.7894e-5 Pa s at 288.15 K)."""
    return SUTHERLAND_BETA * temperature**1.5 / (temperature + SUTHERLAND_CONSTANT)


def _check_altitude(altitude: float, parameter: str) -> None:
    low, high = ALTITUDE_RANGE
    if not low <= altitude <= high:
        raise OutsideValidityError(
            f"altitude {altitude:g} m is outside the standard atmosphere's range [{low:g}, {high:g}] m",
            parameter=parameter,
        )


@lru_cache(maxsize=4096)
def density_altitude(air_density: float) -> float | None:
    """ISA altitude at which the standard density equals ``air_density``.

    Parameters
    ----------
    air_density : float
        Air density [kg/m^3].

    Returns
    -------
    float or None
        Density altitude [m], or None when the density lies outside the ISA table.
    """
    rho_high = float(Atmosphere(ALTITUDE_RANGE[1]).density[0])
    rho_low = float(Atmosphere(ALTITUDE_RANGE[0]).density[0])
    if not rho_high <= air_density <= rho_low:
        return None
    return float(Atmosphere.from_density(air_density).h[0])


def from_density(air_density: float, temperature: float | None = None, speed_of_sound: float | None = None) -> AirState:
    """Air state from a density and, optionally, a static temperature or a speed of sound (dry air, an ideal
    gas: a² = γRT, p = ρRT); with neither, the temperature, pressure and speed of sound are unknown (None).

    Parameters
    ----------
    air_density : float
        Air density [kg/m^3], > 0.
    temperature : float, optional
        Static temperature [K], > 0.
    speed_of_sound : float, optional
        Speed of sound [m/s], > 0; give temperature or speed_of_sound, not both.
    """
    if not air_density > 0:
        raise OutsideValidityError("air density must be positive", parameter="air_density")
    if temperature is not None and speed_of_sound is not None:
        raise OutsideValidityError("give the temperature or the speed of sound, not both", parameter="temperature")
    if speed_of_sound is not None:
        if not speed_of_sound > 0:
            raise OutsideValidityError("speed of sound must be positive", parameter="speed_of_sound")
        temperature = speed_of_sound**2 / (HEAT_CAPACITY_RATIO * GAS_CONSTANT_AIR)
    if temperature is None:
        return AirState(air_density, None, None, None, density_altitude(air_density))
    if not temperature > 0:
        raise OutsideValidityError("temperature must be positive", parameter="temperature")
    if speed_of_sound is None:
        speed_of_sound = float(np.sqrt(HEAT_CAPACITY_RATIO * GAS_CONSTANT_AIR * temperature))
    pressure = air_density * GAS_CONSTANT_AIR * temperature
    return AirState(air_density, temperature, pressure, speed_of_sound, density_altitude(air_density))


@lru_cache(maxsize=4096)
def pressure_altitude_state(pressure_altitude: float, outside_air_temperature: float) -> AirState:
    """Air from a pressure altitude (the ISA altitude of the static pressure) and the outside air temperature.

    Parameters
    ----------
    pressure_altitude : float
        Pressure altitude [m] (geometric ISA altitude whose standard pressure equals the static pressure).
    outside_air_temperature : float
        Static outside air temperature [K], > 0.
    """
    _check_altitude(pressure_altitude, "pressure_altitude")
    if not outside_air_temperature > 0:
        raise OutsideValidityError("outside air temperature must be positive", parameter="outside_air_temperature")
    pressure = float(Atmosphere(pressure_altitude).pressure[0])
    density = pressure / (GAS_CONSTANT_AIR * outside_air_temperature)  # ideal gas
    speed_of_sound = float(np.sqrt(HEAT_CAPACITY_RATIO * GAS_CONSTANT_AIR * outside_air_temperature))
    return AirState(density, outside_air_temperature, pressure, speed_of_sound, density_altitude(density))


@lru_cache(maxsize=4096)
def isa(altitude: float = 0.0, temperature_offset: float = 0.0) -> AirState:
    """ICAO standard atmosphere at a geometric altitude, with an ISA temperature offset.

    The offset changes the temperature at the standard pressure of that altitude (ISA + ΔT), so the
    density is p_ISA(h) / (R (T_ISA(h) + ΔT)).

    Parameters
    ----------
    altitude : float
        Geometric altitude above mean sea level [m].
    temperature_offset : float
        Temperature above the ISA temperature at that altitude [K].
    """
    _check_altitude(altitude, "altitude")
    standard = Atmosphere(altitude)
    pressure = float(standard.pressure[0])
    temperature = float(standard.temperature[0]) + temperature_offset
    if not temperature > 0:
        raise OutsideValidityError(
            "temperature offset gives a non-positive absolute temperature", parameter="temperature_offset"
        )
    density = pressure / (GAS_CONSTANT_AIR * temperature)
    speed_of_sound = float(np.sqrt(HEAT_CAPACITY_RATIO * GAS_CONSTANT_AIR * temperature))
    return AirState(density, temperature, pressure, speed_of_sound, density_altitude(density))
