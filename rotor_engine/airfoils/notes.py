"""What an analysis says about its section aerodynamics: the note naming the airfoil source used, and the
warning for a Mach-dependent table read without a speed of sound."""

from __future__ import annotations

import numpy as np

from rotor_engine.airfoils.models import LinearAirfoil, SectionedAirfoil, TableAirfoil

_TABLE_SOURCES = {"C81": "C81 table", "XFOIL": "XFOIL polars", "JSON": "JSON table", "table": "table"}


def airfoil_note(airfoil) -> str:
    """The airfoil source an analysis used, for its ``models`` notes: the linear model (its slope and drag
    polynomial), a C81 table, XFOIL polars or a JSON table (named, with its Mach range), or the sections."""
    if isinstance(airfoil, LinearAirfoil):
        return _linear_note(airfoil)
    if isinstance(airfoil, TableAirfoil):
        return _table_note(airfoil)
    if isinstance(airfoil, SectionedAirfoil):
        parts = "; ".join(f"x = {x:g}: {airfoil_note(section)}" for x, section in airfoil.sections)
        return f"sections blended linearly in r/R ({parts})"
    return f"{type(airfoil).__name__} (user-supplied section model)"


def _linear_note(airfoil: LinearAirfoil) -> str:
    d0, d1, d2 = airfoil.drag_coefficients
    note = (f"linear model: C_l = a (alpha - alpha_0), a = {airfoil.lift_curve_slope:g} /rad, "
            f"alpha_0 = {np.degrees(airfoil.zero_lift_angle):g} deg (notes Eq. 2.1.4); "
            f"C_d = {d0:g} + {d1:g} alpha + {d2:g} alpha^2 (notes Eq. 2.1.6)")
    if airfoil.max_lift_coefficient is not None:
        note += f"; C_l clipped at +-{airfoil.max_lift_coefficient:g}"
    if airfoil.prandtl_glauert:
        note += "; Prandtl-Glauert compressibility"
    return note


def _table_note(airfoil: TableAirfoil) -> str:
    mach = airfoil.lift.mach
    grid = f"Mach {mach[0]:g}" if len(mach) == 1 else f"Mach {mach[0]:g} to {mach[-1]:g}"
    parts = "C_l, C_d" + (", C_m" if airfoil.moment is not None else "")
    source = _TABLE_SOURCES.get(airfoil.source, airfoil.source)
    return f"{source} {airfoil.name!r}: {parts} interpolated in angle of attack and {grid}, clamped at the edges"


def mach_dependent(airfoil) -> bool:
    """Whether any section's coefficients depend on the Mach number (a table of several Mach numbers, or the
    linear model with Prandtl-Glauert)."""
    if isinstance(airfoil, TableAirfoil):
        return any(len(table.mach) > 1 for table in (airfoil.lift, airfoil.drag))
    if isinstance(airfoil, LinearAirfoil):
        return airfoil.prandtl_glauert
    if isinstance(airfoil, SectionedAirfoil):
        return any(mach_dependent(section) for _, section in airfoil.sections)
    return False


#: The warning for a Mach-dependent airfoil read without a speed of sound.
NO_SPEED_OF_SOUND = (
    "the airfoil data depend on the Mach number, but the atmosphere gives no speed of sound (a density alone): "
    "tables are read at their lowest Mach number and Prandtl-Glauert is off; give atmosphere.temperature or "
    "atmosphere.speed_of_sound with the density, or an altitude"
)


def mach_warning(airfoil, speed_of_sound: float | None) -> str | None:
    """:data:`NO_SPEED_OF_SOUND` when ``airfoil`` is :func:`mach_dependent` and ``speed_of_sound`` is None."""
    return NO_SPEED_OF_SOUND if speed_of_sound is None and mach_dependent(airfoil) else None
