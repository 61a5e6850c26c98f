// `blunt calibrate` on bad input: a data table with a missing column, a non-numeric
// cell, a case without data or a duplicate id; a unit that does not fit its quantity; an
// unknown effect or parameter; bounds that are empty or exclude the start; an effect parameter
// without its neutral value; a near-replicate tolerance out of range; an unknown surrogate; a
// [design] key with a parameter, a design key the case does not have, an unknown correction; a
// fracture comparison named as a target. Each
// is an error naming the file, the row or key and the column, exit 2, and nothing written (no
// output folder, no cache).
#include "../support/crushed_block_set.hpp"
#include "../support/scratch_folder.hpp"
#include "app/commands/cli.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

namespace blunt {
namespace {

namespace fs = std::filesystem;

const std::string good_table = "id,velocity_m_s,peak_force_N,peak_strain_pct\n"
                               "B1,0.5,10,20\n"
                               "B2,1.0,20,30\n"
                               "B3,1.5,30,40\n";

struct BadInput {
  std::string name;
  std::string table;                                           // data.csv
  std::string set;                                             // set.toml
  std::vector<std::string> extra_args;                         // after the standard ones
  std::vector<std::string> expected;                           // in the message
  std::vector<std::pair<std::string, std::string>> files = {}; // more files: name, text
};

void PrintTo(const BadInput& b, std::ostream* os) {
  *os << b.name;
}

std::string with(const std::string& from, const std::string& to) {
  std::string s = testing::crushed_block_calibration("", true);
  const size_t at = s.find(from);
  if (at == std::string::npos) return "missing: " + from;
  return s.replace(at, from.size(), to);
}

class CalibrateBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(CalibrateBadInput, IsAnErrorNamingThePlaceAndWritesNothing) {
  const BadInput& b = GetParam();
  const testing::ScratchFolder scratch("calibrate_bad_" + b.name);
  const fs::path& dir = scratch.path;
  testing::write_crushed_block_set(dir);
  testing::write_crushed_block_curve_set(dir);
  for (const auto& [name, text] : b.files)
    std::ofstream(dir / name) << text;
  std::ofstream(dir / "data.csv") << b.table;
  std::ofstream(dir / "set.toml") << b.set;
  std::vector<std::string> args{
      "blunt",   "calibrate",     (dir / "set.toml").string(), "-o", (dir / "out").string(),
      "--blunt", BLUNT_EXECUTABLE};
  args.insert(args.end(), b.extra_args.begin(), b.extra_args.end());
  std::ostringstream out, err;
  EXPECT_EQ(run_cli(args, out, err), 2) << err.str() << out.str();
  for (const std::string& e : b.expected)
    EXPECT_NE(err.str().find(e), std::string::npos) << "'" << e << "' not in: " << err.str();
  EXPECT_FALSE(fs::exists(dir / "out"));
  EXPECT_FALSE(fs::exists(dir / "out.runs"));
}

const std::string set = testing::crushed_block_calibration("", true);

// The curve set (crushed_block_set.hpp): a force pulse per row, or one that never pushes.
const std::string curve_table = "id,velocity_m_s,mean_file\n"
                                "B1,0.5,pulse.csv\n"
                                "B2,1.0,pulse.csv\n"
                                "B3,1.5,flat.csv\n";
const std::vector<std::pair<std::string, std::string>> curve_files = {
    {"pulse.csv", "Time [ms];Force [kN]\n0;0\n4;0.01\n8;0\n"},
    {"flat.csv", "Time [ms];Force [kN]\n0;0\n4;0\n8;0\n"}};

INSTANTIATE_TEST_SUITE_P(
    Calibrate, CalibrateBadInput,
    ::testing::Values(
        BadInput{"missing_column",
                 "id,velocity_m_s,peak_force_N\nB1,0.5,10\n",
                 set,
                 {},
                 {"data.csv", "peak_strain_pct", "no column"}},
        BadInput{"non_numeric_cell",
                 "id,velocity_m_s,peak_force_N,peak_strain_pct\nB1,0.5,10,20\nB2,fast,20,30\n",
                 set,
                 {},
                 {"data.csv:3", "velocity_m_s", "'fast' is not a number"}},
        BadInput{"case_without_data",
                 "id,velocity_m_s,peak_force_N,peak_strain_pct\nB1,0.5,10,20\nB2,1.0,,30\n",
                 set,
                 {},
                 {"data.csv:3", "peak_force_N", "case 'B2' has no data"}},
        BadInput{"duplicate_id",
                 good_table + "B2,2.0,40,50\n",
                 set,
                 {},
                 {"data.csv:5", "duplicate case id 'B2' (also on line 3)"}},
        BadInput{"unit_of_another_quantity",
                 good_table,
                 with("unit = \"m/s\" }", "unit = \"kg\" }"),
                 {},
                 {"set.toml", "covariates.speed.unit", "does not fit the impact speed"}},
        BadInput{"parameter_unit_of_another_quantity",
                 good_table,
                 with("unit = \"kPa\"\nbounds = [2, 60]", "unit = \"mm\"\nbounds = [2, 60]"),
                 {},
                 {"block.case.toml", "G2"}},
        BadInput{"unknown_effect",
                 good_table,
                 set,
                 {"--effects", "fast_viscoelasticity,capsule"},
                 {"no effect 'capsule'", "fast_viscoelasticity, matrix_stiffness"}},
        BadInput{"unknown_parameter",
                 good_table,
                 with("= \"{{C10}}\"", "= \"{{C20}}\""),
                 {},
                 {"set.toml", "effect[2].set", "unknown parameter {{C20}}"}},
        BadInput{"empty_bounds",
                 good_table,
                 with("bounds = [10, 40]", "bounds = [40, 10]"),
                 {},
                 {"set.toml", "effect[2].parameter[1].bounds", "empty"}},
        BadInput{"effect_parameter_without_neutral",
                 good_table,
                 with("start = 20\nneutral = 20\n", "start = 20\n"),
                 {},
                 {"set.toml", "effect[2].parameter[1].neutral", "no neutral value"}},
        BadInput{"start_outside_bounds",
                 good_table,
                 with("start = 20", "start = 50"),
                 {},
                 {"set.toml", "effect[2].parameter[1].start", "outside the bounds"}},
        BadInput{"replicate_tolerance_out_of_range",
                 good_table,
                 with("validation = \"block.toml\"\n",
                      "validation = \"block.toml\"\nreplicate_tolerance = 0.8\n"),
                 {},
                 {"set.toml", "replicate_tolerance", "[0, 0.5]"}},
        BadInput{"levels_zero", // used to pass as "not given" and run 5 levels
                 good_table,
                 with("validation = \"block.toml\"\n", "validation = \"block.toml\"\nlevels = 0\n"),
                 {},
                 {"set.toml", "levels", "2 to 9 design points"}},
        BadInput{"two_levels_quadratic", // found only after every designed run, before
                 good_table,
                 with("validation = \"block.toml\"\n", "validation = \"block.toml\"\nlevels = 2\n"),
                 {},
                 {"set.toml", "levels", "quadratic surrogate undetermined", "piecewise_linear"}},
        BadInput{"unknown_surrogate",
                 good_table,
                 with("validation = \"block.toml\"\n",
                      "validation = \"block.toml\"\nsurrogate = \"cubic\"\n"),
                 {},
                 {"set.toml", "surrogate", "unknown surrogate 'cubic'", "piecewise_linear"}},
        BadInput{"design_parameter",
                 good_table,
                 set + "\n[design]\nset = { \"part[block].block.divisions\" = \"{{n}}\" }\n",
                 {},
                 {"set.toml", "part[block].block.divisions", "a parameter in a design key",
                  "[[effect]]"}},
        BadInput{"design_unknown_key",
                 good_table,
                 set + "\n[design]\nset = { \"part[block].block.cells\" = \"[2, 2, 1]\" }\n",
                 {},
                 {"set.toml", "[design]", "cells"}},
        BadInput{"design_set_flag_unknown_key",
                 good_table,
                 set,
                 {"--design-set", "part[block].block.cells=[2, 2, 1]"},
                 {"--design-set", "[design]", "cells"}},
        BadInput{"unknown_correction",
                 good_table,
                 set + "\n[design]\nset = { \"part[block].block.divisions\" = \"[2, 2, 1]\" }\n"
                       "correction = \"linear\"\n",
                 {},
                 {"set.toml", "correction", "unknown correction 'linear'", "ratio"}},
        BadInput{"curve_without_feature",
                 curve_table,
                 testing::crushed_block_curve_calibration(R"(["force"])"),
                 {},
                 {"set.toml", "targets", "'force' is a curve comparison", "force.peak",
                  "force.time_of_peak", "force.impulse"},
                 curve_files},
        BadInput{"fracture_target",
                 "id,velocity_m_s,peak_force_N,peak_strain_pct,broken_pct\n"
                 "B1,0.5,10,20,0\nB2,1.0,20,30,10\nB3,1.5,30,40,50\n",
                 with("validation = \"block.toml\"\n",
                      "validation = \"fractures.toml\"\ntargets = [\"broken\"]\n"),
                 {},
                 {"set.toml", "targets", "'broken' is a fracture comparison", "leave it out"},
                 {{"fractures.toml",
                   std::string(testing::crushed_block_validation) +
                       "[[compare]]\nkind = \"fractures\"\nname = \"broken\"\nparts = "
                       "\"block\"\nat_least = [\"broken_pct\"]\nshare_scale = 0.01\n"}}},
        BadInput{
            "unknown_curve_feature",
            curve_table,
            testing::crushed_block_curve_calibration(R"(["force.work"])"),
            {},
            {"set.toml", "targets", "force against time", "no feature 'work'", "force.impulse"},
            curve_files},
        BadInput{"curve_target_that_is_zero",
                 curve_table,
                 testing::crushed_block_curve_calibration(R"(["force.peak"])"),
                 {},
                 {"set.toml", "targets", "'force.peak' of case 'B3' is 0", "flat.csv",
                  "must be positive"},
                 curve_files}),
    [](const ::testing::TestParamInfo<BadInput>& i) { return i.param.name; });

} // namespace
} // namespace blunt
