#include "canonical_triangles.hpp"

#include <algorithm>
#include <atomic>
#include <thread>
#include <tuple>

namespace tin::cli {

namespace {

// Runs part(begin, end) on [0, count) split in two, the second half on another thread.
template <class Part>
void on_two_threads(std::size_t count, Part&& part) {
  std::jthread other([&] { part(count / 2, count); });
  part(0, count / 2);
}

bool is_finite(const Triangulation::TriangleRecord& r) {
  // Frame vertices and the none of a dead slot are the highest handle values.
  return r.vertices[0].value() < kFirstFrameVertex && r.vertices[1].value() < kFirstFrameVertex &&
         r.vertices[2].value() < kFirstFrameVertex;
}

}  // namespace

CanonicalTriangles::CanonicalTriangles(std::vector<Triangulation::TriangleRecord>&& slots,
                                       std::span<const std::uint32_t> index_of_vertex, std::size_t vertex_count)
    : slots_(std::move(slots)), end_(vertex_count + 1, 0) {
  // The corners as output indices from the least; end_[k + 1] counts least index k.
  std::atomic<std::size_t> finite{0};
  on_two_threads(slots_.size(), [&](std::size_t begin, std::size_t finish) {
    std::size_t count = 0;
    for (std::size_t s = begin; s < finish; ++s) {
      auto& corners = slots_[s].vertices;
      if (!is_finite(slots_[s])) {
        corners[0] = VertexId::none();
        continue;
      }
      std::uint32_t a = index_of_vertex[corners[0].value()];
      std::uint32_t b = index_of_vertex[corners[1].value()];
      std::uint32_t c = index_of_vertex[corners[2].value()];
      if (b < a && b < c)
        std::tie(a, b, c) = std::tuple(b, c, a);
      else if (c < a && c < b)
        std::tie(a, b, c) = std::tuple(c, a, b);
      corners = {VertexId(a), VertexId(b), VertexId(c)};
      std::atomic_ref<std::uint32_t>(end_[a + 1]).fetch_add(1, std::memory_order_relaxed);
      ++count;
    }
    finite.fetch_add(count, std::memory_order_relaxed);
  });
  size_ = finite.load();
  // end_[k] becomes where least index k starts; the second pass advances it to where it ends.
  for (std::size_t k = 1; k <= vertex_count; ++k) end_[k] += end_[k - 1];
  on_two_threads(slots_.size(), [&](std::size_t begin, std::size_t finish) {
    for (std::size_t s = begin; s < finish; ++s) {
      const auto& corners = slots_[s].vertices;
      if (corners[0].is_none()) continue;
      const std::uint32_t place =
          std::atomic_ref<std::uint32_t>(end_[corners[0].value()]).fetch_add(1, std::memory_order_relaxed);
      // Slot `place`'s neighbours are written by no one else and read by no
      // one in this pass (the pass reads corners only).
      slots_[place].neighbours[0] = TriangleId(corners[1].value());
      slots_[place].neighbours[1] = TriangleId(corners[2].value());
    }
  });
  // Each least index's triangles by their second index, by insertion: there are a few.
  on_two_threads(vertex_count, [&](std::size_t begin, std::size_t finish) {
    for (std::size_t k = begin; k < finish; ++k) {
      const std::size_t first = k == 0 ? 0 : end_[k - 1];
      for (std::size_t i = first + 1; i < end_[k]; ++i) {
        const std::array<TriangleId, 3> moving = slots_[i].neighbours;
        std::size_t j = i;
        for (; j > first && slots_[j - 1].neighbours[0] > moving[0]; --j) slots_[j].neighbours = slots_[j - 1].neighbours;
        slots_[j].neighbours = moving;
      }
    }
  });
}

void CanonicalTriangles::each_block(const std::function<void(Block)>& take) const {
  constexpr std::size_t block_size = 4096;
  std::array<std::array<std::uint32_t, 3>, block_size> block;
  std::size_t count = 0;
  std::size_t first = 0;
  for (std::size_t k = 0; k + 1 < end_.size(); ++k) {
    for (std::size_t i = first; i < end_[k]; ++i) {
      block[count++] = {std::uint32_t(k), slots_[i].neighbours[0].value(), slots_[i].neighbours[1].value()};
      if (count == block_size) take(Block(block.data(), count)), count = 0;
    }
    first = end_[k];
  }
  if (count > 0) take(Block(block.data(), count));
}

}  // namespace tin::cli
