// A path through poses timed under the limits of a differential-drive robot (Trajectory): the
// geometry sampled along its arc length, then the fastest speed profile over the samples by the
// forward-backward pass. docs/design-notes.md, "Trajectories".
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/plant.hpp"
#include "unicycle/reference.hpp"
#include "unicycle/references.hpp"
#include "unicycle/so2.hpp"
#include "unicycle/trajectory/constraints.hpp"
#include "unicycle/trajectory/quintic_path.hpp"
#include "unicycle/trajectory/shape_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace unicycle {

/// A path through poses timed under constraints (see the top of this file).
template <class Scalar_>
class Trajectory {
 public:
  using Scalar = Scalar_;
  using Vector = Vector2<Scalar>;
  using Constraints = TrajectoryConstraints<Scalar>;

  /// One sample of the profile: arc length s, time t, speed v, the tangential acceleration over
  /// the interval that starts here, curvature κ, the path parameter g (segment + u) and
  /// dg/ds = 1/‖p'(u)‖ on the interval that starts here (`rate`) and ends here (`rate_before`):
  /// they differ at a pose, where one segment ends and the next begins.
  struct Sample {
    Scalar s;
    Time t;
    Scalar speed, acceleration, curvature, parameter, rate, rate_before;
  };

  Trajectory(const std::vector<Pose<Scalar>>& poses, const Constraints& constraints);
  /// Along `path` through `poses` as it is (no shape search).
  Trajectory(QuinticPath<Scalar> path, const std::vector<Pose<Scalar>>& poses, const Constraints& constraints)
      : path_(std::move(path)), poses_(poses), constraints_((detail::require(constraints.validate()), constraints)) {
    sampleGeometry();
    timeProfile();
  }

  /// The largest distance of the path's samples from the polyline through its poses [m].
  Scalar strayFromPoses() const noexcept {
    Scalar worst = 0;
    for (const Sample& q : samples_) {
      const Vector p = position(q);
      Scalar nearest = std::numeric_limits<Scalar>::infinity();
      for (std::size_t j = 0; j + 1 < poses_.size(); ++j) {
        const Vector a = poses_[j].position, ab = poses_[j + 1].position - a;
        const Scalar t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), Scalar(0), Scalar(1));
        nearest = std::min(nearest, (p - a - t * ab).squaredNorm());
      }
      worst = std::max(worst, nearest);
    }
    return std::sqrt(worst);
  }

  const Constraints& constraints() const noexcept { return constraints_; }
  /// kBackward for a reversed trajectory, kForward otherwise: it says which way the robot faces.
  Direction direction() const noexcept { return constraints_.reversed ? Direction::kBackward : Direction::kForward; }
  const QuinticPath<Scalar>& path() const noexcept { return path_; }
  /// The poses the path goes through.
  const std::vector<Pose<Scalar>>& poses() const noexcept { return poses_; }
  const std::vector<Sample>& samples() const noexcept { return samples_; }
  Time duration() const noexcept { return samples_.back().t; }
  Scalar length() const noexcept { return samples_.back().s; }

  /// The reference state at t: position, velocity v T, acceleration a T + v² κ N (T the unit
  /// tangent, N its left normal). Before the start, the start at rest (or at its start speed);
  /// after the end, the end moving on along its tangent at the end speed.
  ReferenceState<Scalar> evaluate(Time t, Side = Side::kLeft) const noexcept {
    const Sample& first = samples_.front();
    const Sample& last = samples_.back();
    if (!(t > first.t)) return stateAt(first.parameter, first.speed, 0, first.curvature, 0);
    if (!(t < last.t)) return stateAt(last.parameter, last.speed, 0, 0, static_cast<Scalar>(t - last.t) * last.speed);
    // the interval [t_i, t_{i+1}) holding t: from its time bucket's first interval on
    std::size_t i = bucket_[std::min(static_cast<std::size_t>(t / bucket_width_), bucket_.size() - 1)];
    while (times_[i + 1] <= t) ++i;
    const Sample& a = samples_[i];
    const Sample& b = samples_[i + 1];
    const Scalar tau = static_cast<Scalar>(t - a.t);
    const Scalar v = a.speed + a.acceleration * tau;
    const Scalar ds = b.s - a.s;
    const Scalar s = std::clamp(a.speed * tau + a.acceleration * tau * tau / 2, Scalar(0), ds);
    // g(s) by cubic Hermite interpolation with dg/ds at both ends: the position then moves at
    // the profile's speed to O(Δs³) along the interval.
    const Scalar x = s / ds, x2 = x * x, x3 = x2 * x;
    const Scalar g = (2 * x3 - 3 * x2 + 1) * a.parameter + (x3 - 2 * x2 + x) * ds * a.rate +
                     (-2 * x3 + 3 * x2) * b.parameter + (x3 - x2) * ds * b.rate_before;
    return stateAt(g, v, a.acceleration, std::numeric_limits<Scalar>::quiet_NaN(), 0);
  }

  /// The trajectory as a PiecewisePolynomial: quintic Hermite through every sample's position,
  /// velocity and acceleration (the mean of the two intervals' tangential accelerations at a
  /// sample), holding the end.
  PiecewisePolynomial<Scalar> reference() const;

  /// The heading of travel at a sample: the unit tangent's direction.
  SO2<Scalar> heading(const Sample& s) const noexcept {
    Vector p, dp, ddp;
    locate(s.parameter, p, dp, ddp);
    return SO2<Scalar>::fromCosSinUnchecked(dp.x() / dp.norm(), dp.y() / dp.norm());
  }
  /// The way the robot faces at a sample: the heading of travel, turned half a turn when reversed.
  SO2<Scalar> facing(const Sample& s) const noexcept {
    const SO2<Scalar> h = heading(s);
    return constraints_.reversed ? h.halfTurn() : h;
  }
  Vector position(const Sample& s) const noexcept {
    Vector p, dp, ddp;
    locate(s.parameter, p, dp, ddp);
    return p;
  }

 private:
  void locate(Scalar g, Vector& p, Vector& dp, Vector& ddp) const noexcept {
    const std::size_t n = path_.segments();
    std::size_t i = g <= 0 ? 0 : std::min(static_cast<std::size_t>(g), n - 1);
    path_.evaluate(i, g - Scalar(i), p, dp, ddp);
  }

  /// The state at path parameter g with speed v and tangential acceleration a; the curvature is
  /// recomputed when `kappa` is NaN; `ahead` moves the position on along the tangent.
  ReferenceState<Scalar> stateAt(Scalar g, Scalar v, Scalar a, Scalar kappa, Scalar ahead) const noexcept {
    Vector p, dp, ddp;
    locate(g, p, dp, ddp);
    const Vector tangent = dp / dp.norm();
    const Vector normal(-tangent.y(), tangent.x());
    if (std::isnan(kappa)) kappa = QuinticPath<Scalar>::curvature(dp, ddp);
    ReferenceState<Scalar> r;
    r.position = p + ahead * tangent;
    r.velocity = v * tangent;
    r.acceleration = a * tangent + v * v * kappa * normal;
    r.direction = direction();
    // the way the robot faces: along the tangent, against it when reversed (defined at rest too)
    r.has_heading = true;
    const SO2<Scalar> along = SO2<Scalar>::fromCosSinUnchecked(tangent.x(), tangent.y());
    r.heading = constraints_.reversed ? along.halfTurn() : along;
    r.yaw_rate = v * kappa;
    return r;
  }

  /// Samples every `step` of arc length, segment by segment, each segment's ends included; the
  /// arc length by Simpson's rule on ‖p'(u)‖ (two evaluations of the segment per sample).
  /// ‖p'(u)‖ of segment i, leaving p, p', p'' at u.
  Scalar parameterSpeed(std::size_t i, Scalar u, Vector& p, Vector& dp, Vector& ddp) const noexcept {
    path_.evaluate(i, u, p, dp, ddp);
    return dp.norm();
  }

  void sampleGeometry() {
    const Scalar step = constraints_.step;
    Vector p, dp, ddp;
    // Each segment's subdivision, then one allocation.
    std::vector<std::size_t> counts(path_.segments());
    std::size_t total = 1;
    for (std::size_t i = 0; i < path_.segments(); ++i) {
      auto speed = [&](Scalar u) { return parameterSpeed(i, u, p, dp, ddp); };
      // the largest ‖p'(u)‖ on 65 points, with a margin: Δs ≤ max ‖p'‖ Δu ≤ step
      Scalar fastest = 0;
      for (int k = 0; k <= 64; ++k) fastest = std::max(fastest, speed(Scalar(k) / 64));
      const Scalar m = std::max(Scalar(1), std::ceil(Scalar(1.1) * fastest / step));
      if (!(m <= Scalar(std::size_t(1) << 24)) || total + std::size_t(m) > (std::size_t(1) << 26))
        detail::fail("step", "gives more than 2^26 samples for this path; take a longer step");
      counts[i] = static_cast<std::size_t>(m);
      total += counts[i];
    }
    samples_.reserve(total);
    Scalar s = 0;
    for (std::size_t i = 0; i < path_.segments(); ++i) {
      auto speed = [&](Scalar u) { return parameterSpeed(i, u, p, dp, ddp); };
      const std::size_t m = counts[i];
      Scalar left = speed(0);
      if (i == 0)
        samples_.push_back({0, 0, 0, 0, QuinticPath<Scalar>::curvature(dp, ddp), 0, 1 / left, 1 / left});
      else
        samples_.back().rate = 1 / left;  // the pose: leaving along the new segment
      for (std::size_t k = 0; k < m; ++k) {
        const Scalar u0 = Scalar(k) / Scalar(m), u1 = Scalar(k + 1) / Scalar(m);
        const Scalar mid = speed((u0 + u1) / 2), right = speed(u1);  // p, p', p'' now at u1
        s += (u1 - u0) / 6 * (left + 4 * mid + right);
        left = right;
        samples_.push_back({s, 0, 0, 0, QuinticPath<Scalar>::curvature(dp, ddp), Scalar(i) + u1, 1 / right, 1 / right});
      }
    }
  }

  /// The speed bound of the constraints at curvature κ.
  Scalar speedLimit(Scalar kappa) const noexcept { return constraints_.speedLimit(kappa); }

  void timeProfile() {
    const Constraints& c = constraints_;
    const std::size_t n = samples_.size();
    for (auto& s : samples_) s.speed = speedLimit(s.curvature);
    if (c.start_speed > samples_.front().speed)
      detail::fail("start_speed", "exceeds what the constraints allow at the start of the path (" +
                                      detail::toText(samples_.front().speed) + " m/s)");
    if (c.end_speed > samples_.back().speed)
      detail::fail("end_speed", "exceeds what the constraints allow at the end of the path (" +
                                    detail::toText(samples_.back().speed) + " m/s)");
    samples_.front().speed = c.start_speed;
    samples_.back().speed = c.end_speed;
    for (std::size_t i = 0; i + 1 < n; ++i) {  // forwards: the acceleration limit
      const Scalar ds = samples_[i + 1].s - samples_[i].s;
      const Scalar v = samples_[i].speed;
      samples_[i + 1].speed = std::min(samples_[i + 1].speed, std::sqrt(v * v + 2 * c.max_acceleration * ds));
    }
    if (samples_.back().speed < c.end_speed * (1 - Scalar(1e-9)))
      detail::fail("end_speed", "cannot be reached from start_speed within the path at max_acceleration (at most " +
                                    detail::toText(samples_.back().speed) + " m/s)");
    for (std::size_t i = n - 1; i > 0; --i) {  // backwards: the deceleration limit
      const Scalar ds = samples_[i].s - samples_[i - 1].s;
      const Scalar v = samples_[i].speed;
      samples_[i - 1].speed = std::min(samples_[i - 1].speed, std::sqrt(v * v + 2 * c.max_deceleration * ds));
    }
    if (samples_.front().speed < c.start_speed * (1 - Scalar(1e-9)))
      detail::fail("end_speed", "cannot be reached from start_speed within the path at max_deceleration");
    Time t = 0;
    for (std::size_t i = 0; i + 1 < n; ++i) {
      Sample& a = samples_[i];
      const Sample& b = samples_[i + 1];
      const Scalar ds = b.s - a.s;
      a.t = t;
      a.acceleration = (b.speed * b.speed - a.speed * a.speed) / (2 * ds);
      t += Time(2 * ds / (a.speed + b.speed));
    }
    samples_.back().t = t;
    samples_.back().acceleration = 0;
    indexTimes();
  }

  /// The sample times apart from the samples (contiguous, for the search), and a table of
  /// equal time buckets, one per sample on average, each holding the interval its start is in:
  /// evaluate(t) starts there and steps on at most a few intervals, instead of a binary search
  /// through every sample.
  void indexTimes() {
    const std::size_t n = samples_.size();
    times_.resize(n);
    for (std::size_t i = 0; i < n; ++i) times_[i] = samples_[i].t;
    bucket_width_ = times_.back() / Time(n);
    bucket_.resize(n + 1);
    std::size_t i = 0;
    for (std::size_t k = 0; k <= n; ++k) {
      const Time start = Time(k) * bucket_width_;
      while (i + 2 < n && times_[i + 1] <= start) ++i;
      bucket_[k] = static_cast<std::uint32_t>(i);
    }
  }

  QuinticPath<Scalar> path_;
  /// `candidate` in place of the path, kept only if the trajectory it gives is faster.
  void tryPath(QuinticPath<Scalar> candidate);

  std::vector<Pose<Scalar>> poses_;
  Constraints constraints_;
  std::vector<Sample> samples_;
  std::vector<Time> times_;            // samples_[i].t
  std::vector<std::uint32_t> bucket_;  // the interval holding k · bucket_width_
  Time bucket_width_ = 1;
};

// Out of the class: in the compiled library's instantiation for code that links it (a member
// defined in its class is instantiated, to be considered for inlining, in every unit).
template <class Scalar_>
Trajectory<Scalar_>::Trajectory(const std::vector<Pose<Scalar>>& poses, const Constraints& constraints)
    : path_(poses), poses_(poses), constraints_((detail::require(constraints.validate()), constraints)) {
  sampleGeometry();
  timeProfile();
  if (constraints.optimize_shape && poses.size() > 1) {
    // The shape for time, kept only if the whole trajectory is faster than the default one
    // (its search improves each pose's and segment's own stretch of the path).
    std::vector<Scalar> curvatures, scales;
    shapeForTime(poses_, constraints_, curvatures, scales);
    tryPath(QuinticPath<Scalar>(poses, curvatures, scales));
  }
}

template <class Scalar_>
void Trajectory<Scalar_>::tryPath(QuinticPath<Scalar> candidate) {
  std::swap(path_, candidate);
  std::vector<Sample> before;
  std::swap(samples_, before);
  bool faster = false;
  try {
    sampleGeometry();
    timeProfile();
    faster = duration() < before.back().t;
  } catch (const std::invalid_argument&) {  // a shape the limits refuse: the present one stays
  }
  if (!faster) {
    std::swap(path_, candidate);
    std::swap(samples_, before);
    indexTimes();
  }
}

template <class Scalar_>
PiecewisePolynomial<Scalar_> Trajectory<Scalar_>::reference() const {
  std::vector<Scalar> times;  // fromSamples takes the scalar type
  std::vector<Vector> positions, velocities, accelerations;
  times.reserve(samples_.size());
  positions.reserve(samples_.size());
  velocities.reserve(samples_.size());
  accelerations.reserve(samples_.size());
  for (std::size_t i = 0; i < samples_.size(); ++i) {
    const Sample& s = samples_[i];
    const Scalar before = i > 0 ? samples_[i - 1].acceleration : s.acceleration;
    const Scalar after = i + 1 < samples_.size() ? s.acceleration : before;
    const ReferenceState<Scalar> r = stateAt(s.parameter, s.speed, (before + after) / 2, s.curvature, 0);
    times.push_back(static_cast<Scalar>(s.t));
    positions.push_back(r.position);
    velocities.push_back(r.velocity);
    accelerations.push_back(r.acceleration);
  }
  const PiecewisePolynomial<Scalar> path =
      references::fromSamples<Scalar>(times, positions, velocities, accelerations, AfterEnd::kHold);
  // The heading on each interval: a cubic Hermite of the angle turned, from the headings and yaw
  // rates v κ at its two samples.
  std::vector<typename PiecewisePolynomial<Scalar>::Segment> segments = path.segments();
  SO2<Scalar> next = facing(samples_[0]);
  for (std::size_t i = 0; i + 1 < samples_.size(); ++i) {
    auto& seg = segments[i];
    const SO2<Scalar> here = next;
    next = facing(samples_[i + 1]);
    const Scalar h = seg.end - seg.start, turned = (here.inverse() * next).log();
    const Scalar r0 = samples_[i].speed * samples_[i].curvature, r1 = samples_[i + 1].speed * samples_[i + 1].curvature;
    seg.has_heading = true;
    seg.heading = here;
    seg.turn.setZero();
    seg.turn(1) = r0;
    detail::cubicHermite(turned, r0, r1, h, seg.turn(2), seg.turn(3));
  }
  PiecewisePolynomial<Scalar> out(std::move(segments), AfterEnd::kHold);
  out.setDirection(direction());
  return out;
}

using Trajectoryd = Trajectory<double>;
using Trajectoryf = Trajectory<float>;

}  // namespace unicycle
