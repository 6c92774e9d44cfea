// unicycle._core: The geometric tracker (tracker.hpp).
#include "bindings.hpp"

namespace unicycle_py {

void bindTracker(py::module_& m) {
  py::enum_<HeadingMode>(
      m, "HeadingMode",
      "BIDIRECTIONAL: the paper's law (θ̃ = 0 and π stable). FORWARD_ONLY: never v < 0, θ̃ = 0 the only stable heading.")
      .value("BIDIRECTIONAL", HeadingMode::kBidirectional)
      .value("FORWARD_ONLY", HeadingMode::kForwardOnly)
      .value("BACKWARD_ONLY", HeadingMode::kBackwardOnly)
      .value("DIRECTION_OF_TRAVEL", HeadingMode::kDirectionOfTravel);

  py::class_<TrackerGainsd>(m, "TrackerGains",
                            "K_P (symmetric positive definite 2x2, or a scalar) and k_r > 0, both scaled by up to "
                            "transient_gain ≥ 1 as the position error grows to transient_error [m].")
      .def(py::init([](const py::handle& kp, double kr, double transient_gain, double transient_error) {
             TrackerGainsd g;
             g.kp = mat2(kp, "kp");
             g.kr = kr;
             g.transient_gain = transient_gain;
             g.transient_error = transient_error;
             detail::require(g.validate());
             return g;
           }),
           py::arg("kp") = 0.7, py::arg("kr") = 2.5, py::arg("transient_gain") = 1.0, py::arg("transient_error") = 0.2)
      .def_static("paper", &TrackerGainsd::paper, "K_P = 0.7 I, k_r = 2.5.")
      .def_static("robot", &TrackerGainsd::robot,
                  "The Controller's default: K_P = I, k_r = 15 (one-way heading loop and turn in place at 3 rad/s), "
                  "5 times both from 6 cm of position error on.")
      .def_property(
          "kp", [](const TrackerGainsd& g) { return g.kp; },
          validatedSetterWith<TrackerGainsd>([](TrackerGainsd& g, const py::handle& v) { g.kp = mat2(v, "kp"); }))
      .def_property(
          "kr", [](const TrackerGainsd& g) { return g.kr; }, validatedSetter(&TrackerGainsd::kr))
      .def_property(
          "transient_gain", [](const TrackerGainsd& g) { return g.transient_gain; },
          validatedSetter(&TrackerGainsd::transient_gain),
          "The factor on K_P and k_r far from the reference (≥ 1; 1: constant gains, the paper's).")
      .def_property(
          "transient_error", [](const TrackerGainsd& g) { return g.transient_error; },
          validatedSetter(&TrackerGainsd::transient_error),
          "The position error [m] from which the gains are transient_gain times their own.")
      .def("__repr__",
           [](const TrackerGainsd& g) {
             return "TrackerGains(kp=" + fmt(g.kp) + ", kr=" + fmt(g.kr) +
                    (g.transient_gain == 1 ? std::string()
                                           : ", transient_gain=" + fmt(g.transient_gain) +
                                                 ", transient_error=" + fmt(g.transient_error)) +
                    ")";
           })
      .def(fieldPickleSince<2>(&TrackerGainsd::kp, &TrackerGainsd::kr, &TrackerGainsd::transient_gain,
                               &TrackerGainsd::transient_error));

  py::class_<TrackerOutputd>(m, "TrackerOutput", "The command (v, r) and every intermediate of the law.")
      .def_readonly("speed", &TrackerOutputd::speed, "v")
      .def_readonly("yaw_rate", &TrackerOutputd::yaw_rate, "r")
      .def_property_readonly(
          "u", [](const TrackerOutputd& o) { return toArray(o.u); }, "u, eq. (8)")
      .def_property_readonly("u_dot", [](const TrackerOutputd& o) { return toArray(o.u_dot); })
      .def_readonly("desired_heading", &TrackerOutputd::desired_heading, "R_d")
      .def_readonly("attitude_error", &TrackerOutputd::attitude_error, "e_R = sin θ̃")
      .def_readonly("trace", &TrackerOutputd::trace, "tr(R̃) = 2 cos θ̃")
      .def_readonly("desired_yaw_rate", &TrackerOutputd::desired_yaw_rate, "r_d")
      .def_readonly("status", &TrackerOutputd::status)
      .def("__repr__",
           [](const TrackerOutputd& o) {
             return "TrackerOutput(speed=" + fmt(o.speed) + ", yaw_rate=" + fmt(o.yaw_rate) +
                    ", attitude_error=" + fmt(o.attitude_error) + ", status=" + toString(o.status) + ")";
           })
      .def(fieldPickle(&TrackerOutputd::speed, &TrackerOutputd::yaw_rate, &TrackerOutputd::u, &TrackerOutputd::u_dot,
                       &TrackerOutputd::desired_heading, &TrackerOutputd::attitude_error, &TrackerOutputd::trace,
                       &TrackerOutputd::desired_yaw_rate, &TrackerOutputd::status));

  py::class_<GeometricTrackerd>(m, "GeometricTracker", "The geometric tracker on SO(2), eqs. (3), (8), (11).")
      .def(py::init<const TrackerGainsd&, double, HeadingMode>(),
           py::arg_v("gains", TrackerGainsd::paper(), "TrackerGains.paper()"),
           py::arg("minimum_speed") = GeometricTrackerd::defaultMinimumSpeed(),
           py::arg_v("mode", HeadingMode::kBidirectional, "HeadingMode.BIDIRECTIONAL"))
      .def_property_readonly("gains", &GeometricTrackerd::gains)
      .def_property_readonly("mode", &GeometricTrackerd::mode)
      .def_property_readonly("minimum_speed", &GeometricTrackerd::minimumSpeed)
      .def(
          "compute",
          [](const GeometricTrackerd& t, const py::handle& x, const py::handle& h, const py::handle& rp,
             const py::handle& rv, const py::handle& ra, const py::handle& d, const py::handle& dr,
             const py::handle& rh, double rr) {
            ReferenceState<double> ref = referenceState(rp, rv, ra);
            if (!rh.is_none()) {
              ref.has_heading = true;
              ref.heading = heading(rh, "reference_heading");
              ref.yaw_rate = rr;
            } else if (rr != 0) {
              throw InvalidArgument("reference_yaw_rate needs a reference_heading");
            }
            return t.compute(vec2(x, "position"), heading(h, "heading"), ref,
                             d.is_none() ? Vec2::Zero() : vec2(d, "disturbance_estimate"),
                             dr.is_none() ? Vec2::Zero() : vec2(dr, "disturbance_rate_estimate"));
          },
          py::arg("position"), py::arg("heading"), py::arg("reference_position"), py::arg("reference_velocity"),
          py::arg("reference_acceleration") = py::none(), py::arg("disturbance_estimate") = py::none(),
          py::arg("disturbance_rate_estimate") = py::none(), py::arg("reference_heading") = py::none(),
          py::arg("reference_yaw_rate") = 0.0,
          "The law at one instant; reference_heading [rad] and reference_yaw_rate [rad/s] for a reference that carries "
          "them (a turn in place).")
      .def(
          "compute_extended",
          [](const GeometricTrackerd& t, const py::handle& x, const py::handle& h, const py::handle& rp,
             const py::handle& rv, const py::handle& ra, const DisturbanceEstimated& estimate, const py::handle& held,
             bool hold) {
            const SO2d measured = heading(h, "heading");
            const SO2d kept = held.is_none() ? measured : heading(held, "held_heading");
            const Vec2 position = vec2(x, "position");
            const ReferenceState<double> ref = referenceState(rp, rv, ra);
            return t.compute(detail::CheckedInputs{}, position, measured, ref, estimate, kept,
                             hold ? HeadingHold::kAlways : HeadingHold::kWhenDegenerate);
          },
          py::arg("position"), py::arg("heading"), py::arg("reference_position"), py::arg("reference_velocity"),
          py::arg("reference_acceleration") = py::none(),
          py::arg_v("estimate", DisturbanceEstimated(), "DisturbanceEstimate()"), py::arg("held_heading") = py::none(),
          py::arg("hold") = false,
          "The law with an estimate beyond the paper's (δ = δ_w + ‖v‖ R c, θ̇ = (1 + s) r + b0 + b1 v), the fixed "
          "points of v and r_d solved in closed form.")
      .def(
          "compute_batch",
          [](const GeometricTrackerd& t, const py::handle& x, const py::handle& th, const py::handle& rp,
             const py::handle& rv, const py::handle& ra, const py::handle& d, const py::handle& dr) {
            const auto pos = rows2(x, "positions");
            const auto n = static_cast<py::ssize_t>(pos.size());
            const std::vector<double> ang = vec1(th, "headings");
            if (static_cast<py::ssize_t>(ang.size()) != n)
              throw py::value_error("headings must have shape (" + std::to_string(n) + ",), got (" +
                                    std::to_string(ang.size()) + ",)");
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
              speed(i) = o.speed;
              rate(i) = o.yaw_rate;
              er(i) = o.attitude_error;
              tr(i) = o.trace;
              rd(i) = o.desired_yaw_rate;
              u.row(i) = o.u.transpose();
              udot.row(i) = o.u_dot.transpose();
              status(i) = static_cast<int>(o.status);
            }
            py::gil_scoped_acquire acquire;
            py::dict out;
            out["speed"] = speed;
            out["yaw_rate"] = rate;
            out["attitude_error"] = er;
            out["trace"] = tr;
            out["desired_yaw_rate"] = rd;
            out["u"] = u;
            out["u_dot"] = udot;
            out["status"] = status;
            return out;
          },
          py::arg("positions"), py::arg("headings"), py::arg("reference_positions"), py::arg("reference_velocities"),
          py::arg("reference_accelerations") = py::none(), py::arg("disturbance_estimates") = py::none(),
          py::arg("disturbance_rate_estimates") = py::none(),
          "The law at n instants at once (arrays of shape (n, 2) and headings (n,)); returns a dict of arrays.")
      .def("__repr__",
           [](const GeometricTrackerd& t) {
             return "GeometricTracker(kp=" + fmt(t.gains().kp) + ", kr=" + fmt(t.gains().kr) + ")";
           })
      .def(py::pickle([](const GeometricTrackerd& t) { return py::make_tuple(t.gains(), t.minimumSpeed(), t.mode()); },
                      [](const py::tuple& state) {
                        const PickledState t(state, "GeometricTracker", {3});
                        return GeometricTrackerd(t[0].cast<TrackerGainsd>(), t[1].cast<double>(),
                                                 t[2].cast<HeadingMode>());
                      }));
}

}  // namespace unicycle_py
