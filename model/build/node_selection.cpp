#include "model/build/node_selection.hpp"

namespace blunt {

std::vector<index_t> NodeSelector::select(const NodeSelection& s) const {
  std::vector<index_t> nodes;
  switch (s.kind) {
  case NodeSelection::Kind::part: {
    const auto it = part_index.find(s.name);
    if (it == part_index.end())
      throw InputError(s.where, "part '" + s.name + "' does not exist",
                       "use the name of a [[part]]");
    nodes = part_nodes[it->second];
    break;
  }
  case NodeSelection::Kind::node_set: {
    const auto it = node_sets.find(s.name);
    if (it == node_sets.end())
      throw InputError(s.where, "node set '" + s.name + "' is not in any mesh file",
                       "name a physical group of a mesh file used by a part");
    nodes = it->second;
    break;
  }
  case NodeSelection::Kind::box: {
    // A small tolerance so that a box drawn exactly on a face catches the nodes on it.
    const Vec3 extent = (s.box_max - s.box_min).cwiseAbs();
    const real tol = 1e-9 * std::max(extent.maxCoeff(), real(1e-3));
    for (size_t n = 0; n < model.x0.size(); ++n) {
      const Vec3& x = model.x0[n];
      if ((x.array() >= s.box_min.array() - tol).all() &&
          (x.array() <= s.box_max.array() + tol).all())
        nodes.push_back(static_cast<index_t>(n));
    }
    break;
  }
  }
  if (nodes.empty())
    throw InputError(s.where, "the node selection selects no node",
                     "widen the box or check the part / node-set name");
  return nodes;
}

} // namespace blunt
