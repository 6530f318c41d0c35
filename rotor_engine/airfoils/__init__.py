"""Section aerodynamics: the airfoil models (:mod:`.models`) and the C81 and XFOIL table readers
(:mod:`.c81`, :mod:`.xfoil`), and the notes an analysis gives about them (:mod:`.notes`). The public names are
re-exported here."""

from rotor_engine.airfoils.models import (
    LIFT_SLOPE_FIT_HALF_WIDTH,
    NOTES_DRAG_COEFFICIENTS,
    NOTES_LIFT_CURVE_SLOPE,
    REFERENCE_STATION,
    STALL_SEARCH_RANGE,
    SYMMETRIC_TOLERANCE,
    Airfoil,
    AirfoilFileError,
    AirfoilTable,
    LinearAirfoil,
    SectionedAirfoil,
    TableAirfoil,
    TableLookup,
    is_spanwise,
    prandtl_glauert_factor,
    require_symmetric_linear_lift,
    section_drag_coefficient,
    section_lift_coefficient,
    section_out_of_range,
    zero_lift_angle,
)
from rotor_engine.airfoils.notes import NO_SPEED_OF_SOUND, airfoil_note, mach_dependent, mach_warning

__all__ = [
    "NO_SPEED_OF_SOUND",
    "airfoil_note",
    "mach_dependent",
    "mach_warning",
    "NOTES_DRAG_COEFFICIENTS",
    "NOTES_LIFT_CURVE_SLOPE",
    "LIFT_SLOPE_FIT_HALF_WIDTH",
    "STALL_SEARCH_RANGE",
    "REFERENCE_STATION",
    "AirfoilFileError",
    "Airfoil",
    "is_spanwise",
    "section_lift_coefficient",
    "section_drag_coefficient",
    "section_out_of_range",
    "prandtl_glauert_factor",
    "LinearAirfoil",
    "AirfoilTable",
    "TableLookup",
    "TableAirfoil",
    "SectionedAirfoil",
    "zero_lift_angle",
    "SYMMETRIC_TOLERANCE",
    "require_symmetric_linear_lift",
]
