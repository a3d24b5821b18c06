#include "tin_editing/point_set_sync.hpp"

#include "tin_editing/repeats.hpp"

#include <cmath>
#include <limits>
#include <string_view>

namespace tin::editing {

std::string PointSetSync::find_problem(std::span<const KeyedPoint> points) {
  for (const KeyedPoint& p : points)
    if (!std::isfinite(p.xy.x) || !std::isfinite(p.xy.y) || !std::isfinite(p.z))
      return "point " + std::to_string(p.row) + " has a non-finite coordinate or elevation";
  if (const auto repeat = first_repeated_key(points))
    return "id '" + points[repeat->first].key.str() + "' is used by points " + std::to_string(points[repeat->first].row) +
           " and " + std::to_string(points[repeat->second].row);
  return {};
}

SyncReport PointSetSync::rebuild(std::span<const KeyedPoint> points) {
  SyncReport report;
  report.rebuilt = true;
  if (on_rebuild_) on_rebuild_();
  const std::vector<std::size_t> duplicates = tin_.load(points, build_progress_);
  waiting_.clear();
  last_.assign(points.begin(), points.end());
  for (std::size_t i : duplicates) waiting_.emplace(points[i].key, Remembered{points[i].xy, points[i].z, points[i].row});
  report.added = points.size() - duplicates.size();
  report.waiting_duplicates = waiting_.size();
  synced_ = true;
  return report;
}

const KeyedPoint* PointSetSync::in_current_set(const PointKey& key) {
  if (current_index_.empty() && !current_.empty()) {
    current_index_.reserve(current_.size());
    for (std::size_t i = 0; i < current_.size(); ++i) current_index_.emplace(current_[i].key.view(), i);
  }
  const auto it = current_index_.find(key.view());
  return it == current_index_.end() ? nullptr : &current_[it->second];
}

KeyedPoint PointSetSync::with_assigned_row(const KeyedPoint& point) const {
  KeyedPoint placed = point;
  if (assign_row_) placed.row = assign_row_(point);
  return placed;
}

// Adds the point, or lets it wait when another point of the set holds its
// (x, y) with a lower row. A point of the set with a higher row gives way, so
// that the TIN keeps the first of equal points, as a fresh build does.
void PointSetSync::place(const KeyedPoint& point, SyncReport& report) {
  const EditResult r = tin_.add(with_assigned_row(point));
  if (r) {
    ++report.added;
    return;
  }
  if (r.status == EditStatus::point_exists) {
    const KeyedPoint* holder = in_current_set(r.other_key);
    if (holder && !(holder->key == point.key) && holder->row > point.row) {
      tin_.remove(holder->key);
      waiting_.emplace(holder->key, Remembered{holder->xy, holder->z, holder->row});
      if (tin_.add(with_assigned_row(point))) {
        ++report.added;
        return;
      }
    }
  }
  waiting_.emplace(point.key, Remembered{point.xy, point.z, point.row});
}

// After the point at xy went away: the waiting point there with the lowest
// row takes its place.
void PointSetSync::promote_waiting_at(Point2 xy, SyncReport& report) {
  if (waiting_.empty()) return;
  const PointKey* best = nullptr;
  std::uint64_t best_row = std::numeric_limits<std::uint64_t>::max();
  // Waiting points are the set's exact duplicates: few, so a scan is cheap.
  for (const auto& [key, w] : waiting_)
    if (w.xy == xy && w.row < best_row) best = &key, best_row = w.row;
  if (!best) return;
  const PointKey key = *best;
  const Remembered w = waiting_.at(key);
  waiting_.erase(key);
  if (tin_.add(with_assigned_row({key, w.xy, w.z, w.row})))
    ++report.added;
  else
    waiting_.emplace(key, w);
}

SyncReport PointSetSync::sync(std::span<const KeyedPoint> points) {
  if (!synced_) return rebuild(points);

  // What changed, by key. The sets side by side first, while their keys
  // agree; then the rest of each matched by key.
  std::vector<const KeyedPoint*> appeared;
  std::vector<std::pair<const KeyedPoint*, const KeyedPoint*>> changed;  // New, old.
  std::vector<const KeyedPoint*> gone;
  auto compare = [&](const KeyedPoint& now, const KeyedPoint& before) {
    if (!(now.xy == before.xy) || now.z != before.z) {
      changed.push_back({&now, &before});
    } else if (now.row != before.row && !waiting_.empty()) {
      // Rows decide keep-first among duplicates: keep the waiting ones' up to date.
      if (const auto w = waiting_.find(now.key); w != waiting_.end()) w->second.row = now.row;
    }
  };
  std::size_t i = 0, j = 0;
  // A single edit in place keeps the walk going: one key replaced by another
  // (a point identified by its coordinates moved), one point inserted, one
  // removed. Anything else ends the walk; the rest is matched by key.
  // (A key paired off as gone here and appearing later is removed and added
  // again: the same TIN, one edit more.)
  auto same = [&](std::size_t a, std::size_t b) {
    return a < points.size() && b < last_.size() && points[a].key == last_[b].key;
  };
  while (i < points.size() && j < last_.size()) {
    if (same(i, j)) {
      compare(points[i], last_[j]);
      ++i, ++j;
    } else if (same(i + 1, j + 1)) {
      appeared.push_back(&points[i++]);
      gone.push_back(&last_[j++]);
    } else if (same(i + 1, j)) {
      appeared.push_back(&points[i++]);
    } else if (same(i, j + 1)) {
      gone.push_back(&last_[j++]);
    } else {
      break;
    }
  }
  if (i < points.size() || j < last_.size()) {
    std::unordered_map<std::string_view, std::size_t> rest;
    rest.reserve(last_.size() - j);
    for (std::size_t k = j; k < last_.size(); ++k) rest.emplace(last_[k].key.view(), k);
    std::vector<bool> matched(last_.size() - j, false);
    for (; i < points.size(); ++i) {
      const auto it = rest.find(points[i].key.view());
      if (it == rest.end()) {
        appeared.push_back(&points[i]);
      } else {
        matched[it->second - j] = true;
        compare(points[i], last_[it->second]);
      }
    }
    for (std::size_t k = j; k < last_.size(); ++k)
      if (!matched[k - j]) gone.push_back(&last_[k]);
  }

  const std::size_t edits = appeared.size() + changed.size() + gone.size();
  if (double(edits) > rebuild_fraction_ * double(points.size() + 1)) return rebuild(points);

  SyncReport report;
  current_ = points;
  current_index_.clear();
  tin_.begin_batch();
  if (waiting_.empty()) {
    // No duplicate waits to take a gone point's place: the removals go to
    // the editor at once, which hands them to the core together.
    std::vector<PointKey> keys;
    keys.reserve(gone.size());
    for (const KeyedPoint* old : gone) keys.push_back(old->key);
    report.removed += tin_.remove_each(keys);
  } else {
    for (const KeyedPoint* old : gone) {
      if (waiting_.erase(old->key)) continue;
      tin_.remove(old->key);
      ++report.removed;
      promote_waiting_at(old->xy, report);
    }
  }
  for (const auto& [now, before] : changed) {
    if (waiting_.erase(now->key)) {
      place(*now, report);
      continue;
    }
    if (tin_.move(with_assigned_row(*now))) {
      ++report.moved;
    } else {
      // Its new (x, y) is taken: it leaves the TIN, and may come back by place().
      tin_.remove(now->key);
      ++report.removed;
      place(*now, report);
    }
    if (!(before->xy == now->xy)) promote_waiting_at(before->xy, report);
  }
  for (const KeyedPoint* p : appeared) place(*p, report);
  tin_.end_batch();
  current_ = {};
  current_index_.clear();
  last_.assign(points.begin(), points.end());
  report.waiting_duplicates = waiting_.size();
  return report;
}

}  // namespace tin::editing
