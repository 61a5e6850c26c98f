// [punch]: the fist it adds has the preset's mass and the blow's velocity, starts `gap` short of
// the skin on the line through the aim point, and strikes it; bad punch input is refused.
#include "app/case/case_file.hpp"
#include "app/commands/cli.hpp"
#include "model/build/build_model.hpp"
#include "tests/support/scratch_folder.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>

namespace blunt {
namespace {

namespace fs = std::filesystem;

// A 200 x 200 x 60 mm soft-tissue slab (seed 001 Table 1) on nothing, struck from above.
std::string slab_punch(const std::string& punch) {
  return R"(title = "punch on a slab"
[run]
end_time = "2 ms"
frame_interval = "0.5 ms"
history_interval = "0.05 ms"

[[material]]
name = "soft_tissue"
law = "elastic"
density = "900 kg/m^3"
E = "0.5 MPa"
nu = 0.43

[[part]]
name = "slab"
material = "soft_tissue"
formulation = "tet4_anp"
block = { origin = ["-100 mm", "-100 mm", 0], size = ["200 mm", "200 mm", "60 mm"], divisions = [10, 10, 3] }

[[fix]]
name = "floor"
box = { min = ["-101 mm", "-101 mm", "-1 mm"], max = ["101 mm", "101 mm", "1 mm"] }
)" + punch;
}

const std::string good_punch = R"(
[punch]
direction = [0, 0, -1]
speed = "8 m/s"
fist = "untrained"
aim = ["20 mm", "-10 mm", "30 mm"]
skin = "slab"
gap = "2 mm"

[injury]
organ = "slab"
fracture_parts = []
)";

TEST(PunchCase, FistStartsOnTheSkinOverTheAimPointWithThePresetMassAndSpeed) {
  const Case c = parse_case_text(slab_punch(good_punch), "punch.toml");
  ASSERT_TRUE(c.punch);
  EXPECT_DOUBLE_EQ(c.punch->mass, 1.33);
  EXPECT_DOUBLE_EQ(c.punch->momentum(), 1.33 * 8);
  const auto model = build_model(c, nullptr);
  const ModelSummary& s = summarize(*model);
  ASSERT_TRUE(s.strike);
  // The line through the aim point along -z enters the slab at its top, 30 mm above the aim.
  EXPECT_NEAR(s.strike->skin_point.x(), 0.020, 1e-12);
  EXPECT_NEAR(s.strike->skin_point.y(), -0.010, 1e-12);
  EXPECT_NEAR(s.strike->skin_point.z(), 0.060, 1e-12);
  EXPECT_NEAR(s.strike->depth_of_aim, 0.030, 1e-12);
  // The fist's lowest node is 2 mm above the skin, its centroid over the aim point.
  const auto fist = std::find_if(s.parts.begin(), s.parts.end(),
                                 [](const PartSummary& p) { return p.name == "fist"; });
  ASSERT_NE(fist, s.parts.end());
  EXPECT_NEAR(fist->box_min.z(), 0.062, 1e-9);
  EXPECT_NEAR(0.5 * (fist->box_min.x() + fist->box_max.x()), 0.020, 2e-3);
  EXPECT_NEAR(0.5 * (fist->box_min.y() + fist->box_max.y()), -0.010, 2e-3);
  const auto body = std::find_if(model->rigid_bodies.begin(), model->rigid_bodies.end(),
                                 [](const RigidBody& b) { return b.name == "fist"; });
  ASSERT_NE(body, model->rigid_bodies.end());
  EXPECT_NEAR(body->mass, 1.33, 1e-12);
}

TEST(PunchCase, TheBlowPushesTheSkinAndReportsItsMomentumAndContactForce) {
  const testing::ScratchFolder scratch("punch");
  const fs::path& dir = scratch.path;
  std::ofstream(dir / "punch.toml") << slab_punch(good_punch);
  std::ostringstream out, err;
  ASSERT_EQ(
      run_cli({"blunt", "run", (dir / "punch.toml").string(), "-o", (dir / "out").string(), "-q"},
              out, err),
      exit_code::ok)
      << err.str();
  std::ifstream file(dir / "out" / "report.json");
  const nlohmann::json r = nlohmann::json::parse(file);
  EXPECT_NEAR(r["punch"]["momentum_kg_m_s"].get<double>(), 1.33 * 8, 1e-12);
  EXPECT_EQ(r["punch"]["fist"], "untrained");
  // The fist meets the skin after 2 mm at 8 m/s (0.25 ms) and pushes it: a contact force of the
  // order of the fist's momentum over the few milliseconds of the blow (10.6 N s / 2 ms = 5 kN at
  // most if it stopped dead in 2 ms; a soft slab takes longer).
  const double peak = r["injury"]["contact_peaks"]["fist_slab"]["peak_force_n"].get<double>();
  EXPECT_GT(peak, 50);
  EXPECT_LT(peak, 5300);
  EXPECT_GT(r["injury"]["contact_peaks"]["fist_slab"]["time_s"].get<double>(), 0.25e-3);
}

TEST(PunchCase, BadPunchInputIsRefusedWithTheKey) {
  for (const auto& [punch, message] : std::vector<std::pair<std::string, std::string>>{
           {"[punch]\ndirection = \"sideways\"\nspeed = \"6 m/s\"\naim = [0, 0, \"30 mm\"]\nskin = "
            "\"slab\"\n",
            "unknown punch direction"},
           {"[punch]\ndirection = \"frontal\"\nspeed = \"0 m/s\"\naim = [0, 0, \"30 mm\"]\nskin = "
            "\"slab\"\n",
            "speed"},
           {"[punch]\ndirection = \"frontal\"\nspeed = \"6 m/s\"\nfist = \"heavy\"\naim = [0, 0, "
            "\"30 mm\"]\nskin = \"slab\"\n",
            "fist"},
           {"[punch]\ndirection = \"frontal\"\nspeed = \"6 m/s\"\nskin = \"slab\"\n", "aim"},
           {"[punch]\ndirection = \"frontal\"\nspeed = \"6 m/s\"\naim = [0, 0, \"30 mm\"]\nskin = "
            "\"skin\"\n",
            "unknown part 'skin'"},
           {"[punch]\ndirection = [0, 0, 0]\nspeed = \"6 m/s\"\naim = [0, 0, \"30 mm\"]\nskin = "
            "\"slab\"\n",
            "zero vector"}}) {
    try {
      parse_case_text(slab_punch(punch), "punch.toml");
      ADD_FAILURE() << "accepted: " << punch;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("punch.toml"), std::string::npos) << e.what();
    }
  }
  // A part named as the striker [punch] adds is refused at that part, not at a [punch] key.
  std::string clash = slab_punch(good_punch);
  clash.insert(clash.find("[[fix]]"), "[[part]]\nname = \"fist\"\nmaterial = \"soft_tissue\"\n"
                                      "block = { origin = [1, 1, 1], size = [0.01, 0.01, 0.01], "
                                      "divisions = [1, 1, 1] }\n\n");
  try {
    parse_case_text(clash, "punch.toml");
    ADD_FAILURE() << "a part named fist beside [punch] was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "part[2].name") << e.what();
    EXPECT_NE(e.problem().find("a part is named 'fist', the name of the fist that [punch] adds"),
              std::string::npos)
        << e.what();
  }
  // An aim point above the slab is outside the body: refused when the model is built.
  const Case outside = parse_case_text(
      slab_punch("[punch]\ndirection = [0, 0, -1]\nspeed = \"6 m/s\"\naim = [0, 0, \"90 mm\"]\n"
                 "skin = \"slab\"\n"),
      "punch.toml");
  try {
    build_model(outside, nullptr);
    ADD_FAILURE() << "an aim point outside the body was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("outside the body"), std::string::npos) << e.what();
  }
}

} // namespace
} // namespace blunt
