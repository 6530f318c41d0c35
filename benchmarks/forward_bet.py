#!/usr/bin/env python3
"""Benchmark of the forward-flight numerical blade element model (rotor_engine.forward.bet).

    .venv/bin/python benchmarks/forward_bet.py [--points 1000] [--rounds 7]

Case: 72 azimuths × 24 Gauss stations, periodic flapping with H = 12 harmonics, reversed flow, tangential drag,
linear airfoil, linear twist, prescribed uniform inflow, a 1,000-point sweep in advance ratio. Printed, against the
goals of the forward-flight issue: (a) the engine's time per operating point in the sweep and that of a minimal
hand-written numpy version of the same model (defined below: no checks, no diagnostics, no outputs beyond C_T, C_H,
C_Y, C_Q and β, what a careful engineer would write in a notebook), and their ratio (goal ≤ 1.2); (b) the engine's
time for one converged point with periodic flapping (goal < 1 ms), beside the minimal version's for the same point
(what a single point costs on this machine at all); (c) the sweep's time per point (goal < 150 µs); with and
without the stall search. Each figure is the best of --rounds runs; the baseline and the engine alternate, so a
shared machine's drift affects both alike. The two agree to rounding (checked). The engine's single point and sweep
are also given in CPU time (time.process_time, best of --rounds), which another process on a shared machine
disturbs less than the wall clock.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

RADIUS, BLADES, SOLIDITY, TWIST, LIFT_SLOPE, DRAG, LOCK = 5.5, 4, 0.08, np.radians(-8.0), 5.73, 0.01, 8.0
AZIMUTHS, STATIONS, HARMONICS = 72, 24, 12


def minimal_forward_bet(mu, collective, theta_1c, theta_1s, lam, sigma=SOLIDITY, twist=TWIST, a=LIFT_SLOPE,
                        cd0=DRAG, gamma=LOCK, n_psi=AZIMUTHS, n_x=STATIONS, harmonics=HARMONICS):
    """C_T, C_H, C_Y, C_Q and the flap coefficients for arrays of operating points (hub plane, radians)."""
    mu, collective, theta_1c, theta_1s, lam = np.broadcast_arrays(mu, collective, theta_1c, theta_1s, lam)
    psi = 2 * np.pi * np.arange(n_psi) / n_psi
    s, c = np.sin(psi), np.cos(psi)
    k = np.concatenate(([0], np.repeat(np.arange(1, harmonics + 1), 2)))
    sine = np.arange(k.size) % 2 == 0
    sine[0] = False
    phi = np.where(sine, np.sin(k * psi[:, None]), np.cos(k * psi[:, None]))
    dphi = k * np.where(sine, np.cos(k * psi[:, None]), -np.sin(k * psi[:, None]))
    # Gauss stations on [0, x_b] and [x_b, 1], x_b the reversed-flow boundary (the middle where there is none)
    g, wg = np.polynomial.legendre.leggauss(n_x // 2)
    g, wg = (g + 1) / 2, wg / 2
    xb = -mu[:, None] * s
    xb = np.where((xb > 0) & (xb < 1), xb, 0.5)
    x = np.concatenate([xb[..., None] * g, xb[..., None] + (1 - xb[..., None]) * g], -1)
    w = np.concatenate([xb[..., None] * wg, (1 - xb[..., None]) * wg], -1)
    ut = x + (mu[:, None] * s)[..., None]
    theta = collective[:, None, None] + twist * (x - 0.75) + (theta_1c[:, None] * c + theta_1s[:, None] * s)[..., None]
    q = 0.5 * a * np.abs(ut) * w  # F_z = (a/2)|U_T|(U_Tθ − U_P)
    q1, q2, qx = (q * x).sum(-1), (q * x * x).sum(-1), (q * ut * theta * x).sum(-1)
    damping = gamma / a * q2
    stiffness = gamma / a * mu[:, None] * c * q1
    forcing = gamma / a * (qx - lam[:, None] * q1)
    operator = (phi.T / n_psi) @ (damping[..., None] * dphi + stiffness[..., None] * phi)
    operator += np.diag(np.where(k == 0, 1.0, 0.5) * (1.0 - k * k))
    b = np.linalg.solve(operator, ((phi.T / n_psi) @ forcing[..., None]))[..., 0]
    beta, beta_dot = b @ phi.T, b @ dphi.T
    up = lam[:, None, None] + x * beta_dot[..., None] + (mu[:, None] * c * beta)[..., None]
    fz = 0.5 * a * np.abs(ut) * (ut * theta - up)
    fx = fz * up / ut + 0.5 * cd0 * np.abs(ut) * ut
    fr = -beta[..., None] * fz
    ct = sigma * (fz * w).sum(-1).mean(-1)
    ch = sigma * ((fx * w).sum(-1) * s + (fr * w).sum(-1) * c).mean(-1)
    cy = sigma * ((fr * w).sum(-1) * s - (fx * w).sum(-1) * c).mean(-1)
    cq = sigma * (fx * x * w).sum(-1).mean(-1)
    return ct, ch, cy, cq, b


def best_time(function, rounds: int, clock=time.perf_counter) -> float:
    times = []
    for _ in range(rounds):
        began = clock()
        function()
        times.append(clock() - began)
    return min(times)


def rows(points: int = 1000, rounds: int = 7) -> list[tuple[str, str]]:
    """Every row of this benchmark (for benchmarks/run.py's table)."""
    from rotor_engine.airfoils import LinearAirfoil
    from rotor_engine.forward.bet import forward_rotor
    from rotor_engine.rotor import Rotor, linear_twist, tapered_chord

    rotor = Rotor(RADIUS, BLADES, tapered_chord(SOLIDITY * np.pi * RADIUS / BLADES), linear_twist(TWIST), 0.0,
                  LinearAirfoil(LIFT_SLOPE, (DRAG, 0.0, 0.0)))
    mu = np.linspace(0.05, 0.45, points)
    controls = dict(collective=np.radians(8.0), theta_1c=np.radians(1.0), theta_1s=np.radians(-4.0))
    lam = 0.03

    def engine(m, diagnostics=False):
        return forward_rotor(rotor, m, lock_number=LOCK, inflow_ratio=lam, azimuth_points=AZIMUTHS,
                             radial_points=STATIONS, harmonics=HARMONICS, diagnostics=diagnostics, **controls)

    ours, theirs = engine(mu), minimal_forward_bet(mu, lam=lam, **controls)
    assert np.all(ours.converged) and ours.iterations == 1  # linear: one Newton step, then the check
    agreement = max(np.max(np.abs(getattr(ours, name) - value) / np.max(np.abs(value)))
                    for name, value in zip(("ct", "ch", "cy", "cq", "flap_harmonics"), theirs, strict=True))
    engine_times, baseline_times = [], []
    for _ in range(rounds):  # alternate, so both see the same machine
        baseline_times.append(best_time(lambda: minimal_forward_bet(mu, lam=lam, **controls), 1))
        engine_times.append(best_time(lambda: engine(mu), 1))
    sweep, baseline = min(engine_times), min(baseline_times)
    one = np.array([0.3])
    single, single_baseline = [], []
    for _ in range(rounds):
        single_baseline.append(best_time(lambda: minimal_forward_bet(one, lam=lam, **controls), 20))
        single.append(best_time(lambda: engine(0.3), 20))
    single, single_baseline = min(single), min(single_baseline)
    single_cpu = min(best_time(lambda: [engine(0.3) for _ in range(20)], rounds, time.process_time) / 20
                     for _ in range(3))
    sweep_cpu = best_time(lambda: engine(mu), rounds, time.process_time)
    single_diagnostics = best_time(lambda: engine(0.3, diagnostics=True), 20 * rounds)
    sweep_diagnostics = best_time(lambda: engine(mu, diagnostics=True), rounds)
    per_point = 1e6 / points
    label = f"forward BET {AZIMUTHS} x {STATIONS}, H = {HARMONICS}"
    return [
        (f"{label}, {points}-point sweep: engine per point (goal < 150 us)", f"{sweep * per_point:.1f} us"),
        (f"{label}, same sweep: minimal hand-written numpy per point", f"{baseline * per_point:.1f} us"),
        (f"{label}: engine ÷ minimal numpy, sweep (goal <= 1.2)", f"{sweep / baseline:.2f}"),
        (f"{label}: engine and minimal numpy agree to (relative)", f"{agreement:.1e}"),
        (f"{label}, sweep with the stall search: per point", f"{sweep_diagnostics * per_point:.1f} us"),
        (f"{label}, single converged point (goal < 1 ms)", f"{single * 1e6:.0f} us"),
        (f"{label}, single point: minimal numpy, same model", f"{single_baseline * 1e6:.0f} us"),
        (f"{label}, single point with the stall search", f"{single_diagnostics * 1e6:.0f} us"),
        (f"{label}, single converged point, CPU time", f"{single_cpu * 1e6:.0f} us"),
        (f"{label}, {points}-point sweep per point, CPU time", f"{sweep_cpu * per_point:.1f} us"),
    ]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=1000)
    parser.add_argument("--rounds", type=int, default=7)
    args = parser.parse_args()
    table = rows(args.points, args.rounds)
    width = max(len(name) for name, _ in table)
    for name, value in table:
        print(f"{name:<{width}}  {value}")


if __name__ == "__main__":
    main()
