"""Heavy requests off the event loop (service/execution.py): the same answers as inline, a cap with 503 and
Retry-After, work stopped when the client goes, a time and a memory limit; and, against a real server, /livez
answered while the heaviest allowed requests of every endpoint run (probes sent after a heavy request answered
before it: an ordering, not a timing), workers freed when their clients leave, and memory returned after a burst."""

import asyncio
import json
import os
import socket
import threading
import time
from pathlib import Path

import httpx
import pytest

from service import execution
from service.config import Settings
from service.main import create_app
from tests.api.conftest import ROTOR

pytestmark = pytest.mark.anyio
HEAVY = {"inline_work": 0, "log_level": "WARNING"}  # every request goes to a worker


@pytest.fixture(scope="module", autouse=True)
def _stop_the_pools():
    yield
    execution.stop_pools()


def _span(count: int, low: float, high: float) -> list[float]:
    return [low + (high - low) * i / (count - 1) for i in range(count)]


#: A request of about a second (2,000 uniform-inflow autorotations, 1.6e8 work units).
SLOW = ("/v1/autorotation", {"rotor": ROTOR, "weight": 50_000, "collective": _span(2000, 0, 10)})


async def _post_all(settings: Settings, requests) -> list[httpx.Response]:
    app = create_app(settings)
    async with httpx.AsyncClient(transport=httpx.ASGITransport(app=app), base_url="http://test", timeout=120) as c:
        return [await c.post(path, json=body) for path, body in requests]


def _without_request_id(response: httpx.Response) -> tuple:
    body = response.json()
    if isinstance(body, dict):
        body.pop("request_id", None)
    return response.status_code, response.headers["content-type"], body


ANSWERS = [
    ("/v1/axial/bemt", {"rotor": ROTOR, "collective": _span(40, 2, 10), "stations": 30}),
    ("/v1/axial/bemt?units=us", {"rotor": ROTOR, "ct": [0.004, 0.006], "climb_rate": "500 ft/min"}),
    ("/v1/axial/bemt", {"rotor": ROTOR, "collective": -30.0}),  # a 422 from the engine
    ("/v1/axial/momentum", {"thrust": 71172, "radius": 8.18, "climb_rate": [5.0, -12.0]}),
    ("/v1/autorotation", {"rotor": ROTOR, "weight": 50_000, "collective": [2.0, 6.0], "method": "bemt"}),
    ("/v1/airfoils/parse", {"c81": "not a table"}),  # a 422 naming the line
]


async def test_a_worker_answers_byte_for_byte_as_inline():
    inline = await _post_all(Settings(inline_work=10**15, log_level="WARNING"), ANSWERS)
    heavy = await _post_all(Settings(**HEAVY), ANSWERS)
    for a, b in zip(inline, heavy, strict=True):
        if a.status_code == 200:
            assert a.content == b.content
        assert _without_request_id(a) == _without_request_id(b)


async def test_workers_that_cannot_start_leave_the_requests_answered_in_a_thread(monkeypatch, caplog):
    """A program read from standard input cannot start forkserver workers: the answers are inline's, not 500s."""
    monkeypatch.setattr(execution, "_main_module_importable", lambda: False)
    settings = Settings(**HEAVY, heavy_workers=1, heavy_queue=3)  # a pool of its own: none started before
    inline = await _post_all(Settings(inline_work=10**15, log_level="WARNING"), ANSWERS[:2])
    degraded = await _post_all(settings, ANSWERS[:2])
    assert [r.content for r in degraded] == [r.content for r in inline]
    assert "did not start" in caplog.text


async def test_beyond_the_running_and_queued_cap_a_503_with_retry_after():
    app = create_app(Settings(**HEAVY, heavy_workers=1, heavy_queue=1))
    async with httpx.AsyncClient(transport=httpx.ASGITransport(app=app), base_url="http://test", timeout=120) as c:
        answers = await asyncio.gather(*[c.post(SLOW[0], json=SLOW[1]) for _ in range(3)])
    statuses = sorted(r.status_code for r in answers)
    assert statuses == [200, 200, 503]
    busy = next(r for r in answers if r.status_code == 503)
    assert busy.headers["content-type"] == "application/problem+json"
    assert int(busy.headers["retry-after"]) >= 1


async def _disconnecting(app, path: str, body: dict, after: float) -> tuple[int, float]:
    """Call the app as a server would, the client going away ``after`` seconds in; (status, seconds to answer)."""
    raw = json.dumps(body).encode()
    scope = {"type": "http", "asgi": {"version": "3.0"}, "http_version": "1.1", "method": "POST", "scheme": "http",
             "path": path, "raw_path": path.encode(), "root_path": "", "query_string": b"",
             "headers": [(b"content-type", b"application/json"), (b"content-length", str(len(raw)).encode())],
             "client": ("127.0.0.1", 9), "server": ("127.0.0.1", 80)}
    start, sent, status = time.monotonic(), False, []

    async def receive():
        nonlocal sent
        if not sent:
            sent = True
            return {"type": "http.request", "body": raw, "more_body": False}
        if time.monotonic() - start >= after:
            return {"type": "http.disconnect"}
        await asyncio.sleep(3600)  # no message yet (is_disconnected cancels this wait at once)

    async def send(message):
        if message["type"] == "http.response.start":
            status.append(message["status"])

    await app(scope, receive, send)
    return status[0], time.monotonic() - start


async def test_a_client_that_goes_away_stops_the_work():
    settings = Settings(**HEAVY, heavy_workers=1)
    pool = execution.heavy_work(settings).start()
    first = pool.schedule(os.getpid).result()
    status, seconds = await _disconnecting(create_app(settings), *SLOW, after=0.3)
    assert status == execution.CLIENT_CLOSED and seconds < 0.3 + 0.5  # the work takes a second or more
    assert pool.schedule(os.getpid).result(timeout=60) != first  # the worker was stopped, and replaced


async def test_a_request_the_server_cancels_stops_its_worker():
    """At the end of the graceful-shutdown timeout the server cancels the requests still running: the worker is
    stopped and the request answered 503 (service.http.middleware), not left to the server's bare 500."""
    settings = Settings(**HEAVY, heavy_workers=1)
    pool = execution.heavy_work(settings).start()
    first = pool.schedule(os.getpid).result()
    call = asyncio.ensure_future(_disconnecting(create_app(settings), *SLOW, after=3600))
    await asyncio.sleep(0.3)
    call.cancel()
    status, _ = await call
    assert status == 503
    assert pool.schedule(os.getpid).result(timeout=60) != first


async def test_a_request_beyond_the_time_limit_is_stopped_with_a_503():
    (response,) = await _post_all(Settings(**HEAVY, heavy_timeout_seconds=0.2), [SLOW])
    assert response.status_code == 503 and "ROTOR_HEAVY_TIMEOUT_SECONDS" in response.json()["detail"]


async def test_a_request_beyond_the_memory_limit_is_a_503_and_the_worker_goes_on():
    settings = Settings(**HEAVY, heavy_memory_bytes=5_000_000)  # the 2,000 autorotations need about 20 MB
    small = ("/v1/axial/momentum", {"thrust": 71172, "radius": 8.18})
    too_big, after = await _post_all(settings, [SLOW, small])
    assert too_big.status_code == 503 and "ROTOR_HEAVY_MEMORY_BYTES" in too_big.json()["detail"]
    assert after.status_code == 200


# --- against a real server -------------------------------------------------------------------------------------

FIXTURES = Path(__file__).resolve().parents[1] / "engine" / "airfoils" / "fixtures"
TOTALS = {"include_distribution": False}


def _c81(machs: int, angles: int) -> str:
    """A free-format C81 text with every table on a machs x angles grid."""
    mach, alpha = _span(machs, 0.0, 0.95), _span(angles, -180.0, 180.0)

    def table(value) -> list[str]:
        return [" ".join(f"{m:.3f}" for m in mach)] + [
            f"{a:.2f} " + " ".join(f"{value(a, m):.5f}" for m in mach) for a in alpha]

    lift = table(lambda a, m: 0.1 * max(-12.0, min(12.0, a)) / (1.01 - m * m) ** 0.5)
    drag = table(lambda a, m: 0.008 + 0.0001 * a * a if abs(a) < 20 else 1.0)
    return "\n".join([f"PROBE {machs} {angles} {machs} {angles} {machs} {angles}", *lift, *drag,
                      *table(lambda a, m: 0.0)]) + "\n"


def _heaviest() -> list[tuple[str, str, dict]]:
    """Near the default work limit (3e8 units), or at the largest sweep, per endpoint."""
    big = _c81(38, 400)  # 381 kB, just below the 400,000-character limit
    sections = {"sections": [{"x": i / 19, "airfoil": {"ref": "t"}} for i in range(20)]}
    many = _span(10_000, 2, 10)
    return [
        ("bemt", "/v1/axial/bemt", {"rotor": ROTOR, "collective": many, "stations": 100, **TOTALS}),
        ("bemt distribution", "/v1/axial/bemt", {"rotor": ROTOR, "collective": many[:2000], "stations": 100}),
        ("bemt descent", "/v1/axial/bemt", {"rotor": ROTOR, "collective": many, "stations": 100, "climb_rate": -5.0,
                                            **TOTALS}),
        ("bemt c81", "/v1/axial/bemt", {"rotor": {**ROTOR, "airfoil": {"c81": big}}, "collective": many[:5000],
                                        "stations": 100, **TOTALS}),
        ("bemt 20 sections", "/v1/axial/bemt", {"rotor": {**ROTOR, "airfoil": sections}, "collective": many[:700],
                                                "airfoils": {"t": {"c81": big}}, "stations": 100, **TOTALS}),
        ("autorotation", "/v1/autorotation", {"rotor": ROTOR, "weight": 50_000, "collective": _span(2000, 0, 10)}),
        ("autorotation bemt", "/v1/autorotation", {"rotor": ROTOR, "weight": 50_000, "collective": _span(270, 0, 10),
                                                   "method": "bemt", "stations": 200}),
        ("momentum", "/v1/axial/momentum", {"thrust": 71172, "radius": 8.18, "climb_rate": _span(10_000, -30, 10)}),
        ("blade element", "/v1/axial/blade-element", {"rotor": ROTOR, "collective": many}),
        ("climb", "/v1/axial/climb", {"rotor": ROTOR, "weight": 50_000, "climb_rate": _span(10_000, 0, 20)}),
        ("envelope", "/v1/axial/envelope", {"rotor": ROTOR, "weight": 50_000, "climb_rate": _span(10_000, -40, 20)}),
        ("ground effect", "/v1/ground-effect", {"radius": 8.0, "height": _span(10_000, 4, 20)}),
        ("parse", "/v1/airfoils/parse", {"c81": big}),
    ]


def _probe(base: str, stop: threading.Event, probes: list[tuple[float, float]]) -> None:
    """/livez in a loop until ``stop``: (sent, answered) monotonic times of each probe."""
    with httpx.Client(base_url=base, timeout=30) as client:
        while not stop.is_set():
            sent = time.monotonic()
            assert client.get("/livez").status_code == 200
            probes.append((sent, time.monotonic()))
            time.sleep(0.02)


def _children(pid: int) -> list[int]:
    path = Path(f"/proc/{pid}/task/{pid}/children")
    return [int(p) for p in path.read_text().split()] if path.exists() else []


def _workers(server_pid: int) -> set[int]:
    """The server's worker processes (the forkserver's children)."""
    return {worker for child in _children(server_pid) for worker in _children(child)}


def _worker_memory(server_pid: int) -> int:
    """Resident bytes of the server's worker processes."""
    return sum(int(Path(f"/proc/{w}/statm").read_text().split()[1]) * os.sysconf("SC_PAGE_SIZE")
               for w in _workers(server_pid))


@pytest.fixture(scope="module")
def server():
    """``python -m service`` with two heavy-request workers, started (a first heavy request waits for them)."""
    from tests.api.test_server import _start_server, _stop

    base, process = _start_server(ROTOR_HEAVY_WORKERS="2", ROTOR_HEAVY_QUEUE="4")
    try:
        body = {"rotor": ROTOR, "collective": _span(500, 2, 10), "stations": 50}
        assert httpx.post(f"{base}/v1/axial/bemt", json=body, timeout=120).status_code == 200
        yield base, process
    finally:
        _stop(process)


@pytest.mark.server
def test_livez_is_answered_while_the_heaviest_requests_run_and_memory_comes_back(server):
    base, process = server
    idle = _worker_memory(process.pid)
    stop, probes, answers = threading.Event(), [], {}
    probe = threading.Thread(target=_probe, args=(base, stop, probes))
    probe.start()
    heaviest = _heaviest()
    try:
        for pair in range(0, len(heaviest), 2):  # two at a time: the two workers busy throughout
            cases = heaviest[pair:pair + 2]
            threads = [threading.Thread(target=_post, args=(base, case, answers)) for case in cases]
            [t.start() for t in threads]
            [t.join() for t in threads]
    finally:
        stop.set()
        probe.join()
    assert {name: status for name, (status, _, _) in answers.items() if status != 200} == {}
    for name, (_, sent, answered) in answers.items():
        # a stalled loop answers the probes sent during a request only after it: count those answered before
        overlapped = [p for p in probes if p[0] > sent + 0.1 and p[1] < answered]
        if answered - sent > 1.0:  # long enough for several probes whichever way the loop runs
            assert len(overlapped) >= 3, (name, answered - sent, len(overlapped))
    assert _worker_memory(process.pid) < idle + 300_000_000  # the ~400 MB a request may take came back


def _post(base: str, case: tuple[str, str, dict], answers: dict) -> None:
    name, path, body = case
    sent = time.monotonic()
    status = httpx.post(base + path, json=body, timeout=300).status_code
    answers[name] = (status, sent, time.monotonic())


@pytest.mark.server
def test_requests_whose_clients_left_do_not_hold_the_workers(server):
    """The issue's case: five heavy requests sent and closed within 10 ms stalled /livez for 22 s. The workers that
    ran them are stopped (replaced by new processes), and two heavy requests then run at once on the two workers."""
    base, process = server
    host, port = base.removeprefix("http://").split(":")
    raw = json.dumps(SLOW[1]).encode()
    request = (f"POST {SLOW[0]} HTTP/1.1\r\nHost: {host}\r\nContent-Type: application/json\r\n"
               f"Content-Length: {len(raw)}\r\n\r\n").encode() + raw
    before = _workers(process.pid)
    with httpx.Client(base_url=base, timeout=30) as client:
        client.get("/livez")
        for _ in range(5):
            with socket.create_connection((host, int(port))) as connection:
                connection.sendall(request)
                time.sleep(0.01)
        deadline = time.monotonic() + 60  # a guard against a hang, not a speed requirement
        while not (before - _workers(process.pid)) and time.monotonic() < deadline:
            assert client.get("/livez").status_code == 200
            time.sleep(0.05)
        assert before - _workers(process.pid), "no worker was stopped after its client left"
    answers = {}
    threads = [threading.Thread(target=_post, args=(base, (f"slow {i}", *SLOW), answers)) for i in range(2)]
    [t.start() for t in threads]
    [t.join() for t in threads]
    assert [status for status, _, _ in answers.values()] == [200, 200]
