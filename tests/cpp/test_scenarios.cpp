// The paper's Section 4 with its gains, initial state and slip disturbance.
#include "support.hpp"

namespace unicycle::test {
namespace {

struct Window {
  double max_position = 0, max_attitude = 0, max_estimate = 0;
};

Window over(const SimulationLog<double>& log, double from, double to) {
  Window w;
  for (Eigen::Index k = 0; k < log.size(); ++k) {
    const double t = log.time(k);
    if (t < from || t >= to) continue;
    w.max_position = std::max(w.max_position, (log.position.row(k) - log.reference.row(k)).norm());
    w.max_attitude = std::max(w.max_attitude, std::abs(log.attitude_error(k)));
    w.max_estimate = std::max(w.max_estimate, (log.disturbance.row(k) - log.estimate.row(k)).norm());
  }
  return w;
}

/// The columns the claims read, in double whatever the scalar of the run.
template <class S>
SimulationLog<double> inDouble(const SimulationLog<S>& log) {
  SimulationLog<double> l;
  l.time = log.time.template cast<double>();
  l.position = log.position.template cast<double>();
  l.reference = log.reference.template cast<double>();
  l.attitude_error = log.attitude_error.template cast<double>();
  l.disturbance = log.disturbance.template cast<double>();
  l.estimate = log.estimate.template cast<double>();
  return l;
}

template <class Scalar>
class ScenarioTest : public ::testing::Test {};
TYPED_TEST_SUITE(ScenarioTest, Scalars);

// Square (Table 1): over the last 10 s of every side the tracking error, e_R and the disturbance
// estimate's error are small, each side settles well below its early error, and the run ends
// with the estimate on the true slip.
TYPED_TEST(ScenarioTest, SquareConvergesOnEverySide) {
  using S = TypeParam;
  const auto log = ClosedLoopSimulation<S>(SimulationConfig<S>::paper(120)).run(references::square<S>());
  const SimulationLog<double> l = inDouble(log);
  for (int side = 0; side < 4; ++side) {
    const double start = 30.0 * side;
    const Window tail = over(l, start + 20, start + 30);
    EXPECT_LT(tail.max_position, claim("square.settled_position_max")) << "side " << side;
    EXPECT_LT(tail.max_attitude, claim("square.settled_attitude_max")) << "side " << side;
    EXPECT_LT(tail.max_estimate, claim("square.settled_estimate_max")) << "side " << side;
    const Window early = over(l, start + 5, start + 10);
    EXPECT_LT(tail.max_position, early.max_position / claim("square.settled_vs_early_ratio")) << "side " << side;
  }
  const Eigen::Index n = l.size() - 1;
  EXPECT_LT((l.position.row(n) - l.reference.row(n)).norm(), claim("square.final_position_max"));
  EXPECT_LT(std::abs(l.attitude_error(n)), claim("square.final_attitude_max"));
  // δ = |v| diag(0.1, 0.1) R e2 has magnitude 0.1 · 0.15 at cruise; the estimate follows it.
  EXPECT_NEAR(l.disturbance.row(n).norm(), claim("square.final_disturbance_norm"),
              claim("square.final_disturbance_tolerance"));
  EXPECT_LT((l.disturbance.row(n) - l.estimate.row(n)).norm(), claim("square.final_estimate_max"));
}

// Parabola (Table 2): the reference reverses at t = 50; the robot converges before and after.
TYPED_TEST(ScenarioTest, ParabolaConvergesBeforeAndAfterTheReversal) {
  using S = TypeParam;
  const auto log = ClosedLoopSimulation<S>(SimulationConfig<S>::paper(100)).run(references::parabola<S>());
  const SimulationLog<double> l = inDouble(log);
  for (double start : {0.0, 50.0}) {
    const Window tail = over(l, start + 40, start + 50);
    EXPECT_LT(tail.max_position, claim("parabola.settled_position_max")) << start;
    EXPECT_LT(tail.max_attitude, claim("parabola.settled_attitude_max")) << start;
    EXPECT_LT(tail.max_estimate, claim("parabola.settled_estimate_max")) << start;
  }
  const Eigen::Index n = l.size() - 1;
  EXPECT_LT((l.position.row(n) - l.reference.row(n)).norm(), claim("parabola.final_position_max"));
  EXPECT_LT((l.disturbance.row(n) - l.estimate.row(n)).norm(), claim("parabola.final_estimate_max"));
}

// Without the estimator's correction the same slip leaves a steady tracking error: the estimate
// is what removes it.
TEST(Scenario, EstimatorRemovesTheSlipsSteadyError) {
  SimulationConfigd with = SimulationConfigd::paper(120);
  SimulationConfigd without = with;
  without.estimator = EstimatorGainsd::isotropic(1e-6, 1e-12);  // estimate stays ≈ 0
  const auto a = ClosedLoopSimulationd(with).run(references::square<double>());
  const auto b = ClosedLoopSimulationd(without).run(references::square<double>());
  const Window wa = over(a, 20, 30), wb = over(b, 20, 30);
  EXPECT_GT(wb.max_position, 5 * wa.max_position);
  // The error does not decay: the slip (|δ| ≈ 1.5 cm/s) leaves a steady offset of several cm,
  // larger than |δ|/K_P because r_d, computed with δ̂ = 0, is biased too.
  EXPECT_GT(over(b, 28, 30).max_position, 0.02);
  EXPECT_LT(over(a, 28, 30).max_position, 0.004);
}

}  // namespace
}  // namespace unicycle::test
