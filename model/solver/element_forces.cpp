#include "model/solver/element_forces.hpp"

#include "model/core/principal_strain.hpp"
#include "model/elements/tet4.hpp"

#include <cmath>

namespace blunt {

// Averaged nodal pressure tetrahedron (Bonet & Burton 1998, Commun. Numer. Meth. Engng 14:437):
// each node's Jacobian is the ratio of current to reference volume of the (alive) elements of
// the block around it, and an element's volumetric Jacobian is the mean of its nodes'. The
// deviatoric response stays element-wise, so only the volumetric constraint is relaxed.
void compute_chunk_volumes(const TetBlock& b, const BlockRange& chunk, const std::vector<Vec3>& x,
                           BlockState& s) {
  for (index_t e = chunk.first; e < chunk.last; ++e) {
    const auto& c = b.nodes[e];
    s.current_volume[e] = s.alive[e] ? tet4::signed_volume(x[c[0]], x[c[1]], x[c[2]], x[c[3]]) : 0;
  }
}

void average_chunk_jacobians(const TetBlock& b, const BlockRange& nodes, BlockState& s) {
  for (index_t a = nodes.first; a < nodes.last; ++a) {
    real v = 0; // eroded elements hold a current volume of 0
    for (index_t k = b.local_node_elem_offsets[a]; k < b.local_node_elem_offsets[a + 1]; ++k)
      v += s.current_volume[b.local_node_elems[k]];
    const real v0 = s.nodal_volume0[a];
    s.nodal_J[b.local_to_global[a]] = v0 > 0 ? v / v0 : 1;
  }
}

void sum_nodal_reference_volumes(const TetBlock& b, BlockState& s) {
  const auto local_count = static_cast<index_t>(b.local_to_global.size());
  s.nodal_volume0.assign(static_cast<size_t>(local_count), 0);
  for (index_t a = 0; a < local_count; ++a)
    for (index_t k = b.local_node_elem_offsets[a]; k < b.local_node_elem_offsets[a + 1]; ++k) {
      const index_t e = b.local_node_elems[k];
      if (s.alive[e]) s.nodal_volume0[a] += b.volume0[e];
    }
}

ElementPassPlan make_element_pass_plan(const Model& model) {
  ElementPassPlan plan;
  const auto cut = [](int block, index_t count, index_t size, std::vector<BlockRange>& into) {
    for (index_t first = 0; first < count; first += size)
      into.push_back({block, first, std::min(count, first + size)});
  };
  for (size_t b = 0; b < model.blocks.size(); ++b) {
    const TetBlock& block = model.blocks[b];
    cut(static_cast<int>(b), block.size(), element_chunk_size, plan.element_chunks);
    if (block.formulation == Formulation::tet4_anp)
      cut(static_cast<int>(b), static_cast<index_t>(block.local_to_global.size()), node_chunk_size,
          plan.anp_node_chunks);
  }
  plan.chunk_results.resize(plan.element_chunks.size());
  return plan;
}

namespace {

// The kernel's steps for one element, each inlined into the monomorphic chunk loop (g++ stops
// inlining small functions inside a large kernel unless told to).
#define BLUNT_INLINE [[gnu::always_inline]] inline

// Geometry of one element at the current positions.
struct ElementKinematics {
  Mat3 F;                 // deformation gradient
  real J = 0;             // det F
  std::array<Vec3, 4> gx; // spatial shape gradients grad_x N_a
  real div_v = 0;         // tr D
  real length = 0;        // smallest altitude
};

// F and J; false when the element is inverted (J <= 0 or not a number).
BLUNT_INLINE bool deformation(const std::array<Vec3, 4>& xa, const tet4::ShapeGradients& g0,
                              ElementKinematics& k, Mat3& cof) {
  k.F = tet4::nodal_gradient(xa, g0);
  cof = tet4::cofactor(k.F); // J F^-T
  k.J = k.F.col(0).dot(cof.col(0));
  return k.J > 0;
}

// Spatial shape gradients grad_x N_a = F^-T grad_X N_a. They give the divergence of the velocity
// (tr D = sum_a v_a . grad_x N_a), the smallest altitude (1 / max_a |grad_x N_a|, since N_a falls
// from 1 to 0 across the altitude from node a) and the corner forces.
BLUNT_INLINE void spatial_gradients(const Mat3& cof, const tet4::ShapeGradients& g0,
                                    const std::array<Vec3, 4>& va, ElementKinematics& k) {
  const Mat3 F_invT = cof * (1 / k.J); // one division, not nine
  auto& gx = k.gx;
  gx[1] = tet4::mul(F_invT, g0[0]);
  gx[2] = tet4::mul(F_invT, g0[1]);
  gx[3] = tet4::mul(F_invT, g0[2]);
  gx[0] = -(gx[1] + gx[2] + gx[3]);
  k.div_v = va[0].dot(gx[0]) + va[1].dot(gx[1]) + va[2].dot(gx[2]) + va[3].dot(gx[3]);
  k.length = 1 / std::sqrt(std::max(std::max(gx[0].squaredNorm(), gx[1].squaredNorm()),
                                    std::max(gx[2].squaredNorm(), gx[3].squaredNorm())));
}

// Bulk viscosity (LS-DYNA theory manual, solid elements): for a compressing element,
// q = rho l (Q1^2 l d^2 - Q2 c d) with d = tr(D) < 0; the stable step shrinks to
// l / (Q + sqrt(Q^2 + c^2)), Q = Q2 c + Q1^2 l |d|.
struct BulkViscosity {
  real q = 0;         // viscous pressure, Pa
  real stable_dt = 0; // before the safety factor
};

BLUNT_INLINE BulkViscosity bulk_viscosity(const ElementKinematics& k, real rho0, real c, real q1_sq,
                                          real q2) {
  real q = 0, Q = 0;
  if (k.div_v < 0) {
    const real rho = rho0 / k.J;
    const real l = k.length, d = k.div_v;
    q = rho * l * (q1_sq * l * d * d - q2 * c * d);
    Q = q2 * c + q1_sq * l * (-d);
  }
  return {q, k.length / (Q + std::sqrt(Q * Q + c * c))};
}

// f_a = -v sigma grad_x N_a with sigma = cauchy - q I; false when the stress is not finite.
BLUNT_INLINE bool corner_forces(const Mat3& cauchy, real q, real volume, const ElementKinematics& k,
                                Vec3* cf) {
  Mat3 sigma = cauchy;
  sigma.diagonal().array() -= q;
  const Mat3 A = -volume * sigma;
  cf[1] = tet4::mul(A, k.gx[1]);
  cf[2] = tet4::mul(A, k.gx[2]);
  cf[3] = tet4::mul(A, k.gx[3]);
  cf[0] = -(cf[1] + cf[2] + cf[3]);
  return sigma.allFinite();
}

BLUNT_INLINE void zero_corners(Vec3* cf) {
  cf[0] = cf[1] = cf[2] = cf[3] = Vec3::Zero();
}

BLUNT_INLINE bool fails(const FailureCriterion& failure, const LawOutput& out, const Mat3& F) {
  if (!failure.active()) return false;
  const real mps = failure.kind == FailureCriterion::Kind::max_principal_strain
                       ? max_principal_log_strain(F)
                       : 0;
  return failure.failed(out, mps);
}

BLUNT_INLINE void erode(index_t e, const LawOutput& out, real V0, BlockState& s) {
  s.alive[e] = 0;
  s.failed_now[e] = 1;
  s.eroded_energy[e] = out.stored_energy * V0;
}

BLUNT_INLINE void store_outputs(index_t e, const LawOutput& out, BlockState& s) {
  s.cauchy[e] = {out.cauchy(0, 0), out.cauchy(1, 1), out.cauchy(2, 2),
                 out.cauchy(0, 1), out.cauchy(1, 2), out.cauchy(0, 2)};
  s.plastic_strain[e] = out.plastic_strain;
}

// One chunk of one block with a known law and formulation: no virtual call, no allocation.
template <class Law, bool averaged_pressure>
ElementPassResult chunk_kernel(const Law& law, std::vector<typename Law::State>& law_states,
                               const TetBlock& b, const BlockRange& chunk, const Material& mat,
                               const SolverState& kin, const ElementPassSettings& set,
                               BlockState& s, std::vector<Vec3>& corner_force) {
  const real q1_sq = set.bulk_quadratic * set.bulk_quadratic;
  ElementPassResult r;
  for (index_t e = chunk.first; e < chunk.last; ++e) {
    Vec3* cf = &corner_force[static_cast<size_t>(b.first_corner) + 4 * static_cast<size_t>(e)];
    if (!s.alive[e]) {
      zero_corners(cf);
      continue;
    }
    const auto& conn = b.nodes[e];
    const std::array<Vec3, 4> xa{kin.x[conn[0]], kin.x[conn[1]], kin.x[conn[2]], kin.x[conn[3]]};
    ElementKinematics k;
    Mat3 cof;
    if (!deformation(xa, b.grad_N0[e], k, cof)) {
      r.inverted = std::min(r.inverted, e);
      zero_corners(cf);
      continue;
    }
    real J_vol = k.J;
    if constexpr (averaged_pressure)
      J_vol = 0.25 *
              (s.nodal_J[conn[0]] + s.nodal_J[conn[1]] + s.nodal_J[conn[2]] + s.nodal_J[conn[3]]);
    LawOutput out;
    law.update(LawInput{k.F, J_vol, set.dt}, law_states[e], out);

    const std::array<Vec3, 4> va{kin.v[conn[0]], kin.v[conn[1]], kin.v[conn[2]], kin.v[conn[3]]};
    spatial_gradients(cof, b.grad_N0[e], va, k);
    const real scale = b.density_scale_of(e);
    const real c = scale == 1 ? out.wave_speed : out.wave_speed / std::sqrt(scale);
    const BulkViscosity bulk = bulk_viscosity(k, mat.density * scale, c, q1_sq, set.bulk_linear);
    r.min_dt = std::min(r.min_dt, bulk.stable_dt);

    // Work of the viscous pressure over the step, by the trapezoid rule like the nodal work.
    const real V0 = b.volume0[e];
    s.bulk_viscous_work[e] += 0.5 * (s.bulk_q[e] + bulk.q) * V0 * (s.J[e] - k.J);
    s.bulk_q[e] = bulk.q;
    s.J[e] = k.J;
    if (out.dissipation_increment != 0) s.dissipated[e] += out.dissipation_increment * V0;

    if (fails(mat.failure, out, k.F)) {
      erode(e, out, V0, s);
      ++r.failed;
      zero_corners(cf);
      continue;
    }
    if (!corner_forces(out.cauchy, bulk.q, V0 * k.J, k, cf)) r.non_finite = true;
    if (set.store_outputs) store_outputs(e, out, s);
  }
  return r;
}

#undef BLUNT_INLINE

} // namespace

ElementPassResult compute_chunk_forces(const Model& model, const BlockRange& chunk,
                                       const SolverState& kin, const ElementPassSettings& settings,
                                       BlockState& s, std::vector<Vec3>& corner_force) {
  const TetBlock& b = model.blocks[chunk.block];
  const Material& mat = model.materials[b.material];
  const bool averaged = b.formulation == Formulation::tet4_anp;
  ElementPassResult r = std::visit(
      [&](const auto& law) {
        using Law = std::decay_t<decltype(law)>;
        auto& states = std::get<std::vector<typename Law::State>>(s.law_states);
        return averaged ? chunk_kernel<Law, true>(law, states, b, chunk, mat, kin, settings, s,
                                                  corner_force)
                        : chunk_kernel<Law, false>(law, states, b, chunk, mat, kin, settings, s,
                                                   corner_force);
      },
      *mat.law);
  if (r.inverted != std::numeric_limits<index_t>::max())
    r.inverted += model.block_tet_offset[chunk.block];
  return r;
}

AnyLawStates make_law_states(const AnyLaw& law, index_t elements) {
  return std::visit(
      [&](const auto& l) -> AnyLawStates {
        using Law = std::decay_t<decltype(l)>;
        return std::vector<typename Law::State>(static_cast<size_t>(elements));
      },
      law);
}

} // namespace blunt
