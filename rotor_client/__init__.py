"""A Python client of the rotor aeromechanics service, on httpx (sync and async), typed with the service's own
request and response models.

>>> from rotor_client import RotorClient
>>> with RotorClient("http://127.0.0.1:8000") as client:                          # doctest: +SKIP
...     answer = client.post("/v1/axial/momentum", {"thrust": 71172, "radius": "26 ft"})
...     answer.induced_velocity
13.1...

Each endpoint's answer is validated into its response model (``MomentumResponse`` above), so a field is an
attribute with the unit its schema documents. A 4xx answer raises :class:`ProblemError` carrying the RFC 9457
problem document; a 503 (busy or draining) is retried after its ``Retry-After``. :meth:`RotorClient.sweep` splits
a sweep longer than the service's limit into requests the service accepts and joins the answers.
"""

from rotor_client.client import AsyncRotorClient, ProblemError, RotorClient, response_model

__all__ = ["AsyncRotorClient", "ProblemError", "RotorClient", "response_model"]
