// Work over a range split into chunks, done on two threads and handed over
// in the range's order: how the mesh writers gather vertices and triangles
// (mesh_export.hpp) whose memory access is random, while the file is
// written in order.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <thread>

namespace tin::cli {

// fill(low, high, buffer) for the chunks [low, high) of [0, count), each at
// most `chunk` long, then take(buffer) for each chunk in order. The even
// chunks are filled on the calling thread and the odd ones on a second
// thread, one chunk ahead: while the caller takes an odd chunk, the next odd
// one is being filled. fill must not throw (it runs on the second thread
// too); take runs on the calling thread only.
template <class Buffer, class Fill, class Take>
void chunks_in_order(std::size_t count, std::size_t chunk, Fill&& fill, Take&& take) {
  chunk = std::max<std::size_t>(chunk, 1);
  const std::size_t chunks = (count + chunk - 1) / chunk;
  const auto fill_chunk = [&](std::size_t c, Buffer& buffer) {
    fill(c * chunk, std::min(count, (c + 1) * chunk), buffer);
  };
  Buffer even;
  std::array<Buffer, 2> odd;
  std::jthread other;
  if (chunks > 1) other = std::jthread([&] { fill_chunk(1, odd[0]); });
  for (std::size_t c = 0; c < chunks; c += 2) {
    fill_chunk(c, even);
    take(even);
    if (c + 1 >= chunks) break;
    other.join();
    Buffer& filled = odd[(c / 2) % 2];
    if (c + 3 < chunks) other = std::jthread([&, c] { fill_chunk(c + 3, odd[(c / 2 + 1) % 2]); });
    take(filled);
  }
}

}  // namespace tin::cli
