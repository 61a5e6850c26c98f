// Polar decomposition and logarithmic (Hencky) strain of a deformation gradient, for the
// corotational plasticity laws: C = F^T F = sum_a lambda_a^2 N_a N_a^T (closed-form 3x3
// symmetric eigen solve), U = sqrt(C), eps = ln U = sum_a ln(lambda_a) N_a N_a^T (unrotated,
// i.e. referential, frame), R = F U^-1. Requires det F > 0.
// Source: Simo & Hughes, Computational Inelasticity, 1998, ch. 9 (principal-axis formulation);
// Eterovic & Bathe 1990 (logarithmic strain elastoplasticity).
#pragma once

#include "model/core/types.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace blunt {

struct HenckyKinematics {
  Mat3 log_U; // Hencky strain ln U in the unrotated frame
  Mat3 R;     // rotation of the polar decomposition F = R U
};

inline HenckyKinematics hencky_kinematics(const Mat3& F) {
  const Mat3 C = F.transpose() * F;
  Eigen::SelfAdjointEigenSolver<Mat3> eigen;
  eigen.computeDirect(C);
  const Vec3& c = eigen.eigenvalues();
  const Mat3& N = eigen.eigenvectors();
  Vec3 log_stretch, inv_stretch;
  for (int a = 0; a < 3; ++a) {
    log_stretch[a] = 0.5 * std::log(c[a]);
    inv_stretch[a] = 1.0 / std::sqrt(c[a]);
  }
  HenckyKinematics k;
  k.log_U = N * log_stretch.asDiagonal() * N.transpose();
  k.R = F * (N * inv_stretch.asDiagonal() * N.transpose());
  return k;
}

} // namespace blunt
