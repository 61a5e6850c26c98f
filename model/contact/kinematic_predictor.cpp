#include "model/contact/kinematic_predictor.hpp"

#include "model/contact/broad_phase.hpp"
#include "model/contact/nearest_face.hpp"
#include "model/contact/pseudo_normal.hpp"
#include "model/contact/release_count.hpp"
#include "model/core/parallel.hpp"

namespace blunt {

LastHits take_last_hits(ContactSide& side) {
  LastHits last;
  for (const index_t k : side.active) {
    last.face.push_back(side.hits[k].face);
    last.nearest.push_back(side.hits[k].nearest);
    last.force.push_back(side.hits[k].face >= 0 ? side.hits[k].force : Vec3::Zero());
    side.hits[k] = ContactHit{};
  }
  return last;
}

Vec3 free_velocity(const Model& m, const SolverState& s, index_t n, real dt_v) {
  if (!(s.mass[n] > 0)) return s.v[n];
  return s.v[n] + dt_v * (s.f_int[n] + s.f_contact[n]) / s.mass[n] +
         dt_v * m.gravity_fraction(n) * m.gravity;
}

namespace {

// Remakes the side's nearest_candidates at the predicted positions xp where they are missing or
// the active slave nodes and the master's nodes have drifted, together, more than half the
// reach from where the lists were made: until then the nearest face among them is the nearest
// of all the candidates (faces_near_nearest), so the hits are those of the full lists, bit for
// bit, at a fraction of the distance tests.
void refresh_nearest_candidates(ContactSide& side, const ContactSurface& slave,
                                const ContactSurface& master, const std::vector<Vec3>& xp) {
  const std::vector<index_t>& slots = side.active;
  bool remake = side.nearest_candidates.offsets.size() != slots.size() + 1 ||
                side.nearest_master_x.size() != master.nodes.size();
  if (!remake) {
    real slave_drift = 0, master_drift = 0;
    for (size_t i = 0; i < slots.size(); ++i)
      slave_drift = std::max(slave_drift,
                             (xp[slave.nodes[slots[i]]] - side.nearest_slave_x[i]).squaredNorm());
    for (size_t j = 0; j < master.nodes.size(); ++j)
      master_drift =
          std::max(master_drift, (xp[master.nodes[j]] - side.nearest_master_x[j]).squaredNorm());
    remake = std::sqrt(slave_drift) + std::sqrt(master_drift) > 0.5 * side.nearest_reach;
  }
  if (!remake) return;
  side.nearest_candidates =
      faces_near_nearest(side.candidates, slots, slave, master, xp, side.nearest_reach);
  side.nearest_slave_x.clear();
  for (const index_t k : slots)
    side.nearest_slave_x.push_back(xp[slave.nodes[k]]);
  side.nearest_master_x.clear();
  for (const index_t n : master.nodes)
    side.nearest_master_x.push_back(xp[n]);
}

} // namespace

ClosestPointHit judge_closest_point(const Vec3& p, index_t nearest, index_t held,
                                    const ContactSurface& master, const std::vector<Vec3>& x) {
  ClosestPointHit hit;
  if (nearest < 0) return hit;
  const SurfacePoint sp = closest_surface_point(p, nearest, master, x);
  const real gap = (sp.point - p).norm();
  if (!sp.inside(p) || !(gap > 0)) return hit;
  if (gap > master.face_depth_limit[nearest]) {
    if (held >= 0) hit.verdict = ClosestPointVerdict::released;
    return hit;
  }
  if (is_released(held, p, -1, 0, master, x)) {
    hit.verdict = ClosestPointVerdict::released;
    return hit;
  }
  hit.verdict = ClosestPointVerdict::contact;
  hit.point = sp;
  hit.gap = gap;
  return hit;
}

std::vector<Vec3> predict_slave_hits(const Model& m, SolverState& s, const ContactSurface& slave,
                                     const ContactSurface& master, ContactSide& side,
                                     const LastHits& last, real dt_v, real dt,
                                     bool closest_point_gap) {
  const std::vector<index_t>& slots = side.active;
  const auto na = static_cast<index_t>(slots.size());
  std::vector<Vec3>& xp = s.contact.x_predicted;
  std::vector<Vec3> v_free(na);
  for (index_t i = 0; i < na; ++i) {
    const index_t n = slave.nodes[slots[i]];
    v_free[i] = free_velocity(m, s, n, dt_v);
    xp[n] = s.x[n] + dt * v_free[i];
  }
  refresh_nearest_candidates(side, slave, master, xp);
  const CandidateLists& nearest_lists = side.nearest_candidates;
  // Each slot writes only its own hit: the result does not depend on the thread count.
#pragma omp parallel for schedule(dynamic, 64) if (na >= parallel_threshold / 4)
  for (index_t i = 0; i < na; ++i) {
    const index_t k = slots[i], n = slave.nodes[k];
    ContactHit& hit = side.hits[k];
    if (!(s.mass[n] > 0)) continue; // an orphan node left by erosion
    const NearestFace nf =
        nearest_face(xp[n], n, i, nearest_lists, master, xp, AnyFace{}, last.nearest[i]);
    hit.nearest = nf.face;
    if (closest_point_gap) {
      // Inside by the pseudo-normal at the closest point, the gap to that point.
      const ClosestPointHit c = judge_closest_point(xp[n], nf.face, last.face[i], master, xp);
      hit.released = c.verdict == ClosestPointVerdict::released;
      if (c.verdict != ClosestPointVerdict::contact) continue;
      hit.face = nf.face;
      hit.weights = c.point.weights;
      hit.penetration = c.gap;
      hit.force = (c.point.point - xp[n]) / c.gap;
      continue;
    }
    hit.released = is_released(last.face[i], xp[n], nf.face, nf.depth(), master, xp);
    if (nf.face < 0 || !(nf.depth() > 0) || hit.released) continue;
    hit.face = nf.face;
    hit.weights = clipped_weights(nf.projection.weights);
    hit.penetration = nf.depth();
    hit.force = nf.projection.normal; // the normal, until the impulse is known
  }
  return v_free;
}

} // namespace blunt
