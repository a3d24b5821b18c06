#include "series_analysis.hpp"

#include <cmath>
#include <functional>
#include <vector>

#include "paper_reference.hpp"

namespace tin::cli::experiments {

namespace {

using Selector = std::function<double(const SeriesPoint&)>;

// Fits selector_y against selector_x over the points with n (or p) <= largest_x.
LineFit fit_points(const Series& series, std::uint64_t largest_x, const Selector& x_of, const Selector& y_of) {
  std::vector<double> x, y;
  for (const SeriesPoint& point : series.points) {
    if (point.x > largest_x) continue;
    x.push_back(x_of(point));
    y.push_back(y_of(point));
  }
  return fit_line(x, y);
}

double log10_x(const SeriesPoint& p) { return std::log10(double(p.x)); }
double linear_x(const SeriesPoint& p) { return double(p.x); }
double dag_swaps(const SeriesPoint& p) { return p.dag_swaps.mean(); }
double bucketing_swaps(const SeriesPoint& p) { return p.bucketing_swaps.mean(); }
double dag_moves(const SeriesPoint& p) { return p.dag_moves_per_point.mean(); }
double bucketing_moves(const SeriesPoint& p) { return p.bucketing_moves_per_point.mean(); }

}  // namespace

const SeriesPoint* find_point(const Series& series, std::uint64_t x) {
  for (const SeriesPoint& point : series.points)
    if (point.x == x) return &point;
  return nullptr;
}

WorkloadAnalysis analyse_series(const Series& series, const Series* uniform) {
  WorkloadAnalysis analysis;
  for (const SeriesPoint& point : series.points) analysis.methods_agree = analysis.methods_agree && point.methods_agree;

  if (series.workload == PaperWorkload::partial) {
    constexpr std::uint64_t every_prefix = ~std::uint64_t{0};
    analysis.swaps_fit = fit_points(series, every_prefix, log10_x, dag_swaps);
    analysis.moves_fit = fit_points(series, every_prefix, log10_x, dag_moves);
    analysis.bucketing_swaps_fit = fit_points(series, every_prefix, log10_x, bucketing_swaps);
    analysis.bucketing_moves_fit = fit_points(series, every_prefix, log10_x, bucketing_moves);
    const SeriesPoint* reference =
        uniform && !series.points.empty() ? find_point(*uniform, series.points.front().point_count) : nullptr;
    if (reference) {
      analysis.random_reference_moves = reference->dag_moves_per_point.mean();
      for (const SeriesPoint& point : series.points)  // Increasing p.
        if (point.dag_moves_per_point.mean() <= kPaperPartialFactor * *analysis.random_reference_moves) {
          analysis.smallest_prefix_within_factor_two = point.x;
          break;
        }
    }
    return analysis;
  }

  analysis.swaps_fit = fit_points(series, kPaperLargestSize, linear_x, dag_swaps);
  analysis.moves_fit = fit_points(series, kPaperLargestSize, log10_x, dag_moves);
  analysis.bucketing_swaps_fit = fit_points(series, kPaperLargestSize, linear_x, bucketing_swaps);
  analysis.bucketing_moves_fit = fit_points(series, kPaperLargestSize, log10_x, bucketing_moves);
  const std::uint64_t every_size = ~std::uint64_t{0};
  if (!series.points.empty() && series.points.back().x > kPaperLargestSize) {
    analysis.swaps_fit_all_sizes = fit_points(series, every_size, linear_x, dag_swaps);
    analysis.moves_fit_all_sizes = fit_points(series, every_size, log10_x, dag_moves);
  }
  analysis.moves_power_law =
      fit_points(series, every_size, log10_x, [](const SeriesPoint& p) { return std::log10(dag_moves(p)); });
  return analysis;
}

}  // namespace tin::cli::experiments
