#include "tin_editing/editable_tin.hpp"

#include <cassert>
#include <utility>

namespace tin::editing {

namespace {
// Changes are recorded while an observer follows them (set_update_observer).
Options recording_no_changes(Options options) {
  options.record_changes = false;
  return options;
}
}  // namespace

EditableTin::EditableTin(Options options)
    : options_(recording_no_changes(options)), tin_(options_) {
  versions_.push_back({tin_.version(), 0});
}

void EditableTin::set_update_observer(UpdateObserver observer, void* context) {
  observer_ = observer;
  observer_context_ = context;
  tin_.set_record_changes(observer != nullptr);
}

std::vector<std::size_t> EditableTin::load(std::span<const KeyedPoint> points,
                                           const Triangulation::BatchProgress& progress) {
  // The load is version 0: nothing before it can be restored, so it is
  // built without a journal (which would record some 9n changes) and
  // without change lists (observers start from the whole mesh).
  Options unjournaled = options_;
  unjournaled.max_versions = 0;
  unjournaled.record_changes = false;
  tin_ = Triangulation(unjournaled);
  vertex_of_key_.clear();
  key_index_ready_ = false;
  directory_ = nullptr;
  directory_questions_ = 0;
  directory_listed_ = false;
  named_from_ = 0;
  names_.clear();
  std::vector<Point2> xy(points.size());
  std::vector<double> z(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) xy[i] = points[i].xy, z[i] = points[i].z;
  const BatchResult batch = tin_.insert_batch(xy, z, InsertionOrder::automatic, progress);
  tin_.set_record_changes(observer_ != nullptr);
  tin_.reset_history(options_.max_versions);
  std::vector<std::size_t> duplicates;
  duplicates.reserve(batch.duplicates.size());
  for (const DuplicatePoint& d : batch.duplicates) duplicates.push_back(d.input_index);
  std::vector<bool> repeated(points.size(), false);
  for (std::size_t i : duplicates) repeated[i] = true;
  names_.resize(tin_.vertex_slot_count());
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!repeated[i]) name_vertex(batch.vertex_of_input[i], points[i]);
  start_history();
  return duplicates;
}

void EditableTin::adopt(Triangulation tin, const KeyDirectory& directory) {
  tin_ = std::move(tin);
  tin_.set_record_changes(observer_ != nullptr);
  tin_.reset_history(options_.max_versions);
  vertex_of_key_.clear();
  key_index_ready_ = true;
  directory_ = &directory;
  directory_questions_ = 0;
  directory_listed_ = false;
  named_from_ = static_cast<std::uint32_t>(tin_.vertex_slot_count());
  names_.clear();
  start_history();
}

// The TIN as it is now is version 0, the only one: observers start from it whole.
void EditableTin::start_history() {
  versions_.clear();
  changes_.clear();
  changes_dropped_ = 0;
  versions_.push_back({tin_.version(), 0});
  first_version_ = 0;
  current_ = 0;
  batch_depth_ = 0;
  notify(/*rebuilt=*/true);
}

void EditableTin::name_vertex(VertexId v, const KeyedPoint& point) {
  // Handles before named_from_ are the directory's: an insertion never reuses one.
  assert(v.value() >= named_from_);
  const std::size_t k = v.value() - named_from_;
  if (names_.size() <= k) names_.resize(k + 1);
  names_[k] = {point.key, point.row};
}

void EditableTin::ensure_key_index() const {
  if (key_index_ready_) return;
  std::vector<VertexId> live;
  live.reserve(tin_.vertex_count());
  for (std::uint32_t k = 0; k < names_.size(); ++k)
    if (tin_.is_live(VertexId(named_from_ + k))) live.push_back(VertexId(named_from_ + k));
  vertex_of_key_.set_named_each(
      live.size(), [&](std::size_t i) { return key_of_named()(live[i]); }, [&](std::size_t i) { return live[i]; },
      key_of_named());
  key_index_ready_ = true;
}

VertexId EditableTin::vertex_of(const PointKey& key) const {
  ensure_key_index();
  if (const std::optional<VertexId> v = vertex_of_key_.find(key.view(), key_of_named())) return *v;
  if (!directory_ || directory_listed_) return VertexId::none();
  if (++directory_questions_ > kQuestionsBeforeListing + size() / 4 && list_directory()) {
    const std::optional<VertexId> v = vertex_of_key_.find(key.view(), key_of_named());
    return v ? *v : VertexId::none();
  }
  // The directory answers for the TIN at adoption, which stays as it was, so
  // its answer is kept: an edit asks for its key two or three times (the
  // script's check, the edit's own, the caller's look at the point before),
  // and a site's directory answers each question with a query.
  const VertexId v = directory_->vertex_of(key);
  vertex_of_key_.set_spelled(key.view(), v, key_of_named());
  return v;
}

// Puts each key of the adoption that the index has not got into it, with
// its vertex then. A key the index has was edited since, or asked about:
// the index's answer is the one that holds now.
bool EditableTin::list_directory() const {
  const bool listed = directory_->each_key([&](std::string_view key, VertexId v) {
    if (!vertex_of_key_.find(key, key_of_named())) vertex_of_key_.set_spelled(key, v, key_of_named());
  });
  directory_listed_ = listed;
  return listed;
}

void EditableTin::set_key(const PointKey& key, VertexId v) {
  ensure_key_index();
  if (v.is_none() && !directory_)
    vertex_of_key_.erase(key.view(), key_of_named());
  else if (!v.is_none() && v.value() >= named_from_)
    vertex_of_key_.set_named(key.view(), v, key_of_named());
  else
    vertex_of_key_.set_spelled(key.view(), v, key_of_named());  // Over a directory, none hides the key's point at adoption.
}

void EditableTin::open_version() {
  if (batch_depth_ > 0) return;
  pending_.clear();
}

void EditableTin::close_version() {
  if (batch_depth_ > 0) {
    batch_changed_ = true;
    return;
  }
  // An edit after an undo drops the versions after the current one (the
  // core has dropped its own at the edit's first change). Otherwise the
  // changes end where the current version's do.
  const std::size_t kept = static_cast<std::size_t>(current_ - first_version_ + 1);
  if (versions_.size() != kept) {
    versions_.truncate(kept);
    changes_.truncate(versions_.back().changes_end - changes_dropped_);
  }
  assert(changes_dropped_ + changes_.size() == versions_.back().changes_end);
  for (KeyChange& change : pending_) changes_.push_back(std::move(change));
  versions_.push_back({tin_.version(), changes_dropped_ + changes_.size()});
  ++current_;
  // The core keeps Options::max_versions versions; keep what it can reach.
  // The first kept version's own changes are never replayed.
  while (versions_.size() > 1 && versions_.front().core_version < tin_.oldest_version()) {
    versions_.pop_front();
    ++first_version_;
  }
  for (; changes_dropped_ < versions_.front().changes_end; ++changes_dropped_) changes_.pop_front();
}

void EditableTin::begin_batch() {
  if (batch_depth_ == 0) {
    open_version();
    batch_changed_ = false;
  }
  ++batch_depth_;
}

void EditableTin::end_batch() {
  assert(batch_depth_ > 0);
  if (--batch_depth_ > 0) return;
  if (batch_changed_) close_version();  // Else nothing happened: no version.
}

// Inserts the point's vertex; on a clash fills `result` and returns none.
VertexId EditableTin::insert_point(const KeyedPoint& point, EditResult& result) {
  const InsertResult inserted = tin_.insert(point.xy, point.z);
  if (!inserted.inserted) {
    result.status = EditStatus::point_exists;
    result.vertex = inserted.vertex;
    result.other_key = key_of(inserted.vertex);
    return VertexId::none();
  }
  notify();
  name_vertex(inserted.vertex, point);
  return inserted.vertex;
}

EditResult EditableTin::add(const KeyedPoint& point) {
  EditResult result;
  tin_.prefetch_insertion(point.xy);  // Its first misses overlap the key's look-up.
  if (!vertex_of(point.key).is_none()) {
    result.status = EditStatus::key_exists;
    result.vertex = vertex_of(point.key);
    return result;
  }
  open_version();
  const VertexId v = insert_point(point, result);
  if (v.is_none()) return result;
  pending_.push_back({point.key, VertexId::none(), v});
  set_key(point.key, v);
  result.vertex = v;
  close_version();
  return result;
}

EditResult EditableTin::remove(const PointKey& key) {
  EditResult result;
  const VertexId v = vertex_of(key);
  if (v.is_none()) {
    result.status = EditStatus::unknown_key;
    return result;
  }
  open_version();
  tin_.remove(v);
  notify();
  pending_.push_back({key, v, VertexId::none()});
  set_key(key, VertexId::none());
  close_version();
  return result;
}

std::size_t EditableTin::remove_each(std::span<const PointKey> keys) {
  // The keys' vertices are looked up first, in one pass whose misses
  // overlap (each key's slot fetched kKeysAhead keys before); a key listed
  // twice names a vertex already gone by its second turn, which the core
  // passes over. The slots are fetched again as the removals clear them.
  std::vector<VertexId> victims;
  victims.reserve(keys.size());
  for (std::size_t k = 0; k < keys.size(); ++k) {
    if (k + kKeysAhead < keys.size()) prefetch_key(keys[k + kKeysAhead].view());
    victims.push_back(vertex_of(keys[k]));
  }
  begin_batch();
  const std::size_t removed = tin_.remove_each(victims, [&](std::size_t i) {
    if (i + kKeysAhead < keys.size()) prefetch_key(keys[i + kKeysAhead].view());
    notify();
    pending_.push_back({keys[i], victims[i], VertexId::none()});
    set_key(keys[i], VertexId::none());
    batch_changed_ = true;
  });
  end_batch();
  return removed;
}

EditResult EditableTin::move(const KeyedPoint& point) {
  EditResult result;
  tin_.prefetch_insertion(point.xy);  // Its first misses overlap the key's look-up.
  const VertexId old = vertex_of(point.key);
  if (old.is_none()) {
    result.status = EditStatus::unknown_key;
    return result;
  }
  open_version();
  VertexId moved;
  if (tin_.point(old) == point.xy) {
    // Only the elevation (or the row) changes: the triangles stay, but the
    // vertex is replaced so that undo brings the old elevation back.
    tin_.remove(old);
    notify();
    moved = insert_point(point, result);
    assert(!moved.is_none());
  } else {
    // Insert first: if another point is in the way nothing has changed yet.
    moved = insert_point(point, result);
    if (moved.is_none()) return result;
    tin_.remove(old);
    notify();
  }
  pending_.push_back({point.key, old, moved});
  set_key(point.key, moved);
  result.vertex = moved;
  close_version();
  return result;
}

bool EditableTin::restore(std::uint64_t version) {
  if (version < oldest_version() || version > newest_version() || batch_depth_ > 0) return false;
  if (version == current_) return true;
  const bool ok = tin_.restore(versions_[version - first_version_].core_version);
  assert(ok);
  (void)ok;
  notify();
  // Version k's changes, k past the first kept: from the end of k - 1's to
  // the end of its own, as indices into changes_.
  auto changes_of = [&](std::uint64_t k) {
    const std::size_t at = k - first_version_;
    return std::pair(versions_[at - 1].changes_end - changes_dropped_, versions_[at].changes_end - changes_dropped_);
  };
  while (current_ > version) {
    const auto [begin, end] = changes_of(current_);
    for (std::size_t i = end; i-- > begin;) set_key(changes_[i].key, changes_[i].before);
    --current_;
  }
  while (current_ < version) {
    ++current_;
    const auto [begin, end] = changes_of(current_);
    for (std::size_t i = begin; i < end; ++i) set_key(changes_[i].key, changes_[i].after);
  }
  return true;
}

bool EditableTin::undo(std::uint64_t steps) { return steps <= current_ - first_version_ && restore(current_ - steps); }

bool EditableTin::redo(std::uint64_t steps) { return steps <= newest_version() - current_ && restore(current_ + steps); }

}  // namespace tin::editing
