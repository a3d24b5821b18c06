#include "tin_io/rasterize.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "tin_io/number_format.hpp"

namespace tin::io {
namespace {

// The index range [first, last] of cell centres origin + (k + 0.5) * cell
// (k = 0 .. count - 1) that lie in [low, high]; empty when first > last.
std::pair<std::ptrdiff_t, std::ptrdiff_t> centres_within(double low, double high, double origin, double cell,
                                                         std::size_t count) {
  const double first = std::ceil((low - origin) / cell - 0.5);
  const double last = std::floor((high - origin) / cell - 0.5);
  const double top = static_cast<double>(count) - 1.0;
  return {static_cast<std::ptrdiff_t>(std::clamp(first, 0.0, top + 1.0)),
          static_cast<std::ptrdiff_t>(std::clamp(last, -1.0, top))};
}

}  // namespace

Raster rasterize(const MeshView& mesh, double cell_size, double nodata,
                 const std::function<void(std::size_t, std::size_t)>& progress) {
  if (!(cell_size > 0) || !std::isfinite(cell_size))
    throw std::invalid_argument("cell size " + format_double(cell_size) + " is not positive");
  Raster raster;
  raster.nodata = nodata;
  raster.cell_size = cell_size;
  raster.crs_wkt = std::string(mesh.crs_wkt);
  if (mesh.vertices.empty()) throw std::invalid_argument("the TIN has no vertices");
  double min_x = mesh.vertices[0][0], max_x = min_x, min_y = mesh.vertices[0][1], max_y = min_y;
  for (const auto& v : mesh.vertices) {
    min_x = std::min(min_x, v[0]), max_x = std::max(max_x, v[0]);
    min_y = std::min(min_y, v[1]), max_y = std::max(max_y, v[1]);
  }
  const double columns = std::max(1.0, std::ceil((max_x - min_x) / cell_size));
  const double rows = std::max(1.0, std::ceil((max_y - min_y) / cell_size));
  if (columns * rows > static_cast<double>(max_raster_cells))
    throw std::invalid_argument("a cell size of " + format_double(cell_size) + " gives " +
                                format_double(columns * rows) + " cells (at most " +
                                std::to_string(max_raster_cells) + ")");
  raster.columns = static_cast<std::size_t>(columns);
  raster.rows = static_cast<std::size_t>(rows);
  raster.west = min_x;
  raster.north = max_y;
  raster.values.assign(raster.columns * raster.rows, nodata);

  const std::size_t total = mesh.triangles.size();
  for (std::size_t t = 0; t < total; ++t) {
    if (progress && t % 65536 == 0) progress(t, total);
    const auto& a = mesh.vertices[mesh.triangles[t][0]];
    const auto& b = mesh.vertices[mesh.triangles[t][1]];
    const auto& c = mesh.vertices[mesh.triangles[t][2]];
    const double area2 = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    if (area2 == 0 || !std::isfinite(area2)) continue;  // A degenerate triangle covers no cell centre's area.
    // Rows are counted southwards from the north edge: row k's centre is
    // north - (k + 0.5) * cell, i.e. distance from the north edge in [n - y].
    const double top = std::max({a[1], b[1], c[1]}), bottom = std::min({a[1], b[1], c[1]});
    const auto [first_row, last_row] = centres_within(max_y - top, max_y - bottom, 0.0, cell_size, raster.rows);
    for (std::ptrdiff_t row = first_row; row <= last_row; ++row) {
      const double y = raster.centre_y(static_cast<std::size_t>(row));
      // The span of the row's line inside the triangle: where it crosses the
      // edges that reach it (a horizontal edge on the line gives both ends).
      double low = std::numeric_limits<double>::infinity(), high = -low;
      for (const auto& [p, q] : {std::pair{&a, &b}, {&b, &c}, {&c, &a}}) {
        const double py = (*p)[1], qy = (*q)[1];
        if ((py > y && qy > y) || (py < y && qy < y)) continue;
        if (py == qy) {
          low = std::min({low, (*p)[0], (*q)[0]}), high = std::max({high, (*p)[0], (*q)[0]});
          continue;
        }
        const double x = (*p)[0] + (y - py) / (qy - py) * ((*q)[0] - (*p)[0]);
        low = std::min(low, x), high = std::max(high, x);
      }
      if (low > high) continue;
      const auto [first_column, last_column] = centres_within(low, high, min_x, cell_size, raster.columns);
      for (std::ptrdiff_t column = first_column; column <= last_column; ++column) {
        const double x = raster.centre_x(static_cast<std::size_t>(column));
        // Barycentric weights of the corners at (x, y).
        const double wa = ((b[0] - x) * (c[1] - y) - (b[1] - y) * (c[0] - x)) / area2;
        const double wb = ((c[0] - x) * (a[1] - y) - (c[1] - y) * (a[0] - x)) / area2;
        const double wc = 1.0 - wa - wb;
        raster.at(static_cast<std::size_t>(column), static_cast<std::size_t>(row)) = wa * a[2] + wb * b[2] + wc * c[2];
      }
    }
  }
  if (progress) progress(total, total);
  return raster;
}

}  // namespace tin::io
