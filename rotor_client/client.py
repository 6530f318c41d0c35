"""The client: one request path for both flavours, retries on 503, sweep splitting."""

from __future__ import annotations

import asyncio
import time
from collections.abc import Iterator, Sequence
from functools import cache
from typing import Any

import httpx
from pydantic import BaseModel

#: How often a 503 is retried, and the longest wait honoured from a Retry-After header [s].
RETRIES = 3
MAX_RETRY_AFTER = 30.0
#: Per-point answer fields that are not lists over the sweep even in a sweep.
_SHARED_FIELDS = {"models", "warnings", "units", "atmosphere", "solidity", "omega", "tip_speed", "iterations", "errors"}


class ProblemError(Exception):
    """A 4xx or 5xx answer: ``status`` and the problem document (``title``, ``detail``, ``errors``...)."""

    def __init__(self, status: int, problem: dict[str, Any]) -> None:
        super().__init__(f"{status} {problem.get('title', '')}: {problem.get('detail', '')}")
        self.status = status
        self.problem = problem

    @property
    def fields(self) -> list[str]:
        """The request fields the problem names."""
        return [error.get("field") for error in self.problem.get("errors", []) if error.get("field")]


@cache
def _routes() -> dict[tuple[str, str], type[BaseModel] | None]:
    """(method, path) → response model of every route of the service's app."""
    from service.main import create_app

    return {
        (method, route.path): getattr(route, "response_model", None)
        for route in create_app().routes
        for method in getattr(route, "methods", ()) or ()
    }


def response_model(path: str, method: str = "POST") -> type[BaseModel] | None:
    """The response model the service declares for ``method path`` (None for untyped routes)."""
    return _routes().get((method.upper(), path.split("?")[0]))


def _body(request: BaseModel | dict) -> dict:
    """A request model (or a plain dict) as JSON data; a model dumps only the fields that were set."""
    return request.model_dump(mode="json", exclude_unset=True) if isinstance(request, BaseModel) else request


def _parse(response: httpx.Response, path: str, method: str):
    if response.status_code >= 400:
        try:
            problem = response.json()
        except ValueError:
            problem = {"title": response.reason_phrase, "detail": response.text}
        raise ProblemError(response.status_code, problem)
    model = response_model(path, method)
    return model.model_validate_json(response.content) if model is not None else response.json()


def _retry_after(response: httpx.Response, attempt: int) -> float | None:
    """Seconds to wait before retrying a 503, or None when it is not to be retried."""
    if response.status_code != 503 or attempt >= RETRIES:
        return None
    try:
        return min(float(response.headers.get("retry-after", 1.0)), MAX_RETRY_AFTER)
    except ValueError:
        return 1.0


def _chunks(body: dict, field: str, size: int) -> Iterator[dict]:
    values = body[field]
    for start in range(0, len(values), size):
        yield {**body, field: values[start : start + size]}


def _join(model: type[BaseModel] | None, answers: Sequence[Any]):
    """One answer from the answers of consecutive chunks of a sweep: per-point lists concatenated, the rest taken
    from the first chunk (warnings merged, errors re-indexed)."""
    if len(answers) == 1:
        return answers[0]
    dumps = [a.model_dump() if isinstance(a, BaseModel) else a for a in answers]
    joined = dict(dumps[0])
    offsets = [0]
    for name, value in dumps[0].items():
        if isinstance(value, list) and name not in _SHARED_FIELDS:
            joined[name] = [item for dump in dumps for item in dump[name]]
    for dump in dumps:
        offsets.append(offsets[-1] + len(dump.get("valid") or []))
    if "warnings" in joined:
        joined["warnings"] = list(dict.fromkeys(w for dump in dumps for w in dump["warnings"]))
    if "errors" in joined:
        joined["errors"] = [{**e, "index": e["index"] + offsets[i]} for i, d in enumerate(dumps) for e in d["errors"]]
    return model.model_validate(joined) if model is not None else joined


class RotorClient:
    """Synchronous client of the service at ``base_url``; other keywords go to ``httpx.Client``, or ``http`` is a
    ready ``httpx.Client`` (e.g. starlette's ``TestClient(app)`` for tests in process)."""

    def __init__(self, base_url: str = "http://127.0.0.1:8000", *, http: httpx.Client | None = None,
                 **options: Any) -> None:
        self._http = http if http is not None else httpx.Client(base_url=base_url, **options)

    def __enter__(self) -> RotorClient:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def close(self) -> None:
        self._http.close()

    def request(self, method: str, path: str, body: BaseModel | dict | None = None, *, units: str = "si", **query):
        """Send one request and return its typed answer; retries a 503 after its Retry-After."""
        params = {**query, **({"units": units} if units != "si" else {})}
        for attempt in range(RETRIES + 1):
            response = self._http.request(method, path, json=None if body is None else _body(body), params=params)
            wait = _retry_after(response, attempt)
            if wait is None:
                return _parse(response, path, method)
            time.sleep(wait)
        raise AssertionError("unreachable")  # pragma: no cover

    def post(self, path: str, body: BaseModel | dict, **options):
        """POST an analysis request; the answer as its response model."""
        return self.request("POST", path, body, **options)

    def sweep(self, path: str, body: BaseModel | dict, field: str, values: Sequence, *, chunk: int = 256, **options):
        """The analysis of ``body`` with ``field`` swept over ``values``, in requests of at most ``chunk`` points
        (the service's sweep limit), joined into one answer."""
        data = {**_body(body), field: list(values)}
        answers = [self.post(path, part, **options) for part in _chunks(data, field, chunk)]
        return _join(response_model(path), answers)


class AsyncRotorClient:
    """Asynchronous client, as :class:`RotorClient` with ``await`` (``http`` a ready ``httpx.AsyncClient``, e.g. on
    ``httpx.ASGITransport(app=app)``); chunks of a sweep are sent concurrently."""

    def __init__(self, base_url: str = "http://127.0.0.1:8000", *, http: httpx.AsyncClient | None = None,
                 **options: Any) -> None:
        self._http = http if http is not None else httpx.AsyncClient(base_url=base_url, **options)

    async def __aenter__(self) -> AsyncRotorClient:
        return self

    async def __aexit__(self, *exc: object) -> None:
        await self.aclose()

    async def aclose(self) -> None:
        await self._http.aclose()

    async def request(self, method: str, path: str, body: BaseModel | dict | None = None, *, units: str = "si",
                      **query):
        """Send one request and return its typed answer; retries a 503 after its Retry-After."""
        params = {**query, **({"units": units} if units != "si" else {})}
        for attempt in range(RETRIES + 1):
            response = await self._http.request(method, path, json=None if body is None else _body(body),
                                                params=params)
            wait = _retry_after(response, attempt)
            if wait is None:
                return _parse(response, path, method)
            await asyncio.sleep(wait)
        raise AssertionError("unreachable")  # pragma: no cover

    async def post(self, path: str, body: BaseModel | dict, **options):
        """POST an analysis request; the answer as its response model."""
        return await self.request("POST", path, body, **options)

    async def sweep(self, path: str, body: BaseModel | dict, field: str, values: Sequence, *, chunk: int = 256,
                    **options):
        """As :meth:`RotorClient.sweep`, the chunks sent concurrently."""
        data = {**_body(body), field: list(values)}
        answers = await asyncio.gather(*(self.post(path, part, **options) for part in _chunks(data, field, chunk)))
        return _join(response_model(path), answers)
