"""Running engine calls: small ones inline on the event loop, large sweeps in a worker thread."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from starlette.concurrency import run_in_threadpool

from .config import Settings


async def compute(settings: Settings, points: int, function: Callable[..., Any], *args: Any, **kwargs: Any) -> Any:
    """Call the engine; a sweep longer than ``settings.large_sweep_points`` runs off the event loop."""
    if points > settings.large_sweep_points:
        return await run_in_threadpool(function, *args, **kwargs)
    return function(*args, **kwargs)
