#include "model/build/added_masses.hpp"

#include "model/core/error.hpp"

#include <algorithm>

namespace blunt {

namespace {

// 1 for the nodes an element of a part not in `skip` uses.
std::vector<unsigned char> nodes_of_other_parts(const Model& m,
                                                const std::vector<std::string>& skip) {
  std::vector<unsigned char> used(m.mass.size(), 0);
  for (const TetBlock& b : m.blocks) {
    if (std::find(skip.begin(), skip.end(), m.parts[b.part].name) != skip.end()) continue;
    for (const auto& tet : b.nodes)
      for (const index_t n : tet)
        used[n] = 1;
  }
  return used;
}

} // namespace

void add_masses(const Case& c, const NodeSelector& selector, Model& m) {
  for (const AddedMassCase& a : c.added_masses) {
    const std::vector<unsigned char> carrier = a.skip_parts.empty()
                                                   ? std::vector<unsigned char>(m.mass.size(), 1)
                                                   : nodes_of_other_parts(m, a.skip_parts);
    std::vector<index_t> nodes;
    real physical = 0;
    for (const index_t n : selector.select(a.nodes)) {
      if (m.node_rigid_body[n] >= 0 || !(m.mass[n] > 0) || !carrier[n]) continue;
      nodes.push_back(n);
      physical += m.mass[n] * m.gravity_fraction(n);
    }
    if (nodes.empty() || !(physical > 0))
      throw InputError(a.nodes.where,
                       "added mass '" + a.name + "' selects no node of a deformable part",
                       "select nodes of a deformable part (a rigid body takes its mass as "
                       "rigid = { mass = ... })");
    // Shared by physical mass, so the density of the selected region rises uniformly. A node
    // whose mass scaling added some keeps that added part as it was.
    const real rise = a.mass / physical;
    for (const index_t n : nodes) {
      const real own = m.mass[n] * m.gravity_fraction(n);
      const real extra = rise * own;
      if (!m.physical_mass_fraction.empty())
        m.physical_mass_fraction[n] = (own + extra) / (m.mass[n] + extra);
      m.mass[n] += extra;
    }
    m.summary.added_masses.push_back({a.name, static_cast<long>(nodes.size()), a.mass});
  }
}

} // namespace blunt
