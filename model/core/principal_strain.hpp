// Principal logarithmic (Hencky) strains of a deformation gradient. LS-DYNA integrates the rate
// of deformation for its solid strain output, which in a motion with fixed principal axes is
// exactly the log strain; this is the measure blunt's strain thresholds refer to.
#pragma once

#include "model/core/types.hpp"

#include <array>

namespace blunt {

// ln of the principal stretches, largest first.
std::array<real, 3> principal_log_strains(const Mat3& F);
real max_principal_log_strain(const Mat3& F);

} // namespace blunt
