"""Every error the service returns, as RFC 9457 ``application/problem+json``, mapped in one place."""

from __future__ import annotations

import logging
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
        detail=detail,
        instance=request.url.path,
        errors=list(errors),
        request_id=getattr(request.state, "request_id", None),
    )
    return JSONResponse(body.model_dump(), status_code=status, media_type=PROBLEM_JSON, headers=headers)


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


def _validation_problems(exc: RequestValidationError) -> tuple[int, list[FieldProblem]]:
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
        problems.append(FieldProblem(field=field, reason=str(error.get("msg", "invalid value"))))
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
        status, problems = _validation_problems(exc)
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
