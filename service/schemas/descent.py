"""Requests and responses of the descent, autorotation, induced-velocity-curve and envelope endpoints."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator
from pydantic_core import PydanticCustomError

from rotor_engine.inflow.induced_velocity import InducedVelocityModelName

from ..sweeps import SweepValidity
from .airfoils import NamedAirfoils
from .axial import INDUCED_VELOCITY_MODEL, NullableFloats
from .base import control_angle, output
from .common import AnalysisResponse, ApiModel, AtmosphereSpec, ResponseModel, RotorSpec, Weight, quantity, sweep

AutorotationCollective = control_angle("Collective pitch at 0.75R", example="0.05 rad")
EnvelopeClimbRates = sweep(
    "Axial velocities V_c [m/s] to evaluate (signed); default 201 points from -4 v_h to +3 v_h.",
    ge=-200,
    le=200,
    optional=True,
    unit="m/s",
    example="-2000 ft/min",
)


class InducedVelocityCurveResponse(ResponseModel):
    """The universal induced-velocity curve v/v_h against x = V_c/v_h (the notes' Fig. 2.18)."""

    model: str = Field(description="Induced-velocity model used.")
    climb_ratio: list[float] = Field(description="x = V_c/v_h [-].")
    induced_velocity_ratio: list[float] = Field(description="v/v_h [-].")
    net_inflow_ratio: list[float] = Field(description="(V_c + v)/v_h [-]; zero at ideal autorotation.")
    flight_state: list[str] = Field(description="Flight state at each x [-].")
    momentum_valid: list[bool] = Field(description="Whether momentum theory holds at each x [-].")
    ideal_autorotation_ratio: float = Field(description="x where V_c + v = 0 on this model's curve [-].")
    models: dict[str, str] = Field(description="Model used for each part.")
    warnings: list[str] = Field(description="Validity warnings.")
    units: dict[str, str] = Field(default_factory=dict, description="Units of dimensional outputs (none here) [-].")


class PartialPowerRequest(ApiModel):
    """Steady vertical descent at partial power (notes §2.6.1): power (or C_Q) and weight give the descent
    rate(s). Give exactly one of power or cq."""

    rotor: RotorSpec
    weight: Weight
    power: quantity("W", "Shaft power P [W]", example="800 hp", optional=True, ge=0, le=1e8) = None
    cq: float | None = Field(None, ge=0, le=0.1, description="Torque coefficient C_Q [-].")
    induced_velocity_model: InducedVelocityModelName = Field("johnson_quartic", description=INDUCED_VELOCITY_MODEL)
    airfoils: NamedAirfoils | None = Field(
        None, description="Named airfoils that rotor.airfoil (or its sections) can reference as {'ref': name}."
    )
    atmosphere: AtmosphereSpec | None = Field(None, description="Air; ISA sea level when absent.")

    @model_validator(mode="after")
    def _one(self) -> PartialPowerRequest:
        if (self.power is None) == (self.cq is None):
            raise PydanticCustomError("power_or_cq", "give exactly one of power or cq")
        return self


class DescentSolution(ResponseModel):
    """One steady axial equilibrium."""

    descent_rate: float = output(
        "Speed of descent −V_c {unit} (negative: the solution is a climb).", "m/s", us_unit="ft/min"
    )
    climb_rate: float = output("Signed axial velocity V_c {unit}.", "m/s", us_unit="ft/min")
    flight_state: str = Field(description="Flight state [-].")
    induced_velocity: float = output("Induced velocity v {unit}.", "m/s")
    momentum_valid: bool = Field(description="Whether momentum theory holds there [-].")
    branch: str = Field(description="Branch or model that produced the induced velocity [-].")


class PartialPowerResponse(AnalysisResponse):
    """Every descent rate that the power and weight allow; the vortex ring can give several."""

    solutions: list[DescentSolution] = Field(
        description="All equilibria in increasing climb rate (fastest descent first); empty when none."
    )
    climb_rate_intervals: list[list[float]] = output(
        "Stretches [V_c,min, V_c,max] {unit} where every climb rate is a solution (flat curves).",
        "m/s",
        us_unit="ft/min",
    )
    message: str = Field(description="Why there is no solution, or how many there are.")
    ct: float = Field(description="Thrust coefficient C_T = W/(ρA(ΩR)²) [-].")
    cq: float = Field(description="Torque coefficient C_Q [-].")
    inflow_ratio: float = Field(description="λ = (C_Q − C_Q0)/C_T [-], Eq. (2.6.58).")
    net_inflow_ratio: float = Field(description="(V_c + v)/v_h = λ/√(C_T/2) [-], Eq. (2.6.59).")
    hover_induced_velocity: float = output("v_h {unit}.", "m/s")
    power: float = output("Shaft power {unit}.", "W")
    hover_power: float = output("Power to hover at this weight {unit}.", "W")
    rpm: float = output("Rotor speed in revolutions per minute, 30Ω/π {unit}.", "rpm", us_unit="rpm")


class AutorotationRequest(ApiModel):
    """Steady vertical autorotation, power off (notes §2.7). The rotor speed is a result, so the rotor
    block's omega/tip_speed is not used."""

    rotor: RotorSpec
    collective: AutorotationCollective
    weight: Weight
    method: Literal["uniform", "bemt"] = Field(
        "uniform",
        description="uniform: uniform-inflow blade element theory (§2.7); bemt: blade element momentum "
        "theory, zero shaft torque from the spanwise dC_Q/dx.",
    )
    stations: int = Field(50, ge=4, le=200, description="Radial stations, with method bemt [-].")
    tip_loss: Literal["prandtl", "none"] = Field("prandtl", description="Tip-loss model, with method bemt.")
    induced_velocity_model: InducedVelocityModelName = Field("johnson_quartic", description=INDUCED_VELOCITY_MODEL)
    airfoils: NamedAirfoils | None = Field(
        None, description="Named airfoils that rotor.airfoil (or its sections) can reference as {'ref': name}."
    )
    atmosphere: AtmosphereSpec | None = Field(None, description="Air; ISA sea level when absent.")


Rows = list[float] | list[list[float] | None]


class AutorotationDistribution(ResponseModel):
    """Spanwise in-plane torque at zero shaft torque: dC_Q/dx < 0 drives the rotor, > 0 is driven (Fig. 2.23)."""

    x: Rows = Field(description="Station x = r/R [-].")
    dcq_dx: Rows = Field(description="Torque gradient dC_Q/dx = (σ/2)(φC_l + C_d)x³ [-].")
    dct_dx: Rows = Field(description="Thrust gradient dC_T/dx [-].")
    inflow_ratio: Rows = Field(description="Local inflow ratio λ(x) [-] (< 0: upflow).")
    angle_of_attack: Rows = output("Angle of attack {unit}.", "deg")
    stalled: list[bool] | list[list[bool] | None] = Field(description="Whether α exceeds the stall angle [-].")


class AutorotationResponse(SweepValidity, AnalysisResponse):
    """Autorotation equilibrium per collective; lists when collective is a list."""

    collective: NullableFloats = output("Collective at 0.75R {unit}.", "deg")
    inflow_ratio: NullableFloats = Field(description="λ < 0, an upflow [-], Eq. (2.7.63).")
    ct: NullableFloats = Field(description="Thrust coefficient C_T [-], Eq. (2.7.62).")
    cq: NullableFloats = Field(description="Torque coefficient, zero in autorotation [-].")
    tip_speed: NullableFloats = output("Tip speed carrying the weight ΩR = √(W/(ρAC_T)) {unit}.", "m/s")
    omega: NullableFloats = output("Rotor speed Ω {unit}.", "rad/s")
    rpm: NullableFloats = output("Rotor speed in revolutions per minute, 30Ω/π {unit}.", "rpm", us_unit="rpm")
    descent_rate: NullableFloats = output("Speed of descent {unit} (slowest equilibrium).", "m/s", us_unit="ft/min")
    climb_rate: NullableFloats = output("Signed axial velocity V_c {unit}.", "m/s", us_unit="ft/min")
    induced_velocity: NullableFloats = output("Induced velocity v {unit}.", "m/s")
    net_inflow_ratio: NullableFloats = Field(description="(V_c + v)/v_h [-], Eq. (2.7.64).")
    flight_state: str | None | list[str | None] = Field(description="Flight state of the descent [-].")
    momentum_valid: bool | None | list[bool | None] = Field(description="Whether momentum theory holds there [-].")
    equilibrium_station: NullableFloats = Field(description="x_e where the in-plane force vanishes [-] (Fig. 2.22).")
    stall_station: NullableFloats = Field(
        description="x_s inboard of which the blade is stalled [-]; null without stall_angle."
    )
    stalled_fraction: NullableFloats = Field(description="Stalled part of the blade span [-].")
    driving_fraction: NullableFloats = Field(description="Driving region (accelerating torque), fraction of span [-].")
    driven_fraction: NullableFloats = Field(description="Driven region (decelerating torque), fraction of span [-].")
    sustainable: bool | None | list[bool | None] = Field(
        description="False when more than 40 % of the span is stalled [-]."
    )
    profile_drag_coefficient: NullableFloats = Field(
        description="C_d0 used [-] (method uniform; with bemt each station has its own C_d, see distribution)."
    )
    hover_induced_velocity: float = output("v_h at this weight {unit}.", "m/s")
    distribution: AutorotationDistribution | None = Field(
        description="Method bemt: the spanwise distribution at C_Q = 0 (lists per collective for a sweep)."
    )


class EnvelopeRequest(ApiModel):
    """Vertical flight envelope at T = W: collective and power from deep descent to fast climb."""

    rotor: RotorSpec
    weight: Weight
    climb_rate: EnvelopeClimbRates = None
    induced_velocity_model: InducedVelocityModelName = Field("johnson_quartic", description=INDUCED_VELOCITY_MODEL)
    airfoils: NamedAirfoils | None = Field(
        None, description="Named airfoils that rotor.airfoil (or its sections) can reference as {'ref': name}."
    )
    atmosphere: AtmosphereSpec | None = Field(None, description="Air; ISA sea level when absent.")


class EnvelopeResponse(SweepValidity, AnalysisResponse):
    """Arrays over the climb rates, ready to plot."""

    climb_rate: list[float] = output("V_c {unit}.", "m/s", us_unit="ft/min")
    climb_ratio: list[float] = Field(description="x = V_c/v_h [-].")
    collective: list[float] = output("Collective at 0.75R for T = W {unit}.", "deg")
    power: list[float] = output("Shaft power required {unit} (negative: the rotor extracts power).", "W")
    induced_power: list[float] = output("Induced power T v {unit}.", "W")
    climb_power: list[float] = output("Climb power T V_c {unit}.", "W")
    profile_power: list[float] = output("Profile power {unit}.", "W")
    induced_velocity: list[float] = output("Induced velocity v {unit}.", "m/s")
    inflow_ratio: list[float] = Field(description="λ = (V_c + v)/(ΩR) [-].")
    flight_state: list[str] = Field(description="Flight state [-].")
    momentum_valid: list[bool] = Field(description="Whether momentum theory holds [-].")
    hover_induced_velocity: float = output("v_h {unit}.", "m/s")
    ct: float = Field(description="Thrust coefficient C_T [-].")
    rpm: float = output("Rotor speed in revolutions per minute, 30Ω/π {unit}.", "rpm", us_unit="rpm")
