"""Shared hypothesis strategies: rotors and operating points across the range the API accepts."""

import numpy as np
from hypothesis import strategies as st

from rotor_engine.airfoils.models import LinearAirfoil
from rotor_engine.rotor import Rotor, linear_twist, tapered_chord

radius = st.floats(0.3, 20.0)
blade_count = st.integers(2, 8)
solidity = st.floats(0.03, 0.15)
twist_deg = st.floats(-16.0, 0.0)
root_cutout = st.floats(0.0, 0.3)
lift_curve_slope = st.floats(4.0, 2 * np.pi)
collective_deg = st.floats(1.0, 16.0)
tip_speed = st.floats(80.0, 260.0)
climb_rate = st.floats(0.0, 20.0)
thrust = st.floats(10.0, 2e5)
density = st.floats(0.5, 1.4)
tip_loss = st.sampled_from(["none", "betz"])


@st.composite
def drag(draw) -> tuple[float, float, float]:
    """A drag polynomial (δ0, δ1, δ2) with C_d0 >= 0 at every angle, as the API requires: δ1² <= 4 δ0 δ2. (Without
    that, the long profile found figures of merit above 1 from negative profile power.)"""
    d0, d2 = draw(st.floats(0.006, 0.012)), draw(st.floats(0.0, 0.8))
    return d0, draw(st.floats(-min(0.03, 0.999 * 2.0 * np.sqrt(d0 * d2)), 0.0)), d2  # 0.999: rounding margin


@st.composite
def rotors(draw) -> Rotor:
    r, b, s = draw(radius), draw(blade_count), draw(solidity)
    return Rotor(r, b, tapered_chord(s * np.pi * r / b), linear_twist(np.radians(draw(twist_deg))),
                 draw(root_cutout), LinearAirfoil(draw(lift_curve_slope), draw(drag())))
