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

Forward flight (issue 14, ``FORWARD_CASE``): our numerical blade element model ``forward_rotor`` at one point
(μ = 0.3, prescribed uniform inflow, flap equilibrium solved: 72 ψ × 24 x with periodic flapping H = 12, and on
the peer's two grids with harmonic flapping) beside dynbem's Pitt–Peters model, whose ``compute_forces`` returns
the loads at a given inflow state (and that state's rate) on its radial × azimuth grid (20 × 36 and 40 × 72): it
solves no flap equilibrium and no inflow, so its time is a floor for one load evaluation, not a like-for-like
solve. Its cyclic inputs are left at zero.

The C_T agreement is a model comparison, not a convergence check: ours is the notes' small-angle BEMT
(φ = λ/x, dT ∝ C_l x², no swirl), dynbem uses φ = atan2(v_a, v_t), dT ∝ (C_l cos φ − C_d sin φ)(v_a² + v_t²),
sin φ in the tip-loss exponent and a swirl factor a′, so a few per cent apart is expected (measured: ours
2–4 % below dynbem from 3° to 12°, growing with collective). Below about 3° (tip pitch θ_0.75 − 2° under 1°)
dynbem's C_T has a bump of up to ~9 % that ours and the minimal numpy BEMT do not show, so the agreement over
3°–12° is printed on its own row too.
"""

from __future__ import annotations

import argparse
import functools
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
#: Forward flight (issue 14): benchmarks/forward_bet.py's rotor (σ = 0.08, −8° twist, C_l = 5.73α, C_d = 0.01) at
#: μ = 0.3 with a prescribed uniform inflow λ = 0.03 in a level hub plane. The peer's grids are radial × azimuth.
FORWARD_CASE = {
    "blades": 4, "radius": 5.5, "solidity": 0.08, "twist_deg": -8.0, "lift_slope": 5.73, "cd0": 0.01,
    "stall_deg": 25.0, "tip_speed": 210.0, "density": 1.225, "advance_ratio": 0.3, "collective_deg": 8.0,
    "theta_1c_deg": 1.0, "theta_1s_deg": -4.0, "inflow_ratio": 0.03, "lock_number": 8.0,
    "peer_grids": [[20, 36], [40, 72]],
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


def run_peer(python: str, case: dict, points: int, repeats: int, timeout: float = 600.0,
             forward: dict | None = None) -> dict:
    """Run the peer in the throwaway venv (this file's ``--worker`` mode); its JSON answer, or {'error': ...}."""
    request = json.dumps({"case": case, "points": points, "repeats": repeats, "forward": forward})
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
        "forward": _worker_forward(dynbem, request["forward"], repeats) if request.get("forward") else None,
    }))


def _worker_forward(dynbem, case: dict, repeats: int) -> list[dict]:
    """dynbem's Pitt–Peters model in forward flight, one ``compute_forces`` call per grid: the loads at a given
    inflow state (λ_0 = the case's inflow, no harmonics) with the blade's pitch as given. It solves neither the
    inflow (a dynamic-inflow model returns the state's rate instead) nor any flap equilibrium."""
    import numpy as np

    radius = case["radius"]
    chord = case["solidity"] * math.pi * radius / case["blades"]
    twist = case["twist_deg"]
    airfoil = dynbem.LinearPolarParameters(CL0=0.0, CL_alpha_per_rad=case["lift_slope"], CD0=case["cd0"],
                                           alpha_stall_deg=case["stall_deg"])
    omega = case["tip_speed"] / radius
    speed = case["advance_ratio"] * case["tip_speed"]
    timings = []
    for radial, azimuths in case["peer_grids"]:
        blade = dynbem.BladeGeometry(case["blades"], radius, 0.0, chord, twist_deg=0.0, n_elements=radial,
                                     r_stations_m=[0.0, radius], chord_stations_m=[chord, chord],
                                     twist_stations_deg=[-0.75 * twist, 0.25 * twist], tip_loss=False)
        model = dynbem.create_aero(dynbem.RotorDefinition(blade=blade, airfoil=airfoil), "pitt_peters",
                                   n_psi_elements=azimuths)
        state = dynbem.PittPetersRotorState(case["inflow_ratio"], 0.0, 0.0)
        inputs = dynbem.RotorInputs(collective_rad=math.radians(case["collective_deg"]), tilt_lon=0.0, tilt_lat=0.0,
                                    R_hub=np.eye(3), v_hub_world=np.array([speed, 0.0, 0.0]),
                                    wind_world=np.zeros(3), omega_rad_s=omega, rho_kg_m3=case["density"])
        model.compute_forces(inputs, state)  # warm-up
        calls = 200
        best, best_cpu = math.inf, math.inf
        for _ in range(repeats):
            began, began_cpu = time.perf_counter(), time.process_time()
            for _ in range(calls):
                model.compute_forces(inputs, state)
            best_cpu = min(best_cpu, time.process_time() - began_cpu)
            best = min(best, time.perf_counter() - began)
        timings.append({"radial": radial, "azimuths": azimuths, "per_call_s": best / calls,
                        "per_call_cpu_s": best_cpu / calls})
    return timings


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


def run_ours_forward(case: dict, repeats: int) -> list[dict]:
    """Our numerical forward-flight model (rotor_engine.forward.bet.forward_rotor), one point per call with the flap
    equilibrium solved: 72 ψ × 24 x with periodic flapping (H = 12), and on the peer's grids with harmonic
    flapping (H = 1). Stall search off (the peer has none)."""
    import numpy as np

    sys.path.insert(0, str(ROOT))
    from rotor_engine.airfoils.models import LinearAirfoil
    from rotor_engine.forward.bet import forward_rotor
    from rotor_engine.rotor import Rotor, linear_twist, tapered_chord

    radius = case["radius"]
    rotor = Rotor(radius, case["blades"], tapered_chord(case["solidity"] * np.pi * radius / case["blades"]),
                  linear_twist(math.radians(case["twist_deg"])), 0.0, LinearAirfoil(case["lift_slope"],
                                                                                    (case["cd0"], 0.0, 0.0)))
    grids = [(72, 24, 12)] + [(azimuths, radial, 1) for radial, azimuths in case["peer_grids"]]
    timings = []
    for azimuths, radial, harmonics in grids:
        one = functools.partial(
            forward_rotor, rotor, case["advance_ratio"], math.radians(case["collective_deg"]),
            math.radians(case["theta_1c_deg"]), math.radians(case["theta_1s_deg"]), lock_number=case["lock_number"],
            inflow_ratio=case["inflow_ratio"], azimuth_points=azimuths, radial_points=radial, harmonics=harmonics,
            diagnostics=False)
        result = one()  # warm-up
        calls = 20
        calls_of_one = functools.partial(_repeated, one, calls)
        timings.append({"azimuths": azimuths, "radial": radial, "harmonics": harmonics,
                        "per_call_s": min(_timed(calls_of_one) for _ in range(repeats)) / calls,
                        "per_call_cpu_s": min(_timed(calls_of_one, time.process_time) for _ in range(repeats)) / calls,
                        "converged": bool(np.all(result.converged))})
    return timings


def _repeated(function, calls: int) -> None:
    for _ in range(calls):
        function()


def forward_rows(ours: list[dict], peer: list[dict] | None) -> list[tuple[str, str]]:
    """Rows of the forward-flight comparison (issue 14)."""
    rows = []
    for t in ours:
        flapping = "periodic" if t["harmonics"] > 1 else "harmonic"
        rows.append((f"forward flight, ours (forward_rotor, {t['azimuths']} psi x {t['radial']} x, {flapping} flapping "
                     f"H = {t['harmonics']}, flap equilibrium solved): one point",
                     f"{t['per_call_s'] * 1e6:.0f} us (CPU {t['per_call_cpu_s'] * 1e6:.0f} us)"
                     + ("" if t["converged"] else " NOT CONVERGED")))
    for p in peer or []:
        rows.append((f"peer {PEER} Pitt-Peters compute_forces, {p['radial']} radial x {p['azimuths']} azimuth: loads "
                     "at a given inflow state, SOLVES NO FLAP EQUILIBRIUM (nor the inflow)",
                     f"{p['per_call_s'] * 1e6:.0f} us (CPU {p['per_call_cpu_s'] * 1e6:.0f} us)"))
        same = next((t for t in ours if (t["radial"], t["azimuths"]) == (p["radial"], p["azimuths"])), None)
        if same is not None:
            wall, cpu = same["per_call_s"] / p["per_call_s"], same["per_call_cpu_s"] / p["per_call_cpu_s"]
            rows.append(("… ours harmonic on the same grid ÷ peer (ours also solves the flap equilibrium)",
                         f"{wall:.2f} (CPU {cpu:.2f})"))
    return rows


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
    ours_forward = run_ours_forward(FORWARD_CASE, repeats)
    rows = [(f"BEMT {points} collectives x {CASE['stations']} stations, ours in one call: per operating point",
             f"{ours['per_point_s'] * 1e6:.1f} us"),
            ("ours single-point call", f"{ours['single_point_s'] * 1e6:.0f} us")]
    python, error = ensure_peer(venv, version)
    peer = run_peer(python, CASE, points, repeats, forward=FORWARD_CASE) if python else {"error": error}
    if "error" in peer:
        rows.append((f"peer {PEER}=={version}", f"NOT RUN: {peer['error']}"))
        return rows + forward_rows(ours_forward, None)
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
    return rows + forward_rows(ours_forward, peer.get("forward"))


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
