#include "model/contact/kinematic_contact.hpp"

#include "model/contact/coulomb_friction.hpp"
#include "model/contact/kinematic_deformable.hpp"
#include "model/contact/kinematic_predictor.hpp"
#include "model/contact/penalty_contact.hpp"
#include "model/contact/release_count.hpp"

#include <Eigen/LU>
#include <algorithm>

namespace blunt {

namespace {

using Vec6 = Eigen::Matrix<real, 6, 1>;
using Mat6 = Eigen::Matrix<real, 6, 6>;

// The rigid body's velocities at t_{n+1/2} under every force but this pair's (its leapfrog
// without the correction), and its mobility W: the velocity change [dV; dOmega] = W [F; T] dt of
// an impulse [F; T] dt.
struct BodyPrediction {
  Vec3 center = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  Vec3 omega = Vec3::Zero();
  Mat6 mobility = Mat6::Zero();

  Vec3 velocity_at(const Vec3& x) const { return velocity + omega.cross(x - center); }
};

Mat3 mask_matrix(const std::array<bool, 3>& free) {
  Mat3 p = Mat3::Zero();
  for (int d = 0; d < 3; ++d)
    p(d, d) = free[d] ? 1 : 0;
  return p;
}

BodyPrediction predict_body(const Model& m, const SolverState& s, int b, real dt_v) {
  const RigidBody& body = m.rigid_bodies[b];
  const RigidBodyState& rs = s.rigid[b];
  Vec3 force = body.mass * m.gravity, torque = Vec3::Zero();
  for (const index_t n : body.nodes) {
    const Vec3 f = s.f_int[n] + s.f_contact[n];
    force += f;
    torque += (s.x[n] - rs.center).cross(f);
  }
  const Mat3 pt = mask_matrix(body.free_translation), pr = mask_matrix(body.free_rotation);
  const Mat3 inverse_inertia =
      (rs.rotation * body.inertia0 * rs.rotation.transpose()).inverse(); // world axes
  BodyPrediction p;
  p.center = rs.center;
  p.velocity = rs.velocity + dt_v * pt * force / body.mass;
  p.omega = pr * inverse_inertia * (rs.angular_momentum + dt_v * pr * torque);
  p.mobility.topLeftCorner<3, 3>() = pt / body.mass;
  p.mobility.bottomRightCorner<3, 3>() = pr * inverse_inertia * pr;
  return p;
}

struct Constraint {  // a slave node in contact
  index_t slot = 0;  // in the slave surface
  index_t index = 0; // in its active slots
  real mass = 0;
  real depth = 0;           // predicted penetration at t_{n+1}, m
  Vec3 foot = Vec3::Zero(); // contact point on the face at t_n (moment arm about the centre)
  Vec6 b = Vec6::Zero();
  real lambda = 0; // normal impulse, N s
};

// Normal impulses that close every gap, with the body's response (the 6 x 6 system of the
// header); nodes that would be pulled leave the set. Returns the body's velocity change.
Vec6 solve_normal_impulses(std::vector<Constraint>& active, const Mat6& mobility, real dt) {
  Vec6 body_change = Vec6::Zero();
  for (int pass = 0; pass < 32 && !active.empty(); ++pass) {
    Mat6 S = Mat6::Zero();
    Vec6 c = Vec6::Zero();
    for (const Constraint& k : active) {
      S += k.mass * k.b * k.b.transpose();
      c += k.mass * k.depth / dt * k.b;
    }
    const Vec6 Lambda = (Mat6::Identity() + S * mobility).fullPivLu().solve(c);
    body_change = -mobility * Lambda;
    bool all_push = true;
    for (Constraint& k : active) {
      k.lambda = k.mass * (k.depth / dt + k.b.dot(body_change));
      all_push = all_push && k.lambda >= 0;
    }
    if (all_push) return body_change;
    std::erase_if(active, [](const Constraint& k) { return k.lambda < 0; });
  }
  if (active.empty()) return Vec6::Zero();
  return body_change;
}

void apply_pair(const Model& m, SolverState& s, size_t p, real dt_before, real dt_after) {
  const ContactPair& pair = m.contacts[p];
  ContactState& cs = s.contact;
  ContactPairState& ps = cs.pairs[p];
  const int side = cs.surfaces[pair.surface_b].rigid ? 0 : 1; // slave: the deformable part
  const ContactSurface& slave = cs.surfaces[side == 0 ? pair.surface_a : pair.surface_b];
  const ContactSurface& master = cs.surfaces[side == 0 ? pair.surface_b : pair.surface_a];
  ContactSide& cside = ps.sides[side];
  ps.force_on_a = Vec3::Zero();
  ps.max_penetration = 0;
  ps.active_nodes = 0;
  ps.released_nodes = 0;
  // Surfaces re-extracted after erosion are searched before they are used.
  if (ps.search_due || cside.hits.size() != slave.nodes.size()) search_contact_pair(m, s, p);
  const auto ns = static_cast<index_t>(slave.nodes.size());
  // Only the active slots (ContactSide::active) can touch the body before the next search.
  const std::vector<index_t>& slots = cside.active;
  const auto na = static_cast<index_t>(slots.size());
  const LastHits last = take_last_hits(cside);
  if (ns == 0 || master.nodes.empty()) return;
  const real dt_v = dt_before + dt_after, dt = 2 * dt_after;
  const int body = m.node_rigid_body[master.nodes[0]];
  const BodyPrediction bp = predict_body(m, s, body, dt_v);

  // The predictor: positions at t_{n+1} of the master's nodes and of the slave nodes.
  std::vector<Vec3>& xp = cs.x_predicted;
  xp.resize(s.x.size());
  for (const index_t n : master.nodes)
    xp[n] = s.x[n] + dt * bp.velocity_at(s.x[n]);
  const std::vector<Vec3> v_free = predict_slave_hits(m, s, slave, master, cside, last, dt_v, dt);

  std::vector<Constraint> active;
  for (index_t i = 0; i < na; ++i) {
    const index_t k = slots[i];
    const ContactHit& hit = cside.hits[k];
    if (hit.released) count_release(ps, slave.nodes[k], s.time, s.x[slave.nodes[k]]);
    if (hit.face < 0 || !s.subcycle.at_fine_rate(slave.nodes[k])) continue;
    const auto& face = master.faces[hit.face];
    Vec3 foot = Vec3::Zero();
    for (int a = 0; a < 3; ++a)
      foot += hit.weights[a] * s.x[face[a]];
    Constraint c;
    c.slot = k;
    c.index = i;
    c.mass = s.mass[slave.nodes[k]];
    c.depth = hit.penetration;
    c.foot = foot;
    c.b << hit.force, (foot - bp.center).cross(hit.force);
    active.push_back(c);
  }
  ps.released_peak = std::max(ps.released_peak, ps.released_nodes);
  const Vec6 body_change = solve_normal_impulses(active, bp.mobility, dt);
  const Vec3 dV = body_change.head<3>(), dOmega = body_change.tail<3>();

  std::vector<unsigned char> in_contact(na, 0);
  for (const Constraint& c : active) {
    in_contact[c.index] = 1;
    ContactHit& hit = cside.hits[c.slot];
    const Vec3 normal = hit.force;
    // Friction: stop the relative tangential velocity, within the Coulomb cone.
    const Vec3 v_master = bp.velocity + dV + (bp.omega + dOmega).cross(c.foot - bp.center);
    const Vec3 v_rel = v_free[c.index] + c.lambda / c.mass * normal - v_master;
    const Vec3 v_t = v_rel - v_rel.dot(normal) * normal;
    Vec3 tangential = -c.mass * v_t;
    const real limit = friction_coefficient(pair.friction, v_t.norm()) * c.lambda;
    const bool frictionless =
        pair.friction.static_coefficient <= 0 && pair.friction.dynamic_coefficient <= 0;
    if (frictionless)
      tangential = Vec3::Zero();
    else if (tangential.norm() > limit)
      tangential *= limit / tangential.norm();
    // The relative kinetic energy the tangential impulse removes (>= 0 while it opposes v_t).
    hit.slip_work = -(tangential.dot(v_t) + 0.5 * tangential.squaredNorm() / c.mass);
    hit.force = (c.lambda * normal + tangential) / dt_v;
  }
  for (index_t i = 0; i < na; ++i) {
    const index_t k = slots[i];
    ContactHit& hit = cside.hits[k];
    if (!in_contact[i]) {
      hit.face = -1;
      continue;
    }
    // Scattered in slot order, with the work of the half step before t_n (the contact-work
    // trapezoid of the penalty phase has seen the forces at t_n without this pair's).
    const index_t n = slave.nodes[k];
    const auto& face = master.faces[hit.face];
    s.f_contact[n] += hit.force;
    real power = hit.force.dot(s.v[n]);
    for (int a = 0; a < 3; ++a) {
      s.f_contact[face[a]] -= hit.weights[a] * hit.force;
      power -= hit.weights[a] * hit.force.dot(s.v[face[a]]);
    }
    cs.work -= dt_before * power;
    cs.friction_work += hit.slip_work;
    ps.force_on_a += side == 0 ? hit.force : Vec3(-hit.force);
    ps.max_penetration = std::max(ps.max_penetration, hit.penetration);
    ++ps.active_nodes;
  }
}

} // namespace

void apply_kinematic_contacts(const Model& m, SolverState& s, real dt_before, real dt_after) {
  if (!(dt_after > 0)) return;
  for (size_t p = 0; p < m.contacts.size(); ++p)
    if (m.contacts[p].method == ContactMethod::kinematic &&
        (s.contact.surfaces[m.contacts[p].surface_a].rigid ||
         s.contact.surfaces[m.contacts[p].surface_b].rigid))
      apply_pair(m, s, p, dt_before, dt_after);
  // Then those between two deformable parts, together, with the rigid pairs' corrections in
  // their predictor.
  apply_deformable_kinematic_pairs(m, s, dt_before, dt_after);
}

} // namespace blunt
