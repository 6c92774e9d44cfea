// What the extended estimator (extended_estimator.hpp) remembers between periods, with its checks.
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/estimates.hpp"
#include "unicycle/so2.hpp"

namespace unicycle {

/// Everything the extended estimator remembers between periods.
template <class Scalar>
struct ExtendedEstimatorState {
  using Vector = Vector2<Scalar>;
  using Rotation = SO2<Scalar>;

  Vector4<Scalar> xi = Vector4<Scalar>::Zero();                             ///< ξ⁰ of the drift observer
  Eigen::Matrix<Scalar, 4, 2> omega = Eigen::Matrix<Scalar, 4, 2>::Zero();  ///< Ω
  Vector body_slip = Vector::Zero();                                        ///< ĉ
  Vector yaw_bias = Vector::Zero();                                         ///< (b̂0, b̂1)
  Scalar yaw_scale = 0;                                                     ///< ŝ
  Scalar actuator_lag = 0;                                                  ///< τ̂
  Vector4<Scalar> omega_lag = Vector4<Scalar>::Zero();                      ///< Ω's column of τ
  Vector lag_regressor = Vector::Zero();                                    ///< Ψ_f's column of τ
  Scalar last_speed = 0;                                                    ///< the command v of the period before
  Scalar last_yaw_rate = 0;                                                 ///< the command r of the period before
  // The regressions through the low-pass H (pole exp(−h/τ_f)): Y_f, Ψ_f, ϑ_f, q_f.
  Vector slip_output = Vector::Zero();
  Eigen::Matrix<Scalar, 2, 2> slip_regressor = Eigen::Matrix<Scalar, 2, 2>::Zero();
  Scalar yaw_output = 0;
  Vector yaw_regressor = Vector::Zero();
  Scalar yaw_scale_regressor = 0;
  Scalar yaw_lag_regressor = 0;      ///< yaw_lag's q_f, −ṙ/ṙ_s through H
  Vector position = Vector::Zero();  ///< the pose at the period's start
  Rotation heading;

  /// True when the slip's columns of Ω and Ψ_f are J-paired: Ω's second column is J Ω's first
  /// on each of its halves, Ψ_f = [[p, −q], [q, p]]. With isotropic Γ1 and Γ2 every state the
  /// estimator reaches from reset() is, exactly (the second column's update is the first's with
  /// its inputs turned by J, and Φ acts on both axes alike), and propose() then updates the first
  /// column alone.
  bool isStructured() const noexcept {
    const auto& o = omega;
    const auto& z = slip_regressor;
    return o(0, 1) == -o(1, 0) && o(1, 1) == o(0, 0) && o(2, 1) == -o(3, 0) && o(3, 1) == o(2, 0) &&
           z(0, 1) == -z(1, 0) && z(1, 1) == z(0, 0);
  }
  /// The first field that is not finite (or a scale or lag beyond its bound), or none.
  [[nodiscard]] Problem validate() const noexcept {
    using Estimate = DisturbanceEstimate<Scalar>;
    return detail::Check()
        .finite("extended.xi", xi)
        .finite("extended.omega", omega)
        .finite("extended.body_slip", body_slip)
        .finite("extended.yaw_bias", yaw_bias)
        .finite("extended.position", position)
        .finite("extended.heading", heading.matrix())
        .finite("extended.slip_output", slip_output)
        .finite("extended.slip_regressor", slip_regressor)
        .finite("extended.yaw_output", yaw_output)
        .finite("extended.yaw_regressor", yaw_regressor)
        .inRange("extended.yaw_scale", yaw_scale, -Estimate::kMaxYawScale, Estimate::kMaxYawScale)
        .finite("extended.yaw_scale_regressor", yaw_scale_regressor)
        .inRange("extended.actuator_lag", actuator_lag, 0, Estimate::kMaxActuatorLag, "s")
        .finite("extended.omega_lag", omega_lag)
        .finite("extended.lag_regressor", lag_regressor)
        .finite("extended.last_speed", last_speed)
        .finite("extended.last_yaw_rate", last_yaw_rate)
        .finite("extended.yaw_lag_regressor", yaw_lag_regressor)
        .problem();
  }
};

}  // namespace unicycle
