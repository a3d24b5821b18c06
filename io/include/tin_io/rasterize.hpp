// A TIN interpolated linearly on a regular grid: every cell whose centre lies
// in a triangle (closed: on an edge or corner too) gets the elevation of the
// triangle's plane there, by barycentric weights of its three corners; cells
// outside the hull keep the nodata value.
//
// The grid covers the vertices' extent: its north-west corner is (min x,
// max y), and it has ceil(width / cell) columns and ceil(height / cell) rows
// (at least one each), so the last column and row may reach past the extent.
//
// Cost: each triangle is scan-converted (for each row of cell centres it
// crosses, the span of centres inside it), so the time is O(triangles + cells)
// and no cell is tested against a triangle it is not in. Memory: the grid.
#pragma once

#include <cstddef>
#include <functional>

#include "tin_io/mesh.hpp"
#include "tin_io/raster.hpp"

namespace tin::io {

// cell_size > 0 and finite, and the grid not larger than max_cells, else
// std::invalid_argument with a message for the user ("cell size 0 is not
// positive", "a cell size of 0.001 gives 10000000000 cells (at most
// 1000000000)"). progress, when given, is called now and then with
// (triangles done, triangles in all). The mesh's CRS is the raster's.
Raster rasterize(const MeshView& mesh, double cell_size, double nodata = -9999.0,
                 const std::function<void(std::size_t, std::size_t)>& progress = {});

inline constexpr std::size_t max_raster_cells = 1'000'000'000;

}  // namespace tin::io
