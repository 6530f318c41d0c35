"""What runs in the heavy-request worker processes of ``service.execution``.

The forkserver that forks the workers imports this module once (after ``service.main``), so every worker starts
with the service loaded and the unit registry built (about a second of work, not repeated per worker).
"""

from __future__ import annotations

import ctypes
import ctypes.util
import gc
import os
import resource
import traceback
import warnings
from collections.abc import Callable
from dataclasses import dataclass

from pydantic import BaseModel

from . import units
from .rotor_cache import RotorCache

units.registry()  # built here once for every worker (the server process builds it in create_app)
_rotors: RotorCache | None = None


#: The workers' scheduling priority below the server's: where they and the event loop want the same core, the loop
#: runs first (POSIX nice values).
NICENESS = 10


def start(memory_bytes: int, cache_entries: int, cache_bytes: int) -> None:
    """Set up a worker: a lower priority than the server's; its own rotor cache; the objects it starts with exempt
    from garbage collection (collecting the whole imported service takes about 0.1 s); an address space that may
    grow by ``memory_bytes`` (0: any)."""
    global _rotors
    if os.nice(0) < NICENESS:  # a worker forked by a forkserver started at that priority has it already
        os.nice(NICENESS - os.nice(0))
    _rotors = RotorCache(cache_entries, cache_bytes)
    gc.freeze()
    if memory_bytes:
        ceiling = address_space() + memory_bytes
        resource.setrlimit(resource.RLIMIT_AS, (ceiling, ceiling))


def address_space() -> int:
    """The process's virtual memory size [bytes] (Linux: /proc/self/statm, in pages)."""
    with open("/proc/self/statm") as statm:
        return int(statm.read().split()[0]) * resource.getpagesize()


def perform(function: Callable[..., BaseModel], args: tuple, filters: list) -> bytes | Failure:
    """One heavy request: ``function(*args, rotors=...)`` serialised to JSON as the lean route handler does, or
    its error in a form that crosses the process boundary. The server's warning filters apply (a test's errors
    stay errors). Freed memory goes back to the system afterwards."""
    try:
        with warnings.catch_warnings():
            warnings.filters[:] = filters
            result = function(*args, rotors=_rotors)
            return type(result).__pydantic_serializer__.to_json(result)
    except BaseException as error:  # noqa: BLE001 - every error is answered by the server, as it is inline
        return Failure.of(error)
    finally:
        release_memory()


def release_memory() -> None:
    """Return freed heap memory to the system: collect cycles, then glibc's ``malloc_trim`` where there is one."""
    gc.collect()
    if _malloc_trim is not None:
        _malloc_trim(0)


def _find_malloc_trim():
    name = ctypes.util.find_library("c")
    try:
        return getattr(ctypes.CDLL(name), "malloc_trim", None) if name else None
    except OSError:
        return None


_malloc_trim = _find_malloc_trim()


@dataclass(frozen=True)
class Failure:
    """An exception, carried across the process boundary as its class, arguments and attributes (the service's
    exceptions take keyword-only arguments, which pickle cannot rebuild), with its traceback."""

    kind: type[BaseException]
    args: tuple
    state: dict
    trace: str

    @classmethod
    def of(cls, error: BaseException) -> Failure:
        return cls(type(error), error.args, dict(vars(error)), "".join(traceback.format_exception(error)))

    def rebuilt(self) -> BaseException:
        """The exception again, with the worker's traceback as a note."""
        error = self.kind.__new__(self.kind, *self.args)
        error.args = self.args
        vars(error).update(self.state)
        error.add_note(f"in a heavy-request worker:\n{self.trace}")
        return error
