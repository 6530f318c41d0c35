"""C81 airfoil tables: text in, :class:`~rotor_engine.airfoil.TableAirfoil` out, and back.

The C81 layout (the US Army/Bell format read by CAMRAD, MBDyn, DUST and most comprehensive codes) is a
Fortran fixed-width file:

- line 1: the airfoil name in columns 1–30, then six 2-digit integers (``A30, 6I2``): the numbers of
  Mach and angle-of-attack points of the C_l, C_d and C_m tables in turn;
- three tables follow, C_l, C_d, C_m, each on its own grid. A Mach line is 7 blanks then up to 9 fields
  of 7 characters (``7X, 9F7.0``), continued on further lines with the same indent when there are more
  than 9; each data row is the angle of attack [deg] in columns 1–7 then up to 9 values in 7-character
  fields, continued the same way (``10F7.0/(7X, 9F7.0)``).

Fields can touch (``-180.00-0.0050``), so the fixed layout is read by column, never split on blanks; a
blank field is 0 (Fortran's reading of blanks), and so is a field past the end of a short line; a wholly
blank continuation line is all zeros, but a blank line where a Mach list or a row starts is refused (it is
far likelier a stray line than a row at α = 0 with all-zero data); numbers are read as written (no implied
decimal point; a Fortran ``D`` exponent is accepted). Mach numbers and angles must increase strictly. Lines may end in
LF, CRLF or CR.

What the reader accepts beyond the layout (the limits of :mod:`rotor_engine.airfoils.models`): at most
``MAX_TABLE_MACH`` Mach numbers and ``MAX_TABLE_ANGLES`` angles per table (header counts beyond are refused
before any table is read), angles within ±``MAX_TABLE_ANGLE`` deg, C_d >= 0 and every coefficient of magnitude at
most ``MAX_TABLE_COEFFICIENT``.

Free-format variant: the same sequence (header, then per table a Mach list and one row per angle)
with the numbers separated by blanks at any columns. Its header is the name followed by six integers
(the name is everything before them); each Mach list and each row starts on a new line and may
continue over several lines; blank lines are skipped.

Layout detection (:func:`detect_c81_layout`): the text is read as fixed-width when (1) columns 31–42 of
line 1 are six 2-character fields each holding digits and nothing follows column 42, (2) line 2 has
blank columns 1–7, and (3) lines 2 and 3 end by column 70 and every 7-column field of theirs is blank
or holds exactly one number. Otherwise it is read as free-format. (A file that passes all three reads
the same either way whenever its numbers sit in their 7-column fields.)

Every error names the line and the column (1-based; the column where the offending field or number
starts) through :class:`~rotor_engine.airfoil.AirfoilFileError`.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Literal

import numpy as np

from rotor_engine.airfoils.models import (
    MAX_TABLE_ANGLES,
    MAX_TABLE_MACH,
    AirfoilFileError,
    AirfoilTable,
    TableAirfoil,
    angle_problem,
    row_problem,
)
from rotor_engine.errors import OutsideValidityError, RotorEngineError

#: Width of a C81 number field [characters].
FIELD_WIDTH = 7
#: Fields per line after the 7-column indent or the angle field.
FIELDS_PER_LINE = 9
#: Width of the name in line 1 [characters].
NAME_WIDTH = 30
#: Largest count a 2-digit header field can hold.
MAX_COUNT = 99
#: Layouts: name → description. "auto" in :func:`parse_c81` picks one by :func:`detect_c81_layout`.
C81_LAYOUTS = {
    "fixed": "Fortran fixed width: A30,6I2 header; 7X,9F7.0 Mach lines; 10F7.0/(7X,9F7.0) rows",
    "free": "the same structure with blank-separated numbers at any columns",
}
_TABLES = (("lift", "C_l"), ("drag", "C_d"), ("moment", "C_m"))
_NUMBER = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eEdD][+-]?\d+)?")
_TOKEN = re.compile(r"\S+")
_COUNT = re.compile(r"[0-9]+")


def _split_lines(text: str) -> list[str]:
    if not isinstance(text, str):
        raise RotorEngineError("C81 text must be a string", parameter="text")
    if text.startswith("\ufeff"):
        text = text[1:]
    lines = re.split(r"\r\n|\r|\n", text)
    while lines and not lines[-1].strip():
        lines.pop()
    return lines


def _number(text: str, line: int, column: int, what: str) -> float:
    """A number from a field or token; a blank field is 0."""
    s = text.strip()
    if not s:
        return 0.0
    if not _NUMBER.fullmatch(s):
        raise AirfoilFileError(f"{what}: {s!r} is not a number", line=line, column=column)
    value = float(s.replace("D", "E").replace("d", "e"))
    if not np.isfinite(value):
        raise AirfoilFileError(f"{what}: {s!r} is not finite", line=line, column=column)
    return value


@dataclass
class _Value:
    value: float
    line: int
    column: int


def _count(text: str, k: int, column: int) -> _Value:
    """Header count ``k`` (0-based: Mach numbers, angles, Mach numbers, ...), within the readers' table sizes
    (:data:`~rotor_engine.airfoils.models.MAX_TABLE_MACH`, :data:`~rotor_engine.airfoils.models.MAX_TABLE_ANGLES`),
    refused before it is converted (an integer of thousands of digits is itself an error)."""
    limit, what = (MAX_TABLE_MACH, "Mach numbers") if k % 2 == 0 else (MAX_TABLE_ANGLES, "angles of attack")
    digits = text.strip().lstrip("0") or "0"
    if len(digits) > len(str(limit)) or int(digits) > limit:
        shown = digits if len(digits) <= 12 else f"a number of {len(digits)} digits"
        raise AirfoilFileError(f"header count {k + 1} of 6: a table has at most {limit} {what}, not {shown}",
                               line=1, column=column)
    return _Value(int(digits), 1, column)


# --- layout detection -------------------------------------------------------------------------------


def _fixed_header(line: str) -> bool:
    counts = line[NAME_WIDTH:NAME_WIDTH + 12]
    if len(counts) < 12 or line[NAME_WIDTH + 12:].strip():
        return False
    return all(_COUNT.fullmatch(counts[k:k + 2].strip()) for k in range(0, 12, 2))


def _fixed_fields(line: str, indent_blank: bool) -> bool:
    line = line.rstrip()
    if not line or "\t" in line or len(line) > FIELD_WIDTH * (FIELDS_PER_LINE + 1):
        return False
    if indent_blank and line[:FIELD_WIDTH].strip():
        return False
    chunks = (line[k:k + FIELD_WIDTH].strip() for k in range(0, len(line), FIELD_WIDTH))
    return all(not c or _NUMBER.fullmatch(c) for c in chunks)


def detect_c81_layout(text: str) -> Literal["fixed", "free"]:
    """"fixed" or "free": which C81 layout ``text`` is in (the rule is in the module docstring)."""
    lines = _split_lines(text)
    if (len(lines) >= 3 and _fixed_header(lines[0]) and _fixed_fields(lines[1], indent_blank=True)
            and _fixed_fields(lines[2], indent_blank=False)):
        return "fixed"
    return "free"


# --- readers ----------------------------------------------------------------------------------------


class _Reader:
    """Line cursor shared by both layouts (internal)."""

    def __init__(self, lines: list[str]):
        self.lines = lines
        self.index = 1  # next line to read (0-based); line 0 is the header
        #: The first row that looks like the start of the next table (a Mach line read as a row), as
        #: (table context, why, line): a row missing from that table, reported if reading then fails.
        self.suspect: tuple[str, str, int] | None = None

    def next_line(self, context: str) -> tuple[str, int]:
        if self.index >= len(self.lines):
            raise AirfoilFileError(f"the text ends inside {context}", line=len(self.lines) + 1, column=1)
        line = self.lines[self.index]
        self.index += 1
        return line, self.index  # 1-based line number


class _FixedReader(_Reader):
    def header(self) -> tuple[str, list[_Value]]:
        line = self.lines[0]
        if "\t" in line:
            raise AirfoilFileError("tab character in a fixed-width C81 header", line=1, column=line.index("\t") + 1)
        counts = []
        for k in range(6):
            start = NAME_WIDTH + 2 * k
            text = line[start:start + 2]
            if not _COUNT.fullmatch(text.strip()):
                raise AirfoilFileError(
                    f"header count {k + 1} of 6 (columns {start + 1}–{start + 2}) must be a 2-digit integer, "
                    f"found {text!r}", line=1, column=start + 1)
            counts.append(_count(text, k, start + 1))
        rest = line[NAME_WIDTH + 12:]
        if rest.strip():
            raise AirfoilFileError("unexpected text after the six counts of the header", line=1,
                                   column=NAME_WIDTH + 13 + len(rest) - len(rest.lstrip()))
        return line[:NAME_WIDTH].rstrip(), counts

    def _fields(self, line: str, number: int, start: int, count: int, what: str) -> list[_Value]:
        if "\t" in line:
            raise AirfoilFileError("tab character in a fixed-width C81 line", line=number,
                                   column=line.index("\t") + 1)
        values = []
        for k in range(count):
            column0 = start + FIELD_WIDTH * k
            values.append(_Value(_number(line[column0:column0 + FIELD_WIDTH], number, column0 + 1, what),
                                 number, column0 + 1))
        end = start + FIELD_WIDTH * count
        rest = line[end:]
        if rest.strip():
            raise AirfoilFileError(
                f"unexpected text after the {count} field(s) this line holds (check the header counts)",
                line=number, column=end + 1 + len(rest) - len(rest.lstrip()))
        return values

    def _line(self, context: str, indent: bool, first: bool) -> tuple[str, int]:
        line, number = self.next_line(context)
        if first and not line.strip():
            raise AirfoilFileError(f"blank line where a Mach line or a row of {context} starts", line=number,
                                   column=1)
        if indent and line[:FIELD_WIDTH].strip():
            raise AirfoilFileError(f"columns 1–7 must be blank on a Mach or continuation line of {context}",
                                   line=number, column=len(line) - len(line.lstrip()) + 1)
        return line, number

    def mach_list(self, count: int, context: str) -> list[_Value]:
        values = []
        while len(values) < count:
            line, number = self._line(context, indent=True, first=not values)
            n = min(FIELDS_PER_LINE, count - len(values))
            values += self._fields(line, number, FIELD_WIDTH, n, f"Mach number of {context}")
        return values

    def row(self, count: int, context: str) -> tuple[_Value, list[_Value]]:
        line, number = self._line(context, indent=False, first=True)
        if not line[:FIELD_WIDTH].strip() and self.suspect is None:
            self.suspect = (context, "reads as a Mach line (columns 1–7 blank), not a row", number)
        alpha = _Value(_number(line[:FIELD_WIDTH], number, 1, f"angle of attack in {context}"), number, 1)
        n = min(FIELDS_PER_LINE, count)
        values = self._fields(line, number, FIELD_WIDTH, n, f"value in {context}")
        while len(values) < count:
            line, number = self._line(context, indent=True, first=False)
            n = min(FIELDS_PER_LINE, count - len(values))
            values += self._fields(line, number, FIELD_WIDTH, n, f"value in {context}")
        return alpha, values


class _FreeReader(_Reader):
    def header(self) -> tuple[str, list[_Value]]:
        line = self.lines[0]
        tokens = list(_TOKEN.finditer(line))
        if len(tokens) < 6:
            raise AirfoilFileError("the header needs the name and six counts", line=1, column=len(line) + 1)
        counts = []
        for k, token in enumerate(tokens[-6:]):
            if not _COUNT.fullmatch(token.group()):
                raise AirfoilFileError(f"header count {token.group()!r} must be a non-negative integer",
                                       line=1, column=token.start() + 1)
            counts.append(_count(token.group(), k, token.start() + 1))
        return line[:tokens[-6].start()].strip(), counts

    def _numbers(self, count: int, context: str, what: str) -> list[_Value]:
        values: list[_Value] = []
        while len(values) < count:
            line, number = self.next_line(context)
            tokens = list(_TOKEN.finditer(line))
            if not tokens:
                continue  # blank lines carry nothing in the free layout
            if len(values) + len(tokens) > count:
                extra = tokens[count - len(values)]
                raise AirfoilFileError(
                    f"more numbers than {context} needs here ({count} {what}); check the header counts",
                    line=number, column=extra.start() + 1)
            for token in tokens:
                values.append(_Value(_number(token.group(), number, token.start() + 1, what), number,
                                     token.start() + 1))
        return values

    def mach_list(self, count: int, context: str) -> list[_Value]:
        return self._numbers(count, context, f"Mach number(s) of {context}")

    def row(self, count: int, context: str) -> tuple[_Value, list[_Value]]:
        numbers = self._numbers(count + 1, context, f"number(s) per row of {context}")
        if numbers[-1].line != numbers[0].line and self.suspect is None:
            self.suspect = (context, f"holds {sum(n.line == numbers[0].line for n in numbers)} number(s), too few "
                            f"for a row of {count + 1}: a Mach list, perhaps", numbers[0].line)
        return numbers[0], numbers[1:]


def _increasing(values: list[_Value], what: str) -> None:
    for before, after in zip(values, values[1:], strict=False):
        if not after.value > before.value:
            raise AirfoilFileError(f"{what} must increase strictly: {after.value:g} follows {before.value:g}",
                                   line=after.line, column=after.column)


def _check(value: _Value, problem: str | None) -> None:
    if problem is not None:
        raise AirfoilFileError(problem, line=value.line, column=value.column)


def _read_table(reader: _Reader, n_mach: _Value, n_alpha: _Value, key: str, symbol: str) -> AirfoilTable:
    context = f"the {symbol} table"
    if n_mach.value < 1:
        raise AirfoilFileError(f"{context} needs at least 1 Mach number", line=n_mach.line, column=n_mach.column)
    if n_alpha.value < 2:
        raise AirfoilFileError(f"{context} needs at least 2 angles of attack", line=n_alpha.line,
                               column=n_alpha.column)
    mach = reader.mach_list(n_mach.value, context)
    _increasing(mach, f"Mach numbers of {context}")
    if mach[0].value < 0.0:
        raise AirfoilFileError(f"Mach numbers of {context} must be >= 0", line=mach[0].line, column=mach[0].column)
    alphas, rows = [], []
    for _ in range(n_alpha.value):
        alpha, values = _row(reader, n_mach.value, context, n_alpha, len(alphas))
        _check(alpha, angle_problem(alpha.value))
        row = tuple(v.value for v in values)
        if (refused := row_problem(key, row)) is not None:
            _check(values[refused[0]], refused[1])
        alphas.append(alpha)
        rows.append(row)
    _increasing(alphas, f"angles of attack of {context}")
    return AirfoilTable(tuple(m.value for m in mach), tuple(a.value for a in alphas), tuple(rows), key)


def _row(reader: _Reader, count: int, context: str, n_alpha: _Value, read: int) -> tuple[_Value, list[_Value]]:
    """The next row of a table; the text ending inside it, with rows read, says the row count is short."""
    try:
        return reader.row(count, context)
    except AirfoilFileError as error:
        if read == 0 or reader.index < len(reader.lines):
            raise
        raise AirfoilFileError(f"{_row_count(context, read, n_alpha)}: the text ends", line=error.line,
                               column=error.column) from None


def _row_count(context: str, read: int, n_alpha: _Value) -> str:
    return (f"{context} has {read} row(s) of angles where the header gives {n_alpha.value} (its count at line 1, "
            f"column {n_alpha.column}): a row is missing or the count is wrong")


def _tables(reader: _Reader, counts: list[_Value]) -> list[AirfoilTable]:
    """The three tables; a failure after a row that looked like the next table's Mach line is reported there,
    as a row count that disagrees with the header (a missing row), with the failure that followed."""
    tables: list[AirfoilTable] = []
    starts: dict[str, tuple[int, _Value, _Value]] = {}  # table context → (its first line, Mach count, angle count)
    for k, (key, symbol) in enumerate(_TABLES):
        starts[f"the {symbol} table"] = (reader.index + 1, counts[2 * k], counts[2 * k + 1])
        try:
            tables.append(_read_table(reader, counts[2 * k], counts[2 * k + 1], key, symbol))
        except AirfoilFileError as error:
            if reader.suspect is None:
                raise
            context, why, line = reader.suspect
            first, n_mach, n_alpha = starts[context]
            per_line = _lines_per(reader, n_mach.value)
            rows = max(line - first - per_line, 0) // per_line
            raise AirfoilFileError(f"{_row_count(context, rows, n_alpha)}; line {line} {why}; then: {error}",
                                   line=line, column=1) from None
    return tables


def _lines_per(reader: _Reader, count: int) -> int:
    """Lines a Mach list or a row of ``count`` values takes (fixed layout; 1 in the free layout, as usually
    written)."""
    return -(-count // FIELDS_PER_LINE) if isinstance(reader, _FixedReader) else 1


def parse_c81(text: str, layout: Literal["auto", "fixed", "free"] = "auto") -> TableAirfoil:
    """Airfoil from the text of a C81 table.

    Parameters
    ----------
    text : str
        The whole file's text (LF, CRLF or CR line ends).
    layout : {"auto", "fixed", "free"}
        "auto" (default) detects the layout by :func:`detect_c81_layout`; see :data:`C81_LAYOUTS`.

    Returns
    -------
    TableAirfoil
        Named from columns 1–30 of line 1 (trailing blanks removed); angles kept in degrees as written,
        looked up in radians.

    With "auto", a text whose line 1 is a fixed-width header but whose lines 2 and 3 are not fixed-width is read
    as free-format and, failing that, as fixed-width; the error of the reading that got farther is raised (a
    slip in line 3 of a fixed file is reported there, not as a header the free reader cannot split).

    Raises
    ------
    AirfoilFileError
        Anything that does not fit the layout, with its line and column: bad counts or numbers,
        text past the expected fields, Mach numbers or angles not strictly increasing, the text ending
        inside a table, non-blank text after the moment table; a count, angle or coefficient beyond the
        reader's limits (module docstring). A table with fewer rows than its header count (the next table's
        Mach line read as a row, or the text ending) is reported as that row count, at the line where the
        missing row should be.
    RotorEngineError
        ``text`` not a string or an unknown layout.
    """
    if layout not in ("auto", *C81_LAYOUTS):
        raise RotorEngineError(f"unknown C81 layout {layout!r}; use 'auto' or one of {sorted(C81_LAYOUTS)}",
                               parameter="layout")
    lines = _split_lines(text)
    if not lines:
        raise AirfoilFileError("the C81 text is empty", line=1, column=1)
    if layout != "auto":
        return _parse(lines, layout)
    layout = detect_c81_layout(text)
    if layout == "fixed" or not _fixed_header(lines[0]):
        return _parse(lines, layout)
    try:  # a fixed header over lines that are not fixed-width: free, or a fixed file with a slip in line 2 or 3
        return _parse(lines, "free")
    except AirfoilFileError as free_error:
        try:
            return _parse(lines, "fixed")
        except AirfoilFileError as fixed_error:
            farther = max((free_error, fixed_error), key=lambda e: (e.line, e.column))
            raise farther from None


def _parse(lines: list[str], layout: str) -> TableAirfoil:
    reader = _FixedReader(lines) if layout == "fixed" else _FreeReader(lines)
    name, counts = reader.header()
    tables = _tables(reader, counts)
    for number in range(reader.index, len(lines)):
        line = lines[number]
        if line.strip():
            raise AirfoilFileError("unexpected text after the C_m table", line=number + 1,
                                   column=len(line) - len(line.lstrip()) + 1)
    return TableAirfoil(name, *tables, source="C81")


# --- writer -----------------------------------------------------------------------------------------


def _field(value: float, decimals: int, what: str) -> str:
    for d in range(decimals, -1, -1):
        text = f"{value:{FIELD_WIDTH}.{d}f}"
        if len(text) <= FIELD_WIDTH:
            return text
    raise OutsideValidityError(f"{what} {value:g} does not fit a {FIELD_WIDTH}-character C81 field",
                               parameter=what)


def write_c81(airfoil: TableAirfoil, *, mach_decimals: int = 3, alpha_decimals: int = 2,
              value_decimals: int = 4) -> str:
    """The fixed-width C81 text of a table airfoil (LF line ends, a final newline).

    Parameters
    ----------
    airfoil : TableAirfoil
        Needs a moment table (C81 always has one).
    mach_decimals, alpha_decimals, value_decimals : int
        Decimals written for Mach numbers (``F7.3``), angles [deg] (``F7.2``) and coefficients (``F7.4``);
        a number too wide for 7 characters at that precision is written with fewer decimals. Negative
        numbers may fill their field and touch the previous one, as C81 allows.

    Returns
    -------
    str
        Reading it back with :func:`parse_c81` gives every number rounded to the written precision.

    Raises
    ------
    RotorEngineError
        No moment table, or a name with control characters (a name longer than 30 characters is cut to 30).
    OutsideValidityError
        More than 99 points in a grid, a number that does not fit 7 characters, or grid points that
        coincide at the written precision.
    """
    if not isinstance(airfoil, TableAirfoil):
        raise RotorEngineError("write_c81 needs a TableAirfoil", parameter="airfoil")
    if airfoil.moment is None:
        raise RotorEngineError("a C81 file needs a moment table; this airfoil has none", parameter="moment")
    if any(not ch.isprintable() for ch in airfoil.name):
        raise RotorEngineError("the airfoil name must not contain control characters", parameter="name")
    tables = [(getattr(airfoil, key), symbol) for key, symbol in _TABLES]
    counts = []
    for table, symbol in tables:
        for size, grid in ((len(table.mach), "Mach"), (len(table.alpha_degrees), "angle")):
            if size > MAX_COUNT:
                raise OutsideValidityError(f"the {symbol} table has {size} {grid} points; C81 allows {MAX_COUNT}",
                                           parameter=table.name)
            counts.append(size)
    out = [airfoil.name[:NAME_WIDTH].ljust(NAME_WIDTH) + "".join(f"{n:2d}" for n in counts)]
    indent = " " * FIELD_WIDTH
    for table, symbol in tables:
        mach = [_field(m, mach_decimals, f"{table.name}.mach") for m in table.mach]
        alpha = [_field(a, alpha_decimals, f"{table.name}.alpha") for a in table.alpha_degrees]
        for grid, label in ((mach, "Mach numbers"), (alpha, "angles")):
            written = [float(g) for g in grid]
            if any(b <= a for a, b in zip(written, written[1:], strict=False)):
                raise OutsideValidityError(
                    f"{label} of the {symbol} table coincide at the written precision; raise the decimals",
                    parameter=table.name)
        for k in range(0, len(mach), FIELDS_PER_LINE):
            out.append(indent + "".join(mach[k:k + FIELDS_PER_LINE]))
        for a, row in zip(alpha, table.values, strict=True):
            fields = [_field(v, value_decimals, f"{table.name}.values") for v in row]
            for k in range(0, len(fields), FIELDS_PER_LINE):
                out.append((a if k == 0 else indent) + "".join(fields[k:k + FIELDS_PER_LINE]))
    return "\n".join(out) + "\n"
