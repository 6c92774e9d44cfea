// Routes: a planner's poses turned into drives, reversals and turns in place; the reference that
// carries a heading, and every law on it.
#include "support.hpp"

#include <cmath>
#include <cstring>

namespace unicycle::test {
namespace {

Pose<double> routePose(double x, double y, double theta) {
  Pose<double> p;
  p.position = {x, y};
  p.heading = SO2d(theta);
  return p;
}

TrajectoryConstraintsd routeLimits() {
  TrajectoryConstraintsd c;
  c.max_speed = 0.4;
  c.max_acceleration = 0.4;
  c.max_deceleration = 0.4;
  c.max_centripetal_acceleration = 0.2;
  c.max_yaw_rate = 1.0;
  c.max_yaw_acceleration = 2.0;
  return c;
}

/// Along x, a quarter turn left in place, along y, a half turn in place, back down y, and then
/// backwards along x to the start: every kind of leg.
Routed testRoute() {
  return Routed(
      {routePose(0, 0, 0), routePose(1.5, 0, 0), routePose(1.5, 0, M_PI / 2), routePose(1.5, 1.5, M_PI / 2),
       routePose(1.5, 1.5, -M_PI / 2), routePose(1.5, 0.5, -M_PI / 2), routePose(1.5, 0.5, 0), routePose(0.5, 0.5, 0)},
      routeLimits());
}

/// f() throws InvalidArgument whose message holds `needle`.
template <class F>
void expectRouteError(const F& f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "no error for " << needle;
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

/// The signed angle from a to b.
double angleBetween(const SO2d& a, const SO2d& b) { return (a.inverse() * b).log(); }

}  // namespace

// The time-optimal turn under |r| ≤ ω and |ṙ| ≤ α: T = |Δ|/ω + ω/α when the cruise is reached
// (|Δ| ≥ ω²/α), 2 √(|Δ|/α) otherwise; r is dφ/dτ and stays within both limits.
TEST(TurnInPlace, IsTheTimeOptimalProfileAndEndsAtItsAngle) {
  Random rng(71);
  for (int i = 0; i < randomCases(300); ++i) {
    const double angle = rng.uniform(-7, 7), rate = rng.uniform(0.2, 3), accel = rng.uniform(0.2, 5);
    const TurnInPlaced turn({rng.uniform(-2, 2), rng.uniform(-2, 2)}, SO2d(rng.uniform(-3, 3)), angle, rate, accel);
    const double a = std::abs(angle);
    const double optimal = a >= rate * rate / accel ? a / rate + rate / accel : 2 * std::sqrt(a / accel);
    ASSERT_NEAR(turn.duration(), optimal, 1e-12 * (1 + optimal)) << i;
    double phi, r, dr;
    turn.profile(turn.duration(), phi, r, dr);
    ASSERT_NEAR(phi, angle, 1e-12) << i;
    ASSERT_NEAR(r, 0, 1e-12) << i;
    const double h = 1e-6;
    for (int k = 1; k < 50; ++k) {
      const double tau = turn.duration() * k / 50;
      double p0, r0, a0, p1, r1, a1;
      turn.profile(tau - h, p0, r0, a0);
      turn.profile(tau + h, p1, r1, a1);
      turn.profile(tau, phi, r, dr);
      // the central difference's own error: h |Δφ''| / 2 ≤ h α where ṙ jumps, O(h²) elsewhere
      ASSERT_NEAR((p1 - p0) / (2 * h), r, h * accel + 1e-8) << i << " " << k;
      ASSERT_LE(std::abs(r), rate * (1 + 1e-12)) << i;
      ASSERT_LE(std::abs(dr), accel * (1 + 1e-12)) << i;
      // the reference's heading is the start turned by φ, without wrapping
      const ReferenceState<double> s = turn.evaluate(tau);
      ASSERT_TRUE(s.has_heading);
      ASSERT_NEAR(angleBetween(turn.startHeading() * SO2d(phi), s.heading), 0, 1e-12) << i;
      ASSERT_EQ(s.velocity, Eigen::Vector2d::Zero());
    }
  }
}

// The poses split where they should: a repeated point is a turn in place, a chord against the
// poses' headings a leg driven backwards, and the reference says each leg's direction and, in a
// turn, its heading; it is at rest and continuous where legs meet.
TEST(Route, SplitsPlannerPosesIntoDrivesTurnsAndReversals) {
  const Routed route = testRoute();
  using K = Routed::Kind;
  const std::vector<K> kinds{K::kDrive, K::kTurn, K::kDrive, K::kTurn, K::kDrive, K::kTurn, K::kDrive};
  ASSERT_EQ(route.legs().size(), kinds.size());
  for (std::size_t i = 0; i < kinds.size(); ++i) EXPECT_EQ(route.legs()[i].kind, kinds[i]) << i;
  const std::vector<Direction> said{Direction::kForward, Direction::kForward, Direction::kForward,
                                    Direction::kBackward};
  for (std::size_t i = 0; i < route.drives().size(); ++i) EXPECT_EQ(route.drives()[i].direction(), said[i]) << i;
  EXPECT_NEAR(route.turns()[0].angle(), M_PI / 2, 1e-12);
  EXPECT_NEAR(route.turns()[1].angle(), M_PI, 1e-12);  // exactly half a turn: to the left
  EXPECT_NEAR(route.turns()[2].angle(), M_PI / 2, 1e-12);
  for (std::size_t i = 0; i < route.legs().size(); ++i) {
    const auto& leg = route.legs()[i];
    const ReferenceState<double> begin = route.evaluate(leg.start, Side::kRight);
    const ReferenceState<double> end = route.evaluate(leg.start + leg.duration, Side::kLeft);
    EXPECT_LT(begin.velocity.norm(), 1e-12) << i;
    EXPECT_LT(end.velocity.norm(), 1e-12) << i;
    EXPECT_LT((begin.position - route.poses()[leg.first_pose].position).norm(), 1e-9) << i;
    EXPECT_LT((end.position - route.poses()[leg.last_pose].position).norm(), 1e-9) << i;
    if (leg.kind == K::kTurn) {
      EXPECT_TRUE(begin.has_heading);
      EXPECT_NEAR(angleBetween(end.heading, route.poses()[leg.last_pose].heading), 0, 1e-12) << i;
      const ReferenceState<double> mid = route.evaluate(leg.start + leg.duration / 2);
      EXPECT_GT(std::abs(mid.yaw_rate), 0.5) << i;
      EXPECT_LE(std::abs(mid.yaw_rate), routeLimits().max_yaw_rate * (1 + 1e-12)) << i;
    } else {
      // a drive says its direction, and its heading: the way the robot faces, along Ẋ_d or against
      const Direction d = route.drives()[leg.index].direction();
      const ReferenceState<double> mid = route.evaluate(leg.start + leg.duration / 2);
      EXPECT_EQ(mid.direction, d) << i;
      ASSERT_TRUE(mid.has_heading) << i;
      const double along = mid.velocity.dot(mid.heading.forward()) / mid.velocity.norm();
      EXPECT_NEAR(along, d == Direction::kBackward ? -1 : 1, 1e-12) << i;
      EXPECT_TRUE(end.has_heading) << i;  // at rest too: the path's tangent
      EXPECT_NEAR(angleBetween(end.heading, route.poses()[leg.last_pose].heading), 0, 1e-9) << i;
    }
  }
  // the reversed leg faces along +x and travels along −x
  const ReferenceState<double> back = route.evaluate(route.legs()[6].start + route.legs()[6].duration / 2);
  EXPECT_LT(back.velocity.x(), -0.1);
  EXPECT_EQ(back.direction, Direction::kBackward);
}

// The PiecewisePolynomial form is the same reference: positions to the quintic interpolation's
// accuracy, headings, yaw rates and directions exactly, the end held with its heading.
TEST(Route, ReferenceIsTheRouteAsAPiecewisePolynomial) {
  for (const bool curved : {false, true}) {
    // the test route's drives are straight; the square path's corners turn
    const Routed route =
        curved ? Routed(squarePathTrajectory().poses(), squarePathTrajectory().constraints()) : testRoute();
    const PiecewisePolynomiald pp = route.reference();
    EXPECT_TRUE(pp.hasHeading());
    ASSERT_NEAR(pp.endTime(), route.duration(), 1e-9);
    double worst_heading = 0, worst_rate = 0;
    for (int k = 0; k <= 4000; ++k) {
      const double t = route.duration() * k / 4000;
      const ReferenceState<double> a = route.evaluate(t), b = pp.evaluate(t);
      // to the Trajectory's own PiecewisePolynomial form: it averages the accelerations at the
      // samples, so where the acceleration jumps by Δa over Δt = step / v the velocity may differ by
      // Δa Δt / 8 and the position by Δa Δt² / 16
      const auto& c = route.constraints();
      const double dt = c.step / c.max_speed;
      ASSERT_LT((a.position - b.position).norm(), c.max_acceleration * dt * dt / 16) << t;
      ASSERT_LT((a.velocity - b.velocity).norm(), c.max_acceleration * dt / 8) << t;
      ASSERT_EQ(a.has_heading, b.has_heading) << t;
      ASSERT_EQ(a.direction, b.direction) << t;
      if (a.has_heading) {
        worst_heading = std::max(worst_heading, std::abs(angleBetween(a.heading, b.heading)));
        worst_rate = std::max(worst_rate, std::abs(a.yaw_rate - b.yaw_rate));
      }
    }
    // the heading likewise: its cubic Hermite meets the exact heading and yaw rate v κ at the
    // samples; where θ̈ = a κ + v² κ' jumps by up to a_max κ_max over Δt, the heading between
    // samples may differ by a_max κ_max Δt² / 16 and the yaw rate by a_max κ_max Δt / 8 (the turns
    // in place are exact)
    double kappa = 0;
    for (const auto& drive : route.drives())
      for (const auto& sample : drive.samples()) kappa = std::max(kappa, std::abs(sample.curvature));
    const auto& c = route.constraints();
    const double dt = c.step / c.max_speed;
    EXPECT_LE(worst_heading, c.max_acceleration * kappa * dt * dt / 16 + 1e-12);
    EXPECT_LE(worst_rate, c.max_acceleration * kappa * dt / 8 + 1e-12);
    const ReferenceState<double> after = pp.evaluate(route.duration() + 5);
    EXPECT_LT((after.position - route.poses().back().position).norm(), 1e-9);
    EXPECT_LT(after.velocity.norm(), 1e-12);
    EXPECT_NEAR(after.heading.angle(), 0, 1e-9);
  }
}

// Errors name the argument: a Route says its directions through its poses, not `reversed`;
// a drive that cannot be timed names its poses.
TEST(Route, RefusesWhatItCannotDo) {
  TrajectoryConstraintsd c = routeLimits();
  c.reversed = true;
  expectRouteError([&] { Routed({routePose(0, 0, 0), routePose(1, 0, 0)}, c); }, "reversed");
  expectRouteError([&] { Routed({routePose(0, 0, 0)}, routeLimits()); }, "poses");
  expectRouteError([&] { Routed({routePose(0, 0, 0), routePose(0, 0, 0)}, routeLimits()); }, "poses");
  c = routeLimits();
  c.end_speed = 0.4;  // not reachable at the end of a 1 cm drive from rest
  expectRouteError(
      [&] {
        Routed({routePose(0, 0, 0), routePose(0, 0, 1), routePose(0.01, 0.0155, 1)}, c);
      },
      "poses[1..2]");
}

// With a reference heading where R_d is held, θ̃' = r − r_d = −feedback: below the peak of the
// one-way law's feedback (|θ̃| < 65.9°) the paper's, θ̃' = −k_r cos θ̃ sin θ̃/(1 + 4 cos² θ̃),
// whose solution keeps tan θ̃ sin⁴ θ̃ e^{k_r t} constant (separate the variables: (1 + 4 cos²)/(sin
// cos) = 1/(sin cos) + 4 cos/sin) while the reference turns in place. Without the reference's yaw
// rate (r_d = 0) the error would grow by r_d t.
TEST(Route, TheGeometricLawTracksATurnInPlaceAtItsHeadingRate) {
  for (const HeadingMode mode : {HeadingMode::kForwardOnly, HeadingMode::kBackwardOnly}) {
    const GeometricTrackerd tracker(TrackerGainsd::robot(), 1e-6, mode);
    const TurnInPlaced turn({0.3, -0.2}, SO2d(0.4), 2.5, 0.8, 1.5);
    const double k = TrackerGainsd::robot().kr, e0 = 0.6;
    // θ̃(t) from tan θ̃ sin⁴ θ̃ = tan θ̃₀ sin⁴ θ̃₀ e^{−k t}, increasing in θ̃ on (0, π/2): bisection
    auto invariant = [](double e) { return std::tan(e) * std::pow(std::sin(e), 4); };
    auto predictedAt = [&](double t) {
      const double target = invariant(e0) * std::exp(-k * t);
      double lo = 0, hi = e0;
      for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) (invariant((lo + hi) / 2) < target ? lo : hi) = (lo + hi) / 2;
      return (lo + hi) / 2;
    };
    // the reference's heading is the way the robot faces, driving either way
    SO2d heading = turn.startHeading() * SO2d(e0);
    const double h = 1e-3;
    for (int n = 0; n * h < turn.duration(); ++n) {
      const double t = n * h;
      const double predicted = predictedAt(t);
      const ReferenceState<double> ref = turn.evaluate(t);
      ASSERT_NEAR(angleBetween(ref.heading, heading), predicted, 2e-6) << t;
      // RK4 on θ' = r(θ, t): the position stays at the reference (u = 0, v = 0)
      auto rate = [&](const SO2d& th, double at) {
        const auto out =
            tracker.compute(ref.position, th, turn.evaluate(at), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
        EXPECT_EQ(out.status, Status::kDegenerateReference);
        EXPECT_EQ(out.speed, 0);
        return out.yaw_rate;
      };
      const double k1 = rate(heading, t), k2 = rate(heading * SO2d(h / 2 * k1), t + h / 2),
                   k3 = rate(heading * SO2d(h / 2 * k2), t + h / 2), k4 = rate(heading * SO2d(h * k3), t + h);
      heading = heading * SO2d(h / 6 * (k1 + 2 * k2 + 2 * k3 + k4));
    }
  }
}

// The posture-error baselines take the reference's posture when it carries one: θ_d its heading,
// ω_r its yaw rate, v_r = Ẋ_dᵀ R_d e1; so in a turn in place every one of them turns with it.
TEST(Route, BaselinesTakeTheReferencePosture) {
  ReferenceState<double> ref;
  ref.position = {1, 2};
  ref.velocity = {0.3, 0.4};
  ref.has_heading = true;
  ref.heading = SO2d(2.0);
  ref.yaw_rate = 0.7;
  const auto p = ReferencePosture<double>::from(ref, SO2d(0), 1e-6);
  EXPECT_TRUE(p.defined);
  EXPECT_NEAR(p.yaw_rate, 0.7, 1e-15);
  EXPECT_NEAR(p.speed, 0.3 * std::cos(2.0) + 0.4 * std::sin(2.0), 1e-15);
  EXPECT_NEAR(p.heading.angle(), 2.0, 1e-15);
  ref.velocity.setZero();
  // at the reference's pose, each law commands the reference's own yaw rate and no speed
  for (const Law law : {Law::kKanayama, Law::kSamson, Law::kLtv}) {
    ControllerConfigd config;
    config.law = law;
    config.yaw_rate_filter_time = 0;
    Controllerd controller(config);
    controller.reset(ref.position, ref.heading);
    const auto out = controller.command(ref.position, ref.heading, ref);
    EXPECT_EQ(out.status, Status::kOk) << int(law);
    EXPECT_NEAR(out.command.yaw_rate, 0.7, 1e-12) << int(law);
    EXPECT_NEAR(out.command.speed, 0, 1e-12) << int(law);
  }
}

// A reference heading that is not a rotation is refused like the robot's: kInvalidHeading, zero
// command, the estimator, the held heading and the stop exactly as they were.
TEST(Route, ARejectedReferenceHeadingChangesNothing) {
  Controllerd controller{ControllerConfigd{}};
  controller.reset({0, 0}, SO2d(0));
  const Routed route = testRoute();
  const ReferenceState<double> good = route.evaluate(0.5);
  ASSERT_EQ(controller.command({0.01, 0}, SO2d(0), good).status, Status::kOk);
  const auto before = controller.snapshot();
  auto unchanged = [&] {
    const auto after = controller.snapshot();
    EXPECT_EQ(std::memcmp(&before.estimator, &after.estimator, sizeof before.estimator), 0);
    EXPECT_EQ(before.held.angle(), after.held.angle());
    EXPECT_EQ(before.stopped, after.stopped);
    EXPECT_EQ(before.direction, after.direction);
  };
  ReferenceState<double> bad = good;
  bad.has_heading = true;
  bad.heading = SO2d::fromCosSinUnchecked(2, 0);
  const auto out = controller.command({0.02, 0}, SO2d(0), bad);
  EXPECT_EQ(out.status, Status::kInvalidHeading);
  EXPECT_EQ(out.command.speed, 0);
  EXPECT_EQ(out.command.yaw_rate, 0);
  unchanged();
  bad.heading = SO2d(0);
  bad.yaw_rate = std::nan("");
  EXPECT_EQ(controller.command({0.02, 0}, SO2d(0), bad).status, Status::kNonFiniteInput);
  unchanged();
  bad.yaw_rate = 1e300;
  EXPECT_EQ(controller.command({0.02, 0}, SO2d(0), bad).status, Status::kOutOfRange);
  unchanged();
}

// The default controller on the route, on the exact plant at 100 Hz: forwards (v ≥ 0) on the
// forward legs, backwards (v ≤ 0) on the reversed one; every law that takes a reference heading
// ends every turn in place within 0.3° of it (a zero-order hold on a yaw rate ramping at α lags
// by α h / 2, which the default's heading loop at k = 3 rad/s turns into α h / (2k) = 0.19°, one
// at 2 rad/s into 0.29°; without the reference's yaw rate a 1 rad/s turn would lag by 1/k rad,
// 19° to 29°), and ends the route within 2 mm
// (the 100 Hz loop's own first-order error, 1.2 mm on a Trajectory) and 0.1° of the last pose.
TEST(Route, TheControllerDrivesEveryLegAsTheRouteSays) {
  const Routed route = testRoute();
  const PiecewisePolynomiald reference = route.reference();
  for (const Law law : {Law::kGeometric, Law::kKanayama, Law::kSamson, Law::kLtv}) {
    ControllerConfigd config;
    config.law = law;
    config.period = 0.01;
    Controllerd controller(config);
    const Pose<double> start = route.poses().front();
    controller.reset(start.position, start.heading);
    const Unicycled plant(Disturbanced::none());
    Pose<double> pose = start;
    std::size_t turns = 0;
    const int n = static_cast<int>(std::ceil((route.duration() + 3) / config.period));
    for (int k = 0; k < n; ++k) {
      const double t = k * config.period;
      const auto out = controller.command(t, pose.position, pose.heading, reference);
      ASSERT_FALSE(isFault(out.status)) << int(law) << " " << t;
      const ReferenceState<double> ref = route.evaluate(t, Side::kRight);
      // in a turn in place (a stop) the position is held both ways, no faster than stop_speed
      const double slack = ref.velocity.norm() < config.stop_speed ? config.stop_speed : 0.0;
      if (law == Law::kGeometric && ref.direction == Direction::kForward) {
        ASSERT_GE(out.command.speed, -slack) << t;
      }
      if (law == Law::kGeometric && ref.direction == Direction::kBackward) {
        ASSERT_LE(out.command.speed, slack) << t;
      }
      pose = plant.exactStep(pose, out.command.speed, out.command.yaw_rate, config.period, t);
      for (const auto& leg : route.legs()) {  // the last sample of each turn
        const double end = leg.start + leg.duration, next = (k + 1) * config.period;
        if (leg.kind == Routed::Kind::kTurn && next >= end && next - config.period < end) {
          ++turns;
          EXPECT_LT(std::abs(angleBetween(route.evaluate(next).heading, pose.heading)), 0.3 * M_PI / 180)
              << int(law) << " turn ending at " << end;
        }
      }
    }
    EXPECT_EQ(turns, route.turns().size());
    EXPECT_LT((pose.position - route.poses().back().position).norm(), 2e-3) << int(law);
    EXPECT_LT(std::abs(angleBetween(pose.heading, route.poses().back().heading)), 0.1 * M_PI / 180) << int(law);
  }
}

}  // namespace unicycle::test

namespace unicycle::test {

// At a stop under a constant drift the robot can push back only along its heading: against a
// drift it has estimated above stop_speed the default controller faces it instead of the
// reference's heading, and stays within the stop tolerance (5 cm) of the end of a straight drive
// for 30 s against a drift across it. Holding the reference's heading, the drift (3 cm/s) would
// carry it past the tolerance within 2 s. (It does creep across: the heading's small error lets
// 25 mm through in those 30 s.)
TEST(Route, AtAStopTheDefaultFacesADriftBeforeTheReferenceHeading) {
  TrajectoryConstraintsd c = routeLimits();
  const Routed route({routePose(0, 0, 0), routePose(1.0, 0, 0)}, c);
  const PiecewisePolynomiald reference = route.reference();
  ControllerConfigd config;
  config.period = 0.01;
  Controllerd controller(config);
  controller.reset({0, 0}, SO2d(0));
  const Eigen::Vector2d drift(0, 0.03);  // across the path, 3 cm/s
  const Unicycled plant(Disturbanced::constant(drift));
  Pose<double> pose = route.poses().front();
  double worst_settled = 0;
  const double end = route.duration() + 30;
  for (int k = 0; k * config.period < end; ++k) {
    const double t = k * config.period;
    const auto out = controller.command(t, pose.position, pose.heading, reference);
    ASSERT_FALSE(isFault(out.status)) << t;
    pose = plant.exactStep(pose, out.command.speed, out.command.yaw_rate, config.period, t);
    if (t > route.duration())
      worst_settled = std::max(worst_settled, (pose.position - route.poses().back().position).norm());
  }
  EXPECT_LT(worst_settled, config.stop_tolerance);
  // facing against the drift (−y), not the reference's +x
  EXPECT_LT(std::abs(angleBetween(SO2d(-M_PI / 2), pose.heading)), 5 * M_PI / 180);
}

}  // namespace unicycle::test
