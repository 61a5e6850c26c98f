// The contact pass alone: a soft block pressed by a rigid plate, every top node in contact, per
// surface node of the block and step; with and without a broad-phase search in the step. Run:
//   build/bench/blunt_bench --benchmark_filter=contact
#include "model/build/build_model.hpp"
#include "model/contact/penalty_contact.hpp"
#include "model/solver/step_phases.hpp"

#include <benchmark/benchmark.h>
#include <omp.h>

namespace {

using namespace blunt;

// A 240 x 240 x 60 mm block of 10 mm cells (20,736 tets) under a rigid plate that has sunk
// 0.1 mm into its top face.
Case pressed_block() {
  Case c;
  c.file = "bench";
  c.run.end_time = 1;
  MaterialCase m;
  m.name = "liver";
  m.law = "mooney_rivlin";
  m.density = 1040;
  m.params = {{"nu", 0.49}, {"C10", 6206}, {"C01", 6206}, {"C20", 3492}, {"C02", 3492}, {"C11", 0}};
  c.materials.push_back(m);
  MaterialCase steel;
  steel.name = "steel";
  steel.law = "rigid";
  steel.density = 7800;
  c.materials.push_back(steel);
  PartCase block;
  block.name = "block";
  block.material = "liver";
  block.block = BlockSource{Vec3::Zero(), Vec3(0.24, 0.24, 0.06), {24, 24, 6}};
  c.parts.push_back(block);
  PartCase plate;
  plate.name = "plate";
  plate.material = "steel";
  plate.block = BlockSource{Vec3(-0.02, -0.02, 0.0601), Vec3(0.28, 0.28, 0.01), {4, 4, 1}};
  c.parts.push_back(plate);
  ContactCase k;
  k.name = "press";
  k.part_a = "plate";
  k.part_b = "block";
  k.friction = {0.5, 0.4, 0};
  c.contacts.push_back(k);
  return c;
}

void run_contact(benchmark::State& st, bool search_every_step) {
  omp_set_num_threads(static_cast<int>(st.range(0)));
  const auto model = build_model(pressed_block());
  SolverState s = initial_state(*model);
  for (const index_t n : model->part_nodes[1])
    s.x[n].z() -= 2e-4; // the plate sinks 0.1 mm into the block
  for (const index_t n : model->part_nodes[1])
    s.v[n] = Vec3(0.1, 0, -1);
  compute_contact_forces(*model, s, 0);
  for (auto _ : st) {
    if (search_every_step) s.contact.pairs[0].search_due = true;
    compute_contact_forces(*model, s, 1e-6);
  }
  const auto slave_nodes = static_cast<double>(model->contact_surfaces[1].nodes.size());
  st.counters["surface_nodes"] = slave_nodes;
  st.counters["in_contact"] = static_cast<double>(s.contact.pairs[0].active_nodes);
  st.counters["per_node_step"] = benchmark::Counter(
      slave_nodes, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_contact_pass(benchmark::State& st) {
  run_contact(st, false);
}
void BM_contact_pass_with_search(benchmark::State& st) {
  run_contact(st, true);
}

} // namespace

BENCHMARK(BM_contact_pass)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_contact_pass_with_search)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();
