// The core's slot arrays (core/include/tin/slot_array.hpp): random edits
// against std::vector, storage adopted and released without a copy, and
// lending a stretch of storage, the way a batch built in halves lends the
// tail of the whole's arrays to its right half.
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include "tin/ids.hpp"
#include "tin/slot_array.hpp"
#include "tin/triangulation.hpp"

namespace tin {
namespace {

void expect_same(const SlotArray<std::uint32_t>& slots, const std::vector<std::uint32_t>& reference) {
  ASSERT_EQ(slots.size(), reference.size());
  ASSERT_EQ(slots.empty(), reference.empty());
  for (std::size_t i = 0; i < reference.size(); ++i) ASSERT_EQ(slots[i], reference[i]) << i;
}

TEST(SlotArray, BehavesAsAVector) {
  std::mt19937_64 random(5);
  SlotArray<std::uint32_t> slots;
  std::vector<std::uint32_t> reference;
  for (int step = 0; step < 20000; ++step) {
    const auto value = static_cast<std::uint32_t>(random());
    switch (random() % 8) {
      case 0:
      case 1:
      case 2:
        slots.push_back(value);
        reference.push_back(value);
        break;
      case 3:
        if (!reference.empty()) slots.pop_back(), reference.pop_back();
        break;
      case 4: {
        // Shrinking then growing again must not bring back stale slots.
        const std::size_t count = random() % (reference.size() + 40);
        slots.resize(count);
        reference.resize(count);
        break;
      }
      case 5: {
        const std::size_t count = random() % 50;
        slots.assign(count, value);
        reference.assign(count, value);
        break;
      }
      case 6: {
        const std::vector<std::uint32_t> more(random() % 30, value);
        slots.append(more);
        reference.insert(reference.end(), more.begin(), more.end());
        break;
      }
      default:
        if (random() % 50 == 0) slots.clear(), reference.clear();
        slots.reserve(random() % 100);
    }
    if (!reference.empty()) {
      ASSERT_EQ(slots.back(), reference.back());
    }
    if (step % 97 == 0) expect_same(slots, reference);
  }
  expect_same(slots, reference);
}

TEST(SlotArray, AdoptsAndReleasesAVectorWithoutACopy) {
  std::vector<std::uint32_t> values = {4, 5, 6};
  const std::uint32_t* storage = values.data();
  SlotArray<std::uint32_t> slots(std::move(values));
  EXPECT_EQ(slots.data(), storage);
  expect_same(slots, {4, 5, 6});
  slots.pop_back();
  SlotArray<std::uint32_t> moved(std::move(slots));
  EXPECT_TRUE(slots.empty());
  const std::vector<std::uint32_t> released = std::move(moved).release();
  EXPECT_EQ(released.data(), storage);
  EXPECT_EQ(released, (std::vector<std::uint32_t>{4, 5}));
  EXPECT_TRUE(moved.empty());
}

TEST(SlotArray, LendsSlotsInUse) {
  SlotArray<std::uint32_t> owner;
  for (std::uint32_t i = 0; i < 10; ++i) owner.push_back(i);
  SlotArray<std::uint32_t> borrowed = owner.lend(6, 4);
  expect_same(borrowed, {6, 7, 8, 9});
  borrowed[0] = 60;
  EXPECT_EQ(owner[6], 60u);
  EXPECT_THROW(borrowed.push_back(1), std::length_error);  // Its stretch is full.
  EXPECT_THROW(owner.push_back(1), std::length_error);     // It would grow while slots are out.
  EXPECT_THROW(owner.reserve(1000), std::length_error);
  EXPECT_THROW(std::move(owner).release(), std::logic_error);
  owner.take_back(std::move(borrowed));
  EXPECT_TRUE(borrowed.empty());
  expect_same(owner, {0, 1, 2, 3, 4, 5, 60, 7, 8, 9});
  owner.push_back(10);
  EXPECT_EQ(owner.size(), 11u);
}

// With either allocator: std::allocator builds a stretch lent beyond the
// end value-initialized, LentSlotAllocator leaves it unbuilt; the borrower
// writes each slot before it reads it, and the gap is filled with none.
template <class Allocator>
void lend_beyond_the_end_and_take_back() {
  SlotArray<TriangleId, Allocator> owner;
  owner.push_back(TriangleId(1));
  SlotArray<TriangleId, Allocator> borrowed = owner.lend(5, 3);
  EXPECT_TRUE(borrowed.empty());
  const TriangleId* stretch = borrowed.data();
  // The lender still grows up to the lent offset, and no further.
  for (std::uint32_t i = 2; i <= 5; ++i) owner.push_back(TriangleId(i));
  EXPECT_THROW(owner.push_back(TriangleId(6)), std::length_error);
  EXPECT_THROW(owner.resize(6), std::length_error);
  owner.pop_back();  // Slot 4 of the lender ends unused: after take_back it holds none.
  for (std::uint32_t i = 50; i < 53; ++i) borrowed.push_back(TriangleId(i));
  EXPECT_THROW(borrowed.push_back(TriangleId(53)), std::length_error);
  EXPECT_EQ(borrowed.data(), stretch);  // It never moved.
  borrowed.pop_back();
  // Moving the lender keeps the stretch where it is.
  SlotArray<TriangleId, Allocator> lender(std::move(owner));
  EXPECT_THROW(lender.lend(10, 1), std::logic_error);  // One stretch at a time.
  SlotArray<TriangleId, Allocator> stranger;
  stranger.push_back(TriangleId(7));
  EXPECT_THROW(lender.take_back(std::move(stranger)), std::logic_error);
  lender.take_back(std::move(borrowed));
  ASSERT_EQ(lender.size(), 7u);
  const TriangleId expected[] = {TriangleId(1), TriangleId(2),      TriangleId(3), TriangleId(4),
                                 TriangleId::none(), TriangleId(50), TriangleId(51)};
  for (std::size_t i = 0; i < 7; ++i) EXPECT_EQ(lender[i], expected[i]) << i;
  EXPECT_EQ(lender.data() + 5, stretch);
  lender.push_back(TriangleId(8));  // Free to grow again.
  EXPECT_EQ(lender[7], TriangleId(8));
}

TEST(SlotArray, LendsStorageBeyondItsEndAndTakesItBack) {
  lend_beyond_the_end_and_take_back<std::allocator<TriangleId>>();
  lend_beyond_the_end_and_take_back<LentSlotAllocator<TriangleId>>();
}

// LentSlotAllocator differs from std::allocator only for the tag: a vector
// with it value-initializes, copies and moves as usual.
TEST(SlotArray, ALentSlotVectorIsAVectorOtherwise) {
  Triangulation::TriangleSlots slots(3);
  for (const auto& record : slots)
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(record.vertices[i].is_none() && record.neighbours[i].is_none());
  slots.resize(5, {{VertexId(1), VertexId(2), VertexId(3)}, {TriangleId(4), TriangleId(5), TriangleId(6)}});
  const Triangulation::TriangleSlots copy = slots;
  ASSERT_EQ(copy.size(), 5u);
  EXPECT_TRUE(copy[2].vertices[0].is_none());
  EXPECT_EQ(copy[4].neighbours[2], TriangleId(6));
  SlotArray<Triangulation::TriangleRecord, LentSlotAllocator<Triangulation::TriangleRecord>> adopted(std::move(slots));
  EXPECT_EQ(adopted.size(), 5u);
  EXPECT_EQ(std::move(adopted).release()[3].vertices[1], VertexId(2));
}

TEST(SlotArray, RefusesAStretchAcrossTheEndOfTheSlotsInUse) {
  SlotArray<std::uint32_t> owner;
  owner.resize(4);
  EXPECT_THROW(owner.lend(2, 4), std::logic_error);
  SlotArray<std::uint32_t> borrowed = owner.lend(0, 2);
  EXPECT_THROW(borrowed.lend(0, 1), std::logic_error);  // A borrower lends nothing.
  EXPECT_THROW(borrowed.reserve(10), std::length_error);
  owner.take_back(std::move(borrowed));
}

}  // namespace
}  // namespace tin
