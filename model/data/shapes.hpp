// The built-in solids a case can ask for (cylinder, plate, sphere, fist), as plain descriptions
// in SI: model/mesh/shape_mesher.hpp turns them into tetrahedra.
#pragma once

#include "model/core/types.hpp"

namespace blunt {

struct CylinderShape {
  Vec3 base_center = Vec3::Zero(); // centre of the base disc, m
  Vec3 axis = Vec3::UnitZ();       // from the base towards the top; any length but zero
  real radius = 0;                 // m
  real height = 0;                 // m
  real edge_radius = 0;            // m, rounding of the top disc's edge (a hub's face); 0: sharp
};

struct BoxShape { // a rectangular plate or block, edges along x, y, z
  Vec3 center = Vec3::Zero();
  Vec3 size = Vec3::Zero(); // edge lengths along x, y, z, m
};

struct SphereShape { // a ball impactor, or the elastic sphere of a Hertz contact
  Vec3 center = Vec3::Zero();
  real radius = 0; // m
};

// A clenched fist as a box with every edge rounded: `size` is (width across the knuckles,
// height, depth from the knuckle face back to the wrist). The knuckle (striking) face is the
// flat face whose outward normal is `facing`; depth runs along `facing`, height along the world
// z axis made normal to `facing` (the world y axis when `facing` is within 1 degree of
// vertical), width along height x depth.
struct FistShape {
  Vec3 center = Vec3::Zero();
  Vec3 size = Vec3::Zero(); // width, height, depth, m
  real edge_radius = 0;     // fillet radius of all twelve edges, m; below half the smallest size
  Vec3 facing = -Vec3::UnitX();
};

} // namespace blunt
