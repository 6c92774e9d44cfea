// The direction of travel (HeadingMode::kDirectionOfTravel): which way the robot drives, chosen
// from the reference's motion and changed only where the reference reverses or says so.
// docs/design-notes.md, "Direction of travel".
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/controller/config.hpp"
#include "unicycle/controller/state.hpp"
#include "unicycle/reference.hpp"
#include "unicycle/so2.hpp"

#include <cmath>

namespace unicycle::controller {

template <class Scalar>
class DirectionOfTravel {
 public:
  using Vector = Vector2<Scalar>;
  using Config = ControllerConfig<Scalar>;

  /// The direction in force: the remembered one under kDirectionOfTravel, the one-way mode's
  /// own, or kAny (Controller::direction()).
  static Direction inForce(HeadingMode mode, Direction remembered) noexcept {
    switch (mode) {
      case HeadingMode::kDirectionOfTravel:
        return remembered;
      case HeadingMode::kForwardOnly:
        return Direction::kForward;
      case HeadingMode::kBackwardOnly:
        return Direction::kBackward;
      default:
        return Direction::kAny;
    }
  }

  /// The direction's state after a period (committed with the step).
  struct Travel {
    Direction direction;
    Vector memory;     ///< the remembered unit direction of Ẋ_d (zero before the first motion)
    Scalar rest_time;  ///< how long the reference has been at rest
  };

  explicit DirectionOfTravel(const Config& config)
      : memory_gain_(-std::expm1(-config.period / config.reversal_window)),
        reversal_cos_(std::cos(config.reversal_angle)) {}

  static Travel current(const ControllerMemory<Scalar>& m) noexcept { return {m.direction, m.travel, m.rest_time}; }

  /// Ẋ_d (`velocity`, of norm `speed`) turned by more than reversal_angle against the remembered
  /// direction `memory`: a reversal of the reference.
  bool reversesAgainst(const Vector& velocity, Scalar speed, const Vector& memory) const noexcept {
    return velocity.dot(memory) < reversal_cos_ * memory.norm() * speed;
  }

  /// The direction after this period's reference. At a reversal it is the way the robot faces
  /// along the velocity it is to drive, Ẋ_d − K_P e − δ̂_w: the error's share only beyond
  /// stop_tolerance, the drift's only where the limits let the robot follow the turn the drift
  /// gives u (docs/design-notes.md). Not forced inline: the paper's path does not run it.
  Travel next(const Config& config, const ControllerMemory<Scalar>& m, const ReferenceState<Scalar>& reference,
              const Vector& position, const SO2<Scalar>& heading, const Vector& drift) const noexcept {
    Travel next = current(m);
    const Scalar speed2 = reference.velocity.squaredNorm();
    if (!(speed2 >= config.stop_speed * config.stop_speed)) {
      next.rest_time += config.period;
      // A stop: the next motion is driven forwards again (unless the reference says otherwise).
      if (next.rest_time > config.reversal_window) {
        next.direction = Direction::kAny;
        next.memory = Vector::Zero();
      }
    } else {
      next.rest_time = 0;
      const Vector now = reference.velocity / std::sqrt(speed2);
      if (next.direction == Direction::kAny) {
        next.direction = Direction::kForward;  // the first motion, or the first after a stop
        next.memory = now;
      } else if (reversesAgainst(now, Scalar(1), next.memory)) {
        next.direction = directionAtReversal(config, reference, now, position, heading, drift);
        next.memory = now;
      } else {
        next.memory += memory_gain_ * (now - next.memory);
      }
    }
    if (reference.direction != Direction::kAny) next.direction = reference.direction;
    return next;
  }

 private:
  /// At a reversal of Ẋ_d (unit direction `now`): the way the robot faces along Ẋ_d − K_P e − δ̂_w.
  static Direction directionAtReversal(const Config& config, const ReferenceState<Scalar>& reference, const Vector& now,
                                       const Vector& position, const SO2<Scalar>& heading,
                                       const Vector& drift) noexcept {
    const Scalar across = std::abs(now.x() * drift.y() - now.y() * drift.x());
    const Scalar along = std::abs(reference.acceleration.dot(now));
    // Whether the robot can follow the half turn the drift gives u as Ẋ_d passes through rest.
    const bool turn_followable = along <= config.limits.max_yaw_rate * across &&
                                 along * along <= config.limits.max_yaw_acceleration * across * across;
    const Vector error = position - reference.position;
    Vector drive = reference.velocity;
    if (error.squaredNorm() > config.stop_tolerance * config.stop_tolerance) drive -= config.tracker.kp * error;
    if (turn_followable && (drive - drift).squaredNorm() >= config.stop_speed * config.stop_speed) drive -= drift;
    return drive.dot(heading.forward()) >= 0 ? Direction::kForward : Direction::kBackward;
  }

  Scalar memory_gain_;   // 1 − exp(−h/window) of the direction memory
  Scalar reversal_cos_;  // cos(reversal_angle)
};

}  // namespace unicycle::controller
