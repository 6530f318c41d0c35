"""Vertical autorotation by BEMT (§2.7 with the blade-element momentum closure of §2.5–2.6): the
collective sweep of equilibrium descent rates, the driving and driven regions of the blade.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rotor_engine.axial.autorotation import STALLED_FRACTION_LIMIT, fast_tip_warnings
from rotor_engine.axial.bemt import FailureMode, check_failure_mode
from rotor_engine.axial.bemt_descent import (
    AUTOROTATION_FIRST_TRIAL,
    CLIMB_INFLOW_RESOLUTION,
    MAX_DESCENT_INFLOW,
    BemtDescentStations,
    _context,
    _solve,
    _station_warnings,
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
from rotor_engine.inflow.induced_velocity import DEFAULT_MODEL, InducedVelocityModelName, induced_velocity_ratio
from rotor_engine.inflow.tip_loss import AnnulusTipLoss
from rotor_engine.numerics.grids import StationSpacing
from rotor_engine.numerics.roots import illinois
from rotor_engine.rotor import Rotor

# --------------------------------------------------------------------------------------------------
# Vertical autorotation
# --------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class BemtAutorotationResult:
    """Vertical autorotation by BEMT, per collective: 1-D arrays of length N unless stated.

    Field names follow :class:`rotor_engine.autorotation.VerticalAutorotationResult` where they mean
    the same thing; here inflow quantities are BEMT disk means and the blade regions are read off the
    spanwise distribution.

    Attributes
    ----------
    collective : ndarray
        θ_0.75 [rad].
    climb_inflow_ratio : ndarray
        λ_c = V_c/(ΩR) < 0 at which C_Q = 0 [-].
    thrust_coefficient, torque_coefficient : ndarray
        C_T and C_Q (zero to ``torque_tolerance``) [-].
    inflow_ratio : ndarray
        Disk-mean λ̄ = 2∫λx dx/(1 − x0²) [-] (< 0: net upflow).
    induced_power_coefficient, climb_power_coefficient, profile_power_coefficient : ndarray
        ∫(λ − λ_c)dC_T, λ_c C_T, ∫(σ/2)C_d x³dx [-]; they sum to C_Q = 0 (the energy balance, §2.7).
    tip_speed, omega : ndarray
        ΩR = √(W/(ρAC_T)) [m/s] (T = W, §2.7) and Ω [rad/s].
    hover_induced_velocity : float
        v_h = √(W/(2ρA)) [m/s], Eq. (1.1.8).
    net_inflow_ratio : ndarray
        λ̄/√(C_T/2), the BEMT mean (V_c + v)/v_h [-] (cf. Eq. 2.7.64).
    climb_ratio : ndarray
        x = V_c/v_h [-] (< 0).
    induced_velocity_ratio : ndarray
        v̄/v_h with v̄ the BEMT disk-mean induced velocity [-].
    climb_rate, descent_rate, induced_velocity : ndarray
        V_c < 0, −V_c > 0 and v̄ = (λ̄ − λ_c)ΩR [m/s].
    flight_state, branch : ndarray of str
        The disk's state and curve branch at x (descent's state logic).
    momentum_valid : ndarray of bool
        Momentum holds for the disk at x (windmill brake); False in the turbulent wake / vortex ring.
    equilibrium_station : ndarray
        x_e [-]: the outermost station where dC_Q/dx changes from negative (driving) to positive (driven),
        linearly interpolated between stations (Fig. 2.22); x0 if nothing drives, 1 if all drives.
    stall_station : ndarray
        x_s [-]: the outermost station where α falls below the stall angle, interpolated; **x0 when
        nothing is stalled or the airfoil has no stall angle** (never NaN; see ``stall_checked``,
        ``stall_present``), 1 if the whole blade is stalled.
    stall_checked : bool
        The airfoil gives a stall angle (otherwise no stalled region is reported).
    stall_present : ndarray of bool
        Some part of the blade is stalled.
    stalled_fraction, driving_fraction, driven_fraction : ndarray
        Parts of the blade length 1 − x0 [-] where α > α_stall; not stalled with dC_Q/dx < 0; the
        rest. Measured on the piecewise-linear interpolants of dC_Q/dx and α through the stations
        (held constant from the end stations to x0 and 1); they sum to 1.
    sustainable : ndarray of bool
        stalled_fraction ≤ 0.40 (§2.7).
    converged : ndarray of bool
        |C_Q| ≤ ``torque_tolerance`` and every station converged.
    iterations : int
        Iterations of the λ_c search (bracket and Illinois).
    stations : BemtDescentStations
        The spanwise distribution at the autorotation point, shape (N, n).
    solidity : float
        σ [-].
    model, tip_loss : str
        Induced-velocity and tip-loss models used.
    warnings : tuple of str
    """

    collective: np.ndarray
    climb_inflow_ratio: np.ndarray
    thrust_coefficient: np.ndarray
    torque_coefficient: np.ndarray
    inflow_ratio: np.ndarray
    induced_power_coefficient: np.ndarray
    climb_power_coefficient: np.ndarray
    profile_power_coefficient: np.ndarray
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
    equilibrium_station: np.ndarray
    stall_station: np.ndarray
    stall_checked: bool
    stall_present: np.ndarray
    stalled_fraction: np.ndarray
    driving_fraction: np.ndarray
    driven_fraction: np.ndarray
    sustainable: np.ndarray
    converged: np.ndarray
    iterations: int
    stations: BemtDescentStations
    solidity: float
    model: str
    tip_loss: str
    warnings: tuple[str, ...]


def _crossings(values):
    """Zero of the linear interpolant on each interval as a fraction t ∈ [0, 1] (1 where the sign holds)."""
    v0, v1 = values[:, :-1], values[:, 1:]
    change = np.signbit(v0) != np.signbit(v1)
    return np.where(change, np.clip(v0 / np.where(change, v0 - v1, 1.0), 0.0, 1.0), 1.0)


def _outermost(change, t, nodes, default):
    """Position of the outermost flagged crossing per row; ``default`` where there is none."""
    last = change.shape[1] - 1 - np.argmax(change[:, ::-1], axis=1)
    rows = np.arange(change.shape[0])
    left, right = nodes[last], nodes[last + 1]
    return np.where(change.any(axis=1), left + t[rows, last] * (right - left), default)


def _regions(x, x0, dcq, alpha, stall):
    """Blade regions of §2.7 (Figs. 2.22–2.23) from the spanwise distribution (internal).

    dC_Q/dx and α − α_stall are interpolated linearly between stations and held constant from the end
    stations to x0 and 1; each interval is cut at both interpolants' zeros and classified at the middle
    of each piece, so the fractions are continuous in the inputs and sum to 1.
    """
    nodes = np.concatenate(([x0], x, [1.0]))
    pad = lambda v: np.concatenate((v[:, :1], v, v[:, -1:]), axis=1)  # noqa: E731
    torque = pad(dcq)
    margin = pad(alpha - stall) if stall is not None else np.full(torque.shape, -1.0)
    t_q, t_s = _crossings(torque), _crossings(margin)
    lo, hi = np.minimum(t_q, t_s), np.maximum(t_q, t_s)
    length = np.diff(nodes)
    stalled = np.zeros(dcq.shape[0])
    driving = np.zeros(dcq.shape[0])
    for start, stop in ((0.0, lo), (lo, hi), (hi, 1.0)):  # the (at most) three pieces of each interval
        middle = 0.5 * (start + stop)
        q = torque[:, :-1] + middle * (torque[:, 1:] - torque[:, :-1])
        s = margin[:, :-1] + middle * (margin[:, 1:] - margin[:, :-1])
        piece = (stop - start) * length
        stalled += np.sum(piece * (s > 0.0), axis=1)
        driving += np.sum(piece * ((s <= 0.0) & (q < 0.0)), axis=1)
    span = 1.0 - x0
    stalled_fraction, driving_fraction = stalled / span, driving / span
    driven_fraction = np.maximum(1.0 - stalled_fraction - driving_fraction, 0.0)
    # x_e: driving (dC_Q/dx < 0) inboard -> driven outboard; x_s: stalled inboard -> attached outboard
    to_driven = np.signbit(torque[:, :-1]) & ~np.signbit(torque[:, 1:])
    x_e = _outermost(to_driven, t_q, nodes, np.where(np.all(torque < 0.0, axis=1), 1.0, x0))
    to_attached = (margin[:, :-1] > 0.0) & (margin[:, 1:] <= 0.0)
    x_s = _outermost(to_attached, t_s, nodes,
                     np.where(np.all(margin > 0.0, axis=1), 1.0, x0))
    return dict(stalled=stalled_fraction, driving=driving_fraction, driven=driven_fraction, x_e=x_e, x_s=x_s,
                several=np.sum(to_driven, axis=1) > 1, present=stalled > 0.0)


def bemt_autorotation(
    rotor: Rotor,
    conditions: Conditions | float,
    weight: float,
    collective,
    model: InducedVelocityModelName = DEFAULT_MODEL,
    *,
    stations: int = 50,
    spacing: StationSpacing = "uniform",
    tip_loss: AnnulusTipLoss = "prandtl",
    tolerance: float = 1e-12,
    torque_tolerance: float = 1e-12,
    max_iterations: int = 100,
    max_descent_inflow: float = MAX_DESCENT_INFLOW,
    on_failure: FailureMode = "raise",
) -> BemtAutorotationResult:
    """Steady vertical autorotation by BEMT: the descent rate at which the shaft torque vanishes, §2.7.

    Power off, C_Q(θ, λ_c) = ∫(σ/2)(φC_l + C_d)x³dx = 0 (energy balance: ∫λ dC_T + C_P0 = 0). The
    nondimensional BEMT depends on λ_c = V_c/(ΩR) only, so λ_c is found first, for all collectives at
    once, by a vectorised bracketed Illinois iteration on C_Q(λ_c), which rises with λ_c. Bracket:
    λ_c = 0 (hover, C_Q > 0 needed) and λ_c = −0.02·2^k, k = 0, 1, …, down to −``max_descent_inflow``,
    until C_Q < 0. Then T = W fixes the tip speed ΩR = √(W/(ρAC_T)), hence V_c = λ_c ΩR; the disk's
    x = V_c/v_h gives the flight state; and the blade regions are read off the distribution: driving
    where dC_Q/dx < 0 (the section accelerates the rotor), driven where dC_Q/dx > 0, stalled where
    α > α_stall (the stalled part is counted as stalled whatever its torque).

    Parameters
    ----------
    rotor : Rotor
        Geometry; ``rotor.airfoil`` gives C_l, C_d and the (optional) stall angle.
    conditions : Conditions
        The air density ρ (its rotor speed, if any, is not used: T = W fixes it); the older call passes ρ
        [kg/m^3] here.
    weight : float
        W = T [N], > 0.
    collective : array_like
        θ_0.75 [rad]; scalar or 1-D.
    model : str
        Key of :data:`rotor_engine.descent.INDUCED_VELOCITY_MODELS`.
    stations, spacing, tip_loss, tolerance, max_iterations
        As for :func:`bemt_descent` (``tolerance`` [-] on the station λ, tighter by default here so
        that C_Q is smooth to well below ``torque_tolerance``).
    torque_tolerance : float
        |C_Q| accepted as zero [-].
    max_descent_inflow : float
        Deepest descent searched, |λ_c| [-] (default 1, |V_c| = ΩR).
    on_failure : {"raise", "flag"}
        What to do when C_Q cannot be brought below ``torque_tolerance`` (the root falls in the fold of
        Johnson's cubic at X = −2, or a station did not converge): raise :class:`ConvergenceError`, or
        return the point with ``converged`` False and a warning.

    Returns
    -------
    BemtAutorotationResult

    Raises
    ------
    NoSolutionError
        No power-off descent: C_Q ≤ 0 already in hover (e.g. a negative collective), or C_Q still ≥ 0 at
        |λ_c| = ``max_descent_inflow``; or the power-off point gives no positive thrust (C_T ≤ 0), so no
        tip speed carries the weight. The message names the collectives (``indices``).
    ConvergenceError
        See ``on_failure``.
    OutsideValidityError
        Bad inputs.
    """
    check_failure_mode(on_failure)
    air_density = as_conditions(conditions).air_density
    if not (np.ndim(weight) == 0 and np.isfinite(weight) and weight > 0):
        raise OutsideValidityError("weight must be one positive number", parameter="weight")
    if not (np.isfinite(max_descent_inflow) and max_descent_inflow > abs(AUTOROTATION_FIRST_TRIAL)):
        raise OutsideValidityError(f"max_descent_inflow must exceed {abs(AUTOROTATION_FIRST_TRIAL)}",
                                   parameter="max_descent_inflow")
    if not (np.isfinite(torque_tolerance) and torque_tolerance > 0):
        raise OutsideValidityError("torque_tolerance must be positive", parameter="torque_tolerance")
    ctx = _context(rotor, model, stations, spacing, tip_loss, tolerance, max_iterations)
    theta = np.atleast_1d(np.asarray(collective, dtype=float))
    if theta.ndim != 1:
        raise RotorEngineError("collective must be a scalar or 1-D", parameter="collective")
    require(np.isfinite(theta), OutsideValidityError, "collective must be finite", parameter="collective")

    def torque(lam_c):
        return _solve(ctx, theta, lam_c)["cq"]

    hi = np.zeros_like(theta)
    q_hi = torque(hi)
    require(q_hi > 0.0, NoSolutionError, "no power-off descent: the rotor needs no shaft torque even in hover "
            "(C_Q <= 0 at V_c = 0), so C_Q = 0 has no root in descent; raise the collective",
            parameter="collective")
    lo = np.full_like(theta, AUTOROTATION_FIRST_TRIAL)
    q_lo = torque(lo)
    iterations = 1
    while True:  # bracket: double the trial descent until the rotor drives itself (C_Q < 0)
        open_ = q_lo >= 0.0
        hi, q_hi = np.where(open_, lo, hi), np.where(open_, q_lo, q_hi)  # keep the narrowest bracket
        if not open_.any() or np.all(lo[open_] <= -max_descent_inflow):
            break
        iterations += 1
        lo = np.where(open_, np.maximum(2.0 * lo, -max_descent_inflow), lo)
        q_lo = np.where(open_, torque(lo), q_lo)
    require(q_lo < 0.0, NoSolutionError,
            f"no power-off descent: C_Q stays positive down to λ_c = -{max_descent_inflow:g} "
            "(|V_c| = that fraction of the tip speed)", parameter="collective")
    # Illinois on C_Q(λ_c), vectorised over the collectives
    root = illinois(torque, lo, hi, q_lo, q_hi, xtol=CLIMB_INFLOW_RESOLUTION, ftol=torque_tolerance,
                    max_iterations=max_iterations, answer="closest")
    iterations += root.iterations
    lam_c = root.x
    raw = _solve(ctx, theta, lam_c)
    cq, ct = raw["cq"], raw["ct"]
    converged = (np.abs(cq) <= torque_tolerance) & raw["converged"]
    if on_failure == "raise" and not converged.all():
        bad = offending_indices(~converged)
        raise ConvergenceError(
            f"C_Q = 0 not reached to {torque_tolerance:g} at operating point(s) {bad} (the root may fall in "
            f"a fold of the {ctx.record.name} curve; try another model or on_failure='flag')",
            iterations=iterations, residual=float(np.max(np.abs(cq[~converged]))), parameter="collective",
            indices=bad)
    require(ct > 0.0, NoSolutionError, "the power-off point gives no positive thrust (C_T <= 0): no tip speed "
            "carries the weight", parameter="collective")
    area = rotor.disk_area
    tip_speed = np.sqrt(weight / (air_density * area * ct))  # T = W fixes ΩR, §2.7
    v_h = float(np.sqrt(weight / (2.0 * air_density * area)))  # Eq. (1.1.8)
    climb_rate = lam_c * tip_speed
    climb_ratio = climb_rate / v_h
    curve = induced_velocity_ratio(climb_ratio, ctx.record.name)
    lam_h = np.sqrt(0.5 * ct)  # Eq. (1.1.9)
    mean = raw["mean_inflow"]
    s = raw["stations"]
    stall = getattr(rotor.airfoil, "stall_angle", None)
    regions = _regions(ctx.x, rotor.root_cutout, s.dcq_dx, s.angle_of_attack, stall)

    warnings = _station_warnings(ctx, raw)
    if not converged.all():
        warnings.append(f"C_Q = 0 not reached to {torque_tolerance:g} at operating point(s) "
                        f"{offending_indices(~converged)}: the root falls in a fold of the {ctx.record.name} "
                        "curve (or a station did not converge); the closest point is returned")
    if stall is None:
        warnings.append("the airfoil has no stall angle: stall was not checked (stalled_fraction = 0, "
                        "stall_station = x0)")
    unsustainable = regions["stalled"] > STALLED_FRACTION_LIMIT
    if unsustainable.any():
        warnings.append(f"more than 40 % of the blade is stalled at operating point(s) "
                        f"{offending_indices(unsustainable)}: autorotation cannot be sustained there (§2.7)")
    if regions["several"].any():
        warnings.append(f"dC_Q/dx changes sign more than once along the blade at operating point(s) "
                        f"{offending_indices(regions['several'])}: equilibrium_station is the outermost change")
    if not curve.momentum_valid.all():
        warnings.append(f"the disk lies in the turbulent wake or vortex ring state at operating point(s) "
                        f"{offending_indices(~curve.momentum_valid)}: momentum theory is invalid for the disk "
                        f"there (unsteady flow), the {ctx.record.name} curve closes the annuli")
    warnings += fast_tip_warnings(tip_speed)
    return BemtAutorotationResult(
        collective=theta,
        climb_inflow_ratio=lam_c,
        thrust_coefficient=ct,
        torque_coefficient=cq,
        inflow_ratio=mean,
        induced_power_coefficient=raw["cpi"],
        climb_power_coefficient=raw["cpc"],
        profile_power_coefficient=raw["cp0"],
        tip_speed=tip_speed,
        omega=tip_speed / rotor.radius,
        hover_induced_velocity=v_h,
        net_inflow_ratio=mean / lam_h,  # cf. Eq. (2.7.64)
        climb_ratio=climb_ratio,
        induced_velocity_ratio=(mean - lam_c) / lam_h,
        climb_rate=climb_rate,
        descent_rate=-climb_rate,
        induced_velocity=(mean - lam_c) * tip_speed,
        flight_state=curve.flight_state,
        branch=curve.branch,
        momentum_valid=curve.momentum_valid,
        equilibrium_station=regions["x_e"],
        stall_station=regions["x_s"],
        stall_checked=stall is not None,
        stall_present=regions["present"],
        stalled_fraction=regions["stalled"],
        driving_fraction=regions["driving"],
        driven_fraction=regions["driven"],
        sustainable=regions["stalled"] <= STALLED_FRACTION_LIMIT,
        converged=converged,
        iterations=iterations,
        stations=s,
        solidity=ctx.solidity,
        model=ctx.record.name,
        tip_loss=ctx.tip_loss,
        warnings=tuple(warnings),
    )
