// Filling a layer's R-tree (SQLite's rtree module, as the GeoPackage R-tree
// extension uses it) in one pass, packed: the tree is built in memory
// (sort-tile-recursive packing) and its nodes written straight into the
// module's three shadow tables, instead of one insertion a row through the
// module (about 13 µs a box on this machine: 4 s for the 3·10^5 boxes of a
// site of 10^5 points).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tin_session/sqlite_database.hpp"

namespace tin::session {

struct RtreeBox {
  std::int64_t id;
  double min_x, max_x, min_y, max_y;
};

// Fills `table`, a two-dimensional rtree table (id, minx, maxx, miny, maxy)
// made empty just before (CREATE VIRTUAL TABLE), with the boxes, inside the
// caller's transaction. The result is a tree the module reads, checks
// (rtreecheck) and goes on editing as one of its own: nodes of its own size
// (its root's, as CREATE made it), big-endian cells, coordinates rounded
// outwards to floats, every leaf at the same depth, a row in `_rowid` for
// every box and in `_parent` for every node but the root.
void bulk_load_rtree(Database& db, const std::string& table, std::vector<RtreeBox> boxes);

}  // namespace tin::session
