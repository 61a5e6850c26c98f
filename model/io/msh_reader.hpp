// Reads tetrahedral meshes from Gmsh .msh files (through the Gmsh library).
#pragma once

#include "model/core/types.hpp"

#include <array>
#include <map>
#include <string>
#include <vector>

namespace blunt {

struct ImportedMesh {
  std::vector<Vec3> nodes;                  // SI (the file's coordinates times `scale`)
  std::vector<std::array<index_t, 4>> tets; // 0-based indices into `nodes`
  std::vector<int> tet_group;               // index into `groups` for each tet
  std::vector<std::string> groups;          // names of 3D physical groups ("" if none)
  std::map<std::string, std::vector<index_t>> node_sets; // named 0/1/2-D physical groups
};

// Throws InputError naming the file (and the element tag) when the file cannot be read, holds
// no tetrahedra, or holds an inverted or degenerate tetrahedron (signed volume <= 0).
ImportedMesh read_msh(const std::string& path, real scale = 1.0);

} // namespace blunt
