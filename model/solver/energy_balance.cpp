#include "model/solver/energy_balance.hpp"

#include "model/solver/rigid_bodies.hpp"

#include <algorithm>
#include <cmath>

namespace blunt {

EnergyReport energy_report(const Model& model, const SolverState& s) {
  EnergyReport r;
  real internal_work = 0, gravity_work = 0;
  for (size_t n = 0; n < model.x0.size(); ++n) {
    internal_work += s.node_work[n];
    r.damping += s.node_damping_work[n];
    if (model.node_rigid_body[n] >= 0) continue;
    r.kinetic += 0.5 * s.mass[n] * s.v_full[n].squaredNorm();
    gravity_work += model.gravity_fraction(static_cast<index_t>(n)) * s.mass[n] *
                    model.gravity.dot(s.x[n] - model.x0[n]);
  }
  for (size_t b = 0; b < model.rigid_bodies.size(); ++b) {
    const RigidBody& body = model.rigid_bodies[b];
    r.kinetic += rigid_kinetic_energy(body, s.rigid[b]);
    gravity_work += body.mass * model.gravity.dot(s.rigid[b].center - body.center0);
  }
  real eroded_internal = 0;
  for (const BlockState& bs : s.blocks)
    for (size_t e = 0; e < bs.alive.size(); ++e) {
      r.dissipated += bs.dissipated[e];
      r.bulk_viscous += bs.bulk_viscous_work[e];
      eroded_internal += bs.eroded_energy[e];
    }
  for (const MembraneState& ms : s.membranes)
    for (const real e : ms.eroded_energy)
      eroded_internal += e;
  r.internal = internal_work - r.dissipated - r.bulk_viscous - eroded_internal;
  for (size_t i = 0; i < model.volumes.size() && i < s.volumes.size(); ++i) {
    const PressurisedVolume& v = model.volumes[i];
    const real dV = v.volume0 - s.volumes[i].volume; // U = p0 dV + K dV^2 / (2 V0)
    r.fluid += v.pressure0 * dV + 0.5 * v.bulk_modulus * dV * dV / v.volume0;
  }
  r.eroded = eroded_internal + s.energy.eroded_kinetic;
  r.external_work = gravity_work + s.energy.external_work;
  for (const PartSummary& p : model.summary.parts)
    r.added_mass += p.added_mass;
  r.eroded_mass = s.energy.eroded_mass;
  r.contact = s.contact.work;
  r.friction = s.contact.friction_work;
  return r;
}

// A model at rest (no load yet, nothing moving) has energies of rounding size, 1e-24 J on the
// paper torso before a blow arrives; their ratio is noise, not an unstable run. Below a
// picojoule nothing is measured.
constexpr real energy_scale_floor = 1e-12; // J

real energy_error(const EnergyReport& now, const EnergyReport& initial) {
  const real scale =
      std::max({std::abs(initial.total()), now.kinetic, std::abs(now.internal), std::abs(now.fluid),
                std::abs(now.internal - now.fluid), std::abs(now.external_work),
                now.dissipated + now.bulk_viscous + std::abs(now.contact), energy_scale_floor});
  return (now.total() - initial.total()) / scale;
}

} // namespace blunt
