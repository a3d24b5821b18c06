// D_Gamma in place, for Triangulation::remove() outside the history DAG: the
// Delaunay triangulation of the star polygon Gamma of a removed vertex, found
// among Gamma's own vertices with the exact, perturbed predicates, as cells
// (triangles of positions in gamma) for UnSwap's plan.
#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>

#include "frame_predicates.hpp"
#include "plane_height.hpp"
#include "removal_scratch.hpp"
#include "tin/triangulation.hpp"

namespace tin {
namespace {

// Whether the quadrilateral (q0, q1, q2, q3) of finite vertices, counter-
// clockwise and a union of two Delaunay triangles of its vertices, is split
// by the diagonal q0-q2 (else q1-q3); one in-circle test, also when it is not
// convex (Devillers' degree-4 case). Lift every point to the paraboloid (and
// by the perturbation's eps^rank): in_circle(q0, q1, q3, q2) is the sign of
// "q2 lies below the plane of q0, q1, q3" times orient(q0, q1, q3).
// - Convex: the plain Delaunay test of the diagonal q1-q3.
// - q1 or q3 reflex: q1-q3 is forced. The reflex vertex lies inside the
//   triangle of the other three, so the three lifted faces at it, (q0, q1, q3)
//   among them, are lower faces: q2 is above; (q0, q1, q3) turns left; "no".
// - q2 reflex: q0-q2 is forced; q2 lies inside (q0, q1, q3), so below its
//   lifted plane, which turns left: "yes".
// - q0 reflex: q0-q2 is forced; (q0, q1, q3) is a lower face at q0 as above,
//   so q2 is above, but the triangle turns right: "yes".
// - A straight angle (three consecutive vertices on a line, which the
//   perturbation keeps: it only lifts): at q1 or q3, q2 lies on the line of an
//   edge of (q0, q1, q3) outside that edge, above the plane (the parabola
//   lies above the extension of its chords): "no", and q1-q3 is forced. At
//   q2, q2 is inside the chord q1-q3: "yes". At q0, (q0, q1, q3) is flat with
//   q0 between, and the determinant is then sign(side of q2) times the
//   product of the positions along the line, positive for q2 on the
//   polygon's side: "yes". Two such vertices cannot occur in a polygon with area.
bool splits_at_first(const FramePredicates& predicates, VertexId q0, VertexId q1, VertexId q2, VertexId q3) {
  return predicates.in_circle(q0, q1, q3, predicates.point(q2)) == Sign::positive;
}

}  // namespace

void Triangulation::star_delaunay_of_quad() {
  RemovalScratch& scratch = *removal_scratch_;
  const std::vector<VertexId>& gamma = scratch.gamma;
  assert(gamma.size() == 4);
  const FramePredicates predicates(points_);
  const int diagonal = splits_at_first(predicates, gamma[0], gamma[1], gamma[2], gamma[3]) ? 0 : 1;
  scratch.cells.assign(kQuadCells[diagonal].begin(), kQuadCells[diagonal].end());
  scratch.leaf_plans = RemovalScratch::quad_plans(diagonal);
}

// D_Gamma by cutting ears. An ear (a, b, c) of the remaining polygon, convex
// and with no other remaining vertex in its circle (exact, perturbed), is a
// triangle of D_Gamma: the remaining polygon is always a union of triangles of
// D(P - p), whose restriction to it is the Delaunay triangulation of its
// vertices (unique under the perturbation), and a Delaunay triangle of those
// vertices inside the polygon is one of them. Such an ear always exists while
// four or more vertices remain (a triangulated polygon has two ears), so the
// search ends with D_Gamma; the last four finite vertices take one in-circle
// test (splits_at_first). Allocation-free: Gamma has at most kMaxEarDegree
// vertices here, and everything but the cells lives on the stack.
//
// The candidates are tried in the order of Devillers' priority ("On deletion
// in Delaunay triangulations": of the polygon's convex ears, the one of
// largest power of p with respect to its circle is Delaunay; lifted to the
// paraboloid, the ear whose plane passes lowest over p). The priority is
// estimated in floating point with proven bounds (plane_height.hpp). When the
// bounds prove the candidate lowest it is cut untested: by the lemma it is a
// cell, and the exact ranks agree with the perturbed ones, which only break
// exact ties. When they prove nothing (a tie on a grid, cocircular points, a
// frame vertex in Gamma) the candidate passes the exact tests or is
// rejected, and the next is tried: a wrong estimate costs a rejection, never
// a wrong cell.
bool Triangulation::star_delaunay_by_ears(VertexId p) {
  RemovalScratch& scratch = *removal_scratch_;
  const std::vector<VertexId>& gamma = scratch.gamma;
  const int k = static_cast<int>(gamma.size());
  assert(k <= kMaxEarDegree);
  const FramePredicates predicates(points_);

  // The remaining polygon, as positions in gamma; and for the polygon edge
  // from each position to the next, the cell already on its inner side (and
  // that cell's corner opposite it), or -1 on an edge of Gamma.
  struct Side {
    int cell, corner;
  };
  std::array<int, kMaxEarDegree> polygon;
  std::array<Side, kMaxEarDegree> inner;
  int m = k;
  for (int i = 0; i < k; ++i) polygon[i] = i, inner[i] = {-1, -1};
  scratch.cells.resize(k - 2);  // As many as a triangulated k-gon has, written in turn.
  int cell_count = 0;
  auto before = [&](int i) { return i == 0 ? m - 1 : i - 1; };  // Neighbours in the remaining polygon.
  auto after = [&](int i) { return i + 1 == m ? 0 : i + 1; };
  // A cell (a, b, c) whose edges a-b and b-c are edges of the polygon; its
  // edge c-a is one too when `closes` (the last triangle), else it is the
  // diagonal that the polygon now runs along from a to c, with p on the
  // side `side_of_p` of c->a where that is known.
  auto add_cell = [&](int a, int b, int c, bool closes, std::int8_t side_of_p = RemovalScratch::kSideUnknown) {
    const int cell = cell_count++;
    scratch.cells[cell] = {{a, b, c}, {-1, -1, -1}};
    auto join = [&](int from, int corner) {  // The polygon edge from `from`, opposite `corner` of the cell.
      const Side side = inner[from];
      scratch.cells[cell].across[corner] = side.cell;
      if (side.cell >= 0) scratch.cells[side.cell].across[side.corner] = cell;
    };
    join(a, 2);
    join(b, 0);
    if (closes) {
      join(c, 1);
    } else {
      scratch.cells[cell].side_of_p[1] = side_of_p;
      inner[a] = {cell, 1};
    }
  };

  // Gamma's finite vertices relative to p, and each ear's priority (by the
  // position of its middle vertex): +infinity, tried last, for an ear with a
  // frame vertex or one that does not seem to turn left. Each edge of the
  // remaining polygon keeps its cross (by the position it starts from), so
  // an ear's estimate computes only that of its closing diagonal c-a, which
  // is the polygon's edge from a once the ear is cut.
  constexpr double kLast = std::numeric_limits<double>::infinity();
  const Point2 centre = points_[p.value()];
  std::array<RelativePoint, kMaxEarDegree> relative;
  std::array<RelativeCross, kMaxEarDegree> edge_cross, closing_cross;
  std::array<double, kMaxEarDegree> priority, priority_low, priority_high;
  bool finite = true;  // No frame vertex in Gamma: then no position needs the test.
  for (int i = 0; i < k; ++i) {
    if (is_frame(gamma[i]))
      finite = false;
    else
      relative[i] = relative_to(points_[gamma[i].value()], centre);
  }
  auto frame_at = [&](int position) { return !finite && is_frame(gamma[position]); };
  for (int i = 0, next = 1; i < k; ++i, next = next + 1 == k ? 0 : next + 1)
    if (!frame_at(i) && !frame_at(next)) edge_cross[i] = cross_of(relative[i], relative[next]);
  auto estimate = [&](int a, int b, int c) {
    if (frame_at(a) || frame_at(c)) {
      priority[b] = kLast;
      return;
    }
    closing_cross[b] = cross_of(relative[c], relative[a]);
    if (frame_at(b)) {
      priority[b] = kLast;
      return;
    }
    const PlaneHeight height =
        plane_height_over(points_[gamma[a].value()], points_[gamma[b].value()], points_[gamma[c].value()],
                          relative[a], relative[b], relative[c], edge_cross[a], edge_cross[b], closing_cross[b]);
    priority[b] = height.estimate;
    priority_low[b] = height.low;
    priority_high[b] = height.high;
  };
  for (int i = 0; i < k; ++i) estimate(i == 0 ? k - 1 : i - 1, i, i + 1 == k ? 0 : i + 1);

  // Whether the ear at polygon[j] provably has the lowest plane over p of
  // all the polygon's convex ears (a Gamma with a frame vertex has ears with
  // no plane to compare).
  auto proven_lowest = [&](int j) {
    if (!finite) return false;
    const double high = priority_high[polygon[j]];
    for (int i = 0; i < m; ++i)
      if (i != j && !(high < priority_low[polygon[i]])) return false;
    return true;
  };
  // The exact test: the ear at polygon[j] turns left and no other remaining
  // vertex lies in its circle. The others are tried nearest the ear first
  // (from both sides): a vertex in its circle is most often one next to it.
  auto ear_is_delaunay = [&](int j) {
    const int a = polygon[before(j)], b = polygon[j], c = polygon[after(j)];
    if (predicates.orient(gamma[a], gamma[b], gamma[c]) != Sign::positive) return false;
    for (int low = j + 2, high = j + m - 2; low <= high; ++low, --high) {
      for (const int at : {low, high}) {
        const int d = polygon[at % m];
        // A frame vertex lies in no finite circle, and with at most one frame
        // vertex in Gamma an ear tested against one is finite.
        if (!frame_at(d) &&
            predicates.in_circle(gamma[a], gamma[b], gamma[c], points_[gamma[d].value()]) == Sign::positive)
          return false;
        if (low == high) break;
      }
    }
    return true;
  };

  std::array<bool, kMaxEarDegree> tried{};  // By position: rejected since the last cut.
  while (m > 3) {
    const int q0 = polygon[0], q1 = polygon[1], q2 = polygon[2], q3 = polygon[3];
    if (m == 4 && !frame_at(q0) && !frame_at(q1) && !frame_at(q2) && !frame_at(q3)) {
      if (splits_at_first(predicates, gamma[q0], gamma[q1], gamma[q2], gamma[q3])) {
        add_cell(q0, q1, q2, false);
        add_cell(q2, q3, q0, true);
      } else {
        add_cell(q1, q2, q3, false);
        add_cell(q3, q0, q1, true);
      }
      return true;
    }
    int j = m;  // The untried candidate of the smallest estimate.
    for (int i = 0; i < m; ++i)
      if (!tried[polygon[i]] && (j == m || priority[polygon[i]] < priority[polygon[j]])) j = i;
    if (j == m) return false;  // Not reached (see above); the paper's way then decides.
    const int a = polygon[before(j)], b = polygon[j], c = polygon[after(j)];
    const bool proven = proven_lowest(j);
    assert(!proven || ear_is_delaunay(j));
    if (!proven && !ear_is_delaunay(j)) {
      tried[b] = true;
      continue;
    }
    if (!frame_at(a) && !frame_at(c)) {
      // The ear's closing cross is orient2d's stage A of (c, a, p), which
      // may decide on which side of the new diagonal p lies (plan_unswap's
      // walk asks). The edge from a now runs to c: its cross is the reverse
      // (exactly: both products commute, and rounding is symmetric).
      const RelativeCross& closing = closing_cross[b];
      std::int8_t side_of_p = RemovalScratch::kSideUnknown;
      if (!relative[a].tiny && !relative[c].tiny) {
        const double bound = detail::error_bounds::kCcwErrBoundA * closing.magnitude;
        if (closing.value > bound) side_of_p = 1;
        if (closing.value < -bound) side_of_p = -1;
      }
      add_cell(a, b, c, false, side_of_p);
      edge_cross[a] = {-closing.value, closing.magnitude};
    } else {
      add_cell(a, b, c, false);
    }
    std::copy(polygon.begin() + j + 1, polygon.begin() + m, polygon.begin() + j);
    --m;
    // Only the ears at a and c changed (four finite vertices left take the
    // one test above instead); every other ear is worth a new try.
    tried.fill(false);
    if (m == 4 && finite) continue;
    const int at_c = j == m ? 0 : j, at_a = before(at_c);
    estimate(polygon[before(at_a)], a, c);
    estimate(a, c, polygon[after(at_c)]);
  }
  add_cell(polygon[0], polygon[1], polygon[2], true);
  return true;
}

}  // namespace tin
