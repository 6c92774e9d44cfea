// The per-step methods of a Python control loop as CPython vectorcall methods (METH_FASTCALL):
// pybind11's general dispatcher (overload resolution, keyword matching, a caster per argument)
// costs several times the controller step itself, so the methods a loop calls once per period
// parse their arguments here, by hand, with the same names, errors and results as the other
// bindings. Everything else stays with pybind11.
#pragma once

#include "bindings.hpp"

#include <pybind11/detail/exception_translation.h>

#include <array>
#include <cstring>

namespace unicycle_py::fast {

/// The arguments of a METH_FASTCALL | METH_KEYWORDS call in the order of `names`: positional
/// first, then by keyword; null for one not given. False with a TypeError set on a wrong count
/// or an unknown or repeated keyword.
template <std::size_t N>
bool gather(const char* function, const char* const (&names)[N], std::size_t required, PyObject* const* args,
            Py_ssize_t nargs, PyObject* kwnames, std::array<PyObject*, N>& out) {
  out.fill(nullptr);
  if (nargs > static_cast<Py_ssize_t>(N)) {
    PyErr_Format(PyExc_TypeError, "%s() takes at most %zu arguments (%zd given)", function, N, nargs);
    return false;
  }
  for (Py_ssize_t i = 0; i < nargs; ++i) out[i] = args[i];
  const Py_ssize_t nkw = kwnames ? PyTuple_GET_SIZE(kwnames) : 0;
  for (Py_ssize_t k = 0; k < nkw; ++k) {
    const char* key = PyUnicode_AsUTF8(PyTuple_GET_ITEM(kwnames, k));
    if (!key) return false;
    std::size_t i = 0;
    while (i < N && std::strcmp(key, names[i]) != 0) ++i;
    if (i == N) {
      PyErr_Format(PyExc_TypeError, "%s() got an unexpected keyword argument '%s'", function, key);
      return false;
    }
    if (out[i]) {
      PyErr_Format(PyExc_TypeError, "%s() got multiple values for argument '%s'", function, key);
      return false;
    }
    out[i] = args[nargs + k];
  }
  for (std::size_t i = 0; i < required; ++i) {
    if (!out[i]) {
      PyErr_Format(PyExc_TypeError, "%s() missing required argument '%s'", function, names[i]);
      return false;
    }
  }
  return true;
}

/// A real number (float, int, NumPy scalar: anything with __float__, as pybind11 accepts).
inline bool real(PyObject* obj, double& x) {
  if (PyFloat_CheckExact(obj)) {
    x = PyFloat_AS_DOUBLE(obj);
    return true;
  }
  x = PyFloat_AsDouble(obj);
  return !(x == -1.0 && PyErr_Occurred());
}

/// A 2-vector (a position, a reference velocity ...): a float64 array of shape (2,) read in
/// place, anything else through vec2() (lists, tuples, other dtypes; its errors name the
/// argument). The fast twin of vec2(), as step_with's use of it is of referenceState().
inline Vec2 vector2(PyObject* obj, const char* name) {
  const auto& api = py::detail::npy_api::get();
  if (api.PyArray_Check_(obj)) {
    const auto* a = py::detail::array_proxy(obj);
    if (a->nd == 1 && a->dimensions[0] == 2 &&
        py::detail::array_descriptor_proxy(a->descr)->type_num == py::detail::npy_api::NPY_DOUBLE_) {
      const char* data = a->data;
      const Py_ssize_t stride = a->strides[0];
      double x, y;
      std::memcpy(&x, data, sizeof x);
      std::memcpy(&y, data + stride, sizeof y);
      return Vec2(x, y);
    }
  }
  return vec2(py::handle(obj), name);
}

/// A measured heading: an exact float read directly, anything else through measuredHeading().
inline SO2d headingOf(PyObject* obj, double tolerance) {
  if (PyFloat_CheckExact(obj)) return SO2d(PyFloat_AS_DOUBLE(obj));
  return measuredHeading(py::handle(obj), tolerance);
}

/// The C++ object of a pybind11 instance whose type the method descriptor has checked; null
/// with a TypeError set when its __init__ has not run.
template <class T>
T* self(PyObject* obj) {
  auto* inst = reinterpret_cast<py::detail::instance*>(obj);
  const auto vh = inst->get_value_and_holder();
  if (!vh.holder_constructed()) {
    PyErr_SetString(PyExc_TypeError, "this object was not initialised: its __init__ did not run");
    return nullptr;
  }
  return static_cast<T*>(vh.value_ptr());
}

/// Runs `body`, turning a C++ exception into the Python one pybind11 would raise.
template <class F>
PyObject* guarded(F&& body) noexcept {
  try {
    return body();
  } catch (...) {
    py::detail::try_translate_exceptions();
    return nullptr;
  }
}

/// Adds `method` to the class as a method descriptor (the type checks `self` before the call).
inline void addMethod(const py::handle& cls, PyMethodDef* method) {
  PyObject* descr = PyDescr_NewMethod(reinterpret_cast<PyTypeObject*>(cls.ptr()), method);
  if (!descr || PyObject_SetAttrString(cls.ptr(), method->ml_name, descr) != 0) {
    Py_XDECREF(descr);
    throw py::error_already_set();
  }
  Py_DECREF(descr);
}

}  // namespace unicycle_py::fast
