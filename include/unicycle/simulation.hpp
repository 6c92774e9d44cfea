// The continuous closed loop of the paper (plant, estimator and tracker inside one ODE),
// integrated by fixed-step RK4 with steps aligned to the reference's breakpoints.
//
// State: (X, R, η, w). Derivative at (t, X, R, η, w):
//   δ̂, δ̂' from η and X;  (v, r) = tracker(X, R, ref(t), δ̂, δ̂');
//   (v', r') = what the drive delivers (the command itself for a nominal drive; from the lagged
//   wheel speeds w with a wheel lag);  δ = disturbance(v', R)
//   Ẋ = v' R e1 + δ,  Ṙ = R hat(r'),  η̇ = estimator(η, X, v R e1),  ẇ = (w_cmd(v, r) − w)/τ.
// The heading advances on the group (RK4 in the Lie algebra; SO(2) is abelian, so this is exact
// Munthe-Kaas). Inside a step the reference is evaluated on the segment that holds the step, so a
// corner of X_d falls on a step boundary and costs no O(h) error.
//
// The simulation composes the pieces and owns no control math.
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/estimator.hpp"
#include "unicycle/plant.hpp"
#include "unicycle/reference.hpp"
#include "unicycle/so2.hpp"
#include "unicycle/tracker.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace unicycle {

template <class Scalar>
struct SimulationConfig {
  TrackerGains<Scalar> tracker = TrackerGains<Scalar>::paper();
  EstimatorGains<Scalar> estimator = EstimatorGains<Scalar>::paper();
  Scalar minimum_speed = GeometricTracker<Scalar>::defaultMinimumSpeed();
  HeadingMode mode = HeadingMode::kBidirectional;
  Disturbance<Scalar> disturbance = Disturbance<Scalar>::none();
  Pose<Scalar> initial_pose;
  Vector2<Scalar> disturbance_prior = Vector2<Scalar>::Zero();
  Vector2<Scalar> rate_prior = Vector2<Scalar>::Zero();
  Scalar start_time = 0;
  Scalar duration = 1;
  Scalar step = Scalar(0.01);  ///< largest RK4 step [s]; steps shrink to land on breakpoints

  /// The paper's Section 4: its gains, X(0) = 0, θ(0) = 60° (R(0) as printed), δx = δy = 0.1.
  static SimulationConfig paper(Scalar duration) {
    SimulationConfig c;
    c.disturbance = Disturbance<Scalar>::paper();
    Matrix2<Scalar> r0;
    r0 << Scalar(0.5), Scalar(-0.8660), Scalar(0.8660), Scalar(0.5);
    c.initial_pose.heading = SO2<Scalar>::fromMatrix(r0, Scalar(1e-4));
    c.duration = duration;
    return c;
  }

  /// The first problem, or none.
  [[nodiscard]] Problem validate() const noexcept {
    return detail::Check()
        .add(tracker.validate())
        .add(estimator.validate())
        .positive("minimum_speed", minimum_speed)
        .atMost("minimum_speed", minimum_speed, kLargestMagnitude)
        .add(disturbance.validate())
        .add(initial_pose.validate("initial_pose"))
        .finite("disturbance_prior", disturbance_prior)
        .finite("rate_prior", rate_prior)
        .finite("start_time", start_time)
        .positive("duration", duration)
        .positive("step", step)
        .sampleCount("duration", duration, step)
        .problem();
  }
};

/// Time series of one run, one row per recorded instant (the step boundaries).
template <class Scalar>
struct SimulationLog {
  using Column = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  using Planar = Eigen::Matrix<Scalar, Eigen::Dynamic, 2, Eigen::RowMajor>;

  Column time;                                   ///< t
  Planar position;                               ///< X
  Column heading;                                ///< θ in (−π, π]
  Planar reference;                              ///< X_d
  Column attitude_error;                         ///< e_R
  Column speed;                                  ///< v
  Column yaw_rate;                               ///< r
  Planar disturbance;                            ///< δ (true)
  Planar estimate;                               ///< δ̂ = η1 + Γ1 X
  Eigen::Matrix<int, Eigen::Dynamic, 1> status;  ///< Status of the tracker, as int

  void resize(Eigen::Index n) {
    time.resize(n);
    position.resize(n, 2);
    heading.resize(n);
    reference.resize(n, 2);
    attitude_error.resize(n);
    speed.resize(n);
    yaw_rate.resize(n);
    disturbance.resize(n, 2);
    estimate.resize(n, 2);
    status.resize(n);
  }
  Eigen::Index size() const noexcept { return time.size(); }
};

template <class Scalar>
struct ClosedLoopState {
  Vector2<Scalar> position = Vector2<Scalar>::Zero();
  SO2<Scalar> heading;
  Vector4<Scalar> eta = Vector4<Scalar>::Zero();
  /// The wheels' surface speeds (left, right) when the drive has a lag; they start at rest.
  Vector2<Scalar> wheels = Vector2<Scalar>::Zero();
};

template <class Scalar_>
class ClosedLoopSimulation {
 public:
  using Scalar = Scalar_;
  using Vector = Vector2<Scalar>;
  using State = ClosedLoopState<Scalar>;
  using Config = SimulationConfig<Scalar>;
  using Log = SimulationLog<Scalar>;

  /// Everything the closed loop computes at one (t, state).
  struct Evaluation {
    TrackerOutput<Scalar> command;
    Vector disturbance;         ///< δ
    Vector estimate;            ///< δ̂
    Vector velocity;            ///< Ẋ
    Scalar yaw_rate = 0;        ///< the delivered r' (the command's r for a nominal drive)
    Vector wheel_rate;          ///< ẇ
    Vector4<Scalar> eta_rate;   ///< η̇
    Vector2<Scalar> reference;  ///< X_d
  };

  explicit ClosedLoopSimulation(const Config& config)
      : config_((detail::require(config.validate()), config)),
        tracker_(config.tracker, config.minimum_speed, config.mode),
        estimator_(config.estimator),
        plant_(config.disturbance) {}

  const Config& config() const noexcept { return config_; }
  const GeometricTracker<Scalar>& tracker() const noexcept { return tracker_; }
  const IIEstimator<Scalar>& estimator() const noexcept { return estimator_; }
  const Unicycle<Scalar>& plant() const noexcept { return plant_; }

  State initialState() const noexcept {
    State s;
    s.position = config_.initial_pose.position;
    s.heading = config_.initial_pose.heading;
    s.eta = estimator_.initialState(s.position, config_.disturbance_prior, config_.rate_prior);
    return s;
  }

  /// The closed loop's right-hand side at (t, state), the reference taken from `side`.
  template <class Ref>
  Evaluation evaluate(Scalar t, const State& s, const Ref& reference, Side side) const noexcept {
    Evaluation e;
    const ReferenceState<Scalar> ref = reference.evaluate(t, side);
    e.reference = ref.position;
    e.estimate = estimator_.disturbance(s.eta, s.position);
    e.command = tracker_.compute(s.position, s.heading, ref, e.estimate, estimator_.disturbanceRate(s.eta, s.position));
    const Vector commanded = e.command.speed * s.heading.forward();  // v R e1
    const Vector delivered = plant_.delivered(s.wheels, e.command.speed, e.command.yaw_rate);
    e.disturbance = plant_.disturbance()(delivered.x(), s.heading, t);
    e.velocity = delivered.x() * s.heading.forward() + e.disturbance;  // v' is v, bit for bit, for a nominal drive
    e.yaw_rate = delivered.y();
    e.wheel_rate = plant_.wheelRate(s.wheels, e.command.speed, e.command.yaw_rate);
    e.eta_rate = estimator_.derivative(s.eta, s.position, commanded);
    return e;
  }

  /// One RK4 step from t to t + h, with t and t + h inside one segment of the reference.
  template <class Ref>
  State step(Scalar t, Scalar h, const State& s, const Ref& reference) const noexcept {
    return step(t, h, s, reference, evaluate(t, s, reference, Side::kRight));
  }

  /// The same, given the first stage k1 = evaluate(t, s, reference, Side::kRight).
  template <class Ref>
  State step(Scalar t, Scalar h, const State& s, const Ref& reference, const Evaluation& k1) const noexcept {
    const Evaluation k2 = evaluate(t + h / 2, advance(s, k1, h / 2), reference, Side::kLeft);
    const Evaluation k3 = evaluate(t + h / 2, advance(s, k2, h / 2), reference, Side::kLeft);
    const Evaluation k4 = evaluate(t + h, advance(s, k3, h), reference, Side::kLeft);
    State next;
    next.position = s.position + h / 6 * (k1.velocity + 2 * k2.velocity + 2 * k3.velocity + k4.velocity);
    next.heading = s.heading.plus(h / 6 * (k1.yaw_rate + 2 * k2.yaw_rate + 2 * k3.yaw_rate + k4.yaw_rate));
    next.eta = s.eta + h / 6 * (k1.eta_rate + 2 * k2.eta_rate + 2 * k3.eta_rate + k4.eta_rate);
    next.wheels = s.wheels + h / 6 * (k1.wheel_rate + 2 * k2.wheel_rate + 2 * k3.wheel_rate + k4.wheel_rate);
    return next;
  }

  /// The step boundaries: [start, end] cut at the reference's breakpoints, each piece into
  /// equal steps no longer than config.step.
  template <class Ref>
  std::vector<Scalar> timeGrid(const Ref& reference) const {
    const Scalar t0 = config_.start_time, t1 = config_.start_time + config_.duration;
    const std::vector<Scalar> breakpoints = reference.breakpoints();
    std::vector<Scalar> cuts;
    cuts.reserve(breakpoints.size() + 2);
    cuts.push_back(t0);
    for (Scalar b : breakpoints)
      if (b > t0 && b < t1) cuts.push_back(b);
    cuts.push_back(t1);
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
    // A piece that is a whole number of steps long (to rounding) takes exactly that many.
    auto steps = [&](Scalar a, Scalar b) {
      return static_cast<long>(
          std::max<Scalar>(1, std::ceil((b - a) / config_.step * (1 - 64 * std::numeric_limits<Scalar>::epsilon()))));
    };
    std::size_t total = 1;
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) total += static_cast<std::size_t>(steps(cuts[i], cuts[i + 1]));
    std::vector<Scalar> grid;
    grid.reserve(total);
    grid.push_back(t0);
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
      const Scalar a = cuts[i], b = cuts[i + 1];
      const long n = steps(a, b);
      for (long j = 1; j < n; ++j) grid.push_back(a + (b - a) * Scalar(j) / Scalar(n));
      grid.push_back(b);
    }
    return grid;
  }

  /// Runs the whole closed loop, writing into `log` (resized once, before the first step).
  /// With a control, progress is reported and a cancellation honoured every RunControl::kChunk
  /// steps; returns false when cancelled (the log then holds the rows up to the stop).
  template <class Ref>
  bool run(const Ref& reference, Log& log, RunControl* control = nullptr) const {
    const std::vector<Scalar> grid = timeGrid(reference);
    log.resize(static_cast<Eigen::Index>(grid.size()));
    if (control) control->total = static_cast<long long>(grid.size());
    State s = initialState();
    for (std::size_t k = 0; k < grid.size(); ++k) {
      const bool last = k + 1 == grid.size();
      // The instant's evaluation is recorded and, from the right, is the next step's first stage.
      const Evaluation e = evaluate(grid[k], s, reference, last ? Side::kLeft : Side::kRight);
      record(log, static_cast<Eigen::Index>(k), grid[k], s, e);
      if (!last) s = step(grid[k], grid[k + 1] - grid[k], s, reference, e);
      if (control && !control->completed(static_cast<long long>(k))) return false;
    }
    if (control) control->finish(static_cast<long long>(grid.size()));
    return true;
  }
  template <class Ref>
  Log run(const Ref& reference) const {
    Log log;
    run(reference, log);
    return log;
  }

 private:
  static State advance(const State& s, const Evaluation& k, Scalar h) noexcept {
    State out;
    out.position = s.position + h * k.velocity;
    out.heading = s.heading.plus(h * k.yaw_rate);
    out.eta = s.eta + h * k.eta_rate;
    out.wheels = s.wheels + h * k.wheel_rate;
    return out;
  }

  static void record(Log& log, Eigen::Index k, Scalar t, const State& s, const Evaluation& e) noexcept {
    log.time(k) = t;
    log.position.row(k) = s.position.transpose();
    log.heading(k) = s.heading.angle();
    log.reference.row(k) = e.reference.transpose();
    log.attitude_error(k) = e.command.attitude_error;
    log.speed(k) = e.command.speed;
    log.yaw_rate(k) = e.command.yaw_rate;
    log.disturbance.row(k) = e.disturbance.transpose();
    log.estimate.row(k) = e.estimate.transpose();
    log.status(k) = static_cast<int>(e.command.status);
  }

  Config config_;
  GeometricTracker<Scalar> tracker_;
  IIEstimator<Scalar> estimator_;
  Unicycle<Scalar> plant_;
};

using SimulationConfigd = SimulationConfig<double>;
using SimulationConfigf = SimulationConfig<float>;
using ClosedLoopSimulationd = ClosedLoopSimulation<double>;
using ClosedLoopSimulationf = ClosedLoopSimulation<float>;

}  // namespace unicycle
