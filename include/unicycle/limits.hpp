// Actuator limits: speed, yaw rate, differential-drive wheel speeds, and the rate of change of
// both inputs between samples.
//
// Magnitude limits are met by scaling (v, r) by one factor s ∈ [0, 1], which keeps the commanded
// curvature r/v: the robot slows down along the path it was asked to follow instead of leaving
// it. Rate limits keep the curvature too whenever one factor can satisfy both; when none can
// (the requested curvature differs too much from the previous one), each input is rate-limited
// on its own, as a real drive would do.
#pragma once

#include "unicycle/common.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace unicycle {

template <class Scalar>
struct Command {
  Scalar speed = 0;     ///< v [m/s]
  Scalar yaw_rate = 0;  ///< r [rad/s]
};

/// Every limit is > 0; +∞ means "no limit". Wheel limits apply when max_wheel_speed is finite,
/// and then need track_width and wheel_radius.
template <class Scalar>
struct CommandLimits {
  static constexpr Scalar kNone = std::numeric_limits<Scalar>::infinity();

  Scalar max_speed = kNone;             ///< |v| ≤ v_max [m/s]
  Scalar max_yaw_rate = kNone;          ///< |r| ≤ r_max [rad/s]
  Scalar max_wheel_speed = kNone;       ///< |ω_left|, |ω_right| ≤ ω_max [rad/s]
  Scalar track_width = 0;               ///< b, distance between the wheels [m]
  Scalar wheel_radius = 0;              ///< ρ [m]
  Scalar max_acceleration = kNone;      ///< |Δv| ≤ a_max h between samples [m/s²]
  Scalar max_yaw_acceleration = kNone;  ///< |Δr| ≤ α_max h between samples [rad/s²]

  bool hasWheelLimits() const noexcept { return std::isfinite(max_wheel_speed); }
  bool hasRateLimits() const noexcept { return std::isfinite(max_acceleration) || std::isfinite(max_yaw_acceleration); }

  /// The first problem, or none: each limit > 0 and at most kLargestMagnitude, or +∞ for none;
  /// with a wheel limit, the track and the wheel radius lengths.
  [[nodiscard]] Problem validate() const noexcept {
    detail::Check check;
    const std::pair<const char*, Scalar> bounds[] = {{"max_speed", max_speed},
                                                     {"max_yaw_rate", max_yaw_rate},
                                                     {"max_wheel_speed", max_wheel_speed},
                                                     {"max_acceleration", max_acceleration},
                                                     {"max_yaw_acceleration", max_yaw_acceleration}};
    for (const auto& [name, value] : bounds) {
      check.that(value > Scalar(0), name, "must be > 0 (or infinite for no limit)", value);
      check.that(!std::isfinite(value) || value <= Scalar(kLargestMagnitude), name,
                 "must be ≤ 1000000000 (or infinite for no limit)", value);
    }
    if (hasWheelLimits()) {
      // ρ ω_max is the wheel's ground speed; below 1/kLargestMagnitude of a metre the wheel
      // speeds (v ± r b/2)/ρ could overflow.
      check.positive("track_width", track_width)
          .positive("wheel_radius", wheel_radius)
          .atMost("track_width", track_width, kLargestMagnitude)
          .atLeast("wheel_radius", wheel_radius, 1 / kLargestMagnitude, "m");
    } else {
      // Unused without a wheel limit, but a value given must still be a length (not NaN).
      for (const auto& [name, value] : {std::pair<const char*, Scalar>{"track_width", track_width},
                                        std::pair<const char*, Scalar>{"wheel_radius", wheel_radius}})
        check.that(value >= Scalar(0) && value <= Scalar(kLargestMagnitude), name,
                   "must be in [0, 1000000000] m (it is used with max_wheel_speed)", value);
    }
    return check.problem();
  }
};

template <class Scalar>
struct LimitedCommand {
  Command<Scalar> command;  ///< what the actuators receive; always finite
  /// kOk, or kOutOfRange when the request or the previous command was not finite or beyond
  /// kLargestMagnitude (the command is then zero).
  Status status = Status::kOk;
  Scalar scale = 1;                 ///< the common factor applied to (v, r); 1 when nothing limited
  bool saturated = false;           ///< true when any limit changed the request
  bool curvature_preserved = true;  ///< false when the rate limits had to act on each input alone
};

template <class Scalar_>
class CommandLimiter {
 public:
  using Scalar = Scalar_;

  explicit CommandLimiter(const CommandLimits<Scalar>& limits = {})
      : limits_((detail::require(limits.validate()), limits)),
        wheel_limits_(limits.hasWheelLimits()),
        rate_limits_(limits.hasRateLimits()) {}
  const CommandLimits<Scalar>& limits() const noexcept { return limits_; }

  /// Wheel speeds (ω_left, ω_right) = ((v − r b/2)/ρ, (v + r b/2)/ρ).
  Vector2<Scalar> wheelSpeeds(const Command<Scalar>& c) const noexcept {
    const Scalar half = limits_.track_width / 2;
    return Vector2<Scalar>((c.speed - c.yaw_rate * half) / limits_.wheel_radius,
                           (c.speed + c.yaw_rate * half) / limits_.wheel_radius);
  }

  /// Largest s ≤ 1 such that s (v, r) meets the magnitude limits.
  UNICYCLE_HOT_INLINE Scalar magnitudeScale(const Command<Scalar>& c) const noexcept {
    Scalar s = 1;
    const Scalar v = std::abs(c.speed), r = std::abs(c.yaw_rate);
    if (v > limits_.max_speed) s = std::min(s, limits_.max_speed / v);
    if (r > limits_.max_yaw_rate) s = std::min(s, limits_.max_yaw_rate / r);
    if (wheel_limits_) {
      const Scalar w = wheelSpeeds(c).cwiseAbs().maxCoeff();
      if (w > limits_.max_wheel_speed) s = std::min(s, limits_.max_wheel_speed / w);
    }
    return s;
  }

  /// True when c meets every magnitude limit (to a relative rounding margin).
  bool withinMagnitudeLimits(const Command<Scalar>& c) const noexcept {
    return magnitudeScale(c) >= Scalar(1) - 8 * std::numeric_limits<Scalar>::epsilon();
  }

  /// Magnitude limits only.
  UNICYCLE_HOT_INLINE LimitedCommand<Scalar> apply(const Command<Scalar>& requested) const noexcept {
    if (!detail::allInRange<Scalar>({requested.speed, requested.yaw_rate})) return rejected();
    return scaledToMagnitudeLimits(requested);
  }

  /// Magnitude and rate limits, the previous applied command being `previous`, `period` ago.
  UNICYCLE_HOT_INLINE LimitedCommand<Scalar> apply(const Command<Scalar>& requested, const Command<Scalar>& previous,
                                                   Scalar period) const noexcept {
    if (!detail::allInRange<Scalar>({previous.speed, previous.yaw_rate, requested.speed, requested.yaw_rate}) ||
        !(period >= Scalar(0)) || !(period <= Scalar(kLargestMagnitude)))
      return rejected();
    return apply(detail::CheckedInputs{}, requested, previous, period);
  }

  /// apply() for a caller whose commands are in range and period valid already (the Controller:
  /// the request has passed the tracker's range check, the previous command was limited).
  UNICYCLE_HOT_INLINE LimitedCommand<Scalar> apply(detail::CheckedInputs, const Command<Scalar>& requested,
                                                   const Command<Scalar>& previous, Scalar period) const noexcept {
    LimitedCommand<Scalar> out = scaledToMagnitudeLimits(requested);
    if (!rate_limits_) return out;
    const Scalar dv = limits_.max_acceleration * period, dr = limits_.max_yaw_acceleration * period;
    // The factors s ∈ [0, scale] with |s v − v_prev| ≤ dv and |s r − r_prev| ≤ dr.
    Scalar lo = 0, hi = out.scale;
    auto constrain = [&](Scalar x, Scalar x_prev, Scalar d) {
      if (!std::isfinite(d)) return;
      if (x == Scalar(0)) {
        if (std::abs(x_prev) > d) hi = -1;  // no factor reaches it
        return;
      }
      Scalar a = (x_prev - d) / x, b = (x_prev + d) / x;
      if (a > b) std::swap(a, b);
      lo = std::max(lo, a);
      hi = std::min(hi, b);
    };
    constrain(requested.speed, previous.speed, dv);
    constrain(requested.yaw_rate, previous.yaw_rate, dr);
    if (lo <= hi) {
      if (hi < out.scale) {
        out.scale = hi;
        out.command = {hi * requested.speed, hi * requested.yaw_rate};
        out.saturated = true;
      }
      return out;
    }
    // No common factor: limit each input's change on its own (the box B of commands within one
    // period's change of the previous one), then, if that leaves the magnitude limits (the
    // polytope P), move back towards the previous command along the segment between them. The
    // previous command lies in B (its centre) and, having been limited, in P; both are convex,
    // so the point found lies in both: every limit holds at once.
    auto step = [](Scalar target, Scalar prev, Scalar d) {
      return std::isfinite(d) ? std::clamp(target, prev - d, prev + d) : target;
    };
    const Command<Scalar> c{step(out.command.speed, previous.speed, dv),
                            step(out.command.yaw_rate, previous.yaw_rate, dr)};
    out.saturated = true;
    out.curvature_preserved = false;
    out.scale = 1;
    if (withinMagnitudeLimits(c)) {
      out.command = c;
      return out;
    }
    if (!withinMagnitudeLimits(previous)) {
      // The previous command broke the magnitude limits (limits changed, or a restored state):
      // the magnitude limits come first.
      const Scalar s = magnitudeScale(c);
      out.command = {s * c.speed, s * c.yaw_rate};
      return out;
    }
    const Scalar lambda = segmentFraction(previous, {c.speed - previous.speed, c.yaw_rate - previous.yaw_rate});
    out.command = {previous.speed + lambda * (c.speed - previous.speed),
                   previous.yaw_rate + lambda * (c.yaw_rate - previous.yaw_rate)};
    return out;
  }

 private:
  static LimitedCommand<Scalar> rejected() noexcept {
    LimitedCommand<Scalar> out;
    out.scale = 0;
    out.saturated = true;
    out.status = Status::kOutOfRange;
    return out;
  }

  /// The largest λ ∈ [0, 1] with p + λ d within every magnitude limit, for p within them: each
  /// limit is |aᵀ (p + λ d)| ≤ m, linear in λ.
  Scalar segmentFraction(const Command<Scalar>& p, const Command<Scalar>& d) const noexcept {
    Scalar lambda = 1;
    auto bound = [&](Scalar a_v, Scalar a_r, Scalar m) {
      if (!std::isfinite(m)) return;
      const Scalar at = a_v * p.speed + a_r * p.yaw_rate, slope = a_v * d.speed + a_r * d.yaw_rate;
      if (slope > 0) lambda = std::min(lambda, (m - at) / slope);
      if (slope < 0) lambda = std::min(lambda, (-m - at) / slope);
    };
    bound(1, 0, limits_.max_speed);
    bound(0, 1, limits_.max_yaw_rate);
    if (limits_.hasWheelLimits()) {
      const Scalar half = limits_.track_width / 2, m = limits_.max_wheel_speed * limits_.wheel_radius;
      bound(1, -half, m);
      bound(1, half, m);
    }
    return std::clamp(lambda, Scalar(0), Scalar(1));
  }

  /// The request scaled by one factor onto the magnitude limits (curvature kept).
  UNICYCLE_HOT_INLINE LimitedCommand<Scalar> scaledToMagnitudeLimits(const Command<Scalar>& requested) const noexcept {
    LimitedCommand<Scalar> out;
    out.scale = magnitudeScale(requested);
    out.command = {out.scale * requested.speed, out.scale * requested.yaw_rate};
    out.saturated = out.scale < Scalar(1);
    return out;
  }

  CommandLimits<Scalar> limits_;
  bool wheel_limits_, rate_limits_;  // which limits are set, found once
};

using Commandd = Command<double>;
using Commandf = Command<float>;
using CommandLimitsd = CommandLimits<double>;
using CommandLimitsf = CommandLimits<float>;
using CommandLimiterd = CommandLimiter<double>;
using CommandLimiterf = CommandLimiter<float>;

}  // namespace unicycle
