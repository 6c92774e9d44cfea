// A robot in the loop with the sampled-data Controller: the command is held over each period
// (zero-order hold) and the plant is stepped exactly in between, with optional measurement
// noise and the controller's input delay.
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/controller.hpp"
#include "unicycle/plant.hpp"
#include "unicycle/reference.hpp"
#include "unicycle/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace unicycle {

/// The wheels held still over [start, start + duration) whatever the command (an emergency
/// stop, a blocked wheel, a person in the way); `known`: the robot program tells the Controller
/// (pause() at the start, resume() at the end).
template <class Scalar>
struct WheelStop {
  Scalar start = 0;
  Scalar duration = 0;
  bool known = false;
};

/// The speed limit lowered to max_speed over [start, end) (a slow zone the robot program knows
/// of: Controller::setLimits at both ends).
template <class Scalar>
struct SpeedZone {
  Scalar start = 0;
  Scalar end = 0;
  Scalar max_speed = 0;
};

template <class Scalar>
struct SampledSimulationConfig {
  ControllerConfig<Scalar> controller;
  Disturbance<Scalar> disturbance = Disturbance<Scalar>::none();
  Pose<Scalar> initial_pose;
  Vector2<Scalar> disturbance_prior = Vector2<Scalar>::Zero();
  Scalar start_time = 0;
  Scalar duration = 1;
  Scalar position_noise = 0;  ///< standard deviation of each measured coordinate [m]
  Scalar heading_noise = 0;   ///< standard deviation of the measured heading [rad]
  unsigned long long seed = 1;
  std::vector<WheelStop<Scalar>> stops;
  std::vector<SpeedZone<Scalar>> speed_zones;

  /// Whether the wheels are held at t, and whether the Controller knows it.
  bool stoppedAt(Time t, bool* known) const noexcept {
    for (const auto& s : stops)
      if (t >= Time(s.start) && t < Time(s.start) + Time(s.duration)) {
        *known = s.known;
        return true;
      }
    *known = false;
    return false;
  }
  /// The speed limit in force at t.
  Scalar maxSpeedAt(Time t) const noexcept {
    Scalar v = controller.limits.max_speed;
    for (const auto& z : speed_zones)
      if (t >= Time(z.start) && t < Time(z.end)) v = std::min(v, z.max_speed);
    return v;
  }

  /// The first problem, or none.
  [[nodiscard]] Problem validate() const noexcept {
    detail::Check check;
    check.add(controller.validate())
        .add(disturbance.validate())
        .add(initial_pose.validate("initial_pose"))
        .finite("disturbance_prior", disturbance_prior)
        .finite("start_time", start_time)
        .positive("duration", duration)
        .sampleCount("duration", duration, controller.period)
        .finite("position_noise", position_noise)
        .finite("heading_noise", heading_noise)
        .atLeast("position_noise", position_noise, 0)
        .atLeast("heading_noise", heading_noise, 0);
    for (const auto& s : stops) check.finite("stops.start", s.start).positive("stops.duration", s.duration);
    for (const auto& z : speed_zones)
      check.finite("speed_zones.start", z.start)
          .finite("speed_zones.end", z.end)
          .that(z.end > z.start, "speed_zones.end", "must be later than start")
          .positive("speed_zones.max_speed", z.max_speed);
    return check.problem();
  }
};

/// One row per sample: the columns of a continuous run, with the commands in effect over the
/// period that starts there, and what the tracker requested before the limits.
template <class Scalar>
struct SampledLog : SimulationLog<Scalar> {
  using Column = typename SimulationLog<Scalar>::Column;
  Column requested_speed;  ///< the tracker's v before the limits
  Column requested_yaw_rate;
  Eigen::Matrix<int, Eigen::Dynamic, 1> saturated;

  void resize(Eigen::Index n) {
    SimulationLog<Scalar>::resize(n);
    requested_speed.resize(n);
    requested_yaw_rate.resize(n);
    saturated.resize(n);
  }
};

template <class Scalar_>
class SampledSimulation {
 public:
  using Scalar = Scalar_;
  using Config = SampledSimulationConfig<Scalar>;
  using Log = SampledLog<Scalar>;

  explicit SampledSimulation(const Config& config)
      : config_((detail::require(config.validate()), config)), plant_(config.disturbance) {}

  const Config& config() const noexcept { return config_; }

  /// Number of samples: one per period over [start, start + duration], both ends included (at
  /// most kLargestSampleCount + 1, which the configuration guarantees).
  Eigen::Index samples() const noexcept {
    return static_cast<Eigen::Index>(std::floor(config_.duration / config_.controller.period * (1 + 1e-12))) + 1;
  }

  /// Everything known at one sample, handed to an observer by runWith.
  struct Sample {
    Eigen::Index index;
    Time time;                 ///< start_time + index · period, computed in double from the integer index
    const Pose<Scalar>& pose;  ///< true pose
    const ReferenceState<Scalar>& reference;
    const ControlOutput<Scalar>& output;  ///< the controller's output at this sample
    const Command<Scalar>& applied;       ///< the command in effect from this sample on
    Vector2<Scalar> disturbance;          ///< true δ
  };

  /// Runs the loop, calling observe(const Sample&) at every sample; allocates nothing. With a
  /// control, progress is reported and a cancellation honoured every RunControl::kChunk samples;
  /// returns false when the run was cancelled before its end.
  template <class Ref, class Observer>
  bool runWith(const Ref& reference, Observer&& observe, RunControl* control = nullptr) const {
    const Eigen::Index n = samples();
    Controller<Scalar> controller(config_.controller);
    std::mt19937_64 rng(config_.seed);
    std::normal_distribution<Scalar> normal(0, 1);
    Pose<Scalar> pose = config_.initial_pose;
    typename Unicycle<Scalar>::Wheels wheels = Unicycle<Scalar>::Wheels::Zero();  // at rest
    auto measure = [&](const Pose<Scalar>& p) {
      Pose<Scalar> m = p;
      if (config_.position_noise > 0) m.position += config_.position_noise * Vector2<Scalar>(normal(rng), normal(rng));
      if (config_.heading_noise > 0) m.heading = m.heading.plus(config_.heading_noise * normal(rng));
      return m;
    };
    Pose<Scalar> m = measure(pose);
    controller.reset(m.position, m.heading, config_.disturbance_prior);
    const Scalar h = config_.controller.period;
    for (Eigen::Index k = 0; k < n; ++k) {
      // Time from the integer sample count, in double: a float run keeps the period exactly
      // for as long as it lasts.
      const Time t = Time(config_.start_time) + Time(k) * Time(h);
      if (k > 0) m = measure(pose);
      bool known = false;
      const bool stopped = config_.stoppedAt(t, &known);
      if (known != controller.paused()) known ? controller.pause() : controller.resume();
      if (!config_.speed_zones.empty()) limitSpeed(controller, config_.maxSpeedAt(t));
      // The Controller on the reference itself, at its own time; the log keeps the reference at t.
      const ReferenceState<Scalar> ref = reference.evaluate(t, Side::kRight);
      const ControlOutput<Scalar> out =
          controller.step(t, m.position, m.heading, EvaluatedAt<Ref, Scalar>{reference, t, ref});
      const Command<Scalar> applied = controller.appliedCommand();
      const Scalar delivered_speed =
          stopped ? Scalar(0) : plant_.delivered(wheels, applied.speed, applied.yaw_rate).x();
      observe(Sample{k, t, pose, ref, out, applied, plant_.disturbance()(delivered_speed, pose.heading, t)});
      if (stopped)
        wheels.setZero();  // held still: the pose stays
      else
        pose = plant_.exactStep(pose, wheels, applied.speed, applied.yaw_rate, h, t);
      if (control && !control->completed(k)) return false;
    }
    if (control) control->finish(n);
    return true;
  }

  /// Runs the loop into `log` (resized once, before the first sample); false when cancelled
  /// through `control` (the log then holds the samples up to the stop).
  template <class Ref>
  bool run(const Ref& reference, Log& log, RunControl* control = nullptr) const {
    log.resize(samples());
    if (control) control->total = samples();
    return runWith(
        reference,
        [&](const Sample& s) {
          const Eigen::Index k = s.index;
          log.time(k) = static_cast<Scalar>(s.time);
          log.position.row(k) = s.pose.position.transpose();
          log.heading(k) = s.pose.heading.angle();
          log.reference.row(k) = s.reference.position.transpose();
          log.attitude_error(k) = s.output.tracker.attitude_error;
          log.speed(k) = s.applied.speed;
          log.yaw_rate(k) = s.applied.yaw_rate;
          log.requested_speed(k) = s.output.requested.speed;
          log.requested_yaw_rate(k) = s.output.requested.yaw_rate;
          log.disturbance.row(k) = s.disturbance.transpose();
          log.estimate.row(k) = s.output.disturbance_estimate.transpose();
          log.status(k) = static_cast<int>(s.output.status);
          log.saturated(k) = s.output.saturated ? 1 : 0;
        },
        control);
  }
  template <class Ref>
  Log run(const Ref& reference) const {
    Log log;
    run(reference, log);
    return log;
  }

 private:
  /// The speed limit in force, taken by the Controller where it changes.
  static void limitSpeed(Controller<Scalar>& controller, Scalar max_speed) {
    if (controller.config().limits.max_speed == max_speed) return;
    CommandLimits<Scalar> limits = controller.config().limits;
    limits.max_speed = max_speed;
    controller.setLimits(limits);
  }

  Config config_;
  Unicycle<Scalar> plant_;
};

using WheelStopd = WheelStop<double>;
using SpeedZoned = SpeedZone<double>;
using SampledSimulationConfigd = SampledSimulationConfig<double>;
using SampledSimulationConfigf = SampledSimulationConfig<float>;
using SampledLogd = SampledLog<double>;
using SampledLogf = SampledLog<float>;
using SampledSimulationd = SampledSimulation<double>;
using SampledSimulationf = SampledSimulation<float>;

}  // namespace unicycle
