#include "model/mesh/block_generator.hpp"

namespace blunt {

namespace {
// The six paths from corner 0 to corner 7 of the unit cube, one tet each. Corner c has
// coordinates (c & 1, (c >> 1) & 1, (c >> 2) & 1).
constexpr std::array<std::array<int, 4>, 6> kuhn_tets{
    {{0, 1, 3, 7}, {0, 3, 2, 7}, {0, 2, 6, 7}, {0, 6, 4, 7}, {0, 4, 5, 7}, {0, 5, 1, 7}}};

real signed_volume(const TetMesh& m, const std::array<index_t, 4>& t) {
  const Vec3 a = m.nodes[t[1]] - m.nodes[t[0]];
  const Vec3 b = m.nodes[t[2]] - m.nodes[t[0]];
  const Vec3 c = m.nodes[t[3]] - m.nodes[t[0]];
  return a.dot(b.cross(c)) / 6;
}
} // namespace

TetMesh generate_block(const Vec3& origin, const Vec3& size, const std::array<int, 3>& n) {
  TetMesh mesh;
  const auto node_id = [&](int i, int j, int k) {
    return static_cast<index_t>(i + (n[0] + 1) * (j + (n[1] + 1) * k));
  };
  mesh.nodes.reserve(static_cast<size_t>(n[0] + 1) * (n[1] + 1) * (n[2] + 1));
  for (int k = 0; k <= n[2]; ++k)
    for (int j = 0; j <= n[1]; ++j)
      for (int i = 0; i <= n[0]; ++i)
        mesh.nodes.push_back(origin +
                             Vec3(size.x() * i / n[0], size.y() * j / n[1], size.z() * k / n[2]));
  mesh.tets.reserve(static_cast<size_t>(6) * n[0] * n[1] * n[2]);
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        std::array<index_t, 8> corner{};
        for (int c = 0; c < 8; ++c)
          corner[c] = node_id(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
        for (const auto& t : kuhn_tets) {
          std::array<index_t, 4> tet{corner[t[0]], corner[t[1]], corner[t[2]], corner[t[3]]};
          if (signed_volume(mesh, tet) < 0) std::swap(tet[2], tet[3]);
          mesh.tets.push_back(tet);
        }
      }
  return mesh;
}

} // namespace blunt
