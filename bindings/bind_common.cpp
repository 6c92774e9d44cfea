// unicycle._core: Status and the library's error type (common.hpp).
#include "bindings.hpp"

namespace unicycle_py {

void bindCommon(py::module_& m) {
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
                                          "); shorten the run or record less")
                                             .c_str());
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
      .value("TIME_NOT_INCREASING", Status::kTimeNotIncreasing)
      .value("TRACTION_LOST", Status::kTractionLost);
}

}  // namespace unicycle_py
