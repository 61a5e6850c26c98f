// The nonlocal average of an element field over a fixed physical volume, as in nonlocal integral
// models of softening materials (Pijaudier-Cabot & Bazant 1987, "Nonlocal damage theory",
// J. Eng. Mech. 113:1512-1533; Bazant & Jirasek 2002, "Nonlocal integral formulations of
// plasticity and damage: survey of progress", J. Eng. Mech. 128:1119-1149):
//
//   e_avg(x) = sum_j a(|x - c_j|) V_j e_j / sum_j a(|x - c_j|) V_j
//
// over the elements j of one part, c_j their reference centroids, V_j their reference volumes
// (one-point quadrature of the integral of a(|x - y|) e(y) dy), a the weight of distance
// (model/data/injury_case.hpp: sphere or bell of radius R). Dividing by the sum of the weights
// makes a uniform field average to itself, also where the part's surface cuts the averaging
// volume (the normalised weight of both papers).
//
// Why: a strain peak under a rib is carried by fewer, smaller elements as the mesh is refined,
// so the largest element strain grows with refinement; the average over a fixed volume
// converges instead. Which elements are neighbours is decided once, in the reference
// configuration: the average is over a fixed piece of tissue (a material, Lagrangian average),
// so no element enters or leaves it because the organ is squeezed or stretched, and the lists
// cost nothing per frame.
//
// Neighbours are found with a uniform grid of cell size R (27 cells around a point) and kept in
// increasing element order; each point is summed by one thread in that order, so the result is
// bitwise the same for any number of OpenMP threads.
#pragma once

#include "model/data/injury_case.hpp"

#include <span>
#include <vector>

namespace blunt {

class NonlocalAverage {
public:
  NonlocalAverage() = default; // no points

  // The average at `points` of fields over the elements with `centroids` and `volumes`
  // (reference configuration, m and m^3). radius 0: no averaging, point i is element i (the
  // sizes must then agree). Throws std::invalid_argument for mismatched sizes or a negative
  // radius.
  NonlocalAverage(std::span<const Vec3> points, std::span<const Vec3> centroids,
                  std::span<const real> volumes, real radius, AveragingWeight weight);

  // out[i] = the average at point i of `values` (one per element) over the elements with
  // active[j] != 0 (active empty: all elements). A point with no active element within the
  // radius gets 0. out must hold one value per point.
  void apply(std::span<const real> values, std::span<const char> active, std::span<real> out) const;

  std::size_t point_count() const { return points_.size(); }
  // The elements within the radius of point i, in increasing order.
  std::span<const index_t> neighbours(std::size_t i) const;
  real radius() const { return radius_; }

private:
  real weight(std::size_t point, index_t element) const; // a(r) V_j

  std::vector<Vec3> points_, centroids_;
  std::vector<real> volumes_;
  real radius_ = 0;
  AveragingWeight kind_ = AveragingWeight::sphere;
  std::vector<std::size_t> first_; // neighbours of point i: list_[first_[i] .. first_[i + 1])
  std::vector<index_t> list_;
};

} // namespace blunt
