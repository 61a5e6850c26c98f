#include "model/solver/surface_forces.hpp"

#include <algorithm>
#include <cmath>

namespace blunt {

namespace {

// The enclosed volume V = sum_faces x_a . (x_b x x_c) / 6 and its exact gradient, dV/dx_a =
// sum over the faces of a of (x_b x x_c) / 6 (a, b, c cyclic); the fluid's force on node a is
// p dV/dx_a = -dU/dx_a with U = -int p dV, so the pressure is conservative and its work goes
// into the nodes' internal work with the element forces (docs/effects.md).
real volume_forces(const PressurisedVolume& v, const SolverState& s, VolumeState& vs,
                   std::vector<Vec3>& corner) {
  vs.gradient.assign(v.nodes.size(), Vec3::Zero());
  real six_volume = 0;
  for (const auto& f : v.faces)
    six_volume += s.x[v.nodes[f[0]]].dot(s.x[v.nodes[f[1]]].cross(s.x[v.nodes[f[2]]]));
  vs.volume = six_volume / 6;
  vs.pressure = v.pressure0 + v.bulk_modulus * (v.volume0 - vs.volume) / v.volume0;
  for (size_t i = 0; i < v.faces.size(); ++i) {
    const auto& f = v.faces[i];
    const Vec3 &a = s.x[v.nodes[f[0]]], &b = s.x[v.nodes[f[1]]], &c = s.x[v.nodes[f[2]]];
    const std::array<Vec3, 3> g{b.cross(c) / 6, c.cross(a) / 6, a.cross(b) / 6};
    Vec3* slot = &corner[static_cast<size_t>(v.first_corner) + 3 * i];
    for (int k = 0; k < 3; ++k) {
      slot[k] = vs.pressure * g[k];
      vs.gradient[f[k]] += g[k];
    }
  }
  // U'' = (K / V0) g g^T (+ p d2V/dx2, left out): its largest eigenvalue over the lumped masses
  // is (K / V0) sum_a |g_a|^2 / m_a.
  real omega2 = 0;
  for (size_t a = 0; a < v.nodes.size(); ++a) {
    const real mass = s.mass[v.nodes[a]];
    if (mass > 0) omega2 += vs.gradient[a].squaredNorm() / mass;
  }
  return v.bulk_modulus / v.volume0 * omega2;
}

// The capsule's triangles; the highest frequency is bounded by the largest stiffness row over
// the node's lumped mass (Gershgorin).
real membrane_forces(const MembraneSet& ms, SolverState& s, MembraneState& st,
                     std::vector<Vec3>& corner) {
  st.stiffness.assign(ms.nodes.size(), 0);
  st.stored_energy = 0;
  for (size_t i = 0; i < ms.tris.size(); ++i) {
    Vec3* slot = &corner[static_cast<size_t>(ms.first_corner) + 3 * i];
    if (!st.alive[i]) {
      slot[0] = slot[1] = slot[2] = Vec3::Zero();
      continue;
    }
    const auto& t = ms.tris[i];
    const std::array<Vec3, 3> x{s.x[ms.nodes[t[0]]], s.x[ms.nodes[t[1]]], s.x[ms.nodes[t[2]]]};
    const membrane::Response r =
        membrane::neo_hookean(x, ms.reference[i], ms.shear_modulus, ms.thickness);
    if (r.max_strain >= ms.failure_strain) { // erosion: stress, mass and energy leave at once
      st.alive[i] = 0;
      st.eroded_energy[i] = r.energy;
      ++st.eroded;
      const real dm = ms.density * ms.thickness * ms.reference[i].area / 3;
      for (const index_t local : t) {
        const index_t n = ms.nodes[local];
        const real removed = std::min(dm, s.mass[n]);
        s.mass[n] -= removed;
        s.energy.eroded_kinetic += 0.5 * removed * s.v[n].squaredNorm();
      }
      s.energy.eroded_mass += 3 * dm;
      slot[0] = slot[1] = slot[2] = Vec3::Zero();
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      slot[k] = r.force[k];
      st.stiffness[t[k]] += r.stiffness[k];
    }
    st.stored_energy += r.energy;
  }
  real omega2 = 0;
  for (size_t a = 0; a < ms.nodes.size(); ++a) {
    const real mass = s.mass[ms.nodes[a]];
    if (mass > 0) omega2 = std::max(omega2, st.stiffness[a] / mass);
  }
  return omega2;
}

} // namespace

void initial_surface_states(const Model& m, SolverState& s) {
  s.volumes.assign(m.volumes.size(), VolumeState{});
  for (size_t i = 0; i < m.volumes.size(); ++i) {
    s.volumes[i].volume = m.volumes[i].volume0;
    s.volumes[i].pressure = m.volumes[i].pressure0;
  }
  s.membranes.assign(m.membranes.size(), MembraneState{});
  for (size_t i = 0; i < m.membranes.size(); ++i) {
    s.membranes[i].alive.assign(m.membranes[i].tris.size(), 1);
    s.membranes[i].eroded_energy.assign(m.membranes[i].tris.size(), 0);
  }
}

real compute_surface_forces(const Model& m, SolverState& s) {
  // omega^2 of a sum of stiffnesses is at most the sum of their omega^2 (Weyl).
  real omega2 = 0;
  for (size_t i = 0; i < m.volumes.size(); ++i)
    omega2 += volume_forces(m.volumes[i], s, s.volumes[i], s.corner_force);
  for (size_t i = 0; i < m.membranes.size(); ++i)
    omega2 += membrane_forces(m.membranes[i], s, s.membranes[i], s.corner_force);
  return omega2;
}

real combined_stable_dt(real element_dt, real omega2) {
  if (omega2 <= 0) return element_dt;
  const real inv2 = std::isfinite(element_dt) ? 1 / (element_dt * element_dt) : 0;
  return 1 / std::sqrt(inv2 + 0.25 * omega2);
}

} // namespace blunt
