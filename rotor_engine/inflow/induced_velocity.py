"""Axial descent: the induced velocity over every axial flight state, §2.5.3, §2.6 and §2.6.1 of the notes.

Signed convention throughout (``docs/physics/axial-flight.md``): V_c > 0 in climb, V_c < 0 in descent, the induced
velocity v > 0 down through the disk, x = V_c/v_h. Momentum theory holds in the normal working state
(x ≥ 0, Eq. 2.5.51) and in the windmill brake state (x ≤ −2, Eqs. 2.5.48–2.5.52); between them
(−2 < x < 0) there is no established slipstream and an empirical curve from
:data:`INDUCED_VELOCITY_MODELS` gives v/v_h.

Flight-state labels (:data:`FLIGHT_STATES`), the same for every model:

* ``"normal_working"``: x ≥ 0 (climb and hover);
* ``"vortex_ring"``: −2 < x < 0 with a net downflow through the disk, x + v/v_h > 0 (power on);
* ``"turbulent_wake"``: −2 < x < 0 with a net upflow or none, x + v/v_h ≤ 0 (to 1e-12), i.e. from
  the model's ideal-autorotation point (x + v/v_h = 0, the notes' "flow state for ideal
  autorotation") down to x = −2: quartic −2 < x ≤ −1.821, Young −2 < x ≤ −1.75, cubic
  −2 < x ≤ −1.630;
* ``"windmill_brake"``: x ≤ −2 (|V_c| ≥ 2v_h, Eq. 2.5.50), where momentum holds again.

The boundary x = −2 belongs to the windmill brake state (momentum), x = 0 to the normal working state,
for every model, even where an empirical fit's own range is written as closed (−2 ≤ x ≤ 0).

Also here: the dimensional reference descent rates (Eqs. 2.5.50, 2.6.60, 2.6.61), the inverse of the
curve for partial-power descent (Eqs. 2.6.58–2.6.59), uniform-inflow blade element theory in descent
(§2.6) and the vertical-flight envelope at constant weight.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal

import numpy as np
from scipy.optimize import brentq

from rotor_engine.conditions import as_conditions
from rotor_engine.errors import OutsideValidityError, RotorEngineError, require
from rotor_engine.inflow.momentum import (
    MomentumResult,
    climb_induced_velocity_ratio,
    disk_performance,
    hover_induced_velocity,
)

#: Climb ratio x = V_c/v_h at and below which windmill-brake momentum holds, Eq. (2.5.50) [-].
WINDMILL_BRAKE_LIMIT = -2.0
#: The notes' turbulent-wake (power-off) descent rate over v_h, Eq. (2.6.60) [-].
TURBULENT_WAKE_DESCENT_RATIO = 1.72
#: The notes' parachute drag coefficient, Eq. (2.6.61) [-].
PARACHUTE_DRAG_COEFFICIENT = 1.4
#: Flight-state labels, see the module docstring for their boundaries.
FLIGHT_STATES = ("normal_working", "vortex_ring", "turbulent_wake", "windmill_brake")
#: Branch labels of the two momentum branches (the empirical branches carry their model's name).
MOMENTUM_CLIMB = "momentum_climb"
MOMENTUM_WINDMILL_BRAKE = "momentum_windmill_brake"
#: Branch label of the climb formula continued into the vortex ring state (momentum invalid there).
MOMENTUM_CLIMB_EXTENDED = "momentum_climb_extended"

InducedVelocityModelName = Literal["johnson_quartic", "young", "johnson_cubic"]

#: Sampling density of the curve when its inverse is searched for roots [samples per unit of x].
ROOT_SEARCH_DENSITY = 2000
#: Tolerance on x + v/v_h when a root is accepted, a plateau detected or a branch end snapped to [-].
NET_INFLOW_TOLERANCE = 1e-9
#: Bisection limit of the descent BET thrust solve.
BISECTION_MAX_ITERATIONS = 200
#: Accepted thrust-balance residual of the descent BET, relative to the thrust without induced flow [-].
#: Loose because the windmill-brake branch has a square-root singularity at x = −2: there the residual
#: converges only like the square root of the bracket (≈ 1e-8 at machine-precision brackets).
BALANCE_TOLERANCE = 1e-7


# --------------------------------------------------------------------------------------------------
# Momentum branches
# --------------------------------------------------------------------------------------------------


def windmill_brake_induced_velocity_ratio(climb_ratio):
    """Windmill-brake momentum induced velocity v/v_h for x = V_c/v_h ≤ −2, Eqs. (2.5.48), (2.5.52).

    v/v_h = −x/2 − √(x²/4 − 1), written cancellation- and overflow-free as
    1 / ((|x|/2)(1 + √(1 − 4/x²))). Equals 1 at x = −2 and tends to 1/|x| as x → −∞.

    Parameters
    ----------
    climb_ratio : array_like
        x = V_c/v_h [-], ≤ −2.

    Returns
    -------
    ndarray
        v/v_h [-].
    """
    x = np.asarray(climb_ratio, dtype=float)
    require(x <= WINDMILL_BRAKE_LIMIT, OutsideValidityError,
            "windmill-brake momentum holds for climb_ratio <= -2 (Eq. 2.5.50)", parameter="climb_ratio")
    return _windmill_brake(x)


def _windmill_brake(x):
    """Eq. (2.5.52) solved for v/v_h on the physical root, for x ≤ −2 (no check)."""
    half = 0.5 * np.abs(x)
    return 1.0 / (half * (1.0 + np.sqrt(1.0 - (1.0 / half) ** 2)))  # Eq. (2.5.52)


#: Beyond this climb ratio v/v_h = 1/x to double precision (the next term is 1/x³) [-].
_FAR_CLIMB = 1e8


def _climb(x):
    """Eq. (2.5.51) solved for v/v_h; the cubic model also uses it continued to −1 < x < 0.

    1/x beyond x = 1e8, where momentum's x² would overflow for absurd inputs.
    """
    near = climb_induced_velocity_ratio(np.minimum(x, _FAR_CLIMB))  # Eq. (2.5.51)
    return np.where(x > _FAR_CLIMB, 1.0 / np.maximum(x, _FAR_CLIMB), near)


# --------------------------------------------------------------------------------------------------
# Empirical curves of the vortex ring and turbulent wake states
# --------------------------------------------------------------------------------------------------

#: Johnson's quartic fit, v/v_h = κ + k1 x + k2 x² + k3 x³ + k4 x⁴ (κ, k1, …, k4).
JOHNSON_QUARTIC_COEFFICIENTS = (1.15, -1.125, -1.372, -1.718, -0.655)


def _johnson_quartic(x):
    kappa, k1, k2, k3, k4 = JOHNSON_QUARTIC_COEFFICIENTS
    return kappa + x * (k1 + x * (k2 + x * (k3 + x * k4)))  # Johnson (1980) via Leishman, §2.5.3


def _young_upper(x):
    return 1.0 - x  # Young (1978), −1.5 ≤ x ≤ 0, §2.5.3


def _young_lower(x):
    return 7.0 + 3.0 * x  # Young (1978), −2 ≤ x ≤ −1.5, §2.5.3


def _johnson_cubic(x):
    return x * (0.373 * x**2 - 1.991)  # Johnson's cubic, −2 ≤ x ≤ −1, §2.5.3


@dataclass(frozen=True)
class CurvePiece:
    """One smooth piece of a model's curve inside −2 < x < 0.

    The piece owns lower < x ≤ upper (its upper end, except x = 0, which belongs to momentum climb).
    ``function`` maps x [-] to v/v_h [-]; ``branch`` is the label reported for the points it gives.
    """

    lower: float
    upper: float
    function: Callable[[np.ndarray], np.ndarray]
    branch: str


@dataclass(frozen=True)
class ContinuityClaim:
    """Where a model claims to be continuous: at ``climb_ratio`` the jump in v/v_h is ≤ ``tolerance``.

    ``joins`` names what meets there (e.g. the windmill-brake branch). A tolerance above zero records
    the rounding of published coefficients (Johnson's cubic gives 0.998 at x = −2, not 1).
    """

    climb_ratio: float
    tolerance: float
    joins: str


@dataclass(frozen=True)
class InducedVelocityModel:
    """A model of v/v_h over every axial state: momentum outside −2 < x < 0, ``pieces`` inside.

    Attributes
    ----------
    name : str
        Registry key; also the branch label of its empirical points.
    pieces : tuple of CurvePiece
        Smooth pieces tiling −2 < x < 0 in increasing x.
    empirical_range : tuple of float
        Range of x over which the published fit was made [-].
    description, reference : str
        What the model is and where it comes from.
    continuity : tuple of ContinuityClaim
        Breakpoints where the model claims continuity (inside each piece it is smooth).
    autorotation_bracket : tuple of float
        Bracket of x containing the ideal-autorotation point x + v/v_h = 0 [-].
    """

    name: str
    pieces: tuple[CurvePiece, ...]
    empirical_range: tuple[float, float]
    description: str
    reference: str
    continuity: tuple[ContinuityClaim, ...]
    autorotation_bracket: tuple[float, float] = (-2.0, -1.0)

    def __post_init__(self) -> None:
        lowers = [p.lower for p in self.pieces]
        uppers = [p.upper for p in self.pieces]
        tiles = (bool(self.pieces) and lowers[0] == WINDMILL_BRAKE_LIMIT and uppers[-1] == 0.0
                 and lowers[1:] == uppers[:-1] and all(lo < hi for lo, hi in zip(lowers, uppers, strict=False)))
        if not tiles:
            raise RotorEngineError(f"pieces of model {self.name!r} must tile (-2, 0) in increasing x")

    @property
    def branches(self) -> tuple[str, ...]:
        """Branch labels by branch code: 0 momentum climb, 1 windmill brake, 2 + k piece k."""
        return (MOMENTUM_CLIMB, MOMENTUM_WINDMILL_BRAKE, *(p.branch for p in self.pieces))

    def branch_code(self, x: np.ndarray) -> np.ndarray:
        """Branch code (see :attr:`branches`) of each climb ratio x [-]."""
        interior = np.asarray([p.upper for p in self.pieces[:-1]])
        code = 2 + np.searchsorted(interior, x, side="left")  # a piece owns its upper end
        return np.where(x >= 0.0, 0, np.where(x <= WINDMILL_BRAKE_LIMIT, 1, code))

    def continuous_between(self, x_a, x_b) -> np.ndarray:
        """True where x_a and x_b lie on adjacent branches whose common breakpoint is claimed continuous."""
        n = len(self.pieces)
        order = lambda code: np.where(code == 1, 0, np.where(code == 0, n + 1, code - 1))  # noqa: E731
        oa, ob = order(self.branch_code(np.asarray(x_a))), order(self.branch_code(np.asarray(x_b)))
        edges = np.asarray([WINDMILL_BRAKE_LIMIT, *(p.upper for p in self.pieces)])  # edge i: order i | i+1
        claimed = np.isin(edges, [c.climb_ratio for c in self.continuity])
        return (np.abs(oa - ob) == 1) & claimed[np.minimum(np.minimum(oa, ob), n)]

    def ratio(self, climb_ratio) -> np.ndarray:
        """v/v_h [-] at x = V_c/v_h [-] (any real x): momentum where it holds, the pieces elsewhere."""
        x = np.asarray(climb_ratio, dtype=float)
        code = self.branch_code(x)
        functions = (_climb, _windmill_brake, *(p.function for p in self.pieces))
        out = np.empty(x.shape)
        for k, function in enumerate(functions):  # loop over the model's branches, not over points
            mask = code == k
            if mask.any():
                out[mask] = function(x[mask])
        return out


#: Registry of induced-velocity models: name → :class:`InducedVelocityModel`. Dispatch reads it.
INDUCED_VELOCITY_MODELS: dict[str, InducedVelocityModel] = {
    "johnson_quartic": InducedVelocityModel(
        name="johnson_quartic",
        pieces=(CurvePiece(-2.0, 0.0, _johnson_quartic, "johnson_quartic"),),
        empirical_range=(-2.0, 0.0),
        description=(
            "v/v_h = κ + k1 x + k2 x² + k3 x³ + k4 x⁴ (κ = 1.15, k1 = −1.125, k2 = −1.372, k3 = −1.718, "
            "k4 = −0.655) for −2 < x < 0, momentum elsewhere. Includes non-ideal losses (κ), so it jumps "
            "at both ends: 1.15 vs 1 at x = 0, 1.176 vs 1 at x = −2. Ideal autorotation at x ≈ −1.821."
        ),
        reference="W. Johnson, Helicopter Theory (1980), as given in J. G. Leishman, Principles of "
        "Helicopter Aerodynamics; axial-flight.md §2.5.3",
        continuity=(),
    ),
    "young": InducedVelocityModel(
        name="young",
        pieces=(
            CurvePiece(-2.0, -1.5, _young_lower, "young"),
            CurvePiece(-1.5, 0.0, _young_upper, "young"),
        ),
        empirical_range=(-2.0, 0.0),
        description=(
            "Piecewise linear: v/v_h = 1 − x for −1.5 < x < 0, 7 + 3x for −2 < x ≤ −1.5, momentum "
            "elsewhere; continuous with both momentum branches. On −1.5 ≤ x ≤ 0, x + v/v_h = 1: every "
            "point there needs hover power. Ideal autorotation at x = −1.75."
        ),
        reference="C. Young (1978), as cited in axial-flight.md §2.5.3",
        continuity=(
            ContinuityClaim(0.0, 1e-12, "momentum climb"),
            ContinuityClaim(-1.5, 1e-12, "its two linear pieces"),
            ContinuityClaim(-2.0, 1e-12, "windmill-brake momentum"),
        ),
    ),
    "johnson_cubic": InducedVelocityModel(
        name="johnson_cubic",
        pieces=(
            CurvePiece(-2.0, -1.0, _johnson_cubic, "johnson_cubic"),
            CurvePiece(-1.0, 0.0, _climb, MOMENTUM_CLIMB_EXTENDED),
        ),
        empirical_range=(-2.0, -1.0),
        description=(
            "v/v_h = x(0.373x² − 1.991) for −2 < x ≤ −1; for −1 < x < 0, where the cubic is not "
            "defined, the climb momentum formula −x/2 + √(x²/4 + 1) continued into the vortex ring "
            "(branch 'momentum_climb_extended', momentum_valid False: there is no slipstream there). "
            "The cubic is built to meet exactly that continuation at x = −1 (1.618 vs 1.618034) and the "
            "windmill-brake branch at x = −2 (0.998 vs 1, coefficient rounding). Ideal autorotation at "
            "x ≈ −1.630."
        ),
        reference="W. Johnson, Helicopter Theory (1980); axial-flight.md §2.5.3",
        continuity=(
            ContinuityClaim(0.0, 1e-12, "momentum climb (the same formula on both sides)"),
            ContinuityClaim(-1.0, 5e-5, "the climb formula continued below x = 0"),
            ContinuityClaim(-2.0, 2.5e-3, "windmill-brake momentum"),
        ),
    ),
}
DEFAULT_MODEL = "johnson_quartic"


def get_induced_velocity_model(model: str) -> InducedVelocityModel:
    """The registry record of ``model``; :class:`RotorEngineError` naming ``model`` if unknown."""
    try:
        return INDUCED_VELOCITY_MODELS[model]
    except (KeyError, TypeError):
        raise RotorEngineError(
            f"unknown induced-velocity model {model!r}; known: {sorted(INDUCED_VELOCITY_MODELS)}",
            parameter="model",
        ) from None


# --------------------------------------------------------------------------------------------------
# The universal curve v/v_h(x)
# --------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class InducedVelocityRatio:
    """v/v_h over the axial states, per point (arrays of the input's shape).

    Attributes
    ----------
    climb_ratio : ndarray
        x = V_c/v_h [-], signed (< 0 in descent).
    induced_velocity_ratio : ndarray
        v/v_h [-], positive down through the disk.
    net_inflow_ratio : ndarray
        (V_c + v)/v_h = x + v/v_h [-]; its sign splits vortex ring (> 0) from turbulent wake (≤ 0).
    flight_state : ndarray of str
        One of :data:`FLIGHT_STATES`.
    branch : ndarray of str
        ``"momentum_climb"``, ``"momentum_windmill_brake"``, the model name, or
        ``"momentum_climb_extended"`` (cubic model, −1 < x < 0).
    momentum_valid : ndarray of bool
        True where momentum theory holds (x ≥ 0 or x ≤ −2).
    model : str
        Registry key of the model used.
    """

    climb_ratio: np.ndarray
    induced_velocity_ratio: np.ndarray
    net_inflow_ratio: np.ndarray
    flight_state: np.ndarray
    branch: np.ndarray
    momentum_valid: np.ndarray
    model: str


#: Net inflow x + v/v_h up to which a −2 < x < 0 point counts as turbulent wake: a rounding margin so
#: that a computed ideal-autorotation point (x + v/v_h = 0) is labelled turbulent wake [-].
TURBULENT_WAKE_MARGIN = 1e-12


def _flight_state(x, net):
    """Flight-state label per point from x and x + v/v_h (boundaries in the module docstring)."""
    wake = net <= TURBULENT_WAKE_MARGIN
    code = np.where(x >= 0.0, 0, np.where(x <= WINDMILL_BRAKE_LIMIT, 3, np.where(wake, 2, 1)))
    return np.asarray(FLIGHT_STATES)[code]


def induced_velocity_ratio(climb_ratio, model: str = DEFAULT_MODEL) -> InducedVelocityRatio:
    """Induced velocity v/v_h at x = V_c/v_h over every axial flight state, §2.5.3.

    x ≥ 0: momentum climb, v/v_h = −x/2 + √(x²/4 + 1) (Eq. 2.5.51); x ≤ −2: windmill-brake momentum,
    v/v_h = −x/2 − √(x²/4 − 1) (Eqs. 2.5.48, 2.5.52); −2 < x < 0: the model's empirical curve.

    Parameters
    ----------
    climb_ratio : array_like
        x = V_c/v_h [-], signed (V_c > 0 climb, < 0 descent).
    model : str
        Key of :data:`INDUCED_VELOCITY_MODELS`.

    Returns
    -------
    InducedVelocityRatio
    """
    record = get_induced_velocity_model(model)
    x = np.asarray(climb_ratio, dtype=float)
    require(np.isfinite(x), OutsideValidityError, "climb ratio must be finite", parameter="climb_ratio")
    ratio = record.ratio(x)
    net = x + ratio
    return InducedVelocityRatio(
        climb_ratio=x,
        induced_velocity_ratio=ratio,
        net_inflow_ratio=net,
        flight_state=_flight_state(x, net),
        branch=np.asarray(record.branches)[record.branch_code(x)],
        momentum_valid=(x >= 0.0) | (x <= WINDMILL_BRAKE_LIMIT),
        model=record.name,
    )


def universal_curve(
    model: str = DEFAULT_MODEL, points: int = 701, x_min: float = -4.0, x_max: float = 3.0
) -> InducedVelocityRatio:
    """The universal induced-velocity curve v/v_h against x = V_c/v_h (the notes' Fig. 2.18).

    Parameters
    ----------
    model : str
        Key of :data:`INDUCED_VELOCITY_MODELS`.
    points : int
        Number of equally spaced samples, 2 … 100001 [-].
    x_min, x_max : float
        Range of x = V_c/v_h [-], x_min < x_max.

    Returns
    -------
    InducedVelocityRatio
        Arrays of length ``points``.
    """
    if not 2 <= int(points) <= 100_001:
        raise OutsideValidityError("points must lie in 2 ... 100001", parameter="points")
    if not (np.isfinite(x_min) and np.isfinite(x_max) and x_min < x_max):
        raise OutsideValidityError("need finite x_min < x_max", parameter="x_min")
    return induced_velocity_ratio(np.linspace(x_min, x_max, int(points)), model)


def ideal_autorotation_ratio(model: str = DEFAULT_MODEL) -> float:
    """Climb ratio of ideal autorotation, x + v(x)/v_h = 0 (V_c + v = 0), on the model's curve [-].

    Solved with :func:`scipy.optimize.brentq` on the model's function. Quartic ≈ −1.821, Young −1.75,
    cubic ≈ −1.630 (axial-flight.md §2.5.3).
    """
    record = get_induced_velocity_model(model)
    lower, upper = record.autorotation_bracket
    return float(brentq(lambda x: x + float(record.ratio(x)), lower, upper, xtol=1e-15, rtol=1e-15))


# --------------------------------------------------------------------------------------------------
# Dimensional helpers
# --------------------------------------------------------------------------------------------------


def _check_disk(thrust, rotor_radius, air_density):
    thrust = np.asarray(thrust, dtype=float)
    require(thrust > 0, OutsideValidityError, "thrust must be positive", parameter="thrust")
    if not rotor_radius > 0:
        raise OutsideValidityError("rotor radius must be positive", parameter="rotor_radius")
    as_conditions(air_density)
    return thrust, np.pi * rotor_radius**2


@dataclass(frozen=True)
class AxialInducedVelocityResult:
    """Induced velocity in axial flight, any state (SI; arrays broadcast over thrust and climb rate).

    Attributes
    ----------
    induced_velocity : ndarray
        v [m/s], positive down through the disk.
    hover_induced_velocity : ndarray
        v_h = √(T/(2ρA)) [m/s].
    climb_rate : ndarray
        V_c [m/s], signed.
    climb_ratio, induced_velocity_ratio, net_inflow_ratio : ndarray
        x = V_c/v_h, v/v_h and x + v/v_h [-].
    net_velocity : ndarray
        V_c + v [m/s], the flow through the disk (< 0: upflow).
    ideal_power : ndarray
        T(V_c + v) [W]; negative in the turbulent wake and windmill brake states (below ideal
        autorotation), where the rotor takes energy from the air.
    far_wake_velocity : ndarray
        w = 2v [m/s] where momentum holds (Eqs. 1.1.7, 2.5.47), NaN where it does not.
    flight_state, branch : ndarray of str
        See :class:`InducedVelocityRatio`.
    momentum_valid : ndarray of bool
        True where momentum theory holds.
    model : str
        Registry key of the model used.
    """

    induced_velocity: np.ndarray
    hover_induced_velocity: np.ndarray
    climb_rate: np.ndarray
    climb_ratio: np.ndarray
    induced_velocity_ratio: np.ndarray
    net_inflow_ratio: np.ndarray
    net_velocity: np.ndarray
    ideal_power: np.ndarray
    far_wake_velocity: np.ndarray
    flight_state: np.ndarray
    branch: np.ndarray
    momentum_valid: np.ndarray
    model: str


def axial_induced_velocity(
    thrust, rotor_radius: float, air_density: float, climb_rate=0.0, model: str = DEFAULT_MODEL
) -> AxialInducedVelocityResult:
    """Induced velocity of a rotor in axial flight, climb to deep descent, §1.1, §2.3, §2.5.3.

    Parameters
    ----------
    thrust : array_like
        Rotor thrust T [N], > 0.
    rotor_radius : float
        Rotor radius R [m].
    air_density : float
        ρ [kg/m^3].
    climb_rate : array_like
        V_c [m/s], signed (< 0 descent); broadcasts against ``thrust``.
    model : str
        Key of :data:`INDUCED_VELOCITY_MODELS`.

    Returns
    -------
    AxialInducedVelocityResult
    """
    thrust, area = _check_disk(thrust, rotor_radius, air_density)
    climb_rate = np.asarray(climb_rate, dtype=float)
    require(np.isfinite(climb_rate), OutsideValidityError, "climb rate must be finite", parameter="climb_rate")
    thrust, climb_rate = np.broadcast_arrays(thrust, climb_rate)
    v_h = hover_induced_velocity(thrust, area, air_density)  # Eq. (1.1.8)
    curve = induced_velocity_ratio(climb_rate / v_h, model)
    v = curve.induced_velocity_ratio * v_h
    return AxialInducedVelocityResult(
        induced_velocity=v,
        hover_induced_velocity=v_h,
        climb_rate=climb_rate,
        climb_ratio=curve.climb_ratio,
        induced_velocity_ratio=curve.induced_velocity_ratio,
        net_inflow_ratio=curve.net_inflow_ratio,
        net_velocity=climb_rate + v,
        ideal_power=thrust * (climb_rate + v),  # P = T(V_c + v), §2.3
        far_wake_velocity=np.where(curve.momentum_valid, 2.0 * v, np.nan),  # Eqs. (1.1.7), (2.5.47)
        flight_state=curve.flight_state,
        branch=curve.branch,
        momentum_valid=curve.momentum_valid,
        model=curve.model,
    )


def empirical_state_warnings(momentum_valid, model: str) -> list[str]:
    """The validity warning for points where an empirical curve, not momentum theory, gave the inflow."""
    if np.all(momentum_valid):
        return []
    return [f"some points lie in the vortex ring or turbulent wake state: momentum theory is invalid there and "
            f"the {model} empirical curve was used (unsteady flow, use with care)"]


@dataclass(frozen=True)
class AxialFlightResult:
    """Momentum quantities of a rotor in any axial state: ``states`` (induced velocity, flight state,
    momentum validity) and ``performance`` (mass flow, powers, loadings, C_T and λ) at that velocity."""

    states: AxialInducedVelocityResult
    performance: MomentumResult
    warnings: tuple[str, ...]


def axial_flight(thrust, rotor_radius: float, air_density: float, climb_rate=0.0, model: str = DEFAULT_MODEL,
                 omega=None, induced_power_factor: float = 1.0) -> AxialFlightResult:
    """Actuator-disk analysis from fast climb to deep descent, §1.1, §2.3, §2.5.3.

    The induced velocity comes from the chosen model (momentum where it holds, the empirical curve in
    the vortex-ring and turbulent-wake states). κ multiplies the induced power only where momentum theory
    holds: the empirical curves are fits to measured rotors and already carry their losses (Johnson's
    quartic has κ = 1.15 built in). The derived quantities come from
    :func:`rotor_engine.momentum.disk_performance`. Units as in :func:`axial_induced_velocity`; ``omega``
    [rad/s] and κ [-] as in :func:`rotor_engine.momentum.axial_momentum`.
    """
    if induced_power_factor < 1:
        raise OutsideValidityError("induced power factor must be >= 1", parameter="induced_power_factor")
    states = axial_induced_velocity(thrust, rotor_radius, air_density, climb_rate, model)
    kappa = np.where(states.momentum_valid, induced_power_factor, 1.0)
    performance = disk_performance(thrust, states.climb_rate, states.induced_velocity, rotor_radius, air_density,
                                   omega, kappa)
    return AxialFlightResult(states, performance, tuple(empirical_state_warnings(states.momentum_valid, states.model)))


def minimum_windmill_brake_descent_rate(thrust, rotor_radius: float, air_density: float):
    """Slowest descent for which windmill-brake momentum holds, |V_c| = 2v_h = √(2T/(ρA)), Eq. (2.5.50).

    At sea level in US units, 29.0√(T/A) ft/s with T in lbf and A in ft².

    Parameters
    ----------
    thrust : array_like
        T [N], > 0.
    rotor_radius : float
        R [m].
    air_density : float
        ρ [kg/m^3].

    Returns
    -------
    ndarray
        Descent rate |V_c| [m/s], positive.
    """
    thrust, area = _check_disk(thrust, rotor_radius, air_density)
    return np.sqrt(2.0 * thrust / (air_density * area))  # Eq. (2.5.50)


def turbulent_wake_descent_rate(
    thrust, rotor_radius: float, air_density: float, descent_ratio: float = TURBULENT_WAKE_DESCENT_RATIO
):
    """The notes' power-off (turbulent wake) descent rate |V_c| ≈ 1.72 v_h, Eq. (2.6.60).

    ≈ 25√(T/A) ft/s at sea level (T in lbf, A in ft²). The 1.72 is read off the notes' Fig. 2.21; each
    empirical model places the point differently (see :func:`ideal_autorotation_ratio`).

    Parameters
    ----------
    thrust : array_like
        T [N], > 0.
    rotor_radius : float
        R [m].
    air_density : float
        ρ [kg/m^3].
    descent_ratio : float
        |V_c|/v_h [-], default 1.72.

    Returns
    -------
    ndarray
        Descent rate [m/s], positive.
    """
    thrust, area = _check_disk(thrust, rotor_radius, air_density)
    return descent_ratio * hover_induced_velocity(thrust, area, air_density)  # Eq. (2.6.60)


def parachute_descent_rate(
    thrust, rotor_radius: float, air_density: float, drag_coefficient: float = PARACHUTE_DRAG_COEFFICIENT
):
    """Descent rate of a parachute of the disk's area, V = √(2T/(ρ A C_D)), Eq. (2.6.61).

    With C_D = 1.4, V ≈ 1.69 v_h, 24.5√(T/A) ft/s at sea level (T in lbf, A in ft²).

    Parameters
    ----------
    thrust : array_like
        Weight carried T = D [N], > 0.
    rotor_radius : float
        Radius of the disk R [m].
    air_density : float
        ρ [kg/m^3].
    drag_coefficient : float
        C_D [-], > 0.

    Returns
    -------
    ndarray
        Descent rate [m/s], positive.
    """
    thrust, area = _check_disk(thrust, rotor_radius, air_density)
    if not drag_coefficient > 0:
        raise OutsideValidityError("drag coefficient must be positive", parameter="drag_coefficient")
    return np.sqrt(2.0 * thrust / (air_density * area * drag_coefficient))  # Eq. (2.6.61)


def ideal_autorotation_descent_rate(thrust, rotor_radius: float, air_density: float, model: str = DEFAULT_MODEL):
    """Descent rate of ideal autorotation (V_c + v = 0), −x_ai v_h, on the model's curve, §2.5.3.

    Parameters
    ----------
    thrust : array_like
        T [N], > 0.
    rotor_radius : float
        R [m].
    air_density : float
        ρ [kg/m^3].
    model : str
        Key of :data:`INDUCED_VELOCITY_MODELS`; x_ai from :func:`ideal_autorotation_ratio`.

    Returns
    -------
    ndarray
        Descent rate [m/s], positive (quartic ≈ 1.821 v_h, Young 1.75 v_h, cubic ≈ 1.630 v_h).
    """
    thrust, area = _check_disk(thrust, rotor_radius, air_density)
    return -ideal_autorotation_ratio(model) * hover_induced_velocity(thrust, area, air_density)


# --------------------------------------------------------------------------------------------------
# Inverse of the curve: every x with x + v(x)/v_h = a given net inflow
# --------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class NetInflowSolutions:
    """Every climb ratio x with x + v(x)/v_h equal to a target, on one model's curve.

    Attributes
    ----------
    net_inflow_ratio : float
        The target (V_c + v)/v_h [-].
    climb_ratios : ndarray
        Isolated roots x [-], increasing.
    induced_velocity_ratios : ndarray
        v/v_h at each root [-].
    flight_states, branches : tuple of str
        Per root, see :class:`InducedVelocityRatio`.
    momentum_valid : ndarray of bool
        Per root.
    intervals : tuple of (float, float)
        Ranges of x on which the curve is flat at the target (Young's curve at x + v/v_h = 1): every x
        in them is a solution [-].
    success : bool
        True if at least one root or interval exists.
    message : str
        Why there is none, or what was found.
    model : str
        Registry key.
    """

    net_inflow_ratio: float
    climb_ratios: np.ndarray
    induced_velocity_ratios: np.ndarray
    flight_states: tuple[str, ...]
    branches: tuple[str, ...]
    momentum_valid: np.ndarray
    intervals: tuple[tuple[float, float], ...]
    success: bool
    message: str
    model: str


def _piece_roots(piece: CurvePiece, target: float):
    """Roots and flat runs of x + f(x) − target on one closed piece: fine grid, sign changes, brentq."""
    n = max(65, int(ROOT_SEARCH_DENSITY * (piece.upper - piece.lower)) + 1)
    x = np.linspace(piece.lower, piece.upper, n)
    g = x + piece.function(x) - target
    zero = np.abs(g) <= NET_INFLOW_TOLERANCE * max(1.0, abs(target))
    roots, intervals = [], []
    # runs of (numerically) zero samples: a single sample is a root, a longer run a flat interval
    edges = np.flatnonzero(np.diff(np.concatenate(([0], zero.astype(np.int8), [0]))))
    for start, stop in zip(edges[::2], edges[1::2], strict=False):  # bounded by the number of runs
        if stop - start <= 2:  # a root on a sample (two samples: a near-tangency, keep the closer)
            roots.append(float(x[start + int(np.argmin(np.abs(g[start:stop])))]))
        else:  # three or more: the curve is flat at the target
            intervals.append((float(x[start]), float(x[stop - 1])))
    crossing = np.flatnonzero((g[:-1] * g[1:] < 0) & ~zero[:-1] & ~zero[1:])
    residual = lambda s: s + float(piece.function(np.asarray(s))) - target  # noqa: E731
    for i in crossing:  # bounded by the curve's shape: a handful of crossings
        roots.append(float(brentq(residual, x[i], x[i + 1], xtol=1e-15, rtol=4 * np.finfo(float).eps)))
    return roots, intervals


def solve_net_inflow(net_inflow_ratio: float, model: str = DEFAULT_MODEL) -> NetInflowSolutions:
    """Every x = V_c/v_h with x + v(x)/v_h = ``net_inflow_ratio`` on the model's curve, §2.6.1.

    Momentum branches are inverted in closed form: (x + v/v_h)(v/v_h) = 1 in climb gives
    x = s − 1/s (s ≥ 1, Eq. 2.5.51), (x + v/v_h)(v/v_h) = −1 in the windmill brake state gives
    x = s + 1/s (s ≤ −1, Eq. 2.5.52). Each empirical piece is sampled at :data:`ROOT_SEARCH_DENSITY`
    points per unit x, sign changes are refined with brentq, and every candidate is checked against the
    full model (which decides which branch owns a boundary). Roots closer than 1/ROOT_SEARCH_DENSITY
    on a piece can be missed (tangency). A climb root within :data:`NET_INFLOW_TOLERANCE` below x = 0 is
    snapped to hover. An empty answer is not an error: ``success`` is False and ``message`` says why
    (e.g. the quartic's jump at x = −2 leaves −1 < s < −0.824 unreachable).

    Parameters
    ----------
    net_inflow_ratio : float
        s = (V_c + v)/v_h [-], a scalar.
    model : str
        Key of :data:`INDUCED_VELOCITY_MODELS`.

    Returns
    -------
    NetInflowSolutions
    """
    record = get_induced_velocity_model(model)
    if np.ndim(net_inflow_ratio) != 0 or not np.isfinite(net_inflow_ratio):
        raise OutsideValidityError("net inflow ratio must be one finite number", parameter="net_inflow_ratio")
    s = float(net_inflow_ratio)
    tolerance = NET_INFLOW_TOLERANCE * max(1.0, abs(s))
    candidates, intervals = [], []
    if s != 0.0:
        climb = s - 1.0 / s  # inverse of Eq. (2.5.51)
        candidates.append(0.0 if -NET_INFLOW_TOLERANCE <= climb < 0.0 else climb)
        candidates.append(s + 1.0 / s)  # inverse of Eq. (2.5.52)
    for piece in record.pieces:
        roots, flats = _piece_roots(piece, s)
        candidates += roots
        intervals += flats
    intervals = _merge_intervals(intervals)
    x = np.unique(np.asarray(candidates, dtype=float))
    x = x[np.abs(x + record.ratio(x) - s) <= tolerance]  # the full model owns each boundary
    inside = np.zeros(x.shape, dtype=bool)
    for lower, upper in intervals:
        inside |= (x >= lower - tolerance) & (x <= upper + tolerance)
    x = x[~inside]
    if x.size > 1:  # merge duplicates found on two adjacent pieces
        x = x[np.concatenate(([True], np.diff(x) > 1e-10))]
    curve = induced_velocity_ratio(x, record.name)
    success = bool(x.size or intervals)
    return NetInflowSolutions(
        net_inflow_ratio=s,
        climb_ratios=x,
        induced_velocity_ratios=curve.induced_velocity_ratio,
        flight_states=tuple(str(v) for v in curve.flight_state),
        branches=tuple(str(v) for v in curve.branch),
        momentum_valid=curve.momentum_valid,
        intervals=tuple(intervals),
        success=success,
        message=_solutions_message(record, s, x, intervals),
        model=record.name,
    )


def _merge_intervals(intervals):
    merged = []
    for lower, upper in sorted(intervals):
        if merged and lower <= merged[-1][1] + 1e-12:
            merged[-1] = (merged[-1][0], max(merged[-1][1], upper))
        else:
            merged.append((lower, upper))
    return merged


def _solutions_message(record: InducedVelocityModel, s, x, intervals) -> str:
    if x.size or intervals:
        text = f"{x.size} isolated solution(s)"
        if intervals:
            text += "; the curve is flat at this value on " + ", ".join(
                f"{a:.4g} <= x <= {b:.4g}" for a, b in intervals)
        return text
    gaps = []
    for at in (WINDMILL_BRAKE_LIMIT, *(p.upper for p in record.pieces)):
        left, right = np.nextafter(at, -np.inf), np.nextafter(at, np.inf)
        below, above = float(left + record.ratio(left)), float(right + record.ratio(right))
        low, high = sorted((below, above))
        if low < s < high:
            gaps.append(f"the {record.name} curve jumps at x = {at:g} (x + v/v_h from {below:.4f} to {above:.4f})")
    reason = "; ".join(gaps) if gaps else f"x + v/v_h never equals {s:.6g} on the {record.name} curve"
    return f"no axial equilibrium: {reason}"
