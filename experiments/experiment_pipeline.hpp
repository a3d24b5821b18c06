// The whole of `tin experiments` below the command line: measure, analyse,
// then write report.md, experiments.json and the figures.
#pragma once

#include <filesystem>

#include "experiment_results.hpp"
#include "series_runner.hpp"

namespace tin::cli::experiments {

// Runs every insertion series of the plan and fits the paper's lines, then the
// deletion series, the steady state and the pathological sequence (both with
// and without reorganization).
ExperimentResults run_experiments(const ExperimentPlan& plan, const ProgressReporter& progress = {});

// Creates `directory` (and its parents) if missing; throws
// tin::io::WriteError when it cannot. Call it before a long run, so that a
// bad --out fails at once.
void create_output_directory(const std::filesystem::path& directory);

// Creates `directory` if needed and writes into it, each file atomically:
// the figures (data, script, PNGs) when `with_figures`, then report.md and
// experiments.json, which record whether the figures were drawn. Sets
// results.figures. Throws tin::io::WriteError when a file cannot be written.
void write_outputs(ExperimentResults& results, const std::filesystem::path& directory, bool with_figures);

}  // namespace tin::cli::experiments
