// Conversions shared by the binding's translation units: NumPy arrays in, checked for shape
// and dtype with errors that name the argument.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/eigen.h>
#include <pybind11/eval.h>

#include <unicycle/unicycle.hpp>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <sstream>
#include <thread>

namespace py = pybind11;
using namespace unicycle;
using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;
using RowsX2 = Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>;

namespace unicycle_py {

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
    throw py::type_error(std::string(name) + " must hold real numbers, got dtype " +
                         std::string(py::str(raw.dtype())));
  return py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(raw);
}

inline Vec2 vec2(const py::handle& obj, const char* name) {
  const auto a = realArray(obj, name);
  if (a.ndim() != 1 || a.shape(0) != 2)
    throw py::value_error(std::string(name) + " must have shape (2,), got " + shapeText(a));
  return Vec2(a.at(0), a.at(1));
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
    throw py::value_error(std::string(name) + " must have shape (" + (n >= 0 ? std::to_string(n) : "n") +
                          ", 2), got " + shapeText(a));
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
inline std::string fmt(const Mat2& m) { return "[" + fmt(Vec2(m.row(0).transpose())) + ", " + fmt(Vec2(m.row(1).transpose())) + "]"; }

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
  r.acceleration = acceleration.is_none() ? Vec2::Zero() : vec2(acceleration, "reference_acceleration");
  return r;
}

template <class Ref> py::dict evaluateMany(const Ref& ref, const py::handle& times, Side side) {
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
/// call progress(done, total) when given. A signal, or an exception from progress, cancels the
/// work at its next chunk, waits for it and is raised; an exception of the work is rethrown.
/// Where the system refuses the worker thread, the work runs here, without the checks.
template <class Work> void runInterruptible(Work&& work, const py::handle& progress, long long total) {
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
          progress(control.done.load(), total);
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
  if (!progress.is_none()) progress(total, total);
}

/// A count for a progress bar: samples or steps, as a whole number.
inline long long sampleTotal(double duration, double period) {
  return static_cast<long long>(std::min(duration / period, kLargestSampleCount)) + 1;
}

}  // namespace unicycle_py


/// The columns every log has, as read-only NumPy arrays.
template <class Log, class Class> void bindLogColumns(Class& c) {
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
template <class Class> void bindLogColumns(Class& c) { bindLogColumns<typename Class::type>(c); }

/// Pickling of the common columns: state and restore.
inline py::tuple logState(const SimulationLog<double>& l) {
  return py::make_tuple(l.time, l.position, l.heading, l.reference, l.attitude_error, l.speed, l.yaw_rate,
                        l.disturbance, l.estimate, l.status);
}
inline void restoreLog(SimulationLog<double>& l, const py::tuple& t) {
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
}

void bindRealRobot(py::module_& m);
