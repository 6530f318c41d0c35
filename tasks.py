#!/usr/bin/env python3
"""Task runner that needs nothing but Python 3.11+.

    python3 tasks.py serve [--host H] [--port P]
                               set up .venv (runtime dependencies only) and serve (python -m service);
                               SIGTERM or Ctrl-C stops the server through its graceful drain
    python3 tasks.py test      set up .venv with the test extra and run the whole test suite
    python3 tasks.py openapi   regenerate openapi/openapi.json from the app
    python3 tasks.py examples  re-render the documented example requests and responses
    python3 tasks.py bench     run the benchmarks (prints ratios measured in the same run)
    python3 tasks.py lint      ruff (the rules and line length of pyproject.toml)
    python3 tasks.py lock      rewrite requirements.lock (the container's exact versions) from pyproject.toml
    python3 tasks.py help      this text

Extra arguments after the task go to the underlying command (e.g. ``tasks.py test -k momentum``).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import signal
import subprocess
import sys
import venv
from pathlib import Path

ROOT = Path(__file__).resolve().parent
VENV = ROOT / ".venv"
BIN = VENV / ("Scripts" if os.name == "nt" else "bin")
PYTHON = BIN / "python"
STAMP = VENV / ".installed"
LINTED = ("rotor_engine", "service", "rotor_client", "tests", "benchmarks", "tools", "tasks.py")


def ensure_venv(extras: tuple[str, ...] = ()) -> None:
    """Create .venv and install the project (editable) with ``extras``, its runtime dependencies at the exact
    versions of requirements.lock (the container's), unless the same pyproject.toml and lock are installed there
    already with at least those extras."""
    if sys.version_info < (3, 11):  # noqa: UP036 - tasks.py runs under whichever python3 the machine has
        sys.exit("Python 3.11 or newer is needed")
    if not PYTHON.exists():
        venv.EnvBuilder(with_pip=True).create(VENV)
    digest = hashlib.sha256((ROOT / "pyproject.toml").read_bytes() + (ROOT / "requirements.lock").read_bytes()
                            ).hexdigest()
    installed = _installed()
    if installed.get("pyproject") == digest and set(extras) <= set(installed.get("extras", ())):
        return
    subprocess.run([PYTHON, "-m", "pip", "install", "--quiet", "--upgrade", "pip"], check=True)
    target = f".[{','.join(extras)}]" if extras else "."
    subprocess.run([PYTHON, "-m", "pip", "install", "--quiet", "-c", "requirements.lock", "-e", target], check=True,
                   cwd=ROOT)
    STAMP.write_text(json.dumps({"pyproject": digest, "extras": sorted(extras)}))


def _installed() -> dict:
    try:
        return json.loads(STAMP.read_text())
    except (OSError, ValueError):  # no stamp, or one from an older tasks.py
        return {}


def run(*command: str | Path) -> int:
    return subprocess.run([str(c) for c in command], cwd=ROOT).returncode


def serve_command(argv: list[str]) -> tuple[list[str], dict[str, str]]:
    """The server's command line and environment for ``serve`` arguments (--host, --port)."""
    parser = argparse.ArgumentParser(prog="tasks.py serve", description="Serve the API with uvicorn.")
    parser.add_argument("--host", help="interface to bind (default: ROTOR_HOST, else 127.0.0.1)")
    parser.add_argument("--port", type=int, help="port to bind (default: ROTOR_PORT, else 8000)")
    options = parser.parse_args(argv)
    environment = dict(os.environ)
    if options.host is not None:
        environment["ROTOR_HOST"] = options.host
    if options.port is not None:
        environment["ROTOR_PORT"] = str(options.port)
    return [str(PYTHON), "-m", "service"], environment


def serve(argv: list[str]) -> int:
    """Run the server as a child, passing SIGTERM and SIGINT on to it, and return its exit code."""
    command, environment = serve_command(argv)
    ensure_venv()
    server = subprocess.Popen(command, cwd=ROOT, env=environment)

    def forward(signum, frame):
        server.send_signal(signum)

    for signum in (signal.SIGTERM, signal.SIGINT):
        signal.signal(signum, forward)
    return server.wait()


def main(argv: list[str]) -> int:
    task, extra = (argv[0], argv[1:]) if argv else ("help", [])
    if task == "serve":
        return serve(extra)
    if task == "test":
        ensure_venv(("test",))
        code = run(PYTHON, "-m", "pytest", *extra)
        if code == 5:
            print("pytest collected no tests: treating that as a failure", file=sys.stderr)
            return 1
        return code
    commands = {
        "openapi": ("-m", "service.openapi_export"),
        "examples": ("-m", "tests.api.readme_examples"),
        "lint": ("-m", "ruff", "check", *LINTED),
        "bench": ("benchmarks/run.py",),
        "lock": ("tools/lock.py",),
    }
    if task in commands:
        ensure_venv(("test",))
        return run(PYTHON, *commands[task], *extra)
    print(__doc__)
    return 0 if task in ("help", "--help", "-h") else 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
