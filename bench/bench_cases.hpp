// Models and the step loop shared by the element-step benchmarks.
#pragma once

#include "model/build/build_model.hpp"
#include "model/solver/step_phases.hpp"

#include <array>
#include <benchmark/benchmark.h>
#include <cmath>
#include <ctime>
#include <omp.h>

namespace blunt::bench {

inline MaterialCase bench_material(const std::string& name, const std::string& law,
                                   const ParamValues& params, std::vector<PronyTerm> prony = {}) {
  MaterialCase m;
  m.name = name;
  m.law = law;
  m.density = 1000;
  m.params = params;
  m.prony = std::move(prony);
  return m;
}

inline PartCase bench_block(const std::string& name, const std::string& material,
                            Formulation formulation, Vec3 origin, std::array<int, 3> cells) {
  PartCase p;
  p.name = name;
  p.material = material;
  p.formulation = formulation;
  p.block = BlockSource{origin, 0.01 * Vec3(cells[0], cells[1], cells[2]), cells};
  return p;
}

// 24 x 24 x 29 cells x 6 tets = 100,224 tets of 10 mm, a soft-tissue sized block.
inline Case block_case(const std::string& law, const ParamValues& params, Formulation formulation,
                       std::vector<PronyTerm> prony = {}, std::array<int, 3> cells = {24, 24, 29}) {
  Case c;
  c.file = "bench";
  c.run.end_time = 1;
  c.materials.push_back(bench_material("m", law, params, std::move(prony)));
  c.parts.push_back(bench_block("block", "m", formulation, Vec3::Zero(), cells));
  return c;
}

// The element kernel of a benchmark's second argument (the ElementKernel value; the label names
// it), so that the old scalar kernel and the batch kernels run side by side in one process.
inline ElementKernel kernel_argument(benchmark::State& st) {
  static constexpr std::array<const char*, 5> names{"batch", "scalar", "batch_sse2", "batch_avx2",
                                                    "batch_avx512"};
  const auto k = st.range(1);
  st.SetLabel(names.at(static_cast<size_t>(k)));
  return static_cast<ElementKernel>(k);
}

inline double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// One explicit step (velocity and position update, element pass, gather) per iteration, with
// st.range(0) threads and the kernel st.range(1) (kernel_argument); counters give ns per
// element per step.
inline void run_steps(benchmark::State& st, const Case& c) {
  const int threads = static_cast<int>(st.range(0));
  const ElementKernel kernel = kernel_argument(st);
  omp_set_num_threads(threads);
  const auto model = build_model(c);
  SolverState s = initial_state(*model);
  // A small compressive velocity field about the model's centre, so that laws see real
  // deformation and bulk viscosity.
  Vec3 lo = model->x0[0], hi = lo;
  for (const Vec3& x : model->x0)
    lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  const Vec3 centre = 0.5 * (lo + hi);
  for (size_t n = 0; n < s.v.size(); ++n)
    s.v[n] = -0.5 * (model->x0[n] - centre);
  const real dt = 1e-6;
  ElementPassSettings settings{dt, 1.5, 0.06, false, kernel};
  long elements = 0;
  for (const auto& b : model->blocks)
    elements += b.size();
  const double cpu_start = process_cpu_seconds();
  for (auto _ : st) {
    update_velocities(*model, 0.5 * dt, 0.5 * dt, s);
    update_positions(*model, dt, s);
    benchmark::DoNotOptimize(compute_internal_forces(*model, s, settings));
  }
  const double cpu_seconds = process_cpu_seconds() - cpu_start;
  st.counters["threads"] = threads;
  st.counters["elements"] = static_cast<double>(elements);
  st.counters["blocks"] = static_cast<double>(model->blocks.size());
  // Seconds per element per step (printed with an SI prefix, e.g. "85n" = 85 ns).
  st.counters["per_elem_step"] = benchmark::Counter(static_cast<double>(elements),
                                                    benchmark::Counter::kIsIterationInvariantRate |
                                                        benchmark::Counter::kInvert);
  // The same from the process's CPU time (all threads together): on a shared or oversubscribed
  // machine (a VM with steal time) the wall clock counts time the process was not running;
  // the CPU time does not. With one thread it is the cost of the work itself; with two, the
  // excess over the one-thread figure is the cost of sharing the work (barriers, imbalance).
  st.counters["cpu_per_elem_step"] =
      cpu_seconds / (static_cast<double>(st.iterations()) * static_cast<double>(elements));
}

inline const ParamValues elastic{{"E", 0.5e6}, {"nu", 0.43}};
inline const ParamValues mooney{{"nu", 0.49},  {"C10", 6206}, {"C01", 6206},
                                {"C20", 3492}, {"C02", 3492}, {"C11", 0}};
inline const ParamValues plastic{{"E", 11.5e9}, {"nu", 0.3}, {"sigma_y", 88e6}, {"E_t", 1.15e9},
                                 {"beta", 0.1}, {"C", 2.5},  {"P", 7}};

} // namespace blunt::bench
