"""A lean request handler for the service's routes: the JSON body is parsed and validated in one pass by
pydantic-core, and the returned response model is serialised directly.

FastAPI's generic handler parses the body with ``json.loads``, validates the resulting dicts, resolves the
signature as a dependency graph, then validates and encodes the response model a second time. For a
single-point request that is about as long as the physics. ``ModelRoute`` does the same work once, for the
signatures the routers use (a body model, the ``Request``, query parameters); any other signature falls back to
FastAPI's handler. The OpenAPI document is unchanged: it is built from the same signature.

What a client can tell apart from FastAPI's handler: bodies must be UTF-8 (RFC 8259 §8.1; a byte-order mark is
ignored), where ``json.loads`` also guessed UTF-16 and UTF-32; JSON nested deeper than pydantic-core's 200 levels
is a 400 rather than a 422; a malformed body's reason is pydantic's ("Invalid JSON: ... at line 1 column 9"); and
a path with a trailing newline (``/livez%0A``) is a 404, where Starlette's ``^/livez$`` also matched it.

The handler stands in for part of FastAPI's own, which its minor releases change: ``pyproject.toml`` pins FastAPI
to the minor release the tests compare it with, and ``ROTOR_LEAN_ROUTES=false`` serves every route with FastAPI's
handler instead (``fastapi_route``).
"""

from __future__ import annotations

import codecs
import inspect
import typing
from collections.abc import Callable, Coroutine
from dataclasses import dataclass
from typing import Annotated, Any

from fastapi import APIRouter, Request, Response
from fastapi.exceptions import RequestValidationError
from fastapi.params import Query
from fastapi.routing import APIRoute
from pydantic import BaseModel, TypeAdapter, ValidationError
from pydantic_core import PydanticUndefined
from starlette.routing import BaseRoute, Match
from starlette.types import Scope

from ..errors import PROBLEM_RESPONSES


@dataclass(frozen=True)
class _QueryParameter:
    name: str
    default: Any
    adapter: TypeAdapter


@dataclass(frozen=True)
class _Plan:
    """How to call an endpoint: which argument takes the body, the request, and each query parameter."""

    body_name: str | None
    body_model: type[BaseModel] | None
    request_name: str | None
    query: tuple[_QueryParameter, ...]


def _plan(endpoint: Callable[..., Any]) -> _Plan | None:
    """The call plan for ``endpoint``, or None when its signature needs FastAPI's own handler."""
    hints = typing.get_type_hints(endpoint, include_extras=True)
    body_name = body_model = request_name = None
    query = []
    for name, parameter in inspect.signature(endpoint).parameters.items():
        annotation = hints.get(name)
        if annotation is Request:
            request_name = name
        elif _plain_query(name, parameter.default, annotation):
            field = parameter.default
            query.append(_QueryParameter(name, field.default, TypeAdapter(Annotated[annotation, field])))
        elif inspect.isclass(annotation) and issubclass(annotation, BaseModel) and body_name is None:
            body_name, body_model = name, annotation
        else:
            return None
    return _Plan(body_name, body_model, request_name, tuple(query))


def _plain_query(name: str, default: Any, annotation: Any) -> bool:
    """A query parameter the lean handler reads: declared with ``Query``, not renamed, and not repeated."""
    return (
        isinstance(default, Query)
        and default.alias in (None, name)
        and default.default is not PydanticUndefined  # required, or a default_factory: FastAPI's handler
        and not _is_list(annotation)
    )


def _is_list(annotation: Any) -> bool:
    """Whether a query annotation takes repeated parameters (FastAPI collects those into a list)."""
    origin = typing.get_origin(annotation)
    return origin in (list, set, tuple) or any(_is_list(arg) for arg in typing.get_args(annotation))


def route_path(scope: Scope) -> str:
    """The path the app's routes see: the request path less the ``root_path`` it is mounted at. A copy of
    Starlette's ``get_route_path``, which lives in a private module (a test checks that the two agree)."""
    path, root_path = scope["path"], scope.get("root_path", "")
    if not root_path or not path.startswith(root_path):
        return path
    if path == root_path:
        return ""
    return path[len(root_path):] if path[len(root_path)] == "/" else path


def _located(error: ValidationError, prefix: tuple[str | int, ...]) -> list[dict[str, Any]]:
    return [{**e, "loc": (*prefix, *e["loc"])} for e in error.errors(include_url=False)]


class ModelRoute(APIRoute):
    """An ``APIRoute`` whose handler validates the body with ``model_validate_json`` and serialises the endpoint's
    response model without re-validating it. Validation errors are raised as ``RequestValidationError`` with the
    locations FastAPI gives them (``body`` or ``query`` first), so the one error mapping still applies."""

    def matches(self, scope: Scope) -> tuple[Match, Scope]:
        """As ``APIRoute.matches``, with a string comparison first for a path without parameters: the app's router
        tries its routes in turn, and the full match (a regular expression) costs about a microsecond a route."""
        if not self.param_convertors and scope["type"] == "http" and route_path(scope) != self.path:
            return Match.NONE, {}
        return super().matches(scope)

    def get_route_handler(self) -> Callable[[Request], Coroutine[Any, Any, Response]]:
        plan = _plan(self.endpoint)
        if plan is None or self.dependencies or not inspect.iscoroutinefunction(self.endpoint):
            return super().get_route_handler()
        endpoint, status_code = self.endpoint, self.status_code or 200
        serialise = TypeAdapter(self.response_model or Any).serializer.to_json  # dump_json, minus its wrapper

        async def handler(request: Request) -> Response:
            arguments: dict[str, Any] = {}
            errors: list[dict[str, Any]] = []
            query = request.query_params if request.scope["query_string"] else {}
            for parameter in plan.query:  # query before body, as FastAPI lists them
                value = query.get(parameter.name)
                if value is None:
                    arguments[parameter.name] = parameter.default
                    continue
                try:
                    arguments[parameter.name] = parameter.adapter.validate_python(value, strict=False)
                except ValidationError as error:
                    errors += _located(error, ("query", parameter.name))
            if plan.body_model is not None:
                raw = (await request.body()).removeprefix(codecs.BOM_UTF8)  # RFC 8259 §8.1: a BOM may be ignored
                if not raw:
                    errors.append({"type": "missing", "loc": ("body",), "msg": "Field required", "input": None})
                else:
                    try:
                        arguments[plan.body_name] = plan.body_model.model_validate_json(raw)
                    except ValidationError as error:
                        errors += _located(error, ("body",))
            if errors:
                raise RequestValidationError(errors)
            if plan.request_name is not None:
                arguments[plan.request_name] = request
            result = await endpoint(**arguments)
            if isinstance(result, Response):
                return result
            return Response(serialise(result), status_code=status_code, media_type="application/json")

        return handler


_ROUTE_SETTINGS = tuple(inspect.signature(APIRoute).parameters)[2:]  # what follows path and endpoint


def fastapi_route(route: BaseRoute) -> BaseRoute:
    """A lean route rebuilt as FastAPI's own ``APIRoute`` with the same settings (so the same OpenAPI operation),
    served by FastAPI's handler; any other route as it is."""
    if not isinstance(route, ModelRoute):
        return route
    return APIRoute(route.path, route.endpoint, **{name: getattr(route, name) for name in _ROUTE_SETTINGS})


def operation_id(route: APIRoute) -> str:
    """Stable operation ids: the route function's name (e.g. ``axial_momentum``)."""
    return route.name


def topic_router(tag: str, prefix: str = "", *, problems: bool = True) -> APIRouter:
    """The router of one API topic: lean routes, the problem documents in every operation's responses (unless
    ``problems`` is false), and the function name as operation id. ``create_app`` adds its routes to the app."""
    return APIRouter(
        prefix=prefix,
        tags=[tag],
        responses=PROBLEM_RESPONSES if problems else None,
        route_class=ModelRoute,
        generate_unique_id_function=operation_id,
    )
