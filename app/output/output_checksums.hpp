// Checksums of a run's tables, written into report.json ("outputs.sha256") when the run
// completes and checked by whatever reuses the result later (a calibration's cached runs, a
// resumed sweep): a table truncated or edited since is found, and its run done again, instead of
// feeding its numbers silently into a fit.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace blunt {

// The tables of a run folder that carry a checksum, when they exist: histories.csv, injury.csv.
nlohmann::ordered_json output_checksums(const std::filesystem::path& dir);

// Which table of `dir` no longer matches the checksum its report.json holds, as a sentence
// ("histories.csv does not match its checksum in report.json"); nullopt when all match or the
// report holds none (results of blunt before the checksums).
std::optional<std::string> damaged_output(const std::filesystem::path& dir,
                                          const nlohmann::json& report);

} // namespace blunt
