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
           py::arg_v("direction", Direction::kAny, "Direction.ANY"),
           "(v, r, status) at one instant; BACKWARD tracks the reference in reverse.")
      .def("__repr__",
           [](const KanayamaTrackerd& t) {
             return "KanayamaTracker(kx=" + fmt(t.gains().kx) + ", ky=" + fmt(t.gains().ky) +
                    ", ktheta=" + fmt(t.gains().ktheta) + ")";
           })
      .def(py::pickle(
          [](const KanayamaTrackerd& t) { return py::make_tuple(t.gains().kx, t.gains().ky, t.gains().ktheta); },
          [](const py::tuple& state) {
            const PickledState t(state, "KanayamaTracker", {3});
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
           py::arg_v("direction", Direction::kAny, "Direction.ANY"),
           "(v, r, status) at one instant; BACKWARD tracks the reference in reverse.")
      .def("__repr__",
           [](const SamsonTrackerd& t) {
             return "SamsonTracker(b=" + fmt(t.gains().b) + ", zeta=" + fmt(t.gains().zeta) + ")";
           })
      .def(py::pickle([](const SamsonTrackerd& t) { return py::make_tuple(t.gains().b, t.gains().zeta); },
                      [](const py::tuple& state) {
                        const PickledState t(state, "SamsonTracker", {2});
                        return SamsonTrackerd({t[0].cast<double>(), t[1].cast<double>()});
                      }));

  py::class_<OffsetPointTrackerd>(m, "OffsetPointTracker", "Input-output linearisation of the point X + b R e1.")
      .def(py::init([](double b, double k) {
             return OffsetPointTrackerd({b, k});
           }),
           py::arg("offset") = 0.2, py::arg("k") = 1.0)
      .def("compute", &baselineCompute<OffsetPointTrackerd>, py::arg("position"), py::arg("heading"),
           py::arg("reference_position"), py::arg("reference_velocity"), py::arg("reference_acceleration") = py::none(),
           py::arg_v("direction", Direction::kAny, "Direction.ANY"),
           "(v, r, status) at one instant; BACKWARD tracks the reference in reverse.")
      .def("__repr__",
           [](const OffsetPointTrackerd& t) {
             return "OffsetPointTracker(offset=" + fmt(t.gains().offset) + ", k=" + fmt(t.gains().k) + ")";
           })
      .def(py::pickle([](const OffsetPointTrackerd& t) { return py::make_tuple(t.gains().offset, t.gains().k); },
                      [](const py::tuple& state) {
                        const PickledState t(state, "OffsetPointTracker", {2});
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
                      [](const py::tuple& state) {
                        const PickledState t(state, "DynamicFeedbackLinearization", {2});
                        return DynamicFeedbackLinearizationd({t[0].cast<double>(), t[1].cast<double>()});
                      }));

  py::class_<LtvUnicycleTrackerd>(m, "LtvUnicycleTracker",
                                  "WPILib's LTV unicycle controller: an LQR of the error linearised at the reference "
                                  "speed, Bryson costs, a gain table over speed.")
      .def(py::init([](const py::handle& tolerance, const py::handle& effort, double max_speed, double period) {
             LtvUnicycleTrackerd::Gains g;
             const auto q = vec1(tolerance, "tolerance");
             if (q.size() != 3) throw py::value_error("tolerance must hold 3 values (e_x, e_y, e_θ)");
             g.tolerance = Eigen::Vector3d(q[0], q[1], q[2]);
             g.effort = vec2(effort, "effort");
             g.max_speed = max_speed;
             return LtvUnicycleTrackerd(g, period);
           }),
           py::arg("tolerance") = py::make_tuple(0.0625, 0.125, 2.0), py::arg("effort") = py::make_tuple(1.0, 2.0),
           py::arg("max_speed") = 3.0, py::arg("period") = 0.02)
      .def_property_readonly("tolerance",
                             [](const LtvUnicycleTrackerd& t) { return Eigen::Vector3d(t.gains().tolerance); })
      .def_property_readonly("effort", [](const LtvUnicycleTrackerd& t) { return toArray(t.gains().effort); })
      .def_property_readonly("max_speed", [](const LtvUnicycleTrackerd& t) { return t.gains().max_speed; })
      .def_property_readonly("period", &LtvUnicycleTrackerd::period)
      .def("gain", &LtvUnicycleTrackerd::gain, py::arg("speed"), "K(v_r) from the table, linear between its nodes.")
      .def(
          "solve_gain",
          [](const LtvUnicycleTrackerd& t, double speed) {
            return LtvUnicycleTrackerd::solveGain(speed, t.gains(), t.period());
          },
          py::arg("speed"), "K(v_r) solved directly.")
      .def("compute", &baselineCompute<LtvUnicycleTrackerd>, py::arg("position"), py::arg("heading"),
           py::arg("reference_position"), py::arg("reference_velocity"), py::arg("reference_acceleration") = py::none(),
           py::arg_v("direction", Direction::kAny, "Direction.ANY"),
           "(v, r, status) at one instant; BACKWARD tracks the reference in reverse.")
      .def("__repr__",
           [](const LtvUnicycleTrackerd& t) {
             const auto& q = t.gains().tolerance;
             return "LtvUnicycleTracker(tolerance=[" + fmt(q(0)) + ", " + fmt(q(1)) + ", " + fmt(q(2)) +
                    "], effort=" + fmt(t.gains().effort) + ", period=" + fmt(t.period()) + ")";
           })
      .def(py::pickle(
          [](const LtvUnicycleTrackerd& t) {
            return py::make_tuple(Eigen::Vector3d(t.gains().tolerance), Vec2(t.gains().effort), t.gains().max_speed,
                                  t.period());
          },
          [](const py::tuple& state) {
            const PickledState t(state, "LtvUnicycleTracker", {4});
            LtvUnicycleTrackerd::Gains g;
            g.tolerance = t[0].cast<Eigen::Vector3d>();
            g.effort = t[1].cast<Vec2>();
            g.max_speed = t[2].cast<double>();
            return LtvUnicycleTrackerd(g, t[3].cast<double>());
          }));

  m.def(
      "solve_dare",
      [](const Eigen::Matrix3d& a, const Eigen::Matrix<double, 3, 2>& b, const Eigen::Matrix3d& q,
         const Eigen::Matrix2d& r) { return solveDare<double, 3, 2>(a, b, q, r); },
      py::arg("a"), py::arg("b"), py::arg("q"), py::arg("r"),
      "The stabilising solution P of P = AᵀPA − AᵀPB(R + BᵀPB)⁻¹BᵀPA + Q for 3 states and 2 inputs "
      "(the LTV baseline's size), by the structure-preserving doubling algorithm.");
}

}  // namespace unicycle_py
