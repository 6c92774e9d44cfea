// The library's reference builders (references::): the paper's square and parabola, a line, a
// circle, a reference through samples and rest-to-rest motion through waypoints.
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/reference.hpp"
#include "unicycle/so2.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace unicycle {

namespace references {

namespace detail_ {
template <class Scalar>
typename PiecewisePolynomial<Scalar>::Segment segment(Scalar start, Scalar end,
                                                      std::initializer_list<Vector2<Scalar>> c) {
  typename PiecewisePolynomial<Scalar>::Segment s{start, end, PiecewisePolynomial<Scalar>::Coefficients::Zero()};
  int k = 0;
  for (const auto& col : c) s.coefficients.col(k++) = col;
  return s;
}
}  // namespace detail_

/// The paper's Table 1: a square of side 30 A traversed at speed A, one side per 30 s.
///   0<t≤30: [At, 0];  30<t≤60: [30A, A(t−30)];  60<t≤90: [A(90−t), 30A];  90<t≤120: [0, A(120−t)].
template <class Scalar>
PiecewisePolynomial<Scalar> square(Scalar a = Scalar(0.15)) {
  detail::requirePositive("A", a);
  using V = Vector2<Scalar>;
  const Scalar side = 30 * a;
  return PiecewisePolynomial<Scalar>({
      detail_::segment<Scalar>(0, 30, {V(0, 0), V(a, 0)}),
      detail_::segment<Scalar>(30, 60, {V(side, 0), V(0, a)}),
      detail_::segment<Scalar>(60, 90, {V(side, side), V(-a, 0)}),
      detail_::segment<Scalar>(90, 120, {V(0, side), V(0, -a)}),
  });
}

/// The paper's Table 2: 0<t≤50: [At, Bt²];  t>50: [100A − At, B(100−t)²]. The path reverses
/// along itself at t = 50: Ẋ_d jumps from (A, 100B) to (−A, −100B). Defined on (0, 100].
template <class Scalar>
PiecewisePolynomial<Scalar> parabola(Scalar a = Scalar(0.05), Scalar b = Scalar(0.001)) {
  detail::requirePositive("A", a);
  detail::requirePositive("B", b);
  using V = Vector2<Scalar>;
  // Second piece in τ = t − 50: [50A − Aτ, B(50 − τ)²] = [50A − Aτ, 2500B − 100Bτ + Bτ²].
  return PiecewisePolynomial<Scalar>({
      detail_::segment<Scalar>(0, 50, {V(0, 0), V(a, 0), V(0, b)}),
      detail_::segment<Scalar>(50, 100, {V(50 * a, 2500 * b), V(-a, -100 * b), V(0, b)}),
  });
}

/// X_d = start + velocity t, on [0, duration], extrapolated after.
template <class Scalar>
PiecewisePolynomial<Scalar> line(const Vector2<Scalar>& start, const Vector2<Scalar>& velocity,
                                 Scalar duration = Scalar(1)) {
  detail::requireFinite("start", start);
  detail::requireFinite("velocity", velocity);
  detail::requirePositive("duration", duration);
  return PiecewisePolynomial<Scalar>({detail_::segment<Scalar>(0, duration, {start, velocity})});
}

/// A reference through sampled points, interpolated in C++:
///   positions, velocities and accelerations → quintic Hermite (C² and exact at the samples);
///   positions and velocities → cubic Hermite (C¹);
///   positions alone → natural cubic spline (C², zero acceleration at both ends).
/// `times` must be finite and strictly increasing, with at least two samples.
template <class Scalar>
PiecewisePolynomial<Scalar> fromSamples(const std::vector<Scalar>& times, const std::vector<Vector2<Scalar>>& positions,
                                        const std::vector<Vector2<Scalar>>& velocities = {},
                                        const std::vector<Vector2<Scalar>>& accelerations = {},
                                        AfterEnd after = AfterEnd::kHold) {
  using PP = PiecewisePolynomial<Scalar>;
  using V = Vector2<Scalar>;
  const std::size_t n = times.size();
  if (n < 2) detail::fail("times", "must hold at least 2 samples, got " + std::to_string(n));
  if (positions.size() != n)
    detail::fail("positions",
                 "must hold one row per time (" + std::to_string(n) + "), got " + std::to_string(positions.size()));
  if (!velocities.empty() && velocities.size() != n)
    detail::fail("velocities",
                 "must hold one row per time (" + std::to_string(n) + "), got " + std::to_string(velocities.size()));
  if (!accelerations.empty() && velocities.empty()) detail::fail("accelerations", "need velocities as well");
  if (!accelerations.empty() && accelerations.size() != n)
    detail::fail("accelerations",
                 "must hold one row per time (" + std::to_string(n) + "), got " + std::to_string(accelerations.size()));
  for (std::size_t i = 0; i < n; ++i) {
    detail::requireFinite("times", times[i]);
    detail::requireFinite("positions", positions[i]);
    if (!velocities.empty()) detail::requireFinite("velocities", velocities[i]);
    if (!accelerations.empty()) detail::requireFinite("accelerations", accelerations[i]);
    if (i > 0 && !(times[i] > times[i - 1]))
      detail::fail("times", "must be strictly increasing, got " + detail::toText(times[i - 1]) + " then " +
                                detail::toText(times[i]));
  }
  std::vector<V> second(n, V::Zero());  // second derivatives at the samples (spline case)
  if (velocities.empty() && n > 2) {
    // Natural spline: h_{i-1} M_{i-1} + 2(h_{i-1}+h_i) M_i + h_i M_{i+1} = 6 (Δ_i − Δ_{i-1}).
    std::vector<Scalar> diag(n, 0), upper(n, 0);
    std::vector<V> rhs(n, V::Zero());
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const Scalar h0 = times[i] - times[i - 1], h1 = times[i + 1] - times[i];
      diag[i] = 2 * (h0 + h1);
      upper[i] = h1;
      rhs[i] = 6 * ((positions[i + 1] - positions[i]) / h1 - (positions[i] - positions[i - 1]) / h0);
      if (i > 1) {  // eliminate the sub-diagonal entry h0 against row i−1 (Thomas algorithm)
        const Scalar m = h0 / diag[i - 1];
        diag[i] -= m * upper[i - 1];
        rhs[i] -= m * rhs[i - 1];
      }
    }
    for (std::size_t i = n - 2; i >= 1; --i) {
      second[i] = (rhs[i] - upper[i] * second[i + 1]) / diag[i];
      if (i == 1) break;
    }
  }
  std::vector<typename PP::Segment> segments;
  segments.reserve(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Scalar h = times[i + 1] - times[i];
    typename PP::Coefficients c = PP::Coefficients::Zero();
    const V p0 = positions[i], p1 = positions[i + 1];
    if (velocities.empty()) {
      const V m0 = second[i], m1 = second[i + 1];
      c.col(0) = p0;
      c.col(1) = (p1 - p0) / h - h * (2 * m0 + m1) / 6;
      c.col(2) = m0 / 2;
      c.col(3) = (m1 - m0) / (6 * h);
    } else if (accelerations.empty()) {
      const V v0 = velocities[i], v1 = velocities[i + 1];
      c.col(0) = p0;
      c.col(1) = v0;
      detail::cubicHermite<V, Scalar>(p1 - p0, v0, v1, h, c.col(2), c.col(3));
    } else {
      const V v0 = velocities[i], v1 = velocities[i + 1];
      const V a0 = accelerations[i], a1 = accelerations[i + 1];
      const Scalar h2 = h * h, h3 = h2 * h;
      c.col(0) = p0;
      c.col(1) = v0;
      c.col(2) = a0 / 2;
      c.col(3) = (20 * (p1 - p0) - (8 * v1 + 12 * v0) * h - (3 * a0 - a1) * h2) / (2 * h3);
      c.col(4) = (30 * (p0 - p1) + (14 * v1 + 16 * v0) * h + (3 * a0 - 2 * a1) * h2) / (2 * h3 * h);
      c.col(5) = (12 * (p1 - p0) - 6 * (v1 + v0) * h - (a0 - a1) * h2) / (2 * h3 * h2);
    }
    segments.push_back({times[i], times[i + 1], c});
  }
  return PP(std::move(segments), after);
}

/// Rest-to-rest motion through waypoints: from each waypoint to the next along a straight
/// line with the quintic time law s(σ) = 10σ³ − 15σ⁴ + 6σ⁵ (σ = τ/T: zero velocity and
/// acceleration at both ends), pausing `dwell` seconds at each intermediate waypoint, and
/// holding the last one for ever after. durations[i] is the time of move i. With `face_next`
/// each pause carries a heading, the direction of the move after it (as a planner's route turns
/// in place at a stop), so that a controller turns the robot during the pause rather than when
/// the next move sets off; a move of zero length leaves its pause without one.
template <class Scalar>
PiecewisePolynomial<Scalar> restToRest(const std::vector<Vector2<Scalar>>& waypoints,
                                       const std::vector<Scalar>& durations, Scalar dwell = 0, bool face_next = false) {
  using PP = PiecewisePolynomial<Scalar>;
  if (waypoints.size() < 2)
    detail::fail("waypoints", "must hold at least 2 points, got " + std::to_string(waypoints.size()));
  if (durations.size() + 1 != waypoints.size())
    detail::fail("durations", "must hold one time per move (" + std::to_string(waypoints.size() - 1) + "), got " +
                                  std::to_string(durations.size()));
  detail::requireFinite("dwell", dwell);
  if (dwell < 0) detail::fail("dwell", "must be ≥ 0, got " + detail::toText(dwell));
  std::vector<typename PP::Segment> segments;
  Scalar t = 0;
  for (std::size_t i = 0; i + 1 < waypoints.size(); ++i) {
    detail::requireFinite("waypoints", waypoints[i]);
    detail::requireFinite("waypoints", waypoints[i + 1]);
    detail::requirePositive("durations", durations[i]);
    const Scalar T = durations[i];
    const Vector2<Scalar> d = waypoints[i + 1] - waypoints[i];
    typename PP::Coefficients c = PP::Coefficients::Zero();
    c.col(0) = waypoints[i];
    c.col(3) = 10 * d / (T * T * T);
    c.col(4) = -15 * d / (T * T * T * T);
    c.col(5) = 6 * d / (T * T * T * T * T);
    segments.push_back({t, t + T, c});
    t += T;
    if (dwell > 0 && i + 2 < waypoints.size()) {
      typename PP::Coefficients hold = PP::Coefficients::Zero();
      hold.col(0) = waypoints[i + 1];
      segments.push_back({t, t + dwell, hold});
      const Vector2<Scalar> next = waypoints[i + 2] - waypoints[i + 1];
      if (face_next && next.squaredNorm() > Scalar(0)) {  // a non-finite waypoint throws below
        segments.back().has_heading = true;
        segments.back().heading = SO2<Scalar>(std::atan2(next.y(), next.x()));
      }
      t += dwell;
    }
  }
  return PP(std::move(segments), AfterEnd::kHold);
}

template <class Scalar>
Circle<Scalar> circle(const Vector2<Scalar>& center, Scalar radius, Scalar angular_rate, Scalar phase = 0) {
  return Circle<Scalar>(center, radius, angular_rate, phase);
}

}  // namespace references

}  // namespace unicycle
