# Energy-method performance (notes §2.13–2.14, docs/physics/forward-performance.md).
# Sources: the physics reference's verification values for the TUM helicopter (W = 33,320 N, R = 5.5 m,
# ΩR = 210 m/s, σ = 0.08, C_d0 = 0.01, κ = 1.15, f = 1.1 m², K = 4.65, ρ = 1.225693 kg/m³; and the ISA case with
# P_a,SL = 700 kW, n = 1, k_TR = 0.07, η_m = 0.97), compared to half a unit of the last printed digit; the reference's
# F_0(μ = 0.3) of each profile model; closed forms (hover P = κWv_h + (σC_d0/8)ρA(ΩR)³, axial climb) and second
# routes (Glauert's Newton for the induced power, finite differences for dP/dV, dense grids for the optima) to the
# stated tolerances.
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from rotor_engine.atmosphere import isa
from rotor_engine.errors import OutsideValidityError
from rotor_engine.forward.performance import (
    PROFILE_MODELS,
    Helicopter,
    best_endurance,
    best_range,
    ceilings,
    max_rate_of_climb,
    max_speed,
    performance,
    power_required,
    rate_of_climb,
)
from rotor_engine.inflow.glauert import glauert_inflow

RHO = 1.225693
TUM = Helicopter(weight=33_320.0, radius=5.5, solidity=0.08, tip_speed=210.0, profile_drag_coefficient=0.01,
                 induced_power_factor=1.15, flat_plate_area=1.1)
TUM_ISA = Helicopter(weight=33_320.0, radius=5.5, solidity=0.08, tip_speed=210.0, profile_drag_coefficient=0.01,
                     induced_power_factor=1.15, flat_plate_area=1.1, tail_rotor_power_fraction=0.07,
                     transmission_efficiency=0.97, available_power_sea_level=700e3, power_lapse_exponent=1.0)


@pytest.fixture(scope="module")
def tum_isa_performance():
    return performance(TUM_ISA, altitude=0.0)


# --- the reference's TUM power curve and speeds -------------------------------------------------------


@pytest.mark.parametrize(("speed", "power_kw"), [(0.0, 566.13), (20.0, 377.36), (40.0, 305.69), (60.0, 385.70),
                                                  (80.0, 594.31)])
def test_tum_power_curve_page_2_13(speed, power_kw):
    assert power_required(TUM, speed, RHO).required_power / 1e3 == pytest.approx(power_kw, abs=0.005)


def test_tum_best_endurance_page_2_14():
    best = best_endurance(TUM, RHO)
    assert best.speed == pytest.approx(37.7805, abs=5e-5)
    assert best.required_power / 1e3 == pytest.approx(304.809, abs=5e-4)


def test_tum_best_range_page_2_14():
    best = best_range(TUM, RHO)
    assert best.speed == pytest.approx(57.7247, abs=5e-5)
    assert best.required_power / 1e3 == pytest.approx(370.297, abs=5e-4)
    assert best.required_power / best.speed == pytest.approx(6414.87, abs=5e-3)  # dP/dV = P/V [W s/m]


@pytest.mark.parametrize(("power_kw", "speed"), [(500.0, 72.4891), (600.0, 80.4066)])
def test_tum_max_speed_page_2_14(power_kw, speed):
    result = max_speed(TUM, power_kw * 1e3, RHO)
    assert result.speed == pytest.approx(speed, abs=5e-5)
    assert result.required_power == pytest.approx(power_kw * 1e3, rel=1e-9)


def test_tum_rate_of_climb_at_best_endurance_page_2_14():
    speed = best_endurance(TUM, RHO).speed
    assert rate_of_climb(TUM, speed, 500e3, RHO).rate_of_climb == pytest.approx(5.8581, abs=5e-5)


def test_tum_isa_hover_power_page_2_14(tum_isa_performance):
    assert tum_isa_performance.hover_power / 1e3 == pytest.approx(624.573, abs=5e-4)


def test_tum_isa_sea_level_max_climb_page_2_14(tum_isa_performance):
    assert tum_isa_performance.max_rate_of_climb == pytest.approx(9.8974, abs=5e-5)
    assert tum_isa_performance.max_rate_of_climb_speed == pytest.approx(37.792, abs=5e-4)


def test_tum_isa_ceilings_page_2_14(tum_isa_performance):
    result = tum_isa_performance.ceilings
    assert result.hover_ceiling == pytest.approx(955.22, abs=5e-3)
    assert result.absolute_ceiling == pytest.approx(6480.93, abs=5e-3)
    assert result.absolute_ceiling_speed == pytest.approx(53.85, abs=5e-3)
    assert result.service_ceiling == pytest.approx(6101.51, abs=5e-3)
    assert result.service_ceiling_speed == pytest.approx(52.67, abs=5e-3)
    assert result.service_ceiling_blade_loading == pytest.approx(0.152, abs=5e-4)
    assert "high_blade_loading" in result.warnings and "high_blade_loading" in tum_isa_performance.warnings


def test_ceiling_conditions_hold_in_the_standard_atmosphere(tum_isa_performance):
    # Second route: re-evaluate each ceiling's defining condition at the returned altitude.
    result = tum_isa_performance.ceilings
    rho = isa(result.hover_ceiling).density
    assert power_required(TUM_ISA, 0.0, rho).required_power == pytest.approx(700e3 * rho / 1.225, rel=1e-9)
    for altitude, rate in ((result.absolute_ceiling, 0.0), (result.service_ceiling, 0.508)):
        rho = isa(altitude).density
        assert max_rate_of_climb(TUM_ISA, 700e3 * rho / 1.225, rho).rate_of_climb == pytest.approx(rate, abs=1e-8)


# --- profile models ------------------------------------------------------------------------------


@pytest.mark.parametrize(("model", "factor"), [("empirical_4.65", 1.4185), ("reversed_exact", 1.2730375),
                                               ("tangential", 1.27), ("radial_linear", 1.36)])
def test_profile_factor_at_mu_0_3_page_2_13(model, factor):
    helicopter = Helicopter(weight=33_320.0, radius=5.5, solidity=0.08, tip_speed=210.0,
                            profile_drag_coefficient=0.01, profile_model=model)
    hover = power_required(helicopter, 0.0, RHO).profile_power
    assert power_required(helicopter, 0.3 * 210.0, RHO).profile_power / hover == pytest.approx(factor, rel=1e-14)


def test_profile_registry_keys():
    assert set(PROFILE_MODELS) == {"empirical_4.65", "reversed_exact", "tangential", "radial_linear"}


# --- closed forms and second routes --------------------------------------------------------------


def test_hover_is_induced_plus_profile():
    # P_MR(0) = κWv_h + (σC_d0/8)ρA(ΩR)³ (axial-flight reference, Eq. 2.2.25 with κ).
    area = np.pi * 5.5**2
    vh = np.sqrt(33_320.0 / (2 * RHO * area))
    expected = 1.15 * 33_320.0 * vh + 0.08 * 0.01 / 8 * RHO * area * 210.0**3
    hover = power_required(TUM, 0.0, RHO)
    assert hover.main_rotor_power == pytest.approx(expected, rel=1e-14)
    assert hover.parasite_power == 0.0 and hover.climb_power == 0.0


def test_near_hover_tends_to_hover_power():
    hover = power_required(TUM, 0.0, RHO).main_rotor_power
    assert power_required(TUM, 1e-6, RHO).main_rotor_power == pytest.approx(hover, rel=1e-12)


@pytest.mark.parametrize("speed", [5.0, 30.0, 70.0])
def test_induced_power_matches_glauert_newton(speed):
    # κWv_i with v_i from the closed form equals W·ΩR·λ_i of Glauert's Newton iteration at λ_c = 0.
    ct = 33_320.0 / (RHO * np.pi * 5.5**2 * 210.0**2)
    inflow = glauert_inflow(ct, speed / 210.0, 0.0, 1.15)
    assert power_required(TUM, speed, RHO).induced_power == pytest.approx(
        33_320.0 * 210.0 * inflow.induced_inflow_ratio, rel=1e-12)


def test_axial_climb_at_zero_speed():
    # P = W(V_c + κv), v = −V_c/2 + √(V_c²/4 + v_h²) (axial-flight reference, §2.3), plus hover profile power.
    vc = 5.0
    area = np.pi * 5.5**2
    vh = np.sqrt(33_320.0 / (2 * RHO * area))
    v = -vc / 2 + np.sqrt(vc**2 / 4 + vh**2)
    result = power_required(TUM, 0.0, RHO, climb_rate=vc)
    assert result.induced_power + result.climb_power == pytest.approx(33_320.0 * (vc + 1.15 * v), rel=1e-14)


def test_forward_climb_adds_w_vc():
    level = power_required(TUM, 40.0, RHO).main_rotor_power
    assert power_required(TUM, 40.0, RHO, climb_rate=3.0).main_rotor_power == pytest.approx(level + 33_320 * 3.0)


def test_best_range_tangent_condition_by_finite_differences():
    best = best_range(TUM, RHO)
    h = 1e-3
    slope = (power_required(TUM, best.speed + h, RHO).required_power
             - power_required(TUM, best.speed - h, RHO).required_power) / (2 * h)
    assert slope == pytest.approx(best.required_power / best.speed, rel=1e-7)


def test_optima_against_a_dense_grid():
    speeds = np.arange(0.0, 100.0, 1e-3)
    power = power_required(TUM, speeds, RHO).required_power
    assert best_endurance(TUM, RHO).speed == pytest.approx(speeds[np.argmin(power)], abs=1e-3)
    assert best_range(TUM, RHO).speed == pytest.approx(speeds[1:][np.argmin(power[1:] / speeds[1:])], abs=1e-3)
    grid_best = rate_of_climb(TUM, speeds, 500e3, RHO).rate_of_climb.max()
    assert 0.0 <= max_rate_of_climb(TUM, 500e3, RHO).rate_of_climb - grid_best < 1e-8  # the grid can only fall short


# --- properties ----------------------------------------------------------------------------------

weights = st.floats(15_000.0, 60_000.0)
densities = st.floats(0.6, 1.3)


@settings(max_examples=25, deadline=None)
@given(weight=weights, rho=densities)
def test_range_speed_above_endurance_speed(weight, rho):
    assert best_range(TUM, rho, weight).speed > best_endurance(TUM, rho, weight).speed


@settings(max_examples=15, deadline=None)
@given(weight=weights, rho=densities)
def test_max_speed_increases_with_power(weight, rho):
    minimum = best_endurance(TUM, rho, weight).required_power
    powers = minimum * np.linspace(1.01, 3.0, 12)
    speeds = max_speed(TUM, powers, rho, weight).speed
    assert np.all(np.isfinite(speeds)) and np.all(np.diff(speeds) > 0.0)


def test_sweeps_equal_pointwise():
    weight = np.array([25_000.0, 33_320.0, 40_000.0])[:, None]
    rho = np.array([0.9, 1.1, RHO])[None, :]
    sweep = best_range(TUM, rho, weight)
    fast = max_speed(TUM, 550e3, rho, weight)
    assert sweep.speed.shape == fast.speed.shape == (3, 3)
    for i, j in np.ndindex(3, 3):
        assert sweep.speed[i, j] == pytest.approx(best_range(TUM, rho[0, j], weight[i, 0]).speed, abs=1e-9)
        assert fast.speed[i, j] == pytest.approx(max_speed(TUM, 550e3, rho[0, j], weight[i, 0]).speed, abs=1e-9)


def test_performance_broadcasts_over_weight_and_altitude():
    weight = np.array([28_000.0, 33_320.0])[:, None]
    altitude = np.array([0.0, 2000.0])[None, :]
    sweep = performance(TUM_ISA, altitude=altitude, weight=weight)
    assert sweep.best_endurance_speed.shape == (2, 2) and sweep.ceilings.service_ceiling.shape == (2, 1)
    point = performance(TUM_ISA, altitude=2000.0, weight=28_000.0)
    assert sweep.max_speed[0, 1] == pytest.approx(point.max_speed, abs=1e-9)
    assert sweep.ceilings.absolute_ceiling[0, 0] == pytest.approx(point.ceilings.absolute_ceiling, abs=1e-6)


# --- flags ---------------------------------------------------------------------------------------


def test_no_level_flight_flag():
    result = max_speed(TUM, 200e3, RHO)  # below the 304.8 kW minimum
    assert np.isnan(result.speed) and "no_level_flight" in result.warnings


def test_ceiling_unreachable_flag():
    weak = Helicopter(weight=33_320.0, radius=5.5, solidity=0.08, tip_speed=210.0, profile_drag_coefficient=0.01,
                      flat_plate_area=1.1, available_power_sea_level=400e3)  # hover needs 566 kW
    result = ceilings(weak)
    assert np.isnan(result.hover_ceiling) and np.isfinite(result.absolute_ceiling)
    assert "ceiling_unreachable" in result.warnings


def test_profile_fit_and_compressibility_flags():
    result = performance(TUM_ISA, altitude=0.0)
    assert "profile_fit_range" not in result.warnings and "compressibility" not in result.warnings
    fast = Helicopter(weight=20_000.0, radius=5.5, solidity=0.08, tip_speed=230.0, profile_drag_coefficient=0.01,
                      flat_plate_area=0.3, available_power_sea_level=2.0e6)
    result = performance(fast, altitude=0.0)
    assert result.max_speed / 230.0 > 0.4 and (1 + result.max_speed / 230.0) * 230.0 / 340.294 > 0.9
    assert "profile_fit_range" in result.warnings and "compressibility" in result.warnings


def test_power_flags_per_point():
    assert "profile_fit_range" in power_required(TUM, 0.45 * 210.0, RHO).warnings
    assert "compressibility" in power_required(TUM, 120.0, RHO, speed_of_sound=340.0).warnings
    assert "high_blade_loading" in power_required(TUM, 0.0, 0.6).warnings  # C_T/σ = 0.125 at ρ = 0.6


# --- inputs --------------------------------------------------------------------------------------


def test_from_rotor_constant_drag_polynomial():
    try:
        from rotor_engine.airfoils import LinearAirfoil
    except ImportError:
        from rotor_engine.airfoil import LinearAirfoil
    from rotor_engine.rotor import Linear, Rotor

    rotor = Rotor(radius=5.5, blade_count=4, chord=Linear(0.3455, 0.3455),
                  airfoil=LinearAirfoil(drag_coefficients=(0.01, 0.0, 0.0)))
    helicopter = Helicopter.from_rotor(rotor, tip_speed=210.0, weight=33_320.0, flat_plate_area=1.1)
    assert helicopter.profile_drag_coefficient == 0.01
    assert helicopter.solidity == pytest.approx(4 * 0.3455 / (np.pi * 5.5), rel=1e-12)


@pytest.mark.parametrize(("field", "value", "message"), [
    ("weight", 0.0, "weight"),
    ("solidity", 1.5, "solidity"),
    ("tip_speed", -1.0, "tip_speed"),
    ("profile_drag_coefficient", np.nan, "profile_drag_coefficient"),
    ("transmission_efficiency", 1.2, "transmission efficiency"),
    ("profile_model", "empirical_4.5", "unknown profile model"),
    ("available_power_sea_level", 0.0, "available_power_sea_level"),
])
def test_bad_helicopter_raises(field, value, message):
    fields = {"weight": 33_320.0, "radius": 5.5, "solidity": 0.08, "tip_speed": 210.0,
              "profile_drag_coefficient": 0.01} | {field: value}
    with pytest.raises(OutsideValidityError, match=message):
        Helicopter(**fields)


def test_axial_descent_refused():
    with pytest.raises(OutsideValidityError, match="axial descent"):
        power_required(TUM, 0.0, RHO, climb_rate=-2.0)


def test_ceilings_need_available_power():
    with pytest.raises(OutsideValidityError, match="no available power"):
        ceilings(TUM)
