// The limits a trajectory is timed under (TrajectoryConstraints) and the speed they allow at a
// curvature.
#pragma once

#include "unicycle/common.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace unicycle {

/// The limits a trajectory is timed under. Infinite means no such limit; speed, acceleration
/// and deceleration must be finite and positive.
template <class Scalar>
struct TrajectoryConstraints {
  static constexpr Scalar kNone = std::numeric_limits<Scalar>::infinity();

  Scalar max_speed = 1;                         ///< |v| ≤ v_max [m/s]
  Scalar max_acceleration = 1;                  ///< dv/dt ≤ a_max [m/s²]
  Scalar max_deceleration = 1;                  ///< −dv/dt ≤ d_max [m/s²]
  Scalar max_centripetal_acceleration = kNone;  ///< v² |κ| ≤ a_c [m/s²]
  Scalar max_yaw_rate = kNone;                  ///< |v κ| ≤ r_max [rad/s]
  Scalar max_wheel_speed = kNone;               ///< |v| (1 + |κ| b/2) / ρ ≤ ω_max [rad/s]
  Scalar track_width = Scalar(0.3);             ///< b [m], for the wheel speeds
  Scalar wheel_radius = Scalar(0.05);           ///< ρ [m], for the wheel speeds
  Scalar start_speed = 0;                       ///< [m/s], ≥ 0
  Scalar end_speed = 0;                         ///< [m/s], ≥ 0
  Scalar step = Scalar(0.01);                   ///< arc length between samples [m]
  /// A turn in place (Route): |r| ≤ min(r_max, ω_max ρ / (b/2), v_max / (b/2)) and
  /// |ṙ| ≤ min(this, 2 min(a_max, d_max) / b): each wheel within the limits the centre has.
  Scalar max_yaw_acceleration = kNone;  ///< |ṙ| in a turn in place [rad/s²]
  /// The robot drives the path backwards: it faces against the direction of travel, and the
  /// reference says so (ReferenceState::direction = kBackward; kForward otherwise).
  bool reversed = false;
  /// Shape the path for time: choose the curvature at each inner pose and each segment's tangent
  /// length (instead of zero and 1.2 × the chord) for the shortest duration under these limits
  /// (see Trajectory). Costs tens of milliseconds for 100 poses instead of under one.
  bool optimize_shape = false;

  /// The speed bound at curvature κ: the speed limit, v² |κ| ≤ a_c, |v κ| ≤ r_max and each
  /// wheel's |v| (1 + |κ| b/2) / ρ ≤ ω_max.
  Scalar speedLimit(Scalar kappa) const noexcept {
    const Scalar k = std::abs(kappa);
    Scalar v = max_speed;
    if (k > 0) {
      v = std::min(v, std::sqrt(max_centripetal_acceleration / k));
      v = std::min(v, max_yaw_rate / k);
    }
    v = std::min(v, max_wheel_speed * wheel_radius / (1 + k * track_width / 2));
    return v;
  }

  /// speedLimit(κ)², without its square roots (the shape search's timing).
  Scalar speedLimitSquared(Scalar kappa) const noexcept {
    const Scalar k = std::abs(kappa);
    Scalar v2 = max_speed * max_speed;
    if (k > 0) {
      v2 = std::min(v2, max_centripetal_acceleration / k);
      const Scalar yaw = max_yaw_rate / k;
      v2 = std::min(v2, yaw * yaw);
    }
    const Scalar wheel = max_wheel_speed * wheel_radius / (1 + k * track_width / 2);
    return std::min(v2, wheel * wheel);
  }

  /// The first problem (the field, its bound, its value), or none.
  [[nodiscard]] Problem validate() const noexcept {
    detail::Check check;
    check.positive("max_speed", max_speed)
        .atMost("max_speed", max_speed, kLargestMagnitude)
        .positive("max_acceleration", max_acceleration)
        .atMost("max_acceleration", max_acceleration, kLargestMagnitude)
        .positive("max_deceleration", max_deceleration)
        .atMost("max_deceleration", max_deceleration, kLargestMagnitude);
    const std::pair<const char*, Scalar> limits[] = {{"max_centripetal_acceleration", max_centripetal_acceleration},
                                                     {"max_yaw_rate", max_yaw_rate},
                                                     {"max_wheel_speed", max_wheel_speed},
                                                     {"max_yaw_acceleration", max_yaw_acceleration}};
    for (const auto& [name, value] : limits) check.that(value > 0, name, "must be > 0 (infinity for none)", value);
    return check.positive("track_width", track_width)
        .atMost("track_width", track_width, kLargestMagnitude)
        .positive("wheel_radius", wheel_radius)
        .atMost("wheel_radius", wheel_radius, kLargestMagnitude)
        .inRange("start_speed", start_speed, 0, double(max_speed), "", "max_speed")
        .inRange("end_speed", end_speed, 0, double(max_speed), "", "max_speed")
        .positive("step", step)
        .inRange("step", step, 1e-4, 1, "m")
        .problem();
  }
};

using TrajectoryConstraintsd = TrajectoryConstraints<double>;
using TrajectoryConstraintsf = TrajectoryConstraints<float>;

}  // namespace unicycle
