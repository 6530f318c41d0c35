"""Blade element momentum theory in axial descent and vertical autorotation: §2.4–2.7 of the notes.

Signed convention throughout (``docs/physics/axial-flight.md``): V_c < 0 in descent, λ = (V_c + v)/(ΩR) positive
down through the disk, λ_c = V_c/(ΩR). Each annulus balances blade-element thrust against the
annulus ("local") version of an induced-velocity model of :mod:`rotor_engine.descent`:

    blade:     dC_T/dx = (σ/2) C_l(θ − λ/x) x²                                    (2.5.35)
    momentum:  dC_T/dx = 4 F x λ_h(x)²,  λ = λ_c + λ_h f(λ_c/λ_h)                    (2.5.36–2.5.37)

with λ_h(x) the annulus's own hover inflow (so that dC_T = 4Fλ_h² x dx in hover), X = λ_c/λ_h its
climb ratio and f the model's v/v_h curve. Where momentum holds the curve is momentum itself, and the
balance reduces to the signed annulus momentum thrust 4F|λ|(λ − λ_c)x of :mod:`rotor_engine.bemt`:
4Fxλ_i(λ_c + λ_i) in climb (Eq. 2.5.51), 4Fxλ_i(|λ_c| − λ_i) in the windmill brake (X ≤ −2,
Eqs. 2.5.48, 2.5.52). In −2 < X < 0 the empirical curve replaces momentum (vortex ring, turbulent wake).

Rules this module chooses (the notes leave them open):

* **Unknown and branches.** Per station the unknown is the point on the model's curve. Stations are
  searched in increasing λ_h, segment by segment: the windmill-brake branch (parameter λ, so the
  square-root end of Eq. 2.5.52 at X = −2 costs no accuracy), then each empirical piece (parameter
  λ_h); the first segment whose ends bracket a sign change of blade − momentum thrust is refined by a
  vectorised Illinois iteration. This is the *smallest-λ_h* (deepest-windmill) root: where Johnson's
  cubic folds back at X = −2 (0.998 vs 1) and two equilibria coexist, the windmill-brake one is taken.
* **Jumps in the curve are bridged.** Where the curve jumps (Johnson's quartic at X = −2: 1 → 1.176;
  Johnson's cubic at X = −1) and the blade thrust falls inside the jump, no point of the curve balances
  the annulus. The station is then put *on the jump*: λ_h is the breakpoint's (X = breakpoint), and λ
  is the value between the two branch limits that balances the thrust (the jump closed by a vertical
  segment). The station is flagged ``on_jump`` and ``momentum_valid`` False. This keeps every station,
  hence C_T and C_Q, continuous in λ_c, which the autorotation search needs. (The cubic's fold at
  X = −2 goes the other way and cannot be bridged: a station crossing it jumps, by ≈ 3e-4 |λ_c| in λ.)
* **Reversed thrust.** A station whose blade thrust without induced flow, (σ/2)C_l(θ − λ_c/x)x², is
  negative (e.g. negatively pitched tips) pushes air the other way; it is solved in its own frame, by
  the mirror image of the same physics: the signed balance (σ/2)C_l x² = 4F|λ|(λ − λ_c)x with λ < λ_c.
  In descent (λ_c ≤ 0) that is exactly climb momentum of the mirrored annulus, 4Fxλ_i(|λ_c| − λ_i) = dC_T
  with λ_i < 0 and λ_h from |dC_T| (valid). In climb (λ_c > 0) it is the continuation
  :func:`rotor_engine.bemt.bemt` uses (same roots), so that for V_c ≥ 0 this module *is* ``bemt``;
  momentum is valid there only on the mirrored windmill-brake branch (λ_c/2 ≤ λ ≤ λ_c).
* **Tip loss off the momentum branches.** Where momentum holds, F is Prandtl's with the local |φ| = |λ|/x
  (§2.4), as in ``bemt``. On the empirical pieces and on bridges F is evaluated at the annulus's hover
  inflow angle λ_h/x instead. Reason: in the turbulent wake the net inflow λ passes through zero, where
  Prandtl's F(|φ|) → 1; with the local |φ| the momentum thrust 4F(λ)xλ_h² is not monotone in λ_h near
  the tip, the balance folds (two roots), and tip stations jump by Δλ ≈ 0.03 as λ_c changes (seen as a
  1e-5 jump of C_Q that left 1 in 100 default autorotation points without a root). With F(λ_h) the
  momentum thrust rises monotonically with λ_h, and F is still continuous along the curve: |λ| = λ_h on
  the windmill-brake branch at X = −2 and λ = λ_h in hover.
* **Station states** are read in the annulus's own frame: X = ±λ_c/λ_h, net inflow λ/λ_h (sign flipped
  for reversed thrust), labels as :data:`rotor_engine.descent.FLIGHT_STATES`; bridged and empirical
  stations are vortex ring (net > 0) or turbulent wake (net ≤ 0).
* The disk's own flight state is that of x = V_c/v_h with v_h from the total C_T (descent's state logic).

Quadrature, station grids and tip-loss registry are :mod:`rotor_engine.axial.bemt`'s (midpoint rule over the
cells of :mod:`rotor_engine.numerics.grids`, :data:`~rotor_engine.inflow.tip_loss.TIP_LOSS_MODELS`). No root
loss and no Mach number here (the airfoil receives ``mach=None``).

Validity: small angles; momentum theory only where ``momentum_valid``; the empirical curves are disk
fits applied annulus by annulus (the usual BEMT extension, not a validated local model); the vortex ring
is unsteady. Upflow (λ < 0) is the normal windmill-brake state in descent and is only flagged.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rotor_engine.axial.bemt import FailureMode, SpanwiseLoads, check_failure_mode
from rotor_engine.conditions import Conditions, as_conditions
from rotor_engine.errors import (
    ConvergenceError,
    NoSolutionError,
    OutsideValidityError,
    RotorEngineError,
    offending_indices,
    require,
)
from rotor_engine.inflow.induced_velocity import (
    DEFAULT_MODEL,
    FLIGHT_STATES,
    MOMENTUM_CLIMB,
    MOMENTUM_WINDMILL_BRAKE,
    TURBULENT_WAKE_MARGIN,
    InducedVelocityModel,
    InducedVelocityModelName,
    get_induced_velocity_model,
    induced_velocity_ratio,
)
from rotor_engine.inflow.momentum import dimensional_totals
from rotor_engine.inflow.tip_loss import TIP_LOSS_MODELS, AnnulusTipLoss, prandtl
from rotor_engine.numerics.grids import StationSpacing, is_count, station_grid
from rotor_engine.numerics.roots import illinois
from rotor_engine.rotor import Rotor

#: Floor on |λ| in the tip-loss exponent and on λ_h in ratios, so nothing divides by zero [-].
_TINY = 1e-12
#: Largest number of bracket doublings per station before it is declared unbracketed.
MAX_EXPANSIONS = 60
#: Branch label of a station put on a jump of the model's curve (see the module docstring).
JUMP_BRIDGE = "jump_bridge"
#: Branch label of a reversed-thrust station in climb off the mirrored windmill-brake branch (bemt's rule).
MOMENTUM_CONTINUED = "momentum_continued"
#: First trial climb inflow ratio of the autorotation bracket, doubled until C_Q < 0 [-].
AUTOROTATION_FIRST_TRIAL = -0.02
#: Deepest descent searched for autorotation by default, λ_c = V_c/(ΩR) [-] (|V_c| = ΩR).
MAX_DESCENT_INFLOW = 1.0
#: Bracket width in λ_c at which the autorotation search stops if C_Q has not reached its tolerance [-].
CLIMB_INFLOW_RESOLUTION = 1e-15

# segment kinds of the station search (internal)
_MOMENTUM, _BRIDGE, _PIECE = 0, 1, 2
# flight-state codes, indices into FLIGHT_STATES
_NW, _VR, _TW, _WB = (FLIGHT_STATES.index(s) for s in
                      ("normal_working", "vortex_ring", "turbulent_wake", "windmill_brake"))


@dataclass(frozen=True)
class BemtDescentStations(SpanwiseLoads):
    """:class:`~rotor_engine.bemt.SpanwiseLoads` in axial descent (φ signed; F is Prandtl's with |φ|, §2.4;
    dC_Q/dx < 0 where the section drives the rotor), plus each annulus's state on the induced-velocity curve.

    Attributes
    ----------
    negative_inflow : ndarray of bool
        λ < 0: upflow through the annulus (normal in the windmill brake state).
    thrust_reversed : ndarray of bool
        The blade thrust without induced flow is negative: the station is solved in its mirrored frame.
    local_hover_inflow : ndarray
        λ_h(x) of the annulus's point on the curve, √(|dC_T/dx|/(4Fx)) where balanced [-].
    local_climb_ratio : ndarray
        X = λ_c/λ_h in the annulus's own frame (sign flipped where thrust_reversed) [-]; large (≈ λ_c/1e-12)
        at unloaded stations.
    local_induced_velocity_ratio : ndarray
        f = v/v_h of the annulus in its own frame [-].
    flight_state : ndarray of str
        Local state, one of :data:`rotor_engine.descent.FLIGHT_STATES` (own frame).
    branch : ndarray of str
        Which relation closed the station: "momentum_climb", "momentum_windmill_brake", the model's
        piece label (e.g. "johnson_quartic"), "jump_bridge" or "momentum_continued".
    momentum_valid : ndarray of bool
        Momentum theory holds at the station (own-frame climb, or the physical windmill-brake branch).
    on_jump : ndarray of bool
        The station sits on a jump of the model's curve (bridged, see the module docstring).
    converged : ndarray of bool
        The station's bracket reached ``tolerance`` in λ.
    residual : ndarray
        |blade − momentum| annulus thrust at the returned λ [-] (dC_T/dx units).
    """

    negative_inflow: np.ndarray
    thrust_reversed: np.ndarray
    local_hover_inflow: np.ndarray
    local_climb_ratio: np.ndarray
    local_induced_velocity_ratio: np.ndarray
    flight_state: np.ndarray
    branch: np.ndarray
    momentum_valid: np.ndarray
    on_jump: np.ndarray
    converged: np.ndarray
    residual: np.ndarray


@dataclass(frozen=True)
class BemtDescentResult:
    """BEMT in any axial state, per operating point: 1-D arrays of length N unless stated.

    Coefficients [-] use the disk area and tip speed (US convention); C_P = C_Q, Eq. (2.2.20).

    Attributes
    ----------
    collective : ndarray
        Pitch at 0.75R, θ_0.75 [rad].
    climb_rate : ndarray
        V_c [m/s], signed (< 0 descent).
    climb_inflow_ratio : ndarray
        λ_c = V_c/(ΩR) [-].
    thrust_coefficient, torque_coefficient, power_coefficient : ndarray
        C_T = ∫dC_T, C_Q = ∫dC_Q, C_P = C_Q [-]; C_Q < 0 where the rotor takes power from the air.
    induced_power_coefficient : ndarray
        C_Pi = ∫(λ − λ_c) dC_T [-].
    climb_power_coefficient : ndarray
        C_Pc = λ_c C_T [-] (negative in descent).
    profile_power_coefficient : ndarray
        C_P0 = ∫(σ/2) C_d x³ dx [-]; C_P = C_Pi + C_Pc + C_P0.
    inflow_ratio : ndarray
        Disk-mean (area-weighted) λ̄ = 2∫λ x dx/(1 − x0²) [-].
    ct_over_sigma : ndarray
        C_T/σ with the thrust-weighted solidity [-].
    thrust [N], torque [N m], power, induced_power, climb_power, profile_power [W] : ndarray
        Dimensional totals.
    hover_induced_velocity : ndarray
        v_h = ΩR √(|C_T|/2) of the total thrust [m/s], Eq. (1.1.8).
    climb_ratio : ndarray
        Disk x = V_c/v_h (sign flipped when C_T < 0) [-].
    net_inflow_ratio : ndarray
        λ̄/√(|C_T|/2), the BEMT mean (V_c + v)/v_h [-].
    flight_state, branch : ndarray of str
        The disk's state and curve branch at x, from :func:`rotor_engine.descent.induced_velocity_ratio`.
    momentum_valid : ndarray of bool
        Momentum holds for the disk (x ≥ 0 or x ≤ −2).
    converged : ndarray of bool
        Every station met ``tolerance``.
    iterations : int
        Iterations used (bracket expansions plus Illinois steps, the largest over the points).
    residual : ndarray
        Largest station residual |blade − momentum| [-] (dC_T/dx units).
    stations : BemtDescentStations
        Spanwise distributions, shape (N, n).
    solidity : float
        Thrust-weighted solidity σ [-].
    model : str
        Induced-velocity model (key of :data:`rotor_engine.descent.INDUCED_VELOCITY_MODELS`).
    tip_loss : str
        Tip-loss model (key of :data:`rotor_engine.inflow.tip_loss.TIP_LOSS_MODELS`).
    warnings : tuple of str
        Where the answer leaves momentum theory or the model's validity, naming the points.
    """

    collective: np.ndarray
    climb_rate: np.ndarray
    climb_inflow_ratio: np.ndarray
    thrust_coefficient: np.ndarray
    torque_coefficient: np.ndarray
    power_coefficient: np.ndarray
    induced_power_coefficient: np.ndarray
    climb_power_coefficient: np.ndarray
    profile_power_coefficient: np.ndarray
    inflow_ratio: np.ndarray
    ct_over_sigma: np.ndarray
    thrust: np.ndarray
    torque: np.ndarray
    power: np.ndarray
    induced_power: np.ndarray
    climb_power: np.ndarray
    profile_power: np.ndarray
    hover_induced_velocity: np.ndarray
    climb_ratio: np.ndarray
    net_inflow_ratio: np.ndarray
    flight_state: np.ndarray
    branch: np.ndarray
    momentum_valid: np.ndarray
    converged: np.ndarray
    iterations: int
    residual: np.ndarray
    stations: BemtDescentStations
    solidity: float
    model: str
    tip_loss: str
    warnings: tuple[str, ...]
    failures: tuple = ()


# --------------------------------------------------------------------------------------------------
# Set-up
# --------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class _Context:
    """Everything about a call that does not depend on the operating point (internal)."""

    rotor: Rotor
    record: InducedVelocityModel
    x: np.ndarray  # (n,) station midpoints
    weight: np.ndarray  # (n,) cell widths
    sigma: np.ndarray  # (n,) local solidity
    twist_offset: np.ndarray  # (n,) θ(x) − θ_0.75
    k_tip: np.ndarray | None  # (n,) (b/2)(1 − x), None without tip loss
    tolerance: float
    max_iterations: int
    tip_loss: str
    solidity: float


def _section(method, airfoil, alpha, x):
    """Call a section-coefficient method at ``alpha`` [rad]; ``x`` [-] only for airfoils declaring
    ``spanwise = True`` (coefficients varying along the blade), so (alpha, mach) airfoils still work."""
    if getattr(airfoil, "spanwise", False):
        return np.asarray(method(alpha, None, x), dtype=float)
    return np.asarray(method(alpha, None), dtype=float)


def _context(rotor, model, stations, spacing, tip_loss, tolerance, max_iterations) -> _Context:
    record = get_induced_velocity_model(model)
    grid = station_grid(rotor, stations, spacing)
    if tip_loss not in TIP_LOSS_MODELS:
        raise RotorEngineError(f"unknown tip-loss model {tip_loss!r}; use one of {sorted(TIP_LOSS_MODELS)}",
                               parameter="tip_loss")
    if not (np.isfinite(tolerance) and tolerance > 0):
        raise OutsideValidityError("tolerance must be positive", parameter="tolerance")
    if not is_count(max_iterations, 1):
        raise OutsideValidityError("max_iterations must be a positive integer", parameter="max_iterations")
    tip_model = TIP_LOSS_MODELS[tip_loss][0]
    x = grid.x
    return _Context(
        rotor=rotor, record=record, x=x, weight=grid.weight, sigma=grid.local_solidity,
        twist_offset=grid.pitch_offset,
        k_tip=None if tip_model is None else np.asarray(tip_model(x, rotor.blade_count), dtype=float),
        tolerance=float(tolerance), max_iterations=int(max_iterations), tip_loss=tip_loss,
        solidity=float(rotor.solidity),
    )


# --------------------------------------------------------------------------------------------------
# The station solver
# --------------------------------------------------------------------------------------------------


class _Stations:
    """Per-solve arrays of shape (N, n) and the annulus residual (internal)."""

    def __init__(self, ctx: _Context, collective, lam_c):
        shape = (collective.shape[0], ctx.x.shape[0])
        self.ctx = ctx
        self.shape = shape
        self.x = np.broadcast_to(ctx.x, shape)
        self.sigma = np.broadcast_to(ctx.sigma, shape)
        self.theta = collective[:, None] + ctx.twist_offset  # θ(x) = θ_0.75 + twist(x) − twist(0.75)
        self.lc = np.ascontiguousarray(np.broadcast_to(lam_c[:, None], shape))
        self.k_tip = None if ctx.k_tip is None else np.broadcast_to(ctx.k_tip, shape)
        self.half_sigma_x2 = 0.5 * self.sigma * self.x * self.x
        self.pieces = ctx.record.pieces
        # per-station segment descriptors, set by the bracket search
        self.kind = np.zeros(shape, dtype=np.int8)
        self.piece = np.zeros(shape, dtype=np.int8)
        self.mu_fixed = np.zeros(shape)

    def blade(self, lam):
        """Blade-element thrust dC_T/dx = (σ/2) C_l(θ − λ/x) x², Eq. (2.5.35) nondimensional."""
        airfoil = self.ctx.rotor.airfoil
        return self.half_sigma_x2 * _section(airfoil.lift_coefficient, airfoil, self.theta - lam / self.x, self.x)

    def loss(self, lam):
        """Prandtl's F with f = (b/2)(1 − x)/|λ| = (b/2)(1 − x)/(x|φ|), §2.4."""
        return np.ones(self.shape) if self.k_tip is None else prandtl(self.k_tip, lam)

    def piece_inflow(self, mu, piece=None):
        """λ = λ_c + λ_h f_k(λ_c/λ_h) on the empirical piece k of each station (or the given piece)."""
        x_ratio = self.lc / mu
        if piece is not None:
            f = self.pieces[piece].function(x_ratio)
        elif len(self.pieces) == 1:
            f = self.pieces[0].function(x_ratio)
        else:
            f = np.select([self.piece == k for k in range(len(self.pieces))],
                          [p.function(x_ratio) for p in self.pieces])
        return self.lc + mu * f  # λ = λ_c + λ_h v/v_h, §2.5.3 applied to the annulus

    def evaluate(self, t, kind=None, piece=None, mu_fixed=None):
        """λ and the residual blade − momentum thrust at parameter t of each station's segment.

        Momentum segments (t = λ): momentum thrust 4F|λ|(λ − λ_c)x, Eq. (2.5.37) signed (climb,
        windmill brake, reversed thrust). Bridges (t = λ, λ_h fixed at a breakpoint) and empirical pieces
        (t = λ_h): 4F x λ_h².
        """
        kind = self.kind if kind is None else kind
        mu_fixed = self.mu_fixed if mu_fixed is None else mu_fixed
        lam = t
        is_piece = kind == _PIECE
        if is_piece.any():
            mu = np.where(is_piece, t, 1.0)
            lam = np.where(is_piece, self.piece_inflow(mu, piece), t)
        momentum = kind == _MOMENTUM
        mu = np.where(kind == _BRIDGE, mu_fixed, t)  # λ_h on bridges and pieces
        q = np.where(momentum, np.abs(lam) * (lam - self.lc), mu * mu)  # Eq. (2.5.37) signed; λ_h²
        loss = self.loss(np.where(momentum, lam, mu))  # F at |φ| = |λ|/x, or at λ_h/x off momentum
        residual = self.blade(lam) - 4.0 * loss * self.x * q  # blade − momentum
        return lam, residual


def _search_brackets(st: _Stations):
    """Choose each station's segment and a bracket [a, b] with opposite residual signs (internal).

    Returns a, fa, λ(a), b, fb, λ(b), unbracketed mask, expansions used, and the thrust sign mask.
    """
    lc = st.lc
    shape = st.shape
    b0 = st.blade(lc)  # thrust with no induced flow: the residual at λ = λ_c on every branch
    positive = b0 >= 0.0
    descending = lc < 0.0
    a, fa, b, fb = lc.copy(), b0.copy(), lc.copy(), b0.copy()
    lam_a, lam_b = lc.copy(), lc.copy()
    expand = np.zeros(shape, dtype=bool)
    direction = np.ones(shape)
    step = np.zeros(shape)

    # climb and hover, positive thrust: climb momentum above λ_c, bracket grown upward
    up = positive & ~descending & (b0 > 0.0)
    expand |= up
    step = np.where(up, 1.5 * np.sqrt(np.maximum(b0, 0.0) / (4.0 * st.x)) + _TINY, step)

    # reversed thrust: the signed balance below λ_c (bemt's brackets in climb)
    reversed_ = ~positive
    if reversed_.any():
        climbing = reversed_ & (lc > 0.0)
        b_zero = st.blade(np.zeros(shape)) if climbing.any() else np.zeros(shape)
        between = climbing & (b_zero >= 0.0)  # root in [0, λ_c]
        a = np.where(between, 0.0, a)
        fa = np.where(between, b_zero, fa)
        lam_a = np.where(between, 0.0, lam_a)
        below = reversed_ & ~between  # root below min(λ_c, 0): grow the bracket downward
        top = np.where(climbing, 0.0, lc)
        b = np.where(below, top, b)
        fb = np.where(below, np.where(climbing, b_zero, b0), fb)
        lam_b = np.where(below, top, lam_b)
        a = np.where(below, top, a)
        fa = np.where(below, fb, fa)
        lam_a = np.where(below, top, lam_a)
        expand |= below
        direction = np.where(below, -1.0, direction)
        step = np.where(below, 1.5 * np.sqrt(np.abs(fb) / (4.0 * st.x)) + _TINY, step)

    # descent, positive thrust: windmill brake, bridge, piece, bridge, piece, ... in increasing λ_h
    todo = positive & descending & (b0 > 0.0)
    if todo.any():
        pieces = st.pieces
        lc_safe = np.where(descending, lc, -1.0)
        mom = np.full(shape, _MOMENTUM, dtype=np.int8)
        # nodes (λ, λ_h, residual) along the curve: λ_c; the windmill-brake end λ_c/2 at X = −2
        nodes = [(lc, np.zeros(shape), b0)]
        half = 0.5 * lc
        nodes.append((half, -half, st.evaluate(half, mom)[1]))
        kind_piece = np.full(shape, _PIECE, dtype=np.int8)
        for k, p in enumerate(pieces):
            mu_lo = lc_safe / p.lower  # X = lower end of the piece
            lam_lo, r_lo = st.evaluate(mu_lo, kind_piece, k)
            nodes.append((lam_lo, mu_lo, r_lo))
            if k < len(pieces) - 1:
                mu_hi = lc_safe / p.upper
                lam_hi, r_hi = st.evaluate(mu_hi, kind_piece, k)
                nodes.append((lam_hi, mu_hi, r_hi))
        chosen = ~todo
        for j in range(1, len(nodes)):  # loop over the model's segments, not over points
            hit = ~chosen & (nodes[j][2] <= 0.0)
            if not hit.any():
                continue
            if j == 1:
                seg_kind, piece, use_mu = _MOMENTUM, 0, False
            elif j % 2 == 0:  # node j − 1 ends a branch, node j starts the next: a bridge
                seg_kind, piece, use_mu = _BRIDGE, 0, False
            else:
                seg_kind, piece, use_mu = _PIECE, (j - 3) // 2, True
            (l0, m0, r0), (l1, m1, r1) = nodes[j - 1], nodes[j]
            st.kind[hit] = seg_kind
            st.piece[hit] = piece
            if seg_kind == _BRIDGE:
                st.mu_fixed[hit] = m1[hit]
            a = np.where(hit, m0 if use_mu else l0, a)
            b = np.where(hit, m1 if use_mu else l1, b)
            fa, fb = np.where(hit, r0, fa), np.where(hit, r1, fb)
            lam_a, lam_b = np.where(hit, l0, lam_a), np.where(hit, l1, lam_b)
            chosen |= hit
        last = ~chosen  # the last piece, toward X → 0: bracket grown upward in λ_h
        if last.any():
            l0, m0, r0 = nodes[-1]
            st.kind[last] = _PIECE
            st.piece[last] = len(pieces) - 1
            a, fa, lam_a = np.where(last, m0, a), np.where(last, r0, fa), np.where(last, l0, lam_a)
            b, fb, lam_b = np.where(last, a, b), np.where(last, fa, fb), np.where(last, lam_a, lam_b)
            expand |= last
            step = np.where(last, np.maximum(m0, np.sqrt(np.maximum(b0, 0.0) / (4.0 * st.x))), step)

    # grow the open brackets: λ (or λ_h) = start ± step·2^k until the residual changes sign
    expansions = 0
    active = expand.copy()
    upward = direction > 0
    t = np.where(upward, a, b) + direction * step
    while active.any() and expansions < MAX_EXPANSIONS:
        expansions += 1
        lam_t, r_t = st.evaluate(t)
        found = active & np.where(upward, r_t <= 0.0, r_t >= 0.0)
        keep = active & ~found  # the sign is still the start's: this point narrows the bracket
        move_b = (found & upward) | (keep & ~upward)
        move_a = (found & ~upward) | (keep & upward)
        b, fb, lam_b = np.where(move_b, t, b), np.where(move_b, r_t, fb), np.where(move_b, lam_t, lam_b)
        a, fa, lam_a = np.where(move_a, t, a), np.where(move_a, r_t, fa), np.where(move_a, lam_t, lam_a)
        active &= ~found
        step = np.where(active, 2.0 * step, step)
        t = np.where(active, t + direction * step, t)
    return a, fa, lam_a, b, fb, lam_b, active, expansions, positive


def _solve(ctx: _Context, collective, lam_c):
    """Station inflow and totals for 1-D ``collective`` [rad] and ``lam_c`` [-] (internal, no checks)."""
    st = _Stations(ctx, collective, lam_c)
    a, fa, lam_a, b, fb, lam_b, unbracketed, expansions, positive = _search_brackets(st)
    root = illinois(lambda t: st.evaluate(t)[::-1], a, b, fa, fb, xtol=ctx.tolerance,
                    max_iterations=ctx.max_iterations, active=~unbracketed, safeguard=3, least_step=True,
                    answer="closest", y_bracket=(lam_a, lam_b))
    raw = _distribution(st, root.y, root.x, root.residual, root.converged, positive,
                        root.iterations + expansions, unbracketed)
    return {**raw, "collective": collective}


def _distribution(st: _Stations, lam, t, residual, converged, positive, iterations, unbracketed):
    """Section quantities, labels and totals from the solved inflow (internal)."""
    ctx = st.ctx
    x, lc, w = st.x, st.lc, ctx.weight
    airfoil = ctx.rotor.airfoil
    phi = lam / x  # small-angle inflow angle, signed, §2.5
    alpha = st.theta - phi
    cl = _section(airfoil.lift_coefficient, airfoil, alpha, x)
    cd = _section(airfoil.drag_coefficient, airfoil, alpha, x)
    dct = st.half_sigma_x2 * cl  # dC_T/dx = (σ/2) C_l x², Eq. (2.5.35)
    dcq0 = st.half_sigma_x2 * x * cd  # profile part (σ/2) C_d x³
    dcq = dct * lam + dcq0  # dC_Q/dx = (σ/2)(φ C_l + C_d) x³ with φ x³ = λ x², §2.5
    kind = st.kind
    mu = np.where(kind == _MOMENTUM, np.sqrt(np.abs(lam) * np.abs(lam - lc)),
                  np.where(kind == _BRIDGE, st.mu_fixed, t))
    F = st.loss(np.where(kind == _MOMENTUM, lam, mu))  # as in _Stations.evaluate
    sign = np.where(positive, 1.0, -1.0)
    mu_safe = np.maximum(mu, _TINY)
    local_x = sign * lc / mu_safe  # the annulus's own X = λ_c/λ_h
    local_f = sign * (lam - lc) / mu_safe  # own-frame v/v_h
    local_net = sign * lam / mu_safe  # own-frame (V_c + v)/v_h
    descending = lc < 0.0
    climb = (positive & ~descending) | (~positive & (lc <= 0.0))
    windmill = (positive & descending & (kind == _MOMENTUM)) | (~positive & (lc > 0.0) & (lam >= 0.5 * lc))
    continued = ~positive & (lc > 0.0) & ~windmill
    state = np.where(local_net <= TURBULENT_WAKE_MARGIN, _TW, _VR)
    state = np.where(climb, _NW, np.where(windmill, _WB, state))
    pieces = ctx.record.pieces
    labels = (MOMENTUM_CLIMB, MOMENTUM_WINDMILL_BRAKE, JUMP_BRIDGE, MOMENTUM_CONTINUED, *(p.branch for p in pieces))
    code = np.where(kind == _BRIDGE, 2, 4 + st.piece)
    code = np.where(climb, 0, np.where(windmill, 1, np.where(continued, 3, code)))
    stall = getattr(airfoil, "stall_angle", None)
    stalled = alpha > stall if stall is not None else np.zeros(alpha.shape, dtype=bool)
    stations = BemtDescentStations(
        x=np.ascontiguousarray(x), weight=np.broadcast_to(w, x.shape), pitch=st.theta,
        local_solidity=np.ascontiguousarray(st.sigma), inflow_ratio=lam, inflow_angle=phi,
        angle_of_attack=alpha, lift_coefficient=cl, drag_coefficient=cd, tip_loss_factor=F,
        dct_dx=dct, dcq_dx=dcq, stalled=stalled, negative_inflow=lam < 0.0, thrust_reversed=~positive,
        local_hover_inflow=mu, local_climb_ratio=local_x, local_induced_velocity_ratio=local_f,
        flight_state=np.asarray(FLIGHT_STATES)[state], branch=np.asarray(labels)[code],
        momentum_valid=climb | windmill, on_jump=kind == _BRIDGE, converged=converged, residual=residual,
    )
    lam_c = lc[:, 0]
    ct = dct @ w
    return dict(
        stations=stations, lam_c=lam_c, ct=ct, cq=dcq @ w, cpi=((lam - lc) * dct) @ w, cpc=lam_c * ct,
        cp0=dcq0 @ w, mean_inflow=2.0 * ((lam * x) @ w) / (1.0 - ctx.rotor.root_cutout**2),
        converged=converged.all(axis=1), residual=residual.max(axis=1), iterations=int(iterations),
        unbracketed=unbracketed,
    )


def _disk_state(ctx: _Context, raw):
    """The disk's x = V_c/v_h from the total C_T (own frame when C_T < 0) and its state, §2.5.3."""
    ct, lam_c = raw["ct"], raw["lam_c"]
    lam_h = np.sqrt(0.5 * np.abs(ct))  # Eq. (1.1.9)
    lam_h_safe = np.maximum(lam_h, _TINY)
    sign = np.where(ct >= 0.0, 1.0, -1.0)
    curve = induced_velocity_ratio(sign * lam_c / lam_h_safe, ctx.record.name)
    return lam_h, curve, raw["mean_inflow"] / lam_h_safe


def _station_warnings(ctx: _Context, raw) -> list[str]:
    s = raw["stations"]
    name = ctx.record.name
    out = []
    if not raw["converged"].all():
        out.append(f"inflow not converged at operating point(s) {offending_indices(~raw['converged'])}; "
                   "values are the last iterate")
    if raw["unbracketed"].any():
        out.append("no sign change of the annulus balance found at some stations of operating point(s) "
                   f"{offending_indices(raw['unbracketed'].any(axis=1))}")
    if s.on_jump.any():
        out.append(f"stations on the jump of the {name} curve at operating point(s) "
                   f"{offending_indices(s.on_jump.any(axis=1))}: their thrust falls between the curve's two "
                   "branches, the inflow there bridges the jump (on_jump) and matches neither")
    empirical = ~s.momentum_valid
    if empirical.any():
        out.append(f"stations in the vortex ring or turbulent wake state (momentum invalid, the {name} curve "
                   f"or a continuation closes them) at operating point(s) {offending_indices(empirical.any(axis=1))}")
    if s.thrust_reversed.any():
        out.append("stations with reversed (negative) thrust, solved in their mirrored frame, at operating "
                   f"point(s) {offending_indices(s.thrust_reversed.any(axis=1))}")
    # upflow at a reversed-thrust station is its mirror image's downflow, where momentum holds
    upflow_in_climb = s.negative_inflow & ~s.thrust_reversed & (raw["lam_c"] >= 0.0)[:, None]
    if upflow_in_climb.any():
        out.append("upflow through the disk (λ < 0) at stations in hover or climb at operating point(s) "
                   f"{offending_indices(upflow_in_climb.any(axis=1))}: momentum theory does not hold there")
    if s.stalled.any():
        out.append(f"stations above the stall angle at operating point(s) {offending_indices(s.stalled.any(axis=1))}")
    return out


# --------------------------------------------------------------------------------------------------
# BEMT in any axial state
# --------------------------------------------------------------------------------------------------


def _operating_points(collective, climb_rate, tip_speed, name: str = "collective"):
    collective = np.asarray(collective, dtype=float)
    climb_rate = np.asarray(climb_rate, dtype=float)
    try:
        collective, climb_rate = np.broadcast_arrays(collective, climb_rate)
    except ValueError:
        raise RotorEngineError(f"{name} and climb_rate do not broadcast together", parameter=name) from None
    if collective.ndim > 1:
        raise RotorEngineError(f"{name} and climb_rate must broadcast to a 1-D set of operating points",
                               parameter=name)
    collective, climb_rate = np.atleast_1d(collective).astype(float), np.atleast_1d(climb_rate).astype(float)
    require(np.isfinite(collective), OutsideValidityError, f"{name} must be finite", parameter=name)
    require(np.isfinite(climb_rate), OutsideValidityError, "climb rate must be finite", parameter="climb_rate")
    return collective, climb_rate, climb_rate / tip_speed


def bemt_descent(
    rotor: Rotor,
    conditions: Conditions | float,
    air_density: float | None = None,
    *,
    collective,
    climb_rate,
    model: InducedVelocityModelName = DEFAULT_MODEL,
    stations: int = 50,
    spacing: StationSpacing = "uniform",
    tip_loss: AnnulusTipLoss = "prandtl",
    tolerance: float = 1e-10,
    max_iterations: int = 100,
    on_failure: FailureMode = "raise",
) -> BemtDescentResult:
    """BEMT of a rotor in any axial state, climb to deep descent, §2.4–2.6 (Eqs. 2.5.35–2.5.37, 2.5.3).

    Each annulus balances blade-element thrust (σ/2)C_l(θ − λ/x)x² against the local version of the
    induced-velocity model: 4Fxλ_h², λ = λ_c + λ_h f(λ_c/λ_h), f the model's v/v_h curve (momentum at
    X ≥ 0 and X ≤ −2, the empirical fit between). The module docstring states the branch rule (smallest
    λ_h), how jumps of the curve are bridged and how reversed-thrust stations are solved.

    Parameters
    ----------
    rotor : Rotor
        Geometry and airfoil. θ(x) = rotor.pitch(collective, x), σ(x) = rotor.local_solidity(x).
    conditions : Conditions
        Rotor speed Ω and air density ρ (a speed of sound is not used: no Mach number here). The older call
        passes Ω [rad/s] here and ρ [kg/m^3] as ``air_density``.
    collective : array_like
        Pitch at 0.75R, θ_0.75 [rad]; scalar or 1-D, broadcast against ``climb_rate``.
    climb_rate : array_like
        V_c [m/s], signed (< 0 descent).
    model : str
        Key of :data:`rotor_engine.descent.INDUCED_VELOCITY_MODELS`.
    stations : int
        Number of spanwise cells n ≥ 4; the stations are their midpoints [-].
    spacing : {"uniform", "cosine"}
        Cell layout, see :data:`rotor_engine.numerics.grids.STATION_SPACINGS`.
    tip_loss : {"prandtl", "none"}
        Tip-loss model, see :data:`rotor_engine.inflow.tip_loss.TIP_LOSS_MODELS`.
    tolerance : float
        Convergence tolerance on the station inflow ratio λ (bracket width) [-].
    max_iterations : int
        Illinois iteration limit.
    on_failure : {"raise", "flag"}
        An unconverged point raises :class:`ConvergenceError` (default) or, with "flag", is returned
        with ``converged`` False, its (finite) last iterate and a warning.

    Returns
    -------
    BemtDescentResult
        Totals of shape (N,) and spanwise distributions of shape (N, n).

    Raises
    ------
    OutsideValidityError
        Bad conditions, stations, tolerance, non-finite inputs.
    RotorEngineError
        Unknown model, spacing or tip-loss name.
    ConvergenceError
        A station did not converge (``on_failure="raise"``).

    Notes
    -----
    For V_c ≥ 0 the balance is :func:`rotor_engine.bemt.bemt`'s, Eq. (2.5.37) with F, and so is the
    answer (to the solvers' tolerances). With ideal twist θ_t/x, constant chord and F = 1 every station
    has the same balance, so the inflow is uniform (Eq. 2.5.40) in descent too and equals the
    uniform-inflow BET of :func:`rotor_engine.descent.descent_bet` closed by the same curve.
    """
    check_failure_mode(on_failure)
    conditions = as_conditions(conditions, air_density)
    tip_speed = conditions.tip_speed(rotor.radius)
    ctx = _context(rotor, model, stations, spacing, tip_loss, tolerance, max_iterations)
    collective, climb_rate, lam_c = _operating_points(collective, climb_rate, tip_speed)
    return _result(ctx, climb_rate, _solve(ctx, collective, lam_c), conditions.air_density, tip_speed, on_failure)


def _result(ctx: _Context, climb_rate, raw, air_density: float, tip_speed: float, on_failure: FailureMode,
            failures: tuple = ()) -> BemtDescentResult:
    """Convergence check, disk state, warnings and the public result of a solve (internal)."""
    rotor = ctx.rotor
    collective = raw["collective"]
    lam_c = raw["lam_c"]
    converged = raw["converged"]
    if on_failure == "raise" and not converged.all():
        bad = offending_indices(~converged)
        raise ConvergenceError(
            f"BEMT descent inflow did not reach tolerance {ctx.tolerance:g} at operating point(s) {bad}",
            iterations=raw["iterations"], residual=float(np.max(raw["residual"][~converged])),
            parameter="collective", indices=bad)
    ct, cq = raw["ct"], raw["cq"]
    lam_h, curve, net = _disk_state(ctx, raw)
    warnings = _station_warnings(ctx, raw)
    if np.any(ct <= 0.0):
        warnings.append(f"total thrust not positive (C_T <= 0) at operating point(s) {offending_indices(ct <= 0.0)}: "
                        "the disk state is read in the reversed frame")
    if not curve.momentum_valid.all():
        warnings.append(f"the disk lies in the vortex ring or turbulent wake state at operating point(s) "
                        f"{offending_indices(~curve.momentum_valid)} (unsteady flow, momentum invalid)")
    return BemtDescentResult(
        collective=collective,
        climb_rate=climb_rate,
        climb_inflow_ratio=lam_c,
        thrust_coefficient=ct,
        torque_coefficient=cq,
        power_coefficient=cq,  # Eq. (2.2.20)
        induced_power_coefficient=raw["cpi"],
        climb_power_coefficient=raw["cpc"],
        profile_power_coefficient=raw["cp0"],
        inflow_ratio=raw["mean_inflow"],
        ct_over_sigma=ct / ctx.solidity,
        **dimensional_totals(ct, cq, raw["cpi"], raw["cp0"], raw["cpc"], air_density, rotor.radius,
                             tip_speed),
        hover_induced_velocity=lam_h * tip_speed,  # Eq. (1.1.8)
        climb_ratio=curve.climb_ratio,
        net_inflow_ratio=net,
        flight_state=curve.flight_state,
        branch=curve.branch,
        momentum_valid=curve.momentum_valid,
        converged=converged,
        iterations=raw["iterations"],
        residual=raw["residual"],
        stations=raw["stations"],
        solidity=ctx.solidity,
        model=ctx.record.name,
        tip_loss=ctx.tip_loss,
        warnings=tuple(warnings),
        failures=failures,
    )


#: Largest collective the descent trim searches [rad] (30°, as the climb trim), and its first probe's step [rad].
TRIM_MAX_COLLECTIVE = float(np.radians(30.0))
TRIM_PROBE = float(np.radians(2.0))


def trim_out_of_reach(max_collective: float) -> str:
    """Why a descent thrust target has no collective within ±max_collective [rad]."""
    return (f"target thrust coefficient out of reach in descent: no collective within ±{np.degrees(max_collective):g}° "
            "gives it")


def bemt_descent_trim(
    rotor: Rotor,
    conditions: Conditions | float,
    air_density: float | None = None,
    *,
    thrust_coefficient,
    climb_rate,
    model: InducedVelocityModelName = DEFAULT_MODEL,
    stations: int = 50,
    spacing: StationSpacing = "uniform",
    tip_loss: AnnulusTipLoss = "prandtl",
    tolerance: float = 1e-10,
    max_iterations: int = 100,
    max_collective: float = TRIM_MAX_COLLECTIVE,
    collective_tolerance: float = 1e-12,
    max_trim_iterations: int = 60,
    on_invalid: str = "raise",
) -> BemtDescentResult:
    """:func:`bemt_descent` trimmed to a thrust coefficient: the collective giving each target C_T > 0 [-] at its
    climb rate V_c [m/s] (signed), for all targets at once.

    C_T(θ_0.75) − C_T,target is solved by a bracketed Illinois iteration on the collective, as
    :func:`rotor_engine.axial.bemt.bemt_trim` does in climb. It starts from the uniform-inflow inverse
    θ_0.75 = 6C_T/(σa) + (3/2)λ, λ = λ_c + λ_h v(x)/v_h from the model's curve at x = λ_c/λ_h, λ_h = √(C_T/2)
    (§2.2, §2.5.3), and a probe 2° toward the root; when that does not bracket, the bracket extends to
    ±max_collective, and a target still outside is out of reach: :class:`NoSolutionError` (parameter
    "thrust_coefficient"), or with ``on_invalid="flag"`` listed in ``failures`` (its values then meaningless).
    The other parameters are :func:`bemt_descent`'s; the result is its result at the trimmed collective.
    """
    conditions = as_conditions(conditions, air_density)
    tip_speed = conditions.tip_speed(rotor.radius)
    ctx = _context(rotor, model, stations, spacing, tip_loss, tolerance, max_iterations)
    if not (np.isfinite(max_collective) and 0.0 < max_collective < 0.5 * np.pi):
        raise OutsideValidityError("max_collective must lie in (0, π/2) rad", parameter="max_collective")
    target, climb_rate, lam_c = _operating_points(thrust_coefficient, climb_rate, tip_speed, "thrust_coefficient")
    require(target > 0.0, NoSolutionError, "target thrust coefficient must be positive (C_T > 0)",
            parameter="thrust_coefficient")
    if on_invalid not in ("raise", "flag"):
        raise RotorEngineError(f"on_invalid must be 'raise' or 'flag', not {on_invalid!r}", parameter="on_invalid")
    last = {}

    def excess(theta):
        raw = _solve(ctx, theta, lam_c)
        last.update(theta=theta, raw=raw)
        return raw["ct"] - target

    top = np.full_like(target, max_collective)
    lam_h = np.sqrt(0.5 * target)  # Eq. (1.1.9)
    lam = lam_c + lam_h * induced_velocity_ratio(lam_c / lam_h, ctx.record.name).induced_velocity_ratio
    guess = np.clip(6.0 * target / (ctx.solidity * rotor.airfoil.lift_curve_slope) + 1.5 * lam, -top, top)
    f_guess = excess(guess)
    up = f_guess < 0.0  # C_T rises with the collective
    probe = np.clip(guess + np.where(up, TRIM_PROBE, -TRIM_PROBE), -top, top)
    f_probe = excess(probe)
    a, fa, b, fb = probe, f_probe, guess, f_guess
    open_ = (f_probe < 0.0) == up
    reachable = np.ones(target.shape, dtype=bool)
    failures = ()
    if open_.any():
        limit = np.where(up, top, -top)
        f_limit = excess(limit)
        reachable = ~open_ | np.where(up, f_limit >= 0.0, f_limit <= 0.0)
        if not reachable.all():
            reason = trim_out_of_reach(max_collective)
            if on_invalid == "raise":
                require(reachable, NoSolutionError, reason, parameter="thrust_coefficient")
            failures = (("thrust_coefficient", reason, ~reachable, NoSolutionError),)
        a, fa = np.where(open_, limit, a), np.where(open_, f_limit, fa)
        b, fb = np.where(open_, probe, b), np.where(open_, f_probe, fb)
    trim = illinois(excess, a, b, fa, fb, xtol=collective_tolerance, steptol=collective_tolerance,
                    max_iterations=int(max_trim_iterations), active=reachable)
    if not trim.converged[reachable].all():
        bad = offending_indices(reachable & ~trim.converged)
        raise ConvergenceError(f"collective trim in descent did not converge at operating point(s) {bad}",
                               iterations=int(max_trim_iterations), residual=float(np.max(trim.residual)),
                               parameter="thrust_coefficient", indices=bad)
    theta = trim.x
    raw = last["raw"] if np.array_equal(last["theta"], theta) else _solve(ctx, theta, lam_c)
    return _result(ctx, climb_rate, raw, conditions.air_density, tip_speed, "raise", failures)


def blade_thrust_without_inflow(rotor: Rotor, collective, climb_inflow_ratio, stations: int = 50,
                                spacing: StationSpacing = "uniform") -> np.ndarray:
    """Per point, the blade-element C_T with no induced flow, ∫(σ/2)C_l(θ − λ_c/x)x² dx on the station grid [-]:
    cheap (one section evaluation per station, no iteration). Its sign says whether the rotor pushes air down
    (positive), not at all (zero) or up (negative: in hover the mirror image of a thrusting rotor)."""
    ctx = _context(rotor, DEFAULT_MODEL, stations, spacing, "none", 1e-10, 1)
    collective, lam_c = np.broadcast_arrays(np.atleast_1d(np.asarray(collective, dtype=float)),
                                            np.atleast_1d(np.asarray(climb_inflow_ratio, dtype=float)))
    st = _Stations(ctx, np.ascontiguousarray(collective), np.ascontiguousarray(lam_c))
    return st.blade(st.lc) @ ctx.weight
