#include "model/build/locality_order.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <numeric>

namespace blunt {
namespace {

// The 21 low bits of v spread to every third bit (bit i to bit 3 i).
std::uint64_t spread_bits(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

struct Box {
  Vec3 lo = Vec3::Constant(std::numeric_limits<real>::infinity());
  Vec3 hi = Vec3::Constant(-std::numeric_limits<real>::infinity());
};

Box bounding_box(const std::vector<std::array<index_t, 4>>& tets, const std::vector<Vec3>& x) {
  Box b;
  for (const auto& t : tets)
    for (const index_t n : t) {
      b.lo = b.lo.cwiseMin(x[n]);
      b.hi = b.hi.cwiseMax(x[n]);
    }
  return b;
}

// Morton code of point p on a 2^21 grid over the box.
std::uint64_t morton_code(const Vec3& p, const Box& box) {
  constexpr real cells = (1 << 21) - 1;
  std::uint64_t code = 0;
  for (int d = 0; d < 3; ++d) {
    const real extent = box.hi[d] - box.lo[d];
    const real u = extent > 0 ? (p[d] - box.lo[d]) / extent : 0;
    const auto q = static_cast<std::uint64_t>(std::clamp(u, real(0), real(1)) * cells);
    code |= spread_bits(q) << d;
  }
  return code;
}

// The part's tets sorted by the Morton code of their centroids; ties keep the mesher's order.
void sort_along_curve(std::vector<std::array<index_t, 4>>& tets, const std::vector<Vec3>& x) {
  if (tets.size() < 2) return;
  const Box box = bounding_box(tets, x);
  std::vector<std::uint64_t> code(tets.size());
  for (size_t t = 0; t < tets.size(); ++t) {
    const auto& e = tets[t];
    code[t] = morton_code(0.25 * (x[e[0]] + x[e[1]] + x[e[2]] + x[e[3]]), box);
  }
  std::vector<size_t> order(tets.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return code[a] < code[b]; });
  std::vector<std::array<index_t, 4>> sorted(tets.size());
  for (size_t k = 0; k < order.size(); ++k)
    sorted[k] = tets[order[k]];
  tets = std::move(sorted);
}

} // namespace

void order_for_locality(Assembly& a) {
  for (auto& tets : a.part_tets)
    sort_along_curve(tets, a.nodes);
  // New numbers in the order of first use; a node no tet uses keeps its place after them.
  std::vector<index_t> renumbered(a.nodes.size(), -1);
  index_t next = 0;
  for (const auto& tets : a.part_tets)
    for (const auto& t : tets)
      for (const index_t n : t)
        if (renumbered[n] < 0) renumbered[n] = next++;
  for (index_t& r : renumbered)
    if (r < 0) r = next++;
  std::vector<Vec3> nodes(a.nodes.size());
  for (size_t n = 0; n < a.nodes.size(); ++n)
    nodes[renumbered[n]] = a.nodes[n];
  a.nodes = std::move(nodes);
  for (auto& tets : a.part_tets)
    for (auto& t : tets)
      for (index_t& n : t)
        n = renumbered[n];
  for (auto& [name, set] : a.node_sets) {
    for (index_t& n : set)
      n = renumbered[n];
    std::sort(set.begin(), set.end());
  }
}

} // namespace blunt
