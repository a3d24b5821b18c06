#include "experiment_pipeline.hpp"

#include <chrono>
#include <ctime>
#include <system_error>

#include "experiments_json.hpp"
#include "gnuplot_figures.hpp"
#include "markdown_report.hpp"
#include "tin_io/atomic_file.hpp"
#include "tin_io/errors.hpp"

namespace tin::cli::experiments {

namespace {

std::string utc_now_iso8601() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

}  // namespace

ExperimentResults run_experiments(const ExperimentPlan& plan, const ProgressReporter& progress) {
  const auto start = std::chrono::steady_clock::now();
  ExperimentResults results;
  results.plan = plan;
  results.started_at = utc_now_iso8601();
  for (PaperWorkload workload : kPaperWorkloads) {
    WorkloadResults measured;
    measured.insertion = run_insertion_series(plan, workload, BoundarySetup::symbolic_frame, progress);
    if (fits_unit_square(workload))
      measured.paper_setup = run_insertion_series(plan, workload, BoundarySetup::unit_square_corners, progress);
    results.workloads.push_back(std::move(measured));
  }
  // Partial data is judged against the uniform series of the same set-up.
  const WorkloadResults& uniform = results.of(PaperWorkload::uniform);
  const Series* uniform_in_the_square = uniform.paper_setup ? &*uniform.paper_setup : nullptr;
  for (WorkloadResults& workload : results.workloads) {
    workload.analysis = analyse_series(workload.insertion, &uniform.insertion);
    if (workload.paper_setup)
      workload.paper_setup_analysis = analyse_series(*workload.paper_setup, uniform_in_the_square);
  }
  // Not in the paper: deletion, the steady state and the pathological sequence.
  for (PaperWorkload workload : {PaperWorkload::uniform, PaperWorkload::gaussian}) {
    DeletionResults deletion;
    deletion.series = run_deletion_series(plan, workload, progress);
    deletion.analysis = analyse_deletion_series(deletion.series);
    results.deletion.push_back(std::move(deletion));
  }
  for (bool reorganize : {true, false}) {
    const auto start = std::chrono::steady_clock::now();
    results.steady_state.push_back(run_steady_state(plan.steady_state_points, plan.steady_state_requests,
                                                    plan.steady_state_samples, plan.steady_state_seed, reorganize));
    if (progress)
      progress(std::string("steady state ") + (reorganize ? "with" : "without") + " reorganization, n=" +
               std::to_string(plan.steady_state_points) + ", " + std::to_string(plan.steady_state_requests) +
               " requests: " +
               std::to_string(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()) + " s");
  }
  // The paper's DAG with and without reorganization, then this project's
  // default, which reverts the DAG on each deletion of the inserted point.
  for (const auto& [reorganize, revert] : {std::pair{true, false}, std::pair{false, false}, std::pair{true, true}}) {
    results.pathological.push_back(run_pathological(plan.pathological_points, plan.pathological_repetitions,
                                                    plan.steady_state_seed, reorganize, revert));
    if (progress)
      progress("pathological sequence " + pathological_title(results.pathological.back()) +
               ", n=" + std::to_string(plan.pathological_points) + ", N=" +
               std::to_string(plan.pathological_repetitions) + ": " +
               std::to_string(results.pathological.back().seconds) + " s");
  }
  results.elapsed_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return results;
}

void create_output_directory(const std::filesystem::path& directory) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) throw tin::io::WriteError(directory.string() + ": cannot create directory: " + error.message());
}

void write_outputs(ExperimentResults& results, const std::filesystem::path& directory, bool with_figures) {
  create_output_directory(directory);
  results.figures = with_figures ? draw_figures(results, directory) : FigureOutcome{};
  tin::io::write_file_atomically(directory / "experiments.json",
                                 [&](std::ostream& out) { write_experiments_json(results, out); });
  tin::io::write_file_atomically(directory / "report.md",
                                 [&](std::ostream& out) { write_markdown_report(results, out); });
}

}  // namespace tin::cli::experiments
