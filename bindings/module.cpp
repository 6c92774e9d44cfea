// unicycle._core: a thin pybind11 layer over the double instantiation of the library.
// Every loop over time runs in C++; inputs are validated here only for shape and dtype, and
// the library itself validates values.

#include "convert.hpp"

using namespace unicycle_py;

PYBIND11_MODULE(_core, m) {
  m.doc() = "Geometric trajectory tracking on SO(2) with I&I disturbance rejection (compiled core).";
  m.attr("__version__") = UNICYCLE_VERSION_INFO;

  // The library's own error type, a ValueError in Python: a caller catches it by name, and a
  // bug anywhere else still shows its traceback.
  py::register_exception<InvalidArgument>(m, "InvalidArgument", PyExc_ValueError);
  m.attr("InvalidArgument").attr("__doc__") =
      "A value outside its documented bounds; the message names the argument and the bound.";
  static PyObject* invalid_argument = m.attr("InvalidArgument").ptr();  // the module keeps it alive
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InvalidArgument& e) {
      PyErr_SetString(invalid_argument, e.what());
    } catch (const std::invalid_argument& e) {
      PyErr_SetString(invalid_argument, e.what());
    } catch (const std::length_error& e) {
      PyErr_SetString(PyExc_MemoryError, (std::string("the result is too large to hold in memory (") + e.what() +
                                          "); shorten the run or record less").c_str());
    } catch (const std::bad_alloc&) {
      PyErr_SetString(PyExc_MemoryError, "the result is too large to hold in memory; shorten the run or record less");
    }
  });

  py::enum_<Status>(m, "Status", "Outcome of a per-step call.")
      .value("OK", Status::kOk)
      .value("DEGENERATE_REFERENCE", Status::kDegenerateReference)
      .value("NON_FINITE_INPUT", Status::kNonFiniteInput)
      .value("INVALID_HEADING", Status::kInvalidHeading)
      .value("STOPPED", Status::kStopped)
      .value("OUT_OF_RANGE", Status::kOutOfRange)
      .value("TIME_NOT_INCREASING", Status::kTimeNotIncreasing);
  py::enum_<Side>(m, "Side", "One-sided limit at a breakpoint: LEFT takes (a, t], RIGHT takes [t, b).")
      .value("LEFT", Side::kLeft)
      .value("RIGHT", Side::kRight);
  py::enum_<AfterEnd>(m, "AfterEnd", "What a piecewise reference does after its last segment.")
      .value("EXTRAPOLATE", AfterEnd::kExtrapolate)
      .value("HOLD", AfterEnd::kHold);
  py::enum_<DisturbanceKind>(m, "DisturbanceKind")
      .value("NONE", DisturbanceKind::kNone)
      .value("CONSTANT", DisturbanceKind::kConstant)
      .value("SPEED_PROPORTIONAL_SLIP", DisturbanceKind::kSpeedProportionalSlip)
      .value("ROTATING_DRIFT", DisturbanceKind::kRotatingDrift);
  py::enum_<HeadingMode>(m, "HeadingMode",
                         "BIDIRECTIONAL: the paper's law (θ̃ = 0 and π stable). FORWARD_ONLY: never v < 0, θ̃ = 0 the only stable heading.")
      .value("BIDIRECTIONAL", HeadingMode::kBidirectional)
      .value("FORWARD_ONLY", HeadingMode::kForwardOnly);

  // --- SO(2) -------------------------------------------------------------------------------
  py::class_<SO2d>(m, "SO2", "A planar rotation, stored as (cos θ, sin θ). R e1 is the forward direction.")
      .def(py::init([](double angle) {
             detail::requireFinite("angle", angle);
             return SO2d(angle);
           }),
           py::arg("angle") = 0.0, "exp(hat(angle)).")
      .def_static("from_cos_sin", &SO2d::fromCosSin, py::arg("cos"), py::arg("sin"),
                  "From (cos θ, sin θ), scaled onto the unit circle.")
      .def_static("from_matrix", [](const py::handle& matrix, double tolerance) {
                    return SO2d::fromMatrix(mat2(matrix, "matrix"), tolerance);
                  }, py::arg("matrix"), py::arg("tolerance") = defaultTolerance<double>(),
                  "From a rotation matrix: max|MᵀM − I| ≤ tolerance and det > 0, else ValueError.")
      .def_static("exp", [](double w) { detail::requireFinite("angle", w); return SO2d::exp(w); }, py::arg("angle"))
      .def_static("hat", &SO2d::hat, py::arg("w"), "hat(w) = [[0, -w], [w, 0]].")
      .def_static("vee", [](const py::handle& m) { return SO2d::vee(mat2(m, "matrix")); }, py::arg("matrix"),
                  "vee(M) = (M10 − M01)/2.")
      .def("log", &SO2d::log, "The angle, in (−π, π].")
      .def("angle", &SO2d::angle, "The angle, in (−π, π].")
      .def("matrix", &SO2d::matrix)
      .def("inverse", &SO2d::inverse)
      .def_property_readonly("cos", &SO2d::cos)
      .def_property_readonly("sin", &SO2d::sin)
      .def("forward", [](const SO2d& r) { return toArray(r.forward()); }, "R e1.")
      .def("left", [](const SO2d& r) { return toArray(r.left()); }, "R e2.")
      .def("act", [](const SO2d& r, const py::handle& x) { return toArray(r * vec2(x, "vector")); }, py::arg("vector"))
      .def("plus", &SO2d::plus, py::arg("angle"), "R exp(hat(angle)).")
      .def("minus", &SO2d::minus, py::arg("other"), "log(other⁻¹ R), in (−π, π].")
      .def("normalize", [](SO2d r) { return r.normalize(); }, "A copy rescaled to unit norm.")
      .def("norm_error", &SO2d::normError)
      .def("is_approx", &SO2d::isApprox, py::arg("other"), py::arg("tolerance") = defaultTolerance<double>())
      .def("__mul__", [](const SO2d& a, const SO2d& b) { return a * b; }, py::is_operator())
      .def("__mul__", [](const SO2d& a, const py::array& x) { return toArray(a * vec2(x, "vector")); }, py::is_operator())
      .def("__repr__", [](const SO2d& r) { return "SO2(angle=" + fmt(r.angle()) + ")"; })
      .def(py::pickle([](const SO2d& r) { return py::make_tuple(r.cos(), r.sin()); },
                      [](const py::tuple& t) { return SO2d::fromCosSinUnchecked(t[0].cast<double>(), t[1].cast<double>()); }));

  // --- Estimator -----------------------------------------------------------------------------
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
      .def_property_readonly("gamma1", [](const EstimatorGainsd& g) { return g.gamma1; })
      .def_property_readonly("gamma2", [](const EstimatorGainsd& g) { return g.gamma2; })
      .def("error_matrix", &EstimatorGainsd::errorMatrix, "A_Z = [[−Γ1, I], [−Γ2, 0]].")
      .def("poles", [](const EstimatorGainsd& g) { return polesList(g.poles()); }, "Eigenvalues of A_Z.")
      .def("__repr__", [](const EstimatorGainsd& g) {
        return "EstimatorGains(gamma1=" + fmt(g.gamma1) + ", gamma2=" + fmt(g.gamma2) + ")";
      })
      .def(py::pickle([](const EstimatorGainsd& g) { return py::make_tuple(g.gamma1, g.gamma2); },
                      [](const py::tuple& t) {
                        EstimatorGainsd g;
                        g.gamma1 = t[0].cast<Mat2>();
                        g.gamma2 = t[1].cast<Mat2>();
                        g.validate();
                        return g;
                      }));

  py::class_<IIEstimatord>(m, "IIEstimator", "Continuous-time I&I estimator (eqs. 5–7), state η = (η1, η2).")
      .def(py::init<const EstimatorGainsd&>(), py::arg_v("gains", EstimatorGainsd::paper(), "EstimatorGains.paper()"))
      .def_property_readonly("gains", &IIEstimatord::gains)
      .def("reset", [](IIEstimatord& e, const py::handle& x, const py::handle& prior, const py::handle& rate) {
             e.reset(vec2(x, "position"), prior.is_none() ? Vec2::Zero() : vec2(prior, "disturbance_prior"),
                     rate.is_none() ? Vec2::Zero() : vec2(rate, "rate_prior"));
           }, py::arg("position"), py::arg("disturbance_prior") = py::none(), py::arg("rate_prior") = py::none())
      .def_property("state", [](const IIEstimatord& e) { return Eigen::Vector4d(e.state()); },
                    [](IIEstimatord& e, const Eigen::Vector4d& eta) { e.setState(eta); }, "η = (η1, η2).")
      .def("disturbance", [](const IIEstimatord& e, const py::handle& x) { return toArray(e.disturbance(vec2(x, "position"))); },
           py::arg("position"), "δ̂ = η1 + Γ1 X.")
      .def("disturbance_rate", [](const IIEstimatord& e, const py::handle& x) { return toArray(e.disturbanceRate(vec2(x, "position"))); },
           py::arg("position"), "δ̂' = η2 + Γ2 X.")
      .def("derivative", [](const IIEstimatord& e, const py::handle& x, const py::handle& vel) {
             return Eigen::Vector4d(e.derivative(vec2(x, "position"), vec2(vel, "commanded_velocity")));
           }, py::arg("position"), py::arg("commanded_velocity"), "η̇ for the applied v R e1 (eq. 6).")
      .def("__repr__", [](const IIEstimatord& e) {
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
      .def("reset", [](SampledIIEstimatord& e, const py::handle& x, const py::handle& h, const py::handle& prior,
                       const py::handle& rate) {
             e.reset(vec2(x, "position"), heading(h, "heading"),
                     prior.is_none() ? Vec2::Zero() : vec2(prior, "disturbance_prior"),
                     rate.is_none() ? Vec2::Zero() : vec2(rate, "rate_prior"));
           }, py::arg("position"), py::arg("heading"), py::arg("disturbance_prior") = py::none(),
           py::arg("rate_prior") = py::none())
      .def("update", [](SampledIIEstimatord& e, const py::handle& x, const py::handle& h, double v, double r) {
             return e.update(vec2(x, "position"), heading(h, "heading"), v, r);
           }, py::arg("position"), py::arg("heading"), py::arg("speed"), py::arg("yaw_rate"),
           "New measured pose and the (v, r) held over the period that just ended.")
      .def("disturbance", [](const SampledIIEstimatord& e) { return toArray(e.disturbance()); })
      .def("disturbance_rate", [](const SampledIIEstimatord& e) { return toArray(e.disturbanceRate()); })
      .def_property_readonly("estimate", [](const SampledIIEstimatord& e) { return Eigen::Vector4d(e.estimate()); })
      .def_property_readonly("eta", [](const SampledIIEstimatord& e) { return Eigen::Vector4d(e.eta()); })
      .def("__repr__", [](const SampledIIEstimatord& e) {
        return "SampledIIEstimator(period=" + fmt(e.period()) + ", disturbance=" + fmt(e.disturbance()) + ")";
      })
      .def(py::pickle([](const SampledIIEstimatord& e) {
                        const auto s = e.snapshot();
                        return py::make_tuple(e.gains(), e.period(), Eigen::Vector4d(s.estimate), s.position, s.heading);
                      },
                      [](const py::tuple& t) {
                        SampledIIEstimatord e(t[0].cast<EstimatorGainsd>(), t[1].cast<double>());
                        e.restore({t[2].cast<Eigen::Vector4d>(), t[3].cast<Vec2>(), t[4].cast<SO2d>()});
                        return e;
                      }));

  // --- Tracker -------------------------------------------------------------------------------
  py::class_<TrackerGainsd>(m, "TrackerGains", "K_P (symmetric positive definite 2x2, or a scalar) and k_r > 0.")
      .def(py::init([](const py::handle& kp, double kr) {
             TrackerGainsd g;
             g.kp = mat2(kp, "kp");
             g.kr = kr;
             g.validate();
             return g;
           }),
           py::arg("kp") = 0.7, py::arg("kr") = 2.5)
      .def_static("paper", &TrackerGainsd::paper, "K_P = 0.7 I, k_r = 2.5.")
      .def_property_readonly("kp", [](const TrackerGainsd& g) { return g.kp; })
      .def_property_readonly("kr", [](const TrackerGainsd& g) { return g.kr; })
      .def("__repr__", [](const TrackerGainsd& g) { return "TrackerGains(kp=" + fmt(g.kp) + ", kr=" + fmt(g.kr) + ")"; })
      .def(py::pickle([](const TrackerGainsd& g) { return py::make_tuple(g.kp, g.kr); },
                      [](const py::tuple& t) {
                        TrackerGainsd g;
                        g.kp = t[0].cast<Mat2>();
                        g.kr = t[1].cast<double>();
                        g.validate();
                        return g;
                      }));

  py::class_<TrackerOutputd>(m, "TrackerOutput", "The command (v, r) and every intermediate of the law.")
      .def_readonly("speed", &TrackerOutputd::speed, "v")
      .def_readonly("yaw_rate", &TrackerOutputd::yaw_rate, "r")
      .def_property_readonly("u", [](const TrackerOutputd& o) { return toArray(o.u); }, "u, eq. (8)")
      .def_property_readonly("u_dot", [](const TrackerOutputd& o) { return toArray(o.u_dot); })
      .def_readonly("desired_heading", &TrackerOutputd::desired_heading, "R_d")
      .def_readonly("attitude_error", &TrackerOutputd::attitude_error, "e_R = sin θ̃")
      .def_readonly("trace", &TrackerOutputd::trace, "tr(R̃) = 2 cos θ̃")
      .def_readonly("desired_yaw_rate", &TrackerOutputd::desired_yaw_rate, "r_d")
      .def_readonly("status", &TrackerOutputd::status)
      .def("__repr__", [](const TrackerOutputd& o) {
        return "TrackerOutput(speed=" + fmt(o.speed) + ", yaw_rate=" + fmt(o.yaw_rate) +
               ", attitude_error=" + fmt(o.attitude_error) + ", status=" + toString(o.status) + ")";
      })
      .def(py::pickle([](const TrackerOutputd& o) {
                        return py::make_tuple(o.speed, o.yaw_rate, o.u, o.u_dot, o.desired_heading, o.attitude_error,
                                              o.trace, o.desired_yaw_rate, o.status);
                      },
                      [](const py::tuple& t) {
                        TrackerOutputd o;
                        o.speed = t[0].cast<double>();
                        o.yaw_rate = t[1].cast<double>();
                        o.u = t[2].cast<Vec2>();
                        o.u_dot = t[3].cast<Vec2>();
                        o.desired_heading = t[4].cast<SO2d>();
                        o.attitude_error = t[5].cast<double>();
                        o.trace = t[6].cast<double>();
                        o.desired_yaw_rate = t[7].cast<double>();
                        o.status = t[8].cast<Status>();
                        return o;
                      }));

  py::class_<GeometricTrackerd>(m, "GeometricTracker", "The geometric tracker on SO(2), eqs. (3), (8), (11).")
      .def(py::init<const TrackerGainsd&, double, HeadingMode>(), py::arg_v("gains", TrackerGainsd::paper(), "TrackerGains.paper()"),
           py::arg("minimum_speed") = GeometricTrackerd::defaultMinimumSpeed(),
           py::arg_v("mode", HeadingMode::kBidirectional, "HeadingMode.BIDIRECTIONAL"))
      .def_property_readonly("gains", &GeometricTrackerd::gains)
      .def_property_readonly("mode", &GeometricTrackerd::mode)
      .def_property_readonly("minimum_speed", &GeometricTrackerd::minimumSpeed)
      .def("compute", [](const GeometricTrackerd& t, const py::handle& x, const py::handle& h, const py::handle& rp,
                         const py::handle& rv, const py::handle& ra, const py::handle& d, const py::handle& dr) {
             return t.compute(vec2(x, "position"), heading(h, "heading"), referenceState(rp, rv, ra),
                              d.is_none() ? Vec2::Zero() : vec2(d, "disturbance_estimate"),
                              dr.is_none() ? Vec2::Zero() : vec2(dr, "disturbance_rate_estimate"));
           }, py::arg("position"), py::arg("heading"), py::arg("reference_position"), py::arg("reference_velocity"),
           py::arg("reference_acceleration") = py::none(), py::arg("disturbance_estimate") = py::none(),
           py::arg("disturbance_rate_estimate") = py::none(), "The law at one instant.")
      .def("compute_batch", [](const GeometricTrackerd& t, const py::handle& x, const py::handle& th, const py::handle& rp,
                               const py::handle& rv, const py::handle& ra, const py::handle& d, const py::handle& dr) {
             const auto pos = rows2(x, "positions");
             const auto n = static_cast<py::ssize_t>(pos.size());
             const std::vector<double> ang = vec1(th, "headings");
             if (static_cast<py::ssize_t>(ang.size()) != n)
               throw py::value_error("headings must have shape (" + std::to_string(n) + ",), got (" + std::to_string(ang.size()) + ",)");
             const auto p = rows2(rp, "reference_positions", n), v = rows2(rv, "reference_velocities", n),
                        a = rows2(ra, "reference_accelerations", n), de = rows2(d, "disturbance_estimates", n),
                        der = rows2(dr, "disturbance_rate_estimates", n);
             Eigen::VectorXd speed(n), rate(n), er(n), tr(n), rd(n);
             RowsX2 u(n, 2), udot(n, 2);
             Eigen::VectorXi status(n);
             py::gil_scoped_release release;  // n may be millions
             for (py::ssize_t i = 0; i < n; ++i) {
               ReferenceState<double> ref{p[i], v[i], a.empty() ? Vec2::Zero() : a[i]};
               const auto o = t.compute(pos[i], SO2d(ang[i]), ref, de.empty() ? Vec2::Zero() : de[i],
                                        der.empty() ? Vec2::Zero() : der[i]);
               speed(i) = o.speed; rate(i) = o.yaw_rate; er(i) = o.attitude_error; tr(i) = o.trace;
               rd(i) = o.desired_yaw_rate; u.row(i) = o.u.transpose(); udot.row(i) = o.u_dot.transpose();
               status(i) = static_cast<int>(o.status);
             }
             py::gil_scoped_acquire acquire;
             py::dict out;
             out["speed"] = speed; out["yaw_rate"] = rate; out["attitude_error"] = er; out["trace"] = tr;
             out["desired_yaw_rate"] = rd; out["u"] = u; out["u_dot"] = udot; out["status"] = status;
             return out;
           }, py::arg("positions"), py::arg("headings"), py::arg("reference_positions"), py::arg("reference_velocities"),
           py::arg("reference_accelerations") = py::none(), py::arg("disturbance_estimates") = py::none(),
           py::arg("disturbance_rate_estimates") = py::none(),
           "The law at n instants at once (arrays of shape (n, 2) and headings (n,)); returns a dict of arrays.")
      .def("__repr__", [](const GeometricTrackerd& t) {
        return "GeometricTracker(kp=" + fmt(t.gains().kp) + ", kr=" + fmt(t.gains().kr) + ")";
      })
      .def(py::pickle([](const GeometricTrackerd& t) { return py::make_tuple(t.gains(), t.minimumSpeed(), t.mode()); },
                      [](const py::tuple& t) {
                        return GeometricTrackerd(t[0].cast<TrackerGainsd>(), t[1].cast<double>(), t[2].cast<HeadingMode>());
                      }));

  // --- Plant ---------------------------------------------------------------------------------
  py::class_<Disturbanced>(m, "Disturbance",
                           "Translational disturbance models: none, constant, speed-proportional slip, rotating drift.")
      .def(py::init<>())
      .def_static("none", &Disturbanced::none)
      .def_static("constant", [](const py::handle& d) { return Disturbanced::constant(vec2(d, "delta")); }, py::arg("delta"))
      .def_static("speed_proportional_slip", &Disturbanced::speedProportionalSlip, py::arg("delta_x"), py::arg("delta_y"),
                  "δ = |v| diag(δx, δy) R e2.")
      .def_static("rotating_drift", [](const py::handle& d, double rate) { return Disturbanced::rotatingDrift(vec2(d, "delta0"), rate); },
                  py::arg("delta0"), py::arg("rate"), "δ(t) = exp(ω t) δ0: a drift whose direction turns at ω = rate [rad/s].")
      .def_static("paper", &Disturbanced::paper, "δx = δy = 0.1.")
      .def_readonly("kind", &Disturbanced::kind)
      .def_property_readonly("parameters", [](const Disturbanced& d) { return toArray(d.parameters); })
      .def_readonly("rate", &Disturbanced::rate)
      .def("__call__", [](const Disturbanced& d, double v, const py::handle& h, double t) { return toArray(d(v, heading(h, "heading"), t)); },
           py::arg("speed"), py::arg("heading"), py::arg("time") = 0.0)
      .def("__repr__", [](const Disturbanced& d) {
        switch (d.kind) {
          case DisturbanceKind::kConstant: return "Disturbance.constant(" + fmt(d.parameters) + ")";
          case DisturbanceKind::kSpeedProportionalSlip:
            return "Disturbance.speed_proportional_slip(" + fmt(d.parameters.x()) + ", " + fmt(d.parameters.y()) + ")";
          case DisturbanceKind::kRotatingDrift:
            return "Disturbance.rotating_drift(" + fmt(d.parameters) + ", " + fmt(d.rate) + ")";
          default: return std::string("Disturbance.none()");
        }
      })
      .def(py::pickle([](const Disturbanced& d) { return py::make_tuple(d.kind, d.parameters, d.rate); },
                      [](const py::tuple& t) {
                        Disturbanced d;
                        d.kind = t[0].cast<DisturbanceKind>();
                        d.parameters = t[1].cast<Vec2>();
                        d.rate = t[2].cast<double>();
                        return d;
                      }));

  py::class_<Posed>(m, "Pose", "Position X and heading R.")
      .def(py::init([](const py::handle& x, const py::handle& h) {
             Posed p;
             p.position = vec2(x, "position");
             p.heading = heading(h, "heading");
             return p;
           }), py::arg("position") = py::make_tuple(0.0, 0.0), py::arg("heading") = 0.0)
      .def_property_readonly("position", [](const Posed& p) { return toArray(p.position); })
      .def_readonly("heading", &Posed::heading)
      .def("__repr__", [](const Posed& p) { return "Pose(position=" + fmt(p.position) + ", heading=" + fmt(p.heading.angle()) + ")"; })
      .def(py::pickle([](const Posed& p) { return py::make_tuple(p.position, p.heading); },
                      [](const py::tuple& t) { return Posed{t[0].cast<Vec2>(), t[1].cast<SO2d>()}; }));

  py::class_<Unicycled>(m, "Unicycle", "Plant: Ẋ = v R e1 + δ, Ṙ = R hat(r).")
      .def(py::init<const Disturbanced&>(), py::arg_v("disturbance", Disturbanced::none(), "Disturbance.none()"))
      .def_property_readonly("disturbance", &Unicycled::disturbance)
      .def("velocity", [](const Unicycled& u, const Posed& s, double v, double t) { return toArray(u.velocity(s, v, t)); },
           py::arg("pose"), py::arg("speed"), py::arg("time") = 0.0)
      .def("rk4_step", &Unicycled::rk4Step, py::arg("pose"), py::arg("speed"), py::arg("yaw_rate"), py::arg("h"), py::arg("time") = 0.0)
      .def("exact_step", &Unicycled::exactStep, py::arg("pose"), py::arg("speed"), py::arg("yaw_rate"), py::arg("h"),
           py::arg("time") = 0.0)
      .def("__repr__", [](const Unicycled&) { return std::string("Unicycle()"); })
      .def(py::pickle([](const Unicycled& u) { return py::make_tuple(u.disturbance()); },
                      [](const py::tuple& t) { return Unicycled(t[0].cast<Disturbanced>()); }));

  // --- References ----------------------------------------------------------------------------
  py::class_<ReferenceState<double>>(m, "ReferenceState", "X_d, Ẋ_d, Ẍ_d at one instant.")
      .def_property_readonly("position", [](const ReferenceState<double>& r) { return toArray(r.position); })
      .def_property_readonly("velocity", [](const ReferenceState<double>& r) { return toArray(r.velocity); })
      .def_property_readonly("acceleration", [](const ReferenceState<double>& r) { return toArray(r.acceleration); })
      .def(py::init([](const py::handle& p, const py::handle& v, const py::handle& a) { return referenceState(p, v, a); }),
           py::arg("position"), py::arg("velocity"), py::arg("acceleration") = py::none())
      .def("__repr__", [](const ReferenceState<double>& r) {
        return "ReferenceState(position=" + fmt(r.position) + ", velocity=" + fmt(r.velocity) + ", acceleration=" + fmt(r.acceleration) + ")";
      })
      .def(py::pickle([](const ReferenceState<double>& r) { return py::make_tuple(r.position, r.velocity, r.acceleration); },
                      [](const py::tuple& t) {
                        return ReferenceState<double>{t[0].cast<Vec2>(), t[1].cast<Vec2>(), t[2].cast<Vec2>()};
                      }));

  py::class_<PiecewisePolynomiald>(m, "PiecewisePolynomial", "Piecewise polynomial reference, degree ≤ 5, local time per segment.")
      .def(py::init([](const py::handle& bp, const py::handle& coeffs, AfterEnd after) {
             const std::vector<double> b = vec1(bp, "breakpoints");
             const auto c = realArray(coeffs, "coefficients");
             const py::ssize_t n = static_cast<py::ssize_t>(b.size()) - 1;
             if (n < 1) throw py::value_error("breakpoints must hold at least 2 times");
             if (c.ndim() != 3 || c.shape(0) != n || c.shape(1) != 2 || c.shape(2) < 1 || c.shape(2) > 6)
               throw py::value_error("coefficients must have shape (" + std::to_string(n) + ", 2, k) with 1 ≤ k ≤ 6, got " + shapeText(c));
             std::vector<PiecewisePolynomiald::Segment> segs;
             for (py::ssize_t i = 0; i < n; ++i) {
               PiecewisePolynomiald::Coefficients co = PiecewisePolynomiald::Coefficients::Zero();
               for (py::ssize_t k = 0; k < c.shape(2); ++k) co.col(k) << c.at(i, 0, k), c.at(i, 1, k);
               segs.push_back({b[i], b[i + 1], co});
             }
             return PiecewisePolynomiald(std::move(segs), after);
           }), py::arg("breakpoints"), py::arg("coefficients"), py::arg_v("after_end", AfterEnd::kExtrapolate, "AfterEnd.EXTRAPOLATE"),
           "coefficients[i, axis, k] multiplies (t − breakpoints[i])^k on segment i.")
      .def("evaluate", &PiecewisePolynomiald::evaluate, py::arg("t"), py::arg_v("side", Side::kLeft, "Side.LEFT"))
      .def("evaluate_many", [](const PiecewisePolynomiald& r, const py::handle& t, Side s) { return evaluateMany(r, t, s); },
           py::arg("times"), py::arg_v("side", Side::kLeft, "Side.LEFT"))
      .def("breakpoints", &PiecewisePolynomiald::breakpoints)
      .def_property_readonly("start_time", &PiecewisePolynomiald::startTime)
      .def_property_readonly("end_time", &PiecewisePolynomiald::endTime)
      .def_property_readonly("after_end", &PiecewisePolynomiald::afterEnd)
      .def("coefficients", [](const PiecewisePolynomiald& r) {
        const auto& s = r.segments();
        py::array_t<double> out({static_cast<py::ssize_t>(s.size()), py::ssize_t(2), py::ssize_t(6)});
        for (std::size_t i = 0; i < s.size(); ++i)
          for (int a = 0; a < 2; ++a)
            for (int k = 0; k < 6; ++k) out.mutable_at(i, a, k) = s[i].coefficients(a, k);
        return out;
      })
      .def("__repr__", [](const PiecewisePolynomiald& r) {
        return "PiecewisePolynomial(segments=" + std::to_string(r.segments().size()) + ", t=[" + fmt(r.startTime()) + ", " + fmt(r.endTime()) + "])";
      })
      .def(py::pickle([](py::object self) {
                        const auto& r = self.cast<const PiecewisePolynomiald&>();
                        return py::make_tuple(r.breakpoints(), self.attr("coefficients")(), r.afterEnd());
                      },
                      [](const py::tuple& t) {
                        const auto b = t[0].cast<std::vector<double>>();
                        const auto c = t[1].cast<py::array_t<double>>();
                        std::vector<PiecewisePolynomiald::Segment> segs;
                        for (std::size_t i = 0; i + 1 < b.size(); ++i) {
                          PiecewisePolynomiald::Coefficients co;
                          for (int a = 0; a < 2; ++a)
                            for (int k = 0; k < 6; ++k) co(a, k) = c.at(i, a, k);
                          segs.push_back({b[i], b[i + 1], co});
                        }
                        return PiecewisePolynomiald(std::move(segs), t[2].cast<AfterEnd>());
                      }));

  py::class_<Circled>(m, "Circle", "X_d = c + ρ (cos(ωt + φ), sin(ωt + φ)).")
      .def(py::init([](const py::handle& c, double radius, double rate, double phase) {
             return Circled(vec2(c, "center"), radius, rate, phase);
           }), py::arg("center"), py::arg("radius"), py::arg("angular_rate"), py::arg("phase") = 0.0)
      .def("evaluate", &Circled::evaluate, py::arg("t"), py::arg_v("side", Side::kLeft, "Side.LEFT"))
      .def("evaluate_many", [](const Circled& r, const py::handle& t, Side s) { return evaluateMany(r, t, s); },
           py::arg("times"), py::arg_v("side", Side::kLeft, "Side.LEFT"))
      .def("breakpoints", &Circled::breakpoints)
      .def_property_readonly("center", [](const Circled& c) { return toArray(c.center()); })
      .def_property_readonly("radius", &Circled::radius)
      .def_property_readonly("angular_rate", &Circled::angularRate)
      .def_property_readonly("phase", &Circled::phase)
      .def("__repr__", [](const Circled& c) {
        return "Circle(center=" + fmt(c.center()) + ", radius=" + fmt(c.radius()) + ", angular_rate=" + fmt(c.angularRate()) + ", phase=" + fmt(c.phase()) + ")";
      })
      .def(py::pickle([](const Circled& c) { return py::make_tuple(c.center(), c.radius(), c.angularRate(), c.phase()); },
                      [](const py::tuple& t) { return Circled(t[0].cast<Vec2>(), t[1].cast<double>(), t[2].cast<double>(), t[3].cast<double>()); }));

  m.def("square", &references::square<double>, py::arg("A") = 0.15, "The paper's Table 1.");
  m.def("parabola", &references::parabola<double>, py::arg("A") = 0.05, py::arg("B") = 0.001, "The paper's Table 2.");
  m.def("line", [](const py::handle& s, const py::handle& v, double d) {
          return references::line<double>(vec2(s, "start"), vec2(v, "velocity"), d);
        }, py::arg("start"), py::arg("velocity"), py::arg("duration") = 1.0);
  m.def("circle", [](const py::handle& c, double radius, double rate, double phase) {
          return Circled(vec2(c, "center"), radius, rate, phase);
        }, py::arg("center"), py::arg("radius"), py::arg("angular_rate"), py::arg("phase") = 0.0);
  m.def("from_samples", [](const py::handle& t, const py::handle& p, const py::handle& v, const py::handle& a, AfterEnd after) {
          const auto times = vec1(t, "times");
          const auto n = static_cast<py::ssize_t>(times.size());
          return references::fromSamples<double>(times, rows2(p, "positions", n), rows2(v, "velocities", n),
                                                 rows2(a, "accelerations", n), after);
        }, py::arg("times"), py::arg("positions"), py::arg("velocities") = py::none(), py::arg("accelerations") = py::none(),
        py::arg_v("after_end", AfterEnd::kHold, "AfterEnd.HOLD"),
        "Reference through sampled points: quintic Hermite (p, v, a), cubic Hermite (p, v) or natural spline (p).");

  // --- Simulation ----------------------------------------------------------------------------
  py::class_<SimulationConfigd>(m, "SimulationConfig", "Gains, disturbance, initial state, duration and step of a run.")
      .def(py::init([](const TrackerGainsd& tg, const EstimatorGainsd& eg, const Disturbanced& d,
                       const py::handle& x0, const py::handle& h0, const py::handle& prior, const py::handle& rate,
                       double start, double duration, double step, double min_speed, HeadingMode mode) {
             SimulationConfigd c;
             c.tracker = tg;
             c.estimator = eg;
             c.disturbance = d;
             c.initial_pose.position = vec2(x0, "initial_position");
             c.initial_pose.heading = heading(h0, "initial_heading");
             c.disturbance_prior = prior.is_none() ? Vec2::Zero() : vec2(prior, "disturbance_prior");
             c.rate_prior = rate.is_none() ? Vec2::Zero() : vec2(rate, "rate_prior");
             c.start_time = start;
             c.duration = duration;
             c.step = step;
             c.minimum_speed = min_speed;
             c.mode = mode;
             c.validate();
             return c;
           }),
           py::arg_v("tracker", TrackerGainsd::paper(), "TrackerGains.paper()"), py::arg_v("estimator", EstimatorGainsd::paper(), "EstimatorGains.paper()"),
           py::arg_v("disturbance", Disturbanced::none(), "Disturbance.none()"), py::arg("initial_position") = py::make_tuple(0.0, 0.0),
           py::arg("initial_heading") = 0.0, py::arg("disturbance_prior") = py::none(), py::arg("rate_prior") = py::none(),
           py::arg("start_time") = 0.0, py::arg("duration") = 1.0, py::arg("step") = 0.01,
           py::arg("minimum_speed") = GeometricTrackerd::defaultMinimumSpeed(),
           py::arg_v("mode", HeadingMode::kBidirectional, "HeadingMode.BIDIRECTIONAL"))
      .def_static("paper", &SimulationConfigd::paper, py::arg("duration"), "The paper's Section 4 set-up.")
      .def_readonly("tracker", &SimulationConfigd::tracker)
      .def_readonly("estimator", &SimulationConfigd::estimator)
      .def_readonly("disturbance", &SimulationConfigd::disturbance)
      .def_property_readonly("initial_position", [](const SimulationConfigd& c) { return toArray(c.initial_pose.position); })
      .def_property_readonly("initial_heading", [](const SimulationConfigd& c) { return c.initial_pose.heading; })
      .def_property_readonly("disturbance_prior", [](const SimulationConfigd& c) { return toArray(c.disturbance_prior); })
      .def_property_readonly("rate_prior", [](const SimulationConfigd& c) { return toArray(c.rate_prior); })
      .def_readonly("start_time", &SimulationConfigd::start_time)
      .def_readonly("duration", &SimulationConfigd::duration)
      .def_readonly("step", &SimulationConfigd::step)
      .def_readonly("minimum_speed", &SimulationConfigd::minimum_speed)
      .def_readonly("mode", &SimulationConfigd::mode)
      .def("__repr__", [](const SimulationConfigd& c) {
        return "SimulationConfig(duration=" + fmt(c.duration) + ", step=" + fmt(c.step) + ", initial_position=" +
               fmt(c.initial_pose.position) + ", initial_heading=" + fmt(c.initial_pose.heading.angle()) + ")";
      })
      .def(py::pickle([](const SimulationConfigd& c) {
                        return py::make_tuple(c.tracker, c.estimator, c.disturbance, c.initial_pose, c.disturbance_prior,
                                              c.rate_prior, c.start_time, c.duration, c.step, c.minimum_speed, c.mode);
                      },
                      [](const py::tuple& t) {
                        SimulationConfigd c;
                        c.tracker = t[0].cast<TrackerGainsd>();
                        c.estimator = t[1].cast<EstimatorGainsd>();
                        c.disturbance = t[2].cast<Disturbanced>();
                        c.initial_pose = t[3].cast<Posed>();
                        c.disturbance_prior = t[4].cast<Vec2>();
                        c.rate_prior = t[5].cast<Vec2>();
                        c.start_time = t[6].cast<double>();
                        c.duration = t[7].cast<double>();
                        c.step = t[8].cast<double>();
                        c.minimum_speed = t[9].cast<double>();
                        c.mode = t[10].cast<HeadingMode>();
                        c.validate();
                        return c;
                      }));

  py::class_<SimulationLog<double>> simulation_log(m, "SimulationLog", "Time series of a run: one row per step boundary.");
  bindLogColumns(simulation_log);
  simulation_log.def("__repr__", [](const SimulationLog<double>& l) { return "SimulationLog(rows=" + std::to_string(l.size()) + ")"; })
      .def(py::pickle([](const SimulationLog<double>& l) { return logState(l); },
                      [](const py::tuple& t) {
                        SimulationLog<double> l;
                        restoreLog(l, t);
                        return l;
                      }));

  py::class_<ClosedLoopSimulationd>(m, "ClosedLoopSimulation",
                                    "The continuous closed loop by RK4, steps aligned to the reference's breakpoints.")
      .def(py::init<const SimulationConfigd&>(), py::arg("config"))
      .def_property_readonly("config", &ClosedLoopSimulationd::config)
      .def("time_grid", [](const ClosedLoopSimulationd& s, const PiecewisePolynomiald& r) { return s.timeGrid(r); }, py::arg("reference"))
      .def("time_grid", [](const ClosedLoopSimulationd& s, const Circled& r) { return s.timeGrid(r); }, py::arg("reference"))
      .def("run", [](const ClosedLoopSimulationd& s, const PiecewisePolynomiald& r, const py::handle& progress) {
             SimulationLog<double> log;
             runInterruptible([&](RunControl& control) { s.run(r, log, &control); }, progress,
                              sampleTotal(s.config().duration, s.config().step));
             return log;
           }, py::arg("reference"), py::arg("progress") = py::none(), "The whole run in one call; returns a SimulationLog.")
      .def("run", [](const ClosedLoopSimulationd& s, const Circled& r, const py::handle& progress) {
             SimulationLog<double> log;
             runInterruptible([&](RunControl& control) { s.run(r, log, &control); }, progress,
                              sampleTotal(s.config().duration, s.config().step));
             return log;
           }, py::arg("reference"), py::arg("progress") = py::none())
      .def("__repr__", [](const ClosedLoopSimulationd& s) { return "ClosedLoopSimulation(duration=" + fmt(s.config().duration) + ")"; })
      .def(py::pickle([](const ClosedLoopSimulationd& s) { return py::make_tuple(s.config()); },
                      [](const py::tuple& t) { return ClosedLoopSimulationd(t[0].cast<SimulationConfigd>()); }));


  bindRealRobot(m);

  // Pickling under every protocol: protocols 0 and 1 go through copyreg._reduce_ex, which cannot
  // make a pybind11 instance (it aborts the interpreter); every class with state reduces the way
  // protocol 2 does instead: a new instance, then __setstate__ with its state.
  py::dict ns;
  ns["_newobj"] = py::module_::import("copyreg").attr("__newobj__");
  py::exec(R"(
def __reduce_ex__(self, protocol):
    return (_newobj, (type(self),), self.__getstate__())
)", ns);
  for (const auto& item : m.attr("__dict__").cast<py::dict>()) {
    const py::handle value = item.second;
    if (PyType_Check(value.ptr()) && py::hasattr(value, "__setstate__") && py::hasattr(value, "__getstate__"))
      py::setattr(value, "__reduce_ex__", ns["__reduce_ex__"]);
  }
}
