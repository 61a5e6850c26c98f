// Tensors as plain arrays of any number type R (a double, or SIMD lanes: lanes.hpp): symmetric
// 3x3 as six components (xx, yy, zz, yz, xz, xy), general 3x3 as nine, row-major. Data only, so
// any header may include it (the operations are in symmetric_eigen3.hpp).
#pragma once

#include <array>

namespace blunt {

template <class R> using Sym6T = std::array<R, 6>; // xx, yy, zz, yz, xz, xy
template <class R> using Full9 = std::array<R, 9>; // row-major, m[3 i + j] = M_ij

// The Sym6 slot of entry (i, j), i != j: (1,2) -> 3, (0,2) -> 4, (0,1) -> 5.
constexpr int sym6_off_diagonal(int i, int j) {
  return 6 - i - j;
}
static_assert(sym6_off_diagonal(0, 1) == 5 && sym6_off_diagonal(1, 0) == 5);
static_assert(sym6_off_diagonal(0, 2) == 4 && sym6_off_diagonal(2, 0) == 4);
static_assert(sym6_off_diagonal(1, 2) == 3 && sym6_off_diagonal(2, 1) == 3);

} // namespace blunt
