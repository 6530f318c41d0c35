"""Closed-form blade element theory of a rotor in forward flight with harmonic-balance flapping
(notes §2.10–2.12, §2.15; ``docs/physics/forward-rotor.md``).

Model: small angles, a centrally hinged rigid blade with a root spring (rotating flap frequency ν_β) and pitch–flap
coupling θ = θ_con − K_Pβ (K_P = tan δ₃), constant chord, linear twist, linear lift aα, constant C_d0, uniform
inflow, no root cut-out or tip loss, the plain (non-reversed) section loads. The flap equation is solved by harmonic
balance for (β₀, β₁c, β₁s) in the hub plane (where the spring and the δ₃ hinge act); the rotor coefficients are the
exact azimuth and span integrals written in the tip-path plane, then turned to the hub plane (§2.15).

Inputs are hub-plane values; collective and cyclic are control (swashplate) values, the collective at 0.75R
(θ₀ at the root is θ_0.75 − 0.75θ_tw). Every operating variable broadcasts: a sweep is one call with arrays.

Validity: warns ``reversed_flow`` for μ > 0.3 (the closed forms integrate through the reversed-flow circle with the
plain loads) and refuses μ > 0.5 (``mu_out_of_range``); ``blade_stall``, ``high_blade_loading``, ``compressibility``
and ``large_angles`` as listed on the reference page.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rotor_engine import airfoils as _airfoils

from ..errors import OutsideValidityError
from .planes import ReferencePlanes, hub_plane, reference_planes

#: Radial station of the collective [-].
COLLECTIVE_STATION = 0.75
#: Closed forms are refused above this advance ratio [-] (error ``mu_out_of_range``).
MAX_ADVANCE_RATIO = 0.5
#: Above this advance ratio the reversed-flow region is no longer negligible [-] (warning ``reversed_flow``).
REVERSED_FLOW_ADVANCE_RATIO = 0.3
#: Default section stall angle [rad] (12°).
DEFAULT_STALL_ANGLE = float(np.radians(12.0))
#: Blade loading C_T/σ above which the linear-lift theory is strained [-].
HIGH_BLADE_LOADING = 0.12
#: Advancing-tip Mach number above which compressibility matters [-].
COMPRESSIBILITY_MACH = 0.9
#: Pitch, cyclic and flapping magnitudes beyond which small-angle theory is strained [rad] (15°).
LARGE_ANGLE = float(np.radians(15.0))
#: Plane angle magnitude beyond which small-angle theory is strained [rad] (25°).
LARGE_PLANE_ANGLE = float(np.radians(25.0))
#: Stall search region: x ≥ STALL_SEARCH_MIN_RADIUS and U_T > STALL_SEARCH_MIN_UT [-].
STALL_SEARCH_MIN_RADIUS = 0.3
STALL_SEARCH_MIN_UT = 0.05
#: Stall search grid: Δψ [rad] and Δx [-] of the fine grid, and the coarse grid's stride in fine cells.
STALL_GRID_AZIMUTH_STEP = float(np.radians(0.25))
STALL_GRID_RADIAL_STEP = 0.001
STALL_GRID_STRIDE = (8, 10)

#: Warning codes.
REVERSED_FLOW = "reversed_flow"
BLADE_STALL = "blade_stall"
HIGH_LOADING = "high_blade_loading"
COMPRESSIBILITY = "compressibility"
LARGE_ANGLES = "large_angles"


@dataclass(frozen=True)
class BladeProperties:
    """What the closed forms need of a rotor (notes §2.12, §3.1; ``docs/physics/forward-rotor.md``).

    Parameters
    ----------
    solidity : float
        σ = bc/(πR) [-], > 0.
    lift_slope : float
        Lift-curve slope a [1/rad], > 0.
    drag_coefficient : float
        Constant profile drag C_d0 [-], ≥ 0.
    twist : float
        Linear twist θ_tw, tip minus root [rad].
    lock_number : float
        γ = ρacR⁴/I_b at the operating density [-], > 0.
    flap_frequency : float
        Rotating flap frequency ν_β [/rev], ≥ 1 (1: articulated, e = 0; above 1: root spring).
    pitch_flap_coupling : float
        K_P = tan δ₃ [-] (θ = θ_con − K_Pβ).
    """

    solidity: float
    lift_slope: float = 5.73
    drag_coefficient: float = 0.01
    twist: float = 0.0
    lock_number: float = 8.0
    flap_frequency: float = 1.0
    pitch_flap_coupling: float = 0.0

    def __post_init__(self) -> None:
        checks = (
            ("solidity", self.solidity > 0, "must be positive"),
            ("lift_slope", self.lift_slope > 0, "must be positive"),
            ("drag_coefficient", self.drag_coefficient >= 0, "must be non-negative"),
            ("twist", np.isfinite(self.twist), "must be finite"),
            ("lock_number", self.lock_number > 0, "must be positive"),
            ("flap_frequency", self.flap_frequency >= 1, "must be at least 1 /rev (e = 0 with a root spring)"),
            ("pitch_flap_coupling", np.isfinite(self.pitch_flap_coupling), "must be finite"),
        )
        for name, ok, what in checks:
            if not (ok and np.isfinite(getattr(self, name))):
                raise OutsideValidityError(f"{name} {what}", parameter=name)

    @classmethod
    def from_rotor(cls, rotor, lock_number: float, flap_frequency: float = 1.0, pitch_flap_coupling: float = 0.0,
                   drag_coefficient: float | None = None) -> BladeProperties:
        """The closed-form blade of a :class:`~rotor_engine.rotor.Rotor` (constant chord, linear twist, no root
        cut-out, symmetric linear airfoil), with the flap properties added.

        Parameters
        ----------
        rotor : Rotor
            Geometry and airfoil.
        lock_number : float
            γ [-].
        flap_frequency : float
            ν_β [/rev].
        pitch_flap_coupling : float
            K_P = tan δ₃ [-].
        drag_coefficient : float, optional
            C_d0 [-]; default the airfoil's δ0 when its drag polynomial is constant (else it must be given).
        """
        x = np.array([0.0, 0.5, 1.0])
        chord, twist = rotor.chord(x), rotor.twist(x)
        if not np.allclose(chord, chord[0], rtol=1e-12, atol=0.0):
            raise OutsideValidityError("closed forms need a constant chord", parameter="chord")
        if abs(twist[1] - 0.5 * (twist[0] + twist[2])) > 1e-12 * max(1.0, abs(twist[2] - twist[0])):
            raise OutsideValidityError("closed forms need a linear twist", parameter="twist")
        if rotor.root_cutout != 0.0:
            raise OutsideValidityError("closed forms have no root cut-out (x0 = 0)", parameter="root_cutout")
        airfoil = rotor.airfoil
        linear = isinstance(airfoil, _airfoils.LinearAirfoil)
        if not (linear and airfoil.zero_lift_angle == 0.0 and airfoil.max_lift_coefficient is None
                and not airfoil.prandtl_glauert):
            raise OutsideValidityError("closed forms need a symmetric linear airfoil without clipping or "
                                       "compressibility correction", parameter="airfoil")
        if drag_coefficient is None:
            delta0, delta1, delta2 = airfoil.drag_coefficients
            if delta1 != 0.0 or delta2 != 0.0:
                raise OutsideValidityError("closed forms need a constant C_d0: give drag_coefficient",
                                           parameter="drag_coefficient")
            drag_coefficient = delta0
        return cls(solidity=rotor.solidity, lift_slope=airfoil.lift_curve_slope, drag_coefficient=drag_coefficient,
                   twist=float(twist[2] - twist[0]), lock_number=lock_number, flap_frequency=flap_frequency,
                   pitch_flap_coupling=pitch_flap_coupling)


@dataclass(frozen=True)
class HarmonicFlapping:
    """Harmonic-balance flapping β = β₀ + β₁c cos ψ + β₁s sin ψ relative to the hub plane [rad] (notes §2.12.1)."""

    beta_0: np.ndarray | float
    beta_1c: np.ndarray | float
    beta_1s: np.ndarray | float


@dataclass(frozen=True)
class ClosedFormResult:
    """Closed-form rotor loads and flapping (notes §2.12, §2.15; ``docs/physics/forward-rotor.md``).

    Coefficients use ρA(ΩR)² (forces) and ρA(ΩR)²R (moments); in-plane forces and flapping are hub-plane values,
    ``planes`` holds all four planes. Angles in radians.

    Attributes
    ----------
    ct, cq, cp : ndarray or float
        C_T, C_Q and C_P = C_Q [-] (the same in every plane).
    ch, cy : ndarray or float
        Hub-plane C_H (aft) and C_Y (toward ψ = 90°) [-].
    cmx, cmy : ndarray or float
        Spring hub moments C_Mx (ψ = 90° side down) and C_My (nose-up) on the airframe [-].
    ct_over_sigma : ndarray or float
        Blade loading C_T/σ [-].
    beta_0, beta_1c, beta_1s : ndarray or float
        Coning and hub-plane first-harmonic flapping [rad].
    advance_ratio, inflow_ratio : ndarray or float
        μ and the hub-plane λ [-].
    collective, collective_root : ndarray or float
        Control collective at 0.75R and at the root [rad].
    blade_collective : ndarray or float
        Blade pitch at 0.75R, θ_0.75 − K_Pβ₀ [rad].
    planes : ReferencePlanes
        The plane-dependent values in the hub, tip-path, no-feathering and control planes.
    retreating_tip_angle_of_attack : ndarray or float
        α(1, 270°) [rad].
    max_angle_of_attack, max_angle_radius, max_angle_azimuth : ndarray or float
        Largest section angle of attack over x ≥ 0.3, U_T > 0.05 [rad], and where [-], [rad]; NaN unless
        ``diagnostics``.
    advancing_tip_mach : ndarray or float or None
        (1 + μ)ΩR/c [-] when the tip Mach number was given.
    reversed_flow_area : ndarray or float
        Fraction of the disk in reversed flow, μ²/4 [-].
    warnings : tuple of str
        Codes raised at any operating point.
    """

    ct: np.ndarray | float
    cq: np.ndarray | float
    cp: np.ndarray | float
    ch: np.ndarray | float
    cy: np.ndarray | float
    cmx: np.ndarray | float
    cmy: np.ndarray | float
    ct_over_sigma: np.ndarray | float
    beta_0: np.ndarray | float
    beta_1c: np.ndarray | float
    beta_1s: np.ndarray | float
    advance_ratio: np.ndarray | float
    inflow_ratio: np.ndarray | float
    collective: np.ndarray | float
    collective_root: np.ndarray | float
    blade_collective: np.ndarray | float
    planes: ReferencePlanes
    retreating_tip_angle_of_attack: np.ndarray | float
    max_angle_of_attack: np.ndarray | float
    max_angle_radius: np.ndarray | float
    max_angle_azimuth: np.ndarray | float
    advancing_tip_mach: np.ndarray | float | None
    reversed_flow_area: np.ndarray | float
    warnings: tuple[str, ...]


def _scalar_or_array(value):
    value = np.asarray(value, dtype=float)
    return value[()] if value.ndim == 0 else value


def require_closed_form_advance_ratio(advance_ratio) -> None:
    """Refuse μ outside [0, 0.5] (error ``mu_out_of_range``, notes §2.12.2)."""
    mu = np.asarray(advance_ratio, dtype=float)
    if not np.all(np.isfinite(mu)) or np.any(mu < 0.0):
        raise OutsideValidityError("advance ratio must be finite and non-negative", parameter="advance_ratio")
    if np.any(mu > MAX_ADVANCE_RATIO):
        raise OutsideValidityError(f"mu_out_of_range: closed forms hold up to mu = {MAX_ADVANCE_RATIO}; use the "
                                   "numerical model beyond", parameter="advance_ratio")


def harmonic_flapping(blade: BladeProperties, advance_ratio, inflow_ratio, collective, theta_1c=0.0,
                      theta_1s=0.0) -> HarmonicFlapping:
    """Harmonic-balance solution of the rigid flap equation with root spring and δ₃ (notes §2.12.1, §3.1–3.5).

    The flap equation β″ + γ(1/8 + μs/6)β′ + [ν_β² + γμc(1/6 + μs/4) + γK_Pm_θ]β = γ[θ₀m_θ + θ_tw(1/10 + μs/4 +
    μ²s²/6) − λ(1/6 + μs/4) + (θ₁c c + θ₁s s)m_θ], m_θ = 1/8 + μs/3 + μ²s²/4, balanced in its mean, cos ψ and
    sin ψ parts: A b = r with b = (β₀, β₁c, β₁s), ε = (ν_β² − 1)/γ (``docs/physics/forward-rotor.md``).

    Parameters
    ----------
    blade : BladeProperties
        σ, a, θ_tw, γ, ν_β, K_P.
    advance_ratio : array_like
        μ [-].
    inflow_ratio : array_like
        Hub-plane inflow λ [-] (any plane when ν_β = 1 and K_P = 0).
    collective : array_like
        Control collective θ_0.75 [rad].
    theta_1c, theta_1s : array_like
        Hub-plane control cyclic [rad].
    """
    mu, lam, theta_75, t1c, t1s = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in
                                                        (advance_ratio, inflow_ratio, collective, theta_1c, theta_1s)))
    require_closed_form_advance_ratio(mu)
    gamma, kp, tw = blade.lock_number, blade.pitch_flap_coupling, blade.twist
    theta_0 = theta_75 - COLLECTIVE_STATION * tw
    eps = (blade.flap_frequency**2 - 1.0) / gamma
    mu2 = mu * mu
    zero = np.zeros_like(mu)
    matrix = np.stack([
        np.stack([blade.flap_frequency**2 / gamma + kp * (1.0 + mu2) / 8.0, zero, kp * mu / 6.0], -1),  # mean row
        np.stack([mu / 6.0, eps + kp * (1.0 / 8.0 + mu2 / 16.0), 1.0 / 8.0 + mu2 / 16.0], -1),  # cos ψ row
        np.stack([kp * mu / 3.0, mu2 / 16.0 - 1.0 / 8.0, eps + kp * (1.0 / 8.0 + 3.0 * mu2 / 16.0)], -1),  # sin ψ row
    ], -2)
    rhs = np.stack([
        theta_0 * (1.0 + mu2) / 8.0 + tw * (0.1 + mu2 / 12.0) + mu * t1s / 6.0 - lam / 6.0,
        t1c * (1.0 / 8.0 + mu2 / 16.0),
        mu * theta_0 / 3.0 + mu * tw / 4.0 + t1s * (1.0 / 8.0 + 3.0 * mu2 / 16.0) - mu * lam / 4.0,
    ], -1)
    beta = np.linalg.solve(matrix, rhs[..., None])[..., 0]  # Eq. (2.12.1): A b = r
    return HarmonicFlapping(*(_scalar_or_array(beta[..., k]) for k in range(3)))


def tip_path_plane_coefficients(blade: BladeProperties, advance_ratio, inflow_ratio, collective_root, theta_1c,
                                theta_1s, beta_0) -> tuple:
    """C_T, C_H, C_Y, C_Q [-] from tip-path-plane values (notes §2.12; ``docs/physics/forward-rotor.md``).

    Exact span and azimuth integrals of the plain loads with uniform λ, x₀ = 0, no 1/rev flapping::

        C_T/σ = (a/2)[θ₀(1/3 + μ²/2) + θ_tw(1 + μ²)/4 + μθ₁s/2 − λ/2]
        C_H/σ = C_d0μ/4 + (a/2)[λμ(θ₀/2 + θ_tw/4) + λθ₁s/4 − β₀θ₁c/6 + μβ₀²/4]
        C_Y/σ = (a/2)[−β₀μ(3θ₀/4 + θ_tw/2) − β₀θ₁s(1/6 + μ²/2) + 3μβ₀λ/2 − λθ₁c/4]
        C_Q/σ = (C_d0/8)(1 + μ²) + (a/2)[λ(θ₀/3 + θ_tw/4 + μθ₁s/4) − λ²/2 − μ²β₀²/4 + μβ₀θ₁c/6]

    Parameters
    ----------
    blade : BladeProperties
        σ, a, C_d0, θ_tw.
    advance_ratio : array_like
        μ [-].
    inflow_ratio : array_like
        Tip-path-plane inflow λ_TPP [-].
    collective_root : array_like
        Blade pitch at the root θ₀ [rad].
    theta_1c, theta_1s : array_like
        Tip-path-plane cyclic blade pitch [rad].
    beta_0 : array_like
        Coning β₀ [rad].
    """
    mu, lam, th0, t1c, t1s, b0 = advance_ratio, inflow_ratio, collective_root, theta_1c, theta_1s, beta_0
    sigma, half_a, cd0, tw = blade.solidity, 0.5 * blade.lift_slope, blade.drag_coefficient, blade.twist
    mu2 = mu * mu
    ct = sigma * half_a * (th0 * (1 / 3 + mu2 / 2) + tw * (1 + mu2) / 4 + mu * t1s / 2 - lam / 2)  # Eq. (2.12) C_T
    ch = sigma * (cd0 * mu / 4 + half_a * (lam * mu * (th0 / 2 + tw / 4) + lam * t1s / 4 - b0 * t1c / 6
                                           + mu * b0 * b0 / 4))  # Eq. (2.12) C_H
    cy = sigma * half_a * (-b0 * mu * (3 * th0 / 4 + tw / 2) - b0 * t1s * (1 / 6 + mu2 / 2) + 1.5 * mu * b0 * lam
                           - lam * t1c / 4)  # Eq. (2.12) C_Y
    cq = sigma * (cd0 / 8 * (1 + mu2) + half_a * (lam * (th0 / 3 + tw / 4 + mu * t1s / 4) - lam * lam / 2
                                                  - mu2 * b0 * b0 / 4 + mu * b0 * t1c / 6))  # Eq. (2.12) C_Q
    return ct, ch, cy, cq


def retreating_tip_angle_of_attack(advance_ratio, inflow_ratio, collective_root, twist, theta_1s, beta_1c):
    """Angle of attack at the retreating tip, α(1, 270°) = θ₀ + θ_tw − θ₁s − (λ + β₁c)/(1 − μ) [rad].

    Valid in any plane with that plane's values (notes §2.12.2; ``docs/physics/forward-rotor.md``).

    Parameters
    ----------
    advance_ratio : array_like
        μ [-], < 1.
    inflow_ratio : array_like
        λ in the chosen plane [-].
    collective_root : array_like
        Blade root pitch θ₀ [rad].
    twist : float
        Linear twist θ_tw [rad].
    theta_1s : array_like
        Lateral cyclic blade pitch θ₁s in the plane [rad].
    beta_1c : array_like
        Longitudinal flapping β₁c relative to the plane [rad].
    """
    return collective_root + twist - theta_1s - (inflow_ratio + beta_1c) / (1.0 - advance_ratio)  # Eq. (2.12.2)


def section_angle_of_attack(x, psi, advance_ratio, inflow_ratio, collective_root, twist, theta_1c, theta_1s,
                            beta_0, beta_1c, beta_1s):
    """Section angle of attack α_s = θ − U_P/U_T [rad] (notes §2.12; ``docs/physics/forward-rotor.md``).

    θ = θ₀ + θ_tw x + θ₁c cos ψ + θ₁s sin ψ, U_T = x + μ sin ψ, U_P = λ + xβ′ + μβ cos ψ with first-harmonic β, all
    in one plane; the result is the same in every plane. Undefined where U_T = 0.

    Parameters
    ----------
    x : array_like
        Radius r/R [-].
    psi : array_like
        Azimuth ψ, 0 downwind [rad].
    advance_ratio, inflow_ratio : array_like
        μ and λ [-].
    collective_root, twist, theta_1c, theta_1s : array_like
        Blade pitch θ₀, θ_tw, θ₁c, θ₁s [rad].
    beta_0, beta_1c, beta_1s : array_like
        Flapping [rad].
    """
    s, c = np.sin(psi), np.cos(psi)
    theta = collective_root + twist * x + theta_1c * c + theta_1s * s
    beta = beta_0 + beta_1c * c + beta_1s * s
    beta_dot = -beta_1c * s + beta_1s * c
    ut = x + advance_ratio * s  # U_T
    up = inflow_ratio + x * beta_dot + advance_ratio * beta * c  # U_P
    return theta - up / ut  # α_s = θ − U_P/U_T


def _max_on_grid(args, psi, x):
    """Largest α_s over the grid's cells with U_T > 0.05: (α, x, ψ)."""
    mu = args[0]
    ut = x[None, :] + mu * np.sin(psi)[:, None]
    valid = ut > STALL_SEARCH_MIN_UT
    safe_x = np.where(valid, x[None, :], 1.0)
    safe_psi = np.where(valid, psi[:, None], 0.5 * np.pi)
    alpha = np.where(valid, section_angle_of_attack(safe_x, safe_psi, *args), -np.inf)
    i, j = np.unravel_index(np.argmax(alpha), alpha.shape)
    return alpha[i, j], x[j], psi[i]


def max_section_angle_of_attack(advance_ratio, inflow_ratio, collective_root, twist, theta_1c, theta_1s, beta_0,
                                beta_1c, beta_1s) -> tuple:
    """Largest section angle of attack on the disk and where it occurs (notes §2.12.2;
    ``docs/physics/forward-rotor.md``).

    Searched over x ≥ 0.3 with U_T > 0.05 on a Δψ = 0.25°, Δx = 0.001 grid: a coarse pass on every 8th azimuth and
    10th radius, then the fine grid around the coarse maximum. One operating point (scalars).

    Parameters
    ----------
    advance_ratio, inflow_ratio : float
        μ and λ [-].
    collective_root, twist, theta_1c, theta_1s : float
        Blade pitch θ₀, θ_tw, θ₁c, θ₁s [rad].
    beta_0, beta_1c, beta_1s : float
        Flapping [rad].

    Returns
    -------
    tuple of float
        (α_max [rad], x [-], ψ [rad] in [0, 2π)).
    """
    args = (advance_ratio, inflow_ratio, collective_root, twist, theta_1c, theta_1s, beta_0, beta_1c, beta_1s)
    n_psi = round(2.0 * np.pi / STALL_GRID_AZIMUTH_STEP)
    n_x = round((1.0 - STALL_SEARCH_MIN_RADIUS) / STALL_GRID_RADIAL_STEP)
    stride_psi, stride_x = STALL_GRID_STRIDE
    coarse_psi = np.arange(0, n_psi, stride_psi)
    coarse_x = np.arange(0, n_x + 1, stride_x)
    _, x_best, psi_best = _max_on_grid(args, coarse_psi * STALL_GRID_AZIMUTH_STEP,
                                       STALL_SEARCH_MIN_RADIUS + coarse_x * STALL_GRID_RADIAL_STEP)
    i0 = round(psi_best / STALL_GRID_AZIMUTH_STEP)
    j0 = round((x_best - STALL_SEARCH_MIN_RADIUS) / STALL_GRID_RADIAL_STEP)
    fine_psi = np.mod(np.arange(i0 - 2 * stride_psi, i0 + 2 * stride_psi + 1), n_psi)
    fine_x = np.arange(max(0, j0 - 2 * stride_x), min(n_x, j0 + 2 * stride_x) + 1)
    return _max_on_grid(args, fine_psi * STALL_GRID_AZIMUTH_STEP,
                        STALL_SEARCH_MIN_RADIUS + fine_x * STALL_GRID_RADIAL_STEP)


def rotor_flags(advance_ratio, ct_over_sigma, angles, plane_angle=None, max_angle_of_attack=None,
                stall_angle=DEFAULT_STALL_ANGLE, advancing_tip_mach=None) -> tuple[str, ...]:
    """Validity warnings of a forward-flight rotor state (notes §2.12.2; ``docs/physics/forward-rotor.md``).

    Parameters
    ----------
    advance_ratio : array_like
        μ [-] (``reversed_flow`` above 0.3).
    ct_over_sigma : array_like
        C_T/σ [-] (``high_blade_loading`` above 0.12).
    angles : sequence of array_like
        θ_0.75, β and cyclic values [rad] (``large_angles`` beyond ±15°).
    plane_angle : array_like, optional
        Shaft or disk angle α [rad] (``large_angles`` beyond ±25°).
    max_angle_of_attack : array_like, optional
        Largest section angle of attack [rad] (``blade_stall`` above ``stall_angle``).
    stall_angle : float
        α_stall [rad].
    advancing_tip_mach : array_like, optional
        (1 + μ)ΩR/c [-] (``compressibility`` above 0.9).
    """
    def above(value, limit):  # value > limit anywhere: one comparison and one reduction
        return bool((np.asarray(value) > limit).any())

    flags = []
    if above(advance_ratio, REVERSED_FLOW_ADVANCE_RATIO):
        flags.append(REVERSED_FLOW)
    if max_angle_of_attack is not None and above(max_angle_of_attack, stall_angle):
        flags.append(BLADE_STALL)
    if above(ct_over_sigma, HIGH_BLADE_LOADING):
        flags.append(HIGH_LOADING)
    if advancing_tip_mach is not None and above(advancing_tip_mach, COMPRESSIBILITY_MACH):
        flags.append(COMPRESSIBILITY)
    large = any(above(np.abs(a), LARGE_ANGLE) for a in angles)
    if large or (plane_angle is not None and above(np.abs(plane_angle), LARGE_PLANE_ANGLE)):
        flags.append(LARGE_ANGLES)
    return tuple(flags)


def _validated_inputs(advance_ratio, inflow_ratio, collective, theta_1c, theta_1s, shaft_angle):
    names = ("advance_ratio", "inflow_ratio", "collective", "theta_1c", "theta_1s", "shaft_angle")
    values = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in
                                   (advance_ratio, inflow_ratio, collective, theta_1c, theta_1s, shaft_angle)))
    for name, value in zip(names, values, strict=True):
        if not np.all(np.isfinite(value)):
            raise OutsideValidityError(f"{name} must be finite", parameter=name)
    require_closed_form_advance_ratio(values[0])
    return values


def closed_form_rotor(blade: BladeProperties, advance_ratio, inflow_ratio, collective, theta_1c=0.0, theta_1s=0.0,
                      *, shaft_angle=0.0, tip_mach=None, stall_angle: float = DEFAULT_STALL_ANGLE,
                      diagnostics: bool = True) -> ClosedFormResult:
    """Rotor loads, flapping and hub moments by the closed forms (notes §2.10–2.12, §2.15, §3.4).

    Steps (``docs/physics/forward-rotor.md``): harmonic-balance flapping in the hub plane; blade pitch
    θ = θ_con − K_Pβ; the tip-path plane λ_T = λ_H + μβ₁c, θ₁s,T = θ₁s,H + β₁c, θ₁c,T = θ₁c,H − β₁s; the closed forms
    there; C_H,H = C_H,T − β₁cC_T, C_Y,H = C_Y,T − β₁sC_T. Hub moments C_My = −(σa/2γ)(ν_β² − 1)β₁c,
    C_Mx = −(σa/2γ)(ν_β² − 1)β₁s. They satisfy C_Q = λC_T − μC_H + (σC_d0/8)(1 + 3μ²) in every plane.

    Parameters
    ----------
    blade : BladeProperties
        σ, a, C_d0, θ_tw, γ, ν_β, K_P.
    advance_ratio : array_like
        μ [-], 0 ≤ μ ≤ 0.5.
    inflow_ratio : array_like
        Hub-plane inflow λ_HP, positive down [-].
    collective : array_like
        Control collective θ_0.75 [rad].
    theta_1c, theta_1s : array_like
        Hub-plane control cyclic [rad].
    shaft_angle : array_like
        Shaft angle α_HP from the flight path, nose-down positive [rad]; only sets the planes' angles (0: angles
        relative to the shaft).
    tip_mach : array_like, optional
        Hover tip Mach number ΩR/c [-], for the advancing-tip Mach number and ``compressibility``.
    stall_angle : float
        α_stall [rad] of the ``blade_stall`` flag.
    diagnostics : bool
        Search the largest section angle of attack (per point; off inside iterations such as trim).

    Returns
    -------
    ClosedFormResult

    Raises
    ------
    OutsideValidityError
        μ outside [0, 0.5] (``mu_out_of_range``) or non-finite inputs.
    """
    mu, lam, theta_75, t1c_con, t1s_con, alpha = _validated_inputs(advance_ratio, inflow_ratio, collective, theta_1c,
                                                                   theta_1s, shaft_angle)
    kp, tw = blade.pitch_flap_coupling, blade.twist
    flap = harmonic_flapping(blade, mu, lam, theta_75, t1c_con, t1s_con)
    b0, b1c, b1s = (np.asarray(v) for v in (flap.beta_0, flap.beta_1c, flap.beta_1s))
    theta_0 = theta_75 - COLLECTIVE_STATION * tw - kp * b0  # blade pitch θ = θ_con − K_Pβ
    t1c, t1s = t1c_con - kp * b1c, t1s_con - kp * b1s
    ct, ch_t, cy_t, cq = tip_path_plane_coefficients(blade, mu, lam + mu * b1c, theta_0, t1c - b1s, t1s + b1c, b0)
    ch, cy = ch_t - b1c * ct, cy_t - b1s * ct  # back to the hub plane, §2.15
    moment_scale = -blade.solidity * blade.lift_slope / (2.0 * blade.lock_number) * (blade.flap_frequency**2 - 1.0)
    hub = hub_plane(alpha, lam, ch, cy, t1c, t1s, b1c, b1s)
    planes = reference_planes(hub, mu, ct, kp)
    if diagnostics:
        found = np.array([max_section_angle_of_attack(*point) for point in zip(
            *(np.ravel(v) for v in np.broadcast_arrays(mu, lam, theta_0, tw, t1c, t1s, b0, b1c, b1s)), strict=True)])
        max_alpha, max_x, max_psi = (found[:, k].reshape(mu.shape) for k in range(3))
    else:
        max_alpha = max_x = max_psi = np.full(mu.shape, np.nan)
    mach = None if tip_mach is None else (1.0 + mu) * np.asarray(tip_mach, dtype=float)
    ct_over_sigma = ct / blade.solidity
    warnings = rotor_flags(mu, ct_over_sigma, (theta_75, b0, b1c, b1s, t1c_con, t1s_con), alpha,
                           max_alpha if diagnostics else None, stall_angle, mach)
    out = _scalar_or_array
    return ClosedFormResult(
        ct=out(ct), cq=out(cq), cp=out(cq), ch=out(ch), cy=out(cy),
        cmx=out(moment_scale * b1s), cmy=out(moment_scale * b1c),  # Eq. (3.4): C_M = −(σa/2γ)(ν_β² − 1)β₁
        ct_over_sigma=out(ct_over_sigma), beta_0=out(b0), beta_1c=out(b1c), beta_1s=out(b1s),
        advance_ratio=out(mu), inflow_ratio=out(lam), collective=out(theta_75),
        collective_root=out(theta_75 - COLLECTIVE_STATION * tw), blade_collective=out(theta_75 - kp * b0),
        planes=planes,
        retreating_tip_angle_of_attack=out(retreating_tip_angle_of_attack(mu, lam, theta_0, tw, t1s, b1c)),
        max_angle_of_attack=out(max_alpha), max_angle_radius=out(max_x), max_angle_azimuth=out(max_psi),
        advancing_tip_mach=None if mach is None else out(mach), reversed_flow_area=out(mu * mu / 4.0),
        warnings=warnings,
    )

