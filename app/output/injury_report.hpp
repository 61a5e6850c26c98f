// The injury outcome of a run as report.json's "injury" block and as injury.csv (one row per
// frame: the organ's peak strain, injured volume fraction and peak pressure, and the count of
// eroded fracture elements).
#pragma once

#include "injury/injury_outcome.hpp"

#include <nlohmann/json.hpp>
#include <string>

namespace blunt {

nlohmann::ordered_json injury_json(const InjuryOutcome& outcome);

void write_injury_csv(const std::string& path, const InjuryOutcome& outcome);

} // namespace blunt
