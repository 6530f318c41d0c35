"""Blocks every endpoint reuses: the strict base model, sweeps, atmosphere, rotor and airfoil.

Units at the API: SI for dimensional values (stated in each description), degrees for angles.
"""

from __future__ import annotations

import math
from typing import Annotated

from pydantic import ConfigDict, Field, model_validator
from pydantic_core import PydanticCustomError

from ..units import to_unit
from .airfoils import AirfoilInput, AirfoilSpec
from .base import (
    MAX_TIP_SPEED,
    MAX_TWIST,
    MIN_CHORD,
    MIN_TIP_SPEED,
    QUANTITY_HINT,
    ApiModel,
    ResponseModel,
    output,
    quantity,
    sweep,
)

__all__ = [
    "MAX_TIP_SPEED",
    "MIN_TIP_SPEED",
    "QUANTITY_HINT",
    "AirfoilSpec",
    "ApiModel",
    "ResponseModel",
    "quantity",
    "sweep",
]


class AtmosphereSpec(ApiModel):
    """A density (with a temperature or a speed of sound, for Mach-dependent tables), an ISA altitude with a
    temperature offset, or a pressure altitude with the outside air temperature. Absent: ISA sea level."""

    density: quantity(
        "kg/m**3", "Air density ρ [kg/m^3]", example="0.0023769 slug/ft**3", optional=True, ge=0.01, le=2.0
    ) = None
    temperature: quantity(
        "K-absolute",
        "Static temperature, with density: gives the speed of sound for Mach-dependent airfoil tables [K]",
        example="15 degC",
        optional=True,
        gt=100,
        le=400,
    ) = None
    speed_of_sound: quantity(
        "m/s",
        "Speed of sound, with density (instead of temperature) [m/s]",
        example="1116 ft/s",
        optional=True,
        ge=150,
        le=500,
    ) = None
    altitude: quantity(
        "m",
        "Geometric altitude above mean sea level, ICAO standard atmosphere [m]",
        example="5000 ft",
        optional=True,
        ge=-5000,
        le=80000,
    ) = None
    temperature_offset: quantity(
        "K",
        "Temperature above the ISA temperature at that altitude [K]",
        example="10 delta_degC",
        optional=True,
        ge=-100,
        le=100,
    ) = None
    pressure_altitude: quantity(
        "m",
        "Pressure altitude: the ISA altitude of the static pressure [m]",
        example="8000 ft",
        optional=True,
        ge=-5000,
        le=80000,
    ) = None
    outside_air_temperature: quantity(
        "K-absolute",
        "Outside air temperature, with pressure_altitude [K]",
        example="15 degC",
        optional=True,
        gt=100,
        le=400,
    ) = None

    @model_validator(mode="after")
    def _one_way(self) -> AtmosphereSpec:
        ways = [
            self.density is not None,
            self.altitude is not None or self.temperature_offset is not None,
            self.pressure_altitude is not None or self.outside_air_temperature is not None,
        ]
        if sum(ways) > 1:
            raise PydanticCustomError(
                "atmosphere_exclusive",
                "give one of: density; altitude and temperature_offset; pressure_altitude and outside_air_temperature",
            )
        if self.density is None and (self.temperature is not None or self.speed_of_sound is not None):
            raise PydanticCustomError("atmosphere_density_state", "temperature and speed_of_sound go with density")
        if self.temperature is not None and self.speed_of_sound is not None:
            raise PydanticCustomError("atmosphere_sound", "give temperature or speed_of_sound, not both")
        if (self.pressure_altitude is None) != (self.outside_air_temperature is None):
            raise PydanticCustomError("atmosphere_pair", "pressure_altitude and outside_air_temperature go together")
        return self


class AtmosphereOut(ResponseModel):
    """The air the analysis used."""

    model_config = ConfigDict(frozen=True)  # immutable: answers with the same air share one

    density: float = output("Air density used ρ {unit}.", "kg/m**3")
    temperature: float | None = output("Static temperature {unit}; null when only a density was given.", "K")
    pressure: float | None = output("Static pressure {unit}; null when only a density was given.", "Pa")
    speed_of_sound: float | None = output("Speed of sound {unit}; null when only a density was given.", "m/s")
    density_altitude: float | None = output("ISA altitude with the same density {unit}; null outside the ISA.", "m")


Radius = quantity("m", "Rotor radius R [m]", example="26.8 ft", ge=0.01, le=50)
Weight = quantity("N", "Weight carried, T = W [N]", example="16000 lbf", ge=0.01, le=1e7)


#: Most entries of a span table (a CAD export's 1,001 stations and more; the body limit bounds the rest).
MAX_SPAN_POINTS = 4096


class SpanTable(ApiModel):
    """A spanwise table, interpolated linearly in x and held constant beyond its ends."""

    x: list[Annotated[float, Field(ge=0, le=1)]] = Field(
        min_length=2,
        max_length=MAX_SPAN_POINTS,
        description="Nondimensional radius r/R of each entry, strictly increasing [-].",
    )
    values: list[float] = Field(
        min_length=2,
        max_length=MAX_SPAN_POINTS,
        description="Value at each x [the table's unit, default m for chord, deg for twist].",
    )
    unit: str | None = Field(
        None,
        max_length=32,
        description="Unit of the values (e.g. 'ft', 'rad') [-]; default the field's own (m for chord, deg for twist).",
    )

    @model_validator(mode="after")
    def _consistent(self) -> SpanTable:
        if len(self.values) != len(self.x):
            raise PydanticCustomError("table_length", "x and values must have the same length")
        if any(b <= a for a, b in zip(self.x, self.x[1:], strict=False)):
            raise PydanticCustomError("table_order", "x must increase strictly")
        return self

    def converted(self, unit: str) -> SpanTable:
        """The table with its values in ``unit`` (its own ``unit`` parsed with pint)."""
        if self.unit is None:
            return self
        values = [to_unit(f"{v!r} {self.unit}", unit) for v in self.values]
        return SpanTable(x=self.x, values=values)


#: The rotor block's flap properties, which only the forward-flight and dynamics analyses read.
FLAP_SETTERS = ("lock_number", "flap_inertia", "blade_mass_per_length", "flap_frequency", "flap_spring")
FLAP_PROPERTIES = (*FLAP_SETTERS, "hinge_offset", "pitch_flap_coupling")
#: Each group sets one flap property; at most one field of a group may be given (the Lock number's group, the flap
#: frequency's: a spring and a hinge offset go together, ν_β² = 1 + 3e/(2(1 − e)) + K_β/(I_bΩ²)).
FLAP_ALTERNATIVES = (("lock_number", "flap_inertia", "blade_mass_per_length"), ("flap_frequency", "hinge_offset"),
                     ("flap_frequency", "flap_spring"))


class RotorSpec(ApiModel):
    """Rotor geometry, section model and (where the analysis needs it) rotor speed."""

    radius: Radius
    blade_count: int = Field(ge=1, le=20, description="Number of blades b [-].")
    chord: (
        quantity(
            "m",
            "Blade chord [m]: a number is the chord at 0.75R (linear taper with taper_ratio)",
            example="1.75 ft",
            ge=MIN_CHORD,
        )
        | SpanTable
    ) = Field(
        description="Blade chord [m]: a number (or a string with units) is the chord at 0.75R, tapered linearly "
        "with taper_ratio; or a table of c(x) [m] (its values in m, or in the table's unit)."
    )
    taper_ratio: float = Field(1.0, gt=0, le=10, description="Tip chord over root chord, with a numeric chord [-].")
    root_cutout: float = Field(0.0, ge=0, le=0.9, description="Root cut-out x0 = r0/R [-].")
    twist: quantity("deg", "Linear twist from root (x = 0) to tip [deg]", example="-0.14 rad") | SpanTable = Field(
        0.0,
        description="Blade twist [deg]: a number (or a string with units) is the linear twist from root "
        "(x = 0) to tip, or a table of twist(x) [deg]; the pitch is collective + twist(x) - twist(0.75).",
    )
    omega: quantity(
        "rad/s", "Rotor speed Ω [rad/s]; give omega or tip_speed", example="258 rpm", optional=True, ge=0.1, le=5000
    ) = None
    tip_speed: quantity(
        "m/s",
        "Tip speed ΩR [m/s]; give omega or tip_speed",
        example="700 ft/s",
        optional=True,
        ge=MIN_TIP_SPEED,
        le=MAX_TIP_SPEED,
    ) = None
    airfoil: AirfoilInput = Field(
        default_factory=AirfoilSpec,
        description="Section aerodynamics: the linear model (default), {'c81': text}, {'xfoil': [texts]}, "
        "{'table': ...}, {'ref': name in the request's airfoils map}, or {'sections': [...]}.",
    )
    # Flap properties: used in forward flight (rotor loads and trim), ignored elsewhere.
    lock_number: float | None = Field(
        None, gt=0, le=50, description="Lock number γ = ρacR⁴/I_b at the operating density [-]; or give flap_inertia "
        "or blade_mass_per_length."
    )
    flap_inertia: quantity(
        "kg*m**2",
        "Blade flap inertia about the hinge I_b [kg m^2], giving γ = ρacR⁴/I_b at the operating density (a the "
        "airfoil's lift-curve slope; c the thrust-weighted chord σπR/b in forward flight and trim, c(0.75R) in the "
        "hover flap analysis: the same for a linear taper); or give lock_number or blade_mass_per_length",
        example="1000 slug*ft**2",
        optional=True,
        gt=0,
        le=1e7,
    ) = None
    blade_mass_per_length: quantity(
        "kg/m",
        "Mass per unit length m of a uniform blade from the hinge to the tip [kg/m], giving I_b = mR³(1 − e)³/3 "
        "(e the hinge_offset, default 0) and γ = ρacR⁴/I_b as with flap_inertia; or give lock_number or "
        "flap_inertia",
        example="0.5 lb/ft",
        optional=True,
        gt=0,
        le=1e4,
    ) = None
    flap_frequency: float | None = Field(
        None, ge=1, le=3, description="Rotating flap frequency ν_β [/rev]; default 1 (articulated); or give "
        "hinge_offset and/or flap_spring."
    )
    flap_spring: quantity(
        "N*m/rad",
        "Flap spring at the hinge K_β [N m/rad], giving ν_β² = 1 + 3e/(2(1 − e)) + K_β/(I_bΩ²) for a uniform blade "
        "with the hinge_offset e (default 0); needs omega or tip_speed and the flap inertia (given, from "
        "blade_mass_per_length, or I_b = ρacR⁴/γ from lock_number); or give flap_frequency",
        example="20000 ft*lbf/rad",
        optional=True,
        ge=0,
        le=1e9,
    ) = None
    hinge_offset: float | None = Field(
        None, ge=0, lt=0.5, description="Flap hinge offset e [fraction of R], giving ν_β² = 1 + 3e/(2(1 − e)) "
        "(+ K_β/(I_bΩ²) with flap_spring) for a uniform blade (in forward flight the hinge itself is modelled at the "
        "centre with that ν_β); or give flap_frequency."
    )
    pitch_flap_coupling: quantity(
        "deg", "Pitch–flap coupling angle δ₃ [deg]: blade pitch θ = θ_con − tan(δ₃)β", example="0.5 rad", gt=-90, lt=90
    ) = 0.0

    def ignored_inputs(self, *, speed: bool = True) -> list[str]:
        """Warnings for the inputs an axial analysis ignores: the flap properties given (see
        :data:`FLAP_PROPERTIES`) and, when the analysis finds the rotor speed itself (``speed=False``:
        autorotation), omega or tip_speed."""
        given = self.model_fields_set
        warnings = [f"rotor.{name} is ignored: it is used by the forward-flight and dynamics analyses only"
                    for name in FLAP_PROPERTIES if name in given]
        if not speed:
            warnings += [f"rotor.{name} is ignored: autorotation finds the rotor speed from the weight"
                         for name in ("omega", "tip_speed") if name in given]
        return warnings

    def flap_inputs(self) -> dict:
        """The flap properties given, as the keyword arguments of the engine's one resolver
        ``rotor_engine.dynamics.flap.flap_properties`` (absent ones None, the hinge offset 0, δ₃ in radians)."""
        inputs = {name: getattr(self, name) for name in FLAP_SETTERS}
        return inputs | {"hinge_offset": self.hinge_offset or 0.0,
                         "pitch_flap_coupling": math.radians(self.pitch_flap_coupling)}

    @model_validator(mode="after")
    def _one_flap_way(self) -> RotorSpec:
        for group in FLAP_ALTERNATIVES:
            given = [name for name in group if getattr(self, name) is not None]
            if len(given) > 1:
                raise PydanticCustomError("flap_exclusive", "give {first} or {second}, not both",
                                          {"first": given[0], "second": given[1]})
        return self

    @model_validator(mode="after")
    def _consistent(self) -> RotorSpec:
        if isinstance(self.chord, SpanTable):
            self.chord = self.chord.converted("m")
        if isinstance(self.twist, SpanTable):
            self.twist = self.twist.converted("deg")
        if self.omega is not None and self.tip_speed is not None:
            raise PydanticCustomError("speed_exclusive", "give omega or tip_speed, not both")
        if self.omega is not None and not MIN_TIP_SPEED <= self.omega * self.radius <= MAX_TIP_SPEED:
            raise PydanticCustomError(
                "tip_speed_range",
                "omega * radius must lie in [{low}, {high}] m/s",
                {"low": MIN_TIP_SPEED, "high": MAX_TIP_SPEED},
            )
        twists = self.twist.values if isinstance(self.twist, SpanTable) else (self.twist,)
        if max(map(abs, twists)) > MAX_TWIST:
            raise PydanticCustomError("twist_range", "twist must lie within ±{limit} deg", {"limit": MAX_TWIST})
        if isinstance(self.chord, SpanTable):
            if self.taper_ratio != 1.0:
                raise PydanticCustomError("taper_with_table", "taper_ratio applies to a numeric chord only")
            chords = self.chord.values
        else:
            chords = (self.chord,)
        if min(chords) < MIN_CHORD or max(chords) > self.radius:
            raise PydanticCustomError(
                "chord_range", "chord must lie between {low} m and the radius", {"low": MIN_CHORD}
            )
        return self


class AnalysisResponse(ResponseModel):
    """Fields every analysis response carries."""

    models: dict[str, str] = Field(description="Model used for each part of the analysis (e.g. tip_loss, inflow).")
    warnings: list[str] = Field(description="Validity warnings: the result holds, but outside some model's range.")
    atmosphere: AtmosphereOut = Field(description="Air used by the analysis.")
    units: dict[str, str] = Field(
        default_factory=dict,
        description="Unit of each dimensional output field (dotted path → unit symbol, e.g. 'thrust': 'lbf') [-].",
    )
