// What Section 5 of Kao-Mount-Saalfeld reports for each insertion workload,
// to set beside our measurements.
#pragma once

#include <optional>
#include <string_view>

#include "experiment_plan.hpp"

namespace tin::cli::experiments {

struct PaperLine {
  double slope = 0.0;
  double intercept = 0.0;
};

struct PaperResult {
  std::optional<PaperLine> swaps;  // Total edge swaps against n.
  std::optional<PaperLine> moves;  // Average point moves per point against log10 n.
  std::string_view finding;        // The paper's words, when it gives no line.
};

inline PaperResult paper_result(PaperWorkload workload) {
  switch (workload) {
    case PaperWorkload::uniform: return {PaperLine{2.97, -68.0}, PaperLine{9.02, -3.75}, ""};
    case PaperWorkload::gaussian: return {PaperLine{3.01, -77.4}, PaperLine{9.66, -6.32}, ""};
    case PaperWorkload::sorted:
      return {PaperLine{4.72, -494.0}, std::nullopt, "point moves against log10 n show a striking nonlinear behavior"};
    case PaperWorkload::partial:
      return {std::nullopt, std::nullopt,
              "with as few as 200 of the 6400 points inserted randomly, within a factor of 2 of the random case"};
  }
  return {};
}

// The factor and prefix of the paper's partial-data finding.
inline constexpr double kPaperPartialFactor = 2.0;
inline constexpr std::uint64_t kPaperPartialPrefixWithinFactor = 200;

}  // namespace tin::cli::experiments
