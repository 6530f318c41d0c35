#!/usr/bin/env python3
"""Forward-flight benchmarks: engine time beside whole-request time, and Glauert's inflow against a baseline.

    python3 benchmarks/forward_performance.py

1. A 10,000-speed power curve (POST /v1/forward/power) in one request, in-process (ASGI): the engine's
   ``power_required`` on the same speeds, and the whole request (parse, validate, engine, serialise).
2. A performance request with ceilings (POST /v1/forward/performance): the engine's ``performance`` and the whole
   request.
3. Glauert's momentum inflow in a sweep of 10,000 points, per point, against the shortest correct vectorised numpy
   Newton iteration of the same equation (same start, same tolerance), and how closely the two agree.

Every time is the best of several rounds, the compared runs alternating within each round (this shared machine's
speed drifts from second to second). The standard atmosphere is memoised, so the ceilings' altitudes cost their
ambiance evaluation only on the first run.
"""

from __future__ import annotations

import asyncio
import json
import math
import sys
import time
from pathlib import Path

import httpx
import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

SPEEDS = 10_000
#: The reference helicopter of docs/physics/forward-performance.md (σ = 0.08, C_d0 = 0.01), in the ISA.
HELICOPTER = {
    "weight": 33_320.0,
    "main_rotor": {"radius": 5.5, "blade_count": 4, "chord": 0.08 * math.pi * 5.5 / 4, "tip_speed": 210.0,
                   "airfoil": {"drag_coefficients": [0.01, 0.0, 0.0]}},
    "flat_plate_area": 1.1,
    "tail_rotor_power_fraction": 0.07,
    "transmission_efficiency": 0.97,
    "available_power": 700_000.0,
}


def best_times(*functions, rounds: int) -> list[float]:
    """The shortest of ``rounds`` runs of each function [s], the functions alternating within each round (so the
    machine's drift affects them alike)."""
    times = [[] for _ in functions]
    for _ in range(rounds):
        for function, runs in zip(functions, times, strict=True):
            start = time.perf_counter()
            function()
            runs.append(time.perf_counter() - start)
    return [min(runs) for runs in times]


class InProcess:
    """Whole requests to an in-process app (ASGI transport), on one event loop; the app's sweep limit admits the
    benchmark's sweeps (raised through the settings; the default stays)."""

    def __init__(self) -> None:
        from service.config import Settings
        from service.main import create_app

        app = create_app(Settings(log_level="WARNING", max_sweep_points=SPEEDS))
        self.loop = asyncio.new_event_loop()
        self.client = httpx.AsyncClient(transport=httpx.ASGITransport(app=app), base_url="http://bench")

    def poster(self, path: str, body: dict):
        """A function sending ``body`` to ``path`` once (and checking the answer is 200)."""
        payload = json.dumps(body).encode()

        def post() -> None:
            response = self.loop.run_until_complete(
                self.client.post(path, content=payload, headers={"content-type": "application/json"}))
            assert response.status_code == 200, response.text

        return post

    def close(self) -> None:
        self.loop.run_until_complete(self.client.aclose())
        self.loop.close()


def engine_helicopter():
    from service.rotor_cache import RotorCache
    from service.routers.forward import engine_helicopter as build
    from service.schemas.forward import HelicopterSpec

    return build(HelicopterSpec.model_validate(HELICOPTER), None, RotorCache(0, 0))[0]


def power_curve(service: InProcess) -> list[tuple[str, str]]:
    from rotor_engine.forward.performance import power_required

    helicopter = engine_helicopter()
    speeds = np.linspace(0.0, 90.0, SPEEDS)
    engine, request = best_times(
        lambda: power_required(helicopter, speeds, 1.225, speed_of_sound=340.294),
        service.poster("/v1/forward/power", {"helicopter": HELICOPTER, "speed": speeds.tolist()}),
        rounds=10,
    )
    return [("10,000-speed power curve: engine only", f"{engine * 1e3:.2f} ms"),
            ("10,000-speed power curve: whole request in-process", f"{request * 1e3:.1f} ms"),
            ("power-curve request ÷ engine-only time", f"{request / engine:.0f}")]


def ceilings(service: InProcess) -> list[tuple[str, str]]:
    from rotor_engine.forward.performance import performance

    helicopter = engine_helicopter()
    engine, request = best_times(
        lambda: performance(helicopter, 1000.0),
        service.poster("/v1/forward/performance", {"helicopter": HELICOPTER, "atmosphere": {"altitude": 1000}}),
        rounds=9,
    )
    return [("performance with ceilings: engine only", f"{engine * 1e3:.0f} ms"),
            ("performance with ceilings: whole request in-process", f"{request * 1e3:.0f} ms"),
            ("performance request − engine-only time", f"{(request - engine) * 1e3:.1f} ms")]


def minimal_glauert(ct, mu, lam_c, tolerance=1e-13, max_iterations=50):
    """Baseline: ideal inflow λ′ of λ′ = λ_c + C_T/(2√(μ² + λ′²)) by plain vectorised Newton, from
    max(λ_h, λ_c + λ_h); for the unique-root region only (no root bracketing, no checks)."""
    lam_h = np.sqrt(ct / 2.0)
    lam = np.maximum(lam_h, lam_c + lam_h)
    for _ in range(max_iterations):
        s = np.sqrt(mu * mu + lam * lam)
        step = (lam - lam_c - ct / (2.0 * s)) / (1.0 + ct * lam / (2.0 * s**3))
        lam = lam - step
        if np.max(np.abs(step)) < tolerance:
            break
    return lam


def glauert_sweep() -> list[tuple[str, str]]:
    from rotor_engine.inflow.glauert import glauert_inflow

    points = 10_000
    rng = np.random.default_rng(13)
    ct = rng.uniform(0.002, 0.015, points)
    mu = rng.uniform(0.06, 0.5, points)  # above the uniqueness bound 0.43869√C_T everywhere
    alpha = np.radians(rng.uniform(-10.0, 10.0, points))
    lam_c = mu * np.tan(alpha)
    ours, baseline = best_times(lambda: glauert_inflow(ct, mu, alpha), lambda: minimal_glauert(ct, mu, lam_c),
                                rounds=20)
    agreement = float(np.max(np.abs(glauert_inflow(ct, mu, alpha).inflow_ratio - minimal_glauert(ct, mu, lam_c))))
    return [("Glauert inflow, 10,000-point sweep: per point", f"{ours / points * 1e9:.0f} ns"),
            ("minimal numpy Newton, same sweep: per point", f"{baseline / points * 1e9:.0f} ns"),
            ("Glauert inflow ÷ minimal numpy Newton", f"{ours / baseline:.2f}"),
            ("λ agreement with the minimal Newton (max absolute difference)", f"{agreement:.1e}")]


def rows() -> list[tuple[str, str]]:
    """Every row of this benchmark (for benchmarks/run.py's table)."""
    service = InProcess()
    try:
        return power_curve(service) + ceilings(service) + glauert_sweep()
    finally:
        service.close()


def main() -> None:
    table = rows()
    width = max(len(name) for name, _ in table)
    for name, value in table:
        print(f"{name:<{width}}  {value}")


if __name__ == "__main__":
    main()
