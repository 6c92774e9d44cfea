// Stage 1 of a period, after the measurement: traction monitoring. The motion measured since
// the last accepted pose is set against the motion the command in effect predicts; the
// residual, low-passed, beyond a threshold is a loss of traction (docs/real-robots.md,
// "Traction"). While it lasts the estimates are held (they would learn a disturbance that is not
// one) and the geometric law's |r| is limited, so that its steering does not spin the slipping
// wheel; once traction is regained the limit grows until it no longer binds.
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/controller/config.hpp"
#include "unicycle/controller/state.hpp"
#include "unicycle/limits.hpp"
#include "unicycle/so2.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace unicycle::controller {

template <class Scalar>
class Traction {
 public:
  using Vector = Vector2<Scalar>;
  static constexpr Scalar kNoLimit = std::numeric_limits<Scalar>::infinity();

  /// The monitor's state after this period, taken at the commit (controller/state.hpp).
  using Next = TractionState<Scalar>;

  explicit Traction(const ControllerConfig<Scalar>& config)
      : gain_(stepOf(config, 1)), recovery_gain_(stepOf(config, kRecoverySpeedUp)) {}

  /// The residual of the motion from the last accepted pose to this one against the arc of the
  /// command in effect on the nominal model (its chord, to a relative (r h)²/24). The estimates
  /// are left out: they would learn a robot held still and then read its release as a slip.
  UNICYCLE_HOT_INLINE Next observe(const ControllerConfig<Scalar>& config, const ControllerMemory<Scalar>& memory,
                                   const Vector& position, const SO2<Scalar>& heading,
                                   const Command<Scalar>& applied) const noexcept {
    const TractionMonitoring<Scalar>& c = config.traction;
    Next n = memory.traction;
    if (!c.enabled || !memory.anchored || !memory.traction_position.allFinite()) return n;
    const Scalar h = config.period;
    const SO2<Scalar>& last = memory.traction_heading;
    const Scalar turn = heading.minus(last);
    const Scalar predicted_turn = applied.yaw_rate * h;
    const Vector predicted = h * applied.speed * (last * SO2<Scalar>::exp(predicted_turn / 2)).forward();
    const Vector residual = last.inverse() * ((position - memory.traction_position - predicted) / h);
    // Lost, the residual is followed five times faster: the loss ends as soon as the robot moves
    // as asked again, not once the trip's low-pass has forgotten it.
    const Scalar g = n.lost ? recovery_gain_ : gain_;
    n.residual += g * (residual - n.residual);
    n.yaw_residual += g * ((turn - predicted_turn) / h - n.yaw_residual);
    // The shares are of the largest command over the residual's window (a peak decaying at τ_t):
    // a step of the command into a drive with lag τ leaves at most τ/τ_t of it in the residual.
    n.command = n.command * (1 - gain_);
    n.command.x() = std::max(n.command.x(), std::abs(applied.speed));
    n.command.y() = std::max(n.command.y(), std::abs(applied.yaw_rate));
    const Scalar speed = n.residual.norm(), yaw = std::abs(n.yaw_residual);
    const Scalar speed_bound = c.speed_threshold + c.speed_share * n.command.x();
    const Scalar yaw_bound = c.yaw_rate_threshold + c.yaw_rate_share * n.command.y();
    if (!n.lost) {
      if (speed > speed_bound || yaw > yaw_bound) {
        n.lost = true;
        n.quiet_time = 0;
        n.yaw_limit = c.recovery_yaw_rate;
      } else {
        if (n.yaw_limit < kNoLimit) n.yaw_limit += c.release_rate * h;
        if (n.both_ways) n.quiet_time += h;  // how long traction has been back, backing out
      }
    } else {
      const bool quiet = speed < speed_bound / 2 && yaw < yaw_bound / 2;
      n.quiet_time = quiet ? n.quiet_time + h : Scalar(0);
      if (n.quiet_time >= c.clear_time) n.lost = false;
    }
    n.lost_time = n.lost ? n.lost_time + h : Scalar(0);
    if (n.lost && n.lost_time >= c.back_out_after) n.both_ways = true;
    return n;
  }

  /// Backing out ends once traction has been back for kBackOutHold beyond clear_time, or sooner
  /// with the robot within stop_tolerance of the reference: the configured mode takes over.
  UNICYCLE_HOT_INLINE static void handBack(Next& n, const ControllerConfig<Scalar>& config, const Vector& position,
                                           const Vector& reference) noexcept {
    if (n.both_ways && !n.lost &&
        ((reference - position).norm() < config.stop_tolerance ||
         n.quiet_time >= config.traction.clear_time + kBackOutHold))
      n.both_ways = false;
  }

  /// r within the period's bound; a bound that no longer binds once traction is back is lifted.
  UNICYCLE_HOT_INLINE static Scalar limitYawRate(Next& n, Scalar yaw_rate) noexcept {
    if (!(n.yaw_limit < kNoLimit)) return yaw_rate;
    if (!n.lost && std::abs(yaw_rate) <= n.yaw_limit) {
      n.yaw_limit = kNoLimit;
      return yaw_rate;
    }
    return std::clamp(yaw_rate, -n.yaw_limit, n.yaw_limit);
  }

  UNICYCLE_HOT_INLINE static void commit(ControllerMemory<Scalar>& memory, const Vector& position,
                                         const SO2<Scalar>& heading, const Next& n) noexcept {
    memory.traction_position = position;
    memory.traction_heading = heading;
    memory.traction = n;
  }

 private:
  static constexpr double kRecoverySpeedUp = 5;
  static constexpr double kBackOutHold = 2;

  /// 1 − exp(−h speed_up/τ_t): the low-pass's step; 0 when monitoring is off.
  static Scalar stepOf(const ControllerConfig<Scalar>& config, double speed_up) {
    if (!config.traction.enabled) return Scalar(0);
    return -std::expm1(-config.period * Scalar(speed_up) / config.traction.filter_time);
  }

  Scalar gain_;           // at τ_t, while traction holds
  Scalar recovery_gain_;  // at τ_t/5, while it is lost
};

}  // namespace unicycle::controller
