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

/// Which heading equilibria the law stabilises.
enum class HeadingMode : int {
  /// The paper's law (11): θ̃ = 0 and θ̃ = π both stable; the robot may track driving backwards.
  kBidirectional = 0,
  /// Never v < 0; θ̃ = 0 the only stable heading equilibrium (θ̃ = π repels):
  ///   v = max(0, uᵀ R e1),
  ///   r = r_d − (k_r / 5) · e_R                when tr(R̃) ≥ 0 (|θ̃| ≤ π/2),
  ///   r = r_d − (k_r / 5) · sign(e_R)          otherwise (sign(0) = +1: turn left when exactly
  ///                                             reversed).
  /// With exact estimates θ̃' = −(k_r/5) sin θ̃ inside the quarter turns: the paper's law's own
  /// local rate at θ̃ = 0 (its gain (k_r/2)·tr/(1+tr²) is k_r/5 at tr = 2), so the two modes
  /// agree to first order near alignment and differ only where the paper's law would reverse.
  /// Outside, the robot turns in place at the constant rate k_r/5 (v = 0) and reaches
  /// |θ̃| = π/2 in finite time. V = 1 − cos θ̃ then decreases, θ̃ → 0, Ψ → 0 and the
  /// translational loop converges as in the paper's cascade argument.
  kForwardOnly = 1,
};

/// When the tracker holds the given heading instead of R_d = u/‖u‖.
enum class HeadingHold : int {
  /// Only where R_d is undefined (‖u‖ below the minimum speed): status kDegenerateReference.
  kWhenDegenerate = 0,
  /// Whatever ‖u‖ (a controller at a stop): status kStopped.
  kAlways = 1,
};

template <class Scalar>
struct TrackerGains {
  Matrix2<Scalar> kp = Matrix2<Scalar>::Identity() * Scalar(0.7);  ///< K_P, symmetric positive definite
  Scalar kr = Scalar(2.5);                                         ///< k_r > 0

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

  /// Throws std::invalid_argument unless K_P is symmetric positive definite and k_r > 0, both at
  /// most kLargestGain.
  void validate() const {
    detail::requireGainMatrix("kp", kp);
    detail::requireGain("kr", kr);
  }
};

/// The command and every intermediate quantity of the law, for logging and analysis.
template <class Scalar>
struct TrackerOutput {
  Scalar speed = 0;                                 ///< v
  Scalar yaw_rate = 0;                              ///< r
  Vector2<Scalar> u = Vector2<Scalar>::Zero();      ///< virtual input u, eq. (8)
  Vector2<Scalar> u_dot = Vector2<Scalar>::Zero();  ///< u̇ with the estimates for δ, δ̇
  SO2<Scalar> desired_heading;                      ///< R_d
  Scalar attitude_error = 0;                        ///< e_R = sin θ̃
  Scalar trace = 2;                                 ///< tr(R̃) = 2 cos θ̃
  Scalar desired_yaw_rate = 0;                      ///< r_d
  Status status = Status::kOk;
};

template <class Scalar_>
class GeometricTracker {
 public:
  using Scalar = Scalar_;
  using Vector = Vector2<Scalar>;
  using Gains = TrackerGains<Scalar>;
  using Output = TrackerOutput<Scalar>;

  /// Default ‖u‖ below which R_d is undefined for practical purposes [m/s].
  static constexpr Scalar defaultMinimumSpeed() noexcept {
    return std::numeric_limits<Scalar>::epsilon() > Scalar(1e-10) ? Scalar(1e-4) : Scalar(1e-8);
  }

  explicit GeometricTracker(const Gains& gains = Gains::paper(), Scalar minimum_speed = defaultMinimumSpeed(),
                            HeadingMode mode = HeadingMode::kBidirectional)
      : gains_(gains), minimum_speed_(minimum_speed), mode_(mode) {
    gains_.validate();
    detail::requirePositive("minimum_speed", minimum_speed);
    detail::requireAtMost("minimum_speed", minimum_speed, kLargestMagnitude);
    if (mode != HeadingMode::kBidirectional && mode != HeadingMode::kForwardOnly)
      detail::fail("mode", "must be kBidirectional or kForwardOnly");
  }

  const Gains& gains() const noexcept { return gains_; }
  Scalar minimumSpeed() const noexcept { return minimum_speed_; }
  HeadingMode mode() const noexcept { return mode_; }

  /// The law at one instant. Never throws or allocates.
  ///
  /// Below ‖u‖ = minimum_speed the desired heading is undefined. The tracker then keeps
  /// R_d = held_heading (a controller passes the last R_d it had; the default is R itself),
  /// sets r_d = 0, steers R towards R_d with the feedback term alone, and keeps v = uᵀ R e1,
  /// which goes to zero continuously with u; the status is kDegenerateReference. No division
  /// by ‖u‖ happens there, so the command stays finite however small u gets. `hold` asks for
  /// the same branch whatever ‖u‖ (HeadingHold::kAlways: a controller at a stop), with status
  /// kStopped.
  /// Non-finite input gives a zero command with kNonFiniteInput; finite input whose command or
  /// intermediates would leave the library's range (kLargestMagnitude) gives a zero command with
  /// kOutOfRange. The command is therefore always finite.
  Output compute(const Vector& position, const SO2<Scalar>& heading, const ReferenceState<Scalar>& reference,
                 const Vector& disturbance_estimate, const Vector& disturbance_rate_estimate) const noexcept {
    return compute(position, heading, reference, disturbance_estimate, disturbance_rate_estimate, heading,
                   HeadingHold::kWhenDegenerate);
  }

  UNICYCLE_HOT_INLINE Output compute(const Vector& position, const SO2<Scalar>& heading,
                                     const ReferenceState<Scalar>& reference, const Vector& disturbance_estimate,
                                     const Vector& disturbance_rate_estimate, const SO2<Scalar>& held_heading,
                                     HeadingHold hold) const noexcept {
    return inRange(
        law<true>(position, heading, reference, disturbance_estimate, disturbance_rate_estimate, held_heading, hold),
        held_heading);
  }

  /// compute() for a caller that has checked every input finite itself (the Controller): the
  /// same output without the input test.
  UNICYCLE_HOT_INLINE Output compute(detail::CheckedInputs, const Vector& position, const SO2<Scalar>& heading,
                                     const ReferenceState<Scalar>& reference, const Vector& disturbance_estimate,
                                     const Vector& disturbance_rate_estimate, const SO2<Scalar>& held_heading,
                                     HeadingHold hold) const noexcept {
    return inRange(
        law<false>(position, heading, reference, disturbance_estimate, disturbance_rate_estimate, held_heading, hold),
        held_heading);
  }

 private:
  /// Finite inputs can still overflow (a position of 1e160 squares to ∞): every intermediate
  /// that reaches the command is checked, and an out-of-range one gives a zero command.
  UNICYCLE_HOT_INLINE static Output inRange(const Output& out, const SO2<Scalar>& held_heading) noexcept {
    if (out.status != Status::kNonFiniteInput &&
        !detail::allInRange<Scalar>({out.speed, out.yaw_rate, out.u.x(), out.u.y(), out.u_dot.x(), out.u_dot.y(),
                                     out.desired_yaw_rate, out.attitude_error, out.trace})) {
      Output rejected;
      rejected.desired_heading = held_heading;
      rejected.status = Status::kOutOfRange;
      return rejected;
    }
    return out;
  }

 public:
  /// Deprecated: the bool `hold` is HeadingHold::kAlways when true.
  [[deprecated("pass HeadingHold::kAlways or HeadingHold::kWhenDegenerate")]] Output compute(
      const Vector& position, const SO2<Scalar>& heading, const ReferenceState<Scalar>& reference,
      const Vector& disturbance_estimate, const Vector& disturbance_rate_estimate, const SO2<Scalar>& held_heading,
      bool hold) const noexcept {
    return compute(position, heading, reference, disturbance_estimate, disturbance_rate_estimate, held_heading,
                   hold ? HeadingHold::kAlways : HeadingHold::kWhenDegenerate);
  }

  /// The feedback part of r, r_d − r: eq. (11)'s (k_r/2) tr(R̃)/(1 + tr(R̃)²) e_R, or the
  /// forward-only law's (k_r/5) e_R (quarter turns) and (k_r/5) sign(e_R) (beyond).
  Scalar headingFeedback(Scalar trace, Scalar attitude_error) const noexcept {
    if (mode_ == HeadingMode::kForwardOnly) {
      const Scalar gain = gains_.kr / Scalar(5);
      if (trace >= Scalar(0)) return gain * attitude_error;
      return attitude_error >= Scalar(0) ? gain : -gain;
    }
    // r = r_d − (k_r/2) tr(R̃) / (1 + tr(R̃)²) e_R, eq. (11)
    return gains_.kr / 2 * trace / (1 + trace * trace) * attitude_error;
  }

 private:
  template <bool kCheckInputs>
  UNICYCLE_HOT_INLINE Output law(const Vector& position, const SO2<Scalar>& heading,
                                 const ReferenceState<Scalar>& reference, const Vector& disturbance_estimate,
                                 const Vector& disturbance_rate_estimate, const SO2<Scalar>& held_heading,
                                 HeadingHold hold_mode) const noexcept {
    const bool hold = hold_mode == HeadingHold::kAlways;
    Output out;
    if (kCheckInputs && !detail::allFiniteScalars<Scalar>(
                            {position.x(), position.y(), heading.cos(), heading.sin(), reference.position.x(),
                             reference.position.y(), reference.velocity.x(), reference.velocity.y(),
                             reference.acceleration.x(), reference.acceleration.y(), disturbance_estimate.x(),
                             disturbance_estimate.y(), disturbance_rate_estimate.x(), disturbance_rate_estimate.y()})) {
      out.desired_heading = heading;
      out.status = Status::kNonFiniteInput;
      return out;
    }
    const Vector forward = heading.forward();  // R e1
    // u = −K_P (X − X_d) − δ̂ + Ẋ_d, eq. (8)
    out.u = -gains_.kp * (position - reference.position) - disturbance_estimate + reference.velocity;
    // v = uᵀ R e1, eq. (3); the forward-only mode never reverses
    const Scalar along = out.u.dot(forward);                                      // ‖u‖ cos θ̃
    const Scalar across = out.u.x() * heading.sin() - out.u.y() * heading.cos();  // ‖u‖ sin θ̃
    out.speed = mode_ == HeadingMode::kForwardOnly ? std::max(along, Scalar(0)) : along;
    // u̇ = −K_P (v R e1 + δ̂ − Ẋ_d) − δ̂' + Ẍ_d
    out.u_dot = -gains_.kp * (out.speed * forward + disturbance_estimate - reference.velocity) -
                disturbance_rate_estimate + reference.acceleration;
    const Scalar norm2 = out.u.squaredNorm();
    if (hold || !(norm2 > minimum_speed_ * minimum_speed_)) {
      out.desired_heading = held_heading;
      out.status = hold ? Status::kStopped : Status::kDegenerateReference;
      // R̃ = R_dᵀ R = [[tr/2, −e_R], [e_R, tr/2]]: cos θ̃ = c_d c + s_d s, sin θ̃ = c_d s − s_d c
      const Scalar cd = held_heading.cos(), sd = held_heading.sin();
      out.trace = 2 * (cd * heading.cos() + sd * heading.sin());
      out.attitude_error = cd * heading.sin() - sd * heading.cos();
      out.yaw_rate = -headingFeedback(out.trace, out.attitude_error);  // r_d = 0
      return out;
    }
    const Scalar inverse_norm = Scalar(1) / std::sqrt(norm2);
    // R_d e1 = u / ‖u‖, eq. (3)
    out.desired_heading = SO2<Scalar>::fromCosSinUnchecked(out.u.x() * inverse_norm, out.u.y() * inverse_norm);
    // tr(R̃) = 2 cos θ̃ and e_R = ½ (R̃ − R̃ᵀ)^∨ = sin θ̃, eq. (9)
    out.trace = 2 * along * inverse_norm;
    out.attitude_error = across * inverse_norm;
    // r_d = (R_dᵀ Ṙ_d)^∨ = (u_x u̇_y − u_y u̇_x) / ‖u‖²
    out.desired_yaw_rate = (out.u.x() * out.u_dot.y() - out.u.y() * out.u_dot.x()) / norm2;
    if (mode_ == HeadingMode::kForwardOnly) {
      out.yaw_rate = out.desired_yaw_rate - headingFeedback(out.trace, out.attitude_error);
    } else {
      // r = r_d − (k_r/2) tr(R̃) / (1 + tr(R̃)²) e_R, eq. (11). With tr = 2 along/‖u‖ and
      // e_R = across/‖u‖ the term is k_r · along · across / (‖u‖² + 4 along²): the same value,
      // computed without the square root, so that r waits for no more than two divisions.
      out.yaw_rate = out.desired_yaw_rate - gains_.kr * along * across / (norm2 + 4 * along * along);
    }
    return out;
  }

  Gains gains_;
  Scalar minimum_speed_;
  HeadingMode mode_;
};

using TrackerGainsd = TrackerGains<double>;
using TrackerGainsf = TrackerGains<float>;
using TrackerOutputd = TrackerOutput<double>;
using TrackerOutputf = TrackerOutput<float>;
using GeometricTrackerd = GeometricTracker<double>;
using GeometricTrackerf = GeometricTracker<float>;

}  // namespace unicycle
