// The benchmarks' DEM-like input: an integer grid, on which every unit
// square is cocircular (each in-circle test of a cell's diagonal is a tie).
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
