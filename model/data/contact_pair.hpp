// A built contact pair: the two surfaces (indices into Model::contact_surfaces), how the pair
// enforces contact, and its friction and stiffness settings.
#pragma once

#include "model/data/case.hpp"

#include <string>

namespace blunt {

// penalty: node-to-face springs both ways (model/contact/penalty_contact.hpp); kinematic: the
// deformable side's nodes are put back onto the rigid side's faces by impulses shared with the
// rigid body (model/contact/kinematic_contact.hpp); tied: the first part's nodes that start on
// the second part's faces stay bound to them (model/contact/tied_contact.hpp).
enum class ContactMethod { penalty, kinematic, tied };

struct ContactPair {
  std::string name;
  int surface_a = -1, surface_b = -1;
  ContactMethod method = ContactMethod::penalty;
  bool stop_on_release = false; // stop the run when a node goes past a face's depth limit
  FrictionCase friction;
  real penalty_scale = 0.1;
  bool soft = false;
  real soft_scale = 0.1;
  // false: nodes that start on the other surface cannot leave it; they slide on it, the spring
  // acting in tension as in compression (a no-separation interface: organs in a closed cavity).
  bool separate = true;
  real margin = 0; // broad-phase search margin, m
  InputLocation where;
};

} // namespace blunt
