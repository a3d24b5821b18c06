// The history graph of Guibas-Knuth-Sharir: every triangle ever created is a
// node; when triangles are replaced, pointers lead from the old nodes to the
// new ones (three children after a split, two after a swap or an edge split).
// A point is located by descending from the root, the frame's triangle, through
// the nodes whose closed triangle contains it; the number of levels descended is
// the paper's "point moves". The graph is separate from the live mesh, so mesh
// slots can be reused.
//
// A leaf keeps its triangle's corners as well as its slot: revert() finds a
// triangle's slot again by them (see begin_checkpoint()).
//
// Every replacement made by insertion is a fan around the new point p: the
// children of a split are the wedges between the rays from p to the old
// corners, the two children of a swap or an edge split lie on either side of
// one ray from p. A node keeps p and the corners of those rays, so a level
// costs one or two orientation tests on one 32-byte node, and reads no child.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "frame_predicates.hpp"
#include "tin/ids.hpp"

namespace tin {

class HistoryDag {
 public:
  using NodeId = std::uint32_t;
  static constexpr NodeId kNoNode = 0xFFFFFFFFu;

  // How a node's children divide its triangle.
  enum class Split : std::uint8_t {
    leaf,       // A live triangle: `corners`, and `next[0]` holds its mesh slot.
    three_fan,  // Triangle (a, b, c) = corners, split at p into (p, a, b), (p, b, c), (p, c, a).
    two_fan,    // Children (p, x, y) and (p, y, z): right and left of the ray p->y; y = corners[0].
    one,        // A single child covering the node (the merge that ends a deletion).
  };

  struct alignas(32) Node {
    std::array<VertexId, 3> corners;
    std::array<std::uint32_t, 3> next;  // Children, or the mesh slot of a leaf.
    VertexId apex;                      // p.
    Split split = Split::leaf;
  };

  // A new live triangle with `corners` in mesh slot t becomes a leaf.
  void add_leaf(TriangleId t, const std::array<VertexId, 3>& corners) {
    if (node_of_slot_.size() <= t.value()) node_of_slot_.resize(t.value() + 1 + node_of_slot_.size() / 2, kNoNode);
    node_of_slot_[t.value()] = static_cast<NodeId>(nodes_.size());
    nodes_.push_back(Node{corners, {t.value(), kNoNode, kNoNode}, VertexId::none(), Split::leaf});
  }

  // The leaf of the triangle now in mesh slot t.
  NodeId leaf_of(TriangleId t) const { return node_of_slot_[t.value()]; }
  const Node& node(NodeId id) const { return nodes_[id]; }

  // The triangle of slot t had corner `from` renamed to `to` in place.
  void rename_leaf_corner(TriangleId t, VertexId from, VertexId to) {
    for (VertexId& corner : nodes_[leaf_of(t)].corners)
      if (corner == from) corner = to;
  }

  // Triangle (a, b, c) of node `parent` was split at p into the leaves of the
  // slots (p, a, b), (p, b, c), (p, c, a).
  void split_three(NodeId parent, VertexId p, const std::array<VertexId, 3>& abc,
                   const std::array<TriangleId, 3>& children) {
    save(parent);
    Node& node = nodes_[parent];
    node.corners = abc;
    node.apex = p;
    node.split = Split::three_fan;
    for (int k = 0; k < 3; ++k) node.next[k] = node_of_slot_[children[k].value()];
  }

  // Node `parent` was replaced by the leaves of slots `right` = (p, x, y) and
  // `left` = (p, y, z).
  void split_two(NodeId parent, VertexId p, VertexId y, TriangleId right, TriangleId left) {
    save(parent);
    Node& node = nodes_[parent];
    node.corners = {y, VertexId::none(), VertexId::none()};
    node.apex = p;
    node.split = Split::two_fan;
    node.next = {node_of_slot_[right.value()], node_of_slot_[left.value()], kNoNode};
  }

  // Node `parent` lies inside the one new leaf of slot `child` (Section 3:
  // the triangles a deletion merges point to the triangle that replaces them).
  void merge_into(NodeId parent, TriangleId child) {
    save(parent);
    Node& node = nodes_[parent];
    node.split = Split::one;
    node.next = {node_of_slot_[child.value()], kNoNode, kNoNode};
  }

  // Takes over a DAG built in another triangulation over the same live
  // points: `vertex_of(v)` maps its vertex handles to ours and `slot_of` its
  // mesh slots to ours (used by reorganization).
  template <class VertexMap>
  void adopt(VertexMap vertex_of, const std::vector<std::uint32_t>& slot_of, std::size_t our_slots) {
    node_of_slot_.assign(our_slots, kNoNode);
    for (NodeId id = 0; id < nodes_.size(); ++id) {
      Node& node = nodes_[id];
      for (VertexId& corner : node.corners)
        if (!corner.is_none()) corner = vertex_of(corner);
      if (node.split == Split::leaf) {
        if (slot_of[node.next[0]] == kNoNode) continue;  // A dead leaf cannot occur: every leaf is live.
        node.next[0] = slot_of[node.next[0]];
        node_of_slot_[node.next[0]] = id;
        continue;
      }
      node.apex = vertex_of(node.apex);
    }
  }

  // --- Taking back an insertion ------------------------------------------------
  // Inserting p and removing it again gives back the same TIN (it is unique
  // under the perturbation), but the paper's removal adds history: the nodes
  // of both updates stay on the path of every later point located there, so
  // toggling one point n times makes that path O(n) long. A checkpoint taken
  // before the insertion lets the removal put the graph back instead: from
  // begin_checkpoint() on, a node that existed already is saved before its
  // first change, and revert() restores the saved nodes, forgets every node
  // made since, and points each restored leaf at the slot that now holds its
  // triangle (`slot_of(corners)`; the slots may differ from the old ones).
  void begin_checkpoint() {
    checkpoint_ = static_cast<NodeId>(nodes_.size());
    saved_.clear();
  }
  void drop_checkpoint() {
    checkpoint_ = 0;
    saved_.clear();
  }
  bool has_checkpoint() const { return checkpoint_ != 0; }
  template <class SlotOf>
  void revert(SlotOf slot_of) {
    for (std::size_t i = saved_.size(); i-- > 0;) nodes_[saved_[i].id] = saved_[i].node;
    for (const Saved& saved : saved_) {
      Node& node = nodes_[saved.id];
      if (node.split != Split::leaf) continue;  // Only leaves ever change, so not reached.
      const TriangleId t = slot_of(node.corners);
      node.next[0] = t.value();
      node_of_slot_[t.value()] = saved.id;
    }
    nodes_.truncate(checkpoint_);
    drop_checkpoint();
  }

  struct Descent {
    TriangleId triangle;
    std::uint32_t depth;
  };

  // Descends from the root to a leaf whose closed triangle contains p.
  Descent locate(const FramePredicates& predicates, const Point2& p) const;

  std::size_t size() const { return nodes_.size(); }
  std::size_t memory_bytes() const {
    return nodes_.capacity() * sizeof(Node) + node_of_slot_.capacity() * sizeof(NodeId);
  }

 private:
  // Nodes in chunks of 2^16: the DAG only grows, and a vector's doubling
  // would leave up to half its capacity unused (hundreds of bytes per vertex
  // online); the chunk table stays small enough to live in cache.
  class NodeStore {
   public:
    Node& operator[](std::size_t i) { return chunks_[i >> kShift][i & kMask]; }
    const Node& operator[](std::size_t i) const { return chunks_[i >> kShift][i & kMask]; }
    std::size_t size() const { return size_; }
    std::size_t capacity() const { return chunks_.size() << kShift; }
    void truncate(std::size_t size) { size_ = size; }  // The chunks stay for the nodes to come.
    void push_back(const Node& node) {
      if ((size_ >> kShift) == chunks_.size()) chunks_.push_back(std::make_unique<Node[]>(std::size_t(1) << kShift));
      (*this)[size_++] = node;
    }

   private:
    static constexpr int kShift = 16;
    static constexpr std::size_t kMask = (std::size_t(1) << kShift) - 1;
    std::vector<std::unique_ptr<Node[]>> chunks_;
    std::size_t size_ = 0;
  };
  void save(NodeId id) {
    if (id < checkpoint_) saved_.push_back({id, nodes_[id]});
  }

  NodeStore nodes_;
  std::vector<NodeId> node_of_slot_;  // The leaf of each live mesh slot.
  struct Saved {
    NodeId id;
    Node node;
  };
  NodeId checkpoint_ = 0;     // Nodes below it are saved before they change; 0: no checkpoint.
  std::vector<Saved> saved_;
};

}  // namespace tin
