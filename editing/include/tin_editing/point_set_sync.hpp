// Keeps an EditableTin equal to a point set that is replaced wholesale from
// time to time (a VTK filter's input, a re-read file): each sync works out
// which keyed points appeared, disappeared or moved since the last one and
// applies only those edits, as one version. Edits made through the
// EditableTin directly (an application's editing API) are layered on top:
// a sync touches only the keys that the point set itself changed.
//
// Duplicates (two keys with the same (x, y)) follow keep-first: the point
// with the lower row is in the TIN, the other waits; when the point in the
// way goes, the first waiting point at that (x, y) takes its place, so that
// after every sync the TIN is the one a fresh build of the point set gives.
//
// A sync costs O(n) to compare plus the edits' cost: the sets are walked side
// by side while their keys agree (a set edited in place, or with points
// appended, is compared without hashing), and only the rest is matched by
// key. When the edits outnumber rebuild_fraction * n it rebuilds instead (a
// batch build is cheaper per point than single edits), which starts the
// history afresh.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "tin_editing/editable_tin.hpp"

namespace tin::editing {

struct SyncReport {
  std::size_t added = 0;
  std::size_t removed = 0;
  std::size_t moved = 0;
  std::size_t waiting_duplicates = 0;  // Points of the set not in the TIN (keep-first).
  bool rebuilt = false;
};

class PointSetSync {
 public:
  // Called for each point of the set that is about to become a vertex after
  // the first build; returns the row the vertex is to have (an adapter
  // appends the point's data to its own arrays there). Without it, a
  // vertex's row is the point's row in the set.
  using RowAssigner = std::function<std::uint64_t(const KeyedPoint&)>;

  explicit PointSetSync(EditableTin& tin, double rebuild_fraction = 0.05)
      : tin_(tin), rebuild_fraction_(rebuild_fraction) {}
  void set_row_assigner(RowAssigner assigner) { assign_row_ = std::move(assigner); }
  // Called just before a sync builds the TIN afresh (the first sync, or one
  // with too many edits): rows then start again as the set's own rows.
  void set_rebuild_listener(std::function<void()> listener) { on_rebuild_ = std::move(listener); }
  // Told how a build goes (Triangulation::insert_batch's progress).
  void set_build_progress(Triangulation::BatchProgress progress) { build_progress_ = std::move(progress); }
  void set_rebuild_fraction(double fraction) { rebuild_fraction_ = fraction; }

  // Forgets the previous point set: the next sync loads from scratch.
  void reset() {
    last_.clear();
    waiting_.clear();
    synced_ = false;
  }
  // Makes the TIN follow `points` (keys unique and coordinates finite: the
  // caller checks, see find_problem()). A point whose key and (x, y, z) are
  // those of the last sync is no edit, whatever its row: rows belong to the
  // caller's arrays, and a vertex keeps the row it was given.
  SyncReport sync(std::span<const KeyedPoint> points);

  // The first reason `points` cannot be synced, or an empty string:
  // "point ROW has a non-finite coordinate", "id 'K' is used by points A and B".
  static std::string find_problem(std::span<const KeyedPoint> points);

  // The points of the set that wait behind a duplicate, by key.
  std::size_t waiting_count() const { return waiting_.size(); }
  bool is_waiting(const PointKey& key) const { return waiting_.count(key) > 0; }

 private:
  struct Remembered {
    Point2 xy;
    double z;
    std::uint64_t row;  // In the last point set.
  };
  SyncReport rebuild(std::span<const KeyedPoint> points);
  void promote_waiting_at(Point2 xy, SyncReport& report);
  void place(const KeyedPoint& point, SyncReport& report);
  KeyedPoint with_assigned_row(const KeyedPoint& point) const;
  const KeyedPoint* in_current_set(const PointKey& key);

  RowAssigner assign_row_;
  std::function<void()> on_rebuild_;
  Triangulation::BatchProgress build_progress_;
  EditableTin& tin_;
  double rebuild_fraction_;
  bool synced_ = false;
  // The last point set, in its order.
  std::vector<KeyedPoint> last_;
  // During a sync: the new set, and its key index, built only if a
  // duplicate needs to know who holds a place.
  std::span<const KeyedPoint> current_;
  std::unordered_map<std::string_view, std::size_t> current_index_;
  // The set's points that are not in the TIN (keep-first duplicates), by key.
  std::unordered_map<PointKey, Remembered, PointKeyHash> waiting_;
};

}  // namespace tin::editing
