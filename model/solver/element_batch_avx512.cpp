// The batch element kernel built for 8 lanes (AVX-512F). Everything batch_kernel.hpp includes comes
// in first, through element_batch.hpp, with the baseline instruction set; only the kernel itself,
// compiled between push_options and pop_options, uses the wider one, and its entry points below
// are baseline functions that call it. element_forces.cpp calls them only where
// batch_isa_for says the processor has the instructions. Compiled with -ffp-contract=off
// (model/CMakeLists.txt): no fused multiply-adds, so the lanes keep the scalar kernel's rounding.
#include "model/solver/element_batch.hpp"

#pragma GCC push_options
#pragma GCC target("avx512f")
#include "model/solver/batch_kernel.hpp"

namespace blunt {
namespace {

template <class Law>
ElementPassResult kernel_avx512(const Law& law, typename Law::State* states, const BatchChunk& c,
                                DeferredRanges& d) {
  return batch_kernel<8>(law, states, c, d);
}
void volumes_avx512(const BatchChunk& c, real* volume) {
  batch_volumes<8>(c, volume);
}

} // namespace
} // namespace blunt
#pragma GCC pop_options

namespace blunt {

ElementPassResult batch_chunk_forces_avx512(const MooneyRivlinLaw& law,
                                            MooneyRivlinLaw::State* states, const BatchChunk& chunk,
                                            DeferredRanges& deferred) {
  return kernel_avx512(law, states, chunk, deferred);
}

ElementPassResult batch_chunk_forces_avx512(const ElasticLaw& law, ElasticLaw::State* states,
                                            const BatchChunk& chunk, DeferredRanges& deferred) {
  return kernel_avx512(law, states, chunk, deferred);
}

ElementPassResult batch_chunk_forces_avx512(const Viscoelastic<MooneyRivlinLaw>& law,
                                            Viscoelastic<MooneyRivlinLaw>::State* states,
                                            const BatchChunk& chunk, DeferredRanges& deferred) {
  return kernel_avx512(law, states, chunk, deferred);
}

ElementPassResult batch_chunk_forces_avx512(const Viscoelastic<ElasticLaw>& law,
                                            Viscoelastic<ElasticLaw>::State* states,
                                            const BatchChunk& chunk, DeferredRanges& deferred) {
  return kernel_avx512(law, states, chunk, deferred);
}

ElementPassResult batch_chunk_forces_avx512(const PlasticKinematicLaw& law,
                                            PlasticKinematicLaw::State* states,
                                            const BatchChunk& chunk, DeferredRanges& deferred) {
  return kernel_avx512(law, states, chunk, deferred);
}

void batch_chunk_volumes_avx512(const BatchChunk& chunk, real* volume) {
  volumes_avx512(chunk, volume);
}

} // namespace blunt
