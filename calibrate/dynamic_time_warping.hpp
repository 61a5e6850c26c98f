// Dynamic time warping as ISO/TS 18571:2014 uses it for the magnitude score (clause 6.3, the
// EEARTH magnitude): the two phase-shifted signals are warped onto each other before their
// magnitudes are compared, so that a remaining local time shift does not count as a magnitude
// error. As the standard's authors implement it (the OpenVT reference implementation of TU Graz,
// which reproduces the standard's Annex ratings): local cost (x_i - y_j)^2; steps (i-1, j),
// (i, j-1), (i-1, j-1), each of weight 1; a Sakoe-Chiba band |i - j| < r with
// r = max(1, ceil(window n)), window = 0.1; on equal accumulated cost the predecessor is taken in
// the order vertical, horizontal, diagonal.
#pragma once

#include <cstddef>
#include <span>
#include <utility>
#include <vector>

namespace blunt::calibrate {

// The warping path from (0, 0) to (n-1, n-1), as index pairs (i into x, j into y). x and y must
// have the same length n >= 1 (std::invalid_argument otherwise).
std::vector<std::pair<std::size_t, std::size_t>>
warping_path(std::span<const double> x, std::span<const double> y, double window = 0.1);

} // namespace blunt::calibrate
