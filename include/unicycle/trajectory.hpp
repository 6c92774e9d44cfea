// From a path to a trajectory: a curvature-continuous curve through poses, timed under the
// limits of a differential-drive robot.
//
//   1. Geometry: between consecutive poses (p_i, θ_i) a quintic Hermite segment with the pose's
//      direction as its tangent, of magnitude 1.2 × the chord (WPILib's choice), and zero second
//      derivative at the ends, so the curvature is 0 at every pose: continuous along the whole
//      path. A pose's heading is the direction of travel through it. Shaped for time
//      (TrajectoryConstraints::optimize_shape), each inner pose gets a curvature κ_i (the second
//      derivative κ_i ‖d‖² along the normal on both sides, so the curvature stays continuous) and
//      each segment a tangent length σ_j × its chord, chosen for the shortest time.
//   2. Time: the path sampled every `step` metres of arc length (Simpson's rule on ‖p'(u)‖), a
//      speed limit at each sample from the constraints (speed, centripetal acceleration,
//      yaw rate |v κ|, wheel speeds |v| (1 ± κ b/2) / ρ), then the forward-backward pass:
//      v_{i+1} ≤ √(v_i² + 2 a Δs) forwards, v_i ≤ √(v_{i+1}² + 2 d Δs) backwards. Between samples
//      the tangential acceleration is constant. Over the sampled path this profile is the
//      fastest that meets every constraint at every sample: each speed is the largest any
//      feasible profile can have there (the pass takes, at every sample, the minimum of the
//      bounds reachable from both ends).
//
// The Trajectory is a reference (evaluate(t) → position, velocity, acceleration, and the heading
// the robot faces with its yaw rate v κ, defined at rest too) with no allocation when evaluated,
// and reference() gives it as a PiecewisePolynomial (quintic Hermite through the samples, the
// heading a cubic Hermite of the angle) for everything that takes the library's references.
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/plant.hpp"
#include "unicycle/reference.hpp"
#include "unicycle/so2.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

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

  void validate() const {
    detail::requirePositive("max_speed", max_speed);
    detail::requireAtMost("max_speed", max_speed, kLargestMagnitude);
    detail::requirePositive("max_acceleration", max_acceleration);
    detail::requireAtMost("max_acceleration", max_acceleration, kLargestMagnitude);
    detail::requirePositive("max_deceleration", max_deceleration);
    detail::requireAtMost("max_deceleration", max_deceleration, kLargestMagnitude);
    auto limit = [](const char* name, Scalar value) {
      if (!(value > 0)) detail::fail(name, "must be > 0 (infinity for none), got " + detail::toText(value));
    };
    limit("max_centripetal_acceleration", max_centripetal_acceleration);
    limit("max_yaw_rate", max_yaw_rate);
    limit("max_wheel_speed", max_wheel_speed);
    limit("max_yaw_acceleration", max_yaw_acceleration);
    detail::requirePositive("track_width", track_width);
    detail::requireAtMost("track_width", track_width, kLargestMagnitude);
    detail::requirePositive("wheel_radius", wheel_radius);
    detail::requireAtMost("wheel_radius", wheel_radius, kLargestMagnitude);
    detail::requireFinite("start_speed", start_speed);
    detail::requireFinite("end_speed", end_speed);
    if (start_speed < 0 || start_speed > max_speed)
      detail::fail("start_speed",
                   "must be in [0, max_speed = " + detail::toText(max_speed) + "], got " + detail::toText(start_speed));
    if (end_speed < 0 || end_speed > max_speed)
      detail::fail("end_speed",
                   "must be in [0, max_speed = " + detail::toText(max_speed) + "], got " + detail::toText(end_speed));
    detail::requirePositive("step", step);
    if (step < Scalar(1e-4) || step > Scalar(1))
      detail::fail("step", "must be in [1e-4, 1] m, got " + detail::toText(step));
  }
};

/// Quintic Hermite segments through poses, the tangent at each pose along its heading.
template <class Scalar_>
class QuinticPath {
 public:
  using Scalar = Scalar_;
  using Vector = Vector2<Scalar>;
  static constexpr std::size_t kMaxPoses = std::size_t(1) << 20;

  /// Through `poses`, the curvature at pose i `curvatures[i]` (default 0) and the tangents of
  /// segment i `scales[i]` × its chord long (default 1.2, WPILib's choice).
  explicit QuinticPath(const std::vector<Pose<Scalar>>& poses, const std::vector<Scalar>& curvatures = {},
                       const std::vector<Scalar>& scales = {}) {
    if (poses.size() < 2) detail::fail("poses", "must hold at least 2 poses, got " + std::to_string(poses.size()));
    if (poses.size() > kMaxPoses)
      detail::fail("poses", "must hold at most 2^20 poses, got " + std::to_string(poses.size()));
    for (std::size_t i = 0; i < poses.size(); ++i) {
      const std::string name = "poses[" + std::to_string(i) + "]";
      poses[i].validate(name);
      if (!detail::allInRange<Scalar>({poses[i].position.x(), poses[i].position.y()}))
        detail::fail(name + ".position", "must be within ±1e9 m");
      if (i > 0 && (poses[i].position - poses[i - 1].position).norm() < Scalar(1e-6))
        detail::fail(name, "must be at least 1e-6 m from the pose before it (a turn in place is not a path)");
    }
    if (!curvatures.empty() && curvatures.size() != poses.size())
      detail::fail("curvatures", "must hold one per pose (" + std::to_string(poses.size()) + "), got " +
                                     std::to_string(curvatures.size()));
    if (!scales.empty() && scales.size() + 1 != poses.size())
      detail::fail("scales", "must hold one per segment (" + std::to_string(poses.size() - 1) + "), got " +
                                 std::to_string(scales.size()));
    curvatures_ = curvatures.empty() ? std::vector<Scalar>(poses.size(), Scalar(0)) : curvatures;
    scales_ = scales.empty() ? std::vector<Scalar>(poses.size() - 1, Scalar(1.2)) : scales;
    for (std::size_t i = 0; i < curvatures_.size(); ++i) {
      detail::requireFinite("curvatures[" + std::to_string(i) + "]", curvatures_[i]);
      detail::requireAtMost("curvatures[" + std::to_string(i) + "]", std::abs(curvatures_[i]), Scalar(1e6));
    }
    for (std::size_t i = 0; i < scales_.size(); ++i)
      detail::requireInRange("scales[" + std::to_string(i) + "]", scales_[i], 0.1, 10);
    segments_.reserve(poses.size() - 1);
    for (std::size_t i = 0; i + 1 < poses.size(); ++i)
      segments_.push_back(coefficients(poses[i], curvatures_[i], poses[i + 1], curvatures_[i + 1], scales_[i]));
  }

  using Segment = std::array<Vector, 6>;
  /// The quintic Hermite segment from pose a (curvature ka) to pose b (curvature kb): tangents
  /// along the headings, scale × the chord long, second derivatives κ ‖d‖² along the left normals
  /// (so that the curvature at each end is its κ, the same on both sides of a pose).
  static Segment coefficients(const Pose<Scalar>& a, Scalar ka, const Pose<Scalar>& b, Scalar kb,
                              Scalar scale) noexcept {
    const Vector p0 = a.position, p1 = b.position;
    const Scalar length = scale * (p1 - p0).norm();
    const Vector t0 = a.heading.forward(), t1 = b.heading.forward();
    const Vector d0 = length * t0, d1 = length * t1;
    const Vector a0 = ka * length * length * Vector(-t0.y(), t0.x());
    const Vector a1 = kb * length * length * Vector(-t1.y(), t1.x());
    Segment c;
    c[0] = p0;
    c[1] = d0;
    c[2] = a0 / 2;
    c[3] = 10 * (p1 - p0) - 6 * d0 - 4 * d1 - Scalar(1.5) * a0 + a1 / 2;
    c[4] = 15 * (p0 - p1) + 8 * d0 + 7 * d1 + Scalar(1.5) * a0 - a1;
    c[5] = 6 * (p1 - p0) - 3 * d0 - 3 * d1 - a0 / 2 + a1 / 2;
    return c;
  }
  static void evaluate(const Segment& c, Scalar u, Vector& p, Vector& dp, Vector& ddp) noexcept {
    p = c[0] + u * (c[1] + u * (c[2] + u * (c[3] + u * (c[4] + u * c[5]))));
    dp = c[1] + u * (2 * c[2] + u * (3 * c[3] + u * (4 * c[4] + u * 5 * c[5])));
    ddp = 2 * c[2] + u * (6 * c[3] + u * (12 * c[4] + u * 20 * c[5]));
  }

  /// The curvature at each pose and each segment's tangent length over its chord.
  const std::vector<Scalar>& curvatures() const noexcept { return curvatures_; }
  const std::vector<Scalar>& scales() const noexcept { return scales_; }

  std::size_t segments() const noexcept { return segments_.size(); }

  /// p, p', p'' of segment i at u ∈ [0, 1].
  void evaluate(std::size_t i, Scalar u, Vector& p, Vector& dp, Vector& ddp) const noexcept {
    evaluate(segments_[i], u, p, dp, ddp);
  }

  /// κ = (x' y'' − y' x'') / ‖p'‖³.
  static Scalar curvature(const Vector& dp, const Vector& ddp) noexcept {
    const Scalar n = dp.norm();
    return (dp.x() * ddp.y() - dp.y() * ddp.x()) / (n * n * n);
  }

 private:
  std::vector<Segment> segments_;
  std::vector<Scalar> curvatures_, scales_;
};

/// A polyline's corners as poses for a QuinticPath: each inner point where the polyline turns
/// becomes two poses, `cut` before and after it along its two segments, and the quintic segment
/// between them a bounded-curvature turn that passes the corner at `deviation` from it.
template <class Scalar>
struct RoundedCorners {
  std::vector<Pose<Scalar>> poses;
  /// Per inner point of the polyline: the distance by which the path passes it (0 where the
  /// polyline goes straight on), at most max_deviation.
  std::vector<Scalar> deviation;
  /// Per inner point: the distance from it to each of its two poses along the segments.
  std::vector<Scalar> cut;
};

/// The distance by which the quintic Hermite segment between (c − L t_in, t_in) and
/// (c + L t_out, t_out), tangents 1.2 × its chord and zero second derivatives, passes the
/// corner c, for a turn of φ between t_in and t_out: L sin(φ/2) (1 − ¾ cos(φ/2)), at the
/// segment's middle (p(½) = (p₀ + p₁)/2 + (5/32)(d₀ − d₁), on the bisector).
template <class Scalar>
Scalar cornerDeviation(Scalar cut, Scalar turn) noexcept {
  return cut * std::sin(turn / 2) * (1 - Scalar(0.75) * std::cos(turn / 2));
}

/// The poses of a polyline through `points` whose corners are turned with a deviation of at most
/// `max_deviation` [m] from each corner (less where the segments are too short for it: a corner
/// takes at most 45 % of each of its segments). The first and last poses face along the first
/// and last segments. Throws std::invalid_argument naming the argument: fewer than 2 points, a
/// non-finite point, two consecutive points closer than 1e-6 m, a turn of more than 170°
/// (a reversal is a reversed trajectory or a turn in place, not a corner), or max_deviation
/// not in (0, 1e6] m.
template <class Scalar>
RoundedCorners<Scalar> roundCorners(const std::vector<Vector2<Scalar>>& points, Scalar max_deviation) {
  using Vector = Vector2<Scalar>;
  const std::size_t n = points.size();
  if (n < 2) detail::fail("points", "must hold at least 2 points, got " + std::to_string(n));
  detail::requirePositive("max_deviation", max_deviation);
  detail::requireAtMost("max_deviation", max_deviation, Scalar(1e6));
  std::vector<Vector> direction(n - 1);
  std::vector<Scalar> length(n - 1);
  for (std::size_t i = 0; i < n; ++i) {
    detail::requireFinite("points[" + std::to_string(i) + "]", points[i]);
    if (i == 0) continue;
    length[i - 1] = (points[i] - points[i - 1]).norm();
    if (!(length[i - 1] >= Scalar(1e-6)))
      detail::fail("points[" + std::to_string(i) + "]", "must be at least 1e-6 m from the point before it");
    direction[i - 1] = (points[i] - points[i - 1]) / length[i - 1];
  }
  const Scalar degree = Scalar(3.14159265358979323846 / 180);
  auto facing = [](const Vector& p, const Vector& d) {
    return Pose<Scalar>{p, SO2<Scalar>::fromCosSinUnchecked(d.x(), d.y())};
  };
  RoundedCorners<Scalar> out;
  out.poses.push_back(facing(points[0], direction[0]));
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Vector in = direction[i - 1], out_dir = direction[i];
    const Scalar turn = std::abs(std::atan2(in.x() * out_dir.y() - in.y() * out_dir.x(), in.dot(out_dir)));
    if (turn > 170 * degree)
      detail::fail("points[" + std::to_string(i) + "]", "turns the polyline by " + detail::toText(turn / degree) +
                                                            "°, more than 170° (a reversal, not a corner)");
    if (turn < Scalar(1e-9)) {  // straight on: the point itself
      out.poses.push_back(facing(points[i], in));
      out.deviation.push_back(0);
      out.cut.push_back(0);
      continue;
    }
    const Scalar per_cut = cornerDeviation(Scalar(1), turn);  // the deviation is linear in the cut
    const Scalar cut = std::min(max_deviation / per_cut, Scalar(0.45) * std::min(length[i - 1], length[i]));
    out.poses.push_back(facing(points[i] - cut * in, in));
    out.poses.push_back(facing(points[i] + cut * out_dir, out_dir));
    out.deviation.push_back(cut * per_cut);
    out.cut.push_back(cut);
  }
  out.poses.push_back(facing(points[n - 1], direction[n - 2]));
  return out;
}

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

  /// The shape for time (Constraints::optimize_shape): coordinate descent over the curvature κ_i
  /// at each inner pose and the tangent length σ_j of each segment, each by golden-section search
  /// on the time to drive the segments it shapes (the pose's two, the segment itself): each
  /// segment on 48 intervals, the speed bounded by the constraints at every point and by the
  /// acceleration and deceleration from the ends, which are at the bound of their pose (or at
  /// the start and end speeds). κ_i within ±2 over the shorter chord beside the pose, σ_j within
  /// [0.5, 2]; four sweeps. Curvature stays continuous whatever the values: both segments at a
  /// pose take its κ.
  void shapeForTime(std::vector<Scalar>& curvatures, std::vector<Scalar>& scales) const;

  /// The speed bound of the constraints at curvature κ.
  Scalar speedLimit(Scalar kappa) const noexcept { return speedLimit(constraints_, kappa); }
  static Scalar speedLimit(const Constraints& c, Scalar kappa) noexcept {
    const Scalar k = std::abs(kappa);
    Scalar v = c.max_speed;
    if (k > 0) {
      v = std::min(v, std::sqrt(c.max_centripetal_acceleration / k));
      v = std::min(v, c.max_yaw_rate / k);
    }
    v = std::min(v, c.max_wheel_speed * c.wheel_radius / (1 + k * c.track_width / 2));
    return v;
  }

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
    : path_(poses), poses_(poses), constraints_((constraints.validate(), constraints)) {
  sampleGeometry();
  timeProfile();
  if (constraints.optimize_shape && poses.size() > 1) {
    // The shape for time, kept only if the whole trajectory is faster than the default one
    // (its search improves each pose's and segment's own stretch of the path).
    std::vector<Scalar> curvatures, scales;
    shapeForTime(curvatures, scales);
    QuinticPath<Scalar> shaped(poses, curvatures, scales);
    std::swap(path_, shaped);
    std::vector<Sample> before;
    std::swap(samples_, before);
    bool faster = false;
    try {
      sampleGeometry();
      timeProfile();
      faster = duration() < before.back().t;
    } catch (const std::invalid_argument&) {  // a shape the limits refuse: the default stays
    }
    if (!faster) {
      std::swap(path_, shaped);
      std::swap(samples_, before);
      indexTimes();
    }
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
    seg.turn(2) = (3 * turned / h - 2 * r0 - r1) / h;
    seg.turn(3) = (-2 * turned / h + r0 + r1) / (h * h);
  }
  PiecewisePolynomial<Scalar> out(std::move(segments), AfterEnd::kHold);
  out.setDirection(direction());
  return out;
}

template <class Scalar_>
void Trajectory<Scalar_>::shapeForTime(std::vector<Scalar>& curvatures, std::vector<Scalar>& scales) const {
  const std::size_t n = poses_.size();
  curvatures.assign(n, Scalar(0));
  scales.assign(n - 1, Scalar(1.2));
  std::vector<Scalar> chord(n - 1);
  for (std::size_t j = 0; j + 1 < n; ++j) chord[j] = (poses_[j + 1].position - poses_[j].position).norm();
  constexpr int kIntervals = 48;
  std::array<Scalar, 2 * kIntervals + 1> ds{}, limit{};
  // the time over segments [first, last] (at most two) with the current shape
  auto stretch = [&](std::size_t first, std::size_t last) {
    std::size_t m = 0;
    Vector p, dp, ddp;
    for (std::size_t j = first; j <= last; ++j) {
      const auto c =
          QuinticPath<Scalar>::coefficients(poses_[j], curvatures[j], poses_[j + 1], curvatures[j + 1], scales[j]);
      QuinticPath<Scalar>::evaluate(c, 0, p, dp, ddp);
      Scalar left = dp.norm();
      if (j == first) limit[m++] = speedLimit(constraints_, QuinticPath<Scalar>::curvature(dp, ddp));
      for (int k = 1; k <= kIntervals; ++k) {
        QuinticPath<Scalar>::evaluate(c, (Scalar(k) - Scalar(0.5)) / kIntervals, p, dp, ddp);
        const Scalar mid = dp.norm();
        QuinticPath<Scalar>::evaluate(c, Scalar(k) / kIntervals, p, dp, ddp);
        const Scalar right = dp.norm();
        ds[m - 1] = (left + 4 * mid + right) / (6 * kIntervals);  // Simpson's rule on ‖p'‖
        limit[m++] = speedLimit(constraints_, QuinticPath<Scalar>::curvature(dp, ddp));
        left = right;
      }
    }
    if (first == 0) limit[0] = std::min(limit[0], constraints_.start_speed);
    if (last + 2 == n) limit[m - 1] = std::min(limit[m - 1], constraints_.end_speed);
    for (std::size_t k = 0; k + 1 < m; ++k)
      limit[k + 1] = std::min(limit[k + 1], std::sqrt(limit[k] * limit[k] + 2 * constraints_.max_acceleration * ds[k]));
    for (std::size_t k = m - 1; k > 0; --k)
      limit[k - 1] =
          std::min(limit[k - 1], std::sqrt(limit[k] * limit[k] + 2 * constraints_.max_deceleration * ds[k - 1]));
    Scalar time = 0;
    for (std::size_t k = 0; k + 1 < m; ++k) time += 2 * ds[k] / std::max(limit[k] + limit[k + 1], Scalar(1e-12));
    return time;
  };
  // golden-section search of `value` in [lo, hi] on the time of segments [first, last]; the
  // best value found is kept only if it is faster than the present one
  auto search = [&](Scalar& value, Scalar lo, Scalar hi, std::size_t first, std::size_t last) {
    const Scalar kept = value;
    const Scalar now = stretch(first, last);
    auto at = [&](Scalar x) {
      value = x;
      return stretch(first, last);
    };
    const Scalar g = Scalar(0.6180339887498949);
    Scalar x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), f1 = at(x1), f2 = at(x2);
    for (int k = 0; k < 16; ++k) {
      if (f1 < f2) {
        hi = x2, x2 = x1, f2 = f1, x1 = hi - g * (hi - lo), f1 = at(x1);
      } else {
        lo = x1, x1 = x2, f1 = f2, x2 = lo + g * (hi - lo), f2 = at(x2);
      }
    }
    const Scalar best = (lo + hi) / 2;
    if (!(at(best) < now)) value = kept;
  };
  for (int sweep = 0; sweep < 4; ++sweep) {
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const Scalar range = 2 / std::min(chord[i - 1], chord[i]);
      search(curvatures[i], -range, range, i - 1, i);
    }
    for (std::size_t j = 0; j + 1 < n; ++j) search(scales[j], Scalar(0.5), Scalar(2), j, j);
  }
}

/// A turn in place at `position` from `heading` through the signed angle `angle`, timed as fast
/// as |r| ≤ rate and |ṙ| ≤ acceleration allow: r ramps up at the acceleration, cruises at the
/// rate (when the angle is long enough to reach it) and ramps down; r is continuous, ṙ jumps.
template <class Scalar_>
class TurnInPlace {
 public:
  using Scalar = Scalar_;
  using Vector = Vector2<Scalar>;

  TurnInPlace(const Vector& position, const SO2<Scalar>& heading, Scalar angle, Scalar rate, Scalar acceleration)
      : position_(position), heading_(heading), angle_(angle) {
    detail::requireFinite("position", position);
    detail::requireFinite("angle", angle);
    detail::requirePositive("rate", rate);
    detail::requirePositive("acceleration", acceleration);
    if (!(std::isfinite(rate) && std::isfinite(acceleration)))
      detail::fail("rate", "and acceleration must be finite for a turn in place");
    const Scalar size = std::abs(angle);
    sign_ = angle < 0 ? Scalar(-1) : Scalar(1);
    acceleration_ = acceleration;
    peak_ = std::min(rate, std::sqrt(size * acceleration));  // the triangle's peak when short
    ramp_ = peak_ / acceleration;
    cruise_ = peak_ > 0 ? std::max(Scalar(0), size / peak_ - ramp_) : Scalar(0);
  }

  Time duration() const noexcept { return Time(2 * ramp_ + cruise_); }
  const Vector& position() const noexcept { return position_; }
  const SO2<Scalar>& startHeading() const noexcept { return heading_; }
  Scalar angle() const noexcept { return angle_; }
  /// The largest |r| it reaches, and how long each ramp and the cruise last.
  Scalar peakRate() const noexcept { return peak_; }
  Scalar rampTime() const noexcept { return ramp_; }
  Scalar cruiseTime() const noexcept { return cruise_; }

  /// The angle turned φ, its rate and its acceleration at τ ∈ [0, duration] (clamped outside).
  void profile(Scalar tau, Scalar& phi, Scalar& rate, Scalar& acceleration) const noexcept {
    const Scalar a = sign_ * acceleration_, w = sign_ * peak_;
    tau = std::clamp(tau, Scalar(0), Scalar(duration()));
    if (tau < ramp_) {
      phi = a * tau * tau / 2;
      rate = a * tau;
      acceleration = a;
    } else if (tau < ramp_ + cruise_) {
      phi = w * ramp_ / 2 + w * (tau - ramp_);
      rate = w;
      acceleration = 0;
    } else {
      const Scalar left = Scalar(duration()) - tau;  // time to the end
      phi = angle_ - a * left * left / 2;
      rate = a * left;
      acceleration = left > 0 ? -a : Scalar(0);
    }
  }

  ReferenceState<Scalar> evaluate(Time tau) const noexcept {
    Scalar phi, rate, acceleration;
    profile(static_cast<Scalar>(tau), phi, rate, acceleration);
    ReferenceState<Scalar> r;
    r.position = position_;
    r.has_heading = true;
    r.heading = heading_ * SO2<Scalar>(phi);
    r.yaw_rate = rate;
    return r;
  }

  /// Its PiecewisePolynomial segments from `start`: the position held, the heading a quadratic in
  /// each phase (ramp up, cruise, ramp down), each phase's base heading where it begins.
  void appendSegments(Time start, std::vector<typename PiecewisePolynomial<Scalar>::Segment>& out) const {
    using PP = PiecewisePolynomial<Scalar>;
    const Scalar bounds[4] = {0, ramp_, ramp_ + cruise_, Scalar(duration())};
    for (int k = 0; k < 3; ++k) {
      if (!(bounds[k + 1] > bounds[k])) continue;
      Scalar phi, rate, acceleration;
      profile(bounds[k], phi, rate, acceleration);
      if (k == 2) acceleration = -sign_ * acceleration_;  // at τ = ramp + cruise the ramp down starts
      if (k == 1) acceleration = 0;
      typename PP::Segment seg{static_cast<Scalar>(start + Time(bounds[k])),
                               static_cast<Scalar>(start + Time(bounds[k + 1])), PP::Coefficients::Zero()};
      seg.coefficients.col(0) = position_;
      seg.has_heading = true;
      seg.heading = heading_ * SO2<Scalar>(phi);
      seg.turn(1) = rate;
      seg.turn(2) = acceleration / 2;
      out.push_back(seg);
    }
  }

 private:
  Vector position_;
  SO2<Scalar> heading_;
  Scalar angle_, sign_ = 1, acceleration_ = 1, peak_ = 0, ramp_ = 0, cruise_ = 0;
};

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

  Route(const std::vector<Pose<Scalar>>& poses, const Constraints& constraints);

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
};

template <class Scalar_>
Route<Scalar_>::Route(const std::vector<Pose<Scalar>>& poses, const Constraints& constraints)
    : poses_(poses), constraints_((constraints.validate(), constraints)) {
  if (constraints.reversed)
    detail::fail("reversed", "must be false for a Route: its poses' headings say which way each segment is driven");
  if (poses.size() < 2) detail::fail("poses", "must hold at least 2 poses, got " + std::to_string(poses.size()));
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const std::string name = "poses[" + std::to_string(i) + "]";
    poses[i].validate(name);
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
      drives_.emplace_back(travel, c);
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

using TrajectoryConstraintsd = TrajectoryConstraints<double>;
using TrajectoryConstraintsf = TrajectoryConstraints<float>;
using QuinticPathd = QuinticPath<double>;
using QuinticPathf = QuinticPath<float>;
using Trajectoryd = Trajectory<double>;
using Trajectoryf = Trajectory<float>;
using TurnInPlaced = TurnInPlace<double>;
using TurnInPlacef = TurnInPlace<float>;
using Routed = Route<double>;
using Routef = Route<float>;

}  // namespace unicycle
