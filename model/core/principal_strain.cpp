#include "model/core/principal_strain.hpp"

#include <algorithm>
#include <cmath>

namespace blunt {

std::array<real, 3> principal_log_strains(const Mat3& F) {
  const Mat3 C = F.transpose() * F; // right Cauchy-Green tensor: eigenvalues are stretch^2
  Eigen::SelfAdjointEigenSolver<Mat3> eig;
  eig.computeDirect(C, Eigen::EigenvaluesOnly);
  const Vec3 lambda2 = eig.eigenvalues(); // ascending
  std::array<real, 3> e{};
  for (int i = 0; i < 3; ++i)
    e[i] = 0.5 * std::log(std::max(lambda2[2 - i], real(1e-300)));
  return e;
}

real max_principal_log_strain(const Mat3& F) {
  return principal_log_strains(F)[0];
}

} // namespace blunt
