#include "tin_editing/repeats.hpp"

#include <bit>
#include <cstring>
#include <functional>
#include <string_view>

namespace tin::editing {
namespace {

constexpr std::uint32_t kEmpty = 0xFFFFFFFFu;

// A power of two at least twice the count, so probes stay short.
std::size_t table_size(std::size_t count) { return std::bit_ceil(std::max<std::size_t>(2 * count, 16)); }

std::uint64_t mix(std::uint64_t h) {  // A 64-bit finalizer (splitmix64's), so near coordinates spread.
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9ull;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebull;
  return h ^ (h >> 31);
}

std::uint64_t hash_of(const Point2& p) {
  // +0 and -0 are the same point: hash them alike.
  const double x = p.x == 0 ? 0.0 : p.x, y = p.y == 0 ? 0.0 : p.y;
  return mix(std::bit_cast<std::uint64_t>(x) * 31 + std::bit_cast<std::uint64_t>(y));
}

}  // namespace

std::vector<std::uint32_t> occurrence_numbers(std::span<const Point2> points) {
  std::vector<std::uint32_t> occurrence(points.size(), 0);
  const std::size_t mask = table_size(points.size()) - 1;
  std::vector<std::uint32_t> table(mask + 1, kEmpty);  // Index of the latest point at a place.
  for (std::uint32_t i = 0; i < points.size(); ++i) {
    for (std::size_t slot = hash_of(points[i]) & mask;; slot = (slot + 1) & mask) {
      if (table[slot] == kEmpty) {
        table[slot] = i;
        break;
      }
      if (points[table[slot]] == points[i]) {
        occurrence[i] = occurrence[table[slot]] + 1;
        table[slot] = i;
        break;
      }
    }
  }
  return occurrence;
}

std::optional<std::pair<std::size_t, std::size_t>> first_repeated_key(std::span<const KeyedPoint> points) {
  const std::size_t mask = table_size(points.size()) - 1;
  std::vector<std::uint32_t> table(mask + 1, kEmpty);
  const std::hash<std::string_view> hash;
  for (std::uint32_t i = 0; i < points.size(); ++i) {
    const std::string_view key = points[i].key.view();
    for (std::size_t slot = mix(hash(key)) & mask;; slot = (slot + 1) & mask) {
      if (table[slot] == kEmpty) {
        table[slot] = i;
        break;
      }
      if (points[table[slot]].key.view() == key) return std::pair<std::size_t, std::size_t>(table[slot], i);
    }
  }
  return std::nullopt;
}

}  // namespace tin::editing
