// The live vertices of an editor by key (EditableTin's key index): looked
// up, set and erased once or twice per edit, for millions of keys.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string_view>
#include <utility>
#include <vector>

#include "tin/ids.hpp"
#include "tin_editing/point_key.hpp"

namespace tin::editing {

// Open addressing with linear probing, at most three quarters full, erased
// by shifting the following entries back (no tombstones, so a long editing
// session's churn never slows the probes). Two arrays side by side: per
// slot 31 bits of its key's hash (a tag, 4 bytes), and the entry, the key
// itself (a point key keeps up to 30 bytes inline) and its vertex (40
// bytes). A probe runs over the tags and reads an entry only where the tag
// agrees: looking up a new key (every add does) reads the tags alone, a
// tenth of the table's bytes, so they mostly stay in cache where the
// entries of a million keys cannot; a key that is there costs one entry.
// (One array of 40-byte slots cost the add a cache miss; a node-based map
// read a bucket and a node, and allocated and freed a node for each key.)
class KeyIndex {
 public:
  std::size_t size() const { return size_; }
  void clear() {
    tags_.clear();
    entries_.clear();
    size_ = 0;
  }
  // Room for `keys` keys without growing.
  void reserve(std::size_t keys) {
    std::size_t slots = 16;
    while (3 * slots < 4 * keys) slots *= 2;
    if (slots > tags_.size()) rehash(slots);
  }

  // The vertex of `key`, or null when the index has not got the key. Valid
  // until the next set() or erase().
  const VertexId* find(const PointKey& key) const {
    if (tags_.empty()) return nullptr;
    const std::uint32_t tag = tag_of(key);
    // A key looked up is usually there, at its home slot: its entry is
    // fetched beside the tag, so that the two misses overlap.
    __builtin_prefetch(&entries_[tag & (tags_.size() - 1)]);
    const std::size_t at = probe(key, tag);
    return tags_[at] == 0 ? nullptr : &entries_[at].vertex;
  }

  // Makes `key` name `vertex`, adding the key when it is new.
  void set(const PointKey& key, VertexId vertex) {
    if (4 * (size_ + 1) > 3 * tags_.size()) rehash(tags_.empty() ? 16 : 2 * tags_.size());
    const std::uint32_t tag = tag_of(key);
    const std::size_t at = probe(key, tag);
    if (tags_[at] == 0) {
      // An empty slot's key is the empty key, which owns nothing, so the
      // new key is made over it unread: an assignment would first read the
      // entry (to free what it held), and that read, not in cache for a new
      // key's random slot, is what the add would wait for; stores need not.
      std::construct_at(&entries_[at].key, key);
      tags_[at] = tag;
      ++size_;
    }
    entries_[at].vertex = vertex;
  }

  // Drops `key` (nothing when the index has not got it).
  void erase(const PointKey& key) {
    if (tags_.empty()) return;
    std::size_t hole = probe(key, tag_of(key));
    if (tags_[hole] == 0) return;
    --size_;
    const std::size_t mask = tags_.size() - 1;
    // Every entry after the hole, up to the next empty slot, whose home is
    // not strictly between the hole and it moves into the hole, which moves on.
    for (std::size_t at = (hole + 1) & mask; tags_[at] != 0; at = (at + 1) & mask) {
      const std::size_t home = tags_[at] & mask;
      if (((at - home) & mask) < ((at - hole) & mask)) continue;  // Home in (hole, at]: it stays.
      tags_[hole] = tags_[at];
      entries_[hole] = std::move(entries_[at]);
      hole = at;
    }
    tags_[hole] = 0;
    entries_[hole].key = PointKey();  // Empty slots hold the empty key (set() relies on it).
  }

 private:
  struct Entry {
    PointKey key;
    VertexId vertex = VertexId::none();
  };

  // 0 marks an empty slot; a key's tag is 2^31 + its hash's low 31 bits.
  static std::uint32_t tag_of(const PointKey& key) {
    return static_cast<std::uint32_t>(std::hash<std::string_view>{}(key.view()) & 0x7FFFFFFFu) | 0x80000000u;
  }

  // The slot holding `key`, or the empty one where it would go. The home
  // slot is the tag's low bits (a table holds fewer than 2^31 slots).
  std::size_t probe(const PointKey& key, std::uint32_t tag) const {
    const std::size_t mask = tags_.size() - 1;
    for (std::size_t at = tag & mask;; at = (at + 1) & mask) {
      if (tags_[at] == 0 || (tags_[at] == tag && entries_[at].key == key)) return at;
    }
  }

  void rehash(std::size_t slot_count) {
    std::vector<std::uint32_t> old_tags(slot_count, 0);
    std::vector<Entry> old_entries(slot_count);
    old_tags.swap(tags_);
    old_entries.swap(entries_);
    const std::size_t mask = tags_.size() - 1;
    for (std::size_t from = 0; from < old_tags.size(); ++from) {
      if (old_tags[from] == 0) continue;
      std::size_t at = old_tags[from] & mask;
      while (tags_[at] != 0) at = (at + 1) & mask;
      tags_[at] = old_tags[from];
      entries_[at] = std::move(old_entries[from]);
    }
  }

  std::vector<std::uint32_t> tags_;  // A power of two of them, or none.
  std::vector<Entry> entries_;       // As many, side by side with the tags.
  std::size_t size_ = 0;
};

}  // namespace tin::editing
