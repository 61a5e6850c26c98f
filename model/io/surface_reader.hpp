// Reads closed triangle surfaces (organ and bone boundaries) through assimp: STL, OBJ, PLY, OFF,
// glTF and every other format assimp 5.2 imports.
#pragma once

#include "model/core/types.hpp"

#include <array>
#include <string>
#include <vector>

namespace blunt {

struct TriangleSurface {
  std::vector<Vec3> vertices;                    // SI (the file's coordinates times `scale`)
  std::vector<std::array<index_t, 3>> triangles; // 0-based indices into `vertices`
};

// All meshes of the file's scene, placed by the scene's node transforms and merged into one
// surface (vertex and triangle order follow the scene's node order). Vertices at the same
// position within one mesh are welded (assimp's JoinIdenticalVertices after dropping normals,
// texture coordinates and colours), so an STL, whose loader gives every face its own three
// vertices, or an OBJ with split normals along seams, comes in with shared vertices. Points and
// lines in the file are ignored; polygons are triangulated. Nothing is smoothed, repaired or
// re-oriented: check the result with check_surface.
//
// assimp stores positions as float, so coordinates carry about 7 significant digits.
//
// Throws InputError naming the file when the file is missing, assimp cannot read it, or it
// holds no triangles, and when `scale` is not a positive number.
TriangleSurface read_surface(const std::string& path, real scale = 1.0);

} // namespace blunt
