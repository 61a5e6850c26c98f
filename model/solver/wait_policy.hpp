// How idle OpenMP threads wait at barriers, as the environment set it (see wait_policy.cpp).
#pragma once

#include <string>

namespace blunt {

// "passive", "active" (OMP_WAIT_POLICY as given), "spin count N" (GOMP_SPINCOUNT) or "default".
std::string omp_wait_policy();

} // namespace blunt
