#!/usr/bin/env python3
"""How far the cost model's estimates (service/cost.py) lie from measured CPU time, per endpoint and case.

    .venv/bin/python benchmarks/cost_model.py [--rounds 2] [--only NAME ...]

Each case is a whole request served in-process and inline (parsing, the analysis, the answer and its JSON), timed
by the process's CPU clock (best of --rounds), beside the cost model's estimate for the same request. Printed per
case: the estimate [work units], the measured CPU time, the time per unit [ns] and its ratio to cost.UNIT_SECONDS
(1 where the model is exact; the solve-dominated cases calibrate the solver constants, the answer-dominated ones
ANSWER_VALUE, the file-parsing ones TEXT_CHARACTER). CPU time still varies with the machine's load (caches,
frequency), by ten or twenty per cent on a shared machine.
"""

from __future__ import annotations

import argparse
import asyncio
import gc
import sys
import time
from pathlib import Path

import httpx

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from service import cost, execution  # noqa: E402
from service.config import Settings  # noqa: E402
from service.main import create_app  # noqa: E402

LINEAR = {"lift_curve_slope": 5.73}
FIXTURES = ROOT / "tests" / "engine" / "airfoils" / "fixtures"


def rotor(airfoil=None) -> dict:
    return {"radius": 8.0, "blade_count": 4, "chord": 0.5, "twist": -8.0, "tip_speed": 200.0,
            "airfoil": airfoil or LINEAR}


def span(count: int, low: float, high: float) -> list[float]:
    return [low + (high - low) * i / max(count - 1, 1) for i in range(count)]


def c81_text(machs: int = 20, angles: int = 361) -> str:
    """A free-format C81 table with every table on a machs x angles grid (about 185 kB at 20 x 361)."""
    mach = span(machs, 0.0, 0.95)
    alpha = span(angles, -180.0, 180.0)

    def table(value) -> list[str]:
        return [" ".join(f"{m:.3f}" for m in mach)] + [
            f"{a:.2f} " + " ".join(f"{value(a, m):.5f}" for m in mach) for a in alpha
        ]

    lift = table(lambda a, m: 0.1 * max(-12.0, min(12.0, a)) / (1.01 - m * m) ** 0.5)
    drag = table(lambda a, m: 0.008 + 0.0001 * a * a if abs(a) < 20 else 1.0)
    moment = table(lambda a, m: 0.0)
    header = f"BENCHMARK TABLE {machs} {angles} {machs} {angles} {machs} {angles}"
    return "\n".join([header, *lift, *drag, *moment]) + "\n"


def sections(count: int, ref: str = "t") -> dict:
    return {"sections": [{"x": i / max(count - 1, 1), "airfoil": {"ref": ref}} for i in range(count)]}


def cases() -> list[tuple[str, str, dict]]:
    small = (FIXTURES / "mixed_9_10_19_mach.c81").read_text()
    big = c81_text()
    polars = [(FIXTURES / f"naca0012_mach0{m}0.pol").read_text() for m in (3, 5)]
    totals = {"include_distribution": False}
    bemt, auto = "/v1/axial/bemt", "/v1/autorotation"
    return [
        ("bemt linear 10000 x 100", bemt, {"rotor": rotor(), "collective": span(10_000, 2, 10), "stations": 100,
                                           **totals}),
        ("bemt linear 1000 x 100", bemt, {"rotor": rotor(), "collective": span(1000, 2, 10), "stations": 100,
                                          **totals}),
        ("bemt distribution 2000 x 100", bemt, {"rotor": rotor(), "collective": span(2000, 2, 10), "stations": 100}),
        ("bemt trim 1000 x 50", bemt, {"rotor": rotor(), "ct": span(1000, 0.002, 0.008), "stations": 50, **totals}),
        ("bemt descent 2000 x 100", bemt, {"rotor": rotor(), "collective": span(2000, 2, 10), "climb_rate": -5.0,
                                           "stations": 100, **totals}),
        ("bemt c81 1000 x 100", bemt, {"rotor": rotor({"c81": small}), "collective": span(1000, 2, 10),
                                       "stations": 100, **totals}),
        ("bemt xfoil 1000 x 100", bemt, {"rotor": rotor({"xfoil": polars}), "collective": span(1000, 2, 10),
                                         "stations": 100, **totals}),
        ("bemt 5 c81 sections 500 x 100", bemt, {"rotor": rotor(sections(5)), "airfoils": {"t": {"c81": small}},
                                                 "collective": span(500, 2, 10), "stations": 100, **totals}),
        ("bemt 20 c81 sections 200 x 100", bemt, {"rotor": rotor(sections(20)), "airfoils": {"t": {"c81": small}},
                                                  "collective": span(200, 2, 10), "stations": 100, **totals}),
        ("bemt 20 linear sections 500 x 100", bemt, {"rotor": rotor(sections(20)), "airfoils": {"t": LINEAR},
                                                     "collective": span(500, 2, 10), "stations": 100, **totals}),
        ("bemt 185 kB c81, one point", bemt, {"rotor": rotor({"c81": big}), "collective": 5.0, **totals}),
        ("parse 185 kB c81", "/v1/airfoils/parse", {"c81": big}),
        ("momentum 10000", "/v1/axial/momentum", {"thrust": 71172, "radius": 8.18,
                                                  "climb_rate": span(10_000, -30, 10)}),
        ("blade element 10000", "/v1/axial/blade-element", {"rotor": rotor(), "collective": span(10_000, 2, 10)}),
        ("climb 10000", "/v1/axial/climb", {"rotor": rotor(), "weight": 50_000, "climb_rate": span(10_000, 0, 20)}),
        ("autorotation uniform 1000", auto, {"rotor": rotor(), "weight": 50_000, "collective": span(1000, 0, 10)}),
        ("autorotation bemt 100 x 50", auto, {"rotor": rotor(), "weight": 50_000, "collective": span(100, 0, 10),
                                              "method": "bemt"}),
        ("autorotation bemt c81 20 x 50", auto, {"rotor": rotor({"c81": small}), "weight": 50_000,
                                                 "collective": span(20, 2, 8), "method": "bemt"}),
        ("autorotation bemt xfoil 20 x 50", auto, {"rotor": rotor({"xfoil": polars}), "weight": 50_000,
                                                   "collective": span(20, 2, 8), "method": "bemt"}),
        ("bemt one point", bemt, {"rotor": rotor(), "collective": 6.0}),
        ("bemt trim one point", bemt, {"rotor": rotor(), "ct": 0.005}),
        ("bemt descent one point", bemt, {"rotor": rotor(), "collective": 6.0, "climb_rate": -5.0}),
        ("bemt c81 one point", bemt, {"rotor": rotor({"c81": small}), "collective": 6.0}),
        ("autorotation uniform one point", auto, {"rotor": rotor(), "weight": 50_000, "collective": 4.0}),
        ("autorotation bemt one point", auto, {"rotor": rotor(), "weight": 50_000, "collective": 4.0,
                                               "method": "bemt"}),
        ("autorotation bemt c81 one point", auto, {"rotor": rotor({"c81": small}), "weight": 50_000,
                                                   "collective": 4.0, "method": "bemt"}),
        ("partial power", "/v1/descent/partial-power", {"rotor": rotor(), "weight": 50_000, "power": 500_000}),
        ("design 200 stations", "/v1/design/optimum-hover-rotor", {"blade_count": 4, "radius": 8.0,
                                                                   "tip_speed": 200.0, "thrust": 50_000,
                                                                   "stations": 200}),
        ("envelope 10000", "/v1/axial/envelope", {"rotor": rotor(), "weight": 50_000,
                                                  "climb_rate": span(10_000, -40, 20)}),
        ("ground effect 10000", "/v1/ground-effect", {"radius": 8.0, "height": span(10_000, 4, 20)}),
    ]


async def measure(names: list[str], rounds: int) -> None:
    app = create_app(Settings(inline_work=10**15, max_work=10**15, rotor_cache_entries=0, log_level="WARNING"))
    gc.freeze()  # as the server does at start-up
    estimates: list[cost.Cost] = []
    checked = execution.check
    execution.check = lambda limit, estimate: (estimates.append(estimate), checked(limit, estimate))[1]
    print(f"{'case':36s} {'estimate':>12s} {'cpu [ms]':>10s} {'ns/unit':>8s} {'ratio':>6s}")
    async with httpx.AsyncClient(transport=httpx.ASGITransport(app=app), base_url="http://bench", timeout=600) as c:
        for name, path, body in cases():
            if names and not any(n in name for n in names):
                continue
            best = float("inf")
            for _ in range(rounds):
                start = time.process_time()
                response = await c.post(path, json=body)
                best = min(best, time.process_time() - start)
            units = estimates[-1].total
            per_unit = best / units
            status = "" if response.status_code == 200 else f" (answered {response.status_code})"
            print(f"{name:36s} {units:12.4g} {best * 1e3:10.1f} {per_unit * 1e9:8.2f} "
                  f"{per_unit / cost.UNIT_SECONDS:6.2f}{status}", flush=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--rounds", type=int, default=2)
    parser.add_argument("--only", nargs="*", default=[], help="cases whose name contains one of these")
    args = parser.parse_args()
    asyncio.run(measure(args.only, args.rounds))


if __name__ == "__main__":
    main()
