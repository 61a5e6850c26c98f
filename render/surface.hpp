// The outer surface of chosen parts of a frame: the faces of a part's living tetrahedra that no
// other living tetrahedron of the same part shares, oriented outward. A face between two parts
// belongs to the surface of each; an eroded element is not drawn, so the faces it exposes are.
#pragma once

#include "model/data/frame.hpp"

#include <array>
#include <span>
#include <vector>

namespace blunt {

struct SurfaceFace {
  std::array<index_t, 3> nodes; // counter-clockwise seen from outside (normal points outward)
  index_t tet;                  // the element it bounds (its per-element values colour it)
  int part;
};

// `shown[p]` selects part p (every part when empty); `alive` is the per-tet "alive" field (all
// alive when empty; an element is dead when its value is below 0.5). Faces come sorted by part,
// then by tet, then by local face: the same input always gives the same list. Orientation is
// taken on the reference positions, where no tetrahedron is inverted.
std::vector<SurfaceFace> outer_surface(const FrameTopology& topology,
                                       std::span<const real> alive = {},
                                       const std::vector<bool>& shown = {});

// Area-weighted vertex normals of `faces` at `positions`, accumulated per part so that two parts
// that touch keep their own (opposite) normals: normals[i] belongs to the corner
// faces[i / 3].nodes[i % 3]. Unit length (zero for a degenerate neighbourhood).
std::vector<Vec3> smooth_corner_normals(const std::vector<SurfaceFace>& faces,
                                        const std::vector<Vec3>& positions);

} // namespace blunt
