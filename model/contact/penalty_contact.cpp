#include "model/contact/penalty_contact.hpp"

#include "model/contact/broad_phase.hpp"
#include "model/contact/closest_point.hpp"
#include "model/contact/contact_surface.hpp"
#include "model/contact/coulomb_friction.hpp"
#include "model/contact/nearest_face.hpp"
#include "model/contact/pseudo_normal.hpp"
#include "model/contact/release_count.hpp"
#include "model/core/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <omp.h>

namespace blunt {

namespace {

// A slave node costs a few candidate faces' closest points, several times a node update: a
// smaller surface is worth splitting than a node loop.
constexpr index_t contact_parallel_threshold = parallel_threshold / 4;

// The stiffnesses k_slave, k_master are the current ones (CurrentStiffness), before the pair's
// penalty_scale.
real contact_stiffness(const ContactPair& pair, const ContactSurface& slave, real k_slave,
                       const ContactSurface& master, real k_master, size_t slot, index_t face,
                       const std::vector<real>& mass, real dt0) {
  real k = slave.rigid ? k_master : master.rigid ? k_slave : std::min(k_slave, k_master);
  k *= pair.penalty_scale;
  if (!(dt0 > 0)) return k;
  const auto& f = master.faces[face];
  const real m_slave = mass[slave.nodes[slot]];
  const real m_master = (mass[f[0]] + mass[f[1]] + mass[f[2]]) / 3;
  const real m_star = slave.rigid    ? m_master
                      : master.rigid ? m_slave
                                     : m_slave * m_master / (m_slave + m_master);
  const real mass_over_dt2 = m_star / (dt0 * dt0);
  if (pair.soft) k = std::max(k, 0.5 * pair.soft_scale * mass_over_dt2);
  // Never stiffer than a spring of period 4 pi steps on the node (omega dt <= 0.5): the
  // central-difference limit is omega dt < 2, and near it every impact pumps energy in. The
  // M A^2 / V estimate exceeds this at corner nodes, whose tributary volume is small.
  return std::min(k, 0.25 * mass_over_dt2);
}

// A node that starts this close to the other surface (a hundredth of the face's size, as the
// tied contact) is bonded to it in a no-separation pair.
constexpr real bond_tolerance = 1e-2;

// The bonded slots of one side of a no-separation pair, from the positions at its first pass.
void mark_bonded(const ContactSurface& slave, const ContactSurface& master, const SolverState& s,
                 ContactSide& side) {
  side.bonded.assign(slave.nodes.size(), 0);
  for (size_t k = 0; k < slave.nodes.size(); ++k) {
    const index_t n = slave.nodes[k];
    const NearestFace nf =
        nearest_face(s.x[n], n, static_cast<index_t>(k), side.candidates, master, s.x);
    if (nf.face >= 0 && over_face(nf.projection) &&
        std::abs(nf.depth()) <= bond_tolerance * master.face_size[nf.face])
      side.bonded[k] = 1;
  }
}

// Whether one of the slave surface's faces at slot k faces the master face of unit normal n
// (their normals more than 120 degrees apart, current x).
bool faces_it(const ContactSurface& slave, index_t k, const Vec3& n, const std::vector<Vec3>& x) {
  for (index_t i = slave.fan_offsets[k]; i < slave.fan_offsets[k + 1]; ++i) {
    const auto& f = slave.faces[slave.fan_faces[i]];
    const Vec3 normal = (x[f[1]] - x[f[0]]).cross(x[f[2]] - x[f[0]]);
    if (normal.dot(n) < -0.5 * normal.norm()) return true;
  }
  return false;
}

struct PairSides { // one direction of a pair: slave nodes against master faces
  const ContactSurface& slave;
  const ContactSurface& master;
  const CurrentStiffness& k_slave;
  const CurrentStiffness& k_master;
};

// The nearest candidate face of slave node k and, when the node lies behind it, the penalty and
// friction force (into side.hits[k] and side.tangential_force[k]). A node behind its nearest
// face deeper than the face's depth limit is released: it has passed through, and is counted.
void detect_node(const ContactPair& pair, const PairSides& ps, const SolverState& s,
                 ContactSide& side, index_t k, real dt, real dt0) {
  const ContactSurface &slave = ps.slave, &master = ps.master;
  const index_t n = slave.nodes[k];
  ContactHit& hit = side.hits[k];
  const index_t held = hit.face; // the face that held the node at the last step
  const index_t hint = hit.nearest;
  hit = ContactHit{};
  if (!slave.rigid && !(s.mass[n] > 0)) return; // an orphan node left by erosion
  NearestFace nearest = nearest_face(s.x[n], n, k, side.candidates, master, s.x, AnyFace{}, hint);
  hit.nearest = nearest.face;
  const bool bonded = !side.bonded.empty() && side.bonded[k];
  // A bonded node in front of (or on) its nearest face takes the nearest face that one of its
  // own faces faces (normals more than 120 degrees apart): at an edge, where the end and the side
  // face are equally near, the end face; and a node that has slid past an edge is not dragged
  // towards the side face beyond it.
  if (bonded && nearest.face >= 0 && nearest.depth() <= 0)
    nearest =
        nearest_face(s.x[n], n, k, side.candidates, master, s.x, [&](const TriangleProjection& t) {
          return t.signed_distance >= 0 && faces_it(slave, k, t.normal, s.x);
        });
  if (nearest.face >= 0 && !over_face(nearest.projection)) nearest.face = -1; // beside it
  const real best = nearest.depth();
  hit.face = nearest.face;
  hit.released = is_released(held, s.x[n], nearest.face, best, master, s.x);
  // No-separation pairs: a bonded node (one that started on the surface, or has been in contact
  // since) that was held at the last step is held within the depth limit on either side of its
  // nearest face, pulled back when in front of it. Only onto a face that one of its own faces
  // faces (normals more than 120 degrees apart): a node that has slid past an edge is not
  // dragged towards the side face beyond it. A node that lost its face is bonded again only
  // when it comes back behind one, so the pull always starts from zero (no snap).
  const bool pulled = !side.bonded.empty() && side.bonded[k] && best <= 0 && nearest.face >= 0 &&
                      (held >= 0 || s.step == 0) &&
                      faces_it(slave, k, nearest.projection.normal, s.x);
  const bool beyond =
      hit.face >= 0 && (pulled ? -best > master.face_depth_limit[hit.face]
                               : best <= 0 || best > master.face_depth_limit[hit.face]);
  if (beyond && pulled) hit.released = true; // pulled off: the interface parted
  if (beyond) hit.face = -1;
  if (!side.bonded.empty()) side.bonded[k] = hit.face >= 0 ? 1 : 0;
  if (hit.face < 0) {
    side.tangential_force[k] = Vec3::Zero();
    return;
  }
  const TriangleProjection& best_projection = nearest.projection;
  const auto& face = master.faces[hit.face];
  hit.weights = clipped_weights(best_projection.weights);
  hit.penetration = best;
  const real stiffness = contact_stiffness(pair, slave, ps.k_slave.node[k], master,
                                           ps.k_master.face[hit.face], k, hit.face, s.mass, dt0);
  const real normal_force = stiffness * best;
  Vec3 face_velocity = Vec3::Zero();
  for (int a = 0; a < 3; ++a)
    face_velocity += hit.weights[a] * s.v[face[a]];
  const FrictionUpdate friction =
      coulomb_update(pair.friction, side.tangential_force[k], best_projection.normal,
                     s.v[n] - face_velocity, dt, stiffness, std::max(normal_force, 0.0));
  side.tangential_force[k] = friction.force;
  hit.force = normal_force * best_projection.normal + friction.force;
  hit.slip_work = friction.slip_work;
}

// Every pair and side in one parallel region: each slave node writes only its own hit, so the
// nodes are handed out dynamically (a descheduled thread's share is taken over) with no effect
// on the result. Only a side's active slots are visited (select_active_slots).
void detect_all(const Model& m, SolverState& s, real dt) {
  ContactState& cs = s.contact;
  cs.stiffness.resize(cs.surfaces.size());
  std::vector<unsigned char> penalty_surface(cs.surfaces.size(), 0);
  for (const ContactPair& pair : m.contacts)
    if (pair.method == ContactMethod::penalty)
      penalty_surface[pair.surface_a] = penalty_surface[pair.surface_b] = 1;
  for (size_t i = 0; i < cs.surfaces.size(); ++i)
    if (penalty_surface[i]) current_stiffness(cs.surfaces[i], s.x, cs.stiffness[i]);
  index_t total = 0;
  for (size_t p = 0; p < m.contacts.size(); ++p)
    for (int side = 0; side < 2; ++side) {
      if (m.contacts[p].method != ContactMethod::penalty) continue;
      const ContactSurface& slave =
          cs.surfaces[side == 0 ? m.contacts[p].surface_a : m.contacts[p].surface_b];
      ContactSide& cside = cs.pairs[p].sides[side];
      if (cside.hits.size() != slave.nodes.size()) select_active_slots(cside, slave.nodes.size());
      if (!m.contacts[p].separate && cside.bonded.size() != slave.nodes.size())
        mark_bonded(slave,
                    cs.surfaces[side == 0 ? m.contacts[p].surface_b : m.contacts[p].surface_a], s,
                    cside);
      total += static_cast<index_t>(cside.active.size());
    }
  const real dt0 = m.summary.initial_dt;
  const auto pairs = m.contacts.size();
#pragma omp parallel if (total >= contact_parallel_threshold)
  {
    for (size_t p = 0; p < pairs; ++p)
      for (int side = 0; side < 2; ++side) {
        const ContactPair& pair = m.contacts[p];
        if (pair.method != ContactMethod::penalty) continue;
        const int i_slave = side == 0 ? pair.surface_a : pair.surface_b;
        const int i_master = side == 0 ? pair.surface_b : pair.surface_a;
        const PairSides sides{cs.surfaces[i_slave], cs.surfaces[i_master], cs.stiffness[i_slave],
                              cs.stiffness[i_master]};
        ContactSide& cside = cs.pairs[p].sides[side];
        const auto na = static_cast<index_t>(cside.active.size());
#pragma omp for schedule(dynamic, 64) nowait
        for (index_t i = 0; i < na; ++i)
          detect_node(pair, sides, s, cside, cside.active[i], dt, dt0);
      }
  }
}

void search_if_due(const ContactPair& pair, const ContactState& cs, ContactPairState& ps,
                   const std::vector<Vec3>& x, long& searches) {
  const std::array<const ContactSurface*, 2> surface{&cs.surfaces[pair.surface_a],
                                                     &cs.surfaces[pair.surface_b]};
  if (!ps.search_due) {
    real moved = 0;
    for (int side = 0; side < 2; ++side) {
      real most = 0;
      const auto& nodes = surface[side]->nodes;
      for (size_t k = 0; k < nodes.size(); ++k)
        most = std::max(most, (x[nodes[k]] - ps.x_at_search[side][k]).squaredNorm());
      moved += std::sqrt(most);
    }
    ps.search_due = moved > pair.margin;
  }
  if (!ps.search_due) return;
  // The two directions are independent searches: one per thread (never more threads than the
  // run allows).
  const bool parallel =
      omp_get_max_threads() > 1 &&
      surface[0]->nodes.size() + surface[1]->nodes.size() >= size_t(contact_parallel_threshold);
  // A kinematic pair looks at one side only: the deformable nodes on the rigid faces, or between
  // two deformable parts the first part's nodes on the second's faces.
  const int kinematic_side = surface[1]->rigid ? 0 : surface[0]->rigid ? 1 : 0;
#pragma omp parallel for schedule(static, 1) num_threads(2) if (parallel)
  for (int side = 0; side < 2; ++side) {
    CandidateLists& candidates = ps.sides[side].candidates;
    if (pair.method == ContactMethod::kinematic && side != kinematic_side) {
      candidates = CandidateLists{};
      continue;
    }
    candidates = find_candidates(*surface[side], *surface[1 - side], x, pair.margin);
    if (pair.method == ContactMethod::penalty)
      keep_possible_nearest(candidates, *surface[side], *surface[1 - side], x, pair.margin);
    // The kinematic predictor's shorter lists, remade from these at its next step. A tenth of
    // the margin: a step moves a node micrometres, so they last tens of steps.
    ps.sides[side].nearest_candidates = CandidateLists{};
    ps.sides[side].nearest_reach = 0.1 * pair.margin;
  }
  if (pair.method != ContactMethod::tied) // tied pairs keep the hits made at their first step
    for (int side = 0; side < 2; ++side)
      select_active_slots(ps.sides[side], surface[side]->nodes.size());
  for (int side = 0; side < 2; ++side) {
    ps.x_at_search[side].clear();
    for (const index_t n : surface[side]->nodes)
      ps.x_at_search[side].push_back(x[n]);
  }
  ps.search_due = false;
  ++searches;
}

// Union of the nodes of every contact surface, ascending.
void collect_nodes(const ContactState& cs, std::vector<index_t>& nodes) {
  for (const ContactSurface& surface : cs.surfaces)
    nodes.insert(nodes.end(), surface.nodes.begin(), surface.nodes.end());
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
}

} // namespace

ContactState initial_contact_state(const Model& m) {
  ContactState cs;
  cs.surfaces = m.contact_surfaces;
  cs.pairs.resize(m.contacts.size());
  collect_nodes(cs, cs.nodes);
  return cs;
}

void search_contacts(const Model& m, SolverState& s) {
  for (size_t p = 0; p < m.contacts.size(); ++p)
    search_contact_pair(m, s, p);
}

void search_contact_pair(const Model& m, SolverState& s, size_t p) {
  ContactState& cs = s.contact;
  search_if_due(m.contacts[p], cs, cs.pairs[p], s.x, cs.searches);
}

void apply_contact_forces(const Model& m, SolverState& s, real dt) {
  if (m.contacts.empty()) return;
  ContactState& cs = s.contact;
  std::swap(s.f_contact_prev, s.f_contact);
  for (const index_t n : cs.nodes)
    s.f_contact[n] = Vec3::Zero();
  detect_all(m, s, dt);
  for (size_t p = 0; p < m.contacts.size(); ++p) {
    const ContactPair& pair = m.contacts[p];
    if (pair.method != ContactMethod::penalty) continue; // kinematic_contact.cpp
    ContactPairState& ps = cs.pairs[p];
    const ContactSurface& a = cs.surfaces[pair.surface_a];
    const ContactSurface& b = cs.surfaces[pair.surface_b];
    // Scatter in a fixed order (side, then slave node), so that forces do not depend on the
    // thread count.
    ps.force_on_a = Vec3::Zero();
    ps.max_penetration = 0;
    ps.active_nodes = 0;
    ps.released_nodes = 0;
    for (int side = 0; side < 2; ++side) {
      const ContactSurface& slave = side == 0 ? a : b;
      const ContactSurface& master = side == 0 ? b : a;
      const ContactSide& cside = ps.sides[side];
      for (const index_t k : cside.active) {
        const ContactHit& hit = cside.hits[k];
        if (hit.released) count_release(ps, slave.nodes[k], s.time, s.x[slave.nodes[k]]);
        if (hit.face < 0) continue;
        const auto& face = master.faces[hit.face];
        const SubcycleState& sub = s.subcycle; // multi-rate: contact acts at the fine rate only
        if (!sub.at_fine_rate(slave.nodes[k]) || !sub.at_fine_rate(face[0]) ||
            !sub.at_fine_rate(face[1]) || !sub.at_fine_rate(face[2]))
          continue;
        s.f_contact[slave.nodes[k]] += hit.force;
        for (int i = 0; i < 3; ++i)
          s.f_contact[face[i]] -= hit.weights[i] * hit.force;
        ps.force_on_a += side == 0 ? hit.force : Vec3(-hit.force);
        ps.max_penetration = std::max(ps.max_penetration, hit.penetration);
        ++ps.active_nodes;

        cs.friction_work += hit.slip_work;
      }
    }
    ps.released_peak = std::max(ps.released_peak, ps.released_nodes);
  }
  // Energy the contact forces took over the step: trapezoid rule on f . v, as for the internal
  // work, so that a penalty spring's stored energy is integrated exactly.
  real power = 0;
  for (const index_t n : cs.nodes)
    power += (s.f_contact_prev[n] + s.f_contact[n]).dot(s.v[n]);
  cs.work -= 0.5 * dt * power;
}

void compute_contact_forces(const Model& m, SolverState& s, real dt) {
  search_contacts(m, s);
  apply_contact_forces(m, s, dt);
}

// For each face of `before`, its number in `after` (the same three nodes), or -1 where it is
// gone. `after` comes from extract_boundary: in the order of the faces' sorted node triples.
static std::vector<index_t> renumbered_faces(const std::vector<std::array<index_t, 3>>& before,
                                             const std::vector<std::array<index_t, 3>>& after) {
  const auto sorted = [](std::array<index_t, 3> f) {
    std::sort(f.begin(), f.end());
    return f;
  };
  std::vector<std::array<index_t, 3>> keys(after.size());
  for (size_t f = 0; f < after.size(); ++f)
    keys[f] = sorted(after[f]);
  std::vector<index_t> now(before.size(), -1);
  for (size_t f = 0; f < before.size(); ++f) {
    const std::array<index_t, 3> key = sorted(before[f]);
    const auto it = std::lower_bound(keys.begin(), keys.end(), key);
    if (it != keys.end() && *it == key) now[f] = static_cast<index_t>(it - keys.begin());
  }
  return now;
}

void refresh_contact_surfaces(const Model& m, SolverState& s) {
  if (m.contacts.empty()) return;
  ContactState& cs = s.contact;
  bool changed = false;
  for (size_t i = 0; i < cs.surfaces.size(); ++i) {
    ContactSurface& surface = cs.surfaces[i];
    if (surface.rigid) continue;
    for (size_t b = 0; b < m.blocks.size(); ++b) {
      if (m.blocks[b].part != surface.part) continue;
      const std::vector<unsigned char>& alive = s.blocks[b].alive;
      if (std::count(alive.begin(), alive.end(), 0) == 0) continue;
      const std::vector<index_t> old_nodes = surface.nodes;
      const std::vector<std::array<index_t, 3>> old_faces = surface.faces;
      extract_boundary(surface, alive);
      compute_penalty_data(surface, m.x0, alive);
      const std::vector<index_t> face_now = renumbered_faces(old_faces, surface.faces);
      // Carry the friction force of nodes that stay on the surface.
      for (size_t p = 0; p < m.contacts.size(); ++p) {
        const ContactPair& pair = m.contacts[p];
        for (int side = 0; side < 2; ++side) {
          if ((side == 0 ? pair.surface_a : pair.surface_b) != static_cast<int>(i)) continue;
          ContactSide& cside = cs.pairs[p].sides[side];
          // Carry each staying node's friction force, hit and bond to its new slot.
          std::vector<Vec3> carried(surface.nodes.size(), Vec3::Zero());
          std::vector<ContactHit> hits(cside.hits.empty() ? 0 : surface.nodes.size());
          std::vector<unsigned char> bonded(cside.bonded.empty() ? 0 : surface.nodes.size(), 0);
          for (size_t k = 0; k < old_nodes.size(); ++k) {
            const auto it =
                std::lower_bound(surface.nodes.begin(), surface.nodes.end(), old_nodes[k]);
            if (it == surface.nodes.end() || *it != old_nodes[k]) continue;
            const auto slot = static_cast<size_t>(it - surface.nodes.begin());
            if (k < cside.tangential_force.size()) carried[slot] = cside.tangential_force[k];
            if (k < cside.hits.size()) hits[slot] = cside.hits[k];
            if (k < cside.bonded.size()) bonded[slot] = cside.bonded[k];
          }
          cside.tangential_force = std::move(carried);
          cside.hits = std::move(hits);
          cside.bonded = std::move(bonded);
        }
        // The other side's nodes lie on this surface's faces: the faces that held them and their
        // nearest faces are renumbered (-1 where erosion took the face), so that the release
        // check and the kinematic predictor never read another face under a stale number.
        for (int side = 0; side < 2; ++side) {
          if ((side == 0 ? pair.surface_b : pair.surface_a) != static_cast<int>(i)) continue;
          for (ContactHit& hit : cs.pairs[p].sides[side].hits) {
            if (hit.face >= 0) hit.face = face_now[hit.face];
            if (hit.nearest >= 0) hit.nearest = face_now[hit.nearest];
          }
        }
        if (pair.surface_a == static_cast<int>(i) || pair.surface_b == static_cast<int>(i)) {
          cs.pairs[p].search_due = true;
          // A tie names faces of the surfaces as they were: made again from the positions now
          // (tied_contact.cpp), so that a re-extracted master face list is never read stale.
          if (pair.method == ContactMethod::tied) cs.pairs[p].sides[0].hits.clear();
        }
      }
      changed = true;
    }
  }
  if (changed) collect_nodes(cs, cs.nodes); // grows only: nodes that left keep their last force
}

} // namespace blunt
