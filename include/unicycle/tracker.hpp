// The geometric tracker on SO(2) (paper eqs. 3, 8, 9–11, as resolved in the specification).
//
//   u   = −K_P (X − X_d) − δ̂ + Ẋ_d                               (8)
//   v   = uᵀ R e1,   R_d = [u, J u] / ‖u‖                         (3)
//   R̃  = R_dᵀ R,   e_R = ½ (R̃ − R̃ᵀ)^∨ = sin θ̃,   tr(R̃) = 2 cos θ̃   (9)
//   u̇   = −K_P (v R e1 + δ̂ − Ẋ_d) − δ̂' + Ẍ_d
//   r_d = (R_dᵀ Ṙ_d)^∨ = (u_x u̇_y − u_y u̇_x) / ‖u‖²
//   r   = r_d − (k_r/2) · tr(R̃) / (1 + tr(R̃)²) · e_R                (11)
//
// Eq. (11) is implemented exactly as printed, k_r/2 included. With ė_R = ½ tr(R̃)(r − r_d)
// (eq. 10) it gives ė_R = −(k_r/4) · tr(R̃)²/(1 + tr(R̃)²) · e_R when the estimate is exact; the
// paper's eq. (13) prints k_r/2 there, a factor-of-two slip of the paper.
//
// Heading equilibria: θ̃ = 0 and θ̃ = π are stable (at π the robot drives backwards with
// v = −‖u‖ and still achieves Ẋ = u), θ̃ = ±π/2 unstable. The law never turns more than a
// quarter turn to meet u and never unwinds an angle: it sees the heading only through R̃.
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/reference.hpp"
#include "unicycle/so2.hpp"

namespace unicycle {

template <class Scalar> struct TrackerGains {
  Matrix2<Scalar> kp = Matrix2<Scalar>::Identity() * Scalar(0.7);  ///< K_P, symmetric positive definite
  Scalar kr = Scalar(2.5);                                          ///< k_r > 0

  static TrackerGains isotropic(Scalar kp, Scalar kr) {
    detail::requirePositive("kp", kp);
    detail::requirePositive("kr", kr);
    TrackerGains g;
    g.kp = Matrix2<Scalar>::Identity() * kp;
    g.kr = kr;
    return g;
  }
  /// The paper's Section 4: K_P = 0.7 I, k_r = 2.5.
  static TrackerGains paper() { return isotropic(Scalar(0.7), Scalar(2.5)); }

  void validate() const {
    detail::requireSymmetricPositiveDefinite("kp", kp);
    detail::requirePositive("kr", kr);
  }
};

/// The command and every intermediate quantity of the law, for logging and analysis.
template <class Scalar> struct TrackerOutput {
  Scalar speed = 0;                                  ///< v
  Scalar yaw_rate = 0;                               ///< r
  Vector2<Scalar> u = Vector2<Scalar>::Zero();       ///< virtual input u, eq. (8)
  Vector2<Scalar> u_dot = Vector2<Scalar>::Zero();   ///< u̇ with the estimates for δ, δ̇
  SO2<Scalar> desired_heading;                       ///< R_d
  Scalar attitude_error = 0;                         ///< e_R = sin θ̃
  Scalar trace = 2;                                  ///< tr(R̃) = 2 cos θ̃
  Scalar desired_yaw_rate = 0;                       ///< r_d
  Status status = Status::kOk;
};

template <class Scalar_> class GeometricTracker {
 public:
  using Scalar = Scalar_;
  using Vector = Vector2<Scalar>;
  using Gains = TrackerGains<Scalar>;
  using Output = TrackerOutput<Scalar>;

  /// Default ‖u‖ below which R_d is undefined for practical purposes [m/s].
  static constexpr Scalar defaultMinimumSpeed() noexcept {
    return std::numeric_limits<Scalar>::epsilon() > Scalar(1e-10) ? Scalar(1e-4) : Scalar(1e-8);
  }

  explicit GeometricTracker(const Gains& gains = Gains::paper(),
                            Scalar minimum_speed = defaultMinimumSpeed())
      : gains_(gains), minimum_speed_(minimum_speed) {
    gains_.validate();
    detail::requirePositive("minimum_speed", minimum_speed);
  }

  const Gains& gains() const noexcept { return gains_; }
  Scalar minimumSpeed() const noexcept { return minimum_speed_; }

  /// The law at one instant. Never throws or allocates.
  ///
  /// Below ‖u‖ = minimum_speed the desired heading is undefined; the output is then
  /// R_d = R (so e_R = 0, tr(R̃) = 2), r_d = r = 0, v = uᵀ R e1, with kDegenerateReference.
  /// Non-finite input gives a zero command with kNonFiniteInput.
  Output compute(const Vector& position, const SO2<Scalar>& heading,
                 const ReferenceState<Scalar>& reference, const Vector& disturbance_estimate,
                 const Vector& disturbance_rate_estimate) const noexcept {
    Output out;
    if (!detail::allFinite(position) || !std::isfinite(heading.cos()) ||
        !std::isfinite(heading.sin()) || !detail::allFinite(reference.position) ||
        !detail::allFinite(reference.velocity) || !detail::allFinite(reference.acceleration) ||
        !detail::allFinite(disturbance_estimate) || !detail::allFinite(disturbance_rate_estimate)) {
      out.desired_heading = heading;
      out.status = Status::kNonFiniteInput;
      return out;
    }
    const Vector forward = heading.forward();  // R e1
    // u = −K_P (X − X_d) − δ̂ + Ẋ_d, eq. (8)
    out.u = -gains_.kp * (position - reference.position) - disturbance_estimate + reference.velocity;
    // v = uᵀ R e1, eq. (3)
    out.speed = out.u.dot(forward);
    // u̇ = −K_P (v R e1 + δ̂ − Ẋ_d) − δ̂' + Ẍ_d
    out.u_dot = -gains_.kp * (out.speed * forward + disturbance_estimate - reference.velocity) -
                disturbance_rate_estimate + reference.acceleration;
    const Scalar norm2 = out.u.squaredNorm();
    if (!(norm2 > minimum_speed_ * minimum_speed_)) {
      out.desired_heading = heading;
      out.status = Status::kDegenerateReference;
      return out;
    }
    const Scalar norm = std::sqrt(norm2);
    // R_d e1 = u / ‖u‖, eq. (3)
    out.desired_heading = SO2<Scalar>::fromCosSinUnchecked(out.u.x() / norm, out.u.y() / norm);
    // R̃ = R_dᵀ R = [[tr/2, −e_R], [e_R, tr/2]]
    const SO2<Scalar> error = out.desired_heading.inverse() * heading;
    out.trace = 2 * error.cos();
    out.attitude_error = error.sin();  // ½ (R̃ − R̃ᵀ)^∨, eq. (9)
    // r_d = (R_dᵀ Ṙ_d)^∨
    out.desired_yaw_rate = (out.u.x() * out.u_dot.y() - out.u.y() * out.u_dot.x()) / norm2;
    // r = r_d − (k_r/2) tr(R̃) / (1 + tr(R̃)²) e_R, eq. (11)
    out.yaw_rate = out.desired_yaw_rate - gains_.kr / 2 * out.trace /
                                              (1 + out.trace * out.trace) * out.attitude_error;
    return out;
  }

 private:
  Gains gains_;
  Scalar minimum_speed_;
};

using TrackerGainsd = TrackerGains<double>;
using TrackerGainsf = TrackerGains<float>;
using TrackerOutputd = TrackerOutput<double>;
using TrackerOutputf = TrackerOutput<float>;
using GeometricTrackerd = GeometricTracker<double>;
using GeometricTrackerf = GeometricTracker<float>;

}  // namespace unicycle
