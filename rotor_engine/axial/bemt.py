"""Blade element momentum theory (BEMT) in axial flight, hover and climb: §2.4–2.5 of the notes.

Each annulus of the disk balances blade-element thrust against momentum thrust, Eq. (2.5.37):

    (σ(x)/2) C_l(θ(x) − λ/x) x² = 4 F λ (λ − λ_c) x

with λ = (V_c + v(x))/(ΩR), λ_c = V_c/(ΩR), small angles (φ = λ/x) and Prandtl's tip-loss factor F
(§2.4; F = 1 in the notes' own derivation). For a linear lift curve C_l = aα the balance is a quadratic
in λ whose root is Eq. (2.5.38); F depends on λ, so the solver iterates. For any other section (a table,
a stall model) the residual of the balance is solved per station by a vectorised bracketing root
finder. The solver is chosen from the airfoil's type; a new airfoil needs only ``lift_coefficient``,
``drag_coefficient``, ``lift_curve_slope`` (for the starting guess) and ``stall_angle``.

Quadrature: the midpoint rule over the cells of :mod:`rotor_engine.numerics.grids`; tip and root loss from
:mod:`rotor_engine.inflow.tip_loss`; the root finders of :mod:`rotor_engine.numerics.roots`.

Validity: normal working state, V_c ≥ 0, C_T > 0 with flow down through the disk; attached flow for
the linear airfoil (stations above the stall angle are flagged); small inflow angles. A station with a
negative pitch angle carries negative lift: there the balance is continued with the signed momentum
thrust 4F|λ|(λ − λ_c)x (upflow through the annulus, λ ≤ 0), which keeps the answer finite but lies
outside momentum theory; the result says so in ``warnings``.
"""

from __future__ import annotations

import math
import threading
from dataclasses import dataclass, fields
from typing import Literal, get_args

import numpy as np

from rotor_engine.airfoils.models import (
    LinearAirfoil,
    section_drag_coefficient,
    section_lift_coefficient,
    section_out_of_range,
)
from rotor_engine.conditions import Conditions, as_conditions
from rotor_engine.errors import (
    ConvergenceError,
    NoSolutionError,
    OutsideValidityError,
    RotorEngineError,
    offending_indices,
    require,
)
from rotor_engine.inflow.momentum import dimensional_totals, momentum_inflow_ratio
from rotor_engine.inflow.tip_loss import FLOOR, TIP_LOSS_MODELS, AnnulusTipLoss, combined_loss, root_loss_coefficient
from rotor_engine.numerics.grids import MIN_STATIONS, StationSpacing, is_count, per_rotor, station_grid
from rotor_engine.numerics.grids import STATION_SPACINGS as STATION_SPACINGS  # the options of bemt(), named here too
from rotor_engine.numerics.roots import illinois, rtsafe
from rotor_engine.rotor import Rotor

#: Floor on denominators, so nothing divides by zero [-].
_TINY = 1e-12
#: Default upper limit of the collective searched by :func:`bemt_trim` [rad] (30°).
MAX_COLLECTIVE = float(np.radians(30.0))
#: First step of :func:`bemt_trim` from its uniform-inflow starting collective [rad] (2°).
TRIM_PROBE = float(np.radians(2.0))
#: What an unconverged point does: raise ConvergenceError, or come back flagged.
FailureMode = Literal["raise", "flag"]
_FAILURE_MODES = get_args(FailureMode)


class _Work(dict):
    """Scratch arrays of one shape by name, reused across the iterations of one call (internal).

    A large sweep spends most of its time allocating and first-touching fresh temporaries, not computing;
    writing into these with ``out=`` keeps the 1,000 × 50 sweep at a few milliseconds.
    """

    def __init__(self, shape):
        super().__init__()
        self.shape = shape

    def __missing__(self, name):
        array = self[name] = np.empty(self.shape)
        return array


#: Largest workspace (points × stations) kept between calls, per thread: a single point's or a small sweep's.
KEPT_WORKSPACE_SIZE = 4096
_KEPT = threading.local()


def _workspace(shape) -> _Work:
    """Scratch arrays of ``shape``: this thread's kept ones for a small shape, else new (internal)."""
    if shape[0] * shape[1] > KEPT_WORKSPACE_SIZE:
        return _Work(shape)
    kept = getattr(_KEPT, "workspaces", None)
    if kept is None:
        kept = _KEPT.workspaces = {}
    work = kept.get(shape)
    if work is None:
        work = kept[shape] = _Work(shape)
    return work


@dataclass(frozen=True)
class SpanwiseLoads:
    """Spanwise distributions common to every BEMT analysis, each an array of shape (points N, stations n).

    Attributes
    ----------
    x : ndarray
        Station radius x = r/R, the midpoint of its cell [-].
    weight : ndarray
        Cell width Δx, the quadrature weight: ∫g dx ≈ Σ g weight [-].
    pitch : ndarray
        Blade pitch θ(x) [rad].
    local_solidity : ndarray
        σ(x) = b c(x)/(πR) [-].
    inflow_ratio : ndarray
        λ(x) = (V_c + v(x))/(ΩR) [-], positive down through the disk.
    inflow_angle : ndarray
        φ = λ/x [rad] (negative in upflow).
    angle_of_attack : ndarray
        α = θ − φ [rad].
    lift_coefficient, drag_coefficient : ndarray
        Section C_l and C_d at α [-].
    tip_loss_factor : ndarray
        F, the product of the tip and (optional) root factors [-]; 1 without losses.
    dct_dx : ndarray
        dC_T/dx = (σ/2) C_l x² [-], Eq. (2.5.35) nondimensional.
    dcq_dx : ndarray
        dC_Q/dx = (σ/2)(φ C_l + C_d) x³ [-] (induced + profile; dC_P/dx is the same).
    stalled : ndarray of bool
        α above the airfoil's stall angle (all False when the airfoil gives none).
    """

    x: np.ndarray
    weight: np.ndarray
    pitch: np.ndarray
    local_solidity: np.ndarray
    inflow_ratio: np.ndarray
    inflow_angle: np.ndarray
    angle_of_attack: np.ndarray
    lift_coefficient: np.ndarray
    drag_coefficient: np.ndarray
    tip_loss_factor: np.ndarray
    dct_dx: np.ndarray
    dcq_dx: np.ndarray
    stalled: np.ndarray


@dataclass(frozen=True)
class BemtStations(SpanwiseLoads):
    """:class:`SpanwiseLoads` of BEMT in hover and climb, plus the section Mach number.

    Attributes
    ----------
    mach_number : ndarray or None
        Section Mach number ΩR√(x² + λ²)/a [-] passed to the airfoil; None without a speed of sound.
    """

    mach_number: np.ndarray | None


@dataclass(frozen=True)
class BemtResult:
    """BEMT results per operating point: 1-D arrays of length N unless stated.

    Coefficients [-] use the disk area and tip speed (US convention); C_P = C_Q, Eq. (2.2.20).

    Attributes
    ----------
    collective : ndarray
        Pitch at 0.75R, θ_0.75 [rad].
    climb_inflow_ratio : ndarray
        λ_c = V_c/(ΩR) [-].
    thrust_coefficient, torque_coefficient, power_coefficient : ndarray
        C_T = ∫dC_T, C_Q = ∫dC_Q, C_P = C_Q [-].
    induced_power_coefficient : ndarray
        C_Pi = ∫(λ − λ_c) dC_T [-].
    climb_power_coefficient : ndarray
        C_Pc = ∫λ_c dC_T = λ_c C_T [-].
    profile_power_coefficient : ndarray
        C_P0 = ∫(σ/2) C_d x³ dx [-]; C_P = C_Pi + C_Pc + C_P0.
    ideal_power_coefficient : ndarray
        Momentum-theory power of the same thrust, C_T λ_mom with λ_mom = λ_c/2 + √(λ_c²/4 + C_T/2)
        (Eq. 2.3.33); C_T^{3/2}/√2 in hover, Eq. (2.2.21) [-].
    figure_of_merit : ndarray
        Ideal power over actual power, C_T λ_mom / C_P; Eq. (2.2.26) in hover [-].
    induced_power_factor : ndarray
        κ = C_Pi / (C_T (λ_mom − λ_c)), the induced power over the ideal induced power [-].
    inflow_ratio : ndarray
        Disk-mean (area-weighted) inflow ratio 2∫λ x dx / (1 − x0²) over [x0, 1] [-].
    ct_over_sigma : ndarray
        Blade loading C_T/σ with the thrust-weighted solidity [-].
    thrust [N], torque [N m], power, induced_power, climb_power, profile_power [W] : ndarray
        Dimensional totals.
    converged : ndarray of bool
        The inflow iteration met ``tolerance`` at that point.
    iterations : int
        Iterations used (the largest over the points).
    residual : ndarray
        Largest |blade − momentum| annulus residual over the stations, in dC_T/dx units [-].
    stations : BemtStations
        Spanwise distributions, shape (N, n).
    solidity : float
        Thrust-weighted solidity σ [-].
    solver : str
        "closed_form" (linear airfoil, Eq. 2.5.38 with the F iteration) or "root_finder".
    tip_loss : str
        Tip-loss model used (a key of :data:`TIP_LOSS_MODELS`), with " + root" when the root loss is on.
    warnings : tuple of str
        Where the answer leaves the model's validity (stall, upflow stations, unconverged points).
    """

    collective: np.ndarray
    climb_inflow_ratio: np.ndarray
    thrust_coefficient: np.ndarray
    torque_coefficient: np.ndarray
    power_coefficient: np.ndarray
    induced_power_coefficient: np.ndarray
    climb_power_coefficient: np.ndarray
    profile_power_coefficient: np.ndarray
    ideal_power_coefficient: np.ndarray
    figure_of_merit: np.ndarray
    induced_power_factor: np.ndarray
    inflow_ratio: np.ndarray
    ct_over_sigma: np.ndarray
    thrust: np.ndarray
    torque: np.ndarray
    power: np.ndarray
    induced_power: np.ndarray
    climb_power: np.ndarray
    profile_power: np.ndarray
    converged: np.ndarray
    iterations: int
    residual: np.ndarray
    stations: BemtStations
    solidity: float
    solver: str
    tip_loss: str
    warnings: tuple[str, ...]


@dataclass(frozen=True)
class _Stations:
    """What a rotor and the station options fix, each (n,) unless stated; kept with the rotor (internal)."""

    x: np.ndarray
    weight: np.ndarray
    sigma: np.ndarray
    twist: np.ndarray  # twist(x) and twist(0.75): θ = (θ_0.75 + twist) − twist_reference
    twist_reference: object
    k_tip: np.ndarray | None  # (b/2)(1 − x), None without tip loss
    k_root: np.ndarray | None  # (b/2)(x − x0), None without root loss
    half_sigma_x2: np.ndarray  # σx²/2
    half_sigma_x3: np.ndarray  # σx³/2
    sa: np.ndarray  # σa, σa/16, (σa/16)² and σa/8 of the closed form (with the airfoil's lift-curve slope)
    sa16: np.ndarray
    sa16_squared: np.ndarray
    sa8: np.ndarray
    closed_form: bool
    solidity: float  # thrust-weighted σ = 3∫σ(x)x² dx


def _stations(rotor: Rotor, stations, spacing, tip_loss, root_loss) -> _Stations:
    grid = station_grid(rotor, stations, spacing)
    x, sigma = grid.x, grid.local_solidity
    tip_model = TIP_LOSS_MODELS[tip_loss][0]
    closed_form = _uses_linear_lift(rotor.airfoil)
    sa = sigma * rotor.airfoil.lift_curve_slope  # the closed form is every airfoil's start
    sa16 = sa / 16.0
    half_sigma_x2 = 0.5 * sigma * x * x
    arrays = dict(
        k_tip=None if tip_model is None else tip_model(x, rotor.blade_count),
        k_root=root_loss_coefficient(x, rotor.blade_count, rotor.root_cutout) if root_loss else None,
        half_sigma_x2=half_sigma_x2, half_sigma_x3=half_sigma_x2 * x, sa=sa, sa16=sa16, sa16_squared=sa16 * sa16,
        sa8=0.125 * sa,
    )
    for array in arrays.values():  # shared by every call with this rotor: read-only
        if isinstance(array, np.ndarray):
            array.flags.writeable = False
    return _Stations(x=x, weight=grid.weight, sigma=sigma, twist=grid.twist, twist_reference=grid.twist_reference,
                     closed_form=closed_form, solidity=rotor.solidity, **arrays)


@dataclass(slots=True)
class _Setup:
    """Everything about a call that does not depend on the collective (internal)."""

    rotor: Rotor
    stations: _Stations
    tip_speed: float
    speed_of_sound: float | None
    tolerance: float
    max_iterations: int
    tip_loss_name: str


def _uses_linear_lift(airfoil) -> bool:
    """True when the airfoil's lift is the linear C_l = aα of :class:`LinearAirfoil` (closed form applies)."""
    return (isinstance(airfoil, LinearAirfoil) and airfoil.is_plain_linear
            and type(airfoil).lift_coefficient is LinearAirfoil.lift_coefficient)


def _setup(rotor, conditions: Conditions, stations, spacing, tip_loss, root_loss, tolerance,
           max_iterations) -> _Setup:
    grid = station_grid(rotor, stations, spacing)  # checks stations and spacing first
    if tip_loss not in TIP_LOSS_MODELS:
        raise RotorEngineError(f"unknown tip-loss model {tip_loss!r}; use one of {sorted(TIP_LOSS_MODELS)}",
                               parameter="tip_loss")
    if not (tolerance > 0.0 and math.isfinite(tolerance)):
        raise OutsideValidityError("tolerance must be positive", parameter="tolerance")
    if not is_count(max_iterations, 1):
        raise OutsideValidityError("max_iterations must be a positive integer", parameter="max_iterations")
    root_loss = bool(root_loss)
    key = ("bemt", grid.x.size, spacing, tip_loss, root_loss)
    return _Setup(
        rotor=rotor,
        stations=per_rotor(rotor, key, lambda: _stations(rotor, stations, spacing, tip_loss, root_loss)),
        tip_speed=conditions.tip_speed(rotor.radius),
        speed_of_sound=conditions.speed_of_sound,
        tolerance=float(tolerance),
        max_iterations=int(max_iterations),
        tip_loss_name=tip_loss + (" + root" if root_loss else ""),
    )


@dataclass(slots=True)
class _Grid:
    """Per-solve arrays, all of the full shape (N, n) and contiguous (internal)."""

    x: np.ndarray
    sigma: np.ndarray
    theta: np.ndarray
    lc: np.ndarray | None  # λ_c, None in hover
    k_tip: np.ndarray | None  # (b/2)(1 − x), None without tip loss
    k_root: np.ndarray | None  # (b/2)(x − x0), None without root loss


def _full(a, shape):
    """``a`` of shape (n,) (or broadcastable) as a contiguous (N, n) array: a view of one row when N = 1."""
    if a is None:
        return None
    if a.shape == shape[1:] and shape[0] == 1:
        return a[None]
    return np.ascontiguousarray(np.broadcast_to(a, shape), dtype=float)


def _grid(s: _Setup, collective, lam_c) -> _Grid:
    st = s.stations
    shape = (collective.shape[0], st.x.shape[0])
    theta = collective[:, None] + st.twist - st.twist_reference  # θ(x) = θ_0.75 + twist(x) − twist(0.75)
    if theta.shape != shape or not theta.flags.c_contiguous:
        theta = _full(theta, shape)
    lc = _full(lam_c[:, None], shape) if np.count_nonzero(lam_c) else None
    return _Grid(x=_full(st.x, shape), sigma=_full(st.sigma, shape), theta=theta, lc=lc,
                 k_tip=_full(st.k_tip, shape), k_root=_full(st.k_root, shape))


@dataclass(slots=True)
class _Linear:
    """Static parts of the linear-lift balance for one solve (internal)."""

    sa: np.ndarray  # σa
    sa16: np.ndarray  # σa/16
    sa16_squared: np.ndarray  # (σa/16)²
    b: np.ndarray  # σa max(θx, 0)/8
    thx: np.ndarray  # θx
    lc: np.ndarray | None  # λ_c, None in hover
    down: tuple | None  # indices of stations with θx < 0, None if there are none


def _closed_form_inflow(F, k: _Linear, work: _Work, slope: bool = True):
    """λ of the linear-lift annulus balance at fixed F (None: F = 1, the notes' own Eq. 2.5.38), and with ``slope``
    ∂λ/∂F, Eq. (2.5.38) (arrays owned by ``work``).

    Written multiplied through by F so that F → 0 at the tip stays finite (λ → θx there): with
    C = σa/16 − Fλ_c/2, B = σaθx/8 and S = √(C² + FB), λ = (S − C)/F = B/(S + C), the form without
    cancellation chosen by the sign of C. A station with θx < 0 takes the root λ ≤ 0 of the signed balance
    4F|λ|(λ − λ_c) = (σa/2)(θx − λ): λ = σaθx/(C' + √(C'² − 8Fσaθx)), C' = σa/2 + 4Fλ_c.
    The root lies between θx and λ_c (θx ≥ 0) or between θx and 0 (θx < 0), whatever F.
    ∂λ/∂F = −4|λ|(λ − λ_c)/(σa/2 + 4F d(|λ|(λ − λ_c))/dλ), which is −λ(λ − λ_c)/(2S) for λ ≥ 0.
    With F = 1 every product by F is left out (it is exact).
    """
    if k.lc is None:
        c, c_squared = k.sa16, k.sa16_squared
    else:
        c = np.multiply(k.lc, -0.5, work["c"]) if F is None else np.multiply(F, k.lc, work["c"])
        if F is not None:
            c *= -0.5
        c += k.sa16
        c_squared = np.multiply(c, c, work["c2"])
    s = np.add(k.b, c_squared, work["s"]) if F is None else np.multiply(F, k.b, work["s"])
    if F is not None:
        s += c_squared
    np.sqrt(s, s)
    lam = np.add(s, c, work["lam"])
    positive = None if k.lc is None else c > 0.0
    if positive is None or np.count_nonzero(positive) == positive.size:
        np.divide(k.b, lam, lam)  # Eq. (2.5.38), cancellation-free form
    else:
        lam[positive] = k.b[positive] / lam[positive]  # Eq. (2.5.38)
        negative = ~positive  # F > σa/(8λ_c) > 0 here
        lam[negative] = s[negative] - c[negative] if F is None else (s[negative] - c[negative]) / F[negative]
    dlam = None
    if slope:
        dlam = np.multiply(lam, lam, work["dlam"]) if k.lc is None else np.subtract(lam, k.lc, work["dlam"])
        if k.lc is not None:
            dlam *= lam
        dlam /= np.maximum(s, _TINY, out=work["floor"])
        dlam *= -0.5
    if k.down is not None:
        i = k.down
        f_dn, sa_dn, neg = (1.0 if F is None else F[i]), k.sa[i], k.thx[i]
        lc_dn = 0.0 if k.lc is None else k.lc[i]
        c_dn = 0.5 * sa_dn + 4.0 * f_dn * lc_dn
        s_dn = np.sqrt(c_dn * c_dn - 8.0 * f_dn * sa_dn * neg)
        lam_dn = sa_dn * neg / (c_dn + s_dn)
        lam[i] = lam_dn
        if slope:
            dlam[i] = 4.0 * lam_dn * (lam_dn - lc_dn) / s_dn
    return lam, dlam


def _solve_closed_form(s: _Setup, g: _Grid):
    """Linear airfoil: Eq. (2.5.38) with F iterated to a fixed point, Newton-accelerated.

    The fixed point λ = G(F(λ)) is the root of λ − G(F(λ)), found by Newton's method safeguarded by
    bisection (rtsafe): the root lies between θx and λ_c (or θx and 0 where θx < 0) whatever F, and every
    evaluation narrows that bracket; a Newton step that leaves it is replaced by the bracket's midpoint.
    The start is the closed form with F = 1, the notes' Eq. (2.5.38). Returns λ, converged per point,
    iterations.
    """
    shape = g.theta.shape
    work = _workspace(shape)  # scratch only: nothing returned lives in it
    st = s.stations
    sa = _full(st.sa, shape)
    thx = np.multiply(g.theta, g.x)
    negative = np.less(thx, 0.0)
    down = np.nonzero(negative) if np.count_nonzero(negative) else None
    k = _Linear(sa=sa, sa16=_full(st.sa16, shape), sa16_squared=_full(st.sa16_squared, shape),
                b=np.multiply(_full(st.sa8, shape), np.maximum(thx, 0.0)), thx=thx, lc=g.lc, down=down)
    lam = _closed_form_inflow(None, k, work, slope=False)[0].copy()  # F = 1: the notes' Eq. (2.5.38)
    n_points = shape[0]
    if g.k_tip is None and g.k_root is None:
        return lam, np.ones(n_points, dtype=bool), 1
    ref = 0.0 if g.lc is None else g.lc.copy()
    if k.down is not None and g.lc is not None:
        ref[k.down] = 0.0

    def gap(lam):  # λ − G(F(λ)) (< 0 below the root) and its slope, floored at 0.1
        F, dF = combined_loss(g.k_tip, g.k_root, lam, work)
        fixed, slope = _closed_form_inflow(F, k, work)
        difference = np.subtract(lam, fixed, work["gap"])
        slope *= dF
        np.subtract(1.0, slope, slope)  # d/dλ [λ − G(F(λ))]
        np.maximum(slope, 0.1, out=slope)
        return difference, slope

    root = rtsafe(gap, lam, np.minimum(thx, ref), np.maximum(thx, ref), xtol=s.tolerance,
                  max_iterations=s.max_iterations, together=1)
    return root.x, root.converged[:, 0], root.iterations


def _mach(s: _Setup, g: _Grid, lam):
    if s.speed_of_sound is None:
        return None
    return s.tip_speed * np.sqrt(g.x * g.x + lam * lam) / s.speed_of_sound


def _balance(s: _Setup, g: _Grid, lam):
    """Annulus residual (σ/2)C_l(θ − λ/x)x² − 4F|λ|(λ − λ_c)x, Eq. (2.5.37) nondimensional."""
    F = combined_loss(g.k_tip, g.k_root, lam, slope=False)
    cl = section_lift_coefficient(s.rotor.airfoil, g.theta - lam / g.x, _mach(s, g, lam), g.x)
    momentum = np.abs(lam) * (lam if g.lc is None else lam - g.lc)
    return g.x * (0.5 * g.sigma * cl * g.x - 4.0 * F * momentum)  # Eq. (2.5.37)


def _solve_root_finder(s: _Setup, g: _Grid):
    """General airfoil: the annulus residual with F(λ) inside, solved per station by Illinois regula falsi.

    Start from the linear closed form (with the airfoil's lift-curve slope), expand a bracket around it
    until the residual changes sign (it falls with λ), then iterate the Illinois method until every
    station's bracket is narrower than ``tolerance``. Returns λ, converged per point, iterations.
    """
    guess, _, _ = _solve_closed_form(s, g)
    width = 0.1 * np.abs(guess) + 1e-3
    a, b = guess - width, guess + width
    fa, fb = _balance(s, g, a), _balance(s, g, b)
    iterations = 0
    while iterations < s.max_iterations:
        low, high = fa < 0.0, fb > 0.0  # root below a, or above b
        if not (low.any() or high.any()):
            break
        iterations += 1
        width = 2.0 * width
        a_new = np.where(low, a - width, np.where(high, b, a))
        b_new = np.where(low, a, np.where(high, b + width, b))
        fa_new = np.where(low, _balance(s, g, a_new), np.where(high, fb, fa))
        fb_new = np.where(low, fa, np.where(high, _balance(s, g, b_new), fb))
        a, b, fa, fb = a_new, b_new, fa_new, fb_new
    bracketed = np.all((fa >= 0.0) & (fb <= 0.0), axis=1)
    root = illinois(lambda lam: _balance(s, g, lam), a, b, fa, fb, xtol=s.tolerance,
                    max_iterations=s.max_iterations - iterations, active=bracketed[:, None], together=1)
    return root.x, root.converged[:, 0], iterations + root.iterations


def _solve(s: _Setup, collective, lam_c):
    """Inflow and totals for 1-D ``collective`` and ``lam_c`` (internal; no validity checks)."""
    g = _grid(s, collective, lam_c)
    st = s.stations
    solve = _solve_closed_form if st.closed_form else _solve_root_finder
    lam, converged, iterations = solve(s, g)
    airfoil = s.rotor.airfoil
    x, w, shape = g.x, st.weight, lam.shape
    F = combined_loss(g.k_tip, g.k_root, lam, slope=False)
    phi = lam / x  # small-angle inflow angle, §2.5
    alpha = g.theta - phi
    mach = _mach(s, g, lam)
    cl = np.asarray(section_lift_coefficient(airfoil, alpha, mach, x), dtype=float)
    cd = np.asarray(section_drag_coefficient(airfoil, alpha, mach, x), dtype=float)
    # a plain linear airfoil has no table to leave
    outside = None if st.closed_form else np.asarray(section_out_of_range(airfoil, alpha, mach, x), dtype=bool)
    dct = _full(st.half_sigma_x2, shape) * cl  # dC_T/dx = (σ/2) C_l x², Eq. (2.5.35)
    dcq0 = _full(st.half_sigma_x3, shape) * cd  # profile part of dC_Q/dx, (σ/2) C_d x³
    dcq = dct * lam + dcq0  # dC_Q/dx = (σ/2)(φ C_l + C_d) x³ with φ x³ = λ x², §2.5
    lam_i = lam if g.lc is None else lam - g.lc
    residual = np.max(np.abs(dct - 4.0 * F * np.abs(lam) * lam_i * x), axis=1)  # Eq. (2.5.37)
    stall = getattr(airfoil, "stall_angle", None)
    stalled = alpha > stall if stall is not None else np.zeros(shape, dtype=bool)
    return dict(
        collective=collective, lam_c=lam_c, grid=g, lam=lam, F=F, phi=phi, alpha=alpha, mach=mach,
        cl=cl, cd=cd, dct=dct, dcq=dcq, ct=dct @ w, cq=dcq @ w, cpi=(lam_i * dct) @ w, cp0=dcq0 @ w,
        residual=residual, converged=converged, iterations=int(iterations), stalled=stalled, outside=outside,
    )


def _any(mask) -> bool:
    return np.count_nonzero(mask) > 0


def _result(s: _Setup, raw, air_density, on_failure) -> BemtResult:
    """Validity checks and the public result from the internal solution."""
    converged = raw["converged"]
    if on_failure == "raise" and _any(~converged):
        bad = offending_indices(~converged)
        raise ConvergenceError(
            f"BEMT inflow iteration did not reach tolerance {s.tolerance:g} at operating point(s) {bad}",
            iterations=raw["iterations"], residual=float(np.max(raw["residual"][~converged])),
            parameter="collective", indices=bad,
        )
    ct, lam_c = raw["ct"], raw["lam_c"]
    thrusting = ct > 0.0
    if _any(~thrusting):
        require(thrusting, OutsideValidityError,
                "collective gives no positive thrust with inflow down through the disk (C_T <= 0): outside "
                "the normal working state that BEMT in hover and climb covers", parameter="collective")
    lam = raw["lam"]
    st = s.stations
    x, w = st.x, st.weight
    x0 = s.rotor.root_cutout
    lam_mom = momentum_inflow_ratio(ct, lam_c)  # Eq. (2.3.33) solved for λ
    cp_ideal = ct * lam_mom  # C_T^1.5/√2 in hover, Eq. (2.2.21)
    ideal_induced = ct * (0.5 * ct / lam_mom)  # C_T λ_i, λ_i = C_T/(2λ) without λ − λ_c's cancellation in climb
    kappa = np.divide(raw["cpi"], ideal_induced, out=np.full(ideal_induced.shape, np.nan),
                      where=ideal_induced > 0.0)  # undefined (NaN, refused by the service) without induced power
    cpc = lam_c * ct
    cq = raw["cq"]
    sigma_mean = st.solidity
    shape = lam.shape
    stalled = raw["stalled"]
    warnings = []
    if _any(~converged):
        warnings.append(f"inflow not converged at operating point(s) {offending_indices(~converged)}; "
                        "values are the last iterate")
    if _any(stalled):
        warnings.append(f"stations above the stall angle at operating point(s) "
                        f"{offending_indices(stalled.any(axis=1))}")
    if raw["outside"] is not None and _any(raw["outside"]):
        outside = np.broadcast_to(raw["outside"], shape)
        warnings.append(f"section coefficients held at the airfoil table's edge (angle of attack or Mach outside "
                        f"the table) at operating point(s) {offending_indices(outside.any(axis=1))}")
    upflow = lam < 0.0
    if _any(upflow):
        warnings.append(f"upflow through the disk (λ < 0) at negatively pitched stations at operating point(s) "
                        f"{offending_indices(upflow.any(axis=1))}: momentum theory does not hold there")
    stations = BemtStations(
        x=raw["grid"].x,
        weight=_full(w, shape) if shape[0] == 1 else np.broadcast_to(w, shape),
        pitch=raw["grid"].theta,
        local_solidity=raw["grid"].sigma,
        inflow_ratio=lam,
        inflow_angle=raw["phi"],
        angle_of_attack=raw["alpha"],
        lift_coefficient=raw["cl"],
        drag_coefficient=raw["cd"],
        tip_loss_factor=raw["F"],
        dct_dx=raw["dct"],
        dcq_dx=raw["dcq"],
        stalled=stalled,
        mach_number=raw["mach"],
    )
    return BemtResult(
        collective=raw["collective"],
        climb_inflow_ratio=lam_c,
        thrust_coefficient=ct,
        torque_coefficient=cq,
        power_coefficient=cq,  # Eq. (2.2.20)
        induced_power_coefficient=raw["cpi"],
        climb_power_coefficient=cpc,
        profile_power_coefficient=raw["cp0"],
        ideal_power_coefficient=cp_ideal,
        figure_of_merit=cp_ideal / cq,  # Eq. (2.2.26) in hover
        induced_power_factor=kappa,
        inflow_ratio=2.0 * ((lam * x) @ w) / (1.0 - x0**2),
        ct_over_sigma=ct / sigma_mean,
        **dimensional_totals(ct, cq, raw["cpi"], raw["cp0"], cpc, air_density, s.rotor.radius, s.tip_speed),
        converged=converged,
        iterations=raw["iterations"],
        residual=raw["residual"],
        stations=stations,
        solidity=sigma_mean,
        solver="closed_form" if st.closed_form else "root_finder",
        tip_loss=s.tip_loss_name,
        warnings=tuple(warnings),
    )


@dataclass(frozen=True)
class _PointPath:
    """What one operating point's solve needs from the rotor and options, each (1, n); kept with the rotor
    (internal). The fast path of :func:`bemt` for a single point of a plain linear airfoil with Prandtl tip loss
    only, where every station is pitched up (θx > 0) and C = σa/16 − Fλ_c/2 stays positive."""

    stations: _Stations
    x: np.ndarray
    x_squared: np.ndarray
    x4: np.ndarray  # 4x
    weight: np.ndarray  # (1, n) view, as the result's stations carry it
    sigma: np.ndarray
    twist: np.ndarray
    twist_reference: object
    neg_k: np.ndarray  # −(b/2)(1 − x): exp(−k/λ) = exp(neg_k/λ), exactly
    sa16: np.ndarray
    sa16_squared: np.ndarray
    sa8: np.ndarray
    half_sigma_x2: np.ndarray
    half_sigma_x3: np.ndarray
    half_sigma_x2_a: np.ndarray  # σx²a/2: dC_T/dx = (σx²a/2)α
    sa8_half_pi: np.ndarray  # (π/2)σa/8
    profile: np.ndarray | None  # (σ/2)C_d x³ of a constant C_d (d1 = d2 = 0), else None
    profile_power: float | None  # its integral, C_P0
    lift_slope: float
    highest_pitch: float  # max(twist − twist(0.75)): θ ≤ θ_0.75 + highest_pitch at every station [rad]
    corrections: dict  # (j, i) → the start's correction at θ_j and λ_c,i, see _correction
    cells: dict  # (j, i or None) → the corrections at a cell's corners, see _start_cell
    floor: np.ndarray  # (1, n) of FLOOR, read-only: the lower end of the bracket in hover
    least_collective: float  # above it θ(x)x > 1e-9 at every station [rad]
    least_sa16: float  # min σa/16: C ≥ σa/32 > 0 at every F in [0, 1] while λ_c is below it [-]
    stall: float | None
    drag: tuple


#: Margin [rad] by which a collective must clear the least one that pitches every station up, for the fast path
#: (divided by the innermost station's x, so that θx > 1e-9 at every station).
_PITCH_MARGIN = 1e-9
#: Most stations of the single-point path (where numpy's per-call cost, not the arithmetic, is the time); with
#: :data:`KEPT_CORRECTIONS` and :data:`KEPT_CELLS` it bounds what is kept per rotor and options (1.5 MB).
POINT_STATIONS = 500
#: Spacing [rad] of the collectives at which the single-point start's tip-loss correction is kept (0.5°).
CORRECTION_STEP = float(np.radians(0.5))
#: Spacing of the climb inflow ratios λ_c at which the single-point start's correction is kept [-] (0.5 m/s at a
#: tip speed of 200 m/s).
CLIMB_CORRECTION_STEP = 0.0025
#: Corrections kept per rotor and options (each n floats); one outside them is computed and not kept.
KEPT_CORRECTIONS = 128
#: Cells of corrections kept per rotor and options (each 2n or 4n floats): with KEPT_CORRECTIONS, at most
#: 128 n + 64 × 4n floats, 1.5 MB at 500 stations and 150 KB at 50.
KEPT_CELLS = 64


def _point_path(rotor: Rotor, stations: int, spacing) -> _PointPath | None:
    st = per_rotor(rotor, ("bemt", stations, spacing, "prandtl", False),
                   lambda: _stations(rotor, stations, spacing, "prandtl", False))
    airfoil = rotor.airfoil
    if not (st.closed_form and type(airfoil).drag_coefficient is LinearAirfoil.drag_coefficient
            and np.ndim(st.twist_reference) == 0 and np.min(st.k_tip) > 1e-8 and np.min(st.sa16) > 1e3 * _TINY):
        return None
    row = {name: np.array(value)[None] for name, value in dict(
        x=st.x, x_squared=st.x * st.x, x4=4.0 * st.x, sigma=st.sigma, twist=st.twist, neg_k=-st.k_tip, sa16=st.sa16,
        sa16_squared=st.sa16_squared, sa8=st.sa8, half_sigma_x2=st.half_sigma_x2, half_sigma_x3=st.half_sigma_x3,
        half_sigma_x2_a=st.half_sigma_x2 * airfoil.lift_curve_slope, sa8_half_pi=st.sa8 * (0.5 * np.pi)).items()}
    d0, d1, d2 = airfoil.drag_coefficients
    if d1 == 0.0 and d2 == 0.0:
        row["profile"] = st.half_sigma_x3[None] * d0
    for array in row.values():
        array.flags.writeable = False
    row.setdefault("profile", None)
    row["profile_power"] = None if row["profile"] is None else float(row["profile"][0] @ st.weight)
    least = float(np.max(float(st.twist_reference) - st.twist))
    weight = st.weight[None]
    floor = np.full((1, st.x.size), FLOOR)
    floor.flags.writeable = False
    return _PointPath(stations=st, weight=weight, twist_reference=float(st.twist_reference), corrections={}, cells={},
                      floor=floor,
                      least_collective=least + max(_PITCH_MARGIN, _PITCH_MARGIN / float(np.min(st.x))),
                      lift_slope=float(airfoil.lift_curve_slope),
                      highest_pitch=float(np.max(st.twist - float(st.twist_reference))),
                      least_sa16=float(np.min(st.sa16)),
                      stall=getattr(airfoil, "stall_angle", None), drag=tuple(airfoil.drag_coefficients), **row)


_NO_PATH = object()


def _cached_point_path(rotor: Rotor, stations: int, spacing) -> _PointPath | None:
    path = per_rotor(rotor, ("bemt point", stations, spacing),
                     lambda: _point_path(rotor, stations, spacing) or _NO_PATH)
    return None if path is _NO_PATH else path


def _correction(p: _PointPath, j: int, i: int = 0) -> np.ndarray:
    """δ_ji = λ − λ_F=1 at the collective θ_j = j·CORRECTION_STEP and the climb inflow ratio λ_c,i =
    i·CLIMB_CORRECTION_STEP, (1, n): what Prandtl's F adds to the closed form (2.5.38) with F = 1, solved by this
    path itself from the F = 1 start to 1e-12 (zero where θ_j pitches a station down, λ_c,i is beyond the path's
    range or the solve does not converge). Kept with the rotor's fast-path constants; it depends on the rotor, the
    options, j and i only (internal)."""
    row = p.corrections.get((j, i))
    if row is not None:
        return row
    collective, lam_c = j * CORRECTION_STEP, i * CLIMB_CORRECTION_STEP
    row = np.zeros(p.x.shape)
    if collective > p.least_collective and lam_c <= p.least_sa16:
        lam, theta, converged, _ = _solve_point(p, collective, lam_c, 1e-12, 100, corrected=False)
        if converged:
            b = p.sa8 * (theta * p.x)
            c0 = lam_c * -0.5 + p.sa16 if i else p.sa16
            np.subtract(lam, b / (np.sqrt(b + c0 * c0) + c0), row)
    row.flags.writeable = False
    if len(p.corrections) < KEPT_CORRECTIONS:
        p.corrections[(j, i)] = row
    return row


def _start_cell(p: _PointPath, j: int, i: int | None) -> np.ndarray:
    """The corrections at the corners of the cell [θ_j, θ_j+1] (× [λ_c,i, λ_c,i+1] in climb; i None in hover) as
    one (2, n) or (4, n) array, so that the start interpolates them in one product; kept like them (internal)."""
    cell = p.cells.get((j, i))
    if cell is None:
        corners = ((j, 0), (j + 1, 0)) if i is None else ((j, i), (j + 1, i), (j, i + 1), (j + 1, i + 1))
        cell = np.concatenate([_correction(p, *corner) for corner in corners])
        cell.flags.writeable = False
        if len(p.cells) < KEPT_CELLS:
            p.cells[(j, i)] = cell
    return cell


def _solve_point(p: _PointPath, collective: float, lam_c: float, tolerance: float, max_iterations: int,
                 corrected: bool = True):
    """λ of one point on the fast path: the root of the annulus balance (2.5.37) that :func:`_solve_closed_form`
    finds, by the same safeguarded Newton iteration (rtsafe) from the same bracket, on (1, n) arrays and in as few
    array operations as the checks of :func:`_point_path` allow (|λ| = λ, θx > 0, C > 0). Returns λ, θ, converged,
    iterations (internal).

    The residual is the balance itself rather than the fixed-point gap λ − G(F(λ)): with A = arccos(e^{−f}),
    F = (2/π)A, sin A = √(1 − e^{−2f}) and B = σaθx/8, the balance (σa/8)(θx − λ) = Fλ(λ − λ_c) times π/2 reads::

        H = λ (A(λ − λ_c) + (π/2)σa/8) − (π/2)B,
        H' = A'λ(λ − λ_c) + A(2λ − λ_c) + (π/2)σa/8,  A'λ = e^{−f}(−f)/sin A  (§2.4)

    H < 0 below the root, and H' > 0 in the bracket (|A'|λ ≤ A/2, so H' ≥ A(3λ − λ_c)/2 + (π/2)σa/8 where
    λ ≥ λ_c, and each term is positive where λ < λ_c ≤ σa/16): 16 array operations a step in climb and 13 in hover
    instead of 25 and 20. H is quadratic in λ where the gap is nearly linear, so a point now and then takes one step
    more; the root, and so every answer, is the same to rounding.
    """
    work = _workspace(p.x.shape)
    theta = collective + p.twist
    theta -= p.twist_reference  # θ(x) = θ_0.75 + twist(x) − twist(0.75)
    thx = np.multiply(theta, p.x)
    b = np.multiply(p.sa8, thx)  # B = σaθx/8, θx > 0
    b_half_pi = np.multiply(p.sa8_half_pi, thx)
    climb = lam_c != 0.0
    # the start: F = 1, the notes' Eq. (2.5.38)
    if climb:
        c0 = lam_c * -0.5 + p.sa16
        c0_squared = np.multiply(c0, c0)
    else:
        c0, c0_squared = p.sa16, p.sa16_squared
    lam = np.add(b, c0_squared)
    np.sqrt(lam, lam)
    lam += c0
    np.divide(b, lam, lam)
    if corrected:  # ... plus the tip-loss correction interpolated between the kept ones around it, in one product
        across = collective / CORRECTION_STEP
        j = math.floor(across)
        f = across - j
        if climb:
            up = lam_c / CLIMB_CORRECTION_STEP
            i = math.floor(up)
            g = up - i
            weights = ((1.0 - f) * (1.0 - g), f * (1.0 - g), (1.0 - f) * g, f * g)  # bilinear
            lam += np.dot(weights, _start_cell(p, j, i))
        else:
            lam += np.dot((1.0 - f, f), _start_cell(p, j, None))
    if climb:
        lower, upper = np.minimum(thx, lam_c), np.maximum(thx, lam_c)
        np.maximum(lam, lower, out=lam)
    else:
        lower, upper = p.floor, thx  # λ ≥ FLOOR in the bracket (θx ≥ 1e-9 and the root ≈ θx inboard, above it)
    np.minimum(lam, upper, out=lam)  # rtsafe starts inside the bracket
    neg_k, sa8_half_pi = p.neg_k, p.sa8_half_pi
    q, e, angle, sine = work["q"], work["e"], work["A"], work["sinA"]
    t, u, v, w, y, balance, slope = (work["t"], work["u"], work["v"], work["w"], work["y"], work["balance"],
                                     work["slope"])

    def gap(lam):  # (π/2)(Fλ(λ − λ_c) + σaλ/8 − B), the annulus balance (2.5.37) over σx/2, and its slope
        np.divide(neg_k, lam, q)  # −f, λ ≥ FLOOR in the bracket, as combined_loss floors it
        np.exp(q, e)
        np.arccos(e, angle)  # F = (2/π)A, §2.4
        np.sin(angle, sine)
        if climb:
            np.multiply(e, q, t)
            lam_i = np.subtract(lam, lam_c, w)
            np.multiply(t, lam_i, t)
        else:  # e^{−f}(−f)λ = e^{−f} neg_k
            lam_i = lam
            np.multiply(e, neg_k, t)
        np.divide(t, sine, t)  # A'λ(λ − λ_c), A' = e^{−f}(−f)/(λ sin A)
        np.multiply(angle, lam, u)
        a_lam_i = u if not climb else np.multiply(angle, lam_i, y)
        np.add(a_lam_i, sa8_half_pi, v)  # A(λ − λ_c) + (π/2)σa/8
        np.multiply(v, lam, balance)
        np.subtract(balance, b_half_pi, balance)
        np.add(t, u, slope)
        np.add(slope, v, slope)  # A'λ(λ − λ_c) + A(2λ − λ_c) + (π/2)σa/8 > 0
        return balance, slope

    root = rtsafe(gap, lam, lower, upper, xtol=tolerance, max_iterations=max_iterations, together=1)
    return root.x, theta, bool(root.converged[0, 0]), root.iterations


def _bemt_point(rotor: Rotor, conditions: Conditions, collective: float, climb_rate: float, stations: int, spacing,
                tolerance: float, max_iterations: int, on_failure) -> BemtResult | None:
    """One operating point on the fast path, or None where it does not apply (the general path then answers the
    same call). The answers of :func:`_solve` and :func:`_result` to rounding (internal)."""
    p = _cached_point_path(rotor, stations, spacing)
    if p is None or not collective > p.least_collective:
        return None
    tip_speed = conditions.omega * rotor.radius
    lam_c = climb_rate / tip_speed
    if not lam_c <= p.least_sa16:  # so C = σa/16 − Fλ_c/2 ≥ σa/32 > 0 whatever F
        return None
    lam, theta, converged, iterations = _solve_point(p, collective, lam_c, tolerance, max_iterations)
    n = lam.shape[1]
    block = np.empty((7, n))  # φ, α, then the rows integrated in one product
    phi, alpha, dcq0, dct, dcq, dcpi, lam_x = block.reshape(7, 1, n)  # (1, n) views
    np.divide(lam, p.x, phi)  # small-angle inflow angle, §2.5
    np.subtract(theta, phi, alpha)
    np.multiply(p.half_sigma_x2_a, alpha, dct)  # dC_T/dx = (σ/2) C_l x², C_l = aα, Eqs. (2.1.4), (2.5.35)
    cd = None
    if p.profile is None:
        d0, d1, d2 = p.drag
        cd = d0 + d1 * alpha + d2 * (alpha * alpha)  # Eq. (2.1.6)
        np.multiply(p.half_sigma_x3, cd, dcq0)  # (σ/2) C_d x³
    else:
        dcq0 = p.profile
    if lam_c != 0.0:  # dC_Q/dx = (σ/2)(φ C_l + C_d) x³ = λ dC_T/dx + (σ/2) C_d x³, §2.5
        np.multiply(dct, lam, dcq)
        dcq += dcq0
        np.subtract(lam, lam_c, dcpi)
        dcpi *= dct  # λ_i dC_T/dx
    else:
        np.multiply(lam, dct, dcpi)  # λ_i dC_T/dx = λ dC_T/dx in hover
        np.add(dcpi, dcq0, dcq)
    np.multiply(lam, p.x, lam_x)
    if p.profile is None:
        cp0_, ct_, cq_, cpi_, lam_x_ = (block[2:] @ p.stations.weight).tolist()
    else:  # a constant C_d's profile power is the rotor's
        (ct_, cq_, cpi_, lam_x_), cp0_ = (block[3:] @ p.stations.weight).tolist(), p.profile_power
    # α = θ − λ/x ≤ θ ≤ θ_0.75 + highest_pitch: no station can stall below that
    stalled = None
    if p.stall is not None and collective + p.highest_pitch >= p.stall - 1e-12:
        stalled = alpha > p.stall
        if not np.count_nonzero(stalled):
            stalled = None
    loads = (p, lam, theta, lam_c, tip_speed, conditions.speed_of_sound, phi, alpha, cd, dct, dcq, stalled)
    if not (converged and ct_ > 0.0 and cq_ > 0.0) or stalled is not None:  # a flag, error or warning: _result
        st = p.stations
        stations_, residual_ = _point_stations(*loads)
        s = _Setup(rotor=rotor, stations=st, tip_speed=tip_speed, speed_of_sound=conditions.speed_of_sound,
                   tolerance=tolerance, max_iterations=max_iterations, tip_loss_name="prandtl")
        ct, cq, cpi, cp0 = np.array([ct_]), np.array([cq_]), np.array([cpi_]), np.array([cp0_])
        g = _Grid(x=p.x, sigma=p.sigma, theta=theta, lc=None if lam_c == 0.0 else np.full(lam.shape, lam_c),
                  k_tip=None, k_root=None)
        raw = dict(collective=np.array([collective]), lam_c=np.array([lam_c]), grid=g, lam=lam,
                   F=stations_.tip_loss_factor, phi=phi, alpha=alpha, mach=stations_.mach_number,
                   cl=stations_.lift_coefficient, cd=stations_.drag_coefficient, dct=dct, dcq=dcq, ct=ct, cq=cq,
                   cpi=cpi, cp0=cp0, residual=residual_, converged=np.array([converged]), iterations=iterations,
                   stalled=stations_.stalled, outside=None)
        return _result(s, raw, conditions.air_density, on_failure)
    lam_mom = 0.5 * lam_c + math.sqrt(0.25 * lam_c * lam_c + 0.5 * ct_)  # Eq. (2.3.33) solved for λ
    cp_ideal = ct_ * lam_mom
    ideal_induced = ct_ * (0.5 * ct_ / lam_mom)
    kappa = cpi_ / ideal_induced if ideal_induced > 0.0 else math.nan
    cpc = lam_c * ct_
    radius, rho = rotor.radius, conditions.air_density
    dynamic = rho * (math.pi * radius**2) * tip_speed**2  # ρA(ΩR)², as dimensional_totals
    power_scale = dynamic * tip_speed
    x0 = rotor.root_cutout
    inflow = 2.0 * lam_x_ / (1.0 - x0**2)
    values = np.array([collective, lam_c, ct_, cq_, cpi_, cpc, cp0_, cp_ideal, cp_ideal / cq_, kappa, inflow,
                       ct_ / p.stations.solidity, ct_ * dynamic, cq_ * dynamic * radius, cq_ * power_scale,
                       cpi_ * power_scale, cpc * power_scale, cp0_ * power_scale])
    one = [*values.reshape(18, 1)]  # each a (1,) view
    result = object.__new__(_PointResult)  # every field but stations and residual, which come on first use
    result.__dict__.update(
        collective=one[0], climb_inflow_ratio=one[1], thrust_coefficient=one[2], torque_coefficient=one[3],
        power_coefficient=one[3], induced_power_coefficient=one[4], climb_power_coefficient=one[5],
        profile_power_coefficient=one[6], ideal_power_coefficient=one[7], figure_of_merit=one[8],
        induced_power_factor=one[9], inflow_ratio=one[10], ct_over_sigma=one[11], thrust=one[12], torque=one[13],
        power=one[14], induced_power=one[15], climb_power=one[16], profile_power=one[17],
        converged=_ONE_TRUE.copy(), iterations=iterations, solidity=p.stations.solidity, solver="closed_form",
        tip_loss="prandtl", warnings=(), _loads=loads,
    )
    return result


_ONE_TRUE = np.ones(1, dtype=bool)


def _point_stations(p: _PointPath, lam, theta, lam_c: float, tip_speed: float, speed_of_sound, phi, alpha, cd,
                    dct, dcq, stalled):
    """The spanwise distributions and the residual of a point of the fast path, as :func:`_solve` computes them
    (internal)."""
    m = np.maximum(lam, FLOOR)  # F at the answer, as combined_loss computes it (λ ≥ 0)
    np.divide(p.neg_k, m, m)
    np.exp(m, m)
    F = np.arccos(m, m)
    F *= 2.0 / np.pi
    cl = p.lift_slope * alpha  # Eq. (2.1.4)
    if cd is None:
        cd = np.full(lam.shape, p.drag[0])  # Eq. (2.1.6) with d1 = d2 = 0
    lam_i = lam - lam_c if lam_c != 0.0 else lam
    momentum = np.multiply(F, lam)
    momentum *= lam_i
    momentum *= p.x4  # 4Fλ(λ − λ_c)x
    residual = np.abs(np.subtract(dct, momentum, momentum), momentum).max(axis=1)  # Eq. (2.5.37)
    if stalled is None:
        stalled = np.zeros(lam.shape, dtype=bool)
    mach = None
    if speed_of_sound is not None:  # as _mach: ΩR√(x² + λ²)/a, which a plain linear airfoil ignores
        mach = np.multiply(lam, lam)
        mach += p.x_squared
        np.sqrt(mach, mach)
        mach = tip_speed * mach / speed_of_sound
    stations = BemtStations(x=p.x, weight=p.weight, pitch=theta, local_solidity=p.sigma, inflow_ratio=lam,
                            inflow_angle=phi, angle_of_attack=alpha, lift_coefficient=cl, drag_coefficient=cd,
                            tip_loss_factor=F, dct_dx=dct, dcq_dx=dcq, stalled=stalled, mach_number=mach)
    return stations, residual


class _PointResult(BemtResult):
    """The :class:`BemtResult` of one point of the fast path, whose ``stations`` and ``residual`` are computed when
    first read (most single-point callers read the totals only); otherwise a BemtResult, and one when pickled or
    copied (internal)."""

    def __getattr__(self, name):
        loads = self.__dict__.get("_loads")
        if loads is None or name not in ("stations", "residual"):
            raise AttributeError(f"{type(self).__name__!r} object has no attribute {name!r}")
        stations, residual = _point_stations(*loads)  # two threads may both compute it: the same values
        object.__setattr__(self, "stations", stations)
        object.__setattr__(self, "residual", residual)
        self.__dict__.pop("_loads", None)
        return stations if name == "stations" else residual

    def __reduce__(self):
        return BemtResult, tuple(getattr(self, f.name) for f in fields(BemtResult))


def _operating_points(first, name, climb_rate, tip_speed):
    if isinstance(first, float | int) and isinstance(climb_rate, float | int):  # one point (np.float64 is a float)
        first, climb_rate = float(first), float(climb_rate)
        if math.isfinite(first) and math.isfinite(climb_rate) and climb_rate >= 0.0:
            return np.array([first]), np.array([climb_rate]) / tip_speed
    first = np.asarray(first, dtype=float)
    climb_rate = np.asarray(climb_rate, dtype=float)
    try:
        first, climb_rate = np.broadcast_arrays(first, climb_rate)
    except ValueError:
        raise RotorEngineError(f"{name} and climb_rate do not broadcast together", parameter=name) from None
    if first.ndim > 1:
        raise RotorEngineError(f"{name} and climb_rate must broadcast to a 1-D set of operating points",
                               parameter=name)
    first, climb_rate = np.atleast_1d(first).astype(float), np.atleast_1d(climb_rate).astype(float)
    require(np.isfinite(first), OutsideValidityError, f"{name} must be finite", parameter=name)
    require(np.isfinite(climb_rate) & (climb_rate >= 0.0), OutsideValidityError,
            "BEMT here covers hover and climb (finite climb_rate >= 0)", parameter="climb_rate")
    return first, climb_rate / tip_speed


def check_failure_mode(on_failure) -> None:
    """Refuse an ``on_failure`` other than "raise" or "flag"."""
    if on_failure not in _FAILURE_MODES:
        raise RotorEngineError(f"on_failure must be 'raise' or 'flag', not {on_failure!r}", parameter="on_failure")


def bemt(
    rotor: Rotor,
    conditions: Conditions | float,
    air_density: float | None = None,
    *,
    collective,
    climb_rate=0.0,
    stations: int = 50,
    spacing: StationSpacing = "uniform",
    tip_loss: AnnulusTipLoss = "prandtl",
    root_loss: bool = False,
    tolerance: float = 1e-10,
    max_iterations: int = 100,
    speed_of_sound: float | None = None,
    on_failure: FailureMode = "raise",
) -> BemtResult:
    """Blade element momentum theory of a rotor in hover or axial climb, Eqs. (2.5.35)–(2.5.38), §2.4.

    Parameters
    ----------
    rotor : Rotor
        Geometry and airfoil. θ(x) = rotor.pitch(collective, x), σ(x) = rotor.local_solidity(x).
    conditions : Conditions
        Rotor speed Ω, air density ρ and, optionally, the speed of sound a (see ``speed_of_sound``). The older
        call passes Ω [rad/s] here and ρ [kg/m^3] as ``air_density`` (and a as ``speed_of_sound``).
    collective : array_like
        Pitch at 0.75R, θ_0.75 [rad]; scalar or 1-D, broadcast against ``climb_rate``.
    climb_rate : array_like
        V_c [m/s], ≥ 0.
    stations : int
        Number of spanwise cells n ≥ 4; the stations are their midpoints [-].
    spacing : {"uniform", "cosine"}
        Cell layout, see :data:`rotor_engine.numerics.grids.STATION_SPACINGS` ("cosine" clusters cells toward
        the tip).
    tip_loss : {"prandtl", "none"}
        Tip-loss model, see :data:`rotor_engine.inflow.tip_loss.TIP_LOSS_MODELS`.
    root_loss : bool
        Multiply F by Prandtl's root factor, f_root = (b/2)(x − x0)/(x|φ|), §2.4.
    tolerance : float
        Convergence tolerance on the inflow ratio λ at every station (Newton / bracket step) [-].
    max_iterations : int
        Iteration limit of the inflow solver.
    speed_of_sound : float, optional
        a [m/s] of the older call (else ``conditions.speed_of_sound``); when given, the section Mach number
        ΩR√(x² + λ²)/a is passed to the airfoil (which a tabulated airfoil may use); otherwise the airfoil
        receives ``mach=None``.
    on_failure : {"raise", "flag"}
        A point whose iteration does not converge raises :class:`ConvergenceError` (default) or, with
        "flag", is returned with ``converged`` False, its (finite) last iterate and a warning.

    Returns
    -------
    BemtResult
        Totals of shape (N,) and spanwise distributions of shape (N, n).

    Raises
    ------
    OutsideValidityError
        C_T ≤ 0 at some point (parameter "collective"), a negative climb rate, bad conditions or options.
    ConvergenceError
        The inflow iteration did not converge (``on_failure="raise"``).

    Notes
    -----
    Linear airfoil (:class:`~rotor_engine.airfoil.LinearAirfoil`): the closed form (2.5.38) at each
    station, with F(λ) iterated to a fixed point (Newton-accelerated, bracketed). Any other airfoil:
    the balance residual (σ/2)C_l(θ − λ/x)x² − 4Fλ(λ − λ_c)x is solved per station by a vectorised,
    bracketed Illinois iteration started from the linear closed form. Both give the same λ for the same
    lift curve. Totals are midpoint-rule integrals over [x0, 1]; C_P = C_Pi + C_Pc + C_P0 exactly.

    A single operating point (numbers for ``collective`` and ``climb_rate``) of a plain linear airfoil with Prandtl
    tip loss and no root loss, every station pitched up, takes a path of its own: rtsafe on the annulus balance
    itself, one row of stations in few array operations, started from Eq. (2.5.38) plus the tip-loss correction
    interpolated from collectives 0.5° apart (and, in climb, bilinearly from climb inflow ratios 0.0025 apart; kept
    with the rotor), so it usually needs 2 steps instead of 4 (3 at some points). Its totals come from
    one block of station rows integrated in one product; its ``stations`` and ``residual`` are computed when first
    read (a pickled or copied result carries them). Its answers agree with the sweep's to rounding (1e-12
    relative); its ``iterations`` are its own.
    """
    check_failure_mode(on_failure)
    conditions = as_conditions(conditions, air_density, speed_of_sound)
    if (isinstance(collective, float) and isinstance(climb_rate, float | int) and type(stations) is int
            and tip_loss == "prandtl" and not root_loss and conditions.omega is not None
            and math.isfinite(collective) and 0.0 <= climb_rate < math.inf
            and MIN_STATIONS <= stations <= POINT_STATIONS and spacing in STATION_SPACINGS
            and type(tolerance) is float and 0.0 < tolerance < math.inf
            and type(max_iterations) is int and max_iterations >= 1):
        result = _bemt_point(rotor, conditions, float(collective), float(climb_rate), stations, spacing, tolerance,
                             max_iterations, on_failure)  # one point: the fast path, the same answer
        if result is not None:
            return result
    s = _setup(rotor, conditions, stations, spacing, tip_loss, root_loss, tolerance, max_iterations)
    collective, lam_c = _operating_points(collective, "collective", climb_rate, s.tip_speed)
    return _result(s, _solve(s, collective, lam_c), conditions.air_density, on_failure)


def bemt_trim(
    rotor: Rotor,
    conditions: Conditions | float,
    air_density: float | None = None,
    *,
    thrust_coefficient,
    climb_rate=0.0,
    stations: int = 50,
    spacing: StationSpacing = "uniform",
    tip_loss: AnnulusTipLoss = "prandtl",
    root_loss: bool = False,
    tolerance: float = 1e-10,
    max_iterations: int = 100,
    speed_of_sound: float | None = None,
    max_collective: float = MAX_COLLECTIVE,
    collective_tolerance: float = 1e-12,
    max_trim_iterations: int = 60,
) -> BemtResult:
    """BEMT trimmed to a thrust coefficient: the collective giving each target C_T, then :func:`bemt`.

    The collective is found for all targets at once by a bracketed Illinois (regula falsi) iteration on
    C_T(θ_0.75) − C_T,target, which rises with the collective. It starts from the uniform-inflow BET
    inverse θ_0.75 = 6C_T/(σa) + (3/2)λ (§2.2, Eq. 2.3.33 for λ) and a probe 2° toward the root;
    when that does not bracket it, the bracket extends to ±max_collective, and a target still outside
    is out of reach.

    Parameters
    ----------
    thrust_coefficient : array_like
        Target C_T [-], > 0; scalar or 1-D, broadcast against ``climb_rate``.
    climb_rate : array_like
        V_c [m/s], ≥ 0.
    max_collective : float
        Largest collective searched [rad] (default 30°).
    collective_tolerance : float
        Convergence tolerance on the collective [rad].
    max_trim_iterations : int
        Iteration limit of the collective search.
    rotor, conditions, air_density, stations, spacing, tip_loss, root_loss, tolerance, max_iterations,
    speed_of_sound
        As for :func:`bemt`.

    Returns
    -------
    BemtResult
        As :func:`bemt`, with ``collective`` the trimmed collective [rad].

    Raises
    ------
    NoSolutionError
        A target is not positive, or out of reach: it needs more than ``max_collective`` (parameter
        "thrust_coefficient").
    ConvergenceError
        The collective search (or an inflow solve) did not converge.
    """
    conditions = as_conditions(conditions, air_density, speed_of_sound)
    s = _setup(rotor, conditions, stations, spacing, tip_loss, root_loss, tolerance, max_iterations)
    if not (np.isfinite(max_collective) and 0.0 < max_collective < 0.5 * np.pi):
        raise OutsideValidityError("max_collective must lie in (0, π/2) rad", parameter="max_collective")
    target, lam_c = _operating_points(thrust_coefficient, "thrust_coefficient", climb_rate, s.tip_speed)
    require(target > 0.0, NoSolutionError, "target thrust coefficient must be positive (C_T > 0)",
            parameter="thrust_coefficient")

    last = {}

    def excess(theta):
        raw = _solve(s, theta, lam_c)
        if not raw["converged"].all():
            bad = offending_indices(~raw["converged"])
            raise ConvergenceError(f"BEMT inflow did not converge while trimming, at operating point(s) {bad}",
                                   iterations=raw["iterations"], residual=float(np.max(raw["residual"])),
                                   parameter="thrust_coefficient", indices=bad)
        last.update(theta=theta, raw=raw)
        return raw["ct"] - target

    top = np.full_like(target, max_collective)
    bottom = -top
    # start: the uniform-inflow BET inverse θ_0.75 = 6C_T/(σa) + (3/2)λ, λ from momentum (the notes'
    # θ₀ = 6C_T/(σa) + (3/2)√(C_T/2) in hover, §2.2), then a probe TRIM_PROBE toward the root
    lam_mom = momentum_inflow_ratio(target, lam_c)  # Eq. (2.3.33)
    guess = 6.0 * target / (s.stations.solidity * rotor.airfoil.lift_curve_slope) + 1.5 * lam_mom
    guess = np.clip(guess, bottom, top)
    f_guess = excess(guess)
    up = f_guess < 0.0  # C_T rises with the collective
    probe = np.clip(guess + np.where(up, TRIM_PROBE, -TRIM_PROBE), bottom, top)
    f_probe = excess(probe)
    a, fa, b, fb = probe, f_probe, guess, f_guess
    open_ = (f_probe < 0.0) == up  # no sign change yet: bracket up to the collective limit
    if open_.any():
        limit = np.where(up, top, bottom)
        f_limit = excess(limit)
        require(~(open_ & up) | (f_limit >= 0.0), NoSolutionError,
                f"target thrust coefficient out of reach: it needs a collective above "
                f"{np.degrees(max_collective):g}°", parameter="thrust_coefficient")
        require(~(open_ & ~up) | (f_limit <= 0.0), NoSolutionError,
                f"target thrust coefficient below what a collective of {-np.degrees(max_collective):g}° gives",
                parameter="thrust_coefficient")
        a, fa = np.where(open_, limit, a), np.where(open_, f_limit, fa)
        b, fb = np.where(open_, probe, b), np.where(open_, f_probe, fb)
    trim = illinois(excess, a, b, fa, fb, xtol=collective_tolerance, steptol=collective_tolerance,
                    max_iterations=int(max_trim_iterations))
    if not trim.converged.all():
        bad = offending_indices(~trim.converged)
        raise ConvergenceError(f"collective trim did not converge at operating point(s) {bad}",
                               iterations=int(max_trim_iterations), residual=float(np.max(trim.residual)),
                               parameter="thrust_coefficient", indices=bad)
    b = trim.x
    raw = last["raw"] if np.array_equal(last["theta"], b) else _solve(s, b, lam_c)
    return _result(s, raw, conditions.air_density, "raise")
