// The contact surface of one part: the faces of its alive tetrahedra that no other of its
// tetrahedra shares, oriented outward, with the penalty data of every face and node. Faces
// exposed by erosion join the surface when it is extracted again.
#pragma once

#include "model/core/types.hpp"

#include <array>
#include <vector>

namespace blunt {

struct ContactSurface {
  int part = -1;
  bool rigid = false;
  real modulus = 0; // rho c^2 of the part's material (P-wave modulus), Pa; 0 when rigid
  std::vector<std::array<index_t, 4>> tets;  // every tetrahedron of the part, eroded ones too
  std::vector<std::array<index_t, 3>> faces; // boundary faces of the alive tets, outward normal
  std::vector<index_t> face_tet;             // the tetrahedron behind each face (index in tets)
  std::vector<index_t> nodes;                // nodes of the faces, ascending

  // Penalty data, before the pair's penalty_scale (LS-DYNA: k = SLSFAC K A^2 / V).
  std::vector<real> face_stiffness;   // M A_f^2 / V_tet, N/m (0 when rigid)
  std::vector<real> face_depth_limit; // deepest penetration a face accepts: half the smallest
                                      // altitude of its tetrahedron (at least a quarter of the
                                      // face's longest edge), so a node is never pulled through;
                                      // for a rigid part half its thinnest bounding-box extent
  std::vector<real> node_stiffness;   // M A_i^2 / V_i with the node's tributary area and volume
  std::vector<real> face_size;        // longest edge, m
  std::vector<real> face_area;        // reference area, m^2
  std::vector<real> node_area;        // reference tributary area (a third of each face), m^2
  std::vector<std::array<index_t, 3>> face_slots; // the faces' nodes as slots in `nodes`
  std::vector<index_t> fan_offsets, fan_faces;    // CSR over the slots: the faces around each
};

} // namespace blunt
