"""Stability: the eigenvalues against the swept parameter, the growth rate Re s with the stability boundary
Re s = 0 and the frequency Im s, the computed boundaries marked: Floquet flapping against μ, pitch–flap against
the torsion frequency, flap–lag against the lag frequency or the collective, and the typical section's V–g and
V–ω diagrams."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from . import Plot
from .common import BOUNDARY, figure, label, legend, swept, unit, values


def _panels(title: str) -> tuple[Figure, object, object]:
    fig = figure(8.0, 7.0)
    growth, frequency = fig.subplots(2, 1, sharex=True)
    growth.axhline(0.0, **BOUNDARY, label="stability boundary Re s = 0")
    growth.set_ylabel("Growth rate Re s [per rev]")
    frequency.set_ylabel("Frequency Im s [per rev]")
    fig.suptitle(title)
    return fig, growth, frequency


def _modes(per_point: list, x: np.ndarray) -> dict[str, tuple[list, list, list]]:
    """Eigenvalues grouped by mode label: (x, Re s, Im s) of each, over the points (null points skipped)."""
    groups: dict[str, tuple[list, list, list]] = {}
    for position, modes in zip(x, per_point, strict=True):
        for mode in modes or ():
            xs, real, imag = groups.setdefault(mode.get("label") or "mode", ([], [], []))
            xs.append(position)
            real.append(mode["real"])
            imag.append(mode["imag"])
    return groups


def _scatter(growth, frequency, groups: dict) -> None:
    for name, (xs, real, imag) in groups.items():
        growth.plot(xs, real, "o", markersize=4, label=f"{name} mode")
        frequency.plot(xs, np.abs(imag), "o", markersize=4, label=f"{name} mode")


def _boundary(axes_list, value: float | None, text: str, colour: str = "tab:red", unit: str = "") -> None:
    """A computed boundary as a vertical line on every panel, named in the first one's legend."""
    if value is not None:
        for axes in axes_list:
            axes.axvline(value, color=colour, linewidth=1.0, linestyle=":")
        axes_list[0].plot([], [], color=colour, linestyle=":", label=f"{text} = {value:.4g} {unit}".rstrip())


def _floquet(answer: dict, body: dict | None, extra: dict) -> Figure:
    mu = values(answer, "advance_ratio")
    exponents = answer.get("exponents_continued") or answer.get("exponents")
    per_point = exponents if isinstance(answer.get("advance_ratio"), list) else [exponents]
    fig, growth, frequency = _panels("Flap stability in forward flight (Floquet)")
    for root in range(2):
        pairs = [(m, e[root]) for m, e in zip(mu, per_point, strict=True) if e and len(e) > root]
        growth.plot([m for m, _ in pairs], [e["real"] for _, e in pairs], "o-", markersize=3,
                    label=f"exponent {root + 1}")
        frequency.plot([m for m, _ in pairs], [e["imag"] for _, e in pairs], "o-", markersize=3)
    _boundary([growth, frequency], answer.get("critical_advance_ratio"), "critical μ")
    frequency.set_xlabel("Advance ratio μ [-]")
    legend(growth, fontsize="small")
    return fig


def _pitch_flap(answer: dict, body: dict | None, extra: dict) -> Figure:
    torsion = values(answer, "torsion_frequency")
    eigenvalues = answer.get("eigenvalues")
    per_point = eigenvalues if isinstance(answer.get("torsion_frequency"), list) else [eigenvalues]
    fig, growth, frequency = _panels("Pitch–flap stability in hover")
    if not np.all(np.isnan(torsion)):
        _scatter(growth, frequency, _modes(per_point, torsion))
    _boundary([growth, frequency], answer.get("flutter_torsion_frequency"), "flutter ν_θ")
    _boundary([growth, frequency], answer.get("divergence_torsion_frequency"), "divergence ν_θ", "tab:purple")
    frequency.set_xlabel("Torsion frequency ν_θ [per rev]")
    legend(growth, fontsize="small")
    return fig


def _flap_lag(answer: dict, body: dict | None, extra: dict) -> Figure:
    key = swept(answer, ("lag_frequency", "collective"))
    x = values(answer, key)
    fig, growth, frequency = _panels("Flap–lag stability in hover")
    for name in ("flap", "lag"):
        modes = answer.get(f"{name}_mode")
        pairs = [(position, mode) for position, mode in zip(x, modes if isinstance(modes, list) else [modes],
                                                            strict=True) if mode]
        xs = [position for position, _ in pairs]
        growth.plot(xs, [mode["real"] for _, mode in pairs], "o-", markersize=4, label=f"{name} mode")
        frequency.plot(xs, [abs(mode["imag"]) for _, mode in pairs], "o-", markersize=4, label=f"{name} mode")
    frequency.set_xlabel("Lag frequency ν_ζ [per rev]" if key == "lag_frequency"
                         else label("Collective θ₀", answer, "collective"))
    legend(growth, fontsize="small")
    return fig


def _typical_section(answer: dict, body: dict | None, extra: dict) -> Figure:
    vg = answer["vg"]
    dimensional = vg.get("speed") is not None
    x = np.asarray(vg["speed"] if dimensional else vg["reduced_speed"], dtype=float)
    fig = figure(8.0, 7.0)
    damping, frequency = fig.subplots(2, 1, sharex=True)
    damping.axhline(0.0, **BOUNDARY, label="stability boundary")
    for mode in vg["modes"]:
        damping.plot(x, mode["growth_rate"], marker=".", label=f"{mode['label']} mode")
        frequency.plot(x, mode["frequency_ratio"], marker=".", label=f"{mode['label']} mode")
    flutter = answer.get("flutter_speed" if dimensional else "reduced_flutter_speed")
    divergence = answer.get("divergence_speed" if dimensional else "reduced_divergence_speed")
    speed_unit = unit(answer, "vg.speed") if dimensional else ""
    _boundary([damping, frequency], flutter, "flutter", unit=speed_unit)
    _boundary([damping, frequency], divergence, "divergence", "tab:purple", speed_unit)
    damping.set_ylabel("Growth rate Re s [per unit ω_α t]")
    frequency.set_ylabel("Frequency ratio ω/ω_α [-]")
    frequency.set_xlabel(label("Airspeed U", answer, "vg.speed") if dimensional
                         else "Reduced speed V = U/(bω_α) [-]")
    fig.suptitle("Typical section: V–g and V–ω diagrams")
    legend(damping, fontsize="small")
    return fig


PLOTS = {
    "/v1/stability/flap-floquet": Plot(_floquet),
    "/v1/stability/pitch-flap": Plot(_pitch_flap),
    "/v1/stability/flap-lag": Plot(_flap_lag),
    "/v1/stability/typical-section": Plot(_typical_section),
}
