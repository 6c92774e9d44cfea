// The geometric tracker on SO(2): eqs. (3), (8), (9)–(11) as the specification resolves them,
// u = −K_P (X − X_d) − δ̂ + Ẋ_d, v = uᵀ R e1, R_d = [u, J u]/‖u‖, r = r_d − (k_r/2) tr(R̃)/(1 + tr(R̃)²) e_R,
// with its one-way modes and the law with the estimates beyond the paper's (docs/design-notes.md).
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/estimates.hpp"
#include "unicycle/heading_mode.hpp"
#include "unicycle/reference.hpp"
#include "unicycle/so2.hpp"
#include "unicycle/tracker_gains.hpp"

namespace unicycle {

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

  /// `speed_bound` (one-way modes only; +∞: none) caps |v| by scaling u down to that length
  /// before v = uᵀ R e1 is taken: R_d, r_d and the heading feedback are those of the unscaled u.
  /// A limiter that scales v and r together to meet a speed limit (keeping the curvature) would
  /// otherwise slow the turn with the speed: far from the reference, ‖u‖ = ‖K_P e‖ is large and
  /// the robot circled at the speed limit without turning towards it.
  explicit GeometricTracker(const Gains& gains = Gains::paper(), Scalar minimum_speed = defaultMinimumSpeed(),
                            HeadingMode mode = HeadingMode::kBidirectional,
                            Scalar speed_bound = std::numeric_limits<Scalar>::infinity())
      : gains_(gains), minimum_speed_(minimum_speed), mode_(mode), speed_bound_(speed_bound) {
    const bool one_of =
        mode == HeadingMode::kBidirectional || mode == HeadingMode::kForwardOnly || mode == HeadingMode::kBackwardOnly;
    detail::require(detail::Check()
                        .add(gains.validate())
                        .that(speed_bound > 0, "speed_bound", "must be > 0 (+inf: none)", speed_bound)
                        .positive("minimum_speed", minimum_speed)
                        .atMost("minimum_speed", minimum_speed, kLargestMagnitude)
                        .that(mode != HeadingMode::kDirectionOfTravel, "mode",
                              "kDirectionOfTravel is a Controller's mode; a tracker takes kBidirectional, "
                              "kForwardOnly or kBackwardOnly")
                        .that(one_of, "mode", "must be kBidirectional, kForwardOnly or kBackwardOnly")
                        .problem());
  }

  const Gains& gains() const noexcept { return gains_; }
  Scalar minimumSpeed() const noexcept { return minimum_speed_; }
  HeadingMode mode() const noexcept { return mode_; }
  Scalar speedBound() const noexcept { return speed_bound_; }

  /// The law at one instant. Never throws or allocates.
  ///
  /// Below ‖u‖ = minimum_speed the desired heading is undefined. The tracker then keeps
  /// R_d = held_heading (a controller passes the last R_d it had; the default is R itself),
  /// sets r_d = 0, steers R towards R_d with the feedback term alone, and keeps v = uᵀ R e1,
  /// which goes to zero continuously with u; the status is kDegenerateReference. No division
  /// by ‖u‖ happens there, so the command stays finite however small u gets. `hold` asks for
  /// the same branch whatever ‖u‖ (HeadingHold::kAlways: a controller at a stop), with status
  /// kStopped. A reference that carries a heading (a turn in place) gives that branch its
  /// heading and rate instead: R_d = the reference's heading, r_d = its yaw rate, so that
  /// θ̃' = −feedback and the heading error decays as the one-way law's feedback drives it.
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
    // One copy of the law for both directions: backwards is the law of the turned robot.
    const bool backward = mode_ == HeadingMode::kBackwardOnly;
    const SO2<Scalar>& held = heldFor(reference, held_heading);
    Output out = law<true>(position, backward ? turned(heading) : heading, reference, disturbance_estimate,
                           disturbance_rate_estimate, backward ? turned(held) : held, hold);
    if (backward) out = turned(out);
    return inRange(out, held);
  }

  /// compute() for a caller that has checked every input finite itself (the Controller): the
  /// same output without the input test.
  UNICYCLE_HOT_INLINE Output compute(detail::CheckedInputs, const Vector& position, const SO2<Scalar>& heading,
                                     const ReferenceState<Scalar>& reference, const Vector& disturbance_estimate,
                                     const Vector& disturbance_rate_estimate, const SO2<Scalar>& held_heading,
                                     HeadingHold hold) const noexcept {
    // One copy of the law for both directions: backwards is the law of the turned robot.
    const bool backward = mode_ == HeadingMode::kBackwardOnly;
    const SO2<Scalar>& held = heldFor(reference, held_heading);
    Output out = law<false>(position, backward ? turned(heading) : heading, reference, disturbance_estimate,
                            disturbance_rate_estimate, backward ? turned(held) : held, hold);
    if (backward) out = turned(out);
    return inRange(out, held);
  }

  /// The law with an estimate beyond the paper's (δ = δ_w + |v| R c, θ̇ = (1 + s) r + b0 + b1 v),
  /// for a caller that has checked every input finite. δ̂ depends on the v it commands, and δ̂' on
  /// v̇ and on the heading's true rate ρ = (1 + ŝ) r + b̂0 + b̂1 v, so both v and r_d are fixed points;
  /// each is affine in its unknown and is solved in closed form (docs/disturbances.md):
  ///
  ///   u0 = −K_P (X − X_d) − δ̂_w + Ẋ_d,  a = u0ᵀ R e1,  s = sign(a)
  ///   v  = a / (1 + k̂ + s ĉ_x),   u = u0 − |v| R ĉ    (uᵀ R e1 = (1 + k̂) v: eq. 3's direction)
  ///   u̇  = p + ρ q,   r_d = (u × u̇)/‖u‖² = A + B ρ,   ρ = r_d − feedback
  ///   ⇒ r_d = (A − B · feedback) / (1 − B),   r = (ρ − b̂0 − b̂1 v) / (1 + ŝ).
  ///
  /// With ĉ = 0, k̂ = 0, b̂ = 0 and ŝ = 0 this is the paper's law. ‖ĉ‖ ≤ 0.9 and |ŝ| ≤ 0.9 (the
  /// estimator's bounds) keep 1 + s ĉ_x ≥ 0.1 and 1 + ŝ ≥ 0.1; 1 − B is kept at least 1/2 (B = O(‖ĉ‖), far from 1 for
  /// any slip a robot drives with).
  UNICYCLE_HOT_INLINE Output compute(detail::CheckedInputs, const Vector& position, const SO2<Scalar>& heading,
                                     const ReferenceState<Scalar>& reference,
                                     const DisturbanceEstimate<Scalar>& estimate, const SO2<Scalar>& held_heading,
                                     HeadingHold hold_mode) const noexcept {
    const bool backward = mode_ == HeadingMode::kBackwardOnly;
    DisturbanceEstimate<Scalar> used = estimate;
    if (backward) {  // the same δ and bias in the turned frame
      used.body_slip = -estimate.body_slip;
      used.yaw_bias_per_speed = -estimate.yaw_bias_per_speed;
    }
    const SO2<Scalar>& held = heldFor(reference, held_heading);
    Output out = extendedLaw(position, backward ? turned(heading) : heading, reference, used,
                             backward ? turned(held) : held, hold_mode);
    if (backward) out = turned(out);
    return inRange(out, held);
  }

  /// R turned by half a turn, −R: the frame in which a robot driving backwards drives forwards.
  UNICYCLE_HOT_INLINE static SO2<Scalar> turned(const SO2<Scalar>& r) noexcept { return r.halfTurn(); }

 private:
  /// The heading held where R_d is undefined or held: the reference's own when it carries one.
  UNICYCLE_HOT_INLINE static const SO2<Scalar>& heldFor(const ReferenceState<Scalar>& reference,
                                                        const SO2<Scalar>& held_heading) noexcept {
    return reference.has_heading ? reference.heading : held_heading;
  }
  /// r_d where the heading is held: the reference's yaw rate when it carries a heading, else 0.
  UNICYCLE_HOT_INLINE static Scalar heldRate(const ReferenceState<Scalar>& reference) noexcept {
    return reference.has_heading ? reference.yaw_rate : Scalar(0);
  }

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
  /// The feedback part of r, r_d − r: eq. (11)'s (k_r/2) tr(R̃)/(1 + tr(R̃)²) e_R; the one-way
  /// laws' is the same up to its peak (tr(R̃) ≥ 2/√6) and the peak k_r √5/10 sign(e_R) beyond,
  /// with R̃ in the turned frame for kBackwardOnly.
  UNICYCLE_HOT_INLINE Scalar headingFeedback(Scalar trace, Scalar attitude_error) const noexcept {
    return headingFeedback(gains_.kr, trace, attitude_error);
  }
  /// headingFeedback at the gain kr (k_r as the transient scales it).
  UNICYCLE_HOT_INLINE Scalar headingFeedback(Scalar kr, Scalar trace, Scalar attitude_error) const noexcept {
    if (oneWay() && trace < kPeakTrace) {  // beyond the peak: the peak
      const Scalar peak = kr * kPeakFeedback;
      return attitude_error >= Scalar(0) ? peak : -peak;
    }
    // r = r_d − (k_r/2) tr(R̃) / (1 + tr(R̃)²) e_R, eq. (11)
    return kr / 2 * trace / (1 + trace * trace) * attitude_error;
  }

 private:
  /// The one-way laws (forward-only, and backward-only in the turned frame).
  UNICYCLE_HOT_INLINE bool oneWay() const noexcept { return mode_ != HeadingMode::kBidirectional; }
  /// The one-way modes' v ≥ 0 applies under `hold_mode` (not at a stop held both ways).
  UNICYCLE_HOT_INLINE bool clampsSpeed(HeadingHold hold_mode) const noexcept {
    return oneWay() && hold_mode != HeadingHold::kAlwaysBothWays;
  }
  /// min(1, bound/‖u‖) for ‖u‖² = norm2.
  UNICYCLE_HOT_INLINE Scalar boundScale(Scalar norm2) const noexcept {
    return norm2 > speed_bound_ * speed_bound_ ? speed_bound_ / std::sqrt(norm2) : Scalar(1);
  }

  /// The output of the law in the turned frame, back in the robot's: v → −v, R_d → −R_d (r, u, u̇,
  /// e_R and tr(R̃) are the same in both).
  UNICYCLE_HOT_INLINE static Output turned(Output out) noexcept {
    out.speed = -out.speed;
    out.desired_heading = turned(out.desired_heading);
    return out;
  }

  template <bool kCheckInputs>
  UNICYCLE_HOT_INLINE Output law(const Vector& position, const SO2<Scalar>& heading,
                                 const ReferenceState<Scalar>& reference, const Vector& disturbance_estimate,
                                 const Vector& disturbance_rate_estimate, const SO2<Scalar>& held_heading,
                                 HeadingHold hold_mode) const noexcept {
    const bool hold = hold_mode != HeadingHold::kWhenDegenerate;
    Output out;
    if (kCheckInputs &&
        !detail::allFiniteScalars<Scalar>(
            {position.x(), position.y(), heading.cos(), heading.sin(), reference.position.x(), reference.position.y(),
             reference.velocity.x(), reference.velocity.y(), reference.acceleration.x(), reference.acceleration.y(),
             reference.yaw_rate, reference.heading.cos(), reference.heading.sin(), disturbance_estimate.x(),
             disturbance_estimate.y(), disturbance_rate_estimate.x(), disturbance_rate_estimate.y()})) {
      out.desired_heading = heading;
      out.status = Status::kNonFiniteInput;
      return out;
    }
    const Vector forward = heading.forward();  // R e1
    const Vector error = position - reference.position;
    // K_P and k_r scaled by g(‖e‖) (TrackerGains::transient_gain); the gains themselves at g = 1
    Scalar g = 1, rate_per_error = 0;
    if (gains_.scheduled()) gains_.transientScale(error.norm(), g, rate_per_error);
    const Matrix2<Scalar> kp = g * gains_.kp;
    const Scalar kr = g * gains_.kr;
    // u = −K_P (X − X_d) − δ̂ + Ẋ_d, eq. (8)
    out.u = -kp * error - disturbance_estimate + reference.velocity;
    // v = uᵀ R e1, eq. (3); the forward-only mode never reverses
    const Scalar along = out.u.dot(forward);                                      // ‖u‖ cos θ̃
    const Scalar across = out.u.x() * heading.sin() - out.u.y() * heading.cos();  // ‖u‖ sin θ̃
    out.speed = oneWay()
                    ? (clampsSpeed(hold_mode) ? std::max(along, Scalar(0)) : along) * boundScale(out.u.squaredNorm())
                    : along;
    // u̇ = −K_P (v R e1 + δ̂ − Ẋ_d) − δ̂' + Ẍ_d, and −ġ K_P e where the gains are scheduled
    const Vector error_rate = out.speed * forward + disturbance_estimate - reference.velocity;
    out.u_dot = -kp * error_rate - disturbance_rate_estimate + reference.acceleration;
    if (rate_per_error != 0) out.u_dot -= rate_per_error * error.dot(error_rate) * (gains_.kp * error);
    const Scalar norm2 = out.u.squaredNorm();
    if (desiredHeading(out, heading, along, across, norm2, held_heading, hold)) {
      out.desired_yaw_rate = heldRate(reference);  // 0, or the reference's own
      out.yaw_rate = out.desired_yaw_rate - headingFeedback(kr, out.trace, out.attitude_error);
      return out;
    }
    // r_d = (R_dᵀ Ṙ_d)^∨ = (u_x u̇_y − u_y u̇_x) / ‖u‖²
    out.desired_yaw_rate = (out.u.x() * out.u_dot.y() - out.u.y() * out.u_dot.x()) / norm2;
    out.yaw_rate = out.desired_yaw_rate - feedbackAlong(kr, out, along, across, norm2);
    return out;
  }

  /// headingFeedback where R_d = u/‖u‖, from along = uᵀ R e1, across = ‖u‖ sin θ̃ and ‖u‖²
  /// (`out` holding tr(R̃) and e_R). For eq. (11), with tr = 2 along/‖u‖ and e_R = across/‖u‖,
  /// (k_r/2) tr / (1 + tr²) e_R is k_r · along · across / (‖u‖² + 4 along²): the same value,
  /// computed without the square root, so that r waits for no more than two divisions.
  UNICYCLE_HOT_INLINE Scalar feedbackAlong(Scalar kr, const Output& out, Scalar along, Scalar across,
                                           Scalar norm2) const noexcept {
    return oneWay() ? headingFeedback(kr, out.trace, out.attitude_error)
                    : kr * along * across / (norm2 + 4 * along * along);
  }

  /// R_d = u/‖u‖ (eq. 3) with tr(R̃) = 2 cos θ̃ and e_R = sin θ̃ (eq. 9) into `out`, from
  /// along = uᵀ R e1 and across = ‖u‖ sin θ̃. Where R_d is undefined (‖u‖ below the minimum speed)
  /// or `hold` asks for it, the held heading instead, with its status; true then.
  UNICYCLE_HOT_INLINE bool desiredHeading(Output& out, const SO2<Scalar>& heading, Scalar along, Scalar across,
                                          Scalar norm2, const SO2<Scalar>& held_heading, bool hold) const noexcept {
    if (hold || !(norm2 > minimum_speed_ * minimum_speed_)) {
      out.desired_heading = held_heading;
      out.status = hold ? Status::kStopped : Status::kDegenerateReference;
      // R̃ = R_dᵀ R = [[tr/2, −e_R], [e_R, tr/2]]: cos θ̃ = c_d c + s_d s, sin θ̃ = c_d s − s_d c
      const Scalar cd = held_heading.cos(), sd = held_heading.sin();
      out.trace = 2 * (cd * heading.cos() + sd * heading.sin());
      out.attitude_error = cd * heading.sin() - sd * heading.cos();
      return true;
    }
    const Scalar inverse_norm = Scalar(1) / std::sqrt(norm2);
    out.desired_heading = SO2<Scalar>::fromCosSinUnchecked(out.u.x() * inverse_norm, out.u.y() * inverse_norm);
    out.trace = 2 * along * inverse_norm;
    out.attitude_error = across * inverse_norm;
    return false;
  }

  UNICYCLE_HOT_INLINE Output extendedLaw(const Vector& position, const SO2<Scalar>& heading,
                                         const ReferenceState<Scalar>& reference,
                                         const DisturbanceEstimate<Scalar>& estimate, const SO2<Scalar>& held_heading,
                                         HeadingHold hold_mode) const noexcept {
    Output out;
    // In scalars, as the extended estimator: no 2-vector built from scalars is read back as a
    // packet. R e1 = (c, s), R e2 = (−s, c).
    const Scalar c = heading.cos(), s = heading.sin();
    const Scalar slip_x = c * estimate.body_slip.x() - s * estimate.body_slip.y();  // R ĉ
    const Scalar slip_y = s * estimate.body_slip.x() + c * estimate.body_slip.y();
    const Scalar ex = position.x() - reference.position.x(), ey = position.y() - reference.position.y();
    // K_P and k_r scaled by g(‖e‖) (TrackerGains::transient_gain); the gains themselves at g = 1
    Scalar g = 1, rate_per_error = 0;
    if (gains_.scheduled()) gains_.transientScale(std::sqrt(ex * ex + ey * ey), g, rate_per_error);
    const Scalar k00 = g * gains_.kp(0, 0), k01 = g * gains_.kp(0, 1), k10 = g * gains_.kp(1, 0),
                 k11 = g * gains_.kp(1, 1);
    const Scalar kr = g * gains_.kr;
    const Scalar u0x = -(k00 * ex + k01 * ey) - estimate.drift.x() + reference.velocity.x();
    const Scalar u0y = -(k10 * ex + k11 * ey) - estimate.drift.y() + reference.velocity.y();
    const Scalar a = u0x * c + u0y * s;
    const Scalar sign = a >= 0 ? Scalar(1) : Scalar(-1);
    // dv/da; 1 + k̂ + s ĉ_x ≥ 0.1 for the estimator's bounds, kept so for any estimate
    const Scalar scale = Scalar(1) / std::max(1 + estimate.speed_scale + sign * estimate.body_slip.x(), Scalar(0.1));
    const bool clamped = clampsSpeed(hold_mode) && a < 0;  // v held at 0
    out.speed = clamped ? Scalar(0) : a * scale * (oneWay() ? boundScale(u0x * u0x + u0y * u0y) : Scalar(1));
    const Scalar magnitude = std::abs(out.speed);
    const Scalar ux = u0x - magnitude * slip_x, uy = u0y - magnitude * slip_y;
    // u̇0 = −K_P (Ẋ̂ − Ẋ_d) − δ̂'_w + Ẍ_d with Ẋ̂ = (1 + k̂) v R e1 + δ̂_w + |v| R ĉ
    const Scalar delivered = out.speed * (1 + estimate.speed_scale);
    const Scalar wx = delivered * c + estimate.drift.x() + magnitude * slip_x - reference.velocity.x();
    const Scalar wy = delivered * s + estimate.drift.y() + magnitude * slip_y - reference.velocity.y();
    Scalar u0x_dot = -(k00 * wx + k01 * wy) - estimate.drift_rate.x() + reference.acceleration.x();
    Scalar u0y_dot = -(k10 * wx + k11 * wy) - estimate.drift_rate.y() + reference.acceleration.y();
    if (rate_per_error != 0) {  // −ġ K_P e, ġ = (dg/d‖e‖) eᵀė/‖e‖
      const Scalar g_dot = rate_per_error * (ex * wx + ey * wy);
      u0x_dot -= g_dot * (gains_.kp(0, 0) * ex + gains_.kp(0, 1) * ey);
      u0y_dot -= g_dot * (gains_.kp(1, 0) * ex + gains_.kp(1, 1) * ey);
    }
    // u̇ = p + ρ q: v̇ = (u̇0ᵀ R e1 + ρ u0ᵀ R e2)/(1 + k̂ + s ĉ_x) and d/dt(|v| R ĉ) = s v̇ R ĉ + ρ |v| J R ĉ
    Scalar px = u0x_dot, py = u0y_dot, qx = 0, qy = 0;
    Scalar kp_dot = 0, kq = 0;  // v̇ = sign (kp_dot + ρ kq)
    if (!clamped) {
      const Scalar k = sign * scale;
      kp_dot = k * (u0x_dot * c + u0y_dot * s);
      kq = k * (-u0x * s + u0y * c);
      px -= kp_dot * slip_x;
      py -= kp_dot * slip_y;
      qx = -kq * slip_x + magnitude * slip_y;
      qy = -kq * slip_y - magnitude * slip_x;
    }
    out.u = Vector(ux, uy);
    const Scalar along = ux * c + uy * s;
    const Scalar across = ux * s - uy * c;
    const Scalar norm2 = ux * ux + uy * uy;
    Scalar rho;  // the heading's true rate the law asks for
    if (desiredHeading(out, heading, along, across, norm2, held_heading, hold_mode != HeadingHold::kWhenDegenerate)) {
      out.desired_yaw_rate = heldRate(reference);  // 0, or the reference's own
      rho = out.desired_yaw_rate - headingFeedback(kr, out.trace, out.attitude_error);
    } else {
      const Scalar feedback = feedbackAlong(kr, out, along, across, norm2);
      // A = constant/‖u‖², B = coupling/‖u‖²: r_d = (A − B·feedback) / max(1 − B, 1/2), one division.
      const Scalar constant = ux * py - uy * px;
      const Scalar coupling = ux * qy - uy * qx;
      out.desired_yaw_rate = (constant - coupling * feedback) / std::max(norm2 - coupling, norm2 / 2);
      rho = out.desired_yaw_rate - feedback;
    }
    out.u_dot = Vector(px + rho * qx, py + rho * qy);
    out.yaw_rate = estimate.yawRateFor(out.speed, rho);
    if (!clamped && estimate.actuator_lag > 0) {
      // the wheels deliver v_a = v_c − τ v̇: command v + τ̂ v̇, never against a one-way mode
      const Scalar lead = out.speed + estimate.actuator_lag * sign * (kp_dot + rho * kq);
      out.speed = clampsSpeed(hold_mode) ? std::max(lead, Scalar(0)) : lead;
    }
    return out;
  }

  /// The paper's feedback (k_r/2) tr/(1 + tr²) e_R = k_r cos θ̃ sin θ̃/(1 + 4 cos² θ̃) peaks where
  /// cos 2θ̃ = −2/3: tr = 2 cos θ̃ = 2/√6 (|θ̃| = 65.9°), at k_r √5/10.
  static constexpr Scalar kPeakTrace = Scalar(0.81649658092772603);
  static constexpr Scalar kPeakFeedback = Scalar(0.22360679774997897);

  Gains gains_;
  Scalar minimum_speed_;
  HeadingMode mode_;
  Scalar speed_bound_;
};

using GeometricTrackerd = GeometricTracker<double>;
using GeometricTrackerf = GeometricTracker<float>;

}  // namespace unicycle
