// tin::orient2d and tin::incircle against exact rational evaluation (CGAL's
// Exact_rational), on inputs chosen to defeat floating point: near-degenerate
// configurations on ulp grids, large offsets with small spacing, exact
// degeneracies, extreme magnitudes. Where the naive double formula is
// expected to fail, the tests also count its wrong signs, so that they prove
// the inputs are hard and not just that the answers agree on easy ones.
//
// The primitives of core/src/expansion.hpp are checked on their own first.
// This file is compiled with -ffp-contract=off (tests/predicates.cmake), as
// expansion.hpp requires and as the naive formulas need to be reproducible.
#include <gtest/gtest.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "expansion.hpp"
#include "tin/predicates.hpp"

namespace {

using tin::Point2;
using tin::Sign;
using Rational = CGAL::Exact_rational;

// ---------------------------------------------------------------------------
// Oracles and naive evaluations.

int sign_of(const Rational& v) { return v > 0 ? 1 : (v < 0 ? -1 : 0); }
int sign_of(double v) { return v > 0 ? 1 : (v < 0 ? -1 : 0); }
int as_int(Sign s) { return static_cast<int>(s); }

int exact_orient(const Point2& a, const Point2& b, const Point2& c) {
  const Rational ax(a.x), ay(a.y);
  return sign_of((Rational(b.x) - ax) * (Rational(c.y) - ay) -
                 (Rational(b.y) - ay) * (Rational(c.x) - ax));
}

int exact_incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const Rational dx(d.x), dy(d.y);
  const Rational adx = Rational(a.x) - dx, ady = Rational(a.y) - dy;
  const Rational bdx = Rational(b.x) - dx, bdy = Rational(b.y) - dy;
  const Rational cdx = Rational(c.x) - dx, cdy = Rational(c.y) - dy;
  return sign_of((adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) +
                 (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy) +
                 (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady));
}

// The textbook formulas in doubles, as a program without exact predicates
// would evaluate them.
int naive_orient(const Point2& a, const Point2& b, const Point2& c) {
  return sign_of((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
}

int naive_incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const double adx = a.x - d.x, ady = a.y - d.y;
  const double bdx = b.x - d.x, bdy = b.y - d.y;
  const double cdx = c.x - d.x, cdy = c.y - d.y;
  return sign_of((adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) +
                 (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy) +
                 (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady));
}

std::string show(std::initializer_list<Point2> points) {
  std::string s;
  char buf[96];
  for (const Point2& p : points) {
    std::snprintf(buf, sizeof buf, "(%a, %a) ", p.x, p.y);
    s += buf;
  }
  return s;
}

// Runs cases against the oracle, reporting the first few mismatches in full
// (hex floats, so they can be pasted back as a regression case).
class Checker {
 public:
  void orient(const Point2& a, const Point2& b, const Point2& c) {
    const int expected = exact_orient(a, b, c);
    const int got = as_int(tin::orient2d(a, b, c));
    record(got == expected, naive_orient(a, b, c) != expected, expected, [&] {
      return "orient2d " + show({a, b, c}) + "got " + std::to_string(got) + " expected " +
             std::to_string(expected);
    });
  }

  void incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
    const int expected = exact_incircle(a, b, c, d);
    const int got = as_int(tin::incircle(a, b, c, d));
    record(got == expected, naive_incircle(a, b, c, d) != expected, expected, [&] {
      return "incircle " + show({a, b, c, d}) + "got " + std::to_string(got) + " expected " +
             std::to_string(expected);
    });
  }

  int cases() const { return cases_; }
  int mismatches() const { return mismatches_; }
  int naive_wrong() const { return naive_wrong_; }
  int zeros() const { return by_sign_[1]; }
  int nonzeros() const { return by_sign_[0] + by_sign_[2]; }

 private:
  template <class Describe>
  void record(bool ok, bool naive_wrong, int expected, Describe describe) {
    ++cases_;
    ++by_sign_[expected + 1];
    if (naive_wrong) ++naive_wrong_;
    if (!ok && ++mismatches_ <= 5) ADD_FAILURE() << describe();
  }

  int cases_ = 0;
  int mismatches_ = 0;
  int naive_wrong_ = 0;
  int by_sign_[3] = {0, 0, 0};
};

double ulps(double x, int n) {
  const double toward = n >= 0 ? std::numeric_limits<double>::infinity()
                               : -std::numeric_limits<double>::infinity();
  for (int i = 0; i < std::abs(n); ++i) x = std::nextafter(x, toward);
  return x;
}

Point2 scaled(const Point2& p, double s) { return {p.x * s, p.y * s}; }

// ---------------------------------------------------------------------------
// Expansion primitives.

// The value of the smallest set bit of a nonzero double.
double lowest_bit(double v) {
  int e = 0;
  const double f = std::frexp(std::fabs(v), &e);
  auto m = static_cast<std::uint64_t>(std::ldexp(f, 53));
  return std::ldexp(1.0, e - 53 + std::countr_zero(m));
}

template <int N>
Rational value_of(const tin::detail::Expansion<N>& e) {
  Rational sum = 0;
  for (int i = 0; i < e.size; ++i) sum += Rational(e.term[i]);
  return sum;
}

// No zeros, increasing magnitude, and each component below the lowest set bit
// of the next: the nonoverlapping property that makes the sign readable from
// the last component.
template <int N>
::testing::AssertionResult well_formed(const tin::detail::Expansion<N>& e) {
  for (int i = 0; i < e.size; ++i) {
    if (e.term[i] == 0.0) return ::testing::AssertionFailure() << "zero component " << i;
    if (i > 0 && !(std::fabs(e.term[i - 1]) < lowest_bit(e.term[i]))) {
      return ::testing::AssertionFailure() << "components " << i - 1 << " and " << i << " overlap";
    }
  }
  return ::testing::AssertionSuccess();
}

double random_double(std::mt19937_64& rng, int min_exp, int max_exp) {
  std::uniform_real_distribution<double> mantissa(0.5, 1.0);
  std::uniform_int_distribution<int> exponent(min_exp, max_exp);
  const double v = std::ldexp(mantissa(rng), exponent(rng));
  return (rng() & 1) ? -v : v;
}

TEST(Expansion, TwoSumAndTwoProductAreExact) {
  std::mt19937_64 rng(1);
  for (int i = 0; i < 20000; ++i) {
    const double a = random_double(rng, -150, 150);
    const double b = random_double(rng, -150, 150);
    double x = 0, y = 0;
    tin::detail::two_sum(a, b, x, y);
    ASSERT_EQ(Rational(x) + Rational(y), Rational(a) + Rational(b));
    ASSERT_EQ(x + y, x);  // y is at most half an ulp of x (a tie rounds back to x)
    tin::detail::two_product(a, b, x, y);
    ASSERT_EQ(Rational(x) + Rational(y), Rational(a) * Rational(b));
    ASSERT_EQ(x + y, x);
    const double big = std::max(std::fabs(a), std::fabs(b)) == std::fabs(a) ? a : b;
    const double small = big == a ? b : a;
    tin::detail::fast_two_sum(big, small, x, y);
    ASSERT_EQ(Rational(x) + Rational(y), Rational(a) + Rational(b));
    const double d = a - b;
    ASSERT_EQ(Rational(d) + Rational(tin::detail::two_diff_tail(a, b, d)),
              Rational(a) - Rational(b));
  }
}

TEST(Expansion, SumsAndScalingsAreExactAndWellFormed) {
  using tin::detail::Expansion;
  std::mt19937_64 rng(2);
  int longest = 0;
  for (int round = 0; round < 2000; ++round) {
    // Expansions of up to eight components built from random doubles of
    // scattered magnitudes, with an exact cancellation along the way.
    auto single = [&](int lo, int hi) {
      Expansion<1> e;
      e.push(random_double(rng, lo, hi));
      return e;
    };
    const auto e2 = tin::detail::fast_expansion_sum(single(-60, 60), single(-60, 60));
    // (3 + 2^-60) - (3 - 2^-70): the threes cancel exactly.
    const auto e4 = tin::detail::fast_expansion_sum(e2, tin::detail::two_two_diff(
                                                            3.0, 0x1p-60, 3.0, -0x1p-70));
    ASSERT_TRUE(well_formed(e4));
    ASSERT_EQ(value_of(e4), value_of(e2) + Rational(0x1p-60) + Rational(0x1p-70));
    auto e8 = tin::detail::fast_expansion_sum(e4, tin::detail::two_by_two(
                                                      random_double(rng, -30, 30), 7.0,
                                                      random_double(rng, -30, 30), 5.0));
    const Rational e8_value = value_of(e8);
    ASSERT_TRUE(well_formed(e8));

    const double b = random_double(rng, -40, 40);
    const auto scaled16 = tin::detail::scale_expansion(e8, b);
    ASSERT_TRUE(well_formed(scaled16));
    ASSERT_EQ(value_of(scaled16), e8_value * Rational(b));
    ASSERT_EQ(scaled16.sign(), sign_of(e8_value * Rational(b)));

    auto minus = e8;
    minus.negate();
    const auto cancelled = tin::detail::fast_expansion_sum(e8, minus);
    ASSERT_EQ(cancelled.size, 0);  // x - x is the empty expansion
    ASSERT_EQ(cancelled.sign(), 0);

    const auto total = tin::detail::fast_expansion_sum(scaled16, e8);
    ASSERT_TRUE(well_formed(total));
    ASSERT_EQ(value_of(total), e8_value * Rational(b) + e8_value);
    ASSERT_EQ(total.sign(), sign_of(value_of(total)));
    ASSERT_EQ(sign_of(total.estimate()), total.sign());
    longest = std::max(longest, total.size);
  }
  EXPECT_GT(longest, 4);
}

TEST(Expansion, EmptyAndZeroInputs) {
  using tin::detail::Expansion;
  Expansion<3> empty;
  Expansion<2> one;
  one.push(0.0);  // dropped
  one.push(1.5);
  EXPECT_EQ(one.size, 1);
  const auto sum = tin::detail::fast_expansion_sum(empty, one);
  EXPECT_EQ(sum.size, 1);
  EXPECT_EQ(sum.term[0], 1.5);
  EXPECT_EQ(tin::detail::fast_expansion_sum(one, empty).term[0], 1.5);
  EXPECT_EQ(tin::detail::scale_expansion(one, 0.0).size, 0);
  EXPECT_EQ(tin::detail::scale_expansion(empty, 2.0).size, 0);
  EXPECT_EQ(tin::detail::two_by_two(3.0, 4.0, 6.0, 2.0).size, 0);
  EXPECT_EQ(empty.estimate(), 0.0);
}

// ---------------------------------------------------------------------------
// The oracle above and the sign conventions of the header, checked against
// CGAL's own filtered predicates on a small integer grid.
TEST(Oracle, AgreesWithCgalKernelConventions) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> coord(-4, 4);  // small grid: many degeneracies
  for (int i = 0; i < 3000; ++i) {
    Point2 p[4];
    for (Point2& q : p) q = {static_cast<double>(coord(rng)), static_cast<double>(coord(rng))};
    const K::Point_2 k[4] = {{p[0].x, p[0].y}, {p[1].x, p[1].y}, {p[2].x, p[2].y},
                             {p[3].x, p[3].y}};
    ASSERT_EQ(exact_orient(p[0], p[1], p[2]),
              static_cast<int>(CGAL::orientation(k[0], k[1], k[2])));
    ASSERT_EQ(exact_incircle(p[0], p[1], p[2], p[3]),
              static_cast<int>(CGAL::side_of_oriented_circle(k[0], k[1], k[2], k[3])));
    ASSERT_EQ(as_int(tin::orient2d(p[0], p[1], p[2])), exact_orient(p[0], p[1], p[2]));
    ASSERT_EQ(as_int(tin::incircle(p[0], p[1], p[2], p[3])),
              exact_incircle(p[0], p[1], p[2], p[3]));
  }
}

// ---------------------------------------------------------------------------
// orient2d.

TEST(Orient2d, SimpleCases) {
  EXPECT_EQ(tin::orient2d({0, 0}, {1, 0}, {0, 1}), Sign::positive);
  EXPECT_EQ(tin::orient2d({0, 0}, {0, 1}, {1, 0}), Sign::negative);
  EXPECT_EQ(tin::orient2d({0, 0}, {1, 1}, {2, 2}), Sign::zero);
  EXPECT_EQ(tin::orient2d({0, 0}, {0, 0}, {3, 7}), Sign::zero);  // repeated point
  EXPECT_EQ(tin::orient2d({1, 2}, {1, 2}, {1, 2}), Sign::zero);
  EXPECT_EQ(-Sign::positive, Sign::negative);
}

// Kettner, Mehlhorn, Pion, Schirra, Yap, "Classroom examples of robustness
// problems in geometric computations": p on a 256 x 256 grid of ulp steps
// above (0.5, 0.5), against the line through (12, 12) and (24, 24). The naive
// determinant, pivoting at p, gets many of these wrong. For a third of the
// grid the cyclic rotations of the arguments are checked too.
TEST(Orient2d, KettnerUlpGridNearHalf) {
  const double u = 0x1p-53;  // ulp of 0.5
  const Point2 q{12, 12};
  const Point2 r{24, 24};
  Checker check;
  for (int i = 0; i < 256; ++i) {
    for (int j = 0; j < 256; ++j) {
      const Point2 p{0.5 + i * u, 0.5 + j * u};
      check.orient(p, q, r);
      if ((i + j) % 3 == 0) {
        check.orient(q, r, p);
        check.orient(r, p, q);
      }
    }
  }
  EXPECT_EQ(check.mismatches(), 0);
  EXPECT_GT(check.naive_wrong(), 1000) << "the grid should defeat the naive formula";
  EXPECT_GT(check.zeros(), 0);  // the diagonal i == j is exactly collinear
  EXPECT_GT(check.nonzeros(), 0);
}

// A point on the segment between two random points, rounded, then moved by a
// few ulps: collinear within rounding, with every sign represented.
std::array<Point2, 3> near_collinear(std::mt19937_64& rng, double offset, double extent) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> nudge(-2, 2);
  const Point2 a{offset + extent * unit(rng), offset + extent * unit(rng)};
  const Point2 b{offset + extent * unit(rng), offset + extent * unit(rng)};
  const double t = unit(rng);
  const Point2 c{ulps(a.x + t * (b.x - a.x), nudge(rng)), ulps(a.y + t * (b.y - a.y), nudge(rng))};
  return {a, b, c};
}

TEST(Orient2d, NearCollinearUnitScale) {
  std::mt19937_64 rng(10);
  Checker check;
  for (int i = 0; i < 20000; ++i) {
    const auto [a, b, c] = near_collinear(rng, 0.0, 1.0);
    check.orient(a, b, c);
  }
  EXPECT_EQ(check.mismatches(), 0);
  EXPECT_GT(check.naive_wrong(), 100);
}

// A triangle on the lattice of doubles near `offset` (spacing g = ulp(offset))
// whose exact determinant is the smallest possible, -1, 0 or +1 times g^2:
// a = random, b = a + v with coprime lattice components up to `extent`, and
// c = a + w with w x v in {-1, 0, 1} from Bezout's identity, moved along v
// to lie between a and b. Such points hug the line far closer than rounding
// noise, so at extents of metres the naive formula's sign is a coin toss.
std::array<Point2, 3> lattice_near_line(std::mt19937_64& rng, double offset, double extent) {
  const double g = ulps(offset, 1) - offset;
  const auto units = static_cast<std::int64_t>(extent / g);
  std::uniform_int_distribution<std::int64_t> coord(0, units);
  std::uniform_int_distribution<std::int64_t> comp(units / 4, units);
  std::int64_t vx = 0, vy = 0, s = 0, t = 0;
  for (;;) {
    vx = comp(rng) * ((rng() & 1) ? 1 : -1);
    vy = comp(rng) * ((rng() & 1) ? 1 : -1);
    // Extended Euclid: s vx + t vy = gcd(vx, vy).
    std::int64_t r0 = vx, r1 = vy, s0 = 1, s1 = 0, t0 = 0, t1 = 1;
    while (r1 != 0) {
      const std::int64_t q = r0 / r1;
      r0 -= q * r1, std::swap(r0, r1);
      s0 -= q * s1, std::swap(s0, s1);
      t0 -= q * t1, std::swap(t0, t1);
    }
    if (r0 == 1 || r0 == -1) {
      s = s0 * r0, t = t0 * r0;  // now s vx + t vy = 1
      break;
    }
  }
  // w = (t, -s) + k v has w.x vy - w.y vx = t vy + s vx = 1; pick the
  // determinant's sign or zero (w = v / 2 rounded would not be collinear).
  const int kind = static_cast<int>(rng() % 3) - 1;
  std::int64_t wx = kind * t, wy = -kind * s;
  if (kind == 0) wx = 2 * vx, wy = 2 * vy;  // beyond b on the line
  const double along = (static_cast<double>(wx) * vx + static_cast<double>(wy) * vy) /
                       (static_cast<double>(vx) * vx + static_cast<double>(vy) * vy);
  if (kind != 0) {
    const auto k = static_cast<std::int64_t>(0.5 - along);  // to the middle of a-b
    wx += k * vx, wy += k * vy;
  }
  const std::int64_t ax = coord(rng), ay = coord(rng);
  auto at = [&](std::int64_t x, std::int64_t y) {
    return Point2{offset + static_cast<double>(x) * g, offset + static_cast<double>(y) * g};
  };
  return {at(ax, ay), at(ax + vx, ay + vy), at(ax + wx, ay + wy)};
}

// UTM-like coordinates: five-million-metre offsets. The differences of such
// coordinates are exact (Sterbenz), so the naive formula can only go wrong
// when the exact determinant is below its rounding error, about 2^-52 times
// the squared edge length: never at millimetre spacing (the determinant is a
// multiple of ulp(5e6)^2, which is larger), but often for edges of metres
// with lattice points hugging the line.
TEST(Orient2d, UtmOffsets) {
  std::mt19937_64 rng(11);
  Checker spaced;
  for (int i = 0; i < 10000; ++i) {
    const auto [a, b, c] = near_collinear(rng, 5.0e6, (i % 2) ? 0.01 : 100.0);
    spaced.orient(a, b, c);
  }
  // Millimetre lattice: collinear in the decimal intent, though the rounded
  // coordinates rarely are.
  for (int i = 0; i < 2000; ++i) {
    const double x0 = 500000.0 + 0.001 * (i % 97);
    const double y0 = 5000000.0 + 0.001 * (i % 89);
    const int k = 1 + i % 7;
    spaced.orient({x0, y0}, {x0 + 0.001 * k, y0 + 0.002 * k}, {x0 + 0.003 * k, y0 + 0.006 * k});
  }
  EXPECT_EQ(spaced.mismatches(), 0);

  Checker hugging;
  for (int i = 0; i < 10000; ++i) {
    const auto [a, b, c] = lattice_near_line(rng, 5.0e6, (i % 2) ? 0.001 : 100.0);
    hugging.orient(a, b, c);
    hugging.orient(b, c, a);
  }
  EXPECT_EQ(hugging.mismatches(), 0);
  EXPECT_GT(hugging.zeros(), 1000);
  EXPECT_GT(hugging.naive_wrong(), 1000);
}

// The same hard configurations at scales from 1e-9 to 1e9 (rescaling rounds,
// so each scale is a new hard case), and under exact power-of-two scalings,
// which must not change the sign at all, far into the range where products
// would underflow or overflow.
TEST(Orient2d, RescaledConfigurations) {
  std::mt19937_64 rng(12);
  Checker check;
  int scaling_mismatches = 0;
  for (int i = 0; i < 2000; ++i) {
    const auto [a, b, c] = near_collinear(rng, 0.25, 1.0);
    for (double s = 1e-9; s < 1e10; s *= 10.0) {
      check.orient(scaled(a, s), scaled(b, s), scaled(c, s));
    }
    const Sign reference = tin::orient2d(a, b, c);
    for (int k = -1070; k <= 1020; k += 53) {
      const double s = std::ldexp(1.0, k);
      const Point2 sa = scaled(a, s), sb = scaled(b, s), sc = scaled(c, s);
      if (scaled(sa, 1 / s) != a || scaled(sb, 1 / s) != b || scaled(sc, 1 / s) != c) continue;
      if (tin::orient2d(sa, sb, sc) != reference) ++scaling_mismatches;
    }
  }
  EXPECT_EQ(check.mismatches(), 0);
  EXPECT_EQ(scaling_mismatches, 0);
  EXPECT_GT(check.naive_wrong(), 100);
}

// Exactly collinear inputs. On a dyadic lattice (p + t v with every
// coordinate exact) the differences are exact, and then so is the naive
// formula's zero: its two products are equal and round alike. Points m 2^e
// (3, 1) on a line through the origin, with exponents e far apart, have
// inexact differences, and there the naive formula breaks the tie.
TEST(Orient2d, ExactlyCollinear) {
  std::mt19937_64 rng(13);
  std::uniform_int_distribution<std::int64_t> wide_base(-(std::int64_t{1} << 40),
                                                        std::int64_t{1} << 40);
  std::uniform_int_distribution<std::int64_t> utm_base(-(1 << 20), 1 << 20);  // +-1 km
  std::uniform_int_distribution<std::int64_t> step(-(1 << 20), 1 << 20);
  std::uniform_int_distribution<int> t(-1000, 1000);
  Checker lattice;
  for (int i = 0; i < 4000; ++i) {
    // Unit scale in steps of 2^-20, or UTM-like in steps of 2^-10 m (about a mm).
    const bool utm = i % 2 == 0;
    const double unit = utm ? 0x1p-10 : 0x1p-20;
    const double offset = utm ? 5.0e6 : 0.0;
    auto& base = utm ? utm_base : wide_base;
    const Point2 p{offset + static_cast<double>(base(rng)) * unit,
                   offset + static_cast<double>(base(rng)) * unit};
    const Point2 v{static_cast<double>(step(rng)) * unit, static_cast<double>(step(rng)) * unit};
    const int t1 = t(rng), t2 = t(rng);
    const Point2 b{p.x + t1 * v.x, p.y + t1 * v.y};
    const Point2 c{p.x + t2 * v.x, p.y + t2 * v.y};
    lattice.orient(p, b, c);
    lattice.orient(c, p, b);
  }
  EXPECT_EQ(lattice.mismatches(), 0);
  EXPECT_EQ(lattice.nonzeros(), 0);

  std::uniform_int_distribution<std::int64_t> mantissa(1, std::int64_t{1} << 50);
  std::uniform_int_distribution<int> exponent(-40, 40);
  Checker through_origin;
  for (int i = 0; i < 4000; ++i) {
    auto on_line = [&] {
      const double m = std::ldexp(static_cast<double>(mantissa(rng)), exponent(rng));
      return (rng() & 1) ? Point2{3 * m, m} : Point2{-3 * m, -m};
    };
    through_origin.orient(on_line(), on_line(), on_line());
  }
  EXPECT_EQ(through_origin.mismatches(), 0);
  EXPECT_EQ(through_origin.nonzeros(), 0);
  EXPECT_GT(through_origin.naive_wrong(), 100) << "the naive formula should break exact ties";
}

// Exact differences whose two products round to the same double but differ
// exactly: a - c = (1 + j 2^-k, 1 + 2j 2^-k), b - c = (1, 1 + j 2^-k) give
// (1 + j 2^-k)^2 - (1 + 2j 2^-k) = j^2 2^-2k, below half an ulp of the
// products for j < 2^(k - 26.5). Scaled, swapped, negated and moved to
// offsets on their own lattice, so the differences stay exact. The sign then
// lies in the products' rounding errors alone.
TEST(Orient2d, ExactDifferencesWhoseProductsRoundEqual) {
  std::mt19937_64 rng(16);
  Checker check;
  int rounded_equal = 0;
  for (int i = 0; i < 4000; ++i) {
    const int k = 27 + static_cast<int>(rng() % 6);
    const double j = static_cast<double>(1 + rng() % (std::uint64_t{1} << (k - 27)));
    const int e = static_cast<int>(rng() % 61) - 30;
    const double p = std::ldexp(1.0 + std::ldexp(j, -k), e), q = std::ldexp(1.0 + std::ldexp(2 * j, -k), e);
    const double one = std::ldexp(1.0, e);
    Point2 u{p, q}, v{one, p};
    if (rng() & 1) u = {u.y, u.x}, v = {v.y, v.x};
    if (rng() & 1) u = {-u.x, -u.y}, v = {-v.x, -v.y};
    const auto offset = [&] {
      return std::ldexp(static_cast<double>(static_cast<std::int64_t>(rng() % (1 << 20)) - (1 << 19)), e - k + 20);
    };
    const Point2 c{offset(), offset()};
    const Point2 a{c.x + u.x, c.y + u.y}, b{c.x + v.x, c.y + v.y};
    ASSERT_EQ(a.x - c.x, u.x);
    ASSERT_EQ(b.y - c.y, v.y);
    if ((a.x - c.x) * (b.y - c.y) == (a.y - c.y) * (b.x - c.x)) ++rounded_equal;
    check.orient(a, b, c);
    check.orient(b, c, a);
    check.orient(b, a, c);
  }
  EXPECT_EQ(check.mismatches(), 0);
  EXPECT_EQ(check.zeros(), 0);
  EXPECT_GT(rounded_equal, 2000) << "the products should mostly round to the same double";
}

TEST(Orient2d, PointsOneUlpApart) {
  std::mt19937_64 rng(14);
  Checker check;
  for (int i = 0; i < 5000; ++i) {
    const double x = random_double(rng, -3, 23), y = random_double(rng, -3, 23);
    const int da = static_cast<int>(rng() % 3) - 1, db = static_cast<int>(rng() % 3) - 1;
    const Point2 a{x, y};
    const Point2 b{ulps(x, 1), ulps(y, da)};
    const Point2 c{ulps(x, db), ulps(y, 1)};
    check.orient(a, b, c);
    // Far point on the line through two neighbours.
    check.orient(a, b, {x + 1024 * (b.x - a.x), y + 1024 * (b.y - a.y)});
  }
  EXPECT_EQ(check.mismatches(), 0);
}

TEST(Orient2d, SignedZeros) {
  const double z[2] = {0.0, -0.0};
  for (const double z1 : z) {
    for (const double z2 : z) {
      for (const double z3 : z) {
        EXPECT_EQ(tin::orient2d({z1, z2}, {z3, 1.0}, {z1, 2.0}), Sign::zero);
        EXPECT_EQ(tin::orient2d({z1, z2}, {1.0, z3}, {z2, 1.0}), Sign::positive);
        EXPECT_EQ(tin::orient2d({z1, z3}, {z2, z1}, {z3, z2}), Sign::zero);
        // Subnormal differences: a product in the filter would underflow.
        EXPECT_EQ(tin::orient2d({z1, 1.0}, {z2, 0x1p-1074}, {0x1p-1074, z3}), Sign::positive);
      }
    }
  }
}

// Swapping two arguments flips the sign, cycling them keeps it, on hard inputs.
TEST(Orient2d, PermutationSymmetry) {
  std::mt19937_64 rng(15);
  int failures = 0;
  for (int i = 0; i < 5000; ++i) {
    const auto [a, b, c] = near_collinear(rng, (i % 2) ? 5.0e6 : 0.0, 1.0);
    const Sign s = tin::orient2d(a, b, c);
    failures += tin::orient2d(b, c, a) != s;
    failures += tin::orient2d(c, a, b) != s;
    failures += tin::orient2d(b, a, c) != -s;
    failures += tin::orient2d(a, c, b) != -s;
    failures += tin::orient2d(c, b, a) != -s;
  }
  EXPECT_EQ(failures, 0);
}

TEST(Orient2d, RandomInputs) {
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Checker check;
  for (int i = 0; i < 10000; ++i) {
    check.orient({unit(rng), unit(rng)}, {unit(rng), unit(rng)}, {unit(rng), unit(rng)});
  }
  // Small integers: collinear triples are frequent.
  std::uniform_int_distribution<int> small(-3, 3);
  for (int i = 0; i < 5000; ++i) {
    auto p = [&] {
      return Point2{static_cast<double>(small(rng)), static_cast<double>(small(rng))};
    };
    check.orient(p(), p(), p());
  }
  EXPECT_EQ(check.mismatches(), 0);
  EXPECT_GT(check.zeros(), 200);
}

// Magnitudes across the whole double range, subnormals and values near the
// overflow threshold included: differences may overflow and products
// underflow, and the answer must still be exact.
TEST(Orient2d, ExtremeMagnitudes) {
  std::mt19937_64 rng(17);
  Checker check;
  for (int i = 0; i < 3000; ++i) {
    auto coord = [&] {
      switch (rng() % 4) {
        case 0: return random_double(rng, -1073, 1024);
        case 1: return random_double(rng, -1073, -1000);  // subnormal or nearly
        case 2: return random_double(rng, 1000, 1024);    // near DBL_MAX
        default: return 0.0;
      }
    };
    check.orient({coord(), coord()}, {coord(), coord()}, {coord(), coord()});
    // Near-collinear at a tiny and at a huge scale.
    const auto [a, b, c] = near_collinear(rng, 0.0, 1.0);
    const double s = (i % 2) ? 0x1p-1040 : 0x1p+1000;
    check.orient(scaled(a, s), scaled(b, s), scaled(c, s));
  }
  const double big = std::numeric_limits<double>::max();
  const double tiny = std::numeric_limits<double>::denorm_min();
  check.orient({-big, -big}, {big, big}, {0, 0});
  check.orient({-big, -big}, {big, big}, {tiny, 0});
  check.orient({-big, -big}, {big, big}, {0, tiny});
  check.orient({-big, big}, {big, -big}, {tiny, tiny});
  check.orient({tiny, 0}, {0, tiny}, {tiny, tiny});
  check.orient({tiny, 0}, {2 * tiny, tiny}, {3 * tiny, 2 * tiny});
  check.orient({tiny, tiny}, {big, big}, {-big, -big});
  EXPECT_EQ(check.mismatches(), 0);
  EXPECT_GT(check.zeros(), 0);
}

// ---------------------------------------------------------------------------
// incircle.

TEST(Incircle, SimpleCases) {
  const Point2 a{1, 0}, b{0, 1}, c{-1, 0};
  EXPECT_EQ(tin::incircle(a, b, c, {0, 0}), Sign::positive);
  EXPECT_EQ(tin::incircle(a, b, c, {0, -1}), Sign::zero);
  EXPECT_EQ(tin::incircle(a, b, c, {2, 2}), Sign::negative);
  EXPECT_EQ(tin::incircle(a, c, b, {0, 0}), Sign::negative);  // clockwise: reversed
  EXPECT_EQ(tin::incircle(a, b, c, a), Sign::zero);          // d on a vertex
  EXPECT_EQ(tin::incircle(a, a, c, {5, 5}), Sign::zero);      // degenerate triangle, repeated point
}

// Every unit square of an integer grid has cocircular corners, in any order.
TEST(Incircle, UnitSquaresAreCocircular) {
  Checker check;
  for (int i = -8; i < 8; ++i) {
    for (int j = -8; j < 8; ++j) {
      std::array<Point2, 4> p = {Point2{double(i), double(j)}, Point2{i + 1.0, double(j)},
                                 Point2{i + 1.0, j + 1.0}, Point2{double(i), j + 1.0}};
      std::sort(p.begin(), p.end(), tin::lexicographically_less);
      do {
        check.incircle(p[0], p[1], p[2], p[3]);
      } while (std::next_permutation(p.begin(), p.end(), tin::lexicographically_less));
    }
  }
  EXPECT_EQ(check.mismatches(), 0);
  EXPECT_EQ(check.nonzeros(), 0);
  EXPECT_EQ(check.cases(), 16 * 16 * 24);
}

// Integer points on x^2 + y^2 = 25 (3-4-5 triangles), scaled by dyadic factors
// and translated by integers: exactly cocircular.
TEST(Incircle, PythagoreanCirclesAreCocircular) {
  const Point2 ring[12] = {{5, 0},  {4, 3},   {3, 4},   {0, 5},  {-3, 4}, {-4, 3},
                           {-5, 0}, {-4, -3}, {-3, -4}, {0, -5}, {3, -4}, {4, -3}};
  std::mt19937_64 rng(20);
  std::uniform_int_distribution<int> pick(0, 11);
  std::uniform_int_distribution<int> shift(-1000000, 1000000);
  Checker check;
  for (int i = 0; i < 3000; ++i) {
    const double s = std::ldexp(1.0, static_cast<int>(rng() % 40) - 20);
    const Point2 t{double(shift(rng)), double(shift(rng))};
    Point2 p[4];
    for (Point2& q : p) {
      const Point2& r = ring[pick(rng)];
      q = {t.x + s * r.x, t.y + s * r.y};
    }
    check.incircle(p[0], p[1], p[2], p[3]);
  }
  EXPECT_EQ(check.mismatches(), 0);
  EXPECT_EQ(check.nonzeros(), 0);
}

// The corners of any axis-aligned rectangle of doubles are exactly cocircular,
// whatever rounding produced them. At UTM offsets the naive formula turns many
// of these exact zeros into signs; moving the fourth corner by an ulp or two
// gives near-cocircular cases of both signs.
TEST(Incircle, RectanglesAndNudgedCornersAtUtmOffsets) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> metres(0.0, 1000.0);
  std::uniform_real_distribution<double> spacing(0.001, 2.0);
  std::uniform_int_distribution<int> nudge(-2, 2);
  Checker exact_ties;
  Checker near_ties;
  for (int i = 0; i < 5000; ++i) {
    const double x0 = 500000.0 + metres(rng), y0 = 5000000.0 + metres(rng);
    const double x1 = x0 + spacing(rng), y1 = y0 + spacing(rng);
    const Point2 a{x0, y0}, b{x1, y0}, c{x1, y1}, d{x0, y1};
    exact_ties.incircle(a, b, c, d);
    exact_ties.incircle(b, d, a, c);
    near_ties.incircle(a, b, c, {ulps(x0, nudge(rng)), ulps(y1, nudge(rng))});
    near_ties.incircle(d, a, b, {ulps(x1, nudge(rng)), ulps(y1, nudge(rng))});
  }
  EXPECT_EQ(exact_ties.mismatches(), 0);
  EXPECT_EQ(exact_ties.nonzeros(), 0);
  EXPECT_GT(exact_ties.naive_wrong(), 100);
  EXPECT_EQ(near_ties.mismatches(), 0);
  EXPECT_GT(near_ties.naive_wrong(), 100);
  EXPECT_GT(near_ties.nonzeros(), 1000);
}

// Rectangles whose corners have very different magnitudes, so that their
// differences are inexact: the exact zero can only come from the last,
// fully exact stage, and nudged corners stress the first-order correction.
TEST(Incircle, RectanglesAcrossMagnitudes) {
  std::mt19937_64 rng(28);
  std::uniform_real_distribution<double> small(0.5, 1.0);
  std::uniform_real_distribution<double> large(8.0, 64.0);
  std::uniform_int_distribution<int> nudge(-1, 1);
  Checker exact_ties;
  Checker near_ties;
  for (int i = 0; i < 2000; ++i) {
    const double x0 = small(rng), y0 = small(rng);
    const double x1 = (i % 2) ? large(rng) : -large(rng), y1 = large(rng);
    const Point2 a{x0, y0}, b{x1, y0}, c{x1, y1}, d{x0, y1};
    exact_ties.incircle(a, b, c, d);
    exact_ties.incircle(d, b, a, c);
    near_ties.incircle(a, b, c, {ulps(x0, nudge(rng)), ulps(y1, nudge(rng))});
    near_ties.incircle(b, c, d, {ulps(x0, nudge(rng)), ulps(y0, nudge(rng))});
  }
  EXPECT_EQ(exact_ties.mismatches(), 0);
  EXPECT_EQ(exact_ties.nonzeros(), 0);
  EXPECT_GT(exact_ties.naive_wrong(), 100);
  EXPECT_EQ(near_ties.mismatches(), 0);
  EXPECT_GT(near_ties.nonzeros(), 1000);
}

// The near-ties of a lattice with rounded coordinates (i / 316: every
// coordinate has 53 significant bits, the differences of nearby points are
// exact and span about 55): the corners of unit cells, cocircular before
// rounding, and cells with a corner moved by an ulp. The exact stages
// decide them with 256-bit integers.
TEST(Incircle, NearTiesOfARoundedLattice) {
  std::mt19937_64 rng(28);
  std::uniform_int_distribution<int> cell(0, 315), nudge(-1, 1), size(1, 3);
  Checker check;
  for (int i = 0; i < 20000; ++i) {
    const int x = cell(rng), y = cell(rng), w = size(rng), h = size(rng);
    auto at = [](int u, int v) { return Point2{u / 316.0, v / 316.0}; };
    std::array<Point2, 4> p = {at(x, y), at(x + w, y), at(x + w, y + h), at(x, y + h)};
    if (i % 2) p[i % 4] = {ulps(p[i % 4].x, nudge(rng)), ulps(p[i % 4].y, nudge(rng))};
    std::shuffle(p.begin(), p.end(), rng);
    check.incircle(p[0], p[1], p[2], p[3]);
  }
  EXPECT_EQ(check.mismatches(), 0);
  EXPECT_GT(check.zeros(), 0);
  EXPECT_GT(check.nonzeros(), 5000);
}

// Rectangles 2^e by a few units (e from 28 to 64), whose exact differences
// span e bits: both integer cases of stage L (below 2^30 and 2^62 units)
// and past them, with the magnitudes at the top of each. The corners are
// cocircular; one moved by a unit, or by 2^(e - 52) along the long side
// where a unit cannot be represented there, is not.
TEST(Incircle, LatticeRectanglesAcrossTheIntegerStages) {
  std::mt19937_64 rng(29);
  Checker check;
  for (int e = 28; e <= 64; ++e) {
    const double width = std::ldexp(1.0, e) - std::ldexp(1.0, std::max(0, e - 52));
    for (const double height : {1.0, 3.0, 5.0}) {
      for (int move = 0; move < 9; ++move) {
        std::array<Point2, 4> p = {Point2{0, 0}, Point2{width, 0}, Point2{width, height}, Point2{0, height}};
        const double step_x = std::ldexp(1.0, std::max(0, e - 52));
        Point2& moved = p[move % 4];
        if (move >= 1) moved.y += (move % 2 ? 1.0 : -1.0);
        if (move >= 5) moved.x += (moved.x == 0 ? 1.0 : step_x) * (move % 3 ? 1.0 : -1.0);
        for (int order = 0; order < 6; ++order) {
          std::shuffle(p.begin(), p.end(), rng);
          check.incircle(p[0], p[1], p[2], p[3]);
          check.incircle({-p[0].x, p[0].y}, {-p[1].x, p[1].y}, {-p[2].x, p[2].y}, {-p[3].x, p[3].y});
        }
      }
    }
  }
  EXPECT_EQ(check.mismatches(), 0);
  EXPECT_GT(check.zeros(), 100);
  EXPECT_GT(check.nonzeros(), 1000);
}

// Four points rounded from a circle, the last moved by a few ulps.
std::array<Point2, 4> near_cocircular(std::mt19937_64& rng, Point2 centre, double radius) {
  std::uniform_real_distribution<double> angle(0.0, 6.283185307179586);
  std::uniform_int_distribution<int> nudge(-2, 2);
  std::array<Point2, 4> p;
  for (Point2& q : p) {
    const double t = angle(rng);
    q = {centre.x + radius * std::cos(t), centre.y + radius * std::sin(t)};
  }
  p[3] = {ulps(p[3].x, nudge(rng)), ulps(p[3].y, nudge(rng))};
  return p;
}

TEST(Incircle, NearCocircular) {
  std::mt19937_64 rng(22);
  Checker check;
  for (int i = 0; i < 10000; ++i) {
    const Point2 centre = (i % 2) ? Point2{0.0, 0.0} : Point2{0.3, -0.7};
    const auto p = near_cocircular(rng, centre, (i % 3) ? 1.0 : 1e-3);
    check.incircle(p[0], p[1], p[2], p[3]);
  }
  for (int i = 0; i < 5000; ++i) {
    const auto p = near_cocircular(rng, {5.0e5, 5.0e6}, (i % 2) ? 0.005 : 50.0);
    check.incircle(p[0], p[1], p[2], p[3]);
  }
  EXPECT_EQ(check.mismatches(), 0);
  EXPECT_GT(check.naive_wrong(), 100);
}

// Near-cocircular configurations at scales 1e-9 .. 1e9, and exact power-of-two
// rescalings (including far past the range of the expansion arithmetic),
// which must leave the sign unchanged.
TEST(Incircle, RescaledConfigurations) {
  std::mt19937_64 rng(23);
  Checker check;
  int scaling_mismatches = 0;
  for (int i = 0; i < 600; ++i) {
    const auto p = near_cocircular(rng, {0.1, 0.2}, 1.0);
    for (double s = 1e-9; s < 1e10; s *= 10.0) {
      check.incircle(scaled(p[0], s), scaled(p[1], s), scaled(p[2], s), scaled(p[3], s));
    }
    const Sign reference = tin::incircle(p[0], p[1], p[2], p[3]);
    for (int k = -1060; k <= 1020; k += 97) {
      const double s = std::ldexp(1.0, k);
      std::array<Point2, 4> q;
      bool exact = true;
      for (int j = 0; j < 4; ++j) {
        q[j] = scaled(p[j], s);
        exact = exact && scaled(q[j], 1 / s) == p[j];
      }
      if (!exact) continue;
      if (tin::incircle(q[0], q[1], q[2], q[3]) != reference) ++scaling_mismatches;
    }
  }
  EXPECT_EQ(check.mismatches(), 0);
  EXPECT_EQ(scaling_mismatches, 0);
  EXPECT_GT(check.naive_wrong(), 50);
}

// Points whose coordinates differ by an ulp: the differences are exact but
// their squares and products need twice the precision.
TEST(Incircle, PointsOneUlpApart) {
  std::mt19937_64 rng(24);
  Checker check;
  for (int i = 0; i < 4000; ++i) {
    const double x = random_double(rng, -3, 23), y = random_double(rng, -3, 23);
    auto near = [&] {
      return Point2{ulps(x, static_cast<int>(rng() % 5) - 2),
                    ulps(y, static_cast<int>(rng() % 5) - 2)};
    };
    check.incircle(near(), near(), near(), near());
  }
  EXPECT_EQ(check.mismatches(), 0);
  EXPECT_GT(check.zeros(), 0);
  EXPECT_GT(check.nonzeros(), 0);
}

TEST(Incircle, SignedZeros) {
  const double z[2] = {0.0, -0.0};
  for (const double z1 : z) {
    for (const double z2 : z) {
      // Corners of the unit square with signed zeros: cocircular.
      EXPECT_EQ(tin::incircle({z1, z2}, {1, z1}, {1, 1}, {z2, 1}), Sign::zero);
      // Centre of the unit circle.
      EXPECT_EQ(tin::incircle({1, z1}, {z2, 1}, {-1, z2}, {z1, z2}), Sign::positive);
      EXPECT_EQ(tin::incircle({z1, z2}, {z2, z1}, {1, 1}, {2, 3}), Sign::zero);
    }
  }
}

// Any transposition of the four points flips the sign: check all 24 orders,
// each against its permutation parity, on hard inputs.
TEST(Incircle, PermutationSymmetry) {
  std::mt19937_64 rng(25);
  int failures = 0;
  for (int i = 0; i < 1500; ++i) {
    const auto p = near_cocircular(rng, (i % 2) ? Point2{5.0e5, 5.0e6} : Point2{0, 0}, 1.0);
    const Sign s = tin::incircle(p[0], p[1], p[2], p[3]);
    std::array<int, 4> order = {0, 1, 2, 3};
    do {
      int inversions = 0;
      for (int x = 0; x < 4; ++x)
        for (int y = x + 1; y < 4; ++y) inversions += order[x] > order[y];
      const Sign expected = (inversions % 2) ? -s : s;
      failures += tin::incircle(p[order[0]], p[order[1]], p[order[2]], p[order[3]]) != expected;
    } while (std::next_permutation(order.begin(), order.end()));
  }
  EXPECT_EQ(failures, 0);
}

TEST(Incircle, RandomInputs) {
  std::mt19937_64 rng(26);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Checker check;
  for (int i = 0; i < 10000; ++i) {
    check.incircle({unit(rng), unit(rng)}, {unit(rng), unit(rng)}, {unit(rng), unit(rng)},
                   {unit(rng), unit(rng)});
  }
  std::uniform_int_distribution<int> small(-3, 3);
  for (int i = 0; i < 5000; ++i) {
    auto p = [&] {
      return Point2{static_cast<double>(small(rng)), static_cast<double>(small(rng))};
    };
    check.incircle(p(), p(), p(), p());
  }
  EXPECT_EQ(check.mismatches(), 0);
  EXPECT_GT(check.zeros(), 200);
}

TEST(Incircle, ExtremeMagnitudes) {
  std::mt19937_64 rng(27);
  Checker check;
  for (int i = 0; i < 1000; ++i) {
    auto coord = [&] {
      switch (rng() % 4) {
        case 0: return random_double(rng, -1073, 1024);
        case 1: return random_double(rng, -1073, -1000);
        case 2: return random_double(rng, 1000, 1024);
        default: return 0.0;
      }
    };
    check.incircle({coord(), coord()}, {coord(), coord()}, {coord(), coord()},
                   {coord(), coord()});
    const auto p = near_cocircular(rng, {0.0, 0.0}, 1.0);
    const double s = (i % 2) ? 0x1p-1040 : 0x1p+1000;
    check.incircle(scaled(p[0], s), scaled(p[1], s), scaled(p[2], s), scaled(p[3], s));
  }
  const double big = std::numeric_limits<double>::max();
  const double tiny = std::numeric_limits<double>::denorm_min();
  check.incircle({tiny, 0}, {0, tiny}, {-tiny, 0}, {0, -tiny});  // cocircular subnormals
  check.incircle({tiny, 0}, {0, tiny}, {-tiny, 0}, {0, 0});
  check.incircle({big, 0}, {0, big}, {-big, 0}, {0, -big});
  check.incircle({big, 0}, {0, big}, {-big, 0}, {tiny, tiny});
  check.incircle({big, big}, {tiny, 0}, {0, tiny}, {0, 0});
  EXPECT_EQ(check.mismatches(), 0);
  EXPECT_GT(check.zeros(), 0);
}

// Non-finite coordinates break the precondition; the predicates answer zero
// rather than misbehave (this also runs under the sanitizers).
TEST(Predicates, NonFiniteInputAnswersZero) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const double bad : {inf, -inf, nan}) {
    EXPECT_EQ(tin::orient2d({bad, 0}, {1, 0}, {0, 1}), Sign::zero);
    EXPECT_EQ(tin::orient2d({0, 0}, {1, bad}, {0, 1}), Sign::zero);
    EXPECT_EQ(tin::incircle({1, 0}, {0, 1}, {-1, 0}, {bad, 0}), Sign::zero);
    EXPECT_EQ(tin::incircle({1, 0}, {0, bad}, {-1, 0}, {0, 0}), Sign::zero);
  }
}

}  // namespace
