// The runs of whole simulations, batches and banks for float (see instantiations_double_runs.cpp).
#include "unicycle/unicycle.hpp"

UNICYCLE_INSTANTIATE_CLASSES(extern, float)
UNICYCLE_INSTANTIATE_RUNS(, float)
