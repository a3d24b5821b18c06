// The regressions of Section 5 applied to our series, and the comparisons
// the report draws from them.
#pragma once

#include <optional>

#include "least_squares.hpp"
#include "series_runner.hpp"

namespace tin::cli::experiments {

struct WorkloadAnalysis {
  // Like the paper: total swaps against n and mean moves per point against
  // log10 n, over the paper's sizes (n <= 6400). For partial data both are
  // against log10 p (n is fixed).
  LineFit swaps_fit;
  LineFit moves_fit;
  LineFit bucketing_swaps_fit;
  LineFit bucketing_moves_fit;
  // The same two fits over every size run, when the series goes beyond 6400.
  std::optional<LineFit> swaps_fit_all_sizes;
  std::optional<LineFit> moves_fit_all_sizes;
  // log10(moves per point) against log10 n over every size: the exponent of
  // a power law, about 1 when moves grow linearly in n (sorted data).
  std::optional<LineFit> moves_power_law;
  bool methods_agree = true;

  // Partial data only: the moves per point of the uniform (fully random)
  // series at the same n, and the smallest p whose moves are within the
  // paper's factor of 2 of it.
  std::optional<double> random_reference_moves;
  std::optional<std::uint64_t> smallest_prefix_within_factor_two;
};

// `uniform` is the uniform series, the random reference of partial data
// (its point at n = partial_point_count); it may be null for other workloads.
WorkloadAnalysis analyse_series(const Series& series, const Series* uniform);

// The series point with SeriesPoint::x == x, or null.
const SeriesPoint* find_point(const Series& series, std::uint64_t x);

}  // namespace tin::cli::experiments
