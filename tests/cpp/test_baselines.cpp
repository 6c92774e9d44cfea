// Each baseline on a scenario it is known to handle, against a claim of its paper.
#include "support.hpp"

#include <unicycle/baselines.hpp>

#include <array>

namespace unicycle::test {
namespace {

using State = std::array<double, 4>;  // x, y, θ, ξ (compensator, dynamic feedback linearisation only)

// The continuous closed loop, the law evaluated at every RK4 stage.
template <class F>
State rk4(const F& f, double t, const State& z, double h) {
  auto add = [](const State& a, const State& b, double s) {
    State o;
    for (int i = 0; i < 4; ++i) o[i] = a[i] + s * b[i];
    return o;
  };
  const State k1 = f(t, z), k2 = f(t + h / 2, add(z, k1, h / 2)), k3 = f(t + h / 2, add(z, k2, h / 2)),
              k4 = f(t + h, add(z, k3, h));
  State o;
  for (int i = 0; i < 4; ++i) o[i] = z[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  return o;
}

template <class Law>
auto unicycleField(const Law& law, const Circled& ref) {
  return [&law, &ref](double t, const State& z) {
    const auto out = law.compute(Eigen::Vector2d(z[0], z[1]), SO2d(z[2]), ref.evaluate(t));
    return State{out.speed * std::cos(z[2]), out.speed * std::sin(z[2]), out.yaw_rate, 0.0};
  };
}

// Kanayama et al. 1990: V = (e_x² + e_y²)/2 + (1 − cos e_θ)/K_y never increases, and the
// posture converges, on a circle (v_r > 0).
TEST(Baselines, KanayamaLyapunovFunctionDecreasesAndThePostureConverges) {
  const KanayamaTrackerd law;
  const Circled ref(Eigen::Vector2d::Zero(), 1.5, 0.2);
  const auto f = unicycleField(law, ref);
  State z{1.0, -0.6, 2.5, 0.0};
  double v_prev = law.lyapunov({z[0], z[1]}, SO2d(z[2]), ref.evaluate(0));
  const double v0 = v_prev;
  for (int k = 0; k < 60000; ++k) {
    z = rk4(f, k * 1e-3, z, 1e-3);
    const double v = law.lyapunov({z[0], z[1]}, SO2d(z[2]), ref.evaluate((k + 1) * 1e-3));
    ASSERT_LE(v, v_prev + 1e-12) << k;
    v_prev = v;
  }
  EXPECT_GT(v0, 0.3);  // the run starts far from the reference
  EXPECT_LT(v_prev, 1e-10);
}

// Samson-type (Ramsete): V = (b/2)(e_x² + e_y²) + e_θ²/2 never increases, and converges.
TEST(Baselines, SamsonLyapunovFunctionDecreasesAndThePostureConverges) {
  const SamsonTrackerd law;
  const Circled ref(Eigen::Vector2d::Zero(), 1.5, 0.2);
  const auto f = unicycleField(law, ref);
  State z{1.2, 0.4, 0.5, 0.0};
  double v_prev = law.lyapunov({z[0], z[1]}, SO2d(z[2]), ref.evaluate(0));
  for (int k = 0; k < 60000; ++k) {
    z = rk4(f, k * 1e-3, z, 1e-3);
    const double v = law.lyapunov({z[0], z[1]}, SO2d(z[2]), ref.evaluate((k + 1) * 1e-3));
    ASSERT_LE(v, v_prev + 1e-12) << k;
    v_prev = v;
  }
  EXPECT_LT(v_prev, 1e-10);
}

// Offset point: P − X_d = exp(−K t)(P − X_d)(0), exactly, from any heading (here reversed).
TEST(Baselines, OffsetPointErrorDecaysExponentiallyFromAnyHeading) {
  const OffsetPointTrackerd law({0.2, 0.8});
  const Circled ref(Eigen::Vector2d::Zero(), 1.5, 0.2);
  const auto f = unicycleField(law, ref);
  State z{1.0, -0.5, M_PI, 0.0};
  const Eigen::Vector2d e0 = law.point({z[0], z[1]}, SO2d(z[2])) - ref.evaluate(0).position;
  for (int k = 0; k < 20000; ++k) {
    z = rk4(f, k * 1e-3, z, 1e-3);
    if ((k + 1) % 1000 == 0) {
      const double t = (k + 1) * 1e-3;
      const Eigen::Vector2d e = law.point({z[0], z[1]}, SO2d(z[2])) - ref.evaluate(t).position;
      EXPECT_LT((e - std::exp(-0.8 * t) * e0).norm(), 1e-9) << t;
    }
  }
}

// Dynamic feedback linearisation: e = X − X_d obeys ë + K_d ė + K_p e = 0 exactly; with
// K_p = 1, K_d = 2 (double pole at −1), e(t) = (e0 + (ė0 + e0) t) exp(−t).
TEST(Baselines, DynamicFeedbackLinearisationGivesLinearErrorDynamics) {
  const DynamicFeedbackLinearizationd law({1.0, 2.0});
  const Circled ref(Eigen::Vector2d::Zero(), 1.5, 0.2);
  auto f = [&](double t, const State& z) {
    const auto out = law.compute(Eigen::Vector2d(z[0], z[1]), SO2d(z[2]), ref.evaluate(t), z[3]);
    return State{out.speed * std::cos(z[2]), out.speed * std::sin(z[2]), out.yaw_rate, out.xi_rate};
  };
  State z{1.7, 0.2, 1.2, 0.4};  // moving at ξ = 0.4 m/s
  const auto r0 = ref.evaluate(0);
  const Eigen::Vector2d e0 = Eigen::Vector2d(z[0], z[1]) - r0.position;
  const Eigen::Vector2d de0 = z[3] * Eigen::Vector2d(std::cos(z[2]), std::sin(z[2])) - r0.velocity;
  for (int k = 0; k < 15000; ++k) {
    z = rk4(f, k * 1e-3, z, 1e-3);
    ASSERT_GT(std::abs(z[3]), 1e-3);  // away from the singularity ξ = 0 throughout
    if ((k + 1) % 1000 == 0) {
      const double t = (k + 1) * 1e-3;
      const Eigen::Vector2d e = Eigen::Vector2d(z[0], z[1]) - ref.evaluate(t).position;
      EXPECT_LT((e - (e0 + (de0 + e0) * t) * std::exp(-t)).norm(), 1e-8) << t;
    }
  }
}

TEST(Baselines, BadGainsAndInputs) {
  EXPECT_THROW(KanayamaTrackerd({0.0, 1.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(SamsonTrackerd({2.0, 1.5}), std::invalid_argument);
  EXPECT_THROW(OffsetPointTrackerd({-0.1, 1.0}), std::invalid_argument);
  EXPECT_THROW(DynamicFeedbackLinearizationd({1.0, 0.0}), std::invalid_argument);
  const ReferenceState<double> nan_ref{{std::nan(""), 0.0}, {0.1, 0.0}, {0.0, 0.0}};
  EXPECT_EQ(KanayamaTrackerd().compute({0, 0}, SO2d(0), nan_ref).status, Status::kNonFiniteInput);
  EXPECT_EQ(SamsonTrackerd().compute({0, 0}, SO2d(0), nan_ref).status, Status::kNonFiniteInput);
  EXPECT_EQ(OffsetPointTrackerd().compute({0, 0}, SO2d(0), nan_ref).status, Status::kNonFiniteInput);
  const auto stand = DynamicFeedbackLinearizationd().compute({0, 0}, SO2d(0), {{1, 0}, {0, 0}, {0, 0}}, 0.0);
  EXPECT_EQ(stand.status, Status::kDegenerateReference);
  EXPECT_TRUE(std::isfinite(stand.yaw_rate));
}

// The comparison study's circle (r = 1.5 m, 0.3 m/s, start 0.58 m off at 30°) with a constant
// drift, every law in the Controller at 100 Hz: only the paper's law, with its estimate, removes
// the drift; every baseline keeps an error set by |δ| over its gains. The same thresholds are
// asserted by the pytest suite on `unicycle compare`'s runs.
TEST(Comparison, OnlyThePapersLawRemovesAConstantDrift) {
  const auto circle = references::circle<double>(Eigen::Vector2d::Zero(), 1.5, 0.2);
  std::vector<SampledSimulationConfigd> configs;
  for (Law law :
       {Law::kGeometric, Law::kKanayama, Law::kSamson, Law::kOffsetPoint, Law::kDynamicFeedbackLinearization}) {
    SampledSimulationConfigd c;
    c.controller.law = law;
    c.controller.period = 0.01;
    c.disturbance = Disturbanced::constant(Eigen::Vector2d(0.03, -0.02));
    c.initial_pose.position = Eigen::Vector2d(1.0, -0.3);
    c.initial_pose.heading = SO2d(M_PI / 6);
    c.duration = 60;
    configs.push_back(c);
  }
  BatchOptions<double> options;
  options.settle_after = 30;
  const auto result = runBatch(configs, circle, options);
  const double geometric = result.metrics[0].rms_position_error;
  EXPECT_LT(geometric, claim("comparison.constant_drift_geometric_rms_max"));
  for (std::size_t i = 1; i < configs.size(); ++i)
    EXPECT_GT(result.metrics[i].rms_position_error, claim("comparison.constant_drift_baseline_ratio_min") * geometric)
        << "law " << static_cast<int>(configs[i].controller.law);
  // And its estimate is on the drift at the end.
  EXPECT_LT(result.metrics[0].final_estimate_error, 1e-6);
}

}  // namespace
}  // namespace unicycle::test
