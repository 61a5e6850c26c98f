// The batch element kernel's interface: one chunk of one block as plain arrays (BatchChunk), and
// the kernel per law and instruction set. The kernel (batch_kernel.hpp) computes W elements at
// once, one per SIMD lane; element_forces.cpp picks it for the laws that have a lane-wise update
// and runs the scalar kernel on the batches it hands back (DeferredRanges).
//
// This header also includes everything batch_kernel.hpp and the lane laws include, so that an
// instruction-set translation unit (element_batch_*.cpp) includes it before its
// `#pragma GCC target`: the inline functions of those headers then keep the baseline
// instruction set wherever the linker takes them from.
#pragma once

#include "model/materials/law_list.hpp"
#include "model/materials/tensor_ops.hpp"
#include "model/solver/element_forces.hpp"

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>
#include <variant>

namespace blunt {

// One chunk of one block, as the kernel reads and writes it. Per-element arrays start at the
// block's element 0; node arrays hold 3 doubles per node.
struct BatchChunk {
  index_t first = 0, last = 0;                         // elements [first, last)
  const std::array<index_t, 4>* nodes = nullptr;       // model node ids (for x and v)
  const std::array<index_t, 4>* local_nodes = nullptr; // block node ids (for nodal_J)
  const real* grad_N0 = nullptr;                       // 9 per element: dN1/dX, dN2/dX, dN3/dX
  const real* volume0 = nullptr;                       // reference volume
  const real* density_scale = nullptr;                 // mass-scaling factor; nullptr: none
  unsigned char* alive = nullptr;                      // 0 once eroded; set 0 on failure
  unsigned char* failed_now = nullptr;                 // set 1 on failure
  real* eroded_energy = nullptr;                       // stored energy at failure, J
  const real* nodal_J = nullptr;                       // per block node (averaged pressure)
  const real* x = nullptr;                             // node positions
  const real* v = nullptr;                             // node velocities
  real* J = nullptr;                                   // det F, read (previous) and written
  real* bulk_q = nullptr;                              // bulk-viscosity pressure, read and written
  real* bulk_viscous_work = nullptr;                   // accumulated
  real* dissipated = nullptr;                          // accumulated law dissipation, J
  real* stable_dt = nullptr; // each element's own stable step, written (+inf: eroded); may be null
  real* corner_force = nullptr;        // 12 per element, written
  real* cauchy = nullptr;              // 6 per element, written if store_outputs
  real* plastic_strain = nullptr;      // written (0) if store_outputs
  real density = 0, q1_sq = 0, q2 = 0; // rho0; LS-DYNA Q1^2 and Q2
  real dt = 0;                         // the step, for rate-dependent laws
  // Effective plastic strain at which an element fails (+inf: no failure criterion).
  real failure_plastic_strain = std::numeric_limits<real>::infinity();
  // An element whose stable step falls below this erodes (0: never; ElementPassSettings).
  real collapse_dt = 0;
  bool averaged_pressure = false, store_outputs = false;
};

// Element ranges the batch kernel left to the scalar kernel: a batch with an eroded or
// inverted element, and the tail of a chunk shorter than a batch.
struct DeferredRanges {
  std::array<std::array<index_t, 2>, element_chunk_size / 2 + 1> ranges;
  int count = 0;
  void add(index_t first, index_t last) { ranges[static_cast<size_t>(count++)] = {first, last}; }
};

enum class BatchIsa { sse2, avx2, avx512 };

// A law of LaneLaws with its block's states (element 0 first), as the entry points take it.
template <class List> struct LaneLawRefOf;
template <class... Laws> struct LaneLawRefOf<LawList<Laws...>> {
  using type = std::variant<std::pair<const Laws*, typename Laws::State*>...>;
};
using LaneLawRef = LaneLawRefOf<LaneLaws>::type;

// The batch kernel over one chunk, per instruction set: 2 lanes (SSE2), 4 (AVX2), 8 (AVX-512F),
// for every law of LaneLaws (model/materials/law_list.hpp). The caller checks that the processor
// has the instructions (element_forces.cpp) and that the material has no failure criterion
// other than by plastic strain (which only plastic_kinematic's lanes return). Defined in
// element_batch_<isa>.cpp, which the build generates from element_batch_isa.cpp.in.
ElementPassResult batch_chunk_forces_sse2(const LaneLawRef& law, const BatchChunk& chunk,
                                          DeferredRanges& deferred);
ElementPassResult batch_chunk_forces_avx2(const LaneLawRef& law, const BatchChunk& chunk,
                                          DeferredRanges& deferred);
ElementPassResult batch_chunk_forces_avx512(const LaneLawRef& law, const BatchChunk& chunk,
                                            DeferredRanges& deferred);

// The current volume of the chunk's elements (0 once eroded) into volume[first, last), as
// compute_chunk_volumes computes it (it reads nodes, alive and x of the chunk).
void batch_chunk_volumes_sse2(const BatchChunk& chunk, real* volume);
void batch_chunk_volumes_avx2(const BatchChunk& chunk, real* volume);
void batch_chunk_volumes_avx512(const BatchChunk& chunk, real* volume);

} // namespace blunt
