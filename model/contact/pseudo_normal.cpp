#include "model/contact/pseudo_normal.hpp"

#include "model/contact/closest_point.hpp"

#include <algorithm>
#include <cmath>

namespace blunt {

namespace {

// A barycentric coordinate this small puts the closest point on the opposite edge.
constexpr real on_edge = 1e-9;

Vec3 unit_normal(const ContactSurface& s, index_t f, const std::vector<Vec3>& x) {
  const auto& n = s.faces[f];
  const Vec3 v = (x[n[1]] - x[n[0]]).cross(x[n[2]] - x[n[0]]);
  const real length = v.norm();
  return length > 0 ? Vec3(v / length) : Vec3::Zero();
}

// The angle of face f at its corner a.
real corner_angle(const ContactSurface& s, index_t f, int a, const std::vector<Vec3>& x) {
  const auto& n = s.faces[f];
  const Vec3 e1 = x[n[(a + 1) % 3]] - x[n[a]], e2 = x[n[(a + 2) % 3]] - x[n[a]];
  return std::atan2(e1.cross(e2).norm(), e1.dot(e2));
}

} // namespace

SurfacePoint closest_surface_point(const Vec3& p, index_t face, const ContactSurface& surface,
                                   const std::vector<Vec3>& x) {
  const auto& n = surface.faces[face];
  SurfacePoint sp;
  sp.point = closest_point_on_triangle(p, x[n[0]], x[n[1]], x[n[2]]);
  sp.weights = clipped_weights(project_onto_triangle(sp.point, x[n[0]], x[n[1]], x[n[2]]).weights);
  int zeros = 0, vertex = 0, opposite = 0;
  for (int a = 0; a < 3; ++a) {
    if (sp.weights[a] <= on_edge) {
      ++zeros;
      opposite = a;
    } else {
      vertex = a;
    }
  }
  const auto& slots = surface.face_slots[face];
  if (zeros == 0) {
    sp.pseudo_normal = unit_normal(surface, face, x);
  } else if (zeros == 1) { // on the edge opposite corner `opposite`: the faces that share it
    const index_t a = slots[(opposite + 1) % 3], b = slots[(opposite + 2) % 3];
    for (index_t i = surface.fan_offsets[a]; i < surface.fan_offsets[a + 1]; ++i) {
      const auto& other = surface.face_slots[surface.fan_faces[i]];
      if (std::find(other.begin(), other.end(), b) != other.end())
        sp.pseudo_normal += unit_normal(surface, surface.fan_faces[i], x);
    }
  } else { // on corner `vertex`: every face around it, by its angle there
    const index_t k = slots[vertex];
    for (index_t i = surface.fan_offsets[k]; i < surface.fan_offsets[k + 1]; ++i) {
      const index_t f = surface.fan_faces[i];
      const auto& fs = surface.face_slots[f];
      const int corner = static_cast<int>(std::find(fs.begin(), fs.end(), k) - fs.begin());
      sp.pseudo_normal += corner_angle(surface, f, corner, x) * unit_normal(surface, f, x);
    }
  }
  return sp;
}

} // namespace blunt
