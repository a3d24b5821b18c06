// Insertion orders for batches: uniformly random, and the biased randomized
// insertion order (BRIO) of Amenta, Choi, Rote, "Incremental constructions con
// BRIO" (2003): each point joins round r with probability 2^-(R-r+1) (half of
// them the last round, a quarter the one before, ...), and each round is
// sorted along a Hilbert curve, so that consecutive points are close (short
// walks, warm caches) while the rounds keep the randomized guarantees.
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

}  // namespace tin
