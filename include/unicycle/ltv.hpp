// WPILib's LTV unicycle controller as a baseline (LtvUnicycleTracker): an LQR on the posture
// error in the robot frame, its gain tabulated over the reference speed.
#pragma once

#include "unicycle/baselines.hpp"
#include "unicycle/common.hpp"
#include "unicycle/reference.hpp"
#include "unicycle/riccati.hpp"
#include "unicycle/so2.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

namespace unicycle {

/// The linear time-varying unicycle controller of WPILib (LTVUnicycleController; Tyler Veness,
/// "Controls Engineering in FRC", theorem 8.8.1): an LQR on the posture error in the robot frame
/// e = [e_x, e_y, e_θ] (e = Rᵀ (X_d − X), e_θ = log(Rᵀ R_d)), whose dynamics linearised at the
/// reference speed v_r are
///
///   ė = A(v_r) e + B δu,   A = [[0, 0, 0], [0, 0, v_r], [0, 0, 0]],   B = [[1, 0], [0, 0], [0, 1]],
///
/// discretised at the control period h (exactly: A² = 0, so A_d = I + A h, B_d = B h + A B h²/2),
/// with Bryson's costs Q = diag(1/tolerance²), R = diag(1/effort²), and
///
///   v = v_r + K₀(v_r) e,   r = ω_r + K₁(v_r) e,   K = (R + B_dᵀ P B_d)⁻¹ B_dᵀ P A_d,
///
/// P the DARE's stabilising solution. The gain is solved once at construction on a table of
/// speeds 0.01 m/s apart over |v_r| ≤ max_speed and interpolated linearly between them (|v_r|
/// below 1e-4 m/s is solved at 1e-4, where (A, B) is still controllable, as WPILib does); the
/// table is shared by copies. On a reference driven backwards v_r < 0 and R_d faces against Ẋ_d.
template <class Scalar_>
class LtvUnicycleTracker {
 public:
  using Scalar = Scalar_;
  using Gain = Eigen::Matrix<Scalar, 2, 3>;
  struct Gains {
    /// The largest acceptable e_x [m], e_y [m] and e_θ [rad] (WPILib's default qelems).
    Eigen::Matrix<Scalar, 3, 1> tolerance = Eigen::Matrix<Scalar, 3, 1>(Scalar(0.0625), Scalar(0.125), Scalar(2));
    /// The largest acceptable corrections of v [m/s] and r [rad/s] (WPILib's default relems).
    Vector2<Scalar> effort = Vector2<Scalar>(Scalar(1), Scalar(2));
    /// The table covers |v_r| ≤ max_speed [m/s]; beyond it the end's gain is used.
    Scalar max_speed = Scalar(3);
  };
  static constexpr double kSpacing = 0.01;  ///< the table's speed step [m/s]

  /// The first problem, or none: every tolerance and effort positive and finite, max_speed in
  /// (0, 20] m/s and period in [1e-3, 1] s.
  [[nodiscard]] static Problem validate(const Gains& gains, Scalar period) noexcept {
    detail::Check check;
    for (int i = 0; i < 3; ++i) check.gain("tolerance", gains.tolerance(i));
    for (int i = 0; i < 2; ++i) check.gain("effort", gains.effort(i));
    return check.positive("max_speed", gains.max_speed)
        .atMost("max_speed", gains.max_speed, 20)
        .inRange("period", period, 1e-3, 1, "s")
        .problem();
  }

  explicit LtvUnicycleTracker(const Gains& gains = {}, Scalar period = Scalar(0.02));

  const Gains& gains() const noexcept { return gains_; }
  Scalar period() const noexcept { return period_; }

  /// The LQR gain at reference speed v_r, solved directly (what the table holds at its nodes).
  static Gain solveGain(Scalar speed, const Gains& gains, Scalar period);

  /// The gain at v_r from the table, linear between its nodes.
  Gain gain(Scalar speed) const noexcept {
    const std::vector<Gain>& table = *table_;
    const Scalar position = std::clamp(speed / Scalar(kSpacing) + Scalar(half_), Scalar(0), Scalar(2 * half_));
    const int i = std::min(static_cast<int>(position), 2 * half_ - 1);
    const Scalar f = position - Scalar(i);
    return table[i] + f * (table[i + 1] - table[i]);
  }

  BaselineOutput<Scalar> compute(const Vector2<Scalar>& position, const SO2<Scalar>& heading,
                                 const ReferenceState<Scalar>& reference) const noexcept {
    BaselineOutput<Scalar> out;
    PostureError<Scalar> p;
    if (!detail::postureOf(position, heading, reference, Scalar(1e-6), p, out)) return out;
    const ReferencePosture<Scalar>& r = p.reference;
    const Eigen::Matrix<Scalar, 3, 1> e(p.e.x(), p.e.y(), p.e_theta.log());
    const Vector2<Scalar> u = gain(r.speed) * e;
    out.speed = r.speed + u.x();
    out.yaw_rate = r.yaw_rate + u.y();
    return detail::checkedCommand(out);
  }

 private:
  Gains gains_;
  Scalar period_;
  std::shared_ptr<const std::vector<Gain>> table_;
  int half_ = 0;
};

// The table and the Riccati solutions are computed out of the class: once, at configuration, and
// in the compiled library's instantiation for code that links it.
template <class Scalar>
LtvUnicycleTracker<Scalar>::LtvUnicycleTracker(const Gains& gains, Scalar period)
    : gains_((detail::require(validate(gains, period)), gains)), period_(period) {
  const int half = static_cast<int>(std::ceil(double(gains.max_speed) / kSpacing - 1e-9));
  auto table = std::make_shared<std::vector<Gain>>();
  table->reserve(2 * half + 1);
  for (int i = -half; i <= half; ++i) table->push_back(solveGain(Scalar(i * kSpacing), gains, period));
  table_ = std::move(table);
  half_ = half;
}

template <class Scalar>
typename LtvUnicycleTracker<Scalar>::Gain LtvUnicycleTracker<Scalar>::solveGain(Scalar speed, const Gains& gains,
                                                                                Scalar period) {
  if (std::abs(speed) < Scalar(1e-4)) speed = Scalar(1e-4);
  const Scalar h = period;
  Eigen::Matrix<Scalar, 3, 3> a = Eigen::Matrix<Scalar, 3, 3>::Identity();
  a(1, 2) = speed * h;
  Eigen::Matrix<Scalar, 3, 2> b = Eigen::Matrix<Scalar, 3, 2>::Zero();
  b(0, 0) = h;
  b(2, 1) = h;
  b(1, 1) = speed * h * h / 2;
  const Eigen::Matrix<Scalar, 3, 3> q = gains.tolerance.cwiseProduct(gains.tolerance).cwiseInverse().asDiagonal();
  const Eigen::Matrix<Scalar, 2, 2> r = gains.effort.cwiseProduct(gains.effort).cwiseInverse().asDiagonal();
  return lqrGain<Scalar, 3, 2>(a, b, q, r);
}

using LtvUnicycleTrackerd = LtvUnicycleTracker<double>;

}  // namespace unicycle
