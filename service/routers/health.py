"""Liveness, readiness and Prometheus metrics."""

from __future__ import annotations

from fastapi import Request, Response
from prometheus_client import CONTENT_TYPE_LATEST, generate_latest
from pydantic import BaseModel, Field

from ..http.routing import topic_router

router = topic_router("operations", problems=False)


class Health(BaseModel):
    status: str = Field(description="`ok` when the check passes.")


@router.get("/livez", response_model=Health, summary="Liveness: the process answers")
async def livez() -> Health:
    return Health(status="ok")


@router.get(
    "/readyz",
    response_model=Health,
    summary="Readiness: the app can serve (503 while shutting down)",
    responses={503: {"model": Health, "description": "Not ready"}},
)
async def readyz(request: Request, response: Response) -> Health:
    if not request.app.state.lifecycle.ready:
        response.status_code = 503
        return Health(status="unavailable")
    return Health(status="ok")


@router.get(
    "/metrics",
    summary="Prometheus metrics",
    response_class=Response,
    responses={200: {"content": {CONTENT_TYPE_LATEST: {}}, "description": "Prometheus text format"}},
)
async def metrics(request: Request) -> Response:
    return Response(generate_latest(request.app.state.metrics.registry), media_type=CONTENT_TYPE_LATEST)
