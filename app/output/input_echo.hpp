// The `input` echo of report.json, generated from the key declarations (app/case/case_keys.hpp):
// the echo mirrors the case file, section by section, and every declared key of every section read
// appears in it, given or not:
//   number, integer, vector: { value, unit, range, default, description }
//   text, choice, reference(s), boolean(s): { value, kind, choices, default, description }
//   table: its own keys (null when absent); tables: an array of them
// A value that was not given and has no numeric default (rigid.mass, computed from the mesh) is
// null, with the declared default in words. Material law parameters are echoed with the law's
// declarations, in the [[material]] entry.
#pragma once

#include "model/core/param_spec.hpp"
#include "model/data/case.hpp"

#include <nlohmann/json.hpp>
#include <span>

namespace blunt {

nlohmann::ordered_json input_echo(const Case& c);

// One declared key with its value (null: not given, see default).
nlohmann::ordered_json key_echo(const ParamSpec& spec, const nlohmann::ordered_json& value);

} // namespace blunt
