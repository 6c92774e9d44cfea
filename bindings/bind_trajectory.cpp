// unicycle._core: Paths to trajectories (trajectory.hpp).
#include "bindings.hpp"

namespace unicycle_py {

namespace {

/// Poses as an (n, 3) array of x, y, heading [rad].
/// Poses as an (n, 3) array of x, y, heading [rad]. Inner rows may all leave their heading NaN:
/// points as WPILib users give them, whose headings posesThrough chooses (`chosen` then true).
std::vector<Pose<double>> posesArg(const py::handle& obj, bool* chosen = nullptr) {
  const auto a = realArray(obj, "poses");
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw py::value_error("poses must have shape (n, 3): x, y, heading per row, got " + shapeText(a));
  const py::ssize_t n = a.shape(0);
  py::ssize_t missing = 0;
  for (py::ssize_t i = 1; i + 1 < n; ++i) missing += std::isnan(a.at(i, 2)) ? 1 : 0;
  const bool points = chosen && n > 2 && missing == n - 2;
  if (chosen) *chosen = points;
  std::vector<Pose<double>> poses(static_cast<std::size_t>(n));
  std::vector<Vec2> inner;
  for (py::ssize_t i = 0; i < n; ++i) {
    const bool end = i == 0 || i + 1 == n;
    if (points && !end) {
      inner.emplace_back(a.at(i, 0), a.at(i, 1));
      continue;
    }
    if (!std::isfinite(a.at(i, 2)))
      throw InvalidArgument("poses[" + std::to_string(i) + "].heading must be finite, got " + fmt(a.at(i, 2)) +
                            (end || !chosen ? "" : " (inner points may leave their headings NaN, all of them)"));
    poses[static_cast<std::size_t>(i)] = {Vec2(a.at(i, 0), a.at(i, 1)), SO2d(a.at(i, 2))};
  }
  if (points) return posesThrough(poses.front(), inner, poses.back());
  return poses;
}

/// The trajectory through `poses` whose inner headings posesThrough chose (trajectoryThrough).
Trajectoryd through(const std::vector<Pose<double>>& poses, const TrajectoryConstraintsd& constraints) {
  std::vector<Vec2> points;
  for (std::size_t i = 1; i + 1 < poses.size(); ++i) points.push_back(poses[i].position);
  return trajectoryThrough(poses.front(), points, poses.back(), constraints);
}

/// The constraints for poses whose inner headings were chosen: shaped for time (optimize_shape).
TrajectoryConstraintsd shapedIfChosen(TrajectoryConstraintsd constraints, bool chosen) {
  if (chosen) constraints.optimize_shape = true;
  return constraints;
}

/// Poses as an (n, 3) array of x, y, heading [rad].
py::array_t<double> posesArray(const std::vector<Pose<double>>& poses) {
  py::array_t<double> a({static_cast<py::ssize_t>(poses.size()), py::ssize_t(3)});
  for (std::size_t i = 0; i < poses.size(); ++i) {
    a.mutable_at(i, 0) = poses[i].position.x();
    a.mutable_at(i, 1) = poses[i].position.y();
    a.mutable_at(i, 2) = poses[i].heading.angle();
  }
  return a;
}

/// A 1-D NumPy array holding a copy of `values`.
py::array_t<double> doubles(const std::vector<double>& values) {
  return py::array_t<double>(static_cast<py::ssize_t>(values.size()), values.data());
}

/// A route's profile as the robot drives it, leg after leg (the sample where two legs meet once):
/// each drive's samples with the robot's heading and signed speed, each turn on 64 intervals.
py::dict routeSamples(const Routed& route) {
  std::vector<double> t, leg, x, y, heading, v, r, k, a;
  auto push = [&](double time, std::size_t index, const Vec2& p, double h, double speed, double yaw, double kappa,
                  double accel) {
    if (!t.empty() && time <= t.back()) return;  // where two legs meet
    t.push_back(time);
    leg.push_back(double(index));
    x.push_back(p.x());
    y.push_back(p.y());
    heading.push_back(h);
    v.push_back(speed);
    r.push_back(yaw);
    k.push_back(kappa);
    a.push_back(accel);
  };
  for (std::size_t i = 0; i < route.legs().size(); ++i) {
    const auto& l = route.legs()[i];
    if (l.kind == Routed::Kind::kTurn) {
      const TurnInPlaced& turn = route.turns()[l.index];
      for (int j = 0; j <= 64; ++j) {
        const double tau = l.duration * j / 64;
        double phi, rate, accel;
        turn.profile(tau, phi, rate, accel);
        push(l.start + tau, i, turn.position(), (turn.startHeading() * SO2d(phi)).angle(), 0, rate, 0, 0);
      }
      continue;
    }
    const Trajectoryd& drive = route.drives()[l.index];
    const double sign = drive.direction() == Direction::kBackward ? -1 : 1;
    for (const auto& q : drive.samples()) {
      push(l.start + q.t, i, drive.position(q), drive.facing(q).angle(), sign * q.speed, q.speed * q.curvature,
           sign * q.curvature, sign * q.acceleration);
    }
  }
  py::dict out;
  out["t"] = doubles(t);
  out["leg"] = doubles(leg).attr("astype")("int64");
  out["x"] = doubles(x);
  out["y"] = doubles(y);
  out["heading"] = doubles(heading);
  out["speed"] = doubles(v);
  out["yaw_rate"] = doubles(r);
  out["curvature"] = doubles(k);
  out["acceleration"] = doubles(a);
  return out;
}

}  // namespace

void bindTrajectory(py::module_& m) {
  m.def(
      "round_corners",
      [](const py::handle& points, double max_deviation) {
        const RoundedCorners<double> r = roundCorners<double>(rows2(points, "points"), max_deviation);
        py::dict out;
        out["poses"] = posesArray(r.poses);
        out["deviation"] = doubles(r.deviation);
        out["cut"] = doubles(r.cut);
        return out;
      },
      py::arg("points"), py::arg("max_deviation"),
      "A polyline's corners turned for a Trajectory: points (n, 2) to a dict of poses (m, 3) (each corner two poses, "
      "`cut` before and after it along its segments), and per inner point the deviation [m] by which the path passes "
      "it (at most max_deviation; less where a segment is short: a corner takes at most 45 % of each) and the cut "
      "[m].");
  using C = TrajectoryConstraintsd;
  py::class_<C>(m, "TrajectoryConstraints",
                "The limits a trajectory is timed under; None means no such limit (speed, acceleration and "
                "deceleration are required).")
      .def(py::init([](double v, double a, double d, const py::handle& ac, const py::handle& r, const py::handle& w,
                       double b, double rho, double v0, double v1, double step, bool reversed, const py::handle& yaw_a,
                       bool optimize_shape) {
             C c;
             c.reversed = reversed;
             c.max_speed = v;
             c.max_acceleration = a;
             c.max_deceleration = d;
             c.max_centripetal_acceleration = limitArg(ac, "max_centripetal_acceleration");
             c.max_yaw_rate = limitArg(r, "max_yaw_rate");
             c.max_wheel_speed = limitArg(w, "max_wheel_speed");
             c.max_yaw_acceleration = limitArg(yaw_a, "max_yaw_acceleration");
             c.optimize_shape = optimize_shape;
             c.track_width = b;
             c.wheel_radius = rho;
             c.start_speed = v0;
             c.end_speed = v1;
             c.step = step;
             detail::require(c.validate());
             return c;
           }),
           py::arg("max_speed") = 1.0, py::arg("max_acceleration") = 1.0, py::arg("max_deceleration") = 1.0,
           py::arg("max_centripetal_acceleration") = py::none(), py::arg("max_yaw_rate") = py::none(),
           py::arg("max_wheel_speed") = py::none(), py::arg("track_width") = 0.3, py::arg("wheel_radius") = 0.05,
           py::arg("start_speed") = 0.0, py::arg("end_speed") = 0.0, py::arg("step") = 0.01,
           py::arg("reversed") = false, py::arg("max_yaw_acceleration") = py::none(), py::arg("optimize_shape") = false)
      .def_readwrite("reversed", &C::reversed, "The robot drives the path backwards (the reference says BACKWARD).")
      .def_readwrite(
          "optimize_shape", &C::optimize_shape,
          "Shape the path for time: each inner pose's curvature and each segment's tangent length chosen for "
          "the shortest duration (tens of ms for 100 poses), the curvature still continuous.")
      .def_property("max_speed", fieldGetter(&C::max_speed), validatedSetter(&C::max_speed))
      .def_property("max_acceleration", fieldGetter(&C::max_acceleration), validatedSetter(&C::max_acceleration))
      .def_property("max_deceleration", fieldGetter(&C::max_deceleration), validatedSetter(&C::max_deceleration))
      .def_property(
          "max_centripetal_acceleration", [](const C& c) { return optionalLimit(c.max_centripetal_acceleration); },
          validatedSetterWith<C>([](C& c, const py::handle& v) {
            c.max_centripetal_acceleration = limitArg(v, "max_centripetal_acceleration");
          }))
      .def_property(
          "max_yaw_rate", [](const C& c) { return optionalLimit(c.max_yaw_rate); },
          validatedSetterWith<C>([](C& c, const py::handle& v) { c.max_yaw_rate = limitArg(v, "max_yaw_rate"); }))
      .def_property(
          "max_wheel_speed", [](const C& c) { return optionalLimit(c.max_wheel_speed); },
          validatedSetterWith<C>([](C& c, const py::handle& v) { c.max_wheel_speed = limitArg(v, "max_wheel_speed"); }))
      .def_property(
          "max_yaw_acceleration", [](const C& c) { return optionalLimit(c.max_yaw_acceleration); },
          validatedSetterWith<C>(
              [](C& c, const py::handle& v) { c.max_yaw_acceleration = limitArg(v, "max_yaw_acceleration"); }),
          "The largest yaw acceleration in a turn in place [rad/s²] (a Route); None: each wheel within "
          "max_acceleration "
          "and max_deceleration.")
      .def_property("track_width", fieldGetter(&C::track_width), validatedSetter(&C::track_width))
      .def_property("wheel_radius", fieldGetter(&C::wheel_radius), validatedSetter(&C::wheel_radius))
      .def_property("start_speed", fieldGetter(&C::start_speed), validatedSetter(&C::start_speed))
      .def_property("end_speed", fieldGetter(&C::end_speed), validatedSetter(&C::end_speed))
      .def_property("step", fieldGetter(&C::step), validatedSetter(&C::step))
      .def("__repr__",
           [](const C& c) {
             return "TrajectoryConstraints(max_speed=" + fmt(c.max_speed) +
                    ", max_acceleration=" + fmt(c.max_acceleration) + ", max_deceleration=" + fmt(c.max_deceleration) +
                    ", max_centripetal_acceleration=" + fmt(c.max_centripetal_acceleration) + ", step=" + fmt(c.step) +
                    ")";
           })
      .def(fieldPickle(&C::max_speed, &C::max_acceleration, &C::max_deceleration, &C::max_centripetal_acceleration,
                       &C::max_yaw_rate, &C::max_wheel_speed, &C::track_width, &C::wheel_radius, &C::start_speed,
                       &C::end_speed, &C::step, &C::reversed, &C::max_yaw_acceleration, &C::optimize_shape));

  py::class_<Trajectoryd>(m, "Trajectory",
                          "A curvature-continuous path through poses (quintic Hermite), timed under constraints by "
                          "the forward-backward pass: the fastest profile that meets them at every sample.")
      .def(py::init([](const py::handle& poses, const C& constraints) {
             bool chosen = false;
             auto p = posesArg(poses, &chosen);
             return chosen ? through(p, constraints) : Trajectoryd(p, constraints);
           }),
           py::arg("poses"), py::arg_v("constraints", C(), "TrajectoryConstraints()"),
           "poses: (n, 3) array of x, y, heading [rad], the heading the direction of travel. Inner rows may all "
           "leave the heading NaN (a start pose, points, an end pose, as WPILib takes them): the headings are then "
           "those of WPILib's spline through the points, and of the shape searched for time (optimize_shape) and "
           "WPILib's clamped cubic the trajectory takes the faster.")
      .def_property_readonly("duration", &Trajectoryd::duration)
      .def_property_readonly("length", &Trajectoryd::length)
      .def_property_readonly("constraints", &Trajectoryd::constraints)
      .def_property_readonly(
          "poses", [](const Trajectoryd& tr) { return posesArray(tr.poses()); },
          "The poses the path goes through, (n, 3): x, y, heading (the headings chosen where they were left NaN).")
      .def_property_readonly(
          "pose_curvatures", [](const Trajectoryd& tr) { return doubles(tr.path().curvatures()); },
          "The path's curvature at each pose [1/m] (0 unless shaped for time).")
      .def_property_readonly(
          "tangent_scales", [](const Trajectoryd& tr) { return doubles(tr.path().scales()); },
          "Each segment's tangent length over its chord (1.2 unless shaped for time).")
      .def_property_readonly(
          "samples",
          [](const Trajectoryd& tr) {
            const auto& s = tr.samples();
            const auto n = static_cast<py::ssize_t>(s.size());
            py::array_t<double> t(n), arc(n), x(n), y(n), heading(n), v(n), r(n), k(n), a(n);
            for (py::ssize_t i = 0; i < n; ++i) {
              const auto& q = s[static_cast<std::size_t>(i)];
              const Vec2 p = tr.position(q);
              t.mutable_at(i) = q.t;
              arc.mutable_at(i) = q.s;
              x.mutable_at(i) = p.x();
              y.mutable_at(i) = p.y();
              heading.mutable_at(i) = tr.heading(q).angle();
              v.mutable_at(i) = q.speed;
              r.mutable_at(i) = q.speed * q.curvature;
              k.mutable_at(i) = q.curvature;
              a.mutable_at(i) = q.acceleration;
            }
            py::dict out;
            out["t"] = t;
            out["s"] = arc;
            out["x"] = x;
            out["y"] = y;
            out["heading"] = heading;
            out["speed"] = v;
            out["yaw_rate"] = r;
            out["curvature"] = k;
            out["acceleration"] = a;
            return out;
          },
          "The profile: arrays t, s (arc length), x, y, heading, speed, yaw_rate, curvature and acceleration (the "
          "tangential acceleration over the interval that starts at each sample).")
      .def(
          "evaluate", [](const Trajectoryd& tr, double t) { return tr.evaluate(t); }, py::arg("t"))
      .def("reference", &Trajectoryd::reference,
           "The trajectory as a PiecewisePolynomial (quintic Hermite through every sample), for the Controller, the "
           "simulations and batch_simulate.")
      .def(py::pickle(
          [](const Trajectoryd& tr) {
            return py::make_tuple(posesArray(tr.poses()), tr.constraints(), tr.path().isCubic());
          },
          [](const py::tuple& state) {
            // (poses, constraints), and whether the path is WPILib's cubic through the poses
            const PickledState t(state, "Trajectory", {2, 3});
            const auto poses = posesArg(t[0]);
            if (t.has(3) && t[2].cast<bool>()) return through(poses, t[1].cast<C>());
            return Trajectoryd(poses, t[1].cast<C>());
          }))
      .def("__repr__", [](const Trajectoryd& tr) {
        return "Trajectory(length=" + fmt(tr.length()) + ", duration=" + fmt(tr.duration()) +
               ", samples=" + std::to_string(tr.samples().size()) + ")";
      });

  py::enum_<Routed::Kind>(m, "LegKind", "A leg of a Route: a drive (forwards or backwards) or a turn in place.")
      .value("DRIVE", Routed::Kind::kDrive)
      .value("TURN", Routed::Kind::kTurn);
  py::class_<Routed>(m, "Route",
                     "A route through the robot's poses as a planner gives them (the heading is the way the robot "
                     "faces): consecutive poses at one point are a turn in place, a segment whose chord points against "
                     "the poses is driven backwards, and each leg is timed under the constraints (turns under "
                     "max_yaw_rate and max_yaw_acceleration, each wheel within the centre's limits).")
      .def(py::init([](const py::handle& poses, const C& constraints) {
             bool chosen = false;
             auto p = posesArg(poses, &chosen);
             return Routed(p, shapedIfChosen(constraints, chosen), chosen);
           }),
           py::arg("poses"), py::arg_v("constraints", C(), "TrajectoryConstraints()"),
           "poses: (n, 3) array of x, y, heading [rad], the heading the way the robot faces; inner rows may all "
           "leave it NaN, as for Trajectory.")
      .def_property_readonly("duration", &Routed::duration)
      .def_property_readonly("constraints", &Routed::constraints)
      .def_property_readonly("poses", [](const Routed& r) { return posesArray(r.poses()); })
      .def_property_readonly(
          "length",
          [](const Routed& r) {
            double total = 0;
            for (const auto& d : r.drives()) total += d.length();
            return total;
          },
          "The distance driven [m] (turns in place add none).")
      .def_property_readonly(
          "legs",
          [](const Routed& r) {
            py::list out;
            for (const auto& leg : r.legs()) {
              py::dict d;
              d["kind"] = leg.kind;
              d["start"] = leg.start;
              d["duration"] = leg.duration;
              d["first_pose"] = leg.first_pose;
              d["last_pose"] = leg.last_pose;
              if (leg.kind == Routed::Kind::kDrive) {
                d["direction"] = r.drives()[leg.index].direction();
                d["length"] = r.drives()[leg.index].length();
              } else {
                d["angle"] = r.turns()[leg.index].angle();
                d["peak_yaw_rate"] = r.turns()[leg.index].peakRate();
              }
              out.append(d);
            }
            return out;
          },
          "Per leg a dict: kind, start, duration, first_pose, last_pose, and direction and length (a drive) or "
          "angle and peak_yaw_rate (a turn).")
      .def_property_readonly("samples", &routeSamples,
                             "The profile as the robot drives it: arrays t, leg, x, y, heading (the robot's), speed "
                             "(negative backwards), yaw_rate, curvature (of the robot's heading over its signed "
                             "distance, so that speed × curvature is the yaw rate; 0 in a turn in place, where the yaw "
                             "rate says the turn) and "
                             "acceleration (signed as the speed).")
      .def("evaluate", &Routed::evaluate, py::arg("t"), py::arg_v("side", Side::kLeft, "Side.LEFT"))
      .def("reference", &Routed::reference,
           "The route as a PiecewisePolynomial (each drive's direction, each turn's heading), for the Controller, the "
           "simulations and batch_simulate.")
      .def(py::pickle(
          [](const Routed& r) { return py::make_tuple(posesArray(r.poses()), r.constraints(), r.throughPoints()); },
          [](const py::tuple& state) {
            // (poses, constraints), and whether the poses' inner headings were chosen
            const PickledState t(state, "Route", {2, 3});
            return Routed(posesArg(t[0]), t[1].cast<C>(), t.has(3) && t[2].cast<bool>());
          }))
      .def("__repr__", [](const Routed& r) {
        return "Route(legs=" + std::to_string(r.legs().size()) + ", duration=" + fmt(r.duration()) + ")";
      });
}

}  // namespace unicycle_py
