"""Section aerodynamics: the :class:`Airfoil` interface and its models.

Every analysis that needs section data calls an object with the :class:`Airfoil` interface, so a new
section model never touches a solver. The models here:

- :class:`LinearAirfoil` — thin-airfoil lift C_l = a(α − α0) (Eq. 2.1.4; α0 = 0 in the notes) and the
  notes' drag polynomial (Eq. 2.1.6), optionally clipped at ±C_l,max and corrected for compressibility
  by Prandtl–Glauert.
- :class:`TableAirfoil` — C_l, C_d and C_m tabulated on (α, Mach) grids (C81 tables, XFOIL polars;
  parsers in :mod:`rotor_engine.c81` and :mod:`rotor_engine.xfoil`), bilinear lookup clamped to the
  table, with :meth:`TableAirfoil.lookup` / :meth:`TableAirfoil.out_of_range` reporting the clamping.
- :class:`SectionedAirfoil` — different sections along the span, blended linearly in x = r/R.

Conventions: angles in radians, Mach numbers dimensionless. Tables keep the angle grid exactly as it was
written (degrees, the unit of C81 and XFOIL files and of :meth:`TableAirfoil.to_dict`) so that a table
round-trips without rounding; every lookup and every property works in radians.

Optional parts of the interface, which a solver reads with ``getattr`` so third-party airfoils need not
provide them: ``zero_lift_angle`` [rad], ``moment_coefficient(alpha, mach=None, x=None)``,
``out_of_range(alpha, mach=None, x=None)`` (points clamped to a table), and the class attribute
``spanwise`` (True when the coefficients depend on x, see :func:`section_lift_coefficient`).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, ClassVar, Protocol

import numpy as np
from scipy.interpolate import RegularGridInterpolator

from rotor_engine.errors import OutsideValidityError, RotorEngineError, offending_indices
from rotor_engine.numerics.operating import as_float

#: The notes' profile-drag polynomial C_d0 = δ0 + δ1 α + δ2 α² (α in rad), Eq. (2.2.27).
NOTES_DRAG_COEFFICIENTS = (0.0081, -0.0216, 0.4)
#: Lift-curve slope used throughout the notes [1/rad].
NOTES_LIFT_CURVE_SLOPE = 5.73
#: Half-width of the angle window around the zero-lift angle in which a table's lift-curve slope is
#: fitted [rad] (5°).
LIFT_SLOPE_FIT_HALF_WIDTH = float(np.radians(5.0))
#: A table's stall angle is searched from its zero-lift angle up to this much above it [rad] (30°).
STALL_SEARCH_RANGE = float(np.radians(30.0))
#: Reference station at which a sectioned blade reports its single lift-curve slope [-] (the collective's).
REFERENCE_STATION = 0.75
#: Closest two tabulated angles of attack may be [deg]: closer, a lift-curve fit through them is singular.
MIN_ANGLE_STEP = 1e-6

# What the table readers (C81, XFOIL) and the service's JSON tables accept; a TableAirfoil built in code may hold
# any finite table.
#: Most angles of attack and Mach numbers in one coefficient table.
MAX_TABLE_ANGLES = 400
MAX_TABLE_MACH = 99
#: Tabulated angles of attack lie within ±180 deg [deg].
MAX_TABLE_ANGLE = 180.0
#: Largest magnitude of a tabulated C_l, C_d or C_m [-] (a flat plate across the flow has C_d = 2).
MAX_TABLE_COEFFICIENT = 5.0
#: Why negative profile drag is refused, in the words the linear model's check uses too.
NONNEGATIVE_DRAG = "must give C_d0 >= 0 at every angle"
_SYMBOLS = {"lift": "C_l", "drag": "C_d", "moment": "C_m"}


class AirfoilFileError(RotorEngineError):
    """A C81 table or XFOIL polar text that cannot be read, located by line and column.

    Parameters
    ----------
    message
        What is wrong at that place.
    line, column
        1-based line and column of the offending text (the column where the offending field starts).
    parameter
        Name of the engine argument that carried the text, if any.

    The message reads "line 7, column 15: ..."; ``reason`` holds the part after the location.
    """

    def __init__(self, message: str, *, line: int, column: int, parameter: str | None = None) -> None:
        super().__init__(f"line {line}, column {column}: {message}", parameter=parameter)
        self.line = int(line)
        self.column = int(column)
        self.reason = message


class Airfoil(Protocol):
    """Section coefficients as functions of angle of attack (and, for tables, Mach number).

    ``x`` is the station radius r/R [-]; only airfoils with ``spanwise = True`` use it, and solvers pass
    it only to those (see :func:`section_lift_coefficient`), so an airfoil written against the two-argument
    form keeps working.
    """

    @property
    def lift_curve_slope(self) -> float:
        """Linear lift-curve slope a [1/rad] used by the closed-form (uniform-inflow) analyses."""

    @property
    def stall_angle(self) -> float | None:
        """Angle of attack above which the section is taken as stalled [rad], if known."""

    def lift_coefficient(self, alpha: np.ndarray, mach: np.ndarray | None = None,
                         x: np.ndarray | None = None) -> np.ndarray:
        """Section lift coefficient C_l [-] at angle of attack ``alpha`` [rad]."""

    def drag_coefficient(self, alpha: np.ndarray, mach: np.ndarray | None = None,
                         x: np.ndarray | None = None) -> np.ndarray:
        """Section profile-drag coefficient C_d [-] at angle of attack ``alpha`` [rad]."""


def is_spanwise(airfoil) -> bool:
    """True when the airfoil's coefficients depend on the station x (it declares ``spanwise = True``)."""
    return bool(getattr(airfoil, "spanwise", False))


def section_lift_coefficient(airfoil, alpha, mach=None, x=None):
    """C_l [-] of any airfoil at ``alpha`` [rad], Mach ``mach`` [-] and station ``x`` = r/R [-].

    ``x`` is passed only to a spanwise airfoil, so airfoils whose methods take (alpha, mach) still work;
    solvers call this rather than the method when they know the station.
    """
    if x is not None and is_spanwise(airfoil):
        return airfoil.lift_coefficient(alpha, mach, x=x)
    return airfoil.lift_coefficient(alpha, mach)


def section_drag_coefficient(airfoil, alpha, mach=None, x=None):
    """C_d [-] of any airfoil at ``alpha`` [rad], ``mach`` [-] and station ``x`` [-].

    As :func:`section_lift_coefficient`: ``x`` goes only to a spanwise airfoil.
    """
    if x is not None and is_spanwise(airfoil):
        return airfoil.drag_coefficient(alpha, mach, x=x)
    return airfoil.drag_coefficient(alpha, mach)


def section_out_of_range(airfoil, alpha, mach=None, x=None) -> np.ndarray:
    """Boolean mask of the points where the airfoil clamped its data (all False for models without tables)."""
    check = getattr(airfoil, "out_of_range", None)
    if check is None:
        return np.zeros(np.broadcast_shapes(np.shape(alpha), np.shape(mach), np.shape(x)), dtype=bool)
    if x is not None and is_spanwise(airfoil):
        return np.asarray(check(alpha, mach, x=x), dtype=bool)
    return np.asarray(check(alpha, mach), dtype=bool)


def prandtl_glauert_factor(mach) -> np.ndarray:
    """Prandtl–Glauert compressibility factor β = √(1 − M²) [-] (C_l = C_l,incompressible / β).

    Parameters
    ----------
    mach : array_like
        Section Mach number M [-], 0 ≤ M < 1.

    Raises
    ------
    OutsideValidityError
        A Mach number that is negative, not finite or ≥ 1 (where the linearised subsonic theory has no
        answer; it is already inaccurate above the critical Mach number, about 0.7 for thin sections).

    References
    ----------
    H. Glauert, "The effect of compressibility on the lift of an aerofoil", Proc. R. Soc. A 118 (1928).
    """
    mach = np.asarray(mach, dtype=float)
    ok = np.isfinite(mach) & (mach >= 0.0) & (mach < 1.0)
    if not ok.all():
        bad = offending_indices(~ok)
        raise OutsideValidityError(
            "the Prandtl–Glauert correction needs a subsonic Mach number 0 <= M < 1"
            + (f" (at station index/indices {bad})" if mach.ndim else f" (got {float(mach):g})"),
            parameter="mach", indices=bad if mach.ndim else None)
    return np.sqrt(1.0 - mach * mach)


def _finite_real(value, name: str) -> float:
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise OutsideValidityError(f"{name} must be a real number", parameter=name)
    if not np.isfinite(value):
        raise OutsideValidityError(f"{name} must be finite", parameter=name)
    return float(value)


@dataclass(frozen=True)
class LinearAirfoil:
    """Thin-airfoil section: C_l = a(α − α0), optionally clipped and compressibility-corrected, and the
    notes' drag polynomial.

    With the defaults this is exactly the notes' section, C_l = aα (Eq. 2.1.4) and
    C_d = δ0 + δ1α + δ2α² (Eq. 2.1.6).

    Parameters
    ----------
    lift_curve_slope : float
        Lift-curve slope a [1/rad]; the notes use 5.73 (2π is the thin-airfoil ideal).
    drag_coefficients : tuple of float
        (δ0, δ1, δ2) of C_d0 = δ0 + δ1 α + δ2 α² with α in rad, Eq. (2.1.6); default the notes'
        (0.0081, -0.0216, 0.4), Eq. (2.2.27). Drag gets no compressibility correction.
    stall_angle : float, optional
        Stall angle of attack [rad]; only used to flag stalled sections. When it is not given but
        ``max_lift_coefficient`` is, it is derived as the angle where the linear lift reaches C_l,max at
        M = 0: α_s = α0 + C_l,max/a (stored in the field, so ``dataclasses.replace`` of the slope or
        C_l,max keeps the old derived value: build a new object instead).
    zero_lift_angle : float
        Zero-lift angle α0 [rad] (negative for positive camber); default 0.
    max_lift_coefficient : float, optional
        C_l,max > 0 [-]: C_l is clipped to [−C_l,max, C_l,max] (after the compressibility correction), a
        flat-topped stall model. Default None: no clipping.
    prandtl_glauert : bool
        Divide C_l by β = √(1 − M²) when a Mach number is given (:func:`prandtl_glauert_factor`, which
        raises :class:`OutsideValidityError` for M ≥ 1). ``mach=None`` means incompressible (M = 0).
        ``lift_curve_slope`` stays the incompressible a. Default False.
    """

    lift_curve_slope: float = NOTES_LIFT_CURVE_SLOPE
    drag_coefficients: tuple[float, float, float] = NOTES_DRAG_COEFFICIENTS
    stall_angle: float | None = None
    zero_lift_angle: float = 0.0
    max_lift_coefficient: float | None = None
    prandtl_glauert: bool = False

    spanwise: ClassVar[bool] = False

    def __post_init__(self) -> None:
        _finite_real(self.zero_lift_angle, "zero_lift_angle")
        if not isinstance(self.prandtl_glauert, (bool, np.bool_)):
            raise OutsideValidityError("prandtl_glauert must be True or False", parameter="prandtl_glauert")
        if self.max_lift_coefficient is not None:
            if not _finite_real(self.max_lift_coefficient, "max_lift_coefficient") > 0.0:
                raise OutsideValidityError("max_lift_coefficient must be positive",
                                           parameter="max_lift_coefficient")
            if self.stall_angle is None:
                a = self.lift_curve_slope
                if not (np.isfinite(a) and a > 0):
                    raise OutsideValidityError(
                        "deriving the stall angle from max_lift_coefficient needs a positive lift-curve slope",
                        parameter="lift_curve_slope")
                # α_s = α0 + C_l,max / a: where the linear lift reaches C_l,max (M = 0)
                object.__setattr__(self, "stall_angle",
                                   float(self.zero_lift_angle + self.max_lift_coefficient / a))

    @property
    def is_plain_linear(self) -> bool:
        """True when C_l = aα exactly, at every α and Mach: the notes' Eq. (2.1.4), so the closed-form
        BEMT inflow (2.5.38) applies. False with a zero-lift angle, C_l,max, Prandtl–Glauert, or a subclass
        that overrides ``lift_coefficient``."""
        return (type(self).lift_coefficient is LinearAirfoil.lift_coefficient
                and self.zero_lift_angle == 0.0 and self.max_lift_coefficient is None
                and not self.prandtl_glauert)

    def lift_coefficient(self, alpha, mach=None, x=None):
        """C_l = a(α − α0)/β, clipped at ±C_l,max [-], Eq. (2.1.4) extended; ``alpha`` [rad], ``mach`` [-];
        ``x`` is ignored (the same section everywhere)."""
        alpha = as_float(alpha)
        if self.zero_lift_angle == 0.0 and self.max_lift_coefficient is None and not self.prandtl_glauert:
            return self.lift_curve_slope * alpha  # Eq. (2.1.4)
        cl = self.lift_curve_slope * (alpha - self.zero_lift_angle)  # Eq. (2.1.4) with α0
        if self.prandtl_glauert and mach is not None:
            cl = cl / prandtl_glauert_factor(mach)  # Prandtl–Glauert, C_l / √(1 − M²)
        if self.max_lift_coefficient is not None:
            cl = np.clip(cl, -self.max_lift_coefficient, self.max_lift_coefficient)
        return cl

    def drag_coefficient(self, alpha, mach=None, x=None):
        """C_d0 = δ0 + δ1α + δ2α² [-], Eq. (2.1.6); ``alpha`` [rad]; ``mach`` and ``x`` are ignored."""
        d0, d1, d2 = self.drag_coefficients
        alpha = as_float(alpha)
        return d0 + d1 * alpha + d2 * (alpha * alpha)  # Eq. (2.1.6); a scalar's alpha**2 goes through pow()

    def out_of_range(self, alpha, mach=None, x=None) -> np.ndarray:
        """All False: an analytic model has no table to leave (shape of the broadcast inputs)."""
        return np.zeros(np.broadcast_shapes(np.shape(alpha), np.shape(mach)), dtype=bool)


# --- Tables -----------------------------------------------------------------------------------------


def coefficient_problem(kind: str, value: float) -> str | None:
    """Why a tabulated coefficient is refused (``kind`` "lift", "drag" or "moment"), or None: not finite, drag
    below zero, a magnitude above :data:`MAX_TABLE_COEFFICIENT`."""
    symbol = _SYMBOLS[kind]
    if not np.isfinite(value):
        return f"{symbol} = {value:g} is not finite"
    if kind == "drag" and value < 0.0:
        return f"the drag table {NONNEGATIVE_DRAG} (C_d = {value:g})"
    if abs(value) > MAX_TABLE_COEFFICIENT:
        return f"|{symbol}| must be at most {MAX_TABLE_COEFFICIENT:g} ({symbol} = {value:g})"
    return None


def row_problem(kind: str, row: Sequence[float]) -> tuple[int, str] | None:
    """The first coefficient in a non-empty row of finite ``kind`` values that :func:`coefficient_problem`
    refuses, as (index, reason), or None; a row within the bounds costs one min and one max."""
    low = 0.0 if kind == "drag" else -MAX_TABLE_COEFFICIENT
    if low <= min(row) and max(row) <= MAX_TABLE_COEFFICIENT:
        return None
    return next((j, problem) for j, value in enumerate(row) if (problem := coefficient_problem(kind, value)))


def angle_problem(alpha: float) -> str | None:
    """Why a tabulated angle of attack [deg] is refused, or None: not finite, beyond ±:data:`MAX_TABLE_ANGLE`."""
    if not np.isfinite(alpha) or abs(alpha) > MAX_TABLE_ANGLE:
        return f"an angle of attack lies within ±{MAX_TABLE_ANGLE:g} deg, not {alpha:g}"
    return None


def _strictly_increasing_finite(values: np.ndarray, name: str, minimum_size: int) -> None:
    if values.ndim != 1 or values.size < minimum_size:
        raise OutsideValidityError(f"{name} needs at least {minimum_size} point(s)", parameter=name)
    if not np.all(np.isfinite(values)):
        raise OutsideValidityError(f"{name} must be finite (index {offending_indices(~np.isfinite(values))})",
                                   parameter=name)
    steps = np.diff(values)
    if np.any(steps <= 0.0):
        i = int(np.flatnonzero(steps <= 0.0)[0]) + 1
        raise OutsideValidityError(
            f"{name} must increase strictly: index {i} ({values[i]:g}) follows {values[i - 1]:g}", parameter=name)


@dataclass(frozen=True)
class AirfoilTable:
    """One section coefficient tabulated on a rectangular (α, Mach) grid, with clamped bilinear lookup.

    Parameters
    ----------
    mach : sequence of float
        Mach grid [-], ≥ 0, strictly increasing, at least one point (one point: no Mach dependence).
    alpha_degrees : sequence of float
        Angle-of-attack grid [deg] as tabulated, strictly increasing, at least two points.
    values : sequence of sequences of float
        ``values[i][j]`` is the coefficient [-] at ``alpha_degrees[i]`` and ``mach[j]`` (one row per angle,
        as in a C81 table); finite.
    name : str
        What the table holds ("lift", "drag", "moment"), used in error messages.

    The inputs are stored as tuples of floats; the grid used for lookup is :attr:`alpha` in radians.
    Lookup is bilinear in (α [rad], M) by :class:`scipy.interpolate.RegularGridInterpolator`, exact for
    any function bilinear in each cell; points outside the grid are clamped to its edge (the nearest
    tabulated α and M), which :meth:`out_of_range` reports.

    Raises
    ------
    OutsideValidityError
        Grids too small, not strictly increasing, not finite, angles closer than :data:`MIN_ANGLE_STEP`, a
        negative Mach number, or values of the wrong shape or not finite (``parameter`` names the part, e.g.
        "lift.mach").
    """

    mach: tuple[float, ...]
    alpha_degrees: tuple[float, ...]
    values: tuple[tuple[float, ...], ...]
    name: str = "coefficient"
    _interpolator: RegularGridInterpolator = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        prefix = self.name
        try:
            mach = np.array(self.mach, dtype=float)
            alpha = np.array(self.alpha_degrees, dtype=float)
            values = np.array(self.values, dtype=float)
        except (TypeError, ValueError):
            raise OutsideValidityError(f"{prefix}: grids and values must be numbers (values one row per angle)",
                                       parameter=f"{prefix}.values") from None
        _strictly_increasing_finite(mach, f"{prefix}.mach", 1)
        if mach[0] < 0.0:
            raise OutsideValidityError(f"{prefix}.mach must be >= 0", parameter=f"{prefix}.mach")
        _strictly_increasing_finite(alpha, f"{prefix}.alpha", 2)
        close = np.flatnonzero(np.diff(alpha) < MIN_ANGLE_STEP)
        if close.size:
            i = int(close[0]) + 1
            raise OutsideValidityError(
                f"{prefix}.alpha: angles of attack lie at least {MIN_ANGLE_STEP:g} deg apart: index {i} "
                f"({alpha[i]:g}) follows {alpha[i - 1]:g}", parameter=f"{prefix}.alpha")
        if values.shape != (alpha.size, mach.size):
            raise OutsideValidityError(
                f"{prefix}.values must have one row per angle ({alpha.size}) and one column per Mach number "
                f"({mach.size}), not shape {values.shape}", parameter=f"{prefix}.values")
        if not np.all(np.isfinite(values)):
            bad = np.argwhere(~np.isfinite(values))[0]
            raise OutsideValidityError(f"{prefix}.values[{bad[0]}][{bad[1]}] is not finite",
                                       parameter=f"{prefix}.values")
        object.__setattr__(self, "mach", tuple(float(m) for m in mach))
        object.__setattr__(self, "alpha_degrees", tuple(float(a) for a in alpha))
        object.__setattr__(self, "values", tuple(tuple(float(v) for v in row) for row in values))
        object.__setattr__(self, "_interpolator",
                           RegularGridInterpolator((np.radians(alpha), mach), values, method="linear"))

    @classmethod
    def from_radians(cls, mach, alpha, values, name: str = "coefficient") -> AirfoilTable:
        """Table from an angle grid ``alpha`` in radians (stored in degrees, ``np.degrees``)."""
        return cls(tuple(np.atleast_1d(np.asarray(mach, dtype=float))),
                   tuple(np.degrees(np.asarray(alpha, dtype=float))), np.asarray(values, dtype=float).tolist(),
                   name)

    @property
    def alpha(self) -> np.ndarray:
        """Angle-of-attack grid [rad]."""
        return self._interpolator.grid[0].copy()

    @property
    def values_array(self) -> np.ndarray:
        """The values as an (n_alpha, n_mach) array [-]."""
        return np.array(self.values)

    def _points(self, alpha, mach):
        alpha = np.asarray(alpha, dtype=float)
        mach = np.asarray(self.mach[0] if mach is None else mach, dtype=float)
        return np.broadcast_arrays(alpha, mach)

    def out_of_range(self, alpha, mach=None) -> np.ndarray:
        """Mask of points outside the table's α or Mach range (looked up at the clamped edge).

        ``alpha`` [rad], ``mach`` [-] broadcast; ``mach=None`` is the table's lowest Mach number.
        """
        alpha, mach = self._points(alpha, mach)
        a_grid, m_grid = self._interpolator.grid
        return (alpha < a_grid[0]) | (alpha > a_grid[-1]) | (mach < m_grid[0]) | (mach > m_grid[-1])

    def evaluate(self, alpha, mach=None) -> np.ndarray:
        """Bilinear lookup [-] at ``alpha`` [rad] and ``mach`` [-] (broadcast), clamped to the table.

        ``mach=None`` is the table's lowest Mach number. Returns the broadcast shape (a numpy scalar
        for scalar inputs).
        """
        alpha, mach = self._points(alpha, mach)
        a_grid, m_grid = self._interpolator.grid
        shape = alpha.shape
        points = np.empty(shape + (2,))
        np.clip(alpha, a_grid[0], a_grid[-1], out=points[..., 0])
        np.clip(mach, m_grid[0], m_grid[-1], out=points[..., 1])
        result = self._interpolator(points.reshape(-1, 2)).reshape(shape)
        return result[()] if shape == () else result

    def to_dict(self) -> dict[str, list]:
        """{"mach": [...], "alpha": [...] (deg), "values": [[...], ...] (one row per angle)}."""
        return {"mach": list(self.mach), "alpha": list(self.alpha_degrees),
                "values": [list(row) for row in self.values]}


@dataclass(frozen=True)
class TableLookup:
    """Coefficients at a set of points and where the tables were left (all arrays of the broadcast shape).

    Attributes
    ----------
    lift_coefficient, drag_coefficient : ndarray
        C_l, C_d [-] (clamped lookups).
    moment_coefficient : ndarray or None
        C_m [-], None when the airfoil has no moment table.
    alpha_outside, mach_outside : ndarray of bool
        The angle of attack, or the Mach number, lies outside the lift or drag table (or the moment
        table, when there is one): the value there comes from the table's edge.
    """

    lift_coefficient: np.ndarray
    drag_coefficient: np.ndarray
    moment_coefficient: np.ndarray | None
    alpha_outside: np.ndarray
    mach_outside: np.ndarray

    @property
    def outside(self) -> np.ndarray:
        """Either the angle or the Mach number was clamped [bool]."""
        return self.alpha_outside | self.mach_outside


def _lift_characteristics(alpha: np.ndarray, cl: np.ndarray) -> tuple[float, float, float | None]:
    """(lift-curve slope [1/rad], zero-lift angle [rad], stall angle [rad] or None) of one lift curve.

    Zero lift: the upward zero crossing (C_l ≤ 0 → C_l > 0, or < 0 → ≥ 0) between neighbouring points
    nearest α = 0, by linear interpolation, so the table's own (interpolated) C_l is zero there. Without
    such a crossing, the point of smallest |C_l| is the centre of the fit and α0 is the fitted line's zero.
    Slope: least-squares line through the points within ±LIFT_SLOPE_FIT_HALF_WIDTH of that centre (the
    two points nearest it when the window holds fewer). Stall: the angle of the largest C_l among the
    points in (α0, α0 + STALL_SEARCH_RANGE], if the next point's C_l is lower (a peak the table shows),
    else None.
    """
    up = ((cl[:-1] <= 0.0) & (cl[1:] > 0.0)) | ((cl[:-1] < 0.0) & (cl[1:] >= 0.0))
    crossings = np.flatnonzero(up)
    if crossings.size:
        i = crossings
        zeros = alpha[i] - cl[i] * (alpha[i + 1] - alpha[i]) / (cl[i + 1] - cl[i])
        centre = zero_lift = float(zeros[np.argmin(np.abs(zeros))])
    else:
        k = int(np.lexsort((np.abs(alpha), np.abs(cl)))[0])
        centre, zero_lift = float(alpha[k]), None
    window = np.abs(alpha - centre) <= LIFT_SLOPE_FIT_HALF_WIDTH
    if window.sum() < 2:
        window = np.zeros_like(window)
        window[np.argsort(np.abs(alpha - centre), kind="stable")[:2]] = True
    slope, intercept = np.polyfit(alpha[window], cl[window], 1)
    if not (np.isfinite(slope) and slope > 0.0):
        raise OutsideValidityError(
            "the lift table's lift-curve slope near zero lift (at its lowest Mach number) is not positive",
            parameter="lift.values")
    if zero_lift is None:
        zero_lift = float(-intercept / slope)
    search = np.flatnonzero((alpha > zero_lift) & (alpha <= zero_lift + STALL_SEARCH_RANGE))
    stall = None
    if search.size:
        k = int(search[np.argmax(cl[search])])
        if k + 1 < alpha.size and cl[k + 1] < cl[k]:
            stall = float(alpha[k])
    return float(slope), zero_lift, stall


def _table_from_dict(data, name: str) -> AirfoilTable:
    if not isinstance(data, Mapping):
        raise RotorEngineError(f"{name} must be an object with mach, alpha and values", parameter=name)
    keys = set(data)
    if keys != {"mach", "alpha", "values"}:
        extra, missing = sorted(keys - {"mach", "alpha", "values"}), sorted({"mach", "alpha", "values"} - keys)
        raise RotorEngineError(
            f"{name} needs exactly the keys mach, alpha, values"
            + (f"; missing {missing}" if missing else "") + (f"; unknown {extra}" if extra else ""),
            parameter=name)

    def numbers(seq, path):
        if not isinstance(seq, Sequence) or isinstance(seq, (str, bytes)):
            raise RotorEngineError(f"{path} must be a list of numbers", parameter=path)
        for i, v in enumerate(seq):
            if isinstance(v, bool) or not isinstance(v, (int, float)):
                raise RotorEngineError(f"{path}[{i}] must be a number", parameter=path)
        return tuple(float(v) for v in seq)

    mach = numbers(data["mach"], f"{name}.mach")
    alpha = numbers(data["alpha"], f"{name}.alpha")
    rows = data["values"]
    if not isinstance(rows, Sequence) or isinstance(rows, (str, bytes)):
        raise RotorEngineError(f"{name}.values must be a list of rows", parameter=f"{name}.values")
    values = tuple(numbers(row, f"{name}.values[{i}]") for i, row in enumerate(rows))
    if len(values) != len(alpha) or any(len(row) != len(mach) for row in values):
        raise OutsideValidityError(
            f"{name}.values must have one row per angle ({len(alpha)}), each with one value per Mach number "
            f"({len(mach)})", parameter=f"{name}.values")
    return AirfoilTable(mach, alpha, values, name)


@dataclass(frozen=True)
class TableAirfoil:
    """Section coefficients from (α, Mach) tables: C81 tables, XFOIL polars or JSON.

    Parameters
    ----------
    name : str
        Airfoil name (a C81 file's first 30 columns, an XFOIL polar's "Calculated polar for:").
    lift, drag : AirfoilTable
        C_l and C_d tables, each with its own grid.
    moment : AirfoilTable, optional
        C_m table (quarter-chord pitching moment); None when the source had none.
    source : str
        Where the tables came from, for notes: "C81", "XFOIL", "JSON" or (default) "table"; not compared.

    Attributes
    ----------
    lift_curve_slope : float
        Least-squares slope of the lift table at its lowest Mach number, fitted to the points within ±5°
        (:data:`LIFT_SLOPE_FIT_HALF_WIDTH`) of the zero-lift angle [1/rad]. Used only by the closed-form
        analyses and as a starting guess.
    zero_lift_angle : float
        Angle of zero lift at the lowest Mach number: the upward zero crossing of the interpolated table
        nearest α = 0 (the fitted line's zero when the table has no crossing) [rad].
    stall_angle : float or None
        Angle of the largest C_l at the lowest Mach number between the zero-lift angle and 30° above it
        (:data:`STALL_SEARCH_RANGE`), provided the table shows C_l falling after it; None otherwise [rad].

    Notes
    -----
    ``mach=None`` in any lookup means each table's lowest Mach number. Outside a table the lookup is
    clamped to its edge; the airfoil holds no state, so a caller that wants to warn asks
    :meth:`out_of_range` (or uses :meth:`lookup`, which returns the masks with the values).

    Raises
    ------
    OutsideValidityError
        Invalid tables, or a lift table whose slope near zero lift is not positive.
    """

    name: str
    lift: AirfoilTable
    drag: AirfoilTable
    moment: AirfoilTable | None = None
    source: str = field(default="table", compare=False, kw_only=True)
    lift_curve_slope: float = field(init=False, compare=False)
    zero_lift_angle: float = field(init=False, compare=False)
    stall_angle: float | None = field(init=False, compare=False)

    spanwise: ClassVar[bool] = False

    def __post_init__(self) -> None:
        if not isinstance(self.name, str):
            raise RotorEngineError("the airfoil name must be a string", parameter="name")
        for part in ("lift", "drag") + (("moment",) if self.moment is not None else ()):
            if not isinstance(getattr(self, part), AirfoilTable):
                raise RotorEngineError(f"{part} must be an AirfoilTable", parameter=part)
        slope, zero_lift, stall = _lift_characteristics(self.lift.alpha, self.lift.values_array[:, 0])
        object.__setattr__(self, "lift_curve_slope", slope)
        object.__setattr__(self, "zero_lift_angle", zero_lift)
        object.__setattr__(self, "stall_angle", stall)

    @property
    def coverage_warnings(self) -> list[str]:
        """What the tables leave out that an analysis may need: compressibility (a single Mach number) and stall
        (no lift maximum within :data:`STALL_SEARCH_RANGE` of zero lift)."""
        problems = []
        if len(self.lift.mach) == 1:
            problems.append("one Mach number only: compressibility is not represented")
        if self.stall_angle is None:
            problems.append("no lift maximum within 30 deg of zero lift: stall is not represented")
        return problems

    def lift_coefficient(self, alpha, mach=None, x=None):
        """C_l [-] at ``alpha`` [rad], ``mach`` [-] (None: lowest tabulated), clamped; ``x`` is ignored."""
        return self.lift.evaluate(alpha, mach)

    def drag_coefficient(self, alpha, mach=None, x=None):
        """C_d [-] at ``alpha`` [rad], ``mach`` [-] (None: lowest tabulated), clamped; ``x`` is ignored."""
        return self.drag.evaluate(alpha, mach)

    def moment_coefficient(self, alpha, mach=None, x=None):
        """C_m [-] at ``alpha`` [rad], ``mach`` [-], clamped. Raises RotorEngineError without a moment table."""
        if self.moment is None:
            raise RotorEngineError(f"airfoil {self.name!r} has no moment table", parameter="moment")
        return self.moment.evaluate(alpha, mach)

    def out_of_range(self, alpha, mach=None, x=None) -> np.ndarray:
        """Mask of points outside the lift or drag table (clamped there) [bool]; ``x`` is ignored."""
        return self.lift.out_of_range(alpha, mach) | self.drag.out_of_range(alpha, mach)

    def lookup(self, alpha, mach=None, x=None) -> TableLookup:
        """C_l, C_d, C_m and the clamping masks in one call; ``alpha`` [rad], ``mach`` [-] broadcast."""
        tables = [self.lift, self.drag] + ([self.moment] if self.moment is not None else [])
        alpha_b, mach_b = np.broadcast_arrays(np.asarray(alpha, dtype=float),
                                              np.asarray(np.nan if mach is None else mach, dtype=float))
        alpha_out = np.zeros(alpha_b.shape, dtype=bool)
        mach_out = np.zeros(alpha_b.shape, dtype=bool)
        for table in tables:
            a_grid, m_grid = table._interpolator.grid
            alpha_out |= (alpha_b < a_grid[0]) | (alpha_b > a_grid[-1])
            if mach is not None:
                mach_out |= (mach_b < m_grid[0]) | (mach_b > m_grid[-1])
        return TableLookup(
            lift_coefficient=np.asarray(self.lift.evaluate(alpha, mach)),
            drag_coefficient=np.asarray(self.drag.evaluate(alpha, mach)),
            moment_coefficient=None if self.moment is None else np.asarray(self.moment.evaluate(alpha, mach)),
            alpha_outside=alpha_out, mach_outside=mach_out,
        )

    def to_dict(self) -> dict[str, Any]:
        """JSON-friendly form, angles in degrees exactly as stored::

            {"name": str,
             "lift":   {"mach": [M...], "alpha": [deg...], "values": [[C_l at alpha[0], each Mach], ...]},
             "drag":   {...same layout...},
             "moment": {...same layout...} or None}

        ``values[i][j]`` belongs to ``alpha[i]`` and ``mach[j]``. :meth:`from_dict` reads it back to an
        equal object.
        """
        return {"name": self.name, "lift": self.lift.to_dict(), "drag": self.drag.to_dict(),
                "moment": None if self.moment is None else self.moment.to_dict()}

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> TableAirfoil:
        """Airfoil from the :meth:`to_dict` form (the "moment" key may be missing or None).

        Raises
        ------
        RotorEngineError
            Wrong structure: unknown or missing keys, non-numbers (``parameter`` is the path, e.g.
            "drag.values[3]").
        OutsideValidityError
            Grid sizes that do not match, grids not strictly increasing, values not finite.
        """
        if not isinstance(data, Mapping):
            raise RotorEngineError("an airfoil table must be an object with name, lift, drag, moment",
                                   parameter="airfoil")
        unknown = sorted(set(data) - {"name", "lift", "drag", "moment"})
        missing = sorted({"name", "lift", "drag"} - set(data))
        if unknown or missing:
            raise RotorEngineError(
                "an airfoil table has the keys name, lift, drag and (optionally) moment"
                + (f"; missing {missing}" if missing else "") + (f"; unknown {unknown}" if unknown else ""),
                parameter=(missing or unknown)[0])
        if not isinstance(data["name"], str):
            raise RotorEngineError("name must be a string", parameter="name")
        moment = data.get("moment")
        return cls(data["name"], _table_from_dict(data["lift"], "lift"), _table_from_dict(data["drag"], "drag"),
                   None if moment is None else _table_from_dict(moment, "moment"), source="JSON")


# --- Spanwise sections ------------------------------------------------------------------------------


@dataclass(frozen=True)
class SectionedAirfoil:
    """Different sections along the blade, blended linearly in x = r/R between neighbours.

    Parameters
    ----------
    sections : sequence of (float, Airfoil)
        (x_k, airfoil_k) pairs, x_k [-] strictly increasing and finite. At x_k the coefficients are
        airfoil_k's; between x_k and x_k+1 they are the linear blend
        c = (1 − w) c_k + w c_k+1 with w = (x − x_k)/(x_k+1 − x_k); beyond the first and last station
        they are those of the end section. The blend is of the coefficients at the same α and Mach, not
        of the geometry.
    reference_station : float
        Station whose blended lift-curve slope and zero-lift angle are reported as the airfoil's single
        values (what the closed-form, uniform-inflow analyses use) [-]; default 0.75.

    Notes
    -----
    The coefficient methods take ``x`` (station radius, broadcast against ``alpha``); ``x=None`` means
    the first section. ``stall_angle`` is the smallest stall angle of the sections that give one
    (conservative: a solver flags any station above it), None if none does.
    """

    sections: tuple[tuple[float, Any], ...]
    reference_station: float = REFERENCE_STATION

    spanwise: ClassVar[bool] = True

    def __post_init__(self) -> None:
        try:
            pairs = tuple((float(x), airfoil) for x, airfoil in self.sections)
        except (TypeError, ValueError):
            raise RotorEngineError("sections must be (x, airfoil) pairs", parameter="sections") from None
        if not pairs:
            raise OutsideValidityError("a sectioned airfoil needs at least one section", parameter="sections")
        _strictly_increasing_finite(np.array([x for x, _ in pairs]), "sections", 1)
        for i, (_, airfoil) in enumerate(pairs):
            if not (callable(getattr(airfoil, "lift_coefficient", None))
                    and callable(getattr(airfoil, "drag_coefficient", None))):
                raise RotorEngineError(f"section {i} is not an airfoil (lift_coefficient, drag_coefficient)",
                                       parameter="sections")
        _finite_real(self.reference_station, "reference_station")
        object.__setattr__(self, "sections", pairs)

    @property
    def stations(self) -> np.ndarray:
        """Section stations x_k [-]."""
        return np.array([x for x, _ in self.sections])

    def weights(self, x) -> np.ndarray:
        """Blending weights, shape (sections,) + shape(x): the piecewise-linear hat functions of the
        stations, constant beyond the ends; they sum to 1 at every x [-]."""
        x = np.asarray(x, dtype=float)
        stations = self.stations
        eye = np.eye(stations.size)
        return np.stack([np.interp(x, stations, eye[k]) for k in range(stations.size)])

    def _blend(self, method: str, alpha, mach, x):
        if x is None or len(self.sections) == 1:
            return getattr(self.sections[0][1], method)(alpha, mach)
        weights = self.weights(x)
        total = None
        for w, (_, airfoil) in zip(weights, self.sections, strict=True):
            if not w.any():
                continue
            call = getattr(airfoil, method)
            value = call(alpha, mach, x=x) if is_spanwise(airfoil) else call(alpha, mach)
            term = w * np.asarray(value, dtype=float)
            total = term if total is None else total + term
        if total is None:  # no points at all (an empty x)
            return np.zeros(np.broadcast_shapes(np.shape(alpha), np.shape(mach), np.shape(x)))
        return total

    def lift_coefficient(self, alpha, mach=None, x=None):
        """Blended C_l [-] at ``alpha`` [rad], ``mach`` [-], station ``x`` [-] (None: first section)."""
        return self._blend("lift_coefficient", alpha, mach, x)

    def drag_coefficient(self, alpha, mach=None, x=None):
        """Blended C_d [-] at ``alpha`` [rad], ``mach`` [-], station ``x`` [-] (None: first section)."""
        return self._blend("drag_coefficient", alpha, mach, x)

    def moment_coefficient(self, alpha, mach=None, x=None):
        """Blended C_m [-]; every contributing section needs a ``moment_coefficient`` (RotorEngineError if not)."""
        for i, (_, airfoil) in enumerate(self.sections):
            if not callable(getattr(airfoil, "moment_coefficient", None)):
                raise RotorEngineError(f"section {i} gives no moment coefficient", parameter="sections")
        return self._blend("moment_coefficient", alpha, mach, x)

    def out_of_range(self, alpha, mach=None, x=None) -> np.ndarray:
        """Points where a section that contributes there (weight > 0) clamped its table [bool]."""
        if x is None or len(self.sections) == 1:
            return section_out_of_range(self.sections[0][1], alpha, mach)
        weights = self.weights(x)
        shape = np.broadcast_shapes(np.shape(alpha), np.shape(mach), np.shape(x))
        outside = np.zeros(shape, dtype=bool)
        for w, (_, airfoil) in zip(weights, self.sections, strict=True):
            if w.any():
                outside |= (w > 0.0) & section_out_of_range(airfoil, alpha, mach, x)
        return outside

    def _at_reference(self, attribute: str, default=None) -> float:
        weights = self.weights(self.reference_station)
        return float(sum(w * getattr(airfoil, attribute, default)
                         for w, (_, airfoil) in zip(weights, self.sections, strict=True) if w != 0.0))

    @property
    def lift_curve_slope(self) -> float:
        """Lift-curve slope blended at ``reference_station`` [1/rad]."""
        return self._at_reference("lift_curve_slope")

    @property
    def zero_lift_angle(self) -> float:
        """Zero-lift angle blended at ``reference_station`` [rad] (0 for sections that give none)."""
        return self._at_reference("zero_lift_angle", 0.0)

    @property
    def stall_angle(self) -> float | None:
        """Smallest stall angle of the sections [rad], None when no section gives one."""
        angles = [a.stall_angle for _, a in self.sections if getattr(a, "stall_angle", None) is not None]
        return min(angles) if angles else None


def zero_lift_angle(airfoil) -> float:
    """The section's zero-lift angle α0 [rad] (0 for airfoils that do not define one)."""
    return float(getattr(airfoil, "zero_lift_angle", 0.0) or 0.0)


#: Zero-lift angles smaller than this count as a symmetric section (tables carry round-off) [rad] (0.05°).
SYMMETRIC_TOLERANCE = float(np.radians(0.05))


def require_symmetric_linear_lift(airfoil, analysis: str) -> None:
    """The closed forms of uniform-inflow descent and autorotation assume C_l = aα: refuse α0 ≠ 0."""
    if abs(zero_lift_angle(airfoil)) > SYMMETRIC_TOLERANCE:
        raise OutsideValidityError(
            f"{analysis} uses the closed forms of a symmetric section (C_l = a alpha); this airfoil has a "
            "non-zero zero-lift angle: use the BEMT method", parameter="airfoil")
