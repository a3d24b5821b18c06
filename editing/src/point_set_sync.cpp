#include "tin_editing/point_set_sync.hpp"

#include "tin_editing/repeats.hpp"

#include <cmath>
#include <limits>
#include <string_view>
#include <unordered_set>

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
  const std::vector<std::size_t> duplicates = tin_.load(points);
  previous_.clear();
  waiting_.clear();
  loaded_.assign(points.begin(), points.end());
  for (std::size_t i : duplicates) waiting_.emplace(points[i].key, Remembered{points[i].xy, points[i].z, points[i].row});
  report.added = points.size() - duplicates.size();
  report.waiting_duplicates = waiting_.size();
  synced_ = true;
  return report;
}

void PointSetSync::remember_loaded_set() {
  if (loaded_.empty()) return;
  previous_.reserve(loaded_.size());
  for (const KeyedPoint& p : loaded_) previous_.emplace(p.key, Remembered{p.xy, p.z, p.row});
  loaded_.clear();
  loaded_.shrink_to_fit();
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
    const auto holder = previous_.find(r.other_key);
    if (holder != previous_.end() && holder->first != point.key && holder->second.row > point.row) {
      const PointKey holder_key = holder->first;
      tin_.remove(holder_key);
      waiting_.emplace(holder_key, holder->second);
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
  remember_loaded_set();

  // What changed, by key; the rows of unchanged points are brought up to date.
  std::vector<const KeyedPoint*> appeared, changed;
  std::size_t kept = 0;
  for (const KeyedPoint& p : points) {
    const auto it = previous_.find(p.key);
    if (it == previous_.end()) {
      appeared.push_back(&p);
      continue;
    }
    ++kept;
    Remembered& old = it->second;
    if (!(old.xy == p.xy) || old.z != p.z) {
      changed.push_back(&p);
    } else if (old.row != p.row) {
      old.row = p.row;
      if (const auto w = waiting_.find(p.key); w != waiting_.end()) w->second.row = p.row;
    }
  }
  std::vector<PointKey> gone;
  if (kept < previous_.size()) {
    std::unordered_set<std::string_view> present;
    present.reserve(points.size());
    for (const KeyedPoint& p : points) present.insert(p.key.view());
    for (const auto& [key, remembered] : previous_)
      if (!present.count(key.view())) gone.push_back(key);
  }

  const std::size_t edits = appeared.size() + changed.size() + gone.size();
  if (double(edits) > rebuild_fraction_ * double(points.size() + 1)) return rebuild(points);

  SyncReport report;
  tin_.begin_batch();
  for (const PointKey& key : gone) {
    const Remembered old = previous_.at(key);
    previous_.erase(key);
    if (waiting_.erase(key)) continue;
    tin_.remove(key);
    ++report.removed;
    promote_waiting_at(old.xy, report);
  }
  for (const KeyedPoint* p : changed) {
    Remembered& remembered = previous_.at(p->key);
    const Remembered before = remembered;
    remembered = {p->xy, p->z, p->row};
    if (waiting_.erase(p->key)) {
      place(*p, report);
      continue;
    }
    if (tin_.move(with_assigned_row(*p))) {
      ++report.moved;
    } else {
      // Its new (x, y) is taken: it leaves the TIN, and may come back by place().
      tin_.remove(p->key);
      ++report.removed;
      place(*p, report);
    }
    if (!(before.xy == p->xy)) promote_waiting_at(before.xy, report);
  }
  for (const KeyedPoint* p : appeared) {
    previous_.emplace(p->key, Remembered{p->xy, p->z, p->row});
    place(*p, report);
  }
  tin_.end_batch();
  report.waiting_duplicates = waiting_.size();
  return report;
}

}  // namespace tin::editing
