// Nearly incompressible (nu = 0.4999) block in quasi-static compression, plain tet against the
// averaged-nodal-pressure tet.
//
// Homogeneous compression (frictionless platens, or lateral confinement) is a linear field that
// every linear tet reproduces exactly (see the patch test), so both formulations must match the
// analytic force there. Locking shows when the field is not homogeneous: with bonded platens
// the block must barrel, which linear tets can only do by changing volume, so the plain tet's
// volumetric stiffness (K/G = 5000) enters the bending-like modes and the force explodes; the
// averaged pressure relaxes that constraint. At nu = 0.3 the two formulations agree, which shows
// the difference is volumetric locking, not mesh coarseness.
#include "tests/support/model_cases.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <iostream>

namespace blunt {
namespace {

using namespace blunt::testing;

enum class Platens { frictionless, confined, bonded };

constexpr real L = 0.1;         // block edge, m
constexpr real E = 3e4;         // Pa
constexpr real strain = 0.005;  // final nominal compression
constexpr real load_time = 0.5; // s, about 16 shear-wave transits: quasi-static

// Secant stiffness F / (A strain) from a least-squares fit of the bottom reaction against the
// platen displacement over the second half of the loading, which averages the small dynamic
// ringing left by the ramp.
real compression_modulus(Platens platens, Formulation f, real nu) {
  Case c;
  c.run.end_time = load_time;
  c.run.history_interval = load_time / 200;
  c.materials.push_back(material("gel", "elastic", 1000, {{"E", E}, {"nu", nu}}));
  c.parts.push_back(block_part("block", "gel", Vec3::Zero(), Vec3(L, L, L), {4, 4, 4}, f));
  const real eps = 1e-9;
  const NodeSelection bottom = box(Vec3(-1, -1, -1), Vec3(1, 1, eps));
  const NodeSelection top = box(Vec3(-1, -1, L - eps), Vec3(1, 1, 1));
  const real v = strain * L / load_time;
  VelocityCase platen;
  switch (platens) {
  case Platens::frictionless:
    c.fixes.push_back(fix("base", bottom, {false, false, true}));
    c.fixes.push_back(fix("sym_x", box(Vec3(-1, -1, -1), Vec3(eps, 1, 1)), {true, false, false}));
    c.fixes.push_back(fix("sym_y", box(Vec3(-1, -1, -1), Vec3(1, eps, 1)), {false, true, false}));
    platen = velocity("platen", top, Vec3(0, 0, -v), {false, false, true});
    break;
  case Platens::confined:
    c.fixes.push_back(fix("base", bottom, {false, false, true}));
    c.fixes.push_back(fix("wall_x0", box(Vec3(-1, -1, -1), Vec3(eps, 1, 1)), {true, false, false}));
    c.fixes.push_back(
        fix("wall_x1", box(Vec3(L - eps, -1, -1), Vec3(1, 1, 1)), {true, false, false}));
    c.fixes.push_back(fix("wall_y0", box(Vec3(-1, -1, -1), Vec3(1, eps, 1)), {false, true, false}));
    c.fixes.push_back(
        fix("wall_y1", box(Vec3(-1, L - eps, -1), Vec3(1, 1, 1)), {false, true, false}));
    platen = velocity("platen", top, Vec3(0, 0, -v), {false, false, true});
    break;
  case Platens::bonded:
    c.fixes.push_back(fix("base", bottom, {true, true, true}));
    platen = velocity("platen", top, Vec3(0, 0, -v), {true, true, true});
    break;
  }
  platen.rise_time = 0.1 * load_time;
  c.prescribed_velocities.push_back(platen);
  c.histories.push_back(target_history(HistoryCase::Kind::boundary, "platen"));
  RecordingObserver rec;
  const RunStatistics st = run_model(*build_model(c), rec);
  EXPECT_TRUE(st.completed) << st.stop_reason;

  // Platen displacement from its velocity ramp: u(t) = v (t - t_r/2) after the ramp.
  const real tr = platen.rise_time;
  const auto t = rec.series("time"), fz = rec.series("platen.fz");
  real sxx = 0, sxy = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    if (t[i] < 0.5 * load_time) continue;
    const real u = v * (t[i] - 0.5 * tr);
    sxx += u * u;
    sxy += u * (-fz[i]); // the reaction on the platen pushes back (+z)
  }
  const real stiffness = sxy / sxx; // N/m
  return stiffness * L / (L * L);
}

real constrained_modulus(real nu) {
  return E * (1 - nu) / ((1 + nu) * (1 - 2 * nu));
}

TEST(Locking, HomogeneousCompressionMatchesAnalyticForBothFormulations) {
  const real nu = 0.4999;
  for (const Formulation f : {Formulation::tet4, Formulation::tet4_anp}) {
    const real unconfined = compression_modulus(Platens::frictionless, f, nu);
    EXPECT_NEAR(unconfined / E, 1.0, 0.05) << "unconfined, formulation " << int(f);
    const real confined = compression_modulus(Platens::confined, f, nu);
    EXPECT_NEAR(confined / constrained_modulus(nu), 1.0, 0.05)
        << "confined, formulation " << int(f);
  }
}

TEST(Locking, BondedCompressionLocksThePlainTetOnlyWhenNearlyIncompressible) {
  const real plain = compression_modulus(Platens::bonded, Formulation::tet4, 0.4999);
  const real anp = compression_modulus(Platens::bonded, Formulation::tet4_anp, 0.4999);
  // Bonded platens stiffen an incompressible cube (shape factor 1/4) by some tens of percent
  // over E (Gent & Lindley 1959 estimate 1.1 - 1.3 for thin blocks; this 4 x 4 x 4 mesh gives
  // about 1.6 with the averaged pressure). The locked plain tet is more than ten times beyond.
  EXPECT_GT(plain / anp, 10.0) << "plain " << plain << " Pa, averaged " << anp << " Pa";
  EXPECT_GT(anp / E, 1.0);
  EXPECT_LT(anp / E, 2.0);

  const real plain_03 = compression_modulus(Platens::bonded, Formulation::tet4, 0.3);
  const real anp_03 = compression_modulus(Platens::bonded, Formulation::tet4_anp, 0.3);
  std::cout << "bonded compression modulus / E: nu = 0.4999 plain " << plain / E << ", averaged "
            << anp / E << "; nu = 0.3 plain " << plain_03 / E << ", averaged " << anp_03 / E
            << "\n";
  EXPECT_NEAR(plain_03 / anp_03, 1.0, 0.15);
}

} // namespace
} // namespace blunt
