#include "model/contact/contact_surface.hpp"

#include "model/elements/tet4.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace blunt {

namespace {

// Outward faces of a positively oriented tet; the face index only tells a tet's faces apart
// (the boundary comes out in the order of its sorted node triples).
using tet4::outward_faces;

bool alive_at(const std::vector<unsigned char>& alive, size_t t) {
  return alive.empty() || alive[t] != 0;
}

} // namespace

void extract_boundary(ContactSurface& s, const std::vector<unsigned char>& tet_alive) {
  struct Entry {
    std::array<index_t, 3> key; // sorted nodes
    index_t tet;
    int face;
  };
  std::vector<Entry> entries;
  entries.reserve(4 * s.tets.size());
  for (size_t t = 0; t < s.tets.size(); ++t) {
    if (!alive_at(tet_alive, t)) continue;
    for (int f = 0; f < 4; ++f) {
      std::array<index_t, 3> key;
      for (int k = 0; k < 3; ++k)
        key[k] = s.tets[t][outward_faces[f][k]];
      std::sort(key.begin(), key.end());
      entries.push_back({key, static_cast<index_t>(t), f});
    }
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return std::tie(a.key, a.tet, a.face) < std::tie(b.key, b.tet, b.face);
  });
  s.faces.clear();
  s.face_tet.clear();
  s.nodes.clear();
  for (size_t i = 0; i < entries.size();) {
    size_t j = i + 1;
    while (j < entries.size() && entries[j].key == entries[i].key)
      ++j;
    if (j == i + 1) { // a face of one tet only: on the boundary
      const auto& tet = s.tets[entries[i].tet];
      const auto& local = outward_faces[entries[i].face];
      s.faces.push_back({tet[local[0]], tet[local[1]], tet[local[2]]});
      s.face_tet.push_back(entries[i].tet);
      s.nodes.insert(s.nodes.end(), entries[i].key.begin(), entries[i].key.end());
    }
    i = j;
  }
  std::sort(s.nodes.begin(), s.nodes.end());
  s.nodes.erase(std::unique(s.nodes.begin(), s.nodes.end()), s.nodes.end());
  index_surface_topology(s);
}

void index_surface_topology(ContactSurface& s) {
  s.face_slots.assign(s.faces.size(), {0, 0, 0});
  for (size_t f = 0; f < s.faces.size(); ++f)
    for (int i = 0; i < 3; ++i)
      s.face_slots[f][i] = static_cast<index_t>(
          std::lower_bound(s.nodes.begin(), s.nodes.end(), s.faces[f][i]) - s.nodes.begin());
  s.fan_offsets.assign(s.nodes.size() + 1, 0);
  for (const auto& slots : s.face_slots)
    for (const index_t k : slots)
      ++s.fan_offsets[static_cast<size_t>(k) + 1];
  for (size_t k = 0; k < s.nodes.size(); ++k)
    s.fan_offsets[k + 1] += s.fan_offsets[k];
  s.fan_faces.resize(static_cast<size_t>(s.fan_offsets.back()));
  std::vector<index_t> fill(s.fan_offsets.begin(), s.fan_offsets.end() - 1);
  for (size_t f = 0; f < s.face_slots.size(); ++f)
    for (const index_t k : s.face_slots[f])
      s.fan_faces[static_cast<size_t>(fill[static_cast<size_t>(k)]++)] = static_cast<index_t>(f);
}

void compute_penalty_data(ContactSurface& s, const std::vector<Vec3>& x,
                          const std::vector<unsigned char>& tet_alive) {
  const size_t nf = s.faces.size();
  s.face_stiffness.assign(nf, 0);
  s.face_depth_limit.assign(nf, 0);
  s.face_size.assign(nf, 0);
  s.face_area.assign(nf, 0);
  s.node_area.assign(s.nodes.size(), 0);
  std::vector<real>& node_area = s.node_area;
  std::vector<real> node_volume(s.nodes.size(), 0);
  // A rigid part does not deform, so a node inside it is always nearest to the face it came in
  // through until it passes the part's middle: its faces accept penetrations up to half its
  // thinnest extent. (Half a tetrahedron's altitude, as for deformable parts, would let a fast
  // fist's knuckles release the soft-tissue nodes they have sunk into, and pass through.)
  real rigid_depth_limit = 0;
  if (s.rigid && !s.nodes.empty()) {
    Vec3 lo = x[s.nodes[0]], hi = lo;
    for (const index_t n : s.nodes) {
      lo = lo.cwiseMin(x[n]);
      hi = hi.cwiseMax(x[n]);
    }
    rigid_depth_limit = 0.5 * (hi - lo).minCoeff();
  }
  const auto slot = [&](index_t n) {
    return static_cast<size_t>(std::lower_bound(s.nodes.begin(), s.nodes.end(), n) -
                               s.nodes.begin());
  };
  for (size_t f = 0; f < nf; ++f) {
    const auto& face = s.faces[f];
    const Vec3 &a = x[face[0]], &b = x[face[1]], &c = x[face[2]];
    const real area = 0.5 * (b - a).cross(c - a).norm();
    s.face_area[f] = area;
    const auto& t = s.tets[s.face_tet[f]];
    const std::array<Vec3, 4> X{x[t[0]], x[t[1]], x[t[2]], x[t[3]]};
    const real volume = std::abs(tet4::signed_volume(X[0], X[1], X[2], X[3]));
    s.face_stiffness[f] = volume > 0 ? s.modulus * area * area / volume : 0;
    s.face_size[f] =
        std::sqrt(std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()}));
    // Half the element's thickness (its smallest altitude), but never under a quarter of the
    // face's longest edge: a sliver (four corners near a plane) makes its part no thinner than
    // its neighbours do, and its own altitude released a liver node 0.63 mm behind a soft-tissue
    // face in the 6 m/s frontal punch (before the injury time).
    s.face_depth_limit[f] =
        s.rigid ? rigid_depth_limit
                : 0.5 * std::max(tet4::min_altitude(X, volume), 0.5 * s.face_size[f]);
    for (const index_t k : s.face_slots[f])
      node_area[static_cast<size_t>(k)] += area / 3;
  }
  for (size_t t = 0; t < s.tets.size(); ++t) {
    if (!tet_alive.empty() && !tet_alive[t]) continue;
    const auto& e = s.tets[t];
    const real v = std::abs(tet4::signed_volume(x[e[0]], x[e[1]], x[e[2]], x[e[3]]));
    for (const index_t n : e) {
      const size_t k = slot(n);
      if (k < s.nodes.size() && s.nodes[k] == n) node_volume[k] += 0.25 * v;
    }
  }
  s.node_stiffness.assign(s.nodes.size(), 0);
  for (size_t k = 0; k < s.nodes.size(); ++k)
    if (node_volume[k] > 0)
      s.node_stiffness[k] = s.modulus * node_area[k] * node_area[k] / node_volume[k];
}

void current_stiffness(const ContactSurface& s, const std::vector<Vec3>& x, CurrentStiffness& k) {
  const size_t nf = s.faces.size();
  k.face.assign(nf, 0);
  k.node.assign(s.nodes.size(), 0);
  if (s.rigid) return;
  std::vector<real>& node_area = k.node; // first the current areas, then the stiffnesses
  for (size_t f = 0; f < nf; ++f) {
    const auto& face = s.faces[f];
    const real area = 0.5 * (x[face[1]] - x[face[0]]).cross(x[face[2]] - x[face[0]]).norm();
    const real ratio = s.face_area[f] > 0 ? area / s.face_area[f] : 1;
    k.face[f] = s.face_stiffness[f] * ratio * ratio;
    for (const index_t slot : s.face_slots[f])
      node_area[slot] += area / 3;
  }
  for (size_t i = 0; i < s.nodes.size(); ++i) {
    const real ratio = s.node_area[i] > 0 ? node_area[i] / s.node_area[i] : 1;
    k.node[i] = s.node_stiffness[i] * ratio * ratio;
  }
}

} // namespace blunt
