// Unicycle kinematics with a translational disturbance (paper eq. 1):
//
//   Ẋ = v R e1 + δ,   Ṙ = R hat(r).
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/so2.hpp"

#include <cmath>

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
};

template <class Scalar>
struct Disturbance {
  DisturbanceKind kind = DisturbanceKind::kNone;
  /// δ for kConstant, (δx, δy) for kSpeedProportionalSlip, δ0 for kRotatingDrift.
  Vector2<Scalar> parameters = Vector2<Scalar>::Zero();
  /// ω of kRotatingDrift [rad/s]; 0 for the other kinds.
  Scalar rate = 0;

  static Disturbance none() noexcept { return {}; }
  static Disturbance constant(const Vector2<Scalar>& delta) {
    detail::requireFinite("delta", delta);
    return {DisturbanceKind::kConstant, delta};
  }
  static Disturbance speedProportionalSlip(Scalar delta_x, Scalar delta_y) {
    detail::requireFinite("delta_x", delta_x);
    detail::requireFinite("delta_y", delta_y);
    return {DisturbanceKind::kSpeedProportionalSlip, Vector2<Scalar>(delta_x, delta_y)};
  }
  static Disturbance rotatingDrift(const Vector2<Scalar>& delta0, Scalar rate) {
    detail::requireFinite("delta0", delta0);
    detail::requireFinite("rate", rate);
    return {DisturbanceKind::kRotatingDrift, delta0, rate};
  }
  /// Throws std::invalid_argument naming disturbance.parameters or disturbance.rate if either is
  /// not finite (the factories check this; a struct filled by hand may not be).
  void validate() const {
    detail::requireFinite("disturbance.parameters", parameters);
    detail::requireFinite("disturbance.rate", rate);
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

  /// Throws std::invalid_argument naming `name`.position or `name`.heading if not finite.
  void validate(const std::string& name) const {
    detail::requireFinite(name + ".position", position);
    detail::requireFinite(name + ".heading", heading.matrix());
  }
};

/// The plant. A value type: the disturbance model is its only parameter.
template <class Scalar_>
class Unicycle {
 public:
  using Scalar = Scalar_;
  using Vector = Vector2<Scalar>;
  using State = Pose<Scalar>;

  explicit Unicycle(const Disturbance<Scalar>& disturbance = Disturbance<Scalar>::none()) : disturbance_(disturbance) {}

  const Disturbance<Scalar>& disturbance() const noexcept { return disturbance_; }

  /// Ẋ = v R e1 + δ(v, R, t).
  Vector velocity(const State& state, Scalar speed, Time time = 0) const noexcept {
    return speed * state.heading.forward() + disturbance_(speed, state.heading, time);
  }

  /// One classical RK4 step for a command (v, r) held over h. The heading is advanced on the
  /// group; the position by RK4 (exact to O(h⁵) per step for the smooth disturbance models).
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

  /// The exact step for a command (v, r) held over h: the arc plus the integrated disturbance.
  UNICYCLE_HOT_INLINE State exactStep(const State& state, Scalar speed, Scalar yaw_rate, Scalar h,
                                      Time time = 0) const noexcept {
    const ArcIntegral<Scalar> arc = arcIntegral(state.heading, yaw_rate, h);
    State next;
    next.position = state.position + speed * arc.forward + disturbance_.integral(speed, arc, h, time);
    next.heading = state.heading.plus(yaw_rate * h);
    return next;
  }

 private:
  Disturbance<Scalar> disturbance_;
};

using Disturbanced = Disturbance<double>;
using Disturbancef = Disturbance<float>;
using Posed = Pose<double>;
using Posef = Pose<float>;
using Unicycled = Unicycle<double>;
using Unicyclef = Unicycle<float>;

}  // namespace unicycle
