#include "spatial_order.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <numeric>

namespace tin {
namespace {

// A draw in [0, bound) without modulo bias (Lemire's multiply-shift with rejection).
std::uint64_t bounded(std::mt19937_64& random, std::uint64_t bound) {
  for (;;) {
    const unsigned __int128 product = static_cast<unsigned __int128>(random()) * bound;
    const auto low = static_cast<std::uint64_t>(product);
    if (low >= (0 - bound) % bound) return static_cast<std::uint64_t>(product >> 64);
  }
}

constexpr int kCurveOrder = kHilbertOrder;  // 16384 x 16384 cells: ample for 10^7 points.

// The Hilbert curve's digits, two levels at a time. At each level the
// remaining lower bits are seen through a transform of the cell: the two
// coordinates swapped or not, and both complemented or not (they commute), 4
// states. One level: with (x', y') the transformed bits, the digit is
// (3x') ^ y', and when y' is 0 the transform gains a swap, and a complement
// when x' is 1 (the quadrant is reflected so the curve stays continuous).
// Table lookups instead of those branches: they are taken at random, and
// their mispredictions cost more than the rest of the sort.
struct HilbertStep {
  std::uint8_t digits;  // Two levels: 4 bits.
  std::uint8_t state;
};

constexpr std::array<HilbertStep, 4 * 16> hilbert_steps() {
  std::array<HilbertStep, 4 * 16> table{};
  for (unsigned state = 0; state < 4; ++state)
    for (unsigned cell = 0; cell < 16; ++cell) {
      // cell: x's two bits (high level first) in bits 3 and 1, y's in bits 2 and 0.
      unsigned s = state & 1u, c = state >> 1, digits = 0;
      for (int level = 1; level >= 0; --level) {
        const unsigned bx = (cell >> (2 * level + 1)) & 1u, by = (cell >> (2 * level)) & 1u;
        unsigned x = s ? by : bx, y = s ? bx : by;
        x ^= c, y ^= c;
        digits = (digits << 2) | ((3 * x) ^ y);
        if (y == 0) c ^= x, s ^= 1u;
      }
      table[state * 16 + cell] = {static_cast<std::uint8_t>(digits), static_cast<std::uint8_t>(s | c << 1)};
    }
  return table;
}

constexpr std::array<HilbertStep, 4 * 16> kHilbertSteps = hilbert_steps();

// The kCurveOrder low bits of v moved to the even bit positions.
constexpr std::uint32_t spread_bits(std::uint32_t v) {
  static_assert(kCurveOrder <= 16);
  v &= (1u << kCurveOrder) - 1;
  v = (v | (v << 8)) & 0x00FF00FFu;
  v = (v | (v << 4)) & 0x0F0F0F0Fu;
  v = (v | (v << 2)) & 0x33333333u;
  v = (v | (v << 1)) & 0x55555555u;
  return v;
}

// Distance of cell (x, y) along the Hilbert curve of order kCurveOrder. The
// bits of x and y interleaved once (x's above y's at each level) give each
// pair of levels' table index as four consecutive bits, instead of eight
// shifts and masks a pair: the same index on all 2^28 cells (checked
// against the loop that picked the bits one by one), and 1.4% fewer
// instructions in a bulk build.
std::uint32_t hilbert_index(std::uint32_t x, std::uint32_t y) {
  static_assert(kCurveOrder % 2 == 0);
  const std::uint32_t interleaved = spread_bits(x) << 1 | spread_bits(y);
  std::uint32_t d = 0;
  unsigned state = 0;
  for (int shift = 2 * kCurveOrder - 4; shift >= 0; shift -= 4) {
    const HilbertStep step = kHilbertSteps[state * 16 + (interleaved >> shift & 15u)];
    d = (d << 4) | step.digits;
    state = step.state;
  }
  return d;
}

}  // namespace

std::uint32_t hilbert_distance(std::uint32_t x, std::uint32_t y) { return hilbert_index(x, y); }

std::vector<std::uint32_t> random_order(std::size_t n, std::mt19937_64& random) {
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  for (std::size_t i = n; i > 1; --i) std::swap(order[i - 1], order[bounded(random, i)]);
  return order;
}

namespace {

// BRIO of `count` points, point k being point_of(k): the permutation of 0 .. count - 1.
template <class PointOf>
std::vector<std::uint32_t> brio_of(std::size_t count, PointOf point_of, std::mt19937_64& random) {
  const std::size_t n = count;
  std::vector<std::uint32_t> order(n);
  if (n == 0) return order;
  double min_x = point_of(0).x, max_x = min_x, min_y = point_of(0).y, max_y = min_y;
  for (std::size_t k = 0; k < n; ++k) {
    const Point2& p = point_of(k);
    min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
  }
  // One scale for both axes keeps the curve's cells square.
  const double extent = std::max(max_x - min_x, max_y - min_y);
  const double cells = double((1u << kCurveOrder) - 1);
  const double scale = extent > 0 && std::isfinite(extent) ? cells / extent : 0.0;
  auto cell = [&](double v, double lo) { return static_cast<std::uint32_t>(std::clamp((v - lo) * scale, 0.0, cells)); };

  // Rounds 0..last, each eight times the one before (the last holds 7/8 of
  // the points); the first holds fewer than 256 points. Eight rather than
  // the paper's two (CGAL's spatial sort takes four): at 10^6 uniform points
  // the simulated last-level read misses of a bulk build fell by 17% and its
  // instructions changed by 0.2% (bench/README.md, session 21), likely
  // because the triangles of earlier rounds, which a round's walk and swaps
  // visit, then lie in fewer and longer runs of memory.
  int last = 0;
  while ((n >> (3 * last + 7)) > 1) ++last;
  // Sort key: round (5 bits) then curve index (28 bits), above the 31-bit point index.
  std::vector<std::uint64_t> items(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& p = point_of(i);
    // P(level >= k) = 8^-k: three trailing zero bits a level.
    const int level = std::min(last, std::countr_zero(random() | (std::uint64_t(1) << 62)) / 3);
    const std::uint64_t round = static_cast<std::uint64_t>(last - level);
    const std::uint64_t curve = hilbert_index(cell(p.x, min_x), cell(p.y, min_y));
    items[i] = (round << 59) | (curve << 31) | i;
  }
  // Least-significant-digit radix sort on the 33 key bits: three stable passes of 11 bits.
  std::vector<std::uint64_t> buffer(n);
  for (int shift = 31; shift < 64; shift += 11) {
    std::uint32_t count[2049] = {};
    for (std::uint64_t item : items) ++count[((item >> shift) & 2047) + 1];
    for (int b = 1; b <= 2048; ++b) count[b] += count[b - 1];
    for (std::uint64_t item : items) buffer[count[(item >> shift) & 2047]++] = item;
    items.swap(buffer);
  }
  for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<std::uint32_t>(items[i] & 0x7FFFFFFFu);
  return order;
}

}  // namespace

std::vector<std::uint32_t> brio_order(std::span<const Point2> points, std::mt19937_64& random) {
  return brio_of(points.size(), [&](std::size_t k) -> const Point2& { return points[k]; }, random);
}

std::vector<std::uint32_t> brio_order(std::span<const Point2> points, std::vector<std::uint32_t> subset,
                                      std::mt19937_64& random) {
  const std::vector<std::uint32_t> order =
      brio_of(subset.size(), [&](std::size_t k) -> const Point2& { return points[subset[k]]; }, random);
  std::vector<std::uint32_t> result(subset.size());
  for (std::size_t k = 0; k < order.size(); ++k) result[k] = subset[order[k]];
  return result;
}

}  // namespace tin
