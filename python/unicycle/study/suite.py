"""The study's suite: its scenarios (``Case``), disturbances, robot conditions and controllers,
and the configuration of one run. Every law runs in the same sampled-data ``Controller`` (same
period, estimator, limits, delay line and noise), so that a row of the table changes the law
alone."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path
from typing import Callable, Dict, Optional, Tuple

from .. import _core, scenario_file
from ..references import back_and_forth, figure_eight, square_path, stop_and_go

#: The control period of every run of the study [s].
PERIOD = 0.01

@dataclasses.dataclass(frozen=True)
class Case:
    """A reference, where the robot starts, how long it runs, and when its transient is over."""
    name: str
    title: str
    make_reference: Callable[[], object]
    duration: float
    initial_position: Tuple[float, float]
    initial_heading: float  #: [rad]
    settle_after: float     #: start of the settled window [s]
    #: disturbances of its own (a scenario file's); None: the suite's
    disturbances: Optional[Dict[str, object]] = None
    #: gains of the paper's law (a scenario file's); None: the paper's
    gains: Optional[Tuple[object, object]] = None

    def reference(self):
        return self.make_reference()

SUITE: Dict[str, Case] = {c.name: c for c in (
    Case("circle", "Circle, r = 1.5 m, 0.3 m/s", lambda: _core.circle([0.0, 0.0], 1.5, 0.2),
         60.0, (1.0, -0.3), math.radians(30.0), 30.0),
    Case("figure_eight", "Figure-eight, 3 m × 1.5 m, 40 s a lap", figure_eight,
         80.0, (-0.3, 0.2), 0.0, 40.0),
    Case("square", "The paper's square (Table 1)", lambda: _core.square(0.15),
         120.0, (0.0, 0.0), math.radians(60.0), 20.0),
    Case("square_path", "The paper's square as a path: corners turned within 5 cm, timed under 0.15 m/s, "
         "0.1 m/s², 0.05 m/s² centripetal", square_path, 140.0, (0.0, 0.0), math.radians(60.0), 20.0),
    Case("parabola", "The paper's parabola (Table 2)", lambda: _core.parabola(0.05, 0.001),
         100.0, (0.0, 0.0), math.radians(60.0), 40.0),
    Case("back_and_forth", "Back and forth, ±1 m, reversing every 10 s", back_and_forth,
         60.0, (0.0, 0.3), 0.0, 20.0),
    Case("stop_and_go", "Stop and go: four moves, 4 s pauses", stop_and_go,
         52.0, (-0.1, -0.1), math.radians(20.0), 20.0),
    Case("heading_+179", "Line at 0.3 m/s, starting at +179° heading error",
         lambda: _core.line([0.0, 0.0], [0.3, 0.0], 60.0), 40.0, (0.0, 0.0), math.radians(179.0), 20.0),
    Case("heading_-179", "Line at 0.3 m/s, starting at −179° heading error",
         lambda: _core.line([0.0, 0.0], [0.3, 0.0], 60.0), 40.0, (0.0, 0.0), math.radians(-179.0), 20.0),
)}

#: Disturbances: none, the paper's speed-proportional slip, a constant drift (a current, a
#: slope), a slowly varying one (a drift whose direction turns once in about two minutes), and
#: the drive's errors: a right wheel 3 % larger than the controller's model, and a servo pair
#: that delivers 5 % less yaw rate than commanded (a track 5 % wider) with a 50 ms lag.
#: Each is a [disturbance] table of a scenario file, so that the study and the files share one
#: vocabulary of disturbance types and parameters.
DISTURBANCE_TABLES: Dict[str, Dict[str, object]] = {
    "none": {"type": "none"},
    "slip": {"type": "slip", "delta_x": 0.1, "delta_y": 0.1},  # the paper's
    "constant": {"type": "constant", "delta": [0.03, -0.02]},
    "drift": {"type": "drift", "delta": [0.03, 0.0], "rate": 0.05},
    "wheel_radius": {"type": "none", "actuators": {"right_radius_scale": 1.03}},
    "servo": {"type": "none", "actuators": {"track_scale": 1.0 / 0.95, "wheel_lag": 0.05}},
}
DISTURBANCES: Dict[str, Callable[[], object]] = {
    name: (lambda table=table: scenario_file.build_disturbance(table)) for name, table in DISTURBANCE_TABLES.items()
}

LIMITS = dict(max_speed=0.5, max_yaw_rate=1.0, max_acceleration=1.0, max_yaw_acceleration=3.0)

NOISE = dict(position_noise=0.005, heading_noise=0.01)

#: Robot conditions: ideal, actuator limits, measurement noise, a one-sample input delay, all three.
CONDITIONS: Dict[str, Dict[str, object]] = {
    "ideal": {},
    "limited": {"limits": LIMITS},
    "noisy": {"noise": NOISE},
    "delayed": {"input_delay": 1},
    "real": {"limits": LIMITS, "noise": NOISE, "input_delay": 1},
}

@dataclasses.dataclass(frozen=True)
class ControllerSpec:
    name: str
    title: str
    law: object
    mode: object = _core.HeadingMode.BIDIRECTIONAL
    #: which disturbances its estimator models; None: the paper's estimator
    estimator_model: object = None
    #: the law evaluated at the middle of its command's hold (``ControllerConfig.predict_hold``)
    predict_hold: bool = False
    #: the Controller as a user gets it without choosing (``ControllerConfig()``: direction of
    #: travel, ``TrackerGains.robot()``, the estimates beyond the paper's, the yaw-rate filter);
    #: the suite sets only the condition
    library_default: bool = False

CONTROLLERS: Dict[str, ControllerSpec] = {c.name: c for c in (
    ControllerSpec("default", "The Controller's default (direction of travel, extended estimates, filtered yaw rate)",
                   _core.Law.GEOMETRIC, _core.HeadingMode.DIRECTION_OF_TRAVEL, library_default=True),
    ControllerSpec("geometric", "Geometric + I&I (paper)", _core.Law.GEOMETRIC),
    ControllerSpec("geometric_forward", "Geometric + I&I, forward only", _core.Law.GEOMETRIC,
                   _core.HeadingMode.FORWARD_ONLY),
    ControllerSpec("geometric_extended", "Geometric + I&I + body slip, yaw bias and yaw scale estimates",
                   _core.Law.GEOMETRIC,
                   estimator_model=_core.EstimatorModel.extended(), predict_hold=True),
    ControllerSpec("kanayama", "Kanayama 1990", _core.Law.KANAYAMA),
    ControllerSpec("samson", "Samson (Ramsete)", _core.Law.SAMSON),
    ControllerSpec("offset_point", "Offset point (b = 0.2 m)", _core.Law.OFFSET_POINT),
    ControllerSpec("dfl", "Dynamic feedback linearisation", _core.Law.DYNAMIC_FEEDBACK_LINEARIZATION),
    ControllerSpec("ltv", "LTV unicycle LQR (WPILib)", _core.Law.LTV),
)}

#: The per-run metrics, in the order of the CSV, with the unit and scale of the Markdown table.
METRICS: Tuple[Tuple[str, str, float], ...] = (
    ("rms_position_error", "RMS err [mm]", 1e3),
    ("max_position_error", "max err [mm]", 1e3),
    ("final_position_error", "final err [mm]", 1e3),
    ("iae", "IAE [m·s]", 1.0),
    ("settling_time", "settle [s]", 1.0),
    ("rms_speed", "RMS v [m/s]", 1.0),
    ("max_abs_speed", "peak |v| [m/s]", 1.0),
    ("min_speed", "min v [m/s]", 1.0),
    ("rms_yaw_rate", "RMS r [rad/s]", 1.0),
    ("max_abs_yaw_rate", "peak |r| [rad/s]", 1.0),
    ("saturated_fraction", "saturated [%]", 100.0),
    ("max_estimate_error", "max est err [mm/s]", 1e3),
    ("final_estimate_error", "final est err [mm/s]", 1e3),
    ("faults", "faults", 1.0),
    ("traction_lost", "traction lost [samples]", 1.0),
)

#: The metrics comparison.md tabulates per condition (every metric is in its table of every run).
SUMMARY_METRICS = ("rms_position_error", "settling_time", "max_abs_yaw_rate", "saturated_fraction")

#: A run "settles" when its position error stays within this band [m].
SETTLE_BAND = 0.02

#: Every law at one closed-loop bandwidth (``ControllerConfig.with_bandwidth``): a 5 cm position
#: tolerance for a 5 cm/s speed effort, ω = 1 rad/s, the posture laws linearised at 0.3 m/s.
EQUAL_BANDWIDTH = dict(position_tolerance=0.05, speed_effort=0.05, speed=0.3)

def controller_config(controller: ControllerSpec, condition: str, gains=None, bandwidth=None):
    """The Controller configuration of one controller under one condition; with `bandwidth`
    (``with_bandwidth``'s arguments) every law's gains at that bandwidth instead of its own."""
    config = _own_config(controller, condition, gains)
    return config.with_bandwidth(**bandwidth) if bandwidth is not None else config

def _own_config(controller: ControllerSpec, condition: str, gains=None):
    c = CONDITIONS[condition]
    limits = _core.CommandLimits(**c["limits"]) if "limits" in c else _core.CommandLimits()
    if controller.library_default:
        return _core.ControllerConfig(limits=limits, period=PERIOD, input_delay=int(c.get("input_delay", 0)))
    tracker, estimator = gains if gains is not None else (_core.TrackerGains.paper(), _core.EstimatorGains.paper())
    return _core.ControllerConfig(tracker=tracker, estimator=estimator, limits=limits, period=PERIOD,
                                  mode=controller.mode, input_delay=int(c.get("input_delay", 0)),
                                  law=controller.law, yaw_rate_filter_time=0.0,
                                  estimator_model=controller.estimator_model or _core.EstimatorModel(),
                                  predict_hold=controller.predict_hold)

def run_config(case: Case, disturbance, condition: str, controller: ControllerSpec, seed: int = 1, bandwidth=None):
    """The SampledSimulationConfig of one run of the study (at `bandwidth`, see controller_config)."""
    noise = CONDITIONS[condition].get("noise", {})
    return _core.SampledSimulationConfig(
        controller_config(controller, condition, case.gains, bandwidth), disturbance, list(case.initial_position),
        case.initial_heading, duration=case.duration, position_noise=noise.get("position_noise", 0.0),
        heading_noise=noise.get("heading_noise", 0.0), seed=seed)

def case_from_file(path: Path) -> Case:
    """A scenario of one's own from a TOML file: the tables of ``unicycle simulate`` plus an
    optional top-level ``settle_after`` (default: half the duration) and ``title``. Its
    [disturbance], if given, replaces the suite's four; its [gains] are the paper's law's. Its
    ``step`` and ``initial.disturbance_prior`` are read and checked but not used: every run of
    the study is the Controller at 100 Hz starting with a zero estimate, as for the suite."""
    from ..scenario_file import (
        _SCHEMA,
        ConfigError,
        _check_log_memory,
        _get,
        _number,
        build_disturbance,
        build_gains,
        build_initial,
        build_reference,
        check_sections,
        load_toml,
    )

    data = load_toml(path)
    schema = dict(_SCHEMA)
    schema[""] = set(_SCHEMA[""]) | {"settle_after", "title"}
    check_sections(data, schema)
    reference_table = _get(data, "reference", "", required=True)
    build_reference(reference_table)  # fail now, with the key named, rather than in a worker
    position, heading, _ = build_initial(data.get("initial", {}))
    duration = _number(data, "duration", "", required=True)
    if not 0 < duration <= 1e7:
        raise ConfigError(f"duration must be in (0, 1e7] s, got {duration}")
    _check_log_memory(duration / 0.01, "duration")  # the study's plots hold each run's series
    if "title" in data and not isinstance(data["title"], str):
        raise ConfigError(f"title must be a string, got {data['title']!r}")
    settle = _number(data, "settle_after", "", duration / 2)
    if not 0 <= settle < duration:
        raise ConfigError(f"settle_after must be in [0, duration), got {settle}")
    disturbances = None
    if "disturbance" in data:
        disturbance = build_disturbance(data["disturbance"])  # requires its type
        disturbances = {data["disturbance"]["type"]: disturbance}
    gains = build_gains(data["gains"]) if "gains" in data else None
    return Case(Path(path).stem, str(data.get("title", Path(path).stem)), lambda: build_reference(reference_table),
                duration, (float(position[0]), float(position[1])), heading, settle, disturbances, gains)
