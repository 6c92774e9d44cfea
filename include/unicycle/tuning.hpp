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
//   LTV (WPILib)            tolerances (x_tol, x_tol, 1 rad), efforts (v_eff, 2ω · 1 rad/s)
//
// The limits, the period, the delay and the mode are left as they are: they are the robot's.
#pragma once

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
  config.tracker = TrackerGains<Scalar>::isotropic(w, 15 * w);
  config.estimator = EstimatorGains<Scalar>::isotropic(w, w * w / 4);
  config.kanayama = {w, w * w / (speed * speed), 2 * w / speed};
  config.samson = {w * w / (speed * speed), Scalar(0.7)};
  config.offset_point.k = w;
  config.dynamic_linearization = {w * w, 2 * w};
  config.ltv.tolerance = Eigen::Matrix<Scalar, 3, 1>(position_tolerance, position_tolerance, Scalar(1));
  config.ltv.effort = Vector2<Scalar>(speed_effort, 2 * w);
  config.validate();
  return config;
}

}  // namespace unicycle
