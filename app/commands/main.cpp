// The blunt command line; everything lives in the app library so that tests can call it.
#include "app/commands/cli.hpp"

#include <cstdlib>
#include <unistd.h>

namespace {

// libgomp reads its wait policy once, before main, and has no call to change it afterwards. Its
// default spins at every barrier (up to 300,000 iterations) for a partner thread; on a machine
// where another busy process holds a core, that partner is descheduled and the spinning costs
// more than the work (liver drop case, 2 threads: 13.3 s against 4.4 s on one thread; 4.8 s
// passive). Passive waiting costs nothing measurable on a quiet machine (docs/time_loop.md). So
// when the user has chosen neither policy nor spin count, blunt sets passive and runs itself
// again, once; if that fails it simply goes on with the default.
void prefer_passive_waiting(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT")) return;
  if (setenv("OMP_WAIT_POLICY", "passive", 1) != 0) return;
  execv("/proc/self/exe", argv);
  unsetenv("OMP_WAIT_POLICY"); // exec failed: the policy this process started with still holds
}

} // namespace

int main(int argc, char** argv) {
  prefer_passive_waiting(argv);
  return blunt::run_cli(argc, argv);
}
