// The canonical triangle order of the mesh writers (cli/canonical_triangles.hpp):
// every finite triangle exactly once, counter-clockwise from its least output
// index, sorted by that index and then by the next, from slots taken over
// from the triangulation; the same list for a build on one thread or two and
// after edits. The mesh handed to the writers (cli/mesh_export.hpp). And
// the chunks the writers gather on two threads (cli/chunks_in_order.hpp),
// handed over in order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "canonical_triangles.hpp"
#include "chunks_in_order.hpp"
#include "mesh_export.hpp"
#include "triangulation_fixtures.hpp"

namespace tin {
namespace {

using Triangles = std::vector<std::array<std::uint32_t, 3>>;

// The list of `tin`, taken over; output index k is order[k].
Triangles canonical(Triangulation&& tin, const std::vector<VertexId>& order) {
  std::vector<std::uint32_t> index(tin.vertex_slot_count(), 0);
  for (std::size_t k = 0; k < order.size(); ++k) index[order[k].value()] = std::uint32_t(k);
  const cli::CanonicalTriangles sorted(Triangulation::into_arrays(std::move(tin)).triangles, index, order.size());
  Triangles triangles;
  sorted.each_block([&](cli::CanonicalTriangles::Block block) {
    EXPECT_FALSE(block.empty());
    EXPECT_LE(block.size(), 4096u);
    triangles.insert(triangles.end(), block.begin(), block.end());
  });
  EXPECT_EQ(sorted.size(), triangles.size());
  return triangles;
}

// Output index k is the k-th distinct input point.
std::vector<VertexId> input_order(const Triangulation& tin, const BatchResult& batch) {
  std::vector<VertexId> order;
  std::vector<bool> seen(tin.vertex_slot_count(), false);
  for (VertexId v : batch.vertex_of_input)
    if (!seen[v.value()]) seen[v.value()] = true, order.push_back(v);
  return order;
}

// The canonical list by its definition: each finite triangle rotated to
// start from its least index, the set ordered (the second index decides
// among triangles of one least index, so the third never does).
Triangles expected_list(const Triangulation& tin, const std::vector<VertexId>& order) {
  std::vector<std::uint32_t> index(tin.vertex_slot_count(), 0);
  for (std::size_t k = 0; k < order.size(); ++k) index[order[k].value()] = std::uint32_t(k);
  std::set<testing::Triple> rotated;
  for (const auto& t : tin.finite_triangles()) {
    std::array<std::uint32_t, 3> mapped{index[t[0].value()], index[t[1].value()], index[t[2].value()]};
    std::rotate(mapped.begin(), std::min_element(mapped.begin(), mapped.end()), mapped.end());
    rotated.insert(mapped);
  }
  return Triangles(rotated.begin(), rotated.end());
}

TEST(CanonicalTriangles, SortedWhereTheSlotsLie) {
  for (std::size_t n : {3u, 4u, 100u, 5000u, 20000u}) {
    const std::vector<Point2> points = testing::uniform_points(n, 3);
    Triangulation tin;
    const BatchResult batch = tin.insert_batch(points);
    const std::vector<VertexId> order = input_order(tin, batch);
    const Triangles expected = expected_list(tin, order);
    ASSERT_EQ(expected.size(), tin.finite_triangle_count());
    const std::set<testing::Triple> by_input = testing::triangle_set(tin, batch);
    const Triangles triangles = canonical(std::move(tin), order);
    EXPECT_EQ(triangles, expected) << n << " points";
    // Without duplicates the output indices are the input's.
    EXPECT_EQ(std::set<testing::Triple>(triangles.begin(), triangles.end()), by_input) << n << " points";
    for (std::size_t k = 1; k < triangles.size(); ++k)
      ASSERT_LT((std::array{triangles[k - 1][0], triangles[k - 1][1]}), (std::array{triangles[k][0], triangles[k][1]}));
    EXPECT_EQ(tin.vertex_slot_count(), 0u);  // Taken over: left empty.
  }
}

// After edits: dead slots and free ones among the live, removed vertices
// without an output index, and any order of the live vertices.
TEST(CanonicalTriangles, AfterRemovalsAndInsertions) {
  const std::vector<Point2> points = testing::uniform_points(3000, 8);
  Triangulation tin;
  tin.insert_batch(points);
  for (std::uint32_t v = 0; v < 3000; v += 3) ASSERT_TRUE(tin.remove(VertexId(v)));
  for (const Point2 p : testing::uniform_points(500, 9)) ASSERT_TRUE(tin.insert(p).inserted);
  std::vector<VertexId> order;
  for (std::uint32_t v = tin.vertex_slot_count(); v-- > 0;)
    if (tin.is_live(VertexId(v))) order.push_back(VertexId(v));
  std::mt19937_64 random(5);
  std::shuffle(order.begin(), order.end(), random);
  const Triangles expected = expected_list(tin, order);
  EXPECT_EQ(canonical(std::move(tin), order), expected);
}

// A least index with more triangles than a block: the centre of a circle,
// first in the output, has one per point on it.
TEST(CanonicalTriangles, ALeastIndexWithThousandsOfTriangles) {
  std::vector<Point2> points = {{0, 0}};
  for (int k = 0; k < 9000; ++k) points.push_back({std::cos(k * 0.000698), std::sin(k * 0.000698)});
  Triangulation tin;
  const BatchResult batch = tin.insert_batch(points);
  const std::vector<VertexId> order = input_order(tin, batch);
  const Triangles expected = expected_list(tin, order);
  ASSERT_GT(std::count_if(expected.begin(), expected.end(), [](const auto& t) { return t[0] == 0; }), 8000);
  EXPECT_EQ(canonical(std::move(tin), order), expected);
}

// A grid (cocircular everywhere) built on one thread and on two: the slots
// differ, the list does not.
TEST(CanonicalTriangles, GridAndHalvesGiveTheSameList) {
  std::vector<Point2> grid = testing::integer_grid(200, 200);
  std::mt19937_64 random(4);
  std::shuffle(grid.begin(), grid.end(), random);
  Options one, two;
  one.locate = two.locate = LocateMethod::walk;
  one.max_versions = two.max_versions = 0;
  one.record_changes = two.record_changes = false;
  two.build_threads = 2;
  Triangulation serial(one), halves(two);
  const BatchResult serial_batch = serial.insert_batch(grid), halves_batch = halves.insert_batch(grid);
  ASSERT_GT(halves.statistics().seam_points, 0u);
  const std::vector<VertexId> serial_order = input_order(serial, serial_batch);
  const std::vector<VertexId> halves_order = input_order(halves, halves_batch);
  const Triangles expected = expected_list(serial, serial_order);
  EXPECT_EQ(canonical(std::move(serial), serial_order), expected);
  EXPECT_EQ(canonical(std::move(halves), halves_order), expected);
}

// The mesh the writers take (cli/mesh_export.hpp): vertex k is order[k]'s
// point and elevation, bit for bit, and the triangles are the canonical
// list, its output indices scattered and its vertices gathered on two
// threads; elevations from z_of_vertex when given.
TEST(TriangulationMesh, TheVerticesInOrderAndTheCanonicalList) {
  const std::vector<Point2> points = testing::uniform_points(70000, 12);
  std::vector<double> z(points.size());
  for (std::size_t i = 0; i < z.size(); ++i) z[i] = std::ldexp(double(i), -20) - 1.0 / 3;
  Triangulation tin;
  const BatchResult batch = tin.insert_batch(points, z);
  std::vector<VertexId> order = input_order(tin, batch);
  std::mt19937_64 random(6);
  std::shuffle(order.begin(), order.end(), random);
  const Triangles expected = expected_list(tin, order);
  std::vector<std::array<double, 3>> expected_vertices;
  std::vector<double> z_of_vertex(tin.vertex_slot_count());
  for (const VertexId v : order) {
    expected_vertices.push_back({tin.point(v).x, tin.point(v).y, tin.elevation(v)});
    z_of_vertex[v.value()] = -tin.elevation(v);
  }
  Triangulation twin;
  twin.insert_batch(points, z);
  for (const bool own_z : {true, false}) {
    const cli::TriangulationMesh mesh(std::move(own_z ? tin : twin), order,
                                      own_z ? std::span<const double>() : z_of_vertex);
    std::vector<std::array<double, 3>> vertices;
    mesh.each_vertex_block([&](io::MeshSource::VertexBlock block) { vertices.insert(vertices.end(), block.begin(), block.end()); });
    Triangles triangles;
    mesh.each_triangle_block([&](io::MeshSource::TriangleBlock block) { triangles.insert(triangles.end(), block.begin(), block.end()); });
    ASSERT_EQ(vertices.size(), expected_vertices.size());
    for (std::size_t k = 0; k < vertices.size(); ++k) {
      ASSERT_EQ(vertices[k][0], expected_vertices[k][0]) << k;
      ASSERT_EQ(vertices[k][1], expected_vertices[k][1]) << k;
      ASSERT_EQ(vertices[k][2], own_z ? expected_vertices[k][2] : -expected_vertices[k][2]) << k;
    }
    EXPECT_EQ(mesh.vertex_count(), order.size());
    EXPECT_EQ(mesh.triangle_count(), expected.size());
    EXPECT_EQ(triangles, expected);
  }
}

TEST(ChunksInOrder, EveryChunkOnceInOrder) {
  for (std::size_t count : {0u, 1u, 2u, 5u, 64u, 1000u})
    for (std::size_t chunk : {1u, 2u, 3u, 7u, 64u, 5000u}) {
      std::vector<std::size_t> seen;
      cli::chunks_in_order<std::vector<std::size_t>>(
          count, chunk,
          [](std::size_t low, std::size_t high, std::vector<std::size_t>& out) {
            out.clear();
            for (std::size_t k = low; k < high; ++k) out.push_back(k);
          },
          [&](const std::vector<std::size_t>& block) {
            EXPECT_FALSE(block.empty());
            EXPECT_LE(block.size(), chunk);
            seen.insert(seen.end(), block.begin(), block.end());
          });
      std::vector<std::size_t> all(count);
      for (std::size_t k = 0; k < count; ++k) all[k] = k;
      EXPECT_EQ(seen, all) << count << " in chunks of " << chunk;
    }
}

}  // namespace
}  // namespace tin
