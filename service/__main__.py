"""``python -m service``: serve the app with uvicorn (httptools, uvloop) on the configured host and port.

Graceful shutdown: the first SIGTERM (or SIGINT) starts a drain of ``ROTOR_DRAIN_SECONDS``: /readyz answers 503
and every response carries ``Connection: close``, so clients finish the requests they have sent and open no
more on this process; then new connections are refused and new requests answered 503 while the accepted ones are
answered, and requests still running get ``ROTOR_GRACEFUL_SHUTDOWN_SECONDS`` (service/server.py). With
``ROTOR_WORKERS`` above 1 every worker drains so, and their metrics are added up in a fresh
``PROMETHEUS_MULTIPROC_DIR``, created before they start and removed when the server stops.
"""

from __future__ import annotations

from .config import get_settings
from .server import serve


def main() -> None:
    serve(get_settings())


if __name__ == "__main__":
    main()
