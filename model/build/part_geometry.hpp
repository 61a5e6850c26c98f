// Tetrahedra of the parts whose geometry blunt meshes itself: an imported organ surface or a
// built-in shape. Every error names the case-file entry (file, line, key) and, for a surface,
// the surface file.
#pragma once

#include "model/data/case.hpp"
#include "model/io/surface_reader.hpp"
#include "model/mesh/block_generator.hpp"

namespace blunt {

struct SurfaceMeshing {    // what the report says about an imported surface
  real surface_volume = 0; // enclosed by the surface after scaling and rotation, m^3
  real meshed_volume = 0;  // of the tetrahedra as meshed, before any scaling to the exact mass
};

// The surface part's surface as it will be meshed: read_surface -> scale_to_mass (with mass) ->
// rotate. Checks that its bounding box and element size are lengths blunt meshes.
TriangleSurface load_surface_part(const PartCase& part, real density);

// The loaded surface (load_surface_part) -> mesh_volume -> scale the tetrahedra to the exact
// mass (with mass) -> translate to bottom_center. The last scaling corrects the
// discretization: the re-meshed boundary cuts the surface's convex bulges, so the tetrahedra
// fall short of the enclosed volume (0.5 % for the liver at 8 mm); a part given a mass gets
// that mass, and the correction (a length factor of about 1.0016 there) is far below the
// element size.
TetMesh mesh_surface_part(const PartCase& part, real density, const TriangleSurface& surface,
                          SurfaceMeshing& info);

// Checks the shape's dimensions (check_shape_dimensions) under the part's case-file entry.
void check_shape_part(const PartCase& part);

TetMesh mesh_shape_part(const PartCase& part);

} // namespace blunt
