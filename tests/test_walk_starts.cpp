// Online insertion with LocateMethod::walk starts each walk from a vertex of a
// grid cell near the point (core/src/walk_starts.hpp): the same TIN as the
// history DAG builds, on spread, gridded, collinear and far-away points, with
// removals and undo in between, and walks of a few steps instead of O(sqrt n);
// and the hint that starts loading an insertion's walk changes nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "triangulation_fixtures.hpp"

namespace tin {
namespace {

Triangulation make(LocateMethod method) {
  Options options;
  options.locate = method;
  return Triangulation(options);
}

TEST(WalkStarts, OnlineInsertionGivesTheDagsTriangles) {
  std::vector<Point2> far = testing::uniform_points(500, 12);
  for (std::size_t i = 0; i < far.size(); i += 7) far[i] = {far[i].x * 1e6 - 5e5, far[i].y * -1e3};
  const std::vector<std::vector<Point2>> sets = {testing::uniform_points(3000, 4), testing::integer_grid(40, 40),
                                                 testing::collinear_plus_one(200), testing::clustered_points(2000, 5),
                                                 far};
  for (std::size_t k = 0; k < sets.size(); ++k) {
    Triangulation walk = make(LocateMethod::walk), dag = make(LocateMethod::history_dag);
    std::mt19937_64 random(k);
    std::vector<VertexId> live;
    for (const Point2& p : sets[k]) {
      // The editor's hint before each insertion (and for points nowhere
      // near, or not points at all) changes nothing.
      const std::uint64_t version = walk.version();
      for (const Point2& q : {p, Point2{NAN, 0.0}, Point2{INFINITY, -INFINITY}, Point2{-1e300, 1e300}})
        for (const Triangulation* t : {&walk, &dag}) t->prefetch_insertion(q);
      ASSERT_EQ(walk.version(), version);
      const InsertResult a = walk.insert(p), b = dag.insert(p);
      ASSERT_EQ(a.vertex, b.vertex);
      ASSERT_EQ(a.inserted, b.inserted);
      if (a.inserted) live.push_back(a.vertex);
      if (random() % 4 == 0 && !live.empty()) {  // Removals leave cells naming dead vertices.
        const std::size_t i = random() % live.size();
        ASSERT_TRUE(walk.remove(live[i]));
        ASSERT_TRUE(dag.remove(live[i]));
        live[i] = live.back();
        live.pop_back();
      }
      // find_vertex starts from the grid as well.
      ASSERT_EQ(walk.find_vertex(p), dag.find_vertex(p));
    }
    EXPECT_EQ(testing::triangle_set(walk), testing::triangle_set(dag)) << "set " << k;
    ASSERT_TRUE(walk.undo(50));
    ASSERT_TRUE(dag.undo(50));
    for (const Point2& p : testing::uniform_points(200, 40 + k)) walk.insert(p), dag.insert(p);
    EXPECT_EQ(testing::triangle_set(walk), testing::triangle_set(dag)) << "set " << k << " after undo";
    const ValidationReport report = walk.validate();
    EXPECT_TRUE(report.ok) << (report.ok ? "" : report.problems.front());
  }
}

TEST(WalkStarts, WalksStayShortOnSpreadPoints) {
  // From the last triangle, a walk to a random point of n crosses about
  // sqrt(n) triangles (some 200 here); from the point's grid cell, a few.
  Triangulation t = make(LocateMethod::walk);
  const auto points = testing::uniform_points(40000, 9);
  for (const Point2& p : points) t.insert(p);
  const double steps_per_point = double(t.statistics().point_moves) / double(points.size());
  EXPECT_LT(steps_per_point, 8.0);
  EXPECT_GT(t.statistics().point_moves, 0u);
}

}  // namespace
}  // namespace tin
