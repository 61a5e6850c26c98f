// The Umale kidneys meshed from their set's template. Kidney 5 (seed 000 Table 2: 73 g at
// 2.4 m/s): the boundary cap sliver Gmsh leaves on it (altitude 0.195 mm under 3.8-6.1 mm edges,
// docs/kidney5_time_step.md) is gone, so the stable step is set by the regular tets (423 ns
// before the 0.9 safety factor, measured on the frames) instead of the cap (73 ns).
#include "app/case/case_file.hpp"
#include "app/studies/validation_set.hpp"
#include "model/build/build_model.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

namespace blunt {
namespace {

// Kidney 5's case as `blunt validate` expands it (the set's fifth row, 73 g); `shape` replaces
// the template's neutral `height_exponent = 0, reference_mass = "58.4 g"` of the kidney's surface.
Case kidney_case(const std::string& shape = "") {
  const ValidationSet set =
      read_validation_set(std::string(BLUNT_SOURCE_DIR) + "/cases/validation/umale_kidney.toml");
  std::string c = expand_template(set, 4);
  if (!shape.empty()) {
    const std::string neutral = R"(height_exponent = 0, reference_mass = "58.4 g")";
    const size_t at = c.find(neutral);
    if (at == std::string::npos) throw std::runtime_error("template changed");
    c.replace(at, neutral.size(), shape);
  }
  return parse_case_text(c, set.template_path);
}

const PartSummary& kidney_of(const ModelSummary& s) {
  const auto kidney = std::find_if(s.parts.begin(), s.parts.end(),
                                   [](const PartSummary& p) { return p.name == "kidney"; });
  if (kidney == s.parts.end()) throw std::runtime_error("no kidney part");
  return *kidney;
}

TEST(KidneyMesh, KidneyFiveStepsAtItsRegularTetsNotAtACapSliver) {
  const auto model = build_model(kidney_case(), nullptr);
  const ModelSummary& s = summarize(*model);
  EXPECT_GT(s.initial_dt, 0.8 * 0.9 * 423e-9) << "a sliver still sets the step";
  EXPECT_LT(s.initial_dt, 1.1 * 0.9 * 423e-9);
  EXPECT_NEAR(kidney_of(s).mass, 0.073, 1e-9); // the template's mass, exactly
}

// height_exponent: a 73 g kidney with reference_mass 36.5 g and exponent -0.5 is stretched by
// s = 2^-0.5 along z and 2^0.25 along x and y, its mass unchanged. The meshed boxes differ from
// the surface's by the remeshing of the boundary only (well under 1 % at 5 mm elements).
TEST(KidneyMesh, AHeightExponentMakesTheOrganFlatterAtTheSameMass) {
  const auto plain = build_model(kidney_case(), nullptr);
  const auto flat =
      build_model(kidney_case(R"(height_exponent = -0.5, reference_mass = "36.5 g")"), nullptr);
  const ModelSummary plain_summary = summarize(*plain), flat_summary = summarize(*flat);
  const PartSummary &a = kidney_of(plain_summary), &b = kidney_of(flat_summary);
  EXPECT_NEAR(b.mass, a.mass, 1e-9);
  const Vec3 ea = a.box_max - a.box_min, eb = b.box_max - b.box_min;
  EXPECT_NEAR(eb.z() / ea.z(), std::pow(2.0, -0.5), 0.01);
  EXPECT_NEAR(eb.x() / ea.x(), std::pow(2.0, 0.25), 0.01);
  EXPECT_NEAR(eb.y() / ea.y(), std::pow(2.0, 0.25), 0.01);
}

// height_scale: the same stretch for every mass (an excised organ slumped on its plate). Scale
// 0.5 with exponent 0.5 at twice the reference mass gives s = 0.5 * 2^0.5 along z, 1/sqrt(s)
// along x and y, the mass unchanged.
TEST(KidneyMesh, AHeightScaleFlattensTheOrganAtTheSameMassAndComposesWithTheExponent) {
  const auto plain = build_model(kidney_case(), nullptr);
  const auto flat = build_model(kidney_case(R"(height_scale = 0.5)"), nullptr);
  const auto both = build_model(
      kidney_case(R"(height_scale = 0.5, height_exponent = 0.5, reference_mass = "36.5 g")"),
      nullptr);
  const ModelSummary plain_summary = summarize(*plain), flat_summary = summarize(*flat),
                     both_summary = summarize(*both);
  const PartSummary &a = kidney_of(plain_summary), &b = kidney_of(flat_summary),
                    &c = kidney_of(both_summary);
  EXPECT_NEAR(b.mass, a.mass, 1e-9);
  EXPECT_NEAR(c.mass, a.mass, 1e-9);
  const Vec3 ea = a.box_max - a.box_min, eb = b.box_max - b.box_min, ec = c.box_max - c.box_min;
  EXPECT_NEAR(eb.z() / ea.z(), 0.5, 0.01);
  EXPECT_NEAR(eb.x() / ea.x(), std::sqrt(2.0), 0.015);
  EXPECT_NEAR(eb.y() / ea.y(), std::sqrt(2.0), 0.015);
  const double s = 0.5 * std::sqrt(2.0);
  EXPECT_NEAR(ec.z() / ea.z(), s, 0.01);
  EXPECT_NEAR(ec.x() / ea.x(), 1 / std::sqrt(s), 0.01);
}

// orient = "principal": the BodyParts3D right kidney's principal extents are 106.3, 59.6 and
// 43.6 mm at its file size (125.5 cm^3; computed apart from blunt, from the file's triangles),
// so at 73 g (x (73 / 125.5)^(1/3)) it lies 88.7 x 49.7 x 36.4 mm, broad face down, instead of
// standing 44.2 mm tall on the template's anterior-posterior axis. The template's own rotation
// is dropped for it (orient comes first, and a rotation would turn the kidney off its face).
TEST(KidneyMesh, PrincipalOrientationLaysTheKidneyOnItsBroadFace) {
  Case c = kidney_case();
  const auto upright = build_model(c, nullptr);
  ASSERT_TRUE(c.parts[0].surface.has_value());
  c.parts[0].surface->orient = SurfaceSource::Orient::principal;
  c.parts[0].surface->rotate = Vec3::Zero();
  const auto flat = build_model(c, nullptr);
  const ModelSummary upright_summary = summarize(*upright), flat_summary = summarize(*flat);
  const PartSummary &a = kidney_of(upright_summary), &b = kidney_of(flat_summary);
  EXPECT_NEAR(b.mass, a.mass, 1e-9);
  const double f = std::cbrt(73 / 125.5);
  const Vec3 e = b.box_max - b.box_min;
  EXPECT_NEAR(e.x(), 106.3e-3 * f, 0.01 * 106.3e-3 * f);
  EXPECT_NEAR(e.y(), 59.6e-3 * f, 0.01 * 59.6e-3 * f);
  EXPECT_NEAR(e.z(), 43.6e-3 * f, 0.01 * 43.6e-3 * f);
  EXPECT_NEAR(a.box_max.z() - a.box_min.z(), 53.0e-3 * f, 0.01 * 53.0e-3 * f);
}

// The error that reading the kidney's case with `shape` raises (none: an empty one).
InputError refusal(const std::string& shape) {
  try {
    kidney_case(shape);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted: " << shape;
  return InputError({}, "", "");
}

TEST(KidneyMesh, AHeightScaleOutsideItsBoundsIsRefusedWithTheKey) {
  EXPECT_EQ(refusal("height_scale = 0.1").where().key, "part[1].surface.height_scale");
}

TEST(KidneyMesh, AHeightExponentWithoutAReferenceMassIsRefusedWithTheKey) {
  const InputError e = refusal("height_exponent = -0.5");
  EXPECT_EQ(e.where().key, "part[1].surface.height_exponent");
  EXPECT_NE(std::string(e.what()).find("reference_mass"), std::string::npos) << e.what();
}

} // namespace
} // namespace blunt
