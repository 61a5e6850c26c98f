// `blunt calibrate` with curve targets (docs/calibration.md, "Curves as targets"): the crushed
// block's measured force curves are the model's own with a hidden fast Prony term (40 kPa,
// 1000 1/s), 3 % noise in amplitude and in time. Fitted only to the curves' peak, time of peak
// and impulse, the loop must name the hidden effect among two candidates, recover its modulus
// within 25 % and bring the held-out error to about the noise; and the ISO/TS 18571 rating of
// every case's curve on the solver run at its held-out fit (which never saw that curve) must be
// above the baseline's, and close to 1.
#include "../support/crushed_block_curves.hpp"
#include "../support/scratch_folder.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

namespace blunt {
namespace {

namespace fs = std::filesystem;

constexpr double noise_level = 0.03;

// The crushed block's set and its curve set in a scratch folder.
struct Folder : testing::ScratchFolder {
  explicit Folder(const std::string& tag) : ScratchFolder("calibrate_" + tag) {
    testing::write_crushed_block_set(path);
    testing::write_crushed_block_curve_set(path);
  }
};

nlohmann::json calibrate(const Folder& f, const std::string& set_text, const std::string& out) {
  std::ofstream(f.path / (out + ".toml")) << set_text;
  std::ostringstream o, e;
  const int code = run_cli({"blunt", "calibrate", (f.path / (out + ".toml")).string(), "-o",
                            (f.path / out).string(), "--cache", (f.path / "cache").string(), "-j",
                            "2", "--blunt", BLUNT_EXECUTABLE},
                           o, e);
  EXPECT_EQ(code, 0) << e.str() << o.str();
  nlohmann::json j;
  std::ifstream(f.path / out / "calibration.json") >> j;
  return j;
}

const nlohmann::json* model_named(const nlohmann::json& j, const std::string& name) {
  for (const auto& m : j["models"])
    if (m["name"] == name) return &m;
  return nullptr;
}

TEST(CalibrateCurveTargets, NamesAHiddenFastPronyTermFromTheCurvesAndRaisesTheHeldOutRatings) {
  Folder f("curves");
  ASSERT_EQ(
      testing::write_curve_measurements(f.path,
                                        {{"material[tissue].viscoelastic.G2", "\"40 kPa\""},
                                         {"material[tissue].viscoelastic.beta2", "\"1000 1/s\""}},
                                        noise_level),
      "");
  const std::vector<std::string> targets = {"force.peak", "force.time_of_peak", "force.impulse"};
  const nlohmann::json j =
      calibrate(f,
                testing::crushed_block_curve_calibration(
                    R"(["force.peak", "force.time_of_peak", "force.impulse"])"),
                "out");
  EXPECT_EQ(j["targets"], targets);
  EXPECT_EQ(j["adopted"], "baseline + fast_viscoelasticity") << j["verdict"];
  const nlohmann::json* m = model_named(j, "baseline + fast_viscoelasticity");
  ASSERT_NE(m, nullptr);
  EXPECT_NEAR((*m)["parameters"][0]["fitted"].get<double>(), 40.0, 10.0);
  const nlohmann::json* base = model_named(j, "baseline");
  ASSERT_NE(base, nullptr);
  for (const std::string& t : targets) {
    // Held out on the surrogates and by the solver at each held-out fit: about the noise.
    EXPECT_LT((*m)["held_out_summary"][t]["rms_pct"].get<double>(), 2 * 100 * noise_level) << t;
    EXPECT_LT((*m)["solver_held_out_summary"][t]["rms_pct"].get<double>(), 2 * 100 * noise_level)
        << t;
  }
  // The baseline misses the time course: its peak comes late by far more than the noise.
  EXPECT_GT((*base)["held_out_summary"]["force.time_of_peak"]["rms_pct"].get<double>(),
            3 * 100 * noise_level);

  // The ratings, reported and not fitted, per case: before (the baseline), and on the run at
  // the fit that never saw the case's curve.
  const nlohmann::json& curves = j["curves"];
  EXPECT_FALSE(curves["rating_fitted"].get<bool>());
  EXPECT_EQ(curves["model"], "baseline + fast_viscoelasticity");
  ASSERT_EQ(curves["cases"].size(), 8u);
  for (const auto& c : curves["cases"]) {
    const std::string id = c["case"];
    const auto& force = c["curves"]["force"];
    ASSERT_TRUE(force["before"]["rating"].is_number()) << c;
    ASSERT_TRUE(force["held_out"]["rating"].is_number()) << c;
    const double before = force["before"]["rating"], after = force["held_out"]["rating"];
    EXPECT_GT(after, before) << id;
    EXPECT_GT(after, 0.95) << id;
    // The held-out fit saw the seven other cases' curves, not this one's.
    const auto& saw = c["held_out_fit_saw"];
    EXPECT_EQ(saw.size(), 7u) << id;
    for (const auto& other : saw)
      EXPECT_NE(other, id);
  }
  std::ifstream md(f.path / "out/calibration.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("## Curves (ISO/TS 18571"), std::string::npos);
}

} // namespace
} // namespace blunt
