// Phase 2 of a step: for every element of one block, kinematics -> law -> failure -> internal
// force, written to the element's four corner slots (never summed into nodes here, so the
// result does not depend on thread scheduling).
#pragma once

#include "model/core/parallel.hpp"
#include "model/data/state.hpp"

#include <limits>

namespace blunt {

struct ElementPassSettings {
  real dt = 0;                // step that moved the nodes to their current positions
  real bulk_quadratic;        // LS-DYNA Q1, from RunCase (its default is the [run] declaration's)
  real bulk_linear;           // LS-DYNA Q2, likewise
  bool store_outputs = false; // write stress and plastic strain for a frame
};

struct ElementPassResult {
  real min_dt = std::numeric_limits<real>::infinity();    // stable step before the safety factor
  index_t inverted = std::numeric_limits<index_t>::max(); // lowest inverted tet (topology id)
  long failed = 0;                                        // elements that failed in this pass
  bool non_finite = false;                                // a NaN or infinite stress appeared

  void merge(const ElementPassResult& o) {
    min_dt = std::min(min_dt, o.min_dt);
    inverted = std::min(inverted, o.inverted);
    failed += o.failed;
    non_finite = non_finite || o.non_finite;
  }
};

ElementPassResult compute_block_forces(const Model& model, int block_index, const SolverState& kin,
                                       const ElementPassSettings& settings, BlockState& block_state,
                                       std::vector<Vec3>& corner_force);

// Reference volume of the alive elements around each local node of a locking-free block (call
// at the start and after erosion).
void sum_nodal_reference_volumes(const TetBlock& b, BlockState& s);

// The block's law-state vector, sized and default-initialised for its law.
AnyLawStates make_law_states(const AnyLaw& law, index_t elements);

} // namespace blunt
