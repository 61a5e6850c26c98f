// The batch element kernel built for 2 lanes (SSE2, which every x86-64 processor has).
// Everything batch_kernel.hpp includes comes in first, through element_batch.hpp, with the
// baseline instruction set; only the kernel itself, compiled between push_options and
// pop_options, uses the named one, and its entry points below are baseline functions that call
// it. Compiled with -ffp-contract=off (model/CMakeLists.txt): no fused multiply-adds, so the
// lanes keep the scalar kernel's rounding.
#include "model/solver/element_batch.hpp"

#pragma GCC push_options
#pragma GCC target("sse2")
#include "model/solver/batch_kernel.hpp"

namespace blunt {
namespace {

template <class Law>
ElementPassResult kernel_sse2(const Law& law, typename Law::State* states, const BatchChunk& c,
                              DeferredRanges& d) {
  return batch_kernel<2>(law, states, c, d);
}
void volumes_sse2(const BatchChunk& c, real* volume) {
  batch_volumes<2>(c, volume);
}

} // namespace
} // namespace blunt
#pragma GCC pop_options

namespace blunt {

ElementPassResult batch_chunk_forces_sse2(const MooneyRivlinLaw& law,
                                          MooneyRivlinLaw::State* states, const BatchChunk& chunk,
                                          DeferredRanges& deferred) {
  return kernel_sse2(law, states, chunk, deferred);
}

ElementPassResult batch_chunk_forces_sse2(const ElasticLaw& law, ElasticLaw::State* states,
                                          const BatchChunk& chunk, DeferredRanges& deferred) {
  return kernel_sse2(law, states, chunk, deferred);
}

ElementPassResult batch_chunk_forces_sse2(const Viscoelastic<MooneyRivlinLaw>& law,
                                          Viscoelastic<MooneyRivlinLaw>::State* states,
                                          const BatchChunk& chunk, DeferredRanges& deferred) {
  return kernel_sse2(law, states, chunk, deferred);
}

ElementPassResult batch_chunk_forces_sse2(const Viscoelastic<ElasticLaw>& law,
                                          Viscoelastic<ElasticLaw>::State* states,
                                          const BatchChunk& chunk, DeferredRanges& deferred) {
  return kernel_sse2(law, states, chunk, deferred);
}

ElementPassResult batch_chunk_forces_sse2(const PlasticKinematicLaw& law,
                                          PlasticKinematicLaw::State* states,
                                          const BatchChunk& chunk, DeferredRanges& deferred) {
  return kernel_sse2(law, states, chunk, deferred);
}

void batch_chunk_volumes_sse2(const BatchChunk& chunk, real* volume) {
  volumes_sse2(chunk, volume);
}

} // namespace blunt
