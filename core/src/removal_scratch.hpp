// The buffers of Triangulation::remove(), kept between calls so that a
// deletion allocates nothing once they have grown to the largest star seen.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <random>
#include <utility>
#include <vector>

#include "tin/triangulation.hpp"

namespace tin {

// The largest Gamma whose D_Gamma is found by ears (removal_ears.cpp); a
// larger one, rare, is left to the paper's scratch triangulation.
inline constexpr int kMaxEarDegree = 16;
// The largest finite Gamma whose D_Gamma is found by a decision tree
// (removal_trees.cpp): its 132 triangulations, of 56 triangles, fit the
// trees' tables.
inline constexpr int kMaxTreeDegree = 8;

struct RemovalScratch {
  explicit RemovalScratch(std::uint64_t seed) : star_order(static_cast<std::minstd_rand::result_type>(seed)) {}

  // Gamma: the removed vertex's neighbours counter-clockwise; gamma[i] starts
  // the star triangle fan[i] = (p, gamma[i], gamma[i + 1]), whose neighbour
  // across the edge of Gamma is outer[i] (none on the frame's own edges), and
  // fan[i] is that neighbour's neighbour number outer_index[i] (rewrite_star).
  std::vector<VertexId> gamma;
  std::size_t frames = 0;  // How many of Gamma's vertices are the frame's.
  std::vector<TriangleId> fan;
  std::vector<TriangleId> outer;
  std::vector<int> outer_index;
  struct StarStep {
    TriangleId triangle;
    VertexId vertex;
    TriangleId outer;
  };
  std::vector<StarStep> ahead, back;  // gather_star's two halves, put into the above.

  // D_Gamma, however it was found: triangles of polygon positions (indices
  // into gamma), counter-clockwise, with the triangle across the edge opposite
  // each corner (-1 across an edge of Gamma).
  static constexpr std::int8_t kSideUnknown = 2;
  struct Cell {
    std::array<int, 3> corner;
    std::array<int, 3> across;
    // The side of p of the edge opposite each corner, where the ear search
    // proved it on the way (orient(corner[i + 1], corner[i + 2], p) as a
    // Sign's value), else kSideUnknown: plan_unswap's walk tests it then.
    std::array<std::int8_t, 3> side_of_p{kSideUnknown, kSideUnknown, kSideUnknown};
  };
  std::vector<Cell> cells;

  // The paper's scratch triangulation (star_delaunay_by_insertion), and,
  // with the walk, the generator of its insertion orders (remove_vertex).
  std::unique_ptr<Triangulation> star;
  std::minstd_rand star_order;
  std::vector<VertexId> finite, global_of;
  std::vector<std::pair<VertexId, VertexId>> local_of, boundary;
  std::vector<char> inside;
  std::vector<TriangleId> fill;
  std::vector<int> cell_of_slot, position_of_local;

  // UnSwap's plan (plan_unswap): the cells of D_Gamma in the order their
  // swaps undo insertion's, each with the positions (x, y, z) of the swap
  // that turns the star triangles (p, x, y), (p, y, z) into (x, y, z) and
  // (p, x, z); then the final merge, of three star triangles (p, a, b),
  // (p, b, c), (p, c, a) into the root cell, or of four around p on the edge
  // a-b shared by the cells (c, a, b) and (d, b, a).
  struct Swap {
    int cell;
    int x, y, z;
  };
  std::vector<Swap> swaps;
  struct Merge {
    bool on_edge = false;
    int cell = -1, other_cell = -1;  // The root (c, a, b) and, on an edge, (d, b, a).
    int a = -1, b = -1, c = -1, d = -1;
  } merge;

  struct Task {
    int cell;   // The D_Gamma triangle right of the edge.
    int edge;   // Its edge shared with the parent (index of the opposite corner).
    bool expanded;
  };
  std::vector<Task> tasks;

  // Where UnSwap's walk starts: p inside `cell`, whose corner `corner` has
  // the smallest handle; or, on_edge, p on the edge opposite `corner` of
  // `cell`, the cell whose corner after that one has the smaller handle of
  // the edge's two.
  struct UnswapRoot {
    int cell;
    int corner;
    bool on_edge;
  };
  // UnSwap's order from its root, which depends on D_Gamma's cells alone:
  // the swaps (returned: how many) and the merge. `stack` holds twice the
  // cells and four more.
  static std::size_t order_unswaps(const Cell* cells, UnswapRoot root, Task* stack, Swap* swaps, Merge& merge);
  // The direct rewrite's bookkeeping of an order when the flips are made in
  // place (rewrites_in_place()), which depends on the order alone: each
  // cell's slot (the slot of star triangle slot_from[c], or for ~0 and ~1 the
  // first and second slot taken off the free list), the star triangles
  // whose slots are given back (3, or 4 on an edge, in order), each cell's
  // rotation, and the cell whose slot each position's vertex is left
  // pointing at (-1: none). `live` is room for k positions.
  static void place_in_place(const Cell* cells, std::size_t k, const Swap* swaps, std::size_t swap_count,
                             const Merge& merge, int* live, int* slot_from, int* released, int* rotation, int* owner);

  // The same for one triangulation of a small star and every root, worked
  // out once with the functions above (removal_trees.cpp): for a star
  // decided by a tree, plan_unswap() looks its plan up instead of walking
  // the order, and rewrite_star() reads the slots from it.
  struct PlannedUnswap {
    std::int8_t swap_count;
    std::array<std::array<std::int8_t, 4>, kMaxTreeDegree - 3> swaps;  // cell, x, y, z.
    std::array<std::int8_t, 7> merge;                                   // on_edge, cell, other_cell, a, b, c, d.
    std::array<std::int8_t, kMaxTreeDegree - 2> slot_from, rotation;
    std::array<std::int8_t, 4> released;
    std::array<std::int8_t, kMaxTreeDegree> owner;
  };
  // The roots' plans of the tree leaf that gave the cells (none when another
  // way found D_Gamma): the root inside cell c with corner i is 3c + i, on
  // the edge opposite corner i of cell c, 3 (k - 2) + 3c + i.
  const PlannedUnswap* leaf_plans = nullptr;
  static std::size_t plan_index(UnswapRoot root, std::size_t cell_count) {
    return (root.on_edge ? 3 * cell_count : 0) + 3 * static_cast<std::size_t>(root.cell) +
           static_cast<std::size_t>(root.corner);
  }
  // The plans of a quadrilateral's two triangulations (kQuadCells).
  static const PlannedUnswap* quad_plans(int diagonal);
  // The plan that plan_unswap() chose, or none: the order is then in swaps.
  const PlannedUnswap* plan = nullptr;
  std::size_t swap_count() const { return plan ? static_cast<std::size_t>(plan->swap_count) : swaps.size(); }
  Swap swap(std::size_t s) const {
    if (!plan) return swaps[s];
    const auto& planned = plan->swaps[s];
    return {planned[0], planned[1], planned[2], planned[3]};
  }

  // The direct rewrite (rewrite_star): the star triangle at each position as
  // the swaps go, and the slot each cell ends in; with flips in place and no
  // plan, place_in_place()'s bookkeeping.
  std::vector<TriangleId> live_fan;
  std::vector<TriangleId> slot_of_cell;
  std::vector<int> rotation;      // The corner of each cell that its triangle starts with.
  std::vector<int> live, slot_from, released, owner;
};

// A quadrilateral's two triangulations, by the diagonal 0-2 and by 1-3
// (star_delaunay_of_quad): across the edge opposite corner 1 of the first
// cell lies the second.
inline constexpr std::array<std::array<RemovalScratch::Cell, 2>, 2> kQuadCells = {{
    {{{{0, 1, 2}, {-1, 1, -1}}, {{2, 3, 0}, {-1, 0, -1}}}},
    {{{{1, 2, 3}, {-1, 1, -1}}, {{3, 0, 1}, {-1, 0, -1}}}},
}};

}  // namespace tin
