// The closed-loop benchmark built from the headers alone (unicycle::headers): every template the
// loop uses is instantiated, and may be inlined, here. Its pair, ClosedLoop*_Library, goes through
// the compiled library as the README tells C++ users to link it.
#undef UNICYCLE_EXTERN_TEMPLATES
#include "closed_loop.hpp"

static void ClosedLoopStep_HeaderOnly(benchmark::State& state) { closed_loop::runStep(state); }
static void ClosedLoopCommand_HeaderOnly(benchmark::State& state) { closed_loop::runCommand(state); }
BENCHMARK(ClosedLoopStep_HeaderOnly);
BENCHMARK(ClosedLoopCommand_HeaderOnly);
