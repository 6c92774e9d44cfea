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

/// The shape for time (TrajectoryConstraints::optimize_shape): coordinate descent over the
/// curvature κ_i at each inner pose and the tangent length σ_j of each segment, each by
/// golden-section search on the time to drive the segments it shapes (the pose's two, the segment
/// itself). Each segment is timed on 48 intervals, the speed bounded by the constraints at every
/// point and by the acceleration and deceleration from the ends, which are at the bound of their
/// pose (or at the start and end speeds). κ_i within ±2 over the shorter chord beside the pose,
/// σ_j within [0.5, 2]; four sweeps. Both segments at a pose take its κ, so the curvature stays
/// continuous whatever the values.
template <class Scalar>
void shapeForTime(const std::vector<Pose<Scalar>>& poses, const TrajectoryConstraints<Scalar>& constraints,
                  std::vector<Scalar>& curvatures, std::vector<Scalar>& scales) {
  using Vector = Vector2<Scalar>;
  const std::size_t n = poses.size();
  curvatures.assign(n, Scalar(0));
  scales.assign(n - 1, Scalar(1.2));
  std::vector<Scalar> chord(n - 1);
  for (std::size_t j = 0; j + 1 < n; ++j) chord[j] = (poses[j + 1].position - poses[j].position).norm();
  constexpr int kIntervals = 48;
  std::array<Scalar, 2 * kIntervals + 1> ds{}, limit{};
  // the time over segments [first, last] (at most two) with the current shape
  auto stretch = [&](std::size_t first, std::size_t last) {
    std::size_t m = 0;
    Vector p, dp, ddp;
    for (std::size_t j = first; j <= last; ++j) {
      const auto c =
          QuinticPath<Scalar>::coefficients(poses[j], curvatures[j], poses[j + 1], curvatures[j + 1], scales[j]);
      QuinticPath<Scalar>::evaluate(c, 0, p, dp, ddp);
      Scalar left = dp.norm();
      if (j == first) limit[m++] = constraints.speedLimit(QuinticPath<Scalar>::curvature(dp, ddp));
      for (int k = 1; k <= kIntervals; ++k) {
        QuinticPath<Scalar>::evaluate(c, (Scalar(k) - Scalar(0.5)) / kIntervals, p, dp, ddp);
        const Scalar mid = dp.norm();
        QuinticPath<Scalar>::evaluate(c, Scalar(k) / kIntervals, p, dp, ddp);
        const Scalar right = dp.norm();
        ds[m - 1] = (left + 4 * mid + right) / (6 * kIntervals);  // Simpson's rule on ‖p'‖
        limit[m++] = constraints.speedLimit(QuinticPath<Scalar>::curvature(dp, ddp));
        left = right;
      }
    }
    if (first == 0) limit[0] = std::min(limit[0], constraints.start_speed);
    if (last + 2 == n) limit[m - 1] = std::min(limit[m - 1], constraints.end_speed);
    for (std::size_t k = 0; k + 1 < m; ++k)
      limit[k + 1] = std::min(limit[k + 1], std::sqrt(limit[k] * limit[k] + 2 * constraints.max_acceleration * ds[k]));
    for (std::size_t k = m - 1; k > 0; --k)
      limit[k - 1] =
          std::min(limit[k - 1], std::sqrt(limit[k] * limit[k] + 2 * constraints.max_deceleration * ds[k - 1]));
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

}  // namespace unicycle
