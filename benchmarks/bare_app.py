"""Baseline for the service benchmark: a bare FastAPI endpoint doing no physics, with FastAPI's default request
handling, the same request body as the service's single-point blade-element request and a response of the same
shape and size (about 1.5 kB: 22 numbers, a nested atmosphere block, the models, warnings and units maps).
Serve with ``uvicorn benchmarks.bare_app:app``, or as the service is served (uvloop, httptools, the same connection
settings: ``python -m benchmarks.bare_app PORT``, for benchmarks/load_test.py)."""

from fastapi import FastAPI
from pydantic import BaseModel

app = FastAPI()

NAMES = ("collective", "climb_rate", "ct", "cq", "cp", "ct_over_sigma", "mean_lift_coefficient",
         "mean_angle_of_attack", "profile_drag_coefficient", "inflow_ratio", "induced_velocity", "tip_loss_factor",
         "thrust", "torque", "power", "induced_power", "climb_power", "profile_power", "figure_of_merit", "solidity",
         "omega", "tip_speed")
MODELS = {
    "inflow": "uniform, closed by momentum theory (notes Eq. 2.2.23, 2.3.33)",
    "tip_loss": "no tip loss, B = 1",
    "lift": "linear, C_l = a alpha (notes Eq. 2.1.4)",
    "profile_drag": "C_d0 polynomial at the mean angle of attack 6 C_T/(sigma a) (notes Eq. 2.2.27)",
}
UNITS = {name: "unit" for name in NAMES[:12]} | {f"atmosphere.{n}": "unit" for n in ("density", "temperature",
                                                                                      "pressure", "speed_of_sound",
                                                                                      "density_altitude")}


class Rotor(BaseModel):
    radius: float
    blade_count: int
    chord: float
    twist: float = 0.0
    tip_speed: float | None = None


class Body(BaseModel):
    rotor: Rotor
    collective: float | list[float]


class Atmosphere(BaseModel):
    density: float
    temperature: float
    pressure: float
    speed_of_sound: float
    density_altitude: float


class Out(BaseModel):
    models: dict[str, str]
    warnings: list[str]
    atmosphere: Atmosphere
    units: dict[str, str]
    values: dict[str, float]


@app.post("/echo", response_model=Out)
async def echo(body: Body) -> Out:
    scale = body.rotor.radius
    return Out(models=MODELS, warnings=[], units=UNITS,
               atmosphere=Atmosphere(density=1.225, temperature=288.15, pressure=101325.0, speed_of_sound=340.294,
                                     density_altitude=0.000154113532512968 * scale),
               values={name: scale * (i + 0.123456789012345) for i, name in enumerate(NAMES)})


if __name__ == "__main__":
    import sys

    import uvicorn

    from service.config import Settings
    from service.server import uvicorn_config

    uvicorn.Server(uvicorn_config(Settings(port=int(sys.argv[1]), log_level="WARNING"), app)).run()
