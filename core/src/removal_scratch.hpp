// The buffers of Triangulation::remove(), kept between calls so that a
// deletion allocates nothing once they have grown to the largest star seen.
#pragma once

#include <array>
#include <memory>
#include <utility>
#include <vector>

#include "tin/triangulation.hpp"

namespace tin {

struct Triangulation::RemovalScratch {
  // Gamma: the removed vertex's neighbours counter-clockwise; gamma[i] starts
  // the star triangle fan[i] = (p, gamma[i], gamma[i + 1]).
  std::vector<VertexId> gamma;
  std::vector<TriangleId> fan;

  // D_Gamma, however it was found: triangles of polygon positions (indices
  // into gamma), counter-clockwise, with the triangle across the edge opposite
  // each corner (-1 across an edge of Gamma).
  struct Cell {
    std::array<int, 3> corner;
    std::array<int, 3> across;
  };
  std::vector<Cell> cells;
  std::vector<int> cell_right_of;  // gamma.size()^2: the cell whose boundary runs from position a to b.

  // Ears (star_delaunay_by_ears).
  std::vector<int> polygon;

  // The paper's scratch triangulation (star_delaunay_by_insertion).
  std::unique_ptr<Triangulation> star;
  std::vector<VertexId> finite, global_of;
  std::vector<std::pair<VertexId, VertexId>> local_of, boundary;
  std::vector<char> inside;
  std::vector<TriangleId> fill;
  std::vector<int> cell_of_slot, position_of_local;

  struct Task {
    int cell;   // The D_Gamma triangle right of the edge.
    int edge;   // Its edge shared with the parent (index of the opposite corner).
    bool expanded;
  };
  std::vector<Task> tasks;
};

}  // namespace tin
