// unicycle._core: The I&I estimators (estimator.hpp).
#include "bindings.hpp"

namespace unicycle_py {

void bindEstimator(py::module_& m) {
  py::class_<EstimatorGainsd>(m, "EstimatorGains", "Γ1, Γ2: symmetric positive definite 2x2 (a scalar s means s·I).")
      .def(py::init([](const py::handle& gamma1, const py::handle& gamma2) {
             EstimatorGainsd g;
             g.gamma1 = mat2(gamma1, "gamma1");
             g.gamma2 = mat2(gamma2, "gamma2");
             g.validate();
             return g;
           }),
           py::arg("gamma1") = 0.5, py::arg("gamma2") = 0.0625)
      .def_static("paper", &EstimatorGainsd::paper, "Γ1 = 0.5 I, Γ2 = 0.0625 I.")
      .def_property(
          "gamma1", [](const EstimatorGainsd& g) { return g.gamma1; },
          validatedSetterWith<EstimatorGainsd>(
              [](EstimatorGainsd& g, const py::handle& v) { g.gamma1 = mat2(v, "gamma1"); }))
      .def_property(
          "gamma2", [](const EstimatorGainsd& g) { return g.gamma2; },
          validatedSetterWith<EstimatorGainsd>(
              [](EstimatorGainsd& g, const py::handle& v) { g.gamma2 = mat2(v, "gamma2"); }))
      .def("error_matrix", &EstimatorGainsd::errorMatrix, "A_Z = [[−Γ1, I], [−Γ2, 0]].")
      .def(
          "poles", [](const EstimatorGainsd& g) { return polesList(g.poles()); }, "Eigenvalues of A_Z.")
      .def("__repr__",
           [](const EstimatorGainsd& g) {
             return "EstimatorGains(gamma1=" + fmt(g.gamma1) + ", gamma2=" + fmt(g.gamma2) + ")";
           })
      .def(fieldPickle(&EstimatorGainsd::gamma1, &EstimatorGainsd::gamma2));

  py::class_<IIEstimatord>(m, "IIEstimator", "Continuous-time I&I estimator (eqs. 5–7), state η = (η1, η2).")
      .def(py::init<const EstimatorGainsd&>(), py::arg_v("gains", EstimatorGainsd::paper(), "EstimatorGains.paper()"))
      .def_property_readonly("gains", &IIEstimatord::gains)
      .def(
          "reset",
          [](IIEstimatord& e, const py::handle& x, const py::handle& prior, const py::handle& rate) {
            e.reset(vec2(x, "position"), prior.is_none() ? Vec2::Zero() : vec2(prior, "disturbance_prior"),
                    rate.is_none() ? Vec2::Zero() : vec2(rate, "rate_prior"));
          },
          py::arg("position"), py::arg("disturbance_prior") = py::none(), py::arg("rate_prior") = py::none())
      .def_property(
          "state", [](const IIEstimatord& e) { return Eigen::Vector4d(e.state()); },
          [](IIEstimatord& e, const Eigen::Vector4d& eta) { e.setState(eta); }, "η = (η1, η2).")
      .def(
          "disturbance",
          [](const IIEstimatord& e, const py::handle& x) { return toArray(e.disturbance(vec2(x, "position"))); },
          py::arg("position"), "δ̂ = η1 + Γ1 X.")
      .def(
          "disturbance_rate",
          [](const IIEstimatord& e, const py::handle& x) { return toArray(e.disturbanceRate(vec2(x, "position"))); },
          py::arg("position"), "δ̂' = η2 + Γ2 X.")
      .def(
          "derivative",
          [](const IIEstimatord& e, const py::handle& x, const py::handle& vel) {
            return Eigen::Vector4d(e.derivative(vec2(x, "position"), vec2(vel, "commanded_velocity")));
          },
          py::arg("position"), py::arg("commanded_velocity"), "η̇ for the applied v R e1 (eq. 6).")
      .def("__repr__",
           [](const IIEstimatord& e) {
             return "IIEstimator(gamma1=" + fmt(e.gains().gamma1) + ", gamma2=" + fmt(e.gains().gamma2) + ")";
           })
      .def(py::pickle([](const IIEstimatord& e) { return py::make_tuple(e.gains(), Eigen::Vector4d(e.state())); },
                      [](const py::tuple& t) {
                        IIEstimatord e(t[0].cast<EstimatorGainsd>());
                        e.setState(t[1].cast<Eigen::Vector4d>());
                        return e;
                      }));

  py::class_<SampledIIEstimatord>(m, "SampledIIEstimator",
                                  "Sampled-data I&I estimator: exact over each period of a zero-order-hold command.")
      .def(py::init<const EstimatorGainsd&, double>(), py::arg("gains"), py::arg("period"))
      .def_property_readonly("period", &SampledIIEstimatord::period)
      .def_property_readonly("gains", &SampledIIEstimatord::gains)
      .def("transition", &SampledIIEstimatord::transition, "Φ = exp(A_Z h).")
      .def("discrete_poles", [](const SampledIIEstimatord& e) { return polesList(e.discretePoles()); })
      .def(
          "reset",
          [](SampledIIEstimatord& e, const py::handle& x, const py::handle& h, const py::handle& prior,
             const py::handle& rate) {
            e.reset(vec2(x, "position"), heading(h, "heading"),
                    prior.is_none() ? Vec2::Zero() : vec2(prior, "disturbance_prior"),
                    rate.is_none() ? Vec2::Zero() : vec2(rate, "rate_prior"));
          },
          py::arg("position"), py::arg("heading"), py::arg("disturbance_prior") = py::none(),
          py::arg("rate_prior") = py::none())
      .def(
          "update",
          [](SampledIIEstimatord& e, const py::handle& x, const py::handle& h, double v, double r) {
            return e.update(vec2(x, "position"), heading(h, "heading"), v, r);
          },
          py::arg("position"), py::arg("heading"), py::arg("speed"), py::arg("yaw_rate"),
          "New measured pose and the (v, r) held over the period that just ended.")
      .def("disturbance", [](const SampledIIEstimatord& e) { return toArray(e.disturbance()); })
      .def("disturbance_rate", [](const SampledIIEstimatord& e) { return toArray(e.disturbanceRate()); })
      .def_property_readonly("estimate", [](const SampledIIEstimatord& e) { return Eigen::Vector4d(e.estimate()); })
      .def_property_readonly("eta", [](const SampledIIEstimatord& e) { return Eigen::Vector4d(e.eta()); })
      .def("__repr__",
           [](const SampledIIEstimatord& e) {
             return "SampledIIEstimator(period=" + fmt(e.period()) + ", disturbance=" + fmt(e.disturbance()) + ")";
           })
      .def(py::pickle(
          [](const SampledIIEstimatord& e) {
            const auto s = e.snapshot();
            return py::make_tuple(e.gains(), e.period(), Eigen::Vector4d(s.estimate), s.position, s.heading);
          },
          [](const py::tuple& t) {
            SampledIIEstimatord e(t[0].cast<EstimatorGainsd>(), t[1].cast<double>());
            e.restore({t[2].cast<Eigen::Vector4d>(), t[3].cast<Vec2>(), t[4].cast<SO2d>()});
            return e;
          }));
}

}  // namespace unicycle_py
