// Kinematic contact and released nodes: a rigid ball punching a small soft-tissue block at 8 m/s
// gives a peak force that does not depend on the contact stiffness or the time step and moves
// by under 5 % when the block is refined once; a free impact conserves the
// momentum of impactor and block to round-off; a node that goes through a thin plate is counted,
// warned about, and stops the run when asked; the penalty stiffness follows the current area.
#include "model/contact/contact_surface.hpp"
#include "model/core/error.hpp"
#include "tests/support/model_cases.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

namespace blunt {
namespace {

using namespace blunt::testing;

ContactCase kinematic(const std::string& a, const std::string& b, real mu = 0) {
  ContactCase c = contact(a, b, mu);
  c.method = ContactCase::Method::kinematic;
  return c;
}

// A 60 x 60 x 30 mm block of seed 001's soft tissue (E = 0.5 MPa, nu = 0.43, c ~ 40 m/s) held
// at its base, struck by a rigid 15 mm ball of 10 g at 8 m/s. The impact lasts about two wave
// transits of the block, so its peak force is set by the tissue, not by one wave front.
Case ball_on_block(int divisions, ContactCase pair) {
  Case c;
  c.run.end_time = 0.01;
  c.run.history_interval = 0; // every step: the peak is not missed between rows
  c.run.end_on_rebound = "ball";
  c.materials.push_back(material("tissue", "elastic", 900, {{"E", 0.5e6}, {"nu", 0.43}}));
  c.materials.push_back(material("bone", "rigid", 1100, {}));
  c.parts.push_back(block_part("block", "tissue", Vec3(-0.03, -0.03, 0), Vec3(0.06, 0.06, 0.03),
                               {2 * divisions, 2 * divisions, divisions}, Formulation::tet4_anp));
  SphereShape ball;
  ball.center = Vec3(0, 0, 0.05);
  ball.radius = 0.015;
  PartCase impactor = shape_part("ball", "bone", ball, 0.003);
  impactor.rigid.mass = 0.01;
  impactor.rigid.velocity = Vec3(0, 0, -8);
  impactor.place = PlacementCase{"block", 1e-4, {}};
  c.parts.push_back(impactor);
  c.fixes.push_back(fix("base", box(Vec3(-1, -1, -1e-6), Vec3(1, 1, 1e-6)), {true, true, true}));
  c.contacts.push_back(std::move(pair));
  c.histories.push_back(target_history(HistoryCase::Kind::part, "ball"));
  return c;
}

struct Punch {
  real peak_force = 0; // N, on the ball
  long released = 0;
  real energy_error = 0;
};

Punch punch(const Case& c) {
  RecordingObserver rec;
  const RunStatistics stats = run_model(*build_model(c), rec);
  EXPECT_TRUE(stats.completed) << stats.stop_reason;
  EXPECT_GE(rec.series("ball.vz").back(), 0); // it rebounded
  Punch p;
  p.peak_force = max_abs(rec.series("ball_block.fz"));
  p.released = stats.contacts.at(0).released_nodes;
  p.energy_error = max_abs(rec.series("energy_error"));
  return p;
}

TEST(KinematicContact, BallPunchPeakForceIsFreeOfStiffnessAndStepAndConvergesWithTheMesh) {
  const Punch base = punch(ball_on_block(6, kinematic("ball", "block")));
  EXPECT_GT(base.peak_force, 30); // Hertz on a half-space would give 84 N; the block is thin
  EXPECT_LT(base.peak_force, 120);
  EXPECT_EQ(base.released, 0);
  EXPECT_LT(base.energy_error, 0.02);
  // The stiffness halved and doubled: the kinematic contact has none, so nothing moves.
  for (const real scale : {0.05, 0.2}) {
    ContactCase pair = kinematic("ball", "block");
    pair.penalty_scale = scale;
    EXPECT_EQ(punch(ball_on_block(6, pair)).peak_force, base.peak_force) << "scale " << scale;
  }
  // The step nearly halved (dt_safety 0.9 -> 0.5): measured 0.3 %.
  Case small_step = ball_on_block(6, kinematic("ball", "block"));
  small_step.run.dt_safety = 0.5;
  EXPECT_NEAR(punch(small_step).peak_force / base.peak_force, 1, 0.02);
  // The block refined once (5 -> 2.5 mm elements): measured 1.4 %.
  const Punch fine = punch(ball_on_block(12, kinematic("ball", "block")));
  EXPECT_NEAR(fine.peak_force / base.peak_force, 1, 0.05);
  EXPECT_EQ(fine.released, 0);
}

// A 20 mm rubber cube thrown obliquely at 2 m/s onto a free rigid plate, kinematic contact with
// friction 0.3, for 6 ms; history rows `history_interval` apart.
Case block_thrown_at_free_plate(real history_interval) {
  Case c;
  c.run.history_interval = history_interval;
  c.run.end_time = 6e-3;
  c.materials.push_back(material("rubber", "elastic", 1000, {{"E", 2e6}, {"nu", 0.3}}));
  c.materials.push_back(material("steel", "rigid", 7800, {}));
  c.parts.push_back(
      block_part("block", "rubber", Vec3(0, 0, 0.001), Vec3(0.02, 0.02, 0.02), {4, 4, 4}));
  c.parts.push_back(
      block_part("plate", "steel", Vec3(-0.01, -0.01, -0.005), Vec3(0.04, 0.04, 0.005), {2, 2, 1}));
  c.initial_velocities.push_back(
      velocity("throw", part_nodes("block"), Vec3(0.5, 0.2, -2), {true, true, true}));
  c.contacts.push_back(kinematic("plate", "block", 0.3));
  return c;
}

// A soft block thrown obliquely at a free rigid plate, with friction: no external force acts on
// the two, and the impulses on the block's nodes and the plate are equal and opposite, so the
// total momentum stays what it was to round-off.
TEST(KinematicContact, FreeImpactConservesMomentumToRoundOff) {
  Case c = block_thrown_at_free_plate(5e-5);
  c.histories.push_back(target_history(HistoryCase::Kind::part, "block"));
  c.histories.push_back(target_history(HistoryCase::Kind::part, "plate"));
  const auto model = build_model(c);
  RecordingObserver rec;
  const RunStatistics stats = run_model(*model, rec);
  ASSERT_TRUE(stats.completed) << stats.stop_reason;

  const real block_mass = 1000 * 8e-6, plate_mass = model->rigid_bodies[0].mass;
  const real p0 = block_mass * 2;
  expect_momentum_kept(rec, "block", block_mass, "plate", plate_mass, 1e-12 * p0);
  // The impact happened and the plate took momentum, down and along the slide.
  EXPECT_LT(rec.series("plate.vz").back(), -0.1 * p0 / plate_mass);
  EXPECT_GT(rec.series("plate.vx").back(), 0);
  EXPECT_GT(rec.series("friction_work").back(), 0);
  const auto force = rec.series("plate_block.fz");
  EXPECT_LT(*std::min_element(force.begin(), force.end()), -10);
  EXPECT_EQ(stats.contacts.at(0).method, "kinematic");
  EXPECT_EQ(stats.contacts.at(0).released_nodes, 0);
  // The energy balance books what the inelastic node impacts and friction took.
  EXPECT_LT(max_abs(rec.series("energy_error")), 0.02);
}

// A contact force as a sampled channel: each history row gives the mean force over its interval
// (the impulse delivered since the row before, over the time), so the rows of a run sampled every
// dozen steps still add up to the momentum the plate took. The force of the one step a row falls
// on would not: a kinematic contact delivers each caught node's momentum in one step.
TEST(KinematicContact, SparseHistoryRowsAddUpToTheImpulseTheContactDelivered) {
  Case c = block_thrown_at_free_plate(1e-3);
  c.histories.push_back(target_history(HistoryCase::Kind::part, "plate"));
  const auto model = build_model(c);
  RecordingObserver rec;
  const RunStatistics stats = run_model(*model, rec);
  ASSERT_TRUE(stats.completed) << stats.stop_reason;
  const auto time = rec.series("time");
  ASSERT_GT(stats.steps, 10 * static_cast<long>(time.size())); // rows a dozen steps apart

  const real plate_mass = model->rigid_bodies[0].mass;
  const real took_z = plate_mass * (rec.series("plate.vz").back() - rec.series("plate.vz").front());
  ASSERT_LT(took_z, -1e-3); // the impact happened
  for (const char axis : {'x', 'z'}) {
    const auto force = rec.series(std::string("plate_block.f") + axis);
    const auto v = rec.series(std::string("plate.v") + axis);
    real impulse = 0;
    for (size_t r = 1; r < time.size(); ++r)
      impulse += force[r] * (time[r] - time[r - 1]);
    EXPECT_NEAR(impulse, plate_mass * (v.back() - v.front()), 0.01 * std::abs(took_z)) << axis;
  }
}

// A gel block flies at 30 m/s into a fixed 10 mm rigid plate with a weak penalty: its nodes sink
// past the plate's depth limit (half its thickness, a few steps of travel), are released and fly
// on through. That is counted (histories, run statistics), warned about, and stops the run when
// the pair says so. The kinematic contact holds the same block on the plate.
Case punch_through(bool stop) {
  Case c;
  c.run.end_time = 2e-3;
  c.run.history_interval = 1e-5;
  c.materials.push_back(material("gel", "elastic", 1000, {{"E", 1e7}, {"nu", 0.3}}));
  c.materials.push_back(material("steel", "rigid", 7800, {}));
  c.parts.push_back(
      block_part("block", "gel", Vec3(-0.01, -0.01, 0.0005), Vec3(0.02, 0.02, 0.02), {2, 2, 2}));
  c.parts.push_back(held(
      block_part("plate", "steel", Vec3(-0.03, -0.03, -0.01), Vec3(0.06, 0.06, 0.01), {2, 2, 1})));
  c.initial_velocities.push_back(
      velocity("throw", part_nodes("block"), Vec3(0, 0, -30), {true, true, true}));
  c.contacts.push_back(contact("plate", "block"));
  c.contacts.back().penalty_scale = 1e-3;
  c.contacts.back().stop_on_release = stop;
  c.histories.push_back(node_history("bottom", Vec3(0, 0, 0.0005)));
  return c;
}

real lowest(const RecordingObserver& rec, const std::string& column) {
  const auto v = rec.series(column);
  return *std::min_element(v.begin(), v.end());
}

TEST(ContactRelease, NodesThroughAThinPlateAreCountedWarnedAndStopTheRunOnRequest) {
  {
    RecordingObserver rec;
    const RunStatistics stats = run_model(*build_model(punch_through(false)), rec);
    EXPECT_TRUE(stats.completed) << stats.stop_reason; // as before: it runs on, but says so
    EXPECT_LT(lowest(rec, "bottom.uz"), -0.0105);      // the block's bottom went through
    ASSERT_EQ(stats.contacts.size(), 1u);
    const ContactPairSummary& pair = stats.contacts[0];
    EXPECT_GE(pair.released_nodes, 9);       // the block's bottom layer, at least
    EXPECT_LE(pair.released_nodes, 27 + 18); // every node of the block and the plate
    EXPECT_GT(pair.first_release_time, 0);
    // Where it went through: the plate's centre node, the one plate node under the block, is
    // the first past the depth limit of the block's faces as the block sinks onto it.
    EXPECT_EQ(pair.first_release_part, "plate");
    EXPECT_EQ(pair.first_release_position, Vec3::Zero());
    EXPECT_GT(max_abs(rec.series("plate_block.released")), 0);
    ASSERT_EQ(stats.warnings.size(), 1u);
    EXPECT_NE(stats.warnings[0].find("plate_block"), std::string::npos) << stats.warnings[0];
    EXPECT_NE(stats.warnings[0].find("released"), std::string::npos) << stats.warnings[0];
    EXPECT_NE(stats.warnings[0].find("node " + std::to_string(pair.first_release_node) +
                                     " of 'plate' at (0.0, 0.0, 0.0) mm"),
              std::string::npos)
        << stats.warnings[0];
  }
  {
    RecordingObserver rec;
    const RunStatistics stats = run_model(*build_model(punch_through(true)), rec);
    EXPECT_FALSE(stats.completed);
    EXPECT_NE(stats.stop_reason.find("plate_block"), std::string::npos) << stats.stop_reason;
    EXPECT_NE(stats.stop_reason.find("released"), std::string::npos) << stats.stop_reason;
    EXPECT_NEAR(stats.end_time, stats.contacts.at(0).first_release_time, 1e-4);
  }
  {
    Case c = punch_through(true);
    c.contacts.back().method = ContactCase::Method::kinematic;
    RecordingObserver rec;
    const RunStatistics stats = run_model(*build_model(c), rec);
    EXPECT_TRUE(stats.completed) << stats.stop_reason;
    EXPECT_GT(lowest(rec, "bottom.uz"), -0.0005 - 1e-9); // on the plate, not in it
    EXPECT_GT(rec.series("bottom.vz").back(), 0);        // and bounced off
    EXPECT_EQ(stats.contacts.at(0).released_nodes, 0);
    EXPECT_TRUE(stats.warnings.empty());
  }
}

// A face stretched to twice its size in both directions has four times its area: its penalty
// stiffness M A^2 / V is 16 times the reference one, and so is each of its nodes'.
TEST(ContactStiffness, FollowsTheSquareOfTheCurrentArea) {
  ContactSurface s;
  s.modulus = 1e6;
  s.tets = {{0, 1, 2, 3}};
  const std::vector<Vec3> x0{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  extract_boundary(s, {});
  compute_penalty_data(s, x0, {});
  std::vector<Vec3> x = x0;
  for (Vec3& p : x)
    p.head<2>() *= 2; // in-plane stretch of the face z = 0; the others grow too
  CurrentStiffness k;
  current_stiffness(s, x, k);
  for (size_t f = 0; f < s.faces.size(); ++f) {
    const auto& face = s.faces[f];
    const bool bottom = x0[face[0]].z() == 0 && x0[face[1]].z() == 0 && x0[face[2]].z() == 0;
    if (bottom) {
      EXPECT_NEAR(k.face[f] / s.face_stiffness[f], 16, 1e-12);
    }
    EXPECT_GT(k.face[f], s.face_stiffness[f]);
  }
  CurrentStiffness same;
  current_stiffness(s, x0, same);
  for (size_t i = 0; i < s.nodes.size(); ++i)
    EXPECT_NEAR(same.node[i], s.node_stiffness[i], 1e-12 * s.node_stiffness[i]);
}

} // namespace
} // namespace blunt
