// tin experiments --out DIR: reruns the insertion experiments of Section 5 of
// Kao-Mount-Saalfeld, adds the deletion, steady-state and pathological-sequence
// experiments of Sections 3-4 that the paper did not run, and writes DIR/report.md, DIR/experiments.json and the
// figures (PNG, drawn with gnuplot).
#include <cstdio>
#include <optional>
#include <string>

#include "arguments.hpp"
#include "commands.hpp"
#include "experiments/experiment_pipeline.hpp"
#include "experiments/paper_reference.hpp"

namespace tin::cli {

namespace {

const char* const kExperimentsUsage =
    "usage: tin experiments --out DIR [--quick] [--seeds K] [--max-n N]\n"
    "  reruns the insertion experiments of Kao-Mount-Saalfeld, Section 5 (uniform,\n"
    "  gaussian, sorted and partially random data; history DAG and bucketing), adds\n"
    "  deletion, the insert/delete steady state with and without reorganization and\n"
    "  Section 3's pathological sequence (not measured in the paper; also with the\n"
    "  DAG reverted on each deletion, this project's default), and writes\n"
    "  DIR/report.md, DIR/experiments.json and PNG figures (needs gnuplot)\n"
    "  --out DIR    output directory, created if missing\n"
    "  --quick      the paper's sizes only (n <= 6400), 3 seeds, steady state at\n"
    "               n = 1000: well under a minute\n"
    "  --seeds K    seeds per size (default: 5 for n <= 6400, 3 beyond; quick: 3)\n"
    "  --max-n N    largest n of uniform and gaussian data (default 1000000);\n"
    "               sorted data stops at 25600, where it already costs n^2,\n"
    "               deletion at 204800; caps the steady state's n (10000) too\n";

std::string fit_text(const experiments::LineFit& fit, const char* x) {
  char text[64];
  std::snprintf(text, sizeof text, "%.3f %s %+.2f", fit.slope, x, fit.intercept);
  return text;
}

std::string paper_line_text(const std::optional<experiments::PaperLine>& line, const char* x) {
  if (!line) return "-";
  char text[64];
  std::snprintf(text, sizeof text, "%.2f %s %+.2f", line->slope, x, line->intercept);
  return text;
}

// Our lines (this library's frame, then the paper's unit-square set-up)
// beside the paper's, one row each.
void print_summary(const experiments::ExperimentResults& results) {
  using namespace experiments;
  std::printf("%-22s %-26s %-16s %-32s %s\n", "workload", "swaps fit", "paper", "moves fit", "paper");
  bool all_agree = true;
  for (const WorkloadResults& w : results.workloads) {
    const PaperWorkload workload = w.insertion.workload;
    const PaperResult paper = paper_result(workload);
    const bool partial = workload == PaperWorkload::partial;
    std::string paper_moves = paper_line_text(paper.moves, "lg n");
    if (workload == PaperWorkload::sorted) paper_moves = "nonlinear";
    if (partial) paper_moves = "2x random by p=200";
    auto row = [&](const char* setup, const WorkloadAnalysis& analysis) {
      all_agree = all_agree && analysis.methods_agree;
      std::string name = std::string(workload_key(workload)) + setup;
      std::string moves = fit_text(analysis.moves_fit, partial ? "lg p" : "lg n");
      if (partial && analysis.smallest_prefix_within_factor_two)
        moves += " (2x: p=" + std::to_string(*analysis.smallest_prefix_within_factor_two) + ")";
      const std::string swaps = fit_text(analysis.swaps_fit, partial ? "lg p" : "n");
      std::printf("%-22s %-26s %-16s %-32s %s%s\n", name.c_str(), swaps.c_str(),
                  paper_line_text(paper.swaps, "n").c_str(), moves.c_str(), paper_moves.c_str(),
                  analysis.methods_agree ? "" : "  (DAG and bucketing DISAGREE)");
    };
    row("", w.analysis);
    if (w.paper_setup_analysis) row(" (paper set-up)", *w.paper_setup_analysis);
  }
  for (const DeletionResults& d : results.deletion) {
    const DeletionSeriesPoint* last = d.series.points.empty() ? nullptr : &d.series.points.back();
    if (!last) continue;
    std::printf("deletion %-13s swaps/deletion %.3f vs /insertion %.3f at n=%llu; total %s (insertion %s); "
                "swaps undone exactly: %s\n",
                std::string(workload_key(d.series.workload)).c_str(), last->swaps_of_each_deletion.mean(),
                last->swaps_of_each_insertion.mean(), static_cast<unsigned long long>(last->n),
                fit_text(d.analysis.deletion_swaps_fit, "n").c_str(),
                fit_text(d.analysis.insertion_swaps_fit, "n").c_str(), d.analysis.swap_mismatches == 0 ? "yes" : "NO");
  }
  for (const SteadyStateRun& run : results.steady_state) {
    if (run.samples.empty()) continue;
    const SteadyStateSample& last = run.samples.back();
    std::printf("steady state %-24s n=%llu, %llu requests: DAG nodes/live point %.1f, moves/insertion %.1f "
                "(last window), %llu reorganizations\n",
                run.reorganize ? "with reorganization" : "without reorganization",
                static_cast<unsigned long long>(run.active_points), static_cast<unsigned long long>(run.requests),
                last.dag_nodes_per_live_point(), last.moves_per_insertion,
                static_cast<unsigned long long>(run.reorganizations));
  }
  for (const PathologicalRun& run : results.pathological)
    std::printf("pathological %-24s n=%llu, N=%llu: moves of q first %llu, max %llu, mean %.0f\n",
                pathological_title(run).c_str(),
                static_cast<unsigned long long>(run.base_points), static_cast<unsigned long long>(run.repetitions),
                static_cast<unsigned long long>(run.base_moves), static_cast<unsigned long long>(run.max_moves),
                run.mean_moves);
  std::printf("fits over n <= 6400 (partial: over p at n = %llu); DAG and bucketing agree exactly: %s; %.1f s\n",
              static_cast<unsigned long long>(results.plan.partial_point_count), all_agree ? "yes" : "NO",
              results.elapsed_seconds);
}

}  // namespace

int experiments_command(const std::vector<std::string>& raw) {
  if (!raw.empty() && (raw[0] == "--help" || raw[0] == "-h")) {
    std::fputs(kExperimentsUsage, stdout);
    return 0;
  }
  // --tiny is for the tests only (n <= 800, 2 seeds) and therefore not in the usage.
  const Arguments args(raw, {"out", "seeds", "max-n"}, {"quick", "tiny"});
  if (!args.positional().empty())
    throw UsageError("unexpected argument '" + args.positional()[0] + "'\n" + kExperimentsUsage);
  const auto out = args.value("out");
  if (!out) throw UsageError(std::string("missing --out DIR\n") + kExperimentsUsage);

  experiments::PlanRequest request;
  if (args.flag("quick")) request.profile = experiments::PlanRequest::Profile::quick;
  if (args.flag("tiny")) request.profile = experiments::PlanRequest::Profile::tiny;
  if (args.value("seeds")) {
    const std::uint64_t seeds = args.unsigned_value_or("seeds", 0);
    if (seeds > 1000) throw UsageError("--seeds takes at most 1000");
    request.seeds = static_cast<std::uint32_t>(seeds);
  }
  request.max_n = args.unsigned_value_or("max-n", request.max_n);
  const experiments::ExperimentPlan plan = experiments::make_plan(request);
  experiments::create_output_directory(*out);

  experiments::ExperimentResults results = experiments::run_experiments(
      plan, [](const std::string& line) { std::fprintf(stderr, "tin experiments: %s\n", line.c_str()); });
  experiments::write_outputs(results, *out, /*with_figures=*/true);
  print_summary(results);
  std::fprintf(stderr, "tin experiments: wrote %s/report.md and %s/experiments.json\n", out->c_str(), out->c_str());
  if (!results.figures.drawn) {
    std::fprintf(stderr, "tin experiments: no figures: %s\n", results.figures.problem.c_str());
    return 1;
  }
  std::fprintf(stderr, "tin experiments: drew %zu figures in %s\n", results.figures.files.size(), out->c_str());
  return 0;
}

}  // namespace tin::cli
