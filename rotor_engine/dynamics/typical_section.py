"""Typical-section flutter and divergence, the fixed-wing form of "classical" flutter (notes ch. 5).

A two-degree-of-freedom airfoil (``docs/physics/aeroelastic-stability.md`` §3): plunge ξ = h/b (positive down)
and pitch α (nose-up) about an elastic axis a·b aft of mid-chord, with the c.g. x_α·b aft of the elastic axis,
μ = m/(πρb²), r_α² = I_α/(mb²), σ_h = ω_h/ω_α. Time is ω_αt and the reduced speed V = U/(bω_α). With
Theodorsen's lift and moment [Theodorsen 1935; Bisplinghoff–Ashley–Halfman], Cₖ = C(k) at k = ωb/U:

    M q″ + C q′ + K q = 0,  q = (ξ, α)                                              Eq. (T1)
    M = [[1 + 1/μ, x_α − a/μ], [x_α − a/μ, r_α² + (1/8 + a²)/μ]]
    C = (V/μ)[[2Cₖ, 1 + 2Cₖ(1/2 − a)], [−2Cₖ(1/2 + a), (1/2 − a)(1 − 2Cₖ(1/2 + a))]]
    K = [[σ_h², 2CₖV²/μ], [0, r_α² − 2Cₖ(1/2 + a)V²/μ]]

Models (:data:`AERODYNAMICS`): ``steady`` keeps only the V² terms of K with Cₖ = 1 (M structural, C = 0);
``quasi_steady`` is Cₖ = 1 with apparent mass; ``theodorsen`` is C(k) = H₁⁽²⁾/(H₁⁽²⁾ + iH₀⁽²⁾) by the p-k
method. Divergence, V_D = √(μr_α²/(1 + 2a)) (Eq. (T2)), is the same for all three.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.optimize
import scipy.special

from ..atmosphere import isa
from ..errors import OutsideValidityError
from .eigen import NEUTRAL_BAND, EigenSolution, eigen_solution, state_matrix
from .pitch_flap import REAL_ROOT_TOLERANCE, scan_crossings

MODEL = "typical_section"
CONVENTIONS = (
    "time ω_α t, eigenvalues s in units of ω_α; plunge ξ = h/b positive down, pitch α positive nose-up about the "
    "elastic axis a·b aft of mid-chord; c.g. x_α·b aft of the elastic axis; reduced speed V = U/(bω_α), reduced "
    f"frequency k = ωb/U; Re s > 0 is unstable, damping ratio −Re s/|s| positive when stable, |Re s| < "
    f"{NEUTRAL_BAND:g} neutral"
)
DOFS = ("plunge", "pitch")

#: Reduced frequency above which Cₖ = 1 is flagged as a poor approximation (quasi-steady limit, Leishman) [-].
QUASI_STEADY_REDUCED_FREQUENCY = 0.05
#: Flight Mach number above which the incompressible theory is flagged [-].
INCOMPRESSIBLE_MACH = 0.3
#: p-k convergence: |Δk| below this ends the iteration [-]; at most this many secant iterations.
PK_TOLERANCE = 1e-12
PK_MAX_ITERATIONS = 100
#: Theodorsen's function is 1 at and below this reduced frequency (C(k) − 1 = O(k ln k) is < 1e-10 there) [-].
SMALL_REDUCED_FREQUENCY = 1e-12


@dataclass(frozen=True)
class TypicalSectionAero:
    """One aerodynamic model of the typical section.

    Attributes
    ----------
    apparent_mass : bool
        Whether the 1/μ terms of M and the damping matrix C are kept.
    unsteady : bool
        Whether Cₖ is Theodorsen's C(k) (p-k method) rather than 1 (p method).
    method : str
        The eigenvalue method.
    description : str
        What the model keeps and where it holds.
    """

    apparent_mass: bool
    unsteady: bool
    method: str
    description: str


#: Aerodynamic models: name → :class:`TypicalSectionAero`. The API exposes the keys.
AERODYNAMICS: dict[str, TypicalSectionAero] = {
    "steady": TypicalSectionAero(
        False, False, "p (undamped: flutter where the roots s² of det(Ms² + K) = 0 merge)",
        "steady aerodynamics: the V² stiffness terms only (Cₖ = 1), structural mass, no aerodynamic damping",
    ),
    "quasi_steady": TypicalSectionAero(
        True, False, "p",
        "quasi-steady aerodynamics Cₖ = 1 with apparent mass; poor where the reduced frequency is not small",
    ),
    "theodorsen": TypicalSectionAero(
        True, True, "p-k (k ← Im s/V until |Δk| < 1e-12; exact at the flutter point)",
        "Theodorsen's incompressible unsteady aerodynamics, C(k) from Hankel functions (default)",
    ),
}


@dataclass(frozen=True)
class TypicalSection:
    """The typical section's structure, non-dimensional (notes ch. 5).

    Attributes
    ----------
    elastic_axis : float
        a, the elastic axis aft of mid-chord in semichords [-].
    static_unbalance : float
        x_α, the c.g. aft of the elastic axis in semichords [-].
    mass_ratio : float
        μ = m/(πρb²) [-].
    radius_of_gyration_squared : float
        r_α² = I_α/(mb²) [-].
    frequency_ratio : float
        σ_h = ω_h/ω_α [-].
    """

    elastic_axis: float
    static_unbalance: float
    mass_ratio: float
    radius_of_gyration_squared: float
    frequency_ratio: float

    def __post_init__(self) -> None:
        checks = (
            (-1 < self.elastic_axis < 1, "elastic_axis", "the elastic axis must lie on the chord (|a| < 1)"),
            (abs(self.static_unbalance) < 1, "static_unbalance", "the c.g. must lie on the chord (|x_α| < 1)"),
            (self.mass_ratio > 0, "mass_ratio", "the mass ratio μ must be positive"),
            (self.radius_of_gyration_squared > self.static_unbalance**2, "radius_of_gyration_squared",
             "r_α² must exceed x_α² (the pitch inertia about the c.g. is positive)"),
            (self.frequency_ratio > 0, "frequency_ratio", "the frequency ratio ω_h/ω_α must be positive"),
        )
        for ok, parameter, message in checks:
            if not ok:
                raise OutsideValidityError(message, parameter=parameter)


@dataclass(frozen=True)
class TypicalSectionSweep:
    """V–g and V–ω data: each tracked mode (columns) at each reduced speed (rows).

    Attributes
    ----------
    reduced_speed : ndarray
        V = U/(bω_α) [-], shape (n,).
    mode_labels : tuple of str
        The degree of freedom each tracked mode starts as at V → 0 ("plunge", "pitch").
    growth_rate : ndarray
        Re s [per ω_α-time unit], shape (n, 2); positive is unstable.
    frequency_ratio : ndarray
        ω/ω_α = |Im s| [-].
    damping_ratio : ndarray
        −Re s/|s| [-] (NaN at s = 0).
    reduced_frequency : ndarray
        k = |Im s|/V [-].
    converged, iterations, residual : ndarray
        The p-k iteration per point and mode: success, iterations, the last |Δk| [-].
    """

    reduced_speed: np.ndarray
    mode_labels: tuple[str, ...]
    growth_rate: np.ndarray
    frequency_ratio: np.ndarray
    damping_ratio: np.ndarray
    reduced_frequency: np.ndarray
    converged: np.ndarray
    iterations: np.ndarray
    residual: np.ndarray


@dataclass(frozen=True)
class TypicalSectionResult:
    """Flutter and divergence of the typical section.

    Attributes
    ----------
    model, conventions, branch, aerodynamics, method : str
        Names of the model, its conventions, the root followed, the aerodynamic model and its method.
    reduced_flutter_speed : float or None
        V_F = U_F/(bω_α) [-]; None without flutter up to the top of the sweep.
    flutter_frequency_ratio : float or None
        ω_F/ω_α [-].
    reduced_frequency : float or None
        k_F = ω_F b/U_F [-].
    flutter_mode : str or None
        Label (from :attr:`TypicalSectionSweep.mode_labels`) of the tracked mode that goes unstable; None
        without flutter and for ``steady``, where the two modes merge.
    reduced_divergence_speed : float or None
        V_D [-]; None when 1 + 2a ≤ 0 (elastic axis at or ahead of the quarter chord).
    flutter_speed, divergence_speed : float or None
        U_F and U_D [m/s], given the semichord and pitch frequency.
    flutter_modes : tuple of EigenSolution
        The tracked modes at V_F (frequency in Hz given the pitch frequency).
    sweep : TypicalSectionSweep
        The V–g / V–ω data.
    converged, iterations, residual
        The ``brentq`` refinement of V_F and the p-k iterations: success, ``brentq`` iterations,
        |Re s| of the flutter root.
    warnings : tuple of str
        Validity flags.
    """

    model: str
    conventions: str
    branch: str
    aerodynamics: str
    method: str
    reduced_flutter_speed: float | None
    flutter_frequency_ratio: float | None
    reduced_frequency: float | None
    flutter_mode: str | None
    reduced_divergence_speed: float | None
    flutter_speed: float | None
    divergence_speed: float | None
    flutter_modes: tuple[EigenSolution, ...]
    sweep: TypicalSectionSweep
    converged: bool
    iterations: int
    residual: float
    warnings: tuple[str, ...]


def theodorsen_function(reduced_frequency) -> np.ndarray:
    """Theodorsen's function C(k) = H₁⁽²⁾(k)/(H₁⁽²⁾(k) + iH₀⁽²⁾(k)) (notes ch. 5; Theodorsen 1935).

    Evaluated with ``scipy.special.hankel2``; C → 1 as k → 0 (Eq. (T3) of ``docs/physics/aeroelastic-stability.md``).

    Parameters
    ----------
    reduced_frequency : float or array_like
        k = ωb/U [-], non-negative.
    """
    k = np.asarray(reduced_frequency, dtype=float)
    if not np.all(np.isfinite(k) & (k >= 0)):
        raise OutsideValidityError("the reduced frequency must be finite and non-negative",
                                   parameter="reduced_frequency")
    return _theodorsen(k)


def _theodorsen(k):
    """C(k) for k ≥ 0 without input checks (the p-k inner loop)."""
    safe = np.where(k > SMALL_REDUCED_FREQUENCY, k, 1.0)
    h1, h0 = scipy.special.hankel2(1, safe), scipy.special.hankel2(0, safe)
    return np.where(k > SMALL_REDUCED_FREQUENCY, h1 / (h1 + 1j * h0), 1.0 + 0j)  # Eq. (T3)


def typical_section_matrices(section: TypicalSection, reduced_speed, theodorsen_value=1.0,
                             aerodynamics: str = "theodorsen"):
    """M, C and K of the typical section (notes ch. 5; ``docs/physics/aeroelastic-stability.md`` §3, Eq. (T1)).

    Parameters
    ----------
    section : TypicalSection
        The structure.
    reduced_speed : float or array_like
        V = U/(bω_α) [-].
    theodorsen_value : complex or array_like
        Cₖ [-], broadcast with V (1 for quasi-steady; ignored by ``steady``, which uses 1).
    aerodynamics : str
        Key of :data:`AERODYNAMICS` [-].

    Returns
    -------
    (M, C, K)
        Each of shape (*broadcast(V, Cₖ).shape, 2, 2), complex when Cₖ is.
    """
    record = _aerodynamics(aerodynamics)
    a, x_a, mu = section.elastic_axis, section.static_unbalance, section.mass_ratio
    r2, sigma = section.radius_of_gyration_squared, section.frequency_ratio
    v, ck = np.broadcast_arrays(np.asarray(reduced_speed, dtype=float),
                                np.asarray(1.0 if not record.apparent_mass else theodorsen_value))
    dtype = np.result_type(ck, float)
    shape = v.shape + (2, 2)
    apparent = 1.0 / mu if record.apparent_mass else 0.0
    mass = np.broadcast_to(np.array([[1 + apparent, x_a - a * apparent],  # Eq. (T1)
                                     [x_a - a * apparent, r2 + (1 / 8 + a * a) * apparent]]), shape).astype(dtype)
    damping = np.zeros(shape, dtype=dtype)
    if record.apparent_mass:
        scale = v / mu
        damping[..., 0, 0] = scale * 2 * ck  # Eq. (T1)
        damping[..., 0, 1] = scale * (1 + 2 * ck * (0.5 - a))
        damping[..., 1, 0] = -scale * 2 * ck * (0.5 + a)
        damping[..., 1, 1] = scale * (0.5 - a) * (1 - 2 * ck * (0.5 + a))
    stiffness = np.zeros(shape, dtype=dtype)
    stiffness[..., 0, 0] = sigma**2  # Eq. (T1)
    stiffness[..., 0, 1] = 2 * ck * v**2 / mu
    stiffness[..., 1, 1] = r2 - 2 * ck * (0.5 + a) * v**2 / mu
    return mass, damping, stiffness


def divergence_reduced_speed(section: TypicalSection) -> float | None:
    """V_D = √(μr_α²/(1 + 2a)), where the pitch stiffness vanishes (notes ch. 5; Eq. (T2) of
    ``docs/physics/aeroelastic-stability.md`` §3).

    Parameters
    ----------
    section : TypicalSection
        The structure.

    Returns
    -------
    float or None
        V_D [-]; None when 1 + 2a ≤ 0 (no divergence).
    """
    lever = 1.0 + 2.0 * section.elastic_axis
    if lever <= 0:
        return None
    return float(np.sqrt(section.mass_ratio * section.radius_of_gyration_squared / lever))  # Eq. (T2)


def typical_section_flutter(section: TypicalSection, aerodynamics: str = "theodorsen", semichord: float | None = None,
                            pitch_frequency: float | None = None, max_reduced_speed: float = 10.0,
                            speed_step: float = 0.05, speed_of_sound: float | None = None) -> TypicalSectionResult:
    """Flutter speed, frequency and reduced frequency, divergence speed and the V–g sweep (notes ch. 5).

    Every mode's positive-frequency root is continued from V → 0 over V = ΔV, 2ΔV, …, V_max; for
    ``theodorsen`` each point iterates k ← Im s/V with Cₖ = C(k) (p-k). The flutter point is the lowest V at
    which an oscillatory tracked root crosses Re s = 0, refined by ``brentq``; for ``steady`` (C = 0) it is
    the lowest V where the discriminant of det(Ms² + K) = 0 in s² vanishes, and ω_F² is the merged root
    (``docs/physics/aeroelastic-stability.md`` §3).

    Parameters
    ----------
    section : TypicalSection
        The structure.
    aerodynamics : str
        Key of :data:`AERODYNAMICS` [-].
    semichord : float, optional
        b [m]; with ``pitch_frequency`` the speeds are also given in m/s.
    pitch_frequency : float, optional
        ω_α [rad/s].
    max_reduced_speed : float
        Top of the sweep V_max [-].
    speed_step : float
        ΔV of the sweep [-].
    speed_of_sound : float, optional
        [m/s] for the compressibility flag; sea-level ISA by default.
    """
    record = _aerodynamics(aerodynamics)
    omega = _dimensional(semichord, pitch_frequency)
    if not (0 < speed_step <= max_reduced_speed and np.isfinite(max_reduced_speed)):
        raise OutsideValidityError("need 0 < speed_step <= max_reduced_speed", parameter="speed_step")
    speeds = speed_step * np.arange(1, int(np.floor(max_reduced_speed / speed_step + 1e-9)) + 1)
    labels, roots, sweep = _sweep(section, aerodynamics, speeds)

    flutter = _steady_flutter(section, speeds) if aerodynamics == "steady" else \
        _tracked_flutter(section, aerodynamics, speeds, roots, sweep.growth_rate)
    v_d = divergence_reduced_speed(section)
    scale = None if omega is None else semichord * pitch_frequency
    v_f, s_f, j, record_f, flutter_modes = flutter if flutter else (None, None, None, None, ())
    residual = 0.0 if s_f is None else abs(s_f.real)
    result_modes = tuple(eigen_solution(s, vector, DOFS, omega) for s, vector in flutter_modes)
    flutter_speed = None if v_f is None or scale is None else v_f * scale
    return TypicalSectionResult(
        model=MODEL, conventions=CONVENTIONS, branch=_branch(aerodynamics), aerodynamics=aerodynamics,
        method=record.method, reduced_flutter_speed=v_f,
        flutter_frequency_ratio=None if s_f is None else abs(s_f.imag),
        reduced_frequency=None if s_f is None else abs(s_f.imag) / v_f,
        flutter_mode=None if j is None else labels[j], reduced_divergence_speed=v_d,
        flutter_speed=flutter_speed, divergence_speed=None if v_d is None or scale is None else v_d * scale,
        flutter_modes=result_modes, sweep=sweep,
        converged=bool(np.all(sweep.converged)) and (record_f is None or bool(record_f.converged)),
        iterations=0 if record_f is None else int(record_f.iterations), residual=residual,
        warnings=tuple(_warnings(aerodynamics, v_f, s_f, v_d, max_reduced_speed, sweep, flutter_speed,
                                 speed_of_sound)),
    )


def _sweep(section, aerodynamics, speeds):
    """Continue each mode's root from V → 0 over ``speeds``; the roots (n, 2) and the sweep record."""
    mass, damping, stiffness = typical_section_matrices(section, 0.0, 1.0, aerodynamics)
    values, vectors = np.linalg.eig(state_matrix(mass, damping, stiffness))
    start = np.flatnonzero(values.imag > 0)
    start = start[np.argsort(values.imag[start])]
    labels = _labels([eigen_solution(complex(values[i]), vectors[:2, i], DOFS).label for i in start])
    previous = values[start]
    roots = np.empty((len(speeds), len(start)), dtype=complex)
    iterations = np.zeros(roots.shape, dtype=int)
    residual = np.zeros(roots.shape)
    unsteady = AERODYNAMICS[aerodynamics].unsteady
    for n, v in enumerate(speeds):
        if unsteady:  # each mode has its own k, hence its own eigenproblem
            for j, guess in enumerate(previous):
                roots[n, j], _, iterations[n, j], residual[n, j] = _pk_root(section, aerodynamics, v, guess)
        else:  # one eigenproblem: give each mode a distinct root, the nearest overall (merged roots split apart)
            values = np.linalg.eigvals(state_matrix(*typical_section_matrices(section, v, 1.0, aerodynamics)))
            roots[n] = values[scipy.optimize.linear_sum_assignment(np.abs(previous[:, None] - values[None, :]))[1]]
            iterations[n] = 1
        previous = roots[n]
    frequency, modulus = np.abs(roots.imag), np.abs(roots)
    damping_ratio = np.divide(-roots.real, modulus, out=np.full(modulus.shape, np.nan), where=modulus > 0)
    sweep = TypicalSectionSweep(
        reduced_speed=speeds, mode_labels=labels, growth_rate=roots.real, frequency_ratio=frequency,
        damping_ratio=damping_ratio, reduced_frequency=frequency / speeds[:, None],
        converged=residual < PK_TOLERANCE, iterations=iterations, residual=residual,
    )
    return labels, roots, sweep


def _pk_root(section, aerodynamics, speed, guess):
    """The root nearest ``guess`` at reduced speed V: (s, eigenvector, iterations, |Δk|).

    With Cₖ = C(k) (p-k) the consistency k = |Im s|/V is solved by the secant method from the guess's k and
    one fixed-point step k ← |Im s|/V; each evaluation takes the root nearest the previous one. The state
    matrix is affine in Cₖ (M does not depend on it), so it is built once at Cₖ = 0 and 1.
    """
    unsteady = AERODYNAMICS[aerodynamics].unsteady
    base, unit = (state_matrix(*typical_section_matrices(section, speed, ck, aerodynamics))
                  for ck in (0.0, 1.0))
    latest = [complex(guess), None]

    def mismatch(k):  # |Im s|/V − k for the root nearest the latest one at Cₖ = C(|k|); updates it
        ck = _theodorsen(abs(k)) if unsteady else 1.0
        values, vectors = np.linalg.eig(base + ck * (unit - base))
        i = int(np.argmin(np.abs(values - latest[0])))
        latest[:] = complex(values[i]), vectors[:2, i]
        return abs(latest[0].imag) / speed - k

    k0 = abs(guess.imag) / speed
    step = mismatch(k0)
    if not unsteady:
        return latest[0], latest[1], 1, 0.0
    if abs(step) < PK_TOLERANCE:
        return latest[0], latest[1], 1, abs(step)
    solution = scipy.optimize.root_scalar(mismatch, x0=k0, x1=k0 + step, method="secant", xtol=PK_TOLERANCE,
                                          rtol=0.0, maxiter=PK_MAX_ITERATIONS)
    change = abs(mismatch(solution.root))
    return latest[0], latest[1], solution.iterations + 1, change


def _tracked_flutter(section, aerodynamics, speeds, roots, growth):
    """Lowest V where a tracked oscillatory root crosses Re s = 0, refined by ``brentq`` from the sweep."""
    best = None
    for j in range(roots.shape[1]):
        def real_part(v, j=j):
            n = max(int(np.searchsorted(speeds, v)) - 1, 0)
            return _pk_root(section, aerodynamics, v, roots[n, j])[0].real

        for v, rising, record in scan_crossings(real_part, speeds, growth[:, j]):
            n = max(int(np.searchsorted(speeds, v)) - 1, 0)
            s, vector, _, _ = _pk_root(section, aerodynamics, v, roots[n, j])
            if rising and abs(s.imag) > REAL_ROOT_TOLERANCE * max(1.0, abs(s)):  # not a divergence crossing
                if best is None or v < best[0]:
                    others = [_pk_root(section, aerodynamics, v, roots[n, i])[:2] for i in range(roots.shape[1])]
                    best = (v, s, j, record, tuple(others))
                break
    return best


def _steady_flutter(section, speeds):
    """Lowest V where the roots s² of det(Ms² + K) = 0 merge (C = 0): a zero of the discriminant."""

    def discriminant(v):
        b = np.linalg.solve(*typical_section_matrices(section, v, 1.0, "steady")[::2])  # M⁻¹K
        trace, det = np.trace(b, axis1=-2, axis2=-1), np.linalg.det(b)
        return -(trace**2 - 4.0 * det)  # positive where s² is complex (flutter)

    crossings = [c for c in scan_crossings(discriminant, speeds, discriminant(speeds)) if c[1]]
    if not crossings:
        return None
    v, _, record = crossings[0]
    mass, damping, stiffness = typical_section_matrices(section, v, 1.0, "steady")
    b = np.linalg.solve(mass, stiffness)
    s = 1j * np.sqrt(np.trace(b) / 2.0)  # the merged root s² = −tr(M⁻¹K)/2
    vector = np.linalg.svd(mass * s * s + stiffness)[2][-1].conj()  # null vector of Ms² + K
    return v, complex(s), None, record, ((complex(s), vector),)


def _branch(aerodynamics) -> str:
    if aerodynamics == "steady":
        return ("flutter: the lowest V at which the two roots s² of det(Ms² + K) = 0 merge (the discriminant "
                "vanishes); the merged frequency is reported")
    return ("each mode's positive-frequency root continued from V → 0"
            + (" with k = Im s/V iterated at each V" if AERODYNAMICS[aerodynamics].unsteady else "")
            + "; flutter: the lowest V at which a tracked oscillatory root crosses Re s = 0 (divergence crossings, "
              "through s = 0, are skipped)")


def _warnings(aerodynamics, v_f, s_f, v_d, max_speed, sweep, flutter_speed, speed_of_sound) -> list[str]:
    warnings = []
    if v_f is None:
        warnings.append(f"no flutter up to the top of the sweep (V = {max_speed:g})")
    elif not AERODYNAMICS[aerodynamics].unsteady and abs(s_f.imag) / v_f > QUASI_STEADY_REDUCED_FREQUENCY:
        warnings.append(f"reduced frequency k = {abs(s_f.imag) / v_f:.3g} at the flutter point: Cₖ = 1 holds only "
                        f"for k ≲ {QUASI_STEADY_REDUCED_FREQUENCY:g}; use the theodorsen model")
    if v_d is not None and (v_f is None or v_d < v_f):
        warnings.append(f"divergence (V_D = {v_d:.6g}) comes before flutter")
    if not np.all(sweep.converged):
        warnings.append("the p-k iteration did not converge at some sweep points (see sweep.converged)")
    if flutter_speed is not None:
        mach = flutter_speed / (isa(0.0).speed_of_sound if speed_of_sound is None else speed_of_sound)
        if mach > INCOMPRESSIBLE_MACH:
            warnings.append(f"flutter at Mach {mach:.2f}: Theodorsen's incompressible theory holds only below "
                            f"Mach {INCOMPRESSIBLE_MACH:g}")
    return warnings


def _labels(labels: list[str]) -> tuple[str, ...]:
    """Mode labels, numbered where two modes start as the same degree of freedom."""
    if len(set(labels)) == len(labels):
        return tuple(labels)
    return tuple(f"{label} {i + 1}" for i, label in enumerate(labels))


def _dimensional(semichord, pitch_frequency) -> float | None:
    if (semichord is None) != (pitch_frequency is None):
        raise OutsideValidityError("give both the semichord and the pitch frequency, or neither",
                                   parameter="semichord" if semichord is None else "pitch_frequency")
    if semichord is None:
        return None
    for value, parameter in ((semichord, "semichord"), (pitch_frequency, "pitch_frequency")):
        if not (np.isfinite(value) and value > 0):
            raise OutsideValidityError(f"the {parameter.replace('_', ' ')} must be positive", parameter=parameter)
    return float(pitch_frequency)


def _aerodynamics(name: str) -> TypicalSectionAero:
    if name not in AERODYNAMICS:
        raise OutsideValidityError(f"unknown aerodynamics {name!r}; choose one of {sorted(AERODYNAMICS)}",
                                   parameter="aerodynamics")
    return AERODYNAMICS[name]
