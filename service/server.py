"""The production server: uvicorn with httptools and uvloop, bounded connections, slow-client timeouts, and a shutdown
that leaves no request without an answer, in one process or in each of ``ROTOR_WORKERS``.

Shutdown, on the first SIGTERM or SIGINT (:class:`DrainingServer`):

1. **Drain** (``ROTOR_DRAIN_SECONDS``): /readyz answers 503 and every response carries ``Connection: close``, while
   requests are served as before, so a load balancer has time to stop sending and keep-alive clients reconnect
   elsewhere.
2. **Stop accepting** (at most :data:`SETTLE_SECONDS`): new requests are answered 503 with ``Retry-After``; on Linux a
   socket filter makes the listening socket drop new connection attempts (SYNs), so the client's TCP retries and
   then finds the port closed (ECONNREFUSED: nothing sent, safe to retry), while connections the kernel has already
   accepted are still taken and answered. The server waits until the accept queue is empty and every connection it
   took has sent its request's headers (or the settle time has passed), so closing the listening socket resets none.
3. **Graceful stop** (``ROTOR_GRACEFUL_SHUTDOWN_SECONDS``): uvicorn closes the idle connections and waits for the
   requests still running; those still running at the end are cancelled and answered 503
   (:class:`~service.http.middleware.RequestContextMiddleware`).

A second signal skips the rest of the drain. What is not covered: a client that reuses a keep-alive connection left
idle since before the drain, at the instant the server closes it (HTTP/1.1's own race, RFC 9112 §9.6; such a
request never reached the application, and clients retry it), and a connection held open without a request for
longer than the settle time.

Slow clients: a connection must deliver each request's headers within ``ROTOR_HEADER_TIMEOUT_SECONDS`` of its first
byte (or of the connection's opening) and is closed otherwise (:class:`ServiceHttpProtocol`); a body must arrive
within ``ROTOR_BODY_TIMEOUT_SECONDS`` (408, :class:`~service.http.middleware.BodyGuardMiddleware`); an idle
keep-alive connection is closed after ``ROTOR_KEEP_ALIVE_SECONDS``; beyond ``ROTOR_LIMIT_CONCURRENCY`` open
connections or running requests, uvicorn answers 503.
"""

from __future__ import annotations

import asyncio
import contextlib
import ctypes
import functools
import logging
import os
import select
import socket
import sys
import threading
import time
from collections.abc import Iterator

import uvicorn
from uvicorn.protocols.http.httptools_impl import HttpToolsProtocol
from uvicorn.supervisors import multiprocess

from .config import Settings, get_settings
from .http.metrics import multiprocess_directory

logger = logging.getLogger("rotor_service.server")

#: Longest wait, after the drain, for accepted connections to send their requests before the listening socket
#: closes [s] (part of the termination grace period: deploy/deployment.yaml).
SETTLE_SECONDS = 1.0
#: The shortest such wait [s]: connection handshakes under way when new ones are refused complete within it.
HANDSHAKE_SECONDS = 0.05
_SO_ATTACH_FILTER = 26  # linux/asm-generic/socket.h
#: Classic BPF on a listening TCP socket (the data starts at the TCP header): drop a segment whose flags byte has
#: SYN without ACK (a new connection attempt), keep every other one (handshakes under way complete).
_DROP_SYN = ((0x30, 0, 0, 13),            # ldb [13]          TCP flags
             (0x54, 0, 0, 0x12),          # and #(SYN|ACK)
             (0x15, 0, 1, 0x02),          # jeq #SYN, drop, keep
             (0x06, 0, 0, 0),             # drop: ret #0
             (0x06, 0, 0, 0xFFFFFFFF))    # keep: ret #-1


class ServiceHttpProtocol(HttpToolsProtocol):
    """uvicorn's httptools protocol with a header read timeout, and the request state the shutdown waits on.

    uvicorn arms its keep-alive timer only after a response, and disarms it at the next byte, so a connection that
    sends nothing, or its headers a byte at a time, is otherwise never closed."""

    def __init__(self, *args, header_timeout: float, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self.header_timeout = header_timeout
        self.header_timer: asyncio.TimerHandle | None = None
        self.requests_begun = 0
        self.reading_headers = False

    def receiving_request(self) -> bool:
        """Whether the connection has sent no request yet, or is part-way through a request's headers."""
        return self.requests_begun == 0 or self.reading_headers

    def _arm(self) -> None:
        self._disarm()
        self.header_timer = self.loop.call_later(self.header_timeout, self._headers_too_slow)

    def _disarm(self) -> None:
        if self.header_timer is not None:
            self.header_timer.cancel()
            self.header_timer = None

    def _headers_too_slow(self) -> None:
        self.header_timer = None
        if not self.transport.is_closing():
            logger.info("closed a connection that sent no complete request headers in %g s", self.header_timeout)
            self.transport.close()

    def connection_made(self, transport: asyncio.Transport) -> None:  # type: ignore[override]
        super().connection_made(transport)
        self._arm()

    def connection_lost(self, exc: Exception | None) -> None:
        self._disarm()
        super().connection_lost(exc)

    def on_message_begin(self) -> None:
        super().on_message_begin()
        self.requests_begun += 1
        self.reading_headers = True
        if self.requests_begun > 1:  # the first request's time runs from the connection's opening
            self._arm()

    def on_headers_complete(self) -> None:
        self._disarm()
        self.reading_headers = False
        super().on_headers_complete()


class DrainingServer(uvicorn.Server):
    """A uvicorn server whose first exit signal drains the app, then refuses new connections without resetting the
    ones already accepted, before uvicorn's graceful shutdown (the module's docstring). The app's
    :class:`~service.http.middleware.Lifecycle` comes from its lifespan state (``create_app``'s lifespan puts it
    there), so the same class serves one process and each worker of several."""

    def __init__(self, config: uvicorn.Config, drain_seconds: float) -> None:
        super().__init__(config)
        self.drain_seconds = drain_seconds
        self._drain_timer: threading.Timer | None = None

    def _lifecycle(self):
        return getattr(getattr(self, "lifespan", None), "state", {}).get("lifecycle")

    def handle_exit(self, sig, frame) -> None:
        if self._drain_timer is not None or self.drain_seconds <= 0:
            if self._drain_timer is not None:
                self._drain_timer.cancel()  # a second signal: stop now
            super().handle_exit(sig, frame)
            return
        # A worker still starting drains too: the workers share one listening socket, and one that stopped
        # accepting early would refuse connections for the others (refuse_new_connections).
        self._drain_timer = threading.Timer(self.drain_seconds, super().handle_exit, (sig, frame))
        self._drain_timer.daemon = True
        self._drain_timer.start()
        self._mark_draining()

    def _mark_draining(self) -> None:
        lifecycle = self._lifecycle()
        if lifecycle is not None:
            lifecycle.ready = False
            lifecycle.draining = True

    async def startup(self, sockets: list[socket.socket] | None = None) -> None:
        await super().startup(sockets)
        if self._drain_timer is not None:  # the signal came while the app was starting
            self._mark_draining()

    async def shutdown(self, sockets: list[socket.socket] | None = None) -> None:
        lifecycle = self._lifecycle()
        if lifecycle is not None:
            lifecycle.ready, lifecycle.draining, lifecycle.stopping = False, True, True
        await self._settle(sockets)
        await super().shutdown(sockets)

    async def _settle(self, sockets: list[socket.socket] | None) -> None:
        """Refuse new connections, then wait (at most :data:`SETTLE_SECONDS`) until the kernel's accept queue is
        empty and every accepted connection has sent its request's headers."""
        descriptors = sorted({sock.fileno() for server in getattr(self, "servers", []) for sock in server.sockets}
                             | {sock.fileno() for sock in sockets or []})
        for descriptor in descriptors:
            refuse_new_connections(descriptor)
        began = time.monotonic()
        await asyncio.sleep(HANDSHAKE_SECONDS)
        while time.monotonic() - began < SETTLE_SECONDS and (
                _pending_connections(descriptors)
                or any(getattr(c, "receiving_request", lambda: False)() for c in self.server_state.connections)):
            await asyncio.sleep(0.01)


def refuse_new_connections(descriptor: int) -> bool:
    """Make the listening socket ``descriptor`` drop new connection attempts (Linux; elsewhere nothing is done and
    False is returned). Connections already accepted by the kernel, or whose handshake is under way, are kept."""
    if not sys.platform.startswith("linux"):
        return False
    program = (_SockFilter * len(_DROP_SYN))(*(_SockFilter(*instruction) for instruction in _DROP_SYN))
    header = _SockFprog(len(_DROP_SYN), ctypes.cast(program, ctypes.POINTER(_SockFilter)))
    listener = socket.socket(fileno=os.dup(descriptor))  # the same socket: the filter applies to every worker's copy
    try:
        listener.setsockopt(socket.SOL_SOCKET, _SO_ATTACH_FILTER, bytes(header))  # the kernel copies the program
    except OSError as error:
        logger.warning("could not filter new connections on the listening socket: %s", error)
        return False
    finally:
        listener.close()
    return True


class _SockFilter(ctypes.Structure):  # struct sock_filter, linux/filter.h
    _fields_ = [("code", ctypes.c_uint16), ("jt", ctypes.c_uint8), ("jf", ctypes.c_uint8), ("k", ctypes.c_uint32)]


class _SockFprog(ctypes.Structure):  # struct sock_fprog
    _fields_ = [("len", ctypes.c_uint16), ("filter", ctypes.POINTER(_SockFilter))]


def _pending_connections(descriptors: list[int]) -> bool:
    """Whether a listening socket has connections in its accept queue (it polls readable)."""
    if not descriptors:
        return False
    readable, _, _ = select.select(descriptors, [], [], 0)
    return bool(readable)


# --- serving ---------------------------------------------------------------------------------------------------


def uvicorn_config(settings: Settings, app) -> uvicorn.Config:
    """The uvicorn configuration the service runs with (``app``: the app, or ``"module:factory"`` for workers)."""
    return uvicorn.Config(
        app,
        factory=isinstance(app, str),
        host=settings.host,
        port=settings.port,
        workers=settings.workers,
        loop="auto",  # uvloop where it is installed (uvicorn[standard]; not on Windows), else asyncio
        http=functools.partial(ServiceHttpProtocol, header_timeout=settings.header_timeout_seconds),
        log_level=settings.log_level.lower(),
        access_log=False,  # the app logs every request as JSON with its request id
        timeout_keep_alive=settings.keep_alive_seconds,
        timeout_graceful_shutdown=settings.graceful_shutdown_seconds,
        limit_concurrency=settings.limit_concurrency,
    )


class _WorkerProcess(multiprocess.Process):
    """uvicorn's worker process, running a :class:`DrainingServer` (uvicorn's own would stop without a drain); the
    worker reads its settings from the environment, as its app does."""

    @property
    def server(self) -> uvicorn.Server:
        if self._server is None:
            self._server = DrainingServer(self.config, get_settings().drain_seconds)
        return self._server


@contextlib.contextmanager
def _draining_workers() -> Iterator[None]:
    """uvicorn's supervisor (``Multiprocess``) makes, and remakes, its workers from its module's ``Process``: for
    the supervisor's run, that class is :class:`_WorkerProcess`, which differs only in the server it runs."""
    original, multiprocess.Process = multiprocess.Process, _WorkerProcess
    try:
        yield
    finally:
        multiprocess.Process = original


def serve(settings: Settings) -> None:
    """Serve the app until a signal stops it, in one process or, with ``ROTOR_WORKERS`` above 1, in that many
    worker processes under uvicorn's supervisor (their metrics added up in a multiprocess directory)."""
    if settings.workers == 1:
        from .main import create_app

        DrainingServer(uvicorn_config(settings, create_app(settings)), settings.drain_seconds).run()
        return
    with multiprocess_directory(), _draining_workers():
        config = uvicorn_config(settings, "service.main:create_app")
        multiprocess.Multiprocess(config, sockets=[config.bind_socket()]).run()
