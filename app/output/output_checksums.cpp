#include "app/output/output_checksums.hpp"

#include "model/core/sha256.hpp"

#include <fstream>
#include <sstream>

namespace blunt {
namespace {

namespace fs = std::filesystem;

constexpr const char* kCheckedTables[] = {"histories.csv", "injury.csv"};

std::optional<std::string> file_sha256(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return sha256_hex(bytes.str());
}

} // namespace

nlohmann::ordered_json output_checksums(const fs::path& dir) {
  nlohmann::ordered_json sums = nlohmann::ordered_json::object();
  for (const char* name : kCheckedTables)
    if (const std::optional<std::string> sum = file_sha256(dir / name)) sums[name] = *sum;
  return sums;
}

std::optional<std::string> damaged_output(const fs::path& dir, const nlohmann::json& report) {
  if (!report.is_object() || !report.contains("outputs") || !report["outputs"].is_object() ||
      !report["outputs"].contains("sha256") || !report["outputs"]["sha256"].is_object())
    return std::nullopt;
  for (const auto& [name, expected] : report["outputs"]["sha256"].items()) {
    const std::optional<std::string> sum = file_sha256(dir / name);
    if (!sum) return name + " is missing (report.json holds its checksum)";
    if (!expected.is_string() || *sum != expected.get<std::string>())
      return name + " does not match its checksum in report.json (changed since the run)";
  }
  return std::nullopt;
}

} // namespace blunt
