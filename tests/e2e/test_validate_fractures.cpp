// The fracture comparison of `blunt validate` (kind = "fractures"): the tests' count classes from
// their shares with at least 1, 2, ... fractures (closed form), the region of a rib a point lies
// in, and a set end to end whose rows pull two bone bars (parts named like ribs) past their
// failure plastic strain or not, so that each row breaks a count known from the strain v t / L.
#include "app/case/csv_table.hpp"
#include "app/commands/cli.hpp"
#include "app/studies/validation_fractures.hpp"
#include "app/studies/validation_set.hpp"
#include "model/core/error.hpp"
#include "tests/support/scratch_folder.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

namespace blunt {
namespace {

namespace fs = std::filesystem;

TEST(FractureComparison, TheCountClassesAreTheDifferencesOfTheAtLeastShares) {
  // The Lebarbé 4.3 m/s group: 60 / 50 / 50 % with at least 1 / 2 / 3.
  const std::vector<double> at_least{0.6, 0.5, 0.5};
  const std::vector<double> classes = count_class_shares(at_least);
  ASSERT_EQ(classes.size(), 4u);
  EXPECT_NEAR(classes[0], 0.4, 1e-15); // none
  EXPECT_NEAR(classes[1], 0.1, 1e-15); // exactly one
  EXPECT_NEAR(classes[2], 0.0, 1e-15); // exactly two
  EXPECT_NEAR(classes[3], 0.5, 1e-15); // three or more
  double total = 0;
  for (const double c : classes)
    total += c;
  EXPECT_NEAR(total, 1.0, 1e-15);
  EXPECT_EQ(count_class_name(0, 4), "none");
  EXPECT_EQ(count_class_name(2, 4), "2");
  EXPECT_EQ(count_class_name(3, 4), "3+");
}

TEST(FractureComparison, ARibsRegionIsItsThirdAboutTheRibsCentreFromTheBack) {
  // A right rib's box: from x = -0.12 to -0.02 m, its back at y = -0.02, its front at -0.20 (the
  // torso faces -y). Centre (-0.07, -0.11).
  const double lo[3] = {-0.12, -0.20, 1.2}, hi[3] = {-0.02, -0.02, 1.3};
  const double head[3] = {-0.03, -0.03, 1.3};  // by the spine: 24 deg from the back
  const double side[3] = {-0.12, -0.11, 1.25}; // the lateral-most point: 90 deg
  const double front[3] = {-0.05, -0.20, 1.2}; // the anterior end: 167 deg
  const double at_61[3] = {-0.07 - std::sin(61 * M_PI / 180), -0.11 + std::cos(61 * M_PI / 180),
                           1.2};
  EXPECT_EQ(rib_region(head, lo, hi), "posterior");
  EXPECT_EQ(rib_region(side, lo, hi), "lateral");
  EXPECT_EQ(rib_region(front, lo, hi), "anterior");
  EXPECT_EQ(rib_region(at_61, lo, hi), "lateral");
}

TEST(FractureComparison, ARunsCountIsPlacedInTheTestsClassAndEachRibCountsOnce) {
  nlohmann::json report;
  report["model"]["parts"] = nlohmann::json::array(
      {{{"name", "rib_R3_cortical"},
        {"bounding_box", {{"min", {-0.12, -0.20, 1.2}}, {"max", {-0.02, -0.02, 1.3}}}}}});
  report["injury"]["fractures"] = nlohmann::json::array(
      {{{"part", "rib_R3_cortical"}, {"time_s", 0.01}, {"position_m", {-0.05, -0.20, 1.2}}},
       {{"part", "rib_R3_cortical"}, {"time_s", 0.02}, {"position_m", {-0.03, -0.03, 1.3}}},
       {{"part", "rib_R4_trabecular"}, {"time_s", 0.02}, {"position_m", {0, 0, 0}}}});
  FractureComparison c; // parts rib_*_cortical: the trabecular core is not counted
  const std::vector<double> at_least{0.6, 0.5, 0.5};
  const FractureOutcome o = evaluate_fractures(c, at_least, report);
  EXPECT_EQ(o.count, 1);
  ASSERT_EQ(o.sites.size(), 1u);
  EXPECT_EQ(o.sites[0].region, "anterior"); // where it broke first
  EXPECT_EQ(o.run_class, 1u);
  EXPECT_NEAR(o.share_of_run_class, 0.1, 1e-15);
  EXPECT_EQ(o.tests_modal_class, 3u);
  // No injury section: no fracture, placed among the 40 % of subjects with none.
  const FractureOutcome none = evaluate_fractures(c, at_least, nlohmann::json::object());
  EXPECT_EQ(none.count, 0);
  EXPECT_NEAR(none.share_of_run_class, 0.4, 1e-15);
}

// Two 20 mm bone bars, each held at x = 0 and pulled at its own speed for 1 ms: strain v t / L.
// Yield at sigma_y / E = 0.77 %; with the plastic modulus H = E E_t / (E - E_t) = 1.278 GPa the
// failure plastic strain 0.02 is reached at (sigma_y + 0.02 H) / E + 0.02 = 2.99 % of strain: at
// 2 m/s (10 % by the end) after L 0.0299 / v + rise / 2 = 0.324 ms; at 0.1 m/s (0.5 %) a bar
// never yields.
void write_bar_set(const fs::path& dir, const std::string& shares) {
  fs::create_directories(dir / "data");
  std::ofstream(dir / "data/bars.csv")
      << "id,speed_a_m_s,speed_b_m_s,one_plus_pct,two_plus_pct\n"
         "none,0.1,0.1,"
      << shares << "\none,2,0.1," << shares << "\nboth,2,2," << shares << "\n";
  std::ofstream(dir / "bars.case.toml") << R"(title = "bone bars {{id}}"
[run]
end_time = "1 ms"
frame_interval = "0.5 ms"
[[material]]
name = "bone"
law = "plastic_kinematic"
density = "2000 kg/m^3"
E = "11.5 GPa"
nu = 0.3
sigma_y = "88 MPa"
E_t = "1.15 GPa"
failure = { plastic_strain = 0.02 }
[[material]]
name = "rubber"
law = "elastic"
density = "1000 kg/m^3"
E = "1 MPa"
nu = 0.45
[[part]]
name = "rib_A_cortical"
material = "bone"
block = { origin = [0, 0, 0], size = ["20 mm", "4 mm", "4 mm"], divisions = [5, 1, 1] }
[[part]]
name = "rib_B_cortical"
material = "bone"
block = { origin = [0, "10 mm", 0], size = ["20 mm", "4 mm", "4 mm"], divisions = [5, 1, 1] }
[[part]]
name = "pad"
material = "rubber"
block = { origin = [0, "30 mm", 0], size = ["4 mm", "4 mm", "4 mm"], divisions = [1, 1, 1] }
[[fix]]
name = "held"
box = { min = ["-1 mm", "-1 mm", "-1 mm"], max = ["1 mm", "15 mm", "5 mm"] }
dofs = ["x"]
[[prescribed_velocity]]
name = "pull_a"
box = { min = ["19 mm", "-1 mm", "-1 mm"], max = ["21 mm", "5 mm", "5 mm"] }
velocity = [{{speed_a}}, 0, 0]
dofs = ["x"]
rise_time = "0.05 ms"
[[prescribed_velocity]]
name = "pull_b"
box = { min = ["19 mm", "9 mm", "-1 mm"], max = ["21 mm", "15 mm", "5 mm"] }
velocity = [{{speed_b}}, 0, 0]
dofs = ["x"]
rise_time = "0.05 ms"
[injury]
organ = "pad"
fracture_parts = ["rib_*_cortical"]
)";
  std::ofstream(dir / "bars.toml") << R"(title = "bone bars"
data = "data/bars.csv"
template = "bars.case.toml"
id = "id"
[parameters]
speed_a = { column = "speed_a_m_s", unit = "m/s" }
speed_b = { column = "speed_b_m_s", unit = "m/s" }
[[compare]]
kind = "fractures"
name = "bars_broken"
at_least = ["one_plus_pct", "two_plus_pct"]
share_scale = 0.01
)";
}

TEST(FractureComparison, ASetOfPulledBoneBarsCountsTheBarsEachRowBroke) {
  const testing::ScratchFolder scratch("validate_fractures");
  write_bar_set(scratch.path, "70,20"); // classes: none 30 %, one 50 %, two or more 20 %
  std::ostringstream out, err;
  const int code =
      run_cli({"blunt", "validate", (scratch.path / "bars.toml").string(), "-o",
               (scratch.path / "out").string(), "--blunt", BLUNT_EXECUTABLE, "-j", "2"},
              out, err);
  ASSERT_EQ(code, 0) << err.str() << out.str();
  nlohmann::json report;
  std::ifstream(scratch.path / "out/report.json") >> report;
  ASSERT_EQ(report["fractures"].size(), 3u) << report.dump(1);
  const std::map<std::string, std::pair<int, double>> expected{
      {"none", {0, 0.3}}, {"one", {1, 0.5}}, {"both", {2, 0.2}}};
  for (const nlohmann::json& row : report["fractures"]) {
    const auto& [count, share] = expected.at(row["id"].get<std::string>());
    EXPECT_EQ(row["fractured"].get<int>(), count) << row.dump();
    EXPECT_NEAR(row["tests_share_of_count_class"].get<double>(), share, 1e-12) << row.dump();
    EXPECT_EQ(row["tests_modal_class"], "1");
    ASSERT_EQ(row["sites"].size(), static_cast<size_t>(count));
    for (const nlohmann::json& site : row["sites"])
      EXPECT_NEAR(site["time_s"].get<double>(), 0.324e-3, 0.1 * 0.324e-3) << row.dump();
  }
  std::ifstream md_file(scratch.path / "out/summary.md");
  const std::string md((std::istreambuf_iterator<char>(md_file)), {});
  EXPECT_NE(md.find("| one | 1 | 50.0 % | 30.0 % | 50.0 % | 20.0 % | rib_A_cortical"),
            std::string::npos)
      << md;
}

TEST(FractureComparison, SharesThatRiseWithTheCountAreRefusedNamingTheRowAndColumn) {
  const testing::ScratchFolder scratch("validate_fractures_bad");
  write_bar_set(scratch.path, "20,70");
  try {
    read_validation_set((scratch.path / "bars.toml").string());
    FAIL() << "shares rising with the count were accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bars.csv"), std::string::npos) << what;
    EXPECT_NE(what.find("two_plus_pct"), std::string::npos) << what;
    EXPECT_NE(what.find(":2"), std::string::npos) << what; // the first row's line
  }
}

} // namespace
} // namespace blunt
