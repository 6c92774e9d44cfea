// unicycle._core: The classic trackers (baselines.hpp).
#include "bindings.hpp"

namespace unicycle_py {

void bindBaselines(py::module_& m) {
  py::class_<KanayamaTrackerd>(
      m, "KanayamaTracker", "Kanayama et al. 1990: v = v_r cos e_θ + K_x e_x, r = ω_r + v_r (K_y e_y + K_θ sin e_θ).")
      .def(py::init([](double kx, double ky, double kt) {
             return KanayamaTrackerd({kx, ky, kt});
           }),
           py::arg("kx") = 1.0, py::arg("ky") = 4.0, py::arg("ktheta") = 2.0)
      .def("compute", &baselineCompute<KanayamaTrackerd>, py::arg("position"), py::arg("heading"),
           py::arg("reference_position"), py::arg("reference_velocity"), py::arg("reference_acceleration") = py::none(),
           "(v, r, status) at one instant.")
      .def("__repr__",
           [](const KanayamaTrackerd& t) {
             return "KanayamaTracker(kx=" + fmt(t.gains().kx) + ", ky=" + fmt(t.gains().ky) +
                    ", ktheta=" + fmt(t.gains().ktheta) + ")";
           })
      .def(py::pickle(
          [](const KanayamaTrackerd& t) { return py::make_tuple(t.gains().kx, t.gains().ky, t.gains().ktheta); },
          [](const py::tuple& t) {
            return KanayamaTrackerd({t[0].cast<double>(), t[1].cast<double>(), t[2].cast<double>()});
          }));

  py::class_<SamsonTrackerd>(
      m, "SamsonTracker", "Samson-type law (Ramsete): v = v_r cos e_θ + k e_x, r = ω_r + k e_θ + b v_r sinc(e_θ) e_y.")
      .def(py::init([](double b, double zeta) {
             return SamsonTrackerd({b, zeta});
           }),
           py::arg("b") = 2.0, py::arg("zeta") = 0.7)
      .def("compute", &baselineCompute<SamsonTrackerd>, py::arg("position"), py::arg("heading"),
           py::arg("reference_position"), py::arg("reference_velocity"), py::arg("reference_acceleration") = py::none(),
           "(v, r, status) at one instant.")
      .def("__repr__",
           [](const SamsonTrackerd& t) {
             return "SamsonTracker(b=" + fmt(t.gains().b) + ", zeta=" + fmt(t.gains().zeta) + ")";
           })
      .def(py::pickle([](const SamsonTrackerd& t) { return py::make_tuple(t.gains().b, t.gains().zeta); },
                      [](const py::tuple& t) {
                        return SamsonTrackerd({t[0].cast<double>(), t[1].cast<double>()});
                      }));

  py::class_<OffsetPointTrackerd>(m, "OffsetPointTracker", "Input-output linearisation of the point X + b R e1.")
      .def(py::init([](double b, double k) {
             return OffsetPointTrackerd({b, k});
           }),
           py::arg("offset") = 0.2, py::arg("k") = 1.0)
      .def("compute", &baselineCompute<OffsetPointTrackerd>, py::arg("position"), py::arg("heading"),
           py::arg("reference_position"), py::arg("reference_velocity"), py::arg("reference_acceleration") = py::none(),
           "(v, r, status) at one instant.")
      .def("__repr__",
           [](const OffsetPointTrackerd& t) {
             return "OffsetPointTracker(offset=" + fmt(t.gains().offset) + ", k=" + fmt(t.gains().k) + ")";
           })
      .def(py::pickle([](const OffsetPointTrackerd& t) { return py::make_tuple(t.gains().offset, t.gains().k); },
                      [](const py::tuple& t) {
                        return OffsetPointTrackerd({t[0].cast<double>(), t[1].cast<double>()});
                      }));

  py::class_<DynamicFeedbackLinearizationd>(
      m, "DynamicFeedbackLinearization",
      "Oriolo, De Luca, Vendittelli 2002: a compensator ξ = v makes ë + K_d ė + K_p e = 0.")
      .def(py::init([](double kp, double kd) {
             return DynamicFeedbackLinearizationd({kp, kd});
           }),
           py::arg("kp") = 1.0, py::arg("kd") = 2.0)
      .def(
          "compute",
          [](const DynamicFeedbackLinearizationd& t, const py::handle& x, const py::handle& h, const py::handle& rp,
             const py::handle& rv, const py::handle& ra, double xi) {
            const auto o = t.compute(vec2(x, "position"), heading(h, "heading"), referenceState(rp, rv, ra), xi);
            return py::make_tuple(o.speed, o.yaw_rate, o.xi_rate, o.status);
          },
          py::arg("position"), py::arg("heading"), py::arg("reference_position"), py::arg("reference_velocity"),
          py::arg("reference_acceleration"), py::arg("xi"), "(v, r, ξ̇, status) for compensator state ξ.")
      .def("__repr__",
           [](const DynamicFeedbackLinearizationd& t) {
             return "DynamicFeedbackLinearization(kp=" + fmt(t.gains().kp) + ", kd=" + fmt(t.gains().kd) + ")";
           })
      .def(py::pickle([](const DynamicFeedbackLinearizationd& t) { return py::make_tuple(t.gains().kp, t.gains().kd); },
                      [](const py::tuple& t) {
                        return DynamicFeedbackLinearizationd({t[0].cast<double>(), t[1].cast<double>()});
                      }));
}

}  // namespace unicycle_py
