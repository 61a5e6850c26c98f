// Phase 2 of a step: for every element, kinematics -> law -> failure -> internal force, written
// to the element's four corner slots (never summed into nodes here, so the result does not
// depend on thread scheduling). The work is cut into fixed chunks of elements across all blocks
// (ElementPassPlan); a chunk is the unit a thread takes.
#pragma once

#include "model/data/state.hpp"

namespace blunt {

// Which element kernel runs the laws that have a lane-wise update (elastic, Mooney-Rivlin, without
// failure): `batch` takes the widest instruction set the processor has (AVX-512F, AVX2, else
// SSE2); the others force one, falling back to a narrower one the processor has; `scalar` is
// the one-element-at-a-time kernel every other law uses. Kept selectable so that benchmarks and
// tests can compare them in one process.
enum class ElementKernel { batch, scalar, batch_sse2, batch_avx2, batch_avx512 };

struct ElementPassSettings {
  real dt = 0;                // step that moved the nodes to their current positions
  real bulk_quadratic;        // LS-DYNA Q1, from RunCase (its default is the [run] declaration's)
  real bulk_linear;           // LS-DYNA Q2, likewise
  bool store_outputs = false; // write stress and plastic strain for a frame
  ElementKernel kernel = ElementKernel::batch;
  // An element whose own stable step (before the safety factor) falls below this erodes, its
  // stored energy booked ([run] step_collapse = "erode"); 0: never.
  real collapse_dt = 0;
};

// Elements per chunk: fixed (never derived from the thread count), a multiple of any batch
// width, small enough that 60 parts of a few hundred elements keep two threads busy and large
// enough that taking a chunk costs nothing next to its work.
inline constexpr index_t element_chunk_size = 512;
inline constexpr index_t node_chunk_size = 2048;

// The chunk lists of a model (called by initial_state).
ElementPassPlan make_element_pass_plan(const Model& model);

// Locking-free tet, first half: the current volume of the chunk's elements (lane-wise unless
// `kernel` is scalar; the same bits either way).
void compute_chunk_volumes(const TetBlock& b, const BlockRange& chunk, const std::vector<Vec3>& x,
                           ElementKernel kernel, BlockState& s);
// Second half, over local nodes: J of each node from the volumes around it.
void average_chunk_jacobians(const TetBlock& b, const BlockRange& nodes, BlockState& s);

// The element forces of one chunk into its corner slots; `inverted` is the topology id.
ElementPassResult compute_chunk_forces(const Model& model, const BlockRange& chunk,
                                       const SolverState& kin, const ElementPassSettings& settings,
                                       BlockState& block_state, std::vector<Vec3>& corner_force);

// Reference volume of the alive elements around each local node of a locking-free block (call
// at the start and after erosion).
void sum_nodal_reference_volumes(const TetBlock& b, BlockState& s);

// The block's law-state vector, sized and default-initialised for its law.
AnyLawStates make_law_states(const AnyLaw& law, index_t elements);

} // namespace blunt
