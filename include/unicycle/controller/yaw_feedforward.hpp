// The yaw-rate filter's stage (ControllerConfig::yaw_rate_filter_time): r = ω_ff + filter(r − ω_ff),
// with ω_ff the rate at which the law heads with the robot on the reference, and with the
// actuator lag estimated, r led by τ̂ ω̇_ref. docs/design-notes.md, "The yaw-rate filter".
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/controller/config.hpp"
#include "unicycle/controller/heading_geometry.hpp"
#include "unicycle/controller/state.hpp"
#include "unicycle/estimates.hpp"
#include "unicycle/reference.hpp"
#include "unicycle/yaw_rate_filter.hpp"

namespace unicycle::controller {

template <class Scalar>
struct YawFeedforward {
  using Vector = Vector2<Scalar>;

  /// Where the law looked, for ω_ff: the reference's velocity and acceleration, the drift
  /// estimate and its rate there, and the speed the law commanded. The baselines, which use no
  /// estimate, leave the drift at zero.
  struct Inputs {
    Vector velocity, acceleration;
    Vector drift = Vector(Scalar(0), Scalar(0)), drift_rate = Vector(Scalar(0), Scalar(0));
    Scalar speed = 0;
  };

  /// The stage's memory after this period (committed with the step).
  struct Next {
    Scalar feedforward = 0, stage = 0, lead = 0, reference_rate = 0;
  };

  /// The filtered yaw rate for the law's `yaw_rate`, the filter run from the last command sent
  /// less its feedforward and lead (so that a limit that clipped r is not wound up); `next`
  /// receives the stage's memory. `cancelled` holds the yaw-rate bias and scale the law cancels
  /// (none for the baselines). With the filter off, `yaw_rate` as it is.
  UNICYCLE_HOT_INLINE static Scalar apply(const ControllerConfig<Scalar>& config, const YawRateFilter<Scalar>& filter,
                                          const ControllerMemory<Scalar>& m, Scalar last_sent_yaw_rate,
                                          const Inputs& in, const DisturbanceEstimate<Scalar>& cancelled,
                                          const ReferenceState<Scalar>& reference, Scalar actuator_lag, Scalar yaw_rate,
                                          Next& next) noexcept {
    if (!filter.enabled()) return yaw_rate;
    const Scalar stop2 = config.stop_speed * config.stop_speed;
    const bool leads = actuator_lag > 0;
    Scalar reference_rate = 0;  // ω_ref: the reference's own direction rate, without the drift
    Scalar feedforward = 0;
    if (in.velocity.squaredNorm() >= stop2) {
      // The direction of Ẋ_d − δ̂_w: its rate holds the drift's share of the turns, free of the
      // position and heading feedback, where measurement noise enters.
      Vector w = in.velocity - in.drift, w_dot = in.acceleration - in.drift_rate;
      const bool drifted = w.squaredNorm() >= stop2;
      if (!drifted) {
        w = in.velocity;
        w_dot = in.acceleration;
      }
      feedforward = directionRate(w, w_dot);
      if (leads) reference_rate = drifted ? directionRate(in.velocity, in.acceleration) : feedforward;
    } else if (reference.has_heading) {
      feedforward = reference_rate = reference.yaw_rate;  // a turn in place
    }
    feedforward = cancelled.yawRateFor(in.speed, feedforward);  // the bias and scale the law cancels
    next.feedforward = feedforward;
    Scalar out = feedforward + filter.apply(yaw_rate - feedforward, last_sent_yaw_rate - m.yaw_feedforward - m.yaw_lead,
                                            m.yaw_filter_stage, next.stage);
    if (leads) {
      // The wheels deliver r − τ ṙ: r leads by τ̂ ω̇_ref, after the filter.
      if (m.reference_acceleration_known) {
        next.lead = actuator_lag * (reference_rate - m.reference_rate) / config.period;
        out += next.lead;
      }
      next.reference_rate = reference_rate;
    }
    return out;
  }
};

}  // namespace unicycle::controller
