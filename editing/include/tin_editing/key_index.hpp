// The live vertices of an editor by key (EditableTin's key index): looked
// up, set and erased once or twice per edit, for millions of keys.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string_view>
#include <utility>
#include <vector>

#include "tin/ids.hpp"
#include "tin_editing/point_key.hpp"

namespace tin::editing {

// Open addressing with linear probing, at most three quarters full, erased
// by shifting the following entries back (no tombstones, so a long editing
// session's churn never slows the probes). A 40-byte slot holds the key
// itself (a point key keeps up to 30 bytes inline), its vertex and 31 bits
// of its hash: a lookup reads one slot, and compares keys only when those
// bits agree. A node-based map read a bucket and then a node, and allocated
// and freed a node for each key added and removed.
class KeyIndex {
 public:
  std::size_t size() const { return size_; }
  void clear() {
    slots_.clear();
    size_ = 0;
  }
  // Room for `keys` keys without growing.
  void reserve(std::size_t keys) {
    std::size_t slots = 16;
    while (3 * slots < 4 * keys) slots *= 2;
    if (slots > slots_.size()) rehash(slots);
  }

  // The vertex of `key`, or null when the index has not got the key. Valid
  // until the next set() or erase().
  const VertexId* find(const PointKey& key) const {
    if (slots_.empty()) return nullptr;
    const std::uint32_t tag = tag_of(key);
    const Slot& slot = slots_[probe(key, tag)];
    return slot.tag == 0 ? nullptr : &slot.vertex;
  }

  // Makes `key` name `vertex`, adding the key when it is new.
  void set(const PointKey& key, VertexId vertex) {
    if (4 * (size_ + 1) > 3 * slots_.size()) rehash(slots_.empty() ? 16 : 2 * slots_.size());
    const std::uint32_t tag = tag_of(key);
    Slot& slot = slots_[probe(key, tag)];
    if (slot.tag == 0) {
      slot.key = key;
      slot.tag = tag;
      ++size_;
    }
    slot.vertex = vertex;
  }

  // Drops `key` (nothing when the index has not got it).
  void erase(const PointKey& key) {
    if (slots_.empty()) return;
    std::size_t hole = probe(key, tag_of(key));
    if (slots_[hole].tag == 0) return;
    --size_;
    const std::size_t mask = slots_.size() - 1;
    // Every entry after the hole, up to the next empty slot, whose home is
    // not strictly between the hole and it moves into the hole, which moves on.
    for (std::size_t at = (hole + 1) & mask; slots_[at].tag != 0; at = (at + 1) & mask) {
      const std::size_t home = slots_[at].tag & mask;
      if (((at - home) & mask) < ((at - hole) & mask)) continue;  // Home in (hole, at]: it stays.
      slots_[hole] = std::move(slots_[at]);
      hole = at;
    }
    slots_[hole].key = PointKey();
    slots_[hole].tag = 0;
  }

 private:
  struct Slot {
    PointKey key;
    VertexId vertex = VertexId::none();
    std::uint32_t tag = 0;  // 0: an empty slot; else 2^31 + the hash's low 31 bits.
  };

  static std::uint32_t tag_of(const PointKey& key) {
    return static_cast<std::uint32_t>(std::hash<std::string_view>{}(key.view()) & 0x7FFFFFFFu) | 0x80000000u;
  }

  // The slot holding `key`, or the empty one where it would go. The home
  // slot is the tag's low bits (a table holds fewer than 2^31 slots).
  std::size_t probe(const PointKey& key, std::uint32_t tag) const {
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t at = tag & mask;; at = (at + 1) & mask) {
      const Slot& slot = slots_[at];
      if (slot.tag == 0 || (slot.tag == tag && slot.key == key)) return at;
    }
  }

  void rehash(std::size_t slot_count) {
    std::vector<Slot> old(slot_count);
    old.swap(slots_);
    const std::size_t mask = slots_.size() - 1;
    for (Slot& slot : old) {
      if (slot.tag == 0) continue;
      std::size_t at = slot.tag & mask;
      while (slots_[at].tag != 0) at = (at + 1) & mask;
      slots_[at] = std::move(slot);
    }
  }

  std::vector<Slot> slots_;  // A power of two of them, or none.
  std::size_t size_ = 0;
};

}  // namespace tin::editing
