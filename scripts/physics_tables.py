"""Prints the tables of docs/real-robots.md "On a physics-simulated robot", from fresh runs of
examples/mujoco_robot.py: the circle's settled error on a flat and a tilted floor, and each
controller's passage over the wet and the icy tile.

    .venv/bin/python scripts/physics_tables.py
"""

import importlib.util
import math
import sys
from pathlib import Path

import numpy as np
import unicycle as uc
from unicycle.study.falling_behind import distance_from_path

ROOT = Path(__file__).resolve().parents[1]
spec = importlib.util.spec_from_file_location("mujoco_robot", ROOT / "examples" / "mujoco_robot.py")
robot = importlib.util.module_from_spec(spec)
sys.modules["mujoco_robot"] = robot  # its dataclasses look their module up
spec.loader.exec_module(robot)


def configured(config=None, **fields):
    """`config` (the default) within the robot's limits, with `fields` set."""
    config = config or uc.ControllerConfig()
    config.limits = uc.CommandLimits(**robot.LIMITS)
    for name, value in fields.items():
        setattr(config, name, value)
    return config


def lag_estimated():
    model = uc.ControllerConfig().estimator_model
    model.yaw_lag = False
    model.actuator_lag = True
    return configured(estimator_model=model)


def never_backing_out():
    traction = uc.TractionMonitoring()
    traction.back_out_after = math.inf
    return configured(traction=traction)


CIRCLE_ROWS = (
    ("`ControllerConfig()` (the default)", configured),
    ("the default, the lag from the translation alone", lag_estimated),
    ("the default with the paper's estimator and its gains",
     lambda: configured(estimator_model=uc.EstimatorModel.paper(), estimator=uc.EstimatorGains.paper())),
    ("`ControllerConfig.paper()`", lambda: configured(uc.ControllerConfig.paper())),
)
TILE_ROWS = (
    ("the default", configured),
    ("the default, never backing out", never_backing_out),
    ("the default, monitoring off", lambda: configured(traction=uc.TractionMonitoring.off())),
    ("`ControllerConfig.paper()`", lambda: configured(uc.ControllerConfig.paper())),
)


def millimetres(metres: float) -> str:
    mm = 1e3 * metres
    return f"{mm:#.3g}".rstrip(".") + " mm" if mm < 1000 else f"{metres:.2g} m"


def circle_table() -> str:
    s = robot.scenarios()["slope_circle"]
    lines = ["| controller | flat | 3° | 6° |", "|---|---:|---:|---:|"]
    for title, make in CIRCLE_ROWS:
        cells = [robot.run(s.reference, s.duration, tilt, config=make(), start=s.start).rms_error(s.settle_after)
                 for tilt in (0.0, 3.0, 6.0)]
        lines.append(f"| {title} | " + " | ".join(millimetres(c) for c in cells) + " |")
    return "\n".join(lines)


def tile_row(name: str, config) -> list:
    """On the tile, back within 5 cm after leaving it, largest distance from the path, final
    error, traction lost: the cells of one row."""
    s = robot.scenarios()[name]
    run = robot.run_scenario(name, config)
    path = np.asarray(s.reference.evaluate_many(np.arange(s.reference.start_time, s.reference.end_time, 0.01))["position"])
    final = millimetres(run.error[-1])
    lost = f"{run.traction_lost.mean() * s.duration:.1f} s" if config.traction.enabled else "—"
    if run.on_patch[-1]:
        return ["stays on it", "—", "—", final, lost]
    enter, leave = run.patch_times()
    back = run.back_within(0.05, leave)
    farthest = distance_from_path(path, run.position)
    return [f"{leave - enter:.1f} s", f"{back - leave:.1f} s" if math.isfinite(back) else "never", millimetres(farthest),
            final, lost]


def tile_table() -> str:
    lines = ["| tile | controller | on the tile | back within 5 cm of the reference after leaving it | "
             "largest distance from the path | final error | traction lost |",
             "|---|---|---:|---:|---:|---:|---:|"]
    for name, tile in (("wet_tile", "wet (μ = 0.15)"), ("icy_tile", "icy (μ = 0.05)")):
        for i, (title, make) in enumerate(TILE_ROWS):
            lines.append(f"| {tile if i == 0 else ''} | {title} | " + " | ".join(tile_row(name, make())) + " |")
    return "\n".join(lines)


if __name__ == "__main__":
    print(circle_table(), end="\n\n")
    print(tile_table())
