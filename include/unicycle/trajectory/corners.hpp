// A polyline's corners turned into poses for a QuinticPath, each passing its corner within a
// given distance.
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/plant.hpp"
#include "unicycle/so2.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace unicycle {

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

}  // namespace unicycle
