#include "calibrate/quadratic_surrogate.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace blunt::calibrate {
namespace {

std::vector<double> basis(std::span<const double> u) {
  std::vector<double> b{1.0};
  for (const double x : u)
    b.push_back(x);
  for (size_t j = 0; j < u.size(); ++j)
    for (size_t k = j; k < u.size(); ++k)
      b.push_back(u[j] * u[k]);
  return b;
}

} // namespace

size_t quadratic_terms(size_t dimension) {
  return (dimension + 1) * (dimension + 2) / 2;
}

QuadraticSurrogate::QuadraticSurrogate(const std::vector<std::vector<double>>& points,
                                       const std::vector<double>& values) {
  dimension_ = points.empty() ? 0 : points.front().size();
  const size_t terms = quadratic_terms(dimension_);
  if (points.size() < terms || values.size() != points.size())
    throw std::invalid_argument("a quadratic surrogate in " + std::to_string(dimension_) +
                                " parameters needs at least " + std::to_string(terms) +
                                " design points");
  Eigen::MatrixXd a(points.size(), terms);
  Eigen::VectorXd y(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const std::vector<double> b = basis(points[i]);
    for (size_t t = 0; t < terms; ++t)
      a(i, t) = b[t];
    y(i) = values[i];
  }
  const Eigen::VectorXd c = a.colPivHouseholderQr().solve(y);
  coefficients_.assign(c.data(), c.data() + c.size());
}

double QuadraticSurrogate::operator()(std::span<const double> u) const {
  const std::vector<double> b = basis(u);
  double f = 0;
  for (size_t t = 0; t < b.size(); ++t)
    f += coefficients_[t] * b[t];
  return f;
}

std::vector<std::optional<double>>
quadratic_held_out_errors(const std::vector<std::vector<double>>& points,
                          const std::vector<double>& values) {
  std::vector<std::optional<double>> errors(points.size());
  if (points.empty() || points.size() <= quadratic_terms(points.front().size())) return errors;
  for (size_t i = 0; i < points.size(); ++i) {
    std::vector<std::vector<double>> p;
    std::vector<double> v;
    for (size_t j = 0; j < points.size(); ++j)
      if (j != i) {
        p.push_back(points[j]);
        v.push_back(values[j]);
      }
    errors[i] = std::abs(QuadraticSurrogate(p, v)(points[i]) - values[i]);
  }
  return errors;
}

} // namespace blunt::calibrate
