// The canonical triangle order of the mesh writers (cli/canonical_triangles.hpp):
// every finite triangle exactly once, counter-clockwise from its least output
// index, sorted by that index and then by the next; the same list whatever
// bounds the ranges of least indices, and for a build on one thread or two.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "canonical_triangles.hpp"
#include "triangulation_fixtures.hpp"

namespace tin {
namespace {

using Triangles = std::vector<std::array<std::uint32_t, 3>>;

// Output index k is input point k (the first of equal ones).
Triangles canonical(const Triangulation& tin, const BatchResult& batch, std::size_t range) {
  std::vector<std::uint32_t> index(tin.vertex_slot_count(), 0);
  std::uint32_t next = 0;
  std::vector<bool> seen(tin.vertex_slot_count(), false);
  for (VertexId v : batch.vertex_of_input)
    if (!seen[v.value()]) seen[v.value()] = true, index[v.value()] = next++;
  Triangles triangles;
  cli::each_canonical_triangle(
      tin, index, next, [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) { triangles.push_back({a, b, c}); },
      range);
  return triangles;
}

void expect_canonical(const Triangles& triangles, const Triangulation& tin, const BatchResult& batch) {
  ASSERT_EQ(triangles.size(), tin.finite_triangle_count());
  for (std::size_t k = 0; k < triangles.size(); ++k) {
    const auto& t = triangles[k];
    ASSERT_TRUE(t[0] < t[1] && t[0] < t[2]) << "triangle " << k;
    if (k > 0) {
      ASSERT_LT((std::array{triangles[k - 1][0], triangles[k - 1][1]}), (std::array{t[0], t[1]})) << "triangle " << k;
    }
  }
  // The same triangles as the triangulation's, orientation kept.
  std::set<testing::Triple> from_order;
  for (const auto& t : triangles) from_order.insert(t);
  EXPECT_EQ(from_order.size(), triangles.size());
  // Input indices of first points are the output indices when the input has no duplicates.
  EXPECT_EQ(from_order, testing::triangle_set(tin, batch));
}

TEST(CanonicalTriangles, TheSameListWhateverTheRanges) {
  const std::vector<Point2> points = testing::uniform_points(5000, 3);
  Triangulation tin;
  const BatchResult batch = tin.insert_batch(points);
  const Triangles whole = canonical(tin, batch, std::size_t(1) << 21);
  expect_canonical(whole, tin, batch);
  for (std::size_t range : {7u, 64u, 4999u, 5000u})
    EXPECT_EQ(canonical(tin, batch, range), whole) << "range " << range;
}

TEST(CanonicalTriangles, GridAndHalvesGiveTheSameList) {
  std::vector<Point2> grid = testing::integer_grid(200, 200);
  std::mt19937_64 random(4);
  std::shuffle(grid.begin(), grid.end(), random);
  Options one, two;
  one.locate = two.locate = LocateMethod::walk;
  one.max_versions = two.max_versions = 0;
  one.record_changes = two.record_changes = false;
  two.build_threads = 2;
  Triangulation serial(one), halves(two);
  const BatchResult serial_batch = serial.insert_batch(grid), halves_batch = halves.insert_batch(grid);
  ASSERT_GT(halves.statistics().seam_points, 0u);
  const Triangles expected = canonical(serial, serial_batch, 1000);
  expect_canonical(expected, serial, serial_batch);
  EXPECT_EQ(canonical(halves, halves_batch, 1000), expected);
  EXPECT_EQ(canonical(halves, halves_batch, std::size_t(1) << 21), expected);
}

}  // namespace
}  // namespace tin
