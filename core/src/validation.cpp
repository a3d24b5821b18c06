// Triangulation::validate(): the health check that tests run after every
// operation. Topology first, then the empty-circle property of every edge with
// the same exact, perturbed predicates the algorithms use.
#include <sstream>

#include "frame_predicates.hpp"
#include "history_dag.hpp"
#include "tin/triangulation.hpp"

namespace tin {

ValidationReport Triangulation::validate() const {
  ValidationReport report;
  auto problem = [&](auto&&... parts) {
    report.ok = false;
    if (report.problems.size() >= 20) return;
    std::ostringstream text;
    (text << ... << parts);
    report.problems.push_back(text.str());
  };
  const FramePredicates predicates(points_);
  auto valid_vertex = [&](VertexId v) { return is_frame(v) || (v.value() < points_.size()); };

  std::size_t live_triangles = 0;
  for (std::uint32_t s = 0; s < triangles_.size(); ++s) {
    const TriangleId t(s);
    if (!is_live(t)) continue;
    ++live_triangles;
    const auto& v = triangles_[s].vertices;
    if (!valid_vertex(v[0]) || !valid_vertex(v[1]) || !valid_vertex(v[2]) || v[0] == v[1] || v[1] == v[2] ||
        v[0] == v[2]) {
      problem("triangle ", s, " has invalid or repeated vertices");
      continue;
    }
    for (VertexId w : v)
      if (!is_frame(w) && vertex_triangle_[w.value()].is_none())
        problem("triangle ", s, " uses vertex ", w.value(), " which is not live");
    if (predicates.orient(v[0], v[1], v[2]) != Sign::positive)
      problem("triangle ", s, " is not counter-clockwise");
    for (int i = 0; i < 3; ++i) {
      const VertexId a = v[(i + 1) % 3], b = v[(i + 2) % 3];
      const TriangleId u = triangles_[s].neighbours[i];
      if (u.is_none()) {
        if (!is_frame(a) || !is_frame(b)) problem("triangle ", s, " has no neighbour across a non-frame edge");
        continue;
      }
      if (u.value() >= triangles_.size() || !is_live(u)) {
        problem("triangle ", s, " has a dead neighbour ", u.value());
        continue;
      }
      const auto& w = triangles_[u.value()].vertices;
      int back = -1;
      for (int j = 0; j < 3; ++j)
        if (triangles_[u.value()].neighbours[j] == t) back = j;
      if (back < 0 || w[(back + 1) % 3] != b || w[(back + 2) % 3] != a) {
        problem("triangles ", s, " and ", u.value(), " disagree about their shared edge");
        continue;
      }
      // Locally Delaunay: the opposite vertex of u is outside the circle of t.
      // Test with a finite query point (the determinant is symmetric in the two
      // triangles); when both opposite vertices are frame vertices the edge
      // cannot be flipped, since their edge exists already.
      const VertexId d = w[back];
      const VertexId c = v[i];
      Sign side = Sign::negative;
      if (!is_frame(d))
        side = predicates.in_circle(v[0], v[1], v[2], points_[d.value()]);
      else if (!is_frame(c))
        side = predicates.in_circle(w[0], w[1], w[2], points_[c.value()]);
      if (side != Sign::negative)
        problem("edge (", a.value(), ", ", b.value(), ") of triangle ", s, " is not locally Delaunay");
    }
  }

  std::size_t live_vertices = 0;
  for (std::uint32_t s = 0; s < vertex_triangle_.size(); ++s) {
    const TriangleId t = vertex_triangle_[s];
    if (t.is_none()) continue;
    ++live_vertices;
    const auto& v = triangles_[t.value()].vertices;
    if (!is_live(t) || (v[0].value() != s && v[1].value() != s && v[2].value() != s))
      problem("vertex ", s, " points at a triangle that does not contain it");
  }
  if (live_vertices != live_vertex_count_)
    problem("vertex count ", live_vertex_count_, " but ", live_vertices, " live vertices");
  // Euler's formula for the frame's triangulation: n + 3 vertices, a hull of 3.
  if (live_triangles != 2 * live_vertices + 1)
    problem(live_triangles, " live triangles, Euler's formula wants ", 2 * live_vertices + 1);
  // The history DAG ends in the live triangles: each live slot's node is a
  // leaf naming that slot, each is reached from the root once, and the
  // triangle there is the one its group says (its corners by position: a
  // vertex that handed its place to an equal point is still named in the
  // groups, with the same (x, y)).
  if (dag_) {
    for (std::uint32_t s = 0; s < triangles_.size(); ++s)
      if (is_live(TriangleId(s)) && !dag_->has_leaf(TriangleId(s)))
        problem("triangle ", s, " has no leaf in the history DAG");
    auto same = [&](VertexId named, VertexId mesh) {
      return named == mesh || (!is_frame(named) && !is_frame(mesh) && points_[named.value()] == points_[mesh.value()]);
    };
    // Whether the triangle of `slot` has the edge from u to v counter-clockwise.
    auto has_edge = [&](std::uint32_t slot, VertexId u, VertexId v) {
      const auto& c = triangles_[slot].vertices;
      for (int k = 0; k < 3; ++k)
        if (same(u, c[k]) && same(v, c[(k + 1) % 3])) return true;
      return false;
    };
    std::size_t leaves = 0;
    auto leaf = [&](HistoryDag::Word w, auto&& fits) {
      if (HistoryDag::kind(w) != HistoryDag::Kind::leaf) return;
      ++leaves;
      const std::uint32_t slot = HistoryDag::target(w);
      if (slot >= triangles_.size() || !is_live(TriangleId(slot)) || dag_->leaf_of(TriangleId(slot)) == HistoryDag::kNoNode)
        problem("a leaf of the history DAG names slot ", slot, ", which is not live");
      else if (!fits(slot))
        problem("the triangle in slot ", slot, " is not the one its group in the history DAG says");
    };
    leaf(dag_->root(), [](std::uint32_t) { return true; });
    dag_->for_each_group([&](HistoryDag::Kind kind, const HistoryDag::Unit* group) {
      const auto& w = group[0].w;
      auto vertex = [&](int k) { return VertexId(w[k]); };
      if (kind == HistoryDag::Kind::three_fan) {
        for (int k = 0; k < 3; ++k)
          leaf(group[1].w[k], [&](std::uint32_t slot) {
            return has_edge(slot, vertex(0), vertex(1 + k)) && has_edge(slot, vertex(1 + k), vertex(1 + (k + 1) % 3));
          });
      } else if (kind == HistoryDag::Kind::two_fan) {
        leaf(w[2], [&](std::uint32_t slot) { return has_edge(slot, vertex(1), vertex(0)); });
        leaf(w[3], [&](std::uint32_t slot) { return has_edge(slot, vertex(0), vertex(1)); });
      } else {
        leaf(w[0], [](std::uint32_t) { return true; });
      }
    });
    if (leaves != live_triangles)
      problem("the history DAG reaches ", leaves, " leaves, there are ", live_triangles, " live triangles");
  }
  return report;
}

}  // namespace tin
