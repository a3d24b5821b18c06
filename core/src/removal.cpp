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
#include <algorithm>
#include <cassert>

#include "frame_predicates.hpp"
#include "history_dag.hpp"
#include "journal.hpp"
#include "point_buckets.hpp"
#include "removal_scratch.hpp"
#include "tin/triangulation.hpp"
#include "walk_starts.hpp"

namespace tin {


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
  if (dag_)
    for (TriangleId t : star) dag_->merge_into(dag_->leaf_of(t), merged);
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
    dag_->merge_into(dag_->leaf_of(star[0]), lower);
    dag_->merge_into(dag_->leaf_of(star[1]), lower);
    dag_->merge_into(dag_->leaf_of(star[2]), upper);
    dag_->merge_into(dag_->leaf_of(star[3]), upper);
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
  begin_update();
  remove_vertex(p);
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
  end_update(1);
  return true;
}

void Triangulation::remove_vertex(VertexId p) {
  if (!removal_scratch_) removal_scratch_ = std::make_unique<RemovalScratch>();
  RemovalScratch& scratch = *removal_scratch_;
  // Gamma and the star triangles, counter-clockwise around p.
  std::vector<VertexId>& gamma = scratch.gamma;
  gamma.clear();
  scratch.fan.clear();
  {
    const TriangleId start = vertex_triangle_[p.value()];
    TriangleId t = start;
    do {
      const int k = index_of_vertex(t, p);
      gamma.push_back(triangles_[t.value()].vertices[(k + 1) % 3]);
      scratch.fan.push_back(t);
      t = triangles_[t.value()].neighbours[(k + 1) % 3];
    } while (t != start);
  }
  if (gamma.size() == 3) {
    merge_triangle(p);
    return;
  }
  // The random order in which the paper's way inserts Gamma's finite
  // vertices. It is drawn whichever way D_Gamma is found, so that the
  // generator's later draws (batch orders) do not depend on that choice.
  scratch.finite.clear();
  for (VertexId q : gamma)
    if (!is_frame(q)) scratch.finite.push_back(q);
  std::shuffle(scratch.finite.begin(), scratch.finite.end(), random_);

  // Ears need the in-circle test with a frame vertex as the fourth point only
  // against a finite circle (where it is always outside), so at most one frame
  // vertex; the DAG keeps the paper's way, which the experiments measure.
  constexpr std::size_t kMaxEarDegree = 10;
  const std::size_t frames = gamma.size() - scratch.finite.size();
  const bool ears = !dag_ && options_.removal == RemovalMethod::automatic && gamma.size() <= kMaxEarDegree &&
                    frames <= 1;
  if (ears && star_delaunay_by_ears())
    ++stats_.ear_removals;
  else
    star_delaunay_by_insertion();
  unswap_star(p);
}

// D_Gamma by cutting ears. An ear (a, b, c) of the remaining polygon, convex
// and with no other remaining vertex in its circle (exact, perturbed), is a
// triangle of D_Gamma: the remaining polygon is always a union of triangles of
// D(P - p), whose restriction to it is the Delaunay triangulation of its
// vertices (unique under the perturbation), and a Delaunay triangle of those
// vertices inside the polygon is one of them. Such an ear always exists while
// four or more vertices remain (a triangulated polygon has two ears), so the
// search ends with D_Gamma; O(k^3) predicates for degree k, allocation-free
// once the buffers have grown. Devillers ("On deletion in Delaunay
// triangulations") orders the ears by a priority to get O(k log k); for the
// small degrees sent here the plain search is cheaper.
bool Triangulation::star_delaunay_by_ears() {
  RemovalScratch& scratch = *removal_scratch_;
  const std::vector<VertexId>& gamma = scratch.gamma;
  const int k = static_cast<int>(gamma.size());
  const FramePredicates predicates(points_);
  auto& polygon = scratch.polygon;
  polygon.resize(gamma.size());
  for (int i = 0; i < k; ++i) polygon[i] = i;
  scratch.cells.clear();
  scratch.cell_right_of.assign(gamma.size() * gamma.size(), -1);
  auto add_cell = [&](int a, int b, int c) {
    const int cell = static_cast<int>(scratch.cells.size());
    scratch.cells.push_back({{a, b, c}, {-1, -1, -1}});
    scratch.cell_right_of[a * k + b] = scratch.cell_right_of[b * k + c] = scratch.cell_right_of[c * k + a] = cell;
  };
  std::size_t start = 0;  // Where the last ear was cut: its neighbours are the new candidates.
  while (polygon.size() > 3) {
    const std::size_t m = polygon.size();
    bool cut = false;
    for (std::size_t step = 0; step < m && !cut; ++step) {
      const std::size_t j = (start + step) % m;
      const int a = polygon[(j + m - 1) % m], b = polygon[j], c = polygon[(j + 1) % m];
      if (predicates.orient(gamma[a], gamma[b], gamma[c]) != Sign::positive) continue;
      bool empty = true;
      for (int d : polygon) {
        // A frame vertex lies in no finite circle, and with at most one frame
        // vertex in Gamma an ear tested against one is finite.
        if (d == a || d == b || d == c || is_frame(gamma[d])) continue;
        if (predicates.in_circle(gamma[a], gamma[b], gamma[c], points_[gamma[d].value()]) == Sign::positive) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      add_cell(a, b, c);
      polygon.erase(polygon.begin() + static_cast<std::ptrdiff_t>(j));
      start = j == 0 ? 0 : j - 1;
      cut = true;
    }
    if (!cut) return false;  // Not reached (see above); the paper's way then decides.
  }
  add_cell(polygon[0], polygon[1], polygon[2]);
  for (auto& cell : scratch.cells)
    for (int i = 0; i < 3; ++i)
      cell.across[i] = scratch.cell_right_of[cell.corner[(i + 2) % 3] * k + cell.corner[(i + 1) % 3]];
  return true;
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

void Triangulation::unswap_star(VertexId p) {
  RemovalScratch& scratch = *removal_scratch_;
  const std::vector<VertexId>& gamma = scratch.gamma;
  const auto& cells = scratch.cells;
  auto corner = [&](int cell, int i) { return gamma[cells[cell].corner[i % 3]]; };
  auto index_across = [&](int cell, int from) {  // The edge of `cell` shared with `from`.
    const auto& across = cells[cell].across;
    return across[0] == from ? 0 : (across[1] == from ? 1 : 2);
  };

  // The triangle of D_Gamma that contains p, or the edge of D_Gamma that p lies on.
  const FramePredicates predicates(points_);
  const Point2& point_p = points_[p.value()];
  int where = -1, edge = -1;
  for (int c = 0; c < static_cast<int>(cells.size()) && where < 0; ++c) {
    int zero = -1;
    bool outside = false;
    for (int i = 0; i < 3 && !outside; ++i) {
      const Sign side = predicates.orient(corner(c, i + 1), corner(c, i + 2), point_p);
      if (side == Sign::negative) outside = true;
      if (side == Sign::zero) zero = i;
    }
    if (!outside) where = c, edge = zero;
  }
  assert(where >= 0);

  // UnSwap(x, z): the D_Gamma triangle right of x->z is (z, x, y); undo its
  // subtree (edges y->z, then x->y), then swap the edge p-y of the star
  // triangles (p, x, y), (p, y, z) back to x-z. Iterative post-order.
  using Task = RemovalScratch::Task;
  auto& tasks = scratch.tasks;
  tasks.clear();
  auto push_subtree = [&](int parent, int i) {
    const int u = cells[parent].across[i];
    if (u >= 0) tasks.push_back({u, index_across(u, parent), false});
  };
  auto run = [&] {
    while (!tasks.empty()) {
      Task task = tasks.back();
      tasks.pop_back();
      if (!task.expanded) {
        task.expanded = true;
        tasks.push_back(task);
        push_subtree(task.cell, (task.edge + 1) % 3);  // Edge x->y (opposite z): second.
        push_subtree(task.cell, (task.edge + 2) % 3);  // Edge y->z (opposite x): first.
        continue;
      }
      // Star triangles (p, x, y) and (p, y, z) become (x, y, z) and (p, x, z);
      // the cell is (y, z, x) counter-clockwise from the shared edge's far corner.
      const int x = cells[task.cell].corner[(task.edge + 2) % 3];
      const TriangleId pxy = scratch.fan[x];
      const int k = index_of_vertex(pxy, p);
      scratch.fan[x] = flip_edge(pxy, (k + 1) % 3)[1];  // Flip the edge p-y, opposite x.
      ++stats_.deletion_swaps;
    }
  };

  if (edge < 0) {
    // Named from its smallest corner, as insertion names it: insertion did
    // SwapTest(ab), (bc), (ca); undo in reverse: ca, bc, ab.
    int first = 0;
    for (int i = 1; i < 3; ++i)
      if (corner(where, i) < corner(where, first)) first = i;
    const int a = first, b = (first + 1) % 3, c = (first + 2) % 3;
    push_subtree(where, c);  // Edge ab, opposite c: undone last.
    push_subtree(where, a);  // Edge bc, opposite a.
    push_subtree(where, b);  // Edge ca, opposite b: undone first.
    run();
    merge_triangle(p);
  } else {
    // p on the D_Gamma edge between (c, a, b) and (d, b, a), named as split_edge names it.
    int t = where, i = edge;
    if (corner(t, i + 2) < corner(t, i + 1)) {
      const int other = cells[t].across[i];
      i = index_across(other, t);
      t = other;
    }
    const int u = cells[t].across[i];
    const int j = index_across(u, t);
    // Insertion tested ad, db, bc, ca in that order; undo ca, bc, db, ad.
    push_subtree(u, (j + 1) % 3);  // Edge a-d of u = (d, b, a), opposite b: last.
    push_subtree(u, (j + 2) % 3);  // Edge d-b, opposite a.
    push_subtree(t, (i + 1) % 3);  // Edge b-c of t = (c, a, b), opposite a.
    push_subtree(t, (i + 2) % 3);  // Edge c-a, opposite b: first.
    run();
    merge_edge(p, corner(t, i + 1), corner(t, i + 2));
  }
}

}  // namespace tin
