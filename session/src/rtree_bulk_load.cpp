#include "tin_session/rtree_bulk_load.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace tin::session {
namespace {

// The rtree module's node, as its source documents it: a 16-bit depth (read
// in the root only) and a 16-bit cell count, then the cells, each a 64-bit
// id (a box's rowid in a leaf, a child's node number above) and the four
// coordinates as 32-bit floats, all big-endian.
constexpr std::size_t kHeaderBytes = 4;
constexpr std::size_t kCellBytes = 8 + 4 * 4;

// A box's coordinates as the module keeps them: floats no tighter than the
// doubles (min x, max x, min y, max y).
struct Cell {
  std::int64_t id;
  float box[4];
};

float rounded_down(double v) {
  float f = static_cast<float>(v);
  if (f > v) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  return f;
}
float rounded_up(double v) {
  float f = static_cast<float>(v);
  if (f < v) f = std::nextafter(f, std::numeric_limits<float>::infinity());
  return f;
}

void put_big_endian(std::uint8_t* out, std::uint64_t value, int bytes) {
  for (int k = 0; k < bytes; ++k) out[k] = static_cast<std::uint8_t>(value >> (8 * (bytes - 1 - k)));
}

float centre(const Cell& c, int axis) { return (c.box[2 * axis] + c.box[2 * axis + 1]) / 2; }

// Splits [begin, end) into `parts` runs whose sizes differ by one at most.
template <class Each>
void in_even_runs(std::size_t begin, std::size_t end, std::size_t parts, const Each& each) {
  const std::size_t count = end - begin;
  for (std::size_t k = 0; k < parts; ++k) each(begin + k * count / parts, begin + (k + 1) * count / parts);
}

}  // namespace

void bulk_load_rtree(Database& db, const std::string& table, std::vector<RtreeBox> boxes) {
  {
    Statement used = db.prepare("SELECT 1 FROM " + table + "_rowid LIMIT 1");
    if (used.step()) throw std::logic_error("bulk_load_rtree: " + table + " is not empty");
  }
  if (boxes.empty()) return;  // CREATE's empty root stays.
  std::size_t node_bytes = 0;
  {
    Statement root = db.prepare("SELECT length(data) FROM " + table + "_node WHERE nodeno = 1");
    if (root.step()) node_bytes = static_cast<std::size_t>(root.integer(0));
  }
  const std::size_t capacity = node_bytes > kHeaderBytes ? (node_bytes - kHeaderBytes) / kCellBytes : 0;
  if (capacity < 2) throw std::logic_error("bulk_load_rtree: " + table + " has no root node of a usable size");

  // Sort-tile-recursive packing (Leutenegger, Lopez, Edgington 1997), level
  // by level: the entries in vertical slices by x, each slice in runs by y,
  // a node a run. Runs are made even, so that no node is left nearly empty
  // for the module's deletions to dissolve.
  std::vector<Cell> level;
  level.reserve(boxes.size());
  for (const RtreeBox& b : boxes)
    level.push_back({b.id, {rounded_down(b.min_x), rounded_up(b.max_x), rounded_down(b.min_y), rounded_up(b.max_y)}});
  boxes = {};
  // Every node, leaves first, as its cells; a cell above the leaves names
  // its child by the child's place here until the nodes are numbered.
  std::vector<std::vector<Cell>> nodes;
  std::size_t leaf_count = 0;
  int depth = 0;
  for (bool leaves = true;; leaves = false) {
    std::vector<Cell> above;
    const std::size_t node_count = (level.size() + capacity - 1) / capacity;
    const auto slices = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(node_count))));
    auto by = [](int axis) { return [axis](const Cell& a, const Cell& b) { return centre(a, axis) < centre(b, axis); }; };
    std::sort(level.begin(), level.end(), by(0));
    in_even_runs(0, level.size(), slices, [&](std::size_t begin, std::size_t end) {
      std::sort(level.begin() + begin, level.begin() + end, by(1));
      in_even_runs(begin, end, (end - begin + capacity - 1) / capacity, [&](std::size_t first, std::size_t last) {
        Cell parent{static_cast<std::int64_t>(nodes.size()), {level[first].box[0], level[first].box[1],
                                                               level[first].box[2], level[first].box[3]}};
        for (std::size_t k = first; k < last; ++k)
          for (int i = 0; i < 4; ++i)
            parent.box[i] = i % 2 == 0 ? std::min(parent.box[i], level[k].box[i]) : std::max(parent.box[i], level[k].box[i]);
        nodes.emplace_back(level.begin() + first, level.begin() + last);
        above.push_back(parent);
      });
    });
    if (leaves) leaf_count = nodes.size();
    if (above.size() == 1) break;
    level = std::move(above);
    ++depth;
  }

  // The root (the last node) is node 1, as the module requires; the others
  // follow from 2.
  const std::size_t root = nodes.size() - 1;
  auto number_of = [&](std::size_t place) { return static_cast<std::int64_t>(place == root ? 1 : place + 2); };
  db.execute("DELETE FROM " + table + "_node");
  Statement write_node = db.prepare("INSERT INTO " + table + "_node(nodeno, data) VALUES(?, ?)");
  Statement write_rowid = db.prepare("INSERT INTO " + table + "_rowid(rowid, nodeno) VALUES(?, ?)");
  Statement write_parent = db.prepare("INSERT INTO " + table + "_parent(nodeno, parentnode) VALUES(?, ?)");
  std::vector<std::uint8_t> data(node_bytes);
  // Each box's leaf, written after the nodes in the order of the ids: the
  // `_rowid` table is a B-tree by id, appended to so rather than split at
  // random (6·10^5 boxes of an import: 0.65 s for the whole load so, 0.97 s
  // with the ids in the tree's order).
  std::vector<std::pair<std::int64_t, std::int64_t>> leaf_of_box;
  for (std::size_t place = 0; place < nodes.size(); ++place) {
    const bool leaf = place < leaf_count;
    std::fill(data.begin(), data.end(), 0);
    put_big_endian(data.data(), place == root ? static_cast<std::uint64_t>(depth) : 0, 2);
    put_big_endian(data.data() + 2, nodes[place].size(), 2);
    std::uint8_t* out = data.data() + kHeaderBytes;
    for (const Cell& cell : nodes[place]) {
      const std::int64_t id = leaf ? cell.id : number_of(static_cast<std::size_t>(cell.id));
      put_big_endian(out, static_cast<std::uint64_t>(id), 8);
      for (int i = 0; i < 4; ++i) {
        std::uint32_t bits;
        std::memcpy(&bits, &cell.box[i], sizeof bits);
        put_big_endian(out + 8 + 4 * i, bits, 4);
      }
      out += kCellBytes;
      if (leaf)
        leaf_of_box.emplace_back(id, number_of(place));
      else
        write_parent.bind(1, id).bind(2, number_of(place)).run();
    }
    write_node.bind(1, number_of(place)).bind_blob(2, data).run();
  }
  std::sort(leaf_of_box.begin(), leaf_of_box.end());
  constexpr std::size_t kRowsAStatement = 64;
  Statement many = db.prepare("INSERT INTO " + table + "_rowid(rowid, nodeno) VALUES" + placeholder_rows(2, kRowsAStatement));
  run_rows(many, kRowsAStatement, write_rowid, 2, leaf_of_box.size(), [&](Statement& s, int at, std::size_t k) {
    s.bind(at, leaf_of_box[k].first).bind(at + 1, leaf_of_box[k].second);
  });
}

}  // namespace tin::session
