#include "injury/nonlocal_average.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace blunt {
namespace {

using Cell = std::array<long long, 3>;

Cell cell_of(const Vec3& x, const Vec3& origin, real size) {
  Cell c;
  for (int d = 0; d < 3; ++d)
    c[static_cast<std::size_t>(d)] = static_cast<long long>(std::floor((x[d] - origin[d]) / size));
  return c;
}

// The elements whose centroids lie within `radius` of each point, in increasing order, found
// through a grid of cells of size `radius` sorted by cell: a point's neighbours are in its own
// cell and the 26 around it.
std::vector<std::vector<index_t>> neighbour_lists(std::span<const Vec3> points,
                                                  std::span<const Vec3> centroids, real radius) {
  Vec3 origin = Vec3::Zero();
  if (!centroids.empty()) origin = centroids[0];
  for (const Vec3& c : centroids)
    origin = origin.cwiseMin(c);
  struct Entry {
    Cell cell;
    index_t element;
  };
  std::vector<Entry> grid;
  grid.reserve(centroids.size());
  for (std::size_t j = 0; j < centroids.size(); ++j)
    grid.push_back({cell_of(centroids[j], origin, radius), static_cast<index_t>(j)});
  const auto by_cell = [](const Entry& a, const Entry& b) {
    return a.cell < b.cell || (a.cell == b.cell && a.element < b.element);
  };
  std::sort(grid.begin(), grid.end(), by_cell);

  std::vector<std::vector<index_t>> lists(points.size());
  const real r2 = radius * radius;
  const auto n = static_cast<long>(points.size());
#pragma omp parallel for schedule(dynamic, 256)
  for (long i = 0; i < n; ++i) {
    const Vec3& x = points[static_cast<std::size_t>(i)];
    const Cell home = cell_of(x, origin, radius);
    std::vector<index_t>& list = lists[static_cast<std::size_t>(i)];
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dz = -1; dz <= 1; ++dz) {
          const Entry key{{home[0] + dx, home[1] + dy, home[2] + dz}, 0};
          auto it = std::lower_bound(grid.begin(), grid.end(), key, by_cell);
          for (; it != grid.end() && it->cell == key.cell; ++it)
            if ((centroids[static_cast<std::size_t>(it->element)] - x).squaredNorm() < r2)
              list.push_back(it->element);
        }
    std::sort(list.begin(), list.end()); // the summation order, whatever the grid
  }
  return lists;
}

} // namespace

NonlocalAverage::NonlocalAverage(std::span<const Vec3> points, std::span<const Vec3> centroids,
                                 std::span<const real> volumes, real radius, AveragingWeight weight)
    : points_(points.begin(), points.end()), centroids_(centroids.begin(), centroids.end()),
      volumes_(volumes.begin(), volumes.end()), radius_(radius), kind_(weight) {
  if (centroids.size() != volumes.size())
    throw std::invalid_argument("nonlocal average: one volume per element centroid");
  if (!(radius >= 0)) throw std::invalid_argument("nonlocal average: the radius must be >= 0");
  first_.assign(1, 0);
  if (radius == 0) {
    if (points.size() != centroids.size())
      throw std::invalid_argument("nonlocal average: radius 0 needs one point per element");
    for (std::size_t i = 0; i < points.size(); ++i) {
      list_.push_back(static_cast<index_t>(i));
      first_.push_back(list_.size());
    }
    return;
  }
  for (const std::vector<index_t>& l : neighbour_lists(points, centroids, radius)) {
    list_.insert(list_.end(), l.begin(), l.end());
    first_.push_back(list_.size());
  }
}

std::span<const index_t> NonlocalAverage::neighbours(std::size_t i) const {
  return std::span<const index_t>(list_).subspan(first_[i], first_[i + 1] - first_[i]);
}

real NonlocalAverage::weight(std::size_t point, index_t element) const {
  const auto j = static_cast<std::size_t>(element);
  if (radius_ == 0 || kind_ == AveragingWeight::sphere) return volumes_[j];
  // Bell-shaped (truncated quartic) weight, Bazant & Jirasek 2002: (1 - r^2/R^2)^2 for r < R.
  const real q = 1 - (centroids_[j] - points_[point]).squaredNorm() / (radius_ * radius_);
  return q * q * volumes_[j];
}

void NonlocalAverage::apply(std::span<const real> values, std::span<const char> active,
                            std::span<real> out) const {
  if (values.size() != centroids_.size() || out.size() != points_.size() ||
      (!active.empty() && active.size() != centroids_.size()))
    throw std::invalid_argument("nonlocal average: one value (and flag) per element, one "
                                "output per point");
  const auto n = static_cast<long>(points_.size());
  if (radius_ == 0) { // each element's own strain, exactly
    for (std::size_t i = 0; i < points_.size(); ++i)
      out[i] = active.empty() || active[i] ? values[i] : 0;
    return;
  }
#pragma omp parallel for schedule(static)
  for (long p = 0; p < n; ++p) {
    const auto i = static_cast<std::size_t>(p);
    real weights = 0, weighted = 0;
    for (const index_t j : neighbours(i)) {
      if (!active.empty() && !active[static_cast<std::size_t>(j)]) continue;
      const real w = weight(i, j);
      weights += w;
      weighted += w * values[static_cast<std::size_t>(j)];
    }
    out[i] = weights > 0 ? weighted / weights : 0;
  }
}

} // namespace blunt
