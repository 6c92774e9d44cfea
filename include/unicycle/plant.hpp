// Unicycle kinematics with a translational disturbance (paper eq. 1):
//
//   Ẋ = v R e1 + δ,   Ṙ = R hat(r),
//
// driven through a differential drive that may differ from the controller's model (wheel radii,
// track width, a first-order wheel-speed lag, a yaw-rate bias): the (v, r) in these equations
// are then what the wheels deliver, not what was commanded (ActuatorErrors).
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/so2.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace unicycle {

/// ∫₀ʰ R exp(r s) e1 ds and ∫₀ʰ R exp(r s) e2 ds: the exact displacement directions over a
/// period with constant yaw rate r, from the heading R at its start.
template <class Scalar>
struct ArcIntegral {
  Vector2<Scalar> forward;
  Vector2<Scalar> left;
};

template <class Scalar>
UNICYCLE_HOT_INLINE ArcIntegral<Scalar> arcIntegral(const SO2<Scalar>& heading, Scalar yaw_rate,
                                                    Scalar duration) noexcept {
  const Scalar phi = yaw_rate * duration;
  Scalar along, across;  // ∫ cos(r s) ds, ∫ sin(r s) ds over [0, h]
  if (std::abs(phi) < Scalar(0.01)) {
    // The turns of one control period at 100 Hz and faster: to φ⁴ and φ⁵, the first term left
    // out below φ⁶/5040 < 2e-16 relative.
    const Scalar p2 = phi * phi;
    along = duration * (Scalar(1) + p2 * (Scalar(-1.0 / 6) + p2 * Scalar(1.0 / 120)));
    across = duration * phi * (Scalar(0.5) + p2 * (Scalar(-1.0 / 24) + p2 * Scalar(1.0 / 720)));
  } else if (std::abs(phi) < Scalar(0.1)) {
    // sin(φ)/φ and (1 − cos φ)/φ by their series to φ⁸ and φ⁹: for |φ| < 0.1 the first term
    // left out is below φ¹⁰/11! < 3e-18 relative, under double rounding, and no sin or cos is
    // needed for the turns a controller makes within one period.
    // Horner in φ² with the reciprocal factorials: multiplications only.
    const Scalar p2 = phi * phi;
    along = duration *
            (Scalar(1) + p2 * (Scalar(-1.0 / 6) +
                               p2 * (Scalar(1.0 / 120) + p2 * (Scalar(-1.0 / 5040) + p2 * Scalar(1.0 / 362880)))));
    across = duration * phi *
             (Scalar(0.5) + p2 * (Scalar(-1.0 / 24) +
                                  p2 * (Scalar(1.0 / 720) + p2 * (Scalar(-1.0 / 40320) + p2 * Scalar(1.0 / 3628800)))));
  } else {
    along = std::sin(phi) / yaw_rate;
    across = (Scalar(1) - std::cos(phi)) / yaw_rate;
  }
  ArcIntegral<Scalar> out;
  out.forward = heading * Vector2<Scalar>(along, across);
  out.left = heading * Vector2<Scalar>(-across, along);
  return out;
}

/// The disturbance models of the library.
enum class DisturbanceKind : int {
  kNone = 0,
  /// δ constant in the inertial frame (a current, a wind, a slope).
  kConstant = 1,
  /// δ = |v| diag(δx, δy) R e2: sideways slip proportional to speed (the paper's Section 4).
  kSpeedProportionalSlip = 2,
  /// δ(t) = exp(ω t) δ0: a drift of constant magnitude whose direction turns at ω (a current
  /// or a wind that veers). Not constant, so the estimator (exact for δ̈ = 0) lags it: with
  /// isotropic gains the estimate error settles at ω² |δ0| / √((γ2 − ω²)² + ω² γ1²).
  kRotatingDrift = 3,
  /// δ = |v| R c: a slip constant in the body frame that scales with speed (c = (0, 0.1) is the
  /// paper's slip; c_x ≠ 0 a forward slip, as a wheel that spins or a radius error gives).
  kBodySlip = 4,
};

/// What the drive does that its model does not know. The controller turns (v, r) into wheel
/// surface speeds with the nominal track b: w_left = v − r b/2, w_right = v + r b/2. Each wheel's
/// servo delivers its speed through a first-order lag τ (ẇ = (w_cmd − w)/τ; none at τ = 0), and
/// the true wheels turn it into
///
///   v = (s_r w_right + s_l w_left) / 2,   r = (s_r w_right − s_l w_left) / (s_b b) + ω_b,
///
/// with s_l, s_r the true/nominal wheel radii, s_b the true/nominal track and ω_b a yaw-rate bias
/// (a gyro-less robot's drift, a servo that delivers less yaw rate). A radius error on one wheel
/// gives both a forward slip proportional to v and a yaw bias proportional to v.
template <class Scalar>
struct ActuatorErrors {
  Scalar track_width = Scalar(0.3);  ///< b, the nominal track the controller's (v, r) assume [m]
  Scalar left_radius_scale = 1;      ///< s_l: true / nominal left wheel radius
  Scalar right_radius_scale = 1;     ///< s_r
  Scalar track_scale = 1;            ///< s_b: true / nominal track
  Scalar wheel_lag = 0;              ///< τ [s], 0 to 10; 0: the wheels follow at once
  Scalar yaw_bias = 0;               ///< ω_b [rad/s]

  /// No error: the drive delivers the command exactly.
  UNICYCLE_HOT_INLINE bool nominal() const noexcept {
    return left_radius_scale == 1 && right_radius_scale == 1 && track_scale == 1 && wheel_lag == 0 && yaw_bias == 0;
  }

  /// The first problem, or none: scales in [0.5, 2], b in (0, 100] m, τ in [0, 10] s,
  /// |ω_b| ≤ 100 rad/s.
  [[nodiscard]] Problem validate() const noexcept {
    return detail::Check()
        .positive("actuators.track_width", track_width)
        .atMost("actuators.track_width", track_width, 100)
        .inRange("actuators.left_radius_scale", left_radius_scale, 0.5, 2)
        .inRange("actuators.right_radius_scale", right_radius_scale, 0.5, 2)
        .inRange("actuators.track_scale", track_scale, 0.5, 2)
        .inRange("actuators.wheel_lag", wheel_lag, 0, 10, "s")
        .finite("actuators.yaw_bias", yaw_bias)
        .atMost("actuators.yaw_bias", std::abs(yaw_bias), 100)
        .problem();
  }

  /// The wheel surface speeds (left, right) the nominal model commands for (v, r).
  UNICYCLE_HOT_INLINE Vector2<Scalar> wheelCommand(Scalar speed, Scalar yaw_rate) const noexcept {
    const Scalar half = yaw_rate * track_width / 2;
    return {speed - half, speed + half};
  }

  /// (v, r) that wheel surface speeds (left, right) give on the true drive.
  UNICYCLE_HOT_INLINE Vector2<Scalar> bodyRates(const Vector2<Scalar>& wheels) const noexcept {
    const Scalar left = left_radius_scale * wheels.x(), right = right_radius_scale * wheels.y();
    return {(right + left) / 2, (right - left) / (track_scale * track_width) + yaw_bias};
  }

  /// (v, r) the drive delivers for a command held long enough for the lag to settle.
  UNICYCLE_HOT_INLINE Vector2<Scalar> delivered(Scalar speed, Scalar yaw_rate) const noexcept {
    if (nominal()) return {speed, yaw_rate};
    return bodyRates(wheelCommand(speed, yaw_rate));
  }
};

template <class Scalar>
struct Disturbance {
  DisturbanceKind kind = DisturbanceKind::kNone;
  /// δ for kConstant, (δx, δy) for kSpeedProportionalSlip, δ0 for kRotatingDrift.
  Vector2<Scalar> parameters = Vector2<Scalar>::Zero();
  /// ω of kRotatingDrift [rad/s]; 0 for the other kinds.
  Scalar rate = 0;
  /// The drive's errors, with any kind (nominal by default).
  ActuatorErrors<Scalar> actuators;

  static Disturbance none() noexcept { return {}; }
  static Disturbance make(DisturbanceKind kind, const Vector2<Scalar>& parameters, Scalar rate = 0) noexcept {
    Disturbance d;
    d.kind = kind;
    d.parameters = parameters;
    d.rate = rate;
    return d;
  }
  static Disturbance constant(const Vector2<Scalar>& delta) {
    detail::requireFinite("delta", delta);
    return make(DisturbanceKind::kConstant, delta);
  }
  static Disturbance speedProportionalSlip(Scalar delta_x, Scalar delta_y) {
    detail::requireFinite("delta_x", delta_x);
    detail::requireFinite("delta_y", delta_y);
    return make(DisturbanceKind::kSpeedProportionalSlip, Vector2<Scalar>(delta_x, delta_y));
  }
  static Disturbance rotatingDrift(const Vector2<Scalar>& delta0, Scalar rate) {
    detail::requireFinite("delta0", delta0);
    detail::requireFinite("rate", rate);
    return make(DisturbanceKind::kRotatingDrift, delta0, rate);
  }
  static Disturbance bodySlip(const Vector2<Scalar>& c) {
    detail::requireFinite("c", c);
    return make(DisturbanceKind::kBodySlip, c);
  }
  /// No translational disturbance; the drive's errors alone.
  static Disturbance actuatorsOnly(const ActuatorErrors<Scalar>& errors) { return Disturbance().withActuators(errors); }
  /// The first problem, or none: disturbance.parameters and disturbance.rate finite (the
  /// factories check this; a struct filled by hand may not be) and the drive's errors valid.
  [[nodiscard]] Problem validate() const noexcept {
    return detail::Check()
        .finite("disturbance.parameters", parameters)
        .finite("disturbance.rate", rate)
        .add(actuators.validate())
        .problem();
  }

  /// This disturbance with the drive's errors `errors`.
  Disturbance withActuators(const ActuatorErrors<Scalar>& errors) const {
    detail::require(errors.validate());
    Disturbance d = *this;
    d.actuators = errors;
    return d;
  }

  /// δx = δy = 0.1, the paper's simulations.
  static Disturbance paper() { return speedProportionalSlip(Scalar(0.1), Scalar(0.1)); }

  /// δ at forward speed v, heading R and time t.
  Vector2<Scalar> operator()(Scalar speed, const SO2<Scalar>& heading, Time time = 0) const noexcept {
    switch (kind) {
      case DisturbanceKind::kConstant:
        return parameters;
      case DisturbanceKind::kSpeedProportionalSlip:
        return std::abs(speed) * parameters.cwiseProduct(heading.left());
      case DisturbanceKind::kRotatingDrift:
        return SO2<Scalar>(detail::angleAt(rate, time)) * parameters;
      case DisturbanceKind::kBodySlip:
        return std::abs(speed) * (heading * parameters);
      case DisturbanceKind::kNone:
        break;
    }
    return Vector2<Scalar>::Zero();
  }

  /// ∫ δ dt over a period [t, t + duration] with constant (v, r), from heading R at its start.
  Vector2<Scalar> integral(Scalar speed, const ArcIntegral<Scalar>& arc, Scalar duration,
                           Time time = 0) const noexcept {
    switch (kind) {
      case DisturbanceKind::kConstant:
        return parameters * duration;
      case DisturbanceKind::kSpeedProportionalSlip:
        return std::abs(speed) * parameters.cwiseProduct(arc.left);
      case DisturbanceKind::kRotatingDrift: {
        // ∫ exp(ω s) δ0 ds: the arc integral of the drift's own rotation.
        const ArcIntegral<Scalar> turn = arcIntegral(SO2<Scalar>(detail::angleAt(rate, time)), rate, duration);
        return parameters.x() * turn.forward + parameters.y() * turn.left;
      }
      case DisturbanceKind::kBodySlip:
        return std::abs(speed) * (parameters.x() * arc.forward + parameters.y() * arc.left);
      case DisturbanceKind::kNone:
        break;
    }
    return Vector2<Scalar>::Zero();
  }
};

template <class Scalar>
struct Pose {
  Vector2<Scalar> position = Vector2<Scalar>::Zero();
  SO2<Scalar> heading;

  /// `name`.position or `name`.heading if either is not finite, or none.
  [[nodiscard]] Problem validate(std::string_view name) const noexcept {
    const bool position_ok = detail::allFinite(position), heading_ok = detail::allFinite(heading.matrix());
    return position_ok && heading_ok
               ? Problem()
               : Problem(name, Requirement::kFiniteEntries).appendField(position_ok ? ".heading" : ".position");
  }
};

/// The plant. A value type: the disturbance model (with the drive's errors) is its only
/// parameter. Its state is the pose, and with a wheel lag the wheels' surface speeds (left,
/// right), which the stepping functions take and advance alongside.
template <class Scalar_>
class Unicycle {
 public:
  using Scalar = Scalar_;
  using Vector = Vector2<Scalar>;
  using State = Pose<Scalar>;
  /// The wheels' surface speeds (left, right) [m/s] as the lagged servos deliver them.
  using Wheels = Vector2<Scalar>;

  explicit Unicycle(const Disturbance<Scalar>& disturbance = Disturbance<Scalar>::none())
      : disturbance_((detail::require(disturbance.validate()), disturbance)) {}

  const Disturbance<Scalar>& disturbance() const noexcept { return disturbance_; }
  UNICYCLE_HOT_INLINE const ActuatorErrors<Scalar>& actuators() const noexcept { return disturbance_.actuators; }

  /// The body rates (v, r) the drive delivers now for the command (v, r): with a lag, from the
  /// wheels' present speeds; without, from the command itself (bit for bit the command when the
  /// drive is nominal).
  UNICYCLE_HOT_INLINE Vector delivered(const Wheels& wheels, Scalar speed, Scalar yaw_rate) const noexcept {
    const ActuatorErrors<Scalar>& a = actuators();
    return a.wheel_lag > 0 ? a.bodyRates(wheels) : a.delivered(speed, yaw_rate);
  }
  /// ẇ = (w_cmd − w)/τ of the lagged wheels (zero without a lag).
  Wheels wheelRate(const Wheels& wheels, Scalar speed, Scalar yaw_rate) const noexcept {
    const ActuatorErrors<Scalar>& a = actuators();
    if (!(a.wheel_lag > 0)) return Wheels::Zero();
    return (a.wheelCommand(speed, yaw_rate) - wheels) / a.wheel_lag;
  }

  /// Ẋ = v R e1 + δ(v, R, t) for the delivered forward speed v.
  Vector velocity(const State& state, Scalar speed, Time time = 0) const noexcept {
    return speed * state.heading.forward() + disturbance_(speed, state.heading, time);
  }

  /// One classical RK4 step for a command (v, r) held over h, with a nominal drive (the drive's
  /// errors are not applied: a reference integrator of eq. 1 alone). The heading is advanced on
  /// the group; the position by RK4 (exact to O(h⁵) per step for the smooth disturbance models).
  /// `time` is t at the start of the step (it matters for kRotatingDrift only).
  State rk4Step(const State& state, Scalar speed, Scalar yaw_rate, Scalar h, Time time = 0) const noexcept {
    const SO2<Scalar> mid = state.heading.plus(yaw_rate * h / 2);
    const SO2<Scalar> end = state.heading.plus(yaw_rate * h);
    const Vector k1 = velocity(state, speed, time);
    const Vector k2 = velocity({state.position, mid}, speed, time + h / 2);  // X does not enter Ẋ
    const Vector k4 = velocity({state.position, end}, speed, time + h);
    State next;
    next.position = state.position + h / 6 * (k1 + 4 * k2 + k4);
    next.heading = end;
    return next;
  }

  /// The exact step for a command (v, r) held over h, the wheels starting at the command's
  /// speeds (steady; the drive's static errors apply, a lag has nothing to do).
  UNICYCLE_HOT_INLINE State exactStep(const State& state, Scalar speed, Scalar yaw_rate, Scalar h,
                                      Time time = 0) const noexcept {
    if (actuators().nominal()) return arcStep(state, speed, yaw_rate, h, time);
    Wheels wheels = actuators().wheelCommand(speed, yaw_rate);
    return exactStep(state, wheels, speed, yaw_rate, h, time);
  }

  /// The exact step for a command (v, r) held over h from the wheels' speeds `wheels`, which it
  /// advances to the end of the step. Without a lag the delivered (v, r) is constant over the
  /// step: the arc plus the integrated disturbance, in closed form. With a lag τ each wheel
  /// speed is w(s) = w_cmd + (w(0) − w_cmd) e^(−s/τ), so v(s), r(s) and the heading θ(s) are
  /// closed-form too, and the position ∫ v(s) R(s) e1 + δ ds is integrated by 5-point
  /// Gauss–Legendre on pieces no longer than τ/2, split where v(s) changes sign (an analytic
  /// integrand on each: exact to rounding).
  UNICYCLE_HOT_INLINE State exactStep(const State& state, Wheels& wheels, Scalar speed, Scalar yaw_rate, Scalar h,
                                      Time time = 0) const noexcept {
    const ActuatorErrors<Scalar>& a = actuators();
    if (!(a.wheel_lag > 0)) {
      const Vector rates = a.delivered(speed, yaw_rate);
      wheels = a.wheelCommand(speed, yaw_rate);
      return arcStep(state, rates.x(), rates.y(), h, time);
    }
    return laggedStep(state, wheels, speed, yaw_rate, h, time);
  }

 private:
  UNICYCLE_HOT_INLINE State arcStep(const State& state, Scalar speed, Scalar yaw_rate, Scalar h,
                                    Time time) const noexcept {
    const ArcIntegral<Scalar> arc = arcIntegral(state.heading, yaw_rate, h);
    State next;
    next.position = state.position + speed * arc.forward + disturbance_.integral(speed, arc, h, time);
    next.heading = state.heading.plus(yaw_rate * h);
    return next;
  }

  State laggedStep(const State& state, Wheels& wheels, Scalar speed, Scalar yaw_rate, Scalar h,
                   Time time) const noexcept {
    const ActuatorErrors<Scalar>& a = actuators();
    const Scalar tau = a.wheel_lag;
    const Wheels target = a.wheelCommand(speed, yaw_rate);
    const Wheels gap = wheels - target;
    // v(s) = v∞ + Δv e^(−s/τ), r(s) = r∞ + Δr e^(−s/τ): the body rates are affine in the wheels.
    const Vector settled = a.bodyRates(target);
    const Vector change = a.bodyRates(gap) - Vector(0, a.yaw_bias);
    auto decay = [&](Scalar s) { return std::exp(-s / tau); };
    // θ(s) − θ(0) = r∞ s + Δr τ (1 − e^(−s/τ))
    auto turned = [&](Scalar s) { return settled.y() * s + change.y() * tau * -std::expm1(-s / tau); };
    static constexpr double kNodes[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                                         0.9061798459386640};
    static constexpr double kWeights[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                           0.4786286704993665, 0.2369268850561891};
    // On [from, to]: Gauss–Legendre on pieces no longer than τ/2.
    auto integrate = [&](Scalar from, Scalar to) {
      const int pieces = static_cast<int>(std::min<Scalar>(64, std::max<Scalar>(1, std::ceil(2 * (to - from) / tau))));
      const Scalar width = (to - from) / Scalar(pieces);
      Vector sum = Vector::Zero();
      for (int p = 0; p < pieces; ++p) {
        const Scalar mid = from + (Scalar(p) + Scalar(0.5)) * width;
        for (int i = 0; i < 5; ++i) {
          const Scalar s = mid + Scalar(kNodes[i]) * width / 2;
          const Scalar v = settled.x() + change.x() * decay(s);
          const State at{state.position, state.heading.plus(turned(s))};
          sum += Scalar(kWeights[i]) * velocity(at, v, time + Time(s));
        }
      }
      return Vector(sum * (width / 2));
    };
    // v(s) is monotonic; where it changes sign, |v| (of a slip) has a kink: the quadrature is
    // split there, at v∞ + Δv e^(−s/τ) = 0.
    Vector moved;
    const Scalar v_end = settled.x() + change.x() * decay(h), v_start = settled.x() + change.x();
    if (v_start * v_end < 0) {
      const Scalar crossing = -tau * std::log(-settled.x() / change.x());
      moved = integrate(0, crossing) + integrate(crossing, h);
    } else {
      moved = integrate(0, h);
    }
    State next;
    next.position = state.position + moved;
    next.heading = state.heading.plus(turned(h));
    wheels = target + gap * decay(h);
    return next;
  }

  Disturbance<Scalar> disturbance_;
};

using ActuatorErrorsd = ActuatorErrors<double>;
using ActuatorErrorsf = ActuatorErrors<float>;
using Disturbanced = Disturbance<double>;
using Disturbancef = Disturbance<float>;
using Posed = Pose<double>;
using Posef = Pose<float>;
using Unicycled = Unicycle<double>;
using Unicyclef = Unicycle<float>;

}  // namespace unicycle
