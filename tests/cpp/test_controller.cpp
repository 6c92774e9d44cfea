// Limits, sampled-data control, stop and go, forward-only mode and bad input.
#include "support.hpp"

#include <unsupported/Eigen/MatrixFunctions>

#include <cstring>

namespace unicycle::test {
namespace {

CommandLimitsd robotLimits() {
  CommandLimitsd l;
  l.max_speed = 0.25;
  l.max_yaw_rate = 0.8;
  l.max_wheel_speed = 6.0;  // rad/s
  l.track_width = 0.3;
  l.wheel_radius = 0.05;
  l.max_acceleration = 0.5;
  l.max_yaw_acceleration = 3.0;
  return l;
}

// --- Limits ------------------------------------------------------------------------------

TEST(Limits, ScalingMeetsEveryLimitAndKeepsCurvature) {
  Random rng(41);
  for (int i = 0; i < randomCases(5000); ++i) {
    CommandLimitsd l;
    l.max_speed = rng.uniform(0.05, 2);
    l.max_yaw_rate = rng.uniform(0.1, 3);
    l.max_wheel_speed = rng.uniform(1, 20);
    l.track_width = rng.uniform(0.1, 0.8);
    l.wheel_radius = rng.uniform(0.02, 0.2);
    const CommandLimiterd limiter(l);
    const Commandd request{rng.uniform(-5, 5), rng.uniform(-8, 8)};
    const auto out = limiter.apply(request);
    EXPECT_LE(std::abs(out.command.speed), l.max_speed * (1 + 1e-12));
    EXPECT_LE(std::abs(out.command.yaw_rate), l.max_yaw_rate * (1 + 1e-12));
    EXPECT_LE(limiter.wheelSpeeds(out.command).cwiseAbs().maxCoeff(), l.max_wheel_speed * (1 + 1e-12));
    // Same curvature: r v' − v r' = 0, and the same direction (scale > 0).
    EXPECT_NEAR(out.command.yaw_rate * request.speed - out.command.speed * request.yaw_rate, 0, 1e-12);
    EXPECT_GT(out.scale, 0);
    EXPECT_LE(out.scale, 1);
    // The scale is the largest that fits: one of the limits is active when it is below 1.
    if (out.saturated) {
      EXPECT_NEAR(limiter.magnitudeScale(out.command), 1.0, 1e-12);
    } else {
      EXPECT_EQ(out.scale, 1.0);
    }
  }
}

TEST(Limits, RateLimitsHoldBetweenSamples) {
  Random rng(42);
  const CommandLimiterd limiter(robotLimits());
  const double h = 0.01;
  Commandd previous{0.1, 0.0};
  for (int i = 0; i < randomCases(5000); ++i) {
    const Commandd request{rng.uniform(-1, 1), rng.uniform(-3, 3)};
    const auto out = limiter.apply(request, previous, h);
    EXPECT_LE(std::abs(out.command.speed - previous.speed), 0.5 * h * (1 + 1e-9));
    EXPECT_LE(std::abs(out.command.yaw_rate - previous.yaw_rate), 3.0 * h * (1 + 1e-9));
    EXPECT_TRUE(limiter.withinMagnitudeLimits(out.command));
    if (out.curvature_preserved) {
      EXPECT_NEAR(out.command.yaw_rate * request.speed - out.command.speed * request.yaw_rate, 0, 1e-12);
    }
    previous = out.command;
  }
}

TEST(Limits, RejectsNonPositiveLimitsNamingThem) {
  auto message = [](CommandLimitsd l) {
    try {
      CommandLimiterd c(l);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CommandLimitsd l;
  l.max_speed = 0;
  EXPECT_NE(message(l).find("max_speed must be > 0"), std::string::npos);
  l = CommandLimitsd();
  l.max_yaw_acceleration = -1;
  EXPECT_NE(message(l).find("max_yaw_acceleration must be > 0"), std::string::npos);
  l = CommandLimitsd();
  l.max_wheel_speed = 10;  // needs the geometry
  EXPECT_NE(message(l).find("track_width must be > 0"), std::string::npos);
  l.track_width = 0.3;
  l.wheel_radius = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message(l).find("wheel_radius must be finite"), std::string::npos);
}

// With a constant δ the sampled estimator's error obeys z_{k+1} = Φ z_k whatever the command,
// so saturating the command at the square's corners leaves it exactly on Φ^k z_0, provided
// the estimator is fed the applied command. Fed the requested one, the corners excite it.
TEST(Limits, EstimatorFedTheAppliedCommandIsBlindToSaturation) {
  const double h = 0.01;
  const Eigen::Vector2d delta(0.04, -0.03);
  const Unicycled plant(Disturbanced::constant(delta));
  const GeometricTrackerd tracker(TrackerGainsd::paper(), 1e-3);
  const CommandLimiterd limiter(robotLimits());
  const auto reference = references::square<double>();
  for (bool feed_applied : {true, false}) {
    SampledIIEstimatord estimator(EstimatorGainsd::paper(), h);
    Posed pose;
    pose.heading = SO2d(M_PI / 3);
    estimator.reset(pose.position, pose.heading);
    Commandd last;
    int saturated = 0;
    double worst_vs_closed_form = 0, worst_tail = 0;
    const Eigen::Matrix4d phi = estimator.transition();
    Eigen::Vector4d z;
    z << delta, 0, 0;
    for (int k = 0; k < 12000; ++k) {
      const auto out = tracker.compute(pose.position, pose.heading, reference.evaluate(k * h, Side::kRight),
                                       estimator.disturbance(), estimator.disturbanceRate());
      const Commandd requested{out.speed, out.yaw_rate};
      const auto limited = limiter.apply(requested, last, h);
      saturated += limited.saturated;
      pose = plant.exactStep(pose, limited.command.speed, limited.command.yaw_rate, h);
      const Commandd fed = feed_applied ? limited.command : requested;
      estimator.update(pose.position, pose.heading, fed.speed, fed.yaw_rate);
      last = limited.command;
      z = phi * z;
      worst_vs_closed_form = std::max(worst_vs_closed_form, (delta - estimator.disturbance() - z.head<2>()).norm());
      if (k * h >= 100) worst_tail = std::max(worst_tail, (delta - estimator.disturbance()).norm());
    }
    EXPECT_GT(saturated, 100);  // the limits really acted, through every corner
    if (feed_applied) {
      EXPECT_LT(worst_vs_closed_form, 1e-12);
      EXPECT_LT(worst_tail, 1e-9);
    } else {
      EXPECT_GT(worst_vs_closed_form, 1e-3);  // corner saturation read as disturbance
    }
  }
}

// The paper's slip with limits active at the corners: the estimate still follows δ.
TEST(Limits, SlipEstimateConvergesWithLimitsThroughTheCorners) {
  SampledSimulationConfigd config;
  config.controller.limits = robotLimits();
  config.controller.period = 0.01;
  config.disturbance = Disturbanced::paper();
  config.initial_pose.heading = SO2d(M_PI / 3);
  config.duration = 120;
  const auto log = SampledSimulationd(config).run(references::square<double>());
  int saturated = 0;
  double tail = 0;
  for (Eigen::Index k = 0; k < log.size(); ++k) {
    saturated += log.saturated(k);
    const double t = log.time(k), side = std::fmod(t, 30.0);
    if (side >= 20.0 && t < 120) tail = std::max(tail, (log.disturbance.row(k) - log.estimate.row(k)).norm());
  }
  EXPECT_GT(saturated, 50);
  EXPECT_LT(tail, 1e-3);
}

// --- Sampled-data control ------------------------------------------------------------------

SampledLogd sampledSquare(double h) {
  SampledSimulationConfigd config;
  config.controller = ControllerConfigd::paper();  // the paper's law, as the continuous loop runs it
  config.controller.period = h;
  config.disturbance = Disturbanced::paper();
  config.initial_pose.heading = SO2d::fromMatrix((Eigen::Matrix2d() << 0.5, -0.8660, 0.8660, 0.5).finished(), 1e-4);
  config.duration = 120;
  return SampledSimulationd(config).run(references::square<double>());
}

/// The largest distance between the sampled robot and the continuous one, where both logs have
/// a row (the continuous log has one every `step` seconds).
double worstGap(const SampledLogd& log, const SimulationLog<double>& cont, double step) {
  double worst = 0;
  for (Eigen::Index k = 0; k < log.size(); ++k) {
    const double t = log.time(k);
    const Eigen::Index j = static_cast<Eigen::Index>(std::llround(t / step));
    if (j >= cont.size() || std::abs(cont.time(j) - t) > 1e-9) continue;
    worst = std::max(worst, (log.position.row(k) - cont.position.row(j)).norm());
  }
  return worst;
}

// The sampled loop (zero-order hold) departs from the continuous loop of the paper by O(h):
// the largest distance between the two robots grows with h, about tenfold from 1 ms to 10 ms.
TEST(SampledData, DepartsFromTheContinuousLoopAtFirstOrderInThePeriod) {
  const auto cont = ClosedLoopSimulationd(SimulationConfigd::paper(120)).run(references::square<double>());
  auto gap = [&](double h) { return worstGap(sampledSquare(h), cont, 0.01); };
  const double g1 = gap(0.001), g10 = gap(0.01), g50 = gap(0.05), g100 = gap(0.1);
  EXPECT_LT(g1, g10);
  EXPECT_LT(g10, g50);
  EXPECT_LT(g50, g100);
  EXPECT_GT(g10 / g1, 6.0);  // first order: 10 in the limit
  EXPECT_LT(g10 / g1, 14.0);
  EXPECT_LT(g1, 1e-3);
}

/// The study's figure-eight (lemniscate of Gerono, 3 m × 1.5 m, 40 s a lap) as a quintic Hermite
/// reference through its exact samples every 0.1 s.
PiecewisePolynomiald figureEight(double duration) {
  const double a = 1.5, w = 2 * M_PI / 40;
  std::vector<double> times;
  std::vector<Eigen::Vector2d> p, v, acc;
  for (int k = 0; k * 0.1 <= duration + 1e-9; ++k) {
    const double t = k * 0.1, c = std::cos(w * t), s = std::sin(w * t), c2 = std::cos(2 * w * t),
                 s2 = std::sin(2 * w * t);
    times.push_back(t);
    p.emplace_back(a * c, a / 2 * s2);
    v.emplace_back(-a * w * s, a * w * c2);
    acc.emplace_back(-a * w * w * c, -2 * a * w * w * s2);
  }
  return references::fromSamples(times, p, v, acc);
}

// With the hold predicted (ControllerConfig::predict_hold) the law is evaluated at the middle of
// the period its command is held for, and where the curvature changes (the figure-eight) the
// sampled loop departs from the continuous one at second order in the period (sixteenfold from
// 5 ms to 20 ms); the law at the measured pose departs at first order (fourfold). (On the square
// the reference's velocity jumps at each corner, within a period: first order for both. On a
// circle the held command is the circle's, exact either way.)
TEST(SampledData, WithTheHoldPredictedDepartsFromTheContinuousLoopAtSecondOrder) {
  const PiecewisePolynomiald eight = figureEight(30);
  SimulationConfigd continuous = SimulationConfigd::paper(30);
  continuous.disturbance = Disturbanced::none();
  continuous.initial_pose.position = Eigen::Vector2d(1.55, -0.03);
  continuous.initial_pose.heading = SO2d(M_PI / 2 + 0.2);
  continuous.step = 0.0005;
  const auto cont = ClosedLoopSimulationd(continuous).run(eight);
  auto gap = [&](double h, bool predict) {
    SampledSimulationConfigd config;
    config.controller = ControllerConfigd::paper();
    config.controller.predict_hold = predict;
    config.controller.period = h;
    config.disturbance = continuous.disturbance;
    config.initial_pose = continuous.initial_pose;
    config.duration = continuous.duration;
    return worstGap(SampledSimulationd(config).run(eight), cont, continuous.step);
  };
  const double g5 = gap(0.005, true), g20 = gap(0.02, true), plain5 = gap(0.005, false), plain20 = gap(0.02, false);
  EXPECT_GT(g20 / g5, 12.0) << g5 << " " << g20;  // second order: 16
  EXPECT_LT(g20 / g5, 20.0);
  EXPECT_GT(plain20 / plain5, 3.0) << plain5 << " " << plain20;  // first order: 4
  EXPECT_LT(plain20 / plain5, 5.0);
  EXPECT_LT(g5, plain5 / 20) << g5 << " " << plain5;
}

// The pose the law looks at is, on an exact plant, the robot's pose where the command acts: the
// measured pose carried through each command in the delay line in turn (a period each) and half a
// period of the last one sent. The reference is carried by its velocity, its acceleration and the
// acceleration's change over the last period.
TEST(SampledData, ThePredictedHoldIsThePoseWhereTheCommandActs) {
  for (int delay : {0, 1, 3}) {
    ControllerConfigd config = ControllerConfigd::paper();
    config.predict_hold = true;
    config.input_delay = delay;
    config.period = 0.02;
    Controllerd controller(config);
    const Circled circle(Eigen::Vector2d(0.2, -0.1), 1.5, 0.2);
    const Unicycled plant(Disturbanced::none());
    const GeometricTrackerd tracker(config.tracker, GeometricTrackerd::defaultMinimumSpeed(),
                                    HeadingMode::kBidirectional);
    Posed pose;
    pose.position = Eigen::Vector2d(1.0, 0.3);
    pose.heading = SO2d(0.4);
    controller.reset(pose.position, pose.heading);  // the estimate starts at zero here
    std::vector<Commandd> computed;                 // the command computed at each step
    SO2d held = pose.heading;
    Eigen::Vector2d previous_acceleration = Eigen::Vector2d::Zero();
    int checked = 0;
    for (int k = 0; k < 300; ++k) {
      const double t = k * config.period;
      // in effect over period j: the command computed at step j − delay (zero before)
      const auto inEffect = [&](int j) { return j - delay >= 0 ? computed[j - delay] : Commandd{}; };
      Posed ahead = pose;
      for (int j = k; j < k + delay; ++j)
        ahead = plant.exactStep(ahead, inEffect(j).speed, inEffect(j).yaw_rate, config.period);
      const Commandd last = computed.empty() ? Commandd{} : computed.back();
      ahead = plant.exactStep(ahead, last.speed, last.yaw_rate, config.period / 2);
      const double lead = (delay + 0.5) * config.period;
      ReferenceState<double> led = circle.evaluate(t, Side::kRight);
      // the jerk: the change of the reference's acceleration over the last period
      const Eigen::Vector2d jerk =
          k > 0 ? Eigen::Vector2d((led.acceleration - previous_acceleration) / config.period) : Eigen::Vector2d::Zero();
      previous_acceleration = led.acceleration;
      led.position += lead * led.velocity + lead * lead / 2 * led.acceleration + lead * lead * lead / 6 * jerk;
      led.velocity += lead * led.acceleration + lead * lead / 2 * jerk;
      led.acceleration += lead * jerk;

      const ControlOutputd out = controller.step(t, pose.position, pose.heading, circle);
      ASSERT_EQ(out.status, Status::kOk);
      const Eigen::Vector2d drift = out.estimate.drift + lead * out.estimate.drift_rate;
      const TrackerOutputd expected = tracker.compute(ahead.position, ahead.heading, led, drift,
                                                      out.estimate.drift_rate, held, HeadingHold::kWhenDegenerate);
      EXPECT_NEAR(out.requested.speed, expected.speed, 1e-10) << delay << " " << k;
      EXPECT_NEAR(out.requested.yaw_rate, expected.yaw_rate, 1e-10) << delay << " " << k;
      checked += std::abs(last.speed) > 0.05 && k > delay;
      held = out.tracker.desired_heading;
      computed.push_back(out.command);
      pose = plant.exactStep(pose, inEffect(k).speed, inEffect(k).yaw_rate, config.period);
    }
    EXPECT_GT(checked, 250);  // most steps carry a moving robot forward
  }
}

TEST(SampledData, TracksThePaperSquareAtEveryRate) {
  for (double h : {0.001, 0.01, 0.05, 0.1}) {
    const auto log = sampledSquare(h);
    double worst = 0;
    for (Eigen::Index k = 0; k < log.size(); ++k)
      if (std::fmod(log.time(k) + 1e-9, 30.0) >= 20.0 && log.time(k) < 120 - 1e-9)
        worst = std::max(worst, (log.position.row(k) - log.reference.row(k)).norm());
    EXPECT_LT(worst, 1e-2) << h;  // settled error over the last 10 s of each side
  }
}

TEST(SampledData, InputDelayIsModelledAndTheEstimateStaysUnbiased) {
  const Eigen::Vector2d delta(0.03, 0.02);
  for (int delay : {0, 1, 3}) {
    SampledSimulationConfigd config;
    config.controller.period = 0.02;
    config.controller.input_delay = delay;
    config.disturbance = Disturbanced::constant(delta);
    config.initial_pose.position = Eigen::Vector2d(1.5, 0);
    config.initial_pose.heading = SO2d(M_PI / 2);
    config.duration = 150;
    const auto log = SampledSimulationd(config).run(Circled(Eigen::Vector2d::Zero(), 1.5, 0.2));
    const Eigen::Index n = log.size() - 1;
    EXPECT_LT((log.estimate.row(n).transpose() - delta).norm(), 1e-8) << delay;
    EXPECT_LT((log.position.row(n) - log.reference.row(n)).norm(), 2e-2) << delay;
    // The command in effect at sample k is the one requested `delay` samples before (no limits).
    for (Eigen::Index k = delay + 1; k < 50; ++k) EXPECT_EQ(log.speed(k), log.requested_speed(k - delay)) << delay;
  }
}

TEST(SampledData, MeasurementNoiseKeepsTrackingBounded) {
  SampledSimulationConfigd config;
  config.controller.period = 0.01;
  config.controller.limits = robotLimits();
  config.disturbance = Disturbanced::paper();
  config.initial_pose.heading = SO2d(M_PI / 3);
  config.duration = 120;
  config.position_noise = 0.002;
  config.heading_noise = 0.01;
  config.seed = 7;
  const auto log = SampledSimulationd(config).run(references::square<double>());
  double worst = 0;
  for (Eigen::Index k = 0; k < log.size(); ++k) {
    ASSERT_TRUE(std::isfinite(log.speed(k)) && std::isfinite(log.yaw_rate(k)));
    if (std::fmod(log.time(k), 30.0) >= 20.0 && log.time(k) < 120)
      worst = std::max(worst, (log.position.row(k) - log.reference.row(k)).norm());
  }
  EXPECT_LT(worst, 0.02);  // 2 cm with 2 mm / 0.6° noise
}

// --- Stop and go ------------------------------------------------------------------------------

TEST(StopAndGo, StartsAndEndsAtRestWithinLimits) {
  const std::vector<Eigen::Vector2d> waypoints{{0, 0}, {2, 0}, {2, 1.5}, {0.5, 1.5}};
  // Peak reference speeds 0.19 m/s (15/8 · distance / time), under the robot's 0.25 m/s.
  const auto reference = references::restToRest<double>(waypoints, {20, 15, 16}, 4.0);
  for (HeadingMode mode : {HeadingMode::kBidirectional, HeadingMode::kForwardOnly}) {
    SampledSimulationConfigd config;
    config.controller.period = 0.01;
    config.controller.limits = robotLimits();
    config.controller.mode = mode;
    config.disturbance = Disturbanced::paper();
    config.duration = 70;  // the reference comes to rest at 59 s and holds
    const auto log = SampledSimulationd(config).run(reference);
    const CommandLimiterd limiter(robotLimits());
    double final_hold_turn = 0;
    const double theta_end_of_move = log.heading(5900);
    for (Eigen::Index k = 0; k < log.size(); ++k) {
      ASSERT_TRUE(std::isfinite(log.speed(k)) && std::isfinite(log.yaw_rate(k))) << k;
      ASSERT_TRUE(std::isfinite(log.requested_speed(k)) && std::isfinite(log.requested_yaw_rate(k))) << k;
      ASSERT_TRUE(limiter.withinMagnitudeLimits({log.speed(k), log.yaw_rate(k)})) << k;
      if (mode == HeadingMode::kForwardOnly) {
        ASSERT_GE(log.speed(k), 0.0) << k;
      }
      if (log.time(k) >= 59)
        final_hold_turn = std::max(final_hold_turn, std::abs(SO2d(log.heading(k)).minus(SO2d(theta_end_of_move))));
    }
    const Eigen::Index n = log.size() - 1;
    // Within 2 cm: what is left is sideways, from the slip while braking, which a unicycle at a
    // standstill cannot remove without manoeuvring.
    EXPECT_LT((log.position.row(n) - log.reference.row(n)).norm(), claim("stop_and_go.final_position_max"))
        << int(mode);
    for (Eigen::Index k = n - 200; k <= n; ++k) {  // the last 2 s: at rest
      EXPECT_LT(std::abs(log.speed(k)), claim("stop_and_go.rest_speed_max")) << int(mode);
      EXPECT_LT(std::abs(log.yaw_rate(k)), claim("stop_and_go.rest_yaw_rate_max")) << int(mode);
    }
    EXPECT_LT(final_hold_turn, claim("stop_and_go.hold_turn_max")) << int(mode);  // no heading spin at the stop
    EXPECT_EQ(log.status(n), static_cast<int>(Status::kStopped));
  }
}

// With face_next each pause carries the heading of the move after it, and the default Controller
// turns the robot during the pause: when the next move sets off it already faces it, and the
// move is tracked an order of magnitude closer than when it turns as the move starts.
TEST(StopAndGo, PausesThatFaceTheNextMoveAreTurnedDuringThePause) {
  const std::vector<Eigen::Vector2d> waypoints{{0, 0}, {2, 0}, {2, 1.5}, {0, 1.5}};
  const auto plain = references::restToRest<double>(waypoints, {10, 10, 10}, 4.0);
  const auto faced = references::restToRest<double>(waypoints, {10, 10, 10}, 4.0, true);
  // the pauses are [10, 14] and [24, 28]: headings of the moves after them, at rest
  const ReferenceState<double> pause = faced.evaluate(12.0);
  ASSERT_TRUE(pause.has_heading);
  EXPECT_NEAR(pause.heading.minus(SO2d(M_PI / 2)), 0.0, 1e-15);
  EXPECT_EQ(pause.yaw_rate, 0.0);
  EXPECT_NEAR(faced.evaluate(26.0).heading.minus(SO2d(M_PI)), 0.0, 1e-15);
  EXPECT_FALSE(faced.evaluate(5.0).has_heading);  // the moves carry none
  EXPECT_FALSE(plain.evaluate(12.0).has_heading);
  auto run = [&](const PiecewisePolynomiald& reference) {
    SampledSimulationConfigd config;  // the default Controller
    config.duration = 38;
    return SampledSimulationd(config).run(reference);
  };
  const auto turned = run(faced), late = run(plain);
  const Eigen::Index set_off = 1400;  // t = 14 s: the second move sets off
  EXPECT_LT(std::abs(SO2d(turned.heading(set_off)).minus(SO2d(M_PI / 2))), 0.01);
  EXPECT_GT(std::abs(SO2d(late.heading(set_off)).minus(SO2d(M_PI / 2))), 1.0);
  double worst_turned = 0, worst_late = 0;
  for (Eigen::Index k = set_off; k < 2400; ++k) {  // the second move
    worst_turned = std::max(worst_turned, (turned.position.row(k) - turned.reference.row(k)).norm());
    worst_late = std::max(worst_late, (late.position.row(k) - late.reference.row(k)).norm());
  }
  EXPECT_LT(worst_turned, worst_late / 10) << worst_turned << " " << worst_late;
}

TEST(StopAndGo, RestToRestReferenceStartsAndEndsAtRest) {
  const auto r = references::restToRest<double>({{0, 0}, {1, 2}}, {5});
  EXPECT_EQ(r.evaluate(0, Side::kRight).velocity, Eigen::Vector2d::Zero());
  EXPECT_LT(r.evaluate(5, Side::kLeft).velocity.norm(), 1e-14);  // rounding of the quintic sum
  EXPECT_LT(r.evaluate(5, Side::kLeft).acceleration.norm(), 1e-13);
  EXPECT_LT((r.evaluate(5).position - Eigen::Vector2d(1, 2)).norm(), 1e-14);
  EXPECT_EQ(r.evaluate(100).position, r.evaluate(5).position);
  EXPECT_NEAR(r.evaluate(2.5).velocity.norm(), 1.875 * std::sqrt(5.0) / 5, 1e-12);  // peak 15/8 · d/T
}

// --- Forward-only --------------------------------------------------------------------------

TEST(ForwardOnly, EveryInitialHeadingEndsDrivingForwards) {
  const auto reference = Circled(Eigen::Vector2d::Zero(), 2.0, 0.1);
  for (int i = -17; i <= 18; ++i) {  // (−π, π] in steps of 10°, π included
    const double theta0 = i * M_PI / 18;
    SampledSimulationConfigd config;
    config.controller.mode = HeadingMode::kForwardOnly;
    config.controller.limits = robotLimits();
    config.disturbance = Disturbanced::paper();
    config.initial_pose.position = Eigen::Vector2d(2.0, 0.0);
    config.initial_pose.heading = SO2d(theta0);
    config.duration = 80;
    const auto log = SampledSimulationd(config).run(reference);
    double min_speed = 1e9;
    for (Eigen::Index k = 0; k < log.size(); ++k) min_speed = std::min(min_speed, log.speed(k));
    const Eigen::Index n = log.size() - 1;
    const double theta_d =
        std::atan2(reference.evaluate(log.time(n)).velocity.y(), reference.evaluate(log.time(n)).velocity.x());
    EXPECT_GE(min_speed, 0.0) << theta0;
    EXPECT_GT(log.speed(n), 0.15) << theta0;
    // Along the reference, crabbing into the sideways slip by atan(0.1) ≈ 0.0997 rad.
    EXPECT_LT(std::abs(SO2d(log.heading(n)).minus(SO2d(theta_d))), std::atan(0.1) + 0.02) << theta0;
    EXPECT_LT((log.position.row(n) - log.reference.row(n)).norm(), 1e-2) << theta0;
  }
}

TEST(ForwardOnly, ContinuousLoopHasOnlyTheForwardEquilibrium) {
  const auto reference = references::line<double>(Eigen::Vector2d::Zero(), Eigen::Vector2d(0.3, 0), 60);
  for (double theta0 : {M_PI, 3.0, 2.0, -2.0, -3.0}) {
    SimulationConfigd config;
    config.initial_pose.heading = SO2d(theta0);
    config.duration = 40;
    config.mode = HeadingMode::kForwardOnly;
    const auto fwd = ClosedLoopSimulationd(config).run(reference);
    config.mode = HeadingMode::kBidirectional;
    const auto bi = ClosedLoopSimulationd(config).run(reference);
    const Eigen::Index n = fwd.size() - 1;
    EXPECT_NEAR(fwd.speed(n), 0.3, 1e-4) << theta0;
    EXPECT_GT(std::cos(fwd.heading(n)), 0.9999) << theta0;
    EXPECT_NEAR(bi.speed(n), -0.3, 1e-4) << theta0;  // the paper's law reverses instead
    for (Eigen::Index k = 0; k < fwd.size(); ++k) ASSERT_GE(fwd.speed(k), 0.0);
  }
}

// The forward-only law's heading feedback, with exact estimates θ̃' = r − r_d: the paper's
// k_r cos θ̃ sin θ̃/(1 + 4 cos² θ̃) up to its peak at cos² θ̃ = 1/6 (|θ̃| = 65.9°), then that peak,
// k_r √5/10, with the sign of sin θ̃ (+ exactly reversed). So it is continuous, it never falls as
// |θ̃| grows (V = 1 − cos θ̃ decreases everywhere but at θ̃ = π), and v ≥ 0.
TEST(ForwardOnly, HeadingFeedbackIsThePapersUpToItsPeakThenThePeak) {
  const GeometricTrackerd tracker(TrackerGainsd::paper(), 1e-8, HeadingMode::kForwardOnly);
  const double kr = TrackerGainsd::paper().kr, peak_angle = std::acos(1 / std::sqrt(6.0));
  ReferenceState<double> ref;
  ref.velocity = Eigen::Vector2d(0.4, 0.0);
  auto feedback = [&](double tt) {
    const auto out =
        tracker.compute(Eigen::Vector2d::Zero(), SO2d(tt), ref, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
    EXPECT_GE(out.speed, 0.0) << tt;
    return out.desired_yaw_rate - out.yaw_rate;  // −θ̃'
  };
  for (double tt : {-3.0, -2.0, -1.5, -1.0, -0.1, 0.1, 1.0, 1.1, 1.2, 1.5, 2.0, 3.0, M_PI}) {
    const double c = std::cos(tt), sn = std::sin(tt);
    const double expected = std::abs(tt) <= peak_angle ? kr * c * sn / (1 + 4 * c * c)
                                                       : (sn > 0 || tt == M_PI ? 1 : -1) * kr * std::sqrt(5.0) / 10;
    EXPECT_NEAR(feedback(tt), expected, 1e-12) << tt;
  }
  // continuous at the peak, and |feedback| never falls as |θ̃| grows
  EXPECT_NEAR(feedback(peak_angle - 1e-9), feedback(peak_angle + 1e-9), 1e-8);
  double previous = 0;
  for (double tt = 0; tt < M_PI; tt += 0.01) {  // below π, where sin θ̃ > 0
    ASSERT_GE(feedback(tt), previous - 1e-15) << tt;
    ASSERT_NEAR(feedback(-tt), -feedback(tt), 1e-15) << tt;
    previous = feedback(tt);
  }
}

// Up to the paper's feedback's peak the forward-only law is the paper's law, exactly: choosing
// the mode changes what happens only where the paper's law would turn ever more slowly towards
// a reversal (|θ̃| > 65.9°) or reverse.
TEST(ForwardOnly, IsThePapersLawUpToThePeakOfItsFeedback) {
  const GeometricTrackerd forward(TrackerGainsd::paper(), 1e-8, HeadingMode::kForwardOnly);
  const GeometricTrackerd paper(TrackerGainsd::paper(), 1e-8, HeadingMode::kBidirectional);
  ReferenceState<double> ref;
  ref.velocity = Eigen::Vector2d(0.3, 0.1);
  ref.acceleration = Eigen::Vector2d(-0.02, 0.05);
  const double psi = std::atan2(0.1, 0.3);
  for (double tt : {-1.15, -0.7, -1e-3, -1e-4, 1e-5, 1e-3, 0.7, 1.15}) {
    const auto f =
        forward.compute(Eigen::Vector2d::Zero(), SO2d(psi + tt), ref, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
    const auto p =
        paper.compute(Eigen::Vector2d::Zero(), SO2d(psi + tt), ref, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
    EXPECT_NEAR(f.yaw_rate, p.yaw_rate, 1e-12 * (1 + std::abs(p.yaw_rate))) << tt;
    EXPECT_NEAR(f.desired_yaw_rate, p.desired_yaw_rate, 1e-12) << tt;
    EXPECT_EQ(f.speed, p.speed) << tt;
  }
}

// --- Bad input -------------------------------------------------------------------------------

// Both simulations' configurations name the field of the disturbance or the initial pose that
// is not finite (a struct filled by hand bypasses the factories' checks).
TEST(BadInput, SimulationConfigsNameTheDisturbanceAndPoseField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto message = [](const auto& config) -> std::string {
    const Problem problem = config.validate();
    return problem ? problem.message() : "accepted";
  };
  SimulationConfigd continuous;
  SampledSimulationConfigd sampled;
  continuous.disturbance = sampled.disturbance = Disturbanced::rotatingDrift(Eigen::Vector2d(0.1, 0), 0.1);
  continuous.disturbance.rate = sampled.disturbance.rate = nan;
  EXPECT_NE(message(continuous).find("disturbance.rate"), std::string::npos) << message(continuous);
  EXPECT_NE(message(sampled).find("disturbance.rate"), std::string::npos) << message(sampled);
  continuous.disturbance = sampled.disturbance = Disturbanced::none();
  continuous.initial_pose.position.x() = sampled.initial_pose.position.x() = nan;
  EXPECT_NE(message(continuous).find("initial_pose.position"), std::string::npos) << message(continuous);
  EXPECT_NE(message(sampled).find("initial_pose.position"), std::string::npos) << message(sampled);
  continuous.initial_pose.position.x() = sampled.initial_pose.position.x() = 0;
  EXPECT_EQ(message(continuous), "accepted");
  EXPECT_EQ(message(sampled), "accepted");
}

TEST(BadInput, ControllerRejectsMeasurementsAndKeepsItsStateBitForBit) {
  ControllerConfigd config;
  config.limits = robotLimits();
  config.traction = TractionMonitoringd::off();  // the poses are made up, not a robot following the commands
  Controllerd controller(config);
  controller.reset(Eigen::Vector2d(0, 0), SO2d(0.3));
  const auto reference = Circled(Eigen::Vector2d::Zero(), 1.0, 0.2);
  for (int k = 0; k < 50; ++k) controller.step(k * 0.01, Eigen::Vector2d(0.01 * k, 0.0), SO2d(0.3), reference);
  unsigned char before[sizeof(SampledIIEstimatord)];
  std::memcpy(before, &controller.estimator(), sizeof before);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const ControlOutputd a = controller.step(0.5, Eigen::Vector2d(nan, 0.0), SO2d(0.3), reference);
  const ControlOutputd b = controller.step(0.5, Eigen::Vector2d(0.5, inf), SO2d(0.3), reference);
  const ControlOutputd c =
      controller.step(0.5, Eigen::Vector2d(0.5, 0.0), SO2d::fromCosSinUnchecked(2.0, 0.0), reference);
  const ControlOutputd d = controller.step(nan, Eigen::Vector2d(0.5, 0.0), SO2d(0.3), reference);
  const ControlOutputd e =
      controller.step(0.5, Eigen::Vector2d(0.5, 0.0), SO2d::fromCosSinUnchecked(nan, 0.0), reference);
  EXPECT_EQ(a.status, Status::kNonFiniteInput);
  EXPECT_EQ(b.status, Status::kNonFiniteInput);
  EXPECT_EQ(c.status, Status::kInvalidHeading);
  EXPECT_EQ(d.status, Status::kNonFiniteInput);
  EXPECT_EQ(e.status, Status::kNonFiniteInput);
  for (const auto& o : {a, b, c, d, e}) {
    EXPECT_EQ(o.command.speed, 0.0);
    EXPECT_EQ(o.command.yaw_rate, 0.0);
  }
  EXPECT_EQ(std::memcmp(before, &controller.estimator(), sizeof before), 0);
  // The next good measurement re-anchors and control resumes.
  const auto ok = controller.step(0.51, Eigen::Vector2d(0.5, 0.0), SO2d(0.3), reference);
  EXPECT_EQ(ok.status, Status::kOk);
  EXPECT_TRUE(std::isfinite(ok.command.speed));
}

TEST(BadInput, ConfigurationErrorsNameTheParameterAndTheBound) {
  auto message = [](const ControllerConfigd& c) {
    try {
      Controllerd controller(c);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  ControllerConfigd c;
  c.period = 0.5;
  EXPECT_NE(message(c).find("period must be in [0.001, 0.1]"), std::string::npos) << message(c);
  c.period = -1;
  EXPECT_NE(message(c).find("period"), std::string::npos);
  c = ControllerConfigd();
  c.input_delay = 40;
  EXPECT_NE(message(c).find("input_delay must be in [0, 16]"), std::string::npos);
  c = ControllerConfigd();
  c.limits.max_speed = -0.1;
  EXPECT_NE(message(c).find("max_speed must be > 0"), std::string::npos);
  c = ControllerConfigd();
  c.tracker.kp << 1, 0, 0, -1;
  EXPECT_NE(message(c).find("kp must be positive definite"), std::string::npos);
  Controllerd ok{ControllerConfigd()};
  EXPECT_THROW(ok.reset(Eigen::Vector2d(0, 0), SO2d::fromCosSinUnchecked(0.5, 0.0)), std::invalid_argument);
}

// Seeded random states, gains, limits and inputs: commands finite and within limits, |e_R| ≤ 1.
TEST(BadInput, RandomStatesGiveFiniteLimitedCommands) {
  Random rng(43);
  for (int i = 0; i < randomCases(300); ++i) {
    ControllerConfigd c;
    c.tracker.kp = rng.spd(0.05, 5);
    c.tracker.kr = rng.uniform(0.1, 10);
    c.estimator.gamma1 = rng.spd(0.05, 3);
    c.estimator.gamma2 = rng.spd(0.001, 1);
    c.limits.max_speed = rng.uniform(0.05, 2);
    c.limits.max_yaw_rate = rng.uniform(0.1, 5);
    c.limits.max_acceleration = rng.uniform(0.1, 5);
    c.period = rng.uniform(0.001, 0.1);
    c.mode = i % 2 ? HeadingMode::kForwardOnly : HeadingMode::kBidirectional;
    Controllerd controller(c);
    const CommandLimiterd limiter(c.limits);
    controller.reset(rng.vector(-10, 10), SO2d(rng.uniform(-M_PI, M_PI)));
    for (int k = 0; k < 50; ++k) {
      ReferenceState<double> ref{rng.vector(-10, 10), rng.vector(-3, 3), rng.vector(-2, 2)};
      if (k % 7 == 0) ref.velocity.setZero();  // stops, ‖u‖ near 0
      if (k % 11 == 0) ref.position = Eigen::Vector2d::Zero();
      const Eigen::Vector2d x = k % 11 == 0 ? rng.vector(-1e-9, 1e-9) : rng.vector(-10, 10);
      const auto out = controller.step(x, SO2d(rng.uniform(-10, 10)), ref);
      ASSERT_TRUE(std::isfinite(out.command.speed) && std::isfinite(out.command.yaw_rate));
      ASSERT_TRUE(limiter.withinMagnitudeLimits(out.command));
      ASSERT_LE(std::abs(out.tracker.attitude_error), 1.0);
      if (c.mode == HeadingMode::kForwardOnly) {
        ASSERT_GE(out.command.speed, 0.0);
      }
      ASSERT_LE(std::abs(controller.heldHeading().normError()), 1e-12);
    }
  }
}

// The lean call is the same period as step(): the same command, status and saturation bit for
// bit, and the same state afterwards, through every law, stops, rate limits, a delay line and
// faults (a non-finite position, a heading that is not a rotation, an out-of-range reference,
// a repeated time).
TEST(LeanCommand, IsStepBitForBitWithTheSameStateAfter) {
  Random rng(44);
  const Law laws[] = {Law::kGeometric, Law::kKanayama, Law::kSamson, Law::kOffsetPoint,
                      Law::kDynamicFeedbackLinearization};
  const Circled circle({0.0, 0.0}, 1.0, 0.3);
  int faults = 0, saturated = 0, stopped = 0, lost = 0;
  for (int i = 0; i < randomCases(60); ++i) {
    ControllerConfigd c;
    c.law = laws[i % 5];
    c.limits = robotLimits();
    c.input_delay = i % 3;
    c.mode = i % 2 ? HeadingMode::kForwardOnly : HeadingMode::kBidirectional;
    if (i % 2 == 0) c.traction = TractionMonitoringd::off();  // random poses read as lost traction
    Controllerd full(c), lean(c);
    const Eigen::Vector2d x0 = rng.vector(-1.5, 1.5);
    const SO2d h0(rng.uniform(-M_PI, M_PI));
    full.reset(x0, h0);
    lean.reset(x0, h0);
    double t = 0;
    for (int k = 0; k < 80; ++k) {
      t += k % 17 == 5 ? 0.0 : 0.01;  // a repeated time now and then
      Eigen::Vector2d x = rng.vector(-1.5, 1.5);
      SO2d h(rng.uniform(-M_PI, M_PI));
      if (k % 13 == 3) x.x() = std::numeric_limits<double>::quiet_NaN();
      if (k % 19 == 7) h = SO2d::fromCosSinUnchecked(1.5, 0.0);
      ReferenceState<double> ref = circle.evaluate(t);
      if (k % 23 == 11) ref.position.y() = 1e12;
      if (k % 9 == 0) {  // the reference at rest on the robot: a stop
        ref.velocity.setZero();
        ref.position = x.allFinite() ? x : Eigen::Vector2d::Zero();
      }
      const ControlOutputd a = k % 2 ? full.step(x, h, ref) : full.step(t, x, h, circle);
      const StepResultd b = k % 2 ? lean.command(x, h, ref) : lean.command(t, x, h, circle);
      ASSERT_EQ(std::memcmp(&a.command, &b.command, sizeof a.command), 0) << i << " at " << k;
      ASSERT_EQ(a.status, b.status) << i << " at " << k;
      ASSERT_EQ(a.saturated, b.saturated) << i << " at " << k;
      const auto sa = full.snapshot(), sb = lean.snapshot();
      ASSERT_EQ(std::memcmp(&sa.estimator, &sb.estimator, sizeof sa.estimator), 0) << i << " at " << k;
      ASSERT_EQ(std::memcmp(&sa.pipeline, &sb.pipeline, sizeof sa.pipeline), 0);
      ASSERT_EQ(std::memcmp(&sa.held, &sb.held, sizeof sa.held), 0);
      ASSERT_EQ(sa.head, sb.head);
      ASSERT_EQ(sa.stopped, sb.stopped);
      ASSERT_EQ(sa.anchored, sb.anchored);
      ASSERT_EQ(std::memcmp(&sa.xi, &sb.xi, sizeof sa.xi), 0);
      ASSERT_EQ(std::memcmp(&sa.last_time, &sb.last_time, sizeof sa.last_time), 0);
      faults += isFault(b.status);
      saturated += b.saturated;
      stopped += b.status == Status::kStopped;
      lost += b.traction_lost;
      ASSERT_EQ(a.traction_lost, b.traction_lost);
    }
  }
  // Every branch was taken.
  EXPECT_GT(lost, 0);
  EXPECT_GT(faults, 0);
  EXPECT_GT(saturated, 0);
  EXPECT_GT(stopped, 0);
}

}  // namespace
}  // namespace unicycle::test

namespace unicycle::test {
namespace {

// When no single factor fits and limiting each rate on its own breaks a magnitude limit, the
// limiter moves from the previous command towards that point as far as every limit allows: the
// result lies on the limit that binds, and any farther point along the segment breaks one.
TEST(Limits, LastResortGoesAsFarAlongTheSegmentAsTheLimitsAllow) {
  CommandLimitsd limits;
  limits.max_speed = 0.5;
  limits.max_yaw_rate = 2.0;
  limits.max_wheel_speed = 11.0;
  limits.wheel_radius = 0.05;
  limits.track_width = 0.4;
  limits.max_acceleration = 1.0;
  limits.max_yaw_acceleration = 50.0;
  const CommandLimiterd limiter(limits);
  const double h = 0.01;
  const Commandd previous{0.49, 0.0};
  const auto out = limiter.apply(Commandd{0.6, 1.5}, previous, h);
  // Each rate limited alone gives (0.48, 0.5), whose right wheel turns at 11.6 rad/s; two thirds
  // of the way from (0.49, 0) the right wheel is at 11 rad/s.
  EXPECT_NEAR(out.command.speed, 0.49 - 0.01 * 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(out.command.yaw_rate, 0.5 * 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(limiter.wheelSpeeds(out.command).cwiseAbs().maxCoeff(), 11.0, 1e-9);
  EXPECT_TRUE(out.saturated);
  EXPECT_FALSE(out.curvature_preserved);
  // Randomised: from a feasible previous command, wherever the last resort acts, the result is
  // feasible and a step of 1e-6 of the segment farther is not (or the segment's end is reached).
  Random rng(7);
  int last_resorts = 0;
  for (int i = 0; i < randomCases(20000); ++i) {
    const Commandd prev{rng.uniform(-0.5, 0.5), rng.uniform(-2, 2)};
    if (!limiter.withinMagnitudeLimits(prev)) continue;
    const Commandd request{rng.uniform(-1, 1), rng.uniform(-4, 4)};
    const auto o = limiter.apply(request, prev, h);
    ASSERT_TRUE(limiter.withinMagnitudeLimits(o.command)) << i;
    ASSERT_LE(std::abs(o.command.speed - prev.speed), 1.0 * h * (1 + 1e-9)) << i;
    ASSERT_LE(std::abs(o.command.yaw_rate - prev.yaw_rate), 50.0 * h * (1 + 1e-9)) << i;
    if (o.curvature_preserved) continue;
    // The point that limiting each rate alone gives, from the request scaled onto the magnitudes.
    const double s = limiter.magnitudeScale(request);
    const Commandd boxed{std::clamp(s * request.speed, prev.speed - h, prev.speed + h),
                         std::clamp(s * request.yaw_rate, prev.yaw_rate - 50 * h, prev.yaw_rate + 50 * h)};
    if (limiter.withinMagnitudeLimits(boxed)) continue;  // not the last resort
    ++last_resorts;
    const Eigen::Vector2d d(boxed.speed - prev.speed, boxed.yaw_rate - prev.yaw_rate);
    const Eigen::Vector2d reached(o.command.speed - prev.speed, o.command.yaw_rate - prev.yaw_rate);
    const double lambda = reached.dot(d) / d.squaredNorm();
    ASSERT_NEAR((reached - lambda * d).norm(), 0, 1e-12) << i;  // on the segment
    const double farther = lambda + 1e-6;
    ASSERT_FALSE(limiter.withinMagnitudeLimits({prev.speed + farther * d.x(), prev.yaw_rate + farther * d.y()}))
        << i << ": stopped at λ = " << lambda << " short of the limits";
  }
  EXPECT_GT(last_resorts, randomCases(20000) / 100);
}

// Stop and go's hysteresis: a robot enters the stop within stop_tolerance of a reference at rest
// and leaves it only beyond twice that, so that noise at the tolerance does not toggle it.
TEST(StopAndGo, TheStopIsLeftOnlyBeyondTwiceTheTolerance) {
  ControllerConfigd config;
  config.predict_hold = false;
  const double tol = config.stop_tolerance;
  ReferenceState<double> rest;
  rest.position = Eigen::Vector2d(1.0, 2.0);
  const auto stoppedAt = [&](Controllerd& c, double offset) {
    c.step(rest.position + Eigen::Vector2d(0, offset), SO2d(0.0), rest);
    return c.stopped();
  };
  Controllerd entering(config);
  entering.reset(rest.position + Eigen::Vector2d(0, 1.5 * tol), SO2d(0.0));
  EXPECT_FALSE(stoppedAt(entering, 1.5 * tol));  // not within the tolerance: not stopped
  EXPECT_TRUE(stoppedAt(entering, 0.9 * tol));   // within it: stopped
  EXPECT_TRUE(stoppedAt(entering, 1.5 * tol));   // between 1× and 2×: still stopped
  EXPECT_TRUE(stoppedAt(entering, 1.99 * tol));
  EXPECT_FALSE(stoppedAt(entering, 2.01 * tol));  // beyond 2×: resumed
  EXPECT_FALSE(stoppedAt(entering, 1.5 * tol));   // and between them it does not stop again
  EXPECT_TRUE(stoppedAt(entering, 0.5 * tol));
}

}  // namespace
}  // namespace unicycle::test

namespace unicycle::test {

// The transient within the period and the limits (LawSet::transientWithinLimits): no limits
// leave the default's 5; a yaw-rate limit of 1 rad/s leaves no room (the peak turn k_r √5/10 is
// 3.35 rad/s already); 10 rad/s leaves 10/3.35; a 20 Hz period keeps the heading loop g k_r/5
// within 1/(2h). A Controller whose limits leave no room commands what constant gains command.
TEST(Controller, TheTransientStaysWithinThePeriodAndTheLimits) {
  using Laws = controller::LawSet<double>;
  const TrackerGainsd robot = TrackerGainsd::robot();
  CommandLimitsd limits;
  EXPECT_EQ(Laws::transientWithinLimits(robot, limits, 0.01).transient_gain, 5);
  limits.max_yaw_rate = 1;
  EXPECT_EQ(Laws::transientWithinLimits(robot, limits, 0.01).transient_gain, 1);
  limits.max_yaw_rate = 10;
  EXPECT_NEAR(Laws::transientWithinLimits(robot, limits, 0.01).transient_gain, 10 / (15 * std::sqrt(5.0) / 10), 1e-12);
  EXPECT_NEAR(Laws::transientWithinLimits(robot, CommandLimitsd(), 0.05).transient_gain, 1 / (2 * 0.05 * 3), 1e-12);
  // clipped to constant gains, the Controller is the one with constant gains, bit for bit
  ControllerConfigd scheduled;
  scheduled.limits.max_yaw_rate = 1;
  scheduled.limits.max_speed = 0.5;
  ControllerConfigd constant = scheduled;
  constant.tracker.transient_gain = 1;
  Controllerd a(scheduled), b(constant);
  const Circled circle(Eigen::Vector2d::Zero(), 1.0, 0.3);
  Eigen::Vector2d x(1.4, 0.1);
  for (int k = 0; k < 300; ++k) {
    const double t = 0.01 * k;
    const auto ca = a.step(t, x, SO2d(0.3 + 0.001 * k), circle), cb = b.step(t, x, SO2d(0.3 + 0.001 * k), circle);
    ASSERT_EQ(ca.command.speed, cb.command.speed) << k;
    ASSERT_EQ(ca.command.yaw_rate, cb.command.yaw_rate) << k;
    x += 0.01 * ca.command.speed * Eigen::Vector2d(std::cos(0.3), std::sin(0.3));
  }
}

}  // namespace unicycle::test
