"""Pictures (service/plots/): every analysis with a plot answers SVG whose axis labels carry units, the same
request gives the same SVG bytes, PNG is a PNG, and no pyplot state is involved."""

from __future__ import annotations

import sys
import xml.etree.ElementTree as ElementTree

import numpy as np
import pytest

from service.config import Settings
from service.examples import FORWARD_ROTOR, HELICOPTER, ROTOR, TRIM_HELICOPTER, UNTWISTED
from service.plots import MODULES, SVG
from service.plots.autorotation import regions
from service.plots.forward_rotor import flapping

from .conftest import assert_problem

pytestmark = pytest.mark.anyio

SVG_TEXT = "{http://www.w3.org/2000/svg}text"
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"

#: One request per plotted path, and texts its picture must show (axis labels with their units first).
CASES = {
    "/v1/forward/power": ({"helicopter": HELICOPTER, "speed": [0, 20, 40, 60, 80]},
                          ["Airspeed V [m/s]", "Power [kW]", "induced power", "parasite power", "best endurance"]),
    "/v1/forward/performance": ({"helicopter": HELICOPTER}, ["Airspeed V [m/s]", "Power [kW]", "best range"]),
    "/v1/axial/bemt": ({"rotor": ROTOR, "collective": [6.0, 8.0], "stations": 8},
                       ["Radial station x = r/R [-]", "Angle of attack α [deg]", "Thrust gradient dC_T/dx [-]"]),
    "/v1/axial/momentum": ({"thrust": 71172, "radius": 8.18, "climb_rate": [5.0, 0.0, -12.0, -30.0]},
                           ["Climb velocity ratio V_c/v_h [-]", "Induced velocity ratio v/v_h [-]", "vortex ring",
                            "this request's points"]),
    "/v1/axial/induced-velocity-curve": (None, ["Climb velocity ratio V_c/v_h [-]", "windmill brake"]),
    "/v1/autorotation": ({"rotor": UNTWISTED, "weight": 71172, "collective": [0.0, 2.0], "method": "bemt",
                          "stations": 8},
                         ["Radial station x = r/R [-]", "Torque gradient dC_Q/dx [-]", "driving region",
                          "driven region"]),
    "/v1/forward/rotor": ({"rotor": FORWARD_ROTOR, "advance_ratio": 0.3, "shaft_angle": 2.0, "collective": 8.0,
                           "theta_1c": 0.4, "theta_1s": -4.0, "method": "numerical", "include_maps": True},
                          ["Azimuth ψ [deg] (0 downwind)", "Flapping β [deg]", "Angle of attack α [deg]",
                           "Mach number M [-]"]),
    "/v1/trim": ({"helicopter": TRIM_HELICOPTER, "speed": [20, 40, 60]},
                 ["Airspeed V [m/s]", "Control angle [deg]", "longitudinal cyclic θ₁s"]),
    "/v1/stability/flap-floquet": ({"lock_number": 8.0, "advance_ratio": [0.5, 1.5, 2.5]},
                                   ["Advance ratio μ [-]", "Growth rate Re s [per rev]", "stability boundary"]),
    "/v1/stability/pitch-flap": ({"lock_number": 8.0, "chord_ratio": 0.06, "radius_of_gyration": 0.25,
                                  "center_of_gravity_offset": 0.1, "torsion_frequency": [3.0, 4.0, 6.0]},
                                 ["Torsion frequency ν_θ [per rev]", "Frequency Im s [per rev]", "flutter ν_θ"]),
    "/v1/stability/typical-section": ({"elastic_axis": -0.2, "static_unbalance": 0.1, "mass_ratio": 20,
                                       "radius_of_gyration_squared": 0.24, "frequency_ratio": 0.4,
                                       "max_reduced_speed": 3.5, "speed_step": 0.5, "semichord": 0.5,
                                       "pitch_frequency": "600 rpm"},
                                      ["Airspeed U [m/s]", "Frequency ratio ω/ω_α [-]", "flutter"]),
    "/v1/stability/flap-lag": ({"lock_number": 5.0, "solidity": 0.05, "flap_frequency": 1.15,
                                "structural_coupling": 0.0, "lag_frequency": [1.0, 1.2, 1.6], "collective": 17.2},
                               ["Lag frequency ν_ζ [per rev]", "Growth rate Re s [per rev]", "lag mode"]),
}


@pytest.fixture
def settings() -> Settings:
    """Every request answered in process (no worker pool to start for the heavier analyses)."""
    return Settings(inline_work=10**12, log_level="WARNING")


async def picture(client, path: str, media_type: str = SVG, params: dict | None = None):
    body = CASES[path][0]
    return await client.request("POST" if body else "GET", path, json=body, params=params,
                                headers={"accept": media_type})


def texts(svg: bytes) -> list[str]:
    return ["".join(element.itertext()) for element in ElementTree.fromstring(svg).iter(SVG_TEXT)]


def test_every_plotted_path_has_a_case():
    assert CASES.keys() == MODULES.keys()


@pytest.mark.parametrize("path", sorted(CASES))
async def test_svg_shows_labelled_axes(client, path):
    response = await picture(client, path)
    assert response.status_code == 200, response.text
    assert response.headers["content-type"] == "image/svg+xml"
    shown = texts(response.content)
    for text in CASES[path][1]:
        assert any(text in item for item in shown), (text, shown)
    assert "matplotlib.pyplot" not in sys.modules


async def test_axis_units_follow_the_unit_system(client):
    shown = texts((await picture(client, "/v1/forward/power", params={"units": "us"})).content)
    assert "Airspeed V [kt]" in shown and "Power [hp]" in shown


@pytest.mark.parametrize("path", ["/v1/axial/momentum"])  # with a companion request
async def test_the_same_request_gives_the_same_svg_bytes(client, path):
    first, second = await picture(client, path), await picture(client, path)
    assert first.status_code == 200
    assert first.content == second.content


async def test_png_is_a_png(client):
    response = await picture(client, "/v1/axial/induced-velocity-curve", "image/png")
    assert response.status_code == 200
    assert response.headers["content-type"] == "image/png"
    assert response.content.startswith(PNG_SIGNATURE)


async def test_a_picture_that_needs_a_left_out_block_is_a_422_naming_its_option(client):
    body = {"rotor": ROTOR, "collective": 8.0, "include_distribution": False}
    response = await client.post("/v1/axial/bemt", json=body, headers={"accept": SVG})
    assert_problem(response, 422, "include_distribution")


async def test_autorotation_regions_are_the_answers_fractions(client):
    body = CASES["/v1/autorotation"][0]
    answer = (await client.post("/v1/autorotation", json=body)).json()
    for point in range(2):
        cut = regions(answer["stall_station"][point], answer["equilibrium_station"][point])
        assert cut["stall"][1] == pytest.approx(answer["stalled_fraction"][point], abs=1e-12)
        assert cut["driving"][1] == pytest.approx(answer["driving_fraction"][point], abs=1e-12)
        assert cut["driven"][1] == pytest.approx(answer["driven_fraction"][point], abs=1e-12)


def test_flapping_series_by_hand():
    # β = 2 + 1 cos ψ + 0.5 sin ψ + 0.25 cos 2ψ, evaluated by hand at ψ = 0, 90, 180 and 270 deg.
    beta = flapping([2.0, 1.0, 0.5, 0.25, 0.0], np.array([0.0, 90.0, 180.0, 270.0]))
    np.testing.assert_allclose(beta, [3.25, 2.25, 1.25, 1.25], atol=1e-12)
