// Tied contact: a rubber bar cut in two and tied at the cut rings and moves like the whole bar
// (to round-off where the meshes match; its largest stretch and clamp force within 5 % where the
// second half is finer), and a tie to a rigid part is refused.
#include "model/core/error.hpp"
#include "tests/support/model_cases.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

namespace blunt {
namespace {

using namespace blunt::testing;

// A 100 x 10 x 10 mm rubber bar clamped at x = 0 whose free half is set moving along x: the
// stretch wave runs to the clamp and back. Either one block of 8 x 2 x 2 cells, or two
// 50 mm blocks (the second with `second_divisions` along y and z) and a tie at x = 50 mm.
Case bar(bool cut, int second_divisions = 2) {
  Case c;
  c.run.end_time = 2e-3;
  c.run.history_interval = 2e-5;
  c.materials.push_back(material("rubber", "elastic", 1000, {{"E", 1e6}, {"nu", 0.3}}));
  if (cut) {
    c.parts.push_back(
        block_part("left", "rubber", Vec3::Zero(), Vec3(0.05, 0.01, 0.01), {4, 2, 2}));
    c.parts.push_back(block_part("right", "rubber", Vec3(0.05, 0, 0), Vec3(0.05, 0.01, 0.01),
                                 {4, second_divisions, second_divisions}));
    ContactCase tie = contact("right", "left");
    tie.name = "cut";
    tie.method = ContactCase::Method::tied;
    c.contacts.push_back(tie);
  } else {
    c.parts.push_back(block_part("left", "rubber", Vec3::Zero(), Vec3(0.1, 0.01, 0.01), {8, 2, 2}));
  }
  c.fixes.push_back(fix("clamp", box(Vec3(-1, -1, -1), Vec3(1e-9, 1, 1)), {true, true, true}));
  c.initial_velocities.push_back(velocity("pull", box(Vec3(0.05 + 1e-9, -1, -1), Vec3(1, 1, 1)),
                                          Vec3(1, 0, 0), {true, false, false}));
  c.histories = {node_history("tip", Vec3(0.1, 0.01, 0.01)),
                 node_history("quarter", Vec3(0.025, 0.01, 0.01)),
                 target_history(HistoryCase::Kind::boundary, "clamp")};
  return c;
}

RecordingObserver run(const Case& c) {
  return run_to_end(c);
}

TEST(TiedContact, BarOfTwoTiedBlocksMovesLikeOneBlock) {
  const RecordingObserver whole = run(bar(false)), cut = run(bar(true));
  ASSERT_EQ(whole.rows.size(), cut.rows.size());
  for (const char* column : {"tip.ux", "quarter.ux", "clamp.fx"}) {
    const auto a = whole.series(column), b = cut.series(column);
    const real scale = max_abs(a);
    ASSERT_GT(scale, 0) << column;
    for (size_t i = 0; i < a.size(); ++i)
      EXPECT_NEAR(b[i], a[i], 1e-9 * scale) << column << " row " << i;
  }
  // The clamp did feel the wave through the tie: the pull came back as a reaction.
  EXPECT_GT(max_abs(cut.series("clamp.fx")), 1);
  EXPECT_GT(max_abs(cut.series("cut.fx")), 0);
  EXPECT_LT(max_abs(cut.series("energy_error")), 0.01);
}

TEST(TiedContact, FinerSecondHalfTiedOntoTheFacesOfTheFirstFollowsTheWholeBar) {
  const RecordingObserver whole = run(bar(false)), cut = run(bar(true, 3));
  // The second half's nodes at y, z = 10/3 mm sit inside the first half's faces. The finer half
  // is a different discretization (its waves run at a slightly different speed, so the
  // histories drift apart in phase); the largest stretch and clamp force are what must agree.
  for (const char* column : {"tip.ux", "clamp.fx"}) {
    const auto a = whole.series(column), b = cut.series(column);
    EXPECT_NEAR(max_abs(b) / max_abs(a), 1, 0.05) << column;
  }
  EXPECT_LT(max_abs(cut.series("energy_error")), 0.01);
}

TEST(TiedContact, ToARigidPartIsRefused) {
  Case c = bar(true);
  c.materials.push_back(material("steel", "rigid", 7800, {}));
  c.parts[1].material = "steel";
  try {
    build_model(c);
    FAIL() << "a tie to a rigid part was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rigid"), std::string::npos) << e.what();
  }
}

// A tie whose master part erodes: the master's surface is extracted again, and the ties are made
// again from it (before, they kept face ids of the old surface, which could point past the new
// face list). A bone bar, stretched until its elements fail, carries a tied soft bar; the run goes
// on balanced after the bone has gone.
TEST(TiedContact, TiesAreMadeAgainWhenTheMasterPartErodes) {
  Case c;
  MaterialCase bone = material("bone", "plastic_kinematic", 2000, seed_cortical_bone());
  bone.params["C"] = 0;
  bone.failure = FailureCriterion{FailureCriterion::Kind::plastic_strain, 0.002};
  c.materials.push_back(bone);
  c.materials.push_back(material("soft", "elastic", 1000, {{"E", 1e6}, {"nu", 0.3}}));
  c.parts.push_back(
      block_part("stiff_bar", "bone", Vec3::Zero(), Vec3(0.01, 0.002, 0.002), {5, 1, 1}));
  c.parts.push_back(
      block_part("soft_bar", "soft", Vec3(0.01, 0, 0), Vec3(0.05, 0.002, 0.002), {25, 1, 1}));
  ContactCase tie = contact("soft_bar", "stiff_bar"); // the eroding bone is the master
  tie.name = "interface";
  tie.method = ContactCase::Method::tied;
  c.contacts.push_back(tie);
  c.fixes.push_back(
      fix("lateral", box(Vec3(-1, -1, -1), Vec3(0.01 - 1e-9, 1, 1)), {false, true, true}));
  for (int i = 0; i < 5; ++i) {
    const real X = 0.01 * i / 5;
    c.prescribed_velocities.push_back(velocity("slice" + std::to_string(i),
                                               box(Vec3(X - 1e-9, -1, -1), Vec3(X + 1e-9, 1, 1)),
                                               Vec3(50 * (X - 0.01), 0, 0), {true, false, false}));
  }
  c.run.end_time = 0.4e-3;
  RecordingObserver rec;
  const RunStatistics st = run_model(*build_model(c), rec);
  ASSERT_TRUE(st.completed) << st.stop_reason;
  const real bone_mass = 2000 * 0.01 * 0.002 * 0.002;
  // The four driven slices' elements fail (the last one, at the free cut, is not stretched
  // homogeneously): the master's surface has been extracted again with the ties on it.
  EXPECT_GE(rec.series("eroded_mass").back(), 0.8 * bone_mass * (1 - 1e-9));
  for (const real e : rec.series("energy_error"))
    EXPECT_LT(std::abs(e), 0.01);
}

} // namespace
} // namespace blunt
