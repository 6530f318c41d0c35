"""App factory: ``create_app()`` builds a fresh, self-contained application (no import-time globals)."""

from __future__ import annotations

import gc
import logging
from contextlib import asynccontextmanager

from fastapi import FastAPI
from fastapi.middleware.cors import CORSMiddleware
from fastapi.middleware.gzip import GZipMiddleware
from fastapi.openapi.utils import get_openapi
from fastapi_offline import FastAPIOffline
from pythonjsonlogger.json import JsonFormatter

from . import execution, units
from .config import Settings, get_settings
from .errors import install_handlers
from .examples import add_to_openapi
from .formats import FormatMiddleware, declare_formats
from .http.metrics import Metrics
from .http.middleware import BodyGuardMiddleware, Lifecycle, RequestContextMiddleware
from .http.routing import fastapi_route, operation_id
from .rotor_cache import RotorCache
from .routers import airfoils, axial, descent, design, dynamics, forward, forward_rotor, ground_effect, health, trim

API_VERSION = "0.3.0"
DESCRIPTION = """Rotor performance over HTTP: momentum and blade element analyses of rotors in axial flight,
following P. P. Friedmann's AE 545 notes, *Aeromechanics of Rotary Wing Vehicles*.

Dimensional values are SI (the unit is in each field's description), angles are in degrees, coefficients
use disk area and tip speed. Errors are RFC 9457 `application/problem+json` documents naming the field."""


def configure_logging(level: str) -> None:
    """JSON logs on stderr for the service's loggers (idempotent)."""
    logger = logging.getLogger("rotor_service")
    if not any(getattr(h, "_rotor_service", False) for h in logger.handlers):
        handler = logging.StreamHandler()
        handler.setFormatter(
            JsonFormatter(
                "{asctime}{levelname}{name}{message}",
                style="{",
                rename_fields={"levelname": "level", "asctime": "time"},
            )
        )
        handler._rotor_service = True  # type: ignore[attr-defined]
        logger.addHandler(handler)
        logger.propagate = False
    logger.setLevel(level)


def create_app(settings: Settings | None = None) -> FastAPI:
    """Build the application. ``settings`` defaults to the environment (``ROTOR_*`` variables)."""
    settings = settings or get_settings()
    configure_logging(settings.log_level)
    units.registry()  # build the pint registry at start-up, not on the first request that carries a unit

    @asynccontextmanager
    async def lifespan(app: FastAPI):
        execution.start_workers(settings)
        gc.freeze()  # what start-up built stays out of the collector's full passes (each took up to 0.4 s)
        app.state.lifecycle.ready = True
        yield {"lifecycle": app.state.lifecycle}  # the server drains through it (service/server.py)
        app.state.lifecycle.ready = False

    app = FastAPIOffline(
        title="Rotor aeromechanics service",
        version=API_VERSION,
        description=DESCRIPTION,
        generate_unique_id_function=operation_id,
        lifespan=lifespan,
    )
    app.state.lifecycle = Lifecycle()
    app.state.metrics = Metrics()
    app.state.settings = settings
    app.state.rotors = RotorCache(settings.rotor_cache_entries, settings.rotor_cache_bytes)
    install_handlers(app)
    # The routes join the app's own list (FastAPI matches an included router's routes twice per request), ahead of
    # the documentation routes: the router tries its routes in turn, and the API's are the ones asked for most.
    routes = [
        route
        for router in (health.router, axial.router, descent.router, ground_effect.router, design.router,
                       forward.router, forward_rotor.router, trim.router, dynamics.router, airfoils.router)
        for route in router.routes
    ]
    app.router.routes[:0] = routes if settings.lean_routes else [fastapi_route(route) for route in routes]
    app.add_middleware(BodyGuardMiddleware, max_body_bytes=settings.max_body_bytes,
                       body_timeout_seconds=settings.body_timeout_seconds)
    app.add_middleware(FormatMiddleware, routes=app.routes)  # CSV, plots, 406, unknown query parameters
    if settings.cors_origins:
        app.add_middleware(
            CORSMiddleware, allow_origins=settings.cors_origins, allow_methods=["GET", "POST"], allow_headers=["*"]
        )
    # Answers of 4 KB and more, at zlib's default level; PNG is compressed already (and one excluded type, not
    # starlette's fourteen, keeps the per-request cost down: it normalises the list for every request).
    app.add_middleware(GZipMiddleware, minimum_size=4096, compresslevel=6, exclude_content_types=("image/png",))
    app.add_middleware(RequestContextMiddleware, metrics=app.state.metrics, lifecycle=app.state.lifecycle)

    def openapi() -> dict:
        if app.openapi_schema is None:
            app.openapi_schema = declare_formats(add_to_openapi(get_openapi(
                title=app.title, version=app.version, description=app.description, routes=app.routes)), app.routes)
        return app.openapi_schema

    app.openapi = openapi
    return app
