"""The /metrics exposition: the names, labels and values other teams scrape, in one process and summed over the
workers of a real ``python -m service`` with ``ROTOR_WORKERS=2`` (prometheus_client's multiprocess mode)."""

import os
import random
import shutil
import signal
import string
import threading

import httpx
import pytest
from prometheus_client import CollectorRegistry, generate_latest
from prometheus_client.multiprocess import MultiProcessCollector
from prometheus_client.parser import text_string_to_metric_families

from service.http.metrics import MULTIPROCESS_DIR, Metrics, multiprocess_directory
from tests.api.conftest import ROTOR
from tests.api.test_server import _start_server, _stop

pytestmark = pytest.mark.anyio
REQUESTS, LATENCY = "rotor_http_requests_total", "rotor_http_request_duration_seconds"


def _samples(exposition: str) -> dict[tuple[str, tuple], float]:
    """The exposition's samples, by name and sorted labels."""
    return {(s.name, tuple(sorted(s.labels.items()))): s.value
            for family in text_string_to_metric_families(exposition) for s in family.samples}


def test_the_exposition_keeps_its_names_labels_and_bucket_semantics():
    """Counts by method, route and status; latency buckets count the observations <= le (values by hand)."""
    metrics = Metrics()
    for seconds in (0.0003, 0.0005, 0.0007, 0.3, 2.5, 20.0):
        metrics.record("POST", "/v1/a", "200", seconds)
    metrics.record("POST", "/v1/a", "422", 0.002)
    metrics.record("GET", "/livez", "200", 0.0001)
    text = generate_latest(metrics.registry).decode()
    for line in (f"# HELP {REQUESTS} HTTP requests answered", f"# TYPE {REQUESTS} counter",
                 f"# HELP {LATENCY} Time to answer a request [s]", f"# TYPE {LATENCY} histogram"):
        assert line in text.splitlines()
    samples = {key: value for key, value in _samples(text).items() if not key[0].endswith("_created")}
    a, livez = (("method", "POST"), ("route", "/v1/a")), (("method", "GET"), ("route", "/livez"))
    expected = {
        (REQUESTS, (*a, ("status", "200"))): 6,
        (REQUESTS, (*a, ("status", "422"))): 1,
        (REQUESTS, (*livez, ("status", "200"))): 1,
        (f"{LATENCY}_count", a): 7,
        (f"{LATENCY}_sum", a): 22.8035,
        (f"{LATENCY}_count", livez): 1,
        (f"{LATENCY}_sum", livez): 0.0001,
    }
    cumulative = dict(zip(["0.0005", "0.001", "0.0025", "0.005", "0.01", "0.025", "0.05", "0.1", "0.25", "1.0",
                           "2.5", "10.0", "+Inf"], [2, 3, 4, 4, 4, 4, 4, 4, 4, 5, 6, 6, 7], strict=True))
    for le, count in cumulative.items():
        expected[(f"{LATENCY}_bucket", (("le", le), *a))] = count
        expected[(f"{LATENCY}_bucket", (("le", le), *livez))] = 1
    assert samples == pytest.approx(expected, rel=1e-12)


def test_created_series_follow_prometheus_clients_switch():
    import prometheus_client

    metrics = Metrics()
    metrics.record("GET", "/livez", "200", 0.001)
    created = {name for name, _ in _samples(generate_latest(metrics.registry).decode()) if name.endswith("_created")}
    assert created == {"rotor_http_requests_created", f"{LATENCY}_created"}
    prometheus_client.disable_created_metrics()  # as PROMETHEUS_DISABLE_CREATED_SERIES does
    try:
        assert "_created" not in generate_latest(metrics.registry).decode()
    finally:
        prometheus_client.enable_created_metrics()


async def test_requests_are_labelled_by_route_template_and_unknown_paths_fold_into_one(client):
    for path in ("/nowhere", "/nowhere/else", "/v1/axial/momentum/x"):
        assert (await client.get(path)).status_code == 404
    await client.post("/v1/axial/momentum", json={"thrust": 71172, "radius": 8.18})
    samples = _samples((await client.get("/metrics")).text)
    assert samples[(REQUESTS, (("method", "GET"), ("route", "unmatched"), ("status", "404")))] == 3
    assert samples[(REQUESTS, (("method", "POST"), ("route", "/v1/axial/momentum"), ("status", "200")))] == 1
    assert {dict(labels)["route"] for name, labels in samples if name == REQUESTS} == {"unmatched",
                                                                                      "/v1/axial/momentum"}


async def test_method_names_outside_the_standard_set_fold_into_one_label_set(client):
    """Every method name a client invents becomes ``other``: 1,000 random names leave the scrape as it was after
    one (issue 12, item 6: 10,000 random methods once made 180,000 series and a 17.6 MB scrape)."""
    names = random.Random(12)
    invented = {"".join(names.choices(string.ascii_uppercase, k=names.randint(3, 12))) for _ in range(1100)}
    invented = sorted(invented - {"GET", "POST", "PUT", "DELETE", "PATCH", "HEAD", "OPTIONS"})[:1000]
    assert len(invented) == 1000  # httpx sends a method upper-cased, so no lower-case names
    await client.get("/metrics")  # the scrapes' own label set exists from here on
    await client.request(invented[0], "/livez")
    first = (await client.get("/metrics")).text
    for method in invented[1:]:
        await client.request(method, "/livez")
    scrape = (await client.get("/metrics")).text
    series = {key for key in _samples(scrape) if key[0].startswith(("rotor_http_requests", LATENCY))}
    assert series == {key for key in _samples(first) if key[0].startswith(("rotor_http_requests", LATENCY))}
    assert {dict(labels)["method"] for _, labels in series} == {"GET", "other"}
    folded = [value for (name, labels), value in _samples(scrape).items()
              if name == REQUESTS and dict(labels)["method"] == "other"]
    assert sum(folded) == 1000
    assert len(scrape) == pytest.approx(len(first), abs=200)  # only the counts' digits grow, not the series


def test_the_multiprocess_directory_is_fresh_and_removed_with_the_environment_restored(monkeypatch):
    monkeypatch.setenv(MULTIPROCESS_DIR, "/earlier/value")
    with pytest.raises(RuntimeError), multiprocess_directory() as directory:
        assert os.environ[MULTIPROCESS_DIR] == directory and os.listdir(directory) == []
        raise RuntimeError("the server failed")
    assert not os.path.exists(directory)
    assert os.environ[MULTIPROCESS_DIR] == "/earlier/value"


# --- several workers -----------------------------------------------------------------------------------------

SWEEP = {"rotor": ROTOR, "collective": [6.0 + i * 1e-4 for i in range(5000)]}  # tens of ms on the event loop
SWEPT = (("method", "POST"), ("route", "/v1/axial/blade-element"), ("status", "200"))


def _per_worker_counts(directory: str, scratch) -> list[float]:
    """Each worker's count of the sweeps, from its own counter file (prometheus_client's collector on a copy)."""
    counts = []
    for name in sorted(os.listdir(directory)):
        if name.startswith("counter_"):
            alone = scratch / name.removesuffix(".db")
            alone.mkdir(parents=True)
            shutil.copy(os.path.join(directory, name), alone)
            registry = CollectorRegistry()
            MultiProcessCollector(registry, path=str(alone))
            counts.append(_samples(generate_latest(registry).decode()).get((REQUESTS, SWEPT), 0.0))
    return counts


def _send_sweeps(base: str, count: int) -> None:
    """``count`` sweeps from four threads at once: a worker busy with one leaves the next connection to another."""
    def send(n: int) -> None:
        with httpx.Client(base_url=base, timeout=30) as c:
            for _ in range(n):
                assert c.post("/v1/axial/blade-element", json=SWEEP).status_code == 200

    threads = [threading.Thread(target=send, args=(count // 4,)) for _ in range(4)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()


@pytest.mark.server
def test_two_workers_metrics_add_up_and_their_directory_is_removed(tmp_path):
    base, process = _start_server(ROTOR_WORKERS="2", ROTOR_LARGE_SWEEP_POINTS="10000", ROTOR_INLINE_WORK="1000000000",
                                  TMPDIR=str(tmp_path))  # the sweeps stay on each worker's event loop
    try:
        (directory,) = tmp_path.glob("rotor-metrics-*")  # made by the server for its workers
        sent = 0
        while sent < 200:  # until both workers have answered sweeps (the second may still be starting)
            _send_sweeps(base, 8)
            sent += 8
            per_worker = _per_worker_counts(str(directory), tmp_path / f"scratch{sent}")
            if len(per_worker) == 2 and min(per_worker) > 0:
                break
        assert len(per_worker) == 2 and min(per_worker) > 0, per_worker
        assert sum(per_worker) == sent
        for _ in range(4):  # whichever worker answers the scrape counts every worker's requests
            with httpx.Client(base_url=base, timeout=10) as c:
                samples = _samples(c.get("/metrics").text)
            assert samples[(REQUESTS, SWEPT)] == sent
            assert samples[(f"{LATENCY}_count", SWEPT[:2])] == sent
    finally:
        process.send_signal(signal.SIGTERM)
        process.wait(30)
        _stop(process)
    assert not list(tmp_path.glob("rotor-metrics-*"))
