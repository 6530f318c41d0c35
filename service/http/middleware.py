"""Pure ASGI middleware: request id, JSON access log, Prometheus metrics, body size and content type."""

from __future__ import annotations

import bisect
import itertools
import logging
import os
import random
import re
import time
from dataclasses import dataclass

from prometheus_client import CollectorRegistry
from prometheus_client import metrics as prometheus_metrics
from prometheus_client.core import CounterMetricFamily, HistogramMetricFamily
from starlette.requests import Request
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from ..errors import FieldProblem, problem_response

logger = logging.getLogger("rotor_service.access")
_SAFE_REQUEST_ID = re.compile(r"^[A-Za-z0-9._:-]{1,128}$")
_BODY_METHODS = {"POST", "PUT", "PATCH"}


@dataclass
class Lifecycle:
    """Where the app is in its life: ``ready`` to serve (/readyz), or ``draining`` before shutdown, when every
    response asks the client to close its connection (set by ``python -m service`` on SIGTERM)."""

    ready: bool = True
    draining: bool = False


class Metrics:
    """Request counts and latency histograms by method, route and status, in the app's own registry (no
    process-global state).

    The middleware records every request on the event loop into plain dicts; a collector turns them into
    Prometheus metric families when /metrics is scraped. (prometheus_client's own metric objects take a lock per
    increment, three per request.)"""

    BUCKETS = (0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 1, 2.5, 10)  # upper bounds [s]

    def __init__(self) -> None:
        self._counts: dict[tuple[str, str, str], int] = {}
        self._latency: dict[tuple[str, str], list[float]] = {}  # per bucket and +Inf: count; then the sum [s]
        self._created: dict[tuple, float] = {}  # when each label set was first seen (the _created series) [s]
        self.registry = CollectorRegistry()
        self.registry.register(self)

    def record(self, method: str, route: str, status: str, seconds: float) -> None:
        """Count the request and observe its latency [s]."""
        key = (method, route, status)
        count = self._counts.get(key)
        if count is None:
            self._created[key] = time.time()
        self._counts[key] = (count or 0) + 1
        histogram = self._latency.get(key[:2])
        if histogram is None:
            histogram = self._latency[key[:2]] = [0] * (len(self.BUCKETS) + 1) + [0.0]
            self._created[key[:2]] = time.time()
        histogram[bisect.bisect_left(self.BUCKETS, seconds)] += 1  # the first bucket with seconds <= bound
        histogram[-1] += seconds

    def collect(self):
        """The metric families, for the registry (prometheus_client's Collector protocol)."""
        requests = CounterMetricFamily(
            "rotor_http_requests", "HTTP requests answered", labels=["method", "route", "status"]
        )
        created = getattr(prometheus_metrics, "_use_created", True)  # as prometheus_client's own metrics decide:
        # PROMETHEUS_DISABLE_CREATED_SERIES, or disable_created_metrics()
        for labels, count in list(self._counts.items()):
            requests.add_metric(labels, count, created=self._created[labels] if created else None)
        latency = HistogramMetricFamily(
            "rotor_http_request_duration_seconds", "Time to answer a request [s]", labels=["method", "route"]
        )
        bounds = [*(str(float(b)) for b in self.BUCKETS), "+Inf"]
        for labels, histogram in list(self._latency.items()):
            cumulative = list(itertools.accumulate(histogram[:-1]))
            latency.add_metric(labels, list(zip(bounds, cumulative, strict=True)), histogram[-1])
            if created:
                latency.add_sample(f"{latency.name}_created", dict(zip(("method", "route"), labels, strict=True)),
                                   self._created[labels])
        return [requests, latency]


class RequestContextMiddleware:
    """Assigns a request id, times the request, logs it as JSON and records the metrics."""

    def __init__(self, app: ASGIApp, metrics: Metrics, lifecycle: Lifecycle) -> None:
        self.app, self.metrics, self.lifecycle = app, metrics, lifecycle
        # Request ids: 128 random bits each, from a generator seeded by the OS (os.urandom per request is a system
        # call; uuid4 makes one). Not secrets, and not sequential: they do not reveal the request volume.
        self._ids = random.Random(os.urandom(32))

    def _request_id(self, headers: list[tuple[bytes, bytes]]) -> str:
        """The client's X-Request-ID (the last one, if repeated) when it is safe to echo, else a new id."""
        incoming = None
        for name, value in headers:
            if name == b"x-request-id":
                incoming = value
        if incoming is not None and _SAFE_REQUEST_ID.match(text := incoming.decode("latin-1")):
            return text
        return f"{self._ids.getrandbits(128):032x}"

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        request_id = self._request_id(scope["headers"])
        scope.setdefault("state", {})["request_id"] = request_id
        status = 500
        start = time.perf_counter()

        async def send_with_id(message: Message) -> None:
            nonlocal status
            if message["type"] == "http.response.start":
                status = message["status"]
                headers = message.setdefault("headers", [])
                headers.append((b"x-request-id", request_id.encode()))
                if self.lifecycle.draining:  # shutting down: let the client close this connection after the answer
                    headers.append((b"connection", b"close"))
            await send(message)

        try:
            await self.app(scope, receive, send_with_id)
        finally:
            elapsed = time.perf_counter() - start
            route = getattr(scope.get("route"), "path", None) or "unmatched"
            self.metrics.record(scope["method"], route, str(status), elapsed)
            if logger.isEnabledFor(logging.INFO):
                logger.info(
                    "request",
                    extra={
                        "request_id": request_id,
                        "method": scope["method"],
                        "path": scope["path"],
                        "status": status,
                        "duration_ms": round(elapsed * 1e3, 3),
                    },
                )


def _is_json(content_type: bytes) -> bool:
    """Whether a Content-Type header names JSON (application/json or a +json type), parameters aside."""
    media_type = content_type.split(b";")[0].strip().lower()
    return media_type == b"application/json" or media_type.endswith(b"+json")


class BodyGuardMiddleware:
    """Refuses bodies over ``max_body_bytes`` (413) and non-JSON bodies (415) before any parsing.

    A body with a declared Content-Length and no Transfer-Encoding is judged by its headers: the HTTP server
    delivers exactly that many bytes. Any other body (chunked, whose framing overrides a Content-Length, RFC 9112
    §6.3) is counted as it arrives, buffered up to ``max_body_bytes`` and replayed to the app.
    """

    def __init__(self, app: ASGIApp, max_body_bytes: int) -> None:
        self.app, self.max_body_bytes = app, max_body_bytes

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http" or scope["method"] not in _BODY_METHODS:
            await self.app(scope, receive, send)
            return
        headers = dict(scope["headers"])
        declared = None if b"transfer-encoding" in headers else headers.get(b"content-length")  # RFC 9112 §6.3
        if declared is not None and (not declared.isdigit() or int(declared) > self.max_body_bytes):
            await self._too_large(scope, receive, send)
            return
        json_body = _is_json(headers.get(b"content-type", b""))
        if declared is not None:
            if int(declared) and not json_body:
                await self._not_json(scope, receive, send)
                return
            await self.app(scope, receive, send)
            return
        chunks, size, more = [], 0, True
        while more:
            message = await receive()
            if message["type"] == "http.disconnect":
                return
            chunk = message.get("body", b"")
            size += len(chunk)
            if size > self.max_body_bytes:
                await self._too_large(scope, receive, send)
                return
            chunks.append(chunk)
            more = message.get("more_body", False)
        body = b"".join(chunks)
        if body and not json_body:
            await self._not_json(scope, receive, send)
            return
        replayed = False

        async def replay() -> Message:
            nonlocal replayed
            if replayed:
                return await receive()
            replayed = True
            return {"type": "http.request", "body": body, "more_body": False}

        await self.app(scope, replay, send)

    @staticmethod
    async def _not_json(scope: Scope, receive: Receive, send: Send) -> None:
        response = problem_response(
            Request(scope),
            415,
            "Unsupported media type",
            "send the request body as application/json",
            slug="unsupported-media-type",
            errors=[FieldProblem(field="body", reason="content type must be application/json")],
        )
        await response(scope, receive, send)

    async def _too_large(self, scope: Scope, receive: Receive, send: Send) -> None:
        response = problem_response(
            Request(scope),
            413,
            "Request body too large",
            f"the request body exceeds {self.max_body_bytes} bytes",
            slug="body-too-large",
            errors=[FieldProblem(field="body", reason=f"larger than {self.max_body_bytes} bytes")],
            headers={"connection": "close"},
        )
        await response(scope, receive, send)
