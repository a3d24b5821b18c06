#include "tin_editing/mesh_mirror.hpp"

namespace tin::editing {

void MeshMirror::clear() {
  cells_.clear();
  slot_of_cell_.clear();
  cell_of_slot_.clear();
  dirty_.cells.clear();
  dirty_.everything = true;
  changes_ = Changes{};
}

void MeshMirror::rebuild(const Triangulation& tin) {
  clear();
  cell_of_slot_.assign(tin.triangle_slot_count(), kNoCell);
  cells_.reserve(tin.finite_triangle_count());
  slot_of_cell_.reserve(tin.finite_triangle_count());
  for (std::uint32_t s = 0; s < tin.triangle_slot_count(); ++s)
    if (tin.is_finite(TriangleId(s))) add_slot(tin, s);
  dirty_.cells.clear();
  dirty_.everything = true;
  changes_ = Changes{};
}

void MeshMirror::remove_slot(std::uint32_t slot) {
  if (slot >= cell_of_slot_.size() || cell_of_slot_[slot] == kNoCell) return;  // Not a finite triangle we hold.
  const std::uint32_t cell = cell_of_slot_[slot];
  const std::uint32_t last = static_cast<std::uint32_t>(cells_.size() - 1);
  if (recording_) changes_.removed.push_back(cells_[cell]);
  if (cell != last) {
    cells_[cell] = cells_[last];
    slot_of_cell_[cell] = slot_of_cell_[last];
    cell_of_slot_[slot_of_cell_[cell]] = cell;
    if (!dirty_.everything) dirty_.cells.push_back(cell);
  }
  cells_.pop_back();
  slot_of_cell_.pop_back();
  cell_of_slot_[slot] = kNoCell;
}

void MeshMirror::add_slot(const Triangulation& tin, std::uint32_t slot) {
  if (cell_of_slot_.size() <= slot) cell_of_slot_.resize(tin.triangle_slot_count(), kNoCell);
  const TriangleId t(slot);
  cell_of_slot_[slot] = static_cast<std::uint32_t>(cells_.size());
  if (!dirty_.everything) dirty_.cells.push_back(static_cast<std::uint32_t>(cells_.size()));
  cells_.push_back({tin.vertex(t, 0), tin.vertex(t, 1), tin.vertex(t, 2)});
  slot_of_cell_.push_back(slot);
  if (recording_) changes_.added.push_back(cells_.back());
}

void MeshMirror::apply(const Triangulation& tin) {
  const UpdateDelta& delta = tin.last_update();
  for (TriangleId t : delta.removed) remove_slot(t.value());
  for (TriangleId t : delta.added) {
    // A slot may be reported as added while its old triangle was never ours
    // (a frame triangle reused), or after its removal above: both mean "holds
    // a new finite triangle now".
    if (t.value() < cell_of_slot_.size() && cell_of_slot_[t.value()] != kNoCell) remove_slot(t.value());
    add_slot(tin, t.value());
  }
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
