// What one period of the Controller returns: the lean StepResult a real-time loop acts on, and
// the full ControlOutput with every intermediate of the law.
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/controller/traction.hpp"
#include "unicycle/estimates.hpp"
#include "unicycle/limits.hpp"
#include "unicycle/tracker.hpp"

#include <limits>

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
  /// The reference time τ tracked and its lag t − τ behind the caller's clock (step(t, ...);
  /// NaN and 0 otherwise, controller/progress.hpp).
  Time reference_time = std::numeric_limits<Time>::quiet_NaN();
  Time lag = 0;
  /// Traction is lost (controller/traction.hpp; the status is then kTractionLost), and the
  /// residuals it is told by: translational in the body frame [m/s], of the heading's rate [rad/s].
  bool traction_lost = false;
  Vector2<Scalar> traction_residual = Vector2<Scalar>::Zero();
  Scalar traction_yaw_residual = 0;
};

/// The lean result of one period (Controller::command): what a real-time loop acts on. The
/// full ControlOutput, with every intermediate of the law, comes from Controller::step.
template <class Scalar>
struct StepResult {
  Command<Scalar> command;  ///< to the actuators: limited, zero on a fault
  Status status = Status::kOk;
  bool saturated = false;
  Time reference_time = std::numeric_limits<Time>::quiet_NaN();  ///< τ, as ControlOutput's
  Time lag = 0;                                                  ///< t − τ, as ControlOutput's
  bool traction_lost = false;                                    ///< as ControlOutput's
};

namespace controller {

/// The full output of an accepted period (step(), not command()); kExtended: the estimates are
/// the extended estimator's `components`, else the paper's δ̂ and δ̂'.
template <bool kExtended, class Scalar>
UNICYCLE_HOT_INLINE void report(ControlOutput<Scalar>& out, const SO2<Scalar>& heading,
                                const LimitedCommand<Scalar>& limited, const Command<Scalar>& requested,
                                const TrackerOutput<Scalar>& law, const DisturbanceEstimate<Scalar>& components,
                                const Vector2<Scalar>& disturbance, const Vector2<Scalar>& disturbance_rate,
                                Status status, const typename Traction<Scalar>::Next& traction) noexcept {
  out.command = limited.command;
  out.requested = requested;
  out.saturated = limited.saturated;
  out.tracker = law;
  if constexpr (kExtended) {
    out.estimate = components;
    out.disturbance_estimate = components.at(limited.command.speed, heading);
    out.disturbance_rate_estimate = components.drift_rate;
  } else {
    out.estimate.drift = out.disturbance_estimate = disturbance;
    out.estimate.drift_rate = out.disturbance_rate_estimate = disturbance_rate;
  }
  out.status = status;
  out.traction_lost = traction.lost;
  out.traction_residual = traction.residual;
  out.traction_yaw_residual = traction.yaw_residual;
}

}  // namespace controller
}  // namespace unicycle
