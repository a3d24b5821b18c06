#include "experiments_json.hpp"

#include <algorithm>

#include "json_writer.hpp"
#include "paper_reference.hpp"

namespace tin::cli::experiments {

namespace {

void write_fit(JsonWriter& json, std::string_view name, const LineFit& fit, std::string_view x, std::string_view y) {
  json.key(name).begin_object();
  json.field("slope", fit.slope).field("intercept", fit.intercept).field("r_squared", fit.r_squared);
  json.field("x", x).field("y", y).field("x_min", fit.x_min).field("x_max", fit.x_max);
  json.field("points", std::uint64_t{fit.points});
  json.end_object();
}

void write_paper_line(JsonWriter& json, std::string_view name, const std::optional<PaperLine>& line) {
  json.key(name);
  if (!line) {
    json.null();
    return;
  }
  json.begin_object().field("slope", line->slope).field("intercept", line->intercept).end_object();
}

void write_statistics(JsonWriter& json, std::string_view prefix, const RunningStatistics& s) {
  json.field(std::string(prefix) + "_mean", s.mean());
  json.field(std::string(prefix) + "_sd", s.standard_deviation());
}

void write_series_point(JsonWriter& json, const Series& series, const SeriesPoint& point) {
  json.begin_object();
  json.field(series.variable, point.x);
  json.field("n", point.point_count);
  json.field("seeds", point.seeds);
  json.key("history_dag").begin_object();
  write_statistics(json, "swaps", point.dag_swaps);  // Over seeds.
  json.field("moves_per_point_mean", point.dag_moves_per_point.mean());
  // The paper's error bars: over all points (of all seeds).
  json.field("moves_per_point_sd", point.dag_moves_of_each_point.standard_deviation());
  json.field("moves_per_point_sd_over_seeds", point.dag_moves_per_point.standard_deviation());
  json.field("moves_of_one_point_max", point.dag_moves_of_each_point.max());
  json.field("depth_max", point.dag_depth);
  json.end_object();
  json.key("bucketing").begin_object();
  write_statistics(json, "swaps", point.bucketing_swaps);
  json.field("moves_per_point_mean", point.bucketing_moves_per_point.mean());
  // Buckets count moves in bulk as triangles are replaced, so a point's own
  // count is not observable; equal totals (methods_agree) show that it is the DAG's.
  json.key("moves_per_point_sd").null();
  json.field("moves_per_point_sd_over_seeds", point.bucketing_moves_per_point.standard_deviation());
  json.end_object();
  json.field("methods_agree", point.methods_agree);
  json.field("swaps_per_insertion_sd", point.swaps_of_each_insertion.standard_deviation());
  json.field("euler_expected_swaps_mean", point.euler_expected_swaps.mean());
  json.field("hull_vertices_mean", point.hull_vertices.mean());
  json.field("edge_splits", point.edge_splits);
  json.end_object();
}

// The fits and the raw series of one set-up, as members of the open object.
void write_measured(JsonWriter& json, const Series& series, const WorkloadAnalysis& analysis) {
  const bool partial = series.workload == PaperWorkload::partial;
  const std::string_view x = partial ? "log10 p" : "n";
  const std::string_view log_x = partial ? "log10 p" : "log10 n";
  json.field("experiment", series.experiment);
  json.field("setup", series.setup == BoundarySetup::symbolic_frame
                          ? "symbolic frame (this library: three vertices at infinity)"
                          : "unit-square corners (the paper's; emulated, corners' own work not counted)");
  json.field("variable", series.variable);
  if (partial) json.field("n", series.points.empty() ? std::uint64_t{0} : series.points.front().point_count);
  json.field("fit_range", partial ? "every p" : "paper sizes, n <= 6400");
  write_fit(json, "swaps_fit", analysis.swaps_fit, x, "total edge swaps");
  write_fit(json, "moves_fit", analysis.moves_fit, log_x, "point moves per point");
  write_fit(json, "bucketing_swaps_fit", analysis.bucketing_swaps_fit, x, "total edge swaps");
  write_fit(json, "bucketing_moves_fit", analysis.bucketing_moves_fit, log_x, "point moves per point");
  if (analysis.swaps_fit_all_sizes)
    write_fit(json, "swaps_fit_all_sizes", *analysis.swaps_fit_all_sizes, x, "total edge swaps");
  if (analysis.moves_fit_all_sizes)
    write_fit(json, "moves_fit_all_sizes", *analysis.moves_fit_all_sizes, log_x, "point moves per point");
  if (analysis.moves_power_law)
    write_fit(json, "moves_power_law", *analysis.moves_power_law, "log10 n", "log10 point moves per point");
  json.field("methods_agree", analysis.methods_agree);
  if (analysis.random_reference_moves) json.field("random_reference_moves_per_point", *analysis.random_reference_moves);
  if (partial) {
    json.key("smallest_p_within_factor_2_of_random");
    if (analysis.smallest_prefix_within_factor_two) json.value(*analysis.smallest_prefix_within_factor_two);
    else json.null();
  }
  json.key("series").begin_array();
  for (const SeriesPoint& point : series.points) write_series_point(json, series, point);
  json.end_array();
}

void write_workload(JsonWriter& json, const WorkloadResults& results) {
  const PaperWorkload workload = results.insertion.workload;
  json.key(workload_key(workload)).begin_object();
  write_measured(json, results.insertion, results.analysis);
  const PaperResult paper = paper_result(workload);
  json.key("paper").begin_object();
  write_paper_line(json, "swaps_fit", paper.swaps);
  write_paper_line(json, "moves_fit", paper.moves);
  if (!paper.finding.empty()) json.field("finding", paper.finding);
  json.end_object();
  json.key("paper_setup");
  if (results.paper_setup && results.paper_setup_analysis) {
    json.begin_object();
    write_measured(json, *results.paper_setup, *results.paper_setup_analysis);
    json.end_object();
  } else {
    json.begin_object();
    json.field("not_run", "points outside the unit square (gaussian, sd 0.2, is not clipped)");
    json.end_object();
  }
  json.end_object();
}

void write_parameters(JsonWriter& json, const ExperimentResults& results) {
  const ExperimentPlan& plan = results.plan;
  json.key("parameters").begin_object();
  json.field("date", results.started_at);
  json.field("profile", plan.profile);
  json.field("max_n", plan.max_n);
  json.key("sizes").begin_array();
  for (std::uint64_t n : plan.sizes) json.value(n);
  json.end_array();
  json.key("sorted_sizes").begin_array();
  for (std::uint64_t n : plan.sorted_sizes) json.value(n);
  json.end_array();
  json.field("partial_n", plan.partial_point_count);
  json.key("partial_prefixes").begin_array();
  for (std::uint64_t p : plan.partial_prefixes) json.value(p);
  json.end_array();
  json.field("seeds_up_to_n_6400", plan.seeds_up_to_paper_size);
  json.field("seeds_beyond_n_6400", plan.seeds_beyond_paper_size);
  json.field("seed_values", "1, 2, ..., seeds (tin_datagen --seed)");
  json.field("insertion_order",
             "as generated (InsertionOrder::given); uniform and gaussian points are i.i.d., so that order is random");
  json.field("methods", "history_dag: insert() one point at a time; bucketing: insert_batch()");
  json.key("deletion_sizes").begin_array();
  for (std::uint64_t n : plan.deletion_sizes) json.value(n);
  json.end_array();
  json.field("steady_state_n", plan.steady_state_points);
  json.field("steady_state_requests", plan.steady_state_requests);
  json.field("pathological_n", plan.pathological_points);
  json.field("pathological_repetitions", plan.pathological_repetitions);
  json.field("elapsed_seconds", results.elapsed_seconds);
  json.end_object();
}

// --- The dynamic experiments (not in the paper) -----------------------------------

void write_pooled(JsonWriter& json, std::string_view name, const RunningStatistics& s) {
  json.key(name).begin_object().field("mean", s.mean()).field("sd", s.standard_deviation());
  json.field("max", s.max()).field("count", s.count()).end_object();
}

void write_deletion(JsonWriter& json, const ExperimentResults& results) {
  json.key("deletion").begin_object();
  json.field("experiment",
             "build D(P) with the history DAG (n points, insert() one at a time, as in the insertion series), then "
             "delete every point in random order; right after each deletion of p, insert p again into D(P - p) "
             "(its DAG point moves are the location cost the deletion mirrors, its swaps must equal the "
             "deletion's) and delete it again");
  json.field("options", "locate history_dag, max_versions 0, record_changes false, reorganize true (Section 4; "
                        "the teardown makes 3 requests per point)");
  json.field("fit_range", "paper sizes, n <= 6400");
  for (const DeletionResults& d : results.deletion) {
    json.key(workload_key(d.series.workload)).begin_object();
    const DeletionAnalysis& a = d.analysis;
    write_fit(json, "deletion_swaps_fit", a.deletion_swaps_fit, "n", "total deletion swaps (first deletions)");
    write_fit(json, "insertion_swaps_fit", a.insertion_swaps_fit, "n", "total insertion swaps (the build)");
    write_fit(json, "reinsertion_moves_fit", a.reinsertion_moves_fit, "log10 n",
              "point moves per re-insertion into D(P - p)");
    write_fit(json, "insertion_moves_fit", a.insertion_moves_fit, "log10 n", "point moves per insertion (the build)");
    if (a.deletion_swaps_fit_all_sizes)
      write_fit(json, "deletion_swaps_fit_all_sizes", *a.deletion_swaps_fit_all_sizes, "n", "total deletion swaps");
    if (a.reinsertion_moves_fit_all_sizes)
      write_fit(json, "reinsertion_moves_fit_all_sizes", *a.reinsertion_moves_fit_all_sizes, "log10 n",
                "point moves per re-insertion");
    json.field("largest_swaps_per_point_difference", a.largest_swap_difference);
    json.field("largest_difference_in_standard_errors", a.largest_swap_difference_in_standard_errors);
    json.field("swap_mismatches", a.swap_mismatches);
    json.key("series").begin_array();
    for (const DeletionSeriesPoint& p : d.series.points) {
      json.begin_object();
      json.field("n", p.n).field("seeds", p.seeds);
      write_statistics(json, "deletion_swaps_total", p.deletion_swaps_total);
      write_statistics(json, "insertion_swaps_total", p.insertion_swaps_total);
      write_pooled(json, "swaps_per_deletion", p.swaps_of_each_deletion);
      write_pooled(json, "swaps_per_insertion", p.swaps_of_each_insertion);
      write_pooled(json, "moves_per_reinsertion", p.moves_of_each_reinsertion);
      write_pooled(json, "moves_per_insertion", p.moves_of_each_insertion);
      json.field("reinsertion_moves_per_point_sd_over_seeds", p.reinsertion_moves_per_point.standard_deviation());
      json.field("swap_mismatches", p.swap_mismatches);
      json.field("reorganizations", p.reorganizations);
      json.field("depth_max", p.dag_depth);
      json.field("all_emptied", p.all_emptied);
      json.end_object();
    }
    json.end_array();
    json.end_object();
  }
  json.end_object();
}

void write_steady_state(JsonWriter& json, const ExperimentResults& results) {
  json.key("steady_state").begin_object();
  json.field("experiment",
             "n uniform points, then m requests alternating the deletion of a uniformly random live point and the "
             "insertion of a new uniform point; sampled every m/50 requests; per-window values are over the "
             "requests since the previous sample");
  json.field("options", "locate history_dag, max_versions 0, record_changes false; reorganize true or false");
  json.key("runs").begin_array();
  for (const SteadyStateRun& run : results.steady_state) {
    json.begin_object();
    json.field("reorganize", run.reorganize).field("n", run.active_points).field("requests", run.requests);
    json.field("seed", run.seed).field("seconds", run.seconds).field("base_dag_nodes", run.base_dag_nodes);
    json.field("reorganizations", run.reorganizations).field("valid_at_end", run.valid);
    write_pooled(json, "moves_per_insertion", run.moves_of_each_insertion);
    write_pooled(json, "swaps_per_insertion", run.swaps_of_each_insertion);
    write_pooled(json, "swaps_per_deletion", run.swaps_of_each_deletion);
    json.key("samples").begin_array();
    for (const SteadyStateSample& s : run.samples) {
      json.begin_object();
      json.field("requests", s.requests).field("live_points", s.live_points).field("dag_nodes", s.dag_nodes);
      json.field("dag_nodes_per_live_point", s.dag_nodes_per_live_point());
      json.field("window_moves_per_insertion", s.moves_per_insertion);
      json.field("window_max_moves", s.window_max_moves);
      json.field("dag_depth_so_far", s.dag_depth_so_far);
      json.field("window_swaps_per_deletion", s.swaps_per_deletion);
      json.field("window_swaps_per_insertion", s.swaps_per_insertion);
      json.field("reorganizations", s.reorganizations);
      json.end_object();
    }
    json.end_array();
    json.end_object();
  }
  json.end_array();
  json.end_object();
}

void write_pathological(JsonWriter& json, const ExperimentResults& results) {
  json.key("pathological").begin_object();
  json.field("experiment",
             "Section 3: n uniform base points, then one further point q inserted and deleted N times; the moves "
             "of each insertion of q (DAG levels descended)");
  json.key("runs").begin_array();
  for (const PathologicalRun& run : results.pathological) {
    json.begin_object();
    json.field("variant", pathological_key(run)).field("reorganize", run.reorganize);
    json.field("revert_dag", run.revert_dag).field("valid", run.valid);
    json.field("n", run.base_points).field("repetitions", run.repetitions);
    json.field("seconds", run.seconds).field("reorganizations", run.reorganizations);
    json.field("first_moves", run.base_moves).field("max_moves", run.max_moves).field("mean_moves", run.mean_moves);
    json.field("swaps_min", run.swaps_min).field("swaps_max", run.swaps_max);
    write_fit(json, "moves_by_repetition", run.moves_by_repetition, "repetition", "moves of q's insertion");
    write_fit(json, "moves_by_requests_since_reorganization", run.moves_by_requests_since_reorganization,
              "requests since the base build or the last reorganization", "moves of q's insertion");
    // Every repetition is in pathological_*.dat; here every k-th, at most about 500.
    const std::uint64_t step = std::max<std::uint64_t>(1, (run.repetitions + 499) / 500);
    json.field("sample_step", step);
    json.key("samples").begin_array();
    for (std::uint64_t i = 0; i < run.moves.size(); i += step) {
      json.begin_object().field("repetition", i + 1).field("moves", run.moves[i]);
      json.field("requests_since_reorganization", run.requests_since_reorganization[i]);
      json.field("dag_nodes", run.dag_nodes[i]).end_object();
    }
    json.end_array();
    json.end_object();
  }
  json.end_array();
  json.end_object();
}

}  // namespace

void write_experiments_json(const ExperimentResults& results, std::ostream& out) {
  JsonWriter json(out);
  json.begin_object();
  json.field("paper", "Kao, Mount, Saalfeld: Dynamic Maintenance of Delaunay Triangulations, Section 5 (insertion; "
                      "deletion, steady state and the pathological sequence of Sections 3-4 added here)");
  write_parameters(json, results);
  for (const WorkloadResults& workload : results.workloads) write_workload(json, workload);
  write_deletion(json, results);
  write_steady_state(json, results);
  write_pathological(json, results);
  json.key("not_yet_measured").begin_array();
  for (const UnmeasuredExperiment& missing : results.unmeasured)
    json.begin_object().field("experiment", missing.name).field("reason", missing.reason).end_object();
  json.end_array();
  json.key("figures").begin_object();
  json.field("drawn", results.figures.drawn);
  json.key("files").begin_array();
  for (const std::string& file : results.figures.files) json.value(file);
  json.end_array();
  if (!results.figures.problem.empty()) json.field("problem", results.figures.problem);
  json.end_object();
  json.end_object();
}

}  // namespace tin::cli::experiments
