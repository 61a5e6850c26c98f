// The element pass for W elements at once, one per SIMD lane (lanes.hpp): gather the nodes of
// W elements into lanes, then F, cofactor, J, the law, spatial gradients, bulk viscosity, the
// stable step and the corner forces lane-wise, then write each lane's corner slots. The
// arithmetic is chunk_kernel's (element_forces.cpp) in the same order, so a lane gives the
// scalar kernel's bits; the batch-against-scalar test checks it.
//
// A batch with an eroded element or an inverted one (J <= 0, found before anything is written)
// is left whole to the scalar kernel, which diagnoses it (DeferredRanges), as is the tail of a
// chunk shorter than W. Failure by plastic strain is checked lane by lane, as the scalar kernel
// checks it (a failed lane is eroded, its stored energy booked, its forces zero); other failure
// criteria never come here, nor laws without a lane-wise update (model/materials/*_lanes.hpp).
//
// Internal linkage (see lanes.hpp): included only by element_batch_<isa>.cpp, after their
// `#pragma GCC target`.
#pragma once

#include "model/materials/elastic_lanes.hpp"
#include "model/materials/mooney_rivlin_lanes.hpp"
#include "model/materials/plastic_kinematic_lanes.hpp"
#include "model/materials/viscoelastic_lanes.hpp"
#include "model/solver/element_batch.hpp"

namespace blunt {
namespace {

// M v for a row-major lane matrix, as tet4::mul.
template <int W>
[[gnu::always_inline]] inline std::array<Lanes<W>, 3> lanes_mul(const LaneMat3<W>& A,
                                                                const std::array<Lanes<W>, 3>& v) {
  return {A[0] * v[0] + A[1] * v[1] + A[2] * v[2], A[3] * v[0] + A[4] * v[1] + A[5] * v[2],
          A[6] * v[0] + A[7] * v[1] + A[8] * v[2]};
}

template <int W>
[[gnu::always_inline]] inline Lanes<W> lanes_dot(const std::array<Lanes<W>, 3>& a,
                                                 const std::array<Lanes<W>, 3>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

template <int W, class Law, bool averaged_pressure>
ElementPassResult batch_kernel(const Law& law, typename Law::State* states, const BatchChunk& c,
                               DeferredRanges& deferred) {
  using V = Lanes<W>;
  using Vec = std::array<V, 3>;
  const real q1_sq = c.q1_sq, q2 = c.q2;
  V min_dt = broadcast<W>(std::numeric_limits<real>::infinity());
  Mask<W> non_finite{};
  long failed_count = 0;
  index_t e0 = c.first;
  for (; e0 + W <= c.last; e0 += W) {
    bool all_alive = true;
    for (int l = 0; l < W; ++l)
      all_alive = all_alive && c.alive[e0 + l];
    if (!all_alive) {
      deferred.add(e0, e0 + W);
      continue;
    }
    const std::array<index_t, 4>* conn = c.nodes + e0;
    // Node positions and velocities of the W elements, one element per lane.
    std::array<Vec, 4> xa, va;
    for (int a = 0; a < 4; ++a)
      for (int d = 0; d < 3; ++d) {
        const auto node = [&](int l) {
          return 3 * static_cast<size_t>(conn[l][a]) + static_cast<size_t>(d);
        };
        xa[a][d] = make_lanes<W>([&](int l) { return c.x[node(l)]; });
        va[a][d] = make_lanes<W>([&](int l) { return c.v[node(l)]; });
      }
    std::array<Vec, 3> g0; // dN1/dX, dN2/dX, dN3/dX
    const real* g = c.grad_N0 + 9 * static_cast<size_t>(e0);
    for (int k = 0; k < 9; ++k)
      g0[k / 3][k % 3] = make_lanes<W>([&](int l) { return g[9 * l + k]; });

    // F = sum_a x_a (x) grad N_a (tet4::nodal_gradient), its cofactor J F^-T and J.
    LaneMat3<W> F;
    {
      Vec d1, d2, d3;
      for (int i = 0; i < 3; ++i) {
        d1[i] = xa[1][i] - xa[0][i];
        d2[i] = xa[2][i] - xa[0][i];
        d3[i] = xa[3][i] - xa[0][i];
      }
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          F[3 * i + j] = d1[i] * g0[0][j] + d2[i] * g0[1][j] + d3[i] * g0[2][j];
    }
    LaneMat3<W> cof; // tet4::cofactor
    cof[0] = F[4] * F[8] - F[5] * F[7];
    cof[1] = F[5] * F[6] - F[3] * F[8];
    cof[2] = F[3] * F[7] - F[4] * F[6];
    cof[3] = F[2] * F[7] - F[1] * F[8];
    cof[4] = F[0] * F[8] - F[2] * F[6];
    cof[5] = F[1] * F[6] - F[0] * F[7];
    cof[6] = F[1] * F[5] - F[2] * F[4];
    cof[7] = F[2] * F[3] - F[0] * F[5];
    cof[8] = F[0] * F[4] - F[1] * F[3];
    const V J = F[0] * cof[0] + F[3] * cof[3] + F[6] * cof[6]; // column 0 of F . column 0 of cof
    if (any<W>(!(J > 0))) {
      deferred.add(e0, e0 + W);
      continue;
    }
    V J_vol = J;
    if constexpr (averaged_pressure) {
      const std::array<index_t, 4>* local = c.local_nodes + e0;
      J_vol = 0.25 * make_lanes<W>([&](int l) {
                return c.nodal_J[local[l][0]] + c.nodal_J[local[l][1]] + c.nodal_J[local[l][2]] +
                       c.nodal_J[local[l][3]];
              });
    }

    LaneLawOutput<W> out;
    update_lanes<W>(law, F, J_vol, c.dt, states + e0, out);
    const V J_prev = load<W>(c.J + e0);
    store<W>(c.J + e0, J);

    const V V0 = load<W>(c.volume0 + e0);
    const V volume = V0 * J;
    // Spatial gradients grad_x N_a = F^-T grad_X N_a: div v, smallest altitude, corner forces.
    const V inv_J = 1 / J;
    LaneMat3<W> F_invT;
    for (int k = 0; k < 9; ++k)
      F_invT[k] = cof[k] * inv_J;
    std::array<Vec, 4> gx;
    gx[1] = lanes_mul<W>(F_invT, g0[0]);
    gx[2] = lanes_mul<W>(F_invT, g0[1]);
    gx[3] = lanes_mul<W>(F_invT, g0[2]);
    for (int i = 0; i < 3; ++i)
      gx[0][i] = -(gx[1][i] + gx[2][i] + gx[3][i]);
    const V div_v = lanes_dot<W>(va[0], gx[0]) + lanes_dot<W>(va[1], gx[1]) +
                    lanes_dot<W>(va[2], gx[2]) + lanes_dot<W>(va[3], gx[3]);
    const V l = 1 / lanes_sqrt<W>(lanes_max<W>(
                        lanes_max<W>(lanes_dot<W>(gx[0], gx[0]), lanes_dot<W>(gx[1], gx[1])),
                        lanes_max<W>(lanes_dot<W>(gx[2], gx[2]), lanes_dot<W>(gx[3], gx[3]))));

    // Bulk viscosity and stable step (LS-DYNA theory manual), as in chunk_kernel.
    V scale = broadcast<W>(1), c_wave = out.wave_speed;
    if (c.density_scale) {
      scale = load<W>(c.density_scale + e0);
      c_wave = scale == 1 ? out.wave_speed : out.wave_speed / lanes_sqrt<W>(scale);
    }
    const Mask<W> compressing = div_v < 0;
    const V rho = c.density * scale / J;
    const V q = compressing ? rho * l * (q1_sq * l * div_v * div_v - q2 * c_wave * div_v) : V{};
    const V Q = compressing ? q2 * c_wave + q1_sq * l * (-div_v) : V{};
    const V dt_e = l / (Q + lanes_sqrt<W>(Q * Q + c_wave * c_wave));
    const Mask<W> collapsed = dt_e < c.collapse_dt; // crushed: it erodes and sets no step
    const V dt_kept = collapsed ? broadcast<W>(std::numeric_limits<real>::infinity()) : dt_e;
    min_dt = lanes_min<W>(min_dt, dt_kept);
    if (c.stable_dt) store<W>(c.stable_dt + e0, dt_kept);
    const V q_prev = load<W>(c.bulk_q + e0);
    store<W>(c.bulk_viscous_work + e0,
             load<W>(c.bulk_viscous_work + e0) + 0.5 * (q_prev + q) * V0 * (J_prev - J));
    store<W>(c.bulk_q + e0, q);
    const V dissipated = load<W>(c.dissipated + e0);
    store<W>(c.dissipated + e0,
             out.dissipation != 0 ? dissipated + out.dissipation * V0 : dissipated);
    const Mask<W> failed = (out.plastic_strain >= c.failure_plastic_strain) | collapsed;
    if (any<W>(failed))
      for (int l = 0; l < W; ++l)
        if (failed[l]) {
          c.alive[e0 + l] = 0;
          c.failed_now[e0 + l] = 1;
          c.eroded_energy[e0 + l] = out.stored_energy[l] * V0[l];
          ++failed_count;
        }

    // f_a = -v sigma grad_x N_a, sigma = Cauchy stress - q I; f_0 = -(f_1 + f_2 + f_3).
    LaneSym6<W> sigma = out.cauchy;
    for (int k = 0; k < 3; ++k)
      sigma[k] -= q;
    for (int k = 0; k < 6; ++k) // inf - inf and NaN - NaN are NaN; a failed lane is not checked
      non_finite |= ~failed & !(sigma[k] - sigma[k] == 0);
    const V minus_volume = -volume;
    LaneMat3<W> A;
    A[0] = minus_volume * sigma[0], A[4] = minus_volume * sigma[1];
    A[8] = minus_volume * sigma[2];
    A[5] = A[7] = minus_volume * sigma[3];
    A[2] = A[6] = minus_volume * sigma[4];
    A[1] = A[3] = minus_volume * sigma[5];
    std::array<Vec, 4> cf;
    cf[1] = lanes_mul<W>(A, gx[1]);
    cf[2] = lanes_mul<W>(A, gx[2]);
    cf[3] = lanes_mul<W>(A, gx[3]);
    for (int i = 0; i < 3; ++i)
      cf[0][i] = -(cf[1][i] + cf[2][i] + cf[3][i]);
    for (int l = 0; l < W; ++l) {
      real* slot = c.corner_force + 12 * static_cast<size_t>(e0 + l);
      for (int a = 0; a < 4; ++a)
        for (int d = 0; d < 3; ++d)
          slot[3 * a + d] = failed[l] ? 0.0 : cf[a][d][l];
    }

    if (c.store_outputs) // Cauchy stress (xx, yy, zz, xy, yz, xz), without the viscous q
      for (int l = 0; l < W; ++l) {
        if (failed[l]) continue;
        real* out6 = c.cauchy + 6 * static_cast<size_t>(e0 + l);
        out6[0] = out.cauchy[0][l], out6[1] = out.cauchy[1][l], out6[2] = out.cauchy[2][l];
        out6[3] = out.cauchy[5][l], out6[4] = out.cauchy[3][l], out6[5] = out.cauchy[4][l];
        c.plastic_strain[e0 + l] = out.plastic_strain[l];
      }
  }
  if (e0 < c.last) deferred.add(e0, c.last);

  ElementPassResult r;
  for (int l = 0; l < W; ++l)
    r.min_dt = std::min(r.min_dt, min_dt[l]);
  r.non_finite = any<W>(non_finite);
  r.failed = failed_count;
  return r;
}

// First half of the locking-free tet, W elements at once: the current volume of each element of
// the chunk (0 once eroded), tet4::signed_volume's arithmetic, (x1 - x0) . ((x2 - x0) x
// (x3 - x0)) / 6, in its order.
template <int W> void batch_volumes(const BatchChunk& c, real* volume) {
  const auto tet_volume = [&](index_t e, const auto& coordinate) {
    std::array<std::array<decltype(coordinate(e, 0, 0)), 3>, 3> d; // x1 - x0, x2 - x0, x3 - x0
    for (int a = 0; a < 3; ++a)
      for (int i = 0; i < 3; ++i)
        d[a][i] = coordinate(e, a + 1, i) - coordinate(e, 0, i);
    const auto& [p, q, r] = d;
    return (p[0] * (q[1] * r[2] - q[2] * r[1]) + p[1] * (q[2] * r[0] - q[0] * r[2]) +
            p[2] * (q[0] * r[1] - q[1] * r[0])) /
           6;
  };
  const auto node_lanes = [&](index_t e0, int a, int i) {
    return make_lanes<W>(
        [&](int l) { return c.x[3 * static_cast<size_t>(c.nodes[e0 + l][a]) + i]; });
  };
  const auto node_scalar = [&](index_t e, int a, int i) {
    return c.x[3 * static_cast<size_t>(c.nodes[e][a]) + static_cast<size_t>(i)];
  };
  index_t e0 = c.first;
  for (; e0 + W <= c.last; e0 += W) {
    const Mask<W> alive = make_lanes<W>([&](int l) { return real(c.alive[e0 + l]); }) != 0;
    store<W>(volume + e0, alive ? tet_volume(e0, node_lanes) : Lanes<W>{});
  }
  for (; e0 < c.last; ++e0)
    volume[e0] = c.alive[e0] ? tet_volume(e0, node_scalar) : 0;
}

template <int W, class Law>
ElementPassResult batch_kernel(const Law& law, typename Law::State* states, const BatchChunk& c,
                               DeferredRanges& deferred) {
  return c.averaged_pressure ? batch_kernel<W, Law, true>(law, states, c, deferred)
                             : batch_kernel<W, Law, false>(law, states, c, deferred);
}

} // namespace
} // namespace blunt
