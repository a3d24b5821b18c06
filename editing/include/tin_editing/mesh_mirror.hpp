// The finite triangles of a Triangulation as one compact list that follows
// the triangulation's updates in time proportional to each update.
//
// The core names triangles by slots, which include dead slots and the
// triangles of the symbolic frame; a mesh for VTK, a GeoPackage layer or a
// file wants cells 0..n-1 and nothing else. The mirror keeps a slot <-> cell
// map. An update's new triangles first take the cells of the triangles it
// killed; only the cells left over take the last cells (swap and pop), and
// only the new triangles left over are appended. The cells whose content
// changed are listed so that an adapter rewrites only those (a VTK cell
// array, say). (Swap and pop for every dead triangle wrote three places at
// random for each, a dozen per edit; an edit kills and makes about as many
// triangles as each other, so reusing their cells leaves two or three moves.)
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "tin/triangulation.hpp"

namespace tin::editing {

class MeshMirror {
 public:
  // Forgets everything: the next apply() starts from an empty list.
  void clear();
  // Takes the triangulation's last update (Triangulation::last_update(); it
  // must record changes). Cost O(triangles destroyed and created).
  void apply(const Triangulation& tin);
  // Starts from the triangulation's current finite triangles, in slot order.
  void rebuild(const Triangulation& tin);
  // An EditableTin's observer: rebuild() or apply() as the update says.
  static void follow(void* mirror, const Triangulation& tin, bool rebuilt) {
    auto* self = static_cast<MeshMirror*>(mirror);
    rebuilt ? self->rebuild(tin) : self->apply(tin);
  }

  std::size_t size() const { return cells_.size(); }
  // Cell c: the triangle's vertices, counter-clockwise.
  const std::array<VertexId, 3>& cell(std::size_t c) const { return cells_[c].corners; }

  // The cells written since the last take_dirty() (new or moved content;
  // possibly >= size() when the list shrank afterwards: skip those), and
  // whether the list was rebuilt (then every cell is dirty).
  struct Dirty {
    std::vector<std::uint32_t> cells;
    bool everything = false;
  };
  Dirty take_dirty();

  // With recording on, the triangles (as vertex triples, counter-clockwise)
  // that apply() removed from the list and added to it since the last
  // take_changes(); a triangle made and destroyed again is in both. A store
  // that names triangles by their corners (a GeoPackage layer, a file kept
  // across processes, where cell numbers do not survive a rebuild) follows
  // the mesh from these. rebuild() and clear() record nothing.
  struct Changes {
    std::vector<std::array<VertexId, 3>> removed;
    std::vector<std::array<VertexId, 3>> added;
  };
  void set_recording(bool on) { recording_ = on; }
  Changes take_changes();

 private:
  static constexpr std::uint32_t kNoCell = 0xFFFFFFFFu;
  // A cell: its triangle's corners and its slot side by side, so that
  // writing a cell touches one line.
  struct Cell {
    std::array<VertexId, 3> corners;
    std::uint32_t slot;
  };
  void vacate_slot(std::uint32_t slot);
  void fill(std::uint32_t cell, const Triangulation& tin, std::uint32_t slot);
  void append(const Triangulation& tin, std::uint32_t slot);
  void pop_into(std::uint32_t cell);

  std::vector<Cell> cells_;
  std::vector<std::uint32_t> cell_of_slot_;
  std::vector<std::uint32_t> vacant_;  // apply(): the cells of the update's dead triangles, not yet refilled.
  Dirty dirty_;
  bool recording_ = false;
  Changes changes_;
};

}  // namespace tin::editing
