// unicycle._core: Actuator limits (limits.hpp).
#include "bindings.hpp"

namespace unicycle_py {

void bindLimits(py::module_& m) {
  py::class_<Commandd>(m, "Command", "A command (v, r) to the drive.")
      .def(py::init([](double v, double r) {
             return Commandd{v, r};
           }),
           py::arg("speed") = 0.0, py::arg("yaw_rate") = 0.0)
      .def_readwrite("speed", &Commandd::speed)
      .def_readwrite("yaw_rate", &Commandd::yaw_rate)
      .def("__repr__",
           [](const Commandd& c) { return "Command(speed=" + fmt(c.speed) + ", yaw_rate=" + fmt(c.yaw_rate) + ")"; })
      .def(fieldPickle(&Commandd::speed, &Commandd::yaw_rate));

  py::class_<CommandLimitsd>(m, "CommandLimits",
                             "Actuator limits; None means no limit. Wheel limits need track_width and wheel_radius.")
      .def(py::init(&makeLimits), py::arg("max_speed") = py::none(), py::arg("max_yaw_rate") = py::none(),
           py::arg("max_wheel_speed") = py::none(), py::arg("track_width") = 0.0, py::arg("wheel_radius") = 0.0,
           py::arg("max_acceleration") = py::none(), py::arg("max_yaw_acceleration") = py::none())
      .def_property(
          "max_speed", [](const CommandLimitsd& l) { return optionalLimit(l.max_speed); },
          validatedSetterWith<CommandLimitsd>(
              [](CommandLimitsd& l, const py::handle& v) { l.max_speed = limitArg(v, "max_speed"); }))
      .def_property(
          "max_yaw_rate", [](const CommandLimitsd& l) { return optionalLimit(l.max_yaw_rate); },
          validatedSetterWith<CommandLimitsd>(
              [](CommandLimitsd& l, const py::handle& v) { l.max_yaw_rate = limitArg(v, "max_yaw_rate"); }))
      .def_property(
          "max_wheel_speed", [](const CommandLimitsd& l) { return optionalLimit(l.max_wheel_speed); },
          validatedSetterWith<CommandLimitsd>(
              [](CommandLimitsd& l, const py::handle& v) { l.max_wheel_speed = limitArg(v, "max_wheel_speed"); }))
      .def_property("track_width", fieldGetter(&CommandLimitsd::track_width),
                    validatedSetter(&CommandLimitsd::track_width))
      .def_property("wheel_radius", fieldGetter(&CommandLimitsd::wheel_radius),
                    validatedSetter(&CommandLimitsd::wheel_radius))
      .def_property(
          "max_acceleration", [](const CommandLimitsd& l) { return optionalLimit(l.max_acceleration); },
          validatedSetterWith<CommandLimitsd>(
              [](CommandLimitsd& l, const py::handle& v) { l.max_acceleration = limitArg(v, "max_acceleration"); }))
      .def_property(
          "max_yaw_acceleration", [](const CommandLimitsd& l) { return optionalLimit(l.max_yaw_acceleration); },
          validatedSetterWith<CommandLimitsd>([](CommandLimitsd& l, const py::handle& v) {
            l.max_yaw_acceleration = limitArg(v, "max_yaw_acceleration");
          }))
      .def("__repr__",
           [](const CommandLimitsd& l) {
             return "CommandLimits(max_speed=" + fmt(l.max_speed) + ", max_yaw_rate=" + fmt(l.max_yaw_rate) +
                    ", max_wheel_speed=" + fmt(l.max_wheel_speed) + ", track_width=" + fmt(l.track_width) +
                    ", wheel_radius=" + fmt(l.wheel_radius) + ", max_acceleration=" + fmt(l.max_acceleration) +
                    ", max_yaw_acceleration=" + fmt(l.max_yaw_acceleration) + ")";
           })
      .def(fieldPickle(&CommandLimitsd::max_speed, &CommandLimitsd::max_yaw_rate, &CommandLimitsd::max_wheel_speed,
                       &CommandLimitsd::track_width, &CommandLimitsd::wheel_radius, &CommandLimitsd::max_acceleration,
                       &CommandLimitsd::max_yaw_acceleration));

  py::class_<LimitedCommand<double>>(m, "LimitedCommand", "A limited command and how it was limited.")
      .def_readonly("command", &LimitedCommand<double>::command)
      .def_readonly("scale", &LimitedCommand<double>::scale)
      .def_readonly("saturated", &LimitedCommand<double>::saturated)
      .def_readonly("curvature_preserved", &LimitedCommand<double>::curvature_preserved)
      .def_readonly("status", &LimitedCommand<double>::status)
      .def("__repr__",
           [](const LimitedCommand<double>& l) {
             return "LimitedCommand(speed=" + fmt(l.command.speed) + ", yaw_rate=" + fmt(l.command.yaw_rate) +
                    ", saturated=" + (l.saturated ? "True" : "False") + ")";
           })
      .def(fieldPickle(&LimitedCommand<double>::command, &LimitedCommand<double>::scale,
                       &LimitedCommand<double>::saturated, &LimitedCommand<double>::curvature_preserved,
                       &LimitedCommand<double>::status));

  py::class_<CommandLimiterd>(m, "CommandLimiter", "Applies CommandLimits, keeping the curvature r/v.")
      .def(py::init<const CommandLimitsd&>(), py::arg("limits"))
      .def_property_readonly("limits", &CommandLimiterd::limits)
      .def(
          "apply",
          [](const CommandLimiterd& l, const Commandd& requested, const std::optional<Commandd>& previous,
             const py::handle& period) {
            if (!previous) return l.apply(requested);
            const double h = limitArg(period, "period");
            detail::requirePositive("period", h);
            return l.apply(requested, *previous, h);
          },
          py::arg("requested"), py::arg("previous") = py::none(), py::arg("period") = py::none(),
          "Magnitude limits; with previous and period, the rate limits too.")
      .def(
          "wheel_speeds", [](const CommandLimiterd& l, const Commandd& c) { return toArray(l.wheelSpeeds(c)); },
          py::arg("command"))
      .def("within_limits", &CommandLimiterd::withinMagnitudeLimits, py::arg("command"))
      .def("__repr__",
           [](const CommandLimiterd& l) { return "CommandLimiter(max_speed=" + fmt(l.limits().max_speed) + ")"; })
      .def(py::pickle([](const CommandLimiterd& l) { return py::make_tuple(l.limits()); },
                      [](const py::tuple& state) {
                        const PickledState t(state, "CommandLimiter", {1});
                        return CommandLimiterd(t[0].cast<CommandLimitsd>());
                      }));
}

}  // namespace unicycle_py
