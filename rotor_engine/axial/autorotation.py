"""Vertical autorotation (power off), §2.7 of the notes, with uniform inflow.

Power off, C_Q = 0: the induced torque balances the profile torque, λC_T = −C_Q0 (λC_T = −σC_d0/8 for
a constant chord without cut-out). With the BET thrust this fixes λ < 0 (an upflow, Eq. 2.7.63) and
C_T (Eq. 2.7.62); the weight then fixes the tip speed, and the induced-velocity curve of
:mod:`rotor_engine.descent` the descent rate (Eq. 2.7.64; 2.7.65 where the point lies in the windmill
brake state). Along the blade, stations inboard of the equilibrium station x_e drive the rotor,
stations outboard of it are driven, and stations inboard of x_s are stalled (Figs. 2.22–2.23).

Choices (axial-flight.md leaves them open):

* C_d0 is one constant along the span, the airfoil's drag polynomial at the mean angle of attack
  ᾱ = 6C_T/(σa), iterated to a fixed point because C_T depends on C_d0 (the rule
  :mod:`rotor_engine.blade_element` uses); ``profile_drag_coefficient`` overrides it with a constant.
* Twist and root cut-out generalise the notes' closed forms through the same energy balance:
  C_T = (a/2)(θ_0.75 s2 + t2 − λ s1), C_Q0 = C_d0 ½∫σx³dx, λC_T = −C_Q0. For an untwisted blade
  without cut-out these are exactly Eqs. (2.7.62)–(2.7.63), and x_e, x_s are the notes' closed forms;
  with twist they are found on the blade numerically (one crossing required).
* Span fractions are fractions of the blade's length 1 − x0 (the notes: "40 % of the blade span").
* If the curve gives several descent rates (Johnson's cubic near x = −2), the slowest is reported.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rotor_engine.airfoils.models import require_symmetric_linear_lift
from rotor_engine.conditions import Conditions, as_conditions
from rotor_engine.errors import ConvergenceError, NoSolutionError, OutsideValidityError, offending_indices, require
from rotor_engine.inflow.induced_velocity import (
    DEFAULT_MODEL,
    InducedVelocityModelName,
    get_induced_velocity_model,
    induced_velocity_ratio,
    solve_net_inflow,
)
from rotor_engine.inflow.momentum import hover_induced_velocity
from rotor_engine.numerics.roots import bisect
from rotor_engine.rotor import Rotor

#: Largest stalled fraction of the blade for which autorotation can be sustained (§2.7) [-].
STALLED_FRACTION_LIMIT = 0.40
#: Tip speed beyond which autorotation results are flagged [m/s]: the tip is supersonic there (M ≈ 1.2 at ISA sea
#: level) and compressibility, which these incompressible models ignore, dominates.
FAST_TIP_SPEED = 400.0
#: Largest number of collectives per call (the descent-rate inversion loops over points).
MAX_POINTS = 2000
#: Fixed-point tolerance and iteration limit of C_d0(ᾱ) [-].
PROFILE_DRAG_TOLERANCE = 1e-15
PROFILE_DRAG_MAX_ITERATIONS = 100
#: Stations sampled on a twisted blade to bracket x_e and x_s [-].
STATION_SAMPLES = 401
#: Bisection steps locating x_e and x_s in their grid cell: 100 halvings reach machine precision.
STATION_BISECTIONS = 100


@dataclass(frozen=True)
class VerticalAutorotationResult:
    """Vertical autorotation per collective (arrays of the collective's shape).

    Attributes
    ----------
    collective : ndarray
        θ_0.75 [rad] (the notes' θ₀ for an untwisted blade).
    thrust_coefficient, inflow_ratio, torque_coefficient : ndarray
        C_T, λ = (V_c + v)/(ΩR) < 0, and C_Q = λC_T + C_Q0 (zero to rounding) [-].
    profile_drag_coefficient : ndarray
        The constant C_d0 used [-].
    mean_angle_of_attack : ndarray
        ᾱ = 6C_T/(σa) [rad].
    tip_speed, omega : ndarray
        ΩR = √(W/(ρAC_T)) [m/s] and Ω [rad/s].
    hover_induced_velocity : float
        v_h = √(W/(2ρA)) [m/s].
    net_inflow_ratio : ndarray
        (V_c + v)/v_h = λ/√(C_T/2) [-], Eq. (2.7.64).
    climb_ratio, induced_velocity_ratio : ndarray
        x = V_c/v_h and v/v_h on the model's curve [-].
    climb_rate, descent_rate, induced_velocity : ndarray
        V_c < 0, −V_c > 0 and v [m/s].
    flight_state, branch : ndarray of str
        As in :class:`rotor_engine.descent.InducedVelocityRatio`.
    momentum_valid : ndarray of bool
        True in the windmill brake state (Eq. 2.7.65 holds), False in the turbulent wake.
    root_count : ndarray of int
        Number of descent rates the curve allows; ``all_climb_rates`` lists them [m/s] per point
        (flattened C order).
    equilibrium_inflow_angle : ndarray
        φ_e = λ/x_e [rad], negative.
    equilibrium_station, stall_station : ndarray
        x_e and x_s [-] (x_s NaN without a stall angle; clipped to [x0, 1]).
    stalled_fraction, driving_fraction, driven_fraction : ndarray
        Spans x0…x_s, x_s…x_e, x_e…1 over the blade length 1 − x0 [-]; they sum to 1.
    sustainable : ndarray of bool
        stalled_fraction ≤ 0.40.
    solidity : float
        σ [-].
    model : str
        Induced-velocity model used.
    iterations : int
        C_d0 fixed-point iterations.
    warnings : tuple of str
    """

    collective: np.ndarray
    thrust_coefficient: np.ndarray
    inflow_ratio: np.ndarray
    torque_coefficient: np.ndarray
    profile_drag_coefficient: np.ndarray
    mean_angle_of_attack: np.ndarray
    tip_speed: np.ndarray
    omega: np.ndarray
    hover_induced_velocity: float
    net_inflow_ratio: np.ndarray
    climb_ratio: np.ndarray
    induced_velocity_ratio: np.ndarray
    climb_rate: np.ndarray
    descent_rate: np.ndarray
    induced_velocity: np.ndarray
    flight_state: np.ndarray
    branch: np.ndarray
    momentum_valid: np.ndarray
    root_count: np.ndarray
    all_climb_rates: tuple[tuple[float, ...], ...]
    equilibrium_inflow_angle: np.ndarray
    equilibrium_station: np.ndarray
    stall_station: np.ndarray
    stalled_fraction: np.ndarray
    driving_fraction: np.ndarray
    driven_fraction: np.ndarray
    sustainable: np.ndarray
    solidity: float
    model: str
    iterations: int
    warnings: tuple[str, ...]


def _power_off_inflow(k1, k2, cq0):
    """Negative root of k2 λ² − k1 λ − C_Q0 = 0 (λC_T = −C_Q0 with C_T = k1 − k2λ), cancellation-free.

    For an untwisted blade without cut-out (k1 = σaθ₀/6, k2 = σa/4, C_Q0 = σC_d0/8) this is
    λ = θ₀/3 − √((θ₀/3)² + C_d0/(2a)), Eq. (2.7.63) in the signed convention.
    """
    root = np.sqrt(k1**2 + 4.0 * k2 * cq0)
    positive = k1 >= 0
    return np.where(positive, -2.0 * cq0 / np.where(positive, k1 + root, 1.0),
                    (k1 - root) / (2.0 * k2))  # Eq. (2.7.63) generalised


def _is_untwisted(rotor: Rotor) -> bool:
    x = np.linspace(rotor.root_cutout, 1.0, 33)
    return bool(np.ptp(rotor.twist(x)) == 0.0)


def _single_crossing(values, x, name):
    """Grid cell (per row) of the one sign change of ``values``; raise if there is not exactly one."""
    change = np.signbit(values[:, :-1]) != np.signbit(values[:, 1:])
    count = change.sum(axis=1)
    require(count <= 1, OutsideValidityError,
            f"the twisted blade has several {name} stations: the uniform-inflow picture of §2.7 does not apply",
            parameter="collective")
    cell = np.argmax(change, axis=1)
    return count == 1, x[cell], x[cell + 1]


def _stations(rotor: Rotor, collective, lam, cd0, stall):
    """Equilibrium station x_e (in-plane force zero, Fig. 2.22) and stall station x_s, §2.7."""
    a = rotor.airfoil.lift_curve_slope
    x0 = rotor.root_cutout
    if _is_untwisted(rotor):
        theta = rotor.pitch(collective, 1.0)
        root = np.sqrt((0.5 * theta) ** 2 + cd0 / a)
        up = theta >= 0
        phi_e = np.where(up, -(cd0 / a) / np.where(up, 0.5 * theta + root, 1.0), 0.5 * theta - root)  # §2.7
        x_e = lam / phi_e  # x_e = λ/φ_e, §2.7
        if stall is None:
            return x_e, np.full_like(x_e, np.nan)
        margin = stall - theta
        attached = margin > 0
        x_s = np.where(attached, -lam / np.where(attached, margin, 1.0), np.inf)  # x_s = −λ/(α_s − θ₀), §2.7
        return x_e, x_s
    # twisted: in-plane force ∝ x²(C_d0 + φ a (θ(x) − φ)) with φ = λ/x, driving where negative
    theta_of = lambda x: rotor.pitch(collective[:, None], x)  # noqa: E731
    grid = np.linspace(x0, 1.0, STATION_SAMPLES)
    force = lambda x: cd0[:, None] * x**2 + a * lam[:, None] * (theta_of(x) * x - lam[:, None])  # noqa: E731
    values = force(grid[None, :])
    found, lower, upper = _single_crossing(values, grid, "equilibrium")
    require(found & (values[:, 0] < 0), OutsideValidityError,
            "no single equilibrium station with driving sections inboard of it", parameter="collective")
    x_e = bisect(lambda x: force(x[:, None])[:, 0], lower, upper, max_iterations=STATION_BISECTIONS).x
    if stall is None:
        return x_e, np.full_like(x_e, np.nan)
    stalled = lambda x: (theta_of(x) - stall) * x - lam[:, None]  # noqa: E731  (x(α − α_s), α = θ − λ/x)
    values = stalled(grid[None, :])
    found, lower, upper = _single_crossing(values, grid, "stall")
    require(~found | (values[:, 0] > 0), OutsideValidityError,
            "the twisted blade is stalled outboard, not inboard: the §2.7 stall picture does not apply",
            parameter="collective")
    everywhere = np.all(values > 0, axis=1)
    x_s = np.where(everywhere, 1.0, x0)
    if np.any(found):
        x_s = np.where(found, bisect(lambda x: stalled(x[:, None])[:, 0], lower, upper,
                                     max_iterations=STATION_BISECTIONS).x, x_s)
    return x_e, x_s


def fast_tip_warnings(tip_speed) -> list[str]:
    """The warning for tip speeds [m/s] that carry the weight beyond :data:`FAST_TIP_SPEED` (none otherwise)."""
    if np.any(np.asarray(tip_speed) > FAST_TIP_SPEED):
        return [f"the tip speed that carries the weight exceeds {FAST_TIP_SPEED:.0f} m/s at some collectives: "
                "compressibility, which the model ignores, dominates there"]
    return []


def vertical_autorotation(
    rotor: Rotor,
    conditions: Conditions | float,
    weight: float,
    collective,
    model: InducedVelocityModelName = DEFAULT_MODEL,
    *,
    profile_drag_coefficient: float | None = None,
) -> VerticalAutorotationResult:
    """Steady vertical autorotation of a rotor carrying ``weight`` at each collective, §2.7.

    λ from the energy balance λC_T = −C_Q0 (Eq. 2.7.63 signed), C_T = (σa/2)(θ₀/3 − λ/2) (Eq. 2.7.62;
    with twist/cut-out the same integrals as blade_element), ΩR = √(W/(ρAC_T)), (V_c + v)/v_h =
    λ/√(C_T/2) (Eq. 2.7.64), then the descent rate from the model's curve (x + v(x)/v_h equal to that
    value; windmill-brake momentum, Eq. 2.7.65, where the point lies in that state). Blade regions:
    φ_e = θ₀/2 − √((θ₀/2)² + C_d0/a), x_e = λ/φ_e; x_s = −λ/(α_stall − θ₀); sustainable if the stalled
    part is at most 40 % of the blade.

    Parameters
    ----------
    rotor : Rotor
        Geometry; ``rotor.airfoil`` gives a, the drag polynomial and the (optional) stall angle.
    conditions : Conditions
        The air density ρ (a rotor speed, if any, is not used: T = W fixes it); the older call passes ρ [kg/m^3]
        here.
    weight : float
        W = T [N], > 0.
    collective : array_like
        θ_0.75 [rad]; the notes' θ₀ for an untwisted blade. At most :data:`MAX_POINTS` values.
    model : str
        Key of :data:`rotor_engine.descent.INDUCED_VELOCITY_MODELS`.
    profile_drag_coefficient : float, optional
        Constant C_d0 [-] instead of the drag polynomial at ᾱ.

    Returns
    -------
    VerticalAutorotationResult

    Raises
    ------
    OutsideValidityError
        Non-positive C_d0 (no upflow, λ = 0), bad inputs, or a twisted blade without a single
        equilibrium station.
    NoSolutionError
        If (V_c + v)/v_h is not reachable on the model's curve (the quartic's jump at x = −2): choose
        another collective or model.
    """
    record = get_induced_velocity_model(model)
    air_density = as_conditions(conditions).air_density
    if not (np.ndim(weight) == 0 and weight > 0):
        raise OutsideValidityError("weight must be one positive number", parameter="weight")
    collective = np.asarray(collective, dtype=float)
    shape = collective.shape
    theta = collective.ravel()
    require(np.isfinite(theta), OutsideValidityError, "collective must be finite", parameter="collective")
    if theta.size > MAX_POINTS:
        raise OutsideValidityError(f"at most {MAX_POINTS} collectives per call", parameter="collective")
    require_symmetric_linear_lift(rotor.airfoil, "uniform-inflow autorotation")
    a = rotor.airfoil.lift_curve_slope
    k = rotor.moments
    k1 = 0.5 * a * (theta * k.s2 + k.t2)
    k2 = 0.5 * a * k.s1

    def solve(cd0):
        lam = _power_off_inflow(k1, k2, cd0 * 0.5 * k.s3)  # Eq. (2.7.63)
        ct = k1 - k2 * lam  # Eq. (2.7.62)
        return lam, ct, 6.0 * ct / (rotor.solidity * a)  # ᾱ, §2.2

    iterations = 0
    if profile_drag_coefficient is not None:
        if not (np.ndim(profile_drag_coefficient) == 0 and profile_drag_coefficient > 0):
            raise OutsideValidityError("profile drag coefficient must be one positive number",
                                       parameter="profile_drag_coefficient")
        cd0 = np.full_like(theta, float(profile_drag_coefficient))
        lam, ct, mean_alpha = solve(cd0)
    else:
        cd0 = np.full_like(theta, rotor.airfoil.drag_coefficient(0.0))
        for iterations in range(1, PROFILE_DRAG_MAX_ITERATIONS + 1):
            require(cd0 > 0, OutsideValidityError,
                    "the drag polynomial gives C_d0 <= 0: no profile torque, so no upflow (lambda = 0) and "
                    "no autorotation", parameter="collective")
            lam, ct, mean_alpha = solve(cd0)
            updated = rotor.airfoil.drag_coefficient(mean_alpha)  # Eq. (2.2.27) at ᾱ
            change = float(np.max(np.abs(updated - cd0), initial=0.0))
            cd0 = updated
            if change <= PROFILE_DRAG_TOLERANCE:
                break
        else:
            raise ConvergenceError("C_d0 at the mean angle of attack did not converge",
                                   iterations=PROFILE_DRAG_MAX_ITERATIONS, residual=change)
        require(cd0 > 0, OutsideValidityError, "the drag polynomial gives C_d0 <= 0 at the mean angle of "
                "attack: no autorotation", parameter="collective")
        lam, ct, mean_alpha = solve(cd0)
    require((lam < 0) & (ct > 0), OutsideValidityError,
            "power-off balance gives no upflow with positive thrust", parameter="collective")
    area = rotor.disk_area
    tip_speed = np.sqrt(weight / (air_density * area * ct))  # T = W fixes ΩR, §2.7
    v_h = float(hover_induced_velocity(weight, area, air_density))  # Eq. (1.1.8)
    net = lam / np.sqrt(0.5 * ct)  # Eq. (2.7.64)

    x = np.empty_like(theta)
    root_count = np.zeros(theta.shape, dtype=int)
    all_climb_rates, messages = [], []
    for i, target in enumerate(net):  # bounded by MAX_POINTS: the number of roots varies per point
        roots = solve_net_inflow(float(target), record.name)
        root_count[i] = roots.climb_ratios.size
        all_climb_rates.append(tuple(float(r * v_h) for r in roots.climb_ratios))
        x[i] = roots.climb_ratios[-1] if roots.climb_ratios.size else np.nan  # slowest descent
        messages.append(roots.message)
    if np.any(root_count == 0):
        bad = offending_indices(root_count == 0)
        raise NoSolutionError(
            f"{messages[bad[0]]}; (V_c + v)/v_h = {net[bad[0]]:.4f} at collective {np.degrees(theta[bad[0]]):.3f} deg: "
            f"choose a collective that puts the rotor in a state the {record.name} curve covers, at "
            f"operating point(s) {bad}", parameter="collective", indices=bad)
    curve = induced_velocity_ratio(x, record.name)

    stall = rotor.airfoil.stall_angle
    x_e, x_s = _stations(rotor, theta, lam, cd0, stall)
    x0 = rotor.root_cutout
    require((x_e >= x0) & (x_e <= 1.0), OutsideValidityError,
            "the equilibrium station falls off the blade", parameter="collective")
    span = 1.0 - x0
    stall_end = np.full_like(x_e, x0) if stall is None else np.clip(x_s, x0, 1.0)
    stalled = (stall_end - x0) / span
    driving = np.maximum(x_e - stall_end, 0.0) / span
    driven = (1.0 - np.maximum(x_e, stall_end)) / span

    warnings = []
    if stall is None:
        warnings.append("the airfoil has no stall angle: stall was not checked (stalled_fraction = 0)")
    elif np.any(mean_alpha > stall):
        warnings.append("mean angle of attack exceeds the stall angle at some points: linear lift is invalid")
    if np.any(stalled > STALLED_FRACTION_LIMIT):
        warnings.append("more than 40 % of the blade is stalled at some points: autorotation cannot be "
                        "sustained there (§2.7)")
    if np.any(root_count > 1):
        warnings.append(f"the {record.name} curve allows several descent rates at some points: the slowest "
                        "is reported")
    if not np.all(curve.momentum_valid):
        warnings.append("some points lie in the turbulent wake state: momentum theory is invalid there, the "
                        f"{record.name} empirical curve gives the descent rate (unsteady flow)")
    warnings += fast_tip_warnings(tip_speed)
    reshape = lambda v: np.reshape(v, shape)  # noqa: E731
    return VerticalAutorotationResult(
        collective=reshape(theta),
        thrust_coefficient=reshape(ct),
        inflow_ratio=reshape(lam),
        torque_coefficient=reshape(lam * ct + cd0 * 0.5 * k.s3),  # Eq. (2.6.57) signed: zero when power off
        profile_drag_coefficient=reshape(cd0),
        mean_angle_of_attack=reshape(mean_alpha),
        tip_speed=reshape(tip_speed),
        omega=reshape(tip_speed / rotor.radius),
        hover_induced_velocity=v_h,
        net_inflow_ratio=reshape(net),
        climb_ratio=reshape(x),
        induced_velocity_ratio=reshape(curve.induced_velocity_ratio),
        climb_rate=reshape(x * v_h),
        descent_rate=reshape(-x * v_h),
        induced_velocity=reshape(curve.induced_velocity_ratio * v_h),
        flight_state=reshape(curve.flight_state),
        branch=reshape(curve.branch),
        momentum_valid=reshape(curve.momentum_valid),
        root_count=reshape(root_count),
        all_climb_rates=tuple(all_climb_rates),
        equilibrium_inflow_angle=reshape(lam / x_e),
        equilibrium_station=reshape(x_e),
        stall_station=reshape(x_s if stall is None else np.clip(x_s, x0, 1.0)),
        stalled_fraction=reshape(stalled),
        driving_fraction=reshape(driving),
        driven_fraction=reshape(driven),
        sustainable=reshape(stalled <= STALLED_FRACTION_LIMIT),
        solidity=rotor.solidity,
        model=record.name,
        iterations=iterations,
        warnings=tuple(warnings),
    )
