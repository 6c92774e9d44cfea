// The C++ Controller in a real-time loop: configured once (where errors throw), then one
// noexcept, allocation-free `command` per period that returns a finite command and a status.
// A simulated robot stands in for the drive and the pose estimate; the loop is what a robot's
// control thread runs. Exits 0 when the robot has tracked the path and every command was finite.
#include <unicycle/unicycle.hpp>

#include <cmath>
#include <cstdio>

int main() {
  using namespace unicycle;
  // Once, at configuration: a bad value throws InvalidArgument naming the field and its bound.
  ControllerConfigd config;  // the default: direction of travel, extended estimates, filtered r
  config.period = 0.01;      // 100 Hz
  config.limits.max_speed = 0.5;
  config.limits.max_yaw_rate = 2.0;
  config.limits.max_acceleration = 1.0;
  Controllerd controller(config);
  TrajectoryConstraintsd limits;  // the trajectory within the robot's limits
  limits.max_speed = 0.4;
  limits.max_acceleration = limits.max_deceleration = 0.5;
  limits.max_centripetal_acceleration = 0.3;
  const Trajectoryd trajectory({{{0, 0}, SO2d(0.0)}, {{2, 0}, SO2d(0.0)}, {{2, 2}, SO2d(M_PI / 2)}}, limits);
  const auto reference = trajectory.reference();

  // The robot: the library's plant with the paper's slip (on a robot, the drive and the pose
  // estimate take its place).
  const Unicycled robot(Disturbanced::paper());
  Unicycled::State state{Eigen::Vector2d(0.05, -0.05), SO2d(0.1)};
  controller.reset(state.position, state.heading);

  int faults = 0;
  double worst = 0;
  const long periods = std::lround((trajectory.duration() + 3.0) / config.period);
  for (long k = 0; k < periods; ++k) {
    const Time t = k * config.period;
    // Every period: the measured pose in, the command out (noexcept, no allocation).
    const StepResultd result = controller.command(t, state.position, state.heading, reference);
    if (isFault(result.status)) ++faults;  // the command is zero then, and the state kept
    if (!std::isfinite(result.command.speed) || !std::isfinite(result.command.yaw_rate)) return 1;
    state = robot.exactStep(state, result.command.speed, result.command.yaw_rate, config.period, t);
    if (t > 5.0) worst = std::max(worst, (state.position - reference.evaluate(t + config.period).position).norm());
  }
  std::printf("%ld periods, %d faults, largest error after 5 s %.2f mm\n", periods, faults, 1e3 * worst);
  return faults == 0 && worst < 0.01 ? 0 : 1;
}
