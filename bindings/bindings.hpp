// What the binding's translation units share: conversions of NumPy arrays and Python objects
// (checked for shape and dtype, with errors that name the argument), the interruptible run of
// long C++ calls, and the declarations of the bind functions, one per header of the library.
#pragma once

#include <pybind11/eigen.h>
#include <pybind11/eval.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <unicycle/unicycle.hpp>

#include "fields.hpp"

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>
#include <type_traits>
#include <utility>

namespace unicycle_py {

namespace py = pybind11;
using namespace unicycle;
using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;
using RowsX2 = Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>;

inline std::string shapeText(const py::array& a) {
  std::ostringstream out;
  out << "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) out << (i ? ", " : "") << a.shape(i);
  out << (a.ndim() == 1 ? ",)" : ")");
  return out.str();
}

/// A real-valued array from any array-like; TypeError naming the argument otherwise.
inline py::array_t<double> realArray(const py::handle& obj, const char* name) {
  if (obj.is_none()) throw py::type_error(std::string(name) + " must be an array of real numbers, got None");
  py::array raw;
  try {
    raw = py::array::ensure(obj);
  } catch (const py::error_already_set&) {
  }
  if (!raw) throw py::type_error(std::string(name) + " must be an array of real numbers");
  const char kind = raw.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw py::type_error(std::string(name) + " must hold real numbers, got dtype " + std::string(py::str(raw.dtype())));
  return py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(raw);
}

inline Vec2 vec2(const py::handle& obj, const char* name) {
  const auto a = realArray(obj, name);
  if (a.ndim() != 1 || a.shape(0) != 2)
    throw py::value_error(std::string(name) + " must have shape (2,), got " + shapeText(a));
  return Vec2(a.at(0), a.at(1));
}

/// vec2(obj, name), or zero for None (an optional prior).
inline Vec2 vec2OrZero(const py::handle& obj, const char* name) {
  return obj.is_none() ? Vec2::Zero() : vec2(obj, name);
}

/// A 2x2 matrix, or a scalar s meaning s·I.
inline Mat2 mat2(const py::handle& obj, const char* name) {
  const auto a = realArray(obj, name);
  if (a.ndim() == 0) return Mat2::Identity() * a.at();
  if (a.ndim() != 2 || a.shape(0) != 2 || a.shape(1) != 2)
    throw py::value_error(std::string(name) + " must be a scalar or have shape (2, 2), got " + shapeText(a));
  Mat2 m;
  m << a.at(0, 0), a.at(0, 1), a.at(1, 0), a.at(1, 1);
  return m;
}

inline std::vector<double> vec1(const py::handle& obj, const char* name) {
  const auto a = realArray(obj, name);
  if (a.ndim() != 1) throw py::value_error(std::string(name) + " must have shape (n,), got " + shapeText(a));
  return std::vector<double>(a.data(), a.data() + a.shape(0));
}

inline std::vector<Vec2> rows2(const py::handle& obj, const char* name, py::ssize_t n = -1) {
  if (obj.is_none()) return {};
  const auto a = realArray(obj, name);
  if (a.ndim() != 2 || a.shape(1) != 2 || (n >= 0 && a.shape(0) != n))
    throw py::value_error(std::string(name) + " must have shape (" + (n >= 0 ? std::to_string(n) : "n") + ", 2), got " +
                          shapeText(a));
  std::vector<Vec2> out(static_cast<std::size_t>(a.shape(0)));
  for (py::ssize_t i = 0; i < a.shape(0); ++i) out[i] = Vec2(a.at(i, 0), a.at(i, 1));
  return out;
}

inline SO2d heading(const py::handle& obj, const char* name) {
  if (py::isinstance<SO2d>(obj)) return obj.cast<SO2d>();
  if (py::isinstance<py::float_>(obj) || py::isinstance<py::int_>(obj)) {
    const double a = obj.cast<double>();
    detail::requireFinite(name, a);
    return SO2d(a);
  }
  const auto arr = realArray(obj, name);
  if (arr.ndim() == 0) return SO2d(arr.at());
  return SO2d::fromMatrix(mat2(obj, name));
}

inline py::array_t<double> toArray(const Vec2& v) {
  py::array_t<double> a(2);
  a.mutable_at(0) = v.x();
  a.mutable_at(1) = v.y();
  return a;
}

inline std::string fmt(double x) {
  std::ostringstream out;
  out.precision(12);
  out << x;
  return out.str();
}
inline std::string fmt(const Vec2& v) { return "[" + fmt(v.x()) + ", " + fmt(v.y()) + "]"; }
inline std::string fmt(const Mat2& m) {
  return "[" + fmt(Vec2(m.row(0).transpose())) + ", " + fmt(Vec2(m.row(1).transpose())) + "]";
}

/// The name of a bound enum's value, as Python spells it (the names live in one place: the
/// py::enum_ that binds them).
template <class Enum>
std::string enumName(Enum value) {
  return py::cast(value).attr("name").template cast<std::string>();
}

inline py::list polesList(const std::array<std::complex<double>, 4>& p) {
  py::list out;
  for (const auto& z : p) out.append(z);
  return out;
}

inline ReferenceState<double> referenceState(const py::handle& position, const py::handle& velocity,
                                             const py::handle& acceleration) {
  ReferenceState<double> r;
  r.position = vec2(position, "reference_position");
  r.velocity = vec2(velocity, "reference_velocity");
  r.acceleration = vec2OrZero(acceleration, "reference_acceleration");
  return r;
}

template <class Ref>
py::dict evaluateMany(const Ref& ref, const py::handle& times, Side side) {
  const std::vector<double> t = vec1(times, "times");
  RowsX2 p(t.size(), 2), v(t.size(), 2), a(t.size(), 2);
  {
    py::gil_scoped_release release;  // t may hold millions of instants
    for (std::size_t i = 0; i < t.size(); ++i) {
      const auto s = ref.evaluate(t[i], side);
      p.row(i) = s.position.transpose();
      v.row(i) = s.velocity.transpose();
      a.row(i) = s.acceleration.transpose();
    }
  }
  py::dict out;
  out["position"] = p;
  out["velocity"] = v;
  out["acceleration"] = a;
  return out;
}

/// Runs work(RunControl&) (a long C++ run) on a worker thread while this thread waits without
/// the GIL and, every 50 ms, takes it to look for a signal (Ctrl-C: PyErr_CheckSignals) and to
/// call progress(done, total) when given (the run sets the total as it starts). A signal, or an exception from
/// progress, cancels the work at its next chunk, waits for it and is raised; an exception of the work is rethrown.
/// Where the system refuses the worker thread, the work runs here, without the checks.
template <class Work>
void runInterruptible(Work&& work, const py::handle& progress) {
  RunControl control;
  std::exception_ptr error;
  std::mutex mutex;
  std::condition_variable changed;
  bool finished = false;
  auto body = [&] {
    try {
      work(control);
    } catch (...) {
      error = std::current_exception();
    }
    {
      std::lock_guard<std::mutex> lock(mutex);
      finished = true;
    }
    changed.notify_all();
  };
  std::thread worker;
  try {
    worker = std::thread(body);
  } catch (const std::system_error&) {
    py::gil_scoped_release release;
    body();
  }
  std::unique_ptr<py::error_already_set> raised;
  if (worker.joinable()) {
    for (;;) {
      bool done;
      {
        py::gil_scoped_release release;
        std::unique_lock<std::mutex> lock(mutex);
        done = changed.wait_for(lock, std::chrono::milliseconds(50), [&] { return finished; });
      }
      if (done) break;
      if (PyErr_CheckSignals() != 0) {
        raised = std::make_unique<py::error_already_set>();
        break;
      }
      if (!progress.is_none()) {
        try {
          progress(control.done.load(), control.total.load());
        } catch (py::error_already_set& e) {
          raised = std::make_unique<py::error_already_set>(std::move(e));
          break;
        }
      }
    }
    if (raised) control.cancel = true;
    {
      py::gil_scoped_release release;
      worker.join();
    }
  }
  if (raised) throw std::move(*raised);
  if (error) std::rethrow_exception(error);
  if (!progress.is_none()) progress(control.total.load(), control.total.load());
}

/// The columns every log has, as read-only NumPy arrays.
template <class Log, class Class>
void bindLogColumns(Class& c) {
  c.def_readonly("time", &Log::time)
      .def_readonly("position", &Log::position)
      .def_readonly("heading", &Log::heading)
      .def_readonly("reference", &Log::reference)
      .def_readonly("attitude_error", &Log::attitude_error)
      .def_readonly("speed", &Log::speed)
      .def_readonly("yaw_rate", &Log::yaw_rate)
      .def_readonly("disturbance", &Log::disturbance)
      .def_readonly("estimate", &Log::estimate)
      .def_readonly("status", &Log::status)
      .def("__len__", &Log::size);
}
template <class Class>
void bindLogColumns(Class& c) {
  bindLogColumns<typename Class::type>(c);
}

/// Pickling of the common columns: state and restore.
inline py::tuple logState(const SimulationLog<double>& l) {
  return py::make_tuple(l.time, l.position, l.heading, l.reference, l.attitude_error, l.speed, l.yaw_rate,
                        l.disturbance, l.estimate, l.status);
}
/// Throws a ValueError unless a restored log's column has the rows of its time column.
inline void requireLogRows(const char* what, const char* column, Eigen::Index rows, Eigen::Index time_rows) {
  if (rows != time_rows)
    throw py::value_error(std::string("pickled ") + what + " state: " + column + " has " + std::to_string(rows) +
                          " rows, time has " + std::to_string(time_rows));
}
/// A log from logState's tuple; every column must have the time's rows.
inline void restoreLog(SimulationLog<double>& l, const py::tuple& state) {
  const PickledState t(state, "SimulationLog", {10});
  l.time = t[0].cast<Eigen::VectorXd>();
  l.position = t[1].cast<RowsX2>();
  l.heading = t[2].cast<Eigen::VectorXd>();
  l.reference = t[3].cast<RowsX2>();
  l.attitude_error = t[4].cast<Eigen::VectorXd>();
  l.speed = t[5].cast<Eigen::VectorXd>();
  l.yaw_rate = t[6].cast<Eigen::VectorXd>();
  l.disturbance = t[7].cast<RowsX2>();
  l.estimate = t[8].cast<RowsX2>();
  l.status = t[9].cast<Eigen::VectorXi>();
  const std::pair<const char*, Eigen::Index> columns[] = {{"position", l.position.rows()},
                                                          {"heading", l.heading.size()},
                                                          {"reference", l.reference.rows()},
                                                          {"attitude_error", l.attitude_error.size()},
                                                          {"speed", l.speed.size()},
                                                          {"yaw_rate", l.yaw_rate.size()},
                                                          {"disturbance", l.disturbance.rows()},
                                                          {"estimate", l.estimate.rows()},
                                                          {"status", l.status.size()}};
  for (const auto& [name, rows] : columns) requireLogRows("SimulationLog", name, rows, l.time.size());
}

// --- What the Controller's and the simulations' bindings share -----------------------------

inline double limitArg(const py::handle& value, const char* name) {
  if (value.is_none()) return std::numeric_limits<double>::infinity();
  const auto a = realArray(value, name);
  if (a.ndim() != 0 && a.size() != 1) throw py::value_error(std::string(name) + " must be a scalar");
  return a.size() == 1 ? *a.data() : a.at();
}

/// The controller as Python sees it: the C++ Controller, optionally with a reference it holds.
struct PyController {
  Controllerd controller;
  std::optional<Referenced> reference;
};

inline CommandLimitsd makeLimits(const py::handle& v, const py::handle& r, const py::handle& w, double b, double rho,
                                 const py::handle& a, const py::handle& alpha) {
  CommandLimitsd l;
  l.max_speed = limitArg(v, "max_speed");
  l.max_yaw_rate = limitArg(r, "max_yaw_rate");
  l.max_wheel_speed = limitArg(w, "max_wheel_speed");
  l.track_width = b;
  l.wheel_radius = rho;
  l.max_acceleration = limitArg(a, "max_acceleration");
  l.max_yaw_acceleration = limitArg(alpha, "max_yaw_acceleration");
  detail::require(l.validate());
  return l;
}

inline py::object optionalLimit(double x) {
  return std::isfinite(x) ? py::object(py::float_(x)) : py::object(py::none());
}

inline std::optional<Referenced> toReference(const py::handle& obj) {
  if (obj.is_none()) return std::nullopt;
  if (py::isinstance<PiecewisePolynomiald>(obj)) return Referenced(obj.cast<PiecewisePolynomiald>());
  if (py::isinstance<Circled>(obj)) return Referenced(obj.cast<Circled>());
  throw py::type_error("reference must be a PiecewisePolynomial or a Circle, got " +
                       std::string(py::str(py::type::of(obj).attr("__name__"))));
}

/// toReference's inverse: the Python object of a reference (None for none).
inline py::object fromReference(const std::optional<Referenced>& reference) {
  if (!reference) return py::none();
  return std::visit([](const auto& r) { return py::cast(r); }, reference->variant());
}

/// A reference that must be given: TypeError naming the argument for None or another type.
inline Referenced requireReference(const py::handle& obj) {
  if (obj.is_none()) throw py::type_error("reference must be a PiecewisePolynomial or a Circle, got None");
  return *toReference(obj);
}

/// A seed for the noise: a whole number in [0, 2^53] (every such number is exact in a double).
inline unsigned long long seedValue(double x, const char* name) {
  if (!(x >= 0 && x <= 9007199254740992.0) || std::floor(x) != x)
    throw py::value_error(std::string(name) + " must be whole numbers in [0, 2^53], got " + fmt(x));
  return static_cast<unsigned long long>(x);
}

/// A measured heading for a per-step call: an SO2, an angle, or a 2x2 matrix. Values that are
/// not a rotation are passed on so that the controller reports a fault status (never throws).
/// A matrix must have a rotation's form [[c, −s], [s, c]] to within `tolerance` (the
/// controller's heading_tolerance); its norm ‖(c, s)‖ is then the controller's to check, with
/// the same tolerance as for any other heading.
inline SO2d measuredHeading(const py::handle& h, double tolerance) {
  if (py::isinstance<SO2d>(h)) return h.cast<SO2d>();
  const auto a = realArray(h, "heading");
  if (a.ndim() == 0 || a.size() == 1) return SO2d(a.ndim() == 0 ? a.at() : *a.data());
  const Mat2 m = mat2(h, "heading");
  if (!detail::allFinite(m)) return SO2d::fromCosSinUnchecked(std::numeric_limits<double>::quiet_NaN(), 0.0);
  if (!(std::abs(m(0, 0) - m(1, 1)) <= tolerance && std::abs(m(0, 1) + m(1, 0)) <= tolerance))
    return SO2d::fromCosSinUnchecked(2.0, 0.0);  // not a rotation: INVALID_HEADING
  return SO2d::fromCosSinUnchecked((m(0, 0) + m(1, 1)) / 2, (m(1, 0) - m(0, 1)) / 2);
}

/// compute() of a stateless baseline: (v, r, status) at one instant.
template <class Law>
py::tuple baselineCompute(const Law& law, const py::handle& x, const py::handle& h, const py::handle& rp,
                          const py::handle& rv, const py::handle& ra, unicycle::Direction direction) {
  unicycle::ReferenceState<double> reference = referenceState(rp, rv, ra);
  reference.direction = direction;
  const auto o = law.compute(vec2(x, "position"), heading(h, "heading"), reference);
  return py::make_tuple(o.speed, o.yaw_rate, o.status);
}

/// The extended estimator's state as a tuple of its fields, and back (checked by restore()); a
/// state of 10 fields (before the yaw scale) loads with ŝ = 0, one of 12 (before the actuator
/// lag) with τ̂ = 0. Defined in bind_estimator.cpp.
py::tuple extendedState(const SampledExtendedEstimatord::Snapshot& s);
SampledExtendedEstimatord::Snapshot extendedStateFrom(const py::handle& state);

// --- One bind function per header, called in this order by module.cpp ----------------------
void bindCommon(py::module_& m);
void bindSo2(py::module_& m);
void bindEstimator(py::module_& m);
void bindTracker(py::module_& m);
void bindPlant(py::module_& m);
void bindReference(py::module_& m);
void bindSimulation(py::module_& m);
void bindLimits(py::module_& m);
void bindBaselines(py::module_& m);
void bindBehaviours(py::module_& m);
void bindController(py::module_& m);
void bindControllerBank(py::module_& m);
void bindSampledSimulation(py::module_& m);
void bindBatch(py::module_& m);
void bindTrajectory(py::module_& m);
void bindYawRateFilter(py::module_& m);

}  // namespace unicycle_py
