// The yaw-rate filter of the Controller: a low-pass on the feedback part of the commanded yaw
// rate, r − ω_ff, with the feedforward ω_ff (free of any measurement) passed unfiltered.
//
// Two first-order stages of τ/2 each, gain g = 1 − exp(−2h/τ), a = 1 − g:
//
//   s_k = s_{k−1} + g (x_k − s_{k−1})          x_k = r_k − ω_ff,k, the law's feedback part
//   y_k = y_{k−1} + g (s_k − y_{k−1})          y_{k−1} = r sent at k−1 − ω_ff,k−1
//   r = ω_ff,k + y_k
//
// Both stages are then kept within a band B of x (|s − x| ≤ B, |y − x| ≤ B): of a change of the
// feedback, what exceeds B passes at once and only the last B goes through the stages. With B
// far above what measurement noise moves x by (docs/real-robots.md), noise meets the linear
// filter while a corner of the reference is turned without waiting for the stages. B = ∞ is
// the linear filter alone.
//
// Its state is the first stage s and the last command sent (so a limit that clipped r is not
// wound up). To a step of x from rest the output is x (1 − a^k (1 + g k)), and its lag at low
// frequency (the group delay) is 2a/g h ≈ τ − h: the same as one stage of τ for the turns of the
// reference, whose rate is in ω_ff anyway. What two stages buy over one is what measurement
// noise brings to r from one sample to the next, above the heading loop's bandwidth: one stage
// passes it as 1/(ωτ), two as 4/(ωτ)². docs/real-robots.md measures both.
#pragma once

#include "unicycle/common.hpp"

#include <algorithm>
#include <cmath>

namespace unicycle {

template <class Scalar>
class YawRateFilter {
 public:
  /// The Controller's band B [rad/s] (ControllerConfig::yaw_rate_filter_band's default).
  static constexpr double kDefaultBand = 1;

  /// The filter of time constant `filter_time` τ [s] (0: none, r passes unchanged) at `period` h,
  /// its stages kept within `band` B [rad/s] of the input (∞: the linear filter). Throws
  /// std::invalid_argument naming the argument unless τ is in [0, 1], h > 0 and B > 0.
  YawRateFilter(Scalar filter_time, Scalar period, Scalar band = Scalar(kDefaultBand))
      : filter_time_(filter_time), period_(period), band_(band) {
    detail::require(detail::Check()
                        .add(validateFilterTime(filter_time))
                        .add(validateBand(band))
                        .positive("period", period)
                        .problem());
    gain_ = filter_time > 0 ? Scalar(-std::expm1(-2 * period / filter_time)) : Scalar(1);
  }

  /// The problem with yaw_rate_filter_time unless it is in [0, 1] s (the bound
  /// ControllerConfig::validate applies too), or none.
  [[nodiscard]] static Problem validateFilterTime(Scalar filter_time) noexcept {
    return detail::Check().inRange("yaw_rate_filter_time", filter_time, 0, 1, "s").problem();
  }

  /// The problem with yaw_rate_filter_band unless it is > 0 rad/s (∞ allowed: the linear
  /// filter; NaN refused), or none.
  [[nodiscard]] static Problem validateBand(Scalar band) noexcept {
    return detail::Check()
        .that(band > Scalar(0), "yaw_rate_filter_band", "must be > 0 rad/s (∞: the linear filter)", band)
        .problem();
  }

  /// τ [s], as given.
  Scalar filterTime() const noexcept { return filter_time_; }
  /// h [s], as given.
  Scalar period() const noexcept { return period_; }
  /// B [rad/s], as given.
  Scalar band() const noexcept { return band_; }
  /// True unless the filter time is 0.
  bool enabled() const noexcept { return filter_time_ > 0; }
  /// g = 1 − exp(−2h/τ), each stage's gain (1 without a filter).
  Scalar gain() const noexcept { return gain_; }

  /// One period, in the coordinates relative to the feedforward: `feedback` the law's r − ω_ff,
  /// `last` the last r sent less the feedforward of its step, `stage` the first stage's state.
  /// Returns y (r = ω_ff + y) and writes the first stage's new state to `next_stage`, for the
  /// caller to keep only once its step is taken; both within the band of `feedback`.
  UNICYCLE_HOT_INLINE Scalar apply(Scalar feedback, Scalar last, Scalar stage, Scalar& next_stage) const noexcept {
    const Scalar low = feedback - band_, high = feedback + band_;  // ±∞ for the linear filter
    next_stage = std::clamp(stage + gain_ * (feedback - stage), low, high);
    return std::clamp(last + gain_ * (next_stage - last), low, high);
  }

 private:
  Scalar filter_time_;
  Scalar period_;
  Scalar band_;
  Scalar gain_ = 1;
};

using YawRateFilterd = YawRateFilter<double>;
using YawRateFilterf = YawRateFilter<float>;

}  // namespace unicycle
