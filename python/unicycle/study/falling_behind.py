"""Falling behind (docs/concepts/progress.md): emergency stops of 2, 6 and 20 s (the wheels held
still, the Controller told with ``pause``), a slow zone and a start 5 s late, on the square path,
the figure-eight and stop and go, for the default with progress regulation, the default on the
clock and WPILib's LTV law on the clock. The metrics are the largest distance from the path (its
geometry, not the clock) from the event on, the time from the event's end until the robot is
back within 1 cm of the timed reference for good, and the timed RMS error as the study's.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Dict, List, Tuple

import numpy as np

from .. import _core
from ..references import figure_eight, square_path, stop_and_go
from ..result import simulate
from .report import _fmt

#: The robot of the scenarios: 100 Hz, 0.5 m/s and 2 rad/s.
LIMITS = dict(max_speed=0.5, max_yaw_rate=2.0)
PERIOD = 0.01
#: Back on schedule: within this of the timed reference [m], for good.
SCHEDULE_BAND = 0.01

#: The references: (make, when the event starts [s], how long a run lasts after it [s]).
REFERENCES: Dict[str, Tuple[Callable[[], object], float, float]] = {
    "square_path": (square_path, 20.0, 50.0),
    "figure_eight": (figure_eight, 20.0, 40.0),
    "stop_and_go": (stop_and_go, 6.0, 46.0),
}
STOPS = (2.0, 6.0, 20.0)
#: The slow zone: the speed limit at this share of the reference's top speed, for 20 s.
ZONE_SHARE = 0.5
ZONE_LENGTH = 20.0
LATE = 5.0


def _configs() -> Dict[str, object]:
    limits = _core.CommandLimits(**LIMITS)
    return {
        "default": _core.ControllerConfig(limits=limits, period=PERIOD),
        "default on the clock": _core.ControllerConfig(limits=limits, period=PERIOD,
                                                       progress=_core.ProgressRegulation.off()),
        "ltv": _core.ControllerConfig(limits=limits, period=PERIOD, law=_core.Law.LTV),
    }


@dataclass(frozen=True)
class Event:
    reference: str
    name: str
    start: float
    end: float  #: when the robot is free again [s]


def events() -> List[Tuple[Event, Dict[str, object]]]:
    """Every scenario: the event and the SampledSimulationConfig fields it sets."""
    out = []
    for name, (make, at, _) in REFERENCES.items():
        for length in STOPS:
            out.append((Event(name, f"stop {length:g} s", at, at + length), {"stops": [(at, length, True)]}))
        speeds = np.linalg.norm(make().evaluate_many(np.arange(0.0, 60.0, 0.05))["velocity"], axis=1)
        top = float(speeds.max())
        out.append((Event(name, "slow zone", at, at + ZONE_LENGTH),
                    {"speed_zones": [(at, at + ZONE_LENGTH, ZONE_SHARE * top)]}))
        out.append((Event(name, f"start {LATE:g} s late", LATE, LATE), {"start_time": LATE}))
    return out


def path_points(reference, duration: float) -> np.ndarray:
    """The reference's path sampled every 4 ms over [0, duration)."""
    return np.asarray(reference.evaluate_many(np.arange(0.0, duration, 0.004))["position"])


def distance_from_path(points: np.ndarray, positions: np.ndarray) -> float:
    """The largest distance of the positions from the sampled path."""
    from scipy.spatial import cKDTree

    return float(cKDTree(points).query(positions)[0].max())


def _start(reference) -> Tuple[List[float], float]:
    s = reference.evaluate(0.0)
    v = np.asarray(s.velocity)
    heading = float(s.heading) if s.has_heading else 0.0
    for t in np.arange(0.0, 20.0, 0.05):  # the way the reference first moves
        v = np.asarray(reference.evaluate(t).velocity)
        if np.linalg.norm(v) > 1e-6:
            heading = float(np.arctan2(v[1], v[0]))
            break
    return list(np.asarray(s.position)), heading


def run_one(event: Event, fields: Dict[str, object], controller: str) -> Dict[str, float]:
    make, _, after = REFERENCES[event.reference]
    reference = make()
    position, heading = _start(reference)
    duration = event.end + after - fields.get("start_time", 0.0)
    config = _core.SampledSimulationConfig(_configs()[controller], initial_position=position,
                                           initial_heading=heading, duration=duration, **fields)
    run = simulate(config, reference)
    off = distance_from_path(path_points(reference, event.end + after + 10.0), run.X[run.t >= event.start])
    error = np.linalg.norm(run.X - run.X_d, axis=1)
    outside = np.nonzero((error > SCHEDULE_BAND) & (run.t >= event.end))[0]
    rejoin = (run.t[outside[-1]] - event.end + PERIOD) if len(outside) else 0.0
    if len(outside) and outside[-1] == len(run.t) - 1:
        rejoin = float("inf")
    return {"off_path": off, "rejoin": float(rejoin), "rms": float(np.sqrt(np.mean(error ** 2)))}


def run_all() -> Dict[Tuple[str, str, str], Dict[str, float]]:
    """{(reference, event, controller): metrics} for every scenario and controller."""
    return {(e.reference, e.name, c): run_one(e, f, c) for e, f in events() for c in _configs()}


def table(results: Dict[Tuple[str, str, str], Dict[str, float]]) -> str:
    """The Markdown table of comparison.md's block ``falling_behind``."""
    controllers = list(_configs())
    head = "| reference | event | " + " | ".join(f"{c}: off path [mm] / rejoin [s] / RMS [mm]" for c in controllers)
    lines = [head + " |", "|---|---|" + "---:|" * len(controllers)]
    for e, _ in events():
        cells = []
        for c in controllers:
            m = results[(e.reference, e.name, c)]
            cells.append(f"{_fmt(m['off_path'] * 1e3)} / {_fmt(m['rejoin'])} / {_fmt(m['rms'] * 1e3)}")
        lines.append(f"| {e.reference} | {e.name} | " + " | ".join(cells) + " |")
    return "\n".join(lines)
