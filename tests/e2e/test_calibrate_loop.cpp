// `blunt calibrate` on sets with an undeclared effect: "measurements" made by
// running blunt with an effect switched on that the calibrated model lacks, plus 3 % noise; the
// loop, started from the baseline and not told, must name the effect, recover its parameter
// within 25 % and bring the held-out error down to about the noise; on a set with no hidden
// effect it must add nothing, and on a set whose effect is outside the library (a lighter
// impactor: force and compression both lower, which no stiffening or softening gives) it must
// report an unexplained residual. A second call reuses every cached run.
#include "../support/crushed_block_set.hpp"
#include "../support/scratch_folder.hpp"
#include "app/commands/cli.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <unistd.h>

namespace blunt {
namespace {

namespace fs = std::filesystem;

// The crushed block's set in a scratch folder.
struct Folder : testing::ScratchFolder {
  explicit Folder(const std::string& tag) : ScratchFolder("calibrate_" + tag) {
    testing::write_crushed_block_set(path);
  }
};

constexpr double speeds[] = {0.4, 0.55, 0.7, 0.85, 1.0, 1.15, 1.3, 1.45};
// Fixed standard-normal-like draws; 3 % of them is the noise on each measured target.
constexpr double noise[2][8] = {{0.6, -1.1, 0.9, -0.4, 1.3, -0.8, 0.2, -0.7},
                                {-0.5, 1.0, -1.2, 0.3, 0.8, -0.9, 1.1, -0.1}};
constexpr double noise_level = 0.03;

std::string table(const std::vector<std::array<double, 2>>& values) {
  std::ostringstream s;
  s.precision(10);
  s << "# synthetic measurements of the crushed block (tests/e2e/test_calibrate_loop.cpp)\n"
       "id,velocity_m_s,peak_force_N,peak_strain_pct\n";
  for (size_t i = 0; i < 8; ++i)
    s << "B" << i + 1 << ',' << speeds[i] << ',' << values[i][0] << ',' << values[i][1] << '\n';
  return s.str();
}

nlohmann::json calibrate(const Folder& f, const std::string& set, const std::string& out_name,
                         std::string* output = nullptr) {
  std::ostringstream out, err;
  const int code =
      run_cli({"blunt", "calibrate", (f.path / set).string(), "-o", (f.path / out_name).string(),
               "--cache", (f.path / "cache").string(), "-j", "2", "--blunt", BLUNT_EXECUTABLE},
              out, err);
  EXPECT_EQ(code, 0) << err.str() << out.str();
  if (output) *output = out.str() + err.str();
  nlohmann::json j;
  std::ifstream(f.path / out_name / "calibration.json") >> j;
  return j;
}

// Runs the model with `hidden` switched on (as the baseline, no candidates) and writes its
// results with 3 % noise as the set's data table.
void make_measurements(const Folder& f, const std::string& hidden) {
  f.write("data.csv", table(std::vector<std::array<double, 2>>(8, {1.0, 1.0})));
  f.write("truth.toml", testing::crushed_block_calibration(hidden, false));
  const nlohmann::json truth = calibrate(f, "truth.toml", "truth");
  ASSERT_EQ(truth["cases"].size(), 8u);
  std::vector<std::array<double, 2>> values;
  for (size_t i = 0; i < 8; ++i) {
    const auto& sim = truth["cases"][i]["before_simulated"];
    values.push_back({sim["peak_force"].get<double>() * (1 + noise_level * noise[0][i]),
                      100 * sim["peak_strain"].get<double>() * (1 + noise_level * noise[1][i])});
  }
  f.write("data.csv", table(values));
  fs::remove_all(f.path / "truth");
}

double held_out_rms(const nlohmann::json& model, const std::string& target) {
  return model["held_out_summary"][target]["rms_pct"].get<double>();
}

const nlohmann::json* model_named(const nlohmann::json& j, const std::string& name) {
  for (const auto& m : j["models"])
    if (m["name"] == name) return &m;
  return nullptr;
}

TEST(CalibrateLoop, NamesAHiddenFastPronyTermRecoversItAndBringsTheErrorToTheNoise) {
  Folder f("prony");
  make_measurements(f, R"([baseline]
set = { "material[tissue].viscoelastic.G2" = "40 kPa", "material[tissue].viscoelastic.beta2" = "1000 1/s" }
)");
  f.write("set.toml", testing::crushed_block_calibration("", true));
  const nlohmann::json j = calibrate(f, "set.toml", "out");
  // (a) the right effect, adopted.
  EXPECT_EQ(j["adopted"], "baseline + fast_viscoelasticity") << j["verdict"];
  EXPECT_FALSE(j["unexplained_residual"].get<bool>());
  const nlohmann::json* m = model_named(j, "baseline + fast_viscoelasticity");
  ASSERT_NE(m, nullptr);
  // (b) its parameter within 25 %.
  EXPECT_NEAR((*m)["parameters"][0]["fitted"].get<double>(), 40.0, 10.0);
  // (c) held-out error about the noise (3 % draws of RMS 0.8: 2.5 %), from well above it.
  const nlohmann::json* base = model_named(j, "baseline");
  ASSERT_NE(base, nullptr);
  for (const std::string t : {"peak_force", "peak_strain"}) {
    EXPECT_GT(held_out_rms(*base, t), 10.0) << t;
    EXPECT_LT(held_out_rms(*m, t), 2 * 100 * noise_level) << t;
    EXPECT_LT((*m)["solver_at_fit_summary"][t]["rms_pct"].get<double>(), 2 * 100 * noise_level)
        << t;
  }
  // The forces rise with the speed, so the model beats the reference without a model (each
  // block predicted by the others' geometric mean), and the verdict does not say otherwise.
  for (const std::string t : {"peak_force", "peak_strain"})
    EXPECT_GT(j["no_model_summary"][t]["rms_pct"].get<double>(), 2 * held_out_rms(*m, t)) << t;
  EXPECT_EQ(j["verdict"].get<std::string>().find("no better than no model"), std::string::npos)
      << j["verdict"];
  EXPECT_TRUE(fs::exists(f.path / "out/calibration.md"));
  EXPECT_TRUE(fs::exists(f.path / "out/residuals.csv"));
  // The residual-against-covariate figures (gnuplot, scripts/install-deps.sh): PNG files.
  for (const std::string t : {"peak_force", "peak_strain"}) {
    std::ifstream png(f.path / ("out/residual_" + t + ".png"), std::ios::binary);
    char magic[8] = {};
    png.read(magic, 8);
    EXPECT_EQ(std::string(magic + 1, 3), "PNG") << t;
  }

  // A second call with the same inputs runs nothing and takes well under a minute.
  const auto start = std::chrono::steady_clock::now();
  const nlohmann::json again = calibrate(f, "set.toml", "out");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const auto& phase : again["run_phases"])
    EXPECT_EQ(phase["ran"], 0) << phase;
  EXPECT_LT(seconds, 60);
  EXPECT_EQ(again["adopted"], j["adopted"]);

  // The same set from another folder (a second checkout): the runs are keyed by what they
  // read, not where it lies, so the cache still serves every one.
  const fs::path copy = f.path / "checkout2";
  fs::create_directories(copy);
  for (const fs::directory_entry& e : fs::directory_iterator(f.path))
    if (e.is_regular_file()) fs::copy_file(e.path(), copy / e.path().filename());
  std::ostringstream out, err;
  ASSERT_EQ(
      run_cli({"blunt", "calibrate", (copy / "set.toml").string(), "-o", (copy / "out").string(),
               "--cache", (f.path / "cache").string(), "-j", "2", "--blunt", BLUNT_EXECUTABLE},
              out, err),
      0)
      << err.str() << out.str();
  nlohmann::json moved;
  std::ifstream(copy / "out" / "calibration.json") >> moved;
  for (const auto& phase : moved["run_phases"])
    EXPECT_EQ(phase["ran"], 0) << phase;
  EXPECT_EQ(moved["adopted"], j["adopted"]);
}

TEST(CalibrateLoop, AddsNothingWithoutAHiddenEffectAndReportsAResidualOutsideTheLibrary) {
  Folder f("null");
  make_measurements(f, "");
  f.write("set.toml", testing::crushed_block_calibration("", true));
  // (d) no hidden effect: nothing added, nothing unexplained.
  const nlohmann::json none = calibrate(f, "set.toml", "none");
  EXPECT_TRUE(none["adopted"].is_null()) << none["verdict"];
  EXPECT_TRUE(none["adopted_effects"].empty());
  EXPECT_FALSE(none["unexplained_residual"].get<bool>()) << none["verdict"];

  // (e) a lighter impactor (35 g instead of the modelled 50 g): outside the library.
  make_measurements(f, R"([baseline]
set = { "part[plate].rigid.mass" = "35 g" }
)");
  const nlohmann::json outside = calibrate(f, "set.toml", "outside");
  EXPECT_TRUE(outside["adopted"].is_null()) << outside["verdict"];
  EXPECT_TRUE(outside["unexplained_residual"].get<bool>()) << outside["verdict"];
  EXPECT_NE(outside["verdict"].get<std::string>().find("Nothing in the library explains"),
            std::string::npos)
      << outside["verdict"];
}

// A set-up effect hidden in the data: the plate arrested once the block is compressed by 8 %
// (rigid = { stop = ... }), which every speed of the set would pass without it (the slowest,
// 0.4 m/s, compresses the free block by 11 %, so the response stays smooth over the bounds).
// With a stop among the candidates the loop must name it and recover the fraction within 25 %.
TEST(CalibrateLoop, NamesAHiddenArrestOfTheImpactorAndRecoversItsCompression) {
  Folder f("arrest");
  make_measurements(f, R"([baseline]
set = { "part[plate].rigid.stop.compression" = "0.08", "part[plate].rigid.stop.of" = '"block"' }
)");
  f.write("set.toml",
          testing::crushed_block_calibration("", true) + testing::crushed_block_arrest_effect);
  const nlohmann::json j = calibrate(f, "set.toml", "out");
  EXPECT_EQ(j["adopted"], "baseline + impactor_arrest") << j["verdict"];
  const nlohmann::json* m = model_named(j, "baseline + impactor_arrest");
  ASSERT_NE(m, nullptr);
  EXPECT_NEAR((*m)["parameters"][0]["fitted"].get<double>(), 0.08, 0.02);
  for (const std::string t : {"peak_force", "peak_strain"})
    EXPECT_LT(held_out_rms(*m, t), 2 * 100 * noise_level) << t;
}

// The same hidden arrest where it makes the response kinked: at 12 % the slowest plate
// (0.4 m/s, 11 % of free compression) never reaches the stop and the others (15-36 %) do, and
// over the candidate's bounds [0.05, 0.2] the stop passes the free compression of the three
// slowest. The piecewise-linear surrogate (surrogate = "piecewise_linear") follows that kink
// between its 5 levels; with it the loop must again name the arrest and recover the fraction
// within 25 %. (The quadratic passes this set too, at 5 levels: the test checks the
// piecewise-linear path of the loop end to end, not that the quadratic fails.)
TEST(CalibrateLoop, RecoversAHiddenArrestThatSomeCasesReachWithThePiecewiseLinearSurrogate) {
  Folder f("arrest_kink");
  make_measurements(f, R"([baseline]
set = { "part[plate].rigid.stop.compression" = "0.12", "part[plate].rigid.stop.of" = '"block"' }
)");
  std::string arrest = testing::crushed_block_arrest_effect;
  arrest.replace(arrest.find("bounds = [0.05, 0.11]"), 21, "bounds = [0.05, 0.2]");
  std::string set = testing::crushed_block_calibration("", true) + arrest;
  const std::string line = "validation = \"block.toml\"\n";
  set.insert(set.find(line) + line.size(), "surrogate = \"piecewise_linear\"\n");
  f.write("set.toml", set);
  const nlohmann::json j = calibrate(f, "set.toml", "out");
  EXPECT_EQ(j["adopted"], "baseline + impactor_arrest") << j["verdict"];
  const nlohmann::json* m = model_named(j, "baseline + impactor_arrest");
  ASSERT_NE(m, nullptr);
  EXPECT_EQ((*m)["surrogate"], "piecewise_linear");
  EXPECT_NEAR((*m)["parameters"][0]["fitted"].get<double>(), 0.12, 0.03);
}

// Two hidden effects at once, a fast Prony term and a stiffer matrix, with `max_effects = 2`:
// the first effect alone leaves a residual, so the loop tries each other effect on top of it
// and must adopt both, each parameter within 25 %, the held-out error brought to the noise.
TEST(CalibrateLoop, AddsASecondHiddenEffectOnTopOfAFirstThatLeavesAResidual) {
  Folder f("two");
  make_measurements(f, R"([baseline]
set = { "material[tissue].viscoelastic.G2" = "40 kPa", "material[tissue].viscoelastic.beta2" = "1000 1/s", "material[tissue].C10" = "30 kPa" }
)");
  std::string set = testing::crushed_block_calibration("", true);
  const std::string line = "validation = \"block.toml\"\n";
  set.insert(set.find(line) + line.size(), "max_effects = 2\n");
  f.write("set.toml", set);
  const nlohmann::json j = calibrate(f, "set.toml", "out");
  ASSERT_EQ(j["adopted_effects"].size(), 2u) << j["verdict"];
  const nlohmann::json* m = nullptr;
  for (const auto& model : j["models"])
    if (model["name"] == j["adopted"]) m = &model;
  ASSERT_NE(m, nullptr) << j["adopted"];
  EXPECT_NE((*m)["extends"], "baseline") << "the pair extends the first effect";
  std::map<std::string, double> fitted;
  for (const auto& p : (*m)["parameters"])
    fitted[p["name"].get<std::string>()] = p["fitted"].get<double>();
  ASSERT_EQ(fitted.size(), 2u);
  EXPECT_NEAR(fitted["G_fast"], 40.0, 10.0);
  EXPECT_NEAR(fitted["C10"], 30.0, 7.5);
  for (const std::string t : {"peak_force", "peak_strain"}) {
    EXPECT_LT(held_out_rms(*m, t), 2 * 100 * noise_level) << t;
    EXPECT_LT((*m)["solver_at_fit_summary"][t]["rms_pct"].get<double>(), 2 * 100 * noise_level)
        << t;
  }
}

// Two resolutions (`[design]`): the designed runs of the surrogates on a cheaper model of the
// block, 2 x 2 x 1 cells (24 tetrahedra) of plain linear tetrahedra (`tet4`, which lock at
// nu = 0.49), instead of the template's 4 x 4 x 2 (192) with averaged nodal pressure; its force
// differs by a factor that changes with the speed (up to 18 %; the mesh alone, at 4-5 %, would
// not test much). The baseline before and the solver at the fit are on the template's block.
// With the surrogates scaled to the template's model at the baseline (`correction = "ratio"`,
// the default), the hidden fast Prony term must still be named, recovered within 25 % and
// brought to the noise by the solver at the fit; taken as they are (`correction = "none"`), the
// cheap runs must miss it, which shows that the correction does the work.
TEST(CalibrateLoop, FitsOnCoarseDesignedRunsScaledToTheSetsResolution) {
  Folder f("design");
  make_measurements(f, R"([baseline]
set = { "material[tissue].viscoelastic.G2" = "40 kPa", "material[tissue].viscoelastic.beta2" = "1000 1/s" }
)");
  const std::string set = testing::crushed_block_calibration("", true) +
                          "\n[design]\nset = { \"part[block].block.divisions\" = \"[2, 2, 1]\", "
                          "\"part[block].formulation\" = \"\\\"tet4\\\"\" }\n";
  f.write("set.toml", set);
  const nlohmann::json j = calibrate(f, "set.toml", "out");
  EXPECT_EQ(j["design"]["correction"], "ratio");
  double largest_departure = 0;
  for (const auto& c : j["cases"])
    largest_departure =
        std::max(largest_departure,
                 std::abs(c["design_correction"]["peak_force"]["scale"].get<double>() - 1));
  EXPECT_GT(largest_departure, 0.1) << "the cheap block must differ for the test to mean much";
  EXPECT_EQ(j["adopted"], "baseline + fast_viscoelasticity") << j["verdict"];
  const nlohmann::json* m = model_named(j, "baseline + fast_viscoelasticity");
  ASSERT_NE(m, nullptr);
  EXPECT_NEAR((*m)["parameters"][0]["fitted"].get<double>(), 40.0, 10.0);
  for (const std::string t : {"peak_force", "peak_strain"})
    EXPECT_LT((*m)["solver_at_fit_summary"][t]["rms_pct"].get<double>(), 2 * 100 * noise_level)
        << t;

  f.write("none.toml", set + "correction = \"none\"\n");
  const nlohmann::json raw = calibrate(f, "none.toml", "none");
  EXPECT_EQ(raw["design"]["correction"], "none");
  const nlohmann::json* r = model_named(raw, "baseline + fast_viscoelasticity");
  ASSERT_NE(r, nullptr);
  const bool recovered = std::abs(r->at("parameters")[0]["fitted"].get<double>() - 40.0) < 10.0;
  const bool verified = !r->contains("solver_at_fit_summary") ||
                        (r->at("solver_at_fit_summary")["peak_force"]["rms_pct"].get<double>() <
                             2 * 100 * noise_level &&
                         r->at("solver_at_fit_summary")["peak_strain"]["rms_pct"].get<double>() <
                             2 * 100 * noise_level);
  EXPECT_FALSE(recovered && verified) << raw["verdict"];
}

// A case whose runs give no result (B4: a plate at rest is no impactor, so `blunt run` refuses
// the case's end_on_rebound) is recorded as dropped, with the run's own error, and the loop
// goes on without it.
TEST(CalibrateLoop, RecordsACaseWhoseRunsFailAndGoesOnWithoutIt) {
  Folder f("failed");
  f.write("data.csv", "id,velocity_m_s,peak_force_N,peak_strain_pct\n"
                      "B1,0.5,4,20\nB2,0.8,6,25\nB3,1.1,8,30\nB4,0,5,20\n");
  f.write("set.toml", testing::crushed_block_calibration("", true));
  std::ostringstream out, err;
  const int code = run_cli({"blunt", "calibrate", (f.path / "set.toml").string(), "-o",
                            (f.path / "out").string(), "--effects", "matrix_stiffness", "-j", "2",
                            "--blunt", BLUNT_EXECUTABLE},
                           out, err);
  ASSERT_EQ(code, 0) << err.str() << out.str();
  nlohmann::json j;
  std::ifstream(f.path / "out/calibration.json") >> j;
  ASSERT_EQ(j["cases"].size(), 4u);
  for (size_t i = 0; i < 3; ++i)
    EXPECT_TRUE(j["cases"][i]["fitted"].get<bool>()) << j["cases"][i];
  const nlohmann::json& b4 = j["cases"][3];
  EXPECT_FALSE(b4["fitted"].get<bool>());
  const std::string why = b4["dropped"].get<std::string>();
  EXPECT_NE(why.find("a run failed"), std::string::npos) << why;
  EXPECT_NE(why.find("exit 2"), std::string::npos) << why;
  EXPECT_NE(why.find("end_on_rebound"), std::string::npos) << why;
  EXPECT_NE(why.find("goes on without this case"), std::string::npos) << why;
  // The models were fitted on the three others.
  ASSERT_FALSE(j["models"].empty());
  EXPECT_EQ(j["models"][0]["held_out"].size(), 3u);
  std::ifstream md(f.path / "out/calibration.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("no: a run failed"), std::string::npos);
}

// A candidate whose designed runs fail (a plate speed that reaches 0 m/s at its bound, which
// `blunt run` refuses as no impactor) is set aside with the run's error; the cases stay, and the
// other candidate is fitted on all of them.
TEST(CalibrateLoop, SetsAsideACandidateWhoseDesignedRunsFailAndKeepsEveryCase) {
  Folder f("set_aside");
  f.write("data.csv", "id,velocity_m_s,peak_force_N,peak_strain_pct\n"
                      "B1,0.5,4,20\nB2,0.8,6,25\nB3,1.1,8,30\n");
  f.write("set.toml", testing::crushed_block_calibration("", true) + R"(
[[effect]]
name = "plate_speed"
summary = "another plate speed, down to rest"
signature = "none: a candidate made to fail"
set = { "part[plate].rigid.velocity" = "[0, 0, {{v}}]" }
[[effect.parameter]]
name = "v"
unit = "m/s"
bounds = [-1, 0]
start = -0.5
neutral = -0.5
)");
  std::ostringstream out, err;
  const int code = run_cli({"blunt", "calibrate", (f.path / "set.toml").string(), "-o",
                            (f.path / "out").string(), "--effects", "matrix_stiffness,plate_speed",
                            "-j", "2", "--blunt", BLUNT_EXECUTABLE},
                           out, err);
  ASSERT_EQ(code, 0) << err.str() << out.str();
  nlohmann::json j;
  std::ifstream(f.path / "out/calibration.json") >> j;
  for (const auto& c : j["cases"])
    EXPECT_TRUE(c["fitted"].get<bool>()) << c;
  const nlohmann::json* bad = model_named(j, "baseline + plate_speed");
  ASSERT_NE(bad, nullptr);
  EXPECT_FALSE(bad->at("analysed").get<bool>());
  const std::string why = bad->at("why").get<std::string>();
  EXPECT_NE(why.find("a designed run of B1 failed"), std::string::npos) << why;
  EXPECT_NE(why.find("end_on_rebound"), std::string::npos) << why;
  const nlohmann::json* good = model_named(j, "baseline + matrix_stiffness");
  ASSERT_NE(good, nullptr);
  EXPECT_EQ(good->at("held_out").size(), 3u);
  EXPECT_NE(j["verdict"].get<std::string>().find("Not analysed, a designed run having failed: "
                                                 "baseline + plate_speed"),
            std::string::npos)
      << j["verdict"];
}

// A hidden Prony term of another time constant than the fixed candidate's (G = 40 kPa, beta =
// 250 1/s for the candidate's 1000 1/s): the fixed candidate cannot fit it at any modulus (its
// arm damps more than it stiffens over the 3-5 ms pulses, so the force it gives at the right
// compression is 10-12 % low), and the loop must leave its held-out error above twice the noise;
// the candidate that fits its decay constant too (`rate_stiffening`) must be adopted, bring the
// held-out error to the noise, and recover both the modulus and the decay constant.
TEST(CalibrateLoop, FitsTheTimeConstantOfAHiddenPronyTermThatTheFixedCandidateMisses) {
  Folder f("rate");
  make_measurements(f, R"([baseline]
set = { "material[tissue].viscoelastic.G2" = "40 kPa", "material[tissue].viscoelastic.beta2" = "250 1/s" }
)");
  std::string set =
      testing::crushed_block_calibration("", true) + testing::crushed_block_rate_effect;
  f.write("set.toml", set);
  std::ostringstream out, err;
  const int code = run_cli(
      {"blunt", "calibrate", (f.path / "set.toml").string(), "-o", (f.path / "out").string(),
       "--effects", "fast_viscoelasticity,rate_stiffening", "-j", "2", "--blunt", BLUNT_EXECUTABLE},
      out, err);
  ASSERT_EQ(code, 0) << err.str() << out.str();
  nlohmann::json j;
  std::ifstream(f.path / "out/calibration.json") >> j;
  const nlohmann::json* fixed = model_named(j, "baseline + fast_viscoelasticity");
  const nlohmann::json* rate = model_named(j, "baseline + rate_stiffening");
  ASSERT_NE(fixed, nullptr);
  ASSERT_NE(rate, nullptr);
  EXPECT_GT(held_out_rms(*fixed, "peak_force"), 2 * 100 * noise_level);
  EXPECT_EQ(j["adopted"], "baseline + rate_stiffening") << j["verdict"];
  for (const std::string t : {"peak_force", "peak_strain"})
    EXPECT_LT(held_out_rms(*rate, t), 2 * 100 * noise_level) << t;
  std::map<std::string, double> fitted;
  for (const auto& p : (*rate)["parameters"])
    fitted[p["name"].get<std::string>()] = p["fitted"].get<double>();
  EXPECT_NEAR(fitted["G_rate"], 40.0, 10.0);
  EXPECT_NEAR(fitted["beta_rate"], 250.0, 62.5);
}

} // namespace
} // namespace blunt
