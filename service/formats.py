"""Answers in the formats people use, and the query string checked: a pure ASGI middleware.

- ``Accept`` is negotiated per route (RFC 9110 §12.5.1, q-values and wildcards): JSON, and ``text/csv`` on every
  analysis (:mod:`service.tables`), ``image/svg+xml`` and ``image/png`` on those with a picture
  (:mod:`service.plots`). The app always answers JSON; a 200 is then rendered into the format asked for, while
  errors pass through as problem+json. An ``Accept`` that allows none of a route's formats is a 406 naming them.
- A query parameter the route does not take is a 422 naming it, with "did you mean" for a close match
  (``?unit=us``). A route's parameters are those FastAPI documents, read from the routes at start-up (the
  OpenAPI document takes seconds to build); ``table`` (CSV only) picks a block of lists instead of the points.

The default (no query string, and ``Accept`` absent, ``*/*`` or ``application/json``) costs one scan of the
request headers. Routes with path parameters, or that do not answer JSON (/metrics), are passed through.
"""

from __future__ import annotations

import difflib
import json
from dataclasses import dataclass
from functools import lru_cache
from typing import Any
from urllib.parse import parse_qsl, urlencode

import anyio.to_thread
from fastapi import params
from fastapi.dependencies.utils import get_flat_params
from fastapi.responses import JSONResponse
from fastapi.routing import APIRoute
from pydantic import BaseModel
from starlette.requests import Request
from starlette.routing import BaseRoute
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from . import plots, tables
from .errors import PROBLEM_JSON, FieldProblem, problem_response
from .http.routing import route_path

JSON, CSV = "application/json", "text/csv"
SVG, PNG = plots.SVG, plots.PNG
#: Content-Type of each rendered format.
CONTENT_TYPES = {CSV: b"text/csv; charset=utf-8; header=present", SVG: b"image/svg+xml", PNG: b"image/png"}
#: Analyses whose answer is a document rather than results per operating point: no CSV.
NOT_TABULAR = frozenset({"/v1/airfoils/parse"})
#: The query parameter of the CSV format: which block of lists to give instead of the points.
TABLE = "table"
_JSON_ACCEPTS = frozenset({b"*/*", b"application/json"})


@dataclass(frozen=True)
class Endpoint:
    """What one route takes and gives: its query parameters, its formats (JSON first) and its answer model."""

    path: str
    query: frozenset[str]
    media_types: tuple[str, ...]
    model: type[BaseModel] | None
    tables: tuple[str, ...]


def endpoints(routes: list[BaseRoute]) -> dict[tuple[str, str], Endpoint]:
    """(method, path) → :class:`Endpoint` of every documented JSON route without path parameters."""
    found = {}
    for route in routes:
        response_class = getattr(route, "response_class", None)
        response_class = getattr(response_class, "value", response_class)  # FastAPI's DefaultPlaceholder
        if (not isinstance(route, APIRoute) or not route.include_in_schema or route.param_convertors
                or not issubclass(response_class, JSONResponse)):
            continue
        query = frozenset(f.alias for f in get_flat_params(route.dependant) if isinstance(f.field_info, params.Query))
        model = route.response_model if isinstance(route.response_model, type) else None
        tabular = route.path.startswith("/v1/") and route.path not in NOT_TABULAR and model is not None
        media_types = (JSON,) + ((CSV,) if tabular else ()) + ((SVG, PNG) if route.path in plots.MODULES else ())
        shown = tables.shape_of(model).tables if tabular else ()
        for method in route.methods:
            found[method, route.path] = Endpoint(route.path, query, media_types, model, shown)
    return found


def _media_ranges(accept: str) -> list[tuple[str, float]]:
    """An Accept header's media ranges with their q-values (parameters other than q ignored)."""
    ranges = []
    for item in accept.split(","):
        media, *parameters = (part.strip() for part in item.split(";"))
        if not media:
            continue
        quality = 1.0
        for parameter in parameters:
            name, _, value = parameter.partition("=")
            if name.strip().lower() == "q":
                try:
                    quality = float(value)
                except ValueError:
                    quality = 0.0
        ranges.append((media.lower(), quality))
    return ranges


def _quality(media_type: str, ranges: list[tuple[str, float]]) -> float:
    """The q-value the most specific matching range gives ``media_type`` (0 when none matches)."""
    kind = media_type.split("/")[0] + "/*"
    for candidate in (media_type, kind, "*/*"):
        qualities = [quality for media, quality in ranges if media == candidate]
        if qualities:
            return max(qualities)
    return 0.0


@lru_cache(maxsize=512)
def negotiate(accept: bytes, offered: tuple[str, ...]) -> str | None:
    """The offered media type the Accept header prefers (the first offered on a tie), or None (a 406)."""
    ranges = _media_ranges(accept.decode("latin-1"))
    if not ranges:  # an empty Accept: anything
        return offered[0]
    best, best_quality = None, 0.0
    for media_type in offered:
        if (quality := _quality(media_type, ranges)) > best_quality:
            best, best_quality = media_type, quality
    return best


def _query_problems(query: list[tuple[str, str]], endpoint: Endpoint, media_type: str) -> list[FieldProblem]:
    """The query parameters ``endpoint`` does not take in ``media_type``, each with what it does take."""
    known = endpoint.query | ({TABLE} if media_type == CSV and endpoint.tables else set())
    problems = []
    for name, value in query:
        if name == TABLE and endpoint.tables and media_type != CSV:
            problems.append(FieldProblem(field=name, reason="selects a CSV table: send it with Accept: text/csv"))
        elif name == TABLE and name in known and value not in endpoint.tables:
            problems.append(FieldProblem(field=name, reason=f"one of: {', '.join(endpoint.tables)}"))
        elif name not in known:
            problems.append(FieldProblem(field=name, reason=_unknown(name, known)))
    return problems


def _unknown(name: str, known: frozenset[str]) -> str:
    close = difflib.get_close_matches(name, sorted(known), n=1)
    if close:
        return f"unknown query parameter: did you mean `{close[0]}`?"
    if known:
        return "unknown query parameter; this endpoint takes " + ", ".join(f"`{k}`" for k in sorted(known))
    return "unknown query parameter; this endpoint takes none"


class _Held:
    """A ``send`` that passes any answer but a 200 through, and holds a 200's body for rendering."""

    def __init__(self, send: Send) -> None:
        self.forward, self.start, self.chunks = send, None, []

    @property
    def held(self) -> bool:
        return self.start is not None and self.start["status"] == 200

    async def send(self, message: Message) -> None:
        if message["type"] == "http.response.start":
            self.start = message
            if not self.held:
                await self.forward(message)
        elif message["type"] == "http.response.body" and self.held:
            self.chunks.append(message.get("body", b""))
        else:
            await self.forward(message)


class FormatMiddleware:
    """Negotiates the answer's format, renders CSV and plots from the JSON answer, refuses unknown query
    parameters (see the module docstring)."""

    def __init__(self, app: ASGIApp, routes: list[BaseRoute]) -> None:
        self.app, self.endpoints = app, endpoints(routes)

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] == "http":
            accept = None
            for name, value in scope["headers"]:
                if name == b"accept":
                    accept = value if accept is None else accept + b"," + value
            if scope["query_string"] or (accept is not None and accept not in _JSON_ACCEPTS):
                await self._negotiated(scope, receive, send, accept)
                return
        await self.app(scope, receive, send)

    async def _negotiated(self, scope: Scope, receive: Receive, send: Send, accept: bytes | None) -> None:
        endpoint = self.endpoints.get((scope["method"], route_path(scope)))
        if endpoint is None:
            await self.app(scope, receive, send)
            return
        media_type = JSON if accept is None else negotiate(accept, endpoint.media_types)
        if media_type is None:
            await _not_acceptable(scope, receive, send, accept, endpoint)
            return
        query = parse_qsl(scope["query_string"].decode("latin-1"), keep_blank_values=True)
        if problems := _query_problems(query, endpoint, media_type):
            detail = "; ".join(f"{p.field}: {p.reason}" for p in problems)
            response = problem_response(Request(scope), 422, "Invalid request", detail, slug="invalid-request",
                                        errors=problems)
            await response(scope, receive, send)
            return
        if media_type == JSON:
            await self.app(scope, receive, send)
            return
        await self._rendered(scope, receive, send, endpoint, media_type, dict(query))

    async def _rendered(self, scope: Scope, receive: Receive, send: Send, endpoint: Endpoint, media_type: str,
                        query: dict[str, str]) -> None:
        """The app's JSON answer, rendered into ``media_type`` when it is a 200."""
        body: list[bytes] = []

        async def keep_body() -> Message:
            message = await receive()
            if message["type"] == "http.request":
                body.append(message.get("body", b""))
            return message

        held = _Held(send)
        await self.app(scope, keep_body, held.send)
        if not held.held:
            return
        request = json.loads(b"".join(body)) if any(body) else None
        try:
            content = await self._render(scope, endpoint, media_type, json.loads(b"".join(held.chunks)), request,
                                         query)
        except tables.TableMissing as missing:
            await _unrenderable(scope, receive, send, TABLE, f"this answer has no `{missing}` (it is null)")
            return
        except plots.PlotUnavailable as unavailable:
            await _unrenderable(scope, receive, send, unavailable.field, unavailable.reason)
            return
        headers = [(k, v) for k, v in held.start["headers"] if k not in (b"content-type", b"content-length")]
        headers += [(b"content-type", CONTENT_TYPES[media_type]), (b"content-length", str(len(content)).encode()),
                    (b"vary", b"Accept")]
        await send({"type": "http.response.start", "status": 200, "headers": headers})
        await send({"type": "http.response.body", "body": content})

    async def _render(self, scope: Scope, endpoint: Endpoint, media_type: str, answer: dict, request: dict | None,
                      query: dict[str, str]) -> bytes:
        """The answer as CSV or a picture, drawn in a worker thread (matplotlib's import included)."""
        if media_type == CSV:
            return (await anyio.to_thread.run_sync(tables.render, answer, endpoint.model, query.get(TABLE))).encode()
        wanted = await anyio.to_thread.run_sync(plots.companions, endpoint.path, answer, request,
                                                query.get("units", "si"))
        extra = {name: await self._call(scope, companion) for name, companion in wanted.items()}
        return await anyio.to_thread.run_sync(plots.render, endpoint.path, media_type, answer, request, extra)

    async def _call(self, scope: Scope, companion: plots.Companion) -> dict | None:
        """One request to the app behind this middleware, in process; its JSON answer if it is a 200."""
        data = b"" if companion.body is None else json.dumps(companion.body).encode()
        path = scope.get("root_path", "") + companion.path
        inner = {
            **scope,
            "method": companion.method,
            "path": path,
            "raw_path": path.encode(),
            "query_string": urlencode(companion.query).encode(),
            "headers": [(b"content-type", b"application/json"), (b"content-length", str(len(data)).encode())],
        }
        sent = False

        async def receive() -> Message:
            nonlocal sent
            if sent:
                return {"type": "http.disconnect"}
            sent = True
            return {"type": "http.request", "body": data, "more_body": False}

        held = _Held(_discard)
        await self.app(inner, receive, held.send)
        return json.loads(b"".join(held.chunks)) if held.held else None


async def _discard(message: Message) -> None:
    """A companion's answer other than a 200 goes nowhere."""


async def _not_acceptable(scope: Scope, receive: Receive, send: Send, accept: bytes, endpoint: Endpoint) -> None:
    offered = ", ".join(endpoint.media_types)
    reason = f"none of {offered} is acceptable"
    response = problem_response(
        Request(scope), 406, "Not acceptable",
        f"this endpoint answers {offered}; Accept: {accept.decode('latin-1')[:200]} allows none of them",
        slug="not-acceptable", errors=[FieldProblem(field="Accept", reason=reason)],
    )
    await response(scope, receive, send)


async def _unrenderable(scope: Scope, receive: Receive, send: Send, field: str, reason: str) -> None:
    response = problem_response(Request(scope), 422, "Invalid request", f"{field}: {reason}", slug="invalid-request",
                                errors=[FieldProblem(field=field, reason=reason)])
    await response(scope, receive, send)


# --- the OpenAPI document ------------------------------------------------------------------------------------------

_PROBLEM = {"schema": {"$ref": "#/components/schemas/Problem"}}
_MEDIA_SCHEMAS = {
    CSV: {"schema": {"type": "string", "description": "RFC 4180 CSV with a header row, `name [unit]`."}},
    SVG: {"schema": {"type": "string", "description": "SVG picture."}},
    PNG: {"schema": {"type": "string", "contentMediaType": "image/png", "description": "PNG picture."}},
}
_NOT_ACCEPTABLE = {"description": "The Accept header allows none of the formats this endpoint answers",
                   "content": {PROBLEM_JSON: _PROBLEM}}
_UNKNOWN_QUERY = {"description": "Unknown query parameter", "content": {PROBLEM_JSON: _PROBLEM}}


def _formats_note(endpoint: Endpoint) -> str:
    note = " `Accept: text/csv`: one row per operating point, header `name [unit]`"
    if endpoint.tables:
        note += "; `?table=` " + " or ".join(f"`{t}`" for t in endpoint.tables) + " gives that block, one row per entry"
    if SVG in endpoint.media_types:
        note += "; `Accept: image/svg+xml` or `image/png`: the analysis's picture"
    return note + "."


def declare_formats(spec: dict[str, Any], routes: list[BaseRoute]) -> dict[str, Any]:
    """Add each route's formats to its 200 response, and the 406 (and, where missing, the 422 of an unknown query
    parameter) to its responses."""
    for (method, path), endpoint in endpoints(routes).items():
        operation = spec["paths"].get(path, {}).get(method.lower())
        if operation is None:
            continue
        responses = operation["responses"]
        if len(endpoint.media_types) > 1:
            responses["200"]["content"].update({m: _MEDIA_SCHEMAS[m] for m in endpoint.media_types[1:]})
            responses["200"]["description"] += "." + _formats_note(endpoint)
        responses.setdefault("406", _NOT_ACCEPTABLE)
        responses.setdefault("422", _UNKNOWN_QUERY)
        operation["responses"] = dict(sorted(responses.items(), key=lambda item: str(item[0])))
    return spec
