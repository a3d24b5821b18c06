// Exact orient2d and incircle after Shewchuk, "Adaptive Precision
// Floating-Point Arithmetic and Fast Robust Geometric Predicates" (1997).
//
// Each predicate runs in stages and stops at the first that can prove the
// sign:
//
//  A. The determinant in plain floating point, accepted when its magnitude
//     exceeds a proven bound on the rounding error. Nearly every call ends
//     here; this is the only code on the common path.
//  B. The determinant of the rounded coordinate differences, computed exactly
//     as an expansion. Its only error left is the rounding of the differences
//     themselves, and when those were exact (the usual case for nearby points,
//     by Sterbenz's lemma) it is already the exact answer.
//  C. B plus a first-order floating-point correction for the rounding of the
//     differences, against a tighter bound.
//  L. Exact differences, before B and before the range check below, which
//     they do not need. For incircle, on a power-of-two lattice of at most
//     2^62 steps: the determinant in 64-, 128- or 256-bit integers (see
//     incircle_on_lattice). For orient2d: the rounded products compared,
//     and on a tie their rounding errors (see orient2d_adaptive).
//  M. (incircle, before B) Inexact differences of coordinates that lie on
//     one power-of-two lattice of at most 2^61 steps, as the coordinates of
//     a unit square or of UTM metres do: the differences of those integers
//     in 64 bits, the determinant in 256 (incircle_on_coordinate_lattice).
//  D. The exact determinant in expansion arithmetic: for orient2d, B plus
//     the exact products involving the rounding errors of the differences;
//     for incircle, recomputed from the coordinates themselves.
//
// The error bounds and the exactness of expansion arithmetic assume that no
// intermediate value overflows or underflows. Stage A checks cheaply that
// none of its own products can underflow (an overflow only produces inf or NaN,
// which never passes its test). Stages B-D run only when every coordinate is
// zero or within a magnitude range for which that is guaranteed (stage L
// checks what it needs itself); any other finite input, however unlikely in
// a terrain, is settled by exact big-integer arithmetic (wide_orient2d,
// wide_incircle), so the signs are exact for all finite doubles.
#include "tin/predicates.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "expansion.hpp"
#include "error_bounds.hpp"
#include "stage_a.hpp"

namespace tin {
namespace {

using detail::Expansion;
using detail::fast_expansion_sum;
using detail::scale_expansion;
using detail::two_by_two;
using detail::two_product;
using detail::two_diff_tail;
using namespace detail::error_bounds;

// Stages B-D: if every coordinate is zero or has magnitude in [2^-k, 2^k],
// every coordinate is a multiple of 2^-(k+52), so every exact intermediate
// value of a degree-n polynomial in them, and every rounded value and rounding
// error of one (rounding preserves such a granularity), is zero or at least
// 2^-n(k+52) in magnitude. For orient2d (degree 2, k = 400) that is 2^-904 and
// its smallest error bound term, kCcwErrBoundC times that, is still above
// 2^-1007; for incircle (degree 4, k = 170) it is 2^-888 and the bounds stay
// above 2^-995: nothing is subnormal. At the top, degree-n values stay below
// about 2^(n(k+1)+8), far from overflow, and splitting (which multiplies by
// 2^27) is safe.
constexpr double kOrientMin = 0x1p-400;
constexpr double kOrientMax = 0x1p+400;
constexpr double kIncircleMin = 0x1p-170;
constexpr double kIncircleMax = 0x1p+170;

// A double's bits but the sign: the magnitude's bits.
constexpr std::uint64_t kMagnitudeBits = ~(std::uint64_t(1) << 63);

bool values_in_range(const double* values, int count, double lo, double hi) {
  // Nonnegative doubles are ordered as their bit patterns, so the test is on
  // the largest and the smallest nonzero magnitude, as integers, without a
  // branch per value. A zero's m - 1 wraps to the largest integer and
  // leaves the smallest alone; NaN's patterns lie above infinity's and fail.
  std::uint64_t largest = 0, smallest_less_one = ~std::uint64_t(0);
  for (int i = 0; i < count; ++i) {
    const std::uint64_t m = std::bit_cast<std::uint64_t>(values[i]) & kMagnitudeBits;
    largest = std::max(largest, m);
    smallest_less_one = std::min(smallest_less_one, m - 1);
  }
  return largest <= std::bit_cast<std::uint64_t>(hi) && smallest_less_one >= std::bit_cast<std::uint64_t>(lo) - 1;
}

bool coordinates_in_range(const Point2* const* points, int count, double lo, double hi) {
  double values[8];
  for (int i = 0; i < count; ++i) values[2 * i] = points[i]->x, values[2 * i + 1] = points[i]->y;
  return values_in_range(values, 2 * count, lo, hi);
}

using detail::sign_of;  // Of a double (stage_a.hpp).

constexpr Sign sign_of(int v) { return static_cast<Sign>(v); }

// ---------------------------------------------------------------------------
// Exact big-integer fallback for coordinates outside the expansion range.
//
// Every nonzero finite double is m * 2^e with an odd integer m, |m| < 2^53,
// and e >= -1074. Dividing all coordinates by 2^e0, the smallest such e among
// them, multiplies a degree-n determinant by the positive 2^(-n e0) and turns
// every coordinate into an integer below 2^2098, so the signs can be computed
// in fixed-width integers: differences below 2^2099 fit 68 limbs of 32 bits,
// degree-2 terms below 2^4200 fit 136, degree-4 terms below 2^8402 fit 272,
// each with room for the sign. Slow (tens of microseconds) but only reachable
// with coordinates below 2^-170 or above 2^170 in magnitude.

template <std::size_t N>
struct Wide {
  std::uint32_t limb[N] = {};  // two's complement, least significant limb first
};

template <std::size_t N>
bool is_negative(const Wide<N>& x) {
  return (x.limb[N - 1] >> 31) != 0;
}

template <std::size_t N>
Wide<N> negated(const Wide<N>& x) {
  Wide<N> r;
  std::uint64_t carry = 1;
  for (std::size_t i = 0; i < N; ++i) {
    const std::uint64_t t = static_cast<std::uint32_t>(~x.limb[i]) + carry;
    r.limb[i] = static_cast<std::uint32_t>(t);
    carry = t >> 32;
  }
  return r;
}

template <std::size_t N>
Wide<N> operator+(const Wide<N>& x, const Wide<N>& y) {
  Wide<N> r;
  std::uint64_t carry = 0;
  for (std::size_t i = 0; i < N; ++i) {
    const std::uint64_t t = std::uint64_t{x.limb[i]} + y.limb[i] + carry;
    r.limb[i] = static_cast<std::uint32_t>(t);
    carry = t >> 32;
  }
  return r;
}

template <std::size_t N>
Wide<N> operator-(const Wide<N>& x, const Wide<N>& y) {
  return x + negated(y);
}

// The full product; the widths are chosen so that it never wraps.
template <std::size_t A, std::size_t B>
Wide<A + B> operator*(const Wide<A>& x, const Wide<B>& y) {
  const bool negative = is_negative(x) != is_negative(y);
  const Wide<A> ux = is_negative(x) ? negated(x) : x;
  const Wide<B> uy = is_negative(y) ? negated(y) : y;
  std::size_t y_used = B;
  while (y_used > 0 && uy.limb[y_used - 1] == 0) --y_used;
  Wide<A + B> r;
  for (std::size_t i = 0; i < A; ++i) {
    if (ux.limb[i] == 0) continue;
    std::uint64_t carry = 0;
    for (std::size_t j = 0; j < y_used; ++j) {
      // At most (2^32-1)^2 + 2 (2^32-1) = 2^64 - 1: no overflow.
      const std::uint64_t t =
          std::uint64_t{ux.limb[i]} * uy.limb[j] + r.limb[i + j] + carry;
      r.limb[i + j] = static_cast<std::uint32_t>(t);
      carry = t >> 32;
    }
    r.limb[i + y_used] = static_cast<std::uint32_t>(carry);
  }
  return negative ? negated(r) : r;
}

template <std::size_t N>
Sign sign_of(const Wide<N>& x) {
  if (is_negative(x)) return Sign::negative;
  for (const std::uint32_t limb : x.limb) {
    if (limb != 0) return Sign::positive;
  }
  return Sign::zero;
}

// v = (negative ? -1 : 1) * magnitude * 2^exponent, magnitude odd (or zero).
struct Dyadic {
  bool negative = false;
  std::uint64_t magnitude = 0;
  int exponent = 0;
};

Dyadic to_dyadic(double v) {
  if (v == 0.0) return {};
  int e = 0;
  const double f = std::frexp(std::fabs(v), &e);  // |v| = f * 2^e, f in [0.5, 1)
  // f has at most 53 significant bits, so scaling it to an integer is exact.
  auto m = static_cast<std::uint64_t>(std::ldexp(f, 53));
  const int zeros = std::countr_zero(m);
  return {v < 0.0, m >> zeros, e - 53 + zeros};
}

// d * 2^-base as a wide integer; base <= d.exponent.
template <std::size_t N>
Wide<N> to_wide(const Dyadic& d, int base) {
  Wide<N> r;
  if (d.magnitude == 0) return r;
  const auto shift = static_cast<std::size_t>(d.exponent - base);
  const std::size_t index = shift / 32;
  const unsigned bit = shift % 32;
  // The 53-bit magnitude shifted by up to 31 bits spans at most three limbs;
  // limbs past the top are zero by the choice of N.
  std::uint64_t acc = (d.magnitude & 0xffffffffu) << bit;
  std::uint64_t high = (d.magnitude >> 32) << bit;
  for (std::size_t k = 0; k < 3 && index + k < N; ++k) {
    r.limb[index + k] = static_cast<std::uint32_t>(acc);
    acc = (acc >> 32) + high;
    high = 0;
  }
  return d.negative ? negated(r) : r;
}

constexpr std::size_t kWideCoordinate = 68;

// The coordinates of the points as wide integers, all divided by the same
// power of two. False if some coordinate is not finite.
template <std::size_t Count>
bool to_wide_points(const Point2* const (&points)[Count], Wide<kWideCoordinate> (&x)[Count],
                    Wide<kWideCoordinate> (&y)[Count]) {
  Dyadic dx[Count];
  Dyadic dy[Count];
  int base = 0;
  bool any = false;
  for (std::size_t i = 0; i < Count; ++i) {
    if (!std::isfinite(points[i]->x) || !std::isfinite(points[i]->y)) return false;
    dx[i] = to_dyadic(points[i]->x);
    dy[i] = to_dyadic(points[i]->y);
    for (const Dyadic* d : {&dx[i], &dy[i]}) {
      if (d->magnitude != 0) {
        base = any ? std::min(base, d->exponent) : d->exponent;
        any = true;
      }
    }
  }
  for (std::size_t i = 0; i < Count; ++i) {
    x[i] = to_wide<kWideCoordinate>(dx[i], base);
    y[i] = to_wide<kWideCoordinate>(dy[i], base);
  }
  return true;
}

// Non-finite input breaks the precondition; answer zero rather than misbehave.
Sign wide_orient2d(const Point2& a, const Point2& b, const Point2& c) {
  const Point2* const points[3] = {&a, &b, &c};
  Wide<kWideCoordinate> x[3];
  Wide<kWideCoordinate> y[3];
  if (!to_wide_points(points, x, y)) return Sign::zero;
  const auto acx = x[0] - x[2];
  const auto bcx = x[1] - x[2];
  const auto acy = y[0] - y[2];
  const auto bcy = y[1] - y[2];
  return sign_of(acx * bcy - acy * bcx);
}

Sign wide_incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const Point2* const points[4] = {&a, &b, &c, &d};
  Wide<kWideCoordinate> x[4];
  Wide<kWideCoordinate> y[4];
  if (!to_wide_points(points, x, y)) return Sign::zero;
  const auto adx = x[0] - x[3];
  const auto bdx = x[1] - x[3];
  const auto cdx = x[2] - x[3];
  const auto ady = y[0] - y[3];
  const auto bdy = y[1] - y[3];
  const auto cdy = y[2] - y[3];
  const auto alift = adx * adx + ady * ady;
  const auto blift = bdx * bdx + bdy * bdy;
  const auto clift = cdx * cdx + cdy * cdy;
  const auto det = alift * (bdx * cdy - cdx * bdy) + blift * (cdx * ady - adx * cdy) +
                   clift * (adx * bdy - bdx * ady);
  return sign_of(det);
}

// ---------------------------------------------------------------------------
// orient2d stages B-D. detsum is stage A's |acx*bcy| + |acy*bcx|, which
// scales all the error bounds. Out of line: the exact differences of
// orient2d_adaptive() below settle most of the calls that get past stage A.
[[gnu::noinline]] Sign orient2d_general(const Point2& a, const Point2& b, const Point2& c, double detsum) {
  const Point2* const points[3] = {&a, &b, &c};
  if (!coordinates_in_range(points, 3, kOrientMin, kOrientMax)) return wide_orient2d(a, b, c);

  const double acx = a.x - c.x;
  const double bcx = b.x - c.x;
  const double acy = a.y - c.y;
  const double bcy = b.y - c.y;

  // B: acx*bcy - acy*bcx exactly.
  const Expansion<4> exact_rounded = two_by_two(acx, bcy, acy, bcx);
  double det = exact_rounded.estimate();
  double errbound = kCcwErrBoundB * detsum;
  if (det > errbound || -det > errbound) return sign_of(det);

  const double acx_tail = two_diff_tail(a.x, c.x, acx);
  const double bcx_tail = two_diff_tail(b.x, c.x, bcx);
  const double acy_tail = two_diff_tail(a.y, c.y, acy);
  const double bcy_tail = two_diff_tail(b.y, c.y, bcy);
  if (acx_tail == 0.0 && acy_tail == 0.0 && bcx_tail == 0.0 && bcy_tail == 0.0) {
    return sign_of(exact_rounded.sign());  // the differences were exact, so B is
  }

  // C: add the terms linear in the tails, computed in floating point.
  errbound = kCcwErrBoundC * detsum + kResultErrBound * std::fabs(det);
  det += (acx * bcy_tail + bcy * acx_tail) - (acy * bcx_tail + bcx * acy_tail);
  if (det > errbound || -det > errbound) return sign_of(det);

  // D: with ax - cx = acx + acx_tail etc., the determinant is
  //   (acx bcy - acy bcx) + (acx_tail bcy - acy_tail bcx)
  //   + (acx bcy_tail - acy bcx_tail) + (acx_tail bcy_tail - acy_tail bcx_tail).
  const auto linear1 = fast_expansion_sum(exact_rounded, two_by_two(acx_tail, bcy, acy_tail, bcx));
  const auto linear2 = fast_expansion_sum(linear1, two_by_two(acx, bcy_tail, acy, bcx_tail));
  const auto full =
      fast_expansion_sum(linear2, two_by_two(acx_tail, bcy_tail, acy_tail, bcx_tail));
  return sign_of(full.sign());
}

// Exact differences (every tie of a lattice, and the close points of
// Sterbenz's lemma) first: the determinant is then the difference of the
// exact products acx*bcy and acy*bcx. Rounding is monotonic, also into the
// subnormals and to infinity, so rounded products that differ are ordered as
// the exact ones are, whatever the magnitudes. Equal ones leave the sign to
// the products' rounding errors, which Two-Product gives exactly when the
// differences are in the range of the stages' argument above (degree 2 in
// them: nothing underflows); a product of zero is then exact too.
// Out of line, as stage A's callers need it (see stage_a.hpp).
[[gnu::noinline]] Sign orient2d_adaptive(const Point2& a, const Point2& b, const Point2& c, double detsum) {
  const double acx = a.x - c.x;
  const double bcx = b.x - c.x;
  const double acy = a.y - c.y;
  const double bcy = b.y - c.y;
  // Non-finite input gives a non-finite or NaN tail, never zero.
  if (two_diff_tail(a.x, c.x, acx) == 0.0 && two_diff_tail(a.y, c.y, acy) == 0.0 &&
      two_diff_tail(b.x, c.x, bcx) == 0.0 && two_diff_tail(b.y, c.y, bcy) == 0.0) {
    const double left = acx * bcy, right = acy * bcx;
    if (left != right) return left > right ? Sign::positive : Sign::negative;
    const double differences[4] = {acx, bcx, acy, bcy};
    if (values_in_range(differences, 4, kOrientMin, kOrientMax)) {
      double product = 0.0, left_error = 0.0, right_error = 0.0;
      two_product(acx, bcy, product, left_error);
      two_product(acy, bcx, product, right_error);
      return left_error > right_error ? Sign::positive : (left_error < right_error ? Sign::negative : Sign::zero);
    }
  }
  return orient2d_general(a, b, c, detsum);
}

// ---------------------------------------------------------------------------
// incircle stages B-D.

// lift * minor, where lift = px^2 + py^2 and minor is an exact expansion:
// minor * px * px + minor * py * py.
template <int N>
Expansion<8 * N> lift_times(const Expansion<N>& minor, double px, double py) {
  return fast_expansion_sum(scale_expansion(scale_expansion(minor, px), px),
                            scale_expansion(scale_expansion(minor, py), py));
}

// D: the determinant from the coordinates themselves, so the inexact
// differences never arise. Expanding the lifted 4x4 determinant
// | x y x^2+y^2 1 | over a, b, c, d along its lift column,
//   incircle = la*O(bcd) - lb*O(acd) + lc*O(abd) - ld*O(abc),
// where l is the lift and O(pqr) = pq + qr + rp is the orientation
// determinant written with the 2x2 minors pq = px*qy - qx*py. Twelve
// components per orientation, 96 per lifted term, 384 in all.
Sign incircle_exact(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const Expansion<4> ab = two_by_two(a.x, b.y, b.x, a.y);
  const Expansion<4> bc = two_by_two(b.x, c.y, c.x, b.y);
  const Expansion<4> cd = two_by_two(c.x, d.y, d.x, c.y);
  const Expansion<4> da = two_by_two(d.x, a.y, a.x, d.y);
  const Expansion<4> ca = two_by_two(c.x, a.y, a.x, c.y);
  const Expansion<4> db = two_by_two(d.x, b.y, b.x, d.y);
  Expansion<4> ac = ca;
  ac.negate();
  Expansion<4> bd = db;
  bd.negate();

  const auto o_bcd = fast_expansion_sum(fast_expansion_sum(bc, cd), db);
  const auto o_acd = fast_expansion_sum(fast_expansion_sum(ac, cd), da);
  const auto o_abd = fast_expansion_sum(fast_expansion_sum(ab, bd), da);
  const auto o_abc = fast_expansion_sum(fast_expansion_sum(ab, bc), ca);

  // The negative terms use -x: (-x)(x) = -x^2.
  const auto ta = scale_expansion(scale_expansion(o_bcd, a.x), a.x);
  const auto ta_y = scale_expansion(scale_expansion(o_bcd, a.y), a.y);
  const auto tb = scale_expansion(scale_expansion(o_acd, b.x), -b.x);
  const auto tb_y = scale_expansion(scale_expansion(o_acd, b.y), -b.y);
  const auto tc = scale_expansion(scale_expansion(o_abd, c.x), c.x);
  const auto tc_y = scale_expansion(scale_expansion(o_abd, c.y), c.y);
  const auto td = scale_expansion(scale_expansion(o_abc, d.x), -d.x);
  const auto td_y = scale_expansion(scale_expansion(o_abc, d.y), -d.y);

  const auto ab_terms =
      fast_expansion_sum(fast_expansion_sum(ta, ta_y), fast_expansion_sum(tb, tb_y));
  const auto cd_terms =
      fast_expansion_sum(fast_expansion_sum(tc, tc_y), fast_expansion_sum(td, td_y));
  return sign_of(fast_expansion_sum(ab_terms, cd_terms).sign());
}

// A signed 256-bit integer: four 64-bit limbs, least significant first, in
// two's complement. Only what stage L's wide case needs.
struct Int256 {
  std::uint64_t limb[4];
};

using Unsigned128 = unsigned __int128;

// x * y, for x and y below 2^127.
Int256 times_wide(Unsigned128 x, Unsigned128 y) {
  const auto x0 = static_cast<std::uint64_t>(x), x1 = static_cast<std::uint64_t>(x >> 64);
  const auto y0 = static_cast<std::uint64_t>(y), y1 = static_cast<std::uint64_t>(y >> 64);
  const Unsigned128 low = Unsigned128(x0) * y0, cross0 = Unsigned128(x0) * y1, cross1 = Unsigned128(x1) * y0;
  const Unsigned128 middle = (low >> 64) + static_cast<std::uint64_t>(cross0) + static_cast<std::uint64_t>(cross1);
  const Unsigned128 high = Unsigned128(x1) * y1 + (cross0 >> 64) + (cross1 >> 64) + (middle >> 64);
  return {{static_cast<std::uint64_t>(low), static_cast<std::uint64_t>(middle), static_cast<std::uint64_t>(high),
           static_cast<std::uint64_t>(high >> 64)}};
}

Int256 negated(const Int256& v) {
  Int256 r;
  unsigned carry = 1;
  for (int i = 0; i < 4; ++i) {
    const Unsigned128 sum = Unsigned128(~v.limb[i]) + carry;
    r.limb[i] = static_cast<std::uint64_t>(sum);
    carry = static_cast<unsigned>(sum >> 64);
  }
  return r;
}

Int256 operator+(const Int256& u, const Int256& v) {
  Int256 r;
  Unsigned128 carry = 0;
  for (int i = 0; i < 4; ++i) {
    const Unsigned128 sum = Unsigned128(u.limb[i]) + v.limb[i] + carry;
    r.limb[i] = static_cast<std::uint64_t>(sum);
    carry = sum >> 64;
  }
  return r;
}

Sign sign_of(const Int256& v) {
  if (v.limb[3] >> 63) return Sign::negative;
  return (v.limb[0] | v.limb[1] | v.limb[2] | v.limb[3]) ? Sign::positive : Sign::zero;
}

// Values below 2^(highest + 1) in magnitude, scaled by 2^(top - highest)
// into `integers`: true when every one is an integer, that is when they are
// all multiples of one power of two spanning at most top bits. The caller
// keeps the scaling exact (nothing scaled into the subnormals). The
// remainders' bits are all zero then (x - x is +0).
template <int Count>
bool scaled_to_integers(const double (&values)[Count], int highest, int top, std::int64_t (&integers)[Count]) {
  const double scale = std::bit_cast<double>(static_cast<std::uint64_t>(1023 + top - highest) << 52);
  std::uint64_t remainders = 0;
  for (int i = 0; i < Count; ++i) {
    const double scaled = values[i] * scale;  // Exact: a power of two.
    integers[i] = static_cast<std::int64_t>(scaled);
    remainders |= std::bit_cast<std::uint64_t>(static_cast<double>(integers[i]) - scaled);
  }
  return remainders == 0;
}

// The exponent of a normal magnitude given as bits: 2^e <= m < 2^(e + 1).
int exponent_of(std::uint64_t magnitude) { return static_cast<int>(magnitude >> 52) - 1023; }

// The in-circle determinant of integer differences adx, ady, bdx, bdy,
// cdx, cdy below 2^62 in magnitude, in 256 bits: lifts and minors below
// 2^125, each lift times minor below 2^250.
Sign lattice_incircle(const std::int64_t (&m)[6]) {
  using Wide128 = __int128;
  const auto lift = [&](int x, int y) { return Wide128(m[x]) * m[x] + Wide128(m[y]) * m[y]; };
  const auto minor = [&](int p, int q, int r, int t) { return Wide128(m[p]) * m[q] - Wide128(m[r]) * m[t]; };
  const auto term = [&](int x, int y, Wide128 minor_value) {
    const Int256 magnitude = times_wide(static_cast<Unsigned128>(lift(x, y)),
                                        static_cast<Unsigned128>(minor_value < 0 ? -minor_value : minor_value));
    return minor_value < 0 ? negated(magnitude) : magnitude;
  };
  return sign_of(term(0, 1, minor(2, 5, 4, 3)) + term(2, 3, minor(4, 1, 0, 5)) + term(4, 5, minor(0, 3, 2, 1)));
}

// Stage M, before B: the coordinates themselves on one power-of-two
// lattice, all eight multiples of 2^(highest - 60) where 2^highest bounds
// their magnitudes. Every double is a multiple of its own ulp, so this holds
// whenever the coordinates' exponents and significant bits span at most 60
// bits together: points of a unit square, or UTM metres at sub-millimetre
// precision, whose differences were rounded (stage L could not take them).
// As integers below 2^61 their differences are exact in 64 bits and below
// 2^62, and the determinant is lattice_incircle()'s. The caller has checked
// the coordinates' range, so the scaling is exact. Returns false when the
// span is wider.
bool incircle_on_coordinate_lattice(const Point2& a, const Point2& b, const Point2& c, const Point2& d,
                                    Sign& sign) {
  const double coordinate[8] = {a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y};
  std::uint64_t largest = 0;
  for (const double v : coordinate) largest = std::max(largest, std::bit_cast<std::uint64_t>(v) & kMagnitudeBits);
  if (largest == 0) {
    sign = Sign::zero;
    return true;
  }
  std::int64_t q[8];
  if (!scaled_to_integers(coordinate, exponent_of(largest), 60, q)) return false;
  const std::int64_t m[6] = {q[0] - q[6], q[1] - q[7], q[2] - q[6], q[3] - q[7], q[4] - q[6], q[5] - q[7]};
  sign = lattice_incircle(m);
  return true;
}

// Stage L, for lattices: when the six differences are exact and are all
// integers times one power of two 2^k, the determinant is an integer in
// units of 2^4k. Below 2^30 in those units it is below 2^124 and computed in
// 128-bit arithmetic; below 2^62, in 256 bits (each lift times minor below
// 2^250). Integer grids and DEM lattices land here on every exact tie (where
// stage A cannot decide), and so do the near-ties of a lattice with rounded
// coordinates (i / 316: 53 significant bits, differences spanning about
// 55), whose differences are exact by Sterbenz's lemma. This costs a few
// multiplications where the expansions of stage B cost about a hundred
// nanoseconds. Returns false (and leaves `sign`) when the input is not such
// a lattice.
// `difference` holds adx, ady, bdx, bdy, cdx, cdy as the caller rounded them.
bool incircle_on_lattice(const Point2& a, const Point2& b, const Point2& c, const Point2& d,
                         const double (&difference)[6], Sign& sign) {
  const double minuend[6] = {a.x, a.y, b.x, b.y, c.x, c.y};
  const double subtrahend[6] = {d.x, d.y, d.x, d.y, d.x, d.y};
  // Magnitudes are ordered as their bits, and a zero of either sign has
  // none of them.
  std::uint64_t tails = 0;    // The rounding errors' bits, together.
  std::uint64_t largest = 0;  // The largest difference's magnitude, as bits.
  std::uint64_t smallest_less_one = ~std::uint64_t(0);  // The smallest nonzero one's, less one (values_in_range).
  for (int i = 0; i < 6; ++i) {
    tails |= std::bit_cast<std::uint64_t>(two_diff_tail(minuend[i], subtrahend[i], difference[i]));
    const std::uint64_t magnitude = std::bit_cast<std::uint64_t>(difference[i]) & kMagnitudeBits;
    largest = std::max(largest, magnitude);
    smallest_less_one = std::min(smallest_less_one, magnitude - 1);
  }
  // A difference was rounded; or the input was not finite (a NaN tail).
  if ((tails & kMagnitudeBits) != 0) return false;
  if (largest == 0) {  // Four equal points.
    sign = Sign::zero;
    return true;
  }
  // Every difference is below 2^(highest + 1), and scaled_to_integers()
  // finds the lattice. A nonzero difference below 2^(highest - 62) spans
  // more than 61 bits with the largest, so none is left that small, and the
  // scaled differences stay far above the subnormals: the scalings are
  // exact, whatever the coordinates' magnitudes (the caller has not checked
  // their range).
  const int highest = exponent_of(largest);
  if (highest < -900 || smallest_less_one < (static_cast<std::uint64_t>(highest - 62 + 1023) << 52) - 1) return false;
  std::int64_t m[6];
  using Wide128 = __int128;
  if (scaled_to_integers(difference, highest, 29, m)) {  // Lifts and minors below 2^61, in 64 bits; each term below 2^122.
    const auto lift = [&](int x, int y) { return m[x] * m[x] + m[y] * m[y]; };
    const auto minor = [&](int p, int q, int r, int t) { return m[p] * m[q] - m[r] * m[t]; };
    const Wide128 det = Wide128(lift(0, 1)) * minor(2, 5, 4, 3) + Wide128(lift(2, 3)) * minor(4, 1, 0, 5) +
                        Wide128(lift(4, 5)) * minor(0, 3, 2, 1);
    sign = det > 0 ? Sign::positive : (det < 0 ? Sign::negative : Sign::zero);
    return true;
  }
  if (!scaled_to_integers(difference, highest, 61, m)) return false;  // More than 61 bits apart.
  sign = lattice_incircle(m);
  return true;
}

// Stages B-D, for what stage L leaves: out of line, so that the lattices'
// calls do not set up the expansions' stack frame.
[[gnu::noinline]] Sign incircle_general(const Point2& a, const Point2& b, const Point2& c, const Point2& d,
                                        double permanent) {
  const Point2* const points[4] = {&a, &b, &c, &d};
  if (!coordinates_in_range(points, 4, kIncircleMin, kIncircleMax)) {
    return wide_incircle(a, b, c, d);
  }

  const double adx = a.x - d.x;
  const double bdx = b.x - d.x;
  const double cdx = c.x - d.x;
  const double ady = a.y - d.y;
  const double bdy = b.y - d.y;
  const double cdy = c.y - d.y;

  Sign on_lattice = Sign::zero;
  if (incircle_on_coordinate_lattice(a, b, c, d, on_lattice)) return on_lattice;

  // B: the determinant of the rounded differences, exactly (at most 96
  // components): sum over the cyclic triples of lift * minor.
  const auto a_term = lift_times(two_by_two(bdx, cdy, cdx, bdy), adx, ady);
  const auto b_term = lift_times(two_by_two(cdx, ady, adx, cdy), bdx, bdy);
  const auto c_term = lift_times(two_by_two(adx, bdy, bdx, ady), cdx, cdy);
  const auto exact_rounded = fast_expansion_sum(fast_expansion_sum(a_term, b_term), c_term);
  double det = exact_rounded.estimate();
  double errbound = kIccErrBoundB * permanent;
  if (det > errbound || -det > errbound) return sign_of(det);

  const double adx_tail = two_diff_tail(a.x, d.x, adx);
  const double bdx_tail = two_diff_tail(b.x, d.x, bdx);
  const double cdx_tail = two_diff_tail(c.x, d.x, cdx);
  const double ady_tail = two_diff_tail(a.y, d.y, ady);
  const double bdy_tail = two_diff_tail(b.y, d.y, bdy);
  const double cdy_tail = two_diff_tail(c.y, d.y, cdy);
  if (adx_tail == 0.0 && bdx_tail == 0.0 && cdx_tail == 0.0 && ady_tail == 0.0 &&
      bdy_tail == 0.0 && cdy_tail == 0.0) {
    return sign_of(exact_rounded.sign());  // the differences were exact, so B is
  }

  // C: add the terms linear in the tails, in floating point. For the a term,
  // lift * minor changes to first order by
  //   lift * d(minor) + 2 (adx adx_tail + ady ady_tail) * minor,
  // and likewise for b and c.
  errbound = kIccErrBoundC * permanent + kResultErrBound * std::fabs(det);
  det += ((adx * adx + ady * ady) *
              ((bdx * cdy_tail + cdy * bdx_tail) - (bdy * cdx_tail + cdx * bdy_tail)) +
          2.0 * (adx * adx_tail + ady * ady_tail) * (bdx * cdy - bdy * cdx)) +
         ((bdx * bdx + bdy * bdy) *
              ((cdx * ady_tail + ady * cdx_tail) - (cdy * adx_tail + adx * cdy_tail)) +
          2.0 * (bdx * bdx_tail + bdy * bdy_tail) * (cdx * ady - cdy * adx)) +
         ((cdx * cdx + cdy * cdy) *
              ((adx * bdy_tail + bdy * adx_tail) - (ady * bdx_tail + bdx * ady_tail)) +
          2.0 * (cdx * cdx_tail + cdy * cdy_tail) * (adx * bdy - ady * bdx));
  if (det > errbound || -det > errbound) return sign_of(det);

  return incircle_exact(a, b, c, d);
}

// Out of line: inlined into stage A (stage_a.hpp), it kept stage A itself
// out of the insertion's loop, 10% more instructions in a bulk build.
[[gnu::noinline]] Sign incircle_adaptive(const Point2& a, const Point2& b, const Point2& c, const Point2& d,
                                         double permanent) {
  const double difference[6] = {a.x - d.x, a.y - d.y, b.x - d.x, b.y - d.y, c.x - d.x, c.y - d.y};
  Sign on_lattice = Sign::zero;
  if (incircle_on_lattice(a, b, c, d, difference, on_lattice)) return on_lattice;
  return incircle_general(a, b, c, d, permanent);
}

}  // namespace

Sign detail::incircle_beyond_stage_a(const Point2& a, const Point2& b, const Point2& c, const Point2& d,
                                     double permanent) {
  return incircle_adaptive(a, b, c, d, permanent);
}

// ---------------------------------------------------------------------------
// Stage A. The comparison is strict, so a zero bound (every product zero)
// claims nothing and a zero determinant is never claimed here: zeros are
// always confirmed by the exact stages.

Sign orient2d(const Point2& a, const Point2& b, const Point2& c) {
  const double acx = a.x - c.x;
  const double bcx = b.x - c.x;
  const double acy = a.y - c.y;
  const double bcy = b.y - c.y;
  const double left = acx * bcy;
  const double right = acy * bcx;
  const double det = left - right;
  const double detsum = std::fabs(left) + std::fabs(right);
  const double errbound = kCcwErrBoundA * detsum;
  const bool underflow_possible =
      tiny(acx, kOrientTinyDifference) || tiny(bcx, kOrientTinyDifference) ||
      tiny(acy, kOrientTinyDifference) || tiny(bcy, kOrientTinyDifference);
  if (std::fabs(det) > errbound && !underflow_possible) return sign_of(det);
  return orient2d_adaptive(a, b, c, detsum);
}

// Stage A is inline (stage_a.hpp), for the insertion's loop.
Sign incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  return detail::incircle_filtered(a, b, c, d);
}

}  // namespace tin
