// Case-file parsing: a good case gives the right SI values and defaults. Bad input, one table
// row per kind, is in test_case_file_errors.cpp.
#include "../support/case_texts.hpp"
#include "../support/scratch_folder.hpp"
#include "app/case/case_file.hpp"
#include "model/core/error.hpp"
#include "model/core/sha256.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

namespace blunt {
namespace {

namespace fs = std::filesystem;
using namespace blunt::testing;

class CaseFileTest : public ::testing::Test {
protected:
  std::string write(const std::string& name, const std::string& text) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }

  Case read(const std::string& text) { return read_case_file(write("case.toml", text)); }

  const ScratchFolder scratch_{
      "case_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name())};
  const fs::path dir_ = scratch_.path;
};

TEST_F(CaseFileTest, GoodCaseGivesSiValues) {
  write("organ.msh", "placeholder: the parser only checks that the file exists\n");
  const std::string text = R"(title = "Steel bar and liver"
[run]
end_time = "1 ms"
frame_interval = "0.1 ms"
history_interval = "10 us"
dt_safety = 0.8
bulk_viscosity = { quadratic = 1.2, linear = 0.05 }
mass_scaling_dt = "0.5 us"
threads = 2
)" + steel + R"(
[[material]]
name = "liver"
law = "mooney_rivlin"
density = "1.06 g/cm^3"
nu = 0.49
C10 = "0.3 kPa"
C01 = 200
viscoelastic = { G1 = "0.631 kPa", beta1 = "0.28e-3 1/s", G2 = "1 kPa", beta2 = "100 Hz" }
failure = { max_principal_strain = 0.3 }

[[material]]
name = "fist"
law = "rigid"
density = "1.1 g/cm^3"
)" + bar + R"(
[[part]]
name = "organ"
material = "liver"
formulation = "tet4_anp"
mesh = { file = "organ.msh", group = "liver", scale = "1 mm" }

[[part]]
name = "impactor"
material = "fist"
block = { origin = ["-50 mm", 0, 0], size = ["40 mm", "40 mm", "40 mm"], divisions = [2, 2, 2] }
rigid = { mass = "489.393 g", velocity = ["6 m/s", 0, 0], angular_velocity = [0, 0, "10 1/s"], center = ["-30 mm", "20 mm", "20 mm"], inertia = ["1 g*m^2", "2 kg*cm^2", 0.003], free_translation = [true, false, false], free_rotation = [false, false, true] }

[[fix]]
name = "left_end"
box = { min = [0, 0, 0], max = [0, "10 mm", "10 mm"] }
dofs = ["x", "z"]

[[initial_velocity]]
part = "bar"
velocity = ["1 m/s", 0, 0]

[[prescribed_velocity]]
name = "platen"
node_set = "top"
velocity = [0, 0, "-0.1 m/s"]
dofs = ["z"]

[gravity]
acceleration = [0, 0, "-9.81 m/s^2"]

[[history]]
name = "tip"
node = ["100 mm", "5 mm", "5 mm"]

[[history]]
name = "bar_energy"
part = "bar"

[[history]]
name = "reaction"
boundary = "left_end"
)";
  const Case c = read(text);
  EXPECT_EQ(c.title, "Steel bar and liver");
  EXPECT_EQ(c.text, text);
  EXPECT_DOUBLE_EQ(c.run.end_time, 1e-3);
  EXPECT_DOUBLE_EQ(c.run.frame_interval, 1e-4);
  EXPECT_DOUBLE_EQ(c.run.history_interval, 1e-5);
  EXPECT_DOUBLE_EQ(c.run.dt_safety, 0.8);
  EXPECT_DOUBLE_EQ(c.run.bulk_viscosity_quadratic, 1.2);
  EXPECT_DOUBLE_EQ(c.run.bulk_viscosity_linear, 0.05);
  EXPECT_DOUBLE_EQ(c.run.mass_scaling_dt, 5e-7);
  EXPECT_EQ(c.run.threads, 2);

  ASSERT_EQ(c.materials.size(), 3u);
  EXPECT_EQ(c.materials[0].law, "elastic");
  EXPECT_DOUBLE_EQ(c.materials[0].density, 7850);
  EXPECT_DOUBLE_EQ(c.materials[0].params.at("E"), 210e9);
  EXPECT_DOUBLE_EQ(c.materials[0].params.at("nu"), 0.3);
  EXPECT_FALSE(c.materials[0].failure.active());
  const MaterialCase& liver = c.materials[1];
  EXPECT_DOUBLE_EQ(liver.density, 1060);
  EXPECT_DOUBLE_EQ(liver.params.at("C10"), 300);
  EXPECT_DOUBLE_EQ(liver.params.at("C01"), 200);
  EXPECT_DOUBLE_EQ(liver.params.at("C20"), 0); // default
  ASSERT_EQ(liver.prony.size(), 2u);
  EXPECT_DOUBLE_EQ(liver.prony[0].G, 631);
  EXPECT_DOUBLE_EQ(liver.prony[0].beta, 0.28e-3);
  EXPECT_DOUBLE_EQ(liver.prony[1].G, 1000);
  EXPECT_DOUBLE_EQ(liver.prony[1].beta, 100);
  EXPECT_EQ(liver.failure.kind, FailureCriterion::Kind::max_principal_strain);
  EXPECT_DOUBLE_EQ(liver.failure.threshold, 0.3);
  EXPECT_EQ(liver.where.key, "material[2]");
  EXPECT_EQ(liver.where.line, line_with(text, "name = \"liver\"") - 1);
  EXPECT_TRUE(c.materials[2].params.empty());

  ASSERT_EQ(c.parts.size(), 3u);
  const PartCase& b = c.parts[0];
  ASSERT_TRUE(b.block.has_value());
  EXPECT_EQ(b.formulation, Formulation::tet4);
  EXPECT_DOUBLE_EQ(b.block->size.x(), 0.1);
  EXPECT_DOUBLE_EQ(b.block->size.y(), 0.01);
  EXPECT_EQ(b.block->divisions, (std::array<int, 3>{20, 2, 2}));
  const PartCase& organ = c.parts[1];
  EXPECT_EQ(organ.formulation, Formulation::tet4_anp);
  ASSERT_TRUE(organ.mesh.has_value());
  EXPECT_EQ(fs::path(organ.mesh->file), (dir_ / "organ.msh").lexically_normal());
  EXPECT_EQ(organ.mesh->group, "liver");
  EXPECT_DOUBLE_EQ(organ.mesh->scale, 1e-3);
  const RigidCase& r = c.parts[2].rigid;
  EXPECT_DOUBLE_EQ(c.parts[2].block->origin.x(), -0.05);
  EXPECT_DOUBLE_EQ(r.mass.value(), 0.489393);
  EXPECT_DOUBLE_EQ(r.velocity.x(), 6);
  EXPECT_DOUBLE_EQ(r.angular_velocity.z(), 10);
  EXPECT_DOUBLE_EQ(r.center->x(), -0.03);
  EXPECT_DOUBLE_EQ(r.inertia->x(), 1e-3);
  EXPECT_DOUBLE_EQ(r.inertia->y(), 2e-4);
  EXPECT_DOUBLE_EQ(r.inertia->z(), 3e-3);
  EXPECT_EQ(r.free_translation, (std::array<bool, 3>{true, false, false}));
  EXPECT_EQ(r.free_rotation, (std::array<bool, 3>{false, false, true}));

  ASSERT_EQ(c.fixes.size(), 1u);
  EXPECT_EQ(c.fixes[0].name, "left_end");
  EXPECT_EQ(c.fixes[0].nodes.kind, NodeSelection::Kind::box);
  EXPECT_DOUBLE_EQ(c.fixes[0].nodes.box_max.y(), 0.01);
  EXPECT_EQ(c.fixes[0].dofs, (std::array<bool, 3>{true, false, true}));
  ASSERT_EQ(c.initial_velocities.size(), 1u);
  EXPECT_EQ(c.initial_velocities[0].nodes.kind, NodeSelection::Kind::part);
  EXPECT_EQ(c.initial_velocities[0].nodes.name, "bar");
  EXPECT_DOUBLE_EQ(c.initial_velocities[0].velocity.x(), 1);
  ASSERT_EQ(c.prescribed_velocities.size(), 1u);
  EXPECT_EQ(c.prescribed_velocities[0].nodes.kind, NodeSelection::Kind::node_set);
  EXPECT_EQ(c.prescribed_velocities[0].nodes.name, "top");
  EXPECT_EQ(c.prescribed_velocities[0].nodes.where.key, "prescribed_velocity[1].node_set");
  EXPECT_DOUBLE_EQ(c.prescribed_velocities[0].velocity.z(), -0.1);
  EXPECT_EQ(c.prescribed_velocities[0].dofs, (std::array<bool, 3>{false, false, true}));
  EXPECT_DOUBLE_EQ(c.gravity.z(), -9.81);

  ASSERT_EQ(c.histories.size(), 3u);
  EXPECT_EQ(c.histories[0].kind, HistoryCase::Kind::node);
  EXPECT_DOUBLE_EQ(c.histories[0].point.x(), 0.1);
  EXPECT_EQ(c.histories[1].kind, HistoryCase::Kind::part);
  EXPECT_EQ(c.histories[1].target, "bar");
  EXPECT_EQ(c.histories[2].kind, HistoryCase::Kind::boundary);
  EXPECT_EQ(c.histories[2].target, "left_end");
}

TEST_F(CaseFileTest, DefaultsAreFilledIn) {
  const std::string text = plastic_rib + rib_part + R"(
[[fix]]
part = "rib"
)";
  const Case c = read(text);
  EXPECT_EQ(c.title, "");
  EXPECT_DOUBLE_EQ(c.run.frame_interval, 0);
  EXPECT_DOUBLE_EQ(c.run.history_interval, 0);
  EXPECT_DOUBLE_EQ(c.run.dt_safety, 0.9);
  EXPECT_DOUBLE_EQ(c.run.bulk_viscosity_quadratic, 1.5);
  EXPECT_DOUBLE_EQ(c.run.bulk_viscosity_linear, 0.06);
  EXPECT_DOUBLE_EQ(c.run.mass_scaling_dt, 0);
  EXPECT_EQ(c.run.threads, 0);
  const ParamValues& p = c.materials[0].params;
  EXPECT_DOUBLE_EQ(p.at("E_t"), 0);
  EXPECT_DOUBLE_EQ(p.at("beta"), 0);
  EXPECT_DOUBLE_EQ(p.at("C"), 0);
  EXPECT_DOUBLE_EQ(p.at("P"), 1);
  EXPECT_TRUE(c.materials[0].prony.empty());
  EXPECT_EQ(c.parts[0].formulation, Formulation::tet4);
  EXPECT_EQ(c.parts[0].block->origin, Vec3::Zero());
  EXPECT_EQ(c.fixes[0].name, "");
  EXPECT_EQ(c.fixes[0].dofs, (std::array<bool, 3>{true, true, true}));
  EXPECT_EQ(c.gravity, Vec3::Zero());
  EXPECT_TRUE(c.histories.empty());
}

TEST_F(CaseFileTest, SurfaceAndShapeKeysAreReadInSi) {
  write("liver.stl", "placeholder: the parser only checks that the file exists\n");
  const std::string part = "\n[[part]]\nname = \"p%\"\nmaterial = \"steel\"\n";
  const auto named = [&](int i) {
    return std::string(part).replace(part.find('%'), 1, std::to_string(i));
  };
  const Case c = read(
      run_block + steel + named(1) +
      "surface = { file = \"liver.stl\", scale = \"1 mm\", element_size = \"8 mm\", mass = "
      "\"1.588 kg\", rotate = [\"90 deg\", 0, \"-0.5 rad\"], bottom_center = [\"1 mm\", 0, 0] }\n" +
      named(2) + "surface = { file = \"liver.stl\", element_size = 0.01 }\n" + named(3) +
      "shape = { kind = \"cylinder\", radius = \"60 mm\", height = \"50 mm\", axis = [0, 3, 4], "
      "element_size = \"10 mm\" }\n" +
      named(4) +
      "shape = { kind = \"plate\", size = [\"150 mm\", \"150 mm\", \"10 mm\"], element_size = \"20 "
      "mm\" }\n" +
      named(5) + "shape = { kind = \"fist\" }\n");
  ASSERT_EQ(c.parts.size(), 5u);
  const SurfaceSource& s = *c.parts[0].surface;
  EXPECT_EQ(s.file, (dir_ / "liver.stl").lexically_normal().string());
  EXPECT_DOUBLE_EQ(s.scale, 1e-3);
  EXPECT_DOUBLE_EQ(s.element_size, 8e-3);
  EXPECT_DOUBLE_EQ(*s.mass, 1.588);
  EXPECT_NEAR(s.rotate.x(), std::acos(0.0), 1e-15);
  EXPECT_EQ(s.rotate.y(), 0);
  EXPECT_EQ(s.rotate.z(), -0.5);
  EXPECT_EQ(*s.bottom_center, Vec3(1e-3, 0, 0));
  EXPECT_EQ(s.where.key, "part[1].surface.file");
  EXPECT_EQ(s.where.line, line_with(c.text, "surface = {"));
  const SurfaceSource& plain = *c.parts[1].surface; // defaults
  EXPECT_EQ(plain.scale, 1);
  EXPECT_FALSE(plain.mass);
  EXPECT_EQ(plain.rotate, Vec3::Zero());
  EXPECT_FALSE(plain.bottom_center);
  const auto& cyl = std::get<CylinderShape>(c.parts[2].shape->shape);
  EXPECT_EQ(cyl.base_center, Vec3::Zero());
  EXPECT_LT((cyl.axis - Vec3(0, 0.6, 0.8)).norm(), 1e-15); // normalized
  EXPECT_DOUBLE_EQ(cyl.radius, 0.06);
  EXPECT_DOUBLE_EQ(cyl.height, 0.05);
  EXPECT_DOUBLE_EQ(c.parts[2].shape->element_size, 0.01);
  EXPECT_EQ(std::get<BoxShape>(c.parts[3].shape->shape).size, Vec3(0.15, 0.15, 0.01));
  const auto& fist = std::get<FistShape>(c.parts[4].shape->shape); // every default
  EXPECT_EQ(fist.size, Vec3(0.09, 0.1, 0.08));
  EXPECT_EQ(fist.edge_radius, 0.02);
  EXPECT_EQ(fist.facing, Vec3(-1, 0, 0));
  EXPECT_EQ(c.parts[4].shape->element_size, 0.01);
  EXPECT_STREQ(shape_kind_name(*c.parts[4].shape), "fist");
}

TEST_F(CaseFileTest, MissingFileIsAnInputError) {
  EXPECT_THROW(read_case_file((dir_ / "absent.toml").string()), InputError);
}

TEST(ExampleCases, AllParse) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(BLUNT_SOURCE_DIR) / "cases/examples")) {
    if (entry.path().extension() != ".toml") continue;
    EXPECT_NO_THROW(read_case_file(entry.path().string())) << entry.path();
    ++count;
  }
  EXPECT_GE(count, 1);
}

TEST(CaseHash, IsTheSha256OfTheBytes) {
  // FIPS 180-4 examples; `printf abc | sha256sum` gives the same.
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

} // namespace
} // namespace blunt

namespace blunt {
namespace {

TEST_F(CaseFileTest, PrescribedVelocityTakesAnOptionalRiseTime) {
  const Case c = read(minimal + R"(
[[prescribed_velocity]]
name = "platen"
part = "bar"
velocity = [0, 0, "-2 m/s"]
rise_time = "0.5 ms"
)");
  ASSERT_EQ(c.prescribed_velocities.size(), 1u);
  EXPECT_DOUBLE_EQ(c.prescribed_velocities[0].rise_time, 0.5e-3);
  // on an [[initial_velocity]] it is an unknown key: test_case_file_errors.cpp
}

} // namespace
} // namespace blunt
