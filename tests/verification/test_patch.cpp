// Patch test: on an irregular tet mesh, a linear displacement field must give the exact constant
// deformation gradient in every element, the same stress everywhere, and zero net internal force
// at every interior node (the discrete equilibrium of a homogeneous stress field).
#include "app/studies/verification_cases.hpp"
#include "model/elements/tet4.hpp"
#include "model/solver/step_phases.hpp"
#include "tests/support/model_cases.hpp"

#include <gtest/gtest.h>

namespace blunt {
namespace {

using testing::block_part;
using testing::material;
using testing::seed_cortical_bone;
using testing::seed_liver_mooney_rivlin;

struct PatchCase {
  std::string name;
  std::string law;
  ParamValues params;
  Formulation formulation;
};

// gtest prints a parameter in the test list (and ctest puts it in the test name): by its name,
// not as the bytes of the struct, which change with every build.
void PrintTo(const PatchCase& pc, std::ostream* os) {
  *os << pc.name;
}

class PatchTest : public ::testing::TestWithParam<PatchCase> {};

TEST_P(PatchTest, LinearFieldGivesExactStrainAndInteriorEquilibrium) {
  const PatchCase& pc = GetParam();
  Case c;
  c.run.end_time = 1;
  c.materials.push_back(material("m", pc.law, 1000, pc.params));
  c.parts.push_back(
      block_part("cube", "m", Vec3::Zero(), Vec3(1, 1, 1), {3, 3, 3}, pc.formulation));
  Model m = *build_model(c);

  // Make the mesh irregular: move interior nodes by up to 10 % of the cell size.
  const std::vector<bool> interior = distort_unit_cube_interior(m, 3);
  for (const TetBlock& b : m.blocks)
    for (index_t e = 0; e < b.size(); ++e)
      ASSERT_GT(b.volume0[e], 0);

  Mat3 A;
  A << 1.05, 0.02, -0.01, 0.03, 0.97, 0.015, -0.02, 0.01, 1.02;
  const Vec3 shift(0.1, -0.2, 0.3);
  SolverState s = initial_state(m);
  for (size_t n = 0; n < s.x.size(); ++n)
    s.x[n] = A * m.x0[n] + shift;
  ElementPassSettings settings{1e-6, 1.5, 0.06, true};
  const ElementPassResult r = compute_internal_forces(m, s, settings);
  ASSERT_EQ(r.inverted, std::numeric_limits<index_t>::max());

  const BlockState& bs = s.blocks[0];
  const auto& sigma0 = bs.cauchy[0];
  real stress_scale = 0;
  for (const real v : sigma0)
    stress_scale = std::max(stress_scale, std::abs(v));
  ASSERT_GT(stress_scale, 0);
  for (index_t e = 0; e < m.blocks[0].size(); ++e) {
    const auto& t = m.blocks[0].nodes[e];
    const Mat3 F =
        tet4::nodal_gradient({s.x[t[0]], s.x[t[1]], s.x[t[2]], s.x[t[3]]}, m.blocks[0].grad_N0[e]);
    EXPECT_LT((F - A).cwiseAbs().maxCoeff(), 1e-12) << "element " << e;
    EXPECT_NEAR(bs.J[e], A.determinant(), 1e-12);
    for (int k = 0; k < 6; ++k)
      EXPECT_NEAR(bs.cauchy[e][k], sigma0[k], 1e-9 * stress_scale);
  }
  // Interior nodes: the corner forces of a uniform stress cancel exactly.
  const real force_scale = stress_scale * (1.0 / 3) * (1.0 / 3); // stress times a face area
  int checked = 0;
  for (size_t n = 0; n < s.x.size(); ++n) {
    if (!interior[n]) continue;
    EXPECT_LT(s.f_int[n].norm(), 1e-9 * force_scale) << "node " << n;
    ++checked;
  }
  EXPECT_EQ(checked, 8); // the 2 x 2 x 2 interior nodes of a 3 x 3 x 3 cell block
}

INSTANTIATE_TEST_SUITE_P(
    Laws, PatchTest,
    ::testing::Values(
        PatchCase{"elastic_tet4", "elastic", {{"E", 1e6}, {"nu", 0.3}}, Formulation::tet4},
        PatchCase{"elastic_anp", "elastic", {{"E", 1e6}, {"nu", 0.49}}, Formulation::tet4_anp},
        PatchCase{"mooney_rivlin_anp", "mooney_rivlin", seed_liver_mooney_rivlin(),
                  Formulation::tet4_anp},
        PatchCase{"plastic_kinematic_tet4", "plastic_kinematic", seed_cortical_bone(),
                  Formulation::tet4}),
    [](const ::testing::TestParamInfo<PatchCase>& info) { return info.param.name; });

} // namespace
} // namespace blunt
