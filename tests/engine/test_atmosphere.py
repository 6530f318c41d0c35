"""Atmosphere against the published standard atmosphere.

Source: U.S. Standard Atmosphere 1976 (identical to ICAO below 32 km), geometric altitude tables:
sea level ρ = 1.2250 kg/m³, T = 288.15 K, p = 101325 Pa, a = 340.29 m/s; 5,000 m: ρ = 0.73643 kg/m³,
T = 255.676 K, p = 54048 Pa. Tolerance: the tables' printed digits.
"""

import pytest

from rotor_engine import atmosphere
from rotor_engine.errors import OutsideValidityError


def test_us_standard_atmosphere_1976_sea_level():
    air = atmosphere.isa(0.0)
    assert air.density == pytest.approx(1.2250, abs=5e-5)
    assert air.temperature == pytest.approx(288.15)
    assert air.pressure == pytest.approx(101325.0)
    assert air.speed_of_sound == pytest.approx(340.29, abs=0.01)
    assert air.density_altitude == pytest.approx(0.0, abs=1e-6)


def test_us_standard_atmosphere_1976_5000_m():
    air = atmosphere.isa(5000.0)
    assert air.density == pytest.approx(0.73643, abs=5e-6)
    assert air.temperature == pytest.approx(255.676, abs=1e-3)
    assert air.pressure == pytest.approx(54048.0, abs=1.0)
    assert air.density_altitude == pytest.approx(5000.0, abs=1e-3)


def test_temperature_offset_keeps_pressure_and_scales_density_by_ideal_gas_law():
    standard, hot = atmosphere.isa(1000.0), atmosphere.isa(1000.0, 20.0)
    assert hot.pressure == standard.pressure
    assert hot.density == pytest.approx(standard.density * standard.temperature / hot.temperature)
    assert hot.density_altitude > 1000.0  # hot day: higher density altitude


def test_given_density_reports_its_density_altitude():
    assert atmosphere.from_density(0.73643).density_altitude == pytest.approx(5000.0, abs=1.0)


@pytest.mark.parametrize("altitude", [-6000.0, 90000.0])
def test_altitude_outside_the_standard_atmosphere_is_refused(altitude):
    with pytest.raises(OutsideValidityError, match="outside the standard atmosphere"):
        atmosphere.isa(altitude)


def test_pressure_altitude_with_standard_temperature_is_the_standard_atmosphere():
    standard = atmosphere.isa(2000.0)
    air = atmosphere.pressure_altitude_state(2000.0, standard.temperature)
    assert air.density == pytest.approx(standard.density, rel=1e-12)
    hot = atmosphere.pressure_altitude_state(2000.0, standard.temperature + 30.0)
    assert hot.density == pytest.approx(standard.density * standard.temperature / hot.temperature, rel=1e-12)


def test_density_with_a_temperature_or_a_speed_of_sound_is_the_standard_sea_level_state():
    # sea level: T = 288.15 K, a = 340.29 m/s, p = 101325 Pa at rho = 1.2250 kg/m^3 (the 1976 table above)
    by_temperature = atmosphere.from_density(1.2250, temperature=288.15)
    by_sound = atmosphere.from_density(1.2250, speed_of_sound=340.294)
    for air in (by_temperature, by_sound):
        assert air.temperature == pytest.approx(288.15, abs=0.01)
        assert air.speed_of_sound == pytest.approx(340.29, abs=0.01)
        assert air.pressure == pytest.approx(101325.0, rel=5e-5)


def test_density_alone_leaves_the_state_unknown_and_both_are_refused():
    air = atmosphere.from_density(1.0)
    assert (air.temperature, air.pressure, air.speed_of_sound) == (None, None, None)
    with pytest.raises(OutsideValidityError, match="not both"):
        atmosphere.from_density(1.0, temperature=288.15, speed_of_sound=340.0)
    with pytest.raises(OutsideValidityError, match="positive"):
        atmosphere.from_density(1.0, temperature=-1.0)


def test_sutherland_viscosity_matches_the_icao_table():
    # ICAO Doc 7488 / US Standard Atmosphere 1976: μ = 1.7894e-5 Pa s at 288.15 K, 1.4607e-5 m²/s kinematic
    sea_level = atmosphere.isa(0.0, 0.0)
    assert sea_level.dynamic_viscosity == pytest.approx(1.7894e-5, abs=5e-10)
    assert sea_level.kinematic_viscosity == pytest.approx(1.4607e-5, abs=5e-10)
    assert atmosphere.from_density(1.2).dynamic_viscosity is None  # no temperature, no viscosity
