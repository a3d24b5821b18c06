// Every sign decision of the triangulation, on vertex handles: the exact
// predicates of tin/predicates.hpp extended to the three symbolic frame
// vertices and made tie-free by a symbolic perturbation.
//
// The frame. The triangulation is that of P together with three points that
// go to infinity along a polynomial path in a parameter K -> infinity:
//
//        F2 = (K, K^4)                       (top)
//        F0 = (-K^3, -K^2)   F1 = (K^3 + K, -K^2)   (bottom left, bottom right)
//
// Each predicate with a frame vertex is the sign of the leading coefficient of
// its polynomial in K (worked out once with a computer algebra system; the test
// test_frame_predicates checks every rule against exact big-integer evaluation
// at a large K). The exponents were chosen so that every such leading
// coefficient is a single coordinate difference: the rules below are
// lexicographic comparisons, exact and never zero for distinct points. For K
// large enough no circle through three finite points contains a frame vertex,
// so the finite triangles are exactly D(P) and every hull edge ab of P has a
// triangle (a, b, F) on its outer side.
//
//   orient(a, b, F0) = sign(b.y - a.y), tie: sign(a.x - b.x)
//   orient(a, b, F1) = sign(a.y - b.y), tie: sign(a.x - b.x)
//   orient(a, b, F2) = sign(b.x - a.x), tie: sign(a.y - b.y)
//   orient(a, Fi, Fj) = +1 when j = i + 1 (mod 3), else -1    (the root triangle is F0 F1 F2)
//   in_circle(a, b, F, d)  = orient(a, b, d); when d is on line ab: +1 iff d lies strictly
//                            between a and b (a chord of every circle through a and b)
//   in_circle(a, F0, F1, d) = +1 iff (d.y, -d.x) < (a.y, -a.x) lexicographically
//   in_circle(a, F1, F2, d) = +1 iff (d.y,  d.x) > (a.y,  a.x)
//   in_circle(a, F2, F0, d) = +1 iff (d.y, -d.x) > (a.y, -a.x)
//
// Ties among finite points. Four cocircular finite points are perturbed by
// lifting each point p to |p|^2 + eps^rank(p), with rank the lexicographic order
// of (x, y) (Edelsbrunner-Muecke's simulation of simplicity as specialised to
// Delaunay by Devillers-Teillaud): the zero in-circle determinant becomes the
// first non-zero term of eps^rank * (a 2D orientation of the other three
// points). Because the rank depends on the points alone, D(P) is unique.
// Orientation is not perturbed: a point exactly on an edge splits the edge.
#pragma once

#include <span>

#include "tin/ids.hpp"
#include "tin/point.hpp"
#include "stage_a.hpp"
#include "tin/predicates.hpp"

namespace tin {

// The perturbed in-circle sign of four cocircular finite points (a, b, c
// counter-clockwise): in_circle_perturbed where incircle is zero.
Sign in_circle_tie(const Point2& a, const Point2& b, const Point2& c, const Point2& d);

class FramePredicates {
 public:
  static constexpr std::uint32_t kFirstFrame = kFirstFrameVertex;
  static bool is_frame(VertexId v) { return v.value() >= kFirstFrame && !v.is_none(); }
  static int frame_index(VertexId v) { return static_cast<int>(v.value() - kFirstFrame); }
  static VertexId frame_vertex(int i) { return VertexId(kFirstFrame + static_cast<std::uint32_t>(i)); }

  explicit FramePredicates(std::span<const Point2> points) : points_(points.data()) {}

  // Orientation of a, b, c (any of them frame vertices).
  Sign orient(VertexId a, VertexId b, VertexId c) const;
  // Orientation of a, b and a finite point p.
  Sign orient(VertexId a, VertexId b, const Point2& p) const {
    if (!is_frame(a) && !is_frame(b)) return orient2d(points_[a.value()], points_[b.value()], p);
    return orient_with_frame(a, b, p);
  }

  // Whether the finite point d lies inside the circle of the counter-clockwise
  // triangle (a, b, c), perturbed: never zero unless d is one of a, b, c.
  Sign in_circle(VertexId a, VertexId b, VertexId c, const Point2& d) const;
  // The same, its finite case inline with the in-circle's stage A
  // (stage_a.hpp), for the insertion's loop. Elsewhere the call costs less
  // than the code it would add to the caller (measured on the removal).
  Sign in_circle_inline(VertexId a, VertexId b, VertexId c, const Point2& d) const {
    if (is_frame(a) || is_frame(b) || is_frame(c)) return in_circle(a, b, c, d);
    const Point2 &pa = points_[a.value()], &pb = points_[b.value()], &pc = points_[c.value()];
    const Sign exact = detail::incircle_filtered(pa, pb, pc, d);
    return exact != Sign::zero ? exact : in_circle_tie(pa, pb, pc, d);
  }

  // Closed containment of a finite point in the counter-clockwise triangle.
  bool contains(VertexId a, VertexId b, VertexId c, const Point2& p) const {
    return orient(a, b, p) != Sign::negative && orient(b, c, p) != Sign::negative &&
           orient(c, a, p) != Sign::negative;
  }

  const Point2& point(VertexId v) const { return points_[v.value()]; }

 private:
  Sign orient_with_frame(VertexId a, VertexId b, const Point2& p) const;
  const Point2* points_;
};

// The perturbed in-circle sign of four finite points (a, b, c counter-clockwise).
Sign in_circle_perturbed(const Point2& a, const Point2& b, const Point2& c, const Point2& d);

}  // namespace tin
