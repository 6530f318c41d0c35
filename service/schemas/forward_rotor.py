"""Request and response of ``POST /v1/forward/rotor``: one rotor in forward flight by the closed forms or the
numerical blade element model (notes §2.10–2.12, §2.15), and the rotor-model options that trim shares."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator
from pydantic_core import PydanticCustomError

from rotor_engine.forward.bet import AZIMUTH_POINTS, DRAG_MODELS, FLAP_SOLUTIONS, RADIAL_POINTS
from rotor_engine.numerics.harmonics import EXTRA_POINTS, POINTS_PER_HARMONIC

from ..sweeps import PerPoint, PerPointFlag, SweepValidity
from .airfoils import NamedAirfoils
from .base import control_angle, output
from .common import AnalysisResponse, ApiModel, AtmosphereSpec, ResponseModel, RotorSpec, sweep
from .forward import LinearInflowModelName

RotorMethod = Literal["closed_form", "numerical"]
FlapSolution = Literal[tuple(FLAP_SOLUTIONS)]
DragModelName = Literal[tuple(DRAG_MODELS)]
#: Reference planes a request may state its shaft angle and inflow in.
PlaneName = Literal["hub", "tip_path", "no_feathering"]
#: The closed forms' own choices: the numerical model's options must keep these (or stay unset) with them.
CLOSED_FORM_CHOICES = {"flapping": "harmonic", "harmonics": 1, "reversed_flow": False, "drag": "tangential",
                       "inflow_model": "uniform", "azimuth_points": None, "radial_points": None}


class RotorModelOptions(ApiModel):
    """The rotor model and its options (``docs/physics/forward-rotor.md``, ``forward-bet.md``)."""

    method: RotorMethod = Field(
        "closed_form",
        description="closed_form: the closed forms with harmonic-balance flapping (constant chord, linear twist, no "
        "root cut-out, linear airfoil with constant C_d0, uniform inflow, μ ≤ 0.5); numerical: the blade element "
        "model on a ψ × x grid (any rotor and airfoil, reversed flow, periodic flapping, μ ≤ 1).",
    )
    flapping: FlapSolution | None = Field(
        None, description="Flap solution: harmonic (first harmonic, harmonic balance) or periodic (12 harmonics); "
        "default harmonic with closed_form, periodic with numerical."
    )
    harmonics: int | None = Field(
        None, ge=1, le=24, description="Galerkin flap harmonics H, numerical only [-]; default from flapping."
    )
    reversed_flow: bool | None = Field(
        None, description="Reversed-flow section loads where U_T < 0, numerical only; default true (closed forms: "
        "false, the plain loads)."
    )
    drag: DragModelName | None = Field(
        None, description="Profile-drag direction: tangential (default) or yawed (along the local yawed velocity, "
        "numerical only)."
    )
    inflow_model: LinearInflowModelName = Field(
        "uniform", description="Linear inflow model distributing the induced inflow over the disk (numerical only, "
        "and it needs shaft_angle): uniform (default), glauert, coleman, drees, white_blake, howlett, pitt_peters."
    )
    azimuth_points: int | None = Field(
        None, ge=8, le=1440, description=f"Azimuths N_ψ of the numerical grid [-], ≥ 4H + 4; default {AZIMUTH_POINTS}."
    )
    radial_points: int | None = Field(
        None, ge=8, le=128, description=f"Gauss stations per azimuth N_x of the numerical grid [-]; default "
        f"{RADIAL_POINTS}."
    )

    @model_validator(mode="after")
    def _method_options(self) -> RotorModelOptions:
        if self.flapping == "harmonic" and self.harmonics not in (None, 1):
            raise PydanticCustomError("flapping_harmonics", "harmonic flapping has one harmonic: leave harmonics "
                                      "out or set flapping periodic")
        if self.method == "closed_form":
            for name, allowed in CLOSED_FORM_CHOICES.items():
                value = getattr(self, name)
                if value is not None and value != allowed:
                    raise PydanticCustomError("closed_form_option", "{name} = {value} needs method numerical",
                                              {"name": name, "value": repr(value)})
            return self
        options = self.numerical_options()
        needed = POINTS_PER_HARMONIC * options["harmonics"] + EXTRA_POINTS
        if options["azimuth_points"] < needed:
            raise PydanticCustomError("azimuth_points", "azimuth_points must be at least 4H + 4 = {needed} for H = "
                                      "{harmonics} harmonics", {"needed": needed, "harmonics": options["harmonics"]})
        return self

    def numerical_options(self) -> dict:
        """Keyword options of the numerical model (``rotor_engine.forward.bet.forward_rotor``), defaults filled."""
        harmonics = self.harmonics or FLAP_SOLUTIONS[self.flapping or "periodic"]
        return {
            "harmonics": harmonics,
            "reversed_flow": True if self.reversed_flow is None else self.reversed_flow,
            "drag": self.drag or "tangential",
            "inflow_model": self.inflow_model,
            "azimuth_points": self.azimuth_points or AZIMUTH_POINTS,
            "radial_points": self.radial_points or RADIAL_POINTS,
        }


ANGLE_EXAMPLE = "0.05 rad"


class ForwardRotorRequest(RotorModelOptions):
    """A rotor in forward flight at given controls (notes §2.10–2.12). The operating variables (advance_ratio or
    speed, shaft_angle, inflow_ratio, collective, theta_1c, theta_1s) are numbers or lists of equal lengths. The
    rotor block needs omega or tip_speed and lock_number, flap_inertia or blade_mass_per_length. Give inflow_ratio
    (prescribed uniform inflow) or leave it out for Glauert's momentum inflow on the computed thrust (then
    shaft_angle is needed)."""

    rotor: RotorSpec
    airfoils: NamedAirfoils | None = Field(
        None, description="Named airfoils that rotor.airfoil (or its sections) can reference as {'ref': name}."
    )
    atmosphere: AtmosphereSpec | None = Field(None, description="Air; ISA sea level when absent.")
    advance_ratio: sweep("Advance ratio μ = V cos α/(ΩR) [-]; or give speed.", ge=0, le=1, optional=True) = None
    speed: sweep("Airspeed V along the flight path [m/s], μ = V cos α/(ΩR); or give advance_ratio.", ge=0, le=200,
                 optional=True, unit="m/s", example="120 kt") = None
    shaft_angle: sweep(
        "Angle α from the flight path to the control_plane (the hub plane by default), positive nose-down [deg]; "
        "needed for momentum inflow, a non-uniform inflow_model and the planes' angles (without it they are "
        "relative to the shaft).",
        gt=-90,
        lt=90,
        optional=True,
        unit="deg",
        example=ANGLE_EXAMPLE,
    ) = None
    inflow_ratio: sweep(
        "Prescribed uniform inflow λ through the control_plane (the hub plane by default), positive down [-]; "
        "leave out for momentum inflow.",
        ge=-1,
        le=1,
        optional=True,
    ) = None
    induced_power_factor: float = Field(
        1.0, ge=1, le=3, description="Induced-power factor κ of the momentum inflow, λ_i = κ(λ′ − λ_c) [-]."
    )
    collective: control_angle("Collective pitch θ at 0.75R (control value)", example=ANGLE_EXAMPLE)
    theta_1c: control_angle("Lateral cyclic θ₁c (cos ψ), hub plane, control value", example=ANGLE_EXAMPLE) = 0.0
    theta_1s: control_angle("Longitudinal cyclic θ₁s (sin ψ), hub plane, control value (negative is forward stick)",
                            example=ANGLE_EXAMPLE) = 0.0
    control_plane: PlaneName = Field(
        "hub",
        description="Reference plane of the given shaft_angle and inflow_ratio: hub (default), tip_path or "
        "no_feathering; turned to the hub plane with the solution's own tilt (§2.15). The cyclic is always the "
        "hub-plane control: with δ₃ the swashplate value, the blade pitch being θ = θ_con − tan(δ₃)β.",
    )
    include_maps: bool = Field(False, description="Return the ψ × x maps of the numerical grid (method numerical).")

    @model_validator(mode="after")
    def _operating_point(self) -> ForwardRotorRequest:
        if (self.advance_ratio is None) == (self.speed is None):
            raise PydanticCustomError("advance_ratio_or_speed", "give exactly one of advance_ratio or speed")
        if self.inflow_ratio is None and self.shaft_angle is None:
            raise PydanticCustomError("inflow_or_angle", "give inflow_ratio (prescribed inflow) or shaft_angle "
                                      "(momentum inflow)")
        if self.include_maps and self.method != "numerical":
            raise PydanticCustomError("maps_numerical", "include_maps needs method numerical (the closed forms have "
                                      "no grid)")
        return self


# --- the answer ----------------------------------------------------------------------------------------------------


class PlaneOut(ResponseModel):
    """The plane-dependent quantities seen from one reference plane (notes §2.15)."""

    angle: PerPoint = output("Angle α of the plane from the flight path, positive nose-down {unit}.", "deg")
    inflow_ratio: PerPoint = Field(description="Inflow λ through the plane, positive down [-].")
    ch: PerPoint = Field(description="In-plane force C_H, positive aft (toward ψ = 0) [-].")
    cy: PerPoint = Field(description="Side force C_Y, positive toward ψ = 90° [-].")
    theta_1c: PerPoint = output("Cyclic blade pitch θ₁c relative to the plane {unit}.", "deg")
    theta_1s: PerPoint = output("Cyclic blade pitch θ₁s relative to the plane {unit}.", "deg")
    beta_1c: PerPoint = output("Flapping β₁c relative to the plane {unit}.", "deg")
    beta_1s: PerPoint = output("Flapping β₁s relative to the plane {unit}.", "deg")


class RotorPlanes(ResponseModel):
    """The rotor state in three reference planes; C_T, C_Q, μ and β₀ are the same in all."""

    hub: PlaneOut = Field(description="Hub plane, normal to the shaft.")
    tip_path: PlaneOut = Field(description="Tip-path plane: no 1/rev flapping relative to it.")
    no_feathering: PlaneOut = Field(description="No-feathering plane: no 1/rev blade pitch relative to it.")


class RotorMaps(ResponseModel):
    """Section quantities on the numerical grid of one operating point: rows are azimuths, columns stations."""

    azimuth: list[float] = output("Azimuths ψ of the rows, 0 downwind {unit}.", "deg")
    radius: list[list[float]] = Field(
        description="Gauss station x = r/R of each cell [-] (split at the reversed-flow boundary, so it varies "
        "with ψ)."
    )
    angle_of_attack: list[list[float]] = output("Section angle of attack {unit}.", "deg")
    mach: list[list[float]] | None = Field(
        description="Section Mach number M_tip√(U_T² + U_R²) [-]; null when the air gives no speed of sound."
    )
    thrust_density: list[list[float]] = Field(
        description="dC_T/dx per azimuth, σ(x)F_z [-]: C_T is its azimuth mean integrated over x."
    )


class ForwardRotorResponse(SweepValidity, AnalysisResponse):
    """Rotor loads, flapping, planes and stall indicators; per-point fields are lists for a sweep, with null at
    the points outside the model's validity. Hub-plane values unless a plane is named."""

    advance_ratio: PerPoint = Field(description="Advance ratio μ [-].")
    shaft_angle: PerPoint = output(
        "Hub-plane angle α from the flight path, positive nose-down {unit}; 0 without a shaft_angle (then the "
        "planes' angles are relative to the shaft).", "deg",
    )
    collective: PerPoint = output("Control collective θ at 0.75R {unit}.", "deg")
    collective_root: PerPoint = output("Control collective at the root (x = 0) {unit}.", "deg")
    ct: PerPoint = Field(description="Thrust coefficient C_T = T/(ρA(ΩR)²) [-].")
    cq: PerPoint = Field(description="Torque coefficient C_Q = Q/(ρA(ΩR)²R) [-].")
    cp: PerPoint = Field(description="Power coefficient C_P = C_Q [-].")
    ch: PerPoint = Field(description="Hub-plane in-plane force C_H, positive aft [-].")
    cy: PerPoint = Field(description="Hub-plane side force C_Y, positive toward ψ = 90° [-].")
    inflow_ratio: PerPoint = Field(description="Mean hub-plane inflow λ, positive down [-].")
    planes: RotorPlanes = Field(description="The plane-dependent quantities in the hub, tip-path and no-feathering "
                                "planes.")
    beta_0: PerPoint = output("Coning β₀ {unit}.", "deg")
    beta_1c: PerPoint = output("Hub-plane flapping β₁c (positive: blade up over the tail) {unit}.", "deg")
    beta_1s: PerPoint = output("Hub-plane flapping β₁s (positive: blade up at ψ = 90°) {unit}.", "deg")
    flap_harmonics: list[float] | list[list[float] | None] | None = output(
        "Every flap coefficient relative to the hub plane, (β₀, β₁c, β₁s, β₂c, β₂s, …) {unit}; periodic flapping "
        "only (null otherwise), one list per point for a sweep.", "deg",
    )
    cmx: PerPoint = Field(description="Hub rolling moment C_Mx on the airframe, ψ = 90° side down, over "
                          "ρA(ΩR)²R [-].")
    cmy: PerPoint = Field(description="Hub pitching moment C_My on the airframe, nose-up, over ρA(ΩR)²R [-].")
    thrust: PerPoint = output("Thrust T {unit}.", "N")
    h_force: PerPoint = output("In-plane force H, hub plane, positive aft {unit}.", "N")
    side_force: PerPoint = output("Side force Y, hub plane, positive toward ψ = 90° {unit}.", "N")
    torque: PerPoint = output("Rotor torque Q {unit}.", "N*m")
    power: PerPoint = output("Rotor shaft power P = QΩ {unit}.", "W")
    retreating_tip_angle_of_attack: PerPoint | None = output(
        "Angle of attack at the retreating tip, α(1, 270°) {unit}; null where undefined (μ ≥ 1).", "deg"
    )
    max_angle_of_attack: PerPoint = output(
        "Largest section angle of attack over x ≥ 0.3 where U_T > 0.05, on the Δψ = 0.25°, Δx = 0.001 lattice "
        "{unit}.", "deg",
    )
    max_angle_radius: PerPoint = Field(description="Station x = r/R of the largest angle of attack [-].")
    max_angle_azimuth: PerPoint = output("Azimuth ψ of the largest angle of attack {unit}.", "deg")
    advancing_tip_mach: PerPoint | None = Field(
        description="Advancing-tip Mach number (1 + μ)ΩR/c [-]; null when the air gives no speed of sound."
    )
    reversed_flow_area: PerPoint = Field(description="Fraction of the disk in reversed flow (U_T < 0 on the "
                                         "blade) [-].")
    maps: RotorMaps | list[RotorMaps | None] | None = Field(
        description="With include_maps, the ψ × x maps (one per point for a sweep); else null."
    )
    converged: PerPointFlag = Field(description="Whether the flap and inflow solution met its tolerance [-].")
    iterations: int = Field(description="Iterations of the slowest point (0 for closed forms with prescribed hub "
                            "inflow) [-].")
    flags: list[str] = Field(description="Validity flags raised at any point (reversed_flow, blade_stall, "
                             "high_blade_loading, compressibility, large_angles, ...), explained in warnings.")
    lock_number: float = Field(description="Lock number γ used [-].")
    flap_frequency: float = Field(description="Rotating flap frequency ν_β used [/rev].")
    solidity: float = Field(description="Rotor thrust-weighted solidity σ [-].")
    tip_speed: float = output("Tip speed ΩR {unit}.", "m/s")
