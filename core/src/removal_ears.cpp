// D_Gamma in place, for Triangulation::remove() outside the history DAG: the
// Delaunay triangulation of the star polygon Gamma of a removed vertex, found
// among Gamma's own vertices with the exact, perturbed predicates, as cells
// (triangles of positions in gamma) for UnSwap's plan.
#include <cassert>
#include <cmath>
#include <limits>

#include "frame_predicates.hpp"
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
  scratch.cells.clear();
  // Diagonal 0-2: (0, 1, 2) and (2, 3, 0); diagonal 1-3: (1, 2, 3) and (3, 0, 1).
  // Across the edge opposite corner i of the first cell lies the second.
  if (splits_at_first(predicates, gamma[0], gamma[1], gamma[2], gamma[3])) {
    scratch.cells.push_back({{0, 1, 2}, {-1, 1, -1}});
    scratch.cells.push_back({{2, 3, 0}, {-1, 0, -1}});
  } else {
    scratch.cells.push_back({{1, 2, 3}, {-1, 1, -1}});
    scratch.cells.push_back({{3, 0, 1}, {-1, 0, -1}});
  }
}

// D_Gamma by cutting ears. An ear (a, b, c) of the remaining polygon, convex
// and with no other remaining vertex in its circle (exact, perturbed), is a
// triangle of D_Gamma: the remaining polygon is always a union of triangles of
// D(P - p), whose restriction to it is the Delaunay triangulation of its
// vertices (unique under the perturbation), and a Delaunay triangle of those
// vertices inside the polygon is one of them. Such an ear always exists while
// four or more vertices remain (a triangulated polygon has two ears), so the
// search ends with D_Gamma; the last four finite vertices take one in-circle
// test (splits_at_first). Allocation-free once the buffers have grown.
//
// The candidates are tried in the order of Devillers' priority ("On deletion
// in Delaunay triangulations", where the ear of largest power of p with
// respect to its circle is shown to be Delaunay; lifted to the paraboloid,
// the ear whose plane passes lowest over p). The priority is only estimated,
// in floating point, and decides nothing: each candidate still passes the
// exact tests, so a wrong estimate (a tie on a grid) costs a rejected
// candidate, never a wrong cell. Usually the first candidate is an ear, which
// spares most of the rejected ones of a plain search around the polygon.
bool Triangulation::star_delaunay_by_ears(VertexId p) {
  RemovalScratch& scratch = *removal_scratch_;
  const std::vector<VertexId>& gamma = scratch.gamma;
  const int k = static_cast<int>(gamma.size());
  const FramePredicates predicates(points_);
  auto& polygon = scratch.polygon;
  polygon.resize(gamma.size());
  for (int i = 0; i < k; ++i) polygon[i] = i;
  scratch.cells.clear();
  scratch.cell_right_of.assign(gamma.size() * gamma.size(), -1);
  auto add_cell = [&](int a, int b, int c) {
    const int cell = static_cast<int>(scratch.cells.size());
    scratch.cells.push_back({{a, b, c}, {-1, -1, -1}});
    scratch.cell_right_of[a * k + b] = scratch.cell_right_of[b * k + c] = scratch.cell_right_of[c * k + a] = cell;
  };

  // -power(p, circle(a, b, c)) up to a positive factor: the in-circle
  // determinant of p over the orientation; +infinity (tried last) for an ear
  // with a frame vertex or one that does not seem to turn left.
  constexpr double kLast = std::numeric_limits<double>::infinity();
  const Point2 centre = points_[p.value()];
  auto estimate = [&](int a, int b, int c) {
    if (is_frame(gamma[a]) || is_frame(gamma[b]) || is_frame(gamma[c])) return kLast;
    const Point2 &pa = points_[gamma[a].value()], &pb = points_[gamma[b].value()], &pc = points_[gamma[c].value()];
    const double turn = (pb.x - pa.x) * (pc.y - pa.y) - (pb.y - pa.y) * (pc.x - pa.x);
    const double adx = pa.x - centre.x, ady = pa.y - centre.y, bdx = pb.x - centre.x, bdy = pb.y - centre.y;
    const double cdx = pc.x - centre.x, cdy = pc.y - centre.y;
    const double circle = (adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) +
                          (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy) +
                          (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady);
    const double estimate = circle / turn;
    return turn > 0 && std::isfinite(estimate) ? estimate : kLast;
  };
  auto& priority = scratch.priority;  // By position in gamma, for the ear at it.
  priority.resize(gamma.size());
  for (int i = 0; i < k; ++i) priority[i] = estimate((i + k - 1) % k, i, (i + 1) % k);
  auto& tried = scratch.tried;  // By position: rejected since the last cut.
  tried.assign(gamma.size(), 0);

  while (polygon.size() > 3) {
    const std::size_t m = polygon.size();
    if (m == 4 && !is_frame(gamma[polygon[0]]) && !is_frame(gamma[polygon[1]]) && !is_frame(gamma[polygon[2]]) &&
        !is_frame(gamma[polygon[3]])) {
      const int q0 = polygon[0], q1 = polygon[1], q2 = polygon[2], q3 = polygon[3];
      if (splits_at_first(predicates, gamma[q0], gamma[q1], gamma[q2], gamma[q3])) {
        add_cell(q0, q1, q2);
        add_cell(q2, q3, q0);
      } else {
        add_cell(q1, q2, q3);
        add_cell(q3, q0, q1);
      }
      polygon.clear();
      break;
    }
    bool cut = false;
    while (!cut) {
      std::size_t j = m;  // The untried candidate of the smallest estimate.
      for (std::size_t i = 0; i < m; ++i)
        if (!tried[polygon[i]] && (j == m || priority[polygon[i]] < priority[polygon[j]])) j = i;
      if (j == m) return false;  // Not reached (see above); the paper's way then decides.
      const int a = polygon[(j + m - 1) % m], b = polygon[j], c = polygon[(j + 1) % m];
      tried[b] = 1;
      if (predicates.orient(gamma[a], gamma[b], gamma[c]) != Sign::positive) continue;
      // The other vertices, nearest the ear first (from both sides): a
      // vertex in its circle is most often one next to it.
      bool empty = true;
      for (std::size_t low = j + 2, high = j + m - 2; low <= high && empty; ++low, --high) {
        for (const std::size_t at : {low, high}) {
          const int d = polygon[at % m];
          // A frame vertex lies in no finite circle, and with at most one frame
          // vertex in Gamma an ear tested against one is finite.
          if (!is_frame(gamma[d]) &&
              predicates.in_circle(gamma[a], gamma[b], gamma[c], points_[gamma[d].value()]) == Sign::positive) {
            empty = false;
            break;
          }
          if (low == high) break;
        }
      }
      if (!empty) continue;
      add_cell(a, b, c);
      polygon.erase(polygon.begin() + static_cast<std::ptrdiff_t>(j));
      // Only the ears at a and c changed; every other one is worth a new try.
      const std::size_t n = m - 1, at_a = (j + n - 1) % n, at_c = j % n;
      priority[a] = estimate(polygon[(at_a + n - 1) % n], a, c);
      priority[c] = estimate(a, c, polygon[(at_c + 1) % n]);
      for (int q : polygon) tried[q] = 0;
      cut = true;
    }
  }
  if (polygon.size() == 3) add_cell(polygon[0], polygon[1], polygon[2]);
  for (auto& cell : scratch.cells)
    for (int i = 0; i < 3; ++i)
      cell.across[i] = scratch.cell_right_of[cell.corner[(i + 2) % 3] * k + cell.corner[(i + 1) % 3]];
  return true;
}

}  // namespace tin
