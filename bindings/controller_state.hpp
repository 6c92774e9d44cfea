// The Controller's pickled state and its loaders (bind_controller_state.cpp).
#pragma once

#include "bindings.hpp"

namespace unicycle_py {

py::tuple controllerState(const PyController& p);
bool isNamedState(const py::tuple& state);
PyController controllerFromNamedState(const py::tuple& state);
PyController controllerFromTuple(const py::tuple& state);

}  // namespace unicycle_py
