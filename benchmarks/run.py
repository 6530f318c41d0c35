#!/usr/bin/env python3
"""Benchmarks: every number is printed as a ratio to a baseline measured in the same run.

    python3 tasks.py bench [--rounds N] [--duration SECONDS] [--connections N] [--peer] [--load [--load-seconds S]]

1. Service throughput: single-point blade-element requests/s ÷ a bare FastAPI endpoint that does no physics,
   with the same request body and a response of the same shape and size (goal ≥ 0.8; benchmarks/bare_app.py).
   Both servers run with the README's server settings on 127.0.0.1, one worker, pinned to core 0 while the
   load generator (a minimal keep-alive asyncio client, --connections connections) runs on core 1; the two
   are loaded in alternating rounds of --duration seconds (default 15 rounds of 1.5 s: this shared machine's
   speed drifts from one second to the next, so each ratio compares two adjacent rounds) and the ratio is the
   median of the rounds'.
2. A 10,000-collective sweep in one request: wall time ÷ engine-only time for the same sweep.
3. BEMT, 1,000 collectives × 50 stations in one call: time per operating point, ÷ a plain per-point
   Python loop over the same engine, ÷ a minimal hand-written numpy BEMT of the same case, and the
   single-point time.
4. Forward flight (benchmarks/forward_performance.py): the 10,000-speed power curve, the ceilings and the Glauert
   sweep against a minimal numpy Newton.
5. The forward-flight numerical BET (benchmarks/forward_bet.py): 72 × 24 grid, H = 12, a 1,000-point sweep per
   point ÷ a minimal hand-written numpy version of the same model (goal ≤ 1.2), the single converged point (goal
   < 1 ms) and the sweep per point (goal < 150 µs).
6. Trim (benchmarks/trim.py): a 100-speed closed and a 20-speed numerical trim sweep, engine time per trimmed
   point, and POST /v1/trim ÷ the engine.
7. Blade dynamics (benchmarks/dynamics.py): a 200-point Floquet μ sweep and a 20-lag-frequency flap–lag boundary
   map, engine time per point beside minimal baselines, and the dynamics cost model's estimates ÷ measured.
8. Optional (--peer): the same BEMT case in the fastest installable peer BEM code from PyPI (dynbem, in a
   throwaway venv under /tmp), time per operating point ours ÷ peer and the C_T agreement
   (benchmarks/peer_bem.py).
9. Optional (--load): the load test of benchmarks/load_test.py, for --load-seconds seconds: a mix of
   single-point requests on 64 connections, latency percentiles, errors, dropped, and SIGTERM under load.
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import socket
import statistics
import subprocess
import sys
import time
from pathlib import Path

import httpx
import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

ROTOR = {"radius": 8.0, "blade_count": 4, "chord": 0.6283, "twist": -8.0, "tip_speed": 200.0}
SERVICE_BODY = {"rotor": ROTOR, "collective": 6.0}


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


#: With two or more cores, servers run on core 0 and the load generator on core 1, so neither steals the
#: other's core (on this 2-core machine, unpinned rounds scattered by +-0.15 in the ratio).
PINNED = hasattr(os, "sched_setaffinity") and len(os.sched_getaffinity(0)) >= 2
SERVER_CPUS, CLIENT_CPUS = ({min(os.sched_getaffinity(0))}, set(sorted(os.sched_getaffinity(0))[1:])) if PINNED \
    else (None, None)


def start(command: list[str], port: int, env: dict[str, str] | None = None) -> subprocess.Popen:
    pin = (lambda: os.sched_setaffinity(0, SERVER_CPUS)) if PINNED else None
    process = subprocess.Popen(command, cwd=ROOT, env={**os.environ, **(env or {})}, preexec_fn=pin,
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline:
        try:
            httpx.get(f"http://127.0.0.1:{port}/openapi.json", timeout=1)
            return process
        except httpx.TransportError:
            time.sleep(0.1)
    process.kill()
    raise RuntimeError(f"{command} did not start")


async def load(url: str, body: dict, duration: float, connections: int) -> dict[str, float]:
    """Closed-loop load for ``duration`` seconds: ``connections`` keep-alive HTTP/1.1 connections, each sending
    back-to-back POSTs. A minimal asyncio client, so the load generator costs far less than the server."""
    parsed = httpx.URL(url)
    payload = json.dumps(body).encode()
    request = (f"POST {parsed.raw_path.decode()} HTTP/1.1\r\nHost: {parsed.host}\r\n"
               f"Content-Type: application/json\r\nContent-Length: {len(payload)}\r\n\r\n").encode() + payload
    latencies: list[float] = []
    errors = 0
    stop = time.perf_counter() + duration

    async def worker() -> None:
        nonlocal errors
        reader, writer = await asyncio.open_connection(parsed.host, parsed.port)
        try:
            while time.perf_counter() < stop:
                began = time.perf_counter()
                writer.write(request)
                head = await reader.readuntil(b"\r\n\r\n")
                length = int(next(line.split(b":")[1] for line in head.split(b"\r\n")
                                  if line.lower().startswith(b"content-length")))
                await reader.readexactly(length)
                if not head.startswith(b"HTTP/1.1 200"):
                    errors += 1
                latencies.append(time.perf_counter() - began)
        except (OSError, asyncio.IncompleteReadError):
            errors += 1
        finally:
            writer.close()

    began = time.perf_counter()
    await asyncio.gather(*(worker() for _ in range(connections)))
    elapsed = time.perf_counter() - began
    latencies.sort()
    return {"rps": len(latencies) / elapsed, "p50_ms": 1e3 * statistics.median(latencies),
            "p99_ms": 1e3 * latencies[int(0.99 * (len(latencies) - 1))], "errors": errors, "requests": len(latencies)}


def service_vs_bare(duration: float, connections: int, rounds: int = 3) -> list[tuple[str, str]]:
    """Requests/s of the two servers, measured in alternating rounds of ``duration`` seconds each (the machine's
    speed drifts by several per cent between runs); the ratio is the median of the rounds' ratios."""
    port_service, port_bare = free_port(), free_port()
    service = start([sys.executable, "-m", "service"], port_service,
                    {"ROTOR_PORT": str(port_service), "ROTOR_LOG_LEVEL": "WARNING"})
    bare = start([sys.executable, "-m", "uvicorn", "benchmarks.bare_app:app", "--port", str(port_bare),
                  "--log-level", "warning", "--no-access-log"], port_bare)
    targets = {"bare": f"http://127.0.0.1:{port_bare}/echo",
               "service": f"http://127.0.0.1:{port_service}/v1/axial/blade-element"}
    results: dict[str, list[dict[str, float]]] = {"bare": [], "service": []}
    everywhere = os.sched_getaffinity(0) if PINNED else None
    try:
        if PINNED:
            os.sched_setaffinity(0, CLIENT_CPUS)
        for url in targets.values():
            asyncio.run(load(url, SERVICE_BODY, 1.0, connections))  # warm-up
        for _ in range(rounds):
            for name, url in targets.items():
                results[name].append(asyncio.run(load(url, SERVICE_BODY, duration, connections)))
    finally:
        if PINNED:
            os.sched_setaffinity(0, everywhere)
        for process in (service, bare):
            process.terminate()
            process.wait(20)
    rows = [("servers on core(s), load generator on core(s)",
             f"{sorted(SERVER_CPUS)}, {sorted(CLIENT_CPUS)}" if PINNED else "not pinned (fewer than 2 cores)")]
    for name, label in (("bare", "bare FastAPI endpoint"), ("service", "service blade-element")):
        best = max(results[name], key=lambda r: r["rps"])
        rows.append((f"{label}: req/s (best of {rounds} rounds), p50, p99, errors",
                     f"{best['rps']:.0f}, {best['p50_ms']:.2f} ms, {best['p99_ms']:.2f} ms, "
                     f"{sum(r['errors'] for r in results[name])}"))
    ratios = [ours["rps"] / base["rps"] for ours, base in zip(results["service"], results["bare"], strict=True)]
    rows.append(("service ÷ bare requests/s, median of the rounds (goal >= 0.8)",
                 f"{statistics.median(ratios):.2f} (rounds: {', '.join(f'{r:.2f}' for r in ratios)})"))
    return rows


def sweep_vs_engine() -> list[tuple[str, str]]:
    from rotor_engine.axial.blade_element import uniform_inflow_bet
    from service import convert
    from service.config import Settings
    from service.main import create_app
    from service.schemas.common import RotorSpec

    collectives = np.linspace(1.0, 14.0, 10_000)
    rotor = convert.rotor(RotorSpec.model_validate(ROTOR))
    omega = 200.0 / 8.0
    engine = min(_timed(lambda: uniform_inflow_bet(rotor, omega, 1.225, collective=np.radians(collectives)))
                 for _ in range(20))
    app = create_app(Settings(log_level="WARNING"))
    body = json.dumps({"rotor": ROTOR, "collective": collectives.tolist()}).encode()

    async def one() -> float:
        transport = httpx.ASGITransport(app=app)
        async with httpx.AsyncClient(transport=transport, base_url="http://bench") as client:
            start_time = time.perf_counter()
            response = await client.post("/v1/axial/blade-element", content=body,
                                         headers={"content-type": "application/json"})
            assert response.status_code == 200
            return time.perf_counter() - start_time

    request = min(asyncio.run(one()) for _ in range(5))
    return [("10,000-collective sweep: engine only", f"{engine * 1e3:.2f} ms"),
            ("10,000-collective sweep: whole request in-process (parse, validate, serialise)",
             f"{request * 1e3:.2f} ms"),
            ("sweep request ÷ engine-only time", f"{request / engine:.1f}")]


def bemt_batched() -> list[tuple[str, str]]:
    from benchmarks.minimal_bemt import minimal_bemt
    from rotor_engine.airfoils.models import LinearAirfoil
    from rotor_engine.axial.bemt import bemt
    from rotor_engine.rotor import Rotor, linear_twist, tapered_chord

    radius, blades, chord, twist, omega, rho = 8.0, 4, 0.6283, np.radians(-8.0), 25.0, 1.225
    drag = (0.0081, -0.0216, 0.4)
    rotor = Rotor(radius, blades, tapered_chord(chord), linear_twist(twist), 0.0, LinearAirfoil(5.73, drag))
    collectives = np.radians(np.linspace(2.0, 12.0, 1000))
    batched = min(_timed(lambda: bemt(rotor, omega, rho, collective=collectives)) for _ in range(10))
    loop = min(_timed(lambda: [bemt(rotor, omega, rho, collective=c) for c in collectives[:100]]) for _ in range(3))
    loop *= len(collectives) / 100
    single = min(_timed(lambda: bemt(rotor, omega, rho, collective=collectives[500])) for _ in range(200))
    minimal = min(_timed(lambda: minimal_bemt(radius, blades, chord, twist, collectives, omega, rho, 5.73, drag))
                  for _ in range(10))
    ours_ct = bemt(rotor, omega, rho, collective=collectives).thrust_coefficient
    ref_ct = minimal_bemt(radius, blades, chord, twist, collectives, omega, rho, 5.73, drag)[0]
    agreement = float(np.max(np.abs(ours_ct / ref_ct - 1)))
    per_point = batched / len(collectives)
    return [("BEMT 1000 x 50 in one call: per operating point", f"{per_point * 1e6:.1f} us"),
            ("BEMT per-point Python loop ÷ batched call", f"{loop / batched:.0f}"),
            ("BEMT batched ÷ minimal hand-written numpy BEMT (goal <= 1.2)", f"{batched / minimal:.2f}"),
            ("minimal numpy BEMT: per operating point", f"{minimal / len(collectives) * 1e6:.1f} us"),
            ("BEMT single point", f"{single * 1e6:.0f} us"),
            ("C_T agreement with the minimal BEMT (max relative difference)", f"{agreement:.1e}")]


def _timed(function) -> float:
    start_time = time.perf_counter()
    function()
    return time.perf_counter() - start_time


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--duration", type=float, default=1.5, help="seconds of load per server and round")
    parser.add_argument("--connections", type=int, default=16, help="concurrent connections")
    parser.add_argument("--rounds", type=int, default=15, help="alternating rounds per server")
    parser.add_argument("--peer", action="store_true", help="add the peer BEM comparison (installs dynbem "
                                                             "into a throwaway venv under /tmp)")
    parser.add_argument("--load", action="store_true", help="add the mixed-endpoint load test (64 connections, "
                                                             "--load-seconds seconds, then SIGTERM under load)")
    parser.add_argument("--load-seconds", type=float, default=10.0, help="seconds of the load test")
    args = parser.parse_args()
    rows = [("machine", f"{os.cpu_count()} cores, Python {sys.version.split()[0]}, numpy {np.__version__}")]
    rows += sweep_vs_engine()
    rows += bemt_batched()
    from benchmarks import dynamics, forward_bet, forward_performance, trim
    for benchmark in (forward_performance, forward_bet, trim, dynamics):
        rows += benchmark.rows()
    rows += service_vs_bare(args.duration, args.connections, args.rounds)
    if args.peer:
        from benchmarks.peer_bem import peer_rows
        rows += peer_rows()
    if args.load:
        from benchmarks import load_test
        rows += load_test.rows(load_test.run(duration=args.load_seconds, connections=64))
    width = max(len(name) for name, _ in rows)
    for name, value in rows:
        print(f"{name:<{width}}  {value}")


if __name__ == "__main__":
    main()
