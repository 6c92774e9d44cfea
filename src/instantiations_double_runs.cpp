// The member templates that run a reference, for double (see instantiations_double.cpp).
#include "unicycle/unicycle.hpp"

// the classes are instantiated in instantiations_double.cpp
UNICYCLE_INSTANTIATE_TYPES(extern, double)
UNICYCLE_INSTANTIATE_RUNS(, double)
