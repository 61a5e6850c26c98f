#include "model/mesh/cap_slivers.hpp"

#include "model/elements/tet4.hpp"

#include <algorithm>
#include <map>

namespace blunt {
namespace {

using Face = std::array<index_t, 3>;

constexpr auto kFaceCorners = tet4::outward_faces; // sorted after: orientation unused

Face sorted_face(const std::array<index_t, 4>& t, int f) {
  Face face{t[kFaceCorners[f][0]], t[kFaceCorners[f][1]], t[kFaceCorners[f][2]]};
  std::sort(face.begin(), face.end());
  return face;
}

// Smallest altitude over longest edge: 3 V / (largest face area) / (longest edge).
real altitude_ratio(const TetMesh& mesh, const std::array<index_t, 4>& t) {
  const Vec3& a = mesh.nodes[t[0]];
  const Vec3 e1 = mesh.nodes[t[1]] - a, e2 = mesh.nodes[t[2]] - a, e3 = mesh.nodes[t[3]] - a;
  const real volume = std::abs(e1.cross(e2).dot(e3)) / 6;
  const real largest_area = 0.5 * std::max({e1.cross(e2).norm(), e1.cross(e3).norm(),
                                            e2.cross(e3).norm(), (e2 - e1).cross(e3 - e1).norm()});
  const real longest = std::max(
      {e1.norm(), e2.norm(), e3.norm(), (e2 - e1).norm(), (e3 - e1).norm(), (e3 - e2).norm()});
  return largest_area > 0 && longest > 0 ? 3 * volume / largest_area / longest : 0;
}

} // namespace

long remove_cap_slivers(TetMesh& mesh, real ratio) {
  long removed = 0;
  std::vector<bool> keep(mesh.tets.size(), true);
  for (bool changed = true; changed;) {
    changed = false;
    std::map<Face, int> uses;
    for (size_t e = 0; e < mesh.tets.size(); ++e)
      if (keep[e])
        for (int f = 0; f < 4; ++f)
          ++uses[sorted_face(mesh.tets[e], f)];
    for (size_t e = 0; e < mesh.tets.size(); ++e) {
      if (!keep[e] || removed + 1 >= static_cast<long>(mesh.tets.size())) continue;
      int boundary_faces = 0;
      for (int f = 0; f < 4; ++f)
        boundary_faces += uses[sorted_face(mesh.tets[e], f)] == 1;
      if (boundary_faces < 2 || altitude_ratio(mesh, mesh.tets[e]) >= ratio) continue;
      keep[e] = false; // its faces' counts are refreshed on the next pass
      ++removed;
      changed = true;
    }
  }
  if (removed == 0) return 0;
  std::vector<std::array<index_t, 4>> tets;
  for (size_t e = 0; e < mesh.tets.size(); ++e)
    if (keep[e]) tets.push_back(mesh.tets[e]);
  std::vector<index_t> renumbered(mesh.nodes.size(), -1);
  for (const auto& t : tets)
    for (const index_t n : t)
      renumbered[n] = 0;
  std::vector<Vec3> nodes;
  for (size_t n = 0; n < mesh.nodes.size(); ++n)
    if (renumbered[n] == 0) {
      renumbered[n] = static_cast<index_t>(nodes.size());
      nodes.push_back(mesh.nodes[n]);
    }
  for (auto& t : tets)
    for (index_t& n : t)
      n = renumbered[n];
  mesh.nodes = std::move(nodes);
  mesh.tets = std::move(tets);
  return removed;
}

} // namespace blunt
