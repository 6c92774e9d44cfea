// Every class template of the library compiled for double; the runs of whole simulations are in
// instantiations_double_runs.cpp. With the float pair, the real-time library that C++ robot
// stacks and the Python module link. Four translation units, so that a parallel build compiles
// them at once.
#include "unicycle/unicycle.hpp"

UNICYCLE_INSTANTIATE_CLASSES(, double)
