// Options::revert_dag_on_removal: a removal of the vertex that the previous
// update inserted puts the history DAG back instead of adding history. The TIN
// must be exactly the one the paper's DAG gives, step for step, on uniform
// points, grids, cocircular rings, collinear sets and hull vertices; the DAG
// must stay consistent with the mesh (validate() checks every leaf against its
// slot), keep locating correctly, and survive undo, redo and reorganization;
// and the pathological sequence must stop deepening the DAG.
#include <gtest/gtest.h>

#include <random>

#include "triangulation_fixtures.hpp"

namespace tin {
namespace {

Options dag_options(bool revert, bool reorganize = true, std::size_t max_versions = 0) {
  Options options;
  options.locate = LocateMethod::history_dag;
  options.reorganize = reorganize;
  options.max_versions = max_versions;
  options.revert_dag_on_removal = revert;
  return options;
}

void expect_valid(const Triangulation& t, const char* where) {
  const ValidationReport report = t.validate();
  ASSERT_TRUE(report.ok) << where << ": " << (report.problems.empty() ? "" : report.problems.front());
}

// Requests on a base set: mostly "insert a point, then remove it again"
// (the case the revert serves), mixed with plain insertions and removals of
// older vertices, so that reverts happen on TINs of every shape. The same
// requests go to a triangulation with the revert and one without; both must
// hold the same triangles (the same handles) after every request.
void expect_same_as_paper(const std::vector<Point2>& base, const std::vector<Point2>& extra, std::uint64_t seed,
                          RemovalMethod removal = RemovalMethod::automatic) {
  Options with_options = dag_options(true), paper_options = dag_options(false);
  with_options.removal = paper_options.removal = removal;
  Triangulation with(with_options), paper(paper_options);
  for (const Point2& p : base) {
    with.insert(p);
    paper.insert(p);
  }
  std::mt19937_64 random(seed);
  std::vector<VertexId> live = testing::live_vertices(with);
  std::size_t next = 0;
  for (int step = 0; step < 400 && next < extra.size(); ++step) {
    const int kind = int(random() % 4);
    if (kind <= 1) {  // Insert and take back at once: a revert.
      const InsertResult a = with.insert(extra[next]);
      const InsertResult b = paper.insert(extra[next]);
      ++next;
      ASSERT_EQ(a.inserted, b.inserted);
      ASSERT_EQ(a.vertex, b.vertex);
      if (!a.inserted) continue;
      ASSERT_EQ(testing::triangle_set(with), testing::triangle_set(paper)) << "step " << step;
      ASSERT_TRUE(with.remove(a.vertex));
      ASSERT_TRUE(paper.remove(b.vertex));
    } else if (kind == 2) {  // Keep a new point.
      const InsertResult a = with.insert(extra[next]);
      const InsertResult b = paper.insert(extra[next]);
      ++next;
      ASSERT_EQ(a.vertex, b.vertex);
      if (a.inserted) live.push_back(a.vertex);
    } else if (live.size() > 3) {  // Remove an older vertex: no revert.
      const std::size_t k = random() % live.size();
      ASSERT_TRUE(with.remove(live[k]));
      ASSERT_TRUE(paper.remove(live[k]));
      live[k] = live.back();
      live.pop_back();
    }
    ASSERT_EQ(testing::triangle_set(with), testing::triangle_set(paper)) << "step " << step;
    if (step % 25 == 0) expect_valid(with, "with the revert");
  }
  expect_valid(with, "with the revert, at the end");
  expect_valid(paper, "the paper's DAG, at the end");
  EXPECT_GT(with.statistics().dag_reverts, 0u);
  EXPECT_EQ(paper.statistics().dag_reverts, 0u);
  // The reverted DAG still locates every point: a batch of fresh insertions
  // lands in the same triangles.
  for (std::size_t i = next; i < extra.size(); ++i) {
    ASSERT_EQ(with.insert(extra[i]).vertex, paper.insert(extra[i]).vertex);
  }
  EXPECT_EQ(testing::triangle_set(with), testing::triangle_set(paper));
  expect_valid(with, "with the revert, after the last insertions");
}

TEST(DagRevert, UniformPointsGiveThePapersTin) {
  expect_same_as_paper(testing::uniform_points(300, 11), testing::uniform_points(500, 12), 1);
}

TEST(DagRevert, WithThePapersStarTriangulation) {
  expect_same_as_paper(testing::uniform_points(300, 13), testing::uniform_points(500, 14), 2,
                       RemovalMethod::star_triangulation);
}

TEST(DagRevert, GridsAndCocircularPointsGiveThePapersTin) {
  // Half the grid as the base, the other half (every point cocircular with
  // its neighbours) as the requests; then a ring.
  const std::vector<Point2> grid = testing::integer_grid(20, 20);
  std::vector<Point2> base, extra;
  for (std::size_t i = 0; i < grid.size(); ++i) (i % 2 ? extra : base).push_back(grid[i]);
  expect_same_as_paper(base, extra, 3);
  const std::vector<Point2> ring = testing::points_on_circle(200);  // All the ring has: a few dozen.
  std::vector<Point2> ring_base, ring_extra;
  for (std::size_t i = 0; i < ring.size(); ++i) (i % 2 ? ring_extra : ring_base).push_back(ring[i]);
  ASSERT_GT(ring_extra.size(), 10u);
  expect_same_as_paper(ring_base, ring_extra, 4);
  expect_same_as_paper({}, testing::ulp_perturbed_grid(20, 5), 5);
}

TEST(DagRevert, CollinearPointsAndHullVerticesGiveThePapersTin) {
  const std::vector<Point2> line = testing::collinear_plus_one(120);
  expect_same_as_paper({line.begin(), line.begin() + 60}, {line.begin() + 60, line.end()}, 6);
  // Requests far outside the base set: each one becomes a hull vertex, and
  // its removal changes the hull back.
  std::vector<Point2> outside;
  for (const Point2& p : testing::uniform_points(300, 7)) outside.push_back({4.0 * p.x - 1.5, 4.0 * p.y - 1.5});
  expect_same_as_paper(testing::uniform_points(50, 8), outside, 7);
  // From a single point and from two.
  expect_same_as_paper({{0.5, 0.5}}, testing::uniform_points(100, 9), 8);
  expect_same_as_paper({{0.5, 0.5}, {0.25, 0.5}}, testing::uniform_points(100, 10), 9);
}

TEST(DagRevert, ThePathologicalSequenceNoLongerDeepensTheDag) {
  // Section 3's sequence without reorganization: the paper's DAG deepens by
  // a few levels per request; reverted, q's insertion descends the base DAG
  // alone every time, and the DAG keeps its size.
  constexpr int kBase = 500, kRepetitions = 2000;
  auto run = [&](bool revert) {
    Triangulation t(dag_options(revert, /*reorganize=*/false));
    for (const Point2& p : testing::uniform_points(kBase, 21)) t.insert(p);
    const std::uint64_t base_nodes = t.statistics().dag_nodes;
    std::vector<std::uint64_t> moves;
    for (int i = 0; i < kRepetitions; ++i) {
      const std::uint64_t before = t.statistics().point_moves;
      const InsertResult q = t.insert({0.4321, 0.5678});
      moves.push_back(t.statistics().point_moves - before);
      t.remove(q.vertex);
      if (revert) {
        EXPECT_EQ(t.statistics().dag_nodes, base_nodes);
      }
    }
    expect_valid(t, revert ? "reverted" : "paper");
    return moves;
  };
  const std::vector<std::uint64_t> reverted = run(true), paper = run(false);
  for (std::uint64_t m : reverted) EXPECT_EQ(m, reverted.front());
  EXPECT_EQ(paper.front(), reverted.front());
  EXPECT_GT(paper.back(), 100 * reverted.front());
}

TEST(DagRevert, OnlyTheRemovalRightAfterTheInsertionReverts) {
  Triangulation t(dag_options(true, /*reorganize=*/false, /*max_versions=*/100));
  for (const Point2& p : testing::uniform_points(100, 31)) t.insert(p);
  const Statistics& s = t.statistics();
  // Another insertion in between: the first point's removal adds history.
  const VertexId a = t.insert({0.31, 0.62}).vertex;
  const VertexId b = t.insert({0.71, 0.22}).vertex;
  t.remove(a);
  EXPECT_EQ(s.dag_reverts, 0u);
  t.remove(b);  // The previous update was a removal, not b's insertion.
  EXPECT_EQ(s.dag_reverts, 0u);
  // A duplicate in between changes nothing, but ends the checkpoint.
  const VertexId c = t.insert({0.55, 0.45}).vertex;
  EXPECT_FALSE(t.insert({0.55, 0.45}).inserted);
  t.remove(c);
  EXPECT_EQ(s.dag_reverts, 0u);
  // An undo in between: the removal of the redone point adds history too.
  const VertexId d = t.insert({0.15, 0.85}).vertex;
  ASSERT_TRUE(t.undo());
  ASSERT_TRUE(t.redo());
  t.remove(d);
  EXPECT_EQ(s.dag_reverts, 0u);
  // A batch is not one insertion.
  const BatchResult batch = t.insert_batch(std::vector<Point2>{{0.12, 0.34}, {0.56, 0.78}});
  t.remove(batch.vertex_of_input[1]);
  EXPECT_EQ(s.dag_reverts, 0u);
  // Right after the insertion: reverted.
  const VertexId e = t.insert({0.65, 0.35}).vertex;
  t.remove(e);
  EXPECT_EQ(s.dag_reverts, 1u);
  expect_valid(t, "after the requests");
}

TEST(DagRevert, UndoAndRedoAcrossRevertsRestoreEveryVersion) {
  Triangulation t(dag_options(true, /*reorganize=*/true, /*max_versions=*/1000));
  for (const Point2& p : testing::uniform_points(150, 41)) t.insert(p);
  std::vector<std::set<testing::Triple>> versions;
  const std::uint64_t first = t.version();
  versions.push_back(testing::triangle_set(t));
  const std::vector<Point2> extra = testing::uniform_points(200, 42);
  std::vector<VertexId> older = testing::live_vertices(t);
  for (std::size_t i = 0; i < extra.size(); ++i) {
    const InsertResult r = t.insert(extra[i]);
    versions.push_back(testing::triangle_set(t));
    // Two of three taken back at once (reverts); with the third an older
    // vertex goes, which adds history, so that reorganizations happen too.
    ASSERT_TRUE(t.remove(i % 3 != 2 ? r.vertex : older[i / 3]));
    versions.push_back(testing::triangle_set(t));
  }
  EXPECT_GT(t.statistics().dag_reverts, 100u);
  EXPECT_GT(t.statistics().reorganizations, 0u);
  const std::uint64_t last = t.version();
  for (std::uint64_t v : {first + 7, first + 150, first, last - 3, last}) {
    ASSERT_TRUE(t.restore(v));
    ASSERT_EQ(testing::triangle_set(t), versions[v - first]) << "version " << v;
    expect_valid(t, "after a restore");
  }
  // The DAG restored by replays still serves the revert.
  ASSERT_TRUE(t.restore(first + 40));
  const VertexId p = t.insert({0.377, 0.611}).vertex;
  const std::uint64_t reverts = t.statistics().dag_reverts;
  t.remove(p);
  EXPECT_EQ(t.statistics().dag_reverts, reverts + 1);
  EXPECT_EQ(testing::triangle_set(t), versions[40]);
  expect_valid(t, "after a revert on a restored version");
}

TEST(DagRevert, DuplicatesOfABatchKeepTheLeavesRight) {
  // A batch renames the corners of a duplicate's triangles in place
  // (relabel_vertex); the leaves must follow, or the revert would look for
  // triangles by corners that no longer exist.
  Triangulation t(dag_options(true, /*reorganize=*/false));
  std::vector<Point2> points = testing::uniform_points(200, 51);
  for (int i = 0; i < 40; ++i) points.push_back(points[i * 3]);
  const BatchResult batch = t.insert_batch(points);
  EXPECT_EQ(batch.duplicates.size(), 40u);
  expect_valid(t, "after the batch");
  for (const Point2& p : testing::uniform_points(100, 52)) t.remove(t.insert(p).vertex);
  EXPECT_EQ(t.statistics().dag_reverts, 100u);
  expect_valid(t, "after the reverts");
}

}  // namespace
}  // namespace tin
