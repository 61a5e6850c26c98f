#include "model/build/surface_effects.hpp"

#include "model/contact/contact_surface.hpp"

#include <algorithm>
#include <cmath>

namespace blunt {

namespace {

struct Boundary {
  std::vector<index_t> nodes;                // global, ascending
  std::vector<std::array<index_t, 3>> faces; // indices into nodes, outward
};

// The faces of the part's tetrahedra that no other of its tetrahedra shares, oriented outward
// (the contact surface's extraction), renumbered onto the boundary's own nodes.
Boundary part_boundary(const std::vector<std::array<index_t, 4>>& tets) {
  ContactSurface s;
  s.tets = tets;
  extract_boundary(s, {});
  Boundary b;
  b.nodes = s.nodes;
  for (const auto& f : s.faces) {
    std::array<index_t, 3> local{};
    for (int k = 0; k < 3; ++k)
      local[k] = static_cast<index_t>(std::lower_bound(b.nodes.begin(), b.nodes.end(), f[k]) -
                                      b.nodes.begin());
    b.faces.push_back(local);
  }
  return b;
}

int deformable_part(const Case& c, const PartIndex& parts, const Model& m, const std::string& name,
                    const InputLocation& where, const char* section) {
  const auto it = parts.find(name);
  if (it == parts.end())
    throw InputError(where,
                     std::string(section) + " names part '" + name + "', which is not defined",
                     "name a [[part]] of the case");
  if (m.parts[it->second].rigid_body >= 0 ||
      m.materials[m.parts[it->second].material].law_name == "rigid")
    throw InputError(where, std::string(section) + " on rigid part '" + name + "'",
                     "put it on a deformable part (a rigid body neither deforms nor holds fluid)");
  (void)c;
  return it->second;
}

} // namespace

void build_surface_effects(const Case& c, const PartIndex& parts, const Assembly& a, Model& m) {
  index_t corner = m.corner_count;
  for (const PerfusionCase& pc : c.perfusions) {
    if (pc.pressure == 0 && pc.bulk_modulus == 0) continue; // loads nothing
    PressurisedVolume v;
    v.name = pc.name;
    v.part = deformable_part(c, parts, m, pc.part, pc.where, "perfusion");
    const Boundary b = part_boundary(a.part_tets[v.part]);
    v.nodes = b.nodes;
    v.faces = b.faces;
    real six_volume = 0;
    for (const auto& f : v.faces)
      six_volume += m.x0[v.nodes[f[0]]].dot(m.x0[v.nodes[f[1]]].cross(m.x0[v.nodes[f[2]]]));
    v.volume0 = six_volume / 6;
    if (!(v.volume0 > 0))
      throw InputError(pc.where, "part '" + pc.part + "' encloses no volume",
                       "put the perfusion on a closed solid part");
    v.pressure0 = pc.pressure;
    v.bulk_modulus = pc.bulk_modulus;
    v.first_corner = corner;
    corner += 3 * static_cast<index_t>(v.faces.size());
    m.volumes.push_back(std::move(v));
  }
  for (const CapsuleCase& cc : c.capsules) {
    if (cc.thickness == 0) continue; // no capsule
    MembraneSet ms;
    ms.name = cc.name;
    ms.part = deformable_part(c, parts, m, cc.part, cc.where, "capsule");
    const Boundary b = part_boundary(a.part_tets[ms.part]);
    ms.nodes = b.nodes;
    ms.tris = b.faces;
    ms.thickness = cc.thickness;
    ms.shear_modulus = cc.E / 3;
    ms.density = cc.density;
    if (cc.failure_strain) ms.failure_strain = *cc.failure_strain;
    for (const auto& t : ms.tris) {
      const membrane::Reference r =
          membrane::reference(m.x0[ms.nodes[t[0]]], m.x0[ms.nodes[t[1]]], m.x0[ms.nodes[t[2]]]);
      if (!(r.area > 0))
        throw InputError(cc.where, "part '" + cc.part + "' has a degenerate boundary face",
                         "re-mesh the part");
      const real dm = cc.density * cc.thickness * r.area / 3;
      for (const index_t local : t)
        m.mass[ms.nodes[local]] += dm;
      m.summary.parts[ms.part].mass += 3 * dm;
      m.summary.mass += 3 * dm;
      ms.reference.push_back(r);
    }
    ms.first_corner = corner;
    corner += 3 * static_cast<index_t>(ms.tris.size());
    m.membranes.push_back(std::move(ms));
  }
  m.corner_count = corner;
}

} // namespace blunt
