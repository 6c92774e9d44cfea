"""WPILib's own controller tests, run for the library's controllers beside WPILib's
``LTVUnicycleController`` (robotpy-wpimath): the trajectory of ``LTVUnicycleControllerTest`` and
``RamseteControllerTest`` (``ReachesReference``) from its start pose, and offset starts on
trajectories WPILib's ``TrajectoryGenerator`` makes through interior points. Each runs WPILib's
loop: the trajectory sampled every period, the command applied by ``Pose2d.exp`` of the twist
(v h, 0, ω h), the end pose checked against WPILib's tolerances (1/12 m on x and y, 2° on the
heading).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable, Dict, List, Optional, Sequence, Tuple

from .. import _core

#: WPILib's end tolerances in its controller tests.
TOLERANCE = 1 / 12
ANGULAR_TOLERANCE = math.radians(2.0)
#: LTVUnicycleController's costs in WPILib's test (tolerances x, y, heading; efforts v, ω).
TEST_COSTS = ((0.0625, 0.125, 2.5), (4.0, 4.0))


@dataclass(frozen=True)
class WpilibCase:
    """One run of WPILib's loop: the trajectory's waypoints (poses (x, y, heading), or a start
    pose, interior points (x, y) and an end pose), its limits, the start pose and the period."""

    name: str
    start: Tuple[float, float, float]
    interior: Tuple[Tuple[float, float], ...]
    end: Tuple[float, float, float]
    max_speed: float
    max_acceleration: float
    robot_start: Tuple[float, float, float]
    period: float

    def trajectory(self):
        from wpimath.geometry import Pose2d, Rotation2d, Translation2d
        from wpimath.trajectory import TrajectoryConfig, TrajectoryGenerator

        config = TrajectoryConfig(self.max_speed, self.max_acceleration)
        start = Pose2d(self.start[0], self.start[1], Rotation2d(self.start[2]))
        end = Pose2d(self.end[0], self.end[1], Rotation2d(self.end[2]))
        if not self.interior:
            return TrajectoryGenerator.generateTrajectory([start, end], config)
        return TrajectoryGenerator.generateTrajectory(start, [Translation2d(x, y) for x, y in self.interior], end,
                                                      config)


#: WPILib's ReachesReference: the same trajectory, start pose and period in LTV's and Ramsete's tests.
REACHES_REFERENCE = WpilibCase("reaches_reference", (2.75, 22.521, 0.0), (), (24.73, 19.68, 5.846), 8.8, 0.1,
                               (2.7, 23.0, 0.0), 0.02)

#: Trajectories through interior points as WPILib users give them (start pose, points, end pose).
PATHS = {
    "s_curve": ((0.0, 0.0, 0.0), ((1.5, 1.0), (3.0, -1.0)), (4.5, 0.0, 0.0), 2.0, 1.0),
    "u_turn": ((0.0, 0.0, 0.0), ((2.0, 0.0), (3.0, 1.0), (2.0, 2.0)), (0.0, 2.0, math.pi), 1.5, 1.0),
    "slalom": ((0.0, 0.0, 0.0), ((1.0, 0.5), (2.0, -0.5), (3.0, 0.5), (4.0, -0.5)), (5.0, 0.0, 0.0), 1.0, 0.5),
}
#: The offset starts: sideways [m] and heading [rad] off the trajectory's first pose, at each period.
LATERAL_OFFSETS = (0.1, 0.3, 0.5)
HEADING_OFFSETS = (-0.5, 0.0, 0.5)
PERIODS = (0.02, 0.01)


def offset_cases() -> List[WpilibCase]:
    """Every path of PATHS from every (lateral, heading) offset, at every period."""
    out = []
    for name, (start, interior, end, v, a) in PATHS.items():
        for lateral in LATERAL_OFFSETS:
            for heading in HEADING_OFFSETS:
                for period in PERIODS:
                    x = start[0] - lateral * math.sin(start[2])
                    y = start[1] + lateral * math.cos(start[2])
                    out.append(WpilibCase(f"{name} {lateral:g} m {heading:+g} rad {1 / period:g} Hz", start, interior,
                                          end, v, a, (x, y, start[2] + heading), period))
    return out


def cases() -> List[WpilibCase]:
    return [REACHES_REFERENCE] + offset_cases()


@dataclass
class WpilibRun:
    case: str
    controller: str
    rms_error: float  #: RMS ‖X − X_d‖ over the run [m]
    end_error: Tuple[float, float, float]  #: |x|, |y| [m] and |heading| [rad] off the last state
    max_speed: float
    max_yaw_rate: float

    @property
    def meets_tolerances(self) -> bool:
        return self.end_error[0] <= TOLERANCE and self.end_error[1] <= TOLERANCE and \
            self.end_error[2] <= ANGULAR_TOLERANCE


#: A controller of the loop: made from (period), it maps (pose, Trajectory.State) to (v, ω).
Calculate = Callable[[object, object], Tuple[float, float]]


def library_controller(config: Optional[Callable[[], _core.ControllerConfig]] = None) -> Callable[[float], Calculate]:
    """The library's Controller (``ControllerConfig()`` unless `config` makes another) through
    ``unicycle.wpilib.UnicycleController``."""
    from ..wpilib import UnicycleController

    def make(period: float) -> Calculate:
        controller = UnicycleController(period, None if config is None else config())

        def calculate(pose, state):
            speeds = controller.calculate(pose, state)
            return speeds.vx, speeds.omega
        return calculate
    return make


def ltv_controller(costs: Optional[Tuple[Sequence[float], Sequence[float]]] = None) -> Callable[[float], Calculate]:
    """WPILib's LTVUnicycleController at its default costs, or at `costs` (Q, R tolerances)."""
    from wpimath.controller import LTVUnicycleController

    def make(period: float) -> Calculate:
        controller = LTVUnicycleController(period) if costs is None else \
            LTVUnicycleController(tuple(costs[0]), tuple(costs[1]), period)

        def calculate(pose, state):
            speeds = controller.calculate(pose, state)
            return speeds.vx, speeds.omega
        return calculate
    return make


def run_case(case: WpilibCase, controller: str, make: Callable[[float], Calculate], trajectory=None) -> WpilibRun:
    """WPILib's loop: for i < duration/h, sample the trajectory at i h, apply the command by
    Pose2d.exp(Twist2d(v h, 0, ω h))."""
    from wpimath.geometry import Pose2d, Rotation2d, Twist2d

    trajectory = case.trajectory() if trajectory is None else trajectory
    calculate = make(case.period)
    pose = Pose2d(case.robot_start[0], case.robot_start[1], Rotation2d(case.robot_start[2]))
    steps = int(math.ceil(trajectory.totalTime() / case.period))
    squared, top_v, top_w = 0.0, 0.0, 0.0
    for i in range(steps):
        state = trajectory.sample(case.period * i)
        v, w = calculate(pose, state)
        squared += (pose.X() - state.pose.X()) ** 2 + (pose.Y() - state.pose.Y()) ** 2
        top_v, top_w = max(top_v, abs(v)), max(top_w, abs(w))
        pose = pose.exp(Twist2d(v * case.period, 0.0, w * case.period))
    end = trajectory.states()[-1].pose
    heading = abs(math.remainder(end.rotation().radians() - pose.rotation().radians(), math.tau))
    return WpilibRun(case.name, controller, math.sqrt(squared / steps),
                     (abs(end.X() - pose.X()), abs(end.Y() - pose.Y()), heading), top_v, top_w)


def at_test_tolerances() -> _core.ControllerConfig:
    """The default given the tolerance and effort WPILib's test gives LTV (their first entries)."""
    return _core.ControllerConfig().with_tolerances(TEST_COSTS[0][0], TEST_COSTS[1][0])


def ramsete() -> _core.ControllerConfig:
    """Samson's law at Ramsete's gains in WPILib's test (b = 2, ζ = 0.7), the law alone."""
    return _core.ControllerConfig(law=_core.Law.SAMSON, samson=_core.SamsonTracker(2.0, 0.7), yaw_rate_filter_time=0.0,
                                  estimator_model=_core.EstimatorModel.off(), predict_hold=False)


def controllers() -> Dict[str, Callable[[float], Calculate]]:
    """The controllers of the table: the default untuned and at the test's tolerances, the
    paper's law, Ramsete, and LTV at its default and at its test costs."""
    return {"default": library_controller(), "default (test tolerances)": library_controller(at_test_tolerances),
            "geometric": library_controller(_core.ControllerConfig.paper), "ramsete": library_controller(ramsete),
            "ltv": ltv_controller(), "ltv (test costs)": ltv_controller(TEST_COSTS)}


def table(runs: Sequence[WpilibRun]) -> str:
    """The report's table: per case, each controller's RMS error and its end error (‖(x, y)‖ off
    the last state, in mm; ✗ where it misses WPILib's tolerances)."""
    from .report import _fmt

    names = list(dict.fromkeys(r.controller for r in runs))
    by = {(r.case, r.controller): r for r in runs}
    lines = ["| case | " + " | ".join(f"{n}: RMS / end [mm]" for n in names) + " |",
             "|---|" + "---:|" * len(names)]
    for case in dict.fromkeys(r.case for r in runs):
        cells = []
        for n in names:
            r = by[(case, n)]
            end = _fmt(1e3 * math.hypot(r.end_error[0], r.end_error[1]))
            cells.append(f"{_fmt(1e3 * r.rms_error)} / {end}{'' if r.meets_tolerances else ' ✗'}")
        lines.append(f"| {case} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def run_all(selected: Optional[Sequence[WpilibCase]] = None) -> List[WpilibRun]:
    out = []
    for case in (cases() if selected is None else selected):
        trajectory = case.trajectory()
        for name, make in controllers().items():
            out.append(run_case(case, name, make, trajectory))
    return out
