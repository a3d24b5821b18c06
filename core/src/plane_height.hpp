// The height of a lifted circle's plane over a point, with proven bounds:
// what a removal's ears are ordered by (removal_ears.cpp). Its in-circle
// determinant is the stage A of the exact predicates (predicates.cpp), whose
// error bound (error_bounds.hpp) it carries over to a quotient; its
// orientation is a sum of crosses relative to the same point, with a bound of
// its own.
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

// The cross product x_a y_b - x_b y_a of two points relative to the centre,
// rounded as stage A of incircle rounds its minors, and the sum of its two
// products' magnitudes (its share of that stage's permanent). A removal
// keeps one for each edge of its shrinking polygon: an ear's estimate then
// computes only the cross of its new diagonal.
struct RelativeCross {
  double value, magnitude;
};

inline RelativeCross cross_of(const RelativePoint& a, const RelativePoint& b) {
  const double ab = a.dx * b.dy, ba = b.dx * a.dy;
  return {ab - ba, std::fabs(ab) + std::fabs(ba)};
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
// difference small enough to underflow, a ratio that is not finite) nothing
// is proven and the interval is (-infinity, +infinity); an overflow in the
// bounds alone makes them infinite, never NaN, which proves nothing either.
struct PlaneHeight {
  double estimate;
  double low;
  double high;
};

// (a, b, c), their positions relative to d (relative_to(., d)) and the
// crosses of their edges: ab = cross_of(ra, rb), bc = cross_of(rb, rc),
// ca = cross_of(rc, ra).
inline PlaneHeight plane_height_over(const Point2& a, const Point2& b, const Point2& c, const RelativePoint& ra,
                                     const RelativePoint& rb, const RelativePoint& rc, const RelativeCross& ab,
                                     const RelativeCross& bc, const RelativeCross& ca) {
  using namespace detail::error_bounds;
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  // incircle(a, b, c, d) and its bound, exactly as incircle's stage A.
  const double circle = ra.lift * bc.value + rb.lift * ca.value + rc.lift * ab.value;
  const double permanent = bc.magnitude * ra.lift + ca.magnitude * rb.lift + ab.magnitude * rc.lift;
  const double circle_error = kIccErrBoundA * permanent;
  // orient(a, b, c) is the sum of the three crosses (exactly, for the exact
  // differences). Each product carries the roundings of its two differences
  // and its own, 3 eps + O(eps^2) of it; the crosses and the two sums add
  // eps each of at most the magnitudes' sum S: 6 eps S + 40 eps^2 S bounds
  // the error in terms of the rounded S, and 8 eps S, a power of two times S
  // and so exact, bounds that. Its products are of the differences from d:
  // when that bound proves no sign (a thin triangle; exactly collinear ones
  // never have one), orient2d's stage A from a, whose products are of the
  // triangle's own sides, may.
  double turn = ab.value + bc.value + ca.value;
  double turn_error = kCrossSumErrBound * (ab.magnitude + bc.magnitude + ca.magnitude);
  bool underflow_possible = ra.tiny || rb.tiny || rc.tiny;
  if (!(std::fabs(turn) > turn_error)) {
    const double bax = b.x - a.x, bay = b.y - a.y, cax = c.x - a.x, cay = c.y - a.y;
    const double left = bax * cay, right = bay * cax;
    turn = left - right;
    turn_error = kCcwErrBoundA * (std::fabs(left) + std::fabs(right));
    underflow_possible = underflow_possible || tiny(bax, kOrientTinyDifference) ||
                         tiny(bay, kOrientTinyDifference) || tiny(cax, kOrientTinyDifference) ||
                         tiny(cay, kOrientTinyDifference);
  }

  const double estimate = circle / turn;
  const bool finite = std::isfinite(estimate);
  PlaneHeight height;
  height.estimate = turn > 0.0 && finite ? estimate : kInfinity;
  if (underflow_possible || !finite || !(std::fabs(turn) > turn_error)) {  // Also NaN.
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

// The same, the crosses computed here.
inline PlaneHeight plane_height_over(const Point2& a, const Point2& b, const Point2& c, const RelativePoint& ra,
                                     const RelativePoint& rb, const RelativePoint& rc) {
  return plane_height_over(a, b, c, ra, rb, rc, cross_of(ra, rb), cross_of(rb, rc), cross_of(rc, ra));
}

}  // namespace tin
