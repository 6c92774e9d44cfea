// The geometry of a trajectory: quintic Hermite segments through poses, curvature-continuous
// (docs/design-notes.md, "Trajectories").
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/plant.hpp"
#include "unicycle/so2.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace unicycle {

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
      detail::require(poses[i].validate(name));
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

  /// The clamped cubic spline through `poses` with the tangent `tangents[i]` at pose i (a cubic
  /// Hermite segment is a quintic whose last two coefficients vanish): WPILib's path through
  /// points (posesThrough). curvatures() holds the spline's curvature at each pose, scales() each
  /// segment's start tangent over its chord.
  static QuinticPath cubic(const std::vector<Pose<Scalar>>& poses, const std::vector<Vector>& tangents) {
    QuinticPath path(poses);
    path.cubic_ = true;
    if (tangents.size() != poses.size())
      detail::fail("tangents", "must hold one per pose (" + std::to_string(poses.size()) + "), got " +
                                   std::to_string(tangents.size()));
    for (std::size_t i = 0; i + 1 < poses.size(); ++i) {
      const Vector p0 = poses[i].position, p1 = poses[i + 1].position, d0 = tangents[i], d1 = tangents[i + 1];
      Segment& c = path.segments_[i];
      c = {p0, d0, 3 * (p1 - p0) - 2 * d0 - d1, 2 * (p0 - p1) + d0 + d1, Vector::Zero(), Vector::Zero()};
      path.scales_[i] = d0.norm() / (p1 - p0).norm();
      Vector p, dp, ddp;
      evaluate(c, 0, p, dp, ddp);
      path.curvatures_[i] = curvature(dp, ddp);
      if (i + 2 == poses.size()) {
        evaluate(c, 1, p, dp, ddp);
        path.curvatures_[i + 1] = curvature(dp, ddp);
      }
    }
    return path;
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
  /// Made by cubic(): WPILib's clamped cubic rather than the quintic shape.
  bool isCubic() const noexcept { return cubic_; }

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
  bool cubic_ = false;
};

using QuinticPathd = QuinticPath<double>;
using QuinticPathf = QuinticPath<float>;

}  // namespace unicycle
