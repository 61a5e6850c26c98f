// Book-keeping of released nodes: a slave node behind its nearest master face deeper than the
// face's depth limit is no longer held by the contact (it has gone through, or is about to).
// blunt counts them per pair so that a run never passes through a part silently
// (histories.csv <name>.released, report.json run.contacts, a warning at the end, and a stop
// with released_nodes = "stop").
#pragma once

#include "model/contact/closest_point.hpp"
#include "model/data/contact_state.hpp"

#include <algorithm>

namespace blunt {

// After a search: the slots the narrow phase visits until the next one (ContactSide::active).
// A slot leaving the set is reset, as a step without candidates would leave it. When the surface
// changed (erosion) every hit starts afresh.
inline void select_active_slots(ContactSide& side, size_t slave_nodes) {
  if (side.hits.size() != slave_nodes) side.hits.assign(slave_nodes, ContactHit{});
  side.tangential_force.resize(slave_nodes, Vec3::Zero());
  side.active.clear();
  const auto& offsets = side.candidates.offsets;
  for (size_t k = 0; k < slave_nodes; ++k) {
    const bool has_candidates = k + 1 < offsets.size() && offsets[k + 1] > offsets[k];
    if (has_candidates || side.hits[k].face >= 0) {
      side.active.push_back(static_cast<index_t>(k));
    } else {
      side.hits[k] = ContactHit{};
      side.tangential_force[k] = Vec3::Zero();
    }
  }
}

// Whether a slave node at p is past the depth limit: behind its nearest face deeper than that
// face's limit, or behind the face `held` that held it at the last step (-1: none) deeper than
// that one's (a node past the middle of a thin part is nearest to the far face, and is pushed
// out through it).
// `nearest` is -1 where the node is over no face (penetration_of).
inline bool is_released(index_t held, const Vec3& p, index_t nearest, real nearest_depth,
                        const ContactSurface& master, const std::vector<Vec3>& x) {
  if (nearest >= 0 && nearest_depth > master.face_depth_limit[nearest]) return true;
  if (held < 0 || held == nearest) return false;
  const auto& f = master.faces[held];
  const TriangleProjection t = project_onto_triangle(p, x[f[0]], x[f[1]], x[f[2]]);
  return over_face(t) && -t.signed_distance > master.face_depth_limit[held];
}

// `position`: the node's, so that a report can say where the parts went through.
inline void count_release(ContactPairState& ps, index_t node, real time, const Vec3& position) {
  ++ps.released_nodes;
  if (ps.first_release_time < 0) {
    ps.first_release_time = time;
    ps.first_release_node = node;
    ps.first_release_position = position;
  }
  const auto it = std::lower_bound(ps.released.begin(), ps.released.end(), node);
  if (it == ps.released.end() || *it != node) ps.released.insert(it, node);
}

} // namespace blunt
