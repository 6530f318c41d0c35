"""Pure ASGI middleware: request id, JSON access log, request metrics, body size and content type."""

from __future__ import annotations

import asyncio
import logging
import os
import re
import time
from dataclasses import dataclass

from starlette.requests import Request
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from ..errors import FieldProblem, problem_response
from .metrics import Metrics

logger = logging.getLogger("rotor_service.access")
_SAFE_REQUEST_ID = re.compile(r"^[A-Za-z0-9._:-]{1,128}$")
_BODY_METHODS = {"POST", "PUT", "PATCH"}


@dataclass
class Lifecycle:
    """Where the app is in its life: ``ready`` to serve (/readyz), or ``draining`` before shutdown, when every
    response asks the client to close its connection, then ``stopping``, when new requests are answered 503 (set by
    ``python -m service`` on SIGTERM: service/server.py)."""

    ready: bool = True
    draining: bool = False
    stopping: bool = False


class RequestContextMiddleware:
    """Assigns a request id, times the request, logs it as JSON and records the metrics.

    At shutdown it answers for the server: a request that starts once the server is stopping is answered 503, and
    one that the server cancels (the end of ``ROTOR_GRACEFUL_SHUTDOWN_SECONDS``) before its answer has started is
    answered 503 too, where uvicorn would send a bare 500."""

    def __init__(self, app: ASGIApp, metrics: Metrics, lifecycle: Lifecycle) -> None:
        self.app, self.metrics, self.lifecycle = app, metrics, lifecycle

    def _request_id(self, headers: list[tuple[bytes, bytes]]) -> str:
        """The client's X-Request-ID (the last one, if repeated) when it is safe to echo, else a new id."""
        incoming = None
        for name, value in headers:
            if name == b"x-request-id":
                incoming = value
        if incoming is not None and _SAFE_REQUEST_ID.match(text := incoming.decode("latin-1")):
            return text
        return os.urandom(16).hex()  # 128 bits from the OS, uuid4's randomness: no id reveals another or the volume

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        request_id = self._request_id(scope["headers"])
        scope.setdefault("state", {})["request_id"] = request_id
        status = 500
        start = time.perf_counter()

        started = False

        async def send_with_id(message: Message) -> None:
            nonlocal status, started
            if message["type"] == "http.response.start":
                status, started = message["status"], True
                headers = message.setdefault("headers", [])
                headers.append((b"x-request-id", request_id.encode()))
                if self.lifecycle.draining and not any(name == b"connection" for name, _ in headers):
                    headers.append((b"connection", b"close"))  # shutting down: the client closes after the answer
            await send(message)

        try:
            if self.lifecycle.stopping:
                await _stopping(scope, receive, send_with_id, "the server is shutting down: retry")
            else:
                await self.app(scope, receive, send_with_id)
        except asyncio.CancelledError:
            if started:
                raise
            asyncio.current_task().uncancel()  # answered, so the cancelled request ends here: no 500 from uvicorn
            await _stopping(scope, receive, send_with_id, "the server stopped before the answer was ready: retry")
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


async def _stopping(scope: Scope, receive: Receive, send: Send, reason: str) -> None:
    """503 with Retry-After, for a request the server will not answer because it is shutting down."""
    response = problem_response(Request(scope), 503, "Shutting down", reason, slug="shutting-down",
                                headers={"retry-after": "1"})  # and Connection: close, as every answer then
    await response(scope, receive, send)


def _is_json(content_type: bytes) -> bool:
    """Whether a Content-Type header names JSON (application/json or a +json type), parameters aside."""
    media_type = content_type.split(b";")[0].strip().lower()
    return media_type == b"application/json" or media_type.endswith(b"+json")


class BodyGuardMiddleware:
    """Refuses bodies over ``max_body_bytes`` (413), non-JSON bodies (415) and bodies that take longer than
    ``body_timeout_seconds`` to arrive (408), before any parsing.

    A body with a declared Content-Length and no Transfer-Encoding is judged by its headers first: the HTTP server
    delivers exactly that many bytes. Any other body (chunked, whose framing overrides a Content-Length, RFC 9112
    §6.3) is counted as it arrives. Either is read here, within the time limit (a client sending a byte a second
    holds no worker), and replayed to the app.
    """

    def __init__(self, app: ASGIApp, max_body_bytes: int, body_timeout_seconds: float = 30.0) -> None:
        self.app, self.max_body_bytes, self.body_timeout_seconds = app, max_body_bytes, body_timeout_seconds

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
        if declared is not None and int(declared) and not json_body:
            await self._not_json(scope, receive, send)
            return
        try:
            async with asyncio.timeout(self.body_timeout_seconds):  # one timer for the whole body
                body = await self._read(receive)
        except TimeoutError:
            await self._too_slow(scope, receive, send)
            return
        if body is None:  # the client went away
            return
        if len(body) > self.max_body_bytes:
            await self._too_large(scope, receive, send)
            return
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

    async def _read(self, receive: Receive) -> bytes | None:
        """The whole body, or its first bytes beyond ``max_body_bytes`` (then it is not read further), or None if
        the client disconnected."""
        chunks, size, more = [], 0, True
        while more and size <= self.max_body_bytes:
            message = await receive()
            if message["type"] == "http.disconnect":
                return None
            chunk = message.get("body", b"")
            size += len(chunk)
            chunks.append(chunk)
            more = message.get("more_body", False)
        return chunks[0] if len(chunks) == 1 else b"".join(chunks)

    async def _too_slow(self, scope: Scope, receive: Receive, send: Send) -> None:
        seconds = self.body_timeout_seconds
        await _refuse(scope, receive, send, 408, "Request timeout",
                      f"the request body did not arrive within {seconds:g} s", "request-timeout",
                      f"not received within {seconds:g} s", close=True)

    @staticmethod
    async def _not_json(scope: Scope, receive: Receive, send: Send) -> None:
        await _refuse(scope, receive, send, 415, "Unsupported media type", "send the request body as application/json",
                      "unsupported-media-type", "content type must be application/json")

    async def _too_large(self, scope: Scope, receive: Receive, send: Send) -> None:
        limit = self.max_body_bytes
        await _refuse(scope, receive, send, 413, "Request body too large", f"the request body exceeds {limit} bytes",
                      "body-too-large", f"larger than {limit} bytes", close=True)


async def _refuse(scope: Scope, receive: Receive, send: Send, status: int, title: str, detail: str, slug: str,
                  reason: str, *, close: bool = False) -> None:
    """Answer a request whose body the guard refuses: a problem document naming the body (and closing the
    connection when the rest of the body is not read)."""
    response = problem_response(Request(scope), status, title, detail, slug=slug,
                                errors=[FieldProblem(field="body", reason=reason)],
                                headers={"connection": "close"} if close else None)
    await response(scope, receive, send)
