// experiments.json: the run parameters, and per workload the fitted lines
// and the raw series of both point-location methods.
#pragma once

#include <ostream>

#include "experiment_results.hpp"

namespace tin::cli::experiments {

void write_experiments_json(const ExperimentResults& results, std::ostream& out);

}  // namespace tin::cli::experiments
