"""deploy/: the Kubernetes manifests' numbers follow from the service's settings (docs/deployment.md).

The settings are service/config.py's defaults with the Deployment's ROTOR_ environment applied; the memory figures
per process are the measured ones documented in docs/configuration.md ("Memory per request")."""

from pathlib import Path

import pytest
import yaml  # PyYAML: a dependency of uvicorn[standard], so in every environment of the service

from service import server
from service.config import Settings

DEPLOY = Path(__file__).resolve().parent.parent / "deploy"
MI = 2**20
#: Measured and documented in docs/configuration.md: the idle server process, an idle heavy-request worker, and
#: the heaviest allowed request (BEMT in descent, 10,000 points x 100 stations) [bytes].
IDLE_PROCESS, IDLE_WORKER, HEAVIEST_REQUEST = 200 * MI, 110 * MI, 420 * MI
#: What a request in progress may hold besides its heavy worker: its body and what is parsed from it.
BODIES_PER_REQUEST = 2
#: service/execution.py's HeavyWork.stop waits this long for the workers to stop at exit [s].
POOL_STOP_SECONDS = 10


def _manifest(name: str) -> dict:
    (document,) = yaml.safe_load_all((DEPLOY / name).read_text())
    return document


DEPLOYMENT, SERVICE, HPA = _manifest("deployment.yaml"), _manifest("service.yaml"), _manifest("hpa.yaml")
POD = DEPLOYMENT["spec"]["template"]["spec"]
(CONTAINER,) = POD["containers"]


def _settings() -> Settings:
    """The settings the pod runs with: the defaults and the container's ROTOR_ variables."""
    variables = {item["name"]: item["value"] for item in CONTAINER["env"]}
    return Settings(**{name.removeprefix("ROTOR_").lower(): value for name, value in variables.items()
                       if name.startswith("ROTOR_")})


def _bytes(quantity: str) -> int:
    units = {"Ki": 2**10, "Mi": 2**20, "Gi": 2**30}
    return int(quantity[:-2]) * units[quantity[-2:]] if quantity[-2:] in units else int(quantity)


def _cores(quantity: str) -> float:
    return int(quantity[:-1]) / 1000 if quantity.endswith("m") else float(quantity)


def test_the_memory_limit_covers_every_heavy_worker_at_its_limit_and_the_concurrency_cap():
    s = _settings()
    per_process = (IDLE_PROCESS + s.heavy_workers * (IDLE_WORKER + s.heavy_memory_bytes)
                   + s.limit_concurrency * BODIES_PER_REQUEST * s.max_body_bytes)
    limit = _bytes(CONTAINER["resources"]["limits"]["memory"])
    assert s.workers * per_process <= limit < s.workers * per_process + MI  # the sum, rounded up to a mebibyte


def test_the_memory_request_is_the_idle_pod_and_one_heaviest_request():
    s = _settings()
    idle = s.workers * (IDLE_PROCESS + s.heavy_workers * IDLE_WORKER)
    assert _bytes(CONTAINER["resources"]["requests"]["memory"]) == idle + HEAVIEST_REQUEST


def test_cpu_is_a_core_per_event_loop_requested_and_one_more_per_heavy_worker_allowed():
    s = _settings()
    assert _cores(CONTAINER["resources"]["requests"]["cpu"]) == s.workers
    assert _cores(CONTAINER["resources"]["limits"]["cpu"]) == s.workers * (1 + s.heavy_workers)


def test_the_grace_period_covers_the_drain_the_settle_the_graceful_timeout_and_the_workers_stop():
    s = _settings()
    needed = s.drain_seconds + server.SETTLE_SECONDS + s.graceful_shutdown_seconds + POOL_STOP_SECONDS
    assert needed <= POD["terminationGracePeriodSeconds"] <= needed + 10


def test_the_drain_outlasts_the_readiness_probe_noticing_it():
    readiness = CONTAINER["readinessProbe"]
    assert readiness["httpGet"]["path"] == "/readyz"
    assert readiness["periodSeconds"] * readiness["failureThreshold"] < _settings().drain_seconds


@pytest.mark.parametrize("probe", ["livenessProbe", "startupProbe"])
def test_liveness_and_startup_ask_livez(probe):
    assert CONTAINER[probe]["httpGet"] == {"path": "/livez", "port": "http"}


def test_the_ports_and_names_line_up():
    s = _settings()
    (port,) = CONTAINER["ports"]
    assert port == {"name": "http", "containerPort": s.port, "protocol": "TCP"} and s.host == "0.0.0.0"
    labels = DEPLOYMENT["spec"]["selector"]["matchLabels"]
    assert DEPLOYMENT["spec"]["template"]["metadata"]["labels"] == labels == SERVICE["spec"]["selector"]
    assert SERVICE["spec"]["ports"][0]["targetPort"] == "http"
    target = HPA["spec"]["scaleTargetRef"]
    assert (target["kind"], target["name"]) == ("Deployment", DEPLOYMENT["metadata"]["name"])
    assert HPA["spec"]["minReplicas"] >= 2  # one pod draining leaves another serving
    assert DEPLOYMENT["spec"]["strategy"]["rollingUpdate"]["maxUnavailable"] == 0


def test_the_pod_runs_as_the_images_user_on_a_read_only_root_with_a_writable_tmp():
    assert POD["securityContext"]["runAsUser"] == 10001  # the Dockerfile's useradd --uid
    assert CONTAINER["securityContext"]["readOnlyRootFilesystem"] is True
    assert {"name": "tmp", "mountPath": "/tmp"} in CONTAINER["volumeMounts"]
