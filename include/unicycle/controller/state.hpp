// Everything the Controller remembers between periods, in one struct per owner: the Controller's
// own memory (ControllerMemory, one field per stage's state) and, with the estimators' states,
// the whole of it (ControllerState: what snapshot() returns and restore() takes).
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/controller/config.hpp"
#include "unicycle/estimator.hpp"
#include "unicycle/extended_estimator.hpp"
#include "unicycle/limits.hpp"
#include "unicycle/reference.hpp"
#include "unicycle/so2.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <string>

namespace unicycle {

/// Traction monitoring's state between periods (controller/traction.hpp): what each period
/// proposes and the commit takes.
template <class Scalar>
struct TractionState {
  Vector2<Scalar> residual = Vector2<Scalar>::Zero();  ///< low-passed translational residual, body frame [m/s]
  Scalar yaw_residual = 0;                             ///< low-passed residual of the heading's rate [rad/s]
  Vector2<Scalar> command = Vector2<Scalar>::Zero();   ///< the peaks of |v| [m/s] and |r| [rad/s] in effect, decaying
  bool lost = false;
  Scalar quiet_time = 0;  ///< how long both residuals have been below half their bounds [s]
  Scalar yaw_limit = std::numeric_limits<Scalar>::infinity();  ///< the bound on |r| (+∞: none)
  Scalar lost_time = 0;                                        ///< how long traction has been lost [s]
  bool both_ways = false;                                      ///< backing out: the geometric law drives either way
};

/// The Controller's own memory between periods. A fresh one (at(heading)) is a controller at
/// rest at that heading; forEachField lists every field with its name, once, for pickling and
/// for the checks of restore().
template <class Scalar>
struct ControllerMemory {
  static constexpr int kSlots = ControllerConfig<Scalar>::kMaxInputDelay + 1;

  // The delay line (controller/delay_line.hpp): pipeline[head] is in effect now.
  std::array<Command<Scalar>, kSlots> pipeline{};
  int head = 0;
  // Stop and go (controller/stop_and_go.hpp): the heading held at a stop, and whether stopped.
  SO2<Scalar> held;
  bool stopped = false;
  /// False after a fault: the next accepted pose re-anchors the estimator.
  bool anchored = true;
  /// Every estimate held (Controller::holdEstimates); it lasts through reset().
  bool estimates_held = false;
  /// The time of the last accepted step(t, ...); NaN before the first one.
  Time last_time = std::numeric_limits<Time>::quiet_NaN();
  // The law set (controller/law_set.hpp): the dynamic linearisation's compensator state.
  Scalar xi = 0;
  bool xi_started = false;
  // The direction of travel (controller/direction_of_travel.hpp).
  Direction direction = Direction::kAny;             ///< in force (kDirectionOfTravel)
  Vector2<Scalar> travel = Vector2<Scalar>::Zero();  ///< the remembered unit direction of Ẋ_d
  Scalar rest_time = 0;                              ///< how long the reference has been at rest [s]
  // The yaw feedforward and filter (controller/yaw_feedforward.hpp).
  Scalar yaw_feedforward = 0;   ///< ω_ff at the last accepted step
  Scalar yaw_filter_stage = 0;  ///< the filter's first stage, relative to yaw_feedforward
  Scalar yaw_lead = 0;          ///< the lag's lead τ̂ ω̇_ref in the last command's r (actuator_lag)
  Scalar reference_rate = 0;    ///< ω_ref, the reference's own direction rate, at the last step
  // The prediction over the hold (controller/hold_prediction.hpp): Ẍ_d at the last accepted step,
  // and whether that step was the one before this.
  Vector2<Scalar> reference_acceleration = Vector2<Scalar>::Zero();
  bool reference_acceleration_known = false;
  // Progress regulation (controller/progress.hpp): τ at the last accepted step(t, ...) (NaN
  // before the first), ρ over the period after it, and whether the reference's clock is paused.
  Time progress_time = std::numeric_limits<Time>::quiet_NaN();
  Scalar progress_rate = 1;
  bool paused = false;
  // Its stall detector: the position at the last accepted step (NaN before), and the low-passed
  // progress along Ẋ_d commanded and made [m/s].
  Vector2<Scalar> progress_position = Vector2<Scalar>::Constant(std::numeric_limits<Scalar>::quiet_NaN());
  Scalar progress_commanded = 0;
  Scalar progress_made = 0;
  bool progress_stalled = false;
  // Traction monitoring (controller/traction.hpp): the pose at the last accepted step (NaN
  // before) and the monitor's state.
  Vector2<Scalar> traction_position = Vector2<Scalar>::Constant(std::numeric_limits<Scalar>::quiet_NaN());
  SO2<Scalar> traction_heading;
  TractionState<Scalar> traction;

  /// A controller at rest at `heading`, holding the estimates if `estimates_held`.
  static ControllerMemory at(const SO2<Scalar>& heading, bool estimates_held) noexcept {
    ControllerMemory m;
    m.held = heading;
    m.estimates_held = estimates_held;
    return m;
  }

  /// Calls visit(name, field) for every field, in the order they are pickled.
  template <class Self, class Visit>
  static void forEachField(Self& m, Visit&& visit) {
    visit("pipeline", m.pipeline);
    visit("head", m.head);
    visit("held", m.held);
    visit("anchored", m.anchored);
    visit("stopped", m.stopped);
    visit("xi", m.xi);
    visit("xi_started", m.xi_started);
    visit("last_time", m.last_time);
    visit("estimates_held", m.estimates_held);
    visit("direction", m.direction);
    visit("travel", m.travel);
    visit("rest_time", m.rest_time);
    visit("yaw_feedforward", m.yaw_feedforward);
    visit("reference_acceleration", m.reference_acceleration);
    visit("reference_acceleration_known", m.reference_acceleration_known);
    visit("yaw_filter_stage", m.yaw_filter_stage);
    visit("yaw_lead", m.yaw_lead);
    visit("reference_rate", m.reference_rate);
    visit("progress_time", m.progress_time);
    visit("progress_rate", m.progress_rate);
    visit("paused", m.paused);
    visit("progress_position", m.progress_position);
    visit("progress_commanded", m.progress_commanded);
    visit("progress_made", m.progress_made);
    visit("progress_stalled", m.progress_stalled);
    visit("traction_position", m.traction_position);
    visit("traction_heading", m.traction_heading);
    visit("traction_residual", m.traction.residual);
    visit("traction_yaw_residual", m.traction.yaw_residual);
    visit("traction_command", m.traction.command);
    visit("traction_lost", m.traction.lost);
    visit("traction_quiet_time", m.traction.quiet_time);
    visit("traction_yaw_limit", m.traction.yaw_limit);
    visit("traction_lost_time", m.traction.lost_time);
    visit("traction_both_ways", m.traction.both_ways);
  }

  /// The first field a Controller with `input_delay` would refuse (a head outside the line, a
  /// non-finite value, a direction that is none), or none.
  [[nodiscard]] Problem validate(int input_delay) const noexcept {
    detail::Check check;
    check.inRange("head", head, 0, input_delay, "", "input_delay");
    for (const auto& c : pipeline) check.finite("pipeline", c.speed).finite("pipeline", c.yaw_rate);
    const auto finiteOrUnset = [](const Vector2<Scalar>& p) { return p.allFinite() || p.array().isNaN().all(); };
    return check.finite("held", held.matrix())
        .finite("xi", xi)
        .that(!std::isinf(last_time), "last_time", "must be finite, or NaN for no step yet")
        .that(direction == Direction::kAny || direction == Direction::kForward || direction == Direction::kBackward,
              "direction", "must be kAny, kForward or kBackward")
        .finite("travel", travel)
        .that(travel.squaredNorm() <= Scalar(1.0001), "travel", "must have norm at most 1")
        .finite("rest_time", rest_time)
        .atLeast("rest_time", rest_time, 0)
        .finite("yaw_feedforward", yaw_feedforward)
        .finite("yaw_filter_stage", yaw_filter_stage)
        .finite("yaw_lead", yaw_lead)
        .finite("reference_rate", reference_rate)
        .finite("reference_acceleration", reference_acceleration)
        .that(!std::isinf(progress_time), "progress_time", "must be finite, or NaN for no step yet")
        .that(progress_time <= last_time || std::isnan(progress_time), "progress_time", "must be at most last_time")
        .inRange("progress_rate", progress_rate, 0.0, ProgressRegulation<Scalar>::kLargestRate)
        .that(finiteOrUnset(progress_position), "progress_position", "must be finite, or NaN for no step yet")
        .finite("progress_commanded", progress_commanded)
        .finite("progress_made", progress_made)
        .that(finiteOrUnset(traction_position), "traction_position", "must be finite, or NaN for no step yet")
        .finite("traction_heading", traction_heading.matrix())
        .finite("traction_residual", traction.residual)
        .finite("traction_yaw_residual", traction.yaw_residual)
        .finite("traction_command", traction.command)
        .that(traction.command.minCoeff() >= 0, "traction_command", "must be ≥ 0")
        .inRange("traction_quiet_time", traction.quiet_time, 0.0, kLargestMagnitude, "s")
        .that(traction.yaw_limit > 0, "traction_yaw_limit", "must be > 0 (+∞: none)")
        .inRange("traction_lost_time", traction.lost_time, 0.0, kLargestMagnitude, "s")
        .problem();
  }
};

/// The whole state of a Controller: its memory and the states of both estimators (the paper's
/// and the one beyond it). Controller::snapshot() is a copy of it; restore() validates and takes it.
template <class Scalar>
struct ControllerState : ControllerMemory<Scalar> {
  typename SampledIIEstimator<Scalar>::Snapshot estimator;
  typename SampledExtendedEstimator<Scalar>::Snapshot extended;
};

}  // namespace unicycle
