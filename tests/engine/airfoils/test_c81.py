"""C81 tables: reading both layouts, errors located by line and column, writing, round trips.

Sources: the fixtures in ``fixtures/`` were written for these tests, so every expected number below is
read off the fixture text (quoted in the comments). ``mixed_9_10_19_mach.c81``: C_l on 9 Mach numbers
(exactly one Mach line), C_d on 10 (one continuation field), C_m on 19 (two full lines and one field),
rows at ±180° whose fields touch (``-180.00-0.0050-0.0050``), one blank C_d field.
Layout reference: the C81 pattern ``A30,6I2`` / ``7X,9F7.0`` / ``10F7.0/(7X,9F7.0)`` (MBDyn's C81 notes).
"""

from pathlib import Path

import numpy as np
import pytest

from rotor_engine.airfoils.c81 import detect_c81_layout, parse_c81, write_c81
from rotor_engine.airfoils.models import AirfoilFileError, AirfoilTable, TableAirfoil
from rotor_engine.errors import OutsideValidityError, RotorEngineError

FIXTURES = Path(__file__).parent / "fixtures"


def fixture(name):
    return (FIXTURES / name).read_text()


@pytest.fixture(scope="module")
def mixed():
    return parse_c81(fixture("mixed_9_10_19_mach.c81"))


# --- grids and values ------------------------------------------------------------------------------------

def test_name_and_grids(mixed):
    assert mixed.name == "MIXED GRID TEST"
    assert mixed.lift.mach == (0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8)  # 9: one full Mach line
    assert mixed.drag.mach == (0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9)  # 10: "         0.900"
    assert mixed.moment.mach == tuple(round(0.05 * k, 2) for k in range(19))  # 19: 9 + 9 + 1
    assert mixed.lift.alpha_degrees == (-180.0, -10.0, -5.0, 0.0, 5.0, 10.0, 15.0, 180.0)
    assert mixed.drag.alpha_degrees == (-180.0, -10.0, 0.0, 10.0, 180.0)
    assert mixed.moment.alpha_degrees == (-180.0, -5.0, 0.0, 5.0, 180.0)
    np.testing.assert_allclose(mixed.lift.alpha, np.radians(mixed.lift.alpha_degrees), rtol=0, atol=0)


def test_specific_entries(mixed):
    assert mixed.lift.values[1][8] == -1.6667  # " -10.00-1.0000 ... -1.6667" (α = −10°, M = 0.8)
    assert mixed.lift.values[6] == (0.9, 0.85, 0.8, 0.75, 0.7, 0.65, 0.6, 0.55, 0.5)  # the 15° row
    assert mixed.drag.values[0][9] == 0.029  # continuation line "        0.0290" (−180°, M = 0.9)
    assert mixed.drag.values[3][9] == 0.037  # (10°, M = 0.9)
    assert mixed.moment.values[1][18] == 0.001  # third line of the −5° row: "        0.0010"
    assert mixed.moment.values[3][9] == -0.0145  # second line of the 5° row starts "       -0.0145"
    assert mixed.moment.values[2][0] == 0.0  # "   0.00-0.0000"


def test_touching_negative_fields(mixed):
    # "-180.00-0.0050-0.0050-0.0050-0.0050-0.0050-0.0050-0.0050-0.0050-0.0050"
    assert mixed.lift.alpha_degrees[0] == -180.0
    assert mixed.lift.values[0] == (-0.005,) * 9
    assert mixed.lift.values[2][:3] == (-0.5, -0.5025, -0.5103)  # "  -5.00-0.5000-0.5025-0.5103"


def test_blank_field_is_zero(mixed):
    # "   0.00 0.0080 0.0090 0.0100        0.0120": the M = 0.3 field is blank
    assert mixed.drag.values[2][:5] == (0.008, 0.009, 0.01, 0.0, 0.012)


def test_derived_characteristics_of_the_fixture(mixed):
    # C_l = 0.1 α[deg] at M = 0 between −10° and 10°, falling to 0.9 at 15°
    assert mixed.zero_lift_angle == 0.0
    assert mixed.lift_curve_slope == pytest.approx(0.1 * 180 / np.pi, rel=1e-12)
    assert mixed.stall_angle == pytest.approx(np.radians(10.0), abs=1e-15)


@pytest.mark.parametrize("ending", ["\r\n", "\r"], ids=["crlf", "cr"])
def test_crlf_and_cr_line_ends(mixed, ending):
    text = fixture("mixed_9_10_19_mach.c81").replace("\n", ending)
    assert parse_c81(text) == mixed
    assert parse_c81(text).to_dict() == mixed.to_dict()


def test_layout_detection():
    assert detect_c81_layout(fixture("mixed_9_10_19_mach.c81")) == "fixed"
    assert detect_c81_layout(fixture("free_format.c81")) == "free"


# --- free format -------------------------------------------------------------------------------------------

def test_free_format_variant():
    airfoil = parse_c81(fixture("free_format.c81"))
    assert airfoil.name == "FREE FORMAT TEST"
    assert airfoil.lift.mach == (0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9)  # over two lines
    assert airfoil.lift.alpha_degrees == (-8.0, 0.0, 8.0)
    assert airfoil.lift.values[0][9] == -1.45  # " -8.0 -0.88 ... -1.45"
    assert airfoil.lift.values[2][4] == 0.95
    assert airfoil.drag.mach == (0.0, 0.5)
    assert airfoil.drag.values[1] == (0.0062, 0.0071)
    assert airfoil.moment.mach == (0.3,)
    assert airfoil.moment.values == ((0.004,), (-0.004,))


def test_free_format_forced_on_a_fixed_file_fails_at_the_touching_fields():
    with pytest.raises(AirfoilFileError, match="not a number") as info:
        parse_c81(small_fixed({}), layout="free")
    assert (info.value.line, info.value.column) == (3, 2)  # " -10.00-1.0000-1.1000" is one blank-free token


def test_free_format_row_with_too_many_numbers():
    text = "FREE 2 2 1 2 1 2\n0.0 0.5\n-5 -0.5 -0.4 9.9\n5 0.5 0.4\n0\n-5 0.01\n5 0.01\n0\n-5 0\n5 0\n"
    with pytest.raises(AirfoilFileError, match="more numbers") as info:
        parse_c81(text)
    assert (info.value.line, info.value.column) == (3, 14)


# --- errors with line and column ---------------------------------------------------------------------------

def test_non_monotonic_mach_is_rejected_at_its_field():
    # line 6 is "         0.000  0.300  0.200": the third field starts in column 8 + 2·7 = 22
    with pytest.raises(AirfoilFileError, match="Mach numbers of the C_d table must increase strictly") as info:
        parse_c81(fixture("bad_mach_order.c81"))
    assert (info.value.line, info.value.column) == (6, 22)
    assert str(info.value).startswith("line 6, column 22: ")


def test_non_monotonic_alpha_is_rejected_at_its_row():
    # line 6 is "   5.00 0.5000 0.5000", after the 10.00 row
    with pytest.raises(AirfoilFileError, match="angles of attack of the C_l table must increase") as info:
        parse_c81(fixture("bad_alpha_order.c81"))
    assert (info.value.line, info.value.column) == (6, 1)


def small_fixed(lines):
    """A minimal fixed-width file: 2 Mach × 2 angles for every table, with line 3 replaceable."""
    base = ["SMALL".ljust(30) + " 2 2 2 2 2 2",
            "         0.000  0.500",
            " -10.00-1.0000-1.1000",
            "  10.00 1.0000 1.1000"] * 1
    table = ["         0.000  0.500", " -10.00 0.0100 0.0200", "  10.00 0.0100 0.0200"]
    text = base + table + table
    for number, line in lines.items():
        text[number - 1] = line
    return "\n".join(text) + "\n"


def test_small_fixed_file_reads():
    airfoil = parse_c81(small_fixed({}))
    assert airfoil.lift.values == ((-1.0, -1.1), (1.0, 1.1))
    assert airfoil.moment.values == ((0.01, 0.02), (0.01, 0.02))


@pytest.mark.parametrize("lines, line, column, match", [
    ({3: " -10.00-1.0000-1.1x00"}, 3, 15, "not a number"),
    ({3: " -10.00-1.0000-1.1000 0.3"}, 3, 23, "unexpected text after the 2 field"),
    ({2: "  0.000  0.500"}, 2, 3, "columns 1–7 must be blank"),
    ({1: "SMALL".ljust(30) + " 2 2 2 x 2 2"}, 1, 37, "header count 4 of 6"),
    ({1: "SMALL".ljust(30) + " 2 2 2 2 2 2  extra"}, 1, 45, "after the six counts"),
    ({1: "SMALL".ljust(30) + " 1 1 2 2 2 2"}, 1, 33, "at least 2 angles"),
    ({1: "SMALL".ljust(30) + " 0 2 2 2 2 2"}, 1, 31, "at least 1 Mach"),
    ({4: ""}, 4, 1, "blank line where"),
    ({4: "  10.00\t1.0000 1.1000"}, 4, 8, "tab character"),
    ({2: "        -0.100  0.500"}, 2, 8, "must be >= 0"),
])
def test_fixed_layout_errors_name_line_and_column(lines, line, column, match):
    with pytest.raises(AirfoilFileError, match=match) as info:
        parse_c81(small_fixed(lines), layout="fixed")
    assert (info.value.line, info.value.column) == (line, column)


def test_text_ending_inside_a_table():
    text = "\n".join(small_fixed({}).splitlines()[:-1]) + "\n"
    with pytest.raises(AirfoilFileError, match="the C_m table has 1 row.* the header gives 2.*the text ends") as info:
        parse_c81(text)
    assert (info.value.line, info.value.column) == (10, 1)


def test_text_after_the_moment_table():
    text = small_fixed({}) + "\n   junk\n"
    with pytest.raises(AirfoilFileError, match="after the C_m table") as info:
        parse_c81(text)
    assert (info.value.line, info.value.column) == (12, 4)


def test_a_blank_continuation_line_is_all_zeros():
    # 10 Mach numbers: each row continues on a second line, here blank (its one field is 0)
    mach = "       " + "".join(f"{0.1 * k:7.3f}" for k in range(9)) + "\n" + "        0.900\n"
    row = " -10.00" + "-1.0000" * 9 + "\n" + "\n" + "  10.00" + " 1.0000" * 9 + "\n" + " 1.0000".rjust(14) + "\n"
    small = "       " + "  0.000\n" + " -10.00 0.0100\n" + "  10.00 0.0100\n"
    text = "BLANK CONTINUATION".ljust(30) + "10 2 1 2 1 2\n" + mach + row + small + small
    airfoil = parse_c81(text, layout="fixed")
    assert airfoil.lift.values[0] == (-1.0,) * 9 + (0.0,)
    assert airfoil.lift.values[1] == (1.0,) * 10


def test_unknown_layout_and_empty_text():
    with pytest.raises(RotorEngineError, match="unknown C81 layout"):
        parse_c81("x", layout="fortran")
    with pytest.raises(AirfoilFileError, match="empty") as info:
        parse_c81("\n\n")
    assert (info.value.line, info.value.column) == (1, 1)


# --- writing -------------------------------------------------------------------------------------------------

def test_write_then_read_reproduces_a_table_written_at_c81_precision(mixed):
    text = write_c81(mixed)
    assert parse_c81(text) == mixed
    # the only difference from the fixture: the blank field is written as a zero
    original = fixture("mixed_9_10_19_mach.c81").splitlines()
    written = text.splitlines()
    assert [i for i, (a, b) in enumerate(zip(original, written, strict=True)) if a != b] == [16]
    assert written[16] == "   0.00 0.0080 0.0090 0.0100 0.0000 0.0120 0.0130 0.0140 0.0150 0.0160"


def test_write_read_round_trip_is_exact_to_the_written_precision():
    rng = np.random.default_rng(11)
    mach = (0.0, 0.2, 0.35, 0.5, 0.6, 0.7, 0.75, 0.8, 0.85, 0.9, 0.95)  # 11: two on a continuation line
    alpha = tuple(np.round(np.linspace(-180.0, 180.0, 25), 2))
    values = 1.7 * np.sin(np.radians(2 * np.array(alpha)))[:, None] + rng.uniform(-0.05, 0.05, size=(25, 11))
    table = AirfoilTable(mach, alpha, values.tolist(), "lift")
    drag = AirfoilTable(mach, alpha, rng.uniform(0.005, 2.0, size=(25, 11)).tolist(), "drag")
    moment = AirfoilTable((0.0,), (-180.0, 180.0), ((0.1,), (-0.1,)), "moment")
    airfoil = TableAirfoil("ROUND TRIP", table, drag, moment)
    text = write_c81(airfoil)
    back = parse_c81(text)
    assert back.lift.mach == mach and back.lift.alpha_degrees == alpha
    np.testing.assert_allclose(back.lift.values_array, values, rtol=0, atol=0.5e-4 + 1e-12)
    np.testing.assert_array_equal(back.lift.values_array, [[float(f"{v:.4f}") for v in row] for row in values])
    assert write_c81(back) == text  # a second round trip changes nothing
    first = text.splitlines()
    assert first[0] == "ROUND TRIP".ljust(30) + "11251125 1 2"
    assert first[1].startswith("       ") and len(first[1]) == 7 + 9 * 7
    assert first[2] == "         0.900  0.950"  # the continuation Mach line


def test_wide_numbers_lose_decimals_to_fit_seven_columns():
    lift = AirfoilTable((0.0,), (-180.0, 180.0), ((-12.34567,), (123.4567,)), "lift")
    drag = AirfoilTable((0.0,), (-180.0, 180.0), ((0.01,), (0.01,)), "drag")
    text = write_c81(TableAirfoil("WIDE", lift, drag, drag))
    assert text.splitlines()[2] == "-180.00-12.346"
    assert text.splitlines()[3] == " 180.00123.457"
    with pytest.raises(AirfoilFileError, match=r"\|C_l\| must be at most 5 \(C_l = -12.346\)") as info:
        parse_c81(text)  # what a table built in code may hold, the reader refuses (MAX_TABLE_COEFFICIENT)
    assert (info.value.line, info.value.column) == (3, 8)


def test_writer_refusals(mixed):
    with pytest.raises(RotorEngineError, match="needs a moment table"):
        write_c81(TableAirfoil("NO MOMENT", mixed.lift, mixed.drag))
    many = AirfoilTable((0.0,), tuple(float(a) for a in range(-50, 51)), [[0.01 * a] for a in range(-50, 51)],
                        "lift")
    with pytest.raises(OutsideValidityError, match="C81 allows 99"):
        write_c81(TableAirfoil("MANY", many, mixed.drag, mixed.moment))
    close = AirfoilTable((0.3001, 0.3004), (-10.0, 10.0), ((-1, -1), (1, 1)), "lift")
    with pytest.raises(OutsideValidityError, match="coincide at the written precision"):
        write_c81(TableAirfoil("CLOSE", close, mixed.drag, mixed.moment))
    huge = AirfoilTable((0.0,), (-10.0, 10.0), ((-1e7,), (1.0,)), "lift")
    with pytest.raises(OutsideValidityError, match="does not fit"):
        write_c81(TableAirfoil("HUGE", huge, mixed.drag, mixed.moment))
    with pytest.raises(RotorEngineError, match="control characters"):
        write_c81(TableAirfoil("TWO\nLINES", mixed.lift, mixed.drag, mixed.moment))


def test_long_names_are_cut_to_thirty_columns(mixed):
    text = write_c81(TableAirfoil("N" * 40, mixed.lift, mixed.drag, mixed.moment))
    assert parse_c81(text).name == "N" * 30


# --- the reader's limits (rotor_engine.airfoils.models): each of these once answered 500 or a meaningless table --

def free_c81(alphas, lift=lambda a: 0.1 * a, drag=lambda a: 0.01):
    """A free-format file: C_l and C_d at Mach 0 on ``alphas`` [deg], C_m 0 at ±180°."""
    def rows(f):
        return "".join(f"{a!r} {f(a)!r}\n" for a in alphas)
    n = len(alphas)
    return f"FREE 1 {n} 1 {n} 1 2\n0.0\n" + rows(lift) + "0.0\n" + rows(drag) + "0.0\n-180.0 0.0\n180.0 0.0\n"


def test_header_counts_beyond_the_table_sizes_are_refused_before_reading():
    huge = "FREE 1" + "0" * 5000 + " 3 1 3 1 2\n"  # 5,001 digits: int() refuses it (Python's digit limit)
    with pytest.raises(AirfoilFileError, match="at most 99 Mach numbers, not a number of 5001 digits") as info:
        parse_c81(huge)
    assert (info.value.line, info.value.column) == (1, 6)
    with pytest.raises(AirfoilFileError, match="header count 2 of 6: a table has at most 400 angles of attack, "
                                               "not 500") as info:
        parse_c81(free_c81([-180 + 360 * k / 499 for k in range(500)]))
    assert (info.value.line, info.value.column) == (1, 8)
    most = [-180 + 360 * k / 399 for k in range(400)]
    assert len(parse_c81(free_c81(most, lift=lambda a: 0.01 * a)).lift.alpha_degrees) == 400


def test_angles_closer_than_the_minimum_step_are_refused():
    # ±1e-300 deg made the lift-curve fit singular (numpy's SVD did not converge: 500)
    with pytest.raises(OutsideValidityError, match=r"lift.alpha: angles of attack lie at least 1e-06 deg apart"):
        parse_c81(free_c81([-1e-300, 1e-300]))
    assert parse_c81(free_c81([-1e-6, 0.0, 1e-6], lift=lambda a: 1e-7 * a)).lift.alpha_degrees == (-1e-6, 0.0, 1e-6)


@pytest.mark.parametrize("alphas, tables, line, number, match", [
    ([-190.0, 0.0, 10.0], {}, 3, "-190.0", r"within ±180 deg, not -190"),
    ([-10.0, 0.0, 10.0], {"drag": lambda a: 0.01 if a else -0.002}, 8, "-0.002",
     r"the drag table must give C_d0 >= 0 at every angle \(C_d = -0.002\)"),
    ([-10.0, 0.0, 10.0], {"lift": lambda a: 0.6 * a}, 3, "-6.0", r"\|C_l\| must be at most 5 \(C_l = -6\)"),
])
def test_angles_and_coefficients_beyond_the_limits_name_their_line(alphas, tables, line, number, match):
    """The error is at the line of the offending row and the column where the offending ``number`` starts."""
    text = free_c81(alphas, **tables)
    with pytest.raises(AirfoilFileError, match=match) as info:
        parse_c81(text)
    assert (info.value.line, info.value.column) == (line, text.splitlines()[line - 1].index(number) + 1)


# --- a slip located at its own line; a missing row as a row count ---------------------------------------------

def test_a_slip_in_line_3_of_a_fixed_file_with_touching_counts_is_reported_at_line_3():
    # counts of 10 and more touch ("1010..."): the free reader cannot split the header, the fixed reader gets to
    # line 3, column 15, where "-1.1x00" starts
    mach = "       " + "".join(f"{0.1 * k:7.3f}" for k in range(9)) + "\n" + "        0.900\n"
    row = " -10.00" + "-1.0000" * 9 + "\n" + " 1.0000".rjust(14) + "\n"
    good = row + "  10.00" + " 1.0000" * 9 + "\n" + " 1.0000".rjust(14) + "\n"
    small = "       " + "  0.000\n" + " -10.00 0.0100\n" + "  10.00 0.0100\n"
    text = "TOUCHING COUNTS".ljust(30) + "10 2 1 2 1 2\n" + mach + good + small + small
    assert parse_c81(text).lift.values[1] == (1.0,) * 10  # the file reads
    slipped = text.replace(" -10.00-1.0000-1.0000", " -10.00-1.0000-1.x000", 1)
    with pytest.raises(AirfoilFileError, match="not a number") as info:
        parse_c81(slipped)
    assert (info.value.line, info.value.column) == (4, 15)  # line 4: the first row after the two Mach lines


def test_a_slip_in_line_3_is_reported_at_its_field_in_auto_layout():
    with pytest.raises(AirfoilFileError, match="'-1.1x00' is not a number") as info:
        parse_c81(small_fixed({3: " -10.00-1.0000-1.1x00"}))
    assert (info.value.line, info.value.column) == (3, 15)


@pytest.mark.parametrize("dropped, table, count_column, line", [(4, "C_l", 33, 4), (7, "C_d", 37, 7),
                                                                 (3, "C_l", 33, 4)])
def test_a_missing_row_is_a_row_count_that_disagrees_with_the_header(dropped, table, count_column, line):
    lines = small_fixed({}).splitlines()
    del lines[dropped - 1]  # the next table's Mach line moves up one line, to `line`, and is read as a row
    with pytest.raises(AirfoilFileError, match=f"the {table} table has 1 row.* the header gives 2 .*column "
                                               f"{count_column}.*Mach line") as info:
        parse_c81("\n".join(lines) + "\n")
    assert (info.value.line, info.value.column) == (line, 1)


def test_a_missing_row_in_the_free_layout():
    text = "FREE 2 3 1 2 1 2\n0.0 0.5\n-5 -0.5 -0.4\n5 0.5 0.4\n0\n-5 0.01\n5 0.01\n0\n-5 0\n5 0\n"
    with pytest.raises(AirfoilFileError, match="the C_l table has 2 row.* the header gives 3") as info:
        parse_c81(text)
    assert info.value.line == 5  # "0": the C_d table's Mach list


def test_the_source_is_recorded_for_the_models_note():
    from rotor_engine.airfoils import airfoil_note

    assert parse_c81(small_fixed({})).source == "C81"
    assert airfoil_note(parse_c81(small_fixed({}))).startswith("C81 table 'SMALL': C_l, C_d, C_m")
