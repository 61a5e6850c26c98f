// No-separation penalty pairs (separate = false, docs/contact.md): a rubber bar cut in two at
// x = 50 mm. Pulled along its axis, the cut is in tension: a plain penalty pair lets the free
// half fly off, a no-separation pair carries the pull to the clamp like the whole bar. Struck
// across its axis, the free half slides on the cut face without dragging the clamped half along.
#include "model/core/error.hpp"
#include "tests/support/model_cases.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

namespace blunt {
namespace {

using namespace blunt::testing;

// The left half clamped at x = 0; the right half (or the right half of the whole bar) moving
// at `v0`, but for its nodes on the cut unless `whole_right_part`. The cut pair is soft (nodal mass
// over dt^2), so its stiffness does not depend on the rubber's modulus.
Case bar(bool cut, bool separate, Vec3 v0, bool whole_right_part = false) {
  Case c;
  c.run.end_time = 4e-3; // the stretch wave reaches the clamp at 1.4 ms
  c.run.history_interval = 2e-5;
  c.run.bulk_viscosity_linear = 0;
  c.run.bulk_viscosity_quadratic = 0;
  c.materials.push_back(material("rubber", "elastic", 1000, {{"E", 1e6}, {"nu", 0.3}}));
  if (cut) {
    c.parts.push_back(
        block_part("left", "rubber", Vec3::Zero(), Vec3(0.05, 0.01, 0.01), {4, 2, 2}));
    c.parts.push_back(
        block_part("right", "rubber", Vec3(0.05, 0, 0), Vec3(0.05, 0.01, 0.01), {4, 2, 2}));
    ContactCase k = contact("right", "left");
    k.name = "cut";
    k.soft = true;
    k.separate = separate;
    c.contacts.push_back(k);
  } else {
    c.parts.push_back(block_part("left", "rubber", Vec3::Zero(), Vec3(0.1, 0.01, 0.01), {8, 2, 2}));
  }
  c.fixes.push_back(fix("clamp", box(Vec3(-1, -1, -1), Vec3(1e-9, 1, 1)), {true, true, true}));
  // From the second layer of nodes on (a node selection box takes the nodes on its faces too,
  // and the left half's end must start at rest), or every node of the right part.
  c.initial_velocities.push_back(velocity(
      "strike", whole_right_part ? part_nodes("right") : box(Vec3(0.051, -1, -1), Vec3(1, 1, 1)),
      v0, {true, true, true}));
  c.histories = {node_history("tip", Vec3(0.1, 0.01, 0.01)),
                 node_history("near_cut", Vec3(0.0375, 0.01, 0.01)),
                 target_history(HistoryCase::Kind::boundary, "clamp")};
  return c;
}

RecordingObserver run(const Case& c) {
  RunStatistics stats;
  RecordingObserver rec = run_to_end(c, &stats);
  for (const ContactPairSummary& p : stats.contacts)
    EXPECT_EQ(p.released_nodes, 0) << p.name;
  return rec;
}

TEST(NoSeparation, CutBarInTensionPullsTheClampLikeTheWholeBar) {
  const Vec3 pull(1, 0, 0);
  const RecordingObserver whole = run(bar(false, true, pull));
  const RecordingObserver held = run(bar(true, false, pull));
  const RecordingObserver parted = run(bar(true, true, pull));
  // Held: the clamp force of the whole bar within 10 %, its largest stretch within 15 % (the
  // cut's spring, nodal mass over dt^2, adds compliance); the cut carries the incident wave,
  // about half the force the clamp takes when it reflects there.
  EXPECT_NEAR(max_abs(held.series("clamp.fx")) / max_abs(whole.series("clamp.fx")), 1, 0.1);
  EXPECT_NEAR(max_abs(held.series("tip.ux")) / max_abs(whole.series("tip.ux")), 1, 0.15);
  EXPECT_GT(max_abs(held.series("cut.fx")), 0.4 * max_abs(whole.series("clamp.fx")));
  // Parted: no force across the cut, none at the clamp, and the right half flies on.
  EXPECT_EQ(max_abs(parted.series("cut.fx")), 0);
  EXPECT_LT(max_abs(parted.series("clamp.fx")), 1e-6 * max_abs(whole.series("clamp.fx")));
  EXPECT_GT(parted.series("tip.ux").back(), 0.7 * 1.0 * 4e-3);
  EXPECT_LT(max_abs(held.series("energy_error")), 0.01);
}

TEST(NoSeparation, CutBarStruckAcrossSlidesWithoutDraggingTheClampedHalf) {
  const Vec3 across(0, 1, 0);
  const RecordingObserver whole = run(bar(false, true, across));
  const RecordingObserver held = run(bar(true, false, across, true));
  // The whole bar bends: its part near the cut is dragged across. The cut one's right half
  // slides off on the cut face as a rigid body (4 mm of its 10 mm): nothing pulls the clamped half.
  const real dragged = max_abs(whole.series("near_cut.uy"));
  EXPECT_LT(max_abs(held.series("near_cut.uy")), 1e-3 * dragged);
  EXPECT_LT(max_abs(held.series("clamp.fy")), 1e-3 * max_abs(whole.series("clamp.fy")));
  EXPECT_NEAR(held.series("tip.uy").back(), 1.0 * 4e-3, 1e-3 * 4e-3);
  EXPECT_LT(max_abs(held.series("energy_error")), 0.01);
}

TEST(NoSeparation, IsRefusedOnAKinematicPair) {
  Case c = bar(true, false, Vec3(1, 0, 0));
  c.materials.push_back(material("steel", "rigid", 7800, {}));
  c.parts[1].material = "steel";
  c.contacts[0].method = ContactCase::Method::kinematic;
  try {
    build_model(c);
    FAIL() << "separate = false on a kinematic pair was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("separate"), std::string::npos) << e.what();
    EXPECT_NE(e.where().key.find("separate"), std::string::npos) << e.where().key;
  }
}

} // namespace
} // namespace blunt
