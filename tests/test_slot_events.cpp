// The change lists' bookkeeping (core/src/slot_events.hpp) against a plain
// record of every event: updates touching from one slot to a hundred (so
// both the small table and the spilled list, and the spill in the middle of
// an update), slots killed and made over and over, and frame triangles whose
// deaths are not recorded. Then last_update() of whole updates that touch
// many slots (a batch, a restore of many versions) against the meshes before
// and after.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>
#include <vector>

#include "slot_events.hpp"
#include "triangulation_fixtures.hpp"

namespace tin {
namespace {

TEST(SlotEvents, AgreeWithEveryEventRecorded) {
  std::mt19937_64 random(7);
  SlotEvents events;
  for (int update = 0; update < 3000; ++update) {
    const std::uint32_t distinct = 1 + random() % 100;
    const std::uint32_t offset = static_cast<std::uint32_t>(random() % 1000000);
    const int count = static_cast<int>(random() % (3 * distinct + 1));
    std::map<std::uint32_t, std::vector<bool>> made_by_slot;  // Every event, true for a making.
    for (int e = 0; e < count; ++e) {
      const std::uint32_t slot = offset + static_cast<std::uint32_t>(random() % distinct) * 7;
      const bool made = random() % 2 == 0;
      made_by_slot[slot].push_back(made);
      if (made)
        events.made(TriangleId(slot));
      else
        events.killed(TriangleId(slot));
    }
    // A slot holds a finite triangle now unless it is a multiple of 3.
    auto is_finite = [](TriangleId t) { return t.value() % 3 != 0; };
    std::vector<TriangleId> removed, added, expected_removed, expected_added;
    for (const auto& [slot, made] : made_by_slot) {
      if (!made.front()) expected_removed.push_back(TriangleId(slot));
      if (made.back() && is_finite(TriangleId(slot))) expected_added.push_back(TriangleId(slot));
    }
    events.take(removed, added, is_finite);
    ASSERT_EQ(removed, expected_removed) << "update " << update << ", " << distinct << " slots";
    ASSERT_EQ(added, expected_added) << "update " << update << ", " << distinct << " slots";
  }
}

TEST(SlotEvents, ClearForgetsAnUpdateCutShort) {
  SlotEvents events;
  for (std::uint32_t s = 0; s < 40; ++s) events.killed(TriangleId(s));  // Spilled.
  events.clear();
  events.made(TriangleId(5));
  std::vector<TriangleId> removed, added;
  events.take(removed, added, [](TriangleId) { return true; });
  EXPECT_TRUE(removed.empty());
  EXPECT_EQ(added, std::vector<TriangleId>{TriangleId(5)});
}

// The finite triangles slot by slot.
std::map<std::uint32_t, std::array<VertexId, 3>> finite_by_slot(const Triangulation& t) {
  std::map<std::uint32_t, std::array<VertexId, 3>> slots;
  for (std::uint32_t s = 0; s < t.triangle_slot_count(); ++s)
    if (t.is_finite(TriangleId(s))) slots[s] = {t.vertex(TriangleId(s), 0), t.vertex(TriangleId(s), 1), t.vertex(TriangleId(s), 2)};
  return slots;
}

// Old mesh - removed + added = new mesh, slot for slot, and removed names
// only slots that held a finite triangle before.
void expect_update_is_the_difference(std::map<std::uint32_t, std::array<VertexId, 3>> before,
                                     const Triangulation& t) {
  const auto after = finite_by_slot(t);
  for (TriangleId removed : t.last_update().removed) {
    ASSERT_EQ(before.count(removed.value()), 1u) << removed.value();
    before.erase(removed.value());
  }
  for (TriangleId added : t.last_update().added) before[added.value()] = after.at(added.value());
  EXPECT_EQ(before, after);
  EXPECT_TRUE(std::is_sorted(t.last_update().removed.begin(), t.last_update().removed.end()));
  EXPECT_TRUE(std::is_sorted(t.last_update().added.begin(), t.last_update().added.end()));
}

TEST(SlotEvents, LastUpdateOfLargeUpdates) {
  for (const LocateMethod locate : {LocateMethod::walk, LocateMethod::history_dag}) {
    Options options;
    options.locate = locate;
    Triangulation t(options);
    auto before = finite_by_slot(t);
    t.insert_batch(testing::uniform_points(300, 11));
    expect_update_is_the_difference(before, t);
    const std::uint64_t start = t.version();
    std::mt19937_64 random(3);
    std::vector<VertexId> live;
    for (std::uint32_t v = 0; v < t.vertex_slot_count(); ++v)
      if (t.is_live(VertexId(v))) live.push_back(VertexId(v));
    for (const Point2& p : testing::uniform_points(100, 12)) {
      const std::size_t i = random() % live.size();
      before = finite_by_slot(t);
      t.remove(live[i]);
      expect_update_is_the_difference(before, t);
      before = finite_by_slot(t);
      live[i] = t.insert(p).vertex;
      expect_update_is_the_difference(before, t);
    }
    for (const std::uint64_t target : {start + 150, start + 3, start + 200, start}) {
      before = finite_by_slot(t);
      ASSERT_TRUE(t.restore(target));
      expect_update_is_the_difference(before, t);
    }
  }
}

}  // namespace
}  // namespace tin
