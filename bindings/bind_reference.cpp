// unicycle._core: References and their builders (reference.hpp).
#include "bindings.hpp"

namespace unicycle_py {

void bindReference(py::module_& m) {
  py::enum_<Side>(m, "Side", "One-sided limit at a breakpoint: LEFT takes (a, t], RIGHT takes [t, b).")
      .value("LEFT", Side::kLeft)
      .value("RIGHT", Side::kRight);
  py::enum_<AfterEnd>(m, "AfterEnd", "What a piecewise reference does after its last segment.")
      .value("EXTRAPOLATE", AfterEnd::kExtrapolate)
      .value("HOLD", AfterEnd::kHold);
  py::enum_<Direction>(m, "Direction", "Which way the robot faces while it follows a reference, when it says so.")
      .value("BACKWARD", Direction::kBackward)
      .value("ANY", Direction::kAny)
      .value("FORWARD", Direction::kForward);
  py::class_<ReferenceState<double>>(m, "ReferenceState",
                                     "X_d, Ẋ_d, Ẍ_d at one instant, and the direction of travel if it has one.")
      .def_property_readonly("position", [](const ReferenceState<double>& r) { return toArray(r.position); })
      .def_property_readonly("velocity", [](const ReferenceState<double>& r) { return toArray(r.velocity); })
      .def_property_readonly("acceleration", [](const ReferenceState<double>& r) { return toArray(r.acceleration); })
      .def_readonly("direction", &ReferenceState<double>::direction)
      .def(py::init([](const py::handle& p, const py::handle& v, const py::handle& a, Direction direction) {
             ReferenceState<double> r = referenceState(p, v, a);
             r.direction = direction;
             return r;
           }),
           py::arg("position"), py::arg("velocity"), py::arg("acceleration") = py::none(),
           py::arg_v("direction", Direction::kAny, "Direction.ANY"))
      .def("__repr__",
           [](const ReferenceState<double>& r) {
             return "ReferenceState(position=" + fmt(r.position) + ", velocity=" + fmt(r.velocity) +
                    ", acceleration=" + fmt(r.acceleration) + ", direction=" + enumName(r.direction) + ")";
           })
      .def(fieldPickle(&ReferenceState<double>::position, &ReferenceState<double>::velocity,
                       &ReferenceState<double>::acceleration, &ReferenceState<double>::direction));

  py::class_<PiecewisePolynomiald>(m, "PiecewisePolynomial",
                                   "Piecewise polynomial reference, degree ≤ 5, local time per segment.")
      .def(py::init([](const py::handle& bp, const py::handle& coeffs, AfterEnd after) {
             const std::vector<double> b = vec1(bp, "breakpoints");
             const auto c = realArray(coeffs, "coefficients");
             const py::ssize_t n = static_cast<py::ssize_t>(b.size()) - 1;
             if (n < 1) throw py::value_error("breakpoints must hold at least 2 times");
             if (c.ndim() != 3 || c.shape(0) != n || c.shape(1) != 2 || c.shape(2) < 1 || c.shape(2) > 6)
               throw py::value_error("coefficients must have shape (" + std::to_string(n) +
                                     ", 2, k) with 1 ≤ k ≤ 6, got " + shapeText(c));
             std::vector<PiecewisePolynomiald::Segment> segs;
             for (py::ssize_t i = 0; i < n; ++i) {
               PiecewisePolynomiald::Coefficients co = PiecewisePolynomiald::Coefficients::Zero();
               for (py::ssize_t k = 0; k < c.shape(2); ++k) co.col(k) << c.at(i, 0, k), c.at(i, 1, k);
               segs.push_back({b[i], b[i + 1], co});
             }
             return PiecewisePolynomiald(std::move(segs), after);
           }),
           py::arg("breakpoints"), py::arg("coefficients"),
           py::arg_v("after_end", AfterEnd::kExtrapolate, "AfterEnd.EXTRAPOLATE"),
           "coefficients[i, axis, k] multiplies (t − breakpoints[i])^k on segment i.")
      .def("evaluate", &PiecewisePolynomiald::evaluate, py::arg("t"), py::arg_v("side", Side::kLeft, "Side.LEFT"))
      .def(
          "evaluate_many",
          [](const PiecewisePolynomiald& r, const py::handle& t, Side s) { return evaluateMany(r, t, s); },
          py::arg("times"), py::arg_v("side", Side::kLeft, "Side.LEFT"))
      .def("breakpoints", &PiecewisePolynomiald::breakpoints)
      .def_property_readonly("start_time", &PiecewisePolynomiald::startTime)
      .def_property_readonly("end_time", &PiecewisePolynomiald::endTime)
      .def_property_readonly("after_end", &PiecewisePolynomiald::afterEnd)
      .def_property("direction", &PiecewisePolynomiald::direction, &PiecewisePolynomiald::setDirection,
                    "The direction of travel its states say (ANY: none; BACKWARD: driven in reverse).")
      .def("coefficients",
           [](const PiecewisePolynomiald& r) {
             const auto& s = r.segments();
             py::array_t<double> out({static_cast<py::ssize_t>(s.size()), py::ssize_t(2), py::ssize_t(6)});
             for (std::size_t i = 0; i < s.size(); ++i)
               for (int a = 0; a < 2; ++a)
                 for (int k = 0; k < 6; ++k) out.mutable_at(i, a, k) = s[i].coefficients(a, k);
             return out;
           })
      .def("__repr__",
           [](const PiecewisePolynomiald& r) {
             return "PiecewisePolynomial(segments=" + std::to_string(r.segments().size()) + ", t=[" +
                    fmt(r.startTime()) + ", " + fmt(r.endTime()) + "])";
           })
      .def(py::pickle(
          [](py::object self) {
            const auto& r = self.cast<const PiecewisePolynomiald&>();
            return py::make_tuple(r.breakpoints(), self.attr("coefficients")(), r.afterEnd(), r.direction());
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
            PiecewisePolynomiald out(std::move(segs), t[2].cast<AfterEnd>());
            if (t.size() > 3) out.setDirection(t[3].cast<Direction>());
            return out;
          }));

  py::class_<Circled>(m, "Circle", "X_d = c + ρ (cos(ωt + φ), sin(ωt + φ)).")
      .def(py::init([](const py::handle& c, double radius, double rate, double phase) {
             return Circled(vec2(c, "center"), radius, rate, phase);
           }),
           py::arg("center"), py::arg("radius"), py::arg("angular_rate"), py::arg("phase") = 0.0)
      .def("evaluate", &Circled::evaluate, py::arg("t"), py::arg_v("side", Side::kLeft, "Side.LEFT"))
      .def(
          "evaluate_many", [](const Circled& r, const py::handle& t, Side s) { return evaluateMany(r, t, s); },
          py::arg("times"), py::arg_v("side", Side::kLeft, "Side.LEFT"))
      .def("breakpoints", &Circled::breakpoints)
      .def_property_readonly("center", [](const Circled& c) { return toArray(c.center()); })
      .def_property_readonly("radius", &Circled::radius)
      .def_property_readonly("angular_rate", &Circled::angularRate)
      .def_property_readonly("phase", &Circled::phase)
      .def("__repr__",
           [](const Circled& c) {
             return "Circle(center=" + fmt(c.center()) + ", radius=" + fmt(c.radius()) +
                    ", angular_rate=" + fmt(c.angularRate()) + ", phase=" + fmt(c.phase()) + ")";
           })
      .def(py::pickle(
          [](const Circled& c) { return py::make_tuple(c.center(), c.radius(), c.angularRate(), c.phase()); },
          [](const py::tuple& t) {
            return Circled(t[0].cast<Vec2>(), t[1].cast<double>(), t[2].cast<double>(), t[3].cast<double>());
          }));

  m.def("square", &references::square<double>, py::arg("A") = 0.15, "The paper's Table 1.");
  m.def("parabola", &references::parabola<double>, py::arg("A") = 0.05, py::arg("B") = 0.001, "The paper's Table 2.");
  m.def(
      "line",
      [](const py::handle& s, const py::handle& v, double d) {
        return references::line<double>(vec2(s, "start"), vec2(v, "velocity"), d);
      },
      py::arg("start"), py::arg("velocity"), py::arg("duration") = 1.0);
  m.def(
      "circle",
      [](const py::handle& c, double radius, double rate, double phase) {
        return Circled(vec2(c, "center"), radius, rate, phase);
      },
      py::arg("center"), py::arg("radius"), py::arg("angular_rate"), py::arg("phase") = 0.0);
  m.def(
      "from_samples",
      [](const py::handle& t, const py::handle& p, const py::handle& v, const py::handle& a, AfterEnd after) {
        const auto times = vec1(t, "times");
        const auto n = static_cast<py::ssize_t>(times.size());
        return references::fromSamples<double>(times, rows2(p, "positions", n), rows2(v, "velocities", n),
                                               rows2(a, "accelerations", n), after);
      },
      py::arg("times"), py::arg("positions"), py::arg("velocities") = py::none(), py::arg("accelerations") = py::none(),
      py::arg_v("after_end", AfterEnd::kHold, "AfterEnd.HOLD"),
      "Reference through sampled points: quintic Hermite (p, v, a), cubic Hermite (p, v) or natural spline (p).");

  m.def(
      "rest_to_rest",
      [](const py::handle& waypoints, const py::handle& durations, double dwell) {
        const auto w = rows2(waypoints, "waypoints");
        return references::restToRest<double>(w, vec1(durations, "durations"), dwell);
      },
      py::arg("waypoints"), py::arg("durations"), py::arg("dwell") = 0.0,
      "Rest-to-rest quintic moves through waypoints, pausing `dwell` s at each, holding the last.");
}

}  // namespace unicycle_py
