// The Umale kidneys meshed from their template. Kidney 5 of the Umale set (seed 000 Table 2: 73 g
// at 2.4 m/s) meshed from its template: the boundary cap sliver Gmsh leaves on it (altitude 0.195
// mm under 3.8-6.1 mm edges, docs/kidney5_time_step.md) is gone, so the stable step is set by the
// regular tets (423 ns before the 0.9 safety factor, measured on the frames) instead of the cap (73
// ns).
#include "app/case_file.hpp"
#include "model/build/build_model.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

namespace blunt {
namespace {

std::string replaced(std::string text, const std::string& key, const std::string& value) {
  for (size_t at = text.find(key); at != std::string::npos; at = text.find(key, at))
    text.replace(at, key.size(), value);
  return text;
}

// The Umale template for one kidney; `shape` replaces the template's neutral
// `height_exponent = 0, reference_mass = "58.4 g"` of the kidney's surface entry.
Case kidney_case(const std::string& mass, const std::string& shape = "") {
  const std::string dir = std::string(BLUNT_SOURCE_DIR) + "/cases/validation";
  std::ifstream file(dir + "/umale_kidney.case.toml");
  std::stringstream text;
  text << file.rdbuf();
  std::string c = replaced(text.str(), "{{template_dir}}", dir);
  c = replaced(c, "{{id}}", "5");
  c = replaced(c, "{{mass}}", "\"" + mass + "\"");
  c = replaced(c, "{{velocity}}", "\"-2.4 m/s\"");
  if (!shape.empty()) {
    const std::string neutral = R"(height_exponent = 0, reference_mass = "58.4 g")";
    if (c.find(neutral) == std::string::npos) throw std::runtime_error("template changed");
    c = replaced(c, neutral, shape);
  }
  return parse_case_text(c, dir + "/kidney5.toml");
}

const PartSummary& kidney_of(const ModelSummary& s) {
  const auto kidney = std::find_if(s.parts.begin(), s.parts.end(),
                                   [](const PartSummary& p) { return p.name == "kidney"; });
  if (kidney == s.parts.end()) throw std::runtime_error("no kidney part");
  return *kidney;
}

TEST(KidneyMesh, KidneyFiveStepsAtItsRegularTetsNotAtACapSliver) {
  const auto model = build_model(kidney_case("73 g"), nullptr);
  const ModelSummary& s = summarize(*model);
  EXPECT_GT(s.initial_dt, 0.8 * 0.9 * 423e-9) << "a sliver still sets the step";
  EXPECT_LT(s.initial_dt, 1.1 * 0.9 * 423e-9);
  EXPECT_NEAR(kidney_of(s).mass, 0.073, 1e-9); // the template's mass, exactly
}

// height_exponent: a 73 g kidney with reference_mass 36.5 g and exponent -0.5 is stretched by
// s = 2^-0.5 along z and 2^0.25 along x and y, its mass unchanged. The meshed boxes differ from
// the surface's by the remeshing of the boundary only (well under 1 % at 5 mm elements).
TEST(KidneyMesh, AHeightExponentMakesTheOrganFlatterAtTheSameMass) {
  const auto plain = build_model(kidney_case("73 g"), nullptr);
  const auto flat = build_model(
      kidney_case("73 g", R"(height_exponent = -0.5, reference_mass = "36.5 g")"), nullptr);
  const ModelSummary plain_summary = summarize(*plain), flat_summary = summarize(*flat);
  const PartSummary &a = kidney_of(plain_summary), &b = kidney_of(flat_summary);
  EXPECT_NEAR(b.mass, a.mass, 1e-9);
  const Vec3 ea = a.box_max - a.box_min, eb = b.box_max - b.box_min;
  EXPECT_NEAR(eb.z() / ea.z(), std::pow(2.0, -0.5), 0.01);
  EXPECT_NEAR(eb.x() / ea.x(), std::pow(2.0, 0.25), 0.01);
  EXPECT_NEAR(eb.y() / ea.y(), std::pow(2.0, 0.25), 0.01);
}

TEST(KidneyMesh, AHeightExponentWithoutAReferenceMassIsRefusedWithTheKey) {
  try {
    kidney_case("73 g", "height_exponent = -0.5");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "part[1].surface.height_exponent");
    EXPECT_NE(std::string(e.what()).find("reference_mass"), std::string::npos) << e.what();
  }
}

} // namespace
} // namespace blunt
