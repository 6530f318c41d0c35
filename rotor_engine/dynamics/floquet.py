"""Floquet stability of rigid flapping in forward flight (notes §3.6.4; ``docs/physics/flap-dynamics.md`` §5).

The flap perturbation x = (β, β′) obeys x′ = A(ψ)x with A = [[0, 1], [−k(ψ), −c(ψ)]], periodic in ψ with period 2π:

    c(ψ) = (γ/2)∫ₑ¹(x − e)²|U_T|dx
    k(ψ) = ν_β² + (γ/2)μ cos ψ ∫ₑ¹(x − e)|U_T|dx + (γK_P/2)∫ₑ¹(x − e)|U_T|U_T dx,     U_T = x + μ sin ψ

(model ``reversed_flow``, the default; model ``closed_form`` drops the absolute values, i.e. ignores reversed
flow). The transition matrix Φ(2π) comes from ``solve_ivp`` (DOP853, rtol 1e-12, atol 1e-14); its eigenvalues are
the multipliers Λ, the characteristic exponents are s = ln Λ/(2π) per rev, and the system is stable iff
max|Λ| < 1. A sweep over μ is one stacked integration of all its 2 × 2 systems (one ``solve_ivp`` call per smooth
segment): each system's azimuth is mapped piecewise linearly onto a common time so that the kinks of |U_T| (where
the reversed-flow region reaches the hinge or the tip) fall on segment ends for every system at once, and the
integrator sees only smooth right-hand sides. Up to three systems are integrated one by one, which is faster.
Conventions as :mod:`rotor_engine.dynamics.flap`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from rotor_engine.dynamics.eigen import NEUTRAL_BAND
from rotor_engine.dynamics.flap import CONVENTIONS, FlapProperties
from rotor_engine.errors import ConvergenceError, OutsideValidityError, RotorEngineError, require

#: DOP853 tolerances of the transition-matrix integration.
RTOL, ATOL = 1e-12, 1e-14
#: Largest advance ratio accepted [-].
MAX_ADVANCE_RATIO = 5.0
#: Default upper end of the boundary scan [-].
DEFAULT_SCAN_LIMIT = 3.0
#: Largest μ step of the boundary scan and of the branch-continuation path [-].
SCAN_STEP = 0.01
#: Advance ratio above which the closed-form model's neglect of reversed flow is flagged [-].
CLOSED_FORM_LIMIT = 0.3
#: brentq tolerance on the critical advance ratio [-].
BOUNDARY_XTOL = 1e-10
#: Candidates closer than this to the prediction count as a tie in the branch continuation [per rev].
_BRANCH_TIE = 1e-9
#: Up to this many systems integrate one by one (faster than stacking them).
_SINGLE_SYSTEM_LIMIT = 3
#: The common segment ends of the stacked integration (the kinks of each system are mapped onto them) [rad].
_TAU_KNOTS = np.pi * np.array([0.0, 1.0, 1.25, 1.5, 1.75, 2.0])

#: Assumptions of the forward-flight flap model (always present on the answer).
FLOQUET_ASSUMPTIONS = (
    "rigid blade, flap degree of freedom only",
    "uniform inflow (the perturbation equation does not contain it)",
    "quasi-steady linear lift: no stall, compressibility or dynamic inflow",
)
#: How the exponents' imaginary parts are chosen.
BRANCH_RULE = (
    "exponents: principal branch s = ln(Lambda)/(2 pi), Im s in [-1/2, 1/2]; exponents_continued: Im s + n with the "
    "integer n chosen along a path from hover (Delta mu <= 0.01) so that the frequency stays continuous, starting at "
    "the hover frequency sqrt(nu^2 + gamma M_theta K_P - (gamma M_beta'/2)^2) and taking the candidate closest to "
    "the linear extrapolation of the last two path points; real positive multipliers lock the frequency at an "
    "integer, real negative ones at a half-integer; leaving a lock the branch keeps the direction in which it "
    "entered; each multiplier pair is ordered so that the continued exponent with Im >= 0 comes first (real pairs: "
    "larger modulus first)"
)


@dataclass(frozen=True)
class FloquetModel:
    """One forward-flight flap aerodynamic model (``docs/physics/flap-dynamics.md`` §5).

    Attributes
    ----------
    name : str
        Registry key.
    reversed_flow : bool
        Whether the loads use |U_T| (lift reverses where U_T < 0).
    description : str
        What the model is.
    valid_up_to : float or None
        μ [-] above which the model is a regression model only.
    """

    name: str
    reversed_flow: bool
    description: str
    valid_up_to: float | None


#: The models, keyed by the name the API exposes.
FLOQUET_MODELS = {
    "reversed_flow": FloquetModel(
        "reversed_flow", True, "lift (a/2)|U_T|(U_T theta - U_P): reversed flow where U_T < 0 (any mu)", None),
    "closed_form": FloquetModel(
        "closed_form", False, "lift (a/2)U_T(U_T theta - U_P) integrated through the reversed-flow region "
        "(notes 2.12.1 forms at e = 0); valid while reversed flow is negligible", CLOSED_FORM_LIMIT),
}
#: The default model.
DEFAULT_MODEL = "reversed_flow"


def floquet_model(name: str) -> FloquetModel:
    """The registered :class:`FloquetModel` called ``name``, one of :data:`FLOQUET_MODELS` (notes §3.6.4;
    ``docs/physics/flap-dynamics.md`` §5: ``reversed_flow`` uses (F12)–(F13) with |U_T|, ``closed_form`` drops it)."""
    try:
        return FLOQUET_MODELS[name]
    except (KeyError, TypeError):
        raise RotorEngineError(f"unknown forward-flight flap model {name!r}; use one of {sorted(FLOQUET_MODELS)}",
                               parameter="model") from None


def _hinge_integrals(b, length, reversed_flow: bool):
    """∫₀ᴸ u²|u + b|du, ∫₀ᴸ u|u + b|du and ∫₀ᴸ u(u + b)|u + b|du with u = x − e, b = e + μ sin ψ, L = 1 − e.

    Exact: with P the antiderivative of the signed integrand (P(0) = 0) and m = clip(−b, 0, L) the end of the
    reversed-flow part, each integral is P(L) − 2P(m); without reversed flow (the closed forms) it is P(L).
    """
    def antiderivatives(u):
        u2 = u * u
        return (u2 * (0.25 * u2 + b * u / 3.0),  # ∫u²(u + b)
                u2 * (u / 3.0 + 0.5 * b),  # ∫u(u + b)
                u2 * (0.25 * u2 + 2.0 * b * u / 3.0 + 0.5 * b * b))  # ∫u(u + b)²
    whole = antiderivatives(length)  # Eq. (F14)
    if not reversed_flow:
        return whole
    reversed_part = antiderivatives(np.minimum(np.maximum(-b, 0.0), length))  # clip(−b, 0, L); np.clip is slower
    return tuple(w - 2.0 * r for w, r in zip(whole, reversed_part, strict=True))


def periodic_coefficients(psi, advance_ratio, properties: FlapProperties, model: str = DEFAULT_MODEL):
    """The periodic damping c(ψ) and stiffness k(ψ) of the forward-flight flap equation β″ + cβ′ + kβ = 0
    (notes §3.6.4; ``docs/physics/flap-dynamics.md`` §5).

    c = (γ/2)∫ₑ¹(x − e)²|U_T|dx and k = ν_β² + (γ/2)μ cos ψ∫ₑ¹(x − e)|U_T|dx + (γK_P/2)∫ₑ¹(x − e)|U_T|U_T dx, with
    U_T = x + μ sin ψ, integrated exactly (|·| dropped for ``closed_form``: c = γ(1/8 + μ sin ψ/6) at e = 0).

    Parameters
    ----------
    psi : array_like
        Azimuth ψ [rad].
    advance_ratio : array_like
        μ [-]; broadcasts against ``psi``.
    properties : FlapProperties
        γ, ν_β, e, δ₃.
    model : str
        A key of :data:`FLOQUET_MODELS`.

    Returns
    -------
    tuple of ndarray
        (c [per rev], k [per rev²]).
    """
    blade = _Blade.of(properties, floquet_model(model).reversed_flow)
    return blade.coefficients(np.asarray(psi, dtype=float), np.asarray(advance_ratio, dtype=float))


@dataclass(frozen=True)
class _Blade:
    """The constants of the periodic coefficients, unpacked once per analysis (the integrator calls them often)."""

    hinge_offset: float
    half_lock: float
    stiffness: float
    pitch_flap_ratio: float
    reversed_flow: bool

    @classmethod
    def of(cls, properties: FlapProperties, reversed_flow: bool) -> _Blade:
        return cls(properties.hinge_offset, 0.5 * properties.lock_number, properties.flap_frequency**2,
                   properties.pitch_flap_ratio, reversed_flow)

    def coefficients(self, psi, mu):
        """(c, k) at azimuth ψ [rad] and advance ratio μ [-] (floats or broadcasting arrays)."""
        b = self.hinge_offset + mu * np.sin(psi)
        damping, stiffness, coupling = _hinge_integrals(b, 1.0 - self.hinge_offset, self.reversed_flow)
        c = self.half_lock * damping  # Eq. (F12)
        k = self.stiffness + self.half_lock * (mu * np.cos(psi) * stiffness
                                               + self.pitch_flap_ratio * coupling)  # Eq. (F13)
        return c, k


def _azimuth_knots(mu: np.ndarray, hinge_offset: float, reversed_flow: bool) -> np.ndarray:
    """Per system, the azimuths [rad] mapped onto :data:`_TAU_KNOTS`: the kinks of |U_T| where the reversed-flow
    region (U_T < 0 for x < −μ sin ψ) reaches the hinge, sin ψ = −e/μ, and the tip, sin ψ = −1/μ. A kink that does
    not occur is put at 3π/2, so that its segments shrink to nothing (the state is then constant over them)."""
    if not reversed_flow:
        return np.broadcast_to(_TAU_KNOTS, mu.shape + _TAU_KNOTS.shape)
    beyond_hinge, beyond_tip = mu > hinge_offset, mu > 1.0  # the divisions only where they are used (μ may be tiny)
    hinge = np.where(beyond_hinge, np.arcsin(hinge_offset / np.where(beyond_hinge, mu, 1.0)), 0.5 * np.pi)
    tip = np.where(beyond_tip, np.arcsin(1.0 / np.where(beyond_tip, mu, 1.0)), 0.5 * np.pi)
    zero, full = np.zeros_like(mu), np.full_like(mu, 2.0 * np.pi)
    return np.stack([zero, np.pi + hinge, np.pi + tip, 2.0 * np.pi - tip, 2.0 * np.pi - hinge, full], axis=-1)


@dataclass(frozen=True)
class _Transition:
    matrices: np.ndarray  # Φ(2π), shape (n, 2, 2)
    damping_integral: np.ndarray  # ∫₀^2π c dψ, shape (n,)
    steps: int
    success: bool


def _transition(mu: np.ndarray, properties: FlapProperties, reversed_flow: bool) -> _Transition:
    """Φ(2π) of every μ in the 1-D array ``mu``: one stacked DOP853 integration per smooth segment, or, for a few
    systems, one each (a single system runs on floats, which numpy evaluates several times faster than short
    arrays; same arithmetic)."""
    if 1 < mu.size <= _SINGLE_SYSTEM_LIMIT:
        parts = [_stacked_transition(mu[i:i + 1], properties, reversed_flow) for i in range(mu.size)]
        return _Transition(np.concatenate([p.matrices for p in parts]),
                           np.concatenate([p.damping_integral for p in parts]), sum(p.steps for p in parts),
                           all(p.success for p in parts))
    return _stacked_transition(mu, properties, reversed_flow)


def _stacked_transition(mu: np.ndarray, properties: FlapProperties, reversed_flow: bool) -> _Transition:
    """Φ(2π) of the stacked systems; the state is component-major, (Φ₀₀, Φ₀₁, Φ₁₀, Φ₁₁, ∫c) each of length n."""
    n = mu.size
    blade = _Blade.of(properties, reversed_flow)
    knots = _azimuth_knots(mu, properties.hinge_offset, reversed_flow)
    rates = np.diff(knots, axis=-1) / np.diff(_TAU_KNOTS)  # dψ/dτ per segment
    scalar = (lambda v: float(v[0])) if n == 1 else (lambda v: v)
    mu_ = scalar(mu)
    state = np.repeat([1.0, 0.0, 0.0, 1.0, 0.0], n)  # Φ = I, ∫c = 0
    steps, success = 0, True
    for j in range(_TAU_KNOTS.size - 1):
        if not np.any(rates[:, j] > 0):
            continue
        start, rate, origin = scalar(knots[:, j]), scalar(rates[:, j]), _TAU_KNOTS[j]

        def rhs(tau, y, start=start, rate=rate, origin=origin):
            phi = y if n == 1 else y.reshape(5, n)
            c, k = blade.coefficients(start + (tau - origin) * rate, mu_)
            c, k = c * rate, k * rate  # d/dτ = (dψ/dτ) d/dψ
            return np.array([rate * phi[2], rate * phi[3],  # (Φ₀·)′ = Φ₁·
                             -k * phi[0] - c * phi[2], -k * phi[1] - c * phi[3],  # (Φ₁·)′ = −kΦ₀· − cΦ₁·
                             c]).ravel()  # Liouville, Eq. (F15): (ln det Φ)′ = −c

        solution = solve_ivp(rhs, (origin, _TAU_KNOTS[j + 1]), state, method="DOP853", rtol=RTOL, atol=ATOL)
        success &= bool(solution.success)
        steps += solution.t.size - 1
        state = solution.y[:, -1]
    state = state.reshape(5, n)
    return _Transition(state[:4].T.reshape(n, 2, 2), state[4], steps, success)


def _multipliers(matrices: np.ndarray, product=None):
    """Multipliers of the 2 × 2 matrices from their trace and determinant: (larger, smaller) for real pairs,
    (Im > 0, Im < 0) for complex ones; plus the principal frequency ω_p = arg(Λ₊)/(2π) ∈ [0, 1/2], a flag for
    real pairs and the matrices' determinants. ``product``, if given, is det Φ by Liouville's formula (F15): the
    entries' determinant cancels to roundoff where the damping makes it far smaller than their products."""
    trace = matrices[:, 0, 0] + matrices[:, 1, 1]
    det = matrices[:, 0, 0] * matrices[:, 1, 1] - matrices[:, 0, 1] * matrices[:, 1, 0]
    product = det if product is None else product
    discriminant = 0.25 * trace**2 - product
    real = discriminant >= 0
    root = np.sqrt(np.abs(discriminant))
    first = np.where(real, 0.5 * trace + np.copysign(root, trace), 0.5 * trace + 1j * root)
    safe = np.where(first == 0, 1.0, first)
    second = np.where(real, product / safe, np.conj(first))  # Λ₁Λ₂ = det Φ, free of the quadratic's cancellation
    principal = np.where(real, np.where(trace < 0, 0.5, 0.0), np.angle(first) / (2.0 * np.pi))
    return first.astype(complex), second.astype(complex), principal, real, det


def _continued_frequency(principal: np.ndarray, hover: float) -> np.ndarray:
    """Continue the frequency ω_c ≥ 0 along a path of principal frequencies ω_p ∈ [0, 1/2] (see
    :data:`BRANCH_RULE`): the candidates are |n ± ω_p|; take the one closest to the linear extrapolation of the
    last two values (the hover frequency at the start); on a tie keep the last direction of change."""
    continued = np.empty_like(principal)
    previous = before = hover
    direction = 0.0
    for i, omega_p in enumerate(principal):
        predicted = 2.0 * previous - before
        integers = np.floor(predicted) + np.arange(-1.0, 3.0)
        candidates = np.abs(np.concatenate([integers + omega_p, integers - omega_p]))
        distance = np.abs(candidates - predicted)
        close = np.unique(candidates[distance <= distance.min() + _BRANCH_TIE])
        if close.size > 1 and direction != 0.0:
            choice = close.max() if direction > 0 else close.min()
        else:
            choice = candidates[np.argmin(distance)]
        if choice != previous:
            direction = np.sign(choice - previous)
        before, previous = previous, choice
        continued[i] = choice
    return continued


@dataclass(frozen=True)
class FloquetResult:
    """Floquet analysis of forward-flight flapping per advance ratio (``docs/physics/flap-dynamics.md`` §5).

    Arrays have the shape of the advance ratio, plus (2,) per multiplier or (2, 2) per matrix.

    Attributes
    ----------
    model : str
        The :data:`FLOQUET_MODELS` key.
    properties : FlapProperties
        γ, ν_β, e, δ₃.
    advance_ratio : ndarray
        μ [-].
    multipliers : ndarray of complex
        Λ, the eigenvalues of Φ(2π) [-] (real, imag and modulus are its parts).
    multiplier_modulus : ndarray
        |Λ| [-].
    exponents : ndarray of complex
        Principal s = ln Λ/(2π) [per rev].
    exponents_continued : ndarray of complex or None
        s with Im continued from hover [per rev] (None when not requested).
    transition_matrix : ndarray
        Φ(2π) [-].
    transition_determinant : ndarray
        det Φ(2π) [-].
    determinant_identity : ndarray
        exp(−∫₀^2π c dψ) [-] (Liouville), equal to det Φ.
    stable : ndarray of bool
        max Re s < NEUTRAL_BAND (max|Λ| < 1).
    locked : ndarray of bool
        Real multipliers: the frequency is locked at an integer (Λ > 0) or half-integer (Λ < 0) per rev.
    hover_frequency : float
        Damped hover frequency the branch starts from [per rev].
    converged : bool
        Every integration succeeded.
    iterations : int
        Accepted DOP853 steps.
    residual : float
        max |det Φ/exp(−∫c) − 1| [-].
    branch : str
        :data:`BRANCH_RULE`.
    conventions : str
        Sign and unit conventions.
    assumptions : tuple of str
        What the model leaves out.
    warnings : tuple of str
        Validity limits the inputs cross.
    """

    model: str
    properties: FlapProperties
    advance_ratio: np.ndarray
    multipliers: np.ndarray
    multiplier_modulus: np.ndarray
    exponents: np.ndarray
    exponents_continued: np.ndarray | None
    transition_matrix: np.ndarray
    transition_determinant: np.ndarray
    determinant_identity: np.ndarray
    stable: np.ndarray
    locked: np.ndarray
    hover_frequency: float
    converged: bool
    iterations: int
    residual: float
    branch: str
    conventions: str
    assumptions: tuple[str, ...]
    warnings: tuple[str, ...]


def floquet_flap(properties: FlapProperties, advance_ratio, model: str = DEFAULT_MODEL, *,
                 continue_branch: bool = True) -> FloquetResult:
    """Floquet stability of the flap motion in forward flight (notes §3.6.4; ``docs/physics/flap-dynamics.md`` §5).

    Integrates Φ′ = A(ψ)Φ, Φ(0) = I over one revolution (DOP853, rtol 1e-12, atol 1e-14) for every μ in one stacked
    solve; Λ = eig Φ(2π), s = ln Λ/(2π); stable iff max|Λ| < 1; det Φ = exp(−∫₀^2π c dψ). The continued exponents
    follow :data:`BRANCH_RULE` along a path from hover with Δμ ≤ 0.01 (integrated in the same solve).

    Parameters
    ----------
    properties : FlapProperties
        γ, ν_β, e, δ₃ of the rotor.
    advance_ratio : array_like
        μ [-], 0 ≤ μ ≤ :data:`MAX_ADVANCE_RATIO`; a sweep is one call.
    model : str
        ``reversed_flow`` (default) or ``closed_form``.
    continue_branch : bool
        Compute ``exponents_continued`` (needs the path from hover; False skips it).

    Returns
    -------
    FloquetResult
    """
    record = floquet_model(model)
    mu = np.asarray(advance_ratio, dtype=float)
    require(np.isfinite(mu) & (mu >= 0) & (mu <= MAX_ADVANCE_RATIO), OutsideValidityError,
            f"the advance ratio must lie in [0, {MAX_ADVANCE_RATIO:g}]", parameter="advance_ratio")
    flat = mu.ravel()
    if continue_branch:
        top = float(flat.max()) if flat.size else 0.0
        grid = np.linspace(0.0, top, int(np.ceil(top / SCAN_STEP)) + 1)
        path = np.union1d(flat, grid)
    else:
        path = np.unique(flat)
    transition = _transition(path, properties, record.reversed_flow)
    log_product = -transition.damping_integral  # ln det Φ(2π), Eq. (F15)
    identity = np.exp(log_product)
    first, second, principal, real, det = _multipliers(transition.matrices, identity)
    if continue_branch:
        continued = _continued_frequency(principal, properties.hover_frequency)
    else:
        continued = principal
    multipliers, exponents, exponents_continued = _ordered(first, second, principal, continued, real, log_product)
    where = np.searchsorted(path, flat)
    shape = mu.shape

    def pick(values, tail=()):
        return values[where].reshape(shape + tail)

    modulus = np.abs(multipliers)
    return FloquetResult(
        model=record.name, properties=properties, advance_ratio=mu, multipliers=pick(multipliers, (2,)),
        multiplier_modulus=pick(modulus, (2,)), exponents=pick(exponents, (2,)),
        exponents_continued=pick(exponents_continued, (2,)) if continue_branch else None,
        transition_matrix=pick(transition.matrices, (2, 2)), transition_determinant=pick(det),
        determinant_identity=pick(identity),
        stable=pick(np.log(modulus.max(axis=-1)) / (2.0 * np.pi) < NEUTRAL_BAND), locked=pick(real),
        hover_frequency=properties.hover_frequency, converged=transition.success, iterations=transition.steps,
        residual=_determinant_residual(det, identity),
        branch=BRANCH_RULE, conventions=CONVENTIONS, assumptions=FLOQUET_ASSUMPTIONS,
        warnings=_floquet_warnings(record, flat),
    )


def _determinant_residual(det, identity) -> float:
    """max |det Φ/exp(−∫c) − 1| over the points where exp(−∫c) does not underflow."""
    resolved = identity > 0
    return float(np.max(np.abs(det[resolved] / identity[resolved] - 1.0), initial=0.0))


def _ordered(first, second, principal, continued, real, log_product):
    """Multipliers and exponents per path point, the one with continued Im ≥ 0 first (real pairs: larger first).
    A real pair's smaller exponent is (ln det Φ − ln|Λ₁|)/(2π), finite where Λ₂ underflows."""
    log_first = np.log(np.abs(first)) / (2.0 * np.pi)
    log_second = np.where(real, log_product / (2.0 * np.pi) - log_first, log_first)  # complex: |Λ₊| = |Λ₋|
    offset = continued - principal
    aligned = real | (np.abs(offset - np.round(offset)) < 1e-9)  # ω_c ≡ +ω_p: Λ₊ carries +iω_c
    lead = np.where(aligned, first, second)
    trail = np.where(aligned, second, first)
    sigma_lead = np.where(aligned, log_first, log_second)
    sigma_trail = np.where(aligned, log_second, log_first)
    sign = np.where(aligned, 1.0, -1.0)
    multipliers = np.stack([lead, trail], axis=-1)
    exponents = np.stack([sigma_lead + 1j * sign * principal, sigma_trail - 1j * sign * principal], axis=-1)
    exponents_continued = np.stack([sigma_lead + 1j * continued, sigma_trail - 1j * continued], axis=-1)
    return multipliers, exponents, exponents_continued


def _floquet_warnings(record: FloquetModel, mu: np.ndarray) -> tuple[str, ...]:
    warnings = []
    if record.valid_up_to is not None and np.any(mu > record.valid_up_to):
        warnings.append(f"the {record.name} model ignores reversed flow, which is not negligible above mu = "
                        f"{record.valid_up_to:g}: values there are a regression model only")
    if np.any(mu > 1.0):
        warnings.append("mu > 1: the reversed-flow region reaches the tip; stall and compressibility, which the "
                        "model leaves out, dominate real rotors there")
    return tuple(warnings)


@dataclass(frozen=True)
class FlapBoundary:
    """The forward-flight flap stability boundary (``docs/physics/flap-dynamics.md`` §5).

    Attributes
    ----------
    model : str
        The :data:`FLOQUET_MODELS` key.
    critical_advance_ratio : float or None
        First μ [-] where max|Λ| reaches 1, going up from hover (None: stable over the scan, or unstable in hover).
    crossing : int or None
        +1 or −1: where the critical multiplier leaves the unit circle (always on the real axis, since
        det Φ < 1).
    multiplier : complex or None
        The critical multiplier at the boundary [-].
    scan : FloquetResult
        The scan over μ ∈ [0, scan limit] with Δμ ≤ 0.01.
    converged : bool
        brentq converged (True when there was nothing to solve).
    iterations : int
        brentq iterations.
    residual : float or None
        max|Λ| − 1 at the root [-].
    conventions : str
        Sign and unit conventions.
    warnings : tuple of str
        Validity limits and scan outcome.
    """

    model: str
    critical_advance_ratio: float | None
    crossing: int | None
    multiplier: complex | None
    scan: FloquetResult
    converged: bool
    iterations: int
    residual: float | None
    conventions: str
    warnings: tuple[str, ...]


def flap_stability_boundary(properties: FlapProperties, model: str = DEFAULT_MODEL, *,
                            max_advance_ratio: float = DEFAULT_SCAN_LIMIT, step: float = SCAN_STEP) -> FlapBoundary:
    """The critical advance ratio of the flap motion (notes §3.6.4; ``docs/physics/flap-dynamics.md`` §5).

    Scans μ from 0 with Δμ ≤ ``step`` (:func:`floquet_flap`), then refines the first stable-to-unstable change of
    max|Λ| − 1 with ``brentq`` and reports whether the critical multiplier passes +1 or −1.

    Parameters
    ----------
    properties : FlapProperties
        γ, ν_β, e, δ₃ of the rotor.
    model : str
        ``reversed_flow`` (default) or ``closed_form``.
    max_advance_ratio : float
        Upper end of the scan [-], ≤ :data:`MAX_ADVANCE_RATIO`.
    step : float
        Scan step [-], 0 < step ≤ 0.01.

    Returns
    -------
    FlapBoundary
    """
    record = floquet_model(model)
    if not (np.isfinite(max_advance_ratio) and 0 < max_advance_ratio <= MAX_ADVANCE_RATIO):
        raise OutsideValidityError(f"the scan limit must lie in (0, {MAX_ADVANCE_RATIO:g}]",
                                   parameter="max_advance_ratio")
    if not (np.isfinite(step) and 0 < step <= SCAN_STEP):
        raise OutsideValidityError(f"the scan step must lie in (0, {SCAN_STEP:g}]", parameter="step")
    grid = np.linspace(0.0, max_advance_ratio, int(np.ceil(max_advance_ratio / step)) + 1)
    scan = floquet_flap(properties, grid, record.name)
    excess = scan.multiplier_modulus.max(axis=-1) - 1.0
    warnings = list(scan.warnings)
    if excess[0] >= 0:
        warnings.append("the flap motion is already unstable in hover: there is no forward-flight boundary")
        return _boundary(record, None, None, None, scan, True, 0, None, warnings)
    onset = np.flatnonzero(excess >= 0)
    if onset.size == 0:
        warnings.append(f"stable over the whole scan, mu <= {max_advance_ratio:g}")
        return _boundary(record, None, None, None, scan, True, 0, None, warnings)
    upper = int(onset[0])
    critical = {}  # μ -> the multiplier of largest modulus
    values = {grid[upper - 1]: excess[upper - 1], grid[upper]: excess[upper]}  # the scan's values seed the bracket

    def objective(mu):  # max|Λ(μ)| − 1
        if mu not in values:
            first, second = _multipliers(_transition(np.array([mu]), properties, record.reversed_flow).matrices)[:2]
            critical[mu] = complex(first[0] if abs(first[0]) >= abs(second[0]) else second[0])
            values[mu] = abs(critical[mu]) - 1.0
        return values[mu]

    root, info = brentq(objective, grid[upper - 1], grid[upper], xtol=BOUNDARY_XTOL, full_output=True, disp=False)
    residual = objective(root)
    if not info.converged:
        raise ConvergenceError("the flap stability boundary did not converge", iterations=info.iterations,
                               residual=abs(residual), parameter="advance_ratio")
    if root not in critical:  # a bracket end: a scan value
        critical[root] = complex(scan.multipliers[upper if root == grid[upper] else upper - 1][0])
    multiplier = critical[root]
    return _boundary(record, float(root), 1 if multiplier.real > 0 else -1, multiplier, scan, True, info.iterations,
                     float(residual), warnings)


def _boundary(record, root, crossing, multiplier, scan, converged, iterations, residual, warnings) -> FlapBoundary:
    return FlapBoundary(model=record.name, critical_advance_ratio=root, crossing=crossing, multiplier=multiplier,
                        scan=scan, converged=converged, iterations=iterations, residual=residual,
                        conventions=CONVENTIONS, warnings=tuple(warnings))
