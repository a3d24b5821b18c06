// What one update did to the triangle slots, reduced to what its change
// lists (Triangulation::last_update()) need: for each slot it touched,
// whether its first event killed a finite triangle from before the update
// (the slot is then listed removed) and whether its last event made a
// triangle (listed added, if that one is finite).
//
// Slots are reused within an update (a flip kills two triangles and makes
// two in the same slots), so the events of a slot must be told apart from
// those of others. An edit touches a dozen slots or so: they are kept in a
// table of 64 entries that stays in the first-level cache, and only the two
// short lists are sorted at the end. An update that touches more slots (a
// batch, a restore of many versions) spills into a plain list of events,
// sorted by slot at the end. (A stamp per slot of the update that made its
// triangle cost a cache miss for every triangle an edit touched; sorting
// every event of an edit by insertion cost a twentieth of the edit.)
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "tin/ids.hpp"

namespace tin {

class SlotEvents {
 public:
  void made(TriangleId t) { note(t.value(), true); }
  // A finite triangle died (a frame triangle's death is not recorded: its
  // slot's first event then is the next making, or nothing).
  void killed(TriangleId t) { note(t.value(), false); }

  // Fills the empty `removed` and `added` with the update's removed and
  // added slots, each list sorted, and starts afresh. is_finite(TriangleId):
  // the slot holds a live finite triangle now.
  template <class IsFinite>
  void take(std::vector<TriangleId>& removed, std::vector<TriangleId>& added, const IsFinite& is_finite) {
    if (spilled_) {
      take_spilled(removed, added, is_finite);
    } else {
      for (std::size_t i = 0; i < touched_count_; ++i) {
        const Touched& slot = touched_[i];
        if (slot.first_killed) removed.push_back(TriangleId(slot.slot));
        if (slot.last_made && is_finite(TriangleId(slot.slot))) added.push_back(TriangleId(slot.slot));
      }
      sort_short(removed);
      sort_short(added);
    }
    clear();
  }

  void clear() {
    for (std::size_t i = 0; i < touched_count_; ++i) table_[touched_[i].at] = 0;
    touched_count_ = 0;
    spilled_ = false;
    events_.clear();
  }

 private:
  static constexpr std::size_t kTableSize = 64;  // A power of two, twice kMaxTouched.
  static constexpr std::size_t kMaxTouched = 32;
  struct Touched {
    std::uint32_t slot;
    std::uint8_t at;  // Its entry in table_.
    bool first_killed;
    bool last_made;
  };

  void note(std::uint32_t slot, bool made) {
    if (spilled_) {
      events_.push_back(event(slot, made));
      return;
    }
    // Fibonacci hashing: the top 6 bits of the slot times 2^32 / phi.
    std::size_t at = static_cast<std::uint32_t>(slot * 2654435769u) >> 26;
    for (; table_[at] != 0; at = (at + 1) & (kTableSize - 1)) {
      Touched& touched = touched_[table_[at] - 1];
      if (touched.slot == slot) {
        touched.last_made = made;
        return;
      }
    }
    if (touched_count_ == kMaxTouched) {
      spill();
      events_.push_back(event(slot, made));
      return;
    }
    touched_[touched_count_++] = {slot, static_cast<std::uint8_t>(at), !made, made};
    table_[at] = static_cast<std::uint8_t>(touched_count_);
  }

  static std::uint64_t event(std::uint32_t slot, bool made) { return std::uint64_t{slot} << 1 | (made ? 1 : 0); }

  // Each touched slot's first and last event, in that order, which is all
  // that the sort by slot needs of them.
  void spill() {
    for (std::size_t i = 0; i < touched_count_; ++i) {
      events_.push_back(event(touched_[i].slot, !touched_[i].first_killed));
      events_.push_back(event(touched_[i].slot, touched_[i].last_made));
      table_[touched_[i].at] = 0;
    }
    touched_count_ = 0;
    spilled_ = true;
  }

  template <class IsFinite>
  void take_spilled(std::vector<TriangleId>& removed, std::vector<TriangleId>& added, const IsFinite& is_finite) {
    auto slot_of = [](std::uint64_t e) { return static_cast<std::uint32_t>(e >> 1); };
    // Stable: a slot's events stay in the order they happened.
    std::stable_sort(events_.begin(), events_.end(),
                     [&](std::uint64_t a, std::uint64_t b) { return slot_of(a) < slot_of(b); });
    for (std::size_t first = 0; first < events_.size();) {
      std::size_t last = first;
      while (last + 1 < events_.size() && slot_of(events_[last + 1]) == slot_of(events_[first])) ++last;
      const TriangleId slot(slot_of(events_[first]));
      if ((events_[first] & 1) == 0) removed.push_back(slot);
      if ((events_[last] & 1) == 1 && is_finite(slot)) added.push_back(slot);
      first = last + 1;
    }
  }

  // At most kMaxTouched distinct slots, each put at its rank: the count of
  // those below it, in comparisons without branches. (An insertion sort's
  // branch mispredicted at every slot, and was a twentieth of an edit.) The
  // comparisons run over the slots padded to a multiple of eight with a
  // value above them all, so that they go eight to a few vector
  // instructions; the values are biased to compare as signed integers,
  // which is the comparison SSE2 has. (A scalar count was a tenth of an
  // edit with change lists.)
  static void sort_short(std::vector<TriangleId>& slots) {
    constexpr std::uint32_t kBias = 0x80000000u;  // x ^ kBias orders as signed as x does unsigned.
    alignas(16) std::array<std::int32_t, kMaxTouched> values;
    values.fill(std::numeric_limits<std::int32_t>::max());  // TriangleId::none() biased: no listed slot.
    const std::size_t n = slots.size();
    for (std::size_t i = 0; i < n; ++i) values[i] = static_cast<std::int32_t>(slots[i].value() ^ kBias);
    const std::size_t padded = (n + 7) & ~std::size_t(7);
    for (std::size_t i = 0; i < n; ++i) {
      const std::int32_t value = values[i];
      std::int32_t rank = 0;
      for (std::size_t j = 0; j < padded; ++j) rank += values[j] < value;
      slots[static_cast<std::size_t>(rank)] = TriangleId(static_cast<std::uint32_t>(value) ^ kBias);
    }
  }

  std::array<std::uint8_t, kTableSize> table_{};  // 1 + an index into touched_; 0: free.
  std::array<Touched, kMaxTouched> touched_{};    // In the order first touched.
  std::size_t touched_count_ = 0;
  bool spilled_ = false;
  std::vector<std::uint64_t> events_;  // Once spilled: (slot << 1) | made, in order.
};

}  // namespace tin
