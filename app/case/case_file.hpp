// Case files (TOML) to a validated Case in SI units.
//
// Numbers are SI; strings carry units ("11.5 GPa", "489.393 g", "0.1 ms"). Every key is
// checked: an unknown key, a missing required key, a value of the wrong type, dimension or range,
// an unknown law, material, part or boundary name, or a duplicate name throws InputError with
// the file, the 1-based line, the dotted key (entries of [[...]] arrays are numbered from 1:
// "material[1].E" is E of the first [[material]]) and a sentence saying how to fix it.
// Relative mesh paths are resolved against the case file's directory.
//
// Sample: cases/examples/steel_bar.toml; `blunt help materials` lists the law parameters.
#pragma once

#include "app/case/case_overrides.hpp"
#include "model/data/case.hpp"

#include <string>

namespace blunt {

// Reads and validates the file at `path`, with `overrides` applied first
// (app/case/case_overrides.hpp); Case::text holds its bytes and the overrides as trailing comments
// (for the case hash).
Case read_case_file(const std::string& path, const std::vector<CaseOverride>& overrides = {});

// Validates case-file text as if it had been read from `path` (used in messages and to resolve
// relative mesh paths).
Case parse_case_text(std::string text, const std::string& path,
                     const std::vector<CaseOverride>& overrides = {});

} // namespace blunt
