"""Pitch–flap flutter and divergence of a rotating blade in hover, notes §5.1–5.3.

The classical model (Miller & Ellis 1956; Johnson 1980 ch. 12; ``docs/physics/aeroelastic-stability.md`` §2): a
rigid blade with a central flap hinge and spring (ν_β), rigid in torsion about the feathering axis with a
control spring (ν_θ² = 1 + K_θ/(I_fΩ²), the 1 being the propeller moment), pitch–flap coupling θ = θ_con − K_Pβ
through the control spring, hover with uniform inflow (no inflow perturbation) and quasi-steady strip
aerodynamics (Theodorsen's loads with C(k) = 1, no apparent-mass acceleration terms). In ψ = Ωt, with
q = (β, θ):

    M q″ + C q′ + K q = 0                                            Eq. (P1)
    M = [[1, −I_x*], [−I_x*, I_f*]]
    C = [[γ/8, −γ(d̄/6 + p/12)], [−γx̄_A/6, γd̄(x̄_A/4 + p/8)]]
    K = [[ν_β², −(I_x* + γ/8)], [−I_x* + I_f*(ν_θ² − 1)K_P, I_f*ν_θ² + γx̄_A/6]]

with I_x* = 1.5x_I/R, I_f* = 3(k_f/R)² (uniform blade), c̄ = c/R, x̄_A = x_A/R, d̄ = x̄_A + c̄/2 (the
feathering axis to the 3/4 chord) and p = πc̄/a. Divergence is det K = 0 (Eq. (P2), closed form); flutter is
the highest ν_θ at which an oscillatory root crosses Re s = 0 (a sweep down from ν_θ = 30 refined by
``brentq``), cross-checked by Routh–Hurwitz on det(Ms² + Cs + K) = a₄s⁴ + … + a₀ (Eq. (P3)).

Limits (notes §5.3): rigid blade, no lag, hover, quasi-steady aerodynamics (no returning wake, no Loewy
function). The functions :func:`characteristic_quartic`, :func:`hurwitz_flutter_determinant` and
:func:`scan_crossings` serve the other stability modules as well (the state matrices, stacked for sweeps, are
:func:`rotor_engine.dynamics.eigen.state_matrix`).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import scipy.optimize

from ..errors import OutsideValidityError, require
from .eigen import NEUTRAL_BAND, EigenSolution, modes, state_matrix

MODEL = "pitch_flap_hover"
MODEL_DESCRIPTION = (
    "Rigid blade with a central flap hinge and spring and a rigid feathering motion on a control spring "
    "(Miller & Ellis 1956; Johnson 1980 ch. 12), hover, uniform inflow, quasi-steady strip aerodynamics "
    "(Theodorsen's loads with C(k) = 1, no apparent-mass acceleration terms); no lag, no returning wake."
)
CONVENTIONS = (
    "time ψ = Ωt, eigenvalues s per rev; β flap positive up, θ pitch positive nose-up; x_A and x_I positive aft "
    "of the feathering axis; θ = θ_con − K_P β (K_P = tan δ₃); Re s > 0 is unstable, damping ratio −Re s/|s| is "
    f"positive when stable, |Re s| < {NEUTRAL_BAND:g} counts as neutral"
)
BRANCH = (
    "flutter: the highest torsion frequency at which an oscillatory root (Im s ≠ 0) crosses Re s = 0, scanning "
    "down from ν_θ = 30; divergence: det K = 0 (a real root through s = 0)"
)
DOFS = ("flap", "pitch")

#: Top of the torsion-frequency scan [per rev] and its step [per rev].
SCAN_TOP = 30.0
SCAN_STEP = 0.01
#: |Im s| below this (relative to max(1, |s|)) counts as a real root [-].
REAL_ROOT_TOLERANCE = 1e-9
#: Largest |Re s| accepted at a refined boundary [per rev]; larger means a jump, not a crossing.
BOUNDARY_RESIDUAL = 1e-8
#: |Δ₃| below this fraction of the sum of its terms' magnitudes is roundoff, counted as 0 [-].
HURWITZ_ROUNDOFF = 1e-12


@dataclass(frozen=True)
class PitchRateAero:
    """How the pitch-rate (θ′) aerodynamics enter :func:`pitch_flap_matrices`.

    Attributes
    ----------
    circulatory : float
        Factor on the d̄θ′ term of the 3/4-chord angle of attack (lift and its moment) [-].
    apparent_lift : float
        Factor on the non-circulatory lift πρb²Uθ′ in the flap equation [-].
    apparent_moment : float
        Factor on that lift's moment about the feathering axis (the pitch damping) [-].
    description : str
        What the option keeps, and whether it is a model or a sensitivity case.
    """

    circulatory: float
    apparent_lift: float
    apparent_moment: float
    description: str


#: Options for the θ′ aerodynamics: name → :class:`PitchRateAero`. The API exposes the keys.
PITCH_RATE_AERO: dict[str, PitchRateAero] = {
    "theodorsen_qs": PitchRateAero(
        1.0, 1.0, 1.0,
        "Theodorsen's loads with C(k) = 1 (Bisplinghoff–Ashley–Halfman's quasi-steady limit): circulatory lift at "
        "the a.c. from the 3/4-chord angle of attack, and the pitch-rate lift πρb²Uθ′ at the 3/4 chord (default)",
    ),
    "moment_only": PitchRateAero(
        1.0, 0.0, 1.0,
        "sensitivity case: the pitch-damping moment of the pitch-rate lift without that lift in the flap "
        "equation, which is inconsistent with C(k) = 1",
    ),
    "none": PitchRateAero(0.0, 0.0, 0.0, "sensitivity case: no θ′ aerodynamics at all"),
}


@dataclass(frozen=True)
class PitchFlapBlade:
    """A rigid, uniform blade on flap and control springs (notes §5.1).

    Attributes
    ----------
    lock_number : float
        γ = ρacR⁴/I_b [-].
    flap_frequency : float
        Rotating flap frequency ν_β [per rev], at least 1.
    chord_ratio : float
        c̄ = c/R [-].
    radius_of_gyration : float
        k_f/c, the radius of gyration of the section about the feathering axis over the chord [-].
    lift_curve_slope : float
        a [1/rad].
    aerodynamic_center_offset : float
        x_A/c, aerodynamic centre aft of the feathering axis [-].
    center_of_gravity_offset : float
        x_I/c, centre of gravity aft of the feathering axis [-].
    pitch_flap_coupling : float
        K_P = tan δ₃ [-].
    """

    lock_number: float
    flap_frequency: float
    chord_ratio: float
    radius_of_gyration: float
    lift_curve_slope: float = 2.0 * np.pi
    aerodynamic_center_offset: float = 0.0
    center_of_gravity_offset: float = 0.0
    pitch_flap_coupling: float = 0.0

    def __post_init__(self) -> None:
        checks = (
            (self.lock_number > 0, "lock_number", "the Lock number must be positive"),
            (self.flap_frequency >= 1, "flap_frequency", "the rotating flap frequency must be at least 1 per rev"),
            (0 < self.chord_ratio < 1, "chord_ratio", "the chord ratio c/R must lie in (0, 1)"),
            (self.radius_of_gyration > 0, "radius_of_gyration", "the radius of gyration k_f/c must be positive"),
            (self.lift_curve_slope > 0, "lift_curve_slope", "the lift-curve slope must be positive"),
            (abs(self.aerodynamic_center_offset) < 1, "aerodynamic_center_offset", "|x_A/c| must be below 1"),
            (abs(self.center_of_gravity_offset) < 1, "center_of_gravity_offset", "|x_I/c| must be below 1"),
            (np.isfinite(self.pitch_flap_coupling), "pitch_flap_coupling", "K_P must be finite"),
            (self.radius_of_gyration >= abs(self.center_of_gravity_offset), "radius_of_gyration",
             "the radius of gyration about the feathering axis must be at least the c.g. offset (k_f ≥ |x_I|)"),
        )
        for ok, parameter, message in checks:
            if not ok:
                raise OutsideValidityError(message, parameter=parameter)
        if not 1.0 + self.pitch_flap_coupling * self._divergence_gain > 0:
            raise OutsideValidityError(
                "1 + K_P (I_x* + γ/8)/ν_β² must be positive (otherwise the blade diverges for every stiff control "
                "system): the pitch–flap coupling is too negative", parameter="pitch_flap_coupling",
            )

    @property
    def flap_pitch_inertia(self) -> float:
        """I_x* = ∫m x_I r dr / I_b = 1.5 x_I/R for a uniform blade [-]."""
        return 1.5 * self.center_of_gravity_offset * self.chord_ratio

    @property
    def pitch_inertia(self) -> float:
        """I_f* = I_f/I_b = 3 (k_f/R)² for a uniform blade [-]."""
        return 3.0 * (self.radius_of_gyration * self.chord_ratio) ** 2

    @property
    def _divergence_gain(self) -> float:
        """G = (I_x* + γ/8)/ν_β² of the divergence closed form [-]."""
        return (self.flap_pitch_inertia + self.lock_number / 8.0) / self.flap_frequency**2


@dataclass(frozen=True)
class PitchFlapResult:
    """Pitch–flap stability of a blade: boundaries and the eigen-solutions at the requested ν_θ.

    Attributes
    ----------
    model, conventions, branch : str
        The model's name, the sign conventions and how the boundaries are chosen.
    pitch_rate_aero : str
        Key of :data:`PITCH_RATE_AERO` used.
    divergence_torsion_frequency : float or None
        ν_θ,div [per rev]: the blade diverges below it; None when it cannot diverge for ν_θ ≥ 1.
    flutter_torsion_frequency : float or None
        ν_θ,F [per rev]: the blade flutters just below it; None when no oscillatory root crosses for
        1 ≤ ν_θ ≤ 30, or when the blade already flutters at ν_θ = 30 (then a warning says so).
    flutter_frequency : float or None
        ω_F = |Im s| of the neutral root at ν_θ,F [per rev].
    routh_hurwitz_torsion_frequency, routh_hurwitz_frequency : float or None
        The same boundary and frequency (ω² = a₁/a₃) from the Routh–Hurwitz determinant [per rev].
    boundary_modes : tuple of EigenSolution
        The four modes at ν_θ,F (empty without flutter).
    torsion_frequency : ndarray
        The requested ν_θ [per rev] (1-D).
    modes : tuple of tuple of EigenSolution
        The four modes at each requested ν_θ, least stable first.
    growth_rate : ndarray
        max Re s at each requested ν_θ [per rev].
    stable, divergent : ndarray of bool
        Every Re s in the neutral band or below; det K < 0 (a positive real root).
    converged, iterations, residual
        The ``brentq`` refinement of ν_θ,F: success, iterations and |Re s| of the neutral root [per rev].
    warnings : tuple of str
        Validity flags.
    """

    model: str
    conventions: str
    branch: str
    pitch_rate_aero: str
    divergence_torsion_frequency: float | None
    flutter_torsion_frequency: float | None
    flutter_frequency: float | None
    routh_hurwitz_torsion_frequency: float | None
    routh_hurwitz_frequency: float | None
    boundary_modes: tuple[EigenSolution, ...]
    torsion_frequency: np.ndarray
    modes: tuple[tuple[EigenSolution, ...], ...]
    growth_rate: np.ndarray
    stable: np.ndarray
    divergent: np.ndarray
    converged: bool
    iterations: int
    residual: float
    warnings: tuple[str, ...]


def characteristic_quartic(mass, damping, stiffness) -> np.ndarray:
    """Coefficients (a₄, a₃, a₂, a₁, a₀) of det(Ms² + Cs + K) for 2 × 2 matrices (notes §5.2.2).

    Parameters
    ----------
    mass, damping, stiffness : array_like
        M, C, K of M q″ + C q′ + K q = 0, shape (..., 2, 2), broadcast together [per rev units].

    Returns
    -------
    ndarray
        Shape (..., 5), highest power first (Eq. (P3) of ``docs/physics/aeroelastic-stability.md``).
    """
    m, c, k = np.broadcast_arrays(*(np.asarray(x, dtype=float) for x in (mass, damping, stiffness)))

    def cross(x, y):  # the s-power coefficient of det from one row of x and the other of y
        return x[..., 0, 0] * y[..., 1, 1] + y[..., 0, 0] * x[..., 1, 1] - x[..., 0, 1] * y[..., 1, 0] \
            - y[..., 0, 1] * x[..., 1, 0]

    det = lambda x: x[..., 0, 0] * x[..., 1, 1] - x[..., 0, 1] * x[..., 1, 0]  # noqa: E731
    return np.stack([det(m), cross(m, c), cross(m, k) + det(c), cross(c, k), det(k)], axis=-1)


def hurwitz_flutter_determinant(coefficients) -> np.ndarray:
    """Routh–Hurwitz flutter determinant Δ₃ = a₃a₂a₁ − a₄a₁² − a₃²a₀ of a quartic (notes §5.2.2).

    With every aᵢ > 0 the quartic's roots all have Re s < 0 iff Δ₃ > 0; Δ₃ = 0 is a pair s = ±iω with
    ω² = a₁/a₃ (Eq. (P3) of ``docs/physics/aeroelastic-stability.md`` §2).

    Parameters
    ----------
    coefficients : array_like
        (a₄, a₃, a₂, a₁, a₀) along the last axis [per rev units].
    """
    a4, a3, a2, a1, a0 = np.moveaxis(np.asarray(coefficients, dtype=float), -1, 0)
    return a3 * a2 * a1 - a4 * a1**2 - a3**2 * a0  # Eq. (P3)


def scan_crossings(function: Callable[[float], float], grid, values, xtol: float = 1e-12):
    """Every sign change of ``function`` between neighbours of ``grid``, refined by ``scipy.optimize.brentq``.

    The boundary search of notes §5.2.2 and §6.7.1 (``docs/physics/aeroelastic-stability.md`` §2, §4).

    Parameters
    ----------
    function : callable
        f(x), the quantity whose zeros are wanted (e.g. max Re s) [any unit].
    grid : array_like
        Scan points x, monotonic [unit of x].
    values : array_like
        f at the scan points (computed in one batch by the caller); NaN marks a point without a value.
    xtol : float
        Absolute tolerance of ``brentq`` on x [unit of x].

    Returns
    -------
    list of (float, bool, scipy.optimize.RootResults)
        In grid order: the root, whether f rises through zero along the grid (``values`` from ≤ 0 to > 0),
        and ``brentq``'s record (iterations, convergence).
    """
    grid, values = np.asarray(grid, dtype=float), np.asarray(values, dtype=float)
    positive = values > 0
    change = (positive[:-1] != positive[1:]) & np.isfinite(values[:-1]) & np.isfinite(values[1:])
    found = []
    for i in np.flatnonzero(change):
        if (function(grid[i]) > 0) == (function(grid[i + 1]) > 0):
            continue  # the batch and the point-by-point evaluations differ in sign: a function at roundoff level
        root, record = scipy.optimize.brentq(function, grid[i], grid[i + 1], xtol=xtol, full_output=True)
        found.append((float(root), bool(positive[i + 1]), record))
    return found


def pitch_flap_matrices(blade: PitchFlapBlade, torsion_frequency, pitch_rate_aero: str = "theodorsen_qs"):
    """M, C and K of the pitch–flap equations in hover (notes §5.1; ``docs/physics/aeroelastic-stability.md`` §2).

        M = [[1, −I_x*], [−I_x*, I_f*]]
        C = [[γ/8, −γ(d̄/6 + p/12)], [−γx̄_A/6, γd̄(x̄_A/4 + p/8)]]
        K = [[ν_β², −(I_x* + γ/8)], [−I_x* + I_f*(ν_θ² − 1)K_P, I_f*ν_θ² + γx̄_A/6]]

    Parameters
    ----------
    blade : PitchFlapBlade
        The blade.
    torsion_frequency : float or array_like
        ν_θ [per rev], at least 1.
    pitch_rate_aero : str
        Key of :data:`PITCH_RATE_AERO` [-].

    Returns
    -------
    (M, C, K)
        M and C of shape (2, 2), K of shape (*ν_θ.shape, 2, 2), for q = (β, θ).
    """
    aero = _pitch_rate_aero(pitch_rate_aero)
    nu = _torsion_frequency(torsion_frequency)
    gamma, ix, i_f, kp = blade.lock_number, blade.flap_pitch_inertia, blade.pitch_inertia, blade.pitch_flap_coupling
    x_a = blade.aerodynamic_center_offset * blade.chord_ratio
    d = x_a + blade.chord_ratio / 2.0  # the feathering axis to the 3/4 chord, over R
    p = np.pi * blade.chord_ratio / blade.lift_curve_slope  # apparent-mass lift over circulatory lift
    mass = np.array([[1.0, -ix], [-ix, i_f]])
    damping = np.array([  # Eq. (P1)
        [gamma / 8.0, -gamma * (aero.circulatory * d / 6.0 + aero.apparent_lift * p / 12.0)],
        [-gamma * x_a / 6.0, gamma * d * (aero.circulatory * x_a / 4.0 + aero.apparent_moment * p / 8.0)],
    ])
    stiffness = np.empty(nu.shape + (2, 2))
    stiffness[..., 0, 0] = blade.flap_frequency**2  # Eq. (P1)
    stiffness[..., 0, 1] = -(ix + gamma / 8.0)
    stiffness[..., 1, 0] = -ix + i_f * (nu**2 - 1.0) * kp
    stiffness[..., 1, 1] = i_f * nu**2 + gamma * x_a / 6.0
    return mass, damping, stiffness


def divergence_torsion_frequency(blade: PitchFlapBlade) -> float | None:
    """ν_θ,div, below which the blade diverges (det K = 0; notes §5.2.1; ``docs/physics/aeroelastic-stability.md`` §2).

        G = (I_x* + γ/8)/ν_β²,   ν_θ,div² = [(I_x* + I_f*K_P)G − γx̄_A/6] / [I_f*(1 + K_PG)]

    Parameters
    ----------
    blade : PitchFlapBlade
        The blade.

    Returns
    -------
    float or None
        ν_θ,div [per rev]; None when ν_θ,div² ≤ 1 (no divergence for admissible ν_θ ≥ 1).
    """
    g = blade._divergence_gain
    x_a = blade.aerodynamic_center_offset * blade.chord_ratio
    numerator = (blade.flap_pitch_inertia + blade.pitch_inertia * blade.pitch_flap_coupling) * g \
        - blade.lock_number * x_a / 6.0  # Eq. (P2)
    squared = numerator / (blade.pitch_inertia * (1.0 + blade.pitch_flap_coupling * g))
    return float(np.sqrt(squared)) if squared > 1.0 else None


def pitch_flap_stability(blade: PitchFlapBlade, torsion_frequency=None,
                         pitch_rate_aero: str = "theodorsen_qs") -> PitchFlapResult:
    """Divergence, flutter boundary and eigen-solutions of the pitch–flap blade in hover (notes §5.1–5.2).

    The flutter boundary ν_θ,F is the highest ν_θ at which an oscillatory root crosses Re s = 0: a sweep of
    ``scipy.linalg.eig``-type eigenvalues from ν_θ = 30 down to 1 in steps of 0.01, refined by ``brentq``;
    the Routh–Hurwitz determinant Δ₃ = a₃a₂a₁ − a₄a₁² − a₃²a₀ of det(Ms² + Cs + K) gives it a second time
    (Eqs. (P1)–(P3) of ``docs/physics/aeroelastic-stability.md`` §2).

    Parameters
    ----------
    blade : PitchFlapBlade
        The blade.
    torsion_frequency : float or array_like, optional
        ν_θ [per rev], at least 1, at which to return the eigen-solutions.
    pitch_rate_aero : str
        Key of :data:`PITCH_RATE_AERO` [-].
    """
    _pitch_rate_aero(pitch_rate_aero)
    requested = np.atleast_1d(_torsion_frequency([] if torsion_frequency is None else torsion_frequency)).ravel()
    grid = np.linspace(SCAN_TOP, 1.0, int(round((SCAN_TOP - 1.0) / SCAN_STEP)) + 1)
    flutter, record, unstable_at_top, jumps = _flutter_boundary(blade, pitch_rate_aero, grid)
    divergence = divergence_torsion_frequency(blade)
    boundary_modes = () if flutter is None else tuple(modes(*pitch_flap_matrices(blade, flutter, pitch_rate_aero),
                                                            DOFS))
    oscillatory = [m for m in boundary_modes if m.imag != 0]
    neutral = max(oscillatory, key=lambda m: m.real) if oscillatory else None
    residual = 0.0 if neutral is None else abs(neutral.real)
    rh_nu, rh_omega = _routh_hurwitz_boundary(blade, pitch_rate_aero, grid)

    point_modes = tuple(tuple(modes(*pitch_flap_matrices(blade, nu, pitch_rate_aero), DOFS)) for nu in requested)
    growth_rate = np.array([m[0].real for m in point_modes])
    stiffness = pitch_flap_matrices(blade, requested, pitch_rate_aero)[2]
    return PitchFlapResult(
        model=MODEL, conventions=CONVENTIONS, branch=BRANCH, pitch_rate_aero=pitch_rate_aero,
        divergence_torsion_frequency=divergence,
        flutter_torsion_frequency=flutter,
        flutter_frequency=None if neutral is None else abs(neutral.imag),
        routh_hurwitz_torsion_frequency=rh_nu, routh_hurwitz_frequency=rh_omega,
        boundary_modes=boundary_modes, torsion_frequency=requested, modes=point_modes,
        growth_rate=growth_rate, stable=growth_rate < NEUTRAL_BAND, divergent=np.linalg.det(stiffness) < 0,
        converged=record is None or bool(record.converged),
        iterations=0 if record is None else int(record.iterations), residual=residual,
        warnings=tuple(_warnings(pitch_rate_aero, unstable_at_top, jumps, divergence, flutter, rh_nu)),
    )


def _flutter_boundary(blade, pitch_rate_aero, grid):
    """The first ν_θ down the grid at which an oscillatory root crosses Re s = 0: (ν_θ,F or None, ``brentq``
    record or None, whether the top of the grid already flutters, the jumps skipped above ν_θ,F)."""

    def growth(nu) -> np.ndarray:  # max Re s over the oscillatory roots; −1 (not fluttering) where all are real
        s = np.linalg.eigvals(state_matrix(*pitch_flap_matrices(blade, nu, pitch_rate_aero)))
        oscillatory = np.abs(s.imag) > REAL_ROOT_TOLERANCE * np.maximum(1.0, np.abs(s))
        return np.where(oscillatory.any(axis=-1), np.max(np.where(oscillatory, s.real, -np.inf), axis=-1), -1.0)

    values = growth(grid)
    if values[0] > 0:
        return None, None, True, ()
    jumps = []
    for nu, _, record in scan_crossings(lambda nu: float(growth(nu)), grid, values):
        if abs(float(growth(nu))) < BOUNDARY_RESIDUAL:
            return nu, record, False, tuple(jumps)
        jumps.append(nu)  # a real pair turning complex with Re s > 0: a jump of the growth rate, not a crossing
    return None, None, False, tuple(jumps)


def _routh_hurwitz_boundary(blade, pitch_rate_aero, grid) -> tuple[float | None, float | None]:
    """The highest ν_θ at which Δ₃ changes sign with every quartic coefficient positive, and ω there (the top of
    the grid must satisfy Routh–Hurwitz)."""

    def determinant(nu):  # Δ₃ within roundoff of its terms is 0 (a neutral mode at every ν_θ, e.g. no θ′ damping)
        a = characteristic_quartic(*pitch_flap_matrices(blade, nu, pitch_rate_aero))
        a4, a3, a2, a1, a0 = np.moveaxis(a, -1, 0)
        delta = hurwitz_flutter_determinant(a)
        terms = np.abs(a3 * a2 * a1) + np.abs(a4) * a1**2 + a3**2 * np.abs(a0)
        delta = np.where(np.abs(delta) > HURWITZ_ROUNDOFF * terms, delta, 0.0)
        return np.where(np.all(a > 0, axis=-1), -delta, np.nan)

    values = determinant(grid)
    crossings = scan_crossings(lambda nu: float(determinant(nu)), grid, values)
    if not crossings or not values[0] < 0:  # no crossing, or no stable top to cross from
        return None, None
    nu = crossings[0][0]
    a = characteristic_quartic(*pitch_flap_matrices(blade, nu, pitch_rate_aero))
    return nu, float(np.sqrt(a[3] / a[1]))  # ω² = a₁/a₃ at Δ₃ = 0


def _warnings(pitch_rate_aero, unstable_at_top, jumps, divergence, flutter, rh_nu) -> list[str]:
    warnings = []
    if pitch_rate_aero != "theodorsen_qs":
        warnings.append(f"pitch_rate_aero = {pitch_rate_aero!r} is a {PITCH_RATE_AERO[pitch_rate_aero].description}")
    if unstable_at_top:
        warnings.append(f"the blade flutters at the top of the scan (ν_θ = {SCAN_TOP:g}): the boundary lies higher "
                        "and is not reported")
    if jumps:
        warnings.append(f"an oscillatory root appears already unstable at ν_θ = {jumps[0]:.6g} (a real pair turning "
                        "complex): a jump of the growth rate, not a flutter crossing")
    if divergence is not None and not unstable_at_top and (flutter is None or divergence > flutter):
        warnings.append(f"the blade diverges (below ν_θ = {divergence:.6g}) before it can flutter")
    if (flutter is None) != (rh_nu is None) or (flutter is not None and abs(flutter - rh_nu) > 1e-8):
        warnings.append("the eigenvalue sweep and the Routh–Hurwitz determinant disagree on the flutter boundary")
    return warnings


def _pitch_rate_aero(name: str) -> PitchRateAero:
    if name not in PITCH_RATE_AERO:
        raise OutsideValidityError(f"unknown pitch_rate_aero {name!r}; choose one of {sorted(PITCH_RATE_AERO)}",
                                   parameter="pitch_rate_aero")
    return PITCH_RATE_AERO[name]


def _torsion_frequency(torsion_frequency) -> np.ndarray:
    nu = np.asarray(torsion_frequency, dtype=float)
    require(np.isfinite(nu) & (nu >= 1.0), OutsideValidityError,
            "the torsion frequency ν_θ must be at least 1 per rev (a negative control stiffness otherwise)",
            parameter="torsion_frequency")
    return nu
