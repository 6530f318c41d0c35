"""Coupled flap–lag stability of a hingeless blade in hover (Ormiston & Hodges 1972), notes §6.6–6.7.

A rigid blade hinged at the centre (e = 0) on flap and lag springs (``docs/physics/aeroelastic-stability.md`` §4):
hub springs inboard of the pitch bearing in series with blade springs outboard of it that turn with the
collective θ; R is the fraction of the flexibility in the blade (R = 0 all hub, R = 1 all blade), the same for
flap and lag. ν_β and ν_ζ are the rotating frequencies at θ = 0, ω_β² = ν_β² − 1 and ω_ζ² = ν_ζ². With
Δ = 1 + R(1 − R)(ω_ζ² − ω_β²)² sin²θ/(ω_β²ω_ζ²), the series springs give, Eq. (L1),

    K_ββ = [ω_β² + R(ω_ζ² − ω_β²)sin²θ]/Δ,   K_ζζ = [ω_ζ² − R(ω_ζ² − ω_β²)sin²θ]/Δ,
    K_βζ = K_ζβ = −R(ω_ζ² − ω_β²) sinθ cosθ/Δ.

Quasi-steady strip theory with constant C_d0 and uniform inflow λ = (σa/16)(√(1 + 64θ/(3σa)) − 1) (or the
notes' 3/4-radius form, Eq. 2.5.42) gives, with K_t = K + diag(1, 0) and the moderate-deflection ordering
(β₀² ≪ 1), the equilibrium and the perturbation equations q″ + C q′ + K_t q = 0 for q = (β, ζ) (Eqs. (L3)–(L4)):

    K_t (β₀, ζ₀)ᵀ = γ(θ/8 − λ/6,  θλ/6 − λ²/4 + C_d0/(8a))ᵀ
    C = [[γ/8, γ(θ/4 − λ/6) − 2β₀], [2β₀ − γ(θ/8 − λ/3), γ(θλ/6 + C_d0/(4a))]]

ζ is positive against the rotation (lag). Limits: rigid blade, e = 0, hover, no precone, pitch–lag coupling,
torsion or dynamic inflow; β₀ ≲ 0.15; attached flow only up to θ ≈ 0.25–0.3 rad.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import OutsideValidityError, require
from .eigen import NEUTRAL_BAND, EigenSolution, modes, state_matrix
from .pitch_flap import characteristic_quartic, hurwitz_flutter_determinant, scan_crossings

MODEL = "ormiston_hodges_flap_lag_hover"
CONVENTIONS = (
    "time ψ = Ωt, eigenvalues s per rev; β flap positive up; ζ lag positive against the rotation (lead = −ζ); θ "
    "collective positive nose-up, λ positive down; Re s > 0 is unstable, damping ratio −Re s/|s| positive when "
    f"stable, |Re s| < {NEUTRAL_BAND:g} neutral"
)
BRANCH = (
    "lag mode: the root with Im s ≥ 0 and the largest lag share; flap mode: the largest flap share of the others; "
    "boundaries: sign changes of max Re s over all roots on the scan grid, refined by brentq"
)
DOFS = ("flap", "lag")

#: Scan steps: collective [rad] (the page asks for ≤ 0.0005) and lag frequency [per rev].
COLLECTIVE_STEP = 0.0005
LAG_FREQUENCY_STEP = 0.005
#: brentq tolerance on a boundary [rad or per rev].
BOUNDARY_XTOL = 1e-10
#: Validity flags: attached flow [rad] and the moderate-deflection ordering [rad].
ATTACHED_FLOW_COLLECTIVE = 0.3
MODERATE_CONING = 0.15
#: Largest collective accepted [rad].
MAX_COLLECTIVE = np.pi / 4


@dataclass(frozen=True)
class HoverInflow:
    """A uniform hover inflow λ = (σa/16)(√(1 + f θ/(σa)) − 1) (notes §2.5).

    Attributes
    ----------
    factor : float
        f [-]: 64/3 from momentum and blade-element thrust of the whole untwisted blade, 24 from the local
        balance at x = 3/4.
    description : str
        Where the form comes from.
    """

    factor: float
    description: str


#: Inflow options: name → :class:`HoverInflow`. The API exposes the keys.
INFLOW_MODELS: dict[str, HoverInflow] = {
    "uniform": HoverInflow(64.0 / 3.0, "momentum with the blade-element thrust C_T = (σa/2)(θ/3 − λ/2) of an "
                                       "untwisted blade (default)"),
    "three_quarter": HoverInflow(24.0, "the local blade-element–momentum inflow at x = 3/4 (notes Eq. 2.5.42), "
                                       "an approximation used in aeroelastic work"),
}


@dataclass(frozen=True)
class FlapLagBlade:
    """The rigid, spring-restrained hingeless blade of Ormiston & Hodges (notes §6.6).

    Attributes
    ----------
    lock_number : float
        γ [-].
    solidity : float
        σ [-].
    lift_curve_slope : float
        a [1/rad].
    profile_drag_coefficient : float
        C_d0 [-].
    flap_frequency : float
        ν_β at θ = 0 [per rev], above 1.
    structural_coupling : float
        R [-], in [0, 1].
    """

    lock_number: float
    solidity: float
    lift_curve_slope: float
    profile_drag_coefficient: float
    flap_frequency: float
    structural_coupling: float

    def __post_init__(self) -> None:
        checks = (
            (self.lock_number > 0, "lock_number", "the Lock number must be positive"),
            (0 < self.solidity < 1, "solidity", "the solidity must lie in (0, 1)"),
            (self.lift_curve_slope > 0, "lift_curve_slope", "the lift-curve slope must be positive"),
            (self.profile_drag_coefficient >= 0, "profile_drag_coefficient", "C_d0 must not be negative"),
            (self.flap_frequency > 1, "flap_frequency",
             "the flap frequency must exceed 1 per rev (a hingeless blade has a flap spring)"),
            (0 <= self.structural_coupling <= 1, "structural_coupling", "R must lie in [0, 1]"),
        )
        for ok, parameter, message in checks:
            if not (ok and np.isfinite(getattr(self, parameter))):
                raise OutsideValidityError(message, parameter=parameter)


@dataclass(frozen=True)
class FlapLagMatrices:
    """Equilibrium and perturbation matrices at each operating point (arrays broadcast over ν_ζ, θ).

    Attributes
    ----------
    inflow_ratio : ndarray
        λ [-].
    beta_0, zeta_0 : ndarray
        Equilibrium flap and lag [rad].
    damping : ndarray
        C [per rev], shape (..., 2, 2).
    stiffness : ndarray
        K_t = K + diag(1, 0) [per rev²], shape (..., 2, 2); the mass matrix is the identity.
    """

    inflow_ratio: np.ndarray
    beta_0: np.ndarray
    zeta_0: np.ndarray
    damping: np.ndarray
    stiffness: np.ndarray


@dataclass(frozen=True)
class CollectiveBoundary:
    """The stability boundaries in collective at one lag frequency.

    Attributes
    ----------
    lag_frequency : float
        ν_ζ [per rev].
    critical_collective : tuple of float
        Every onset of instability (stable below, unstable above) up to the scan limit [rad]; empty when stable.
    unstable_bands : tuple of (float, float)
        The unstable collective intervals [rad]; a band still unstable at the scan limit ends there.
    routh_hurwitz_collective : tuple of float
        The onsets again, from the Routh–Hurwitz determinant of the quartic [rad].
    converged, iterations, residual
        The ``brentq`` refinements: all converged, the most iterations, the largest |max Re s| at a boundary.
    """

    lag_frequency: float
    critical_collective: tuple[float, ...]
    unstable_bands: tuple[tuple[float, float], ...]
    routh_hurwitz_collective: tuple[float, ...]
    converged: bool
    iterations: int
    residual: float


@dataclass(frozen=True)
class LagFrequencyBoundary:
    """The unstable lag-frequency bands at one collective.

    Attributes
    ----------
    collective : float
        θ [rad].
    unstable_bands : tuple of (float, float)
        The unstable ν_ζ intervals [per rev]; a band reaching an end of the scanned range ends there.
    converged, iterations, residual
        As in :class:`CollectiveBoundary`.
    """

    collective: float
    unstable_bands: tuple[tuple[float, float], ...]
    converged: bool
    iterations: int
    residual: float


@dataclass(frozen=True)
class FlapLagResult:
    """Flap–lag stability in hover at each operating point, and optionally the boundaries.

    Attributes
    ----------
    model, conventions, branch, inflow : str
        The model, its sign conventions, the mode and boundary choice, and the inflow option.
    lag_frequency, collective : ndarray
        ν_ζ [per rev] and θ [rad], broadcast together.
    inflow_ratio, beta_0, zeta_0 : ndarray
        λ [-], β₀ and ζ₀ [rad].
    flap_mode, lag_mode : tuple of EigenSolution
        The flap and lag modes, one per operating point in C order of the broadcast shape.
    stable : ndarray of bool
        Every root in the neutral band or below.
    collective_boundaries : tuple of CollectiveBoundary
        With ``find_boundary``: one per lag frequency given (flattened), else empty.
    lag_frequency_boundaries : tuple of LagFrequencyBoundary
        With ``find_boundary``: one per collective given (flattened), else empty.
    warnings : tuple of str
        Validity flags.
    """

    model: str
    conventions: str
    branch: str
    inflow: str
    lag_frequency: np.ndarray
    collective: np.ndarray
    inflow_ratio: np.ndarray
    beta_0: np.ndarray
    zeta_0: np.ndarray
    flap_mode: tuple[EigenSolution, ...]
    lag_mode: tuple[EigenSolution, ...]
    stable: np.ndarray
    collective_boundaries: tuple[CollectiveBoundary, ...]
    lag_frequency_boundaries: tuple[LagFrequencyBoundary, ...]
    warnings: tuple[str, ...]


def hover_inflow(collective, solidity: float, lift_curve_slope: float, inflow: str = "uniform") -> np.ndarray:
    """Uniform hover inflow λ = (σa/16)(√(1 + fθ/(σa)) − 1), f = 64/3 or 24 (notes §2.5, Eq. 2.5.42).

    Eq. (L2) of ``docs/physics/aeroelastic-stability.md`` §4.

    Parameters
    ----------
    collective : float or array_like
        θ [rad], non-negative.
    solidity : float
        σ [-].
    lift_curve_slope : float
        a [1/rad].
    inflow : str
        Key of :data:`INFLOW_MODELS` [-].
    """
    record = _inflow(inflow)
    theta = _collective(collective)
    sa = solidity * lift_curve_slope
    return sa / 16.0 * (np.sqrt(1.0 + record.factor * theta / sa) - 1.0)  # Eq. (L2)


def structural_stiffness(flap_frequency: float, lag_frequency, structural_coupling: float, collective) -> np.ndarray:
    """The series hub–blade spring stiffness K(θ) of Ormiston & Hodges (notes §6.6; Eq. (L1) of
    ``docs/physics/aeroelastic-stability.md`` §4).

    The inverse of the compliance (1 − R)D + R TᵀDT, D = diag(1/ω_β², 1/ω_ζ²), T = [[cos θ, sin θ],
    [−sin θ, cos θ]]: with ζ positive lag and θ nose-up, K_βζ < 0.

    Parameters
    ----------
    flap_frequency : float
        ν_β at θ = 0 [per rev], above 1.
    lag_frequency : float or array_like
        ν_ζ at θ = 0 [per rev].
    structural_coupling : float
        R [-].
    collective : float or array_like
        θ [rad], broadcast with ν_ζ.

    Returns
    -------
    ndarray
        Shape (..., 2, 2) for q = (β, ζ) [per rev²].
    """
    if not flap_frequency > 1:
        raise OutsideValidityError("the flap frequency must exceed 1 per rev", parameter="flap_frequency")
    if not 0 <= structural_coupling <= 1:
        raise OutsideValidityError("R must lie in [0, 1]", parameter="structural_coupling")
    nu_z, theta = np.broadcast_arrays(_lag_frequency(lag_frequency), np.asarray(collective, dtype=float))
    r, w_b, w_z = structural_coupling, flap_frequency**2 - 1.0, nu_z**2
    s, c, split = np.sin(theta), np.cos(theta), w_z - w_b
    delta = 1.0 + r * (1.0 - r) * split**2 * s * s / (w_b * w_z)  # Eq. (L1)
    stiffness = np.empty(theta.shape + (2, 2))
    stiffness[..., 0, 0] = (w_b + r * split * s * s) / delta
    stiffness[..., 1, 1] = (w_z - r * split * s * s) / delta
    stiffness[..., 0, 1] = stiffness[..., 1, 0] = -r * split * s * c / delta
    return stiffness


def flap_lag_matrices(blade: FlapLagBlade, lag_frequency, collective, inflow: str = "uniform") -> FlapLagMatrices:
    """Equilibrium (β₀, ζ₀) and the matrices C, K_t of q″ + Cq′ + K_t q = 0 (notes §6.6.1).

    Eqs. (L3)–(L4) of ``docs/physics/aeroelastic-stability.md`` §4:

        K_t (β₀, ζ₀)ᵀ = γ(θ/8 − λ/6,  θλ/6 − λ²/4 + C_d0/(8a))ᵀ
        C = [[γ/8, γ(θ/4 − λ/6) − 2β₀], [2β₀ − γ(θ/8 − λ/3), γ(θλ/6 + C_d0/(4a))]]

    Parameters
    ----------
    blade : FlapLagBlade
        The blade.
    lag_frequency : float or array_like
        ν_ζ [per rev].
    collective : float or array_like
        θ [rad], broadcast with ν_ζ.
    inflow : str
        Key of :data:`INFLOW_MODELS` [-].
    """
    gamma, cd_a = blade.lock_number, blade.profile_drag_coefficient / blade.lift_curve_slope
    nu_z, theta = np.broadcast_arrays(_lag_frequency(lag_frequency), _collective(collective))
    lam = hover_inflow(theta, blade.solidity, blade.lift_curve_slope, inflow)
    stiffness = structural_stiffness(blade.flap_frequency, nu_z, blade.structural_coupling, theta)
    stiffness[..., 0, 0] += 1.0  # the centrifugal flap stiffness: K_t = K + diag(1, 0)
    forcing = gamma * np.stack([theta / 8 - lam / 6, theta * lam / 6 - lam**2 / 4 + cd_a / 8], axis=-1)  # Eq. (L3)
    beta_0, zeta_0 = np.moveaxis(np.linalg.solve(stiffness, forcing[..., None])[..., 0], -1, 0)
    damping = np.empty(theta.shape + (2, 2))
    damping[..., 0, 0] = gamma / 8  # Eq. (L4)
    damping[..., 0, 1] = gamma * (theta / 4 - lam / 6) - 2 * beta_0  # lift change from ζ′, and Coriolis
    damping[..., 1, 0] = 2 * beta_0 - gamma * (theta / 8 - lam / 3)  # Coriolis, and induced drag from β′
    damping[..., 1, 1] = gamma * (theta * lam / 6 + cd_a / 4)
    return FlapLagMatrices(lam, beta_0, zeta_0, damping, stiffness)


def critical_collectives(blade: FlapLagBlade, lag_frequency: float, inflow: str = "uniform",
                         max_collective: float = 0.6) -> CollectiveBoundary:
    """Every collective at which the blade turns unstable, for one lag frequency (notes §6.7.1).

    Scans θ over (0, θ_max] in equal steps of at most Δθ = 0.0005 rad, brackets each sign change of max Re s
    and refines it with ``brentq`` (xtol 1e-10); the onsets are found again from the Routh–Hurwitz determinant Δ₃ of
    det(Is² + Cs + K_t) (``docs/physics/aeroelastic-stability.md`` §4).

    Parameters
    ----------
    blade : FlapLagBlade
        The blade.
    lag_frequency : float
        ν_ζ [per rev].
    inflow : str
        Key of :data:`INFLOW_MODELS` [-].
    max_collective : float
        θ_max, the end of the scan [rad].
    """
    nu = float(_lag_frequency(lag_frequency))
    theta_max = float(max_collective)
    if not COLLECTIVE_STEP <= theta_max <= MAX_COLLECTIVE:
        raise OutsideValidityError(f"the scan limit must lie in [{COLLECTIVE_STEP}, {MAX_COLLECTIVE:.4f}] rad",
                                   parameter="max_collective")
    count = int(np.ceil(theta_max / COLLECTIVE_STEP - 1e-9))
    grid = np.linspace(theta_max / count, theta_max, count)  # steps of at most Δθ, ending at θ_max

    def growth(theta):
        return _growth(flap_lag_matrices(blade, nu, theta, inflow))

    def determinant(theta):  # −Δ₃ where every coefficient is positive: rises through 0 at an onset
        m = flap_lag_matrices(blade, nu, theta, inflow)
        a = characteristic_quartic(np.eye(2), m.damping, m.stiffness)
        return np.where(np.all(a > 0, axis=-1), -hurwitz_flutter_determinant(a), np.nan)

    values = growth(grid)
    crossings = scan_crossings(growth, grid, values, xtol=BOUNDARY_XTOL)
    rh = scan_crossings(determinant, grid, determinant(grid), xtol=BOUNDARY_XTOL)
    converged, iterations, residual = _refinement(crossings, growth)
    return CollectiveBoundary(
        lag_frequency=nu, critical_collective=tuple(x for x, rising, _ in crossings if rising),
        unstable_bands=_bands(grid, values, crossings), routh_hurwitz_collective=tuple(x for x, r, _ in rh if r),
        converged=converged, iterations=iterations, residual=residual,
    )


def unstable_lag_frequency_bands(blade: FlapLagBlade, collective: float, inflow: str = "uniform",
                                 lag_frequency_range: tuple[float, float] = (0.3, 8.0)) -> LagFrequencyBoundary:
    """The lag frequencies at which the blade is unstable, for one collective (notes §6.7.1).

    Scans ν_ζ over the range in steps of 0.005 per rev and refines each sign change of max Re s with ``brentq``
    (xtol 1e-10) (``docs/physics/aeroelastic-stability.md`` §4).

    Parameters
    ----------
    blade : FlapLagBlade
        The blade.
    collective : float
        θ [rad].
    inflow : str
        Key of :data:`INFLOW_MODELS` [-].
    lag_frequency_range : (float, float)
        The scanned ν_ζ interval [per rev].
    """
    theta = float(_collective(collective))
    low, high = (float(x) for x in lag_frequency_range)
    if not 0 < low < high or not np.isfinite(high):
        raise OutsideValidityError("the lag-frequency range must be 0 < low < high", parameter="lag_frequency_range")
    grid = np.linspace(low, high, int(np.ceil((high - low) / LAG_FREQUENCY_STEP)) + 1)

    def growth(nu):
        return _growth(flap_lag_matrices(blade, nu, theta, inflow))

    values = growth(grid)
    crossings = scan_crossings(growth, grid, values, xtol=BOUNDARY_XTOL)
    converged, iterations, residual = _refinement(crossings, growth)
    return LagFrequencyBoundary(collective=theta, unstable_bands=_bands(grid, values, crossings),
                                converged=converged, iterations=iterations, residual=residual)


def flap_lag_hover(blade: FlapLagBlade, lag_frequency, collective, inflow: str = "uniform",
                   find_boundary: bool = False, max_collective: float = 0.6,
                   lag_frequency_range: tuple[float, float] = (0.3, 8.0)) -> FlapLagResult:
    """Flap–lag equilibrium, modes and stability in hover; with ``find_boundary`` the boundaries too (notes §6.7).

    The eigen-solutions of the state matrix A = [[0, I], [−K_t, −C]], x = (β, ζ, β′, ζ′), by ``scipy.linalg.eig``
    (``docs/physics/aeroelastic-stability.md`` §4, Eqs. (L1)–(L4)).

    Parameters
    ----------
    blade : FlapLagBlade
        The blade.
    lag_frequency : float or array_like
        ν_ζ [per rev].
    collective : float or array_like
        θ [rad], broadcast with ν_ζ.
    inflow : str
        Key of :data:`INFLOW_MODELS` [-].
    find_boundary : bool
        Also return :func:`critical_collectives` per lag frequency and :func:`unstable_lag_frequency_bands` per
        collective.
    max_collective : float
        End of the collective scan [rad].
    lag_frequency_range : (float, float)
        The scanned ν_ζ interval [per rev].
    """
    nu, theta = np.broadcast_arrays(_lag_frequency(lag_frequency), _collective(collective))
    matrices = flap_lag_matrices(blade, nu, theta, inflow)
    pairs = [_flap_and_lag(modes(np.eye(2), c, k, DOFS))
             for c, k in zip(matrices.damping.reshape(-1, 2, 2), matrices.stiffness.reshape(-1, 2, 2), strict=True)]
    stable = (_growth(matrices) < NEUTRAL_BAND).reshape(theta.shape)
    boundaries, bands = (), ()
    if find_boundary:
        boundaries = tuple(critical_collectives(blade, x, inflow, max_collective) for x in np.ravel(lag_frequency))
        bands = tuple(unstable_lag_frequency_bands(blade, x, inflow, lag_frequency_range) for x in np.ravel(collective))
    return FlapLagResult(
        model=MODEL, conventions=CONVENTIONS, branch=BRANCH, inflow=inflow, lag_frequency=nu.copy(),
        collective=theta.copy(), inflow_ratio=matrices.inflow_ratio, beta_0=matrices.beta_0,
        zeta_0=matrices.zeta_0, flap_mode=tuple(p[0] for p in pairs), lag_mode=tuple(p[1] for p in pairs),
        stable=stable, collective_boundaries=boundaries, lag_frequency_boundaries=bands,
        warnings=tuple(_warnings(theta, matrices.beta_0, boundaries, bands, max_collective, lag_frequency_range)),
    )


def _growth(matrices: FlapLagMatrices) -> np.ndarray:
    """max Re s over the four roots at each point [per rev]."""
    state = state_matrix(np.eye(2), matrices.damping, matrices.stiffness)
    return np.max(np.linalg.eigvals(state).real, axis=-1)


def _flap_and_lag(solutions: list[EigenSolution]) -> tuple[EigenSolution, EigenSolution]:
    """The lag mode (largest lag share, Im s ≥ 0) and the flap mode (largest flap share of the rest)."""
    upper = [m for m in solutions if m.imag >= 0]
    lag = max(upper, key=lambda m: m.shares["lag"])
    flap = max((m for m in upper if m is not lag), key=lambda m: m.shares["flap"])
    return flap, lag


def _refinement(crossings, function) -> tuple[bool, int, float]:
    """All ``brentq`` runs converged, the most iterations, the largest |f| at a boundary."""
    if not crossings:
        return True, 0, 0.0
    residual = max(abs(float(function(x))) for x, _, _ in crossings)
    return (all(r.converged for _, _, r in crossings), max(r.iterations for _, _, r in crossings), residual)


def _bands(grid, values, crossings) -> tuple[tuple[float, float], ...]:
    """Unstable intervals from the scan: start at an onset (or the scan start), end at a recovery (or its end)."""
    edges = [float(grid[0])] if values[0] > 0 else []
    edges += [x for x, _, _ in crossings]
    if len(edges) % 2:
        edges.append(float(grid[-1]))
    return tuple(zip(edges[::2], edges[1::2], strict=True))


def _warnings(theta, beta_0, boundaries, bands, max_collective, lag_range) -> list[str]:
    warnings = []
    if np.any(theta > ATTACHED_FLOW_COLLECTIVE):
        warnings.append(f"collective above {ATTACHED_FLOW_COLLECTIVE} rad at some points: beyond attached flow "
                        "(no stall model), a numerical regression only")
    if np.any(np.abs(beta_0) > MODERATE_CONING):
        warnings.append(f"coning |β₀| above {MODERATE_CONING} rad at some points: outside the moderate-deflection "
                        "ordering (β₀² ≪ 1)")
    onsets = [x for b in boundaries for x in b.critical_collective]
    if any(x > ATTACHED_FLOW_COLLECTIVE for x in onsets):
        warnings.append(f"critical collectives above {ATTACHED_FLOW_COLLECTIVE} rad lie beyond attached flow: "
                        "numerical regressions only")
    if any(b.unstable_bands and b.unstable_bands[0][0] <= COLLECTIVE_STEP for b in boundaries):
        warnings.append("unstable at the start of the collective scan")
    if any(band[1] == max_collective for b in boundaries for band in b.unstable_bands):
        warnings.append(f"still unstable at the end of the collective scan (θ = {max_collective:g} rad)")
    if any(band[0] <= lag_range[0] or band[1] >= lag_range[1] for b in bands for band in b.unstable_bands):
        warnings.append("an unstable lag-frequency band reaches an end of the scanned range")
    for b in boundaries:
        if len(b.critical_collective) != len(b.routh_hurwitz_collective) or not np.allclose(
                b.critical_collective, b.routh_hurwitz_collective, rtol=0, atol=1e-8):
            warnings.append(f"eigenvalue scan and Routh–Hurwitz disagree at ν_ζ = {b.lag_frequency:g}")
    if any(not b.converged for b in (*boundaries, *bands)):
        warnings.append("a boundary refinement did not converge")
    return warnings


def _inflow(name: str) -> HoverInflow:
    if name not in INFLOW_MODELS:
        raise OutsideValidityError(f"unknown inflow {name!r}; choose one of {sorted(INFLOW_MODELS)}",
                                   parameter="inflow")
    return INFLOW_MODELS[name]


def _collective(collective) -> np.ndarray:
    theta = np.asarray(collective, dtype=float)
    require(np.isfinite(theta) & (theta >= 0) & (theta <= MAX_COLLECTIVE), OutsideValidityError,
            f"the collective must lie in [0, {MAX_COLLECTIVE:.4f}] rad (hover thrust, λ > 0)", parameter="collective")
    return theta


def _lag_frequency(lag_frequency) -> np.ndarray:
    nu = np.asarray(lag_frequency, dtype=float)
    require(np.isfinite(nu) & (nu > 0), OutsideValidityError, "the lag frequency must be positive",
            parameter="lag_frequency")
    return nu
