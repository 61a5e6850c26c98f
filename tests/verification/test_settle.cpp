// The settling stage: a soft block dropped on a frictionless rigid base comes to rest carrying
// its weight, sagged by the closed-form rho g H^2 / (2 E) of a free column under its own weight;
// that shape becomes the stress-free reference of the run, and a part placed above it starts
// exactly its gap higher. An impactor run with end_on_rebound ends once the plate moves back.
#include "tests/support/model_cases.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

namespace blunt {
namespace {

using namespace blunt::testing;

constexpr real H = 0.04, E = 2e4, rho = 1000, g = 9.81;

Case settle_case() {
  Case c;
  c.run.end_time = 2e-3;
  c.materials.push_back(material("gel", "elastic", rho, {{"E", E}, {"nu", 0.3}}));
  c.materials.push_back(material("steel", "rigid", 7800, {}));
  c.parts.push_back(
      block_part("block", "gel", Vec3(-H / 2, -H / 2, 5e-4), Vec3(H, H, H), {8, 8, 8}));
  c.parts.push_back(held(
      block_part("base", "steel", Vec3(-0.05, -0.05, -0.01), Vec3(0.1, 0.1, 0.01), {2, 2, 1})));
  PartCase plate =
      block_part("plate", "steel", Vec3(-0.05, -0.05, 0), Vec3(0.1, 0.1, 0.01), {2, 2, 1});
  plate.place = PlacementCase{"block", 1e-3, {}};
  c.parts.push_back(plate);
  ContactCase k = contact("base", "block");
  // A soft part resting on a penalty sinks in by its weight over the contact stiffness; at the
  // default 0.1 that is more than this block's sag, so the test takes the element's stiffness.
  k.penalty_scale = 1;
  c.contacts.push_back(k);
  SettleCase s;
  s.parts = {"block"};
  s.supports = {"base"};
  s.time = 0.3;
  s.damping = 100;
  c.settle = s;
  return c;
}

TEST(Settle, BlockComesToRestCarryingItsWeightAndSagsAsAColumn) {
  const Case c = settle_case();
  RecordingObserver rec;
  const SettledGeometry settled = settle_parts(c, rec);
  const real weight = rho * H * H * H * g;
  EXPECT_NEAR(-rec.series("base_block.fz").back() / weight, 1.0, 0.02);
  EXPECT_LT(settled.final_kinetic_energy, 1e-3 * settled.peak_kinetic_energy);

  // The sag: mean height of the top layer over that of the bottom layer. (Means, because the
  // penalty lets a soft block sink into the base by a fraction of a millimetre, a little more at
  // nodes of smaller lumped mass, which tilts it slightly.)
  const auto model = build_model(c, &settled);
  real top = 0, bottom = 0;
  int n_top = 0, n_bottom = 0;
  const Model& unsettled = *build_model(c, nullptr);
  for (const index_t n : model->part_nodes[0]) {
    const real z_before = unsettled.x0[n].z() - 5e-4; // the block started 0.5 mm up
    if (z_before > H - 1e-9) top += model->x0[n].z(), ++n_top;
    if (z_before < 1e-9) bottom += model->x0[n].z(), ++n_bottom;
  }
  top /= n_top;
  bottom /= n_bottom;
  const real sag = rho * g * H * H / (2 * E);
  EXPECT_NEAR(bottom, 0, sag); // on the base, within the penalty's compression
  EXPECT_NEAR((H - (top - bottom)) / sag, 1.0, 0.1) << "sag " << H - (top - bottom);
  real highest = -1, plate_bottom = 1;
  for (const index_t n : model->part_nodes[0])
    highest = std::max(highest, model->x0[n].z());
  for (const index_t n : model->part_nodes[2])
    plate_bottom = std::min(plate_bottom, model->x0[n].z());
  EXPECT_NEAR(plate_bottom, highest + 1e-3, 1e-12);

  // The settled shape is the stress-free reference of the run: no strain energy at the start.
  RecordingObserver run;
  ASSERT_TRUE(run_model(*model, run).completed);
  EXPECT_EQ(run.series("internal_energy").front(), 0);
  for (const index_t n : model->part_nodes[0])
    ASSERT_EQ(run.frames.front().positions[n], model->x0[n]);
}

TEST(EndOnRebound, ImpactorRunEndsOnceThePlateMovesBack) {
  Case c = settle_case();
  c.settle.reset();
  c.run.end_time = 0.5;
  c.run.end_on_rebound = "plate";
  c.parts[2].rigid.mass = 0.05;
  c.parts[2].rigid.velocity = Vec3(0, 0, -0.5);
  c.parts[2].rigid.free_translation = {false, false, true};
  c.parts[2].rigid.free_rotation = {false, false, false};
  c.contacts.push_back(contact("plate", "block"));
  c.histories.push_back(target_history(HistoryCase::Kind::part, "plate"));
  RecordingObserver rec;
  const RunStatistics stats = run_model(*build_model(c), rec);
  ASSERT_TRUE(stats.completed);
  EXPECT_LT(stats.end_time, 0.25); // a bounce of a few tens of ms, far before the end time
  EXPECT_GE(rec.series("plate.vz").back(), 0);
  const auto vz = rec.series("plate.vz");
  EXPECT_LT(vz[vz.size() - 2], 1e-3); // the row before was still moving down (or just turning)
}

} // namespace
} // namespace blunt
