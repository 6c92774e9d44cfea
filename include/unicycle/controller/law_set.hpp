// The laws a Controller can run (ControllerConfig::law): the geometric law in its one-way and
// bidirectional modes, and the classic baselines with their own state. One law runs per period.
#pragma once

#include "unicycle/baselines.hpp"
#include "unicycle/common.hpp"
#include "unicycle/controller/config.hpp"
#include "unicycle/controller/delay_line.hpp"
#include "unicycle/controller/hold_prediction.hpp"
#include "unicycle/controller/state.hpp"
#include "unicycle/controller/stop_and_go.hpp"
#include "unicycle/controller/yaw_feedforward.hpp"
#include "unicycle/estimates.hpp"
#include "unicycle/ltv.hpp"
#include "unicycle/reference.hpp"
#include "unicycle/so2.hpp"
#include "unicycle/tracker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

namespace unicycle::controller {

template <class Scalar>
class LawSet {
 public:
  using Vector = Vector2<Scalar>;
  using Config = ControllerConfig<Scalar>;

  using FeedforwardInputs = typename YawFeedforward<Scalar>::Inputs;

  explicit LawSet(const Config& config)
      : tracker_(transientWithinLimits(config.tracker, config.limits, config.period),
                 GeometricTracker<Scalar>::defaultMinimumSpeed(),
                 config.mode == HeadingMode::kDirectionOfTravel ? HeadingMode::kForwardOnly : config.mode,
                 travelSpeedBound(config)),
        reverse_tracker_(transientWithinLimits(config.tracker, config.limits, config.period),
                         GeometricTracker<Scalar>::defaultMinimumSpeed(), HeadingMode::kBackwardOnly,
                         travelSpeedBound(config)),
        both_ways_tracker_(transientWithinLimits(config.tracker, config.limits, config.period),
                           GeometricTracker<Scalar>::defaultMinimumSpeed(), HeadingMode::kBidirectional,
                           travelSpeedBound(config))
#ifndef UNICYCLE_NO_BASELINES
        ,
        kanayama_(config.kanayama),
        samson_(config.samson),
        offset_point_(config.offset_point),
        dynamic_linearization_(config.dynamic_linearization),
        ltv_(config.law == Law::kLtv ? std::make_shared<const LtvUnicycleTracker<Scalar>>(config.ltv, config.period)
                                     : nullptr)
#endif
  {
  }

  /// `gains` with the transient scaled (TrackerGains::transient_gain) no further than the period
  /// and the limits leave room for: the heading loop g k_r/5 within 1/(2h), the one-way loop's
  /// peak turn g k_r √5/10 within max_yaw_rate, its quarter turn at (g k_r/5)² π/2 within
  /// max_yaw_acceleration, the correction g λ E within max_speed and its rate (g λ)² E within
  /// max_acceleration (λ the largest eigenvalue of K_P, E = transient_error). Where they leave
  /// none the gains are constant (docs/design-notes.md).
  static TrackerGains<Scalar> transientWithinLimits(TrackerGains<Scalar> gains, const CommandLimits<Scalar>& limits,
                                                    Scalar period) {
    if (!gains.scheduled()) return gains;
    const Scalar kp = gains.largestKp();
    const Scalar heading_loop = gains.kr / 5, quarter_turn = Scalar(1.5707963267948966);
    Scalar g = gains.transient_gain;
    g = std::min(g, 1 / (2 * period * heading_loop));
    g = std::min(g, limits.max_yaw_rate / (gains.kr * Scalar(0.22360679774997897)));
    g = std::min(g, std::sqrt(limits.max_yaw_acceleration / quarter_turn) / heading_loop);
    g = std::min(g, limits.max_speed / (kp * gains.transient_error));
    g = std::min(g, std::sqrt(limits.max_acceleration / gains.transient_error) / kp);
    gains.transient_gain = std::max(g, Scalar(1));
    return gains;
  }

  /// The geometric law of the configured mode (the forward-only one in the direction of travel).
  const GeometricTracker<Scalar>& tracker() const noexcept { return tracker_; }

  /// The geometric law, eqs. (3), (8), (11), with the Controller's behaviours around it: at a stop
  /// the held heading (both ways in the direction of travel, backing no faster than stop_speed),
  /// the pose and reference where the command acts (predict_hold), and setting off or coming to
  /// rest the heading along Ẋ_d (StopAndGo::slowHeading). The estimate is the extended one
  /// (`estimate`) or the paper's drift and its rate. Returns the law's output; `next_held`,
  /// `feedforward` and `cancelled` receive the heading to hold, where the law looked and the
  /// yaw-rate bias and scale it cancels.
  template <bool kExtended>
  UNICYCLE_HOT_INLINE TrackerOutput<Scalar> geometric(
      const Config& config, const ControllerMemory<Scalar>& m, const DelayLine<Scalar>& line, const Vector& position,
      const SO2<Scalar>& heading, const ReferenceState<Scalar>& reference, bool stopped, bool drifting,
      Direction travel, bool both_ways, const DisturbanceEstimate<Scalar>& estimate, const Vector& drift,
      const Vector& drift_rate, const SO2<Scalar>& held, SO2<Scalar>& next_held, FeedforwardInputs& feedforward,
      DisturbanceEstimate<Scalar>& cancelled) const noexcept {
    TrackerOutput<Scalar> law;
    const bool by_travel = config.mode == HeadingMode::kDirectionOfTravel;
    const HeadingHold hold = !stopped    ? HeadingHold::kWhenDegenerate
                             : by_travel ? HeadingHold::kAlwaysBothWays
                                         : HeadingHold::kAlways;
    // Backing out after a loss of traction (controller/traction.hpp), in the direction of travel:
    // the law of (11), either way. A one-way mode stays one way.
    const GeometricTracker<Scalar>& tracker = by_travel && both_ways                        ? both_ways_tracker_
                                              : by_travel && travel == Direction::kBackward ? reverse_tracker_
                                                                                            : tracker_;
    // Stopped against a drift, the held heading rather than the reference's.
    const ReferenceState<Scalar>* to_track = &reference;
    ReferenceState<Scalar> headless = reference;
    if (drifting && reference.has_heading) {
      headless.has_heading = false;
      to_track = &headless;
    }
    DisturbanceEstimate<Scalar> predicted_estimate = estimate;
    if constexpr (!kExtended) {
      predicted_estimate.drift = drift;
      predicted_estimate.drift_rate = drift_rate;
    }
    Vector law_position = position;
    SO2<Scalar> law_heading = heading;
    ReferenceState<Scalar> predicted = reference;
    if (config.predict_hold) {
      HoldPrediction<Scalar>::lookAhead(config, m, line, position, heading, *to_track, predicted_estimate, law_position,
                                        law_heading, predicted);
      to_track = &predicted;
    }
    HeadingHold law_hold = hold;
    ReferenceState<Scalar> slow = reference;
    const bool slowly = !stopped && by_travel && !to_track->has_heading &&
                        StopAndGo<Scalar>::slowHeading(config, reference, *to_track, predicted_estimate, travel, slow);
    if (slowly) {
      to_track = &slow;
      law_hold = HeadingHold::kAlways;
    }
    if constexpr (kExtended)
      law = tracker.compute(detail::CheckedInputs{}, law_position, law_heading, *to_track, predicted_estimate, held,
                            law_hold);
    else
      law = tracker.compute(detail::CheckedInputs{}, law_position, law_heading, *to_track, predicted_estimate.drift,
                            predicted_estimate.drift_rate, held, law_hold);
    if (slowly && law.status == Status::kStopped) law.status = Status::kOk;  // moving, not stopped
    if constexpr (kExtended) {
      cancelled = predicted_estimate;
      feedforward.speed = law.speed;
    }
    feedforward.velocity = to_track->velocity;
    feedforward.acceleration = to_track->acceleration;
    feedforward.drift = predicted_estimate.drift;
    feedforward.drift_rate = predicted_estimate.drift_rate;
    // The law's R_d at a stop (the held heading, or the reference's own) is held from then on.
    if (law.status == Status::kOk || law.status == Status::kStopped) next_held = law.desired_heading;
    if (hold == HeadingHold::kAlwaysBothWays)
      law.speed = travel == Direction::kBackward ? std::min(law.speed, config.stop_speed)
                                                 : std::max(law.speed, -config.stop_speed);
    return law;
  }

  /// A baseline law, as published (no estimate, no stop behaviour), driven in the direction of
  /// travel (`travel`) or the configured one (`configured`, for a reference that says none).
  UNICYCLE_HOT_INLINE void baseline(const Config& config, const ControllerMemory<Scalar>& m, const Vector& position,
                                    const SO2<Scalar>& heading, const ReferenceState<Scalar>& reference,
                                    Direction travel, Direction configured, TrackerOutput<Scalar>& law,
                                    Scalar& next_xi) const noexcept {
    ReferenceState<Scalar> directed = reference;
    if (config.mode == HeadingMode::kDirectionOfTravel)
      directed.direction = travel;
    else if (reference.direction == Direction::kAny)
      directed.direction = configured;
    const BaselineOutput<Scalar> b = baselineCommand(config, m, position, heading, directed, next_xi);
    law.speed = b.speed;
    law.yaw_rate = b.yaw_rate;
    law.desired_heading = heading;
    law.status = b.status;
  }

 private:
  /// The one-way modes drive no faster than the speed limit by scaling u, so that the limiter
  /// never slows their turns (GeometricTracker's speed_bound); the paper's law is left as printed.
  static Scalar travelSpeedBound(const Config& config) noexcept {
    return config.mode != HeadingMode::kBidirectional ? config.limits.max_speed
                                                      : std::numeric_limits<Scalar>::infinity();
  }

  /// The baseline's command; the dynamic linearisation's compensator ξ is the speed it commands,
  /// advanced over the period by its ξ̇ (ξ starts at the reference's speed).
  BaselineOutput<Scalar> baselineCommand(const Config& config, const ControllerMemory<Scalar>& m,
                                         const Vector& position, const SO2<Scalar>& heading,
                                         const ReferenceState<Scalar>& reference, Scalar& xi) const noexcept {
#ifdef UNICYCLE_NO_BASELINES
    // Not reached: ControllerConfig::validate() refuses every law but kGeometric.
    static_cast<void>(config), static_cast<void>(m), static_cast<void>(position), static_cast<void>(heading);
    static_cast<void>(reference), static_cast<void>(xi);
    return {Scalar(0), Scalar(0), Status::kOutOfRange};
#else
    switch (config.law) {
      case Law::kKanayama:
        return kanayama_.compute(position, heading, reference);
      case Law::kSamson:
        return samson_.compute(position, heading, reference);
      case Law::kOffsetPoint:
        return offset_point_.compute(position, heading, reference);
      case Law::kLtv:
        return ltv_->compute(position, heading, reference);
      case Law::kDynamicFeedbackLinearization: {
        if (!m.xi_started)
          xi = reference.direction == Direction::kBackward ? -reference.velocity.norm() : reference.velocity.norm();
        const auto d = dynamic_linearization_.compute(position, heading, reference, xi);
        BaselineOutput<Scalar> b{d.speed, d.yaw_rate, d.status};
        if (!isFault(d.status)) xi += config.period * d.xi_rate;
        if (!detail::allInRange<Scalar>({xi})) b.status = Status::kOutOfRange;
        return b;
      }
      case Law::kGeometric:
        break;
    }
    return {};
#endif
  }

  GeometricTracker<Scalar> tracker_;
  GeometricTracker<Scalar> reverse_tracker_;    // the backward-only law (kDirectionOfTravel)
  GeometricTracker<Scalar> both_ways_tracker_;  // the bidirectional law, backing out (traction.hpp)
#ifndef UNICYCLE_NO_BASELINES                   // firmware that runs the geometric law alone (docs/guide/firmware.md)
  KanayamaTracker<Scalar> kanayama_;
  SamsonTracker<Scalar> samson_;
  OffsetPointTracker<Scalar> offset_point_;
  DynamicFeedbackLinearization<Scalar> dynamic_linearization_;
  std::shared_ptr<const LtvUnicycleTracker<Scalar>> ltv_;  // its gain table, built only for kLtv
#endif
};

}  // namespace unicycle::controller
