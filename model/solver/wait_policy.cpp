// Which OpenMP wait policy the run sees, for report.json. libgomp reads OMP_WAIT_POLICY and
// GOMP_SPINCOUNT once, in a constructor that runs before main(), and offers no omp_set_* call
// for them, so the solver cannot choose the policy itself: docs/time_loop.md says why passive
// waiting matters on a shared machine and how to set it.
#include "model/solver/wait_policy.hpp"

#include <cstdlib>

namespace blunt {

std::string omp_wait_policy() {
  if (const char* policy = std::getenv("OMP_WAIT_POLICY")) return policy;
  if (const char* spins = std::getenv("GOMP_SPINCOUNT")) return "spin count " + std::string(spins);
  return "default";
}

} // namespace blunt
