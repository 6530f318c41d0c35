"""Service configuration from environment variables (prefix ``ROTOR_``), via pydantic-settings."""

from __future__ import annotations

from functools import lru_cache
from typing import Literal

from fastapi import Request
from pydantic import Field
from pydantic_settings import BaseSettings, SettingsConfigDict


class Settings(BaseSettings):
    """Runtime settings; each can be set as ``ROTOR_<NAME>`` (e.g. ``ROTOR_PORT=9000``)."""

    model_config = SettingsConfigDict(env_prefix="ROTOR_", extra="ignore")

    host: str = Field("127.0.0.1", description="Interface the server binds to.")
    port: int = Field(8000, ge=1, le=65535, description="TCP port.")
    max_body_bytes: int = Field(1_048_576, ge=1024, description="Largest accepted request body [bytes].")
    max_sweep_points: int = Field(10_000, ge=1, description="Most operating points in one request.")
    max_station_points: int = Field(
        1_000_000, ge=1, description="Most radial stations x operating points in one BEMT request."
    )
    max_distribution_values: int = Field(
        200_000, ge=1, description="Most stations x operating points when the BEMT distribution is returned."
    )
    large_sweep_points: int = Field(
        256, ge=1, description="Sweeps with more points run in a worker thread, off the event loop (the routers "
        "that do not yet estimate their cost; the others follow heavy_workers)."
    )
    # --- the cost model and heavy work (service/cost.py, service/execution.py) ---
    max_work: int = Field(
        300_000_000,
        ge=1,
        description="Most work one request may cost, in the cost model's units (about 5 ns of CPU each on the CI "
        "machine kind: the default is about 1.5 s); estimated from the request before any work starts, refused with "
        "422 beyond.",
    )
    inline_work: int = Field(
        500_000, ge=0, description="Requests estimated to cost more (parsing and the answer included) run in a "
        "worker process, off the event loop."
    )
    heavy_workers: int = Field(2, ge=1, le=64, description="Worker processes for heavy requests, each running one.")
    heavy_queue: int = Field(
        4, ge=0, description="Heavy requests that may wait for a worker; beyond, 503 with Retry-After."
    )
    heavy_memory_bytes: int = Field(
        1_073_741_824, ge=0, description="Most memory a worker may add to its idle size while it runs a request "
        "(an address-space limit; 0: none); a request that needs more is answered 503."
    )
    heavy_timeout_seconds: float = Field(
        60.0, ge=0, description="A heavy request still running after this is stopped and answered 503 (0: never)."
    )
    rotor_cache_entries: int = Field(
        256, ge=0, description="Engine rotors kept for requests that send the same rotor block (0: none)."
    )
    rotor_cache_bytes: int = Field(
        67_108_864, ge=0, description="Most bytes the cached rotors may hold (their tables and keys, estimated)."
    )
    lean_routes: bool = Field(
        True,
        description="Serve the API with the lean route handler (service/http/routing.py); false: FastAPI's own.",
    )
    cors_origins: list[str] = Field(default_factory=list, description="Origins allowed by CORS.")
    log_level: Literal["DEBUG", "INFO", "WARNING", "ERROR"] = "INFO"
    workers: int = Field(1, ge=1, description="Uvicorn worker processes.")
    graceful_shutdown_seconds: int = Field(20, ge=0, description="Time given to running requests at shutdown [s].")
    drain_seconds: float = Field(
        2.0,
        ge=0,
        le=60,
        description="On SIGTERM, time spent answering with Connection: close and /readyz 503 before shutting down [s].",
    )
    # --- connections (service/server.py) ---
    limit_concurrency: int = Field(
        128, ge=1, description="Most open connections, and most requests in progress, per worker process; beyond, "
        "uvicorn answers 503."
    )
    keep_alive_seconds: int = Field(5, ge=1, description="An idle keep-alive connection is closed after this [s].")
    header_timeout_seconds: float = Field(
        10.0, gt=0, description="A connection that has not sent a request's complete headers this long after the "
        "request's first byte (or after it opened) is closed [s]."
    )
    body_timeout_seconds: float = Field(
        30.0, gt=0, description="A request whose body has not fully arrived this long after its headers is answered "
        "408 [s]."
    )


@lru_cache
def get_settings() -> Settings:
    """Settings read from the environment once per process; ``create_app()`` uses them by default."""
    return Settings()


def settings_of(request: Request) -> Settings:
    """The settings the running app was created with (``create_app(settings)``).

    Routes take the ``Request`` and call this rather than declaring a ``Depends``: FastAPI resolves a
    dependency on every request, which costs about 40 µs, a sizeable part of a single-point request."""
    return request.app.state.settings
