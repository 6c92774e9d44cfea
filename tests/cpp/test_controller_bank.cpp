// A bank of Controllers is N Controllers stepped together: bit for bit the same commands and
// states as each stepped alone.
#include "support.hpp"

#include <cstring>

namespace unicycle::test {
namespace {

template <class Scalar>
class ControllerBankTest : public ::testing::Test {};
TYPED_TEST_SUITE(ControllerBankTest, Scalars);

TYPED_TEST(ControllerBankTest, EveryRobotIsTheControllerItWouldBeAlone) {
  using S = TypeParam;
  Random rng(61);
  ControllerConfig<S> config;
  config.limits.max_speed = S(0.5);
  config.limits.max_yaw_acceleration = S(3);
  const std::size_t n = 48;
  ControllerBank<S> bank(config, n);
  std::vector<Controller<S>> alone(n, Controller<S>(config));
  std::vector<Vector2<S>> x(n);
  std::vector<S> th(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = rng.vector(-1, 1).template cast<S>();
    th[i] = S(rng.uniform(-3, 3));
    bank.reset(i, x[i], SO2<S>(th[i]));
    alone[i].reset(x[i], SO2<S>(th[i]));
  }
  const Reference<S> reference(references::square<S>());
  std::vector<Command<S>> commands(n);
  std::vector<Status> statuses(n);
  for (int k = 0; k < 300; ++k) {
    const Time t = 0.01 * k;
    if (k == 150) x[7].x() = std::numeric_limits<S>::quiet_NaN();  // one robot's bad measurement
    bank.step(t, x.data(), th.data(), reference, commands.data(), statuses.data());
    for (std::size_t i = 0; i < n; ++i) {
      const auto out = alone[i].step(t, x[i], SO2<S>(th[i]), reference);
      ASSERT_EQ(std::memcmp(&out.command, &commands[i], sizeof(Command<S>)), 0) << i << " at " << k;
      ASSERT_EQ(out.status, statuses[i]);
      // Move each robot along its command (a crude plant is enough to make the states differ).
      if (std::isfinite(x[i].x())) {
        x[i] += S(0.01) * commands[i].speed * Vector2<S>(std::cos(th[i]), std::sin(th[i]));
      } else {
        x[i] = Vector2<S>::Zero();
      }
      th[i] += S(0.01) * commands[i].yaw_rate;
    }
  }
  EXPECT_EQ(statuses[7], Status::kOk);  // the robot that faulted resumed
  for (std::size_t i = 0; i < n; ++i) {
    const auto a = bank[i].estimator().estimate(), b = alone[i].estimator().estimate();
    ASSERT_EQ(std::memcmp(&a, &b, sizeof a), 0) << i;
  }
}

TEST(ControllerBank, RefusesAnEmptyOrHugeBankNamingTheBound) {
  for (std::size_t n : {std::size_t(0), ControllerBankd::kMaxRobots + 1}) {
    try {
      ControllerBankd bank(ControllerConfigd(), n);
      FAIL() << "accepted " << n;
    } catch (const InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find("robots must be in [1, 16777216]"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace unicycle::test
