// `blunt validate` with curve comparisons (kind = "curve"): a 50 g plate strikes an elastic
// block, and the "measured" curves are the model's own force history, written by
// the test in the units of the PMHS files (ms, kN, ';'-separated):
// - as it is (the test mean of row `same`, and two runs at 0.9 and 1.1 times it): every ISO/TS
//   18571 sub-rating is 1, the peaks agree, and the curve lies inside a corridor of 0.5-1.5 times
//   itself;
// - delayed by 1 ms and scaled by 0.8 (row `shifted`): the rating finds the 1 ms shift (blunt
//   leads), so the phase score is (0.2 N - 20) / (0.2 N); the shifted parts differ by the scale
//   only, so the slope error is |1 - 0.8| / 0.8 and the measured peak 0.8 times blunt's; and the
//   reported rating is what calibrate/curve_rating gives for those curves;
// - force against deflection, the model's own loading branch: rating 1.
#include "app/case/csv_table.hpp"
#include "app/commands/cli.hpp"
#include "calibrate/curve_rating.hpp"
#include "tests/support/scratch_folder.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

namespace blunt {
namespace {

namespace fs = std::filesystem;

// A 20 x 20 x 10 mm elastic block (Mooney-Rivlin, 768 tetrahedra) on a fixed base, struck by
// a 50 g plate at 1 m/s: a force pulse of about 10 ms, a second to run.
const char* block_template = R"(title = "struck block {{id}}"
[run]
end_time = "12 ms"
history_interval = "0.05 ms"

[[material]]
name = "tissue"
law = "mooney_rivlin"
density = "1000 kg/m^3"
nu = 0.45
C10 = "20 kPa"
C01 = "5 kPa"

[[material]]
name = "steel"
law = "rigid"
density = "7850 kg/m^3"

[[part]]
name = "block"
material = "tissue"
block = { origin = [0, 0, 0], size = ["20 mm", "20 mm", "10 mm"], divisions = [8, 8, 4] }

[[part]]
name = "plate"
material = "steel"
shape = { kind = "plate", center = ["10 mm", "10 mm", 0], size = ["40 mm", "40 mm", "4 mm"], element_size = "20 mm" }
rigid = { mass = "50 g", velocity = [0, 0, {{velocity}}], free_translation = [false, false, true], free_rotation = [false, false, false] }
place = { above = "block", gap = "0.2 mm" }

[[fix]]
name = "base"
box = { min = ["-1 mm", "-1 mm", "-1 mm"], max = ["21 mm", "21 mm", "0.1 mm"] }
dofs = ["z"]

[[fix]]
name = "corner"
box = { min = ["-1 mm", "-1 mm", "-1 mm"], max = ["0.1 mm", "0.1 mm", "0.1 mm"] }

[[contact]]
name = "plate_block"
parts = ["plate", "block"]

[[history]]
name = "plate"
part = "plate"
)";

const char* curve_set = R"(title = "struck block curves"
data = "data.csv"
template = "block.case.toml"
id = "id"
[parameters]
velocity = { column = "velocity_m_s", unit = "m/s", scale = -1 }
[[compare]]
kind = "curve"
name = "force"
force = "plate_block.fz"
step = "0.05 ms"
start = "0 ms"
end = "{{END}}"
mean = { file = "mean_file", x = "Time [ms]", x_unit = "ms", y = "Force [kN]", y_unit = "kN" }
corridor = { file = "corridor_file", x = "t", x_unit = "ms", y = "F", y_unit = "kN" }
[[compare]]
kind = "curve"
name = "force_of_runs"
force = "plate_block.fz"
step = "0.05 ms"
runs = { file = "runs_file", x = "R_*_t", x_unit = "ms", y = "R_*_f", y_unit = "kN" }
[[compare]]
kind = "curve"
name = "force_cfc"
force = "plate_block.fz"
cfc = 600
step = "0.05 ms"
mean = { file = "mean_file", x = "Time [ms]", x_unit = "ms", y = "Force [kN]", y_unit = "kN" }
[[compare]]
kind = "curve"
name = "force_deflection"
x = "deflection"
force = "plate_block.fz"
travel = "plate.uz"
step = "0.01 mm"
mean = { file = "fd_file", x = "#1", x_unit = "mm", y = "#2", y_unit = "N" }
)";

std::string number(double v) {
  std::ostringstream o;
  o << std::setprecision(17) << v;
  return o.str();
}

// The curve (t + delay, scale F) in ms and kN, from t = 0 on.
void write_curve(const fs::path& file, const std::vector<double>& t, const std::vector<double>& f,
                 double delay, double scale) {
  std::ofstream out(file);
  out << "Time [ms];Force [kN]\n";
  if (delay > 0) out << "0;0\n";
  for (std::size_t i = 0; i < t.size(); ++i)
    out << number(1e3 * (t[i] + delay)) << ';' << number(1e-3 * scale * f[i]) << '\n';
}

TEST(ValidateCurves, TheModelsOwnCurveShiftedAndScaledComesBackWithItsKnownRating) {
  const testing::ScratchFolder scratch("validate_curves");
  const fs::path& dir = scratch.path;
  std::string case_text = block_template;
  std::ofstream(dir / "block.case.toml") << case_text;
  // The model's own curve, from one run of the same case.
  for (const auto& [key, value] : {std::pair{"{{velocity}}", "\"-1 m/s\""}, {"{{id}}", "ref"}})
    case_text.replace(case_text.find(key), std::string(key).size(), value);
  std::ofstream(dir / "ref.toml") << case_text;
  std::ostringstream out, err;
  ASSERT_EQ(run_cli({"blunt", "run", (dir / "ref.toml").string(), "-o", (dir / "ref").string(),
                     "--threads", "1", "--quiet"},
                    out, err),
            0)
      << err.str();
  const CsvTable h = read_csv((dir / "ref/histories.csv").string());
  const std::vector<double> t = h.numbers("time"), f = h.numbers("plate_block.fz"),
                            uz = h.numbers("plate.uz");
  ASSERT_GT(t.size(), 100u);
  const double delay = 1e-3, scale = 0.8, end = t.back() - 0.1e-3;

  write_curve(dir / "same.csv", t, f, 0, 1);
  write_curve(dir / "shifted.csv", t, f, delay, scale);
  { // the corridor, 0.5 and 1.5 times the curve, as two polylines separated by an empty row
    std::ofstream c(dir / "corridor.csv");
    c << "t;F\n";
    for (const double s : {0.5, 1.5}) {
      for (std::size_t i = 0; i < t.size(); ++i)
        c << number(1e3 * t[i]) << ';' << number(1e-3 * s * f[i]) << '\n';
      c << ";\n";
    }
  }
  { // two runs at 0.9 and 1.1 times the curve: their mean is the curve
    std::ofstream r(dir / "runs.csv");
    r << "R_a_t;R_a_f;R_b_t;R_b_f\n";
    for (std::size_t i = 0; i < t.size(); ++i)
      r << number(1e3 * t[i]) << ';' << number(0.9e-3 * f[i]) << ';' << number(1e3 * t[i]) << ';'
        << number(1.1e-3 * f[i]) << '\n';
  }
  { // force against the plate's travel since first contact, up to the largest travel
    std::size_t first = 0;
    while (!(f[first] > 0))
      ++first;
    std::ofstream d(dir / "fd.csv");
    d << "d;F\n";
    for (std::size_t i = first; i < t.size(); ++i)
      d << number(1e3 * std::abs(uz[i] - uz[first])) << ';' << number(f[i]) << '\n';
  }
  std::ofstream(dir / "data.csv") << "id,velocity_m_s,mean_file,corridor_file,runs_file,fd_file\n"
                                     "same,1,same.csv,corridor.csv,runs.csv,fd.csv\n"
                                     "shifted,1,shifted.csv,corridor.csv,runs.csv,fd.csv\n";
  std::string set = curve_set;
  set.replace(set.find("{{END}}"), 7, number(1e3 * end) + " ms");
  std::ofstream(dir / "block.toml") << set;

  ASSERT_EQ(run_cli({"blunt", "validate", (dir / "block.toml").string(), "-o",
                     (dir / "out").string(), "--blunt", BLUNT_EXECUTABLE, "-j", "2"},
                    out, err),
            0)
      << err.str() << out.str();
  nlohmann::json report;
  std::ifstream(dir / "out/report.json") >> report;
  std::map<std::string, nlohmann::json> curves;
  for (const auto& c : report["curves"])
    curves[c["id"].get<std::string>() + "/" + c["comparison"].get<std::string>()] = c;
  ASSERT_EQ(curves.size(), 8u) << report.dump(1);
  for (const char* key : {"same/force", "same/force_of_runs", "shifted/force_deflection"}) {
    const auto& c = curves[key];
    ASSERT_TRUE(c.contains("iso_rating")) << key << ": " << c.dump();
    for (const char* score : {"iso_rating", "corridor", "phase", "magnitude", "slope"})
      EXPECT_NEAR(c[score].get<double>(), 1, 1e-6) << key << " " << score;
  }
  EXPECT_NEAR(curves["same/force"]["share_inside_corridor"].get<double>(), 1, 1e-12);
  EXPECT_NEAR(curves["same/force"]["measured_peak_N"].get<double>(),
              curves["same/force"]["simulated_peak_N"].get<double>(), 1e-9);

  // The shifted, scaled curve: N samples from 0 to `end` at 0.05 ms, blunt ahead by 20 of them.
  const auto& s = curves["shifted/force"];
  const int n = s["samples"].get<int>();
  EXPECT_EQ(n, static_cast<int>(std::floor(end / 0.05e-3 + 1e-9)) + 1);
  EXPECT_EQ(s["shift_samples"].get<int>(), -20);
  EXPECT_NEAR(s["shift"].get<double>(), -delay, 1e-12);
  EXPECT_NEAR(s["phase"].get<double>(), (0.2 * n - 20) / (0.2 * n), 1e-9);
  EXPECT_NEAR(s["slope_error"].get<double>(), (1 - scale) / scale, 1e-6);
  EXPECT_NEAR(s["slope"].get<double>(), 1 - (1 - scale) / scale / 2, 1e-6);
  EXPECT_NEAR(s["measured_peak_N"].get<double>(), scale * s["simulated_peak_N"].get<double>(),
              1e-6);
  // What the library says for the same two curves, built here from histories.csv.
  calibrate::Curve model{t, f}, measured{{0}, {0}};
  for (std::size_t i = 0; i < t.size(); ++i)
    measured.x.push_back(t[i] + delay), measured.y.push_back(scale * f[i]);
  calibrate::RatingGrid grid;
  grid.start = 0;
  grid.end = end;
  grid.step = 0.05e-3;
  const calibrate::IsoRating expected = calibrate::rate_curves(measured, model, grid);
  EXPECT_NEAR(s["iso_rating"].get<double>(), expected.overall, 1e-6);
  EXPECT_NEAR(s["magnitude"].get<double>(), expected.magnitude, 1e-6);
  EXPECT_NEAR(s["corridor"].get<double>(), expected.corridor, 1e-6);
  EXPECT_LT(s["iso_rating"].get<double>(), 0.9);

  // CFC 600 (a 1 kHz low-pass) hardly touches a pulse of several milliseconds.
  const auto& cfc = curves["same/force_cfc"];
  EXPECT_NEAR(cfc["simulated_peak_N"].get<double>(), cfc["measured_peak_N"].get<double>(),
              0.02 * cfc["measured_peak_N"].get<double>());
  EXPECT_GT(cfc["iso_rating"].get<double>(), 0.9);

  std::ifstream md_file(dir / "out/summary.md");
  const std::string md((std::istreambuf_iterator<char>(md_file)), {});
  EXPECT_NE(md.find("## Curves (ISO/TS 18571)"), std::string::npos) << md;
  std::ifstream csv_file(dir / "out/validation.csv");
  const std::string csv((std::istreambuf_iterator<char>(csv_file)), {});
  EXPECT_NE(csv.find("same,force,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",1.0000,1.0000,1.0000,1.0000,1.0000,excellent,1.0000"), std::string::npos)
      << csv;
  if (fs::exists(dir / "out/figures")) { // gnuplot installed
    EXPECT_TRUE(fs::exists(dir / "out/figures/curve_force_shifted.png"));
  }
}

TEST(ValidateCurves, AMissingCurveColumnNamesTheFileAndTheKey) {
  const testing::ScratchFolder scratch("validate_curves_bad");
  const fs::path& dir = scratch.path;
  std::ofstream(dir / "t.csv") << "id,mean_file\nA,m.csv\n";
  std::ofstream(dir / "m.csv") << "Time [ms];Force [kN]\n0;0\n1;2\n";
  std::ofstream(dir / "case.toml") << "title = \"x\"\n";
  std::ofstream(dir / "set.toml")
      << "data = \"t.csv\"\ntemplate = \"case.toml\"\nid = \"id\"\n[[compare]]\nkind = "
         "\"curve\"\nname = \"f\"\nforce = \"a.fz\"\nmean = { file = \"mean_file\", x = \"Time "
         "[ms]\", x_unit = \"ms\", y = \"Force [N]\", y_unit = \"kN\" }\n";
  std::ostringstream out, err;
  EXPECT_EQ(
      run_cli({"blunt", "validate", (dir / "set.toml").string(), "-o", (dir / "out").string()}, out,
              err),
      2);
  EXPECT_NE(err.str().find("compare[1].mean"), std::string::npos) << err.str();
  EXPECT_NE(err.str().find("m.csv has no column 'Force [N]'"), std::string::npos) << err.str();
  EXPECT_NE(err.str().find("Force [kN]"), std::string::npos) << err.str(); // the fix lists it
  // A unit of the wrong dimension names its key.
  std::ofstream(dir / "set.toml", std::ios::trunc)
      << "data = \"t.csv\"\ntemplate = \"case.toml\"\nid = \"id\"\n[[compare]]\nkind = "
         "\"curve\"\nname = \"f\"\nforce = \"a.fz\"\nmean = { file = \"mean_file\", x = \"Time "
         "[ms]\", x_unit = \"kN\", y = \"Force [kN]\", y_unit = \"kN\" }\n";
  std::ostringstream out2, err2;
  EXPECT_EQ(
      run_cli({"blunt", "validate", (dir / "set.toml").string(), "-o", (dir / "out").string()},
              out2, err2),
      2);
  EXPECT_NE(err2.str().find("x_unit"), std::string::npos) << err2.str();
  EXPECT_NE(err2.str().find("set.toml:"), std::string::npos) << err2.str();
  EXPECT_FALSE(fs::exists(dir / "out"));
}

} // namespace
} // namespace blunt
