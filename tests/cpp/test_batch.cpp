#include "support.hpp"

namespace unicycle::test {
namespace {

std::vector<SampledSimulationConfigd> sweep(int n) {
  Random rng(51);
  std::vector<SampledSimulationConfigd> configs(n);
  for (auto& c : configs) {
    c.disturbance = Disturbanced::paper();
    c.initial_pose.position = rng.vector(-0.5, 0.5);
    c.initial_pose.heading = SO2d(rng.uniform(-M_PI, M_PI));
    c.controller.tracker.kp = Eigen::Matrix2d::Identity() * rng.uniform(0.3, 1.5);
    c.duration = 60;
  }
  return configs;
}

// The batch gives, run for run, what the single runs give, whatever the number of threads.
TEST(Batch, EqualsTheSingleRunsOnAnyNumberOfThreads) {
  const auto configs = sweep(12);
  const auto reference = references::square<double>();
  BatchOptions<double> options;
  options.settle_after = 50;
  options.record_every = 100;
  options.threads = 1;
  const auto one = runBatch(configs, reference, options);
  options.threads = 3;
  const auto three = runBatch(configs, reference, options);
  ASSERT_EQ(one.records, 61);
  for (std::size_t i = 0; i < configs.size(); ++i) {
    const auto log = SampledSimulationd(configs[i]).run(reference);
    const Eigen::Index n = log.size() - 1;
    const double final_error = (log.position.row(n) - log.reference.row(n)).norm();
    double max_settled = 0, iae = 0;
    for (Eigen::Index k = 0; k <= n; ++k) {
      const double e = (log.position.row(k) - log.reference.row(k)).norm();
      iae += e * 0.01;
      if (log.time(k) >= 50) max_settled = std::max(max_settled, e);
    }
    EXPECT_EQ(one.metrics[i].final_position_error, final_error);
    EXPECT_EQ(one.metrics[i].max_position_error, max_settled);
    EXPECT_NEAR(one.metrics[i].iae, iae, 1e-12 * iae);
    EXPECT_EQ(three.metrics[i].final_position_error, one.metrics[i].final_position_error);
    EXPECT_EQ(three.position, one.position);
    EXPECT_EQ(one.position[(i * 61 + 60) * 2], log.position(6000, 0));
    EXPECT_EQ(one.heading[i * 61 + 60], log.heading(6000));
  }
}

TEST(Batch, ConfigurationErrorsNameTheRun) {
  auto configs = sweep(4);
  configs[2].controller.period = 5;
  try {
    runBatch(configs, references::square<double>());
    FAIL() << "accepted a bad period";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("run 2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("period"), std::string::npos) << e.what();
  }
  BatchOptions<double> bad;
  bad.threads = -1;
  EXPECT_THROW(runBatch(sweep(1), references::square<double>(), bad), std::invalid_argument);
}

}  // namespace
}  // namespace unicycle::test
