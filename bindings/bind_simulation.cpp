// unicycle._core: The paper's continuous closed loop (simulation.hpp).
#include "bindings.hpp"

namespace unicycle_py {

void bindSimulation(py::module_& m) {
  py::class_<SimulationConfigd>(m, "SimulationConfig", "Gains, disturbance, initial state, duration and step of a run.")
      .def(py::init([](const TrackerGainsd& tg, const EstimatorGainsd& eg, const Disturbanced& d, const py::handle& x0,
                       const py::handle& h0, const py::handle& prior, const py::handle& rate, double start,
                       double duration, double step, double min_speed, HeadingMode mode) {
             SimulationConfigd c;
             c.tracker = tg;
             c.estimator = eg;
             c.disturbance = d;
             c.initial_pose.position = vec2(x0, "initial_position");
             c.initial_pose.heading = heading(h0, "initial_heading");
             c.disturbance_prior = vec2OrZero(prior, "disturbance_prior");
             c.rate_prior = vec2OrZero(rate, "rate_prior");
             c.start_time = start;
             c.duration = duration;
             c.step = step;
             c.minimum_speed = min_speed;
             c.mode = mode;
             detail::require(c.validate());
             return c;
           }),
           py::arg_v("tracker", TrackerGainsd::paper(), "TrackerGains.paper()"),
           py::arg_v("estimator", EstimatorGainsd::paper(), "EstimatorGains.paper()"),
           py::arg_v("disturbance", Disturbanced::none(), "Disturbance.none()"),
           py::arg("initial_position") = py::make_tuple(0.0, 0.0), py::arg("initial_heading") = 0.0,
           py::arg("disturbance_prior") = py::none(), py::arg("rate_prior") = py::none(), py::arg("start_time") = 0.0,
           py::arg("duration") = 1.0, py::arg("step") = 0.01,
           py::arg("minimum_speed") = GeometricTrackerd::defaultMinimumSpeed(),
           py::arg_v("mode", HeadingMode::kBidirectional, "HeadingMode.BIDIRECTIONAL"))
      .def_static("paper", &SimulationConfigd::paper, py::arg("duration"), "The paper's Section 4 set-up.")
      .def_property("tracker", fieldGetter(&SimulationConfigd::tracker), validatedSetter(&SimulationConfigd::tracker))
      .def_property("estimator", fieldGetter(&SimulationConfigd::estimator),
                    validatedSetter(&SimulationConfigd::estimator))
      .def_property("disturbance", fieldGetter(&SimulationConfigd::disturbance),
                    validatedSetter(&SimulationConfigd::disturbance))
      .def_property(
          "initial_position", [](const SimulationConfigd& c) { return toArray(c.initial_pose.position); },
          validatedSetterWith<SimulationConfigd>(
              [](SimulationConfigd& c, const py::handle& v) { c.initial_pose.position = vec2(v, "initial_position"); }))
      .def_property(
          "initial_heading", [](const SimulationConfigd& c) { return c.initial_pose.heading; },
          validatedSetterWith<SimulationConfigd>([](SimulationConfigd& c, const py::handle& v) {
            c.initial_pose.heading = heading(v, "initial_heading");
          }))
      .def_property(
          "disturbance_prior", [](const SimulationConfigd& c) { return toArray(c.disturbance_prior); },
          validatedSetterWith<SimulationConfigd>(
              [](SimulationConfigd& c, const py::handle& v) { c.disturbance_prior = vec2(v, "disturbance_prior"); }))
      .def_property(
          "rate_prior", [](const SimulationConfigd& c) { return toArray(c.rate_prior); },
          validatedSetterWith<SimulationConfigd>(
              [](SimulationConfigd& c, const py::handle& v) { c.rate_prior = vec2(v, "rate_prior"); }))
      .def_property("start_time", fieldGetter(&SimulationConfigd::start_time),
                    validatedSetter(&SimulationConfigd::start_time))
      .def_property("duration", fieldGetter(&SimulationConfigd::duration),
                    validatedSetter(&SimulationConfigd::duration))
      .def_property("step", fieldGetter(&SimulationConfigd::step), validatedSetter(&SimulationConfigd::step))
      .def_property("minimum_speed", fieldGetter(&SimulationConfigd::minimum_speed),
                    validatedSetter(&SimulationConfigd::minimum_speed))
      .def_property("mode", fieldGetter(&SimulationConfigd::mode), validatedSetter(&SimulationConfigd::mode))
      .def("__repr__",
           [](const SimulationConfigd& c) {
             return "SimulationConfig(duration=" + fmt(c.duration) + ", step=" + fmt(c.step) +
                    ", initial_position=" + fmt(c.initial_pose.position) +
                    ", initial_heading=" + fmt(c.initial_pose.heading.angle()) + ")";
           })
      .def(py::pickle(
          [](const SimulationConfigd& c) {
            return py::make_tuple(c.tracker, c.estimator, c.disturbance, c.initial_pose, c.disturbance_prior,
                                  c.rate_prior, c.start_time, c.duration, c.step, c.minimum_speed, c.mode);
          },
          [](const py::tuple& state) {
            const PickledState t(state, "SimulationConfig", {11});
            SimulationConfigd c;
            c.tracker = t[0].cast<TrackerGainsd>();
            c.estimator = t[1].cast<EstimatorGainsd>();
            c.disturbance = t[2].cast<Disturbanced>();
            c.initial_pose = t[3].cast<Posed>();
            c.disturbance_prior = t[4].cast<Vec2>();
            c.rate_prior = t[5].cast<Vec2>();
            c.start_time = t[6].cast<double>();
            c.duration = t[7].cast<double>();
            c.step = t[8].cast<double>();
            c.minimum_speed = t[9].cast<double>();
            c.mode = t[10].cast<HeadingMode>();
            detail::require(c.validate());
            return c;
          }));

  py::class_<SimulationLog<double>> simulation_log(m, "SimulationLog",
                                                   "Time series of a run: one row per step boundary.");
  bindLogColumns(simulation_log);
  simulation_log
      .def("__repr__",
           [](const SimulationLog<double>& l) { return "SimulationLog(rows=" + std::to_string(l.size()) + ")"; })
      .def(py::pickle([](const SimulationLog<double>& l) { return logState(l); },
                      [](const py::tuple& state) {
                        SimulationLog<double> l;
                        restoreLog(l, state);
                        return l;
                      }));

  py::class_<ClosedLoopSimulationd>(m, "ClosedLoopSimulation",
                                    "The continuous closed loop by RK4, steps aligned to the reference's breakpoints.")
      .def(py::init<const SimulationConfigd&>(), py::arg("config"))
      .def_property_readonly("config", &ClosedLoopSimulationd::config)
      .def(
          "time_grid", [](const ClosedLoopSimulationd& s, const PiecewisePolynomiald& r) { return s.timeGrid(r); },
          py::arg("reference"))
      .def(
          "time_grid", [](const ClosedLoopSimulationd& s, const Circled& r) { return s.timeGrid(r); },
          py::arg("reference"))
      .def(
          "run",
          [](const ClosedLoopSimulationd& s, const PiecewisePolynomiald& r, const py::handle& progress) {
            SimulationLog<double> log;
            runInterruptible([&](RunControl& control) { s.run(r, log, &control); }, progress);
            return log;
          },
          py::arg("reference"), py::arg("progress") = py::none(), "The whole run in one call; returns a SimulationLog.")
      .def(
          "run",
          [](const ClosedLoopSimulationd& s, const Circled& r, const py::handle& progress) {
            SimulationLog<double> log;
            runInterruptible([&](RunControl& control) { s.run(r, log, &control); }, progress);
            return log;
          },
          py::arg("reference"), py::arg("progress") = py::none())
      .def("__repr__",
           [](const ClosedLoopSimulationd& s) {
             return "ClosedLoopSimulation(duration=" + fmt(s.config().duration) + ")";
           })
      .def(py::pickle([](const ClosedLoopSimulationd& s) { return py::make_tuple(s.config()); },
                      [](const py::tuple& state) {
                        const PickledState t(state, "ClosedLoopSimulation", {1});
                        return ClosedLoopSimulationd(t[0].cast<SimulationConfigd>());
                      }));
}

}  // namespace unicycle_py
