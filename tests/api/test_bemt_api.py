"""Contract tests of /v1/axial/bemt.

Expected values: the issue's BEMT example (no tip loss, σ = 0.1, a = 5.73, θ₀ = 12° at the root with −8° twist,
b = 4, C_d0 = 0.01, hover): C_T ≈ 0.003814, C_Pi ≈ 1.705e-4, FM ≈ 0.564; the momentum identity
C_T = ∫4λ(λ − λ_c)x dx with F = 1; the ideal-twist closed form λ = (σa/16)(√(1 + 32θ_t/(σa)) − 1) (Eq. 2.5.40).
"""

import math

import pytest

from tests.api.conftest import assert_problem

pytestmark = pytest.mark.anyio

CHORD = 0.1 * math.pi * 8.0 / 4
ROTOR = {
    "radius": 8.0,
    "blade_count": 4,
    "chord": CHORD,
    "twist": -8.0,
    "tip_speed": 200.0,
    "airfoil": {"lift_curve_slope": 5.73, "drag_coefficients": [0.01, 0.0, 0.0]},
}


async def test_issue3_bemt_example(client):
    r = await client.post("/v1/axial/bemt", json={"rotor": ROTOR, "collective": 6.0, "tip_loss": "none"})
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["ct"] == pytest.approx(0.003814, rel=3e-3)
    tip_speed, area = 200.0, math.pi * 64
    cpi = body["induced_power"] / (1.225 * area * tip_speed**3)
    assert cpi == pytest.approx(1.705e-4, rel=3e-3)
    assert body["figure_of_merit"] == pytest.approx(0.564, rel=3e-3)
    assert body["converged"] is True and body["residual"] < 1e-12


async def test_distribution_satisfies_momentum_with_f_equal_one(client):
    r = await client.post(
        "/v1/axial/bemt",
        json={"rotor": ROTOR, "collective": 8.0, "tip_loss": "none", "climb_rate": 5.0, "stations": 200},
    )
    body = r.json()
    d = body["distribution"]
    lam_c = 5.0 / 200.0
    dx = 1.0 / 200
    momentum = sum(4 * lam * (lam - lam_c) * x * dx for lam, x in zip(d["inflow_ratio"], d["x"], strict=True))
    assert momentum == pytest.approx(body["ct"], rel=1e-9)  # midpoint rule on both sides
    assert sum(g * dx for g in d["dct_dx"]) == pytest.approx(body["ct"], rel=1e-9)
    assert all(f == 1.0 for f in d["tip_loss_factor"])
    assert len(d["x"]) == len(d["stalled"]) == 200


async def test_ideal_twist_table_gives_uniform_inflow(client):
    theta_t = math.radians(6.0)
    xs = [0.2 + 0.8 * i / 199 for i in range(200)]
    rotor = dict(ROTOR, twist={"x": xs, "values": [math.degrees(theta_t / x) for x in xs]}, root_cutout=0.2)
    r = await client.post(
        "/v1/axial/bemt",
        json={"rotor": rotor, "collective": math.degrees(theta_t / 0.75), "tip_loss": "none", "stations": 40},
    )
    lam = (0.1 * 5.73 / 16) * (math.sqrt(1 + 32 * theta_t / (0.1 * 5.73)) - 1)  # Eq. (2.5.40)
    for value in r.json()["distribution"]["inflow_ratio"]:
        assert value == pytest.approx(lam, rel=1e-4)  # table interpolation of 1/x between 200 entries


async def test_prandtl_loss_lowers_thrust_and_raises_kappa(client):
    plain = (await client.post("/v1/axial/bemt", json={"rotor": ROTOR, "collective": 8.0, "tip_loss": "none"})).json()
    lossy = (await client.post("/v1/axial/bemt", json={"rotor": ROTOR, "collective": 8.0})).json()
    assert lossy["ct"] < plain["ct"]
    assert lossy["induced_power_factor"] > 1.0
    assert lossy["distribution"]["tip_loss_factor"][-1] < 0.8


async def test_trim_sweep_returns_targets_and_lists_of_lists(client):
    r = await client.post("/v1/axial/bemt", json={"rotor": ROTOR, "ct": [0.004, 0.006, 0.008], "stations": 30})
    body = r.json()
    assert body["ct"] == pytest.approx([0.004, 0.006, 0.008], rel=1e-9)
    assert len(body["distribution"]["inflow_ratio"]) == 3 and len(body["distribution"]["inflow_ratio"][0]) == 30
    assert body["collective"] == sorted(body["collective"])
    omitted = await client.post(
        "/v1/axial/bemt", json={"rotor": ROTOR, "ct": [0.004, 0.006], "include_distribution": False}
    )
    assert omitted.json()["distribution"] is None


async def test_bemt_thrust_target(client):
    r = await client.post("/v1/axial/bemt", json={"rotor": ROTOR, "thrust": 40_000, "atmosphere": {"density": 1.2}})
    assert r.json()["thrust"] == pytest.approx(40_000, rel=1e-9)


async def test_bemt_errors(client):
    assert_problem(await client.post("/v1/axial/bemt", json={"rotor": ROTOR, "ct": 0.09}), 422, "ct")
    assert_problem(
        await client.post("/v1/axial/bemt", json={"rotor": ROTOR, "collective": 6, "stations": 0}), 422, "stations"
    )
    assert_problem(
        await client.post("/v1/axial/bemt", json={"rotor": ROTOR, "collective": [6.0] * 5000, "stations": 500}),
        422,
        "stations",
    )
    assert_problem(
        await client.post("/v1/axial/bemt", json={"rotor": ROTOR, "collective": -6.0, "climb_rate": 2.0}),
        422,
        "collective",
    )
    assert_problem(
        await client.post("/v1/axial/bemt", json={"rotor": ROTOR, "collective": 6, "tip_loss": "betz"}), 422, "tip_loss"
    )


async def test_work_limit_counts_iterations_before_any_work(app, client):
    from service.config import Settings

    app.state.settings = Settings(max_work=1_000_000)
    r = await client.post(
        "/v1/axial/bemt",
        json={"rotor": ROTOR, "collective": [6.0] * 300, "stations": 50, "include_distribution": False},
    )
    body = assert_problem(r, 422, "stations")
    assert "iterations" in body["detail"]


# BEMT in descent (§2.6 with §2.5): with F = 1 and ideal twist the inflow is uniform, so the BEMT answer must equal the
# uniform-inflow descent analysis of /v1/axial/envelope's engine; here checked against windmill-brake momentum:
# every annulus satisfies dC_T = 4λ_i(|λ_c| − λ_i)x dx (Eq. 2.5.47 per annulus) when its local x ≤ −2.
async def test_bemt_in_deep_descent_obeys_windmill_brake_momentum(client):
    r = await client.post(
        "/v1/axial/bemt",
        json={"rotor": ROTOR, "collective": 2.0, "climb_rate": -60.0, "tip_loss": "none", "stations": 40},
    )
    assert r.status_code == 200, r.text
    body = r.json()
    d = body["distribution"]
    lam_c = -60.0 / 200.0
    dx = 1.0 / 40
    momentum = sum(
        4 * (lam - lam_c) * (abs(lam_c) - (lam - lam_c)) * x * dx
        for lam, x in zip(d["inflow_ratio"], d["x"], strict=True)
    )
    assert all(d["momentum_valid"]) and set(d["flight_state"]) == {"windmill_brake"}
    assert momentum == pytest.approx(body["ct"], rel=1e-8)
    assert body["flight_state"] == "windmill_brake" and body["figure_of_merit"] is None
    assert all(d["negative_inflow"])


async def test_bemt_descent_sweep_flags_vortex_ring(client):
    r = await client.post(
        "/v1/axial/bemt", json={"rotor": ROTOR, "collective": [6.0, 6.0], "climb_rate": [-5.0, 0.0], "stations": 20}
    )
    body = r.json()
    assert body["flight_state"][0] == "vortex_ring" and body["momentum_valid"][0] is False
    assert len(body["distribution"]["flight_state"]) == 2
    assert "descent" in body["models"]["inflow"]


async def test_bemt_autorotation_zero_torque_and_weight(client):
    rotor = dict(
        ROTOR, twist=0.0, airfoil={"lift_curve_slope": 5.73, "drag_coefficients": [0.01, 0.0, 0.0], "stall_angle": 14.0}
    )
    r = await client.post(
        "/v1/autorotation",
        json={"rotor": rotor, "weight": 60_000, "collective": [0.0, 3.0], "method": "bemt", "stations": 60},
    )
    assert r.status_code == 200, r.text
    body = r.json()
    for i in range(2):
        dx = 1.0 / 60
        assert abs(sum(g * dx for g in body["distribution"]["dcq_dx"][i])) < 1e-9  # C_Q = 0, the energy balance
        thrust = body["ct"][i] * 1.225 * math.pi * 64 * body["tip_speed"][i] ** 2
        assert thrust == pytest.approx(60_000, rel=1e-6)
    uniform = (
        await client.post("/v1/autorotation", json={"rotor": rotor, "weight": 60_000, "collective": [0.0, 3.0]})
    ).json()
    assert body["descent_rate"] == pytest.approx(uniform["descent_rate"], rel=0.03)  # local vs uniform inflow
