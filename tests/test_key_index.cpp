// EditableTin's key index (editing/include/tin_editing/key_index.hpp)
// against std::unordered_map: keys short (held whole in a slot) and long
// (past a point key's 30 inline bytes), held by their vertex or spelled
// out, keys whose hashes share a home slot or all 31 bits a slot keeps,
// erasures in every position of a run of colliding keys, a key moving
// between its vertex and its spelling, growth from empty, and the whole
// index set at once.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "tin_editing/key_index.hpp"

namespace tin::editing {
namespace {

// Vertex 2n is named std::to_string(n), vertex 2n + 1 the long key of n,
// which shares its first 30 bytes with every other long key.
std::string long_key(std::size_t n) { return std::string(30, 'k') + std::to_string(n); }
std::string key_of_vertex(VertexId v) {
  return v.value() % 2 == 0 ? std::to_string(v.value() / 2) : long_key(v.value() / 2);
}
VertexId vertex_named(std::size_t n, bool long_one) { return VertexId(static_cast<std::uint32_t>(2 * n + long_one)); }

// The index's key_of: the names above, counted, so that a test can see the
// index asks for a vertex's key only where a tag agrees.
// The index compares each key it is given before it asks for the next.
struct Names {
  mutable std::string last;
  mutable std::size_t asked = 0;
  std::string_view operator()(VertexId v) const {
    ++asked;
    last = key_of_vertex(v);
    return last;
  }
};

void expect_same(const KeyIndex& index, const std::unordered_map<std::string, VertexId>& reference,
                 std::size_t range, const Names& names) {
  ASSERT_EQ(index.size(), reference.size());
  for (std::size_t n = 0; n < range; ++n)
    for (const std::string& key : {std::to_string(n), long_key(n)}) {
      const std::optional<VertexId> found = index.find(key, names);
      const auto it = reference.find(key);
      ASSERT_EQ(found.has_value(), it != reference.end()) << key;
      if (found) {
        ASSERT_EQ(*found, it->second) << key;
      }
    }
}

TEST(KeyIndex, AgreesWithAMap) {
  for (const std::size_t range : {8u, 300u, 20000u}) {
    std::mt19937_64 random(range);
    KeyIndex index;
    Names names;
    std::unordered_map<std::string, VertexId> reference;
    for (int step = 0; step < 60000; ++step) {
      const std::size_t n = random() % range;
      const bool long_one = random() % 4 == 0;
      const std::string key = long_one ? long_key(n) : std::to_string(n);
      switch (random() % 4) {
        case 0:
        case 1:
          index.set_named(key, vertex_named(n, long_one), names);
          reference[key] = vertex_named(n, long_one);
          break;
        case 2: {
          // Spelled: naming no point, or a vertex whose key the owner does not keep.
          const VertexId v =
              random() % 2 == 0 ? VertexId::none() : VertexId(static_cast<std::uint32_t>(1000000 + random() % 1000));
          index.set_spelled(key, v, names);
          reference[key] = v;
          break;
        }
        default:
          index.erase(key, names);
          reference.erase(key);
      }
      if (step % 5000 == 0) expect_same(index, reference, range, names);
    }
    expect_same(index, reference, range, names);
  }
}

// The editor's whole index at once (set_named_each, its slots fetched ahead)
// is the index that set_named() on each key in turn makes, also over keys
// there already (spelled out, naming no point), which become named.
TEST(KeyIndex, SettingEachAtOnceIsSettingEachInTurn) {
  for (const std::size_t range : {1u, 20u, 30000u}) {
    Names names;
    std::vector<VertexId> vertices;
    std::mt19937_64 random(range);
    for (std::size_t n = 0; n < range; ++n)
      if (random() % 3 != 0) vertices.push_back(vertex_named(n, random() % 4 == 0));
    std::shuffle(vertices.begin(), vertices.end(), random);
    KeyIndex one_by_one, at_once;
    std::unordered_map<std::string, VertexId> reference;
    for (std::size_t n = 0; n < range; n += 5) {  // Keys there before, spelled.
      for (KeyIndex* index : {&one_by_one, &at_once}) index->set_spelled(std::to_string(n), VertexId::none(), names);
      reference[std::to_string(n)] = VertexId::none();
    }
    for (const VertexId v : vertices) {
      one_by_one.set_named(key_of_vertex(v), v, names);
      reference[key_of_vertex(v)] = v;
    }
    std::vector<std::string> keys;
    for (const VertexId v : vertices) keys.push_back(key_of_vertex(v));
    at_once.set_named_each(
        vertices.size(), [&](std::size_t i) { return std::string_view(keys[i]); },
        [&](std::size_t i) { return vertices[i]; }, names);
    expect_same(one_by_one, reference, range, names);
    expect_same(at_once, reference, range, names);
  }
}

// A small table holds long runs of keys probing from neighbouring homes;
// erasing each one of a run, then all of them, must keep every other key
// reachable (the shift back moves only slots whose home allows it). Every
// third key is spelled, so that shifted slots keep their spelled entries.
TEST(KeyIndex, ErasesInsideRunsOfCollidingKeys) {
  Names names;
  for (int victim = 0; victim < 12; ++victim) {
    KeyIndex index;
    index.reserve(12);  // 16 slots: twelve keys make long runs.
    std::unordered_map<std::string, VertexId> reference;
    for (std::uint32_t n = 0; n < 12; ++n) {
      const VertexId v = n % 3 == 0 ? VertexId(5000 + n) : vertex_named(n, false);
      if (n % 3 == 0)
        index.set_spelled(std::to_string(n), v, names);
      else
        index.set_named(std::to_string(n), v, names);
      reference[std::to_string(n)] = v;
    }
    index.erase(std::to_string(victim), names);
    reference.erase(std::to_string(victim));
    expect_same(index, reference, 12, names);
    for (std::uint32_t n = 0; n < 12; ++n) {
      index.erase(std::to_string((n * 5 + victim) % 12), names);
      reference.erase(std::to_string((n * 5 + victim) % 12));
      expect_same(index, reference, 12, names);
    }
    EXPECT_EQ(index.size(), 0u);
  }
}

// Two different keys with the same 31 hash bits (found by a birthday
// search), short ones (held whole in their slots) and long ones: the keys
// themselves, in the slot, a vertex's or spelled, must still tell them
// apart, and the index asks for a vertex's key only for a long key whose
// tag agrees.
std::pair<std::string, std::string> keys_with_the_same_tag(const std::function<std::string(std::size_t)>& key_of_number) {
  std::vector<std::pair<std::uint32_t, std::size_t>> tagged;
  for (std::size_t n = 0; n < (1 << 18); ++n)
    tagged.push_back({KeyIndex::tag_of(key_of_number(n)) & 0x7FFFFFFFu, n});
  std::sort(tagged.begin(), tagged.end());
  std::size_t pair = 0;
  while (pair + 1 < tagged.size() && tagged[pair].first != tagged[pair + 1].first) ++pair;
  if (pair + 1 == tagged.size()) return {};
  return {key_of_number(tagged[pair].second), key_of_number(tagged[pair + 1].second)};
}

TEST(KeyIndex, KeysWithTheSameHashBitsStayApart) {
  for (const bool long_keys : {false, true}) {
    const auto [key_a, key_b] =
        keys_with_the_same_tag([&](std::size_t n) { return long_keys ? long_key(n) : std::to_string(n); });
    ASSERT_FALSE(key_a.empty()) << "no two keys share their hash bits";
    ASSERT_EQ(key_a.size() <= 7, !long_keys);
    // Vertices whose keys (Names) are key_a and key_b.
    auto vertex_of_key = [&](const std::string& key) {
      const std::size_t n = std::stoul(long_keys ? key.substr(30) : key);
      return vertex_named(n, long_keys);
    };
    const VertexId a = vertex_of_key(key_a), b = vertex_of_key(key_b);
    for (const bool spell_a : {false, true}) {
      SCOPED_TRACE(std::string(long_keys ? "long keys" : "short keys") + (spell_a ? ", a spelled" : ""));
      KeyIndex index;
      Names names;
      if (spell_a)
        index.set_spelled(key_a, a, names);
      else
        index.set_named(key_a, a, names);
      names.asked = 0;
      EXPECT_EQ(index.find(key_b, names), std::nullopt);
      // The tags agree: a's key is read to tell b from it, unless it is in the slot or spelled.
      EXPECT_EQ(names.asked, long_keys && !spell_a ? 1u : 0u);
      index.set_named(key_b, b, names);
      EXPECT_EQ(index.size(), 2u);
      names.asked = 0;
      EXPECT_EQ(index.find(key_a, names), a);
      EXPECT_EQ(index.find(key_b, names), b);
      if (!long_keys) {
        EXPECT_EQ(names.asked, 0u);
      }
      index.erase(key_a, names);
      EXPECT_EQ(index.find(key_a, names), std::nullopt);
      EXPECT_EQ(index.find(key_b, names), b);
    }
  }
}

// Keys of 0 to 7 bytes are held whole in the slot, 8 and more are not: keys
// that differ only in length, or in a zero byte, or that agree on their
// first 7 bytes, stay apart, and only the long ones ask for a vertex's key.
TEST(KeyIndex, ShortKeysAreComparedInTheirSlots) {
  const std::vector<std::string> keys = {"",
                                         std::string(1, '\0'),
                                         std::string(2, '\0'),
                                         "a",
                                         std::string("a\0", 2),
                                         "ab",
                                         "abcdefg",
                                         "abcdefgh",
                                         "abcdefgi",
                                         "abcdefghi",
                                         std::string(7, '\xff'),
                                         std::string(8, '\xff')};
  // Vertex k is named keys[k].
  struct Listed {
    const std::vector<std::string>* keys;
    mutable std::size_t asked = 0;
    std::string_view operator()(VertexId v) const {
      ++asked;
      return (*keys)[v.value()];
    }
  } listed{&keys};
  KeyIndex index;
  for (std::uint32_t k = 0; k < keys.size(); ++k) index.set_named(keys[k], VertexId(k), listed);
  ASSERT_EQ(index.size(), keys.size());
  for (std::uint32_t k = 0; k < keys.size(); ++k) {
    listed.asked = 0;
    EXPECT_EQ(index.find(keys[k], listed), VertexId(k)) << k;
    if (keys[k].size() <= 7) {
      EXPECT_EQ(listed.asked, 0u) << k;
    }
  }
  const std::vector<std::string> absent = {"b", "abcdef", "abcdefgj", std::string(3, '\0'), std::string("a\0\0", 3)};
  for (const std::string& key : absent)
    EXPECT_EQ(index.find(key, listed), std::nullopt) << key.size();
  for (std::uint32_t k = 0; k < keys.size(); k += 2) index.erase(keys[k], listed);
  for (std::uint32_t k = 0; k < keys.size(); ++k)
    EXPECT_EQ(index.find(keys[k], listed), k % 2 == 0 ? std::nullopt : std::optional<VertexId>(VertexId(k))) << k;
}

// A key goes from its vertex to its spelling and back (a point hidden, then
// back under its key, over an adopted TIN), and spelled entries are reused.
TEST(KeyIndex, AKeyMovesBetweenItsVertexAndItsSpelling) {
  KeyIndex index;
  Names names;
  for (int round = 0; round < 3; ++round) {
    for (std::size_t n = 0; n < 100; ++n) index.set_named(std::to_string(n), vertex_named(n, false), names);
    for (std::size_t n = 0; n < 100; n += 2) index.set_spelled(std::to_string(n), VertexId::none(), names);
    for (std::size_t n = 0; n < 100; n += 4) index.set_named(std::to_string(n), vertex_named(n, false), names);
    EXPECT_EQ(index.size(), 100u);
    for (std::size_t n = 0; n < 100; ++n)
      EXPECT_EQ(index.find(std::to_string(n), names), n % 4 == 2 ? VertexId::none() : vertex_named(n, false)) << n;
    for (std::size_t n = 0; n < 100; n += 3) index.erase(std::to_string(n), names);
    for (std::size_t n = 0; n < 100; ++n) {
      const std::optional<VertexId> found = index.find(std::to_string(n), names);
      if (n % 3 == 0)
        EXPECT_EQ(found, std::nullopt) << n;
      else
        EXPECT_EQ(found, n % 4 == 2 ? VertexId::none() : vertex_named(n, false)) << n;
    }
  }
}

TEST(KeyIndex, EmptyIndexAndClear) {
  KeyIndex index;
  Names names;
  EXPECT_EQ(index.find("a", names), std::nullopt);
  index.erase("a", names);
  index.set_spelled("a", VertexId(3), names);
  index.set_spelled("", VertexId(4), names);
  index.set_spelled("a", VertexId(5), names);
  EXPECT_EQ(index.find("a", names), VertexId(5));
  EXPECT_EQ(index.find("", names), VertexId(4));
  EXPECT_EQ(index.size(), 2u);
  index.set_named("0", vertex_named(0, false), names);
  EXPECT_EQ(index.size(), 3u);
  index.clear();
  EXPECT_EQ(index.size(), 0u);
  EXPECT_EQ(index.find("a", names), std::nullopt);
  EXPECT_EQ(index.find("0", names), std::nullopt);
  index.set_spelled("b", VertexId(1), names);
  EXPECT_EQ(index.find("b", names), VertexId(1));
}

}  // namespace
}  // namespace tin::editing
