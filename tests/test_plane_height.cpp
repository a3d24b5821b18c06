// The proven bounds of plane_height_over (core/src/plane_height.hpp), which
// let a removal cut an ear untested, against the exact ratio
// incircle(a, b, c, d) / orient(a, b, c) in CGAL's rationals: on points in
// general position, near-cocircular and near-collinear ones, exact ties on
// a lattice, far from the origin, and at tiny and huge scales.
#include <gtest/gtest.h>

#include <CGAL/Exact_rational.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "plane_height.hpp"

namespace tin {
namespace {

using Rational = CGAL::Exact_rational;

struct Exact {
  Rational circle, turn;
};

Exact exact_of(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const Rational dx(d.x), dy(d.y);
  const Rational adx = Rational(a.x) - dx, ady = Rational(a.y) - dy;
  const Rational bdx = Rational(b.x) - dx, bdy = Rational(b.y) - dy;
  const Rational cdx = Rational(c.x) - dx, cdy = Rational(c.y) - dy;
  const Rational circle = (adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) +
                          (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy) +
                          (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady);
  const Rational ax(a.x), ay(a.y);
  const Rational turn = (Rational(b.x) - ax) * (Rational(c.y) - ay) - (Rational(b.y) - ay) * (Rational(c.x) - ax);
  return {circle, turn};
}

std::string show(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  char text[256];
  std::snprintf(text, sizeof text, "a (%a, %a) b (%a, %a) c (%a, %a) d (%a, %a)", a.x, a.y, b.x, b.y, c.x, c.y, d.x,
                d.y);
  return text;
}

struct Tally {
  int proven = 0;      // A finite interval, checked against the exact ratio.
  int not_convex = 0;  // Proven not to turn left.
  int unproven = 0;
};

// Checks one case; returns false (after a failure) when the bounds lie.
bool check(const Point2& a, const Point2& b, const Point2& c, const Point2& d, Tally& tally) {
  const PlaneHeight h = plane_height_over(a, b, c, relative_to(a, d), relative_to(b, d), relative_to(c, d));
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  if (h.low == kInfinity && h.high == kInfinity) {
    ++tally.not_convex;
    const Exact e = exact_of(a, b, c, d);
    EXPECT_LT(e.turn, 0) << "claimed not to turn left: " << show(a, b, c, d);
    return e.turn < 0;
  }
  if (!(h.low < h.high) || std::isinf(h.low) || std::isinf(h.high)) {
    ++tally.unproven;
    return true;
  }
  ++tally.proven;
  const Exact e = exact_of(a, b, c, d);
  const bool turns_left = e.turn > 0;
  // low <= circle / turn <= high, with turn > 0.
  const bool inside = turns_left && Rational(h.low) * e.turn <= e.circle && e.circle <= Rational(h.high) * e.turn;
  EXPECT_TRUE(inside) << "bounds [" << h.low << ", " << h.high << "] miss the exact ratio: " << show(a, b, c, d);
  return inside;
}

double uniform(std::mt19937_64& random, double low, double high) {
  return std::uniform_real_distribution<double>(low, high)(random);
}

TEST(PlaneHeight, BoundsHoldInGeneralPosition) {
  std::mt19937_64 random(11);
  Tally tally;
  for (int i = 0; i < 20000; ++i) {
    const Point2 d{uniform(random, 0, 1), uniform(random, 0, 1)};
    const Point2 a{uniform(random, 0, 1), uniform(random, 0, 1)}, b{uniform(random, 0, 1), uniform(random, 0, 1)},
        c{uniform(random, 0, 1), uniform(random, 0, 1)};
    if (!check(a, b, c, d, tally)) break;
  }
  // Random triangles turn either way, and nearly all are decided.
  EXPECT_GT(tally.proven, 9000);
  EXPECT_GT(tally.not_convex, 9000);
  EXPECT_LT(tally.unproven, 20);
}

// Three points on a circle through d's neighbourhood, each moved by a few
// units in the last place: the ratio is near zero, where the rounding of
// the estimate is larger than the value, so only a sound bound holds.
TEST(PlaneHeight, BoundsHoldNearlyCocircular) {
  std::mt19937_64 random(12);
  Tally tally;
  for (int i = 0; i < 20000; ++i) {
    const double scale = std::ldexp(1.0, static_cast<int>(random() % 60) - 30);
    const Point2 centre{uniform(random, -1, 1) * scale, uniform(random, -1, 1) * scale};
    const double radius = scale * uniform(random, 0.1, 2);
    auto on_circle = [&](double angle) {
      Point2 q{centre.x + radius * std::cos(angle), centre.y + radius * std::sin(angle)};
      for (int k = static_cast<int>(random() % 4); k > 0; --k) q.x = std::nextafter(q.x, random() % 2 ? 1e300 : -1e300);
      return q;
    };
    const double t = uniform(random, 0, 6.28318);
    const Point2 a = on_circle(t), b = on_circle(t + uniform(random, 0.1, 2)), c = on_circle(t + uniform(random, 2.2, 4));
    const Point2 d = on_circle(uniform(random, 0, 6.28318));
    if (!check(a, b, c, d, tally)) break;
  }
  EXPECT_GT(tally.proven, 10000);
}

// a, b, c nearly on a line: the orientation is near zero and the ratio huge.
TEST(PlaneHeight, BoundsHoldNearlyCollinear) {
  std::mt19937_64 random(13);
  Tally tally;
  for (int i = 0; i < 20000; ++i) {
    const Point2 a{uniform(random, 0, 1), uniform(random, 0, 1)}, b{uniform(random, 0, 1), uniform(random, 0, 1)};
    const double s = uniform(random, -1, 2);
    Point2 c{a.x + s * (b.x - a.x), a.y + s * (b.y - a.y)};
    for (int k = static_cast<int>(random() % 6); k > 0; --k) c.y = std::nextafter(c.y, random() % 2 ? 2.0 : -2.0);
    const Point2 d{uniform(random, 0, 1), uniform(random, 0, 1)};
    if (!check(a, b, c, d, tally)) break;
    // And d beside the segment a-b, within its length of it, as a removed
    // vertex lies beside its ears: there the orientation's products about d
    // are as small as the triangle's own, and its cheaper bound proves some.
    const double along = uniform(random, 0, 1), off = uniform(random, -1, 1);
    const Point2 beside{a.x + along * (b.x - a.x) - off * (b.y - a.y), a.y + along * (b.y - a.y) + off * (b.x - a.x)};
    if (!check(a, b, c, beside, tally)) break;
  }
  EXPECT_GT(tally.proven + tally.not_convex, 2000);
  EXPECT_GT(tally.unproven, 200);  // Exactly collinear ones prove nothing.
}

// Integer lattice points (every four of a square cocircular: exact ties),
// and the same far from the origin, where the differences round.
TEST(PlaneHeight, BoundsHoldOnLatticesAndFarFromTheOrigin) {
  std::mt19937_64 random(14);
  Tally tally;
  for (const double offset : {0.0, 1e6, 3e9, -7.5e12}) {
    for (int i = 0; i < 10000; ++i) {
      auto lattice = [&] {
        return Point2{offset + static_cast<double>(random() % 7), offset + static_cast<double>(random() % 7)};
      };
      const Point2 a = lattice(), b = lattice(), c = lattice(), d = lattice();
      if (!check(a, b, c, d, tally)) return;
      const Point2 e{offset + uniform(random, 0, 7), offset + uniform(random, 0, 7)};
      if (!check(a, b, c, e, tally)) return;
    }
  }
  EXPECT_GT(tally.proven, 10000);
}

// At 2^-300 the products of stage A could underflow, so nothing is claimed;
// at 2^+300 they overflow, and nothing is claimed either.
TEST(PlaneHeight, TinyAndHugeScalesClaimNothingFalse) {
  std::mt19937_64 random(15);
  for (const double scale : {0x1p-300, 0x1p-200, 0x1p+200, 0x1p+300}) {
    Tally tally;
    for (int i = 0; i < 2000; ++i) {
      auto point = [&] { return Point2{uniform(random, 0, 1) * scale, uniform(random, 0, 1) * scale}; };
      const Point2 a = point(), b = point(), c = point(), d = point();
      if (!check(a, b, c, d, tally)) return;
    }
    if (scale == 0x1p-200) {
      EXPECT_GT(tally.proven, 500);  // Still in range.
    }
    if (scale == 0x1p-300) {
      EXPECT_EQ(tally.proven + tally.not_convex, 0);
    }
  }
}

}  // namespace
}  // namespace tin
