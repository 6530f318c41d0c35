#!/usr/bin/env python3
"""Load test: the service as the README serves it, under a fixed-time closed-loop load, then SIGTERM under load.

    python3 benchmarks/load_test.py [--duration 20] [--connections 64] [--check]
    python3 tasks.py bench --load            (a short run as an optional section of the benchmark table)

1. Starts ``python -m service`` (one uvicorn worker, the default) with ROTOR_HOST=127.0.0.1,
   ROTOR_PORT=<a free port>, ROTOR_LOG_LEVEL=WARNING, and waits for ``GET /readyz`` to answer 200.
2. Checks that each request of the mix answers 200, warms up, then drives the server for ``--duration``
   seconds from ``--connections`` keep-alive HTTP/1.1 connections, each sending back-to-back requests
   (closed loop) that cycle through a mix of single-point requests: /v1/axial/momentum,
   /v1/axial/blade-element, /v1/axial/bemt, /v1/ground-effect, /v1/autorotation (the bodies are the shapes
   of service/examples.py, one operating point each). The client is a minimal asyncio HTTP/1.1 client with
   the request bytes fixed per endpoint (the idea of ``load()`` in benchmarks/run.py), so it runs anywhere
   with nothing but the standard library.
3. Prints requests/s, p50/p99/max latency per endpoint and overall, errors (a non-200 answer or a transport
   error on an open connection) and dropped requests (a connection that could not be opened, or that closed
   under a request).
4. The production server's absolute requests/s for single-point blade-element requests beside a bare FastAPI
   endpoint served the same way (uvicorn with uvloop and httptools and the service's connection settings:
   ``python -m benchmarks.bare_app PORT``), in alternating rounds, and the ratio; then /livez latency p50/p99
   while heavy requests (2,000 autorotations each, run in the heavy-request workers) are sent back to back (the
   issue asks for /livez under about 50 ms; tests assert an ordering, the number lives here).
5. Loads the server again and sends SIGTERM while requests are in flight; reports how many were in flight,
   whether every one of them completed with 200, how long the server took to exit, its exit status, and
   whether its stderr holds a traceback.

Goal (printed with the verdict): zero errors, zero dropped, p99 <= 3 x p50 for every single-point endpoint.

The machine has 2 cores: the load generator runs in THIS process (one core at most, one thread) beside the
single server worker, so the server gets about one core; the load generator's own CPU use is printed.
Every loop is bounded in time (and reconnects in count); only 127.0.0.1 is contacted.
"""

from __future__ import annotations

import argparse
import asyncio
import http.client
import json
import math
import os
import signal
import socket
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
HOST = "127.0.0.1"

# Shapes of service/examples.py, one operating point each.
ROTOR = {"radius": 8.18, "blade_count": 4, "chord": 0.53, "twist": -8.0, "tip_speed": 213.0,
         "airfoil": {"lift_curve_slope": 5.73, "drag_coefficients": [0.0081, -0.0216, 0.4], "stall_angle": 12.0}}
UNTWISTED = {**ROTOR, "twist": 0.0}
MIX: list[tuple[str, dict]] = [
    ("/v1/axial/momentum", {"thrust": 71172, "radius": 8.18, "climb_rate": 5.0, "omega": 26.0,
                            "atmosphere": {"density": 1.225}}),
    ("/v1/axial/blade-element", {"rotor": ROTOR, "thrust": 71172, "tip_loss": "betz"}),
    ("/v1/axial/bemt", {"rotor": ROTOR, "collective": 7.0, "stations": 8, "station_spacing": "cosine"}),
    ("/v1/ground-effect", {"radius": 8.18, "height": 8.18, "model": "cheeseman_bennett"}),
    ("/v1/autorotation", {"rotor": UNTWISTED, "weight": 71172, "collective": 2.0}),
]

IO_TIMEOUT = 15.0  # seconds for any single read or connect
MAX_RECONNECTS = 50  # per connection slot, so a dead server cannot spin the loop


def free_port() -> int:
    with socket.socket() as s:
        s.bind((HOST, 0))
        return s.getsockname()[1]


def request_bytes(path: str, body: dict) -> bytes:
    payload = json.dumps(body).encode()
    return (f"POST {path} HTTP/1.1\r\nHost: {HOST}\r\nContent-Type: application/json\r\n"
            f"Content-Length: {len(payload)}\r\n\r\n").encode() + payload


# --------------------------------------------------------------------------------------------------------
# The server
# --------------------------------------------------------------------------------------------------------

@dataclass
class Server:
    process: subprocess.Popen
    port: int
    stderr_path: Path

    def stderr(self) -> str:
        return self.stderr_path.read_text(errors="replace")


def start_server(timeout: float = 30.0) -> Server:
    """``python -m service`` as the README runs it, on a free port; returns once /readyz answers 200."""
    port = free_port()
    stderr_path = Path(tempfile.mkstemp(prefix="rotor-load-", suffix=".stderr")[1])
    env = {**os.environ, "ROTOR_HOST": HOST, "ROTOR_PORT": str(port), "ROTOR_LOG_LEVEL": "WARNING"}
    with open(stderr_path, "wb") as stderr:
        process = subprocess.Popen([sys.executable, "-m", "service"], cwd=ROOT, env=env,
                                   stdout=subprocess.DEVNULL, stderr=stderr)
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if process.poll() is not None:
            raise RuntimeError(f"server exited with {process.returncode}: {stderr_path.read_text()[-2000:]}")
        try:
            status, _ = http_get(port, "/readyz")
            if status == 200:
                return Server(process, port, stderr_path)
        except OSError:
            pass
        time.sleep(0.1)
    process.kill()
    process.wait(10)
    raise RuntimeError(f"server not ready after {timeout} s: {stderr_path.read_text()[-2000:]}")


def http_get(port: int, path: str) -> tuple[int, bytes]:
    connection = http.client.HTTPConnection(HOST, port, timeout=2)
    try:
        connection.request("GET", path)
        response = connection.getresponse()
        return response.status, response.read()
    finally:
        connection.close()


def http_post(port: int, path: str, body: dict) -> tuple[int, bytes]:
    connection = http.client.HTTPConnection(HOST, port, timeout=10)
    try:
        connection.request("POST", path, body=json.dumps(body), headers={"Content-Type": "application/json"})
        response = connection.getresponse()
        return response.status, response.read()
    finally:
        connection.close()


def stop_server(server: Server) -> None:
    if server.process.poll() is None:
        server.process.kill()
        server.process.wait(10)


# --------------------------------------------------------------------------------------------------------
# The load generator
# --------------------------------------------------------------------------------------------------------

class ConnectionClosed(Exception):
    """The server closed the connection (EOF before or inside a response)."""


async def read_response(reader: asyncio.StreamReader) -> tuple[int, bool]:
    """Reads one HTTP/1.1 response; (status, whether the server asked to close the connection)."""
    try:
        head = await asyncio.wait_for(reader.readuntil(b"\r\n\r\n"), IO_TIMEOUT)
    except asyncio.IncompleteReadError as exc:
        raise ConnectionClosed("connection closed before a response") from exc
    lines = head.split(b"\r\n")
    status = int(lines[0].split(b" ", 2)[1])
    headers = {}
    for line in lines[1:]:
        if b":" in line:
            name, value = line.split(b":", 1)
            headers[name.strip().lower()] = value.strip()
    close = headers.get(b"connection", b"").lower() == b"close"
    try:
        if b"content-length" in headers:
            await asyncio.wait_for(reader.readexactly(int(headers[b"content-length"])), IO_TIMEOUT)
        elif headers.get(b"transfer-encoding", b"").lower() == b"chunked":
            for _ in range(100_000):  # bounded
                size = int((await asyncio.wait_for(reader.readuntil(b"\r\n"), IO_TIMEOUT)).split(b";")[0], 16)
                await asyncio.wait_for(reader.readexactly(size + 2), IO_TIMEOUT)
                if size == 0:
                    break
        else:
            close = True
    except asyncio.IncompleteReadError as exc:
        raise ConnectionClosed("connection closed inside a response") from exc
    return status, close


@dataclass
class Stats:
    latencies: dict[str, list[float]] = field(default_factory=dict)
    errors: dict[str, int] = field(default_factory=dict)  # kind -> count
    dropped: int = 0  # requests lost with a connection that failed to open or closed under them
    connects: int = 0

    def error(self, kind: str) -> None:
        self.errors[kind] = self.errors.get(kind, 0) + 1


async def drive(port: int, duration: float, connections: int, stats: Stats, *,
                stop_event: asyncio.Event | None = None, events: list | None = None,
                mix: list[tuple[str, dict]] | None = None) -> float:
    """Closed-loop load for ``duration`` s (or until ``stop_event``); returns the elapsed time.

    With ``events``, every request appends (path, sent at, finished at, HTTP status or None, error or None), so a
    caller can follow the requests that were in flight at a given moment. Each connection slot cycles through
    MIX, starting at its own offset."""
    requests = [(path, request_bytes(path, body)) for path, body in (mix or MIX)]
    for path, _ in requests:
        stats.latencies.setdefault(path, [])
    deadline = time.perf_counter() + duration

    def running() -> bool:
        return time.perf_counter() < deadline and not (stop_event is not None and stop_event.is_set())

    async def slot(index: int) -> None:
        turn = index
        for _ in range(MAX_RECONNECTS):
            if not running():
                return
            try:
                reader, writer = await asyncio.wait_for(asyncio.open_connection(HOST, port), IO_TIMEOUT)
                stats.connects += 1
            except (TimeoutError, OSError):
                stats.dropped += 1
                stats.error("connect failed")
                await asyncio.sleep(0.05)
                continue
            try:
                while running():
                    path, data = requests[turn % len(requests)]
                    turn += 1
                    began = time.perf_counter()
                    writer.write(data)
                    try:
                        status, close = await read_response(reader)
                    except (ConnectionClosed, OSError) as exc:
                        stats.dropped += 1
                        stats.error(f"{type(exc).__name__}: {exc}")
                        if events is not None:
                            events.append((path, began, time.perf_counter(), None, f"{type(exc).__name__}: {exc}"))
                        break
                    except TimeoutError:
                        stats.error("read timeout")
                        if events is not None:
                            events.append((path, began, time.perf_counter(), None, "read timeout"))
                        break
                    finished = time.perf_counter()
                    if events is not None:
                        events.append((path, began, finished, status, None))
                    stats.latencies[path].append(finished - began)
                    if status != 200:
                        stats.error(f"HTTP {status}")
                    if close:
                        break  # the server asked to close: reconnect, nothing lost
                else:
                    return
            finally:
                writer.close()

    began = time.perf_counter()
    await asyncio.gather(*(slot(i) for i in range(connections)))
    return time.perf_counter() - began


def percentile(sorted_values: list[float], q: float) -> float:
    """Nearest-rank percentile of an already sorted list (q in [0, 100])."""
    if not sorted_values:
        return float("nan")
    rank = max(1, min(len(sorted_values), math.ceil(q / 100 * len(sorted_values))))
    return sorted_values[rank - 1]


def summarise(stats: Stats, elapsed: float) -> dict:
    rows = {}
    everything = []
    for path, values in stats.latencies.items():
        ordered = sorted(values)
        everything += ordered
        rows[path] = {"requests": len(ordered), "rps": len(ordered) / elapsed,
                      "p50_ms": 1e3 * percentile(ordered, 50), "p99_ms": 1e3 * percentile(ordered, 99),
                      "max_ms": 1e3 * (ordered[-1] if ordered else float("nan"))}
    everything.sort()
    rows["overall"] = {"requests": len(everything), "rps": len(everything) / elapsed,
                       "p50_ms": 1e3 * percentile(everything, 50), "p99_ms": 1e3 * percentile(everything, 99),
                       "max_ms": 1e3 * (everything[-1] if everything else float("nan"))}
    return rows


# --------------------------------------------------------------------------------------------------------
# Phases
# --------------------------------------------------------------------------------------------------------

def preflight(server: Server) -> list[str]:
    """Every request of the mix answers 200 (else the load test would only measure error paths)."""
    problems = []
    for path, body in MIX:
        status, answer = http_post(server.port, path, body)
        if status != 200:
            problems.append(f"{path}: HTTP {status} {answer[:300].decode(errors='replace')}")
    return problems


def unloaded(server: Server, duration: float = 2.0) -> dict:
    """One connection, one request at a time: each endpoint's own service time, without queueing."""
    stats = Stats()
    elapsed = asyncio.run(drive(server.port, duration, 1, stats))
    return {"elapsed": elapsed, "stats": stats, "rows": summarise(stats, elapsed)}


def steady_load(server: Server, duration: float, connections: int, warmup: float) -> dict:
    asyncio.run(drive(server.port, warmup, connections, Stats()))
    stats = Stats()
    cpu_before = time.process_time()
    elapsed = asyncio.run(drive(server.port, duration, connections, stats))
    cpu = time.process_time() - cpu_before
    return {"elapsed": elapsed, "stats": stats, "rows": summarise(stats, elapsed), "client_cpu": cpu / elapsed}


#: The single-point request of benchmarks/run.py, and the bare endpoint's request of the same body.
SINGLE = {"rotor": {"radius": 8.0, "blade_count": 4, "chord": 0.6283, "twist": -8.0, "tip_speed": 200.0},
          "collective": 6.0}
#: A heavy request, run in a worker process: 2,000 uniform-inflow autorotations, about a second.
HEAVY = ("/v1/autorotation",
         {"rotor": UNTWISTED, "weight": 71172, "collective": [10.0 * i / 1999 for i in range(2000)]})


def start_bare(timeout: float = 30.0) -> Server:
    """benchmarks/bare_app.py served as the service is (``python -m benchmarks.bare_app PORT``)."""
    port = free_port()
    stderr_path = Path(tempfile.mkstemp(prefix="rotor-bare-", suffix=".stderr")[1])
    with open(stderr_path, "wb") as stderr:
        process = subprocess.Popen([sys.executable, "-m", "benchmarks.bare_app", str(port)], cwd=ROOT,
                                   stdout=subprocess.DEVNULL, stderr=stderr)
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        try:
            if http_post(port, "/echo", SINGLE)[0] == 200:
                return Server(process, port, stderr_path)
        except OSError:
            time.sleep(0.1)
    process.kill()
    process.wait(10)
    raise RuntimeError(f"bare app not ready: {stderr_path.read_text()[-2000:]}")


def production_vs_bare(server: Server, rounds: int = 5, duration: float = 2.0, connections: int = 16) -> dict:
    """Single-point blade-element requests/s of the service and the bare endpoint's, both served by uvicorn with
    uvloop and httptools and the service's connection settings, in alternating rounds; the ratio is the median of
    the rounds' ratios (the machine's speed drifts between rounds)."""
    bare = start_bare()
    targets = {"service": (server.port, [("/v1/axial/blade-element", SINGLE)]),
               "bare": (bare.port, [("/echo", SINGLE)])}
    results: dict[str, list[dict]] = {"service": [], "bare": []}
    try:
        for port, mix in targets.values():
            asyncio.run(drive(port, 1.0, connections, Stats(), mix=mix))  # warm-up
        for _ in range(rounds):
            for name, (port, mix) in targets.items():
                stats = Stats()
                elapsed = asyncio.run(drive(port, duration, connections, stats, mix=mix))
                row = summarise(stats, elapsed)["overall"]
                results[name].append({**row, "errors": sum(stats.errors.values())})
    finally:
        stop_server(bare)
    ratios = sorted(s["rps"] / b["rps"] for s, b in zip(results["service"], results["bare"], strict=True))
    best = {name: max(rows, key=lambda r: r["rps"]) for name, rows in results.items()}
    return {**best, "ratio": ratios[len(ratios) // 2], "ratios": ratios, "rounds": rounds,
            "connections": connections}


def livez_while_heavy(server: Server, seconds: float = 10.0, heavy_clients: int = 2) -> dict:
    """/livez latency, one probe every 20 ms on a keep-alive connection, while ``heavy_clients`` connections send
    heavy requests back to back (each runs in a heavy-request worker, ROTOR_HEAVY_WORKERS of them at once)."""
    heavy_request = request_bytes(*HEAVY)
    probe = b"GET /livez HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n"
    latencies: list[float] = []
    heavy: list[tuple[int, float]] = []

    async def heavy_client(stop: float) -> None:
        reader, writer = await asyncio.open_connection(HOST, server.port)
        try:
            while time.perf_counter() < stop:
                began = time.perf_counter()
                writer.write(heavy_request)
                status, _ = await read_response(reader)
                heavy.append((status, time.perf_counter() - began))
        finally:
            writer.close()

    async def prober(stop: float) -> None:
        await asyncio.sleep(0.5)  # the heavy requests are running
        reader, writer = await asyncio.open_connection(HOST, server.port)
        try:
            while time.perf_counter() < stop:
                began = time.perf_counter()
                writer.write(probe)
                await read_response(reader)
                latencies.append(time.perf_counter() - began)
                await asyncio.sleep(0.02)
        finally:
            writer.close()

    async def scenario() -> None:
        stop = time.perf_counter() + seconds
        await asyncio.gather(prober(stop), *(heavy_client(stop) for _ in range(heavy_clients)))

    asyncio.run(scenario())
    latencies.sort()
    return {"probes": len(latencies), "p50_ms": 1e3 * percentile(latencies, 50),
            "p99_ms": 1e3 * percentile(latencies, 99), "max_ms": 1e3 * (latencies[-1] if latencies else math.nan),
            "heavy": len(heavy), "heavy_ok": sum(1 for status, _ in heavy if status == 200),
            "heavy_seconds": statistics.median(t for _, t in heavy) if heavy else math.nan, "seconds": seconds}


def sigterm_under_load(server: Server, connections: int, after: float) -> dict:
    """Load the server, SIGTERM it after ``after`` s, and follow every request in flight at that moment.

    The signal and the stop flag are set in one step of the event loop, so no request is sent after the
    signal: every request that ends after it was in flight when it arrived."""
    stats = Stats()
    events: list[tuple] = []
    stop = asyncio.Event()
    signalled_at = [0.0]

    async def scenario() -> None:
        load = asyncio.create_task(drive(server.port, after + 60.0, connections, stats, stop_event=stop,
                                         events=events))
        await asyncio.sleep(after)
        signalled_at[0] = time.perf_counter()
        server.process.send_signal(signal.SIGTERM)
        stop.set()  # no new requests after the signal: each slot finishes the one it has in flight
        await asyncio.wait_for(load, 60.0)

    asyncio.run(scenario())
    try:
        exit_code = server.process.wait(60)
    except subprocess.TimeoutExpired:
        exit_code = None
    exit_seconds = time.perf_counter() - signalled_at[0]
    in_flight = [e for e in events if e[1] <= signalled_at[0] < e[2]]
    ok = sum(1 for e in in_flight if e[3] == 200)
    failures: dict[str, int] = {}
    for _, _, _, status, error in in_flight:
        if status != 200:
            key = error or f"HTTP {status}"
            failures[key] = failures.get(key, 0) + 1
    stderr = server.stderr()
    return {
        "in_flight": len(in_flight),
        "completed": ok,
        "failures": failures,
        "lost": sum(1 for e in in_flight if e[3] is None),  # no HTTP answer: a reset or closed connection
        "slowest_s": max((e[2] - signalled_at[0] for e in in_flight), default=0.0),
        "before": sum(1 for e in events if e[2] <= signalled_at[0]),
        "exit_code": exit_code,
        "exit_seconds": exit_seconds,
        "traceback": "Traceback" in stderr,
        "stderr_tail": stderr[-1500:],
    }


def run(duration: float = 20.0, connections: int = 64, warmup: float = 1.0, sigterm_after: float = 2.0,
        sigterm_trials: int = 3) -> dict:
    """The whole test. The first SIGTERM trial ends the measured server; each further trial starts a fresh one
    (where the signal falls in uvicorn's 0.1 s main-loop tick changes what a shutdown catches)."""
    server = start_server()
    try:
        problems = preflight(server)
        alone = unloaded(server)
        steady = steady_load(server, duration, connections, warmup)
        production = production_vs_bare(server)
        livez = livez_while_heavy(server)
        trials = [sigterm_under_load(server, connections, sigterm_after)]
    finally:
        stop_server(server)
    for _ in range(max(0, sigterm_trials - 1)):
        server = start_server()
        try:
            asyncio.run(drive(server.port, warmup, connections, Stats()))
            trials.append(sigterm_under_load(server, connections, sigterm_after))
        finally:
            stop_server(server)
    return {"preflight": problems, "unloaded": alone, "steady": steady, "shutdown": trials, "duration": duration,
            "connections": connections, "production": production, "livez": livez}


def verdict(result: dict) -> list[tuple[str, bool, str]]:
    """(goal, met, detail) for each goal."""
    steady, shutdown = result["steady"], result["shutdown"]
    stats: Stats = steady["stats"]
    errors = sum(stats.errors.values())
    goals = [("every request of the mix answers 200 before the load", not result["preflight"],
              "; ".join(result["preflight"]) or "yes"),
             ("zero errors", errors == 0, f"{errors} {stats.errors or ''}".strip()),
             ("zero dropped", stats.dropped == 0, str(stats.dropped))]
    for path, row in steady["rows"].items():
        if path == "overall":
            continue
        ratio = row["p99_ms"] / row["p50_ms"] if row["p50_ms"] > 0 else float("inf")
        goals.append((f"p99 <= 3 x p50: {path}", ratio <= 3.0, f"{ratio:.2f}"))
    for number, trial in enumerate(shutdown, 1):
        busy = trial["failures"].get("HTTP 503", 0)  # answered: heavy-request workers busy (Retry-After)
        graceful = (trial["in_flight"] > 0 and trial["completed"] + busy == trial["in_flight"]
                    and trial["lost"] == 0 and trial["exit_code"] in (0, -signal.SIGTERM) and not trial["traceback"])
        goals.append((f"SIGTERM under load, trial {number}: every in-flight request answered (200, or 503 with "
                      "Retry-After), none lost, clean exit",
                      graceful,
                      f"{trial['in_flight']} in flight at the signal, {trial['completed']} completed with 200 "
                      f"(the last {1e3 * trial['slowest_s']:.0f} ms after it), failed {trial['failures'] or 0}; "
                      f"exit status {trial['exit_code']} {trial['exit_seconds']:.2f} s after the signal; "
                      f"traceback in stderr: {trial['traceback']}"))
    return goals


def rows(result: dict) -> list[tuple[str, str]]:
    """(name, value) rows for benchmarks/run.py's table."""
    steady = result["steady"]
    out = []
    for path, row in steady["rows"].items():
        out.append((f"load {result['connections']} conns {result['duration']:.0f} s, {path}: req/s, p50, p99, max",
                    f"{row['rps']:.0f}, {row['p50_ms']:.1f} ms, {row['p99_ms']:.1f} ms, {row['max_ms']:.1f} ms"))
    out += production_rows(result)
    for goal, met, detail in verdict(result):
        out.append((f"goal: {goal}", f"{'met' if met else 'NOT MET'} ({detail})"))
    return out


def production_rows(result: dict) -> list[tuple[str, str]]:
    """The production server's absolute requests/s beside the bare endpoint's, and /livez under heavy load."""
    production, livez = result["production"], result["livez"]
    service, bare = production["service"], production["bare"]
    return [
        (f"production server (uvloop, httptools), single-point blade-element, {production['connections']} conns: "
         "req/s, p50, p99 (best of the rounds)",
         f"{service['rps']:.0f}, {service['p50_ms']:.2f} ms, {service['p99_ms']:.2f} ms, errors {service['errors']}"),
        ("bare FastAPI endpoint served the same way: req/s, p50, p99",
         f"{bare['rps']:.0f}, {bare['p50_ms']:.2f} ms, {bare['p99_ms']:.2f} ms, errors {bare['errors']}"),
        (f"service ÷ bare req/s, median of {production['rounds']} alternating rounds",
         f"{production['ratio']:.2f} (rounds: {', '.join(f'{r:.2f}' for r in production['ratios'])})"),
        (f"/livez while heavy requests run ({livez['seconds']:.0f} s, {livez['probes']} probes): p50, p99, max "
         "(goal p99 < 50 ms)",
         f"{livez['p50_ms']:.1f} ms, {livez['p99_ms']:.1f} ms, {livez['max_ms']:.1f} ms; {livez['heavy_ok']} of "
         f"{livez['heavy']} heavy requests 200, {livez['heavy_seconds']:.2f} s each (median)"),
    ]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--duration", type=float, default=20.0, help="seconds of measured load (default 20)")
    parser.add_argument("--connections", type=int, default=64, help="concurrent keep-alive connections")
    parser.add_argument("--warmup", type=float, default=1.0, help="seconds of unmeasured load first")
    parser.add_argument("--sigterm-after", type=float, default=2.0, help="seconds of load before SIGTERM")
    parser.add_argument("--sigterm-trials", type=int, default=3, help="SIGTERM-under-load trials (each on a "
                                                                      "fresh server after the first)")
    parser.add_argument("--check", action="store_true", help="exit 1 when a goal is not met")
    args = parser.parse_args()
    if not 0 < args.duration <= 3600 or not 0 < args.connections <= 1024:
        parser.error("--duration must be in (0, 3600] s and --connections in (0, 1024]")

    if not 1 <= args.sigterm_trials <= 20:
        parser.error("--sigterm-trials must be in [1, 20]")
    result = run(args.duration, args.connections, args.warmup, args.sigterm_after, args.sigterm_trials)
    steady = result["steady"]
    print(f"machine: {os.cpu_count()} cores, Python {sys.version.split()[0]}; server: python -m service, 1 worker; "
          f"load generator: this process, 1 thread ({100 * steady['client_cpu']:.0f}% of one core during the load)")
    print(f"load: {args.connections} keep-alive HTTP/1.1 connections, closed loop, {args.duration:.0f} s "
          f"after {args.warmup:.0f} s warm-up, mix of {len(MIX)} single-point requests in turn\n")
    header = f"{'endpoint':<26} {'requests':>9} {'req/s':>8} {'p50 ms':>8} {'p99 ms':>8} {'max ms':>8} {'p99/p50':>8}"
    print(header)
    print("-" * len(header))
    for path, row in steady["rows"].items():
        ratio = row["p99_ms"] / row["p50_ms"] if row["p50_ms"] > 0 else float("inf")
        print(f"{path:<26} {row['requests']:>9} {row['rps']:>8.0f} {row['p50_ms']:>8.2f} {row['p99_ms']:>8.2f} "
              f"{row['max_ms']:>8.2f} {ratio:>8.2f}")
    stats: Stats = steady["stats"]
    print(f"\nerrors: {sum(stats.errors.values())} {stats.errors or ''}  dropped: {stats.dropped}  "
          f"connections opened: {stats.connects}")
    alone = result["unloaded"]["rows"]
    print("unloaded (1 connection, 2 s), p50 / p99 ms: "
          + ", ".join(f"{path} {row['p50_ms']:.2f} / {row['p99_ms']:.2f}" for path, row in alone.items())
          + f"\n(with {args.connections} connections a request waits behind the others: p50 is about "
          f"{args.connections} / (req/s), not the service time)")
    print()
    for name, value in production_rows(result):
        print(f"{name}: {value}")
    print("\ngoals (zero errors, zero dropped, p99 <= 3 x p50 for single-point requests, graceful SIGTERM):")
    goals = verdict(result)
    for goal, met, detail in goals:
        print(f"  [{'met' if met else 'NOT MET'}] {goal}: {detail}")
    lost = sum(t["lost"] for t in result["shutdown"])
    if lost:
        print(f"\n{lost} request(s) in flight at a SIGTERM were lost (connection reset): see the shutdown in "
              "docs/deployment.md for what the drain covers (tests/api/test_shutdown.py finds none lost).")
    for trial in result["shutdown"]:
        if trial["traceback"]:
            print("\nserver stderr (tail):\n" + trial["stderr_tail"])
    if args.check and not all(met for _, met, _ in goals):
        sys.exit(1)


if __name__ == "__main__":
    main()
