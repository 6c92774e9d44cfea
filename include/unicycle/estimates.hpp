// What the Controller estimates of the disturbance: the model beyond the paper's
// (EstimatorModel: which components, their gains) and the estimate itself (DisturbanceEstimate).
// docs/design-notes.md, "The extended estimator".
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/so2.hpp"

#include <cmath>
#include <string_view>
#include <utility>

namespace unicycle {

/// What an estimator beyond the paper's knows of the disturbance (extended_estimator.hpp):
/// δ = δ_w + |v| R c + k v R e1 and θ̇ = (1 + s) r + b0 + b1 v (the robot delivers (1 + k) v
/// along its heading: a speed scale, which changes sign with v where the forward part of c does
/// not).
template <class Scalar>
struct DisturbanceEstimate {
  UNICYCLE_HOT_INLINE DisturbanceEstimate() noexcept {}                ///< zero (forced inline, as TrackerOutput's)
  Vector2<Scalar> drift = Vector2<Scalar>(Scalar(0), Scalar(0));       ///< δ̂_w, world frame
  Vector2<Scalar> drift_rate = Vector2<Scalar>(Scalar(0), Scalar(0));  ///< δ̂'_w
  Vector2<Scalar> body_slip = Vector2<Scalar>(Scalar(0), Scalar(0));   ///< ĉ, body frame, per unit |v|
  Scalar yaw_bias = 0;                                                 ///< b̂0 [rad/s]
  Scalar yaw_bias_per_speed = 0;                                       ///< b̂1 [rad/m]
  Scalar yaw_scale = 0;                                                ///< ŝ, |ŝ| ≤ kMaxYawScale
  Scalar actuator_lag = 0;  ///< τ̂ [s], in [0, 1]: the command leads the speed the law asks for by τ̂ v̇
  Scalar speed_scale = 0;   ///< k̂, |k̂| ≤ kMaxSpeedScale: the robot delivers (1 + k̂) v along its heading

  /// The largest |ŝ| an estimate may hold: 1 + ŝ ≥ 0.1, what the law divides by.
  static constexpr double kMaxYawScale = 0.9;
  /// The largest |k̂| an estimate may hold: 1 + k̂ ≥ 0.1.
  static constexpr double kMaxSpeedScale = 0.9;
  /// The largest τ̂ an estimate may hold [s].
  static constexpr double kMaxActuatorLag = 1;

  /// δ̂ at forward speed v and heading R.
  UNICYCLE_HOT_INLINE Vector2<Scalar> at(Scalar speed, const SO2<Scalar>& heading) const noexcept {
    return drift + std::abs(speed) * (heading * body_slip) + speed * speed_scale * heading.forward();
  }
  /// b̂0 + b̂1 v.
  UNICYCLE_HOT_INLINE Scalar yawBiasAt(Scalar speed) const noexcept { return yaw_bias + yaw_bias_per_speed * speed; }
  /// The heading's rate under the command (v, r): (1 + ŝ) r + b̂0 + b̂1 v.
  UNICYCLE_HOT_INLINE Scalar turnRate(Scalar speed, Scalar yaw_rate) const noexcept {
    return (1 + yaw_scale) * yaw_rate + yawBiasAt(speed);
  }
  /// The command r that turns the heading at `rate` at speed v: turnRate's inverse.
  UNICYCLE_HOT_INLINE Scalar yawRateFor(Scalar speed, Scalar rate) const noexcept {
    return (rate - yawBiasAt(speed)) / (1 + yaw_scale);
  }
};

/// Which disturbances the Controller estimates, and the gains of the components beyond the
/// paper's. The default is the paper's estimator alone.
template <class Scalar>
struct EstimatorModel {
  bool drift = true;       ///< δ_w and δ̇_w: the paper's I&I estimator (gains Γ1, Γ2)
  bool body_slip = false;  ///< c of δ = |v| R c
  bool yaw_bias = false;   ///< b0, b1 of θ̇ = (1 + s) r + b0 + b1 v
  bool yaw_scale = false;  ///< s of θ̇ = (1 + s) r + b0 + b1 v
  /// τ of v_a = v_c − τ v̇_c: the wheels' first-order lag, learned from the translation (off in
  /// extended(): see docs/disturbances.md for what it costs where there is none); with yaw_lag,
  /// only once τ̂ ≥ lag_evidence
  bool actuator_lag = false;
  /// The same τ learned from the heading's rate, θ̇ = (1 + s) r + b0 + b1 v − τ ṙ (a drive's lag
  /// slows r as it slows v), where the drift observer takes no part. With actuator_lag as well
  /// (robot(), the default) the translation refines τ̂ once the heading's rate has shown a lag.
  bool yaw_lag = false;
  /// The forward part of the slip as a speed scale, k v R e1 (the robot delivers (1 + k) v along
  /// its heading), in place of the body slip's |v| c_x R e1: the same while driving forwards, of
  /// the opposite sign backwards, as a wheel radius or a loss of traction gives. The regression's
  /// first parameter is then k (DisturbanceEstimate::speed_scale) and the estimate's c_x is 0.
  /// Off unless asked for (docs/disturbances.md).
  bool speed_scale = false;
  Scalar body_slip_gain = Scalar(1);       ///< μ_c [1/s]
  Scalar body_slip_speed = Scalar(0.05);   ///< σ [m/s]: below it the slip is learned more slowly
  Scalar max_body_slip = Scalar(0.5);      ///< ‖ĉ‖ is kept at most this (a projection)
  Scalar yaw_bias_gain = Scalar(0.5);      ///< μ_b [1/s]
  Scalar yaw_bias_speed = Scalar(0.5);     ///< v_s [m/s]: the speed that scales b1 against b0
  Scalar yaw_scale_rate = Scalar(1);       ///< r_s [rad/s]: the yaw rate that scales s against b0
  Scalar max_yaw_scale = Scalar(0.5);      ///< |ŝ| is kept at most this (a projection; at most 0.9)
  Scalar max_actuator_lag = Scalar(0.25);  ///< τ̂ is kept in [0, this] [s] (a projection; at most 1)
  /// ṙ_s [rad/s²]: the yaw acceleration that scales yaw_lag's τ against b0
  Scalar yaw_lag_acceleration = Scalar(0.7);
  /// With yaw_lag and actuator_lag: the τ̂ [s] from which the translation learns τ too, in
  /// [0, max_actuator_lag]
  Scalar lag_evidence = Scalar(0.02);
  /// w of the normalised gradient's Γ = diag(1, 1, w) over (c_x, c_y, τ): the lag's regressor
  /// (an acceleration, ~v̇) is smaller than the slip's (~|v|), and w = 25 weighs it as if 5× larger
  Scalar actuator_lag_weight = Scalar(25);
  /// τ_f [s] of the low-pass H through which both regressions pass: measurement noise enters
  /// the residuals differenced (n_{k+1} − n_k)/h, and H brings it down to about n/τ_f.
  Scalar filter_time = Scalar(1);

  /// The paper's estimator alone.
  static EstimatorModel paper() noexcept { return {}; }
  /// Drift, body slip, yaw bias and yaw scale (robot() adds the wheels' lag).
  static EstimatorModel extended() noexcept {
    EstimatorModel m;
    m.body_slip = true;
    m.yaw_bias = true;
    m.yaw_scale = true;
    return m;
  }
  /// extended() with the wheels' lag, learned from the heading's rate and, once that has shown
  /// it, from the translation too (yaw_lag, actuator_lag): the Controller's default.
  static EstimatorModel robot() noexcept {
    EstimatorModel m = extended();
    m.yaw_lag = true;
    m.actuator_lag = true;
    return m;
  }
  /// No estimate at all: the tracker sees δ̂ = 0 (a with/without comparison).
  static EstimatorModel off() noexcept {
    EstimatorModel m;
    m.drift = false;
    return m;
  }
  /// Anything but the paper's estimator alone.
  bool beyondPaper() const noexcept {
    return !drift || body_slip || yaw_bias || yaw_scale || actuator_lag || yaw_lag || speed_scale;
  }
  /// The yaw regression runs (the bias, the scale, the lag or any of them).
  bool yawRegression() const noexcept { return yaw_bias || yaw_scale || yaw_lag; }
  /// τ is estimated, from the translation or from the heading's rate.
  bool lagEstimated() const noexcept { return actuator_lag || yaw_lag; }

  /// The checks of validate(period) at the shortest period a Controller takes (1 ms).
  [[nodiscard]] Problem validate() const noexcept { return validate(Scalar(1e-3)); }

  /// The first problem, or none: gains > 0 with μ h ≤ 1 (the normalised gradient's V then never
  /// increases), speeds and rates > 0, max_body_slip and max_yaw_scale in (0, 0.9],
  /// lag_evidence in [0, max_actuator_lag].
  [[nodiscard]] Problem validate(Scalar period) const noexcept {
    return detail::Check()
        .positive("estimator_model.body_slip_gain", body_slip_gain)
        .rateTimesPeriod("estimator_model.body_slip_gain", body_slip_gain, period)
        .positive("estimator_model.yaw_bias_gain", yaw_bias_gain)
        .rateTimesPeriod("estimator_model.yaw_bias_gain", yaw_bias_gain, period)
        .positive("estimator_model.body_slip_speed", body_slip_speed)
        .atMost("estimator_model.body_slip_speed", body_slip_speed, kLargestMagnitude)
        .positive("estimator_model.yaw_bias_speed", yaw_bias_speed)
        .atMost("estimator_model.yaw_bias_speed", yaw_bias_speed, kLargestMagnitude)
        .positive("estimator_model.yaw_scale_rate", yaw_scale_rate)
        .atMost("estimator_model.yaw_scale_rate", yaw_scale_rate, kLargestMagnitude)
        .positive("estimator_model.max_yaw_scale", max_yaw_scale)
        .atMost("estimator_model.max_yaw_scale", max_yaw_scale, DisturbanceEstimate<Scalar>::kMaxYawScale)
        .positive("estimator_model.filter_time", filter_time)
        .atMost("estimator_model.filter_time", filter_time, 1000)
        .positive("estimator_model.max_actuator_lag", max_actuator_lag)
        .atMost("estimator_model.max_actuator_lag", max_actuator_lag, DisturbanceEstimate<Scalar>::kMaxActuatorLag)
        .positive("estimator_model.yaw_lag_acceleration", yaw_lag_acceleration)
        .atMost("estimator_model.yaw_lag_acceleration", yaw_lag_acceleration, kLargestMagnitude)
        .inRange("estimator_model.lag_evidence", lag_evidence, 0, max_actuator_lag, "s")
        .positive("estimator_model.actuator_lag_weight", actuator_lag_weight)
        .atMost("estimator_model.actuator_lag_weight", actuator_lag_weight, 1e4)
        .positive("estimator_model.max_body_slip", max_body_slip)
        .atMost("estimator_model.max_body_slip", max_body_slip, 0.9)
        .problem();
  }
};

using DisturbanceEstimated = DisturbanceEstimate<double>;
using DisturbanceEstimatef = DisturbanceEstimate<float>;
using EstimatorModeld = EstimatorModel<double>;
using EstimatorModelf = EstimatorModel<float>;

}  // namespace unicycle
