// Results are bitwise identical for 1 and 2 OpenMP threads: forces are gathered per node from
// per-corner slots in a fixed order, and every sum runs in a fixed order.
#include "model/core/parallel.hpp"
#include "tests/support/model_cases.hpp"

#include <cstring>
#include <gtest/gtest.h>

namespace blunt {
namespace {

using namespace blunt::testing;

Case impact_case(int threads) {
  Case c;
  c.run.end_time = 0.5e-3;
  c.run.threads = threads;
  c.materials.push_back(material("liver", "mooney_rivlin", 1040, seed_liver_mooney_rivlin()));
  c.materials.back().prony = {{631, 0.28e-3}, {711, 3e-3}};
  c.materials.push_back(material("bone", "plastic_kinematic", 2000, seed_cortical_bone()));
  c.parts.push_back(block_part("organ", "liver", Vec3::Zero(), Vec3(0.06, 0.04, 0.03), {16, 10, 6},
                               Formulation::tet4_anp));
  c.parts.push_back(
      block_part("plate", "bone", Vec3(0.1, 0, 0), Vec3(0.05, 0.01, 0.005), {5, 1, 1}));
  c.fixes.push_back(fix("base", box(Vec3(-1, -1, -1), Vec3(1, 1, 1e-9)), {true, true, true}));
  c.prescribed_velocities.push_back(velocity("press",
                                             box(Vec3(-1, -1, 0.03 - 1e-9), Vec3(0.02, 1, 1)),
                                             Vec3(0, 0, -3), {false, false, true}));
  c.fixes.push_back(
      fix("clamp", box(Vec3(0.1 - 1e-9, -1, -1), Vec3(0.1 + 1e-9, 1, 1)), {true, true, true}));
  c.initial_velocities.push_back(velocity("swing", box(Vec3(0.12, -1, -1), Vec3(1, 1, 1)),
                                          Vec3(0, 0, 20), {true, true, true}));
  c.gravity = Vec3(0, 0, -9.81);
  c.histories.push_back(node_history("probe", Vec3(0.01, 0.02, 0.03)));
  // A rigid plate strikes the organ's far end, with friction: contact runs threaded too.
  c.materials.push_back(material("steel", "rigid", 7800, {}));
  c.parts.push_back(block_part("impactor", "steel", Vec3(0.03, -0.005, 0.0302),
                               Vec3(0.04, 0.05, 0.01), {4, 5, 1}));
  c.parts.back().rigid.velocity = Vec3(0.5, 0, -6);
  c.parts.back().rigid.angular_velocity = Vec3(5, 3, 0);
  c.contacts.push_back(contact("impactor", "organ"));
  c.contacts.back().name = "hit";
  c.contacts.back().friction = {0.5, 0.4, 0};
  return c;
}

TEST(Determinism, HistoriesBitwiseEqualForOneAndTwoThreads) {
  RecordingObserver one, two;
  const RunStatistics s1 = run_model(*build_model(impact_case(1)), one);
  const auto model = build_model(impact_case(2));
  // Both loops must really run threaded for the comparison to mean something.
  ASSERT_GE(model->blocks[0].size(), 2 * parallel_threshold);
  ASSERT_GE(static_cast<index_t>(model->x0.size()), parallel_threshold);
  ASSERT_GE(static_cast<index_t>(model->contact_surfaces[1].nodes.size()), parallel_threshold / 2);
  const RunStatistics s2 = run_model(*model, two);
  ASSERT_TRUE(s1.completed) << s1.stop_reason;
  ASSERT_TRUE(s2.completed) << s2.stop_reason;
  EXPECT_EQ(s2.threads, 2);
  ASSERT_EQ(one.rows.size(), two.rows.size());
  ASSERT_GT(one.rows.size(), 100u);
  for (size_t i = 0; i < one.rows.size(); ++i)
    ASSERT_EQ(
        0, std::memcmp(one.rows[i].data(), two.rows[i].data(), one.rows[i].size() * sizeof(real)))
        << "row " << i;
  // The run did something: the probe moved and energy went into the organ.
  const int uz = one.column("probe.uz");
  EXPECT_LT(one.rows.back()[uz], -1e-3);
  EXPECT_GT(one.rows.back()[one.column("hit.nodes")], 10); // the impactor is in contact
  ASSERT_EQ(one.frames.size(), two.frames.size());
  for (size_t f = 0; f < one.frames.size(); ++f)
    for (size_t n = 0; n < one.frames[f].positions.size(); ++n)
      ASSERT_EQ(one.frames[f].positions[n], two.frames[f].positions[n]);
}

} // namespace
} // namespace blunt
