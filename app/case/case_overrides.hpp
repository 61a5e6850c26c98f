// `--set KEY=VALUE` on the command line (and the axes of a sweep): one key of a case file
// replaced before the case is read, so a case can be varied without copying it and its relative
// mesh paths still resolve.
//
// KEY is a dotted path into the file: "punch.speed", "run.end_time", and an entry of a [[...]]
// array picked by its name or its 1-based number: "material[liver].C10", "part[2].rigid.mass".
// VALUE is a TOML value ("6 m/s" with its quotes, 0.3, [0, 0, "-8 m/s"], true); text that is not
// a TOML value is taken as a string, so `--set punch.direction=lateral` works from a shell.
#pragma once

#include <string>
#include <string_view>
#include <toml++/toml.h>
#include <vector>

namespace blunt {

struct CaseOverride {
  std::string key;
  std::string value; // TOML text of the value
};

// "key=value" -> {key, value}; throws InputError (on "--set") without an '=' or with an empty key.
CaseOverride parse_override(std::string_view key_equals_value);

// Sets each key of `doc` (creating missing tables and keys, never missing [[...]] entries).
// Throws InputError naming `case_path`, the key and the fix when a path cannot be followed.
void apply_overrides(toml::table& doc, const std::vector<CaseOverride>& overrides,
                     const std::string& case_path);

// The TOML text of a value, for the command line of a sweep's cases.
std::string toml_value_text(const toml::node& value);

} // namespace blunt
