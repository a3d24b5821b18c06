// report.md: the measured lines beside the paper's, the series behind them,
// and why the two differ.
#pragma once

#include <ostream>

#include "experiment_results.hpp"

namespace tin::cli::experiments {

void write_markdown_report(const ExperimentResults& results, std::ostream& out);

}  // namespace tin::cli::experiments
