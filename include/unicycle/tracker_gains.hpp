// The geometric tracker's gains (K_P, k_r and the transient that scales both far from the
// reference) and its output, every intermediate of the law (tracker.hpp, docs/design-notes.md).
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/so2.hpp"

namespace unicycle {

template <class Scalar>
struct TrackerGains {
  Matrix2<Scalar> kp = Matrix2<Scalar>::Identity() * Scalar(0.7);  ///< K_P, symmetric positive definite
  Scalar kr = Scalar(2.5);                                         ///< k_r > 0
  /// Far from the reference the law runs faster: K_P and k_r are scaled by g(‖X − X_d‖), 1 up to
  /// a quarter of transient_error, transient_gain from transient_error on, and the smooth ramp
  /// 1 + (transient_gain − 1) x²(3 − 2x) between, x = (‖e‖ − E/4)/(3E/4) (docs/design-notes.md,
  /// "The transient"). Near the reference the loop keeps its own gains against noise;
  /// transient_gain = 1 is the paper's law, constant gains.
  Scalar transient_gain = Scalar(1);     ///< ≥ 1
  Scalar transient_error = Scalar(0.2);  ///< [m] > 0

  static TrackerGains isotropic(Scalar kp, Scalar kr) {
    detail::requireGain("kp", kp);
    detail::requireGain("kr", kr);
    TrackerGains g;
    g.kp = Matrix2<Scalar>::Identity() * kp;
    g.kr = kr;
    return g;
  }
  /// The paper's Section 4: K_P = 0.7 I, k_r = 2.5.
  static TrackerGains paper() { return isotropic(Scalar(0.7), Scalar(2.5)); }
  /// The Controller's default: K_P = I (the translational loop at 1 rad/s) and k_r = 15, which
  /// gives the one-way laws a heading loop at k_r/5 = 3 rad/s and a turn in place at
  /// k_r √5/10 = 3.35 rad/s (the paper's k_r = 2.5, a heading loop at 0.5 rad/s, takes 3 s to
  /// turn a corner of the square). With the yaw-rate filter's two stages of 0.05 s that loop's
  /// poles are −6.6 ± 0.9j and −26.7 rad/s: damped at 0.99, as fast as the filter lets it be
  /// without overshoot. From 6 cm of position error on both run 5 times faster (the transient,
  /// ramped from 1.5 cm), within what the Controller's limits leave room for.
  static TrackerGains robot() {
    TrackerGains g = isotropic(Scalar(1), Scalar(15));
    g.transient_gain = Scalar(5);
    g.transient_error = Scalar(0.06);
    return g;
  }

  /// The first problem, or none: K_P symmetric positive definite and k_r > 0, both at most
  /// kLargestGain.
  [[nodiscard]] Problem validate() const noexcept {
    return detail::Check()
        .gainMatrix("kp", kp)
        .gain("kr", kr)
        .inRange("transient_gain", transient_gain, 1.0, kLargestGain)
        .inRange("transient_error", transient_error, 1e-6, kLargestMagnitude, "m")
        .problem();
  }

  /// g at the position error e, and ġ per eᵀė (dg/d‖e‖ / ‖e‖, finite at e = 0), for
  /// TrackerGains::transient_gain.
  UNICYCLE_HOT_INLINE void transientScale(Scalar error_norm, Scalar& g, Scalar& rate_per_error) const noexcept {
    // x = (‖e‖ − E/4) / (3E/4): the ramp from a quarter of transient_error to all of it
    const Scalar x = (4 * error_norm / transient_error - 1) / 3;
    if (!(x > 0 && x < 1)) {
      g = x > 0 ? transient_gain : Scalar(1);
      rate_per_error = 0;
      return;
    }
    g = 1 + (transient_gain - 1) * x * x * (3 - 2 * x);
    rate_per_error = (transient_gain - 1) * 8 * x * (1 - x) / (transient_error * error_norm);
  }
  /// The largest eigenvalue of K_P (symmetric: the mean of the diagonal plus the radius).
  Scalar largestKp() const noexcept {
    const Scalar half_trace = (kp(0, 0) + kp(1, 1)) / 2, half_gap = (kp(0, 0) - kp(1, 1)) / 2;
    return half_trace + std::sqrt(half_gap * half_gap + kp(0, 1) * kp(1, 0));
  }
  /// Whether K_P and k_r are scheduled (transient_gain > 1).
  UNICYCLE_HOT_INLINE bool scheduled() const noexcept { return transient_gain != Scalar(1); }
};

/// The command and every intermediate quantity of the law, for logging and analysis.
template <class Scalar>
struct TrackerOutput {
  /// Zero; forced inline, with zeros as (0, 0), for the Controller's step (docs/performance.md).
  UNICYCLE_HOT_INLINE TrackerOutput() noexcept {}
  Scalar speed = 0;                                               ///< v
  Scalar yaw_rate = 0;                                            ///< r
  Vector2<Scalar> u = Vector2<Scalar>(Scalar(0), Scalar(0));      ///< virtual input u, eq. (8)
  Vector2<Scalar> u_dot = Vector2<Scalar>(Scalar(0), Scalar(0));  ///< u̇ with the estimates for δ, δ̇
  SO2<Scalar> desired_heading;                                    ///< R_d
  Scalar attitude_error = 0;                                      ///< e_R = sin θ̃
  Scalar trace = 2;                                               ///< tr(R̃) = 2 cos θ̃
  Scalar desired_yaw_rate = 0;                                    ///< r_d
  Status status = Status::kOk;
};

using TrackerGainsd = TrackerGains<double>;
using TrackerGainsf = TrackerGains<float>;
using TrackerOutputd = TrackerOutput<double>;
using TrackerOutputf = TrackerOutput<float>;

}  // namespace unicycle
