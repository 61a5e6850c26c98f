// The cut face of a section view: the plane's intersection with each living tetrahedron of the
// shown parts (a triangle or a quadrilateral), coloured by the element's value (or by the
// node values interpolated to the cut), unshaded since it faces the eye.
#pragma once

#include "model/data/frame.hpp"
#include "render/color_scale.hpp"
#include "render/offscreen_gl.hpp"
#include "render/scene.hpp"

#include <span>
#include <vector>

namespace blunt {

TriangleBatch section_triangles(const FrameTopology& topology, const Frame& frame,
                                const std::vector<real>& values, bool per_node,
                                std::span<const real> alive, const std::vector<bool>& shown,
                                const SectionPlane& plane, const ColorScale& scale);

} // namespace blunt
