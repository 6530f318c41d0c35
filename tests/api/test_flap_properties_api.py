"""The rotor block's flap properties on every endpoint that reads them: POST /v1/forward/rotor, /v1/trim and
/v1/dynamics/flap (notes §3.1–3.5; docs/physics/flap-dynamics.md §1).

Sources, computed by hand here rather than by the code under test:
- a uniform blade of mass m per length from the hinge eR to the tip: I_b = ∫m(r − eR)²dr = mR³(1 − e)³/3 (F1);
- γ = ρacR⁴/I_b (F3), c = σπR/b for the constant-chord blade (c(0.75R) and the thrust-weighted chord coincide);
- ν_β² = 1 + 3e/(2(1 − e)) + K_β/(I_bΩ²) (F2); the page's value ν_β² = 1.278947 at e = 0.05, K_β/(I_bΩ²) = 0.2;
- second route: the same request with the hand-computed lock_number and flap_frequency answers the same flapping.
Tolerances: 1e-12 relative for the closed forms, half a unit of the page's last digit for its value.
"""

import math

import pytest

from tests.api.conftest import assert_problem

pytestmark = pytest.mark.anyio

RHO, RADIUS, BLADES, SIGMA, A, TIP_SPEED = 1.225, 5.0, 4, 0.08, 5.73, 200.0
CHORD = SIGMA * math.pi * RADIUS / BLADES
OMEGA = TIP_SPEED / RADIUS
MASS, OFFSET = 12.0, 0.05  # kg/m, e
ROTOR = {"radius": RADIUS, "blade_count": BLADES, "chord": CHORD, "twist": -8.0, "tip_speed": TIP_SPEED,
         "airfoil": {"lift_curve_slope": A, "drag_coefficients": [0.01, 0.0, 0.0]}}
#: I_b = mR³(1 − e)³/3 = 12 × 125 × 0.857375/3 [kg m²], and γ = ρacR⁴/I_b.
INERTIA = MASS * RADIUS**3 * (1 - OFFSET) ** 3 / 3
LOCK = RHO * A * CHORD * RADIUS**4 / INERTIA
#: The page's spring: K_β/(I_bΩ²) = 0.2 at e = 0.05 gives ν_β² = 1.278947.
SPRING_NU2 = 1.278947


def forward(rotor):
    return "/v1/forward/rotor", {"rotor": rotor, "atmosphere": {"density": RHO}, "advance_ratio": 0.25,
                                 "inflow_ratio": 0.04, "collective": 6.0, "theta_1c": 1.0, "theta_1s": -4.0}


def trim(rotor):
    helicopter = {"weight": 33320.0, "main_rotor": rotor, "flat_plate_area": 1.1, "induced_power_factor": 1.15,
                  "hub_height": 1.25}
    return "/v1/trim", {"helicopter": helicopter, "atmosphere": {"density": RHO}, "speed": 40.0}


def dynamics(rotor):
    return "/v1/dynamics/flap", {"rotor": rotor, "atmosphere": {"density": RHO}, "collective": 8.0,
                                 "theta_1s": -2.0, "inflow_ratio": 0.05}


ENDPOINTS = {"forward": (forward, "rotor"), "trim": (trim, "helicopter.main_rotor"), "dynamics": (dynamics, "rotor")}


async def answer(client, endpoint, rotor) -> dict:
    path, body = ENDPOINTS[endpoint][0](rotor)
    response = await client.post(path, json=body)
    assert response.status_code == 200, response.text
    return response.json()


@pytest.mark.parametrize("endpoint", ENDPOINTS)
async def test_blade_mass_per_length_gives_the_uniform_blade_lock_number(client, endpoint):
    body = await answer(client, endpoint, {**ROTOR, "blade_mass_per_length": MASS, "hinge_offset": OFFSET})
    assert body["lock_number"] == pytest.approx(LOCK, rel=1e-12)
    assert body["flap_frequency"] ** 2 == pytest.approx(1 + 1.5 * OFFSET / (1 - OFFSET), rel=1e-12)
    if endpoint == "dynamics":
        assert body["flap_inertia"] == pytest.approx(INERTIA, rel=1e-12)


@pytest.mark.parametrize("endpoint", ENDPOINTS)
@pytest.mark.parametrize("inertia_from", ["blade_mass_per_length", "flap_inertia", "lock_number"])
async def test_flap_spring_gives_the_page_flap_frequency(client, endpoint, inertia_from):
    given = {"blade_mass_per_length": MASS, "flap_inertia": INERTIA, "lock_number": LOCK}[inertia_from]
    spring = 0.2 * INERTIA * OMEGA**2  # K_β = 0.2 I_bΩ² [N m/rad]
    body = await answer(client, endpoint, {**ROTOR, inertia_from: given, "flap_spring": spring,
                                           "hinge_offset": OFFSET})
    assert body["flap_frequency"] ** 2 == pytest.approx(SPRING_NU2, abs=5e-7)
    assert body["lock_number"] == pytest.approx(LOCK, rel=1e-12)


@pytest.mark.parametrize("endpoint", ENDPOINTS)
async def test_a_spring_without_an_offset_is_a_central_spring(client, endpoint):
    spring = 0.15 * (MASS * RADIUS**3 / 3) * OMEGA**2  # e = 0: I_b = mR³/3, ν_β² = 1 + 0.15
    body = await answer(client, endpoint, {**ROTOR, "blade_mass_per_length": MASS, "flap_spring": spring})
    assert body["flap_frequency"] ** 2 == pytest.approx(1.15, rel=1e-12)


@pytest.mark.parametrize("endpoint", ["forward", "dynamics"])
async def test_the_same_flapping_as_the_hand_computed_lock_number_and_frequency(client, endpoint):
    spring = 0.2 * INERTIA * OMEGA**2
    derived = await answer(client, endpoint, {**ROTOR, "blade_mass_per_length": MASS, "flap_spring": spring,
                                              "hinge_offset": OFFSET})
    nu = math.sqrt(1 + 1.5 * OFFSET / (1 - OFFSET) + 0.2)
    if endpoint == "forward":  # forward flight models the hinge at the centre: ν_β alone carries the offset
        given = {**ROTOR, "lock_number": LOCK, "flap_frequency": nu}
    else:  # the hover analysis keeps e in its coefficients: the same spring with I_b = ρacR⁴/γ from the given γ
        given = {**ROTOR, "lock_number": LOCK, "hinge_offset": OFFSET, "flap_spring": spring}
    direct = await answer(client, endpoint, given)
    for name in ("beta_0", "beta_1c", "beta_1s", "cmx", "cmy"):
        assert derived[name] == pytest.approx(direct[name], rel=1e-12, abs=1e-15), name


@pytest.mark.parametrize("endpoint", ENDPOINTS)
@pytest.mark.parametrize("pair", [("lock_number", "blade_mass_per_length"), ("flap_inertia", "blade_mass_per_length"),
                                  ("flap_frequency", "flap_spring")])
async def test_contradictory_flap_properties_are_a_422(client, endpoint, pair):
    values = {"lock_number": 8.0, "flap_inertia": 400.0, "blade_mass_per_length": MASS, "flap_frequency": 1.05,
              "flap_spring": 1e5}
    base = ROTOR if "lock_number" in pair or "flap_inertia" in pair else {**ROTOR, "lock_number": 8.0}
    rotor = base | {name: values[name] for name in pair}
    make, block = ENDPOINTS[endpoint]
    path, body = make(rotor)
    problem = assert_problem(await client.post(path, json=body), 422, block)
    assert f"give {pair[0]} or {pair[1]}, not both" in problem["detail"]


async def test_a_spring_needs_the_rotor_speed(client):
    rotor = {k: v for k, v in ROTOR.items() if k != "tip_speed"} | {"lock_number": 8.0, "flap_spring": 1e5}
    path, body = dynamics(rotor)
    problem = assert_problem(await client.post(path, json=body), 422, "rotor.flap_spring")
    assert "omega" in problem["detail"]


@pytest.mark.parametrize("endpoint", ENDPOINTS)
async def test_a_lock_number_is_needed(client, endpoint):
    make, block = ENDPOINTS[endpoint]
    path, body = make({**ROTOR, "flap_spring": 1e5})
    assert_problem(await client.post(path, json=body), 422, f"{block}.lock_number")


async def test_the_axial_analyses_name_the_flap_properties_they_ignore(client):
    rotor = {**ROTOR, "blade_mass_per_length": MASS, "flap_spring": 1e5, "hinge_offset": OFFSET}
    response = await client.post("/v1/axial/blade-element", json={"rotor": rotor, "collective": 6.0})
    assert response.status_code == 200, response.text
    warnings = response.json()["warnings"]
    for name in ("blade_mass_per_length", "flap_spring", "hinge_offset"):
        assert f"rotor.{name} is ignored: it is used by the forward-flight and dynamics analyses only" in warnings


async def test_the_reference_chord_of_the_lock_number(client):
    # c(x) = 0.3 m to x = 0.5, then linear to 0.2 m at the tip: c(0.75R) = 0.25 m, while the thrust-weighted chord
    # 3∫c x² dx = 3(0.3/24 + 0.4 × 0.875/3 − 0.2 × 0.9375/4) = 0.246875 m (the solidity's 32-point Gauss rule
    # integrates the kink at x = 0.5 to about 1e-5)
    table = {**ROTOR, "chord": {"x": [0.0, 0.5, 1.0], "values": [0.3, 0.3, 0.2]}, "flap_inertia": INERTIA}
    constant = RHO * A * RADIUS**4 / INERTIA  # γ/c [1/m]
    numerical = {**forward(table)[1], "method": "numerical"}
    response = await client.post("/v1/forward/rotor", json=numerical)
    assert response.status_code == 200, response.text
    assert response.json()["lock_number"] == pytest.approx(constant * 0.246875, rel=1e-4)
    hover = await answer(client, "dynamics", table)
    assert hover["lock_number"] == pytest.approx(constant * 0.25, rel=1e-12)
