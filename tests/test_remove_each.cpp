// Triangulation::remove_each(victims) against remove() called on each victim
// in turn: the same count, the same triangle slots after it, the same
// versions with the same primitive changes, the same statistics (the DAG's
// nodes and descents among them), and undo back through every one of its
// versions to the TIN before it. The victims mix live vertices, repeats,
// vertices already gone, handles never issued and the vertex the previous
// update inserted (whose removal reverts the DAG), on grids, cocircular
// rings, collinear sets, hulls and random points.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>

#include "triangulation_fixtures.hpp"

namespace tin {
namespace {

using testing::live_vertices;

std::map<std::uint32_t, std::array<std::uint32_t, 3>> slots_of(const Triangulation& t) {
  std::map<std::uint32_t, std::array<std::uint32_t, 3>> slots;
  for (std::uint32_t s = 0; s < t.triangle_slot_count(); ++s)
    if (t.is_live(TriangleId(s)))
      slots[s] = {t.vertex(TriangleId(s), 0).value(), t.vertex(TriangleId(s), 1).value(),
                  t.vertex(TriangleId(s), 2).value()};
  return slots;
}

std::set<testing::Triple> finite_set(const std::map<std::uint32_t, std::array<std::uint32_t, 3>>& slots) {
  std::set<testing::Triple> set;
  for (const auto& [slot, v] : slots)
    if (v[0] < kFirstFrameVertex && v[1] < kFirstFrameVertex && v[2] < kFirstFrameVertex)
      set.insert(testing::canonical(v[0], v[1], v[2]));
  return set;
}

void expect_same_statistics(const Statistics& a, const Statistics& b) {
  EXPECT_EQ(a.deletions, b.deletions);
  EXPECT_EQ(a.deletion_swaps, b.deletion_swaps);
  EXPECT_EQ(a.ear_removals, b.ear_removals);
  EXPECT_EQ(a.point_moves, b.point_moves);
  EXPECT_EQ(a.triangles_created, b.triangles_created);
  EXPECT_EQ(a.dag_nodes, b.dag_nodes);
  EXPECT_EQ(a.dag_depth, b.dag_depth);
  EXPECT_EQ(a.dag_reverts, b.dag_reverts);
  EXPECT_EQ(a.reorganizations, b.reorganizations);
}

// Victims for one call: most of the live vertices in a random order (all of
// them when `all`), with repeats, removed and never-issued handles among them.
std::vector<VertexId> victims_of(const Triangulation& t, std::mt19937_64& random, bool all) {
  std::vector<VertexId> live = live_vertices(t);
  std::shuffle(live.begin(), live.end(), random);
  std::vector<VertexId> victims(live.begin(), live.begin() + std::ptrdiff_t(all ? live.size() : live.size() * 2 / 3));
  const std::size_t extras = victims.size() / 8 + 1;
  for (std::size_t k = 0; k < extras && !victims.empty(); ++k) {
    const std::size_t at = random() % (victims.size() + 1);
    const auto kind = random() % 3;
    const VertexId extra = kind == 0   ? victims[random() % victims.size()]  // A repeat: dead by its second turn.
                           : kind == 1 ? VertexId(static_cast<std::uint32_t>(t.vertex_slot_count() + random() % 5))
                                       : VertexId::none();
    victims.insert(victims.begin() + std::ptrdiff_t(at), extra);
  }
  return victims;
}

void expect_same_as_one_by_one(const std::vector<Point2>& points, LocateMethod method, bool journal,
                               std::uint64_t seed) {
  Options options;
  options.locate = method;
  options.seed = seed;
  options.max_versions = journal ? 100000 : 0;
  Triangulation at_once(options), in_turn(options);
  ASSERT_EQ(at_once.insert_batch(points).vertex_of_input, in_turn.insert_batch(points).vertex_of_input);
  std::mt19937_64 random(seed);
  for (int round = 0; round < 4 && at_once.vertex_count() > 0; ++round) {
    // An insertion just before: the first victim may be the vertex it made.
    const Point2 p = random() % 2 ? points[random() % points.size()]
                                  : Point2{testing::uniform01(random), testing::uniform01(random)};
    const VertexId inserted = at_once.insert(p).vertex;
    ASSERT_EQ(inserted, in_turn.insert(p).vertex);
    std::vector<VertexId> victims = victims_of(at_once, random, round == 3);
    if (!inserted.is_none() && round % 2 == 0) victims.insert(victims.begin(), inserted);
    const auto before = slots_of(at_once);
    const std::uint64_t first_version = at_once.version();

    std::size_t live_ones = 0;
    for (const VertexId v : victims) live_ones += in_turn.remove(v) ? 1 : 0;
    ASSERT_EQ(at_once.remove_each(victims), live_ones) << "round " << round;
    ASSERT_GT(live_ones, 0u);

    ASSERT_EQ(slots_of(at_once), slots_of(in_turn)) << "round " << round;
    ASSERT_EQ(at_once.version(), in_turn.version());
    ASSERT_EQ(at_once.version(), first_version + live_ones);
    expect_same_statistics(at_once.statistics(), in_turn.statistics());
    ASSERT_EQ(at_once.vertex_count(), in_turn.vertex_count());
    const ValidationReport report = at_once.validate();
    ASSERT_TRUE(report.ok) << report.problems.front();
    if (journal) {
      for (std::uint64_t v = first_version + 1; v <= at_once.version(); ++v)
        ASSERT_EQ(at_once.changes_of_version(v), in_turn.changes_of_version(v)) << "version " << v;
      if (round == 1) {
        // Back through every removal's version, then forward again.
        const auto after = testing::triangle_set(at_once);
        ASSERT_TRUE(at_once.restore(first_version));
        ASSERT_EQ(testing::triangle_set(at_once), finite_set(before));
        ASSERT_TRUE(at_once.restore(first_version + live_ones));
        ASSERT_EQ(testing::triangle_set(at_once), after);
        // The twin too, so that their slots go on alike.
        ASSERT_TRUE(in_turn.restore(first_version));
        ASSERT_TRUE(in_turn.restore(first_version + live_ones));
        ASSERT_EQ(slots_of(at_once), slots_of(in_turn));
      }
    }
  }
}

TEST(RemoveEach, SameAsRemoveOnEachInTurn) {
  std::vector<Point2> ring = testing::points_on_circle(24);
  ring.push_back({0, 0});
  const std::vector<std::vector<Point2>> sets = {
      testing::uniform_points(400, 3),   testing::integer_grid(15, 15),      ring,
      testing::collinear_plus_one(20),   testing::ulp_perturbed_grid(14, 5), testing::points_on_circle(40),
      testing::clustered_points(300, 9), testing::gaussian_points(300, 4)};
  for (const LocateMethod method : {LocateMethod::walk, LocateMethod::history_dag})
    for (const bool journal : {true, false})
      for (std::size_t k = 0; k < sets.size(); ++k) {
        SCOPED_TRACE("set " + std::to_string(k) + (method == LocateMethod::walk ? ", walk" : ", DAG") +
                     (journal ? ", journal" : ""));
        expect_same_as_one_by_one(sets[k], method, journal, 40 + k);
      }
}

TEST(RemoveEach, NothingToRemove) {
  Triangulation t;
  t.insert_batch(testing::uniform_points(50, 1));
  const std::uint64_t version = t.version();
  EXPECT_EQ(t.remove_each({}), 0u);
  const std::vector<VertexId> none = {VertexId::none(), VertexId(1000), VertexId(kFirstFrameVertex)};
  EXPECT_EQ(t.remove_each(none), 0u);
  EXPECT_EQ(t.version(), version);
  EXPECT_EQ(t.vertex_count(), 50u);
}

}  // namespace
}  // namespace tin
