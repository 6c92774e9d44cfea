#include "support.hpp"

namespace unicycle::test {
namespace {

template <class Scalar>
class PlantTest : public ::testing::Test {};
TYPED_TEST_SUITE(PlantTest, Scalars);

// The exact step equals the limit of many RK4 steps, for every disturbance model, including
// yaw rates on both sides of the small-angle series.
TYPED_TEST(PlantTest, ExactStepIsTheLimitOfRk4) {
  using S = TypeParam;
  Random rng(31);
  const Disturbance<S> models[] = {Disturbance<S>::none(), Disturbance<S>::constant(Vector2<S>(S(0.1), S(-0.2))),
                                   Disturbance<S>::paper(),
                                   Disturbance<S>::rotatingDrift(Vector2<S>(S(0.2), S(-0.1)), S(0.3)),
                                   Disturbance<S>::rotatingDrift(Vector2<S>(S(-0.1), S(0.3)), S(-4e-3))};
  for (const auto& d : models) {
    const Unicycle<S> plant(d);
    for (double r : {0.0, 1e-7, -3e-4, 9.9e-3, 1.01e-2, 0.5, -2.0}) {
      Pose<S> p;
      p.position = rng.vector(-1, 1).cast<S>();
      p.heading = SO2<S>(S(rng.uniform(-3, 3)));
      const S v = S(rng.uniform(-1, 1)), h = S(0.1), t0 = S(rng.uniform(0, 3));
      const Pose<S> exact = plant.exactStep(p, v, S(r), h, t0);
      Pose<S> fine = p;
      for (int k = 0; k < 100; ++k) fine = plant.rk4Step(fine, v, S(r), h / 100, t0 + S(k) * h / 100);
      // Bound: the 100 rounded additions of the fine reference, 4 ulps of |X| each.
      EXPECT_LT((exact.position - fine.position).norm(), 400 * std::numeric_limits<S>::epsilon()) << r;
      EXPECT_TRUE(exact.heading.isApprox(fine.heading, Tol<S>::value));
    }
  }
}

TYPED_TEST(PlantTest, PaperSlipIsSidewaysAndProportionalToSpeed) {
  using S = TypeParam;
  const auto d = Disturbance<S>::speedProportionalSlip(S(0.1), S(0.3));
  const SO2<S> heading(S(0.8));
  const Vector2<S> slip = d(S(-2), heading);
  const Vector2<S> expected = S(2) * Vector2<S>(S(0.1) * -std::sin(S(0.8)), S(0.3) * std::cos(S(0.8)));
  EXPECT_LE((slip - expected).cwiseAbs().maxCoeff(), Tol<S>::value);
  EXPECT_EQ(d(S(0), heading), Vector2<S>::Zero());
}

TYPED_TEST(PlantTest, RotatingDriftKeepsItsMagnitudeAndTurnsAtItsRate) {
  using S = TypeParam;
  const Vector2<S> d0(S(0.03), S(0.04));
  const auto d = Disturbance<S>::rotatingDrift(d0, S(0.05));
  const SO2<S> heading(S(1.1));
  for (double t : {0.0, 1.0, 31.4159, 200.0}) {
    const Vector2<S> delta = d(S(0.7), heading, S(t));
    EXPECT_NEAR(delta.norm(), S(0.05), Tol<S>::value) << t;
    // The angle from δ0 is ω t (mod 2π), whatever the robot does.
    const S turned = std::atan2(d0.x() * delta.y() - d0.y() * delta.x(), d0.dot(delta));
    EXPECT_NEAR(turned, std::remainder(S(0.05 * t), S(2 * M_PI)), pick<S>(1e-12, 2e-5)) << t;
    EXPECT_EQ(delta, d(S(-3), SO2<S>(S(-2)), S(t)));
  }
  EXPECT_THROW(Disturbance<S>::rotatingDrift(d0, std::numeric_limits<S>::quiet_NaN()), std::invalid_argument);
}

TEST(References, SquareMatchesTableOne) {
  const double a = 0.15;
  const auto sq = references::square<double>();
  Random rng(32);
  for (int i = 0; i < 200; ++i) {
    const double t = rng.uniform(0, 120);
    Eigen::Vector2d expected, velocity;
    if (t <= 30) {
      expected << a * t, 0;
      velocity << a, 0;
    } else if (t <= 60) {
      expected << 30 * a, a * (t - 30);
      velocity << 0, a;
    } else if (t <= 90) {
      expected << a * (90 - t), 30 * a;
      velocity << -a, 0;
    } else {
      expected << 0, a * (120 - t);
      velocity << 0, -a;
    }
    const auto s = sq.evaluate(t);
    EXPECT_LT((s.position - expected).norm(), 1e-14);
    EXPECT_LT((s.velocity - velocity).norm(), 1e-15);
    EXPECT_EQ(s.acceleration, Eigen::Vector2d::Zero());
  }
  // Corners: the position is continuous, the velocity takes the side asked for.
  EXPECT_LT((sq.evaluate(30, Side::kLeft).position - Eigen::Vector2d(4.5, 0)).norm(), 1e-15);
  EXPECT_LT((sq.evaluate(30, Side::kRight).position - Eigen::Vector2d(4.5, 0)).norm(), 1e-15);
  EXPECT_EQ(sq.evaluate(30, Side::kLeft).velocity, Eigen::Vector2d(a, 0));
  EXPECT_EQ(sq.evaluate(30, Side::kRight).velocity, Eigen::Vector2d(0, a));
  EXPECT_EQ(sq.breakpoints(), (std::vector<double>{0, 30, 60, 90, 120}));
}

TEST(References, ParabolaMatchesTableTwo) {
  const double a = 0.05, b = 0.001;
  const auto p = references::parabola<double>();
  Random rng(33);
  for (int i = 0; i < 200; ++i) {
    const double t = rng.uniform(0, 100);
    Eigen::Vector2d x, v, acc;
    if (t <= 50) {
      x << a * t, b * t * t;
      v << a, 2 * b * t;
      acc << 0, 2 * b;
    } else {
      x << 100 * a - a * t, b * (100 - t) * (100 - t);
      v << -a, -2 * b * (100 - t);
      acc << 0, 2 * b;
    }
    const auto s = p.evaluate(t);
    EXPECT_LT((s.position - x).norm(), 1e-13);
    EXPECT_LT((s.velocity - v).norm(), 1e-14);
    EXPECT_LT((s.acceleration - acc).norm(), 1e-15);
  }
  EXPECT_LT((p.evaluate(50, Side::kLeft).velocity - Eigen::Vector2d(a, 100 * b)).norm(), 1e-15);
  EXPECT_LT((p.evaluate(50, Side::kRight).velocity - Eigen::Vector2d(-a, -100 * b)).norm(), 1e-15);
}

TEST(References, DerivativesAreDerivatives) {
  const Circled c(Eigen::Vector2d(1, -2), 1.7, 0.3, 0.4);
  const auto p = references::parabola<double>();
  for (double t : {3.0, 17.2, 49.0, 51.5, 80.0}) {
    const double eps = 1e-5;
    for (int which = 0; which < 2; ++which) {
      auto eval = [&](double s) { return which == 0 ? c.evaluate(s) : p.evaluate(s); };
      const auto mid = eval(t), plus = eval(t + eps), minus = eval(t - eps);
      EXPECT_LT((mid.velocity - (plus.position - minus.position) / (2 * eps)).norm(), 1e-8);
      EXPECT_LT((mid.acceleration - (plus.velocity - minus.velocity) / (2 * eps)).norm(), 1e-8);
    }
  }
  EXPECT_NEAR(c.evaluate(2.0).velocity.norm(), 1.7 * 0.3, 1e-15);
}

TEST(References, HoldAfterEndIsAtRest) {
  using PP = PiecewisePolynomiald;
  PP::Coefficients co = PP::Coefficients::Zero();
  co.col(1) << 1, 2;
  const PP p({PP::Segment{0, 2, co}}, AfterEnd::kHold);
  const auto s = p.evaluate(5);
  EXPECT_EQ(s.position, Eigen::Vector2d(2, 4));
  EXPECT_EQ(s.velocity, Eigen::Vector2d::Zero());
  EXPECT_EQ(p.evaluate(2, Side::kLeft).velocity, Eigen::Vector2d(1, 2));
}

TEST(References, RejectsBadSegments) {
  using PP = PiecewisePolynomiald;
  const PP::Coefficients co = PP::Coefficients::Zero();
  EXPECT_THROW(PP({}), std::invalid_argument);
  EXPECT_THROW(PP({PP::Segment{1, 1, co}}), std::invalid_argument);
  EXPECT_THROW(PP({PP::Segment{0, 1, co}, PP::Segment{1.5, 2, co}}), std::invalid_argument);
  EXPECT_THROW(Circled(Eigen::Vector2d::Zero(), -1, 1), std::invalid_argument);
  EXPECT_THROW(Circled(Eigen::Vector2d::Zero(), 1, 0), std::invalid_argument);
}

// Interpolation from samples reproduces what it can represent exactly: a quintic from
// (p, v, a), a cubic from (p, v), and a natural spline passes through the samples with
// continuous first and second derivatives.
TEST(References, FromSamplesReproducesPolynomials) {
  auto f = [](double t) {
    return Eigen::Vector2d(1 - 2 * t + 0.3 * std::pow(t, 5), 0.5 * t * t - 0.1 * std::pow(t, 4));
  };
  auto df = [](double t) { return Eigen::Vector2d(-2 + 1.5 * std::pow(t, 4), t - 0.4 * std::pow(t, 3)); };
  auto ddf = [](double t) { return Eigen::Vector2d(6 * std::pow(t, 3), 1 - 1.2 * t * t); };
  std::vector<double> ts{0, 0.4, 1.1, 1.5, 2.0};
  std::vector<Eigen::Vector2d> p, v, a;
  for (double t : ts) {
    p.push_back(f(t));
    v.push_back(df(t));
    a.push_back(ddf(t));
  }
  const auto quintic = references::fromSamples<double>(ts, p, v, a);
  for (double t : {0.1, 0.7, 1.3, 1.9}) {
    EXPECT_LT((quintic.evaluate(t).position - f(t)).norm(), 1e-12) << t;
    EXPECT_LT((quintic.evaluate(t).velocity - df(t)).norm(), 1e-11) << t;
    EXPECT_LT((quintic.evaluate(t).acceleration - ddf(t)).norm(), 1e-10) << t;
  }
  auto g = [](double t) { return Eigen::Vector2d(2 * t * t * t - t, 1 + t * t); };
  auto dg = [](double t) { return Eigen::Vector2d(6 * t * t - 1, 2 * t); };
  std::vector<Eigen::Vector2d> gp, gv;
  for (double t : ts) {
    gp.push_back(g(t));
    gv.push_back(dg(t));
  }
  const auto cubic = references::fromSamples<double>(ts, gp, gv);
  for (double t : {0.1, 0.7, 1.3, 1.9}) EXPECT_LT((cubic.evaluate(t).position - g(t)).norm(), 1e-12) << t;
  const auto spline = references::fromSamples<double>(ts, gp);
  for (std::size_t i = 0; i < ts.size(); ++i) EXPECT_LT((spline.evaluate(ts[i]).position - gp[i]).norm(), 1e-12);
  for (std::size_t i = 1; i + 1 < ts.size(); ++i) {
    const auto l = spline.evaluate(ts[i], Side::kLeft), r = spline.evaluate(ts[i], Side::kRight);
    EXPECT_LT((l.velocity - r.velocity).norm(), 1e-12);
    EXPECT_LT((l.acceleration - r.acceleration).norm(), 1e-11);
  }
  EXPECT_LT(spline.evaluate(0, Side::kRight).acceleration.norm(), 1e-12);  // natural end
  EXPECT_THROW(references::fromSamples<double>({0, 0}, {gp[0], gp[1]}), std::invalid_argument);
  EXPECT_THROW(references::fromSamples<double>({0, 1, 2}, {gp[0], gp[1]}), std::invalid_argument);
}

TEST(Simulation, TimeGridLandsOnEveryBreakpoint) {
  SimulationConfigd config = SimulationConfigd::paper(120);
  config.step = 0.007;  // 30 s is not a multiple of it
  const auto grid = ClosedLoopSimulationd(config).timeGrid(references::square<double>());
  for (double corner : {30.0, 60.0, 90.0, 120.0})
    EXPECT_NE(std::find(grid.begin(), grid.end(), corner), grid.end()) << corner;
  for (std::size_t k = 1; k < grid.size(); ++k) EXPECT_LE(grid[k] - grid[k - 1], 0.007 * (1 + 1e-12));
  config.step = 0.01;  // a whole number of steps per side: exactly 3000 each
  EXPECT_EQ(ClosedLoopSimulationd(config).timeGrid(references::square<double>()).size(), 12001u);
}

// RK4 with steps aligned to the corners is fourth order on the whole square, corners included:
// halving h divides the error by about 16 (an O(h) corner error would make it 2).
TEST(Simulation, FourthOrderConvergenceThroughTheSquaresCorners) {
  const auto reference = references::square<double>();
  auto final_state = [&](double h) {
    SimulationConfigd config = SimulationConfigd::paper(120);
    config.step = h;
    const auto log = ClosedLoopSimulationd(config).run(reference);
    const Eigen::Index n = log.size() - 1;
    return Eigen::Vector3d(log.position(n, 0), log.position(n, 1), log.heading(n));
  };
  const Eigen::Vector3d x1 = final_state(0.04), x2 = final_state(0.02), x3 = final_state(0.01);
  const double ratio = (x1 - x2).norm() / (x2 - x3).norm();
  EXPECT_GT(ratio, 12.0);
  EXPECT_LT(ratio, 20.0);
}

}  // namespace
}  // namespace unicycle::test
