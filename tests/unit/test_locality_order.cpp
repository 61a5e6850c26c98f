// order_for_locality (model/build/locality_order.hpp): a permutation of the mesh that keeps every
// tetrahedron and node position, brings each thread's elements onto its own nodes, and orders a
// part the same whatever parts come before it.
#include "model/build/locality_order.hpp"
#include "model/mesh/block_generator.hpp"

#include <algorithm>
#include <gtest/gtest.h>
#include <numeric>
#include <random>
#include <set>

namespace blunt {
namespace {

// The block mesh with its nodes and tets shuffled, as an unstructured mesher might number them.
Assembly shuffled_block(const Vec3& origin, unsigned seed) {
  const TetMesh mesh = generate_block(origin, Vec3(0.1, 0.06, 0.04), {20, 12, 8});
  std::mt19937 rng(seed);
  std::vector<index_t> perm(mesh.nodes.size());
  std::iota(perm.begin(), perm.end(), index_t{0});
  std::shuffle(perm.begin(), perm.end(), rng);
  Assembly a;
  a.nodes.resize(mesh.nodes.size());
  for (size_t n = 0; n < perm.size(); ++n)
    a.nodes[perm[n]] = mesh.nodes[n];
  a.part_tets.resize(1);
  for (auto t : mesh.tets) {
    for (auto& n : t)
      n = perm[n];
    a.part_tets[0].push_back(t);
  }
  std::shuffle(a.part_tets[0].begin(), a.part_tets[0].end(), rng);
  return a;
}

// The tets as sets of corner positions: the mesh itself, independent of numbering.
std::set<std::array<std::array<real, 3>, 4>> geometric_tets(const Assembly& a, size_t part) {
  std::set<std::array<std::array<real, 3>, 4>> out;
  for (const auto& t : a.part_tets[part]) {
    std::array<std::array<real, 3>, 4> corners;
    for (int k = 0; k < 4; ++k)
      corners[k] = {a.nodes[t[k]].x(), a.nodes[t[k]].y(), a.nodes[t[k]].z()};
    std::sort(corners.begin(), corners.end());
    out.insert(corners);
  }
  return out;
}

// Of all element corners, the fraction whose node lies in the other half of the node numbers
// than the element in the element numbers: what two threads with static halves share.
double corners_across_halves(const Assembly& a) {
  const auto& tets = a.part_tets[0];
  const double e_count = static_cast<double>(tets.size());
  const double n_count = static_cast<double>(a.nodes.size());
  long across = 0;
  for (size_t e = 0; e < tets.size(); ++e)
    for (const index_t n : tets[e])
      across += (static_cast<double>(e) < e_count / 2) != (static_cast<double>(n) < n_count / 2);
  return static_cast<double>(across) / (4 * e_count);
}

TEST(LocalityOrderTest, KeepsEveryTetrahedronAndItsOrientation) {
  Assembly a = shuffled_block(Vec3::Zero(), 1);
  const auto before = geometric_tets(a, 0);
  std::vector<real> volumes_before;
  for (const auto& t : a.part_tets[0])
    volumes_before.push_back((a.nodes[t[1]] - a.nodes[t[0]])
                                 .cross(a.nodes[t[2]] - a.nodes[t[0]])
                                 .dot(a.nodes[t[3]] - a.nodes[t[0]]));
  order_for_locality(a);
  EXPECT_EQ(geometric_tets(a, 0), before);
  std::vector<real> volumes_after;
  for (const auto& t : a.part_tets[0])
    volumes_after.push_back((a.nodes[t[1]] - a.nodes[t[0]])
                                .cross(a.nodes[t[2]] - a.nodes[t[0]])
                                .dot(a.nodes[t[3]] - a.nodes[t[0]]));
  std::sort(volumes_before.begin(), volumes_before.end());
  std::sort(volumes_after.begin(), volumes_after.end());
  EXPECT_EQ(volumes_after, volumes_before); // corners permuted only as a whole tet, never flipped
}

TEST(LocalityOrderTest, ThreadsShareFewNodesAfterOrdering) {
  Assembly a = shuffled_block(Vec3::Zero(), 2);
  const double shuffled = corners_across_halves(a);
  order_for_locality(a);
  const double ordered = corners_across_halves(a);
  EXPECT_GT(shuffled, 0.4); // random numbering: about half
  EXPECT_LT(ordered, 0.15); // along the curve: only corners near the cut between the halves
}

TEST(LocalityOrderTest, RenumbersNodeSetsWithTheNodes) {
  Assembly a = shuffled_block(Vec3::Zero(), 3);
  std::vector<Vec3> marked;
  for (index_t n = 0; n < static_cast<index_t>(a.nodes.size()); ++n)
    if (a.nodes[n].z() < 1e-9) {
      a.node_sets["bottom"].push_back(n);
      marked.push_back(a.nodes[n]);
    }
  order_for_locality(a);
  const auto& set = a.node_sets.at("bottom");
  ASSERT_EQ(set.size(), marked.size());
  EXPECT_TRUE(std::is_sorted(set.begin(), set.end()));
  for (const index_t n : set)
    EXPECT_LT(a.nodes[n].z(), 1e-9);
}

// A settling stage builds a model of some parts only and hands back positions in the order of
// each part's ascending node numbers: a part's order must not depend on the parts before it.
TEST(LocalityOrderTest, OrdersAPartTheSameWhateverPartsComeBeforeIt) {
  Assembly alone = shuffled_block(Vec3(0, 0, 0.5), 4);
  Assembly both = shuffled_block(Vec3::Zero(), 5);
  const auto offset = static_cast<index_t>(both.nodes.size());
  both.nodes.insert(both.nodes.end(), alone.nodes.begin(), alone.nodes.end());
  both.part_tets.push_back(alone.part_tets[0]);
  for (auto& t : both.part_tets[1])
    for (auto& n : t)
      n += offset;
  order_for_locality(alone);
  order_for_locality(both);
  ASSERT_EQ(alone.part_tets[0].size(), both.part_tets[1].size());
  for (size_t e = 0; e < alone.part_tets[0].size(); ++e)
    for (int k = 0; k < 4; ++k)
      EXPECT_EQ(alone.nodes[alone.part_tets[0][e][k]], both.nodes[both.part_tets[1][e][k]]);
}

} // namespace
} // namespace blunt
