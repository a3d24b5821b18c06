// Each point's source line, for messages, kept as runs of consecutive lines
// where that is smaller. A text file of one point per line is one run after
// its header (a raster's cells and a binary file's records are one run), so
// `tin build` holds a few bytes through the triangulation instead of 8 per
// point: 76 MiB at 10^7 points, a tenth of its peak.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace tin::cli {

class LineNumbers {
 public:
  LineNumbers() = default;
  // Takes io::PointTable::source_line over.
  explicit LineNumbers(std::vector<std::uint64_t>&& lines) {
    std::size_t runs = 0;
    for (std::size_t i = 0; i < lines.size(); ++i) runs += i == 0 || lines[i] != lines[i - 1] + 1;
    // A run takes two words, a line one: runs pay when they are few.
    if (runs > lines.size() / 4) {
      lines_ = std::move(lines);
      return;
    }
    runs_.reserve(runs);
    for (std::size_t i = 0; i < lines.size(); ++i)
      if (i == 0 || lines[i] != lines[i - 1] + 1) runs_.push_back({i, lines[i]});
    std::vector<std::uint64_t>().swap(lines);
  }

  std::uint64_t operator[](std::size_t point) const {
    if (!lines_.empty()) return lines_[point];
    const auto after = std::upper_bound(runs_.begin(), runs_.end(), point,
                                        [](std::size_t p, const Run& run) { return p < run.first_point; });
    const Run& run = *(after - 1);
    return run.first_line + (point - run.first_point);
  }

 private:
  struct Run {
    std::size_t first_point;
    std::uint64_t first_line;
  };
  std::vector<Run> runs_;             // Used when lines_ is empty.
  std::vector<std::uint64_t> lines_;  // As given, when runs would not be smaller.
};

}  // namespace tin::cli
