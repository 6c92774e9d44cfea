// Classic unicycle trackers, as baselines for the geometric tracker: the same measurements and
// reference in (X, R, X_d, Ẋ_d, Ẍ_d), a command (v, r) out. None uses a disturbance estimate:
// each is the law as published.
//
// The reference's own unicycle motion, used by the posture-error laws:
//   v_r = ‖Ẋ_d‖,  θ_d = atan2(ẏ_d, ẋ_d),  ω_r = (ẋ_d ÿ_d − ẏ_d ẍ_d) / v_r².
// A reference driven backwards (ReferenceState::direction = kBackward) keeps its heading against
// its motion: v_r = −‖Ẋ_d‖, θ_d = atan2(−ẏ_d, −ẋ_d), the same ω_r; every law here then tracks
// it in reverse instead of turning around.
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/reference.hpp"
#include "unicycle/so2.hpp"

#include <cmath>

namespace unicycle {

template <class Scalar>
struct BaselineOutput {
  Scalar speed = 0;     ///< v
  Scalar yaw_rate = 0;  ///< r
  Status status = Status::kOk;
};

/// The reference as a moving unicycle posture: (θ_d, v_r, ω_r), with v_r < 0 and θ_d against Ẋ_d
/// for a reference driven backwards. Below ‖Ẋ_d‖ = minimum_speed the heading is undefined; θ_d
/// is then `fallback` and ω_r = 0. A reference that carries a heading gives it: θ_d its heading,
/// ω_r its yaw rate, v_r = Ẋ_dᵀ R_d e1 (a turn in place: v_r = 0, ω_r ≠ 0).
template <class Scalar>
struct ReferencePosture {
  SO2<Scalar> heading;
  Scalar speed = 0;
  Scalar yaw_rate = 0;
  bool defined = true;

  static ReferencePosture from(const ReferenceState<Scalar>& ref, const SO2<Scalar>& fallback,
                               Scalar minimum_speed) noexcept {
    ReferencePosture p;
    if (ref.has_heading) {  // the reference's own posture: v_r is Ẋ_d along its heading
      p.heading = ref.heading;
      p.speed = ref.velocity.dot(ref.heading.forward());
      p.yaw_rate = ref.yaw_rate;
      return p;
    }
    const Scalar v2 = ref.velocity.squaredNorm();
    if (!(v2 > minimum_speed * minimum_speed)) {
      p.heading = fallback;
      p.defined = false;
      return p;
    }
    p.speed = ref.direction == Direction::kBackward ? -std::sqrt(v2) : std::sqrt(v2);
    p.heading = SO2<Scalar>::fromCosSinUnchecked(ref.velocity.x() / p.speed, ref.velocity.y() / p.speed);
    p.yaw_rate = (ref.velocity.x() * ref.acceleration.y() - ref.velocity.y() * ref.acceleration.x()) / v2;
    return p;
  }
};

/// The posture error in the robot frame: e = Rᵀ (X_d − X) and exp(e_θ) = Rᵀ R_d.
template <class Scalar>
struct PostureError {
  ReferencePosture<Scalar> reference;
  Vector2<Scalar> e;
  SO2<Scalar> e_theta;

  static PostureError of(const Vector2<Scalar>& position, const SO2<Scalar>& heading, const ReferenceState<Scalar>& ref,
                         Scalar minimum_speed) noexcept {
    PostureError p;
    p.reference = ReferencePosture<Scalar>::from(ref, heading, minimum_speed);
    p.e = heading.inverse() * (ref.position - position);
    p.e_theta = heading.inverse() * p.reference.heading;
    return p;
  }
};

namespace detail {
template <class Scalar>
bool finiteInputs(const Vector2<Scalar>& x, const SO2<Scalar>& h, const ReferenceState<Scalar>& r) noexcept {
  return allFiniteScalars<Scalar>({x.x(), x.y(), h.cos(), h.sin(), r.position.x(), r.position.y(), r.velocity.x(),
                                   r.velocity.y(), r.acceleration.x(), r.acceleration.y(), r.yaw_rate, r.heading.cos(),
                                   r.heading.sin()});
}

/// The posture error of finite inputs into `p`, with kDegenerateReference in `out` where the
/// reference heading is undefined; false (and kNonFiniteInput in `out`) for a non-finite input.
/// The start of every posture-error law's compute().
template <class Scalar>
bool postureOf(const Vector2<Scalar>& position, const SO2<Scalar>& heading, const ReferenceState<Scalar>& reference,
               Scalar minimum_speed, PostureError<Scalar>& p, BaselineOutput<Scalar>& out) noexcept {
  if (!finiteInputs(position, heading, reference)) {
    out.status = Status::kNonFiniteInput;
    return false;
  }
  p = PostureError<Scalar>::of(position, heading, reference, minimum_speed);
  if (!p.reference.defined) out.status = Status::kDegenerateReference;
  return true;
}

/// The command if it is within the library's range, otherwise a zero command with kOutOfRange
/// (finite inputs whose consequences overflow): a baseline never returns a non-finite command.
template <class Scalar>
BaselineOutput<Scalar> checkedCommand(const BaselineOutput<Scalar>& out) noexcept {
  if (allInRange<Scalar>({out.speed, out.yaw_rate})) return out;
  BaselineOutput<Scalar> rejected;
  rejected.status = Status::kOutOfRange;
  return rejected;
}
}  // namespace detail

/// Kanayama, Kimura, Miyazaki, Noguchi, "A stable tracking control method for an autonomous
/// mobile robot", ICRA 1990. Posture error in the robot frame, e = Rᵀ (X_d − X), e_θ = θ_d − θ:
///
///   v = v_r cos e_θ + K_x e_x,   r = ω_r + v_r K_y e_y + |v_r| K_θ sin e_θ.
///
/// For K_x, K_y, K_θ > 0, V = (e_x² + e_y²)/2 + (1 − cos e_θ)/K_y has
/// V̇ = −K_x e_x² − |v_r| K_θ sin² e_θ / K_y ≤ 0 along the closed loop (the paper's Lyapunov
/// function), and the reference posture is asymptotically stable while v_r ≠ 0. For v_r > 0 this
/// is the paper's law; |v_r| keeps the heading term stabilising on a reference driven backwards.
template <class Scalar_>
class KanayamaTracker {
 public:
  using Scalar = Scalar_;
  struct Gains {
    Scalar kx = Scalar(1), ky = Scalar(4), ktheta = Scalar(2);

    /// The first gain that is not in (0, kLargestGain], or none.
    [[nodiscard]] Problem validate() const noexcept {
      return detail::Check().gain("kx", kx).gain("ky", ky).gain("ktheta", ktheta).problem();
    }
  };

  explicit KanayamaTracker(const Gains& gains = {}, Scalar minimum_speed = Scalar(1e-6))
      : gains_(gains), minimum_speed_(minimum_speed) {
    detail::require(detail::Check()
                        .add(gains.validate())
                        .positive("minimum_speed", minimum_speed)
                        .atMost("minimum_speed", minimum_speed, kLargestMagnitude)
                        .problem());
  }
  const Gains& gains() const noexcept { return gains_; }

  /// V = (e_x² + e_y²)/2 + (1 − cos e_θ)/K_y, the paper's Lyapunov function.
  Scalar lyapunov(const Vector2<Scalar>& position, const SO2<Scalar>& heading,
                  const ReferenceState<Scalar>& reference) const noexcept {
    const auto p = PostureError<Scalar>::of(position, heading, reference, minimum_speed_);
    return p.e.squaredNorm() / 2 + (1 - p.e_theta.cos()) / gains_.ky;
  }

  BaselineOutput<Scalar> compute(const Vector2<Scalar>& position, const SO2<Scalar>& heading,
                                 const ReferenceState<Scalar>& reference) const noexcept {
    BaselineOutput<Scalar> out;
    PostureError<Scalar> p;
    if (!detail::postureOf(position, heading, reference, minimum_speed_, p, out)) return out;
    const ReferencePosture<Scalar>& r = p.reference;
    out.speed = r.speed * p.e_theta.cos() + gains_.kx * p.e.x();
    out.yaw_rate = r.yaw_rate + r.speed * gains_.ky * p.e.y() + std::abs(r.speed) * gains_.ktheta * p.e_theta.sin();
    return detail::checkedCommand(out);
  }

 private:
  Gains gains_;
  Scalar minimum_speed_;
};

/// The Samson-type law known as Ramsete (Samson 1992; in the form of Siciliano, Sciavicco,
/// Villani, Oriolo, "Robotics: Modelling, Planning and Control", 2009, §11.6.3):
///
///   v = v_r cos e_θ + k e_x,   r = ω_r + k e_θ + b v_r sinc(e_θ) e_y,   k = 2ζ √(ω_r² + b v_r²),
///
/// with b > 0, 0 < ζ < 1. With V = (b/2)(e_x² + e_y²) + e_θ²/2, V̇ = −k b e_x² − k e_θ² ≤ 0.
template <class Scalar_>
class SamsonTracker {
 public:
  using Scalar = Scalar_;
  struct Gains {
    Scalar b = Scalar(2), zeta = Scalar(0.7);

    /// The first problem, or none: b a gain, ζ in (0, 1).
    [[nodiscard]] Problem validate() const noexcept {
      return detail::Check()
          .gain("b", b)
          .gain("zeta", zeta)
          .that(zeta < Scalar(1), "zeta", "must be < 1", zeta)
          .problem();
    }
  };

  explicit SamsonTracker(const Gains& gains = {}, Scalar minimum_speed = Scalar(1e-6))
      : gains_(gains), minimum_speed_(minimum_speed) {
    detail::require(detail::Check()
                        .add(gains.validate())
                        .positive("minimum_speed", minimum_speed)
                        .atMost("minimum_speed", minimum_speed, kLargestMagnitude)
                        .problem());
  }
  const Gains& gains() const noexcept { return gains_; }

  /// V = (b/2)(e_x² + e_y²) + e_θ²/2.
  Scalar lyapunov(const Vector2<Scalar>& position, const SO2<Scalar>& heading,
                  const ReferenceState<Scalar>& reference) const noexcept {
    const auto p = PostureError<Scalar>::of(position, heading, reference, minimum_speed_);
    const Scalar et = p.e_theta.log();
    return gains_.b / 2 * p.e.squaredNorm() + et * et / 2;
  }

  BaselineOutput<Scalar> compute(const Vector2<Scalar>& position, const SO2<Scalar>& heading,
                                 const ReferenceState<Scalar>& reference) const noexcept {
    BaselineOutput<Scalar> out;
    PostureError<Scalar> p;
    if (!detail::postureOf(position, heading, reference, minimum_speed_, p, out)) return out;
    const ReferencePosture<Scalar>& r = p.reference;
    const Scalar et = p.e_theta.log();  // e_θ in (−π, π]
    const Scalar k = 2 * gains_.zeta * std::sqrt(r.yaw_rate * r.yaw_rate + gains_.b * r.speed * r.speed);
    const Scalar sinc = std::abs(et) < Scalar(1e-4) ? Scalar(1) - et * et / 6 : std::sin(et) / et;
    out.speed = r.speed * p.e_theta.cos() + k * p.e.x();
    out.yaw_rate = r.yaw_rate + k * et + gains_.b * r.speed * sinc * p.e.y();
    return detail::checkedCommand(out);
  }

 private:
  Gains gains_;
  Scalar minimum_speed_;
};

/// Input-output linearisation of an offset point (e.g. De Luca, Oriolo, Vendittelli, "Control
/// of wheeled mobile robots: an experimental overview", 2001, §4.1): the point P = X + b R e1
/// moves as Ṗ = R [v, b r]ᵀ, so
///
///   [v, b r]ᵀ = Rᵀ (Ẋ_d + K (X_d − P))
///
/// makes P track X_d exactly: Ṗ − Ẋ_d = −K (P − X_d), an exponential decay at rate K for any
/// initial heading. The wheel-axle centre itself stays within b of the reference. On a reference
/// driven backwards the point is behind the axle (b → −b), so that it leads the motion.
template <class Scalar_>
class OffsetPointTracker {
 public:
  using Scalar = Scalar_;
  struct Gains {
    Scalar offset = Scalar(0.2);  ///< b [m]
    Scalar k = Scalar(1);         ///< K [1/s]

    /// The first gain that is not in (0, kLargestGain], or none.
    [[nodiscard]] Problem validate() const noexcept {
      return detail::Check().gain("offset", offset).gain("k", k).problem();
    }
  };

  explicit OffsetPointTracker(const Gains& gains = {}) : gains_(gains) { detail::require(gains.validate()); }
  const Gains& gains() const noexcept { return gains_; }

  Vector2<Scalar> point(const Vector2<Scalar>& position, const SO2<Scalar>& heading,
                        Direction direction = Direction::kAny) const noexcept {
    return position + offset(direction) * heading.forward();
  }

  BaselineOutput<Scalar> compute(const Vector2<Scalar>& position, const SO2<Scalar>& heading,
                                 const ReferenceState<Scalar>& reference) const noexcept {
    BaselineOutput<Scalar> out;
    if (!detail::finiteInputs(position, heading, reference)) {
      out.status = Status::kNonFiniteInput;
      return out;
    }
    const Vector2<Scalar> w =
        heading.inverse() *
        (reference.velocity + gains_.k * (reference.position - point(position, heading, reference.direction)));
    out.speed = w.x();
    out.yaw_rate = w.y() / offset(reference.direction);
    return detail::checkedCommand(out);
  }

 private:
  Scalar offset(Direction direction) const noexcept {
    return direction == Direction::kBackward ? -gains_.offset : gains_.offset;
  }

  Gains gains_;
};

/// Dynamic feedback linearisation (Oriolo, De Luca, Vendittelli, "WMR control via dynamic
/// feedback linearization: design, implementation, and experimental validation", IEEE TCST
/// 2002). A compensator state ξ = v is added; with
///
///   u = Ẍ_d + K_p (X_d − X) + K_d (Ẋ_d − ξ R e1),
///   ξ̇ = uᵀ R e1,   v = ξ,   r = (u_y cos θ − u_x sin θ) / ξ,
///
/// the position error obeys ë + K_d ė + K_p e = 0 exactly, as long as ξ ≠ 0 (the law is
/// singular at ξ = 0, where the robot stands still; it must start moving, ξ(0) ≠ 0).
template <class Scalar_>
class DynamicFeedbackLinearization {
 public:
  using Scalar = Scalar_;
  struct Gains {
    Scalar kp = Scalar(1), kd = Scalar(2);

    /// The first gain that is not in (0, kLargestGain], or none.
    [[nodiscard]] Problem validate() const noexcept { return detail::Check().gain("kp", kp).gain("kd", kd).problem(); }
  };
  struct Output {
    Scalar speed = 0, yaw_rate = 0;
    Scalar xi_rate = 0;  ///< ξ̇, for integrating the compensator
    Status status = Status::kOk;
  };

  explicit DynamicFeedbackLinearization(const Gains& gains = {}, Scalar minimum_xi = Scalar(1e-3))
      : gains_(gains), minimum_xi_(minimum_xi) {
    detail::require(detail::Check()
                        .add(gains.validate())
                        .positive("minimum_xi", minimum_xi)
                        .atMost("minimum_xi", minimum_xi, kLargestMagnitude)
                        .problem());
  }
  const Gains& gains() const noexcept { return gains_; }

  /// The law for compensator state ξ. |ξ| below minimum_xi is replaced by ±minimum_xi in the
  /// division (status kDegenerateReference) so that r stays finite.
  Output compute(const Vector2<Scalar>& position, const SO2<Scalar>& heading, const ReferenceState<Scalar>& reference,
                 Scalar xi) const noexcept {
    Output out;
    if (!detail::finiteInputs(position, heading, reference) || !std::isfinite(xi)) {
      out.status = Status::kNonFiniteInput;
      return out;
    }
    const Vector2<Scalar> u = reference.acceleration + gains_.kp * (reference.position - position) +
                              gains_.kd * (reference.velocity - xi * heading.forward());
    Scalar divisor = xi;
    if (std::abs(xi) < minimum_xi_) {
      divisor = xi < 0 ? -minimum_xi_ : minimum_xi_;
      out.status = Status::kDegenerateReference;
    }
    out.speed = xi;
    out.xi_rate = u.dot(heading.forward());
    out.yaw_rate = (u.y() * heading.cos() - u.x() * heading.sin()) / divisor;
    if (!detail::allInRange<Scalar>({out.speed, out.yaw_rate, out.xi_rate})) {
      Output rejected;
      rejected.status = Status::kOutOfRange;
      return rejected;
    }
    return out;
  }

 private:
  Gains gains_;
  Scalar minimum_xi_;
};

using KanayamaTrackerd = KanayamaTracker<double>;
using SamsonTrackerd = SamsonTracker<double>;
using OffsetPointTrackerd = OffsetPointTracker<double>;
using DynamicFeedbackLinearizationd = DynamicFeedbackLinearization<double>;

}  // namespace unicycle
