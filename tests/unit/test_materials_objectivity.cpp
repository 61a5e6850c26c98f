// Objectivity: superposing a (time-varying) rigid rotation Q on a deformation path,
// F -> Q F and F_prev -> Q_prev F_prev, must give sigma -> Q sigma Q^T with unchanged invariants,
// stored energy, plastic strain and dissipation, for every law, including a plastic state past
// yield (with rate effects) and a viscoelastic state with history.
#include "model/materials/blatz_ko_foam.hpp"
#include "model/materials/elastic.hpp"
#include "model/materials/mooney_rivlin.hpp"
#include "model/materials/ogden.hpp"
#include "model/materials/plastic_kinematic.hpp"
#include "model/materials/viscoelastic.hpp"
#include "tests/unit/test_materials_support.hpp"

#include <array>
#include <gtest/gtest.h>

namespace blunt {
namespace {

constexpr int n_steps = 50;
constexpr real dt = 2e-5;

// A general path: stretch, shear and volume change, large enough to yield the trabecular bone.
Mat3 path(int k) {
  const real t = real(k) / n_steps;
  Mat3 F;
  F << 1 + 0.25 * t, 0.3 * t, -0.05 * t, 0.1 * t * t, 1 - 0.1 * t, 0.15 * t, 0.02 * t, -0.08 * t,
      1 + 0.05 * t * t;
  return F;
}

Mat3 spin(int k) {
  return test::rotation(Vec3(0.3, -1, 0.6), 0.09 * k + 0.4);
}

Vec3 invariants(const Mat3& s) {
  return Vec3(s.trace(), 0.5 * (s.trace() * s.trace() - (s * s).trace()), s.determinant());
}

template <class Law> void check_objective(const Law& law) {
  typename Law::State a{}, b{};
  for (int k = 1; k <= n_steps; ++k) {
    const Mat3 F = path(k), F_prev = path(k - 1);
    const Mat3 Q = spin(k), Q_prev = spin(k - 1);
    const LawOutput ref = test::step(law, a, F, F_prev, dt);
    const LawOutput rot = test::step(law, b, Q * F, Q_prev * F_prev, dt);
    const real scale = test::max_abs(ref.cauchy);
    SCOPED_TRACE(testing::Message() << "step " << k);
    EXPECT_LT(test::max_abs(rot.cauchy - Q * ref.cauchy * Q.transpose()), 1e-9 * scale);
    const Vec3 ia = invariants(ref.cauchy), ib = invariants(rot.cauchy);
    EXPECT_NEAR(ia[0], ib[0], 1e-9 * scale);
    EXPECT_NEAR(ia[1], ib[1], 1e-9 * scale * scale);
    EXPECT_NEAR(ia[2], ib[2], 1e-9 * scale * scale * scale);
    EXPECT_NEAR(ref.stored_energy, rot.stored_energy, 1e-9 * std::abs(ref.stored_energy));
    EXPECT_NEAR(ref.plastic_strain, rot.plastic_strain, 1e-9);
    EXPECT_NEAR(ref.dissipation_increment, rot.dissipation_increment,
                1e-8 * std::abs(ref.stored_energy));
    EXPECT_NEAR(ref.wave_speed, rot.wave_speed, 1e-9 * ref.wave_speed);
  }
}

const MooneyRivlinLaw::Params liver{
    .density = 1040, .nu = 0.49, .C10 = 6206, .C01 = 6206, .C20 = 3492, .C02 = 3492};
const std::array<PronyTerm, 2> prony{PronyTerm{3000, 2000}, PronyTerm{1500, 20000}};

TEST(MaterialsObjectivity, BlatzKoFoam) {
  check_objective(BlatzKoFoamLaw({.density = 200, .mu = 2e3}));
}

TEST(MaterialsObjectivity, Elastic) {
  check_objective(ElasticLaw({.density = 900, .E = 0.5e6, .nu = 0.43}));
}

TEST(MaterialsObjectivity, MooneyRivlin) {
  check_objective(MooneyRivlinLaw(liver));
}

TEST(MaterialsObjectivity, Ogden) {
  // seed 000 hepatic vein (steep: alpha1 = 10.3043), a compressible three-term set whose
  // deviator is not swamped by the pressure, and the vein with Prony history
  const OgdenLaw::Params vein{.density = 1100, .nu = 0.4999, .mu1 = 0.0196e6, .alpha1 = 10.3043};
  check_objective(OgdenLaw(vein));
  check_objective(test::three_term_ogden(0.3));
  check_objective(Viscoelastic<OgdenLaw>(vein, prony));
}

TEST(MaterialsObjectivity, ViscoelasticWithHistory) {
  const Viscoelastic<MooneyRivlinLaw> law(liver, prony);
  check_objective(law);
  check_objective(Viscoelastic<ElasticLaw>({.density = 900, .E = 0.5e6, .nu = 0.43}, prony));
  // the history really matters along this path: the viscous part is not negligible
  Viscoelastic<MooneyRivlinLaw>::State s{};
  LawOutput out;
  for (int k = 1; k <= n_steps; ++k)
    out = test::step(law, s, path(k), path(k - 1), dt);
  const LawOutput elastic = test::evaluate(MooneyRivlinLaw(liver), path(n_steps));
  const Mat3 dev = elastic.cauchy - elastic.cauchy.trace() / 3 * Mat3::Identity();
  EXPECT_GT(test::max_abs(out.cauchy - elastic.cauchy), 0.05 * test::max_abs(dev));
}

TEST(MaterialsObjectivity, PlasticPastYield) {
  const PlasticKinematicLaw law({.density = 1000,
                                 .E = 40e6,
                                 .nu = 0.45,
                                 .sigma_y = 2.2e6,
                                 .E_t = 1e6,
                                 .beta = 0.1,
                                 .C = 2.5,
                                 .P = 7});
  check_objective(law);
  PlasticKinematicLaw::State s{};
  LawOutput out;
  for (int k = 1; k <= n_steps; ++k)
    out = test::step(law, s, path(k), path(k - 1), dt);
  EXPECT_GT(out.plastic_strain, 0.05); // the path went well past yield
}

} // namespace
} // namespace blunt
