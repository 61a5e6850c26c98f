// Failure criteria, kept apart from the laws so that any law can carry one (as OpenRadioss
// materials/fail/). A failed element is eroded by the solver: its stress is removed, its mass and
// stored energy are booked as eroded.
#pragma once

#include "model/materials/law.hpp"

#include <string_view>

namespace blunt {

struct FailureCriterion {
  enum class Kind { none, plastic_strain, max_principal_strain };
  Kind kind = Kind::none;
  real threshold = 0; // effective plastic strain, or maximum principal (log) strain

  bool active() const { return kind != Kind::none; }
  // `max_principal_strain` is the largest principal logarithmic strain of F.
  bool failed(const LawOutput& out, real max_principal_strain) const {
    switch (kind) {
    case Kind::plastic_strain:
      return out.plastic_strain >= threshold;
    case Kind::max_principal_strain:
      return max_principal_strain >= threshold;
    case Kind::none:
      break;
    }
    return false;
  }
};

} // namespace blunt
