// unicycle._core: the Controller's yaw-rate filter (yaw_rate_filter.hpp).
#include "bindings.hpp"

namespace unicycle_py {

void bindYawRateFilter(py::module_& m) {
  py::class_<YawRateFilterd>(m, "YawRateFilter",
                             "The Controller's yaw-rate filter: two first-order stages of filter_time/2 on the "
                             "feedback part of r, r - omega_ff (0: none), each kept within band of it (inf: the "
                             "linear filter).")
      .def(py::init<double, double, double>(), py::arg("filter_time") = ControllerConfigd().yaw_rate_filter_time,
           py::arg("period") = ControllerConfigd().period, py::arg("band") = ControllerConfigd().yaw_rate_filter_band)
      .def_property_readonly("filter_time", &YawRateFilterd::filterTime)
      .def_property_readonly("period", &YawRateFilterd::period)
      .def_property_readonly("band", &YawRateFilterd::band, "B [rad/s]: the stages are kept within B of the input.")
      .def_property_readonly("enabled", &YawRateFilterd::enabled, "False when filter_time is 0.")
      .def_property_readonly("gain", &YawRateFilterd::gain, "Each stage's gain, 1 - exp(-2 period / filter_time).")
      .def(
          "apply",
          [](const YawRateFilterd& f, double feedback, double last, double stage) {
            double next_stage = 0;
            const double y = f.apply(feedback, last, stage, next_stage);
            return py::make_tuple(y, next_stage);
          },
          py::arg("feedback"), py::arg("last"), py::arg("stage"),
          "One period: (y, next_stage) from the law's feedback part, the last output and the first stage's state.")
      .def("__repr__",
           [](const YawRateFilterd& f) {
             return "YawRateFilter(filter_time=" + fmt(f.filterTime()) + ", period=" + fmt(f.period()) +
                    ", band=" + fmt(f.band()) + ")";
           })
      .def(py::pickle([](const YawRateFilterd& f) { return py::make_tuple(f.filterTime(), f.period(), f.band()); },
                      [](const py::tuple& state) {
                        // a state from before the band (2 fields) takes the default, as every field added
                        const PickledState t(state, "YawRateFilter", {2, 3});
                        return t.has(3) ? YawRateFilterd(t[0].cast<double>(), t[1].cast<double>(), t[2].cast<double>())
                                        : YawRateFilterd(t[0].cast<double>(), t[1].cast<double>());
                      }));
}

}  // namespace unicycle_py
