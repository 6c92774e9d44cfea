// The Controller's configuration: the law it runs, the gains of every law, the estimates, the
// limits, the period and the behaviours around the law (docs/ARCHITECTURE.md, "Controller").
#pragma once

#include "unicycle/baselines.hpp"
#include "unicycle/common.hpp"
#include "unicycle/estimates.hpp"
#include "unicycle/estimator.hpp"
#include "unicycle/limits.hpp"
#include "unicycle/ltv.hpp"
#include "unicycle/tracker.hpp"
#include "unicycle/yaw_rate_filter.hpp"

#include <string>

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

/// The settings of progress regulation (ControllerConfig::progress).
template <class Scalar>
struct ProgressRegulation {
  /// The largest rate of the reference's clock, catching up (controller/progress.hpp).
  static constexpr double kLargestRate = 4;

  /// On by default; ControllerConfig::paper() and off() track the caller's clock as it is.
  bool enabled = true;
  /// A robot found not following its commands (held still, blocked: it makes less than half
  /// the progress along the path they ask for) is waited for: the reference slows down beyond
  /// `tolerance` of along-track error and stops at twice it. Off by default: position noise, a
  /// drift against the robot or a lagging drive read as a stall in parts of the study.
  bool stall_detection = false;
  /// The along-track error [m] beyond which the reference slows down for a stalled robot.
  Scalar tolerance = Scalar(0.02);
  /// The largest speed [m/s] of the reference while it catches up; 0: 0.8 of the speed limit
  /// (twice the reference's own speed where the speed is not limited).
  Scalar catch_up_speed = Scalar(0);
  /// The largest rise of ρ per second [1/s]: the reference's added acceleration is its speed
  /// times this. ρ falls at once.
  Scalar catch_up_rate = Scalar(0.5);

  static ProgressRegulation off() {
    ProgressRegulation p;
    p.enabled = false;
    return p;
  }

  /// The first problem (the field, its bound, its value), or none.
  [[nodiscard]] Problem validate() const noexcept {
    return detail::Check()
        .positive("progress.tolerance", tolerance)
        .atMost("progress.tolerance", tolerance, kLargestMagnitude)
        .inRange("progress.catch_up_speed", catch_up_speed, 0.0, kLargestMagnitude, "m/s")
        .positive("progress.catch_up_rate", catch_up_rate)
        .atMost("progress.catch_up_rate", catch_up_rate, 100.0)
        .problem();
  }
};

/// The settings of traction monitoring (ControllerConfig::traction, controller/traction.hpp,
/// docs/real-robots.md "Traction"): the motion measured each period against the motion the
/// command in effect predicts, low-passed; a residual beyond a threshold is a
/// loss of traction, which holds the estimates and limits the yaw rate until it clears.
template <class Scalar>
struct TractionMonitoring {
  /// On by default; ControllerConfig::paper() runs without it.
  bool enabled = true;
  /// τ_t [s] of the low-pass on the residual: measurement noise n enters it as about n/τ_t, and
  /// a drive's lag τ (a step Δ of the command) as at most Δ τ/τ_t.
  Scalar filter_time = Scalar(1);
  /// Traction is lost when the low-passed translational residual exceeds speed_threshold plus
  /// speed_share of the commanded |v| [m/s] ...
  Scalar speed_threshold = Scalar(0.08);
  Scalar speed_share = Scalar(0.25);
  /// ... or the low-passed residual of the heading's rate exceeds yaw_rate_threshold plus
  /// yaw_rate_share of the commanded |r| [rad/s]. The shares leave room for a slip or a drive
  /// error in proportion to the command (the paper's slip, a wheel's radius).
  Scalar yaw_rate_threshold = Scalar(0.3);
  Scalar yaw_rate_share = Scalar(0.25);
  /// It is regained once both residuals have stayed below half their thresholds this long [s].
  Scalar clear_time = Scalar(0.5);
  /// The geometric law's |r| is kept within this while traction is lost [rad/s] (+∞: not
  /// limited): a slipping wheel that the law's steering spins grips no better.
  Scalar recovery_yaw_rate = Scalar(0.3);
  /// Once traction is regained the limit on |r| grows at this rate [rad/s²] until it no longer
  /// binds, so that the law takes over without a jump in the command.
  Scalar release_rate = Scalar(2);
  /// Lost this long [s] (+∞: never), the geometric law in the direction of travel may drive
  /// either way (the paper's (11)) until traction has been back for 2 s beyond clear_time or the
  /// robot is within stop_tolerance of the reference: a robot that cannot drive through backs
  /// out. The one-way modes stay one way.
  Scalar back_out_after = Scalar(3);

  static TractionMonitoring off() {
    TractionMonitoring t;
    t.enabled = false;
    return t;
  }

  /// The first problem (the field, its bound, its value), or none; the filter time at least
  /// the period.
  [[nodiscard]] Problem validate(Scalar period) const noexcept {
    return detail::Check()
        .inRange("traction.filter_time", filter_time, period, 10.0, "s")
        .inRange("traction.speed_threshold", speed_threshold, 1e-6, kLargestMagnitude, "m/s")
        .inRange("traction.yaw_rate_threshold", yaw_rate_threshold, 1e-6, kLargestMagnitude, "rad/s")
        .inRange("traction.speed_share", speed_share, 0.0, 1.0)
        .inRange("traction.yaw_rate_share", yaw_rate_share, 0.0, 1.0)
        .inRange("traction.clear_time", clear_time, 0.0, 100.0, "s")
        .that(recovery_yaw_rate > 0, "traction.recovery_yaw_rate", "must be > 0 (+∞: none)", recovery_yaw_rate)
        .inRange("traction.release_rate", release_rate, 1e-6, kLargestMagnitude, "rad/s²")
        .that(back_out_after > 0, "traction.back_out_after", "must be > 0 s (+∞: never)", back_out_after)
        .problem();
  }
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
  /// bias, a yaw-rate scale and the wheels' lag (EstimatorModel::robot(),
  /// extended_estimator.hpp); paper() estimates the paper's drift alone; EstimatorModel::off()
  /// nothing at all.
  EstimatorModel<Scalar> estimator_model = EstimatorModel<Scalar>::robot();
  CommandLimits<Scalar> limits;
  Scalar period = Scalar(0.01);  ///< h [s], 1e-3 ≤ h ≤ 0.1 (1000 Hz to 10 Hz)
  /// Stop and go: the robot is stopped when the reference moves slower than stop_speed [m/s]
  /// and the robot is within stop_tolerance [m] of it, and resumes beyond twice the tolerance
  /// (hysteresis); stopped, it holds its heading and drives along it only
  /// (docs/design-notes.md, "Stops").
  Scalar stop_speed = Scalar(0.01);
  Scalar stop_tolerance = Scalar(0.05);
  /// Which heading the law keeps. kDirectionOfTravel (the default) drives forwards unless the
  /// reference says backward, and reverses only where the reference does, never at a corner;
  /// the baselines get the same direction (docs/design-notes.md, "Direction of travel").
  /// kBidirectional is the paper's law (11).
  HeadingMode mode = HeadingMode::kDirectionOfTravel;
  /// The turn of Ẋ_d that reads as a reversal of the reference, in (π/2, π] [rad] (100°).
  Scalar reversal_angle = Scalar(1.7453292519943295);
  /// The time constant [s] of the memory of Ẋ_d's direction, in [period, 10]: a turn of more
  /// than reversal_angle within about this time is a reversal, a steady turn at any rate never.
  Scalar reversal_window = Scalar(0.5);
  /// A low-pass of this time constant [s] (0: none, at most 1) on the feedback part of the
  /// commanded yaw rate, r − ω_ff, ω_ff the rate at which the law heads with the robot on the
  /// reference, passed unfiltered (docs/design-notes.md, "The yaw-rate filter").
  Scalar yaw_rate_filter_time = Scalar(0.1);
  /// The yaw-rate filter's band B [rad/s], > 0 (∞: the linear filter): both stages are kept
  /// within B of the feedback part, so that of a larger change (a corner) all but B passes at once.
  Scalar yaw_rate_filter_band = Scalar(YawRateFilter<Scalar>::kDefaultBand);
  /// Samples between computing a command and its taking effect (0 to kMaxInputDelay). The
  /// estimator is fed the command that was in effect over each period.
  int input_delay = 0;
  /// |‖(cos, sin)‖ − 1| above which a measured heading is rejected, in (0, 0.5].
  Scalar heading_tolerance = Scalar(1e-3);
  /// The geometric law evaluated where its command acts, the middle of its hold input_delay
  /// periods on: the zero-order hold's error of order h becomes of order h². Off, the law sees
  /// the pose as measured; the baselines always do (docs/design-notes.md, "The prediction over
  /// the hold").
  bool predict_hold = true;
  /// step(t, ...) tracks the reference at a time of its own that waits for a robot behind it
  /// along its path and catches up within the limits (controller/progress.hpp,
  /// docs/concepts/progress.md); step() with a reference state tracks that state as given.
  ProgressRegulation<Scalar> progress;
  /// A loss of traction (a wheel spinning on a wet tile, a robot pushed or held) told from the
  /// residual of the motion the commands predict (controller/traction.hpp).
  TractionMonitoring<Scalar> traction;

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
    c.progress = ProgressRegulation<Scalar>::off();
    c.traction = TractionMonitoring<Scalar>::off();
    return c;
  }

  /// The first problem (the field, its bound, its value), or none. The constructors raise it.
  [[nodiscard]] Problem validate() const noexcept {
    detail::Check check;
    check.add(tracker.validate()).add(estimator.validate()).add(limits.validate());
#ifdef UNICYCLE_NO_BASELINES
    check.that(law == Law::kGeometric, "law",
               "must be kGeometric: the baselines are not built (UNICYCLE_NO_BASELINES)");
#else
    switch (law) {
      case Law::kGeometric:
        break;
      case Law::kKanayama:
        check.add(kanayama.validate());
        break;
      case Law::kSamson:
        check.add(samson.validate());
        break;
      case Law::kOffsetPoint:
        check.add(offset_point.validate());
        break;
      case Law::kDynamicFeedbackLinearization:
        check.add(dynamic_linearization.validate());
        break;
      case Law::kLtv:
        check.add(LtvUnicycleTracker<Scalar>::validate(ltv, period));
        break;
      default:
        check.that(false, "law",
                   "must be one of kGeometric, kKanayama, kSamson, kOffsetPoint, kDynamicFeedbackLinearization, kLtv");
    }
#endif
    const bool mode_known = mode == HeadingMode::kBidirectional || mode == HeadingMode::kForwardOnly ||
                            mode == HeadingMode::kBackwardOnly || mode == HeadingMode::kDirectionOfTravel;
    const bool reversal_ok =
        reversal_angle > Scalar(1.5707963267948966) && reversal_angle <= Scalar(3.1415926535897932);
    return check.inRange("period", period, 1e-3, 0.1, "s (1000 Hz to 10 Hz)")
        .add(estimator_model.validate(period))
        .add(progress.validate())
        .add(traction.validate(period))
        .positive("stop_speed", stop_speed)
        .positive("stop_tolerance", stop_tolerance)
        .positive("heading_tolerance", heading_tolerance)
        // At 1 or more, a heading of norm 0 would pass; beyond 0.5 the check no longer tells a
        // rotation from a matrix that is not one.
        .atMost("heading_tolerance", heading_tolerance, 0.5)
        .atMost("stop_speed", stop_speed, kLargestMagnitude)
        .atMost("stop_tolerance", stop_tolerance, kLargestMagnitude)
        .that(mode_known, "mode", "must be kBidirectional, kForwardOnly, kBackwardOnly or kDirectionOfTravel")
        .finite("reversal_angle", reversal_angle)
        .that(reversal_ok, "reversal_angle", "must be in (π/2, π] rad", reversal_angle)
        .inRange("reversal_window", reversal_window, double(period), 10, "s")
        .add(YawRateFilter<Scalar>::validateFilterTime(yaw_rate_filter_time))
        .add(YawRateFilter<Scalar>::validateBand(yaw_rate_filter_band))
        .inRange("input_delay", input_delay, 0, kMaxInputDelay, "samples")
        .problem();
  }
};

}  // namespace unicycle
