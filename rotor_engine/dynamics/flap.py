"""Rigid flapping blade in hover: flap frequency, eigenvalues, coning, the 1/rev response to cyclic pitch and the
steady hub moments (notes ch. 3, §3.1–3.6.3; ``docs/physics/flap-dynamics.md`` §1–§4).

A rigid blade hinged at eR with a root spring K_β and pitch–flap coupling θ = θ_con − K_Pβ (K_P = tan δ₃) flaps as

    β″ + γM_β′β′ + (ν_β² + γM_θK_P)β = γ(M_θθ₀ + M_twθ_tw − M_λλ) + γM_θ(θ₁c cos ψ + θ₁s sin ψ)

in hover with uniform inflow λ. Conventions (``docs/physics/flap-dynamics.md`` §0): ψ = Ωt, ′ = d/dψ, eigenvalues
per rev; β positive up; ψ = 0 downwind; θ₀ is the pitch at x = 0 and the collective at the API is θ.75 = θ₀ + 0.75θ_tw;
the collective and cyclic passed here are control (swashplate) values θ_con; angles in radians, SI units. Operating
variables (collective, cyclic, twist, inflow) broadcast; the flap properties are one rotor's (scalars).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from rotor_engine.dynamics.eigen import EigenSolution, modes
from rotor_engine.errors import NoSolutionError, OutsideValidityError, RotorEngineError, require
from rotor_engine.rotor import REFERENCE_STATION

#: Name of the hover model, returned with every answer.
HOVER_MODEL = "rigid_flap_hover"
#: Degree-of-freedom names of the flap eigenvectors.
FLAP_DOFS = ("flap",)
#: Largest coning or 1/rev flapping amplitude [rad] for which the small-angle equation is flagged valid.
SMALL_ANGLE_LIMIT = 0.15
#: ν_β [per rev] above which the rigid-blade (equivalent spring) representation of a hingeless blade is flagged.
RIGID_BLADE_FREQUENCY_LIMIT = 1.15
#: Stall angle used for the attached-flow check when neither the caller nor the airfoil gives one [rad].
DEFAULT_STALL_ANGLE = float(np.radians(12.0))
#: Radial station from which the attached-flow check looks at the blade [-] (the root sees large inflow angles).
STALL_CHECK_ROOT = 0.3
#: Conventions every dynamics answer states.
CONVENTIONS = (
    "time psi = Omega t, ' = d/dpsi; eigenvalues and exponents per rev (dimensional: s*Omega [1/s], "
    "Im(s)*Omega/(2 pi) [Hz]); Re s > 0 is unstable; beta positive up; psi = 0 downwind (over the tail), "
    "psi = 90 deg advancing; pitch-flap coupling theta = theta_con - K_P*beta with K_P = tan(delta_3); "
    "Lock number gamma = rho*a*c*R^4/I_b; inflow ratio positive down; angles in radians inside the engine"
)
#: Assumptions of the hover flap model (always present on the answer).
HOVER_ASSUMPTIONS = (
    "rigid blade (a hingeless blade is its equivalent hinge offset and root spring)",
    "quasi-steady linear lift (no dynamic inflow, unsteady aerodynamics, stall or compressibility)",
    "uniform inflow",
    "small flap angles",
)
_STALL_GRID_X = 8
_STALL_GRID_PSI = 36


@dataclass(frozen=True)
class FlapCoefficients:
    """Aerodynamic flap-moment coefficients of a hinge at eR (notes §3.6.1; ``docs/physics/flap-dynamics.md`` §1).

    Attributes
    ----------
    pitch : float or ndarray
        M_θ = ½∫ₑ¹(x − e)x²dx = (1 − e)²(3 + 2e + e²)/24 [-].
    twist : float or ndarray
        M_tw = ½∫ₑ¹(x − e)x³dx = (1 − e)²(4 + 3e + 2e² + e³)/40 [-].
    inflow : float or ndarray
        M_λ = ½∫ₑ¹(x − e)x dx = (1 − e)²(2 + e)/12 [-].
    flap_rate : float or ndarray
        M_β′ = ½∫ₑ¹(x − e)²x dx = (1 − e)³(3 + e)/24 [-].
    """

    pitch: Any
    twist: Any
    inflow: Any
    flap_rate: Any


def offset_coefficients(hinge_offset) -> FlapCoefficients:
    """The flap-moment coefficients M_θ, M_tw, M_λ, M_β′ of a hinge offset (notes §3.6.1).

    They are the moments about the hinge of the lift with U_T = x and U_P = λ + (x − e)β′, integrated over
    x ∈ [e, 1] and divided by γ (``docs/physics/flap-dynamics.md`` §1). At e = 0 they are 1/8, 1/10, 1/6, 1/8.

    Parameters
    ----------
    hinge_offset : array_like
        Hinge offset e = eR/R [-], 0 ≤ e < 1.

    Returns
    -------
    FlapCoefficients
    """
    e = np.asarray(hinge_offset, dtype=float)
    _check_hinge_offset(e)
    outboard = (1.0 - e) ** 2
    return FlapCoefficients(
        pitch=outboard * (3.0 + 2.0 * e + e * e) / 24.0,  # Eq. (F4)
        twist=outboard * (4.0 + 3.0 * e + 2.0 * e * e + e**3) / 40.0,  # Eq. (F4)
        inflow=outboard * (2.0 + e) / 12.0,  # Eq. (F4)
        flap_rate=outboard * (1.0 - e) * (3.0 + e) / 24.0,  # Eq. (F4)
    )


def rotating_flap_frequency(hinge_offset=0.0, spring_ratio=0.0):
    """Rotating flap frequency of a uniform rigid blade, ν_β² = 1 + 3e/(2(1 − e)) + K_β/(I_bΩ²) (notes §3.5).

    The general form is ν_β² = 1 + eR·S_b/I_b + K_β/(I_bΩ²) with S_b = ∫m(r − eR)dr; a blade of uniform mass from
    the hinge has eR·S_b/I_b = 3e/(2(1 − e)) (``docs/physics/flap-dynamics.md`` §1).

    Parameters
    ----------
    hinge_offset : array_like
        Hinge offset e [-], 0 ≤ e < 1.
    spring_ratio : array_like
        Root spring as K_β/(I_bΩ²) [-], ≥ 0.

    Returns
    -------
    ndarray
        ν_β [per rev].
    """
    e = np.asarray(hinge_offset, dtype=float)
    _check_hinge_offset(e)
    spring = np.asarray(spring_ratio, dtype=float)
    require(spring >= 0, OutsideValidityError, "the root spring must not be negative", parameter="flap_spring")
    return np.sqrt(1.0 + 1.5 * e / (1.0 - e) + spring)  # Eq. (F2)


def uniform_blade_flap_inertia(mass_per_length, radius, hinge_offset=0.0):
    """Flap inertia about the hinge of a uniform blade from the hinge to the tip, I_b = mR³(1 − e)³/3 (notes §3.1).

    Parameters
    ----------
    mass_per_length : array_like
        Blade mass per unit length m [kg/m], > 0.
    radius : float
        Rotor radius R [m], > 0.
    hinge_offset : array_like
        Hinge offset e [-], 0 ≤ e < 1.

    Returns
    -------
    ndarray
        I_b [kg·m²].
    """
    mass = np.asarray(mass_per_length, dtype=float)
    require(mass > 0, OutsideValidityError, "the blade mass per length must be positive",
            parameter="blade_mass_per_length")
    _check_positive(radius, "radius")
    e = np.asarray(hinge_offset, dtype=float)
    _check_hinge_offset(e)
    return mass * radius**3 * (1.0 - e) ** 3 / 3.0  # I_b = ∫m(r − eR)²dr, Eq. (F1)


def lock_number(air_density, lift_slope, chord, radius, flap_inertia):
    """Lock number γ = ρacR⁴/I_b, Eq. (F3) (notes §3.2; ``docs/physics/flap-dynamics.md`` §1).

    Parameters
    ----------
    air_density : array_like
        Air density ρ [kg/m³].
    lift_slope : float
        Section lift-curve slope a [1/rad].
    chord : float
        Blade (reference) chord c [m].
    radius : float
        Rotor radius R [m].
    flap_inertia : array_like
        Flap inertia about the hinge I_b [kg·m²].

    Returns
    -------
    ndarray
        γ [-].
    """
    for value, name in ((air_density, "air_density"), (lift_slope, "lift_slope"), (chord, "chord"),
                        (radius, "radius"), (flap_inertia, "flap_inertia")):
        _check_positive(value, name)
    return np.asarray(air_density, dtype=float) * lift_slope * chord * radius**4 / np.asarray(flap_inertia, float)


@dataclass(frozen=True)
class FlapProperties:
    """The flap properties of one rotor (``docs/physics/flap-dynamics.md`` §0–§1).

    Parameters
    ----------
    lock_number : float
        γ = ρacR⁴/I_b [-], > 0.
    flap_frequency : float
        Rotating flap frequency ν_β [per rev], > 0.
    hinge_offset : float
        e = eR/R [-], 0 ≤ e < 1.
    pitch_flap_coupling : float
        δ₃ [rad], |δ₃| < π/2; θ = θ_con − K_Pβ with K_P = tan δ₃.
    flap_inertia : float, optional
        I_b [kg·m²] when known (needed for dimensional hub moments).
    """

    lock_number: float
    flap_frequency: float
    hinge_offset: float = 0.0
    pitch_flap_coupling: float = 0.0
    flap_inertia: float | None = None

    def __post_init__(self) -> None:
        _check_positive(self.lock_number, "lock_number")
        _check_positive(self.flap_frequency, "flap_frequency")
        _check_hinge_offset(np.asarray(self.hinge_offset, dtype=float))
        delta3 = _finite(self.pitch_flap_coupling, "pitch_flap_coupling")
        if not abs(delta3) < 0.5 * np.pi:
            raise OutsideValidityError("the pitch-flap angle delta_3 must lie strictly between -90 and 90 deg",
                                       parameter="pitch_flap_coupling")
        if self.flap_inertia is not None:
            _check_positive(self.flap_inertia, "flap_inertia")
        for name in ("lock_number", "flap_frequency", "hinge_offset", "pitch_flap_coupling"):
            object.__setattr__(self, name, float(getattr(self, name)))

    @property
    def pitch_flap_ratio(self) -> float:
        """K_P = tan δ₃ [-]."""
        return float(np.tan(self.pitch_flap_coupling))

    @property
    def coefficients(self) -> FlapCoefficients:
        """M_θ, M_tw, M_λ, M_β′ of this hinge offset (:func:`offset_coefficients`)."""
        return offset_coefficients(self.hinge_offset)

    @property
    def damping(self) -> float:
        """Aerodynamic flap damping γM_β′ [per rev]."""
        return float(self.lock_number * self.coefficients.flap_rate)

    @property
    def stiffness(self) -> float:
        """Flap stiffness with the δ₃ feedback, ν_β² + γM_θK_P [per rev²]."""
        return float(self.flap_frequency**2 + self.lock_number * self.coefficients.pitch * self.pitch_flap_ratio)

    @property
    def hover_frequency(self) -> float:
        """Damped hover flap frequency √(ν_β² + γM_θK_P − (γM_β′/2)²) [per rev]; 0 when overdamped."""
        return float(np.sqrt(max(self.stiffness - 0.25 * self.damping**2, 0.0)))


def flap_properties(*, lock_number=None, flap_inertia=None, blade_mass_per_length=None, flap_frequency=None,
                    flap_spring=None, hinge_offset=0.0, pitch_flap_coupling=0.0, rotor=None, air_density=None,
                    omega=None, chord=None) -> FlapProperties:
    """Flap properties from whichever inputs the caller has (notes §3.1–3.5; ``docs/physics/flap-dynamics.md`` §1).

    Exactly one of ``lock_number``, ``flap_inertia`` and ``blade_mass_per_length`` sets γ (the last two need
    ``rotor`` and ``air_density``: γ = ρacR⁴/I_b with c = ``chord``, default c(0.75), and a the airfoil's
    lift-curve slope); at most
    one of ``flap_frequency`` and ``flap_spring`` sets ν_β (a spring needs I_b and ``omega``:
    ν_β² = 1 + 3e/(2(1 − e)) + K_β/(I_bΩ²), the uniform blade's offset term); with neither, the hinge offset alone
    sets ν_β. A given γ with ``rotor`` and ``air_density`` also gives I_b = ρacR⁴/γ.

    Parameters
    ----------
    lock_number : float, optional
        γ [-].
    flap_inertia : float, optional
        I_b, flap inertia about the hinge [kg·m²].
    blade_mass_per_length : float, optional
        Uniform blade mass m [kg/m] from the hinge to the tip: I_b = mR³(1 − e)³/3.
    flap_frequency : float, optional
        ν_β [per rev] (for a hingeless blade, its first rotating flap frequency).
    flap_spring : float, optional
        Root spring K_β [N·m/rad].
    hinge_offset : float
        e [-].
    pitch_flap_coupling : float
        δ₃ [rad].
    rotor : Rotor, optional
        Geometry (radius, chord, airfoil) for the γ ↔ I_b conversion.
    air_density : float, optional
        ρ [kg/m³].
    omega : float, optional
        Rotor speed Ω [rad/s] (needed with ``flap_spring``).
    chord : float, optional
        Reference chord c of γ = ρacR⁴/I_b [m]; default c(0.75). The forward-flight blade element model normalises
        its flap moment by the thrust-weighted chord σπR/b and passes that (equal to c(0.75) for a linear taper).

    Returns
    -------
    FlapProperties
    """
    given = [name for name, value in (("lock_number", lock_number), ("flap_inertia", flap_inertia),
                                      ("blade_mass_per_length", blade_mass_per_length)) if value is not None]
    if len(given) != 1:
        raise RotorEngineError("give exactly one of lock_number, flap_inertia and blade_mass_per_length",
                               parameter="lock_number")
    if flap_frequency is not None and flap_spring is not None:
        raise RotorEngineError("give flap_frequency or flap_spring, not both", parameter="flap_spring")
    if blade_mass_per_length is not None:
        flap_inertia = float(uniform_blade_flap_inertia(blade_mass_per_length, _rotor(rotor, given[0]).radius,
                                                        hinge_offset))
    if lock_number is None:
        _check_positive(flap_inertia, "flap_inertia")
        lock_number = _lock_constant(rotor, air_density, given[0], chord) / flap_inertia  # γ = ρacR⁴/I_b, (F3)
    elif rotor is not None and air_density is not None:
        _check_positive(lock_number, "lock_number")
        flap_inertia = _lock_constant(rotor, air_density, "lock_number", chord) / lock_number  # I_b = ρacR⁴/γ, (F3)
    if flap_frequency is None:
        spring_ratio = 0.0
        if flap_spring is not None:
            if flap_inertia is None or omega is None:
                raise RotorEngineError("a flap spring needs the flap inertia (or rotor and air_density) and omega",
                                       parameter="flap_spring")
            _check_positive(omega, "omega")
            spring_ratio = flap_spring / (flap_inertia * omega**2)  # K_β/(I_bΩ²), Eq. (F2)
        flap_frequency = float(rotating_flap_frequency(hinge_offset, spring_ratio))
    return FlapProperties(lock_number=lock_number, flap_frequency=flap_frequency, hinge_offset=hinge_offset,
                          pitch_flap_coupling=pitch_flap_coupling, flap_inertia=flap_inertia)


def hover_flap_modes(properties: FlapProperties, omega: float | None = None) -> tuple[EigenSolution, ...]:
    """The two hover flap eigenvalues, s = −γM_β′/2 ± i√(ν_β² + γM_θK_P − (γM_β′/2)²) (notes §3.6.2).

    Computed by ``scipy.linalg.eig`` on A = [[0, 1], [−(ν_β² + γM_θK_P), −γM_β′]] (``docs/physics/flap-dynamics.md``
    §2).

    Parameters
    ----------
    properties : FlapProperties
        The rotor's flap properties.
    omega : float, optional
        Rotor speed Ω [rad/s], for the frequencies in Hz.

    Returns
    -------
    tuple of EigenSolution
        Least stable first.
    """
    return tuple(modes([[1.0]], [[properties.damping]], [[properties.stiffness]], FLAP_DOFS, omega))  # Eq. (F6)


@dataclass(frozen=True)
class CyclicResponse:
    """The exact 1/rev flapping of a hovering blade under cyclic pitch (``docs/physics/flap-dynamics.md`` §3).

    Attributes
    ----------
    beta_1c, beta_1s : ndarray
        β₁c (disk tilted forward, high over the tail) and β₁s (high at ψ = 90°) [rad].
    phase_lag : float
        Δ = atan2(γM_β′, ε) [rad] by which the flapping lags the pitch input (π/2 for an articulated e = 0 blade).
    gain : float
        |β₁|/|θ₁| = γM_θ/√(ε² + (γM_β′)²) [-].
    """

    beta_1c: np.ndarray
    beta_1s: np.ndarray
    phase_lag: float
    gain: float


def cyclic_response(properties: FlapProperties, cyclic_cosine=0.0, cyclic_sine=0.0) -> CyclicResponse:
    """The 1/rev flap response to cyclic pitch in hover (notes §3.6.3), exact for the hover flap equation.

    With g_d = γM_β′, g_t = γM_θ and ε = ν_β² + g_tK_P − 1 (``docs/physics/flap-dynamics.md`` §3)::

        β₁c = g_t(εθ₁c − g_dθ₁s)/(ε² + g_d²),   β₁s = g_t(g_dθ₁c + εθ₁s)/(ε² + g_d²)

    Parameters
    ----------
    properties : FlapProperties
        The rotor's flap properties.
    cyclic_cosine : array_like
        Control cyclic θ₁c [rad].
    cyclic_sine : array_like
        Control cyclic θ₁s [rad]; broadcasts against ``cyclic_cosine``.

    Returns
    -------
    CyclicResponse
    """
    theta_1c, theta_1s = np.broadcast_arrays(np.asarray(cyclic_cosine, dtype=float),
                                             np.asarray(cyclic_sine, dtype=float))
    g_d, g_t = properties.damping, properties.lock_number * properties.coefficients.pitch
    epsilon = properties.stiffness - 1.0
    denominator = epsilon**2 + g_d**2
    return CyclicResponse(
        beta_1c=g_t * (epsilon * theta_1c - g_d * theta_1s) / denominator,  # Eq. (F8)
        beta_1s=g_t * (g_d * theta_1c + epsilon * theta_1s) / denominator,  # Eq. (F8)
        phase_lag=float(np.arctan2(g_d, epsilon)),  # Eq. (F9)
        gain=float(g_t / np.sqrt(denominator)),  # Eq. (F9)
    )


def coning_angle(properties: FlapProperties, root_pitch, twist=0.0, inflow_ratio=0.0):
    """Hover coning β₀ = γ(M_θθ₀ + M_twθ_tw − M_λλ)/(ν_β² + γM_θK_P) (notes §3.6.2;
    ``docs/physics/flap-dynamics.md`` §2).

    Parameters
    ----------
    properties : FlapProperties
        The rotor's flap properties.
    root_pitch : array_like
        Control pitch at x = 0, θ₀ [rad].
    twist : array_like
        Linear twist θ_tw, tip minus root [rad].
    inflow_ratio : array_like
        Uniform inflow λ [-], positive down.

    Returns
    -------
    ndarray
        β₀ [rad].
    """
    stiffness = properties.stiffness
    if not stiffness > 0:
        raise NoSolutionError("no steady coning: nu_beta^2 + gamma M_theta K_P <= 0, the blade diverges",
                              parameter="pitch_flap_coupling")
    m = properties.coefficients
    forcing = m.pitch * np.asarray(root_pitch, float) + m.twist * np.asarray(twist, float) \
        - m.inflow * np.asarray(inflow_ratio, float)
    return properties.lock_number * forcing / stiffness  # Eq. (F7)


def hub_moment_coefficients(beta_1c, beta_1s, *, flap_frequency, lock_number, solidity, lift_slope):
    """Steady hub moment coefficients of an N ≥ 3 bladed rotor with a tilted tip-path plane (notes §3.4–3.5).

    C_My = −(σa/(2γ))(ν_β² − 1)β₁c (nose-up positive), C_Mx = −(σa/(2γ))(ν_β² − 1)β₁s (ψ = 90° side down positive),
    C_M = M/(ρA(ΩR)²R) (``docs/physics/flap-dynamics.md`` §4). Exact for a spring, first order in e for an offset.

    Parameters
    ----------
    beta_1c, beta_1s : array_like
        Tip-path-plane tilt [rad].
    flap_frequency : float
        ν_β [per rev].
    lock_number : float
        γ [-].
    solidity : float
        σ [-].
    lift_slope : float
        a [1/rad].

    Returns
    -------
    tuple of ndarray
        (C_Mx, C_My) [-].
    """
    scale = -solidity * lift_slope / (2.0 * lock_number) * (flap_frequency**2 - 1.0)
    return scale * np.asarray(beta_1s, dtype=float), scale * np.asarray(beta_1c, dtype=float)  # Eq. (F11)


def hub_moments(beta_1c, beta_1s, *, flap_frequency, flap_inertia, omega, blade_count):
    """Steady dimensional hub moments, M_y = −(N/2)I_bΩ²(ν_β² − 1)β₁c and M_x = −(N/2)I_bΩ²(ν_β² − 1)β₁s
    (notes §3.4–3.5; ``docs/physics/flap-dynamics.md`` §4).

    Parameters
    ----------
    beta_1c, beta_1s : array_like
        Tip-path-plane tilt [rad].
    flap_frequency : float
        ν_β [per rev].
    flap_inertia : float
        I_b [kg·m²].
    omega : float
        Rotor speed Ω [rad/s].
    blade_count : int
        N [-] (the steady formula is complete for N ≥ 3).

    Returns
    -------
    tuple of ndarray
        (M_x roll, ψ = 90° side down positive; M_y pitch, nose-up positive) [N·m].
    """
    scale = -0.5 * blade_count * flap_inertia * omega**2 * (flap_frequency**2 - 1.0)
    return scale * np.asarray(beta_1s, dtype=float), scale * np.asarray(beta_1c, dtype=float)  # Eq. (F10)


@dataclass(frozen=True)
class HoverFlapResult:
    """Hover flap dynamics and response per operating point (``docs/physics/flap-dynamics.md`` §1–§4).

    Attributes
    ----------
    model : str
        :data:`HOVER_MODEL`.
    properties : FlapProperties
        γ, ν_β, e, δ₃ (and I_b when known).
    coefficients : FlapCoefficients
        M_θ, M_tw, M_λ, M_β′.
    eigenvalues : tuple of EigenSolution
        The flap pair, least stable first.
    inflow_ratio : ndarray
        λ used for the coning [-].
    beta_0, beta_1c, beta_1s : ndarray
        Coning and 1/rev flapping [rad].
    phase_lag : float
        Lag of the flapping behind the cyclic input [rad].
    gain : float
        Flapping per unit cyclic [-].
    cmx, cmy : ndarray or None
        Roll and pitch hub-moment coefficients [-] (None without a rotor).
    roll_moment, pitch_moment : ndarray or None
        M_x, M_y [N·m] (None unless I_b, Ω and the blade count are known).
    max_angle_of_attack : ndarray
        Largest |α| over x ≥ max(e, 0.3) and the azimuth [rad], the attached-flow check.
    conventions : str
        Sign and unit conventions.
    assumptions : tuple of str
        What the model leaves out.
    warnings : tuple of str
        Validity limits the inputs cross.
    """

    model: str
    properties: FlapProperties
    coefficients: FlapCoefficients
    eigenvalues: tuple[EigenSolution, ...]
    inflow_ratio: np.ndarray
    beta_0: np.ndarray
    beta_1c: np.ndarray
    beta_1s: np.ndarray
    phase_lag: float
    gain: float
    cmx: np.ndarray | None
    cmy: np.ndarray | None
    roll_moment: np.ndarray | None
    pitch_moment: np.ndarray | None
    max_angle_of_attack: np.ndarray
    conventions: str
    assumptions: tuple[str, ...]
    warnings: tuple[str, ...]

    @property
    def flap_frequency(self) -> float:
        """ν_β [per rev]."""
        return self.properties.flap_frequency

    @property
    def lock_number(self) -> float:
        """γ [-]."""
        return self.properties.lock_number


def hover_flap(properties: FlapProperties, collective, cyclic_cosine=0.0, cyclic_sine=0.0, *, twist=0.0,
               inflow_ratio=None, thrust_coefficient=None, rotor=None, omega=None,
               stall_angle=None) -> HoverFlapResult:
    """Hover flap analysis: eigenvalues, coning, cyclic response and hub moments (notes §3.1–3.6.3).

    Implements ``docs/physics/flap-dynamics.md`` §1–§4: the eigenvalues of the hover flap equation, the coning
    β₀ = γ(M_θθ₀ + M_twθ_tw − M_λλ)/(ν_β² + γM_θK_P), the exact 1/rev response to cyclic, and the steady hub moments
    C_M = −(σa/(2γ))(ν_β² − 1)β₁ of the tilted tip-path plane. The inflow is given, or momentum inflow in hover
    λ = √(C_T/2) (notes Eq. 1.1.9). Operating variables broadcast.

    Parameters
    ----------
    properties : FlapProperties
        The rotor's flap properties (:func:`flap_properties`).
    collective : array_like
        Control collective at 0.75R, θ.75 [rad] (θ₀ = θ.75 − 0.75θ_tw).
    cyclic_cosine, cyclic_sine : array_like
        Control cyclic θ₁c, θ₁s [rad].
    twist : array_like
        Linear twist θ_tw, tip minus root [rad].
    inflow_ratio : array_like, optional
        Uniform inflow λ [-], positive down.
    thrust_coefficient : array_like, optional
        C_T [-], ≥ 0, for the momentum inflow (give this or ``inflow_ratio``).
    rotor : Rotor, optional
        Gives σ, a (moment coefficients), the blade count (dimensional moments) and the airfoil's stall angle.
    omega : float, optional
        Rotor speed Ω [rad/s] (frequencies in Hz and dimensional moments).
    stall_angle : float, optional
        Stall angle for the attached-flow check [rad]; default the airfoil's, else 12°.

    Returns
    -------
    HoverFlapResult
    """
    lam = _inflow(inflow_ratio, thrust_coefficient)
    collective, theta_1c, theta_1s, twist, lam = np.broadcast_arrays(
        *(np.asarray(v, dtype=float) for v in (collective, cyclic_cosine, cyclic_sine, twist, lam)))
    for value, name in ((collective, "collective"), (theta_1c, "cyclic_cosine"), (theta_1s, "cyclic_sine"),
                        (twist, "twist")):
        require(np.isfinite(value), OutsideValidityError, f"{name} must be finite", parameter=name)
    if omega is not None:
        _check_positive(omega, "omega")
    root_pitch = collective - 0.75 * twist
    response = cyclic_response(properties, theta_1c, theta_1s)
    beta_0 = coning_angle(properties, root_pitch, twist, lam)
    cmx = cmy = roll = pitch = None
    if rotor is not None:
        cmx, cmy = hub_moment_coefficients(response.beta_1c, response.beta_1s, flap_frequency=properties.flap_frequency,
                                           lock_number=properties.lock_number, solidity=rotor.solidity,
                                           lift_slope=rotor.airfoil.lift_curve_slope)
        if properties.flap_inertia is not None and omega is not None:
            roll, pitch = hub_moments(response.beta_1c, response.beta_1s, flap_frequency=properties.flap_frequency,
                                      flap_inertia=properties.flap_inertia, omega=omega,
                                      blade_count=rotor.blade_count)
    if stall_angle is not None:
        _check_positive(stall_angle, "stall_angle")
    else:
        stall_angle = getattr(getattr(rotor, "airfoil", None), "stall_angle", None) or DEFAULT_STALL_ANGLE
    alpha = _max_angle_of_attack(properties, root_pitch, twist, theta_1c, theta_1s, lam, beta_0, response)
    return HoverFlapResult(
        model=HOVER_MODEL, properties=properties, coefficients=properties.coefficients,
        eigenvalues=hover_flap_modes(properties, omega), inflow_ratio=lam, beta_0=beta_0,
        beta_1c=response.beta_1c, beta_1s=response.beta_1s, phase_lag=response.phase_lag, gain=response.gain,
        cmx=cmx, cmy=cmy, roll_moment=roll, pitch_moment=pitch, max_angle_of_attack=alpha,
        conventions=CONVENTIONS, assumptions=HOVER_ASSUMPTIONS,
        warnings=_hover_warnings(properties, beta_0, response, alpha, stall_angle, rotor),
    )


def _inflow(inflow_ratio, thrust_coefficient):
    if (inflow_ratio is None) == (thrust_coefficient is None):
        raise RotorEngineError("give exactly one of inflow_ratio and thrust_coefficient", parameter="inflow_ratio")
    if inflow_ratio is not None:
        lam = np.asarray(inflow_ratio, dtype=float)
        require(np.isfinite(lam), OutsideValidityError, "inflow_ratio must be finite", parameter="inflow_ratio")
        return lam
    ct = np.asarray(thrust_coefficient, dtype=float)
    require(np.isfinite(ct) & (ct >= 0), OutsideValidityError, "momentum inflow needs a thrust coefficient >= 0",
            parameter="thrust_coefficient")
    return np.sqrt(0.5 * ct)  # hover momentum inflow λ = √(C_T/2), notes Eq. (1.1.9)


def _max_angle_of_attack(properties, root_pitch, twist, theta_1c, theta_1s, lam, beta_0, response):
    """max |α| with α = θ_con − K_Pβ − (λ + (x − e)β′)/x over x ∈ [max(e, 0.3), 1] and ψ (U_T = x in hover)."""
    e = properties.hinge_offset
    x = np.linspace(max(e, STALL_CHECK_ROOT), 1.0, _STALL_GRID_X)[:, None]
    psi = np.linspace(0.0, 2.0 * np.pi, _STALL_GRID_PSI, endpoint=False)
    c, s = np.cos(psi), np.sin(psi)
    point = (Ellipsis, None, None)
    beta = beta_0[point] + response.beta_1c[point] * c + response.beta_1s[point] * s
    beta_rate = -response.beta_1c[point] * s + response.beta_1s[point] * c
    pitch = root_pitch[point] + twist[point] * x + theta_1c[point] * c + theta_1s[point] * s \
        - properties.pitch_flap_ratio * beta
    alpha = pitch - (lam[point] + (x - e) * beta_rate) / x  # α = θ − U_P/U_T, U_T = x, U_P = λ + (x − e)β′
    return np.max(np.abs(alpha), axis=(-2, -1))


def _hover_warnings(properties, beta_0, response, alpha, stall_angle, rotor) -> tuple[str, ...]:
    warnings = []
    if np.any(alpha > stall_angle):
        warnings.append(f"the angle of attack exceeds the stall angle ({np.degrees(stall_angle):.3g} deg) at some "
                        "points: the attached-flow (linear lift) model is invalid there")
    if np.any(np.abs(beta_0) > SMALL_ANGLE_LIMIT):
        warnings.append(f"coning above {SMALL_ANGLE_LIMIT} rad at some points: the small-angle flap equation is "
                        "inaccurate there")
    if np.any(np.hypot(response.beta_1c, response.beta_1s) > SMALL_ANGLE_LIMIT):
        warnings.append(f"1/rev flapping above {SMALL_ANGLE_LIMIT} rad at some points: the small-angle flap "
                        "equation is inaccurate there")
    if properties.flap_frequency > RIGID_BLADE_FREQUENCY_LIMIT:
        warnings.append(f"flap frequency above {RIGID_BLADE_FREQUENCY_LIMIT}/rev: the rigid-blade (equivalent "
                        "spring) model of a hingeless blade is approximate, elastic modes may matter")
    if properties.flap_frequency**2 < 1.0 + 1.5 * properties.hinge_offset / (1.0 - properties.hinge_offset):
        warnings.append("the flap frequency is below the hinge offset's centrifugal value: this implies a negative "
                        "root spring")
    if not properties.stiffness - 0.25 * properties.damping**2 > 0:
        warnings.append("the flap mode is overdamped (real eigenvalues)")
    if rotor is not None and properties.hinge_offset > 0:
        warnings.append("offset hinge: the hub moments are correct to first order in e only")
    if rotor is not None and rotor.blade_count < 3:
        warnings.append("fewer than three blades: the rotor also transmits 2/rev hub moments, the steady formula is "
                        "incomplete")
    return tuple(warnings)


def _lock_constant(rotor, air_density, parameter: str, chord=None) -> float:
    """ρacR⁴ [kg·m²] of a rotor (chord ``chord``, default c(0.75); the airfoil's lift-curve slope a), so that
    γ = ρacR⁴/I_b."""
    rotor = _rotor(rotor, parameter)
    if air_density is None:
        raise RotorEngineError(f"{parameter} needs the air density to convert between the Lock number and the flap "
                               "inertia", parameter="air_density")
    chord = float(rotor.chord(REFERENCE_STATION)) if chord is None else chord
    return float(lock_number(air_density, rotor.airfoil.lift_curve_slope, chord, rotor.radius, 1.0))


def _rotor(rotor, parameter: str):
    if rotor is None:
        raise RotorEngineError(f"{parameter} needs the rotor geometry", parameter="rotor")
    return rotor


def _finite(value, name: str) -> float:
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise OutsideValidityError(f"{name} must be a number", parameter=name) from None
    if not np.isfinite(number):
        raise OutsideValidityError(f"{name} must be finite", parameter=name)
    return number


def _check_positive(value, name: str) -> None:
    array = np.asarray(value, dtype=float)
    require(np.isfinite(array) & (array > 0), OutsideValidityError, f"{name} must be positive and finite",
            parameter=name)


def _check_hinge_offset(e: np.ndarray) -> None:
    require(np.isfinite(e) & (e >= 0) & (e < 1), OutsideValidityError, "the hinge offset must lie in [0, 1)",
            parameter="hinge_offset")
