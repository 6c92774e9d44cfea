// Every law's gains for one closed-loop bandwidth, Bryson style: the question "which gains for
// my robot", answered the same way for every law so that a comparison is at equal footing.
//
// A position tolerance x_tol [m] (the largest error the robot should accept) and a speed effort
// v_eff [m/s] (the correction of v such an error may ask for) give the translational bandwidth
// ω = v_eff / x_tol [rad/s]: the gain of the LQR of ẋ = u with cost x²/x_tol² + u²/v_eff². Each
// law's gains then put its linearised closed loop at ω (the posture laws at the reference speed
// V, which their lateral dynamics depend on):
//
//   geometric (eqs. 8, 11)  K_P = ω I, k_r = 15 ω (the heading loop at k_r/5 = 3ω, faster than
//                           the translation it steers, as the cascade asks), Γ1 = ω I,
//                           Γ2 = ω²/4 I (the estimate's double pole at ω/2)
//   Kanayama                K_x = ω, K_y = ω²/V², K_θ = 2ω/V (e_y critically damped at ω)
//   Samson (Ramsete)        b = ω²/V², ζ = 0.7 (e_y at natural frequency ω)
//   offset point            K = ω
//   dynamic linearisation   K_p = ω², K_d = 2ω (critically damped at ω)
//   LTV (WPILib)            tolerances (x_tol, x_tol, θ_tol), efforts (v_eff, r_eff) with
//                           r_eff = x_tol ω²/V, θ_tol = r_eff/(√2 ω): e_x at ω, and e_y, whose
//                           linearisation ė_y = V e_θ, ė_θ = u_r is a double integrator of
//                           LQR natural frequency ω_n² = V r_eff/x_tol and damping from
//                           2ζω_n = √(2ω_n² + r_eff²/θ_tol²), critically damped at ω
//
// Every law's lateral loop is thus at ω, the LTV controller's included. (A heading tolerance of
// 1 rad and a yaw effort of 2ω would put the LTV controller's at √(2Vω/x_tol): 3.5 rad/s at
// ω = 1 rad/s, V = 0.3 m/s and x_tol = 5 cm, a stiffer lateral loop than any other law has.)
//
// The limits, the period, the delay and the mode are left as they are: they are the robot's.
#pragma once

#include <algorithm>
#include <cmath>

#include "unicycle/controller.hpp"

namespace unicycle {

/// `config` with every law's gains at the bandwidth ω = speed_effort / position_tolerance, the
/// posture laws linearised at `speed`. Throws std::invalid_argument naming the argument unless
/// all three are positive and finite and ω is at most 100 rad/s; the result is validated.
template <class Scalar>
ControllerConfig<Scalar> withBandwidth(ControllerConfig<Scalar> config, Scalar position_tolerance, Scalar speed_effort,
                                       Scalar speed) {
  detail::requireGain("position_tolerance", position_tolerance);
  detail::requireGain("speed_effort", speed_effort);
  detail::requireGain("speed", speed);
  const Scalar w = speed_effort / position_tolerance;
  if (!(w <= Scalar(100)))
    detail::fail("speed_effort", "over position_tolerance must be at most 100 rad/s, got " + detail::toText(w));
  TrackerGains<Scalar> tracker = TrackerGains<Scalar>::isotropic(w, 15 * w);
  tracker.transient_gain = config.tracker.transient_gain;  // the transient's shape is the robot's
  tracker.transient_error = config.tracker.transient_error;
  config.tracker = tracker;
  config.estimator = EstimatorGains<Scalar>::isotropic(w, w * w / 4);
  config.kanayama = {w, w * w / (speed * speed), 2 * w / speed};
  config.samson = {w * w / (speed * speed), Scalar(0.7)};
  config.offset_point.k = w;
  config.dynamic_linearization = {w * w, 2 * w};
  const Scalar yaw_effort = position_tolerance * w * w / speed;
  config.ltv.tolerance =
      Eigen::Matrix<Scalar, 3, 1>(position_tolerance, position_tolerance, yaw_effort / (std::sqrt(Scalar(2)) * w));
  config.ltv.effort = Vector2<Scalar>(speed_effort, yaw_effort);
  detail::require(config.validate());
  return config;
}

/// `config` with the geometric law's transient (TrackerGains::transient_gain) at a position
/// tolerance and a speed effort, Bryson style, as WPILib's LTV controller takes them (its first
/// tolerance and first effort): from position_tolerance on, K_P and k_r run at
/// ω = speed_effort / position_tolerance, never below their own gains (the Controller keeps the
/// heading loop within what its period and limits allow: LawSet::transientWithinLimits). The
/// gains near the reference, the estimator and the limits are left as they are. Throws std::invalid_argument naming the
/// argument unless both are positive and finite; the result is validated.
template <class Scalar>
ControllerConfig<Scalar> withTolerances(ControllerConfig<Scalar> config, Scalar position_tolerance,
                                        Scalar speed_effort) {
  detail::requireGain("position_tolerance", position_tolerance);
  detail::requireGain("speed_effort", speed_effort);
  TrackerGains<Scalar>& tracker = config.tracker;
  const Scalar kp = tracker.largestKp();
  tracker.transient_gain = std::max(Scalar(1), speed_effort / position_tolerance / kp);
  tracker.transient_error = position_tolerance;
  detail::require(config.validate());
  return config;
}

}  // namespace unicycle
