// The differential drive's kinematics: the Controller's body rates (v, r) to wheel angular
// speeds and back, and odometry from the wheels' turned angles.
//
//   ω_L = (v − r b/2) / ρ_L,   ω_R = (v + r b/2) / ρ_R,
//   v = (ρ_R ω_R + ρ_L ω_L) / 2,   r = (ρ_R ω_R − ρ_L ω_L) / b,
//
// with b the track width (wheel-contact distance) and ρ_L, ρ_R the wheel radii. Odometry over
// one sample takes the wheels' angle increments Δφ and advances the pose along the arc they
// describe (exact for wheel speeds constant over the sample: the plant's exact step without
// disturbance).
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/limits.hpp"
#include "unicycle/plant.hpp"
#include "unicycle/so2.hpp"

namespace unicycle {

template <class Scalar_>
class DifferentialDrive {
 public:
  using Scalar = Scalar_;
  using Vector = Vector2<Scalar>;

  /// Throws std::invalid_argument naming the argument unless the track width and both radii are
  /// positive, finite and at most kLargestMagnitude.
  DifferentialDrive(Scalar track_width, Scalar left_radius, Scalar right_radius)
      : track_(track_width), left_(left_radius), right_(right_radius) {
    detail::requirePositive("track_width", track_width);
    detail::requirePositive("left_radius", left_radius);
    detail::requirePositive("right_radius", right_radius);
    detail::requireAtMost("track_width", track_width, kLargestMagnitude);
    detail::requireAtMost("left_radius", left_radius, kLargestMagnitude);
    detail::requireAtMost("right_radius", right_radius, kLargestMagnitude);
  }
  DifferentialDrive(Scalar track_width, Scalar wheel_radius)
      : DifferentialDrive(track_width, wheel_radius, wheel_radius) {}

  Scalar trackWidth() const noexcept { return track_; }
  Scalar leftRadius() const noexcept { return left_; }
  Scalar rightRadius() const noexcept { return right_; }

  /// (ω_L, ω_R) [rad/s] for the body rates (v [m/s], r [rad/s]).
  Vector wheelSpeeds(Scalar speed, Scalar yaw_rate) const noexcept {
    return {(speed - yaw_rate * track_ / 2) / left_, (speed + yaw_rate * track_ / 2) / right_};
  }
  Vector wheelSpeeds(const Command<Scalar>& command) const noexcept {
    return wheelSpeeds(command.speed, command.yaw_rate);
  }

  /// (v, r) for the wheel angular speeds (ω_L, ω_R): the inverse of wheelSpeeds.
  Command<Scalar> bodyRates(const Vector& wheel_speeds) const noexcept {
    const Scalar left = left_ * wheel_speeds.x(), right = right_ * wheel_speeds.y();
    return {(right + left) / 2, (right - left) / track_};
  }

  /// The pose after the wheels turned by (Δφ_L, Δφ_R) [rad] at constant speeds: the arc of
  /// length Δs = (ρ_R Δφ_R + ρ_L Δφ_L)/2 turning by Δθ = (ρ_R Δφ_R − ρ_L Δφ_L)/b.
  Pose<Scalar> odometry(const Pose<Scalar>& pose, const Vector& wheel_angles) const noexcept {
    const Command<Scalar> d = bodyRates(wheel_angles);                          // (Δs, Δθ): rates over a unit time
    return Unicycle<Scalar>().exactStep(pose, d.speed, d.yaw_rate, Scalar(1));  // the plant's arc
  }

 private:
  Scalar track_, left_, right_;
};

using DifferentialDrived = DifferentialDrive<double>;
using DifferentialDrivef = DifferentialDrive<float>;

}  // namespace unicycle
