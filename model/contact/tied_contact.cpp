#include "model/contact/tied_contact.hpp"

#include "model/contact/nearest_face.hpp"
#include "model/contact/penalty_contact.hpp"

#include <cmath>

namespace blunt {

namespace {

// A node farther from the nearest face than this fraction of the face's longest edge is not
// tied: only nodes that start on the other part's surface are.
constexpr real tie_tolerance = 1e-2;

// The ties, made once at the first step from the positions then: hits[k].face >= 0 for a tied
// node, with the weights of its point on the face.
void make_ties(const ContactSurface& slave, const ContactSurface& master, const SolverState& s,
               ContactSide& side) {
  const auto ns = static_cast<index_t>(slave.nodes.size());
  side.hits.assign(ns, ContactHit{});
  for (index_t k = 0; k < ns; ++k) {
    const index_t n = slave.nodes[k];
    const NearestFace nf = nearest_face(s.x[n], n, k, side.candidates, master, s.x);
    if (nf.face < 0) continue;
    const auto& f = master.faces[nf.face];
    const Vec3 p = closest_point_on_triangle(s.x[n], s.x[f[0]], s.x[f[1]], s.x[f[2]]);
    if ((p - s.x[n]).norm() > tie_tolerance * master.face_size[nf.face]) continue;
    side.hits[k].face = nf.face;
    side.hits[k].weights = clipped_weights(nf.projection.weights);
  }
}

void apply_pair(const Model& m, SolverState& s, size_t p, real dt_before) {
  const ContactPair& pair = m.contacts[p];
  ContactState& cs = s.contact;
  ContactPairState& ps = cs.pairs[p];
  const ContactSurface& slave = cs.surfaces[pair.surface_a];
  const ContactSurface& master = cs.surfaces[pair.surface_b];
  ContactSide& side = ps.sides[0];
  if (side.hits.size() != slave.nodes.size()) {
    if (ps.search_due) search_contact_pair(m, s, p); // surfaces re-extracted after an erosion
    make_ties(slave, master, s, side);
  }
  // Own force of every node before this pair (elements, gravity, other contacts).
  const auto own = [&](index_t n) {
    return Vec3(s.f_int[n] + s.f_contact[n] + s.mass[n] * m.gravity_fraction(n) * m.gravity);
  };
  // Masses and forces of the face nodes with their tied nodes' shares, in slot order.
  std::vector<real> mass(master.nodes.size(), 0);
  std::vector<Vec3> force(master.nodes.size(), Vec3::Zero());
  std::vector<unsigned char> involved(master.nodes.size(), 0);
  for (size_t k = 0; k < side.hits.size(); ++k) {
    const ContactHit& hit = side.hits[k];
    if (hit.face < 0) continue;
    const index_t n = slave.nodes[k];
    for (int a = 0; a < 3; ++a) {
      const index_t slot = master.face_slots[hit.face][a];
      if (!involved[slot]) {
        const index_t node = master.nodes[slot];
        mass[slot] = s.mass[node];
        force[slot] = own(node);
        involved[slot] = 1;
      }
      mass[slot] += hit.weights[a] * s.mass[n];
      force[slot] += hit.weights[a] * own(n);
    }
  }
  ps.force_on_a = Vec3::Zero();
  ps.active_nodes = 0;
  real power = 0;
  // The tied nodes follow their points' acceleration.
  for (size_t k = 0; k < side.hits.size(); ++k) {
    const ContactHit& hit = side.hits[k];
    if (hit.face < 0) continue;
    const index_t n = slave.nodes[k];
    Vec3 a = Vec3::Zero();
    for (int i = 0; i < 3; ++i) {
      const index_t slot = master.face_slots[hit.face][i];
      if (mass[slot] > 0) a += hit.weights[i] * force[slot] / mass[slot];
    }
    const Vec3 f = s.mass[n] * a - own(n);
    s.f_contact[n] += f;
    power += f.dot(s.v[n]);
    ps.force_on_a += f;
    ++ps.active_nodes;
  }
  // The face nodes take the rest, so that the tie forces sum to zero.
  for (size_t slot = 0; slot < master.nodes.size(); ++slot) {
    if (!involved[slot] || !(mass[slot] > 0)) continue;
    const index_t node = master.nodes[slot];
    const Vec3 f = s.mass[node] * force[slot] / mass[slot] - own(node);
    s.f_contact[node] += f;
    power += f.dot(s.v[node]);
  }
  cs.work -= dt_before * power; // the half step before t_n, as for the kinematic contact
}

} // namespace

void apply_tied_contacts(const Model& m, SolverState& s, real dt_before, real dt_after) {
  if (!(dt_after > 0)) return;
  for (size_t p = 0; p < m.contacts.size(); ++p)
    if (m.contacts[p].method == ContactMethod::tied) apply_pair(m, s, p, dt_before);
}

} // namespace blunt
