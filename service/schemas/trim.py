"""Request and response of ``POST /v1/trim``: propulsive (free-flight) trim of a single-main-rotor helicopter, or
wind-tunnel trim of its rotor (notes ch. 4)."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator
from pydantic_core import PydanticCustomError

from rotor_engine.forward.trim import WIND_TUNNEL_TARGETS

from ..sweeps import PerPoint, PerPointFlag, SweepValidity
from .base import output
from .common import AnalysisResponse, ApiModel, quantity
from .forward import KNOTS, HelicopterRequest, HelicopterSpec, Speed
from .forward_rotor import RotorModelOptions

LENGTH_EXAMPLE = "1 ft"
#: Optional per-point answers (null for the whole answer when the trim has no such quantity, e.g. in a tunnel).
MaybePerPoint = PerPoint | None


class CgSpec(ApiModel):
    """Position of the centre of gravity relative to the main-rotor shaft."""

    forward: quantity("m", "C.g. forward of the shaft [m]", example=LENGTH_EXAMPLE, ge=-20, le=20) = 0.0
    lateral: quantity("m", "C.g. toward the ψ = 90° (advancing) side of the shaft [m]", example=LENGTH_EXAMPLE, ge=-20,
                      le=20) = 0.0


class TailRotorSpec(ApiModel):
    """Tail rotor position; its thrust balances the main-rotor torque, T_TR = Q/ℓ, toward ψ = 90°."""

    arm: quantity("m", "Distance ℓ of the tail-rotor hub aft of the main-rotor shaft [m]", example="30 ft", gt=0,
                  le=100)
    height: quantity("m", "Height of the tail-rotor hub above the c.g. [m]", example=LENGTH_EXAMPLE, ge=-20,
                     le=20) = 0.0


class TrimHelicopterSpec(HelicopterSpec):
    """The helicopter block of the forward-flight endpoints, with the geometry trim needs; the main rotor's flap
    properties (lock_number, flap_inertia or blade_mass_per_length; flap_frequency, or hinge_offset and/or
    flap_spring; pitch_flap_coupling) come from its rotor block."""

    hub_height: quantity(
        "m", "Height h of the main-rotor hub above the c.g. [m]; positive for an articulated rotor (ν_β = 1), whose "
        "moments trim only through it", example="6 ft", ge=-20, le=20,
    )
    cg: CgSpec = Field(default_factory=CgSpec, description="C.g. position; default on the shaft.")
    tail_rotor: TailRotorSpec | None = Field(
        None, description="Tail rotor; without it the roll angle and the side-force balance are left out."
    )


TrimKind = Literal["free_flight", "wind_tunnel"]
WindTunnelTarget = Literal[WIND_TUNNEL_TARGETS]


class TrimRequest(HelicopterRequest, RotorModelOptions):
    """Trim per airspeed (speed: a number or a list, trimmed by continuation in the given order). free_flight:
    controls, shaft angle, inflow and (with a tail rotor) roll angle for steady straight flight; wind_tunnel: at a
    prescribed shaft_angle, controls and inflow giving the weight's C_T with zero flapping (or zero hub moments)."""

    helicopter: TrimHelicopterSpec
    speed: Speed
    climb_rate: quantity(
        "m/s", "Climb rate V_c = V sin γ_fp, positive up, at most the speed [m/s]; or give flight_path_angle",
        example="500 ft/min", optional=True, ge=-50, le=50,
    ) = None
    flight_path_angle: quantity(
        "deg", "Flight-path angle γ_fp, positive in climb [deg]; or give climb_rate; default level flight",
        example="0.05 rad", optional=True, gt=-90, lt=90,
    ) = None
    trim: TrimKind = Field("free_flight", description="free_flight (propulsive trim, default) or wind_tunnel.")
    shaft_angle: quantity(
        "deg", "Prescribed hub-plane angle from the free stream, positive nose-down, for wind_tunnel [deg]",
        example="-0.05 rad", optional=True, gt=-90, lt=90,
    ) = None
    wind_tunnel_target: WindTunnelTarget = Field(
        "zero_flapping", description="What the wind-tunnel cyclic trims out: zero_flapping (β₁c = β₁s = 0, default) "
        "or zero_hub_moments (a spring rotor, ν_β > 1)."
    )

    @model_validator(mode="after")
    def _flight_condition(self) -> TrimRequest:
        if self.climb_rate is not None and self.flight_path_angle is not None:
            raise PydanticCustomError("climb_exclusive", "give climb_rate or flight_path_angle, not both")
        tunnel = self.trim == "wind_tunnel"
        if tunnel != (self.shaft_angle is not None):
            raise PydanticCustomError("tunnel_shaft_angle", "shaft_angle goes with trim wind_tunnel, and only there")
        if tunnel and (self.climb_rate is not None or self.flight_path_angle is not None):
            raise PydanticCustomError("tunnel_climb", "a wind-tunnel trim has no flight path: leave out climb_rate "
                                      "and flight_path_angle")
        return self


class TrimResponse(SweepValidity, AnalysisResponse):
    """The trimmed state per airspeed; per-point fields are lists for a sweep, with null at the points that did not
    trim (see errors). Angles and controls in the hub plane unless named."""

    speed: PerPoint = output("Airspeed V {unit}.", "m/s", us_unit=KNOTS)
    flight_path_angle: MaybePerPoint = output("Flight-path angle γ_fp, positive in climb {unit}; null in a "
                                              "wind tunnel.", "deg")
    shaft_angle: PerPoint = output("Shaft angle α of the hub plane from the flight path, positive nose-down {unit}.",
                                   "deg")
    fuselage_pitch: MaybePerPoint = output("Fuselage pitch attitude γ_fp − α, nose-up positive {unit}; null in a "
                                           "wind tunnel.", "deg")
    roll_angle: MaybePerPoint = output("Roll angle φ about the flight path, ψ = 90° side down positive {unit}; 0 "
                                       "without a tail rotor, null in a wind tunnel.", "deg")
    collective: PerPoint = output("Collective θ at 0.75R (control value) {unit}.", "deg")
    collective_root: PerPoint = output("Collective at the root (x = 0) {unit}.", "deg")
    theta_1c: PerPoint = output("Lateral cyclic θ₁c, hub plane, control value {unit}.", "deg")
    theta_1s: PerPoint = output("Longitudinal cyclic θ₁s, hub plane, control value {unit}.", "deg")
    beta_0: PerPoint = output("Coning β₀ {unit}.", "deg")
    beta_1c: PerPoint = output("Hub-plane flapping β₁c {unit}.", "deg")
    beta_1s: PerPoint = output("Hub-plane flapping β₁s {unit}.", "deg")
    tip_path_plane_angle: PerPoint = output("Tip-path-plane angle α + β₁c from the flight path {unit}.", "deg")
    inflow_ratio: PerPoint = Field(description="Hub-plane inflow λ, positive down [-].")
    advance_ratio: PerPoint = Field(description="Advance ratio μ = V cos α/(ΩR) [-].")
    ct: PerPoint = Field(description="Thrust coefficient C_T [-].")
    ch: PerPoint = Field(description="Hub-plane in-plane force C_H, positive aft [-].")
    cy: PerPoint = Field(description="Hub-plane side force C_Y, positive toward ψ = 90° [-].")
    main_rotor_power: PerPoint = output("Main-rotor power P_MR = C_Qρ A(ΩR)³ {unit}.", "W")
    required_power: PerPoint = output("Power required P_req = (1 + k_TR)P_MR/η_m {unit}.", "W")
    tail_rotor_thrust: MaybePerPoint = output("Tail-rotor thrust T_TR = Q/ℓ {unit}; 0 without a tail rotor, null in "
                                              "a wind tunnel.", "N")
    residuals: list[float] | list[list[float] | None] = Field(
        description="Trim residuals at the solution [-], one list per point for a sweep: free flight R1…R5 (R6 with "
        "a tail rotor) ÷ C_W; wind tunnel the C_T error ÷ C_T, the flapping [rad] or hub moments ÷ C_T, the inflow "
        "equation ÷ C_T."
    )
    iterations: int | list[int | None] = Field(description="Residual evaluations of the solver at each point [-].")
    converged: PerPointFlag = Field(description="Whether ‖R‖∞ < 1e-9 at each point [-].")
    flags: list[str] | list[list[str] | None] = Field(
        description="Validity flags of each point (reversed_flow, blade_stall, high_blade_loading, compressibility, "
        "large_angles), explained in warnings [-]."
    )
    weight: float = output("Gross weight W {unit}.", "N")
    tip_speed: float = output("Main-rotor tip speed ΩR {unit}.", "m/s")
    solidity: float = Field(description="Main-rotor thrust-weighted solidity σ [-].")
    lock_number: float = Field(description="Lock number γ used [-].")
    flap_frequency: float = Field(description="Rotating flap frequency ν_β used [/rev].")
