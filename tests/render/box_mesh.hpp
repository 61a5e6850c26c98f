// A box of tetrahedra for the renderer's tests: n x n x n cubes, each cut into six tetrahedra
// along its main diagonal (Kuhn), every element of part `part`, one element field at `value`.
#pragma once

#include "model/data/frame.hpp"

#include <string>

namespace blunt::testing {

struct BoxScene {
  FrameTopology topology;
  Frame frame;
};

// Appends a box [lo, hi] of part `part` to `scene`; its elements get `field` = value and
// "alive" = 1.
inline void add_box(BoxScene& scene, const Vec3& lo, const Vec3& hi, int n, int part, double value,
                    const std::string& field = "max_principal_strain") {
  FrameTopology& t = scene.topology;
  const index_t first = static_cast<index_t>(t.reference_positions.size());
  auto id = [&](int i, int j, int k) { return first + index_t((i * (n + 1) + j) * (n + 1) + k); };
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      for (int k = 0; k <= n; ++k) {
        const Vec3 s(double(i) / n, double(j) / n, double(k) / n);
        t.reference_positions.push_back(lo + s.cwiseProduct(hi - lo));
      }
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  const std::size_t before = t.tets.size();
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        for (const auto& p : perms) {
          int c[3] = {0, 0, 0};
          std::array<index_t, 4> tet;
          tet[0] = id(i, j, k);
          for (int step = 0; step < 3; ++step) {
            c[p[step]] = 1;
            tet[step + 1] = id(i + c[0], j + c[1], k + c[2]);
          }
          t.tets.push_back(tet);
          t.tet_part.push_back(part);
        }
  while (int(t.part_names.size()) <= part)
    t.part_names.push_back("part" + std::to_string(t.part_names.size()));
  scene.frame.positions = t.reference_positions;
  const std::size_t added = t.tets.size() - before;
  for (auto& [name, values] : scene.frame.element_fields)
    if (name != field && name != "alive") values.resize(t.tets.size(), 0.0);
  auto& v = scene.frame.element_fields[field];
  v.resize(before, 0.0);
  v.insert(v.end(), added, value);
  auto& alive = scene.frame.element_fields["alive"];
  alive.resize(before, 1.0);
  alive.insert(alive.end(), added, 1.0);
}

} // namespace blunt::testing
