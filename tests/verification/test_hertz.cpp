// Hertz impact: an elastic sphere dropped at low speed on a rigid plane. The peak contact force
// of a quasi-static Hertz contact is F = 4/3 E* sqrt(R) d^(3/2) at the deepest approach
// d = (15 m v^2 / (16 E* sqrt(R)))^(2/5), E* = E / (1 - nu^2) (Johnson, Contact Mechanics,
// 1985, sec. 11.4). The impact lasts 2.94 d / v, about six wave transits of the sphere, so the
// quasi-static solution applies.
#include "tests/support/model_cases.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

namespace blunt {
namespace {

using namespace blunt::testing;

TEST(Hertz, PeakForceOfASphereOnARigidPlane) {
  const real R = 0.05, E = 1e6, nu = 0.3, rho = 1000, v = 0.5;
  const real mass = 4.0 / 3.0 * std::numbers::pi * R * R * R * rho;
  const real E_star = E / (1 - nu * nu);
  const real depth = std::pow(15 * mass * v * v / (16 * E_star * std::sqrt(R)), 0.4);
  const real peak = 4.0 / 3.0 * E_star * std::sqrt(R) * std::pow(depth, 1.5);
  const real duration = 2.94 * depth / v;

  Case c;
  c.run.end_time = 1.1 * duration;
  c.run.history_interval = duration / 400;
  c.materials.push_back(material("rubber", "elastic", rho, {{"E", E}, {"nu", nu}}));
  c.materials.push_back(material("steel", "rigid", 7800, {}));
  const PartCase ball = shape_part("ball", "rubber", SphereShape{Vec3(0, 0, R + 1e-4), R}, 0.005);
  c.parts.push_back(ball);
  c.parts.push_back(held(
      block_part("ground", "steel", Vec3(-0.06, -0.06, -0.01), Vec3(0.12, 0.12, 0.01), {2, 2, 1})));
  c.initial_velocities.push_back(
      velocity("drop", part_nodes("ball"), Vec3(0, 0, -v), {true, true, true}));
  c.contacts.push_back(contact("ground", "ball"));
  c.contacts.back().name = "contact";

  RecordingObserver rec;
  ASSERT_TRUE(run_model(*build_model(c), rec).completed);
  const auto fz = rec.series("contact.fz");
  const real simulated = -*std::min_element(fz.begin(), fz.end()); // the ball pushes down
  EXPECT_NEAR(simulated / peak, 1.0, 0.10)
      << "simulated " << simulated << " N, Hertz " << peak << " N";
}

} // namespace
} // namespace blunt
