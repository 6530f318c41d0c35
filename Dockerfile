# syntax=docker/dockerfile:1
# Multi-stage: build a virtual environment with the project, copy it into a slim runtime as a non-root user.

FROM python:3.11-slim AS build
ENV PIP_NO_CACHE_DIR=1 PIP_DISABLE_PIP_VERSION_CHECK=1
WORKDIR /src
COPY requirements.lock ./
# The exact versions of requirements.lock (kept in step with pyproject.toml by tests/test_lock.py), then the project
# without resolving again: the image holds what the tests ran against.
RUN python -m venv /opt/venv && /opt/venv/bin/pip install --no-deps -r requirements.lock
COPY pyproject.toml README.md ./
COPY rotor_engine ./rotor_engine
COPY service ./service
RUN /opt/venv/bin/pip install --no-deps . && /opt/venv/bin/pip check

FROM python:3.11-slim AS runtime
RUN useradd --create-home --uid 10001 rotor
COPY --from=build /opt/venv /opt/venv
ENV PATH=/opt/venv/bin:$PATH PYTHONUNBUFFERED=1 ROTOR_HOST=0.0.0.0 ROTOR_PORT=8000
USER rotor
WORKDIR /home/rotor
EXPOSE 8000
HEALTHCHECK --interval=30s --timeout=5s --start-period=10s --retries=3 \
    CMD ["python", "-c", "import sys, urllib.request; sys.exit(urllib.request.urlopen('http://127.0.0.1:8000/readyz', timeout=3).status != 200)"]
CMD ["python", "-m", "service"]
