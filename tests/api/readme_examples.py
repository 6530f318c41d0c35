"""Render docs/examples.md's examples section from service/examples.py with the app's real answers."""

import asyncio
import json
import re
from pathlib import Path

import httpx

from service.examples import EXAMPLES
from service.main import create_app

README = Path(__file__).resolve().parents[2] / "docs" / "examples.md"
START, END = "<!-- examples:start -->", "<!-- examples:end -->"
BLOCK = re.compile(r"```json\n(.*?)\n```", re.S)


def answers() -> list[tuple[str, str, dict, dict]]:
    """Each example with the app's answer (in-process, default settings)."""

    async def run():
        app = create_app()
        async with httpx.AsyncClient(transport=httpx.ASGITransport(app=app), base_url="http://127.0.0.1:8000") as c:
            out = []
            for method, path, body in EXAMPLES:
                r = await c.request(method, path, json=body)
                out.append((method, path, body, r.json()))
            return out

    return asyncio.run(run())


def render() -> str:
    parts = []
    for method, path, body, answer in answers():
        request = "" if body is None else f"```json\n{json.dumps(body, indent=2, ensure_ascii=False)}\n```\n\n"
        parts.append(
            f"`{method} {path}`\n\n{request}answers\n\n"
            f"```json\n{json.dumps(answer, indent=2, ensure_ascii=False)}\n```\n"
        )
    return "\n".join(parts)


def readme_section() -> str:
    text = README.read_text(encoding="utf-8")
    return text[text.index(START) + len(START) : text.index(END)]


def write() -> None:
    text = README.read_text(encoding="utf-8")
    head, tail = text[: text.index(START) + len(START)], text[text.index(END) :]
    README.write_text(head + "\n" + render() + tail, encoding="utf-8")


if __name__ == "__main__":
    write()
