// insert_batch() with the arrays taken over (std::vector&&) against the
// copying overload (spans) on the same input: the same vertex slots with the
// same point and elevation, the same live vertices, the same triangles as
// handle triples, the same vertex_of_input and duplicates, for every locate
// method and insertion order, into an empty triangulation and into one that
// has slots already.
#include <gtest/gtest.h>

#include <random>

#include "triangulation_fixtures.hpp"

namespace tin {
namespace {

constexpr LocateMethod kMethods[] = {LocateMethod::history_dag, LocateMethod::bucketing, LocateMethod::walk};
constexpr InsertionOrder kOrders[] = {InsertionOrder::automatic, InsertionOrder::random, InsertionOrder::given,
                                      InsertionOrder::spatial};

void expect_same(const Triangulation& copied, const BatchResult& from_copy, const Triangulation& taken,
                 const BatchResult& from_taken) {
  ASSERT_TRUE(taken.validate().ok);
  ASSERT_EQ(copied.vertex_slot_count(), taken.vertex_slot_count());
  for (std::uint32_t s = 0; s < copied.vertex_slot_count(); ++s) {
    const VertexId v(s);
    // Bit for bit: the coordinates are finite, so == is exact equality.
    ASSERT_EQ(copied.point(v).x, taken.point(v).x) << "slot " << s;
    ASSERT_EQ(copied.point(v).y, taken.point(v).y) << "slot " << s;
    ASSERT_EQ(copied.elevation(v), taken.elevation(v)) << "slot " << s;
    ASSERT_EQ(copied.is_live(v), taken.is_live(v)) << "slot " << s;
  }
  EXPECT_EQ(copied.vertex_count(), taken.vertex_count());
  EXPECT_EQ(copied.finite_triangles(), taken.finite_triangles());
  EXPECT_EQ(from_copy.vertex_of_input, from_taken.vertex_of_input);
  ASSERT_EQ(from_copy.duplicates.size(), from_taken.duplicates.size());
  for (std::size_t k = 0; k < from_copy.duplicates.size(); ++k) {
    EXPECT_EQ(from_copy.duplicates[k].input_index, from_taken.duplicates[k].input_index);
    EXPECT_EQ(from_copy.duplicates[k].kept, from_taken.duplicates[k].kept);
  }
}

// Both overloads on `points` (with `z`, which may be empty) for every method
// and order; `before`, when not empty, is inserted first into both.
void check_both_overloads(const std::vector<Point2>& points, const std::vector<double>& z,
                          const std::vector<Point2>& before = {}) {
  for (LocateMethod method : kMethods) {
    for (InsertionOrder order : kOrders) {
      SCOPED_TRACE(::testing::Message() << "method " << int(method) << ", order " << int(order));
      Options options;
      options.locate = method;
      Triangulation copied(options), taken(options);
      if (!before.empty()) {
        copied.insert_batch(before);
        taken.insert_batch(before);
      }
      const BatchResult from_copy = copied.insert_batch(points, z, order);
      const BatchResult from_taken =
          taken.insert_batch(std::vector<Point2>(points), std::vector<double>(z), order);
      expect_same(copied, from_copy, taken, from_taken);
    }
  }
}

std::vector<double> elevations_for(std::size_t n) {
  std::vector<double> z(n);
  for (std::size_t i = 0; i < n; ++i) z[i] = 0.5 * double(i) - 7.0;
  return z;
}

// A grid with every seventh point and one point three times repeated, shuffled
// so that a repeat is sometimes inserted before its original.
std::vector<Point2> grid_with_repeats() {
  std::vector<Point2> points = testing::integer_grid(30, 30);
  const std::size_t original = points.size();
  for (std::size_t i = 0; i < original; i += 7) points.push_back(points[i]);
  points.push_back(points[100]);
  points.push_back(points[100]);
  std::mt19937_64 random(11);
  std::shuffle(points.begin(), points.end(), random);
  return points;
}

TEST(BatchTakenOver, UniformPoints) {
  const std::vector<Point2> points = testing::uniform_points(3000, 5);
  check_both_overloads(points, elevations_for(points.size()));
  check_both_overloads(points, {});
}

TEST(BatchTakenOver, GridWithRepeatedPoints) {
  const std::vector<Point2> points = grid_with_repeats();
  check_both_overloads(points, elevations_for(points.size()));
}

TEST(BatchTakenOver, CollinearPoints) {
  std::vector<Point2> line;
  for (int i = 0; i < 200; ++i) line.push_back({0.25 * i, 0.5 * i});
  line.push_back(line[17]);
  check_both_overloads(line, elevations_for(line.size()));
  const std::vector<Point2> plus_one = testing::collinear_plus_one(200);
  check_both_overloads(plus_one, elevations_for(plus_one.size()));
}

TEST(BatchTakenOver, AppendsToSlotsIssuedBefore) {
  const std::vector<Point2> before = testing::uniform_points(300, 8);
  std::vector<Point2> points = testing::uniform_points(2000, 9);
  points.push_back(before[3]);  // Repeats a vertex from outside the batch.
  points.push_back(points[40]);
  check_both_overloads(points, elevations_for(points.size()), before);
}

}  // namespace
}  // namespace tin
