// Case-file parsing: a good case gives the right SI values and defaults; every kind of bad input
// throws InputError naming the file, the 1-based line, the dotted key and a fix.
#include "app/case_file.hpp"
#include "app/sha256.hpp"
#include "model/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <unistd.h>

namespace blunt {
namespace {

namespace fs = std::filesystem;

class CaseFileTest : public ::testing::Test {
protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("blunt_case_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }

  Case read(const std::string& text) { return read_case_file(write("case.toml", text)); }

  // Parses `text` expecting an InputError, and checks it names the case file, a line, the key
  // and a fix.
  InputError error_of(const std::string& text) {
    const std::string path = write("case.toml", text);
    try {
      read_case_file(path);
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().file, path);
      EXPECT_GT(e.where().line, 0) << e.what();
      EXPECT_NE(std::string(e.what()).find("\n  fix: "), std::string::npos) << e.what();
      return e;
    }
    ADD_FAILURE() << "no InputError for:\n" << text;
    return InputError({}, "none", "");
  }

  fs::path dir_;
};

// 1-based number of the first line of `text` containing `needle`.
int line_with(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

const std::string run_block = R"([run]
end_time = "1 ms"
)";

const std::string steel = R"(
[[material]]
name = "steel"
law = "elastic"
density = "7850 kg/m^3"
E = "210 GPa"
nu = 0.3
)";

const std::string bar = R"(
[[part]]
name = "bar"
material = "steel"
block = { origin = [0, 0, 0], size = ["100 mm", "10 mm", "10 mm"], divisions = [20, 2, 2] }
)";

const std::string minimal = run_block + steel + bar;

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
  const std::string text = run_block + R"(
[[material]]
name = "rib"
law = "plastic_kinematic"
density = 2000
E = "11.5 GPa"
nu = 0.3
sigma_y = "88 MPa"
)" + R"(
[[part]]
name = "rib"
material = "rib"
block = { size = [1, 1, 1], divisions = [1, 1, 1] }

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

TEST_F(CaseFileTest, UnknownKeyIsNamedWithTheAllowedOnes) {
  const std::string text = minimal + "density_scale = 2\n"; // lands in the last [[part]]
  const InputError e = error_of(text);
  EXPECT_EQ(e.where().key, "part[1].density_scale");
  EXPECT_EQ(e.where().line, line_with(text, "density_scale"));
  EXPECT_TRUE(contains(e.what(), "unknown key 'density_scale'")) << e.what();
  EXPECT_TRUE(contains(e.what(), "allowed keys here: name, material, formulation, block, mesh"))
      << e.what();
}

TEST_F(CaseFileTest, MisspeltKeyGetsASuggestionEvenWhenTheRealOneIsMissing) {
  const std::string text = run_block + R"(
[[material]]
name = "steel"
law = "elastic"
density = 7850
Ee = "210 GPa"
nu = 0.3
)" + bar;
  const InputError e = error_of(text);
  EXPECT_EQ(e.where().key, "material[1].Ee");
  EXPECT_EQ(e.where().line, line_with(text, "Ee ="));
  EXPECT_TRUE(contains(e.what(), "did you mean 'E'?")) << e.what();
}

TEST_F(CaseFileTest, UnknownSectionIsNamed) {
  const std::string text = minimal + "\n[airbag]\npressure = 1\n";
  const InputError e = error_of(text);
  EXPECT_EQ(e.where().key, "airbag");
  EXPECT_EQ(e.where().line, line_with(text, "[airbag]"));
  EXPECT_TRUE(contains(e.what(), "allowed keys here: title, run, material, part")) << e.what();
}

TEST_F(CaseFileTest, MissingKeyNamesTheTableLine) {
  const std::string text = run_block + R"(
[[material]]
name = "steel"
law = "elastic"
density = 7850
nu = 0.3
)" + bar;
  const InputError e = error_of(text);
  EXPECT_EQ(e.where().key, "material[1].E");
  EXPECT_EQ(e.where().line, line_with(text, "[[material]]"));
  EXPECT_TRUE(contains(e.what(), "missing required key 'E' (Young's modulus)")) << e.what();
}

TEST_F(CaseFileTest, MissingRunSection) {
  const InputError e = error_of(steel + bar);
  EXPECT_EQ(e.where().key, "run");
  EXPECT_TRUE(contains(e.what(), "end_time")) << e.what();
}

TEST_F(CaseFileTest, WrongDimensionSaysWhatWasExpected) {
  std::string text = minimal;
  text.replace(text.find("\"210 GPa\""), 9, "\"6 m/s\"");
  const InputError e = error_of(text);
  EXPECT_EQ(e.where().key, "material[1].E");
  EXPECT_EQ(e.where().line, line_with(text, "E = \"6 m/s\""));
  EXPECT_TRUE(contains(e.what(), "expected a pressure (Pa), got a velocity (m/s)")) << e.what();
}

TEST_F(CaseFileTest, WrongDimensionInAVectorNamesTheComponent) {
  std::string text = minimal;
  text.replace(text.find("\"10 mm\", \"10 mm\"]"), 7, "\"10 ms\"");
  const InputError e = error_of(text);
  EXPECT_EQ(e.where().key, "part[1].block.size");
  EXPECT_TRUE(contains(e.what(), "component y: expected a length (m), got a time (s)")) << e.what();
}

TEST_F(CaseFileTest, UnknownUnitIsRejected) {
  std::string text = minimal;
  text.replace(text.find("\"210 GPa\""), 9, "\"210 Gpa\"");
  const InputError e = error_of(text);
  EXPECT_EQ(e.where().key, "material[1].E");
  EXPECT_TRUE(contains(e.what(), "unknown unit 'Gpa'")) << e.what();
}

TEST_F(CaseFileTest, OutOfRangeUsesTheSpecRange) {
  std::string text = minimal;
  text.replace(text.find("nu = 0.3"), 8, "nu = 0.5");
  const InputError e = error_of(text);
  EXPECT_EQ(e.where().key, "material[1].nu");
  EXPECT_EQ(e.where().line, line_with(text, "nu = 0.5"));
  EXPECT_TRUE(contains(e.what(), "(-1, 0.5)")) << e.what();
}

TEST_F(CaseFileTest, NonPositiveDensityIsRejected) {
  std::string text = minimal;
  text.replace(text.find("\"7850 kg/m^3\""), 13, "0");
  const InputError e = error_of(text);
  EXPECT_EQ(e.where().key, "material[1].density");
  EXPECT_TRUE(contains(e.what(), "greater than 0")) << e.what();
}

TEST_F(CaseFileTest, NonPositiveEndTimeIsRejected) {
  const InputError e = error_of("[run]\nend_time = \"-1 ms\"\n" + steel + bar);
  EXPECT_EQ(e.where().key, "run.end_time");
  EXPECT_EQ(e.where().line, 2);
}

TEST_F(CaseFileTest, UnknownLawGetsASuggestion) {
  std::string text = minimal;
  text.replace(text.find("\"elastic\""), 9, "\"elastc\"");
  const InputError e = error_of(text);
  EXPECT_EQ(e.where().key, "material[1].law");
  EXPECT_TRUE(contains(e.what(), "did you mean 'elastic'?")) << e.what();
  EXPECT_TRUE(contains(e.what(), "mooney_rivlin")) << e.what();
}

TEST_F(CaseFileTest, CrossParameterRuleOfTheLawIsReported) {
  const InputError e = error_of(run_block + R"(
[[material]]
name = "rib"
law = "plastic_kinematic"
density = 2000
E = "11.5 GPa"
nu = 0.3
sigma_y = "88 MPa"
E_t = "20 GPa"
)" + R"(
[[part]]
name = "rib"
material = "rib"
block = { size = [1, 1, 1], divisions = [1, 1, 1] }
)");
  EXPECT_EQ(e.where().key, "material[1]");
}

TEST_F(CaseFileTest, ViscoelasticNeedsBothKeysOfATerm) {
  std::string text = minimal;
  text.insert(text.find("\n[[part]]"), "viscoelastic = { G1 = \"1 kPa\" }\n");
  const InputError e = error_of(text);
  EXPECT_EQ(e.where().key, "material[1].viscoelastic.beta1");
}

TEST_F(CaseFileTest, ViscoelasticOnlyForHyperelasticLaws) {
  const InputError e = error_of(run_block + R"(
[[material]]
name = "rib"
law = "plastic_kinematic"
density = 2000
E = "11.5 GPa"
nu = 0.3
sigma_y = "88 MPa"
viscoelastic = { G1 = "1 kPa", beta1 = "1 1/s" }
)" + bar);
  EXPECT_EQ(e.where().key, "material[1].viscoelastic");
}

TEST_F(CaseFileTest, FailureTakesOneCriterion) {
  std::string text = minimal;
  text.insert(text.find("\n[[part]]"),
              "failure = { plastic_strain = 0.02, max_principal_strain = 0.3 }\n");
  const InputError e = error_of(text);
  EXPECT_TRUE(contains(e.where().key, "material[1].failure.")) << e.where().key;
}

TEST_F(CaseFileTest, UnknownMaterialOfAPart) {
  std::string text = minimal;
  text.replace(text.find("material = \"steel\""), 18, "material = \"steal\"");
  const InputError e = error_of(text);
  EXPECT_EQ(e.where().key, "part[1].material");
  EXPECT_EQ(e.where().line, line_with(text, "material = \"steal\""));
  EXPECT_TRUE(contains(e.what(), "did you mean 'steel'?")) << e.what();
}

TEST_F(CaseFileTest, UnknownPartOfAFix) {
  const std::string text = minimal + "\n[[fix]]\npart = \"rod\"\n";
  const InputError e = error_of(text);
  EXPECT_EQ(e.where().key, "fix[1].part");
  EXPECT_EQ(e.where().line, line_with(text, "part = \"rod\""));
}

TEST_F(CaseFileTest, FixNeedsExactlyOneSelection) {
  const InputError none = error_of(minimal + "\n[[fix]]\ndofs = [\"x\"]\n");
  EXPECT_EQ(none.where().key, "fix[1].part");
  const InputError two = error_of(minimal + "\n[[fix]]\npart = \"bar\"\nnode_set = \"left\"\n");
  EXPECT_EQ(two.where().key, "fix[1]");
}

TEST_F(CaseFileTest, BadDofsAndInvertedBox) {
  const InputError dofs = error_of(minimal + "\n[[fix]]\npart = \"bar\"\ndofs = [\"x\", \"w\"]\n");
  EXPECT_EQ(dofs.where().key, "fix[1].dofs");
  const InputError box =
      error_of(minimal + "\n[[fix]]\nbox = { min = [1, 0, 0], max = [0, 1, 1] }\n");
  EXPECT_EQ(box.where().key, "fix[1].box.max");
}

TEST_F(CaseFileTest, HistoryBoundaryMustExist) {
  const std::string text = minimal + "\n[[fix]]\nname = \"left\"\npart = \"bar\"\n" +
                           "\n[[history]]\nname = \"r\"\nboundary = \"right\"\n";
  const InputError e = error_of(text);
  EXPECT_EQ(e.where().key, "history[1].boundary");
  EXPECT_TRUE(contains(e.what(), "'left'")) << e.what();
}

TEST_F(CaseFileTest, DuplicateNamesAreRejected) {
  const std::string text = minimal + steel;
  const InputError e = error_of(text);
  EXPECT_EQ(e.where().key, "material[2].name");
  EXPECT_TRUE(contains(e.what(), "duplicate material name 'steel'")) << e.what();
}

TEST_F(CaseFileTest, GeometrySourcesAreExclusiveAndFilesMustExist) {
  std::string both = minimal;
  both.insert(both.find("block = {"), "mesh = { file = \"bar.msh\" }\n");
  EXPECT_EQ(error_of(both).where().key, "part[1].mesh");
  const std::string missing = run_block + steel +
                              "\n[[part]]\nname = \"bar\"\nmaterial = \"steel\"\n" +
                              "mesh = { file = \"nowhere.msh\" }\n";
  const InputError e = error_of(missing);
  EXPECT_EQ(e.where().key, "part[1].mesh.file");
  EXPECT_TRUE(contains(e.what(), "nowhere.msh")) << e.what();
  std::string block_and_surface = minimal;
  block_and_surface.insert(block_and_surface.find("block = {"),
                           "surface = { file = \"bar.stl\", element_size = 0.01 }\n");
  EXPECT_EQ(error_of(block_and_surface).where().key, "part[1].surface");
  const std::string none = run_block + steel + "\n[[part]]\nname = \"bar\"\nmaterial = \"steel\"\n";
  const InputError e2 = error_of(none);
  EXPECT_EQ(e2.where().key, "part[1].block");
  EXPECT_TRUE(contains(e2.fix(), "shape = {")) << e2.what();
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

TEST_F(CaseFileTest, RigidTableOnlyForRigidMaterials) {
  std::string text = minimal + "rigid = { mass = \"1 kg\" }\n";
  EXPECT_EQ(error_of(text).where().key, "part[1].rigid");
}

TEST_F(CaseFileTest, WrongTypesAreNamed) {
  std::string divisions = minimal;
  divisions.replace(divisions.find("[20, 2, 2]"), 10, "[20, 2.5, 2]");
  const InputError e = error_of(divisions);
  EXPECT_EQ(e.where().key, "part[1].block.divisions");
  EXPECT_TRUE(contains(e.what(), "expected an integer, got a number")) << e.what();
  const InputError threads = error_of("[run]\nend_time = 1e-3\nthreads = \"4\"\n" + steel + bar);
  EXPECT_EQ(threads.where().key, "run.threads");
  const InputError vec = error_of(minimal + "\n[gravity]\nacceleration = [0, -9.81]\n");
  EXPECT_EQ(vec.where().key, "gravity.acceleration");
}

TEST_F(CaseFileTest, TomlSyntaxErrorGivesTheLine) {
  const std::string text = run_block + "dt_safety = = 0.9\n" + steel + bar;
  const InputError e = error_of(text);
  EXPECT_EQ(e.where().line, 3);
  EXPECT_TRUE(contains(e.what(), "TOML syntax error")) << e.what();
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
  const InputError e = error_of(minimal + R"(
[[initial_velocity]]
part = "bar"
velocity = [0, 0, "-2 m/s"]
rise_time = "0.5 ms"
)");
  EXPECT_EQ(e.where().key, "initial_velocity[1].rise_time") << e.what();
}

} // namespace
} // namespace blunt
