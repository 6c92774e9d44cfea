// From a path to a trajectory: generating one through 100 poses under the robot's limits (with
// the default shape and shaped for time), and
// evaluating it (the Trajectory itself and its PiecewisePolynomial form) at the times a 100 Hz
// controller asks for.
#include <unicycle/unicycle.hpp>

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

namespace {

using namespace unicycle;

/// 100 poses of a winding path about 1 m apart, the same on every call.
std::vector<Pose<double>> hundredPoses() {
  std::vector<Pose<double>> poses;
  Eigen::Vector2d p(0, 0);
  double heading = 0;
  for (int i = 0; i < 100; ++i) {
    poses.push_back({p, SO2d(heading)});
    const double turn = 0.8 * std::sin(0.7 * i);
    p += (0.8 + 0.4 * std::cos(1.3 * i)) * Eigen::Vector2d(std::cos(heading + turn / 2), std::sin(heading + turn / 2));
    heading += turn;
  }
  return poses;
}

TrajectoryConstraintsd limits() {
  TrajectoryConstraintsd c;
  c.max_speed = 1.0;
  c.max_acceleration = 0.5;
  c.max_deceleration = 0.5;
  c.max_centripetal_acceleration = 0.4;
  c.max_wheel_speed = 25.0;
  return c;  // the default step: a sample every 0.01 m of arc length
}

/// state.range(0) = 1: shaped for time (optimize_shape).
void TrajectoryGenerate100Poses(benchmark::State& state) {
  const auto poses = hundredPoses();
  auto c = limits();
  c.optimize_shape = state.range(0) == 1;
  double duration = 0;
  std::size_t samples = 0;
  for (auto _ : state) {
    Trajectoryd tr(poses, c);
    samples = tr.samples().size();
    duration = tr.duration();
    benchmark::DoNotOptimize(tr);
  }
  state.counters["samples"] = static_cast<double>(samples);
  state.counters["duration_s"] = duration;
}

/// The shape search alone (optimize_shape's work) on the same 100 poses.
void ShapeForTime100Poses(benchmark::State& state) {
  const auto poses = hundredPoses();
  const auto c = limits();
  std::vector<double> curvatures, scales;
  for (auto _ : state) {
    shapeForTime(poses, c, curvatures, scales);
    benchmark::DoNotOptimize(curvatures.data());
  }
}

/// evaluate(t) at the times of a 100 Hz loop, over and over from the start.
template <class Ref>
void evaluateAtLoopTimes(benchmark::State& state, const Ref& reference, double end) {
  double t = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(reference.evaluate(t));
    t += 0.01;
    if (t > end) t = 0;
  }
}

void TrajectoryEvaluate(benchmark::State& state) {
  const Trajectoryd tr(hundredPoses(), limits());
  evaluateAtLoopTimes(state, tr, tr.duration());
}

void TrajectoryReferenceEvaluate(benchmark::State& state) {
  const auto pp = Trajectoryd(hundredPoses(), limits()).reference();
  evaluateAtLoopTimes(state, pp, pp.endTime());
}

}  // namespace

BENCHMARK(TrajectoryGenerate100Poses)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(ShapeForTime100Poses)->Unit(benchmark::kMicrosecond);
BENCHMARK(TrajectoryEvaluate);
BENCHMARK(TrajectoryReferenceEvaluate);
