// Runs the insertion experiments: one run inserts one workload instance with
// both point-location methods of Section 2 and counts the paper's two
// quantities, edge swaps and point moves; a series repeats that over seeds
// and sizes (or, for partial data, over the random prefix p).
//
// Deletion, the insert/delete steady state and the pathological sequence,
// which the paper did not measure, are in dynamic_runner.hpp.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "experiment_plan.hpp"
#include "running_statistics.hpp"

namespace tin::cli::experiments {

// What surrounds the points before the first insertion.
enum class BoundarySetup {
  // This library: three symbolic vertices at infinity, the root is their one
  // triangle, and hull edges are swapped against the frame triangles outside.
  symbolic_frame,
  // The paper's: the four corners of the unit square are points of the
  // triangulation from the start. Emulated by inserting the corners first and
  // not counting their work; each point's moves then start in one of the two
  // triangles of the square, plus the paper's one level from the root (the
  // square) to those triangles. Needs points inside the unit square.
  unit_square_corners,
};

// The totals one point-location method counted in one run.
struct MethodTotals {
  std::uint64_t edge_swaps = 0;
  std::uint64_t point_moves = 0;  // DAG levels descended, or bucket-to-bucket moves.
};

struct RunMeasurement {
  std::uint64_t point_count = 0;  // Points inserted (duplicates refused are not counted).
  MethodTotals history_dag;
  MethodTotals bucketing;
  RunningStatistics dag_moves_of_each_point;  // One value per inserted point.
  RunningStatistics swaps_of_each_insertion;  // One value per inserted point.
  std::uint64_t dag_depth = 0;                // Longest descent of the run.
  std::uint64_t edge_splits = 0;              // Points that landed exactly on an edge.
  std::uint64_t hull_vertices = 0;            // Of the final triangulation.
  // Backward analysis with Euler's formula: when the k-th point is a uniform
  // choice among the first k, it makes 3 - (3 + h_k)/k swaps in expectation
  // (h_k = hull vertices of the first k points, see the report). Summed over
  // the run; meaningful for random orders and the symbolic frame only (NaN otherwise).
  double euler_expected_swaps = 0.0;
};

// The summary over the seeds of one size (or one prefix p).
struct SeriesPoint {
  std::uint64_t x = 0;            // n, or p for partial data.
  std::uint64_t point_count = 0;  // n.
  std::uint32_t seeds = 0;
  RunningStatistics dag_swaps;             // Total swaps, over seeds.
  RunningStatistics bucketing_swaps;
  RunningStatistics dag_moves_per_point;   // Per-seed average moves per point, over seeds.
  RunningStatistics bucketing_moves_per_point;
  RunningStatistics dag_moves_of_each_point;  // Pooled over all points of all seeds: the paper's error bars.
  RunningStatistics swaps_of_each_insertion;  // Pooled over all insertions of all seeds.
  RunningStatistics euler_expected_swaps;
  RunningStatistics hull_vertices;
  std::uint64_t dag_depth = 0;  // Over all seeds.
  std::uint64_t edge_splits = 0;
  bool methods_agree = true;  // DAG and bucketing counted the same swaps and moves in every seed.
};

struct Series {
  PaperWorkload workload = PaperWorkload::uniform;
  BoundarySetup setup = BoundarySetup::symbolic_frame;
  std::string_view experiment = "insertion";  // What was measured (the dynamic experiments have their own types).
  std::string_view variable = "n";            // What SeriesPoint::x is: "n", or "p" for partial data.
  std::vector<SeriesPoint> points;
};

// Generates the workload with tin_datagen (the same points `tin-datagen`
// writes) and inserts it in the generated order, once with the history DAG
// one point at a time (to read each point's moves) and once as a batch with
// bucketing. `random_prefix` is only read for partial data.
RunMeasurement measure_insertion_run(PaperWorkload workload, std::uint64_t point_count, std::uint64_t seed,
                                     std::uint64_t random_prefix = 0,
                                     BoundarySetup setup = BoundarySetup::symbolic_frame);

// A progress line for a long run ("uniform n=819200: 3 seeds, 41.2 s").
using ProgressReporter = std::function<void(const std::string&)>;

// The series of one workload as the plan sets it out, seeds 1, 2, ....
// With the paper's set-up only the paper's sizes (n <= 6400) are run: it
// is there to explain the paper's numbers, not to extend them.
Series run_insertion_series(const ExperimentPlan& plan, PaperWorkload workload, BoundarySetup setup,
                            const ProgressReporter& progress);

// Whether the workload's points all lie in the unit square, as the paper's set-up needs.
bool fits_unit_square(PaperWorkload workload);

}  // namespace tin::cli::experiments
