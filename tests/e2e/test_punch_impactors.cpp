// [punch] impactor = cylinder | hub | bar: each pendulum impactor is a rigid body of the mass
// asked, moving at the speed asked with its rotations locked, placed `gap` short of the skin on
// the line through the aim point, with its face (a hub's rounded) square to the blow; a bar lies
// across the blow. Their keys are refused on a fist and the fist's on them.
#include "app/case/case_file.hpp"
#include "app/commands/cli.hpp"
#include "model/build/build_model.hpp"
#include "model/mesh/shape_mesher.hpp"
#include "tests/support/scratch_folder.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

namespace blunt {
namespace {

// A 300 x 300 x 60 mm soft-tissue slab, struck from above (its top is the skin, at z = 60 mm).
std::string slab_with(const std::string& punch) {
  return R"(title = "pendulum on a slab"
[run]
end_time = "1 ms"

[[material]]
name = "soft_tissue"
law = "elastic"
density = "900 kg/m^3"
E = "0.5 MPa"
nu = 0.43

[[part]]
name = "slab"
material = "soft_tissue"
block = { origin = ["-150 mm", "-150 mm", 0], size = ["300 mm", "300 mm", "60 mm"], divisions = [10, 10, 2] }

[punch]
direction = [0, 0, -1]
speed = "4.4 m/s"
aim = ["10 mm", "-20 mm", "30 mm"]   # on a face diagonal of the top: one crossing, not two
skin = "slab"
gap = "3 mm"
)" + punch;
}

const PartSummary& part_named(const ModelSummary& s, const std::string& name) {
  const auto p = std::find_if(s.parts.begin(), s.parts.end(),
                              [&](const PartSummary& q) { return q.name == name; });
  EXPECT_NE(p, s.parts.end()) << name;
  return *p;
}

struct Placed {
  PartSummary part;
  RigidBody body;
};

Placed build_impactor(const std::string& punch) {
  const Case c = parse_case_text(slab_with(punch), "pendulum.toml");
  const auto model = build_model(c, nullptr);
  const auto body = std::find_if(model->rigid_bodies.begin(), model->rigid_bodies.end(),
                                 [](const RigidBody& b) { return b.name == "impactor"; });
  EXPECT_NE(body, model->rigid_bodies.end());
  return {part_named(summarize(*model), "impactor"), *body};
}

TEST(PunchImpactors, ACylinderStartsTheGapAboveTheSkinOverTheAimWithItsMassAndSpeed) {
  const Placed p = build_impactor("impactor = \"cylinder\"\nmass = \"23.4 kg\"\n"
                                  "diameter = \"150 mm\"\nlength = \"60 mm\"\n"
                                  "element_size = \"15 mm\"\n");
  EXPECT_NEAR(p.part.box_min.z(), 0.063, 1e-9); // the flat face, 3 mm above the skin
  EXPECT_NEAR(p.part.box_max.z() - p.part.box_min.z(), 0.060, 1e-9);
  // The face's centre over the aim point; its width the diameter (faceted: within a chord).
  EXPECT_NEAR(0.5 * (p.part.box_min.x() + p.part.box_max.x()), 0.010, 1e-3);
  EXPECT_NEAR(0.5 * (p.part.box_min.y() + p.part.box_max.y()), -0.020, 1e-3);
  EXPECT_NEAR(p.part.box_max.x() - p.part.box_min.x(), 0.150, 1e-3);
  EXPECT_NEAR(p.body.mass, 23.4, 1e-12);
  EXPECT_NEAR(p.body.velocity0.z(), -4.4, 1e-12);
  for (int i = 0; i < 3; ++i)
    EXPECT_FALSE(p.body.free_rotation[static_cast<size_t>(i)]) << "axis " << i;
}

TEST(PunchImpactors, AHubHasTheKroellFaceWithARoundedEdgeAndStartsTheGapAboveTheSkin) {
  const Placed p = build_impactor("impactor = \"hub\"\nmass = \"23.4 kg\"\n"
                                  "element_size = \"8 mm\"\n");
  EXPECT_NEAR(p.part.box_min.z(), 0.063, 1e-9);
  EXPECT_NEAR(p.part.box_max.x() - p.part.box_min.x(), 0.1524, 1e-3);
  // The rounding takes the volume below that of a sharp cylinder by the fillet's ring.
  const real sharp = std::numbers::pi * 0.0762 * 0.0762 * 0.050;
  const real rounded = edge_rounded_cylinder_volume(0.0762, 0.050, 0.0127);
  EXPECT_LT(p.part.volume, sharp - 0.5 * (sharp - rounded));
  EXPECT_NEAR(p.part.volume, rounded, 0.03 * rounded);
}

TEST(PunchImpactors, ABarLiesAcrossTheBlowAndStartsTheGapAboveTheSkin) {
  const Placed p = build_impactor("impactor = \"bar\"\nmass = \"32 kg\"\n"
                                  "diameter = \"25 mm\"\nlength = \"250 mm\"\n");
  // A vertical blow: the bar lies along x, its lowest line 3 mm above the skin.
  EXPECT_NEAR(p.part.box_min.z(), 0.063, 1e-9);
  EXPECT_NEAR(p.part.box_max.x() - p.part.box_min.x(), 0.250, 1e-9);
  EXPECT_NEAR(p.part.box_max.y() - p.part.box_min.y(), 0.025, 1e-3);
  EXPECT_NEAR(0.5 * (p.part.box_min.x() + p.part.box_max.x()), 0.010, 1e-3);
  EXPECT_NEAR(p.body.mass, 32, 1e-12);
}

TEST(PunchImpactors, AFilletedCylinderVolumeMatchesPappusAtItsLimits) {
  // No rounding: the cylinder. A rounding of the whole radius on a tall cylinder removes the
  // ring of section r^2 (1 - pi/4) at centroid radius R - (10 - 3 pi)/(12 - 3 pi) R.
  const real pi = std::numbers::pi;
  EXPECT_DOUBLE_EQ(edge_rounded_cylinder_volume(0.1, 0.2, 0), pi * 0.01 * 0.2);
  const real R = 0.1, h = 0.2, k = (10 - 3 * pi) / (12 - 3 * pi);
  EXPECT_NEAR(edge_rounded_cylinder_volume(R, h, R),
              pi * R * R * h - R * R * (1 - pi / 4) * 2 * pi * (R - k * R), 1e-15);
  // The same figure from the solid of revolution integrated directly (the disc of radius
  // R - r + sqrt(r^2 - (z - h + r)^2) over the top r of height).
  const real r = 0.03;
  const int n = 200000;
  real top = 0;
  for (int i = 0; i < n; ++i) {
    const real z = (i + 0.5) / n * r;
    const real rho = R - r + std::sqrt(r * r - z * z);
    top += pi * rho * rho * r / n;
  }
  EXPECT_NEAR(edge_rounded_cylinder_volume(R, h, r), pi * R * R * (h - r) + top, 1e-9);
}

TEST(PunchImpactors, PendulumKeysOnAFistAndFistKeysOnAPendulumAreRefused) {
  for (const auto& [punch, key] : std::vector<std::pair<std::string, std::string>>{
           {"mass = \"23.4 kg\"\n", "mass"},
           {"impactor = \"cylinder\"\nmass = \"23.4 kg\"\nfist = \"boxer\"\n", "fist"},
           {"impactor = \"hub\"\n", "mass"},
           {"impactor = \"bar\"\nmass = \"32 kg\"\nedge_radius = \"2 mm\"\n", "edge_radius"},
           {"impactor = \"hub\"\nmass = \"23.4 kg\"\nedge_radius = \"80 mm\"\n", "edge_radius"},
       }) {
    try {
      (void)parse_case_text(slab_with(punch), "pendulum.toml");
      ADD_FAILURE() << "accepted: " << punch;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("pendulum.toml"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

// The shipped hub example: a free slab with 20 kg added on its back. The hub's momentum is shared
// with the slab and the added mass, which the slab's centre-of-mass velocity carries: the three
// keep the hub's 23.4 kg x 4.3 m/s at every row (no stiffness, no support, no gravity).
TEST(PunchImpactors, AHubOnAFreeSlabWithAnAddedMassKeepsTheMomentumOfTheBlow) {
  namespace fs = std::filesystem;
  const testing::ScratchFolder scratch("hub");
  const fs::path out = scratch.path / "out"; // not there yet: the run makes it
  std::ostringstream o, e;
  ASSERT_EQ(run_cli({"blunt", "run",
                     std::string(BLUNT_SOURCE_DIR) + "/cases/examples/hub_on_free_slab.toml", "-o",
                     out.string(), "-q", "--no-figures"},
                    o, e),
            exit_code::ok)
      << e.str();
  std::ifstream file(out / "histories.csv");
  std::string header, line;
  std::getline(file, header);
  const auto column = [&](const std::string& name) {
    std::istringstream h(header);
    std::string c;
    for (int i = 0; std::getline(h, c, ','); ++i)
      if (c == name) return i;
    return -1;
  };
  const int hub = column("impactor.vz"), slab = column("slab.vz");
  ASSERT_GE(hub, 0);
  ASSERT_GE(slab, 0);
  const double momentum = 23.4 * 4.3, slab_mass = 900 * 0.3 * 0.3 * 0.06 + 20;
  double last_hub = 0;
  int rows = 0;
  while (std::getline(file, line)) {
    std::vector<double> v;
    std::istringstream r(line);
    std::string x;
    while (std::getline(r, x, ','))
      v.push_back(std::stod(x));
    EXPECT_NEAR(-23.4 * v[static_cast<size_t>(hub)] - slab_mass * v[static_cast<size_t>(slab)],
                momentum, 1e-3 * momentum)
        << "row " << rows;
    last_hub = v[static_cast<size_t>(hub)];
    ++rows;
  }
  EXPECT_GT(rows, 100);
  // By 20 ms the hub has given a good part of its momentum away.
  EXPECT_LT(-last_hub, 4.3 * 0.7);
}

} // namespace
} // namespace blunt

namespace blunt {
namespace {

// With [punch] and [injury], the organ is also drawn at the striker's peak force: the figure is
// there, and the page's caption gives the force and time report.json's contact peak gives.
TEST(PunchImpactors, TheOrganIsDrawnAtTheStrikersPeakForce) {
  namespace fs = std::filesystem;
  const testing::ScratchFolder scratch("hub_figures");
  const fs::path out = scratch.path / "out";
  std::ostringstream o, e;
  ASSERT_EQ(run_cli({"blunt", "run",
                     std::string(BLUNT_SOURCE_DIR) + "/cases/examples/hub_on_free_slab.toml", "-o",
                     out.string(), "-q", "--set", "injury.organ=\"slab\""},
                    o, e),
            exit_code::ok)
      << e.str();
  EXPECT_TRUE(fs::is_regular_file(out / "figures" / "organ_at_peak_force.png"));
  const nlohmann::json report = nlohmann::json::parse(std::ifstream(out / "report.json"));
  const nlohmann::json& peak = report["injury"]["contact_peaks"]["impactor_slab"];
  char expected[96];
  std::snprintf(expected, sizeof expected, "at the striker&apos;s peak force (%.2f kN",
                peak["peak_force_n"].get<double>() * 1e-3);
  char when[32];
  std::snprintf(when, sizeof when, "at %.1f ms)", peak["time_s"].get<double>() * 1e3);
  std::ifstream page(out / "report.html");
  const std::string html((std::istreambuf_iterator<char>(page)), {});
  EXPECT_NE(html.find(expected), std::string::npos) << expected;
  EXPECT_NE(html.find(when), std::string::npos) << when;
}

} // namespace
} // namespace blunt
