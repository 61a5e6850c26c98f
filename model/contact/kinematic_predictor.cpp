#include "model/contact/kinematic_predictor.hpp"

#include "model/contact/nearest_face.hpp"
#include "model/contact/release_count.hpp"
#include "model/core/parallel.hpp"

namespace blunt {

LastHits take_last_hits(ContactSide& side) {
  LastHits last;
  for (const index_t k : side.active) {
    last.face.push_back(side.hits[k].face);
    last.nearest.push_back(side.hits[k].nearest);
    side.hits[k] = ContactHit{};
  }
  return last;
}

Vec3 free_velocity(const Model& m, const SolverState& s, index_t n, real dt_v) {
  if (!(s.mass[n] > 0)) return s.v[n];
  return s.v[n] + dt_v * (s.f_int[n] + s.f_contact[n]) / s.mass[n] +
         dt_v * m.gravity_fraction(n) * m.gravity;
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
  // Each slot writes only its own hit: the result does not depend on the thread count.
#pragma omp parallel for schedule(dynamic, 64) if (na >= parallel_threshold / 4)
  for (index_t i = 0; i < na; ++i) {
    const index_t k = slots[i], n = slave.nodes[k];
    ContactHit& hit = side.hits[k];
    if (!(s.mass[n] > 0)) continue; // an orphan node left by erosion
    const NearestFace nf =
        nearest_face(xp[n], n, k, side.candidates, master, xp, AnyFace{}, last.nearest[i]);
    hit.nearest = nf.face;
    // With closest-point gaps, a node whose foot falls beside the face (off its edges by more
    // than face_reach) is not behind it, whatever its depth behind the plane (as the penalty).
    if (closest_point_gap && nf.face >= 0 && !over_face(nf.projection)) continue;
    hit.released = is_released(last.face[i], xp[n], nf.face, nf.depth(), master, xp);
    if (nf.face < 0 || !(nf.depth() > 0) || hit.released) continue;
    hit.face = nf.face;
    hit.weights = clipped_weights(nf.projection.weights);
    hit.penetration = nf.depth();
    hit.force = nf.projection.normal; // the normal, until the impulse is known
    if (closest_point_gap && nf.projection.min_weight() < 0) {
      const auto& f = master.faces[nf.face];
      const Vec3 to_face = closest_point_on_triangle(xp[n], xp[f[0]], xp[f[1]], xp[f[2]]) - xp[n];
      const real gap = to_face.norm();
      if (!(gap > 0)) {
        hit.face = -1;
        continue;
      }
      hit.penetration = gap;
      hit.force = to_face / gap;
    }
  }
  return v_free;
}

} // namespace blunt
