// A structured box of linear tetrahedra: each hexahedral cell is split into six tetrahedra
// around its main diagonal (Kuhn/Freudenthal split), which is conforming between neighbouring
// cells when every cell uses the same split.
#pragma once

#include "model/core/types.hpp"

#include <array>
#include <vector>

namespace blunt {

struct TetMesh {
  std::vector<Vec3> nodes;
  std::vector<std::array<index_t, 4>> tets; // positively oriented
};

TetMesh generate_block(const Vec3& origin, const Vec3& size, const std::array<int, 3>& divisions);

} // namespace blunt
