"""The documented example requests and answers (docs/examples.md) are what the service really answers, and the
README stays a short front page whose endpoint table lists every route."""

import json
from pathlib import Path

import pytest

from service.main import create_app
from tests.api.readme_examples import BLOCK, answers, readme_section

STALE = "docs/examples.md is stale: run `python3 tasks.py examples`"


def test_readme_examples_match_the_service():
    blocks = [json.loads(b) for b in BLOCK.findall(readme_section())]
    expected = []
    for _, _, body, answer in answers():
        expected += [answer] if body is None else [body, answer]
    assert len(blocks) == len(expected), STALE
    for shown, real in zip(blocks, expected, strict=True):
        _assert_close(shown, real, "")


def _assert_close(shown, real, where: str) -> None:
    """Equal JSON, floats to 1e-9 relative (last digits may differ between numpy builds)."""
    if isinstance(real, dict):
        assert isinstance(shown, dict) and shown.keys() == real.keys(), f"{STALE} ({where})"
        for key in real:
            _assert_close(shown[key], real[key], f"{where}.{key}")
    elif isinstance(real, list):
        assert isinstance(shown, list) and len(shown) == len(real), f"{STALE} ({where})"
        for i, (a, b) in enumerate(zip(shown, real, strict=True)):
            _assert_close(a, b, f"{where}[{i}]")
    elif isinstance(real, float):
        assert shown == pytest.approx(real, rel=1e-9, abs=1e-12), f"{STALE} ({where})"
    else:
        assert shown == real, f"{STALE} ({where})"


README = Path(__file__).resolve().parents[2] / "README.md"


def test_readme_is_a_short_front_page():
    assert len(README.read_bytes()) < 10_240


def test_readme_endpoint_table_lists_every_route():
    table = README.read_text(encoding="utf-8").split("## Endpoints", 1)[1].split("\n## ", 1)[0]
    paths = {route.path for route in create_app().routes if getattr(route, "path", "").startswith("/v1/")}
    missing = sorted(p for p in paths if f"`{next(iter(_methods(p)))} {p}`" not in table and f" {p}`" not in table)
    assert not missing, f"README's endpoint table lacks {missing}"


def _methods(path):
    return [m for r in create_app().routes if getattr(r, "path", None) == path for m in r.methods]
