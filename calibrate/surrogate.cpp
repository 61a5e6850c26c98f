#include "calibrate/surrogate.hpp"

#include <algorithm>

namespace blunt::calibrate {
namespace {

std::variant<QuadraticSurrogate, GridInterpolant>
make_surface(SurrogateKind kind, const std::vector<std::vector<double>>& points,
             const std::vector<double>& values) {
  if (kind == SurrogateKind::quadratic) return QuadraticSurrogate(points, values);
  return GridInterpolant(points, values);
}

} // namespace

std::string_view surrogate_name(SurrogateKind kind) {
  return kind == SurrogateKind::quadratic ? "quadratic" : "piecewise_linear";
}

Surrogate::Surrogate(SurrogateKind kind, const std::vector<std::vector<double>>& points,
                     const std::vector<double>& values)
    : surface_(make_surface(kind, points, values)) {}

double Surrogate::operator()(std::span<const double> u) const {
  return std::visit([&](const auto& s) { return s(u); }, surface_);
}

std::vector<std::optional<double>> held_out_errors(SurrogateKind kind,
                                                   const std::vector<std::vector<double>>& points,
                                                   const std::vector<double>& values) {
  return kind == SurrogateKind::quadratic ? quadratic_held_out_errors(points, values)
                                          : grid_held_out_errors(points, values);
}

std::optional<double> largest_error(const std::vector<std::optional<double>>& errors) {
  std::optional<double> worst;
  for (const std::optional<double>& e : errors)
    if (e) worst = std::max(worst.value_or(0.0), *e);
  return worst;
}

} // namespace blunt::calibrate
