// Triangulation::open_slots() and the slot watch: a triangulation stored as
// its slots and opened again is the same triangulation (same handles, same
// triangles in the same slots), edits on it give what edits on the original
// give, a store that rewrites only the watched slots stays an exact copy, and
// slots that are not a triangulation are refused with the reason.
#include <gtest/gtest.h>

#include <random>

#include "triangulation_fixtures.hpp"

namespace tin {
namespace {

// What a store keeps: per vertex slot the point and elevation, per triangle
// slot its record (corners and neighbours; none throughout for a dead slot).
struct Slots {
  using Record = Triangulation::TriangleRecord;
  std::vector<Point2> points;
  std::vector<double> elevations;
  Triangulation::TriangleSlots records;

  static Record dead() {
    return {{VertexId::none(), VertexId::none(), VertexId::none()}, {TriangleId::none(), TriangleId::none(), TriangleId::none()}};
  }
  static Record record_of(const Triangulation& t, std::uint32_t s) {
    const TriangleId id(s);
    if (!t.is_live(id)) return dead();
    return {{t.vertex(id, 0), t.vertex(id, 1), t.vertex(id, 2)}, {t.neighbour(id, 0), t.neighbour(id, 1), t.neighbour(id, 2)}};
  }
  static Slots of(const Triangulation& t) {
    Slots slots;
    for (std::uint32_t v = 0; v < t.vertex_slot_count(); ++v)
      slots.points.push_back(t.point(VertexId(v))), slots.elevations.push_back(t.elevation(VertexId(v)));
    for (std::uint32_t s = 0; s < t.triangle_slot_count(); ++s) slots.records.push_back(record_of(t, s));
    return slots;
  }
  // What a store that writes only appended vertex slots and watched triangle slots does.
  void follow(Triangulation& t) {
    for (std::uint32_t v = std::uint32_t(points.size()); v < t.vertex_slot_count(); ++v)
      points.push_back(t.point(VertexId(v))), elevations.push_back(t.elevation(VertexId(v)));
    records.resize(t.triangle_slot_count(), dead());
    for (TriangleId s : t.take_written_slots()) records[s.value()] = record_of(t, s.value());
  }
  std::optional<Triangulation> open(Options options, std::string* problem = nullptr) const {
    return Triangulation::open_slots(options, points, elevations, records, problem);
  }
};

bool same_record(const Triangulation::TriangleRecord& a, const Triangulation::TriangleRecord& b) {
  return a.vertices == b.vertices && a.neighbours == b.neighbours;
}

Options with(LocateMethod method) {
  Options options;
  options.locate = method;
  options.seed = 11;
  return options;
}

using testing::live_vertices;

void expect_same(const Triangulation& a, const Triangulation& b) {
  ASSERT_EQ(a.vertex_slot_count(), b.vertex_slot_count());
  EXPECT_EQ(a.vertex_count(), b.vertex_count());
  EXPECT_EQ(testing::triangle_set(a), testing::triangle_set(b));
  for (std::uint32_t v = 0; v < a.vertex_slot_count(); ++v) {
    EXPECT_EQ(a.is_live(VertexId(v)), b.is_live(VertexId(v)));
    EXPECT_EQ(a.elevation(VertexId(v)), b.elevation(VertexId(v)));
  }
}

// The same random edits on both: insertions of fresh points and removals of
// the same live handles.
void edit_both(Triangulation& a, Triangulation& b, std::mt19937_64& random, int edits,
               const std::vector<Point2>& pool) {
  for (int k = 0; k < edits; ++k) {
    const std::vector<VertexId> live = live_vertices(a);
    if (random() % 2 == 0 && !live.empty()) {
      const VertexId v = live[random() % live.size()];
      ASSERT_TRUE(a.remove(v));
      ASSERT_TRUE(b.remove(v));
    } else {
      const Point2 p = pool[random() % pool.size()];
      const InsertResult ra = a.insert(p, double(k)), rb = b.insert(p, double(k));
      ASSERT_EQ(ra.inserted, rb.inserted);
      ASSERT_EQ(ra.vertex, rb.vertex);
    }
  }
}

class StoredSlots : public ::testing::TestWithParam<LocateMethod> {};

TEST_P(StoredSlots, OpensTheSameTriangulationAndEditsAlike) {
  const LocateMethod method = GetParam();
  std::mt19937_64 random(5);
  for (const auto& points : {testing::uniform_points(3000, 3), testing::integer_grid(40, 40),
                             testing::points_on_circle(64), testing::collinear_plus_one(50),
                             testing::ulp_perturbed_grid(20, 9)}) {
    Triangulation original(with(method));
    std::vector<double> z(points.size());
    for (std::size_t i = 0; i < z.size(); ++i) z[i] = double(i) * 0.5;
    original.insert_batch(points, z);
    // Dead slots in both arrays: remove a tenth of the points first.
    const std::vector<VertexId> live = live_vertices(original);
    for (std::size_t k = 0; k < live.size(); k += 10) ASSERT_TRUE(original.remove(live[k]));

    std::string problem;
    std::optional<Triangulation> opened = Slots::of(original).open(with(method), &problem);
    ASSERT_TRUE(opened) << problem;
    ASSERT_TRUE(opened->validate().ok);
    expect_same(original, *opened);
    ASSERT_EQ(opened->triangle_slot_count(), original.triangle_slot_count());
    for (std::uint32_t s = 0; s < original.triangle_slot_count(); ++s)
      ASSERT_TRUE(same_record(Slots::record_of(*opened, s), Slots::record_of(original, s))) << "slot " << s;
    EXPECT_EQ(opened->version(), 0u);
    EXPECT_EQ(opened->oldest_version(), 0u);

    edit_both(original, *opened, random, 200, testing::uniform_points(500, 17));
    ASSERT_TRUE(opened->validate().ok);
    expect_same(original, *opened);
    // The opened one's history starts at the opening.
    ASSERT_TRUE(opened->restore(0));
    ASSERT_TRUE(opened->validate().ok);
    expect_same(*Slots::of(original).open(with(method)), original);
  }
}

TEST_P(StoredSlots, AStoreOfTheWatchedSlotsStaysAnExactCopy) {
  std::mt19937_64 random(8);
  Triangulation tin(with(GetParam()));
  tin.insert_batch(testing::uniform_points(2000, 21));
  Slots store = Slots::of(tin);
  tin.set_slot_watch(true);
  const std::vector<Point2> pool = testing::uniform_points(3000, 22);
  for (int round = 0; round < 60; ++round) {
    const std::vector<VertexId> live = live_vertices(tin);
    const int kind = int(random() % 4);
    if (kind == 0 && !live.empty()) {
      ASSERT_TRUE(tin.remove(live[random() % live.size()]));
    } else if (kind == 1 && tin.version() > tin.oldest_version()) {
      ASSERT_TRUE(tin.undo(1 + random() % std::min<std::uint64_t>(3, tin.version() - tin.oldest_version())));
    } else if (kind == 2 && tin.newest_version() > tin.version()) {
      ASSERT_TRUE(tin.redo(1));
    } else {
      tin.insert(pool[random() % pool.size()], 1.0);
    }
    store.follow(tin);
    const Slots exact = Slots::of(tin);
    ASSERT_EQ(store.records.size(), exact.records.size());
    for (std::size_t s = 0; s < exact.records.size(); ++s)
      ASSERT_TRUE(same_record(store.records[s], exact.records[s])) << "round " << round << ", slot " << s;
    ASSERT_EQ(store.points.size(), exact.points.size());
  }
  std::optional<Triangulation> opened = store.open(with(GetParam()));
  ASSERT_TRUE(opened);
  expect_same(tin, *opened);
}

INSTANTIATE_TEST_SUITE_P(Methods, StoredSlots,
                         ::testing::Values(LocateMethod::walk, LocateMethod::history_dag, LocateMethod::bucketing));

TEST(StoredSlots, OpensTheEmptyAndTinyTriangulations) {
  for (std::size_t n : {0u, 1u, 2u, 3u}) {
    Triangulation tin(with(LocateMethod::walk));
    tin.insert_batch(testing::uniform_points(n, 4));
    std::string problem;
    std::optional<Triangulation> opened = Slots::of(tin).open(with(LocateMethod::walk), &problem);
    ASSERT_TRUE(opened) << n << ": " << problem;
    ASSERT_TRUE(opened->validate().ok);
    expect_same(tin, *opened);
    opened->insert({0.25, 0.75});
    ASSERT_TRUE(opened->validate().ok);
  }
}

TEST(StoredSlots, RefusesSlotsThatAreNotATriangulation) {
  Triangulation tin(with(LocateMethod::walk));
  tin.insert_batch(testing::uniform_points(200, 6));
  const Slots good = Slots::of(tin);
  std::uint32_t finite = 0;
  while (!tin.is_finite(TriangleId(finite))) ++finite;
  auto refused = [&](const Slots& slots) {
    std::string problem;
    EXPECT_FALSE(slots.open(with(LocateMethod::walk), &problem));
    return problem;
  };
  {
    Slots s = good;
    std::swap(s.records[finite].vertices[0], s.records[finite].vertices[1]);
    EXPECT_EQ(refused(s), "triangle slot " + std::to_string(finite) + " is not counter-clockwise");
  }
  {
    Slots s = good;
    s.records[finite].vertices[2] = VertexId(std::uint32_t(s.points.size()));
    EXPECT_EQ(refused(s), "triangle slot " + std::to_string(finite) + " has an invalid or repeated corner");
  }
  {
    Slots s = good;  // A hole: the slot's neighbours still name it.
    s.records[finite] = Slots::dead();
    EXPECT_NE(refused(s).find("has a dead or missing neighbour " + std::to_string(finite)), std::string::npos);
  }
  {
    Slots s = good;  // A neighbour that does not name the slot back.
    const TriangleId other = s.records[finite].neighbours[0];
    s.records[finite].neighbours[0] = s.records[finite].neighbours[1];
    s.records[finite].neighbours[1] = other;
    EXPECT_NE(refused(s).find("disagree about their shared edge"), std::string::npos);
  }
  {
    Slots s = good;  // A second copy of a triangle: its neighbours do not name it.
    s.records.push_back(s.records[finite]);
    EXPECT_NE(refused(s).find("disagree about their shared edge"), std::string::npos);
  }
  {
    Slots s = good;
    s.records[finite].neighbours[2] = TriangleId(std::uint32_t(s.records.size() + 7));
    EXPECT_EQ(refused(s), "triangle slot " + std::to_string(finite) + " has a dead or missing neighbour " +
                              std::to_string(s.records.size() + 7));
  }
  {
    Slots s = good;
    s.points[tin.vertex(TriangleId(finite), 0).value()].x = std::nan("");
    EXPECT_EQ(refused(s), "vertex slot " + std::to_string(tin.vertex(TriangleId(finite), 0).value()) +
                              " has a non-finite point");
  }
  {
    Slots s = good;
    s.elevations.pop_back();
    EXPECT_EQ(refused(s), "200 vertex slots but 199 elevations");
  }
}

}  // namespace
}  // namespace tin
