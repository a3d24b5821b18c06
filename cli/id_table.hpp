// A hash table from the point ids of an edit script (`tin replay`) to one
// small value each, laid out for a million ids looked up once a command.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <functional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace tin::cli {

// Open addressing with linear probing over 32-byte slots, at most three
// quarters full (two slots a cache line: the next probe is mostly there).
// A slot holds the value, the id's entry number and length, and its first
// bytes (20 beside a 4-byte value, 16 beside an 8-byte one), so that a
// lookup of a short id (survey point numbers and names are) reads one slot,
// where a node-based map reads a bucket and then a node. Every id is also kept once in an arena in the order ids were made,
// for key(); the arena serves the comparison of longer ids and the rehash.
template <class Value>
class IdTable {
  static_assert(sizeof(Value) <= 8 && std::is_trivially_copyable_v<Value>);

 public:
  static constexpr std::uint32_t kNone = 0xFFFFFFFFu;

  explicit IdTable(std::size_t expected_ids) {
    std::size_t slots = 16;
    while (3 * slots < 4 * expected_ids) slots *= 2;
    slots_.assign(slots, Slot{});
    key_end_.reserve(expected_ids);
    keys_.reserve(8 * expected_ids);  // Survey point ids are short; a longer one grows the arena once or twice.
  }

  std::size_t size() const { return key_end_.size(); }

  // The value of `id`, or null when the table has not got it. Valid until
  // the next insert().
  Value* find(std::string_view id) {
    const std::size_t at = probe(id, hash(id));
    return slots_[at].entry == kNone ? nullptr : &slots_[at].value;
  }
  const Value* find(std::string_view id) const { return const_cast<IdTable*>(this)->find(id); }

  // The entry number of `id`, or kNone when the table has not got it.
  std::uint32_t entry_of(std::string_view id) const { return slots_[probe(id, hash(id))].entry; }

  // A hint that `id` will be looked up soon: its first slot is fetched.
  void prefetch(std::string_view id) const { __builtin_prefetch(&slots_[hash(id) & (slots_.size() - 1)]); }

  // The value of `id`, made `value` when the id is new; and the id's entry
  // number (0, 1, ... in the order ids were made). Valid until the next insert().
  std::pair<Value*, std::uint32_t> insert(std::string_view id, Value value) {
    const std::size_t h = hash(id);
    std::size_t at = probe(id, h);
    if (slots_[at].entry == kNone) {
      if (4 * (size() + 1) > 3 * slots_.size()) {
        grow();
        at = probe(id, h);
      }
      Slot& slot = slots_[at];
      slot.value = value;
      slot.entry = static_cast<std::uint32_t>(size());
      slot.length = static_cast<std::uint32_t>(id.size());
      std::memcpy(slot.head.data(), id.data(), std::min(id.size(), slot.head.size()));
      keys_.append(id);
      key_end_.push_back(keys_.size());
    }
    return {&slots_[at].value, slots_[at].entry};
  }

  // The id of entry number `entry`.
  std::string_view key(std::uint32_t entry) const {
    const std::size_t begin = entry == 0 ? 0 : key_end_[entry - 1];
    return std::string_view(keys_).substr(begin, key_end_[entry] - begin);
  }

 private:
  struct Slot {
    Value value{};
    std::uint32_t entry = kNone;  // kNone: an empty slot.
    std::uint32_t length = 0;
    std::array<char, 24 - (sizeof(Value) <= 4 ? 4 : 8)> head{};  // The id's first bytes, zeros after its end.
  };
  static_assert(sizeof(Slot) == 32);

  static std::size_t hash(std::string_view id) { return std::hash<std::string_view>{}(id); }

  // The slot holding `id`, or the empty one where it would go.
  std::size_t probe(std::string_view id, std::size_t h) const {
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t at = h & mask;; at = (at + 1) & mask) {
      const Slot& slot = slots_[at];
      if (slot.entry == kNone) return at;
      if (slot.length != id.size()) continue;
      const std::size_t head = std::min(id.size(), slot.head.size());
      if (std::memcmp(slot.head.data(), id.data(), head) != 0) continue;
      if (id.size() <= slot.head.size() || key(slot.entry).substr(head) == id.substr(head)) return at;
    }
  }

  void grow() {
    std::vector<Slot> old(2 * slots_.size(), Slot{});
    old.swap(slots_);
    const std::size_t mask = slots_.size() - 1;
    for (const Slot& slot : old) {
      if (slot.entry == kNone) continue;
      std::size_t at = hash(key(slot.entry)) & mask;
      while (slots_[at].entry != kNone) at = (at + 1) & mask;
      slots_[at] = slot;
    }
  }

  std::vector<Slot> slots_;
  std::string keys_;                 // Every id, one after the other.
  std::vector<std::size_t> key_end_;  // Per entry: where its id ends in keys_.
};

}  // namespace tin::cli
