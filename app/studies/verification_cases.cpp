#include "app/studies/verification_cases.hpp"

#include "model/build/build_model.hpp"
#include "model/elements/tet4.hpp"
#include "model/solver/run.hpp"
#include "model/solver/step_phases.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace blunt {

double VerificationCheck::error() const {
  return std::abs(computed - closed_form) / scale;
}

bool VerificationCheck::passed() const {
  return std::isfinite(computed) && error() <= tolerance;
}

namespace {

MaterialCase material(const std::string& law, real density, ParamValues params) {
  MaterialCase m;
  m.name = "m";
  m.law = law;
  m.density = density;
  m.params = std::move(params);
  m.where.file = "blunt verify";
  return m;
}

PartCase block(Vec3 size, std::array<int, 3> divisions, Formulation f) {
  PartCase p;
  p.name = "block";
  p.material = "m";
  p.formulation = f;
  p.block = BlockSource{Vec3::Zero(), size, divisions};
  p.where.file = "blunt verify";
  return p;
}

NodeSelection box(Vec3 lo, Vec3 hi) {
  NodeSelection s;
  s.kind = NodeSelection::Kind::box;
  s.box_min = lo;
  s.box_max = hi;
  return s;
}

// The laws the patch tests run, with seed 001's parameters for the tissues (Table 1, SI).
struct PatchLaw {
  std::string law;
  real density;
  ParamValues params;
  Formulation formulation;
};

PatchLaw elastic_tet4() {
  return {"elastic", 1000, {{"E", 1e6}, {"nu", 0.3}}, Formulation::tet4};
}
PatchLaw liver_anp() {
  return {"mooney_rivlin",
          1000,
          {{"nu", 0.49}, {"C10", 6206}, {"C01", 6206}, {"C20", 3492}, {"C02", 3492}, {"C11", 0}},
          Formulation::tet4_anp};
}
PatchLaw cortical_bone_tet4() {
  return {"plastic_kinematic",
          2000,
          {{"E", 11.5e9},
           {"nu", 0.3},
           {"sigma_y", 88e6},
           {"E_t", 1.15e9},
           {"beta", 0.1},
           {"C", 2.5},
           {"P", 7}},
          Formulation::tet4};
}

// Without rate effects (C = 0): the seed's Cowper-Symonds scaling of the yield stress by the
// total strain rate acts, once the element yields, as a viscosity that the explicit step does
// not resolve (see patch_dynamic_bone_rate_tet4 below and docs/time_loop.md).
// With the rate taken from the plastic strain and solved within the step (VP = 1).
PatchLaw cortical_bone_viscoplastic_tet4() {
  PatchLaw law = cortical_bone_tet4();
  law.params["VP"] = 1;
  return law;
}

PatchLaw cortical_bone_no_rate_tet4() {
  PatchLaw law = cortical_bone_tet4();
  law.params["C"] = 0;
  return law;
}

// A unit cube of cells x cells x cells hexahedra (six tets each), made irregular by
// distort_unit_cube_interior.
Model distorted_patch(Case c, const PatchLaw& law, int cells, std::vector<bool>& interior) {
  c.materials.push_back(material(law.law, law.density, law.params));
  c.parts.push_back(block(Vec3(1, 1, 1), {cells, cells, cells}, law.formulation));
  Model m = *build_model(c);
  interior = distort_unit_cube_interior(m, cells);
  return m;
}

// The largest spread of each Cauchy component over the elements, against the largest component.
real stress_spread(const std::vector<std::array<real, 6>>& cauchy, real& scale) {
  scale = 0;
  for (const auto& s : cauchy)
    for (const real v : s)
      scale = std::max(scale, std::abs(v));
  real spread = 0;
  for (const auto& s : cauchy)
    for (int k = 0; k < 6; ++k)
      spread = std::max(spread, std::abs(s[k] - cauchy.front()[k]));
  return spread;
}

// Static patch test: a linear displacement field x = A X + b on the irregular patch gives F = A
// in every element, one stress everywhere and no net internal force at an interior node.
std::vector<VerificationCheck> static_patch(const PatchLaw& law) {
  Case c;
  c.run.end_time = 1;
  std::vector<bool> interior;
  const Model m = distorted_patch(c, law, 3, interior);
  Mat3 A;
  A << 1.05, 0.02, -0.01, 0.03, 0.97, 0.015, -0.02, 0.01, 1.02;
  const Vec3 shift(0.1, -0.2, 0.3);
  SolverState s = initial_state(m);
  for (size_t n = 0; n < s.x.size(); ++n)
    s.x[n] = A * m.x0[n] + shift;
  const ElementPassSettings settings{1e-6, 1.5, 0.06, true};
  compute_internal_forces(m, s, settings);
  real F_error = 0;
  const TetBlock& b = m.blocks.front();
  for (index_t e = 0; e < b.size(); ++e) {
    const auto& t = b.nodes[e];
    const Mat3 F = tet4::nodal_gradient({s.x[t[0]], s.x[t[1]], s.x[t[2]], s.x[t[3]]}, b.grad_N0[e]);
    F_error = std::max(F_error, (F - A).cwiseAbs().maxCoeff());
  }
  real stress_scale = 0;
  const real spread = stress_spread(s.blocks.front().cauchy, stress_scale);
  real force = 0;
  for (size_t n = 0; n < s.x.size(); ++n)
    if (interior[n]) force = std::max(force, s.f_int[n].norm());
  const real face_force = stress_scale / 9; // the stress on a face of a third of the cube's side
  return {{"largest |F - A| over the elements", "1", F_error, 0, 1, 1e-12},
          {"largest spread of a stress component", "Pa", spread, 0, stress_scale, 1e-9},
          {"largest net internal force at an interior node", "N", force, 0, face_force, 1e-9}};
}

// Dynamic patch test: every node starts on the velocity field v = L X and the boundary nodes are
// driven along it, so the exact motion is x = X + t L X with F = I + t L uniform, its stress
// uniform and every interior node force-free: the interior must stay on the field, step after
// step, through a finite deformation. No bulk viscosity: its linear term scales with each
// element's size and would make the pressure of a uniform compression non-uniform.
// `step_fraction` scales the step (the same end time, so 1 / step_fraction times the steps).
std::vector<VerificationCheck> dynamic_patch(const PatchLaw& law, real final_strain, int steps,
                                             real step_fraction = 1) {
  Case c;
  c.run.end_time = 1;
  c.run.bulk_viscosity_linear = 0;
  c.run.bulk_viscosity_quadratic = 0;
  std::vector<bool> interior;
  Model m = distorted_patch(c, law, 4, interior);
  const real end_time = steps * m.summary.initial_dt;
  Mat3 L;
  L << -0.6, 0.4, 0.1, 0.2, 0.3, -0.3, -0.1, 0.25, 0.2;
  L *= final_strain / end_time; // the largest rate entry gives final_strain at end_time
  for (size_t n = 0; n < m.x0.size(); ++n) {
    m.v0[n] = L * m.x0[n];
    if (interior[n]) continue;
    NodeConstraint driven;
    driven.name = "field";
    driven.nodes = {static_cast<index_t>(n)};
    driven.velocity = m.v0[n];
    m.constraints.push_back(driven);
  }
  m.run.end_time = end_time;
  m.run.dt_safety *= step_fraction;
  m.run.frame_interval = end_time;
  m.run.history_interval = 0;

  struct LastFrame : Observer {
    Frame frame;
    void on_frame(const Frame& f) override { frame = f; }
  } last;
  const RunStatistics st = run_model(m, last);
  const Frame& f = last.frame;
  real position_error = 0, field = 0;
  for (size_t n = 0; n < m.x0.size(); ++n) {
    const Vec3 exact = m.x0[n] + f.time * (L * m.x0[n]);
    field = std::max(field, (exact - m.x0[n]).norm());
    if (interior[n] && n < f.positions.size())
      position_error = std::max(position_error, (f.positions[n] - exact).norm());
  }
  real F_error = 0;
  const Mat3 F_exact = Mat3::Identity() + f.time * L;
  for (const Mat3& F : f.deformation_gradients)
    F_error = std::max(F_error, (F - F_exact).cwiseAbs().maxCoeff());
  real stress_scale = 0;
  const auto cauchy = f.element_tensors.find("cauchy_stress");
  const real spread = cauchy == f.element_tensors.end()
                          ? std::numeric_limits<real>::quiet_NaN()
                          : stress_spread(cauchy->second, stress_scale);
  const bool ran = st.completed && f.positions.size() == m.x0.size();
  const real nan = std::numeric_limits<real>::quiet_NaN();
  return {{"the run completes (1: yes)", "1", ran ? 1.0 : 0.0, 1, 1, 0},
          {"largest distance of an interior node from the field", "m", ran ? position_error : nan,
           0, field, 1e-9},
          {"largest |F - (I + t L)| over the elements", "1", ran ? F_error : nan, 0, 1, 1e-9},
          {"largest spread of a stress component", "Pa", ran ? spread : nan, 0,
           std::max(stress_scale, 1e-300), 1e-7}};
}

// History series of a run, by column name.
struct Histories : Observer {
  std::vector<std::string> columns;
  std::vector<std::vector<real>> rows;
  void on_start(const FrameTopology&, const std::vector<std::string>& c) override { columns = c; }
  void on_history(std::span<const real> row) override { rows.emplace_back(row.begin(), row.end()); }
  std::vector<real> series(const std::string& name) const {
    const auto c = std::find(columns.begin(), columns.end(), name);
    std::vector<real> out;
    for (const auto& r : rows)
      out.push_back(c == columns.end() ? std::nan("")
                                       : r[static_cast<size_t>(c - columns.begin())]);
    return out;
  }
};

// The time at which a series first crosses `level`, interpolated linearly between rows.
real crossing_time(const std::vector<real>& t, const std::vector<real>& y, real level) {
  for (size_t i = 1; i < y.size(); ++i)
    if ((y[i - 1] - level) * (y[i] - level) <= 0 && y[i] != y[i - 1])
      return t[i - 1] + (level - y[i - 1]) * (t[i] - t[i - 1]) / (y[i] - y[i - 1]);
  return std::nan("");
}

HistoryCase node_history(const std::string& name, Vec3 point) {
  HistoryCase h;
  h.kind = HistoryCase::Kind::node;
  h.name = name;
  h.point = point;
  return h;
}

// A laterally confined steel bar struck at one end: the front (half the imposed velocity)
// travels at the dilatational speed c = sqrt(E (1 - nu) / ((1 + nu) (1 - 2 nu) rho)).
std::vector<VerificationCheck> bar_wave_speed() {
  const real E = 210e9, nu = 0.3, rho = 7850;
  Case c;
  c.run.end_time = 30e-6;
  c.materials.push_back(material("elastic", rho, {{"E", E}, {"nu", nu}}));
  c.parts.push_back(block(Vec3(0.2, 0.002, 0.002), {100, 1, 1}, Formulation::tet4));
  c.fixes.push_back(FixCase{box(Vec3(-1, -1, -1), Vec3(1, 1, 1)), {false, true, true}, "lateral"});
  c.prescribed_velocities.push_back(VelocityCase{
      box(Vec3(-1, -1, -1), Vec3(1e-9, 1, 1)), Vec3(1, 0, 0), {true, false, false}, "striker"});
  c.histories = {node_history("a", Vec3(0.05, 0, 0)), node_history("b", Vec3(0.15, 0, 0))};
  Histories h;
  run_model(*build_model(c), h);
  const auto t = h.series("time");
  const real ta = crossing_time(t, h.series("a.vx"), 0.5);
  const real tb = crossing_time(t, h.series("b.vx"), 0.5);
  const real speed = std::sqrt(E * (1 - nu) / ((1 + nu) * (1 - 2 * nu)) / rho);
  return {{"speed of the front between 50 and 150 mm", "m/s", 0.1 / (tb - ta), speed, speed, 0.02}};
}

// Free axial vibration of a clamped rubber bar without bulk viscosity over 2000 steps: kinetic
// plus internal energy stays that of the start while they swap (the central difference scheme
// conserves a nearby energy; Belytschko, Liu & Moran 2000, sec. 6.2).
std::vector<VerificationCheck> bar_free_vibration() {
  Case c;
  c.materials.push_back(material("elastic", 1000, {{"E", 1e6}, {"nu", 0.3}}));
  c.parts.push_back(block(Vec3(0.1, 0.01, 0.01), {20, 2, 2}, Formulation::tet4));
  c.fixes.push_back(FixCase{box(Vec3(-1, -1, -1), Vec3(1e-9, 1, 1)), {true, true, true}, "clamp"});
  c.initial_velocities.push_back(VelocityCase{
      box(Vec3(-1, -1, -1), Vec3(1, 1, 1)), Vec3(0.5, 0, 0), {true, false, false}, "push"});
  c.run.bulk_viscosity_linear = 0;
  c.run.bulk_viscosity_quadratic = 0;
  c.run.end_time = 2000 * build_model(c)->summary.initial_dt;
  Histories h;
  run_model(*build_model(c), h);
  const auto ke = h.series("kinetic_energy"), ie = h.series("internal_energy");
  real worst = 0, ke_min = ke.empty() ? 0 : ke.front();
  for (size_t i = 0; i < ke.size(); ++i) {
    worst = std::max(worst, std::abs(ke[i] + ie[i] - ke.front() - ie.front()));
    ke_min = std::min(ke_min, ke[i]);
  }
  const real e0 = ke.empty() ? std::nan("") : ke.front() + ie.front();
  return {{"largest |KE + IE - E0|", "J", worst, 0, e0, 0.005},
          {"lowest kinetic energy (it swaps into strain energy)", "J", ke_min, 0, e0, 0.2}};
}

constexpr VerificationCase cases[] = {
    {"patch_static_elastic_tet4",
     "a linear displacement field on a distorted patch: F = A in every element, one stress, no "
     "net force at an interior node",
     [] { return static_patch(elastic_tet4()); }},
    {"patch_static_liver_anp",
     "the same with seed 001's Mooney-Rivlin liver (nu 0.49) on averaged-nodal-pressure tets",
     [] { return static_patch(liver_anp()); }},
    {"patch_static_bone_tet4", "the same with seed 001's elastic-plastic cortical bone",
     [] { return static_patch(cortical_bone_tet4()); }},
    {"patch_dynamic_elastic_tet4",
     "a linear velocity field v = L X driven on the boundary of a distorted patch for 2000 "
     "steps to 20 % strain: the interior follows x = X + t L X, F = I + t L",
     [] { return dynamic_patch(elastic_tet4(), 0.2, 2000); }},
    {"patch_dynamic_liver_anp", "the same with the liver on averaged-nodal-pressure tets",
     [] { return dynamic_patch(liver_anp(), 0.2, 2000); }},
    {"patch_dynamic_bone_tet4",
     "the same with the cortical bone without rate effects, through yield (2 % strain)",
     [] { return dynamic_patch(cortical_bone_no_rate_tet4(), 0.02, 2000); }},
    {"patch_dynamic_bone_rate_tet4",
     "the same with seed 001's rate effects (C = 2.5 /s, P = 7) at 1/30 of the step: the rate "
     "term's explicit limit (at the full step the interior leaves the field by 3e-4 in F)",
     [] { return dynamic_patch(cortical_bone_tet4(), 0.02, 2000, 1.0 / 30); }},
    {"patch_dynamic_bone_viscoplastic_tet4",
     "the same with seed 001's rate effects in the viscoplastic form (VP = 1) at the full step",
     [] { return dynamic_patch(cortical_bone_viscoplastic_tet4(), 0.02, 2000); }},
    {"bar_wave_speed",
     "a confined steel bar struck at one end: the front travels at the dilatational speed",
     bar_wave_speed},
    {"bar_free_vibration",
     "a clamped bar vibrating freely for 2000 steps: kinetic plus internal energy is kept",
     bar_free_vibration},
};

} // namespace

std::vector<bool> distort_unit_cube_interior(Model& m, int cells) {
  std::mt19937 rng(7);
  const real h = 1.0 / cells;
  std::uniform_real_distribution<real> jitter(-0.1 * h, 0.1 * h);
  std::vector<bool> interior(m.x0.size(), false);
  for (size_t n = 0; n < m.x0.size(); ++n) {
    const Vec3& X = m.x0[n];
    interior[n] = (X.array() > 1e-9).all() && (X.array() < 1 - 1e-9).all();
    if (interior[n]) m.x0[n] += Vec3(jitter(rng), jitter(rng), jitter(rng));
  }
  for (TetBlock& b : m.blocks)
    for (index_t e = 0; e < b.size(); ++e) {
      const auto& t = b.nodes[e];
      const std::array<Vec3, 4> X{m.x0[t[0]], m.x0[t[1]], m.x0[t[2]], m.x0[t[3]]};
      b.grad_N0[e] = tet4::shape_gradients(X);
      b.volume0[e] = tet4::signed_volume(X[0], X[1], X[2], X[3]);
    }
  return interior;
}

std::span<const VerificationCase> verification_cases() {
  return cases;
}

} // namespace blunt
