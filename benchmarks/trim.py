#!/usr/bin/env python3
"""Benchmark of propulsive trim (rotor_engine.forward.trim) and of POST /v1/trim.

    .venv/bin/python benchmarks/trim.py [--rounds 3]

Case: the physics page's reference aircraft (docs/physics/trim.md: W = 33,320 N, R = 5.5 m, ΩR = 210 m/s,
σ = 0.08, θ_tw = −8°, γ = 8, κ = 1.15, f = 1.1 m², h̄ = 0.25, no tail rotor), level flight at ρ = 1.225693 kg/m³.
Printed: the engine's time per trimmed point for a 100-speed closed trim sweep (0 to 90 m/s) and a 20-speed
numerical trim sweep (0 to 80 m/s, 72 azimuths × 24 stations, periodic flapping with 12 harmonics, reversed
flow), with the residual evaluations per point; a single closed trim; and the in-process service time of the same
closed sweep through POST /v1/trim ÷ the engine's (alternating rounds). Each figure is the best of --rounds
runs.
"""

from __future__ import annotations

import argparse
import asyncio
import math
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

RHO, WEIGHT, RADIUS, TIP_SPEED, SOLIDITY, TWIST, LOCK = 1.225693, 33320.0, 5.5, 210.0, 0.08, -8.0, 8.0
KAPPA, FLAT_PLATE, HUB_HEIGHT = 1.15, 1.1, 0.25
CLOSED_SPEEDS = np.linspace(0.0, 90.0, 100)
NUMERICAL_SPEEDS = np.linspace(0.0, 80.0, 20)


def best_time(function, rounds: int) -> tuple[float, object]:
    """The least wall time of ``rounds`` calls [s], and the last call's result."""
    times, result = [], None
    for _ in range(rounds):
        began = time.perf_counter()
        result = function()
        times.append(time.perf_counter() - began)
    return min(times), result


def request_body(speeds) -> dict:
    chord = SOLIDITY * math.pi * RADIUS / 4
    rotor = {"radius": RADIUS, "blade_count": 4, "chord": chord, "twist": TWIST, "tip_speed": TIP_SPEED,
             "airfoil": {"drag_coefficients": [0.01, 0.0, 0.0]}, "lock_number": LOCK}
    helicopter = {"weight": WEIGHT, "main_rotor": rotor, "flat_plate_area": FLAT_PLATE, "induced_power_factor": KAPPA,
                  "hub_height": HUB_HEIGHT * RADIUS}
    return {"helicopter": helicopter, "atmosphere": {"density": RHO}, "speed": list(speeds)}


async def closed_and_service_times(sweep, rounds: int) -> tuple[float, float, object]:
    """Best engine time of the 100-speed closed sweep and best in-process POST /v1/trim time of the same sweep,
    measured in alternating rounds (a shared machine's drift affects both alike), and the engine's sweep."""
    import httpx

    from service.config import Settings
    from service.main import create_app

    app = create_app(Settings(log_level="WARNING"))
    body = request_body(CLOSED_SPEEDS)
    engine_times, service_times, found = [], [], None
    async with httpx.AsyncClient(transport=httpx.ASGITransport(app=app), base_url="http://bench") as client:
        for _ in range(rounds):
            seconds, found = best_time(sweep, 1)
            engine_times.append(seconds)
            began = time.perf_counter()
            response = await client.post("/v1/trim", json=body)
            service_times.append(time.perf_counter() - began)
            assert response.status_code == 200 and all(response.json()["valid"]), response.text
    return min(engine_times), min(service_times), found


def rows(rounds: int = 3) -> list[tuple[str, str]]:
    """Every row of this benchmark (for benchmarks/run.py's table)."""
    from rotor_engine.forward.closed_form import BladeProperties
    from rotor_engine.forward.trim import TrimHelicopter, trim, trim_sweep

    blade = BladeProperties(solidity=SOLIDITY, twist=np.radians(TWIST), lock_number=LOCK)
    helicopter = TrimHelicopter(blade=blade, weight=WEIGHT, radius=RADIUS, tip_speed=TIP_SPEED,
                                flat_plate_area=FLAT_PLATE, induced_power_factor=KAPPA, hub_height=HUB_HEIGHT)
    closed, service, closed_sweep = asyncio.run(closed_and_service_times(
        lambda: trim_sweep(helicopter, CLOSED_SPEEDS, RHO), rounds))
    numerical, numerical_sweep = best_time(lambda: trim_sweep(helicopter, NUMERICAL_SPEEDS, RHO,
                                                              rotor_model="numerical"), rounds)
    single, _ = best_time(lambda: trim(helicopter, 40.0, RHO), 10 * rounds)
    table = []
    for name, seconds, found in (("closed, 100-speed sweep", closed, closed_sweep),
                                 ("numerical, 20-speed sweep", numerical, numerical_sweep)):
        if found.failures:
            raise RuntimeError(f"trim {name}: {found.failures}")
        evaluations = np.mean([p.iterations for p in found.points])
        table.append((f"trim {name}: engine per trimmed point",
                      f"{seconds / len(found.points) * 1e3:.2f} ms ({evaluations:.1f} residual evaluations "
                      "per point)"))
    table += [("trim, single closed point (40 m/s)", f"{single * 1e3:.2f} ms"),
              ("trim, POST /v1/trim of the closed sweep ÷ the engine's",
               f"{service / closed:.2f} ({service:.2f} s)")]
    return table


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=3)
    args = parser.parse_args()
    table = rows(args.rounds)
    width = max(len(name) for name, _ in table)
    for name, value in table:
        print(f"{name:<{width}}  {value}")


if __name__ == "__main__":
    main()
