// Triangulation::open_slots(): a triangulation opened again from the slots a
// store kept, without inserting a point. The records are taken as they were
// (corners and neighbours); what is rebuilt is what can be derived: each
// vertex's triangle, the live counts, the free slots. Every handle in the
// records is checked before anything walks them, and the records must be
// one triangulated disc, so that a store that lost or garbled a page is
// refused rather than walked into.
//
// Why the neighbours are stored rather than matched again from the corners:
// matching 6n half-edges by vertex is a cache miss per half-edge (vertex
// handles follow the insertion order, not the slots), which made opening a
// 10^6-point site cost about as much as the rest of a command.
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

Triangulation::Arrays Triangulation::into_arrays(Triangulation&& tin) {
  Arrays arrays{std::move(tin.points_).release(), std::move(tin.elevations_), std::move(tin.triangles_).release()};
  const Options options = tin.options_;
  tin = Triangulation(options);
  return arrays;
}

std::optional<Triangulation> Triangulation::open_slots(Options options, std::vector<Point2> points,
                                                       std::vector<double> elevations, TriangleSlots triangles,
                                                       std::string* problem) {
  if (elevations.size() != points.size())
    return refuse(problem, points.size(), " vertex slots but ", elevations.size(), " elevations");
  if (points.size() >= kFirstFrameVertex || triangles.size() >= TriangleId::none().value())
    return refuse(problem, "more slots than handles");
  for (std::size_t v = 0; v < points.size(); ++v)
    if (!std::isfinite(points[v].x) || !std::isfinite(points[v].y))
      return refuse(problem, "vertex slot ", v, " has a non-finite point");

  const std::size_t n = points.size();
  auto valid = [&](VertexId v) {
    return !v.is_none() && (is_frame(v) ? v.value() - kFirstFrameVertex < 3 : v.value() < n);
  };
  auto is_dead = [&](std::size_t s) { return triangles[s].vertices[0].is_none(); };
  constexpr int kAfter[3] = {1, 2, 0}, kBefore[3] = {2, 0, 1};
  const FramePredicates predicates(points);

  Triangulation tin(options);
  tin.free_triangles_.clear();
  tin.vertex_triangle_.assign(n, TriangleId::none());
  // Each slot alone first (its corners), then each with its neighbours, so
  // that a garbled slot is named as such rather than by its neighbours.
  std::size_t live = 0, frame_edges = 0;
  for (std::size_t s = 0; s < triangles.size(); ++s) {
    if (is_dead(s)) continue;
    const auto& c = triangles[s].vertices;
    if (!valid(c[0]) || !valid(c[1]) || !valid(c[2]) || c[0] == c[1] || c[1] == c[2] || c[0] == c[2])
      return refuse(problem, "triangle slot ", s, " has an invalid or repeated corner");
    if (predicates.orient(c[0], c[1], c[2]) != Sign::positive)
      return refuse(problem, "triangle slot ", s, " is not counter-clockwise");
    ++live;
  }
  for (std::size_t s = 0; s < triangles.size(); ++s) {
    const TriangleRecord& r = triangles[s];
    if (is_dead(s)) {
      triangles[s].neighbours = {TriangleId::none(), TriangleId::none(), TriangleId::none()};
      tin.free_triangles_.push_back(TriangleId(std::uint32_t(s)));
      continue;
    }
    const auto& c = r.vertices;
    for (int i = 0; i < 3; ++i) {
      if (!is_frame(c[i])) tin.vertex_triangle_[c[i].value()] = TriangleId(std::uint32_t(s));
      // The neighbour across the edge a -> b (opposite corner i) must be
      // live and name this slot back across b -> a.
      const VertexId a = c[kAfter[i]], b = c[kBefore[i]];
      const TriangleId u = r.neighbours[i];
      if (u.is_none()) {
        if (!is_frame(a) || !is_frame(b))
          return refuse(problem, "edge (", a.value(), ", ", b.value(), ") of triangle slot ", s, " has no neighbour");
        ++frame_edges;
        continue;
      }
      if (u.value() >= triangles.size() || is_dead(u.value()))
        return refuse(problem, "triangle slot ", s, " has a dead or missing neighbour ", u.value());
      const TriangleRecord& w = triangles[u.value()];
      int back = 0;
      while (back < 3 && w.neighbours[back].value() != s) ++back;
      if (back == 3 || w.vertices[kAfter[back]] != b || w.vertices[kBefore[back]] != a)
        return refuse(problem, "triangle slots ", s, " and ", u.value(), " disagree about their shared edge");
    }
  }
  if (live > 0 && frame_edges != 3)
    return refuse(problem, frame_edges, " edges between frame vertices, not the frame's 3");
  tin.live_vertex_count_ = 0;
  for (std::size_t v = 0; v < n; ++v) tin.live_vertex_count_ += !tin.vertex_triangle_[v].is_none();
  tin.triangles_ = std::move(triangles);
  tin.points_ = std::move(points);
  tin.elevations_ = std::move(elevations);
  // With every neighbour pair consistent, the records are a surface whose
  // only boundary is the frame's triangle; Euler's formula for a disc with
  // n + 3 vertices fails for a second component, a handle or a vertex whose
  // triangles form two fans (each alone).
  if (live != 2 * tin.live_vertex_count_ + 1)
    return refuse(problem, live, " live triangles, Euler's formula wants ", 2 * tin.live_vertex_count_ + 1);

  tin.last_triangle_ = TriangleId::none();
  for (std::size_t s = 0; s < tin.triangles_.size() && tin.last_triangle_.is_none(); ++s)
    if (tin.is_live(TriangleId(std::uint32_t(s)))) tin.last_triangle_ = TriangleId(std::uint32_t(s));
  if (tin.last_triangle_.is_none()) return refuse(problem, "no live triangle");
  // A fresh DAG for the live points is what a reorganization makes
  // (Section 4), its leaves matched to these slots by edge.
  tin.reorganize();
  tin.stats_ = {};
  if (tin.dag_) tin.stats_.dag_nodes = tin.dag_->size();
  return tin;
}

}  // namespace tin
