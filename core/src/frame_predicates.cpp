#include "frame_predicates.hpp"

#include <algorithm>
#include <array>

namespace tin {
namespace {

// Sign of (u - v) compared lexicographically on (first, second); exact because
// it only compares doubles.
Sign compare(double u1, double u2, double v1, double v2) {
  if (u1 != v1) return u1 > v1 ? Sign::positive : Sign::negative;
  if (u2 != v2) return u2 > v2 ? Sign::positive : Sign::negative;
  return Sign::zero;
}

// orient(a, b, Fi) for finite a, b: see the table in the header.
Sign orient_finite_finite_frame(const Point2& a, const Point2& b, int frame) {
  switch (frame) {
    case 0: return compare(b.y, a.x, a.y, b.x);  // sign(b.y - a.y), tie sign(a.x - b.x)
    case 1: return compare(a.y, a.x, b.y, b.x);  // sign(a.y - b.y), tie sign(a.x - b.x)
    default: return compare(b.x, a.y, a.x, b.y); // sign(b.x - a.x), tie sign(a.y - b.y)
  }
}

// orient(a, Fi, Fj) for finite a (equal to orient(Fi, Fj, a)).
Sign orient_finite_frame_frame(int i, int j) { return j == (i + 1) % 3 ? Sign::positive : Sign::negative; }

// d strictly inside the segment ab, given that a, b, d are collinear.
bool strictly_between(const Point2& a, const Point2& b, const Point2& d) {
  if (a.x != b.x) return std::min(a.x, b.x) < d.x && d.x < std::max(a.x, b.x);
  return std::min(a.y, b.y) < d.y && d.y < std::max(a.y, b.y);
}

}  // namespace

Sign FramePredicates::orient(VertexId a, VertexId b, VertexId c) const {
  const bool fa = is_frame(a), fb = is_frame(b), fc = is_frame(c);
  const int frames = int(fa) + int(fb) + int(fc);
  if (frames == 0) return orient2d(point(a), point(b), point(c));
  // Orientation is invariant under cyclic rotation: rotate to a canonical form.
  if (frames == 1) {
    if (fa) return orient_finite_finite_frame(point(b), point(c), frame_index(a));
    if (fb) return orient_finite_finite_frame(point(c), point(a), frame_index(b));
    return orient_finite_finite_frame(point(a), point(b), frame_index(c));
  }
  if (frames == 2) {
    if (!fa) return orient_finite_frame_frame(frame_index(b), frame_index(c));
    if (!fb) return orient_finite_frame_frame(frame_index(c), frame_index(a));
    return orient_finite_frame_frame(frame_index(a), frame_index(b));
  }
  return orient_finite_frame_frame(frame_index(a), frame_index(b));  // (Fi, Fj, Fk): cyclic iff j = i + 1
}

Sign FramePredicates::orient_with_frame(VertexId a, VertexId b, const Point2& p) const {
  const bool fa = is_frame(a), fb = is_frame(b);
  if (fa && fb) return orient_finite_frame_frame(frame_index(a), frame_index(b));
  if (fa) return orient_finite_finite_frame(point(b), p, frame_index(a));  // (a, b, p) -> (b, p, a)
  return orient_finite_finite_frame(p, point(a), frame_index(b));          // (a, b, p) -> (p, a, b)
}

Sign FramePredicates::in_circle(VertexId a, VertexId b, VertexId c, const Point2& d) const {
  const bool fa = is_frame(a), fb = is_frame(b), fc = is_frame(c);
  const int frames = int(fa) + int(fb) + int(fc);
  if (frames == 0) return in_circle_perturbed(point(a), point(b), point(c), d);
  if (frames == 1) {
    // Rotate to (u, v, F): the circle tends to the open half-plane left of u->v.
    const Point2& u = fa ? point(b) : (fb ? point(c) : point(a));
    const Point2& v = fa ? point(c) : (fb ? point(a) : point(b));
    const Sign side = orient2d(u, v, d);
    if (side != Sign::zero) return side;
    return strictly_between(u, v, d) ? Sign::positive : Sign::negative;
  }
  if (frames == 2) {
    // Rotate to (f, Fi, Fi+1) with f finite.
    const Point2& f = !fa ? point(a) : (!fb ? point(b) : point(c));
    const int first = !fa ? frame_index(b) : (!fb ? frame_index(c) : frame_index(a));
    switch (first) {
      case 0: return compare(f.y, d.x, d.y, f.x);   // (d.y, -d.x) < (f.y, -f.x)
      case 1: return compare(d.y, d.x, f.y, f.x);   // (d.y, d.x) > (f.y, f.x)
      default: return compare(d.y, f.x, f.y, d.x);  // (d.y, -d.x) > (f.y, -f.x)
    }
  }
  return Sign::positive;  // The root triangle contains the whole plane.
}

Sign in_circle_perturbed(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const Sign exact = incircle(a, b, c, d);
  return exact != Sign::zero ? exact : in_circle_tie(a, b, c, d);
}

Sign in_circle_tie(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  // d - inside(a,b,c) after lifting p to |p|^2 + eps^rank(p): the determinant gains
  //   + eps^ra * O(b,c,d) - eps^rb * O(a,c,d) + eps^rc * O(a,b,d) - eps^rd * O(a,b,c).
  // The term of the lowest rank (lexicographically smallest point) dominates.
  const Point2* const points[4] = {&a, &b, &c, &d};
  // Term i: the orientation of the other three in their order, negated for b and d.
  const auto term = [&](int i) {
    const Sign o = orient2d(*points[i == 0 ? 1 : 0], *points[i <= 1 ? 2 : 1], *points[i <= 2 ? 3 : 2]);
    return (i & 1) ? -o : o;
  };
  // The terms by rank, taken one at a time (the first nearly always
  // decides): the smallest point not yet taken, the earliest of equal ones,
  // which is the order a stable sort gives.
  int first = 0;
  for (int i = 1; i < 4; ++i)
    if (lexicographically_less(*points[i], *points[first])) first = i;
  if (const Sign decided = term(first); decided != Sign::zero) return decided;
  unsigned taken = 1u << first;
  for (int round = 1; round < 4; ++round) {
    int next = -1;
    for (int i = 0; i < 4; ++i)
      if (!(taken >> i & 1) && (next < 0 || lexicographically_less(*points[i], *points[next]))) next = i;
    taken |= 1u << next;
    if (const Sign decided = term(next); decided != Sign::zero) return decided;
  }
  return Sign::zero;  // Only when d coincides with a vertex of the triangle.
}

}  // namespace tin
