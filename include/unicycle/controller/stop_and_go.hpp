// Stop and go (ControllerConfig::stop_speed, stop_tolerance): when the robot is stopped, the
// heading it holds there, and the heading it takes setting off or coming to rest.
// docs/design-notes.md, "Stops".
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/controller/config.hpp"
#include "unicycle/controller/direction_of_travel.hpp"
#include "unicycle/controller/heading_geometry.hpp"
#include "unicycle/controller/state.hpp"
#include "unicycle/estimates.hpp"
#include "unicycle/reference.hpp"
#include "unicycle/so2.hpp"

#include <cmath>

namespace unicycle::controller {

template <class Scalar>
struct StopAndGo {
  using Vector = Vector2<Scalar>;
  using Config = ControllerConfig<Scalar>;
  using Travel = typename DirectionOfTravel<Scalar>::Travel;

  /// Stopped: the reference slower than stop_speed and the robot within stop_tolerance of it, or
  /// within twice that if it was stopped already (hysteresis).
  UNICYCLE_HOT_INLINE static bool stopped(const Config& config, const ControllerMemory<Scalar>& m,
                                          const ReferenceState<Scalar>& reference, const Vector& position) noexcept {
    const Scalar tolerance = (m.stopped ? 2 : 1) * config.stop_tolerance;
    return reference.velocity.squaredNorm() < config.stop_speed * config.stop_speed &&
           (position - reference.position).squaredNorm() <= tolerance * tolerance;
  }

  /// Stopped with a drift estimate above stop_speed to push against: the position comes first and
  /// the reference's own heading waits.
  UNICYCLE_HOT_INLINE static bool againstDrift(const Config& config, bool stopped, const Vector& drift) noexcept {
    return stopped && drift.squaredNorm() > config.stop_speed * config.stop_speed;
  }

  /// The heading held this period: the one the robot stopped with, or, stopped in the direction
  /// of travel and not driving backwards, towards Ẋ_d − δ̂ (the move about to set off, the drift to
  /// push against), so that it turns in place before it is fast enough to leave the stop. A
  /// reference that passes through rest to reverse keeps the direction and is not turned towards.
  UNICYCLE_HOT_INLINE static SO2<Scalar> heldHeading(const Config& config, const ControllerMemory<Scalar>& m,
                                                     const DirectionOfTravel<Scalar>& travel_rule, const Travel& travel,
                                                     bool stopped, bool drifting,
                                                     const ReferenceState<Scalar>& reference,
                                                     const SO2<Scalar>& heading, const Vector& drift,
                                                     const DisturbanceEstimate<Scalar>& estimate,
                                                     Scalar minimum_speed) noexcept {
    SO2<Scalar> held = stopped && !m.stopped ? heading : m.held;
    if (stopped && config.mode == HeadingMode::kDirectionOfTravel && travel.direction != Direction::kBackward &&
        (!reference.has_heading || drifting) &&
        !(travel.direction == Direction::kForward &&
          travel_rule.reversesAgainst(reference.velocity, reference.velocity.norm(), travel.memory))) {
      // Towards Ẋ_d − δ̂, the drift taken off only above stop_speed; a reference coming to rest
      // is followed only while it is faster than the drift estimate.
      const Scalar minimum2 = minimum_speed * minimum_speed;
      const Vector aim = drifting ? Vector(reference.velocity - drift) : reference.velocity;
      const Scalar aim2 = aim.squaredNorm(), speed2 = reference.velocity.squaredNorm();
      const bool worth_following = reference.velocity.dot(reference.acceleration) >= 0 || speed2 > drift.squaredNorm();
      if ((drifting || (worth_following && speed2 > minimum2)) && aim2 > minimum2)
        held = headingAlong(aim, Scalar(1) / std::sqrt(aim2), estimate.body_slip, estimate.speed_scale, Scalar(1));
    }
    return held;
  }

  /// Setting off or coming to rest (slower than twice stop_speed and passing through that band
  /// within about reversal_window, or braking to rest within half of it): true, with `slow` the
  /// reference for the tracker's held branch, `to_track` with a heading along Ẋ_d (less the
  /// drift estimate above stop_speed) and its rate. There u/‖u‖ is mostly the position's noise.
  /// `reference` is Ẋ_d as given, `to_track` where the law looks.
  static bool slowHeading(const Config& config, const ReferenceState<Scalar>& reference,
                          const ReferenceState<Scalar>& to_track, const DisturbanceEstimate<Scalar>& estimate,
                          Direction direction, ReferenceState<Scalar>& slow) noexcept {
    const Scalar slow_speed = 2 * config.stop_speed, stop2 = config.stop_speed * config.stop_speed;
    const Scalar speed2 = reference.velocity.squaredNorm();
    const Scalar tangential = reference.acceleration.dot(reference.velocity);  // ‖Ẋ_d‖ · its rate
    const bool passing =
        speed2 < slow_speed * slow_speed &&
        tangential * tangential * config.reversal_window * config.reversal_window >= slow_speed * slow_speed * speed2;
    // Braking to rest within half the reversal window: there r_d = (u × u̇)/‖u‖² would swing R
    // about the last millimetres of error as ‖u‖ shrinks.
    const Scalar horizon = config.reversal_window / 2;
    const bool braking = tangential < 0 && speed2 <= horizon * -tangential;
    if (!(passing || braking)) return false;
    const bool against = estimate.drift.squaredNorm() >= stop2;
    // Where the law looks the reference may already be below stop_speed as it comes to rest: Ẋ_d
    // as given then (where u/‖u‖ would be the position error alone).
    const ReferenceState<Scalar>& along = to_track.velocity.squaredNorm() >= stop2 ? to_track : reference;
    const Vector w = against ? Vector(along.velocity - estimate.drift) : along.velocity;
    const Vector w_dot = against ? Vector(along.acceleration - estimate.drift_rate) : along.acceleration;
    const Scalar w2 = w.squaredNorm();
    if (!(w2 >= stop2)) return false;
    slow = to_track;
    slow.has_heading = true;  // the tracker's held branch: R_d = this heading, r_d = its rate
    slow.heading = headingAlong(w, Scalar(1) / std::sqrt(w2), estimate.body_slip, estimate.speed_scale,
                                direction == Direction::kBackward ? Scalar(-1) : Scalar(1));
    slow.yaw_rate = directionRate(w, w_dot);
    return true;
  }
};

}  // namespace unicycle::controller
