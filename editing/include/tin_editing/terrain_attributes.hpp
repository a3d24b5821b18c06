// Per-triangle terrain attributes of a TIN facet, as GIS tools report them.
#pragma once

#include <array>

#include "tin/point.hpp"

namespace tin::editing {

struct SlopeAspect {
  double slope_degrees = 0.0;   // 0 (flat) to 90 (vertical): the angle of the facet's plane with the horizontal.
  // Azimuth of the steepest descent, degrees clockwise from north (+y):
  // 0 north, 90 east, 180 south, 270 west; NaN on a flat or degenerate facet.
  double aspect_degrees = 0.0;
};

// The facet through (corners[i], elevations[i]). x, y and elevation must be
// in the same unit (metres, say) for the slope to mean anything.
SlopeAspect slope_aspect(const std::array<Point2, 3>& corners, const std::array<double, 3>& elevations);

}  // namespace tin::editing
