"""Regressions found by fuzzing the stability endpoints (second routes: Liouville's formula, det Φ = exp(−∫c dψ))."""

import numpy as np

from rotor_engine.dynamics.flap import FlapProperties
from rotor_engine.dynamics.floquet import floquet_flap
from rotor_engine.dynamics.pitch_flap import PitchFlapBlade, pitch_flap_stability


def test_heavily_damped_real_pair_keeps_liouville_identity():
    """γ = 50: the smaller real multiplier used to be roundoff (residual up to 1e92). In the closed-form model the
    flap damping is (γ/8)(1 + (4/3)μ sin ψ), so the product of the multipliers is det Φ = exp(−2πγ/8) at any μ."""
    result = floquet_flap(FlapProperties(lock_number=50.0, flap_frequency=1.0), np.array([0.1, 0.2, 0.3]),
                          model="closed_form")
    product = np.prod(np.asarray(result.multipliers), axis=-1)
    assert np.all(np.isfinite(np.asarray(result.residual)))
    np.testing.assert_allclose(product.real, np.exp(-2 * np.pi * 50.0 / 8), rtol=1e-8)


def test_pitch_flap_without_pitch_rate_aerodynamics_does_not_raise():
    """With pitch_rate_aero="none" and no offsets the Hurwitz determinant is pure roundoff: no ValueError."""
    blade = PitchFlapBlade(lock_number=8.0, flap_frequency=1.0, chord_ratio=0.06, radius_of_gyration=0.25)
    result = pitch_flap_stability(blade, np.array([2.0, 4.0, 8.0]), pitch_rate_aero="none")
    assert len(result.modes) > 0
