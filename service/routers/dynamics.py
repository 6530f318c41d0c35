"""Blade dynamics and aeroelastic stability: hover flap dynamics of a rotor, Floquet stability of flapping in forward
flight, pitch–flap flutter, typical-section flutter and flap–lag stability in hover (notes ch. 3, 5, 6)."""

from __future__ import annotations

import math

import numpy as np
from fastapi import Query, Request

from rotor_engine.dynamics import analysis
from rotor_engine.dynamics.eigen import EigenSolution
from rotor_engine.dynamics.flap import FlapProperties
from rotor_engine.dynamics.flap_lag import COLLECTIVE_STEP, LAG_FREQUENCY_STEP, MAX_COLLECTIVE, FlapLagBlade
from rotor_engine.dynamics.floquet import MAX_ADVANCE_RATIO, SCAN_STEP
from rotor_engine.dynamics.pitch_flap import PitchFlapBlade
from rotor_engine.dynamics.typical_section import AERODYNAMICS, TypicalSection
from rotor_engine.errors import RotorEngineError
from rotor_engine.rotor import Rotor

from .. import convert, cost, sweeps
from ..adapter import fill
from ..config import settings_of
from ..errors import ProblemError
from ..execution import answer
from ..http.routing import topic_router
from ..rotor_cache import RotorCache
from ..schemas.common import FLAP_PROPERTIES, RotorSpec, SpanTable
from ..schemas.dynamics import (
    EigenSolutionOut,
    Exponent,
    FlapFloquetRequest,
    FlapFloquetResponse,
    FlapLagRequest,
    FlapLagResponse,
    FlapRequest,
    FlapResponse,
    HingeMomentCoefficients,
    ModeComponent,
    Multiplier,
    PitchFlapRequest,
    PitchFlapResponse,
    Refinement,
    TypicalSectionRequest,
    TypicalSectionResponse,
    VgData,
    VgMode,
)
from ..units import UNITS_QUERY_DESCRIPTION, UnitSystem

UNITS = Query("si", description=UNITS_QUERY_DESCRIPTION)
router = topic_router("blade dynamics and stability", "/v1")

#: Engine arguments of the hover flap analysis → the request field that carries them (the rotor block's flap
#: properties carry the names of the engine's flap_properties).
FLAP_PARAMETERS = {
    **{name: f"rotor.{name}" for name in (*FLAP_PROPERTIES, "omega")},
    "cyclic_cosine": "theta_1c",
    "cyclic_sine": "theta_1s",
    "stall_angle": "rotor.airfoil",
    "lift_slope": "rotor.airfoil",
}


# --- the cost model (service.cost's work units, about 6 ns of CPU each; measured by benchmarks/dynamics.py) ---------

#: Hover flap: the rotor's flap properties, modes and answer; per operating point the closed forms and stall check.
FLAP_SETUP, FLAP_POINT = 250_000, 5_000
#: Floquet: a call of the stacked integration (its per-step overheads); a system integrated over one revolution,
#: at advance ratios up to about 1 (the steps grow with the largest μ: x (1 + (μ/3)²)); the boundary's brentq
#: refinement (single-system integrations).
FLOQUET_CALL, FLOQUET_REVOLUTION, FLOQUET_REFINEMENT = 30_000_000, 70_000, 80_000_000
#: Pitch-flap: the torsion-frequency scans (eigenvalues, Routh–Hurwitz, refinements); the modes at one ν_θ.
PITCH_FLAP_SCAN, PITCH_FLAP_POINT = 8_000_000, 70_000
#: Typical section: the flutter refinement, and per reduced speed of the sweep (Cₖ = 1; Theodorsen's p-k iterations).
SECTION_SETUP, SECTION_SPEED = 5_000_000, {False: 125_000, True: 1_200_000}
#: Flap-lag: the modes at one operating point; a point of a collective scan (eigenvalues and Routh–Hurwitz) and of a
#: lag-frequency scan.
FLAP_LAG_POINT, FLAP_LAG_COLLECTIVE_STEP, FLAP_LAG_FREQUENCY_STEP = 75_000, 5_000, 4_000
#: Values an answer carries per point in a nested block: a mode (eigenvalue, damping, frequency, its components), a
#: pair of multipliers and exponents, a reduced speed of the V–g data.
EIGEN_VALUES, MULTIPLIER_VALUES, VG_VALUES = 15, 18, 12


def _eigen(solution: EigenSolution) -> EigenSolutionOut:
    """The answer's form of an engine eigen-solution."""
    damping = solution.damping_ratio
    return EigenSolutionOut(
        real=solution.real, imag=solution.imag, frequency=solution.frequency,
        damping_ratio=damping if math.isfinite(damping) else None, stable=solution.stable, label=solution.label,
        mode=[ModeComponent(dof=dof, real=c.real, imag=c.imag, share=solution.shares[dof])
              for dof, c in solution.mode.items()],
    )


def _eigens(solutions) -> list[EigenSolutionOut]:
    return [_eigen(s) for s in solutions]


def _common(found: analysis.DynamicsAnalysis, result) -> dict:
    """The fields every dynamics answer fills from its analysis."""
    return {"model": result.model, "conventions": result.conventions, "assumptions": list(found.assumptions),
            "models": found.notes, "warnings": list(found.warnings)}


def _refinement(converged: bool, iterations: int, residual: float | None) -> Refinement:
    return Refinement(converged=bool(converged), iterations=int(iterations),
                      residual=None if residual is None else float(residual))


# --- POST /v1/dynamics/flap -----------------------------------------------------------------------------------------

FLAP_BRANCH = ("eigenvalues: the flap pair of the hover state matrix, least stable first; response: the exact "
               "periodic (1/rev) solution")


@router.post("/dynamics/flap", response_model=FlapResponse, summary="Hover flap dynamics, response and hub moments")
async def dynamics_flap(body: FlapRequest, request: Request, units: UnitSystem = UNITS) -> FlapResponse:
    """Flap frequency, Lock number and eigenvalues of a rotor's blades, the coning, the 1/rev flapping under cyclic
    pitch (phase lag and gain) and the steady hub moments of the tilted tip-path plane (notes §3.1–3.6.3)."""
    settings = settings_of(request)
    operating = {"collective": body.collective, "theta_1c": body.theta_1c, "theta_1s": body.theta_1s,
                 "inflow_ratio": body.inflow_ratio, "ct": body.ct, "thrust": body.thrust}
    points, sweep = convert.check_sweep(settings.max_sweep_points, **operating)
    estimate = cost.Cost(FLAP_SETUP + points * FLAP_POINT,
                         cost.rotor(body.rotor, body.airfoils).build + _answer_cost(FlapResponse, points),
                         "collective", f"{FLAP_SETUP} + {points} operating points x {FLAP_POINT}")
    return await answer(request, estimate, _flap, body, sweeps.screen(points, sweep), units)


def _flap(body: FlapRequest, screen: sweeps.Screen, units: UnitSystem, rotors: RotorCache) -> FlapResponse:
    air = convert.air_state(body.atmosphere)
    rotor = convert.rotor(body.rotor, body.airfoils, rotors)
    omega = convert.omega(body.rotor) if body.thrust is not None or _has_speed(body.rotor) else None
    found = _hover_flap(body, rotor, air.density, omega)
    result = found.result
    properties, m = result.properties, result.coefficients
    values = fill(
        FlapResponse, result, screen.sweep,
        **screen.answer(), **_common(found, result), branch=FLAP_BRANCH, atmosphere=convert.atmosphere_out(air),
        lock_number=properties.lock_number, flap_frequency=properties.flap_frequency,
        hinge_offset=properties.hinge_offset, pitch_flap_coupling=math.degrees(properties.pitch_flap_coupling),
        pitch_flap_ratio=properties.pitch_flap_ratio, flap_inertia=properties.flap_inertia, omega=omega,
        hinge_moment_coefficients=HingeMomentCoefficients(pitch=m.pitch, twist=m.twist, inflow=m.inflow,
                                                          flap_rate=m.flap_rate),
        eigenvalues=_eigens(result.eigenvalues),
        **{name: screen.values(getattr(body, name)) for name in ("collective", "theta_1c", "theta_1s")},
        **{name: None if getattr(result, name) is None else screen.values(getattr(result, name), name=name)
           for name in ("roll_moment", "pitch_moment")},
    )
    return convert.finish(FlapResponse(**values), units)


def _has_speed(spec: RotorSpec) -> bool:
    return spec.omega is not None or spec.tip_speed is not None


def _hover_flap(body: FlapRequest, rotor: Rotor, air_density: float, omega: float | None):
    """The engine's hover flap analysis, its errors naming the request's fields."""
    spec = body.rotor
    if isinstance(spec.twist, SpanTable):
        raise ProblemError.invalid_field("rotor.twist", "the flap analysis takes a linear twist (a number)")
    try:
        return analysis.hover_flap(
            rotor, air_density, omega, flap_inputs=spec.flap_inputs(), collective=convert.radians(body.collective),
            theta_1c=convert.radians(body.theta_1c), theta_1s=convert.radians(body.theta_1s),
            twist=math.radians(spec.twist), inflow_ratio=_array(body.inflow_ratio),
            thrust_coefficient=_array(body.ct), thrust=_array(body.thrust),
        )
    except RotorEngineError as error:
        error.parameter = FLAP_PARAMETERS.get(error.parameter, error.parameter)
        raise


def _array(value):
    return None if value is None else np.asarray(value, dtype=float)


# --- POST /v1/stability/flap-floquet --------------------------------------------------------------------------------

ADVANCE_RATIO_LIMIT = f"the advance ratio must lie in [0, {MAX_ADVANCE_RATIO:g}]"


@router.post("/stability/flap-floquet", response_model=FlapFloquetResponse,
             summary="Floquet stability of flapping in forward flight")
async def stability_flap_floquet(
    body: FlapFloquetRequest, request: Request, units: UnitSystem = UNITS
) -> FlapFloquetResponse:
    """Transition matrix over one revolution, Floquet multipliers and characteristic exponents (principal and
    continued from hover) per advance ratio, and optionally the critical advance ratio (notes §3.6.4)."""
    settings = settings_of(request)
    points, sweep = convert.check_sweep(settings.max_sweep_points, advance_ratio=body.advance_ratio)
    mu = np.asarray(body.advance_ratio, dtype=float)
    screen = sweeps.screen(points, sweep, [sweeps.Check("advance_ratio", mu, mu > MAX_ADVANCE_RATIO,
                                                        ADVANCE_RATIO_LIMIT)])
    properties = FlapProperties(lock_number=body.lock_number, flap_frequency=body.flap_frequency,
                                hinge_offset=body.hinge_offset,
                                pitch_flap_coupling=math.radians(body.pitch_flap_coupling))
    estimate = _floquet_cost(screen.select(body.advance_ratio), body, screen.count)
    return await answer(request, estimate, _flap_floquet, body, properties, screen, units)


def _flap_floquet(body: FlapFloquetRequest, properties: FlapProperties, screen: sweeps.Screen, units: UnitSystem,
                  rotors: RotorCache) -> FlapFloquetResponse:
    mu = screen.select(body.advance_ratio)
    found = analysis.floquet_flap(properties, mu, body.model, find_boundary=body.find_boundary,
                                  max_advance_ratio=body.max_advance_ratio)
    result = found.result
    return convert.finish(
        FlapFloquetResponse(
            **screen.answer(), **_common(found, result), branch=result.branch,
            pitch_flap_ratio=properties.pitch_flap_ratio, hover_frequency=result.hover_frequency,
            advance_ratio=screen.values(mu),
            multipliers=screen.spread([[_multiplier(x) for x in pair] for pair in _pairs(result.multipliers)]),
            exponents=screen.spread(_exponents(result.exponents)),
            exponents_continued=screen.spread(_exponents(result.exponents_continued)),
            transition_determinant=screen.values(result.transition_determinant, name="transition_determinant"),
            stable=screen.labels(result.stable), locked=screen.labels(result.locked),
            converged=result.converged, residual=result.residual, **_floquet_boundary(found.boundary),
        ),
        units,
    )


def _floquet_cost(mu, body: FlapFloquetRequest, points: int) -> cost.Cost:
    """The one-revolution integrations: the advance ratios with the path from hover (Δμ ≤ 0.01), and with the
    boundary its scan and refinement."""
    top = float(np.max(mu, initial=0.0))
    revolutions = points + _grid_points(top, SCAN_STEP)
    work = FLOQUET_CALL + revolutions * _revolution(top)
    formula = f"{FLOQUET_CALL} + ({points} advance ratios + path from hover) x {_revolution(top):.4g}"
    if body.find_boundary:
        scan = _grid_points(body.max_advance_ratio, SCAN_STEP)
        work += FLOQUET_CALL + scan * _revolution(body.max_advance_ratio) + FLOQUET_REFINEMENT
        formula += f" + boundary scan {scan} x {_revolution(body.max_advance_ratio):.4g} + {FLOQUET_REFINEMENT}"
    return cost.Cost(work, _answer_cost(FlapFloquetResponse, points, MULTIPLIER_VALUES), "advance_ratio", formula)


def _revolution(top: float) -> float:
    """A system's revolution in a stacked integration up to the advance ratio ``top`` [work units]."""
    return FLOQUET_REVOLUTION * (1.0 + (top / 3.0) ** 2)


def _pairs(values) -> np.ndarray:
    """Per-point pairs of a Floquet result's (..., 2) array."""
    return np.asarray(values).reshape(-1, 2)


def _multiplier(value: complex) -> Multiplier:
    return Multiplier(real=value.real, imag=value.imag, modulus=abs(value))


def _exponents(values) -> list[list[Exponent]]:
    return [[Exponent(real=s.real, imag=s.imag) for s in pair] for pair in _pairs(values)]


def _floquet_boundary(boundary) -> dict:
    if boundary is None:
        return dict.fromkeys(("critical_advance_ratio", "crossing", "critical_multiplier", "boundary_refinement"))
    multiplier = boundary.multiplier
    return {
        "critical_advance_ratio": boundary.critical_advance_ratio, "crossing": boundary.crossing,
        "critical_multiplier": None if multiplier is None else _multiplier(multiplier),
        "boundary_refinement": _refinement(boundary.converged, boundary.iterations,
                                           None if boundary.residual is None else abs(boundary.residual)),
    }


# --- POST /v1/stability/pitch-flap ----------------------------------------------------------------------------------

TORSION_FREQUENCY_LIMIT = "the torsion frequency must be at least 1 per rev (a negative control stiffness otherwise)"


@router.post("/stability/pitch-flap", response_model=PitchFlapResponse, summary="Pitch–flap flutter and divergence")
async def stability_pitch_flap(
    body: PitchFlapRequest, request: Request, units: UnitSystem = UNITS
) -> PitchFlapResponse:
    """The torsion frequencies below which a rigid blade on flap and control springs diverges and flutters in hover,
    the flutter frequency (eigenvalue sweep and Routh–Hurwitz), and its modes at given torsion frequencies (notes
    §5.1–5.3)."""
    settings = settings_of(request)
    nu = body.torsion_frequency
    points, sweep = convert.check_sweep(settings.max_sweep_points, torsion_frequency=nu)
    values = np.asarray(np.nan if nu is None else nu, dtype=float)
    screen = sweeps.screen(points, sweep, [sweeps.Check("torsion_frequency", values, values < 1.0,
                                                        TORSION_FREQUENCY_LIMIT)])
    blade = PitchFlapBlade(
        lock_number=body.lock_number, flap_frequency=body.flap_frequency, chord_ratio=body.chord_ratio,
        radius_of_gyration=body.radius_of_gyration, lift_curve_slope=body.lift_curve_slope,
        aerodynamic_center_offset=body.aerodynamic_center_offset,
        center_of_gravity_offset=body.center_of_gravity_offset,
        pitch_flap_coupling=math.tan(math.radians(body.pitch_flap_coupling)),
    )
    count = 0 if nu is None else screen.count
    estimate = cost.Cost(PITCH_FLAP_SCAN + count * PITCH_FLAP_POINT,
                         _answer_cost(PitchFlapResponse, count, 4 * EIGEN_VALUES), "torsion_frequency",
                         f"{PITCH_FLAP_SCAN} + {count} torsion frequencies x {PITCH_FLAP_POINT}")
    return await answer(request, estimate, _pitch_flap, body, blade, screen, units)


def _pitch_flap(body: PitchFlapRequest, blade: PitchFlapBlade, screen: sweeps.Screen, units: UnitSystem,
                rotors: RotorCache) -> PitchFlapResponse:
    nu = None if body.torsion_frequency is None else screen.select(body.torsion_frequency)
    found = analysis.pitch_flap_stability(blade, nu, body.pitch_rate_aero)
    result = found.result
    per_point = dict.fromkeys(("torsion_frequency", "eigenvalues", "growth_rate", "stable", "divergent"))
    if nu is not None:
        per_point = {
            "torsion_frequency": screen.values(nu), "eigenvalues": screen.spread([_eigens(m) for m in result.modes]),
            "growth_rate": screen.values(result.growth_rate, name="growth_rate"),
            "stable": screen.labels(result.stable), "divergent": screen.labels(result.divergent),
        }
    return convert.finish(
        PitchFlapResponse(
            **screen.answer(), **_common(found, result), **per_point, branch=result.branch,
            pitch_rate_aero=result.pitch_rate_aero, pitch_flap_ratio=blade.pitch_flap_coupling,
            flap_pitch_inertia=blade.flap_pitch_inertia, pitch_inertia=blade.pitch_inertia,
            divergence_torsion_frequency=result.divergence_torsion_frequency,
            flutter_torsion_frequency=result.flutter_torsion_frequency, flutter_frequency=result.flutter_frequency,
            routh_hurwitz_torsion_frequency=result.routh_hurwitz_torsion_frequency,
            routh_hurwitz_frequency=result.routh_hurwitz_frequency, boundary_modes=_eigens(result.boundary_modes),
            boundary_refinement=_refinement(result.converged, result.iterations, result.residual),
        ),
        units,
    )


# --- POST /v1/stability/typical-section -----------------------------------------------------------------------------


@router.post("/stability/typical-section", response_model=TypicalSectionResponse,
             summary="Typical-section flutter and divergence")
async def stability_typical_section(
    body: TypicalSectionRequest, request: Request, units: UnitSystem = UNITS
) -> TypicalSectionResponse:
    """Flutter speed, frequency and reduced frequency and divergence speed of a two-degree-of-freedom airfoil with
    steady, quasi-steady or Theodorsen aerodynamics, and the V–g data of the sweep (notes ch. 5)."""
    section = TypicalSection(
        elastic_axis=body.elastic_axis, static_unbalance=body.static_unbalance, mass_ratio=body.mass_ratio,
        radius_of_gyration_squared=body.radius_of_gyration_squared, frequency_ratio=body.frequency_ratio,
    )
    speeds = int(np.floor(body.max_reduced_speed / body.speed_step + 1e-9))
    per_speed = SECTION_SPEED[AERODYNAMICS[body.aerodynamics].unsteady]
    estimate = cost.Cost(SECTION_SETUP + speeds * per_speed, cost.ANSWER_VALUE * speeds * VG_VALUES, "speed_step",
                         f"{SECTION_SETUP} + {speeds} reduced speeds x {per_speed}")
    return await answer(request, estimate, _typical_section, body, section, units)


def _typical_section(body: TypicalSectionRequest, section: TypicalSection, units: UnitSystem,
                     rotors: RotorCache) -> TypicalSectionResponse:
    found = analysis.typical_section_flutter(
        section, body.aerodynamics, semichord=body.semichord, pitch_frequency=body.pitch_frequency,
        max_reduced_speed=body.max_reduced_speed, speed_step=body.speed_step, speed_of_sound=body.speed_of_sound,
    )
    result = found.result
    scale = None if body.semichord is None else body.semichord * body.pitch_frequency
    return convert.finish(
        TypicalSectionResponse(
            **_common(found, result), **{name: getattr(result, name) for name in _SECTION_RESULTS},
            branch=result.branch, flutter_modes=_eigens(result.flutter_modes), vg=_vg_data(result.sweep, scale),
            boundary_refinement=_refinement(result.converged, result.iterations, result.residual),
        ),
        units,
    )


#: The typical section's answers taken as the engine gives them (null where undefined: no flutter within the sweep,
#: no divergence, no dimensional inputs).
_SECTION_RESULTS = ("aerodynamics", "reduced_flutter_speed", "flutter_frequency_ratio", "reduced_frequency",
                    "flutter_mode", "reduced_divergence_speed", "flutter_speed", "divergence_speed")


def _vg_data(sweep, scale: float | None) -> VgData:
    def column(values, j):
        return np.asarray(values)[:, j].tolist()

    modes = [VgMode(label=label, growth_rate=column(sweep.growth_rate, j),
                    frequency_ratio=column(sweep.frequency_ratio, j),
                    damping_ratio=[None if math.isnan(x) else x for x in column(sweep.damping_ratio, j)],
                    reduced_frequency=column(sweep.reduced_frequency, j), converged=column(sweep.converged, j))
             for j, label in enumerate(sweep.mode_labels)]
    speeds = sweep.reduced_speed
    return VgData(reduced_speed=speeds.tolist(), speed=None if scale is None else (speeds * scale).tolist(),
                  modes=modes)


# --- POST /v1/stability/flap-lag ------------------------------------------------------------------------------------

COLLECTIVE_LIMIT = f"the collective must lie in [0, {math.degrees(MAX_COLLECTIVE):g}] deg (hover thrust, λ > 0)"


@router.post("/stability/flap-lag", response_model=FlapLagResponse, summary="Flap–lag stability of a hingeless blade")
async def stability_flap_lag(body: FlapLagRequest, request: Request, units: UnitSystem = UNITS) -> FlapLagResponse:
    """Equilibrium, flap and lag modes and stability of a hingeless blade in hover (Ormiston & Hodges); optionally
    every critical collective per lag frequency and the unstable lag-frequency bands per collective (notes
    §6.6–6.7)."""
    settings = settings_of(request)
    points, sweep = convert.check_sweep(settings.max_sweep_points, lag_frequency=body.lag_frequency,
                                        collective=body.collective)
    degrees = np.asarray(body.collective, dtype=float)
    theta = np.radians(degrees)
    screen = sweeps.screen(points, sweep, [sweeps.Check("collective", degrees, (theta < 0) | (theta > MAX_COLLECTIVE),
                                                        COLLECTIVE_LIMIT)])
    blade = FlapLagBlade(
        lock_number=body.lock_number, solidity=body.solidity, lift_curve_slope=body.lift_curve_slope,
        profile_drag_coefficient=body.profile_drag_coefficient, flap_frequency=body.flap_frequency,
        structural_coupling=body.structural_coupling,
    )
    return await answer(request, _flap_lag_cost(body, screen), _flap_lag, body, blade, screen, units)


def _flap_lag(body: FlapLagRequest, blade: FlapLagBlade, screen: sweeps.Screen, units: UnitSystem,
              rotors: RotorCache) -> FlapLagResponse:
    nu, collective = screen.select(body.lag_frequency), screen.select(body.collective)
    found = analysis.flap_lag_hover(blade, nu, np.radians(collective), body.inflow, find_boundary=body.find_boundary,
                                    max_collective=math.radians(body.max_collective))
    result = found.result
    return convert.finish(
        FlapLagResponse(
            **screen.answer(), **_common(found, result), branch=result.branch, inflow=result.inflow,
            lag_frequency=screen.values(nu), collective=screen.values(collective),
            **screen.fields(result, {"inflow_ratio": ("inflow_ratio", 1.0), "beta_0": ("beta_0", convert.DEGREES),
                                     "zeta_0": ("zeta_0", convert.DEGREES)}),
            flap_mode=screen.spread(_eigens(result.flap_mode)), lag_mode=screen.spread(_eigens(result.lag_mode)),
            stable=screen.labels(result.stable), **_flap_lag_boundaries(result, screen, body.find_boundary),
        ),
        units,
    )


def _flap_lag_cost(body: FlapLagRequest, screen: sweeps.Screen) -> cost.Cost:
    """Per point its modes; with the boundaries, per lag frequency the collective scan (eigenvalues and
    Routh–Hurwitz) and per collective the lag-frequency scan."""
    points = screen.count
    work, formula = points * FLAP_LAG_POINT, f"{points} operating points x {FLAP_LAG_POINT}"
    if body.find_boundary:
        low, high = analysis.LAG_FREQUENCY_RANGE
        collective_scan = math.ceil(math.radians(body.max_collective) / COLLECTIVE_STEP) * FLAP_LAG_COLLECTIVE_STEP
        lag_scan = _grid_points(high - low, LAG_FREQUENCY_STEP) * FLAP_LAG_FREQUENCY_STEP
        lags, collectives = (int(np.size(screen.select(v))) for v in (body.lag_frequency, body.collective))
        work += lags * collective_scan + collectives * lag_scan
        formula += f" + {lags} lag frequencies x {collective_scan} + {collectives} collectives x {lag_scan}"
    return cost.Cost(work, _answer_cost(FlapLagResponse, points, 2 * EIGEN_VALUES), "lag_frequency", formula)


def _flap_lag_boundaries(result, screen: sweeps.Screen, find_boundary: bool) -> dict:
    """Each point's boundaries: its lag frequency's critical collectives [deg] and unstable collective bands, its
    collective's unstable lag-frequency bands."""
    names = ("critical_collective", "routh_hurwitz_collective", "unstable_collective_bands",
             "unstable_lag_frequency_bands", "boundary_refinement")
    if not find_boundary:
        return dict.fromkeys(names)
    by_lag = _per_point(result.collective_boundaries, screen.count)
    by_collective = _per_point(result.lag_frequency_boundaries, screen.count)
    records = (*result.collective_boundaries, *result.lag_frequency_boundaries)
    return {
        "critical_collective": screen.spread([_degrees(b.critical_collective) for b in by_lag]),
        "routh_hurwitz_collective": screen.spread([_degrees(b.routh_hurwitz_collective) for b in by_lag]),
        "unstable_collective_bands": screen.spread([[_degrees(band) for band in b.unstable_bands] for b in by_lag]),
        "unstable_lag_frequency_bands": screen.spread([[list(band) for band in b.unstable_bands]
                                                       for b in by_collective]),
        "boundary_refinement": _refinement(all(b.converged for b in records),
                                           max((b.iterations for b in records), default=0),
                                           max((b.residual for b in records), default=0.0)),
    }


def _per_point(boundaries: tuple, count: int) -> tuple:
    """Boundaries computed per value of an operating variable, one per valid point (a number serves every point)."""
    return boundaries * count if len(boundaries) == 1 and count > 1 else boundaries


def _degrees(angles) -> list[float]:
    return [math.degrees(x) for x in angles]


def _answer_cost(response: type, points: int, nested: int = 0) -> float:
    """Building an answer with ``points`` per-point values in each field and ``nested`` more per point."""
    return cost.ANSWER_VALUE * (cost.answer_values(response, points) + points * nested)


def _grid_points(span: float, step: float) -> int:
    return math.ceil(span / step) + 1
