// Point sets and canonical forms shared by the triangulation tests.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <set>
#include <vector>

#include "tin/triangulation.hpp"

namespace tin::testing {

// Triangles as sorted-rotation triples of input indices, comparable across
// libraries and insertion orders.
using Triple = std::array<std::uint32_t, 3>;

inline Triple canonical(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  // Rotate so the smallest index comes first; orientation is kept.
  if (b < a && b < c) return {b, c, a};
  if (c < a && c < b) return {c, a, b};
  return {a, b, c};
}

// The input index of each vertex handle (the first input point for duplicates).
inline std::vector<std::uint32_t> input_index_of_vertex(const Triangulation& t, const BatchResult& batch) {
  std::vector<std::uint32_t> input(t.vertex_slot_count(), 0xFFFFFFFFu);
  for (std::uint32_t i = static_cast<std::uint32_t>(batch.vertex_of_input.size()); i-- > 0;)
    input[batch.vertex_of_input[i].value()] = i;
  return input;
}

// Our finite triangles in input indices.
inline std::set<Triple> triangle_set(const Triangulation& t, const BatchResult& batch) {
  const auto input = input_index_of_vertex(t, batch);
  std::set<Triple> result;
  for (const auto& tri : t.finite_triangles())
    result.insert(canonical(input[tri[0].value()], input[tri[1].value()], input[tri[2].value()]));
  return result;
}

// Our finite triangles in vertex handles (for points inserted one at a time,
// whose handles count up in insertion order).
inline std::set<Triple> triangle_set(const Triangulation& t) {
  std::set<Triple> result;
  for (const auto& tri : t.finite_triangles())
    result.insert(canonical(tri[0].value(), tri[1].value(), tri[2].value()));
  return result;
}

// The live vertices, in handle order.
inline std::vector<VertexId> live_vertices(const Triangulation& t) {
  std::vector<VertexId> live;
  for (std::uint32_t v = 0; v < t.vertex_slot_count(); ++v)
    if (t.is_live(VertexId(v))) live.push_back(VertexId(v));
  return live;
}

// A triangulation built from one batch, with the batch's result.
struct Built {
  Triangulation tin;
  BatchResult batch;
  std::set<Triple> triangles() const { return triangle_set(tin, batch); }
};

inline Built build(const std::vector<Point2>& points, LocateMethod method,
                   InsertionOrder order = InsertionOrder::automatic, std::uint64_t seed = 7) {
  Options options;
  options.locate = method;
  options.seed = seed;
  Built built{Triangulation(options), {}};
  built.batch = built.tin.insert_batch(points, {}, order);
  return built;
}

inline double uniform01(std::mt19937_64& random) { return double(random() >> 11) * 0x1.0p-53; }

inline std::vector<Point2> uniform_points(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::vector<Point2> points(n);
  for (auto& p : points) p = {uniform01(random), uniform01(random)};
  return points;
}

inline std::vector<Point2> gaussian_points(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::vector<Point2> points(n);
  for (auto& p : points) {
    const double r = std::sqrt(-2.0 * std::log(1.0 - uniform01(random)));
    const double angle = 2.0 * M_PI * uniform01(random);
    p = {0.5 + 0.2 * r * std::cos(angle), 0.5 + 0.2 * r * std::sin(angle)};
  }
  return points;
}

inline std::vector<Point2> clustered_points(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::vector<Point2> centres(8);
  for (auto& c : centres) c = {uniform01(random), uniform01(random)};
  std::vector<Point2> points(n);
  for (auto& p : points) {
    const Point2& c = centres[random() % centres.size()];
    const double r = 0.02 * std::sqrt(-2.0 * std::log(1.0 - uniform01(random)));
    const double angle = 2.0 * M_PI * uniform01(random);
    p = {c.x + r * std::cos(angle), c.y + r * std::sin(angle)};
  }
  return points;
}

inline std::vector<Point2> integer_grid(int columns, int rows, double spacing = 1.0, Point2 origin = {0, 0}) {
  std::vector<Point2> points;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i) points.push_back({origin.x + i * spacing, origin.y + j * spacing});
  return points;
}

// A grid whose coordinates are moved by -1, 0 or +1 ulp at random.
inline std::vector<Point2> ulp_perturbed_grid(int side, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  auto nudge = [&](double v) {
    switch (random() % 3) {
      case 0: return std::nextafter(v, -INFINITY);
      case 1: return std::nextafter(v, INFINITY);
      default: return v;
    }
  };
  std::vector<Point2> points;
  for (auto& p : integer_grid(side, side, 0.1, {1.0, 1.0})) points.push_back({nudge(p.x), nudge(p.y)});
  return points;
}

inline std::vector<Point2> points_on_circle(std::size_t n) {
  // Exactly cocircular: Pythagorean triples scaled onto the circle of radius 5^k.
  std::vector<Point2> points;
  const int r = 5 * 5 * 5 * 5;  // 625 = many Pythagorean representations.
  for (int x = -r; x <= r; ++x) {
    const int y2 = r * r - x * x;
    const int y = static_cast<int>(std::lround(std::sqrt(double(y2))));
    if (y * y != y2) continue;
    points.push_back({double(x), double(y)});
    if (y != 0) points.push_back({double(x), double(-y)});
    if (points.size() >= n) break;
  }
  return points;
}

inline std::vector<Point2> collinear_plus_one(std::size_t n) {
  std::vector<Point2> points;
  for (std::size_t i = 0; i < n; ++i) points.push_back({0.25 * double(i), 0.5 * double(i)});
  points.push_back({3.0, -1.0});
  return points;
}

inline std::vector<std::uint32_t> sorted_by_x(const std::vector<Point2>& points) {
  std::vector<std::uint32_t> order(points.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return points[a].x < points[b].x; });
  return order;
}

inline std::vector<Point2> permuted(const std::vector<Point2>& points, const std::vector<std::uint32_t>& order) {
  std::vector<Point2> result;
  for (auto i : order) result.push_back(points[i]);
  return result;
}

}  // namespace tin::testing
