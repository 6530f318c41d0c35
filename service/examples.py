"""Example requests, one or more per endpoint: the OpenAPI document shows them (and the schema fuzzer replays
them), and ``python3 tasks.py examples`` renders them with the service's real answers into README.md
(tests/api/test_readme.py checks that the README still matches)."""

ROTOR = {
    "radius": 8.18,
    "blade_count": 4,
    "chord": 0.53,
    "twist": -8.0,
    "tip_speed": 213.0,
    "airfoil": {"lift_curve_slope": 5.73, "drag_coefficients": [0.0081, -0.0216, 0.4], "stall_angle": 12.0},
}
UNTWISTED = {**ROTOR, "twist": 0.0}
#: The forward-flight reference helicopter (docs/physics/forward-performance.md): σ = 0.08, C_d0 = 0.01.
HELICOPTER = {
    "weight": 33320,
    "main_rotor": {"radius": 5.5, "blade_count": 4, "chord": 0.3456, "tip_speed": 210.0,
                   "airfoil": {"drag_coefficients": [0.01, 0.0, 0.0]}},
    "flat_plate_area": 1.1,
    "tail_rotor_power_fraction": 0.07,
    "transmission_efficiency": 0.97,
    "available_power": 700000,
}
#: Its main rotor with twist and flap properties, and the trim geometry (docs/physics/trim.md, case T3).
FORWARD_ROTOR = {**HELICOPTER["main_rotor"], "twist": -8.0, "lock_number": 8}
TRIM_HELICOPTER = {**HELICOPTER, "main_rotor": FORWARD_ROTOR, "induced_power_factor": 1.15, "hub_height": 1.375,
                   "cg": {"forward": 0.055}, "tail_rotor": {"arm": 6.6, "height": 1.1}}

# A small C81 table in fixed columns (3 Mach numbers x 5 angles), as CAMRAD/RCAS write them.
C81_TEXT = f"{'EXAMPLE 0012-LIKE':<30}030503050305\n" + "".join(
    "       "
    + "".join(f"{m:7.3f}" for m in (0.0, 0.4, 0.7))
    + "\n"
    + "".join(f"{alpha:7.1f}" + "".join(f"{value:7.4f}" for value in row) + "\n" for alpha, row in table)
    for table in (
        [
            (-10, (-0.95, -1.03, -1.18)),
            (-5, (-0.5, -0.545, -0.63)),
            (0, (0, 0, 0)),
            (5, (0.5, 0.545, 0.63)),
            (10, (0.95, 1.03, 1.18)),
        ],
        [
            (-10, (0.02, 0.021, 0.026)),
            (-5, (0.011, 0.0115, 0.013)),
            (0, (0.008, 0.0082, 0.009)),
            (5, (0.011, 0.0115, 0.013)),
            (10, (0.02, 0.021, 0.026)),
        ],
        [
            (-10, (0.01, 0.011, 0.012)),
            (-5, (0.005, 0.0055, 0.006)),
            (0, (0, 0, 0)),
            (5, (-0.005, -0.0055, -0.006)),
            (10, (-0.01, -0.011, -0.012)),
        ],
    )
)

EXAMPLES = [
    (
        "POST",
        "/v1/axial/momentum",
        {
            "thrust": 71172,
            "radius": 8.18,
            "climb_rate": [5.0, 0.0, -12.0, -30.0],
            "omega": 26.0,
            "atmosphere": {"density": 1.225},
        },
    ),
    ("POST", "/v1/axial/blade-element", {"rotor": ROTOR, "thrust": 71172, "tip_loss": "betz"}),
    (
        "POST",
        "/v1/axial/blade-element",
        {"rotor": ROTOR, "collective": [6.0, 8.0], "atmosphere": {"altitude": 1500, "temperature_offset": 10}},
    ),
    ("POST", "/v1/axial/bemt", {"rotor": ROTOR, "collective": 7.0, "stations": 8, "station_spacing": "cosine"}),
    ("POST", "/v1/axial/climb", {"weight": 71172, "radius": 8.18, "excess_power": [20000, 200000]}),
    ("POST", "/v1/ground-effect", {"radius": 8.18, "height": [4.09, 8.18, 16.36], "model": "cheeseman_bennett"}),
    (
        "POST",
        "/v1/design/optimum-hover-rotor",
        {"blade_count": 4, "radius": 8.18, "tip_speed": 213.0, "thrust": 71172, "stations": 6},
    ),
    ("GET", "/v1/axial/induced-velocity-curve?model=young&points=8", None),
    ("POST", "/v1/airfoils/parse", {"c81": C81_TEXT}),
    ("POST", "/v1/descent/partial-power", {"rotor": ROTOR, "weight": 71172, "power": 400000}),
    ("POST", "/v1/autorotation", {"rotor": UNTWISTED, "weight": 71172, "collective": 2.0}),
    (
        "POST",
        "/v1/autorotation",
        {"rotor": UNTWISTED, "weight": "16000 lbf", "collective": 2.0, "method": "bemt", "stations": 6},
    ),
    (
        "POST",
        "/v1/axial/bemt?units=us",
        {
            "rotor": {**ROTOR, "radius": "26.8 ft", "chord": "1.74 ft", "tip_speed": "700 ft/s"},
            "collective": 6.0,
            "climb_rate": "-1500 ft/min",
            "stations": 5,
        },
    ),
    ("POST", "/v1/axial/envelope", {"rotor": ROTOR, "weight": 71172, "climb_rate": [-40, -20, 0, 10]}),
    (
        "POST",
        "/v1/forward/inflow",
        {"ct": 0.008, "advance_ratio": [0.05, 0.1, 0.2, 0.3], "disk_angle": -5.0, "inflow_model": "drees"},
    ),
    ("POST", "/v1/forward/power?units=us", {"helicopter": HELICOPTER, "speed": ["0 kt", "40 kt", "80 kt", "120 kt"]}),
    ("POST", "/v1/forward/performance", {"helicopter": HELICOPTER, "atmosphere": {"altitude": 1000}}),
    (
        "POST",
        "/v1/forward/rotor",
        {"rotor": FORWARD_ROTOR, "advance_ratio": 0.19, "shaft_angle": 1.9, "collective": 7.6, "theta_1c": 0.4,
         "theta_1s": -3.6, "induced_power_factor": 1.15},
    ),
    ("POST", "/v1/trim", {"helicopter": TRIM_HELICOPTER, "speed": [20, 40, 60]}),
    (
        "POST",
        "/v1/dynamics/flap",
        {"rotor": {**ROTOR, "lock_number": 8.0, "flap_frequency": 1.07, "pitch_flap_coupling": 15.0},
         "collective": 8.0, "theta_1s": -2.0, "ct": 0.006},
    ),
    ("POST", "/v1/stability/flap-floquet", {"lock_number": 8.0, "advance_ratio": [0.3, 1.4, 2.0]}),
    (
        "POST",
        "/v1/stability/pitch-flap",
        {"lock_number": 8.0, "chord_ratio": 0.06, "radius_of_gyration": 0.25, "center_of_gravity_offset": 0.1,
         "torsion_frequency": 4.0},
    ),
    (
        "POST",
        "/v1/stability/typical-section",
        {"elastic_axis": -0.2, "static_unbalance": 0.1, "mass_ratio": 20, "radius_of_gyration_squared": 0.24,
         "frequency_ratio": 0.4, "max_reduced_speed": 3.5, "speed_step": 0.5, "semichord": 0.5,
         "pitch_frequency": "600 rpm"},
    ),
    (
        "POST",
        "/v1/stability/flap-lag",
        {"lock_number": 5.0, "solidity": 0.05, "flap_frequency": 1.15, "structural_coupling": 0.0,
         "lag_frequency": [1.0, 1.2, 1.6], "collective": 17.2, "find_boundary": True},
    ),
]


def add_to_openapi(spec: dict) -> dict:
    """Attach each example body to its operation's request body (OpenAPI media-type ``examples``)."""
    for index, (method, path, body) in enumerate(EXAMPLES):
        if body is None:
            continue
        operation = spec["paths"][path.split("?")[0]][method.lower()]
        media = operation["requestBody"]["content"]["application/json"]
        media.setdefault("examples", {})[f"example_{index}"] = {"value": body}
    return spec
