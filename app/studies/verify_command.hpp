// `blunt verify [CASE...]`: runs the verification cases (app/studies/verification_cases.hpp) and
// prints each compared quantity against its closed form, with the error and the tolerance.
// Sample runs:
//   blunt verify                        # every case, about 8 s on one core
//   blunt verify bar_wave_speed patch_dynamic_liver_anp
// Exit 0 when every check passes, 4 when one fails, 2 for a case name that does not exist.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace blunt {

struct VerifyOptions {
  std::vector<std::string> cases; // names; empty: every case
};

int verify_command(const VerifyOptions& options, std::ostream& out, std::ostream& err);

} // namespace blunt
