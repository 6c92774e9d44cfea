// The sampled-data controller for a real-time loop: the I&I estimator, the geometric tracker and
// the actuator limits, run once per period h with the command held in between (zero-order hold).
//
// Per period, step(t, X, R):
//   1. reject a non-finite or non-rotation measurement: zero command, fault status, no state
//      touched (the estimator's state stays bit for bit as it was);
//   2. update the estimator with the pose and the command that was actually applied over the
//      period that just ended (after a fault: re-anchor on the pose instead);
//   3. run the tracker with the estimates, where its command will act (the pose carried to the
//      middle of the coming hold, ControllerConfig::predict_hold); at a stop (reference at
//      rest, robot close to it) it holds the last desired heading or the reference's (stop and
//      go, see ControllerConfig::stop_speed); the yaw-rate filter on its feedback part;
//   4. limit the command (magnitudes, then rates against the previous applied command).
// The estimator is always fed the limited command, never the requested one: feeding it the
// request would read the saturation as a disturbance and bias the estimate.
#pragma once

#include "unicycle/baselines.hpp"
#include "unicycle/common.hpp"
#include "unicycle/estimator.hpp"
#include "unicycle/extended_estimator.hpp"
#include "unicycle/limits.hpp"
#include "unicycle/plant.hpp"
#include "unicycle/reference.hpp"
#include "unicycle/so2.hpp"
#include "unicycle/tracker.hpp"
#include "unicycle/yaw_rate_filter.hpp"

#include <array>

namespace unicycle {

/// The tracking law the Controller runs. kGeometric is the paper's; the others are the classic
/// baselines of baselines.hpp, run with the same estimator (for its estimates, which they do not
/// use), limits, delay line and fault handling, so that a comparison changes the law alone.
enum class Law : int {
  kGeometric = 0,
  kKanayama = 1,
  kSamson = 2,
  kOffsetPoint = 3,
  kDynamicFeedbackLinearization = 4,
  kLtv = 5,  ///< WPILib's LTV unicycle controller (an LQR of the linearised error, gains over speed)
};

template <class Scalar>
struct ControllerConfig {
  static constexpr int kMaxInputDelay = 16;

  Law law = Law::kGeometric;
  typename KanayamaTracker<Scalar>::Gains kanayama;
  typename SamsonTracker<Scalar>::Gains samson;
  typename OffsetPointTracker<Scalar>::Gains offset_point;
  typename DynamicFeedbackLinearization<Scalar>::Gains dynamic_linearization;
  /// The LTV baseline's Bryson tolerances; its LQR is discretised at `period`.
  typename LtvUnicycleTracker<Scalar>::Gains ltv;

  /// The defaults are TrackerGains::robot() and EstimatorGains::robot(); paper() gives the
  /// paper's.
  TrackerGains<Scalar> tracker = TrackerGains<Scalar>::robot();
  EstimatorGains<Scalar> estimator = EstimatorGains<Scalar>::robot();
  /// Which disturbances are estimated: by default the world drift, a body-frame slip, a yaw-rate
  /// bias and a yaw-rate scale (EstimatorModel::extended(), extended_estimator.hpp); paper()
  /// estimates the paper's drift alone; EstimatorModel::off() nothing at all.
  EstimatorModel<Scalar> estimator_model = EstimatorModel<Scalar>::extended();
  CommandLimits<Scalar> limits;
  Scalar period = Scalar(0.01);  ///< h [s], 1e-3 ≤ h ≤ 0.1 (1000 Hz to 10 Hz)
  /// Stop and go: the robot is stopped when the reference moves slower than stop_speed [m/s]
  /// and the robot is within stop_tolerance [m] of it; it resumes when the reference moves
  /// faster or the error exceeds twice the tolerance (hysteresis). Stopped, it keeps the heading
  /// it stopped with and drives along it only (v = uᵀ R e1 → 0): a unicycle cannot remove a
  /// sideways error at a standstill without manoeuvring, and trying makes it spin. In the
  /// direction of travel it holds that position both ways, backing no faster than stop_speed
  /// (HeadingHold::kAlwaysBothWays): held to one way, measurement noise ratchets it forwards.
  /// Setting off or coming to rest (slower than twice stop_speed, passing through that band
  /// within about reversal_window), it heads along Ẋ_d rather than u, which there is mostly
  /// the position's noise.
  Scalar stop_speed = Scalar(0.01);
  Scalar stop_tolerance = Scalar(0.05);
  /// Which heading the law keeps. The default, kDirectionOfTravel, drives forwards (the
  /// forward-only law) unless the reference says backward (ReferenceState::direction), and
  /// changes direction only where the reference does: when Ẋ_d turns by more than
  /// reversal_angle against the direction it has had over the last reversal_window, or when
  /// the reference says so. At a reversal it takes the way the robot faces along the velocity
  /// it is to drive: the flip for a robot on the reference, its direction kept for one that
  /// turned with a drift through rest or is still driving towards the reference from afar
  /// (Controller::nextTravel). A reference at rest for longer than reversal_window is a stop: its
  /// next motion is driven forwards again. It never reverses at a corner (a 90° turn of Ẋ_d).
  /// The same direction is given to the baselines. kBidirectional is the paper's law (11).
  HeadingMode mode = HeadingMode::kDirectionOfTravel;
  /// The turn of Ẋ_d that reads as a reversal of the reference, in (π/2, π] [rad] (100°).
  Scalar reversal_angle = Scalar(1.7453292519943295);
  /// The memory of the direction of Ẋ_d: a first-order filter of this time constant [s], in
  /// [period, 10]. A steady turn at any rate lags it by less than a quarter turn and is never a
  /// reversal; a turn of more than reversal_angle within about this time is.
  Scalar reversal_window = Scalar(0.5);
  /// A low-pass filter of this time constant [s] (0: none, at most 1) on the feedback part of
  /// the commanded yaw rate, r − ω_ff: two first-order stages of half of it each (YawRateFilter;
  /// its lag at low frequency is this time less about one period). For the geometric law
  /// ω_ff = ((w × ẇ)/‖w‖² − b̂0 − b̂1 v)/(1 + ŝ), with w = Ẋ_d − δ̂_w: the rate at which the law
  /// heads with the robot on the reference against the drift estimate (where the law looks,
  /// predict_hold), with the yaw-rate bias and scale the law cancels; for the baselines, which
  /// do not use the estimates, the reference's own yaw rate (w = Ẋ_d). Free of the position and
  /// heading measurement and passed unfiltered, so that the filter lags neither the reference's
  /// turns, nor the drift's share of them, nor the bias: it keeps measurement noise out of r.
  /// Its state is its first stage and the last command sent, so a limit that clipped r is not
  /// wound up. A constant correction passes unchanged; docs/real-robots.md measures what it
  /// costs in lag.
  Scalar yaw_rate_filter_time = Scalar(0.1);
  /// The yaw-rate filter's band B [rad/s], > 0 (∞: the linear filter): both stages are kept
  /// within B of the feedback part, so that of a change larger than B (a corner of the
  /// reference) all but B passes at once. It should sit well above what measurement noise moves
  /// the unfiltered feedback by between samples: the study's 5 mm / 0.01 rad move it by about
  /// 0.1 rad/s RMS. docs/real-robots.md measures it.
  Scalar yaw_rate_filter_band = Scalar(YawRateFilter<Scalar>::kDefaultBand);
  /// Samples between computing a command and its taking effect (0 to kMaxInputDelay). The
  /// estimator is fed the command that was in effect over each period.
  int input_delay = 0;
  /// |‖(cos, sin)‖ − 1| above which a measured heading is rejected, in (0, 0.5].
  Scalar heading_tolerance = Scalar(1e-3);
  /// The geometric law evaluated where its command will act: at the middle of the period it is
  /// held for, input_delay periods on. The measured pose is carried forward through the commands
  /// already sent (the delay line's, then half a period of the last one), with the estimated
  /// disturbance and yaw bias, and the reference by its velocity and acceleration. A command
  /// computed from the pose at the start of its hold acts, on average, h/2 late: the
  /// zero-order hold's error of order h (0.25 mm on the study's figure-eight), which this
  /// removes to order h². Off, the law sees the pose as measured (the paper's law sampled).
  /// The baselines always see the pose as measured, as published.
  bool predict_hold = true;

  /// The paper's controller: the bidirectional law (11) with the paper's gains, the paper's
  /// estimator and no yaw-rate filter (what `unicycle reproduce` runs).
  static ControllerConfig paper() {
    ControllerConfig c;
    c.tracker = TrackerGains<Scalar>::paper();
    c.estimator = EstimatorGains<Scalar>::paper();
    c.estimator_model = EstimatorModel<Scalar>::paper();
    c.mode = HeadingMode::kBidirectional;
    c.yaw_rate_filter_time = 0;
    c.predict_hold = false;
    return c;
  }

  void validate() const {
    tracker.validate();
    estimator.validate();
    limits.validate();
    switch (law) {
      case Law::kGeometric:
        break;
      case Law::kKanayama:
        KanayamaTracker<Scalar>{kanayama};
        break;
      case Law::kSamson:
        SamsonTracker<Scalar>{samson};
        break;
      case Law::kOffsetPoint:
        OffsetPointTracker<Scalar>{offset_point};
        break;
      case Law::kDynamicFeedbackLinearization:
        DynamicFeedbackLinearization<Scalar>{dynamic_linearization};
        break;
      case Law::kLtv:
        LtvUnicycleTracker<Scalar>::validate(ltv, period);
        break;
      default:
        detail::fail("law",
                     "must be one of kGeometric, kKanayama, kSamson, kOffsetPoint, "
                     "kDynamicFeedbackLinearization, kLtv");
    }
    detail::requireInRange("period", period, 1e-3, 0.1, "s (1000 Hz to 10 Hz)");
    estimator_model.validate(period);
    detail::requirePositive("stop_speed", stop_speed);
    detail::requirePositive("stop_tolerance", stop_tolerance);
    detail::requirePositive("heading_tolerance", heading_tolerance);
    // At 1 or more, a heading of norm 0 would pass; beyond 0.5 the check no longer tells a
    // rotation from a matrix that is not one.
    detail::requireAtMost("heading_tolerance", heading_tolerance, 0.5);
    detail::requirePositive("stop_speed", stop_speed);
    detail::requireAtMost("stop_speed", stop_speed, kLargestMagnitude);
    detail::requireAtMost("stop_tolerance", stop_tolerance, kLargestMagnitude);
    if (mode != HeadingMode::kBidirectional && mode != HeadingMode::kForwardOnly &&
        mode != HeadingMode::kBackwardOnly && mode != HeadingMode::kDirectionOfTravel)
      detail::fail("mode", "must be kBidirectional, kForwardOnly, kBackwardOnly or kDirectionOfTravel");
    detail::requireFinite("reversal_angle", reversal_angle);
    if (!(reversal_angle > Scalar(1.5707963267948966) && reversal_angle <= Scalar(3.1415926535897932)))
      detail::fail("reversal_angle", "must be in (π/2, π] rad, got " + detail::toText(reversal_angle));
    detail::requireFinite("reversal_window", reversal_window);
    if (!(reversal_window >= period && reversal_window <= Scalar(10)))
      detail::fail("reversal_window", "must be in [period, 10] s, got " + detail::toText(reversal_window));
    YawRateFilter<Scalar>::validateFilterTime(yaw_rate_filter_time);
    YawRateFilter<Scalar>::validateBand(yaw_rate_filter_band);
    if (input_delay < 0 || input_delay > kMaxInputDelay)
      detail::fail("input_delay", "must be in [0, " + std::to_string(kMaxInputDelay) + "] samples, got " +
                                      std::to_string(input_delay));
  }
};

template <class Scalar>
struct ControlOutput {
  Command<Scalar> command;    ///< to the actuators: limited, zero on a fault
  Command<Scalar> requested;  ///< the tracker's (v, r) before the limits
  bool saturated = false;
  TrackerOutput<Scalar> tracker;
  Vector2<Scalar> disturbance_estimate = Vector2<Scalar>::Zero();       ///< δ̂
  Vector2<Scalar> disturbance_rate_estimate = Vector2<Scalar>::Zero();  ///< δ̂'
  /// Every component of the estimate (drift and drift rate alone for the paper's estimator).
  DisturbanceEstimate<Scalar> estimate;
  Status status = Status::kOk;
};

/// The lean result of one period (Controller::command): what a real-time loop acts on. The
/// full ControlOutput, with every intermediate of the law, comes from Controller::step.
template <class Scalar>
struct StepResult {
  Command<Scalar> command;  ///< to the actuators: limited, zero on a fault
  Status status = Status::kOk;
  bool saturated = false;
};

template <class Scalar_>
class Controller {
 public:
  using Scalar = Scalar_;
  using Vector = Vector2<Scalar>;
  using Config = ControllerConfig<Scalar>;
  using Output = ControlOutput<Scalar>;
  using Result = StepResult<Scalar>;

  explicit Controller(const Config& config)
      : config_((config.validate(), config)),
        tracker_(config.tracker, GeometricTracker<Scalar>::defaultMinimumSpeed(),
                 config.mode == HeadingMode::kDirectionOfTravel ? HeadingMode::kForwardOnly : config.mode,
                 travelSpeedBound(config)),
        reverse_tracker_(config.tracker, GeometricTracker<Scalar>::defaultMinimumSpeed(), HeadingMode::kBackwardOnly,
                         travelSpeedBound(config)),
        kanayama_(config.kanayama),
        samson_(config.samson),
        offset_point_(config.offset_point),
        dynamic_linearization_(config.dynamic_linearization),
        ltv_(config.law == Law::kLtv ? std::make_shared<const LtvUnicycleTracker<Scalar>>(config.ltv, config.period)
                                     : nullptr),
        estimator_(config.estimator, config.period),
        extended_(estimator_, config.estimator_model),
        extended_on_(config.estimator_model.beyondPaper()),
        limiter_(config.limits),
        yaw_filter_(config.yaw_rate_filter_time, config.period, config.yaw_rate_filter_band),
        travel_gain_(-std::expm1(-config.period / config.reversal_window)),
        reversal_cos_(std::cos(config.reversal_angle)) {
    reset(Vector::Zero(), SO2<Scalar>());
  }

  const Config& config() const noexcept { return config_; }
  /// The paper's estimator; it is not run when the estimator model goes beyond it.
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
  void holdEstimates(bool hold) noexcept { estimates_held_ = hold; }
  bool estimatesHeld() const noexcept { return estimates_held_; }
  const GeometricTracker<Scalar>& tracker() const noexcept { return tracker_; }
  const CommandLimiter<Scalar>& limiter() const noexcept { return limiter_; }
  /// The command now in effect at the actuators (the oldest of the delay line).
  const Command<Scalar>& appliedCommand() const noexcept { return pipeline_[head_]; }
  const SO2<Scalar>& heldHeading() const noexcept { return held_; }
  bool stopped() const noexcept { return stopped_; }
  /// The direction of travel in force (kDirectionOfTravel): kAny until the reference first moves
  /// and after a stop, then kForward or kBackward. The configured one-way direction otherwise.
  Direction direction() const noexcept {
    switch (config_.mode) {
      case HeadingMode::kDirectionOfTravel:
        return direction_;
      case HeadingMode::kForwardOnly:
        return Direction::kForward;
      case HeadingMode::kBackwardOnly:
        return Direction::kBackward;
      default:
        return Direction::kAny;
    }
  }

  /// Everything the controller remembers between periods, to checkpoint and restore it.
  struct Snapshot {
    typename SampledIIEstimator<Scalar>::Snapshot estimator;
    std::array<Command<Scalar>, ControllerConfig<Scalar>::kMaxInputDelay + 1> pipeline{};
    int head = 0;
    SO2<Scalar> held;
    bool anchored = true;
    bool stopped = false;
    Scalar xi = 0;  ///< the dynamic linearisation's compensator state
    bool xi_started = false;
    /// The time of the last accepted step(t, ...); NaN before the first one.
    Time last_time = std::numeric_limits<Time>::quiet_NaN();
    typename SampledExtendedEstimator<Scalar>::Snapshot extended;
    bool estimates_held = false;
    Direction direction = Direction::kAny;             ///< the direction of travel (kDirectionOfTravel)
    Vector2<Scalar> travel = Vector2<Scalar>::Zero();  ///< the remembered unit direction of Ẋ_d
    Scalar rest_time = 0;                              ///< how long the reference has been at rest [s]
    Scalar yaw_feedforward = 0;  ///< the filter's feedforward ω_ff at the last step (yaw-rate filter)
    /// The reference's acceleration at the last accepted step, when that step was the last one
    /// (its change over the period carries the acceleration forward: predict_hold).
    Vector2<Scalar> reference_acceleration = Vector2<Scalar>::Zero();
    bool reference_acceleration_known = false;
    Scalar yaw_filter_stage = 0;  ///< the yaw-rate filter's first stage, relative to yaw_feedforward
    Scalar yaw_lead = 0;          ///< the lag's lead τ̂ ω̇_ref added to the last command's r (actuator_lag)
    Scalar reference_rate = 0;    ///< ω_ref, the reference's own direction rate, at the last step
  };
  Snapshot snapshot() const noexcept {
    return {estimator_.snapshot(),
            pipeline_,
            head_,
            held_,
            anchored_,
            stopped_,
            xi_,
            xi_started_,
            last_time_,
            extended_.snapshot(),
            estimates_held_,
            direction_,
            travel_,
            rest_time_,
            feedforward_,
            reference_acceleration_,
            reference_acceleration_known_,
            yaw_stage_,
            yaw_lead_,
            reference_rate_};
  }
  void restore(const Snapshot& s) {
    if (s.head < 0 || s.head > config_.input_delay)
      detail::fail("head", "must be in [0, input_delay = " + std::to_string(config_.input_delay) + "]");
    for (const auto& c : s.pipeline) {
      detail::requireFinite("pipeline", c.speed);
      detail::requireFinite("pipeline", c.yaw_rate);
    }
    detail::requireFinite("held", s.held.matrix());
    detail::requireFinite("xi", s.xi);
    if (std::isinf(s.last_time)) detail::fail("last_time", "must be finite, or NaN for no step yet");
    if (s.direction != Direction::kAny && s.direction != Direction::kForward && s.direction != Direction::kBackward)
      detail::fail("direction", "must be kAny, kForward or kBackward");
    detail::requireFinite("travel", s.travel);
    if (!(s.travel.squaredNorm() <= Scalar(1.0001))) detail::fail("travel", "must have norm at most 1");
    detail::requireFinite("rest_time", s.rest_time);
    if (!(s.rest_time >= 0)) detail::fail("rest_time", "must be ≥ 0, got " + detail::toText(s.rest_time));
    detail::requireFinite("yaw_feedforward", s.yaw_feedforward);
    detail::requireFinite("yaw_filter_stage", s.yaw_filter_stage);
    detail::requireFinite("yaw_lead", s.yaw_lead);
    detail::requireFinite("reference_rate", s.reference_rate);
    detail::requireFinite("reference_acceleration", s.reference_acceleration);
    SampledExtendedEstimator<Scalar>::validate(s.extended);  // before anything changes
    estimator_.restore(s.estimator);                         // validates before anything changes
    extended_.restore(s.extended);
    estimates_held_ = s.estimates_held;
    pipeline_ = s.pipeline;
    head_ = s.head;
    held_ = s.held;
    anchored_ = s.anchored;
    stopped_ = s.stopped;
    xi_ = s.xi;
    xi_started_ = s.xi_started;
    last_time_ = s.last_time;
    direction_ = s.direction;
    travel_ = s.travel;
    rest_time_ = s.rest_time;
    feedforward_ = s.yaw_feedforward;
    yaw_stage_ = s.yaw_filter_stage;
    yaw_lead_ = s.yaw_lead;
    reference_rate_ = s.reference_rate;
    reference_acceleration_ = s.reference_acceleration;
    reference_acceleration_known_ = s.reference_acceleration_known;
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
    pipeline_.fill(Command<Scalar>{});
    head_ = 0;
    held_ = heading;
    anchored_ = true;
    stopped_ = false;
    xi_ = 0;
    xi_started_ = false;
    last_time_ = std::numeric_limits<Time>::quiet_NaN();
    direction_ = Direction::kAny;
    travel_ = Vector::Zero();
    rest_time_ = 0;
    feedforward_ = 0;
    yaw_stage_ = 0;
    yaw_lead_ = 0;
    reference_rate_ = 0;
    reference_acceleration_known_ = false;
  }

  /// One period with the reference state at this instant.
  ///
  /// The rule of every per-step call: the command is always finite. A non-finite input gives
  /// kNonFiniteInput, a heading that is not a rotation kInvalidHeading, and an input or an
  /// intermediate beyond the library's range (kLargestMagnitude: the new estimate, u, u̇, the
  /// command) kOutOfRange; each gives a zero command and leaves the estimator, the stop state and
  /// the held heading exactly as they were (the step is committed only once everything in it is
  /// in range).
  UNICYCLE_HOT_INLINE Output step(const Vector& position, const SO2<Scalar>& heading,
                                  const ReferenceState<Scalar>& reference) noexcept {
    Output out;
    Result result;
    advance(position, heading, reference, &out, result);
    return out;
  }

  /// step() with the lean result: the command, its status and whether a limit acted, without
  /// the law's intermediates (the same state change, bit for bit the same command).
  UNICYCLE_HOT_INLINE Result command(const Vector& position, const SO2<Scalar>& heading,
                                     const ReferenceState<Scalar>& reference) noexcept {
    Result result;
    result.status = advance(position, heading, reference, nullptr, result);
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
  Time lastTime() const noexcept { return last_time_; }

 private:
  template <class Ref>
  UNICYCLE_HOT_INLINE Result advanceAt(Time t, const Vector& position, const SO2<Scalar>& heading, const Ref& reference,
                                       Output* diagnostics) noexcept {
    // One result, filled field by field on every path: merging whole results returned from
    // several paths made the compiler assemble them in memory.
    Result result;
    if (!std::isfinite(t)) {
      result.status = fault(Status::kNonFiniteInput, diagnostics);
    } else if (t <= last_time_) {
      result.status = fault(Status::kTimeNotIncreasing, diagnostics);
    } else {
      result.status = advance(position, heading, reference.evaluate(t, Side::kRight), diagnostics, result);
      if (!isFault(result.status)) last_time_ = t;
    }
    return result;
  }

  /// One period (steps 1 to 4 of the file's comment); its status is returned, the command and
  /// saturation written to `result` when it is accepted (left zero otherwise). `diagnostics`,
  /// when not null, receives the full ControlOutput; the lean call passes null and the law's
  /// intermediates stay local.
  UNICYCLE_HOT_INLINE Status advance(const Vector& position, const SO2<Scalar>& heading,
                                     const ReferenceState<Scalar>& reference, Output* diagnostics,
                                     Result& result) noexcept {
    return extended_on_ ? advanceExtended(position, heading, reference, diagnostics, result)
                        : advanceWith<false>(position, heading, reference, diagnostics, result);
  }

  /// The period with the estimates beyond the paper's: a function of its own, inside which the
  /// extended estimator and law are inlined whole, so that neither path carries the other's code.
  UNICYCLE_NOINLINE Status advanceExtended(const Vector& position, const SO2<Scalar>& heading,
                                           const ReferenceState<Scalar>& reference, Output* diagnostics,
                                           Result& result) noexcept {
    return advanceWith<true>(position, heading, reference, diagnostics, result);
  }

  /// advance() for one estimator kind (kExtended: SampledExtendedEstimator, else the paper's).
  template <bool kExtended>
  UNICYCLE_HOT_INLINE Status advanceWith(const Vector& position, const SO2<Scalar>& heading,
                                         const ReferenceState<Scalar>& reference, Output* diagnostics,
                                         Result& result) noexcept {
    // In range and a rotation implies finite (both tests are false for NaN and ±∞): the hot path
    // tests once, and only a rejected input is looked at again for the status that names it.
    if (!detail::allInRange<Scalar>({position.x(), position.y(), reference.position.x(), reference.position.y(),
                                     reference.velocity.x(), reference.velocity.y(), reference.acceleration.x(),
                                     reference.acceleration.y(), reference.yaw_rate}) ||
        !headingIsRotation(heading) || (reference.has_heading && !headingIsRotation(reference.heading))) {
      if (!detail::allFiniteScalars<Scalar>(
              {position.x(), position.y(), heading.cos(), heading.sin(), reference.position.x(), reference.position.y(),
               reference.velocity.x(), reference.velocity.y(), reference.acceleration.x(), reference.acceleration.y(),
               reference.yaw_rate, reference.heading.cos(), reference.heading.sin()}))
        return fault(Status::kNonFiniteInput, diagnostics);
      if (!headingIsRotation(heading) || !headingIsRotation(reference.heading))
        return fault(Status::kInvalidHeading, diagnostics);
      return fault(Status::kOutOfRange, diagnostics);
    }

    // 2. The estimator sees the command in effect over the period that just ended. Its new
    // estimate is taken only once everything later in the step is in range (after a fault the
    // estimate stays and the pose re-anchors it).
    typename SampledIIEstimator<Scalar>::State estimate = estimator_.estimate();
    typename SampledExtendedEstimator<Scalar>::Snapshot& extended = proposal_;  // scratch, filled whole
    DisturbanceEstimate<Scalar> components;
    if constexpr (kExtended) {
      // Held, or after a fault: the pose re-anchors and the estimates stay.
      if (extended_.propose(position, heading, pipeline_[head_].speed, pipeline_[head_].yaw_rate,
                            estimates_held_ || !anchored_, extended) != Status::kOk)
        return fault(Status::kOutOfRange, diagnostics);
      components = extended_.estimate(extended);
    } else if (anchored_ && !estimates_held_ &&
               estimator_.propose(position, pipeline_[head_].speed, pipeline_[head_].yaw_rate, estimate) !=
                   Status::kOk) {
      return fault(Status::kOutOfRange, diagnostics);  // the estimator changed nothing
    }
    const Vector disturbance = estimate.template head<2>(), disturbance_rate = estimate.template tail<2>();

    // 3. The law; at a stop, the last desired heading held.
    const Scalar tolerance = (stopped_ ? 2 : 1) * config_.stop_tolerance;
    const bool stopped = reference.velocity.squaredNorm() < config_.stop_speed * config_.stop_speed &&
                         (position - reference.position).squaredNorm() <= tolerance * tolerance;
    // The direction of travel: the reference's own, or the one its motion has had.
    const Vector drift = kExtended ? components.drift : disturbance;
    Travel travel{direction_, travel_, rest_time_};
    if (config_.mode == HeadingMode::kDirectionOfTravel) travel = nextTravel(reference, position, heading, drift);
    SO2<Scalar> held = stopped && !stopped_ ? heading : held_;  // the heading it stopped with
    // At a stop the reference's own heading is held (a turn in place, a pose to face), unless a
    // drift estimate above stop_speed must be fought: the robot can only push back along its
    // heading, so the position comes first, as in the cascade, and the reference heading waits.
    const bool drifting = stopped && drift.squaredNorm() > config_.stop_speed * config_.stop_speed;
    // Not driving backwards (a stop ends the direction: the next move is driven forwards), at a
    // stop while the reference sets off or against a drift: the held heading is the reference's
    // direction less the drift estimate, so that the robot turns in place towards the move before
    // it is fast enough to leave the stop, and faces the drift it must push against (not u: at a
    // stop u is mostly the position's noise).
    // A reference that passes through rest to reverse (slower than stop_speed for less than
    // reversal_window) keeps the direction, and its move away reads as the reversal: the robot
    // is not turned towards it, only to drive it backwards a moment later.
    if (stopped && config_.mode == HeadingMode::kDirectionOfTravel && travel.direction != Direction::kBackward &&
        (!reference.has_heading || drifting) &&
        !(travel.direction == Direction::kForward &&
          reversesAgainst(reference.velocity, reference.velocity.norm(), travel.memory))) {
      // towards Ẋ_d − δ̂: the way the robot must head to move with the reference against the drift
      // A reference coming to rest is followed only while it is faster than the drift estimate:
      // below it Ẋ_d − δ̂ can point anywhere, backwards once Ẋ_d is below the drift along it, and
      // the robot keeps the heading it last took.
      // The drift is taken off only once it is above stop_speed (as slowHeading does): a smaller
      // estimate, against a reference that sets off from rest, turned the aim by up to
      // atan(‖δ̂‖/‖Ẋ_d‖), 0.2 rad for 20 µm/s against 0.1 mm/s, and the robot with it.
      const Scalar minimum2 = tracker_.minimumSpeed() * tracker_.minimumSpeed();
      const Vector feed = drifting ? Vector(reference.velocity - drift) : reference.velocity;
      const Scalar feed2 = feed.squaredNorm(), speed2 = reference.velocity.squaredNorm();
      const bool followed = reference.velocity.dot(reference.acceleration) >= 0 || speed2 > drift.squaredNorm();
      if ((drifting || (followed && speed2 > minimum2)) && feed2 > minimum2) {
        held =
            headingAlong(feed, Scalar(1) / std::sqrt(feed2), components.body_slip, components.speed_scale, Scalar(1));
      }
    }
    SO2<Scalar> next_held = held;
    Scalar next_xi = xi_;
    TrackerOutput<Scalar> law;
    // The yaw-rate filter's feedforward: the rate of the direction of Ẋ_d − δ̂_w where the law
    // looked (for the geometric law; the baselines, which do not use the estimate, get ω_r).
    Vector ff_velocity = reference.velocity, ff_acceleration = reference.acceleration;
    Vector ff_drift(Scalar(0), Scalar(0)), ff_drift_rate(Scalar(0), Scalar(0));
    // The yaw-rate bias and scale the law cancels, and the speed it commanded (none: zero).
    DisturbanceEstimate<Scalar> ff_estimate;
    Scalar ff_speed = 0;
    if (config_.law == Law::kGeometric) {
      // At a stop in the direction of travel the position is held along the held heading both
      // ways (HeadingHold::kAlwaysBothWays), against the direction of travel no faster than
      // stop_speed (below it the stop's own test reads the robot as at rest): a position held,
      // not a reversal.
      const HeadingHold hold = !stopped                                          ? HeadingHold::kWhenDegenerate
                               : config_.mode == HeadingMode::kDirectionOfTravel ? HeadingHold::kAlwaysBothWays
                                                                                 : HeadingHold::kAlways;
      const GeometricTracker<Scalar>& tracker =
          config_.mode == HeadingMode::kDirectionOfTravel && travel.direction == Direction::kBackward ? reverse_tracker_
                                                                                                      : tracker_;
      // against a drift at a stop, the held heading above rather than the reference's
      const ReferenceState<Scalar>* to_track = &reference;
      // The law's scratch references are copies (inlined), not default constructions, which the
      // inliner left as calls in a caller this large.
      ReferenceState<Scalar> headless = reference;
      if (drifting && reference.has_heading) {
        headless.has_heading = false;
        to_track = &headless;
      }
      // The law's inputs: as measured, or where its command acts (predict_hold). One call of the
      // law per estimator kind: each is inlined whole, and a copy more pushed the step out of the
      // instruction cache.
      DisturbanceEstimate<Scalar> ahead = components;
      if constexpr (!kExtended) {
        ahead.drift = disturbance;
        ahead.drift_rate = disturbance_rate;
      }
      Vector law_position = position;
      SO2<Scalar> law_heading = heading;
      ReferenceState<Scalar> led = reference;
      if (config_.predict_hold) {
        lookAhead(position, heading, *to_track, ahead, law_position, law_heading, led);
        to_track = &led;
      }
      // Setting off or coming to rest in the direction of travel, the robot heads along Ẋ_d
      // rather than along u (slowHeading).
      HeadingHold law_hold = hold;
      ReferenceState<Scalar> slow = reference;
      const bool slowly = !stopped && config_.mode == HeadingMode::kDirectionOfTravel && !to_track->has_heading &&
                          slowHeading(reference, *to_track, ahead, travel.direction, slow);
      if (slowly) {
        to_track = &slow;
        law_hold = HeadingHold::kAlways;
      }
      if constexpr (kExtended)
        law = tracker.compute(detail::CheckedInputs{}, law_position, law_heading, *to_track, ahead, held, law_hold);
      else
        law = tracker.compute(detail::CheckedInputs{}, law_position, law_heading, *to_track, ahead.drift,
                              ahead.drift_rate, held, law_hold);
      if (slowly && law.status == Status::kStopped) law.status = Status::kOk;  // moving, not stopped
      if constexpr (kExtended) {
        ff_estimate = ahead;
        ff_speed = law.speed;
      }
      ff_velocity = to_track->velocity;
      ff_acceleration = to_track->acceleration;
      ff_drift = ahead.drift;
      ff_drift_rate = ahead.drift_rate;
      // At a stop the law's R_d is the held heading, or the reference's where it carries one (a
      // turn in place, a pause that faces the next move): that heading is held from then on, and
      // a move that sets off from the pause does not start from the heading before it.
      if (law.status == Status::kOk || law.status == Status::kStopped) next_held = law.desired_heading;
      if (hold == HeadingHold::kAlwaysBothWays)
        law.speed = travel.direction == Direction::kBackward ? std::min(law.speed, config_.stop_speed)
                                                             : std::max(law.speed, -config_.stop_speed);
    } else {
      // A baseline drives in the direction of travel too (its reference heading against Ẋ_d
      // when backwards); the bidirectional mode gives it the reference as it is.
      ReferenceState<Scalar> directed = reference;
      if (config_.mode == HeadingMode::kDirectionOfTravel)
        directed.direction = travel.direction;
      else if (reference.direction == Direction::kAny)
        directed.direction = direction();
      const BaselineOutput<Scalar> b = baseline(position, heading, directed, next_xi);
      law.speed = b.speed;
      law.yaw_rate = b.yaw_rate;
      law.desired_heading = heading;
      law.status = b.status;  // the baselines run as published, without the stop behaviour
    }
    Command<Scalar> requested{law.speed, law.yaw_rate};
    // The yaw-rate filter on r − ω_ff, from the last command sent (a clipped r is not wound up).
    Scalar feedforward = 0, next_stage = 0, next_lead = 0, next_reference_rate = 0;
    if (yaw_filter_.enabled()) {
      const Scalar stop2 = config_.stop_speed * config_.stop_speed;
      // With the actuator lag estimated, r leads by τ̂ ω̇_ref (below): ω_ref is the reference's
      // own direction rate, the feedforward without the drift.
      const bool leads = components.actuator_lag > 0;
      Scalar own = 0;  // ω_ref
      if (ff_velocity.squaredNorm() >= stop2) {
        // The way the law heads with the robot on the reference moves with Ẋ_d − δ̂_w: its rate
        // holds the drift's share of the turns (a constant drift on a curve), free of the
        // position and heading feedback, where measurement noise enters.
        Vector w = ff_velocity - ff_drift, w_dot = ff_acceleration - ff_drift_rate;
        const bool drifted = w.squaredNorm() >= stop2;
        if (!drifted) {
          w = ff_velocity;
          w_dot = ff_acceleration;
        }
        feedforward = directionRate(w, w_dot);
        if (leads) own = drifted ? directionRate(ff_velocity, ff_acceleration) : feedforward;
      } else if (reference.has_heading) {
        feedforward = own = reference.yaw_rate;  // a turn in place
      }
      feedforward = ff_estimate.yawRateFor(ff_speed, feedforward);  // the bias and scale the law cancels, whole
      // (the last command less its feedforward and its lag's lead: the filter's own output)
      requested.yaw_rate =
          feedforward + yaw_filter_.apply(requested.yaw_rate - feedforward,
                                          lastSent().yaw_rate - feedforward_ - yaw_lead_, yaw_stage_, next_stage);
      if (leads) {
        // The wheels deliver r − τ ṙ: r leads by τ̂ ω̇_ref (no measurement in ω_ref, so no noise
        // is led), after the filter.
        if (reference_acceleration_known_) {
          next_lead = components.actuator_lag * (own - reference_rate_) / config_.period;
          requested.yaw_rate += next_lead;
        }
        next_reference_rate = own;
      }
    }

    // 4. Limits, the rates against the last command sent.
    const LimitedCommand<Scalar> limited =
        limiter_.apply(detail::CheckedInputs{}, requested, lastSent(), config_.period);
    if (isFault(law.status) || limited.status != Status::kOk) return fault(Status::kOutOfRange, diagnostics);
    // Everything is in range: the step is committed.
    if constexpr (kExtended)
      extended_.accept(extended);
    else
      estimator_.accept(estimate, position, heading);
    anchored_ = true;
    stopped_ = stopped;
    held_ = next_held;
    direction_ = travel.direction;
    travel_ = travel.memory;
    rest_time_ = travel.rest_time;
    feedforward_ = feedforward;
    yaw_stage_ = next_stage;
    yaw_lead_ = next_lead;
    reference_rate_ = next_reference_rate;
    reference_acceleration_ = reference.acceleration;
    reference_acceleration_known_ = true;
    if (config_.law == Law::kDynamicFeedbackLinearization) {
      xi_ = next_xi;
      xi_started_ = true;
    }
    push(limited.command);
    if (diagnostics) {
      diagnostics->command = limited.command;
      diagnostics->requested = requested;
      diagnostics->saturated = limited.saturated;
      diagnostics->tracker = law;
      if constexpr (kExtended) {
        diagnostics->estimate = components;
        diagnostics->disturbance_estimate = components.at(limited.command.speed, heading);
        diagnostics->disturbance_rate_estimate = components.drift_rate;
      } else {
        diagnostics->estimate.drift = diagnostics->disturbance_estimate = disturbance;
        diagnostics->estimate.drift_rate = diagnostics->disturbance_rate_estimate = disturbance_rate;
      }
      diagnostics->status = law.status;
    }
    result.command = limited.command;
    result.saturated = limited.saturated;
    return law.status;
  }

  /// The baseline law's command; the dynamic linearisation's compensator ξ is the speed it
  /// commands, advanced over the period by its ξ̇ (ξ starts at the reference's speed).
  BaselineOutput<Scalar> baseline(const Vector& position, const SO2<Scalar>& heading,
                                  const ReferenceState<Scalar>& reference, Scalar& xi) const noexcept {
    switch (config_.law) {
      case Law::kKanayama:
        return kanayama_.compute(position, heading, reference);
      case Law::kSamson:
        return samson_.compute(position, heading, reference);
      case Law::kOffsetPoint:
        return offset_point_.compute(position, heading, reference);
      case Law::kLtv:
        return ltv_->compute(position, heading, reference);
      case Law::kDynamicFeedbackLinearization: {
        if (!xi_started_)
          xi = reference.direction == Direction::kBackward ? -reference.velocity.norm() : reference.velocity.norm();
        const auto d = dynamic_linearization_.compute(position, heading, reference, xi);
        BaselineOutput<Scalar> b{d.speed, d.yaw_rate, d.status};
        if (!isFault(d.status)) xi += config_.period * d.xi_rate;
        if (!detail::allInRange<Scalar>({xi})) b.status = Status::kOutOfRange;
        return b;
      }
      case Law::kGeometric:
        break;
    }
    return {};
  }

  /// The one-way modes drive no faster than the speed limit by scaling u, so that the limiter
  /// never slows their turns (GeometricTracker's speed_bound); the paper's law is left as printed.
  static Scalar travelSpeedBound(const Config& config) noexcept {
    return config.mode != HeadingMode::kBidirectional ? config.limits.max_speed
                                                      : std::numeric_limits<Scalar>::infinity();
  }

  /// Setting off or coming to rest (the reference slower than twice stop_speed, and passing
  /// through that band within about reversal_window: |Ẍ_d · Ẋ_d/‖Ẋ_d‖| ≥ 2 stop_speed /
  /// reversal_window): true, with `slow` the reference for the tracker's held branch: `to_track`
  /// with a heading along Ẋ_d (less the drift estimate, once that is above stop_speed) and its
  /// rate. There u/‖u‖ is mostly the position's noise (5 mm of it against 15 mm/s of
  /// reference), and following it turned the robot by tenths of a radian at each reversal. v
  /// stays uᵀ R e1; the sideways error is taken up once the reference is faster. A reference
  /// that crawls (slow and not setting off or stopping) keeps the law's own R_d, so that its
  /// sideways error still converges. `reference` is Ẋ_d as given, `to_track` where the law looks.
  bool slowHeading(const ReferenceState<Scalar>& reference, const ReferenceState<Scalar>& to_track,
                   const DisturbanceEstimate<Scalar>& ahead, Direction direction,
                   ReferenceState<Scalar>& slow) const noexcept {
    const Scalar slow_speed = 2 * config_.stop_speed, stop2 = config_.stop_speed * config_.stop_speed;
    const Scalar speed2 = reference.velocity.squaredNorm();
    const Scalar tangential = reference.acceleration.dot(reference.velocity);  // ‖Ẋ_d‖ · its rate
    if (!(speed2 < slow_speed * slow_speed &&
          tangential * tangential * config_.reversal_window * config_.reversal_window >=
              slow_speed * slow_speed * speed2))
      return false;
    const bool against = ahead.drift.squaredNorm() >= stop2;
    const Vector w = against ? Vector(to_track.velocity - ahead.drift) : to_track.velocity;
    const Vector w_dot = against ? Vector(to_track.acceleration - ahead.drift_rate) : to_track.acceleration;
    const Scalar w2 = w.squaredNorm();
    if (!(w2 >= stop2)) return false;
    slow = to_track;
    slow.has_heading = true;  // the tracker's held branch: R_d = this heading, r_d = its rate
    slow.heading = headingAlong(w, Scalar(1) / std::sqrt(w2), ahead.body_slip, ahead.speed_scale,
                                direction == Direction::kBackward ? Scalar(-1) : Scalar(1));
    slow.yaw_rate = directionRate(w, w_dot);
    return true;
  }

  /// The heading R at which a robot driving one way (`sign` of v) moves along w (1/‖w‖ given)
  /// with the body slip |v| R c and the speed scale k estimated: R (sign (1 + k) e1 + c) ∥ w, so
  /// R = dir(w) dir(sign (1 + k) e1 + c)ᵀ. Without either estimate it is dir(sign w), bit for bit;
  /// the estimator's bounds keep sign (1 + k) e1 + c off zero, and an estimate that does not
  /// (built by hand) gets dir(sign w).
  static SO2<Scalar> headingAlong(const Vector& w, Scalar inverse_norm, const Vector& slip, Scalar speed_scale,
                                  Scalar sign) noexcept {
    const Scalar wx = w.x() * inverse_norm, wy = w.y() * inverse_norm;
    Scalar dx = sign * (1 + speed_scale) + slip.x(), dy = slip.y();
    if (!(dx * dx + dy * dy > Scalar(1e-6))) {
      dx = sign;
      dy = 0;
    }
    const Scalar inverse = Scalar(1) / std::sqrt(dx * dx + dy * dy);
    const Scalar cx = dx * inverse, cy = dy * inverse;
    return SO2<Scalar>::fromCosSinUnchecked(wx * cx + wy * cy, wy * cx - wx * cy);
  }

  /// The rate of the direction of w (w ≠ 0) as it changes at ẇ: (w × ẇ)/‖w‖².
  UNICYCLE_HOT_INLINE static Scalar directionRate(const Vector& w, const Vector& w_dot) noexcept {
    return (w.x() * w_dot.y() - w.y() * w_dot.x()) / w.squaredNorm();
  }

  /// Ẋ_d (`velocity`, of norm `speed`) turned by more than reversal_angle against the remembered
  /// direction of travel `memory`: a reversal of the reference.
  bool reversesAgainst(const Vector& velocity, Scalar speed, const Vector& memory) const noexcept {
    return velocity.dot(memory) < reversal_cos_ * memory.norm() * speed;
  }

  /// predict_hold: the pose where the command computed now acts, at the middle of its hold, the
  /// estimate carried to it, and the reference there by its Taylor series; the jerk from the
  /// change of Ẍ_d over the last period (Ẍ_d enters r_d through u̇: held constant it would leave
  /// an error of order h). Not forced inline, like nextTravel: the paper's path does not run it,
  /// and forced into the step it made the default slower.
  void lookAhead(const Vector& position, const SO2<Scalar>& heading, const ReferenceState<Scalar>& reference,
                 DisturbanceEstimate<Scalar>& estimate, Vector& law_position, SO2<Scalar>& law_heading,
                 ReferenceState<Scalar>& led) const noexcept {
    law_position = position;
    law_heading = heading;
    Scalar lead = 0;  // from now [s]: input_delay + ½ periods at the end
    // Each command in turn as the plant applies it: the arc at the heading rate (1 + ŝ) r + b̂(v),
    // with the estimated drift and body slip along it.
    const auto advance = [&](const Command<Scalar>& c, Scalar duration) {
      const Scalar rate = estimate.turnRate(c.speed, c.yaw_rate);
      const ArcIntegral<Scalar> arc = arcIntegral(law_heading, rate, duration);
      law_position += c.speed * (1 + estimate.speed_scale) * arc.forward +
                      std::abs(c.speed) * (estimate.body_slip.x() * arc.forward + estimate.body_slip.y() * arc.left) +
                      duration * (estimate.drift + (lead + duration / 2) * estimate.drift_rate);
      law_heading = law_heading.plus(rate * duration);
      lead += duration;
    };
    const int delay = config_.input_delay;
    // pipeline_[head_] was in effect over the period that just ended; the next ones follow it.
    for (int j = 1; j <= delay; ++j) advance(pipeline_[(head_ + j) % (delay + 1)], config_.period);
    advance(lastSent(), config_.period / 2);
    estimate.drift += lead * estimate.drift_rate;
    led = reference;
    const Vector jerk = reference_acceleration_known_
                            ? Vector((led.acceleration - reference_acceleration_) / config_.period)
                            : Vector::Zero();
    led.position += lead * (led.velocity + (lead / 2) * (led.acceleration + (lead / 3) * jerk));
    led.velocity += lead * (led.acceleration + (lead / 2) * jerk);
    led.acceleration += lead * jerk;
    if (led.has_heading) led.heading = led.heading.plus(lead * led.yaw_rate);
  }

  /// The direction of travel's state after this period's reference (committed with the step).
  struct Travel {
    Direction direction;
    Vector memory;     // the remembered unit direction of Ẋ_d (zero before the first motion)
    Scalar rest_time;  // how long the reference has been at rest
  };
  // Not forced inline: it runs in the direction-of-travel mode only, and forced into the step it
  // cost the paper's path its inlining.
  //
  // At a reversal the new direction is the way the robot faces along the velocity it is to
  // drive, Ẋ_d − K_P e − δ̂_w (the law's u but for the body slip). Converged and without a drift
  // that is the flip: the robot still faces the old motion. Farther from the reference than
  // stop_tolerance, K_P e dominates, and the robot drives towards it the way it faces (flipped,
  // it turned in place while a fast reference ran off); nearer, e is left out, so that the
  // position's noise does not choose. Against a drift δ̂_w, u turns by half a turn as Ẋ_d passes
  // through rest, and a robot that followed it (turning to hold its place) faces the new motion
  // less the drift: it keeps its direction and goes on turning with u; flipped, it would turn
  // back in place while the drift carried it off. That turn peaks at |Ẍ_d|/|δ̂_⊥| rad/s (δ̂_⊥
  // the drift across the motion), reached within about |δ̂_⊥|/|Ẍ_d| s: where the yaw-rate or
  // yaw-acceleration limit forbids it, the robot has not followed u, and the drift's share,
  // which swings by half a turn within that time, is left out of the choice.
  Travel nextTravel(const ReferenceState<Scalar>& reference, const Vector& position, const SO2<Scalar>& heading,
                    const Vector& drift) const noexcept {
    Travel next{direction_, travel_, rest_time_};
    const Scalar speed2 = reference.velocity.squaredNorm();
    if (!(speed2 >= config_.stop_speed * config_.stop_speed)) {
      next.rest_time += config_.period;
      // A stop: the next motion is driven forwards again (unless the reference says otherwise).
      if (next.rest_time > config_.reversal_window) {
        next.direction = Direction::kAny;
        next.memory = Vector::Zero();
      }
    } else {
      next.rest_time = 0;
      const Vector now = reference.velocity / std::sqrt(speed2);
      if (next.direction == Direction::kAny) {
        next.direction = Direction::kForward;  // the first motion, or the first after a stop
        next.memory = now;
      } else if (reversesAgainst(now, Scalar(1), next.memory)) {
        // Ẋ_d turned by more than the reversal angle against its remembered direction
        const Scalar across = std::abs(now.x() * drift.y() - now.y() * drift.x());
        const Scalar along = std::abs(reference.acceleration.dot(now));
        const bool followed = along <= config_.limits.max_yaw_rate * across &&
                              along * along <= config_.limits.max_yaw_acceleration * across * across;
        const Vector error = position - reference.position;
        Vector drive = reference.velocity;
        if (error.squaredNorm() > config_.stop_tolerance * config_.stop_tolerance) drive -= tracker_.gains().kp * error;
        // the drift's share where the turn can be followed and leaves u decided (above stop_speed:
        // below, the choice would be the estimate's noise)
        if (followed && (drive - drift).squaredNorm() >= config_.stop_speed * config_.stop_speed) drive -= drift;
        next.direction = drive.dot(heading.forward()) >= 0 ? Direction::kForward : Direction::kBackward;
        next.memory = now;
      } else {
        next.memory += travel_gain_ * (now - next.memory);
      }
    }
    if (reference.direction != Direction::kAny) next.direction = reference.direction;
    return next;
  }

  /// A rejected measurement: zero command, the estimator untouched; the next accepted
  /// measurement re-anchors it, since the robot's motion since the last one is not known.
  Status fault(Status status, Output* diagnostics) noexcept {
    if (diagnostics) {
      *diagnostics = Output{};
      diagnostics->status = status;
      diagnostics->tracker.status = status;
      diagnostics->tracker.desired_heading = held_;
      diagnostics->estimate = estimate();
      diagnostics->disturbance_estimate = diagnostics->estimate.drift;
      diagnostics->disturbance_rate_estimate = diagnostics->estimate.drift_rate;
    }
    anchored_ = false;
    reference_acceleration_known_ = false;  // the next step is not a period after the last accepted one
    push(Command<Scalar>{});
    yaw_lead_ = 0;  // the zero command sent holds no lead
    return status;
  }

  /// |‖(c, s)‖ − 1| ≤ tol, tested on the squared norm (no square root): ‖·‖² ∈ [(1−tol)², (1+tol)²].
  bool headingIsRotation(const SO2<Scalar>& heading) const noexcept {
    const Scalar n2 = heading.cos() * heading.cos() + heading.sin() * heading.sin();
    const Scalar tol = config_.heading_tolerance;
    return n2 >= (1 - tol) * (1 - tol) && n2 <= (1 + tol) * (1 + tol);
  }

  const Command<Scalar>& lastSent() const noexcept { return pipeline_[head_ == 0 ? config_.input_delay : head_ - 1]; }

  /// The delay line: pipeline_[head_] is in effect now; a new command enters at the back.
  void push(const Command<Scalar>& c) noexcept {
    // The oldest leaves and the new one takes its slot; head_ moves on to the next oldest.
    pipeline_[head_] = c;
    head_ = head_ == config_.input_delay ? 0 : head_ + 1;  // no integer division per step
  }

  Config config_;
  GeometricTracker<Scalar> tracker_;
  GeometricTracker<Scalar> reverse_tracker_;  // the backward-only law (kDirectionOfTravel)
  KanayamaTracker<Scalar> kanayama_;
  SamsonTracker<Scalar> samson_;
  OffsetPointTracker<Scalar> offset_point_;
  DynamicFeedbackLinearization<Scalar> dynamic_linearization_;
  std::shared_ptr<const LtvUnicycleTracker<Scalar>> ltv_;  // its gain table, built only for kLtv
  Scalar xi_ = 0;
  bool xi_started_ = false;
  SampledIIEstimator<Scalar> estimator_;
  SampledExtendedEstimator<Scalar> extended_;
  typename SampledExtendedEstimator<Scalar>::Snapshot proposal_;  // the extended step's scratch
  bool extended_on_ = false;
  bool estimates_held_ = false;
  CommandLimiter<Scalar> limiter_;
  YawRateFilter<Scalar> yaw_filter_;
  Scalar travel_gain_;   // 1 − exp(−h/window) of the direction memory
  Scalar reversal_cos_;  // cos(reversal_angle)
  Direction direction_ = Direction::kAny;
  Vector travel_ = Vector::Zero();
  Scalar rest_time_ = 0;
  Scalar yaw_stage_ = 0;                            // the yaw-rate filter's first stage, relative to feedforward_
  Scalar feedforward_ = 0;                          // ω_ff at the last accepted step
  Scalar yaw_lead_ = 0;                             // the lag's lead in the last command's r
  Scalar reference_rate_ = 0;                       // ω_ref at the last accepted step
  Vector reference_acceleration_ = Vector::Zero();  // Ẍ_d at the last accepted step
  bool reference_acceleration_known_ = false;       // and that step was the one before this
  std::array<Command<Scalar>, ControllerConfig<Scalar>::kMaxInputDelay + 1> pipeline_{};
  int head_ = 0;
  SO2<Scalar> held_;
  bool anchored_ = true;
  bool stopped_ = false;
  Time last_time_ = std::numeric_limits<Time>::quiet_NaN();
};

using ControllerConfigd = ControllerConfig<double>;
using ControllerConfigf = ControllerConfig<float>;
using ControlOutputd = ControlOutput<double>;
using ControlOutputf = ControlOutput<float>;
using StepResultd = StepResult<double>;
using StepResultf = StepResult<float>;
using Controllerd = Controller<double>;
using Controllerf = Controller<float>;

}  // namespace unicycle
