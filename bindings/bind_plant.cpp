// unicycle._core: The plant and its disturbances (plant.hpp).
#include "bindings.hpp"

namespace unicycle_py {

void bindPlant(py::module_& m) {
  py::enum_<DisturbanceKind>(m, "DisturbanceKind")
      .value("NONE", DisturbanceKind::kNone)
      .value("CONSTANT", DisturbanceKind::kConstant)
      .value("SPEED_PROPORTIONAL_SLIP", DisturbanceKind::kSpeedProportionalSlip)
      .value("ROTATING_DRIFT", DisturbanceKind::kRotatingDrift);
  py::class_<Disturbanced>(m, "Disturbance",
                           "Translational disturbance models: none, constant, speed-proportional slip, rotating drift.")
      .def(py::init<>())
      .def_static("none", &Disturbanced::none)
      .def_static(
          "constant", [](const py::handle& d) { return Disturbanced::constant(vec2(d, "delta")); }, py::arg("delta"))
      .def_static("speed_proportional_slip", &Disturbanced::speedProportionalSlip, py::arg("delta_x"),
                  py::arg("delta_y"), "δ = ‖v‖ diag(δx, δy) R e2 (‖v‖ the absolute forward speed).")
      .def_static(
          "rotating_drift",
          [](const py::handle& d, double rate) { return Disturbanced::rotatingDrift(vec2(d, "delta0"), rate); },
          py::arg("delta0"), py::arg("rate"), "δ(t) = exp(ω t) δ0: a drift whose direction turns at ω = rate [rad/s].")
      .def_static("paper", &Disturbanced::paper, "δx = δy = 0.1.")
      .def_readonly("kind", &Disturbanced::kind)
      .def_property_readonly("parameters", [](const Disturbanced& d) { return toArray(d.parameters); })
      .def_readonly("rate", &Disturbanced::rate)
      .def(
          "__call__",
          [](const Disturbanced& d, double v, const py::handle& h, double t) {
            return toArray(d(v, heading(h, "heading"), t));
          },
          py::arg("speed"), py::arg("heading"), py::arg("time") = 0.0)
      .def("__repr__",
           [](const Disturbanced& d) {
             switch (d.kind) {
               case DisturbanceKind::kConstant:
                 return "Disturbance.constant(" + fmt(d.parameters) + ")";
               case DisturbanceKind::kSpeedProportionalSlip:
                 return "Disturbance.speed_proportional_slip(" + fmt(d.parameters.x()) + ", " + fmt(d.parameters.y()) +
                        ")";
               case DisturbanceKind::kRotatingDrift:
                 return "Disturbance.rotating_drift(" + fmt(d.parameters) + ", " + fmt(d.rate) + ")";
               default:
                 return std::string("Disturbance.none()");
             }
           })
      .def(fieldPickle(&Disturbanced::kind, &Disturbanced::parameters, &Disturbanced::rate));

  py::class_<Posed>(m, "Pose", "Position X and heading R.")
      .def(py::init([](const py::handle& x, const py::handle& h) {
             Posed p;
             p.position = vec2(x, "position");
             p.heading = heading(h, "heading");
             return p;
           }),
           py::arg("position") = py::make_tuple(0.0, 0.0), py::arg("heading") = 0.0)
      .def_property_readonly("position", [](const Posed& p) { return toArray(p.position); })
      .def_readonly("heading", &Posed::heading)
      .def("__repr__",
           [](const Posed& p) {
             return "Pose(position=" + fmt(p.position) + ", heading=" + fmt(p.heading.angle()) + ")";
           })
      .def(fieldPickle(&Posed::position, &Posed::heading));

  py::class_<Unicycled>(m, "Unicycle", "Plant: Ẋ = v R e1 + δ, Ṙ = R hat(r).")
      .def(py::init<const Disturbanced&>(), py::arg_v("disturbance", Disturbanced::none(), "Disturbance.none()"))
      .def_property_readonly("disturbance", &Unicycled::disturbance)
      .def(
          "velocity",
          [](const Unicycled& u, const Posed& s, double v, double t) { return toArray(u.velocity(s, v, t)); },
          py::arg("pose"), py::arg("speed"), py::arg("time") = 0.0)
      .def("rk4_step", &Unicycled::rk4Step, py::arg("pose"), py::arg("speed"), py::arg("yaw_rate"), py::arg("h"),
           py::arg("time") = 0.0)
      .def("exact_step", &Unicycled::exactStep, py::arg("pose"), py::arg("speed"), py::arg("yaw_rate"), py::arg("h"),
           py::arg("time") = 0.0)
      .def("__repr__", [](const Unicycled&) { return std::string("Unicycle()"); })
      .def(py::pickle([](const Unicycled& u) { return py::make_tuple(u.disturbance()); },
                      [](const py::tuple& t) { return Unicycled(t[0].cast<Disturbanced>()); }));
}

}  // namespace unicycle_py
