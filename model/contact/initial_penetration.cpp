#include "model/contact/initial_penetration.hpp"

#include "model/contact/closest_point.hpp"
#include "model/elements/tet4.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace blunt {

std::vector<Penetration> find_penetrations(const ContactSurface& slave,
                                           const ContactSurface& master, const std::vector<Vec3>& x,
                                           real min_depth) {
  std::vector<Penetration> out;
  if (slave.nodes.empty() || master.tets.empty()) return out;
  // Bounding boxes of the master tets, sorted by their lower x, swept against the nodes.
  struct Box {
    real lo_x;
    Vec3 lo, hi;
    index_t tet;
  };
  std::vector<Box> boxes;
  boxes.reserve(master.tets.size());
  real longest = 0;
  for (size_t t = 0; t < master.tets.size(); ++t) {
    const auto& e = master.tets[t];
    Vec3 lo = x[e[0]], hi = lo;
    for (int k = 1; k < 4; ++k) {
      lo = lo.cwiseMin(x[e[k]]);
      hi = hi.cwiseMax(x[e[k]]);
    }
    longest = std::max(longest, hi.x() - lo.x());
    boxes.push_back({lo.x(), lo, hi, static_cast<index_t>(t)});
  }
  std::sort(boxes.begin(), boxes.end(), [](const Box& a, const Box& b) {
    return a.lo_x < b.lo_x || (a.lo_x == b.lo_x && a.tet < b.tet);
  });
  for (const index_t n : slave.nodes) {
    const Vec3& p = x[n];
    auto it = std::lower_bound(boxes.begin(), boxes.end(), p.x() - longest,
                               [](const Box& b, real v) { return b.lo_x < v; });
    bool inside = false;
    for (; it != boxes.end() && it->lo_x <= p.x() && !inside; ++it) {
      if ((p.array() < it->lo.array()).any() || (p.array() > it->hi.array()).any()) continue;
      const auto& e = master.tets[it->tet];
      if (std::find(e.begin(), e.end(), n) != e.end()) continue;
      const std::array<Vec3, 4> X{x[e[0]], x[e[1]], x[e[2]], x[e[3]]};
      const real v = tet4::signed_volume(X[0], X[1], X[2], X[3]);
      // Barycentric coordinates as sub-volume ratios; inside or on a face when none is below
      // -1e-9 (the depth test below drops the nodes that only touch master's surface).
      const real l0 = tet4::signed_volume(p, X[1], X[2], X[3]) / v;
      const real l1 = tet4::signed_volume(X[0], p, X[2], X[3]) / v;
      const real l2 = tet4::signed_volume(X[0], X[1], p, X[3]) / v;
      const real l3 = 1 - l0 - l1 - l2;
      inside = std::min({l0, l1, l2, l3}) > -1e-9;
    }
    if (!inside) continue;
    Penetration pen;
    pen.node = n;
    pen.depth = std::numeric_limits<real>::infinity();
    for (const auto& f : master.faces) {
      if (f[0] == n || f[1] == n || f[2] == n) continue;
      const Vec3 q = closest_point_on_triangle(p, x[f[0]], x[f[1]], x[f[2]]);
      const real d = (q - p).norm();
      if (d < pen.depth) {
        pen.depth = d;
        pen.push = q - p;
      }
    }
    if (std::isfinite(pen.depth) && pen.depth > min_depth) out.push_back(pen);
  }
  return out;
}

} // namespace blunt
