// Mutable contact state of a run: the current surfaces (erosion exposes new faces), the
// candidate lists of the last search, the tangential (friction) force of every slave node and
// the energy the contact forces have taken.
#pragma once

#include "model/data/contact_surface.hpp"

#include <array>
#include <vector>

namespace blunt {

// Broad-phase result (model/contact/broad_phase.hpp): the faces of a master surface each slave
// node could touch before the next search.
struct CandidateLists { // CSR over the slave nodes (their slot in the slave surface's nodes)
  std::vector<index_t> offsets{0};
  std::vector<index_t> faces; // ascending per slave node

  index_t count() const { return static_cast<index_t>(faces.size()); }
};

struct ContactHit {  // one slave node in contact with one master face, this step
  index_t face = -1; // -1: not in contact
  std::array<real, 3> weights{};
  Vec3 force = Vec3::Zero(); // on the slave node; the face's nodes take -weights * force
  real penetration = 0;      // m
  real slip_work = 0;        // friction dissipation of this step, J
};

struct ContactSide { // the nodes of one surface against the faces of the other
  CandidateLists candidates;
  std::vector<Vec3> tangential_force; // per slave node slot, carried from step to step
  std::vector<ContactHit> hits;       // per slave node slot
};

struct ContactPairState {
  std::array<ContactSide, 2> sides;             // [0]: nodes of a on faces of b; [1]: b on a
  std::array<std::vector<Vec3>, 2> x_at_search; // node positions of surfaces a, b at the search
  bool search_due = true;
  Vec3 force_on_a = Vec3::Zero(); // resultant contact force on part a, N
  real max_penetration = 0;       // this step, m
  index_t active_nodes = 0;       // slave nodes in contact this step
};

struct ContactState {
  std::vector<ContactSurface> surfaces; // as Model::contact_surfaces, updated after erosion
  std::vector<ContactPairState> pairs;
  std::vector<index_t> nodes; // every node that is or was on a contact surface, ascending
  real work = 0;              // energy taken by contact forces so far (stored + friction), J
  real friction_work = 0;     // the part dissipated by friction, J
  long searches = 0;
};

} // namespace blunt
