// Progress regulation (docs/concepts/progress.md): step(t, ...) tracks the reference at a time τ
// of the Controller's own. Its rate ρ = τ̇ is 1 on schedule; it falls towards 0 while the robot
// is behind the reference along its path by more than a tolerance, so that the reference waits
// for the robot instead of running away across the path's bends, and rises above 1, within the
// catch-up speed and the yaw-rate limit, until τ meets the caller's clock again. It runs with the
// geometric law; the baselines track the clock.
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/controller/config.hpp"
#include "unicycle/controller/state.hpp"
#include "unicycle/limits.hpp"
#include "unicycle/reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace unicycle {

namespace controller {

/// The stage: τ and ρ for this period from the last accepted step's, and the reference re-timed
/// at them (Ẋ_d ρ, Ẍ_d ρ² + Ẋ_d ρ̇, the yaw rate times ρ).
template <class Scalar>
struct Progress {
  using Vector = Vector2<Scalar>;

  /// What the commit takes into the memory when the step is accepted.
  struct Next {
    Time time = 0;         ///< τ, the reference time tracked this period
    Scalar rate = 1;       ///< ρ over the coming period
    bool paused = false;   ///< the clock paused: the estimates are held
    bool stalled = false;  ///< the robot not following its commands: the reference waits for it
    Scalar commanded = 0;  ///< the low-passed progress along Ẋ_d the commands asked for [m/s]
    Scalar made = 0;       ///< the low-passed progress along Ẋ_d measured [m/s]
  };

  /// The share of the speed limit the catch-up may ask of the reference (catch_up_speed 0).
  static constexpr Scalar kSpeedShare = Scalar(0.8);
  /// The share of the yaw-rate and acceleration limits the catch-up may ask of the reference.
  static constexpr Scalar kLimitShare = Scalar(0.5);
  /// A reference faster than this share of the speed limit is slowed to it, lag or not.
  static constexpr Scalar kZoneShare = Scalar(0.9);
  /// ρ at most this while catching up, and twice the schedule where the speed is not limited.
  static constexpr Scalar kLargestRate = Scalar(ProgressRegulation<Scalar>::kLargestRate);
  static constexpr Scalar kUnlimitedRate = Scalar(2);
  /// The stall detector's low-pass [s], and the share of the commanded progress below which the
  /// robot is not following (held, blocked). A stall begins only with at least kStallSpeed
  /// commanded (well above what position noise makes of the measured progress), and lasts until
  /// the robot makes that share again.
  static constexpr Scalar kStallFilterTime = Scalar(0.5);
  static constexpr Scalar kStallShare = Scalar(0.5);
  static constexpr Scalar kStallSpeed = Scalar(0.05);

  /// The reference to track at the caller's time t: evaluated at t itself with regulation off,
  /// else at τ and re-timed; `next` receives τ, ρ, the pause and the stall detector.
  template <class Ref>
  static ReferenceState<Scalar> at(const ControllerConfig<Scalar>& c, const ControllerMemory<Scalar>& m, Time t,
                                   const Vector& position, const SO2<Scalar>& heading, const Command<Scalar>& applied,
                                   const Ref& reference, Next& next) noexcept {
    next = Next{};
    next.time = t;
    if (!c.progress.enabled || c.law != Law::kGeometric) return reference.evaluate(t, Side::kRight);
    next.time = time(m.last_time, m.progress_time, m.progress_rate, t);
    const ReferenceState<Scalar> at_tau = reference.evaluate(next.time, Side::kRight);
    const bool stalled = next.stalled =
        c.progress.stall_detection && detectStall(m, position, heading, applied, at_tau, Scalar(t - m.last_time), next);
    return retime(c.progress, c.limits, c.period, c.stop_speed, m.paused, stalled, m.progress_rate, t - next.time,
                  position, at_tau, next);
  }

  /// The accepted step's τ, ρ and stall detector taken into the memory.
  static void commit(ControllerMemory<Scalar>& m, Time t, const Vector& position, const Next& next) noexcept {
    m.last_time = t;
    m.progress_time = next.time;
    m.progress_rate = next.rate;
    m.progress_position = position;
    m.progress_commanded = next.commanded;
    m.progress_made = next.made;
    m.progress_stalled = next.stalled;
  }

  /// Whether the robot makes less than kStallShare of the progress along Ẋ_d its commands ask
  /// for, over kStallFilterTime: held still, blocked, or pushed back harder than its commands.
  static bool detectStall(const ControllerMemory<Scalar>& m, const Vector& position, const SO2<Scalar>& heading,
                          const Command<Scalar>& applied, const ReferenceState<Scalar>& at_tau, Scalar elapsed,
                          Next& next) noexcept {
    next.commanded = m.progress_commanded;
    next.made = m.progress_made;
    const Scalar speed = at_tau.velocity.norm();
    if (!(elapsed > 0) || !std::isfinite(elapsed) || !(speed > 0) || !m.progress_position.allFinite())
      return m.progress_stalled;
    const Vector along = at_tau.velocity / speed;
    const Scalar asked = applied.speed * heading.matrix().col(0).dot(along);
    const Scalar made = along.dot(position - m.progress_position) / elapsed;
    const Scalar k = std::min(Scalar(1), elapsed / kStallFilterTime);
    next.commanded += k * (asked - next.commanded);
    next.made += k * (made - next.made);
    const bool behind = next.made < kStallShare * next.commanded;
    return behind && (m.progress_stalled || next.commanded > kStallSpeed);
  }

  /// τ at time t: the caller's t on schedule (bit for bit), else the last τ advanced at ρ.
  static Time time(Time last_time, Time last_progress, Scalar last_rate, Time t) noexcept {
    if (std::isnan(last_time) || std::isnan(last_progress)) return t;  // the first step since a reset
    if (last_progress == last_time && last_rate == Scalar(1)) return t;
    return std::min(t, last_progress + Time(last_rate) * (t - last_time));
  }

  /// ρ for the coming period and the reference re-timed at it, from the reference at τ.
  static ReferenceState<Scalar> retime(const ProgressRegulation<Scalar>& p, const CommandLimits<Scalar>& limits,
                                       Scalar period, Scalar stop_speed, bool paused, bool stalled, Scalar last_rate,
                                       Time lag, const Vector& position, const ReferenceState<Scalar>& at_tau,
                                       Next& next) noexcept {
    const Scalar speed = at_tau.velocity.norm();
    Scalar rate = 0;
    next.paused = paused;
    if (!paused) {
      // The waiting factor: 1 up to the tolerance, 0 from twice it (along Ẋ_d, where it moves).
      Scalar wait = 1;
      if (stalled && speed > stop_speed) {
        const Scalar along = at_tau.velocity.dot(at_tau.position - position) / speed;
        wait = std::clamp((2 * p.tolerance - along) / p.tolerance, Scalar(0), Scalar(1));
      }
      Scalar target = wait * scheduleRate(p, limits, speed, at_tau, lag);
      // A reference faster than the speed limit allows (a slow zone) is slowed to a share of it.
      if (speed * target > kZoneShare * limits.max_speed) target = kZoneShare * limits.max_speed / speed;
      rate = std::min(target, last_rate + p.catch_up_rate * period);
    }
    next.rate = rate;
    if (rate == Scalar(1) && last_rate == Scalar(1)) return at_tau;  // on schedule: the reference as it is
    ReferenceState<Scalar> out = at_tau;
    out.velocity = at_tau.velocity * rate;
    out.acceleration = at_tau.acceleration * (rate * rate) + at_tau.velocity * ((rate - last_rate) / period);
    out.yaw_rate = at_tau.yaw_rate * rate;
    return out;
  }

 private:
  /// The rate that brings τ back to the clock: 1 + √(2 a L) for a lag L (the excess falls to 0
  /// at a as L does), within the catch-up speed and shares of the yaw-rate and acceleration limits.
  static Scalar scheduleRate(const ProgressRegulation<Scalar>& p, const CommandLimits<Scalar>& limits, Scalar speed,
                             const ReferenceState<Scalar>& at_tau, Time lag) noexcept {
    if (!(lag > 0)) return Scalar(1);
    const Scalar catch_up = p.catch_up_speed > 0              ? p.catch_up_speed
                            : std::isfinite(limits.max_speed) ? kSpeedShare * limits.max_speed
                                                              : Scalar(0);
    Scalar largest = catch_up > 0 ? kLargestRate : kUnlimitedRate;
    if (catch_up > 0 && speed > 0) largest = std::min(largest, catch_up / speed);
    const Scalar accel = at_tau.acceleration.norm();
    if (std::isfinite(limits.max_acceleration) && accel > 0)
      largest = std::min(largest, std::sqrt(kLimitShare * limits.max_acceleration / accel));
    // the reference's own turn rate: its heading's where it carries one, else that of Ẋ_d
    const Scalar turn =
        at_tau.has_heading ? std::abs(at_tau.yaw_rate)
        : speed > 0
            ? std::abs(at_tau.velocity.x() * at_tau.acceleration.y() - at_tau.velocity.y() * at_tau.acceleration.x()) /
                  (speed * speed)
            : Scalar(0);
    if (std::isfinite(limits.max_yaw_rate) && turn > 0)
      largest = std::min(largest, kLimitShare * limits.max_yaw_rate / turn);
    const Scalar schedule = Scalar(1) + std::sqrt(Scalar(2) * p.catch_up_rate * Scalar(lag));
    return std::max(Scalar(1), std::min(largest, schedule));
  }
};

}  // namespace controller
}  // namespace unicycle
