// What one period of the Controller returns: the lean StepResult a real-time loop acts on, and
// the full ControlOutput with every intermediate of the law.
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/estimates.hpp"
#include "unicycle/limits.hpp"
#include "unicycle/tracker.hpp"

namespace unicycle {

template <class Scalar>
struct ControlOutput {
  Command<Scalar> command;    ///< to the actuators: limited, zero on a fault
  Command<Scalar> requested;  ///< the tracker's (v, r) before the limits
  bool saturated = false;
  TrackerOutput<Scalar> tracker;
  Vector2<Scalar> disturbance_estimate = Vector2<Scalar>::Zero();       ///< δ̂
  Vector2<Scalar> disturbance_rate_estimate = Vector2<Scalar>::Zero();  ///< δ̂'
  /// Every component of the estimate (drift and drift rate alone for the paper's estimator).
  DisturbanceEstimate<Scalar> estimate;
  Status status = Status::kOk;
};

/// The lean result of one period (Controller::command): what a real-time loop acts on. The
/// full ControlOutput, with every intermediate of the law, comes from Controller::step.
template <class Scalar>
struct StepResult {
  Command<Scalar> command;  ///< to the actuators: limited, zero on a fault
  Status status = Status::kOk;
  bool saturated = false;
};

}  // namespace unicycle
