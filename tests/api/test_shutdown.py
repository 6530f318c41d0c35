"""Shutdown loses nothing (issue 12, item 7), against a real ``python -m service``: a steady stream of requests from
a few client threads, SIGTERM in the middle of it, and every request either answered (200, or 503 once the server
is stopping) or refused before a byte was sent; none accepted and then dropped. One process, and two workers.

Each client speaks HTTP/1.1 on a raw socket, so what happened to each request is known exactly: a connection the
server refused (ECONNREFUSED from connect(), nothing sent), a complete answer, or a request sent on an open
connection that then closed or reset before its answer ("lost", which must never happen)."""

import json
import signal
import socket
import threading
import time

import httpx
import pytest

from tests.api.conftest import ROTOR
from tests.api.test_server import _output, _start_server, _stop

pytestmark = pytest.mark.server
BODY = json.dumps({"thrust": 71172, "radius": 8.18}).encode()
REQUEST = (b"POST /v1/axial/momentum HTTP/1.1\r\nHost: test\r\nContent-Type: application/json\r\n"
           b"Content-Length: %d\r\n\r\n" % len(BODY)) + BODY
CLIENTS = 4
GUARD_SECONDS = 90  # a deadline against a hang, not a speed requirement


class Lost(Exception):
    """The connection closed or reset after the request was sent, before its whole answer."""


def _answer(connection: socket.socket) -> tuple[int, bool, bytes]:
    """One HTTP/1.1 answer with a Content-Length: (status, whether the server closes the connection, body)."""
    data = b""
    while b"\r\n\r\n" not in data:
        chunk = connection.recv(65536)
        if not chunk:
            raise Lost(f"closed after {len(data)} bytes of the answer")
        data += chunk
    head, body = data.split(b"\r\n\r\n", 1)
    lines = head.decode("latin-1").split("\r\n")
    headers = {name.strip().lower(): value.strip() for name, value in (line.split(":", 1) for line in lines[1:])}
    while len(body) < int(headers["content-length"]):
        chunk = connection.recv(65536)
        if not chunk:
            raise Lost("closed inside the answer's body")
        body += chunk
    return int(lines[0].split()[1]), headers.get("connection", "").lower() == "close", body


def _client(port: int, process, outcomes: list, stop: threading.Event) -> None:
    """Back-to-back requests on a keep-alive connection, reconnecting when the server closes it, until the server
    has exited and refused a connection; appends (monotonic time, outcome) for each request."""
    connection = None
    deadline = time.monotonic() + GUARD_SECONDS
    while time.monotonic() < deadline and not stop.is_set():
        if connection is None:
            try:
                connection = socket.create_connection(("127.0.0.1", port), timeout=30)
            except ConnectionRefusedError:
                outcomes.append((time.monotonic(), "refused"))
                if process.poll() is not None:
                    return
                time.sleep(0.02)
                continue
        try:
            connection.sendall(REQUEST)
            status, close, body = _answer(connection)
            outcomes.append((time.monotonic(), status, body[:300]))
        except (Lost, ConnectionResetError, BrokenPipeError, TimeoutError) as error:
            outcomes.append((time.monotonic(), "lost", repr(error)))
            close = True
        if close:
            connection.close()
            connection = None
    if connection is not None:
        connection.close()


@pytest.mark.parametrize("workers", ["1", "2"])
def test_sigterm_under_a_steady_stream_leaves_no_request_without_an_answer(workers):
    base, process = _start_server(ROTOR_WORKERS=workers, ROTOR_DRAIN_SECONDS="1")
    port = int(base.rsplit(":", 1)[1])
    outcomes: list[tuple] = []
    stop = threading.Event()
    clients = [threading.Thread(target=_client, args=(port, process, outcomes, stop)) for _ in range(CLIENTS)]
    try:
        for client in clients:
            client.start()
        deadline = time.monotonic() + GUARD_SECONDS
        while sum(1 for o in outcomes if o[1] == 200) < 100 and time.monotonic() < deadline:
            time.sleep(0.01)
        signalled = time.monotonic()
        process.send_signal(signal.SIGTERM)
        assert process.wait(GUARD_SECONDS) in (0, -signal.SIGTERM)
        for client in clients:
            client.join(GUARD_SECONDS)
    finally:
        stop.set()
        _stop(process)
    lost = [o for o in outcomes if o[1] == "lost"]
    assert lost == [], f"{len(lost)} of {len(outcomes)} requests lost: {lost[:5]}"
    kinds = {o[1] for o in outcomes}
    assert kinds <= {200, 503, "refused"}, [o for o in outcomes if o[1] not in (200, 503, "refused")][:5]
    after = [o for o in outcomes if o[0] > signalled]
    assert any(o[1] == 200 for o in after), "nothing was served during the drain"
    assert any(o[1] == "refused" for o in after), "the stream did not run until the server refused it"
    for outcome in after:
        if outcome[1] == 503:  # the stopping server's answer, a problem document saying so
            assert json.loads(outcome[2])["type"] == "/problems/shutting-down"
    assert b"Traceback" not in _output(process)


def test_a_request_still_running_at_the_end_of_the_graceful_timeout_is_answered_503():
    """The issue's case: such a request got a 500 (uvicorn's answer to a cancelled task). A heavy request of several
    seconds, sent during the drain, is still running when the 1 s graceful timeout ends."""
    base, process = _start_server(ROTOR_DRAIN_SECONDS="1", ROTOR_GRACEFUL_SHUTDOWN_SECONDS="1",
                                  ROTOR_MAX_WORK="100000000000", ROTOR_INLINE_WORK="0")
    slow = {"rotor": ROTOR, "weight": 50_000, "collective": [10.0 * i / 1999 for i in range(2000)],
            "method": "bemt", "stations": 40}  # about 6 s of CPU, measured; the cancellation comes after 2 to 3 s
    try:
        process.send_signal(signal.SIGTERM)
        answer = httpx.post(f"{base}/v1/autorotation", json=slow, timeout=GUARD_SECONDS)
        assert answer.status_code == 503, answer.text[:300]
        assert answer.headers["retry-after"] == "1" and answer.headers["connection"] == "close"
        problem = answer.json()
        assert problem["type"] == "/problems/shutting-down" and "stopped before the answer" in problem["detail"]
        assert process.wait(GUARD_SECONDS) in (0, -signal.SIGTERM)
    finally:
        _stop(process)
    assert b"Traceback" not in _output(process)
