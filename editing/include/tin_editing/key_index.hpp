// The live vertices of an editor by key (EditableTin's key index): looked
// up, set and erased once or twice per edit, for millions of keys.
#pragma once

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <functional>
#include <optional>
#include <string_view>
#include <vector>

#include "tin/ids.hpp"
#include "tin_editing/point_key.hpp"

namespace tin::editing {

// Open addressing with linear probing, at most three quarters full, erased
// by shifting the following slots back (no tombstones, so a long editing
// session's churn never slows the probes). A slot is 16 bytes: 31 bits of
// its key's hash (a tag; 0 marks an empty slot), a reference, and the key
// itself when it has at most 7 bytes (most survey point numbers, VTK ids).
//
// The reference is, nearly always, the key's vertex itself: the owner keeps
// each vertex's key (EditableTin names every vertex it inserts). A probe
// whose tag agrees compares a short key with the one in the slot, and a
// longer key (a coordinate key has 16 bytes) with the vertex's own, through
// the `key_of` the owner passes in. So the index holds no copy of a long
// key, and a look-up of a short one reads nothing but its slots: the
// vertex's own key lies in an array by handle, which a long session makes
// larger than the cache, and comparing with it cost a cache miss a removal.
// (Slots of 8 bytes without the short key cost 21 bytes a key at 10^5 keys
// against 42 now; slots of 40 bytes holding every key, beside 4-byte tags,
// 115.) A key whose vertex cannot spell it (a key hidden as naming no
// point, over an adopted TIN's directory; a vertex of the directory's) is
// kept spelled out in a side list, and its slot refers to that entry instead.
//
// `key_of(VertexId) -> std::string_view` gives the key of a vertex set by
// set_named(); it is called only for those, and only for keys of 8 bytes
// or more, and must keep answering the same for as long as the index holds
// the vertex.
class KeyIndex {
 public:
  std::size_t size() const { return size_; }
  void clear() {
    slots_.clear();
    spelled_.clear();
    free_spelled_.clear();
    size_ = 0;
  }
  // Room for `keys` keys without growing.
  void reserve(std::size_t keys) {
    std::size_t slot_count = 16;
    while (3 * slot_count < 4 * keys) slot_count *= 2;
    if (slot_count > slots_.size()) rehash(slot_count);
  }

  // The vertex `key` names (none for a key set so), or nullopt when the
  // index has not got the key.
  template <class KeyOf>
  std::optional<VertexId> find(std::string_view key, const KeyOf& key_of) const {
    if (slots_.empty()) return std::nullopt;
    const Slot& slot = slots_[probe(key, key_of)];
    if (slot.tag == 0) return std::nullopt;
    return is_spelled(slot.reference) ? spelled_[slot.reference & kIndexBits].vertex : VertexId(slot.reference);
  }

  // Starts loading the slot a look-up of `key` reads first: a caller that
  // knows its next keys a few look-ups ahead overlaps their cache misses.
  void prefetch(std::string_view key) const {
    if (!slots_.empty()) __builtin_prefetch(&slots_[tag_of(key) & (slots_.size() - 1)]);
  }

  // Makes `key` name `vertex`, whose own key (key_of(vertex)) it is.
  template <class KeyOf>
  void set_named(std::string_view key, VertexId vertex, const KeyOf& key_of) {
    assert(!vertex.is_none() && !is_spelled(vertex.value()) && key_of(vertex) == key);
    name(slot_for(key, key_of), vertex);
  }

  // set_named(key_at(i), vertex_at(i), key_of) for i < count, in that
  // order, with the same table as a result: an editor's whole index after a
  // load. Each slot is fetched a few keys before its key is placed, so that
  // the cache misses of a large table overlap instead of following one
  // another (at 10^6 keys nearly every placement misses).
  template <class KeyAt, class VertexAt, class KeyOf>
  void set_named_each(std::size_t count, const KeyAt& key_at, const VertexAt& vertex_at, const KeyOf& key_of) {
    reserve(size_ + count);
    constexpr std::size_t kAhead = 16;
    std::uint32_t tags[kAhead];
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = 0; i < count + kAhead; ++i) {
      if (i >= kAhead) {
        const std::size_t k = i - kAhead;
        const std::string_view key = key_at(k);
        const VertexId vertex = vertex_at(k);
        assert(!vertex.is_none() && !is_spelled(vertex.value()) && key_of(vertex) == key);
        name(slot_with_tag(key, tags[k % kAhead], key_of), vertex);
      }
      if (i < count) {
        tags[i % kAhead] = tag_of(key_at(i));
        __builtin_prefetch(&slots_[tags[i % kAhead] & mask]);
      }
    }
  }

  // Makes `key` name `vertex` (none, or a vertex whose key the owner does
  // not keep), keeping the key's spelling.
  template <class KeyOf>
  void set_spelled(std::string_view key, VertexId vertex, const KeyOf& key_of) {
    Slot& slot = slot_for(key, key_of);
    if (is_spelled(slot.reference)) {
      spelled_[slot.reference & kIndexBits].vertex = vertex;
      return;
    }
    std::uint32_t at;
    if (free_spelled_.empty()) {
      at = static_cast<std::uint32_t>(spelled_.size());
      spelled_.push_back({PointKey(key), vertex});
    } else {
      at = free_spelled_.back();
      free_spelled_.pop_back();
      spelled_[at] = {PointKey(key), vertex};
    }
    slot.reference = kSpelled | at;
  }

  // Drops `key` (nothing when the index has not got it).
  template <class KeyOf>
  void erase(std::string_view key, const KeyOf& key_of) {
    if (slots_.empty()) return;
    std::size_t hole = probe(key, key_of);
    if (slots_[hole].tag == 0) return;
    if (is_spelled(slots_[hole].reference)) release_spelled(slots_[hole].reference);
    --size_;
    const std::size_t mask = slots_.size() - 1;
    // Every slot after the hole, up to the next empty one, whose home is not
    // strictly between the hole and it moves into the hole, which moves on.
    for (std::size_t at = (hole + 1) & mask; slots_[at].tag != 0; at = (at + 1) & mask) {
      const std::size_t home = slots_[at].tag & mask;
      if (((at - home) & mask) < ((at - hole) & mask)) continue;  // Home in (hole, at]: it stays.
      slots_[hole] = slots_[at];
      hole = at;
    }
    slots_[hole] = Slot{};
  }

  // A key's tag: 2^31 + 31 bits of its hash, whose low bits are its home
  // slot. A short key's word is hashed by a 64-bit mixer (MurmurHash3's
  // finalizer, a bijection), a dozen instructions where the library's byte
  // hash took some sixty; a longer key by the library's hash.
  static std::uint32_t tag_of(std::string_view key) { return tag_of(key, short_key_of(key)); }

 private:
  static std::uint32_t tag_of(std::string_view key, std::uint64_t short_key) {
    std::uint64_t hash = short_key;
    if (hash != 0) {
      hash ^= hash >> 33;
      hash *= 0xff51afd7ed558ccdull;
      hash ^= hash >> 33;
      hash *= 0xc4ceb9fe1a85ec53ull;
      hash ^= hash >> 33;
    } else {
      hash = std::hash<std::string_view>{}(key);
    }
    return static_cast<std::uint32_t>(hash & 0x7FFFFFFFu) | 0x80000000u;
  }

  struct Slot {
    std::uint32_t tag = 0;        // 2^31 + the key's hash's low 31 bits; 0: empty.
    std::uint32_t reference = 0;  // A vertex handle, or kSpelled | an index into spelled_.
    std::uint64_t short_key = 0;  // short_key_of(the key): its bytes, or 0 for a key of 8 or more.
  };
  struct Spelled {
    PointKey key;
    VertexId vertex;
  };
  static constexpr std::uint32_t kSpelled = 0x80000000u;
  static constexpr std::uint32_t kIndexBits = 0x7FFFFFFFu;
  static bool is_spelled(std::uint32_t reference) { return (reference & kSpelled) != 0; }

  // A key of at most 7 bytes as one word: the bytes, then the length plus
  // one in the last byte, so that no two such keys (nor the empty one) have
  // the same word and none has 0, which every longer key has.
  static constexpr std::size_t kShortKey = 7;
  static std::uint64_t short_key_of(std::string_view key) {
    if (key.size() > kShortKey) return 0;
    unsigned char bytes[8] = {};
    std::memcpy(bytes, key.data(), key.size());
    bytes[7] = static_cast<unsigned char>(key.size() + 1);
    std::uint64_t word;
    std::memcpy(&word, bytes, sizeof word);
    return word;
  }

  // The slot holding `key`, or the empty one where it would go. The home
  // slot is the tag's low bits (a table holds fewer than 2^31 slots).
  template <class KeyOf>
  std::size_t probe(std::string_view key, std::uint32_t tag, std::uint64_t short_key, const KeyOf& key_of) const {
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t at = tag & mask;; at = (at + 1) & mask) {
      const Slot& slot = slots_[at];
      if (slot.tag == 0) return at;
      if (slot.tag != tag || slot.short_key != short_key) continue;
      if (short_key != 0) return at;  // The whole key is in the slot.
      const std::string_view held = is_spelled(slot.reference) ? spelled_[slot.reference & kIndexBits].key.view()
                                                               : std::string_view(key_of(VertexId(slot.reference)));
      if (held == key) return at;
    }
  }
  template <class KeyOf>
  std::size_t probe(std::string_view key, const KeyOf& key_of) const {
    const std::uint64_t short_key = short_key_of(key);
    return probe(key, tag_of(key, short_key), short_key, key_of);
  }

  // The slot of `key`, made (tagged, counted, its reference for the caller
  // to write) when the key is new.
  template <class KeyOf>
  Slot& slot_for(std::string_view key, const KeyOf& key_of) {
    if (4 * (size_ + 1) > 3 * slots_.size()) rehash(slots_.empty() ? 16 : 2 * slots_.size());
    return slot_with_tag(key, tag_of(key), key_of);
  }
  // The same in a table with room for it, the key's tag known.
  template <class KeyOf>
  Slot& slot_with_tag(std::string_view key, std::uint32_t tag, const KeyOf& key_of) {
    const std::uint64_t short_key = short_key_of(key);
    Slot& slot = slots_[probe(key, tag, short_key, key_of)];
    if (slot.tag == 0) {
      slot = {tag, 0, short_key};
      ++size_;
    }
    return slot;
  }
  // The slot refers to `vertex` (set_named), no longer to a spelled entry.
  void name(Slot& slot, VertexId vertex) {
    if (is_spelled(slot.reference)) release_spelled(slot.reference);
    slot.reference = vertex.value();
  }

  void release_spelled(std::uint32_t reference) {
    const std::uint32_t at = reference & kIndexBits;
    spelled_[at].key = PointKey();  // Frees a long key's bytes now.
    free_spelled_.push_back(at);
  }

  void rehash(std::size_t slot_count) {
    std::vector<Slot> old(slot_count);
    old.swap(slots_);
    const std::size_t mask = slots_.size() - 1;
    for (const Slot& slot : old) {
      if (slot.tag == 0) continue;
      std::size_t at = slot.tag & mask;
      while (slots_[at].tag != 0) at = (at + 1) & mask;
      slots_[at] = slot;
    }
  }

  std::vector<Slot> slots_;  // A power of two of them, or none.
  std::vector<Spelled> spelled_;
  std::vector<std::uint32_t> free_spelled_;  // Entries of spelled_ no slot refers to.
  std::size_t size_ = 0;
};

}  // namespace tin::editing
