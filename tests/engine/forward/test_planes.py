# Reference-plane transformations, notes §2.15 (docs/physics/forward-rotor.md).
# Sources: the §2.12 test table of the physics page (HP and TPP rows of the closed forms, λ_T = 0.0513978),
# the definitions of the planes (TPP: no 1/rev flapping; NFP: no 1/rev pitch; CP = NFP without δ₃) and the
# invariants the page lists (C_T, C_Q, β₀, θ₀, β₁c + θ₁s, β₁s − θ₁c), plus the invariance of λC_T − μC_H (the
# energy identity's flow work). Tolerance: half a unit of the page's last printed digit for its numbers, 1e-18
# absolute for C_H,T − C_H,H − β₁cC_T, 1e-15 relative for identities.

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from rotor_engine.errors import RotorEngineError
from rotor_engine.forward.closed_form import BladeProperties, closed_form_rotor
from rotor_engine.forward.planes import PLANES, from_hub, hub_plane, plane_tilt, reference_planes, tilt, to_hub

# §2.12 test table, HP row (per σ; σ = 1 here) and the page's harmonic flapping, converted to radians.
MU, LAM_H, CT = 0.25, 0.04, 0.0164141
CH_H, CY_H = 1.00816e-3, -1.69331e-4
BETA_1C, BETA_1S = np.radians(2.612195), np.radians(0.874291)
THETA_1C, THETA_1S = 0.02, -0.08

angle = st.floats(-0.3, 0.3)
small = st.floats(-0.05, 0.05)


def page_hub(alpha=0.0):
    return hub_plane(alpha, LAM_H, CH_H, CY_H, THETA_1C, THETA_1S, BETA_1C, BETA_1S)


def test_section_2_12_table_tpp_row_is_hp_row_transformed():
    # the HP state at full precision (closed forms, tested against the page's HP row in test_closed_form.py)
    blade = BladeProperties(solidity=1.0, lift_slope=5.73, drag_coefficient=0.01, twist=-0.14, lock_number=8.0)
    rotor = closed_form_rotor(blade, MU, LAM_H, 0.2 - 0.75 * 0.14, THETA_1C, THETA_1S, diagnostics=False)
    hub = rotor.planes.hub
    tpp = from_hub(hub, "tip_path", MU, rotor.ct)
    assert tpp.inflow_ratio == pytest.approx(0.0513978, abs=5e-8)  # page: λ_T = 0.0513978
    assert tpp.ch == pytest.approx(1.75650e-3, abs=5e-9)  # page: C_H,T/σ = 1.75650e-3
    assert tpp.cy == pytest.approx(8.11351e-5, abs=5e-10)  # page: C_Y,T/σ = 8.11351e-5
    assert tpp.ch - hub.ch - hub.beta_1c * rotor.ct == pytest.approx(0.0, abs=1e-18)  # page: C_H,T − C_H,H = β₁cC_T
    # the page's rounded HP row gives its TPP row within the propagated rounding of the inputs
    rounded = from_hub(page_hub(), "tip_path", MU, CT)
    assert rounded.ch == pytest.approx(1.75650e-3, abs=2e-8)
    assert rounded.cy == pytest.approx(8.11351e-5, abs=2e-9)


def test_tip_path_plane_has_no_flapping_and_no_feathering_plane_no_cyclic():
    planes = reference_planes(page_hub(), MU, CT)
    assert (planes.tip_path.beta_1c, planes.tip_path.beta_1s) == (0.0, 0.0)
    assert (planes.no_feathering.theta_1c, planes.no_feathering.theta_1s) == (0.0, 0.0)
    assert planes.hub == page_hub()


def test_tip_path_angle_is_shaft_angle_plus_beta_1c():
    alpha = np.radians(3.0)
    assert from_hub(page_hub(alpha), "tip_path", MU, CT).angle == pytest.approx(alpha + BETA_1C, rel=1e-15)


def test_control_plane_is_no_feathering_plane_without_delta3():
    planes = reference_planes(page_hub(), MU, CT, pitch_flap_coupling=0.0)
    assert {**vars(planes.control), "plane": ""} == {**vars(planes.no_feathering), "plane": ""}


def test_control_plane_with_delta3_removes_the_swashplate_cyclic():
    kp = 0.5  # δ₃ = 26.6°: the blade pitch is θ_sw − K_Pβ, so in the CP the blade cyclic is −K_Pβ (hub flapping)
    control = from_hub(page_hub(), "control", MU, CT, pitch_flap_coupling=kp)
    assert control.theta_1c == pytest.approx(-kp * BETA_1C, rel=1e-14)
    assert control.theta_1s == pytest.approx(-kp * BETA_1S, rel=1e-14)


@given(alpha=angle, lam=small, ch=small, cy=small, t1c=angle, t1s=angle, b1c=angle, b1s=angle,
       mu=st.floats(0.0, 0.5), ct=st.floats(0.001, 0.02), kp=st.floats(-1.0, 1.0))
def test_invariants_of_section_2_15_in_every_plane(alpha, lam, ch, cy, t1c, t1s, b1c, b1s, mu, ct, kp):
    hub = hub_plane(alpha, lam, ch, cy, t1c, t1s, b1c, b1s)
    for name in PLANES:
        q = from_hub(hub, name, mu, ct, kp)
        assert q.plane == name
        assert q.beta_1c + q.theta_1s == pytest.approx(b1c + t1s, abs=1e-15)
        assert q.beta_1s - q.theta_1c == pytest.approx(b1s - t1c, abs=1e-15)
        # flow work λC_T − μC_H of the energy identity does not depend on the plane
        assert q.inflow_ratio * ct - mu * q.ch == pytest.approx(lam * ct - mu * ch, abs=1e-16)
        # the free stream is fixed: λ − μα (its inflow, small angles) and C_Tα − C_H (the force along the path)
        assert q.inflow_ratio - mu * q.angle == pytest.approx(lam - mu * alpha, abs=1e-15)
        assert ct * q.angle - q.ch == pytest.approx(ct * alpha - ch, abs=1e-16)


@given(delta_c=angle, delta_s=angle, mu=st.floats(0.0, 0.5), ct=st.floats(0.001, 0.02))
def test_tilting_back_restores_the_hub_plane(delta_c, delta_s, mu, ct):
    hub = page_hub(0.05)
    tilted = tilt(hub, delta_c, delta_s, mu, ct, "tip_path")
    back = to_hub(tilted, delta_c, delta_s, mu, ct)
    for field in ("angle", "inflow_ratio", "ch", "cy", "theta_1c", "theta_1s", "beta_1c", "beta_1s"):
        assert getattr(back, field) == pytest.approx(getattr(hub, field), abs=1e-15)
    assert back.plane == "hub"


def test_a_sweep_converts_like_its_points():
    mu = np.array([0.1, 0.2, 0.3])
    b1c = np.radians([1.0, 2.0, 3.0])
    sweep = from_hub(hub_plane(0.02, LAM_H, CH_H, CY_H, THETA_1C, THETA_1S, b1c, BETA_1S), "tip_path", mu, CT)
    for i in range(3):
        point = from_hub(hub_plane(0.02, LAM_H, CH_H, CY_H, THETA_1C, THETA_1S, b1c[i], BETA_1S), "tip_path",
                         mu[i], CT)
        assert sweep.inflow_ratio[i] == point.inflow_ratio and sweep.ch[i] == point.ch


def test_unknown_plane_is_refused():
    with pytest.raises(RotorEngineError, match="unknown reference plane"):
        from_hub(page_hub(), "shaft", MU, CT)


def test_tilts_are_measured_from_the_hub_plane():
    tpp = from_hub(page_hub(), "tip_path", MU, CT)
    with pytest.raises(RotorEngineError, match="hub-plane quantities"):
        plane_tilt(tpp, "no_feathering")


@given(alpha=angle, lam=small, ch=small, cy=small, t1c=angle, t1s=angle, b1c=angle, b1s=angle,
       mu=st.floats(0.0, 0.5), ct=st.floats(0.001, 0.02), kp=st.floats(-1.0, 1.0))
def test_all_planes_at_once_equal_each_plane_converted(alpha, lam, ch, cy, t1c, t1s, b1c, b1s, mu, ct, kp):
    # reference_planes stacks the four tilts; from_hub converts one plane: the same operations, so equal values
    # and types, for numpy floats (one state) and for arrays (a sweep)
    for wrap in (np.float64, lambda v: np.full(3, v)):
        hub = hub_plane(*(wrap(v) for v in (alpha, lam, ch, cy, t1c, t1s, b1c, b1s)))
        planes = reference_planes(hub, wrap(mu), wrap(ct), wrap(kp))
        for name in PLANES:
            one = from_hub(hub, name, wrap(mu), wrap(ct), wrap(kp))
            for field in ("angle", "inflow_ratio", "ch", "cy", "theta_1c", "theta_1s", "beta_1c", "beta_1s"):
                stacked = getattr(getattr(planes, name), field)
                assert np.array_equal(stacked, getattr(one, field))
                assert type(stacked) is type(getattr(one, field))
