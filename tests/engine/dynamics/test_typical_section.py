"""Tests of rotor_engine.dynamics.typical_section (notes ch. 5; docs/physics/aeroelastic-stability.md §3).

Sources and tolerances:
- The physics page's typical-section points (a = −0.2, x_α = 0.1, μ = 20, r_α² = 0.24, σ_h = 0.4): V_D, the
  steady, Theodorsen and quasi-steady flutter points, quoted to 6–7 digits and compared to 1e-6 absolute; its
  Theodorsen check values C(0.1), C(1) (1e-6).
- A second form of Theodorsen's function, F + iG from the Bessel functions J and Y (Bisplinghoff–Ashley–Halfman),
  against the Hankel form (1e-12).
- The second route the page names for Theodorsen: the k-method (V–g) root of det(−ω²M + iωC + K) = 0 with
  k = ω/V, solved by scipy.optimize.root, against the p-k flutter point (1e-8).
- Closed forms: V_D = √(μr_α²/(1 + 2a)) and det K(V_D) = 0 (1e-12); U = V b ω_α for the dimensional speeds.
- The page: a bracketing eigenvalue sweep of the steady model reproduces V_F only to about one sweep step.
"""

import numpy as np
import pytest
import scipy.optimize
import scipy.special

from rotor_engine.dynamics.typical_section import (
    AERODYNAMICS,
    TypicalSection,
    divergence_reduced_speed,
    theodorsen_function,
    typical_section_flutter,
    typical_section_matrices,
)
from rotor_engine.errors import OutsideValidityError

PAGE = TypicalSection(elastic_axis=-0.2, static_unbalance=0.1, mass_ratio=20.0, radius_of_gyration_squared=0.24,
                      frequency_ratio=0.4)
TOP = 3.5  # the sweep's top for these tests: above every page flutter point and V_D = 2.83


@pytest.fixture(scope="module")
def theodorsen():
    return typical_section_flutter(PAGE, "theodorsen", max_reduced_speed=TOP)


def test_theodorsen_check_values_page():
    c = theodorsen_function([0.1, 1.0, 0.0])
    assert abs(c[0] - (0.831924 - 0.172302j)) < 1e-6
    assert abs(c[1] - (0.539435 - 0.100273j)) < 1e-6
    assert c[2] == 1.0


def test_theodorsen_hankel_form_equals_bessel_form():
    k = np.array([1e-3, 0.05, 0.3, 2.0, 10.0])
    j0, j1, y0, y1 = (scipy.special.jv(0, k), scipy.special.jv(1, k), scipy.special.yv(0, k), scipy.special.yv(1, k))
    denominator = (j1 + y0) ** 2 + (y1 - j0) ** 2
    bessel = (j1 * (j1 + y0) + y1 * (y1 - j0)) / denominator - 1j * (y1 * y0 + j1 * j0) / denominator
    assert np.allclose(theodorsen_function(k), bessel, rtol=0, atol=1e-12)


def test_divergence_speed_page_and_det_k():
    v_d = divergence_reduced_speed(PAGE)
    assert v_d == pytest.approx(2.828427, abs=1e-6)
    assert v_d == pytest.approx(np.sqrt(20 * 0.24 / (1 - 0.4)), rel=1e-14)
    stiffness = typical_section_matrices(PAGE, v_d, 1.0)[2]
    assert np.linalg.det(stiffness) == pytest.approx(0.0, abs=1e-12)


def test_no_divergence_ahead_of_quarter_chord():
    section = TypicalSection(-0.5, 0.0, 20.0, 0.24, 0.4)
    assert divergence_reduced_speed(section) is None


def test_steady_flutter_page():
    result = typical_section_flutter(PAGE, "steady", max_reduced_speed=TOP)
    assert result.reduced_flutter_speed == pytest.approx(1.842517, abs=1e-6)
    assert result.flutter_frequency_ratio == pytest.approx(0.556787, abs=1e-6)
    assert result.reduced_divergence_speed == pytest.approx(2.828427, abs=1e-6)
    # the page: the eigenvalue sweep brackets the merged-root point (first growth within one step above V_F)
    sweep = result.sweep
    first = sweep.reduced_speed[np.argmax(sweep.growth_rate.max(axis=1) > 1e-6)]
    assert 0 < first - result.reduced_flutter_speed <= 0.05 + 1e-12
    assert any("k = 0.302" in w for w in result.warnings)  # Cₖ = 1 at k ≈ 0.3 is flagged


def test_theodorsen_flutter_page(theodorsen):
    assert theodorsen.reduced_flutter_speed == pytest.approx(2.183915, abs=1e-6)
    assert theodorsen.flutter_frequency_ratio == pytest.approx(0.648984, abs=1e-6)
    assert theodorsen.reduced_frequency == pytest.approx(0.297165, abs=1e-6)
    assert theodorsen.flutter_mode == "pitch" and theodorsen.method.startswith("p-k")
    assert theodorsen.converged and theodorsen.residual < 1e-10 and theodorsen.warnings == ()


def test_theodorsen_p_k_equals_k_method_determinant_root(theodorsen):
    def determinant(z):
        v, omega = z
        m, c, k = typical_section_matrices(PAGE, v, theodorsen_function(omega / v))
        d = np.linalg.det(-omega**2 * m + 1j * omega * c + k)
        return [d.real, d.imag]

    solution = scipy.optimize.root(determinant, [2.0, 0.6], tol=1e-14)
    assert solution.success
    assert solution.x[0] == pytest.approx(theodorsen.reduced_flutter_speed, abs=1e-8)
    assert solution.x[1] == pytest.approx(theodorsen.flutter_frequency_ratio, abs=1e-8)


def test_quasi_steady_regression_page():
    result = typical_section_flutter(PAGE, "quasi_steady", max_reduced_speed=TOP)
    assert result.reduced_flutter_speed == pytest.approx(0.937649, abs=1e-6)
    assert result.flutter_frequency_ratio == pytest.approx(0.941137, abs=1e-6)
    assert any("Cₖ = 1 holds only" in w for w in result.warnings)


def test_p_k_sweep_converges_and_is_continuous(theodorsen):
    sweep = theodorsen.sweep
    assert sweep.converged.all() and (sweep.residual < 1e-12).all()
    assert sweep.mode_labels == ("plunge", "pitch")
    assert np.max(np.abs(np.diff(sweep.frequency_ratio, axis=0))) < 0.05  # no jump between branches
    # V–g data: the pitch mode is damped below V_F and unstable above it, up to the sweep's top
    below = sweep.reduced_speed < theodorsen.reduced_flutter_speed
    assert (sweep.growth_rate[below, 1] < 0).all() and (sweep.growth_rate[~below, 1] > 0).all()
    assert np.allclose(sweep.reduced_frequency, sweep.frequency_ratio / sweep.reduced_speed[:, None])


def test_dimensional_speeds_and_mode_frequency_in_hz():
    result = typical_section_flutter(PAGE, "steady", semichord=0.5, pitch_frequency=50.0, max_reduced_speed=TOP)
    assert result.flutter_speed == pytest.approx(result.reduced_flutter_speed * 0.5 * 50.0, rel=1e-14)
    assert result.divergence_speed == pytest.approx(np.sqrt(8.0) * 25.0, rel=1e-14)
    mode = result.flutter_modes[0]
    assert mode.frequency == pytest.approx(result.flutter_frequency_ratio * 50.0 / (2 * np.pi), rel=1e-14)


def test_compressibility_flag_for_fast_flutter():
    result = typical_section_flutter(PAGE, "steady", semichord=1.0, pitch_frequency=100.0, max_reduced_speed=TOP)
    assert result.flutter_speed == pytest.approx(184.2517, abs=1e-3)
    assert any("Mach 0.54" in w for w in result.warnings)


def test_no_flutter_within_the_sweep_is_reported():
    result = typical_section_flutter(PAGE, "quasi_steady", max_reduced_speed=0.5)
    assert result.reduced_flutter_speed is None and result.flutter_modes == ()
    assert any("no flutter up to" in w for w in result.warnings)


def test_registry_names_models():
    assert set(AERODYNAMICS) == {"steady", "quasi_steady", "theodorsen"}


@pytest.mark.parametrize(("arguments", "parameter", "match"), [
    ({"elastic_axis": -1.2}, "elastic_axis", "on the chord"),
    ({"radius_of_gyration_squared": 0.005}, "radius_of_gyration_squared", "exceed"),
    ({"mass_ratio": 0.0}, "mass_ratio", "positive"),
    ({"frequency_ratio": -0.4}, "frequency_ratio", "positive"),
])
def test_rejects_bad_section(arguments, parameter, match):
    base = {"elastic_axis": -0.2, "static_unbalance": 0.1, "mass_ratio": 20.0, "radius_of_gyration_squared": 0.24,
            "frequency_ratio": 0.4}
    with pytest.raises(OutsideValidityError, match=match) as error:
        TypicalSection(**{**base, **arguments})
    assert error.value.parameter == parameter


def test_rejects_bad_options():
    with pytest.raises(OutsideValidityError, match="unknown aerodynamics"):
        typical_section_flutter(PAGE, "loewy")
    with pytest.raises(OutsideValidityError, match="both the semichord and the pitch frequency") as error:
        typical_section_flutter(PAGE, "steady", semichord=0.5)
    assert error.value.parameter == "pitch_frequency"
    with pytest.raises(OutsideValidityError, match="non-negative"):
        theodorsen_function(-0.1)
