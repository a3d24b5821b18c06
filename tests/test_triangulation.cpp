// Properties of the triangulation that need no oracle: validity after every
// step, uniqueness under the perturbation (every method and order gives the
// same triangles), duplicates, change lists, points far outside.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <vector>

#include "triangulation_fixtures.hpp"

namespace tin {
namespace {

using testing::triangle_set;

using testing::build;

void expect_valid(const Triangulation& t) {
  const ValidationReport report = t.validate();
  EXPECT_TRUE(report.ok) << (report.problems.empty() ? "" : report.problems.front());
}

constexpr LocateMethod kMethods[] = {LocateMethod::history_dag, LocateMethod::bucketing, LocateMethod::walk};

TEST(Triangulation, EmptyAndTinyStates) {
  for (LocateMethod method : kMethods) {
    Options options;
    options.locate = method;
    Triangulation t(options);
    expect_valid(t);
    EXPECT_EQ(t.vertex_count(), 0u);
    EXPECT_EQ(t.finite_triangle_count(), 0u);
    t.insert({1, 1});
    expect_valid(t);
    EXPECT_EQ(t.convex_hull().size(), 1u);
    t.insert({2, 2});
    expect_valid(t);
    EXPECT_EQ(t.finite_triangle_count(), 0u);  // Two points: no triangle, still a valid state.
    t.insert({3, 3});
    EXPECT_EQ(t.finite_triangle_count(), 0u);  // Collinear: still none.
    t.insert({0, 5});
    expect_valid(t);
    EXPECT_EQ(t.finite_triangle_count(), 2u);  // The fourth point resolves the collinear start into a fan.
  }
}

TEST(Triangulation, ValidAfterEveryOnlineInsertion) {
  for (LocateMethod method : kMethods)
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      Options options;
      options.locate = method;
      Triangulation t(options);
      for (const Point2& p : testing::uniform_points(150, seed)) {
        t.insert(p);
        ASSERT_TRUE(t.validate().ok) << t.validate().problems.front();
      }
      EXPECT_EQ(t.vertex_count(), 150u);
    }
}

// The history DAG of an online build (issue 10's goal: at most 150 bytes a
// vertex; a 32-byte record for each of the nine nodes a vertex adds on
// average took 300). Nodes are words inside their siblings' group, which
// holds the test that chooses among them: about 80 bytes a vertex.
TEST(Triangulation, TheHistoryDagOfAnOnlineBuildTakesUnder150BytesAVertex) {
  Options options;
  options.locate = LocateMethod::history_dag;
  options.max_versions = 0;  // The journal's bytes are counted as history too.
  Triangulation t(options);
  for (const Point2& p : testing::uniform_points(50000, 7)) t.insert(p);
  ASSERT_EQ(t.vertex_count(), 50000u);
  const double per_vertex = double(t.memory_usage().history_bytes) / double(t.vertex_count());
  EXPECT_LT(per_vertex, 150.0);
  EXPECT_GT(per_vertex, 60.0);  // The nodes themselves: nine a vertex, four bytes each, and their tests.
  expect_valid(t);
}

TEST(Triangulation, ValidAfterEveryInsertionOnAGrid) {
  // Every unit cell is cocircular and every row collinear: the hard case for ties.
  for (LocateMethod method : kMethods) {
    Options options;
    options.locate = method;
    Triangulation t(options);
    for (const Point2& p : testing::integer_grid(12, 12)) {
      t.insert(p);
      ASSERT_TRUE(t.validate().ok) << t.validate().problems.front();
    }
    EXPECT_EQ(t.finite_triangle_count(), 2u * 144 - 2 - 44);  // 2n - 2 - h with h = 44 hull vertices.
  }
}

TEST(Triangulation, EveryMethodAndOrderGivesTheSameTriangles) {
  const std::vector<std::vector<Point2>> sets = {
      testing::uniform_points(3000, 11), testing::integer_grid(40, 40), testing::ulp_perturbed_grid(30, 3),
      testing::points_on_circle(36), testing::collinear_plus_one(50), testing::clustered_points(2000, 5)};
  for (const auto& points : sets) {
    const auto reference = build(points, LocateMethod::history_dag, InsertionOrder::random, 1).triangles();
    ASSERT_FALSE(reference.empty());
    for (LocateMethod method : kMethods)
      for (InsertionOrder order : {InsertionOrder::random, InsertionOrder::given, InsertionOrder::spatial})
        for (std::uint64_t seed : {2u, 3u}) {
          const auto built = build(points, method, order, seed);
          expect_valid(built.tin);
          EXPECT_EQ(built.triangles(), reference)
              << "method " << int(method) << " order " << int(order) << " seed " << seed;
        }
  }
}

TEST(Triangulation, SortedAndPartiallyRandomOrders) {
  // The paper's orders that violate randomness still give D(P).
  const auto points = testing::uniform_points(2000, 21);
  const auto reference = build(points, LocateMethod::history_dag, InsertionOrder::random).triangles();
  const auto sorted = testing::sorted_by_x(points);
  for (std::size_t prefix : {0u, 25u, 200u, 2000u}) {
    std::vector<std::uint32_t> order(sorted.begin(), sorted.end());
    std::mt19937_64 random(prefix);
    std::shuffle(order.begin(), order.end(), random);
    std::vector<std::uint32_t> head(order.begin(), order.begin() + prefix);
    std::vector<std::uint32_t> rest;
    std::vector<bool> used(points.size(), false);
    for (auto i : head) used[i] = true;
    for (auto i : sorted)
      if (!used[i]) rest.push_back(i);
    head.insert(head.end(), rest.begin(), rest.end());
    for (LocateMethod method : kMethods) {
      Options options;
      options.locate = method;
      Triangulation t(options);
      for (auto i : head) t.insert(points[i]);
      expect_valid(t);
      // Handles follow insertion order here: map back to input indices.
      std::set<testing::Triple> mapped;
      for (const auto& tri : t.finite_triangles())
        mapped.insert(testing::canonical(head[tri[0].value()], head[tri[1].value()], head[tri[2].value()]));
      EXPECT_EQ(mapped, reference) << "prefix " << prefix << " method " << int(method);
    }
  }
}

TEST(Triangulation, DagAndBucketingCountTheSameWork) {
  // Section 2: when every point of the batch is inserted, both methods make the
  // same discriminating tests, so the point moves and swaps agree exactly.
  const auto points = testing::uniform_points(5000, 8);
  const Triangulation dag = build(points, LocateMethod::history_dag, InsertionOrder::random, 4).tin;
  const Triangulation buckets = build(points, LocateMethod::bucketing, InsertionOrder::random, 4).tin;
  EXPECT_EQ(dag.statistics().edge_swaps, buckets.statistics().edge_swaps);
  EXPECT_EQ(dag.statistics().point_moves, buckets.statistics().point_moves);
  EXPECT_GT(dag.statistics().dag_nodes, 5000u);
  EXPECT_GT(dag.statistics().dag_depth, 5u);
}

TEST(Triangulation, DuplicatesKeepTheFirstAndAreReported) {
  std::vector<Point2> points = testing::uniform_points(500, 3);
  const std::vector<double> z_base(points.size(), 1.0);
  points.push_back(points[10]);   // 500 repeats 10
  points.push_back(points[499]);  // 501 repeats 499
  points.push_back(points[10]);   // 502 repeats 10 again
  std::vector<double> z(z_base);
  z.insert(z.end(), {2.0, 3.0, 4.0});
  for (LocateMethod method : kMethods) {
    Options options;
    options.locate = method;
    Triangulation t(options);
    const BatchResult result = t.insert_batch(points, z, InsertionOrder::random);
    expect_valid(t);
    EXPECT_EQ(t.vertex_count(), 500u);
    const VertexId v10 = result.vertex_of_input[10];
    ASSERT_EQ(result.duplicates.size(), 3u);
    EXPECT_EQ(result.duplicates[0].input_index, 500u);
    EXPECT_EQ(result.duplicates[0].kept, v10);
    EXPECT_EQ(result.duplicates[1].input_index, 501u);
    EXPECT_EQ(result.duplicates[1].kept, result.vertex_of_input[499]);
    EXPECT_EQ(result.duplicates[2].kept, v10);
    EXPECT_EQ(result.vertex_of_input[500], v10);
    EXPECT_EQ(result.vertex_of_input[502], v10);
    EXPECT_EQ(t.point(v10), points[10]);
    EXPECT_EQ(t.elevation(v10), 1.0);  // The first one's elevation survives.
    EXPECT_EQ(t.elevation(result.vertex_of_input[499]), 1.0);
    EXPECT_TRUE(t.is_live(v10));
    std::set<VertexId> live;
    for (VertexId v : result.vertex_of_input) {
      EXPECT_TRUE(t.is_live(v));
      live.insert(v);
    }
    EXPECT_EQ(live.size(), 500u);
    const InsertResult again = t.insert(points[42], 9.0);
    EXPECT_FALSE(again.inserted);
    EXPECT_EQ(again.vertex, result.vertex_of_input[42]);
    EXPECT_EQ(t.statistics().duplicates, 4u);
  }
}

TEST(Triangulation, PointsFarOutsideTheInitialExtent) {
  for (LocateMethod method : kMethods) {
    Options options;
    options.locate = method;
    Triangulation t(options);
    for (const Point2& p : testing::uniform_points(300, 5)) t.insert(p);
    for (const Point2 p : {Point2{1e6, 1e6}, Point2{-1e9, 0.5}, Point2{0.5, -1e-3}, Point2{0.5, 1e15},
                           Point2{2.0, 2.0}, Point2{-1e300, -1e300}, Point2{1e300, -1e300}}) {
      t.insert(p);
      ASSERT_TRUE(t.validate().ok) << t.validate().problems.front();
    }
    const auto hull = t.convex_hull();
    EXPECT_NE(std::find(hull.begin(), hull.end(), t.find_vertex({-1e300, -1e300})), hull.end());
  }
}

TEST(Triangulation, PointOnTheLineOfAHullEdge) {
  // Points on the extension of a hull edge and collinear hull vertices.
  for (LocateMethod method : kMethods) {
    Options options;
    options.locate = method;
    Triangulation t(options);
    // (8, 0) and (-4, 0) lie on the line of the hull edge from (0, 0) to (4, 0),
    // outside it; (2, 0) and (6, 0) land exactly on hull edges.
    for (const Point2 p : {Point2{0, 0}, Point2{4, 0}, Point2{2, 3}, Point2{8, 0}, Point2{-4, 0}, Point2{2, 0},
                           Point2{6, 0}, Point2{1, 1.5}, Point2{3, 4.5}}) {
      t.insert(p);
      ASSERT_TRUE(t.validate().ok) << t.validate().problems.front();
    }
    const auto hull = t.convex_hull();
    EXPECT_EQ(hull.size(), 7u);  // The six on y = 0 and (3, 4.5); (2, 3) and (1, 1.5) are inside.
  }
}

// The hull as the frame triangles give it: every triangle (a, b, F) with one
// frame vertex F has the hull edge from b to a; the cycle from the least
// handle. convex_hull() finds one such triangle by a walk and follows the
// hull from it, so it must give exactly this from wherever the walk starts.
std::vector<VertexId> hull_by_scanning_every_slot(const Triangulation& t) {
  std::map<VertexId, VertexId> next;
  for (std::size_t s = 0; s < t.triangle_slot_count(); ++s) {
    const TriangleId slot(static_cast<std::uint32_t>(s));
    if (!t.is_live(slot)) continue;
    int frames = 0, k = 0;
    for (int i = 0; i < 3; ++i)
      if (Triangulation::is_frame(t.vertex(slot, i))) ++frames, k = i;
    if (frames == 1) next[t.vertex(slot, (k + 2) % 3)] = t.vertex(slot, (k + 1) % 3);
  }
  std::vector<VertexId> hull;
  if (next.empty()) return hull;
  VertexId v = next.begin()->first;
  do {
    hull.push_back(v);
    v = next.at(v);
  } while (v != hull.front() && hull.size() <= next.size());
  return hull;
}

TEST(Triangulation, ConvexHullFromAWalkIsTheFrameTrianglesCycle) {
  std::mt19937_64 random(23);
  const std::vector<std::vector<Point2>> sets = {testing::uniform_points(3000, 4), testing::integer_grid(40, 30),
                                                 testing::points_on_circle(500), testing::clustered_points(2000, 6),
                                                 {{0, 0}, {1, 0}, {0, 1}}};
  for (const auto& points : sets) {
    Triangulation t;
    std::vector<VertexId> vertices;
    for (const Point2& p : points) vertices.push_back(t.insert(p).vertex);
    ASSERT_FALSE(t.convex_hull().empty());
    EXPECT_EQ(t.convex_hull(), hull_by_scanning_every_slot(t));
    // Removals (hull vertices among them) leave the last triangle elsewhere.
    std::shuffle(vertices.begin(), vertices.end(), random);
    for (std::size_t k = 0; k + 3 < vertices.size() && k < 200; ++k) {
      ASSERT_TRUE(t.remove(vertices[k]));
      if (k % 20 == 0) {
        ASSERT_EQ(t.convex_hull(), hull_by_scanning_every_slot(t)) << k;
      }
    }
    EXPECT_EQ(t.convex_hull(), hull_by_scanning_every_slot(t));
  }
}

TEST(Triangulation, ConvexHullOfCollinearPointsAndOfOnePoint) {
  Triangulation t;
  t.insert({5, 5});
  EXPECT_EQ(t.convex_hull().size(), 1u);
  t.insert({1, 1});
  t.insert({3, 3});
  const std::vector<VertexId> hull = t.convex_hull();
  ASSERT_EQ(hull.size(), 3u);  // Along the segment, in (x, y) order.
  EXPECT_EQ(t.point(hull[0]), (Point2{1, 1}));
  EXPECT_EQ(t.point(hull[2]), (Point2{5, 5}));
  t.insert({0, 4});
  EXPECT_EQ(t.convex_hull().size(), 4u);
  EXPECT_EQ(t.convex_hull(), hull_by_scanning_every_slot(t));
}

TEST(Triangulation, LastUpdateListsTheChangedTriangles) {
  Options options;
  Triangulation t(options);
  t.insert_batch(testing::uniform_points(400, 9));
  auto snapshot = [&] {
    std::map<std::uint32_t, std::array<VertexId, 3>> slots;
    for (std::uint32_t s = 0; s < t.triangle_slot_count(); ++s)
      if (t.is_finite(TriangleId(s)))
        slots[s] = {t.vertex(TriangleId(s), 0), t.vertex(TriangleId(s), 1), t.vertex(TriangleId(s), 2)};
    return slots;
  };
  for (const Point2& p : testing::uniform_points(50, 10)) {
    auto before = snapshot();
    const InsertResult r = t.insert(p);
    ASSERT_TRUE(r.inserted);
    auto after = snapshot();
    const UpdateDelta& delta = t.last_update();
    EXPECT_GE(delta.added.size(), 3u);
    for (TriangleId removed : delta.removed) before.erase(removed.value());
    for (TriangleId added : delta.added) {
      ASSERT_TRUE(t.is_finite(added));
      const auto& tri = after.at(added.value());
      EXPECT_TRUE(tri[0] == r.vertex || tri[1] == r.vertex || tri[2] == r.vertex);
      before[added.value()] = tri;
    }
    EXPECT_EQ(before, after);  // Old mesh - removed + added = new mesh, slot for slot.
  }
}

TEST(Triangulation, CoordinatesAndAttributesAreKeptBitForBit) {
  Triangulation t;
  const Point2 p{0.1 + 0.2, std::nextafter(1.0, 2.0)};
  const InsertResult r = t.insert(p, -12.5, 4711);
  EXPECT_EQ(t.point(r.vertex).x, 0.1 + 0.2);
  EXPECT_EQ(t.point(r.vertex).y, std::nextafter(1.0, 2.0));
  EXPECT_EQ(t.elevation(r.vertex), -12.5);
  EXPECT_EQ(t.user_id(r.vertex), std::optional<std::uint64_t>(4711));
  const InsertResult s = t.insert({5, 5});
  EXPECT_EQ(t.user_id(s.vertex), std::nullopt);
}

TEST(Triangulation, StressCoordinates) {
  // UTM-size offsets with millimetre spacing, and tiny and huge scales.
  for (double scale : {1e-9, 1e-3, 1.0, 1e3, 1e9}) {
    std::vector<Point2> points;
    for (const Point2& p : testing::integer_grid(20, 20)) points.push_back({p.x * scale, p.y * scale});
    const Triangulation t = build(points, LocateMethod::history_dag, InsertionOrder::random).tin;
    expect_valid(t);
    EXPECT_EQ(t.finite_triangle_count(), 2u * 400 - 2 - 76);
  }
  std::vector<Point2> utm;
  for (const Point2& p : testing::integer_grid(25, 25, 0.001, {500000.0, 5000000.0})) utm.push_back(p);
  for (const Point2& p : testing::uniform_points(300, 2)) utm.push_back({500000.0 + p.x * 0.024, 5000000.0 + p.y * 0.024});
  for (LocateMethod method : kMethods) expect_valid(build(utm, method, InsertionOrder::automatic).tin);
}

}  // namespace
}  // namespace tin
