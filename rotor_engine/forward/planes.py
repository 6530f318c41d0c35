"""Reference planes of a rotor in forward flight (notes §2.15; ``docs/physics/forward-rotor.md``).

Four planes: the hub plane (HP, normal to the shaft), the tip-path plane (TPP, no 1/rev flapping), the
no-feathering plane (NFP, no 1/rev blade pitch) and the control plane (CP, the swashplate; equal to the NFP without
pitch–flap coupling). The engine keeps hub-plane values and converts. Tilting a plane by δ_c (its ψ = 0 edge raised,
i.e. tilted forward) and δ_s (its ψ = 90° edge raised) changes, exactly within the small-angle model::

    α′ = α + δ_c,  λ′ = λ + μδ_c,  β₁c′ = β₁c − δ_c,  β₁s′ = β₁s − δ_s,  θ₁s′ = θ₁s + δ_c,  θ₁c′ = θ₁c − δ_s,
    C_H′ = C_H + δ_c C_T,  C_Y′ = C_Y + δ_s C_T

and leaves C_T, C_Q, β₀, θ₀, μ, β₁c + θ₁s and β₁s − θ₁c unchanged. The cyclic θ₁c, θ₁s stored here is the blade
pitch (what the blade sees); with pitch–flap coupling K_P = tan δ₃ the swashplate cyclic is θ + K_Pβ in the hub
plane, where the coupling acts. Angles in radians, everything broadcasts over operating points.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..errors import RotorEngineError


@dataclass(frozen=True)
class PlaneQuantities:
    """The plane-dependent quantities of one rotor state, expressed in one reference plane (notes §2.15).

    Attributes
    ----------
    plane : str
        Key of :data:`PLANES` the values belong to.
    angle : ndarray or float
        Angle α from the flight path to the plane, positive nose-down (tilted forward) [rad].
    inflow_ratio : ndarray or float
        Inflow λ through the plane, positive down [-].
    ch, cy : ndarray or float
        In-plane force coefficients C_H (positive aft, toward ψ = 0) and C_Y (toward ψ = 90°) [-].
    theta_1c, theta_1s : ndarray or float
        Cyclic blade pitch in the plane [rad].
    beta_1c, beta_1s : ndarray or float
        First-harmonic flapping relative to the plane [rad].
    """

    plane: str
    angle: np.ndarray | float
    inflow_ratio: np.ndarray | float
    ch: np.ndarray | float
    cy: np.ndarray | float
    theta_1c: np.ndarray | float
    theta_1s: np.ndarray | float
    beta_1c: np.ndarray | float
    beta_1s: np.ndarray | float


@dataclass(frozen=True)
class ReferencePlanes:
    """One rotor state in all four reference planes (notes §2.15)."""

    hub: PlaneQuantities
    tip_path: PlaneQuantities
    no_feathering: PlaneQuantities
    control: PlaneQuantities


def _hub_tilt(hub: PlaneQuantities, pitch_flap_coupling: float):
    zero = np.zeros_like(np.asarray(hub.beta_1c, dtype=float))
    return zero, zero


def _tip_path_tilt(hub: PlaneQuantities, pitch_flap_coupling: float):
    return hub.beta_1c, hub.beta_1s  # TPP: δ = (β₁c, β₁s)


def _no_feathering_tilt(hub: PlaneQuantities, pitch_flap_coupling: float):
    return -np.asarray(hub.theta_1s), hub.theta_1c  # NFP: δ = (−θ₁s, θ₁c)


def _control_tilt(hub: PlaneQuantities, pitch_flap_coupling: float):
    theta_1c_sw = hub.theta_1c + pitch_flap_coupling * hub.beta_1c  # θ_sw = θ + K_Pβ (hub plane)
    theta_1s_sw = hub.theta_1s + pitch_flap_coupling * hub.beta_1s
    return -theta_1s_sw, theta_1c_sw  # CP: δ = (−θ₁s,sw, θ₁c,sw)


#: Reference planes: key (exposed by the API) → function (hub-plane quantities, K_P) → tilt (δ_c, δ_s) from the HP.
PLANES: dict[str, Callable[[PlaneQuantities, float], tuple]] = {
    "hub": _hub_tilt,
    "tip_path": _tip_path_tilt,
    "no_feathering": _no_feathering_tilt,
    "control": _control_tilt,
}


def _check_plane(plane: str) -> None:
    if plane not in PLANES:
        raise RotorEngineError(f"unknown reference plane {plane!r}; choose one of {sorted(PLANES)}",
                               parameter="plane")


def hub_plane(angle, inflow_ratio, ch, cy, theta_1c, theta_1s, beta_1c, beta_1s) -> PlaneQuantities:
    """Hub-plane quantities, broadcast to one shape (notes §2.15; ``docs/physics/forward-rotor.md``).

    Parameters
    ----------
    angle : array_like
        Shaft angle α_HP from the flight path, positive nose-down [rad].
    inflow_ratio : array_like
        Hub-plane inflow λ_HP, positive down [-].
    ch, cy : array_like
        Hub-plane in-plane force coefficients C_H (aft) and C_Y (toward ψ = 90°) [-].
    theta_1c, theta_1s : array_like
        Hub-plane cyclic blade pitch [rad].
    beta_1c, beta_1s : array_like
        Flapping relative to the hub plane [rad].
    """
    given = (angle, inflow_ratio, ch, cy, theta_1c, theta_1s, beta_1c, beta_1s)
    if all(type(v) is np.float64 for v in given):  # one state as numpy floats: already what the result holds
        return PlaneQuantities("hub", *given)
    values = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in given))
    values = [v[()] if v.ndim == 0 else v for v in values]
    return PlaneQuantities("hub", *values)


def tilt(quantities: PlaneQuantities, delta_c, delta_s, advance_ratio, thrust_coefficient,
         plane: str) -> PlaneQuantities:
    """The same rotor state seen from a plane tilted by (δ_c, δ_s) relative to ``quantities``' plane.

    α′ = α + δ_c, λ′ = λ + μδ_c, β₁c′ = β₁c − δ_c, β₁s′ = β₁s − δ_s, θ₁s′ = θ₁s + δ_c, θ₁c′ = θ₁c − δ_s,
    C_H′ = C_H + δ_cC_T, C_Y′ = C_Y + δ_sC_T (notes §2.15; ``docs/physics/forward-rotor.md``). Tilting back by
    (−δ_c, −δ_s) restores the original values exactly (up to rounding).

    Parameters
    ----------
    quantities : PlaneQuantities
        The state in its present plane.
    delta_c : array_like
        Tilt raising the new plane's ψ = 0 edge (forward tilt) [rad].
    delta_s : array_like
        Tilt raising the new plane's ψ = 90° edge [rad].
    advance_ratio : array_like
        μ [-] (the same in every plane in the small-angle model).
    thrust_coefficient : array_like
        C_T [-] (the same in every plane).
    plane : str
        Name of the new plane (a key of :data:`PLANES`).
    """
    _check_plane(plane)
    q = quantities
    return PlaneQuantities(
        plane=plane,
        angle=q.angle + delta_c,  # Eq. (2.15): α′ = α + δ_c
        inflow_ratio=q.inflow_ratio + advance_ratio * delta_c,  # λ′ = λ + μδ_c
        ch=q.ch + delta_c * thrust_coefficient,  # C_H′ = C_H + δ_cC_T
        cy=q.cy + delta_s * thrust_coefficient,  # C_Y′ = C_Y + δ_sC_T
        theta_1c=q.theta_1c - delta_s,  # θ₁c′ = θ₁c − δ_s
        theta_1s=q.theta_1s + delta_c,  # θ₁s′ = θ₁s + δ_c
        beta_1c=q.beta_1c - delta_c,  # β₁c′ = β₁c − δ_c
        beta_1s=q.beta_1s - delta_s,  # β₁s′ = β₁s − δ_s
    )


def plane_tilt(hub: PlaneQuantities, plane: str, pitch_flap_coupling: float = 0.0) -> tuple:
    """Tilt (δ_c, δ_s) [rad] of a reference plane relative to the hub plane (notes §2.15).

    TPP: (β₁c, β₁s); NFP: (−θ₁s, θ₁c); CP: (−θ₁s,sw, θ₁c,sw) with the swashplate cyclic θ_sw = θ + K_Pβ, all
    hub-plane values (``docs/physics/forward-rotor.md``).

    Parameters
    ----------
    hub : PlaneQuantities
        The state in the hub plane.
    plane : str
        A key of :data:`PLANES`.
    pitch_flap_coupling : float
        K_P = tan δ₃ [-] (only the control plane depends on it).
    """
    _check_plane(plane)
    if hub.plane != "hub":
        raise RotorEngineError("plane tilts are measured from hub-plane quantities", parameter="plane")
    return PLANES[plane](hub, pitch_flap_coupling)


def from_hub(hub: PlaneQuantities, plane: str, advance_ratio, thrust_coefficient,
             pitch_flap_coupling: float = 0.0) -> PlaneQuantities:
    """Hub-plane quantities converted to another reference plane (notes §2.15; ``docs/physics/forward-rotor.md``).

    Parameters
    ----------
    hub : PlaneQuantities
        The state in the hub plane.
    plane : str
        Target plane, a key of :data:`PLANES`.
    advance_ratio : array_like
        μ [-].
    thrust_coefficient : array_like
        C_T [-].
    pitch_flap_coupling : float
        K_P = tan δ₃ [-], for the control plane.
    """
    delta_c, delta_s = plane_tilt(hub, plane, pitch_flap_coupling)
    return tilt(hub, delta_c, delta_s, advance_ratio, thrust_coefficient, plane)


def to_hub(quantities: PlaneQuantities, delta_c, delta_s, advance_ratio, thrust_coefficient) -> PlaneQuantities:
    """Quantities given in a plane tilted by (δ_c, δ_s) from the hub plane, converted back to the hub plane.

    The inverse of :func:`tilt`: a tilt by (−δ_c, −δ_s) (notes §2.15; ``docs/physics/forward-rotor.md``).

    Parameters
    ----------
    quantities : PlaneQuantities
        The state in its plane.
    delta_c, delta_s : array_like
        That plane's tilt from the hub plane [rad] (e.g. β₁c, β₁s of the hub plane for the TPP).
    advance_ratio : array_like
        μ [-].
    thrust_coefficient : array_like
        C_T [-].
    """
    return tilt(quantities, -np.asarray(delta_c), -np.asarray(delta_s), advance_ratio, thrust_coefficient, "hub")


def reference_planes(hub: PlaneQuantities, advance_ratio, thrust_coefficient,
                     pitch_flap_coupling: float = 0.0) -> ReferencePlanes:
    """The state in all four reference planes (notes §2.15; ``docs/physics/forward-rotor.md``).

    For arrays the tilts of :data:`PLANES` are stacked and :func:`tilt`'s formulas applied once to all planes (the
    same operations on the same numbers, so the same values as :func:`from_hub` plane by plane, which is used when
    the inputs' shapes differ); one state given as numpy floats is converted plane by plane with numpy floats.

    Parameters
    ----------
    hub : PlaneQuantities
        The state in the hub plane.
    advance_ratio : array_like
        μ [-].
    thrust_coefficient : array_like
        C_T [-].
    pitch_flap_coupling : float
        K_P = tan δ₃ [-].
    """
    if hub.plane != "hub":
        raise RotorEngineError("plane tilts are measured from hub-plane quantities", parameter="plane")
    tilts = [PLANES[name](hub, pitch_flap_coupling) for name in PLANES]
    deltas = [delta for pair in tilts for delta in pair]
    q = hub
    values = (q.angle, q.inflow_ratio, q.ch, q.cy, q.theta_1c, q.theta_1s, q.beta_1c, q.beta_1s)
    shape = getattr(q.angle, "shape", None)
    if shape is None or any(getattr(v, "shape", None) != shape
                            for v in (*values, *deltas, advance_ratio, thrust_coefficient)):
        planes = {name: from_hub(hub, name, advance_ratio, thrust_coefficient, pitch_flap_coupling) for name in PLANES}
        return ReferencePlanes(**planes)
    if shape == ():  # one state: numpy-float arithmetic is cheaper than any stacking
        deltas = [d[()] if type(d) is np.ndarray else d for d in deltas]  # 0-d arrays as numpy floats
        return ReferencePlanes(**{name: tilt(hub, deltas[2 * k], deltas[2 * k + 1], advance_ratio, thrust_coefficient,
                                             name) for k, name in enumerate(PLANES)})
    delta = np.array(deltas, dtype=float).reshape((len(PLANES), 2) + shape)
    delta_c, delta_s = delta[:, 0], delta[:, 1]
    angle = q.angle + delta_c  # Eq. (2.15): α′ = α + δ_c, as in tilt()
    inflow_ratio = q.inflow_ratio + advance_ratio * delta_c  # λ′ = λ + μδ_c
    ch = q.ch + delta_c * thrust_coefficient  # C_H′ = C_H + δ_cC_T
    cy = q.cy + delta_s * thrust_coefficient  # C_Y′ = C_Y + δ_sC_T
    theta_1c = q.theta_1c - delta_s  # θ₁c′ = θ₁c − δ_s
    theta_1s = q.theta_1s + delta_c  # θ₁s′ = θ₁s + δ_c
    beta_1c = q.beta_1c - delta_c  # β₁c′ = β₁c − δ_c
    beta_1s = q.beta_1s - delta_s  # β₁s′ = β₁s − δ_s
    return ReferencePlanes(**{name: PlaneQuantities(name, angle[k], inflow_ratio[k], ch[k], cy[k], theta_1c[k],
                                                    theta_1s[k], beta_1c[k], beta_1s[k])
                              for k, name in enumerate(PLANES)})
