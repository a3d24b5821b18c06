// Removal by ears in place (RemovalMethod::automatic, outside the history
// DAG) against the paper's way (RemovalMethod::star_triangulation) on the same
// inputs and the same sequence of updates: the same triangle arrays, the same
// primitive changes, the same undo, on grids, cocircular rings, collinear
// sets, hull vertices and random points.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "triangulation_fixtures.hpp"

namespace tin {
namespace {

Options options_for(LocateMethod method, RemovalMethod removal) {
  Options options;
  options.locate = method;
  options.seed = 7;
  options.removal = removal;
  return options;
}

using testing::live_vertices;

// Runs the same random updates on both triangulations and compares them after each.
void expect_same_as_paper(const std::vector<Point2>& points, LocateMethod method, std::uint64_t seed,
                          std::uint64_t* ear_removals) {
  Triangulation ears(options_for(method, RemovalMethod::automatic));
  Triangulation paper(options_for(method, RemovalMethod::star_triangulation));
  ears.insert_batch(points);
  paper.insert_batch(points);
  ASSERT_EQ(ears.finite_triangles(), paper.finite_triangles());
  std::mt19937_64 random(seed);
  double low = points[0].x, high = points[0].x;
  for (const Point2& p : points) low = std::min({low, p.x, p.y}), high = std::max({high, p.x, p.y});
  for (int step = 0; step < 300; ++step) {
    const auto live = live_vertices(ears);
    const auto choice = random() % 10;
    if (choice < 6 && !live.empty()) {
      const VertexId v = live[random() % live.size()];
      ASSERT_TRUE(ears.remove(v));
      ASSERT_TRUE(paper.remove(v));
      ASSERT_EQ(ears.changes_of_version(ears.version()), paper.changes_of_version(paper.version())) << step;
    } else if (choice < 9) {
      // Back on a point of the set (cocircular and collinear neighbourhoods), or anywhere around it.
      const Point2 p = random() % 2 ? points[random() % points.size()]
                                    : Point2{low + (high - low) * (1.4 * testing::uniform01(random) - 0.2),
                                             low + (high - low) * (1.4 * testing::uniform01(random) - 0.2)};
      ASSERT_EQ(ears.insert(p).vertex, paper.insert(p).vertex);
    } else if (ears.version() > ears.oldest_version()) {
      const std::uint64_t steps = 1 + random() % std::min<std::uint64_t>(3, ears.version() - ears.oldest_version());
      ASSERT_TRUE(ears.undo(steps));
      ASSERT_TRUE(paper.undo(steps));
    }
    ASSERT_EQ(ears.finite_triangles(), paper.finite_triangles()) << "step " << step;
    if (step % 25 == 0) {
      const ValidationReport report = ears.validate();
      ASSERT_TRUE(report.ok) << report.problems.front();
    }
  }
  EXPECT_EQ(ears.statistics().deletion_swaps, paper.statistics().deletion_swaps);
  EXPECT_EQ(paper.statistics().ear_removals, 0u);
  *ear_removals += ears.statistics().ear_removals;
  // And the TIN is the one the history DAG's path builds from the live points
  // (given order: the DAG's handle k is the k-th live vertex).
  Triangulation dag(options_for(LocateMethod::history_dag, RemovalMethod::automatic));
  const auto live = live_vertices(ears);
  std::vector<Point2> live_points;
  std::vector<std::uint32_t> index_of(ears.vertex_slot_count());
  for (std::size_t k = 0; k < live.size(); ++k) {
    live_points.push_back(ears.point(live[k]));
    index_of[live[k].value()] = static_cast<std::uint32_t>(k);
  }
  dag.insert_batch(live_points, {}, InsertionOrder::given);
  std::set<testing::Triple> ours;
  for (const auto& tri : ears.finite_triangles())
    ours.insert(testing::canonical(index_of[tri[0].value()], index_of[tri[1].value()], index_of[tri[2].value()]));
  EXPECT_EQ(ours, testing::triangle_set(dag));
}

TEST(RemovalInPlace, SameTrianglesAndChangesAsThePapersWay) {
  std::vector<Point2> ring = testing::points_on_circle(36);
  ring.push_back({0, 0});
  const std::vector<std::vector<Point2>> sets = {
      testing::uniform_points(300, 3),     testing::integer_grid(15, 15), ring, testing::collinear_plus_one(20),
      testing::ulp_perturbed_grid(15, 2), testing::integer_grid(3, 3),   testing::uniform_points(6, 8)};
  for (LocateMethod method : {LocateMethod::walk, LocateMethod::bucketing}) {
    std::uint64_t ear_removals = 0;
    for (std::size_t k = 0; k < sets.size(); ++k) {
      SCOPED_TRACE("set " + std::to_string(k));
      expect_same_as_paper(sets[k], method, 100 + k, &ear_removals);
    }
    EXPECT_GT(ear_removals, 100u);  // The ears did the work, not the fallback.
  }
}

TEST(RemovalInPlace, HullVerticesOneByOneDownToEmpty) {
  // Every removal of a convex position set (a ring) is of a hull vertex. A
  // star with two or three frame vertices goes the paper's way; the others by ears.
  std::uint64_t ear_removals = 0;
  for (const auto& points : {testing::points_on_circle(24), testing::integer_grid(4, 4), testing::collinear_plus_one(8)}) {
    Triangulation ears(options_for(LocateMethod::walk, RemovalMethod::automatic));
    Triangulation paper(options_for(LocateMethod::walk, RemovalMethod::star_triangulation));
    const BatchResult a = ears.insert_batch(points), b = paper.insert_batch(points);
    ASSERT_EQ(a.vertex_of_input, b.vertex_of_input);
    for (VertexId v : a.vertex_of_input) {
      ASSERT_TRUE(ears.remove(v));
      ASSERT_TRUE(paper.remove(v));
      ASSERT_EQ(ears.finite_triangles(), paper.finite_triangles());
      ASSERT_EQ(ears.changes_of_version(ears.version()), paper.changes_of_version(paper.version()));
      ASSERT_TRUE(ears.validate().ok);
    }
    ear_removals += ears.statistics().ear_removals;
    EXPECT_EQ(ears.vertex_count(), 0u);
  }
  EXPECT_GE(ear_removals, 10u);
}

TEST(RemovalInPlace, PointOnTheNewDiagonalMergesAnEdge) {
  // p = (0, 0) on both diagonals of the square of its four neighbours: removing
  // it leaves one of them, through p, so the removal ends with merge_edge (the
  // inverse of the edge split its insertion made).
  const std::vector<Point2> points = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}, {3, 3}, {-3, 3}, {-3, -3}, {3, -3}};
  Triangulation t(options_for(LocateMethod::walk, RemovalMethod::automatic));
  t.insert_batch(points);
  const InsertResult r = t.insert({0, 0});
  const auto inserting = t.changes_of_version(t.version());
  ASSERT_EQ(inserting.front().kind, Change::Kind::split_edge);
  ASSERT_TRUE(t.remove(r.vertex));
  EXPECT_EQ(t.statistics().ear_removals, 1u);
  const auto removing = t.changes_of_version(t.version());
  ASSERT_EQ(removing.size(), inserting.size());
  EXPECT_EQ(removing.back(), inverse(inserting.front()));
  ASSERT_TRUE(t.undo());
  ASSERT_TRUE(t.is_live(r.vertex));
  EXPECT_TRUE(t.validate().ok);
}

}  // namespace
}  // namespace tin
