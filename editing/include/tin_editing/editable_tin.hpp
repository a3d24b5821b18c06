// A terrain TIN whose points are named by the user's keys (survey point
// numbers, VTK ids, or exact coordinates), edited one named point at a time
// with undo, redo and restore. It is the layer every editing path shares: the
// VTK filter, `tin replay` and the survey sessions.
//
// Each edit (add, remove, move, or a batch of them) is one editor version.
// An editor version is a range of core versions (a move is a removal and an
// insertion), and the editor records which vertex each key named before and
// after, so undo and restore put the key map back exactly, in time
// proportional to the edits undone, never by a search over all points.
//
// Vertices keep their core handles for life (a removed vertex comes back
// under its handle when a version is restored), so everything an adapter
// keeps per vertex (its row in a VTK array, say) stays valid across undo.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string_view>
#include <span>
#include <string>
#include <vector>

#include "tin/ring_buffer.hpp"
#include "tin/triangulation.hpp"
#include "tin_editing/key_index.hpp"
#include "tin_editing/point_key.hpp"

namespace tin::editing {

// One point of the user's: key, plane coordinates, elevation, and the row the
// caller keeps it in (its index in a VTK array, a line of a file).
struct KeyedPoint {
  PointKey key;
  Point2 xy;
  double z = 0.0;
  std::uint64_t row = 0;
};

// Why an edit did nothing.
enum class EditStatus : std::uint8_t {
  done,
  key_exists,      // add: the key names a point of the TIN already.
  unknown_key,     // remove, move: the key names no point of the TIN.
  point_exists,    // add, move: another key's point has the same (x, y).
};

struct EditResult {
  EditStatus status = EditStatus::done;
  VertexId vertex;      // The new vertex (done), or the vertex in the way (point_exists).
  PointKey other_key;  // point_exists: the key of the point in the way.
  explicit operator bool() const { return status == EditStatus::done; }
};

// Where the keys of an adopted triangulation's vertices are looked up (a
// survey site's points table and its index): an adopted TIN asks for a key
// only when an edit names it, so it is edited without reading every key.
class KeyDirectory {
 public:
  virtual ~KeyDirectory() = default;
  // The vertex the key named when the TIN was adopted (none: no point).
  virtual VertexId vertex_of(const PointKey& key) const = 0;
  // The key and the row of a vertex the TIN had when it was adopted.
  virtual PointKey key_of(VertexId v) const = 0;
  virtual std::uint64_t row_of(VertexId v) const = 0;
  // Calls visit(key, vertex) for every key the TIN had at adoption, and
  // returns true; or returns false, calling nothing, when the directory
  // cannot list its keys (the editor then keeps asking them one by one).
  // The editor lists them once it has asked about many keys: a script that
  // names most of a site's points, or many new ones, costs one pass over the
  // keys instead of a question each.
  virtual bool each_key(const std::function<void(std::string_view key, VertexId v)>& visit) const {
    (void)visit;
    return false;
  }
};

class EditableTin {
 public:
  // `options.max_versions` bounds the core's journal and so the editor's
  // history; `options.record_changes` is not taken: the core records each
  // update's changes (Triangulation::last_update) while an update observer
  // is set, which follows them, and not otherwise (a survey session reads
  // the written slots instead, and saves their cost).
  explicit EditableTin(Options options = {});

  // Starts afresh from a point set: one batch build, no history. Points whose
  // (x, y) repeats an earlier one's are not inserted; their indices in
  // `points` are returned (keep-first). Keys must be unique (a broken
  // contract otherwise: callers check).
  // `progress` as for Triangulation::insert_batch.
  std::vector<std::size_t> load(std::span<const KeyedPoint> points, const Triangulation::BatchProgress& progress = {});

  // Starts afresh from a triangulation made elsewhere (a site's stored
  // slots, Triangulation::open_slots), as version 0 with no history. The
  // keys and rows of its vertices stay in `directory`, asked one key at a
  // time; it must answer for the state at adoption until the next load() or
  // adopt(), and outlive the editor until then.
  void adopt(Triangulation tin, const KeyDirectory& directory);

  // --- Edits: each is one version -----------------------------------------
  EditResult add(const KeyedPoint& point);
  EditResult remove(const PointKey& key);
  // A correction of a surveyed point: new coordinates and elevation (and row)
  // for the same key, as one version.
  EditResult move(const KeyedPoint& point);

  // Removes the points of `keys` in turn, as one version (part of the batch
  // under way, if any): the same TIN, keys and history as remove() on each
  // inside a batch. A key that names no point by its turn (unknown, or
  // removed by an earlier one of the list) is passed over. Returns how many
  // points were removed. The core gets the vertices at once
  // (Triangulation::remove_each), and fetches each next removal's star while
  // it makes the present one.
  std::size_t remove_each(std::span<const PointKey> keys);

  // Several edits as one version: begin_batch(), edits, end_batch(). An edit
  // that fails inside a batch changes nothing and the batch goes on.
  void begin_batch();
  void end_batch();

  // --- Versions ------------------------------------------------------------
  std::uint64_t version() const { return current_; }
  std::uint64_t oldest_version() const { return first_version_; }
  std::uint64_t newest_version() const { return first_version_ + versions_.size() - 1; }
  bool restore(std::uint64_t version);
  bool undo(std::uint64_t steps = 1);
  bool redo(std::uint64_t steps = 1);

  // For a store of the core's slots (Triangulation::set_slot_watch).
  void set_slot_watch(bool watch) { tin_.set_slot_watch(watch); }
  std::vector<TriangleId> take_written_slots() { return tin_.take_written_slots(); }

  // --- Looking -------------------------------------------------------------
  const Triangulation& triangulation() const { return tin_; }
  std::size_t size() const { return tin_.vertex_count(); }
  // The live vertex the key names, or none.
  VertexId vertex_of(const PointKey& key) const;
  // A hint: a look-up of `key` comes soon (see KeyIndex::prefetch). A
  // caller going through many keys gives each kKeysAhead look-ups before
  // its own, which overlaps their cache misses.
  static constexpr std::size_t kKeysAhead = 16;
  void prefetch_key(std::string_view key) const {
    if (key_index_ready_) vertex_of_key_.prefetch(key);
  }
  PointKey key_of(VertexId v) const {
    return v.value() < named_from_ ? directory_->key_of(v) : names_[v.value() - named_from_].key;
  }
  std::uint64_t row_of(VertexId v) const {
    return v.value() < named_from_ ? directory_->row_of(v) : names_[v.value() - named_from_].row;
  }
  // An observer (a MeshMirror) is told of every core update, one by one, so
  // that it can follow an edit made of several: `rebuilt` after a load (the
  // mesh is new: start from it whole; last_update() is empty), else the
  // update's last_update().
  // Set between edits; a null observer stops the recording of changes.
  using UpdateObserver = void (*)(void* context, const Triangulation&, bool rebuilt);
  void set_update_observer(UpdateObserver observer, void* context);

 private:
  struct KeyChange {
    PointKey key;
    VertexId before;  // none: the key named no live point.
    VertexId after;
  };
  // One editor version: the core version it ends at, and where the key
  // changes that lead to it from the previous one end in changes_ (counted
  // from the first change ever kept; they begin where the previous
  // version's end).
  struct Version {
    std::uint64_t core_version = 0;
    std::uint64_t changes_end = 0;
  };

  VertexId insert_point(const KeyedPoint& point, EditResult& result);
  void notify(bool rebuilt = false) {
    if (observer_) observer_(observer_context_, tin_, rebuilt);
  }
  void start_history();
  void open_version();
  void close_version();
  void set_key(const PointKey& key, VertexId v);
  void ensure_key_index() const;
  void name_vertex(VertexId v, const KeyedPoint& point);
  // What the key index compares a key with: the key of one of our named
  // vertices (handle named_from_ on).
  struct KeyOfNamed {
    const EditableTin* tin;
    std::string_view operator()(VertexId v) const { return tin->names_[v.value() - tin->named_from_].key.view(); }
  };
  KeyOfNamed key_of_named() const { return {this}; }

  Options options_;  // Before tin_, which is made from it.
  Triangulation tin_;
  // Live vertices by key, built at the first look-up after a load (a batch
  // build that is never edited by key needs none). After adopt(), only the
  // keys edited or looked up since, over the directory (none: the key names
  // no point, or its point is gone).
  // It holds our named vertices by reference, comparing keys with names_.
  mutable KeyIndex vertex_of_key_;
  mutable bool key_index_ready_ = true;
  const KeyDirectory* directory_ = nullptr;
  // The directory is listed (KeyDirectory::each_key) once it has been asked
  // about a quarter as many keys as the TIN has points, plus this many; from
  // then on every key of the adoption is in the index, and a key that is
  // not names no point, without a question.
  static constexpr std::size_t kQuestionsBeforeListing = 256;
  mutable std::size_t directory_questions_ = 0;
  mutable bool directory_listed_ = false;
  bool list_directory() const;
  // Key and row by handle, kept after removal, from handle named_from_ on
  // (the ones before are the directory's). Side by side, so that naming an
  // inserted vertex writes one record.
  struct Name {
    PointKey key;
    std::uint64_t row = 0;
  };
  std::uint32_t named_from_ = 0;
  std::vector<Name> names_;
  // versions_[k] is editor version first_version_ + k; the changes of
  // versions_[0] are never replayed (it is where the kept history starts).
  // Versions the core's journal no longer reaches are dropped from the front.
  RingBuffer<Version> versions_;
  // The key changes of versions_ after the first, one after the other, so
  // that an edit allocates nothing for its own (a vector a version did,
  // and freed one when the oldest was dropped); changes_dropped_ of them
  // have gone with versions dropped from the front.
  RingBuffer<KeyChange> changes_;
  std::uint64_t changes_dropped_ = 0;
  std::vector<KeyChange> pending_;  // The key changes of the edit (or batch) under way.
  std::uint64_t first_version_ = 0;
  std::uint64_t current_ = 0;
  int batch_depth_ = 0;
  bool batch_changed_ = false;
  UpdateObserver observer_ = nullptr;
  void* observer_context_ = nullptr;
};

}  // namespace tin::editing
