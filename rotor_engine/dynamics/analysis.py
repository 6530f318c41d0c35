"""Entry points of the blade-dynamics and stability analyses (notes ch. 3, 5, 6).

Each builds its model's inputs, runs the solver (with the boundary search when asked), and returns the result with
the notes that name the models, the assumptions and the warnings. Units: SI and radians, as everywhere in the
engine.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from rotor_engine.dynamics import flap, flap_lag, floquet, pitch_flap, typical_section
from rotor_engine.dynamics.flap import FlapProperties
from rotor_engine.dynamics.flap_lag import FlapLagBlade
from rotor_engine.dynamics.pitch_flap import PitchFlapBlade
from rotor_engine.dynamics.typical_section import TypicalSection
from rotor_engine.inflow import momentum
from rotor_engine.rotor import Rotor

#: The lag frequencies each flap-lag collective is scanned over for its unstable bands [per rev].
LAG_FREQUENCY_RANGE = (0.3, 8.0)

PITCH_FLAP_ASSUMPTIONS = (
    "rigid blade with a central flap hinge and spring; rigid in torsion, feathering on a control spring",
    "hover, uniform inflow that does not change (no inflow perturbation, no returning wake or Loewy function)",
    "quasi-steady strip aerodynamics: Theodorsen's loads with C(k) = 1, no apparent-mass acceleration terms",
    "no lag degree of freedom",
)
TYPICAL_SECTION_ASSUMPTIONS = (
    "two-dimensional rigid airfoil on plunge and pitch springs, no structural damping",
    "incompressible thin-airfoil aerodynamics (Theodorsen), attached flow",
)
FLAP_LAG_ASSUMPTIONS = (
    "rigid blade on flap and lag springs at the centre of rotation (e = 0), hub and blade springs in series",
    "hover, uniform inflow, no dynamic inflow",
    "quasi-steady strip theory with constant C_d0 (attached flow, no stall)",
    "moderate deflections (beta_0^2 << 1); no precone, pitch-lag coupling or torsion",
)


@dataclass(frozen=True)
class DynamicsAnalysis:
    """One analysis's answer.

    Attributes
    ----------
    result
        The solver's result object (its fields are documented there).
    notes : dict[str, str]
        What each model used is, by role, with the reference page's equations.
    assumptions : tuple of str
        What the model leaves out (always true of the answer).
    warnings : tuple of str
        Validity limits the inputs cross.
    boundary
        The boundary search's result where one was asked for (Floquet: a ``FlapBoundary``), else None.
    """

    result: Any
    notes: dict[str, str]
    assumptions: tuple[str, ...]
    warnings: tuple[str, ...]
    boundary: Any = None


# --- hover flap dynamics --------------------------------------------------------------------------------------------


def hover_flap(rotor: Rotor, air_density: float, omega: float | None, *, flap_inputs: dict, collective, theta_1c,
               theta_1s, twist: float, inflow_ratio=None, thrust_coefficient=None,
               thrust=None) -> DynamicsAnalysis:
    """Hover flap dynamics of a rotor (``docs/physics/flap-dynamics.md`` §1–§4): :func:`flap.flap_properties` from
    ``flap_inputs`` (its keyword arguments: lock_number or flap_inertia or blade_mass_per_length, flap_frequency or
    flap_spring, hinge_offset, pitch_flap_coupling [rad]), then :func:`flap.hover_flap` with the inflow given, or
    hover momentum λ = √(C_T/2) from a thrust coefficient or a thrust [N] (which needs ``omega``)."""
    properties = flap.flap_properties(**flap_inputs, rotor=rotor, air_density=air_density, omega=omega)
    if thrust is not None:
        thrust_coefficient = momentum.thrust_coefficient(thrust, rotor.radius, omega, air_density)
    result = flap.hover_flap(properties, collective, theta_1c, theta_1s, twist=twist, inflow_ratio=inflow_ratio,
                             thrust_coefficient=thrust_coefficient, rotor=rotor, omega=omega)
    notes = {
        "flap": f"{flap.HOVER_MODEL}: beta'' + gamma M_beta' beta' + (nu_beta^2 + gamma M_theta K_P) beta = forcing, "
                "eigenvalues of its state matrix (flap-dynamics page Eqs. F5-F6, notes §3.6.2)",
        "flap_properties": _flap_properties_note(flap_inputs),
        "coning": "beta_0 = gamma (M_theta theta_0 + M_tw theta_tw - M_lambda lambda)/(nu_beta^2 + gamma M_theta K_P) "
                  "(Eq. F7)",
        "cyclic_response": "exact 1/rev harmonic balance (Eqs. F8-F9, notes §3.6.3)",
        "hub_moments": "steady moments of the tilted tip-path plane, N >= 3 blades: C_M = -(sigma a/(2 gamma))"
                       "(nu_beta^2 - 1) beta_1, M = -(N/2) I_b Omega^2 (nu_beta^2 - 1) beta_1 (Eqs. F10-F11)",
        "inflow": "given uniform inflow ratio" if inflow_ratio is not None
        else "hover momentum inflow lambda = sqrt(C_T/2) (notes Eq. 1.1.9)",
    }
    return DynamicsAnalysis(result, notes, result.assumptions, result.warnings)


def _flap_properties_note(inputs: dict) -> str:
    if inputs.get("lock_number") is not None:
        lock = "gamma given"
    elif inputs.get("flap_inertia") is not None:
        lock = "gamma = rho a c R^4/I_b with c = c(0.75) (Eq. F3)"
    else:
        lock = "I_b = m R^3 (1 - e)^3/3 of a uniform blade, gamma = rho a c R^4/I_b (Eqs. F1, F3)"
    if inputs.get("flap_frequency") is not None:
        frequency = "nu_beta given"
    elif inputs.get("flap_spring") is not None:
        frequency = "nu_beta^2 = 1 + 3e/(2(1 - e)) + K_beta/(I_b Omega^2) (Eq. F2)"
    else:
        frequency = "nu_beta^2 = 1 + 3e/(2(1 - e)) of the hinge offset (Eq. F2)"
    return f"{lock}; {frequency}"


# --- Floquet stability of flapping in forward flight ----------------------------------------------------------------


def floquet_flap(properties: FlapProperties, advance_ratio, model: str, *, find_boundary: bool,
                 max_advance_ratio: float) -> DynamicsAnalysis:
    """Floquet stability of flapping at each advance ratio (``docs/physics/flap-dynamics.md`` §5), with the
    continued exponents; with ``find_boundary`` also :func:`floquet.flap_stability_boundary` scanned up to
    ``max_advance_ratio``."""
    record = floquet.floquet_model(model)
    result = floquet.floquet_flap(properties, advance_ratio, model)
    boundary = None
    warnings = list(result.warnings)
    if find_boundary:
        boundary = floquet.flap_stability_boundary(properties, model, max_advance_ratio=max_advance_ratio)
        warnings += [w for w in boundary.warnings if w not in warnings]
    notes = {
        "flap": f"{record.name}: {record.description}; beta'' + c(psi) beta' + k(psi) beta = 0 with periodic "
                "coefficients (flap-dynamics page Eqs. F12-F14, notes §3.6.4)",
        "method": f"Floquet: transition matrix Phi(2 pi) by DOP853 (rtol {floquet.RTOL:g}, atol {floquet.ATOL:g}), "
                  "multipliers eig Phi(2 pi), exponents ln(Lambda)/(2 pi); det Phi = exp(-int c dpsi) checked (F15)",
    }
    if find_boundary:
        notes["boundary"] = (f"scan mu in [0, {max_advance_ratio:g}] with step {floquet.SCAN_STEP:g}, then brentq on "
                             "max|Lambda| - 1 in the first bracket where it turns non-negative")
    return DynamicsAnalysis(result, notes, result.assumptions, tuple(warnings), boundary)


# --- pitch-flap flutter and divergence ------------------------------------------------------------------------------


def pitch_flap_stability(blade: PitchFlapBlade, torsion_frequency, pitch_rate_aero: str) -> DynamicsAnalysis:
    """Divergence and flutter boundaries of the pitch–flap blade and its modes at each requested ν_θ
    (``docs/physics/aeroelastic-stability.md`` §2)."""
    result = pitch_flap.pitch_flap_stability(blade, torsion_frequency, pitch_rate_aero)
    notes = {
        "dynamics": f"{pitch_flap.MODEL}: {pitch_flap.MODEL_DESCRIPTION} (aeroelastic-stability page Eq. P1, "
                    "notes §5.1)",
        "pitch_rate_aero": f"{pitch_rate_aero}: {pitch_flap.PITCH_RATE_AERO[pitch_rate_aero].description}",
        "divergence": "det K = 0, closed form (Eq. P2, notes §5.2.1)",
        "flutter": f"eigenvalue sweep from nu_theta = {pitch_flap.SCAN_TOP:g} down in steps of "
                   f"{pitch_flap.SCAN_STEP:g}, refined by brentq; Routh-Hurwitz Delta_3 as a second route (Eq. P3)",
    }
    return DynamicsAnalysis(result, notes, PITCH_FLAP_ASSUMPTIONS, result.warnings)


# --- typical section ------------------------------------------------------------------------------------------------


def typical_section_flutter(section: TypicalSection, aerodynamics: str, *, semichord: float | None,
                            pitch_frequency: float | None, max_reduced_speed: float, speed_step: float,
                            speed_of_sound: float | None) -> DynamicsAnalysis:
    """Flutter and divergence of the typical section with the V–g data (``docs/physics/aeroelastic-stability.md``
    §3)."""
    result = typical_section.typical_section_flutter(
        section, aerodynamics, semichord, pitch_frequency, max_reduced_speed, speed_step, speed_of_sound)
    notes = {
        "dynamics": f"{typical_section.MODEL}: plunge and pitch of a two-dimensional airfoil (aeroelastic-stability "
                    "page Eq. T1, notes ch. 5)",
        "aerodynamics": f"{aerodynamics}: {typical_section.AERODYNAMICS[aerodynamics].description}",
        "method": result.method,
        "divergence": "V_D = sqrt(mu r_alpha^2/(1 + 2a)) (Eq. T2)",
    }
    assumptions = TYPICAL_SECTION_ASSUMPTIONS
    if not typical_section.AERODYNAMICS[aerodynamics].unsteady:
        assumptions += ("quasi-steady aerodynamics, C_k = 1: valid only at small reduced frequencies",)
    return DynamicsAnalysis(result, notes, assumptions, result.warnings)


# --- flap-lag of a hingeless blade in hover -------------------------------------------------------------------------


def flap_lag_hover(blade: FlapLagBlade, lag_frequency, collective, inflow: str, *, find_boundary: bool,
                   max_collective: float) -> DynamicsAnalysis:
    """Flap–lag equilibrium, modes and stability in hover; with ``find_boundary`` every critical collective per lag
    frequency and the unstable lag-frequency bands per collective (``docs/physics/aeroelastic-stability.md`` §4)."""
    result = flap_lag.flap_lag_hover(blade, lag_frequency, collective, inflow, find_boundary, max_collective,
                                     LAG_FREQUENCY_RANGE)
    notes = {
        "dynamics": f"{flap_lag.MODEL}: Ormiston & Hodges, series hub and blade springs (aeroelastic-stability page "
                    "Eqs. L1, L3-L4, notes §6.6)",
        "inflow": f"{inflow}: {flap_lag.INFLOW_MODELS[inflow].description} (Eq. L2)",
    }
    if find_boundary:
        low, high = LAG_FREQUENCY_RANGE
        notes["boundary"] = (f"collective scanned over (0, {max_collective:.6g}] rad in steps of at most "
                             f"{flap_lag.COLLECTIVE_STEP:g}, lag frequency over [{low:g}, {high:g}] in steps of "
                             f"{flap_lag.LAG_FREQUENCY_STEP:g}; sign changes of max Re s refined by brentq (xtol "
                             f"{flap_lag.BOUNDARY_XTOL:g}), onsets found again by Routh-Hurwitz (notes §6.7.1)")
    return DynamicsAnalysis(result, notes, FLAP_LAG_ASSUMPTIONS, result.warnings)
