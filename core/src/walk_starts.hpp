// Where an online insertion starts its visibility walk when nobody asked for
// the history DAG (LocateMethod::walk): a uniform grid over the bounding box
// of the live points, each cell naming a vertex that lay in it (the last one
// inserted there). A walk from the last triangle touched crosses O(sqrt n)
// triangles to reach a random point; from a vertex of the point's own cell, a
// constant number on evenly spread points (a few per cell). Points outside
// the box use the nearest border cell. The grid is rebuilt, O(n), when the
// live points outnumber twice its cells and the walks since have cost n
// steps, so its cost is amortized O(1) per step; a cell whose vertex died is
// skipped for a neighbouring one.
// The start changes only how far the walk goes, never what it finds: the
// triangulation is unique, so the results are those of any other start.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "tin/ids.hpp"
#include "tin/point.hpp"

namespace tin {

class WalkStarts {
 public:
  // Below this many live points the last triangle touched is close enough.
  static constexpr std::size_t kMinimumPoints = 64;

  bool empty() const { return cells_.empty(); }
  std::size_t cell_count() const { return cells_.size(); }
  void clear() { cells_.clear(); }

  // An empty grid of about `points / 2` cells over the box [low, high].
  void reset(Point2 low, Point2 high, std::size_t points) {
    side_ = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(std::sqrt(double(points) / 2.0))));
    low_ = low;
    const double width = std::max(high.x - low.x, 0.0), height = std::max(high.y - low.y, 0.0);
    // A degenerate box (all points on a line) still needs a finite scale.
    scale_x_ = width > 0 ? double(side_) / width : 0.0;
    scale_y_ = height > 0 ? double(side_) / height : 0.0;
    cells_.assign(side_ * side_, VertexId::none());
  }

  std::size_t cell_of(const Point2& p) const { return row_of(p.y) * side_ + column_of(p.x); }
  VertexId vertex(std::size_t cell) const { return cells_[cell]; }
  void set(std::size_t cell, VertexId v) { cells_[cell] = v; }

  // Gives every empty cell the vertex of the cell before it (row by row,
  // alternating direction, so the donor is adjacent), after a rebuild.
  void fill_empty_cells() {
    VertexId previous = VertexId::none();
    for (std::size_t k = 0; k < cells_.size(); ++k) {
      const std::size_t row = k / side_, column = row % 2 == 0 ? k % side_ : side_ - 1 - k % side_;
      VertexId& cell = cells_[row * side_ + column];
      if (cell.is_none())
        cell = previous;
      else
        previous = cell;
    }
  }

  // The cells around `cell` (itself first, then its eight neighbours), for a
  // start when the cell's own vertex has died.
  template <class Visit>
  bool visit_around(std::size_t cell, Visit visit) const {
    const long row = long(cell / side_), column = long(cell % side_), side = long(side_);
    if (visit(cells_[cell])) return true;
    for (long dr = -1; dr <= 1; ++dr)
      for (long dc = -1; dc <= 1; ++dc) {
        const long r = row + dr, c = column + dc;
        if ((dr == 0 && dc == 0) || r < 0 || c < 0 || r >= side || c >= side) continue;
        if (visit(cells_[std::size_t(r * side + c)])) return true;
      }
    return false;
  }

  std::size_t memory_bytes() const { return cells_.capacity() * sizeof(VertexId); }

 private:
  std::size_t column_of(double x) const { return clamp((x - low_.x) * scale_x_); }
  std::size_t row_of(double y) const { return clamp((y - low_.y) * scale_y_); }
  std::size_t clamp(double u) const {
    if (!(u > 0)) return 0;  // Also catches NaN from an infinite box.
    return static_cast<std::size_t>(std::min(double(side_ - 1), u));
  }

  std::vector<VertexId> cells_;
  std::size_t side_ = 0;
  Point2 low_;
  double scale_x_ = 0, scale_y_ = 0;
};

}  // namespace tin
