// Every template of the library compiled for double: with instantiations_float.cpp, the
// real-time library that C++ robot stacks and the Python module link. One translation unit per
// scalar, so that a parallel build compiles the two at once.
#include "unicycle/unicycle.hpp"

UNICYCLE_INSTANTIATE_ALL(, double)
