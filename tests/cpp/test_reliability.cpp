// The library's rule for every per-step call, under random extreme input: the command is always
// finite, a rejected call changes no state, and configuration refuses values whose consequences
// would not be finite. UNICYCLE_TEST_CASES scales the number of random calls (10^6 by default,
// spread over the per-step functions).
#include "support.hpp"

#include <cstring>
#include <limits>

namespace unicycle::test {
namespace {

template <class Scalar>
class ReliabilityTest : public ::testing::Test {};
TYPED_TEST_SUITE(ReliabilityTest, Scalars);

/// Values a hostile caller passes: zeros of both signs, subnormals, the extremes of the type,
/// infinities, NaN, and ordinary numbers at every scale.
template <class S>
class Extreme {
 public:
  explicit Extreme(unsigned seed) : rng_(seed) {}
  S scalar() {
    using L = std::numeric_limits<S>;
    const S sign = rng_.uniform(0, 1) < 0.5 ? S(-1) : S(1);
    switch (static_cast<int>(rng_.uniform(0, 14))) {
      case 0:
        return sign * S(0);
      case 1:
        return sign * L::denorm_min();
      case 2:
        return sign * L::min();
      case 3:
        return sign * L::max();
      case 4:
        return sign * L::infinity();
      case 5:
        return L::quiet_NaN();
      case 6:
        return sign * S(1e9);
      case 7:
        return sign * static_cast<S>(std::pow(10.0, rng_.uniform(-30, 30)));
      case 8:
        return sign * static_cast<S>(std::pow(10.0, rng_.uniform(-300, 300)));  // ±∞ or 0 in float
      default:
        return static_cast<S>(rng_.uniform(-10, 10));  // ordinary values, half the time
    }
  }
  Vector2<S> vector() { return {scalar(), scalar()}; }
  SO2<S> heading() {
    if (rng_.uniform(0, 1) < 0.8) return SO2<S>(static_cast<S>(rng_.uniform(-10, 10)));
    return SO2<S>::fromCosSinUnchecked(scalar(), scalar());
  }
  /// A wild reference, a third of them carrying a (wild) heading and yaw rate.
  ReferenceState<S> reference() {
    ReferenceState<S> r{vector(), vector(), vector()};
    if (rng_.uniform(0, 1) < 1.0 / 3) {
      r.has_heading = true;
      r.heading = heading();
      r.yaw_rate = scalar();
    }
    return r;
  }
  Random& rng() { return rng_; }

 private:
  Random rng_;
};

template <class S>
bool finite(const Command<S>& c) {
  return std::isfinite(c.speed) && std::isfinite(c.yaw_rate);
}

TYPED_TEST(ReliabilityTest, ControllerCommandsAreFiniteAndRejectedStepsChangeNothing) {
  using S = TypeParam;
  Extreme<S> x(101);
  const int calls = randomCases(400000);
  int rejected = 0, accepted = 0;
  for (int run = 0; run * 1000 < calls; ++run) {
    ControllerConfig<S> config;
    config.limits.max_speed = S(0.5);
    config.limits.max_yaw_rate = S(2);
    config.limits.max_acceleration = S(1);
    config.law = static_cast<Law>(run % 5);
    config.mode = run % 2 ? HeadingMode::kForwardOnly : HeadingMode::kBidirectional;
    config.estimator_model.actuator_lag = run % 3 == 0;  // the lag's column and lead as well
    config.estimator_model.yaw_lag = run % 3 != 0;       // or the lag learned from the yaw rate
    config.estimator_model.speed_scale = run % 4 == 1;   // and the speed scale's signed column
    Controller<S> controller(config);
    const CommandLimiter<S> limiter(config.limits);
    for (int k = 0; k < 1000; ++k) {
      // Mostly sensible states with an extreme value here and there, so that the controller
      // also runs long stretches of accepted steps between the rejected ones.
      const bool wild = x.rng().uniform(0, 1) < 0.3;
      const Vector2<S> position = wild ? x.vector() : Vector2<S>(x.rng().vector(-5, 5).template cast<S>());
      const SO2<S> heading = wild ? x.heading() : SO2<S>(S(x.rng().uniform(-4, 4)));
      const ReferenceState<S> reference =
          wild ? x.reference()
               : ReferenceState<S>{x.rng().vector(-5, 5).template cast<S>(), x.rng().vector(-1, 1).template cast<S>(),
                                   Vector2<S>::Zero()};
      const auto before = controller.snapshot();
      const ControlOutput<S> out = controller.step(position, heading, reference);
      ASSERT_TRUE(finite(out.command)) << "run " << run << " step " << k;
      ASSERT_TRUE(limiter.withinMagnitudeLimits(out.command));
      if (isFault(out.status)) {
        ++rejected;
        EXPECT_EQ(out.command.speed, S(0));
        EXPECT_EQ(out.command.yaw_rate, S(0));
        const auto after = controller.snapshot();
        // The estimator is exactly as before the call.
        ASSERT_EQ(std::memcmp(&before.estimator, &after.estimator, sizeof before.estimator), 0);
        // (field by field: the extended state has padding that a copy need not keep)
        const auto &e0 = before.extended, &e1 = after.extended;
        ASSERT_TRUE(e0.xi == e1.xi && e0.omega == e1.omega && e0.body_slip == e1.body_slip &&
                    e0.yaw_bias == e1.yaw_bias && e0.yaw_scale == e1.yaw_scale && e0.actuator_lag == e1.actuator_lag &&
                    e0.omega_lag == e1.omega_lag && e0.lag_regressor == e1.lag_regressor &&
                    e0.last_speed == e1.last_speed && e0.slip_output == e1.slip_output &&
                    e0.slip_regressor == e1.slip_regressor && e0.yaw_output == e1.yaw_output &&
                    e0.yaw_regressor == e1.yaw_regressor && e0.yaw_scale_regressor == e1.yaw_scale_regressor &&
                    e0.position == e1.position && e0.heading.cos() == e1.heading.cos() &&
                    e0.heading.sin() == e1.heading.sin());
      } else {
        ++accepted;
        ASSERT_TRUE(controller.estimator().estimate().allFinite());
        ASSERT_LE(controller.estimator().estimate().cwiseAbs().maxCoeff(), S(kLargestMagnitude));
      }
    }
  }
  EXPECT_GT(rejected, calls / 10);  // the generator does reach the faults ...
  EXPECT_GT(accepted, calls / 2);   // ... and the accepted steps
}

TYPED_TEST(ReliabilityTest, TrackerBaselinesLimiterAndEstimatorNeverReturnNonFinite) {
  using S = TypeParam;
  Extreme<S> x(202);
  const GeometricTracker<S> bidirectional;
  const GeometricTracker<S> forward(TrackerGains<S>::paper(), GeometricTracker<S>::defaultMinimumSpeed(),
                                    HeadingMode::kForwardOnly);
  const KanayamaTracker<S> kanayama;
  const SamsonTracker<S> samson;
  const OffsetPointTracker<S> offset;
  const DynamicFeedbackLinearization<S> dfl;
  CommandLimits<S> limits;
  limits.max_speed = S(1);
  limits.max_wheel_speed = S(10);
  limits.track_width = S(0.4);
  limits.wheel_radius = S(0.05);
  limits.max_yaw_acceleration = S(3);
  const CommandLimiter<S> limiter(limits);
  SampledIIEstimator<S> estimator(EstimatorGains<S>::paper(), S(0.01));
  const int calls = randomCases(600000) / 6;
  for (int i = 0; i < calls; ++i) {
    const Vector2<S> p = x.vector();
    const SO2<S> h = x.heading();
    const ReferenceState<S> r = x.reference();
    const auto a = bidirectional.compute(p, h, r, x.vector(), x.vector());
    const auto b = forward.compute(p, h, r, x.vector(), x.vector());
    ASSERT_TRUE(std::isfinite(a.speed) && std::isfinite(a.yaw_rate)) << i;
    ASSERT_TRUE(std::isfinite(b.speed) && std::isfinite(b.yaw_rate)) << i;
    for (const auto& o : {kanayama.compute(p, h, r), samson.compute(p, h, r), offset.compute(p, h, r)})
      ASSERT_TRUE(std::isfinite(o.speed) && std::isfinite(o.yaw_rate)) << i;
    const auto d = dfl.compute(p, h, r, x.scalar());
    ASSERT_TRUE(std::isfinite(d.speed) && std::isfinite(d.yaw_rate) && std::isfinite(d.xi_rate)) << i;
    const auto limited = limiter.apply({x.scalar(), x.scalar()}, {x.scalar(), x.scalar()}, x.scalar());
    ASSERT_TRUE(finite(limited.command)) << i;
    ASSERT_TRUE(limiter.withinMagnitudeLimits(limited.command)) << i;
    const auto before = estimator.snapshot();
    if (estimator.update(p, h, x.scalar(), x.scalar()) != Status::kOk) {
      const auto after = estimator.snapshot();
      ASSERT_EQ(std::memcmp(&before, &after, sizeof before), 0) << i;
    }
    ASSERT_TRUE(estimator.estimate().allFinite()) << i;
  }
}

// The limiter's separate-rate branch used to scale the rate-limited command back into the
// magnitude limits, breaking the rate limit it had just met (|Δr| 4.3 % over it when a wheel
// limit bound). Every limit must hold at once, from any previous command within the limits.
TYPED_TEST(ReliabilityTest, LimiterMeetsMagnitudeAndRateLimitsAtOnce) {
  using S = TypeParam;
  Random rng(303);
  const S slack = pick<S>(1e-12, 1e-5);
  for (int i = 0; i < randomCases(20000); ++i) {
    CommandLimits<S> l;
    l.max_speed = S(rng.uniform(0.1, 2));
    l.max_yaw_rate = S(rng.uniform(0.2, 4));
    l.max_wheel_speed = S(rng.uniform(2, 20));
    l.track_width = S(rng.uniform(0.2, 0.8));
    l.wheel_radius = S(rng.uniform(0.03, 0.1));
    l.max_acceleration = S(rng.uniform(0.05, 2));
    l.max_yaw_acceleration = S(rng.uniform(0.1, 4));
    const CommandLimiter<S> limiter(l);
    const S h = S(rng.uniform(0.005, 0.05));
    const auto previous = limiter.apply(Command<S>{S(rng.uniform(-2, 2)), S(rng.uniform(-4, 4))}).command;
    const Command<S> request{S(rng.uniform(-3, 3)), S(rng.uniform(-6, 6))};
    const auto out = limiter.apply(request, previous, h).command;
    ASSERT_TRUE(limiter.withinMagnitudeLimits(out)) << i;
    ASSERT_LE(std::abs(out.speed - previous.speed), l.max_acceleration * h * (1 + slack) + slack) << i;
    ASSERT_LE(std::abs(out.yaw_rate - previous.yaw_rate), l.max_yaw_acceleration * h * (1 + slack) + slack) << i;
  }
}

TEST(Reliability, TheReportedLimiterCaseMeetsTheYawAccelerationLimit) {
  // previous (0.2308, 0.4615), request (1, 0): a wheel limit binds and the rates cannot share a
  // factor. Before, the answer was (0.2354, 0.4308) with |Δr| = 0.0307 > 0.03.
  CommandLimitsd l;
  l.max_wheel_speed = 0.3462 / 0.05;  // the previous command is on the outer wheel's limit
  l.track_width = 0.5;
  l.wheel_radius = 0.05;
  l.max_acceleration = 1.0;
  l.max_yaw_acceleration = 3.0;
  const CommandLimiterd limiter(l);
  const Commandd previous{0.2308, 0.4615};
  ASSERT_TRUE(limiter.withinMagnitudeLimits(previous));
  const auto out = limiter.apply({1.0, 0.0}, previous, 0.01).command;
  EXPECT_LE(std::abs(out.yaw_rate - previous.yaw_rate), 0.03 + 1e-12);
  EXPECT_LE(std::abs(out.speed - previous.speed), 0.01 + 1e-12);
  EXPECT_TRUE(limiter.withinMagnitudeLimits(out));
  EXPECT_GT(out.speed, previous.speed);  // it still moves towards the request
}

TEST(Reliability, HugeFiniteInputsAreOutOfRangeAndLeaveTheEstimatorUsable) {
  ControllerConfigd config;
  config.limits.max_yaw_rate = 1.0;
  config.traction = TractionMonitoringd::off();  // the poses are made up, not a robot following the commands
  Controllerd controller(config);
  const auto reference = references::square<double>();
  controller.reset(Eigen::Vector2d::Zero(), SO2d(1.0));
  for (int k = 0; k < 100; ++k) controller.step(0.01 * k, Eigen::Vector2d(0.0015 * k, 0), SO2d(1.0), reference);
  const auto before = controller.snapshot();
  // A measured position of 1e160, a reference velocity of 1.26e154, a time far beyond the end.
  const auto a = controller.step(1.0, Eigen::Vector2d(1e160, 0), SO2d(1.0), reference);
  ReferenceState<double> fast = reference.evaluate(1.0);
  fast.velocity.x() = 1.26e154;
  const auto b = controller.step(Eigen::Vector2d(0.15, 0), SO2d(1.0), fast);
  const auto c = controller.step(1e200, Eigen::Vector2d(0.15, 0), SO2d(1.0), reference);
  for (const auto& o : {a, b, c}) {
    EXPECT_EQ(o.status, Status::kOutOfRange);
    EXPECT_EQ(o.command.speed, 0.0);
    EXPECT_EQ(o.command.yaw_rate, 0.0);
  }
  const auto after = controller.snapshot();
  EXPECT_EQ(std::memcmp(&before.estimator.estimate, &after.estimator.estimate, sizeof before.estimator.estimate), 0);
  // Just inside the range the step is accepted (it is data, however odd) and still finite.
  Controllerd copy = controller;
  const auto d = copy.step(1.01, Eigen::Vector2d(0.99e9, 0), SO2d(1.0), reference);
  EXPECT_TRUE(std::isfinite(d.command.speed) && std::isfinite(d.command.yaw_rate));
  // A valid step after the rejected ones is finite and OK: the estimate was never poisoned.
  const auto e = controller.step(1.02, Eigen::Vector2d(0.153, 0.0), SO2d(1.0), reference);
  EXPECT_EQ(e.status, Status::kOk);
  EXPECT_TRUE(std::isfinite(e.command.speed) && std::isfinite(e.command.yaw_rate));
  EXPECT_LT(controller.estimator().disturbance().norm(), 1.0);
}

TEST(Reliability, TimeThatDoesNotIncreaseIsAFaultOfItsOwn) {
  Controllerd controller{ControllerConfigd()};
  const auto reference = references::square<double>();
  controller.reset(Eigen::Vector2d::Zero(), SO2d(0.2));
  ASSERT_EQ(controller.step(0.0, Eigen::Vector2d(0, 0), SO2d(0.2), reference).status, Status::kOk);
  ASSERT_EQ(controller.step(0.01, Eigen::Vector2d(0.001, 0), SO2d(0.2), reference).status, Status::kOk);
  const auto before = controller.snapshot();
  for (double t : {0.01, 0.005, -1.0}) {
    const auto out = controller.step(t, Eigen::Vector2d(0.002, 0), SO2d(0.2), reference);
    EXPECT_EQ(out.status, Status::kTimeNotIncreasing) << t;
    EXPECT_EQ(out.command.speed, 0.0);
    EXPECT_EQ(out.command.yaw_rate, 0.0);
  }
  const auto after = controller.snapshot();
  EXPECT_EQ(std::memcmp(&before.estimator, &after.estimator, sizeof before.estimator), 0);
  EXPECT_EQ(controller.lastTime(), 0.01);
  EXPECT_EQ(controller.step(0.02, Eigen::Vector2d(0.003, 0), SO2d(0.2), reference).status, Status::kOk);
  controller.reset(Eigen::Vector2d::Zero(), SO2d(0.2));  // a reset forgets the time
  EXPECT_EQ(controller.step(0.0, Eigen::Vector2d(0, 0), SO2d(0.2), reference).status, Status::kOk);
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InvalidArgument& e) {
    return e.what();
  }
  return "accepted";
}

TEST(Reliability, ConfigurationRefusesValuesWhoseConsequencesAreNotFinite) {
  auto controller = [](auto change) {
    return errorOf([&] {
      ControllerConfigd c;
      change(c);
      Controllerd controller(c);
    });
  };
  EXPECT_NE(controller([](auto& c) { c.heading_tolerance = 2; }).find("heading_tolerance must be ≤ 0.5"),
            std::string::npos);
  EXPECT_NE(controller([](auto& c) { c.tracker.kp *= 1e154; }).find("kp must have its largest eigenvalue ≤ 1000000"),
            std::string::npos);
  EXPECT_NE(controller([](auto& c) { c.tracker.kr = 1e7; }).find("kr must be ≤ 1000000"), std::string::npos);
  EXPECT_NE(controller([](auto& c) { c.estimator.gamma2 *= 1e154; }).find("gamma2 must have its largest eigenvalue"),
            std::string::npos);
  EXPECT_NE(controller([](auto& c) { c.limits.max_speed = 1e300; }).find("max_speed must be ≤"), std::string::npos);
  EXPECT_EQ(controller([](auto& c) { c.limits.max_speed = CommandLimitsd::kNone; }), "accepted");
  // The wheel geometry is unused without a wheel-speed limit, but NaN is still not a length.
  EXPECT_NE(controller([](auto& c) { c.limits.wheel_radius = std::nan(""); }).find("wheel_radius must be in [0, "),
            std::string::npos);
  EXPECT_NE(controller([](auto& c) { c.limits.track_width = -1; }).find("track_width must be in [0, "),
            std::string::npos);
  // Durations whose sample count would overflow.
  EXPECT_NE(errorOf([] {
              SampledSimulationConfigd c;
              c.duration = 1e17;
              SampledSimulationd{c};
            }).find("duration must be at most"),
            std::string::npos);
  EXPECT_NE(errorOf([] {
              SimulationConfigd c;
              c.duration = 1e17;
              ClosedLoopSimulationd{c};
            }).find("duration must be at most"),
            std::string::npos);
  BatchOptions<double> options;
  options.threads = 2000;
  EXPECT_NE(errorOf([&] {
              runBatch(std::vector<SampledSimulationConfigd>(1), references::square<double>(), options);
            }).find("threads must be in [0, 1024]"),
            std::string::npos);
}

#if defined(UNICYCLE_TEST_FLOAT)
// A period and gains that are valid alone but whose poles round onto the unit circle in float.
TEST(Reliability, EstimatorPolesThatRoundOntoTheUnitCircleAreRefused) {
  EXPECT_NE(errorOf([] {
              SampledIIEstimatorf(EstimatorGainsf::isotropic(1e-9f, 1e-12f), 0.001f);
            }).find("discrete poles on or outside the unit circle in this scalar type"),
            std::string::npos);
}

// A float controller keeps its sample spacing late in a run: time is kept in double and the
// reference is evaluated in local time. Before, at 1e6 s the tracking error grew from 44 µm to
// 2.1 cm (float's spacing there is 0.0625 s, six periods).
TEST(Reliability, FloatRunsKeepTheirPrecisionLateInTime) {
  auto rms = [](float start) {
    SampledSimulationConfigf c;
    c.start_time = start;
    c.duration = 60;
    const Circlef circle(Eigen::Vector2f(0, 0), 2.0f, 0.1f);
    // Start on the reference, so that both runs see the same transient.
    const auto r0 = circle.evaluate(start);
    c.initial_pose.position = r0.position;
    c.initial_pose.heading = SO2f(std::atan2(r0.velocity.y(), r0.velocity.x()));
    const auto log = SampledSimulationf(c).run(circle);
    double sum = 0;
    for (Eigen::Index k = 0; k < log.size(); ++k) sum += (log.position.row(k) - log.reference.row(k)).squaredNorm();
    return std::sqrt(sum / double(log.size()));
  };
  // Started on the reference without disturbance, the robot stays on it to float rounding; a
  // reference evaluated at float times 0.0625 s apart would jump 12.5 mm at a time.
  const double early = rms(0.0f), late = rms(1e6f);
  EXPECT_LT(early, 1e-4);
  EXPECT_LT(late, 1e-4) << "early " << early << " late " << late;
}
#endif

TEST(Reliability, CancelledRunsStopAtTheirNextChunkAndCountProgress) {
  SampledSimulationConfigd c;
  c.duration = 1000;  // 100,001 samples
  const auto reference = references::square<double>();
  RunControl control;
  SampledLogd log;
  EXPECT_TRUE(SampledSimulationd(c).run(reference, log, &control));
  EXPECT_EQ(control.done.load(), 100001);
  RunControl cancelled;
  cancelled.cancel = true;
  EXPECT_FALSE(SampledSimulationd(c).run(reference, log, &cancelled));
  EXPECT_EQ(cancelled.done.load(), RunControl::kChunk);
  const auto batch = runBatch(std::vector<SampledSimulationConfigd>(3, c), reference, {}, &cancelled);
  EXPECT_FALSE(batch.completed);
}

}  // namespace
}  // namespace unicycle::test
