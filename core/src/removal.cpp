// Deletion as in Section 3 of Kao-Mount-Saalfeld. The triangles around p form
// the star polygon Gamma; its Delaunay triangulation D_Gamma is computed by the
// same incremental insertion (its vertices in random order, in a small
// triangulation of their own with the same symbolic frame, so a hull vertex's
// Gamma, which has frame vertices, needs no special case). Then UnSwap, a
// post-order walk of D_Gamma's dual tree from the triangle that contains p,
// swaps edges at p in exactly the reverse order in which inserting p into
// D(P - p) would swap them, and the inverse of augmentation ends it: the last
// three triangles at p merge into one (four into two when p lies on an edge of
// D_Gamma, the inverse of an edge split).
//
// Outside the history DAG the same outcome is reached in place: D_Gamma from
// Gamma's own vertices (removal_trees.cpp, removal_ears.cpp) and UnSwap's
// outcome written at once (removal_unswap.cpp); this file gathers the star
// and dispatches.
#include <algorithm>
#include <cassert>

#include "frame_predicates.hpp"
#include "history_dag.hpp"
#include "journal.hpp"
#include "point_buckets.hpp"
#include "prefetch.hpp"
#include "removal_scratch.hpp"
#include "tin/triangulation.hpp"
#include "walk_starts.hpp"

namespace tin {

using detail::prefetch;

// The triangle whose counter-clockwise boundary runs from a to b, and the
// index of its third vertex.
std::pair<TriangleId, int> Triangulation::triangle_with_edge(VertexId a, VertexId b) const {
  auto search_around = [&](VertexId centre, VertexId other, bool centre_first) -> std::pair<TriangleId, int> {
    const TriangleId start = vertex_triangle_[centre.value()];
    TriangleId t = start;
    do {
      const auto& v = triangles_[t.value()].vertices;
      const int k = v[0] == centre ? 0 : (v[1] == centre ? 1 : 2);
      if (centre_first ? v[(k + 1) % 3] == other : v[(k + 2) % 3] == other)
        return {t, centre_first ? (k + 2) % 3 : (k + 1) % 3};
      t = triangles_[t.value()].neighbours[(k + 1) % 3];
    } while (t != start);
    return {TriangleId::none(), -1};
  };
  if (!is_frame(a)) return search_around(a, b, true);
  if (!is_frame(b)) return search_around(b, a, false);
  for (std::uint32_t s = 0; s < triangles_.size(); ++s) {  // Two frame vertices: few triangles have them.
    const auto& v = triangles_[s].vertices;
    if (v[0].is_none()) continue;
    for (int k = 0; k < 3; ++k)
      if (v[k] == a && v[(k + 1) % 3] == b) return {TriangleId(s), (k + 2) % 3};
  }
  return {TriangleId::none(), -1};
}

/*        c                          c
         /|\                        / \
        / p \            ->        /   \         p of degree 3 leaves: the inverse of split_triangle
       / / \ \                    /     \
      a-------b                  a-------b */
void Triangulation::merge_triangle(VertexId p) {
  TriangleId t0 = vertex_triangle_[p.value()];
  int k = index_of_vertex(t0, p);
  TriangleId t1 = triangles_[t0.value()].neighbours[(k + 1) % 3];
  TriangleId t2 = triangles_[t1.value()].neighbours[(index_of_vertex(t1, p) + 1) % 3];
  // Name the corners so that a is the smallest handle, as split_triangle does.
  std::array<TriangleId, 3> star{t0, t1, t2};
  std::array<VertexId, 3> corner;
  for (int i = 0; i < 3; ++i) corner[i] = triangles_[star[i].value()].vertices[(index_of_vertex(star[i], p) + 1) % 3];
  int first = 0;
  if (corner[1] < corner[first]) first = 1;
  if (corner[2] < corner[first]) first = 2;
  std::rotate(star.begin(), star.begin() + first, star.end());
  std::rotate(corner.begin(), corner.begin() + first, corner.end());
  const auto [a, b, c] = corner;  // star = (p, a, b), (p, b, c), (p, c, a)
  journal_->record({Change::Kind::merge_triangle, {p, a, b, c}});
  auto outer = [&](TriangleId t) { return triangles_[t.value()].neighbours[index_of_vertex(t, p)]; };
  const TriangleId across_ab = outer(star[0]), across_bc = outer(star[1]), across_ca = outer(star[2]);

  const TriangleId merged = make_triangle(a, b, c);
  triangles_[merged.value()].neighbours = {across_bc, across_ca, across_ab};
  relink(across_ab, star[0], merged);
  relink(across_bc, star[1], merged);
  relink(across_ca, star[2], merged);
  for (VertexId v : {a, b, c})
    if (!is_frame(v)) vertex_triangle_[v.value()] = merged;
  if (dag_) {
    const HistoryDag::Word children = dag_->add_one(merged);
    for (int i = 0; i < 3; ++i) dag_->replace(star[i], {p, corner[i], corner[(i + 1) % 3]}, children);
  }
  const TriangleId created[] = {merged};
  redistribute(star, created, VertexId::none());
  for (TriangleId t : star) release_triangle(t);
  vertex_triangle_[p.value()] = TriangleId::none();
  --live_vertex_count_;
}

/*        c                          c
         /|\                        / \
        a-p-b            ->        a---b        p of degree 4 on the segment ab leaves:
         \|/                        \ /         the inverse of split_edge
          d                          d */
void Triangulation::merge_edge(VertexId p, VertexId a, VertexId b) {
  // Around p counter-clockwise: (p, a, d), (p, d, b), (p, b, c), (p, c, a).
  TriangleId t = vertex_triangle_[p.value()];
  while (triangles_[t.value()].vertices[(index_of_vertex(t, p) + 1) % 3] != a)
    t = triangles_[t.value()].neighbours[(index_of_vertex(t, p) + 1) % 3];
  std::array<TriangleId, 4> star;
  for (int i = 0; i < 4; ++i) {
    star[i] = t;
    t = triangles_[t.value()].neighbours[(index_of_vertex(t, p) + 1) % 3];
  }
  auto corner = [&](TriangleId s) { return triangles_[s.value()].vertices[(index_of_vertex(s, p) + 2) % 3]; };
  const VertexId d = corner(star[0]), c = corner(star[2]);
  assert(corner(star[1]) == b && corner(star[3]) == a);
  journal_->record({Change::Kind::merge_edge, {p, a, b, VertexId::none()}});
  auto outer = [&](TriangleId s) { return triangles_[s.value()].neighbours[index_of_vertex(s, p)]; };
  const TriangleId o_ad = outer(star[0]), o_db = outer(star[1]), o_bc = outer(star[2]), o_ca = outer(star[3]);

  const TriangleId upper = make_triangle(c, a, b);
  const TriangleId lower = make_triangle(d, b, a);
  triangles_[upper.value()].neighbours = {lower, o_bc, o_ca};
  triangles_[lower.value()].neighbours = {upper, o_ad, o_db};
  relink(o_ad, star[0], lower);
  relink(o_db, star[1], lower);
  relink(o_bc, star[2], upper);
  relink(o_ca, star[3], upper);
  for (VertexId v : {c, a, b})
    if (!is_frame(v)) vertex_triangle_[v.value()] = upper;
  if (!is_frame(d)) vertex_triangle_[d.value()] = lower;
  if (dag_) {
    const HistoryDag::Word below = dag_->add_one(lower), above = dag_->add_one(upper);
    dag_->replace(star[0], {p, a, d}, below);
    dag_->replace(star[1], {p, d, b}, below);
    dag_->replace(star[2], {p, b, c}, above);
    dag_->replace(star[3], {p, c, a}, above);
  }
  const TriangleId created[] = {upper, lower};
  redistribute(star, created, VertexId::none());
  for (TriangleId s : star) release_triangle(s);
  vertex_triangle_[p.value()] = TriangleId::none();
  --live_vertex_count_;
}

int Triangulation::index_of_vertex(TriangleId t, VertexId v) const {
  const auto& w = triangles_[t.value()].vertices;
  return w[0] == v ? 0 : (w[1] == v ? 1 : 2);
}

bool Triangulation::remove(VertexId p) {
  if (!is_live(p)) return false;
  prefetch(&points_[p.value()]);
  // The removal of the vertex that the previous update inserted gives back
  // the TIN from before it, so the DAG goes back too (HistoryDag::revert).
  // With p the last vertex the only triangle left has no finite corner to
  // find it by; that removal adds history as the paper's does.
  const bool revert_dag = dag_ && p == revertible_insertion_ && live_vertex_count_ > 1;
  begin_update(/*new_version=*/true, /*keeps_dag_checkpoint=*/revert_dag);
  remove_vertex(p, /*dag_follows=*/!revert_dag);
  if (revert_dag) {
    dag_->revert([&](const std::array<VertexId, 3>& corners) { return slot_of_triangle(corners); });
    ++stats_.dag_reverts;
  }
  if (walk_starts_ && !walk_starts_->empty()) {
    // A cell that named p names a neighbour now, which lay next to it.
    const std::size_t cell = walk_starts_->cell_of(points_[p.value()]);
    if (walk_starts_->vertex(cell) == p)
      for (VertexId q : removal_scratch_->gamma)
        if (!is_frame(q)) {
          walk_starts_->set(cell, q);
          break;
        }
  }
  ++stats_.deletions;
  // Section 4's rule counts requests because each adds history to the DAG;
  // after a revert neither this removal nor the insertion it takes back is
  // in the DAG, so both leave the count (the insertion's end_update did not
  // reorganize, or the checkpoint would be gone: t - t0 >= 1 here).
  if (revert_dag) --requests_;
  end_update(revert_dag ? 0 : 1);
  return true;
}

std::size_t Triangulation::remove_each(std::span<const VertexId> victims,
                                       const std::function<void(std::size_t index)>& removed_one) {
  // A removal's loads form a chain: p's link, p's first star triangle, then
  // the ring from it both ways. Victims further ahead are taken a step
  // further down that chain, each step reading only what an earlier step
  // fetched, so that the misses of several future removals overlap with the
  // present one. What an intermediate removal changes makes a fetch useless,
  // never wrong: the steps only read live arrays and stop where a record no
  // longer has the victim.
  constexpr std::size_t link_ahead = 16, triangle_ahead = 8;
  constexpr std::size_t ring_ahead[] = {4, 2, 1};  // Depth d + 1 of the ring, fetched d + 1 steps late.
  const std::size_t n = victims.size();
  std::size_t removed = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (i + link_ahead < n && victims[i + link_ahead].value() < vertex_triangle_.size())
      prefetch(&vertex_triangle_[victims[i + link_ahead].value()]);
    if (i + triangle_ahead < n) fetch_star_ahead(victims[i + triangle_ahead], 0);
    for (int d = 0; d < 3; ++d)
      if (i + ring_ahead[d] < n) fetch_star_ahead(victims[i + ring_ahead[d]], d + 1);
    if (remove(victims[i])) {
      ++removed;
      if (removed_one) removed_one(i);
    }
  }
  return removed;
}

void Triangulation::fetch_star_ahead(VertexId p, int depth) const {
  if (p.value() >= vertex_triangle_.size()) return;
  const TriangleId start = vertex_triangle_[p.value()];
  if (start.is_none() || start.value() >= triangles_.size()) return;
  if (depth == 0) {
    prefetch(&triangles_[start.value()]);
    return;
  }
  // Reads the ring to depth - 1 on both sides of p's triangle, fetches the
  // next triangles, the outer neighbours and Gamma's points met.
  const auto corner_of_p = [&](const TriangleRecord& record) {
    return record.vertices[0] == p ? 0 : (record.vertices[1] == p ? 1 : record.vertices[2] == p ? 2 : -1);
  };
  const auto fetch = [&](TriangleId t) {
    if (!t.is_none() && t.value() < triangles_.size()) prefetch(&triangles_[t.value()]);
  };
  const auto fetch_point = [&](VertexId q) {  // Its coordinates, and its link, which the removal rewrites.
    if (q.value() < points_.size()) prefetch(&points_[q.value()]), prefetch(&vertex_triangle_[q.value()]);
  };
  const TriangleRecord& first = triangles_[start.value()];
  const int k = corner_of_p(first);
  if (k < 0) return;
  TriangleId forward = first.neighbours[(k + 1) % 3], backward = first.neighbours[(k + 2) % 3];
  if (depth == 1) {
    fetch(forward), fetch(backward), fetch(first.neighbours[k]);
    fetch_point(first.vertices[(k + 1) % 3]), fetch_point(first.vertices[(k + 2) % 3]);
    return;
  }
  for (int d = 1; d < depth; ++d) {
    if (forward.is_none() || backward.is_none() || forward.value() >= triangles_.size() ||
        backward.value() >= triangles_.size())
      return;
    const TriangleRecord& ahead = triangles_[forward.value()];
    const TriangleRecord& behind = triangles_[backward.value()];
    const int i = corner_of_p(ahead), j = corner_of_p(behind);
    if (i < 0 || j < 0) return;
    if (d + 1 == depth) {
      fetch(ahead.neighbours[i]), fetch(behind.neighbours[j]);
      fetch_point(ahead.vertices[(i + 2) % 3]), fetch_point(behind.vertices[(j + 1) % 3]);
    }
    forward = ahead.neighbours[(i + 1) % 3];
    backward = behind.neighbours[(j + 2) % 3];
    if (forward == backward) {
      if (d + 1 == depth) fetch(forward);
      return;
    }
  }
  fetch(forward), fetch(backward);
}

// The star is a ring of triangles, each known only once its neighbour has
// been read: a chain of dependent loads, cache misses on a large TIN. It is
// walked from both ends at once (counter-clockwise and clockwise from p's
// triangle, meeting opposite), so that two loads are in flight at each step
// and the chain is half as long. The outer neighbours, which depend on the
// star only, are prefetched as each star triangle is read, and used later.
void Triangulation::gather_star(VertexId p) {
  RemovalScratch& scratch = *removal_scratch_;
  // Each half as (triangle, its gamma vertex, its outer neighbour), written
  // into gamma, fan and outer at the end: their elements' push_back is one
  // shared, out-of-line function, a call for each of 3k values.
  auto& ahead_steps = scratch.ahead;  // Counter-clockwise from p's triangle, which it starts with.
  auto& back = scratch.back;          // Clockwise, the last of Gamma first.
  ahead_steps.clear();
  back.clear();
  // Star triangle (p, g, g') with p at index k: g = v[k + 1], the next one
  // counter-clockwise across the edge opposite g, the one before across the
  // edge opposite g', the outer one opposite p.
  auto corner_of_p = [&](const TriangleRecord& record) {
    return record.vertices[0] == p ? 0 : (record.vertices[1] == p ? 1 : 2);
  };
  // A star triangle's outer neighbour, wanted later, is fetched as soon as
  // it is known. (Fetching Gamma's coordinates and vertex-to-triangle links
  // too measured no faster: they compete with the chain's own loads.)
  auto visit = [&](const TriangleRecord& record, int k) {
    const TriangleId o = record.neighbours[k];
    if (!o.is_none()) prefetch(&triangles_[o.value()]);
  };
  const TriangleId start = vertex_triangle_[p.value()];
  TriangleId forward, backward;
  {
    const TriangleRecord& record = triangles_[start.value()];
    const int k = corner_of_p(record);
    visit(record, k);
    ahead_steps.push_back({start, record.vertices[(k + 1) % 3], record.neighbours[k]});
    forward = record.neighbours[(k + 1) % 3];
    backward = record.neighbours[(k + 2) % 3];
  }
  for (;;) {
    const TriangleRecord& ahead = triangles_[forward.value()];
    const int i = corner_of_p(ahead);
    visit(ahead, i);
    ahead_steps.push_back({forward, ahead.vertices[(i + 1) % 3], ahead.neighbours[i]});
    if (forward == backward) break;  // The one triangle left.
    const TriangleRecord& behind = triangles_[backward.value()];
    const int j = corner_of_p(behind);
    visit(behind, j);
    back.push_back({backward, behind.vertices[(j + 1) % 3], behind.neighbours[j]});
    forward = ahead.neighbours[(i + 1) % 3];
    if (forward == backward) break;  // The two halves met.
    backward = behind.neighbours[(j + 2) % 3];
  }
  const std::size_t k = ahead_steps.size() + back.size();
  scratch.gamma.resize(k);
  scratch.fan.resize(k);
  scratch.outer.resize(k);
  std::size_t at = 0;
  scratch.frames = 0;
  auto put = [&](const RemovalScratch::StarStep& step) {
    scratch.fan[at] = step.triangle;
    scratch.gamma[at] = step.vertex;
    scratch.outer[at] = step.outer;
    scratch.frames += is_frame(step.vertex);
    ++at;
  };
  for (const RemovalScratch::StarStep& step : ahead_steps) put(step);
  for (std::size_t b = back.size(); b-- > 0;) put(back[b]);
}

TriangleId Triangulation::slot_of_triangle(const std::array<VertexId, 3>& corners) const {
  const int k = !is_frame(corners[0]) ? 0 : (!is_frame(corners[1]) ? 1 : 2);
  assert(!is_frame(corners[k]));
  const auto [t, i] = triangle_with_edge(corners[k], corners[(k + 1) % 3]);
  assert(!t.is_none() && vertex(t, i) == corners[(k + 2) % 3]);
  return t;
}

void Triangulation::remove_vertex(VertexId p, bool dag_follows) {
  if (!removal_scratch_) removal_scratch_ = std::make_unique<RemovalScratch>(options_.seed);
  RemovalScratch& scratch = *removal_scratch_;
  // Gamma and the star triangles, counter-clockwise around p.
  gather_star(p);
  const std::vector<VertexId>& gamma = scratch.gamma;
  if (gamma.size() == 3) {
    merge_triangle(p);
    return;
  }
  // The random order in which the paper's way inserts Gamma's finite
  // vertices. With the paper's location structures (the DAG, the buckets)
  // it is drawn from the triangulation's generator whichever way D_Gamma is
  // found, as it always was, so that the generator's later draws (the
  // reorganizations' and batches' orders, and with them `tin experiments`)
  // do not depend on that choice. With the walk it is drawn only when the
  // paper's way runs, from the scratch's own generator, so that neither
  // way moves the triangulation's: a shuffle of every star cost a twentieth
  // of a removal, for an order that the ears never use.
  const bool shuffle_always = options_.locate != LocateMethod::walk;
  auto gather_finite = [&] {
    scratch.finite.clear();
    for (VertexId q : gamma)
      if (!is_frame(q)) scratch.finite.push_back(q);
  };
  const std::size_t frames = scratch.frames;
  if (shuffle_always) {
    gather_finite();
    std::shuffle(scratch.finite.begin(), scratch.finite.end(), random_);
  }

  // Any exact way to D_Gamma serves: it is unique under the perturbation,
  // and so is UnSwap's order along it, so the swaps, and with them the DAG's
  // new nodes, are the same. A small finite star is decided by a tree of
  // in-circle tests among its vertices (removal_trees.cpp): about five
  // tests, some 600 instructions, where the ears' ordering and proofs took
  // 2 400. Ears need the in-circle test with a frame vertex as the fourth
  // point only against a finite circle (where it is always outside), so at
  // most one frame vertex.
  const bool by_ears = options_.removal == RemovalMethod::automatic;
  scratch.leaf_plans = nullptr;  // A tree's leaf sets its plans.
  if (by_ears && gamma.size() == 4 && frames == 0) {
    star_delaunay_of_quad();
    ++stats_.ear_removals;
  } else if (by_ears && frames == 0 && gamma.size() <= static_cast<std::size_t>(kMaxTreeDegree) &&
             star_delaunay_by_tree()) {
    ++stats_.ear_removals;
    ++stats_.tree_removals;
  } else if (by_ears && gamma.size() <= static_cast<std::size_t>(kMaxEarDegree) && frames <= 1 && star_delaunay_by_ears(p)) {
    ++stats_.ear_removals;
  } else {
    if (!shuffle_always) {
      gather_finite();
      std::shuffle(scratch.finite.begin(), scratch.finite.end(), scratch.star_order);
    }
    star_delaunay_by_insertion();
  }
  plan_unswap(p);
  // The swaps replayed one by one only where something watches each of them
  // (a DAG that keeps this removal, the buckets of a batch) or on request;
  // otherwise their outcome is written at once, with the same journal,
  // changes and slots.
  const bool in_place = (!dag_ || !dag_follows) && options_.removal == RemovalMethod::automatic;
  if (in_place && (!buckets_ || buckets_->empty()))
    rewrite_star(p);
  else
    unswap_star(p);
}

// D_Gamma as the paper computes it: the Delaunay triangulation of Gamma's
// finite vertices (with the frame), in random order, in a small triangulation
// of its own, restricted to Gamma's interior.
void Triangulation::star_delaunay_by_insertion() {
  RemovalScratch& scratch = *removal_scratch_;
  const std::vector<VertexId>& gamma = scratch.gamma;
  if (!scratch.star) {
    Options local_options;
    local_options.locate = LocateMethod::walk;
    local_options.record_changes = false;
    local_options.max_versions = 0;
    local_options.reorganize = false;
    scratch.star = std::make_unique<Triangulation>(local_options);
  } else {
    scratch.star->clear_mesh();
  }
  Triangulation& local = *scratch.star;
  const std::vector<VertexId>& finite = scratch.finite;
  auto& local_of = scratch.local_of;  // (global, local), sorted by global.
  local_of.clear();
  for (VertexId q : finite) local_of.push_back({q, local.insert(points_[q.value()]).vertex});
  std::sort(local_of.begin(), local_of.end());
  auto to_local = [&](VertexId g) {
    if (is_frame(g)) return g;
    return std::lower_bound(local_of.begin(), local_of.end(), std::make_pair(g, VertexId(0)))->second;
  };
  auto& position_of_local = scratch.position_of_local;  // Local finite vertex -> its index in gamma.
  position_of_local.assign(finite.size(), -1);
  for (std::size_t i = 0; i < gamma.size(); ++i)
    if (!is_frame(gamma[i])) position_of_local[to_local(gamma[i]).value()] = static_cast<int>(i);
  auto position = [&](VertexId l) {
    if (!is_frame(l)) return position_of_local[l.value()];
    return static_cast<int>(std::find(gamma.begin(), gamma.end(), l) - gamma.begin());
  };

  // The triangles inside Gamma: a flood fill from Gamma's boundary edges,
  // which D_Gamma contains since each was Delaunay with p present.
  auto& inside = scratch.inside;
  inside.assign(local.triangle_slot_count(), 0);
  auto& boundary = scratch.boundary;  // Local directed edges of Gamma.
  boundary.clear();
  for (std::size_t i = 0; i < gamma.size(); ++i)
    boundary.push_back({to_local(gamma[i]), to_local(gamma[(i + 1) % gamma.size()])});
  std::sort(boundary.begin(), boundary.end());
  auto on_boundary = [&](VertexId a, VertexId b) {
    return std::binary_search(boundary.begin(), boundary.end(), std::make_pair(a, b));
  };
  auto& fill = scratch.fill;
  fill.clear();
  for (const auto& [a, b] : boundary) {
    const auto [t, i] = local.triangle_with_edge(a, b);
    assert(!t.is_none());
    if (!inside[t.value()]) inside[t.value()] = 1, fill.push_back(t);
  }
  auto& cell_of_slot = scratch.cell_of_slot;
  cell_of_slot.assign(local.triangle_slot_count(), -1);
  scratch.cells.clear();
  std::vector<TriangleId>& slots = scratch.fill;  // Grows behind the fill's front: the cells' slots.
  for (std::size_t next = 0; next < slots.size(); ++next) {
    const TriangleId t = slots[next];
    cell_of_slot[t.value()] = static_cast<int>(scratch.cells.size());
    scratch.cells.push_back({{position(local.vertex(t, 0)), position(local.vertex(t, 1)), position(local.vertex(t, 2))},
                             {-1, -1, -1}});
    for (int i = 0; i < 3; ++i) {
      const VertexId a = local.vertex(t, (i + 1) % 3), b = local.vertex(t, (i + 2) % 3);
      if (on_boundary(a, b)) continue;
      const TriangleId u = local.neighbour(t, i);
      if (!inside[u.value()]) inside[u.value()] = 1, slots.push_back(u);
    }
  }
  for (std::size_t c = 0; c < slots.size(); ++c)
    for (int i = 0; i < 3; ++i) {
      const TriangleId u = local.neighbour(slots[c], i);
      if (!u.is_none() && inside[u.value()]) scratch.cells[c].across[i] = cell_of_slot[u.value()];
    }
}

}  // namespace tin
