// Every template of the library compiled for double: with instantiations_double_runs.cpp and the
// float pair, the real-time library that C++ robot stacks and the Python module link. Two
// translation units per scalar, so that a parallel build compiles them at once.
#include "unicycle/unicycle.hpp"

UNICYCLE_INSTANTIATE_TYPES(, double)
