// Finding repeated keys and repeated (x, y) in a large point set in linear
// time with one flat table of indices (open addressing), instead of a
// node-based hash map that allocates once per point.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "tin/point.hpp"
#include "tin_editing/editable_tin.hpp"

namespace tin::editing {

// For each point, how many points before it have exactly its (x, y): 0 for
// the first at a place, 1 for the second, ...
std::vector<std::uint32_t> occurrence_numbers(std::span<const Point2> points);

// The first pair (earlier, later) of indices whose keys are equal, if any.
std::optional<std::pair<std::size_t, std::size_t>> first_repeated_key(std::span<const KeyedPoint> points);

}  // namespace tin::editing
