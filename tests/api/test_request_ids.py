"""Generated request ids are the OS's randomness: none can be predicted from the others.

The ids used to come from a seeded Mersenne Twister, whose 624-word state the 156 ids of 128 bits before it give
away; from there anyone could compute the ids in between two of their own and so count the requests."""

import os
import random

import pytest

pytestmark = pytest.mark.anyio
OBSERVED = 624 // 4  # Mersenne Twister's state in 32-bit words, four words an id


def _untemper(y: int) -> int:
    """The Mersenne Twister state word behind one output word (its tempering inverted)."""
    y ^= y >> 18
    y ^= (y << 15) & 0xEFC60000
    x = y
    for _ in range(5):
        x = y ^ ((x << 7) & 0x9D2C5680)
    y = x & 0xFFFFFFFF
    x = y
    for _ in range(3):
        x = y ^ (x >> 11)
    return x & 0xFFFFFFFF


def _predicted(ids: list[str], count: int) -> list[str]:
    """The ``count`` ids after ``ids``, if they came from ``random.Random.getrandbits(128)`` (low word first)."""
    words = [_untemper((int(i, 16) >> 32 * k) & 0xFFFFFFFF) for i in ids[-OBSERVED:] for k in range(4)]
    generator = random.Random()
    generator.setstate((3, (*words, 624), None))
    return [f"{generator.getrandbits(128):032x}" for _ in range(count)]


def test_the_prediction_works_on_a_seeded_generator():
    """The check below is only as good as the attack: on the old scheme it predicts every later id."""
    seeded = random.Random(os.urandom(32))
    ids = [f"{seeded.getrandbits(128):032x}" for _ in range(OBSERVED + 3)]
    assert _predicted(ids[:OBSERVED], 3) == ids[OBSERVED:]


async def test_request_ids_cannot_be_predicted_from_earlier_ones(client):
    ids = [(await client.get("/livez")).headers["x-request-id"] for _ in range(OBSERVED + 3)]
    assert all(len(i) == 32 and int(i, 16) >= 0 for i in ids) and len(set(ids)) == len(ids)
    assert not set(_predicted(ids[:OBSERVED], 3)) & set(ids[OBSERVED:])


async def test_a_request_id_is_sixteen_bytes_from_the_os(client, monkeypatch):
    monkeypatch.setattr(os, "urandom", lambda n: bytes(range(n)))
    assert (await client.get("/livez")).headers["x-request-id"] == bytes(range(16)).hex()
