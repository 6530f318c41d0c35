"""Contract tests of POST /v1/forward/rotor (notes §2.10–2.12, §2.15; docs/physics/forward-rotor.md).

Sources: the physics page's §2.12 reference case (hub plane and tip-path plane C_T, C_H, C_Y, C_Q per σ, β₀, β₁c,
β₁s, λ_TPP), its harmonic-flapping table F1–F3, its hover-with-spring values (with and without δ₃) and spring hub
moment; the energy identity C_Q = λC_T − μC_H + (σC_d0/8)(1 + 3μ²) in every plane; Glauert's momentum equation on
the disk; the numerical model in its closed-form limit (harmonic flap, plain loads, uniform inflow) against the
closed forms; γ = ρacR⁴/I_b and ν_β² = 1 + 3e/(2(1 − e)); the coefficient definitions for the dimensional loads.
Tolerances: half a unit of the page's last printed digit; 1e-10 relative between independent computations of the
same model (the closed forms against the numerical limit, the identity, the momentum equation).
"""

import math

import pytest

from service.examples import C81_TEXT
from tests.api.conftest import assert_problem

pytestmark = pytest.mark.anyio

SIGMA, RADIUS, BLADES, TIP_SPEED, RHO = 0.08, 5.0, 4, 200.0, 1.225
TWIST = -0.14  # rad, §2.12 case
ROTOR = {
    "radius": RADIUS,
    "blade_count": BLADES,
    "chord": SIGMA * math.pi * RADIUS / BLADES,
    "twist": math.degrees(TWIST),
    "tip_speed": TIP_SPEED,
    "airfoil": {"lift_curve_slope": 5.73, "drag_coefficients": [0.01, 0.0, 0.0]},
    "lock_number": 8,
}
#: The page's §2.12 case: μ = 0.25, λ_H = 0.04, θ₀ = 0.2 (root), θ_tw = −0.14, θ₁c = 0.02, θ₁s = −0.08 (radians).
CASE = {
    "rotor": ROTOR,
    "atmosphere": {"density": RHO},
    "advance_ratio": 0.25,
    "inflow_ratio": 0.04,
    "collective": math.degrees(0.2 + 0.75 * TWIST),
    "theta_1c": math.degrees(0.02),
    "theta_1s": math.degrees(-0.08),
}
NUMERICAL_LIMIT = {"method": "numerical", "flapping": "harmonic", "reversed_flow": False, "drag": "tangential"}
PATH = "/v1/forward/rotor"


def close(value, page, digits):
    """Within half a unit of the page's last printed digit (``digits`` after the point)."""
    return value == pytest.approx(page, abs=0.5 * 10.0**-digits)


async def test_reference_case_hub_and_tip_path_planes(client):
    r = await client.post(PATH, json=CASE)
    assert r.status_code == 200, r.text
    body = r.json()
    assert close(body["ct"] / SIGMA, 0.0164141, 7)
    assert close(body["ch"] / SIGMA, 1.00816e-3, 8)
    assert close(body["cy"] / SIGMA, -1.69331e-4, 9)
    assert close(body["cq"] / SIGMA, 1.88890e-3, 8) and body["cp"] == body["cq"]
    assert [body["beta_0"], body["beta_1c"], body["beta_1s"]] == pytest.approx([0.840338, 2.612195, 0.874291], abs=5e-7)
    tpp = body["planes"]["tip_path"]
    assert close(tpp["inflow_ratio"], 0.0513978, 7)
    assert close(tpp["ch"] / SIGMA, 1.75650e-3, 8)
    assert close(tpp["cy"] / SIGMA, 8.11351e-5, 10)
    assert tpp["beta_1c"] == pytest.approx(0.0, abs=1e-12) and tpp["beta_1s"] == pytest.approx(0.0, abs=1e-12)
    hub = body["planes"]["hub"]
    assert hub["inflow_ratio"] == body["inflow_ratio"] == 0.04 and hub["ch"] == body["ch"]
    assert body["planes"]["no_feathering"]["theta_1s"] == pytest.approx(0.0, abs=1e-12)  # no 1/rev pitch there
    assert body["converged"] is True and body["iterations"] == 0 and body["flags"] == []
    assert "ψ = 0 downwind" in body["models"]["conventions"] and "nose-down" in body["models"]["conventions"]


async def test_energy_identity_in_every_plane(client):
    body = (await client.post(PATH, json=CASE)).json()
    mu = body["advance_ratio"]
    profile = SIGMA * 0.01 / 8 * (1 + 3 * mu**2)
    for plane in body["planes"].values():
        identity = plane["inflow_ratio"] * body["ct"] - mu * plane["ch"] + profile
        assert body["cq"] == pytest.approx(identity, rel=1e-12)


async def test_the_same_state_given_in_the_tip_path_plane(client):
    hub = (await client.post(PATH, json=CASE)).json()
    tpp_inflow = hub["planes"]["tip_path"]["inflow_ratio"]
    r = await client.post(PATH, json={**CASE, "inflow_ratio": tpp_inflow, "control_plane": "tip_path"})
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["inflow_ratio"] == pytest.approx(0.04, rel=1e-12)
    assert body["ct"] == pytest.approx(hub["ct"], rel=1e-12) and body["ch"] == pytest.approx(hub["ch"], rel=1e-10)
    assert body["planes"]["tip_path"]["inflow_ratio"] == pytest.approx(tpp_inflow, rel=1e-14)


# The page's harmonic-flapping table (degrees; θ₀ at the root, θ.75 given): γ, μ, λ, θ.75, θ_tw, θ₁c, θ₁s → β.
FLAPPING = {
    "F1": ((8, 0.25, 0.04, 8, -8, 0, 0), (5.0859, -4.3225, -1.6439)),
    "F2": ((8, 0.2, 0.02, 8, 0, 0, 0), (6.7921, -3.8860, -1.7757)),
    "F3": ((6, 0.1, 0.05, 6.5, -10, 1, -3), (1.3902, 1.8941, 0.8156)),
}


@pytest.mark.parametrize("case", FLAPPING)
async def test_harmonic_flapping_table(client, case):
    (gamma, mu, lam, theta, twist, t1c, t1s), page = FLAPPING[case]
    rotor = {**ROTOR, "lock_number": gamma, "twist": twist}
    r = await client.post(PATH, json={"rotor": rotor, "advance_ratio": mu, "inflow_ratio": lam, "collective": theta,
                                      "theta_1c": t1c, "theta_1s": t1s})
    assert r.status_code == 200, r.text
    body = r.json()
    assert [body["beta_0"], body["beta_1c"], body["beta_1s"]] == pytest.approx(page, abs=5e-5)


@pytest.mark.parametrize(("delta_3", "page"), [(0.0, (1.955990, -0.293399)),
                                               (math.degrees(math.atan(0.5)), (1.405975, -0.913884))])
async def test_hover_with_a_root_spring_and_pitch_flap_coupling(client, delta_3, page):
    rotor = {**ROTOR, "flap_frequency": math.sqrt(1.15), "pitch_flap_coupling": delta_3}
    r = await client.post(PATH, json={"rotor": rotor, "advance_ratio": 0.0, "inflow_ratio": 0.05, "collective": 8.0,
                                      "theta_1s": -2.0})
    assert r.status_code == 200, r.text
    body = r.json()
    assert [body["beta_1c"], body["beta_1s"]] == pytest.approx(page, abs=5e-7)
    if delta_3 == 0.0:  # page: C_My = −7.50055e-5 per degree of β₁c (σ = 0.08, a = 5.73, γ = 8, ν_β² = 1.15)
        assert body["cmy"] / body["beta_1c"] == pytest.approx(-7.50055e-5, abs=5e-11)


async def test_flap_properties_from_inertia_and_hinge_offset(client):
    inertia, offset = 1500.0, 0.05
    rotor = {k: v for k, v in ROTOR.items() if k != "lock_number"} | {"flap_inertia": inertia, "hinge_offset": offset}
    r = await client.post(PATH, json={**CASE, "rotor": rotor})
    assert r.status_code == 200, r.text
    body = r.json()
    chord = SIGMA * math.pi * RADIUS / BLADES
    assert body["lock_number"] == pytest.approx(RHO * 5.73 * chord * RADIUS**4 / inertia, rel=1e-12)
    assert body["flap_frequency"] ** 2 == pytest.approx(1 + 1.5 * offset / (1 - offset), rel=1e-12)
    assert body["cmy"] != 0.0  # a spring rotor has hub moments


async def test_dimensional_loads_and_us_units(client):
    body = (await client.post(PATH, json=CASE)).json()
    scale = RHO * math.pi * RADIUS**2 * TIP_SPEED**2
    assert body["thrust"] == pytest.approx(body["ct"] * scale, rel=1e-14)
    assert body["h_force"] == pytest.approx(body["ch"] * scale, rel=1e-14)
    assert body["side_force"] == pytest.approx(body["cy"] * scale, rel=1e-14)
    assert body["torque"] == pytest.approx(body["cq"] * scale * RADIUS, rel=1e-14)
    assert body["power"] == pytest.approx(body["torque"] * TIP_SPEED / RADIUS, rel=1e-14)
    assert body["units"]["thrust"] == "N" and body["units"]["planes.hub.angle"] == "deg"
    us = (await client.post(PATH + "?units=us", json=CASE)).json()
    assert us["thrust"] == pytest.approx(body["thrust"] / 4.4482216152605, rel=1e-12)
    assert us["power"] == pytest.approx(body["power"] / 745.69987158227, rel=1e-12)
    assert us["units"]["torque"] == "lbf*ft" and us["ct"] == body["ct"]


async def test_speed_instead_of_advance_ratio(client):
    speed, alpha = 50.0, -4.0
    r = await client.post(PATH, json={**CASE, "advance_ratio": None, "speed": "97.19222462 kt", "shaft_angle": alpha})
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["advance_ratio"] == pytest.approx(speed * math.cos(math.radians(alpha)) / TIP_SPEED, rel=1e-9)
    assert body["shaft_angle"] == pytest.approx(alpha, rel=1e-14)
    assert body["planes"]["tip_path"]["angle"] == pytest.approx(alpha + body["beta_1c"], rel=1e-12)


MOMENTUM = {**CASE, "inflow_ratio": None, "shaft_angle": [-6.0, -2.0, 3.0], "advance_ratio": [0.1, 0.25, 0.35]}


async def test_momentum_inflow_satisfies_glauert_on_the_disk(client):
    kappa = 1.15
    r = await client.post(PATH, json={**MOMENTUM, "induced_power_factor": kappa})
    assert r.status_code == 200, r.text
    body = r.json()
    for i, (alpha, mu) in enumerate(zip(MOMENTUM["shaft_angle"], MOMENTUM["advance_ratio"], strict=True)):
        induced = body["inflow_ratio"][i] - mu * math.tan(math.radians(alpha))  # λ_i = λ − μ tan α
        disk = body["planes"]["tip_path"]["inflow_ratio"][i]  # λ_TPP = λ_c,TPP + λ_i
        ideal = disk - induced + induced / kappa
        assert induced == pytest.approx(kappa * body["ct"][i] / (2 * math.sqrt(mu**2 + ideal**2)), rel=1e-12)
    assert body["converged"] == [True, True, True] and body["iterations"] > 0
    assert "Glauert" in body["models"]["inflow"]


@pytest.mark.parametrize("inflow", [{"inflow_ratio": None}, {"inflow_ratio": 0.05, "control_plane": "no_feathering"},
                                    {"inflow_ratio": None, "control_plane": "tip_path"}])
async def test_closed_forms_equal_the_numerical_model_in_its_limit(client, inflow):
    request = {**MOMENTUM, **inflow}
    closed = (await client.post(PATH, json=request)).json()
    numerical = (await client.post(PATH, json={**request, **NUMERICAL_LIMIT})).json()
    for name in ("ct", "cq", "ch", "cy", "inflow_ratio", "beta_0", "beta_1c", "beta_1s", "shaft_angle"):
        assert numerical[name] == pytest.approx(closed[name], rel=1e-10, abs=1e-15), name
    for plane, values in closed["planes"].items():
        for name, value in values.items():
            assert numerical["planes"][plane][name] == pytest.approx(value, rel=1e-10, abs=1e-15), (plane, name)


async def test_numerical_periodic_flapping_and_maps(client):
    request = {**CASE, "method": "numerical", "azimuth_points": 56, "radial_points": 12, "include_maps": True,
               "atmosphere": {"altitude": 0}}
    r = await client.post(PATH, json=request)
    assert r.status_code == 200, r.text
    body = r.json()
    harmonics = body["flap_harmonics"]
    assert len(harmonics) == 2 * 12 + 1 and harmonics[:3] == pytest.approx([body["beta_0"], body["beta_1c"],
                                                                              body["beta_1s"]], rel=1e-14)
    maps = body["maps"]
    assert len(maps["azimuth"]) == 56 and maps["azimuth"][1] == pytest.approx(360 / 56, rel=1e-14)
    assert all(len(maps[k]) == 56 and len(maps[k][0]) == 12 for k in ("radius", "angle_of_attack", "mach"))
    x = maps["radius"][0][-1]  # ψ = 0: U_T = x, U_R = μ
    assert maps["mach"][0][-1] == pytest.approx(TIP_SPEED / 340.294 * math.hypot(x, 0.25), rel=1e-5)
    assert body["advancing_tip_mach"] == pytest.approx(1.25 * TIP_SPEED / 340.294, rel=1e-5)
    harmonic = (await client.post(PATH, json={**CASE, **NUMERICAL_LIMIT})).json()
    assert harmonic["flap_harmonics"] is None and harmonic["maps"] is None


async def test_sweep_points_beyond_the_model_are_null(client):
    r = await client.post(PATH, json={**CASE, "advance_ratio": [0.2, 0.6, 0.3]})
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["valid"] == [True, False, True]
    assert body["ct"][1] is None and body["planes"]["tip_path"]["angle"][1] is None and body["thrust"][1] is None
    assert body["errors"] == [{"index": 1, "field": "advance_ratio", "value": 0.6,
                               "reason": "mu_out_of_range: the closed_form model holds up to μ = 0.5"}]
    single = await client.post(PATH, json={**CASE, "advance_ratio": 0.6})
    assert "mu_out_of_range" in assert_problem(single, 422, "advance_ratio")["detail"]
    numerical = await client.post(PATH, json={**CASE, "advance_ratio": 0.6, "method": "numerical"})
    assert numerical.status_code == 200, numerical.text
    assert "reversed_flow" not in numerical.json()["flags"]  # modelled with reversed_flow on


@pytest.mark.parametrize(("change", "field"), [
    ({"flapping": "periodic"}, "body"),
    ({"include_maps": True}, "body"),
    ({"rotor": {k: v for k, v in ROTOR.items() if k != "lock_number"}}, "rotor.lock_number"),
    ({"rotor": {**ROTOR, "flap_inertia": 100.0}}, "rotor"),
    ({"rotor": {**ROTOR, "airfoil": {"lift_curve_slope": 5.73}}}, "rotor.airfoil.drag_coefficients"),
    ({"rotor": {**ROTOR, "twist": {"x": [0, 0.5, 1], "values": [0, -3, -8]}}}, "rotor.twist"),
    ({"inflow_ratio": None}, "body"),
    ({"speed": 50.0}, "body"),
    ({"method": "numerical", "azimuth_points": 48}, "body"),
])
async def test_invalid_requests(client, change, field):
    assert_problem(await client.post(PATH, json={**CASE, **change}), 422, field)


async def test_work_limits(app, client):
    app.state.settings.max_work = 10_000_000
    app.state.settings.max_distribution_values = 10_000
    big = {**CASE, "method": "numerical", "advance_ratio": [0.1] * 100, "azimuth_points": 360, "radial_points": 32}
    assert "exceeds the limit" in assert_problem(await client.post(PATH, json=big), 422, "advance_ratio")["detail"]
    closed = {**CASE, "advance_ratio": [0.1] * 200}  # the closed forms' stall search runs point by point
    assert_problem(await client.post(PATH, json=closed), 422, "advance_ratio")
    maps = {**CASE, "method": "numerical", "advance_ratio": [0.1] * 10, "include_maps": True}
    assert_problem(await client.post(PATH, json=maps), 422, "include_maps")


async def test_a_sweep_without_a_valid_point_answers_nulls(client):
    r = await client.post(PATH, json={**CASE, "advance_ratio": [0.6, 0.7]})
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["valid"] == [False, False] and [e["index"] for e in body["errors"]] == [0, 1]
    assert body["ct"] == [None, None] and body["planes"]["no_feathering"]["beta_1s"] == [None, None]


async def test_a_non_uniform_inflow_model_with_momentum_inflow(client):
    request = {**MOMENTUM, "method": "numerical", "azimuth_points": 56, "radial_points": 12}
    uniform = (await client.post(PATH, json=request)).json()
    r = await client.post(PATH, json={**request, "inflow_model": "drees"})
    assert r.status_code == 200, r.text
    drees = r.json()
    assert drees["converged"] == [True, True, True] and drees["models"]["inflow"] != uniform["models"]["inflow"]
    assert drees["beta_1s"][1] != pytest.approx(uniform["beta_1s"][1], rel=1e-3)  # the gradient tilts the disk


async def test_momentum_sweep_with_one_valid_point(client):
    r = await client.post(PATH, json={**MOMENTUM, "advance_ratio": [0.6, 0.25, 0.7]})
    assert r.status_code == 200, r.text
    body = r.json()
    single = (await client.post(PATH, json={**MOMENTUM, "advance_ratio": 0.25, "shaft_angle": -2.0})).json()
    assert body["valid"] == [False, True, False] and body["ct"][1] == pytest.approx(single["ct"], rel=1e-12)


async def test_the_retreating_tip_angle_is_null_where_undefined(client):
    request = {**CASE, "method": "numerical", "advance_ratio": [0.5, 1.0], "azimuth_points": 56, "radial_points": 12}
    r = await client.post(PATH, json=request)
    assert r.status_code == 200, r.text
    angles = r.json()["retreating_tip_angle_of_attack"]
    assert angles[0] is not None and angles[1] is None  # U_T = 1 − μ = 0 at the retreating tip


@pytest.mark.parametrize(("airfoil", "atmosphere", "warned"), [
    ({"c81": C81_TEXT}, {"density": RHO}, True),  # a Mach-dependent table without a speed of sound
    ({"c81": C81_TEXT}, {"altitude": 0.0}, False),
    ({"c81": C81_TEXT}, {"density": RHO, "temperature": 288.15}, False),
    (ROTOR["airfoil"], {"density": RHO}, False),  # the linear model has no Mach dependence
])
async def test_a_mach_dependent_table_read_without_a_speed_of_sound_is_warned(client, airfoil, atmosphere, warned):
    body = {**CASE, **NUMERICAL_LIMIT, "rotor": {**ROTOR, "airfoil": airfoil}, "atmosphere": atmosphere}
    answer = (await client.post(PATH, json=body)).json()
    assert any("lowest Mach number" in text for text in answer["warnings"]) is warned, answer["warnings"]
