// The runs of whole simulations, batches and banks for double. The classes they use are
// instantiated in instantiations_double.cpp and declared extern here, so that this unit does not
// compile them a second time.
#include "unicycle/unicycle.hpp"

UNICYCLE_INSTANTIATE_CLASSES(extern, double)
UNICYCLE_INSTANTIATE_RUNS(, double)
