// A full quadratic response surface in d unit coordinates, fitted by least squares to the
// results of designed runs (Myers, Montgomery & Anderson-Cook, "Response Surface Methodology",
// 4th ed., Wiley 2016, ch. 6): f(u) = c0 + sum_j c_j u_j + sum_{j<=k} c_jk u_j u_k, i.e.
// (d + 1)(d + 2) / 2 coefficients. Its error is checked at held-out design points: each point
// left out in turn, the surface refitted on the rest and evaluated there.
#pragma once

#include <optional>
#include <span>
#include <vector>

namespace blunt::calibrate {

class QuadraticSurrogate {
public:
  // Needs at least as many points as coefficients; throws std::invalid_argument otherwise.
  QuadraticSurrogate(const std::vector<std::vector<double>>& points,
                     const std::vector<double>& values);
  double operator()(std::span<const double> u) const;
  size_t dimension() const { return dimension_; }

private:
  size_t dimension_ = 0;
  std::vector<double> coefficients_;
};

size_t quadratic_terms(size_t dimension);

// |f_without_i(u_i) - y_i| at each design point i, the surface refitted without it; all nullopt
// when the design has no point to spare (as many points as coefficients).
std::vector<std::optional<double>>
quadratic_held_out_errors(const std::vector<std::vector<double>>& points,
                          const std::vector<double>& values);

} // namespace blunt::calibrate
