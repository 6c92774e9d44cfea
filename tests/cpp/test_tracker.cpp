#include "support.hpp"

namespace unicycle::test {
namespace {

using Sim = ClosedLoopSimulationd;

struct RandomCase {
  SimulationConfigd config;
  Circled reference{Eigen::Vector2d::Zero(), 1.0, 1.0};
  Sim::State state;
  double t;
};

// A random closed-loop instant with δ = 0 and exact (zero) estimates, ‖u‖ bounded away from 0.
RandomCase randomCase(Random& rng) {
  for (;;) {
    RandomCase c;
    c.config.tracker.kp = rng.spd(0.2, 2.0);
    c.config.tracker.kr = rng.uniform(0.5, 5.0);
    c.config.estimator.gamma1 = rng.spd(0.2, 1.0);
    c.config.estimator.gamma2 = rng.spd(0.02, 0.3);
    c.reference = Circled(rng.vector(-2, 2), rng.uniform(0.5, 3), rng.uniform(-0.6, 0.6) + 0.05, rng.uniform(-3, 3));
    c.t = rng.uniform(0, 20);
    c.state.position = c.reference.evaluate(c.t).position + rng.vector(-1, 1);
    c.state.heading = SO2d(rng.uniform(-M_PI, M_PI));
    const IIEstimatord est(c.config.estimator);
    c.state.eta = est.initialState(c.state.position);  // δ̂ = δ̂' = 0 = δ
    const Sim sim(c.config);
    const auto e = sim.evaluate(c.t, c.state, c.reference, Side::kRight);
    if (e.command.u.norm() > 0.2 && std::abs(e.command.trace) > 0.05) return c;
  }
}

Sim::State shifted(const Sim::State& s, const Sim::Evaluation& e, double eps) {
  Sim::State out;
  out.position = s.position + eps * e.velocity;
  out.heading = s.heading.plus(eps * e.command.yaw_rate);
  out.eta = s.eta + eps * e.eta_rate;
  return out;
}

// With z1 = 0 the law (11) gives ė_R = −(k_r/4) · tr(R̃)²/(1 + tr(R̃)²) · e_R (specification; the
// paper's eq. 13 prints k_r/2). ė_R is measured by a central difference along the closed-loop
// flow, so the check covers u̇, r_d and the feedback term together.
TEST(Tracker, AttitudeErrorObeysTheClosedLoopLaw) {
  Random rng(21);
  const int n = randomCases(2000);
  for (int i = 0; i < n; ++i) {
    const RandomCase c = randomCase(rng);
    const Sim sim(c.config);
    const auto e0 = sim.evaluate(c.t, c.state, c.reference, Side::kRight);
    const double eps = 1e-5;
    const auto ep = sim.evaluate(c.t + eps, shifted(c.state, e0, eps), c.reference, Side::kRight);
    const auto em = sim.evaluate(c.t - eps, shifted(c.state, e0, -eps), c.reference, Side::kRight);
    // Second-order accurate derivative of e_R along the flow (the flow's own curvature enters at
    // O(eps) in both shifts and cancels in the difference).
    const double measured = (ep.command.attitude_error - em.command.attitude_error) / (2 * eps);
    const double tr = e0.command.trace;
    const double predicted = -c.config.tracker.kr / 4 * tr * tr / (1 + tr * tr) * e0.command.attitude_error;
    EXPECT_NEAR(measured, predicted, 2e-6 * (1 + std::abs(predicted))) << "case " << i;
  }
}

TEST(Tracker, SpeedIsNormOfUTimesCosineOfHeadingError) {
  Random rng(22);
  const GeometricTrackerd tracker(TrackerGainsd::paper());
  for (int i = 0; i < randomCases(); ++i) {
    ReferenceState<double> ref{rng.vector(-3, 3), rng.vector(-1, 1), rng.vector(-0.5, 0.5)};
    const SO2d heading(rng.uniform(-M_PI, M_PI));
    const auto out = tracker.compute(rng.vector(-3, 3), heading, ref, rng.vector(-0.2, 0.2), rng.vector(-0.1, 0.1));
    if (out.status != Status::kOk) continue;
    const double theta_tilde = heading.minus(out.desired_heading);
    EXPECT_NEAR(out.speed, out.u.norm() * std::cos(theta_tilde), 1e-12 * (1 + out.u.norm()));
    EXPECT_NEAR(out.attitude_error, std::sin(theta_tilde), 1e-12);
    EXPECT_NEAR(out.trace, 2 * std::cos(theta_tilde), 1e-12);
    EXPECT_LE(std::abs(out.attitude_error), 1.0);
    // R_d e1 = u/‖u‖.
    EXPECT_LT((out.desired_heading.forward() - out.u.normalized()).norm(), 1e-12);
  }
}

// θ̃' = r − r_d at X = X_d with exact estimates. Its sign next to each equilibrium tells which
// attract (θ̃ = 0, π) and which repel (θ̃ = ±π/2).
TEST(Tracker, HeadingEquilibriaZeroAndPiAttractQuarterTurnsRepel) {
  const GeometricTrackerd tracker(TrackerGainsd::paper());
  ReferenceState<double> ref;
  ref.velocity = Eigen::Vector2d(0.3, 0.4);
  const double theta_d = std::atan2(0.4, 0.3);
  auto drift = [&](double theta_tilde) {
    const auto out = tracker.compute(ref.position, SO2d(theta_d + theta_tilde), ref, Eigen::Vector2d::Zero(),
                                     Eigen::Vector2d::Zero());
    return out.yaw_rate - out.desired_yaw_rate;
  };
  for (double eps : {1e-3, 1e-2, 0.2}) {
    EXPECT_LT(drift(eps), 0);  // toward 0
    EXPECT_GT(drift(-eps), 0);
    EXPECT_LT(drift(M_PI + eps), 0);  // toward π
    EXPECT_GT(drift(M_PI - eps), 0);
    EXPECT_GT(drift(M_PI / 2 + eps), 0);  // away from π/2
    EXPECT_LT(drift(M_PI / 2 - eps), 0);
    EXPECT_GT(drift(-M_PI / 2 + eps), 0);  // away from −π/2
    EXPECT_LT(drift(-M_PI / 2 - eps), 0);
  }
  EXPECT_NEAR(drift(0), 0, 1e-15);
  EXPECT_NEAR(drift(M_PI), 0, 1e-15);
  EXPECT_NEAR(drift(M_PI / 2), 0, 1e-15);
}

// The whole closed loop on a line: initial heading errors inside (−π/2, π/2) end driving
// forwards (θ̃ → 0, v > 0), those outside end driving backwards (θ̃ → π, v < 0); both track.
TEST(Tracker, ClosedLoopConvergesToTheNearerOfZeroAndPi) {
  const Eigen::Vector2d velocity(0.3, 0.0);
  const auto reference = references::line<double>(Eigen::Vector2d::Zero(), velocity, 60.0);
  for (double theta0 : {-3.0, -2.0, -1.6, -1.5, -1.0, 0.0, 1.0, 1.5, 1.6, 2.0, 3.0}) {
    SimulationConfigd config;
    config.initial_pose.heading = SO2d(theta0);
    config.duration = 40;
    const auto log = ClosedLoopSimulationd(config).run(reference);
    const Eigen::Index last = log.size() - 1;
    const bool forwards = std::abs(theta0) < M_PI / 2;
    EXPECT_LT(std::abs(log.attitude_error(last)), 1e-6) << theta0;
    EXPECT_LT((log.position.row(last) - log.reference.row(last)).norm(), 1e-6) << theta0;
    EXPECT_NEAR(log.speed(last), forwards ? 0.3 : -0.3, 1e-6) << theta0;
    EXPECT_NEAR(std::cos(log.heading(last)), forwards ? 1.0 : -1.0, 1e-6) << theta0;
  }
}

TEST(Tracker, DegenerateAndNonFiniteInputGiveFiniteOutputAndStatus) {
  const GeometricTrackerd tracker(TrackerGainsd::paper());
  ReferenceState<double> ref;  // at rest at the origin
  const auto out =
      tracker.compute(Eigen::Vector2d::Zero(), SO2d(0.4), ref, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
  EXPECT_EQ(out.status, Status::kDegenerateReference);
  EXPECT_TRUE(std::isfinite(out.speed) && std::isfinite(out.yaw_rate));
  EXPECT_EQ(out.yaw_rate, 0.0);
  EXPECT_EQ(out.attitude_error, 0.0);
  // Just above the threshold the law is back, and still finite.
  ref.velocity = Eigen::Vector2d(2 * tracker.minimumSpeed(), 0);
  const auto near =
      tracker.compute(Eigen::Vector2d::Zero(), SO2d(0.4), ref, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
  EXPECT_EQ(near.status, Status::kOk);
  EXPECT_TRUE(std::isfinite(near.yaw_rate));
  ref.position(0) = std::numeric_limits<double>::quiet_NaN();
  const auto bad =
      tracker.compute(Eigen::Vector2d::Zero(), SO2d(0.4), ref, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
  EXPECT_EQ(bad.status, Status::kNonFiniteInput);
  EXPECT_EQ(bad.speed, 0.0);
  EXPECT_EQ(bad.yaw_rate, 0.0);
}

TEST(Tracker, RejectsBadGainsNamingTheParameter) {
  auto message = [](const TrackerGainsd& g, double min_speed = 1e-8) {
    try {
      GeometricTrackerd t(g, min_speed);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  TrackerGainsd g;
  g.kr = -1;
  EXPECT_NE(message(g).find("kr must be > 0"), std::string::npos) << message(g);
  g = TrackerGainsd();
  g.kp(0, 0) = -0.1;
  EXPECT_NE(message(g).find("kp must be positive definite"), std::string::npos) << message(g);
  g = TrackerGainsd();
  g.kp(0, 1) = 0.3;
  EXPECT_NE(message(g).find("kp must be symmetric"), std::string::npos) << message(g);
  EXPECT_NE(message(TrackerGainsd(), 0.0).find("minimum_speed"), std::string::npos);
}

#if defined(UNICYCLE_TEST_FLOAT)
TEST(Tracker, FloatAgreesWithDouble) {
  Random rng(23);
  const GeometricTrackerd td(TrackerGainsd::paper());
  const GeometricTrackerf tf(TrackerGainsf::paper());
  for (int i = 0; i < randomCases(); ++i) {
    ReferenceState<double> ref{rng.vector(-3, 3), rng.vector(-1, 1), rng.vector(-0.5, 0.5)};
    const Eigen::Vector2d x = rng.vector(-3, 3);
    const double th = rng.uniform(-M_PI, M_PI);
    const auto od = td.compute(x, SO2d(th), ref, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
    ReferenceState<float> reff{ref.position.cast<float>(), ref.velocity.cast<float>(), ref.acceleration.cast<float>()};
    const auto of =
        tf.compute(x.cast<float>(), SO2f(float(th)), reff, Eigen::Vector2f::Zero(), Eigen::Vector2f::Zero());
    if (od.u.norm() < 0.1) continue;
    EXPECT_NEAR(of.speed, od.speed, 1e-4 * (1 + std::abs(od.speed)));
    EXPECT_NEAR(of.yaw_rate, od.yaw_rate, 1e-3 * (1 + std::abs(od.yaw_rate)) / od.u.squaredNorm());
  }
}
#endif

// K_P symmetric positive definite with eigenvalues in [0.2, 3], k_r in [0.5, 5].
TrackerGainsd randomGains(Random& rng) {
  TrackerGainsd gains;
  gains.kp = rng.spd(0.2, 3.0);
  gains.kr = rng.uniform(0.5, 5.0);
  return gains;
}

// u after h along the motion the tracker assumes: X at Ẋ, the reference at Ẋ_d with Ẍ_d constant,
// δ̂ at δ̂'.
Eigen::Vector2d uAlongTheMotion(const GeometricTrackerd& tracker, const Eigen::Vector2d& X, const Eigen::Vector2d& Xdot,
                                const SO2d& R, const ReferenceState<double>& ref, const Eigen::Vector2d& d,
                                const Eigen::Vector2d& dd, double h) {
  const ReferenceState<double> r{ref.position + h * ref.velocity + h * h / 2 * ref.acceleration,
                                 ref.velocity + h * ref.acceleration, ref.acceleration};
  return tracker.compute(X + h * Xdot, R, r, d + h * dd, dd).u;
}

// u̇ and r_d with non-zero estimates δ̂ and δ̂': u = −K_P (X − X_d) − δ̂ + Ẋ_d is affine in X, X_d,
// Ẋ_d and δ̂, so along the motion the tracker assumes (Ẋ = v R e1 + δ̂, Ẍ_d constant over the
// step, δ̂ moving at δ̂') the central difference of u over ±h is u̇ to rounding, and the turn of
// u's direction over ±h is r_d to O(h²). A tracker that dropped −δ̂' (or −K_P δ̂) from u̇ fails.
TEST(Tracker, UDotAndDesiredYawRateAreTheDerivativesOfUWithNonZeroEstimates) {
  Random rng(71);
  int checked = 0;
  for (int i = 0; i < 2000; ++i) {
    const GeometricTrackerd tracker(randomGains(rng));
    const Eigen::Vector2d X = rng.vector(-2, 2), d = rng.vector(-0.5, 0.5), dd = rng.vector(-0.5, 0.5);
    const ReferenceState<double> ref{rng.vector(-2, 2), rng.vector(-1, 1), rng.vector(-1, 1)};
    const SO2d R(rng.uniform(-M_PI, M_PI));
    const auto out = tracker.compute(X, R, ref, d, dd);
    if (out.status != Status::kOk || out.u.norm() < 0.2) continue;
    const Eigen::Vector2d Xdot = out.speed * R.forward() + d;
    auto u = [&](double h) { return uAlongTheMotion(tracker, X, Xdot, R, ref, d, dd, h); };
    const double h = 1e-5;
    const Eigen::Vector2d up = u(h), um = u(-h);
    const Eigen::Vector2d fd = (up - um) / (2 * h);
    ASSERT_LT((out.u_dot - fd).norm(), 1e-9 * (1 + fd.norm())) << i;
    // the turn of u's direction: angle(u(−h)⁻¹ u(h)) / 2h
    const double turn = std::atan2(um.x() * up.y() - um.y() * up.x(), um.dot(up)) / (2 * h);
    ASSERT_NEAR(out.desired_yaw_rate, turn, 1e-6 * (1 + std::abs(turn))) << i;
    // and δ̂' enters: with it zeroed, u̇ moves by exactly δ̂'
    const auto without = tracker.compute(X, R, ref, d, Eigen::Vector2d::Zero());
    ASSERT_LT((without.u_dot - out.u_dot - dd).norm(), 1e-12 * (1 + out.u_dot.norm())) << i;
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

// The transient (TrackerGains::transient_gain): u = −g(‖e‖) K_P e − δ̂ + Ẋ_d is no longer affine
// in X, and u̇ carries −ġ K_P e. Within the ramp (E/4 < ‖e‖ < E) the central difference of u
// along the tracker's motion is its u̇ (a tracker without the ġ term misses it by ‖ġ K_P e‖),
// and the extended law with zero extra estimates computes the same law.
TEST(Tracker, TheTransientsUDotIsTheDerivativeOfU) {
  Random rng(73);
  int checked = 0;
  for (int i = 0; i < 2000; ++i) {
    TrackerGainsd gains = randomGains(rng);
    gains.transient_gain = rng.uniform(1.5, 8.0);
    gains.transient_error = rng.uniform(0.05, 0.5);
    const GeometricTrackerd tracker(gains);
    const ReferenceState<double> ref{rng.vector(-2, 2), rng.vector(-1, 1), rng.vector(-1, 1)};
    const double angle = rng.uniform(-M_PI, M_PI);
    const double distance = gains.transient_error * rng.uniform(0.3, 0.95);
    const Eigen::Vector2d X = ref.position + distance * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    const Eigen::Vector2d d = rng.vector(-0.5, 0.5), dd = rng.vector(-0.5, 0.5);
    const SO2d R(rng.uniform(-M_PI, M_PI));
    const auto out = tracker.compute(X, R, ref, d, dd);
    if (out.status != Status::kOk || out.u.norm() < 0.2) continue;
    const Eigen::Vector2d Xdot = out.speed * R.forward() + d;
    auto u = [&](double h) { return uAlongTheMotion(tracker, X, Xdot, R, ref, d, dd, h); };
    const double h = 1e-6;  // g's third derivative grows as 1/E³
    const Eigen::Vector2d fd = (u(h) - u(-h)) / (2 * h);
    ASSERT_LT((out.u_dot - fd).norm(), 1e-7 * (1 + fd.norm())) << i;
    DisturbanceEstimate<double> estimate;
    estimate.drift = d;
    estimate.drift_rate = dd;
    const auto extended =
        tracker.compute(detail::CheckedInputs{}, X, R, ref, estimate, R, HeadingHold::kWhenDegenerate);
    ASSERT_LT((extended.u_dot - out.u_dot).norm(), 1e-9 * (1 + out.u_dot.norm())) << i;
    ASSERT_NEAR(extended.yaw_rate, out.yaw_rate, 1e-9 * (1 + std::abs(out.yaw_rate))) << i;
    ++checked;
  }
  EXPECT_GT(checked, 1000);
  // near the reference the gains are their own, far from it transient_gain times them
  TrackerGainsd gains = TrackerGainsd::robot();
  const ReferenceState<double> ref{Eigen::Vector2d::Zero(), Eigen::Vector2d(0.3, 0), Eigen::Vector2d::Zero()};
  const GeometricTrackerd tracker(gains);
  const auto near =
      tracker.compute(Eigen::Vector2d(0, 0.01), SO2d(), ref, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
  const auto far =
      tracker.compute(Eigen::Vector2d(0, 0.2), SO2d(), ref, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
  EXPECT_DOUBLE_EQ(near.u.y(), -0.01);
  EXPECT_DOUBLE_EQ(far.u.y(), -0.2 * gains.transient_gain);
  gains.transient_gain = 0.5;
  EXPECT_THROW(GeometricTrackerd{gains}, std::invalid_argument);
  gains.transient_gain = 2;
  gains.transient_error = 0;
  try {
    GeometricTrackerd bad(gains);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("transient_error"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace unicycle::test
