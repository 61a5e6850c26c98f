// The verification cases of `blunt verify`: small problems with closed-form answers, each built
// in code, run by the solver as any case is, and compared with its closed form (code
// verification in Roache's sense; Laghos prints its `--checks` the same way). The tests call the
// same cases (tests/verification/test_verification_cases.cpp), so what a user sees printed is
// what the suite asserts.
#pragma once

#include "model/data/model.hpp"

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace blunt {

// One compared quantity: |computed - closed_form| / scale must stay within tolerance.
struct VerificationCheck {
  std::string quantity; // what is compared, in words
  std::string unit;     // of computed and closed_form
  double computed = 0, closed_form = 0;
  double scale = 1;     // what the difference is measured against (same unit)
  double tolerance = 0; // on the scaled difference
  double error() const;
  bool passed() const;
};

struct VerificationCase {
  std::string_view name;
  std::string_view closed_form; // the answer and where it comes from, one sentence
  std::vector<VerificationCheck> (*run)();
};

// Moves the interior nodes of a model of the unit cube meshed as cells x cells x cells hexahedra
// by up to a tenth of a cell in each direction (fixed seed) and recomputes the reference
// gradients and volumes: an irregular patch. Returns which nodes are interior (moved).
std::vector<bool> distort_unit_cube_interior(Model& m, int cells);

// Every case, in the order `blunt verify` prints them.
std::span<const VerificationCase> verification_cases();

} // namespace blunt
