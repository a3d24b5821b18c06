// Ordinary least-squares straight lines, the regression the paper reports
// ("the regression line fitted to the data is 2.97n - 68.0").
#pragma once

#include <cstddef>
#include <span>

namespace tin::cli::experiments {

// y = slope * x + intercept, fitted to `points` pairs (x, y).
struct LineFit {
  double slope = 0.0;
  double intercept = 0.0;
  double r_squared = 0.0;  // Share of the variance of y the line explains (1 when y is constant).
  std::size_t points = 0;
  double x_min = 0.0;
  double x_max = 0.0;

  double at(double x) const { return slope * x + intercept; }
};

// Minimises the sum of squared vertical distances. Needs at least two
// distinct x values; throws std::invalid_argument otherwise or when the spans
// differ in length.
LineFit fit_line(std::span<const double> x, std::span<const double> y);

}  // namespace tin::cli::experiments
