// The search of a path's shape for the shortest time under the constraints (the curvature at
// each inner pose, the tangent length of each segment).
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/plant.hpp"
#include "unicycle/trajectory/constraints.hpp"
#include "unicycle/trajectory/quintic_path.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace unicycle {

namespace detail {

/// The time to drive one or two consecutive segments of a shape (shapeForTime): each segment
/// timed on kIntervals intervals, the speed bounded by the constraints at every point and by the
/// acceleration and deceleration from the ends, the forward-backward pass on v² (no square root
/// until the time).
template <class Scalar>
class ShapeTimer {
 public:
  using Vector = Vector2<Scalar>;
  static constexpr int kIntervals = 16;

  ShapeTimer(const std::vector<Pose<Scalar>>& poses, const TrajectoryConstraints<Scalar>& constraints,
             const std::vector<Scalar>& curvatures, const std::vector<Scalar>& scales)
      : poses_(poses), constraints_(constraints), curvatures_(curvatures), scales_(scales) {}

  /// The time over segments [first, last] (at most two) with the present curvatures and scales.
  Scalar operator()(std::size_t first, std::size_t last) {
    const std::size_t n = poses_.size();
    std::size_t m = 0;
    Vector dp, ddp;
    for (std::size_t j = first; j <= last; ++j) {
      const auto c =
          QuinticPath<Scalar>::coefficients(poses_[j], curvatures_[j], poses_[j + 1], curvatures_[j + 1], scales_[j]);
      derivatives(c, 0, dp, ddp);
      Scalar left;
      const Scalar start = speedAt(dp, ddp, left);
      if (j == first) limit_[m++] = start;
      for (int k = 1; k <= kIntervals; ++k) {
        derivatives(c, (Scalar(k) - Scalar(0.5)) / kIntervals, dp, ddp);
        const Scalar mid = dp.norm();
        derivatives(c, Scalar(k) / kIntervals, dp, ddp);
        Scalar right;
        const Scalar bound = speedAt(dp, ddp, right);
        ds_[m - 1] = (left + 4 * mid + right) / (6 * kIntervals);  // Simpson's rule on ‖p'‖
        limit_[m++] = bound;
        left = right;
      }
    }
    const TrajectoryConstraints<Scalar>& c = constraints_;
    if (first == 0) limit_[0] = std::min(limit_[0], c.start_speed * c.start_speed);
    if (last + 2 == n) limit_[m - 1] = std::min(limit_[m - 1], c.end_speed * c.end_speed);
    for (std::size_t k = 0; k + 1 < m; ++k)
      limit_[k + 1] = std::min(limit_[k + 1], limit_[k] + 2 * c.max_acceleration * ds_[k]);
    for (std::size_t k = m - 1; k > 0; --k)
      limit_[k - 1] = std::min(limit_[k - 1], limit_[k] + 2 * c.max_deceleration * ds_[k - 1]);
    Scalar time = 0, speed = std::sqrt(limit_[0]);
    for (std::size_t k = 0; k + 1 < m; ++k) {
      const Scalar next = std::sqrt(limit_[k + 1]);
      time += 2 * ds_[k] / std::max(speed + next, Scalar(1e-12));
      speed = next;
    }
    return time;
  }

 private:
  /// p' and p'' at u, from the quintic's derivative polynomials.
  static void derivatives(const typename QuinticPath<Scalar>::Segment& c, Scalar u, Vector& dp, Vector& ddp) {
    dp = c[1] + u * (2 * c[2] + u * (3 * c[3] + u * (4 * c[4] + u * 5 * c[5])));
    ddp = 2 * c[2] + u * (6 * c[3] + u * (12 * c[4] + u * 20 * c[5]));
  }
  /// The squared speed limit at p', p'' (and ‖p'‖ into `norm`).
  Scalar speedAt(const Vector& dp, const Vector& ddp, Scalar& norm) const {
    const Scalar n2 = dp.squaredNorm();
    norm = std::sqrt(n2);
    return constraints_.speedLimitSquared((dp.x() * ddp.y() - dp.y() * ddp.x()) / (n2 * norm));
  }

  const std::vector<Pose<Scalar>>& poses_;
  const TrajectoryConstraints<Scalar>& constraints_;
  const std::vector<Scalar>& curvatures_;
  const std::vector<Scalar>& scales_;
  std::array<Scalar, 2 * kIntervals + 1> ds_{}, limit_{};
};

}  // namespace detail

/// The shape for time (TrajectoryConstraints::optimize_shape): coordinate descent over the
/// curvature κ_i at each inner pose and the tangent length σ_j of each segment, each by
/// golden-section search on the time to drive the segments it shapes (the pose's two,
/// the segment itself). Each segment is timed on 16 intervals, the speed bounded by the
/// constraints at every point and by the acceleration and deceleration from the ends, which are
/// at the bound of their pose (or at the start and end speeds). κ_i within ±2 over the shorter
/// chord beside the pose, σ_j within [0.5, 2]: the first sweep over the whole ranges in 8 steps,
/// the next within a quarter of them about the values in 5, until one gains less than 0.05 % of
/// the time, four at most. Both segments at a pose take its κ, so the curvature stays continuous
/// whatever the values. The Trajectory keeps the shape only if its exact timing is faster.
template <class Scalar>
void shapeForTime(const std::vector<Pose<Scalar>>& poses, const TrajectoryConstraints<Scalar>& constraints,
                  std::vector<Scalar>& curvatures, std::vector<Scalar>& scales) {
  const std::size_t n = poses.size();
  curvatures.assign(n, Scalar(0));
  scales.assign(n - 1, Scalar(1.2));
  std::vector<Scalar> chord(n - 1);
  for (std::size_t j = 0; j + 1 < n; ++j) chord[j] = (poses[j + 1].position - poses[j].position).norm();
  detail::ShapeTimer<Scalar> stretch(poses, constraints, curvatures, scales);
  // golden-section search of `value` in [lo, hi] (`steps` steps) on the time of segments
  // [first, last]; the best value found is kept only if it is faster than the present one
  auto search = [&](Scalar& value, Scalar lo, Scalar hi, int steps, std::size_t first, std::size_t last) {
    const Scalar kept = value;
    const Scalar now = stretch(first, last);
    auto at = [&](Scalar x) {
      value = x;
      return stretch(first, last);
    };
    const Scalar g = Scalar(0.6180339887498949);
    Scalar x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), f1 = at(x1), f2 = at(x2);
    for (int k = 0; k < steps; ++k) {
      if (f1 < f2) {
        hi = x2, x2 = x1, f2 = f1, x1 = hi - g * (hi - lo), f1 = at(x1);
      } else {
        lo = x1, x1 = x2, f1 = f2, x2 = lo + g * (hi - lo), f2 = at(x2);
      }
    }
    const Scalar best = (lo + hi) / 2;
    if (!(at(best) < now)) value = kept;
  };
  auto total = [&] {
    Scalar time = 0;
    for (std::size_t j = 0; j + 1 < n; ++j) time += stretch(j, j);
    return time;
  };
  Scalar before = total();
  for (int sweep = 0; sweep < 4; ++sweep) {
    // the first sweep over the whole ranges, the next ones over a quarter of them about the values
    const Scalar width = sweep == 0 ? Scalar(1) : Scalar(0.25);
    const int steps = sweep == 0 ? 8 : 5;
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const Scalar range = 2 / std::min(chord[i - 1], chord[i]);
      const Scalar lo = std::max(-range, curvatures[i] - width * range);
      search(curvatures[i], lo, std::min(range, curvatures[i] + width * range), steps, i - 1, i);
    }
    for (std::size_t j = 0; j + 1 < n; ++j) {
      const Scalar lo = std::max(Scalar(0.5), scales[j] - width * Scalar(0.75));
      search(scales[j], lo, std::min(Scalar(2), scales[j] + width * Scalar(0.75)), steps, j, j);
    }
    const Scalar after = total();
    if (!(after < before * Scalar(0.9995))) break;
    before = after;
  }
}

}  // namespace unicycle
