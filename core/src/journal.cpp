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
  versions_.resize(kept);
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
    const Range oldest = versions_.front();
    versions_.pop_front();
    entries_.erase(entries_.begin(), entries_.begin() + static_cast<std::ptrdiff_t>(oldest.end - oldest.begin));
    dropped_entries_ += oldest.end - oldest.begin;
    ++oldest_;
  }
}

}  // namespace tin
