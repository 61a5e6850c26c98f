// Mutable contact state of a run: the current surfaces (erosion exposes new faces), the
// candidate lists of the last search, the tangential (friction) force of every slave node and
// the energy the contact forces have taken.
#pragma once

#include "model/data/contact_surface.hpp"
#include "model/data/summary.hpp"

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
  bool released = false;     // behind its nearest face deeper than the face's depth limit
  index_t nearest = -1; // the nearest candidate face, in contact or not (the next search's hint)
};

struct ContactSide {         // the nodes of one surface against the faces of the other
  CandidateLists candidates; // the faces each slave node could touch before the next search
  // Kinematic pairs: by active index, the candidates that can still be the slot's nearest face
  // while its node and the master's nodes stay, together, within nearest_reach of where they
  // were predicted when the lists were made (nearest_slave_x, nearest_master_x); remade when
  // they drift farther, and after each search (contact/kinematic_predictor.cpp).
  CandidateLists nearest_candidates;
  std::vector<Vec3> nearest_slave_x, nearest_master_x;
  real nearest_reach = 0;             // m
  std::vector<Vec3> tangential_force; // per slave node slot, carried from step to step
  std::vector<ContactHit> hits;       // per slave node slot
  // The slots the narrow phase visits, ascending: those with candidate faces at the last search
  // and those in contact then. The others hold a default hit and no friction force, so a large
  // surface far from the other part (the skin against the liver) costs nothing per step.
  std::vector<index_t> active;
  // Pairs with separate = false: 1 for the slots that started on the other surface (bonded: the
  // spring holds them in tension too); made at the first pass.
  std::vector<unsigned char> bonded;
};

struct ContactPairState {
  std::array<ContactSide, 2> sides;             // [0]: nodes of a on faces of b; [1]: b on a
  std::array<std::vector<Vec3>, 2> x_at_search; // node positions of surfaces a, b at the search
  bool search_due = true;
  Vec3 force_on_a = Vec3::Zero();  // resultant contact force on part a, N
  real max_penetration = 0;        // this step, m
  index_t active_nodes = 0;        // slave nodes in contact this step
  index_t released_nodes = 0;      // slave nodes past the depth limit this step (passed through)
  std::vector<index_t> released;   // distinct nodes released at least once in the run, ascending
  index_t released_peak = 0;       // the most released in one step
  real first_release_time = -1;    // s; -1: none
  index_t first_release_node = -1; // the first node released (the lowest that step)
  Vec3 first_release_position = Vec3::Zero(); // where it was then, m
};

// The penalty stiffness of a surface at the current positions (LS-DYNA computes M A^2 / V on
// the current segment area): the reference values times (current area / reference area)^2.
struct CurrentStiffness {
  std::vector<real> node; // N/m, per surface node slot
  std::vector<real> face; // N/m, per face
};

struct ContactState {
  std::vector<ContactSurface> surfaces;    // as Model::contact_surfaces, updated after erosion
  std::vector<CurrentStiffness> stiffness; // per surface, updated every step
  std::vector<Vec3> x_predicted;     // kinematic contact scratch: positions at t_{n+1} (by node)
  std::vector<Vec3> velocity_change; // kinematic contact scratch (by node), kept zero between uses
  std::vector<ContactPairState> pairs;
  std::vector<index_t> nodes; // every node that is or was on a contact surface, ascending
  real work = 0;              // energy taken by contact forces so far (stored + friction), J
  real friction_work = 0;     // the part dissipated by friction, J
  long searches = 0;
  KinematicSolveStats kinematic_solves;
};

} // namespace blunt
