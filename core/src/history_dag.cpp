#include "history_dag.hpp"

#include "prefetch.hpp"

namespace tin {

HistoryDag::Descent HistoryDag::locate(const FramePredicates& predicates, const Point2& q) const {
  Word w = word(0);
  std::uint32_t depth = 0;
  // The children's groups lie far apart in the store (made later, by other
  // updates): start loading them while this level's test runs.
  auto prefetch_group = [&](Word child) {
    if (kind(child) != Kind::leaf) detail::prefetch(&units_[target(child)]);
  };
  for (;;) {
    const Kind k = kind(w);
    if (k == Kind::leaf) return {TriangleId(target(w)), depth};
    const Unit* group = &units_[target(w)];
    if (k == Kind::one) {
      w = group[0].w[0];
    } else if (k == Kind::two_fan) {
      const auto& [p, y, right, left] = group[0].w;
      prefetch_group(right);
      prefetch_group(left);
      // The first child lies right of the ray p->y (closed: a tie may go either way).
      w = predicates.orient(VertexId(p), VertexId(y), q) != Sign::positive ? right : left;
    } else {
      // Wedges (p, a, b), (p, b, c), (p, c, a) between the rays to a, b, c;
      // p is strictly inside abc, so each wedge is narrower than a half-plane.
      const auto& [p, a, b, c] = group[0].w;
      const auto& children = group[1].w;
      for (int i = 0; i < 3; ++i) prefetch_group(children[i]);
      if (predicates.orient(VertexId(p), VertexId(b), q) != Sign::positive)
        w = predicates.orient(VertexId(p), VertexId(a), q) != Sign::negative ? children[0] : children[2];
      else
        w = predicates.orient(VertexId(p), VertexId(c), q) != Sign::positive ? children[1] : children[2];
    }
    ++depth;
  }
}

}  // namespace tin
