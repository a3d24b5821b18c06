// D_Gamma of a small star by a decision tree, for Triangulation::remove()
// outside the history DAG: the Delaunay triangulation of the star polygon of
// a removed vertex with 5 to kMaxTreeDegree finite vertices, decided among
// all the triangulations of a k-gon by a few exact in-circle tests, as
// Devillers' low-degree removal decides it. The trees are not his: they are
// built here, once, from the rule below, for any k up to kMaxTreeDegree.
//
// Why a tree leaf is D_Gamma. D_Gamma is one of the polygon's triangulations
// (Catalan(k - 2) of them, as combinations of positions), and every one of
// its triangles (a, b, c), counter-clockwise, has every other vertex d of
// Gamma strictly outside its circle: in_circle(a, b, c, d) < 0 (strict under
// the perturbation, which lifts every point by eps^rank, so the sign is that
// of a determinant of lifted points: it changes with every transposition of
// two of its four arguments). One test on four positions w < x < y < z, with
// D = in_circle(w, x, y, z), gives the sign for all four triangles of them:
//   in_circle(w, x, y; z) = D,   in_circle(w, y, z; x) = D  (a 3-cycle),
//   in_circle(w, x, z; y) = -D,  in_circle(x, y, z; w) = -D (a transposition,
//                                                             a 4-cycle).
// So D > 0 rules out every triangulation with (w, x, y) or (w, y, z), D < 0
// every one with (w, x, z) or (x, y, z). D_Gamma is never ruled out, whether
// the polygon is convex or not (a triangulation that is not a geometric one
// of the polygon, with a clockwise triangle, is never D_Gamma and may be
// ruled out or not), so a leaf left with one triangulation has D_Gamma. A
// leaf left with none is a sign pattern no point set gives; it is kept as a
// leaf that sends the removal to the ears, as is a set no test splits.
//
// Each leaf carries UnSwap's plans too, one for every place of p in its
// triangulation (plan_unswaps): which swaps in which order, and which slot
// each cell takes when they are made in place. They depend on the leaf and
// on where p lies only, so a removal looks them up instead of walking the
// order (a seventh of a uniform removal's instructions).
#include <algorithm>
#include <array>
#include <bit>
#include <bitset>
#include <cassert>
#include <cstdint>
#include <vector>

#include "frame_predicates.hpp"
#include "removal_scratch.hpp"
#include "stage_a.hpp"
#include "tin/triangulation.hpp"

namespace tin {
namespace {

struct TreeNode {
  std::array<std::int8_t, 4> quad;  // Positions w < x < y < z: the test in_circle(w, x, y, z).
  std::int16_t positive, negative;  // The next node (>= 0) or a leaf: ~(triangulation index).
};

// A leaf with no triangulation, or more than one that no test tells apart.
constexpr std::int16_t kUndecided = ~std::int16_t{0x3fff};

// A triangle of a leaf: its corners, counter-clockwise (increasing positions
// of a counter-clockwise polygon), and the triangle across the edge opposite
// each corner, or -1 on an edge of Gamma (RemovalScratch::Cell's meaning).
struct LeafCell {
  std::array<std::int8_t, 3> corner, across;
};
using Leaf = std::array<LeafCell, kMaxTreeDegree - 2>;  // k - 2 of them used.

struct StarTree {
  std::vector<TreeNode> nodes;  // The root first.
  // By triangulation index: each leaf's k - 2 cells, as a removal's scratch
  // holds them (copied whole), and its UnSwap plans, 6 (k - 2) of them
  // (RemovalScratch::plan_index).
  std::vector<RemovalScratch::Cell> cells;
  std::vector<RemovalScratch::PlannedUnswap> plans;
};

// Every triangle of positions i < j < l of a k-gon (k <= 8), as a bit:
// its rank among the C(8, 3) = 56 of them, C(l, 3) + C(j, 2) + C(i, 1).
static_assert(kMaxTreeDegree <= 8, "a triangulation's triangles are the bits of one 64-bit word");
std::uint64_t triangle_bit(int i, int j, int l) {
  return std::uint64_t{1} << (l * (l - 1) * (l - 2) / 6 + j * (j - 1) / 2 + i);
}

// The triangulations of the polygon from position `first` to `last` (the
// edge first-last closing it), as lists of triangles (i, j, l), i < j < l.
void triangulations_between(int first, int last, std::vector<std::vector<std::array<int, 3>>>& out) {
  out.clear();
  if (last - first < 2) {
    out.push_back({});
    return;
  }
  std::vector<std::vector<std::array<int, 3>>> left, right;
  for (int apex = first + 1; apex < last; ++apex) {
    triangulations_between(first, apex, left);
    triangulations_between(apex, last, right);
    for (const auto& l : left)
      for (const auto& r : right) {
        std::vector<std::array<int, 3>> t = l;
        t.insert(t.end(), r.begin(), r.end());
        t.push_back({first, apex, last});
        out.push_back(std::move(t));
      }
  }
}

// UnSwap's order and the in-place rewrite's bookkeeping for every root in
// one D_Gamma of k positions, appended to `plans` (6 (k - 2) of them, by
// RemovalScratch::plan_index), by the same functions that work them out for
// any other D_Gamma (removal_unswap.cpp), so that both ways agree.
void plan_unswaps(std::size_t k, const std::vector<RemovalScratch::Cell>& cells,
                  std::vector<RemovalScratch::PlannedUnswap>& plans) {
  using Scratch = RemovalScratch;
  const std::size_t cell_count = k - 2;
  assert(cells.size() == cell_count && k <= static_cast<std::size_t>(kMaxTreeDegree));
  const std::size_t first = plans.size();
  plans.resize(first + 6 * cell_count, Scratch::PlannedUnswap{});
  std::vector<Scratch::Task> stack(2 * cell_count + 4);
  std::vector<Scratch::Swap> swaps(cell_count);
  std::vector<int> live(k), slot_from(cell_count), released(4), rotation(cell_count), owner(k);
  auto narrow = [](int value) {
    assert(value >= -128 && value < 128);
    return static_cast<std::int8_t>(value);
  };
  for (std::size_t c = 0; c < cell_count; ++c)
    for (int i = 0; i < 3; ++i)
      for (const bool on_edge : {false, true}) {
        if (on_edge && cells[c].across[i] < 0) continue;  // An edge of Gamma: p is never on one.
        const Scratch::UnswapRoot root{static_cast<int>(c), i, on_edge};
        Scratch::Merge merge;
        const std::size_t count = Scratch::order_unswaps(cells.data(), root, stack.data(), swaps.data(), merge);
        Scratch::place_in_place(cells.data(), k, swaps.data(), count, merge, live.data(), slot_from.data(),
                                released.data(), rotation.data(), owner.data());
        Scratch::PlannedUnswap& plan = plans[first + Scratch::plan_index(root, cell_count)];
        plan.swap_count = narrow(static_cast<int>(count));
        for (std::size_t s = 0; s < count; ++s)
          plan.swaps[s] = {narrow(swaps[s].cell), narrow(swaps[s].x), narrow(swaps[s].y), narrow(swaps[s].z)};
        plan.merge = {narrow(merge.on_edge), narrow(merge.cell), narrow(merge.other_cell), narrow(merge.a),
                      narrow(merge.b),       narrow(merge.c),    narrow(merge.d)};
        for (std::size_t d = 0; d < cell_count; ++d)
          plan.slot_from[d] = narrow(slot_from[d]), plan.rotation[d] = narrow(rotation[d]);
        for (int r = 0; r < (merge.on_edge ? 4 : 3); ++r) plan.released[r] = narrow(released[r]);
        for (std::size_t position = 0; position < k; ++position) plan.owner[position] = narrow(owner[position]);
      }
}

// Catalan(6): the triangulations of an octagon.
constexpr std::size_t kMaxTriangulations = 132;
using Candidates = std::bitset<kMaxTriangulations>;

class TreeBuilder {
 public:
  explicit TreeBuilder(int k) : k_(k) {
    triangulations_between(0, k - 1, triangulations_);
    assert(triangulations_.size() <= kMaxTriangulations);
    std::vector<std::uint64_t> triangles;  // Each triangulation's, as bits.
    for (const auto& t : triangulations_) {
      std::uint64_t bits = 0;
      for (const auto& [i, j, l] : t) bits |= triangle_bit(i, j, l);
      triangles.push_back(bits);
    }
    // Each test with the triangulations that either sign leaves.
    for (int w = 0; w < k; ++w)
      for (int x = w + 1; x < k; ++x)
        for (int y = x + 1; y < k; ++y)
          for (int z = y + 1; z < k; ++z) {
            const std::uint64_t out_if_positive = triangle_bit(w, x, y) | triangle_bit(w, y, z);
            const std::uint64_t out_if_negative = triangle_bit(w, x, z) | triangle_bit(x, y, z);
            Test test{{w, x, y, z}, {}, {}};
            for (std::size_t t = 0; t < triangles.size(); ++t) {
              test.if_positive[t] = !(triangles[t] & out_if_positive);
              test.if_negative[t] = !(triangles[t] & out_if_negative);
            }
            tests_.push_back(test);
          }
  }

  StarTree build() {
    StarTree tree;
    Candidates all;
    for (std::size_t t = 0; t < triangulations_.size(); ++t) all[t] = true;
    const std::int16_t root = grow(all, tree);
    assert(root == 0);
    (void)root;
    const std::size_t cell_count = static_cast<std::size_t>(k_ - 2);
    std::vector<RemovalScratch::Cell> cells(cell_count);
    for (const auto& t : triangulations_) {
      const Leaf leaf = cells_of(t);
      for (std::size_t c = 0; c < cell_count; ++c)
        for (int i = 0; i < 3; ++i) cells[c].corner[i] = leaf[c].corner[i], cells[c].across[i] = leaf[c].across[i];
      plan_unswaps(static_cast<std::size_t>(k_), cells, tree.plans);
      tree.cells.insert(tree.cells.end(), cells.begin(), cells.end());
    }
    return tree;
  }

 private:
  struct Test {
    std::array<int, 4> quad;
    Candidates if_positive, if_negative;
  };

  // The node (or leaf) that decides among `candidates`, D_Gamma among them.
  std::int16_t grow(const Candidates& candidates, StarTree& tree) {
    const std::size_t n = candidates.count();
    if (n == 0) return kUndecided;
    if (n == 1) {
      std::size_t t = 0;
      while (!candidates[t]) ++t;
      return static_cast<std::int16_t>(~static_cast<int>(t));
    }
    // The test whose larger side is smallest, then whose sides add up to
    // least (a triangulation with none of the test's triangles stays on
    // both). Both sides must shrink, or the test tells that side nothing.
    // Its worst case is the fewest possible at k = 5 and 7 (3 and 7 tests)
    // and one more at k = 6 (6 against 5), by an exhaustive search.
    std::size_t best = tests_.size(), best_larger = 0, best_sum = 0;
    for (std::size_t q = 0; q < tests_.size(); ++q) {
      const std::size_t positive = (candidates & tests_[q].if_positive).count();
      const std::size_t negative = (candidates & tests_[q].if_negative).count();
      const std::size_t larger = std::max(positive, negative), sum = positive + negative;
      if (larger == n) continue;
      if (best == tests_.size() || larger < best_larger || (larger == best_larger && sum < best_sum))
        best = q, best_larger = larger, best_sum = sum;
    }
    if (best == tests_.size()) return kUndecided;
    const Test& test = tests_[best];
    const auto at = static_cast<std::int16_t>(tree.nodes.size());
    tree.nodes.push_back({{static_cast<std::int8_t>(test.quad[0]), static_cast<std::int8_t>(test.quad[1]),
                           static_cast<std::int8_t>(test.quad[2]), static_cast<std::int8_t>(test.quad[3])},
                          0, 0});
    const std::int16_t on_positive = grow(candidates & test.if_positive, tree);
    const std::int16_t on_negative = grow(candidates & test.if_negative, tree);
    tree.nodes[at].positive = on_positive;
    tree.nodes[at].negative = on_negative;
    return at;
  }

  static Leaf cells_of(const std::vector<std::array<int, 3>>& t) {
    Leaf cells{};
    const int n = static_cast<int>(t.size());
    for (int c = 0; c < n; ++c)
      for (int i = 0; i < 3; ++i) {
        cells[c].corner[i] = static_cast<std::int8_t>(t[c][i]);
        const int a = t[c][(i + 1) % 3], b = t[c][(i + 2) % 3];
        cells[c].across[i] = -1;
        for (int d = 0; d < n; ++d) {
          const auto& o = t[d];
          if (d != c && std::count(o.begin(), o.end(), a) && std::count(o.begin(), o.end(), b))
            cells[c].across[i] = static_cast<std::int8_t>(d);
        }
      }
    return cells;
  }

  int k_;
  std::vector<std::vector<std::array<int, 3>>> triangulations_;
  std::vector<Test> tests_;
};

// The trees for k = 5 .. kMaxTreeDegree, built on first use (under the
// guard of a static's initialization, so by one thread).
const StarTree& star_tree(int k) {
  static const std::array<StarTree, kMaxTreeDegree - 4> trees = [] {
    std::array<StarTree, kMaxTreeDegree - 4> built;
    for (int degree = 5; degree <= kMaxTreeDegree; ++degree) built[degree - 5] = TreeBuilder(degree).build();
    return built;
  }();
  return trees[k - 5];
}

}  // namespace

const RemovalScratch::PlannedUnswap* RemovalScratch::quad_plans(int diagonal) {
  static const std::array<std::vector<PlannedUnswap>, 2> plans = [] {
    std::array<std::vector<PlannedUnswap>, 2> planned;
    for (int d = 0; d < 2; ++d)
      plan_unswaps(4, std::vector<Cell>(kQuadCells[d].begin(), kQuadCells[d].end()), planned[d]);
    return planned;
  }();
  return plans[diagonal].data();
}

bool Triangulation::star_delaunay_by_tree() {
  RemovalScratch& scratch = *removal_scratch_;
  const std::vector<VertexId>& gamma = scratch.gamma;
  const int k = static_cast<int>(gamma.size());
  assert(k >= 5 && k <= kMaxTreeDegree);
  std::array<const Point2*, kMaxTreeDegree> at;  // Not copies: a copy zeroed its array first.
  for (int i = 0; i < k; ++i) {
    assert(!is_frame(gamma[i]));
    at[i] = &points_[gamma[i].value()];
  }
  const StarTree& tree = star_tree(k);
  std::int16_t next = 0;
  do {
    const TreeNode& node = tree.nodes[next];
    const Point2 &w = *at[node.quad[0]], &x = *at[node.quad[1]], &y = *at[node.quad[2]], &z = *at[node.quad[3]];
    Sign sign = detail::incircle_filtered(w, x, y, z);
    if (sign == Sign::zero) sign = in_circle_tie(w, x, y, z);
    next = sign == Sign::positive ? node.positive : node.negative;
  } while (next >= 0);
  if (next == kUndecided) return false;
  const std::size_t leaf = static_cast<std::size_t>(~next), cell_count = static_cast<std::size_t>(k - 2);
  scratch.leaf_plans = &tree.plans[leaf * 6 * cell_count];
  const auto first_cell = tree.cells.begin() + static_cast<std::ptrdiff_t>(leaf * cell_count);
  scratch.cells.assign(first_cell, first_cell + static_cast<std::ptrdiff_t>(cell_count));
  return true;
}

}  // namespace tin
