// Topology and orientation checks of a triangle surface before it is tetrahedralized: a volume
// mesher needs a closed, 2-manifold, consistently oriented boundary without degenerate faces.
#pragma once

#include "model/core/types.hpp"
#include "model/io/surface_reader.hpp"

#include <cstddef>
#include <optional>
#include <string>

namespace blunt {

struct SurfaceReport {
  std::size_t vertices = 0, triangles = 0;
  std::size_t invalid_triangles = 0;    // refer to a vertex index out of range
  std::size_t degenerate_triangles = 0; // a repeated vertex, or area < 1e-12 of the mean area
  std::size_t boundary_edges = 0;       // used by one triangle: the surface is open there
  std::size_t non_manifold_edges = 0;   // used by more than two triangles
  std::size_t inconsistent_edges = 0;   // two triangles run through the edge the same way
  std::size_t components = 0;           // edge-connected pieces
  real area = 0;
  real signed_volume = 0; // divergence theorem; > 0 when the normals point outward
  // One vertex position at each kind of defect (the first found), for the error message.
  std::optional<Vec3> degenerate_at, boundary_at, non_manifold_at, inconsistent_at;

  // Every edge used by exactly two triangles, no invalid or degenerate triangle.
  bool closed_manifold() const {
    return triangles > 0 && invalid_triangles == 0 && degenerate_triangles == 0 &&
           boundary_edges == 0 && non_manifold_edges == 0;
  }
  // closed_manifold and consistently oriented: the enclosed volume is signed_volume's magnitude.
  bool closed_oriented() const { return closed_manifold() && inconsistent_edges == 0; }
};

SurfaceReport check_surface(const TriangleSurface& surface);

// Throws InputError naming `file` when the surface is not closed, manifold and consistently
// oriented or encloses no volume: the message counts each kind of defect, gives a vertex
// position at one of each, and says how to fix it. An inward (negative volume) surface passes;
// orient_outward flips it.
void require_closed_manifold(const TriangleSurface& surface, const std::string& file);

// Reverses every triangle when the surface is consistently oriented and encloses a negative
// volume (normals inward); returns whether it did.
bool orient_outward(TriangleSurface& surface);

} // namespace blunt
