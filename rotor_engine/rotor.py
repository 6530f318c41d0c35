"""Rotor geometry shared by every analysis.

A :class:`Rotor` is immutable; operating conditions (rotor speed, collective, climb rate) are passed to
the analyses separately, so one rotor serves any number of concurrent requests.

Conventions (``docs/physics/axial-flight.md``): x = r/R; the blade pitch is θ(x) = θ_0.75 + twist(x) − twist(0.75),
so the collective is the pitch at 0.75R; angles in radians, lengths in metres.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from typing import NamedTuple, Protocol

import numpy as np

from rotor_engine.airfoils.models import Airfoil, LinearAirfoil
from rotor_engine.errors import OutsideValidityError

#: Reference station of the collective pitch and of the reference chord [-].
REFERENCE_STATION = 0.75
_GAUSS_NODES, _GAUSS_WEIGHTS = np.polynomial.legendre.leggauss(32)
#: 16-point rule of the blade moments (exact for the polynomial integrands of linear chord and twist).
_MOMENT_NODES, _MOMENT_WEIGHTS = np.polynomial.legendre.leggauss(16)


class SpanwiseDistribution(Protocol):
    """A quantity along the blade, evaluated at nondimensional radius x."""

    def __call__(self, x: np.ndarray) -> np.ndarray: ...


@dataclass(frozen=True)
class Linear:
    """Linear distribution value(x) = at_root + (at_tip − at_root) x (at_root is extrapolated to x = 0)."""

    at_root: float
    at_tip: float

    @property
    def slope(self) -> float:
        return self.at_tip - self.at_root

    def __call__(self, x):
        return self.at_root + self.slope * np.asarray(x, dtype=float)


@dataclass(frozen=True)
class Tabulated:
    """Piecewise-linear interpolation of a table (x strictly increasing), held constant beyond its ends."""

    x: tuple[float, ...]
    values: tuple[float, ...]

    def __post_init__(self) -> None:
        x = np.asarray(self.x, dtype=float)
        if x.ndim != 1 or x.size < 2 or x.size != len(self.values):
            raise OutsideValidityError("a table needs at least two x and as many values", parameter="x")
        if np.any(np.diff(x) <= 0):
            raise OutsideValidityError("table x must increase strictly", parameter="x")

    def __call__(self, x):
        return np.interp(x, self.x, self.values)


def linear_twist(twist: float) -> Linear:
    """Linear twist distribution of total twist ``twist`` [rad], root (x = 0) to tip, zero at the root."""
    return Linear(0.0, twist)


def tapered_chord(chord: float, taper_ratio: float = 1.0) -> Linear:
    """Linear chord c(x) with c(0.75) = ``chord`` [m] and c(1)/c(0) = ``taper_ratio``.

    For a linear taper the chord at 0.75R equals the thrust-weighted mean chord 3∫c x² dx.
    """
    if not taper_ratio > 0:
        raise OutsideValidityError("taper ratio must be positive", parameter="taper_ratio")
    root = chord / (1.0 + REFERENCE_STATION * (taper_ratio - 1.0))
    return Linear(root, root * taper_ratio)


@dataclass(frozen=True)
class Rotor:
    """Rotor geometry and section aerodynamics.

    Parameters
    ----------
    radius : float
        Rotor radius R [m].
    blade_count : int
        Number of blades b [-].
    chord : SpanwiseDistribution
        Blade chord c(x) [m].
    twist : SpanwiseDistribution
        Geometric twist(x) [rad]; only differences matter (θ(x) = θ_0.75 + twist(x) − twist(0.75)).
    root_cutout : float
        Root cut-out x0 = r0/R [-], 0 ≤ x0 < 1.
    airfoil : Airfoil
        Section aerodynamics.
    """

    radius: float
    blade_count: int
    chord: SpanwiseDistribution
    twist: SpanwiseDistribution = field(default_factory=lambda: Linear(0.0, 0.0))
    root_cutout: float = 0.0
    airfoil: Airfoil = field(default_factory=LinearAirfoil)

    def __post_init__(self) -> None:
        if not self.radius > 0:
            raise OutsideValidityError("radius must be positive", parameter="radius")
        if self.blade_count < 1:
            raise OutsideValidityError("a rotor needs at least one blade", parameter="blade_count")
        if not 0.0 <= self.root_cutout < 1.0:
            raise OutsideValidityError("root cut-out must lie in [0, 1)", parameter="root_cutout")

    @property
    def disk_area(self) -> float:
        """Disk area A = πR² [m^2]."""
        return np.pi * self.radius**2

    def local_solidity(self, x):
        """Local solidity σ(x) = b c(x) / (πR) [-]."""
        return self.blade_count * self.chord(x) / (np.pi * self.radius)

    @cached_property
    def solidity(self) -> float:
        """Thrust-weighted solidity σ = 3∫₀¹ σ(x) x² dx [-]; equals bc/(πR) for a constant chord."""
        x = 0.5 * (_GAUSS_NODES + 1.0)
        return float(3.0 * np.sum(0.5 * _GAUSS_WEIGHTS * self.local_solidity(x) * x**2))

    @cached_property
    def moments(self) -> BladeMoments:
        """The whole blade's solidity moments over [x0, 1] (see :func:`blade_moments`), computed once."""
        return blade_moments(self)

    def pitch(self, collective, x):
        """Blade pitch θ(x) [rad] for a collective (pitch at 0.75R) [rad]; broadcasts collective against x."""
        return np.asarray(collective, dtype=float) + self.twist(x) - self.twist(REFERENCE_STATION)


class BladeMoments(NamedTuple):
    """Spanwise moments of the local solidity over [x0, upper]: ∫σx, ∫σx², ∫σ(twist − twist(0.75))x², ∫σx³."""

    s1: np.ndarray
    s2: np.ndarray
    t2: np.ndarray
    s3: np.ndarray


def blade_moments(rotor: Rotor, upper=1.0) -> BladeMoments:
    """All the closed-form BET's spanwise integrals over [x0, upper] in one 16-point Gauss–Legendre pass
    (exact for linear chord and twist); ``upper`` [-] broadcasts (Betz's B per operating point).
    ``rotor.moments`` holds the whole-blade ones (upper = 1), computed once per rotor."""
    upper = np.asarray(upper, dtype=float)
    half = 0.5 * (upper - rotor.root_cutout)
    x = rotor.root_cutout + half[..., None] * (_MOMENT_NODES + 1.0)
    weighted = half[..., None] * _MOMENT_WEIGHTS * rotor.local_solidity(x)
    x2 = x * x
    twist = rotor.twist(x) - rotor.twist(0.75)
    return BladeMoments((weighted * x).sum(-1), (weighted * x2).sum(-1), (weighted * twist * x2).sum(-1),
                    (weighted * x2 * x).sum(-1))
