#include "tin_io/unit_square.hpp"

#include <algorithm>
#include <cmath>

namespace tin::io {
namespace {

// The corner coordinate for one axis. For data >= 0, lowest rounded down to a
// multiple of u = ulp(highest): a coordinate c in [lowest, highest] is a
// multiple of ulp(c), a power of two <= u, and so is the origin; c - origin
// lies in [0, c], so it is a multiple of ulp(c) no larger than c, which is
// representable: the subtraction is exact.
double corner(double lowest, double highest) {
  if (lowest < 0 || highest == 0) return lowest;
  const double unit = std::nextafter(highest, INFINITY) - highest;
  return std::floor(lowest / unit) * unit;
}

// The smallest k with 2^k >= side (side > 0 and finite).
int covering_power_of_two(double side) {
  const int exponent = std::ilogb(side);  // side in [2^exponent, 2^(exponent+1)).
  return std::ldexp(1.0, exponent) == side ? exponent : exponent + 1;
}

}  // namespace

UnitSquare::UnitSquare(double origin_x, double origin_y, int scale_exponent)
    : origin_x_(origin_x), origin_y_(origin_y), scale_exponent_(scale_exponent) {}

UnitSquare UnitSquare::fit(std::span<const double> x, std::span<const double> y) {
  const auto [low_x, high_x] = std::minmax_element(x.begin(), x.end());
  const auto [low_y, high_y] = std::minmax_element(y.begin(), y.end());
  const double origin_x = corner(*low_x, *high_x), origin_y = corner(*low_y, *high_y);
  // The sides as forward() computes them, so that the largest coordinate maps
  // to at most 1 whatever the rounding.
  const double side = std::max(*high_x - origin_x, *high_y - origin_y);
  return UnitSquare(origin_x, origin_y, side > 0 ? -covering_power_of_two(side) : 0);
}

PlanePoint UnitSquare::forward(PlanePoint projected) const {
  return {std::ldexp(projected.x - origin_x_, scale_exponent_), std::ldexp(projected.y - origin_y_, scale_exponent_)};
}

PlanePoint UnitSquare::reverse(PlanePoint normalized) const {
  return {std::ldexp(normalized.x, -scale_exponent_) + origin_x_, std::ldexp(normalized.y, -scale_exponent_) + origin_y_};
}

double UnitSquare::side() const { return std::ldexp(1.0, -scale_exponent_); }

}  // namespace tin::io
