#include "render/section.hpp"

#include <algorithm>
#include <cmath>

namespace blunt {

TriangleBatch section_triangles(const FrameTopology& topology, const Frame& frame,
                                const std::vector<real>& values, bool per_node,
                                std::span<const real> alive, const std::vector<bool>& shown,
                                const SectionPlane& plane, const ColorScale& scale) {
  TriangleBatch batch;
  const Vec3 n = plane.normal.normalized();
  // An in-plane frame to order the polygon's corners by angle.
  const Vec3 a = (std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(n).normalized();
  const Vec3 b = n.cross(a);
  for (std::size_t e = 0; e < topology.tets.size(); ++e) {
    const int part = topology.tet_part[e];
    if (!shown.empty() && (part >= int(shown.size()) || !shown[part])) continue;
    if (!alive.empty() && !(alive[e] >= 0.5)) continue;
    const auto& tet = topology.tets[e];
    double d[4];
    for (int k = 0; k < 4; ++k)
      d[k] = (frame.positions[tet[k]] - plane.point).dot(n);
    struct Corner {
      Vec3 x;
      double value;
      double angle;
    };
    std::vector<Corner> corners;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        if ((d[i] < 0) == (d[j] < 0)) continue;
        const double s = d[i] / (d[i] - d[j]);
        const Vec3 x =
            frame.positions[tet[i]] + s * (frame.positions[tet[j]] - frame.positions[tet[i]]);
        const double v =
            per_node ? values[tet[i]] + s * (values[tet[j]] - values[tet[i]]) : values[e];
        corners.push_back({x, v, 0});
      }
    if (corners.size() < 3) continue;
    Vec3 c = Vec3::Zero();
    for (const Corner& k : corners)
      c += k.x / double(corners.size());
    for (Corner& k : corners)
      k.angle = std::atan2((k.x - c).dot(b), (k.x - c).dot(a));
    std::sort(corners.begin(), corners.end(),
              [](const Corner& p, const Corner& q) { return p.angle < q.angle; });
    for (std::size_t k = 1; k + 1 < corners.size(); ++k)
      for (const Corner* q : {&corners[0], &corners[k], &corners[k + 1]}) {
        batch.corners.push_back(q->x);
        const Rgb col = scale.colour(q->value);
        batch.colours.push_back({col.r, col.g, col.b, 255});
      }
  }
  return batch;
}

} // namespace blunt
