// One explicit step (element pass + gather + velocity/position update) over a ~100k-tet block,
// per law and formulation, reported as ns per element per step. Run:
//   build/bench/blunt_bench --benchmark_counters_tabular=true
// Each benchmark runs with 1 and 2 OpenMP threads in the same process, so their ratio is
// measured under the same conditions.
#include "model/build/build_model.hpp"
#include "model/solver/step_phases.hpp"

#include <benchmark/benchmark.h>
#include <omp.h>

namespace {

using namespace blunt;

// 24 x 24 x 29 cells x 6 tets = 100,224 tets of 10 mm, a soft-tissue sized block.
Case block_case(const std::string& law, const ParamValues& params, Formulation formulation,
                std::vector<PronyTerm> prony = {}, std::array<int, 3> cells = {24, 24, 29}) {
  Case c;
  c.file = "bench";
  c.run.end_time = 1;
  MaterialCase m;
  m.name = "m";
  m.law = law;
  m.density = 1000;
  m.params = params;
  m.prony = std::move(prony);
  c.materials.push_back(m);
  PartCase p;
  p.name = "block";
  p.material = "m";
  p.formulation = formulation;
  p.block = BlockSource{Vec3::Zero(), 0.01 * Vec3(cells[0], cells[1], cells[2]), cells};
  c.parts.push_back(p);
  return c;
}

void run_steps(benchmark::State& st, const Case& c) {
  const int threads = static_cast<int>(st.range(0));
  omp_set_num_threads(threads);
  const auto model = build_model(c);
  SolverState s = initial_state(*model);
  // A small compressive velocity field so that laws see real deformation and bulk viscosity.
  for (size_t n = 0; n < s.v.size(); ++n)
    s.v[n] = -0.5 * (model->x0[n] - Vec3(0.12, 0.12, 0.145));
  const real dt = 1e-6;
  ElementPassSettings settings{dt, 1.5, 0.06, false};
  long elements = 0;
  for (const auto& b : model->blocks)
    elements += b.size();
  for (auto _ : st) {
    update_velocities(*model, 0.5 * dt, 0.5 * dt, s);
    update_positions(*model, dt, s);
    benchmark::DoNotOptimize(compute_internal_forces(*model, s, settings));
  }
  st.counters["threads"] = threads;
  st.counters["elements"] = static_cast<double>(elements);
  // Seconds per element per step (printed with an SI prefix, e.g. "85n" = 85 ns).
  st.counters["per_elem_step"] = benchmark::Counter(static_cast<double>(elements),
                                                    benchmark::Counter::kIsIterationInvariantRate |
                                                        benchmark::Counter::kInvert);
}

const ParamValues elastic{{"E", 0.5e6}, {"nu", 0.43}};
const ParamValues mooney{{"nu", 0.49},  {"C10", 6206}, {"C01", 6206},
                         {"C20", 3492}, {"C02", 3492}, {"C11", 0}};
const ParamValues plastic{{"E", 11.5e9}, {"nu", 0.3}, {"sigma_y", 88e6}, {"E_t", 1.15e9},
                          {"beta", 0.1}, {"C", 2.5},  {"P", 7}};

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

} // namespace

BENCHMARK(BM_elastic_tet4)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_mooney_rivlin_tet4)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_mooney_rivlin_anp)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_mooney_rivlin_anp_in_cache)->Arg(1)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_mooney_rivlin_prony_anp)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_plastic_kinematic_tet4)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
