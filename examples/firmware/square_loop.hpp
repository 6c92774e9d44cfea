// The paper's square closed loop (Section 4) as a firmware runs it: a float Controller against
// the plant with the paper's slip, from X(0) = 0 and θ(0) = 60°, one command per period. The
// firmware (main.cpp) and its host twin (host.cpp) compile this same code.
#pragma once

#include <unicycle/controller.hpp>
#include <unicycle/plant.hpp>
#include <unicycle/references.hpp>

#include <cmath>
#include <cstddef>

namespace firmware {

using Config = unicycle::ControllerConfig<float>;

struct Setting {
  const char* name;
  Config config;
};

/// The configurations measured: the paper's; the default (its estimates, direction of travel,
/// the yaw-rate filter, progress regulation, traction monitoring); the default with the drift
/// alone and with each extended estimate alone over it; the default with the lag learned from the
/// translation alone; the default with the speed scale it leaves off.
constexpr std::size_t kSettings = 8;
inline Setting setting(std::size_t i) {
  constexpr const char* kNames[kSettings] = {"paper",
                                             "default",
                                             "default,drift_only",
                                             "default,drift+body_slip",
                                             "default,drift+yaw_bias",
                                             "default,drift+yaw_scale",
                                             "default,no_yaw_lag",
                                             "default+speed_scale"};
  Config c = i == 0 ? Config::paper() : Config();
  if (i >= 2 && i <= 5) {
    c.estimator_model = unicycle::EstimatorModel<float>::paper();
    c.estimator_model.body_slip = i == 3;
    c.estimator_model.yaw_bias = i == 4;
    c.estimator_model.yaw_scale = i == 5;
  }
  if (i == 6) c.estimator_model.yaw_lag = false;  // the lag from the translation alone
  c.estimator_model.speed_scale = i == 7;
  return {kNames[i], c};
}

struct Result {
  float final_error = 0;  ///< |X − X_d| at the end [m]
  float worst_error = 0;  ///< the largest |X − X_d| over the last 10 s [m]
  long periods = 0;
  long faults = 0;  ///< periods whose status was a fault
};

constexpr double kDuration = 120;  ///< the square's four sides of 30 s

/// Runs the loop; `probe.begin()` and `probe.end()` bracket each period's command (the
/// firmware counts instructions there).
template <class Probe>
Result runSquare(const Config& config, Probe& probe) {
  using Vector = unicycle::Vector2<float>;
  unicycle::Controller<float> controller(config);
  const auto square = unicycle::references::square<float>();
  const unicycle::Unicycle<float> robot(unicycle::Disturbance<float>::paper());
  unicycle::Pose<float> state{Vector::Zero(), unicycle::SO2<float>(unicycle::detail::pi<float>() / 3)};
  controller.reset(state.position, state.heading);
  Result out;
  out.periods = std::lround(kDuration / double(config.period));
  for (long k = 0; k < out.periods; ++k) {
    const unicycle::Time t = double(k) * double(config.period);
    probe.begin();
    const auto result = controller.command(t, state.position, state.heading, square);
    probe.end();
    if (unicycle::isFault(result.status)) ++out.faults;
    state = robot.exactStep(state, result.command.speed, result.command.yaw_rate, config.period, t);
    const unicycle::Time next = t + double(config.period);
    const float error = (state.position - square.evaluate(next).position).norm();
    if (next > kDuration - 10) out.worst_error = std::max(out.worst_error, error);
    out.final_error = error;
  }
  return out;
}

}  // namespace firmware
