// Every template of the library, compiled once for double and once for float: the real-time
// library that C++ robot stacks and the Python module link.
#include "unicycle/unicycle.hpp"

UNICYCLE_INSTANTIATE_ALL(, double)
UNICYCLE_INSTANTIATE_ALL(, float)
