// unicycle._core: The Controller in the loop (sampled_simulation.hpp).
#include "bindings.hpp"

namespace unicycle_py {

namespace {
/// Stops as [(start, duration, known)], zones as [(start, end, max_speed)].
py::list stopsToPython(const std::vector<WheelStopd>& stops) {
  py::list out;
  for (const auto& s : stops) out.append(py::make_tuple(s.start, s.duration, s.known));
  return out;
}
std::vector<WheelStopd> stopsFromPython(const py::handle& v) {
  std::vector<WheelStopd> out;
  for (const auto& item : v) {
    const auto t = item.cast<py::tuple>();
    if (t.size() != 2 && t.size() != 3)
      throw py::value_error("stops: each must be (start, duration) or (start, duration, known)");
    out.push_back({t[0].cast<double>(), t[1].cast<double>(), t.size() == 3 && t[2].cast<bool>()});
  }
  return out;
}
py::list zonesToPython(const std::vector<SpeedZoned>& zones) {
  py::list out;
  for (const auto& z : zones) out.append(py::make_tuple(z.start, z.end, z.max_speed));
  return out;
}
std::vector<SpeedZoned> zonesFromPython(const py::handle& v) {
  std::vector<SpeedZoned> out;
  for (const auto& item : v) {
    const auto t = item.cast<py::tuple>();
    if (t.size() != 3) throw py::value_error("speed_zones: each must be (start, end, max_speed)");
    out.push_back({t[0].cast<double>(), t[1].cast<double>(), t[2].cast<double>()});
  }
  return out;
}
}  // namespace

void bindSampledSimulation(py::module_& m) {
  py::class_<SampledSimulationConfigd>(m, "SampledSimulationConfig",
                                       "A robot under the Controller: zero-order hold, exact plant, noise and delay.")
      .def(py::init([](const ControllerConfigd& c, const Disturbanced& d, const py::handle& x0, const py::handle& h0,
                       const py::handle& prior, double start, double duration, double pn, double hn,
                       unsigned long long seed, const py::handle& stops, const py::handle& zones) {
             SampledSimulationConfigd s;
             s.stops = stopsFromPython(stops);
             s.speed_zones = zonesFromPython(zones);
             s.controller = c;
             s.disturbance = d;
             s.initial_pose.position = vec2(x0, "initial_position");
             s.initial_pose.heading = heading(h0, "initial_heading");
             s.disturbance_prior = vec2OrZero(prior, "disturbance_prior");
             s.start_time = start;
             s.duration = duration;
             s.position_noise = pn;
             s.heading_noise = hn;
             s.seed = seed;
             detail::require(s.validate());
             return s;
           }),
           py::arg_v("controller", ControllerConfigd(), "ControllerConfig()"),
           py::arg_v("disturbance", Disturbanced::none(), "Disturbance.none()"),
           py::arg("initial_position") = py::make_tuple(0.0, 0.0), py::arg("initial_heading") = 0.0,
           py::arg("disturbance_prior") = py::none(), py::arg("start_time") = 0.0, py::arg("duration") = 1.0,
           py::arg("position_noise") = 0.0, py::arg("heading_noise") = 0.0, py::arg("seed") = 1,
           py::arg("stops") = py::list(), py::arg("speed_zones") = py::list())
      .def_property(
          "stops", [](const SampledSimulationConfigd& c) { return stopsToPython(c.stops); },
          validatedSetterWith<SampledSimulationConfigd>(
              [](SampledSimulationConfigd& c, const py::handle& v) { c.stops = stopsFromPython(v); }),
          "Wheel stops: a list of tuples of a start time [s], a length [s] and whether the Controller is told "
          "(it is then paused over the stop); the wheels are held still whatever the command.")
      .def_property(
          "speed_zones", [](const SampledSimulationConfigd& c) { return zonesToPython(c.speed_zones); },
          validatedSetterWith<SampledSimulationConfigd>(
              [](SampledSimulationConfigd& c, const py::handle& v) { c.speed_zones = zonesFromPython(v); }),
          "Slow zones: a list of tuples of a start and an end time [s] and a speed limit [m/s], the "
          "Controller's speed limit lowered to it from the start to the end.")
      .def_property("controller", fieldGetter(&SampledSimulationConfigd::controller),
                    validatedSetter(&SampledSimulationConfigd::controller))
      .def_property("disturbance", fieldGetter(&SampledSimulationConfigd::disturbance),
                    validatedSetter(&SampledSimulationConfigd::disturbance))
      .def_property("start_time", fieldGetter(&SampledSimulationConfigd::start_time),
                    validatedSetter(&SampledSimulationConfigd::start_time))
      .def_property("duration", fieldGetter(&SampledSimulationConfigd::duration),
                    validatedSetter(&SampledSimulationConfigd::duration))
      .def_property(
          "disturbance_prior", [](const SampledSimulationConfigd& c) { return toArray(c.disturbance_prior); },
          validatedSetterWith<SampledSimulationConfigd>([](SampledSimulationConfigd& c, const py::handle& v) {
            c.disturbance_prior = vec2(v, "disturbance_prior");
          }))
      .def_property("position_noise", fieldGetter(&SampledSimulationConfigd::position_noise),
                    validatedSetter(&SampledSimulationConfigd::position_noise))
      .def_property("heading_noise", fieldGetter(&SampledSimulationConfigd::heading_noise),
                    validatedSetter(&SampledSimulationConfigd::heading_noise))
      .def_property("seed", fieldGetter(&SampledSimulationConfigd::seed),
                    validatedSetter(&SampledSimulationConfigd::seed))
      .def_property(
          "initial_position", [](const SampledSimulationConfigd& c) { return toArray(c.initial_pose.position); },
          validatedSetterWith<SampledSimulationConfigd>([](SampledSimulationConfigd& c, const py::handle& v) {
            c.initial_pose.position = vec2(v, "initial_position");
          }))
      .def_property(
          "initial_heading", [](const SampledSimulationConfigd& c) { return c.initial_pose.heading; },
          validatedSetterWith<SampledSimulationConfigd>([](SampledSimulationConfigd& c, const py::handle& v) {
            c.initial_pose.heading = heading(v, "initial_heading");
          }))
      .def("__repr__",
           [](const SampledSimulationConfigd& c) {
             return "SampledSimulationConfig(period=" + fmt(c.controller.period) + ", duration=" + fmt(c.duration) +
                    ")";
           })
      .def(py::pickle(
          [](const SampledSimulationConfigd& c) {
            return py::make_tuple(c.controller, c.disturbance, c.initial_pose, c.disturbance_prior, c.start_time,
                                  c.duration, c.position_noise, c.heading_noise, c.seed, stopsToPython(c.stops),
                                  zonesToPython(c.speed_zones));
          },
          [](const py::tuple& state) {
            const PickledState t(state, "SampledSimulationConfig", {9, 11});
            SampledSimulationConfigd c;
            c.controller = t[0].cast<ControllerConfigd>();
            c.disturbance = t[1].cast<Disturbanced>();
            c.initial_pose = t[2].cast<Posed>();
            c.disturbance_prior = t[3].cast<Vec2>();
            c.start_time = t[4].cast<double>();
            c.duration = t[5].cast<double>();
            c.position_noise = t[6].cast<double>();
            c.heading_noise = t[7].cast<double>();
            c.seed = t[8].cast<unsigned long long>();
            if (t.has(11)) {
              c.stops = stopsFromPython(t[9]);
              c.speed_zones = zonesFromPython(t[10]);
            }
            detail::require(c.validate());
            return c;
          }));

  py::class_<SampledLogd, SimulationLog<double>> sampled_log(
      m, "SampledLog", "One row per sample; commands are those in effect from that sample on.");
  sampled_log.def_readonly("requested_speed", &SampledLogd::requested_speed)
      .def_readonly("requested_yaw_rate", &SampledLogd::requested_yaw_rate)
      .def_readonly("saturated", &SampledLogd::saturated)
      .def("__repr__", [](const SampledLogd& l) { return "SampledLog(rows=" + std::to_string(l.size()) + ")"; })
      .def(py::pickle(
          [](const SampledLogd& l) {
            return py::make_tuple(logState(l), l.requested_speed, l.requested_yaw_rate, l.saturated);
          },
          [](const py::tuple& state) {
            const PickledState t(state, "SampledLog", {4});
            SampledLogd l;
            restoreLog(l, t[0].cast<py::tuple>());
            l.requested_speed = t[1].cast<Eigen::VectorXd>();
            l.requested_yaw_rate = t[2].cast<Eigen::VectorXd>();
            l.saturated = t[3].cast<Eigen::VectorXi>();
            for (const auto& [name, rows] :
                 {std::pair<const char*, Eigen::Index>{"requested_speed", l.requested_speed.size()},
                  {"requested_yaw_rate", l.requested_yaw_rate.size()},
                  {"saturated", l.saturated.size()}})
              requireLogRows("SampledLog", name, rows, l.time.size());
            return l;
          }));

  py::class_<SampledSimulationd>(m, "SampledSimulation", "Runs a SampledSimulationConfig on a reference, in C++.")
      .def(py::init<const SampledSimulationConfigd&>(), py::arg("config"))
      .def_property_readonly("config", &SampledSimulationd::config)
      .def(
          "run",
          [](const SampledSimulationd& s, const py::handle& reference, const py::handle& progress) {
            const Referenced ref = requireReference(reference);
            SampledLogd log;
            runInterruptible([&](RunControl& control) { s.run(ref, log, &control); }, progress);
            return log;
          },
          py::arg("reference"), py::arg("progress") = py::none(),
          "The whole run in one call; returns a SampledLog. Ctrl-C stops it (KeyboardInterrupt); "
          "progress(done, total), when given, is called with the samples done every 50 ms.")
      .def("__repr__",
           [](const SampledSimulationd& s) {
             return "SampledSimulation(period=" + fmt(s.config().controller.period) + ")";
           })
      .def(py::pickle([](const SampledSimulationd& s) { return py::make_tuple(s.config()); },
                      [](const py::tuple& state) {
                        const PickledState t(state, "SampledSimulation", {1});
                        return SampledSimulationd(t[0].cast<SampledSimulationConfigd>());
                      }));
}

}  // namespace unicycle_py
