// unicycle._core: The I&I estimators (estimator.hpp).
#include "bindings.hpp"

namespace unicycle_py {

py::tuple extendedState(const SampledExtendedEstimatord::Snapshot& s) {
  return py::make_tuple(Eigen::Vector4d(s.xi), Eigen::Matrix<double, 4, 2>(s.omega), s.body_slip, s.yaw_bias,
                        s.slip_output, Eigen::Matrix2d(s.slip_regressor), s.yaw_output, s.yaw_regressor, s.position,
                        s.heading, s.yaw_scale, s.yaw_scale_regressor, s.actuator_lag, Eigen::Vector4d(s.omega_lag),
                        s.lag_regressor, s.last_speed, s.last_yaw_rate, s.yaw_lag_regressor);
}
SampledExtendedEstimatord::Snapshot extendedStateFrom(const py::handle& state) {
  const PickledState t(state.cast<py::tuple>(), "extended estimator", {10, 12, 16, 18});
  SampledExtendedEstimatord::Snapshot s;
  s.xi = t[0].cast<Eigen::Vector4d>();
  s.omega = t[1].cast<Eigen::Matrix<double, 4, 2>>();
  s.body_slip = t[2].cast<Vec2>();
  s.yaw_bias = t[3].cast<Vec2>();
  s.slip_output = t[4].cast<Vec2>();
  s.slip_regressor = t[5].cast<Eigen::Matrix2d>();
  s.yaw_output = t[6].cast<double>();
  s.yaw_regressor = t[7].cast<Vec2>();
  s.position = t[8].cast<Vec2>();
  s.heading = t[9].cast<SO2d>();
  if (t.has(12)) {
    s.yaw_scale = t[10].cast<double>();
    s.yaw_scale_regressor = t[11].cast<double>();
  }
  if (t.has(16)) {
    s.actuator_lag = t[12].cast<double>();
    s.omega_lag = t[13].cast<Eigen::Vector4d>();
    s.lag_regressor = t[14].cast<Vec2>();
    s.last_speed = t[15].cast<double>();
  }
  if (t.has(18)) {
    s.last_yaw_rate = t[16].cast<double>();
    s.yaw_lag_regressor = t[17].cast<double>();
  }
  return s;
}

void bindEstimator(py::module_& m) {
  py::class_<EstimatorGainsd>(m, "EstimatorGains", "Γ1, Γ2: symmetric positive definite 2x2 (a scalar s means s·I).")
      .def(py::init([](const py::handle& gamma1, const py::handle& gamma2) {
             EstimatorGainsd g;
             g.gamma1 = mat2(gamma1, "gamma1");
             g.gamma2 = mat2(gamma2, "gamma2");
             detail::require(g.validate());
             return g;
           }),
           py::arg("gamma1") = 0.5, py::arg("gamma2") = 0.0625)
      .def_static("paper", &EstimatorGainsd::paper, "Γ1 = 0.5 I, Γ2 = 0.0625 I.")
      .def_static("robot", &EstimatorGainsd::robot,
                  "The Controller's default: Γ1 = (√2/4) I, Γ2 = 0.0625 I (the paper's natural frequency at "
                  "damping 1/√2: less of the position's noise in the estimate).")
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
            e.reset(vec2(x, "position"), vec2OrZero(prior, "disturbance_prior"), vec2OrZero(rate, "rate_prior"));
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
                      [](const py::tuple& state) {
                        const PickledState t(state, "IIEstimator", {2});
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
            e.reset(vec2(x, "position"), heading(h, "heading"), vec2OrZero(prior, "disturbance_prior"),
                    vec2OrZero(rate, "rate_prior"));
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
          [](const py::tuple& state) {
            const PickledState t(state, "SampledIIEstimator", {5});
            SampledIIEstimatord e(t[0].cast<EstimatorGainsd>(), t[1].cast<double>());
            e.restore({t[2].cast<Eigen::Vector4d>(), t[3].cast<Vec2>(), t[4].cast<SO2d>()});
            return e;
          }));

  py::class_<EstimatorModeld>(
      m, "EstimatorModel",
      "Which disturbances the Controller estimates: the paper's drift alone by default, a "
      "body-frame slip ‖v‖ R c, a yaw-rate bias b0 + b1 v and a yaw-rate scale s (θ̇ = (1 + s) r + b0 "
      "+ b1 v) beyond it, or nothing.")
      .def(py::init([](bool drift, bool body_slip, bool yaw_bias, double body_slip_gain, double body_slip_speed,
                       double max_body_slip, double yaw_bias_gain, double yaw_bias_speed, double filter_time,
                       bool yaw_scale, double yaw_scale_rate, double max_yaw_scale, bool actuator_lag,
                       double max_actuator_lag, double actuator_lag_weight, bool speed_scale, bool yaw_lag,
                       double yaw_lag_acceleration, double lag_evidence) {
             EstimatorModeld m;
             m.drift = drift;
             m.body_slip = body_slip;
             m.yaw_bias = yaw_bias;
             m.body_slip_gain = body_slip_gain;
             m.body_slip_speed = body_slip_speed;
             m.max_body_slip = max_body_slip;
             m.yaw_bias_gain = yaw_bias_gain;
             m.yaw_bias_speed = yaw_bias_speed;
             m.filter_time = filter_time;
             m.yaw_scale = yaw_scale;
             m.yaw_scale_rate = yaw_scale_rate;
             m.max_yaw_scale = max_yaw_scale;
             m.actuator_lag = actuator_lag;
             m.max_actuator_lag = max_actuator_lag;
             m.actuator_lag_weight = actuator_lag_weight;
             m.speed_scale = speed_scale;
             m.yaw_lag = yaw_lag;
             m.yaw_lag_acceleration = yaw_lag_acceleration;
             m.lag_evidence = lag_evidence;
             detail::require(m.validate());
             return m;
           }),
           py::arg("drift") = EstimatorModeld{}.drift, py::arg("body_slip") = EstimatorModeld{}.body_slip,
           py::arg("yaw_bias") = EstimatorModeld{}.yaw_bias,
           py::arg("body_slip_gain") = EstimatorModeld{}.body_slip_gain,
           py::arg("body_slip_speed") = EstimatorModeld{}.body_slip_speed,
           py::arg("max_body_slip") = EstimatorModeld{}.max_body_slip,
           py::arg("yaw_bias_gain") = EstimatorModeld{}.yaw_bias_gain,
           py::arg("yaw_bias_speed") = EstimatorModeld{}.yaw_bias_speed,
           py::arg("filter_time") = EstimatorModeld{}.filter_time, py::arg("yaw_scale") = EstimatorModeld{}.yaw_scale,
           py::arg("yaw_scale_rate") = EstimatorModeld{}.yaw_scale_rate,
           py::arg("max_yaw_scale") = EstimatorModeld{}.max_yaw_scale,
           py::arg("actuator_lag") = EstimatorModeld{}.actuator_lag,
           py::arg("max_actuator_lag") = EstimatorModeld{}.max_actuator_lag,
           py::arg("actuator_lag_weight") = EstimatorModeld{}.actuator_lag_weight,
           py::arg("speed_scale") = EstimatorModeld{}.speed_scale, py::arg("yaw_lag") = EstimatorModeld{}.yaw_lag,
           py::arg("yaw_lag_acceleration") = EstimatorModeld{}.yaw_lag_acceleration,
           py::arg("lag_evidence") = EstimatorModeld{}.lag_evidence)
      .def_static("paper", &EstimatorModeld::paper, "The paper's drift estimator alone.")
      .def_static("extended", &EstimatorModeld::extended,
                  "Drift, body slip, yaw bias and yaw scale (robot() adds the wheels' lag).")
      .def_static("robot", &EstimatorModeld::robot,
                  "extended() with the wheels' lag, learned from the heading's rate and, once that has shown it, "
                  "from the translation too (yaw_lag, actuator_lag): the Controller's default.")
      .def_static("off", &EstimatorModeld::off, "No estimate: the law sees δ̂ = 0.")
      .def_property_readonly("beyond_paper", &EstimatorModeld::beyondPaper)
      .def_property("drift", fieldGetter(&EstimatorModeld::drift), validatedSetter(&EstimatorModeld::drift))
      .def_property("body_slip", fieldGetter(&EstimatorModeld::body_slip), validatedSetter(&EstimatorModeld::body_slip))
      .def_property("yaw_bias", fieldGetter(&EstimatorModeld::yaw_bias), validatedSetter(&EstimatorModeld::yaw_bias))
      .def_property("yaw_scale", fieldGetter(&EstimatorModeld::yaw_scale), validatedSetter(&EstimatorModeld::yaw_scale))
      .def_property("yaw_scale_rate", fieldGetter(&EstimatorModeld::yaw_scale_rate),
                    validatedSetter(&EstimatorModeld::yaw_scale_rate))
      .def_property("max_yaw_scale", fieldGetter(&EstimatorModeld::max_yaw_scale),
                    validatedSetter(&EstimatorModeld::max_yaw_scale))
      .def_property("actuator_lag", fieldGetter(&EstimatorModeld::actuator_lag),
                    validatedSetter(&EstimatorModeld::actuator_lag),
                    "The drive's lag τ (v_a = v − τ v̇) learned from the translation; with yaw_lag, once τ̂ ≥ "
                    "lag_evidence.")
      .def_property("yaw_lag", fieldGetter(&EstimatorModeld::yaw_lag), validatedSetter(&EstimatorModeld::yaw_lag),
                    "The drive's lag τ learned from the heading's rate (θ̇ = (1 + s) r + b0 + b1 v − τ ṙ).")
      .def_property("yaw_lag_acceleration", fieldGetter(&EstimatorModeld::yaw_lag_acceleration),
                    validatedSetter(&EstimatorModeld::yaw_lag_acceleration),
                    "ṙ_s [rad/s²]: the yaw acceleration that scales yaw_lag's τ against the bias.")
      .def_property("lag_evidence", fieldGetter(&EstimatorModeld::lag_evidence),
                    validatedSetter(&EstimatorModeld::lag_evidence),
                    "With yaw_lag and actuator_lag: the τ̂ [s] from which the translation learns τ too.")
      .def_property("speed_scale", fieldGetter(&EstimatorModeld::speed_scale),
                    validatedSetter(&EstimatorModeld::speed_scale),
                    "The forward slip as a speed scale k v R e1 (signed with v) in place of c_x ‖v‖ R e1.")
      .def_property("max_actuator_lag", fieldGetter(&EstimatorModeld::max_actuator_lag),
                    validatedSetter(&EstimatorModeld::max_actuator_lag))
      .def_property("actuator_lag_weight", fieldGetter(&EstimatorModeld::actuator_lag_weight),
                    validatedSetter(&EstimatorModeld::actuator_lag_weight))
      .def_property("body_slip_gain", fieldGetter(&EstimatorModeld::body_slip_gain),
                    validatedSetter(&EstimatorModeld::body_slip_gain))
      .def_property("body_slip_speed", fieldGetter(&EstimatorModeld::body_slip_speed),
                    validatedSetter(&EstimatorModeld::body_slip_speed))
      .def_property("max_body_slip", fieldGetter(&EstimatorModeld::max_body_slip),
                    validatedSetter(&EstimatorModeld::max_body_slip))
      .def_property("yaw_bias_gain", fieldGetter(&EstimatorModeld::yaw_bias_gain),
                    validatedSetter(&EstimatorModeld::yaw_bias_gain))
      .def_property("yaw_bias_speed", fieldGetter(&EstimatorModeld::yaw_bias_speed),
                    validatedSetter(&EstimatorModeld::yaw_bias_speed))
      .def_property("filter_time", fieldGetter(&EstimatorModeld::filter_time),
                    validatedSetter(&EstimatorModeld::filter_time))
      .def("__repr__",
           [](const EstimatorModeld& m) {
             auto flag = [](bool b) { return std::string(b ? "True" : "False"); };
             return "EstimatorModel(drift=" + flag(m.drift) + ", body_slip=" + flag(m.body_slip) +
                    ", yaw_bias=" + flag(m.yaw_bias) + ", yaw_scale=" + flag(m.yaw_scale) +
                    ", actuator_lag=" + flag(m.actuator_lag) + ", yaw_lag=" + flag(m.yaw_lag) +
                    ", speed_scale=" + flag(m.speed_scale) + ")";
           })
      // the yaw scale's three fields, then the actuator lag's three, the speed scale, then the
      // yaw lag's three came last: a model pickled without them loads with them off
      .def(fieldPickleSince<9>(
          &EstimatorModeld::drift, &EstimatorModeld::body_slip, &EstimatorModeld::yaw_bias,
          &EstimatorModeld::body_slip_gain, &EstimatorModeld::body_slip_speed, &EstimatorModeld::max_body_slip,
          &EstimatorModeld::yaw_bias_gain, &EstimatorModeld::yaw_bias_speed, &EstimatorModeld::filter_time,
          &EstimatorModeld::yaw_scale, &EstimatorModeld::yaw_scale_rate, &EstimatorModeld::max_yaw_scale,
          &EstimatorModeld::actuator_lag, &EstimatorModeld::max_actuator_lag, &EstimatorModeld::actuator_lag_weight,
          &EstimatorModeld::speed_scale, &EstimatorModeld::yaw_lag, &EstimatorModeld::yaw_lag_acceleration,
          &EstimatorModeld::lag_evidence));

  py::class_<DisturbanceEstimated>(m, "DisturbanceEstimate",
                                   "δ̂ = δ̂_w + ‖v‖ R ĉ + k̂ v R e1 and θ̇ = (1 + ŝ) r + b̂0 + b̂1 v: what the estimator "
                                   "knows.")
      .def(py::init([](const py::handle& drift, const py::handle& drift_rate, const py::handle& body_slip,
                       double yaw_bias, double yaw_bias_per_speed, double yaw_scale, double actuator_lag,
                       double speed_scale) {
             DisturbanceEstimated e;
             e.drift = vec2(drift, "drift");
             e.drift_rate = vec2(drift_rate, "drift_rate");
             e.body_slip = vec2(body_slip, "body_slip");
             detail::requireFinite("yaw_bias", yaw_bias);
             detail::requireFinite("yaw_bias_per_speed", yaw_bias_per_speed);
             e.yaw_bias = yaw_bias;
             e.yaw_bias_per_speed = yaw_bias_per_speed;
             detail::requireInRange("yaw_scale", yaw_scale, -DisturbanceEstimated::kMaxYawScale,
                                    DisturbanceEstimated::kMaxYawScale);
             e.yaw_scale = yaw_scale;
             detail::requireInRange("actuator_lag", actuator_lag, 0, DisturbanceEstimated::kMaxActuatorLag, "s");
             e.actuator_lag = actuator_lag;
             detail::requireInRange("speed_scale", speed_scale, -DisturbanceEstimated::kMaxSpeedScale,
                                    DisturbanceEstimated::kMaxSpeedScale);
             e.speed_scale = speed_scale;
             return e;
           }),
           py::arg("drift") = py::make_tuple(0.0, 0.0), py::arg("drift_rate") = py::make_tuple(0.0, 0.0),
           py::arg("body_slip") = py::make_tuple(0.0, 0.0), py::arg("yaw_bias") = 0.0,
           py::arg("yaw_bias_per_speed") = 0.0, py::arg("yaw_scale") = 0.0, py::arg("actuator_lag") = 0.0,
           py::arg("speed_scale") = 0.0)
      .def_property_readonly("drift", [](const DisturbanceEstimated& e) { return toArray(e.drift); })
      .def_property_readonly("drift_rate", [](const DisturbanceEstimated& e) { return toArray(e.drift_rate); })
      .def_property_readonly("body_slip", [](const DisturbanceEstimated& e) { return toArray(e.body_slip); })
      .def_readonly("yaw_bias", &DisturbanceEstimated::yaw_bias)
      .def_readonly("yaw_bias_per_speed", &DisturbanceEstimated::yaw_bias_per_speed)
      .def_readonly("yaw_scale", &DisturbanceEstimated::yaw_scale)
      .def_readonly("actuator_lag", &DisturbanceEstimated::actuator_lag)
      .def_readonly("speed_scale", &DisturbanceEstimated::speed_scale)
      .def("turn_rate", &DisturbanceEstimated::turnRate, py::arg("speed"), py::arg("yaw_rate"),
           "The heading's rate under the command (v, r): (1 + ŝ) r + b̂0 + b̂1 v.")
      .def("yaw_rate_for", &DisturbanceEstimated::yawRateFor, py::arg("speed"), py::arg("rate"),
           "The command r that turns the heading at `rate` at speed v.")
      .def(
          "at",
          [](const DisturbanceEstimated& e, double v, const py::handle& h) {
            return toArray(e.at(v, heading(h, "heading")));
          },
          py::arg("speed"), py::arg("heading"), "δ̂ at forward speed v and heading R.")
      .def("__repr__",
           [](const DisturbanceEstimated& e) {
             return "DisturbanceEstimate(drift=" + fmt(e.drift) + ", body_slip=" + fmt(e.body_slip) +
                    ", yaw_bias=" + fmt(e.yaw_bias) + ", yaw_bias_per_speed=" + fmt(e.yaw_bias_per_speed) +
                    ", yaw_scale=" + fmt(e.yaw_scale) + ", actuator_lag=" + fmt(e.actuator_lag) +
                    ", speed_scale=" + fmt(e.speed_scale) + ")";
           })
      .def(fieldPickleSince<5>(&DisturbanceEstimated::drift, &DisturbanceEstimated::drift_rate,
                               &DisturbanceEstimated::body_slip, &DisturbanceEstimated::yaw_bias,
                               &DisturbanceEstimated::yaw_bias_per_speed, &DisturbanceEstimated::yaw_scale,
                               &DisturbanceEstimated::actuator_lag, &DisturbanceEstimated::speed_scale));

  using Extended = SampledExtendedEstimatord;
  py::class_<Extended>(m, "SampledExtendedEstimator",
                       "World drift (the paper's I&I), body-frame slip and yaw bias from the sampled poses.")
      .def(py::init<const EstimatorGainsd&, const EstimatorModeld&, double>(), py::arg("gains"), py::arg("model"),
           py::arg("period"))
      .def_property_readonly("model", &Extended::model)
      .def(
          "reset",
          [](Extended& e, const py::handle& x, const py::handle& h, const py::handle& prior, const py::handle& rate) {
            e.reset(vec2(x, "position"), heading(h, "heading"), vec2OrZero(prior, "disturbance_prior"),
                    vec2OrZero(rate, "rate_prior"));
          },
          py::arg("position"), py::arg("heading"), py::arg("disturbance_prior") = py::none(),
          py::arg("rate_prior") = py::none())
      .def(
          "update",
          [](Extended& e, const py::handle& x, const py::handle& h, double v, double r, bool hold) {
            const Vec2 position = vec2(x, "position");
            const SO2d measured = heading(h, "heading");
            detail::requireFinite("speed", v);
            detail::requireFinite("yaw_rate", r);
            Extended::Snapshot next;
            const Status status = e.propose(position, measured, v, r, hold, next);
            if (status == Status::kOk) e.accept(next);
            return status;
          },
          py::arg("position"), py::arg("heading"), py::arg("speed"), py::arg("yaw_rate"), py::arg("hold") = false,
          "New measured pose and the (v, r) held over the period that just ended; hold keeps the estimates.")
      .def_property_readonly("estimate", [](const Extended& e) { return e.estimate(); })
      .def("__repr__",
           [](const Extended& e) { return "SampledExtendedEstimator(" + fmt(e.estimate().body_slip) + ")"; })
      .def(py::pickle(
          [](const Extended& e) {
            return py::make_tuple(e.driftObserver().gains(), e.model(), e.driftObserver().period(),
                                  extendedState(e.snapshot()));
          },
          [](const py::tuple& state) {
            const PickledState t(state, "SampledExtendedEstimator", {4});
            Extended e(t[0].cast<EstimatorGainsd>(), t[1].cast<EstimatorModeld>(), t[2].cast<double>());
            e.restore(extendedStateFrom(t[3]));
            return e;
          }));
}

}  // namespace unicycle_py
