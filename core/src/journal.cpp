#include "journal.hpp"

namespace tin {

void Journal::begin_version() {
  if (!enabled()) return;
  redo_line_pending_ = current_ - oldest_ < versions_.size();
  open_begin_ = end_index();
  recording_ = true;
}

void Journal::drop_redo_line() {
  const std::size_t kept = static_cast<std::size_t>(current_ - oldest_);
  entries_.resize(versions_[kept].begin - dropped_entries_);
  versions_.truncate(kept);
  open_begin_ = end_index();
  redo_line_pending_ = false;
}

void Journal::end_version(bool changed) {
  if (!enabled()) {
    // Nothing kept: the version number still counts the updates.
    if (changed) oldest_ = ++current_;
    return;
  }
  if (!recording_) return;
  recording_ = false;
  redo_line_pending_ = false;
  if (!changed || end_index() == open_begin_) {
    entries_.resize(open_begin_ - dropped_entries_);
    return;
  }
  versions_.push_back({open_begin_, end_index()});
  ++current_;
  while (versions_.size() > max_versions_) {
    versions_.pop_front();
    ++oldest_;
  }
  // The entries before the oldest kept version's are dropped a block at a
  // time: the deque's erase at the front, called for every version, was
  // half of the journal's own work in an edit.
  const std::size_t unreachable = versions_.front().begin - dropped_entries_;
  if (unreachable >= kDropBlock) {
    entries_.erase(entries_.begin(), entries_.begin() + static_cast<std::ptrdiff_t>(unreachable));
    dropped_entries_ += unreachable;
  }
}

}  // namespace tin
