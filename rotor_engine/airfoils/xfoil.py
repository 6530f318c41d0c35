"""XFOIL polar files: text in, :class:`XfoilPolar` out; several polars combine into a table airfoil.

An XFOIL polar (written by ``PACC`` / ``PWRT``) is a header, then a column-header line, a dashed line and
one line per converged point::

           XFOIL         Version 6.99

     Calculated polar for: NACA 0012

     1 1 Reynolds number fixed          Mach number fixed

     xtrf =   1.000 (top)        1.000 (bottom)
     Mach =   0.300     Re =     1.000 e 6     Ncrit =   9.000

      alpha    CL        CD       CDp       CM     Top_Xtr  Bot_Xtr
     ------- -------- --------- --------- -------- -------- --------
      -2.000  -0.2312   0.00612   0.00121   0.0012   0.7012   0.6113

Reading rules: the name is what follows "Calculated polar for:"; Mach, Re and Ncrit are read from the
"Mach = ... Re = ... e 6 ... Ncrit = ..." line (one Mach number and one Reynolds number per file; a
polar whose Mach number varies along it, "Mach number ~ 1/sqrt(CL)", is refused); the column-header line
is the first line whose first word is "alpha"; columns are matched by their header names, case
blind: ``alpha`` [deg], ``CL``, ``CD`` are required, ``CM`` is used when present, and every column
(``CDp``, ``Top_Xtr``, ...) is kept (:meth:`XfoilPolar.column`). The dashed line is optional; blank
lines are skipped. Data lines are split on blanks (XFOIL's formats leave a blank between columns) and
must have one number per header name. Points are sorted by angle; a repeated angle with identical numbers
is dropped, one with different numbers is an error. Every error names its line and column through
:class:`~rotor_engine.airfoil.AirfoilFileError`.

What the reader accepts beyond the layout (the limits of :mod:`rotor_engine.airfoils.models`): finite numbers
throughout (the Reynolds number too), at most ``MAX_TABLE_ANGLES`` data lines per polar and angles in the
combined table, angles within ±``MAX_TABLE_ANGLE`` deg, C_d >= 0 and C_l, C_d, C_m of magnitude at most
``MAX_TABLE_COEFFICIENT``.
"""

from __future__ import annotations

import functools
import re
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from rotor_engine.airfoils.models import (
    MAX_TABLE_ANGLES,
    AirfoilFileError,
    AirfoilTable,
    TableAirfoil,
    angle_problem,
    coefficient_problem,
)
from rotor_engine.errors import OutsideValidityError, RotorEngineError

_NUMBER_TEXT = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_NUMBER = re.compile(_NUMBER_TEXT)
_TOKEN = re.compile(r"\S+")
_NAME = re.compile(r"Calculated polar for:(.*)", re.IGNORECASE)
_MACH = re.compile(r"\bMach\s*=\s*")
_RE = re.compile(r"\bRe\s*=\s*")
_RE_VALUE = re.compile(rf"({_NUMBER_TEXT})(?:\s*[eE]\s*([-+]?\d+))?")
_NCRIT = re.compile(r"\bNcrit\s*=\s*")
_VARYING_MACH = re.compile(r"Mach number\s*~", re.IGNORECASE)
#: Required and optional columns: key in :class:`XfoilPolar` → header name (matched case-blind).
XFOIL_COLUMNS = {"alpha": "alpha", "lift": "CL", "drag": "CD", "moment": "CM"}


@dataclass(frozen=True)
class XfoilPolar:
    """One XFOIL polar: one Mach number, one Reynolds number, points sorted by angle of attack.

    Attributes
    ----------
    name : str
        Airfoil name ("" when the file gives none).
    mach_number : float
        Freestream Mach number M [-].
    reynolds_number : float or None
        Chord Reynolds number [-] (0 for an inviscid polar); None when the file gives none.
    critical_amplification : float or None
        e^N transition criterion Ncrit [-] (the first value when top and bottom are given).
    alpha_degrees : tuple of float
        Angles of attack [deg] as written, strictly increasing.
    lift_coefficient, drag_coefficient : tuple of float
        C_l, C_d [-] (C_d is XFOIL's total CD).
    moment_coefficient : tuple of float or None
        C_m about the quarter chord [-], None without a CM column.
    columns : tuple of (str, tuple of float)
        Every column as (header name as written, values), in file order, the values in the same (sorted)
        order as ``alpha_degrees``; :meth:`column` finds one by name.
    """

    name: str
    mach_number: float
    reynolds_number: float | None
    critical_amplification: float | None
    alpha_degrees: tuple[float, ...]
    lift_coefficient: tuple[float, ...]
    drag_coefficient: tuple[float, ...]
    moment_coefficient: tuple[float, ...] | None
    columns: tuple[tuple[str, tuple[float, ...]], ...] = ()

    @property
    def column_names(self) -> tuple[str, ...]:
        """Header names as written, in file order."""
        return tuple(name for name, _ in self.columns)

    def column(self, name: str) -> tuple[float, ...]:
        """Values of the column headed ``name`` (matched case-blind), e.g. "CDp" or "Top_Xtr".

        Raises
        ------
        RotorEngineError
            No such column (``parameter`` "name").
        """
        for header, values in self.columns:
            if header.lower() == str(name).lower():
                return values
        raise RotorEngineError(f"the polar has no column {name!r}; it has {list(self.column_names)}",
                               parameter="name")

    @property
    def alpha(self) -> np.ndarray:
        """Angles of attack [rad]."""
        return np.radians(np.array(self.alpha_degrees))

    def to_airfoil(self) -> TableAirfoil:
        """A single-Mach table airfoil of this polar (:func:`combine_xfoil_polars` of one polar)."""
        return combine_xfoil_polars([self])


def _split_lines(text: str) -> list[str]:
    if not isinstance(text, str):
        raise RotorEngineError("XFOIL polar text must be a string", parameter="text")
    if text.startswith("\ufeff"):
        text = text[1:]
    return re.split(r"\r\n|\r|\n", text)


def _value_after(pattern: re.Pattern, line: str, number: int, what: str) -> float | None:
    """The number after ``pattern`` (e.g. "Mach =") in ``line``, None when the pattern is absent."""
    found = pattern.search(line)
    if found is None:
        return None
    value = _NUMBER.match(line, found.end())
    if value is None:
        raise AirfoilFileError(f"{what}: no number after {found.group().strip()!r}", line=number,
                               column=found.end() + 1)
    return _finite(float(value.group()), what, number, found.end() + 1)


def _finite(value: float, what: str, line: int, column: int) -> float:
    if not np.isfinite(value):
        raise AirfoilFileError(f"{what}: {value:g} is beyond the range of a float", line=line, column=column)
    return value


def _reynolds(line: str, number: int) -> float | None:
    found = _RE.search(line)
    if found is None:
        return None
    value = _RE_VALUE.match(line, found.end())
    if value is None:
        raise AirfoilFileError("Reynolds number: no number after 'Re ='", line=number, column=found.end() + 1)
    mantissa, exponent = float(value.group(1)), value.group(2)
    reynolds = mantissa * float(f"1e{exponent}") if exponent is not None else mantissa  # "1.000 e 6" = 1e6
    return _finite(reynolds, "Reynolds number", number, found.end() + 1)  # float() of any exponent never raises


#: The checks of a polar's columns (header name, lower case) beyond finiteness.
_CHECKS = {
    "alpha": angle_problem,
    **{XFOIL_COLUMNS[key].lower(): functools.partial(coefficient_problem, key) for key in ("lift", "drag", "moment")},
}


def parse_xfoil_polar(text: str) -> XfoilPolar:
    """One XFOIL polar from its text (reading rules in the module docstring).

    Parameters
    ----------
    text : str
        The whole polar file (LF, CRLF or CR line ends).

    Returns
    -------
    XfoilPolar
        Angles kept in degrees as written (:attr:`XfoilPolar.alpha` gives radians).

    Raises
    ------
    AirfoilFileError
        With line and column: no Mach line before the column header, a Mach number that varies along the
        polar or is negative, missing or repeated required columns, a data line with a wrong number of
        values or a non-number (XFOIL writes ``********`` for an overflow), a repeated angle with
        different values, fewer than two points, or no column header at all; a number, angle or
        coefficient beyond the reader's limits, or too many data lines (module docstring).
    """
    lines = _split_lines(text)
    name, mach, reynolds, ncrit, header_at = "", None, None, None, None
    for index, line in enumerate(lines):
        number = index + 1
        tokens = line.split()
        if tokens and tokens[0].lower() == "alpha":
            header_at = index
            break
        found = _NAME.search(line)
        if found:
            name = found.group(1).strip()
            continue
        varying = _VARYING_MACH.search(line)
        if varying:
            raise AirfoilFileError("the Mach number varies along this polar (Mach number ~ 1/sqrt(CL)); a table "
                                   "needs a polar at one fixed Mach number", line=number, column=varying.start() + 1)
        value = _value_after(_MACH, line, number, "Mach number")
        if value is not None:
            if value < 0.0:
                raise AirfoilFileError(f"the Mach number must be >= 0, not {value:g}", line=number,
                                       column=_MACH.search(line).end() + 1)
            mach = value
            reynolds = _reynolds(line, number)
            ncrit = _value_after(_NCRIT, line, number, "Ncrit")
    if header_at is None:
        raise AirfoilFileError("no column-header line (alpha CL CD ...) found", line=len(lines), column=1)
    header_number = header_at + 1
    if mach is None:
        raise AirfoilFileError("no 'Mach = ...' line before the column header", line=header_number, column=1)
    header = list(_TOKEN.finditer(lines[header_at]))
    names = [token.group() for token in header]
    seen: dict[str, int] = {}
    for token in header:
        key = token.group().lower()
        if key in seen:
            raise AirfoilFileError(f"column {token.group()!r} appears twice", line=header_number,
                                   column=token.start() + 1)
        seen[key] = len(seen)
    for key in ("alpha", "lift", "drag"):
        if XFOIL_COLUMNS[key].lower() not in seen:
            raise AirfoilFileError(f"no {XFOIL_COLUMNS[key]!r} column in the header", line=header_number,
                                   column=len(lines[header_at]) + 1)
    rows: list[tuple[int, int, tuple[float, ...]]] = []  # (line, column of alpha, values)
    for index in range(header_at + 1, len(lines)):
        line, number = lines[index], index + 1
        tokens = list(_TOKEN.finditer(line))
        if not tokens:
            continue
        if not rows and all(set(t.group()) == {"-"} for t in tokens):
            continue  # the dashed line under the header
        if len(tokens) != len(names):
            where = tokens[len(names)].start() + 1 if len(tokens) > len(names) else len(line) + 1
            raise AirfoilFileError(f"{len(tokens)} values on a data line, the header names {len(names)}",
                                   line=number, column=where)
        if len(rows) == MAX_TABLE_ANGLES:
            raise AirfoilFileError(f"a polar has at most {MAX_TABLE_ANGLES} data lines", line=number,
                                   column=tokens[0].start() + 1)
        values = []
        for token, column_name in zip(tokens, names, strict=True):
            if not _NUMBER.fullmatch(token.group()):
                raise AirfoilFileError(f"{column_name}: {token.group()!r} is not a number", line=number,
                                       column=token.start() + 1)
            value = _finite(float(token.group()), column_name, number, token.start() + 1)
            check = _CHECKS.get(column_name.lower())
            problem = None if check is None else check(value)
            if problem is not None:
                raise AirfoilFileError(problem, line=number, column=token.start() + 1)
            values.append(value)
        rows.append((number, tokens[seen["alpha"]].start() + 1, tuple(values)))
    if len(rows) < 2:
        raise AirfoilFileError(f"the polar has {len(rows)} data line(s); a table needs at least 2 angles",
                               line=len(lines), column=1)
    i_alpha = seen["alpha"]
    rows.sort(key=lambda row: row[2][i_alpha])  # stable: a repeat keeps its order
    kept = [rows[0]]
    for row in rows[1:]:
        previous = kept[-1]
        if row[2][i_alpha] == previous[2][i_alpha]:
            if row[2] != previous[2]:
                first, later = sorted((previous, row))
                raise AirfoilFileError(
                    f"angle {row[2][i_alpha]:g} deg appears twice with different values (also line {first[0]})",
                    line=later[0], column=later[1])
            continue
        kept.append(row)
    data = np.array([row[2] for row in kept])
    columns = tuple((column_name, tuple(float(v) for v in data[:, k])) for k, column_name in enumerate(names))

    def column(key):
        position = seen.get(XFOIL_COLUMNS[key].lower())
        return None if position is None else tuple(float(v) for v in data[:, position])

    return XfoilPolar(name=name, mach_number=mach, reynolds_number=reynolds, critical_amplification=ncrit,
                      alpha_degrees=column("alpha"), lift_coefficient=column("lift"),
                      drag_coefficient=column("drag"), moment_coefficient=column("moment"), columns=columns)


def combine_xfoil_polars(polars: Sequence[XfoilPolar], name: str | None = None) -> TableAirfoil:
    """One table airfoil from XFOIL polars at different Mach numbers.

    The common angle grid is the intersection of the polars' ranges, [max of their first angles, min of
    their last angles], holding every angle any polar has in that range (so no polar loses a point);
    each polar is interpolated linearly onto it (``np.interp``, exact at its own points). The Mach grid is
    the polars' Mach numbers, sorted. C_m is tabulated only when every polar has a CM column. The Reynolds
    numbers are not a table dimension: polars at different Re are combined as they are (XFOIL's
    "Reynolds number fixed" sweeps usually are at one Re, or at the Re matching each Mach number).

    Parameters
    ----------
    polars : sequence of XfoilPolar
        At least one; Mach numbers distinct.
    name : str, optional
        Airfoil name; default the name of the lowest-Mach polar.

    Raises
    ------
    OutsideValidityError
        No polars, two at the same Mach number, angle ranges that share fewer than two angles, or more
        than ``MAX_TABLE_ANGLES`` angles in the combined grid.
    """
    polars = list(polars)
    if not polars or not all(isinstance(p, XfoilPolar) for p in polars):
        raise OutsideValidityError("combine_xfoil_polars needs at least one XfoilPolar", parameter="polars")
    polars.sort(key=lambda p: p.mach_number)
    mach = [p.mach_number for p in polars]
    for a, b in zip(mach, mach[1:], strict=False):
        if b == a:
            raise OutsideValidityError(f"two polars at Mach {a:g}: one polar per Mach number", parameter="polars")
    low = max(p.alpha_degrees[0] for p in polars)
    high = min(p.alpha_degrees[-1] for p in polars)
    union = np.unique(np.concatenate([p.alpha_degrees for p in polars]))
    grid = union[(union >= low) & (union <= high)]
    if grid.size < 2:
        raise OutsideValidityError(
            f"the polars' angle ranges overlap in fewer than two angles ([{low:g}, {high:g}] deg)",
            parameter="polars")
    if grid.size > MAX_TABLE_ANGLES:
        raise OutsideValidityError(
            f"the polars' angles make a table of {grid.size} angles; at most {MAX_TABLE_ANGLES}", parameter="polars")

    def table(attribute, key):
        columns = [np.interp(grid, p.alpha_degrees, getattr(p, attribute)) for p in polars]
        return AirfoilTable(tuple(mach), tuple(grid), np.column_stack(columns).tolist(), key)

    moment = (table("moment_coefficient", "moment")
              if all(p.moment_coefficient is not None for p in polars) else None)
    return TableAirfoil(polars[0].name if name is None else name, table("lift_coefficient", "lift"),
                        table("drag_coefficient", "drag"), moment, source="XFOIL")
