// The symbolic rules of core/src/frame_predicates.hpp checked on their own:
// every rule against exact rational evaluation with the frame vertices placed
// at a large K on their path F0 = (-K^3, -K^2), F1 = (K^3 + K, -K^2), F2 = (K, K^4).
// Small integer coordinates force the ties (equal x, equal y, collinear points)
// where the lower-order terms decide.
#include <gtest/gtest.h>

#include <CGAL/Exact_rational.h>

#include <random>
#include <vector>

#include "frame_predicates.hpp"

namespace {

using tin::FramePredicates;
using tin::Point2;
using tin::Sign;
using tin::VertexId;
using Rational = CGAL::Exact_rational;

struct ExactPoint {
  Rational x, y;
};

Sign sign_of(const Rational& v) { return v > 0 ? Sign::positive : (v < 0 ? Sign::negative : Sign::zero); }

class FrameOracle {
 public:
  explicit FrameOracle(const std::vector<Point2>& points) : points_(points) {
    const Rational k = Rational(1 << 20) * Rational(1 << 20);  // K = 2^40
    frame_[0] = {-k * k * k, -k * k};
    frame_[1] = {k * k * k + k, -k * k};
    frame_[2] = {k, k * k * k * k};
  }
  ExactPoint at(VertexId v) const {
    if (FramePredicates::is_frame(v)) return frame_[FramePredicates::frame_index(v)];
    return {Rational(points_[v.value()].x), Rational(points_[v.value()].y)};
  }
  Sign orient(VertexId a, VertexId b, VertexId c) const {
    const ExactPoint p = at(a), q = at(b), r = at(c);
    return sign_of((q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x));
  }
  Sign in_circle(VertexId a, VertexId b, VertexId c, VertexId d) const {
    const ExactPoint p = at(a), q = at(b), r = at(c), s = at(d);
    const Rational adx = p.x - s.x, ady = p.y - s.y, bdx = q.x - s.x, bdy = q.y - s.y, cdx = r.x - s.x,
                   cdy = r.y - s.y;
    return sign_of((adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) + (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy) +
                   (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady));
  }

 private:
  const std::vector<Point2>& points_;
  ExactPoint frame_[3];
};

std::vector<Point2> small_grid_points(int count, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::vector<Point2> points;
  while (static_cast<int>(points.size()) < count) {
    const Point2 p{double(int(random() % 9) - 4), double(int(random() % 9) - 4)};
    bool repeated = false;
    for (const Point2& q : points) repeated |= (q == p);
    if (!repeated) points.push_back(p);
  }
  return points;
}

VertexId F(int i) { return FramePredicates::frame_vertex(i); }
VertexId V(std::uint32_t i) { return VertexId(i); }

TEST(FramePredicates, OrientWithOneFrameVertexMatchesTheLimit) {
  const auto points = small_grid_points(40, 1);
  const FramePredicates predicates(points);
  const FrameOracle oracle(points);
  int checked = 0;
  for (std::uint32_t a = 0; a < points.size(); ++a)
    for (std::uint32_t b = 0; b < points.size(); ++b) {
      if (a == b) continue;
      for (int f = 0; f < 3; ++f) {
        const Sign expected = oracle.orient(V(a), V(b), F(f));
        ASSERT_NE(expected, Sign::zero);
        EXPECT_EQ(predicates.orient(V(a), V(b), F(f)), expected);
        EXPECT_EQ(predicates.orient(F(f), V(a), V(b)), expected);
        EXPECT_EQ(predicates.orient(V(b), F(f), V(a)), expected);
        EXPECT_EQ(predicates.orient(V(a), F(f), points[b]), expected == Sign::positive ? Sign::negative : Sign::positive);
        EXPECT_EQ(predicates.orient(F(f), V(a), points[b]), expected);
        ++checked;
      }
    }
  EXPECT_GT(checked, 4000);
}

TEST(FramePredicates, OrientWithTwoOrThreeFrameVertices) {
  const auto points = small_grid_points(30, 2);
  const FramePredicates predicates(points);
  const FrameOracle oracle(points);
  for (std::uint32_t a = 0; a < points.size(); ++a)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        if (i == j) continue;
        const Sign expected = oracle.orient(V(a), F(i), F(j));
        EXPECT_EQ(predicates.orient(V(a), F(i), F(j)), expected);
        EXPECT_EQ(predicates.orient(F(i), F(j), V(a)), expected);
        EXPECT_EQ(predicates.orient(F(i), F(j), points[a]), expected);
      }
  const int permutations[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};
  for (const auto& p : permutations)
    EXPECT_EQ(predicates.orient(F(p[0]), F(p[1]), F(p[2])), oracle.orient(F(p[0]), F(p[1]), F(p[2])));
  EXPECT_EQ(predicates.orient(F(0), F(1), F(2)), Sign::positive);  // The root triangle is counter-clockwise.
}

TEST(FramePredicates, InCircleWithOneFrameVertexMatchesTheLimit) {
  // Includes query points on the line of the finite edge, inside and outside the segment.
  const auto points = small_grid_points(25, 3);
  const FramePredicates predicates(points);
  const FrameOracle oracle(points);
  int checked = 0, on_line = 0;
  for (std::uint32_t a = 0; a < points.size(); ++a)
    for (std::uint32_t b = 0; b < points.size(); ++b) {
      if (a == b) continue;
      for (int f = 0; f < 3; ++f) {
        if (oracle.orient(V(a), V(b), F(f)) != Sign::positive) continue;
        for (std::uint32_t d = 0; d < points.size(); ++d) {
          if (d == a || d == b) continue;
          const Sign expected = oracle.in_circle(V(a), V(b), F(f), V(d));
          ASSERT_NE(expected, Sign::zero);
          EXPECT_EQ(predicates.in_circle(V(a), V(b), F(f), points[d]), expected);
          EXPECT_EQ(predicates.in_circle(F(f), V(a), V(b), points[d]), expected);
          EXPECT_EQ(predicates.in_circle(V(b), F(f), V(a), points[d]), expected);
          on_line += tin::orient2d(points[a], points[b], points[d]) == Sign::zero;
          ++checked;
        }
      }
    }
  EXPECT_GT(checked, 10000);
  EXPECT_GT(on_line, 100);
}

TEST(FramePredicates, InCircleWithTwoFrameVerticesMatchesTheLimit) {
  const auto points = small_grid_points(60, 4);
  const FramePredicates predicates(points);
  const FrameOracle oracle(points);
  for (std::uint32_t a = 0; a < points.size(); ++a)
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3;
      ASSERT_EQ(oracle.orient(V(a), F(i), F(j)), Sign::positive);
      for (std::uint32_t d = 0; d < points.size(); ++d) {
        if (d == a) continue;
        const Sign expected = oracle.in_circle(V(a), F(i), F(j), V(d));
        ASSERT_NE(expected, Sign::zero);
        EXPECT_EQ(predicates.in_circle(V(a), F(i), F(j), points[d]), expected) << a << " " << i << " " << d;
        EXPECT_EQ(predicates.in_circle(F(i), F(j), V(a), points[d]), expected);
        EXPECT_EQ(predicates.in_circle(F(j), V(a), F(i), points[d]), expected);
      }
    }
}

TEST(FramePredicates, FarPointsAreStillInsideTheFrame) {
  // The frame is symbolic: no finite point, however far, escapes the root triangle.
  const std::vector<Point2> points{{1e300, -1e300}, {-1e308, 1e308}, {0, 1e-320}, {5e6, 5e6}};
  const FramePredicates predicates(points);
  for (const Point2& p : points) EXPECT_TRUE(predicates.contains(F(0), F(1), F(2), p));
}

TEST(FramePredicates, CocircularFinitePointsAreBrokenByLexicographicRank) {
  // The corners of a unit square are cocircular: the perturbed sign is never
  // zero and is antisymmetric under the swap of the two diagonals' roles.
  const Point2 a{0, 0}, b{1, 0}, c{1, 1}, d{0, 1};
  ASSERT_EQ(tin::incircle(a, b, c, d), Sign::zero);
  const Sign s1 = tin::in_circle_perturbed(a, b, c, d);  // diagonal ac kept?
  const Sign s2 = tin::in_circle_perturbed(b, c, d, a);  // diagonal bd kept?
  EXPECT_NE(s1, Sign::zero);
  EXPECT_NE(s2, Sign::zero);
  EXPECT_NE(s1, s2);  // Exactly one of the two diagonals is Delaunay.
  // The same answer in every rotation of the triangle.
  EXPECT_EQ(tin::in_circle_perturbed(b, c, a, d), s1);
  EXPECT_EQ(tin::in_circle_perturbed(c, a, b, d), s1);
}

TEST(FramePredicates, InlineInCircleAgreesWithTheOutOfLineOne) {
  // in_circle_inline (the insertion's) is in_circle with stage A inline: the
  // same sign for finite triangles, cocircular lattice points (the ties go
  // to the perturbation) and triangles with frame vertices alike. Against the
  // exact oracle too where it is not a tie.
  auto points = small_grid_points(40, 9);
  std::mt19937_64 random(10);
  std::uniform_real_distribution<double> unit(-4.0, 4.0);
  for (int i = 0; i < 40; ++i) points.push_back({unit(random), unit(random)});
  const FramePredicates predicates(points);
  const FrameOracle oracle(points);
  std::vector<VertexId> vertices{F(0), F(1), F(2)};
  for (std::uint32_t v = 0; v < points.size(); ++v) vertices.push_back(V(v));
  int finite_checked = 0, frame_checked = 0, ties = 0;
  for (int trial = 0; trial < 60000; ++trial) {
    VertexId a = vertices[random() % vertices.size()], b = vertices[random() % vertices.size()],
             c = vertices[random() % vertices.size()];
    if (a == b || b == c || a == c) continue;
    const Sign turn = oracle.orient(a, b, c);
    if (turn == Sign::zero) continue;
    if (turn == Sign::negative) std::swap(b, c);
    const std::uint32_t d = static_cast<std::uint32_t>(random() % points.size());
    if (V(d) == a || V(d) == b || V(d) == c) continue;
    const Sign inline_sign = predicates.in_circle_inline(a, b, c, points[d]);
    ASSERT_EQ(inline_sign, predicates.in_circle(a, b, c, points[d])) << trial;
    ASSERT_NE(inline_sign, Sign::zero);
    const Sign exact = oracle.in_circle(a, b, c, V(d));
    if (exact != Sign::zero) {
      ASSERT_EQ(inline_sign, exact) << trial;
    }
    ties += exact == Sign::zero;
    const bool finite = !FramePredicates::is_frame(a) && !FramePredicates::is_frame(b) && !FramePredicates::is_frame(c);
    (finite ? finite_checked : frame_checked) += 1;
  }
  EXPECT_GT(finite_checked, 5000);
  EXPECT_GT(frame_checked, 500);
  EXPECT_GT(ties, 20);
}

}  // namespace
