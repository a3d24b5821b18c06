#include "canonical_triangles.hpp"

#include <algorithm>
#include <atomic>
#include <thread>
#include <tuple>

#include "chunks_in_order.hpp"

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

CanonicalTriangles::CanonicalTriangles(Triangulation::TriangleSlots&& slots,
                                       std::span<const std::uint32_t> index_of_vertex, std::size_t vertex_count)
    : slots_(std::move(slots)), end_(vertex_count + 1, 0) {
  // The corners as output indices from the least, each thread over half the slots.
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
      ++count;
    }
    finite.fetch_add(count, std::memory_order_relaxed);
  });
  size_ = finite.load();
  // The count and the scatter, each thread over every slot but for the
  // least indices of its own half only. The places of a half are a range of
  // their own, so no increment is shared. Atomic increments (a full fence
  // each on x86) kept the random accesses from overlapping: at 10^7 points
  // the first pass, rotating and counting, took 0.49 s with them against
  // 0.26 s for these two, and the scatter 0.76 s against 0.41-0.55 s.
  // A dead slot's none is above every index, so it falls in neither half.
  const std::uint32_t middle = static_cast<std::uint32_t>(vertex_count / 2);
  // ahead(b, distance) is called for the slots `far` and `near` places
  // ahead of the one visited, when their least index b is of the half: the
  // count fetches b's counter, the scatter b's place, then where it points,
  // so that more of the random accesses are in flight than the processor's
  // window holds. At 10^7 points the scatter took 0.56-0.63 s so, against
  // 0.79-0.90 s (the count 0.16-0.24 s against 0.19-0.21).
  constexpr std::size_t far = 64, near = 32;
  const auto by_least_index = [&](auto&& visit, auto&& ahead) {
    const auto run = [&](std::uint32_t low, std::uint32_t high) {
      const std::size_t count = slots_.size();
      for (std::size_t s = 0; s < count; ++s) {
        if (s + far < count)
          if (const std::uint32_t b = slots_[s + far].vertices[0].value(); b >= low && b < high) ahead(b, far);
        if (s + near < count)
          if (const std::uint32_t b = slots_[s + near].vertices[0].value(); b >= low && b < high) ahead(b, near);
        if (const std::uint32_t a = slots_[s].vertices[0].value(); a >= low && a < high) visit(a, slots_[s]);
      }
    };
    std::jthread other([&] { run(middle, static_cast<std::uint32_t>(vertex_count)); });
    run(0, middle);
  };
  // end_[k + 1] counts least index k, then becomes where k starts; the
  // scatter advances it to where k ends.
  by_least_index([&](std::uint32_t a, const Triangulation::TriangleRecord&) { ++end_[a + 1]; },
                 [&](std::uint32_t b, std::size_t distance) {
                   if (distance == near) __builtin_prefetch(&end_[b + 1], 1);
                 });
  for (std::size_t k = 1; k <= vertex_count; ++k) end_[k] += end_[k - 1];
  // Slot `place`'s neighbours are written by one thread and read by none in
  // this pass (it reads corners only).
  by_least_index(
      [&](std::uint32_t a, const Triangulation::TriangleRecord& slot) {
        auto& into = slots_[end_[a]++].neighbours;
        into[0] = TriangleId(slot.vertices[1].value());
        into[1] = TriangleId(slot.vertices[2].value());
      },
      [&](std::uint32_t b, std::size_t distance) {
        if (distance == far)
          __builtin_prefetch(&end_[b], 1);
        else
          __builtin_prefetch(&slots_[end_[b]].neighbours, 1);
      });
}

void CanonicalTriangles::each_block(const std::function<void(Block)>& take) const {
  // Chunks of least indices read out on two threads (the read of every
  // slot is the write's largest pass), handed over in order in blocks of at
  // most 4096. Each least index's triangles are sorted by their second index
  // as they are read (the third never decides: an edge from the least index
  // is in one triangle): a few, by insertion; the many of a fan's centre, by
  // std::sort (a separate pass over the slots cost 0.2 s at 10^7 points).
  using Triangles = std::vector<std::array<std::uint32_t, 3>>;
  constexpr std::size_t block_size = 4096;
  constexpr std::size_t indices_per_chunk = std::size_t(1) << 14;
  const auto fill = [&](std::size_t low, std::size_t high, Triangles& out) {
    out.clear();
    std::size_t first = low == 0 ? 0 : end_[low - 1];
    out.reserve(end_[high - 1] - first);  // Exactly, where growth would double it (the build's peak at 10^6).
    for (std::size_t k = low; k < high; ++k) {
      const std::size_t start = out.size();
      for (std::size_t i = first; i < end_[k]; ++i) {
        const std::array<std::uint32_t, 3> t = {std::uint32_t(k), slots_[i].neighbours[0].value(),
                                                slots_[i].neighbours[1].value()};
        std::size_t j = out.size();
        out.push_back(t);
        if (end_[k] - first > 32) continue;
        for (; j > start && out[j - 1][1] > t[1]; --j) out[j] = out[j - 1];
        out[j] = t;
      }
      if (end_[k] - first > 32) std::sort(out.begin() + std::ptrdiff_t(start), out.end());
      first = end_[k];
    }
  };
  chunks_in_order<Triangles>(end_.size() - 1, indices_per_chunk, fill, [&](const Triangles& chunk) {
    for (std::size_t i = 0; i < chunk.size(); i += block_size)
      take(Block(chunk.data() + i, std::min(block_size, chunk.size() - i)));
  });
}

}  // namespace tin::cli
