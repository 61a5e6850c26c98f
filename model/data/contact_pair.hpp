// A built contact pair: the two surfaces (indices into Model::contact_surfaces) and the
// pair's friction and stiffness settings.
#pragma once

#include "model/data/case.hpp"

#include <string>

namespace blunt {

struct ContactPair {
  std::string name;
  int surface_a = -1, surface_b = -1;
  FrictionCase friction;
  real penalty_scale = 0.1;
  bool soft = false;
  real soft_scale = 0.1;
  real margin = 0; // broad-phase search margin, m
  InputLocation where;
};

} // namespace blunt
