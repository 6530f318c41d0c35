"""Blade element momentum theory (rotor_engine.bemt) against sources outside the code under test.

Each group names its source and tolerance. Closed forms are written out here from the notes (P. P.
Friedmann, AE 545, restated in docs/physics/axial-flight.md); independent numerics use scipy's brentq
or the engine's separately derived uniform-inflow BET.
"""

import copy
import dataclasses
import pickle
from dataclasses import dataclass
from typing import get_args

import numpy as np
import pytest
from hypothesis import given, reject, settings
from hypothesis import strategies as st
from scipy.optimize import brentq

from rotor_engine.airfoils.models import LinearAirfoil
from rotor_engine.axial.bemt import STATION_SPACINGS, TIP_LOSS_MODELS, BemtResult, FailureMode, bemt, bemt_trim
from rotor_engine.axial.blade_element import uniform_inflow_bet
from rotor_engine.errors import ConvergenceError, NoSolutionError, OutsideValidityError, RotorEngineError
from rotor_engine.rotor import Linear, Rotor, linear_twist, tapered_chord
from tests import strategies as s

SIGMA, A, BLADES, RADIUS, RHO = 0.1, 5.73, 4, 8.0, 1.225
TIP_SPEED = 200.0
OMEGA = TIP_SPEED / RADIUS
CHORD = SIGMA * np.pi * RADIUS / BLADES
CONSTANT_DRAG = (0.01, 0.0, 0.0)


@dataclass(frozen=True)
class IdealTwist:
    """twist(x) = θ_t/x, so that rotor.pitch(θ_t/0.75, x) = θ_t/x (Eq. 2.5.40's blade)."""

    theta_tip: float

    def __call__(self, x):
        return self.theta_tip / np.asarray(x, dtype=float)


def make_rotor(twist=None, root_cutout=0.0, airfoil=None, blades=BLADES, sigma=SIGMA):
    chord = sigma * np.pi * RADIUS / blades
    return Rotor(RADIUS, blades, tapered_chord(chord), twist if twist is not None else linear_twist(0.0),
                 root_cutout, airfoil if airfoil is not None else LinearAirfoil(A, CONSTANT_DRAG))


def ideal_rotor(theta_tip, **kwargs):
    return make_rotor(IdealTwist(theta_tip), **kwargs)


# --- Notes' closed forms, Eq. (2.5.40) ideal twist and Eq. (2.5.42) station 3/4 -------------------------
# Source: axial-flight.md §2.5 special cases. With θ = θ_t/x, constant chord and F = 1 the balance
# 4λ(λ − λ_c) = (σa/2)(θ_t − λ) has the same root at every station: λ uniform. Tolerance 1e-6 absolute
# on λ (the closed forms are exact; the solver is at 1e-10).

@pytest.mark.parametrize("theta_tip_deg", [2.0, 5.0, 8.0, 12.0])
def test_ideal_twist_uniform_inflow_eq_2_5_40(theta_tip_deg):
    theta_t = np.radians(theta_tip_deg)
    r = bemt(ideal_rotor(theta_t), OMEGA, RHO, collective=theta_t / 0.75, tip_loss="none")
    sa = SIGMA * A
    expected = (sa / 16) * (np.sqrt(1 + 32 * theta_t / sa) - 1)  # Eq. (2.5.40)
    np.testing.assert_allclose(r.stations.inflow_ratio, expected, rtol=0, atol=1e-6)
    np.testing.assert_allclose(r.stations.pitch * r.stations.x, theta_t, rtol=1e-12)  # θ = θ_t/x indeed
    assert r.inflow_ratio[0] == pytest.approx(expected, abs=1e-6)  # disk mean of a uniform λ


@pytest.mark.parametrize("climb_rate", [2.0, 8.0, 20.0])
def test_ideal_twist_uniform_inflow_in_climb_eq_2_5_38(climb_rate):
    theta_t = np.radians(8.0)
    r = bemt(ideal_rotor(theta_t), OMEGA, RHO, collective=theta_t / 0.75, climb_rate=climb_rate, tip_loss="none")
    sa, lc = SIGMA * A, climb_rate / TIP_SPEED
    half = sa / 16 - lc / 2
    expected = np.sqrt(half**2 + sa * theta_t / 8) - half  # Eq. (2.5.38) with θx = θ_t
    np.testing.assert_allclose(r.stations.inflow_ratio, expected, rtol=0, atol=1e-6)
    assert r.thrust_coefficient[0] == pytest.approx(2 * expected * (expected - lc), rel=1e-9)  # ∫4λλ_i x dx


@pytest.mark.parametrize("theta_deg", [4.0, 8.0, 12.0])
def test_constant_pitch_station_three_quarters_eq_2_5_42(theta_deg):
    # ten uniform cells put a midpoint at x = 0.75 exactly
    theta = np.radians(theta_deg)
    r = bemt(make_rotor(), OMEGA, RHO, collective=theta, tip_loss="none", stations=10)
    assert r.stations.x[0, 7] == pytest.approx(0.75, abs=1e-15)
    sa = SIGMA * A
    expected = (sa / 16) * (np.sqrt(1 + 24 * theta / sa) - 1)  # Eq. (2.5.42)
    assert r.stations.inflow_ratio[0, 7] == pytest.approx(expected, abs=1e-9)


# --- Momentum check, §2.5: with F = 1, ∫4λ(λ − λ_c)x dx = C_T; C_P = ∫λ dC_T + ∫(σ/2)C_d x³ dx -------
# Source: axial-flight.md §2.5 "Momentum check" and the power split of §2.2. The station balance holds
# to the solver tolerance, so both integrals agree to 1e-10 relative on the same quadrature.

@pytest.mark.parametrize("climb_rate", [0.0, 5.0, 15.0])
@pytest.mark.parametrize("twist_deg", [0.0, -8.0, -16.0])
def test_momentum_check_f_equals_one(climb_rate, twist_deg):
    rotor = make_rotor(linear_twist(np.radians(twist_deg)), root_cutout=0.15,
                       airfoil=LinearAirfoil(A))  # the notes' drag polynomial, Eq. (2.2.27)
    r = bemt(rotor, OMEGA, RHO, collective=np.radians(10.0), climb_rate=climb_rate, tip_loss="none")
    st_ = r.stations
    lam, x, w, lc = st_.inflow_ratio[0], st_.x[0], st_.weight[0], climb_rate / TIP_SPEED
    assert np.sum(4 * lam * (lam - lc) * x * w) == pytest.approx(r.thrust_coefficient[0], rel=1e-10)
    induced_and_climb = np.sum(lam * st_.dct_dx[0] * w)
    profile = np.sum(0.5 * st_.local_solidity[0] * st_.drag_coefficient[0] * x**3 * w)
    assert r.power_coefficient[0] == pytest.approx(induced_and_climb + profile, rel=1e-12)
    assert r.profile_power_coefficient[0] == pytest.approx(profile, rel=1e-12)
    assert r.climb_power_coefficient[0] == pytest.approx(lc * r.thrust_coefficient[0], rel=1e-12)
    assert r.induced_power_coefficient[0] + r.climb_power_coefficient[0] == pytest.approx(induced_and_climb,
                                                                                            rel=1e-12)
    assert r.thrust[0] == pytest.approx(r.thrust_coefficient[0] * RHO * np.pi * RADIUS**2 * TIP_SPEED**2)
    assert r.power[0] == pytest.approx(r.power_coefficient[0] * RHO * np.pi * RADIUS**2 * TIP_SPEED**3)
    assert r.torque[0] == pytest.approx(r.power[0] / OMEGA)  # P = QΩ, Eq. (2.2.19)


# --- Uniform-inflow BET as a limit, Eqs. (2.1.14), (2.2.17)–(2.2.26) ------------------------------------
# Source: rotor_engine.blade_element.uniform_inflow_bet, an independent implementation (Gauss–Legendre
# quadrature, momentum over the whole disk). The limit where both models coincide: ideal twist (BEMT's λ
# is then uniform, which is BET's assumption), F = 1 and B = 1, no root cut-out (BET closes with momentum
# over the full disk), constant C_d (BET takes C_d at the mean α, BEMT at each station's α).
# Tolerance: C_T and λ 1e-10 relative (dC_T/dx = 4λ²x is linear, exact for the midpoint rule);
# C_P 1e-4 relative (the midpoint rule on the profile term σC_d x³/2 is O(h²)).

@pytest.mark.parametrize("climb_rate", [0.0, 6.0])
@pytest.mark.parametrize("theta_tip_deg", [4.0, 9.0])
def test_uniform_inflow_bet_is_the_ideal_twist_limit(theta_tip_deg, climb_rate):
    theta_t = np.radians(theta_tip_deg)
    rotor = ideal_rotor(theta_t)
    r = bemt(rotor, OMEGA, RHO, collective=theta_t / 0.75, climb_rate=climb_rate, tip_loss="none")
    ref = uniform_inflow_bet(rotor, OMEGA, RHO, collective=theta_t / 0.75, climb_rate=climb_rate)
    assert r.thrust_coefficient[0] == pytest.approx(ref.thrust_coefficient, rel=1e-10)
    assert r.inflow_ratio[0] == pytest.approx(ref.inflow_ratio, rel=1e-10)
    assert r.power_coefficient[0] == pytest.approx(ref.power_coefficient, rel=1e-4)
    assert r.figure_of_merit[0] == pytest.approx(ref.figure_of_merit, rel=1e-4)
    assert r.induced_power_factor[0] == pytest.approx(1.0, abs=1e-10)  # uniform inflow is ideal


# --- Issue example (regression anchor quoted in the issue text) -----------------------------------------
# Source: the issue's numbers for no tip loss, σ = 0.1, a = 5.73, θ₀ = 12° at the root with −8° linear
# twist (θ_0.75 = 6°), b = 4, C_d0 = 0.01, hover, x0 = 0: C_T ≈ 0.003814, C_Pi ≈ 1.705e-4, FM ≈ 0.564.
# Tolerance 0.3 %. Measured here with 50 uniform stations: 0.0038142, 1.7051e-4, 0.5637 (converged to
# 0.0038142 / 0.56367 with 5,000 stations), so the anchor holds for the default discretisation.

def test_issue_example_twisted_rotor_no_tip_loss():
    rotor = make_rotor(linear_twist(np.radians(-8.0)), root_cutout=0.0)
    assert float(rotor.pitch(np.radians(6.0), 0.0)) == pytest.approx(np.radians(12.0))  # θ₀ at the root
    r = bemt(rotor, OMEGA, RHO, collective=np.radians(6.0), tip_loss="none")
    assert r.thrust_coefficient[0] == pytest.approx(0.003814, rel=3e-3)
    assert r.induced_power_coefficient[0] == pytest.approx(1.705e-4, rel=3e-3)
    assert r.figure_of_merit[0] == pytest.approx(0.564, rel=3e-3)
    # hover FM is C_T^1.5/√2 over C_P, Eq. (2.2.26)
    ct, cp = r.thrust_coefficient[0], r.power_coefficient[0]
    assert r.figure_of_merit[0] == pytest.approx(ct**1.5 / np.sqrt(2) / cp, rel=1e-12)


# --- Prandtl tip loss, §2.4 ---------------------------------------------------------------------------
# Source: §2.4: F ≤ 1 reduces the momentum-side mass flow near the tip, so at fixed collective thrust
# falls and the induced power exceeds the ideal C_T^1.5/√2 (κ > 1, the notes' typical 1.15 includes it).

@pytest.mark.parametrize("blades", [2, 4, 8])
def test_prandtl_loss_lowers_thrust_and_raises_kappa(blades):
    rotor = make_rotor(linear_twist(np.radians(-8.0)), blades=blades)
    collectives = np.radians([4.0, 8.0, 12.0])
    none = bemt(rotor, OMEGA, RHO, collective=collectives, tip_loss="none")
    tip = bemt(rotor, OMEGA, RHO, collective=collectives, tip_loss="prandtl")
    assert np.all(tip.thrust_coefficient < none.thrust_coefficient)
    assert np.all(tip.induced_power_factor > 1.0)
    assert np.all(tip.induced_power_factor > none.induced_power_factor)
    assert np.all((tip.stations.tip_loss_factor > 0) & (tip.stations.tip_loss_factor <= 1))
    assert np.all(np.diff(tip.stations.tip_loss_factor[:, -10:], axis=1) < 0)  # rolls off toward the tip
    lam, x = tip.stations.inflow_ratio, tip.stations.x
    expected = (2 / np.pi) * np.arccos(np.exp(-(blades / 2) * (1 - x) / lam))  # §2.4, f = (b/2)(1 − x)/(xφ)
    np.testing.assert_allclose(tip.stations.tip_loss_factor, expected, rtol=1e-12)


def test_root_loss_lowers_thrust_further():
    rotor = make_rotor(linear_twist(np.radians(-8.0)), root_cutout=0.2)
    tip = bemt(rotor, OMEGA, RHO, collective=np.radians(8.0))
    both = bemt(rotor, OMEGA, RHO, collective=np.radians(8.0), root_loss=True)
    assert both.thrust_coefficient[0] < tip.thrust_coefficient[0]
    # F is the product of Prandtl's tip and root factors, §2.4, written out
    st_ = both.stations
    lam, x = st_.inflow_ratio[0], st_.x[0]
    tip_f = (2 / np.pi) * np.arccos(np.exp(-(BLADES / 2) * (1 - x) / lam))
    root_f = (2 / np.pi) * np.arccos(np.exp(-(BLADES / 2) * (x - 0.2) / lam))
    np.testing.assert_allclose(st_.tip_loss_factor[0], tip_f * root_f, rtol=1e-12)
    assert st_.tip_loss_factor[0, 0] < 0.7  # the first station sits next to the cut-out
    assert both.tip_loss == "prandtl + root"


# --- Published hover data: Caradonna & Tung (1981), NASA TM 81232 ----------------------------------------
# Rotor: two blades, R = 1.143 m, constant chord 0.1905 m (aspect ratio 6), NACA 0012, untwisted; the blade
# starts at r = 0.1905 m (x0 = 1/6), as in the Rotare validation case (gitlab.uliege.be/rotare,
# config "caradonna1981"). Condition: θ = 8°, 1250 rpm, tip Mach 0.439, hover; measured C_T ≈ 0.00459 (the
# value quoted throughout the CFD literature; the TM itself was not available to re-check it here).
# Model: LinearAirfoil with the notes' a = 5.73 (no compressibility correction), C_d = 0.01, Prandtl tip
# loss, 100 cosine stations.
# Agreement: BEMT gives C_T = 0.00561, 22 % above the measurement; a ±10 % band would fail. Simple BEMT is
# known to over-predict this low-aspect-ratio two-bladed rotor (no wake contraction/vortex proximity, a
# 2-D lift slope); 2π or Prandtl–Glauert slopes make it worse (+28 %, +32 %). Tolerance therefore ±25 %,
# and the known bias (over-prediction) is asserted so a change of sign is noticed.

def test_caradonna_tung_1981_hover_thrust():
    radius, chord = 1.143, 0.1905
    rotor = Rotor(radius, 2, Linear(chord, chord), Linear(0.0, 0.0), chord / radius, LinearAirfoil(5.73, CONSTANT_DRAG))
    omega = 1250 * 2 * np.pi / 60
    r = bemt(rotor, omega, RHO, collective=np.radians(8.0), stations=100, spacing="cosine")
    assert rotor.solidity == pytest.approx(0.1061, abs=1e-4)
    assert omega * radius / 340.3 == pytest.approx(0.439, abs=0.002)  # the quoted tip Mach number
    measured = 0.00459
    assert r.thrust_coefficient[0] == pytest.approx(measured, rel=0.25)
    assert r.thrust_coefficient[0] > measured  # documented over-prediction (+22 %)


# --- Trim, inverse round trip (property of the pair bemt/bemt_trim) ---------------------------------------
# Source: bemt's own C_T at a known collective; the trim must return that collective to 1e-8 rad.

@pytest.mark.parametrize("tip_loss", ["prandtl", "none"])
@pytest.mark.parametrize("climb_rate", [0.0, 8.0])
def test_trim_round_trip(tip_loss, climb_rate):
    rotor = make_rotor(linear_twist(np.radians(-10.0)), root_cutout=0.1)
    collectives = np.radians([5.0, 7.0, 10.0, 14.0, 20.0])
    forward = bemt(rotor, OMEGA, RHO, collective=collectives, climb_rate=climb_rate, tip_loss=tip_loss)
    back = bemt_trim(rotor, OMEGA, RHO, thrust_coefficient=forward.thrust_coefficient, climb_rate=climb_rate,
                     tip_loss=tip_loss)
    np.testing.assert_allclose(back.collective, collectives, rtol=0, atol=1e-8)
    np.testing.assert_allclose(back.thrust_coefficient, forward.thrust_coefficient, rtol=1e-9)


def test_trim_out_of_reach_names_the_point():
    rotor = make_rotor()
    with pytest.raises(NoSolutionError, match="out of reach") as info:
        bemt_trim(rotor, OMEGA, RHO, thrust_coefficient=[0.005, 0.08])  # C_T/σ = 0.8: beyond 30° collective
    assert info.value.parameter == "thrust_coefficient"
    assert info.value.indices == [1]


def test_trim_rejects_non_positive_thrust():
    with pytest.raises(NoSolutionError, match="positive") as info:
        bemt_trim(make_rotor(), OMEGA, RHO, thrust_coefficient=[0.004, 0.0])
    assert info.value.parameter == "thrust_coefficient"
    assert info.value.indices == [1]


# --- Sweep ≡ pointwise (property) --------------------------------------------------------------------
# Source: scalar calls of the same function; a vectorised sweep must not couple points. Tolerance 1e-12.

@pytest.mark.parametrize("airfoil", [LinearAirfoil(A), None], ids=["closed_form", "root_finder"])
def test_sweep_equals_points_one_by_one(airfoil):
    airfoil = airfoil if airfoil is not None else SaturatingAirfoil()
    rotor = make_rotor(linear_twist(np.radians(-8.0)), root_cutout=0.1, airfoil=airfoil)
    collectives = np.radians([2.0, 5.0, 9.0, 13.0, 18.0])
    climbs = np.array([0.0, 3.0, 0.0, 10.0, 1.0])
    sweep = bemt(rotor, OMEGA, RHO, collective=collectives, climb_rate=climbs)
    for i, (theta, vc) in enumerate(zip(collectives, climbs, strict=False)):
        one = bemt(rotor, OMEGA, RHO, collective=theta, climb_rate=vc)
        for name in ("thrust_coefficient", "power_coefficient", "figure_of_merit", "inflow_ratio"):
            assert getattr(sweep, name)[i] == pytest.approx(getattr(one, name)[0], rel=1e-12)
        np.testing.assert_allclose(sweep.stations.inflow_ratio[i], one.stations.inflow_ratio[0], rtol=1e-12)


# Source: the general (batched) solver on the same points; a single point of a plain linear airfoil with Prandtl
# tip loss takes its own path (fewer array operations, a start corrected for F). Tolerance 1e-12 relative on every
# total and station array that is not near zero (α, C_l and dC_T cancel where θ ≈ φ: 1e-12 of the largest there).

@pytest.mark.parametrize("climb_rate", [0.0, 3.0, 10.0])
@pytest.mark.parametrize("spacing", ["uniform", "cosine"])
def test_a_single_point_answers_as_the_same_point_of_a_sweep(climb_rate, spacing):
    rotor = make_rotor(linear_twist(np.radians(-8.0)), root_cutout=0.1)
    collectives = np.radians([1.0, 2.3, 5.0, 7.77, 9.0, 13.0, 18.0][2 if climb_rate else 0:])  # C_T > 0
    sweep = bemt(rotor, OMEGA, RHO, collective=collectives, climb_rate=climb_rate, spacing=spacing)
    for i, theta in enumerate(collectives.tolist()):
        one = bemt(rotor, OMEGA, RHO, collective=theta, climb_rate=climb_rate, spacing=spacing)
        assert one.converged.tolist() == [True]
        assert one.stations.stalled[0].tolist() == sweep.stations.stalled[i].tolist()
        upflow = sweep.stations.inflow_ratio[i] < 0.0
        assert len(one.warnings) == bool(sweep.stations.stalled[i].any()) + bool(upflow.any())
        for name in ("collective", "thrust_coefficient", "torque_coefficient", "induced_power_coefficient",
                     "climb_power_coefficient", "profile_power_coefficient", "figure_of_merit", "induced_power_factor",
                     "inflow_ratio", "ct_over_sigma", "thrust", "power", "induced_power", "profile_power"):
            assert getattr(one, name).shape == (1,)
            assert getattr(one, name)[0] == pytest.approx(getattr(sweep, name)[i], rel=1e-12, abs=0.0), name
        for name in ("inflow_ratio", "inflow_angle", "tip_loss_factor", "drag_coefficient", "dcq_dx", "pitch",
                     "angle_of_attack", "lift_coefficient", "dct_dx"):
            got, want = getattr(one.stations, name)[0], getattr(sweep.stations, name)[i]
            np.testing.assert_allclose(got, want, rtol=0.0, atol=1e-12 * np.max(np.abs(want)), err_msg=name)
        assert one.residual[0] < 1e-15 and one.iterations <= 5


def test_a_single_points_stations_come_on_first_use_and_travel_whole():
    # the fast path computes the stations and the residual when first read; a pickled, copied or replaced result
    # is a plain BemtResult carrying them all
    rotor = make_rotor(linear_twist(np.radians(-8.0)))
    one = bemt(rotor, OMEGA, RHO, collective=np.radians(8.0), climb_rate=2.0)
    again = pickle.loads(pickle.dumps(bemt(rotor, OMEGA, RHO, collective=np.radians(8.0), climb_rate=2.0)))
    copied = copy.copy(bemt(rotor, OMEGA, RHO, collective=np.radians(8.0), climb_rate=2.0))
    replaced = dataclasses.replace(bemt(rotor, OMEGA, RHO, collective=np.radians(8.0), climb_rate=2.0), warnings=())
    assert type(again) is BemtResult and type(copied) is BemtResult
    for other in (again, copied, replaced):
        assert other.residual.tolist() == one.residual.tolist()
        for field in dataclasses.fields(one.stations):
            np.testing.assert_array_equal(getattr(other.stations, field.name), getattr(one.stations, field.name))
    assert one.stations is one.stations  # computed once
    with pytest.raises(AttributeError):
        one.no_such_field  # noqa: B018


# --- Climb, §2.3 ----------------------------------------------------------------------------------------
# Source: §2.3/2.5: at fixed pitch a climb rate lowers every station's angle of attack (α = θ − λ/x with λ
# rising with λ_c), so C_T falls monotonically; the momentum check above covers F = 1 in climb.

def test_thrust_falls_with_climb_rate_at_fixed_collective():
    rotor = make_rotor(linear_twist(np.radians(-8.0)))
    r = bemt(rotor, OMEGA, RHO, collective=np.radians(10.0), climb_rate=np.linspace(0.0, 20.0, 9))
    assert np.all(np.diff(r.thrust_coefficient) < 0)
    assert np.all(np.diff(r.inflow_ratio) > 0)  # λ = λ_c + λ_i grows
    lam_c = r.climb_inflow_ratio
    lam_mom = lam_c / 2 + np.sqrt(lam_c**2 / 4 + r.thrust_coefficient / 2)  # Eq. (2.3.33)
    np.testing.assert_allclose(r.ideal_power_coefficient, r.thrust_coefficient * lam_mom, rtol=1e-12)
    assert np.all(r.figure_of_merit < 1)


# --- Stations and stall ---------------------------------------------------------------------------------
# Source: quadrature convergence (a 4,000-station uniform solution as reference): cosine and uniform cells
# agree to 0.5 % at 100 stations and each is within 0.3 % of the reference. Stall: the ideal-twist closed
# form (Eq. 2.5.40) gives α(x) = (θ_t − λ)/x, so the stalled stations are known without the solver.

@pytest.mark.parametrize("tip_loss", ["prandtl", "none"])
def test_cosine_and_uniform_spacing_agree(tip_loss):
    rotor = make_rotor(linear_twist(np.radians(-8.0)), root_cutout=0.15, blades=3)
    kwargs = dict(collective=np.radians([4.0, 8.0, 14.0]), tip_loss=tip_loss)
    uniform = bemt(rotor, OMEGA, RHO, stations=100, spacing="uniform", **kwargs).thrust_coefficient
    cosine = bemt(rotor, OMEGA, RHO, stations=100, spacing="cosine", **kwargs).thrust_coefficient
    reference = bemt(rotor, OMEGA, RHO, stations=4000, **kwargs).thrust_coefficient
    np.testing.assert_allclose(cosine, uniform, rtol=5e-3)
    np.testing.assert_allclose(uniform, reference, rtol=3e-3)
    np.testing.assert_allclose(cosine, reference, rtol=3e-3)


def test_stall_flag_matches_the_ideal_twist_closed_form():
    theta_t, stall = np.radians(6.0), np.radians(12.0)
    rotor = ideal_rotor(theta_t, airfoil=LinearAirfoil(A, CONSTANT_DRAG, stall_angle=stall))
    r = bemt(rotor, OMEGA, RHO, collective=theta_t / 0.75, tip_loss="none")
    sa = SIGMA * A
    lam = (sa / 16) * (np.sqrt(1 + 32 * theta_t / sa) - 1)  # Eq. (2.5.40)
    expected = (theta_t - lam) / r.stations.x[0] > stall
    assert 0 < expected.sum() < expected.size  # the inboard part only
    np.testing.assert_array_equal(r.stations.stalled[0], expected)
    assert any("stall" in w for w in r.warnings)


def test_no_stall_angle_means_no_stall_flags():
    r = bemt(make_rotor(), OMEGA, RHO, collective=np.radians(25.0))
    assert not r.stations.stalled.any()


# --- General airfoils: the bracketed root finder --------------------------------------------------------
# Source: (1) a wrapper around LinearAirfoil that is not one, so the solver takes the root-finder path:
# same λ as the closed form to 1e-9; (2) a saturating C_l = C_l,max tanh(aα/C_l,max): λ station by station
# from scipy.optimize.brentq on the balance written out here, to 1e-9.

@dataclass(frozen=True)
class WrappedLinear:
    """Delegates to a LinearAirfoil but is not one: forces the general solver on the same lift curve."""

    inner: LinearAirfoil = LinearAirfoil(A, CONSTANT_DRAG)

    @property
    def lift_curve_slope(self):
        return self.inner.lift_curve_slope

    @property
    def stall_angle(self):
        return self.inner.stall_angle

    def lift_coefficient(self, alpha, mach=None):
        return self.inner.lift_coefficient(alpha, mach)

    def drag_coefficient(self, alpha, mach=None):
        return self.inner.drag_coefficient(alpha, mach)


@dataclass(frozen=True)
class SaturatingAirfoil:
    """C_l = C_l,max tanh(aα/C_l,max): linear at small α, saturating at C_l,max (test-only)."""

    lift_curve_slope: float = A
    cl_max: float = 1.0
    stall_angle: float | None = None

    def lift_coefficient(self, alpha, mach=None):
        return self.cl_max * np.tanh(self.lift_curve_slope * np.asarray(alpha, dtype=float) / self.cl_max)

    def drag_coefficient(self, alpha, mach=None):
        return np.full_like(np.asarray(alpha, dtype=float), 0.01)


@pytest.mark.parametrize("root_loss", [False, True])
@pytest.mark.parametrize("climb_rate", [0.0, 10.0])
def test_general_solver_reproduces_the_closed_form(climb_rate, root_loss):
    twist = linear_twist(np.radians(-12.0))
    collectives = np.radians([1.0, 4.0, 8.0, 15.0]) + 2 * climb_rate / TIP_SPEED  # C_T > 0 in climb too
    kwargs = dict(collective=collectives, climb_rate=climb_rate, root_loss=root_loss)
    closed = bemt(make_rotor(twist, root_cutout=0.1), OMEGA, RHO, **kwargs)
    general = bemt(make_rotor(twist, root_cutout=0.1, airfoil=WrappedLinear()), OMEGA, RHO, **kwargs)
    assert (closed.solver, general.solver) == ("closed_form", "root_finder")
    np.testing.assert_allclose(general.stations.inflow_ratio, closed.stations.inflow_ratio, rtol=0, atol=1e-9)
    np.testing.assert_allclose(general.thrust_coefficient, closed.thrust_coefficient, rtol=1e-8)


def test_saturating_lift_converges_to_the_brentq_solution():
    airfoil = SaturatingAirfoil()
    rotor = make_rotor(linear_twist(np.radians(-8.0)), airfoil=airfoil)
    theta75 = np.radians(18.0)
    r = bemt(rotor, OMEGA, RHO, collective=theta75)
    assert r.converged.all() and r.residual[0] < 1e-12
    x = r.stations.x[0]
    theta = theta75 + np.radians(-8.0) * (x - 0.75)
    half_b = BLADES / 2

    def balance(lam, xi, th):  # Eq. (2.5.37) with Prandtl's F, §2.4
        f = half_b * (1 - xi) / lam
        F = (2 / np.pi) * np.arccos(np.exp(-f))
        return 0.5 * SIGMA * airfoil.lift_coefficient(th - lam / xi) * xi**2 - 4 * F * lam * lam * xi

    expected = np.array([brentq(balance, 1e-12, th * xi, args=(xi, th), xtol=1e-14)
                         for xi, th in zip(x, theta, strict=True)])
    np.testing.assert_allclose(r.stations.inflow_ratio[0], expected, rtol=0, atol=1e-9)
    linear = bemt(make_rotor(linear_twist(np.radians(-8.0))), OMEGA, RHO, collective=theta75)
    assert r.thrust_coefficient[0] < linear.thrust_coefficient[0]  # saturation costs lift
    assert (r.stations.lift_coefficient < 1.0).all()


# --- Validity and failure: errors raised, never a NaN ----------------------------------------------------

def test_negative_collective_in_hover_is_outside_validity():
    with pytest.raises(OutsideValidityError, match="C_T <= 0") as info:
        bemt(make_rotor(), OMEGA, RHO, collective=np.radians([6.0, -4.0, 3.0]))
    assert info.value.parameter == "collective"
    assert info.value.indices == [1]


def test_descent_is_refused():
    with pytest.raises(OutsideValidityError, match="climb_rate") as info:
        bemt(make_rotor(), OMEGA, RHO, collective=0.1, climb_rate=-1.0)
    assert info.value.parameter == "climb_rate"


def test_non_convergence_raises_or_flags():
    rotor = make_rotor(linear_twist(np.radians(-8.0)))
    collective = np.radians(8.3)  # between the kept start corrections of a single point (every 0.5°)
    with pytest.raises(ConvergenceError, match="after 1 iterations") as info:
        bemt(rotor, OMEGA, RHO, collective=collective, max_iterations=1)
    assert info.value.iterations == 1 and info.value.residual > 0
    flagged = bemt(rotor, OMEGA, RHO, collective=collective, max_iterations=1, on_failure="flag")
    assert not flagged.converged[0]
    assert np.isfinite(flagged.thrust_coefficient[0])
    assert any("not converged" in w for w in flagged.warnings)


@pytest.mark.parametrize("option, value", [("spacing", "log"), ("tip_loss", "betz"), ("stations", 2)])
def test_unknown_options_are_refused(option, value):
    with pytest.raises(RotorEngineError) as info:
        bemt(make_rotor(), OMEGA, RHO, collective=0.1, **{option: value})
    assert info.value.parameter == option


def test_registries_list_the_documented_models():
    assert set(TIP_LOSS_MODELS) == {"prandtl", "none"}
    assert set(STATION_SPACINGS) == {"uniform", "cosine"}
    assert get_args(FailureMode) == ("raise", "flag")
    with pytest.raises(RotorEngineError) as info:
        bemt(make_rotor(), OMEGA, RHO, collective=0.1, on_failure="warn")
    assert info.value.parameter == "on_failure"


def test_a_single_point_shares_the_rotors_read_only_station_arrays():
    rotor = make_rotor()
    first, second = (bemt(rotor, OMEGA, RHO, collective=c) for c in (0.1, 0.15))
    assert np.shares_memory(first.stations.x, second.stations.x) and not first.stations.x.flags.writeable
    assert not first.stations.weight.flags.writeable
    sweep = bemt(rotor, OMEGA, RHO, collective=[0.1, 0.15])
    np.testing.assert_array_equal(sweep.stations.x[1], first.stations.x[0])


def test_zero_pitch_station_and_negative_tip_pitch_stay_finite():
    # twist −8° and θ_0.75 = 1.6° put θ = 0 at x = 0.95 (a station of 10 uniform cells) and θ < 0 outboard:
    # φ → 0 there, and the outboard station has an upflow (λ < 0), flagged as outside momentum theory
    rotor = make_rotor(linear_twist(np.radians(-8.0)))
    r = bemt(rotor, OMEGA, RHO, collective=np.radians(1.6), stations=10, root_loss=True)
    assert np.all(np.isfinite(r.stations.inflow_ratio)) and np.all(np.isfinite(r.stations.tip_loss_factor))
    assert abs(r.stations.inflow_ratio[0, -1]) < 1e-12
    r = bemt(rotor, OMEGA, RHO, collective=np.radians(1.0), stations=10)
    assert r.stations.inflow_ratio[0, -1] < 0
    assert any("upflow" in w for w in r.warnings)


def test_many_stations_near_the_tip_stay_finite():
    r = bemt(make_rotor(blades=2), OMEGA, RHO, collective=np.radians(10.0), stations=4000, spacing="cosine")
    assert 1 - r.stations.x[0, -1] < 1e-7
    assert 0 < r.stations.tip_loss_factor[0, -1] < 0.01
    assert np.all(np.isfinite(r.stations.dct_dx))


# --- Property: finite answers across the input space (hypothesis) ---------------------------------------
# Collective 0.5°–20°, tip speed 100–250 m/s, b = 2..8 (tests/strategies.py rotors: solidity, twist
# −16°..0, root cut-out, airfoil), both loss models and spacings, hover. In hover κ ≥ 1: with weights
# F ≤ 1, Hölder's inequality bounds ∫4F|λ|³x dx below by the uniform-inflow value.

@settings(deadline=None)
@given(s.rotors(), st.floats(0.5, 20.0), st.floats(100.0, 250.0), st.sampled_from(["prandtl", "none"]),
       st.booleans(), st.sampled_from(["uniform", "cosine"]))
def test_no_nan_anywhere(rotor, collective_deg, tip_speed, tip_loss, root_loss, spacing):
    try:
        r = bemt(rotor, tip_speed / rotor.radius, RHO, collective=np.radians(collective_deg), tip_loss=tip_loss,
                 root_loss=root_loss, spacing=spacing)
    except OutsideValidityError:
        reject()
    for value in (r.thrust_coefficient, r.power_coefficient, r.figure_of_merit, r.induced_power_factor,
                  r.stations.inflow_ratio, r.stations.tip_loss_factor, r.stations.dcq_dx, r.thrust, r.power):
        assert np.all(np.isfinite(value))
    assert r.converged.all()
    assert r.induced_power_factor[0] >= 1.0 - 1e-9


# --- Mach number for tabulated airfoils -------------------------------------------------------------------
# Source: the definition M = ΩR√(x² + λ²)/a; a Prandtl–Glauert lift curve a/√(1 − M²) (test-only) must see
# it, and tend to the incompressible answer as a → ∞. Tolerance 1e-12 / 1e-9.

@dataclass(frozen=True)
class PrandtlGlauertAirfoil:
    lift_curve_slope: float = A
    stall_angle: float | None = None

    def lift_coefficient(self, alpha, mach=None):
        factor = 1.0 if mach is None else 1.0 / np.sqrt(1.0 - np.asarray(mach) ** 2)
        return self.lift_curve_slope * np.asarray(alpha, dtype=float) * factor

    def drag_coefficient(self, alpha, mach=None):
        return np.full_like(np.asarray(alpha, dtype=float), 0.01)


def test_section_mach_number_reaches_the_airfoil():
    rotor = make_rotor(linear_twist(np.radians(-8.0)), airfoil=PrandtlGlauertAirfoil())
    r = bemt(rotor, OMEGA, RHO, collective=np.radians(8.0), speed_of_sound=340.3)
    x, lam = r.stations.x, r.stations.inflow_ratio
    np.testing.assert_allclose(r.stations.mach_number, TIP_SPEED * np.sqrt(x**2 + lam**2) / 340.3, rtol=1e-12)
    incompressible = bemt(make_rotor(linear_twist(np.radians(-8.0))), OMEGA, RHO, collective=np.radians(8.0))
    assert r.thrust_coefficient[0] > incompressible.thrust_coefficient[0]
    far = bemt(rotor, OMEGA, RHO, collective=np.radians(8.0), speed_of_sound=1e9)
    assert far.thrust_coefficient[0] == pytest.approx(incompressible.thrust_coefficient[0], rel=1e-9)
    assert incompressible.stations.mach_number is None


# The closed-form path applies to the plain linear section only: with a zero-lift angle BEMT must equal the
# symmetric section at θ − α0 (exact for C_l = a(α − α0)).
def test_zero_lift_angle_is_not_sent_down_the_closed_form_path():
    from rotor_engine.airfoils.models import LinearAirfoil as Linear_
    from rotor_engine.rotor import Rotor as Rotor_
    from rotor_engine.rotor import linear_twist as twist_
    from rotor_engine.rotor import tapered_chord as chord_

    alpha0 = np.radians(-2.0)
    cambered = Rotor_(8.0, 4, chord_(0.6283), twist_(np.radians(-8.0)), 0.0, Linear_(5.73, (0.01, 0.0, 0.0), None,
                                                                                    zero_lift_angle=alpha0))
    symmetric = Rotor_(8.0, 4, chord_(0.6283), twist_(np.radians(-8.0)), 0.0, Linear_(5.73, (0.01, 0.0, 0.0)))
    r = bemt(cambered, 25.0, 1.225, collective=np.radians(4.0))
    ref = bemt(symmetric, 25.0, 1.225, collective=np.radians(4.0) - alpha0)
    assert r.solver == "root_finder"
    np.testing.assert_allclose(r.thrust_coefficient, ref.thrust_coefficient, rtol=1e-8)
