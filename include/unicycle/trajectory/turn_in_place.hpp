// A turn in place timed under a yaw-rate and a yaw-acceleration limit (TurnInPlace).
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/reference.hpp"
#include "unicycle/so2.hpp"

#include <algorithm>
#include <cmath>

namespace unicycle {

/// A turn in place at `position` from `heading` through the signed angle `angle`, timed as fast
/// as |r| ≤ rate and |ṙ| ≤ acceleration allow: r ramps up at the acceleration, cruises at the
/// rate (when the angle is long enough to reach it) and ramps down; r is continuous, ṙ jumps.
template <class Scalar_>
class TurnInPlace {
 public:
  using Scalar = Scalar_;
  using Vector = Vector2<Scalar>;

  TurnInPlace(const Vector& position, const SO2<Scalar>& heading, Scalar angle, Scalar rate, Scalar acceleration)
      : position_(position), heading_(heading), angle_(angle) {
    detail::requireFinite("position", position);
    detail::requireFinite("angle", angle);
    detail::requirePositive("rate", rate);
    detail::requirePositive("acceleration", acceleration);
    if (!(std::isfinite(rate) && std::isfinite(acceleration)))
      detail::fail("rate", "and acceleration must be finite for a turn in place");
    const Scalar size = std::abs(angle);
    sign_ = angle < 0 ? Scalar(-1) : Scalar(1);
    acceleration_ = acceleration;
    peak_ = std::min(rate, std::sqrt(size * acceleration));  // the triangle's peak when short
    ramp_ = peak_ / acceleration;
    cruise_ = peak_ > 0 ? std::max(Scalar(0), size / peak_ - ramp_) : Scalar(0);
  }

  Time duration() const noexcept { return Time(2 * ramp_ + cruise_); }
  const Vector& position() const noexcept { return position_; }
  const SO2<Scalar>& startHeading() const noexcept { return heading_; }
  Scalar angle() const noexcept { return angle_; }
  /// The largest |r| it reaches, and how long each ramp and the cruise last.
  Scalar peakRate() const noexcept { return peak_; }
  Scalar rampTime() const noexcept { return ramp_; }
  Scalar cruiseTime() const noexcept { return cruise_; }

  /// The angle turned φ, its rate and its acceleration at τ ∈ [0, duration] (clamped outside).
  void profile(Scalar tau, Scalar& phi, Scalar& rate, Scalar& acceleration) const noexcept {
    const Scalar a = sign_ * acceleration_, w = sign_ * peak_;
    tau = std::clamp(tau, Scalar(0), Scalar(duration()));
    if (tau < ramp_) {
      phi = a * tau * tau / 2;
      rate = a * tau;
      acceleration = a;
    } else if (tau < ramp_ + cruise_) {
      phi = w * ramp_ / 2 + w * (tau - ramp_);
      rate = w;
      acceleration = 0;
    } else {
      const Scalar left = Scalar(duration()) - tau;  // time to the end
      phi = angle_ - a * left * left / 2;
      rate = a * left;
      acceleration = left > 0 ? -a : Scalar(0);
    }
  }

  ReferenceState<Scalar> evaluate(Time tau) const noexcept {
    Scalar phi, rate, acceleration;
    profile(static_cast<Scalar>(tau), phi, rate, acceleration);
    ReferenceState<Scalar> r;
    r.position = position_;
    r.has_heading = true;
    r.heading = heading_ * SO2<Scalar>(phi);
    r.yaw_rate = rate;
    return r;
  }

  /// Its PiecewisePolynomial segments from `start`: the position held, the heading a quadratic in
  /// each phase (ramp up, cruise, ramp down), each phase's base heading where it begins.
  void appendSegments(Time start, std::vector<typename PiecewisePolynomial<Scalar>::Segment>& out) const {
    using PP = PiecewisePolynomial<Scalar>;
    const Scalar bounds[4] = {0, ramp_, ramp_ + cruise_, Scalar(duration())};
    for (int k = 0; k < 3; ++k) {
      if (!(bounds[k + 1] > bounds[k])) continue;
      Scalar phi, rate, acceleration;
      profile(bounds[k], phi, rate, acceleration);
      if (k == 2) acceleration = -sign_ * acceleration_;  // at τ = ramp + cruise the ramp down starts
      if (k == 1) acceleration = 0;
      typename PP::Segment seg{static_cast<Scalar>(start + Time(bounds[k])),
                               static_cast<Scalar>(start + Time(bounds[k + 1])), PP::Coefficients::Zero()};
      seg.coefficients.col(0) = position_;
      seg.has_heading = true;
      seg.heading = heading_ * SO2<Scalar>(phi);
      seg.turn(1) = rate;
      seg.turn(2) = acceleration / 2;
      out.push_back(seg);
    }
  }

 private:
  Vector position_;
  SO2<Scalar> heading_;
  Scalar angle_, sign_ = 1, acceleration_ = 1, peak_ = 0, ramp_ = 0, cruise_ = 0;
};

using TurnInPlaced = TurnInPlace<double>;
using TurnInPlacef = TurnInPlace<float>;

}  // namespace unicycle
