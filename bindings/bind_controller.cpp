// unicycle._core: The sampled-data Controller (controller.hpp).
#include "bindings.hpp"
#include "controller_state.hpp"
#include "fast_calls.hpp"

namespace unicycle_py {

namespace {

const Referenced* referenceOf(const PyController& p) {
  if (!p.reference) throw py::value_error("reference: this Controller was made without one; use step_with");
  return &*p.reference;
}

PyObject* controllerStep(PyObject* self, PyObject* const* args, Py_ssize_t nargs, PyObject* kwnames) {
  return fast::guarded([&]() -> PyObject* {
    std::array<PyObject*, 3> a;
    double t;
    PyController* p = fast::self<PyController>(self);
    if (!p || !fast::gather("step", {"t", "position", "heading"}, 3, args, nargs, kwnames, a) || !fast::real(a[0], t))
      return nullptr;
    const Referenced& reference = *referenceOf(*p);
    // Values (NaN, a matrix that is not a rotation) are the controller's to reject with a fault
    // status; only shapes and dtypes raise here.
    const Vec2 x = fast::vector2(a[1], "position");
    const SO2d h = fast::headingOf(a[2], p->controller.config().heading_tolerance);
    return py::cast(p->controller.step(t, x, h, reference)).release().ptr();
  });
}

PyObject* controllerCommand(PyObject* self, PyObject* const* args, Py_ssize_t nargs, PyObject* kwnames) {
  return fast::guarded([&]() -> PyObject* {
    std::array<PyObject*, 4> a;
    double t, x, y, theta;
    PyController* p = fast::self<PyController>(self);
    if (!p || !fast::gather("command", {"t", "x", "y", "theta"}, 4, args, nargs, kwnames, a) || !fast::real(a[0], t) ||
        !fast::real(a[1], x) || !fast::real(a[2], y) || !fast::real(a[3], theta))
      return nullptr;
    const Referenced& reference = *referenceOf(*p);
    const StepResultd out = p->controller.command(t, Vec2(x, y), SO2d(theta), reference);
    PyObject* tuple = PyTuple_New(3);
    if (!tuple) return nullptr;
    PyTuple_SET_ITEM(tuple, 0, PyFloat_FromDouble(out.command.speed));
    PyTuple_SET_ITEM(tuple, 1, PyFloat_FromDouble(out.command.yaw_rate));
    PyTuple_SET_ITEM(tuple, 2, PyLong_FromLong(static_cast<long>(out.status)));
    return tuple;
  });
}

PyObject* controllerStepWith(PyObject* self, PyObject* const* args, Py_ssize_t nargs, PyObject* kwnames) {
  return fast::guarded([&]() -> PyObject* {
    std::array<PyObject*, 6> a;
    PyController* p = fast::self<PyController>(self);
    if (!p || !fast::gather("step_with",
                            {"position", "heading", "reference_position", "reference_velocity",
                             "reference_acceleration", "direction"},
                            4, args, nargs, kwnames, a))
      return nullptr;
    const Vec2 x = fast::vector2(a[0], "position");
    const SO2d h = fast::headingOf(a[1], p->controller.config().heading_tolerance);
    ReferenceState<double> r;
    r.position = fast::vector2(a[2], "reference_position");
    r.velocity = fast::vector2(a[3], "reference_velocity");
    r.acceleration = !a[4] || a[4] == Py_None ? Vec2::Zero() : fast::vector2(a[4], "reference_acceleration");
    if (a[5] && a[5] != Py_None) r.direction = py::handle(a[5]).cast<Direction>();
    return py::cast(p->controller.step(x, h, r)).release().ptr();
  });
}

}  // namespace

void bindController(py::module_& m) {
  py::enum_<Law>(m, "Law", "The tracking law a Controller runs: the paper's (GEOMETRIC) or a classic baseline.")
      .value("GEOMETRIC", Law::kGeometric)
      .value("KANAYAMA", Law::kKanayama)
      .value("SAMSON", Law::kSamson)
      .value("OFFSET_POINT", Law::kOffsetPoint)
      .value("DYNAMIC_FEEDBACK_LINEARIZATION", Law::kDynamicFeedbackLinearization)
      .value("LTV", Law::kLtv);

  py::class_<ControllerConfigd>(m, "ControllerConfig", "Gains, limits and period of the sampled-data Controller.")
      .def(py::init([](const TrackerGainsd& tg, const EstimatorGainsd& eg, const CommandLimitsd& limits, double period,
                       double stop_speed, double stop_tolerance, HeadingMode mode, int input_delay,
                       double heading_tolerance, Law law, const KanayamaTrackerd& kanayama,
                       const SamsonTrackerd& samson, const OffsetPointTrackerd& offset_point,
                       const DynamicFeedbackLinearizationd& dfl, const EstimatorModeld& estimator_model,
                       double reversal_angle, double reversal_window, double yaw_rate_filter_time,
                       const LtvUnicycleTrackerd& ltv, bool predict_hold, double yaw_rate_filter_band,
                       const ProgressRegulationd& progress, const TractionMonitoringd& traction) {
             ControllerConfigd c;
             c.progress = progress;
             c.traction = traction;
             c.yaw_rate_filter_band = yaw_rate_filter_band;
             c.predict_hold = predict_hold;
             c.ltv = ltv.gains();
             c.reversal_angle = reversal_angle;
             c.reversal_window = reversal_window;
             c.yaw_rate_filter_time = yaw_rate_filter_time;
             c.estimator_model = estimator_model;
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
             detail::require(c.validate());
             return c;
           }),
           py::arg_v("tracker", TrackerGainsd::robot(), "TrackerGains.robot()"),
           py::arg_v("estimator", EstimatorGainsd::robot(), "EstimatorGains.robot()"),
           py::arg_v("limits", CommandLimitsd(), "CommandLimits()"), py::arg("period") = 0.01,
           py::arg("stop_speed") = 0.01, py::arg("stop_tolerance") = 0.05,
           py::arg_v("mode", ControllerConfigd().mode, "HeadingMode.DIRECTION_OF_TRAVEL"), py::arg("input_delay") = 0,
           py::arg("heading_tolerance") = 1e-3, py::arg_v("law", Law::kGeometric, "Law.GEOMETRIC"),
           py::arg_v("kanayama", KanayamaTrackerd(), "KanayamaTracker()"),
           py::arg_v("samson", SamsonTrackerd(), "SamsonTracker()"),
           py::arg_v("offset_point", OffsetPointTrackerd(), "OffsetPointTracker()"),
           py::arg_v("dynamic_linearization", DynamicFeedbackLinearizationd(), "DynamicFeedbackLinearization()"),
           py::arg_v("estimator_model", ControllerConfigd().estimator_model, "EstimatorModel.extended()"),
           py::arg("reversal_angle") = ControllerConfigd().reversal_angle,
           py::arg("reversal_window") = ControllerConfigd().reversal_window,
           py::arg("yaw_rate_filter_time") = ControllerConfigd().yaw_rate_filter_time,
           py::arg_v("ltv", LtvUnicycleTrackerd(), "LtvUnicycleTracker()"),
           py::arg("predict_hold") = ControllerConfigd().predict_hold,
           py::arg("yaw_rate_filter_band") = ControllerConfigd().yaw_rate_filter_band,
           py::arg_v("progress", ProgressRegulationd(), "ProgressRegulation()"),
           py::arg_v("traction", TractionMonitoringd(), "TractionMonitoring()"))
      .def(
          "with_bandwidth",
          [](const ControllerConfigd& c, double position_tolerance, double speed_effort, double speed) {
            return withBandwidth(c, position_tolerance, speed_effort, speed);
          },
          py::arg("position_tolerance"), py::arg("speed_effort"), py::arg("speed"),
          "This configuration with every law's gains at the bandwidth ω = speed_effort / position_tolerance "
          "(Bryson style), the posture laws linearised at `speed` (tuning.hpp).")
      .def(
          "with_tolerances",
          [](const ControllerConfigd& c, double position_tolerance, double speed_effort) {
            return withTolerances(c, position_tolerance, speed_effort);
          },
          py::arg("position_tolerance"), py::arg("speed_effort"),
          "This configuration with the geometric law's transient at ω = speed_effort / position_tolerance from "
          "position_tolerance on (Bryson style, as WPILib's LTV controller takes its first tolerance and effort), "
          "within what the period allows (tuning.hpp).")
      .def_static("paper", &ControllerConfigd::paper,
                  "The paper's controller: the bidirectional law (11), the paper's gains, no yaw-rate filter.")
      .def_property("reversal_angle", fieldGetter(&ControllerConfigd::reversal_angle),
                    validatedSetter(&ControllerConfigd::reversal_angle))
      .def_property("reversal_window", fieldGetter(&ControllerConfigd::reversal_window),
                    validatedSetter(&ControllerConfigd::reversal_window))
      .def_property("yaw_rate_filter_time", fieldGetter(&ControllerConfigd::yaw_rate_filter_time),
                    validatedSetter(&ControllerConfigd::yaw_rate_filter_time))
      .def_property("yaw_rate_filter_band", fieldGetter(&ControllerConfigd::yaw_rate_filter_band),
                    validatedSetter(&ControllerConfigd::yaw_rate_filter_band),
                    "B [rad/s] of the yaw-rate filter: of a change of r's feedback part, all but B passes at once "
                    "(inf: the linear filter).")
      .def_property("law", fieldGetter(&ControllerConfigd::law), validatedSetter(&ControllerConfigd::law))
      .def_property("progress", fieldGetter(&ControllerConfigd::progress),
                    validatedSetter(&ControllerConfigd::progress),
                    "Progress regulation of step(t, ...) (ProgressRegulation; off in paper()).")
      .def_property("traction", fieldGetter(&ControllerConfigd::traction),
                    validatedSetter(&ControllerConfigd::traction),
                    "Traction monitoring (TractionMonitoring; off in paper()).")
      .def_property("predict_hold", fieldGetter(&ControllerConfigd::predict_hold),
                    validatedSetter(&ControllerConfigd::predict_hold),
                    "The geometric law evaluated where its command acts, at the middle of its hold (input_delay "
                    "periods on), from the measured pose carried forward through the commands already sent; off, "
                    "at the pose as measured (the paper's law sampled).")
      .def_property_readonly(
          "ltv", [](const ControllerConfigd& c) { return LtvUnicycleTrackerd(c.ltv, c.period); },
          "The LTV baseline's tolerances, as a tracker at this period.")
      .def_property("tracker", fieldGetter(&ControllerConfigd::tracker), validatedSetter(&ControllerConfigd::tracker))
      .def_property("estimator", fieldGetter(&ControllerConfigd::estimator),
                    validatedSetter(&ControllerConfigd::estimator))
      .def_property("estimator_model", fieldGetter(&ControllerConfigd::estimator_model),
                    validatedSetter(&ControllerConfigd::estimator_model))
      .def_property("limits", fieldGetter(&ControllerConfigd::limits), validatedSetter(&ControllerConfigd::limits))
      .def_property("period", fieldGetter(&ControllerConfigd::period), validatedSetter(&ControllerConfigd::period))
      .def_property("stop_speed", fieldGetter(&ControllerConfigd::stop_speed),
                    validatedSetter(&ControllerConfigd::stop_speed))
      .def_property("stop_tolerance", fieldGetter(&ControllerConfigd::stop_tolerance),
                    validatedSetter(&ControllerConfigd::stop_tolerance))
      .def_property("mode", fieldGetter(&ControllerConfigd::mode), validatedSetter(&ControllerConfigd::mode))
      .def_property("input_delay", fieldGetter(&ControllerConfigd::input_delay),
                    validatedSetter(&ControllerConfigd::input_delay))
      .def_property("heading_tolerance", fieldGetter(&ControllerConfigd::heading_tolerance),
                    validatedSetter(&ControllerConfigd::heading_tolerance))
      .def("__repr__",
           [](const ControllerConfigd& c) {
             return "ControllerConfig(law=" + enumName(c.law) + ", period=" + fmt(c.period) +
                    ", mode=" + enumName(c.mode) + ", input_delay=" + std::to_string(c.input_delay) + ")";
           })
      .def(py::pickle(
          [](const ControllerConfigd& c) {
            return py::make_tuple(c.tracker, c.estimator, c.limits, c.period, c.stop_speed, c.stop_tolerance, c.mode,
                                  c.input_delay, c.heading_tolerance, c.law, KanayamaTrackerd(c.kanayama),
                                  SamsonTrackerd(c.samson), OffsetPointTrackerd(c.offset_point),
                                  DynamicFeedbackLinearizationd(c.dynamic_linearization), c.estimator_model,
                                  c.reversal_angle, c.reversal_window, c.yaw_rate_filter_time,
                                  Eigen::Vector3d(c.ltv.tolerance), Vec2(c.ltv.effort), c.ltv.max_speed, c.predict_hold,
                                  c.yaw_rate_filter_band, c.progress, c.traction);
          },
          [](const py::tuple& state) {
            const PickledState t(state, "ControllerConfig", {14, 15, 18, 21, 22, 23, 24, 25});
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
            if (t.has(15)) c.estimator_model = t[14].cast<EstimatorModeld>();
            if (t.has(18)) {
              c.reversal_angle = t[15].cast<double>();
              c.reversal_window = t[16].cast<double>();
              c.yaw_rate_filter_time = t[17].cast<double>();
            }
            if (t.has(21)) {
              c.ltv.tolerance = t[18].cast<Eigen::Vector3d>();
              c.ltv.effort = t[19].cast<Vec2>();
              c.ltv.max_speed = t[20].cast<double>();
            }
            if (t.has(22)) c.predict_hold = t[21].cast<bool>();
            if (t.has(23)) c.yaw_rate_filter_band = t[22].cast<double>();
            // configurations pickled before progress regulation track the clock as they did
            c.progress = t.has(24) ? t[23].cast<ProgressRegulationd>() : ProgressRegulationd::off();
            // and those pickled before traction monitoring run without it
            c.traction = t.has(25) ? t[24].cast<TractionMonitoringd>() : TractionMonitoringd::off();
            detail::require(c.validate());
            return c;
          }));

  py::class_<ControlOutputd>(m, "ControlOutput", "One period of the Controller: the command and how it came about.")
      .def_readonly("command", &ControlOutputd::command, "to the actuators: limited, zero on a fault")
      .def_readonly("requested", &ControlOutputd::requested, "the tracker's (v, r) before the limits")
      .def_readonly("saturated", &ControlOutputd::saturated)
      .def_readonly("tracker", &ControlOutputd::tracker)
      .def_property_readonly("disturbance_estimate",
                             [](const ControlOutputd& o) { return toArray(o.disturbance_estimate); })
      .def_property_readonly("disturbance_rate_estimate",
                             [](const ControlOutputd& o) { return toArray(o.disturbance_rate_estimate); })
      .def_readonly("estimate", &ControlOutputd::estimate, "every component of the estimate")
      .def_readonly("status", &ControlOutputd::status)
      .def_readonly("reference_time", &ControlOutputd::reference_time,
                    "the reference time τ tracked (step(t, ...); NaN otherwise)")
      .def_readonly("lag", &ControlOutputd::lag, "t − τ: how far the reference's clock is behind the caller's [s]")
      .def_readonly("traction_lost", &ControlOutputd::traction_lost,
                    "traction is lost (the status is then TRACTION_LOST)")
      .def_property_readonly(
          "traction_residual", [](const ControlOutputd& o) { return toArray(o.traction_residual); },
          "the low-passed residual of the motion against the commands', body frame [m/s]")
      .def_readonly("traction_yaw_residual", &ControlOutputd::traction_yaw_residual,
                    "the low-passed residual of the heading's rate [rad/s]")
      .def_property_readonly("speed", [](const ControlOutputd& o) { return o.command.speed; })
      .def_property_readonly("yaw_rate", [](const ControlOutputd& o) { return o.command.yaw_rate; })
      .def("__repr__",
           [](const ControlOutputd& o) {
             return "ControlOutput(speed=" + fmt(o.command.speed) + ", yaw_rate=" + fmt(o.command.yaw_rate) +
                    ", status=" + toString(o.status) + ", saturated=" + (o.saturated ? "True" : "False") + ")";
           })
      .def(fieldPickleSince<8>(
          &ControlOutputd::command, &ControlOutputd::requested, &ControlOutputd::saturated, &ControlOutputd::tracker,
          &ControlOutputd::disturbance_estimate, &ControlOutputd::disturbance_rate_estimate, &ControlOutputd::status,
          &ControlOutputd::estimate, &ControlOutputd::reference_time, &ControlOutputd::lag,
          &ControlOutputd::traction_lost, &ControlOutputd::traction_residual, &ControlOutputd::traction_yaw_residual));

  auto controller =
      py::class_<PyController>(
          m, "Controller",
          "The sampled-data controller for a real-time loop: estimator, tracker and limits, once per period.")
          .def(py::init([](const ControllerConfigd& c, const py::handle& reference) {
                 return PyController{Controllerd(c), toReference(reference)};
               }),
               py::arg("config"), py::arg("reference") = py::none())
          .def_property_readonly("config", [](const PyController& p) { return p.controller.config(); })
          .def(
              "reset",
              [](PyController& p, const py::handle& x, const py::handle& h, const py::handle& prior,
                 const py::handle& rate) {
                p.controller.reset(vec2(x, "position"), heading(h, "heading"), vec2OrZero(prior, "disturbance_prior"),
                                   vec2OrZero(rate, "rate_prior"));
              },
              py::arg("position"), py::arg("heading"), py::arg("disturbance_prior") = py::none(),
              py::arg("rate_prior") = py::none(), "Start from a measured pose, at rest.")
          .def_property_readonly("applied_command", [](const PyController& p) { return p.controller.appliedCommand(); })
          .def_property_readonly("held_heading", [](const PyController& p) { return p.controller.heldHeading(); })
          .def_property_readonly("stopped", [](const PyController& p) { return p.controller.stopped(); })
          .def_property_readonly(
              "direction", [](const PyController& p) { return p.controller.direction(); },
              "The direction of travel in force (ANY until the reference first moves, and after a stop).")
          .def_property_readonly(
              "estimate", [](const PyController& p) { return p.controller.estimate(); },
              "The estimates in force now, whichever estimator runs.")
          .def(
              "hold_estimates", [](PyController& p, bool hold) { p.controller.holdEstimates(hold); }, py::arg("hold"),
              "Hold every estimate (a fault, a known loss of traction) until released; it lasts through reset().")
          .def_property_readonly("estimates_held", [](const PyController& p) { return p.controller.estimatesHeld(); })
          .def(
              "pause", [](PyController& p) { p.controller.pause(); },
              "Stop the reference's clock (an emergency stop, an obstacle stop): step(t, ...) holds the reference "
              "where it is and every estimate until resume(), then catches up (progress regulation on).")
          .def(
              "resume", [](PyController& p) { p.controller.resume(); }, "Start the reference's clock again.")
          .def_property_readonly("paused", [](const PyController& p) { return p.controller.paused(); })
          .def_property_readonly(
              "reference_time", [](const PyController& p) { return p.controller.referenceTime(); },
              "The reference time τ the last accepted step(t, ...) tracked; NaN before the first.")
          .def_property_readonly(
              "estimator_state",
              [](const PyController& p) {
                return py::make_tuple(Eigen::Vector4d(p.controller.estimator().estimate()),
                                      Eigen::Vector4d(p.controller.estimator().eta()));
              },
              "(δ̂, δ̂') and η of the sampled estimator.")
          .def("__repr__",
               [](const PyController& p) {
                 return "Controller(period=" + fmt(p.controller.config().period) +
                        ", stopped=" + (p.controller.stopped() ? "True" : "False") + ")";
               })
          .def(py::pickle([](const PyController& p) { return controllerState(p); },
                          [](const py::tuple& state) {
                            return isNamedState(state) ? controllerFromNamedState(state) : controllerFromTuple(state);
                          }));

  // The per-step methods, as vectorcall methods (fast_calls.hpp).
  static PyMethodDef step_def{
      "step", reinterpret_cast<PyCFunction>(reinterpret_cast<void (*)()>(&controllerStep)),
      METH_FASTCALL | METH_KEYWORDS,
      "step(self, t: float, position: typing.Any, heading: typing.Any) -> ControlOutput\n\n"
      "One period at time t with the measured pose; the reference is the one given at construction."};
  static PyMethodDef command_def{
      "command", reinterpret_cast<PyCFunction>(reinterpret_cast<void (*)()>(&controllerCommand)),
      METH_FASTCALL | METH_KEYWORDS,
      "command(self, t: float, x: float, y: float, theta: float) -> tuple[float, float, int]\n\n"
      "step() for a tight Python loop: plain floats in, (v, r, status) out."};
  static PyMethodDef step_with_def{
      "step_with", reinterpret_cast<PyCFunction>(reinterpret_cast<void (*)()>(&controllerStepWith)),
      METH_FASTCALL | METH_KEYWORDS,
      "step_with(self, position: typing.Any, heading: typing.Any, reference_position: typing.Any, "
      "reference_velocity: typing.Any, reference_acceleration: typing.Any = None, direction: Direction | None = None) "
      "-> ControlOutput\n\n"
      "One period with the reference state given directly; `direction` is the way the reference is driven "
      "(Direction.BACKWARD for a reversed trajectory), None for a reference that says none."};
  fast::addMethod(controller, &step_def);
  fast::addMethod(controller, &command_def);
  fast::addMethod(controller, &step_with_def);
}

}  // namespace unicycle_py
