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

struct Triangulation::RemovalScratch {
  explicit RemovalScratch(std::uint64_t seed) : star_order(static_cast<std::minstd_rand::result_type>(seed)) {}

  // Gamma: the removed vertex's neighbours counter-clockwise; gamma[i] starts
  // the star triangle fan[i] = (p, gamma[i], gamma[i + 1]), whose neighbour
  // across the edge of Gamma is outer[i] (none on the frame's own edges), and
  // fan[i] is that neighbour's neighbour number outer_index[i] (rewrite_star).
  std::vector<VertexId> gamma;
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

  // The direct rewrite (rewrite_star): the star triangle at each position as
  // the swaps go, and the slot each cell ends in.
  std::vector<TriangleId> live_fan;
  std::vector<TriangleId> slot_of_cell;
  std::vector<int> rotation;      // The corner of each cell that its triangle starts with.
};

}  // namespace tin
