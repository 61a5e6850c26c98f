// The run's own account of itself: seconds per phase of the time loop, and the energy-balance
// stop, which names the part whose energy ran away.
#include "model/solver/energy_balance.hpp"
#include "tests/support/model_cases.hpp"

#include <cmath>
#include <cstdlib>
#include <gtest/gtest.h>
#include <omp.h>

namespace blunt {
namespace {

using namespace blunt::testing;

// A rigid plate dropped onto a soft block on a fixed base: every phase has work to do.
Case drop_case() {
  Case c;
  c.run.end_time = 0.4e-3;
  c.materials.push_back(material("tissue", "mooney_rivlin", 1040, seed_liver_mooney_rivlin()));
  c.materials.push_back(material("steel", "rigid", 7800, {}));
  c.parts.push_back(block_part("block", "tissue", Vec3::Zero(), Vec3(0.04, 0.04, 0.02), {8, 8, 4},
                               Formulation::tet4_anp));
  c.parts.push_back(
      block_part("plate", "steel", Vec3(0.005, 0.005, 0.0202), Vec3(0.03, 0.03, 0.005), {3, 3, 1}));
  c.parts.back().rigid.velocity = Vec3(0, 0, -5);
  c.fixes.push_back(fix("base", box(Vec3(-1, -1, -1), Vec3(1, 1, 1e-9)), {true, true, true}));
  c.contacts.push_back(contact("plate", "block"));
  return c;
}

TEST(RunPhases, PhaseSecondsAreNonNegativeAndAddUpToNoMoreThanTheWallTime) {
  RecordingObserver rec;
  const RunStatistics st = run_model(*build_model(drop_case()), rec);
  ASSERT_TRUE(st.completed) << st.stop_reason;
  const PhaseSeconds& p = st.phases;
  for (const double t :
       {p.elements, p.contact_search, p.contact_forces, p.gather_update, p.outputs})
    EXPECT_GE(t, 0);
  // Each phase that ran took some time; the element pass is the largest share here.
  EXPECT_GT(p.elements, 0);
  EXPECT_GT(p.contact_forces, 0);
  EXPECT_GT(p.gather_update, 0);
  EXPECT_GT(p.outputs, 0);
  EXPECT_LE(p.total(), st.wall_seconds);
  EXPECT_EQ(st.output_seconds, p.outputs);
}

// A model at rest has energies of rounding size (1e-24 J on the paper torso before the blow):
// their ratio is not an energy error, and a run must not stop on it. A real gain is still one.
TEST(RunPhases, RoundingSizedEnergiesAreNoEnergyError) {
  EnergyReport initial, now;
  now.kinetic = 4e-24; // grew from nothing, as a model at rest does
  EXPECT_LT(std::abs(energy_error(now, initial)), 1e-9);
  now.kinetic = 1e-3; // a millijoule from nothing: all error
  EXPECT_NEAR(energy_error(now, initial), 1.0, 1e-12);
}

// threads = 0 without OMP_NUM_THREADS: one thread per 10,000 elements (this model has under 2,000),
// so a small model runs on one thread; a count the case gives is taken as it is. The caller's
// OpenMP setting is restored after the run.
TEST(RunPhases, ASmallModelRunsOnOneThreadUnlessTheCaseAsksForMore) {
  if (std::getenv("OMP_NUM_THREADS")) GTEST_SKIP() << "OMP_NUM_THREADS is set";
  const int before = omp_get_max_threads();
  RecordingObserver rec;
  Case c = drop_case();
  c.run.end_time = 2e-5;
  EXPECT_EQ(run_model(*build_model(c), rec).threads, 1);
  c.run.threads = 2;
  EXPECT_EQ(run_model(*build_model(c), rec).threads, 2);
  EXPECT_EQ(omp_get_max_threads(), before);
}

// Two separate blocks on a fixed base, one of 20 mm tets and one of 5 mm tets, swung sideways.
// With dt_safety = 1.1 the step exceeds the fine block's stability limit (and only its): the
// fine block's shortest modes grow, the energy balance breaks, and the stop names that block.
TEST(RunPhases, EnergyBalanceStopNamesThePartWhoseEnergyGrewMost) {
  Case c;
  c.run.end_time = 2e-3;
  c.run.dt_safety = 1.1;
  c.run.bulk_viscosity_linear = 0;
  c.run.bulk_viscosity_quadratic = 0;
  c.materials.push_back(material("gel", "elastic", 1000, {{"E", 1e9}, {"nu", 0.3}}));
  c.parts.push_back(block_part("coarse", "gel", Vec3::Zero(), Vec3(0.04, 0.04, 0.04), {2, 2, 2}));
  c.parts.push_back(block_part("fine", "gel", Vec3(0.05, 0, 0), Vec3(0.04, 0.04, 0.04), {8, 8, 8}));
  c.fixes.push_back(fix("base", box(Vec3(-1, -1, -1), Vec3(1, 1, 1e-9)), {true, true, true}));
  c.initial_velocities.push_back(velocity("swing", box(Vec3(-1, -1, 0.01), Vec3(1, 1, 1)),
                                          Vec3(0.1, 0, 0), {true, true, true}));
  RecordingObserver rec;
  const RunStatistics st = run_model(*build_model(c), rec);
  ASSERT_FALSE(st.completed);
  EXPECT_NE(st.stop_reason.find("energy balance error"), std::string::npos) << st.stop_reason;
  EXPECT_NE(st.stop_reason.find("part 'fine' gained the most energy"), std::string::npos)
      << st.stop_reason;
  EXPECT_NE(st.stop_reason.find("reduce dt_safety"), std::string::npos) << st.stop_reason;
}

} // namespace
} // namespace blunt
