// UnSwap (Kao-Mount-Saalfeld, Section 3): from D_Gamma, the Delaunay
// triangulation of the removed vertex's star polygon, the edge swaps at p in
// exactly the reverse order in which inserting p into D(P - p) would make
// them (a post-order walk of D_Gamma's dual tree from the triangle that
// contains p), then the inverse of augmentation: the last three triangles at
// p merge into one (four into two when p lies on an edge of D_Gamma, the
// inverse of an edge split).
//
// plan_unswap() finds that order once (order_unswaps()); for a D_Gamma that a
// decision tree or a quadrilateral's one test chose, the order and the
// direct rewrite's bookkeeping (place_in_place()) were worked out for every
// place of p when the tree was built (removal_trees.cpp), and are looked up.
// unswap_star() then performs it flip by flip, which the history DAG needs
// (every swap becomes DAG nodes).
// rewrite_star() writes its outcome directly: each cell of D_Gamma once into
// the slot the flips would have left it in, each outer neighbour relinked
// once, the same journal entries (undo replays them as flips) and the same
// destroyed and created triangles, without the k - 3 intermediate pairs of
// triangles that the flips make and unmake.
#include <array>
#include <cassert>

#include "frame_predicates.hpp"
#include "journal.hpp"
#include "removal_scratch.hpp"
#include "slot_events.hpp"
#include "tin/triangulation.hpp"

namespace tin {

void Triangulation::plan_unswap(VertexId p) {
  RemovalScratch& scratch = *removal_scratch_;
  const std::vector<VertexId>& gamma = scratch.gamma;
  const auto& cells = scratch.cells;
  auto corner = [&](int cell, int i) { return gamma[cells[cell].corner[i % 3]]; };
  auto index_across = [&](int cell, int from) {  // The edge of `cell` shared with `from`.
    const auto& across = cells[cell].across;
    return across[0] == from ? 0 : (across[1] == from ? 1 : 2);
  };

  // The triangle of D_Gamma that contains p, or the edge of D_Gamma that p
  // lies on: a walk along the dual tree, crossing a diagonal when p lies
  // strictly beyond it. p lies strictly inside every edge of Gamma (the star
  // triangles turn left), so only diagonals are tested, and the walk never
  // crosses back the diagonal it came through: a path in a tree, at most
  // k - 3 steps.
  const FramePredicates predicates(points_);
  const Point2& point_p = points_[p.value()];
  int where = 0, edge = -1, came_from = -1;
  for (;;) {
    int next = -1;
    edge = -1;
    for (int i = 0; i < 3 && next < 0; ++i) {
      const int u = cells[where].across[i];
      if (u < 0 || u == came_from) continue;
      // The ear search may have proved the side, from either cell.
      std::int8_t known = cells[where].side_of_p[i];
      if (known == RemovalScratch::kSideUnknown) {
        known = cells[u].side_of_p[index_across(u, where)];
        if (known != RemovalScratch::kSideUnknown) known = static_cast<std::int8_t>(-known);
      }
      const Sign side = known != RemovalScratch::kSideUnknown
                            ? static_cast<Sign>(known)
                            : predicates.orient(corner(where, i + 1), corner(where, i + 2), point_p);
      if (side == Sign::negative) next = u;
      if (side == Sign::zero) edge = i;
    }
    if (next < 0) break;
    came_from = where;
    where = next;
  }

  // UnSwap's root, named as insertion names the triangle or edge it split.
  RemovalScratch::UnswapRoot root;
  if (edge < 0) {
    // Named from its smallest corner, as insertion names it.
    int first = 0;
    for (int i = 1; i < 3; ++i)
      if (corner(where, i) < corner(where, first)) first = i;
    root = {where, first, false};
  } else {
    // p on the D_Gamma edge between (c, a, b) and (d, b, a), named as split_edge names it.
    int t = where, i = edge;
    if (corner(t, i + 2) < corner(t, i + 1)) {
      const int other = cells[t].across[i];
      i = index_across(other, t);
      t = other;
    }
    root = {t, i, true};
  }

  if (scratch.leaf_plans) {
    // A tree's leaf: the order and the in-place bookkeeping were worked out
    // for every root when the tree was built.
    scratch.plan = &scratch.leaf_plans[RemovalScratch::plan_index(root, cells.size())];
    const auto& m = scratch.plan->merge;
    scratch.merge = {m[0] != 0, m[1], m[2], m[3], m[4], m[5], m[6]};
    return;
  }
  // The stack holds each cell at most twice (waiting, then expanded), and
  // each cell but the root makes at most one swap: both are sized once and
  // written by index.
  scratch.plan = nullptr;
  auto& swaps = scratch.swaps;
  scratch.tasks.resize(2 * cells.size() + 4);
  swaps.resize(cells.size());
  swaps.resize(RemovalScratch::order_unswaps(cells.data(), root, scratch.tasks.data(), swaps.data(), scratch.merge));
}

std::size_t RemovalScratch::order_unswaps(const Cell* cells, UnswapRoot root, Task* stack, Swap* swaps, Merge& merge) {
  auto index_across = [&](int cell, int from) {  // The edge of `cell` shared with `from`.
    const auto& across = cells[cell].across;
    return across[0] == from ? 0 : (across[1] == from ? 1 : 2);
  };
  // UnSwap(x, z): the D_Gamma triangle right of x->z is (z, x, y); undo its
  // subtree (edges y->z, then x->y), then swap the edge p-y of the star
  // triangles (p, x, y), (p, y, z) back to x-z. Iterative post-order.
  int top = 0;
  std::size_t swap_count = 0;
  auto push_subtree = [&](int parent, int i) {
    const int u = cells[parent].across[i];
    if (u >= 0) stack[top++] = {u, index_across(u, parent), false};
  };
  auto run = [&] {
    while (top > 0) {
      Task task = stack[--top];
      const int next = task.edge == 2 ? 0 : task.edge + 1, after_next = next == 2 ? 0 : next + 1;
      if (!task.expanded) {
        task.expanded = true;
        stack[top++] = task;
        push_subtree(task.cell, next);        // Edge x->y (opposite z): second.
        push_subtree(task.cell, after_next);  // Edge y->z (opposite x): first.
        continue;
      }
      // The cell is (y, z, x) counter-clockwise from the shared edge's far corner.
      const auto& c = cells[task.cell].corner;
      swaps[swap_count++] = {task.cell, c[after_next], c[task.edge], c[next]};
    }
  };

  if (!root.on_edge) {
    // Insertion did SwapTest(ab), (bc), (ca); undo in reverse: ca, bc, ab.
    const int where = root.cell;
    const int a = root.corner, b = (a + 1) % 3, c = (a + 2) % 3;
    push_subtree(where, c);  // Edge ab, opposite c: undone last.
    push_subtree(where, a);  // Edge bc, opposite a.
    push_subtree(where, b);  // Edge ca, opposite b: undone first.
    run();
    const auto& corners = cells[where].corner;
    merge = {false, where, -1, corners[a], corners[b], corners[c], -1};
  } else {
    // p on the edge a-b between t = (c, a, b) and u = (d, b, a).
    const int t = root.cell, i = root.corner;
    const int u = cells[t].across[i];
    const int j = index_across(u, t);
    // Insertion tested ad, db, bc, ca in that order; undo ca, bc, db, ad.
    push_subtree(u, (j + 1) % 3);  // Edge a-d of u = (d, b, a), opposite b: last.
    push_subtree(u, (j + 2) % 3);  // Edge d-b, opposite a.
    push_subtree(t, (i + 1) % 3);  // Edge b-c of t = (c, a, b), opposite a.
    push_subtree(t, (i + 2) % 3);  // Edge c-a, opposite b: first.
    run();
    merge = {true, t, u, cells[t].corner[(i + 1) % 3], cells[t].corner[(i + 2) % 3], cells[t].corner[i],
             cells[u].corner[j]};
  }
  return swap_count;
}

void RemovalScratch::place_in_place(const Cell* cells, std::size_t k, const Swap* swaps, std::size_t swap_count,
                                    const Merge& merge, int* live, int* slot_from, int* released, int* rotation,
                                    int* owner) {
  auto rotation_of = [&](int cell, int position) {
    const auto& c = cells[cell].corner;
    return c[0] == position ? 0 : (c[1] == position ? 1 : 2);
  };
  for (std::size_t i = 0; i < k; ++i) live[i] = static_cast<int>(i), owner[i] = -1;
  for (std::size_t s = 0; s < swap_count; ++s) {
    // flip_edge(pxy) in place makes (x, y, z) in pxy's slot, (x, z, p) in
    // pyz's, and points x, y and z at the first; x and z lie on the edge
    // shared with the parent cell, whose own swap or merge comes later and
    // points them at the parent, so only y's is the last word.
    const Swap& swap = swaps[s];
    slot_from[swap.cell] = live[swap.x];
    rotation[swap.cell] = rotation_of(swap.cell, swap.x);
    live[swap.x] = live[swap.y];
    owner[swap.y] = swap.cell;
  }
  if (!merge.on_edge) {
    // merge_triangle: (a, b, c) from (p, a, b), (p, b, c), (p, c, a).
    slot_from[merge.cell] = ~0;
    rotation[merge.cell] = rotation_of(merge.cell, merge.a);
    released[0] = live[merge.a], released[1] = live[merge.b], released[2] = live[merge.c];
    owner[merge.a] = owner[merge.b] = owner[merge.c] = merge.cell;
  } else {
    // merge_edge: (c, a, b) and (d, b, a) from (p, a, d), (p, d, b), (p, b, c), (p, c, a).
    slot_from[merge.cell] = ~0;
    slot_from[merge.other_cell] = ~1;
    rotation[merge.cell] = rotation_of(merge.cell, merge.c);
    rotation[merge.other_cell] = rotation_of(merge.other_cell, merge.d);
    released[0] = live[merge.a], released[1] = live[merge.d], released[2] = live[merge.b], released[3] = live[merge.c];
    owner[merge.c] = owner[merge.a] = owner[merge.b] = merge.cell;
    owner[merge.d] = merge.other_cell;
  }
}

void Triangulation::unswap_star(VertexId p) {
  RemovalScratch& scratch = *removal_scratch_;
  for (std::size_t s = 0; s < scratch.swap_count(); ++s) {
    // Star triangles (p, x, y) and (p, y, z) become (x, y, z) and (p, x, z).
    const RemovalScratch::Swap swap = scratch.swap(s);
    const TriangleId pxy = scratch.fan[swap.x];
    const int k = index_of_vertex(pxy, p);
    scratch.fan[swap.x] = flip_edge(pxy, (k + 1) % 3)[1];  // Flip the edge p-y, opposite x.
    ++stats_.deletion_swaps;
  }
  const RemovalScratch::Merge& merge = scratch.merge;
  if (merge.on_edge)
    merge_edge(p, scratch.gamma[merge.a], scratch.gamma[merge.b]);
  else
    merge_triangle(p);
}

// The flips and the merge of the plan, as unswap_star() would make them, in
// one pass. The slots follow the free list exactly as make_triangle() and
// release_triangle() would move it (a flip rewrites the two star triangles
// it replaces in place, or with the history DAG or buckets takes two slots
// and gives those two back; a merge takes one or two and gives back the
// last three or four), so the triangle arrays, the free list and the
// vertices' triangles come out identical and later updates cannot tell the
// two apart; only the k - 3 intermediate triangles are never written.
void Triangulation::rewrite_star(VertexId p) {
  RemovalScratch& scratch = *removal_scratch_;
  const std::vector<VertexId>& gamma = scratch.gamma;
  const auto& cells = scratch.cells;
  const int k = static_cast<int>(gamma.size());
  auto take_slot = [&]() {
    if (!free_triangles_.empty()) {
      const TriangleId t = free_triangles_.back();
      free_triangles_.pop_back();
      return t;
    }
    const TriangleId t(static_cast<std::uint32_t>(triangles_.size()));
    triangles_.push_back({{VertexId::none(), VertexId::none(), VertexId::none()},
                          {TriangleId::none(), TriangleId::none(), TriangleId::none()}});
    return t;
  };
  auto own = [&](int position, TriangleId t) {
    if (!is_frame(gamma[position])) vertex_triangle_[gamma[position].value()] = t;
  };

  // Which neighbour of each outer triangle is the star's, read before any
  // slot is rewritten (an outer triangle may border two star triangles); the
  // records were prefetched with the star, and D_Gamma was found meanwhile.
  // A star of at most kMaxEarDegree triangles (nearly every one) keeps these
  // two on the stack: the vectors' resize and fill were calls each removal.
  constexpr std::size_t kOnStack = kMaxEarDegree;
  std::array<int, kOnStack> outer_index_here;
  std::array<TriangleId, kOnStack> slot_of_cell_here;  // Each none to begin with.
  int* const outer_index = gamma.size() <= kOnStack ? outer_index_here.data()
                                                    : (scratch.outer_index.resize(gamma.size()), scratch.outer_index.data());
  TriangleId* const slot_of_cell =
      cells.size() <= kOnStack ? slot_of_cell_here.data()
                               : (scratch.slot_of_cell.assign(cells.size(), TriangleId::none()), scratch.slot_of_cell.data());
  for (int i = 0; i < k; ++i)
    outer_index[i] = scratch.outer[i].is_none() ? -1 : index_of_neighbour(scratch.outer[i], scratch.fan[i]);

  // The triangles that die: every star triangle. Their records are read no
  // more (gather_star kept what is needed); the slots given back are marked
  // dead, and the cells overwrite the others.
  if (options_.record_changes)
    for (int i = 0; i < k; ++i)
      if (!is_frame(gamma[i]) && !is_frame(gamma[(i + 1) % k])) slot_events_->killed(scratch.fan[i]);

  const RemovalScratch::Merge& merge = scratch.merge;
  const std::size_t swap_count = scratch.swap_count();
  if (journal_->recording()) {
    for (std::size_t s = 0; s < swap_count; ++s) {
      const RemovalScratch::Swap swap = scratch.swap(s);
      journal_->record({Change::Kind::flip, {gamma[swap.y], p, gamma[swap.x], gamma[swap.z]}});
    }
    if (merge.on_edge)
      journal_->record({Change::Kind::merge_edge, {p, gamma[merge.a], gamma[merge.b], VertexId::none()}});
    else
      journal_->record({Change::Kind::merge_triangle, {p, gamma[merge.a], gamma[merge.b], gamma[merge.c]}});
  }
  stats_.deletion_swaps += swap_count;
  vertex_triangle_[p.value()] = TriangleId::none();
  --live_vertex_count_;

  // Write each cell once, with its neighbours: another cell's slot across a
  // diagonal, the star's outer neighbour across an edge of Gamma, which is
  // pointed back at the cell. rotation[c] is the corner of cell c that its
  // triangle starts with (the flip's x, or the merge's first).
  auto write_cells = [&](const auto* rotation) {
    const int cell_total = static_cast<int>(cells.size());
    for (int c = 0; c < cell_total; ++c) {
      const TriangleId slot = slot_of_cell[c];
      assert(!slot.is_none());  // The plan names every cell once: a swap's or the merge's.
      TriangleRecord& record = triangles_[slot.value()];
      const auto& cell = cells[c];
      for (int i = 0, from = rotation[c]; i < 3; ++i, from = from == 2 ? 0 : from + 1) {
        record.vertices[i] = gamma[cell.corner[from]];
        const int u = cell.across[from];
        if (u >= 0) {
          record.neighbours[i] = slot_of_cell[u];
        } else {
          const int edge = cell.corner[from == 2 ? 0 : from + 1];  // Gamma's edge from this position to the next.
          const TriangleId outside = scratch.outer[edge];
          record.neighbours[i] = outside;
          if (!outside.is_none()) triangles_[outside.value()].neighbours[outer_index[edge]] = slot;
        }
      }
    }
  };

  if (rewrites_in_place()) {
    // Each flip_edge(pxy) rewrites the slots of pxy and pyz; the merge takes
    // one slot off the free list (two on an edge) and gives back the star
    // triangles left: place_in_place() says which slot each cell ends in,
    // and the plan of a tree's leaf has said it already.
    auto place = [&](const auto* slot_from, const auto* released, const auto* owner, const auto* rotation) {
      const TriangleId taken[2] = {take_slot(), merge.on_edge ? take_slot() : TriangleId::none()};
      for (std::size_t c = 0; c < cells.size(); ++c) {
        const int from = slot_from[c];
        slot_of_cell[c] = from >= 0 ? scratch.fan[from] : taken[~from];
      }
      // The slots given back, marked dead, then onto the free list at once
      // (its range insert, out of line, was a thirtieth of a removal).
      const int given = merge.on_edge ? 4 : 3;
      const std::size_t listed = free_triangles_.size();
      free_triangles_.resize(listed + static_cast<std::size_t>(given));
      TriangleId* const given_back = free_triangles_.data() + listed;
      for (int r = 0; r < given; ++r) {
        given_back[r] = scratch.fan[released[r]];
        triangles_[given_back[r].value()].vertices[0] = VertexId::none();
      }
      for (int i = 0; i < k; ++i)
        if (owner[i] >= 0) own(i, slot_of_cell[owner[i]]);
      last_triangle_ = taken[merge.on_edge ? 1 : 0];
      write_cells(rotation);
    };
    if (const RemovalScratch::PlannedUnswap* plan = scratch.plan) {
      place(plan->slot_from.data(), plan->released.data(), plan->owner.data(), plan->rotation.data());
    } else {
      scratch.live.resize(gamma.size());
      scratch.slot_from.resize(cells.size());
      scratch.rotation.resize(cells.size());
      scratch.released.resize(4);
      scratch.owner.resize(gamma.size());
      RemovalScratch::place_in_place(cells.data(), gamma.size(), scratch.swaps.data(), swap_count, merge,
                                     scratch.live.data(), scratch.slot_from.data(), scratch.released.data(),
                                     scratch.rotation.data(), scratch.owner.data());
      place(scratch.slot_from.data(), scratch.released.data(), scratch.owner.data(), scratch.rotation.data());
    }
  } else {
    // With the history DAG (a removal it does not follow) each flip takes
    // two slots off the free list and gives back those of pxy and pyz.
    for (int i = 0; i < k; ++i) triangles_[scratch.fan[i].value()].vertices[0] = VertexId::none();
    auto& live_fan = scratch.live_fan;
    live_fan.assign(scratch.fan.begin(), scratch.fan.end());
    auto& rotation = scratch.rotation;
    rotation.resize(cells.size());
    auto rotation_of = [&](int cell, int position) {
      const auto& c = cells[cell].corner;
      return c[0] == position ? 0 : (c[1] == position ? 1 : 2);
    };
    for (std::size_t s = 0; s < swap_count; ++s) {
      // flip_edge(pxy) makes (x, y, z) then (x, z, p) off the free list.
      const RemovalScratch::Swap swap = scratch.swap(s);
      const TriangleId cell_slot = take_slot(), star_slot = take_slot();
      free_triangles_.push_back(live_fan[swap.x]);
      free_triangles_.push_back(live_fan[swap.y]);
      slot_of_cell[swap.cell] = cell_slot;
      rotation[swap.cell] = rotation_of(swap.cell, swap.x);
      live_fan[swap.x] = star_slot;
      // flip_edge() points x, y and z at the cell; x and z lie on the edge
      // shared with the parent cell, whose own swap or merge comes later and
      // points them at the parent, so only y's is the last word.
      own(swap.y, cell_slot);
    }
    if (!merge.on_edge) {
      // merge_triangle: (a, b, c) from (p, a, b), (p, b, c), (p, c, a).
      const TriangleId merged = take_slot();
      slot_of_cell[merge.cell] = merged;
      rotation[merge.cell] = rotation_of(merge.cell, merge.a);
      free_triangles_.insert(free_triangles_.end(), {live_fan[merge.a], live_fan[merge.b], live_fan[merge.c]});
      for (int position : {merge.a, merge.b, merge.c}) own(position, merged);
      last_triangle_ = merged;
    } else {
      // merge_edge: (c, a, b) and (d, b, a) from (p, a, d), (p, d, b), (p, b, c), (p, c, a).
      const TriangleId upper = take_slot(), lower = take_slot();
      slot_of_cell[merge.cell] = upper;
      slot_of_cell[merge.other_cell] = lower;
      rotation[merge.cell] = rotation_of(merge.cell, merge.c);
      rotation[merge.other_cell] = rotation_of(merge.other_cell, merge.d);
      free_triangles_.insert(free_triangles_.end(),
                             {live_fan[merge.a], live_fan[merge.d], live_fan[merge.b], live_fan[merge.c]});
      for (int position : {merge.c, merge.a, merge.b}) own(position, upper);
      own(merge.d, lower);
      last_triangle_ = lower;
    }
    write_cells(rotation.data());
  }

  // What a slot watch (set_slot_watch) is told: every slot this wrote, as
  // make_triangle(), release_triangle() and relink() tell it.
  if (watch_slots_) {
    written_slots_.insert(written_slots_.end(), scratch.fan.begin(), scratch.fan.end());
    written_slots_.insert(written_slots_.end(), slot_of_cell, slot_of_cell + cells.size());
    for (const TriangleId outside : scratch.outer)
      if (!outside.is_none()) written_slots_.push_back(outside);
  }

  // What make_triangle() counts and records, for the triangles that live on.
  const std::size_t made = cells.size();
  stats_.triangles_created += made;
  changes_in_update_ += made;
  if (options_.record_changes)
    for (std::size_t c = 0; c < cells.size(); ++c) slot_events_->made(slot_of_cell[c]);
}

}  // namespace tin
