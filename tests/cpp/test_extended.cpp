// Disturbances beyond the paper's model: the drive's errors in the plant, the estimator of a
// world drift, a body-frame slip and a yaw-rate bias, and the law that cancels them.
#include "support.hpp"

#include <cmath>
#include <limits>
#include <optional>

namespace unicycle::test {
namespace {

template <class S>
class ExtendedTest : public ::testing::Test {};
TYPED_TEST_SUITE(ExtendedTest, Scalars);

/// The drive of a robot with a 3 % larger right wheel, a 2 % wider track, a 60 ms wheel lag and a
/// yaw bias, on a 0.4 m track.
ActuatorErrorsd robotDrive(double lag) {
  ActuatorErrorsd a;
  a.track_width = 0.4;
  a.right_radius_scale = 1.03;
  a.left_radius_scale = 0.99;
  a.track_scale = 1.02;
  a.wheel_lag = lag;
  a.yaw_bias = 0.02;
  return a;
}

/// The plant's ODE (X, θ, w_left, w_right) by classical RK4 in `n` steps over h.
void fineRk4(const Unicycled& plant, Posed& pose, Eigen::Vector2d& wheels, double v, double r, double h, int n) {
  using State = Eigen::Matrix<double, 5, 1>;
  auto f = [&](const State& x) {
    const Eigen::Vector2d w = x.tail<2>();
    const Eigen::Vector2d rates = plant.delivered(w, v, r);
    const SO2d heading(x(2));
    State d;
    d.head<2>() = plant.velocity({x.head<2>(), heading}, rates.x());
    d(2) = rates.y();
    d.tail<2>() = plant.wheelRate(w, v, r);
    return d;
  };
  State x;
  x << pose.position, pose.heading.angle(), wheels;
  const double dt = h / n;
  for (int i = 0; i < n; ++i) {
    const State k1 = f(x), k2 = f(x + dt / 2 * k1), k3 = f(x + dt / 2 * k2), k4 = f(x + dt * k3);
    x += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  pose.position = x.head<2>();
  pose.heading = SO2d(x(2));
  wheels = x.tail<2>();
}

// The exact sampled step of a drive with errors (with and without a lag, every disturbance kind
// that depends on the delivered speed) is the limit of fine RK4 of the plant's ODE (8000 steps
// per period). To 1e-11: the rounding of 160 000 RK4 steps. Where the speed changes sign within
// a period |v| has a kink and RK4 is second order there: 1e-10 for that schedule (SciPy's
// adaptive DOP853 agrees to 1e-11 in pytest).
TEST(ActuatorErrors, ExactStepIsTheLimitOfFineRk4) {
  const Disturbanced kinds[] = {Disturbanced::none(), Disturbanced::paper(),
                                Disturbanced::bodySlip(Eigen::Vector2d(0.02, 0.1)),
                                Disturbanced::constant(Eigen::Vector2d(0.03, -0.01))};
#if defined(UNICYCLE_TEST_DOUBLE_ONLY)
  // The sanitizer build checks memory and undefined behaviour on one case of each branch; the
  // release build runs them all (at -O0 with the sanitizers they took 80 s).
  const double offsets[] = {0.1}, lags[] = {0.0, 0.06};
  const int kinds_run = 2;
#else
  const double offsets[] = {0.3, 0.1}, lags[] = {0.0, 0.06, 0.01};
  const int kinds_run = 4;
#endif
  for (double offset : offsets) {  // 0.1: v changes sign
    const double tolerance = offset > 0.2 ? 1e-11 : 1e-10;
    for (double lag : lags) {
      for (int kind_index = 0; kind_index < kinds_run; ++kind_index) {
        const Disturbanced& kind = kinds[kind_index];
        const Unicycled plant(kind.withActuators(robotDrive(lag)));
        Posed exact;
        exact.heading = SO2d(0.4);
        Eigen::Vector2d wheels_exact(0.1, 0.3);
        Posed fine = exact;
        Eigen::Vector2d wheels_fine = wheels_exact;
        for (int k = 0; k < 20; ++k) {  // a changing command, 0.1 s periods
          const double v = offset + 0.25 * std::sin(0.7 * k), r = 0.8 * std::cos(0.3 * k);
          exact = plant.exactStep(exact, wheels_exact, v, r, 0.1);
          fineRk4(plant, fine, wheels_fine, v, r, 0.1, 8000);
        }
        EXPECT_LT((exact.position - fine.position).norm(), tolerance) << "lag " << lag << " offset " << offset;
        EXPECT_LT(std::abs(exact.heading.minus(fine.heading)), 1e-11) << "lag " << lag;
        if (lag > 0) {
          EXPECT_LT((wheels_exact - wheels_fine).norm(), 1e-11) << "lag " << lag;
        }
      }
    }
  }
}

// A 3 % larger right wheel is a forward slip of 1.5 % of v and a yaw bias of 3 % v / b.
TEST(ActuatorErrors, OneWheelRadiusErrorIsAForwardSlipAndASpeedProportionalYawBias) {
  ActuatorErrorsd a;
  a.track_width = 0.3;
  a.right_radius_scale = 1.03;
  const Eigen::Vector2d delivered = a.delivered(0.4, 0.0);
  EXPECT_NEAR(delivered.x(), 1.015 * 0.4, 1e-15);
  EXPECT_NEAR(delivered.y(), 0.03 * 0.4 / 0.3, 1e-15);
  // A nominal drive delivers the command bit for bit.
  const ActuatorErrorsd nominal;
  EXPECT_EQ(nominal.delivered(0.37, -0.91), Eigen::Vector2d(0.37, -0.91));
}

TEST(ActuatorErrors, ValidateNamesTheFieldAndTheBound) {
  ActuatorErrorsd a;
  a.left_radius_scale = 0.2;
  const Problem problem = a.validate();
  EXPECT_EQ(problem.fieldName(), "actuators.left_radius_scale");
  EXPECT_NE(problem.message().find("[0.5, 2]"), std::string::npos);
  a = ActuatorErrorsd();
  a.wheel_lag = -1;
  EXPECT_EQ(a.validate().fieldName(), "actuators.wheel_lag");
  EXPECT_THROW(Unicycled(Disturbanced::none().withActuators(a)), std::invalid_argument);
}

/// The open-loop run of a held-command schedule through the exact plant, feeding the estimator.
template <class S, class Schedule>
SampledExtendedEstimator<S> runOpenLoop(const Disturbance<S>& disturbance, const EstimatorModel<S>& model, S h,
                                        int steps, Schedule&& schedule) {
  const Unicycle<S> plant(disturbance);
  SampledExtendedEstimator<S> estimator(EstimatorGains<S>::paper(), model, h);
  Pose<S> pose;
  pose.heading = SO2<S>(S(0.3));
  estimator.reset(pose.position, pose.heading);
  for (int k = 0; k < steps; ++k) {
    const Vector2<S> command = schedule(S(k) * h);
    pose = plant.exactStep(pose, command.x(), command.y(), h);
    typename SampledExtendedEstimator<S>::Snapshot next;
    EXPECT_EQ(estimator.propose(pose.position, pose.heading, command.x(), command.y(), false, next), Status::kOk);
    estimator.accept(next);
  }
  return estimator;
}

// On a circle the body slip is exciting: ĉ → c, and the drift estimate → 0 (there is none).
TYPED_TEST(ExtendedTest, BodySlipConvergesOnACircle) {
  using S = TypeParam;
  const Vector2<S> c(S(0.02), S(0.1));
  auto est = runOpenLoop<S>(Disturbance<S>::bodySlip(c), EstimatorModel<S>::extended(), S(0.01), 30000,
                            [](S) { return Vector2<S>(S(0.3), S(0.3)); });
  EXPECT_LT((est.estimate().body_slip - c).norm(), pick<S>(1e-9, 2e-4));
  EXPECT_LT(est.estimate().drift.norm(), pick<S>(1e-9, 2e-4));
}

// With a world drift as well, and the paper's slip (c = (0, 0.1)), both are told apart.
TYPED_TEST(ExtendedTest, DriftAndBodySlipAreToldApartWhenTheRobotTurns) {
  using S = TypeParam;
  const Vector2<S> c(S(0), S(0.1)), drift(S(0.03), S(-0.02));
  const Unicycle<S> slip_plant(Disturbance<S>::bodySlip(c));
  // The sum of two disturbances: step the slip plant, add the drift's displacement.
  SampledExtendedEstimator<S> est(EstimatorGains<S>::paper(), EstimatorModel<S>::extended(), S(0.01));
  Pose<S> pose;
  est.reset(pose.position, pose.heading);
  for (int k = 0; k < 40000; ++k) {
    const S v = S(0.3), r = S(0.25);
    pose = slip_plant.exactStep(pose, v, r, S(0.01));
    pose.position += drift * S(0.01);
    typename SampledExtendedEstimator<S>::Snapshot next;
    ASSERT_EQ(est.propose(pose.position, pose.heading, v, r, false, next), Status::kOk);
    est.accept(next);
  }
  EXPECT_LT((est.estimate().body_slip - c).norm(), pick<S>(1e-8, 5e-4));
  EXPECT_LT((est.estimate().drift - drift).norm(), pick<S>(1e-8, 5e-4));
  EXPECT_LT(est.estimate().drift_rate.norm(), pick<S>(1e-8, 5e-4));
}

// A straight line at constant speed does not excite the slip: its sum with the drift still
// converges (what is identifiable is δ̂_w + |v| R ĉ).
TYPED_TEST(ExtendedTest, OnAStraightLineTheSumConverges) {
  using S = TypeParam;
  const Vector2<S> c(S(0.05), S(0.1));
  const S v = S(0.4);
  auto est = runOpenLoop<S>(Disturbance<S>::bodySlip(c), EstimatorModel<S>::extended(), S(0.01), 8000,
                            [&](S) { return Vector2<S>(v, S(0)); });
  const SO2<S> heading(S(0.3));
  const Vector2<S> truth = v * (heading * c);
  // In float a position of 32 m rounds to 4 µm, 0.4 mm/s of residual velocity per period.
  EXPECT_LT((est.estimate().at(v, heading) - truth).norm(), pick<S>(1e-9, 1e-3));
}

// The yaw bias b0 + b1 v and the yaw scale s: every part converges when the speed and the yaw
// rate change. One wheel's radius makes all three (and a body slip along the heading).
TYPED_TEST(ExtendedTest, YawBiasAndScaleConvergeOnSO2) {
  using S = TypeParam;
  Disturbance<S> d;
  ActuatorErrors<S> a;
  a.yaw_bias = S(0.04);
  d.actuators = a;
  // b1 from a larger right wheel: 2 % on a 0.3 m track, b1 = 0.02/0.3 rad/m; its forward part
  // is a body slip c_x = 0.01.
  d.actuators.right_radius_scale = S(1.02);
  d.actuators.track_width = S(0.3);
  auto est = runOpenLoop<S>(d, EstimatorModel<S>::extended(), S(0.01), 200000, [](S t) {  // 2000 s
    return Vector2<S>(std::fmod(t, S(10)) < S(5) ? S(0.2) : S(0.5), S(0.3) * std::sin(S(0.2) * t));
  });
  // The right wheel's 2 % also scales r by 1 %: (s_r (v + r b/2) − (v − r b/2)) / b
  // = r (1 + 0.01) + 0.02 v / b: s = 0.01. Without the scale in the model it left a residue of
  // about 1 % of r in the bias (b0 within 4e-3, b1 within 1e-2).
  // The scale's mode is the slowest: r's 0.3 rad/s against r_s = 1 rad/s excite it weakly
  // (its error 2.5e-3 at 400 s, 8e-5 at 2000 s: about 0.002/s).
  EXPECT_NEAR(est.estimate().yaw_bias, S(0.04), S(1e-5));
  EXPECT_NEAR(est.estimate().yaw_bias_per_speed, S(0.02 / 0.3), S(2e-5));
  EXPECT_NEAR(est.estimate().yaw_scale, S(0.01), S(1.5e-4));
}

// A track the model gets 5 % too narrow (a servo pair's yaw gain of 0.95, θ̇ = 0.95 r) is the
// scale alone: s = −0.05. Turning in place at two rates, then driving straight, every estimate
// is exact; the bias b0 alone (the scale left out) learns −0.05 r of the turn and carries it
// into the straight, where it turns the robot at 0.05 rad/s.
TYPED_TEST(ExtendedTest, YawScaleOfATurnInPlaceIsNotABias) {
  using S = TypeParam;
  Disturbance<S> d;
  d.actuators.track_scale = S(1 / 0.95);
  const auto schedule = [](S t) {
    const S phase = std::fmod(t, S(20));
    return phase < S(5) ? Vector2<S>(S(0), S(1)) : phase < S(10) ? Vector2<S>(S(0), S(-0.5)) : Vector2<S>(S(0.3), S(0));
  };
  EstimatorModel<S> model = EstimatorModel<S>::extended();
  auto est = runOpenLoop<S>(d, model, S(0.01), 60000, schedule);
  EXPECT_NEAR(est.estimate().yaw_scale, S(-0.05), pick<S>(1e-6, 1e-4));
  EXPECT_NEAR(est.estimate().yaw_bias, S(0), pick<S>(1e-6, 1e-4));
  EXPECT_NEAR(est.estimate().yaw_bias_per_speed, S(0), pick<S>(1e-5, 1e-4));
  model.yaw_scale = false;
  auto without = runOpenLoop<S>(d, model, S(0.01), 59000, schedule);  // ends 0.5 s into a turn at −0.5 rad/s
  EXPECT_GT(std::abs(without.estimate().turnRate(S(0.3), S(0))), S(0.005));
  EXPECT_NEAR(est.estimate().turnRate(S(0.3), S(0)), S(0), pick<S>(1e-6, 1e-4));
}

// Not exciting: at one yaw rate and one speed only the sum b0 + b1 v + s r is identified, and it
// converges; the parts stay where the gradient left them.
TYPED_TEST(ExtendedTest, AtOneRateTheSumOfBiasAndScaleConverges) {
  using S = TypeParam;
  Disturbance<S> d;
  d.actuators.yaw_bias = S(0.03);
  d.actuators.track_scale = S(1 / 0.9);  // s = −0.1
  auto est =
      runOpenLoop<S>(d, EstimatorModel<S>::extended(), S(0.01), 20000, [](S) { return Vector2<S>(S(0.2), S(0.5)); });
  const auto e = est.estimate();
  EXPECT_NEAR(e.turnRate(S(0.2), S(0.5)), S(0.03 + 0.9 * 0.5), pick<S>(1e-7, 1e-4));
  EXPECT_GT(std::abs(e.yaw_scale + S(0.1)), S(0.01));  // the parts are not
}

TYPED_TEST(ExtendedTest, YawBiasAloneIsExact) {
  using S = TypeParam;
  Disturbance<S> d;
  d.actuators.yaw_bias = S(0.05);
  // Speeds of 0.1 and 0.8 m/s: regressors (1, v/v_s) 47° apart, the slower mode of the
  // normalised gradient at μ_b (1 − cos 47°)/2 ≈ 0.08 /s.
  EstimatorModel<S> model = EstimatorModel<S>::extended();
  model.yaw_scale = false;  // at one yaw rate b0 and s r are one (AtOneRateTheSumOfBiasAndScaleConverges)
  auto est = runOpenLoop<S>(d, model, S(0.01), 60000,
                            [](S t) { return Vector2<S>(std::fmod(t, S(10)) < S(5) ? S(0.1) : S(0.8), S(0.4)); });
  EXPECT_NEAR(est.estimate().yaw_bias, S(0.05), pick<S>(1e-9, 1e-4));
  EXPECT_NEAR(est.estimate().yaw_bias_per_speed, S(0), pick<S>(1e-9, 1e-4));
}

// The sampled form is exact over a held period: started at the true c with the true drift as
// prior, the estimates do not move, however far the robot turns within a period (h = 0.1 s,
// r = 2 rad/s: 11° per period).
TEST(ExtendedEstimator, SampledFormIsExactOverAHeldPeriod) {
  const Eigen::Vector2d c(0.03, 0.1);
  const Unicycled plant(Disturbanced::bodySlip(c));
  SampledExtendedEstimatord est(EstimatorGainsd::paper(), EstimatorModeld::extended(), 0.1);
  Posed pose;
  est.reset(pose.position, pose.heading);
  auto s = est.snapshot();
  s.body_slip = c;
  est.restore(s);
  for (int k = 0; k < 500; ++k) {
    const double v = 0.5 + 0.3 * std::sin(0.1 * k), r = 2.0 * std::cos(0.05 * k);
    pose = plant.exactStep(pose, v, r, 0.1);
    SampledExtendedEstimatord::Snapshot next;
    ASSERT_EQ(est.propose(pose.position, pose.heading, v, r, false, next), Status::kOk);
    est.accept(next);
  }
  EXPECT_LT((est.estimate().body_slip - c).norm(), 1e-13);
  EXPECT_LT(est.estimate().drift.norm(), 1e-13);
  EXPECT_LT(std::abs(est.estimate().yaw_bias), 1e-13);
}

// The measured turn Log(R_aᵀ R_b) is std::atan2's angle in each of its three branches (the asin
// series below 0.05 rad, the half-angle tangent's series below 0.1 rad, atan2 itself beyond), to
// a few units in the last place, in double and float, either sign, from any start heading; the
// arc's sin(φ)/φ and (1 − cos φ)/φ are those of that angle.
TYPED_TEST(ExtendedTest, MeasuredTurnIsTheAngleInEveryBranch) {
  using S = TypeParam;
  const S ulp = std::numeric_limits<S>::epsilon();
  for (const double start : {0.0, 0.7, -2.9, 3.1}) {
    for (const double phi : {1e-9, 1e-4, 0.01, 0.0499, 0.0501, 0.07, 0.0999, 0.1001, 0.5, 1.5, 3.0}) {
      for (const double sign : {1.0, -1.0}) {
        const SO2<S> a(static_cast<S>(start));
        const SO2<S> b = a * SO2<S>(static_cast<S>(sign * phi));
        const S sine = a.cos() * b.sin() - a.sin() * b.cos(), cosine = a.cos() * b.cos() + a.sin() * b.sin();
        const S expected = std::atan2(sine, cosine);
        const auto turn = SampledExtendedEstimator<S>::measuredTurn(a, b);
        EXPECT_LE(std::abs(turn.angle - expected), 4 * ulp * std::abs(expected)) << start << " " << sign * phi;
        // sin and cos of the measured angle are the measured sine and cosine (to rounding); a turn
        // below float's rounding is none, φ = 0: sin(φ)/φ = 1, (1 − cos φ)/φ = 0
        const S versine = cosine > 0 ? sine * sine / (1 + cosine) : 1 - cosine;  // 1 − cos φ, accurately
        const S along = expected == 0 ? S(1) : sine / expected, across = expected == 0 ? S(0) : versine / expected;
        EXPECT_LE(std::abs(turn.along - along), 8 * ulp) << start << " " << sign * phi;
        EXPECT_LE(std::abs(turn.across - across), 8 * ulp) << start << " " << sign * phi;
      }
    }
  }
}

// The swapping lemma, step by step: ξ⁰ − Ω c (the state's observer on the raw residual minus its
// response to the regressor, times the true c) is the paper's observer driven by w̄ − M c, which
// this test runs itself from the transition Φ and gain G.
// With the paper's gains the axes do not couple and the observer's step takes each row's own axis
// only; with a Γ1 that couples them it takes every product. Both are checked against Φ x + G w.
void swappingLemmaHolds(const EstimatorGainsd& gains);
TEST(ExtendedEstimator, SwappingLemmaHoldsAtEveryStep) {
  EstimatorGainsd coupled = EstimatorGainsd::paper();
  coupled.gamma1 << 0.5, 0.1, 0.1, 0.4;
  for (const EstimatorGainsd& gains : {EstimatorGainsd::paper(), coupled}) {
    SCOPED_TRACE(gains.gamma1(0, 1));
    swappingLemmaHolds(gains);
  }
}

void swappingLemmaHolds(const EstimatorGainsd& gains) {
  const Eigen::Vector2d c(0.03, 0.1), drift(0.02, -0.01);
  const Unicycled plant(Disturbanced::bodySlip(c));
  EstimatorModeld model;
  model.body_slip = true;
  SampledExtendedEstimatord est(gains, model, 0.01);
  const auto& observer = est.driftObserver();
  Posed pose;
  est.reset(pose.position, pose.heading);
  Eigen::Vector4d reference = Eigen::Vector4d::Zero();  // the paper's observer on w̄ − M c
  double worst = 0;
  for (int k = 0; k < 3000; ++k) {
    const double v = 0.3 + 0.1 * std::sin(0.01 * k), r = 0.4 * std::cos(0.007 * k);
    Posed next = plant.exactStep(pose, v, r, 0.01);
    next.position += drift * 0.01;
    const ArcIntegral<double> arc = arcIntegral(pose.heading, r, 0.01);
    const Eigen::Vector2d slip = std::abs(v) * (c.x() * arc.forward + c.y() * arc.left);  // h M c
    reference = observer.transition() * reference +
                observer.inputGain() * (next.position - pose.position - v * arc.forward - slip);
    SampledExtendedEstimatord::Snapshot s;
    ASSERT_EQ(est.propose(next.position, next.heading, v, r, false, s), Status::kOk);
    est.accept(s);
    worst = std::max(worst, (s.xi - s.omega * c - reference).norm());
    pose = next;
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_GT(reference.head<2>().norm(), 0.01);  // it estimates the drift
}

// The Lyapunov claims of the two gradients, on exact data: V = ‖c − ĉ‖² (and ‖β − β̂‖² of the
// yaw bias in its scaled coordinates) never increases, at any step, for μ h ≤ 1 (at 0.99, near
// the largest the model takes, and at the defaults); with the defaults both fall. (Near μ h = 1
// each step projects onto the present regression, and consecutive regressions of a slowly
// changing speed are nearly parallel: V still never increases but falls slowly.)
TEST(ExtendedEstimator, LyapunovFunctionsNeverIncrease) {
  const Eigen::Vector2d c(0.04, -0.08);
  Disturbanced d = Disturbanced::bodySlip(c);
  d.actuators.yaw_bias = 0.03;
  const Unicycled plant(d);
  for (double gain : {99.0, 0.0}) {
    EstimatorModeld model = EstimatorModeld::extended();
    model.drift = false;  // no observer transient: the regressions are exact
    if (gain > 0) model.body_slip_gain = model.yaw_bias_gain = gain;
    SampledExtendedEstimatord est(EstimatorGainsd::paper(), model, 0.01);
    Posed pose;
    est.reset(pose.position, pose.heading);
    double slip_v = c.squaredNorm(), yaw_v = 0.03 * 0.03;
    const double first_slip = slip_v, first_yaw = yaw_v;
    for (int k = 0; k < 20000; ++k) {
      const double v = 0.3 + 0.2 * std::sin(0.013 * k), r = 0.5 * std::cos(0.009 * k);
      pose = plant.exactStep(pose, v, r, 0.01);
      SampledExtendedEstimatord::Snapshot s;
      ASSERT_EQ(est.propose(pose.position, pose.heading, v, r, false, s), Status::kOk);
      est.accept(s);
      const double slip_next = (c - s.body_slip).squaredNorm();
      const Eigen::Vector3d beta_error(0.03 - s.yaw_bias.x(), -s.yaw_bias.y() * model.yaw_bias_speed,
                                       -s.yaw_scale * model.yaw_scale_rate);
      const double yaw_next = beta_error.squaredNorm();
      ASSERT_LE(slip_next, slip_v * (1 + 1e-12) + 1e-26) << k;  // up to rounding: ĉ reaches c to 1e-13
      ASSERT_LE(yaw_next, yaw_v * (1 + 1e-12) + 1e-26) << k;
      slip_v = slip_next;
      yaw_v = yaw_next;
    }
    if (gain == 0) {
      EXPECT_LT(slip_v, 1e-6 * first_slip);
      EXPECT_LT(yaw_v, 0.05 * first_yaw);  // b0 from b1: a slowly varying speed excites the split weakly
    }
  }
}

// With the drift component alone the estimator is the paper's (to rounding: it takes the turn
// from the two measured headings where the paper's takes the commanded r).
TEST(ExtendedEstimator, DriftAloneIsThePapersEstimator) {
  const Unicycled plant(Disturbanced::paper());
  EstimatorModeld model;  // drift only, but through the extended class
  SampledExtendedEstimatord est(EstimatorGainsd::paper(), model, 0.01);
  SampledIIEstimatord paper(EstimatorGainsd::paper(), 0.01);
  Posed pose;
  est.reset(pose.position, pose.heading);
  paper.reset(pose.position, pose.heading);
  double worst = 0;
  for (int k = 0; k < 5000; ++k) {
    const double v = 0.3, r = 0.5 * std::sin(0.01 * k);
    pose = plant.exactStep(pose, v, r, 0.01);
    SampledExtendedEstimatord::Snapshot next;
    ASSERT_EQ(est.propose(pose.position, pose.heading, v, r, false, next), Status::kOk);
    est.accept(next);
    ASSERT_EQ(paper.update(pose.position, pose.heading, v, r), Status::kOk);
    worst = std::max(worst, (est.estimate().drift - paper.disturbance()).norm() +
                                (est.estimate().drift_rate - paper.disturbanceRate()).norm());
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_GT(paper.disturbance().norm(), 0.01);  // it had something to estimate
}

// Held, the estimates stay bit for bit and only the anchor moves; the model validates μ h ≤ 1.
// With isotropic gains the slip's second column of Ω (and of Ψ_f) is J times its first at every
// step, and propose() updates the first alone. Against the general form (the same gains but for
// one part in 1e13 on one axis, which it takes whole): the same estimates to 1e-10 over a run with
// slip, drift and turns, and the pairing exact at every step. A restored state that is not paired
// is carried by the general form: its unpaired part decays as Φᵏ instead of being dropped.
TEST(ExtendedEstimator, IsotropicGainsPairTheSlipsColumnsAndKeepTheGeneralFormsEstimates) {
  EstimatorGainsd nearly = EstimatorGainsd::paper();
  nearly.gamma1(1, 1) *= 1 + 1e-13;
  const Eigen::Vector2d c(0.03, 0.1), drift(0.02, -0.01);
  const Unicycled plant(Disturbanced::bodySlip(c));
  SampledExtendedEstimatord paired(EstimatorGainsd::paper(), EstimatorModeld::extended(), 0.01);
  SampledExtendedEstimatord general(nearly, EstimatorModeld::extended(), 0.01);
  Posed pose;
  paired.reset(pose.position, pose.heading);
  general.reset(pose.position, pose.heading);
  double worst = 0;
  SampledExtendedEstimatord::Snapshot s;
#if defined(UNICYCLE_TEST_FLOAT)
  // in float as well: the pairing is exact in either precision
  SampledExtendedEstimatorf paired_float(EstimatorGainsf::paper(), EstimatorModelf::extended(), 0.01f);
  paired_float.reset(Eigen::Vector2f::Zero(), SO2f());
  SampledExtendedEstimatorf::Snapshot s_float;
#endif
  for (int k = 0; k < 3000; ++k) {
    const double v = 0.3 + 0.1 * std::sin(0.01 * k), r = 0.4 * std::cos(0.007 * k);
    Posed next = plant.exactStep(pose, v, r, 0.01);
    next.position += drift * 0.01;
    ASSERT_EQ(paired.propose(next.position, next.heading, v, r, false, s), Status::kOk);
    paired.accept(s);
    ASSERT_TRUE(s.isStructured()) << k;
#if defined(UNICYCLE_TEST_FLOAT)
    ASSERT_EQ(paired_float.propose(next.position.cast<float>(), SO2f(static_cast<float>(next.heading.angle())),
                                   static_cast<float>(v), static_cast<float>(r), false, s_float),
              Status::kOk);
    paired_float.accept(s_float);
    ASSERT_TRUE(s_float.isStructured()) << k;
#endif
    ASSERT_EQ(general.propose(next.position, next.heading, v, r, false, s), Status::kOk);
    general.accept(s);
    const auto a = paired.estimate(), b = general.estimate();
    worst = std::max(
        {worst, (a.drift - b.drift).norm(), (a.drift_rate - b.drift_rate).norm(), (a.body_slip - b.body_slip).norm()});
    pose = next;
  }
  EXPECT_LT(worst, 1e-10);
  EXPECT_LT((paired.estimate().body_slip - c).norm(), 1e-3);  // and it estimates the slip
  // A restored state whose second column is not paired: both forms carry it alike.
  SampledExtendedEstimatord::Snapshot unpaired = paired.snapshot();
  unpaired.omega(0, 1) += 0.5;
  EXPECT_FALSE(unpaired.isStructured());
  paired.restore(unpaired);
  general.restore(unpaired);
  for (int k = 0; k < 100; ++k) {
    Posed next = plant.exactStep(pose, 0.3, 0.2, 0.01);
    ASSERT_EQ(paired.propose(next.position, next.heading, 0.3, 0.2, false, s), Status::kOk);
    paired.accept(s);
    ASSERT_EQ(general.propose(next.position, next.heading, 0.3, 0.2, false, s), Status::kOk);
    general.accept(s);
    pose = next;
  }
  EXPECT_NEAR(paired.snapshot().omega(0, 1), general.snapshot().omega(0, 1), 1e-10);
  EXPECT_GT(std::abs(paired.snapshot().omega(0, 1) + paired.snapshot().omega(1, 0)), 0.1);  // still unpaired
}

TEST(ExtendedEstimator, HoldKeepsTheEstimatesAndModelIsValidated) {
  SampledExtendedEstimatord est(EstimatorGainsd::paper(), EstimatorModeld::extended(), 0.01);
  est.reset(Eigen::Vector2d(0, 0), SO2d(0), Eigen::Vector2d(0.1, 0.2));
  SampledExtendedEstimatord::Snapshot next;
  ASSERT_EQ(est.propose(Eigen::Vector2d(5, 5), SO2d(1), 0.3, 0.1, true, next), Status::kOk);
  EXPECT_EQ(next.xi, est.snapshot().xi);
  EXPECT_EQ(next.body_slip, est.snapshot().body_slip);
  EXPECT_EQ(next.position, Eigen::Vector2d(5, 5));
  EstimatorModeld bad = EstimatorModeld::extended();
  bad.body_slip_gain = 200;
  EXPECT_EQ(bad.validate(0.01).fieldName(), "estimator_model.body_slip_gain");
  bad = EstimatorModeld::extended();
  bad.max_body_slip = 0.95;
  EXPECT_EQ(bad.validate(0.01).fieldName(), "estimator_model.max_body_slip");
  EXPECT_THROW(Controllerd{[&] {
                 ControllerConfigd c;
                 c.estimator_model = bad;
                 return c;
               }()},
               std::invalid_argument);
}

// The drive's lag learned from the heading's rate (EstimatorModel::yaw_lag, docs/design-notes.md,
// "The drive's lag"): wheels lagging by τ under a speed and a yaw rate that change all the time.
// τ̂ is within 3 % of τ from 100 s on, and below 1e-3 s without a lag; ṙ_s ≤ 0 and a lag_evidence
// outside [0, max_actuator_lag] are refused.
TEST(ExtendedEstimator, YawLagLearnsTheDrivesLagFromTheHeadingsRate) {
  for (const double tau : {0.05, 0.1, 0.0}) {
    ActuatorErrorsd drive;
    drive.wheel_lag = tau;
    const Unicycled plant(Disturbanced::actuatorsOnly(drive));
    EstimatorModeld model = EstimatorModeld::extended();
    model.yaw_lag = true;
    SampledExtendedEstimatord est(EstimatorGainsd::robot(), model, 0.01);
    Posed pose;
    pose.heading = SO2d(0.3);
    Eigen::Vector2d wheels = Eigen::Vector2d::Zero();
    est.reset(pose.position, pose.heading);
    SampledExtendedEstimatord::Snapshot next;
    for (int k = 0; k < 15000; ++k) {
      const double t = 0.01 * k, v = 0.3 + 0.2 * std::sin(0.5 * t), r = 0.5 * std::sin(t);
      pose = plant.exactStep(pose, wheels, v, r, 0.01);
      ASSERT_EQ(est.propose(pose.position, pose.heading, v, r, false, next), Status::kOk);
      est.accept(next);
      if (t < 100) continue;
      if (tau > 0) {
        ASSERT_NEAR(est.estimate().actuator_lag, tau, 0.03 * tau) << t;
      } else {
        ASSERT_LT(est.estimate().actuator_lag, 1e-3) << t;
      }
    }
  }
  EstimatorModeld bad = EstimatorModeld::robot();
  bad.yaw_lag_acceleration = 0;
  EXPECT_EQ(bad.validate(0.01).fieldName(), "estimator_model.yaw_lag_acceleration");
  for (const double evidence : {-0.01, 0.3}) {
    bad = EstimatorModeld::robot();
    bad.lag_evidence = evidence;
    EXPECT_EQ(bad.validate(0.01).fieldName(), "estimator_model.lag_evidence") << evidence;
  }
  const EstimatorModeld byDefault = ControllerConfigd{}.estimator_model;  // robot(): both sources
  EXPECT_TRUE(byDefault.yaw_lag && byDefault.actuator_lag);
  EXPECT_FALSE(EstimatorModeld::extended().yaw_lag || EstimatorModeld::extended().actuator_lag);
}

/// A random state of the law with a random estimate beyond the paper's.
struct LawCase {
  Eigen::Vector2d position;
  SO2d heading;
  ReferenceState<double> reference;
  DisturbanceEstimated estimate;
};
LawCase randomCase(std::mt19937_64& rng, bool extended) {
  std::uniform_real_distribution<double> u(-1, 1);
  LawCase c;
  c.position = Eigen::Vector2d(u(rng), u(rng));
  c.heading = SO2d(3 * u(rng));
  c.reference.position = Eigen::Vector2d(u(rng), u(rng));
  c.reference.velocity = Eigen::Vector2d(0.5 * u(rng), 0.5 * u(rng));
  c.reference.acceleration = Eigen::Vector2d(0.3 * u(rng), 0.3 * u(rng));
  c.estimate.drift = Eigen::Vector2d(0.1 * u(rng), 0.1 * u(rng));
  c.estimate.drift_rate = Eigen::Vector2d(0.05 * u(rng), 0.05 * u(rng));
  if (extended) {
    c.estimate.body_slip = Eigen::Vector2d(0.3 * u(rng), 0.3 * u(rng));
    c.estimate.yaw_bias = 0.1 * u(rng);
    c.estimate.yaw_bias_per_speed = 0.2 * u(rng);
    c.estimate.yaw_scale = 0.2 * u(rng);
  }
  return c;
}

/// The law at the state of `c` moved by dt along the motion it predicts (Ẋ = v R e1 + δ̂,
/// θ̇ = (1 + ŝ) r + b̂0 + b̂1 v, the reference and the drift moving), the command held.
TrackerOutput<double> alongThePrediction(const GeometricTrackerd& tracker, const LawCase& c, double dt) {
  const auto out0 = tracker.compute(detail::CheckedInputs{}, c.position, c.heading, c.reference, c.estimate, c.heading,
                                    HeadingHold::kWhenDegenerate);
  const double rho = c.estimate.turnRate(out0.speed, out0.yaw_rate);
  LawCase m = c;
  m.position = c.position + dt * (out0.speed * c.heading.forward() + c.estimate.at(out0.speed, c.heading));
  m.heading = c.heading.plus(dt * rho);
  m.reference.position = c.reference.position + dt * c.reference.velocity;
  m.reference.velocity = c.reference.velocity + dt * c.reference.acceleration;
  m.estimate.drift = c.estimate.drift + dt * c.estimate.drift_rate;
  return tracker.compute(detail::CheckedInputs{}, m.position, m.heading, m.reference, m.estimate, m.heading,
                         HeadingHold::kWhenDegenerate);
}

// With ĉ = 0 and b̂ = 0 the extended law is the paper's.
TEST(ExtendedLaw, WithoutSlipOrBiasIsThePapersLaw) {
  std::mt19937_64 rng(11);
  for (auto mode : {HeadingMode::kBidirectional, HeadingMode::kForwardOnly}) {
    const GeometricTrackerd tracker(TrackerGainsd::paper(), GeometricTrackerd::defaultMinimumSpeed(), mode);
    for (int i = 0; i < randomCases(); ++i) {
      const LawCase c = randomCase(rng, false);
      const auto paper = tracker.compute(c.position, c.heading, c.reference, c.estimate.drift, c.estimate.drift_rate);
      const auto ext = tracker.compute(detail::CheckedInputs{}, c.position, c.heading, c.reference, c.estimate,
                                       c.heading, HeadingHold::kWhenDegenerate);
      ASSERT_EQ(paper.status, ext.status);
      EXPECT_NEAR(paper.speed, ext.speed, 1e-14);
      EXPECT_NEAR(paper.yaw_rate, ext.yaw_rate, 1e-12);
      EXPECT_NEAR(paper.desired_yaw_rate, ext.desired_yaw_rate, 1e-12);
      EXPECT_LT((paper.u_dot - ext.u_dot).norm(), 1e-13);
    }
  }
}

// The fixed points hold: v = uᵀ R e1 with u = u0 − |v| R ĉ; u̇ is the time derivative of u along
// the motion the law predicts (Ẋ = v R e1 + δ̂, θ̇ = r + b̂0 + b̂1 v, the reference moving), and
// r_d the rate of R_d's angle along it; both checked by central differences.
/// The checks of the two tests below at the state of `c`: (1 + k̂) v = uᵀ R e1, and u̇ and r_d
/// by central differences along the motion the law predicts. The commanded v when they were made,
/// nothing where the state is skipped (‖u‖ near 0, or v changing sign within the differences:
/// |v| is not differentiable at v = 0).
std::optional<double> fixedPointsAndDerivativesHold(const GeometricTrackerd& tracker, const LawCase& c, int i) {
  const auto at = [&](double dt) { return alongThePrediction(tracker, c, dt); };
  const auto out = at(0);
  if (out.status != Status::kOk || out.u.norm() < 0.05) return std::nullopt;
  EXPECT_NEAR((1 + c.estimate.speed_scale) * out.speed, out.u.dot(c.heading.forward()), 1e-14) << i;
  const auto ahead = at(1e-6), behind = at(-1e-6);
  if (ahead.speed * behind.speed <= 0) return std::nullopt;
  const Eigen::Vector2d u_dot = (ahead.u - behind.u) / 2e-6;
  EXPECT_LT((u_dot - out.u_dot).norm(), 1e-6 * (1 + out.u_dot.norm())) << i;
  const double rd = ahead.desired_heading.minus(behind.desired_heading) / 2e-6;
  EXPECT_NEAR(rd, out.desired_yaw_rate, 1e-6 * (1 + std::abs(rd))) << i;
  return out.speed;
}

TEST(ExtendedLaw, FixedPointsAndDerivativesHoldAtRandomStates) {
  std::mt19937_64 rng(12);
  const GeometricTrackerd tracker(TrackerGainsd::paper());
  int checked = 0;
  for (int i = 0; i < randomCases(); ++i)
    checked += fixedPointsAndDerivativesHold(tracker, randomCase(rng, true), i).has_value();
  EXPECT_GT(checked, randomCases() / 2);
}

// With a speed scale k̂ (the robot delivers (1 + k̂) v along its heading) the fixed points hold
// as above with uᵀ R e1 = (1 + k̂) v, and u̇ and r_d are again the derivatives along the motion the
// law predicts (Ẋ = (1 + k̂) v R e1 + δ̂_w + |v| R ĉ), both ways of driving.
TEST(ExtendedLaw, FixedPointsAndDerivativesHoldWithASpeedScale) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> u(-1, 1);
  const GeometricTrackerd tracker(TrackerGainsd::paper());
  int checked = 0, backwards = 0;
  for (int i = 0; i < randomCases(); ++i) {
    LawCase c = randomCase(rng, true);
    c.estimate.speed_scale = 0.3 * u(rng);
    if (const auto speed = fixedPointsAndDerivativesHold(tracker, c, i)) {
      ++checked;
      backwards += *speed < 0;
    }
  }
  EXPECT_GT(checked, randomCases() / 2);
  EXPECT_GT(backwards, randomCases() / 8);
}

// The lead of the wheels' lag: with τ̂ the law commands v + τ̂ v̇, v̇ the rate of the v it asks for
// along the motion it predicts (by central differences, with τ̂ = 0), and leaves everything else
// as it was; in the forward-only mode the lead never makes v negative.
TEST(ExtendedLaw, TheLagsLeadIsTheLagTimesTheLawsAcceleration) {
  std::mt19937_64 rng(13);
  const GeometricTrackerd tracker(TrackerGainsd::paper());
  const GeometricTrackerd forward(TrackerGainsd::paper(), GeometricTrackerd::defaultMinimumSpeed(),
                                  HeadingMode::kForwardOnly);
  int checked = 0;
  for (int i = 0; i < randomCases(); ++i) {
    LawCase c = randomCase(rng, true);
    c.estimate.actuator_lag = 0;
    const auto at = [&](double dt) { return alongThePrediction(tracker, c, dt); };
    const auto out = at(0);
    if (out.status != Status::kOk || out.u.norm() < 0.05) continue;
    const auto ahead = at(1e-6), behind = at(-1e-6);
    if (ahead.speed * behind.speed <= 0) continue;  // |v| is not differentiable at v = 0
    const double v_dot = (ahead.speed - behind.speed) / 2e-6;
    DisturbanceEstimate<double> lagging = c.estimate;
    lagging.actuator_lag = 0.07;
    const auto lead = tracker.compute(detail::CheckedInputs{}, c.position, c.heading, c.reference, lagging, c.heading,
                                      HeadingHold::kWhenDegenerate);
    EXPECT_NEAR(lead.speed, out.speed + 0.07 * v_dot, 1e-7 * (1 + std::abs(v_dot))) << i;
    // (to rounding: each call site is inlined and contracted on its own)
    EXPECT_NEAR(lead.yaw_rate, out.yaw_rate, 1e-12 * (1 + std::abs(out.yaw_rate)));
    EXPECT_NEAR(lead.desired_yaw_rate, out.desired_yaw_rate, 1e-12 * (1 + std::abs(out.desired_yaw_rate)));
    EXPECT_LT((lead.u - out.u).norm(), 1e-12 * (1 + out.u.norm()));
    EXPECT_LT((lead.u_dot - out.u_dot).norm(), 1e-12 * (1 + out.u_dot.norm()));
    lagging.actuator_lag = 1.0;  // the largest: a lead that would reverse is clipped at rest
    EXPECT_GE(forward
                  .compute(detail::CheckedInputs{}, c.position, c.heading, c.reference, lagging, c.heading,
                           HeadingHold::kWhenDegenerate)
                  .speed,
              0.0);
    ++checked;
  }
  EXPECT_GT(checked, randomCases() / 2);
}

/// The Controller on a reference through the exact plant with a disturbance: RMS position error
/// after `settle` seconds; the estimate at the end into `final` when given.
template <class Ref>
double settledError(const Disturbanced& disturbance, const EstimatorModeld& model, const Ref& reference,
                    double duration, double settle, Posed pose, DisturbanceEstimated* final = nullptr) {
  ControllerConfigd config;
  config.estimator_model = model;
  Controllerd controller(config);
  const Unicycled plant(disturbance);
  Eigen::Vector2d wheels = Eigen::Vector2d::Zero();
  controller.reset(pose.position, pose.heading);
  double sum = 0;
  int count = 0;
  const int n = static_cast<int>(duration / config.period);
  for (int k = 0; k <= n; ++k) {
    const double t = k * config.period;
    const auto ref = reference.evaluate(t, Side::kRight);
    if (t >= settle) {
      sum += (pose.position - ref.position).squaredNorm();
      ++count;
    }
    const auto out = controller.command(pose.position, pose.heading, ref);
    EXPECT_EQ(isFault(out.status), false);
    pose = plant.exactStep(pose, wheels, out.command.speed, out.command.yaw_rate, config.period);
  }
  if (final) *final = controller.estimate();
  return std::sqrt(sum / count);
}

// The extended estimates' targets as claims: with the paper's slip on a circle the paper's estimator leaves
// about 19 mm and the extended one under 0.1 mm; a 3 % radius error on one wheel under 0.5 mm.
TEST(ExtendedController, RemovesTheBodySlipAndTheRadiusErrorOnACircle) {
  const Circle<double> circle(Eigen::Vector2d(0, 0), 1.5, 0.2);
  Posed start;
  start.position = Eigen::Vector2d(1.0, -0.3);
  start.heading = SO2d(0.5);
  const double paper = settledError(Disturbanced::paper(), EstimatorModeld::paper(), circle, 60, 30, start);
  const double extended = settledError(Disturbanced::paper(), EstimatorModeld::extended(), circle, 60, 30, start);
  EXPECT_GT(paper, 0.01);
  EXPECT_LT(extended, 1e-4);
  ActuatorErrorsd radius;
  radius.right_radius_scale = 1.03;
  const Disturbanced wheel = Disturbanced::actuatorsOnly(radius);
  EXPECT_LT(settledError(wheel, EstimatorModeld::extended(), circle, 60, 30, start), 5e-4);
  ActuatorErrorsd bias;
  bias.yaw_bias = 0.05;
  EXPECT_LT(settledError(Disturbanced::actuatorsOnly(bias), EstimatorModeld::extended(), circle, 60, 30, start), 1e-4);
}

/// x_d = A sin(2πt/T) along a line at `angle`: the reference reverses every T/2.
struct BackAndForth {
  double amplitude = 1.0, period = 20.0;
  SO2d along = SO2d(0.4);
  ReferenceState<double> evaluate(double t, Side) const {
    const double w = 2 * M_PI / period;
    ReferenceState<double> r;
    r.position = amplitude * std::sin(w * t) * along.forward();
    r.velocity = amplitude * w * std::cos(w * t) * along.forward();
    r.acceleration = -amplitude * w * w * std::sin(w * t) * along.forward();
    return r;
  }
};

// A forward speed error that changes sign with v (one wheel 3 % large: (1 + k) v with k = 0.015,
// and a yaw bias b1 v) on a reference that reverses every 10 s: the body slip's |v| c_x cannot
// hold it across a reversal, the speed scale k v can. With it the settled error is at most a
// fifth, and k̂ is the mean radius error.
TEST(ExtendedController, TheSpeedScaleHoldsAWheelRadiusErrorThroughReversals) {
  ActuatorErrorsd radius;
  radius.right_radius_scale = 1.03;
  const Disturbanced wheel = Disturbanced::actuatorsOnly(radius);
  Posed start;
  start.position = Eigen::Vector2d(0.0, 0.1);
  start.heading = SO2d(0.4);
  EstimatorModeld scaled = EstimatorModeld::extended();
  scaled.speed_scale = true;
  const double slip = settledError(wheel, EstimatorModeld::extended(), BackAndForth{}, 80, 40, start);
  DisturbanceEstimated estimate;  // the estimate itself, at the end of the same run
  const double scale = settledError(wheel, scaled, BackAndForth{}, 80, 40, start, &estimate);
  EXPECT_LT(scale, slip / 5) << slip << " " << scale;
  EXPECT_NEAR(estimate.speed_scale, 0.015, 1e-3);
  EXPECT_EQ(estimate.body_slip.x(), 0.0);
}

// The wheels' first-order lag on a rest-to-rest route (three laps of four moves with pauses that
// face the next move): with the lag estimated, τ̂ is within 8 % of the drive's τ from 20 s on, and
// the error after 40 s at most a tenth of what the same estimates leave without it (measured
// 15-19× lower at τ = 0.03, 0.05 and 0.1 s).
TEST(ExtendedController, EstimatesAndLeadsTheWheelsLag) {
  std::vector<Eigen::Vector2d> points{{0, 0}};
  std::vector<double> durations;
  for (int lap = 0; lap < 3; ++lap) {
    for (const Eigen::Vector2d& p :
         {Eigen::Vector2d(2, 0), Eigen::Vector2d(2, 1.5), Eigen::Vector2d(0.5, 1.5), Eigen::Vector2d(0, 0)})
      points.push_back(p);
    for (double d : {8.0, 6.0, 7.0, 6.0}) durations.push_back(d);
  }
  const auto route = references::restToRest<double>(points, durations, 2.0, true);
  for (double tau : {0.03, 0.05, 0.1}) {
    ActuatorErrorsd drive;
    drive.wheel_lag = tau;
    const Unicycled plant(Disturbanced::actuatorsOnly(drive));
    double error[2];
    for (bool lag : {false, true}) {
      ControllerConfigd config;
      config.estimator_model = EstimatorModeld::extended();
      config.estimator_model.actuator_lag = lag;
      Controllerd controller(config);
      Posed pose;
      Eigen::Vector2d wheels = Eigen::Vector2d::Zero();
      controller.reset(pose.position, pose.heading);
      double sum = 0;
      int count = 0;
      for (int k = 0; k <= 10500; ++k) {
        const double t = k * config.period;
        const auto ref = route.evaluate(t, Side::kRight);
        if (t >= 40) {
          sum += (pose.position - ref.position).squaredNorm();
          ++count;
        }
        const auto out = controller.command(pose.position, pose.heading, ref);
        ASSERT_FALSE(isFault(out.status));
        pose = plant.exactStep(pose, wheels, out.command.speed, out.command.yaw_rate, config.period);
        if (t >= 20) {
          ASSERT_NEAR(controller.estimate().actuator_lag, lag ? tau : 0.0, 0.08 * tau) << t;
        }
      }
      error[lag] = std::sqrt(sum / count);
    }
    EXPECT_LT(error[1], error[0] / 10) << tau;
  }
}

// The yaw half of the lag's lead: two controllers fed the same poses on a figure-eight (quintic
// pieces through its samples: a curvature that changes all the time), one holding τ̂ = 0.05 s and one τ̂ = 0. Their r
// differ by τ̂ (ω_ref,k − ω_ref,k−1)/h, ω_ref = (Ẋ_d × Ẍ_d)/‖Ẋ_d‖² the reference's own direction rate, from the second
// step on: the yaw-rate filter's state is the same in both (the lead is kept out of the filter's memory of the last
// command).
TEST(ExtendedController, TheYawRateLeadsByTheLagTimesTheReferencesTurnRate) {
  ControllerConfigd config;
  config.estimator_model = EstimatorModeld::extended();
  config.estimator_model.actuator_lag = true;
  config.predict_hold = false;  // the reference at the measured time, as ω_ref below
  std::vector<double> times;
  std::vector<Eigen::Vector2d> positions, velocities, accelerations;
  for (int i = 0; i <= 80; ++i) {  // x = sin(ωt), y = ½ sin(2ωt), ω = 0.2 rad/s
    const double t = 0.5 * i, w = 0.2;
    times.push_back(t);
    positions.emplace_back(std::sin(w * t), 0.5 * std::sin(2 * w * t));
    velocities.emplace_back(w * std::cos(w * t), w * std::cos(2 * w * t));
    accelerations.emplace_back(-w * w * std::sin(w * t), -2 * w * w * std::sin(2 * w * t));
  }
  const auto reference = references::fromSamples<double>(times, positions, velocities, accelerations);
  Controllerd lagging(config), plain(config);
  const auto start = reference.evaluate(0.0, Side::kRight);
  for (Controllerd* c : {&lagging, &plain})
    c->reset(start.position, SO2d(std::atan2(start.velocity.y(), start.velocity.x())));
  auto snapshot = lagging.snapshot();
  snapshot.extended.actuator_lag = 0.05;
  lagging.restore(snapshot);
  lagging.holdEstimates(true);
  plain.holdEstimates(true);
  const auto rate = [](const ReferenceState<double>& r) {
    return (r.velocity.x() * r.acceleration.y() - r.velocity.y() * r.acceleration.x()) / r.velocity.squaredNorm();
  };
  double previous = 0;
  int led = 0;
  for (int k = 0; k < 3000; ++k) {
    const double t = 0.01 * k;
    const auto ref = reference.evaluate(t, Side::kRight);
    const Eigen::Vector2d position = ref.position + Eigen::Vector2d(0.01 * std::sin(0.3 * t), -0.005);
    const SO2d heading(std::atan2(ref.velocity.y(), ref.velocity.x()) + 0.05 * std::cos(0.2 * t));
    const auto a = lagging.command(position, heading, ref), b = plain.command(position, heading, ref);
    ASSERT_EQ(a.status, b.status);
    if (k > 0) {
      const double lead = 0.05 * (rate(ref) - previous) / 0.01;
      ASSERT_NEAR(a.command.yaw_rate - b.command.yaw_rate, lead, 1e-9 * (1 + std::abs(lead))) << t;
      led += std::abs(lead) > 1e-4;
    }
    previous = rate(ref);
  }
  EXPECT_GT(led, 1000);
}

// Off, the law sees no estimate; held, the estimates stay while the controller steps.
TEST(ExtendedController, OffAndHeld) {
  ControllerConfigd config;
  config.estimator_model = EstimatorModeld::off();
  Controllerd off(config);
  off.reset(Eigen::Vector2d(0, 0), SO2d(0));
  const auto line = references::line<double>(Eigen::Vector2d(0, 0), Eigen::Vector2d(0.3, 0), 100);
  for (int k = 1; k < 100; ++k) {
    const auto out = off.step(Eigen::Vector2d(0.01 * k, 0.002 * k), SO2d(0), line.evaluate(0.01 * k));
    EXPECT_EQ(out.estimate.drift, Eigen::Vector2d::Zero());
  }
  ControllerConfigd held_config;
  held_config.traction = TractionMonitoringd::off();  // the poses jump: a robot that does not follow its commands
  held_config.estimator_model = EstimatorModeld::extended();
  Controllerd held(held_config);
  held.reset(Eigen::Vector2d(0, 0), SO2d(0), Eigen::Vector2d(0.05, 0));
  held.holdEstimates(true);
  for (int k = 1; k < 100; ++k)
    held.step(Eigen::Vector2d(0.01 * k, 0.002 * k), SO2d(0.001 * k), line.evaluate(0.01 * k));
  EXPECT_EQ(held.estimate().drift, Eigen::Vector2d(0.05, 0));
  EXPECT_EQ(held.estimate().body_slip, Eigen::Vector2d::Zero());
  held.holdEstimates(false);
  held.step(Eigen::Vector2d(1.2, 0.3), SO2d(0.1), line.evaluate(1.0));
  EXPECT_NE(held.estimate().drift, Eigen::Vector2d(0.05, 0));
  // The snapshot carries the extended state and the hold.
  Controllerd copy(held_config);
  held.holdEstimates(true);
  copy.restore(held.snapshot());
  EXPECT_TRUE(copy.estimatesHeld());
  EXPECT_EQ(copy.estimate().drift, held.estimate().drift);
}

}  // namespace
}  // namespace unicycle::test
