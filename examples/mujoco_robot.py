"""
A physics robot in MuJoCo
=========================

The Controller driving a physics-simulated differential-drive robot in MuJoCo.

The robot is a 4 kg chassis on two driven wheels (rubber contact with the floor, Coulomb
friction) and a skid caster; each wheel has a velocity servo with a torque limit, and the
Controller runs at 100 Hz within 0.45 m/s, 2 rad/s and 9 rad/s per wheel. The floor may tilt,
so that gravity pulls the robot sideways: a slip that no part of the library models, which its
estimates must take out. A patch of the floor may be slippery (a wet tile): a wheel on it spins,
which the Controller tells from the motion its commands predict (``TractionMonitoring``).

The loop is what a robot runs: read the pose (here the simulator's, in the floor's frame; on a
robot, localisation), call ``Controller.step`` at 100 Hz, turn (v, r) into wheel speeds with
``DifferentialDrive`` and send them to the servos.

    python examples/mujoco_robot.py --scenario wet_tile

prints the tracking errors of a scenario (``circle``, ``slope_circle``, ``wet_tile``,
``icy_tile``) and draws the robot's path. Needs the ``mujoco`` package (the ``physics`` extra:
``pip install unicycle[physics]``).
"""

from __future__ import annotations

import argparse
import math
from dataclasses import dataclass, field
from typing import Optional, Sequence, Tuple

import numpy as np
import unicycle as uc

#: The robot's geometry [m]: wheel radius, track width (wheel-contact distance).
WHEEL_RADIUS = 0.05
TRACK_WIDTH = 0.30
#: The robot's limits: 0.45 m/s, 2 rad/s, 9 rad/s per wheel.
LIMITS = dict(max_speed=0.45, max_yaw_rate=2.0, max_wheel_speed=9.0, track_width=TRACK_WIDTH,
              wheel_radius=WHEEL_RADIUS)
#: The chassis' centre behind the wheels' axle [m], so that its weight rests on the caster too
#: and the robot does not rock onto its nose when it drives downhill or brakes.
CHASSIS_OFFSET = -0.02
#: The caster's friction: a low-friction skid (a ball caster's rolling is not modelled).
CASTER_FRICTION = 0.1


@dataclass(frozen=True)
class Patch:
    """A rectangle of the floor, in the floor's frame [m], where the tyres' friction is `friction`."""
    x: Tuple[float, float]
    y: Tuple[float, float]
    friction: float

    def contains(self, point) -> bool:
        return self.x[0] <= point[0] <= self.x[1] and self.y[0] <= point[1] <= self.y[1]


def robot_xml(tilt_deg: float = 0.0, friction: float = 1.0, max_torque: float = 1.5,
              patches: Sequence[Patch] = ()) -> str:
    """The MJCF model: a floor tilted by ``tilt_deg`` about the x axis (its +y uphill), the
    chassis on a free joint (its centre CHASSIS_OFFSET behind the axle), two hinge wheels with
    velocity servos (torque limited) and a skid caster. The wheels' and the caster's friction take
    precedence over the floor's (``priority``), so that a patch is the wheels' friction changed
    where they stand (``run``); it is drawn, not collided."""
    half = TRACK_WIDTH / 2
    drawn = "".join(
        f'<geom type="box" size="{(p.x[1] - p.x[0]) / 2} {(p.y[1] - p.y[0]) / 2} 0.0005" '
        f'pos="{sum(p.x) / 2} {sum(p.y) / 2} 0" contype="0" conaffinity="0" rgba="0.3 0.4 0.9 1"/>'
        for p in patches)
    return f"""
<mujoco model="differential drive">
  <option timestep="0.002" integrator="implicitfast"/>
  <default>
    <geom friction="{friction} 0.005 0.0001" condim="3"/>
  </default>
  <worldbody>
    <body name="floor" euler="{tilt_deg} 0 0">
      <geom name="floor" type="plane" size="50 50 0.1"/>
      {drawn}
    </body>
    <body name="chassis" pos="0 0 {WHEEL_RADIUS + 0.01}">
      <freejoint/>
      <geom type="box" size="0.15 0.12 0.03" pos="{CHASSIS_OFFSET} 0 0.02" mass="4"/>
      <body name="left_wheel" pos="0 {half} 0">
        <joint name="left" type="hinge" axis="0 1 0" damping="0.001"/>
        <geom name="left_tyre" type="cylinder" size="{WHEEL_RADIUS} 0.015" euler="90 0 0" mass="0.3" priority="1"/>
      </body>
      <body name="right_wheel" pos="0 {-half} 0">
        <joint name="right" type="hinge" axis="0 1 0" damping="0.001"/>
        <geom name="right_tyre" type="cylinder" size="{WHEEL_RADIUS} 0.015" euler="90 0 0" mass="0.3" priority="1"/>
      </body>
      <geom name="caster" type="sphere" size="0.02" pos="-0.12 0 {0.02 - WHEEL_RADIUS}" mass="0.05"
            friction="{CASTER_FRICTION} 0.005 0.0001" priority="1"/>
    </body>
  </worldbody>
  <actuator>
    <velocity name="left_servo" joint="left" kv="2" forcerange="{-max_torque} {max_torque}" forcelimited="true"/>
    <velocity name="right_servo" joint="right" kv="2" forcerange="{-max_torque} {max_torque}" forcelimited="true"/>
  </actuator>
</mujoco>
"""


@dataclass
class RobotRun:
    """One run: per period, the time, the pose measured, the reference (at the Controller's own
    time, ``reference_time``), the command, whether traction was reported lost, whether a wheel
    stood on a patch, and the chassis' pitch relative to the floor [rad] (positive nose down)."""
    time: np.ndarray
    position: np.ndarray
    heading: np.ndarray
    reference: np.ndarray
    speed: np.ndarray
    yaw_rate: np.ndarray
    traction_lost: np.ndarray
    on_patch: np.ndarray = field(default_factory=lambda: np.zeros(0, bool))
    pitch: np.ndarray = field(default_factory=lambda: np.zeros(0))

    @property
    def error(self) -> np.ndarray:
        return np.linalg.norm(self.position - self.reference, axis=1)

    def rms_error(self, after: float = 0.0) -> float:
        keep = self.time >= after
        return float(np.sqrt(np.mean(self.error[keep] ** 2)))

    def patch_times(self) -> Tuple[float, float]:
        """When a wheel first stood on a patch and when one last stood on it [s]."""
        on = np.nonzero(self.on_patch)[0]
        return float(self.time[on[0]]), float(self.time[on[-1]])

    def back_within(self, distance: float, since: float) -> float:
        """The first time from `since` on that the error is below `distance` [m] (inf if never)."""
        back = self.time[(self.time >= since) & (self.error < distance)]
        return float(back[0]) if back.size else math.inf


def _floor_rotation(tilt_deg: float) -> np.ndarray:
    c, s = math.cos(math.radians(tilt_deg)), math.sin(math.radians(tilt_deg))
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def run(reference, duration: float = 60.0, tilt_deg: float = 0.0, config: Optional[uc.ControllerConfig] = None,
        start=(0.0, 0.0, 0.0), patches: Sequence[Patch] = (), friction: float = 1.0) -> RobotRun:
    """Drive the MuJoCo robot along ``reference`` for ``duration`` seconds with the Controller
    (the library's default within the robot's LIMITS unless ``config`` is given)."""
    import mujoco

    model = mujoco.MjModel.from_xml_string(robot_xml(tilt_deg, friction, patches=patches))
    data = mujoco.MjData(model)
    floor = _floor_rotation(tilt_deg)  # floor frame -> world
    x0, y0, theta0 = start
    data.qpos[0:3] = floor @ [x0, y0, WHEEL_RADIUS + 0.01]
    yaw = np.array([[math.cos(theta0), -math.sin(theta0), 0.0], [math.sin(theta0), math.cos(theta0), 0.0],
                    [0.0, 0.0, 1.0]])
    mujoco.mju_mat2Quat(data.qpos[3:7], (floor @ yaw).flatten())
    mujoco.mj_forward(model, data)

    drive = uc.DifferentialDrive(TRACK_WIDTH, WHEEL_RADIUS)
    if config is None:
        config = uc.ControllerConfig(limits=uc.CommandLimits(**LIMITS))
    controller = uc.Controller(config, reference)
    controller.reset([x0, y0], theta0)
    substeps = int(round(config.period / model.opt.timestep))
    n = int(round(duration / config.period))
    chassis = model.body("chassis").id
    tyres = [(model.geom("left_tyre").id, model.body("left_wheel").id),
             (model.geom("right_tyre").id, model.body("right_wheel").id)]
    log = RobotRun(np.zeros(n), np.zeros((n, 2)), np.zeros(n), np.zeros((n, 2)), np.zeros(n), np.zeros(n),
                   np.zeros(n, bool), np.zeros(n, bool), np.zeros(n))
    for k in range(n):
        t = k * config.period
        p = floor.T @ data.xpos[chassis]
        rotation = floor.T @ data.xmat[chassis].reshape(3, 3)
        theta = math.atan2(rotation[1, 0], rotation[0, 0])
        log.pitch[k] = math.asin(-rotation[2, 0])
        out = controller.step(t, p[:2], theta)
        if uc.Status(out.status) in (uc.Status.NON_FINITE_INPUT, uc.Status.INVALID_HEADING, uc.Status.OUT_OF_RANGE,
                                     uc.Status.TIME_NOT_INCREASING):
            raise RuntimeError(f"controller fault at t = {t}: {uc.Status(out.status)}")
        # The wheels' hinges turn about the chassis' +y axis: a positive rate rolls forwards.
        data.ctrl[0], data.ctrl[1] = drive.wheel_speeds(out.command.speed, out.command.yaw_rate)
        for _ in range(substeps):
            for geom, body in tyres:  # a tyre takes the friction of the patch it stands on
                wheel = floor.T @ data.xpos[body]
                on = [q for q in patches if q.contains(wheel)]
                model.geom_friction[geom][0] = on[0].friction if on else friction
                log.on_patch[k] |= bool(on)
            mujoco.mj_step(model, data)
        log.time[k], log.position[k], log.heading[k] = t, p[:2], theta
        log.speed[k], log.yaw_rate[k], log.traction_lost[k] = out.command.speed, out.command.yaw_rate, out.traction_lost
        log.reference[k] = reference.evaluate(out.reference_time).position
    return log


@dataclass(frozen=True)
class Scenario:
    title: str
    reference: object
    duration: float
    tilt_deg: float
    start: Tuple[float, float, float]
    patches: Tuple[Patch, ...] = ()
    settle_after: float = 20.0


def scenarios():
    """The example's scenarios: a circle of 1 m at 0.25 m/s on a flat floor and across a 6° slope
    (started on the circle, facing along it), and a 4 m square path at 0.3 m/s on a 6° slope
    whose uphill side has a wet tile (μ = 0.15) or an icy one (μ = 0.05) under the left wheel
    for 2.5 m."""
    circle = uc.circle([0.0, 1.0], 1.0, 0.25)
    on_circle = (1.0, 1.0, math.pi / 2)
    square = uc.square_path(side=4.0, max_speed=0.3, max_acceleration=0.3, max_centripetal_acceleration=0.3)
    wet = Patch(x=(3.67, 3.98), y=(0.8, 3.3), friction=0.15)
    icy = Patch(x=(3.67, 3.98), y=(0.8, 3.3), friction=0.05)
    return {
        "circle": Scenario("Circle, flat floor", circle, 60.0, 0.0, on_circle),
        "slope_circle": Scenario("Circle across a 6° slope", circle, 60.0, 6.0, on_circle),
        "wet_tile": Scenario("Square path on a 6° slope, a wet tile uphill under the left wheel", square, 70.0, 6.0,
                             (0.0, 0.0, 0.0), (wet,), 60.0),
        "icy_tile": Scenario("Square path on a 6° slope, an icy tile uphill under the left wheel", square, 90.0, 6.0,
                             (0.0, 0.0, 0.0), (icy,), 80.0),
    }


def run_scenario(name: str, config: Optional[uc.ControllerConfig] = None) -> RobotRun:
    s = scenarios()[name]
    return run(s.reference, s.duration, s.tilt_deg, config=config, start=s.start, patches=s.patches)


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description="The Controller driving a differential-drive robot in MuJoCo.")
    parser.add_argument("--scenario", choices=sorted(scenarios()), default="wet_tile")
    args = parser.parse_args(argv)
    s = scenarios()[args.scenario]
    result = run_scenario(args.scenario)
    print(f"{s.title}: RMS error after {s.settle_after:g} s {1e3 * result.rms_error(s.settle_after):.2f} mm, "
          f"final {1e3 * result.error[-1]:.2f} mm; traction lost {result.traction_lost.mean() * s.duration:.1f} s")
    try:
        import matplotlib.pyplot as plt
    except ImportError:
        return
    fig, ax = plt.subplots(figsize=(5, 5))
    path = np.array([s.reference.evaluate(t).position for t in np.arange(0.0, s.duration, 0.05)])
    ax.plot(path[:, 0], path[:, 1], "k--", lw=1, label="reference path")
    ax.plot(result.position[:, 0], result.position[:, 1], lw=1.5, label="robot")
    lost = result.traction_lost
    ax.plot(result.position[lost, 0], result.position[lost, 1], ".", color="tab:red", ms=2, label="traction lost")
    for q in s.patches:
        ax.add_patch(plt.Rectangle((q.x[0], q.y[0]), q.x[1] - q.x[0], q.y[1] - q.y[0], color="tab:blue", alpha=0.3))
    ax.set_aspect("equal")
    ax.set_title(s.title, fontsize=9)
    ax.legend(fontsize=8)


if __name__ == "__main__":
    main()
