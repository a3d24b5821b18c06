// The history graph of Guibas-Knuth-Sharir: every triangle ever created is a
// node; when triangles are replaced, pointers lead from the old nodes to the
// new ones (three children after a split, two after a swap or an edge split,
// one after the merge that ends a deletion). A point is located by descending
// from the root, the frame's triangle, through the nodes whose closed
// triangle contains it; the number of levels descended is the paper's "point
// moves". The graph is separate from the live mesh, so mesh slots can be
// reused.
//
// Every replacement made by insertion is a fan around the new point p: the
// children of a split are the wedges between the rays from p to the old
// corners, the two children of a swap or an edge split lie on either side of
// one ray from p. So the choice among a replacement's children needs p and
// the corners of those rays alone, and it is the same for every parent of
// those children (both triangles of a swap have the same two).
//
// Layout: one group per replacement, in units of 16 bytes, holding the
// children's nodes together with what the choice among them needs. A node is
// a 32-bit word in the group of its siblings: a leaf's word holds its mesh
// slot, an inner node's word names its children's group and the kind of
// that group. So a level of the descent reads one group (16 bytes, or 32 for
// a split), whose words say where the next level is before its test is done.
//
//   three_fan  [p, a, b, c] [(p, a, b), (p, b, c), (p, c, a), unused]
//   two_fan    [p, y, right of the ray p->y, left of it]
//   one        [the merged triangle, unused, unused, unused]
//   the root   [the frame's triangle, unused, unused, unused]  (unit 0)
//
// An online build takes about 92 bytes a vertex, 80 of them in groups (a
// split and about three swaps a vertex) and the rest in the slots' map to
// their leaves; a 32-byte record per node, its decision data inside, took
// 9 x 32 and more. Leaves keep no corners: revert() is given the corners of each
// leaf it brings back (a checkpoint saves them from the mesh), and a leaf's
// corners are its mesh triangle's.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <vector>

#include "frame_predicates.hpp"
#include "tin/ids.hpp"

namespace tin {

class HistoryDag {
 public:
  // A node's word: its kind in the top two bits, then a mesh slot (leaf) or
  // the first unit of its children's group.
  using Word = std::uint32_t;
  // Where a node's word is: 4 * unit + its index in the unit.
  using NodeId = std::uint32_t;
  static constexpr NodeId kNoNode = 0xFFFFFFFFu;

  enum class Kind : std::uint32_t {
    leaf = 0,       // A live triangle; the word holds its mesh slot.
    one = 1,        // A single child covering the node (the merge that ends a deletion).
    two_fan = 2,    // Two children, right and left of the ray p->y.
    three_fan = 3,  // Triangle (a, b, c) split at p into (p, a, b), (p, b, c), (p, c, a).
  };
  static Kind kind(Word w) { return static_cast<Kind>(w >> 30); }
  static std::uint32_t target(Word w) { return w & kTargetMask; }

  // The graph of one triangle, the frame's, in mesh slot `root`.
  explicit HistoryDag(TriangleId root) {
    const std::uint32_t unit = add_units(1);
    set_leaf(4 * unit, root);
    nodes_ = 1;
  }

  // The leaf of the triangle now in mesh slot t.
  NodeId leaf_of(TriangleId t) const { return t.value() < node_of_slot_.size() ? node_of_slot_[t.value()] : kNoNode; }
  // Whether the node of mesh slot t is a leaf naming t.
  bool has_leaf(TriangleId t) const {
    const NodeId at = leaf_of(t);
    return at != kNoNode && at / 4 < units_.size() && word(at) == leaf_word(t);
  }

  // The group of the triangles (p, a, b), (p, b, c), (p, c, a) in mesh slots
  // `children`, which split (a, b, c) at p: the word for their parent.
  Word add_three_fan(VertexId p, const std::array<VertexId, 3>& abc, const std::array<TriangleId, 3>& children) {
    const std::uint32_t unit = add_units(2);
    units_[unit].w = {p.value(), abc[0].value(), abc[1].value(), abc[2].value()};
    const Word w = make_word(Kind::three_fan, unit);
    for (int k = 0; k < 3; ++k) set_leaf(children_of(w).at[k], children[k]);
    nodes_ += 3;
    return w;
  }

  // The group of the triangles in slots `right` = (p, x, y) and `left` =
  // (p, y, z), on either side of the ray p->y: the word for their parents.
  Word add_two_fan(VertexId p, VertexId y, TriangleId right, TriangleId left) {
    const std::uint32_t unit = add_units(1);
    units_[unit].w[0] = p.value();
    units_[unit].w[1] = y.value();
    const Word w = make_word(Kind::two_fan, unit);
    set_leaf(children_of(w).at[0], right);
    set_leaf(children_of(w).at[1], left);
    nodes_ += 2;
    return w;
  }

  // The group of the one triangle in slot `child` that covers its parents
  // (Section 3: the triangles a deletion merges point to the one that
  // replaces them): the word for those parents.
  Word add_one(TriangleId child) {
    const Word w = make_word(Kind::one, add_units(1));
    set_leaf(children_of(w).at[0], child);
    nodes_ += 1;
    return w;
  }

  // The live triangle of slot `parent`, with `corners`, was replaced by the
  // group `children` names (made by add_three_fan, add_two_fan or add_one).
  void replace(TriangleId parent, const std::array<VertexId, 3>& corners, Word children) {
    const NodeId at = node_of_slot_[parent.value()];
    if (at / 4 < checkpoint_units_) saved_.push_back({at, corners});
    word(at) = children;
  }

  // Takes over a DAG built in another triangulation over the same live
  // points: `vertex_of(v)` maps its vertex handles to ours and `slot_of` its
  // mesh slots to ours (used by reorganization). Each group is reached from
  // the root once, however many parents it has.
  template <class VertexMap>
  void adopt(VertexMap vertex_of, const std::vector<std::uint32_t>& slot_of, std::size_t our_slots) {
    node_of_slot_.assign(our_slots, kNoNode);
    auto relink = [&](NodeId at) {
      const Word w = word(at);
      if (kind(w) == Kind::leaf) set_leaf(at, TriangleId(slot_of[target(w)]));  // Every leaf is live, so slot_of has it.
    };
    relink(0);
    each_group([&](Word w) {
      // The vertices of a group's test: a split's four, a swap's two, a merge's none.
      const int vertices = kind(w) == Kind::three_fan ? 4 : (kind(w) == Kind::two_fan ? 2 : 0);
      for (int k = 0; k < vertices; ++k) {
        std::uint32_t& v = units_[target(w)].w[k];
        v = vertex_of(VertexId(v)).value();
      }
      const Children children = children_of(w);
      for (int k = 0; k < children.count; ++k) relink(children.at[k]);
    });
  }

  // --- Taking back an insertion ------------------------------------------------
  // Inserting p and removing it again gives back the same TIN (it is unique
  // under the perturbation), but the paper's removal adds history: the nodes
  // of both updates stay on the path of every later point located there, so
  // toggling one point n times makes that path O(n) long. A checkpoint taken
  // before the insertion lets the removal put the graph back instead: from
  // begin_checkpoint() on, a leaf that existed already is saved with its
  // corners before it is replaced, and revert() restores the saved leaves,
  // forgets every group made since, and points each restored leaf at the
  // slot that now holds its triangle (`slot_of(corners)`; the slots may
  // differ from the old ones).
  void begin_checkpoint() {
    checkpoint_units_ = static_cast<std::uint32_t>(units_.size());
    checkpoint_nodes_ = nodes_;
    saved_.clear();
  }
  void drop_checkpoint() {
    checkpoint_units_ = 0;
    saved_.clear();
  }
  bool has_checkpoint() const { return checkpoint_units_ != 0; }
  template <class SlotOf>
  void revert(SlotOf slot_of) {
    // Only leaves are replaced, each once, so every saved word is a leaf's.
    for (const Saved& saved : saved_) set_leaf(saved.at, slot_of(saved.corners));
    units_.truncate(checkpoint_units_);
    nodes_ = checkpoint_nodes_;
    drop_checkpoint();
  }

  struct Descent {
    TriangleId triangle;
    std::uint32_t depth;
  };

  // Descends from the root to a leaf whose closed triangle contains p.
  Descent locate(const FramePredicates& predicates, const Point2& p) const;

  // Every group reachable from the root, once each: visit(kind, group),
  // group[0] and (for a three-fan) group[1] being its units. For checks.
  template <class Visit>
  void for_each_group(Visit visit) const {
    each_group([&](Word w) { visit(kind(w), &units_[target(w)]); });
  }
  // The word of the root node.
  Word root() const { return word(0); }

  // The number of nodes: every triangle the graph has had.
  std::size_t size() const { return nodes_; }
  std::size_t memory_bytes() const {
    return units_.capacity() * sizeof(Unit) + node_of_slot_.capacity() * sizeof(NodeId);
  }

  struct alignas(16) Unit {
    std::array<std::uint32_t, 4> w;
  };

 private:
  static constexpr std::uint32_t kTargetMask = (std::uint32_t(1) << 30) - 1;
  static Word make_word(Kind kind, std::uint32_t target) { return static_cast<std::uint32_t>(kind) << 30 | target; }
  static Word leaf_word(TriangleId t) { return make_word(Kind::leaf, t.value()); }

  // Where the words of the children of the group `w` names are (the layout above).
  struct Children {
    std::array<NodeId, 3> at;
    int count;
  };
  static Children children_of(Word w) {
    const NodeId first = 4 * target(w);
    switch (kind(w)) {
      case Kind::three_fan: return {{first + 4, first + 5, first + 6}, 3};
      case Kind::two_fan: return {{first + 2, first + 3, 0}, 2};
      default: return {{first, 0, 0}, 1};  // Kind::one.
    }
  }

  // Calls visit(w) once for each group reachable from the root, `w` being a
  // word that names it (a group may have several parents). The children are
  // read after the visit, which may rename their leaves.
  template <class Visit>
  void each_group(Visit visit) const {
    std::vector<bool> seen(units_.size(), false);
    std::vector<Word> inner;  // Words naming groups still to visit.
    auto follow = [&](Word w) {
      if (kind(w) != Kind::leaf && !seen[target(w)]) {
        seen[target(w)] = true;
        inner.push_back(w);
      }
    };
    follow(word(0));
    while (!inner.empty()) {
      const Word w = inner.back();
      inner.pop_back();
      visit(w);
      const Children children = children_of(w);
      for (int k = 0; k < children.count; ++k) follow(word(children.at[k]));
    }
  }

  // Units in chunks of 2^14 (256 KiB): the graph only grows (but for
  // revert()), and a vector's doubling would leave up to half its capacity
  // unused; the chunk table stays small enough to live in cache. A group
  // never straddles two chunks, so its units are contiguous. A chunk is left
  // unwritten (every word is written before it is read): each triangulation
  // with a DAG has one, small ones too, and the experiments make thousands
  // (zeroing the earlier 2 MB chunks was 75% of `tin experiments --quick`).
  class UnitStore {
   public:
    Unit& operator[](std::size_t i) { return chunks_[i >> kShift][i & kMask]; }
    const Unit& operator[](std::size_t i) const { return chunks_[i >> kShift][i & kMask]; }
    std::size_t size() const { return size_; }
    std::size_t capacity() const { return chunks_.size() << kShift; }
    void truncate(std::size_t size) { size_ = size; }  // The chunks stay for the units to come.
    // The first of `count` (1 or 2) new contiguous units.
    std::size_t append(std::size_t count) {
      if ((size_ & kMask) + count > (std::size_t(1) << kShift)) size_ = (size_ | kMask) + 1;  // Skip a chunk's last unit.
      if (((size_ + count - 1) >> kShift) >= chunks_.size())
        chunks_.push_back(std::make_unique_for_overwrite<Unit[]>(std::size_t(1) << kShift));
      const std::size_t first = size_;
      size_ += count;
      return first;
    }

   private:
    static constexpr int kShift = 14;
    static constexpr std::size_t kMask = (std::size_t(1) << kShift) - 1;
    std::vector<std::unique_ptr<Unit[]>> chunks_;
    std::size_t size_ = 0;
  };

  std::uint32_t add_units(std::size_t count) {
    const std::size_t first = units_.append(count);
    // Words name units in 30 bits, and nodes are found by 32-bit positions.
    if (first + count > kTargetMask) throw std::length_error("tin: the history DAG is full (2^30 units of 16 bytes)");
    return static_cast<std::uint32_t>(first);
  }
  Word& word(NodeId at) { return units_[at / 4].w[at % 4]; }
  Word word(NodeId at) const { return units_[at / 4].w[at % 4]; }
  // The word at `at` becomes the leaf of slot t.
  void set_leaf(NodeId at, TriangleId t) {
    if (t.value() > kTargetMask) throw std::length_error("tin: too many triangles for the history DAG (2^30)");
    word(at) = leaf_word(t);
    if (node_of_slot_.size() <= t.value()) node_of_slot_.resize(t.value() + 1 + node_of_slot_.size() / 2, kNoNode);
    node_of_slot_[t.value()] = at;
  }

  UnitStore units_;
  std::vector<NodeId> node_of_slot_;  // The leaf of each live mesh slot.
  std::size_t nodes_ = 0;
  struct Saved {
    NodeId at;  // A leaf's word, which was replaced.
    std::array<VertexId, 3> corners;
  };
  std::uint32_t checkpoint_units_ = 0;  // Units below it are saved before they change; 0: no checkpoint.
  std::size_t checkpoint_nodes_ = 0;
  std::vector<Saved> saved_;
};

}  // namespace tin
