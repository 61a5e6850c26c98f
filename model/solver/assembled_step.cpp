#include "model/solver/assembled_step.hpp"

#include "model/elements/tet_quality.hpp"
#include "model/solver/step_phases.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <random>

namespace blunt {
namespace {

// The degrees of freedom the run integrates: deformable nodes with mass, less the components a
// constraint holds (fixed or prescribed). Rigid nodes move as bodies and are held here.
std::vector<std::array<bool, 3>> free_dofs(const Model& m) {
  std::vector<std::array<bool, 3>> free(m.x0.size(), {true, true, true});
  for (size_t n = 0; n < m.x0.size(); ++n)
    if (!(m.mass[n] > 0) || m.node_rigid_body[n] >= 0) free[n] = {false, false, false};
  for (const NodeConstraint& c : m.constraints)
    for (const index_t n : c.nodes)
      for (int d = 0; d < 3; ++d)
        if (c.dofs[d]) free[n][d] = false;
  return free;
}

real dot(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  real s = 0;
  for (size_t i = 0; i < a.size(); ++i)
    s += a[i].dot(b[i]);
  return s;
}

// y = A q = M^-1/2 K M^-1/2 q, K u from the element pass: -(f_int(x0 + eps u) - f_int(x0)) / eps,
// eps so that the largest nodal displacement is a millionth of the model's smallest element
// length (strains near 1e-6: linear, yet far above rounding).
class StiffnessProduct {
public:
  StiffnessProduct(const Model& m, real dt)
      : m_(m), free_(free_dofs(m)), s_(initial_state(m)), inv_sqrt_mass_(m.x0.size(), 0) {
    settings_.dt = dt;
    settings_.bulk_quadratic = 0; // bulk viscosity damps; omega_max is that of the undamped model
    settings_.bulk_linear = 0;
    for (size_t n = 0; n < m.x0.size(); ++n)
      if (m.mass[n] > 0) inv_sqrt_mass_[n] = 1 / std::sqrt(m.mass[n]);
    displacement_ = std::numeric_limits<real>::infinity();
    for (const PartSummary& p : m.summary.parts)
      if (p.min_length > 0) displacement_ = std::min(displacement_, 1e-6 * p.min_length);
    if (!std::isfinite(displacement_)) displacement_ = 1e-9;
    for (const BlockState& b : s_.blocks)
      pristine_.push_back(b.law_states);
    compute_internal_forces(m_, s_, settings_);
    f0_ = s_.f_int;
    corner0_ = s_.corner_force;
  }

  void mask(std::vector<Vec3>& q) const {
    for (size_t n = 0; n < q.size(); ++n)
      for (int d = 0; d < 3; ++d)
        if (!free_[n][d]) q[n][d] = 0;
  }

  void apply(const std::vector<Vec3>& q, std::vector<Vec3>& y) {
    real largest = 0;
    for (size_t n = 0; n < q.size(); ++n)
      largest = std::max(largest, inv_sqrt_mass_[n] * q[n].lpNorm<Eigen::Infinity>());
    y.assign(q.size(), Vec3::Zero());
    if (!(largest > 0)) return;
    const real eps = displacement_ / largest;
    for (size_t n = 0; n < q.size(); ++n)
      s_.x[n] = m_.x0[n] + eps * inv_sqrt_mass_[n] * q[n];
    for (size_t b = 0; b < s_.blocks.size(); ++b) // laws with history start from t = 0 again
      s_.blocks[b].law_states = pristine_[b];
    compute_internal_forces(m_, s_, settings_);
    for (size_t n = 0; n < q.size(); ++n)
      y[n] = -(s_.f_int[n] - f0_[n]) * (inv_sqrt_mass_[n] / eps);
    mask(y);
  }

  // Share of each part's elements in u^T K u of the last product's q (u = M^-1/2 q): each
  // element's corner forces less those at x0, dotted with its nodes' displacements.
  // `peak`: the topology id of the element holding the most.
  std::vector<real> part_strain_energy(const std::vector<Vec3>& q, index_t& peak) const {
    std::vector<real> energy(m_.parts.size(), 0);
    real largest = -1;
    for (size_t bi = 0; bi < m_.blocks.size(); ++bi) {
      const TetBlock& b = m_.blocks[bi];
      for (index_t e = 0; e < b.size(); ++e) {
        real element = 0;
        for (int k = 0; k < 4; ++k) {
          const auto slot = static_cast<size_t>(b.first_corner) + 4 * static_cast<size_t>(e) + k;
          const auto n = static_cast<size_t>(b.nodes[e][k]);
          element -= (s_.corner_force[slot] - corner0_[slot]).dot(inv_sqrt_mass_[n] * q[n]);
        }
        energy[static_cast<size_t>(b.part)] += element;
        if (element > largest) {
          largest = element;
          peak = m_.block_tet_offset[bi] + e;
        }
      }
    }
    real total = 0;
    for (const real e : energy)
      total += e;
    for (real& e : energy)
      e = total > 0 ? e / total : 0;
    return energy;
  }

private:
  const Model& m_;
  std::vector<std::array<bool, 3>> free_;
  SolverState s_;
  std::vector<real> inv_sqrt_mass_;
  std::vector<AnyLawStates> pristine_;
  std::vector<Vec3> f0_, corner0_;
  ElementPassSettings settings_;
  real displacement_ = 0;
};

// The part whose elements give each node most of its (mass-scaled) mass; -1 for a node no
// deformable element uses.
std::vector<int> heaviest_part(const Model& m) {
  std::vector<int> owner(m.x0.size(), -1);
  std::vector<real> best(m.x0.size(), 0), here(m.x0.size(), 0);
  for (const TetBlock& b : m.blocks) {
    const real density = m.materials[b.material].density;
    for (index_t e = 0; e < b.size(); ++e)
      for (const index_t n : b.nodes[e])
        here[n] += 0.25 * density * b.density_scale_of(e) * b.volume0[e];
    for (const index_t n : b.local_to_global) {
      if (here[n] > best[n]) {
        best[n] = here[n];
        owner[n] = b.part;
      }
      here[n] = 0;
    }
  }
  return owner;
}

std::vector<Vec3> start_vector(const StiffnessProduct& product, size_t nodes) {
  std::mt19937_64 random(20261221);
  std::uniform_real_distribution<real> uniform(-1, 1);
  std::vector<Vec3> q(nodes);
  for (Vec3& v : q)
    for (int d = 0; d < 3; ++d)
      v[d] = uniform(random);
  product.mask(q);
  const real norm = std::sqrt(dot(q, q));
  for (Vec3& v : q)
    v /= norm;
  return q;
}

// One Lanczos run (three-term recurrence, no reorthogonalisation: the extreme Ritz value is
// accurate without it). With `ritz` given, accumulates sum_j ritz[j] q_j into `vector`.
void lanczos(StiffnessProduct& product, size_t nodes, int steps, std::vector<real>& alpha,
             std::vector<real>& beta, const Eigen::VectorXd* ritz, std::vector<Vec3>* vector) {
  std::vector<Vec3> q = start_vector(product, nodes), q_prev(nodes, Vec3::Zero()), w;
  alpha.clear();
  beta.clear();
  if (vector) vector->assign(nodes, Vec3::Zero());
  for (int j = 0; j < steps; ++j) {
    if (vector)
      for (size_t n = 0; n < nodes; ++n)
        (*vector)[n] += (*ritz)[j] * q[n];
    product.apply(q, w);
    const real b_prev = beta.empty() ? 0 : beta.back();
    for (size_t n = 0; n < nodes; ++n)
      w[n] -= b_prev * q_prev[n];
    const real a = dot(w, q);
    for (size_t n = 0; n < nodes; ++n)
      w[n] -= a * q[n];
    alpha.push_back(a);
    const real b = std::sqrt(dot(w, w));
    if (j + 1 == steps || !(b > 1e-12 * std::abs(a))) break; // an invariant subspace: exact
    beta.push_back(b);
    q_prev.swap(q);
    for (size_t n = 0; n < nodes; ++n)
      q[n] = w[n] / b;
  }
}

} // namespace

AssembledStep estimate_assembled_step(const Model& m, real dt, int iterations) {
  AssembledStep out;
  const size_t nodes = m.x0.size();
  if (m.blocks.empty() || nodes == 0) return out;
  StiffnessProduct product(m, dt);
  std::vector<real> alpha, beta;
  lanczos(product, nodes, iterations, alpha, beta, nullptr, nullptr);
  const auto k = static_cast<Eigen::Index>(alpha.size());
  Eigen::VectorXd diagonal(k), off(std::max<Eigen::Index>(k - 1, 0));
  for (Eigen::Index i = 0; i < k; ++i)
    diagonal[i] = alpha[static_cast<size_t>(i)];
  for (Eigen::Index i = 0; i + 1 < k; ++i)
    off[i] = beta[static_cast<size_t>(i)];
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> tridiagonal;
  tridiagonal.computeFromTridiagonal(diagonal, off);
  const real lambda = tridiagonal.eigenvalues()[k - 1]; // ascending
  out.iterations = static_cast<int>(k);
  if (!(lambda > 0)) return out;
  out.omega_max = std::sqrt(lambda);
  out.critical_dt = 2 / out.omega_max;

  // Second pass: the Ritz vector, then its residual and where its energy lies.
  const Eigen::VectorXd ritz = tridiagonal.eigenvectors().col(k - 1);
  std::vector<Vec3> y, ay;
  lanczos(product, nodes, static_cast<int>(k), alpha, beta, &ritz, &y);
  product.apply(y, ay);
  real residual = 0, norm = 0;
  for (size_t n = 0; n < nodes; ++n) {
    residual += (ay[n] - lambda * y[n]).squaredNorm();
    norm += y[n].squaredNorm();
  }
  out.ritz_residual = norm > 0 ? std::sqrt(residual / norm) / lambda : 0;
  const std::vector<real> strain = product.part_strain_energy(y, out.peak_element);
  const auto& tet = m.topology.tets[static_cast<size_t>(out.peak_element)];
  out.peak_element_quality =
      tet4::radius_ratio(m.x0[tet[0]], m.x0[tet[1]], m.x0[tet[2]], m.x0[tet[3]]);

  std::vector<real> share(m.parts.size(), 0);
  const std::vector<int> owner = heaviest_part(m);
  real peak = -1;
  for (size_t n = 0; n < nodes; ++n) {
    const real e = norm > 0 ? y[n].squaredNorm() / norm : 0;
    if (owner[n] >= 0) share[static_cast<size_t>(owner[n])] += e;
    if (e > peak) {
      peak = e;
      out.peak_node = static_cast<index_t>(n);
    }
  }
  out.peak_position = m.x0[static_cast<size_t>(out.peak_node)];
  for (size_t p = 0; p < share.size(); ++p)
    if (share[p] > 0.01 || strain[p] > 0.01)
      out.parts.push_back({m.summary.parts[p].name, share[p], strain[p]});
  std::sort(out.parts.begin(), out.parts.end(), [](const auto& a, const auto& b) {
    return a.strain_share + a.share > b.strain_share + b.share;
  });
  return out;
}

} // namespace blunt
