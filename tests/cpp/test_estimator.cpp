#include "support.hpp"

#include <unsupported/Eigen/MatrixFunctions>

#include <complex>

namespace unicycle::test {
namespace {

template <class Scalar>
class EstimatorTest : public ::testing::Test {};
TYPED_TEST_SUITE(EstimatorTest, Scalars);

template <class S>
EstimatorGains<S> randomGains(Random& rng) {
  EstimatorGains<S> g;
  g.gamma1 = rng.spd(0.3, 1.5).cast<S>();
  g.gamma2 = rng.spd(0.02, 0.4).cast<S>();
  g.gamma1(1, 0) = g.gamma1(0, 1);
  g.gamma2(1, 0) = g.gamma2(0, 1);
  return g;
}

// Constant δ: z = (δ − δ̂, δ̇ − δ̂') obeys ż = A_Z z exactly, so along any closed-loop run
// z1(t) is the top half of exp(A_Z t) z(0).
TYPED_TEST(EstimatorTest, ErrorFollowsMatrixExponentialForConstantDisturbance) {
  using S = TypeParam;
  Random rng(11);
  for (int run = 0; run < 5; ++run) {
    SimulationConfig<S> config;
    config.estimator = randomGains<S>(rng);
    config.disturbance = Disturbance<S>::constant(rng.vector(-0.3, 0.3).cast<S>());
    config.disturbance_prior = rng.vector(-0.2, 0.2).cast<S>();
    config.rate_prior = rng.vector(-0.05, 0.05).cast<S>();
    config.initial_pose.position = rng.vector(-1, 1).cast<S>();
    config.initial_pose.heading = SO2<S>(S(rng.uniform(-3, 3)));
    config.duration = 40;
    config.step = S(0.01);
    const Circle<S> reference(Vector2<S>(0, 0), S(2), S(0.2));
    const auto log = ClosedLoopSimulation<S>(config).run(reference);

    const Matrix4<double> a = config.estimator.errorMatrix().template cast<double>();
    Vector4<double> z0;
    z0 << (config.disturbance.parameters - config.disturbance_prior).template cast<double>(),
        -config.rate_prior.template cast<double>();
    double worst = 0;
    for (Eigen::Index k = 0; k < log.size(); k += 97) {
      const Vector4<double> z = (a * double(log.time(k))).exp() * z0;
      const Eigen::Vector2d z1 = (log.disturbance.row(k) - log.estimate.row(k)).transpose().template cast<double>();
      worst = std::max(worst, (z1 - z.head<2>()).norm() / z0.norm());
    }
    EXPECT_LT(worst, pick<S>(1e-9, 1e-4)) << "run " << run;
  }
}

TYPED_TEST(EstimatorTest, PaperGainsGiveDoublePoleAtMinusQuarter) {
  using S = TypeParam;
  for (const auto& p : EstimatorGains<S>::paper().poles()) {
    EXPECT_NEAR(p.real(), S(-0.25), pick<S>(1e-6, 2e-3));  // a double root splits by √eps
    EXPECT_NEAR(p.imag(), S(0), pick<S>(1e-6, 2e-3));
  }
}

// The Controller's default keeps the paper's natural frequency (|p| = 0.25 rad/s) at damping
// 1/√2: the poles −0.25 (1 ± i)/√2, each of multiplicity two (one pair per axis).
TYPED_TEST(EstimatorTest, RobotGainsKeepThePapersFrequencyAtDampingOneOverRootTwo) {
  using S = TypeParam;
  for (const auto& p : EstimatorGains<S>::robot().poles()) {
    EXPECT_NEAR(std::abs(p), S(0.25), pick<S>(1e-9, 1e-5));
    EXPECT_NEAR(p.real(), S(-0.25 / std::sqrt(2.0)), pick<S>(1e-9, 1e-5));
  }
  EXPECT_EQ(ControllerConfig<S>().estimator.gamma1, EstimatorGains<S>::robot().gamma1);
  EXPECT_EQ(ControllerConfig<S>::paper().estimator.gamma1, EstimatorGains<S>::paper().gamma1);
  EXPECT_EQ(ControllerConfig<S>::paper().estimator.gamma2, EstimatorGains<S>::paper().gamma2);
}

TYPED_TEST(EstimatorTest, RejectsGainsThatAreNotSymmetricPositiveDefinite) {
  using S = TypeParam;
  auto message = [](const EstimatorGains<S>& g) {
    try {
      IIEstimator<S> e(g);
    } catch (const std::invalid_argument& ex) {
      return std::string(ex.what());
    }
    return std::string();
  };
  EstimatorGains<S> g;
  g.gamma1(0, 1) = S(0.2);  // not symmetric
  EXPECT_NE(message(g).find("gamma1"), std::string::npos);
  EXPECT_NE(message(g).find("symmetric"), std::string::npos);
  g = EstimatorGains<S>();
  g.gamma2(1, 1) = S(-0.1);  // indefinite
  EXPECT_NE(message(g).find("gamma2"), std::string::npos);
  EXPECT_NE(message(g).find("positive definite"), std::string::npos);
  g = EstimatorGains<S>();
  g.gamma1(0, 0) = std::numeric_limits<S>::quiet_NaN();
  EXPECT_NE(message(g).find("finite"), std::string::npos);
  EXPECT_THROW(EstimatorGains<S>::isotropic(S(0), S(1)), std::invalid_argument);
  EXPECT_THROW(SampledIIEstimator<S>(EstimatorGains<S>::paper(), S(0)), std::invalid_argument);
  EXPECT_THROW(SampledIIEstimator<S>(EstimatorGains<S>::paper(), std::numeric_limits<S>::infinity()),
               std::invalid_argument);
}

TYPED_TEST(EstimatorTest, ResetStartsAtThePrior) {
  using S = TypeParam;
  IIEstimator<S> e(EstimatorGains<S>::isotropic(S(0.8), S(0.1)));
  const Vector2<S> x(S(3), S(-2)), prior(S(0.1), S(0.2)), rate(S(-0.01), S(0.03));
  e.reset(x, prior, rate);
  EXPECT_LE((e.disturbance(x) - prior).cwiseAbs().maxCoeff(), Tol<S>::value);
  EXPECT_LE((e.disturbanceRate(x) - rate).cwiseAbs().maxCoeff(), Tol<S>::value);
  // A rejected reset changes nothing.
  const Vector4<S> before = e.state();
  EXPECT_THROW(e.reset(Vector2<S>(std::numeric_limits<S>::quiet_NaN(), 0)), std::invalid_argument);
  EXPECT_EQ(e.state(), before);
}

TYPED_TEST(EstimatorTest, DiscretePolesAreExponentialsOfContinuousPoles) {
  using S = TypeParam;
  Random rng(12);
  for (int i = 0; i < 20; ++i) {
    const auto gains = randomGains<S>(rng);
    const S h = S(rng.uniform(0.001, 0.5));
    const SampledIIEstimator<S> e(gains, h);
    const auto continuous = gains.poles();
    const auto discrete = e.discretePoles();
    // Each exp(λ h) is one of the discrete poles.
    for (const auto& l : continuous) {
      const std::complex<double> target = std::exp(std::complex<double>(l) * double(h));
      double nearest = 1e300;
      for (const auto& d : discrete) nearest = std::min(nearest, std::abs(std::complex<double>(d) - target));
      EXPECT_LT(nearest, pick<S>(1e-7, 2e-3));
    }
    for (const auto& d : discrete) EXPECT_LT(std::abs(d), S(1));
  }
}

// The firmware's exponential (taylorExponential, matrix_exponential.hpp) against Eigen's Padé
// approximants, on the estimators' augmented matrices [[A_Z, L], [0, 0]] h over the gains' and
// periods' range and on general matrices up to norm 50.
TEST(MatrixExponential, EqualsEigensToRounding) {
  Random rng(13);
  for (int i = 0; i < 200; ++i) {
    Eigen::Matrix<double, 6, 6> a = Eigen::Matrix<double, 6, 6>::Zero();
    if (i % 2 == 0) {
      const auto gains = randomGains<double>(rng);
      const double scale = std::pow(10.0, rng.uniform(-3, 3));
      a.topLeftCorner<4, 4>() = gains.errorMatrix() * scale;
      a.block<2, 2>(0, 4) = gains.gamma1 * scale;
      a.block<2, 2>(2, 4) = gains.gamma2 * scale;
      a *= rng.uniform(0.001, 0.1);
    } else {
      for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 6; ++c) a(r, c) = rng.uniform(-1, 1);
      a *= rng.uniform(0.01, 50) / a.cwiseAbs().colwise().sum().maxCoeff();
    }
    const Eigen::Matrix<double, 6, 6> expected = a.exp();
    const Eigen::Matrix<double, 6, 6> got = detail::taylorExponential<6>(a);
    EXPECT_LT((got - expected).norm(), 1e-13 * expected.norm()) << a;
    // exp(a) exp(−a) = I.
    EXPECT_LT((got * detail::taylorExponential<6>(-a) - Eigen::Matrix<double, 6, 6>::Identity()).norm(),
              1e-12 * got.norm() * detail::taylorExponential<6>(-a).norm());
  }
  EXPECT_TRUE(detail::taylorExponential<2>(Matrix2<double>::Constant(std::numeric_limits<double>::infinity()))
                  .array()
                  .isNaN()
                  .all());
}

// powersDecay tells a transition with its poles inside the unit circle from one with a pole on it
// or outside, also when the pole's modulus is 1 − 1e-12 or the transition is far from normal.
TEST(MatrixExponential, PowersDecayExactlyWhenThePolesAreInside) {
  const auto rotation = [](double modulus, double angle) {
    Matrix2<double> m;
    m << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
    return Matrix2<double>(modulus * m);
  };
  EXPECT_TRUE(detail::powersDecay<2>(rotation(0.99, 0.3)));
  EXPECT_TRUE(detail::powersDecay<2>(rotation(1 - 1e-12, 0.3)));
  Matrix2<double> quarter_turn;  // modulus exactly 1 (cos 0.3 and sin 0.3 round to a norm below 1)
  quarter_turn << 0, -1, 1, 0;
  EXPECT_FALSE(detail::powersDecay<2>(quarter_turn));
  EXPECT_FALSE(detail::powersDecay<2>(rotation(1.001, 0.3)));
  EXPECT_FALSE(detail::powersDecay<2>(Matrix2<double>::Identity().eval()));
  Matrix2<double> shear;  // poles 0.9, norm 1e4
  shear << 0.9, 1e4, 0, 0.9;
  EXPECT_TRUE(detail::powersDecay<2>(shear));
  shear(1, 1) = 1;
  EXPECT_FALSE(detail::powersDecay<2>(shear));
  EXPECT_FALSE(detail::powersDecay<2>(Matrix2<float>::Constant(std::nanf("")).eval()));
}

// The sampled-data estimator at 20 Hz on a circle, plant integrated exactly under zero-order
// hold with a constant disturbance: the estimate converges to δ with no steady-state error,
// although the robot turns during every period.
TYPED_TEST(EstimatorTest, SampledDataHasZeroSteadyStateErrorWhileTurning) {
  using S = TypeParam;
  const S h = S(0.05);
  const Vector2<S> delta(S(0.12), S(-0.07));
  const Unicycle<S> plant(Disturbance<S>::constant(delta));
  const GeometricTracker<S> tracker(TrackerGains<S>::paper());
  SampledIIEstimator<S> estimator(EstimatorGains<S>::paper(), h);
  const Circle<S> reference(Vector2<S>(0, 0), S(1.5), S(0.4));
  Pose<S> pose;
  pose.position = Vector2<S>(S(1.5), S(0));
  pose.heading = SO2<S>(S(1.0));
  estimator.reset(pose.position, pose.heading);
  S worst_tail = 0, min_turn = 1e9;
  const int steps = 4000;  // 200 s
  for (int k = 0; k < steps; ++k) {
    const S t = S(k) * h;
    const auto out = tracker.compute(pose.position, pose.heading, reference.evaluate(t), estimator.disturbance(),
                                     estimator.disturbanceRate());
    ASSERT_EQ(out.status, Status::kOk);
    pose = plant.exactStep(pose, out.speed, out.yaw_rate, h);
    ASSERT_EQ(estimator.update(pose.position, pose.heading, out.speed, out.yaw_rate), Status::kOk);
    if (k > steps - 200) {
      worst_tail = std::max(worst_tail, (estimator.disturbance() - delta).norm());
      min_turn = std::min(min_turn, std::abs(out.yaw_rate));
    }
  }
  EXPECT_GT(min_turn, S(0.3));  // the robot is turning at about 0.4 rad/s throughout
  EXPECT_LT(worst_tail, pick<S>(1e-9, 1e-4));
}

TYPED_TEST(EstimatorTest, SampledUpdateRejectsNonFiniteMeasurementAndKeepsState) {
  using S = TypeParam;
  SampledIIEstimator<S> e(EstimatorGains<S>::paper(), S(0.01));
  e.reset(Vector2<S>(S(1), S(2)), SO2<S>(S(0.3)), Vector2<S>(S(0.1), S(0)));
  ASSERT_EQ(e.update(Vector2<S>(S(1.01), S(2)), SO2<S>(S(0.3)), S(1), S(0)), Status::kOk);
  const Vector4<S> estimate = e.estimate(), eta = e.eta();
  const S nan = std::numeric_limits<S>::quiet_NaN();
  EXPECT_EQ(e.update(Vector2<S>(nan, S(2)), SO2<S>(S(0.3)), S(1), S(0)), Status::kNonFiniteInput);
  EXPECT_EQ(e.update(Vector2<S>(S(1), S(2)), SO2<S>(S(0.3)), std::numeric_limits<S>::infinity(), S(0)),
            Status::kNonFiniteInput);
  EXPECT_EQ(e.estimate(), estimate);
  EXPECT_EQ(e.eta(), eta);
}

// η̇ as eq. (6): compared with the estimate dynamics it implies, d/dt δ̂ = δ̂' + Γ1 (δ − δ̂).
// The estimator is exact for δ̈ = 0 (eq. 7). A drift turning at ω has δ̈ = −ω² δ, and with
// isotropic gains z1 = δ − δ̂ obeys z̈1 + γ1 ż1 + γ2 z1 = δ̈, so in closed loop, whatever the
// tracker does, |z1| settles at ω² |δ0| / √((γ2 − ω²)² + ω² γ1²).
TYPED_TEST(EstimatorTest, RotatingDriftLeavesThePredictedLag) {
  using S = TypeParam;
  for (double omega : {0.02, 0.1, 0.3}) {
    SimulationConfig<S> config;
    config.disturbance = Disturbance<S>::rotatingDrift(Vector2<S>(S(0.03), S(-0.04)), S(omega));
    config.duration = 160;
    config.step = S(0.02);
    const auto log = ClosedLoopSimulation<S>(config).run(references::circle<S>(Vector2<S>::Zero(), S(1), S(0.2)));
    const double g1 = 0.5, g2 = 0.0625, w2 = omega * omega;
    const double expected = w2 * 0.05 / std::sqrt((g2 - w2) * (g2 - w2) + w2 * g1 * g1);
    double lo = 1e9, hi = 0;
    for (Eigen::Index k = 0; k < log.size(); ++k) {
      if (log.time(k) < 120) continue;
      const double z = double((log.disturbance.row(k) - log.estimate.row(k)).norm());
      lo = std::min(lo, z);
      hi = std::max(hi, z);
    }
    EXPECT_NEAR(lo, expected, pick<S>(1e-3, 1e-2) * expected) << omega;
    EXPECT_NEAR(hi, expected, pick<S>(1e-3, 1e-2) * expected) << omega;
  }
}

TEST(EstimatorDerivative, ImpliesTheLinearErrorDynamics) {
  Random rng(13);
  for (int i = 0; i < randomCases(); ++i) {
    EstimatorGainsd g;
    g.gamma1 = rng.spd(0.1, 2);
    g.gamma2 = rng.spd(0.01, 1);
    const IIEstimatord e(g);
    const Vector4<double> eta(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    const Eigen::Vector2d x = rng.vector(-5, 5), vre1 = rng.vector(-1, 1), delta = rng.vector(-0.5, 0.5);
    const Eigen::Vector2d xdot = vre1 + delta;
    const Vector4<double> d = e.derivative(eta, x, vre1);
    const Eigen::Vector2d dhat_dot = d.head<2>() + g.gamma1 * xdot;
    const Eigen::Vector2d drate_dot = d.tail<2>() + g.gamma2 * xdot;
    const Eigen::Vector2d dhat = e.disturbance(eta, x), drate = e.disturbanceRate(eta, x);
    EXPECT_LT((dhat_dot - (drate + g.gamma1 * (delta - dhat))).norm(), 1e-12);
    EXPECT_LT((drate_dot - g.gamma2 * (delta - dhat)).norm(), 1e-12);
  }
}

}  // namespace
}  // namespace unicycle::test
