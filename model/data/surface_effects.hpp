// Effects that act on a part's boundary faces and share its nodes: a pressurised fluid volume
// (perfusion) and a capsule of membrane triangles. Each owns corner slots after the tetrahedra's
// (three per face), gathered into the nodes with the element forces in the same fixed order
// (docs/effects.md, docs/time_loop.md).
#pragma once

#include "model/elements/membrane_triangle.hpp"

#include <array>
#include <limits>
#include <string>
#include <vector>

namespace blunt {

// p = pressure0 + bulk_modulus (volume0 - V) / volume0 on the closed surface `faces`, V the
// volume they enclose (divergence theorem, exact for the faceted surface).
struct PressurisedVolume {
  std::string name;
  int part = -1;
  std::vector<index_t> nodes;                // global ids, ascending
  std::vector<std::array<index_t, 3>> faces; // indices into `nodes`, normals outward
  real pressure0 = 0;                        // Pa
  real bulk_modulus = 0;                     // Pa
  real volume0 = 0;                          // m^3
  index_t first_corner = 0;                  // corner slots: 3 per face
};

// Membrane triangles (an incompressible neo-Hookean sheet of reference thickness `thickness`).
struct MembraneSet {
  std::string name;
  int part = -1;
  std::vector<index_t> nodes;                                  // global ids, ascending
  std::vector<std::array<index_t, 3>> tris;                    // indices into `nodes`
  std::vector<membrane::Reference> reference;                  // per triangle
  real thickness = 0;                                          // m
  real shear_modulus = 0;                                      // Pa, E / 3
  real density = 0;                                            // kg/m^3
  real failure_strain = std::numeric_limits<real>::infinity(); // principal engineering strain
  index_t first_corner = 0;                                    // corner slots: 3 per triangle
};

} // namespace blunt
