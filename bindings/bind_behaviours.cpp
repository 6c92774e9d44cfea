// unicycle._core: the settings of the behaviours around the Controller's law: progress
// regulation (controller/progress.hpp) and traction monitoring (controller/traction.hpp).
#include "bindings.hpp"
#include "fields.hpp"

namespace unicycle_py {

void bindBehaviours(py::module_& m) {
  py::class_<ProgressRegulationd>(m, "ProgressRegulation",
                                  "Progress regulation: the reference tracked at a time of the Controller's own, which "
                                  "waits for a robot behind it along its path and catches up within the limits.")
      .def(py::init(
               [](bool enabled, double tolerance, double catch_up_speed, double catch_up_rate, bool stall_detection) {
                 ProgressRegulationd p;
                 p.enabled = enabled;
                 p.stall_detection = stall_detection;
                 p.tolerance = tolerance;
                 p.catch_up_speed = catch_up_speed;
                 p.catch_up_rate = catch_up_rate;
                 detail::require(p.validate());
                 return p;
               }),
           py::arg("enabled") = true, py::arg("tolerance") = ProgressRegulationd().tolerance,
           py::arg("catch_up_speed") = ProgressRegulationd().catch_up_speed,
           py::arg("catch_up_rate") = ProgressRegulationd().catch_up_rate, py::arg("stall_detection") = false)
      .def_static("off", &ProgressRegulationd::off, "Regulation off: step(t, ...) tracks the reference at t itself.")
      .def_property("enabled", fieldGetter(&ProgressRegulationd::enabled),
                    validatedSetter(&ProgressRegulationd::enabled))
      .def_property("stall_detection", fieldGetter(&ProgressRegulationd::stall_detection),
                    validatedSetter(&ProgressRegulationd::stall_detection),
                    "Wait for a robot found not following its commands (held still, blocked); off by default.")
      .def_property("tolerance", fieldGetter(&ProgressRegulationd::tolerance),
                    validatedSetter(&ProgressRegulationd::tolerance),
                    "The along-track error [m] beyond which the reference slows down for a stalled robot; at twice "
                    "it, it waits.")
      .def_property("catch_up_speed", fieldGetter(&ProgressRegulationd::catch_up_speed),
                    validatedSetter(&ProgressRegulationd::catch_up_speed),
                    "The largest speed [m/s] of the reference while it catches up; 0: 0.8 of the speed limit.")
      .def_property("catch_up_rate", fieldGetter(&ProgressRegulationd::catch_up_rate),
                    validatedSetter(&ProgressRegulationd::catch_up_rate),
                    "The largest rise of the reference clock's rate per second [1/s].")
      .def("__repr__",
           [](const ProgressRegulationd& p) {
             return std::string("ProgressRegulation(enabled=") + (p.enabled ? "True" : "False") +
                    ", tolerance=" + fmt(p.tolerance) + ", catch_up_speed=" + fmt(p.catch_up_speed) +
                    ", catch_up_rate=" + fmt(p.catch_up_rate) + ")";
           })
      .def(fieldPickle(&ProgressRegulationd::enabled, &ProgressRegulationd::tolerance,
                       &ProgressRegulationd::catch_up_speed, &ProgressRegulationd::catch_up_rate,
                       &ProgressRegulationd::stall_detection));

  py::class_<TractionMonitoringd>(m, "TractionMonitoring",
                                  "Traction monitoring: the motion measured against the motion the commands and the "
                                  "estimates predict; a large, fast residual is a loss of traction, which holds the "
                                  "estimates and limits the yaw rate until it clears.")
      .def(py::init([](bool enabled, double filter_time, double speed_threshold, double speed_share,
                       double yaw_rate_threshold, double yaw_rate_share, double clear_time, double recovery_yaw_rate,
                       double release_rate, double back_out_after) {
             TractionMonitoringd t;
             t.enabled = enabled;
             t.filter_time = filter_time;
             t.speed_threshold = speed_threshold;
             t.speed_share = speed_share;
             t.yaw_rate_threshold = yaw_rate_threshold;
             t.yaw_rate_share = yaw_rate_share;
             t.clear_time = clear_time;
             t.recovery_yaw_rate = recovery_yaw_rate;
             t.release_rate = release_rate;
             t.back_out_after = back_out_after;
             detail::require(
                 t.validate(1e-3));  // the filter time against the shortest period; the config checks its own
             return t;
           }),
           py::arg("enabled") = true, py::arg("filter_time") = TractionMonitoringd().filter_time,
           py::arg("speed_threshold") = TractionMonitoringd().speed_threshold,
           py::arg("speed_share") = TractionMonitoringd().speed_share,
           py::arg("yaw_rate_threshold") = TractionMonitoringd().yaw_rate_threshold,
           py::arg("yaw_rate_share") = TractionMonitoringd().yaw_rate_share,
           py::arg("clear_time") = TractionMonitoringd().clear_time,
           py::arg("recovery_yaw_rate") = TractionMonitoringd().recovery_yaw_rate,
           py::arg("release_rate") = TractionMonitoringd().release_rate,
           py::arg("back_out_after") = TractionMonitoringd().back_out_after)
      .def_static("off", &TractionMonitoringd::off, "Monitoring off: traction is never reported lost.")
      .def_readwrite("enabled", &TractionMonitoringd::enabled)
      .def_readwrite("filter_time", &TractionMonitoringd::filter_time, "τ_t [s] of the residual's low-pass")
      .def_readwrite("speed_threshold", &TractionMonitoringd::speed_threshold,
                     "the translational residual [m/s] beyond which, plus speed_share of the largest commanded speed, "
                     "traction is lost")
      .def_readwrite("speed_share", &TractionMonitoringd::speed_share)
      .def_readwrite("yaw_rate_threshold", &TractionMonitoringd::yaw_rate_threshold,
                     "the residual of the heading's rate [rad/s] beyond which, plus yaw_rate_share of the largest "
                     "commanded yaw rate, traction is lost")
      .def_readwrite("yaw_rate_share", &TractionMonitoringd::yaw_rate_share)
      .def_readwrite("clear_time", &TractionMonitoringd::clear_time,
                     "how long [s] both residuals stay below half their thresholds before traction is regained")
      .def_readwrite("recovery_yaw_rate", &TractionMonitoringd::recovery_yaw_rate,
                     "the bound on the yaw rate's magnitude [rad/s] while traction is lost (inf: none)")
      .def_readwrite("release_rate", &TractionMonitoringd::release_rate,
                     "the rate [rad/s²] at which that bound grows once traction is regained")
      .def_readwrite("back_out_after", &TractionMonitoringd::back_out_after,
                     "lost this long [s] (inf: never), the geometric law drives either way until traction is back "
                     "and the robot near the reference")
      .def("__repr__",
           [](const TractionMonitoringd& t) {
             return std::string("TractionMonitoring(enabled=") + (t.enabled ? "True" : "False") +
                    ", speed_threshold=" + fmt(t.speed_threshold) +
                    ", yaw_rate_threshold=" + fmt(t.yaw_rate_threshold) +
                    ", recovery_yaw_rate=" + fmt(t.recovery_yaw_rate) + ")";
           })
      .def(fieldPickle(&TractionMonitoringd::enabled, &TractionMonitoringd::filter_time,
                       &TractionMonitoringd::speed_threshold, &TractionMonitoringd::speed_share,
                       &TractionMonitoringd::yaw_rate_threshold, &TractionMonitoringd::yaw_rate_share,
                       &TractionMonitoringd::clear_time, &TractionMonitoringd::recovery_yaw_rate,
                       &TractionMonitoringd::release_rate, &TractionMonitoringd::back_out_after));
}

}  // namespace unicycle_py
