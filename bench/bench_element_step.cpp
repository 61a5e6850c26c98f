// One explicit step (element pass + gather + velocity/position update) over a ~100k-tet block,
// per law and formulation, reported as ns per element per step. Run:
//   build/bench/blunt_bench --benchmark_counters_tabular=true
// Each benchmark runs with 1 and 2 OpenMP threads in the same process, so their ratio is
// measured under the same conditions.
#include "bench/bench_cases.hpp"

namespace {

using namespace blunt;
using namespace blunt::bench;

void BM_elastic_tet4(benchmark::State& st) {
  run_steps(st, block_case("elastic", elastic, Formulation::tet4));
}
void BM_mooney_rivlin_tet4(benchmark::State& st) {
  run_steps(st, block_case("mooney_rivlin", mooney, Formulation::tet4));
}
void BM_mooney_rivlin_anp(benchmark::State& st) {
  run_steps(st, block_case("mooney_rivlin", mooney, Formulation::tet4_anp));
}
// 2,400 tets: the whole model stays in cache, which shows how much of the large block's cost is
// memory traffic.
void BM_mooney_rivlin_anp_in_cache(benchmark::State& st) {
  run_steps(st, block_case("mooney_rivlin", mooney, Formulation::tet4_anp, {}, {10, 8, 5}));
}
void BM_mooney_rivlin_prony_anp(benchmark::State& st) {
  run_steps(st, block_case("mooney_rivlin", mooney, Formulation::tet4_anp,
                           {{631, 0.28e-3}, {711, 3e-3}}));
}
void BM_plastic_kinematic_tet4(benchmark::State& st) {
  run_steps(st, block_case("plastic_kinematic", plastic, Formulation::tet4));
}

// Arguments: threads, then the kernel (kernel_argument: 0 the batch kernel on the widest
// instruction set, 1 the scalar kernel; 2, 3, 4 the batch kernel on SSE2, AVX2, AVX-512F).
void scalar_and_batch(benchmark::internal::Benchmark* b) {
  b->ArgsProduct({{1, 2}, {1, 0}})->Unit(benchmark::kMillisecond)->UseRealTime();
}

} // namespace

BENCHMARK(BM_elastic_tet4)->Apply(scalar_and_batch);
BENCHMARK(BM_mooney_rivlin_tet4)->Apply(scalar_and_batch);
BENCHMARK(BM_mooney_rivlin_anp)
    ->ArgsProduct({{1, 2}, {1, 2, 3, 4}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_mooney_rivlin_anp_in_cache)
    ->ArgsProduct({{1}, {1, 2, 3, 4}})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();
BENCHMARK(BM_mooney_rivlin_prony_anp)->Apply(scalar_and_batch);
BENCHMARK(BM_plastic_kinematic_tet4)->Apply(scalar_and_batch);

BENCHMARK_MAIN();
