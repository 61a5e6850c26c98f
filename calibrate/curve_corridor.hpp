// A test corridor as a lower and an upper bound y(x), and the share of a simulated curve that
// lies inside it. PMHS corridors come in two shapes: two polylines, one per bound (Viano 1989's
// force-deflection corridors, Lebarbe 2012's max/min curves), or one closed outline that runs out
// along one bound and back along the other (Viano's force-time corridors). This share is not part
// of ISO/TS 18571, whose corridor score (curve_rating.hpp) is built around the reference curve.
#pragma once

#include "calibrate/curve.hpp"

#include <span>
#include <vector>

namespace blunt::calibrate {

struct Corridor {
  Curve lower, upper; // each a function of x (monotone)
};

// From two bounds in either order: the one with the larger mean over their common range is the
// upper. Each is reduced to its loading branch (loading_branch()). Throws std::invalid_argument
// when the bounds share no range of x.
Corridor corridor_from_bounds(const Curve& a, const Curve& b);

// From a closed outline (the last point may repeat the first): split at its first point of
// smallest x and its points of largest x into the two chains between them.
Corridor corridor_from_outline(const Curve& outline);

// Where both bounds are defined: [max of the first x, min of the last x].
struct Range {
  double start = 0, end = 0;
};
Range corridor_range(const Corridor& c);

// The share of the points of `grid` within the corridor's range and the curve's range at which
// lower <= y <= upper; NaN when no grid point is in both ranges.
double share_inside(const Corridor& corridor, const Curve& curve, std::span<const double> grid);

} // namespace blunt::calibrate
