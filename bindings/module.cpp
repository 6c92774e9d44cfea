// unicycle._core: a thin pybind11 layer over the double instantiation of the library, one file
// per header (bind_*.cpp). Every loop over time runs in C++; inputs are validated here only for
// shape and dtype, and the library itself validates values.
#include "bindings.hpp"

#include <pybind11/eval.h>

PYBIND11_MODULE(_core, m) {
  using namespace unicycle_py;
  m.doc() = "Geometric trajectory tracking on SO(2) with I&I disturbance rejection (compiled core).";
  m.attr("__version__") = UNICYCLE_VERSION_INFO;

  bindCommon(m);
  bindSo2(m);
  bindEstimator(m);
  bindTracker(m);
  bindPlant(m);
  bindReference(m);
  bindSimulation(m);
  bindLimits(m);
  bindBaselines(m);
  bindYawRateFilter(m);
  bindBehaviours(m);
  bindController(m);
  bindControllerBank(m);
  bindSampledSimulation(m);
  bindBatch(m);
  bindTrajectory(m);

  // Pickling under every protocol: protocols 0 and 1 go through copyreg._reduce_ex, which cannot
  // make a pybind11 instance (it aborts the interpreter); every class with state reduces the way
  // protocol 2 does instead: a new instance, then __setstate__ with its state.
  py::dict ns;
  ns["_newobj"] = py::module_::import("copyreg").attr("__newobj__");
  py::exec(R"(
def __reduce_ex__(self, protocol):
    return (_newobj, (type(self),), self.__getstate__())
)",
           ns);
  for (const auto& item : m.attr("__dict__").cast<py::dict>()) {
    const py::handle value = item.second;
    if (PyType_Check(value.ptr()) && py::hasattr(value, "__setstate__") && py::hasattr(value, "__getstate__"))
      py::setattr(value, "__reduce_ex__", ns["__reduce_ex__"]);
  }
}
