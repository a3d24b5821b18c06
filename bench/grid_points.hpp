// The benchmarks' DEM-like inputs: an integer grid, on which every unit
// square is cocircular (each in-circle test of a cell's diagonal is a tie),
// and the same lattice with rounded coordinates, as a DEM normalized to the
// unit square gives (i / side: each cell's corners are cocircular only up to
// the rounding, so those tests are near-ties that the exact stages decide).
#pragma once

#include <cstddef>
#include <vector>

#include "tin/point.hpp"

// side x side integer points, row by row.
inline std::vector<tin::Point2> grid_points(std::size_t side) {
  std::vector<tin::Point2> points;
  points.reserve(side * side);
  for (std::size_t y = 0; y < side; ++y)
    for (std::size_t x = 0; x < side; ++x) points.push_back({double(x), double(y)});
  return points;
}

// side x side points (x / side, y / side), row by row.
inline std::vector<tin::Point2> rounded_lattice_points(std::size_t side) {
  std::vector<tin::Point2> points;
  points.reserve(side * side);
  const double n = static_cast<double>(side);
  for (std::size_t y = 0; y < side; ++y)
    for (std::size_t x = 0; x < side; ++x) points.push_back({double(x) / n, double(y) / n});
  return points;
}
