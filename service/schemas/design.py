"""Requests and responses of the rotor design endpoints."""

from __future__ import annotations

from pydantic import Field, model_validator
from pydantic_core import PydanticCustomError

from .base import engine_name, output
from .common import (
    MAX_TIP_SPEED,
    MIN_TIP_SPEED,
    AirfoilSpec,
    AnalysisResponse,
    ApiModel,
    AtmosphereSpec,
    Radius,
    SpanTable,
    quantity,
)


class OptimumHoverRotorRequest(ApiModel):
    """Optimum hovering rotor (notes §2.5.1): hyperbolic chord c = c_t/x and twist θ = α_opt + λ/x give uniform
    inflow with every section at its design angle. Give exactly one of thrust, ct or tip_chord."""

    blade_count: int = Field(ge=1, le=20, description="Number of blades b [-].")
    radius: Radius
    tip_speed: quantity("m/s", "Tip speed ΩR [m/s]", example="700 ft/s", ge=MIN_TIP_SPEED, le=MAX_TIP_SPEED)
    airfoil: AirfoilSpec = Field(default_factory=AirfoilSpec, description="Section aerodynamics.")
    design_lift_coefficient: float | None = Field(
        None, gt=0, le=2, description="Design C_l,opt [-]; default: the airfoil's best lift-to-drag angle."
    )
    design_angle_of_attack: quantity(
        "deg",
        "Design angle of attack α_opt [deg]; alternative to design_lift_coefficient",
        example="0.1 rad",
        optional=True,
        gt=0,
        le=20,
    ) = None
    thrust: quantity("N", "Target thrust T [N]", example="16000 lbf", optional=True, ge=0.01, le=1e7) = None
    ct: float | None = Field(None, ge=1e-5, le=0.1, description="Target thrust coefficient C_T [-].")
    tip_chord: quantity("m", "Tip chord c_t [m]", example="0.8 ft", optional=True, ge=1e-3, le=10) = None
    root_cutout: float = Field(
        0.1, ge=0.01, lt=0.75, description="Root cut-out x0 [-] (the chord c_t/x is unbounded at x = 0)."
    )
    stations: int = Field(41, ge=5, le=200, description="Number of spanwise stations of the design tables [-].")
    atmosphere: AtmosphereSpec | None = Field(None, description="Air; ISA sea level when absent.")

    @model_validator(mode="after")
    def _one_target(self) -> OptimumHoverRotorRequest:
        given = [n for n in ("thrust", "ct", "tip_chord") if getattr(self, n) is not None]
        if len(given) != 1:
            raise PydanticCustomError(
                "design_target",
                "give exactly one of thrust, ct or tip_chord (got {given})",
                {"given": ", ".join(given) or "none"},
            )
        if self.design_lift_coefficient is not None and self.design_angle_of_attack is not None:
            raise PydanticCustomError(
                "design_point", "give design_lift_coefficient or design_angle_of_attack, not both"
            )
        return self


class DesignedRotor(ApiModel):
    """The design as a `rotor` block that the analysis endpoints accept (tables in x)."""

    radius: float = output("Rotor radius R {unit}.", "m")
    blade_count: int = Field(description="Number of blades b [-].")
    chord: SpanTable = output("Chord table c(x) {unit}.", "m")
    twist: SpanTable = Field(
        description="Twist table [deg]: the pitch θ(x); pitch = collective + twist(x) − twist(0.75)."
    )
    root_cutout: float = Field(description="Root cut-out x0 [-].")
    tip_speed: float = output("Tip speed ΩR {unit}.", "m/s")
    airfoil: AirfoilSpec = Field(description="Section aerodynamics.")


class OptimumHoverRotorResponse(AnalysisResponse):
    """The optimum rotor's geometry (spanwise arrays) and its hover performance."""

    x: list[float] = engine_name("stations", Field(description="Stations x = r/R [-]."))
    chord: list[float] = output("Chord c(x) = c_t/x {unit}.", "m")
    pitch: list[float] = output("Pitch θ(x) = α_opt + λ/x {unit}, Eq. (2.5.46).", "deg")
    local_solidity: list[float] = Field(description="Local solidity σ(x) [-].")
    inflow_angle: list[float] = output("Inflow angle φ = λ/x {unit}.", "deg")
    inflow_ratio: float = Field(description="Uniform inflow ratio λ [-], Eq. (2.5.45).")
    induced_velocity: float = output("Induced velocity v {unit}.", "m/s")
    tip_chord: float = output("Tip chord c_t {unit}.", "m")
    equivalent_solidity: float = Field(description="Thrust-weighted solidity σ_e [-].")
    design_angle_of_attack: float = output("Design angle of attack α_opt {unit}.", "deg")
    design_lift_coefficient: float = Field(description="Design lift coefficient C_l,opt [-].")
    profile_drag_coefficient: float = Field(description="C_d at α_opt [-].")
    collective: float = output("Pitch at 0.75R {unit}.", "deg")
    root_pitch: float = output("Pitch at the root cut-out {unit}, the largest on the blade.", "deg")
    ct: float = Field(description="Thrust coefficient C_T [-].")
    ct_over_sigma: float = Field(description="Blade loading C_T/σ_e [-].")
    cq: float = Field(description="Torque coefficient C_Q [-].")
    cp: float = Field(description="Power coefficient C_P [-].")
    figure_of_merit: float = Field(description="Figure of merit [-], Eq. (2.2.26).")
    thrust: float = output("Thrust T {unit}.", "N")
    torque: float = output("Torque Q {unit}.", "N*m")
    power: float = output("Power P {unit}.", "W")
    induced_power: float = output("Induced power {unit}.", "W")
    profile_power: float = output("Profile power {unit}.", "W")
    rotor: DesignedRotor = Field(description="The design as a rotor block, ready for /v1/axial/bemt.")
