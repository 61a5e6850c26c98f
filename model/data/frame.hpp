// A snapshot of the model at one output time: plain values, no references into the solver, so
// that writers, injury criteria and renderers work the same on a saved result as during a run.
#pragma once

#include "model/core/types.hpp"

#include <array>
#include <map>
#include <string>
#include <vector>

namespace blunt {

struct FrameTopology { // the same for every frame of a run
  std::vector<Vec3> reference_positions;
  std::vector<std::array<index_t, 4>> tets; // global node ids
  std::vector<int> tet_part;                // part index of each tet
  std::vector<std::string> part_names;
};

struct Frame {
  real time = 0;
  std::vector<Vec3> positions;  // current node positions, m
  std::vector<Vec3> velocities; // m/s
  // Per-tet fields, all the size of FrameTopology::tets, e.g. "von_mises" (Pa), "pressure" (Pa),
  // "max_principal_strain" (log strain), "plastic_strain", "alive" (1 or 0), "erosion_time" (s,
  // -1 while alive; written where an element can erode).
  std::map<std::string, std::vector<real>> element_fields;
  // Deformation gradient of each tet (identity for eroded ones): derived strain measures are
  // computed from it downstream (injury/principal_strain), not inside the solver.
  std::vector<Mat3> deformation_gradients;
  // Per-tet symmetric tensors: "cauchy_stress" (Pa), stored xx, yy, zz, xy, yz, xz.
  std::map<std::string, std::vector<std::array<real, 6>>> element_tensors;
};

} // namespace blunt
