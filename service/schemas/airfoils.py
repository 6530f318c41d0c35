"""Airfoil inputs: the linear model, C81 text, XFOIL polars, an inline table, a reference to the request's
``airfoils`` map, or spanwise sections of these. Chosen by the key present (``c81``, ``xfoil``, ``table``,
``ref``, ``sections``; otherwise the linear model)."""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import Discriminator, Field, Tag, ValidationInfo, field_validator, model_validator
from pydantic_core import PydanticCustomError

from rotor_engine.airfoils.models import (
    MAX_TABLE_ANGLE,
    MAX_TABLE_ANGLES,
    MAX_TABLE_COEFFICIENT,
    MAX_TABLE_MACH,
    NONNEGATIVE_DRAG,
    NOTES_DRAG_COEFFICIENTS,
    NOTES_LIFT_CURVE_SLOPE,
    row_problem,
)

from .base import ApiModel, ResponseModel, quantity

MAX_FILE_CHARACTERS = 400_000
#: Most entries in a request's ``airfoils`` map (each may hold a whole table file).
MAX_NAMED_AIRFOILS = 64


class AirfoilSpec(ApiModel):
    """Linear section model: C_l = a α, C_d0 = δ0 + δ1 α + δ2 α² (α in rad), notes Eqs. (2.1.4), (2.1.6)."""

    lift_curve_slope: quantity(
        "1/rad", "Lift-curve slope a [1/rad], 0.5 to 10; the notes use 5.73", example="0.1 1/deg", ge=0.5, le=10
    ) = NOTES_LIFT_CURVE_SLOPE
    drag_coefficients: list[Annotated[float, Field(ge=-10, le=10)]] = Field(
        default_factory=lambda: list(NOTES_DRAG_COEFFICIENTS),  # a factory: a list default is deep-copied each time
        json_schema_extra={"default": list(NOTES_DRAG_COEFFICIENTS)},
        min_length=3,
        max_length=3,
        description="Profile-drag polynomial (δ0, δ1, δ2) of C_d0 = δ0 + δ1 α + δ2 α², α in rad [-, 1/rad, 1/rad^2]; "
        "default the notes' Eq. (2.2.27).",
    )
    stall_angle: quantity(
        "deg", "Stall angle of attack [deg], to flag stall", example="0.2 rad", optional=True, ge=1, le=30
    ) = None
    zero_lift_angle: quantity(
        "deg", "Zero-lift angle α0 [deg]: C_l = a(α − α0)", example="-0.03 rad", ge=-10, le=10
    ) = 0.0
    max_lift_coefficient: float | None = Field(None, gt=0, le=3, description="C_l,max: lift clipped at ±C_l,max [-].")
    prandtl_glauert: bool = Field(False, description="Divide C_l by √(1 − M²) at the local Mach number (BEMT).")

    @model_validator(mode="after")
    def _positive_drag(self) -> AirfoilSpec:
        d0, d1, d2 = self.drag_coefficients
        minimum = d0 - d1**2 / (4 * d2) if d2 > 0 else (d0 if d1 == 0 else -1.0)
        if d2 < 0 or minimum < 0:
            raise PydanticCustomError("drag_polynomial", f"drag polynomial {NONNEGATIVE_DRAG}")
        return self


class C81Airfoil(ApiModel):
    """A C81 airfoil table (CAMRAD/RCAS format, fixed columns or free format) as text."""

    c81: str = Field(min_length=1, max_length=MAX_FILE_CHARACTERS, description="The C81 file's text [-].")


class XfoilAirfoil(ApiModel):
    """XFOIL polar files, one Mach number each, combined into one (alpha, Mach) table."""

    xfoil: list[Annotated[str, Field(min_length=1, max_length=MAX_FILE_CHARACTERS)]] = Field(
        min_length=1, max_length=20, description="Each polar file's text [-]."
    )


class CoefficientTable(ApiModel):
    """One coefficient over an (alpha, Mach) grid: values[i][j] at alpha[i], mach[j]."""

    mach: list[float] = Field(min_length=1, max_length=MAX_TABLE_MACH, description="Mach numbers, increasing [-].")
    alpha: list[Annotated[float, Field(ge=-MAX_TABLE_ANGLE, le=MAX_TABLE_ANGLE)]] = Field(
        min_length=2, max_length=MAX_TABLE_ANGLES, description="Angles of attack, increasing [deg]."
    )
    values: list[Annotated[list[float], Field(max_length=MAX_TABLE_MACH)]] = Field(
        min_length=2,
        max_length=MAX_TABLE_ANGLES,
        description=f"Coefficient values, one row per angle and one value per Mach number, of magnitude at most "
        f"{MAX_TABLE_COEFFICIENT:g} (C_d >= 0) [-].",
    )


class AirfoilTableData(ApiModel):
    """The JSON table that /v1/airfoils/parse returns."""

    name: str = Field(max_length=120, description="Airfoil name [-].")
    lift: CoefficientTable = Field(description="Lift coefficient table.")
    drag: CoefficientTable = Field(description="Drag coefficient table.")
    moment: CoefficientTable | None = Field(None, description="Pitching-moment coefficient table.")

    @field_validator("lift", "drag", "moment")
    @classmethod
    def _physical(cls, table: CoefficientTable | None, info: ValidationInfo) -> CoefficientTable | None:
        """Refuse the first coefficient a table file could not hold either (C_d < 0, |C| > the bound), by row."""
        for i, row in enumerate(table.values if table is not None else ()):
            if row and (refused := row_problem(info.field_name, row)) is not None:
                j, problem = refused
                raise PydanticCustomError(
                    "table_coefficient", "values[{i}][{j}]: {problem}", {"i": i, "j": j, "problem": problem}
                )
        return table


class TableAirfoilInput(ApiModel):
    """An inline table in the format /v1/airfoils/parse returns."""

    table: AirfoilTableData = Field(description="The airfoil table.")


class RefAirfoil(ApiModel):
    """A name in the request's top-level ``airfoils`` map."""

    ref: str = Field(min_length=1, max_length=64, description="Key in the request's airfoils map [-].")


def _kind(value: Any) -> str:
    if isinstance(value, dict):
        return next((key for key in ("c81", "xfoil", "table", "ref", "sections") if key in value), "linear")
    return {
        C81Airfoil: "c81",
        XfoilAirfoil: "xfoil",
        TableAirfoilInput: "table",
        RefAirfoil: "ref",
        SectionedAirfoilInput: "sections",
    }.get(type(value), "linear")


SectionAirfoil = Annotated[
    Annotated[AirfoilSpec, Tag("linear")]
    | Annotated[C81Airfoil, Tag("c81")]
    | Annotated[XfoilAirfoil, Tag("xfoil")]
    | Annotated[TableAirfoilInput, Tag("table")]
    | Annotated[RefAirfoil, Tag("ref")],
    Discriminator(_kind),
]


class Section(ApiModel):
    """One spanwise section: its airfoil holds at x and blends linearly toward its neighbours."""

    x: float = Field(ge=0, le=1, description="Station x = r/R of the section [-].")
    airfoil: SectionAirfoil = Field(description="The section's airfoil (any kind but sections).")


class SectionedAirfoilInput(ApiModel):
    """Airfoils that differ along the span, blended linearly in x (constant beyond the first and last)."""

    sections: list[Section] = Field(min_length=1, max_length=20, description="Sections in increasing x.")


AirfoilInput = Annotated[
    Annotated[AirfoilSpec, Tag("linear")]
    | Annotated[C81Airfoil, Tag("c81")]
    | Annotated[XfoilAirfoil, Tag("xfoil")]
    | Annotated[TableAirfoilInput, Tag("table")]
    | Annotated[RefAirfoil, Tag("ref")]
    | Annotated[SectionedAirfoilInput, Tag("sections")],
    Discriminator(_kind),
]
NamedAirfoils = Annotated[
    dict[Annotated[str, Field(min_length=1, max_length=64)], SectionAirfoil],
    Field(max_length=MAX_NAMED_AIRFOILS),
]


class AirfoilParseRequest(ApiModel):
    """A C81 file or XFOIL polars to check and convert to the JSON table."""

    c81: str | None = Field(None, min_length=1, max_length=MAX_FILE_CHARACTERS, description="C81 file text [-].")
    xfoil: list[Annotated[str, Field(min_length=1, max_length=MAX_FILE_CHARACTERS)]] | None = Field(
        None, min_length=1, max_length=20, description="XFOIL polar files' text [-]."
    )


class GridSummary(ResponseModel):
    mach_points: int = Field(description="Number of Mach numbers [-].")
    alpha_points: int = Field(description="Number of angles of attack [-].")
    mach_range: list[float] = Field(description="Lowest and highest Mach number [-].")
    alpha_range: list[float] = Field(description="Lowest and highest angle of attack [deg].")


class AirfoilParseResponse(ResponseModel):
    """The parsed table, its grids and derived properties, and any problems found."""

    table: AirfoilTableData = Field(description="The table in the JSON form the analyses accept as {'table': ...}.")
    grids: dict[Literal["lift", "drag", "moment"], GridSummary] = Field(description="Grid of each table.")
    lift_curve_slope: float = Field(description="Fitted lift-curve slope near zero lift at the lowest Mach [1/rad].")
    zero_lift_angle: float = Field(description="Zero-lift angle at the lowest Mach [deg].")
    stall_angle: float | None = Field(description="Angle of the lift maximum at the lowest Mach [deg]; null if none.")
    problems: list[str] = Field(description="Things worth checking in the file (they did not stop the parse).")
    units: dict[str, str] = Field(default_factory=dict, description="Unit of each dimensional output field [-].")
