// A batch built as two halves on two threads (Options::build_threads = 2)
// against the same batch built on one, input point by input point: the same
// live vertices with the same point and elevation, the same triangles and
// hull, the same duplicates and kept points. The inputs are the ones where a merge goes
// wrong first: integer grids (cocircular everywhere, the median inside a
// column), 1-ulp grids, UTM-sized offsets, duplicates on the median, all
// points on the hull, collinear sets, one vertical line. Each case also
// checks that the halves were really built (Statistics::seam_points) or,
// where no split balances them, that the batch was built whole.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "triangulation_fixtures.hpp"

namespace tin {
namespace {

constexpr std::size_t kSize = Triangulation::kMinimumBatchInHalves + 5000;

Options options_with_threads(unsigned threads) {
  Options options;
  options.locate = LocateMethod::walk;
  options.record_changes = false;
  options.max_versions = 0;
  options.build_threads = threads;
  return options;
}

// The finite triangles as corner points, each rotated to start at its
// lexicographically least corner (orientation kept), sorted: comparable
// whatever the handles.
std::vector<std::array<Point2, 3>> point_triangles(const Triangulation& tin) {
  auto less = [](const Point2& a, const Point2& b) { return lexicographically_less(a, b); };
  std::vector<std::array<Point2, 3>> triangles;
  for (const auto& t : tin.finite_triangles()) {
    std::array<Point2, 3> corners = {tin.point(t[0]), tin.point(t[1]), tin.point(t[2])};
    std::rotate(corners.begin(), std::min_element(corners.begin(), corners.end(), less), corners.end());
    triangles.push_back(corners);
  }
  std::sort(triangles.begin(), triangles.end(), [&](const auto& a, const auto& b) {
    return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), less);
  });
  return triangles;
}

bool same_points(const std::vector<std::array<Point2, 3>>& a, const std::vector<std::array<Point2, 3>>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    for (int i = 0; i < 3; ++i)
      if (a[k][i].x != b[k][i].x || a[k][i].y != b[k][i].y) return false;
  return true;
}

// The hull in input indices, starting at the least.
std::vector<std::uint32_t> hull_inputs(const Triangulation& tin, const BatchResult& batch) {
  const auto input = testing::input_index_of_vertex(tin, batch);
  std::vector<std::uint32_t> hull;
  for (VertexId v : tin.convex_hull()) hull.push_back(input[v.value()]);
  std::rotate(hull.begin(), std::min_element(hull.begin(), hull.end()), hull.end());
  return hull;
}

// Builds `points` both ways (by the copying overload, and by the one that
// takes the arrays over) and compares each with the one-thread build, input
// point by input point (the handles differ: each half has its own order).
void check_halves(const std::vector<Point2>& points, bool expect_halves = true) {
  std::vector<double> z(points.size());
  for (std::size_t i = 0; i < z.size(); ++i) z[i] = 0.25 * double(i);
  Triangulation whole(options_with_threads(1));
  const BatchResult from_whole = whole.insert_batch(points, z);
  ASSERT_EQ(whole.statistics().seam_points, 0u);
  const auto expected = testing::triangle_set(whole, from_whole);
  const auto expected_input = testing::input_index_of_vertex(whole, from_whole);
  for (bool taken : {false, true}) {
    SCOPED_TRACE(taken ? "arrays taken over" : "arrays copied");
    Triangulation halves(options_with_threads(2));
    const BatchResult from_halves = taken ? halves.insert_batch(std::vector<Point2>(points), std::vector<double>(z))
                                          : halves.insert_batch(points, z);
    if (expect_halves)
      EXPECT_GT(halves.statistics().seam_points, 0u) << "the batch was not built in halves";
    else
      EXPECT_EQ(halves.statistics().seam_points, 0u) << "an unbalanced split was built in halves";
    const ValidationReport report = halves.validate();
    ASSERT_TRUE(report.ok) << report.problems.front();
    ASSERT_EQ(whole.vertex_slot_count(), halves.vertex_slot_count());
    EXPECT_EQ(whole.vertex_count(), halves.vertex_count());
    EXPECT_EQ(halves.statistics().insertions, whole.statistics().insertions);
    EXPECT_EQ(halves.statistics().duplicates, whole.statistics().duplicates);
    // Each input point's vertex: the same point, the same elevation, live, and
    // standing for the same input point (the first of equal ones).
    const auto input = testing::input_index_of_vertex(halves, from_halves);
    ASSERT_EQ(from_halves.vertex_of_input.size(), points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      const VertexId h = from_halves.vertex_of_input[i], w = from_whole.vertex_of_input[i];
      ASSERT_TRUE(halves.is_live(h)) << "input " << i;
      ASSERT_EQ(halves.point(h).x, points[i].x) << "input " << i;
      ASSERT_EQ(halves.point(h).y, points[i].y) << "input " << i;
      ASSERT_EQ(halves.elevation(h), whole.elevation(w)) << "input " << i;
      ASSERT_EQ(input[h.value()], expected_input[w.value()]) << "input " << i;
    }
    EXPECT_EQ(testing::triangle_set(halves, from_halves), expected);
    EXPECT_EQ(hull_inputs(halves, from_halves), hull_inputs(whole, from_whole));
    ASSERT_EQ(from_halves.duplicates.size(), from_whole.duplicates.size());
    for (std::size_t k = 0; k < from_whole.duplicates.size(); ++k) {
      EXPECT_EQ(from_halves.duplicates[k].input_index, from_whole.duplicates[k].input_index);
      EXPECT_EQ(input[from_halves.duplicates[k].kept.value()], expected_input[from_whole.duplicates[k].kept.value()]);
    }
  }
}

TEST(BatchInHalves, UniformPoints) { check_halves(testing::uniform_points(kSize, 3)); }

TEST(BatchInHalves, GaussianAndClusteredPoints) {
  check_halves(testing::gaussian_points(kSize, 4));
  check_halves(testing::clustered_points(kSize, 5));
}

TEST(BatchInHalves, IntegerGridShuffled) {
  std::vector<Point2> grid = testing::integer_grid(190, 190);
  std::mt19937_64 random(6);
  std::shuffle(grid.begin(), grid.end(), random);
  check_halves(grid);
}

TEST(BatchInHalves, UlpGridAndUtmOffsets) {
  check_halves(testing::ulp_perturbed_grid(190, 7));
  // Millimetre spacing 5 * 10^6 metres from the origin.
  std::vector<Point2> utm = testing::uniform_points(kSize, 8);
  for (Point2& p : utm) p = {500000.0 + std::round(p.x * 1e6) * 1e-3, 5000000.0 + std::round(p.y * 1e6) * 1e-3};
  check_halves(utm);
}

TEST(BatchInHalves, DuplicatesAroundTheMedian) {
  // A grid's middle column repeated, out of order: equal points must stay in one half, and the first in the
  // input is kept however the halves met them.
  std::vector<Point2> points = testing::integer_grid(190, 190);
  for (int j = 0; j < 190; ++j) points.push_back({95.0, double(j)});
  for (int j = 0; j < 190; j += 3) points.push_back({95.0, double(j)});
  std::mt19937_64 random(9);
  std::shuffle(points.begin(), points.end(), random);
  check_halves(points);
}

TEST(BatchInHalves, EveryPointOnTheHull) {
  // A parabola: every point is a hull vertex, so the seam is every point.
  std::vector<Point2> points;
  for (std::size_t i = 0; i < kSize; ++i) {
    const double x = double(i) - double(kSize / 2);
    points.push_back({x, x * x});
  }
  std::mt19937_64 random(10);
  std::shuffle(points.begin(), points.end(), random);
  check_halves(points);
}

TEST(BatchInHalves, CollinearSets) {
  check_halves(testing::collinear_plus_one(kSize));
  std::vector<Point2> line;  // No triangle at all.
  for (std::size_t i = 0; i < kSize; ++i) line.push_back({0.5 * double(i), 3.0 - 0.25 * double(i)});
  check_halves(line);
  // One vertical line with points beside it: the halves meet on it.
  std::vector<Point2> vertical;
  for (std::size_t i = 0; i < kSize; ++i) vertical.push_back({1.0, double(i)});
  for (int i = 0; i < 50; ++i) vertical.push_back({1.0 + (i % 2 ? 0.5 : -0.5), 100.0 * i + 0.5});
  check_halves(vertical);
}

TEST(BatchInHalves, ManyEqualPointsAtTheMedianBuildWhole) {
  std::vector<Point2> points = testing::uniform_points(kSize / 2, 11);
  points.resize(kSize + kSize / 2, Point2{0.5, 0.5});
  check_halves(points, /*expect_halves=*/false);
}

TEST(BatchInHalves, OnlyWhereNothingWatches) {
  // Small batches, a journal, change recording, or another locate method: one thread.
  const std::vector<Point2> points = testing::uniform_points(kSize, 12);
  Options journal = options_with_threads(2);
  journal.max_versions = 10;
  Options recording = options_with_threads(2);
  recording.record_changes = true;
  Options dag = options_with_threads(2);
  dag.locate = LocateMethod::history_dag;
  for (const Options& options : {journal, recording, dag}) {
    Triangulation tin(options);
    tin.insert_batch(points);
    EXPECT_EQ(tin.statistics().seam_points, 0u);
  }
  Triangulation small(options_with_threads(2));
  small.insert_batch(std::span(points).first(Triangulation::kMinimumBatchInHalves - 1));
  EXPECT_EQ(small.statistics().seam_points, 0u);
  Triangulation given(options_with_threads(2));
  given.insert_batch(points, {}, InsertionOrder::given);
  EXPECT_EQ(given.statistics().seam_points, 0u);
}

TEST(BatchInHalves, EditsAfterwardsAndUndo) {
  // The merged slots (free list, vertex links, walk starts) serve online edits like a serial build's.
  const std::vector<Point2> points = testing::uniform_points(kSize, 13);
  Triangulation halves(options_with_threads(2)), whole(options_with_threads(1));
  const BatchResult halves_batch = halves.insert_batch(points);
  const BatchResult whole_batch = whole.insert_batch(points);
  ASSERT_GT(halves.statistics().seam_points, 0u);
  halves.reset_history(100);
  whole.reset_history(100);
  std::mt19937_64 random(14);
  for (int k = 0; k < 2000; ++k) {
    const std::size_t i = random() % points.size();
    ASSERT_EQ(halves.remove(halves_batch.vertex_of_input[i]), whole.remove(whole_batch.vertex_of_input[i]));
    const Point2 p{testing::uniform01(random), testing::uniform01(random)};
    ASSERT_EQ(halves.insert(p).inserted, whole.insert(p).inserted);
  }
  ASSERT_TRUE(halves.validate().ok);
  EXPECT_TRUE(same_points(point_triangles(halves), point_triangles(whole)));
  ASSERT_TRUE(halves.undo(50));
  ASSERT_TRUE(whole.undo(50));
  ASSERT_TRUE(halves.validate().ok);
  EXPECT_TRUE(same_points(point_triangles(halves), point_triangles(whole)));
}

}  // namespace
}  // namespace tin
