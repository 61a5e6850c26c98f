// The batch element kernel (W elements per SIMD lane set, model/solver/batch_kernel.hpp) against
// the scalar kernel on a distorted, partly eroded, mass-scaled mesh whose Jacobians reach far
// from 1, with and without Prony viscosity: forces, stresses, Jacobians, bulk viscosity,
// dissipation, stable step and the inverted-element diagnosis must agree, to the last bit: the
// lanes repeat the scalar arithmetic in the same order with the same rounding (both compiled
// without fused multiply-adds, model/CMakeLists.txt), on every instruction set. Then: the batch
// kernel gives the same bits on one and two threads.
#include "model/elements/tet4.hpp"
#include "model/solver/step_phases.hpp"
#include "tests/support/model_cases.hpp"

#include <cstring>
#include <gtest/gtest.h>
#include <omp.h>
#include <random>

namespace blunt {
namespace {

using testing::block_part;
using testing::material;
using testing::seed_liver_mooney_rivlin;

struct BatchCase {
  std::string name;
  std::string law;
  ParamValues params;
  Formulation formulation;
  std::vector<PronyTerm> prony = {};
  FailureCriterion failure = {};
};

struct KernelCase {
  BatchCase law;
  ElementKernel kernel;
};

void PrintTo(const KernelCase& kc, std::ostream* os) {
  *os << kc.law.name << "_" << static_cast<int>(kc.kernel);
}

bool processor_has(ElementKernel k) {
  if (k == ElementKernel::batch_avx512) return __builtin_cpu_supports("avx512f");
  if (k == ElementKernel::batch_avx2) return __builtin_cpu_supports("avx2");
  return true;
}

// A 5 x 4 x 3 cell block (360 tets, so chunks end in a partial batch), interior nodes jittered
// by up to 15 % of a cell, every element's reference data recomputed; every third element
// mass-scaled.
Model distorted_model(const BatchCase& bc, std::array<int, 3> cells = {5, 4, 3}) {
  Case c;
  c.run.end_time = 1;
  c.materials.push_back(material("m", bc.law, 1000, bc.params));
  c.materials.back().prony = bc.prony;
  c.materials.back().failure = bc.failure;
  const Vec3 size = 0.01 * Vec3(cells[0], cells[1], cells[2]);
  c.parts.push_back(block_part("block", "m", Vec3::Zero(), size, cells, bc.formulation));
  Model m = *build_model(c);
  std::mt19937 rng(11);
  std::uniform_real_distribution<real> jitter(-0.0015, 0.0015);
  for (Vec3& X : m.x0)
    if ((X.array() > 1e-9).all() && (X.array() < size.array() - 1e-9).all())
      X += Vec3(jitter(rng), jitter(rng), jitter(rng));
  for (TetBlock& b : m.blocks) {
    b.density_scale.assign(b.nodes.size(), 1);
    for (index_t e = 0; e < b.size(); ++e) {
      const auto& t = b.nodes[e];
      const std::array<Vec3, 4> X{m.x0[t[0]], m.x0[t[1]], m.x0[t[2]], m.x0[t[3]]};
      b.grad_N0[e] = tet4::shape_gradients(X);
      b.volume0[e] = tet4::signed_volume(X[0], X[1], X[2], X[3]);
      if (e % 3 == 0) b.density_scale[e] = 2.5;
    }
  }
  return m;
}

// Moves the nodes to x = X + u(X) with a gradient that grows along x (J from about 0.8 to 1.5,
// so both branches of the inverse cube root run) plus noise, and gives them a velocity field
// that compresses some elements and stretches others.
void deform(const Model& m, SolverState& s, real amount, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<real> noise(-1, 1);
  for (size_t n = 0; n < s.x.size(); ++n) {
    const Vec3& X = m.x0[n];
    const real t = X.x() / 0.05; // 0 .. 1 along the block
    const Vec3 u(amount * (0.4 * t - 0.2) * X.x(), 0.1 * amount * X.z(), -0.05 * amount * X.y());
    s.x[n] = X + u + 2e-4 * Vec3(noise(rng), noise(rng), noise(rng));
    s.v[n] = Vec3(noise(rng), noise(rng), noise(rng));
  }
}

real max_abs(real scale, real v) {
  return std::max(scale, std::abs(v));
}

class BatchKernelTest : public ::testing::TestWithParam<KernelCase> {};

TEST_P(BatchKernelTest, AgreesWithTheScalarKernelOnADistortedErodedMesh) {
  const KernelCase& kc = GetParam();
  if (!processor_has(kc.kernel)) GTEST_SKIP() << "this processor lacks the instruction set";
  const Model m = distorted_model(kc.law);
  SolverState scalar = initial_state(m), batch = initial_state(m);
  for (SolverState* s : {&scalar, &batch}) { // erode a few elements, in and across batches
    BlockState& bs = s->blocks[0];
    for (const index_t e : {3, 17, 18, 19, 20, 101, 200})
      bs.alive[static_cast<size_t>(e)] = 0;
    if (m.blocks[0].formulation == Formulation::tet4_anp)
      sum_nodal_reference_volumes(m.blocks[0], bs);
  }
  // Two passes, so that the previous J and bulk pressure enter the viscous work.
  for (int pass = 0; pass < 2; ++pass) {
    deform(m, scalar, pass == 0 ? 1.0 : 1.2, 5 + pass);
    deform(m, batch, pass == 0 ? 1.0 : 1.2, 5 + pass);
    const ElementPassResult rs =
        compute_internal_forces(m, scalar, {1e-6, 1.5, 0.06, true, ElementKernel::scalar});
    const ElementPassResult rb =
        compute_internal_forces(m, batch, {1e-6, 1.5, 0.06, true, kc.kernel});
    ASSERT_EQ(rs.inverted, std::numeric_limits<index_t>::max());
    EXPECT_EQ(rb.inverted, rs.inverted);
    EXPECT_FALSE(rb.non_finite);
    EXPECT_EQ(rb.min_dt, rs.min_dt);
    EXPECT_EQ(rb.failed, rs.failed);
    if (kc.law.failure.active()) { // some elements fail in the first pass, not all
      if (pass == 0) {
        EXPECT_GT(rs.failed, 5);
      }
      EXPECT_LT(rs.failed, m.blocks[0].size() / 2);
    }

    const BlockState &a = scalar.blocks[0], &b = batch.blocks[0];
    real J_min = 10, J_max = 0, f_scale = 0, sigma_scale = 0, q_scale = 0, w_scale = 0;
    real d_scale = 0;
    int expanding = 0;
    for (index_t e = 0; e < m.blocks[0].size(); ++e) {
      if (!a.alive[e]) continue;
      expanding += a.bulk_q[e] == 0;
      J_min = std::min(J_min, a.J[e]), J_max = std::max(J_max, a.J[e]);
      q_scale = max_abs(q_scale, a.bulk_q[e]);
      w_scale = max_abs(w_scale, a.bulk_viscous_work[e]);
      d_scale = max_abs(d_scale, a.dissipated[e]);
      for (const real v : a.cauchy[e])
        sigma_scale = max_abs(sigma_scale, v);
    }
    for (const Vec3& f : scalar.f_int)
      f_scale = std::max(f_scale, f.norm());
    // The field reaches both branches of J^(-1/3) and both signs of div v.
    EXPECT_LT(J_min, 0.9);
    EXPECT_GT(J_max, 1.1);
    ASSERT_GT(q_scale, 0);
    EXPECT_GT(expanding, 50);
    ASSERT_GT(f_scale, 0);
    ASSERT_GT(sigma_scale, 0);
    if (pass == 1) {
      ASSERT_GT(w_scale, 0);
      if (!kc.law.prony.empty() || kc.law.law == "plastic_kinematic") {
        ASSERT_GT(d_scale, 0);
      }
    }
    for (index_t e = 0; e < m.blocks[0].size(); ++e) {
      EXPECT_EQ(b.J[e], a.J[e]) << "element " << e;
      EXPECT_EQ(b.bulk_q[e], a.bulk_q[e]) << "element " << e;
      EXPECT_EQ(b.bulk_viscous_work[e], a.bulk_viscous_work[e]);
      EXPECT_EQ(b.dissipated[e], a.dissipated[e]);
      EXPECT_EQ(b.alive[e], a.alive[e]) << "element " << e;
      EXPECT_EQ(b.failed_now[e], a.failed_now[e]) << "element " << e;
      EXPECT_EQ(b.eroded_energy[e], a.eroded_energy[e]) << "element " << e;
      EXPECT_EQ(b.plastic_strain[e], a.plastic_strain[e]) << "element " << e;
      for (int k = 0; k < 6; ++k)
        EXPECT_EQ(b.cauchy[e][k], a.cauchy[e][k]) << "element " << e;
    }
    for (size_t n = 0; n < scalar.f_int.size(); ++n)
      EXPECT_EQ(batch.f_int[n], scalar.f_int[n]) << "node " << n;
  }
}

TEST_P(BatchKernelTest, NamesTheSameInvertedElementAsTheScalarKernel) {
  const KernelCase& kc = GetParam();
  if (!processor_has(kc.kernel)) GTEST_SKIP() << "this processor lacks the instruction set";
  const Model m = distorted_model(kc.law);
  SolverState scalar = initial_state(m), batch = initial_state(m);
  // Push one interior node through the opposite faces of its elements.
  const index_t n = m.blocks[0].nodes[150][0];
  for (SolverState* s : {&scalar, &batch})
    s->x[n] += Vec3(0.03, 0.03, 0.03);
  const ElementPassResult rs =
      compute_internal_forces(m, scalar, {1e-6, 1.5, 0.06, false, ElementKernel::scalar});
  const ElementPassResult rb =
      compute_internal_forces(m, batch, {1e-6, 1.5, 0.06, false, kc.kernel});
  ASSERT_NE(rs.inverted, std::numeric_limits<index_t>::max());
  EXPECT_EQ(rb.inverted, rs.inverted);
}

// Prony terms with beta dt below and above 1e-3 (dt = 1 us), the two branches of the step factors.
const std::vector<PronyTerm> prony{{4000, 631}, {2500, 3000}, {1500, 0.3}};
// An arm that yields (its slider flows once its stress reaches 500 Pa, at a shear of about 1.4 %)
// beside one that relaxes.
const std::vector<PronyTerm> prony_yield{{4000, 631}, {20000, 0, 500}};
const ParamValues mooney{{"nu", 0.49},  {"C10", 6206}, {"C01", 1200},
                         {"C20", 3492}, {"C02", -800}, {"C11", 500}};
// A plastic_kinematic material that yields in part of the deformed block, with and without the
// Cowper-Symonds rate factor, and one that fails at an effective plastic strain of 0.12 (some
// elements in each pass).
const ParamValues plastic{{"E", 1e7},    {"nu", 0.3}, {"sigma_y", 4e5}, {"E_t", 1e6},
                          {"beta", 0.5}, {"C", 0},    {"P", 1}};
const ParamValues plastic_rate{{"E", 1e7},    {"nu", 0.3}, {"sigma_y", 4e5}, {"E_t", 1e6},
                               {"beta", 0.2}, {"C", 2e4},  {"P", 4}};
// The same rate factor in the viscoplastic form (VP = 1: the return's bisection in every lane).
const ParamValues plastic_viscoplastic{{"E", 1e7},    {"nu", 0.3}, {"sigma_y", 4e5}, {"E_t", 1e6},
                                       {"beta", 0.2}, {"C", 2e4},  {"P", 4},         {"VP", 1}};
const FailureCriterion plastic_failure{FailureCriterion::Kind::plastic_strain, 0.12};
const std::array<BatchCase, 11> laws{
    BatchCase{"elastic_tet4", "elastic", {{"E", 1e6}, {"nu", 0.3}}, Formulation::tet4},
    BatchCase{"elastic_anp", "elastic", {{"E", 1e6}, {"nu", 0.49}}, Formulation::tet4_anp},
    BatchCase{"mooney_rivlin_tet4", "mooney_rivlin", seed_liver_mooney_rivlin(), Formulation::tet4},
    BatchCase{"mooney_rivlin_anp", "mooney_rivlin", mooney, Formulation::tet4_anp},
    BatchCase{
        "elastic_prony_tet4", "elastic", {{"E", 1e6}, {"nu", 0.45}}, Formulation::tet4, prony},
    BatchCase{"mooney_rivlin_prony_anp", "mooney_rivlin", mooney, Formulation::tet4_anp, prony},
    BatchCase{"mooney_rivlin_yield_anp", "mooney_rivlin", mooney, Formulation::tet4_anp,
              prony_yield},
    BatchCase{"plastic_tet4", "plastic_kinematic", plastic, Formulation::tet4},
    BatchCase{"plastic_rate_anp", "plastic_kinematic", plastic_rate, Formulation::tet4_anp},
    BatchCase{"plastic_viscoplastic_tet4", "plastic_kinematic", plastic_viscoplastic,
              Formulation::tet4},
    BatchCase{"plastic_failure_tet4",
              "plastic_kinematic",
              plastic,
              Formulation::tet4,
              {},
              plastic_failure}};

std::vector<KernelCase> kernel_cases() {
  std::vector<KernelCase> cases;
  for (const BatchCase& law : laws)
    for (const ElementKernel k :
         {ElementKernel::batch_sse2, ElementKernel::batch_avx2, ElementKernel::batch_avx512})
      cases.push_back({law, k});
  return cases;
}

std::string kernel_case_name(const ::testing::TestParamInfo<KernelCase>& info) {
  const ElementKernel k = info.param.kernel;
  const char* isa = k == ElementKernel::batch_sse2   ? "sse2"
                    : k == ElementKernel::batch_avx2 ? "avx2"
                                                     : "avx512";
  return info.param.law.name + "_" + isa;
}

INSTANTIATE_TEST_SUITE_P(LawsAndInstructionSets, BatchKernelTest,
                         ::testing::ValuesIn(kernel_cases()), kernel_case_name);

// One element pass over a 30,000-tet Mooney-Rivlin ANP block with Prony terms (49 chunks) on one
// and on two threads, batch kernel: corner forces, node forces and stable step bit for bit.
TEST(BatchKernel, BitwiseEqualOnOneAndTwoThreads) {
  const Model m = distorted_model(laws[5], {25, 20, 10});
  ASSERT_GT(m.blocks[0].size(), 40 * 512);
  std::array<SolverState, 2> s{initial_state(m), initial_state(m)};
  std::array<ElementPassResult, 2> r;
  const int threads_before = omp_get_max_threads();
  for (int t = 0; t < 2; ++t) {
    omp_set_num_threads(t + 1);
    for (size_t n = 0; n < s[t].x.size(); ++n) { // a smooth compression with a shear
      const Vec3& X = m.x0[n];
      s[t].x[n] = X + Vec3(-0.08 * X.x() + 0.05 * X.z(), 0.03 * X.x(), -0.02 * X.z());
      s[t].v[n] = -0.5 * X;
    }
    r[t] = compute_internal_forces(m, s[t], {1e-6, 1.5, 0.06, true, ElementKernel::batch});
  }
  omp_set_num_threads(threads_before);
  EXPECT_EQ(std::memcmp(&r[0].min_dt, &r[1].min_dt, sizeof(real)), 0);
  ASSERT_EQ(s[0].f_int.size(), s[1].f_int.size());
  EXPECT_EQ(std::memcmp(s[0].corner_force.data(), s[1].corner_force.data(),
                        s[0].corner_force.size() * sizeof(Vec3)),
            0);
  EXPECT_EQ(std::memcmp(s[0].f_int.data(), s[1].f_int.data(), s[0].f_int.size() * sizeof(Vec3)), 0);
  real f_max = 0;
  for (const Vec3& f : s[0].f_int)
    f_max = std::max(f_max, f.norm());
  EXPECT_GT(f_max, 0); // the pass did something
}

} // namespace
} // namespace blunt
