"""
A physics robot in MuJoCo
=========================

The Controller driving a physics-simulated differential-drive robot in MuJoCo.

The robot is a 4 kg chassis on two driven wheels (rubber contact with the floor, Coulomb
friction) and a passive caster ball; each wheel has a velocity servo with a torque limit. The
floor may tilt, so that gravity pulls the robot sideways: a slip the controller never sees
modelled, which its estimator must take out. The loop is what a robot runs: read the pose
(here the simulator's; on a robot, localisation), call ``Controller.command`` at 100 Hz, turn
(v, r) into wheel speeds with ``DifferentialDrive`` and send them to the servos.

    python examples/mujoco_robot.py --tilt 3 --duration 60

prints the RMS and final tracking errors of the run (``--estimate-lag``: with the servos' lag
estimated and led as well). Needs the ``mujoco`` package (the
``physics`` extra: ``pip install unicycle[physics]``).
"""

from __future__ import annotations

import argparse
import math
from dataclasses import dataclass

import numpy as np
import unicycle as uc

#: The robot's geometry [m]: wheel radius, track width (wheel-contact distance).
WHEEL_RADIUS = 0.05
TRACK_WIDTH = 0.30


def robot_xml(tilt_deg: float = 0.0, friction: float = 1.0, max_torque: float = 1.5) -> str:
    """The MJCF model: a floor tilted by ``tilt_deg`` about the x axis, the chassis on a free
    joint, two hinge wheels with velocity servos (torque limited) and a caster sphere."""
    half = TRACK_WIDTH / 2
    return f"""
<mujoco model="differential drive">
  <option timestep="0.002" integrator="implicitfast"/>
  <default>
    <geom friction="{friction} 0.005 0.0001" condim="3"/>
  </default>
  <worldbody>
    <geom name="floor" type="plane" size="50 50 0.1" euler="{tilt_deg} 0 0"/>
    <body name="chassis" pos="0 0 {WHEEL_RADIUS + 0.01}">
      <freejoint/>
      <geom type="box" size="0.15 0.12 0.03" pos="0 0 0.02" mass="4"/>
      <body name="left_wheel" pos="0 {half} 0">
        <joint name="left" type="hinge" axis="0 1 0" damping="0.001"/>
        <geom type="cylinder" size="{WHEEL_RADIUS} 0.015" euler="90 0 0" mass="0.3"/>
      </body>
      <body name="right_wheel" pos="0 {-half} 0">
        <joint name="right" type="hinge" axis="0 1 0" damping="0.001"/>
        <geom type="cylinder" size="{WHEEL_RADIUS} 0.015" euler="90 0 0" mass="0.3"/>
      </body>
      <geom name="caster" type="sphere" size="0.02" pos="-0.12 0 {0.02 - WHEEL_RADIUS}"
            friction="0.001 0.0001 0.0001" mass="0.05"/>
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
    time: np.ndarray
    position: np.ndarray
    reference: np.ndarray
    speed: np.ndarray

    @property
    def error(self) -> np.ndarray:
        return np.linalg.norm(self.position - self.reference, axis=1)

    def rms_error(self, after: float = 0.0) -> float:
        keep = self.time >= after
        return float(np.sqrt(np.mean(self.error[keep] ** 2)))


def run(reference, duration: float = 60.0, tilt_deg: float = 0.0, config: uc.ControllerConfig | None = None,
        start=(0.0, 0.0, 0.0), period: float = 0.01) -> RobotRun:
    """Drive the MuJoCo robot along ``reference`` for ``duration`` seconds with the Controller
    (the library's default unless ``config`` is given) at ``period``."""
    import mujoco

    model = mujoco.MjModel.from_xml_string(robot_xml(tilt_deg))
    data = mujoco.MjData(model)
    x0, y0, theta0 = start
    data.qpos[0:3] = [x0, y0, WHEEL_RADIUS + 0.01]
    data.qpos[3:7] = [math.cos(theta0 / 2), 0.0, 0.0, math.sin(theta0 / 2)]
    mujoco.mj_forward(model, data)

    drive = uc.DifferentialDrive(TRACK_WIDTH, WHEEL_RADIUS)
    if config is None:
        config = uc.ControllerConfig(period=period)
    controller = uc.Controller(config, reference)
    controller.reset([x0, y0], theta0)
    substeps = int(round(config.period / model.opt.timestep))
    n = int(round(duration / config.period))
    time, position, ref, speed = (np.zeros(n), np.zeros((n, 2)), np.zeros((n, 2)), np.zeros(n))
    chassis = model.body("chassis").id
    for k in range(n):
        t = k * config.period
        x, y = data.xpos[chassis][0], data.xpos[chassis][1]
        qw, qx, qy, qz = data.xquat[chassis]
        yaw = math.atan2(2 * (qw * qz + qx * qy), 1 - 2 * (qy * qy + qz * qz))
        v, r, status = controller.command(t, x, y, yaw)
        if status not in (int(uc.Status.OK), int(uc.Status.STOPPED), int(uc.Status.DEGENERATE_REFERENCE)):
            raise RuntimeError(f"controller fault at t = {t}: {uc.Status(status)}")
        # The wheels' hinges turn about the chassis' +y axis: a positive rate rolls forwards.
        left, right = drive.wheel_speeds(v, r)
        data.ctrl[0], data.ctrl[1] = left, right
        for _ in range(substeps):
            mujoco.mj_step(model, data)
        time[k], position[k], speed[k] = t, (x, y), v
        ref[k] = reference.evaluate(t).position
    return RobotRun(time, position, ref, speed)


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description="The Controller driving a differential-drive robot in MuJoCo.")
    parser.add_argument("--tilt", type=float, default=3.0, help="floor tilt [deg]")
    parser.add_argument("--duration", type=float, default=60.0)
    parser.add_argument("--estimate-lag", action="store_true",
                        help="estimate the wheel servos' lag as well (EstimatorModel.actuator_lag)")
    args = parser.parse_args(argv)
    reference = uc.circle([0.0, 1.0], 1.0, 0.25)
    config = None
    if args.estimate_lag:
        model = uc.EstimatorModel.extended()
        model.actuator_lag = True
        config = uc.ControllerConfig(estimator_model=model)
    result = run(reference, args.duration, args.tilt, config=config, start=(0.0, 0.0, 0.0))
    print(f"RMS error after 20 s: {1e3 * result.rms_error(20.0):.2f} mm; "
          f"final: {1e3 * result.error[-1]:.2f} mm; min speed {result.speed.min():.3f} m/s")


if __name__ == "__main__":
    main()
