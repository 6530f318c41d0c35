"""Requests and responses of the axial-flight endpoints (hover and climb)."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator
from pydantic_core import PydanticCustomError

from rotor_engine.inflow.induced_velocity import InducedVelocityModelName

from ..sweeps import SweepValidity
from .airfoils import NamedAirfoils
from .base import control_angle, output
from .common import (
    MAX_TIP_SPEED,
    MIN_TIP_SPEED,
    AnalysisResponse,
    ApiModel,
    AtmosphereSpec,
    Radius,
    RotorSpec,
    Weight,
    quantity,
    sweep,
)

THRUST = "Rotor thrust T [N]; a number or a list (sweep)."
Thrust = sweep(THRUST, ge=0.01, le=1e7, unit="N", example="16000 lbf")
ClimbRate = sweep(
    "Axial climb velocity V_c [m/s], >= 0 (hover 0); a number or a list (sweep).",
    ge=0,
    le=200,
    unit="m/s",
    example="500 ft/min",
)
Collective = control_angle("Collective pitch θ_0.75, the blade pitch at 0.75R", optional=True, example="0.1 rad")
OptionalThrust = sweep(THRUST, ge=0.01, le=1e7, optional=True, unit="N", example="16000 lbf")
#: Smallest thrust coefficient accepted [-]: below it the trim stops at its absolute resolution (about 1e-19) and
#: the induced-power factor, C_Pi/(C_T λ_i), grows without bound (5e-324 gave 7.8e23, "converged").
MIN_THRUST_COEFFICIENT = 1e-12
ThrustCoefficient = sweep(
    "Thrust coefficient C_T = T/(ρA(ΩR)²) [-], at least 1e-12; a number or a list (sweep).",
    ge=MIN_THRUST_COEFFICIENT,
    le=0.1,
    optional=True,
)
FloatOrList = float | list[float]
NullableFloats = float | None | list[float | None]
SignedClimbRate = sweep(
    "Axial velocity V_c [m/s], positive in climb, negative in descent; a number or a list (sweep).",
    ge=-200,
    le=200,
    unit="m/s",
    example="-1500 ft/min",
)
INDUCED_VELOCITY_MODEL = (
    "Induced-velocity model of the vortex-ring and turbulent-wake states: johnson_quartic "
    "(Johnson/Leishman quartic), young (Young 1978, piecewise linear) or johnson_cubic."
)


class MomentumRequest(ApiModel):
    """Actuator-disk analysis of a rotor in axial flight, climb to deep descent (notes §1.1, §2.3, §2.5.3)."""

    thrust: Thrust
    radius: Radius
    climb_rate: SignedClimbRate = 0.0
    induced_velocity_model: InducedVelocityModelName = Field("johnson_quartic", description=INDUCED_VELOCITY_MODEL)
    omega: quantity(
        "rad/s", "Rotor speed Ω [rad/s]; gives ct and inflow_ratio", example="258 rpm", optional=True, ge=0.1, le=5000
    ) = None
    induced_power_factor: float = Field(
        1.0, ge=1, le=3, description="Induced-power factor κ on the ideal induced power [-]."
    )
    atmosphere: AtmosphereSpec | None = Field(None, description="Air; ISA sea level when absent.")

    @model_validator(mode="after")
    def _tip_speed(self) -> MomentumRequest:
        if self.omega is not None and not MIN_TIP_SPEED <= self.omega * self.radius <= MAX_TIP_SPEED:
            raise PydanticCustomError(
                "tip_speed_range",
                "omega * radius must lie in [{low}, {high}] m/s",
                {"low": MIN_TIP_SPEED, "high": MAX_TIP_SPEED},
            )
        return self


class MomentumResponse(SweepValidity, AnalysisResponse):
    """Momentum-theory results; per-point fields are lists when any operating variable is a list."""

    thrust: FloatOrList = output("Thrust T {unit}.", "N")
    climb_rate: FloatOrList = output("Climb velocity V_c {unit}.", "m/s", us_unit="ft/min")
    induced_velocity: FloatOrList = output("Induced velocity at the disk v {unit}.", "m/s")
    hover_induced_velocity: FloatOrList = output(
        "Hover induced velocity v_h = sqrt(T/(2ρA)) {unit}, Eq. (1.1.8).", "m/s"
    )
    far_wake_velocity: NullableFloats = output(
        "Induced velocity in the far wake w = 2v {unit}, Eq. (1.1.7); null where momentum theory fails.", "m/s"
    )
    mass_flow: FloatOrList = output("Mass flow through the disk ρA(V_c + v) {unit}, Eq. (1.1.1).", "kg/s")
    induced_power: FloatOrList = output("Induced power κ T v {unit}.", "W")
    climb_power: FloatOrList = output("Climb power T V_c {unit}.", "W")
    ideal_power: FloatOrList = output("Ideal power T (V_c + v) (κ = 1) {unit}.", "W")
    power: FloatOrList = output("Power κ T v + T V_c {unit}.", "W")
    disk_loading: FloatOrList = output("Disk loading T/A {unit}.", "N/m**2")
    power_loading: NullableFloats = output("Power loading T/P {unit}; null where P <= 0.", "N/W")
    climb_ratio: FloatOrList = Field(description="x = V_c/v_h [-].")
    induced_velocity_ratio: FloatOrList = Field(description="v/v_h [-].")
    flight_state: str | list[str] = Field(
        description="Flight state: normal_working, vortex_ring, turbulent_wake or windmill_brake [-]."
    )
    momentum_valid: bool | list[bool] = Field(description="Whether momentum theory holds at the point [-].")
    branch: str | list[str] = Field(description="Which branch or model produced the induced velocity [-].")
    ct: FloatOrList | None = Field(description="Thrust coefficient C_T [-]; null without omega.")
    inflow_ratio: FloatOrList | None = Field(description="Inflow ratio λ = (V_c + v)/(ΩR) [-]; null without omega.")
    disk_area: float = output("Disk area A = πR² {unit}.", "m**2")


class OneOperatingVariable(ApiModel):
    """Exactly one of collective, thrust or ct sets the operating point."""

    collective: Collective = None
    thrust: OptionalThrust = None
    ct: ThrustCoefficient = None

    @model_validator(mode="after")
    def _one_operating_variable(self) -> OneOperatingVariable:
        given = [name for name in ("collective", "thrust", "ct") if getattr(self, name) is not None]
        if len(given) != 1:
            raise PydanticCustomError(
                "operating_variable",
                "give exactly one of collective, thrust or ct (got {given})",
                {"given": ", ".join(given) or "none"},
            )
        return self


class BladeElementRequest(OneOperatingVariable):
    """Uniform-inflow blade element analysis in any axial state (notes §2.1–2.4, §2.6). Give exactly one of
    collective, thrust or ct (thrust and ct trim the collective, in descent too). Points are classified one by
    one: hover and climb by momentum theory, descent (climb_rate < 0) by the induced-velocity curve."""

    rotor: RotorSpec
    climb_rate: SignedClimbRate = 0.0
    induced_velocity_model: InducedVelocityModelName = Field(
        "johnson_quartic", description=INDUCED_VELOCITY_MODEL + " Used at the descent points."
    )
    tip_loss: Literal["none", "betz"] = Field(
        "none", description="Tip-loss model: none, or Betz's effective radius B (hover and climb points only)."
    )
    induced_power_factor: float = Field(1.0, ge=1, le=3, description="Induced-power factor κ [-].")
    airfoils: NamedAirfoils | None = Field(
        None, description="Named airfoils that rotor.airfoil (or its sections) can reference as {'ref': name}."
    )
    atmosphere: AtmosphereSpec | None = Field(None, description="Air; ISA sea level when absent.")


PER_POINT = " Null at a point outside the model's validity (see valid and errors)."


class BladeElementResponse(SweepValidity, AnalysisResponse):
    """Uniform-inflow BET results; per-point fields are lists when any operating variable is a list, null at the
    points outside validity."""

    collective: NullableFloats = output("Collective pitch at 0.75R {unit}.", "deg")
    climb_rate: NullableFloats = output("Climb velocity V_c {unit}, negative in descent.", "m/s", us_unit="ft/min")
    ct: NullableFloats = Field(description="Thrust coefficient C_T [-], Eq. (2.1.14); negative for a hover point "
                               "whose blade pushes air up (the mirror image of the positive one).")
    cq: NullableFloats = Field(description="Torque coefficient C_Q [-], Eq. (2.2.17).")
    cp: NullableFloats = Field(description="Power coefficient C_P = C_Q [-], Eq. (2.2.20).")
    ct_over_sigma: NullableFloats = Field(description="Blade loading C_T/σ [-].")
    mean_lift_coefficient: NullableFloats = Field(description="Mean lift coefficient 6C_T/σ [-].")
    mean_angle_of_attack: NullableFloats = output("Mean angle of attack 6C_T/(σa) {unit}.", "deg")
    profile_drag_coefficient: NullableFloats = Field(description="C_d0 at the mean angle of attack [-], Eq. (2.2.27).")
    inflow_ratio: NullableFloats = Field(description="Inflow ratio λ = (V_c + v)/(ΩR) [-].")
    induced_velocity: NullableFloats = output("Induced velocity v {unit}.", "m/s")
    tip_loss_factor: NullableFloats = Field(description="Betz effective radius B [-] (1 without tip loss), §2.4.")
    thrust: NullableFloats = output("Thrust T {unit}.", "N")
    torque: NullableFloats = output("Shaft torque Q {unit}.", "N*m")
    power: NullableFloats = output("Shaft power P = QΩ {unit}, Eq. (2.2.19).", "W")
    induced_power: NullableFloats = output("Induced power κ T v {unit}.", "W")
    climb_power: NullableFloats = output("Climb power T V_c {unit}.", "W")
    profile_power: NullableFloats = output("Profile power {unit}.", "W")
    figure_of_merit: NullableFloats = Field(
        description="Ideal momentum power T(V_c + v) over shaft power [-]: the figure of merit, Eq. (2.2.26), in "
        "hover; null in descent."
    )
    flight_state: str | None | list[str | None] = Field(
        description="Flight state of each point: normal_working in hover and climb; in descent from x = V_c/v_h "
        "(vortex_ring, turbulent_wake or windmill_brake) [-]."
    )
    momentum_valid: bool | None | list[bool | None] = Field(
        description="Whether momentum theory holds at the point [-] (false in the vortex ring and turbulent wake)."
    )
    solidity: float = Field(description="Thrust-weighted solidity σ [-].")
    omega: float = output("Rotor speed Ω {unit}.", "rad/s")
    tip_speed: float = output("Tip speed ΩR {unit}.", "m/s")
    rpm: float = output("Rotor speed in revolutions per minute, 30Ω/π {unit}.", "rpm", us_unit="rpm")


ExcessPower = sweep(
    "Power above the hover power ΔP [W], >= 0; a number or a list (sweep).",
    ge=0,
    le=1e8,
    optional=True,
    unit="W",
    example="150 hp",
)
OptionalClimbRate = sweep(
    "Axial climb velocity V_c [m/s], >= 0; a number or a list (sweep).",
    ge=0,
    le=200,
    optional=True,
    unit="m/s",
    example="500 ft/min",
)


class ClimbRequest(ApiModel):
    """Vertical climb (notes §2.3): give climb_rate for the power curve, or excess_power for the climb rate.

    The rotor is either a momentum disk (`radius`, with an optional constant `profile_power`) or a full
    `rotor` block analysed by uniform-inflow BET (profile power from its airfoil)."""

    weight: Weight
    radius: quantity(
        "m", "Rotor radius R [m] (momentum disk); or give rotor", example="26.8 ft", optional=True, ge=0.01, le=50
    ) = None
    rotor: RotorSpec | None = Field(None, description="Rotor analysed by uniform-inflow BET; or give radius.")
    climb_rate: OptionalClimbRate = None
    excess_power: ExcessPower = None
    induced_power_factor: float = Field(1.0, ge=1, lt=2, description="Induced-power factor κ [-].")
    profile_power: quantity(
        "W", "Profile power of the momentum disk [W] (with radius)", example="300 hp", ge=0, le=1e8
    ) = 0.0
    airfoils: NamedAirfoils | None = Field(
        None, description="Named airfoils that rotor.airfoil (or its sections) can reference as {'ref': name}."
    )
    atmosphere: AtmosphereSpec | None = Field(None, description="Air; ISA sea level when absent.")

    @model_validator(mode="after")
    def _exclusive(self) -> ClimbRequest:
        if (self.radius is None) == (self.rotor is None):
            raise PydanticCustomError("rotor_or_radius", "give exactly one of radius or rotor")
        if (self.climb_rate is None) == (self.excess_power is None):
            raise PydanticCustomError("climb_or_power", "give exactly one of climb_rate or excess_power")
        if self.rotor is not None and self.profile_power:
            raise PydanticCustomError("profile_with_rotor", "profile_power applies to a momentum disk (radius) only")
        if self.rotor is not None and self.excess_power is not None:
            raise PydanticCustomError(
                "power_with_rotor", "excess_power uses momentum theory: give radius (profile power cancels out)"
            )
        return self


class ClimbResponse(SweepValidity, AnalysisResponse):
    """Power curve (climb_rate given) or climb rate from excess power (excess_power given); the fields of
    the other mode are null."""

    climb_rate: FloatOrList = output(
        "Climb velocity V_c {unit}: the input, or the exact momentum solution.", "m/s", us_unit="ft/min"
    )
    induced_velocity: FloatOrList = output("Induced velocity v at that climb rate {unit}.", "m/s")
    hover_induced_velocity: float = output("Hover induced velocity v_h {unit}.", "m/s")
    power: FloatOrList | None = output("Power required κTv + TV_c + profile {unit}.", "W")
    induced_power: FloatOrList | None = output("Induced power κTv {unit}.", "W")
    climb_power: FloatOrList | None = output("Climb power T V_c {unit}.", "W")
    profile_power: FloatOrList | None = output("Profile power {unit}.", "W")
    hover_power: FloatOrList | None = output("Power required in hover {unit}.", "W")
    excess_power: FloatOrList = output("Power above hover ΔP {unit}.", "W")
    small_climb_rate: FloatOrList | None = output(
        "The notes' small-climb approximation V_c ≈ 2ΔP/W (Eq. 2.3.34; 2ΔP/((2 − κ)W) with κ) {unit}.",
        "m/s",
        us_unit="ft/min",
    )
    relative_difference: FloatOrList | None = Field(description="(small_climb_rate − climb_rate)/climb_rate [-].")
    small_climb_valid: bool | list[bool] | None = Field(
        description="Whether ΔP/(T v_h) < 0.1, where the small-climb approximation is within about 5 % [-]."
    )


class BemtRequest(OneOperatingVariable):
    """Blade element momentum theory in axial flight (notes §2.4–2.6): the inflow λ(x) of every annulus.
    Give exactly one of collective, thrust or ct (thrust and ct trim the collective, in climb and descent).
    Points are classified one by one: in descent (climb_rate < 0) each annulus follows the chosen
    induced-velocity curve locally; a hover point whose blade pushes no air down (zero or negative thrust) is
    solved as the mirror image of the positive one (flow up through the disk)."""

    rotor: RotorSpec
    climb_rate: SignedClimbRate = 0.0
    induced_velocity_model: InducedVelocityModelName = Field(
        "johnson_quartic", description=INDUCED_VELOCITY_MODEL + " Used per annulus in descent."
    )
    stations: int = Field(50, ge=4, le=500, description="Number of radial stations (cell midpoints) [-].")
    station_spacing: Literal["uniform", "cosine"] = Field(
        "uniform", description="Radial cells: uniform, or cosine (clustered toward the tip)."
    )
    tip_loss: Literal["prandtl", "none"] = Field("prandtl", description="Tip-loss model: Prandtl's F, or none.")
    root_loss: bool = Field(
        False, description="Apply Prandtl's loss at the root cut-out too (hover and climb points with positive thrust)."
    )
    include_distribution: bool = Field(True, description="Return the spanwise distribution.")
    airfoils: NamedAirfoils | None = Field(
        None, description="Named airfoils that rotor.airfoil (or its sections) can reference as {'ref': name}."
    )
    atmosphere: AtmosphereSpec | None = Field(None, description="Air; ISA sea level when absent.")


Matrix = list[float] | list[list[float] | None]


class BemtDistribution(ApiModel):
    """Spanwise results; each field is a list over stations, or (for a sweep) a list of such lists."""

    x: Matrix = Field(description="Station x = r/R [-].")
    inflow_ratio: Matrix = Field(description="Local inflow ratio λ(x) [-], Eq. (2.5.38).")
    inflow_angle: Matrix = output("Inflow angle φ = λ/x {unit}.", "deg")
    angle_of_attack: Matrix = output("Angle of attack α = θ − φ {unit}.", "deg")
    lift_coefficient: Matrix = Field(description="Section lift coefficient C_l [-].")
    drag_coefficient: Matrix = Field(description="Section drag coefficient C_d [-].")
    tip_loss_factor: Matrix = Field(description="Prandtl loss factor F [-].")
    dct_dx: Matrix = Field(description="Thrust gradient dC_T/dx = (σ/2) C_l x² [-].")
    dcq_dx: Matrix = Field(description="Torque gradient dC_Q/dx = (σ/2)(φ C_l + C_d) x³ [-].")
    stalled: list[bool] | list[list[bool] | None] = Field(description="Whether α exceeds the stall angle [-].")
    negative_inflow: list[bool] | list[list[bool] | None] | None = Field(
        None, description="Descent only: stations with upflow through the annulus, λ < 0 [-]."
    )
    momentum_valid: list[bool] | list[list[bool] | None] | None = Field(
        None, description="Descent only: stations where annulus momentum theory holds [-]."
    )
    flight_state: list[str] | list[list[str] | None] | None = Field(
        None, description="Descent only: the local flight state of each annulus [-]."
    )
    r: Matrix = output("Station radius r = xR {unit}.", "m")
    dt_dr: Matrix = output("Thrust per unit span dT/dr = ρA(ΩR)²(dC_T/dx)/R {unit}; ∫dT/dr dr = T.", "N/m",
                           us_unit="lbf/ft")
    dq_dr: Matrix = output("Torque per unit span dQ/dr = ρA(ΩR)² dC_Q/dx {unit} (N·m per m); ∫dQ/dr dr = Q.", "N")
    velocity: Matrix = output("Section speed U = ΩR√(x² + λ²) {unit}.", "m/s")
    chord: Matrix = output("Chord c(x) {unit}.", "m")
    mach_number: Matrix | None = Field(
        description="Section Mach number U/a [-]; null when the atmosphere gives no speed of sound (a density alone)."
    )
    reynolds_number: Matrix | None = Field(
        description="Section Reynolds number ρUc/μ [-], μ by Sutherland's law at the air's temperature (ICAO: "
        "μ = 1.458e-6 T^1.5/(T + 110.4) Pa s); null when the atmosphere gives no temperature (a density alone)."
    )


class BemtResponse(SweepValidity, AnalysisResponse):
    """BEMT totals (lists for a sweep, null at the points outside validity), the spanwise distribution and the
    solver's convergence."""

    collective: NullableFloats = output("Collective pitch at 0.75R {unit}.", "deg")
    climb_rate: NullableFloats = output("Climb velocity V_c {unit}.", "m/s", us_unit="ft/min")
    ct: NullableFloats = Field(description="Thrust coefficient C_T = ∫dC_T [-].")
    cq: NullableFloats = Field(description="Torque coefficient C_Q [-].")
    cp: NullableFloats = Field(description="Power coefficient C_P = C_Q [-].")
    ct_over_sigma: NullableFloats = Field(description="Blade loading C_T/σ [-].")
    inflow_ratio: NullableFloats = Field(description="Disk-mean inflow ratio 2∫λx dx/(1 − x0²) [-].")
    thrust: NullableFloats = output("Thrust T {unit}.", "N")
    torque: NullableFloats = output("Shaft torque Q {unit}.", "N*m")
    power: NullableFloats = output("Shaft power P {unit}.", "W")
    induced_power: NullableFloats = output("Induced power ∫(λ − λ_c) dC_T, dimensional {unit}.", "W")
    climb_power: NullableFloats = output("Climb power T V_c {unit}.", "W")
    profile_power: NullableFloats = output("Profile power {unit}.", "W")
    figure_of_merit: NullableFloats = Field(
        description="Ideal momentum power over shaft power [-] (the FM in hover; a mirrored hover point's is its "
        "mirror image's, with |C_T|); null in descent."
    )
    induced_power_factor: NullableFloats = Field(
        description="κ = induced power over the ideal momentum induced power [-]; null in descent."
    )
    flight_state: str | None | list[str | None] = Field(description="Flight state of the disk, from x = V_c/v_h [-].")
    momentum_valid: bool | None | list[bool | None] = Field(
        description="Whether momentum theory holds for the disk [-]."
    )
    converged: bool | None | list[bool | None] = Field(
        description="Whether the inflow iteration met its tolerance [-]."
    )
    iterations: int = Field(description="Inflow iterations used (largest over the points) [-].")
    residual: NullableFloats = Field(description="Largest blade-element minus momentum thrust residual per point [-].")
    solidity: float = Field(description="Thrust-weighted solidity σ [-].")
    omega: float = output("Rotor speed Ω {unit}.", "rad/s")
    tip_speed: float = output("Tip speed ΩR {unit}.", "m/s")
    rpm: float = output("Rotor speed in revolutions per minute, 30Ω/π {unit}.", "rpm", us_unit="rpm")
    distribution: BemtDistribution | None = Field(
        description="Spanwise results; null when include_distribution is false."
    )
