"""Request metrics: prometheus_client's Counter and Histogram, added up across worker processes when there are
several (prometheus_client's multiprocess mode)."""

from __future__ import annotations

import os
import shutil
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager

from prometheus_client import CollectorRegistry, Counter, Histogram
from prometheus_client.multiprocess import MultiProcessCollector

MULTIPROCESS_DIR = "PROMETHEUS_MULTIPROC_DIR"  # prometheus_client's switch to its multiprocess mode
#: The methods counted under their own name (RFC 9110 §9 and PATCH, RFC 5789, less CONNECT and TRACE, which no
#: route takes); any other method name a client sends is counted as ``other``, so clients cannot add label sets.
METHODS = frozenset({"GET", "POST", "PUT", "DELETE", "PATCH", "HEAD", "OPTIONS"})
OTHER_METHOD = "other"


class Metrics:
    """Request counts by method, route and status, and latency histograms by method and route.

    Methods outside :data:`METHODS` are counted as ``other`` (and paths that match no route as ``unmatched``, by
    the caller), so the number of label sets is bounded by the routes, not by what clients send.

    In one process the metrics live in the app's own registry (no process-global state). When
    ``PROMETHEUS_MULTIPROC_DIR`` is set (``python -m service`` with several workers), prometheus_client keeps
    each process's values in files there and the registry exposes their sum over every worker; its multiprocess
    mode has no ``_created`` series."""

    BUCKETS = (0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 1, 2.5, 10)  # upper bounds [s]

    def __init__(self) -> None:
        self.registry = CollectorRegistry()
        directory = os.environ.get(MULTIPROCESS_DIR)
        if directory:
            MultiProcessCollector(self.registry, path=directory)
        own = None if directory else self.registry  # multiprocess: exposed through the files, not the objects
        self._requests = Counter(
            "rotor_http_requests", "HTTP requests answered", ["method", "route", "status"], registry=own
        )
        self._latency = Histogram(
            "rotor_http_request_duration_seconds", "Time to answer a request [s]", ["method", "route"],
            registry=own, buckets=self.BUCKETS,
        )
        self._children: dict[tuple[str, str, str], tuple[Counter, Histogram]] = {}

    def record(self, method: str, route: str, status: str, seconds: float) -> None:
        """Count the request and observe its latency [s]."""
        if method not in METHODS:
            method = OTHER_METHOD
        key = (method, route, status)
        children = self._children.get(key)
        if children is None:  # labels() checks and converts the label values: once per label set
            children = self._children[key] = (self._requests.labels(*key), self._latency.labels(method, route))
        children[0].inc()
        children[1].observe(seconds)


@contextmanager
def multiprocess_directory() -> Iterator[str]:
    """A fresh ``PROMETHEUS_MULTIPROC_DIR`` for the worker processes started inside the block (they inherit the
    environment), removed with its files afterwards. A directory left from an earlier run would add its counts."""
    directory = tempfile.mkdtemp(prefix="rotor-metrics-")
    previous = os.environ.get(MULTIPROCESS_DIR)
    os.environ[MULTIPROCESS_DIR] = directory
    try:
        yield directory
    finally:
        if previous is None:
            os.environ.pop(MULTIPROCESS_DIR, None)
        else:
            os.environ[MULTIPROCESS_DIR] = previous
        shutil.rmtree(directory, ignore_errors=True)
