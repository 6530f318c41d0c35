"""BEMT in axial descent and vertical autorotation (rotor_engine.bemt_descent) against sources outside it.

Each test names its source and tolerance. Closed forms are the notes' (P. P. Friedmann, AE 545 §2.5–2.7,
restated in docs/physics/axial-flight.md), worked here by hand; independent numerics are the engine's
separately derived solvers: bemt.bemt (hover and climb), descent.descent_bet (uniform-inflow BET closed
by the same induced-velocity curve) and autorotation.vertical_autorotation (uniform inflow, §2.7).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from rotor_engine.airfoils.models import LinearAirfoil
from rotor_engine.axial import descent
from rotor_engine.axial.autorotation import vertical_autorotation
from rotor_engine.axial.bemt import bemt
from rotor_engine.axial.bemt_autorotation import bemt_autorotation
from rotor_engine.axial.bemt_descent import JUMP_BRIDGE, bemt_descent
from rotor_engine.errors import ConvergenceError, NoSolutionError, OutsideValidityError, RotorEngineError
from rotor_engine.inflow import induced_velocity
from rotor_engine.rotor import Linear, Rotor, linear_twist
from tests import strategies as s

MODELS = ("johnson_quartic", "young", "johnson_cubic")
RHO, RADIUS, BLADES, CHORD, A_SLOPE = 1.225, 5.0, 4, 0.3, 5.73
SIGMA = BLADES * CHORD / (math.pi * RADIUS)  # b c / (π R)
OMEGA = 40.0  # tip speed 200 m/s
TIP_SPEED = OMEGA * RADIUS
WEIGHT = 2.0e4
CONSTANT_DRAG = (0.01, 0.0, 0.0)


@dataclass(frozen=True)
class IdealTwist:
    """twist(x) = θ_t/x, so that rotor.pitch(θ_t/0.75, x) = θ_t/x (Eq. 2.5.40's blade)."""

    theta_tip: float

    def __call__(self, x):
        return self.theta_tip / np.asarray(x, dtype=float)


def make_rotor(twist_deg=0.0, root_cutout=0.0, drag=CONSTANT_DRAG, stall_deg=None, twist=None):
    """Constant-chord rotor (σ = 0.0764); linear twist root to tip unless ``twist`` is given."""
    stall = None if stall_deg is None else math.radians(stall_deg)
    return Rotor(RADIUS, BLADES, Linear(CHORD, CHORD),
                 twist if twist is not None else linear_twist(math.radians(twist_deg)), root_cutout,
                 LinearAirfoil(A_SLOPE, drag, stall))


def quadrature(result, values):
    """∫ values dx over the blade with the result's own cell widths."""
    return np.sum(values * result.stations.weight, axis=1)


# --- Hover and climb: the module is bemt.bemt there --------------------------------------------------
# Source: rotor_engine.bemt (Eq. 2.5.37 with Prandtl's F, solved by its own closed form + Newton). For
# V_c >= 0 no station touches the descent model; reversed-thrust tips (0.5°, 1° collective with -10°
# twist) use bemt's own continuation. Tolerance 1e-8 relative on C_T and C_Q, 1e-9 absolute on λ (both
# solvers stop at 1e-10 on λ).

@pytest.mark.parametrize("model", MODELS)
def test_hover_and_climb_reproduce_bemt(model):
    rotor = make_rotor(-10.0, 0.1, drag=(0.0081, -0.0216, 0.4))
    collective = np.radians([0.5, 1.0, 4.0, 8.0, 12.0, 8.0, 12.0])
    climb = np.array([0.0, 1.0, 0.0, 0.0, 3.0, 8.0, 15.0])
    ours = bemt_descent(rotor, OMEGA, RHO, collective=collective, climb_rate=climb, model=model)
    ref = bemt(rotor, OMEGA, RHO, collective=collective, climb_rate=climb)
    np.testing.assert_allclose(ours.thrust_coefficient, ref.thrust_coefficient, rtol=1e-8)
    np.testing.assert_allclose(ours.torque_coefficient, ref.torque_coefficient, rtol=1e-8)
    np.testing.assert_allclose(ours.stations.inflow_ratio, ref.stations.inflow_ratio, atol=1e-9)
    assert ours.stations.thrust_reversed[:2].any()  # the continuation was exercised
    assert np.all(ours.flight_state == "normal_working")


# --- Windmill brake: annulus momentum, Eqs. (2.5.48), (2.5.52) ------------------------------------------
# Source: axial-flight.md §2.5.3: in the windmill brake state T = 2ρA(|V_c| − v)v, i.e. per annulus with
# F = 1, dC_T = 4xλ_i(|λ_c| − λ_i)dx. At 120 m/s (λ_c = −0.6) every station has X <= −2. Tolerance 1e-9
# relative (solver tolerance 1e-10 on λ).

@pytest.mark.parametrize("model", MODELS)
def test_windmill_brake_annulus_momentum_eq_2_5_52(model):
    rotor = make_rotor(-8.0)
    collective, climb = np.radians([2.0, 6.0, 10.0]), -120.0
    result = bemt_descent(rotor, OMEGA, RHO, collective=collective, climb_rate=climb, model=model, tip_loss="none")
    st_ = result.stations
    lam_c = climb / TIP_SPEED
    lam_i = st_.inflow_ratio - lam_c
    assert np.all(st_.local_climb_ratio <= -2.0) and np.all(st_.branch == "momentum_windmill_brake")
    assert np.all(st_.flight_state == "windmill_brake") and st_.momentum_valid.all()
    assert st_.negative_inflow.all()  # upflow everywhere, and flagged
    momentum = 4.0 * st_.x * lam_i * (abs(lam_c) - lam_i)  # Eq. (2.5.48) per annulus
    np.testing.assert_allclose(quadrature(result, momentum), result.thrust_coefficient, rtol=1e-9)
    assert np.all(result.flight_state == "windmill_brake")


# --- Ideal twist: uniform inflow in descent, equal to uniform-inflow BET, Eq. (2.5.40) + §2.6 --------------
# Source: with θ = θ_t/x, constant chord and F = 1 the annulus balance (σa/2)(θ_t − λ)x = 4xλ_h² has the
# same root at every station (Eq. 2.5.40's argument, unchanged for the local curve), so λ is uniform and
# C_T = 2λ_h² (x0 = 0): exactly descent.descent_bet's closure by the same curve. The midpoint rule is exact
# for these linear integrands, so only the solvers differ: BEMT stops at 1e-10 on λ, descent_bet accepts a
# balance to 1e-7 of F(0) (its square-root end at x = −2). Tolerance 1e-8 relative on λ, C_T and the
# induced torque λC_T. The profile torque (σ/2)C_d∫x³dx is the one integrand the midpoint rule does not
# integrate exactly: Σx³h = 1/4 − h²/8 for h = 1/n (checked to 1e-12 relative).

@pytest.mark.parametrize("model", MODELS)
@pytest.mark.parametrize("climb", [-80.0, -45.0, -20.0, -5.0])
def test_ideal_twist_uniform_inflow_matches_descent_bet(model, climb):
    theta_t = math.radians(6.0)
    rotor = make_rotor(twist=IdealTwist(theta_t))
    ours = bemt_descent(rotor, OMEGA, RHO, collective=theta_t / 0.75, climb_rate=climb, model=model,
                        tip_loss="none")
    ref = descent.descent_bet(rotor, OMEGA, RHO, collective=theta_t / 0.75, climb_rate=climb, model=model)
    assert np.ptp(ours.stations.inflow_ratio) <= 1e-12  # uniform inflow
    np.testing.assert_allclose(ours.stations.inflow_ratio[:, 0], ref.inflow_ratio, rtol=1e-8)
    np.testing.assert_allclose(ours.thrust_coefficient, ref.thrust_coefficient, rtol=1e-8)
    profile = 0.5 * SIGMA * CONSTANT_DRAG[0] * (0.25 - 0.125 / 50**2)
    np.testing.assert_allclose(ours.profile_power_coefficient, profile, rtol=1e-12)
    np.testing.assert_allclose(ours.torque_coefficient - ours.profile_power_coefficient,
                               ref.inflow_ratio * ref.thrust_coefficient, rtol=1e-8)
    assert ours.flight_state == ref.flight_state


# --- A normal rotor against uniform-inflow BET in the windmill brake -------------------------------------
# Source: descent.descent_bet. In deep windmill brake (disk x <= −2.1) λ ≈ λ_c + small λ_i, so local and
# uniform inflow give nearly the same angles of attack: without tip loss C_T agrees to 2 % (measured
# 0.2 %), C_Q to 3 % (local C_d(α) against C_d at the mean α). Prandtl's tip loss, which descent_bet lacks,
# removes 5-8 % of the thrust here: tolerance 10 %, and BEMT must be the lower.

@pytest.mark.parametrize("model", MODELS)
def test_normal_rotor_close_to_uniform_inflow_in_windmill_brake(model):
    rotor = make_rotor(-8.0, drag=(0.0081, -0.0216, 0.4))
    collective = np.radians([4.0, 8.0, 12.0, 4.0, 8.0, 12.0])
    climb = np.array([-60.0, -60.0, -60.0, -120.0, -120.0, -120.0])
    ref = descent.descent_bet(rotor, OMEGA, RHO, collective=collective, climb_rate=climb, model=model)
    assert np.all(ref.climb_ratio <= -2.1)
    plain = bemt_descent(rotor, OMEGA, RHO, collective=collective, climb_rate=climb, model=model, tip_loss="none")
    np.testing.assert_allclose(plain.thrust_coefficient, ref.thrust_coefficient, rtol=0.02)
    np.testing.assert_allclose(plain.torque_coefficient, ref.torque_coefficient, rtol=0.03)
    lossy = bemt_descent(rotor, OMEGA, RHO, collective=collective, climb_rate=climb, model=model)
    np.testing.assert_allclose(lossy.thrust_coefficient, ref.thrust_coefficient, rtol=0.10)
    assert np.all(lossy.thrust_coefficient < plain.thrust_coefficient)


# --- Jumps of the curve: bridged stations, continuity ---------------------------------------------------
# Source: the module's documented rule. On the quartic's jump at X = −2 (v/v_h 1 → 1.176, §2.5.3) a station
# sits at λ_h = |λ_c|/2 with λ between the two branch limits λ_c/2 and λ_c(1 − 1.176/2), and its blade
# thrust equals 4Fxλ_h² (F = 1 here). Tolerances: 1e-15 relative on λ_h (set, not solved), 1e-10 absolute
# on the balance (solver tolerance on λ times dC_T/dλ ≈ σa x/2).

def test_quartic_jump_stations_are_bridged_and_balanced():
    rotor = make_rotor(-10.0, 0.1)
    climb = -30.0
    result = bemt_descent(rotor, OMEGA, RHO, collective=math.radians(2.0), climb_rate=climb, tip_loss="none")
    st_ = result.stations
    jump = st_.on_jump[0]
    assert jump.sum() >= 5
    lam_c = climb / TIP_SPEED
    mu = st_.local_hover_inflow[0, jump]
    np.testing.assert_allclose(mu, abs(lam_c) / 2, rtol=1e-15)
    upper = lam_c * (1.0 - induced_velocity.induced_velocity_ratio(-2.0 + 1e-15).induced_velocity_ratio / 2.0)
    lam = st_.inflow_ratio[0, jump]
    assert np.all((lam >= lam_c / 2) & (lam <= upper))
    np.testing.assert_allclose(st_.dct_dx[0, jump], 4.0 * st_.x[0, jump] * mu**2, atol=1e-10)
    assert np.all(st_.branch[0, jump] == JUMP_BRIDGE) and not st_.momentum_valid[0, jump].any()
    assert any("jump" in w for w in result.warnings)


# Source: the module's rule (smallest λ_h, jumps bridged) makes each station, hence C_T and C_Q, continuous
# in V_c (regression property). Sampled every 0.04 m/s from -60 to -1 m/s, no step of C_T or C_Q exceeds
# 4 times the median step (measured <= 2.6; a station jumping across the quartic's gap would give > 50).

@pytest.mark.parametrize("model", MODELS)
def test_thrust_and_torque_continuous_in_descent_rate(model):
    climb = np.linspace(-60.0, -1.0, 1476)
    result = bemt_descent(make_rotor(-10.0, 0.1), OMEGA, RHO, collective=math.radians(4.0), climb_rate=climb,
                          model=model)
    for values in (result.thrust_coefficient, result.torque_coefficient):
        step = np.abs(np.diff(values))
        assert step.max() <= 4.0 * np.median(step)


# --- Reversed thrust in descent: mirrored climb momentum ----------------------------------------------------
# Source: axial-flight.md §2.5.3 with the frame flipped: an annulus pushing air up while the rotor descends
# is a rotor climbing in its own frame, T = 2ρA(V + v)v there; back in the engine's frame, with F = 1,
# dC_T = 4xλ_i(|λ_c| − λ_i) with λ_i < 0 ("the windmill sign"). Tolerance 1e-10 absolute.

def test_reversed_thrust_stations_in_descent_obey_mirrored_climb_momentum():
    rotor = make_rotor(-8.0)
    climb = -20.0
    result = bemt_descent(rotor, OMEGA, RHO, collective=math.radians(-6.0), climb_rate=climb, tip_loss="none")
    st_ = result.stations
    rev = st_.thrust_reversed[0]
    assert 0 < rev.sum() < rev.size
    lam_c = climb / TIP_SPEED
    lam_i = st_.inflow_ratio[0, rev] - lam_c
    assert np.all(lam_i < 0.0) and np.all(st_.dct_dx[0, rev] < 0.0)
    np.testing.assert_allclose(st_.dct_dx[0, rev], 4.0 * st_.x[0, rev] * lam_i * (abs(lam_c) - lam_i), atol=1e-10)
    assert np.all(st_.flight_state[0, rev] == "normal_working") and st_.momentum_valid[0, rev].all()


# --- Properties over the input space -----------------------------------------------------------------------

FLOAT_FIELDS = ("thrust_coefficient", "torque_coefficient", "induced_power_coefficient", "inflow_ratio",
                "thrust", "power", "hover_induced_velocity", "climb_ratio", "net_inflow_ratio", "residual")
STATION_FIELDS = ("inflow_ratio", "inflow_angle", "angle_of_attack", "lift_coefficient", "drag_coefficient",
                  "tip_loss_factor", "dct_dx", "dcq_dx", "local_hover_inflow", "local_climb_ratio",
                  "local_induced_velocity_ratio", "residual")


@settings(max_examples=60, deadline=None)
@given(rotor=s.rotors(), tip=s.tip_speed, collective_deg=st.floats(-4.0, 16.0),
       model=st.sampled_from(MODELS), tip_loss=st.sampled_from(["prandtl", "none"]))
def test_property_finite_and_flagged_down_to_three_hover_velocities(rotor, tip, collective_deg, model, tip_loss):
    omega, theta = tip / rotor.radius, math.radians(collective_deg)
    hover = bemt_descent(rotor, omega, RHO, collective=theta, climb_rate=0.0, model=model, tip_loss=tip_loss)
    v_h = max(float(hover.hover_induced_velocity[0]), 0.5)
    climb = np.array([-3.0, -2.3, -2.0, -1.8, -1.2, -0.6, -0.05, 0.0, 0.5]) * v_h
    result = bemt_descent(rotor, omega, RHO, collective=theta, climb_rate=climb, model=model, tip_loss=tip_loss)
    for name in FLOAT_FIELDS:
        assert np.all(np.isfinite(getattr(result, name))), name
    for name in STATION_FIELDS:
        assert np.all(np.isfinite(getattr(result.stations, name))), name
    st_ = result.stations
    assert result.converged.all()
    np.testing.assert_array_equal(st_.negative_inflow, st_.inflow_ratio < 0.0)
    # reversed stations carry negative thrust, the others positive (to the λ tolerance 1e-10 times dC_T/dλ)
    assert np.all(st_.dct_dx[st_.thrust_reversed] <= 1e-9) and np.all(st_.dct_dx[~st_.thrust_reversed] >= -1e-9)
    assert set(np.unique(st_.flight_state)) <= set(induced_velocity.FLIGHT_STATES)
    parts = result.induced_power_coefficient + result.climb_power_coefficient + result.profile_power_coefficient
    np.testing.assert_allclose(parts, result.power_coefficient, rtol=1e-10, atol=1e-14)


# Source: property, sweep ≡ pointwise (rows are independent). Tolerance: exact.
def test_sweep_equals_pointwise():
    rotor = make_rotor(-10.0, 0.1)
    collective, climb = np.radians([2.0, 6.0, 10.0]), np.array([-40.0, -15.0, -3.0])
    sweep = bemt_descent(rotor, OMEGA, RHO, collective=collective, climb_rate=climb)
    for i in range(3):
        one = bemt_descent(rotor, OMEGA, RHO, collective=collective[i], climb_rate=climb[i])
        np.testing.assert_array_equal(one.stations.inflow_ratio[0], sweep.stations.inflow_ratio[i])


def test_unconverged_points_raise_or_are_flagged():
    rotor, theta = make_rotor(-10.0), math.radians(8.0)
    with pytest.raises(ConvergenceError, match="operating point"):
        bemt_descent(rotor, OMEGA, RHO, collective=theta, climb_rate=-20.0, max_iterations=1)
    flagged = bemt_descent(rotor, OMEGA, RHO, collective=theta, climb_rate=-20.0, max_iterations=1, on_failure="flag")
    assert not flagged.converged[0] and np.all(np.isfinite(flagged.stations.inflow_ratio))
    assert any("not converged" in w for w in flagged.warnings)


def test_bad_inputs_name_the_parameter():
    rotor = make_rotor()
    with pytest.raises(RotorEngineError, match="unknown induced-velocity model") as info:
        bemt_descent(rotor, OMEGA, RHO, collective=0.1, climb_rate=-5.0, model="glauert")
    assert info.value.parameter == "model"
    with pytest.raises(OutsideValidityError, match="climb rate must be finite"):
        bemt_descent(rotor, OMEGA, RHO, collective=0.1, climb_rate=[-5.0, np.nan])
    with pytest.raises(OutsideValidityError, match="rotor speed"):
        bemt_descent(rotor, -1.0, RHO, collective=0.1, climb_rate=-5.0)


# --- Vertical autorotation, §2.7 ---------------------------------------------------------------------------
# Source: §2.7's energy balance, C_Q = 0 ⇔ ∫λ dC_T + C_P0 = 0, i.e. ∫(σ/2)(φC_l + C_d)x³dx = 0, recomputed
# here from the returned sections. Tolerance 1e-9 absolute (the search stops at |C_Q| <= 1e-12).

@pytest.mark.parametrize("model", MODELS)
def test_autorotation_energy_balance_section_2_7(model):
    rotor = make_rotor(-8.0, 0.15, drag=(0.0081, -0.0216, 0.4))
    result = bemt_autorotation(rotor, RHO, WEIGHT, np.radians([0.0, 3.0, 6.0, 10.0]), model)
    st_ = result.stations
    torque = 0.5 * st_.local_solidity * (st_.inflow_angle * st_.lift_coefficient + st_.drag_coefficient) * st_.x**3
    assert np.all(np.abs(quadrature(result, torque)) <= 1e-9)
    balance = result.induced_power_coefficient + result.climb_power_coefficient + result.profile_power_coefficient
    assert np.all(np.abs(balance) <= 1e-9) and result.converged.all()
    assert np.all(result.climb_inflow_ratio < 0.0) and np.all(result.descent_rate > 0.0)


# Source: §2.7 at θ0 = 0, constant C_d0, no twist, cut-out or tip loss: every annulus has the same balance,
# so the inflow is uniform and the notes' closed forms hold: λ = −√(C_d0/(2a)), C_T = σ√(aC_d0/32),
# x_e = 1/√2. BEMT's midpoint rule gives ∫x³dx = 1/4 − h²/8 exactly (h = 1/n, cubic integrand), so its
# profile torque is (1 − h²/2) times the exact one and λ, C_T scale by √(1 − h²/2): checked to 1e-9
# relative. x_e is interpolated linearly between stations (1e-3). The descent rate is the uniform module's
# (same curve, same net inflow up to the h² factor): 1e-3 relative.

@pytest.mark.parametrize("model", MODELS)
def test_autorotation_zero_collective_closed_forms_section_2_7(model):
    cd0, n = 0.01, 50
    rotor = make_rotor()
    result = bemt_autorotation(rotor, RHO, WEIGHT, 0.0, model, stations=n, tip_loss="none")
    scale = math.sqrt(1.0 - 0.5 / n**2)
    assert float(result.thrust_coefficient[0]) == pytest.approx(SIGMA * math.sqrt(A_SLOPE * cd0 / 32) * scale,
                                                                rel=1e-9)
    np.testing.assert_allclose(result.stations.inflow_ratio, -math.sqrt(cd0 / (2 * A_SLOPE)) * scale, rtol=1e-9)
    assert float(result.equilibrium_station[0]) == pytest.approx(1 / math.sqrt(2), abs=1e-3)
    uniform = vertical_autorotation(rotor, RHO, WEIGHT, 0.0, model)
    assert float(result.descent_rate[0]) == pytest.approx(float(uniform.descent_rate), rel=1e-3)
    assert result.flight_state[0] == uniform.flight_state


# Source: autorotation.vertical_autorotation (uniform inflow, Eqs. 2.7.62-2.7.65) for an untwisted rotor with
# constant C_d0 and F = 1. With θ0 > 0 the annulus loading (σa/2)(θx − λ)x grows outward, so the local
# inflow is not uniform: BEMT's C_T is 0.3-2.6 % above uniform inflow over 2-11° (tolerance 4 %), its
# descent rate within 0.5 % (tolerance 1.5 %), and its equilibrium station sits 0.03-0.07 inboard of the
# uniform x_e (tolerance 0.1). The sign structure must be the notes' (Fig. 2.23): driving inboard of x_e,
# driven outboard.

@pytest.mark.parametrize("model", MODELS)
def test_autorotation_close_to_uniform_inflow_untwisted(model):
    rotor = make_rotor()
    collective = np.radians([2.0, 5.0, 8.0, 11.0])
    ours = bemt_autorotation(rotor, RHO, WEIGHT, collective, model, tip_loss="none")
    ref = vertical_autorotation(rotor, RHO, WEIGHT, collective, model)
    np.testing.assert_allclose(ours.thrust_coefficient, ref.thrust_coefficient, rtol=0.04)
    np.testing.assert_allclose(ours.descent_rate, ref.descent_rate, rtol=0.015)
    np.testing.assert_allclose(ours.equilibrium_station, ref.equilibrium_station, atol=0.1)
    x, dcq = ours.stations.x, ours.stations.dcq_dx
    x_e = ours.equilibrium_station[:, None]
    assert np.all(dcq[x < x_e] < 0.0) and np.all(dcq[x > x_e] > 0.0)
    np.testing.assert_allclose(ours.driving_fraction, x_e[:, 0], rtol=1e-12)  # x0 = 0, nothing stalled
    np.testing.assert_allclose(ours.driving_fraction + ours.driven_fraction + ours.stalled_fraction, 1.0,
                               rtol=1e-12)


# Source: §2.7, T = W fixes the tip speed, ΩR = √(W/(ρAC_T)); and power off means zero shaft torque, so
# feeding Ω and V_c back into bemt_descent must give T = W and C_Q = 0 (round trip through the public
# solver). Tolerances: 1e-12 relative (definition), 1e-9 (solver).

def test_autorotation_thrust_equals_weight_and_round_trips():
    rotor = make_rotor(-8.0, 0.15, drag=(0.0081, -0.0216, 0.4))
    collective = np.radians([2.0, 8.0])
    result = bemt_autorotation(rotor, RHO, WEIGHT, collective)
    np.testing.assert_allclose(RHO * rotor.disk_area * result.tip_speed**2 * result.thrust_coefficient, WEIGHT,
                               rtol=1e-12)
    for i in range(collective.size):
        back = bemt_descent(rotor, float(result.omega[i]), RHO, collective=collective[i],
                            climb_rate=float(result.climb_rate[i]), tolerance=1e-12)
        assert float(back.thrust[0]) == pytest.approx(WEIGHT, rel=1e-9)
        assert abs(float(back.torque_coefficient[0])) <= 1e-9
    assert result.hover_induced_velocity == pytest.approx(math.sqrt(WEIGHT / (2 * RHO * rotor.disk_area)), rel=1e-15)
    np.testing.assert_allclose(result.climb_ratio, result.climb_rate / result.hover_induced_velocity, rtol=1e-15)


# Source: §2.7: "if the stalled part exceeds 40 % of the span, autorotation cannot be sustained". At 2°
# collective the inboard stall region grows as the stall angle falls (α = θ − λ/x grows inboard):
# 12° stalls ≈ 10 % of the blade, 4° ≈ 55 %.

def test_sustainable_flag_flips_when_the_stall_angle_is_lowered():
    theta = math.radians(2.0)
    high = bemt_autorotation(make_rotor(root_cutout=0.1, drag=(0.0081, -0.0216, 0.4), stall_deg=12.0), RHO,
                             WEIGHT, theta)
    low = bemt_autorotation(make_rotor(root_cutout=0.1, drag=(0.0081, -0.0216, 0.4), stall_deg=4.0), RHO,
                            WEIGHT, theta)
    assert high.sustainable[0] and 0.0 < high.stalled_fraction[0] < 0.4
    assert not low.sustainable[0] and low.stalled_fraction[0] > 0.4
    assert any("cannot be sustained" in w for w in low.warnings)
    for r in (high, low):  # stalled inboard of x_s, attached outboard
        st_ = r.stations
        assert np.all(st_.stalled[st_.x < r.stall_station[0]]) and not st_.stalled[st_.x > r.stall_station[0]].any()


def test_no_stall_angle_reports_a_nan_free_stall_station():
    rotor = make_rotor(root_cutout=0.1)
    result = bemt_autorotation(rotor, RHO, WEIGHT, math.radians(4.0))
    assert not result.stall_checked and not result.stall_present[0]
    assert result.stall_station[0] == rotor.root_cutout and result.stalled_fraction[0] == 0.0
    assert any("no stall angle" in w for w in result.warnings)


# Source: §2.7: without profile drag (C_d = 0) the untwisted rotor at θ0 = 0 needs no torque in hover, so
# there is no power-off descent (λC_T = −C_Q0 = 0). The error names the collective.
def test_autorotation_without_profile_drag_has_no_solution():
    rotor = make_rotor(drag=(0.0, 0.0, 0.0))
    with pytest.raises(NoSolutionError, match="no power-off descent") as info:
        bemt_autorotation(rotor, RHO, WEIGHT, [0.0, 0.0])
    assert info.value.indices == [0, 1] and info.value.parameter == "collective"


def test_descent_trim_reaches_the_target_and_matches_the_collective_solve():
    from rotor_engine.axial.bemt_descent import bemt_descent_trim

    rotor = Rotor(RADIUS, BLADES, Linear(CHORD, CHORD), linear_twist(math.radians(-8.0)), airfoil=LinearAirfoil(5.73))
    solved = bemt_descent(rotor, OMEGA, 1.225, collective=np.radians([6.0, 9.0]), climb_rate=[-4.0, -14.0])
    trimmed = bemt_descent_trim(rotor, OMEGA, 1.225, thrust_coefficient=solved.thrust_coefficient,
                                climb_rate=[-4.0, -14.0])
    assert np.degrees(trimmed.collective) == pytest.approx([6.0, 9.0], abs=1e-9)
    assert trimmed.thrust_coefficient == pytest.approx(solved.thrust_coefficient, rel=1e-10)
    with pytest.raises(NoSolutionError, match="out of reach"):
        bemt_descent_trim(rotor, OMEGA, 1.225, thrust_coefficient=0.09, climb_rate=-4.0)
    flagged = bemt_descent_trim(rotor, OMEGA, 1.225, thrust_coefficient=[0.004, 0.09], climb_rate=-4.0,
                                on_invalid="flag")
    ((parameter, _, invalid, error),) = flagged.failures
    assert parameter == "thrust_coefficient" and invalid.tolist() == [False, True] and error is NoSolutionError


def test_uniform_descent_trim_is_windmill_brake_momentum_in_deep_descent():
    # x = V_c/v_h = -3: v/v_h = -x/2 - sqrt(x²/4 - 1) (Eq. 2.5.52); collective back through descent_bet
    rotor = Rotor(RADIUS, BLADES, Linear(CHORD, CHORD), airfoil=LinearAirfoil(5.73))
    ct = 0.004
    v_h = OMEGA * RADIUS * math.sqrt(ct / 2)
    trimmed = descent.descent_bet_trim(rotor, OMEGA, 1.225, thrust_coefficient=ct, climb_rate=-3.0 * v_h)
    assert float(trimmed.induced_velocity) == pytest.approx(v_h * (1.5 - math.sqrt(1.25)), rel=1e-12)
    back = descent.descent_bet(rotor, OMEGA, 1.225, collective=trimmed.collective, climb_rate=-3.0 * v_h)
    assert float(back.thrust_coefficient) == pytest.approx(ct, rel=1e-10)
