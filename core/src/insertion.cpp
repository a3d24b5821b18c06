// Insertion as in Section 2 of Kao-Mount-Saalfeld: augmentation (split the
// containing triangle into three, or the two triangles of an edge the point
// lies on into four), then SwapTest on each new outer edge, swapping edges
// until every triangle at the new point passes the Delaunay test. SwapTest's
// recursion is an explicit stack that visits edges in the same order: the
// replaced triangles form a counter-clockwise preorder of their dual tree
// (Lemma 2.1), which deletion later undoes in reverse.
#include <cassert>

#include "frame_predicates.hpp"
#include "history_dag.hpp"
#include "journal.hpp"
#include "prefetch.hpp"
#include "point_buckets.hpp"
#include "slot_events.hpp"
#include "tin/triangulation.hpp"

namespace tin {

TriangleId Triangulation::make_triangle(VertexId a, VertexId b, VertexId c) {
  TriangleId t;
  if (!free_triangles_.empty()) {
    t = free_triangles_.back();
    free_triangles_.pop_back();
    triangles_[t.value()].vertices = {a, b, c};
    triangles_[t.value()].neighbours = {TriangleId::none(), TriangleId::none(), TriangleId::none()};
  } else {
    t = TriangleId(static_cast<std::uint32_t>(triangles_.size()));
    triangles_.push_back({{a, b, c}, {TriangleId::none(), TriangleId::none(), TriangleId::none()}});
  }
  if (watch_slots_) written_slots_.push_back(t);
  ++stats_.triangles_created;
  ++changes_in_update_;
  last_triangle_ = t;  // Every primitive ends by making a triangle, so this one is alive after it.
  if (options_.record_changes) slot_events_->made(t);
  return t;
}

void Triangulation::release_triangle(TriangleId t) {
  // A triangle made and killed within the update never existed for a
  // consumer: end_update() sees the slot's first event was its making.
  if (options_.record_changes && is_finite(t)) slot_events_->killed(t);
  triangles_[t.value()].vertices[0] = VertexId::none();
  free_triangles_.push_back(t);
  if (watch_slots_) written_slots_.push_back(t);
}

// What release_triangle(t) then make_triangle(a, b, c) taking t back off the
// free list would do, with the neighbours left to the caller: the same
// records of changes, without the list (rewrites_in_place() only).
inline void Triangulation::remake_triangle(TriangleId t, VertexId a, VertexId b, VertexId c) {
  assert(!dag_ && !buckets_);
  if (options_.record_changes) {
    if (is_finite(t)) slot_events_->killed(t);
    slot_events_->made(t);
  }
  triangles_[t.value()].vertices = {a, b, c};
  if (watch_slots_) written_slots_.push_back(t);
  ++stats_.triangles_created;
  ++changes_in_update_;
  last_triangle_ = t;
}

/*            c                        c
             / \                      /|\
            /   \                    / | \
           /     \        ->        /  p  \        t = (a, b, c) becomes
          /       \                / /   \ \         (p, a, b), (p, b, c), (p, c, a)
         a---------b              a---------b */
void Triangulation::split_triangle(TriangleId t, VertexId p) {
  // Start at the corner with the smallest handle, so that the order of the
  // swap tests (and so of the swaps) depends on the triangle alone: deletion
  // can then undo them in exactly the reverse order.
  int first = 0;
  const auto& corners = triangles_[t.value()].vertices;
  if (corners[1] < corners[first]) first = 1;
  if (corners[2] < corners[first]) first = 2;
  const VertexId a = corners[first], b = corners[(first + 1) % 3], c = corners[(first + 2) % 3];
  const TriangleId across_a = triangles_[t.value()].neighbours[first];
  const TriangleId across_b = triangles_[t.value()].neighbours[(first + 1) % 3];
  const TriangleId across_c = triangles_[t.value()].neighbours[(first + 2) % 3];
  journal_->record({Change::Kind::split_triangle, {p, a, b, c}});
  const bool in_place = rewrites_in_place();
  // In place, (p, a, b) takes t's slot and keeps its neighbour across ab.
  const TriangleId t0 = in_place ? t : make_triangle(p, a, b);
  if (in_place) remake_triangle(t, p, a, b);
  const TriangleId t1 = make_triangle(p, b, c);
  const TriangleId t2 = make_triangle(p, c, a);
  triangles_[t0.value()].neighbours = {across_c, t1, t2};
  triangles_[t1.value()].neighbours = {across_a, t2, t0};
  triangles_[t2.value()].neighbours = {across_b, t0, t1};
  if (!in_place) relink(across_c, t, t0);
  relink(across_a, t, t1);
  relink(across_b, t, t2);
  if (!is_frame(a)) vertex_triangle_[a.value()] = t0;
  if (!is_frame(b)) vertex_triangle_[b.value()] = t1;
  if (!is_frame(c)) vertex_triangle_[c.value()] = t2;
  vertex_triangle_[p.value()] = t0;
  if (dag_) dag_->replace(t, {a, b, c}, dag_->add_three_fan(p, {a, b, c}, {t0, t1, t2}));
  const TriangleId old[] = {t};
  const TriangleId created[] = {t0, t1, t2};
  redistribute(old, created, p);
  if (!in_place) release_triangle(t);
  // SwapTest(ab), SwapTest(bc), SwapTest(ca), in that order.
  pending_swap_tests_.push_back(t2);
  pending_swap_tests_.push_back(t1);
  pending_swap_tests_.push_back(t0);
}

/*            c                        c
             / \                      /|\
            /   \                    / | \
           a--p--b        ->        a--p--b        p on edge ab of t = (c, a, b)
            \   /                    \ | /         and of u = (d, b, a)
             \ /                      \|/
              d                        d */
void Triangulation::split_edge(TriangleId t, int i, VertexId p) {
  // Seen from the triangle on the other side when that makes a the smaller
  // handle, so that the swap tests start at the same place whichever of the
  // two triangles the point was located in.
  if (triangles_[t.value()].vertices[(i + 2) % 3] < triangles_[t.value()].vertices[(i + 1) % 3]) {
    const TriangleId other = triangles_[t.value()].neighbours[i];
    i = index_of_neighbour(other, t);
    t = other;
  }
  const VertexId c = triangles_[t.value()].vertices[i];
  const VertexId a = triangles_[t.value()].vertices[(i + 1) % 3];
  const VertexId b = triangles_[t.value()].vertices[(i + 2) % 3];
  const TriangleId across_ab = triangles_[t.value()].neighbours[i];
  const TriangleId t_bc = triangles_[t.value()].neighbours[(i + 1) % 3];
  const TriangleId t_ca = triangles_[t.value()].neighbours[(i + 2) % 3];
  const TriangleId u = across_ab;
  const int j = index_of_neighbour(u, t);
  const VertexId d = triangles_[u.value()].vertices[j];
  const TriangleId u_ad = triangles_[u.value()].neighbours[(j + 1) % 3];
  const TriangleId u_db = triangles_[u.value()].neighbours[(j + 2) % 3];

  journal_->record({Change::Kind::split_edge, {p, a, b, VertexId::none()}});
  const TriangleId ta = make_triangle(p, a, d);
  const TriangleId tb = make_triangle(p, d, b);
  const TriangleId tc = make_triangle(p, b, c);
  const TriangleId td = make_triangle(p, c, a);
  triangles_[ta.value()].neighbours = {u_ad, tb, td};
  triangles_[tb.value()].neighbours = {u_db, tc, ta};
  triangles_[tc.value()].neighbours = {t_bc, td, tb};
  triangles_[td.value()].neighbours = {t_ca, ta, tc};
  relink(u_ad, u, ta);
  relink(u_db, u, tb);
  relink(t_bc, t, tc);
  relink(t_ca, t, td);
  if (!is_frame(a)) vertex_triangle_[a.value()] = ta;
  if (!is_frame(d)) vertex_triangle_[d.value()] = tb;
  if (!is_frame(b)) vertex_triangle_[b.value()] = tc;
  if (!is_frame(c)) vertex_triangle_[c.value()] = td;
  vertex_triangle_[p.value()] = ta;
  if (dag_) {
    dag_->replace(t, {c, a, b}, dag_->add_two_fan(p, c, tc, td));  // (p, b, c) right of p->c, (p, c, a) left.
    dag_->replace(u, {d, b, a}, dag_->add_two_fan(p, d, ta, tb));  // (p, a, d) right of p->d, (p, d, b) left.
  }
  const TriangleId old[] = {t, u};
  const TriangleId created[] = {ta, tb, tc, td};
  redistribute(old, created, p);
  release_triangle(t);
  release_triangle(u);
  ++stats_.edge_splits;
  pending_swap_tests_.push_back(td);
  pending_swap_tests_.push_back(tc);
  pending_swap_tests_.push_back(tb);
  pending_swap_tests_.push_back(ta);
}

/*            o                        o
             / \                      /|\
            /   \                    / | \
          s2  u  s1       ->       s2  |  s1       t = (w, s1, s2), u across s1-s2
            \   /                    \ | /         become (w, s1, o), (w, o, s2)
             \ /                      \|/
              w                        w */
std::array<TriangleId, 2> Triangulation::flip_edge(TriangleId t, int i) {
  const VertexId w = triangles_[t.value()].vertices[i];
  const VertexId s1 = triangles_[t.value()].vertices[(i + 1) % 3];
  const VertexId s2 = triangles_[t.value()].vertices[(i + 2) % 3];
  const TriangleId t_s2w = triangles_[t.value()].neighbours[(i + 1) % 3];
  const TriangleId t_ws1 = triangles_[t.value()].neighbours[(i + 2) % 3];
  const TriangleId u = triangles_[t.value()].neighbours[i];
  const int j = index_of_neighbour(u, t);
  const VertexId o = triangles_[u.value()].vertices[j];
  const TriangleId u_s1o = triangles_[u.value()].neighbours[(j + 1) % 3];
  const TriangleId u_os2 = triangles_[u.value()].neighbours[(j + 2) % 3];
  journal_->record({Change::Kind::flip, {s1, s2, w, o}});

  // In place, (w, s1, o) takes t's slot and (w, o, s2) u's: each keeps one
  // of its outer neighbours, and only the other two are relinked.
  const bool in_place = rewrites_in_place();
  if (in_place) {
    remake_triangle(t, w, s1, o);
    remake_triangle(u, w, o, s2);
  }
  const TriangleId first = in_place ? t : make_triangle(w, s1, o);
  const TriangleId second = in_place ? u : make_triangle(w, o, s2);
  triangles_[first.value()].neighbours = {u_s1o, second, t_ws1};
  triangles_[second.value()].neighbours = {u_os2, t_s2w, first};
  relink(u_s1o, u, first);
  if (!in_place) relink(u_os2, u, second);
  if (!in_place) relink(t_ws1, t, first);
  relink(t_s2w, t, second);
  for (VertexId v : {w, s1, o})
    if (!is_frame(v)) vertex_triangle_[v.value()] = first;
  if (!is_frame(s2)) vertex_triangle_[s2.value()] = second;
  if (in_place) return {first, second};
  if (dag_) {
    // Both old triangles are covered by the new pair, split by the line w-o.
    const HistoryDag::Word children = dag_->add_two_fan(w, o, first, second);
    dag_->replace(t, {w, s1, s2}, children);
    dag_->replace(u, {o, s2, s1}, children);
  }
  const TriangleId old[] = {t, u};
  const TriangleId created[] = {first, second};
  redistribute(old, created, VertexId::none());
  release_triangle(t);
  release_triangle(u);
  return {first, second};
}

void Triangulation::swap_test(VertexId p) {
  const FramePredicates predicates(points_);
  const Point2& point_p = points_[p.value()];
  while (!pending_swap_tests_.empty()) {
    const TriangleId t = pending_swap_tests_.back();
    pending_swap_tests_.pop_back();
    const TriangleId u = triangles_[t.value()].neighbours[0];
    if (u.is_none()) continue;  // An edge of the frame.
    const auto& w = triangles_[u.value()].vertices;
    // Should the edge flip, u's two other neighbours are relinked and then
    // tested in turn: start loading them (cache misses on a large TIN) while
    // the in-circle test waits for u's far vertex. The third is t, in cache
    // already: fetching it costs less than telling it apart (1.6% of a bulk
    // build's instructions).
    for (const TriangleId outer : triangles_[u.value()].neighbours)
      if (!outer.is_none()) detail::prefetch(&triangles_[outer.value()]);
    if (predicates.in_circle_inline(w[0], w[1], w[2], point_p) == Sign::positive) {
      const auto [first, second] = flip_edge(t, 0);
      ++stats_.edge_swaps;
      // SwapTest(xy) then SwapTest(yz): the new edges opposite p.
      pending_swap_tests_.push_back(second);
      pending_swap_tests_.push_back(first);
    }
  }
}

void Triangulation::redistribute(std::span<const TriangleId> old, std::span<const TriangleId> created,
                                 VertexId inserted) {
  if (!buckets_ || buckets_->empty()) return;
  if (!inserted.is_none()) buckets_->drop(inserted);
  std::array<std::array<VertexId, 3>, 4> vertices;
  for (std::size_t k = 0; k < created.size(); ++k) vertices[k] = triangles_[created[k].value()].vertices;
  stats_.point_moves += buckets_->redistribute(FramePredicates(points_), old, created,
                                               std::span(vertices.data(), created.size()));
}

InsertResult Triangulation::insert_vertex(VertexId v, const Location& where) {
  if (where.kind == Location::Kind::on_vertex) {
    ++stats_.duplicates;
    if (buckets_) buckets_->drop(v);
    return {vertex(where.triangle, where.index), false};
  }
  if (where.kind == Location::Kind::on_edge)
    split_edge(where.triangle, where.index, v);
  else
    split_triangle(where.triangle, v);
  swap_test(v);
  ++live_vertex_count_;
  ++stats_.insertions;
  last_triangle_ = vertex_triangle_[v.value()];
  return {v, true};
}

}  // namespace tin
