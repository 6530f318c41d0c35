"""Helicopter performance in forward flight by the energy method (notes §2.13–2.14).

Main-rotor power is the sum of induced, profile, parasite and climb power, the required shaft power adds the tail
rotor's fraction and the transmission loss (``docs/physics/forward-performance.md``)::

    P_MR = κWv_i + (σC_d0/8)ρA(ΩR)³F_0(μ) + ½ρfV³ + WV_c,    μ = V/ΩR
    P_req = (1 + k_TR)P_MR/η_m

v_i is Glauert's ideal induced velocity at λ_c = 0, v_i⁴ + V²v_i² = v_h⁴. From the power curve follow the best
endurance and best range speeds, the maximum speed for an available power, the rate of climb and the hover, absolute
and service ceilings in the service's standard atmosphere with the power lapse P_a = P_a,SL(ρ/ρ₀)^n.

Every function broadcasts over speed, weight and air density (or altitude). The speed searches scan a grid of
μ ∈ [0, 1] and refine the bracketed stationary point or crossing with a vectorised Chandrupatla root finder
(:func:`scipy.optimize.elementwise.find_root`) on the analytic derivative; ceilings use Brent's method in altitude.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from functools import partial

import numpy as np
from scipy.optimize import brentq
from scipy.optimize.elementwise import find_root

from rotor_engine import airfoils as _airfoils

from ..atmosphere import isa
from ..errors import OutsideValidityError

#: Standard sea-level density of the power lapse ρ₀ [kg/m^3].
SEA_LEVEL_DENSITY = 1.225
#: Rate of climb that defines the service ceiling, 100 ft/min [m/s].
SERVICE_CEILING_RATE = 0.508
#: Altitude interval searched for ceilings [m].
CEILING_SEARCH_RANGE = (0.0, 20_000.0)
#: Highest advance ratio searched for speeds [-].
SPEED_SEARCH_ADVANCE_RATIO = 1.0
#: Grid points of the speed scan over μ ∈ [0, SPEED_SEARCH_ADVANCE_RATIO].
SPEED_GRID_POINTS = 401
#: Validity limits: profile fits above this μ, blade loading C_T/σ, advancing-tip Mach number.
PROFILE_FIT_ADVANCE_RATIO = 0.4
BLADE_LOADING_LIMIT = 0.12
TIP_MACH_LIMIT = 0.9
#: Warning codes.
NO_LEVEL_FLIGHT = "no_level_flight"
CEILING_UNREACHABLE = "ceiling_unreachable"
HIGH_BLADE_LOADING = "high_blade_loading"
PROFILE_FIT_RANGE = "profile_fit_range"
COMPRESSIBILITY = "compressibility"
SPEED_SEARCH_LIMIT = "speed_search_limit"
CEILING_SEARCH_LIMIT = "ceiling_search_limit"

_ROOT_TOLERANCES = {"xatol": 1e-10, "xrtol": 4.0 * np.finfo(float).eps}


@dataclass(frozen=True)
class ProfileModel:
    """Profile-power factor F_0(μ) = 1 + c₂μ² + c₄μ⁴ of one drag model (notes §2.13)."""

    name: str
    mu2: float
    mu4: float
    description: str

    def factor(self, mu):
        """F_0(μ) [-]."""
        mu2 = np.asarray(mu, dtype=float) ** 2
        return 1.0 + self.mu2 * mu2 + self.mu4 * mu2**2

    def derivative(self, mu):
        """dF_0/dμ [-]."""
        mu = np.asarray(mu, dtype=float)
        return 2.0 * self.mu2 * mu + 4.0 * self.mu4 * mu**3


#: Profile-power models: API key -> F_0(μ) record.
PROFILE_MODELS: dict[str, ProfileModel] = {
    model.name: model
    for model in (
        ProfileModel("empirical_4.65", 4.65, 0.0, "1 + 4.65μ², Stepniewski & Keys' fit of yawed-drag profile power"),
        ProfileModel("reversed_exact", 3.0, 3.0 / 8.0, "1 + 3μ² + (3/8)μ⁴, tangential drag with reversed flow"),
        ProfileModel("tangential", 3.0, 0.0, "1 + 3μ², tangential drag without reversal (closed forms, trim)"),
        ProfileModel("radial_linear", 4.0, 0.0, "1 + 4μ², tangential plus linearised radial drag"),
    )
}


def _positive(value, name: str, *, allow_zero: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float | np.integer | np.floating):
        raise OutsideValidityError(f"{name} must be a real number", parameter=name)
    if not np.isfinite(value) or value < 0.0 or (value == 0.0 and not allow_zero):
        raise OutsideValidityError(f"{name} must be finite and {'non-negative' if allow_zero else 'positive'}",
                                   parameter=name)
    return float(value)


@dataclass(frozen=True)
class Helicopter:
    """A single-main-rotor helicopter for the energy method (notes §2.13–2.14).

    Parameters
    ----------
    weight : float
        Gross weight W [N] (the thrust in level flight).
    radius : float
        Main-rotor radius R [m].
    solidity : float
        Main-rotor (thrust-weighted) solidity σ [-].
    tip_speed : float
        Main-rotor tip speed ΩR [m/s].
    profile_drag_coefficient : float
        Blade profile-drag coefficient C_d0 [-].
    induced_power_factor : float
        κ [-], default 1.15.
    flat_plate_area : float
        Equivalent flat-plate drag area f [m^2], default 0.
    profile_model : str
        Key of :data:`PROFILE_MODELS`, default ``empirical_4.65``.
    tail_rotor_power_fraction : float
        k_TR, tail-rotor power as a fraction of main-rotor power [-], default 0.
    transmission_efficiency : float
        η_m ∈ (0, 1] [-], default 1.
    available_power_sea_level : float or None
        Installed power available at ρ₀ = 1.225 kg/m^3 [W]; None when not known (no ceilings, no V_max).
    power_lapse_exponent : float
        n of P_a = P_a,SL(ρ/ρ₀)^n [-], default 1.
    """

    weight: float
    radius: float
    solidity: float
    tip_speed: float
    profile_drag_coefficient: float
    induced_power_factor: float = 1.15
    flat_plate_area: float = 0.0
    profile_model: str = "empirical_4.65"
    tail_rotor_power_fraction: float = 0.0
    transmission_efficiency: float = 1.0
    available_power_sea_level: float | None = None
    power_lapse_exponent: float = 1.0

    def __post_init__(self) -> None:
        for name in ("weight", "radius", "solidity", "tip_speed", "induced_power_factor"):
            _positive(getattr(self, name), name)
        for name in ("profile_drag_coefficient", "flat_plate_area", "tail_rotor_power_fraction",
                     "power_lapse_exponent"):
            _positive(getattr(self, name), name, allow_zero=True)
        if not self.solidity < 1.0:
            raise OutsideValidityError("solidity must be below 1", parameter="solidity")
        if not 0.0 < _positive(self.transmission_efficiency, "transmission_efficiency") <= 1.0:
            raise OutsideValidityError("transmission efficiency must lie in (0, 1]",
                                       parameter="transmission_efficiency")
        if self.available_power_sea_level is not None:
            _positive(self.available_power_sea_level, "available_power_sea_level")
        if self.profile_model not in PROFILE_MODELS:
            raise OutsideValidityError(f"unknown profile model {self.profile_model!r}; choose one of "
                                       f"{sorted(PROFILE_MODELS)}", parameter="profile_model")

    @classmethod
    def from_rotor(cls, rotor, tip_speed: float, weight: float, design_density: float = SEA_LEVEL_DENSITY,
                   **options) -> Helicopter:
        """Helicopter whose σ and C_d0 come from a :class:`rotor_engine.rotor.Rotor`.

        σ is the rotor's thrust-weighted solidity; C_d0 is the airfoil's drag at x = 0.75 and the mean blade angle
        of attack in hover ᾱ = α₀ + 6C_T/(σa), C_T = W/(ρA(ΩR)²) (notes §2.2; exact for a constant-drag polynomial).

        Parameters
        ----------
        rotor : Rotor
            Main rotor (radius, solidity, airfoil).
        tip_speed : float
            ΩR [m/s].
        weight : float
            W [N].
        design_density : float
            ρ at which ᾱ is taken [kg/m^3], default 1.225.
        **options
            The other :class:`Helicopter` fields.
        """
        _positive(design_density, "design_density")
        solidity = float(rotor.solidity)
        ct = _positive(weight, "weight") / (design_density * np.pi * rotor.radius**2 * _positive(tip_speed,
                                                                                              "tip_speed") ** 2)
        airfoil = rotor.airfoil
        alpha = _airfoils.zero_lift_angle(airfoil) + 6.0 * ct / (solidity * airfoil.lift_curve_slope)
        cd0 = float(_airfoils.section_drag_coefficient(airfoil, alpha, x=0.75))
        return cls(weight=weight, radius=rotor.radius, solidity=solidity, tip_speed=tip_speed,
                   profile_drag_coefficient=cd0, **options)

    @property
    def disk_area(self) -> float:
        """A = πR² [m^2]."""
        return float(np.pi * self.radius**2)

    @property
    def profile(self) -> ProfileModel:
        """The selected profile-power model."""
        return PROFILE_MODELS[self.profile_model]

    @property
    def power_ratio(self) -> float:
        """(1 + k_TR)/η_m: required shaft power per unit main-rotor power [-]."""
        return (1.0 + self.tail_rotor_power_fraction) / self.transmission_efficiency


class _Result:
    """Result base: 0-d arrays and numpy scalars in the fields become plain floats (scalar in, scalar out)."""

    def __post_init__(self) -> None:
        for item in fields(self):
            value = getattr(self, item.name)
            if isinstance(value, np.ndarray | np.floating) and np.ndim(value) == 0:
                object.__setattr__(self, item.name, float(value))


@dataclass(frozen=True)
class PowerResult(_Result):
    """Power required by the energy method (notes §2.13), each entry broadcast over the inputs.

    Attributes
    ----------
    advance_ratio : ndarray
        μ = V/ΩR [-].
    ct : ndarray
        C_T = W/(ρA(ΩR)²) [-].
    blade_loading : ndarray
        C_T/σ [-].
    induced_velocity : ndarray
        κv_i, the induced velocity including κ [m/s].
    induced_power, profile_power, parasite_power, climb_power : ndarray
        κWv_i, (σC_d0/8)ρA(ΩR)³F_0(μ), ½ρfV³, WV_c [W].
    main_rotor_power : ndarray
        P_MR, their sum [W].
    required_power : ndarray
        P_req = (1 + k_TR)P_MR/η_m [W].
    warnings : tuple of str
        ``profile_fit_range`` (μ > 0.4), ``high_blade_loading`` (C_T/σ > 0.12), ``compressibility``.
    """

    advance_ratio: np.ndarray
    ct: np.ndarray
    blade_loading: np.ndarray
    induced_velocity: np.ndarray
    induced_power: np.ndarray
    profile_power: np.ndarray
    parasite_power: np.ndarray
    climb_power: np.ndarray
    main_rotor_power: np.ndarray
    required_power: np.ndarray
    warnings: tuple[str, ...]


def _weight(helicopter: Helicopter, weight) -> np.ndarray:
    weight = np.asarray(helicopter.weight if weight is None else weight, dtype=float)
    if not np.all(np.isfinite(weight)) or np.any(weight <= 0.0):
        raise OutsideValidityError("weight must be finite and positive", parameter="weight")
    return weight


def _density(air_density) -> np.ndarray:
    rho = np.asarray(air_density, dtype=float)
    if not np.all(np.isfinite(rho)) or np.any(rho <= 0.0):
        raise OutsideValidityError("air density must be finite and positive", parameter="air_density")
    return rho


def _power(power) -> np.ndarray:
    power = np.asarray(power, dtype=float)
    if not np.all(np.isfinite(power)) or np.any(power <= 0.0):
        raise OutsideValidityError("available power must be finite and positive", parameter="available_power")
    return power


def _speed(speed, name: str = "speed") -> np.ndarray:
    speed = np.asarray(speed, dtype=float)
    if not np.all(np.isfinite(speed)) or np.any(speed < 0.0):
        raise OutsideValidityError(f"{name} must be finite and non-negative", parameter=name)
    return speed


def hover_induced_velocity(helicopter: Helicopter, air_density, weight=None) -> np.ndarray:
    """Ideal hover induced velocity v_h = √(W/(2ρA)) [m/s] (notes Eq. 1.1.8), ρ [kg/m^3], W [N] (broadcasts)."""
    return np.sqrt(_weight(helicopter, weight) / (2.0 * _density(air_density) * helicopter.disk_area))  # Eq. (1.1.8)


def forward_induced_velocity(speed, hover_velocity) -> np.ndarray:
    """Glauert's ideal induced velocity at λ_c = 0: v_i² = −V²/2 + √(V⁴/4 + v_h⁴) [m/s] (notes §2.8).

    Written as v_h⁴/(V²/2 + √(V⁴/4 + v_h⁴)) to avoid cancellation at high speed
    (``docs/physics/forward-performance.md``).

    Parameters
    ----------
    speed : array_like
        Airspeed V [m/s].
    hover_velocity : array_like
        v_h [m/s], > 0.
    """
    v2 = np.asarray(speed, dtype=float) ** 2
    vh4 = np.asarray(hover_velocity, dtype=float) ** 4
    return np.sqrt(vh4 / (0.5 * v2 + np.sqrt(0.25 * v2**2 + vh4)))  # v_i⁴ + V²v_i² = v_h⁴


def _profile_power_hover(helicopter: Helicopter, rho):
    """(σC_d0/8)ρA(ΩR)³ [W], the hover profile power (notes Eq. 2.2.25)."""
    return helicopter.solidity * helicopter.profile_drag_coefficient / 8.0 * rho * helicopter.disk_area \
        * helicopter.tip_speed**3


def _level_power(v, rho, weight, *, helicopter: Helicopter):
    """Level-flight main-rotor power P_MR(V) [W] (elementwise; for the root finders)."""
    vh = np.sqrt(weight / (2.0 * rho * helicopter.disk_area))
    induced = helicopter.induced_power_factor * weight * forward_induced_velocity(v, vh)
    profile = _profile_power_hover(helicopter, rho) * helicopter.profile.factor(v / helicopter.tip_speed)
    return induced + profile + 0.5 * rho * helicopter.flat_plate_area * v**3


def _level_power_slope(v, rho, weight, *, helicopter: Helicopter):
    """dP_MR/dV [W s/m] of level flight: κW dv_i/dV + P₀F_0′(μ)/ΩR + (3/2)ρfV², dv_i/dV = −Vv_i/(2v_i² + V²)."""
    vh = np.sqrt(weight / (2.0 * rho * helicopter.disk_area))
    vi = forward_induced_velocity(v, vh)
    induced = -helicopter.induced_power_factor * weight * v * vi / (2.0 * vi**2 + v**2)
    profile = _profile_power_hover(helicopter, rho) * helicopter.profile.derivative(v / helicopter.tip_speed) \
        / helicopter.tip_speed
    return induced + profile + 1.5 * rho * helicopter.flat_plate_area * v**2


def _validity_warnings(helicopter: Helicopter, mu, blade_loading, speed_of_sound=None) -> list[str]:
    warnings = []
    if np.any(mu > PROFILE_FIT_ADVANCE_RATIO):
        warnings.append(PROFILE_FIT_RANGE)
    if np.any(blade_loading > BLADE_LOADING_LIMIT):
        warnings.append(HIGH_BLADE_LOADING)
    if speed_of_sound is not None and np.any((1.0 + mu) * helicopter.tip_speed / speed_of_sound > TIP_MACH_LIMIT):
        warnings.append(COMPRESSIBILITY)
    return warnings


def power_required(helicopter: Helicopter, speed, air_density, climb_rate=0.0, weight=None,
                   speed_of_sound=None) -> PowerResult:
    """Power required in steady flight by the energy method (broadcasts over every array input).

    P_MR = κWv_i + (σC_d0/8)ρA(ΩR)³F_0(μ) + ½ρfV³ + WV_c, P_req = (1 + k_TR)P_MR/η_m (notes §2.13;
    ``docs/physics/forward-performance.md``). At V = 0 the climb uses axial momentum: κWv + WV_c with
    v = −V_c/2 + √(V_c²/4 + v_h²) (notes §2.3).

    Parameters
    ----------
    helicopter : Helicopter
        The aircraft.
    speed : array_like
        Airspeed V ≥ 0 [m/s].
    air_density : array_like
        ρ [kg/m^3].
    climb_rate : array_like
        V_c [m/s], positive up; must be ≥ 0 at V = 0 (axial descent belongs to the descent models).
    weight : array_like, optional
        W [N], overriding ``helicopter.weight``.
    speed_of_sound : array_like, optional
        c [m/s]; enables the ``compressibility`` flag ((1 + μ)ΩR/c > 0.9).

    Returns
    -------
    PowerResult
    """
    v = _speed(speed)
    rho = _density(air_density)
    w = _weight(helicopter, weight)
    vc = np.asarray(climb_rate, dtype=float)
    if not np.all(np.isfinite(vc)):
        raise OutsideValidityError("climb rate must be finite", parameter="climb_rate")
    v, rho, w, vc = np.broadcast_arrays(v, rho, w, vc)
    if np.any((v == 0.0) & (vc < 0.0)):
        raise OutsideValidityError("axial descent (V = 0, V_c < 0) is outside the energy method; use the descent "
                                   "models", parameter="climb_rate")
    vh = np.sqrt(w / (2.0 * rho * helicopter.disk_area))  # Eq. (1.1.8)
    axial = (v == 0.0) & (vc > 0.0)
    vc_axial = np.where(axial, vc, 0.0)
    vi_axial = -vc_axial / 2.0 + np.sqrt(vc_axial**2 / 4.0 + vh**2)  # Eq. (2.5.51) solved for v
    vi = np.where(axial, vi_axial, forward_induced_velocity(v, vh))  # §2.8 with λ_c = 0
    mu = v / helicopter.tip_speed
    induced_velocity = helicopter.induced_power_factor * vi
    induced = w * induced_velocity  # κWv_i
    profile = _profile_power_hover(helicopter, rho) * helicopter.profile.factor(mu)  # (σC_d0/8)ρA(ΩR)³F_0(μ)
    parasite = 0.5 * rho * helicopter.flat_plate_area * v**3  # ½ρfV³
    climb = w * vc  # WV_c
    main_rotor = induced + profile + parasite + climb
    ct = w / (rho * helicopter.disk_area * helicopter.tip_speed**2)
    blade_loading = ct / helicopter.solidity
    return PowerResult(
        advance_ratio=mu, ct=ct, blade_loading=blade_loading, induced_velocity=induced_velocity,
        induced_power=induced, profile_power=profile, parasite_power=parasite, climb_power=climb,
        main_rotor_power=main_rotor,
        required_power=helicopter.power_ratio * main_rotor,  # P_req = (1 + k_TR)P_MR/η_m
        warnings=tuple(_validity_warnings(helicopter, mu, blade_loading, speed_of_sound)),
    )


def available_power(helicopter: Helicopter, air_density) -> np.ndarray:
    """Available shaft power P_a = P_a,SL(ρ/ρ₀)^n [W], ρ₀ = 1.225 kg/m^3, ρ [kg/m^3] (notes §2.14).

    Raises
    ------
    OutsideValidityError
        The helicopter has no ``available_power_sea_level``.
    """
    if helicopter.available_power_sea_level is None:
        raise OutsideValidityError("the helicopter has no available power", parameter="available_power_sea_level")
    return helicopter.available_power_sea_level * (_density(air_density) / SEA_LEVEL_DENSITY) \
        ** helicopter.power_lapse_exponent  # P_a = P_a,SL(ρ/ρ₀)^n


# --- speeds ---------------------------------------------------------------------------------------


@dataclass(frozen=True)
class SpeedResult(_Result):
    """An optimum or limiting speed and the power required there.

    Attributes
    ----------
    speed : ndarray
        V [m/s]; NaN where none exists.
    required_power : ndarray
        P_req at that speed [W] (NaN where none).
    main_rotor_power : ndarray
        P_MR at that speed [W].
    advance_ratio : ndarray
        μ = V/ΩR [-].
    warnings : tuple of str
        As :class:`PowerResult`, plus ``no_level_flight`` / ``speed_search_limit`` where the search found no root.
    """

    speed: np.ndarray
    required_power: np.ndarray
    main_rotor_power: np.ndarray
    advance_ratio: np.ndarray
    warnings: tuple[str, ...]


def _speed_grid(helicopter: Helicopter) -> np.ndarray:
    return np.linspace(0.0, SPEED_SEARCH_ADVANCE_RATIO * helicopter.tip_speed, SPEED_GRID_POINTS)


def _refine(function, grid, index, args, fallback):
    """Root of ``function`` in [grid[index − 1], grid[index + 1]] (vectorised); ``fallback`` where unbracketed."""
    low = grid[np.clip(index - 1, 0, grid.size - 1)]
    high = grid[np.clip(index + 1, 0, grid.size - 1)]
    result = find_root(function, (low, high), args=args, tolerances=_ROOT_TOLERANCES)
    return np.where(result.success, result.x, fallback)


def _speed_result(helicopter: Helicopter, speed, rho, weight, extra=()) -> SpeedResult:
    found = np.isfinite(speed)
    power = _level_power(np.where(found, speed, 0.0), rho, weight, helicopter=helicopter)
    power = np.where(found, power, np.nan)
    mu = speed / helicopter.tip_speed
    blade_loading = weight / (rho * helicopter.disk_area * helicopter.tip_speed**2 * helicopter.solidity)
    warnings = _validity_warnings(helicopter, np.where(found, mu, 0.0), blade_loading) + list(extra)
    return SpeedResult(speed=speed, required_power=helicopter.power_ratio * power, main_rotor_power=power,
                       advance_ratio=mu, warnings=tuple(warnings))


def _conditions(helicopter: Helicopter, air_density, weight):
    rho, w = np.broadcast_arrays(_density(air_density), _weight(helicopter, weight))
    return rho, w


def best_endurance(helicopter: Helicopter, air_density, weight=None) -> SpeedResult:
    """Best-endurance speed V_be = argmin_V P_req(V) in level flight and its power (broadcasts).

    Solved as dP_MR/dV = 0 (notes §2.14; ``docs/physics/forward-performance.md``). V_be = 0 when hover needs the
    least power.

    Parameters
    ----------
    helicopter : Helicopter
        The aircraft.
    air_density : array_like
        ρ [kg/m^3].
    weight : array_like, optional
        W [N], overriding ``helicopter.weight``.
    """
    rho, w = _conditions(helicopter, air_density, weight)
    grid = _speed_grid(helicopter)
    index = np.argmin(_level_power(grid, rho[..., None], w[..., None], helicopter=helicopter), axis=-1)
    slope = partial(_level_power_slope, helicopter=helicopter)
    speed = np.where(index == 0, 0.0, _refine(slope, grid, index, (rho, w), grid[index]))  # dP/dV = 0
    extra = (SPEED_SEARCH_LIMIT,) if np.any(index == grid.size - 1) else ()
    return _speed_result(helicopter, speed, rho, w, extra)


def _range_condition(v, rho, weight, *, helicopter: Helicopter):
    """V dP/dV − P: zero at the best-range speed (the tangent from the origin)."""
    return v * _level_power_slope(v, rho, weight, helicopter=helicopter) - _level_power(v, rho, weight,
                                                                                       helicopter=helicopter)


def best_range(helicopter: Helicopter, air_density, weight=None) -> SpeedResult:
    """Best-range speed V_br = argmin_V P_req/V in level flight and its power (broadcasts).

    Solved as dP/dV = P/V (notes §2.14; ``docs/physics/forward-performance.md``).

    Parameters
    ----------
    helicopter : Helicopter
        The aircraft.
    air_density : array_like
        ρ [kg/m^3].
    weight : array_like, optional
        W [N], overriding ``helicopter.weight``.
    """
    rho, w = _conditions(helicopter, air_density, weight)
    grid = _speed_grid(helicopter)
    per_speed = _level_power(grid[1:], rho[..., None], w[..., None], helicopter=helicopter) / grid[1:]
    index = 1 + np.argmin(per_speed, axis=-1)
    condition = partial(_range_condition, helicopter=helicopter)
    speed = _refine(condition, grid, index, (rho, w), grid[index])  # dP/dV = P/V
    extra = (SPEED_SEARCH_LIMIT,) if np.any(index == grid.size - 1) else ()
    return _speed_result(helicopter, speed, rho, w, extra)


def _power_excess(v, rho, weight, main_rotor_available, *, helicopter: Helicopter):
    return _level_power(v, rho, weight, helicopter=helicopter) - main_rotor_available


def max_speed(helicopter: Helicopter, available_power, air_density, weight=None) -> SpeedResult:
    """Maximum level speed: the largest V with P_req(V) = P_a (broadcasts).

    (1 + k_TR)P_MR(V)/η_m = P_a (notes §2.14; ``docs/physics/forward-performance.md``). NaN and
    ``no_level_flight`` where the power does not suffice at any speed; NaN and ``speed_search_limit`` where it still
    exceeds the requirement at μ = 1.

    Parameters
    ----------
    helicopter : Helicopter
        The aircraft.
    available_power : array_like
        Shaft power available P_a [W].
    air_density : array_like
        ρ [kg/m^3].
    weight : array_like, optional
        W [N], overriding ``helicopter.weight``.
    """
    rho, w, power = np.broadcast_arrays(_density(air_density), _weight(helicopter, weight), _power(available_power))
    rotor_power = power / helicopter.power_ratio  # main-rotor share of P_a
    grid = _speed_grid(helicopter)
    excess = _power_excess(grid, rho[..., None], w[..., None], rotor_power[..., None], helicopter=helicopter)
    crossing = (excess[..., :-1] <= 0.0) & (excess[..., 1:] > 0.0)
    has_root = crossing.any(axis=-1)
    last = grid.size - 2 - np.argmax(crossing[..., ::-1], axis=-1)  # last upward crossing: the largest root
    result = find_root(partial(_power_excess, helicopter=helicopter), (grid[last], grid[last + 1]),
                       args=(rho, w, rotor_power),
                       tolerances=_ROOT_TOLERANCES)
    beyond = excess[..., -1] <= 0.0
    speed = np.where(has_root & ~beyond & result.success, result.x, np.nan)
    extra = [NO_LEVEL_FLIGHT] if np.any(~has_root & ~beyond) else []
    if np.any(beyond):
        extra.append(SPEED_SEARCH_LIMIT)
    return _speed_result(helicopter, speed, rho, w, extra)


@dataclass(frozen=True)
class RateOfClimb(_Result):
    """Rate of climb by the energy method.

    Attributes
    ----------
    rate_of_climb : ndarray
        ROC = (P_aη_m/(1 + k_TR) − P_MR,level)/W [m/s].
    speed : ndarray
        V [m/s] (for the maximum: the best-endurance speed).
    available_power : ndarray
        P_a [W].
    warnings : tuple of str
    """

    rate_of_climb: np.ndarray
    speed: np.ndarray
    available_power: np.ndarray
    warnings: tuple[str, ...]


def rate_of_climb(helicopter: Helicopter, speed, available_power, air_density, weight=None) -> RateOfClimb:
    """Rate of climb against speed, ROC(V) = (P_aη_m/(1 + k_TR) − P_MR,level(V))/W (broadcasts).

    Notes §2.14, ``docs/physics/forward-performance.md``; the climb power is WV_c, the induced power that of level
    flight.

    Parameters
    ----------
    helicopter : Helicopter
        The aircraft.
    speed : array_like
        V [m/s].
    available_power : array_like
        P_a [W].
    air_density : array_like
        ρ [kg/m^3].
    weight : array_like, optional
        W [N], overriding ``helicopter.weight``.
    """
    level = power_required(helicopter, speed, air_density, weight=weight)
    power = _power(available_power)
    w = _weight(helicopter, weight)
    roc = (power / helicopter.power_ratio - level.main_rotor_power) / w  # ROC = (P_aη/(1 + k_TR) − P_MR)/W
    return RateOfClimb(rate_of_climb=roc, speed=np.broadcast_to(level.advance_ratio * helicopter.tip_speed,
                                                                  roc.shape),
                       available_power=np.broadcast_to(power, roc.shape), warnings=level.warnings)


def max_rate_of_climb(helicopter: Helicopter, available_power, air_density, weight=None) -> RateOfClimb:
    """Maximum rate of climb and its speed (the best-endurance speed, where P_MR is least) (broadcasts).

    ROC_max = (P_aη_m/(1 + k_TR) − min_V P_MR)/W (notes §2.14; ``docs/physics/forward-performance.md``).

    Parameters
    ----------
    helicopter : Helicopter
        The aircraft.
    available_power : array_like
        P_a [W].
    air_density : array_like
        ρ [kg/m^3].
    weight : array_like, optional
        W [N], overriding ``helicopter.weight``.
    """
    best = best_endurance(helicopter, air_density, weight)
    power = _power(available_power)
    w = _weight(helicopter, weight)
    roc = (power / helicopter.power_ratio - best.main_rotor_power) / w
    return RateOfClimb(rate_of_climb=roc, speed=np.broadcast_to(best.speed, roc.shape),
                       available_power=np.broadcast_to(power, roc.shape), warnings=best.warnings)


# --- ceilings -------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Ceilings(_Result):
    """Hover (OGE), absolute and service ceilings in the standard atmosphere (geometric altitude).

    Attributes
    ----------
    hover_ceiling, absolute_ceiling, service_ceiling : ndarray
        Altitudes [m]; NaN where unreachable (``ceiling_unreachable``) or above 20 km (``ceiling_search_limit``).
    absolute_ceiling_speed, service_ceiling_speed : ndarray
        Best-endurance speed at those ceilings [m/s].
    hover_ceiling_blade_loading, absolute_ceiling_blade_loading, service_ceiling_blade_loading : ndarray
        C_T/σ at each ceiling [-] (``high_blade_loading`` above 0.12).
    warnings : tuple of str
    """

    hover_ceiling: np.ndarray
    absolute_ceiling: np.ndarray
    service_ceiling: np.ndarray
    absolute_ceiling_speed: np.ndarray
    service_ceiling_speed: np.ndarray
    hover_ceiling_blade_loading: np.ndarray
    absolute_ceiling_blade_loading: np.ndarray
    service_ceiling_blade_loading: np.ndarray
    warnings: tuple[str, ...]


def _isa_density(altitude: float, temperature_offset: float) -> float:
    return isa(float(altitude), float(temperature_offset)).density


def _hover_margin(altitude, helicopter, weight, temperature_offset):
    """P_a(h) − P_req(0, ρ(h)) [W]."""
    rho = _isa_density(altitude, temperature_offset)
    hover = helicopter.power_ratio * _level_power(0.0, rho, weight, helicopter=helicopter)
    return float(available_power(helicopter, rho) - hover)


def _climb_margin(altitude, helicopter, weight, temperature_offset, rate):
    """max_V ROC(h) − rate [m/s]."""
    rho = _isa_density(altitude, temperature_offset)
    best = max_rate_of_climb(helicopter, available_power(helicopter, rho), rho, weight)
    return float(best.rate_of_climb) - rate


def _ceiling(margin, args) -> tuple[float, str | None]:
    low, high = CEILING_SEARCH_RANGE
    if margin(low, *args) < 0.0:
        return np.nan, CEILING_UNREACHABLE
    if margin(high, *args) > 0.0:
        return np.nan, CEILING_SEARCH_LIMIT
    return brentq(margin, low, high, args=args, xtol=1e-7, rtol=4.0 * np.finfo(float).eps), None


def ceilings(helicopter: Helicopter, weight=None, temperature_offset=0.0) -> Ceilings:
    """Hover (OGE), absolute and service ceilings (broadcasts over weight and ISA temperature offset).

    Hover: P_req(0, ρ(h)) = P_a(h); absolute / service: max_V ROC(h) = 0 / 0.508 m/s, P_a(h) = P_a,SL(ρ/ρ₀)^n,
    ρ(h) of the ICAO standard atmosphere at geometric altitude h; Brent's method on [0, 20 km] (notes §2.14;
    ``docs/physics/forward-performance.md``).

    Parameters
    ----------
    helicopter : Helicopter
        The aircraft (needs ``available_power_sea_level``).
    weight : array_like, optional
        W [N], overriding ``helicopter.weight``.
    temperature_offset : array_like
        ISA temperature offset ΔT [K].
    """
    available_power(helicopter, SEA_LEVEL_DENSITY)  # raises without an available power
    w, offset = np.broadcast_arrays(_weight(helicopter, weight), np.asarray(temperature_offset, dtype=float))
    names = ("hover", "absolute", "service")
    values = {name: np.empty(w.shape) for name in names}
    warnings: list[str] = []
    for index in np.ndindex(w.shape):
        cases = ((_hover_margin, (helicopter, w[index], offset[index])),
                 (_climb_margin, (helicopter, w[index], offset[index], 0.0)),
                 (_climb_margin, (helicopter, w[index], offset[index], SERVICE_CEILING_RATE)))
        for name, (margin, args) in zip(names, cases, strict=True):
            values[name][index], flag = _ceiling(margin, args)
            if flag and flag not in warnings:
                warnings.append(flag)
    density = {name: _vectorised_density(values[name], offset) for name in names}
    loading = {name: w / (density[name] * helicopter.disk_area * helicopter.tip_speed**2 * helicopter.solidity)
               for name in names}
    speeds = {name: _ceiling_speed(helicopter, density[name], w) for name in ("absolute", "service")}
    if any(np.any(loading[name] > BLADE_LOADING_LIMIT) for name in names):
        warnings.append(HIGH_BLADE_LOADING)
    return Ceilings(
        hover_ceiling=values["hover"], absolute_ceiling=values["absolute"], service_ceiling=values["service"],
        absolute_ceiling_speed=speeds["absolute"], service_ceiling_speed=speeds["service"],
        hover_ceiling_blade_loading=loading["hover"], absolute_ceiling_blade_loading=loading["absolute"],
        service_ceiling_blade_loading=loading["service"], warnings=tuple(warnings),
    )


def _vectorised_density(altitude: np.ndarray, offset: np.ndarray) -> np.ndarray:
    """ρ(h) of the ISA, NaN where h is NaN."""
    out = np.full(altitude.shape, np.nan)
    for index in np.ndindex(altitude.shape):
        if np.isfinite(altitude[index]):
            out[index] = _isa_density(altitude[index], offset[index])
    return out


def _ceiling_speed(helicopter: Helicopter, rho: np.ndarray, weight: np.ndarray) -> np.ndarray:
    found = np.isfinite(rho)
    speed = best_endurance(helicopter, np.where(found, rho, SEA_LEVEL_DENSITY), weight).speed
    return np.where(found, speed, np.nan)


# --- everything at one altitude --------------------------------------------------------------------


@dataclass(frozen=True)
class PerformanceResult(_Result):
    """Performance summary of a helicopter at an altitude (notes §2.13–2.14), broadcast over weight and altitude.

    Attributes
    ----------
    air_density : ndarray
        ρ [kg/m^3] at the altitude.
    hover_power : ndarray
        P_req in hover (OGE) [W].
    best_endurance_speed, best_endurance_power : ndarray
        V_be [m/s], P_req(V_be) [W].
    best_range_speed, best_range_power : ndarray
        V_br [m/s], P_req(V_br) [W].
    available_power : ndarray or None
        P_a at the altitude [W]; None (and the rest below None) without ``available_power_sea_level``.
    max_speed : ndarray or None
        V_max [m/s] (NaN: ``no_level_flight``).
    max_rate_of_climb, max_rate_of_climb_speed : ndarray or None
        ROC_max [m/s] and its speed [m/s].
    ceilings : Ceilings or None
        Hover, absolute and service ceilings, their speeds and blade loadings.
    warnings : tuple of str
        ``no_level_flight``, ``ceiling_unreachable``, ``high_blade_loading``, ``profile_fit_range``,
        ``compressibility`` and the search-limit flags.
    """

    air_density: np.ndarray
    hover_power: np.ndarray
    best_endurance_speed: np.ndarray
    best_endurance_power: np.ndarray
    best_range_speed: np.ndarray
    best_range_power: np.ndarray
    available_power: np.ndarray | None
    max_speed: np.ndarray | None
    max_rate_of_climb: np.ndarray | None
    max_rate_of_climb_speed: np.ndarray | None
    ceilings: Ceilings | None
    warnings: tuple[str, ...]


def performance(helicopter: Helicopter, altitude=0.0, temperature_offset=0.0, weight=None) -> PerformanceResult:
    """Hover power, best speeds, maximum speed, maximum climb rate and ceilings (broadcasts over W and h).

    Energy method of notes §2.13–2.14 (``docs/physics/forward-performance.md``) in the ICAO standard atmosphere.

    Parameters
    ----------
    helicopter : Helicopter
        The aircraft.
    altitude : array_like
        Geometric altitude h [m].
    temperature_offset : array_like
        ISA temperature offset ΔT [K].
    weight : array_like, optional
        W [N], overriding ``helicopter.weight``.
    """
    w = _weight(helicopter, weight)
    h, offset = np.broadcast_arrays(np.asarray(altitude, dtype=float), np.asarray(temperature_offset, dtype=float))
    states = np.empty(h.shape, dtype=object)
    for index in np.ndindex(h.shape):
        states[index] = isa(float(h[index]), float(offset[index]))
    rho = np.vectorize(lambda state: state.density, otypes=[float])(states)
    sound = np.vectorize(lambda state: state.speed_of_sound, otypes=[float])(states)
    rho, w_b, sound = np.broadcast_arrays(rho, w, sound)

    hover = power_required(helicopter, 0.0, rho, weight=w_b)
    endurance = best_endurance(helicopter, rho, w_b)
    best = best_range(helicopter, rho, w_b)
    warnings = list(hover.warnings + endurance.warnings + best.warnings)
    fastest = climb = ceiling = power = None
    if helicopter.available_power_sea_level is not None:
        power = available_power(helicopter, rho)
        fastest = max_speed(helicopter, power, rho, w_b)
        climb = max_rate_of_climb(helicopter, power, rho, w_b)
        ceiling = ceilings(helicopter, w, temperature_offset)
        warnings += list(fastest.warnings + climb.warnings + ceiling.warnings)
    reported = [endurance.speed, best.speed] + ([fastest.speed] if fastest is not None else [])
    tip_mach = [(1.0 + np.nan_to_num(v) / helicopter.tip_speed) * helicopter.tip_speed / sound for v in reported]
    if any(np.any(m > TIP_MACH_LIMIT) for m in tip_mach):
        warnings.append(COMPRESSIBILITY)
    return PerformanceResult(
        air_density=rho, hover_power=hover.required_power,
        best_endurance_speed=endurance.speed, best_endurance_power=endurance.required_power,
        best_range_speed=best.speed, best_range_power=best.required_power,
        available_power=power, max_speed=None if fastest is None else fastest.speed,
        max_rate_of_climb=None if climb is None else climb.rate_of_climb,
        max_rate_of_climb_speed=None if climb is None else climb.speed,
        ceilings=ceiling, warnings=tuple(dict.fromkeys(warnings)),
    )

