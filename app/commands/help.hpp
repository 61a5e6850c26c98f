// `blunt help [TOPIC]`: reference text generated from the same declarations that validate input
// (app/case/case_keys.hpp, model/materials/law_registry.hpp).
#pragma once

#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace blunt {

// Every material law with its parameters (name, SI unit, range, default, description), then the
// keys every material takes (density, viscoelastic, failure).
void print_materials_help(std::ostream& out);

// The topics `blunt help` takes: every top-level section of a case file, and "materials".
std::vector<std::string> help_topics();

// `blunt help`: the sections of a case file, one line each, and the subcommands.
void print_help_index(std::ostream& out);

// `blunt help <section>`: the section's keys (name, unit or kind, range, default,
// description), then each of its sub-tables. "material" adds the laws (as `materials`).
void print_section_help(std::ostream& out, std::string_view section);

} // namespace blunt
