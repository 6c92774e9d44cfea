// No allocation per step: every operator new and every malloc of the process is counted while
// the per-step calls run, and the count must stay at zero. A binary of its own, since it
// replaces the global allocation functions.
#include <gtest/gtest.h>
#include <unicycle/unicycle.hpp>

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
void count() noexcept {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

#if !defined(__SANITIZE_ADDRESS__)
// malloc itself, for allocations that bypass operator new (glibc exports __libc_malloc).
extern "C" void* __libc_malloc(std::size_t);
extern "C" void* __libc_calloc(std::size_t, std::size_t);
extern "C" void* __libc_realloc(void*, std::size_t);
extern "C" void* malloc(std::size_t n) {
  count();
  return __libc_malloc(n);
}
extern "C" void* calloc(std::size_t n, std::size_t m) {
  count();
  return __libc_calloc(n, m);
}
extern "C" void* realloc(void* p, std::size_t n) {
  count();
  return __libc_realloc(p, n);
}
constexpr bool kCountsMalloc = true;
void* rawMalloc(std::size_t n) { return __libc_malloc(n); }
#else
constexpr bool kCountsMalloc = false;  // AddressSanitizer owns malloc; operator new is still counted
void* rawMalloc(std::size_t n) { return std::malloc(n); }
#endif

void* operator new(std::size_t n) {
  count();
  if (void* p = rawMalloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  count();
  if (void* p = rawMalloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, std::align_val_t a) {
  count();
  if (void* p = std::aligned_alloc(
          static_cast<std::size_t>(a),
          (n + static_cast<std::size_t>(a) - 1) / static_cast<std::size_t>(a) * static_cast<std::size_t>(a)))
    return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) { return operator new(n, a); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace {

using namespace unicycle;

template <class F>
long allocationsDuring(F&& f) {
  g_allocations = 0;
  g_counting = true;
  f();
  g_counting = false;
  return g_allocations.load();
}

TEST(Allocation, TheHookCountsBothNewAndMalloc) {
  EXPECT_EQ(allocationsDuring([] {
              int* volatile p = new int(3);  // volatile: the pair may not be elided
              delete p;
            }),
            1);
  if (kCountsMalloc) EXPECT_EQ(allocationsDuring([] { std::free(std::malloc(16)); }), 1);
  EXPECT_GE(allocationsDuring([] {
              std::vector<double> v(100);
              (void)v;
            }),
            1);
}

TEST(Allocation, NoneInTrackerEstimatorControllerOrSimulationSteps) {
  const GeometricTrackerd tracker(TrackerGainsd::paper());
  SampledIIEstimatord sampled(EstimatorGainsd::paper(), 0.01);
  IIEstimatord estimator(EstimatorGainsd::paper());
  ControllerConfigd config;
  config.limits.max_speed = 0.25;
  config.limits.max_acceleration = 1.0;
  config.input_delay = 2;
  Controllerd controller(config);
  const auto square = references::square<double>();
  const Referenced any(square);
  SimulationConfigd sim_config = SimulationConfigd::paper(120);
  const ClosedLoopSimulationd simulation(sim_config);
  const Unicycled plant(Disturbanced::paper());
  auto state = simulation.initialState();
  Posed pose;
  controller.reset(pose.position, pose.heading);
  sampled.reset(pose.position, pose.heading);
  double sink = 0;
  const long n = allocationsDuring([&] {
    for (int k = 0; k < 2000; ++k) {
      const double t = 0.01 * k;
      const auto ref = square.evaluate(t);
      const auto out =
          tracker.compute(pose.position, pose.heading, ref, sampled.disturbance(), sampled.disturbanceRate());
      sampled.update(pose.position, pose.heading, out.speed, out.yaw_rate);
      sink += estimator.derivative(pose.position, out.speed * pose.heading.forward()).sum();
      const auto c = controller.step(t, pose.position, pose.heading, any);
      pose = plant.exactStep(pose, c.command.speed, c.command.yaw_rate, 0.01);
      state = simulation.step(t, 0.01, state, square);
      sink += c.command.speed + state.position.x();
    }
    // faults too
    const auto bad = controller.step(0.0, Eigen::Vector2d(std::nan(""), 0.0), pose.heading, any);
    sink += bad.command.speed;
  });
  EXPECT_EQ(n, 0);
  EXPECT_TRUE(std::isfinite(sink));
}

// A whole run allocates its log and its set-up once, up front: the count does not depend on
// how long the run is.
TEST(Allocation, ARunAllocatesTheSameWhateverItsLength) {
  const auto square = references::square<double>();
  auto continuous = [&](double duration) {
    const ClosedLoopSimulationd simulation(SimulationConfigd::paper(duration));
    SimulationLog<double> log;
    return allocationsDuring([&] { simulation.run(square, log); });
  };
  auto sampled = [&](double duration) {
    SampledSimulationConfigd c;
    c.duration = duration;
    c.position_noise = 0.001;
    const SampledSimulationd simulation(c);
    SampledLogd log;
    return allocationsDuring([&] { simulation.run(square, log); });
  };
  const long c12 = continuous(12), c120 = continuous(120), s12 = sampled(12), s120 = sampled(120);
  EXPECT_EQ(c12, c120);
  EXPECT_EQ(s12, s120);
  EXPECT_LE(c120, 16);  // ten log columns, the time grid and the breakpoints
  EXPECT_LE(s120, 32);  // thirteen log columns and the controller's set-up
}

}  // namespace
