#!/usr/bin/env python3
"""Task runner that needs nothing but Python 3.11+.

    python3 tasks.py serve     set up .venv and serve on 127.0.0.1:8000 (python -m service)
    python3 tasks.py test      set up .venv with the test extra and run the whole test suite
    python3 tasks.py openapi   regenerate openapi/openapi.json from the app
    python3 tasks.py examples  re-render the README's example requests and responses
    python3 tasks.py bench     run the benchmarks (prints ratios measured in the same run)
    python3 tasks.py lint      ruff (the rules and line length of pyproject.toml)

Extra arguments after the task go to the underlying command (e.g. ``tasks.py test -k momentum``).
"""

from __future__ import annotations

import hashlib
import os
import subprocess
import sys
import venv
from pathlib import Path

ROOT = Path(__file__).resolve().parent
VENV = ROOT / ".venv"
BIN = VENV / ("Scripts" if os.name == "nt" else "bin")
PYTHON = BIN / "python"


def ensure_venv(extras: str = "") -> None:
    """Create .venv and install the project (editable) when pyproject.toml or the extras changed."""
    if sys.version_info < (3, 11):  # noqa: UP036 - tasks.py runs under whichever python3 the machine has
        sys.exit("Python 3.11 or newer is needed")
    if not PYTHON.exists():
        venv.EnvBuilder(with_pip=True).create(VENV)
    stamp = VENV / ".installed"
    digest = hashlib.sha256((ROOT / "pyproject.toml").read_bytes() + extras.encode()).hexdigest()
    if stamp.exists() and stamp.read_text() == digest:
        return
    subprocess.run([PYTHON, "-m", "pip", "install", "--quiet", "--upgrade", "pip"], check=True)
    target = f".[{extras}]" if extras else "."
    subprocess.run([PYTHON, "-m", "pip", "install", "--quiet", "-e", target], check=True, cwd=ROOT)
    stamp.write_text(digest)


def run(*command: str | Path) -> int:
    return subprocess.run([str(c) for c in command], cwd=ROOT).returncode


def main(argv: list[str]) -> int:
    task, extra = (argv[0], argv[1:]) if argv else ("help", [])
    if task == "serve":
        ensure_venv("test")
        return run(PYTHON, "-m", "service", *extra)
    if task == "test":
        ensure_venv("test")
        code = run(PYTHON, "-m", "pytest", *extra)
        if code == 5:
            print("pytest collected no tests: treating that as a failure", file=sys.stderr)
            return 1
        return code
    if task == "openapi":
        ensure_venv("test")
        return run(PYTHON, "-m", "service.openapi_export")
    if task == "examples":
        ensure_venv("test")
        return run(PYTHON, "-m", "tests.api.readme_examples")
    if task == "lint":
        ensure_venv("test")
        checked = ("rotor_engine", "service", "rotor_client", "tests", "benchmarks", "tools", "tasks.py")
        return run(PYTHON, "-m", "ruff", "check", *checked, *extra)
    if task == "bench":
        ensure_venv("test")
        return run(PYTHON, "benchmarks/run.py", *extra)
    print(__doc__)
    return 0 if task == "help" else 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
