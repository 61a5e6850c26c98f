// A case built on a Gmsh mesh: two parts from two volume groups of one file (sharing nodes), a
// length scale, and a fix on a named node set (a physical surface), run under gravity.
#include "app/case/case_file.hpp"
#include "model/data/model.hpp"
#include "tests/support/model_cases.hpp"
#include "tests/support/scratch_folder.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

namespace blunt {
namespace {

TEST(MshCase, GroupsBecomePartsAndNodeSetsCanBeFixed) {
  namespace fs = std::filesystem;
  const testing::ScratchFolder scratch("msh_case");
  const fs::path& dir = scratch.path;
  const fs::path mesh = fs::path(BLUNT_SOURCE_DIR) / "tests/data/cube_two_parts.msh";
  const fs::path case_file = dir / "case.toml";
  std::ofstream(case_file) << R"([run]
end_time = "2 ms"
frame_interval = "1 ms"

[[material]]
name = "gel"
law = "elastic"
density = "1000 kg/m^3"
E = "50 kPa"
nu = 0.45

[[material]]
name = "bone"
law = "elastic"
density = "2000 kg/m^3"
E = "1 GPa"
nu = 0.3

[[part]]
name = "soft"
material = "gel"
formulation = "tet4_anp"
mesh = { file = ")" + mesh.string() +
                                  R"(", group = "soft", scale = "10 mm" }

[[part]]
name = "hard"
material = "bone"
mesh = { file = ")" + mesh.string() +
                                  R"(", group = "hard", scale = "10 mm" }

[[fix]]
name = "floor"
node_set = "bottom"

[gravity]
acceleration = [0, 0, "-9.81 m/s^2"]

[[history]]
name = "floor"
boundary = "floor"
)";
  const Case c = read_case_file(case_file.string());
  const auto model = build_model(c);
  // One file, two groups: the 8 cube corners are shared, not duplicated.
  EXPECT_EQ(model->x0.size(), 8u);
  ASSERT_EQ(model->summary.parts.size(), 2u);
  const real half_volume = 0.5 * 1e-6; // half of a 10 mm cube
  EXPECT_NEAR(model->summary.parts[0].volume, half_volume, 1e-15);
  EXPECT_NEAR(model->summary.parts[0].mass, 1000 * half_volume, 1e-12);
  EXPECT_NEAR(model->summary.parts[1].mass, 2000 * half_volume, 1e-12);
  ASSERT_EQ(model->constraints.size(), 1u);
  EXPECT_EQ(model->constraints[0].nodes.size(), 4u); // the four nodes of the bottom face
  for (const index_t n : model->constraints[0].nodes)
    EXPECT_NEAR(model->x0[n].z(), 0, 1e-15);

  testing::RecordingObserver rec;
  const RunStatistics st = run_model(*model, rec);
  ASSERT_TRUE(st.completed) << st.stop_reason;
  for (const index_t n : model->constraints[0].nodes)
    EXPECT_EQ(rec.frames.back().positions[n], model->x0[n]);
  // The floor carries the weight (within the dynamic ringing of a block dropped onto its base).
  const real weight = 9.81 * 1.5e-3;
  real mean_fz = 0;
  const auto fz = rec.series("floor.fz");
  for (const real f : fz)
    mean_fz += f / static_cast<real>(fz.size());
  EXPECT_GT(mean_fz, 0.5 * weight);
  EXPECT_LT(mean_fz, 1.5 * weight);
}

} // namespace
} // namespace blunt
