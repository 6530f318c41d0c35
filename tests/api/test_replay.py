"""The replay harness of issue 11 (tools/replay.py): behaviour unchanged against a baseline revision.

The replay itself is slow (both apps answer about 2,000 requests) and needs the baseline commit, which a shallow
clone lacks: it runs only with ``ROTOR_REPLAY=1`` (``ROTOR_REPLAY=1 python3 tasks.py test -m replay``), against
``ROTOR_REPLAY_BASELINE`` (default: the harness's baseline, the revision before the reorganisation, which the
reorganisation answered byte for byte; later releases changed answers on purpose, see CHANGELOG.md, so a replay
of today's tree names a recent baseline). ``ROTOR_REPLAY_TOLERANCE`` compares numbers to that relative tolerance
instead of bytes, with the solvers' ``iterations`` counts exempt (a better start changes them, not the answer).
The other tests check the harness's corpus and its comparison on answers written here by hand.
"""

import base64
import json
import os
import subprocess

import pytest

from tools import replay


def _answer(body: dict, status: int = 200, content_type: str = "application/json") -> dict:
    """An answer as a side reports it."""
    raw = json.dumps(body, separators=(",", ":")).encode()
    headers = [["content-length", str(len(raw))], ["content-type", content_type], ["x-request-id", "abc"]]
    return {"status": status, "headers": headers, "body": base64.b64encode(raw).decode()}


def _baseline_present(baseline: str) -> bool:
    found = subprocess.run(["git", "cat-file", "-e", f"{baseline}^{{commit}}"], cwd=replay.ROOT,
                           capture_output=True)
    return found.returncode == 0


@pytest.mark.replay
@pytest.mark.skipif(os.environ.get("ROTOR_REPLAY") != "1", reason="set ROTOR_REPLAY=1 to replay against the baseline")
def test_the_working_tree_answers_every_request_as_the_baseline(capsys):
    baseline = os.environ.get("ROTOR_REPLAY_BASELINE", replay.DEFAULT_BASELINE)
    if not _baseline_present(baseline):
        pytest.skip(f"baseline {baseline} is not in this clone")
    arguments = ["--show", "40", "--baseline", baseline]
    if "ROTOR_REPLAY_TOLERANCE" in os.environ:
        arguments += ["--tolerance", os.environ["ROTOR_REPLAY_TOLERANCE"], "--absolute", "iterations=1e9"]
    status = replay.main(arguments)
    out = capsys.readouterr().out
    assert status == 0, out
    assert " 0 differ" in out and " 0 elsewhere" in out


def test_the_corpus_covers_every_operation_and_the_suites_bad_input():
    from tests.api.test_bad_input import CASES, REVIEW_CASES

    spec = replay.this_tree_openapi()
    requests = replay.corpus(spec)
    assert len(requests) >= 300
    documented = {(method.upper(), path) for path, item in spec["paths"].items() for method in item}
    assert documented <= {(r.method, r.path.split("?")[0]) for r in requests}
    assert sum(r.label.startswith("bad input: ") for r in requests) == len(CASES) + len(REVIEW_CASES)
    assert requests[-1].path == "/metrics"
    assert len({r.key() for r in requests}) == len(requests)


def test_answers_differing_only_in_request_ids_are_identical():
    old = _answer({"status": 422, "detail": "thrust: must be >= 0.01", "request_id": "3f2c"}, 422,
                  "application/problem+json")
    new = _answer({"status": 422, "detail": "thrust: must be >= 0.01", "request_id": "91a3"}, 422,
                  "application/problem+json")
    new["headers"][2][1] = "another id"
    assert replay.response_differences(old, new) == []


def test_a_changed_number_is_named_by_its_json_path():
    old = _answer({"ct": [0.005, 0.00625], "units": {}})
    new = _answer({"ct": [0.005, 0.006250000000000001], "units": {}})
    assert replay.response_differences(old, new) == ["$.ct[1]: 0.00625 -> 0.006250000000000001"]


def test_key_order_and_the_sign_of_zero_are_differences():
    assert replay.response_differences(_answer({"a": 1, "b": 2}), _answer({"b": 2, "a": 1})) == [
        '$ (key order): ["a", "b"] -> ["b", "a"]'
    ]
    assert replay.response_differences(_answer({"a": 0.0}), _answer({"a": -0.0})) == ["$.a: 0.0 -> -0.0"]


def test_a_changed_status_shows_both_bodies():
    lines = replay.response_differences(_answer({"ct": 0.005}), _answer({"detail": "no"}, 422,
                                                                        "application/problem+json"))
    assert lines == ["status 200 -> 422", "content-type application/json -> application/problem+json",
                     'body {"ct":0.005} -> {"detail":"no"}']


def test_metrics_timings_are_ignored_but_request_counts_are_not():
    def metrics(count: int, seconds: float) -> dict:
        text = (f"# TYPE rotor_http_requests counter\nrotor_http_requests_total{{route=\"/livez\"}} {count}.0\n"
                f"rotor_http_request_duration_seconds_sum{{route=\"/livez\"}} {seconds}\n")
        return {"status": 200, "headers": [["content-type", "text/plain; version=0.0.4; charset=utf-8"]],
                "body": base64.b64encode(text.encode()).decode()}

    assert replay.response_differences(metrics(3, 0.01), metrics(3, 0.02)) == []
    assert replay.response_differences(metrics(3, 0.01), metrics(4, 0.01))[0].startswith("body bytes differ")


def test_openapi_differences_in_descriptions_and_new_operations_are_told_apart():
    old = {"paths": {"/a": {"post": {"description": "Old words.", "parameters": [{"maximum": 50}]}}},
           "components": {"schemas": {"A": {"type": "object"}}}}
    new = {"paths": {"/a": {"post": {"description": "Better words.", "parameters": [{"maximum": 60}]},
                            "get": {"description": "New."}},
                     "/b": {"post": {}}},
           "components": {"schemas": {"A": {"type": "object", "title": "A"}, "B": {"type": "object"}}}}
    descriptions, added, others = replay.openapi_differences(old, new)
    assert descriptions == ["$.paths./a.post.description: Old words. -> Better words."]
    assert added == ["$.components.schemas.B", "$.paths./a.get", "$.paths./b"]
    assert others == ['$.components.schemas.A.title: <absent> -> A', "$.paths./a.post.parameters[0].maximum: 50 -> 60"]


# --- --tolerance: numbers compared numerically ---------------------------------------------------------------------
# Source: answers written here by hand, with differences of known size.

def test_numbers_are_compared_by_relative_difference_per_field():
    old = _answer({"ct": [0.005, 0.00625], "iterations": 4, "solver": "closed_form"})
    new = _answer({"ct": [0.005, 0.006250000000000001], "iterations": 2, "solver": "closed_form"})
    numbers, others = replay.numeric_differences(old, new)
    numbers.sort()  # keys are compared in set order
    assert others == []
    assert [field for field, _, _ in numbers] == ["$.ct", "$.iterations"]
    (_, ct_relative, ct_absolute), (_, it_relative, it_absolute) = numbers
    assert ct_absolute == pytest.approx(8.67e-19, rel=1e-2) and ct_relative == pytest.approx(1.39e-16, rel=1e-2)
    assert (it_relative, it_absolute) == (0.5, 2.0)


def test_anything_but_a_number_still_differs_under_a_tolerance():
    numbers, others = replay.numeric_differences(_answer({"solver": "closed_form", "ct": 0.005}),
                                                 _answer({"solver": "root_finder", "ct": 0.005}))
    assert numbers == [] and others == ["$.solver: closed_form -> root_finder"]
    assert replay.numeric_differences(_answer({"ct": 0.005}), _answer({"detail": "no"}, 422)) is None


def test_the_tolerance_report_passes_within_it_and_fails_beyond_it(capsys):
    requests = [replay.Request.of("one", "POST", "/v1/axial/bemt", {"collective": 8.0})]

    def results(new_ct: float, new_residual: float) -> dict:
        return {"baseline": {"openapi": {}, "answers": [_answer({"ct": 0.00625, "residual": 1e-18})]},
                "working tree": {"openapi": {}, "answers": [_answer({"ct": new_ct, "residual": new_residual})]}}

    assert replay.tolerance_report(requests, results(0.006250000000000001, 3e-18), 1e-12, {"residual": 1e-15}, 5) == 0
    assert "1 differ in numbers within the tolerance" in capsys.readouterr().out
    assert replay.tolerance_report(requests, results(0.00625 * (1 + 1e-9), 3e-18), 1e-12, {"residual": 1e-15}, 5) == 1
    assert "1 in numbers beyond it" in capsys.readouterr().out
