// Point location: the visibility walk, classification of a point against a
// triangle, and the buckets of a batch. The history DAG is in history_dag.cpp.
#include <algorithm>
#include <cmath>

#include "frame_predicates.hpp"
#include "history_dag.hpp"
#include "point_buckets.hpp"
#include "prefetch.hpp"
#include "walk_starts.hpp"
#include "tin/triangulation.hpp"

namespace tin {

namespace {
// Where p lies in a triangle given the orientation of p against the edge
// opposite each vertex (none negative).
Location from_orientations(TriangleId t, const Sign (&side)[3]) {
  int zeros = 0, zero_index = -1, other_zero = -1;
  for (int i = 0; i < 3; ++i)
    if (side[i] == Sign::zero) {
      ++zeros;
      (zero_index < 0 ? zero_index : other_zero) = i;
    }
  if (zeros == 0) return {Location::Kind::in_triangle, t, -1};
  if (zeros == 1) return {Location::Kind::on_edge, t, zero_index};
  // On two edge lines of a non-degenerate triangle: at their common vertex.
  return {Location::Kind::on_vertex, t, 3 - zero_index - other_zero};
}
}  // namespace

Location Triangulation::classify(TriangleId t, const Point2& p) const {
  const FramePredicates predicates(points_);
  const auto& v = triangles_[t.value()].vertices;
  Sign side[3];
  for (int i = 0; i < 3; ++i) side[i] = predicates.orient(v[(i + 1) % 3], v[(i + 2) % 3], p);
  return from_orientations(t, side);
}

// The visibility walk: step across any edge that separates the triangle from p.
// It terminates on every Delaunay triangulation (Edelsbrunner), which the frame
// construction makes this one, frame triangles included.
Location Triangulation::walk(const Point2& p, TriangleId start, std::uint64_t* moves) const {
  const FramePredicates predicates(points_);
  TriangleId t = start;
  TriangleId previous = TriangleId::none();
  std::uint64_t steps = 0;
  Sign side[3];
  for (;;) {
    const auto& v = triangles_[t.value()].vertices;
    const auto& n = triangles_[t.value()].neighbours;
    // The next step reads one of these; the last triangle's are relinked
    // when the point is inserted there. Loads in flight during the tests.
    for (int i = 0; i < 3; ++i)
      if (n[i] != previous && !n[i].is_none()) detail::prefetch(&triangles_[n[i].value()]);
    TriangleId next = TriangleId::none();
    for (int i = 0; i < 3; ++i) {
      // p is strictly on our side of the edge we came through, and no point
      // is outside a frame edge (which has no neighbour).
      if (n[i] == previous || n[i].is_none()) {
        side[i] = Sign::positive;
        continue;
      }
      side[i] = predicates.orient(v[(i + 1) % 3], v[(i + 2) % 3], p);
      if (side[i] == Sign::negative) {
        next = n[i];
        break;
      }
    }
    if (next.is_none()) break;
    previous = t;
    t = next;
    ++steps;
  }
  if (moves) *moves += steps;
  return from_orientations(t, side);
}

Location Triangulation::locate(Point2 p) const { return walk(p, walk_start(p), nullptr); }

TriangleId Triangulation::walk_start(const Point2& p) const {
  TriangleId start = last_triangle_;
  if (!walk_starts_ || walk_starts_->empty()) return start;
  walk_starts_->visit_around(walk_starts_->cell_of(p), [&](VertexId v) {
    if (!is_live(v)) return false;
    start = vertex_triangle_[v.value()];
    return true;
  });
  return start;
}

void Triangulation::prefetch_insertion(Point2 p) const {
  // The walk's first links: the grid cell of p, then the link of the vertex
  // it names, where walk_start() goes next.
  if (!walk_starts_ || walk_starts_->empty() || !std::isfinite(p.x) || !std::isfinite(p.y)) return;
  const VertexId v = walk_starts_->vertex(walk_starts_->cell_of(p));
  if (v.value() < vertex_triangle_.size()) detail::prefetch(&vertex_triangle_[v.value()]);
}

void Triangulation::rebuild_walk_starts() {
  Point2 low{INFINITY, INFINITY}, high{-INFINITY, -INFINITY};
  for (std::uint32_t v = 0; v < vertex_triangle_.size(); ++v)
    if (!vertex_triangle_[v].is_none()) {
      const Point2& p = points_[v];
      low = {std::min(low.x, p.x), std::min(low.y, p.y)};
      high = {std::max(high.x, p.x), std::max(high.y, p.y)};
    }
  walk_starts_->reset(low, high, live_vertex_count_);
  for (std::uint32_t v = 0; v < vertex_triangle_.size(); ++v)
    if (!vertex_triangle_[v].is_none()) walk_starts_->set(walk_starts_->cell_of(points_[v]), VertexId(v));
  walk_starts_->fill_empty_cells();
}

VertexId Triangulation::find_vertex(Point2 p) const {
  const Location where = locate(p);
  if (where.kind != Location::Kind::on_vertex) return VertexId::none();
  return vertex(where.triangle, where.index);
}

Location Triangulation::locate_vertex(VertexId v) {
  const Point2& p = points_[v.value()];
  if (dag_) {
    const FramePredicates predicates(points_);
    const HistoryDag::Descent descent = dag_->locate(predicates, p);
    stats_.point_moves += descent.depth;
    stats_.dag_depth = std::max<std::uint64_t>(stats_.dag_depth, descent.depth);
    return classify(descent.triangle, p);
  }
  if (buckets_) {
    const TriangleId t = buckets_->triangle_of(v);
    if (!t.is_none()) return classify(t, p);  // Its moves were counted while it was rebucketed.
  }
  return walk(p, last_triangle_, &stats_.point_moves);
}

// ---------------------------------------------------------------------------
// Buckets

void PointBuckets::fill(TriangleId triangle, std::span<const VertexId> vertices, std::size_t vertex_slots) {
  if (next_.size() < vertex_slots) {
    next_.resize(vertex_slots, VertexId::none());
    where_.resize(vertex_slots, TriangleId::none());
  }
  for (VertexId v : vertices) push(triangle, v);
}

void PointBuckets::push(TriangleId t, VertexId v) {
  if (head_.size() <= t.value()) head_.resize(t.value() + 1 + head_.size() / 2, VertexId::none());
  if (where_[v.value()].is_none()) ++waiting_;
  next_[v.value()] = head_[t.value()];
  head_[t.value()] = v;
  where_[v.value()] = t;
}

std::uint64_t PointBuckets::redistribute(const FramePredicates& predicates, std::span<const TriangleId> old,
                                         std::span<const TriangleId> created,
                                         std::span<const std::array<VertexId, 3>> created_vertices) {
  std::uint64_t moved = 0;
  const std::size_t last = created.size() - 1;
  for (TriangleId o : old) {
    if (o.value() >= head_.size()) continue;
    VertexId v = head_[o.value()];
    head_[o.value()] = VertexId::none();
    while (!v.is_none()) {
      const VertexId following = next_[v.value()];
      if (where_[v.value()] == o) {
        // The new triangles cover the old ones: if v is in none of the others it is in the last.
        std::size_t k = 0;
        while (k < last && !predicates.contains(created_vertices[k][0], created_vertices[k][1],
                                                created_vertices[k][2], predicates.point(v)))
          ++k;
        where_[v.value()] = TriangleId::none();  // Leaves o; push() counts it back in.
        --waiting_;
        push(created[k], v);
        ++moved;
      }
      v = following;
    }
  }
  return moved;
}

void PointBuckets::clear() {
  // Release the memory too: the buckets of a batch are not needed after it.
  // (Assigning {} would pick the initializer-list overload, which keeps it.)
  head_ = decltype(head_)();
  next_ = decltype(next_)();
  where_ = decltype(where_)();
  waiting_ = 0;
}

}  // namespace tin
