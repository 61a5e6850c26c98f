// Basic numeric types shared by every part of blunt. SI units everywhere (m, kg, s, N, Pa).
#pragma once

#include <Eigen/Dense>
#include <cstdint>

namespace blunt {

using real = double;
using Vec3 = Eigen::Matrix<real, 3, 1>;
using Mat3 = Eigen::Matrix<real, 3, 3>;
using index_t = std::int32_t;

} // namespace blunt
