"""Spec fuzzing: schemathesis generates requests from the app's own OpenAPI schema and sends them in-process
(ASGI, no network) to every operation except /metrics and the docs.

Checks on every response:

- no 5xx (schemathesis ``not_a_server_error``; in-process an unhandled exception propagates and fails the
  case the same way);
- the response conforms to the schema declared for its status code (``response_schema_conformance``);
- every 4xx is ``application/problem+json`` (:func:`errors_are_problem_json`).

Each operation is one test named after its operationId (``test_axial_bemt``; one test function per operation
because schemathesis's own per-operation items share a single node id under pytest 9), run through
schemathesis's whole pipeline: the schema's examples, the coverage phase (the boundaries of every constraint,
positive and negative) and hypothesis fuzzing with positive (schema-valid) and negative (schema-violating)
requests. Few of those requests are valid (about 2% answered 200 in a default run: random bodies rarely meet every
constraint), so ``test_perturbed_example`` fuzzes valid ones too: each example body of the schema with every number
scaled by a random factor in [0.5, 2], through the same checks (about 70% answer 200). The last lines of the module's
output count the requests sent, the statuses seen and the share that answered 200, for the schema's cases and the
perturbed examples apart.

Requests the fuzzer failed on are kept in ``FINDINGS`` and replayed on every run (``test_fuzz_finding``); an
operation with a bug that has to be fixed in service/ or rotor_engine/ is listed in ``KNOWN_BUGS`` and marked
xfail narrowly (see there).

``FUZZ_EXAMPLES`` sets hypothesis's ``max_examples`` per operation (default 100: about 9,000 requests, 25–45 s
on 2 cores). A longer run (1,000: ~13,000 requests, about 2.5 minutes), and one operation only::

    FUZZ_EXAMPLES=1000 HYPOTHESIS_PROFILE=long python3 tasks.py test tests/api/test_fuzz.py
    FUZZ_EXAMPLES=5000 HYPOTHESIS_PROFILE=long python3 tasks.py test tests/api/test_fuzz.py -k bemt

The default (``ci``) hypothesis profile is derandomized: every run draws the same cases, keeps no example
database and ignores ``--hypothesis-seed``. ``HYPOTHESIS_PROFILE=long`` draws at random, and then a failure is
kept in ``.hypothesis/`` and replayed first on the next run, and ``--hypothesis-seed=N`` repeats a run exactly.
A failure prints the (shrunk) request as a ``curl`` command and the exception or response; add a request it
finds to ``FINDINGS`` below so that every run replays it.
Against a live server (production settings, where the engine's RuntimeWarnings are not errors), the CLI::

    schemathesis run http://127.0.0.1:8000/openapi.json --exclude-path-regex '^/(metrics|docs|redoc)' \
        -c not_a_server_error,response_schema_conformance -n 300 --max-time 300
"""

from __future__ import annotations

import os
from collections import Counter
from urllib.parse import parse_qsl

import pytest

schemathesis = pytest.importorskip("schemathesis", minversion="4.0",
                                   reason="schemathesis>=4 is not installed (it belongs in the test extra)")

from hypothesis import HealthCheck, example, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402
from schemathesis.checks import not_a_server_error  # noqa: E402
from schemathesis.specs.openapi.checks import response_schema_conformance  # noqa: E402

from service.config import Settings  # noqa: E402
from service.examples import EXAMPLES  # noqa: E402
from service.main import create_app  # noqa: E402

FUZZ_EXAMPLES = int(os.environ.get("FUZZ_EXAMPLES", "100"))

#: Not part of the JSON API: Prometheus text exposition and the interactive docs.
EXCLUDED_PATHS = r"^/(metrics|docs|redoc|openapi\.json)"

APP = create_app(Settings(max_sweep_points=10_000, max_body_bytes=1_048_576, log_level="WARNING"))
SCHEMA = schemathesis.openapi.from_asgi("/openapi.json", APP).exclude(path_regex=EXCLUDED_PATHS)
OPERATIONS = sorted((op.ok().path, op.ok().method.upper()) for op in SCHEMA.get_all_operations())

#: Operations with a known service bug that the fuzzer finds, which this test cannot fix: label -> the bug. Such
#: an operation still runs every case; it is marked xfail(strict=False, raises=RuntimeWarning), so it reports
#: XFAIL while the bug is there and XPASS once fixed, and any OTHER failure (a 5xx, a schema violation, a 4xx that
#: is not problem+json) still fails it. Its run reports one failure rather than all (report_multiple_bugs=False),
#: so that the single exception is what ``raises`` looks at. Remove the entry when the bug is fixed.
#: The engine's RuntimeWarnings are errors under this project's pytest configuration (filterwarnings in
#: pyproject.toml), so in-process they surface as a 500; the same requests get a 422 from a live server.
KNOWN_BUGS: dict[str, str] = {}


def errors_are_problem_json(ctx, response, case) -> None:
    """Every 4xx answer is an RFC 9457 problem document (``application/problem+json``)."""
    if 400 <= response.status_code < 500:
        content_type = (response.headers.get("content-type") or [""])[0]
        assert content_type.split(";")[0].strip().lower() == "application/problem+json", (
            f"{response.status_code} answered with content-type {content_type!r}, not application/problem+json")


CHECKS = [not_a_server_error, response_schema_conformance, errors_are_problem_json]

#: Requests sent per operation label, and per status code, in this run (printed at the end of the module); the
#: perturbed examples' statuses apart.
SENT: Counter[str] = Counter()
STATUSES: Counter[int] = Counter()
PERTURBED: Counter[int] = Counter()


def _statuses(counts: Counter[int]) -> str:
    total = sum(counts.values())
    return (", ".join(f"{code}: {n}" for code, n in sorted(counts.items()))
            + f"; {counts[200] / max(total, 1):.1%} answered 200")


@pytest.fixture(scope="module", autouse=True)
def _report_cases_sent(request):
    yield
    reporter = request.config.pluginmanager.get_plugin("terminalreporter")
    lines = []
    if SENT:
        lines.append(f"\nfuzz: {sum(SENT.values())} requests over {len(SENT)} operations "
                     f"(FUZZ_EXAMPLES={FUZZ_EXAMPLES}): "
                     + ", ".join(f"{label} {n}" for label, n in sorted(SENT.items()))
                     + "; statuses " + _statuses(STATUSES))
    if PERTURBED:
        lines.append(f"fuzz: {sum(PERTURBED.values())} perturbed examples: statuses {_statuses(PERTURBED)}")
    capture = request.config.pluginmanager.get_plugin("capturemanager")
    if reporter is not None and capture is not None:
        with capture.global_and_fixture_disabled():  # on the terminal, not in the teardown's captured output
            for line in lines:
                reporter.write_line(line)


def _operation_test(path: str, method: str):
    """One test function per operation, so each has its own pytest node id (``test_axial_bemt``): schemathesis
    runs its whole pipeline on it, the schema's examples, the coverage phase (every constraint's boundaries,
    positive and negative) and hypothesis fuzzing (positive and negative)."""
    label = f"{method} {path}"
    operation_id = APP.openapi()["paths"][path][method.lower()]["operationId"]

    @SCHEMA.include(path=path, method=method).parametrize()
    @settings(max_examples=FUZZ_EXAMPLES, deadline=None, report_multiple_bugs=label not in KNOWN_BUGS,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much, HealthCheck.data_too_large])
    def test(case):
        SENT[label] += 1
        response = case.call_and_validate(checks=CHECKS)
        STATUSES[response.status_code] += 1

    test.__name__ = test.__qualname__ = f"test_{operation_id}"
    test.__doc__ = f"Fuzz {label}."
    if label in KNOWN_BUGS:
        test = pytest.mark.xfail(reason=KNOWN_BUGS[label], strict=False, raises=RuntimeWarning)(test)
    return test


for _path, _method in OPERATIONS:
    _test = _operation_test(_path, _method)
    globals()[_test.__name__] = _test
del _path, _method, _test


#: Requests the fuzzer failed on (as hypothesis shrank them), replayed on every run with the same checks, so a
#: known bug shows whatever the random draw: (operation label, JSON body). The label's KNOWN_BUGS entry, if any,
#: marks the replay xfail in the same narrow way.
FINDINGS = [
    # OverflowError in the drag-polynomial validator (d1**2 overflows) -> 500; fixed by bounding the coefficients
    ("POST /v1/axial/blade-element", {"rotor": {
        "blade_count": 1, "chord": 0.0, "radius": 1.0,
        "airfoil": {"drag_coefficients": [0.0, 1.3407807929942597e+154, 1.0]}}}),
    ("POST /v1/axial/bemt", {"rotor": {"blade_count": 1, "chord": "", "radius": "",
                                       "airfoil": {"drag_coefficients": [0.0, 1.3407807929942597e+154, 1.0]}}}),
    # subnormal chord / ct / root cut-out: engine RuntimeWarnings (0/0, overflow) -> 500 under this project's
    # filterwarnings; fixed by lower bounds in the schema (chord >= 0.001 m, ct >= 1e-5, root_cutout >= 0.01)
    ("POST /v1/autorotation", {"collective": 0.0, "rotor": {"blade_count": 1, "chord": 5e-324, "radius": 1.0},
                               "weight": 1.0}),
    ("POST /v1/axial/envelope", {"rotor": {"blade_count": 1, "chord": 2.225073858507203e-309, "radius": 1.0,
                                           "omega": 1.0}, "weight": 0.25}),
    ("POST /v1/axial/envelope", {"rotor": {"blade_count": 1, "chord": 2.225073858507203e-309, "radius": 1.0,
                                           "omega": 1.0}, "weight": 1.0}),
    ("POST /v1/design/optimum-hover-rotor", {"blade_count": 1, "radius": 1.0, "tip_speed": 1.0, "airfoil": {},
                                             "atmosphere": None, "ct": 5e-324}),
    ("POST /v1/design/optimum-hover-rotor", {"blade_count": 1, "radius": 1.0, "tip_speed": 1.0, "airfoil": {},
                                             "atmosphere": None, "ct": 0.0625, "design_lift_coefficient": 1.0,
                                             "root_cutout": 5e-324}),
    ("POST /v1/design/optimum-hover-rotor", {"blade_count": 1, "radius": 0.01, "tip_chord": 5e-324, "tip_speed": 1.0}),
    # lift-curve slope 1e-15 /rad: the mean angle of attack 6 C_T/(sigma a) overflows the drag polynomial -> 500;
    # fixed by bounding the slope (0.5 <= a <= 10 /rad)
    ("POST /v1/autorotation", {"rotor": {"radius": 0.4, "blade_count": 4, "chord": 0.4, "twist": -2.0,
                                         "tip_speed": 2.0, "airfoil": {"lift_curve_slope": 1e-15}},
                               "weight": 0.4, "collective": -2.0}),
    # found by the guard-rail property test: a twist of 4.5e-228 deg at zero collective gives C_T ~ 1e-230, whose
    # ideal induced power C_T lambda_i underflows to 0: kappa = 0/0 -> RuntimeWarning -> 500 under filterwarnings;
    # fixed by leaving kappa undefined (NaN) there, which the service answers as a 422 naming the field
    ("POST /v1/axial/bemt", {"rotor": {"radius": 1.0, "blade_count": 1, "chord": 1.0,
                                       "twist": 4.5486061683091316e-228, "tip_speed": 100.0},
                             "collective": 0.0, "climb_rate": 0.0}),
    # found by the outside review of issue 12 (500s the fuzzer had not drawn), replayed here with the fuzzer's checks:
    # pint overflowed evaluating the unit (OverflowError); fixed by the unit grammar (exponents |n| <= 4)
    ("POST /v1/axial/momentum", {"thrust": 71172, "radius": "1 km**300/m**299"}),
    # a C81 header count of 5,000 digits broke int() (Python's digit limit); fixed by the readers' table sizes
    ("POST /v1/airfoils/parse", {"c81": "FREE 1" + "0" * 5000 + " 3 1 3 1 2\n"}),
    # an XFOIL Reynolds number "1.000 e 400" overflowed 10.0 ** 400; fixed by reading it as a float and refusing inf
    ("POST /v1/airfoils/parse", {"xfoil": [" Mach = 0.3  Re = 1.000 e 400\n alpha CL CD\n 0 0 0.01\n 5 0.5 0.01\n"]}),
    # angles of attack of +-1e-300 deg made the lift-curve fit singular (LinAlgError); fixed by a minimum angle step
    ("POST /v1/airfoils/parse", {"c81": "T 1 2 1 2 1 2\n0\n-1e-300 -0.1\n1e-300 0.1\n0\n-1 0.01\n1 0.01\n0\n"
                                        "-1 0\n1 0\n"}),
]


def _finding_params():
    for number, (label, body) in enumerate(FINDINGS):
        marks = ([pytest.mark.xfail(reason=KNOWN_BUGS[label], strict=False, raises=RuntimeWarning)]
                 if label in KNOWN_BUGS else [])
        yield pytest.param(label, body, id=f"{label}-{number}", marks=marks)


@pytest.mark.parametrize(("label", "body"), list(_finding_params()))
def test_fuzz_finding(label, body):
    """A request the fuzzer once failed on, with the fuzzer's checks."""
    method, path = label.split(" ", 1)
    case = SCHEMA[path][method].Case(body=body, media_type="application/json")
    SENT[label] += 1
    response = case.call_and_validate(checks=CHECKS)
    STATUSES[response.status_code] += 1


def test_fuzzing_covers_every_api_operation():
    """The exclusion removes exactly /metrics (the docs are not in the schema): a new router is fuzzed without
    edits here."""
    labels = {f"{method} {path}" for path, method in OPERATIONS}
    documented = {f"{method.upper()} {path}" for path, item in APP.openapi()["paths"].items() for method in item}
    assert labels == documented - {"GET /metrics"}
    assert {"POST /v1/axial/bemt", "POST /v1/autorotation", "GET /v1/axial/induced-velocity-curve",
            "GET /livez", "GET /readyz"} <= labels
    assert all(f"test_{APP.openapi()['paths'][path][method.lower()]['operationId']}" in globals()
               for path, method in OPERATIONS)


#: The schema's example requests that have a body (the perturbations start from each).
BODY_EXAMPLES = [(method, path, body) for method, path, body in EXAMPLES if body is not None]


def perturbed(value):
    """A strategy of ``value`` with every number scaled by a factor in [0.5, 2] (an integer rounded, so counts
    stay integers), strings and booleans kept."""
    if isinstance(value, bool) or not isinstance(value, int | float | list | dict):
        return st.just(value)
    if isinstance(value, int | float):
        factor = st.floats(0.5, 2.0)
        return factor.map(lambda f: round(value * f)) if isinstance(value, int) else factor.map(lambda f: value * f)
    if isinstance(value, list):
        return st.tuples(*map(perturbed, value)).map(list)
    return st.fixed_dictionaries({key: perturbed(item) for key, item in value.items()})


@pytest.mark.parametrize(("method", "path", "body"), BODY_EXAMPLES, ids=[f"{m} {p}" for m, p, _ in BODY_EXAMPLES])
def test_perturbed_example(method, path, body):
    """Valid requests fuzzed: an example body with perturbed numbers (the example itself first), with the fuzzer's
    checks: no 5xx, the answer conforms to its schema, a 4xx is problem+json."""
    operation_path, _, query = path.partition("?")
    operation = SCHEMA[operation_path][method]
    parameters = dict(parse_qsl(query)) or None

    @settings(max_examples=max(FUZZ_EXAMPLES // 5, 1), deadline=None,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
    @given(perturbed(body))
    @example(body)
    def run(case_body):
        case = operation.Case(body=case_body, query=parameters, media_type="application/json")
        response = case.call_and_validate(checks=CHECKS)
        PERTURBED[response.status_code] += 1

    run()
