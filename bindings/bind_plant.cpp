// unicycle._core: The plant and its disturbances (plant.hpp).
#include "bindings.hpp"

namespace unicycle_py {

namespace {

std::string kindText(const Disturbanced& d) {
  switch (d.kind) {
    case DisturbanceKind::kConstant:
      return "Disturbance.constant(" + fmt(d.parameters) + ")";
    case DisturbanceKind::kSpeedProportionalSlip:
      return "Disturbance.speed_proportional_slip(" + fmt(d.parameters.x()) + ", " + fmt(d.parameters.y()) + ")";
    case DisturbanceKind::kRotatingDrift:
      return "Disturbance.rotating_drift(" + fmt(d.parameters) + ", " + fmt(d.rate) + ")";
    case DisturbanceKind::kBodySlip:
      return "Disturbance.body_slip(" + fmt(d.parameters) + ")";
    default:
      return "Disturbance.none()";
  }
}

}  // namespace

void bindPlant(py::module_& m) {
  py::class_<ActuatorErrorsd>(m, "ActuatorErrors",
                              "The drive's errors the controller does not know: wheel radii and track against the "
                              "nominal, a first-order wheel-speed lag, a yaw-rate bias.")
      .def(py::init([](double track_width, double left_radius_scale, double right_radius_scale, double track_scale,
                       double wheel_lag, double yaw_bias) {
             ActuatorErrorsd a;
             a.track_width = track_width;
             a.left_radius_scale = left_radius_scale;
             a.right_radius_scale = right_radius_scale;
             a.track_scale = track_scale;
             a.wheel_lag = wheel_lag;
             a.yaw_bias = yaw_bias;
             detail::require(a.validate());
             return a;
           }),
           py::arg("track_width") = 0.3, py::arg("left_radius_scale") = 1.0, py::arg("right_radius_scale") = 1.0,
           py::arg("track_scale") = 1.0, py::arg("wheel_lag") = 0.0, py::arg("yaw_bias") = 0.0)
      .def_property("track_width", fieldGetter(&ActuatorErrorsd::track_width),
                    validatedSetter(&ActuatorErrorsd::track_width))
      .def_property("left_radius_scale", fieldGetter(&ActuatorErrorsd::left_radius_scale),
                    validatedSetter(&ActuatorErrorsd::left_radius_scale))
      .def_property("right_radius_scale", fieldGetter(&ActuatorErrorsd::right_radius_scale),
                    validatedSetter(&ActuatorErrorsd::right_radius_scale))
      .def_property("track_scale", fieldGetter(&ActuatorErrorsd::track_scale),
                    validatedSetter(&ActuatorErrorsd::track_scale))
      .def_property("wheel_lag", fieldGetter(&ActuatorErrorsd::wheel_lag), validatedSetter(&ActuatorErrorsd::wheel_lag))
      .def_property("yaw_bias", fieldGetter(&ActuatorErrorsd::yaw_bias), validatedSetter(&ActuatorErrorsd::yaw_bias))
      .def_property_readonly("nominal", &ActuatorErrorsd::nominal)
      .def(
          "wheel_command", [](const ActuatorErrorsd& a, double v, double r) { return toArray(a.wheelCommand(v, r)); },
          py::arg("speed"), py::arg("yaw_rate"), "Wheel surface speeds (left, right) the nominal model commands.")
      .def(
          "body_rates",
          [](const ActuatorErrorsd& a, const py::handle& w) { return toArray(a.bodyRates(vec2(w, "wheels"))); },
          py::arg("wheels"), "(v, r) that wheel surface speeds (left, right) give on the true drive.")
      .def(
          "delivered", [](const ActuatorErrorsd& a, double v, double r) { return toArray(a.delivered(v, r)); },
          py::arg("speed"), py::arg("yaw_rate"), "(v, r) delivered for a command held until the lag settles.")
      .def("__repr__",
           [](const ActuatorErrorsd& a) {
             return "ActuatorErrors(track_width=" + fmt(a.track_width) +
                    ", left_radius_scale=" + fmt(a.left_radius_scale) +
                    ", right_radius_scale=" + fmt(a.right_radius_scale) + ", track_scale=" + fmt(a.track_scale) +
                    ", wheel_lag=" + fmt(a.wheel_lag) + ", yaw_bias=" + fmt(a.yaw_bias) + ")";
           })
      .def(fieldPickle(&ActuatorErrorsd::track_width, &ActuatorErrorsd::left_radius_scale,
                       &ActuatorErrorsd::right_radius_scale, &ActuatorErrorsd::track_scale, &ActuatorErrorsd::wheel_lag,
                       &ActuatorErrorsd::yaw_bias));

  py::enum_<DisturbanceKind>(m, "DisturbanceKind")
      .value("NONE", DisturbanceKind::kNone)
      .value("CONSTANT", DisturbanceKind::kConstant)
      .value("SPEED_PROPORTIONAL_SLIP", DisturbanceKind::kSpeedProportionalSlip)
      .value("ROTATING_DRIFT", DisturbanceKind::kRotatingDrift)
      .value("BODY_SLIP", DisturbanceKind::kBodySlip);
  py::class_<Disturbanced>(
      m, "Disturbance",
      "Translational disturbance models (none, constant, speed-proportional slip, rotating drift, body "
      "slip), with the drive's errors.")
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
      .def_static(
          "body_slip", [](const py::handle& c) { return Disturbanced::bodySlip(vec2(c, "c")); }, py::arg("c"),
          "δ = ‖v‖ R c: a slip constant in the body frame, scaling with speed.")
      .def_static("actuators_only", &Disturbanced::actuatorsOnly, py::arg("errors"),
                  "No translational disturbance, the drive's errors alone.")
      .def("with_actuators", &Disturbanced::withActuators, py::arg("errors"),
           "This disturbance with the drive's errors.")
      .def_property_readonly("actuators", [](const Disturbanced& d) { return d.actuators; })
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
             const std::string drive =
                 d.actuators.nominal() ? std::string()
                                       : ".with_actuators(" + py::repr(py::cast(d.actuators)).cast<std::string>() + ")";
             return kindText(d) + drive;
           })
      .def(py::pickle([](const Disturbanced& d) { return py::make_tuple(d.kind, d.parameters, d.rate, d.actuators); },
                      [](const py::tuple& state) {
                        const PickledState t(state, "Disturbance", {3, 4});
                        Disturbanced d =
                            Disturbanced::make(t[0].cast<DisturbanceKind>(), t[1].cast<Vec2>(), t[2].cast<double>());
                        if (t.has(4)) d.actuators = t[3].cast<ActuatorErrorsd>();
                        detail::require(d.validate());
                        return d;
                      }));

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
      .def("exact_step",
           py::overload_cast<const Posed&, double, double, double, Time>(&Unicycled::exactStep, py::const_),
           py::arg("pose"), py::arg("speed"), py::arg("yaw_rate"), py::arg("h"), py::arg("time") = 0.0,
           "The exact step of a held (v, r), the wheels starting at the command's speeds.")
      .def(
          "exact_step_with_wheels",
          [](const Unicycled& u, const Posed& pose, const py::handle& w, double v, double r, double h, double t) {
            Vec2 wheels = vec2(w, "wheels");
            const Posed next = u.exactStep(pose, wheels, v, r, h, t);
            return py::make_tuple(next, toArray(wheels));
          },
          py::arg("pose"), py::arg("wheels"), py::arg("speed"), py::arg("yaw_rate"), py::arg("h"),
          py::arg("time") = 0.0,
          "The exact step from the wheels' surface speeds (left, right): (pose, wheels) at its end.")
      .def(
          "delivered",
          [](const Unicycled& u, const py::handle& w, double v, double r) {
            return toArray(u.delivered(vec2(w, "wheels"), v, r));
          },
          py::arg("wheels"), py::arg("speed"), py::arg("yaw_rate"), "(v, r) the drive delivers now.")
      .def("__repr__", [](const Unicycled&) { return std::string("Unicycle()"); })
      .def(py::pickle([](const Unicycled& u) { return py::make_tuple(u.disturbance()); },
                      [](const py::tuple& state) {
                        const PickledState t(state, "Unicycle", {1});
                        return Unicycled(t[0].cast<Disturbanced>());
                      }));

  py::class_<DifferentialDrived>(
      m, "DifferentialDrive", "The drive's kinematics: body rates (v, r) to wheel angular speeds, back, and odometry.")
      .def(py::init([](double track_width, double wheel_radius, const py::handle& right_radius) {
             return DifferentialDrived(track_width, wheel_radius,
                                       right_radius.is_none() ? wheel_radius : right_radius.cast<double>());
           }),
           py::arg("track_width"), py::arg("wheel_radius"), py::arg("right_radius") = py::none(),
           "wheel_radius is the left wheel's too unless right_radius is given.")
      .def_property_readonly("track_width", &DifferentialDrived::trackWidth)
      .def_property_readonly("left_radius", &DifferentialDrived::leftRadius)
      .def_property_readonly("right_radius", &DifferentialDrived::rightRadius)
      .def(
          "wheel_speeds", [](const DifferentialDrived& d, double v, double r) { return toArray(d.wheelSpeeds(v, r)); },
          py::arg("speed"), py::arg("yaw_rate"), "(ω_left, ω_right) [rad/s] for (v, r).")
      .def(
          "body_rates",
          [](const DifferentialDrived& d, double left, double right) {
            const Command<double> c = d.bodyRates(Vec2(left, right));
            return py::make_tuple(c.speed, c.yaw_rate);
          },
          py::arg("left"), py::arg("right"), "(v, r) for the wheel angular speeds: the inverse of wheel_speeds.")
      .def(
          "odometry",
          [](const DifferentialDrived& d, const Pose<double>& pose, double left, double right) {
            return d.odometry(pose, Vec2(left, right));
          },
          py::arg("pose"), py::arg("left_angle"), py::arg("right_angle"),
          "The pose after the wheels turned by these angles [rad] at constant speeds (the exact arc).")
      .def("__repr__",
           [](const DifferentialDrived& d) {
             return "DifferentialDrive(track_width=" + fmt(d.trackWidth()) + ", left_radius=" + fmt(d.leftRadius()) +
                    ", right_radius=" + fmt(d.rightRadius()) + ")";
           })
      .def(py::pickle(
          [](const DifferentialDrived& d) { return py::make_tuple(d.trackWidth(), d.leftRadius(), d.rightRadius()); },
          [](const py::tuple& state) {
            const PickledState t(state, "DifferentialDrive", {3});
            return DifferentialDrived(t[0].cast<double>(), t[1].cast<double>(), t[2].cast<double>());
          }));
}

}  // namespace unicycle_py
