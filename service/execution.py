"""Where a request's work runs: inline on the event loop when its estimated cost is small, else in a worker process.

:func:`answer` takes the request's :class:`~service.cost.Cost` (estimated before any work) and a function that builds
the whole answer from the request's plain inputs (the validated body, flags). A cost over ``ROTOR_MAX_WORK`` is a 422
at once. A cost up to ``ROTOR_INLINE_WORK`` runs inline, as any small request. A larger one runs in a process of a
pool of ``ROTOR_HEAVY_WORKERS`` (``pebble``), which parses the airfoil tables, solves, builds the answer and
serialises it to JSON, so the event loop only passes bytes: numpy keeps the GIL in most of this work, and worker
threads stalled a /livez probe for seconds.

Bounds: at most ``ROTOR_HEAVY_WORKERS`` heavy requests run at once and ``ROTOR_HEAVY_QUEUE`` wait; beyond, a 503 with
``Retry-After`` (the estimated seconds of the work admitted, per worker). Each worker may grow by at most
``ROTOR_HEAVY_MEMORY_BYTES`` over its idle size (an address-space limit: a request needing more is a 503), returns
freed memory to the system after every request (``malloc_trim``) and is replaced after :data:`TASKS_PER_WORKER`
requests. A client that disconnects, a request still running after ``ROTOR_HEAVY_TIMEOUT_SECONDS`` and a server
that cancels the request at shutdown stop the worker (it is terminated and replaced), so no work outlives its
request. Workers are forked from a process that has imported the service once (multiprocessing's forkserver), so
starting one costs milliseconds; like every forkserver user, a program that serves the app must guard its main
module (``if __name__ == "__main__":``), as ``python -m service`` does.
"""

from __future__ import annotations

import asyncio
import atexit
import concurrent.futures
import logging
import math
import multiprocessing
import os
import sys
import threading
import warnings
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import pebble
from fastapi import Request, Response
from pydantic import BaseModel
from starlette.concurrency import run_in_threadpool

from . import worker
from .config import Settings, settings_of
from .cost import Cost, check
from .errors import problem_response
from .rotor_cache import rotors_of
from .worker import Failure

LOG = logging.getLogger("rotor_service.execution")
#: Requests a worker runs before it is replaced (a bound on heap fragmentation).
TASKS_PER_WORKER = 32
#: The longest the first worker of a pool may take to start [s] (the forkserver imports the service first).
START_SECONDS = 60
#: How often a heavy request checks that its client is still connected [s].
DISCONNECT_POLL_SECONDS = 0.1
#: The status nginx logs for a client that closed its connection before the answer (the client sees nothing).
CLIENT_CLOSED = 499


async def answer(request: Request, cost: Cost, function: Callable[..., BaseModel], *args: Any) -> BaseModel | Response:
    """``function(*args, rotors=...)``, the request's answer (a response model), after refusing a ``cost`` over
    ``ROTOR_MAX_WORK``: inline with the app's rotor cache when the cost is small, else in a worker process (with the
    worker's own cache) as the JSON response. ``function`` must be a module-level function and ``args`` plain
    picklable values."""
    settings = settings_of(request)
    check(settings.max_work, cost)
    if cost.total <= settings.inline_work:
        return function(*args, rotors=rotors_of(request))
    return await heavy_work(settings).run(request, cost, function, args)


def start_workers(settings: Settings) -> None:
    """Start the heavy-request workers in the background (a server calls it at start-up, so its first heavy
    request does not wait for them)."""
    threading.Thread(target=heavy_work(settings).start, name="heavy-work", daemon=True).start()


async def compute(settings: Settings, points: int, function: Callable[..., Any], *args: Any, **kwargs: Any) -> Any:
    """Call the engine; a sweep longer than ``settings.large_sweep_points`` runs in a worker thread. For the routers
    that do not yet estimate their cost (a worker thread keeps the event loop responsive only where numpy releases
    the GIL); the others call :func:`answer`."""
    if points > settings.large_sweep_points:
        return await run_in_threadpool(function, *args, **kwargs)
    return function(*args, **kwargs)


# --- the pool of worker processes ----------------------------------------------------------------------------------


@dataclass(frozen=True)
class _PoolSettings:
    workers: int
    queue: int
    memory_bytes: int
    timeout: float
    rotor_cache_entries: int
    rotor_cache_bytes: int

    @classmethod
    def of(cls, settings: Settings) -> _PoolSettings:
        return cls(settings.heavy_workers, settings.heavy_queue, settings.heavy_memory_bytes,
                   settings.heavy_timeout_seconds, settings.rotor_cache_entries, settings.rotor_cache_bytes)


_pools: dict[_PoolSettings, HeavyWork] = {}
_pools_lock = threading.Lock()


def heavy_work(settings: Settings) -> HeavyWork:
    """The process's heavy-work pool for these settings (one per process for the apps that share them)."""
    key = _PoolSettings.of(settings)
    with _pools_lock:
        if key not in _pools:
            _pools[key] = HeavyWork(key)
        return _pools[key]


@atexit.register
def stop_pools() -> None:
    """Stop every pool's workers (at exit, and in tests)."""
    with _pools_lock:
        pools = list(_pools.values())
        _pools.clear()
    for pool in pools:
        pool.stop()


class HeavyWork:
    """Admission, execution and cancellation of heavy requests on one pool of worker processes (started on the
    first heavy request)."""

    def __init__(self, settings: _PoolSettings) -> None:
        self.settings = settings
        self.admitted: list[Cost] = []  # running and waiting (only the event loop's thread touches it)
        self._pool: pebble.ProcessPool | None = None
        self._started = False
        self._broken = False  # the workers failed to start once: do not pay for another try on every request
        self._lock = threading.Lock()

    @property
    def capacity(self) -> int:
        return self.settings.workers + self.settings.queue

    def retry_after(self) -> int:
        """Seconds until a worker is likely free: the admitted work's estimate, per worker (at least 1)."""
        return max(1, math.ceil(sum(cost.seconds for cost in self.admitted) / self.settings.workers))

    async def run(self, request: Request, cost: Cost, function: Callable[..., Any], args: tuple) -> Response:
        if len(self.admitted) >= self.capacity:
            return _busy(request, self.retry_after())
        self.admitted.append(cost)
        try:
            try:
                pool = self._pool if self._running() else await asyncio.to_thread(self.start)
            except RuntimeError:
                return await _in_a_thread(request, function, args)
            job = (function, args, list(warnings.filters))
            outcome = await _outcome(request, pool.schedule(worker.perform, job, timeout=self.settings.timeout or None))
        finally:
            self.admitted.remove(cost)
        if outcome is None:
            return _closed(request)
        if isinstance(outcome, Failure):
            return _failed(request, outcome, self.settings)
        return Response(outcome, media_type="application/json")

    def _running(self) -> bool:
        """Whether the pool has started and still runs (pebble's own check would start a new pool inline)."""
        return self._started and self._pool is not None and self._pool.active

    def start(self) -> pebble.ProcessPool:
        """The running pool, started if need be. Blocking (call it off the event loop): the forkserver's first start
        imports the service (about a second), then every worker is forked and set up. The start runs in a thread of
        its own at the workers' lower priority, which the forkserver and the pool's threads inherit, so it does not
        compete with the event loop for a core."""
        with self._lock:
            if not self._running() and not self._broken:
                starter = threading.Thread(target=self._create, name="heavy-work-start")
                starter.start()
                starter.join()
            if not self._running():
                if not self._broken:
                    LOG.error("the heavy-request workers did not start (is the serving program's main module "
                              "importable and guarded by `if __name__ == '__main__':`?): heavy requests run in "
                              "threads of the server instead")
                self._broken = True
                raise RuntimeError("the heavy-request workers did not start")
            return self._pool

    def _create(self) -> None:
        if not _main_module_importable():
            return
        os.nice(worker.NICENESS)  # this thread only (Linux), and what it starts
        context = multiprocessing.get_context("forkserver")
        context.set_forkserver_preload(["service.main", "service.worker"])  # the service loaded, once
        self._pool = pebble.ProcessPool(
            self.settings.workers, TASKS_PER_WORKER, worker.start,
            (self.settings.memory_bytes, self.settings.rotor_cache_entries, self.settings.rotor_cache_bytes),
            context=context,
        )
        try:
            self._pool.schedule(worker.release_memory).result(timeout=START_SECONDS)  # a worker is up
        except Exception:  # noqa: BLE001 - any reason the first worker died: logged, the pool stopped
            LOG.exception("the first heavy-request worker did not start")
            self._pool.stop()
            return
        self._started = True

    def stop(self) -> None:
        with self._lock:
            pool, self._pool, self._started = self._pool, None, False
        if pool is not None:
            pool.stop()
            pool.join(timeout=10)


def _main_module_importable() -> bool:
    """Whether a forkserver's workers can set up the main module as multiprocessing does: by its file, so a program
    read from standard input or run with ``-c`` cannot start them (an interactive session can)."""
    path = getattr(sys.modules["__main__"], "__file__", None)
    return path is None or os.path.isfile(path)


async def _outcome(request: Request, future: concurrent.futures.Future) -> bytes | Failure | None:
    """The worker's answer, or None when the client disconnected first (the worker is then stopped)."""
    waiting = asyncio.wrap_future(future)
    try:
        while True:
            done, _ = await asyncio.wait({waiting}, timeout=DISCONNECT_POLL_SECONDS)
            if done:
                break
            if await request.is_disconnected():
                future.cancel()
                return None
    except asyncio.CancelledError:  # the server cancels the request (shutdown): stop its worker too
        future.cancel()
        raise
    try:
        return waiting.result()
    except BaseException as error:  # noqa: BLE001 - the pool's own errors: a time limit, a worker that died
        return Failure.of(error)


async def _in_a_thread(request: Request, function: Callable[..., Any], args: tuple) -> BaseModel:
    """The degraded mode when the workers cannot start (a program that serves the app from an unguarded or
    unnamed main module, which the forkserver cannot import): the request in a thread of the server, with an
    error in the log. It is answered, but numpy holds the GIL for much of it: the event loop may be slowed."""
    return await run_in_threadpool(function, *args, rotors=rotors_of(request))


def _busy(request: Request, retry_after: int) -> Response:
    reason = "every heavy-request worker is busy and the queue is full: retry later"
    headers = {"Retry-After": str(retry_after)}
    return problem_response(request, 503, "Service busy", reason, slug="busy", headers=headers)


def _closed(request: Request) -> Response:
    reason = "the client closed the connection before the answer: the work was stopped"
    return problem_response(request, CLIENT_CLOSED, "Client closed request", reason, slug="client-closed")


def _failed(request: Request, failure: Failure, settings: _PoolSettings) -> Response:
    """The answer to a failed heavy request: 503 when the pool stopped it (time limit, memory limit, a worker that
    died), else the error raised again, for the app's handlers to answer as they would inline."""
    kind = failure.kind
    if issubclass(kind, TimeoutError):
        reason = f"the analysis ran longer than {settings.timeout:g} s (ROTOR_HEAVY_TIMEOUT_SECONDS): stopped"
        return problem_response(request, 503, "Analysis too long", reason, slug="too-long")
    if issubclass(kind, MemoryError):
        reason = (f"the analysis needed more than the {settings.memory_bytes} bytes a worker may add "
                  "(ROTOR_HEAVY_MEMORY_BYTES)")
        return problem_response(request, 503, "Insufficient memory", reason, slug="insufficient-memory")
    if issubclass(kind, pebble.ProcessExpired | concurrent.futures.CancelledError | asyncio.CancelledError):
        reason = "the worker running the analysis stopped; retry later"
        return problem_response(request, 503, "Worker stopped", reason, slug="worker-stopped",
                                headers={"Retry-After": "1"})
    raise failure.rebuilt()
