// The journal of primitive changes that makes every version restorable
// (Driscoll-Sarnak-Sleator-Tarjan's vocabulary: a persistent structure by a
// log of changes with exact inverses). Each update (an insertion, a removal,
// a batch) is one version: the list of primitives it performed. Undo replays
// the inverses in reverse order, redo replays the primitives, so restoring a
// version costs time proportional to the swaps undone, not a rebuild. The
// journal names vertices only, never triangle slots or DAG nodes, so it
// survives the reorganization of the point-location structure.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <deque>

#include "tin/change.hpp"
#include "tin/ring_buffer.hpp"

namespace tin {

using JournalEntry = Change;

class Journal {
 public:
  // Keeps at most `max_versions` versions behind the newest (0 switches
  // journaling off).
  explicit Journal(std::size_t max_versions) : max_versions_(max_versions) {}

  bool enabled() const { return max_versions_ > 0; }
  // A version is open and record() keeps what it is given.
  bool recording() const { return recording_; }
  std::uint64_t current() const { return current_; }
  std::uint64_t oldest() const { return oldest_; }
  std::uint64_t newest() const { return oldest_ + versions_.size(); }

  // A new version follows the current one; the redo line beyond it is
  // dropped when the update records its first change, so that an update that
  // changes nothing (a duplicate point refused) leaves redo possible.
  void begin_version();
  void record(const JournalEntry& entry) {
    if (!recording_) return;
    if (redo_line_pending_) drop_redo_line();
    entries_.push_back(entry);
  }
  // Closes the version begun last; `changed` says whether the update changed
  // anything (a version that changed nothing is dropped).
  void end_version(bool changed);

  // The entries of the version that leads from `version - 1` to `version`,
  // as indices for entry().
  struct Range {
    std::size_t begin, end;
  };
  Range entries_of(std::uint64_t version) const { return versions_[version - oldest_ - 1]; }
  const JournalEntry& entry(std::size_t i) const { return entries_[i - dropped_entries_]; }
  void set_current(std::uint64_t version) { current_ = version; }

  std::size_t memory_bytes() const {
    return entries_.size() * sizeof(JournalEntry) + versions_.size() * sizeof(Range);
  }

 private:
  std::size_t end_index() const { return dropped_entries_ + entries_.size(); }
  void drop_redo_line();

  std::size_t max_versions_;
  bool recording_ = false;
  bool redo_line_pending_ = false;  // The open version has a redo line to drop at its first change.
  std::uint64_t oldest_ = 0;
  std::uint64_t current_ = 0;
  std::deque<JournalEntry> entries_;
  // Entries dropped from the front: the offset of absolute indices. Those
  // of versions no longer kept stay until there are kDropBlock of them.
  std::size_t dropped_entries_ = 0;
  static constexpr std::size_t kDropBlock = 4096;
  RingBuffer<Range> versions_;  // versions_[k] leads from oldest_ + k to oldest_ + k + 1.
  std::size_t open_begin_ = 0;
};

}  // namespace tin
