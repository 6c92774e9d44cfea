// unicycle._core: References and their builders (reference.hpp).
#include "bindings.hpp"

namespace unicycle_py {

namespace {

/// A PiecewisePolynomial from arrays: breakpoints (n+1), coefficients (n, 2, k ≤ 6), and per
/// segment, each optional: directions, headings [rad] (NaN: none) and turns (n, k ≤ 6).
PiecewisePolynomiald piecewise(const py::handle& bp, const py::handle& coeffs, AfterEnd after,
                               const py::handle& directions, const py::handle& headings, const py::handle& turns) {
  const std::vector<double> b = vec1(bp, "breakpoints");
  const auto c = realArray(coeffs, "coefficients");
  const py::ssize_t n = static_cast<py::ssize_t>(b.size()) - 1;
  if (n < 1) throw py::value_error("breakpoints must hold at least 2 times");
  if (c.ndim() != 3 || c.shape(0) != n || c.shape(1) != 2 || c.shape(2) < 1 || c.shape(2) > 6)
    throw py::value_error("coefficients must have shape (" + std::to_string(n) + ", 2, k) with 1 ≤ k ≤ 6, got " +
                          shapeText(c));
  std::vector<Direction> dirs;
  if (!directions.is_none()) {
    dirs = directions.cast<std::vector<Direction>>();
    if (static_cast<py::ssize_t>(dirs.size()) != n)
      throw InvalidArgument("directions must hold one per segment (" + std::to_string(n) + "), got " +
                            std::to_string(dirs.size()));
  }
  std::vector<double> h;
  if (!headings.is_none()) {
    h = vec1(headings, "headings");
    if (static_cast<py::ssize_t>(h.size()) != n)
      throw InvalidArgument("headings must hold one per segment (" + std::to_string(n) + "), got " +
                            std::to_string(h.size()));
  }
  py::array_t<double> tc;
  if (!turns.is_none()) {
    if (h.empty()) throw InvalidArgument("turns need headings");
    tc = realArray(turns, "turns");
    if (tc.ndim() != 2 || tc.shape(0) != n || tc.shape(1) < 1 || tc.shape(1) > 6)
      throw InvalidArgument("turns must have shape (" + std::to_string(n) + ", k) with 1 ≤ k ≤ 6, got " +
                            shapeText(tc));
  }
  std::vector<PiecewisePolynomiald::Segment> segs;
  segs.reserve(static_cast<std::size_t>(n));
  for (py::ssize_t i = 0; i < n; ++i) {
    PiecewisePolynomiald::Segment seg{b[i], b[i + 1], PiecewisePolynomiald::Coefficients::Zero()};
    for (py::ssize_t k = 0; k < c.shape(2); ++k) seg.coefficients.col(k) << c.at(i, 0, k), c.at(i, 1, k);
    if (!dirs.empty()) seg.direction = dirs[i];
    if (!h.empty() && !std::isnan(h[i])) {
      if (!std::isfinite(h[i]))
        throw InvalidArgument("headings[" + std::to_string(i) + "] must be finite or NaN, got " + fmt(h[i]));
      seg.has_heading = true;
      seg.heading = SO2d(h[i]);
      if (tc.size() > 0)
        for (py::ssize_t k = 0; k < tc.shape(1); ++k) seg.turn(k) = tc.at(i, k);
    }
    segs.push_back(seg);
  }
  return PiecewisePolynomiald(std::move(segs), after);
}

}  // namespace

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
                                     "X_d, Ẋ_d, Ẍ_d at one instant, the direction of travel if it has one, and the "
                                     "robot's heading and yaw rate if it carries them (a turn in place).")
      .def_property_readonly("position", [](const ReferenceState<double>& r) { return toArray(r.position); })
      .def_property_readonly("velocity", [](const ReferenceState<double>& r) { return toArray(r.velocity); })
      .def_property_readonly("acceleration", [](const ReferenceState<double>& r) { return toArray(r.acceleration); })
      .def_readonly("direction", &ReferenceState<double>::direction)
      .def_readonly("has_heading", &ReferenceState<double>::has_heading)
      .def_property_readonly(
          "heading",
          [](const ReferenceState<double>& r) -> py::object {
            return r.has_heading ? py::cast(r.heading.angle()) : py::none();
          },
          "The heading [rad] the robot is to have, or None where the reference carries none.")
      .def_readonly("yaw_rate", &ReferenceState<double>::yaw_rate)
      .def(py::init([](const py::handle& p, const py::handle& v, const py::handle& a, Direction direction,
                       const py::handle& heading, double yaw_rate) {
             ReferenceState<double> r = referenceState(p, v, a);
             r.direction = direction;
             if (!heading.is_none()) {
               const double angle = heading.cast<double>();
               if (!std::isfinite(angle)) throw InvalidArgument("heading must be finite, got " + fmt(angle));
               r.has_heading = true;
               r.heading = SO2d(angle);
             }
             if (!std::isfinite(yaw_rate)) throw InvalidArgument("yaw_rate must be finite, got " + fmt(yaw_rate));
             if (heading.is_none() && yaw_rate != 0) throw InvalidArgument("yaw_rate needs a heading");
             r.yaw_rate = yaw_rate;
             return r;
           }),
           py::arg("position"), py::arg("velocity"), py::arg("acceleration") = py::none(),
           py::arg_v("direction", Direction::kAny, "Direction.ANY"), py::arg("heading") = py::none(),
           py::arg("yaw_rate") = 0.0)
      .def("__repr__",
           [](const ReferenceState<double>& r) {
             return "ReferenceState(position=" + fmt(r.position) + ", velocity=" + fmt(r.velocity) +
                    ", acceleration=" + fmt(r.acceleration) + ", direction=" + enumName(r.direction) +
                    (r.has_heading ? ", heading=" + fmt(r.heading.angle()) + ", yaw_rate=" + fmt(r.yaw_rate) : "") +
                    ")";
           })
      .def(fieldPickle(&ReferenceState<double>::position, &ReferenceState<double>::velocity,
                       &ReferenceState<double>::acceleration, &ReferenceState<double>::direction,
                       &ReferenceState<double>::has_heading, &ReferenceState<double>::heading,
                       &ReferenceState<double>::yaw_rate));

  py::class_<PiecewisePolynomiald>(m, "PiecewisePolynomial",
                                   "Piecewise polynomial reference, degree ≤ 5, local time per segment.")
      .def(py::init([](const py::handle& bp, const py::handle& coeffs, AfterEnd after, const py::handle& directions,
                       const py::handle& headings,
                       const py::handle& turns) { return piecewise(bp, coeffs, after, directions, headings, turns); }),
           py::arg("breakpoints"), py::arg("coefficients"),
           py::arg_v("after_end", AfterEnd::kExtrapolate, "AfterEnd.EXTRAPOLATE"), py::arg("directions") = py::none(),
           py::arg("headings") = py::none(), py::arg("turns") = py::none(),
           "coefficients[i, axis, k] multiplies (t − breakpoints[i])^k on segment i. Optional, per segment: "
           "directions (a Direction each; ANY: the reference's), headings [rad] (NaN: none; a turn in place has one) "
           "and turns[i, k], the coefficients of the angle turned from headings[i] in (t − breakpoints[i])^k.")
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
      .def_property_readonly("has_heading", &PiecewisePolynomiald::hasHeading,
                             "Whether a segment carries a heading of its own (a turn in place).")
      .def("coefficients",
           [](const PiecewisePolynomiald& r) {
             const auto& s = r.segments();
             py::array_t<double> out({static_cast<py::ssize_t>(s.size()), py::ssize_t(2), py::ssize_t(6)});
             for (std::size_t i = 0; i < s.size(); ++i)
               for (int a = 0; a < 2; ++a)
                 for (int k = 0; k < 6; ++k) out.mutable_at(i, a, k) = s[i].coefficients(a, k);
             return out;
           })
      .def(
          "directions",
          [](const PiecewisePolynomiald& r) {
            py::list out;
            for (const auto& s : r.segments()) out.append(s.direction);
            return out;
          },
          "Each segment's own direction (ANY: the reference's).")
      .def(
          "headings",
          [](const PiecewisePolynomiald& r) {
            const auto& s = r.segments();
            py::array_t<double> out(static_cast<py::ssize_t>(s.size()));
            for (std::size_t i = 0; i < s.size(); ++i)
              out.mutable_at(i) = s[i].has_heading ? s[i].heading.angle() : std::nan("");
            return out;
          },
          "Each segment's heading at its start [rad], NaN where it carries none.")
      .def(
          "turns",
          [](const PiecewisePolynomiald& r) {
            const auto& s = r.segments();
            py::array_t<double> out({static_cast<py::ssize_t>(s.size()), py::ssize_t(6)});
            for (std::size_t i = 0; i < s.size(); ++i)
              for (int k = 0; k < 6; ++k) out.mutable_at(i, k) = s[i].turn(k);
            return out;
          },
          "turns[i, k]: the angle turned from headings[i], coefficient of (t − breakpoints[i])^k.")
      .def("__repr__",
           [](const PiecewisePolynomiald& r) {
             return "PiecewisePolynomial(segments=" + std::to_string(r.segments().size()) + ", t=[" +
                    fmt(r.startTime()) + ", " + fmt(r.endTime()) + "])";
           })
      .def(py::pickle(
          [](py::object self) {
            const auto& r = self.cast<const PiecewisePolynomiald&>();
            return py::make_tuple(r.breakpoints(), self.attr("coefficients")(), r.afterEnd(), r.direction(),
                                  self.attr("directions")(), self.attr("headings")(), self.attr("turns")());
          },
          [](const py::tuple& state) {
            const PickledState t(state, "PiecewisePolynomial", {7});
            PiecewisePolynomiald out = piecewise(t[0], t[1], t[2].cast<AfterEnd>(), t[4], t[5], t[6]);
            out.setDirection(t[3].cast<Direction>());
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
          [](const py::tuple& state) {
            const PickledState t(state, "Circle", {4});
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
      [](const py::handle& waypoints, const py::handle& durations, double dwell, bool face_next) {
        const auto w = rows2(waypoints, "waypoints");
        return references::restToRest<double>(w, vec1(durations, "durations"), dwell, face_next);
      },
      py::arg("waypoints"), py::arg("durations"), py::arg("dwell") = 0.0, py::arg("face_next") = false,
      "Rest-to-rest quintic moves through waypoints, pausing `dwell` s at each, holding the last; with "
      "`face_next` each pause carries the heading of the move after it (the robot turns during the pause).");
  m.def(
      "cubic_hermite",
      [](const py::handle& delta, const py::handle& slope0, const py::handle& slope1, const py::handle& h) {
        const auto d = vec1(delta, "delta"), s0 = vec1(slope0, "slope0"), s1 = vec1(slope1, "slope1"),
                   span = vec1(h, "h");
        if (s0.size() != d.size() || s1.size() != d.size() || span.size() != d.size())
          throw InvalidArgument("delta, slope0, slope1 and h must have one entry each per interval (" +
                                std::to_string(d.size()) + ")");
        py::array_t<double> c2(static_cast<py::ssize_t>(d.size())), c3(static_cast<py::ssize_t>(d.size()));
        for (std::size_t i = 0; i < d.size(); ++i)
          detail::cubicHermite(d[i], s0[i], s1[i], span[i], c2.mutable_at(i), c3.mutable_at(i));
        return py::make_tuple(c2, c3);
      },
      py::arg("delta"), py::arg("slope0"), py::arg("slope1"), py::arg("h"),
      "Per interval, the cubic Hermite on [0, h] from 0 to delta with slopes slope0 and slope1: its "
      "coefficients of τ² and τ³ (the library's one form, as the references' headings use it).");
}

}  // namespace unicycle_py
