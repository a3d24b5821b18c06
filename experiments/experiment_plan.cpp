#include "experiment_plan.hpp"

#include <algorithm>

#include "arguments.hpp"  // UsageError: a plan is made from the command line.

namespace tin::cli::experiments {

std::string_view workload_key(PaperWorkload workload) {
  switch (workload) {
    case PaperWorkload::uniform: return "uniform";
    case PaperWorkload::gaussian: return "gaussian";
    case PaperWorkload::sorted: return "sorted";
    case PaperWorkload::partial: return "partial";
  }
  return "?";
}

namespace {

std::vector<std::uint64_t> doubling_sizes_up_to(std::uint64_t largest) {
  std::vector<std::uint64_t> sizes;
  std::uint64_t n = kPaperSizes[0];
  for (; n <= largest; n *= 2) sizes.push_back(n);
  if (sizes.back() != largest) sizes.push_back(largest);
  return sizes;
}

}  // namespace

ExperimentPlan make_plan(const PlanRequest& request) {
  // Two sizes at least: a line needs two points.
  if (request.max_n < kPaperSizes[1])
    throw UsageError("--max-n must be at least " + std::to_string(kPaperSizes[1]) + " (two sizes to fit a line)");
  if (request.seeds && *request.seeds == 0) throw UsageError("--seeds must be at least 1");

  ExperimentPlan plan;
  plan.max_n = request.max_n;
  switch (request.profile) {
    case PlanRequest::Profile::full:
      plan.profile = "full";
      break;
    case PlanRequest::Profile::quick:
      plan.profile = "quick";
      plan.max_n = std::min<std::uint64_t>(plan.max_n, kPaperLargestSize);
      plan.seeds_up_to_paper_size = plan.seeds_beyond_paper_size = 3;
      break;
    case PlanRequest::Profile::tiny:
      plan.profile = "tiny";
      plan.max_n = std::min<std::uint64_t>(plan.max_n, 800);
      plan.seeds_up_to_paper_size = plan.seeds_beyond_paper_size = 2;
      break;
  }
  if (request.seeds) plan.seeds_up_to_paper_size = plan.seeds_beyond_paper_size = *request.seeds;

  plan.sizes = doubling_sizes_up_to(plan.max_n);
  plan.sorted_sizes = doubling_sizes_up_to(std::min(plan.max_n, kSortedLargestSize));
  plan.partial_point_count = std::min(plan.max_n, kPaperLargestSize);
  for (std::uint64_t p : kPaperPartialPrefixes)
    if (p < plan.partial_point_count) plan.partial_prefixes.push_back(p);
  plan.partial_prefixes.push_back(plan.partial_point_count);  // p = n: the fully random reference.

  plan.deletion_sizes = doubling_sizes_up_to(std::min(plan.max_n, kDeletionLargestSize));
  std::uint64_t steady_points = kSteadyStatePoints, requests_per_point = kSteadyStateRequestsPerPoint;
  std::uint64_t pathological_points = kPathologicalBasePoints;
  if (request.profile == PlanRequest::Profile::quick) {
    steady_points = 1000;
    requests_per_point = 10;
  } else if (request.profile == PlanRequest::Profile::tiny) {
    steady_points = 400;
    requests_per_point = 10;
    pathological_points = 200;
  }
  plan.steady_state_points = std::min(plan.max_n, steady_points);
  plan.steady_state_requests = requests_per_point * plan.steady_state_points;
  plan.steady_state_samples = 5 * requests_per_point;  // Every n/5 requests: several per reorganization period.
  plan.pathological_points = std::min(plan.max_n, pathological_points);
  plan.pathological_repetitions = kPathologicalRepetitionsPerPoint * plan.pathological_points;
  return plan;
}

}  // namespace tin::cli::experiments
