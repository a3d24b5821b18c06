#include "tin_editing/mesh_mirror.hpp"

#include <algorithm>
#include <functional>
#include <utility>

namespace tin::editing {

void MeshMirror::clear() {
  cells_.clear();
  cell_of_slot_.clear();
  vacant_.clear();
  dirty_.cells.clear();
  dirty_.everything = true;
  changes_ = Changes{};
}

void MeshMirror::rebuild(const Triangulation& tin) {
  clear();
  cell_of_slot_.assign(tin.triangle_slot_count(), kNoCell);
  cells_.reserve(tin.finite_triangle_count());
  for (std::uint32_t s = 0; s < tin.triangle_slot_count(); ++s)
    if (tin.is_finite(TriangleId(s))) append(tin, s);
  dirty_.cells.clear();
  dirty_.everything = true;
  changes_ = Changes{};
}

// The slot's triangle leaves the list; its cell waits in vacant_.
void MeshMirror::vacate_slot(std::uint32_t slot) {
  if (slot >= cell_of_slot_.size() || cell_of_slot_[slot] == kNoCell) return;  // Not a finite triangle we hold.
  const std::uint32_t cell = cell_of_slot_[slot];
  if (recording_) changes_.removed.push_back(cells_[cell].corners);
  cell_of_slot_[slot] = kNoCell;
  vacant_.push_back(cell);
}

void MeshMirror::fill(std::uint32_t cell, const Triangulation& tin, std::uint32_t slot) {
  const TriangleId t(slot);
  cells_[cell] = {{tin.vertex(t, 0), tin.vertex(t, 1), tin.vertex(t, 2)}, slot};
  cell_of_slot_[slot] = cell;
  if (!dirty_.everything) dirty_.cells.push_back(cell);
  if (recording_) changes_.added.push_back(cells_[cell].corners);
}

void MeshMirror::append(const Triangulation& tin, std::uint32_t slot) {
  if (cell_of_slot_.size() <= slot) cell_of_slot_.resize(tin.triangle_slot_count(), kNoCell);
  cells_.emplace_back();
  fill(static_cast<std::uint32_t>(cells_.size() - 1), tin, slot);
}

// A vacant cell takes the last cell's triangle, and the list shrinks by one.
// The vacant cells are taken from the highest down, so the last cell is
// never a vacant one, unless it is this one.
void MeshMirror::pop_into(std::uint32_t cell) {
  const std::uint32_t last = static_cast<std::uint32_t>(cells_.size() - 1);
  if (cell != last) {
    cells_[cell] = cells_[last];
    cell_of_slot_[cells_[cell].slot] = cell;
    if (!dirty_.everything) dirty_.cells.push_back(cell);
  }
  cells_.pop_back();
}

void MeshMirror::apply(const Triangulation& tin) {
  const UpdateDelta& delta = tin.last_update();
  // On a large mesh every map entry and cell an edit touches is a cache
  // miss, and each step below needs the one before it (a slot's cell, then
  // that cell). So each step's lines are fetched for the whole update first,
  // and the misses of a step overlap instead of following one another.
  auto fetch_slot = [&](TriangleId t) {
    if (t.value() < cell_of_slot_.size()) __builtin_prefetch(&cell_of_slot_[t.value()]);
  };
  for (TriangleId t : delta.removed) fetch_slot(t);
  for (TriangleId t : delta.added) fetch_slot(t);
  vacant_.clear();
  for (TriangleId t : delta.removed) vacate_slot(t.value());
  for (const std::uint32_t cell : vacant_) __builtin_prefetch(&cells_[cell], 1);
  if (vacant_.size() > delta.added.size()) {
    // The last cells that will move into vacant ones: their slots' entries.
    const std::size_t moving = std::min(vacant_.size() - delta.added.size(), cells_.size());
    for (std::size_t i = 1; i <= moving; ++i) __builtin_prefetch(&cell_of_slot_[cells_[cells_.size() - i].slot], 1);
  }
  for (TriangleId t : delta.added) {
    // A slot may be reported as added while its old triangle was never ours
    // (a frame triangle reused), or after its removal above: both mean "holds
    // a new finite triangle now".
    vacate_slot(t.value());
    if (cell_of_slot_.size() <= t.value()) cell_of_slot_.resize(tin.triangle_slot_count(), kNoCell);
    if (vacant_.empty()) {
      append(tin, t.value());
    } else {
      fill(vacant_.back(), tin, t.value());
      vacant_.pop_back();
    }
  }
  // Highest first (pop_into relies on it). An edit leaves two or three.
  if (vacant_.size() > 16) {
    std::sort(vacant_.begin(), vacant_.end(), std::greater<>());
  } else {
    for (std::size_t i = 1; i < vacant_.size(); ++i)
      for (std::size_t j = i; j > 0 && vacant_[j - 1] < vacant_[j]; --j) std::swap(vacant_[j - 1], vacant_[j]);
  }
  for (const std::uint32_t cell : vacant_) pop_into(cell);
  vacant_.clear();
}

MeshMirror::Dirty MeshMirror::take_dirty() {
  Dirty taken = std::move(dirty_);
  dirty_ = Dirty{};
  return taken;
}

}  // namespace tin::editing

namespace tin::editing {

MeshMirror::Changes MeshMirror::take_changes() {
  Changes taken = std::move(changes_);
  changes_ = Changes{};
  return taken;
}

}  // namespace tin::editing
