// Deletion, versions and reorganization (paper Sections 3 and 4): validity
// after every step, the reverse-order property, exact restores, and CGAL's
// triangulation of the live set at checkpoints.
#include <gtest/gtest.h>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <map>

#include "triangulation_fixtures.hpp"

namespace tin {
namespace {

constexpr LocateMethod kMethods[] = {LocateMethod::history_dag, LocateMethod::bucketing, LocateMethod::walk};

// The TIN as a set of coordinate triples: comparable across handles and slots.
using PointTriple = std::array<std::pair<double, double>, 3>;
std::set<PointTriple> geometry(const Triangulation& t) {
  std::set<PointTriple> result;
  for (const auto& tri : t.finite_triangles()) {
    std::array<std::pair<double, double>, 3> p;
    for (int i = 0; i < 3; ++i) p[i] = {t.point(tri[i]).x, t.point(tri[i]).y};
    std::rotate(p.begin(), std::min_element(p.begin(), p.end()), p.end());
    result.insert(p);
  }
  return result;
}

std::set<PointTriple> cgal_geometry(const std::vector<Point2>& points) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  CGAL::Delaunay_triangulation_2<Kernel> dt;
  for (const Point2& p : points) dt.insert({p.x, p.y});
  std::set<PointTriple> result;
  for (auto f : dt.finite_face_handles()) {
    std::array<std::pair<double, double>, 3> p;
    for (int i = 0; i < 3; ++i) p[i] = {f->vertex(i)->point().x(), f->vertex(i)->point().y()};
    std::rotate(p.begin(), std::min_element(p.begin(), p.end()), p.end());
    result.insert(p);
  }
  return result;
}

std::vector<Point2> live_points(const Triangulation& t) {
  std::vector<Point2> points;
  for (std::uint32_t v = 0; v < t.vertex_slot_count(); ++v)
    if (t.is_live(VertexId(v))) points.push_back(t.point(VertexId(v)));
  return points;
}

Triangulation make(LocateMethod method, bool reorganize = true, std::uint64_t seed = 1) {
  Options options;
  options.locate = method;
  options.seed = seed;
  options.reorganize = reorganize;
  return Triangulation(options);
}

// A swap's edges as unordered pairs: which way round an edge is named is not
// part of the order of swaps.
Change normalized(Change change) {
  auto& v = change.vertices;
  if (change.kind == Change::Kind::flip) {
    if (v[1] < v[0]) std::swap(v[0], v[1]);
    if (v[3] < v[2]) std::swap(v[2], v[3]);
  }
  return change;
}

void expect_valid(const Triangulation& t) {
  const ValidationReport report = t.validate();
  ASSERT_TRUE(report.ok) << report.problems.front();
}

TEST(Removal, EveryVertexOneByOneDownToEmpty) {
  const std::vector<std::vector<Point2>> sets = {testing::uniform_points(200, 3), testing::integer_grid(12, 12),
                                                 testing::points_on_circle(36), testing::collinear_plus_one(20)};
  for (const auto& points : sets)
    for (LocateMethod method : kMethods)
      for (bool reverse_insertion_order : {false, true}) {
        Triangulation t = make(method);
        std::vector<VertexId> handles;
        for (const Point2& p : points) handles.push_back(t.insert(p).vertex);
        std::vector<VertexId> order = handles;
        if (reverse_insertion_order)
          std::reverse(order.begin(), order.end());
        else
          std::shuffle(order.begin(), order.end(), std::mt19937_64(points.size()));
        for (VertexId v : order) {
          ASSERT_TRUE(t.remove(v));
          ASSERT_FALSE(t.is_live(v));
          expect_valid(t);
        }
        EXPECT_EQ(t.vertex_count(), 0u);
        EXPECT_EQ(t.finite_triangle_count(), 0u);
        EXPECT_FALSE(t.remove(handles.front()));  // Not live any more: nothing happens.
      }
}

TEST(Removal, HullVerticesHighDegreeAndCocircularNeighbours) {
  for (LocateMethod method : kMethods) {
    // A centre of degree 36 whose neighbours are all cocircular, then hull vertices.
    Triangulation t = make(method);
    std::vector<VertexId> ring;
    for (const Point2& p : testing::points_on_circle(36)) ring.push_back(t.insert(p).vertex);
    const VertexId centre = t.insert({0, 0}).vertex;
    expect_valid(t);
    ASSERT_TRUE(t.remove(centre));
    expect_valid(t);
    for (std::size_t i = 0; i < ring.size(); i += 5) {
      ASSERT_TRUE(t.remove(ring[i]));
      expect_valid(t);
    }
    // A fan: one vertex adjacent to 500 collinear points.
    Triangulation fan = make(method);
    for (int i = 0; i < 500; ++i) fan.insert({double(i), 0.0});
    const VertexId apex = fan.insert({250.0, 1e6}).vertex;
    expect_valid(fan);
    ASSERT_TRUE(fan.remove(apex));
    expect_valid(fan);
    EXPECT_EQ(fan.finite_triangle_count(), 0u);
  }
}

TEST(Removal, ReversesInsertionExactly) {
  // Insert p into D(P - p), delete it again: the same triangulation, and the
  // deletion's swaps are the insertion's in reverse order, also on a grid.
  const std::vector<std::vector<Point2>> sets = {testing::uniform_points(400, 5), testing::integer_grid(15, 15),
                                                 testing::ulp_perturbed_grid(15, 2)};
  for (const auto& points : sets)
    for (LocateMethod method : kMethods) {
      Triangulation t = make(method, /*reorganize=*/false);
      t.insert_batch(points);
      std::mt19937_64 random(9);
      for (int trial = 0; trial < 40; ++trial) {
        const Point2 p = {points[random() % points.size()].x + 0.37, points[random() % points.size()].y + 0.61};
        if (!t.find_vertex(p).is_none()) continue;
        const auto before = geometry(t);
        const InsertResult r = t.insert(p);
        ASSERT_TRUE(r.inserted);
        const auto inserting = t.changes_of_version(t.version());
        ASSERT_TRUE(t.remove(r.vertex));
        const auto deleting = t.changes_of_version(t.version());
        EXPECT_EQ(geometry(t), before);
        ASSERT_EQ(deleting.size(), inserting.size());
        for (std::size_t i = 0; i < inserting.size(); ++i)
          EXPECT_EQ(normalized(deleting[i]), normalized(inverse(inserting[inserting.size() - 1 - i])))
              << "change " << i;
      }
      // On the grid's own points (cocircular neighbourhoods): delete and re-insert.
      for (int trial = 0; trial < 40; ++trial) {
        const VertexId v = t.find_vertex(points[random() % points.size()]);
        if (v.is_none()) continue;
        const Point2 p = t.point(v);
        ASSERT_TRUE(t.remove(v));
        const auto deleting = t.changes_of_version(t.version());
        const auto without = geometry(t);
        const InsertResult r = t.insert(p);
        const auto inserting = t.changes_of_version(t.version());
        ASSERT_TRUE(t.remove(r.vertex));
        EXPECT_EQ(geometry(t), without);
        ASSERT_EQ(deleting.size(), inserting.size());
        t.insert(p);
      }
      expect_valid(t);
    }
}

TEST(Removal, DisassemblesInReverseOfAssembly) {
  // Deleting every point in reverse insertion order undoes each insertion's changes in reverse.
  for (LocateMethod method : kMethods) {
    Triangulation t = make(method, false);
    std::vector<VertexId> handles;
    std::vector<std::vector<Change>> insertions;
    for (const Point2& p : testing::integer_grid(10, 10)) {
      handles.push_back(t.insert(p).vertex);
      insertions.push_back(t.changes_of_version(t.version()));
    }
    for (std::size_t k = handles.size(); k-- > 0;) {
      ASSERT_TRUE(t.remove(handles[k]));
      const auto deleting = t.changes_of_version(t.version());
      ASSERT_EQ(deleting.size(), insertions[k].size()) << k;
      for (std::size_t i = 0; i < deleting.size(); ++i)
        ASSERT_EQ(normalized(deleting[i]), normalized(inverse(insertions[k][deleting.size() - 1 - i]))) << k;
    }
  }
}

TEST(Versions, RestoreGivesExactlyEachEarlierVersion) {
  for (LocateMethod method : kMethods) {
    Triangulation t = make(method);
    std::map<std::uint64_t, std::set<PointTriple>> snapshots;
    snapshots[t.version()] = geometry(t);
    std::mt19937_64 random(11);
    std::vector<VertexId> live;
    for (int step = 0; step < 400; ++step) {
      const auto choice = random() % 10;
      if (choice < 6 || live.size() < 5) {
        const Point2 p = (random() % 3 == 0) ? Point2{double(random() % 12), double(random() % 12)}
                                               : Point2{testing::uniform01(random) * 12, testing::uniform01(random) * 12};
        const InsertResult r = t.insert(p);
        if (r.inserted) live.push_back(r.vertex);
      } else if (choice < 9) {
        const std::size_t k = random() % live.size();
        ASSERT_TRUE(t.remove(live[k]));
        live.erase(live.begin() + static_cast<std::ptrdiff_t>(k));
      } else {
        const std::uint64_t target = t.oldest_version() + random() % (t.version() - t.oldest_version() + 1);
        ASSERT_TRUE(t.restore(target));
        expect_valid(t);
        ASSERT_EQ(geometry(t), snapshots.at(target)) << "restored version " << target;
        // Undo moved us back: the live list is what the version had.
        live.clear();
        for (std::uint32_t v = 0; v < t.vertex_slot_count(); ++v)
          if (t.is_live(VertexId(v))) live.push_back(VertexId(v));
        // A new update drops the redo line: forget the snapshots beyond.
        snapshots.erase(snapshots.upper_bound(target), snapshots.end());
        continue;
      }
      expect_valid(t);
      snapshots[t.version()] = geometry(t);
      if (step % 100 == 99) {
        EXPECT_EQ(geometry(t), cgal_geometry(live_points(t)));
      }
    }
    // Redo walks forward along the same line.
    for (int i = 0; i < 12; ++i) {
      t.insert({testing::uniform01(random) * 12, testing::uniform01(random) * 12});
      snapshots[t.version()] = geometry(t);
    }
    const std::uint64_t newest = t.version();
    ASSERT_TRUE(t.undo(10));
    EXPECT_EQ(geometry(t), snapshots.at(newest - 10));
    ASSERT_TRUE(t.redo(4));
    EXPECT_EQ(geometry(t), snapshots.at(newest - 6));
    ASSERT_TRUE(t.redo(6));
    EXPECT_EQ(geometry(t), snapshots.at(newest));
    EXPECT_FALSE(t.redo(1));
    EXPECT_FALSE(t.restore(newest + 1));
  }
}

TEST(Versions, HistoryIsBoundedAndUndoSurvivesReorganization) {
  Options options;
  options.max_versions = 50;
  options.revert_dag_on_removal = false;  // The paper's DAG, which this sequence makes reorganize.
  Triangulation t(options);
  const auto points = testing::uniform_points(100, 4);
  t.insert_batch(points);
  std::map<std::uint64_t, std::set<PointTriple>> snapshots;
  // The paper's pathological sequence: insert and delete one point again and again.
  for (int i = 0; i < 300; ++i) {
    const InsertResult r = t.insert({0.5001, 0.4999});
    snapshots[t.version()] = geometry(t);
    t.remove(r.vertex);
    snapshots[t.version()] = geometry(t);
  }
  EXPECT_GT(t.statistics().reorganizations, 0u);
  EXPECT_EQ(t.version() - t.oldest_version(), 50u);
  EXPECT_FALSE(t.restore(t.oldest_version() - 1));
  ASSERT_TRUE(t.restore(t.oldest_version()));
  expect_valid(t);
  EXPECT_EQ(geometry(t), snapshots.at(t.version()));
}

TEST(Reorganization, BoundsTheDagUnderRepeatedInsertDelete) {
  // The paper's pathological sequence: one point inserted and deleted again
  // and again next to a probe point. Without reorganization every request
  // deepens the probe's path; with it the history is rebuilt once the
  // requests outnumber the live points, so the depth stays bounded by the
  // size of the set instead of growing with the number of requests. (The
  // paper's DAG: the revert, tested in test_dag_revert, would keep the depth
  // flat either way.)
  constexpr int kBase = 200, kRequests = 3000;
  auto deepest_probe = [&](bool reorganize) {
    Options options;
    options.reorganize = reorganize;
    options.max_versions = 0;
    options.revert_dag_on_removal = false;
    Triangulation t(options);
    t.insert_batch(testing::uniform_points(kBase, 6));
    std::uint64_t depth = 0;
    for (int i = 0; i < kRequests / 2; ++i) {
      t.remove(t.insert({0.25, 0.75}).vertex);
      depth = std::max<std::uint64_t>(depth, [&] {
        const std::uint64_t before = t.statistics().point_moves;
        const VertexId probe = t.insert({0.2500001, 0.7500001}).vertex;
        const std::uint64_t moves = t.statistics().point_moves - before;
        t.remove(probe);
        return moves;
      }());
    }
    EXPECT_TRUE(t.validate().ok);
    return std::pair(depth, t.statistics().reorganizations);
  };
  const auto [with, rebuilds] = deepest_probe(true);
  const auto [without, none] = deepest_probe(false);
  EXPECT_EQ(none, 0u);
  EXPECT_GT(rebuilds, 5u);
  EXPECT_LT(with, 4u * kBase);
  EXPECT_GT(without, 3 * with);
}

TEST(Removal, MixedSequencesMatchCgalAtCheckpoints) {
  for (LocateMethod method : kMethods) {
    Triangulation t = make(method);
    std::mt19937_64 random(21);
    std::vector<VertexId> live;
    for (int step = 0; step < 3000; ++step) {
      if (live.size() < 50 || random() % 2 == 0) {
        // Uniform points, grid points and points far outside the current hull.
        Point2 p;
        switch (random() % 3) {
          case 0: p = {testing::uniform01(random), testing::uniform01(random)}; break;
          case 1: p = {double(random() % 20) / 19, double(random() % 20) / 19}; break;
          default: p = {testing::uniform01(random) * 4 - 1.5, testing::uniform01(random) * 4 - 1.5};
        }
        const InsertResult r = t.insert(p);
        if (r.inserted) live.push_back(r.vertex);
      } else {
        const std::size_t k = random() % live.size();
        ASSERT_TRUE(t.remove(live[k]));
        live[k] = live.back();
        live.pop_back();
      }
      if (step % 50 == 0) expect_valid(t);
      if (step % 500 == 499) {
        EXPECT_EQ(geometry(t), cgal_geometry(live_points(t)));
      }
    }
  }
}

}  // namespace
}  // namespace tin
