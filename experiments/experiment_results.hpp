// Everything one `tin experiments` run measured and concluded: what the
// report, the JSON file and the figures are written from.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dynamic_runner.hpp"
#include "experiment_plan.hpp"
#include "series_analysis.hpp"
#include "series_runner.hpp"

namespace tin::cli::experiments {

struct WorkloadResults {
  Series insertion;  // This library's set-up (symbolic frame).
  WorkloadAnalysis analysis;
  // The same workload in the paper's unit-square set-up, over the paper's
  // sizes: what our implementation measures when it starts where the paper
  // started. Absent for gaussian data, which leaves the unit square.
  std::optional<Series> paper_setup;
  std::optional<WorkloadAnalysis> paper_setup_analysis;
};

// Deletion of one workload (uniform or gaussian): the series and its lines.
struct DeletionResults {
  DeletionSeries series;
  DeletionAnalysis analysis;
};

// Experiments of the paper that this run could not measure, and why: listed
// in the outputs so that nobody mistakes their absence for a result.
struct UnmeasuredExperiment {
  std::string name;
  std::string reason;
};

struct FigureOutcome {
  bool requested = false;
  bool drawn = false;
  std::vector<std::string> files;  // PNG file names in the output directory.
  std::string problem;             // Why they were not drawn, when requested.
};

struct ExperimentResults {
  ExperimentPlan plan;
  std::string started_at;  // UTC, ISO 8601.
  double elapsed_seconds = 0.0;
  std::vector<WorkloadResults> workloads;  // In kPaperWorkloads order.
  std::vector<DeletionResults> deletion;   // uniform, then gaussian.
  std::vector<SteadyStateRun> steady_state;   // With reorganization, then without.
  std::vector<PathologicalRun> pathological;  // With reorganization, without, then the DAG reverted.
  std::vector<UnmeasuredExperiment> unmeasured;
  FigureOutcome figures;

  const WorkloadResults& of(PaperWorkload workload) const { return workloads.at(static_cast<std::size_t>(workload)); }
};

}  // namespace tin::cli::experiments
