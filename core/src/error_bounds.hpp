// The stage-A error bounds and range guards of the exact predicates
// (predicates.cpp), shared with the one other place that proves a sign or an
// order in floating point: the removal's ear heights (plane_height.hpp).
#pragma once

#include <bit>
#include <cstdint>

namespace tin::detail::error_bounds {

// ---------------------------------------------------------------------------
// Error bounds. epsilon is half an ulp of 1 for binary64; the constants are
// the bounds derived in Shewchuk's paper (section 4) for the stages of each
// predicate, with their second-order terms. All are exact in binary64.
constexpr double kEpsilon = 0x1p-53;
constexpr double kResultErrBound = (3.0 + 8.0 * kEpsilon) * kEpsilon;
constexpr double kCcwErrBoundA = (3.0 + 16.0 * kEpsilon) * kEpsilon;
constexpr double kCcwErrBoundB = (2.0 + 12.0 * kEpsilon) * kEpsilon;
constexpr double kCcwErrBoundC = (9.0 + 64.0 * kEpsilon) * kEpsilon * kEpsilon;
constexpr double kIccErrBoundA = (10.0 + 96.0 * kEpsilon) * kEpsilon;
constexpr double kIccErrBoundB = (4.0 + 48.0 * kEpsilon) * kEpsilon;
constexpr double kIccErrBoundC = (44.0 + 576.0 * kEpsilon) * kEpsilon * kEpsilon;
// Not Shewchuk's: the orientation of three points as the sum of their three
// cross products relative to a fourth (plane_height.hpp derives it), as a
// multiple of the six products' magnitudes.
constexpr double kCrossSumErrBound = 8.0 * kEpsilon;

// ---------------------------------------------------------------------------
// Range guards.
//
// Stage A: the bounds treat every rounding as relative, which fails once a
// product is subnormal. Overflow needs no guard (an inf or NaN anywhere makes
// the bound inf or NaN, and the strict comparison fails), but a tiny nonzero
// coordinate difference is caught here. For orient2d, differences of at least
// 2^-450 keep every product and the bound itself above 2^-1000. For incircle,
// differences of at least 2^-240 keep the squares and cross products above
// 2^-480, their nonzero differences above 2^-532 (they are multiples of that),
// the degree-4 terms above 2^-1012 and the bound above 2^-1010.
constexpr double kOrientTinyDifference = 0x1p-450;
constexpr double kIncircleTinyDifference = 0x1p-240;

// 0 < |difference| < limit, in one unsigned comparison on the bit patterns
// with the sign bit shifted out (positive doubles order like their bits;
// zero wraps to the maximum and NaN is above every finite limit). It is on
// the hot path, so it avoids the branches that two float comparisons become.
inline bool tiny(double difference, double limit) {
  const std::uint64_t magnitude = std::bit_cast<std::uint64_t>(difference) << 1;
  return magnitude - 1 < (std::bit_cast<std::uint64_t>(limit) << 1) - 1;
}

}  // namespace tin::detail::error_bounds
