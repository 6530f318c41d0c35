"""Requests and responses of the blade-dynamics and aeroelastic-stability endpoints (docs/physics/flap-dynamics.md,
docs/physics/aeroelastic-stability.md): hover flap dynamics of a rotor, Floquet stability of flapping in forward
flight, pitch–flap flutter, typical-section flutter and flap–lag stability in hover.

Every answer names its model, its conventions, its branch choice and its assumptions; every mode is an
:class:`EigenSolutionOut`. The nondimensional analyses take their parameters by the reference page's names.
"""

from __future__ import annotations

import math
from typing import Annotated, Literal

from pydantic import Field, model_validator
from pydantic_core import PydanticCustomError

from rotor_engine.dynamics.flap_lag import INFLOW_MODELS
from rotor_engine.dynamics.floquet import DEFAULT_SCAN_LIMIT, FLOQUET_MODELS, MAX_ADVANCE_RATIO
from rotor_engine.dynamics.pitch_flap import PITCH_RATE_AERO
from rotor_engine.dynamics.typical_section import AERODYNAMICS

from ..sweeps import PerPoint, PerPointFlag, SweepValidity
from .airfoils import NamedAirfoils
from .base import control_angle, output
from .common import ApiModel, AtmosphereOut, AtmosphereSpec, ResponseModel, RotorSpec, quantity, sweep

FloquetModelName = Literal[tuple(FLOQUET_MODELS)]
PitchRateAeroName = Literal[tuple(PITCH_RATE_AERO)]
AerodynamicsName = Literal[tuple(AERODYNAMICS)]
InflowModelName = Literal[tuple(INFLOW_MODELS)]
#: Default end of the flap-lag collective scan, 0.6 rad [deg].
DEFAULT_MAX_COLLECTIVE = math.degrees(0.6)

# --- shared blocks --------------------------------------------------------------------------------------------------


class ModeComponent(ResponseModel):
    """One degree of freedom's component of a mode shape."""

    dof: str = Field(description="Degree of freedom (flap, pitch, lag or plunge).")
    real: float = Field(description="Real part of the eigenvector component, the largest component scaled to 1 [-].")
    imag: float = Field(description="Imaginary part of the eigenvector component [-].")
    share: float = Field(description="Share of the mode |v_i|/Σ|v_j| [-].")


class EigenSolutionOut(ResponseModel):
    """One mode of a linear system: the eigenvalue s, its frequency and damping, stability and mode shape."""

    real: float = Field(description="Re s [per rev; per unit ω_α t for the typical section]; positive is unstable.")
    imag: float = Field(description="Im s [per rev; per unit ω_α t for the typical section].")
    frequency: float | None = output(
        "Frequency |Im s|Ω/(2π) {unit} (typical section: |Im s|ω_α/(2π)); null where Ω (ω_α) is not given.",
        "Hz",
        us_unit="Hz",
    )
    damping_ratio: float | None = Field(description="Damping ratio −Re s/|s| [-], positive when stable; null at s = 0.")
    stable: bool = Field(description="Whether Re s < 1e-10 (the neutral band counts as stable) [-].")
    label: str = Field(description="The degree of freedom with the largest share.")
    mode: list[ModeComponent] = Field(description="The mode shape: each degree of freedom's component and share.")


class Refinement(ResponseModel):
    """How a boundary was refined (brentq)."""

    converged: bool = Field(description="Whether every refinement converged [-].")
    iterations: int = Field(description="Iterations of the longest refinement [-].")
    residual: float | None = Field(description="The largest |growth rate| (or |Λ| − 1) at a boundary found [-].")


class DynamicsAnswer(ResponseModel):
    """Fields every dynamics answer carries."""

    model: str = Field(description="Name of the model.")
    conventions: str = Field(description="Sign and unit conventions (time, degrees of freedom, damping sign).")
    branch: str = Field(description="Which roots and crossings the answer follows.")
    assumptions: list[str] = Field(description="What the model leaves out (always true of the answer).")
    models: dict[str, str] = Field(description="Model used for each part of the analysis.")
    warnings: list[str] = Field(description="Validity limits of the model that the inputs cross.")
    units: dict[str, str] = Field(
        default_factory=dict, description="Unit of each dimensional output field (dotted path → unit symbol) [-]."
    )


LockNumber = Annotated[float, Field(ge=0.1, le=50, description="Lock number γ = ρacR⁴/I_b [-].")]
HingeOffset = Annotated[float, Field(ge=0, lt=0.5, description="Flap hinge offset e = eR/R [-].")]
PitchFlapCoupling = quantity(
    "deg", "Pitch–flap coupling angle δ₃ [deg]: θ = θ_con − K_Pβ with K_P = tan δ₃", example="0.29 rad", ge=-60, le=60
)
PerPointModes = list[EigenSolutionOut] | list[list[EigenSolutionOut] | None]
PerPointMode = EigenSolutionOut | list[EigenSolutionOut | None]
Bands = list[list[float]]


# --- POST /v1/dynamics/flap -----------------------------------------------------------------------------------------

class FlapRequest(ApiModel):
    """Hover flap dynamics of a rotor (notes §3.1–3.6.3): eigenvalues, coning, the 1/rev response to cyclic pitch and
    the steady hub moments. The rotor block gives the flap properties: lock_number, flap_inertia or
    blade_mass_per_length; flap_frequency, or hinge_offset and/or flap_spring; pitch_flap_coupling; omega or
    tip_speed for frequencies in Hz and dimensional moments (and for a flap_spring). collective, theta_1c,
    theta_1s and the inflow are operating variables (lists of equal lengths)."""

    rotor: RotorSpec
    airfoils: NamedAirfoils | None = Field(
        None, description="Named airfoils that rotor.airfoil (or its sections) can reference as {'ref': name}."
    )
    atmosphere: AtmosphereSpec | None = Field(None, description="Air; ISA sea level when absent.")
    collective: control_angle("Control collective at 0.75R, θ.75 = θ₀ + 0.75θ_tw", example="0.14 rad")
    theta_1c: control_angle("Lateral cyclic θ₁c (pitch at ψ = 0, downwind)", example="0.02 rad") = 0.0
    theta_1s: control_angle("Longitudinal cyclic θ₁s (pitch at ψ = 90°, advancing)", example="-0.03 rad") = 0.0
    inflow_ratio: sweep("Uniform inflow ratio λ, positive down [-]; or give ct or thrust.", ge=-1, le=1,
                        optional=True) = None
    ct: sweep("Thrust coefficient C_T = T/(ρA(ΩR)²) for the hover momentum inflow λ = √(C_T/2) [-].", ge=0,
              le=0.1, optional=True) = None
    thrust: sweep("Thrust T [N] for the hover momentum inflow (needs omega or tip_speed).", ge=0, le=1e7,
                  optional=True, unit="N", example="16000 lbf") = None

    @model_validator(mode="after")
    def _one_inflow(self) -> FlapRequest:
        if sum(value is not None for value in (self.inflow_ratio, self.ct, self.thrust)) != 1:
            raise PydanticCustomError("inflow_exclusive", "give exactly one of inflow_ratio, ct and thrust")
        return self


class HingeMomentCoefficients(ResponseModel):
    """The aerodynamic flap-moment coefficients of the hinge offset (flap-dynamics page Eq. F4)."""

    pitch: float = Field(description="M_θ = ½∫ₑ¹(x − e)x²dx [-].")
    twist: float = Field(description="M_tw = ½∫ₑ¹(x − e)x³dx [-].")
    inflow: float = Field(description="M_λ = ½∫ₑ¹(x − e)x dx [-].")
    flap_rate: float = Field(description="M_β′ = ½∫ₑ¹(x − e)²x dx [-].")


class FlapResponse(SweepValidity, DynamicsAnswer):
    """Hover flap dynamics; per-point fields are lists when any operating variable is a list."""

    atmosphere: AtmosphereOut = Field(description="Air used by the analysis.")
    lock_number: float = Field(description="Lock number γ used [-].")
    flap_frequency: float = Field(description="Rotating flap frequency ν_β used [per rev].")
    hinge_offset: float = Field(description="Hinge offset e [-].")
    pitch_flap_coupling: float = output("Pitch–flap coupling angle δ₃ {unit}.", "deg")
    pitch_flap_ratio: float = Field(description="K_P = tan δ₃ [-].")
    flap_inertia: float | None = output(
        "Flap inertia about the hinge I_b {unit}; null without it (a given γ needs the air and rotor to give it).",
        "kg*m**2",
        us_unit="slug*ft**2",
    )
    omega: float | None = output("Rotor speed Ω {unit}; null when the rotor block gives none.", "rad/s")
    hinge_moment_coefficients: HingeMomentCoefficients = Field(description="M_θ, M_tw, M_λ, M_β′ of the hinge.")
    eigenvalues: list[EigenSolutionOut] = Field(description="The flap pair s = −γM_β′/2 ± i√(…), least stable first.")
    phase_lag: float = output("Lag Δ of the flapping behind the cyclic pitch {unit} (90 for an articulated rotor).",
                              "deg")
    gain: float = Field(description="Flapping per unit cyclic |β₁|/|θ₁| [-].")
    collective: float | list[float] = output("Control collective θ.75 {unit}.", "deg")
    theta_1c: float | list[float] = output("Lateral cyclic θ₁c {unit}.", "deg")
    theta_1s: float | list[float] = output("Longitudinal cyclic θ₁s {unit}.", "deg")
    inflow_ratio: float | list[float] = Field(description="Uniform inflow ratio λ used [-].")
    beta_0: float | list[float] = output("Coning β₀ {unit}.", "deg")
    beta_1c: float | list[float] = output("Longitudinal flapping β₁c, positive tilting the disk forward {unit}.", "deg")
    beta_1s: float | list[float] = output("Lateral flapping β₁s, positive raising the ψ = 90° side {unit}.", "deg")
    cmx: float | list[float] = Field(description="Roll hub-moment coefficient C_Mx = M_x/(ρA(ΩR)²R), ψ = 90° side "
                                     "down positive [-].")
    cmy: float | list[float] = Field(description="Pitch hub-moment coefficient C_My, nose-up positive [-].")
    roll_moment: float | list[float] | None = output(
        "Steady roll hub moment M_x {unit}; null unless the flap inertia and the rotor speed are known.", "N*m"
    )
    pitch_moment: float | list[float] | None = output(
        "Steady pitch hub moment M_y, nose-up positive {unit}; null unless I_b and Ω are known.", "N*m"
    )
    max_angle_of_attack: float | list[float] = output(
        "Largest |α| over x ≥ max(e, 0.3) and the azimuth {unit} (the attached-flow check).", "deg"
    )


# --- POST /v1/stability/flap-floquet --------------------------------------------------------------------------------


class FlapFloquetRequest(ApiModel):
    """Floquet stability of rigid flapping in forward flight (notes §3.6.4): the transition matrix over one
    revolution, its multipliers and characteristic exponents per advance ratio, and optionally the critical advance
    ratio."""

    lock_number: LockNumber
    flap_frequency: float = Field(1.0, ge=0.5, le=3, description="Rotating flap frequency ν_β [per rev].")
    hinge_offset: HingeOffset = 0.0
    pitch_flap_coupling: PitchFlapCoupling = 0.0
    advance_ratio: sweep(
        f"Advance ratio μ [-], at most {MAX_ADVANCE_RATIO:g}; a number or a list (sweep).", ge=0, le=100
    )
    model: FloquetModelName = Field(
        "reversed_flow",
        description="reversed_flow (lift reverses where U_T < 0, any μ; default) or closed_form (the notes' §2.12.1 "
        "forms, valid while reversed flow is negligible, μ ≲ 0.3).",
    )
    find_boundary: bool = Field(False, description="Also find the critical advance ratio [-].")
    max_advance_ratio: float = Field(
        DEFAULT_SCAN_LIMIT, gt=0, le=MAX_ADVANCE_RATIO, description="End of the boundary scan [-]."
    )


class Multiplier(ResponseModel):
    """A Floquet multiplier Λ, an eigenvalue of the transition matrix Φ(2π)."""

    real: float = Field(description="Re Λ [-].")
    imag: float = Field(description="Im Λ [-].")
    modulus: float = Field(description="|Λ| [-]; above 1 is unstable.")


class Exponent(ResponseModel):
    """A characteristic exponent s = ln Λ/(2π)."""

    real: float = Field(description="Re s [per rev]; positive is unstable.")
    imag: float = Field(description="Im s [per rev] (see branch).")


PerPointMultipliers = list[Multiplier] | list[list[Multiplier] | None]
PerPointExponents = list[Exponent] | list[list[Exponent] | None]


class FlapFloquetResponse(SweepValidity, DynamicsAnswer):
    """Floquet stability per advance ratio; per-point fields are lists when advance_ratio is a list, each point's
    multipliers and exponents a pair."""

    pitch_flap_ratio: float = Field(description="K_P = tan δ₃ [-].")
    hover_frequency: float = Field(description="Damped hover flap frequency the continued branch starts from "
                                   "[per rev].")
    advance_ratio: PerPoint = Field(description="Advance ratio μ [-].")
    multipliers: PerPointMultipliers = Field(description="The two multipliers Λ [-], the continued exponent with "
                                             "Im ≥ 0 first (real pairs: larger modulus first).")
    exponents: PerPointExponents = Field(description="Principal exponents, Im s in [−1/2, 1/2] [per rev].")
    exponents_continued: PerPointExponents = Field(
        description="Exponents with Im s continued from hover along μ [per rev] (see branch)."
    )
    transition_determinant: PerPoint = Field(description="det Φ(2π) = exp(−∫₀^2π c dψ) [-].")
    stable: PerPointFlag = Field(description="Whether max|Λ| < 1 [-].")
    locked: PerPointFlag = Field(description="Whether the multipliers are real: the frequency locked at an integer "
                                 "(Λ > 0) or half-integer (Λ < 0) per rev [-].")
    converged: bool = Field(description="Whether every integration succeeded [-].")
    residual: float = Field(
        description="max |det Φ/exp(−∫c dψ) − 1| over the points, the transition matrix against Liouville's formula "
        "[-]: large where heavy damping puts det Φ below its entries' roundoff (a real pair's smaller multiplier "
        "is then taken from Liouville's formula)."
    )
    critical_advance_ratio: float | None = Field(
        description="With find_boundary: the first μ where max|Λ| reaches 1 going up from hover [-]; null when "
        "stable over the scan, unstable in hover, or not asked for."
    )
    crossing: Literal[1, -1] | None = Field(
        description="With find_boundary: where the critical multiplier leaves the unit circle, +1 or −1 [-]."
    )
    critical_multiplier: Multiplier | None = Field(description="The critical multiplier at the boundary [-].")
    boundary_refinement: Refinement | None = Field(description="The boundary's refinement; null without it.")


# --- POST /v1/stability/pitch-flap ----------------------------------------------------------------------------------


class PitchFlapRequest(ApiModel):
    """Pitch–flap flutter and divergence of a rigid blade in hover (notes §5.1–5.3): the torsion frequencies at which
    it diverges and flutters, and its modes at the given torsion frequencies."""

    lock_number: LockNumber
    flap_frequency: float = Field(1.0, ge=1, le=3, description="Rotating flap frequency ν_β [per rev].")
    chord_ratio: float = Field(ge=0.01, le=0.5, description="Chord over radius c/R [-].")
    radius_of_gyration: float = Field(
        ge=0.01, le=1, description="Radius of gyration of the section about the feathering axis over the chord, k_f/c "
        "(at least |x_I/c|) [-]."
    )
    lift_curve_slope: float = Field(2 * math.pi, ge=0.5, le=10, description="Lift-curve slope a [1/rad].")
    aerodynamic_center_offset: float = Field(
        0.0, gt=-1, lt=1, description="Aerodynamic centre aft of the feathering axis x_A/c [-]."
    )
    center_of_gravity_offset: float = Field(
        0.0, gt=-1, lt=1, description="Centre of gravity aft of the feathering axis x_I/c [-]."
    )
    pitch_flap_coupling: PitchFlapCoupling = 0.0
    pitch_rate_aero: PitchRateAeroName = Field(
        "theodorsen_qs",
        description="Pitch-rate aerodynamics: theodorsen_qs (Theodorsen's loads with C(k) = 1, default); "
        "moment_only and none are sensitivity cases.",
    )
    torsion_frequency: sweep(
        "Torsion frequency ν_θ = √(1 + K_θ/(I_fΩ²)) [per rev], at least 1, at which to return the modes; a number "
        "or a list (sweep).",
        gt=0,
        le=100,
        optional=True,
    ) = None


class PitchFlapResponse(SweepValidity, DynamicsAnswer):
    """Boundaries and modes of the pitch–flap blade; per-point fields are null without torsion_frequency and lists
    when it is a list."""

    pitch_rate_aero: str = Field(description="The pitch-rate aerodynamics used.")
    pitch_flap_ratio: float = Field(description="K_P = tan δ₃ [-].")
    flap_pitch_inertia: float = Field(description="I_x* = 1.5x_I/R of the uniform blade [-].")
    pitch_inertia: float = Field(description="I_f* = 3(k_f/R)² of the uniform blade [-].")
    divergence_torsion_frequency: float | None = Field(
        description="ν_θ,div [per rev]: the blade diverges below it; null when it does not for ν_θ ≥ 1."
    )
    flutter_torsion_frequency: float | None = Field(
        description="ν_θ,F [per rev]: the highest ν_θ at which an oscillatory root crosses Re s = 0 (the blade "
        "flutters just below it); null when none crosses for 1 ≤ ν_θ ≤ 30."
    )
    flutter_frequency: float | None = Field(description="|Im s| of the neutral root at ν_θ,F [per rev].")
    routh_hurwitz_torsion_frequency: float | None = Field(
        description="ν_θ,F again, from the Routh–Hurwitz determinant Δ₃ [per rev]."
    )
    routh_hurwitz_frequency: float | None = Field(description="ω = √(a₁/a₃) at Δ₃ = 0 [per rev].")
    boundary_modes: list[EigenSolutionOut] = Field(description="The four modes at ν_θ,F (empty without flutter).")
    boundary_refinement: Refinement = Field(description="The refinement of ν_θ,F.")
    torsion_frequency: PerPoint | None = Field(description="The requested ν_θ [per rev].")
    eigenvalues: PerPointModes | None = Field(description="The four modes at each ν_θ, least stable first.")
    growth_rate: PerPoint | None = Field(description="max Re s at each ν_θ [per rev].")
    stable: PerPointFlag | None = Field(description="Whether every Re s < 1e-10 at each ν_θ [-].")
    divergent: PerPointFlag | None = Field(description="Whether det K < 0 (a positive real root) at each ν_θ [-].")


# --- POST /v1/stability/typical-section -----------------------------------------------------------------------------


class TypicalSectionRequest(ApiModel):
    """Flutter and divergence of the typical section, the fixed-wing form of classical flutter (notes ch. 5): plunge
    and pitch of an airfoil on springs. With semichord and pitch_frequency the speeds are also given in m/s."""

    elastic_axis: float = Field(gt=-1, lt=1, description="Elastic axis aft of mid-chord a, in semichords [-].")
    static_unbalance: float = Field(gt=-1, lt=1, description="Centre of gravity aft of the elastic axis x_α, in "
                                    "semichords [-].")
    mass_ratio: float = Field(ge=1, le=1e4, description="Mass ratio μ = m/(πρb²) [-].")
    radius_of_gyration_squared: float = Field(
        ge=0.01, le=10, description="r_α² = I_α/(mb²), above x_α² [-]."
    )
    frequency_ratio: float = Field(ge=0.01, le=10, description="Plunge over pitch frequency σ_h = ω_h/ω_α [-].")
    aerodynamics: AerodynamicsName = Field(
        "theodorsen",
        description="theodorsen (C(k), p-k method; default), quasi_steady (C(k) = 1 with apparent mass) or steady "
        "(the V² stiffness terms only).",
    )
    semichord: quantity("m", "Semichord b [m]; with pitch_frequency", example="0.5 ft", optional=True, gt=0,
                        le=100) = None
    pitch_frequency: quantity(
        "rad/s", "Pitch frequency ω_α [rad/s]; with semichord", example="600 rpm", optional=True, gt=0, le=1e5
    ) = None
    speed_of_sound: quantity(
        "m/s", "Speed of sound for the Mach-number flag [m/s]; default ISA sea level", example="1116 ft/s",
        optional=True, gt=0, le=1000,
    ) = None
    max_reduced_speed: float = Field(10.0, gt=0, le=100, description="Top of the reduced-speed sweep V_max [-].")
    speed_step: float = Field(0.05, ge=1e-3, le=100, description="Reduced-speed step of the sweep ΔV [-].")

    @model_validator(mode="after")
    def _consistent(self) -> TypicalSectionRequest:
        if (self.semichord is None) != (self.pitch_frequency is None):
            raise PydanticCustomError("dimensional_pair", "give semichord and pitch_frequency together, or neither")
        if self.speed_step > self.max_reduced_speed:
            raise PydanticCustomError("speed_step", "speed_step must not exceed max_reduced_speed")
        return self


class VgMode(ResponseModel):
    """One tracked mode over the sweep."""

    label: str = Field(description="The degree of freedom the mode starts as at V → 0.")
    growth_rate: list[float] = Field(description="Re s at each reduced speed [per unit ω_α t]; positive unstable.")
    frequency_ratio: list[float] = Field(description="ω/ω_α = |Im s| at each reduced speed [-].")
    damping_ratio: list[float | None] = Field(description="−Re s/|s| at each reduced speed [-]; null at s = 0.")
    reduced_frequency: list[float] = Field(description="k = |Im s|/V at each reduced speed [-].")
    converged: list[bool] = Field(description="Whether the p-k iteration converged at each reduced speed [-].")


class VgData(ResponseModel):
    """The V–g and V–ω data of the sweep."""

    reduced_speed: list[float] = Field(description="Reduced speeds V = U/(bω_α) of the sweep [-].")
    speed: list[float] | None = output("Airspeeds U = Vbω_α {unit}; null without the dimensional inputs.", "m/s")
    modes: list[VgMode] = Field(description="Each tracked mode.")


class TypicalSectionResponse(DynamicsAnswer):
    """Flutter and divergence of the typical section with the V–g data."""

    aerodynamics: str = Field(description="The aerodynamic model used.")
    reduced_flutter_speed: float | None = Field(
        description="V_F = U_F/(bω_α) [-]; null without flutter up to the top of the sweep."
    )
    flutter_frequency_ratio: float | None = Field(description="ω_F/ω_α [-].")
    reduced_frequency: float | None = Field(description="k_F = ω_F b/U_F [-].")
    flutter_mode: str | None = Field(description="The tracked mode that goes unstable (null for steady: the modes "
                                     "merge).")
    reduced_divergence_speed: float | None = Field(
        description="V_D = √(μr_α²/(1 + 2a)) [-]; null when 1 + 2a ≤ 0 (no divergence)."
    )
    flutter_speed: float | None = output("Flutter speed U_F {unit}; null without flutter or dimensional inputs.",
                                         "m/s")
    divergence_speed: float | None = output("Divergence speed U_D {unit}; null without divergence or dimensional "
                                            "inputs.", "m/s")
    flutter_modes: list[EigenSolutionOut] = Field(description="The tracked modes at V_F (empty without flutter).")
    vg: VgData = Field(description="The V–g and V–ω data of the sweep.")
    boundary_refinement: Refinement = Field(description="The refinement of V_F.")


# --- POST /v1/stability/flap-lag ------------------------------------------------------------------------------------


class FlapLagRequest(ApiModel):
    """Coupled flap–lag stability of a hingeless blade in hover (Ormiston & Hodges; notes §6.6–6.7). lag_frequency
    and collective are operating variables (lists of equal lengths)."""

    lock_number: LockNumber
    solidity: float = Field(ge=0.01, le=0.5, description="Solidity σ [-].")
    lift_curve_slope: float = Field(2 * math.pi, ge=0.5, le=10, description="Lift-curve slope a [1/rad].")
    profile_drag_coefficient: float = Field(0.01, ge=0, le=0.1, description="Profile drag coefficient C_d0 [-].")
    flap_frequency: float = Field(gt=1, le=3, description="Rotating flap frequency ν_β at θ = 0 [per rev].")
    lag_frequency: sweep("Rotating lag frequency ν_ζ at θ = 0 [per rev]; a number or a list (sweep).", ge=0.1, le=20)
    structural_coupling: float = Field(
        ge=0, le=1, description="Structural coupling R, the fraction of the flexibility outboard of the pitch "
        "bearing [-]."
    )
    collective: control_angle("Collective θ", example="0.3 rad")
    inflow: InflowModelName = Field(
        "uniform",
        description="uniform (momentum with the blade-element thrust of an untwisted blade; default) or "
        "three_quarter (the local inflow at x = 3/4, notes Eq. 2.5.42).",
    )
    find_boundary: bool = Field(
        False, description="Also find every critical collective per lag frequency and the unstable lag-frequency "
        "bands per collective [-]."
    )
    max_collective: quantity(
        "deg", "End of the collective scan [deg]", example="0.6 rad", ge=math.degrees(0.0005), le=45
    ) = DEFAULT_MAX_COLLECTIVE


class FlapLagResponse(SweepValidity, DynamicsAnswer):
    """Flap–lag equilibrium, modes and stability; per-point fields are lists when any operating variable is a
    list. The boundary fields are null without find_boundary."""

    inflow: str = Field(description="The inflow model used.")
    lag_frequency: PerPoint = Field(description="Lag frequency ν_ζ [per rev].")
    collective: PerPoint = output("Collective θ {unit}.", "deg")
    inflow_ratio: PerPoint = Field(description="Uniform hover inflow λ [-].")
    beta_0: PerPoint = output("Equilibrium flap β₀ {unit}.", "deg")
    zeta_0: PerPoint = output("Equilibrium lag ζ₀, positive against the rotation {unit}.", "deg")
    flap_mode: PerPointMode = Field(description="The flap mode (Im s ≥ 0).")
    lag_mode: PerPointMode = Field(description="The lag mode (Im s ≥ 0), the one that goes unstable.")
    stable: PerPointFlag = Field(description="Whether every Re s < 1e-10 [-].")
    critical_collective: list[float] | list[list[float] | None] | None = output(
        "Every collective at which the blade turns unstable at the point's lag frequency, up to the scan limit "
        "{unit}; empty when stable.",
        "deg",
    )
    routh_hurwitz_collective: list[float] | list[list[float] | None] | None = output(
        "The onsets again, from the Routh–Hurwitz determinant {unit}.", "deg"
    )
    unstable_collective_bands: Bands | list[Bands | None] | None = output(
        "The unstable collective intervals [from, to] at the point's lag frequency {unit}; a band still unstable at "
        "the scan limit ends there.",
        "deg",
    )
    unstable_lag_frequency_bands: Bands | list[Bands | None] | None = Field(
        description="The unstable lag-frequency intervals [from, to] at the point's collective, over 0.3–8 "
        "[per rev]."
    )
    boundary_refinement: Refinement | None = Field(description="The boundaries' refinements; null without them.")
