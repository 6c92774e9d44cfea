// Binding of what a real robot needs: limits, the sampled-data controller, its simulation and
// rest-to-rest references.
#include "convert.hpp"

#include <optional>

using namespace unicycle_py;

namespace {

double limitArg(const py::handle& value, const char* name) {
  if (value.is_none()) return std::numeric_limits<double>::infinity();
  const auto a = realArray(value, name);
  if (a.ndim() != 0 && a.size() != 1) throw py::value_error(std::string(name) + " must be a scalar");
  return a.size() == 1 ? *a.data() : a.at();
}

/// The controller as Python sees it: the C++ Controller, optionally with a reference it holds.
struct PyController {
  Controllerd controller;
  std::optional<Referenced> reference;
};

CommandLimitsd makeLimits(const py::handle& v, const py::handle& r, const py::handle& w, double b, double rho,
                          const py::handle& a, const py::handle& alpha) {
  CommandLimitsd l;
  l.max_speed = limitArg(v, "max_speed");
  l.max_yaw_rate = limitArg(r, "max_yaw_rate");
  l.max_wheel_speed = limitArg(w, "max_wheel_speed");
  l.track_width = b;
  l.wheel_radius = rho;
  l.max_acceleration = limitArg(a, "max_acceleration");
  l.max_yaw_acceleration = limitArg(alpha, "max_yaw_acceleration");
  l.validate();
  return l;
}

py::object optionalLimit(double x) { return std::isfinite(x) ? py::object(py::float_(x)) : py::object(py::none()); }

std::optional<Referenced> toReference(const py::handle& obj) {
  if (obj.is_none()) return std::nullopt;
  if (py::isinstance<PiecewisePolynomiald>(obj)) return Referenced(obj.cast<PiecewisePolynomiald>());
  if (py::isinstance<Circled>(obj)) return Referenced(obj.cast<Circled>());
  throw py::type_error("reference must be a PiecewisePolynomial or a Circle, got " +
                       std::string(py::str(py::type::of(obj).attr("__name__"))));
}

/// A reference that must be given: TypeError naming the argument for None or another type.
Referenced requireReference(const py::handle& obj) {
  if (obj.is_none()) throw py::type_error("reference must be a PiecewisePolynomial or a Circle, got None");
  return *toReference(obj);
}

/// A seed for the noise: a whole number in [0, 2^53] (every such number is exact in a double).
unsigned long long seedValue(double x, const char* name) {
  if (!(x >= 0 && x <= 9007199254740992.0) || std::floor(x) != x)
    throw py::value_error(std::string(name) + " must be whole numbers in [0, 2^53], got " + fmt(x));
  return static_cast<unsigned long long>(x);
}

/// A measured heading for a per-step call: an SO2, an angle, or a 2x2 matrix. Values that are
/// not a rotation are passed on so that the controller reports a fault status (never throws).
/// A matrix must have a rotation's form [[c, −s], [s, c]] to within `tolerance` (the
/// controller's heading_tolerance); its norm ‖(c, s)‖ is then the controller's to check, with
/// the same tolerance as for any other heading.
SO2d measuredHeading(const py::handle& h, double tolerance) {
  if (py::isinstance<SO2d>(h)) return h.cast<SO2d>();
  const auto a = realArray(h, "heading");
  if (a.ndim() == 0 || a.size() == 1) return SO2d(a.ndim() == 0 ? a.at() : *a.data());
  const Mat2 m = mat2(h, "heading");
  if (!detail::allFinite(m)) return SO2d::fromCosSinUnchecked(std::numeric_limits<double>::quiet_NaN(), 0.0);
  if (!(std::abs(m(0, 0) - m(1, 1)) <= tolerance && std::abs(m(0, 1) + m(1, 0)) <= tolerance))
    return SO2d::fromCosSinUnchecked(2.0, 0.0);  // not a rotation: INVALID_HEADING
  return SO2d::fromCosSinUnchecked((m(0, 0) + m(1, 1)) / 2, (m(1, 0) - m(0, 1)) / 2);
}

/// compute() of a stateless baseline: (v, r, status) at one instant.
template <class Law>
py::tuple baselineCompute(const Law& law, const py::handle& x, const py::handle& h, const py::handle& rp,
                          const py::handle& rv, const py::handle& ra) {
  const auto o = law.compute(vec2(x, "position"), heading(h, "heading"), referenceState(rp, rv, ra));
  return py::make_tuple(o.speed, o.yaw_rate, o.status);
}

}  // namespace

void bindRealRobot(py::module_& m) {
  py::class_<Commandd>(m, "Command", "A command (v, r) to the drive.")
      .def(py::init([](double v, double r) { return Commandd{v, r}; }), py::arg("speed") = 0.0, py::arg("yaw_rate") = 0.0)
      .def_readwrite("speed", &Commandd::speed)
      .def_readwrite("yaw_rate", &Commandd::yaw_rate)
      .def("__repr__", [](const Commandd& c) { return "Command(speed=" + fmt(c.speed) + ", yaw_rate=" + fmt(c.yaw_rate) + ")"; })
      .def(py::pickle([](const Commandd& c) { return py::make_tuple(c.speed, c.yaw_rate); },
                      [](const py::tuple& t) { return Commandd{t[0].cast<double>(), t[1].cast<double>()}; }));

  py::class_<CommandLimitsd>(m, "CommandLimits",
                             "Actuator limits; None means no limit. Wheel limits need track_width and wheel_radius.")
      .def(py::init(&makeLimits), py::arg("max_speed") = py::none(), py::arg("max_yaw_rate") = py::none(),
           py::arg("max_wheel_speed") = py::none(), py::arg("track_width") = 0.0, py::arg("wheel_radius") = 0.0,
           py::arg("max_acceleration") = py::none(), py::arg("max_yaw_acceleration") = py::none())
      .def_property_readonly("max_speed", [](const CommandLimitsd& l) { return optionalLimit(l.max_speed); })
      .def_property_readonly("max_yaw_rate", [](const CommandLimitsd& l) { return optionalLimit(l.max_yaw_rate); })
      .def_property_readonly("max_wheel_speed", [](const CommandLimitsd& l) { return optionalLimit(l.max_wheel_speed); })
      .def_readonly("track_width", &CommandLimitsd::track_width)
      .def_readonly("wheel_radius", &CommandLimitsd::wheel_radius)
      .def_property_readonly("max_acceleration", [](const CommandLimitsd& l) { return optionalLimit(l.max_acceleration); })
      .def_property_readonly("max_yaw_acceleration", [](const CommandLimitsd& l) { return optionalLimit(l.max_yaw_acceleration); })
      .def("__repr__", [](const CommandLimitsd& l) {
        return "CommandLimits(max_speed=" + fmt(l.max_speed) + ", max_yaw_rate=" + fmt(l.max_yaw_rate) +
               ", max_wheel_speed=" + fmt(l.max_wheel_speed) + ", track_width=" + fmt(l.track_width) +
               ", wheel_radius=" + fmt(l.wheel_radius) + ", max_acceleration=" + fmt(l.max_acceleration) +
               ", max_yaw_acceleration=" + fmt(l.max_yaw_acceleration) + ")";
      })
      .def(py::pickle([](const CommandLimitsd& l) {
                        return py::make_tuple(l.max_speed, l.max_yaw_rate, l.max_wheel_speed, l.track_width, l.wheel_radius,
                                              l.max_acceleration, l.max_yaw_acceleration);
                      },
                      [](const py::tuple& t) {
                        CommandLimitsd l;
                        l.max_speed = t[0].cast<double>();
                        l.max_yaw_rate = t[1].cast<double>();
                        l.max_wheel_speed = t[2].cast<double>();
                        l.track_width = t[3].cast<double>();
                        l.wheel_radius = t[4].cast<double>();
                        l.max_acceleration = t[5].cast<double>();
                        l.max_yaw_acceleration = t[6].cast<double>();
                        l.validate();
                        return l;
                      }));

  py::class_<LimitedCommand<double>>(m, "LimitedCommand", "A limited command and how it was limited.")
      .def_readonly("command", &LimitedCommand<double>::command)
      .def_readonly("scale", &LimitedCommand<double>::scale)
      .def_readonly("saturated", &LimitedCommand<double>::saturated)
      .def_readonly("curvature_preserved", &LimitedCommand<double>::curvature_preserved)
      .def_readonly("status", &LimitedCommand<double>::status)
      .def("__repr__", [](const LimitedCommand<double>& l) {
        return "LimitedCommand(speed=" + fmt(l.command.speed) + ", yaw_rate=" + fmt(l.command.yaw_rate) +
               ", saturated=" + (l.saturated ? "True" : "False") + ")";
      })
      .def(py::pickle([](const LimitedCommand<double>& l) {
                        return py::make_tuple(l.command, l.scale, l.saturated, l.curvature_preserved, l.status);
                      },
                      [](const py::tuple& t) {
                        LimitedCommand<double> l;
                        l.command = t[0].cast<Commandd>();
                        l.scale = t[1].cast<double>();
                        l.saturated = t[2].cast<bool>();
                        l.curvature_preserved = t[3].cast<bool>();
                        if (t.size() > 4) l.status = t[4].cast<Status>();
                        return l;
                      }));

  py::class_<CommandLimiterd>(m, "CommandLimiter", "Applies CommandLimits, keeping the curvature r/v.")
      .def(py::init<const CommandLimitsd&>(), py::arg("limits"))
      .def_property_readonly("limits", &CommandLimiterd::limits)
      .def("apply", [](const CommandLimiterd& l, const Commandd& requested, const std::optional<Commandd>& previous,
                       const py::handle& period) {
             if (!previous) return l.apply(requested);
             const double h = limitArg(period, "period");
             detail::requirePositive("period", h);
             return l.apply(requested, *previous, h);
           }, py::arg("requested"), py::arg("previous") = py::none(), py::arg("period") = py::none(),
           "Magnitude limits; with previous and period, the rate limits too.")
      .def("wheel_speeds", [](const CommandLimiterd& l, const Commandd& c) { return toArray(l.wheelSpeeds(c)); }, py::arg("command"))
      .def("within_limits", &CommandLimiterd::withinMagnitudeLimits, py::arg("command"))
      .def("__repr__", [](const CommandLimiterd& l) { return "CommandLimiter(max_speed=" + fmt(l.limits().max_speed) + ")"; })
      .def(py::pickle([](const CommandLimiterd& l) { return py::make_tuple(l.limits()); },
                      [](const py::tuple& t) { return CommandLimiterd(t[0].cast<CommandLimitsd>()); }));

  py::enum_<Law>(m, "Law", "The tracking law a Controller runs: the paper's (GEOMETRIC) or a classic baseline.")
      .value("GEOMETRIC", Law::kGeometric)
      .value("KANAYAMA", Law::kKanayama)
      .value("SAMSON", Law::kSamson)
      .value("OFFSET_POINT", Law::kOffsetPoint)
      .value("DYNAMIC_FEEDBACK_LINEARIZATION", Law::kDynamicFeedbackLinearization);

  py::class_<KanayamaTrackerd>(m, "KanayamaTracker", "Kanayama et al. 1990: v = v_r cos e_θ + K_x e_x, r = ω_r + v_r (K_y e_y + K_θ sin e_θ).")
      .def(py::init([](double kx, double ky, double kt) { return KanayamaTrackerd({kx, ky, kt}); }),
           py::arg("kx") = 1.0, py::arg("ky") = 4.0, py::arg("ktheta") = 2.0)
      .def("compute", &baselineCompute<KanayamaTrackerd>, py::arg("position"), py::arg("heading"), py::arg("reference_position"),
           py::arg("reference_velocity"), py::arg("reference_acceleration") = py::none(), "(v, r, status) at one instant.")
      .def("__repr__", [](const KanayamaTrackerd& t) {
        return "KanayamaTracker(kx=" + fmt(t.gains().kx) + ", ky=" + fmt(t.gains().ky) + ", ktheta=" + fmt(t.gains().ktheta) + ")";
      })
      .def(py::pickle([](const KanayamaTrackerd& t) { return py::make_tuple(t.gains().kx, t.gains().ky, t.gains().ktheta); },
                      [](const py::tuple& t) { return KanayamaTrackerd({t[0].cast<double>(), t[1].cast<double>(), t[2].cast<double>()}); }));

  py::class_<SamsonTrackerd>(m, "SamsonTracker", "Samson-type law (Ramsete): v = v_r cos e_θ + k e_x, r = ω_r + k e_θ + b v_r sinc(e_θ) e_y.")
      .def(py::init([](double b, double zeta) { return SamsonTrackerd({b, zeta}); }), py::arg("b") = 2.0, py::arg("zeta") = 0.7)
      .def("compute", &baselineCompute<SamsonTrackerd>, py::arg("position"), py::arg("heading"), py::arg("reference_position"),
           py::arg("reference_velocity"), py::arg("reference_acceleration") = py::none(), "(v, r, status) at one instant.")
      .def("__repr__", [](const SamsonTrackerd& t) { return "SamsonTracker(b=" + fmt(t.gains().b) + ", zeta=" + fmt(t.gains().zeta) + ")"; })
      .def(py::pickle([](const SamsonTrackerd& t) { return py::make_tuple(t.gains().b, t.gains().zeta); },
                      [](const py::tuple& t) { return SamsonTrackerd({t[0].cast<double>(), t[1].cast<double>()}); }));

  py::class_<OffsetPointTrackerd>(m, "OffsetPointTracker", "Input-output linearisation of the point X + b R e1.")
      .def(py::init([](double b, double k) { return OffsetPointTrackerd({b, k}); }), py::arg("offset") = 0.2, py::arg("k") = 1.0)
      .def("compute", &baselineCompute<OffsetPointTrackerd>, py::arg("position"), py::arg("heading"), py::arg("reference_position"),
           py::arg("reference_velocity"), py::arg("reference_acceleration") = py::none(), "(v, r, status) at one instant.")
      .def("__repr__", [](const OffsetPointTrackerd& t) { return "OffsetPointTracker(offset=" + fmt(t.gains().offset) + ", k=" + fmt(t.gains().k) + ")"; })
      .def(py::pickle([](const OffsetPointTrackerd& t) { return py::make_tuple(t.gains().offset, t.gains().k); },
                      [](const py::tuple& t) { return OffsetPointTrackerd({t[0].cast<double>(), t[1].cast<double>()}); }));

  py::class_<DynamicFeedbackLinearizationd>(m, "DynamicFeedbackLinearization",
                                            "Oriolo, De Luca, Vendittelli 2002: a compensator ξ = v makes ë + K_d ė + K_p e = 0.")
      .def(py::init([](double kp, double kd) { return DynamicFeedbackLinearizationd({kp, kd}); }), py::arg("kp") = 1.0, py::arg("kd") = 2.0)
      .def("compute", [](const DynamicFeedbackLinearizationd& t, const py::handle& x, const py::handle& h, const py::handle& rp,
                         const py::handle& rv, const py::handle& ra, double xi) {
             const auto o = t.compute(vec2(x, "position"), heading(h, "heading"), referenceState(rp, rv, ra), xi);
             return py::make_tuple(o.speed, o.yaw_rate, o.xi_rate, o.status);
           }, py::arg("position"), py::arg("heading"), py::arg("reference_position"), py::arg("reference_velocity"),
           py::arg("reference_acceleration"), py::arg("xi"), "(v, r, ξ̇, status) for compensator state ξ.")
      .def("__repr__", [](const DynamicFeedbackLinearizationd& t) {
        return "DynamicFeedbackLinearization(kp=" + fmt(t.gains().kp) + ", kd=" + fmt(t.gains().kd) + ")";
      })
      .def(py::pickle([](const DynamicFeedbackLinearizationd& t) { return py::make_tuple(t.gains().kp, t.gains().kd); },
                      [](const py::tuple& t) { return DynamicFeedbackLinearizationd({t[0].cast<double>(), t[1].cast<double>()}); }));

  py::class_<ControllerConfigd>(m, "ControllerConfig", "Gains, limits and period of the sampled-data Controller.")
      .def(py::init([](const TrackerGainsd& tg, const EstimatorGainsd& eg, const CommandLimitsd& limits, double period,
                       double stop_speed, double stop_tolerance, HeadingMode mode, int input_delay, double heading_tolerance,
                       Law law, const KanayamaTrackerd& kanayama, const SamsonTrackerd& samson,
                       const OffsetPointTrackerd& offset_point, const DynamicFeedbackLinearizationd& dfl) {
             ControllerConfigd c;
             c.law = law;
             c.kanayama = kanayama.gains();
             c.samson = samson.gains();
             c.offset_point = offset_point.gains();
             c.dynamic_linearization = dfl.gains();
             c.tracker = tg;
             c.estimator = eg;
             c.limits = limits;
             c.period = period;
             c.stop_speed = stop_speed;
             c.stop_tolerance = stop_tolerance;
             c.mode = mode;
             c.input_delay = input_delay;
             c.heading_tolerance = heading_tolerance;
             c.validate();
             return c;
           }),
           py::arg_v("tracker", TrackerGainsd::paper(), "TrackerGains.paper()"),
           py::arg_v("estimator", EstimatorGainsd::paper(), "EstimatorGains.paper()"),
           py::arg_v("limits", CommandLimitsd(), "CommandLimits()"), py::arg("period") = 0.01,
           py::arg("stop_speed") = 0.01, py::arg("stop_tolerance") = 0.05,
           py::arg_v("mode", HeadingMode::kBidirectional, "HeadingMode.BIDIRECTIONAL"), py::arg("input_delay") = 0,
           py::arg("heading_tolerance") = 1e-3, py::arg_v("law", Law::kGeometric, "Law.GEOMETRIC"),
           py::arg_v("kanayama", KanayamaTrackerd(), "KanayamaTracker()"), py::arg_v("samson", SamsonTrackerd(), "SamsonTracker()"),
           py::arg_v("offset_point", OffsetPointTrackerd(), "OffsetPointTracker()"),
           py::arg_v("dynamic_linearization", DynamicFeedbackLinearizationd(), "DynamicFeedbackLinearization()"))
      .def_readonly("law", &ControllerConfigd::law)
      .def_readonly("tracker", &ControllerConfigd::tracker)
      .def_readonly("estimator", &ControllerConfigd::estimator)
      .def_readonly("limits", &ControllerConfigd::limits)
      .def_readonly("period", &ControllerConfigd::period)
      .def_readonly("stop_speed", &ControllerConfigd::stop_speed)
      .def_readonly("stop_tolerance", &ControllerConfigd::stop_tolerance)
      .def_readonly("mode", &ControllerConfigd::mode)
      .def_readonly("input_delay", &ControllerConfigd::input_delay)
      .def_readonly("heading_tolerance", &ControllerConfigd::heading_tolerance)
      .def("__repr__", [](const ControllerConfigd& c) {
        static const char* laws[] = {"GEOMETRIC", "KANAYAMA", "SAMSON", "OFFSET_POINT", "DYNAMIC_FEEDBACK_LINEARIZATION"};
        return "ControllerConfig(law=" + std::string(laws[static_cast<int>(c.law)]) + ", period=" + fmt(c.period) + ", mode=" +
               (c.mode == HeadingMode::kForwardOnly ? "FORWARD_ONLY" : "BIDIRECTIONAL") +
               ", input_delay=" + std::to_string(c.input_delay) + ")";
      })
      .def(py::pickle([](const ControllerConfigd& c) {
                        return py::make_tuple(c.tracker, c.estimator, c.limits, c.period, c.stop_speed, c.stop_tolerance,
                                              c.mode, c.input_delay, c.heading_tolerance, c.law,
                                              KanayamaTrackerd(c.kanayama), SamsonTrackerd(c.samson),
                                              OffsetPointTrackerd(c.offset_point), DynamicFeedbackLinearizationd(c.dynamic_linearization));
                      },
                      [](const py::tuple& t) {
                        ControllerConfigd c;
                        c.tracker = t[0].cast<TrackerGainsd>();
                        c.estimator = t[1].cast<EstimatorGainsd>();
                        c.limits = t[2].cast<CommandLimitsd>();
                        c.period = t[3].cast<double>();
                        c.stop_speed = t[4].cast<double>();
                        c.stop_tolerance = t[5].cast<double>();
                        c.mode = t[6].cast<HeadingMode>();
                        c.input_delay = t[7].cast<int>();
                        c.heading_tolerance = t[8].cast<double>();
                        c.law = t[9].cast<Law>();
                        c.kanayama = t[10].cast<KanayamaTrackerd>().gains();
                        c.samson = t[11].cast<SamsonTrackerd>().gains();
                        c.offset_point = t[12].cast<OffsetPointTrackerd>().gains();
                        c.dynamic_linearization = t[13].cast<DynamicFeedbackLinearizationd>().gains();
                        c.validate();
                        return c;
                      }));

  py::class_<ControlOutputd>(m, "ControlOutput", "One period of the Controller: the command and how it came about.")
      .def_readonly("command", &ControlOutputd::command, "to the actuators: limited, zero on a fault")
      .def_readonly("requested", &ControlOutputd::requested, "the tracker's (v, r) before the limits")
      .def_readonly("saturated", &ControlOutputd::saturated)
      .def_readonly("tracker", &ControlOutputd::tracker)
      .def_property_readonly("disturbance_estimate", [](const ControlOutputd& o) { return toArray(o.disturbance_estimate); })
      .def_property_readonly("disturbance_rate_estimate", [](const ControlOutputd& o) { return toArray(o.disturbance_rate_estimate); })
      .def_readonly("status", &ControlOutputd::status)
      .def_property_readonly("speed", [](const ControlOutputd& o) { return o.command.speed; })
      .def_property_readonly("yaw_rate", [](const ControlOutputd& o) { return o.command.yaw_rate; })
      .def("__repr__", [](const ControlOutputd& o) {
        return "ControlOutput(speed=" + fmt(o.command.speed) + ", yaw_rate=" + fmt(o.command.yaw_rate) +
               ", status=" + toString(o.status) + ", saturated=" + (o.saturated ? "True" : "False") + ")";
      })
      .def(py::pickle([](const ControlOutputd& o) {
                        return py::make_tuple(o.command, o.requested, o.saturated, o.tracker, o.disturbance_estimate,
                                              o.disturbance_rate_estimate, o.status);
                      },
                      [](const py::tuple& t) {
                        ControlOutputd o;
                        o.command = t[0].cast<Commandd>();
                        o.requested = t[1].cast<Commandd>();
                        o.saturated = t[2].cast<bool>();
                        o.tracker = t[3].cast<TrackerOutputd>();
                        o.disturbance_estimate = t[4].cast<Vec2>();
                        o.disturbance_rate_estimate = t[5].cast<Vec2>();
                        o.status = t[6].cast<Status>();
                        return o;
                      }));

  py::class_<PyController>(m, "Controller",
                           "The sampled-data controller for a real-time loop: estimator, tracker and limits, once per period.")
      .def(py::init([](const ControllerConfigd& c, const py::handle& reference) {
             return PyController{Controllerd(c), toReference(reference)};
           }), py::arg("config"), py::arg("reference") = py::none())
      .def_property_readonly("config", [](const PyController& p) { return p.controller.config(); })
      .def("reset", [](PyController& p, const py::handle& x, const py::handle& h, const py::handle& prior, const py::handle& rate) {
             p.controller.reset(vec2(x, "position"), heading(h, "heading"),
                                prior.is_none() ? Vec2::Zero() : vec2(prior, "disturbance_prior"),
                                rate.is_none() ? Vec2::Zero() : vec2(rate, "rate_prior"));
           }, py::arg("position"), py::arg("heading"), py::arg("disturbance_prior") = py::none(),
           py::arg("rate_prior") = py::none(), "Start from a measured pose, at rest.")
      .def("step", [](PyController& p, double t, const py::handle& x, const py::handle& h) {
             if (!p.reference) throw py::value_error("reference: this Controller was made without one; use step_with");
             // Values (NaN, a matrix that is not a rotation) are the controller's to reject with a
             // fault status; only shapes and dtypes raise here.
             return p.controller.step(t, vec2(x, "position"), measuredHeading(h, p.controller.config().heading_tolerance), *p.reference);
           }, py::arg("t"), py::arg("position"), py::arg("heading"),
           "One period at time t with the measured pose; the reference is the one given at construction.")
      .def("command", [](PyController& p, double t, double x, double y, double theta) {
             if (!p.reference) throw py::value_error("reference: this Controller was made without one; use step_with");
             const auto out = p.controller.step(t, Vec2(x, y), SO2d(theta), *p.reference);
             return py::make_tuple(out.command.speed, out.command.yaw_rate, static_cast<int>(out.status));
           }, py::arg("t"), py::arg("x"), py::arg("y"), py::arg("theta"),
           "step() for a tight Python loop: plain floats in, (v, r, status) out.")
      .def("step_with", [](PyController& p, const py::handle& x, const py::handle& h, const py::handle& rp,
                           const py::handle& rv, const py::handle& ra) {
             return p.controller.step(vec2(x, "position"), measuredHeading(h, p.controller.config().heading_tolerance), referenceState(rp, rv, ra));
           }, py::arg("position"), py::arg("heading"), py::arg("reference_position"), py::arg("reference_velocity"),
           py::arg("reference_acceleration") = py::none(), "One period with the reference state given directly.")
      .def_property_readonly("applied_command", [](const PyController& p) { return p.controller.appliedCommand(); })
      .def_property_readonly("held_heading", [](const PyController& p) { return p.controller.heldHeading(); })
      .def_property_readonly("stopped", [](const PyController& p) { return p.controller.stopped(); })
      .def_property_readonly("estimator_state", [](const PyController& p) {
        return py::make_tuple(Eigen::Vector4d(p.controller.estimator().estimate()), Eigen::Vector4d(p.controller.estimator().eta()));
      }, "(δ̂, δ̂') and η of the sampled estimator.")
      .def("__repr__", [](const PyController& p) {
        return "Controller(period=" + fmt(p.controller.config().period) + ", stopped=" + (p.controller.stopped() ? "True" : "False") + ")";
      })
      .def(py::pickle([](const PyController& p) {
                        const auto s = p.controller.snapshot();
                        py::list pipeline;
                        for (const auto& c : s.pipeline) pipeline.append(c);
                        py::object ref = py::none();
                        if (p.reference) ref = std::visit([](const auto& r) { return py::cast(r); }, p.reference->variant());
                        return py::make_tuple(p.controller.config(), ref, Eigen::Vector4d(s.estimator.estimate), s.estimator.position,
                                              s.estimator.heading, pipeline, s.head, s.held, s.anchored, s.stopped, s.xi,
                                              s.xi_started);
                      },
                      [](const py::tuple& t) {
                        PyController p{Controllerd(t[0].cast<ControllerConfigd>()), toReference(t[1])};
                        Controllerd::Snapshot s;
                        s.estimator = {t[2].cast<Eigen::Vector4d>(), t[3].cast<Vec2>(), t[4].cast<SO2d>()};
                        const auto pipeline = t[5].cast<py::list>();
                        for (std::size_t i = 0; i < s.pipeline.size(); ++i) s.pipeline[i] = pipeline[i].cast<Commandd>();
                        s.head = t[6].cast<int>();
                        s.held = t[7].cast<SO2d>();
                        s.anchored = t[8].cast<bool>();
                        s.stopped = t[9].cast<bool>();
                        s.xi = t[10].cast<double>();
                        s.xi_started = t[11].cast<bool>();
                        if (t.size() > 12) s.last_time = t[12].cast<double>();
                        p.controller.restore(s);
                        return p;
                      }));

  py::class_<SampledSimulationConfigd>(m, "SampledSimulationConfig",
                                       "A robot under the Controller: zero-order hold, exact plant, noise and delay.")
      .def(py::init([](const ControllerConfigd& c, const Disturbanced& d, const py::handle& x0, const py::handle& h0,
                       const py::handle& prior, double start, double duration, double pn, double hn, unsigned long long seed) {
             SampledSimulationConfigd s;
             s.controller = c;
             s.disturbance = d;
             s.initial_pose.position = vec2(x0, "initial_position");
             s.initial_pose.heading = heading(h0, "initial_heading");
             s.disturbance_prior = prior.is_none() ? Vec2::Zero() : vec2(prior, "disturbance_prior");
             s.start_time = start;
             s.duration = duration;
             s.position_noise = pn;
             s.heading_noise = hn;
             s.seed = seed;
             s.validate();
             return s;
           }),
           py::arg_v("controller", ControllerConfigd(), "ControllerConfig()"),
           py::arg_v("disturbance", Disturbanced::none(), "Disturbance.none()"),
           py::arg("initial_position") = py::make_tuple(0.0, 0.0), py::arg("initial_heading") = 0.0,
           py::arg("disturbance_prior") = py::none(), py::arg("start_time") = 0.0, py::arg("duration") = 1.0,
           py::arg("position_noise") = 0.0, py::arg("heading_noise") = 0.0, py::arg("seed") = 1)
      .def_readonly("controller", &SampledSimulationConfigd::controller)
      .def_readonly("disturbance", &SampledSimulationConfigd::disturbance)
      .def_readonly("duration", &SampledSimulationConfigd::duration)
      .def_readonly("position_noise", &SampledSimulationConfigd::position_noise)
      .def_readonly("heading_noise", &SampledSimulationConfigd::heading_noise)
      .def_readonly("seed", &SampledSimulationConfigd::seed)
      .def_property_readonly("initial_position", [](const SampledSimulationConfigd& c) { return toArray(c.initial_pose.position); })
      .def_property_readonly("initial_heading", [](const SampledSimulationConfigd& c) { return c.initial_pose.heading; })
      .def("__repr__", [](const SampledSimulationConfigd& c) {
        return "SampledSimulationConfig(period=" + fmt(c.controller.period) + ", duration=" + fmt(c.duration) + ")";
      })
      .def(py::pickle([](const SampledSimulationConfigd& c) {
                        return py::make_tuple(c.controller, c.disturbance, c.initial_pose, c.disturbance_prior, c.start_time,
                                              c.duration, c.position_noise, c.heading_noise, c.seed);
                      },
                      [](const py::tuple& t) {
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
                        c.validate();
                        return c;
                      }));

  py::class_<SampledLogd, SimulationLog<double>> sampled_log(
      m, "SampledLog", "One row per sample; commands are those in effect from that sample on.");
  sampled_log.def_readonly("requested_speed", &SampledLogd::requested_speed)
      .def_readonly("requested_yaw_rate", &SampledLogd::requested_yaw_rate)
      .def_readonly("saturated", &SampledLogd::saturated)
      .def("__repr__", [](const SampledLogd& l) { return "SampledLog(rows=" + std::to_string(l.size()) + ")"; })
      .def(py::pickle([](const SampledLogd& l) {
                        return py::make_tuple(logState(l), l.requested_speed, l.requested_yaw_rate, l.saturated);
                      },
                      [](const py::tuple& t) {
                        SampledLogd l;
                        restoreLog(l, t[0].cast<py::tuple>());
                        l.requested_speed = t[1].cast<Eigen::VectorXd>();
                        l.requested_yaw_rate = t[2].cast<Eigen::VectorXd>();
                        l.saturated = t[3].cast<Eigen::VectorXi>();
                        return l;
                      }));

  py::class_<SampledSimulationd>(m, "SampledSimulation", "Runs a SampledSimulationConfig on a reference, in C++.")
      .def(py::init<const SampledSimulationConfigd&>(), py::arg("config"))
      .def_property_readonly("config", &SampledSimulationd::config)
      .def("run", [](const SampledSimulationd& s, const py::handle& reference, const py::handle& progress) {
             const Referenced ref = requireReference(reference);
             SampledLogd log;
             runInterruptible([&](RunControl& control) { s.run(ref, log, &control); }, progress, s.samples());
             return log;
           }, py::arg("reference"), py::arg("progress") = py::none(),
           "The whole run in one call; returns a SampledLog. Ctrl-C stops it (KeyboardInterrupt); "
           "progress(done, total), when given, is called with the samples done every 50 ms.")
      .def("__repr__", [](const SampledSimulationd& s) { return "SampledSimulation(period=" + fmt(s.config().controller.period) + ")"; })
      .def(py::pickle([](const SampledSimulationd& s) { return py::make_tuple(s.config()); },
                      [](const py::tuple& t) { return SampledSimulationd(t[0].cast<SampledSimulationConfigd>()); }));

  m.def("batch_simulate",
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
              throw py::value_error(std::string(name) + " must have " + std::to_string(n) + " rows (one per run), got " + std::to_string(len));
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
          if (n < 0) throw py::value_error("initial_positions, initial_headings, kp, kr, gamma1, gamma2, disturbances or seeds: give at least one array");
          const auto X0 = rows2(positions, "initial_positions", n);
          const auto D = rows2(disturbances, "disturbances", n);
          const auto th = headings.is_none() ? std::vector<double>() : vec1(headings, "initial_headings");
          const auto kps = kp.is_none() ? std::vector<double>() : vec1(kp, "kp");
          const auto krs = kr.is_none() ? std::vector<double>() : vec1(kr, "kr");
          const auto g1 = gamma1.is_none() ? std::vector<double>() : vec1(gamma1, "gamma1");
          const auto g2 = gamma2.is_none() ? std::vector<double>() : vec1(gamma2, "gamma2");
          const auto sd = seeds.is_none() ? std::vector<double>() : vec1(seeds, "seeds");
          std::vector<SampledSimulationConfigd> configs(static_cast<std::size_t>(n), base);
          for (py::ssize_t i = 0; i < n; ++i) {
            auto& c = configs[i];
            if (!X0.empty()) c.initial_pose.position = X0[i];
            if (!th.empty()) {
              detail::requireFinite("initial_headings", th[i]);
              c.initial_pose.heading = SO2d(th[i]);
            }
            if (!kps.empty()) c.controller.tracker.kp = Mat2::Identity() * kps[i];
            if (!krs.empty()) c.controller.tracker.kr = krs[i];
            if (!g1.empty()) c.controller.estimator.gamma1 = Mat2::Identity() * g1[i];
            if (!g2.empty()) c.controller.estimator.gamma2 = Mat2::Identity() * g2[i];
            if (!D.empty()) c.disturbance.parameters = D[i];
            if (!sd.empty()) c.seed = seedValue(sd[i], "seeds");
          }
          BatchOptions<double> options;
          options.settle_after = settle_after;
          options.settle_band = settle_band;
          options.threads = threads;
          options.record_every = record_every;
          BatchResult<double> result;
          const long long total = batchSamples(configs).total;  // validates each run, naming it
          runInterruptible([&](RunControl& control) { result = runBatch(configs, ref, options, &control); },
                           progress, total);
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

  m.def("rest_to_rest", [](const py::handle& waypoints, const py::handle& durations, double dwell) {
          const auto w = rows2(waypoints, "waypoints");
          return references::restToRest<double>(w, vec1(durations, "durations"), dwell);
        }, py::arg("waypoints"), py::arg("durations"), py::arg("dwell") = 0.0,
        "Rest-to-rest quintic moves through waypoints, pausing `dwell` s at each, holding the last.");
}
