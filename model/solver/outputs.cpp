#include "model/solver/outputs.hpp"

#include "model/elements/tet4.hpp"
#include "model/solver/rigid_bodies.hpp"

#include <cmath>

namespace blunt {

namespace {

Vec3 full_step_velocity(const Model& m, const SolverState& s, index_t n) {
  const int rb = m.node_rigid_body[n];
  if (rb < 0) return s.v_full[n];
  const RigidBodyState& rs = s.rigid[rb];
  return rs.velocity_full_step + rs.angular_velocity_full_step.cross(s.x[n] - rs.center);
}

void append_vec(std::vector<std::string>& cols, const std::string& prefix) {
  for (const char* d : {"x", "y", "z"})
    cols.push_back(prefix + d);
}

} // namespace

std::vector<std::string> history_columns(const Model& model) {
  std::vector<std::string> cols{"time",
                                "dt",
                                "kinetic_energy",
                                "internal_energy",
                                "dissipated_work",
                                "bulk_viscous_work",
                                "eroded_energy",
                                "external_work",
                                "contact_energy",
                                "friction_work",
                                "damping_work",
                                "added_mass",
                                "eroded_mass",
                                "energy_error"};
  for (const HistoryChannel& h : model.histories) {
    switch (h.kind) {
    case HistoryChannel::Kind::node:
      append_vec(cols, h.name + ".u");
      append_vec(cols, h.name + ".v");
      break;
    case HistoryChannel::Kind::part:
      cols.push_back(h.name + ".kinetic_energy");
      append_vec(cols, h.name + ".u"); // the displacement of its centre of mass
      append_vec(cols, h.name + ".v");
      append_vec(cols, h.name + ".f");
      break;
    case HistoryChannel::Kind::boundary:
      append_vec(cols, h.name + ".f");
      break;
    }
  }
  // Per contact pair (as LS-DYNA rcforc): the resultant contact force on the first part, the
  // deepest penetration, the number of slave nodes in contact and of those released past a
  // face's depth limit (passed through).
  for (const ContactPair& pair : model.contacts) {
    append_vec(cols, pair.name + ".f");
    cols.push_back(pair.name + ".penetration");
    cols.push_back(pair.name + ".nodes");
    cols.push_back(pair.name + ".released");
  }
  // Per perfusion volume its pressure and enclosed volume; per capsule its eroded triangles.
  for (const PressurisedVolume& v : model.volumes) {
    cols.push_back(v.name + ".pressure");
    cols.push_back(v.name + ".volume");
  }
  for (const MembraneSet& ms : model.membranes) {
    cols.push_back(ms.name + ".energy");
    cols.push_back(ms.name + ".eroded");
  }
  // Per rigid body with a stop, the stop's reaction on it (zero until the stop is reached).
  for (const RigidBody& body : model.rigid_bodies)
    if (body.stop) append_vec(cols, body.name + ".stop_f");
  // A [rib_bending] test: the anterior pot's travel towards the posterior one, and the force the
  // specimen puts on the held posterior pot along that line (positive pushing it away).
  if (model.rib_bending) {
    cols.push_back("rib_bending.displacement");
    cols.push_back("rib_bending.force");
  }
  return cols;
}

void ContactImpulse::add(const SolverState& s, real weight) {
  impulse_.resize(s.contact.pairs.size(), Vec3::Zero());
  for (size_t p = 0; p < s.contact.pairs.size(); ++p)
    impulse_[p] += weight * s.contact.pairs[p].force_on_a;
  time_ += weight;
}

std::vector<Vec3> ContactImpulse::take(const SolverState& s) {
  std::vector<Vec3> mean;
  for (size_t p = 0; p < s.contact.pairs.size(); ++p)
    mean.push_back(time_ > 0 && p < impulse_.size() ? Vec3(impulse_[p] / time_)
                                                    : s.contact.pairs[p].force_on_a);
  impulse_.assign(s.contact.pairs.size(), Vec3::Zero());
  time_ = 0;
  return mean;
}

std::vector<real> history_row(const Model& model, const SolverState& s, real dt,
                              const EnergyReport& e, real energy_error,
                              std::span<const Vec3> contact_force) {
  std::vector<real> row{s.time,         dt,           e.kinetic,       e.internal,  e.dissipated,
                        e.bulk_viscous, e.eroded,     e.external_work, e.contact,   e.friction,
                        e.damping,      e.added_mass, e.eroded_mass,   energy_error};
  const auto push = [&](const Vec3& v) { row.insert(row.end(), {v.x(), v.y(), v.z()}); };
  for (const HistoryChannel& h : model.histories) {
    switch (h.kind) {
    case HistoryChannel::Kind::node:
      push(s.x[h.node] - model.x0[h.node]);
      push(full_step_velocity(model, s, h.node));
      break;
    case HistoryChannel::Kind::part: {
      const Part& part = model.parts[h.part];
      real ke = 0, m = 0;
      Vec3 mu = Vec3::Zero(), p = Vec3::Zero(), f = Vec3::Zero(); // mu: sum of m u
      if (part.rigid_body >= 0) {
        const RigidBody& body = model.rigid_bodies[part.rigid_body];
        const RigidBodyState& rs = s.rigid[part.rigid_body];
        ke = rigid_kinetic_energy(body, rs);
        m = body.mass;
        mu = body.mass * (rs.center - body.center0);
        p = body.mass * rs.velocity_full_step;
        f = rs.force;
      } else {
        for (size_t b = 0; b < model.blocks.size(); ++b) {
          if (model.blocks[b].part != h.part) continue;
          for (const index_t n : model.blocks[b].local_to_global) {
            const Vec3 v = full_step_velocity(model, s, n);
            ke += 0.5 * s.mass[n] * v.squaredNorm();
            m += s.mass[n];
            mu += s.mass[n] * (s.x[n] - model.x0[n]);
            p += s.mass[n] * v;
            f += s.f_int[n];
          }
        }
      }
      row.push_back(ke);
      push(m > 0 ? Vec3(mu / m) : Vec3::Zero());
      push(m > 0 ? Vec3(p / m) : Vec3::Zero());
      push(f);
      break;
    }
    case HistoryChannel::Kind::boundary: {
      Vec3 f = Vec3::Zero();
      for (const index_t n : model.constraints[h.constraint].nodes)
        f += s.reaction[n];
      push(f);
      break;
    }
    }
  }
  for (size_t p = 0; p < s.contact.pairs.size(); ++p) {
    const ContactPairState& pair = s.contact.pairs[p];
    push(p < contact_force.size() ? contact_force[p] : pair.force_on_a);
    row.push_back(pair.max_penetration);
    row.push_back(static_cast<real>(pair.active_nodes));
    row.push_back(static_cast<real>(pair.released_nodes));
  }
  for (const VolumeState& v : s.volumes)
    row.insert(row.end(), {v.pressure, v.volume});
  for (const MembraneState& ms : s.membranes)
    row.insert(row.end(), {ms.stored_energy, static_cast<real>(ms.eroded)});
  for (size_t b = 0; b < model.rigid_bodies.size(); ++b)
    if (model.rigid_bodies[b].stop) push(s.rigid[b].stop_force);
  if (const std::optional<RibBendingRig>& rig = model.rib_bending) {
    const RigidBody& anterior = model.rigid_bodies[rig->anterior];
    row.push_back((s.rigid[rig->anterior].center - anterior.center0).dot(rig->direction));
    row.push_back(-s.rigid[rig->posterior].support_force.dot(rig->direction));
  }
  return row;
}

// Whether any element of the model can erode: a material with a failure criterion, or crushed
// elements eroded by [run] step_collapse.
static bool can_erode(const Model& model) {
  if (model.run.step_collapse == RunCase::StepCollapse::erode) return true;
  for (const TetBlock& block : model.blocks)
    if (model.materials[block.material].failure.active()) return true;
  return false;
}

Frame capture_frame(const Model& model, const SolverState& s) {
  Frame fr;
  fr.time = s.time;
  fr.positions = s.x;
  fr.velocities.resize(s.x.size());
  for (size_t n = 0; n < s.x.size(); ++n)
    fr.velocities[n] = full_step_velocity(model, s, static_cast<index_t>(n));
  const size_t tets = model.topology.tets.size();
  fr.deformation_gradients.assign(tets, Mat3::Identity());
  auto& von_mises = fr.element_fields["von_mises"];
  auto& pressure = fr.element_fields["pressure"];
  auto& plastic = fr.element_fields["plastic_strain"];
  auto& alive = fr.element_fields["alive"];
  auto& stress = fr.element_tensors["cauchy_stress"];
  von_mises.assign(tets, 0);
  pressure.assign(tets, 0);
  plastic.assign(tets, 0);
  alive.assign(tets, 1);
  stress.assign(tets, {0, 0, 0, 0, 0, 0});
  // The exact time each element eroded (frames may be far apart; a fracture's time must not
  // be the next frame's), written by every run in which an element can erode.
  std::vector<real>* erosion_time = nullptr;
  if (can_erode(model)) {
    erosion_time = &fr.element_fields["erosion_time"];
    erosion_time->assign(tets, -1);
  }
  for (size_t b = 0; b < model.blocks.size(); ++b) {
    const BlockState& bs = s.blocks[b];
    const index_t offset = model.block_tet_offset[b];
    for (index_t e = 0; e < model.blocks[b].size(); ++e) {
      const size_t t = static_cast<size_t>(offset + e);
      if (!bs.alive[e]) {
        alive[t] = 0;
        if (erosion_time) (*erosion_time)[t] = bs.erosion_time[e];
        continue;
      }
      const TetBlock& block = model.blocks[b];
      const auto& n = block.nodes[e];
      fr.deformation_gradients[t] =
          tet4::nodal_gradient({s.x[n[0]], s.x[n[1]], s.x[n[2]], s.x[n[3]]}, block.grad_N0[e]);
      const auto& c = bs.cauchy[e];
      stress[t] = c;
      const real p = (c[0] + c[1] + c[2]) / 3;
      pressure[t] = -p; // positive in compression, as tissue pressure is reported
      const real sxx = c[0] - p, syy = c[1] - p, szz = c[2] - p;
      von_mises[t] = std::sqrt(1.5 * (sxx * sxx + syy * syy + szz * szz) +
                               3 * (c[3] * c[3] + c[4] * c[4] + c[5] * c[5]));
      plastic[t] = bs.plastic_strain[e];
    }
  }
  for (const auto& [part, tet_ids] : model.rigid_tets) {
    const Mat3& R = s.rigid[model.parts[part].rigid_body].rotation;
    for (const index_t t : tet_ids)
      fr.deformation_gradients[t] = R;
  }
  return fr;
}

} // namespace blunt
