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

  /// Throws std::invalid_argument naming the field and its bound.
  void validate() const {
    detail::requirePositive("progress.tolerance", tolerance);
    detail::requireAtMost("progress.tolerance", tolerance, kLargestMagnitude);
    detail::requireInRange("progress.catch_up_speed", catch_up_speed, 0.0, kLargestMagnitude, "m/s");
    detail::requirePositive("progress.catch_up_rate", catch_up_rate);
    detail::requireAtMost("progress.catch_up_rate", catch_up_rate, 100.0);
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
  /// bias and a yaw-rate scale (EstimatorModel::extended(), extended_estimator.hpp); paper()
  /// estimates the paper's drift alone; EstimatorModel::off() nothing at all.
  EstimatorModel<Scalar> estimator_model = EstimatorModel<Scalar>::extended();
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
    progress.validate();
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

}  // namespace unicycle
