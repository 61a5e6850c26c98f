// `blunt help TOPIC`: reference text generated from the same declarations that validate input.
#pragma once

#include <ostream>

namespace blunt {

// Every material law with its parameters (name, SI unit, range, default, description), then the
// keys every material takes (density, viscoelastic, failure).
void print_materials_help(std::ostream& out);

} // namespace blunt
