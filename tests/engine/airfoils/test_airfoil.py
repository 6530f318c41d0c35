"""Section models: LinearAirfoil's extensions, table lookup, JSON tables, spanwise sections.

Sources of the expected values (none is computed by the code under test):
- bilinear lookup: a function f(α, M) = c0 + c1α + c2M + c3αM, which bilinear interpolation reproduces
  exactly in every cell; tolerance 1e-12 (round-off);
- a table sampled from C_l = aα and the notes' drag polynomial (Eq. 2.2.27) against the same formulas
  written out here: C_l exact, C_d within the linear-interpolation bound f''h²/8 = δ2 h²/4 for a grid step h;
- Prandtl–Glauert: the ratio C_l(M)/C_l(0) = 1/√(1 − M²) written out here, to 1e-12 relative;
- sections: the blend rule by hand (a section's own value at its station, the average halfway);
- the BEMT check compares the table airfoil (root finder) with LinearAirfoil (closed form) on the same
  lift curve: λ to 1e-8, C_Q to the drag-interpolation bound.
"""

import json
import pickle
from dataclasses import dataclass

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from rotor_engine.airfoils.models import (
    NONNEGATIVE_DRAG,
    NOTES_DRAG_COEFFICIENTS,
    AirfoilFileError,
    AirfoilTable,
    LinearAirfoil,
    SectionedAirfoil,
    TableAirfoil,
    coefficient_problem,
    prandtl_glauert_factor,
    row_problem,
    section_drag_coefficient,
    section_lift_coefficient,
    section_out_of_range,
)
from rotor_engine.axial.bemt import bemt
from rotor_engine.errors import OutsideValidityError, RotorEngineError
from rotor_engine.rotor import Linear, Rotor, linear_twist

A = 5.73


def bilinear(alpha, mach):
    """The reference function: bilinear in (α [rad], M), so bilinear lookup is exact."""
    return 0.3 + 5.0 * alpha - 0.7 * mach + 2.0 * alpha * mach


ALPHA_GRID_DEG = (-20.0, -7.5, -2.0, 0.0, 3.0, 11.0, 25.0)  # deliberately uneven
MACH_GRID = (0.0, 0.25, 0.4, 0.7)


def bilinear_table(name="lift"):
    alpha = np.radians(ALPHA_GRID_DEG)
    values = bilinear(alpha[:, None], np.array(MACH_GRID)[None, :])
    return AirfoilTable(MACH_GRID, ALPHA_GRID_DEG, values.tolist(), name)


def sampled_linear_airfoil(step_deg=1.0):
    """Table of C_l = aα and C_d = 0.0081 − 0.0216α + 0.4α² on a uniform angle grid, two Mach columns."""
    alpha_deg = np.arange(-20.0, 20.0 + step_deg / 2, step_deg)
    alpha = np.radians(alpha_deg)
    d0, d1, d2 = NOTES_DRAG_COEFFICIENTS
    cl = np.column_stack([A * alpha, A * alpha])
    cd = np.column_stack([d0 + d1 * alpha + d2 * alpha**2] * 2)
    cm = np.zeros_like(cl)
    mach = (0.0, 0.6)
    return TableAirfoil("sampled linear", AirfoilTable(mach, tuple(alpha_deg), cl.tolist(), "lift"),
                        AirfoilTable(mach, tuple(alpha_deg), cd.tolist(), "drag"),
                        AirfoilTable(mach, tuple(alpha_deg), cm.tolist(), "moment"))


# --- LinearAirfoil: the defaults are today's section, the new options ------------------------------------

def test_linear_defaults_are_the_notes_section_bit_for_bit():
    airfoil = LinearAirfoil()
    assert airfoil == LinearAirfoil(5.73, (0.0081, -0.0216, 0.4), None)
    alpha = np.linspace(-0.3, 0.3, 13)
    np.testing.assert_array_equal(airfoil.lift_coefficient(alpha, 0.6), 5.73 * alpha)  # Mach ignored
    np.testing.assert_array_equal(airfoil.drag_coefficient(alpha), 0.0081 - 0.0216 * alpha + 0.4 * alpha**2)
    assert airfoil.stall_angle is None
    assert airfoil.is_plain_linear


@pytest.mark.parametrize("options", [dict(zero_lift_angle=-0.02), dict(max_lift_coefficient=1.2),
                                     dict(prandtl_glauert=True)], ids=["zero_lift", "cl_max", "prandtl_glauert"])
def test_any_extension_is_not_plain_linear(options):
    assert not LinearAirfoil(**options).is_plain_linear


def test_a_subclass_overriding_lift_is_not_plain_linear():
    @dataclass(frozen=True)
    class Cubic(LinearAirfoil):
        def lift_coefficient(self, alpha, mach=None, x=None):
            return self.lift_curve_slope * (alpha - alpha**3)

    assert not Cubic().is_plain_linear


def test_zero_lift_angle_shifts_the_lift_curve():
    alpha0 = np.radians(-2.0)
    airfoil = LinearAirfoil(A, zero_lift_angle=alpha0)
    alpha = np.radians([-2.0, 0.0, 4.0])
    np.testing.assert_allclose(airfoil.lift_coefficient(alpha), A * (alpha - alpha0), rtol=1e-15)
    assert airfoil.lift_coefficient(alpha0) == 0.0


def test_max_lift_clips_and_derives_the_stall_angle():
    airfoil = LinearAirfoil(A, zero_lift_angle=np.radians(-1.0), max_lift_coefficient=1.2)
    assert airfoil.stall_angle == pytest.approx(np.radians(-1.0) + 1.2 / A, rel=1e-15)  # α0 + C_l,max/a
    alpha = np.radians([-40.0, 0.0, 10.0, 40.0])
    np.testing.assert_allclose(airfoil.lift_coefficient(alpha),
                               [-1.2, A * np.radians(1.0), A * np.radians(11.0), 1.2], rtol=1e-15)


def test_a_given_stall_angle_is_kept_with_max_lift():
    assert LinearAirfoil(max_lift_coefficient=1.2, stall_angle=0.1).stall_angle == 0.1


@pytest.mark.parametrize("mach", [0.0, 0.3, 0.6, 0.85])
def test_prandtl_glauert_ratio(mach):
    airfoil = LinearAirfoil(A, prandtl_glauert=True)
    alpha = np.radians(5.0)
    ratio = airfoil.lift_coefficient(alpha, mach) / airfoil.lift_coefficient(alpha, 0.0)
    assert ratio == pytest.approx(1.0 / np.sqrt(1.0 - mach**2), rel=1e-12)


def test_prandtl_glauert_without_mach_is_incompressible_and_vectorises():
    airfoil = LinearAirfoil(A, prandtl_glauert=True)
    assert airfoil.lift_coefficient(0.1) == pytest.approx(A * 0.1, rel=1e-15)
    mach = np.array([[0.2, 0.5], [0.7, 0.0]])
    np.testing.assert_allclose(airfoil.lift_coefficient(0.1, mach), A * 0.1 / np.sqrt(1 - mach**2), rtol=1e-14)


def test_prandtl_glauert_clips_after_the_correction():
    airfoil = LinearAirfoil(A, max_lift_coefficient=1.0, prandtl_glauert=True)
    assert airfoil.lift_coefficient(np.radians(9.0), 0.6) == 1.0  # 0.9 / 0.8 = 1.125 before the clip


@pytest.mark.parametrize("mach", [1.0, 1.3, -0.1, np.nan])
def test_prandtl_glauert_refuses_non_subsonic_mach(mach):
    with pytest.raises(OutsideValidityError, match="subsonic") as info:
        LinearAirfoil(prandtl_glauert=True).lift_coefficient(0.1, np.array([0.3, mach]))
    assert info.value.parameter == "mach" and info.value.indices == [1]
    with pytest.raises(OutsideValidityError, match="subsonic"):
        prandtl_glauert_factor(mach)


@pytest.mark.parametrize("options, parameter", [
    (dict(max_lift_coefficient=0.0), "max_lift_coefficient"),
    (dict(max_lift_coefficient=np.inf), "max_lift_coefficient"),
    (dict(zero_lift_angle=np.nan), "zero_lift_angle"),
    (dict(prandtl_glauert="yes"), "prandtl_glauert"),
    (dict(lift_curve_slope=-1.0, max_lift_coefficient=1.0), "lift_curve_slope"),
])
def test_linear_options_are_validated(options, parameter):
    with pytest.raises(OutsideValidityError) as info:
        LinearAirfoil(**options)
    assert info.value.parameter == parameter


# --- Table lookup --------------------------------------------------------------------------------------

@given(st.floats(-20.0, 25.0), st.floats(0.0, 0.7))
def test_bilinear_lookup_reproduces_a_bilinear_function(alpha_deg, mach):
    table = bilinear_table()
    alpha = np.radians(alpha_deg)
    assert table.evaluate(alpha, mach) == pytest.approx(bilinear(alpha, mach), abs=1e-12)
    assert not table.out_of_range(alpha, mach)


def test_lookup_is_vectorised_over_points_and_stations():
    table = bilinear_table()
    rng = np.random.default_rng(7)
    alpha = np.radians(rng.uniform(-20, 25, size=(40, 12)))
    mach = rng.uniform(0.0, 0.7, size=(40, 12))
    values = table.evaluate(alpha, mach)
    assert values.shape == (40, 12)
    np.testing.assert_allclose(values, bilinear(alpha, mach), rtol=0, atol=1e-12)
    np.testing.assert_array_equal(values[3], [table.evaluate(a, m) for a, m in zip(alpha[3], mach[3], strict=True)])


def test_lookup_clamps_outside_the_table_and_flags_it():
    table = bilinear_table()
    alpha = np.radians([-30.0, 0.0, 40.0, 3.0, 3.0])
    mach = np.array([0.2, 0.9, 0.3, 0.3, -0.1])
    np.testing.assert_array_equal(table.out_of_range(alpha, mach), [True, True, True, False, True])
    edge_alpha = np.radians([-20.0, 0.0, 25.0, 3.0, 3.0])  # the clamped points
    edge_mach = np.array([0.2, 0.7, 0.3, 0.3, 0.0])
    np.testing.assert_allclose(table.evaluate(alpha, mach), bilinear(edge_alpha, edge_mach), atol=1e-12)


def test_mach_none_is_the_lowest_tabulated_mach():
    table = bilinear_table()
    assert table.evaluate(0.1) == pytest.approx(bilinear(0.1, MACH_GRID[0]), abs=1e-12)
    assert not table.out_of_range(0.1)


def test_a_single_mach_column_ignores_mach_but_flags_other_machs():
    table = AirfoilTable((0.3,), (-10.0, 10.0), ((-1.0,), (1.0,)), "lift")
    assert table.evaluate(np.radians(5.0), 0.6) == pytest.approx(0.5, abs=1e-12)
    np.testing.assert_array_equal(table.out_of_range(0.0, [0.3, 0.6]), [False, True])


def test_table_airfoil_lookup_reports_alpha_and_mach_separately():
    airfoil = sampled_linear_airfoil()
    found = airfoil.lookup(np.radians([0.0, 30.0, 5.0]), np.array([0.3, 0.3, 0.8]))
    np.testing.assert_array_equal(found.alpha_outside, [False, True, False])
    np.testing.assert_array_equal(found.mach_outside, [False, False, True])
    np.testing.assert_array_equal(found.outside, [False, True, True])
    assert found.lift_coefficient[1] == pytest.approx(A * np.radians(20.0), rel=1e-12)  # clamped at 20°
    np.testing.assert_array_equal(airfoil.out_of_range(np.radians([0.0, 30.0, 5.0]), [0.3, 0.3, 0.8]),
                                  found.outside)


def test_a_table_of_the_linear_section_matches_linear_airfoil():
    airfoil, linear = sampled_linear_airfoil(step_deg=1.0), LinearAirfoil(A)
    alpha = np.radians(np.random.default_rng(3).uniform(-20.0, 20.0, 200))
    h = np.radians(1.0)
    np.testing.assert_allclose(airfoil.lift_coefficient(alpha, 0.4), linear.lift_coefficient(alpha), atol=1e-12)
    bound = NOTES_DRAG_COEFFICIENTS[2] * h**2 / 4  # linear interpolation of δ2α²: f''h²/8, f'' = 2δ2
    assert np.max(np.abs(airfoil.drag_coefficient(alpha) - linear.drag_coefficient(alpha))) <= bound * (1 + 1e-9)
    assert airfoil.lift_curve_slope == pytest.approx(A, rel=1e-12)
    assert airfoil.zero_lift_angle == pytest.approx(0.0, abs=1e-15)
    assert airfoil.stall_angle is None  # the lift rises to the end of the table


def test_table_airfoil_characteristics_of_a_cambered_stalling_section():
    # C_l = 0.1 (α + 2) per degree up to 12°, then falling: α0 = −2°, a = 0.1/deg, stall at 12°
    alpha_deg = np.arange(-10.0, 21.0, 1.0)
    cl = np.where(alpha_deg <= 12.0, 0.1 * (alpha_deg + 2.0), 1.4 - 0.05 * (alpha_deg - 12.0))
    table = AirfoilTable((0.0,), tuple(alpha_deg), cl[:, None].tolist(), "lift")
    drag = AirfoilTable((0.0,), (-10.0, 20.0), ((0.01,), (0.01,)), "drag")
    airfoil = TableAirfoil("cambered", table, drag)
    assert airfoil.zero_lift_angle == pytest.approx(np.radians(-2.0), abs=1e-15)
    assert airfoil.lift_curve_slope == pytest.approx(0.1 * 180.0 / np.pi, rel=1e-12)
    assert airfoil.stall_angle == pytest.approx(np.radians(12.0), abs=1e-15)
    assert airfoil.lift_coefficient(airfoil.zero_lift_angle) == pytest.approx(0.0, abs=1e-15)


def test_table_without_a_zero_crossing_extrapolates_the_fitted_line():
    alpha_deg = (2.0, 4.0, 6.0, 8.0)
    lift = AirfoilTable((0.0,), alpha_deg, [[0.1 * (a + 1.0)] for a in alpha_deg], "lift")
    airfoil = TableAirfoil("positive", lift, AirfoilTable((0.0,), alpha_deg, [[0.01]] * 4, "drag"))
    assert airfoil.zero_lift_angle == pytest.approx(np.radians(-1.0), abs=1e-12)
    assert airfoil.lift_curve_slope == pytest.approx(0.1 * 180 / np.pi, rel=1e-12)


def test_a_lift_table_falling_through_zero_lift_is_refused():
    lift = AirfoilTable((0.0,), (-5.0, 5.0), ((0.5,), (-0.5,)), "lift")
    with pytest.raises(OutsideValidityError, match="slope"):
        TableAirfoil("upside down", lift, AirfoilTable((0.0,), (-5.0, 5.0), ((0.01,), (0.01,)), "drag"))


def test_moment_lookup_needs_a_moment_table():
    airfoil = sampled_linear_airfoil()
    assert airfoil.moment_coefficient(0.1) == 0.0
    bare = TableAirfoil("no moment", airfoil.lift, airfoil.drag)
    with pytest.raises(RotorEngineError, match="no moment table"):
        bare.moment_coefficient(0.1)
    assert bare.lookup(0.1).moment_coefficient is None


@pytest.mark.parametrize("mach, alpha, values, match", [
    ((0.0, 0.0), (-1.0, 1.0), ((0, 0), (0, 0)), "mach must increase strictly"),
    ((0.0,), (1.0, 1.0), ((0,), (0,)), "alpha must increase strictly"),
    ((0.0,), (1.0,), ((0,),), "alpha needs at least 2"),
    ((-0.1,), (-1.0, 1.0), ((0,), (0,)), "mach must be >= 0"),
    ((0.0,), (-1.0, 1.0), ((0,), (np.nan,)), r"values\[1\]\[0\] is not finite"),
    ((0.0, 0.5), (-1.0, 1.0), ((0,), (0,)), "one row per angle"),
    ((0.0,), (-1.0, np.inf), ((0,), (0,)), "alpha must be finite"),
    ((0.0,), (-1e-300, 1e-300), ((0,), (0,)), "at least 1e-06 deg apart: index 1"),  # a singular lift fit
])
def test_table_grids_are_validated(mach, alpha, values, match):
    with pytest.raises(OutsideValidityError, match=match):
        AirfoilTable(mach, alpha, values, "lift")


# --- JSON form ------------------------------------------------------------------------------------------

def test_dict_form_round_trips_exactly_through_json():
    airfoil = sampled_linear_airfoil()
    data = airfoil.to_dict()
    assert set(data) == {"name", "lift", "drag", "moment"}
    assert set(data["lift"]) == {"mach", "alpha", "values"}
    assert data["lift"]["alpha"][0] == -20.0  # degrees
    assert len(data["lift"]["values"]) == len(data["lift"]["alpha"])  # one row per angle
    again = TableAirfoil.from_dict(json.loads(json.dumps(data)))
    assert again == airfoil
    assert again.to_dict() == data


def test_dict_form_keeps_awkward_decimal_angles_exactly():
    data = {"name": "decimals", "lift": {"mach": [0, 0.3], "alpha": [-12.3, 0.1, 7.7],
                                         "values": [[-1.1, -1.2], [0.01, 0.012], [0.7, 0.8]]},
            "drag": {"mach": [0.0], "alpha": [-12.3, 7.7], "values": [[0.02], [0.02]]}}
    airfoil = TableAirfoil.from_dict(data)
    assert airfoil.moment is None
    assert airfoil.to_dict() == {**data, "moment": None}
    assert airfoil.lift.alpha[1] == np.radians(0.1)


@pytest.mark.parametrize("change, error, parameter", [
    (lambda d: d.update(extra=1), RotorEngineError, "extra"),
    (lambda d: d.pop("drag"), RotorEngineError, "drag"),
    (lambda d: d.update(name=3), RotorEngineError, "name"),
    (lambda d: d["lift"].update(alpha=d["lift"]["alpha"][::-1]), OutsideValidityError, "lift.alpha"),
    (lambda d: d["lift"].update(mach=[0.0, True]), RotorEngineError, "lift.mach"),
    (lambda d: d["lift"]["values"].pop(), OutsideValidityError, "lift.values"),
    (lambda d: d["drag"]["values"][0].append(0.1), OutsideValidityError, "drag.values"),
    (lambda d: d["drag"]["values"][0].__setitem__(0, float("nan")), OutsideValidityError, "drag.values"),
    (lambda d: d["drag"]["values"][0].__setitem__(0, "0.1"), RotorEngineError, "drag.values[0]"),
    (lambda d: d["moment"].update(units="deg"), RotorEngineError, "moment"),
])
def test_dict_form_is_validated(change, error, parameter):
    data = json.loads(json.dumps(sampled_linear_airfoil(step_deg=10.0).to_dict()))
    change(data)
    with pytest.raises(error) as info:
        TableAirfoil.from_dict(data)
    assert info.value.parameter == parameter


# --- Spanwise sections ----------------------------------------------------------------------------------

ROOT = LinearAirfoil(6.0, (0.010, 0.0, 0.0))
MIDDLE = LinearAirfoil(5.0, (0.012, 0.0, 0.0), stall_angle=0.2)
TIP = LinearAirfoil(4.0, (0.020, 0.0, 0.0), stall_angle=0.15)


def sectioned():
    return SectionedAirfoil(((0.2, ROOT), (0.6, MIDDLE), (1.0, TIP)))


@pytest.mark.parametrize("x, section", [(0.2, ROOT), (0.6, MIDDLE), (1.0, TIP)])
def test_at_a_section_station_the_section_itself(x, section):
    assert sectioned().lift_coefficient(0.1, None, x) == pytest.approx(section.lift_coefficient(0.1), rel=1e-15)
    assert sectioned().drag_coefficient(0.1, x=x) == pytest.approx(section.drag_coefficient(0.1), rel=1e-15)


def test_halfway_between_sections_the_average():
    blade = sectioned()
    assert blade.lift_coefficient(0.1, x=0.4) == pytest.approx(0.5 * (6.0 + 5.0) * 0.1, rel=1e-14)
    assert blade.drag_coefficient(0.1, x=0.8) == pytest.approx(0.5 * (0.012 + 0.020), rel=1e-14)
    assert blade.lift_coefficient(0.1, x=0.5) == pytest.approx((0.25 * 6.0 + 0.75 * 5.0) * 0.1, rel=1e-14)


def test_sections_are_constant_beyond_the_ends_and_x_none_is_the_first():
    blade = sectioned()
    assert blade.lift_coefficient(0.1, x=0.0) == pytest.approx(0.6, rel=1e-15)
    assert blade.lift_coefficient(0.1, x=1.3) == pytest.approx(0.4, rel=1e-15)
    assert blade.lift_coefficient(0.1) == pytest.approx(0.6, rel=1e-15)


def test_sections_vectorise_over_points_and_stations():
    blade = sectioned()
    x = np.linspace(0.1, 1.0, 10)
    alpha = np.radians(np.arange(30.0).reshape(3, 10) / 3)
    expected = np.interp(x, [0.2, 0.6, 1.0], [6.0, 5.0, 4.0]) * alpha
    np.testing.assert_allclose(blade.lift_coefficient(alpha, None, x), expected, rtol=1e-14)


def test_sectioned_single_values_for_closed_form_analyses():
    blade = sectioned()
    assert blade.lift_curve_slope == pytest.approx(0.625 * 5.0 + 0.375 * 4.0, rel=1e-15)  # at 0.75: w = 0.15/0.4
    assert blade.stall_angle == 0.15
    assert blade.zero_lift_angle == 0.0
    assert SectionedAirfoil(((0.0, ROOT),)).stall_angle is None


def test_sectioned_blends_table_sections_and_their_range_flags():
    table = sampled_linear_airfoil()  # C_l = aα up to 20°
    blade = SectionedAirfoil(((0.3, ROOT), (0.7, table)))
    alpha = np.radians(25.0)
    # outside the table's 20° only where the table contributes (x > 0.3)
    np.testing.assert_array_equal(blade.out_of_range(alpha, None, np.array([0.2, 0.3, 0.5, 0.9])),
                                  [False, False, True, True])
    expected = 0.5 * (6.0 * alpha + A * np.radians(20.0))  # the table clamped at 20°
    assert blade.lift_coefficient(alpha, x=0.5) == pytest.approx(expected, rel=1e-12)
    with pytest.raises(RotorEngineError, match="no moment"):
        blade.moment_coefficient(0.1, x=0.5)


@pytest.mark.parametrize("sections, match", [
    ((), "at least one section"),
    (((0.5, ROOT), (0.5, TIP)), "increase strictly"),
    (((np.nan, ROOT),), "finite"),
    (((0.5, "NACA0012"),), "not an airfoil"),
])
def test_sections_are_validated(sections, match):
    with pytest.raises(RotorEngineError, match=match):
        SectionedAirfoil(sections)


@dataclass(frozen=True)
class TwoArgumentAirfoil:
    """An airfoil written against the old two-argument interface (no ``x``)."""

    lift_curve_slope: float = A
    stall_angle: float | None = None

    def lift_coefficient(self, alpha, mach=None):
        return self.lift_curve_slope * np.asarray(alpha, dtype=float)

    def drag_coefficient(self, alpha, mach=None):
        return np.full_like(np.asarray(alpha, dtype=float), 0.01)


def test_solver_helpers_pass_x_only_to_spanwise_airfoils():
    old = TwoArgumentAirfoil()
    x = np.array([0.3, 0.9])
    np.testing.assert_array_equal(section_lift_coefficient(old, np.array([0.1, 0.1]), None, x), [A * 0.1] * 2)
    np.testing.assert_array_equal(section_drag_coefficient(old, 0.1, None, x), 0.01)
    assert not section_out_of_range(old, np.array([0.1, 0.2]), None, x).any()
    blade = SectionedAirfoil(((0.3, ROOT), (0.9, old)))
    np.testing.assert_allclose(section_lift_coefficient(blade, 0.1, None, x), [0.6, A * 0.1], rtol=1e-15)
    np.testing.assert_allclose(section_drag_coefficient(blade, 0.1, None, 0.6), 0.5 * (0.010 + 0.01), rtol=1e-15)


# --- In the solver ----------------------------------------------------------------------------------------

def test_bemt_with_a_table_of_the_linear_section_matches_the_closed_form():
    radius, chord, omega = 5.0, 0.3, 40.0
    geometry = dict(radius=radius, blade_count=4, chord=Linear(chord, chord), twist=linear_twist(np.radians(-8)),
                    root_cutout=0.15)
    table = sampled_linear_airfoil(step_deg=0.5)
    closed = bemt(Rotor(**geometry, airfoil=LinearAirfoil(A)), omega, 1.225, collective=np.radians([4.0, 8.0]))
    general = bemt(Rotor(**geometry, airfoil=table), omega, 1.225, collective=np.radians([4.0, 8.0]))
    assert (closed.solver, general.solver) == ("closed_form", "root_finder")
    np.testing.assert_allclose(general.stations.inflow_ratio, closed.stations.inflow_ratio, atol=1e-8)
    sigma_bound = 4 * chord / (np.pi * radius) / 8 * NOTES_DRAG_COEFFICIENTS[2] * np.radians(0.5) ** 2 / 4
    np.testing.assert_allclose(general.torque_coefficient, closed.torque_coefficient, atol=sigma_bound + 1e-12)


def test_airfoils_pickle_for_process_pools():
    table = sampled_linear_airfoil(step_deg=5.0)
    for airfoil in (table, LinearAirfoil(max_lift_coefficient=1.3), SectionedAirfoil(((0.2, ROOT), (0.8, table)))):
        again = pickle.loads(pickle.dumps(airfoil))
        assert again == airfoil
        assert again.lift_coefficient(0.1, 0.3, x=0.5) == airfoil.lift_coefficient(0.1, 0.3, x=0.5)


def test_airfoil_file_error_carries_line_and_column():
    error = AirfoilFileError("not a number", line=7, column=15, parameter="text")
    assert str(error) == "line 7, column 15: not a number"
    assert (error.line, error.column, error.reason, error.parameter) == (7, 15, "not a number", "text")
    assert isinstance(error, RotorEngineError)


# --- what the table readers accept ------------------------------------------------------------------------

@pytest.mark.parametrize("kind, row, refused", [
    ("lift", (-5.0, 0.0, 5.0), None),  # the bound itself, MAX_TABLE_COEFFICIENT = 5
    ("lift", (-1.0, 5.5, 7.0), (1, "|C_l| must be at most 5 (C_l = 5.5)")),
    ("drag", (0.0, 0.01, 2.0), None),
    ("drag", (0.01, -1e-9, -2.0), (1, "the drag table must give C_d0 >= 0 at every angle (C_d = -1e-09)")),
    ("drag", (0.01, 6.0), (1, "|C_d| must be at most 5 (C_d = 6)")),
    ("moment", (-0.1, -5.01), (1, "|C_m| must be at most 5 (C_m = -5.01)")),
])
def test_row_problem_finds_the_first_refused_coefficient(kind, row, refused):
    assert row_problem(kind, row) == refused
    assert (coefficient_problem(kind, row[refused[0]]) if refused else None) == (refused[1] if refused else None)


def test_negative_drag_is_refused_in_the_words_the_linear_check_uses():
    assert NONNEGATIVE_DRAG in coefficient_problem("drag", -0.01)
    assert coefficient_problem("drag", np.inf) == "C_d = inf is not finite"
