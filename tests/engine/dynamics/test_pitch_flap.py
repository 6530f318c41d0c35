"""Tests of rotor_engine.dynamics.pitch_flap (notes §5.1–5.3; docs/physics/aeroelastic-stability.md §2).

Sources and tolerances:
- The physics page's pitch–flap table (γ = 8, ν_β = 1, c̄ = 0.06, k_f/c = 0.25, a = 2π), its eigenvalues at
  ν_θ = 4, its decoupled check and its pitch_rate_aero sensitivity cases: quoted to 6 significant digits, so
  compared to 6e-6 absolute.
- Closed forms: I_f* = 3(k_f/R)² (6.75e-4 on the page); the decoupled (x_I = x_A = 0) system is block-triangular,
  so its roots are those of two quadratics (1e-12); det K = 0 at the divergence closed form (1e-12).
- Second route named by the page: the Routh–Hurwitz determinant Δ₃ of det(Ms² + Cs + K), here expanded
  independently with numpy polynomial products, against the eigenvalue sweep (1e-9 on ν_θ and ω).
"""

import numpy as np
import pytest
import scipy.optimize

from rotor_engine.dynamics.pitch_flap import (
    PITCH_RATE_AERO,
    PitchFlapBlade,
    characteristic_quartic,
    divergence_torsion_frequency,
    pitch_flap_matrices,
    pitch_flap_stability,
)
from rotor_engine.errors import OutsideValidityError

PAGE_BLADE = {"lock_number": 8.0, "flap_frequency": 1.0, "chord_ratio": 0.06, "radius_of_gyration": 0.25,
              "lift_curve_slope": 2 * np.pi}


def blade(x_a=0.0, x_i=0.0, k_p=0.0) -> PitchFlapBlade:
    return PitchFlapBlade(**PAGE_BLADE, aerodynamic_center_offset=x_a, center_of_gravity_offset=x_i,
                          pitch_flap_coupling=k_p)


def test_uniform_blade_pitch_inertia_page():
    assert blade().pitch_inertia == pytest.approx(6.75e-4, rel=1e-12)  # the page: I_f* = 6.75e-4
    assert blade(x_i=0.1).flap_pitch_inertia == pytest.approx(1.5 * 0.1 * 0.06, rel=1e-12)


@pytest.mark.parametrize(("x_a", "x_i", "k_p", "divergence", "flutter", "omega"), [
    (0.0, 0.05, 0.0, 2.58779, 3.34607, 2.50477),
    (0.0, 0.10, 0.0, 3.66788, 5.38441, 4.38812),
    (0.05, 0.10, 0.0, 2.74361, 3.46898, 2.63695),
    (0.0, 0.10, 0.3, 3.24956, 5.53123, 4.54403),
])
def test_pitch_flap_table_page(x_a, x_i, k_p, divergence, flutter, omega):
    result = pitch_flap_stability(blade(x_a, x_i, k_p))
    assert result.divergence_torsion_frequency == pytest.approx(divergence, abs=6e-6)
    assert result.flutter_torsion_frequency == pytest.approx(flutter, abs=6e-6)
    assert result.flutter_frequency == pytest.approx(omega, abs=6e-6)
    assert result.converged and result.residual < 1e-10 and result.warnings == ()


@pytest.mark.parametrize(("x_a", "x_i"), [(0.0, 0.0), (0.0, -0.05), (0.05, 0.05), (0.05, 0.0)])
def test_mass_balanced_blade_is_stable_page(x_a, x_i):
    result = pitch_flap_stability(blade(x_a, x_i), torsion_frequency=[1.0, 2.0, 10.0, 30.0])
    assert result.divergence_torsion_frequency is None
    assert result.flutter_torsion_frequency is None and result.routh_hurwitz_torsion_frequency is None
    assert result.stable.all() and not result.divergent.any()


def test_large_equal_offsets_still_diverge_page():
    assert divergence_torsion_frequency(blade(0.2, 0.2)) == pytest.approx(1.85552, abs=6e-6)


@pytest.mark.parametrize(("x_a", "x_i", "k_p"), [(0.0, 0.1, 0.0), (0.05, 0.1, 0.0), (0.0, 0.1, 0.3)])
def test_divergence_closed_form_is_where_det_k_vanishes(x_a, x_i, k_p):
    b = blade(x_a, x_i, k_p)
    nu = divergence_torsion_frequency(b)
    stiffness = pitch_flap_matrices(b, [nu, nu - 0.01, nu + 0.01])[2]
    det = np.linalg.det(stiffness)
    assert det[0] == pytest.approx(0.0, abs=1e-12)
    assert det[1] < 0 < det[2]  # diverges below ν_θ,div only


def test_eigenvalues_at_torsion_frequency_4_page():
    result = pitch_flap_stability(blade(x_i=0.1), torsion_frequency=4.0)
    s = sorted((complex(m.real, m.imag) for m in result.modes[0]), key=lambda z: (z.real, z.imag))
    expected = [-2.457423, -0.161157, 0.438078 - 2.667477j, 0.438078 + 2.667477j]
    for got, want in zip(s, expected, strict=True):
        assert abs(got - want) < 6e-6
    assert not result.stable[0] and not result.divergent[0]
    assert result.modes[0][0].real > 0 and result.modes[0][0].damping_ratio < 0


def test_decoupled_check_page_and_closed_form():
    b = blade()
    result = pitch_flap_stability(b, torsion_frequency=6.0)
    s = np.array([complex(m.real, m.imag) for m in result.modes[0]])
    for want in (-0.5 + 0.866025j, -0.666667 + 5.962848j):  # the page
        assert np.min(np.abs(s - want)) < 6e-6
    # closed form: with x_I = x_A = K_P = 0 the pitch row holds no β, so the roots are those of the flap quadratic
    # s² + (γ/8)s + ν_β² = 0 and of the pitch quadratic I_f* s² + γ(c̄/2)(p/8)s + I_f* ν_θ² = 0, p = πc̄/a
    gamma, c, i_f = 8.0, 0.06, b.pitch_inertia
    flap = np.roots([1.0, gamma / 8, 1.0])
    pitch = np.roots([i_f, gamma * (c / 2) * (np.pi * c / (2 * np.pi)) / 8, i_f * 36.0])
    for want in (*flap, *pitch):
        assert np.min(np.abs(s - want)) < 1e-12
    labels = {m.label for m in result.modes[0]}
    assert labels == {"flap", "pitch"}


@pytest.mark.parametrize(("option", "flutter"), [("theodorsen_qs", 5.38441), ("moment_only", 4.92712),
                                                 ("none", 10.5883)])
def test_pitch_rate_aero_sensitivity_page(option, flutter):
    result = pitch_flap_stability(blade(x_i=0.1), pitch_rate_aero=option)
    assert result.flutter_torsion_frequency == pytest.approx(flutter, abs=6e-5 if option == "none" else 6e-6)
    assert result.pitch_rate_aero == option
    assert (result.warnings == ()) == (option == "theodorsen_qs")


def _independent_quartic(mass, damping, stiffness) -> np.ndarray:
    """det(Ms² + Cs + K) expanded with numpy polynomial products (highest power first)."""
    entry = lambda i, j: np.array([mass[i][j], damping[i][j], stiffness[i][j]])  # noqa: E731
    return np.polysub(np.polymul(entry(0, 0), entry(1, 1)), np.polymul(entry(0, 1), entry(1, 0)))


@pytest.mark.parametrize(("x_a", "x_i", "k_p"), [(0.0, 0.05, 0.0), (0.0, 0.1, 0.0), (0.05, 0.1, 0.0),
                                                 (0.0, 0.1, 0.3)])
def test_routh_hurwitz_route_equals_sweep(x_a, x_i, k_p):
    b = blade(x_a, x_i, k_p)

    def hurwitz(nu):
        a4, a3, a2, a1, a0 = _independent_quartic(*pitch_flap_matrices(b, nu))
        return a3 * a2 * a1 - a4 * a1**2 - a3**2 * a0

    result = pitch_flap_stability(b)
    nu_f = result.flutter_torsion_frequency
    root = scipy.optimize.brentq(hurwitz, nu_f - 0.05, nu_f + 0.05, xtol=1e-13)
    a = _independent_quartic(*pitch_flap_matrices(b, root))
    assert root == pytest.approx(nu_f, abs=1e-9)
    assert np.sqrt(a[3] / a[1]) == pytest.approx(result.flutter_frequency, abs=1e-9)
    assert result.routh_hurwitz_torsion_frequency == pytest.approx(root, abs=1e-9)
    assert result.routh_hurwitz_frequency == pytest.approx(result.flutter_frequency, abs=1e-9)
    assert np.allclose(characteristic_quartic(*pitch_flap_matrices(b, root)), a, rtol=1e-13, atol=0)


def test_sweep_is_one_call_and_flags_each_point():
    b = blade(x_i=0.1)  # divergence below 3.66788, flutter below 5.38441
    nus = np.array([2.0, 4.0, 6.0, 25.0])
    result = pitch_flap_stability(b, torsion_frequency=nus)
    assert result.torsion_frequency.tolist() == nus.tolist()
    assert result.divergent.tolist() == [True, False, False, False]
    assert result.stable.tolist() == [False, False, True, True]
    for nu, point in zip(nus, result.modes, strict=True):
        single = pitch_flap_stability(b, torsion_frequency=nu).modes[0]
        assert [m.real for m in point] == pytest.approx([m.real for m in single], abs=1e-12)
    assert len(result.boundary_modes) == 4
    assert max(m.real for m in result.boundary_modes) == pytest.approx(0.0, abs=1e-10)


def test_flags_divergence_before_flutter_and_flutter_above_the_scan():
    equal = pitch_flap_stability(blade(0.2, 0.2), torsion_frequency=[1.5, 2.0])  # the page: diverges below 1.85552
    assert equal.flutter_torsion_frequency is None and equal.routh_hurwitz_torsion_frequency is None
    assert equal.divergent.tolist() == [True, False] and equal.stable.tolist() == [False, True]
    assert equal.warnings == ("the blade diverges (below ν_θ = 1.85552) before it can flutter",)
    forward_ac = pitch_flap_stability(blade(-0.1, 0.2), torsion_frequency=30.0)  # a.c. ahead of the axis
    assert not forward_ac.stable[0] and forward_ac.flutter_torsion_frequency is None
    assert any("flutters at the top of the scan" in w for w in forward_ac.warnings)


def test_answer_names_model_conventions_and_branch():
    result = pitch_flap_stability(blade(x_i=0.1))
    assert result.model == "pitch_flap_hover"
    assert "Re s > 0 is unstable" in result.conventions and "aft of the feathering axis" in result.conventions
    assert "highest torsion frequency" in result.branch
    assert set(PITCH_RATE_AERO) == {"theodorsen_qs", "moment_only", "none"}


@pytest.mark.parametrize(("change", "parameter"), [
    ({"flap_frequency": 0.9}, "flap_frequency"),
    ({"chord_ratio": 0.0}, "chord_ratio"),
    ({"lock_number": -1.0}, "lock_number"),
    ({"center_of_gravity_offset": 1.5}, "center_of_gravity_offset"),
    ({"pitch_flap_coupling": -5.0}, "pitch_flap_coupling"),
    ({"center_of_gravity_offset": 0.3}, "radius_of_gyration"),  # k_f/c = 0.25 < x_I/c: M is indefinite
])
def test_rejects_bad_blade(change, parameter):
    with pytest.raises(OutsideValidityError, match="must") as error:
        PitchFlapBlade(**{**PAGE_BLADE, **change})
    assert error.value.parameter == parameter


def test_rejects_negative_control_stiffness_and_unknown_option():
    with pytest.raises(OutsideValidityError, match="at least 1 per rev") as error:
        pitch_flap_stability(blade(x_i=0.1), torsion_frequency=[2.0, 0.9])
    assert error.value.parameter == "torsion_frequency" and error.value.indices == [1]
    with pytest.raises(OutsideValidityError, match="unknown pitch_rate_aero"):
        pitch_flap_stability(blade(), pitch_rate_aero="loewy")
