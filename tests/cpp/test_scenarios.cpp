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

template <class Scalar> class ScenarioTest : public ::testing::Test {};
TYPED_TEST_SUITE(ScenarioTest, Scalars);

// Square (Table 1): over the last 10 s of every side the tracking error is below 5 mm, e_R below
// 0.015 and the disturbance estimate within 1 mm/s of the true slip; each side ends better than
// its 20th second, and the run ends below 1 mm.
TYPED_TEST(ScenarioTest, SquareConvergesOnEverySide) {
  using S = TypeParam;
  const auto log = ClosedLoopSimulation<S>(SimulationConfig<S>::paper(120)).run(references::square<S>());
  SimulationLog<double> l;
  l.time = log.time.template cast<double>();
  l.position = log.position.template cast<double>();
  l.reference = log.reference.template cast<double>();
  l.attitude_error = log.attitude_error.template cast<double>();
  l.disturbance = log.disturbance.template cast<double>();
  l.estimate = log.estimate.template cast<double>();
  for (int side = 0; side < 4; ++side) {
    const double start = 30.0 * side;
    const Window tail = over(l, start + 20, start + 30);
    EXPECT_LT(tail.max_position, 5e-3) << "side " << side;
    EXPECT_LT(tail.max_attitude, 1.5e-2) << "side " << side;
    EXPECT_LT(tail.max_estimate, 1e-3) << "side " << side;
    const Window early = over(l, start + 5, start + 10);
    EXPECT_LT(tail.max_position, early.max_position / 3) << "side " << side;
  }
  const Eigen::Index n = l.size() - 1;
  EXPECT_LT((l.position.row(n) - l.reference.row(n)).norm(), 1e-3);
  EXPECT_LT(std::abs(l.attitude_error(n)), 2e-3);
  // δ = |v| diag(0.1, 0.1) R e2 has magnitude 0.1 · 0.15 at cruise; the estimate follows it.
  EXPECT_NEAR(l.disturbance.row(n).norm(), 0.015, 1e-3);
  EXPECT_LT((l.disturbance.row(n) - l.estimate.row(n)).norm(), 1e-4);
}

// Parabola (Table 2): the reference reverses at t = 50; the robot converges before and after.
TYPED_TEST(ScenarioTest, ParabolaConvergesBeforeAndAfterTheReversal) {
  using S = TypeParam;
  const auto log = ClosedLoopSimulation<S>(SimulationConfig<S>::paper(100)).run(references::parabola<S>());
  SimulationLog<double> l;
  l.time = log.time.template cast<double>();
  l.position = log.position.template cast<double>();
  l.reference = log.reference.template cast<double>();
  l.attitude_error = log.attitude_error.template cast<double>();
  l.disturbance = log.disturbance.template cast<double>();
  l.estimate = log.estimate.template cast<double>();
  for (double start : {0.0, 50.0}) {
    const Window tail = over(l, start + 40, start + 50);
    EXPECT_LT(tail.max_position, 5e-3) << start;
    EXPECT_LT(tail.max_attitude, 1.5e-2) << start;
    EXPECT_LT(tail.max_estimate, 1e-3) << start;
  }
  const Eigen::Index n = l.size() - 1;
  EXPECT_LT((l.position.row(n) - l.reference.row(n)).norm(), 1e-3);
  EXPECT_LT((l.disturbance.row(n) - l.estimate.row(n)).norm(), 2e-4);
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
