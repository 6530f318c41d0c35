"""requirements.lock, the container's exact versions, in step with pyproject.toml and with the environment the
tests run in (tasks.py installs the project with the lock as its constraints)."""

import importlib.metadata
import re
import tomllib
from pathlib import Path

import pytest
from packaging.markers import default_environment
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name

ROOT = Path(__file__).resolve().parent.parent
REGENERATE = "regenerate it with `python3 tasks.py lock`"


def _pins() -> dict[str, str]:
    """{canonical name: version} of the lock's lines; every line that is not a comment is one exact pin."""
    pins = {}
    for line in (ROOT / "requirements.lock").read_text().splitlines():
        if not line.strip() or line.startswith("#"):
            continue
        match = re.fullmatch(r"([A-Za-z0-9][A-Za-z0-9._-]*)==([0-9A-Za-z.+!-]+)", line)
        assert match, f"not an exact pin: {line!r}"
        name = canonicalize_name(match[1])
        assert name not in pins, f"{name} pinned twice"
        pins[name] = match[2]
    return pins


PINS = _pins()
RUNTIME = [Requirement(text) for text in
           tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["dependencies"]]
LINUX_311 = default_environment() | {"sys_platform": "linux", "platform_system": "Linux", "os_name": "posix",
                                     "python_version": "3.11", "implementation_name": "cpython",
                                     "platform_python_implementation": "CPython"}  # the container's interpreter


@pytest.mark.parametrize("requirement", RUNTIME, ids=str)
def test_every_runtime_dependency_is_pinned_within_its_specifier(requirement):
    name = canonicalize_name(requirement.name)
    assert name in PINS, f"{name} is a dependency in pyproject.toml but not in requirements.lock: {REGENERATE}"
    assert requirement.specifier.contains(PINS[name], prereleases=True), (
        f"requirements.lock pins {name}=={PINS[name]}, outside pyproject.toml's {requirement}: {REGENERATE}")


def _requirements_of(name: str, extras: set[str]) -> list[Requirement]:
    """What the installed distribution ``name`` requires on the container's platform, with ``extras``."""
    wanted = []
    for text in importlib.metadata.requires(name) or []:
        requirement = Requirement(text)
        marker = requirement.marker
        if marker is None or any(marker.evaluate(LINUX_311 | {"extra": extra}) for extra in extras | {""}):
            wanted.append(requirement)
    return wanted


def test_the_lock_is_closed_under_the_installed_packages_requirements():
    """Starting from pyproject.toml's dependencies (with their extras, uvicorn[standard]), every requirement of every
    package reached is pinned, within its specifier: the lock installs with ``--no-deps`` and still misses nothing.
    The requirements are read from the installed packages' metadata, not from the resolver that wrote the lock."""
    reached, queue = set(), [(r, set(r.extras)) for r in RUNTIME]
    while queue:
        requirement, extras = queue.pop()
        name = canonicalize_name(requirement.name)
        assert name in PINS, f"{name} (required as {requirement}) is missing from requirements.lock: {REGENERATE}"
        assert requirement.specifier.contains(PINS[name], prereleases=True), (
            f"{name}=={PINS[name]} does not satisfy {requirement}: {REGENERATE}")
        if (name, frozenset(extras)) in reached:
            continue
        reached.add((name, frozenset(extras)))
        queue += [(r, set(r.extras)) for r in _requirements_of(name, extras)]
    assert {name for name, _ in reached} == set(PINS), "requirements.lock pins packages nothing requires"


@pytest.mark.parametrize("name", sorted(PINS))
def test_the_environment_runs_the_locked_versions(name):
    """The tests run against what the container installs. tasks.py installs the project with
    ``-c requirements.lock``; an environment set up otherwise fails here, naming the package."""
    try:
        installed = importlib.metadata.version(name)
    except importlib.metadata.PackageNotFoundError:
        pytest.fail(f"{name} is locked at {PINS[name]} but not installed: run `python3 tasks.py test` to set up "
                    ".venv from the lock")
    assert installed == PINS[name], (f"{name} {installed} is installed, the lock pins {PINS[name]}: reinstall with "
                                     "`pip install -c requirements.lock -e .[test]` or, if the newer version is "
                                     f"wanted, {REGENERATE}")
