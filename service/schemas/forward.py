"""Requests and responses of the forward-flight endpoints (momentum inflow, power required, performance), and the
helicopter block that every forward-flight request shares."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, field_validator, model_validator
from pydantic_core import PydanticCustomError
from scipy.constants import g as STANDARD_GRAVITY

from rotor_engine.forward.performance import PROFILE_MODELS
from rotor_engine.inflow.linear import LINEAR_INFLOW_MODELS

from ..sweeps import PerPoint, PerPointFlag, SweepValidity
from .airfoils import NamedAirfoils
from .base import output
from .common import AnalysisResponse, ApiModel, AtmosphereSpec, ResponseModel, RotorSpec, quantity, sweep

ProfileModelName = Literal[tuple(PROFILE_MODELS)]
LinearInflowModelName = Literal[tuple(LINEAR_INFLOW_MODELS)]
#: Airspeeds go to knots under ?units=us: engineers read power curves in knots.
KNOTS = "kt"


class HelicopterSpec(ApiModel):
    """A single-main-rotor helicopter for the energy method (notes §2.13–2.14). Give weight or mass. The solidity
    σ comes from the main rotor's geometry, the profile drag coefficient C_d0 from its airfoil."""

    weight: quantity(
        "N", "Gross weight W [N]; or give mass", example="7490 lbf", optional=True, ge=0.01, le=1e7
    ) = None
    mass: quantity(
        "kg", "Gross mass m [kg], W = m g₀ (g₀ = 9.80665 m/s^2); or give weight", example="7490 lb", optional=True,
        ge=0.001, le=1e6,
    ) = None
    main_rotor: RotorSpec = Field(
        description="The main rotor, as the rotor block of the axial endpoints; it needs omega or tip_speed."
    )
    induced_power_factor: float = Field(1.15, ge=1, le=3, description="Induced-power factor κ on Glauert's v_i [-].")
    flat_plate_area: quantity(
        "m**2", "Equivalent flat-plate drag area f [m^2]", example="11.8 ft**2", ge=0, le=100
    ) = 0.0
    profile_model: ProfileModelName = Field(
        "empirical_4.65",
        description="Profile-power factor F_0(μ): empirical_4.65 (1 + 4.65μ², default), reversed_exact "
        "(1 + 3μ² + (3/8)μ⁴), tangential (1 + 3μ²) or radial_linear (1 + 4μ²).",
    )
    tail_rotor_power_fraction: float = Field(
        0.0, ge=0, le=1, description="Tail-rotor power as a fraction k_TR of main-rotor power [-]."
    )
    transmission_efficiency: float = Field(1.0, ge=0.1, le=1, description="Transmission efficiency η_m [-].")
    available_power: quantity(
        "W",
        "Shaft power available at sea level (ρ₀ = 1.225 kg/m^3) P_a,SL [W], lapsing as P_a,SL(ρ/ρ₀)^n; needed for "
        "the maximum speed, the climb and the ceilings",
        example="940 hp",
        optional=True,
        gt=0,
        le=1e8,
    ) = None
    power_lapse_exponent: float = Field(1.0, ge=0, le=5, description="Power lapse exponent n [-].")

    @field_validator("main_rotor")
    @classmethod
    def _rotor_speed(cls, rotor: RotorSpec) -> RotorSpec:
        if rotor.omega is None and rotor.tip_speed is None:
            raise PydanticCustomError("rotor_speed", "the main rotor needs omega or tip_speed")
        return rotor

    @model_validator(mode="after")
    def _weight_or_mass(self) -> HelicopterSpec:
        if (self.weight is None) == (self.mass is None):
            raise PydanticCustomError("weight_or_mass", "give exactly one of weight or mass")
        return self

    @property
    def gross_weight(self) -> float:
        """W [N]."""
        return self.weight if self.weight is not None else self.mass * STANDARD_GRAVITY

    @property
    def tip_speed(self) -> float:
        """The main rotor's ΩR [m/s]."""
        rotor = self.main_rotor
        return rotor.tip_speed if rotor.tip_speed is not None else rotor.omega * rotor.radius


class HelicopterRequest(ApiModel):
    """The fields of every request about a helicopter."""

    helicopter: HelicopterSpec
    airfoils: NamedAirfoils | None = Field(
        None, description="Named airfoils that main_rotor.airfoil (or its sections) can reference as {'ref': name}."
    )
    atmosphere: AtmosphereSpec | None = Field(None, description="Air; ISA sea level when absent.")


class HelicopterAnswer(AnalysisResponse):
    """What every answer about a helicopter reports of it."""

    weight: float = output("Gross weight W {unit}.", "N")
    tip_speed: float = output("Main-rotor tip speed ΩR {unit}.", "m/s")
    solidity: float = Field(description="Main-rotor thrust-weighted solidity σ [-].")
    profile_drag_coefficient: float = Field(description="Blade profile drag coefficient C_d0 [-] (see models).")


# --- POST /v1/forward/inflow ---------------------------------------------------------------------------------------


class InflowRequest(ApiModel):
    """Glauert's momentum inflow of a rotor in forward flight and the first-harmonic inflow gradients of a linear
    inflow model (notes §2.8–2.9). ct, advance_ratio and disk_angle are operating variables: each a number or a
    list (lists of equal lengths)."""

    ct: sweep("Thrust coefficient C_T = T/(ρA(ΩR)²) [-]; a number or a list (sweep).", ge=1e-5, le=0.1)
    advance_ratio: sweep("Advance ratio μ = V cos α/(ΩR) [-]; a number or a list (sweep).", ge=0, le=5)
    disk_angle: sweep(
        "Angle α from the flight path to the disk plane, positive nose-down (disk tilted forward) [deg]; a number "
        "or a list (sweep).",
        gt=-90,
        lt=90,
        unit="deg",
        example="-0.07 rad",
    ) = 0.0
    induced_power_factor: float = Field(
        1.0, ge=1, le=3, description="Induced-power factor κ on the induced inflow, λ_i = κ(λ′ − λ_c) [-]."
    )
    inflow_model: LinearInflowModelName = Field(
        "uniform",
        description="Linear inflow model of k_x, k_y: uniform (default), glauert, coleman, drees, white_blake, "
        "howlett or pitt_peters (static gains).",
    )


class NondimensionalAnswer(ResponseModel):
    """The fields every answer carries, for an analysis without air."""

    models: dict[str, str] = Field(description="Model used for each part of the analysis.")
    warnings: list[str] = Field(description="Validity warnings, each led by its code (e.g. momentum_nonunique).")
    units: dict[str, str] = Field(default_factory=dict, description="Unit of each dimensional output field [-].")


class InflowResponse(SweepValidity, NondimensionalAnswer):
    """Momentum inflow and inflow gradients; per-point fields are lists when any operating variable is a list."""

    ct: PerPoint = Field(description="Thrust coefficient C_T [-].")
    advance_ratio: PerPoint = Field(description="Advance ratio μ [-].")
    disk_angle: PerPoint = output("Disk angle α, positive nose-down {unit}.", "deg")
    climb_inflow_ratio: PerPoint = Field(description="Free-stream inflow λ_c = μ tan α [-].")
    inflow_ratio: PerPoint = Field(description="Total inflow λ = λ_c + λ_i, positive down; the largest root [-].")
    induced_inflow_ratio: PerPoint = Field(description="Induced inflow λ_i = κ(λ′ − λ_c) [-].")
    wake_skew_angle: PerPoint = output("Wake skew angle χ = atan2(μ, λ) {unit}: 0 axial, 90 edgewise.", "deg")
    kx: PerPoint = Field(description="Longitudinal inflow gradient k_x of λ_i(1 + k_x x cos ψ + k_y x sin ψ) [-].")
    ky: PerPoint = Field(description="Lateral inflow gradient k_y [-] (ψ = 0 downwind, 90° advancing).")
    roots: list[list[float] | None] | list[float] = Field(
        description="Every momentum root λ (κ applied), largest first [-]: one where the root is unique; for a "
        "sweep, one such list per point.",
        union_mode="left_to_right",  # a sweep's rows first: the smart mode tried list[float] on each of them
    )
    momentum_unique: PerPointFlag = Field(
        description="Whether the momentum equation has a single root [-] (false: μ ≤ 0.43869√C_T in descent, "
        "where momentum theory does not hold)."
    )
    converged: PerPointFlag = Field(description="Whether Newton's iteration met |Δλ′| < 1e-13 [-].")
    residual: PerPoint = Field(description="|λ′ − λ_c − C_T/(2√(μ² + λ′²))| at the largest root [-].")
    iterations: int = Field(description="Newton iterations of the slowest point [-].")


# --- POST /v1/forward/power ----------------------------------------------------------------------------------------

Speed = sweep(
    "Airspeed V along the flight path [m/s]; a number or a list (sweep).",
    ge=0,
    le=200,
    unit="m/s",
    example="120 kt",
)
ForwardClimbRate = sweep(
    "Climb rate V_c, positive up [m/s]; in hover (speed 0) at least 0 (axial descent: the descent endpoints); a "
    "number or a list (sweep).",
    ge=-50,
    le=50,
    unit="m/s",
    example="500 ft/min",
)


class PowerRequest(HelicopterRequest):
    """Power required in steady flight by the energy method (notes §2.13): per airspeed, with a climb rate. speed
    and climb_rate are operating variables (lists of equal lengths)."""

    speed: Speed
    climb_rate: ForwardClimbRate = 0.0


class PowerResponse(SweepValidity, HelicopterAnswer):
    """The power-curve breakdown; per-point fields are lists when speed or climb_rate is a list."""

    speed: PerPoint = output("Airspeed V {unit}.", "m/s", us_unit=KNOTS)
    climb_rate: PerPoint = output("Climb rate V_c {unit}.", "m/s", us_unit="ft/min")
    advance_ratio: PerPoint = Field(description="Advance ratio μ = V/(ΩR) [-].")
    ct: PerPoint = Field(description="Thrust coefficient C_T = W/(ρA(ΩR)²) [-].")
    blade_loading: PerPoint = Field(description="Blade loading C_T/σ [-].")
    induced_velocity: PerPoint = output("Induced velocity κv_i, κ included {unit}.", "m/s")
    induced_power: PerPoint = output("Induced power κWv_i {unit}.", "W")
    profile_power: PerPoint = output("Profile power (σC_d0/8)ρA(ΩR)³F_0(μ) {unit}.", "W")
    parasite_power: PerPoint = output("Parasite power ½ρfV³ {unit}.", "W")
    climb_power: PerPoint = output("Climb power WV_c {unit}.", "W")
    main_rotor_power: PerPoint = output("Main-rotor power P_MR, the sum of the four {unit}.", "W")
    required_power: PerPoint = output("Power required P_req = (1 + k_TR)P_MR/η_m {unit}.", "W")


# --- POST /v1/forward/performance ----------------------------------------------------------------------------------


class PerformanceRequest(HelicopterRequest):
    """Hover power, best endurance and best range speeds, and with the helicopter's available_power the maximum
    speed, the best climb and the hover, absolute and service ceilings (energy method, notes §2.13–2.14), at the
    atmosphere's altitude. The ceilings are altitudes of the ICAO standard atmosphere with the request's
    temperature offset."""


class PerformanceResponse(HelicopterAnswer):
    """Performance at one altitude; the fields that need the available power are null without it."""

    hover_power: float = output("Power required in hover out of ground effect, P_req(0) {unit}.", "W")
    best_endurance_speed: float = output("Best-endurance speed V_be, where P_req is least {unit}.", "m/s",
                                         us_unit=KNOTS)
    best_endurance_power: float = output("Power required at V_be, P_req(V_be) {unit}.", "W")
    best_range_speed: float = output("Best-range speed V_br, where P_req/V is least {unit}.", "m/s", us_unit=KNOTS)
    best_range_power: float = output("Power required at V_br, P_req(V_br) {unit}.", "W")
    available_power: float | None = output("Shaft power available at the altitude P_a = P_a,SL(ρ/ρ₀)^n {unit}.", "W")
    max_speed: float | None = output(
        "Maximum level speed, the largest V with P_req(V) = P_a {unit}; null without level flight.", "m/s",
        us_unit=KNOTS,
    )
    max_rate_of_climb: float | None = output(
        "Largest rate of climb (P_a η_m/(1 + k_TR) − P_MR(V_be))/W {unit}.", "m/s", us_unit="ft/min"
    )
    max_rate_of_climb_speed: float | None = output("Speed of the largest rate of climb, V_be {unit}.", "m/s",
                                                   us_unit=KNOTS)
    hover_ceiling: float | None = output(
        "Hover ceiling out of ground effect, where P_req(0) = P_a {unit}; null when unreachable.", "m"
    )
    absolute_ceiling: float | None = output("Absolute ceiling, where the best rate of climb is 0 {unit}.", "m")
    service_ceiling: float | None = output(
        "Service ceiling, where the best rate of climb is 0.508 m/s (100 ft/min) {unit}.", "m"
    )
    absolute_ceiling_speed: float | None = output("Best-endurance speed at the absolute ceiling {unit}.", "m/s",
                                                  us_unit=KNOTS)
    service_ceiling_speed: float | None = output("Best-endurance speed at the service ceiling {unit}.", "m/s",
                                                 us_unit=KNOTS)
    hover_ceiling_blade_loading: float | None = Field(description="Blade loading C_T/σ at the hover ceiling [-].")
    absolute_ceiling_blade_loading: float | None = Field(
        description="Blade loading C_T/σ at the absolute ceiling [-]."
    )
    service_ceiling_blade_loading: float | None = Field(description="Blade loading C_T/σ at the service ceiling [-].")

