// LD_PRELOAD shim for callgrind runs: replaces Highway's hwy::platform::TimerResolution().
//
// OpenImageIO pulls in libjxl, hence libhwy, whose load-time initializer measures its timer with
// RDTSCP. Valgrind 3.19 does not decode RDTSCP on CPUs whose CPUID does not report it (this VM's
// AMD EPYC), so every cavern program dies with SIGILL under valgrind before main. The initializer
// calls the exported function through the PLT, so a preloaded definition replaces it; cavern
// never uses Highway's timers. scripts/bench.sh preloads this only under valgrind.
#include <cstdint>

namespace hwy::platform {

uint64_t TimerResolution() { return 1; }  // ticks; any positive value satisfies the caller

}  // namespace hwy::platform
