// Every template of the library compiled for float (see instantiations_double.cpp).
#include "unicycle/unicycle.hpp"

UNICYCLE_INSTANTIATE_TYPES(, float)
