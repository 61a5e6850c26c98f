// Rows of a calibration set whose cases are the same case (a test group's runs: one impactor, one
// speed) share one solver run, and each row is still rated against its own measurements. Here two
// pairs of rows strike the crushed block at one speed each but measure the force at different
// strains (an at_strain target): the calibration runs two cases, not four, and every row's
// simulated value is the one `blunt validate` finds for that row on its own run.
#include "../support/crushed_block_set.hpp"
#include "../support/scratch_folder.hpp"
#include "app/case/csv_table.hpp"
#include "app/commands/cli.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace blunt {
namespace {

namespace fs = std::filesystem;

// The block's template without the row's id in its title: the rows at one speed are one case.
std::string shared_template() {
  std::string t = testing::crushed_block_template;
  const std::string title = "title = \"crushed block {{id}}\"";
  t.replace(t.find(title), title.size(), "title = \"crushed block\"");
  return t;
}

// The crushed block's validation set with a force-at-strain comparison added.
std::string validation() {
  return std::string(testing::crushed_block_validation) + R"([[compare]]
name = "force_at_strain"
kind = "at_strain"
measured = "force_at_strain_N"
value = "plate_block.fz"
travel = "plate_node.uz"
strain = "strain_pct"
strain_scale = 0.01
height_part = "block"
)";
}

// Measured values are placeholders (the test compares simulated values only); the strains differ
// within each pair of rows at one speed.
constexpr const char* data =
    R"(id,velocity_m_s,peak_force_N,peak_strain_pct,force_at_strain_N,strain_pct
A1,1.0,50,20,20,4
A2,1.0,50,20,20,9
B1,0.7,30,15,10,3
B2,0.7,30,15,10,7
)";

constexpr const char* calibration = R"(title = "crushed block, shared runs"
validation = "block.toml"
[covariates]
impactor_mass = "50 g"
speed = { column = "velocity_m_s", unit = "m/s" }
)";

// id -> comparison -> simulated value, from `blunt validate`'s validation.csv (one row per case and
// comparison).
std::map<std::string, std::map<std::string, double>> validated(const fs::path& csv) {
  const CsvTable t = read_csv(csv.string());
  std::map<std::string, std::map<std::string, double>> out;
  for (const auto& row : t.rows)
    out[row[t.column("case")]][row[t.column("comparison")]] = std::stod(row[t.column("simulated")]);
  return out;
}

TEST(CalibrateSharedRuns, EachRowOfASharedRunIsRatedAgainstItsOwnStrain) {
  testing::ScratchFolder f("calibrate_shared");
  f.write("block.case.toml", shared_template());
  f.write("block.toml", validation());
  f.write("data.csv", data);
  f.write("set.toml", calibration);

  std::ostringstream out, err;
  ASSERT_EQ(run_cli({"blunt", "calibrate", (f.path / "set.toml").string(), "-o",
                     (f.path / "out").string(), "--cache", (f.path / "cache").string(), "-j", "2",
                     "--blunt", BLUNT_EXECUTABLE},
                    out, err),
            0)
      << err.str() << out.str();
  EXPECT_NE(out.str().find("4 cases, 0 candidate effects, 2 solver runs"), std::string::npos)
      << out.str();
  size_t cached_runs = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(f.path / "cache"))
    ++cached_runs;
  EXPECT_EQ(cached_runs, 2u);

  std::ostringstream vout, verr;
  ASSERT_EQ(run_cli({"blunt", "validate", (f.path / "block.toml").string(), "-o",
                     (f.path / "val").string(), "-j", "2", "--blunt", BLUNT_EXECUTABLE},
                    vout, verr),
            0)
      << verr.str() << vout.str();
  const auto expected = validated(f.path / "val" / "validation.csv");

  nlohmann::json j;
  std::ifstream(f.path / "out" / "calibration.json") >> j;
  ASSERT_EQ(j["cases"].size(), 4u);
  std::map<std::string, double> at_strain;
  for (const auto& c : j["cases"]) {
    const std::string id = c["id"];
    for (const std::string target : {"peak_force", "force_at_strain"}) {
      ASSERT_TRUE(c["before_simulated"].contains(target)) << id << " " << target;
      const double v = c["before_simulated"][target].get<double>();
      const double want = expected.at(id).at(target);
      // validation.csv keeps three decimals.
      EXPECT_NEAR(v, want, 1e-3 + 1e-6 * std::abs(want)) << id << " " << target;
    }
    at_strain[id] = c["before_simulated"]["force_at_strain"].get<double>();
  }
  // The rows of one run see one peak force but the force at their own strains, which differ (the
  // block rings, so not in proportion): a shared run rated with the first row's strain would
  // give both rows the same value.
  for (const auto& [low, high] : {std::pair{"A1", "A2"}, std::pair{"B1", "B2"}})
    EXPECT_GT(std::abs(at_strain[high] - at_strain[low]),
              0.05 * std::max(std::abs(at_strain[high]), std::abs(at_strain[low])))
        << low << " " << high;
}

} // namespace
} // namespace blunt
