"""The cost model: what a request will cost, estimated from its validated body before any work starts.

A cost is in work units. One unit is one station-iteration of the BEMT solver with a plain linear airfoil in climb,
counted at the solver's iteration cap (what ``ROTOR_MAX_WORK`` has always counted), about :data:`UNIT_SECONDS` of
CPU on the CI machine kind. Every other model's cost is its measured time in those units: per operating point, per
station, per iteration where a solver has a cap, times the cost of its airfoil (a table or a blend of spanwise
sections costs several linear evaluations, and its text must be parsed). ``benchmarks/cost_model.py`` measures
the constants and prints how far each endpoint's estimate lies from its measured time.

A :class:`Cost` has two parts: ``solve``, the models' work, and ``build``, parsing the airfoil tables and building
the answer. Over ``ROTOR_MAX_WORK`` in all the request is a 422 naming the limit and the estimate (:func:`check`);
the total also decides where the request runs (``service.execution``): inline on the event loop when small, else in
a worker process.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from pydantic import BaseModel

from rotor_engine.axial import analysis

from .errors import ProblemError
from .schemas.airfoils import (
    AirfoilSpec,
    C81Airfoil,
    RefAirfoil,
    SectionedAirfoilInput,
    TableAirfoilInput,
    XfoilAirfoil,
)

#: CPU time of one work unit on the CI machine kind [s].
UNIT_SECONDS = 5e-9

# --- measured constants [work units] -------------------------------------------------------------------------------
#: One value of an answer (a number of a per-point list or of a distribution): conversion, units map, JSON.
ANSWER_VALUE = 40
#: BEMT's iteration cap per solve (the unit counts station-iterations at the cap), and the solves a thrust trim
#: takes, measured (it may take up to ``analysis.TRIM_SOLVES``).
BEMT_ITERATIONS, TRIM_SOLVES = analysis.BEMT_ITERATION_CAP, 4
#: What one BEMT solve costs beyond its stations (set-up, the iteration's per-call overhead).
BEMT_CALL = 200_000
#: A BEMT station-iteration in descent (the induced-velocity curve per annulus), in climb station-iterations, and a
#: value of its distribution in answer values (its per-station flight states and flags, measured).
DESCENT_FACTOR, DESCENT_DISTRIBUTION = 2.4, 6.5
#: BEMT's bracketed root finder (any airfoil but the plain linear one), in closed-form station-iterations, before
#: the airfoil's evaluations.
ROOT_FINDER = 1.5
#: One evaluation of lift and drag at a station, in closed-form station-iterations: a linear model, a table.
LINEAR_EVALUATION, TABLE_EVALUATION = 0.3, 1.7
#: A BEMT autorotation: per call and per station (the descent solve repeated by the search for zero torque).
AUTOROTATION_CALL, AUTOROTATION_STATION = 5_000_000, 5_000
#: Per operating point: uniform-inflow autorotation (a root search per point), the envelope's inversion for the
#: collective, uniform-inflow BET, momentum theory, ground effect, the climb analyses.
UNIFORM_AUTOROTATION_CALL, UNIFORM_AUTOROTATION_POINT = 800_000, 80_000
ENVELOPE_POINT = 250
BLADE_ELEMENT_POINT = 200
MOMENTUM_POINT = 100
GROUND_EFFECT_POINT = 100
CLIMB_POINT = 150
#: A partial-power descent (every root of one operating point), a station of the optimum rotor.
PARTIAL_POWER = 400_000
DESIGN_STATION = 2_000
#: Building a table airfoil: per character of C81 or XFOIL text, per value of a JSON table, and once per table
#: (grids, interpolators, the lift-curve fit).
TEXT_CHARACTER = 80
TABLE_VALUE = 40
TABLE_SETUP = 100_000
#: A point of the induced-velocity curve.
CURVE_POINT = 100


@dataclass(frozen=True)
class Cost:
    """A request's estimated cost [work units]: ``solve``, the models' work, and ``build``, parsing its airfoil
    tables and building its answer. ``field`` is the request field that drives the work and ``formula`` what was
    multiplied, for the 422."""

    solve: float
    build: float
    field: str = "body"
    formula: str = ""

    @property
    def total(self) -> float:
        return self.solve + self.build

    @property
    def seconds(self) -> float:
        """The estimate as CPU time on the CI machine kind [s]."""
        return self.total * UNIT_SECONDS


def check(max_work: int, cost: Cost) -> None:
    """422 naming the limit and the estimate when the request's cost exceeds ``max_work`` (ROTOR_MAX_WORK)."""
    if cost.total > max_work:
        raise ProblemError.invalid_field(
            cost.field,
            f"the estimated cost, {cost.formula} = {cost.solve:.4g} units for the analysis and {cost.build:.4g} for "
            f"the tables and the answer, {cost.total:.4g} in all, exceeds the limit of {max_work:.4g} (ROTOR_MAX_WORK)",
        )


def limit(maximum: int, count: int, field: str, what: str) -> None:
    """422 before any work when a count (stations x points, values returned) exceeds its own limit."""
    if count > maximum:
        raise ProblemError.invalid_field(field, f"{what} = {count} exceeds the limit of {maximum}")


def answer_values(response: type[BaseModel], points: int) -> int:
    """Values of an answer with one value per point in each of its fields (an upper bound)."""
    return points * len(response.model_fields)


# --- airfoils ------------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class AirfoilCost:
    """What an airfoil input costs: ``evaluation``, one lift and drag evaluation at a station in closed-form
    station-iterations; ``closed_form``, whether BEMT's closed-form inflow applies (a plain linear model);
    ``build``, the units to build it (parsing, converting tables), each named airfoil counted once."""

    evaluation: float
    closed_form: bool
    build: float

    @property
    def station(self) -> float:
        """A BEMT station-iteration with this airfoil, in closed-form station-iterations."""
        return 1.0 if self.closed_form else ROOT_FINDER + self.evaluation


def airfoil(spec, airfoils: dict | None = None) -> AirfoilCost:
    """The cost of an airfoil input and the request's ``airfoils`` map it may reference (each entry is built once
    per request, however many sections name it)."""
    return _Airfoils(airfoils or {}).cost(spec)


class _Airfoils:
    def __init__(self, named: dict) -> None:
        self.named, self.built = named, set()

    def cost(self, spec) -> AirfoilCost:
        if isinstance(spec, AirfoilSpec):
            plain = spec.zero_lift_angle == 0 and spec.max_lift_coefficient is None and not spec.prandtl_glauert
            return AirfoilCost(LINEAR_EVALUATION, plain, 0.0)
        if isinstance(spec, RefAirfoil):
            return self._named(spec.ref)
        if isinstance(spec, SectionedAirfoilInput):
            parts = [self.cost(section.airfoil) for section in spec.sections]
            return AirfoilCost(sum(p.evaluation for p in parts), False, sum(p.build for p in parts))
        return AirfoilCost(TABLE_EVALUATION, False, table_build(spec))

    def _named(self, name: str) -> AirfoilCost:
        spec = self.named.get(name)
        if spec is None:  # the conversion refuses it, before any work
            return AirfoilCost(LINEAR_EVALUATION, False, 0.0)
        cost = _Airfoils({}).cost(spec)
        if name in self.built:
            return AirfoilCost(cost.evaluation, cost.closed_form, 0.0)
        self.built.add(name)
        return cost


def table_build(spec) -> float:
    """Units to build a table airfoil from C81 text, XFOIL polars or a JSON table."""
    if isinstance(spec, C81Airfoil) or getattr(spec, "c81", None):
        return TABLE_SETUP + TEXT_CHARACTER * len(spec.c81)
    if isinstance(spec, XfoilAirfoil) or getattr(spec, "xfoil", None):
        return TABLE_SETUP + TEXT_CHARACTER * sum(len(text) for text in spec.xfoil)
    if isinstance(spec, TableAirfoilInput):
        tables = (spec.table.lift, spec.table.drag, spec.table.moment)
        return TABLE_SETUP + TABLE_VALUE * sum(len(t.alpha) * len(t.mach) for t in tables if t is not None)
    return 0.0


def rotor(spec, airfoils: dict | None) -> AirfoilCost:
    """The cost of a rotor block: its airfoil's (its chord and twist tables are small)."""
    return airfoil(spec.airfoil, airfoils)


# --- the axial endpoints -------------------------------------------------------------------------------------------


def _descends(climb_rate) -> bool:
    values: Iterable[float] = climb_rate if isinstance(climb_rate, list) else (climb_rate,)
    return any(value < 0 for value in values)


def momentum(body, points: int, response: type[BaseModel]) -> Cost:
    """Actuator-disk theory: closed forms per point."""
    return Cost(points * MOMENTUM_POINT, ANSWER_VALUE * answer_values(response, points), "thrust",
                f"{points} operating points x {MOMENTUM_POINT}")


def blade_element(body, points: int, response: type[BaseModel]) -> Cost:
    """Uniform-inflow BET: closed forms per point (the airfoil enters through its lift slope and mean drag)."""
    parts = rotor(body.rotor, body.airfoils)
    return Cost(points * BLADE_ELEMENT_POINT, parts.build + ANSWER_VALUE * answer_values(response, points),
                "collective", f"{points} operating points x {BLADE_ELEMENT_POINT}")


def climb(body, points: int, response: type[BaseModel]) -> Cost:
    """The climb analyses: closed forms per point, and one BET hover solve with a rotor."""
    build = 0.0 if body.rotor is None else rotor(body.rotor, body.airfoils).build
    return Cost(points * CLIMB_POINT + BLADE_ELEMENT_POINT, build + ANSWER_VALUE * answer_values(response, points),
                "climb_rate", f"{points} operating points x {CLIMB_POINT}")


def bemt(settings, body, points: int, response: type[BaseModel], distribution: type[BaseModel]) -> Cost:
    """BEMT: operating points x stations x iterations (the cap, times the trim's solves when a thrust is the
    target) x the station cost of the airfoil, in descent x the descent solver's factor. Refuses stations x points
    and a returned distribution beyond their own limits."""
    station_points = points * body.stations
    limit(settings.max_station_points, station_points, "stations", "stations x operating points")
    parts = rotor(body.rotor, body.airfoils)
    solves = 1 if body.collective is not None else TRIM_SOLVES
    factor = parts.station * (DESCENT_FACTOR if _descends(body.climb_rate) else 1.0)
    cost = Cost(
        solves * factor * (BEMT_CALL + station_points * BEMT_ITERATIONS),
        parts.build + ANSWER_VALUE * answer_values(response, points),
        "stations",
        f"solves x (a solve's set-up + stations x operating points x iterations) x airfoil cost ({solves} x "
        f"({BEMT_CALL:g} + {body.stations} x {points} x {BEMT_ITERATIONS}) x {factor:.3g})",
    )
    check(settings.max_work, cost)
    if not body.include_distribution:
        return cost
    limit(settings.max_distribution_values, station_points, "include_distribution",
          "stations x operating points with the distribution returned (set it false for totals only)")
    per_value = ANSWER_VALUE * (DESCENT_DISTRIBUTION if _descends(body.climb_rate) else 1.0)
    return Cost(cost.solve, cost.build + per_value * answer_values(distribution, station_points), cost.field,
                cost.formula)


def autorotation(settings, body, points: int, response: type[BaseModel], distribution: type[BaseModel]) -> Cost:
    """Vertical autorotation: per point a root search (uniform inflow), or with BEMT points x stations x the
    autorotation station x the airfoil's station cost (the distribution is always returned, within its limit)."""
    parts = rotor(body.rotor, body.airfoils)
    build = parts.build + ANSWER_VALUE * answer_values(response, points)
    if body.method != "bemt":
        return Cost(UNIFORM_AUTOROTATION_CALL + points * UNIFORM_AUTOROTATION_POINT, build, "collective",
                    f"{UNIFORM_AUTOROTATION_CALL:g} + {points} collectives x {UNIFORM_AUTOROTATION_POINT}")
    station_points = points * body.stations
    limit(settings.max_distribution_values, station_points, "stations", "stations x collectives (BEMT distribution)")
    return Cost(
        parts.station * (AUTOROTATION_CALL + station_points * AUTOROTATION_STATION),
        build + ANSWER_VALUE * answer_values(distribution, station_points),
        "stations",
        f"(a search + stations x collectives x a station's search) x airfoil cost ({AUTOROTATION_CALL:g} + "
        f"{body.stations} x {points} x {AUTOROTATION_STATION}) x {parts.station:.3g}",
    )


def envelope(body, points: int, response: type[BaseModel]) -> Cost:
    """The vertical envelope: the BET inversion per climb rate (the engine's default grid when none is given)."""
    points = points if body.climb_rate is not None else analysis.ENVELOPE_DEFAULT[2]
    parts = rotor(body.rotor, body.airfoils)
    return Cost(points * ENVELOPE_POINT, parts.build + ANSWER_VALUE * answer_values(response, points),
                "climb_rate", f"{points} climb rates x {ENVELOPE_POINT}")


def partial_power(body) -> Cost:
    """Partial-power descent: one operating point, every root."""
    return Cost(PARTIAL_POWER, rotor(body.rotor, body.airfoils).build, "power", "one operating point")


def ground_effect(points: int, response: type[BaseModel]) -> Cost:
    """Ground effect: closed forms per point."""
    return Cost(points * GROUND_EFFECT_POINT, ANSWER_VALUE * answer_values(response, points), "height",
                f"{points} heights x {GROUND_EFFECT_POINT}")


def design(body) -> Cost:
    """The optimum hovering rotor: closed forms per station."""
    return Cost(body.stations * DESIGN_STATION, 3 * ANSWER_VALUE * body.stations, "stations",
                f"{body.stations} stations x {DESIGN_STATION}")


def induced_velocity_curve(points: int) -> Cost:
    """The universal induced-velocity curve: closed forms per point."""
    return Cost(points * CURVE_POINT, 5 * ANSWER_VALUE * points, "points", f"{points} points x {CURVE_POINT}")


def airfoil_parse(body) -> Cost:
    """/v1/airfoils/parse: the file's parse, and the table it returns (half as costly again, measured)."""
    return Cost(0.0, 1.5 * table_build(body), "body", "parsing")


# --- forward flight (service/routers/forward.py, forward_rotor.py, trim.py) ----------------------------------------

#: Per point: Glauert's momentum inflow with an inflow model's gradients, the energy method's power required.
INFLOW_POINT = 200
POWER_POINT = 200
#: A helicopter's performance: its speed searches and the ceilings that repeat them.
PERFORMANCE = 12_000_000
#: The numerical rotor model: per point beyond its grid, and per cell (azimuth x radial) and flap term (2H + 1) with
#: the iterations it takes (momentum inflow included, measured), for a linear airfoil.
FORWARD_POINT, FORWARD_TERM = 18_000, 2.5
#: The closed forms per operating point, with the stall-lattice search (point by point).
FORWARD_CLOSED_FORM_POINT = 180_000
#: Rotor evaluations a trim takes at most on the reference aircraft (the physics page: 13–40), and one evaluation
#: by the closed forms (without the stall search).
TRIM_EVALUATIONS, TRIM_CLOSED_FORM_EVALUATION = 40, 60_000


def forward_inflow(points: int, response: type[BaseModel]) -> Cost:
    """/v1/forward/inflow: Glauert's inflow (Newton's method, or every root) per point."""
    return Cost(points * INFLOW_POINT, ANSWER_VALUE * answer_values(response, points), "advance_ratio",
                f"{points} operating points x {INFLOW_POINT}")


def forward_power(body, points: int, response: type[BaseModel]) -> Cost:
    """/v1/forward/power: the energy method per airspeed."""
    parts = rotor(body.helicopter.main_rotor, body.airfoils)
    return Cost(points * POWER_POINT, parts.build + ANSWER_VALUE * answer_values(response, points), "speed",
                f"{points} airspeeds x {POWER_POINT}")


def forward_performance(body) -> Cost:
    """/v1/forward/performance: the speed searches and ceilings of one helicopter."""
    return Cost(PERFORMANCE, rotor(body.helicopter.main_rotor, body.airfoils).build, "helicopter",
                "the speed searches and ceilings")


def rotor_evaluation(options, parts: AirfoilCost) -> float:
    """One evaluation of a rotor in forward flight at one point, by ``options.method`` (closed_form or numerical:
    points beyond the grid + cells x (2 harmonics + 1) x the airfoil's cost relative to a linear one)."""
    if options.method == "closed_form":
        return FORWARD_CLOSED_FORM_POINT
    numerical = options.numerical_options()
    terms = numerical["azimuth_points"] * numerical["radial_points"] * (2 * numerical["harmonics"] + 1)
    return FORWARD_POINT + terms * FORWARD_TERM * parts.evaluation / LINEAR_EVALUATION


def forward_rotor(settings, body, points: int, response: type[BaseModel]) -> Cost:
    """/v1/forward/rotor: operating points x a rotor evaluation (:func:`rotor_evaluation`); the maps, when returned,
    within ``ROTOR_MAX_DISTRIBUTION_VALUES``."""
    parts = rotor(body.rotor, body.airfoils)
    build = parts.build + ANSWER_VALUE * answer_values(response, points)
    if getattr(body, "include_maps", False):
        numerical = body.numerical_options()
        cells = points * numerical["azimuth_points"] * numerical["radial_points"]
        limit(settings.max_distribution_values, cells, "include_maps",
              "operating points x azimuth_points x radial_points with the maps returned")
        build += ANSWER_VALUE * 8 * cells  # a handful of maps of a value per cell
    per_point = rotor_evaluation(body, parts)
    return Cost(points * per_point, build, "advance_ratio" if body.speed is None else "speed",
                f"operating points x a rotor evaluation ({points} x {per_point:.4g})")


def trim(body, points: int, response: type[BaseModel]) -> Cost:
    """/v1/trim: airspeeds x trim evaluations x a rotor evaluation (closed forms without the stall search)."""
    parts = rotor(body.helicopter.main_rotor, body.airfoils)
    per_evaluation = TRIM_CLOSED_FORM_EVALUATION if body.method == "closed_form" else rotor_evaluation(body, parts)
    build = parts.build + ANSWER_VALUE * answer_values(response, points)
    return Cost(points * TRIM_EVALUATIONS * per_evaluation, build, "speed",
                f"airspeeds x trim evaluations x a rotor evaluation ({points} x {TRIM_EVALUATIONS} x "
                f"{per_evaluation:.4g})")
