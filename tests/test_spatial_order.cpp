// The insertion orders of core/src/spatial_order.hpp: the Hilbert curve's
// index against the textbook's, and BRIO's rounds (eight times larger each,
// each sorted along the curve).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <utility>
#include <vector>

#include "spatial_order.hpp"

namespace tin {
namespace {

// The textbook conversion of a cell to its distance along the curve (as in
// Hamilton's and Wikipedia's xy2d): a level at a time, the quadrant's digit,
// then the remaining bits turned into the quadrant's own frame.
std::uint32_t textbook_distance(std::uint32_t x, std::uint32_t y) {
  const std::uint32_t side = 1u << kHilbertOrder;
  std::uint32_t d = 0;
  for (std::uint32_t s = side / 2; s > 0; s /= 2) {
    const std::uint32_t rx = (x & s) ? 1 : 0, ry = (y & s) ? 1 : 0;
    d += s * s * ((3 * rx) ^ ry);
    if (ry == 0) {
      if (rx == 1) x = side - 1 - x, y = side - 1 - y;
      std::swap(x, y);
    }
  }
  return d;
}

TEST(HilbertDistance, IsTheTextbookCurve) {
  // A corner block whole, then random cells over the whole square.
  for (std::uint32_t x = 0; x < 512; ++x)
    for (std::uint32_t y = 0; y < 512; ++y) ASSERT_EQ(hilbert_distance(x, y), textbook_distance(x, y)) << x << " " << y;
  std::mt19937_64 random(11);
  const std::uint32_t mask = (1u << kHilbertOrder) - 1;
  for (int k = 0; k < 1000000; ++k) {
    const std::uint32_t x = static_cast<std::uint32_t>(random()) & mask, y = static_cast<std::uint32_t>(random()) & mask;
    ASSERT_EQ(hilbert_distance(x, y), textbook_distance(x, y)) << x << " " << y;
  }
}

TEST(HilbertDistance, StepsToANeighbourCell) {
  // Along the curve each cell is next to the one before: on a 256 x 256
  // corner, which the curve fills before leaving it, the cells in order of
  // distance move by one in x or in y.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> by_distance(256 * 256);
  for (std::uint32_t x = 0; x < 256; ++x)
    for (std::uint32_t y = 0; y < 256; ++y) {
      const std::uint32_t d = hilbert_distance(x, y);
      ASSERT_LT(d, by_distance.size());
      by_distance[d] = {x, y};
    }
  for (std::size_t d = 1; d < by_distance.size(); ++d) {
    const auto [x0, y0] = by_distance[d - 1];
    const auto [x1, y1] = by_distance[d];
    EXPECT_EQ((x0 > x1 ? x0 - x1 : x1 - x0) + (y0 > y1 ? y0 - y1 : y1 - y0), 1u) << d;
  }
}

TEST(BrioOrder, RoundsGrowByEightAlongTheCurve) {
  const std::size_t n = 100000;
  std::mt19937_64 draw(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Point2> points(n);
  for (Point2& p : points) p = {unit(draw), unit(draw)};
  std::mt19937_64 random(7);
  const std::vector<std::uint32_t> order = brio_order(points, random);
  std::vector<std::uint32_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(sorted[i], i);  // A permutation.

  // The points' cells as brio_order makes them (from the points' own box):
  // each round runs forward along the curve, and a new round starts back
  // near its beginning.
  double low_x = 1, low_y = 1, high_x = 0, high_y = 0;
  for (const Point2& p : points)
    low_x = std::min(low_x, p.x), low_y = std::min(low_y, p.y), high_x = std::max(high_x, p.x),
    high_y = std::max(high_y, p.y);
  const double cells = double((1u << kHilbertOrder) - 1);
  const double scale = cells / std::max(high_x - low_x, high_y - low_y);
  auto distance_of = [&](std::uint32_t i) {
    const auto cell = [&](double v, double low) { return static_cast<std::uint32_t>(std::clamp((v - low) * scale, 0.0, cells)); };
    return hilbert_distance(cell(points[i].x, low_x), cell(points[i].y, low_y));
  };
  std::vector<std::size_t> round_start = {0};
  for (std::size_t k = 1; k < n; ++k)
    if (distance_of(order[k]) < distance_of(order[k - 1])) round_start.push_back(k);
  // 10^5 points: rounds 0..3, the first of about 10^5 / 8^3 = 195 points.
  ASSERT_EQ(round_start.size(), 4u);
  round_start.push_back(n);
  // Each round about 7/8 of the points up to it: a random sample of an
  // eighth before it.
  for (std::size_t r = 1; r + 1 < round_start.size(); ++r) {
    const double upto = double(round_start[r + 1]), share = (upto - double(round_start[r])) / upto;
    EXPECT_NEAR(share, 7.0 / 8.0, r == 1 ? 0.08 : 0.01) << "round " << r;
  }
}

}  // namespace
}  // namespace tin
