"""``python -m service``: serve the app with uvicorn on the configured host and port.

Graceful shutdown: the first SIGTERM (or SIGINT) starts a drain of ``ROTOR_DRAIN_SECONDS``: /readyz answers 503
and every response carries ``Connection: close``, so clients finish the requests they have sent and open no
more on this process; then uvicorn stops, giving requests still running ``ROTOR_GRACEFUL_SHUTDOWN_SECONDS``.

With ``ROTOR_WORKERS`` above 1 the workers keep their metrics in a fresh ``PROMETHEUS_MULTIPROC_DIR``, created
before they start and removed when the server stops, so /metrics counts the requests of every worker.
"""

from __future__ import annotations

import threading

import uvicorn
from fastapi import FastAPI

from .config import Settings, get_settings
from .http.metrics import multiprocess_directory
from .main import create_app


class DrainingServer(uvicorn.Server):
    """A uvicorn server whose first exit signal drains the app before shutting down."""

    def __init__(self, config: uvicorn.Config, app: FastAPI, drain_seconds: float) -> None:
        super().__init__(config)
        self._app, self._drain_seconds, self._draining = app, drain_seconds, False

    def handle_exit(self, sig, frame) -> None:
        if self._draining or self._drain_seconds <= 0:
            super().handle_exit(sig, frame)
            return
        self._draining = True
        self._app.state.lifecycle.ready = False
        self._app.state.lifecycle.draining = True
        timer = threading.Timer(self._drain_seconds, super().handle_exit, (sig, frame))
        timer.daemon = True
        timer.start()


def serve(settings: Settings) -> None:
    common = {
        "host": settings.host,
        "port": settings.port,
        "log_level": settings.log_level.lower(),
        "timeout_graceful_shutdown": settings.graceful_shutdown_seconds,
        "access_log": False,
    }  # the app logs every request as JSON with its request id
    if settings.workers > 1:  # the process supervisor handles signals itself: no drain phase
        with multiprocess_directory():  # every worker's metrics, added up by whichever worker /metrics reaches
            uvicorn.run("service.main:create_app", factory=True, workers=settings.workers, **common)
        return
    app = create_app(settings)
    DrainingServer(uvicorn.Config(app, **common), app, settings.drain_seconds).run()


def main() -> None:
    serve(get_settings())


if __name__ == "__main__":
    main()
