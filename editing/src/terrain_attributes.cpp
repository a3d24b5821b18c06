#include "tin_editing/terrain_attributes.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace tin::editing {

SlopeAspect slope_aspect(const std::array<Point2, 3>& c, const std::array<double, 3>& z) {
  // The plane z = a x + b y + d through the corners: the normal of the facet
  // is (u x v) for the edge vectors u, v, and the gradient is (-nx/nz, -ny/nz).
  const double ux = c[1].x - c[0].x, uy = c[1].y - c[0].y, uz = z[1] - z[0];
  const double vx = c[2].x - c[0].x, vy = c[2].y - c[0].y, vz = z[2] - z[0];
  const double nx = uy * vz - uz * vy;
  const double ny = uz * vx - ux * vz;
  const double nz = ux * vy - uy * vx;
  constexpr double degrees = 180.0 / std::numbers::pi;
  SlopeAspect result;
  if (nz == 0.0) {  // A vertical or degenerate facet.
    result.slope_degrees = 90.0;
    result.aspect_degrees = std::numeric_limits<double>::quiet_NaN();
    return result;
  }
  const double gx = -nx / nz, gy = -ny / nz;  // dz/dx, dz/dy
  const double gradient = std::hypot(gx, gy);
  result.slope_degrees = std::atan(gradient) * degrees;
  if (gradient == 0.0) {
    result.aspect_degrees = std::numeric_limits<double>::quiet_NaN();
    return result;
  }
  // Steepest descent is -gradient; its azimuth clockwise from +y.
  double azimuth = std::atan2(-gx, -gy) * degrees;
  if (azimuth < 0) azimuth += 360.0;
  result.aspect_degrees = azimuth;
  return result;
}

}  // namespace tin::editing
