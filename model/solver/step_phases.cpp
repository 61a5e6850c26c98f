#include "model/solver/step_phases.hpp"

#include "model/contact/penalty_contact.hpp"
#include "model/core/parallel.hpp"
#include "model/solver/rigid_bodies.hpp"
#include "model/solver/surface_forces.hpp"

#include <algorithm>
#include <limits>

namespace blunt {

SolverState initial_state(const Model& m) {
  SolverState s;
  const size_t n = m.x0.size();
  s.x = m.x0;
  s.v = m.v0;
  s.v_full = m.v0;
  s.f_int.assign(n, Vec3::Zero());
  s.f_int_prev.assign(n, Vec3::Zero());
  s.mass = m.mass;
  s.node_work.assign(n, 0);
  s.node_damping_work.assign(n, 0);
  s.node_damping_pending.assign(n, 0);
  s.reaction.assign(n, Vec3::Zero());
  s.f_contact.assign(n, Vec3::Zero());
  s.f_contact_prev.assign(n, Vec3::Zero());
  s.contact = initial_contact_state(m);
  s.corner_force.assign(static_cast<size_t>(m.corner_count), Vec3::Zero());
  for (const TetBlock& b : m.blocks) {
    BlockState bs;
    const auto ne = static_cast<size_t>(b.size());
    bs.law_states = make_law_states(*m.materials[b.material].law, b.size());
    bs.J.assign(ne, 1);
    bs.alive.assign(ne, 1);
    bs.dissipated.assign(ne, 0);
    bs.bulk_viscous_work.assign(ne, 0);
    bs.bulk_q.assign(ne, 0);
    bs.eroded_energy.assign(ne, 0);
    bs.erosion_time.assign(ne, -1);
    bs.failed_now.assign(ne, 0);
    bs.cauchy.assign(ne, {0, 0, 0, 0, 0, 0});
    bs.plastic_strain.assign(ne, 0);
    bs.current_volume.assign(ne, 0);
    if (m.run.subcycling) bs.stable_dt.assign(ne, std::numeric_limits<real>::infinity());
    // Indexed by the block's own nodes (TetBlock::local_nodes): a node shared with another
    // block averages over this block's elements only.
    if (b.formulation == Formulation::tet4_anp) bs.nodal_J.assign(b.local_to_global.size(), 1);
    if (b.formulation == Formulation::tet4_anp) sum_nodal_reference_volumes(b, bs);
    s.blocks.push_back(std::move(bs));
  }
  initial_surface_states(m, s);
  s.plan = make_element_pass_plan(m);
  for (const RigidBody& body : m.rigid_bodies)
    s.rigid.push_back(initial_rigid_state(body));
  return s;
}

ElementPassResult compute_internal_forces(const Model& m, SolverState& s,
                                          const ElementPassSettings& settings, PhaseClock* clock) {
  ElementPassPlan& plan = s.plan;
  // Multi-rate: only the chunks due now, each at its own step, and only the nodes they complete
  // gather (rate_bins.hpp); the others keep the force of their last update.
  const SubcycleState& sub = s.subcycle;
  const bool multirate = sub.on();
  const std::vector<BlockRange>& due = multirate ? sub.due_chunks : plan.element_chunks;
  if (!multirate) std::swap(s.f_int_prev, s.f_int);
  const auto nodes = static_cast<index_t>(m.x0.size());
  const auto all_chunks = static_cast<index_t>(plan.element_chunks.size());
  const auto chunks = static_cast<index_t>(due.size());
  plan.chunk_results.resize(due.size());
  const auto anp_chunks = static_cast<index_t>(plan.anp_node_chunks.size());
  const real dt = settings.dt;
  // Perfusion volumes and capsules first, serially: their corner slots join the gather below.
  const real surface_omega2 = compute_surface_forces(m, s);
  // One parallel region for the whole pass. Chunks are handed out statically: a thread then
  // gathers the nodes of roughly the elements it computed, whose corner forces are still in its
  // cache (dynamic hand-out measured 75 -> 88-94 ns per element-step on two threads, 100k-tet
  // Mooney-Rivlin ANP block, and gained nothing beside a busy process once threads wait
  // passively). Which thread runs a chunk changes nothing: each writes only its own slots.
#pragma omp parallel if (chunks > 1 || nodes >= parallel_threshold)
  {
    if (anp_chunks > 0) { // every element's volume: a due element's nodes average over all
#pragma omp for schedule(static)
      for (index_t c = 0; c < all_chunks; ++c) {
        const BlockRange& chunk = plan.element_chunks[c];
        const TetBlock& b = m.blocks[chunk.block];
        if (b.formulation == Formulation::tet4_anp)
          compute_chunk_volumes(b, chunk, s.x, settings.kernel, s.blocks[chunk.block]);
      }
#pragma omp for schedule(static)
      for (index_t c = 0; c < anp_chunks; ++c) {
        const BlockRange& chunk = plan.anp_node_chunks[c];
        average_chunk_jacobians(m.blocks[chunk.block], chunk, s.blocks[chunk.block]);
      }
    }
#pragma omp for schedule(static)
    for (index_t c = 0; c < chunks; ++c) {
      const BlockRange& chunk = due[c];
      ElementPassSettings own = settings;
      if (multirate) own.dt = sub.due_dt[c];
      plan.chunk_results[c] =
          compute_chunk_forces(m, chunk, s, own, s.blocks[chunk.block], s.corner_force);
    }
#pragma omp master
    if (clock) clock->lap(&PhaseSeconds::elements); // after the loop's barrier: all chunks done
      // The gather: each node sums its corners in a fixed, ascending order.
#pragma omp for schedule(static)
    for (index_t i = 0; i < nodes; ++i) {
      if (multirate && !sub.due(sub.node_level[i])) continue;
      Vec3 f = Vec3::Zero();
      for (index_t k = m.node_corner_offsets[i]; k < m.node_corner_offsets[i + 1]; ++k)
        f += s.corner_force[m.node_corners[k]];
      if (multirate) { // the node's own interval: twice the half step it last updated with
        s.f_int_prev[i] = s.f_int[i];
        s.f_int[i] = f;
        s.node_work[i] -= sub.half_before[i] * (s.f_int_prev[i] + f).dot(s.v[i]);
        continue;
      }
      s.f_int[i] = f;
      s.node_work[i] -= 0.5 * dt * (s.f_int_prev[i] + f).dot(s.v[i]);
    }
  }
  if (clock) clock->lap(&PhaseSeconds::gather_update);
  ElementPassResult result; // merged in chunk order
  for (const ElementPassResult& r : plan.chunk_results)
    result.merge(r);
  result.min_dt = combined_stable_dt(result.min_dt, surface_omega2);
  return result;
}

void erode_failed_elements(const Model& m, SolverState& s) {
  for (size_t b = 0; b < m.blocks.size(); ++b) {
    const TetBlock& block = m.blocks[b];
    BlockState& bs = s.blocks[b];
    const real density = m.materials[block.material].density;
    bool any = false;
    for (index_t e = 0; e < block.size(); ++e) {
      if (!bs.failed_now[e]) continue;
      any = true;
      bs.failed_now[e] = 0;
      bs.erosion_time[e] = s.time; // the pass at t_n found it failed
      const real dm = 0.25 * density * block.density_scale_of(e) * block.volume0[e];
      for (const index_t n : block.nodes[e]) {
        const real removed = std::min(dm, s.mass[n]);
        s.mass[n] -= removed;
        if (s.mass[n] < 1e-12 * dm) s.mass[n] = 0; // orphan node: it flies on unloaded
        s.energy.eroded_kinetic += 0.5 * removed * s.v[n].squaredNorm();
      }
      s.energy.eroded_mass += 4 * dm;
    }
    if (any && block.formulation == Formulation::tet4_anp) sum_nodal_reference_volumes(block, bs);
  }
}

void update_velocities(const Model& m, real dt_before, real dt_after, SolverState& s) {
  SubcycleState& sub = s.subcycle;
  const bool multirate = sub.on();
  s.energy.external_work += s.energy.pending_external_work;
  s.energy.pending_external_work = 0;
  const auto n = static_cast<index_t>(m.x0.size());
  const real alpha = m.run.mass_damping;
#pragma omp parallel for schedule(static) if (n >= parallel_threshold)
  for (index_t i = 0; i < n; ++i) {
    // Multi-rate: a node between its updates keeps its velocity (the slow node's linear
    // interpolation, rate_bins.hpp); at an update it steps over its own interval.
    real before = dt_before, after = dt_after;
    if (multirate) {
      const int level = sub.node_level[i];
      if (!sub.due(level)) { // between its updates it moves at its half-step velocity
        s.v_full[i] = s.v[i];
        continue;
      }
      before = sub.half_before[i];
      after = dt_after * real(1 << level);
    }
    if (m.node_rigid_body[i] >= 0 || s.mass[i] <= 0) {
      s.v_full[i] = s.v[i];
      continue;
    }
    const real h_v = before + after;
    const Vec3 a = (s.f_int[i] + s.f_contact[i]) / s.mass[i] + m.gravity_fraction(i) * m.gravity;
    if (alpha > 0) { // mass damping -alpha v, centred in time (decay exact to O(alpha dt)^3)
      const Vec3 v_old = s.v[i];
      const auto centred = [&](real h) {
        return Vec3(((1 - 0.5 * alpha * h) * v_old + h * a) / (1 + 0.5 * alpha * h));
      };
      s.v[i] = centred(h_v);
      s.v_full[i] = centred(before);
      // The work of the step's damping force, alpha m v_mid^2 dt; the part after t_n is booked
      // at the next step, so that the balance at t_n is synchronous.
      const real work = alpha * s.mass[i] * (0.5 * (v_old + s.v[i])).squaredNorm() * h_v;
      const real later = h_v > 0 ? work * after / h_v : 0;
      s.node_damping_work[i] += s.node_damping_pending[i] + work - later;
      s.node_damping_pending[i] = later;
      continue;
    }
    s.v_full[i] = s.v[i] + before * a;
    s.v[i] += h_v * a;
  }
  advance_rigid_momenta(m, dt_before, dt_after, s);
  apply_rigid_stops(m, dt_before, dt_after, s);
  const real t_half = s.time + dt_after; // t_{n+1/2}
  for (const NodeConstraint& c : m.constraints) {
    const Vec3 target_now = c.velocity_at(s.time);
    Vec3 target = c.velocity_at(t_half);
    for (const index_t i : c.nodes) {
      // Multi-rate: a held or driven node updates at its own rate, over its own interval.
      real before = dt_before, after = dt_after;
      if (multirate) {
        const int level = sub.node_level[i];
        if (!sub.due(level)) continue;
        before = sub.half_before[i];
        after = dt_after * real(1 << level);
        target = c.velocity_at(s.time + after);
      }
      for (int d = 0; d < 3; ++d) {
        if (!c.dofs[d]) continue;
        const real free_velocity = s.v[i][d];
        s.reaction[i][d] = s.mass[i] * (target[d] - free_velocity) / (before + after);
        s.v[i][d] = target[d];
        s.v_full[i][d] = target_now[d];
        // The reaction's impulse spans t_n - dt_before .. t_n + dt_after: book the work of the
        // first part now and the rest after t_n's outputs, so the balance is synchronous.
        const real power = s.reaction[i][d] * target_now[d];
        s.energy.external_work += power * before;
        s.energy.pending_external_work += power * after;
      }
    }
  }
  if (multirate) // each node's half step after t_n, where the next update starts
#pragma omp parallel for schedule(static) if (n >= parallel_threshold)
    for (index_t i = 0; i < n; ++i)
      if (const int level = sub.node_level[i]; sub.due(level))
        sub.half_before[i] = dt_after * real(1 << level);
}

void update_positions(const Model& m, real dt, SolverState& s) {
  const auto n = static_cast<index_t>(m.x0.size());
#pragma omp parallel for schedule(static) if (n >= parallel_threshold)
  for (index_t i = 0; i < n; ++i)
    if (m.node_rigid_body[i] < 0) s.x[i] += dt * s.v[i];
  move_rigid_bodies(m, dt, s);
}

} // namespace blunt
