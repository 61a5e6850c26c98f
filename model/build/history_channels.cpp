#include "model/build/history_channels.hpp"

#include <algorithm>
#include <limits>
#include <sstream>

namespace blunt {
namespace {

std::string millimetres(real metres) {
  std::ostringstream o;
  o.precision(4);
  o << metres * 1e3 << " mm";
  return o.str();
}

std::string point_text(const Vec3& p) {
  return "[" + millimetres(p.x()) + ", " + millimetres(p.y()) + ", " + millimetres(p.z()) + "]";
}

index_t nearest_node(const std::vector<Vec3>& x, const Vec3& point) {
  index_t nearest = 0;
  real best = std::numeric_limits<real>::infinity();
  for (size_t n = 0; n < x.size(); ++n)
    if (const real d = (x[n] - point).squaredNorm(); d < best) {
      best = d;
      nearest = static_cast<index_t>(n);
    }
  return nearest;
}

// The longest edge of the tetrahedra (of any part) that have `node` as a corner.
real local_element_size(const Model& m, index_t node) {
  real longest = 0;
  for (const auto& t : m.topology.tets) {
    if (std::find(t.begin(), t.end(), node) == t.end()) continue;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        longest = std::max(longest, (m.x0[t[i]] - m.x0[t[j]]).norm());
  }
  return longest;
}

std::string part_of_node(const Case& c, const Model& m, index_t node) {
  for (size_t p = 0; p < m.part_nodes.size(); ++p)
    if (std::binary_search(m.part_nodes[p].begin(), m.part_nodes[p].end(), node))
      return c.parts[p].name;
  return "?";
}

index_t checked_history_node(const Case& c, const HistoryCase& h, const Model& m) {
  const index_t node = nearest_node(m.x0, h.point);
  const real distance = (m.x0[node] - h.point).norm();
  const real tolerance = local_element_size(m, node);
  if (distance <= tolerance) return node;
  InputLocation where = h.where;
  where.key += ".node";
  throw InputError(where,
                   "history '" + h.name + "': the point " + point_text(h.point) + " is " +
                       millimetres(distance) + " from the nearest node (of part '" +
                       part_of_node(c, m, node) + "', at " + point_text(m.x0[node]) +
                       "), farther than the " + millimetres(tolerance) +
                       " elements there: it is not on the model",
                   "give a point on or inside a part (lengths without a unit are in metres); "
                   "the history records the node nearest to it");
}

} // namespace

void add_histories(const Case& c, const PartIndex& part_index, Model& m) {
  for (const HistoryCase& h : c.histories) {
    HistoryChannel ch;
    ch.name = h.name;
    switch (h.kind) {
    case HistoryCase::Kind::node:
      ch.kind = HistoryChannel::Kind::node;
      ch.node = checked_history_node(c, h, m);
      break;
    case HistoryCase::Kind::part: {
      ch.kind = HistoryChannel::Kind::part;
      const auto it = part_index.find(h.target);
      if (it == part_index.end())
        throw InputError(
            h.where, "history '" + h.name + "' names part '" + h.target + "', which does not exist",
            "use the name of a [[part]]");
      ch.part = it->second;
      break;
    }
    case HistoryCase::Kind::boundary:
      ch.kind = HistoryChannel::Kind::boundary;
      for (size_t k = 0; k < m.constraints.size(); ++k)
        if (m.constraints[k].name == h.target) ch.constraint = static_cast<int>(k);
      if (ch.constraint < 0)
        throw InputError(h.where,
                         "history '" + h.name + "' names boundary '" + h.target +
                             "', which is no [[fix]] or [[prescribed_velocity]]",
                         "use the name of a fix or prescribed velocity");
      break;
    }
    m.histories.push_back(ch);
  }
}

} // namespace blunt
