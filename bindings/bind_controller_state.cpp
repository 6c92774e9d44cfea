// unicycle._core: The Controller's pickled state (controller/state.hpp): every field of
// ControllerState by its name, with a version; the tuples of version 1 are read as well.
#include "controller_state.hpp"

namespace unicycle_py {

/// The version of the named state: (version, {field: value}), every field of ControllerState by
/// its name. Version 1 is the tuple of 12 to 24 fields (controllerFromTuple).
constexpr int kControllerStateVersion = 4;
/// The fields version 3 added (progress regulation); a version-2 state takes them at rest.
bool addedInVersion3(const char* name) {
  const std::string n(name);
  return n == "progress_time" || n == "progress_rate" || n == "paused" || n == "progress_position" ||
         n == "progress_commanded" || n == "progress_made" || n == "progress_stalled";
}
/// The fields version 4 added (traction monitoring); an older state takes them at rest.
bool addedInVersion4(const char* name) { return std::string(name).rfind("traction_", 0) == 0; }

template <class T>
py::object fieldToPython(const T& value) {
  return py::cast(value);
}
template <class T, std::size_t N>
py::object fieldToPython(const std::array<T, N>& values) {
  py::list out;
  for (const auto& v : values) out.append(v);
  return std::move(out);
}
template <class T>
void fieldFromPython(const py::handle& value, const char* name, T& out) {
  try {
    out = value.cast<T>();
  } catch (const py::cast_error&) {
    throw py::value_error(std::string("pickled Controller state: ") + name + " has the wrong type");
  }
}
template <class T, std::size_t N>
void fieldFromPython(const py::handle& value, const char* name, std::array<T, N>& out) {
  const auto list = value.cast<py::list>();
  if (list.size() != N)
    throw py::value_error(std::string("pickled Controller state: ") + name + " must have " + std::to_string(N) +
                          " entries, got " + std::to_string(list.size()));
  for (std::size_t i = 0; i < N; ++i) fieldFromPython(list[i], name, out[i]);
}

py::tuple controllerState(const PyController& p) {
  const Controllerd::Snapshot s = p.controller.snapshot();
  py::dict fields;
  fields["config"] = p.controller.config();
  fields["reference"] = fromReference(p.reference);
  fields["estimator"] =
      py::make_tuple(Eigen::Vector4d(s.estimator.estimate), s.estimator.position, s.estimator.heading);
  fields["extended"] = extendedState(s.extended);
  ControllerMemory<double>::forEachField(
      s, [&](const char* name, const auto& field) { fields[name] = fieldToPython(field); });
  return py::make_tuple(kControllerStateVersion, fields);
}

bool isNamedState(const py::tuple& state) { return state.size() == 2 && py::isinstance<py::dict>(state[1]); }

/// A Controller from its named state; a field missing or unknown, or a version newer than this
/// release reads, is refused with a ValueError naming it, and the restored state is validated.
PyController controllerFromNamedState(const py::tuple& state) {
  const int version = state[0].cast<int>();
  if (version < 2 || version > kControllerStateVersion)
    throw py::value_error("pickled Controller state has version " + std::to_string(version) +
                          "; this release reads versions 1 to " + std::to_string(kControllerStateVersion));
  const auto fields = state[1].cast<py::dict>();
  py::set read;  // the names taken, to tell the ones this release does not know
  auto field = [&](const char* name) -> py::object {
    if (!fields.contains(name)) throw py::value_error(std::string("pickled Controller state lacks the field ") + name);
    read.add(name);
    return fields[name];
  };
  PyController p{Controllerd(field("config").cast<ControllerConfigd>()), toReference(field("reference"))};
  Controllerd::Snapshot s;
  const auto estimator = field("estimator").cast<py::tuple>();
  if (estimator.size() != 3) throw py::value_error("pickled Controller state: estimator must have 3 fields");
  s.estimator = {estimator[0].cast<Eigen::Vector4d>(), estimator[1].cast<Vec2>(), estimator[2].cast<SO2d>()};
  s.extended = extendedStateFrom(field("extended"));
  ControllerMemory<double>::forEachField(s, [&](const char* name, auto& value) {
    if (version < 3 && addedInVersion3(name)) return;  // at rest: the defaults of Snapshot
    if (version < 4 && addedInVersion4(name)) return;
    fieldFromPython(field(name), name, value);
  });
  if (read.size() != fields.size()) {
    std::string unknown;
    for (const auto& item : fields)
      if (!read.contains(item.first)) unknown += (unknown.empty() ? "" : ", ") + item.first.cast<std::string>();
    throw py::value_error("pickled Controller state has fields this release does not know: " + unknown);
  }
  p.controller.restore(s);
  return p;
}

/// A Controller from the tuple of 12 to 24 fields that the releases before the named state wrote.
PyController controllerFromTuple(const py::tuple& state) {
  const PickledState t(state, "Controller", {12, 13, 15, 18, 19, 21, 22, 24});
  PyController p{Controllerd(t[0].cast<ControllerConfigd>()), toReference(t[1])};
  Controllerd::Snapshot s;
  s.estimator = {t[2].cast<Eigen::Vector4d>(), t[3].cast<Vec2>(), t[4].cast<SO2d>()};
  const auto pipeline = t[5].cast<py::list>();
  for (std::size_t i = 0; i < s.pipeline.size(); ++i) s.pipeline[i] = pipeline[i].cast<Commandd>();
  s.head = t[6].cast<int>();
  s.held = t[7].cast<SO2d>();
  s.anchored = t[8].cast<bool>();
  s.stopped = t[9].cast<bool>();
  s.xi = t[10].cast<double>();
  s.xi_started = t[11].cast<bool>();
  if (t.has(13)) s.last_time = t[12].cast<double>();
  if (t.has(15)) {
    s.extended = extendedStateFrom(t[13]);
    s.estimates_held = t[14].cast<bool>();
  } else {
    s.extended = p.controller.snapshot().extended;
  }
  if (t.has(18)) {
    s.direction = t[15].cast<Direction>();
    s.travel = t[16].cast<Vec2>();
    s.rest_time = t[17].cast<double>();
  }
  if (t.has(19)) s.yaw_feedforward = t[18].cast<double>();
  if (t.has(21)) {
    s.reference_acceleration = t[19].cast<Vec2>();
    s.reference_acceleration_known = t[20].cast<bool>();
  }
  if (t.has(22)) s.yaw_filter_stage = t[21].cast<double>();
  if (t.has(24)) {
    s.yaw_lead = t[22].cast<double>();
    s.reference_rate = t[23].cast<double>();
  }
  p.controller.restore(s);
  return p;
}

}  // namespace unicycle_py
