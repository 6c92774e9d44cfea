// A planner's poses as one reference (Route): drives, reversals and turns in place in sequence.
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/plant.hpp"
#include "unicycle/reference.hpp"
#include "unicycle/so2.hpp"
#include "unicycle/trajectory/constraints.hpp"
#include "unicycle/trajectory/trajectory.hpp"
#include "unicycle/trajectory/turn_in_place.hpp"
#include "unicycle/trajectory/waypoints.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace unicycle {

/// A route through the robot's poses, as a planner gives them (the heading is the way the robot
/// faces): drives, reversals and turns in place, each leg timed under the constraints.
///
///   - Consecutive poses at one point (closer than 1e-6 m): a turn in place between their headings,
///     the shorter way (left for exactly half a turn), under the turn limits of
///     TrajectoryConstraints::max_yaw_acceleration.
///   - A segment from pose i to pose i+1 whose chord d points against the poses, dᵀ(f_i + f_{i+1}) < 0
///     (f the facing direction), is driven backwards; otherwise forwards.
///   - Consecutive segments driven the same way form one leg: a Trajectory, started and ended at
///     rest where the route stops (a turn, a change of direction), at start_speed and end_speed
///     at the route's ends.
/// The reference says each leg's direction (kForward, kBackward) and, in a turn, its heading and
/// yaw rate. Where legs meet the reference is at rest: the robot stops, turns, sets off.
template <class Scalar_>
class Route {
 public:
  using Scalar = Scalar_;
  using Vector = Vector2<Scalar>;
  using Constraints = TrajectoryConstraints<Scalar>;

  enum class Kind : int { kDrive = 0, kTurn = 1 };
  struct Leg {
    Kind kind;
    Time start;
    Time duration;
    std::size_t index;  ///< into drives() or turns()
    std::size_t first_pose, last_pose;
  };

  /// `through_points`: the inner headings were chosen by posesThrough (WPILib's waypoints), and
  /// each drive takes the faster of its searched shape and WPILib's cubic (trajectoryThrough).
  Route(const std::vector<Pose<Scalar>>& poses, const Constraints& constraints, bool through_points = false);

  /// Whether the drives were made through points (the constructor's `through_points`).
  bool throughPoints() const noexcept { return through_points_; }

  const Constraints& constraints() const noexcept { return constraints_; }
  const std::vector<Pose<Scalar>>& poses() const noexcept { return poses_; }
  const std::vector<Leg>& legs() const noexcept { return legs_; }
  const std::vector<Trajectory<Scalar>>& drives() const noexcept { return drives_; }
  const std::vector<TurnInPlace<Scalar>>& turns() const noexcept { return turns_; }
  Time duration() const noexcept { return duration_; }

  /// The reference state at t: the leg t is in (the later one at a junction for Side::kRight),
  /// in its own time. Before the start, the first leg's start; after the end, the last leg's end.
  ReferenceState<Scalar> evaluate(Time t, Side side = Side::kLeft) const noexcept {
    const Leg& leg = legs_[legAt(t, side)];
    Time tau = std::max(t - leg.start, Time(0));
    if (&leg != &legs_.back()) tau = std::min(tau, leg.duration);  // after the end: as the last leg says
    if (leg.kind == Kind::kTurn) return turns_[leg.index].evaluate(tau);
    return drives_[leg.index].evaluate(tau);
  }

  /// The route as one PiecewisePolynomial: each drive's segments (with its direction), each
  /// turn's (with its heading), holding the end.
  PiecewisePolynomial<Scalar> reference() const;

 private:
  /// Whether segment i → i+1 points against the poses: dᵀ(f_i + f_{i+1}) < 0.
  bool isBackward(std::size_t i) const noexcept {
    const Vector d = poses_[i + 1].position - poses_[i].position;
    return d.dot(poses_[i].heading.forward() + poses_[i + 1].heading.forward()) < 0;
  }
  std::size_t legAt(Time t, Side side) const noexcept {
    // the first leg whose end is ≥ t (kLeft) or > t (kRight)
    std::size_t k = 0;
    const auto it = std::upper_bound(starts_.begin(), starts_.end(), t);
    if (it != starts_.begin()) k = static_cast<std::size_t>(it - starts_.begin()) - 1;
    if (side == Side::kLeft && k > 0 && t == starts_[k]) --k;
    return k;
  }

  std::vector<Pose<Scalar>> poses_;
  Constraints constraints_;
  std::vector<Leg> legs_;
  std::vector<Time> starts_;
  std::vector<Trajectory<Scalar>> drives_;
  std::vector<TurnInPlace<Scalar>> turns_;
  Time duration_ = 0;
  bool through_points_ = false;
};

template <class Scalar_>
Route<Scalar_>::Route(const std::vector<Pose<Scalar>>& poses, const Constraints& constraints, bool through_points)
    : poses_(poses),
      constraints_((detail::require(constraints.validate()), constraints)),
      through_points_(through_points) {
  if (constraints.reversed)
    detail::fail("reversed", "must be false for a Route: its poses' headings say which way each segment is driven");
  if (poses.size() < 2) detail::fail("poses", "must hold at least 2 poses, got " + std::to_string(poses.size()));
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const std::string name = "poses[" + std::to_string(i) + "]";
    detail::require(poses[i].validate(name));
    if (!detail::allInRange<Scalar>({poses[i].position.x(), poses[i].position.y()}))
      detail::fail(name + ".position", "must be within ±1e9 m");
  }
  const Scalar half = constraints.track_width / 2;
  const Scalar turn_rate =
      std::min({constraints.max_yaw_rate, constraints.max_wheel_speed * constraints.wheel_radius / half,
                constraints.max_speed / half});
  const Scalar turn_acceleration = std::min(
      constraints.max_yaw_acceleration, std::min(constraints.max_acceleration, constraints.max_deceleration) / half);
  Time t = 0;
  std::size_t i = 0;
  while (i + 1 < poses.size()) {
    const Vector d = poses[i + 1].position - poses[i].position;
    if (d.norm() < Scalar(1e-6)) {  // a turn in place
      const Scalar angle = (poses[i].heading.inverse() * poses[i + 1].heading).log();
      if (std::abs(angle) > Scalar(1e-9)) {
        turns_.emplace_back(poses[i].position, poses[i].heading, angle, turn_rate, turn_acceleration);
        legs_.push_back({Kind::kTurn, t, turns_.back().duration(), turns_.size() - 1, i, i + 1});
        t += turns_.back().duration();
      }
      ++i;
      continue;
    }
    // a drive: as many segments as go the same way
    const bool backward = isBackward(i);
    std::size_t j = i + 1;
    while (j + 1 < poses.size() && (poses[j + 1].position - poses[j].position).norm() >= Scalar(1e-6) &&
           isBackward(j) == backward)
      ++j;
    std::vector<Pose<Scalar>> travel(poses.begin() + std::ptrdiff_t(i), poses.begin() + std::ptrdiff_t(j + 1));
    if (backward)
      for (Pose<Scalar>& p : travel) p.heading = p.heading.halfTurn();
    Constraints c = constraints;
    c.reversed = backward;
    c.start_speed = i == 0 ? constraints.start_speed : Scalar(0);
    c.end_speed = j + 1 == poses.size() ? constraints.end_speed : Scalar(0);
    try {
      if (through_points && travel.size() > 2) {
        std::vector<Vector> inner;
        for (std::size_t k = 1; k + 1 < travel.size(); ++k) inner.push_back(travel[k].position);
        drives_.push_back(trajectoryThrough(travel.front(), inner, travel.back(), c));
      } else {
        drives_.emplace_back(travel, c);
      }
    } catch (const std::invalid_argument& e) {  // the drive's own poses counted from its first
      std::string what = e.what();
      const std::string prefix = "unicycle: ";
      if (what.compare(0, prefix.size(), prefix) == 0) what.erase(0, prefix.size());
      detail::fail("poses[" + std::to_string(i) + ".." + std::to_string(j) + "]", "as a drive: " + what);
    }
    legs_.push_back({Kind::kDrive, t, drives_.back().duration(), drives_.size() - 1, i, j});
    t += drives_.back().duration();
    i = j;
  }
  if (legs_.empty()) detail::fail("poses", "must move or turn: every pose is the first one");
  starts_.reserve(legs_.size());
  for (const Leg& leg : legs_) starts_.push_back(leg.start);
  duration_ = t;
}

template <class Scalar_>
PiecewisePolynomial<Scalar_> Route<Scalar_>::reference() const {
  using PP = PiecewisePolynomial<Scalar>;
  std::vector<typename PP::Segment> segments;
  for (const Leg& leg : legs_) {
    if (leg.kind == Kind::kTurn) {
      turns_[leg.index].appendSegments(leg.start, segments);
      continue;
    }
    const Trajectory<Scalar>& drive = drives_[leg.index];
    const PP part = drive.reference();
    for (typename PP::Segment seg : part.segments()) {
      seg.start = static_cast<Scalar>(leg.start + Time(seg.start));
      seg.end = static_cast<Scalar>(leg.start + Time(seg.end));
      seg.direction = drive.direction();
      segments.push_back(seg);
    }
  }
  for (std::size_t k = 1; k < segments.size(); ++k) segments[k].start = segments[k - 1].end;  // exactly contiguous
  return PP(std::move(segments), AfterEnd::kHold);
}

using Routed = Route<double>;
using Routef = Route<float>;

}  // namespace unicycle
