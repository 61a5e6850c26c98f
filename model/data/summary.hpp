// What a build and a run report about themselves: the model summary per part, the run
// statistics, and the outcome of a settling stage.
#pragma once

#include "model/core/types.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace blunt {

struct PartSummary {
  std::string name;
  std::string law;
  std::string formulation; // "tet4", "tet4_anp" or "rigid"
  long elements = 0;
  long nodes = 0;
  real volume = 0;      // m^3
  real mass = 0;        // kg, physical (before mass scaling)
  real added_mass = 0;  // kg, added by mass scaling
  std::string geometry; // "block", "mesh", "surface", or the shape: "cylinder", "plate", "fist"
  Vec3 box_min = Vec3::Zero(), box_max = Vec3::Zero(); // bounding box at t = 0, m
  // Surface parts only (0 otherwise): the volume the scaled, rotated surface encloses, and that
  // of the tetrahedra as meshed, before the scaling to the exact mass, m^3.
  real surface_volume = 0;
  real meshed_volume = 0;
  // Element shape: the normalised radius ratio 3 r_in / R_circ (1: regular, 0: flat;
  // model/elements/tet_quality.hpp), smallest and mean over the part's tetrahedra.
  real quality_min = 0, quality_mean = 0;
  real min_length = 0; // m, the smallest altitude of its tetrahedra (the step's length)
  real stable_dt = 0;  // s, the part's smallest element step, safety factor in, before mass scaling
};

struct ModelSummary {
  long nodes = 0;
  long elements = 0;
  real initial_dt = 0; // s, stable step at t = 0 after the safety factor
  real mass = 0;       // kg, physical, every part
  Vec3 box_min = Vec3::Zero(), box_max = Vec3::Zero(); // m, every part at t = 0
  std::vector<PartSummary> parts;
  struct Strike { // where a striking part (the [punch] fist) was put
    std::string part, skin;
    Vec3 skin_point = Vec3::Zero(); // m, where the line through the aim point enters the body
    real depth_of_aim = 0;          // m, from the skin point to the aim point
  };
  std::optional<Strike> strike;
  struct AddedMass { // an [[added_mass]] as applied
    std::string name;
    long nodes = 0; // deformable nodes that carry it
    real mass = 0;  // kg
  };
  std::vector<AddedMass> added_masses;
};

// Wall seconds per phase of the time loop (see docs/time_loop.md); they add up to a little less
// than the run's wall time (set-up and the time between phases are in none).
struct PhaseSeconds {
  double elements = 0;       // element pass: kinematics, laws, failure, corner forces
  double contact_search = 0; // broad phase, when the surfaces have moved past the margin
  double contact_forces = 0; // nearest face, penalty and friction, scatter
  double gather_update = 0;  // corner gather, velocities, constraints, rigid bodies, positions
  double outputs = 0;        // energy balance, history rows, frames, observers
  double total() const {
    return elements + contact_search + contact_forces + gather_update + outputs;
  }
};

// What a contact pair did over a run: its largest force and penetration, and the nodes it
// released past a face's depth limit (they went through; a result with any is not a result).
struct ContactPairSummary {
  std::string name;
  std::string method;                         // "penalty" or "kinematic"
  real peak_force = 0;                        // N, largest resultant at a step
  real max_penetration = 0;                   // m
  long released_nodes = 0;                    // distinct nodes released at least once
  long released_peak = 0;                     // the most released at one step
  real first_release_time = -1;               // s; -1: none
  long first_release_node = -1;               // the first node released, and where it was
  Vec3 first_release_position = Vec3::Zero(); // m
  std::string first_release_part;             // the part that node belongs to
};

// The critical step of the assembled model at t = 0 and where its fastest mode lives
// (model/solver/assembled_step.hpp computes it).
struct AssembledStep {
  real omega_max = 0;     // rad/s, the largest natural frequency found
  real critical_dt = 0;   // s, 2 / omega_max (no safety factor, no damping)
  int iterations = 0;     // Lanczos steps taken
  real ritz_residual = 0; // |A y - lambda y| / lambda of the Ritz vector: < 1e-2 is converged
  // Where the mode's kinetic energy (mass-weighted squared amplitude, summing to 1) lies.
  index_t peak_node = -1;
  Vec3 peak_position = Vec3::Zero(); // m, x0 of that node
  index_t peak_element = -1;         // topology id of the element with the most strain energy
  real peak_element_quality = 0;     // its radius ratio (1 regular, 0 flat)
  struct PartShare {
    std::string part;
    real share = 0; // of the mode's kinetic energy, each node in the part giving it most mass
    real strain_share = 0; // of its strain energy, by the part of each element
  };
  std::vector<PartShare> parts; // those over 1 % in either, largest sum first
};

// Multi-rate stepping ([run] subcycling): the bins at the last binning and the work done.
struct SubcyclingSummary {
  bool on = false;
  std::vector<long> elements, nodes;   // per bin (bin L steps 2^L fine steps), alive elements
  std::vector<long> elements_at_start; // per bin at the first binning
  // Per bin of the elements' own steps alone (what an element partition would use), and the
  // nodes that contact, rigid bodies and surface effects put in bin 0, at the first binning.
  std::vector<long> own_bins_at_start;
  long fine_nodes_at_start = 0;
  // Alive elements per part (deformable, in part order) and bin, at the last binning.
  std::vector<std::pair<std::string, std::vector<long>>> part_elements;
  std::vector<long long> element_updates; // per bin, over the run
  long long single_rate_updates = 0;      // elements x fine steps: the updates of one rate
  long rebins = 0;                        // binnings (one per cycle)
  long late_elements = 0; // found at a cycle's end with a stable step below their bin's step
};

// The projected Gauss-Seidel solves of the kinematic pairs between deformable parts, over the
// run: how hard they were and how many stopped at the sweep cap unconverged.
struct KinematicSolveStats {
  long solves = 0;          // steps that solved at least one constraint
  long sweeps = 0;          // summed over the solves (normal impulses)
  long at_cap = 0;          // solves that reached the cap before the tolerance
  int most_sweeps = 0;      // in one solve
  long constraints = 0;     // summed over the solves
  real first_cap_time = -1; // s; -1: none
};

// The alive element flattened most, by its smallest altitude against the one it started with:
// the one a falling time step points at (tet4 stable step ~ altitude / wave speed).
struct CrushedElement {
  index_t element = -1; // topology id; -1: none
  std::string part;
  Vec3 position = Vec3::Zero();            // its centroid, m
  real altitude = 0, initial_altitude = 0; // m
};

struct RunStatistics {
  bool completed = false; // false: stopped early, `stop_reason` says why
  std::string stop_reason;
  long steps = 0;
  real end_time = 0; // simulated time reached, s
  real min_dt = 0, max_dt = 0;
  // The smallest stable step (dt_safety and the assembled factor included) and when; min_dt
  // may be a last step cut to the end time. 0 when no element set one.
  real min_stable_dt = 0, min_stable_dt_time = 0;
  CrushedElement most_crushed; // at the end of the run
  double wall_seconds = 0;
  double output_seconds = 0;      // part of wall_seconds spent on outputs (= phases.outputs)
  double ns_per_element_step = 0; // solver wall time (without outputs) / (elements * steps)
  real energy_error = 0;          // final relative energy-balance error
  int threads = 1;
  std::string wait_policy; // OpenMP wait policy of idle threads, from OMP_WAIT_POLICY
  PhaseSeconds phases;
  // With mass scaling and [run] assembled_step: the assembled critical step at t = 0, the factor
  // on every element step that keeps the first one within dt_safety of it (1: none needed), and
  // the seconds the Lanczos iterations took (in wall_seconds, in no phase).
  std::optional<AssembledStep> assembled_step;
  real step_factor = 1;
  double assembled_step_seconds = 0;
  std::vector<ContactPairSummary> contacts;
  KinematicSolveStats kinematic_solves; // the deformable kinematic pairs' impulse solves
  int kinematic_sweep_cap = 0;          // the sweeps a solve may take
  SubcyclingSummary subcycling;
  std::vector<std::string> warnings; // things a user must read before trusting the result
};

// The outcome of a [settle] stage: the settled positions of each settling part's nodes (in
// ascending node order of that part), and how the stage ended.
struct SettledGeometry {
  std::map<std::string, std::vector<Vec3>, std::less<>> positions;
  RunStatistics stats;
  real final_kinetic_energy = 0; // J, at the end of the stage
  real peak_kinetic_energy = 0;  // J, the largest during the stage
  real gravity_work = 0;         // J, done by gravity on the settling parts
};

} // namespace blunt
