// A robot's control loop as the library runs it, for the closed-loop benchmark pair: each
// period the pose measured from the plant, the controller on the reference at this period's
// time, then the plant held over the period with the command (the paper's slip acting on it).
// The heading and the reference move every step, as on a robot.
//
// Included by two translation units of the benchmark program: one linked against the compiled
// library (extern templates: the README's way), one with the headers alone. The functions here
// have internal linkage so that each unit keeps its own copy, inlined as that unit allows.
#pragma once

#include <unicycle/unicycle.hpp>

#include <benchmark/benchmark.h>

namespace closed_loop {
namespace {

constexpr double kPeriod = 0.01;

/// The paper's controller (the flat loop's law), with limits.
inline unicycle::ControllerConfigd config() {
  unicycle::ControllerConfigd c = unicycle::ControllerConfigd::paper();
  c.limits.max_speed = 0.5;
  c.limits.max_yaw_rate = 2.0;
  return c;
}
inline unicycle::Circled circle() { return unicycle::Circled({0.0, 0.0}, 1.0, 0.15); }
inline unicycle::Pose<double> start() { return {{1.05, -0.05}, unicycle::SO2d(1.5)}; }

/// The loop, the controller called through `period(controller, t, pose, reference)`, which
/// returns what it returns (a ControlOutput or a StepResult: both have .command).
template <class Period>
void run(benchmark::State& state, Period period, const unicycle::ControllerConfigd& settings = config()) {
  using namespace unicycle;
  Controllerd controller(settings);
  const Circled reference = circle();
  const Unicycled plant(Disturbanced::paper());
  Pose<double> pose = start();
  controller.reset(pose.position, pose.heading);
  Time t = 0;
  for (auto _ : state) {
    t += kPeriod;
    const auto out = period(controller, t, pose, reference);
    pose = plant.exactStep(pose, out.command.speed, out.command.yaw_rate, kPeriod, t);
    benchmark::DoNotOptimize(pose);
  }
}

/// With Controller::step (the full ControlOutput, every intermediate of the law).
inline void runStep(benchmark::State& state) {
  run(state, [](auto& c, unicycle::Time t, const auto& pose, const auto& ref) {
    return c.step(t, pose.position, pose.heading, ref);
  });
}

/// With Controller::command (the lean result: command, status, saturation).
inline void runCommand(benchmark::State& state) {
  run(state, [](auto& c, unicycle::Time t, const auto& pose, const auto& ref) {
    return c.command(t, pose.position, pose.heading, ref);
  });
}

/// Controller::command with the estimates beyond the paper's (body slip and yaw bias).
inline void runCommandExtended(benchmark::State& state) {
  unicycle::ControllerConfigd c = config();
  c.estimator_model = unicycle::EstimatorModeld::extended();
  run(
      state,
      [](auto& controller, unicycle::Time t, const auto& pose, const auto& ref) {
        return controller.command(t, pose.position, pose.heading, ref);
      },
      c);
}

/// Controller::command with the paper's law evaluated where its command acts (predict_hold).
inline void runCommandPredicted(benchmark::State& state) {
  unicycle::ControllerConfigd c = config();
  c.predict_hold = true;
  run(
      state,
      [](auto& controller, unicycle::Time t, const auto& pose, const auto& ref) {
        return controller.command(t, pose.position, pose.heading, ref);
      },
      c);
}

/// Controller::command as configured by default: direction of travel, the yaw-rate filter,
/// the estimates beyond the paper's, the law where its command acts.
inline void runCommandDefault(benchmark::State& state) {
  unicycle::ControllerConfigd c;
  c.limits = config().limits;
  run(
      state,
      [](auto& controller, unicycle::Time t, const auto& pose, const auto& ref) {
        return controller.command(t, pose.position, pose.heading, ref);
      },
      c);
}

}  // namespace
}  // namespace closed_loop
