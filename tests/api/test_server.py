"""Against a real uvicorn server on 127.0.0.1, started the way the README starts it (`python -m service`)."""

import os
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time

import httpx
import pytest

from tests.api.conftest import ROTOR

pytestmark = pytest.mark.server


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _start_server(**env_extra: str) -> tuple[str, subprocess.Popen]:
    """``python -m service`` on a free loopback port, as the README starts it, in a process group of its own (its
    workers with it); waits for /readyz. Its output goes to a file: a pipe nobody reads would block the server when
    full, and one held open by an orphaned worker would block the reader."""
    port = _free_port()
    env = dict(os.environ, ROTOR_HOST="127.0.0.1", ROTOR_PORT=str(port), ROTOR_LOG_LEVEL="WARNING", **env_extra)
    output = tempfile.TemporaryFile()
    process = subprocess.Popen([sys.executable, "-m", "service"], env=env, stdout=output, stderr=subprocess.STDOUT,
                               start_new_session=True)
    process.output = output
    base = f"http://127.0.0.1:{port}"
    deadline = time.monotonic() + 90  # a guard against a server that never starts (a loaded machine is slow)
    while time.monotonic() < deadline and process.poll() is None:
        try:
            if httpx.get(f"{base}/readyz", timeout=1).status_code == 200:
                return base, process
        except httpx.TransportError:
            time.sleep(0.1)
    _stop(process)
    pytest.fail(f"server did not start: {_output(process).decode(errors='replace')[-2000:]}")


def _output(process: subprocess.Popen) -> bytes:
    """What the server has written to stdout and stderr so far."""
    process.output.seek(0)
    return process.output.read()


def _stop(process: subprocess.Popen) -> None:
    """Kill the server and every process of its group (workers, forkservers) that is still running."""
    process.poll()
    try:
        os.killpg(process.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    process.wait(10)


@pytest.fixture(scope="module")
def server():
    base, process = _start_server()
    yield base, process
    _stop(process)


def test_real_server_answers_physics_and_problems(server):
    base, _ = server
    with httpx.Client(base_url=base, timeout=10) as client:
        r = client.post("/v1/axial/momentum", json={"thrust": 71172, "radius": 8.18, "atmosphere": {"density": 1.225}})
        assert r.json()["hover_induced_velocity"] == pytest.approx(11.76, abs=0.005)
        r = client.post("/v1/axial/blade-element", json={"rotor": ROTOR, "collective": 6.0})
        assert r.json()["ct"] == pytest.approx(0.0037762, abs=5e-8)
        r = client.post("/v1/axial/momentum", content=b"x" * 2_000_000, headers={"content-type": "application/json"})
        assert r.status_code == 413
        chunked = client.post("/v1/axial/momentum", content=iter([b" " * 1_000_000] * 2),
                              headers={"content-type": "application/json"})  # no Content-Length: counted as it streams
        assert chunked.status_code == 413
        r = client.post("/v1/axial/momentum", content=iter([b'{"thrust": 71172, ', b'"radius": 8.18}']),
                        headers={"content-type": "application/json"})
        assert r.json()["hover_induced_velocity"] == pytest.approx(11.76, abs=0.01)
        assert client.post("/v1/axial/momentum", content=b"thrust=1", headers={"content-type": "text/plain"}
                           ).status_code == 415
        assert client.get("/openapi.json").json()["info"]["title"] == "Rotor aeromechanics service"


def test_real_server_counts_a_chunked_body_that_also_declares_a_length(server):
    """A small Content-Length beside Transfer-Encoding: chunked must not let a body past the size limit: refused as
    ambiguous framing (400, httptools, RFC 9112 §6.3) or counted and refused as too large (413, h11)."""
    base, _ = server
    host, port = base.removeprefix("http://").split(":")
    head = (b"POST /v1/axial/momentum HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
            b"Content-Length: 100\r\nTransfer-Encoding: chunked\r\n\r\n")
    chunk = b"%x\r\n%s\r\n" % (262_144, b" " * 262_144)
    with socket.create_connection((host, int(port)), timeout=10) as connection:
        connection.sendall(head)
        try:
            for _ in range(8):  # 2 MiB, twice the default limit
                connection.sendall(chunk)
            connection.sendall(b"0\r\n\r\n")
        except OSError:  # the server may answer and close before the whole body is sent
            pass
        assert connection.recv(64).startswith((b"HTTP/1.1 400", b"HTTP/1.1 413"))


def test_sigterm_finishes_in_flight_requests_and_exits_cleanly(server):
    base, process = server
    collectives = [1.0 + 12.0 * i / 9999 for i in range(10_000)]
    with httpx.Client(base_url=base, timeout=30) as client:
        results = []
        worker = threading.Thread(
            target=lambda: results.append(
                client.post("/v1/axial/blade-element", json={"rotor": ROTOR, "collective": collectives})
            )
        )
        worker.start()
        time.sleep(0.05)
        process.send_signal(signal.SIGTERM)
        worker.join(30)
    assert results and results[0].status_code == 200
    assert len(results[0].json()["ct"]) == 10_000
    # uvicorn shuts down gracefully, then re-raises the captured SIGTERM: exit status 0 or -SIGTERM
    assert process.wait(30) in (0, -signal.SIGTERM)
    assert b"Traceback" not in _output(process)


@pytest.mark.parametrize("workers", ["1", "2"])
def test_sigterm_drains_before_shutting_down(workers):
    """During the drain after SIGTERM: /readyz answers 503 and responses ask the client to close, in one process
    and in each of two workers (uvicorn's supervisor passes the signal on to both)."""
    base, process = _start_server(ROTOR_DRAIN_SECONDS="3", ROTOR_WORKERS=workers)
    try:
        process.send_signal(signal.SIGTERM)
        deadline = time.monotonic() + 2.5  # the supervisor passes signals on every 0.5 s; within the 3 s drain
        while httpx.get(f"{base}/readyz", timeout=5).status_code == 200 and time.monotonic() < deadline:
            time.sleep(0.05)
        for _ in range(6):  # each on a new connection, which either worker may take
            ready = httpx.get(f"{base}/readyz", timeout=5)
            assert ready.status_code == 503
            assert ready.headers["connection"] == "close"
        answer = httpx.post(f"{base}/v1/axial/momentum", json={"thrust": 1e4, "radius": 4.0}, timeout=5)
        assert answer.status_code == 200  # still serving while draining
        assert process.wait(30) in (0, -signal.SIGTERM)
    finally:
        _stop(process)


# --- the production server: httptools and uvloop, slow and idle clients, the concurrency cap ----------------------


@pytest.fixture(scope="module")
def strict_server():
    """A server with short client timeouts and a concurrency cap of 3, to see each limit act."""
    base, process = _start_server(ROTOR_HEADER_TIMEOUT_SECONDS="1", ROTOR_BODY_TIMEOUT_SECONDS="1",
                                  ROTOR_KEEP_ALIVE_SECONDS="1", ROTOR_LIMIT_CONCURRENCY="3")
    host, port = base.removeprefix("http://").split(":")
    yield (host, int(port)), process
    _stop(process)


def _closed_by_server(connection: socket.socket) -> bool:
    """Whether the server closes the connection (reads until EOF; a 10 s guard against a hang, not a timing)."""
    connection.settimeout(10)
    try:
        while connection.recv(65536):
            pass
    except ConnectionResetError:
        pass
    except TimeoutError:
        return False
    return True


def test_the_server_runs_on_uvloop_with_the_httptools_parser(strict_server):
    _, process = strict_server
    with open(f"/proc/{process.pid}/maps") as maps:  # the files the process has mapped, its compiled extensions too
        mapped = maps.read()
    assert "/uvloop/loop." in mapped and "/httptools/parser/" in mapped


def test_a_connection_that_sends_nothing_is_closed(strict_server):
    address, _ = strict_server
    with socket.create_connection(address) as connection:
        assert _closed_by_server(connection)


def test_headers_sent_a_byte_at_a_time_are_cut_off(strict_server):
    """Each byte disarms uvicorn's keep-alive timer; the header timeout counts from the request's first byte."""
    address, _ = strict_server
    with socket.create_connection(address) as connection:
        try:
            for byte in b"GET /livez HTTP/1.1\r\nHost: test\r\nX-Slow: " + b"a" * 200:
                connection.sendall(bytes([byte]))
                time.sleep(0.1)
        except (BrokenPipeError, ConnectionResetError):
            return  # closed while we were still sending
        pytest.fail("the server read 20 s of header bytes without closing")


def test_a_body_that_stops_arriving_is_answered_408(strict_server):
    address, _ = strict_server
    with socket.create_connection(address, timeout=10) as connection:
        connection.sendall(b"POST /v1/axial/momentum HTTP/1.1\r\nHost: test\r\nContent-Type: application/json\r\n"
                           b"Content-Length: 100\r\n\r\n{\"thrust\": ")
        answer = b""
        while chunk := connection.recv(65536):  # until the server closes: it answers with Connection: close
            answer += chunk
    assert answer.startswith(b"HTTP/1.1 408"), answer[:200]
    assert b"/problems/request-timeout" in answer


def test_an_idle_keep_alive_connection_is_closed(strict_server):
    address, _ = strict_server
    with socket.create_connection(address, timeout=10) as connection:
        connection.sendall(b"GET /livez HTTP/1.1\r\nHost: test\r\n\r\n")
        assert connection.recv(65536).startswith(b"HTTP/1.1 200")
        assert _closed_by_server(connection)


def test_beyond_the_concurrency_cap_uvicorn_answers_503(strict_server):
    """Two keep-alive connections, each answered once and left open, and a third make three: the cap, so the
    third's request is answered 503; once the two have closed, it is served."""
    address, _ = strict_server
    livez = b"GET /livez HTTP/1.1\r\nHost: test\r\n\r\n"
    with socket.create_connection(address, timeout=10) as one, socket.create_connection(address, timeout=10) as two:
        for connection in (one, two):
            connection.sendall(livez)
            assert connection.recv(65536).startswith(b"HTTP/1.1 200")
        with socket.create_connection(address, timeout=10) as three:
            three.sendall(livez)
            assert three.recv(65536).startswith(b"HTTP/1.1 503")
    with socket.create_connection(address, timeout=10) as alone:
        alone.sendall(livez)
        assert alone.recv(65536).startswith(b"HTTP/1.1 200")
