// Many sampled-data runs at once, spread over threads: for gain tuning, Monte Carlo studies and
// regions of attraction. Each run is summarised by metrics computed on the fly, and optionally
// recorded every few samples; nothing is allocated per step and no lock is taken per run.
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/sampled_simulation.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace unicycle {

/// Summary of one run. "Settled" is t ≥ settle_after.
template <class Scalar>
struct RunMetrics {
  Scalar final_position_error = 0;  ///< ‖X − X_d‖ at the last sample [m]
  Scalar max_position_error = 0;    ///< max ‖X − X_d‖, settled [m]
  Scalar rms_position_error = 0;    ///< RMS ‖X − X_d‖, settled [m]
  Scalar iae = 0;                   ///< ∫ ‖X − X_d‖ dt over the whole run [m·s]
  Scalar final_attitude_error = 0;  ///< |e_R| at the last sample
  Scalar final_estimate_error = 0;  ///< ‖δ − δ̂‖ at the last sample [m/s]
  Scalar max_estimate_error = 0;    ///< max ‖δ − δ̂‖, settled [m/s]
  Scalar rms_speed = 0;             ///< RMS of the applied v [m/s]
  Scalar max_abs_speed = 0;         ///< peak |v| [m/s]
  Scalar rms_yaw_rate = 0;          ///< RMS of the applied r [rad/s]
  Scalar max_abs_yaw_rate = 0;      ///< peak |r| [rad/s]
  Scalar saturated_fraction = 0;    ///< share of samples where a limit acted
  Scalar settling_time = 0;         ///< last time ‖X − X_d‖ exceeded settle_band (0 if never) [s]
  int faults = 0;                   ///< samples with a fault status
  int traction_lost = 0;            ///< samples with traction reported lost (controller/traction.hpp)
  Scalar min_speed = 0;             ///< lowest applied v (negative: the robot reversed) [m/s]
};

/// The most threads a batch starts.
constexpr int kMaxBatchThreads = 1024;

template <class Scalar>
struct BatchOptions {
  Scalar settle_after = 0;            ///< start of the settled window [s]
  Scalar settle_band = Scalar(0.01);  ///< band for the settling time [m]
  int threads = 0;                    ///< 0: every hardware thread; at most kMaxThreads
  int record_every = 0;               ///< > 0: record X and θ every this many samples
};

template <class Scalar>
struct BatchResult {
  std::vector<RunMetrics<Scalar>> metrics;
  /// With record_every > 0: run i, record j at [i * records + j]; X has two entries per record.
  Eigen::Index records = 0;
  std::vector<Scalar> time;      ///< the recorded instants (the same for every run)
  std::vector<Scalar> position;  ///< runs × records × 2
  std::vector<Scalar> heading;   ///< runs × records
  /// False when a RunControl cancelled the batch: the runs not finished then hold zero metrics.
  bool completed = true;
  int threads = 0;  ///< the threads that ran (fewer than asked when the system refused more)
};

namespace detail {
template <class Scalar, class Ref>
RunMetrics<Scalar> runOne(const SampledSimulationConfig<Scalar>& config, const Ref& reference,
                          const BatchOptions<Scalar>& options, Scalar* position, Scalar* heading, RunControl* control,
                          bool& completed) {
  const SampledSimulation<Scalar> simulation(config);
  RunMetrics<Scalar> m;
  m.min_speed = std::numeric_limits<Scalar>::infinity();
  Scalar sum_e2 = 0, sum_v2 = 0, sum_r2 = 0;
  long settled = 0, saturated = 0;
  const Eigen::Index n = simulation.samples();
  const Scalar h = config.controller.period;
  completed = simulation.runWith(
      reference,
      [&](const auto& s) {
        const Scalar e = (s.pose.position - s.reference.position).norm();
        const Scalar z = (s.disturbance - s.output.disturbance_estimate).norm();
        m.iae += e * h;
        if (s.time >= options.settle_after) {
          m.max_position_error = std::max(m.max_position_error, e);
          m.max_estimate_error = std::max(m.max_estimate_error, z);
          sum_e2 += e * e;
          ++settled;
        }
        if (e > options.settle_band) m.settling_time = static_cast<Scalar>(s.time - Time(config.start_time));
        sum_v2 += s.applied.speed * s.applied.speed;
        sum_r2 += s.applied.yaw_rate * s.applied.yaw_rate;
        m.max_abs_speed = std::max(m.max_abs_speed, std::abs(s.applied.speed));
        m.max_abs_yaw_rate = std::max(m.max_abs_yaw_rate, std::abs(s.applied.yaw_rate));
        m.min_speed = std::min(m.min_speed, s.applied.speed);
        saturated += s.output.saturated;
        m.faults += isFault(s.output.status);
        m.traction_lost += s.output.traction_lost;
        if (s.index == n - 1) {
          m.final_position_error = e;
          m.final_attitude_error = std::abs(s.output.tracker.attitude_error);
          m.final_estimate_error = z;
        }
        if (position && options.record_every > 0 && s.index % options.record_every == 0) {
          const Eigen::Index j = s.index / options.record_every;
          position[2 * j] = s.pose.position.x();
          position[2 * j + 1] = s.pose.position.y();
          heading[j] = s.pose.heading.angle();
        }
      },
      control);
  m.rms_position_error = settled ? std::sqrt(sum_e2 / Scalar(settled)) : Scalar(0);
  m.rms_speed = std::sqrt(sum_v2 / Scalar(n));
  m.rms_yaw_rate = std::sqrt(sum_r2 / Scalar(n));
  m.saturated_fraction = Scalar(saturated) / Scalar(n);
  return m;
}
}  // namespace detail

/// What varies between the runs of a batch built from one base configuration: each non-empty
/// list holds one entry per run and replaces that part of the base (isotropic gains).
template <class Scalar>
struct BatchOverrides {
  std::vector<Vector2<Scalar>> initial_positions;
  std::vector<Scalar> initial_headings;  ///< [rad]
  std::vector<Scalar> kp, kr, gamma1, gamma2;
  std::vector<Vector2<Scalar>> disturbances;  ///< the parameters of the base's disturbance model
  std::vector<unsigned long long> seeds;
};

/// The configurations of n runs: the base with each run's overrides. Throws InvalidArgument
/// naming a list whose length is not n, or a non-finite heading.
template <class Scalar>
std::vector<SampledSimulationConfig<Scalar>> batchConfigs(const SampledSimulationConfig<Scalar>& base,
                                                          const BatchOverrides<Scalar>& o, std::size_t n) {
  auto check = [n](const char* name, std::size_t size) {
    if (size != 0 && size != n)
      detail::fail(name, "must have " + std::to_string(n) + " entries (one per run), got " + std::to_string(size));
  };
  check("initial_positions", o.initial_positions.size());
  check("initial_headings", o.initial_headings.size());
  check("kp", o.kp.size());
  check("kr", o.kr.size());
  check("gamma1", o.gamma1.size());
  check("gamma2", o.gamma2.size());
  check("disturbances", o.disturbances.size());
  check("seeds", o.seeds.size());
  std::vector<SampledSimulationConfig<Scalar>> configs(n, base);
  for (std::size_t i = 0; i < n; ++i) {
    auto& c = configs[i];
    if (!o.initial_positions.empty()) c.initial_pose.position = o.initial_positions[i];
    if (!o.initial_headings.empty()) {
      detail::requireFinite("initial_headings", o.initial_headings[i]);
      c.initial_pose.heading = SO2<Scalar>(o.initial_headings[i]);
    }
    if (!o.kp.empty()) c.controller.tracker.kp = Matrix2<Scalar>::Identity() * o.kp[i];
    if (!o.kr.empty()) c.controller.tracker.kr = o.kr[i];
    if (!o.gamma1.empty()) c.controller.estimator.gamma1 = Matrix2<Scalar>::Identity() * o.gamma1[i];
    if (!o.gamma2.empty()) c.controller.estimator.gamma2 = Matrix2<Scalar>::Identity() * o.gamma2[i];
    if (!o.disturbances.empty()) c.disturbance.parameters = o.disturbances[i];
    if (!o.seeds.empty()) c.seed = o.seeds[i];
  }
  return configs;
}

/// The samples of a batch: each run's (when all are equal, else -1) and all runs' together.
struct BatchSamples {
  Eigen::Index per_run = -1;
  long long total = 0;
};

/// Validates every configuration (std::invalid_argument names the run and the parameter) and
/// counts the samples; with `equal`, the runs must all have the same number of samples.
template <class Scalar>
BatchSamples batchSamples(const std::vector<SampledSimulationConfig<Scalar>>& configs, bool equal = false) {
  BatchSamples out;
  for (std::size_t i = 0; i < configs.size(); ++i) {
    if (const Problem problem = configs[i].validate()) {
#ifdef UNICYCLE_NO_EXCEPTIONS
      detail::raise(problem);
#else
      throw InvalidArgument("run " + std::to_string(i) + ": " + problem.message());
#endif
    }
    const Eigen::Index n = SampledSimulation<Scalar>(configs[i]).samples();
    if (equal && out.per_run >= 0 && n != out.per_run)
      detail::fail("configs", "must all have the same number of samples to be recorded together");
    out.per_run = i == 0 || n == out.per_run ? n : -1;
    out.total += static_cast<long long>(n);
  }
  return out;
}

/// Runs every configuration on the reference, spread over options.threads threads. The configs
/// are validated before any run starts (std::invalid_argument names the run and the parameter).
/// When the system refuses a thread, the batch runs on the threads it has (at least the
/// caller's). With a control, progress counts every run's samples and a cancellation stops
/// every run at its next chunk (result.completed is then false).
template <class Scalar, class Ref>
BatchResult<Scalar> runBatch(const std::vector<SampledSimulationConfig<Scalar>>& configs, const Ref& reference,
                             const BatchOptions<Scalar>& options = {}, RunControl* control = nullptr) {
  if (options.threads < 0 || options.threads > kMaxBatchThreads)
    detail::fail("threads", "must be in [0, " + std::to_string(kMaxBatchThreads) + "] (0: all cores), got " +
                                std::to_string(options.threads));
  if (options.record_every < 0)
    detail::fail("record_every", "must be ≥ 0, got " + std::to_string(options.record_every));
  detail::requireFinite("settle_after", options.settle_after);
  detail::requirePositive("settle_band", options.settle_band);
  const BatchSamples counted = batchSamples(configs, options.record_every > 0);
  const Eigen::Index samples = counted.per_run;
  if (control) control->total = counted.total;
  BatchResult<Scalar> result;
  result.metrics.resize(configs.size());
  if (options.record_every > 0 && !configs.empty()) {
    result.records = (samples - 1) / options.record_every + 1;
    result.time.resize(static_cast<std::size_t>(result.records));
    for (Eigen::Index j = 0; j < result.records; ++j)
      result.time[j] = configs[0].start_time + Scalar(j * options.record_every) * configs[0].controller.period;
    result.position.resize(configs.size() * static_cast<std::size_t>(result.records) * 2);
    result.heading.resize(configs.size() * static_cast<std::size_t>(result.records));
  }
  const int threads = std::max(
      1, std::min<int>(options.threads > 0 ? options.threads : int(std::max(1u, std::thread::hardware_concurrency())),
                       int(std::max<std::size_t>(1, configs.size()))));
  std::atomic<std::size_t> next{0};
  std::atomic<bool> cancelled{false};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto worker = [&] {
    for (;;) {
      if (cancelled) return;
      const std::size_t i = next.fetch_add(1);
      if (i >= configs.size()) return;
      try {
        Scalar* pos = result.records ? result.position.data() + i * std::size_t(result.records) * 2 : nullptr;
        Scalar* head = result.records ? result.heading.data() + i * std::size_t(result.records) : nullptr;
        bool completed = true;
        result.metrics[i] = detail::runOne(configs[i], reference, options, pos, head, control, completed);
        if (!completed) {
          result.metrics[i] = RunMetrics<Scalar>{};
          cancelled = true;
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(threads - 1));
  for (int k = 1; k < threads; ++k) {
    try {
      pool.emplace_back(worker);
    } catch (const std::system_error&) {
      break;  // the system has no more threads to give: the ones started share the work
    }
  }
  result.threads = int(pool.size()) + 1;
  worker();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  result.completed = !cancelled;
  return result;
}

}  // namespace unicycle
