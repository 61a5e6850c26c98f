#include "model/build/rate_order.hpp"

#include "model/elements/tet4.hpp"
#include "model/solver/rate_bins.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>

namespace blunt {

void order_by_rate(const Case& c, const Model& m, Assembly& a) {
  if (!c.run.subcycling) return;
  const real safety = c.run.dt_safety;
  // Each element's step as the first pass will find it: altitude over wave speed, raised by mass
  // scaling to the target (model/build/element_blocks.cpp), times the safety factor.
  std::vector<std::vector<real>> allowed(a.part_tets.size());
  real smallest = std::numeric_limits<real>::infinity();
  for (size_t p = 0; p < a.part_tets.size(); ++p) {
    const Material& mat = m.materials[m.parts[p].material];
    if (!mat.law) continue; // rigid
    const real c0 =
        std::visit([](const auto& law) { return law.reference_wave_speed(); }, *mat.law);
    for (const auto& t : a.part_tets[p]) {
      const std::array<Vec3, 4> X{a.nodes[t[0]], a.nodes[t[1]], a.nodes[t[2]], a.nodes[t[3]]};
      const real volume = tet4::signed_volume(X[0], X[1], X[2], X[3]);
      real dt = volume > 0 ? tet4::min_altitude(X, volume) / c0 : 0;
      if (c.run.mass_scaling_dt > 0) dt = std::max(dt, c.run.mass_scaling_dt / safety);
      allowed[p].push_back(safety * dt);
      smallest = std::min(smallest, safety * dt);
    }
  }
  if (!(smallest > 0) || !std::isfinite(smallest)) return;
  const int top = std::max(0, c.run.subcycling_levels);
  std::vector<std::uint8_t> node_bin(a.nodes.size(), static_cast<std::uint8_t>(top));
  for (size_t p = 0; p < a.part_tets.size(); ++p)
    for (size_t e = 0; e < allowed[p].size(); ++e) {
      const auto own = static_cast<std::uint8_t>(own_bin(allowed[p][e], smallest, top));
      for (const index_t n : a.part_tets[p][e])
        node_bin[n] = std::min(node_bin[n], own);
    }
  for (size_t p = 0; p < a.part_tets.size(); ++p) {
    if (allowed[p].empty()) continue;
    auto& tets = a.part_tets[p];
    std::vector<std::uint8_t> bin(tets.size());
    for (size_t e = 0; e < tets.size(); ++e)
      bin[e] = std::min(
          {node_bin[tets[e][0]], node_bin[tets[e][1]], node_bin[tets[e][2]], node_bin[tets[e][3]]});
    std::vector<size_t> order(tets.size());
    std::iota(order.begin(), order.end(), size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t i, size_t j) { return bin[i] < bin[j]; });
    std::vector<std::array<index_t, 4>> sorted;
    sorted.reserve(tets.size());
    for (const size_t i : order)
      sorted.push_back(tets[i]);
    tets = std::move(sorted);
  }
}

} // namespace blunt
