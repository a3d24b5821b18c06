// The height of a lifted circle's plane over a point, with proven bounds:
// what a removal's ears are ordered by (removal_ears.cpp). Its arithmetic is
// the stage A of the exact predicates (predicates.cpp), whose error bounds
// (error_bounds.hpp) it carries over to a quotient of their determinants.
// Like them it needs a*b+c left uncontracted (the core is compiled with
// -ffp-contract=off, and so is its test).
#pragma once

#include <cmath>
#include <limits>

#include "error_bounds.hpp"
#include "tin/point.hpp"

namespace tin {

// A point q relative to a centre d, as incircle(., ., ., d) computes it: the
// rounded differences and their squared length, and whether a difference is
// small enough for stage A's products to underflow.
struct RelativePoint {
  double dx, dy, lift;
  bool tiny;
};

inline RelativePoint relative_to(const Point2& q, const Point2& centre) {
  using namespace detail::error_bounds;
  const double dx = q.x - centre.x, dy = q.y - centre.y;
  return {dx, dy, dx * dx + dy * dy, tiny(dx, kIncircleTinyDifference) || tiny(dy, kIncircleTinyDifference)};
}

// Lift every point q to (q, |q|^2). For a counter-clockwise triangle (a, b, c)
// the height of its lifted plane above the lift of d is
// incircle(a, b, c, d) / orient(a, b, c), minus the power of d with respect
// to the circle through a, b, c: positive when d lies inside that circle.
//
// `estimate` is that ratio in floating point, +infinity when (a, b, c) does
// not seem to turn left or the ratio is not finite. When the orientation is
// proven positive, [low, high] contains the exact ratio. When it is proven
// negative, low = high = +infinity. Otherwise (a near-zero orientation, a
// difference small enough to underflow) nothing is proven and the interval
// is (-infinity, +infinity); after an overflow it is inf or NaN, and compared
// with < neither proves anything either.
struct PlaneHeight {
  double estimate;
  double low;
  double high;
};

// (a, b, c) with their positions relative to d (relative_to(., d)).
inline PlaneHeight plane_height_over(const Point2& a, const Point2& b, const Point2& c, const RelativePoint& ra,
                                     const RelativePoint& rb, const RelativePoint& rc) {
  using namespace detail::error_bounds;
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  // incircle(a, b, c, d) and its bound, exactly as incircle's stage A.
  const double bdxcdy = rb.dx * rc.dy, cdxbdy = rc.dx * rb.dy;
  const double cdxady = rc.dx * ra.dy, adxcdy = ra.dx * rc.dy;
  const double adxbdy = ra.dx * rb.dy, bdxady = rb.dx * ra.dy;
  const double circle = ra.lift * (bdxcdy - cdxbdy) + rb.lift * (cdxady - adxcdy) + rc.lift * (adxbdy - bdxady);
  const double permanent = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * ra.lift +
                           (std::fabs(cdxady) + std::fabs(adxcdy)) * rb.lift +
                           (std::fabs(adxbdy) + std::fabs(bdxady)) * rc.lift;
  const double circle_error = kIccErrBoundA * permanent;
  // orient(a, b, c) with a as the base, as orient2d's stage A (with c) does.
  const double bax = b.x - a.x, bay = b.y - a.y, cax = c.x - a.x, cay = c.y - a.y;
  const double left = bax * cay, right = bay * cax;
  const double turn = left - right;
  const double turn_error = kCcwErrBoundA * (std::fabs(left) + std::fabs(right));

  const double estimate = circle / turn;
  PlaneHeight height;
  height.estimate = turn > 0.0 && std::isfinite(estimate) ? estimate : kInfinity;
  const bool underflow_possible = ra.tiny || rb.tiny || rc.tiny || tiny(bax, kOrientTinyDifference) ||
                                  tiny(bay, kOrientTinyDifference) || tiny(cax, kOrientTinyDifference) ||
                                  tiny(cay, kOrientTinyDifference);
  if (underflow_possible || !(std::fabs(turn) > turn_error)) {  // Also NaN.
    height.low = -kInfinity;
    height.high = kInfinity;
    return height;
  }
  if (turn < 0.0) {
    height.low = height.high = kInfinity;
    return height;
  }
  // With the exact C in circle +- circle_error and T in turn +- turn_error,
  // turn > turn_error:
  //   |C/T - circle/turn| <= (circle_error + |circle/turn| turn_error) / (turn - turn_error).
  // The quotient, that radius and the interval's ends are rounded a few
  // times more, each by a relative 2^-53 at most: the radius widened by
  // 2^-49 of itself, 2^-50 of the estimate's magnitude and 2^-1000 (for a
  // result rounded to a subnormal) covers them.
  const double radius = (circle_error + std::fabs(estimate) * turn_error) / (turn - turn_error);
  const double margin = radius + (radius * 0x1p-49 + std::fabs(estimate) * 0x1p-50 + 0x1p-1000);
  height.low = estimate - margin;
  height.high = estimate + margin;
  return height;
}

}  // namespace tin
