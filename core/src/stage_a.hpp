// Stage A of the exact in-circle predicate (predicates.cpp): the determinant
// in floating point with Shewchuk's error bound, which settles almost every
// call. It is inline for the insertion's loop of in-circle tests
// (FramePredicates::in_circle_inline), and for a removal's decision tree
// (removal_trees.cpp): out of line, GCC kept it out of the insertion's
// loop in the full programs (the CLI, the benchmarks), which cost 7% of a
// bulk build's instructions. What it cannot prove goes to the exact stages,
// out of line. Like them it needs a*b+c left uncontracted (-ffp-contract=off,
// as the core is compiled).
//
// The comparison is strict, so a zero bound (every product zero) claims
// nothing and a zero determinant is never claimed here: zeros are always
// confirmed by the exact stages.
#pragma once

#include <cmath>

#include "error_bounds.hpp"
#include "tin/predicates.hpp"

namespace tin::detail {

// Stages B onwards (predicates.cpp), given stage A's permanent.
Sign incircle_beyond_stage_a(const Point2& a, const Point2& b, const Point2& c, const Point2& d, double permanent);

// The sign of a value; every stage's last word (predicates.cpp too).
constexpr Sign sign_of(double v) { return v > 0.0 ? Sign::positive : (v < 0.0 ? Sign::negative : Sign::zero); }

// incircle(a, b, c, d), exactly.
inline Sign incircle_filtered(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  using namespace error_bounds;
  const double adx = a.x - d.x;
  const double bdx = b.x - d.x;
  const double cdx = c.x - d.x;
  const double ady = a.y - d.y;
  const double bdy = b.y - d.y;
  const double cdy = c.y - d.y;

  const double bdxcdy = bdx * cdy;
  const double cdxbdy = cdx * bdy;
  const double alift = adx * adx + ady * ady;

  const double cdxady = cdx * ady;
  const double adxcdy = adx * cdy;
  const double blift = bdx * bdx + bdy * bdy;

  const double adxbdy = adx * bdy;
  const double bdxady = bdx * ady;
  const double clift = cdx * cdx + cdy * cdy;

  const double det = alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) + clift * (adxbdy - bdxady);
  const double permanent = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * alift +
                           (std::fabs(cdxady) + std::fabs(adxcdy)) * blift +
                           (std::fabs(adxbdy) + std::fabs(bdxady)) * clift;
  const double errbound = kIccErrBoundA * permanent;
  const bool underflow_possible = tiny(adx, kIncircleTinyDifference) || tiny(bdx, kIncircleTinyDifference) ||
                                  tiny(cdx, kIncircleTinyDifference) || tiny(ady, kIncircleTinyDifference) ||
                                  tiny(bdy, kIncircleTinyDifference) || tiny(cdy, kIncircleTinyDifference);
  if (std::fabs(det) > errbound && !underflow_possible) return sign_of(det);
  return incircle_beyond_stage_a(a, b, c, d, permanent);
}

}  // namespace tin::detail
