"""Blade element theory with uniform inflow, §2.1–2.4 of the notes.

Small angles, uniform inflow λ closed by momentum theory, C_l = aα, profile drag from the section
polynomial evaluated at the mean angle of attack ᾱ = 6C_T/(σa). Linear twist and chord (any
:class:`~rotor_engine.rotor.SpanwiseDistribution` works: the spanwise integrals are Gauss–Legendre
quadratures, exact for linear twist and taper), root cut-out x0, and Betz's effective radius B for tip
loss, Eq. (2.4).

Validity: normal working state (C_T > 0 with λ > λ_c), attached flow (ᾱ below stall), hover or climb. A collective
giving zero thrust is valid (profile power only); in hover a negative one is the mirror image of the positive one
(flow up through the disk, λ < 0).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np

from rotor_engine.airfoils.models import section_drag_coefficient, zero_lift_angle
from rotor_engine.conditions import Conditions, as_conditions
from rotor_engine.errors import ConvergenceError, OutsideValidityError, RotorEngineError, require
from rotor_engine.inflow.momentum import dimensional_totals, momentum_inflow_ratio
from rotor_engine.inflow.tip_loss import EFFECTIVE_RADIUS_MODELS as TIP_LOSS_MODELS  # this analysis's tip-loss models
from rotor_engine.inflow.tip_loss import EffectiveRadiusTipLoss
from rotor_engine.numerics.operating import as_float, broadcast, ones_like, positive_part, sqrt
from rotor_engine.numerics.roots import illinois
from rotor_engine.rotor import BladeMoments, Rotor, blade_moments

#: Largest collective magnitude the small-angle theory is trusted with [rad] (45°).
MAX_COLLECTIVE = float(np.radians(45.0))
#: Relative tolerance on C_T when the tip-loss factor depends on C_T [-].
TIP_LOSS_TOLERANCE = 1e-12
TIP_LOSS_MAX_ITERATIONS = 100
#: What a point outside validity does: raise, or come back computed and listed in ``failures``.
InvalidMode = Literal["raise", "flag"]
#: The validity rules' reasons (as a single point's error says them).
NEGATIVE_THRUST_IN_CLIMB = (
    "collective gives negative thrust in climb (C_T < 0 even without induced flow): the mirrored rotor descends "
    "through its own wake, outside uniform-inflow BET in hover and climb (use the descent models)")
COLLECTIVE_BEYOND_LIMIT = (
    f"the thrust needs a collective beyond {np.degrees(MAX_COLLECTIVE):.0f} deg: outside small-angle blade element "
    "theory (and far past stall)")
BETZ_INSIDE_CUTOUT = "Betz effective radius falls inside the root cut-out: C_T too high for this blade count"


@dataclass(frozen=True)
class BladeElementResult:
    """Uniform-inflow BET results per operating point. Coefficients [-] use disk area and tip speed.

    Dimensional fields are SI: thrust [N], torque [N m], power, induced_power (κ λ_i C_T),
    climb_power (λ_c C_T) and profile_power [W], induced_velocity [m/s]; collective [rad at 0.75R];
    mean_angle_of_attack [rad]. ``figure_of_merit`` is the ideal momentum power T(V_c + v) over the
    actual power: the notes' FM (2.2.26) in hover. ``tip_loss_factor`` is Betz's B (1 without tip loss).
    """

    thrust_coefficient: np.ndarray
    torque_coefficient: np.ndarray
    power_coefficient: np.ndarray
    inflow_ratio: np.ndarray
    climb_inflow_ratio: np.ndarray
    collective: np.ndarray
    tip_loss_factor: np.ndarray
    ct_over_sigma: np.ndarray
    mean_lift_coefficient: np.ndarray
    mean_angle_of_attack: np.ndarray
    profile_drag_coefficient: np.ndarray
    figure_of_merit: np.ndarray
    induced_velocity: np.ndarray
    thrust: np.ndarray
    torque: np.ndarray
    power: np.ndarray
    induced_power: np.ndarray
    climb_power: np.ndarray
    profile_power: np.ndarray
    solidity: float
    iterations: int
    warnings: tuple[str, ...]
    failures: tuple = ()


def _thrust_coefficient(rotor, collective, lam_c, k: BladeMoments, sign=1.0):
    """C_T and λ from collective: (a/2)∫σ(θx² − λx)dx = 2λ(λ − λ_c), Eq. (2.2.23) with twist, x0, B.

    ``sign`` −1 (hover points whose blade pushes air upward) gives the mirror image: the blade-element thrust's
    sign is flipped, so the root is the positive one of the mirrored rotor; the caller flips C_T and λ back."""
    a = rotor.airfoil.lift_curve_slope
    k1 = sign * (0.5 * a * ((collective - zero_lift_angle(rotor.airfoil)) * k.s2 + k.t2))  # C_l = a(α − α0)
    k2 = 0.5 * a * k.s1
    p = k2 - 2.0 * lam_c
    lam = (-p + sqrt(p * p + 8.0 * positive_part(k1))) / 4.0  # root of 2λ² + (k2 − 2λ_c)λ − k1 = 0
    return k1 - k2 * lam, lam


def blade_thrust_without_inflow(rotor: Rotor, collective, lam_c):
    """The whole blade's thrust coefficient with no induced flow, (a/2)((θ − α₀)S2 + T2 − λ_c S1) [-]: its sign is
    the sign of the solved C_T (positive: the normal working state; zero: no thrust; negative: the blade pushes
    air up, the mirror image of a thrusting rotor in hover). Cheap: no iteration."""
    k = rotor.moments
    a = rotor.airfoil.lift_curve_slope
    return 0.5 * a * ((np.asarray(collective, dtype=float) - zero_lift_angle(rotor.airfoil)) * k.s2 + k.t2
                      - np.asarray(lam_c, dtype=float) * k.s1)


def _collective_from_ct(rotor, ct, lam, k: BladeMoments):
    """Invert C_T = (a/2)(θ_0.75 S2 + T2 − λ S1) for the collective θ_0.75 [rad]."""
    shifted = (2.0 * ct / rotor.airfoil.lift_curve_slope + lam * k.s1 - k.t2) / k.s2
    return shifted + zero_lift_angle(rotor.airfoil)


def _solve_from_collective(rotor, collective, lam_c, tip_model, whole_blade: BladeMoments, sign=1.0):
    """C_T, λ, B and the iteration count; with tip loss, C_T = C_T(B(C_T)) is solved to TIP_LOSS_TOLERANCE.
    ``sign`` −1 at hover points of negative blade thrust solves their mirror image (flow up through the disk, B
    from |C_T|) and flips C_T and λ back.

    The root of F(c) = C_T(B(c)) − c, from F(0) = C_T(B = 1) > 0: steps towards the root (fixed-point steps
    c ← C_T(B(c)), or secant extrapolations while |F| falls) until F changes sign, then Illinois regula falsi
    inside the bracket. Plain fixed-point iteration alone oscillates for ever at small C_T, where
    dB/dC_T = −1/(b√(2C_T)) is unbounded; a bracket from the start does not exist when strong negative twist
    makes the tip sections carry negative lift (a shorter B then gives more thrust). Where F has several roots
    this finds the first one reached from C_T(B = 1). Points with C_T(B = 1) ≤ 0 keep it and B = 1, and the
    caller refuses them, even where a shorter Betz blade would give positive thrust: Betz's lightly loaded
    rotor (§2.4) starts from the whole blade's thrust. A sweep steps until all its points have converged, so a
    point of a sweep may take more steps than the same point alone: the two agree to TIP_LOSS_TOLERANCE, not to
    the last bit (without tip loss they agree bit for bit).
    """
    ct, lam = _thrust_coefficient(rotor, collective, lam_c, whole_blade, sign)
    if tip_model is TIP_LOSS_MODELS["none"][0]:
        return sign * ct, sign * lam, ones_like(ct), 0

    last = {}

    def residual(c):
        tip = tip_model(c, rotor.blade_count)
        ct_tip, lam_tip = _thrust_coefficient(rotor, collective, lam_c, blade_moments(rotor, tip), sign)
        last.update(tip=tip, lam=lam_tip)
        return ct_tip - c

    def toward_a_bracket(a, fa, b, fb, secant):
        # the secant's extrapolation while |F| falls (fixed-point steps alone converge only linearly, slowly where
        # dC_T(B(c))/dc is near 1), at most ten fixed-point steps long; else one fixed-point step c ← C_T(B(c))
        reach = 10.0 * np.abs(fb)
        return np.where(np.abs(fb) < np.abs(fa), b + np.clip(secant - b, -reach, reach), b + fb)

    start = np.maximum(ct, 0.0)  # F(0) = C_T(B = 1)
    root = illinois(residual, np.zeros_like(ct), start, start, residual(start), rtol=TIP_LOSS_TOLERANCE,
                    max_iterations=TIP_LOSS_MAX_ITERATIONS, together="all", search=toward_a_bracket)
    evaluations = root.iterations + 1  # of C_T(B(c)), the start's included: at most TIP_LOSS_MAX_ITERATIONS
    if evaluations > TIP_LOSS_MAX_ITERATIONS:
        raise ConvergenceError("tip-loss iteration did not converge", iterations=TIP_LOSS_MAX_ITERATIONS,
                               residual=float(np.max(root.residual, initial=0.0)))
    # the thrust of the blade with tip loss B(b), in the rotor's own frame
    return sign * (root.x + root.f_x), sign * last["lam"], last["tip"], evaluations


def uniform_inflow_bet(
    rotor: Rotor,
    conditions: Conditions | float,
    air_density: float | None = None,
    *,
    collective=None,
    thrust=None,
    thrust_coefficient=None,
    climb_rate=0.0,
    tip_loss: EffectiveRadiusTipLoss = "none",
    induced_power_factor: float = 1.0,
    on_invalid: InvalidMode = "raise",
) -> BladeElementResult:
    """Uniform-inflow blade element theory in hover and climb, Eqs. (2.1.14), (2.2.17)–(2.2.26), §2.3–2.4.

    Give exactly one operating variable; it broadcasts against ``climb_rate``.

    Parameters
    ----------
    rotor : Rotor
        Geometry; its airfoil's lift-curve slope and drag polynomial are used.
    conditions : Conditions
        Rotor speed Ω and air density ρ; the older call passes Ω [rad/s] here and ρ [kg/m^3] as ``air_density``.
    collective : array_like, optional
        Blade pitch at 0.75R, θ_0.75 [rad] (the notes' θ0 for an untwisted blade).
    thrust : array_like, optional
        Thrust T [N].
    thrust_coefficient : array_like, optional
        C_T = T/(ρA(ΩR)²) [-].
    climb_rate : array_like
        V_c [m/s], ≥ 0.
    tip_loss : {"none", "betz"}
        Tip-loss model, see :data:`rotor_engine.inflow.tip_loss.EFFECTIVE_RADIUS_MODELS`.
    induced_power_factor : float
        κ ≥ 1 on the induced power (FM keeps the ideal numerator, §2.2).
    on_invalid : {"raise", "flag"}
        A point outside validity raises :class:`OutsideValidityError` (default) or, with "flag", is computed
        anyway (its values meaningless) and listed in the result's ``failures``.

    A collective giving exactly zero thrust is valid (λ = λ_c, profile power only). In hover a collective whose
    blade pushes air upward (C_T < 0) is solved as the mirror image of the positive one: flow up through the
    disk, λ < 0, the same power; in climb it is outside this theory (the mirrored rotor descends).
    """
    conditions = as_conditions(conditions, air_density)
    air_density = conditions.air_density
    tip_speed = conditions.tip_speed(rotor.radius)
    given = [v is not None for v in (collective, thrust, thrust_coefficient)]
    if sum(given) != 1:
        raise RotorEngineError("give exactly one of collective, thrust, thrust_coefficient")
    if tip_loss not in TIP_LOSS_MODELS:
        raise RotorEngineError(f"unknown tip-loss model {tip_loss!r}", parameter="tip_loss")
    if induced_power_factor < 1:
        raise OutsideValidityError("induced power factor must be >= 1", parameter="induced_power_factor")
    climb_rate = as_float(climb_rate)
    require(climb_rate >= 0, OutsideValidityError, "uniform BET here covers hover and climb (climb_rate >= 0)",
            parameter="climb_rate")
    tip_model = TIP_LOSS_MODELS[tip_loss][0]
    whole_blade = rotor.moments
    iterations = 0
    failures: list = []
    check = validity_checker(on_invalid, failures)
    if collective is not None:
        collective, lam_c = broadcast(collective, climb_rate / tip_speed)
        blade = blade_thrust_without_inflow(rotor, collective, lam_c)
        check((blade >= 0) | (lam_c == 0), "collective", NEGATIVE_THRUST_IN_CLIMB)
        sign = np.where(blade < 0, -1.0, 1.0) if np.any(blade < 0) else 1.0
        ct, lam, tip, iterations = _solve_from_collective(rotor, collective, lam_c, tip_model, whole_blade, sign)
    else:
        given = np.asarray(thrust if thrust is not None else thrust_coefficient, dtype=float)
        ct = given / (air_density * rotor.disk_area * tip_speed**2) if thrust is not None else given  # T/(ρA(ΩR)²)
        name = "thrust" if thrust is not None else "thrust_coefficient"
        require(ct > 0, OutsideValidityError, "thrust must be positive", parameter=name)
        ct, lam_c = broadcast(ct, climb_rate / tip_speed)
        lam = momentum_inflow_ratio(ct, lam_c)
        tip = tip_model(ct, rotor.blade_count)
        thrusting = whole_blade if tip_loss == "none" else blade_moments(rotor, tip)
        collective = _collective_from_ct(rotor, ct, lam, thrusting)
        check(np.abs(collective) <= MAX_COLLECTIVE, name, COLLECTIVE_BEYOND_LIMIT)
    check(tip > rotor.root_cutout, "tip_loss", BETZ_INSIDE_CUTOUT)
    return _performance(rotor, ct, lam, lam_c, collective, tip, air_density, tip_speed, induced_power_factor,
                        iterations, whole_blade, tuple(failures))


def validity_checker(on_invalid: InvalidMode, failures: list):
    """A validity check that raises (``on_invalid="raise"``) or records ``(parameter, reason, invalid mask)``."""
    if on_invalid not in ("raise", "flag"):
        raise RotorEngineError(f"on_invalid must be 'raise' or 'flag', not {on_invalid!r}", parameter="on_invalid")

    def check(holds, parameter: str, reason: str, error=OutsideValidityError) -> None:
        if on_invalid == "raise":
            require(holds, error, reason, parameter=parameter)
        elif not np.all(holds):
            failures.append((parameter, reason, ~np.asarray(holds, dtype=bool), error))

    return check


def mean_stall_warnings(rotor: Rotor, mean_alpha) -> list[str]:
    """Warning when the mean angle of attack [rad] passes the airfoil's stall angle (uniform-inflow BET)."""
    stall = rotor.airfoil.stall_angle
    if stall is not None and np.any(mean_alpha > stall):
        return ["mean angle of attack exceeds the stall angle at some points: linear lift is invalid"]
    return []


def _performance(rotor, ct, lam, lam_c, collective, tip, air_density, tip_speed, kappa, iterations, whole_blade,
                 failures=()):
    """Torque, power, FM and dimensional results from the solved C_T and λ, Eqs. (2.2.17)–(2.2.26)."""
    a = rotor.airfoil.lift_curve_slope
    sigma = rotor.solidity
    # ᾱ giving the same C_T with uniform lift, §2.2 (measured from zero lift, so plus α0)
    mean_alpha = 6.0 * ct / (sigma * a) + zero_lift_angle(rotor.airfoil)
    cd0 = section_drag_coefficient(rotor.airfoil, mean_alpha, None, 0.75)  # Eq. (2.2.27), the 0.75R section
    cq0 = 0.5 * cd0 * whole_blade.s3  # (1/2)∫σ C_d0 x³ dx: σC_d0/8 for x0 = 0, Eq. (2.2.17)
    lam_i = lam - lam_c
    cqi = kappa * lam_i * ct  # induced torque λ_i C_T (2.2.18), times κ
    cqc = lam_c * ct  # climb torque
    cq = cqi + cqc + cq0  # Eq. (2.2.17); C_P = C_Q, Eq. (2.2.20)
    warnings = mean_stall_warnings(rotor, mean_alpha)
    return BladeElementResult(
        thrust_coefficient=ct,
        torque_coefficient=cq,
        power_coefficient=cq,
        inflow_ratio=lam,
        climb_inflow_ratio=lam_c,
        collective=collective,
        tip_loss_factor=tip,
        ct_over_sigma=ct / sigma,
        mean_lift_coefficient=6.0 * ct / sigma,
        mean_angle_of_attack=mean_alpha,
        profile_drag_coefficient=cd0,
        figure_of_merit=lam * ct / cq,  # Eq. (2.2.26) in hover: (C_T^1.5/√2)/C_Q
        induced_velocity=lam_i * tip_speed,
        **dimensional_totals(ct, cq, cqi, cq0, cqc, air_density, rotor.radius, tip_speed),
        solidity=sigma,
        iterations=iterations,
        warnings=tuple(warnings),
        failures=failures,
    )
