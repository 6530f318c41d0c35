#!/usr/bin/env python3
"""Blade-dynamics benchmarks: engine time per point beside a minimal baseline, the whole request, and the cost model.

    python3 benchmarks/dynamics.py

1. A 200-point Floquet sweep of flapping in forward flight (γ = 8, ν_β = 1, μ from 0 to 2, the closed-form model):
   the engine's ``floquet_flap`` per point, with the continued exponents (as the API answers) and without, against
   a plain loop of ``scipy.integrate.solve_ivp`` (DOP853, the engine's tolerances), one μ at a time, and how
   closely their multipliers agree; the whole request in-process.
2. A flap–lag boundary map (the reference's blade, R = 0.2, 20 lag frequencies from 1 to 6 per rev, collective
   scanned to 0.6 rad): the engine's ``critical_collectives`` per lag frequency (eigenvalue scan, brentq and the
   Routh–Hurwitz second route) against a minimal scan (the same matrices, eigenvalues on the same grid, brentq on
   each sign change, no second route), the agreement of their onsets, and the whole request.
3. The cost model of service/routers/dynamics.py: for each endpoint's example request, the estimate (in seconds on
   the CI machine kind, service.cost.UNIT_SECONDS) over the measured time of the whole request in-process.

Every time is the best of several runs (this shared machine's speed drifts from second to second).
"""

from __future__ import annotations

import asyncio
import json
import sys
import time
from pathlib import Path

import httpx
import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

GAMMA, POINTS = 8.0, 200
LAG_FREQUENCIES = np.linspace(1.0, 6.0, 20)
#: The reference's hingeless blade (docs/physics/aeroelastic-stability.md §4).
HINGELESS = {"lock_number": 5.0, "solidity": 0.05, "lift_curve_slope": 2 * np.pi, "profile_drag_coefficient": 0.01,
             "flap_frequency": 1.15, "structural_coupling": 0.2}


def best_time(function, repeats: int) -> float:
    """The shortest of ``repeats`` runs of ``function()`` [s]."""
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return min(times)


def request_time(path: str, body: dict, repeats: int) -> float:
    """The shortest whole in-process request [s] (heavy requests run in the service's worker processes)."""
    from service.config import Settings
    from service.main import create_app

    app = create_app(Settings(log_level="WARNING"))
    payload = json.dumps(body).encode()

    async def run() -> float:
        async with httpx.AsyncClient(transport=httpx.ASGITransport(app=app), base_url="http://bench") as client:
            times = []
            for _ in range(repeats + 1):  # the first request may start the worker pool
                start = time.perf_counter()
                response = await client.post(path, content=payload, headers={"content-type": "application/json"})
                times.append(time.perf_counter() - start)
                assert response.status_code == 200, response.text
            return min(times[1:])

    return asyncio.run(run())


def minimal_floquet(gamma: float, advance_ratios) -> np.ndarray:
    """Baseline: the multipliers of β″ + c(ψ)β′ + k(ψ)β = 0 with the closed-form coefficients at e = 0, ν_β = 1
    (c = γ(1/8 + μ sin ψ/6), k = 1 + γμ cos ψ(1/6 + μ sin ψ/4)), one solve_ivp per μ."""
    from scipy.integrate import solve_ivp

    out = []
    for mu in advance_ratios:
        def rhs(psi, y, mu=mu):
            c = gamma * (0.125 + mu * np.sin(psi) / 6.0)
            k = 1.0 + gamma * mu * np.cos(psi) * (1.0 / 6.0 + mu * np.sin(psi) / 4.0)
            return [y[2], y[3], -k * y[0] - c * y[2], -k * y[1] - c * y[3]]

        end = solve_ivp(rhs, (0.0, 2 * np.pi), [1.0, 0.0, 0.0, 1.0], method="DOP853", rtol=1e-12, atol=1e-14).y[:, -1]
        out.append(np.sort(np.abs(np.linalg.eigvals(end.reshape(2, 2)))))
    return np.array(out)


def floquet_sweep() -> list[tuple[str, str]]:
    from rotor_engine.dynamics.flap import FlapProperties
    from rotor_engine.dynamics.floquet import floquet_flap

    properties = FlapProperties(lock_number=GAMMA, flap_frequency=1.0)
    mu = np.linspace(0.0, 2.0, POINTS)
    continued = best_time(lambda: floquet_flap(properties, mu, "closed_form"), 3)
    principal = best_time(lambda: floquet_flap(properties, mu, "closed_form", continue_branch=False), 3)
    baseline = best_time(lambda: minimal_floquet(GAMMA, mu), 2)
    ours = np.sort(floquet_flap(properties, mu, "closed_form").multiplier_modulus, axis=-1)
    agreement = float(np.max(np.abs(ours - minimal_floquet(GAMMA, mu)) / ours[:, 1:]))
    request = request_time("/v1/stability/flap-floquet",
                           {"lock_number": GAMMA, "advance_ratio": mu.tolist(), "model": "closed_form"}, 3)
    per_point = f"{continued / POINTS * 1e3:.2f} ms"
    return [("Floquet, 200-point μ sweep: engine per point (continued exponents)", per_point),
            ("Floquet, same sweep: engine per point (principal exponents only)", f"{principal / POINTS * 1e3:.2f} ms"),
            ("minimal solve_ivp loop, same sweep: per point", f"{baseline / POINTS * 1e3:.2f} ms"),
            ("Floquet engine (continued) ÷ minimal solve_ivp loop", f"{continued / baseline:.2f}"),
            ("|Λ| agreement with the loop (max difference ÷ largest |Λ|)", f"{agreement:.1e}"),
            ("Floquet 200-point sweep: whole request in-process", f"{request * 1e3:.0f} ms")]


def minimal_boundaries(blade, lag_frequencies, max_collective: float = 0.6, step: float = 0.0005) -> list[list[float]]:
    """Baseline: every collective where max Re s turns positive, from the eigenvalues on a grid and brentq."""
    from scipy.optimize import brentq

    from rotor_engine.dynamics.flap_lag import flap_lag_matrices

    def growth(nu, theta):
        m = flap_lag_matrices(blade, nu, theta)
        n = np.shape(theta) + (2, 2)
        state = np.block([[np.zeros(n), np.broadcast_to(np.eye(2), n)], [-m.stiffness, -m.damping]])
        return np.max(np.linalg.eigvals(state).real, axis=-1)

    grid = np.linspace(max_collective / round(max_collective / step), max_collective, round(max_collective / step))
    onsets = []
    for nu in lag_frequencies:
        values = growth(nu, grid)
        rising = np.flatnonzero((values[:-1] <= 0) & (values[1:] > 0))
        onsets.append([brentq(lambda t, nu=nu: float(growth(nu, t)), grid[i], grid[i + 1], xtol=1e-10)
                       for i in rising])
    return onsets


def flap_lag_map() -> list[tuple[str, str]]:
    from rotor_engine.dynamics.flap_lag import FlapLagBlade, critical_collectives

    blade = FlapLagBlade(**HINGELESS)
    count = LAG_FREQUENCIES.size
    ours = best_time(lambda: [critical_collectives(blade, nu) for nu in LAG_FREQUENCIES], 3)
    baseline = best_time(lambda: minimal_boundaries(blade, LAG_FREQUENCIES), 3)
    engine_onsets = [list(critical_collectives(blade, nu).critical_collective) for nu in LAG_FREQUENCIES]
    plain_onsets = minimal_boundaries(blade, LAG_FREQUENCIES)
    same = all(len(a) == len(b) for a, b in zip(engine_onsets, plain_onsets, strict=True))
    agreement = max((abs(x - y) for a, b in zip(engine_onsets, plain_onsets, strict=True)
                     for x, y in zip(a, b, strict=True)), default=0.0)
    body = {**HINGELESS, "lag_frequency": LAG_FREQUENCIES.tolist(), "collective": 10.0, "find_boundary": True}
    request = request_time("/v1/stability/flap-lag", body, 3)
    return [("flap-lag boundary map, 20 lag frequencies: engine per lag frequency", f"{ours / count * 1e3:.1f} ms"),
            ("minimal eigenvalue scan + brentq, same map: per lag frequency", f"{baseline / count * 1e3:.1f} ms"),
            ("flap-lag engine (with Routh–Hurwitz) ÷ minimal scan", f"{ours / baseline:.2f}"),
            ("onsets: same count / max difference [rad]", f"{same} / {agreement:.1e}"),
            ("flap-lag map with lag bands: whole request in-process", f"{request * 1e3:.0f} ms")]


def cost_model() -> list[tuple[str, str]]:
    """Estimate ÷ measured whole-request time for each dynamics example of the OpenAPI document."""
    from service import cost
    from service.examples import EXAMPLES

    rows = []
    for _, path, body in EXAMPLES:
        if not path.startswith(("/v1/dynamics", "/v1/stability")):
            continue
        measured = request_time(path, body, 3)
        estimate = _estimate(path, body) * cost.UNIT_SECONDS
        rows.append((f"cost estimate ÷ measured, {path}", f"{estimate / measured:.2f} ({measured * 1e3:.0f} ms)"))
    return rows


def _estimate(path: str, body: dict) -> float:
    """The router's estimate [work units], read from the 422 of an app whose limit refuses everything."""
    from service.config import Settings
    from service.main import create_app

    app = create_app(Settings(log_level="WARNING", max_work=1))

    async def run() -> float:
        async with httpx.AsyncClient(transport=httpx.ASGITransport(app=app), base_url="http://bench") as client:
            detail = (await client.post(path, json=body)).json()["detail"]
            return float(detail.split(" = ")[-1].split(" units")[0])

    return asyncio.run(run())


def rows() -> list[tuple[str, str]]:
    """Every row of this benchmark (for benchmarks/run.py's table)."""
    return floquet_sweep() + flap_lag_map() + cost_model()


def main() -> None:
    table = rows()
    width = max(len(name) for name, _ in table)
    for name, value in table:
        print(f"{name:<{width}}  {value}")


if __name__ == "__main__":
    main()
