// The experiments the paper describes but did not run: deletion (Section 3),
// the steady state of mixed insertions and deletions with and without the
// reorganization of Section 4, and Section 3's pathological sequence (one
// point inserted and deleted over and over).
//
// All of them use the history DAG, one request at a time, with no undo
// journal (max_versions = 0) and no change lists, so that the counters are
// the algorithm's own work.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "experiment_plan.hpp"
#include "least_squares.hpp"
#include "running_statistics.hpp"
#include "series_runner.hpp"

namespace tin::cli::experiments {

// --- Deletion -----------------------------------------------------------------
//
// One run: build D(P) by inserting the workload's n points one at a time
// (exactly the Section 5 insertion run), then delete every point in a random
// order. Deletion itself locates nothing (it starts from the vertex), so the
// point moves Section 3 says a deletion mirrors are measured directly: right
// after p is deleted, p is inserted again into D(P - p) (its moves are the
// levels it descends in the DAG as it stands then, its swaps must equal the
// deletion's), and deleted again (same swaps once more). That makes three
// requests per deleted point, which the reorganization rule counts.

struct DeletionRun {
  std::uint64_t point_count = 0;
  RunningStatistics swaps_of_each_insertion;    // The build, one value per point.
  RunningStatistics moves_of_each_insertion;    // The build.
  RunningStatistics swaps_of_each_deletion;     // The first deletion of each point.
  RunningStatistics moves_of_each_reinsertion;  // Re-inserting p into D(P - p).
  std::uint64_t insertion_swaps = 0;            // Totals.
  std::uint64_t deletion_swaps = 0;
  std::uint64_t reinsertion_moves = 0;
  std::uint64_t insertion_moves = 0;
  // Deletions whose re-insertion or second deletion made a different number
  // of swaps: 0 when deletion undoes insertion exactly, as the core promises.
  std::uint64_t swap_mismatches = 0;
  std::uint64_t reorganizations = 0;  // During the teardown.
  std::uint64_t dag_depth = 0;        // Deepest location of the whole run.
  bool empty_at_end = false;          // Every vertex was deleted.
};

struct DeletionSeriesPoint {
  std::uint64_t n = 0;
  std::uint32_t seeds = 0;
  RunningStatistics deletion_swaps_total;    // Over seeds.
  RunningStatistics insertion_swaps_total;   // Over seeds.
  RunningStatistics reinsertion_moves_per_point;  // Per-seed means, over seeds.
  RunningStatistics insertion_moves_per_point;
  RunningStatistics swaps_of_each_deletion;  // Pooled over all points of all seeds.
  RunningStatistics swaps_of_each_insertion;
  RunningStatistics moves_of_each_reinsertion;
  RunningStatistics moves_of_each_insertion;
  std::uint64_t swap_mismatches = 0;
  std::uint64_t reorganizations = 0;  // Summed over seeds.
  std::uint64_t dag_depth = 0;
  bool all_emptied = true;
};

struct DeletionSeries {
  PaperWorkload workload = PaperWorkload::uniform;
  bool reorganize = true;
  std::vector<DeletionSeriesPoint> points;
};

struct DeletionAnalysis {
  // Over the paper's sizes (n <= 6400), like the insertion lines: total
  // swaps against n, moves per point against log10 n.
  LineFit deletion_swaps_fit;
  LineFit insertion_swaps_fit;
  LineFit reinsertion_moves_fit;
  LineFit insertion_moves_fit;
  // Over every size, when the series goes beyond 6400.
  std::optional<LineFit> deletion_swaps_fit_all_sizes;
  std::optional<LineFit> reinsertion_moves_fit_all_sizes;
  // The largest |swaps per deletion - swaps per insertion| over the sizes,
  // and the same in standard errors of the difference.
  double largest_swap_difference = 0.0;
  double largest_swap_difference_in_standard_errors = 0.0;
  std::uint64_t swap_mismatches = 0;
};

// `reorganize` is Options::reorganize for the whole run (the build never
// triggers it: with insertions only the requests never exceed the points).
DeletionRun measure_deletion_run(PaperWorkload workload, std::uint64_t point_count, std::uint64_t seed,
                                 bool reorganize = true);
DeletionSeries run_deletion_series(const ExperimentPlan& plan, PaperWorkload workload,
                                   const ProgressReporter& progress);
DeletionAnalysis analyse_deletion_series(const DeletionSeries& series);

// --- Steady state ---------------------------------------------------------------
//
// n uniform points (tin_datagen uniform, seed s), then m requests alternating
// the deletion of a uniformly random live point and the insertion of the next
// uniform point of the same stream, so the live set stays at n and n - 1.

struct SteadyStateSample {
  std::uint64_t requests = 0;  // After the base build, so far.
  std::uint64_t live_points = 0;
  std::uint64_t dag_nodes = 0;
  double moves_per_insertion = 0.0;   // Mean over the insertions of the window.
  std::uint64_t window_max_moves = 0; // Deepest location of the window.
  std::uint64_t dag_depth_so_far = 0; // statistics().dag_depth: the maximum so far.
  double swaps_per_deletion = 0.0;    // Window means.
  double swaps_per_insertion = 0.0;
  std::uint64_t reorganizations = 0;  // So far.
  double dag_nodes_per_live_point() const { return live_points ? double(dag_nodes) / double(live_points) : 0.0; }
};

struct SteadyStateRun {
  bool reorganize = true;
  std::uint64_t active_points = 0;
  std::uint64_t requests = 0;
  std::uint64_t seed = 0;
  double seconds = 0.0;  // Wall time of the requests (reorganizations included).
  std::uint64_t base_dag_nodes = 0;  // After the base build.
  std::vector<SteadyStateSample> samples;
  RunningStatistics moves_of_each_insertion;  // Over all requests.
  RunningStatistics swaps_of_each_insertion;
  RunningStatistics swaps_of_each_deletion;
  std::uint64_t reorganizations = 0;
  bool valid = false;  // validate() after the last request.
};

SteadyStateRun run_steady_state(std::uint64_t active_points, std::uint64_t requests, std::uint64_t samples,
                                std::uint64_t seed, bool reorganize);

// --- The pathological sequence -------------------------------------------------------
//
// n uniform base points, then one more point q (a uniform point of another
// seed) inserted and deleted N times. Every change those requests make to the
// DAG covers q, so each location of q descends through all of them: the
// paper's way. With `revert_dag` (this project's default, beyond the paper:
// Options::revert_dag_on_removal) each deletion of q puts the DAG back as it
// was before q's insertion, so every insertion of q descends as deep as the first.

struct PathologicalRun {
  bool reorganize = true;
  bool revert_dag = false;
  std::uint64_t base_points = 0;
  std::uint64_t repetitions = 0;
  double seconds = 0.0;
  std::vector<std::uint64_t> moves;                     // Of each insertion of q.
  std::vector<std::uint64_t> requests_since_reorganization;  // Before each insertion of q.
  std::vector<std::uint64_t> dag_nodes;                 // After each insertion of q.
  std::uint64_t swaps_min = 0, swaps_max = 0;           // Of q's insertions (D(P + q) is always the same).
  std::uint64_t reorganizations = 0;
  // Moves against the repetition (1 ... N), and against the requests since
  // the last reorganization (or since the base build): the growth per request.
  LineFit moves_by_repetition;
  LineFit moves_by_requests_since_reorganization;
  std::uint64_t max_moves = 0;
  double mean_moves = 0.0;
  std::uint64_t base_moves = 0;  // q's first insertion, into the base set's own DAG.
  bool valid = false;            // validate() after the last request.
};

PathologicalRun run_pathological(std::uint64_t base_points, std::uint64_t repetitions, std::uint64_t seed,
                                 bool reorganize, bool revert_dag = false);

// "with reorganization", "without reorganization", "DAG reverted" (titles),
// and "reorganize", "no_reorganize", "revert" (file names, JSON).
std::string pathological_title(const PathologicalRun& run);
std::string pathological_key(const PathologicalRun& run);

}  // namespace tin::cli::experiments
