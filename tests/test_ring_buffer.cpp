// RingBuffer (core/include/tin/ring_buffer.hpp), the bounded histories'
// queue: random pushes, drops from the front and cuts at the back against
// std::deque, across growth while the items wrap around the array's end;
// and items dropped let go of what they own at once.
#include <gtest/gtest.h>

#include <deque>
#include <memory>
#include <random>
#include <string>

#include "tin/ring_buffer.hpp"

namespace tin {
namespace {

template <class T>
void expect_same(const RingBuffer<T>& ring, const std::deque<T>& model) {
  ASSERT_EQ(ring.size(), model.size());
  ASSERT_EQ(ring.empty(), model.empty());
  for (std::size_t i = 0; i < model.size(); ++i) ASSERT_EQ(ring[i], model[i]) << i;
  if (!model.empty()) {
    EXPECT_EQ(ring.front(), model.front());
    EXPECT_EQ(ring.back(), model.back());
  }
}

TEST(RingBuffer, AgreesWithADeque) {
  std::mt19937_64 random(7);
  RingBuffer<std::uint64_t> ring;
  std::deque<std::uint64_t> model;
  std::uint64_t next = 0;
  // Phases of mostly pushing, then of a steady state (one in, one out, which
  // wraps the items around the array), then of mostly dropping.
  for (const int push_percent : {90, 50, 52, 20, 75, 50}) {
    for (int step = 0; step < 3000; ++step) {
      const int roll = static_cast<int>(random() % 100);
      if (roll < push_percent) {
        ring.push_back(next);
        model.push_back(next);
        ++next;
      } else if (roll < 98 && !model.empty()) {
        ring.pop_front();
        model.pop_front();
      } else if (!model.empty()) {
        const std::size_t keep = random() % (model.size() + 1);
        ring.truncate(keep);
        model.resize(keep);
      }
      if (step % 97 == 0) expect_same(ring, model);
    }
    expect_same(ring, model);
  }
  ring.clear();
  EXPECT_TRUE(ring.empty());
  ring.push_back(5);
  EXPECT_EQ(ring.front(), 5u);
  EXPECT_EQ(ring.size(), 1u);
}

TEST(RingBuffer, GrowsWhileWrappedAround) {
  RingBuffer<std::string> ring;
  std::deque<std::string> model;
  // Sixteen items, then half dropped and refilled: the items now run past
  // the array's end, and the next push doubles it.
  for (int i = 0; i < 16; ++i) ring.push_back(std::to_string(i)), model.push_back(std::to_string(i));
  for (int i = 0; i < 8; ++i) ring.pop_front(), model.pop_front();
  for (int i = 16; i < 24; ++i) ring.push_back(std::to_string(i)), model.push_back(std::to_string(i));
  expect_same(ring, model);
  ring.push_back("24"), model.push_back("24");
  expect_same(ring, model);
  for (int i = 25; i < 100; ++i) ring.push_back(std::to_string(i)), model.push_back(std::to_string(i));
  expect_same(ring, model);
}

TEST(RingBuffer, DroppedItemsLetGoAtOnce) {
  const auto owned = std::make_shared<int>(1);
  RingBuffer<std::shared_ptr<int>> ring;
  for (int i = 0; i < 40; ++i) ring.push_back(owned);
  EXPECT_EQ(owned.use_count(), 41);
  ring.pop_front();
  ring.pop_front();
  EXPECT_EQ(owned.use_count(), 39);
  ring.truncate(30);
  EXPECT_EQ(owned.use_count(), 31);
  ring.truncate(0);
  EXPECT_EQ(owned.use_count(), 1);
  EXPECT_TRUE(ring.empty());
}

}  // namespace
}  // namespace tin
