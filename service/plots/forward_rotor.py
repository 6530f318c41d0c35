"""A rotor in forward flight: flapping against azimuth, and with include_maps the ψ × x polar maps of the angle
of attack and the Mach number with the reversed-flow circle x = −μ sin ψ (ψ = 0 downwind, over the tail; ψ = 90°
advancing, on the right; the flight direction up the page). The α map is blank where U_T = x + μ sin ψ ≤ 0.05."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from matplotlib.ticker import MaxNLocator

from . import Plot
from .common import colours, figure, label, legend, shown, unit

#: Tangential velocity U_T = x + μ sin ψ below which the α map is blank (as the answer's max_angle_of_attack).
MIN_TANGENTIAL_VELOCITY = 0.05
#: Azimuths at which the flapping series is drawn.
AZIMUTHS = np.linspace(0.0, 360.0, 181)


def flapping(harmonics: list[float], azimuth_deg: np.ndarray) -> np.ndarray:
    """β(ψ) = β₀ + Σₙ (β_nc cos nψ + β_ns sin nψ) from the coefficients (β₀, β₁c, β₁s, β₂c, β₂s, …)."""
    psi = np.radians(azimuth_deg)
    beta = np.full_like(psi, harmonics[0])
    for n, (cosine, sine) in enumerate(zip(harmonics[1::2], harmonics[2::2], strict=False), start=1):
        beta += cosine * np.cos(n * psi) + sine * np.sin(n * psi)
    return beta


def _points(answer: dict) -> list[dict]:
    """Each operating point's advance ratio, flap coefficients and maps."""
    sweep = isinstance(answer.get("advance_ratio"), list)
    count = len(answer["advance_ratio"]) if sweep else 1

    def at(key: str, index: int):
        value = answer.get(key)
        return value[index] if sweep and isinstance(value, list) else value

    points = []
    for index in range(count):
        harmonics = at("flap_harmonics", index) if answer.get("flap_harmonics") is not None else None
        if harmonics is None:
            harmonics = [at("beta_0", index), at("beta_1c", index), at("beta_1s", index)]
        if at("advance_ratio", index) is None or None in harmonics:
            continue  # a point outside validity
        points.append({"mu": at("advance_ratio", index), "harmonics": harmonics, "maps": at("maps", index)})
    return points


def _draw(answer: dict, body: dict | None, extra: dict) -> Figure:
    points = _points(answer)
    mapped = next((point for point in points if point["maps"]), None)
    fig = figure(12.0, 4.8) if mapped else figure()
    grid = fig.add_gridspec(1, 3 if mapped else 1)
    axes = fig.add_subplot(grid[0, 0])
    picked, note = shown(len(points))
    for colour, index in zip(colours(len(picked)), picked, strict=True):
        point = points[index]
        axes.plot(AZIMUTHS, flapping(point["harmonics"], AZIMUTHS), color=colour, label=f"μ = {point['mu']:.3g}")
    axes.set_xlim(0.0, 360.0)
    axes.set_xticks(range(0, 361, 90))
    axes.set_xlabel("Azimuth ψ [deg] (0 downwind)")
    axes.set_ylabel(label("Flapping β", answer, "beta_0"))
    axes.set_title(f"Flapping, hub plane{note}")
    legend(axes, fontsize="small")
    if mapped:
        maps = mapped["maps"]
        _polar(fig.add_subplot(grid[0, 1], projection="polar"), maps, "angle_of_attack", mapped["mu"],
               label("Angle of attack α", answer, unit=unit(answer, "maps.angle_of_attack", "deg")))
        if maps.get("mach") is not None:
            _polar(fig.add_subplot(grid[0, 2], projection="polar"), maps, "mach", mapped["mu"], "Mach number M [-]")
    return fig


def _polar(axes, maps: dict, key: str, mu: float, text: str) -> None:
    """A ψ × x map on the disk (rows are azimuths, closed around), with the reversed-flow circle x = −μ sin ψ."""
    psi = np.radians(np.asarray(maps["azimuth"], dtype=float))
    radius, field = np.asarray(maps["radius"], dtype=float), np.asarray(maps[key], dtype=float)
    theta = np.broadcast_to(psi[:, None], radius.shape)
    theta, radius, field = np.vstack([theta, theta[:1] + 2 * np.pi]), np.vstack([radius, radius[:1]]), np.vstack(
        [field, field[:1]])  # the first azimuth again at ψ + 360°: the map closes around the disk
    if key == "angle_of_attack":  # no angle of attack to speak of where the section sees hardly any flow
        field = np.where(radius + mu * np.sin(theta) > MIN_TANGENTIAL_VELOCITY, field, np.nan)
    low, high = np.nanpercentile(field, [2.0, 98.0])  # the few cells near the blank region would set the scale
    levels = MaxNLocator(14).tick_values(low, high)
    filled = axes.contourf(theta, radius, field, levels=levels, cmap="viridis", extend="both")
    axes.figure.colorbar(filled, ax=axes, shrink=0.8, label=text)
    circle = np.linspace(np.pi, 2 * np.pi, 91)
    axes.plot(circle, -mu * np.sin(circle), color="tab:red", linestyle="--", linewidth=1.2, label="reversed flow")
    axes.set_theta_zero_location("S")  # ψ = 0 over the tail, the flight direction up the page
    axes.set_theta_direction(1)  # counter-clockwise seen from above: ψ = 90° advancing on the right
    axes.set_ylim(0.0, 1.0)
    axes.set_yticks([0.25, 0.5, 0.75, 1.0])
    axes.grid(alpha=0.4)
    axes.set_title(f"{text.split(' [')[0]}, μ = {mu:.3g}", fontsize="medium")


PLOTS = {"/v1/forward/rotor": Plot(_draw)}
