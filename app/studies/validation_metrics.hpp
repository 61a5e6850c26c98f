// What a validation case's run gives for one comparison, from its histories.csv and
// report.json (see Comparison in app/studies/validation_set.hpp).
#pragma once

#include "app/case/csv_table.hpp"
#include "app/studies/validation_set.hpp"

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace blunt {

struct Simulated {
  std::optional<double> value; // nullopt: not defined (e.g. the measured strain was not reached)
  std::string note;            // why not, or what was read (e.g. the height used)
};

// Initial height (z extent) of a part, from report.json's model summary; none when the part
// is not named or has no bounding box there.
std::optional<double> part_height(const nlohmann::json& report, const std::string& part);

// `measured_strain` is the row's strain (already scaled to a fraction) for at_strain.
Simulated evaluate(const Comparison& c, const CsvTable& histories, const nlohmann::json& report,
                   double measured_strain);

} // namespace blunt
