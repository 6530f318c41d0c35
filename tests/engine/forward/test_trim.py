# Propulsive and wind-tunnel trim, closed model, notes ch. 4 (docs/physics/trim.md).
# Sources: the physics page's T1–T4 table (TUM helicopter, closed model, HP angles in degrees), its T2 stall
# values (α(1, 270°) = 10.2094°, max 10.278° at x = 0.923, ψ = 260.25°), its reduced textbook case (κ = 1, HP
# inflow: α = atan(D/W), Glauert λ, 281.21 kW at 40 m/s), the energy identity at every solution, the energy-method
# power (rotor_engine.forward.performance, profile model "tangential", same κ and f), the axial uniform BET in
# hover, and closed-form zero-flapping wind-tunnel controls.
# Tolerances: the page's 1e-5° and 1e-6 relative, or half a unit of the last printed digit where a value is printed
# with fewer digits (θ₀, μ, P, C_H, T_TR); 1e-18 for the energy identity; 0.5 % / 0.15 % against the energy method.

import numpy as np
import pytest
import scipy.optimize

from rotor_engine.errors import NoSolutionError, OutsideValidityError, RotorEngineError
from rotor_engine.forward.closed_form import BladeProperties, closed_form_rotor
from rotor_engine.forward.trim import (
    TailRotor,
    TrimHelicopter,
    TrimNotConvergedError,
    trim,
    trim_sweep,
    trim_wind_tunnel,
)

try:
    from rotor_engine.axial.blade_element import uniform_inflow_bet
except ImportError:
    from rotor_engine.blade_element import uniform_inflow_bet
from rotor_engine.forward.performance import Helicopter, power_required
from rotor_engine.rotor import Linear, Rotor, linear_twist

try:
    from rotor_engine.airfoils import LinearAirfoil
except ImportError:
    from rotor_engine.airfoil import LinearAirfoil

deg = np.radians
RHO, W, R, TIP_SPEED, SIGMA, CD0, KAPPA, F = 1.225693, 33320.0, 5.5, 210.0, 0.08, 0.01, 1.15, 1.1
BLADE = BladeProperties(solidity=SIGMA, lift_slope=5.73, drag_coefficient=CD0, twist=deg(-8.0), lock_number=8.0)
TUM = TrimHelicopter(blade=BLADE, weight=W, radius=R, tip_speed=TIP_SPEED, flat_plate_area=F,
                     induced_power_factor=KAPPA, hub_height=0.25)
TUM_TAIL = TrimHelicopter(blade=BLADE, weight=W, radius=R, tip_speed=TIP_SPEED, flat_plate_area=F,
                          induced_power_factor=KAPPA, hub_height=0.25, cg_forward=0.01,
                          tail_rotor=TailRotor(arm=1.2, height=0.2))
SCALE = RHO * np.pi * R**2 * TIP_SPEED**2  # ρA(ΩR)² [N]

# The page's T1–T4 (closed model): α, θ.75, θ₀, θ₁c, θ₁s, λ, μ, β₀, β₁c, β₁s, α_TPP, C_T, C_H, C_Y, P_MR [kW],
# φ, T_TR [N]
PAGE_T = {
    "T1": (TUM, 40.0, {}, (1.85409, 7.58443, 13.5844, 0.417759, -3.63622, 0.0255988, 0.190376, 4.60487, 0.551967,
                           -0.730315, 2.40605, 0.00648988, 0.0, 0.0, 298.816, None, None)),
    "T2": (TUM, 70.0, {}, (5.66163, 10.5788, 16.5788, 1.36212, -8.00143, 0.0440440, 0.331707, 4.51257, 1.73407,
                           -0.529615, 7.39570, 0.00651828, 0.0, 0.0, 453.177, None, None)),
    "T3": (TUM_TAIL, 40.0, {}, (4.14475, 7.58060, 13.5806, 2.04863, -1.33560, 0.0332268, 0.189978, 4.60161,
                                -1.74056, 0.903689, 2.40419, 0.00648453, 2.59381e-4, -1.84674e-4, 298.821,
                                -0.407814, 1185.80)),
    "T4": (TUM_TAIL, 40.0, {"climb_rate": 3.0}, (8.43650, 8.86349, 14.8635, 2.77724, -1.75859, 0.0473593, 0.188415,
                                                 4.74204, -1.60714, 1.60672, 6.82936, 0.00650011, 2.60005e-4,
                                                 -2.46335e-4, 398.595, -0.545520, 1581.73)),
}


@pytest.mark.parametrize("case", PAGE_T)
def test_closed_trim_table_t1_t4(case):
    helicopter, speed, options, page = PAGE_T[case]
    (alpha, theta_75, theta_0, t1c, t1s, lam, mu, b0, b1c, b1s, alpha_tpp, ct, ch, cy, power, phi, t_tr) = page
    r = trim(helicopter, speed, RHO, **options)
    angles = [r.shaft_angle, r.collective, r.theta_1c, r.theta_1s, r.beta_0, r.beta_1c, r.beta_1s,
              r.tip_path_plane_angle]
    assert np.degrees(angles) == pytest.approx([alpha, theta_75, t1c, t1s, b0, b1c, b1s, alpha_tpp], abs=1e-5)
    assert np.degrees(r.collective_root) == pytest.approx(theta_0, abs=5e-5)  # printed to 1e-4°
    assert r.inflow_ratio == pytest.approx(lam, rel=1e-6)
    assert r.advance_ratio == pytest.approx(mu, abs=5e-7)
    assert r.ct == pytest.approx(ct, rel=1e-6)
    assert r.ch == pytest.approx(ch, abs=5e-10)
    assert r.cy == pytest.approx(cy, rel=1e-6, abs=1e-18)
    assert r.main_rotor_power / 1e3 == pytest.approx(power, abs=5e-4)
    if phi is not None:
        assert np.degrees(r.roll_angle) == pytest.approx(phi, abs=1e-5)
        assert r.tail_rotor_thrust == pytest.approx(t_tr, abs=5e-3)
    assert r.converged and max(abs(v) for v in r.residuals) < 1e-9
    assert len(r.residuals) == (6 if phi is not None else 5)


SPRING_TAIL = TrimHelicopter(**{**vars(TUM_TAIL), "blade": BladeProperties(
    solidity=SIGMA, lift_slope=5.73, drag_coefficient=CD0, twist=deg(-8.0), lock_number=8.0, flap_frequency=1.1,
    pitch_flap_coupling=0.3)})
SOLUTIONS = {**{name: case[:3] for name, case in PAGE_T.items()},
             "spring_delta3_descent": (SPRING_TAIL, 50.0, {"climb_rate": -2.0}),
             "hover": (TUM, 0.0, {})}


@pytest.mark.parametrize("case", SOLUTIONS)
def test_energy_identity_at_every_solution(case):
    helicopter, speed, options = SOLUTIONS[case]
    r = trim(helicopter, speed, RHO, **options)
    mu, profile = r.advance_ratio, SIGMA * CD0 / 8 * (1 + 3 * r.advance_ratio**2)
    assert r.cq - r.inflow_ratio * r.ct + mu * r.ch - profile == pytest.approx(0.0, abs=1e-18)
    # with the trim's equilibrium: C_Q = λ_iC_T + profile + C_D V/ΩR + C_W V_c/ΩR
    v_over_tip = speed / TIP_SPEED
    cd, cw = 0.5 * F / (np.pi * R**2) * v_over_tip**2, W / SCALE
    climb = options.get("climb_rate", 0.0) / TIP_SPEED
    assert r.cq == pytest.approx(r.induced_inflow_ratio * r.ct + profile + cd * v_over_tip + cw * climb, rel=1e-12)


def test_t2_stall_indicators():
    r = trim(TUM, 70.0, RHO)
    assert np.degrees(r.rotor.retreating_tip_angle_of_attack) == pytest.approx(10.2094, abs=5e-5)  # page
    assert np.degrees(r.rotor.max_angle_of_attack) == pytest.approx(10.278, abs=5e-4)  # page: 10.278°
    assert r.rotor.max_angle_radius == pytest.approx(0.923, abs=1e-9)  # page: x = 0.923
    assert np.degrees(r.rotor.max_angle_azimuth) == pytest.approx(260.25, abs=1e-9)  # page: ψ = 260.25°
    assert "reversed_flow" in r.warnings and "blade_stall" not in r.warnings
    assert "blade_stall" in trim(TUM, 70.0, RHO, stall_angle=deg(10.0)).warnings


def glauert_root(ct, mu, alpha):
    """Ideal Glauert inflow λ = μ tan α + C_T/(2√(μ² + λ²)) by Brent's method (independent of the engine)."""
    lam_c = mu * np.tan(alpha)
    return scipy.optimize.brentq(lambda lam: lam - lam_c - ct / (2 * np.sqrt(mu**2 + lam**2)), lam_c, lam_c + 1.0,
                                 xtol=1e-16, rtol=1e-15)


def test_reduced_textbook_case_kappa_1_hub_plane_inflow():
    helicopter = TrimHelicopter(blade=BLADE, weight=W, radius=R, tip_speed=TIP_SPEED, flat_plate_area=F,
                                induced_power_factor=1.0, hub_height=0.25)
    r = trim(helicopter, 40.0, RHO, momentum_plane="hub")
    cw, cd = W / SCALE, 0.5 * F / (np.pi * R**2) * (40.0 / TIP_SPEED) ** 2
    alpha = np.arctan(cd / cw)  # thrust along the shaft: tan α = D/W, C_T = √(C_W² + C_D²)
    assert r.ch == pytest.approx(0.0, abs=1e-18)
    assert r.shaft_angle == pytest.approx(alpha, rel=1e-10)
    assert r.ct == pytest.approx(np.hypot(cw, cd), rel=1e-10)
    lam = glauert_root(np.hypot(cw, cd), 40.0 / TIP_SPEED * np.cos(alpha), alpha)
    assert r.inflow_ratio == pytest.approx(lam, rel=1e-10)
    power = (lam * r.ct + SIGMA * CD0 / 8 * (1 + 3 * r.advance_ratio**2)) * SCALE * TIP_SPEED
    assert r.main_rotor_power == pytest.approx(power, rel=1e-10)
    assert r.main_rotor_power / 1e3 == pytest.approx(281.21, abs=5e-3)  # page: 281.21 kW


def test_hover_limit_is_the_axial_bet_collective_for_the_same_thrust():
    helicopter = TrimHelicopter(blade=BLADE, weight=W, radius=R, tip_speed=TIP_SPEED, flat_plate_area=F,
                                induced_power_factor=1.0, hub_height=0.25)
    hover = trim(helicopter, 0.0, RHO)
    chord = SIGMA * np.pi * R / 4
    rotor = Rotor(R, 4, Linear(chord, chord), linear_twist(deg(-8.0)), 0.0, LinearAirfoil(5.73, (CD0, 0.0, 0.0)))
    axial = uniform_inflow_bet(rotor, TIP_SPEED / R, RHO, thrust_coefficient=hover.ct)
    assert hover.collective == pytest.approx(axial.collective, rel=1e-11)
    assert hover.ct == pytest.approx(W / SCALE, rel=1e-12)
    # closed form of the axial BET: θ₀ = 3(2C_T/(σa) − θ_tw/4 + λ/2), λ = √(C_T/2)
    theta_0 = 3 * (2 * hover.ct / (SIGMA * 5.73) - BLADE.twist / 4 + np.sqrt(hover.ct / 2) / 2)
    assert hover.collective_root == pytest.approx(theta_0, rel=1e-11)
    slow = trim(helicopter, 0.5, RHO)  # μ → 0 approaches hover continuously
    assert slow.collective == pytest.approx(hover.collective, abs=deg(0.01))


def test_power_agrees_with_the_energy_method_from_20_to_70_m_s():
    energy = Helicopter(weight=W, radius=R, solidity=SIGMA, tip_speed=TIP_SPEED, profile_drag_coefficient=CD0,
                        induced_power_factor=KAPPA, flat_plate_area=F, profile_model="tangential")
    speeds = np.arange(20.0, 71.0, 5.0)
    sweep = trim_sweep(TUM, speeds, RHO)
    assert not sweep.failures and np.array_equal(sweep.speeds, speeds)
    trimmed = np.array([p.main_rotor_power for p in sweep.points])
    reference = power_required(energy, speeds, RHO).main_rotor_power
    assert np.max(np.abs(trimmed / reference - 1)) < 0.005
    for speed in (40.0, 70.0):  # T1 and T2
        i = int(np.flatnonzero(speeds == speed)[0])
        assert abs(trimmed[i] / reference[i] - 1) < 0.0015


def test_sweep_by_continuation_is_continuous_and_equals_single_trims():
    speeds = np.arange(2.0, 79.0, 4.0)
    sweep = trim_sweep(TUM_TAIL, speeds, RHO)
    assert not sweep.failures and all(p.converged for p in sweep.points)
    controls = np.array([[p.collective, p.theta_1c, p.theta_1s, p.shaft_angle, p.roll_angle] for p in sweep.points])
    steps = np.abs(np.diff(controls, axis=0))
    assert np.max(steps) < deg(1.5)  # no jumps between 4 m/s neighbours (largest: 1.33° of θ₁s)
    second = np.abs(np.diff(controls, 2, axis=0))
    assert np.max(second) < deg(0.5)  # smooth (largest: 0.28°)
    single = trim(TUM_TAIL, 42.0, RHO)
    point = sweep.points[int(np.flatnonzero(speeds == 42.0)[0])]
    assert point.unknowns == pytest.approx(single.unknowns, abs=1e-10)


def test_sweep_keeps_the_points_that_trim():
    sweep = trim_sweep(TUM, [60.0, 70.0, 120.0], RHO)  # μ > 0.5 at 120 m/s: beyond the closed forms
    assert list(sweep.speeds) == [60.0, 70.0]
    assert len(sweep.failures) == 1 and sweep.failures[0].speed == 120.0
    assert "mu_out_of_range" in sweep.failures[0].message


def test_a_rotor_that_cannot_lift_the_weight_does_not_trim():
    def weak_rotor(*args, **kwargs):  # a pluggable model whose thrust saturates at half the weight
        r = closed_form_rotor(BLADE, *args, **kwargs)
        cap = 0.5 * W / SCALE
        return type(r)(**{**vars(r), "ct": cap * np.tanh(r.ct / cap)})

    with pytest.raises(TrimNotConvergedError, match="trim_not_converged") as caught:
        trim(TUM, 40.0, RHO, rotor_model=weak_rotor)
    assert len(caught.value.residuals) == 5 and max(map(abs, caught.value.residuals)) >= 1e-9


def test_a_pluggable_model_callable_gives_the_registry_result():
    def model(*args, **kwargs):
        return closed_form_rotor(BLADE, *args, **kwargs)

    by_callable = trim(TUM_TAIL, 50.0, RHO, rotor_model=model)
    by_name = trim(TUM_TAIL, 50.0, RHO, rotor_model="closed_form")
    assert np.array_equal(by_callable.unknowns, by_name.unknowns)


def zero_flapping_controls(mu, alpha, ct):
    """Closed-form wind-tunnel controls, ν_β = 1, κ = 1, β₁c = β₁s = 0 (HP = TPP): C_T equation and the β₁ rows."""
    lam = glauert_root(ct, mu, alpha)
    tw = BLADE.twist
    matrix = [[8 * mu / 3, 1 + 1.5 * mu**2], [1 / 3 + mu**2 / 2, mu / 2]]
    rhs = [2 * mu * (lam - tw), 2 * ct / (SIGMA * 5.73) - tw * (1 + mu**2) / 4 + lam / 2]
    theta_0, t1s = np.linalg.solve(matrix, rhs)
    beta_0 = 8 * (theta_0 * (1 + mu**2) / 8 + tw * (1 + 5 * mu**2 / 6) / 10 + mu * t1s / 6 - lam / 6)
    return theta_0, 4 / 3 * mu * beta_0 / (1 + mu**2 / 2), t1s, lam


def test_wind_tunnel_trim_zero_flapping():
    mu, alpha, ct = 0.2, deg(-3.0), 0.0065
    r = trim_wind_tunnel(BLADE, mu, alpha, ct)
    theta_0, t1c, t1s, lam = zero_flapping_controls(mu, alpha, ct)
    assert (r.collective_root, r.theta_1c, r.theta_1s) == pytest.approx((theta_0, t1c, t1s), rel=1e-10)
    assert r.inflow_ratio == pytest.approx(lam, rel=1e-10)
    assert r.rotor.ct == pytest.approx(ct, rel=1e-12)
    assert (r.rotor.beta_1c, r.rotor.beta_1s) == pytest.approx((0.0, 0.0), abs=1e-12)


def test_wind_tunnel_trim_zero_hub_moments_of_a_spring_rotor():
    spring = BladeProperties(solidity=SIGMA, twist=deg(-8.0), lock_number=8.0, flap_frequency=1.1,
                             pitch_flap_coupling=0.2)
    r = trim_wind_tunnel(spring, 0.25, deg(-4.0), 0.007, target="zero_hub_moments", induced_power_factor=KAPPA)
    assert (r.rotor.cmx, r.rotor.cmy) == pytest.approx((0.0, 0.0), abs=1e-14)
    assert r.rotor.ct == pytest.approx(0.007, rel=1e-12)
    mu, profile = 0.25, SIGMA * 0.01 / 8 * (1 + 3 * 0.25**2)
    assert r.rotor.cq - r.inflow_ratio * r.rotor.ct + mu * r.rotor.ch - profile == pytest.approx(0.0, abs=1e-18)
    with pytest.raises(NoSolutionError, match="no hub moments"):
        trim_wind_tunnel(BLADE, 0.25, deg(-4.0), 0.007, target="zero_hub_moments")


def test_compressibility_flag_from_the_speed_of_sound():
    assert "compressibility" not in trim(TUM, 70.0, RHO, speed_of_sound=340.0).warnings
    assert "compressibility" in trim(TUM, 70.0, RHO, speed_of_sound=300.0).warnings  # (1 + μ)ΩR/c = 0.93


def test_fuselage_pitch_in_climb_and_with_a_tilted_shaft():
    r = trim(TUM_TAIL, 40.0, RHO, climb_rate=3.0)
    assert np.degrees(r.flight_path_angle) == pytest.approx(4.3012, abs=5e-5)  # page: γ_fp = 4.3012°
    assert r.fuselage_pitch == pytest.approx(r.flight_path_angle - r.shaft_angle, rel=1e-15)
    tilted = TrimHelicopter(**{**vars(TUM_TAIL), "shaft_tilt": deg(5.0)})
    assert trim(tilted, 40.0, RHO, climb_rate=3.0).fuselage_pitch == pytest.approx(r.fuselage_pitch + deg(5.0))


def test_inputs_are_validated():
    with pytest.raises(OutsideValidityError, match="hub_height"):
        TrimHelicopter(blade=BLADE, weight=W, radius=R, tip_speed=TIP_SPEED)
    with pytest.raises(OutsideValidityError, match="climb_rate"):
        trim(TUM, 2.0, RHO, climb_rate=3.0)
    with pytest.raises(RotorEngineError, match="unknown rotor model"):
        trim(TUM, 40.0, RHO, rotor_model="vortex")
    with pytest.raises(RotorEngineError, match="momentum_plane"):
        trim(TUM, 40.0, RHO, momentum_plane="control")


NUMERICAL_LIMIT = {"harmonics": 1, "reversed_flow": False, "drag": "tangential", "inflow_model": "uniform"}


@pytest.mark.parametrize("case", ["T2", "T4"])
def test_numerical_model_in_its_limit_gives_the_closed_trim(case):
    helicopter, speed, options, _ = PAGE_T[case]
    closed = trim(helicopter, speed, RHO, **options)
    numerical = trim(helicopter, speed, RHO, rotor_model="numerical", model_options=NUMERICAL_LIMIT, **options)
    assert numerical.unknowns == pytest.approx(closed.unknowns, abs=1e-12)
    assert numerical.main_rotor_power == pytest.approx(closed.main_rotor_power, rel=1e-12)


@pytest.mark.parametrize("reversed_flow, page", [
    (False, {"collective": 10.5408, "theta_1c": 1.4511, "theta_1s": -7.88656, "beta_1c": 1.5944,
             "beta_1s": -0.525827, "power": 453.206}),
    (True, {"collective": 10.4226, "theta_1c": 0.315149, "theta_1s": -6.51533, "beta_0": 4.9253,
            "beta_1c": -0.098636, "beta_1s": -1.85475, "inflow_ratio": 0.0440938, "power": 454.017}),
])
def test_t2_numerical_model_periodic_flap(reversed_flow, page):
    options = {"harmonics": 12, "reversed_flow": reversed_flow, "azimuth_points": 360, "radial_points": 32}
    r = trim(TUM, 70.0, RHO, rotor_model="numerical", model_options=options)
    for name, value in page.items():
        if name == "power":
            assert r.main_rotor_power / 1e3 == pytest.approx(value, abs=5e-4)
        elif name == "inflow_ratio":
            assert r.inflow_ratio == pytest.approx(value, abs=5e-8)
        else:
            assert np.degrees(getattr(r, name)) == pytest.approx(value, abs=1e-3)  # page: numerical 1e-3°
