"""Requests and responses of the ground-effect endpoint."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator
from pydantic_core import PydanticCustomError

from rotor_engine.inflow.ground_effect import GROUND_EFFECT_MODELS

from ..sweeps import SweepValidity
from .axial import NullableFloats
from .base import output
from .common import AnalysisResponse, ApiModel, AtmosphereSpec, Radius, quantity, sweep

GroundEffectModelName = Literal[tuple(GROUND_EFFECT_MODELS)]  # type: ignore[valid-type]
Height = sweep(
    "Height z of the rotor plane above the ground [m]; a number or a list (sweep).",
    gt=0,
    le=1000,
    unit="m",
    example="20 ft",
)
ForwardSpeed = sweep(
    "Forward speed V [m/s], >= 0; a number or a list (sweep).", ge=0, le=150, unit="m/s", example="20 kt"
)


class GroundEffectRequest(ApiModel):
    """Ground effect on a hovering or slowly moving rotor (notes §2.5.2)."""

    radius: Radius
    height: Height
    model: GroundEffectModelName = Field("cheeseman_bennett", description="Ground-effect model.")
    forward_speed: ForwardSpeed = 0.0
    induced_velocity: quantity(
        "m/s",
        "Induced velocity out of ground effect v_i [m/s] (for forward speed)",
        example="38 ft/s",
        optional=True,
        gt=0,
        le=200,
    ) = None
    thrust: quantity(
        "N",
        "Thrust [N]: gives v_i = v_h = sqrt(T/(2ρA)) when induced_velocity is absent",
        example="16000 lbf",
        optional=True,
        ge=0.01,
        le=1e7,
    ) = None
    ct: float | None = Field(
        None, gt=0, le=0.1, description="Thrust coefficient C_T [-], for the torque coefficient in ground effect."
    )
    solidity: float | None = Field(None, gt=0, le=0.5, description="Solidity σ [-], for the torque coefficient.")
    profile_drag_coefficient: float | None = Field(
        None, ge=0, le=0.2, description="C_d0 [-], for the torque coefficient."
    )
    atmosphere: AtmosphereSpec | None = Field(None, description="Air (for v_h from thrust); ISA sea level when absent.")

    @model_validator(mode="after")
    def _consistent(self) -> GroundEffectRequest:
        if self.induced_velocity is not None and self.thrust is not None:
            raise PydanticCustomError("velocity_source", "give induced_velocity or thrust, not both")
        torque_inputs = [self.ct, self.solidity, self.profile_drag_coefficient]
        if any(v is not None for v in torque_inputs) and any(v is None for v in torque_inputs):
            raise PydanticCustomError("torque_inputs", "ct, solidity and profile_drag_coefficient go together")
        return self


class GroundEffectResponse(SweepValidity, AnalysisResponse):
    """Ground-effect ratios; per-point fields are lists when height or forward_speed is a list, null at a height
    below the model's range (see valid and errors)."""

    height: NullableFloats = output("Height z {unit}.", "m")
    height_ratio: NullableFloats = Field(description="z/R [-].")
    thrust_ratio: NullableFloats = Field(description="T/T∞ at constant power, K₁ [-].")
    power_ratio: NullableFloats = Field(
        description="Induced power P/P∞ at constant thrust [-] (K₁^(-3/2) for Cheeseman–Bennett)."
    )
    speed_ratio: NullableFloats = Field(description="Forward speed over induced velocity V/v_i [-].")
    induced_velocity: float | None = output("Induced velocity out of ground effect used {unit}.", "m/s")
    cq: NullableFloats = Field(
        description="Hover C_Q in ground effect at constant power, σC_d0/8 + (C_T/K₁)^1.5/√2 [-]."
    )
