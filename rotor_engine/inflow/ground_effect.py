"""Rotor hovering (and flying slowly) in ground effect, §2.5.2 of the notes.

Near the ground the induced velocity falls for a given thrust, so at constant power the thrust rises to
T = K₁T_∞ and at constant thrust the induced power falls. The notes derive, at constant power,

    C_Q = σC_d0/8 + (1/√2)(C_T/K₁)^{3/2}

and leave K₁ to a model. Two models are offered, in :data:`GROUND_EFFECT_MODELS`:

``"cheeseman_bennett"`` (default)
    Method of images, I. C. Cheeseman and W. E. Bennett, "The Effect of the Ground on a Helicopter Rotor
    in Forward Flight", Aeronautical Research Council R. & M. 3021, 1955 (publ. 1957):
    K₁ = T/T_∞ = 1/(1 − (R/(4z))²) in hover, and
    K₁ = 1/(1 − (R/(4z))²/(1 + (V/v_i)²)) with forward speed V (the notes' μ/λ_i = V/v_i).
``"hayden"``
    Empirical fit to hover flight-test data, J. S. Hayden, "The Effect of the Ground on Helicopter
    Hovering Power Required", 32nd Annual National Forum of the American Helicopter Society, 1976
    (as quoted in J. G. Leishman, *Principles of Helicopter Aerodynamics*, 2nd ed., 2006):
    P/P_∞ = 1/(0.9926 + 0.0379(2R/z)²) on the induced power at constant thrust. Hover only.

The two ratios are linked, for both models, by induced power ∝ T^{3/2} at a given rotor (hover
momentum, P_i = T^{3/2}/√(2ρA)): power ratio at constant thrust = (thrust ratio at constant power)^{−3/2}.
This is the notes' K₂ = K₁^{−3/2}. For Hayden the thrust ratio is derived from the fit as
T/T_∞ = (P/P_∞)^{−2/3}; for Cheeseman–Bennett the power ratio is K₁^{−3/2}.

Validity (heights z measured from the ground to the rotor hub plane, ratio z/R):

- Cheeseman–Bennett: undefined at z ≤ R/4 (K₁ → ∞) and known to over-predict the effect below
  z/R ≈ 0.5, so z/R < 0.5 raises :class:`~rotor_engine.errors.OutsideValidityError`. No upper limit:
  K₁ → 1 far from the ground, as it should.
- Hayden: the fit is used over 0.5 ≤ z/R ≤ 2 (about a quarter to one rotor diameter, the heights of
  the flight-test data as we read the secondary literature — an assumption, not a range printed with
  the fit). Below 0.5 it raises; above 2 the value is returned with a warning, because the fit does not
  tend to 1: far from the ground P/P_∞ → 1/0.9926 ≈ 1.0075 (and exceeds 1 above z/R ≈ 4.5), a known
  property of the fit, not physics.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal

import numpy as np

from rotor_engine.errors import OutsideValidityError, RotorEngineError, offending_indices, require

GroundEffectModel = Literal["cheeseman_bennett", "hayden"]

#: Hayden's fit constants, P/P_∞ = 1/(HAYDEN_OFFSET + HAYDEN_SLOPE (2R/z)²) [-] (notes' values).
HAYDEN_OFFSET = 0.9926
HAYDEN_SLOPE = 0.0379


def _cheeseman_bennett(height_ratio, speed_ratio):
    """K₁ = 1/(1 − (R/(4z))²/(1 + (V/v_i)²)); power ratio K₁^{−3/2} (§2.5.2)."""
    image = (0.25 / height_ratio) ** 2 / (1.0 + speed_ratio**2)  # (R/4z)² / (1 + (μ/λ_i)²)
    thrust_ratio = 1.0 / (1.0 - image)  # K₁, Cheeseman & Bennett (1955)
    return thrust_ratio, thrust_ratio**-1.5  # K₂ = K₁^{-3/2}, §2.5.2


def _hayden(height_ratio, speed_ratio):
    """P/P_∞ = 1/(0.9926 + 0.0379(2R/z)²); thrust ratio (P/P_∞)^{−2/3} (hover)."""
    power_ratio = 1.0 / (HAYDEN_OFFSET + HAYDEN_SLOPE * (2.0 / height_ratio) ** 2)  # Hayden (1976)
    return power_ratio**(-2.0 / 3.0), power_ratio  # induced power ∝ T^{3/2}


@dataclass(frozen=True)
class GroundEffectModelRecord:
    """One ground-effect model of the registry.

    Attributes
    ----------
    function : callable
        ``function(height_ratio, speed_ratio) -> (thrust_ratio, power_ratio)``, arrays [-].
    minimum_height_ratio : float
        Smallest z/R accepted [-]; below it :class:`OutsideValidityError` is raised.
    maximum_height_ratio : float
        Largest z/R of the model's validated range [-]; above it the value is returned with a warning.
    forward_flight : bool
        Whether the model accepts a forward speed (otherwise hover only).
    reference : str
        Literature source.
    below_range_note : str
        Why heights below ``minimum_height_ratio`` are refused (appended to the error).
    beyond_range_note : str
        What the model does above ``maximum_height_ratio`` (appended to the warning).
    """

    function: Callable[[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]]
    minimum_height_ratio: float
    maximum_height_ratio: float
    forward_flight: bool
    reference: str
    below_range_note: str = ""
    beyond_range_note: str = ""


#: Ground-effect models: name → record (function, validity range, reference).
GROUND_EFFECT_MODELS: dict[str, GroundEffectModelRecord] = {
    "cheeseman_bennett": GroundEffectModelRecord(
        function=_cheeseman_bennett,
        minimum_height_ratio=0.5,
        maximum_height_ratio=np.inf,
        forward_flight=True,
        reference="I. C. Cheeseman and W. E. Bennett, The Effect of the Ground on a Helicopter Rotor in "
        "Forward Flight, ARC R&M 3021, 1955",
        below_range_note="the image model is undefined at z <= R/4 and over-predicts the effect below z/R = 0.5",
    ),
    "hayden": GroundEffectModelRecord(
        function=_hayden,
        minimum_height_ratio=0.5,
        maximum_height_ratio=2.0,
        forward_flight=False,
        reference="J. S. Hayden, The Effect of the Ground on Helicopter Hovering Power Required, "
        "AHS 32nd Annual National Forum, 1976",
        below_range_note="the fit is not validated below z/R = 0.5 (an assumed range, see the module docstring)",
        beyond_range_note=f"far from the ground the fit tends to P/P_inf = 1/{HAYDEN_OFFSET} (> 1), not to 1",
    ),
}


@dataclass(frozen=True)
class GroundEffectResult:
    """Ground-effect ratios per operating point (arrays broadcast over height and speed).

    Attributes
    ----------
    thrust_ratio : ndarray
        K₁ = T/T_∞ at constant power [-].
    power_ratio : ndarray
        Induced power in over out of ground effect at constant thrust, K₂ = K₁^{−3/2} [-].
    model : str
        Registry key of the model used.
    reference : str
        Literature source of that model.
    height_ratio : ndarray
        z/R [-].
    speed_ratio : ndarray
        V/v_i, forward speed over induced velocity (the notes' μ/λ_i) [-]; 0 in hover.
    warnings : tuple of str
        Points returned outside the model's validated (but defined) range.
    """

    thrust_ratio: np.ndarray
    power_ratio: np.ndarray
    model: str
    reference: str
    height_ratio: np.ndarray
    speed_ratio: np.ndarray
    warnings: tuple[str, ...]


def below_range_reason(model: GroundEffectModel) -> str:
    """Why a height below a model's range is refused (as :func:`ground_effect`'s error says it)."""
    record = GROUND_EFFECT_MODELS[model]
    return f"the {model!r} ground-effect model needs z/R >= {record.minimum_height_ratio:g}: {record.below_range_note}"


def hover_only_reason(model: GroundEffectModel) -> str:
    """Why a forward speed is refused by a hover-only model."""
    return f"the {model!r} model covers hover only (forward_speed = 0)"


def ground_effect(
    rotor_radius: float,
    height,
    model: GroundEffectModel = "cheeseman_bennett",
    forward_speed=0.0,
    induced_velocity=None,
) -> GroundEffectResult:
    """Thrust and induced-power ratios in ground effect, §2.5.2.

    Parameters
    ----------
    rotor_radius : float
        Rotor radius R [m], > 0.
    height : array_like
        Height z of the rotor plane above the ground [m], > 0.
    model : {"cheeseman_bennett", "hayden"}
        Key of :data:`GROUND_EFFECT_MODELS`.
    forward_speed : array_like
        Forward (or wind) speed V [m/s], ≥ 0; broadcasts against ``height``. Only Cheeseman–Bennett
        accepts V > 0.
    induced_velocity : array_like, optional
        Out-of-ground-effect induced velocity v_i at the same thrust [m/s], > 0 (v_h in hover);
        required when any forward speed is non-zero.

    Returns
    -------
    GroundEffectResult

    Raises
    ------
    OutsideValidityError
        z/R below the model's minimum (see the module docstring), forward speed with a hover-only
        model, or non-positive radius, height or induced velocity.
    RotorEngineError
        Unknown model, or forward speed without an induced velocity.

    Examples
    --------
    >>> float(ground_effect(1.0, 1.0).thrust_ratio)  # 1/(1 - 1/16)
    1.0666666666666667
    """
    record = GROUND_EFFECT_MODELS.get(model)
    if record is None:
        raise RotorEngineError(
            f"unknown ground-effect model {model!r}; choose one of {sorted(GROUND_EFFECT_MODELS)}",
            parameter="model",
        )
    if not rotor_radius > 0:
        raise OutsideValidityError("rotor radius must be positive", parameter="rotor_radius")
    height, forward_speed = np.broadcast_arrays(
        np.asarray(height, dtype=float), np.asarray(forward_speed, dtype=float)
    )
    require(height > 0, OutsideValidityError, "height above ground must be positive", parameter="height")
    require(forward_speed >= 0, OutsideValidityError, "forward speed must be >= 0", parameter="forward_speed")
    moving = bool(np.any(forward_speed > 0))
    if moving and not record.forward_flight:
        raise OutsideValidityError(hover_only_reason(model), parameter="forward_speed")
    if moving and induced_velocity is None:
        raise RotorEngineError("forward speed needs the induced velocity v_i", parameter="induced_velocity")
    if induced_velocity is None:
        speed_ratio = np.zeros_like(height)
    else:
        induced_velocity = np.asarray(induced_velocity, dtype=float)
        require(induced_velocity > 0, OutsideValidityError, "induced velocity must be positive",
                parameter="induced_velocity")
        speed_ratio = forward_speed / induced_velocity  # μ/λ_i = V/v_i
    height_ratio = height / rotor_radius
    height_ratio, speed_ratio = np.broadcast_arrays(height_ratio, speed_ratio)
    require(height_ratio >= record.minimum_height_ratio, OutsideValidityError, below_range_reason(model),
            parameter="height")
    thrust_ratio, power_ratio = record.function(height_ratio, speed_ratio)
    warnings = []
    beyond = height_ratio > record.maximum_height_ratio
    if np.any(beyond):
        warnings.append(
            f"z/R above {record.maximum_height_ratio:g} at point(s) {offending_indices(beyond)}: outside "
            f"the validated range of the {model!r} model; {record.beyond_range_note}"
        )
    return GroundEffectResult(
        thrust_ratio=thrust_ratio,
        power_ratio=power_ratio,
        model=model,
        reference=record.reference,
        height_ratio=height_ratio,
        speed_ratio=speed_ratio,
        warnings=tuple(warnings),
    )


def torque_coefficient_in_ground_effect(thrust_coefficient, solidity, profile_drag_coefficient, thrust_ratio):
    """Hover torque coefficient in ground effect, C_Q = σC_d0/8 + (1/√2)(C_T/K₁)^{3/2}, §2.5.2.

    The notes' constant-power relation: a rotor giving C_T in ground effect needs the torque it would
    need for C_T∞ = C_T/K₁ out of ground effect (profile torque unchanged, Eq. 2.2.25).

    Parameters
    ----------
    thrust_coefficient : array_like
        C_T in ground effect [-], > 0.
    solidity : array_like
        σ [-], > 0.
    profile_drag_coefficient : array_like
        C_d0 [-], ≥ 0.
    thrust_ratio : array_like
        K₁ = T/T_∞ from :func:`ground_effect` [-], > 0.

    Returns
    -------
    ndarray
        C_Q [-].
    """
    ct, sigma, cd0, k1 = (np.asarray(v, dtype=float) for v in
                          (thrust_coefficient, solidity, profile_drag_coefficient, thrust_ratio))
    require(ct > 0, OutsideValidityError, "thrust coefficient must be positive", parameter="thrust_coefficient")
    require(sigma > 0, OutsideValidityError, "solidity must be positive", parameter="solidity")
    require(cd0 >= 0, OutsideValidityError, "profile drag coefficient must be >= 0",
            parameter="profile_drag_coefficient")
    require(k1 > 0, OutsideValidityError, "thrust ratio must be positive", parameter="thrust_ratio")
    return sigma * cd0 / 8.0 + (ct / k1) ** 1.5 / np.sqrt(2.0)  # §2.5.2, from Eq. (2.2.25)
