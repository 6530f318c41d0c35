"""XFOIL polars: header values, columns by name, combination of Mach polars, errors by line and column.

Sources: ``fixtures/naca0012_mach030.pol`` and ``naca0012_mach050.pol`` were written for these tests in
XFOIL 6.99's polar layout (header "Mach =   0.300     Re =     1.000 e 6     Ncrit =   9.000", the column
line " alpha    CL        CD       CDp       CM ...", a dashed line, the data); their numbers are
NACA-0012-like but made up, so the expected values are read off the files (quoted in the comments). The
M = 0.5 polar lists its 7° point first, as XFOIL does when sweeps are appended. Combined values are
linear interpolations worked by hand.
"""

import pickle
from pathlib import Path

import numpy as np
import pytest

from rotor_engine.airfoils.models import AirfoilFileError
from rotor_engine.airfoils.xfoil import XfoilPolar, combine_xfoil_polars, parse_xfoil_polar
from rotor_engine.errors import OutsideValidityError, RotorEngineError

FIXTURES = Path(__file__).parent / "fixtures"


def fixture(name):
    return (FIXTURES / name).read_text()


@pytest.fixture(scope="module")
def polar_030():
    return parse_xfoil_polar(fixture("naca0012_mach030.pol"))


@pytest.fixture(scope="module")
def polar_050():
    return parse_xfoil_polar(fixture("naca0012_mach050.pol"))


def test_header_values(polar_030):
    assert polar_030.name == "NACA 0012"
    assert polar_030.mach_number == 0.3
    assert polar_030.reynolds_number == 1.0e6  # "Re =     1.000 e 6"
    assert polar_030.critical_amplification == 9.0


def test_columns_by_header_name(polar_030):
    assert polar_030.column_names == ("alpha", "CL", "CD", "CDp", "CM", "Top_Xtr", "Bot_Xtr")
    assert polar_030.alpha_degrees == (-4.0, -2.0, 0.0, 2.0, 4.0, 6.0, 8.0)
    np.testing.assert_allclose(polar_030.alpha, np.radians(polar_030.alpha_degrees), rtol=0, atol=0)
    assert polar_030.lift_coefficient[5] == 0.69  # "   6.000   0.6900   0.00881 ..."
    assert polar_030.drag_coefficient[5] == 0.00881
    assert polar_030.moment_coefficient[5] == -0.005
    assert polar_030.column("CDp")[5] == 0.0032
    assert polar_030.column("top_xtr")[0] == 0.9021
    with pytest.raises(RotorEngineError, match="no column 'Cpmin'"):
        polar_030.column("Cpmin")


def test_points_are_sorted_by_angle(polar_050):
    assert polar_050.alpha_degrees == (-3.0, -1.0, 1.0, 3.0, 5.0, 7.0, 9.0)
    assert polar_050.lift_coefficient[5] == 0.91  # the 7° line, first in the file
    assert polar_050.reynolds_number == pytest.approx(1.67e6, rel=1e-15)


def test_column_order_does_not_matter():
    text = fixture("naca0012_mach030.pol")
    lines = text.splitlines()
    swapped = []
    for line in lines:
        parts = line.split()
        if parts and (parts[0] == "alpha" or parts[0][0] in "-0123456789") and len(parts) == 7:
            parts[1], parts[2] = parts[2], parts[1]  # CD before CL
            line = "  " + "   ".join(parts)
        swapped.append(line)
    polar = parse_xfoil_polar("\n".join(swapped))
    assert polar.lift_coefficient == parse_xfoil_polar(text).lift_coefficient


def test_polars_pickle_for_process_pools(polar_030):
    assert pickle.loads(pickle.dumps(polar_030)) == polar_030


def test_crlf_line_ends(polar_030):
    assert parse_xfoil_polar(fixture("naca0012_mach030.pol").replace("\n", "\r\n")) == polar_030


def test_a_single_polar_is_a_one_mach_table(polar_030):
    airfoil = polar_030.to_airfoil()
    assert airfoil.name == "NACA 0012"
    assert airfoil.lift.mach == (0.3,)
    assert airfoil.lift.alpha_degrees == polar_030.alpha_degrees
    assert airfoil.lift_coefficient(np.radians(5.0)) == pytest.approx(0.5 * (0.464 + 0.69), rel=1e-12)
    # least squares through (−4, −0.464), (−2, −0.231), (0, 0), (2, 0.231), (4, 0.464), per degree:
    slope_per_degree = (2 * (4 * 0.464 + 2 * 0.231)) / (2 * (16 + 4))
    assert airfoil.lift_curve_slope == pytest.approx(np.degrees(slope_per_degree), rel=1e-12)
    assert airfoil.zero_lift_angle == 0.0
    assert airfoil.stall_angle is None  # C_l still rising at 8°, the end of the polar


def test_two_mach_polars_combine(polar_030, polar_050):
    airfoil = combine_xfoil_polars([polar_050, polar_030])
    assert airfoil.lift.mach == (0.3, 0.5)
    # common range [max(−4, −3), min(8, 9)] = [−3, 8], holding every angle of either polar
    assert airfoil.lift.alpha_degrees == tuple(float(a) for a in range(-3, 9))
    lift = airfoil.lift.values_array
    assert lift[0, 0] == pytest.approx(0.5 * (-0.464 - 0.231), rel=1e-12)  # M 0.3 at −3°: between −4° and −2°
    assert lift[0, 1] == -0.39  # M 0.5 at −3°: its own point
    assert lift[1, 1] == pytest.approx(0.5 * (-0.39 - 0.13), rel=1e-12)  # M 0.5 at −2°
    assert lift[11, 1] == pytest.approx(0.5 * (0.91 + 1.11), rel=1e-12)  # M 0.5 at 8°
    assert airfoil.drag.values_array[11, 0] == 0.01102  # M 0.3 at 8°: its own point
    assert airfoil.moment.values_array[3, 1] == pytest.approx(0.5 * (0.001 - 0.001), abs=1e-15)  # M 0.5 at 0°
    # between the polars the lookup is linear in Mach
    assert airfoil.lift_coefficient(np.radians(2.0), 0.4) == pytest.approx(0.5 * (0.231 + 0.26), rel=1e-12)
    assert airfoil.out_of_range(np.radians(8.5), 0.4)  # 8.5° is in the M 0.5 polar only


def test_combine_needs_distinct_machs_and_overlapping_angles(polar_030):
    with pytest.raises(OutsideValidityError, match="two polars at Mach 0.3"):
        combine_xfoil_polars([polar_030, polar_030])
    shifted = XfoilPolar("far", 0.6, 1e6, 9.0, (10.0, 12.0), (1.0, 1.1), (0.02, 0.03), None)
    with pytest.raises(OutsideValidityError, match="fewer than two angles"):
        combine_xfoil_polars([polar_030, shifted])
    with pytest.raises(OutsideValidityError, match="at least one"):
        combine_xfoil_polars([])


def test_without_cm_in_every_polar_there_is_no_moment_table(polar_030):
    bare = XfoilPolar("bare", 0.5, None, None, (-4.0, 8.0), (-0.4, 0.9), (0.007, 0.011), None)
    airfoil = combine_xfoil_polars([polar_030, bare], name="mixed")
    assert airfoil.moment is None and airfoil.name == "mixed"


# --- errors ---------------------------------------------------------------------------------------------

def test_bad_value_names_line_and_column():
    # line 14 is "   0.000   0.0000 *********   0.00102 ...": the CD field starts in column 19
    with pytest.raises(AirfoilFileError, match=r"CD: '\*\*\*\*\*\*\*\*\*' is not a number") as info:
        parse_xfoil_polar(fixture("bad_polar.pol"))
    assert (info.value.line, info.value.column) == (14, 19)
    assert str(info.value).startswith("line 14, column 19: ")


def edited(replace_line, number):
    lines = fixture("naca0012_mach030.pol").splitlines()
    lines[number - 1] = replace_line
    return "\n".join(lines) + "\n"


@pytest.mark.parametrize("line_number, text, line, column, match", [
    (9, " xtrf =   1.000 (top)", 11, 1, "no 'Mach = ...' line"),
    (9, " Mach =   abc     Re =     1.000 e 6", 9, 11, "no number after 'Mach ='"),
    (9, " Mach =  -0.300     Re =     1.000 e 6", 9, 10, "must be >= 0"),
    (9, " Mach =   0.300     Re =  x", 9, 27, "no number after 'Re ='"),
    (6, " 1 2 Reynolds number ~ 1/sqrt(CL)    Mach number ~ 1/sqrt(CL)", 6, 38, "varies along this polar"),
    (11, "  alpha    CL        CDx      CDp       CM     Top_Xtr  Bot_Xtr", 11, 64, "no 'CD' column"),
    (11, "  alpha    CL        CD       CL        CM     Top_Xtr  Bot_Xtr", 11, 31, "appears twice"),
    (15, "   0.000   0.0000   0.00561   0.00102   0.0000   0.5820", 15, 56, "6 values on a data line"),
    (15, "   0.000   0.0000   0.00561   0.00102   0.0000   0.5820   0.5820   9.9", 15, 68, "8 values"),
    (16, "   0.000   0.0100   0.00561   0.00102   0.0000   0.5820   0.5820", 16, 4, "appears twice"),
])
def test_polar_errors_name_line_and_column(line_number, text, line, column, match):
    with pytest.raises(AirfoilFileError, match=match) as info:
        parse_xfoil_polar(edited(text, line_number))
    assert (info.value.line, info.value.column) == (line, column)


def test_an_exactly_repeated_point_is_dropped(polar_030):
    lines = fixture("naca0012_mach030.pol").splitlines()
    lines.append(lines[14])  # the 0° line again
    assert parse_xfoil_polar("\n".join(lines)) == polar_030


def test_no_column_header_and_too_few_points():
    with pytest.raises(AirfoilFileError, match="no column-header line") as info:
        parse_xfoil_polar(" Mach =   0.300     Re =     1.000 e 6\n\n")
    assert (info.value.line, info.value.column) == (3, 1)
    lines = fixture("naca0012_mach030.pol").splitlines()[:13]
    with pytest.raises(AirfoilFileError, match="1 data line"):
        parse_xfoil_polar("\n".join(lines))


# --- the reader's limits (rotor_engine.airfoils.models): each of these once answered 500 or a meaningless table --

@pytest.mark.parametrize("line_number, text, at, match", [
    # "Re = 1.000 e 400" overflowed 10.0 ** 400 (OverflowError); a 5,000-digit exponent broke int()
    (9, " Mach =   0.300     Re =     1.000 e 400     Ncrit =   9.000", "1.000 e", "Reynolds number: inf is beyond"),
    (9, " Mach =   0.300     Re =     1.000 e " + "9" * 5000, "1.000 e", "Reynolds number: inf is beyond"),
    (9, " Mach =   0.300     Re =     " + "1" * 400, "1111", "Reynolds number: inf is beyond"),
    (9, " Mach =   1e999     Re =     1.000 e 6", "1e999", "Mach number: inf is beyond"),
    (15, "   0.000   0.0000   1e999   0.00102   0.0000   0.5820   0.5820", "1e999", "CD: inf is beyond"),
    (15, "   0.000   0.0000   0.00561   0.00102   0.0000   0.5820   1e400", "1e400", "Bot_Xtr: inf is beyond"),
    (15, " 190.000   0.0000   0.00561   0.00102   0.0000   0.5820   0.5820", "190", "within ±180 deg, not 190"),
    (15, "   0.000   0.0000  -0.00010   0.00102   0.0000   0.5820   0.5820", "-0.00010",
     r"the drag table must give C_d0 >= 0 at every angle \(C_d = -0.0001\)"),
    (15, "   0.000   5.0100   0.00561   0.00102   0.0000   0.5820   0.5820", "5.01", r"\|C_l\| must be at most 5"),
    (15, "   0.000   0.0000   0.00561   0.00102  -7.0000   0.5820   0.5820", "-7.0", r"\|C_m\| must be at most 5"),
])
def test_numbers_beyond_the_readers_limits_name_line_and_column(line_number, text, at, match):
    """Each error is at the line edited and the column where the offending number (``at``) starts."""
    with pytest.raises(AirfoilFileError, match=match) as info:
        parse_xfoil_polar(edited(text, line_number))
    assert (info.value.line, info.value.column) == (line_number, text.index(at) + 1)


def polar_of(rows: int) -> str:
    """The fixture's header over ``rows`` data lines at angles 0, 0.01, 0.02, ... deg."""
    header = fixture("naca0012_mach030.pol").splitlines()[:12]
    data = [f"{0.01 * k:.3f}   0.0000   0.00561   0.00102   0.0000   0.5820   0.5820" for k in range(rows)]
    return "\n".join(header + data) + "\n"


def test_a_polar_holds_at_most_max_table_angles_lines():
    assert len(parse_xfoil_polar(polar_of(400)).alpha_degrees) == 400  # MAX_TABLE_ANGLES
    with pytest.raises(AirfoilFileError, match="at most 400 data lines") as info:
        parse_xfoil_polar(polar_of(2000))
    assert (info.value.line, info.value.column) == (12 + 401, 1)  # the 401st data line; the header is 12 lines


def test_combined_angles_are_limited_too():
    # 0, 0.5, ..., 149.5 and 0.25, 0.75, ..., 149.75 deg: their common range [0.25, 149.5] holds 299 + 299
    first = XfoilPolar("a", 0.3, 1e6, 9.0, tuple(float(k) * 0.5 for k in range(300)), (0.1,) * 300,
                       (0.01,) * 300, None)
    second = XfoilPolar("b", 0.5, 1e6, 9.0, tuple(float(k) * 0.5 + 0.25 for k in range(300)), (0.1,) * 300,
                        (0.01,) * 300, None)
    with pytest.raises(OutsideValidityError, match="table of 598 angles; at most 400"):
        combine_xfoil_polars([first, second])
