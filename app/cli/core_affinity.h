#pragma once

#include <functional>
#include <vector>

namespace isoemp::cli {

// The cores this process may run on (its affinity mask; Linux).
std::vector<int> usable_cores();

// Runs f with the calling thread pinned to `core`, then restores the thread's mask; false
// (f not run) when the thread cannot be pinned there. Cores of a virtual machine can differ
// in speed (a host's other load, steal time); timing a single thread on each shows how much
// J threads can gain at best.
bool run_on_core(int core, const std::function<void()>& f);

}  // namespace isoemp::cli
