// Insertion orders for batches: uniformly random, and the biased randomized
// insertion order (BRIO) of Amenta, Choi, Rote, "Incremental constructions con
// BRIO" (2003), with samples of one eighth instead of the paper's half: each
// point joins round r with probability 7/8 * 8^-(R-r) (7/8 of them the last
// round, 7/64 the one before, ...; round 0 takes what is left), and each
// round is sorted along a Hilbert curve, so that consecutive points are close
// (short walks, warm caches) while the rounds (the points up to each one a
// random sample of those up to the next) keep the randomized guarantees.
#pragma once

#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "tin/point.hpp"

namespace tin {

// A uniformly random permutation of 0..n-1 (Fisher-Yates, portable bounded draws).
std::vector<std::uint32_t> random_order(std::size_t n, std::mt19937_64& random);

// BRIO over the given points: a permutation of their indices. Linear time
// (one pass for the keys, three counting passes to sort them).
std::vector<std::uint32_t> brio_order(std::span<const Point2> points, std::mt19937_64& random);
// BRIO over the points of `subset` (indices into `points`): those indices, reordered.
std::vector<std::uint32_t> brio_order(std::span<const Point2> points, std::vector<std::uint32_t> subset,
                                      std::mt19937_64& random);

// The curve the rounds are sorted along: 2^kHilbertOrder cells a side.
inline constexpr int kHilbertOrder = 14;
// The distance of cell (x, y), each below 2^kHilbertOrder, along that
// Hilbert curve, as brio_order computes it.
std::uint32_t hilbert_distance(std::uint32_t x, std::uint32_t y);

}  // namespace tin
