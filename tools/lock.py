#!/usr/bin/env python3
"""Write requirements.lock: the exact versions of the runtime dependencies, as pip's resolver picks them.

    python3 tasks.py lock          (or: python tools/lock.py)

Runs ``pip install --dry-run --ignore-installed --report`` on the project (its runtime dependencies only, no
extras) with the interpreter that runs this script, and writes every package of the resolution but the project
itself as ``name==version``, sorted. The container installs the file (Dockerfile); tests/test_lock.py checks it
against pyproject.toml. Resolve with CPython 3.11 on Linux x86_64, the container's platform, so the environment
markers (uvloop's, for one) select the same packages there.
"""

from __future__ import annotations

import json
import platform
import re
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
LOCK = ROOT / "requirements.lock"
PROJECT = "rotor-aeromechanics-service"
HEADER = """\
# The exact versions the container installs (Dockerfile: pip install --no-deps -r requirements.lock), resolved by
# pip from pyproject.toml's runtime dependencies on CPython {python} / {system} {machine}.
# Regenerate with `python3 tasks.py lock` after changing the dependencies; tests/test_lock.py keeps the two in step.
"""


def canonical(name: str) -> str:
    """A distribution name as PEP 503 normalises it (``Pebble`` -> ``pebble``, ``typing_extensions`` ->
    ``typing-extensions``)."""
    return re.sub(r"[-_.]+", "-", name).lower()


def resolve() -> dict[str, str]:
    """{canonical name: version} of the packages pip would install for the project in an empty environment."""
    with tempfile.TemporaryDirectory() as scratch:
        report = Path(scratch) / "report.json"
        subprocess.run([sys.executable, "-m", "pip", "install", "--dry-run", "--ignore-installed", "--quiet",
                        "--report", str(report), str(ROOT)], check=True, cwd=scratch)
        installs = json.loads(report.read_text())["install"]
    return {canonical(item["metadata"]["name"]): item["metadata"]["version"] for item in installs
            if canonical(item["metadata"]["name"]) != PROJECT}


def main() -> None:
    pins = resolve()
    header = HEADER.format(python=platform.python_version(), system=platform.system(), machine=platform.machine())
    LOCK.write_text(header + "".join(f"{name}=={pins[name]}\n" for name in sorted(pins)))
    print(f"{LOCK.relative_to(ROOT)}: {len(pins)} packages")


if __name__ == "__main__":
    main()
