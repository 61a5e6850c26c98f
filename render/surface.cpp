#include "render/surface.hpp"

#include "model/elements/tet4.hpp"

#include <algorithm>
#include <unordered_map>

namespace blunt {
namespace {

// The faces of a tet opposite each of its nodes, counter-clockwise seen from outside.
constexpr auto kFace = tet4::outward_faces;

struct FaceKey {
  std::array<index_t, 3> sorted;
  int part;
  index_t tet;
  int local;
};

} // namespace

std::vector<SurfaceFace> outer_surface(const FrameTopology& topology, std::span<const real> alive,
                                       const std::vector<bool>& shown) {
  std::vector<FaceKey> keys;
  keys.reserve(4 * topology.tets.size());
  for (std::size_t e = 0; e < topology.tets.size(); ++e) {
    const int part = topology.tet_part[e];
    if (!shown.empty() && (part < 0 || part >= int(shown.size()) || !shown[part])) continue;
    if (!alive.empty() && !(alive[e] >= 0.5)) continue;
    for (int f = 0; f < 4; ++f) {
      std::array<index_t, 3> s{topology.tets[e][kFace[f][0]], topology.tets[e][kFace[f][1]],
                               topology.tets[e][kFace[f][2]]};
      std::sort(s.begin(), s.end());
      keys.push_back({s, part, index_t(e), f});
    }
  }
  std::sort(keys.begin(), keys.end(), [](const FaceKey& a, const FaceKey& b) {
    if (a.part != b.part) return a.part < b.part;
    if (a.sorted != b.sorted) return a.sorted < b.sorted;
    return a.tet < b.tet;
  });
  std::vector<SurfaceFace> faces;
  for (std::size_t i = 0; i < keys.size();) {
    std::size_t j = i + 1;
    while (j < keys.size() && keys[j].part == keys[i].part && keys[j].sorted == keys[i].sorted)
      ++j;
    if (j == i + 1) {
      const auto& tet = topology.tets[keys[i].tet];
      const int f = keys[i].local;
      SurfaceFace face{
          {tet[kFace[f][0]], tet[kFace[f][1]], tet[kFace[f][2]]}, keys[i].tet, keys[i].part};
      const auto& x = topology.reference_positions;
      const Vec3 n =
          (x[face.nodes[1]] - x[face.nodes[0]]).cross(x[face.nodes[2]] - x[face.nodes[0]]);
      if (n.dot(x[tet[f]] - x[face.nodes[0]]) > 0) std::swap(face.nodes[1], face.nodes[2]);
      faces.push_back(face);
    }
    i = j;
  }
  std::sort(faces.begin(), faces.end(), [](const SurfaceFace& a, const SurfaceFace& b) {
    if (a.part != b.part) return a.part < b.part;
    if (a.tet != b.tet) return a.tet < b.tet;
    return a.nodes < b.nodes;
  });
  return faces;
}

std::vector<Vec3> smooth_corner_normals(const std::vector<SurfaceFace>& faces,
                                        const std::vector<Vec3>& positions) {
  std::vector<Vec3> corners(3 * faces.size(), Vec3::Zero());
  std::unordered_map<index_t, Vec3> sum; // of the current part
  for (std::size_t begin = 0; begin < faces.size();) {
    std::size_t end = begin;
    sum.clear();
    while (end < faces.size() && faces[end].part == faces[begin].part) {
      const auto& n = faces[end].nodes;
      // The cross product's length is twice the area: area weighting comes for free.
      const Vec3 w = (positions[n[1]] - positions[n[0]]).cross(positions[n[2]] - positions[n[0]]);
      for (index_t node : n) {
        auto [it, inserted] = sum.try_emplace(node, Vec3::Zero());
        it->second += w;
      }
      ++end;
    }
    for (std::size_t f = begin; f < end; ++f)
      for (int k = 0; k < 3; ++k) {
        const Vec3& s = sum[faces[f].nodes[k]];
        const double len = s.norm();
        corners[3 * f + k] = len > 0 ? Vec3(s / len) : Vec3::Zero();
      }
    begin = end;
  }
  return corners;
}

} // namespace blunt
