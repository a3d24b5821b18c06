// The paper's Figures 4-7 drawn with gnuplot, and Figs. 8-10 of the dynamic
// experiments the paper did not run (deletion, steady state, pathological
// sequence): one data file per series and one script are written into the output directory (so the figures can be
// redrawn or restyled by hand), then gnuplot renders the PNGs.
#pragma once

#include <filesystem>

#include "experiment_results.hpp"

namespace tin::cli::experiments {

// Writes DIR/{uniform,gaussian,sorted,partial}.dat (and WORKLOAD_paper_setup.dat
// for the series run in the paper's set-up), deletion_{uniform,gaussian}.dat,
// steady_state_{reorganize,no_reorganize}.dat,
// pathological_{reorganize,no_reorganize}.dat and DIR/figures.gp, then
// runs gnuplot on the script. Every PNG is first drawn under a temporary name
// and renamed into place only when gnuplot succeeded, so a failed run leaves
// the previous figures intact. When gnuplot is not on the PATH or fails, the
// outcome says so (drawn == false, problem set); throws only when the data
// or script files cannot be written.
FigureOutcome draw_figures(const ExperimentResults& results, const std::filesystem::path& directory);

}  // namespace tin::cli::experiments
