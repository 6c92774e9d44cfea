// unicycle._core: Many runs at once (batch.hpp).
#include "bindings.hpp"

namespace unicycle_py {

void bindBatch(py::module_& m) {
  m.def(
      "batch_simulate",
      [](const SampledSimulationConfigd& base, const py::handle& reference, const py::handle& positions,
         const py::handle& headings, const py::handle& kp, const py::handle& kr, const py::handle& gamma1,
         const py::handle& gamma2, const py::handle& disturbances, const py::handle& seeds, double settle_after,
         double settle_band, int threads, int record_every, const py::handle& progress) {
        const Referenced ref = requireReference(reference);  // before any other argument
        // The number of runs: the length of the first array given.
        py::ssize_t n = -1;
        auto length = [&](const py::handle& a, const char* name) {
          if (a.is_none()) return;
          const auto arr = realArray(a, name);
          const py::ssize_t len = arr.ndim() == 0 ? -1 : arr.shape(0);
          if (len < 0) throw py::value_error(std::string(name) + " must be an array with one entry per run");
          if (n >= 0 && len != n)
            throw py::value_error(std::string(name) + " must have " + std::to_string(n) + " rows (one per run), got " +
                                  std::to_string(len));
          n = len;
        };
        length(positions, "initial_positions");
        length(headings, "initial_headings");
        length(kp, "kp");
        length(kr, "kr");
        length(gamma1, "gamma1");
        length(gamma2, "gamma2");
        length(disturbances, "disturbances");
        length(seeds, "seeds");
        if (n < 0)
          throw py::value_error(
              "initial_positions, initial_headings, kp, kr, gamma1, gamma2, disturbances or seeds: give at least one "
              "array");
        const auto X0 = rows2(positions, "initial_positions", n);
        const auto D = rows2(disturbances, "disturbances", n);
        const auto th = headings.is_none() ? std::vector<double>() : vec1(headings, "initial_headings");
        const auto kps = kp.is_none() ? std::vector<double>() : vec1(kp, "kp");
        const auto krs = kr.is_none() ? std::vector<double>() : vec1(kr, "kr");
        const auto g1 = gamma1.is_none() ? std::vector<double>() : vec1(gamma1, "gamma1");
        const auto g2 = gamma2.is_none() ? std::vector<double>() : vec1(gamma2, "gamma2");
        const auto sd = seeds.is_none() ? std::vector<double>() : vec1(seeds, "seeds");
        BatchOverrides<double> overrides;
        overrides.initial_positions = X0;
        overrides.initial_headings = th;
        overrides.kp = kps;
        overrides.kr = krs;
        overrides.gamma1 = g1;
        overrides.gamma2 = g2;
        overrides.disturbances = D;
        for (double seed : sd) overrides.seeds.push_back(seedValue(seed, "seeds"));
        const auto configs = batchConfigs(base, overrides, static_cast<std::size_t>(n));
        BatchOptions<double> options;
        options.settle_after = settle_after;
        options.settle_band = settle_band;
        options.threads = threads;
        options.record_every = record_every;
        BatchResult<double> result;
        runInterruptible([&](RunControl& control) { result = runBatch(configs, ref, options, &control); }, progress);
        py::dict out;
        const std::size_t runs = result.metrics.size();
        auto column = [&](auto member) {
          py::array_t<double> a(static_cast<py::ssize_t>(runs));
          for (std::size_t i = 0; i < runs; ++i) a.mutable_at(i) = double(result.metrics[i].*member);
          return a;
        };
        out["final_position_error"] = column(&RunMetrics<double>::final_position_error);
        out["max_position_error"] = column(&RunMetrics<double>::max_position_error);
        out["rms_position_error"] = column(&RunMetrics<double>::rms_position_error);
        out["iae"] = column(&RunMetrics<double>::iae);
        out["final_attitude_error"] = column(&RunMetrics<double>::final_attitude_error);
        out["final_estimate_error"] = column(&RunMetrics<double>::final_estimate_error);
        out["max_estimate_error"] = column(&RunMetrics<double>::max_estimate_error);
        out["rms_speed"] = column(&RunMetrics<double>::rms_speed);
        out["max_abs_speed"] = column(&RunMetrics<double>::max_abs_speed);
        out["rms_yaw_rate"] = column(&RunMetrics<double>::rms_yaw_rate);
        out["max_abs_yaw_rate"] = column(&RunMetrics<double>::max_abs_yaw_rate);
        out["saturated_fraction"] = column(&RunMetrics<double>::saturated_fraction);
        out["settling_time"] = column(&RunMetrics<double>::settling_time);
        out["min_speed"] = column(&RunMetrics<double>::min_speed);
        out["faults"] = column(&RunMetrics<double>::faults);
        out["traction_lost"] = column(&RunMetrics<double>::traction_lost);
        if (result.records > 0) {
          const py::ssize_t r = result.records;
          py::array_t<double> t(r), X({static_cast<py::ssize_t>(runs), r, py::ssize_t(2)}),
              H({static_cast<py::ssize_t>(runs), r});
          std::copy(result.time.begin(), result.time.end(), t.mutable_data());
          std::copy(result.position.begin(), result.position.end(), X.mutable_data());
          std::copy(result.heading.begin(), result.heading.end(), H.mutable_data());
          out["t"] = t;
          out["X"] = X;
          out["theta"] = H;
        }
        return out;
      },
      py::arg("base"), py::arg("reference"), py::arg("initial_positions") = py::none(),
      py::arg("initial_headings") = py::none(), py::arg("kp") = py::none(), py::arg("kr") = py::none(),
      py::arg("gamma1") = py::none(), py::arg("gamma2") = py::none(), py::arg("disturbances") = py::none(),
      py::arg("seeds") = py::none(), py::arg("settle_after") = 0.0, py::arg("settle_band") = 0.01,
      py::arg("threads") = 0, py::arg("record_every") = 0, py::arg("progress") = py::none(),
      "Many sampled-data runs of `base` on one reference in one call, spread over `threads` threads (0: all "
      "cores) with no Python in the loop. Each array (one row per run) replaces that part of `base`: "
      "initial_positions (n, 2), initial_headings (n,), kp, kr, gamma1, gamma2 (n,) isotropic gains, "
      "disturbances (n, 2) parameters of base's disturbance model, seeds (n,) for the noise. Returns a dict "
      "of arrays of metrics, one entry per run, and with record_every > 0 also t, X (n, records, 2), theta. "
      "Ctrl-C stops it (KeyboardInterrupt); progress(done, total), when given, is called with the samples "
      "done over all runs every 50 ms.");
}

}  // namespace unicycle_py
