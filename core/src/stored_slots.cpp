// Triangulation::open_slots(): a triangulation opened again from the slots a
// store kept, without inserting a point. Only the corners are stored; the
// neighbours are found again by matching each edge with its twin, which also
// checks that the slots still form one triangulated disc (a store that lost
// or garbled a page must be refused, not walked into).
#include <cmath>
#include <sstream>

#include "frame_predicates.hpp"
#include "history_dag.hpp"
#include "tin/triangulation.hpp"

namespace tin {

namespace {

template <class... Parts>
std::optional<Triangulation> refuse(std::string* problem, const Parts&... parts) {
  if (problem) {
    std::ostringstream text;
    (text << ... << parts);
    *problem = text.str();
  }
  return std::nullopt;
}

}  // namespace

std::optional<Triangulation> Triangulation::open_slots(Options options, std::span<const Point2> points,
                                                       std::span<const double> elevations,
                                                       std::span<const std::array<VertexId, 3>> corners,
                                                       std::string* problem) {
  if (elevations.size() != points.size())
    return refuse(problem, points.size(), " vertex slots but ", elevations.size(), " elevations");
  if (points.size() >= kFirstFrameVertex || corners.size() >= TriangleId::none().value())
    return refuse(problem, "more slots than handles");
  for (std::size_t v = 0; v < points.size(); ++v)
    if (!std::isfinite(points[v].x) || !std::isfinite(points[v].y))
      return refuse(problem, "vertex slot ", v, " has a non-finite point");

  // Vertex k's index among the fans: finite slots first, then the frame's three.
  const std::size_t n = points.size();
  auto fan_index = [&](VertexId v) { return is_frame(v) ? n + std::size_t(v.value() - kFirstFrameVertex) : v.value(); };
  auto valid = [&](VertexId v) {
    return !v.is_none() && (is_frame(v) ? v.value() - kFirstFrameVertex < 3 : v.value() < n);
  };
  const FramePredicates predicates(points);
  std::vector<std::uint32_t> fan_start(n + 4, 0);
  std::size_t live = 0;
  for (std::size_t s = 0; s < corners.size(); ++s) {
    const auto& c = corners[s];
    if (c[0].is_none() && c[1].is_none() && c[2].is_none()) continue;
    if (!valid(c[0]) || !valid(c[1]) || !valid(c[2]) || c[0] == c[1] || c[1] == c[2] || c[0] == c[2])
      return refuse(problem, "triangle slot ", s, " has an invalid or repeated corner");
    if (predicates.orient(c[0], c[1], c[2]) != Sign::positive)
      return refuse(problem, "triangle slot ", s, " is not counter-clockwise");
    ++live;
    for (VertexId v : c) ++fan_start[fan_index(v) + 1];
  }
  for (std::size_t k = 1; k < fan_start.size(); ++k) fan_start[k] += fan_start[k - 1];
  // fan[fan_start[k] ...]: 3 t + i for every corner i of a triangle t at vertex k.
  std::vector<std::uint32_t> fan(fan_start.back());
  {
    std::vector<std::uint32_t> next(fan_start.begin(), fan_start.end() - 1);
    for (std::size_t s = 0; s < corners.size(); ++s) {
      if (corners[s][0].is_none()) continue;
      for (int i = 0; i < 3; ++i) fan[next[fan_index(corners[s][i])]++] = std::uint32_t(3 * s + std::size_t(i));
    }
  }

  Triangulation tin(options);
  tin.triangles_.assign(corners.size(), TriangleRecord{});
  tin.free_triangles_.clear();
  for (std::size_t s = corners.size(); s-- > 0;) {
    tin.triangles_[s].vertices = corners[s];
    tin.triangles_[s].neighbours = {TriangleId::none(), TriangleId::none(), TriangleId::none()};
    if (corners[s][0].is_none()) tin.free_triangles_.push_back(TriangleId(std::uint32_t(s)));
  }
  // The twin of edge a -> b (opposite corner i of t) is the triangle with
  // b -> a: found among the triangles at a whose corner before a is b. A
  // finite endpoint's fan is short; the frame's fans are the hull's length.
  std::size_t boundary_edges = 0;
  for (std::size_t s = 0; s < corners.size(); ++s) {
    const auto& c = corners[s];
    if (c[0].is_none()) continue;
    for (int i = 0; i < 3; ++i) {
      const VertexId a = c[(i + 1) % 3], b = c[(i + 2) % 3];
      if (is_frame(a) && is_frame(b)) {
        ++boundary_edges;  // The frame's own edges bound the plane: no twin.
        continue;
      }
      const VertexId pivot = is_frame(a) ? b : a;
      TriangleId twin = TriangleId::none();
      int twins = 0;
      for (std::uint32_t k = fan_start[fan_index(pivot)]; k < fan_start[fan_index(pivot) + 1]; ++k) {
        const std::uint32_t u = fan[k] / 3;
        const int j = int(fan[k] % 3);
        const auto& d = corners[u];
        // At the pivot's corner j: the edge j -> j+1 leaves it, j+2 -> j arrives.
        const bool match = pivot == a ? d[(j + 2) % 3] == b : d[(j + 1) % 3] == a;
        if (!match) continue;
        ++twins;
        twin = TriangleId(u);
      }
      if (twins != 1)
        return refuse(problem, "edge (", a.value(), ", ", b.value(), ") of triangle slot ", s, " has ", twins,
                      " twins, not one");
      tin.triangles_[s].neighbours[i] = twin;
    }
  }
  if (live > 0 && boundary_edges != 3)
    return refuse(problem, boundary_edges, " edges between frame vertices, not the frame's 3");

  // Each vertex with triangles is live; its triangles must be one closed fan.
  tin.points_.assign(points.begin(), points.end());
  tin.elevations_.assign(elevations.begin(), elevations.end());
  tin.vertex_triangle_.assign(n, TriangleId::none());
  tin.live_vertex_count_ = 0;
  for (std::size_t v = 0; v < n; ++v) {
    const std::uint32_t count = fan_start[v + 1] - fan_start[v];
    if (count == 0) continue;
    const TriangleId start(fan[fan_start[v]] / 3);
    TriangleId t = start;
    std::uint32_t around = 0;
    do {
      const auto& c = tin.triangles_[t.value()].vertices;
      const int k = c[0].value() == v ? 0 : (c[1].value() == v ? 1 : 2);
      t = tin.triangles_[t.value()].neighbours[(k + 1) % 3];
      ++around;
    } while (!t.is_none() && t != start && around <= count);
    if (t != start || around != count)
      return refuse(problem, "the triangles at vertex ", v, " are not one closed fan");
    tin.vertex_triangle_[v] = start;
    ++tin.live_vertex_count_;
  }
  if (live != 2 * tin.live_vertex_count_ + 1)
    return refuse(problem, live, " live triangles, Euler's formula wants ", 2 * tin.live_vertex_count_ + 1);

  tin.last_triangle_ = TriangleId::none();
  for (std::size_t s = 0; s < corners.size() && tin.last_triangle_.is_none(); ++s)
    if (!corners[s][0].is_none()) tin.last_triangle_ = TriangleId(std::uint32_t(s));
  if (tin.last_triangle_.is_none()) return refuse(problem, "no live triangle");
  // A fresh DAG for the live points is what a reorganization makes
  // (Section 4), its leaves matched to these slots by edge.
  tin.reorganize();
  tin.stats_ = {};
  if (tin.dag_) tin.stats_.dag_nodes = tin.dag_->size();
  return tin;
}

}  // namespace tin
