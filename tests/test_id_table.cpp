// The id table of `tin replay` (cli/id_table.hpp) against std::unordered_map,
// with 4-byte values (20 inline bytes a slot) and 8-byte ones (16): short
// ids, ids longer than a slot's inline bytes that share those bytes, the
// empty id, ids with zero bytes, and growth far past the expected size.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <unordered_map>

#include "id_table.hpp"

namespace tin {
namespace {

std::string random_id(std::mt19937_64& random) {
  const std::size_t length = random() % 4 == 0 ? 20 + random() % 30 : random() % 21;
  // Long ids share their first 20 bytes often, so that the rest decides.
  std::string id = length > 20 ? std::string(20, 'p') : std::string();
  while (id.size() < length) id += static_cast<char>(random() % 3 == 0 ? '\0' + random() % 4 : 'a' + random() % 3);
  return id;
}

template <class Value>
class IdTableOf : public testing::Test {};
using Values = testing::Types<std::uint32_t, std::uint64_t>;
TYPED_TEST_SUITE(IdTableOf, Values);

TYPED_TEST(IdTableOf, AgreesWithAMap) {
  using Value = TypeParam;
  for (std::size_t expected : {0u, 1u, 100u, 5000u}) {
    std::mt19937_64 random(expected + 1);
    cli::IdTable<Value> table(expected);
    std::unordered_map<std::string, std::pair<Value, std::uint32_t>> reference;  // id: value, entry
    for (int step = 0; step < 40000; ++step) {
      const std::string id = random_id(random);
      if (random() % 2 == 0) {
        const Value value = static_cast<Value>(random());
        const auto [stored, entry] = table.insert(id, value);
        const auto [it, fresh] = reference.try_emplace(id, value, static_cast<std::uint32_t>(reference.size()));
        ASSERT_EQ(*stored, it->second.first) << "step " << step;
        ASSERT_EQ(entry, it->second.second) << "step " << step;
        if (!fresh && random() % 2 == 0) *stored = it->second.first = static_cast<Value>(random());
      } else {
        const Value* found = table.find(id);
        const auto it = reference.find(id);
        ASSERT_EQ(found != nullptr, it != reference.end()) << "step " << step;
        ASSERT_EQ(table.entry_of(id), found ? it->second.second : cli::IdTable<Value>::kNone) << "step " << step;
        if (found) {
          ASSERT_EQ(*found, it->second.first) << "step " << step;
        }
      }
    }
    ASSERT_EQ(table.size(), reference.size());
    for (const auto& [id, value_entry] : reference) {
      EXPECT_EQ(table.key(value_entry.second), id);
      EXPECT_EQ(table.entry_of(id), value_entry.second);
      ASSERT_NE(table.find(id), nullptr);
      EXPECT_EQ(*table.find(id), value_entry.first);
    }
  }
}

TYPED_TEST(IdTableOf, TheEmptyIdAndPrefixes) {
  cli::IdTable<TypeParam> table(4);
  const std::string long_id(25, 'x');
  EXPECT_EQ(table.find(""), nullptr);
  EXPECT_EQ(table.insert("", 7).second, 0u);
  EXPECT_EQ(table.insert(long_id, 8).second, 1u);
  EXPECT_EQ(table.insert(long_id.substr(0, 20), 9).second, 2u);
  EXPECT_EQ(table.insert(std::string("a\0b", 3), 10).second, 3u);
  EXPECT_EQ(table.insert(long_id.substr(0, 16), 11).second, 4u);
  EXPECT_EQ(*table.find(""), 7u);
  EXPECT_EQ(*table.find(long_id), 8u);
  EXPECT_EQ(*table.find(long_id.substr(0, 20)), 9u);
  EXPECT_EQ(*table.find(long_id.substr(0, 16)), 11u);
  EXPECT_EQ(table.find(long_id.substr(0, 17)), nullptr);
  EXPECT_EQ(table.find(long_id.substr(0, 24)), nullptr);
  EXPECT_EQ(table.find(long_id + "x"), nullptr);
  EXPECT_EQ(*table.find(std::string("a\0b", 3)), 10u);
  EXPECT_EQ(table.find("a"), nullptr);
  EXPECT_EQ(table.key(1), long_id);
  EXPECT_EQ(table.key(3), std::string("a\0b", 3));
  EXPECT_EQ(*table.insert("", 99).first, 7u);  // An existing id keeps its value.
}

}  // namespace
}  // namespace tin
