#include "series_runner.hpp"

#include <chrono>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <vector>

#include "tin/triangulation.hpp"
#include "tin_datagen/generators.hpp"

namespace tin::cli::experiments {

namespace {

datagen::Workload datagen_workload(PaperWorkload workload) {
  switch (workload) {
    case PaperWorkload::uniform: return datagen::Workload::uniform;
    case PaperWorkload::gaussian: return datagen::Workload::gaussian;
    case PaperWorkload::sorted: return datagen::Workload::sorted;
    case PaperWorkload::partial: return datagen::Workload::partial;
  }
  return datagen::Workload::uniform;
}

std::vector<Point2> generate_workload(PaperWorkload workload, std::uint64_t point_count, std::uint64_t seed,
                                      std::uint64_t random_prefix) {
  datagen::GeneratorOptions options;
  options.workload = datagen_workload(workload);
  options.point_count = point_count;
  options.seed = seed;
  if (workload == PaperWorkload::partial) options.random_prefix = random_prefix;
  std::vector<Point2> points;
  points.reserve(point_count);
  datagen::generate(options, [&](const datagen::Point3& p) { points.push_back({p.x, p.y}); });
  return points;
}

// Section 5 measures bare insertion: no undo journal (its work is not the
// paper's) and no reorganisation of the DAG (the paper had none; with
// insertions only it would not trigger anyway, as the requests never exceed
// the live points).
Options section5_options(LocateMethod locate, std::uint64_t seed, bool record_changes) {
  return {.locate = locate, .seed = seed, .record_changes = record_changes, .max_versions = 0, .reorganize = false};
}

constexpr Point2 kUnitSquareCorners[] = {{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}};

// How many DAG levels `p` descends, in the paper's set-up, before it reaches
// one of the two triangles of the square: its moves in a triangulation of the
// four corners alone. Those nodes are the first ones of every run's DAG (the
// DAG only grows below its leaves), so a run's own count for p minus this is
// what p descends below the square's triangles.
std::uint64_t levels_down_to_the_square(const Point2& p) {
  Triangulation corners(section5_options(LocateMethod::history_dag, 1, /*record_changes=*/false));
  for (const Point2& corner : kUnitSquareCorners) corners.insert(corner);
  const std::uint64_t before = corners.statistics().point_moves;
  corners.insert(p);
  return corners.statistics().point_moves - before;
}

// The DAG run, point by point: the difference of the point_moves counter
// around one insert() is the number of levels that point descended.
void measure_with_history_dag(std::span<const Point2> points, std::uint64_t seed, BoundarySetup setup,
                              RunMeasurement& run) {
  // In our set-up change recording is on only to follow the number of finite
  // triangles, which gives the hull size after each insertion: T = 2k - 2 - h.
  const bool paper_setup = setup == BoundarySetup::unit_square_corners;
  Triangulation dag(section5_options(LocateMethod::history_dag, seed, /*record_changes=*/!paper_setup));
  if (paper_setup)
    for (const Point2& corner : kUnitSquareCorners) dag.insert(corner);
  const Statistics before = dag.statistics();
  std::int64_t finite_triangles = 0;
  std::uint64_t inserted = 0;
  std::uint64_t moves_below_the_square = 0;
  for (const Point2& p : points) {
    const std::uint64_t moves_before = dag.statistics().point_moves;
    const std::uint64_t swaps_before = dag.statistics().edge_swaps;
    if (!dag.insert(p).inserted) continue;
    ++inserted;
    run.swaps_of_each_insertion.add(double(dag.statistics().edge_swaps - swaps_before));
    std::uint64_t moves = dag.statistics().point_moves - moves_before;
    if (paper_setup) {
      moves -= levels_down_to_the_square(p);
      moves_below_the_square += moves;
      // The paper's root is the square itself, one level above its two triangles.
      run.dag_moves_of_each_point.add(double(moves + 1));
      continue;
    }
    run.dag_moves_of_each_point.add(double(moves));
    const UpdateDelta& delta = dag.last_update();
    finite_triangles += std::int64_t(delta.added.size()) - std::int64_t(delta.removed.size());
    // The first point has no neighbour to swap with; from the second on the
    // frame triangles around the hull number h + 3.
    if (inserted >= 2) {
      const double k = double(inserted);
      const double hull = 2.0 * k - 2.0 - double(finite_triangles);
      run.euler_expected_swaps += 3.0 - (3.0 + hull) / k;
    }
  }
  const Statistics& s = dag.statistics();
  run.point_count = s.insertions - before.insertions;
  run.history_dag = {s.edge_swaps - before.edge_swaps,
                     paper_setup ? moves_below_the_square + run.point_count : s.point_moves};
  run.dag_depth = s.dag_depth;
  run.edge_splits = s.edge_splits - before.edge_splits;
  run.hull_vertices = dag.convex_hull().size();
  if (paper_setup) run.euler_expected_swaps = std::numeric_limits<double>::quiet_NaN();
}

void measure_with_bucketing(std::span<const Point2> points, std::uint64_t seed, BoundarySetup setup,
                            RunMeasurement& run) {
  Triangulation buckets(section5_options(LocateMethod::bucketing, seed, /*record_changes=*/false));
  const bool paper_setup = setup == BoundarySetup::unit_square_corners;
  // A batch starts with each point in the bucket of the triangle holding it,
  // so after the corners' batch the points start in the square's triangles.
  if (paper_setup) buckets.insert_batch(kUnitSquareCorners, {}, InsertionOrder::given);
  const Statistics before = buckets.statistics();
  buckets.insert_batch(points, {}, InsertionOrder::given);
  const Statistics& s = buckets.statistics();
  const std::uint64_t inserted = s.insertions - before.insertions;
  // Plus the paper's level from the square to its triangles, as for the DAG.
  run.bucketing = {s.edge_swaps - before.edge_swaps, s.point_moves - before.point_moves + (paper_setup ? inserted : 0)};
}

void add_run(SeriesPoint& point, const RunMeasurement& run) {
  const double n = double(run.point_count);
  ++point.seeds;
  point.dag_swaps.add(double(run.history_dag.edge_swaps));
  point.bucketing_swaps.add(double(run.bucketing.edge_swaps));
  point.dag_moves_per_point.add(double(run.history_dag.point_moves) / n);
  point.bucketing_moves_per_point.add(double(run.bucketing.point_moves) / n);
  point.dag_moves_of_each_point.merge(run.dag_moves_of_each_point);
  point.swaps_of_each_insertion.merge(run.swaps_of_each_insertion);
  point.euler_expected_swaps.add(run.euler_expected_swaps);
  point.hull_vertices.add(double(run.hull_vertices));
  point.dag_depth = std::max(point.dag_depth, run.dag_depth);
  point.edge_splits += run.edge_splits;
  point.methods_agree = point.methods_agree && run.history_dag.edge_swaps == run.bucketing.edge_swaps &&
                        run.history_dag.point_moves == run.bucketing.point_moves;
}

}  // namespace

bool fits_unit_square(PaperWorkload workload) {
  // tin_datagen draws uniform coordinates in [0, 1); about 2.5% of the
  // gaussian points (sd 0.2 around the centre) fall outside.
  return workload != PaperWorkload::gaussian;
}

RunMeasurement measure_insertion_run(PaperWorkload workload, std::uint64_t point_count, std::uint64_t seed,
                                     std::uint64_t random_prefix, BoundarySetup setup) {
  if (setup == BoundarySetup::unit_square_corners && !fits_unit_square(workload))
    throw std::invalid_argument("the paper's unit-square set-up needs points inside the unit square");
  const std::vector<Point2> points = generate_workload(workload, point_count, seed, random_prefix);
  RunMeasurement run;
  measure_with_history_dag(points, seed, setup, run);
  measure_with_bucketing(points, seed, setup, run);
  return run;
}

Series run_insertion_series(const ExperimentPlan& plan, PaperWorkload workload, BoundarySetup setup,
                            const ProgressReporter& progress) {
  using Clock = std::chrono::steady_clock;
  Series series;
  series.workload = workload;
  series.setup = setup;
  const bool over_prefix = workload == PaperWorkload::partial;
  series.variable = over_prefix ? "p" : "n";
  const std::vector<std::uint64_t>& xs = over_prefix ? plan.partial_prefixes : plan.sizes_of(workload);
  for (std::uint64_t x : xs) {
    if (setup == BoundarySetup::unit_square_corners && !over_prefix && x > kPaperLargestSize) break;
    const auto start = Clock::now();
    SeriesPoint point;
    point.x = x;
    point.point_count = over_prefix ? plan.partial_point_count : x;
    const std::uint32_t seeds = plan.seeds_for(point.point_count);
    for (std::uint64_t seed = 1; seed <= seeds; ++seed)
      add_run(point, measure_insertion_run(workload, point.point_count, seed, over_prefix ? x : 0, setup));
    series.points.push_back(point);
    if (progress) {
      char line[160];
      std::snprintf(line, sizeof line, "%s%s %s=%llu: %u seeds, %.1f s", std::string(workload_key(workload)).c_str(),
                    setup == BoundarySetup::unit_square_corners ? " (paper's unit-square set-up)" : "",
                    std::string(series.variable).c_str(), static_cast<unsigned long long>(x), seeds,
                    std::chrono::duration<double>(Clock::now() - start).count());
      progress(line);
    }
  }
  return series;
}

}  // namespace tin::cli::experiments
