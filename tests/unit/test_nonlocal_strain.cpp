// The nonlocal average of the element strain (injury/nonlocal_average.hpp) on boxes of Kuhn
// tetrahedra: a uniform field is left as it is, a single hot element is diluted by its share of
// the averaging volume, a linear field averages to its value at the point on two meshes of
// different density, and the result does not depend on the number of threads. Then the injury
// observer: the averaged strain decides, the element strain is kept beside it.
#include "injury/injury_observer.hpp"
#include "injury/nonlocal_average.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <omp.h>
#include <random>

namespace blunt {
namespace {

constexpr real mm = 1e-3;

struct TetMesh {
  std::vector<Vec3> nodes;
  std::vector<std::array<index_t, 4>> tets;
  std::vector<Vec3> centroids;
  std::vector<real> volumes;
};

// The cube [0, side]^3 cut into n^3 cells, each into the 6 Kuhn tetrahedra (the monotone paths
// from corner 0 to corner 7); interior nodes moved by up to `jitter` cell sizes along each axis
// (a fixed seed), so that the elements differ in size and shape as in a real mesh.
TetMesh kuhn_box(int n, real side, real jitter, unsigned seed = 7) {
  TetMesh m;
  const real h = side / n;
  std::mt19937 random(seed);
  std::uniform_real_distribution<real> shift(-jitter * h, jitter * h);
  const auto id = [n](int i, int j, int k) {
    return static_cast<index_t>(i + (n + 1) * (j + (n + 1) * k));
  };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        Vec3 x(i * h, j * h, k * h);
        for (int d = 0; d < 3; ++d) {
          const int c = d == 0 ? i : d == 1 ? j : k;
          if (c > 0 && c < n) x[d] += shift(random);
        }
        m.nodes.push_back(x);
      }
  const int paths[6][3] = {{1, 2, 4}, {1, 4, 2}, {2, 1, 4}, {2, 4, 1}, {4, 1, 2}, {4, 2, 1}};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const auto corner = [&](int c) {
          return id(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
        };
        for (const auto& p : paths) {
          const int a = p[0], b = a | p[1];
          m.tets.push_back({corner(0), corner(a), corner(b), corner(7)});
        }
      }
  for (const auto& t : m.tets) {
    const Vec3& x0 = m.nodes[static_cast<std::size_t>(t[0])];
    Mat3 D;
    Vec3 c = x0;
    for (int e = 0; e < 3; ++e) {
      const Vec3& x = m.nodes[static_cast<std::size_t>(t[static_cast<std::size_t>(e) + 1])];
      D.col(e) = x - x0;
      c += x;
    }
    m.centroids.push_back(c / 4);
    m.volumes.push_back(std::abs(D.determinant()) / 6); // the paths alternate in orientation
  }
  return m;
}

std::vector<real> averaged(const NonlocalAverage& a, const std::vector<real>& values) {
  std::vector<real> out(a.point_count());
  a.apply(values, {}, out);
  return out;
}

TEST(NonlocalStrain, AUniformFieldAveragesToTheElementStrainEverywhereIncludingTheSurface) {
  const TetMesh m = kuhn_box(6, 30 * mm, 0.15);
  for (const AveragingWeight w : {AveragingWeight::sphere, AveragingWeight::bell}) {
    const NonlocalAverage a(m.centroids, m.centroids, m.volumes, 10 * mm, w);
    const std::vector<real> out = averaged(a, std::vector<real>(m.tets.size(), 0.3));
    for (const real v : out)
      ASSERT_NEAR(v, 0.3, 1e-12); // the normalisation, also where the surface cuts the ball
  }
}

TEST(NonlocalStrain, RadiusZeroIsEachElementsOwnStrain) {
  const TetMesh m = kuhn_box(3, 30 * mm, 0.15);
  const NonlocalAverage a(m.centroids, m.centroids, m.volumes, 0, AveragingWeight::sphere);
  std::vector<real> values;
  for (std::size_t e = 0; e < m.tets.size(); ++e)
    values.push_back(0.01 * static_cast<real>(e));
  EXPECT_EQ(averaged(a, values), values);
}

// One hot element (strain 1) among cold ones (0) on a jittered mesh: at its centroid the sphere
// average is its volume over the volume of the elements whose centroids lie within R, exactly,
// and that volume is the ball's, 4/3 pi R^3, up to the staircase of whole elements at its
// surface. The bell average is V_hot over sum a(r_j) V_j, the integral of a over the ball being
// 4 pi R^3 (1/3 - 2/5 + 1/7) = 32 pi R^3 / 105.
TEST(NonlocalStrain, ASingleHotElementIsDilutedByItsShareOfTheAveragingVolume) {
  const TetMesh m = kuhn_box(10, 50 * mm, 0.2); // 5 mm cells, tets of 20.8 mm^3 on average
  const real R = 12.3 * mm;                     // well inside the box around the hot element
  std::size_t hot = 0;
  for (std::size_t e = 0; e < m.tets.size(); ++e)
    if ((m.centroids[e] - Vec3::Constant(25 * mm)).norm() <
        (m.centroids[hot] - Vec3::Constant(25 * mm)).norm())
      hot = e;
  std::vector<real> strain(m.tets.size(), 0);
  strain[hot] = 1;
  const std::vector<Vec3> at{m.centroids[hot]};

  real in_ball = 0;
  for (std::size_t e = 0; e < m.tets.size(); ++e)
    if ((m.centroids[e] - m.centroids[hot]).norm() < R) in_ball += m.volumes[e];
  const real sphere =
      averaged(NonlocalAverage(at, m.centroids, m.volumes, R, AveragingWeight::sphere), strain)[0];
  EXPECT_NEAR(sphere, m.volumes[hot] / in_ball, 1e-12);
  const real ball = 4.0 / 3 * std::numbers::pi * R * R * R;
  // The elements' staircase at the ball's surface: within 10 % of the ball at R / h = 2.5.
  EXPECT_NEAR(sphere, m.volumes[hot] / ball, 0.1 * m.volumes[hot] / ball);
  EXPECT_LT(sphere, 0.01); // about 20 mm^3 of 7,800 mm^3: the hot element alone is no injury

  const real bell =
      averaged(NonlocalAverage(at, m.centroids, m.volumes, R, AveragingWeight::bell), strain)[0];
  const real bell_volume = 32 * std::numbers::pi * R * R * R / 105;
  // The bell goes smoothly to 0 at R, so the whole elements' staircase hardly counts: 2 %.
  EXPECT_NEAR(bell, m.volumes[hot] / bell_volume, 0.02 * m.volumes[hot] / bell_volume);

  // Outside the radius the hot element is not felt at all.
  const std::vector<Vec3> far{m.centroids[hot] + Vec3(R + 1 * mm, 0, 0)};
  EXPECT_EQ(
      averaged(NonlocalAverage(far, m.centroids, m.volumes, R, AveragingWeight::sphere), strain)[0],
      0.0);
}

// e(x) = e0 + g x is its own average over any ball centred at x (the ball is symmetric), so away
// from the surface the discrete average is e0 + g c_avg, c_avg the weighted mean of the
// neighbours' centroids. It is off x by the elements' random sizes and the staircase of whole
// elements at the ball's surface, about R sigma_V / sqrt(N) per axis, with N the elements in the
// ball (200 on the coarser mesh, sigma_V about 0.3): 0.2 mm. Both meshes must give e(x) within
// 2.5 times that, g * 0.5 mm (a twentieth of R, a tenth of the coarser cell), and each other
// within the same. The element-wise value at x is off by up to g h / 2 = g * 2.5 mm here, and
// an average without the normalisation by far more.
TEST(NonlocalStrain, ALinearFieldAveragesAlikeOnTwoMeshesOfDifferentDensity) {
  const real side = 50 * mm, R = 10 * mm, g = 0.01 / mm, e0 = 0.1;
  const TetMesh coarse = kuhn_box(10, side, 0.2, 11); // 5 mm cells
  const TetMesh fine = kuhn_box(17, side, 0.2, 12);   // 2.9 mm cells
  std::mt19937 random(3);
  std::uniform_real_distribution<real> inside(R + 2 * mm, side - R - 2 * mm);
  std::vector<Vec3> points;
  for (int p = 0; p < 20; ++p)
    points.emplace_back(inside(random), inside(random), inside(random));
  const auto field = [&](const TetMesh& m) {
    std::vector<real> e;
    for (const Vec3& c : m.centroids)
      e.push_back(e0 + g * c.x());
    return e;
  };
  for (const AveragingWeight w : {AveragingWeight::sphere, AveragingWeight::bell}) {
    const std::vector<real> a =
        averaged(NonlocalAverage(points, coarse.centroids, coarse.volumes, R, w), field(coarse));
    const std::vector<real> b =
        averaged(NonlocalAverage(points, fine.centroids, fine.volumes, R, w), field(fine));
    for (std::size_t p = 0; p < points.size(); ++p) {
      const real exact = e0 + g * points[p].x();
      EXPECT_NEAR(a[p], exact, g * 0.5 * mm) << "coarse, point " << p;
      EXPECT_NEAR(b[p], exact, g * 0.5 * mm) << "fine, point " << p;
      EXPECT_NEAR(a[p], b[p], g * 0.5 * mm) << "point " << p;
    }
  }
}

TEST(NonlocalStrain, TheAverageIsBitwiseTheSameOnOneAndTwoThreads) {
  const TetMesh m = kuhn_box(8, 40 * mm, 0.2);
  std::vector<real> strain;
  std::mt19937 random(5);
  std::uniform_real_distribution<real> value(0, 0.5);
  for (std::size_t e = 0; e < m.tets.size(); ++e)
    strain.push_back(value(random));
  const int threads = omp_get_max_threads();
  std::vector<std::vector<real>> results;
  for (const int t : {1, 2}) {
    omp_set_num_threads(t);
    const NonlocalAverage a(m.centroids, m.centroids, m.volumes, 9 * mm, AveragingWeight::bell);
    results.push_back(averaged(a, strain));
  }
  omp_set_num_threads(threads);
  ASSERT_EQ(results[0].size(), m.tets.size());
  for (std::size_t e = 0; e < m.tets.size(); ++e)
    ASSERT_EQ(results[0][e], results[1][e]) << "element " << e; // bitwise, not near
}

// The observer on a 40 mm box of liver: one 5 mm slab of cells stretched to 1.5 (ln 1.5 = 0.41)
// among cold ones. The element strain crosses 0.3; averaged over 10 mm it stays far below, and
// that is what the outcome says, with the element-wise figures beside it.
TEST(NonlocalStrain, TheAveragedStrainDecidesAndTheElementStrainIsReportedBeside) {
  const TetMesh m = kuhn_box(8, 40 * mm, 0);
  FrameTopology topology;
  topology.reference_positions = m.nodes;
  topology.tets = m.tets;
  topology.tet_part.assign(m.tets.size(), 0);
  topology.part_names = {"liver"};
  InjuryCase c;
  c.organ = "liver";
  ASSERT_EQ(c.averaging_radius, 10 * mm); // the default
  InjuryObserver observer(c);
  observer.on_start(topology, {"time"});
  // Every node at x >= 25 mm moves by 0.25 k mm along x: the slab of cells 20 < x < 25 mm
  // stretches by (5 + 0.25 k) / 5, the rest moves rigidly.
  for (int k = 0; k <= 10; ++k) {
    Frame f;
    f.time = k * 0.1e-3;
    f.positions = m.nodes;
    for (Vec3& x : f.positions)
      if (x.x() > 24 * mm) x.x() += 0.25 * k * mm;
    observer.on_frame(f);
  }
  const InjuryOutcome o = observer.outcome();
  // The slab's element strain reaches ln(1.5) at 1 ms.
  EXPECT_NEAR(o.organ.element_wise.peak_strain, std::log(1.5), 1e-12);
  EXPECT_TRUE(o.organ.element_wise.injured);
  // ln(1 + 0.05 k) reaches 0.3 between k = 6 (0.262) and k = 7 (0.3001).
  EXPECT_GT(o.organ.element_wise.injury_time, 0.6e-3);
  EXPECT_LT(o.organ.element_wise.injury_time, 0.7e-3);
  // A slab 5 mm thick through the middle of a 10 mm ball holds 2 pi (R^2 t - t^3 / 3) of its
  // 4/3 pi R^3 (t = 2.5 mm): 0.37, so the averaged peak is about 0.37 of the element peak (0.3 to
  // 0.45 for the staircase of whole elements), under the threshold.
  EXPECT_GT(o.organ.peak_strain, 0.3 * std::log(1.5));
  EXPECT_LT(o.organ.peak_strain, 0.45 * std::log(1.5));
  EXPECT_FALSE(o.organ.injured);
  EXPECT_EQ(o.series.back().organ_peak_element_strain, o.organ.element_wise.peak_strain);
  EXPECT_NE(o.summary.find("averaged over 10 mm, element peak 0.41"), std::string::npos)
      << o.summary;
}

} // namespace
} // namespace blunt
