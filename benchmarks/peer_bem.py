#!/usr/bin/env python3
"""Our BEMT beside the fastest installable peer BEM code from PyPI, on one axial-rotor case.

    python3 benchmarks/peer_bem.py [--points 1000] [--venv /tmp/peer-venv] [--peer-version 0.8.0]
    python3 tasks.py bench --peer          (the same rows, as an optional section of the benchmark table)

The peer is ``dynbem`` (a Rust BEM / dynamic-inflow library: ``QuasiStaticBEM`` converges each annulus'
helicopter momentum balance with exact inflow angles, swirl and Prandtl tip loss). Other PyPI candidates were
checked by hand: ``ccblade`` has no distribution on PyPI (CCBlade ships inside WISDEM, a Fortran build), and
``bemused`` 0.2.0 is a wind-turbine BEM whose tip-speed ratio divides by the wind speed (no hover) and which
imports ``numpy.trapz`` and a private scipy function (``scipy.interpolate._fitpack._bspleval``).

The peer is installed ONLY into a throwaway virtual environment that this script creates (default
/tmp/peer-venv, ``python -m venv`` + ``pip install dynbem==VERSION``), never into the project's environment,
and runs there in a subprocess (``--worker`` mode of this file, which imports nothing but numpy and dynbem).

The case: 4 blades, R = 8 m, chord 0.6283 m (σ = 0.1), −8° linear twist from root (x = 0) to tip, 50 uniform
midpoint stations, C_l = 5.73 α, constant C_d = 0.0081 (dynbem's LinearPolar has a constant drag; ours is
given the same), hover, ΩR = 200 m/s, ρ = 1.225 kg/m³, a sweep of collectives (pitch at 0.75R) 2°–12°.
dynbem has no batch call, so it runs per point; ours runs the sweep as one array call (and, for the
single-point ratio, per point too, with one Conditions object as a service request builds it). Times are the
best of ``--repeats`` runs, in wall-clock time and, for the single point, in the process's CPU time too (the
ratio a shared machine's other load does not move).

The C_T agreement is a model comparison, not a convergence check: ours is the notes' small-angle BEMT
(φ = λ/x, dT ∝ C_l x², no swirl), dynbem uses φ = atan2(v_a, v_t), dT ∝ (C_l cos φ − C_d sin φ)(v_a² + v_t²),
sin φ in the tip-loss exponent and a swirl factor a′, so a few per cent apart is expected (measured: ours
2–4 % below dynbem from 3° to 12°, growing with collective). Below about 3° (tip pitch θ_0.75 − 2° under 1°)
dynbem's C_T has a bump of up to ~9 % that ours and the minimal numpy BEMT do not show, so the agreement over
3°–12° is printed on its own row too.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PEER = "dynbem"
PEER_VERSION = "0.8.0"
DEFAULT_VENV = Path("/tmp/peer-venv")

CASE = {
    "blades": 4, "radius": 8.0, "chord": 0.6283, "twist_deg": -8.0, "stations": 50,
    "lift_slope": 5.73, "cd0": 0.0081, "stall_deg": 25.0,
    "tip_speed": 200.0, "density": 1.225, "collective_deg": [2.0, 12.0],
}


def _collectives_deg(case: dict, points: int) -> list[float]:
    low, high = case["collective_deg"]
    return [low + (high - low) * i / (points - 1) for i in range(points)] if points > 1 else [low]


# --------------------------------------------------------------------------------------------------------
# The throwaway environment
# --------------------------------------------------------------------------------------------------------

def ensure_peer(venv: Path, version: str, timeout: float = 600.0) -> tuple[str | None, str | None]:
    """(python of the throwaway venv with ``dynbem==version`` importable, None) or (None, the error)."""
    python = venv / "bin" / "python"
    probe = [str(python), "-c", f"import importlib.metadata as m, {PEER}; print(m.version('{PEER}'))"]

    def installed() -> str | None:
        if not python.exists():
            return None
        result = subprocess.run(probe, capture_output=True, text=True, timeout=120)
        return result.stdout.strip() if result.returncode == 0 else None

    try:
        if installed() == version:
            return str(python), None
        if not python.exists():
            created = subprocess.run([sys.executable, "-m", "venv", str(venv)], capture_output=True, text=True,
                                     timeout=timeout)
            if created.returncode != 0:
                return None, f"python -m venv {venv} failed: {created.stderr.strip()[-500:]}"
        pip = subprocess.run([str(python), "-m", "pip", "install", "--disable-pip-version-check", "-q",
                              f"{PEER}=={version}"], capture_output=True, text=True, timeout=timeout)
        if pip.returncode != 0:
            return None, f"pip install {PEER}=={version} failed: {pip.stderr.strip()[-800:]}"
        got = installed()
        if got != version:
            return None, f"{PEER} does not import in {venv} after installing it (found version {got!r})"
        return str(python), None
    except (OSError, subprocess.TimeoutExpired) as exc:
        return None, f"{type(exc).__name__}: {exc}"


def run_peer(python: str, case: dict, points: int, repeats: int, timeout: float = 600.0) -> dict:
    """Run the peer in the throwaway venv (this file's ``--worker`` mode); its JSON answer, or {'error': ...}."""
    request = json.dumps({"case": case, "points": points, "repeats": repeats})
    try:
        result = subprocess.run([python, str(Path(__file__).resolve()), "--worker"], input=request,
                                capture_output=True, text=True, timeout=timeout,
                                env={**os.environ, "PYTHONPATH": ""}, cwd="/tmp")
    except (OSError, subprocess.TimeoutExpired) as exc:
        return {"error": f"{type(exc).__name__}: {exc}"}
    if result.returncode != 0:
        return {"error": f"peer worker exited {result.returncode}: {result.stderr.strip()[-800:]}"}
    try:
        return json.loads(result.stdout.strip().splitlines()[-1])
    except (ValueError, IndexError):
        return {"error": f"peer worker printed no JSON: {result.stdout[-300:]} {result.stderr[-300:]}"}


def _worker() -> None:
    """Runs INSIDE the throwaway venv: numpy and dynbem only, nothing from this project."""
    import importlib.metadata

    import dynbem
    import numpy as np

    request = json.loads(sys.stdin.read())
    case, points, repeats = request["case"], request["points"], request["repeats"]
    radius, chord = case["radius"], case["chord"]
    # dynbem's scalar twist_deg is a uniform pitch offset; a linear twist is a two-station table. Put its zero
    # at 0.75R, so that dynbem's collective is our collective (the pitch at 0.75R).
    twist = case["twist_deg"]
    blade = dynbem.BladeGeometry(case["blades"], radius, 0.0, chord, twist_deg=0.0, n_elements=case["stations"],
                                 r_stations_m=[0.0, radius], chord_stations_m=[chord, chord],
                                 twist_stations_deg=[-0.75 * twist, 0.25 * twist], tip_loss=True)
    airfoil = dynbem.LinearPolarParameters(CL0=0.0, CL_alpha_per_rad=case["lift_slope"], CD0=case["cd0"],
                                           alpha_stall_deg=case["stall_deg"])
    model = dynbem.create_aero(dynbem.RotorDefinition(blade=blade, airfoil=airfoil), "quasi_static")
    state = model.initial_rotor_state()
    omega, rho = case["tip_speed"] / radius, case["density"]
    inputs = [dynbem.RotorInputs(collective_rad=math.radians(c), tilt_lon=0.0, tilt_lat=0.0, R_hub=np.eye(3),
                                 v_hub_world=np.zeros(3), wind_world=np.zeros(3), omega_rad_s=omega, rho_kg_m3=rho)
              for c in _collectives_deg(case, points)]
    model.compute_forces(inputs[0], state)  # warm-up
    best, best_cpu = math.inf, math.inf
    for _ in range(repeats):
        began, began_cpu = time.perf_counter(), time.process_time()
        results = [model.compute_forces(i, state)[0] for i in inputs]
        best_cpu = min(best_cpu, time.process_time() - began_cpu)
        best = min(best, time.perf_counter() - began)
    scale = rho * math.pi * radius**2 * case["tip_speed"] ** 2
    print(json.dumps({
        "version": importlib.metadata.version("dynbem"),
        "per_point_s": best / len(inputs),
        "per_point_cpu_s": best_cpu / len(inputs),
        "ct": [float(-r.F_world[2]) / scale for r in results],  # NED: thrust up is F_z < 0
        "cq": [float(r.Q_spin) / (scale * radius) for r in results],
    }))


# --------------------------------------------------------------------------------------------------------
# Ours
# --------------------------------------------------------------------------------------------------------

def run_ours(case: dict, points: int, repeats: int) -> dict:
    import numpy as np

    sys.path.insert(0, str(ROOT))
    from rotor_engine.airfoils.models import LinearAirfoil
    from rotor_engine.axial.bemt import bemt
    from rotor_engine.conditions import Conditions
    from rotor_engine.rotor import Rotor, linear_twist, tapered_chord

    rotor = Rotor(case["radius"], case["blades"], tapered_chord(case["chord"]),
                  linear_twist(math.radians(case["twist_deg"])), 0.0,
                  LinearAirfoil(case["lift_slope"], (case["cd0"], 0.0, 0.0)))
    omega, rho, stations = case["tip_speed"] / case["radius"], case["density"], case["stations"]
    collectives = np.radians(_collectives_deg(case, points))

    def batched():
        return bemt(rotor, omega, rho, collective=collectives, stations=stations, tip_loss="prandtl")

    result = batched()  # warm-up, and the answer
    best = min(_timed(batched) for _ in range(repeats))
    sample = [float(c) for c in collectives[:: max(1, len(collectives) // 100)]]
    conditions = Conditions(rho, omega)

    def singles():
        return [bemt(rotor, conditions, collective=c, stations=stations, tip_loss="prandtl") for c in sample]

    single = min(_timed(singles) for _ in range(repeats)) / len(sample)
    single_cpu = min(_timed(singles, time.process_time) for _ in range(repeats)) / len(sample)
    return {"per_point_s": best / len(collectives), "single_point_s": single, "single_point_cpu_s": single_cpu,
            "ct": result.thrust_coefficient.tolist(), "cq": result.torque_coefficient.tolist(),
            "converged": bool(np.all(result.converged))}


def _timed(function, clock=time.perf_counter) -> float:
    began = clock()
    function()
    return clock() - began


# --------------------------------------------------------------------------------------------------------
# The table
# --------------------------------------------------------------------------------------------------------

def peer_rows(points: int = 1000, repeats: int = 3, venv: Path = DEFAULT_VENV,
              version: str = PEER_VERSION) -> list[tuple[str, str]]:
    """Rows (name, value) for benchmarks/run.py's table."""
    ours = run_ours(CASE, points, repeats)
    rows = [(f"BEMT {points} collectives x {CASE['stations']} stations, ours in one call: per operating point",
             f"{ours['per_point_s'] * 1e6:.1f} us"),
            ("ours single-point call", f"{ours['single_point_s'] * 1e6:.0f} us")]
    python, error = ensure_peer(venv, version)
    peer = run_peer(python, CASE, points, repeats) if python else {"error": error}
    if "error" in peer:
        rows.append((f"peer {PEER}=={version}", f"NOT RUN: {peer['error']}"))
        return rows
    ct_ours, ct_peer = ours["ct"], peer["ct"]
    rel = [abs(a / b - 1) for a, b in zip(ct_ours, ct_peer, strict=False)]
    worst = max(range(len(rel)), key=rel.__getitem__)
    mid = len(ct_ours) // 2
    cq_rel = max(abs(a / b - 1) for a, b in zip(ours["cq"], peer["cq"], strict=False))
    collectives = _collectives_deg(CASE, points)
    rows += [
        (f"peer {PEER} {peer['version']} (QuasiStaticBEM, per point, no batch call): per operating point",
         f"{peer['per_point_s'] * 1e6:.1f} us"),
        ("ours batched ÷ peer, time per operating point", f"{ours['per_point_s'] / peer['per_point_s']:.3f}"),
        ("ours single-point call ÷ peer single point (goal <= 1)",
         f"{ours['single_point_s'] / peer['per_point_s']:.2f}"),
        ("… the same in CPU time (each process's own, which other load on the machine does not move)",
         f"{ours['single_point_cpu_s'] / peer['per_point_cpu_s']:.2f} ({ours['single_point_cpu_s'] * 1e6:.0f} us vs "
         f"{peer['per_point_cpu_s'] * 1e6:.0f} us)"),
        ("C_T agreement with the peer: max |ours/peer - 1| over the sweep",
         f"{rel[worst]:.1e} (at {collectives[worst]:.2f} deg: {ct_ours[worst]:.6f} vs {ct_peer[worst]:.6f})"),
        ("C_T agreement over collectives >= 3 deg (outboard pitch > 0): max |ours/peer - 1|",
         f"{max((r for r, c in zip(rel, collectives, strict=False) if c >= 3.0), default=float('nan')):.1e}"),
        (f"C_T at {collectives[mid]:.2f} deg: ours, peer",
         f"{ct_ours[mid]:.6f}, {ct_peer[mid]:.6f} ({ct_ours[mid] / ct_peer[mid] - 1:+.2%})"),
        ("C_Q agreement with the peer: max |ours/peer - 1|", f"{cq_rel:.1e}"),
    ]
    return rows


def main() -> None:
    if "--worker" in sys.argv[1:]:
        _worker()
        return
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--points", type=int, default=1000, help="collectives in the sweep (2°–12°)")
    parser.add_argument("--repeats", type=int, default=3, help="timing repeats (best is kept)")
    parser.add_argument("--venv", type=Path, default=DEFAULT_VENV, help="throwaway venv for the peer")
    parser.add_argument("--peer-version", default=PEER_VERSION, help=f"{PEER} version to install there")
    args = parser.parse_args()
    rows = peer_rows(args.points, args.repeats, args.venv, args.peer_version)
    width = max(len(name) for name, _ in rows)
    for name, value in rows:
        print(f"{name:<{width}}  {value}")


if __name__ == "__main__":
    main()
