// The member templates that run a reference, for float (see instantiations_double.cpp).
#include "unicycle/unicycle.hpp"

// the classes are instantiated in instantiations_float.cpp
UNICYCLE_INSTANTIATE_TYPES(extern, float)
UNICYCLE_INSTANTIATE_RUNS(, float)
