// report.json: what was asked (input echo, app/output/input_echo.hpp, from the same declarations
// that validated it), what was built (model summary), what happened (run statistics) and where it
// came from (version, git hash, SHA-256 of the case file).
#pragma once

#include "model/data/case.hpp"
#include "model/data/summary.hpp"

#include <nlohmann/json.hpp>
#include <string>

namespace blunt {

struct OutputFiles {
  std::string histories; // relative to the output directory
  std::string frames_pvd;
  int frame_count = 0;
  long history_rows = 0;
  nlohmann::ordered_json sha256 = nlohmann::ordered_json::object(); // table -> checksum
  int frames_written = 0; // with [run] frames = "injury": before the pruning (frame_pruning.hpp)
};

nlohmann::ordered_json model_summary_json(const ModelSummary& s);
nlohmann::ordered_json run_statistics_json(const RunStatistics& s);
nlohmann::ordered_json provenance_json(const Case& c);

nlohmann::ordered_json make_report(const Case& c, const ModelSummary& model,
                                   const RunStatistics& run, const OutputFiles& files);

// How a [settle] stage ended: time, steps, kinetic energy at the end against its peak.
nlohmann::ordered_json settle_report(const SettledGeometry& settled);

// Writes `report` to `path` through a temporary file and a rename (never half a report).
void write_json_file(const std::string& path, const nlohmann::ordered_json& report);

} // namespace blunt
