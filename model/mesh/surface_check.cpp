#include "model/mesh/surface_check.hpp"

#include "model/core/error.hpp"

#include <algorithm>
#include <numeric>
#include <sstream>
#include <tuple>
#include <utility>

namespace blunt {
namespace {

constexpr real kDegenerateRelativeArea = 1e-12; // of the mean triangle area

struct DirectedEdge {
  index_t lo, hi;  // vertex indices, lo < hi
  bool forward;    // the triangle runs lo -> hi
  std::size_t tri; // triangle index
  bool operator<(const DirectedEdge& o) const {
    return std::tie(lo, hi, tri) < std::tie(o.lo, o.hi, o.tri);
  }
};

std::size_t find_root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i)
    i = parent[i] = parent[parent[i]];
  return i;
}

bool valid(const TriangleSurface& s, const std::array<index_t, 3>& t) {
  const auto n = static_cast<index_t>(s.vertices.size());
  return std::all_of(t.begin(), t.end(), [n](index_t v) { return v >= 0 && v < n; });
}

// Mean of the vertices: the origin for the volume sum, so that a surface far from the origin
// (a liver at z = 1.1 m in a body frame) loses no digits to cancellation.
Vec3 vertex_mean(const TriangleSurface& s) {
  Vec3 sum = Vec3::Zero();
  for (const Vec3& v : s.vertices)
    sum += v;
  return s.vertices.empty() ? sum : Vec3(sum / static_cast<real>(s.vertices.size()));
}

// Areas of the valid triangles (0 for an invalid one), and the degenerate ones counted.
void check_triangles(const TriangleSurface& s, SurfaceReport& r, std::vector<bool>& usable) {
  std::vector<real> area(s.triangles.size(), 0);
  const Vec3 origin = vertex_mean(s);
  std::size_t valid_count = 0;
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const auto& tri = s.triangles[t];
    if (!valid(s, tri)) {
      ++r.invalid_triangles;
      continue;
    }
    const Vec3 a = s.vertices[tri[0]] - origin, b = s.vertices[tri[1]] - origin,
               c = s.vertices[tri[2]] - origin;
    area[t] = 0.5 * (b - a).cross(c - a).norm();
    r.area += area[t];
    r.signed_volume += a.dot(b.cross(c)) / 6;
    ++valid_count;
  }
  const real mean = valid_count ? r.area / static_cast<real>(valid_count) : 0;
  usable.assign(s.triangles.size(), false);
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const auto& tri = s.triangles[t];
    if (!valid(s, tri)) continue;
    const bool repeated = tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2];
    usable[t] = !repeated; // its edges are real edges
    if (!repeated && area[t] >= kDegenerateRelativeArea * mean && area[t] > 0) continue;
    if (r.degenerate_triangles++ == 0) r.degenerate_at = s.vertices[tri[0]];
  }
}

// Edge uses: boundary, non-manifold and inconsistently oriented edges; components.
void check_edges(const TriangleSurface& s, const std::vector<bool>& usable, SurfaceReport& r) {
  std::vector<DirectedEdge> edges;
  edges.reserve(3 * s.triangles.size());
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    if (!usable[t]) continue;
    for (int k = 0; k < 3; ++k) {
      const index_t a = s.triangles[t][k], b = s.triangles[t][(k + 1) % 3];
      edges.push_back({std::min(a, b), std::max(a, b), a < b, t});
    }
  }
  std::sort(edges.begin(), edges.end());
  std::vector<std::size_t> parent(s.triangles.size());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i + 1;
    while (j < edges.size() && edges[j].lo == edges[i].lo && edges[j].hi == edges[i].hi)
      ++j;
    const Vec3& at = s.vertices[edges[i].lo];
    if (j - i == 1) {
      if (r.boundary_edges++ == 0) r.boundary_at = at;
    } else if (j - i > 2) {
      if (r.non_manifold_edges++ == 0) r.non_manifold_at = at;
    } else if (edges[i].forward == edges[i + 1].forward) {
      if (r.inconsistent_edges++ == 0) r.inconsistent_at = at;
    }
    for (std::size_t k = i + 1; k < j; ++k)
      parent[find_root(parent, edges[k].tri)] = find_root(parent, edges[i].tri);
    i = j;
  }
  for (std::size_t t = 0; t < s.triangles.size(); ++t)
    if (usable[t] && find_root(parent, t) == t) ++r.components;
}

std::string position(const std::optional<Vec3>& p) {
  std::ostringstream s;
  s.precision(6);
  s << " near (" << p->x() << ", " << p->y() << ", " << p->z() << ") m";
  return s.str();
}

std::string plural(std::size_t n, const std::string& word) {
  return std::to_string(n) + ' ' + word + (n == 1 ? "" : "s");
}

} // namespace

SurfaceReport check_surface(const TriangleSurface& surface) {
  SurfaceReport r;
  r.vertices = surface.vertices.size();
  r.triangles = surface.triangles.size();
  std::vector<bool> usable;
  check_triangles(surface, r, usable);
  check_edges(surface, usable, r);
  return r;
}

void require_closed_manifold(const TriangleSurface& surface, const std::string& file) {
  const SurfaceReport r = check_surface(surface);
  if (r.triangles == 0)
    throw InputError({file, 0, ""}, "the surface has no triangles",
                     "export the organ as a closed triangle surface");
  if (r.invalid_triangles > 0)
    throw InputError({file, 0, ""},
                     plural(r.invalid_triangles, "triangle") +
                         " refer to a vertex that does not exist",
                     "re-export the surface");
  if (r.closed_oriented() && r.signed_volume != 0) return;

  std::ostringstream what;
  what << "the surface (" << r.triangles << " triangles) is not a closed, consistently oriented "
       << "2-manifold:";
  const char* sep = " ";
  if (r.boundary_edges > 0) {
    what << sep << plural(r.boundary_edges, "open edge") << " (used by one triangle)"
         << position(r.boundary_at);
    sep = "; ";
  }
  if (r.non_manifold_edges > 0) {
    what << sep << plural(r.non_manifold_edges, "non-manifold edge")
         << " (used by more than two triangles)" << position(r.non_manifold_at);
    sep = "; ";
  }
  if (r.degenerate_triangles > 0) {
    what << sep << plural(r.degenerate_triangles, "degenerate triangle")
         << " (zero area or a repeated vertex)" << position(r.degenerate_at);
    sep = "; ";
  }
  if (r.inconsistent_edges > 0) {
    what << sep << plural(r.inconsistent_edges, "inconsistently oriented edge")
         << " (two triangles run through it the same way)" << position(r.inconsistent_at);
    sep = "; ";
  }
  if (r.closed_oriented()) what << sep << "it encloses no volume";
  std::string fix = "close the surface in MeshLab/Blender (fill holes, remove duplicate and "
                    "zero-area faces, merge close vertices), or use the -welded variant of a "
                    "BodyParts3D organ";
  if (r.boundary_edges == 0 && r.non_manifold_edges == 0 && r.degenerate_triangles == 0)
    fix = r.inconsistent_edges > 0 ? "re-orient the faces coherently (MeshLab: Filters > Normals > "
                                     "Re-Orient all faces coherently)"
                                   : "check that the file holds the organ and not a flat sheet";
  throw InputError({file, 0, ""}, what.str(), fix);
}

bool orient_outward(TriangleSurface& surface) {
  const SurfaceReport r = check_surface(surface);
  if (r.invalid_triangles > 0 || r.inconsistent_edges > 0 || r.signed_volume >= 0) return false;
  for (auto& t : surface.triangles)
    std::swap(t[1], t[2]);
  return true;
}

} // namespace blunt
