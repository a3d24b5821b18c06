// The map of plane coordinates (projected metres, or any projected input)
// into the unit square: one uniform scale and a translation, so that angles
// and the aspect ratio are kept and the Delaunay triangulation is the same.
//
//   normalized = (projected - origin) * 2^scale_exponent
//   projected  = normalized * 2^-scale_exponent + origin
//
// fit() takes origin = the lower-left corner of the data's extent (rounded
// down, see below) and the smallest power of two 2^k >= the larger side, so
// the data lie in [0, 1] x [0, 1], the larger side spanning (1/2, 1]. The map
// is affine and unclamped: points added later outside the fitted extent map
// just as well, to coordinates below 0 or above 1.
//
// Why a power of two: multiplying by 2^k is exact (short of overflow and
// underflow), so the only rounding is the subtraction of the origin. When the
// fitted coordinates are all >= 0, as with every projected CRS that has a
// false origin (UTM, UPS, national grids), origin is rounded down to a
// multiple of the unit in the last place of the largest coordinate; then the
// subtraction is exact too, for every point of the fitted extent. The
// normalized points are then an exact similarity image of the projected
// ones: every orientation and in-circle sign, zero included, is the same, so
// the triangulation of the normalized points is exactly the Delaunay
// triangulation of the projected points (ties broken the same way, as the
// order of coordinates is kept), and reverse(forward(p)) == p bit for bit. A
// scale of 1/side rounds each coordinate on its own: on a rotated square
// lattice of UTM coordinates it turned 2929 of 3481 cocircular cells into
// non-cocircular ones (tests/test_geographic.cpp). Coordinates that straddle 0
// (a transverse Mercator centred on the data) round in the subtraction, by at
// most half a unit in the last place of the normalized value (2^-54 of the
// side: 6e-12 m for a 100 km square), which is a thousand times below the
// projection's own 5 nm.
#pragma once

#include <span>
#include <string>

namespace tin::io {

struct PlanePoint {
  double x = 0;
  double y = 0;
};

class UnitSquare {
 public:
  UnitSquare() = default;  // The identity: origin 0, scale 2^0.
  UnitSquare(double origin_x, double origin_y, int scale_exponent);

  // Fitted to the extent of the points (x and y of equal length, not empty,
  // finite; the caller has checked them).
  static UnitSquare fit(std::span<const double> x, std::span<const double> y);

  PlanePoint forward(PlanePoint projected) const;
  PlanePoint reverse(PlanePoint normalized) const;

  double origin_x() const { return origin_x_; }
  double origin_y() const { return origin_y_; }
  int scale_exponent() const { return scale_exponent_; }
  // The length of the unit square's side in projected units: 2^-scale_exponent.
  double side() const;

  friend bool operator==(const UnitSquare&, const UnitSquare&) = default;

 private:
  double origin_x_ = 0;
  double origin_y_ = 0;
  int scale_exponent_ = 0;
};

}  // namespace tin::io
