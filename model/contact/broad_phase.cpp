#include "model/contact/broad_phase.hpp"

#include "model/contact/closest_point.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>

namespace blunt {

namespace {

struct Grid {
  Vec3 origin = Vec3::Zero();
  real cell = 1;
  std::array<std::int64_t, 3> count{1, 1, 1};

  std::array<std::int64_t, 3> cell_of(const Vec3& p) const {
    std::array<std::int64_t, 3> c;
    for (int d = 0; d < 3; ++d)
      c[d] = std::clamp<std::int64_t>(
          static_cast<std::int64_t>(std::floor((p[d] - origin[d]) / cell)), 0, count[d] - 1);
    return c;
  }
  std::int64_t key(const std::array<std::int64_t, 3>& c) const {
    return c[0] + count[0] * (c[1] + count[1] * c[2]);
  }
};

} // namespace

CandidateLists find_candidates(const ContactSurface& slave, const ContactSurface& master,
                               const std::vector<Vec3>& x, real margin) {
  CandidateLists out;
  const size_t ns = slave.nodes.size();
  out.offsets.assign(ns + 1, 0);
  if (ns == 0 || master.faces.empty()) return out;

  // Grid over the slave nodes, with cells about the size of a master face (at most 128 a side).
  Vec3 lo = x[slave.nodes[0]], hi = lo;
  for (const index_t n : slave.nodes) {
    lo = lo.cwiseMin(x[n]);
    hi = hi.cwiseMax(x[n]);
  }
  real mean_face = 0;
  for (const real s : master.face_size)
    mean_face += s;
  mean_face /= static_cast<real>(master.faces.size());
  Grid grid;
  grid.origin = lo;
  grid.cell = std::max({mean_face, margin, 1e-6 * (hi - lo).maxCoeff(), 1e-12});
  for (int d = 0; d < 3; ++d) {
    while ((hi[d] - lo[d]) / grid.cell > 128)
      grid.cell *= 2;
  }
  for (int d = 0; d < 3; ++d)
    grid.count[d] = static_cast<std::int64_t>(std::floor((hi[d] - lo[d]) / grid.cell)) + 1;

  std::vector<std::pair<std::int64_t, index_t>> by_cell(ns); // (cell key, slave slot)
  for (size_t k = 0; k < ns; ++k)
    by_cell[k] = {grid.key(grid.cell_of(x[slave.nodes[k]])), static_cast<index_t>(k)};
  std::sort(by_cell.begin(), by_cell.end());

  std::vector<std::pair<index_t, index_t>> pairs; // (slave slot, face)
  for (size_t f = 0; f < master.faces.size(); ++f) {
    const auto& face = master.faces[f];
    Vec3 flo = x[face[0]], fhi = flo;
    for (int k = 1; k < 3; ++k) {
      flo = flo.cwiseMin(x[face[k]]);
      fhi = fhi.cwiseMax(x[face[k]]);
    }
    const real grow = margin + master.face_depth_limit[f];
    flo.array() -= grow;
    fhi.array() += grow;
    if ((flo.array() > hi.array()).any() || (fhi.array() < lo.array()).any()) continue;
    const auto c0 = grid.cell_of(flo), c1 = grid.cell_of(fhi);
    for (std::int64_t cz = c0[2]; cz <= c1[2]; ++cz)
      for (std::int64_t cy = c0[1]; cy <= c1[1]; ++cy)
        for (std::int64_t cx = c0[0]; cx <= c1[0]; ++cx) {
          const std::int64_t key = grid.key({cx, cy, cz});
          auto it = std::lower_bound(by_cell.begin(), by_cell.end(),
                                     std::pair<std::int64_t, index_t>{key, -1});
          for (; it != by_cell.end() && it->first == key; ++it) {
            const Vec3& p = x[slave.nodes[it->second]];
            if ((p.array() >= flo.array()).all() && (p.array() <= fhi.array()).all())
              pairs.emplace_back(it->second, static_cast<index_t>(f));
          }
        }
  }
  std::sort(pairs.begin(), pairs.end());
  out.faces.reserve(pairs.size());
  for (const auto& [slot, face] : pairs) {
    ++out.offsets[slot + 1];
    out.faces.push_back(face);
  }
  for (size_t k = 0; k < ns; ++k)
    out.offsets[k + 1] += out.offsets[k];
  return out;
}

CandidateLists faces_near_nearest(const CandidateLists& candidates,
                                  const std::vector<index_t>& slots, const ContactSurface& slave,
                                  const ContactSurface& master, const std::vector<Vec3>& x,
                                  real extra) {
  CandidateLists kept;
  kept.offsets.reserve(slots.size() + 1); // offsets starts at {0}
  std::vector<real> distance;
  for (const index_t k : slots) {
    const index_t node = slave.nodes[k];
    const Vec3& p = x[node];
    const bool listed = k + 1 < static_cast<index_t>(candidates.offsets.size());
    const index_t first = listed ? candidates.offsets[k] : 0;
    const index_t last = listed ? candidates.offsets[k + 1] : 0;
    distance.assign(last - first, std::numeric_limits<real>::infinity());
    real nearest = std::numeric_limits<real>::infinity();
    for (index_t c = first; c < last; ++c) {
      const auto& face = master.faces[candidates.faces[c]];
      if (face[0] == node || face[1] == node || face[2] == node) continue;
      distance[c - first] =
          (closest_point_on_triangle(p, x[face[0]], x[face[1]], x[face[2]]) - p).norm();
      nearest = std::min(nearest, distance[c - first]);
    }
    // The factor covers nearest_face's tie tolerance (1e-9 relative) and rounding.
    const real reach = (nearest + extra) * (1 + 1e-6);
    for (index_t c = first; c < last; ++c)
      if (distance[c - first] <= reach) kept.faces.push_back(candidates.faces[c]);
    kept.offsets.push_back(static_cast<index_t>(kept.faces.size()));
  }
  return kept;
}

void keep_possible_nearest(CandidateLists& candidates, const ContactSurface& slave,
                           const ContactSurface& master, const std::vector<Vec3>& x, real margin) {
  std::vector<index_t> every(slave.nodes.size());
  std::iota(every.begin(), every.end(), 0);
  // A face farther than the nearest by more than twice the margin stays farther.
  candidates = faces_near_nearest(candidates, every, slave, master, x, 2 * margin);
}

} // namespace blunt
