// The checksums of a run's tables: what a completed run records in report.json is what a later
// reader finds, and a table edited, cut short or deleted since is named.
#include "app/output/output_checksums.hpp"
#include "model/core/sha256.hpp"
#include "tests/support/scratch_folder.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

namespace blunt {
namespace {

namespace fs = std::filesystem;

TEST(OutputChecksums, AChangedCutOrMissingTableIsNamed) {
  const testing::ScratchFolder f("output_checksums");
  f.write("histories.csv", "time,energy_error\n0,0\n1e-3,1e-7\n");
  f.write("injury.csv", "time,peak\n0,0\n");
  nlohmann::json report;
  report["outputs"]["sha256"] = output_checksums(f.path);
  EXPECT_EQ(report["outputs"]["sha256"]["histories.csv"],
            sha256_hex("time,energy_error\n0,0\n1e-3,1e-7\n"));
  EXPECT_EQ(damaged_output(f.path, report), std::nullopt);

  f.write("histories.csv", "time,energy_error\n0,0\n1e-3,1e-4\n"); // one value times 1000
  ASSERT_TRUE(damaged_output(f.path, report).has_value());
  EXPECT_NE(damaged_output(f.path, report)->find("histories.csv does not match"),
            std::string::npos);

  f.write("histories.csv", "time,energy_error\n0,0\n1e-3,1e-7\n");
  fs::remove(f.path / "injury.csv");
  ASSERT_TRUE(damaged_output(f.path, report).has_value());
  EXPECT_NE(damaged_output(f.path, report)->find("injury.csv is missing"), std::string::npos);

  // A result of blunt before the checksums: nothing to check against.
  EXPECT_EQ(damaged_output(f.path, nlohmann::json{{"outputs", {{"histories", "histories.csv"}}}}),
            std::nullopt);
}

} // namespace
} // namespace blunt
