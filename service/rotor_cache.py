"""Engine rotors kept per app, so requests that send the same rotor block share one ``Rotor``.

Building a rotor converts its block, parses its airfoil tables (milliseconds for a C81 table) and, on first
use, evaluates the blade's solidity moments (about 30 µs for a linear blade, most of a single-point
blade-element analysis). Engine rotors are immutable, so sharing one between requests cannot change an answer:
the key is the whole validated rotor block and the airfoils map it may reference, frozen into tuples. The cache
is bounded by entries and by the bytes its rotors hold (their numpy tables, estimated by :func:`footprint`).
"""

from __future__ import annotations

import math
import threading
from collections import OrderedDict
from collections.abc import Callable, Hashable

import numpy as np
from fastapi import Request
from pydantic import BaseModel

from rotor_engine.rotor import Rotor

#: Values a rotor block holds that stand for themselves in a key (the schema has fixed their types).
_ATOMS = frozenset({float, int, str, bool, type(None)})


def rotor_key(spec: BaseModel, airfoils: dict[str, BaseModel] | None) -> tuple:
    """Everything a rotor is built from, as a hashable value: its block and the request's named airfoils. A model
    becomes its class and its field values in declaration order, a list a tuple; so two keys are equal only when
    the validated blocks and maps are (field by field, with the types the schema gave them)."""
    if not airfoils:
        return (_frozen(spec),)
    return _frozen(spec), *[(name, _frozen(airfoil)) for name, airfoil in sorted(airfoils.items())]


def _frozen(value):
    if type(value) is float and value == 0.0:  # 0.0 == -0.0 in a tuple, but a -0.0 input can give -0.0 outputs
        return float, math.copysign(1.0, value)
    if type(value) in _ATOMS:
        return value
    if isinstance(value, BaseModel):
        return (type(value), *[v if type(v) in _ATOMS and v != 0 else _frozen(v) for v in value.__dict__.values()])
    if isinstance(value, list | tuple):
        return tuple([v if type(v) in _ATOMS and v != 0 else _frozen(v) for v in value])
    if isinstance(value, dict):
        return tuple((k, _frozen(v)) for k, v in value.items())
    hash(value)  # anything else must stand for itself (an enum member, say); a TypeError otherwise
    return value


def key_bytes(key) -> int:
    """Approximate bytes of a key: its text, 8 per other value."""
    if isinstance(key, str):
        return len(key.encode())
    if isinstance(key, tuple):
        return sum(key_bytes(item) for item in key)
    return 8


def footprint(value, seen: set[int] | None = None) -> int:
    """Approximate bytes an engine object holds: its numpy arrays, walked through object attributes (dataclass
    fields, and helpers such as scipy's interpolators), tuples, lists and dicts, each object counted once; plus a
    small allowance per other value."""
    seen = set() if seen is None else seen
    if id(value) in seen:
        return 0
    seen.add(id(value))
    if isinstance(value, np.ndarray):
        return value.nbytes
    if isinstance(value, tuple | list):
        return 64 + sum(footprint(item, seen) for item in value)
    if isinstance(value, dict):
        return 64 + sum(footprint(item, seen) for item in value.values())
    if hasattr(value, "__dict__") and not isinstance(value, type):
        return 64 + sum(footprint(item, seen) for item in vars(value).values())
    return 32


class RotorCache:
    """Least-recently-used engine rotors, bounded by entry count and by the bytes they hold (key text plus
    :func:`footprint`). Safe to use from worker threads; the rotors themselves are immutable."""

    def __init__(self, max_entries: int, max_bytes: int) -> None:
        self.max_entries, self.max_bytes = max_entries, max_bytes
        self._rotors: OrderedDict[Hashable, tuple[Rotor, int]] = OrderedDict()
        self._bytes = 0
        self._lock = threading.Lock()

    def __len__(self) -> int:
        return len(self._rotors)

    @property
    def bytes(self) -> int:
        """Bytes held by the cached rotors and their keys (estimated)."""
        return self._bytes

    def get(self, key: Hashable, build: Callable[[], Rotor]) -> Rotor:
        """The rotor stored under ``key``, or ``build()`` stored under it (a build that raises stores nothing; one
        larger than the whole budget is returned without being stored)."""
        with self._lock:
            hit = self._rotors.get(key)
            if hit is not None:
                self._rotors.move_to_end(key)
                return hit[0]
        rotor = build()  # outside the lock: a slow table parse must not hold up other requests
        size = key_bytes(key) + footprint(rotor)
        if not self.max_entries or size > self.max_bytes:
            return rotor
        with self._lock:
            if key not in self._rotors:
                self._rotors[key] = (rotor, size)
                self._bytes += size
            while len(self._rotors) > self.max_entries or self._bytes > self.max_bytes:
                _, (_, evicted) = self._rotors.popitem(last=False)
                self._bytes -= evicted
        return rotor


def rotors_of(request: Request) -> RotorCache:
    """The rotor cache of the app serving ``request`` (one per ``create_app``)."""
    return request.app.state.rotors
