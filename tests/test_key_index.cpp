// EditableTin's key index (editing/include/tin_editing/key_index.hpp)
// against std::unordered_map: keys short and long (past a point key's 30
// inline bytes), keys whose hashes share a home slot, erasures in every
// position of a run of colliding keys, and growth from empty.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <random>
#include <string_view>
#include <utility>
#include <vector>
#include <string>
#include <unordered_map>

#include "tin_editing/key_index.hpp"

namespace tin::editing {
namespace {

std::string random_key(std::mt19937_64& random, std::size_t range) {
  const std::size_t n = random() % range;
  // Every fourth key is long, sharing its first 30 bytes with the others.
  return random() % 4 == 0 ? std::string(30, 'k') + std::to_string(n) : std::to_string(n);
}

void expect_same(const KeyIndex& index, const std::unordered_map<std::string, VertexId>& reference,
                 std::size_t range) {
  ASSERT_EQ(index.size(), reference.size());
  for (std::size_t n = 0; n < range; ++n)
    for (const std::string& key : {std::to_string(n), std::string(30, 'k') + std::to_string(n)}) {
      const VertexId* found = index.find(key);
      const auto it = reference.find(key);
      ASSERT_EQ(found != nullptr, it != reference.end()) << key;
      if (found) {
        ASSERT_EQ(*found, it->second) << key;
      }
    }
}

TEST(KeyIndex, AgreesWithAMap) {
  for (const std::size_t range : {8u, 300u, 20000u}) {
    std::mt19937_64 random(range);
    KeyIndex index;
    std::unordered_map<std::string, VertexId> reference;
    for (int step = 0; step < 60000; ++step) {
      const std::string key = random_key(random, range);
      switch (random() % 3) {
        case 0:
        case 1: {
          const VertexId v = random() % 5 == 0 ? VertexId::none() : VertexId(static_cast<std::uint32_t>(random() % 1000));
          index.set(key, v);
          reference[key] = v;
          break;
        }
        default:
          index.erase(key);
          reference.erase(key);
      }
      if (step % 5000 == 0) expect_same(index, reference, range);
    }
    expect_same(index, reference, range);
  }
}

// A small table holds long runs of keys probing from neighbouring homes;
// erasing each one of a run, then all of them, must keep every other key
// reachable (the shift back moves only entries whose home allows it).
TEST(KeyIndex, ErasesInsideRunsOfCollidingKeys) {
  for (int victim = 0; victim < 12; ++victim) {
    KeyIndex index;
    index.reserve(12);  // 16 slots: twelve keys make long runs.
    std::unordered_map<std::string, VertexId> reference;
    for (std::uint32_t n = 0; n < 12; ++n) {
      index.set(std::to_string(n), VertexId(n));
      reference[std::to_string(n)] = VertexId(n);
    }
    index.erase(std::to_string(victim));
    reference.erase(std::to_string(victim));
    expect_same(index, reference, 12);
    for (std::uint32_t n = 0; n < 12; ++n) {
      index.erase(std::to_string((n * 5 + victim) % 12));
      reference.erase(std::to_string((n * 5 + victim) % 12));
      expect_same(index, reference, 12);
    }
    EXPECT_EQ(index.size(), 0u);
  }
}

// Two different keys with the same 31 hash bits a slot keeps (found by a
// birthday search): the keys themselves must still tell them apart.
TEST(KeyIndex, KeysWithTheSameHashBitsStayApart) {
  std::vector<std::pair<std::uint32_t, std::string>> tagged;
  for (int n = 0; n < (1 << 18); ++n) {
    const std::string key = "c" + std::to_string(n);
    tagged.push_back({static_cast<std::uint32_t>(std::hash<std::string_view>{}(key) & 0x7FFFFFFFu), key});
  }
  std::sort(tagged.begin(), tagged.end());
  std::size_t pair = 0;
  while (pair + 1 < tagged.size() && tagged[pair].first != tagged[pair + 1].first) ++pair;
  ASSERT_LT(pair + 1, tagged.size()) << "no two keys share their hash bits";
  const std::string& a = tagged[pair].second;
  const std::string& b = tagged[pair + 1].second;
  KeyIndex index;
  index.set(a, VertexId(1));
  EXPECT_EQ(index.find(b), nullptr);
  index.set(b, VertexId(2));
  EXPECT_EQ(index.size(), 2u);
  EXPECT_EQ(*index.find(a), VertexId(1));
  EXPECT_EQ(*index.find(b), VertexId(2));
  index.erase(a);
  EXPECT_EQ(index.find(a), nullptr);
  EXPECT_EQ(*index.find(b), VertexId(2));
}

TEST(KeyIndex, EmptyIndexAndClear) {
  KeyIndex index;
  EXPECT_EQ(index.find("a"), nullptr);
  index.erase("a");
  index.set("a", VertexId(3));
  index.set("", VertexId(4));
  index.set("a", VertexId(5));
  ASSERT_NE(index.find("a"), nullptr);
  EXPECT_EQ(*index.find("a"), VertexId(5));
  EXPECT_EQ(*index.find(""), VertexId(4));
  EXPECT_EQ(index.size(), 2u);
  index.clear();
  EXPECT_EQ(index.size(), 0u);
  EXPECT_EQ(index.find("a"), nullptr);
  index.set("b", VertexId(1));
  EXPECT_EQ(*index.find("b"), VertexId(1));
}

}  // namespace
}  // namespace tin::editing
