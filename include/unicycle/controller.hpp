// The sampled-data controller for a real-time loop: the I&I estimator, the geometric tracker and
// the actuator limits, run once per period h with the command held in between (zero-order hold).
// Each stage of a period is a header of controller/; advanceWith() runs them in this order:
//
//   0. step(t, ...): the reference at the Controller's own time, which waits for a robot behind
//      it and catches up (controller/progress.hpp);
//   1. the measurement checked (controller/measurement.hpp: non-finite, not a rotation, out of
//      range is a fault, and nothing is touched), and the motion since the last one set against
//      what the commands predict (controller/traction.hpp);
//   2. the estimates proposed from the pose and the command in effect over the last period
//      (controller/estimates.hpp);
//   3. stop and go and the direction of travel (controller/stop_and_go.hpp,
//      controller/direction_of_travel.hpp);
//   4. the law (controller/law_set.hpp), evaluated where its command acts
//      (controller/hold_prediction.hpp);
//   5. the yaw-rate filter on the law's feedback (controller/yaw_feedforward.hpp);
//   6. the limits, against the last command sent (limits.hpp);
//   7. the commit: the estimates and the memory (controller/state.hpp) taken, the command sent
//      into the delay line (controller/delay_line.hpp).
//
// The estimator is fed the limited command, never the requested one: the request would read a
// saturation as a disturbance.
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/controller/config.hpp"
#include "unicycle/controller/delay_line.hpp"
#include "unicycle/controller/direction_of_travel.hpp"
#include "unicycle/controller/estimates.hpp"
#include "unicycle/controller/hold_prediction.hpp"
#include "unicycle/controller/law_set.hpp"
#include "unicycle/controller/measurement.hpp"
#include "unicycle/controller/output.hpp"
#include "unicycle/controller/progress.hpp"
#include "unicycle/controller/state.hpp"
#include "unicycle/controller/stop_and_go.hpp"
#include "unicycle/controller/traction.hpp"
#include "unicycle/controller/yaw_feedforward.hpp"
#include "unicycle/estimates.hpp"
#include "unicycle/estimator.hpp"
#include "unicycle/extended_estimator.hpp"
#include "unicycle/limits.hpp"
#include "unicycle/reference.hpp"
#include "unicycle/so2.hpp"
#include "unicycle/tracker.hpp"
#include "unicycle/yaw_rate_filter.hpp"

#include <cmath>
#include <limits>

namespace unicycle {

template <class Scalar_>
class Controller {
 public:
  using Scalar = Scalar_;
  using Vector = Vector2<Scalar>;
  using Config = ControllerConfig<Scalar>;
  using Output = ControlOutput<Scalar>;
  using Result = StepResult<Scalar>;
  using Memory = ControllerMemory<Scalar>;
  /// Everything the controller remembers between periods, to checkpoint and restore it.
  using Snapshot = ControllerState<Scalar>;

  explicit Controller(const Config& config)
      : config_((detail::require(config.validate()), config)),
        laws_(config),
        estimator_(config.estimator, config.period),
        extended_(estimator_, config.estimator_model),
        extended_on_(config.estimator_model.beyondPaper()),
        limiter_(config.limits),
        yaw_filter_(config.yaw_rate_filter_time, config.period, config.yaw_rate_filter_band),
        travel_rule_(config),
        traction_(config),
        line_(config.input_delay) {
    reset(Vector::Zero(), SO2<Scalar>());
  }

  const Config& config() const noexcept { return config_; }
  /// The paper's estimator; not run when the estimator model goes beyond it.
  const SampledIIEstimator<Scalar>& estimator() const noexcept { return estimator_; }
  /// The estimator of the model beyond the paper's; run only when the model asks for it.
  const SampledExtendedEstimator<Scalar>& extendedEstimator() const noexcept { return extended_; }
  /// The estimates in force now, whichever estimator runs.
  DisturbanceEstimate<Scalar> estimate() const noexcept {
    if (extended_on_) return extended_.estimate();
    DisturbanceEstimate<Scalar> e;
    e.drift = estimator_.disturbance();
    e.drift_rate = estimator_.disturbanceRate();
    return e;
  }
  /// Holds every estimate (a fault, a known loss of traction) until released: each new pose then
  /// only re-anchors the estimator. It lasts through reset().
  void holdEstimates(bool hold) noexcept { memory_.estimates_held = hold; }
  bool estimatesHeld() const noexcept { return memory_.estimates_held; }
  const GeometricTracker<Scalar>& tracker() const noexcept { return laws_.tracker(); }
  const CommandLimiter<Scalar>& limiter() const noexcept { return limiter_; }
  /// The command now in effect at the actuators (the oldest of the delay line).
  const Command<Scalar>& appliedCommand() const noexcept { return DelayLine::inEffect(memory_); }
  const SO2<Scalar>& heldHeading() const noexcept { return memory_.held; }
  bool stopped() const noexcept { return memory_.stopped; }
  /// The direction of travel in force (kDirectionOfTravel): kAny until the reference first moves
  /// and after a stop, then kForward or kBackward. The configured one-way direction otherwise.
  Direction direction() const noexcept { return DirectionOfTravel::inForce(config_.mode, memory_.direction); }

  Snapshot snapshot() const noexcept { return Snapshot{memory_, estimator_.snapshot(), extended_.snapshot()}; }
  /// Takes a snapshot's state; throws InvalidArgument naming the first field out of bounds and
  /// leaves the controller as it was.
  void restore(const Snapshot& s) {
    detail::require(detail::Check()  // before anything changes
                        .add(s.validate(config_.input_delay))
                        .add(SampledExtendedEstimator<Scalar>::validate(s.extended))
                        .problem());
    estimator_.restore(s.estimator);  // validates before anything changes
    extended_.restore(s.extended);
    memory_ = static_cast<const Memory&>(s);
  }

  /// Starts from a measured pose, at rest, with optional priors on δ and δ̇. Throws on
  /// non-finite input and leaves the controller as it was.
  void reset(const Vector& position, const SO2<Scalar>& heading, const Vector& disturbance_prior = Vector::Zero(),
             const Vector& rate_prior = Vector::Zero()) {
    detail::requireFinite("position", position);
    detail::requireFinite("heading", heading.matrix());
    if (!headingIsRotation(heading))
      detail::fail("heading",
                   "must be a rotation: |‖(cos, sin)‖ − 1| = " + detail::toText(std::abs(heading.normError())) +
                       " exceeds " + detail::toText(config_.heading_tolerance));
    estimator_.reset(position, heading, disturbance_prior, rate_prior);
    extended_.reset(position, heading, disturbance_prior, rate_prior);
    memory_ = Memory::at(heading, memory_.estimates_held);
  }

  /// One period with the reference state at this instant. The command is always finite: a
  /// non-finite input (kNonFiniteInput), a heading that is not a rotation (kInvalidHeading), an
  /// input or intermediate beyond kLargestMagnitude (kOutOfRange) give a zero command and leave
  /// every state as it was (docs/concepts/per-step-rule.md).
  UNICYCLE_HOT_INLINE Output step(const Vector& position, const SO2<Scalar>& heading,
                                  const ReferenceState<Scalar>& reference) noexcept {
    Output out;
    Result result;
    advance(position, heading, reference, false, &out, result);
    return out;
  }

  /// step() with the lean result: the command, its status and whether a limit acted, without
  /// the law's intermediates (the same state change, bit for bit the same command).
  UNICYCLE_HOT_INLINE Result command(const Vector& position, const SO2<Scalar>& heading,
                                     const ReferenceState<Scalar>& reference) noexcept {
    Result result;
    result.status = advance(position, heading, reference, false, nullptr, result);
    return result;
  }

  /// One period on a reference held by the caller, evaluated at t (right-sided at a corner).
  /// t must be later than the last accepted step's; otherwise the status is kTimeNotIncreasing
  /// (zero command, nothing changed): a repeated or backward time would integrate a period that
  /// did not happen.
  template <class Ref>
  UNICYCLE_HOT_INLINE Output step(Time t, const Vector& position, const SO2<Scalar>& heading,
                                  const Ref& reference) noexcept {
    Output out;
    advanceAt(t, position, heading, reference, &out);
    return out;
  }

  /// step(t, ...) with the lean result.
  template <class Ref>
  UNICYCLE_HOT_INLINE Result command(Time t, const Vector& position, const SO2<Scalar>& heading,
                                     const Ref& reference) noexcept {
    return advanceAt(t, position, heading, reference, nullptr);
  }

  /// The time of the last accepted step(t, ...); NaN before the first one since a reset.
  Time lastTime() const noexcept { return memory_.last_time; }
  /// The reference time τ of the last accepted step(t, ...) (controller/progress.hpp); NaN before.
  Time referenceTime() const noexcept { return memory_.progress_time; }
  /// Stops the reference's clock (an emergency stop, an obstacle the caller knows of): step(t, ...)
  /// holds the reference and every estimate until resume(), then catches up (with progress on).
  void pause() noexcept { memory_.paused = true; }
  void resume() noexcept { memory_.paused = false; }
  bool paused() const noexcept { return memory_.paused; }
  /// Takes new limits (a slow zone, a payload); throws naming the field and changes nothing if
  /// they are invalid. The rate limits act against the last command sent, as before.
  void setLimits(const CommandLimits<Scalar>& limits) {
    CommandLimiter<Scalar> next(limits);
    config_.limits = limits;
    limiter_ = next;
  }

 private:
  using Measurement = controller::Measurement<Scalar>;
  using DelayLine = controller::DelayLine<Scalar>;
  using DirectionOfTravel = controller::DirectionOfTravel<Scalar>;
  using StopAndGo = controller::StopAndGo<Scalar>;
  using LawSet = controller::LawSet<Scalar>;
  using YawFeedforward = controller::YawFeedforward<Scalar>;
  using Progress = controller::Progress<Scalar>;
  using Traction = controller::Traction<Scalar>;
  using Travel = typename DirectionOfTravel::Travel;

  template <class Ref>
  UNICYCLE_HOT_INLINE Result advanceAt(Time t, const Vector& position, const SO2<Scalar>& heading, const Ref& reference,
                                       Output* diagnostics) noexcept {
    Result result;  // one result, filled field by field on every path
    if (!std::isfinite(t)) {
      result.status = fault(Status::kNonFiniteInput, diagnostics);
    } else if (t <= memory_.last_time) {
      result.status = fault(Status::kTimeNotIncreasing, diagnostics);
    } else {
      typename Progress::Next next;  // stage 0: the reference at the Controller's own time
      const ReferenceState<Scalar> state =
          Progress::at(config_, memory_, t, position, heading, DelayLine::inEffect(memory_), reference, next);
      result.status = advance(position, heading, state, next.paused, diagnostics, result);
      if (!isFault(result.status)) {
        Progress::commit(memory_, t, position, next);
        result.reference_time = next.time;
        result.lag = t - next.time;
        if (diagnostics) {
          diagnostics->reference_time = result.reference_time;
          diagnostics->lag = result.lag;
        }
      }
    }
    return result;
  }

  /// One period; its status is returned, the command and saturation written to `result` when it
  /// is accepted (left zero otherwise). `diagnostics`, when not null, receives the full output.
  /// `hold` holds the estimates this period (the reference's clock paused).
  UNICYCLE_HOT_INLINE Status advance(const Vector& position, const SO2<Scalar>& heading,
                                     const ReferenceState<Scalar>& reference, bool hold, Output* diagnostics,
                                     Result& result) noexcept {
    return extended_on_ ? advanceExtended(position, heading, reference, hold, diagnostics, result)
                        : advanceWith<false>(position, heading, reference, hold, diagnostics, result);
  }

  /// The period with the estimates beyond the paper's, apart so that neither path carries the
  /// other's code (docs/performance.md).
  UNICYCLE_NOINLINE Status advanceExtended(const Vector& position, const SO2<Scalar>& heading,
                                           const ReferenceState<Scalar>& reference, bool hold, Output* diagnostics,
                                           Result& result) noexcept {
    return advanceWith<true>(position, heading, reference, hold, diagnostics, result);
  }

  /// One period for one estimator kind (kExtended: SampledExtendedEstimator, else the paper's),
  /// the stages in the order of this file's comment.
  template <bool kExtended>
  UNICYCLE_HOT_INLINE Status advanceWith(const Vector& position, const SO2<Scalar>& heading,
                                         const ReferenceState<Scalar>& reference, bool hold, Output* diagnostics,
                                         Result& result) noexcept {
    // 1. The measurement, and the motion since the last one against the commands'.
    const Status rejected = Measurement::check(position, heading, reference, config_.heading_tolerance);
    if (rejected != Status::kOk) return fault(rejected, diagnostics);
    typename Traction::Next traction =
        traction_.observe(config_, memory_, position, heading, DelayLine::inEffect(memory_));
    // 2. The estimates, proposed; taken only at the commit.
    typename SampledIIEstimator<Scalar>::State estimate = estimator_.estimate();
    DisturbanceEstimate<Scalar> components;
    if (!controller::proposeEstimates<kExtended>(estimator_, extended_, memory_, position, heading,
                                                 hold || memory_.estimates_held || traction.lost, estimate,
                                                 extended_proposal_, components))
      return fault(Status::kOutOfRange, diagnostics);
    const Vector disturbance = estimate.template head<2>(), disturbance_rate = estimate.template tail<2>();
    // 3. Stop and go, the direction of travel and the heading held.
    const bool stopped = StopAndGo::stopped(config_, memory_, reference, position);
    const Vector drift = kExtended ? components.drift : disturbance;
    Travel travel = DirectionOfTravel::current(memory_);
    if (config_.mode == HeadingMode::kDirectionOfTravel)
      travel = travel_rule_.next(config_, memory_, reference, position, heading, drift);
    const bool drifting = StopAndGo::againstDrift(config_, stopped, drift);
    const SO2<Scalar> held =
        StopAndGo::heldHeading(config_, memory_, travel_rule_, travel, stopped, drifting, reference, heading, drift,
                               components, laws_.tracker().minimumSpeed());
    // 4. The law.
    TrackerOutput<Scalar> law;
    SO2<Scalar> next_held = held;
    Scalar next_xi = memory_.xi;
    typename LawSet::FeedforwardInputs feedforward;
    DisturbanceEstimate<Scalar> cancelled;  // the yaw-rate bias and scale the law cancels
    feedforward.velocity = reference.velocity;
    feedforward.acceleration = reference.acceleration;
    if (config_.law == Law::kGeometric) {
      Traction::handBack(traction, config_, position, reference.position);
      law = laws_.template geometric<kExtended>(config_, memory_, line_, position, heading, reference, stopped,
                                                drifting, travel.direction, traction.both_ways, components, disturbance,
                                                disturbance_rate, held, next_held, feedforward, cancelled);
    } else {
      laws_.baseline(config_, memory_, position, heading, reference, travel.direction, direction(), law, next_xi);
    }
    // 5. The yaw-rate filter.
    Command<Scalar> requested{law.speed, law.yaw_rate};
    typename YawFeedforward::Next yaw;
    requested.yaw_rate =
        YawFeedforward::apply(config_, yaw_filter_, memory_, line_.lastSent(memory_).yaw_rate, feedforward, cancelled,
                              reference, components.actuator_lag, requested.yaw_rate, yaw);
    // 6. The limits, the rates against the last command sent; the geometric law's |r| within the
    // traction's bound (the recovery is the geometric law's; the baselines are run as published).
    if (config_.law == Law::kGeometric) requested.yaw_rate = Traction::limitYawRate(traction, requested.yaw_rate);
    const LimitedCommand<Scalar> limited =
        limiter_.apply(detail::CheckedInputs{}, requested, line_.lastSent(memory_), config_.period);
    if (isFault(law.status) || limited.status != Status::kOk) return fault(Status::kOutOfRange, diagnostics);
    // 7. Everything is in range: the step is committed.
    commit<kExtended>(position, heading, reference, estimate, stopped, travel, next_held, next_xi, yaw,
                      limited.command);
    Traction::commit(memory_, position, heading, traction);
    const Status status = traction.lost ? Status::kTractionLost : law.status;
    if (diagnostics)
      controller::report<kExtended>(*diagnostics, heading, limited, requested, law, components, disturbance,
                                    disturbance_rate, status, traction);
    result.command = limited.command;
    result.saturated = limited.saturated;
    result.traction_lost = traction.lost;
    return status;
  }

  /// Stage 7: the estimates and every stage's memory taken, the command sent.
  template <bool kExtended>
  UNICYCLE_HOT_INLINE void commit(const Vector& position, const SO2<Scalar>& heading,
                                  const ReferenceState<Scalar>& reference,
                                  const typename SampledIIEstimator<Scalar>::State& estimate, bool stopped,
                                  const Travel& travel, const SO2<Scalar>& next_held, Scalar next_xi,
                                  const typename YawFeedforward::Next& yaw, const Command<Scalar>& command) noexcept {
    if constexpr (kExtended)
      extended_.accept(extended_proposal_);
    else
      estimator_.accept(estimate, position, heading);
    memory_.anchored = true;
    memory_.stopped = stopped;
    memory_.held = next_held;
    memory_.direction = travel.direction;
    memory_.travel = travel.memory;
    memory_.rest_time = travel.rest_time;
    memory_.yaw_feedforward = yaw.feedforward;
    memory_.yaw_filter_stage = yaw.stage;
    memory_.yaw_lead = yaw.lead;
    memory_.reference_rate = yaw.reference_rate;
    memory_.reference_acceleration = reference.acceleration;
    memory_.reference_acceleration_known = true;
    if (config_.law == Law::kDynamicFeedbackLinearization) {
      memory_.xi = next_xi;
      memory_.xi_started = true;
    }
    line_.push(memory_, command);
  }

  /// A rejected measurement: zero command, the estimator untouched; the next accepted one
  /// re-anchors it (the motion in between is not known).
  Status fault(Status status, Output* diagnostics) noexcept {
    if (diagnostics) {
      *diagnostics = Output{};
      diagnostics->status = status;
      diagnostics->tracker.status = status;
      diagnostics->tracker.desired_heading = memory_.held;
      diagnostics->estimate = estimate();
      diagnostics->disturbance_estimate = diagnostics->estimate.drift;
      diagnostics->disturbance_rate_estimate = diagnostics->estimate.drift_rate;
    }
    memory_.anchored = false;
    memory_.reference_acceleration_known = false;  // the next step is not a period after the last accepted one
    line_.push(memory_, Command<Scalar>{});
    memory_.yaw_lead = 0;  // the zero command sent holds no lead
    return status;
  }

  bool headingIsRotation(const SO2<Scalar>& heading) const noexcept {
    return Measurement::isRotation(heading, config_.heading_tolerance);
  }

  Config config_;
  LawSet laws_;
  SampledIIEstimator<Scalar> estimator_;
  SampledExtendedEstimator<Scalar> extended_;
  typename SampledExtendedEstimator<Scalar>::Snapshot extended_proposal_;  // the extended estimator's proposal
  bool extended_on_ = false;
  CommandLimiter<Scalar> limiter_;
  YawRateFilter<Scalar> yaw_filter_;
  DirectionOfTravel travel_rule_;
  Traction traction_;
  DelayLine line_;
  Memory memory_;
};

using ProgressRegulationd = ProgressRegulation<double>;
using ProgressRegulationf = ProgressRegulation<float>;
using TractionMonitoringd = TractionMonitoring<double>;
using TractionMonitoringf = TractionMonitoring<float>;
using ControllerConfigd = ControllerConfig<double>;
using ControllerConfigf = ControllerConfig<float>;
using ControlOutputd = ControlOutput<double>;
using ControlOutputf = ControlOutput<float>;
using StepResultd = StepResult<double>;
using StepResultf = StepResult<float>;
using Controllerd = Controller<double>;
using Controllerf = Controller<float>;

}  // namespace unicycle
