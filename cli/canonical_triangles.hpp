// The canonical order of a TIN's triangles in a mesh file (mesh_export.hpp):
// each triangle counter-clockwise from its least output index, the triangles
// sorted by that index, then by the next.
#pragma once

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <span>
#include <thread>
#include <vector>

#include "tin/triangulation.hpp"

namespace tin::cli {

// take(a, b, c) for the finite triangles in output indices, in the
// canonical order (see mesh_export.hpp). The least indices are taken in
// ranges of at most 2^21 (a few ranges at 10^7 points): per range, a count
// and a scatter over the slots bucket its triangles by their least index,
// each bucket (two triangles on average) is sorted by the next index, and
// the range is handed over. The range keeps the buckets' random access
// within a few megabytes, and its buffers (4 bytes per index of the range,
// 8 per triangle) are reused by the next range instead of growing with n;
// each range costs one more scan of the slots, which is sequential.
//
// Two threads share each pass, the slots or buckets split between them,
// counting and claiming places by atomic increments. The order places are
// claimed in varies; the sort within each bucket makes the result the same.
// `range` bounds the ranges (2^21; smaller in the tests, to cross range boundaries).
template <class Take>
void each_canonical_triangle(const Triangulation& tin, std::span<const std::uint32_t> index_of_vertex,
                             std::size_t vertex_count, Take&& take, std::size_t range = std::size_t(1) << 21) {
  const std::size_t slots = tin.triangle_slot_count();
  // take(first, second, third) for the triangles whose least index lies in [low, high).
  const auto each_rotated = [&](std::size_t begin, std::size_t end, std::uint32_t low, std::uint32_t high,
                                auto&& take_one) {
    for (std::size_t slot = begin; slot < end; ++slot) {
      const TriangleId t(static_cast<std::uint32_t>(slot));
      if (!tin.is_finite(t)) continue;
      const std::uint32_t a = index_of_vertex[tin.vertex(t, 0).value()];
      const std::uint32_t b = index_of_vertex[tin.vertex(t, 1).value()];
      const std::uint32_t c = index_of_vertex[tin.vertex(t, 2).value()];
      const std::uint32_t least = std::min({a, b, c});
      if (least < low || least >= high) continue;
      if (a == least)
        take_one(a, b, c);
      else if (b == least)
        take_one(b, c, a);
      else
        take_one(c, a, b);
    }
  };
  // Runs part(begin, end) on [0, count) split in two, the second half on another thread.
  const auto on_two_threads = [](std::size_t count, auto&& part) {
    std::jthread other([&] { part(count / 2, count); });
    part(0, count / 2);
  };
  range = std::min(range, std::max<std::size_t>(vertex_count, 1));
  std::vector<std::uint32_t> end(range + 1);  // Per bucket of the range: where it ends in rest.
  std::vector<std::array<std::uint32_t, 2>> rest;  // Per triangle of the range: its other two indices.
  for (std::size_t low = 0; low < vertex_count; low += range) {
    const std::uint32_t low32 = static_cast<std::uint32_t>(low);
    const std::uint32_t high32 = static_cast<std::uint32_t>(std::min(vertex_count, low + range));
    const std::size_t buckets = high32 - low32;
    std::fill(end.begin(), end.end(), 0u);
    // end[k + 1] counts bucket k, then the prefix sums make end[k] its start;
    // the scatter advances each start to its bucket's end.
    on_two_threads(slots, [&](std::size_t begin, std::size_t finish) {
      each_rotated(begin, finish, low32, high32, [&](std::uint32_t first, std::uint32_t, std::uint32_t) {
        std::atomic_ref<std::uint32_t>(end[first - low32 + 1]).fetch_add(1, std::memory_order_relaxed);
      });
    });
    for (std::size_t k = 1; k <= buckets; ++k) end[k] += end[k - 1];
    rest.resize(end[buckets]);
    on_two_threads(slots, [&](std::size_t begin, std::size_t finish) {
      each_rotated(begin, finish, low32, high32, [&](std::uint32_t first, std::uint32_t second, std::uint32_t third) {
        const std::uint32_t at =
            std::atomic_ref<std::uint32_t>(end[first - low32]).fetch_add(1, std::memory_order_relaxed);
        rest[at] = {second, third};
      });
    });
    // end[k] is now where bucket k ends, the next one's start.
    on_two_threads(buckets, [&](std::size_t begin, std::size_t finish) {
      for (std::size_t k = begin; k < finish; ++k)
        std::sort(rest.begin() + (k == 0 ? 0 : end[k - 1]), rest.begin() + end[k]);
    });
    std::uint32_t begin = 0;
    for (std::size_t k = 0; k < buckets; ++k) {
      for (std::uint32_t i = begin; i < end[k]; ++i) take(low32 + std::uint32_t(k), rest[i][0], rest[i][1]);
      begin = end[k];
    }
  }
}

}  // namespace tin::cli
