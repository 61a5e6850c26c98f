// The Blatz-Ko foam against its closed forms: uniaxial stress (lateral stretch l^(-1/4), axial
// stress mu (1 - l^(-5/2)); Blatz & Ko 1962), the small-strain constants (E = 5/2 mu, nu = 1/4),
// the pressure under pure dilation, unbounded as the volume collapses, where the quadratic
// volumetric energy of "elastic" is not; the parameter check. The common checks (stress = energy
// derivative, objectivity, wave-speed bound) are in test_materials_energy.cpp,
// test_materials_objectivity.cpp and test_materials_wave_speed.cpp.
#include "model/materials/blatz_ko_foam.hpp"
#include "model/materials/elastic.hpp"
#include "model/materials/law_registry.hpp"
#include "tests/unit/test_materials_support.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <stdexcept>

namespace blunt {
namespace {

const BlatzKoFoamLaw foam({.density = 200, .mu = 2e3});

Mat3 diagonal(real a, real b, real c) {
  return Vec3(a, b, c).asDiagonal();
}

TEST(MaterialsBlatzKoFoam, UniaxialStressMatchesTheClosedForm) {
  for (real l : {0.3, 0.6, 0.9, 1.1, 1.5, 2.5}) {
    SCOPED_TRACE(l);
    const real lateral = std::pow(l, -0.25);
    const Mat3 sigma = test::evaluate(foam, diagonal(l, lateral, lateral)).cauchy;
    const real expected = 2e3 * (1 - std::pow(l, -2.5));
    EXPECT_NEAR(sigma(0, 0), expected, 1e-12 * 2e3);
    EXPECT_NEAR(sigma(1, 1), 0, 1e-12 * 2e3); // the lateral faces are free
    EXPECT_NEAR(sigma(2, 2), 0, 1e-12 * 2e3);
  }
}

TEST(MaterialsBlatzKoFoam, SmallStrainIsLinearElasticityWithPoissonAQuarter) {
  const real e = 1e-7, mu = 2e3;
  // Uniaxial strain: sigma_11 = (lambda + 2 mu) e, sigma_22 = lambda e, with lambda = mu.
  const Mat3 sigma = test::evaluate(foam, diagonal(1 + e, 1, 1)).cauchy;
  EXPECT_NEAR(sigma(0, 0) / e, 3 * mu, 1e-5 * mu);
  EXPECT_NEAR(sigma(1, 1) / e, mu, 1e-5 * mu);
  // Uniaxial stress: lateral strain -nu e with nu = 1/4, E = 5/2 mu.
  const real l = 1 + e, lateral = std::pow(l, -0.25);
  EXPECT_NEAR((lateral - 1) / e, -0.25, 1e-6);
  EXPECT_NEAR(test::evaluate(foam, diagonal(l, lateral, lateral)).cauchy(0, 0) / e, 2.5 * mu,
              1e-5 * mu);
  EXPECT_DOUBLE_EQ(foam.bulk_modulus(), 5.0 / 3.0 * mu);
  EXPECT_NEAR(foam.reference_wave_speed(), std::sqrt(3 * mu / 200), 1e-12);
}

TEST(MaterialsBlatzKoFoam, PressureUnderDilationGrowsWithoutBoundAsTheVolumeCollapses) {
  for (real J : {0.05, 0.3, 0.8, 1.0, 1.4}) {
    SCOPED_TRACE(J);
    const LawOutput out = test::evaluate(foam, Mat3::Identity() * std::cbrt(J));
    const real p = 2e3 * (1 - std::pow(J, -5.0 / 3.0));
    EXPECT_NEAR(out.cauchy(0, 0), p, 1e-12 * std::abs(p) + 1e-9);
    EXPECT_NEAR(out.cauchy(1, 1), p, 1e-12 * std::abs(p) + 1e-9);
    EXPECT_NEAR(out.cauchy(0, 1), 0, 1e-9);
    EXPECT_NEAR(foam.pressure(J), p, 1e-12 * std::abs(p) + 1e-9);
    // W = mu/2 (3 J^(-2/3) + 2 J - 5) under pure dilation
    EXPECT_NEAR(out.stored_energy, 1e3 * (3 * std::pow(J, -2.0 / 3.0) + 2 * J - 5),
                1e-12 * 2e3 / (J * J));
  }
  // At a twentieth of its volume the foam pushes back with 146 mu; the neo-Hookean solid of the
  // same small-strain constants (E = 5/2 mu, nu = 1/4, K = 5/3 mu) with its quadratic
  // volumetric energy never exceeds K = 1.67 mu in compression.
  const ElasticLaw same_small_strain({.density = 200, .E = 5e3, .nu = 0.25});
  EXPECT_LT(foam.pressure(0.05), -100 * 2e3);
  EXPECT_GT(same_small_strain.pressure(0.05), -same_small_strain.bulk_modulus());
}

TEST(MaterialsBlatzKoFoam, TheCatalogueBuildsItAndRefusesABadModulus) {
  const AnyLaw law = make_law("blatz_ko_foam", 200, {{"mu", 2e3}}, {});
  ASSERT_TRUE(std::holds_alternative<BlatzKoFoamLaw>(law));
  EXPECT_DOUBLE_EQ(std::get<BlatzKoFoamLaw>(law).shear_modulus(), 2e3);
  EXPECT_THROW(BlatzKoFoamLaw({.density = 200, .mu = 0}), std::invalid_argument);
  EXPECT_THROW(BlatzKoFoamLaw({.density = 0, .mu = 2e3}), std::invalid_argument);
}

} // namespace
} // namespace blunt
