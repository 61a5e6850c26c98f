// Multi-rate stepping ([run] subcycling, model/solver/rate_bins.hpp) against closed forms and
// against the single-rate run: a wave through a stiff-soft bar (impedance ratio 10, wave-speed
// ratio 10, so the soft half steps 8 times the stiff one), a free vibration across the bin
// boundary, a rigid impactor on a two-bin block, determinism over threads, and bins that change
// when the stiff part erodes.
#include "model/build/rate_order.hpp"
#include "tests/support/model_cases.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <gtest/gtest.h>
#include <iostream>

namespace blunt {
namespace {

using namespace blunt::testing;

constexpr real kRho = 1000, kNu = 0.3;
constexpr real kStiffE = 100e6, kSoftE = 1e6; // Pa: wave speeds 367 and 36.7 m/s

real dilatational_speed(real E) {
  return std::sqrt(E * (1 - kNu) / ((1 + kNu) * (1 - 2 * kNu)) / kRho);
}

ContactCase tie(const std::string& slave, const std::string& master) {
  ContactCase t = contact(slave, master);
  t.name = "interface";
  t.method = ContactCase::Method::tied;
  return t;
}

// A laterally confined bar along x: stiff over 0..0.1 m, soft over 0.1..0.2 m, tied at the cut.
Case stiff_soft_bar(bool subcycling) {
  Case c;
  c.run.subcycling = subcycling;
  c.materials.push_back(material("stiff", "elastic", kRho, {{"E", kStiffE}, {"nu", kNu}}));
  c.materials.push_back(material("soft", "elastic", kRho, {{"E", kSoftE}, {"nu", kNu}}));
  const Vec3 section(0.1, 0.002, 0.002);
  c.parts.push_back(block_part("stiff_bar", "stiff", Vec3::Zero(), section, {50, 1, 1}));
  c.parts.push_back(block_part("soft_bar", "soft", Vec3(0.1, 0, 0), section, {50, 1, 1}));
  c.contacts.push_back(tie("soft_bar", "stiff_bar"));
  c.fixes.push_back(fix("lateral", box(Vec3(-1, -1, -1), Vec3(1, 1, 1)), {false, true, true}));
  return c;
}

real mean_over(const std::vector<real>& t, const std::vector<real>& y, real from, real to) {
  real sum = 0;
  int count = 0;
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i] >= from && t[i] <= to) sum += y[i], ++count;
  return count > 0 ? sum / count : std::nan("");
}

struct BarWaves {
  real reflected = 0, transmitted = 0; // particle velocities, m/s
  RunStatistics stats;
};

// The end x = 0 driven at V0 from t = 0: a step wave of particle velocity V0 meets the cut.
BarWaves struck_bar(bool subcycling, real V0) {
  Case c = stiff_soft_bar(subcycling);
  c.prescribed_velocities.push_back(velocity("striker", box(Vec3(-1, -1, -1), Vec3(1e-9, 1, 1)),
                                             Vec3(V0, 0, 0), {true, false, false}));
  c.histories = {node_history("stiff", Vec3(0.05, 0, 0)), node_history("soft", Vec3(0.13, 0, 0))};
  c.run.end_time = 1.65e-3;
  c.run.history_interval = 2e-6;
  RecordingObserver rec;
  BarWaves w;
  w.stats = run_model(*build_model(c), rec);
  EXPECT_TRUE(w.stats.completed) << w.stats.stop_reason;
  const real c1 = dilatational_speed(kStiffE), c2 = dilatational_speed(kSoftE);
  const real at_cut = 0.1 / c1;
  const auto t = rec.series("time");
  // At x = 0.05 the reflection has passed from at_cut + 0.05 / c1 until it comes back from the
  // driven end at at_cut + 0.15 / c1; at x = 0.13 the transmitted front has passed from
  // at_cut + 0.03 / c2 until the second transmission, 2 * 0.1 / c1 later.
  w.reflected = mean_over(t, rec.series("stiff.vx"), at_cut + 0.07 / c1, at_cut + 0.14 / c1);
  w.transmitted = mean_over(t, rec.series("soft.vx"), at_cut + 0.03 / c2 + 150e-6,
                            at_cut + 0.03 / c2 + 0.2 / c1 - 20e-6);
  return w;
}

// Particle velocity behind the transmitted front, and in the stiff part once the reflection has
// passed: 2 Z1 / (Z1 + Z2) V0 for both (Z = rho c), the incident V0 plus the reflected
// (Z1 - Z2) / (Z1 + Z2) V0.
TEST(Subcycling, AWaveThroughAStiffSoftBarIsTransmittedAndReflectedAsTheClosedFormSays) {
  const real V0 = 0.5;
  const real Z1 = kRho * dilatational_speed(kStiffE), Z2 = kRho * dilatational_speed(kSoftE);
  const real expected = 2 * Z1 / (Z1 + Z2) * V0;
  const BarWaves one = struck_bar(false, V0), multi = struck_bar(true, V0);
  for (const BarWaves* w : {&one, &multi}) {
    EXPECT_NEAR(w->transmitted / expected, 1, 0.03) << "transmitted " << w->transmitted;
    EXPECT_NEAR(w->reflected / expected, 1, 0.03) << "after the reflection " << w->reflected;
  }
  EXPECT_NEAR(multi.transmitted / one.transmitted, 1, 0.01);
  EXPECT_NEAR(multi.reflected / one.reflected, 1, 0.01);
  // The soft half ran in the slow bins: the run took far fewer element updates than one rate.
  const SubcyclingSummary& sc = multi.stats.subcycling;
  ASSERT_TRUE(sc.on);
  ASSERT_GE(sc.elements.size(), 4u) << "the soft half should step 8 times the stiff one";
  EXPECT_GT(sc.elements[3], 0);
  long long updates = 0;
  for (const long long u : sc.element_updates)
    updates += u;
  EXPECT_GT(double(sc.single_rate_updates) / double(updates), 1.6);
  EXPECT_EQ(sc.late_elements, 0);
  std::cout << "stiff-soft bar: transmitted " << multi.transmitted << " (single rate "
            << one.transmitted << ", closed form " << expected << ") m/s; element updates "
            << double(sc.single_rate_updates) / double(updates) << " times fewer\n";
}

} // namespace
} // namespace blunt

namespace blunt {
namespace {

using namespace blunt::testing;

// The stiff-soft bar clamped at x = 0 and set moving as a whole, without bulk viscosity: the
// energy of the free vibration stays where it started over many periods of the stiff half and
// some of the soft half, with the energy swapping across the bin boundary.
TEST(Subcycling, AFreeVibrationAcrossTheBinBoundaryKeepsItsEnergy) {
  Case c = stiff_soft_bar(true);
  c.fixes.push_back(fix("clamp", box(Vec3(-1, -1, -1), Vec3(1e-9, 1, 1)), {true, true, true}));
  c.initial_velocities.push_back(velocity("swing", box(Vec3(1e-9, -1, -1), Vec3(1, 1, 1)),
                                          Vec3(0.2, 0, 0), {true, false, false}));
  c.run.bulk_viscosity_linear = 0;
  c.run.bulk_viscosity_quadratic = 0;
  c.run.end_time = 15e-3; // the soft half's quarter-wave period is 11 ms
  c.run.history_interval = 20e-6;
  RecordingObserver rec;
  const RunStatistics st = run_model(*build_model(c), rec);
  ASSERT_TRUE(st.completed) << st.stop_reason;
  const auto ke = rec.series("kinetic_energy"), err = rec.series("energy_error");
  real worst = 0, ke_min = ke.front();
  for (size_t i = 0; i < err.size(); ++i) {
    worst = std::max(worst, std::abs(err[i]));
    ke_min = std::min(ke_min, ke[i]);
  }
  // Taken at the cycles' starts, when every node is in step. The partition is stable but does not
  // conserve energy exactly (an interface element's work on its slow nodes is sampled at their
  // updates): 0.6 % here, bounded, against 0.06 % for the single-rate run of the same bar.
  EXPECT_LT(worst, 1e-2);
  EXPECT_LT(std::abs(err.back()), 1e-2);
  EXPECT_LT(ke_min, 0.5 * ke.front()) << "the bar should have swapped kinetic for strain energy";
  ASSERT_TRUE(st.subcycling.on);
  EXPECT_GT(st.subcycling.elements.size(), 3u);
  std::cout << "free vibration, " << st.steps << " fine steps: worst energy error " << worst
            << ", lowest KE / KE0 " << ke_min / ke.front() << "\n";
}

// A rigid plate (2 kg, 3 m/s) strikes a soft layer tied on a stiff base, held at its bottom.
Case struck_block(bool subcycling, int threads) {
  Case c;
  c.run.subcycling = subcycling;
  c.run.threads = threads;
  c.run.end_time = 4e-3;
  c.run.history_interval = 10e-6;
  c.materials.push_back(material("stiff", "elastic", kRho, {{"E", kStiffE}, {"nu", kNu}}));
  c.materials.push_back(material("soft", "elastic", kRho, {{"E", kSoftE}, {"nu", 0.45}}));
  c.materials.push_back(material("steel", "rigid", 7800, {}));
  c.parts.push_back(block_part("base", "stiff", Vec3::Zero(), Vec3(0.04, 0.04, 0.01), {8, 8, 2}));
  c.parts.push_back(
      block_part("layer", "soft", Vec3(0, 0, 0.01), Vec3(0.04, 0.04, 0.02), {8, 8, 4}));
  c.contacts.push_back(tie("layer", "base"));
  c.parts.push_back(
      block_part("plate", "steel", Vec3(0.01, 0.01, 0.0305), Vec3(0.02, 0.02, 0.005), {2, 2, 1}));
  c.parts.back().rigid.mass = 2;
  c.parts.back().rigid.velocity = Vec3(0, 0, -3);
  c.parts.back().rigid.free_rotation = {false, false, false};
  c.contacts.push_back(contact("plate", "layer"));
  c.contacts.back().name = "hit";
  c.contacts.back().method = ContactCase::Method::kinematic;
  c.fixes.push_back(fix("bottom", box(Vec3(-1, -1, -1), Vec3(1, 1, 1e-9)), {true, true, true}));
  c.histories = {target_history(HistoryCase::Kind::part, "plate")};
  return c;
}

TEST(Subcycling, ARigidImpactorOnATwoBinBlockMovesAsInTheSingleRateRun) {
  RecordingObserver one, multi;
  const RunStatistics s1 = run_model(*build_model(struck_block(false, 1)), one);
  const RunStatistics sm = run_model(*build_model(struck_block(true, 1)), multi);
  ASSERT_TRUE(s1.completed && sm.completed) << s1.stop_reason << sm.stop_reason;
  const real peak_one = max_abs(one.series("hit.fz")), peak_multi = max_abs(multi.series("hit.fz"));
  EXPECT_NEAR(peak_multi / peak_one, 1, 0.01) << peak_multi << " against " << peak_one << " N";
  const real v_one = one.series("plate.vz").back(), v_multi = multi.series("plate.vz").back();
  EXPECT_NEAR(v_multi, v_one, 0.01 * 3) << "impactor velocity at the end";
  EXPECT_LT(std::abs(multi.series("energy_error").back()), 1e-3);
  ASSERT_TRUE(sm.subcycling.on);
  EXPECT_GE(sm.subcycling.elements.size(), 3u);
  std::cout << "struck block: peak force " << peak_multi << " N (single rate " << peak_one
            << "), end velocity " << v_multi << " (" << v_one << ") m/s\n";
}

TEST(Subcycling, OneAndTwoThreadsGiveTheSameBits) {
  RecordingObserver one, two;
  run_model(*build_model(struck_block(true, 1)), one);
  run_model(*build_model(struck_block(true, 2)), two);
  ASSERT_EQ(one.rows.size(), two.rows.size());
  for (size_t i = 0; i < one.rows.size(); ++i)
    ASSERT_EQ(
        0, std::memcmp(one.rows[i].data(), two.rows[i].data(), one.rows[i].size() * sizeof(real)))
        << "row " << i;
}

// The stiff bar of a stiff-soft pair is stretched homogeneously until every element reaches its
// failure strain and erodes: its nodes leave bin 0 at the next binning, and the balance closes.
TEST(Subcycling, BinsChangeWhenTheStiffPartErodes) {
  Case c;
  c.run.subcycling = true;
  MaterialCase bone = material("bone", "plastic_kinematic", 2000, seed_cortical_bone());
  bone.params["C"] = 0;
  bone.failure = FailureCriterion{FailureCriterion::Kind::plastic_strain, 0.002};
  c.materials.push_back(bone);
  c.materials.push_back(material("soft", "elastic", kRho, {{"E", kSoftE}, {"nu", kNu}}));
  const Vec3 section(0.01, 0.002, 0.002);
  c.parts.push_back(block_part("stiff_bar", "bone", Vec3::Zero(), section, {5, 1, 1}));
  c.parts.push_back(
      block_part("soft_bar", "soft", Vec3(0.01, 0, 0), Vec3(0.05, 0.002, 0.002), {25, 1, 1}));
  c.contacts.push_back(tie("stiff_bar", "soft_bar"));
  c.fixes.push_back(
      fix("lateral", box(Vec3(-1, -1, -1), Vec3(0.01 - 1e-9, 1, 1)), {false, true, true}));
  const real rate = 50;         // 1/s
  for (int i = 0; i < 5; ++i) { // the stiff bar's slices, x < 0.01 (the cut itself is free)
    const real X = 0.01 * i / 5;
    c.prescribed_velocities.push_back(
        velocity("slice" + std::to_string(i), box(Vec3(X - 1e-9, -1, -1), Vec3(X + 1e-9, 1, 1)),
                 Vec3(rate * (X - 0.01), 0, 0), {true, false, false}));
  }
  c.run.end_time = 0.4e-3;
  RecordingObserver rec;
  const RunStatistics st = run_model(*build_model(c), rec);
  ASSERT_TRUE(st.completed) << st.stop_reason;
  const auto eroded = rec.series("eroded_mass");
  ASSERT_GT(eroded.back(), 0) << "the stiff bar should have eroded";
  const SubcyclingSummary& sc = st.subcycling;
  ASSERT_TRUE(sc.on);
  ASSERT_FALSE(sc.elements_at_start.empty());
  // Every stiff element was in bin 0; the eroded ones are no longer counted.
  EXPECT_LT(sc.elements[0], sc.elements_at_start[0]);
  EXPECT_GT(sc.rebins, 1);
  for (const real e : rec.series("energy_error"))
    EXPECT_LT(std::abs(e), 0.01);
}

} // namespace
} // namespace blunt

namespace blunt {
namespace {

using namespace blunt::testing;

// With subcycling the builder groups each part's tetrahedra by their predicted bin
// (model/build/rate_order.hpp): a soft tetrahedron that shares a node with a stiff one steps at
// the stiff one's rate, so it moves ahead of the soft ones that share none; the order is
// otherwise kept, and so is every tetrahedron.
TEST(Subcycling, TheBuilderGroupsEachPartsTetrahedraByTheirPredictedBin) {
  Case c = struck_block(true, 1);
  const auto model = build_model(c); // its materials and parts: base (stiff), layer (soft)
  Assembly a;
  const auto corner_tet = [&](Vec3 p) { // a right-corner tetrahedron of 10 mm, positive volume
    const auto first = static_cast<index_t>(a.nodes.size());
    for (const Vec3& d : {Vec3(0, 0, 0), Vec3(0.01, 0, 0), Vec3(0, 0.01, 0), Vec3(0, 0, 0.01)})
      a.nodes.push_back(p + d);
    return std::array<index_t, 4>{first, first + 1, first + 2, first + 3};
  };
  a.part_tets.resize(3);
  a.part_tets[0] = {corner_tet(Vec3::Zero())};
  const auto far_one = corner_tet(Vec3(1, 0, 0)), far_two = corner_tet(Vec3(2, 0, 0));
  auto touching = corner_tet(Vec3(0, 0, 0.01)); // its first corner is the stiff tet's apex
  touching[0] = a.part_tets[0][0][3];
  a.part_tets[1] = {far_one, far_two, touching};
  order_by_rate(c, *model, a);
  const std::vector<std::array<index_t, 4>> expected{touching, far_one, far_two};
  EXPECT_EQ(a.part_tets[1], expected);
  c.run.subcycling = false; // single rate: the locality order stays
  a.part_tets[1] = {far_one, far_two, touching};
  order_by_rate(c, *model, a);
  EXPECT_EQ(a.part_tets[1][0], far_one);
}

} // namespace
} // namespace blunt
