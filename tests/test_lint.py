"""The code passes ruff with the project's rules (pyproject.toml: line length, pyflakes, bugbear, isort, pyupgrade),
so a lint regression fails the suite, and CI, like any other test. Same check as ``python3 tasks.py lint``."""

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def test_ruff_reports_nothing():
    checked = ["rotor_engine", "service", "rotor_client", "tests", "benchmarks", "tools", "tasks.py"]
    result = subprocess.run([sys.executable, "-m", "ruff", "check", *checked], cwd=ROOT, capture_output=True,
                            text=True, timeout=120)
    assert result.returncode == 0, result.stdout + result.stderr
