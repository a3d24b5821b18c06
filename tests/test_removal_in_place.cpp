// Removal in place (RemovalMethod::automatic: D_Gamma by one in-circle test
// for four neighbours or by ears; outside the history DAG UnSwap's outcome
// written directly, with it flip by flip) against the paper's way
// (RemovalMethod::star_triangulation: a scratch triangulation, then flip by
// flip) on the same inputs and the same
// sequence of updates: the same triangle arrays slot for slot, the same
// primitive changes, the same last_update(), the same undo, on grids,
// cocircular rings, collinear sets, hull vertices and random points.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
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

// The finite triangles slot by slot, to check last_update() against.
std::map<std::uint32_t, testing::Triple> triangles_by_slot(const Triangulation& t) {
  std::map<std::uint32_t, testing::Triple> by_slot;
  for (std::uint32_t s = 0; s < t.triangle_slot_count(); ++s)
    if (t.is_finite(TriangleId(s)))
      by_slot[s] = testing::canonical(t.vertex(TriangleId(s), 0).value(), t.vertex(TriangleId(s), 1).value(),
                                      t.vertex(TriangleId(s), 2).value());
  return by_slot;
}

// Runs the same random updates on both triangulations and compares them after each.
void expect_same_as_paper(const std::vector<Point2>& points, LocateMethod method, std::uint64_t seed,
                          std::uint64_t* ear_removals, bool revert_dag = true) {
  Options ears_options = options_for(method, RemovalMethod::automatic);
  ears_options.revert_dag_on_removal = revert_dag;
  Options paper_options = ears_options;
  paper_options.removal = RemovalMethod::star_triangulation;
  Triangulation ears(ears_options);
  Triangulation paper(paper_options);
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
  // With the history DAG, UnSwap made the same nodes in the same places: the
  // later insertions descended it level for level alike (point_moves).
  EXPECT_EQ(ears.statistics().point_moves, paper.statistics().point_moves);
  EXPECT_EQ(ears.statistics().dag_nodes, paper.statistics().dag_nodes);
  EXPECT_EQ(ears.statistics().dag_depth, paper.statistics().dag_depth);
  EXPECT_EQ(ears.statistics().dag_reverts, paper.statistics().dag_reverts);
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
  // The removals left both generators alike (each way draws the same from
  // the triangulation's, or, with the walk, nothing), so a later batch is
  // inserted in the same random order: the same triangles in the same slots.
  const std::vector<Point2> later = testing::uniform_points(60, seed + 1000);
  ears.insert_batch(later, {}, InsertionOrder::random);
  paper.insert_batch(later, {}, InsertionOrder::random);
  EXPECT_EQ(triangles_by_slot(ears), triangles_by_slot(paper));
  EXPECT_EQ(ears.statistics().edge_swaps, paper.statistics().edge_swaps);
}

// last_update() names exactly the finite triangles that died (their slots as
// they were) and were born (their slots as they are).
void expect_update_is_the_difference(const std::map<std::uint32_t, testing::Triple>& before,
                                     const Triangulation& t) {
  const auto after = triangles_by_slot(t);
  std::multiset<testing::Triple> died, born, listed_dead, listed_born;
  std::set<testing::Triple> old_set, new_set;
  for (const auto& [slot, tri] : before) old_set.insert(tri);
  for (const auto& [slot, tri] : after) new_set.insert(tri);
  for (const auto& tri : old_set)
    if (!new_set.count(tri)) died.insert(tri);
  for (const auto& tri : new_set)
    if (!old_set.count(tri)) born.insert(tri);
  for (TriangleId s : t.last_update().removed) listed_dead.insert(before.at(s.value()));
  for (TriangleId s : t.last_update().added) listed_born.insert(after.at(s.value()));
  EXPECT_EQ(listed_dead, died);
  EXPECT_EQ(listed_born, born);
}

// Twin triangulations, one removing in place and one the paper's way, under
// the same random removals (and some insertions back onto the set, which
// keep its ties), for each way of watching the updates: journal and change
// recording on, both off (nothing needs the swaps), the journal alone.
// After each removal: the same slots, journal entries and last_update(), the
// update is the set difference, and undo then redo give back exactly the TINs
// before and after.
void expect_twins_agree(const std::vector<Point2>& points, std::uint64_t seed, bool journal, bool record,
                        std::uint64_t* in_place_removals) {
  Options in_place = options_for(LocateMethod::walk, RemovalMethod::automatic);
  in_place.max_versions = journal ? 1000 : 0;
  in_place.record_changes = record;
  Options paper_options = in_place;
  paper_options.removal = RemovalMethod::star_triangulation;
  Triangulation ours(in_place), paper(paper_options);
  ASSERT_EQ(ours.insert_batch(points).vertex_of_input, paper.insert_batch(points).vertex_of_input);
  std::mt19937_64 random(seed);
  for (int step = 0; step < 200 && ours.vertex_count() > 0; ++step) {
    if (random() % 5 == 0) {
      const Point2 p = points[random() % points.size()];
      ASSERT_EQ(ours.insert(p).vertex, paper.insert(p).vertex);
      continue;
    }
    const auto live = live_vertices(ours);
    const VertexId v = live[random() % live.size()];
    const auto before = triangles_by_slot(ours);
    ASSERT_TRUE(ours.remove(v));
    ASSERT_TRUE(paper.remove(v));
    ASSERT_EQ(ours.finite_triangles(), paper.finite_triangles()) << "step " << step;
    if (journal) {
      ASSERT_EQ(ours.changes_of_version(ours.version()), paper.changes_of_version(paper.version()));
    }
    if (record) {
      ASSERT_EQ(ours.last_update().removed, paper.last_update().removed);
      ASSERT_EQ(ours.last_update().added, paper.last_update().added);
      expect_update_is_the_difference(before, ours);
    }
    if (journal && step % 3 == 0) {
      const auto after = testing::triangle_set(ours);
      std::set<testing::Triple> old_set;
      for (const auto& [slot, tri] : before) old_set.insert(tri);
      ASSERT_TRUE(ours.undo());
      ASSERT_TRUE(paper.undo());
      ASSERT_EQ(testing::triangle_set(ours), old_set);
      ASSERT_EQ(ours.finite_triangles(), paper.finite_triangles());
      ASSERT_TRUE(ours.redo());
      ASSERT_TRUE(paper.redo());
      ASSERT_EQ(testing::triangle_set(ours), after);
      ASSERT_EQ(ours.finite_triangles(), paper.finite_triangles());
    }
    const ValidationReport report = ours.validate();  // Also every vertex's link to a live triangle at it.
    ASSERT_TRUE(report.ok) << report.problems.front();
  }
  EXPECT_EQ(ours.statistics().deletion_swaps, paper.statistics().deletion_swaps);
  *in_place_removals += ours.statistics().ear_removals;
}

TEST(RemovalInPlace, TwinsAgreeAfterEveryRemovalWhateverWatchesThem) {
  std::vector<Point2> ring = testing::points_on_circle(24);
  ring.push_back({0, 0});
  const std::vector<std::vector<Point2>> sets = {
      testing::uniform_points(200, 11), testing::integer_grid(12, 12),     ring,
      testing::collinear_plus_one(16),  testing::ulp_perturbed_grid(12, 4), testing::points_on_circle(16),
      testing::clustered_points(150, 12)};
  for (const auto& [journal, record] : {std::pair{true, true}, std::pair{false, false}, std::pair{true, false}}) {
    std::uint64_t in_place_removals = 0;
    for (std::size_t k = 0; k < sets.size(); ++k) {
      SCOPED_TRACE("set " + std::to_string(k) + (journal ? ", journal" : "") + (record ? ", changes" : ""));
      expect_twins_agree(sets[k], 200 + k, journal, record, &in_place_removals);
    }
    EXPECT_GT(in_place_removals, 300u);
  }
}

TEST(RemovalInPlace, FourNeighboursOnSmallIntegerSets) {
  // Few points on a 4 x 4 lattice: convex, reflex and straight-angled stars
  // of four (and cocircular ones) everywhere; every vertex removed, in random
  // order, from twins.
  std::mt19937_64 random(31);
  std::uint64_t in_place_removals = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::vector<Point2> points;
    const int n = 5 + int(random() % 6);
    for (int i = 0; i < n; ++i) points.push_back({double(random() % 4), double(random() % 4)});
    Triangulation ours(options_for(LocateMethod::walk, RemovalMethod::automatic));
    Triangulation paper(options_for(LocateMethod::walk, RemovalMethod::star_triangulation));
    ours.insert_batch(points);
    paper.insert_batch(points);
    auto live = live_vertices(ours);
    std::shuffle(live.begin(), live.end(), random);
    for (VertexId v : live) {
      ASSERT_TRUE(ours.remove(v));
      ASSERT_TRUE(paper.remove(v));
      ASSERT_EQ(ours.finite_triangles(), paper.finite_triangles()) << "trial " << trial;
      ASSERT_EQ(ours.changes_of_version(ours.version()), paper.changes_of_version(paper.version()));
      ASSERT_TRUE(ours.validate().ok) << "trial " << trial;
    }
    in_place_removals += ours.statistics().ear_removals;
    ASSERT_TRUE(ours.restore(ours.oldest_version()));
    ASSERT_TRUE(paper.restore(paper.oldest_version()));
    ASSERT_EQ(testing::triangle_set(ours), testing::triangle_set(paper));
  }
  EXPECT_GT(in_place_removals, 500u);
}

TEST(RemovalInPlace, SameTrianglesAndChangesAsThePapersWay) {
  std::vector<Point2> ring = testing::points_on_circle(36);
  ring.push_back({0, 0});
  const std::vector<std::vector<Point2>> sets = {
      testing::uniform_points(300, 3),     testing::integer_grid(15, 15), ring, testing::collinear_plus_one(20),
      testing::ulp_perturbed_grid(15, 2), testing::integer_grid(3, 3),   testing::uniform_points(6, 8)};
  for (LocateMethod method : {LocateMethod::walk, LocateMethod::bucketing, LocateMethod::history_dag}) {
    // With the DAG, each way it takes a removal: kept as history (the paper's
    // way) or, after the insertion just made, put back.
    for (const bool revert_dag : {true, false}) {
      if (method != LocateMethod::history_dag && !revert_dag) continue;
      SCOPED_TRACE("method " + std::to_string(int(method)) + (revert_dag ? "" : ", the DAG kept"));
      std::uint64_t ear_removals = 0;
      for (std::size_t k = 0; k < sets.size(); ++k) {
        SCOPED_TRACE("set " + std::to_string(k));
        expect_same_as_paper(sets[k], method, 100 + k, &ear_removals, revert_dag);
      }
      EXPECT_GT(ear_removals, 100u);  // The ears did the work, not the fallback.
    }
  }
}

TEST(RemovalInPlace, DecisionTreesGiveThePapersStars) {
  // Most vertices of these sets have 5 to 8 finite neighbours, whose
  // D_Gamma a decision tree finds (removal_trees.cpp): random points, where
  // the filter decides, and lattices and rings, where most tests are exact
  // ties that the perturbation breaks. Every vertex is removed in a random
  // order, and each removal compared with the paper's scratch triangulation.
  std::vector<Point2> rings;
  for (int r = 1; r <= 6; ++r)
    for (const Point2& p : testing::points_on_circle(8 * r)) rings.push_back({p.x * r, p.y * r});
  const std::vector<std::vector<Point2>> sets = {testing::uniform_points(1500, 41), testing::gaussian_points(1500, 42),
                                                 testing::integer_grid(30, 30), testing::ulp_perturbed_grid(25, 43),
                                                 rings};
  for (std::size_t k = 0; k < sets.size(); ++k) {
    SCOPED_TRACE("set " + std::to_string(k));
    Triangulation trees(options_for(LocateMethod::walk, RemovalMethod::automatic));
    Triangulation paper(options_for(LocateMethod::walk, RemovalMethod::star_triangulation));
    const BatchResult a = trees.insert_batch(sets[k]), b = paper.insert_batch(sets[k]);
    ASSERT_EQ(a.vertex_of_input, b.vertex_of_input);
    std::vector<VertexId> victims = live_vertices(trees);
    std::shuffle(victims.begin(), victims.end(), std::mt19937_64(200 + k));
    for (std::size_t i = 0; i < victims.size(); ++i) {
      ASSERT_TRUE(trees.remove(victims[i]));
      ASSERT_TRUE(paper.remove(victims[i]));
      ASSERT_EQ(trees.changes_of_version(trees.version()), paper.changes_of_version(paper.version())) << i;
      if (i % 64 == 0) {
        ASSERT_EQ(trees.finite_triangles(), paper.finite_triangles()) << i;
      }
    }
    EXPECT_EQ(trees.vertex_count(), 0u);
    // Most removals were the trees' (58-82% here; the rest: hull vertices,
    // stars of three or four or of more than eight, the last few vertices).
    EXPECT_GT(trees.statistics().tree_removals, victims.size() / 2);
    EXPECT_EQ(trees.statistics().deletion_swaps, paper.statistics().deletion_swaps);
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
