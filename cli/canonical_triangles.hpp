// The canonical order of a TIN's triangles in a mesh file (mesh_export.hpp):
// each triangle counter-clockwise from its least output index, the triangles
// sorted by that index, then by the next.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "tin/triangulation.hpp"

namespace tin::cli {

// The finite triangles of a triangulation's slots in output indices, sorted
// into the canonical order where the slots lie.
//
// Passes over the slots, each shared by two threads: the first rewrites
// each finite slot's corners as output indices from the least one (each
// thread over half the slots); the next two count the triangles per least
// index, then move each triangle's other two indices into the neighbour
// fields of the slot at its place in that count order (each thread over
// every slot, for the least indices of its half; the neighbour fields are
// free once the slots are taken over, and there are at least as many slots
// as finite triangles). As they are read out (each_block()), each least
// index's few triangles (two on average) are sorted by the next
// index, which tells them apart: only one has the directed edge from the
// least corner to it. Beside the slots this holds 4 bytes per output index.
// The random reads of the output indices are independent of each other, so
// they overlap in memory; bucketing without room for the whole list would
// repeat them for every range of least indices.
class CanonicalTriangles {
 public:
  using Block = std::span<const std::array<std::uint32_t, 3>>;

  // Takes the triangle slots over (Triangulation::into_arrays).
  // index_of_vertex gives each live vertex slot's output index, all below
  // vertex_count.
  CanonicalTriangles(Triangulation::TriangleSlots&& slots,
                     std::span<const std::uint32_t> index_of_vertex, std::size_t vertex_count);

  std::size_t size() const { return size_; }
  // take(block) for blocks of up to 4096 triangles {a, b, c}, in order.
  void each_block(const std::function<void(Block)>& take) const;

 private:
  Triangulation::TriangleSlots slots_;  // Triangle k's second and third indices in slot k's neighbours.
  std::vector<std::uint32_t> end_;  // Per least index: where its triangles end (they start where the previous end).
  std::size_t size_ = 0;
};

}  // namespace tin::cli
