#include "model/contact/kinematic_deformable.hpp"

#include "model/contact/coulomb_friction.hpp"
#include "model/contact/kinematic_predictor.hpp"
#include "model/contact/penalty_contact.hpp"
#include "model/contact/release_count.hpp"

#include <algorithm>
#include <cmath>

namespace blunt {

namespace {

struct Constraint {              // a slave node behind a master face at t_{n+1}
  size_t pair = 0;               // index into Model::contacts
  index_t slot = 0;              // in the pair's slave surface
  index_t node = 0;              // the slave node
  std::array<index_t, 3> face{}; // the face's nodes
  std::array<real, 3> weights{};
  Vec3 normal = Vec3::Zero();
  real closing = 0;  // the normal velocity change that closes the gap, m/s
  real diagonal = 0; // 1/m_i + sum_a w_a^2 / m_a
  real lambda = 0;   // normal impulse, N s
  // Friction (a pair with a Coulomb coefficient): the relative velocity of the node and the face
  // point at t_{n+1/2} without contact, and the tangential impulse, N s.
  Vec3 free_relative = Vec3::Zero();
  Vec3 tangential = Vec3::Zero();
  real slip_work = 0; // the relative kinetic energy the tangential impulse removed, J
};

constexpr int max_sweeps = kinematic_sweep_cap;
constexpr real relative_residual = 1e-6;
// And never below this velocity, m/s: where every closing is round-off (surfaces touching at
// rest, closings of 1e-13 m/s), a relative tolerance of 1e-18 m/s cannot be met and two nodes
// that each lie behind a face of the other (where three surfaces meet) kept the torso's solves
// at the sweep cap. 1e-9 m/s moves a node by 1e-15 m in a microsecond step.
constexpr real absolute_residual = 1e-9;
// A penetration a node already had at t_n (one that came in where no face held it, at a concave
// edge or between searches) is taken out by at most this fraction of the face's size per step,
// as a penalty would; pushed out at once, a 0.2 mm one threw a node of the coarse torso's
// abdominal lump off the liver at 180 m/s.
constexpr real recovery_per_step = 1e-3;

real inverse_mass(const SolverState& s, index_t n) {
  return s.mass[n] > 0 ? 1 / s.mass[n] : 0; // an orphan node left by erosion does not move
}

// Adds the velocity change of normal impulse `change` on constraint c to dv.
void apply_normal_impulse(const Constraint& c, real change, const SolverState& s,
                          std::vector<Vec3>& dv) {
  dv[c.node] += change * inverse_mass(s, c.node) * c.normal;
  for (int a = 0; a < 3; ++a)
    dv[c.face[a]] -= change * c.weights[a] * inverse_mass(s, c.face[a]) * c.normal;
}

// The velocity changes of the impulses the constraints start from (the warm start: the force
// each node carried last step) into dv, before the first sweep.
void apply_initial_impulses(const std::vector<Constraint>& cs, const SolverState& s,
                            std::vector<Vec3>& dv) {
  for (const Constraint& c : cs)
    if (c.lambda > 0) apply_normal_impulse(c, c.lambda, s, dv);
}

// Projected Gauss-Seidel on the normal impulses, in constraint order, from the impulses the
// constraints hold, whose velocity changes dv (by node) holds. Returns the sweeps made.
int solve_normal_impulses(std::vector<Constraint>& cs, const SolverState& s,
                          std::vector<Vec3>& dv) {
  real scale = 0;
  for (const Constraint& c : cs)
    scale = std::max(scale, c.closing);
  const real tolerance = std::max(relative_residual * scale, absolute_residual);
  for (int sweep = 1; sweep <= max_sweeps; ++sweep) {
    real worst = 0;
    for (Constraint& c : cs) {
      Vec3 relative = dv[c.node];
      for (int a = 0; a < 3; ++a)
        relative -= c.weights[a] * dv[c.face[a]];
      const real residual = c.closing - relative.dot(c.normal);
      const real lambda = std::max(0.0, c.lambda + residual / c.diagonal);
      const real change = lambda - c.lambda;
      if (c.lambda > 0 || residual > 0) worst = std::max(worst, std::abs(residual));
      if (change == 0) continue;
      c.lambda = lambda;
      apply_normal_impulse(c, change, s, dv);
    }
    if (worst <= tolerance) return sweep;
  }
  return max_sweeps + 1; // not converged
}

bool frictional(const FrictionCase& f) {
  return f.static_coefficient > 0 || f.dynamic_coefficient > 0;
}

Vec3 relative_change(const Constraint& c, const std::vector<Vec3>& dv) {
  Vec3 r = dv[c.node];
  for (int a = 0; a < 3; ++a)
    r -= c.weights[a] * dv[c.face[a]];
  return r;
}

// Coulomb friction on the held nodes of the pairs that have it: per constraint, a tangential
// impulse that stops the relative tangential velocity at t_{n+1/2}, within the cone mu lambda,
// by projected Gauss-Seidel (in constraint order, as the normal impulses); then the normal
// impulses once more from where they are, since a tangential change at a face node shared by
// another constraint moves that one's gap (one block Gauss-Seidel cycle of the two).
void solve_friction_impulses(const Model& m, const SolverState& s, std::vector<Constraint>& cs,
                             std::vector<Vec3>& dv) {
  real scale = 0;
  std::vector<Vec3> slip_before(cs.size(), Vec3::Zero());
  for (std::size_t i = 0; i < cs.size(); ++i) {
    const Constraint& c = cs[i];
    if (!frictional(m.contacts[c.pair].friction) || !(c.lambda > 0)) continue;
    const Vec3 rel = c.free_relative + relative_change(c, dv);
    slip_before[i] = rel - rel.dot(c.normal) * c.normal;
    scale = std::max(scale, slip_before[i].norm());
  }
  if (!(scale > 0)) return;
  const real tolerance = std::max(relative_residual * scale, absolute_residual);
  for (int sweep = 1; sweep <= max_sweeps; ++sweep) {
    real worst = 0;
    for (Constraint& c : cs) {
      const FrictionCase& f = m.contacts[c.pair].friction;
      if (!frictional(f) || !(c.lambda > 0)) continue;
      const Vec3 rel = c.free_relative + relative_change(c, dv);
      const Vec3 slip = rel - rel.dot(c.normal) * c.normal;
      Vec3 total = c.tangential - slip / c.diagonal;
      const real limit = friction_coefficient(f, slip.norm()) * c.lambda;
      if (total.norm() > limit) total *= limit / total.norm();
      const Vec3 change = total - c.tangential;
      const real moved = change.norm() * c.diagonal; // the velocity change it makes, m/s
      if (!(moved > 0)) continue;
      worst = std::max(worst, moved);
      c.tangential = total;
      dv[c.node] += inverse_mass(s, c.node) * change;
      for (int a = 0; a < 3; ++a)
        dv[c.face[a]] -= c.weights[a] * inverse_mass(s, c.face[a]) * change;
    }
    if (worst <= tolerance) break;
  }
  for (std::size_t i = 0; i < cs.size(); ++i) {
    Constraint& c = cs[i];
    // >= 0 while the impulse opposes the slip: -j . v_t - |j|^2 diagonal / 2.
    c.slip_work =
        -(c.tangential.dot(slip_before[i]) + 0.5 * c.tangential.squaredNorm() * c.diagonal);
  }
  solve_normal_impulses(cs, s, dv);
}

bool is_deformable_kinematic(const Model& m, const SolverState& s, size_t p) {
  const ContactPair& pair = m.contacts[p];
  return pair.method == ContactMethod::kinematic && !s.contact.surfaces[pair.surface_a].rigid &&
         !s.contact.surfaces[pair.surface_b].rigid;
}

} // namespace

namespace {
bool at_fine_rate(const SubcycleState& sub, index_t node, const std::array<index_t, 3>& face) {
  return sub.at_fine_rate(node) && sub.at_fine_rate(face[0]) && sub.at_fine_rate(face[1]) &&
         sub.at_fine_rate(face[2]);
}
} // namespace

void apply_deformable_kinematic_pairs(const Model& m, SolverState& s, real dt_before,
                                      real dt_after) {
  if (!(dt_after > 0)) return;
  ContactState& cs = s.contact;
  std::vector<size_t> pairs;
  for (size_t p = 0; p < m.contacts.size(); ++p)
    if (is_deformable_kinematic(m, s, p)) pairs.push_back(p);
  if (pairs.empty()) return;
  const real dt_v = dt_before + dt_after, dt = 2 * dt_after;

  // The predictor: every master node of every pair, all before any correction, then each pair's
  // slave nodes and their hits at t_{n+1}.
  std::vector<Vec3>& xp = cs.x_predicted;
  xp.resize(s.x.size());
  for (const size_t p : pairs)
    for (const index_t n : cs.surfaces[m.contacts[p].surface_b].nodes)
      xp[n] = s.x[n] + dt * free_velocity(m, s, n, dt_v);
  std::vector<Constraint> constraints;
  for (const size_t p : pairs) {
    const ContactPair& pair = m.contacts[p];
    ContactPairState& ps = cs.pairs[p];
    const ContactSurface& slave = cs.surfaces[pair.surface_a];
    const ContactSurface& master = cs.surfaces[pair.surface_b];
    ContactSide& side = ps.sides[0];
    ps.force_on_a = Vec3::Zero();
    ps.max_penetration = 0;
    ps.active_nodes = 0;
    ps.released_nodes = 0;
    if (ps.search_due || side.hits.size() != slave.nodes.size()) search_contact_pair(m, s, p);
    const std::vector<index_t>& slots = side.active;
    const auto na = static_cast<index_t>(slots.size());
    const LastHits last = take_last_hits(side);
    if (na == 0 || master.nodes.empty()) continue;
    // The slave's free velocities feed its predicted positions (and, with friction, the slip).
    predict_slave_hits(m, s, slave, master, side, last, dt_v, dt, /*closest_point_gap=*/true);
    for (index_t i = 0; i < na; ++i) {
      const index_t k = slots[i];
      const ContactHit& hit = side.hits[k];
      if (hit.released) count_release(ps, slave.nodes[k], s.time, s.x[slave.nodes[k]]);
      if (hit.face < 0 || !at_fine_rate(s.subcycle, slave.nodes[k], master.faces[hit.face]))
        continue;
      Constraint c;
      c.pair = p;
      c.slot = k;
      c.node = slave.nodes[k];
      c.face = master.faces[hit.face];
      c.weights = hit.weights;
      c.normal = hit.force;
      // The gap this step's motion opens is closed in full, one the node had at t_n gradually.
      Vec3 face_motion = Vec3::Zero();
      for (int a = 0; a < 3; ++a)
        face_motion += c.weights[a] * (xp[c.face[a]] - s.x[c.face[a]]);
      const real approach = std::max(0.0, -(xp[c.node] - s.x[c.node] - face_motion).dot(c.normal));
      c.closing =
          std::min(hit.penetration, approach + recovery_per_step * master.face_size[hit.face]) / dt;
      // Warm start: the normal force the node carried last step, as this step's impulse. A
      // contact held over many steps then converges in a few sweeps instead of hundreds (the
      // sliding soft tissue of the torso hit the 500-sweep cap from 1 to 10 ms without it).
      c.lambda = std::max(0.0, last.force[i].dot(c.normal)) * dt_v;
      c.diagonal = inverse_mass(s, c.node);
      for (int a = 0; a < 3; ++a)
        c.diagonal += c.weights[a] * c.weights[a] * inverse_mass(s, c.face[a]);
      if (frictional(pair.friction)) {
        c.free_relative = free_velocity(m, s, c.node, dt_v);
        for (int a = 0; a < 3; ++a)
          c.free_relative -= c.weights[a] * free_velocity(m, s, c.face[a], dt_v);
      }
      constraints.push_back(c);
    }
    ps.released_peak = std::max(ps.released_peak, ps.released_nodes);
  }

  // One system for every pair: a node held by two pairs (where two neighbours meet on the
  // other surface) takes both constraints at once, not one correction after the other.
  std::vector<Vec3>& dv = cs.velocity_change;
  dv.resize(s.x.size(), Vec3::Zero());
  apply_initial_impulses(constraints, s, dv);
  if (!constraints.empty()) {
    const int sweeps = solve_normal_impulses(constraints, s, dv);
    KinematicSolveStats& k = cs.kinematic_solves;
    ++k.solves;
    k.sweeps += std::min(sweeps, max_sweeps);
    k.constraints += static_cast<long>(constraints.size());
    k.most_sweeps = std::max(k.most_sweeps, std::min(sweeps, max_sweeps));
    if (sweeps > max_sweeps) {
      if (k.at_cap == 0) k.first_cap_time = s.time;
      ++k.at_cap;
    }
  }
  solve_friction_impulses(m, s, constraints, dv);
  for (const Constraint& c : constraints) {
    dv[c.node] = Vec3::Zero(); // left zero for the next step
    for (const index_t n : c.face)
      dv[n] = Vec3::Zero();
  }

  // Impulses as forces at t_n (lambda / dt_v), scattered in constraint order, with the work of
  // the half step before t_n (the trapezoid of the penalty phase books the half step after).
  real power = 0;
  for (const Constraint& c : constraints) {
    ContactPairState& ps = cs.pairs[c.pair];
    ContactHit& hit = ps.sides[0].hits[c.slot];
    if (!(c.lambda > 0)) {
      hit.face = -1;
      continue;
    }
    // (lambda / dt_v) n first, as without friction, so that a frictionless pair's forces are
    // bitwise what they were.
    hit.force = c.lambda / dt_v * c.normal + c.tangential / dt_v;
    cs.friction_work += c.slip_work;
    s.f_contact[c.node] += hit.force;
    power += hit.force.dot(s.v[c.node]);
    for (int a = 0; a < 3; ++a) {
      s.f_contact[c.face[a]] -= hit.weights[a] * hit.force;
      power -= hit.weights[a] * hit.force.dot(s.v[c.face[a]]);
    }
    ps.force_on_a += hit.force;
    ps.max_penetration = std::max(ps.max_penetration, hit.penetration);
    ++ps.active_nodes;
  }
  cs.work -= dt_before * power;
}

} // namespace blunt
