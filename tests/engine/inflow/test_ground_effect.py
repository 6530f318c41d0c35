"""Tests of rotor_engine.ground_effect (§2.5.2).

Verification sources and tolerances:
- Cheeseman & Bennett (1955), ARC R&M 3021, K₁ = 1/(1 − (R/4z)²): hand values 16/15 at z/R = 1 and
  4/3 at z/R = 0.5; forward flight K₁ = 1/(1 − (R/4z)²/(1 + (V/v_i)²)) at V/v_i = 1: 1/(1 − 1/32).
  Relative tolerance 1e-12 (closed forms, round-off only).
- The notes' §2.5.2: power ratio at constant thrust K₂ = K₁^{−3/2} and
  C_Q = σC_d0/8 + (1/√2)(C_T/K₁)^{3/2}; a rotor at constant power in ground effect carries K₁ times the
  thrust. Tolerance 1e-12.
- Hayden (1976) fit P/P_∞ = 1/(0.9926 + 0.0379(2R/z)²): at z = 2R, 1/(0.9926 + 0.0379); far from
  the ground the fit tends to 1/0.9926 (a property of the fit, not physics). Tolerance 1e-12; the far
  limit at z/R = 1e4 within 1e-8.
"""

from typing import get_args

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from rotor_engine.errors import OutsideValidityError, RotorEngineError
from rotor_engine.inflow.ground_effect import (
    GROUND_EFFECT_MODELS,
    GroundEffectModel,
    ground_effect,
    torque_coefficient_in_ground_effect,
)


def test_cheeseman_bennett_hover_at_one_radius():
    # Hand value: 1/(1 - (1/4)^2) = 16/15.
    result = ground_effect(5.0, 5.0)
    assert result.model == "cheeseman_bennett"
    assert result.thrust_ratio == pytest.approx(16.0 / 15.0, rel=1e-12)
    assert result.height_ratio == pytest.approx(1.0)
    assert result.warnings == ()


def test_cheeseman_bennett_hover_at_half_radius():
    # Hand value: 1/(1 - (1/2)^2) = 4/3, the lower end of the model's validity.
    assert ground_effect(2.0, 1.0).thrust_ratio == pytest.approx(4.0 / 3.0, rel=1e-12)


def test_cheeseman_bennett_power_ratio_is_notes_k2():
    # Notes §2.5.2: K2 = (1/K1)^{3/2}, with K1 = 16/15 at z/R = 1 by hand.
    result = ground_effect(1.0, [1.0, 0.5])
    assert result.power_ratio == pytest.approx([(15.0 / 16.0) ** 1.5, 0.75**1.5], rel=1e-12)


def test_cheeseman_bennett_forward_flight_hand_value():
    # V/v_i = 1 halves the image term: K1 = 1/(1 - (1/16)/2) = 32/31 at z/R = 1.
    result = ground_effect(1.0, 1.0, forward_speed=10.0, induced_velocity=10.0)
    assert result.speed_ratio == pytest.approx(1.0)
    assert result.thrust_ratio == pytest.approx(32.0 / 31.0, rel=1e-12)


def test_forward_speed_weakens_the_effect_and_vanishes_at_high_speed():
    # Fig. 2.11 of the notes: the effect weakens with forward speed; V -> infinity gives K1 -> 1.
    speeds = np.array([0.0, 2.0, 5.0, 10.0, 20.0, 1e6])
    k1 = ground_effect(1.0, 0.6, forward_speed=speeds, induced_velocity=8.0).thrust_ratio
    assert np.all(np.diff(k1) < 0)
    assert k1[-1] == pytest.approx(1.0, abs=1e-9)


def test_cheeseman_bennett_tends_to_one_far_from_the_ground():
    # Method of images: the image's influence decays as (R/4z)^2.
    result = ground_effect(1.0, 1e4)
    assert result.thrust_ratio == pytest.approx(1.0, abs=1e-8)
    assert result.warnings == ()


def test_hayden_at_one_diameter():
    # Hayden (1976) at z = 2R: (2R/z)^2 = 1.
    result = ground_effect(3.0, 6.0, model="hayden")
    assert result.power_ratio == pytest.approx(1.0 / (0.9926 + 0.0379), rel=1e-12)
    assert result.reference.startswith("J. S. Hayden")
    assert result.warnings == ()


def test_hayden_thrust_ratio_from_three_halves_power_law():
    # Induced power ∝ T^{3/2} (Eq. 1.1.8 with P = T v_h): T/T_inf = (P/P_inf)^{-2/3}.
    power_ratio = 1.0 / (0.9926 + 0.0379 * 4.0)  # hand value at z/R = 1
    assert ground_effect(1.0, 1.0, model="hayden").thrust_ratio == pytest.approx(power_ratio ** (-2 / 3), rel=1e-12)


def test_hayden_far_from_ground_tends_to_fit_offset_with_warning():
    # Known property of the fit: P/P_inf -> 1/0.9926 (not 1) as z -> infinity.
    result = ground_effect(1.0, 1e4, model="hayden")
    assert result.power_ratio == pytest.approx(1.0 / 0.9926, rel=1e-8)
    assert len(result.warnings) == 1 and "0.9926" in result.warnings[0]


@pytest.mark.parametrize("model", sorted(GROUND_EFFECT_MODELS))
def test_below_half_radius_is_outside_validity(model):
    with pytest.raises(OutsideValidityError, match="z/R >= 0.5") as raised:
        ground_effect(1.0, [1.0, 0.3], model=model)
    assert raised.value.indices == [1]


def test_cheeseman_bennett_undefined_at_quarter_radius():
    with pytest.raises(OutsideValidityError, match="undefined at z <= R/4"):
        ground_effect(4.0, 1.0)


def test_hayden_rejects_forward_speed():
    with pytest.raises(OutsideValidityError, match="hover only"):
        ground_effect(1.0, 1.0, model="hayden", forward_speed=5.0, induced_velocity=10.0)


def test_forward_speed_needs_induced_velocity():
    with pytest.raises(RotorEngineError, match="induced velocity"):
        ground_effect(1.0, 1.0, forward_speed=5.0)


def test_unknown_model():
    with pytest.raises(RotorEngineError, match="unknown ground-effect model"):
        ground_effect(1.0, 1.0, model="image")


def test_non_positive_height():
    with pytest.raises(OutsideValidityError, match="height above ground must be positive"):
        ground_effect(1.0, 0.0)


def test_broadcasts_height_against_speed():
    result = ground_effect(1.0, np.array([[0.6], [1.0], [2.0]]), forward_speed=[0.0, 3.0],
                           induced_velocity=9.0)
    assert result.thrust_ratio.shape == (3, 2)
    pointwise = ground_effect(1.0, 1.0, forward_speed=3.0, induced_velocity=9.0).thrust_ratio
    assert result.thrust_ratio[1, 1] == pytest.approx(pointwise, rel=1e-15)


def test_torque_coefficient_at_constant_power():
    # Notes §2.5.2: at constant power, C_T = K1 C_T_inf needs the out-of-ground-effect torque
    # σC_d0/8 + C_T_inf^{3/2}/√2 (Eq. 2.2.25).
    sigma, cd0, ct_inf = 0.08, 0.011, 0.006
    k1 = float(ground_effect(1.0, 0.8).thrust_ratio)
    cq_oge = sigma * cd0 / 8 + ct_inf**1.5 / np.sqrt(2)
    assert torque_coefficient_in_ground_effect(k1 * ct_inf, sigma, cd0, k1) == pytest.approx(cq_oge, rel=1e-12)


@given(st.floats(0.5, 50.0), st.floats(0.0, 100.0))
def test_property_cheeseman_bennett_ratios_bounded(height_ratio, speed_ratio):
    # In ground effect thrust rises (K1 >= 1) and induced power falls (K2 <= 1), both monotone toward 1.
    result = ground_effect(1.0, height_ratio, forward_speed=speed_ratio, induced_velocity=1.0)
    assert 1.0 <= result.thrust_ratio <= 4.0 / 3.0 + 1e-12
    assert result.power_ratio == pytest.approx(result.thrust_ratio**-1.5, rel=1e-12)


def test_the_model_literal_is_the_registrys_keys():
    assert get_args(GroundEffectModel) == tuple(GROUND_EFFECT_MODELS)
