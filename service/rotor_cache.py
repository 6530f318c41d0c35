"""Engine rotors kept per app, so requests that send the same rotor block share one ``Rotor``.

Building a rotor converts its block, parses its airfoil tables (milliseconds for a C81 table) and, on first
use, evaluates the blade's solidity moments (about 30 µs for a linear blade, most of a single-point
blade-element analysis). Engine rotors are immutable, so sharing one between requests cannot change an answer:
the key is the whole validated rotor block and the airfoils map it may reference, as canonical JSON.
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Callable

from fastapi import Request
from pydantic import BaseModel

from rotor_engine.rotor import Rotor


def rotor_key(spec: BaseModel, airfoils: dict[str, BaseModel] | None) -> str:
    """Canonical text of everything a rotor is built from: its block and the request's named airfoils."""
    named = "".join(f"|{name}={airfoil.model_dump_json()}" for name, airfoil in sorted((airfoils or {}).items()))
    return spec.model_dump_json() + named


class RotorCache:
    """Least-recently-used engine rotors, bounded by entry count and by the total length of their keys (a
    proxy for the tables they hold). Used from the event loop only; engine work in worker threads reads the
    rotors, which are immutable."""

    def __init__(self, max_entries: int, max_key_bytes: int) -> None:
        self.max_entries, self.max_key_bytes = max_entries, max_key_bytes
        self._rotors: OrderedDict[str, Rotor] = OrderedDict()
        self._key_bytes = 0

    def __len__(self) -> int:
        return len(self._rotors)

    def get(self, key: str, build: Callable[[], Rotor]) -> Rotor:
        """The rotor stored under ``key``, or ``build()`` stored under it (a build that raises stores nothing)."""
        rotor = self._rotors.get(key)
        if rotor is not None:
            self._rotors.move_to_end(key)
            return rotor
        rotor = build()
        if self.max_entries and len(key) <= self.max_key_bytes:
            self._rotors[key] = rotor
            self._key_bytes += len(key)
            while len(self._rotors) > self.max_entries or self._key_bytes > self.max_key_bytes:
                evicted, _ = self._rotors.popitem(last=False)
                self._key_bytes -= len(evicted)
        return rotor


def rotors_of(request: Request) -> RotorCache:
    """The rotor cache of the app serving ``request`` (one per ``create_app``)."""
    return request.app.state.rotors
