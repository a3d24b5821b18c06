// `tin build`'s line numbers for messages (cli/line_numbers.hpp), kept as
// runs of consecutive lines or as given: every point's line must come back
// as the reader gave it.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "line_numbers.hpp"

namespace tin::cli {
namespace {

void expect_kept(const std::vector<std::uint64_t>& lines) {
  std::vector<std::uint64_t> given = lines;
  const LineNumbers kept(std::move(given));
  EXPECT_TRUE(given.empty());  // Taken over: the table's column is gone.
  for (std::size_t i = 0; i < lines.size(); ++i) ASSERT_EQ(kept[i], lines[i]) << i;
}

TEST(LineNumbers, OneRunAfterAHeader) {
  std::vector<std::uint64_t> lines;
  for (std::uint64_t line = 3; line < 10003; ++line) lines.push_back(line);
  expect_kept(lines);
  expect_kept({});
  expect_kept({7});
}

TEST(LineNumbers, FilesMergedAndCommentsBetweenPoints) {
  std::mt19937_64 random(11);
  std::vector<std::uint64_t> lines;
  for (int file = 0; file < 5; ++file) {
    std::uint64_t line = 1 + random() % 3;  // Each file starts again near line 1.
    for (int k = 0; k < 4000; ++k) {
      lines.push_back(line);
      line += random() % 50 == 0 ? 2 + random() % 5 : 1;  // Now and then a comment or a blank line.
    }
  }
  expect_kept(lines);
}

TEST(LineNumbers, AsGivenWhenRunsWouldCostMore) {
  std::vector<std::uint64_t> lines;
  for (std::uint64_t line = 1; line < 20000; line += 2) lines.push_back(line);  // A comment after every point.
  expect_kept(lines);
}

}  // namespace
}  // namespace tin::cli
