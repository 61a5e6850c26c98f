// Placing an imported organ: the solid a closed surface encloses (volume, centroid), rotating the
// surface about that centroid, and moving or resizing the tetrahedra meshed from it.
#pragma once

#include "model/core/types.hpp"
#include "model/io/surface_reader.hpp"
#include "model/mesh/block_generator.hpp"

namespace blunt {

struct EnclosedSolid {
  real volume = 0; // negative when the normals point inward
  Vec3 centroid = Vec3::Zero();
};

// Volume and centroid of the solid a closed, consistently oriented surface encloses (divergence
// theorem on tetrahedra from a point near the surface). Meaningless for an open surface: check
// it first (require_closed_manifold).
EnclosedSolid enclosed_solid(const TriangleSurface& surface);

// Rotation by angles.x() about the x axis, then angles.y() about y, then angles.z() about z
// (fixed world axes, radians, right-handed): R = Rz Ry Rx.
Mat3 xyz_rotation(const Vec3& angles);

// Rotates every vertex by xyz_rotation(angles) about the enclosed solid's centroid.
void rotate_about_centroid(TriangleSurface& surface, const Vec3& angles);

// The rotation R that takes the principal axes of the enclosed solid's second moment of volume,
// integral (x - c)(x - c)^T dV, onto the world axes: the axis of the largest moment (the longest
// extent) onto x, the smallest (the thinnest) onto z. Each axis is signed so that its component
// of largest magnitude is positive, then z is flipped if needed for a right-handed frame, so the
// result is fixed for a given surface. (The moments from the divergence theorem on tetrahedra,
// as the volume: integral x x^T over a tetrahedron with a vertex at the reference point is
// V/20 (sum v v^T + (sum v)(sum v)^T) over its other three vertices.)
Mat3 principal_rotation(const TriangleSurface& surface);

// Turns every vertex by principal_rotation about the enclosed solid's centroid.
void orient_principal(TriangleSurface& surface);

// Stretches every vertex about the enclosed solid's centroid by factors.x(), .y(), .z() along
// the world axes.
void stretch_about_centroid(TriangleSurface& surface, const Vec3& factors);

// Axis-aligned bounding box of the nodes.
struct BoundingBox {
  Vec3 min = Vec3::Zero(), max = Vec3::Zero();
  Vec3 bottom_center() const { return {(min.x() + max.x()) / 2, (min.y() + max.y()) / 2, min.z()}; }
};
BoundingBox bounding_box(const std::vector<Vec3>& points);

// Scales the tetrahedra uniformly about their volume centroid so that their volume becomes
// `target_volume` (> 0); returns the length factor.
real scale_to_volume(TetMesh& mesh, real target_volume);

// Translates the mesh so that the centre of the bottom face (lowest z) of its bounding box lies
// at `point`.
void place_bottom_center(TetMesh& mesh, const Vec3& point);

} // namespace blunt
