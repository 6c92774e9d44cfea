// The direction of travel: the backward-only law, the Controller's default mode (forward unless
// the reference reverses or says backward, never a reversal at a corner), the baselines on a
// reference driven backwards, and the yaw-rate filter.
#include "support.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <random>

namespace unicycle::test {
namespace {

using Segment = PiecewisePolynomiald::Segment;

Segment segment(double start, double end, const Eigen::Vector2d& c0, const Eigen::Vector2d& c1) {
  Segment s{start, end, PiecewisePolynomiald::Coefficients::Zero()};
  s.coefficients.col(0) = c0;
  s.coefficients.col(1) = c1;
  return s;
}

/// Along x at 0.2 m/s for 10 s, then back at 0.2 m/s for 10 s (Ẋ_d turns by π at t = 10).
PiecewisePolynomiald backAndForth() {
  return PiecewisePolynomiald({segment(0, 10, {0, 0}, {0.2, 0}), segment(10, 20, {2, 0}, {-0.2, 0})}, AfterEnd::kHold);
}

/// The same two moves with a 4 s stop between them.
PiecewisePolynomiald thereStopAndBack() {
  return PiecewisePolynomiald(
      {segment(0, 10, {0, 0}, {0.2, 0}), segment(10, 14, {2, 0}, {0, 0}), segment(14, 24, {2, 0}, {-0.2, 0})},
      AfterEnd::kHold);
}

/// The closed loop on the exact plant, step by step, for a reference state that may carry a
/// direction: returns the commanded speeds and the last pose.
struct LoopRun {
  std::vector<double> speed;
  std::vector<double> yaw_rate;
  std::vector<Direction> direction;
  std::vector<double> heading;  // the plant's heading angle after each step
  std::vector<double> error;    // the position error after each step
  Pose<double> pose;
  double final_error = 0;
};

template <class Ref>
LoopRun closedLoop(const ControllerConfigd& config, const Ref& reference, double duration, const Pose<double>& start,
                   Direction said = Direction::kAny, const Disturbanced& disturbance = Disturbanced::none()) {
  Controllerd controller(config);
  controller.reset(start.position, start.heading);
  const Unicycled plant(disturbance);
  LoopRun run;
  run.pose = start;
  const int n = static_cast<int>(std::lround(duration / config.period));
  for (int k = 0; k < n; ++k) {
    const double t = k * config.period;
    ReferenceState<double> ref = reference.evaluate(t, Side::kRight);
    ref.direction = said;
    const auto out = controller.command(run.pose.position, run.pose.heading, ref);
    EXPECT_FALSE(isFault(out.status)) << t;
    run.speed.push_back(out.command.speed);
    run.yaw_rate.push_back(out.command.yaw_rate);
    run.direction.push_back(controller.direction());
    run.pose = plant.exactStep(run.pose, out.command.speed, out.command.yaw_rate, config.period, t);
    run.heading.push_back(run.pose.heading.log());
    run.error.push_back((run.pose.position - reference.evaluate((k + 1) * config.period).position).norm());
  }
  run.final_error = (run.pose.position - reference.evaluate(n * config.period).position).norm();
  return run;
}

Pose<double> poseAt(double x, double y, double theta) {
  Pose<double> p;
  p.position = {x, y};
  p.heading = SO2d(theta);
  return p;
}

}  // namespace

// The backward-only law is the forward-only law of the robot turned half a turn: v ≤ 0, the
// heading error measured from the turned heading has the forward-only law's feedback (the
// paper's up to its peak at 65.9°, then the peak), and the estimates beyond the paper's are
// turned with it (δ̂ = δ̂_w + |v| R ĉ and the yaw bias b̂0 + b̂1 v act on the robot as it is, not
// as it is turned).
TEST(Direction, BackwardOnlyIsTheForwardLawOfTheTurnedRobot) {
  const GeometricTrackerd backward(TrackerGainsd::paper(), 1e-8, HeadingMode::kBackwardOnly);
  Random rng(31);
  for (int i = 0; i < randomCases(500); ++i) {
    ReferenceState<double> ref;
    ref.position = rng.vector(-1, 1);
    ref.velocity = rng.vector(-0.5, 0.5);
    ref.acceleration = rng.vector(-0.2, 0.2);
    const Eigen::Vector2d x = rng.vector(-1, 1);
    const SO2d heading(rng.uniform(-M_PI, M_PI));
    const auto out = backward.compute(x, heading, ref, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
    ASSERT_EQ(out.status, Status::kOk);
    EXPECT_LE(out.speed, 0.0);
    // θ̃ of the turned robot, from −R_d to −R: the same as from R_d to R.
    const double turned_error = heading.minus(out.desired_heading);
    const double c = std::cos(turned_error), sn = std::sin(turned_error);
    EXPECT_NEAR(out.yaw_rate - out.desired_yaw_rate,
                c * c >= 1.0 / 6 && c > 0 ? -2.5 * c * sn / (1 + 4 * c * c) : (sn >= 0 ? -2.5 : 2.5) * std::sqrt(0.05),
                1e-9);
    // R_d is the robot's own desired heading: against u.
    EXPECT_NEAR(out.desired_heading.forward().dot(out.u.normalized()), -1.0, 1e-12);
    EXPECT_NEAR(out.speed, std::min(0.0, out.u.dot(heading.forward())), 1e-12);

    DisturbanceEstimate<double> e;
    e.drift = rng.vector(-0.05, 0.05);
    e.drift_rate = rng.vector(-0.01, 0.01);
    e.body_slip = rng.vector(-0.2, 0.2);
    e.yaw_bias = rng.uniform(-0.1, 0.1);
    e.yaw_bias_per_speed = rng.uniform(-0.3, 0.3);
    e.yaw_scale = rng.uniform(-0.2, 0.2);
    const auto ext =
        backward.compute(detail::CheckedInputs{}, x, heading, ref, e, heading, HeadingHold::kWhenDegenerate);
    ASSERT_EQ(ext.status, Status::kOk);
    EXPECT_LE(ext.speed, 0.0);
    const Eigen::Vector2d u0 = -0.7 * (x - ref.position) - e.drift + ref.velocity;
    // u = u0 − |v| R ĉ, and v = uᵀ R e1 where v < 0 (eq. 3 with the slip the robot has)
    EXPECT_LT((ext.u - (u0 - std::abs(ext.speed) * (heading * e.body_slip))).norm(), 1e-12);
    if (ext.speed < 0) {
      EXPECT_NEAR(ext.u.dot(heading.forward()), ext.speed, 1e-12);
    }
    // (1 + ŝ) r + b̂0 + b̂1 v is the heading's rate the law asks for, r_d − feedback
    EXPECT_NEAR(e.turnRate(ext.speed, ext.yaw_rate),
                ext.desired_yaw_rate - backward.headingFeedback(ext.trace, ext.attitude_error), 1e-12);
  }
  EXPECT_THROW(GeometricTrackerd(TrackerGainsd::paper(), 1e-8, HeadingMode::kDirectionOfTravel), std::invalid_argument);
}

// The default never drives backwards at a corner: on the paper's square, from the paper's start
// and with the paper's slip, v ≥ 0 at every sample and the direction stays forward.
TEST(Direction, TheDefaultNeverReversesAtTheSquaresCorners) {
  ControllerConfigd config;
  ASSERT_EQ(config.mode, HeadingMode::kDirectionOfTravel);
  const LoopRun run = closedLoop(config, references::square<double>(), 120, poseAt(0, 0, M_PI / 3), Direction::kAny,
                                 Disturbanced::paper());
  for (std::size_t k = 0; k < run.speed.size(); ++k) {
    ASSERT_GE(run.speed[k], 0.0) << k;
    ASSERT_NE(run.direction[k], Direction::kBackward) << k;
  }
  // The paper's law reverses at the first corner from the same start.
  const LoopRun paper = closedLoop(ControllerConfigd::paper(), references::square<double>(), 120,
                                   poseAt(0, 0, M_PI / 3), Direction::kAny, Disturbanced::paper());
  EXPECT_LT(*std::min_element(paper.speed.begin(), paper.speed.end()), -0.1);
  EXPECT_LT(run.final_error, 0.05);
}

// A reference that turns back on itself is driven backwards after the turn, and the error
// converges on both legs.
TEST(Direction, AReversalOfTheReferenceIsDrivenBackwards) {
  const ControllerConfigd config;
  const LoopRun run = closedLoop(config, backAndForth(), 20, poseAt(0, 0.1, 0));
  const int per_second = static_cast<int>(std::lround(1 / config.period));
  for (int k = 0; k < 10 * per_second; ++k) {
    ASSERT_GE(run.speed[k], 0.0) << k;
    ASSERT_EQ(run.direction[k], Direction::kForward) << k;
  }
  for (int k = 10 * per_second; k < 20 * per_second; ++k) {
    ASSERT_LE(run.speed[k], 0.0) << k;
    ASSERT_EQ(run.direction[k], Direction::kBackward) << k;
  }
  EXPECT_LT(run.final_error, 0.01);
  EXPECT_NEAR(std::cos(run.pose.heading.log()), 1.0, 1e-3);  // still facing +x: it never turned
}

// A reference that slows through rest and comes back (x = 0.4 t − 0.04 t², at rest at t = 5 s
// for a moment shorter than the reversal window) is driven backwards after it without a turn:
// the robot is not turned towards the move away, which is the reversal.
TEST(Direction, AReferenceThatPassesThroughRestIsReversedWithoutATurn) {
  Segment s{0, 10, PiecewisePolynomiald::Coefficients::Zero()};
  s.coefficients(0, 1) = 0.4;
  s.coefficients(0, 2) = -0.04;
  const ControllerConfigd config;
  const LoopRun run = closedLoop(config, PiecewisePolynomiald({s}, AfterEnd::kHold), 10, poseAt(0, 0, 0));
  for (std::size_t k = 0; k < run.speed.size(); ++k) {
    if (k * config.period > 5.5) {
      ASSERT_LE(run.speed[k], 0.0) << k;
      ASSERT_EQ(run.direction[k], Direction::kBackward) << k;
    }
    ASSERT_LT(std::abs(run.heading[k]), 1e-3) << k;
  }
  EXPECT_LT(run.final_error, 1e-3);
}

/// x = sin(πt/10), y = 0: through rest for an instant at t = 5, 15, 25, 35, reversing there.
struct Swing {
  ReferenceState<double> evaluate(double t, Side = Side::kRight) const {
    const double w = M_PI / 10;
    ReferenceState<double> r;
    r.position = {std::sin(w * t), 0};
    r.velocity = {w * std::cos(w * t), 0};
    r.acceleration = {-w * w * std::sin(w * t), 0};
    return r;
  }
};

// Against a drift across the motion (0.02 m/s, estimated), the law's u ≈ Ẋ_d − δ̂ turns by half
// a turn each time Ẋ_d passes through rest, and a robot without limits follows it: it faces the
// new motion less the drift at the reversal, keeps its direction (forwards throughout) and goes
// on turning; the error stays below 14 mm. Flipped at each reversal as without a drift, it
// turned back in place while the drift carried it off: 52 mm. With a yaw-rate limit of 1 rad/s
// the turn (which peaks at |Ẍ_d|/|δ_⊥| = 4.9 rad/s) cannot be followed, and the robot takes the
// way it faces along Ẋ_d alone: the direction flips at each reversal.
TEST(Direction, AgainstADriftAReversalThroughRestIsFollowedWhereTheLimitsAllow) {
  const Disturbanced drift = Disturbanced::constant(Eigen::Vector2d(0, 0.02));
  const ControllerConfigd free;
  const LoopRun run = closedLoop(free, Swing{}, 40, poseAt(0, 0, 0), Direction::kAny, drift);
  const int per_second = static_cast<int>(std::lround(1 / free.period));
  double worst = 0;
  for (std::size_t k = 10 * per_second; k < run.speed.size(); ++k) {
    ASSERT_EQ(run.direction[k], Direction::kForward) << k;
    worst = std::max(worst, run.error[k]);
  }
  EXPECT_LT(worst, 0.02);  // flipped at each reversal: 0.052
  ControllerConfigd limited;
  limited.limits.max_yaw_rate = 1;
  const LoopRun slow = closedLoop(limited, Swing{}, 40, poseAt(0, 0, 0), Direction::kAny, drift);
  for (const double t : {17.0, 37.0}) EXPECT_EQ(slow.direction[t * per_second], Direction::kForward) << t;
  for (const double t : {7.0, 27.0}) EXPECT_EQ(slow.direction[t * per_second], Direction::kBackward) << t;
}

// A drift along the motion below stop_speed (5 mm/s, estimated): each time the reference slows
// through rest its Ẋ_d falls below the drift before it reverses, and Ẋ_d − δ̂ points backwards
// while the robot is, for the stop's test, at rest. The robot keeps the heading it stopped with
// and drives the reversal backwards: only a reference that sets off is turned towards. Aimed at
// Ẋ_d − δ̂ there, it turned by up to half a turn at each reversal (a yaw rate of 3 rad/s).
TEST(Direction, ComingToRestAgainstASmallDriftTheRobotDoesNotTurn) {
  const Disturbanced drift = Disturbanced::constant(Eigen::Vector2d(0.005, 0));
  const ControllerConfigd config;
  const LoopRun run = closedLoop(config, Swing{}, 40, poseAt(0, 0, 0), Direction::kAny, drift);
  const int per_second = static_cast<int>(std::lround(1 / config.period));
  double turn = 0, rate = 0, worst = 0;
  for (std::size_t k = 10 * per_second; k < run.speed.size(); ++k) {
    turn = std::max(turn, std::abs(run.heading[k]));
    rate = std::max(rate, std::abs(run.yaw_rate[k]));
    worst = std::max(worst, run.error[k]);
  }
  EXPECT_LT(turn, 0.01);
  EXPECT_LT(rate, 0.05);
  EXPECT_LT(worst, 0.005);
  for (const double t : {7.0, 27.0}) EXPECT_EQ(run.direction[t * per_second], Direction::kBackward) << t;
}

// Setting off from rest with a drift estimate below stop_speed (5 mm/s across the move, from the
// prior): the robot is aimed along Ẋ_d, not along Ẋ_d − δ̂, which while Ẋ_d is a fraction of a
// millimetre per second points almost along −δ̂, a quarter turn off.
TEST(Direction, SettingOffAgainstASmallDriftEstimateTheRobotIsNotTurnedAside) {
  const auto reference = references::restToRest<double>({{0, 0}, {2, 0}}, {10});
  const ControllerConfigd config;
  Controllerd controller(config);
  const Unicycled plant;
  Posed pose;
  controller.reset(pose.position, pose.heading, Eigen::Vector2d(0, 0.005));
  double turn = 0;
  int stopped = 0;
  for (int k = 0; k < 100; ++k) {  // the first second: the reference below stop_speed for half of it
    const auto out = controller.command(k * config.period, pose.position, pose.heading, reference);
    ASSERT_FALSE(isFault(out.status));
    pose = plant.exactStep(pose, out.command.speed, out.command.yaw_rate, config.period);
    if (!controller.stopped()) continue;  // beyond, the law's own R_d heads against the estimate
    turn = std::max(turn, std::abs(pose.heading.angle()));
    ++stopped;
  }
  EXPECT_GT(stopped, 40);
  // aimed at Ẋ_d − δ̂ it turned towards −δ̂, by 0.77 rad; what is left is the angle the aim
  // takes for the body slip estimated meanwhile, atan(ĉ_y / (1 + ĉ_x)) (7e-6 rad)
  EXPECT_LT(turn, 1e-4);
}

// Setting off slowly with a body slip estimated, the robot heads so that it moves along Ẋ_d:
// R (e1 + ĉ) ∥ Ẋ_d, so with ĉ = (0, 0.1) (the paper's slip) R_d is Ẋ_d's direction turned by
// −atan(0.1), and backwards R (−e1 + ĉ) ∥ Ẋ_d. Heading along Ẋ_d itself, the slip carried the
// robot sideways by a tenth of its speed: stop and go with the paper's slip at equal bandwidth
// kept 0.307 mm, 0.0407 mm now.
TEST(Direction, SettingOffSlowlyTheRobotHeadsAgainstTheEstimatedBodySlip) {
  for (const double sign : {1.0, -1.0}) {
    ControllerConfigd config;
    Controllerd controller(config);
    const SO2d start(sign > 0 ? 0.0 : M_PI);
    controller.reset(Eigen::Vector2d::Zero(), start);
    auto snapshot = controller.snapshot();
    snapshot.extended.body_slip = Eigen::Vector2d(0, 0.1);
    controller.restore(snapshot);
    ReferenceState<double> ref{Eigen::Vector2d::Zero(), Eigen::Vector2d(0.015, 0), Eigen::Vector2d(0.1, 0)};
    if (sign < 0) ref.direction = Direction::kBackward;
    const auto out = controller.step(Eigen::Vector2d::Zero(), start, ref);
    ASSERT_FALSE(isFault(out.status));
    const double expected = std::atan2(0.0, 1.0) - std::atan2(0.1, sign);  // dir(Ẋ_d) − dir(sign e1 + ĉ)
    EXPECT_NEAR(out.tracker.desired_heading.minus(SO2d(expected)), 0.0, 1e-3) << sign;
    EXPECT_GT(std::abs(out.tracker.desired_heading.minus(SO2d(sign > 0 ? 0.0 : M_PI))), 0.09) << sign;
  }
}

// Far from the reference when it reverses (0.3 s after it sets off 0.5 m to the robot's side, the
// robot facing it), the robot drives on towards it the way it faces: u = Ẋ_d − K_P e points at the
// reference more than along its new motion. Flipped as a converged robot is, it would stand and
// turn its back towards u while the reference ran off.
TEST(Direction, FarFromTheReferenceAtAReversalTheRobotDrivesOnTowardsIt) {
  const PiecewisePolynomiald reference({segment(0, 0.3, {0, 0}, {0.2, 0}), segment(0.3, 20, {0.06, 0}, {-0.2, 0})},
                                       AfterEnd::kHold);
  const ControllerConfigd config;
  const LoopRun run = closedLoop(config, reference, 20, poseAt(0, 0.5, -M_PI / 2));
  const int per_second = static_cast<int>(std::lround(1 / config.period));
  double slowest = 1;
  for (int k = 0; k < 20 * per_second; ++k) {
    ASSERT_EQ(run.direction[k], Direction::kForward) << k;
    if (k > per_second / 5 && k < 2 * per_second) slowest = std::min(slowest, run.speed[k]);
  }
  EXPECT_GT(slowest, 0.05);
  EXPECT_LT(run.final_error, 0.01);
}

// Setting off slowly (the reference slower than twice stop_speed and accelerating through that
// band), the robot heads along Ẋ_d, whatever the position error: u/‖u‖ is there mostly the
// position's noise. Faster, the law's own R_d = u/‖u‖ turns it towards the reference (1 cm to
// its left at 0.05 m/s: about −0.2 rad). A reference that crawls at 0.015 m/s (not setting off)
// keeps the law's own R_d, and the sideways centimetre converges.
TEST(Direction, SettingOffSlowlyTheRobotHeadsAlongTheReference) {
  const ControllerConfigd config;
  Segment s{0, 60, PiecewisePolynomiald::Coefficients::Zero()};
  s.coefficients(0, 2) = 0.05;  // x = 0.05 t²: v = 0.1 t, 0.015 m/s at 0.15 s, 0.05 m/s at 0.5 s
  const PiecewisePolynomiald setting_off({s}, AfterEnd::kHold);
  for (const double t : {0.15, 0.5}) {
    Controllerd controller(config);
    const ReferenceState<double> ref = setting_off.evaluate(t);
    controller.reset(ref.position + Eigen::Vector2d(0, 0.01), SO2d(0));
    const auto out = controller.step(ref.position + Eigen::Vector2d(0, 0.01), SO2d(0), ref);
    EXPECT_EQ(out.status, Status::kOk) << t;
    EXPECT_GT(out.command.speed, 0) << t;
    if (ref.velocity.norm() < 2 * config.stop_speed)
      EXPECT_NEAR(out.tracker.desired_heading.log(), 0, 1e-12);
    else
      EXPECT_LT(out.tracker.desired_heading.log(), -0.15);
  }
  const auto crawl = references::line<double>(Eigen::Vector2d::Zero(), Eigen::Vector2d(0.015, 0), 120);
  const LoopRun run = closedLoop(config, crawl, 60, poseAt(0, 0.01, 0));
  EXPECT_LT(run.final_error, 1e-3);
}

// A stop longer than the reversal window ends the direction: the next move is driven forwards,
// the robot turning round at the stop. At the stop (10 s to 14 s) it holds its position both
// ways along its heading, backing no faster than stop_speed.
TEST(Direction, AfterAStopTheNextMoveIsDrivenForwards) {
  const ControllerConfigd config;
  const LoopRun run = closedLoop(config, thereStopAndBack(), 22, poseAt(0, 0.1, 0));
  for (std::size_t k = 0; k < run.speed.size(); ++k) {
    const double t = k * config.period;
    ASSERT_GE(run.speed[k], t >= 10 && t < 14 ? -config.stop_speed : 0.0) << k;
  }
  EXPECT_EQ(run.direction.back(), Direction::kForward);
  EXPECT_LT(run.final_error, 0.05);
  EXPECT_LT(std::cos(run.pose.heading.log()), -0.9);  // it turned round to drive back
}

// A stop under measurement noise: the position is held both ways along the held heading, so
// zero-mean noise leaves the robot where it stopped. The forward-only mode, which clamps
// v = max(uᵀ R e1, 0) there too, is ratcheted forwards by the same noise, past the stop, where
// it cannot come back.
TEST(Direction, AStopUnderNoiseHoldsItsPosition) {
  PortableNoise noise(7, 0.005);  // 5 mm, the same numbers on every platform
  const PiecewisePolynomiald reference({segment(0, 5, {0, 0}, {0.2, 0}), segment(5, 30, {1, 0}, {0, 0})},
                                       AfterEnd::kHold);
  double held = 0, ratcheted = 0, backing = 0;
  for (const HeadingMode mode : {HeadingMode::kDirectionOfTravel, HeadingMode::kForwardOnly}) {
    ControllerConfigd config;
    config.mode = mode;
    Controllerd controller(config);
    controller.reset({0, 0}, SO2d(0));
    const Unicycled plant(Disturbanced::none());
    Pose<double> pose = poseAt(0, 0, 0);
    noise.seed(7);
    double worst = 0;
    for (int k = 0; k < 3000; ++k) {
      const double t = k * config.period;
      const Eigen::Vector2d measured = pose.position + Eigen::Vector2d(noise(), noise());
      const auto out = controller.command(measured, pose.heading, reference.evaluate(t, Side::kRight));
      ASSERT_FALSE(isFault(out.status)) << t;
      if (mode == HeadingMode::kDirectionOfTravel) backing = std::min(backing, out.command.speed);
      pose = plant.exactStep(pose, out.command.speed, out.command.yaw_rate, config.period, t);
      if (t >= 20) worst = std::max(worst, (pose.position - Eigen::Vector2d(1, 0)).norm());
    }
    (mode == HeadingMode::kDirectionOfTravel ? held : ratcheted) = worst;
  }
  EXPECT_LT(held, 0.0015);      // within 1.5 mm of the stop over its last 10 s under 5 mm noise
  EXPECT_GT(ratcheted, 0.004);  // one way only: more than 4 mm past it
  EXPECT_GE(backing, -ControllerConfigd().stop_speed);
  EXPECT_LT(backing, 0.0);  // it did back, to hold the position
}

// A reference that says backward is driven backwards by every law, from the start and to
// convergence; the baselines take the reference heading against Ẋ_d.
TEST(Direction, EveryLawDrivesAReferenceThatSaysBackwardBackwards) {
  const auto line = references::line<double>(Eigen::Vector2d::Zero(), Eigen::Vector2d(0.3, 0.0), 60);
  for (Law law :
       {Law::kGeometric, Law::kKanayama, Law::kSamson, Law::kOffsetPoint, Law::kDynamicFeedbackLinearization}) {
    ControllerConfigd config;
    config.law = law;
    const LoopRun run = closedLoop(config, line, 40, poseAt(-0.1, 0.2, M_PI + 0.2), Direction::kBackward);
    int forwards = 0;
    for (double v : run.speed) forwards += v > 1e-9;
    EXPECT_EQ(forwards, 0) << static_cast<int>(law);
    // The offset point tracks the reference with a point b = 0.2 m behind the axle.
    EXPECT_LT(run.final_error, law == Law::kOffsetPoint ? 0.2 + 0.02 : 0.02) << static_cast<int>(law);
    EXPECT_LT(std::cos(run.pose.heading.log()), -0.99) << static_cast<int>(law);  // facing against Ẋ_d
    EXPECT_EQ(run.direction.back(), Direction::kBackward);
  }
}

// The yaw-rate filter passes a constant r unchanged: on a line under a constant drift the error
// goes to zero as it does without the filter; on the circle, where the drift turns in the robot's
// frame and r with it, too, since the drift's share of r is in the filter's feedforward; under
// measurement noise it cuts the sample-to-sample change of r severalfold.
TEST(Direction, TheYawRateFilterKeepsAConstantDriftRemovedAndCutsTheNoise) {
  const Circled circle(Eigen::Vector2d::Zero(), 1.5, 0.2);
  const auto line = references::line<double>(Eigen::Vector2d::Zero(), Eigen::Vector2d(0.3, 0.1), 100);
  auto jitter_and_error = [&](const auto& reference, double filter_time, double noise) {
    SampledSimulationConfigd config;
    config.controller.yaw_rate_filter_time = filter_time;
    config.disturbance = Disturbanced::constant(Eigen::Vector2d(0.03, -0.02));
    config.initial_pose.position = reference.evaluate(0).position + Eigen::Vector2d(0.05, -0.05);
    config.initial_pose.heading = SO2d(0.5);
    config.duration = 80;
    config.position_noise = noise;
    config.heading_noise = noise * 2;
    const auto log = SampledSimulationd(config).run(reference);
    double change = 0, error = 0;
    int n = 0;
    for (Eigen::Index k = 1; k < log.size(); ++k) {
      if (log.time(k) < 60) continue;
      change += std::pow(log.yaw_rate(k) - log.yaw_rate(k - 1), 2);
      error = std::max(error, (log.position.row(k) - log.reference.row(k)).norm());
      ++n;
    }
    return std::make_pair(std::sqrt(change / n), error);
  };
  const double filtered_line = jitter_and_error(line, 0.1, 0.0).second;
  const double unfiltered_line = jitter_and_error(line, 0.0, 0.0).second;
  EXPECT_LT(unfiltered_line, 1e-5);  // converging exponentially, filter or not
  EXPECT_NEAR(filtered_line, unfiltered_line, 0.05 * unfiltered_line);
  const double filtered_circle = jitter_and_error(circle, 0.1, 0.0).second;
  const double unfiltered_circle = jitter_and_error(circle, 0.0, 0.0).second;
  EXPECT_LT(unfiltered_circle, 1e-4);
  // On the circle too: the feedforward is the rate of Ẋ_d − δ̂_w, so the drift's share of the
  // turns is not lagged (with ω_r of Ẋ_d alone as the feedforward the filter lagged it).
  EXPECT_NEAR(filtered_circle, unfiltered_circle, 0.05 * unfiltered_circle);
  const double noisy = jitter_and_error(circle, 0.0, 0.005).first;
  const double filtered = jitter_and_error(circle, 0.1, 0.005).first;
  EXPECT_LT(filtered, noisy / 5) << noisy << " " << filtered;
}

// The filter's two stages against their closed forms: from rest, a step x of the feedback part
// gives x (1 − a^k (1 + g k)) after k periods (a = 1 − g), and a ramp is followed 2a/g periods
// late (τ − h + h²/(3τ)). One stage, or stages not in series, give neither.
TEST(Direction, TheYawRateFilterIsTwoStagesOfHalfItsTime) {
  const double h = 0.01, tau = 0.1;
  const YawRateFilterd filter(tau, h);
  ASSERT_TRUE(filter.enabled());
  const double g = -std::expm1(-2 * h / tau), a = 1 - g;
  EXPECT_DOUBLE_EQ(filter.gain(), g);
  double y = 0, stage = 0;
  for (int k = 1; k <= 60; ++k) {
    double next = 0;
    y = filter.apply(0.3, y, stage, next);
    stage = next;
    EXPECT_NEAR(y, 0.3 * (1 - std::pow(a, k) * (1 + g * k)), 1e-15) << k;
  }
  y = stage = 0;
  for (int k = 1; k <= 2000; ++k) {  // x_k = k h: settled, y = x less 2a/g periods
    double next = 0;
    y = filter.apply(k * h, y, stage, next);
    stage = next;
  }
  EXPECT_NEAR((2000 * h - y) / h, 2 * a / g, 1e-9);
  EXPECT_NEAR(2 * a / g * h, tau - h + h * h / (3 * tau), 1e-4 * h);  // 1/(e^x − 1) = 1/x − 1/2 + x/12 − …
  // τ = 0: r passes unchanged
  const YawRateFilterd none(0, h);
  EXPECT_FALSE(none.enabled());
  double next = 0;
  EXPECT_EQ(none.apply(0.7, -0.2, 0.1, next), 0.7);
  EXPECT_THROW(YawRateFilterd(1.5, h), std::invalid_argument);
  EXPECT_THROW(YawRateFilterd(0.1, 0), std::invalid_argument);
}

// The band: of a step x larger than B from rest, x − B passes at once and the last B follows the
// two stages' step response, y_k = x − B + B (1 − a^(k−1) (1 + g (k − 1))); an input that stays
// within B of the stages (noise of 0.2 around a slow sine) meets the linear filter bit for bit;
// the output is never more than B from the input. B must be > 0 (∞ is the linear filter).
TEST(Direction, TheYawRateFiltersBandPassesAllButItAtOnce) {
  const double h = 0.01, tau = 0.1, band = 1;
  const YawRateFilterd filter(tau, h, band), linear(tau, h, std::numeric_limits<double>::infinity());
  EXPECT_EQ(YawRateFilterd(tau, h).band(), band);  // the Controller's default
  const double g = filter.gain(), a = 1 - g, x = 2.5;
  double y = 0, stage = 0;
  for (int k = 1; k <= 60; ++k) {
    double next = 0;
    y = filter.apply(x, y, stage, next);
    stage = next;
    EXPECT_NEAR(y, x - band + band * (1 - std::pow(a, k - 1) * (1 + g * (k - 1))), 1e-15) << k;
  }
  std::mt19937 random(5);
  std::uniform_real_distribution<double> noise(-0.2, 0.2);
  double yb = 0, sb = 0, yl = 0, sl = 0, widest = 0;
  for (int k = 0; k < 2000; ++k) {
    const double input = 0.5 * std::sin(0.01 * k) + noise(random);
    double nb = 0, nl = 0;
    yb = filter.apply(input, yb, sb, nb);
    yl = linear.apply(input, yl, sl, nl);
    sb = nb;
    sl = nl;
    ASSERT_EQ(yb, yl) << k;
  }
  yb = sb = 0;
  for (int k = 0; k < 2000; ++k) {  // steps of up to 6 rad/s every 0.3 s
    const double input = (k / 30 % 2 ? 3.0 : -3.0) * std::sin(0.1 * k) + noise(random);
    double nb = 0;
    yb = filter.apply(input, yb, sb, nb);
    sb = nb;
    widest = std::max(widest, std::abs(yb - input));
  }
  EXPECT_LE(widest, band * (1 + 1e-15));  // to the rounding of (x − B) − x
  EXPECT_GT(widest, 0.99 * band);         // and the band acted
  for (double bad : {0.0, -1.0, std::nan("")}) EXPECT_THROW(YawRateFilterd(tau, h, bad), std::invalid_argument);
  ControllerConfigd c;
  c.yaw_rate_filter_band = 0;
  EXPECT_EQ(c.validate().fieldName(), "yaw_rate_filter_band");
  EXPECT_THROW(Controllerd{c}, std::invalid_argument);
}

// A faced pause: its heading is held when the pause ends, and the move that sets off from it
// starts without a turn. The held heading was the one from before the pause, and at the instant
// the reference left the pause (at rest still, without a heading) the law asked for its full
// rate back towards it, −3.35 rad/s for one sample.
TEST(Direction, APauseThatFacesTheNextMoveLeavesItsHeadingHeld) {
  const std::vector<Eigen::Vector2d> waypoints{{0, 0}, {2, 0}, {2, 1.5}};
  const auto faced = references::restToRest<double>(waypoints, {10, 10}, 4.0, true);
  SampledSimulationConfigd config;  // the default Controller
  config.duration = 16;
  const auto log = SampledSimulationd(config).run(faced);
  double worst_rate = 0;
  for (Eigen::Index k = 1390; k <= 1420; ++k) worst_rate = std::max(worst_rate, std::abs(log.yaw_rate(k)));
  EXPECT_LT(worst_rate, 0.01);  // from 13.9 to 14.2 s: facing π/2 already, no turn
  Controllerd controller(config.controller);
  controller.reset(log.position.row(0).transpose(), SO2d(log.heading(0)));
  for (Eigen::Index k = 0; k < 1300; ++k)
    controller.command(log.position.row(k).transpose(), SO2d(log.heading(k)), faced.evaluate(log.time(k)));
  EXPECT_NEAR(controller.heldHeading().minus(SO2d(M_PI / 2)), 0.0, 1e-3);  // in the pause: its heading
}

// The filter's first stage is state: a Controller restored from a snapshot taken mid-turn gives
// the commands of the one that ran on, bit for bit; one whose stage was lost does not.
TEST(Direction, TheYawRateFiltersStageIsInTheSnapshot) {
  const Circled circle(Eigen::Vector2d::Zero(), 1.5, 0.2);
  const Unicycled plant(Disturbanced::constant(Eigen::Vector2d(0.03, -0.02)));
  Controllerd controller{ControllerConfigd()};
  Pose<double> pose{{1.6, -0.1}, SO2d(1.2)};
  controller.reset(pose.position, pose.heading);
  double t = 0;
  for (int k = 0; k < 150; ++k) {
    t += 0.01;
    const auto out = controller.step(t, pose.position, pose.heading, circle);
    pose = plant.exactStep(pose, out.command.speed, out.command.yaw_rate, 0.01, t);
  }
  const auto snapshot = controller.snapshot();
  ASSERT_NE(snapshot.yaw_filter_stage, 0.0);
  Controllerd restored{ControllerConfigd()}, stageless{ControllerConfigd()};
  restored.restore(snapshot);
  auto lost = snapshot;
  lost.yaw_filter_stage = 0;
  stageless.restore(lost);
  const double r = controller.step(t + 0.01, pose.position, pose.heading, circle).command.yaw_rate;
  EXPECT_EQ(restored.step(t + 0.01, pose.position, pose.heading, circle).command.yaw_rate, r);
  EXPECT_NE(stageless.step(t + 0.01, pose.position, pose.heading, circle).command.yaw_rate, r);
  auto bad = snapshot;
  bad.yaw_filter_stage = std::numeric_limits<double>::quiet_NaN();
  try {
    restored.restore(bad);
    ADD_FAILURE() << "a NaN stage was restored";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("yaw_filter_stage"), std::string::npos);
  }
}

/// The default controller (predict_hold off: the pose ahead would turn with the estimates too)
/// after `steps` periods on the circle of r = 1.5 m from just off it, the estimates then held;
/// one more step from that snapshot as given and from `changed(snapshot)`.
template <class Change>
std::pair<ControlOutput<double>, ControlOutput<double>> stepOnTheCircleWith(int steps, Change&& changed,
                                                                            Controllerd::Snapshot& held) {
  const Circled circle(Eigen::Vector2d::Zero(), 1.5, 0.2);
  ControllerConfigd config;
  config.predict_hold = false;
  Controllerd controller(config);
  Pose<double> pose{{1.52, 0.01}, SO2d(M_PI / 2)};
  controller.reset(pose.position, pose.heading);
  const Unicycled plant(Disturbanced::none());
  double t = 0;
  for (int k = 0; k < steps; ++k) {
    t += 0.01;
    const auto out = controller.step(t, pose.position, pose.heading, circle);
    pose = plant.exactStep(pose, out.command.speed, out.command.yaw_rate, 0.01, t);
  }
  held = controller.snapshot();
  held.estimates_held = true;  // the estimates stay over the step
  Controllerd a(config), b(config);
  a.restore(held);
  b.restore(changed(held));
  return {a.step(t + 0.01, pose.position, pose.heading, circle), b.step(t + 0.01, pose.position, pose.heading, circle)};
}

// The yaw-rate bias the law cancels (b̂0 + b̂1 v) is in the filter's feedforward: a change of the
// estimate reaches r in the same step, whole, rather than through the two stages (g² of it).
TEST(Direction, TheYawBiasCancelledBypassesTheYawRateFilter) {
  Controllerd::Snapshot held;
  const auto [ra, rb] = stepOnTheCircleWith(
      200,
      [](Controllerd::Snapshot s) {
        s.extended.yaw_bias += Eigen::Vector2d(0.2, 0.1);  // b̂0 + 0.2 rad/s, b̂1 + 0.1 rad/m
        return s;
      },
      held);
  ASSERT_EQ(ra.status, Status::kOk);
  const double v = rb.command.speed, change = 0.2 + 0.1 * v;
  EXPECT_NEAR(ra.command.speed, v, 1e-12);
  EXPECT_NEAR(rb.command.yaw_rate - ra.command.yaw_rate, -change, 1e-12);
}

// The yaw-rate scale the law cancels divides the filter's feedforward as it divides the law's r:
// converged on the circle (the feedback part of r near zero), ŝ + 0.1 changes r in the same step
// to the same heading rate, (1 + ŝ) r. The feedback part's share of the change is filtered, as
// any feedback is; here it is below 1e-7 rad/s. Without the division the feedforward kept the old
// scale and the filter let through a small part of the 12 mrad/s step.
TEST(Direction, TheYawScaleCancelledDividesTheFeedforward) {
  Controllerd::Snapshot held;
  const auto [ra, rc] = stepOnTheCircleWith(
      3000,
      [](Controllerd::Snapshot s) {
        s.extended.yaw_scale += 0.1;
        return s;
      },
      held);
  ASSERT_EQ(ra.status, Status::kOk);
  ASSERT_EQ(rc.status, Status::kOk);
  DisturbanceEstimated e;
  e.yaw_bias = held.extended.yaw_bias.x();
  e.yaw_bias_per_speed = held.extended.yaw_bias.y();
  const double s = held.extended.yaw_scale, bias = e.yawBiasAt(ra.command.speed);
  EXPECT_NEAR((1 + s + 0.1) * rc.command.yaw_rate + bias, (1 + s) * ra.command.yaw_rate + bias, 1e-7);
  EXPECT_GT(std::abs(rc.command.yaw_rate - ra.command.yaw_rate), 0.01);
}

TEST(Direction, ConfigurationAndSnapshotErrorsNameTheField) {
  auto message = [](const ControllerConfigd& c) {
    try {
      Controllerd{c};
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  ControllerConfigd c;
  c.reversal_angle = 1.5;
  EXPECT_NE(message(c).find("reversal_angle"), std::string::npos);
  c = ControllerConfigd();
  c.reversal_window = 0.001;
  EXPECT_NE(message(c).find("reversal_window"), std::string::npos);
  c = ControllerConfigd();
  c.yaw_rate_filter_time = -0.1;
  EXPECT_NE(message(c).find("yaw_rate_filter_time"), std::string::npos);
  c = ControllerConfigd();
  c.mode = static_cast<HeadingMode>(7);
  EXPECT_NE(message(c).find("mode"), std::string::npos);

  Controllerd controller{ControllerConfigd()};
  const auto before = controller.snapshot();
  auto bad = before;
  bad.travel = Eigen::Vector2d(3, 0);
  EXPECT_THROW(controller.restore(bad), std::invalid_argument);
  bad = before;
  bad.rest_time = -1;
  EXPECT_THROW(controller.restore(bad), std::invalid_argument);
  bad = before;
  bad.direction = static_cast<Direction>(5);
  EXPECT_THROW(controller.restore(bad), std::invalid_argument);
  EXPECT_EQ(controller.direction(), Direction::kAny);
  // A snapshot taken driving backwards restores to the same direction.
  ReferenceState<double> ref;
  ref.velocity = Eigen::Vector2d(0.2, 0);
  ref.direction = Direction::kBackward;
  controller.step(Eigen::Vector2d::Zero(), SO2d(), ref);
  const auto backwards = controller.snapshot();
  Controllerd other{ControllerConfigd()};
  other.restore(backwards);
  EXPECT_EQ(other.direction(), Direction::kBackward);
  EXPECT_EQ(other.snapshot().travel, backwards.travel);
}

}  // namespace unicycle::test

namespace unicycle::test {

// --- The discrete algebraic Riccati equation and the LTV baseline ------------------------------

// A scalar DARE is the quadratic b²p² + (r(1 − a²) − q b²) p − q r = 0; the doubling algorithm's
// answer is its positive root.
TEST(Riccati, MatchesTheScalarClosedFormAndSatisfiesTheEquation) {
  Random rng(5);
  for (int i = 0; i < 200; ++i) {
    const double a = rng.uniform(-2, 2), b = rng.uniform(0.1, 2), q = rng.uniform(0.1, 3), r = rng.uniform(0.1, 3);
    const double c1 = r * (1 - a * a) - q * b * b;
    const double p = (-c1 + std::sqrt(c1 * c1 + 4 * b * b * q * r)) / (2 * b * b);  // the positive root
    const auto solved = solveDare<double, 1, 1>(Eigen::Matrix<double, 1, 1>(a), Eigen::Matrix<double, 1, 1>(b),
                                                Eigen::Matrix<double, 1, 1>(q), Eigen::Matrix<double, 1, 1>(r));
    EXPECT_NEAR(solved(0), p, 1e-10 * p) << a << " " << b;
  }
  // A discretised double integrator with an LQR cost: the residual of the equation is rounding,
  // and the closed loop A − B K is stable.
  for (int i = 0; i < 100; ++i) {
    const double h = rng.uniform(0.005, 0.1);
    Eigen::Matrix3d a = Eigen::Matrix3d::Identity();
    a(0, 1) = h;
    a(1, 2) = rng.uniform(-1, 1) * h;
    Eigen::Matrix<double, 3, 2> b = Eigen::Matrix<double, 3, 2>::Zero();
    b(1, 0) = h;
    b(2, 1) = h;
    b(0, 0) = h * h / 2;
    const Eigen::Matrix3d q =
        Eigen::Vector3d(rng.uniform(0.1, 50), rng.uniform(0.1, 50), rng.uniform(0.1, 5)).asDiagonal();
    const Eigen::Matrix2d r = Eigen::Vector2d(rng.uniform(0.1, 5), rng.uniform(0.1, 5)).asDiagonal();
    const Eigen::Matrix3d p = solveDare<double, 3, 2>(a, b, q, r);
    const Eigen::Matrix3d residual =
        a.transpose() * p * a - a.transpose() * p * b * (r + b.transpose() * p * b).inverse() * b.transpose() * p * a +
        q - p;
    EXPECT_LT(residual.norm(), 1e-9 * p.norm());
    const Eigen::Matrix<double, 2, 3> k = lqrGain<double, 3, 2>(a, b, q, r);
    Eigen::Matrix3d power = a - b * k;  // stable: (A − B K)^(2^16) vanishes
    for (int j = 0; j < 16; ++j) power = power * power;
    EXPECT_LT(power.norm(), 1e-6);
  }
  // No stabilising solution: an unstable mode that B cannot reach.
  Eigen::Matrix<double, 3, 2> unreachable = Eigen::Matrix<double, 3, 2>::Zero();
  unreachable(0, 0) = 1;
  EXPECT_THROW((solveDare<double, 3, 2>(2 * Eigen::Matrix3d::Identity(), unreachable, Eigen::Matrix3d::Identity(),
                                        Eigen::Matrix2d::Identity())),
               std::runtime_error);
  EXPECT_THROW((solveDare<double, 3, 2>(Eigen::Matrix3d::Identity(), unreachable, Eigen::Matrix3d::Identity(),
                                        -Eigen::Matrix2d::Identity())),
               std::invalid_argument);
}

// The LTV baseline: its table holds the directly solved gain at every node and interpolates
// between them to within the table's curvature; the law is the LQR correction of the robot-frame
// error; it tracks a line from an offset, forward and in reverse.
TEST(Ltv, TableGainsAreTheSolvedOnesAndTheLawTracks) {
  const LtvUnicycleTrackerd ltv({}, 0.02);
  for (double v : {-2.0, -0.5, -0.01, 0.0, 0.01, 0.3, 1.0, 2.99}) {
    const auto exact = LtvUnicycleTrackerd::solveGain(v, ltv.gains(), 0.02);
    EXPECT_LT((ltv.gain(v) - exact).norm(), 1e-9 * exact.norm()) << v;
  }
  // Between nodes, within the table's curvature (away from v_r = 0, where the e_y gain changes
  // sign steeply: WPILib's table interpolates across it the same way).
  for (double v : {-1.234, -0.055, 0.065, 0.4567}) {
    const auto exact = LtvUnicycleTrackerd::solveGain(v, ltv.gains(), 0.02);
    EXPECT_LT((ltv.gain(v) - exact).norm(), 1e-2 * exact.norm()) << v;
  }
  // The error feedback: K e on the reference's feedforward.
  ReferenceState<double> ref;
  ref.position = Eigen::Vector2d(1.0, 0.5);
  ref.velocity = Eigen::Vector2d(0.3, 0.0);
  const SO2d heading(0.2);
  const auto out = ltv.compute(Eigen::Vector2d(0.9, 0.45), heading, ref);
  const Eigen::Vector2d e = heading.inverse() * (ref.position - Eigen::Vector2d(0.9, 0.45));
  const Eigen::Vector2d u = ltv.gain(0.3) * Eigen::Vector3d(e.x(), e.y(), -0.2);
  EXPECT_NEAR(out.speed, 0.3 + u.x(), 1e-12);
  EXPECT_NEAR(out.yaw_rate, u.y(), 1e-12);

  const auto line = references::line<double>(Eigen::Vector2d::Zero(), Eigen::Vector2d(0.3, 0.0), 60);
  ControllerConfigd config;
  config.law = Law::kLtv;
  for (Direction d : {Direction::kForward, Direction::kBackward}) {
    const double theta0 = d == Direction::kForward ? 0.3 : M_PI + 0.3;
    const LoopRun run = closedLoop(config, line, 30, poseAt(-0.2, 0.3, theta0), d);
    EXPECT_LT(run.final_error, 1e-3);
    for (double v : run.speed) ASSERT_GE(d == Direction::kForward ? v : -v, -1e-9);
  }
  EXPECT_THROW(LtvUnicycleTrackerd({Eigen::Vector3d(0.1, -1, 1)}, 0.02), std::invalid_argument);
}

}  // namespace unicycle::test

namespace unicycle::test {

// The wheel speeds and the body rates are inverse maps; odometry of one sample of constant wheel
// speeds is the plant's exact arc for the same (v, r), however far the wheels turn.
TEST(DifferentialDrive, WheelSpeedsInvertAndOdometryIsTheExactArc) {
  const DifferentialDrived drive(0.35, 0.05, 0.051);
  const Unicycled plant;
  Random rng(9);
  for (int i = 0; i < 500; ++i) {
    const double v = rng.uniform(-1, 1), r = rng.uniform(-3, 3), h = rng.uniform(0.001, 2);
    const Eigen::Vector2d w = drive.wheelSpeeds(v, r);
    EXPECT_NEAR(0.05 * w.x(), v - r * 0.175, 1e-12);
    EXPECT_NEAR(0.051 * w.y(), v + r * 0.175, 1e-12);
    const auto back = drive.bodyRates(w);
    EXPECT_NEAR(back.speed, v, 1e-12);
    EXPECT_NEAR(back.yaw_rate, r, 1e-12);
    Pose<double> start;
    start.position = rng.vector(-1, 1);
    start.heading = SO2d(rng.uniform(-M_PI, M_PI));
    const auto odometry = drive.odometry(start, w * h);
    const auto exact = plant.exactStep(start, v, r, h);
    EXPECT_LT((odometry.position - exact.position).norm(), 1e-12);
    EXPECT_LT(std::abs(odometry.heading.minus(exact.heading)), 1e-12);
  }
  EXPECT_THROW(DifferentialDrived(0.0, 0.05), std::invalid_argument);
  EXPECT_THROW(DifferentialDrived(0.3, 0.05, -1), std::invalid_argument);
}

}  // namespace unicycle::test

namespace unicycle::test {

// The filter passes the reference's own yaw rate unfiltered: on the square path made a
// trajectory (curvature changing all the time), the default tracks within the sampled loop's own
// error, where filtering the whole of r lagged every turn (8.4 mm).
TEST(Direction, TheDefaultTracksATrajectoryWithoutTheFiltersLag) {
  const Trajectoryd tr = squarePathTrajectory();
  SampledSimulationConfigd config;
  config.duration = tr.duration();
  const auto log = SampledSimulationd(config).run(tr.reference());
  double largest = 0;
  for (Eigen::Index k = 0; k < log.size(); ++k) {
    ASSERT_GE(log.speed(k), 0.0);
    if (log.time(k) > 2) largest = std::max(largest, (log.position.row(k) - log.reference.row(k)).norm());
  }
  EXPECT_LT(largest, 2e-3) << largest;
}

}  // namespace unicycle::test

namespace unicycle::test {

// A reversed trajectory says so in every state; the default Controller drives it backwards from
// start to end under the paper's slip, facing against the path, and tracks it as closely as the
// same path driven forwards. The forward one says forward, and is driven forwards.
TEST(Direction, AReversedTrajectoryIsDrivenBackwardsThroughout) {
  auto run = [&](bool reversed) {
    const Trajectoryd tr = squarePathTrajectory(reversed);
    EXPECT_EQ(tr.evaluate(1.0).direction, reversed ? Direction::kBackward : Direction::kForward);
    EXPECT_EQ(tr.reference().evaluate(1.0).direction, tr.evaluate(1.0).direction);
    SampledSimulationConfigd config;
    config.disturbance = Disturbanced::paper();
    config.initial_pose.heading = SO2d(reversed ? M_PI : 0.0);
    config.duration = tr.duration();
    const auto log = SampledSimulationd(config).run(tr.reference());
    double wrong_way = 0, sum = 0;
    int n = 0;
    for (Eigen::Index k = 0; k < log.size(); ++k) {
      wrong_way = std::max(wrong_way, reversed ? log.speed(k) : -log.speed(k));
      if (log.time(k) > 5) {
        sum += (log.position.row(k) - log.reference.row(k)).squaredNorm();
        ++n;
      }
    }
    EXPECT_LE(wrong_way, 0.0) << reversed;
    return std::sqrt(sum / n);  // the settled RMS error
  };
  const double forwards = run(false), backwards = run(true);
  EXPECT_LT(backwards, 1e-3) << backwards;
  EXPECT_LT(forwards, 1e-3) << forwards;
  EXPECT_NEAR(backwards, forwards, 0.5 * forwards);  // backwards as well as forwards
}

}  // namespace unicycle::test

namespace unicycle::test {

// Equal bandwidth: every law's gains from one tolerance and effort, and with them every law's
// lateral error on a line decays on the same time scale 1/ω (none still above 20 % of its start
// after 6/ω, none below 40 % after 0.3/ω: no law is much faster or slower than the others). The
// geometric law's transient (the robot's, kept by withBandwidth) is off here: the claim is the
// linear loop's.
TEST(Tuning, EveryLawAtOneBandwidthSettlesOnTheSameTimeScale) {
  const double tolerance = 0.05, effort = 0.05, speed = 0.3, w = effort / tolerance;
  ControllerConfigd config = withBandwidth(ControllerConfigd(), tolerance, effort, speed);
  EXPECT_EQ(config.tracker.kp, Eigen::Matrix2d::Identity() * w);
  EXPECT_EQ(config.tracker.kr, 15 * w);
  EXPECT_EQ(config.tracker.transient_gain, TrackerGainsd::robot().transient_gain);
  EXPECT_EQ(config.tracker.transient_error, TrackerGainsd::robot().transient_error);
  config.tracker.transient_gain = 1;
  EXPECT_EQ(config.estimator.gamma2, Eigen::Matrix2d::Identity() * (w * w / 4));
  EXPECT_NEAR(config.kanayama.ky, w * w / (speed * speed), 1e-12);
  EXPECT_NEAR(config.dynamic_linearization.kd, 2 * w, 1e-12);
  const auto line = references::line<double>(Eigen::Vector2d::Zero(), Eigen::Vector2d(speed, 0.0), 60);
  for (Law law : {Law::kGeometric, Law::kKanayama, Law::kSamson, Law::kOffsetPoint, Law::kDynamicFeedbackLinearization,
                  Law::kLtv}) {
    ControllerConfigd c = config;
    c.law = law;
    c.estimator_model = EstimatorModeld::paper();
    const double offset = law == Law::kOffsetPoint ? 0.2 : 0.0;  // its axle rides b off the point
    auto error_at = [&](double t) {
      return closedLoop(c, line, t, poseAt(0, 0.1, 0), Direction::kForward).final_error - offset;
    };
    const double early = error_at(0.3 / w), late = error_at(6 / w);
    EXPECT_GT(std::abs(early), 0.04) << static_cast<int>(law);
    EXPECT_LT(std::abs(late), 0.02) << static_cast<int>(law);
  }
  EXPECT_THROW(withBandwidth(ControllerConfigd(), -1.0, effort, speed), std::invalid_argument);
  EXPECT_THROW(withBandwidth(ControllerConfigd(), 1e-6, 1.0, speed), std::invalid_argument);
}

// The LTV controller at equal bandwidth: its LQR's closed loop, linearised at the reference speed
// V and sampled at the Controller's period, has all three poles at ω (along the path, and the
// lateral double integrator critically damped), as the other laws' loops are. The Bryson weights
// of 1 rad and 2ω put the lateral pair at √(2Vω/x_tol) instead, 3.5ω for the study's tolerances.
TEST(Tuning, TheLtvControllersLoopIsAtTheSameBandwidth) {
  // the continuous-time natural frequency and damping of the closed loop's lateral pair
  auto lateral = [](const LtvUnicycleTrackerd::Gains& gains, double speed, double period) {
    const auto k = LtvUnicycleTrackerd::solveGain(speed, gains, period);
    // the error's exact sampled model, as the LQR is solved on it
    Eigen::Matrix3d a = Eigen::Matrix3d::Identity();
    a(1, 2) = speed * period;
    Eigen::Matrix<double, 3, 2> b = Eigen::Matrix<double, 3, 2>::Zero();
    b(0, 0) = period;
    b(2, 1) = period;
    b(1, 1) = speed * period * period / 2;
    const Eigen::Matrix3d closed = a - b * k;
    EXPECT_NEAR(closed(1, 0), 0.0, 1e-12);  // e_x is decoupled from e_y, e_θ
    // the lateral pair's eigenvalues, the roots of z² − tr z + det (Eigen's EigenSolver costs
    // more compile time than the whole test)
    const Eigen::Matrix2d lat = closed.bottomRightCorner<2, 2>();
    const std::complex<double> half_trace = lat.trace() / 2,
                               root = std::sqrt(std::complex<double>(half_trace * half_trace - lat.determinant()));
    const std::complex<double> z[2] = {half_trace + root, half_trace - root};
    const std::complex<double> s1 = std::log(z[0]) / period, s2 = std::log(z[1]) / period;
    const double wn = std::sqrt((s1 * s2).real());
    return std::tuple{-std::log(closed(0, 0)) / period, wn, -(s1 + s2).real() / (2 * wn)};
  };
  for (const auto& [tolerance, effort, speed, period] :
       {std::tuple{0.05, 0.05, 0.3, 0.01}, std::tuple{0.1, 0.2, 0.5, 0.02}, std::tuple{0.02, 0.01, 0.15, 0.005}}) {
    const double w = effort / tolerance;
    const ControllerConfigd config = withBandwidth(ControllerConfigd(), tolerance, effort, speed);
    const auto [along, wn, zeta] = lateral(config.ltv, speed, period);
    EXPECT_NEAR(along, w, 0.01 * w) << tolerance;
    EXPECT_NEAR(wn, w, 0.01 * w) << tolerance;
    EXPECT_NEAR(zeta, 1.0, 0.01) << tolerance;
    LtvUnicycleTrackerd::Gains stiff = config.ltv;
    stiff.tolerance.z() = 1;
    stiff.effort.y() = 2 * w;
    EXPECT_NEAR(std::get<1>(lateral(stiff, speed, period)), std::sqrt(2 * speed * w / tolerance),
                0.01 * std::sqrt(2 * speed * w / tolerance))
        << tolerance;
  }
}

}  // namespace unicycle::test

namespace unicycle::test {
namespace {

TEST(Direction, AtAStopTheRobotTurnsTowardsTheNextMoveAsTheReferenceSetsOff) {
  // Along x, a 4 s stop, then along +y: the reference turns 90° at rest. As soon as it sets
  // off (long before it is faster than stop_speed, about 0.47 s into a 10 s quintic move), the
  // default turns in place towards the move: the paper's law holds its heading until then.
  const auto reference = references::restToRest<double>({{0, 0}, {1.5, 0}, {1.5, 1.5}}, {10, 10}, 4);
  auto headingAt = [&](const ControllerConfigd& config, double t_end, double* speed) {
    Controllerd controller(config);
    controller.reset(Eigen::Vector2d::Zero(), SO2d(0));
    const Unicycled plant(Disturbanced::none());
    Pose<double> pose{Eigen::Vector2d::Zero(), SO2d(0)};
    double last_speed = 0;
    for (int k = 0; k * config.period < t_end; ++k) {
      const auto out = controller.command(pose.position, pose.heading, reference.evaluate(k * config.period));
      last_speed = out.command.speed;
      pose = plant.exactStep(pose, out.command.speed, out.command.yaw_rate, config.period, k * config.period);
    }
    *speed = last_speed;
    return pose.heading.log();
  };
  double speed = 0;
  const double start = 14.0;                                                       // the second move sets off
  EXPECT_LT(std::abs(headingAt(ControllerConfigd(), start - 0.1, &speed)), 0.01);  // still along x
  const double early = headingAt(ControllerConfigd(), start + 0.3, &speed);
  EXPECT_GT(early, 15 * M_PI / 180);  // turning in place
  EXPECT_LT(speed, 0.01);
  EXPECT_GT(headingAt(ControllerConfigd(), start + 1.0, &speed), 75 * M_PI / 180);
  ControllerConfigd paper = ControllerConfigd::paper();
  EXPECT_LT(std::abs(headingAt(paper, start + 0.3, &speed)), 0.01);  // the paper's law still holds
}

}  // namespace
}  // namespace unicycle::test
