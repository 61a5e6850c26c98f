// The shortened candidate lists of the contact search (model/contact/broad_phase.hpp):
// faces_near_nearest keeps, per slave node, the faces within `extra` of its nearest one, and
// while the node and the faces then move, together, by at most extra / 2, the nearest face among
// those kept is the nearest of the full list - the same face and the same projection, bit for
// bit (the kinematic predictor and the penalty search rely on it).
#include "model/contact/broad_phase.hpp"
#include "model/contact/nearest_face.hpp"

#include <gtest/gtest.h>
#include <random>

namespace blunt {
namespace {

// A wavy sheet of 2 x 24 x 24 triangles over 60 x 60 mm, z = 3 mm sin(x / 8 mm) cos(y / 11 mm),
// and 400 slave nodes within 6 mm of it; every face a candidate of every node.
struct SheetCase {
  ContactSurface master, slave;
  CandidateLists every_face;
  std::vector<Vec3> x;
};

SheetCase wavy_sheet() {
  SheetCase c;
  const int n = 24;
  const real h = 0.06 / n;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const real X = i * h, Y = j * h;
      c.x.emplace_back(X, Y, 0.003 * std::sin(X / 0.008) * std::cos(Y / 0.011));
    }
  const auto id = [&](int i, int j) { return static_cast<index_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      c.master.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      c.master.faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  for (index_t k = 0; k < static_cast<index_t>(c.x.size()); ++k)
    c.master.nodes.push_back(k);
  std::mt19937 rng(3);
  std::uniform_real_distribution<real> in_plane(0.005, 0.055), off(-0.006, 0.006);
  for (int k = 0; k < 400; ++k) {
    c.slave.nodes.push_back(static_cast<index_t>(c.x.size()));
    const real X = in_plane(rng), Y = in_plane(rng);
    c.x.emplace_back(X, Y, 0.003 * std::sin(X / 0.008) * std::cos(Y / 0.011) + off(rng));
  }
  for (size_t k = 0; k < c.slave.nodes.size(); ++k) {
    for (index_t f = 0; f < static_cast<index_t>(c.master.faces.size()); ++f)
      c.every_face.faces.push_back(f);
    c.every_face.offsets.push_back(static_cast<index_t>(c.every_face.faces.size()));
  }
  return c;
}

TEST(NearestCandidates, KeptFacesGiveTheNearestOfAllWhileTheDriftStaysWithinHalfTheReach) {
  const SheetCase c = wavy_sheet();
  const real extra = 0.5e-3; // m
  std::vector<index_t> slots(c.slave.nodes.size());
  for (size_t k = 0; k < slots.size(); ++k)
    slots[k] = static_cast<index_t>(slots.size() - 1 - k); // any order: indexed by position
  const CandidateLists kept =
      faces_near_nearest(c.every_face, slots, c.slave, c.master, c.x, extra);
  ASSERT_EQ(kept.offsets.size(), slots.size() + 1);
  // The lists are short: a face or a fan of faces around the nearest point.
  EXPECT_LT(static_cast<real>(kept.count()) / static_cast<real>(slots.size()), 12.0);

  std::mt19937 rng(8);
  std::uniform_real_distribution<real> unit(-1, 1);
  int moved_nearest = 0;
  for (int trial = 0; trial < 20; ++trial) {
    // Every node moved by up to extra / 4 (a random direction, scaled to that length at most):
    // a slave node and a face's nodes together by at most extra / 2.
    std::vector<Vec3> y = c.x;
    for (Vec3& p : y) {
      Vec3 d(unit(rng), unit(rng), unit(rng));
      d *= (0.25 * extra * std::abs(unit(rng))) / std::max(d.norm(), 1e-12);
      p += d;
    }
    for (size_t i = 0; i < slots.size(); ++i) {
      const index_t k = slots[i], node = c.slave.nodes[static_cast<size_t>(k)];
      const NearestFace full = nearest_face(y[node], node, k, c.every_face, c.master, y);
      const NearestFace near =
          nearest_face(y[node], node, static_cast<index_t>(i), kept, c.master, y);
      ASSERT_GE(full.face, 0);
      EXPECT_EQ(near.face, full.face) << "node " << node << " trial " << trial;
      EXPECT_EQ(near.projection.signed_distance, full.projection.signed_distance);
      const NearestFace before = nearest_face(c.x[node], node, k, c.every_face, c.master, c.x);
      moved_nearest += before.face != full.face;
    }
  }
  EXPECT_GT(moved_nearest, 20); // the drift did change nodes' nearest faces
}

} // namespace
} // namespace blunt
