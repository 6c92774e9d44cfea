// Paths to trajectories: the geometry through the poses, every constraint at every sample, the
// reference it evaluates to, and the paper's law tracking it.
#include "support.hpp"

namespace unicycle::test {
namespace {

std::vector<Pose<double>> randomPoses(Random& rng, int n) {
  std::vector<Pose<double>> poses;
  Eigen::Vector2d p = rng.vector(-1, 1);
  double heading = rng.uniform(-M_PI, M_PI);
  for (int i = 0; i < n; ++i) {
    poses.push_back({p, SO2d(heading)});
    heading += rng.uniform(-1.5, 1.5);
    p += rng.uniform(0.3, 3.0) * Eigen::Vector2d(std::cos(heading), std::sin(heading));
    heading += rng.uniform(-0.8, 0.8);
  }
  return poses;
}

/// f() throws InvalidArgument whose message holds `needle`.
void expectNamed(const std::function<void()>& f, const std::string& needle) {
  try {
    f();
    FAIL() << "no error for " << needle;
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TrajectoryConstraintsd randomConstraints(Random& rng) {
  TrajectoryConstraintsd c;
  c.max_speed = rng.uniform(0.2, 3.0);
  c.max_acceleration = rng.uniform(0.2, 3.0);
  c.max_deceleration = rng.uniform(0.2, 3.0);
  if (rng.uniform(0, 1) < 0.8) c.max_centripetal_acceleration = rng.uniform(0.1, 2.0);
  if (rng.uniform(0, 1) < 0.5) c.max_yaw_rate = rng.uniform(0.3, 3.0);
  if (rng.uniform(0, 1) < 0.5) c.max_wheel_speed = rng.uniform(5.0, 40.0);
  c.end_speed = rng.uniform(0, 1) < 0.3 ? rng.uniform(0, 0.1) : 0.0;
  c.step = rng.uniform(0.005, 0.05);
  return c;
}

/// The trajectory, or null where only its end speed is refused (a path too short or too curved
/// for it); any other refusal fails the test.
std::unique_ptr<Trajectoryd> trajectoryOrEndSpeedRefused(const std::vector<Pose<double>>& poses,
                                                         const TrajectoryConstraintsd& c) {
  try {
    return std::make_unique<Trajectoryd>(poses, c);
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("end_speed"), std::string::npos) << e.what();
    return nullptr;
  }
}

TEST(Trajectory, EveryConstraintHoldsAtEverySample) {
  Random rng(101);
  int generated = 0;
  for (int i = 0; i < randomCases(300); ++i) {
    const auto poses = randomPoses(rng, 2 + i % 9);
    auto c = randomConstraints(rng);
    c.optimize_shape = i % 2 == 1;  // every constraint holds on a path shaped for time as well
    std::unique_ptr<Trajectoryd> tr;
    try {
      tr = std::make_unique<Trajectoryd>(poses, c);
    } catch (const InvalidArgument& e) {  // only an end speed the path is too short or too curved for
      ASSERT_NE(std::string(e.what()).find("end_speed"), std::string::npos) << e.what();
      continue;
    }
    ++generated;
    const auto& s = tr->samples();
    const double tol = 1e-9;
    for (std::size_t k = 0; k < s.size(); ++k) {
      const double v = s[k].speed, kappa = std::abs(s[k].curvature);
      ASSERT_GE(v, 0.0);
      ASSERT_LE(v, c.max_speed * (1 + tol));
      ASSERT_LE(v * v * kappa, c.max_centripetal_acceleration * (1 + tol));
      ASSERT_LE(v * kappa, c.max_yaw_rate * (1 + tol));
      ASSERT_LE(v * (1 + kappa * c.track_width / 2) / c.wheel_radius, c.max_wheel_speed * (1 + tol));
      if (k + 1 < s.size()) {
        ASSERT_LE(s[k].acceleration, c.max_acceleration * (1 + tol));
        ASSERT_GE(s[k].acceleration, -c.max_deceleration * (1 + tol));
        ASSERT_GT(s[k + 1].t, s[k].t);
        ASSERT_GT(s[k + 1].s, s[k].s);
        ASSERT_LE(s[k + 1].s - s[k].s, c.step * (1 + 1e-6));
      }
    }
    ASSERT_EQ(s.front().speed, c.start_speed);
    ASSERT_EQ(s.back().speed, c.end_speed);
  }
  EXPECT_GT(generated, randomCases(300) * 3 / 4);
}

TEST(Trajectory, PassesThroughThePosesAlongTheirHeadingsWithZeroCurvature) {
  Random rng(102);
  for (int i = 0; i < randomCases(100); ++i) {
    const auto poses = randomPoses(rng, 2 + i % 7);
    const Trajectoryd tr(poses, TrajectoryConstraintsd{});
    std::size_t found = 0;
    for (const auto& s : tr.samples()) {
      if (s.parameter != std::floor(s.parameter)) continue;
      const auto& pose = poses[static_cast<std::size_t>(s.parameter)];
      ASSERT_LT((tr.position(s) - pose.position).norm(), 1e-12);
      ASSERT_LT(std::abs(tr.heading(s).minus(pose.heading)), 1e-12);
      ++found;
    }
    ASSERT_EQ(found, poses.size());
    // Zero on both sides of every pose: the curvature is continuous along the whole path.
    const QuinticPathd path(poses);
    Eigen::Vector2d p, dp, ddp;
    for (std::size_t k = 0; k < path.segments(); ++k) {
      for (const double u : {0.0, 1.0}) {
        path.evaluate(k, u, p, dp, ddp);
        ASSERT_LT(std::abs(QuinticPathd::curvature(dp, ddp)), 1e-9) << k << " " << u;
      }
    }
  }
}

// Shaped for time (optimize_shape): never slower than the default shape, still through every
// pose along its heading, and the curvature still continuous: both segments at a pose have its
// curvature there. It is faster on most winding paths.
TEST(Trajectory, ShapedForTimeIsNoSlowerAndKeepsTheCurvatureContinuous) {
  Random rng(107);
  int faster = 0, cases = 0;
  for (int i = 0; i < randomCases(60); ++i) {
    const auto poses = randomPoses(rng, 3 + i % 6);
    auto c = randomConstraints(rng);
    c.end_speed = 0;
    if (!std::isfinite(c.max_centripetal_acceleration)) c.max_centripetal_acceleration = 1.0;
    const Trajectoryd plain(poses, c);
    c.optimize_shape = true;
    const Trajectoryd shaped(poses, c);
    ++cases;
    ASSERT_LE(shaped.duration(), plain.duration()) << i;
    faster += shaped.duration() < 0.99 * plain.duration();
    const auto& path = shaped.path();
    ASSERT_EQ(path.curvatures().size(), poses.size());
    Eigen::Vector2d p, dp, ddp, q, dq, ddq;
    for (std::size_t k = 0; k + 1 < path.segments(); ++k) {
      path.evaluate(k, 1.0, p, dp, ddp);
      path.evaluate(k + 1, 0.0, q, dq, ddq);
      ASSERT_LT((p - poses[k + 1].position).norm(), 1e-9) << i << " " << k;
      ASSERT_LT((q - poses[k + 1].position).norm(), 1e-12) << i << " " << k;
      ASSERT_LT(std::abs(SO2d::fromCosSin(dq.x(), dq.y()).minus(poses[k + 1].heading)), 1e-12);
      const double before = QuinticPathd::curvature(dp, ddp), after = QuinticPathd::curvature(dq, ddq);
      ASSERT_NEAR(before, path.curvatures()[k + 1], 1e-9 * (1 + std::abs(before))) << i << " " << k;
      ASSERT_NEAR(after, path.curvatures()[k + 1], 1e-9 * (1 + std::abs(after))) << i << " " << k;
    }
  }
  EXPECT_GT(faster, cases / 2);
}

TEST(Trajectory, EvaluatesToAConsistentReferenceState) {
  Random rng(103);
  for (int i = 0; i < randomCases(50); ++i) {
    const auto poses = randomPoses(rng, 3 + i % 5);
    const Trajectoryd tr(poses, randomConstraints(rng));
    const auto start = tr.evaluate(0.0), end = tr.evaluate(tr.duration());
    ASSERT_LT((start.position - poses.front().position).norm(), 1e-12);
    ASSERT_LT((end.position - poses.back().position).norm(), 1e-12);
    for (int k = 0; k < 200; ++k) {
      const double t = rng.uniform(0.01, tr.duration() - 0.01), h = 1e-5;
      const auto r = tr.evaluate(t);
      // Ẋ_d is the derivative of X_d, and ‖Ẋ_d‖ the profile's speed
      const Eigen::Vector2d fd = (tr.evaluate(t + h).position - tr.evaluate(t - h).position) / (2 * h);
      ASSERT_LT((fd - r.velocity).norm(), 2e-3 * (1 + r.velocity.norm())) << t;
    }
    // the PiecewisePolynomial form: the same states at the samples (the last one arriving: after
    // it, a trajectory that ends moving goes on along its tangent and its PiecewisePolynomial
    // stays at rest)
    const auto pp = tr.reference();
    const std::size_t last = tr.samples().size() - 1;
    for (std::size_t k = 0; k <= last; k = k == last ? last + 1 : std::min(k + 7, last)) {
      const double t = tr.samples()[k].t;
      const auto a = tr.evaluate(t), b = pp.evaluate(t, k == last ? Side::kLeft : Side::kRight);
      ASSERT_LT((a.position - b.position).norm(), 1e-9) << "sample " << k << " of " << tr.samples().size();
      ASSERT_LT((a.velocity - b.velocity).norm(), 1e-9)
          << "sample " << k << " of " << tr.samples().size() << " at t = " << t << ", speed " << tr.samples()[k].speed
          << ", parameter " << tr.samples()[k].parameter;
    }
  }
}

TEST(Trajectory, TheProfileConvergesAsTheStepShrinks) {
  // Time-optimal for the sampled path: a finer sampling changes the duration by less than 1 %.
  Random rng(104);
  for (int i = 0; i < randomCases(20); ++i) {
    const auto poses = randomPoses(rng, 4);
    auto c = randomConstraints(rng);
    c.end_speed = 0;
    c.step = 0.02;
    const double coarse = Trajectoryd(poses, c).duration();
    c.step = 0.0025;
    const double fine = Trajectoryd(poses, c).duration();
    EXPECT_NEAR(coarse, fine, 0.01 * fine) << i;
  }
}

TEST(Trajectory, RefusesBadInputNamingIt) {
  const std::vector<Pose<double>> two{{{0, 0}, SO2d(0)}, {{1, 0}, SO2d(0)}};
  expectNamed([&] { Trajectoryd({two[0]}, {}); }, "poses");
  expectNamed([&] { Trajectoryd({two[0], two[0]}, {}); }, "poses[1]");
  for (auto field : {&TrajectoryConstraintsd::max_speed, &TrajectoryConstraintsd::max_acceleration,
                     &TrajectoryConstraintsd::max_deceleration, &TrajectoryConstraintsd::max_centripetal_acceleration,
                     &TrajectoryConstraintsd::step}) {
    TrajectoryConstraintsd c;
    c.*field = -1;
    EXPECT_THROW(Trajectoryd(two, c), InvalidArgument);
  }
  TrajectoryConstraintsd c;
  c.start_speed = 2;
  expectNamed([&] { Trajectoryd(two, c); }, "start_speed");
  c = TrajectoryConstraintsd{};
  c.end_speed = 0.9;
  c.start_speed = 0.9;
  c.max_deceleration = 0.01;
  c.max_centripetal_acceleration = 1e-3;  // the middle of a straight path has κ = 0: it is feasible
  EXPECT_NO_THROW(Trajectoryd(two, c));
  c.step = 1e-6;
  expectNamed([&] { Trajectoryd(two, c); }, "step");
}

TEST(Trajectory, ThePapersLawTracksTheSquarePathAndNeverReverses) {
  const Trajectoryd tr = squarePathTrajectory();
  // From a start on it, the robot never drives backwards while the trajectory moves (at the
  // final stop it comes to rest: |v| below 1 mm/s), and after 2 s the error is the sampled loop's
  // own, first order in the period: 1.06 mm at 100 Hz, half that at 200 Hz.
  auto largestError = [&](double period) {
    SampledSimulationConfigd config;
    config.controller = ControllerConfigd::paper();
    config.controller.period = period;
    config.duration = tr.duration() + 10;
    const auto log = SampledSimulationd(config).run(tr.reference());
    double min_moving = 1e9, at_rest = 0, largest = 0;
    for (Eigen::Index k = 0; k < log.size(); ++k) {
      if (log.time(k) < tr.duration() - 0.1) min_moving = std::min(min_moving, log.speed(k));
      if (log.time(k) > tr.duration() + 2) at_rest = std::max(at_rest, std::abs(log.speed(k)));
      if (log.time(k) > 2) largest = std::max(largest, (log.position.row(k) - log.reference.row(k)).norm());
    }
    EXPECT_GE(min_moving, 0.0) << period;
    EXPECT_LT(at_rest, 1e-3) << period;
    return largest;
  };
  const double e100 = largestError(0.01), e200 = largestError(0.005);
  EXPECT_NEAR(e100 / e200, 2.0, 0.1);
  EXPECT_LT(e200, 1e-3);
  EXPECT_LT(e100, 1.2e-3);
}

}  // namespace
}  // namespace unicycle::test

namespace unicycle::test {
namespace {

TEST(Trajectory, RoundedCornersPassEachCornerAtTheStatedDeviation) {
  Random rng(105);
  for (int i = 0; i < randomCases(100); ++i) {
    std::vector<Eigen::Vector2d> points{rng.vector(-1, 1)};
    double heading = rng.uniform(-M_PI, M_PI);
    const int n = 3 + i % 5;
    for (int k = 1; k < n; ++k) {
      heading += rng.uniform(-2.8, 2.8);
      points.push_back(points.back() + rng.uniform(0.2, 3.0) * Eigen::Vector2d(std::cos(heading), std::sin(heading)));
    }
    const double max_deviation = rng.uniform(0.005, 0.3);
    const auto r = roundCorners(points, max_deviation);
    ASSERT_EQ(r.deviation.size(), points.size() - 2);
    ASSERT_EQ(r.poses.size(), 2 * points.size() - 2);
    const QuinticPathd path(r.poses);
    for (std::size_t c = 0; c + 2 < points.size(); ++c) {
      const Eigen::Vector2d corner = points[c + 1];
      const double short_side = std::min((points[c + 1] - points[c]).norm(), (points[c + 2] - points[c + 1]).norm());
      // at most the stated deviation, and exactly it unless a segment is too short for it
      ASSERT_LE(r.deviation[c], max_deviation * (1 + 1e-12));
      if (r.cut[c] < 0.45 * short_side * (1 - 1e-9)) {
        ASSERT_NEAR(r.deviation[c], max_deviation, 1e-12);
      }
      // the turn's segment (2c + 1) passes the corner at that distance: its closest point
      double closest = std::numeric_limits<double>::infinity();
      Eigen::Vector2d p, dp, ddp;
      for (int k = 0; k <= 4000; ++k) {
        path.evaluate(2 * c + 1, k / 4000.0, p, dp, ddp);
        closest = std::min(closest, (p - corner).norm());
      }
      ASSERT_NEAR(closest, r.deviation[c], 1e-6 * (1 + r.deviation[c])) << c;
    }
    // and it is a path the generator times
    const Trajectoryd tr(r.poses, TrajectoryConstraintsd{});
    ASSERT_GT(tr.duration(), 0.0);
  }
}

TEST(Trajectory, RoundCornersNamesWhatItCannotTurn) {
  const std::vector<Eigen::Vector2d> back{{0, 0}, {1, 0}, {0, 0.01}};
  expectNamed([&] { roundCorners(back, 0.1); }, "points[1]");
  expectNamed([] { roundCorners(std::vector<Eigen::Vector2d>{{0, 0}}, 0.1); }, "points");
  expectNamed([] { roundCorners(std::vector<Eigen::Vector2d>{{0, 0}, {1, 0}}, 0.0); }, "max_deviation");
  expectNamed([] { roundCorners(std::vector<Eigen::Vector2d>{{0, 0}, {0, 0}}, 0.1); }, "points[1]");
}

// The profile is the fastest over the sampled path: no sample's speed can be raised, because each
// is at one of the limits that involve it: the speed bound at its curvature (written out here
// from the constraints' definitions), the acceleration from the sample before, or the
// deceleration to the sample after.
TEST(Trajectory, EverySampleIsAtALimitThatBindsIt) {
  Random rng(211);
  int at_wheel_limit = 0;
  for (int i = 0; i < randomCases(200); ++i) {
    const auto poses = randomPoses(rng, 2 + i % 7);
    auto c = randomConstraints(rng);
    c.max_wheel_speed = rng.uniform(5.0, 40.0);
    c.track_width = rng.uniform(0.2, 0.8);
    c.optimize_shape = i % 3 == 2;
    const auto tr = trajectoryOrEndSpeedRefused(poses, c);
    if (!tr) continue;
    const auto& s = tr->samples();
    for (std::size_t k = 1; k + 1 < s.size(); ++k) {
      const double kappa = std::abs(s[k].curvature);
      double bound = c.max_speed;
      if (kappa > 0)
        bound = std::min({bound, std::sqrt(c.max_centripetal_acceleration / kappa), c.max_yaw_rate / kappa});
      const double wheel = c.max_wheel_speed * c.wheel_radius / (1 + kappa * c.track_width / 2);
      bound = std::min(bound, wheel);
      const double v2 = s[k].speed * s[k].speed, tol = 1e-9 * std::max(1.0, bound * bound);
      const bool at_bound = std::abs(s[k].speed - bound) <= 1e-9 * std::max(1.0, bound);
      const bool accelerating =
          std::abs(v2 - (s[k - 1].speed * s[k - 1].speed + 2 * c.max_acceleration * (s[k].s - s[k - 1].s))) <= tol;
      const bool decelerating =
          std::abs(v2 - (s[k + 1].speed * s[k + 1].speed + 2 * c.max_deceleration * (s[k + 1].s - s[k].s))) <= tol;
      ASSERT_TRUE(at_bound || accelerating || decelerating)
          << "case " << i << ", sample " << k << ": v = " << s[k].speed << " below its bound " << bound
          << " and free of the acceleration limits";
      if (at_bound && wheel == bound && wheel < c.max_speed) ++at_wheel_limit;
    }
  }
  EXPECT_GT(at_wheel_limit, 100);  // the wheel-speed bound binds in many samples
}

}  // namespace
}  // namespace unicycle::test

namespace unicycle::test {

// Points without headings (waypoints.hpp): the inner tangents solve WPILib's clamped-cubic system
// d_{i−1} + 4 d_i + d_{i+1} = 3 (P_{i+1} − P_{i−1}), the cubic through them is curvature-continuous
// (p' and p'' agree across each inner pose), each chosen heading is along its tangent, and the
// trajectory through them is no slower than either shape it chooses between.
TEST(Trajectory, PointsWithoutHeadingsTakeWpilibsSplineAndTheFasterShape) {
  const Pose<double> start{Eigen::Vector2d(0, 0), SO2d(0.2)}, end{Eigen::Vector2d(5, 0.5), SO2d(-0.3)};
  const std::vector<Eigen::Vector2d> points{{1.5, 1.0}, {3.0, -1.0}, {4.0, 0.2}};
  const auto d = cubicTangentsThrough(start, points, end);
  ASSERT_EQ(d.size(), 5u);
  std::vector<Eigen::Vector2d> p{start.position};
  p.insert(p.end(), points.begin(), points.end());
  p.push_back(end.position);
  for (std::size_t i = 1; i + 1 < p.size(); ++i)
    EXPECT_LT((d[i - 1] + 4 * d[i] + d[i + 1] - 3 * (p[i + 1] - p[i - 1])).norm(), 1e-12) << i;
  EXPECT_NEAR(d[0].norm(), 1.2 * (p[1] - p[0]).norm(), 1e-12);
  const auto poses = posesThrough(start, points, end);
  const auto cubic = QuinticPathd::cubic(poses, d);
  for (std::size_t i = 1; i + 1 < poses.size(); ++i) {
    EXPECT_NEAR(std::atan2(d[i].y(), d[i].x()), poses[i].heading.angle(), 1e-12) << i;
    Eigen::Vector2d pa, da, dda, pb, db, ddb;
    cubic.evaluate(i - 1, 1.0, pa, da, dda);
    cubic.evaluate(i, 0.0, pb, db, ddb);
    EXPECT_LT((pa - pb).norm() + (da - db).norm() + (dda - ddb).norm(), 1e-12) << i;
  }
  TrajectoryConstraintsd limits;
  limits.max_speed = 1.5;
  limits.max_acceleration = 1.0;
  limits.max_deceleration = 1.0;
  limits.max_centripetal_acceleration = 0.6;
  const auto chosen = trajectoryThrough(start, points, end, limits);
  TrajectoryConstraintsd shaped_limits = limits;
  shaped_limits.optimize_shape = true;
  const Trajectoryd shaped(poses, shaped_limits), along_cubic(cubic, poses, limits);
  // never slower than WPILib's path nor farther from the points, and the searched shape where it wins
  EXPECT_LE(chosen.duration(), along_cubic.duration());
  EXPECT_LE(chosen.strayFromPoses(), along_cubic.strayFromPoses());
  const bool shaped_wins =
      shaped.duration() < along_cubic.duration() && shaped.strayFromPoses() <= along_cubic.strayFromPoses();
  EXPECT_EQ(chosen.duration(), shaped_wins ? shaped.duration() : along_cubic.duration());
  EXPECT_EQ(chosen.path().isCubic(), !shaped_wins);
  // a point that is not finite is refused by name
  try {
    posesThrough(start, {Eigen::Vector2d(1, std::nan(""))}, end);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("points[0]"), std::string::npos) << e.what();
  }
}

}  // namespace unicycle::test
