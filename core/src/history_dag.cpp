#include "history_dag.hpp"

#include "prefetch.hpp"

namespace tin {

HistoryDag::Descent HistoryDag::locate(const FramePredicates& predicates, const Point2& q) const {
  NodeId node = 0;
  std::uint32_t depth = 0;
  for (;;) {
    const Node& n = nodes_[node];
    if (n.split == Split::leaf) return {TriangleId(n.next[0]), depth};
    // The children lie far apart in the node store (made later, by other
    // insertions): start loading them while this level's test runs.
    detail::prefetch(&nodes_[n.next[0]]);
    if (n.split != Split::one) detail::prefetch(&nodes_[n.next[1]]);
    if (n.split == Split::three_fan) detail::prefetch(&nodes_[n.next[2]]);
    if (n.split == Split::one) {
      node = n.next[0];
    } else if (n.split == Split::two_fan) {
      // The first child lies right of the ray p->y (closed: a tie may go either way).
      node = predicates.orient(n.apex, n.corners[0], q) != Sign::positive ? n.next[0] : n.next[1];
    } else {
      // Wedges (p, a, b), (p, b, c), (p, c, a) between the rays to a, b, c;
      // p is strictly inside abc, so each wedge is narrower than a half-plane.
      const auto& [a, b, c] = n.corners;
      if (predicates.orient(n.apex, b, q) != Sign::positive)
        node = predicates.orient(n.apex, a, q) != Sign::negative ? n.next[0] : n.next[2];
      else
        node = predicates.orient(n.apex, c, q) != Sign::positive ? n.next[1] : n.next[2];
    }
    ++depth;
  }
}

}  // namespace tin
