// Mutable state of a run: node kinematics, per-block element state, rigid-body state and the
// running energy accounts. Everything the solver changes lives here; Model stays const.
#pragma once

#include "model/data/contact_state.hpp"
#include "model/data/model.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <variant>
#include <vector>

namespace blunt {

// For AnyLaw = variant<L1, L2, ...>, the per-element law states of one block:
// variant<vector<L1::State>, vector<L2::State>, ...>.
template <class V> struct LawStateVectors;
template <class... Laws> struct LawStateVectors<std::variant<Laws...>> {
  using type = std::variant<std::vector<typename Laws::State>...>;
};
using AnyLawStates = LawStateVectors<AnyLaw>::type;

struct BlockState {
  AnyLawStates law_states;
  std::vector<real> J;                   // det F of the last pass (for the bulk-viscous work)
  std::vector<unsigned char> alive;      // 0 once eroded
  std::vector<real> dissipated;          // cumulative law dissipation (plastic, viscous), J
  std::vector<real> bulk_viscous_work;   // cumulative bulk-viscosity work, J
  std::vector<real> bulk_q;              // bulk-viscosity pressure of the last pass, Pa
  std::vector<real> eroded_energy;       // stored energy at the moment of erosion, J
  std::vector<real> erosion_time;        // s, the time of the pass that eroded it; -1 while alive
  std::vector<unsigned char> failed_now; // set by the kernel in the step an element fails
  // Element outputs, written only on steps that produce a frame.
  std::vector<std::array<real, 6>> cauchy;
  std::vector<real> plastic_strain;
  // Locking-free tet scratch: current volume per element, Jacobian per local node.
  std::vector<real> current_volume;
  // Multi-rate stepping: each element's own stable step (before the safety factor) at its last
  // evaluation; +inf once eroded. Empty (and not written) in a single-rate run.
  std::vector<real> stable_dt;
  std::vector<real> nodal_J;       // per local node (TetBlock::local_to_global)
  std::vector<real> nodal_volume0; // reference volume of the alive elements around each node
};

// A perfusion volume at the last pass.
struct VolumeState {
  real volume = 0;            // m^3
  real pressure = 0;          // Pa
  std::vector<Vec3> gradient; // dV/dx per node of the volume (scratch)
};

// A capsule's triangles.
struct MembraneState {
  std::vector<unsigned char> alive; // 0 once eroded
  std::vector<real> eroded_energy;  // stored energy at erosion, J
  std::vector<real> stiffness;      // per node of the set: stiffness bound of the pass (scratch)
  real stored_energy = 0;           // J, alive triangles, last pass
  long eroded = 0;                  // triangles eroded so far
};

struct RigidBodyState {
  Vec3 center = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();         // v at the half step
  Mat3 rotation = Mat3::Identity();     // from the reference orientation
  Vec3 angular_momentum = Vec3::Zero(); // about the centre, world axes, at the half step
  Vec3 angular_velocity = Vec3::Zero();
  Vec3 force = Vec3::Zero();      // resultant of node forces at the last step
  Vec3 stop_force = Vec3::Zero(); // the stop's reaction at the last step (RigidBody::stop)
  // The reaction of the locked translations at the last step: minus the node forces' share
  // along them (the body never accelerates there).
  Vec3 support_force = Vec3::Zero();
  Vec3 velocity_full_step = Vec3::Zero();
  Vec3 angular_velocity_full_step = Vec3::Zero();
};

struct EnergyAccounts {           // all J, cumulative from t = 0
  real external_work = 0;         // booked up to the current time
  real pending_external_work = 0; // constraint work of the half step after the current time
  real eroded_kinetic = 0;
  real eroded_mass = 0; // kg
};

// A fixed range [first, last) of one block's elements (or of its local nodes): the unit of work
// of the element pass. The ranges depend on the model only, never on the thread count.
struct BlockRange {
  int block = 0;
  index_t first = 0, last = 0;
};

// What the element pass found, per chunk; chunks are merged in their fixed order.
struct ElementPassResult {
  real min_dt = std::numeric_limits<real>::infinity();    // stable step before the safety factor
  index_t inverted = std::numeric_limits<index_t>::max(); // lowest inverted tet (topology id)
  long failed = 0;                                        // elements that failed in this pass
  long inverted_eroded = 0; // of those, inverted ones eroded (step_collapse = "erode")
  index_t first_inverted_eroded = std::numeric_limits<index_t>::max(); // lowest (topology id)
  bool non_finite = false; // a NaN or infinite stress appeared

  void merge(const ElementPassResult& o) {
    min_dt = std::min(min_dt, o.min_dt);
    inverted = std::min(inverted, o.inverted);
    failed += o.failed;
    inverted_eroded += o.inverted_eroded;
    first_inverted_eroded = std::min(first_inverted_eroded, o.first_inverted_eroded);
    non_finite = non_finite || o.non_finite;
  }
};

// The element pass's work list across all blocks (made once by initial_state), so that a model
// of many small parts spreads over the threads like one large block.
struct ElementPassPlan {
  std::vector<BlockRange> element_chunks;       // every block's elements, in block order
  std::vector<BlockRange> anp_node_chunks;      // local nodes of the averaged-pressure blocks
  std::vector<ElementPassResult> chunk_results; // one per element chunk, scratch
};

// Multi-rate stepping ([run] subcycling, model/solver/rate_bins.hpp). A cycle is
// 2^(levels - 1) steps of fine_dt; a node of bin L updates its velocity every 2^L of them, an
// element of bin L (its fastest node's) is evaluated every 2^L, and at the start of a cycle
// every node and element is in step. Empty node_level: single-rate.
struct SubcycleState {
  int levels = 1;                                       // bins in use, 0 .. levels - 1
  real fine_dt = 0;                                     // the step of bin 0 during this cycle
  long cycle_step = 0;                                  // fine steps since the cycle began
  std::vector<std::uint8_t> node_level;                 // per node
  std::vector<std::vector<std::uint8_t>> element_level; // per block, per element
  std::vector<real> half_before; // per node: half of the interval that ends at its next update
  std::vector<std::vector<BlockRange>> level_chunks; // per bin: its elements in chunks
  std::vector<BlockRange> due_chunks;                // scratch: the chunks evaluated now
  std::vector<real> due_dt;                          // their step since their last evaluation
  // Book-keeping for RunStatistics::subcycling.
  std::vector<long long> element_updates; // per bin, cumulative
  std::vector<long> elements_at_start;    // alive elements per bin at the first binning
  std::vector<long> own_bins_at_start;    // alive elements per own bin (their step alone), then
  long fine_nodes_at_start = 0;           // nodes put in bin 0 by contact, rigid bodies, effects
  long rebins = 0;
  long late_elements = 0; // evaluated at a step longer than their own stable step allowed

  bool on() const { return !node_level.empty(); }
  // Contact acts only on nodes at the fine rate: a slower node that a search finds near the
  // other surface joins bin 0 at its next update (pending_fine), and is left out until then.
  bool at_fine_rate(index_t n) const { return node_level.empty() || node_level[n] == 0; }
  std::vector<index_t> pending_fine;
  bool due(int level) const { return (cycle_step & ((1L << level) - 1)) == 0; }
};

struct SolverState {
  real time = 0;
  long step = 0;
  std::vector<Vec3> x, v;              // positions at t_n, velocities at t_{n+1/2}
  std::vector<Vec3> v_full;            // velocities at t_n (for kinetic energy and output)
  std::vector<Vec3> f_int;             // internal force at t_n (gathered from corners)
  std::vector<Vec3> f_int_prev;        // internal force at t_{n-1}, for the internal-work trapezoid
  std::vector<real> mass;              // lumped mass; reduced when elements erode
  std::vector<real> node_work;         // cumulative internal work per node, J
  std::vector<real> node_damping_work; // cumulative work of mass damping per node, J
  std::vector<real> node_damping_pending; // its part after t_n, booked at the next step
  std::vector<Vec3> corner_force;
  std::vector<Vec3> reaction; // constraint reaction at each node (zero elsewhere)
  std::vector<BlockState> blocks;
  std::vector<VolumeState> volumes;     // per Model::volumes
  std::vector<MembraneState> membranes; // per Model::membranes
  std::vector<RigidBodyState> rigid;
  std::vector<Vec3> f_contact;      // contact force at t_n (zero away from contact surfaces)
  std::vector<Vec3> f_contact_prev; // at t_{n-1}, for the contact-work trapezoid
  ContactState contact;
  EnergyAccounts energy;
  ElementPassPlan plan;
  SubcycleState subcycle;
};

} // namespace blunt
