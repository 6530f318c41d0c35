"""Every error the service returns, as RFC 9457 ``application/problem+json``, mapped in one place."""

from __future__ import annotations

import codecs
import difflib
import json
import logging
import math
import re
import typing
from http import HTTPStatus
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from pydantic import BaseModel, Field
from starlette.exceptions import HTTPException as StarletteHTTPException

from rotor_engine.errors import ConvergenceError, NoSolutionError, OutsideValidityError, RotorEngineError

PROBLEM_JSON = "application/problem+json"
logger = logging.getLogger("rotor_service")
#: Most characters of an offending field's path (input: an unknown key) and of a reason (which may quote input) in a
#: problem document, the rest cut ("…"); most offending fields listed, and most characters of the detail.
MAX_ECHO = 200
MAX_REASON = 1_000
MAX_PROBLEMS = 20
MAX_DETAIL = 4_000

#: Engine argument names → the API field that carries them (when they differ).
ENGINE_TO_API_FIELD = {
    "thrust_coefficient": "ct",
    "air_density": "atmosphere.density",
    "altitude": "atmosphere.altitude",
    "temperature_offset": "atmosphere.temperature_offset",
    "pressure_altitude": "atmosphere.pressure_altitude",
    "outside_air_temperature": "atmosphere.outside_air_temperature",
    "radius": "rotor.radius",
    "blade_count": "rotor.blade_count",
    "root_cutout": "rotor.root_cutout",
    "taper_ratio": "rotor.taper_ratio",
    "omega": "rotor.omega",
    "airfoil": "rotor.airfoil",
    "chord": "rotor.chord",
    "twist": "rotor.twist",
    "climb_ratio": "climb_rate",
    "climb_rates": "climb_rate",
    "net_inflow_ratio": "power",
    "x": "rotor",
}


class FieldProblem(BaseModel):
    """One offending input."""

    field: str = Field(description="Dotted path of the offending field in the request (e.g. `rotor.radius`).")
    reason: str = Field(description="Why the value was refused.")


class Problem(BaseModel):
    """RFC 9457 problem details."""

    type: str = Field(description="URI reference identifying the problem type.")
    title: str = Field(description="Short summary of the problem type.")
    status: int = Field(description="HTTP status code.")
    detail: str = Field(description="Explanation of this occurrence.")
    instance: str = Field(description="Request path that produced the problem.")
    errors: list[FieldProblem] = Field(default_factory=list, description="Offending fields, when known.")
    request_id: str | None = Field(None, description="Request id, as in the X-Request-ID response header.")


class ProblemError(Exception):
    """Raised by the service layer to answer with a problem document."""

    def __init__(self, status: int, title: str, detail: str, *, slug: str, errors: list[FieldProblem] = ()):
        super().__init__(detail)
        self.status, self.title, self.detail, self.slug, self.errors = status, title, detail, slug, list(errors)

    @classmethod
    def invalid_field(cls, field: str, reason: str, status: int = 422) -> ProblemError:
        return cls(
            status,
            "Invalid request",
            f"{field}: {reason}",
            slug="invalid-request",
            errors=[FieldProblem(field=field, reason=reason)],
        )


#: Documentation of the error responses, for each route's ``responses=``.
PROBLEM_RESPONSES: dict[int | str, dict[str, Any]] = {
    status: {"model": Problem, "description": text, "content": {PROBLEM_JSON: {}}}
    for status, text in {
        400: "Malformed request body (not JSON)",
        413: "Request body too large",
        415: "Request body is not application/json",
        422: "Invalid input, or a request outside the model's validity, or a solve that did not converge",
    }.items()
}


def problem_response(
    request: Request,
    status: int,
    title: str,
    detail: str,
    *,
    slug: str | None,
    errors: list[FieldProblem] = (),
    headers: dict[str, str] | None = None,
) -> JSONResponse:
    body = Problem(
        type=f"/problems/{slug}" if slug else "about:blank",
        title=title,
        status=status,
        detail=_clip(detail, MAX_DETAIL),
        instance=_clip(request.url.path, MAX_ECHO),
        errors=_clipped(errors),
        request_id=getattr(request.state, "request_id", None),
    )
    return JSONResponse(body.model_dump(), status_code=status, media_type=PROBLEM_JSON, headers=headers)


def _clip(text: str, limit: int) -> str:
    """``text``, cut to ``limit`` characters (the last one "…"): a problem document never echoes its input whole."""
    return text if len(text) <= limit else text[: limit - 1] + "…"


def _clipped(problems) -> list[FieldProblem]:
    """At most :data:`MAX_PROBLEMS` problems, their field and reason clipped."""
    kept = problems[:MAX_PROBLEMS]
    return [FieldProblem(field=_clip(p.field, MAX_ECHO), reason=_clip(p.reason, MAX_REASON)) for p in kept]


#: Marks a JSON number no float can hold, in :func:`too_large_number`'s reading of a body.
_TOO_LARGE = object()


def _float_or_mark(text: str) -> float | object:
    value = float(text)  # never raises: a number beyond the float range is inf
    return _TOO_LARGE if math.isinf(value) else value


def too_large_number(raw: bytes) -> str | None:
    """The dotted path of the first number in a JSON body that is too large for a float, or None.

    pydantic's JSON parser refuses an integer part of more than 4,300 digits (Python's integer-string limit) as
    "number out of range", the same error as a syntax error; read with Python's parser, whose number hooks here
    take every number as a float, the body tells which field holds it."""
    try:
        document = json.loads(raw.removeprefix(codecs.BOM_UTF8), parse_int=_float_or_mark, parse_float=_float_or_mark)
    except (ValueError, RecursionError):
        return None
    pending: list[tuple[Any, tuple[str, ...]]] = [(document, ())]
    while pending:  # depth first, in document order
        node, path = pending.pop()
        if node is _TOO_LARGE:
            return ".".join(path) or "body"
        children = node.items() if isinstance(node, dict) else enumerate(node) if isinstance(node, list) else ()
        pending += reversed([(value, (*path, str(key))) for key, value in children])
    return None


#: pydantic's message for a JSON number its parser cannot hold (see :func:`too_large_number`).
_NUMBER_OUT_OF_RANGE = "number out of range"


async def _number_too_large(request: Request, problems: list[FieldProblem]) -> list[FieldProblem] | None:
    """The problems of a body refused as invalid JSON for holding a number too large for a float, as a 422 on
    that field (None for other invalid JSON). The body is the one the route read (Starlette keeps it)."""
    if not any(_NUMBER_OUT_OF_RANGE in p.reason for p in problems if p.field == "body"):
        return None
    field = too_large_number(await request.body())
    if field is None:
        return None
    reason = "number too large: beyond the range of a float"
    return [p for p in problems if p.field != "body"] + [FieldProblem(field=field, reason=reason)]


def _field_path(loc: tuple) -> str:
    """Pydantic error location → dotted request field: drops the 'body'/'query' prefix, union member tags
    (``float``, ``list[...]``, the airfoil kind ``linear``) and a tagged member's repeated key (``c81.c81``)."""
    parts: list[str] = []
    for p in loc[1:]:
        text = str(p)
        if isinstance(p, str) and ("[" in p or p in _UNION_TAGS):
            continue
        if parts and parts[-1] == text and text in _TAGGED_KEYS:
            continue
        parts.append(text)
    return ".".join(parts) or "body"


_UNION_TAGS = {"float", "int", "str", "list", "dict", "bool", "none", "linear"}
_TAGGED_KEYS = {"c81", "xfoil", "table", "ref", "sections"}


#: Names people give a field the API calls otherwise (absent from difflib's close matches), and the unit that a
#: number given under that name is in (the suggestion then writes the value with it: ``"omega": "258 rpm"``).
FIELD_SYNONYMS: dict[str, tuple[str, str | None]] = {
    "rpm": ("omega", "rpm"),
    "RPM": ("omega", "rpm"),
    "rotor_speed": ("omega", None),
    "speed": ("omega", None),
    "diameter": ("radius", None),
    "blades": ("blade_count", None),
    "num_blades": ("blade_count", None),
    "number_of_blades": ("blade_count", None),
    "nb": ("blade_count", None),
    "rho": ("density", "kg/m**3"),
    "air_density": ("density", "kg/m**3"),
    "theta": ("collective", "deg"),
    "pitch": ("collective", "deg"),
    "weight": ("thrust", None),
    "thrust": ("weight", None),
    "vtip": ("tip_speed", None),
}
_EXAMPLE = re.compile(r"e\.g\. '([^']+)'")


def _models_in(annotation: Any) -> list[type[BaseModel]]:
    """The pydantic models an annotation can hold (through unions, ``Annotated``, lists and dicts)."""
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return [annotation]
    return [model for argument in typing.get_args(annotation) for model in _models_in(argument)]


def _models_at(body_model: type[BaseModel] | None, path: tuple) -> list[type[BaseModel]]:
    """The models that may hold the object at ``path`` (a location less its 'body' prefix) in a body of
    ``body_model``: list indexes, map keys and union tags are stepped over."""
    models = [body_model] if body_model is not None else []
    for part in path:
        inner = [m for model in models if (f := model.model_fields.get(str(part))) for m in _models_in(f.annotation)]
        if inner:
            models = inner
        elif named := [model for model in models if model.__name__ == part]:
            models = named
    return models


def _did_you_mean(name: str, value: Any, models: list[type[BaseModel]]) -> str:
    """"; did you mean ...?" for an unknown field ``name``: a synonym (:data:`FIELD_SYNONYMS`) or close matches
    by difflib among the fields the models allow, with the field's example of a value with units."""
    fields = {key: info for model in models for key, info in model.model_fields.items()}
    target, unit = FIELD_SYNONYMS.get(name, (None, None))
    if target in fields:
        if unit and isinstance(value, int | float) and not isinstance(value, bool):
            return f"; did you mean '{target}': \"{value:g} {unit}\"?"
        matches = [target]
    else:
        matches = difflib.get_close_matches(name, list(fields), n=3)
    if not matches:
        return ""
    example = _EXAMPLE.search(fields[matches[0]].description or "")
    shown = " or ".join(f"'{m}'" for m in matches)
    return f"; did you mean {shown}" + (f" (e.g. '{example[1]}')" if example else "") + "?"


def _body_model(request: Request) -> type[BaseModel] | None:
    """The model the matched route validates its body with, if any."""
    body_field = getattr(request.scope.get("route"), "body_field", None)
    models = _models_in(getattr(getattr(body_field, "field_info", None), "annotation", None))
    return models[0] if models else None


def _reason(error: dict, body_model: type[BaseModel] | None) -> str:
    reason = str(error.get("msg", "invalid value"))
    loc = tuple(error.get("loc", ()))
    if error.get("type") == "extra_forbidden" and len(loc) >= 2 and loc[0] == "body":
        reason += _did_you_mean(str(loc[-1]), error.get("input"), _models_at(body_model, loc[1:-1]))
    return reason


def _validation_problems(exc: RequestValidationError, body_model=None) -> tuple[int, list[FieldProblem]]:
    status, problems, seen = 422, [], set()
    for error in exc.errors():
        loc = tuple(error.get("loc", ("body",)))
        if error.get("type") == "json_invalid":
            status = 400
            where = f" at character {loc[-1]}" if isinstance(loc[-1], int) else ""  # pydantic's message has the place
            reason = f"{error.get('msg', 'invalid JSON')}{where}"
            problems.append(FieldProblem(field="body", reason=reason))
            continue
        field = _field_path(loc)
        if field in seen:
            continue
        seen.add(field)
        problems.append(FieldProblem(field=field, reason=_reason(error, body_model)))
        if len(problems) == MAX_PROBLEMS:
            break
    return status, problems


_ENGINE_TITLES = {
    OutsideValidityError: ("Outside model validity", "outside-validity"),
    ConvergenceError: ("Solver did not converge", "not-converged"),
    NoSolutionError: ("No solution", "no-solution"),
}


def install_handlers(app: FastAPI) -> None:
    """Register the one mapping from every exception to its problem document."""

    @app.exception_handler(RequestValidationError)
    async def on_validation(request: Request, exc: RequestValidationError):
        status, problems = _validation_problems(exc, _body_model(request))
        if status == 400 and (too_large := await _number_too_large(request, problems)) is not None:
            status, problems = 422, too_large
        problems = _clipped(problems)
        title = "Malformed JSON body" if status == 400 else "Invalid request"
        detail = "; ".join(f"{p.field}: {p.reason}" for p in problems)
        return problem_response(request, status, title, detail, slug="invalid-request", errors=problems)

    @app.exception_handler(ProblemError)
    async def on_problem(request: Request, exc: ProblemError):
        return problem_response(request, exc.status, exc.title, exc.detail, slug=exc.slug, errors=exc.errors)

    @app.exception_handler(RotorEngineError)
    async def on_engine(request: Request, exc: RotorEngineError):
        title, slug = next(
            (t for cls, t in _ENGINE_TITLES.items() if isinstance(exc, cls)), ("Invalid request", "invalid-request")
        )
        field = ENGINE_TO_API_FIELD.get(exc.parameter, exc.parameter) if exc.parameter else None
        errors = [FieldProblem(field=field, reason=exc.message)] if field else []
        detail = f"{field}: {exc.message}" if field else exc.message
        return problem_response(request, 422, title, detail, slug=slug, errors=errors)

    @app.exception_handler(StarletteHTTPException)
    async def on_http(request: Request, exc: StarletteHTTPException):
        return problem_response(
            request,
            exc.status_code,
            _http_title(exc.status_code),
            str(exc.detail),
            slug=None,
            headers=getattr(exc, "headers", None),
        )

    @app.exception_handler(Exception)
    async def on_unexpected(request: Request, exc: Exception):
        logger.exception("unhandled error", extra={"path": request.url.path})
        return problem_response(
            request, 500, "Internal error", "the service failed unexpectedly; this is a bug", slug="internal-error"
        )


def _http_title(status: int) -> str:
    try:
        return HTTPStatus(status).phrase
    except ValueError:
        return "Error"
