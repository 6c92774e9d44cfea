// Poses through points given without headings, as WPILib users give them: a start pose, the
// points in between, an end pose (docs/design-notes.md, "Trajectories").
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/plant.hpp"
#include "unicycle/so2.hpp"
#include "unicycle/trajectory/trajectory.hpp"

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace unicycle {

/// The tangents at `start`, `points` and `end` of the clamped cubic spline through them that
/// WPILib's generator draws: end tangents 1.2 × the first and last chords along the start and end
/// headings, inner tangents from d_{i−1} + 4 d_i + d_{i+1} = 3 (P_{i+1} − P_{i−1}) (uniform
/// parameter, curvature-continuous). Throws std::invalid_argument naming the point unless each
/// is finite.
template <class Scalar>
std::vector<Vector2<Scalar>> cubicTangentsThrough(const Pose<Scalar>& start, const std::vector<Vector2<Scalar>>& points,
                                                  const Pose<Scalar>& end) {
  using Vector = Vector2<Scalar>;
  detail::require(start.validate("start"));
  detail::require(end.validate("end"));
  std::vector<Vector> p;
  p.reserve(points.size() + 2);
  p.push_back(start.position);
  for (std::size_t i = 0; i < points.size(); ++i) {
    detail::requireFinite("points[" + std::to_string(i) + "]", points[i]);
    p.push_back(points[i]);
  }
  p.push_back(end.position);
  const std::size_t m = points.size();
  std::vector<Vector> d(m + 2);
  d.front() = Scalar(1.2) * (p[1] - p[0]).norm() * start.heading.forward();
  d.back() = Scalar(1.2) * (p[m + 1] - p[m]).norm() * end.heading.forward();
  if (m == 0) return d;
  // Thomas algorithm on the tridiagonal system (1, 4, 1), both coordinates at once.
  std::vector<Scalar> upper(m);
  std::vector<Vector> rhs(m);
  for (std::size_t i = 0; i < m; ++i) rhs[i] = 3 * (p[i + 2] - p[i]);
  rhs.front() -= d.front();
  rhs.back() -= d.back();
  Scalar diagonal = 4;
  upper[0] = 1 / diagonal;
  rhs[0] /= diagonal;
  for (std::size_t i = 1; i < m; ++i) {
    diagonal = 4 - upper[i - 1];
    upper[i] = 1 / diagonal;
    rhs[i] = (rhs[i] - rhs[i - 1]) / diagonal;
  }
  for (std::size_t i = m - 1; i-- > 0;) rhs[i] -= upper[i] * rhs[i + 1];
  for (std::size_t i = 0; i < m; ++i) d[i + 1] = rhs[i];
  return d;
}

/// The poses of `start`, `points` and `end`, each inner heading along the tangent of
/// cubicTangentsThrough (the chord P_{i+1} − P_{i−1} where that tangent vanishes).
template <class Scalar>
std::vector<Pose<Scalar>> posesThrough(const Pose<Scalar>& start, const std::vector<Vector2<Scalar>>& points,
                                       const Pose<Scalar>& end) {
  const std::vector<Vector2<Scalar>> d = cubicTangentsThrough(start, points, end);
  std::vector<Pose<Scalar>> out(d.size());
  out.front() = start;
  out.back() = end;
  for (std::size_t i = 1; i + 1 < d.size(); ++i) {
    const Vector2<Scalar> chord =
        (i + 1 < d.size() - 1 ? points[i] : end.position) - (i >= 2 ? points[i - 2] : start.position);
    const Vector2<Scalar> tangent = d[i].squaredNorm() > Scalar(1e-24) ? d[i] : chord;
    out[i] = {points[i - 1], SO2<Scalar>(std::atan2(tangent.y(), tangent.x()))};
  }
  return out;
}

/// A trajectory through points as WPILib takes them, with posesThrough's headings: the shape
/// searched for time (optimize_shape) where it is faster than WPILib's clamped cubic and strays
/// no farther from the points, the cubic otherwise.
template <class Scalar>
Trajectory<Scalar> trajectoryThrough(const Pose<Scalar>& start, const std::vector<Vector2<Scalar>>& points,
                                     const Pose<Scalar>& end, TrajectoryConstraints<Scalar> constraints) {
  constraints.optimize_shape = true;
  const std::vector<Pose<Scalar>> poses = posesThrough(start, points, end);
  Trajectory<Scalar> shaped(poses, constraints);
  try {
    Trajectory<Scalar> cubic(QuinticPath<Scalar>::cubic(poses, cubicTangentsThrough(start, points, end)), poses,
                             constraints);
    if (!(shaped.duration() < cubic.duration() && shaped.strayFromPoses() <= cubic.strayFromPoses())) return cubic;
  } catch (const std::invalid_argument&) {  // a cubic the limits refuse (a cusp): the searched shape
  }
  return shaped;
}

}  // namespace unicycle
